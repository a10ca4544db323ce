"""``python -m d3d9emu.lab.bench``: the emulator's speed beside a native D3D9 program on the same machine.

Workloads (see docs/performance.md): tut04 (ms per frame at 640x480 with a read-back each frame),
draws (us per draw: D3DXCreateBox draws each after SetMaterial and SetTransform, 3 lights), first frame
(import to first PNG, in a fresh process), state churn (compilations after warm-up, per-draw cost of a key
change), specialised versus one-shader-for-all, big mesh (1M triangles), and the reference backend
(megapixels per second). When the oracle's bench.exe and wine are found (D3D9EMU_ORACLE_BENCH, default
the oracle's install place), the native times are measured in the same run and the ratios printed.
``--quick`` runs small sizes for CI: it runs, it asserts nothing.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from typing import Any

import numpy as np

from .. import (
    D3DCLEAR_TARGET,
    D3DCLEAR_ZBUFFER,
    D3DCULL_NONE,
    D3DFMT_X8R8G8B8,
    D3DFVF_NORMAL,
    D3DFVF_XYZ,
    D3DLIGHT9,
    D3DLIGHT_DIRECTIONAL,
    D3DLIGHT_POINT,
    D3DLIGHT_SPOT,
    D3DMATERIAL9,
    D3DPOOL_SYSTEMMEM,
    D3DPT_TRIANGLELIST,
    D3DPT_TRIANGLESTRIP,
    D3DRS_AMBIENT,
    D3DRS_CULLMODE,
    D3DRS_FOGENABLE,
    D3DRS_FOGVERTEXMODE,
    D3DRS_SPECULARENABLE,
    D3DTS_PROJECTION,
    D3DTS_VIEW,
    D3DTS_WORLD,
    D3DX_PI,
    D3DXVECTOR3,
    D3DXCreateBox,
    D3DXMatrixLookAtLH,
    D3DXMatrixPerspectiveFovLH,
    D3DXMatrixRotationX,
    D3DXMatrixTranslation,
    D3DXVec3Normalize,
)
from ..ffp.key import Fog, FogSource
from ..headless import headless_device
from ..scene import oracle_dir
from .common import format_number

ORACLE_BENCH = os.environ.get("D3D9EMU_ORACLE_BENCH", str(oracle_dir() / "bench.exe"))


def make_device(width: int, height: int, backend: str | None = None) -> Any:
    return headless_device(width, height, backend)


def cylinder() -> np.ndarray:
    vertices = np.zeros((100, 6), np.float32)
    for i in range(50):
        theta = 2 * 3.14159265 * i / 49
        vertices[2 * i] = (math.sin(theta), -1, math.cos(theta), math.sin(theta), 0, math.cos(theta))
        vertices[2 * i + 1] = vertices[2 * i]
        vertices[2 * i + 1, 1] = 1
    return vertices


class Scene:
    """The bench.c scenes on a d3d9emu device (same state calls, same read-back per frame)."""

    def __init__(self, width: int, height: int, backend: str | None = None) -> None:
        self.device = dev = make_device(width, height, backend)
        self.rt = dev.GetRenderTarget(0)
        self.system = dev.CreateOffscreenPlainSurface(width, height, D3DFMT_X8R8G8B8, D3DPOOL_SYSTEMMEM, None)
        self.cylinder = cylinder()
        self.box = D3DXCreateBox(dev, 0.1, 0.1, 0.1, None)
        eye, at, up = D3DXVECTOR3(0, 3, -5), D3DXVECTOR3(0, 0, 0), D3DXVECTOR3(0, 1, 0)
        dev.SetTransform(D3DTS_VIEW, D3DXMatrixLookAtLH(eye, at, up))
        dev.SetTransform(D3DTS_PROJECTION, D3DXMatrixPerspectiveFovLH(D3DX_PI / 4, width / height, 1, 100))
        dev.SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE)
        dev.SetRenderState(D3DRS_AMBIENT, 0x00202020)
        self.light = D3DLIGHT9(Type=D3DLIGHT_DIRECTIONAL, Range=1000)
        self.light.Diffuse.r = self.light.Diffuse.g = self.light.Diffuse.b = 1
        self.materials = []
        for i in range(7 * 5):
            m = D3DMATERIAL9()
            m.Diffuse.r, m.Diffuse.g, m.Diffuse.b, m.Diffuse.a = (i % 7) / 7.0, (i % 5) / 5.0, 1.0, 1.0
            self.materials.append(m)
        self.tut04_material = D3DMATERIAL9()
        mat = self.tut04_material
        mat.Diffuse.r = mat.Ambient.r = mat.Diffuse.g = mat.Ambient.g = mat.Diffuse.a = mat.Ambient.a = 1.0

    def begin(self, frame: int) -> None:
        dev, tm = self.device, frame * 16.0
        dev.Clear(0, None, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xFF000000, 1.0, 0)
        dev.BeginScene()
        D3DXVec3Normalize(self.light.Direction, D3DXVECTOR3(math.cos(tm / 350), 1, math.sin(tm / 350)))
        dev.SetLight(0, self.light)
        dev.LightEnable(0, 1)

    def end(self, readback: bool = True) -> None:
        self.device.EndScene()
        if readback:
            self.device.GetRenderTargetData(self.rt, self.system)
            self.system.LockRect(None, 0)
            self.system.UnlockRect()

    def tut04(self, frame: int) -> None:
        dev = self.device
        self.begin(frame)
        dev.SetMaterial(self.tut04_material)
        dev.SetTransform(D3DTS_WORLD, D3DXMatrixRotationX(frame * 16.0 / 500))
        dev.SetFVF(D3DFVF_XYZ | D3DFVF_NORMAL)
        dev.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 98, self.cylinder, 24)
        self.end()

    def draws(self, frame: int, count: int) -> None:
        dev = self.device
        self.begin(frame)
        point = D3DLIGHT9(Type=D3DLIGHT_POINT, Diffuse=self.light.Diffuse, Range=1000, Attenuation0=1)
        point.Direction = self.light.Direction
        point.Position.y = 2
        dev.SetLight(1, point)
        dev.LightEnable(1, 1)
        spot = D3DLIGHT9(
            Type=D3DLIGHT_SPOT,
            Diffuse=self.light.Diffuse,
            Range=1000,
            Attenuation0=1,
            Theta=0.5,
            Phi=1,
            Falloff=1,
        )
        spot.Position.y = 2
        spot.Direction.y = -1
        dev.SetLight(2, spot)
        dev.LightEnable(2, 1)
        for i in range(count):
            dev.SetMaterial(self.materials[i % 35])
            dev.SetTransform(
                D3DTS_WORLD,
                D3DXMatrixTranslation((i % 32) / 8.0 - 2, (i // 32 % 32) / 8.0 - 2, float(i // 1024)),
            )
            self.box.DrawSubset(0)
        self.end()


def median_ms(work: Callable[[int], None], frames: int, warmup: int = 3) -> float:
    for f in range(warmup):
        work(f)
    times = []
    for f in range(frames):
        start = time.perf_counter()
        work(warmup + f)
        times.append(time.perf_counter() - start)
    return 1000.0 * statistics.median(times)


def native(scene: str, width: int, height: int, frames: int, draws: int = 1, runs: int = 3) -> float | None:
    """ms per frame of the oracle's native D3D9 bench.exe (Wine's d3d9 on this llvmpipe): the median of
    ``runs`` runs, or None when wine or the program is missing."""
    wine = shutil.which("wine")
    if wine is None or not os.path.exists(ORACLE_BENCH):
        return None
    env = dict(os.environ)
    env.setdefault("DISPLAY", ":77")
    env.setdefault("WINEPREFIX", os.path.join(os.path.dirname(ORACLE_BENCH), "prefix"))
    env["WINEDEBUG"] = "-all"
    times = []
    for _ in range(runs):
        out = subprocess.run(
            [wine, ORACLE_BENCH, scene, str(width), str(height), str(frames), str(draws)],
            capture_output=True,
            text=True,
            env=env,
            timeout=600,
        )
        match = re.search(r"ms_per_frame=([0-9.]+)", out.stdout)
        if match is None:
            raise RuntimeError(f"the native benchmark printed no time: {out.stdout!r} {out.stderr[-500:]!r}")
        times.append(float(match.group(1)))
    return statistics.median(times)


def first_frame_seconds() -> float:
    """A fresh interpreter: from `import d3d9emu` to the first PNG written."""
    code = (
        "import time; t = time.perf_counter()\n"
        "import d3d9emu as d\n"
        "from d3d9emu.lab.bench import Scene\n"
        "s = Scene(64, 64); s.tut04(0)\n"
        "d.D3DXSaveSurfaceToFile(PATH, d.D3DXIFF_PNG, s.system, None, None)\n"
        "print(time.perf_counter() - t)\n"
    )
    with tempfile.TemporaryDirectory() as folder:
        path = os.path.join(folder, "first.png")
        out = subprocess.run(
            [sys.executable, "-c", code.replace("PATH", repr(path))],
            capture_output=True,
            text=True,
            check=True,
        )
    return float(out.stdout.strip().splitlines()[-1])


def state_churn(draws: int) -> dict[str, float]:
    scene = Scene(64, 64)
    dev = scene.device
    scene.begin(0)
    dev.SetFVF(D3DFVF_XYZ | D3DFVF_NORMAL)
    states = [
        (D3DRS_SPECULARENABLE, 0, D3DRS_FOGENABLE, 0),
        (D3DRS_SPECULARENABLE, 1, D3DRS_FOGENABLE, 0),
        (D3DRS_SPECULARENABLE, 0, D3DRS_FOGENABLE, 1),
        (D3DRS_SPECULARENABLE, 1, D3DRS_FOGENABLE, 1),
    ]
    dev.SetRenderState(D3DRS_FOGVERTEXMODE, 3)

    def round_of(n: int) -> None:
        for i in range(n):
            a, va, b, vb = states[i % len(states)]
            dev.SetRenderState(a, va)
            dev.SetRenderState(b, vb)
            dev.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 98, scene.cylinder, 24)

    round_of(len(states))
    before = dev.emu.cache_info()["compilations"]
    start = time.perf_counter()
    round_of(draws)
    churn = (time.perf_counter() - start) / draws
    after = dev.emu.cache_info()["compilations"]
    start = time.perf_counter()
    for _ in range(draws):
        dev.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 98, scene.cylinder, 24)
    steady = (time.perf_counter() - start) / draws
    scene.end(readback=False)
    return {
        "compilations_after_warmup": after - before,
        "us_per_draw_with_key_change": 1e6 * churn,
        "us_per_draw_same_key": 1e6 * steady,
    }


def mesh_frame(triangles: int) -> tuple[Scene, Callable[[int], None], int]:
    """A 640x480 scene drawing a grid of about ``triangles`` triangles in one DrawIndexedPrimitive."""
    side = int(math.sqrt(triangles / 2))
    u, v = np.meshgrid(np.linspace(-1, 1, side + 1), np.linspace(-1, 1, side + 1))
    positions = np.stack([u, v, 0.3 * np.sin(3 * u) * np.cos(3 * v)], axis=-1).reshape(-1, 3)
    normals = np.zeros_like(positions)
    normals[:, 2] = -1
    vertices = np.concatenate([positions, normals], axis=1).astype(np.float32)
    i = np.arange(side)
    corner = (i[None, :] + (side + 1) * i[:, None]).reshape(-1)
    faces = (
        np.stack(
            [corner, corner + side + 1, corner + 1, corner + 1, corner + side + 1, corner + side + 2], axis=1
        )
        .reshape(-1, 3)
        .astype(np.uint32)
    )
    scene = Scene(640, 480)
    dev = scene.device
    vb = dev.CreateVertexBuffer(vertices.nbytes, 0, 0x12, 0, None)
    vb.Lock(0, 0, 0).view(np.uint8)[:] = vertices.view(np.uint8).reshape(-1)
    vb.Unlock()
    ib = dev.CreateIndexBuffer(faces.nbytes, 0, 102, 0, None)
    ib.Lock(0, 0, 0).view(np.uint8)[:] = faces.view(np.uint8).reshape(-1)
    ib.Unlock()

    def frame(f: int) -> None:
        scene.begin(f)
        dev.SetMaterial(scene.tut04_material)
        dev.SetFVF(0x12)
        dev.SetStreamSource(0, vb, 0, 24)
        dev.SetIndices(ib)
        dev.DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, 0, len(vertices), 0, len(faces))
        scene.end()

    return scene, frame, len(faces)


def big_mesh(triangles: int) -> dict[str, float]:
    _, frame, count = mesh_frame(triangles)
    return {"triangles": float(count), "ms_per_frame": median_ms(frame, 5, warmup=1)}


def _everything_key_and_constants(call: Any) -> tuple[Any, Any]:
    """One shader with every feature compiled in (8 lights of each type, specular, vertex fog), with
    the lights the scene lacks given zero colours and fog that leaves the colour as it is."""
    key = dataclasses.replace(
        call.key,
        lighting=True,
        has_normal=True,
        directional_lights=8,
        point_lights=8,
        spot_lights=8,
        specular=True,
        local_viewer=True,
        fog_source=FogSource.VERTEX_DEPTH,
        fog_mode=Fog.LINEAR,
    )
    constants = call.constants
    template = (constants.directional or constants.point or constants.spot)[0]
    off = dataclasses.replace(
        template,
        diffuse=np.zeros(4),
        specular=np.zeros(4),
        ambient=np.zeros(4),
        range=1e30,
        attenuation=np.array([1.0, 0.0, 0.0]),
        falloff=1.0,
        cos_half_theta=0.5,
        cos_half_phi=0.25,
    )
    lights = {
        kind: (list(getattr(constants, kind)) + [off] * 8)[:8] for kind in ("directional", "point", "spot")
    }
    constants = dataclasses.replace(constants, **lights, fog_start=-1e30, fog_end=1e30, parts=())
    return key, constants


def leaving_out(frames: int, mesh_triangles: int) -> dict[str, float]:
    """Time per frame with the shader specialised to the scene's key against one shader for everything."""
    results: dict[str, float] = {}
    tut04 = Scene(640, 480)
    _, mesh, _ = mesh_frame(mesh_triangles)
    backend = tut04.device.emu.renderer  # one GL backend per process: both scenes draw through it
    for name, frame in (("tut04", tut04.tut04), ("mesh", mesh)):
        specialised = median_ms(frame, frames)
        original = backend.draw

        def everything(target: Any, call: Any, original: Any = original) -> None:
            key, constants = _everything_key_and_constants(call)
            original(target, dataclasses.replace(call, key=key, constants=constants))

        backend.draw = everything  # type: ignore[method-assign]
        try:
            all_features = median_ms(frame, frames)
        finally:
            backend.draw = original  # type: ignore[method-assign]
        results[f"{name}_specialised_ms"] = specialised
        results[f"{name}_everything_ms"] = all_features
        results[f"{name}_ratio"] = all_features / specialised
    return results


def reference_megapixels(size: int) -> float:
    scene = Scene(size, size, backend="reference")
    dev = scene.device
    triangle = np.array([[-3, -3, 0.5, 0, 0, -1], [-3, 6, 0.5, 0, 0, -1], [6, -3, 0.5, 0, 0, -1]], np.float32)
    dev.SetTransform(D3DTS_VIEW, np.eye(4))
    dev.SetTransform(D3DTS_PROJECTION, np.eye(4))

    def frame(f: int) -> None:
        scene.begin(f)
        dev.SetMaterial(scene.tut04_material)
        dev.SetFVF(0x12)
        dev.DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, triangle, 24)
        scene.end()

    ms = median_ms(frame, 5, warmup=1)
    return size * size / 1e6 / (ms / 1000.0)


def run(quick: bool) -> dict[str, Any]:
    frames = 20 if quick else 100
    results: dict[str, Any] = {}
    scene = Scene(640, 480)
    results["backend"] = scene.device.emu.backend
    emu = median_ms(scene.tut04, frames)
    peer = native("tut04", 640, 480, frames)
    results["tut04"] = {
        "emulator_ms_per_frame": emu,
        "native_ms_per_frame": peer,
        "ratio": emu / peer if peer else None,
    }
    for count in (10, 1000) if not quick else (10, 100):
        emu = median_ms(lambda f, n=count: scene.draws(f, n), 5 if quick else 20)
        peer = native("draws", 640, 480, 5 if quick else 20, count)
        results[f"draws_{count}"] = {
            "emulator_us_per_draw": 1000 * emu / count,
            "native_us_per_draw": 1000 * peer / count if peer else None,
            "ratio": emu / peer if peer else None,
        }
    results["first_frame_s"] = first_frame_seconds()
    results["state_churn"] = state_churn(40 if quick else 400)
    results["big_mesh"] = big_mesh(20_000 if quick else 1_000_000)
    results["leaving_out"] = leaving_out(5 if quick else 30, 20_000 if quick else 1_000_000)
    results["reference_megapixels_per_s"] = reference_megapixels(128 if quick else 512)
    return results


def table(results: dict[str, Any]) -> str:
    fmt = format_number
    lines = [
        f"backend: {results['backend']}",
        "",
        "| workload | emulator | native | ratio |",
        "| --- | --- | --- | --- |",
    ]
    t = results["tut04"]
    lines.append(
        f"| tut04 640x480, ms/frame | {fmt(t['emulator_ms_per_frame'])} | {fmt(t['native_ms_per_frame'])} "
        f"| {fmt(t['ratio'])} |"
    )
    for key in [k for k in results if k.startswith("draws_")]:
        d = results[key]
        lines.append(
            f"| {key.split('_')[1]} draws/frame, us/draw | {fmt(d['emulator_us_per_draw'])} "
            f"| {fmt(d['native_us_per_draw'])} | {fmt(d['ratio'])} |"
        )
    lines.append(f"| first frame (import to PNG), s | {fmt(results['first_frame_s'])} | | |")
    c = results["state_churn"]
    lines.append(f"| state churn: compilations after warm-up | {c['compilations_after_warmup']:g} | | |")
    lines.append(
        f"| state churn: us/draw with a key change / same key | {fmt(c['us_per_draw_with_key_change'])} / "
        f"{fmt(c['us_per_draw_same_key'])} | | |"
    )
    b = results["big_mesh"]
    lines.append(f"| big mesh ({b['triangles']:.0f} triangles), ms/frame | {fmt(b['ms_per_frame'])} | | |")
    lines.append(f"| reference backend, Mpixel/s | {fmt(results['reference_megapixels_per_s'])} | | |")
    o = results["leaving_out"]
    for name, label in (("tut04", "tut04 frame"), ("mesh", f"{b['triangles']:.0f}-triangle mesh frame")):
        lines.append(
            f"| {label}: one shader for everything / specialised, ms | {fmt(o[name + '_everything_ms'])} / "
            f"{fmt(o[name + '_specialised_ms'])} | | {fmt(o[name + '_ratio'])} |"
        )
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m d3d9emu.lab.bench", description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="small sizes (CI): runs, asserts nothing")
    parser.add_argument("--json", default=None, help="also write the results as JSON here")
    args = parser.parse_args(argv)
    results = run(args.quick)
    print(table(results))
    if args.json:
        with open(args.json, "w", encoding="utf-8") as out:
            json.dump(results, out, indent=2)
    return 0


if __name__ == "__main__":
    sys.exit(main())
