"""``python -m d3d9emu.lab.bench``: the emulator's speed beside a native D3D9 program on the same machine.

Workloads (see docs/performance.md): tut04 (ms per frame at 640x480 with a read-back each frame),
draws (us per draw: D3DXCreateBox draws each after SetMaterial and SetTransform, 3 lights), first frame
(import to first PNG, in a fresh process), state churn (compilations after warm-up, per-draw cost of a key
change), specialised versus one-shader-for-all, big mesh (1M triangles), and the reference backend
(megapixels per second), and the textured workloads: tut05 (SDK Tutorial 5 at 640x480) and lit box draws
with a SetTexture every 10 draws, priced against the same boxes untextured (us per draw, bind cost).
The native times come from the project's peer, benchmarks/bench.c, built with mingw when it is newer
than its executable (or from D3D9EMU_ORACLE_BENCH, or the oracle's bench.exe for the untextured rows),
run under wine in the same run; the ratios are printed. The tut04 and draws rows have a second peer, the
same scenes hand-written in PyOpenGL's fixed-function GL (d3d9emu/lab/pyopengl_peer.py, skipped with a
note when PyOpenGL or a compatibility-profile context is missing). Scaling tables: the draws scene with 1
to 10000 draws per frame, tut04 at 128x128 to 2048x2048, each beside both peers, and the reference
backend's cost per pixel at a few sizes.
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
from pathlib import Path
from typing import Any

import numpy as np
from PIL import Image

from .. import (
    D3DCLEAR_TARGET,
    D3DCLEAR_ZBUFFER,
    D3DCULL_NONE,
    D3DFMT_A8R8G8B8,
    D3DFMT_INDEX16,
    D3DFMT_X8R8G8B8,
    D3DFVF_DIFFUSE,
    D3DFVF_NORMAL,
    D3DFVF_TEX1,
    D3DFVF_XYZ,
    D3DLIGHT9,
    D3DLIGHT_DIRECTIONAL,
    D3DLIGHT_POINT,
    D3DLIGHT_SPOT,
    D3DMATERIAL9,
    D3DPOOL_DEFAULT,
    D3DPOOL_MANAGED,
    D3DPOOL_SYSTEMMEM,
    D3DPT_TRIANGLELIST,
    D3DPT_TRIANGLESTRIP,
    D3DRS_AMBIENT,
    D3DRS_CULLMODE,
    D3DRS_FOGENABLE,
    D3DRS_FOGVERTEXMODE,
    D3DRS_LIGHTING,
    D3DRS_SPECULARENABLE,
    D3DSAMP_MAGFILTER,
    D3DSAMP_MINFILTER,
    D3DTA_DIFFUSE,
    D3DTA_TEXTURE,
    D3DTEXF_LINEAR,
    D3DTOP_DISABLE,
    D3DTOP_MODULATE,
    D3DTS_PROJECTION,
    D3DTS_VIEW,
    D3DTS_WORLD,
    D3DTSS_ALPHAOP,
    D3DTSS_COLORARG1,
    D3DTSS_COLORARG2,
    D3DTSS_COLOROP,
    D3DUSAGE_WRITEONLY,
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

    def extra_lights(self) -> None:
        """The point and spot lights of bench.c's draws scenes (copies of light 0 moved and retyped)."""
        dev = self.device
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

    def draws(self, frame: int, count: int) -> None:
        dev = self.device
        self.begin(frame)
        self.extra_lights()
        for i in range(count):
            dev.SetMaterial(self.materials[i % 35])
            dev.SetTransform(
                D3DTS_WORLD,
                D3DXMatrixTranslation((i % 32) / 8.0 - 2, (i // 32 % 32) / 8.0 - 2, float(i // 1024)),
            )
            self.box.DrawSubset(0)
        self.end()


TUT05_FVF = D3DFVF_XYZ | D3DFVF_DIFFUSE | D3DFVF_TEX1
BOX_FVF = D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_TEX1


def texels(size: int, pattern: int) -> np.ndarray:
    """(size, size) A8R8G8B8 DWORDs of texture ``pattern``, the texels benchmarks/bench.c's texel() makes."""
    x = np.arange(size)[None, :] * 64 // size
    y = np.arange(size)[:, None] * 64 // size
    r = (x * 255 // 63 + 64 * pattern) & 0xFF
    g = (y * 255 // 63) & 0xFF
    b = ((x ^ y) * 4 + 32 * pattern) & 0xFF
    return (0xFF000000 | (r << 16) | (g << 8) | b).astype(np.uint32)


def tut05_cylinder() -> np.ndarray:
    """The SDK Tut05 cylinder: 50 segments, (position, white diffuse, tu, tv) per vertex, as 6 DWORDs."""
    vertices = np.zeros((100, 6), np.float32)
    dwords = vertices.view(np.uint32)
    for i in range(50):
        theta = np.float32(2 * 3.14159265 * i / 49)
        for j, (y, tv) in enumerate(((-1.0, 1.0), (1.0, 0.0))):
            vertices[2 * i + j, :3] = (np.sin(theta), y, np.cos(theta))
            dwords[2 * i + j, 3] = 0xFFFFFFFF
            vertices[2 * i + j, 4:] = (i / 49.0, tv)
    return vertices


def textured_box() -> tuple[np.ndarray, np.ndarray]:
    """24 vertices (position, normal, tu, tv) and 36 indices of a 0.1 box, as bench.c builds it."""
    vertices = np.zeros((24, 8), np.float32)
    indices = np.zeros(36, np.uint16)
    for face in range(6):
        axis, sign = face // 2, 1.0 if face % 2 else -1.0
        for corner in range(4):
            u, v = float(corner in (1, 2)), float(corner >= 2)
            row = vertices[4 * face + corner]
            row[axis] = 0.05 * sign
            row[(axis + 1) % 3] = 0.1 * u - 0.05
            row[(axis + 2) % 3] = 0.1 * v - 0.05
            row[3 + axis] = sign
            row[6:] = (u, v)
        indices[6 * face : 6 * face + 6] = np.array([0, 1, 2, 0, 2, 3]) + 4 * face
    return vertices, indices


class TexturedScene(Scene):
    """bench.c's textured scenes (tut05, textured_draws, box_draws) on a d3d9emu device."""

    def __init__(self, width: int, height: int, backend: str | None = None) -> None:
        super().__init__(width, height, backend)
        dev = self.device
        cylinder = tut05_cylinder()
        self.tut05_vb = dev.CreateVertexBuffer(cylinder.nbytes, 0, TUT05_FVF, D3DPOOL_DEFAULT, None)
        self.tut05_vb.Lock(0, 0, 0).view(np.uint8)[:] = cylinder.view(np.uint8).reshape(-1)
        self.tut05_vb.Unlock()
        vertices, indices = textured_box()
        usage, pool = D3DUSAGE_WRITEONLY, D3DPOOL_MANAGED
        self.box_vb = dev.CreateVertexBuffer(vertices.nbytes, usage, BOX_FVF, pool, None)
        self.box_vb.Lock(0, 0, 0).view(np.uint8)[:] = vertices.view(np.uint8).reshape(-1)
        self.box_vb.Unlock()
        self.box_ib = dev.CreateIndexBuffer(indices.nbytes, usage, D3DFMT_INDEX16, pool, None)
        self.box_ib.Lock(0, 0, 0).view(np.uint8)[:] = indices.view(np.uint8)
        self.box_ib.Unlock()
        self.banana = self.make_texture(256, 0)
        self.textures = [self.make_texture(64, k) for k in range(4)]
        # The draws' world matrices are made once: bench.c makes them in nanoseconds, Python in microseconds.
        self.box_matrices = [
            D3DXMatrixTranslation((i % 32) / 8.0 - 2, (i // 32 % 32) / 8.0 - 2, 0.0) for i in range(1024)
        ]

    def make_texture(self, size: int, pattern: int) -> Any:
        texture = self.device.CreateTexture(size, size, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, None)
        locked = texture.LockRect(0, None, 0)
        locked.pBits[:, : 4 * size] = texels(size, pattern).view(np.uint8).reshape(size, 4 * size)
        texture.UnlockRect(0)
        return texture

    def tut05(self, frame: int) -> None:
        """The SDK's Render(): lighting off (as its InitD3D sets), the rotating world, the texture and its
        stage and sampler states, the cylinder from its vertex buffer."""
        dev = self.device
        dev.Clear(0, None, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xFF000000, 1.0, 0)
        dev.BeginScene()
        dev.SetRenderState(D3DRS_LIGHTING, 0)
        dev.SetTransform(D3DTS_WORLD, D3DXMatrixRotationX(frame * 16.0 / 1000))
        dev.SetTexture(0, self.banana)
        dev.SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_MODULATE)
        dev.SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TEXTURE)
        dev.SetTextureStageState(0, D3DTSS_COLORARG2, D3DTA_DIFFUSE)
        dev.SetTextureStageState(0, D3DTSS_ALPHAOP, D3DTOP_DISABLE)
        dev.SetSamplerState(0, D3DSAMP_MINFILTER, D3DTEXF_LINEAR)
        dev.SetSamplerState(0, D3DSAMP_MAGFILTER, D3DTEXF_LINEAR)
        dev.SetStreamSource(0, self.tut05_vb, 0, 24)
        dev.SetFVF(TUT05_FVF)
        dev.DrawPrimitive(D3DPT_TRIANGLESTRIP, 0, 2 * 50 - 2)
        self.end()

    def box_draws(self, frame: int, count: int, textured: bool = True, interval: int = 10) -> None:
        """``count`` lit boxes from one vertex buffer, SetMaterial + SetTransform each; when ``textured``,
        SetTexture among 4 textures every ``interval`` draws (0: one texture bound for the frame)."""
        dev = self.device
        self.begin(frame)
        self.extra_lights()
        dev.SetRenderState(D3DRS_LIGHTING, 1)
        dev.SetFVF(BOX_FVF)
        dev.SetStreamSource(0, self.box_vb, 0, 32)
        dev.SetIndices(self.box_ib)
        textures = self.textures
        dev.SetTexture(0, textures[0] if textured else None)
        change = interval if textured and interval > 0 else 0
        materials, matrices = self.materials, self.box_matrices
        for i in range(count):
            dev.SetMaterial(materials[i % 35])
            dev.SetTransform(D3DTS_WORLD, matrices[i % 1024])
            if change and i % change == 0:
                dev.SetTexture(0, textures[i // change % 4])
            dev.DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, 0, 24, 0, 12)
        self.end()


def emulator_frames(work: Callable[[int], None], frames: int, warmup: int) -> tuple[float, float]:
    """(median, fastest) ms of ``frames`` frames of ``work`` after ``warmup`` frames."""
    for f in range(warmup):
        work(f)
    times = []
    for f in range(frames):
        start = time.perf_counter()
        work(warmup + f)
        times.append(time.perf_counter() - start)
    return 1000.0 * statistics.median(times), 1000.0 * min(times)


def median_ms(work: Callable[[int], None], frames: int, warmup: int = 3) -> float:
    return emulator_frames(work, frames, warmup)[0]


PEER_SOURCE = Path(__file__).resolve().parents[2] / "benchmarks" / "bench.c"
PEER_SCENES_OF_THE_ORACLE = ("tut04", "draws")


def project_peer() -> str | None:
    """benchmarks/bench.c (the project's extended copy of the oracle's peer) built with mingw as the
    oracle's setup.sh builds bench.c, into benchmarks/build/ when the source is newer; None when this is
    not a checkout or mingw is missing."""
    if not PEER_SOURCE.exists():
        return None
    exe = PEER_SOURCE.parent / "build" / "bench.exe"
    if exe.exists() and exe.stat().st_mtime >= PEER_SOURCE.stat().st_mtime:
        return str(exe)
    gcc = shutil.which("x86_64-w64-mingw32-gcc")
    if gcc is None:
        return None
    exe.parent.mkdir(exist_ok=True)
    subprocess.run([gcc, "-O2", str(PEER_SOURCE), "-o", str(exe), "-ld3d9", "-ld3dx9"], check=True)
    return str(exe)


def peer_program(scene: str) -> str | None:
    """The native program that runs ``scene``: D3D9EMU_ORACLE_BENCH when set, else the project's peer,
    else (for the scenes it has) the oracle's bench.exe."""
    if "D3D9EMU_ORACLE_BENCH" in os.environ:
        return ORACLE_BENCH
    program = project_peer()
    if program is None and scene in PEER_SCENES_OF_THE_ORACLE and os.path.exists(ORACLE_BENCH):
        program = ORACLE_BENCH
    return program


# wined3d without its command-stream thread (CSMT), unless WINE_D3D_CONFIG is set (set it empty for Wine's
# default). Measured on this project's 2-core llvmpipe machine with wine 8.0: with CSMT a whole run of the
# same tut04 256x256 frame takes 0.4 ms or 6-37 ms per frame by chance (the thread competes with
# llvmpipe's for the cores), 1000 box draws 21.5 ms; without it 0.38-0.40 ms in 8 runs of 8, and 9.8 ms.
# The native side is then both steadier and faster: the harder baseline.
NATIVE_D3D_CONFIG = "csmt=0x0"


def native_config() -> str:
    """The wined3d configuration the native peer runs with (WINE_D3D_CONFIG)."""
    return os.environ.get("WINE_D3D_CONFIG", NATIVE_D3D_CONFIG)


def _peer_run(scene: str, args: list[str]) -> str | None:
    """The peer's stdout for ``scene`` run with ``args``, or None when wine or the program is missing."""
    wine = shutil.which("wine")
    program = peer_program(scene)
    if wine is None or program is None:
        return None
    env = dict(os.environ)
    env.setdefault("DISPLAY", ":77")
    env.setdefault("WINEPREFIX", str(oracle_dir() / "prefix"))
    env["WINEDEBUG"] = "-all"
    env.setdefault("WINE_D3D_CONFIG", NATIVE_D3D_CONFIG)
    # Files, not pipes: the first wine of a session starts Wine's services, which inherit the program's
    # stdout and stderr and keep a pipe open after it exits (communicate() then waits forever).
    with tempfile.TemporaryFile("w+") as stdout, tempfile.TemporaryFile("w+") as stderr:
        subprocess.run(
            [wine, program, scene, *args],
            stdin=subprocess.DEVNULL,
            stdout=stdout,
            stderr=stderr,
            text=True,
            env=env,
            timeout=600,
        )
        stdout.seek(0)
        stderr.seek(0)
        printed, errors = stdout.read(), stderr.read()
    if "ms_per_frame=" not in printed:
        raise RuntimeError(f"the native benchmark printed no time: {printed!r} {errors[-500:]!r}")
    return printed


def native_frames(
    scene: str, width: int, height: int, frames: int, draws: int = 1, interval: int = 10
) -> dict[str, float] | None:
    """One run of the native D3D9 peer (Wine's d3d9 on this llvmpipe): its ms per frame by statistic
    ("mean", and from the project's peer "median" and "min"), or None when wine or the program is missing.
    ``interval``: textured_draws' draws per texture change."""
    args = [str(width), str(height), str(frames), str(draws)]
    if scene not in PEER_SCENES_OF_THE_ORACLE:
        args += ["1", str(interval)]
    stdout = _peer_run(scene, args)
    if stdout is None:
        return None
    found = {
        name or "mean": float(value)
        for name, value in re.findall(r"(?:^|\s)(?:(median|min)_)?ms_per_frame=([0-9.]+)", stdout)
    }
    if "mean" not in found:
        raise RuntimeError(f"the native benchmark printed no ms_per_frame: {stdout!r}")
    return found


def native_picture(
    scene: str, width: int, height: int, frames: int, draws: int, interval: int
) -> np.ndarray | None:
    """The native peer's last frame (frame ``frames + 2``, after its 3 warm-up frames) as (h, w, 3) RGB."""
    if project_peer() is None:
        return None
    with tempfile.TemporaryDirectory() as folder:
        path = os.path.join(folder, "frame.bmp")
        windows_path = "Z:" + os.path.abspath(path).replace("/", "\\")
        args = [str(width), str(height), str(frames), str(draws), "1", str(interval), windows_path]
        if _peer_run(scene, args) is None:
            return None
        with Image.open(path) as image:
            return np.asarray(image.convert("RGB"))


PACKAGE_ROOT = Path(__file__).resolve().parents[2]


class PeerSkipped(Exception):
    """The PyOpenGL peer cannot run here (PyOpenGL, or a GL context with the fixed-function pipeline, is
    missing); the message says which."""


def parse_pyopengl(stdout: str) -> dict[str, dict[str, Any]]:
    """The PyOpenGL peer's lines, ``key=value ...`` each, by variant; PeerSkipped on its ``skipped=``."""
    runs: dict[str, dict[str, Any]] = {}
    for line in stdout.splitlines():
        fields = dict(item.split("=", 1) for item in line.split() if "=" in item)
        if "skipped" in fields:
            raise PeerSkipped(fields["skipped"].replace("_", " "))
        if "variant" in fields and "median_ms_per_frame" in fields:
            runs[fields["variant"]] = {
                key: value if key in ("scene", "variant", "size", "platform", "gl") else float(value)
                for key, value in fields.items()
            }
    if not runs:
        raise RuntimeError(f"the PyOpenGL peer printed no time: {stdout[-500:]!r}")
    return runs


def pyopengl_frames(scene: str, width: int, height: int, frames: int, draws: int = 1) -> dict[str, Any]:
    """One run of the PyOpenGL peer (d3d9emu/lab/pyopengl_peer.py, every variant in one fresh process, as
    the native peer runs in its own): its figures by variant (see parse_pyopengl)."""
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(PACKAGE_ROOT), env.get("PYTHONPATH")]))
    command = [sys.executable, "-m", "d3d9emu.lab.pyopengl_peer", scene, str(width), str(height)]
    out = subprocess.run(
        [*command, str(frames), str(draws)],
        stdin=subprocess.DEVNULL,
        capture_output=True,
        text=True,
        env=env,
        timeout=600,
    )
    if out.returncode != 0:
        raise RuntimeError(f"the PyOpenGL peer failed: {out.stderr[-800:]}")
    return parse_pyopengl(out.stdout)


def summarize_pyopengl(found: list[dict[str, Any]]) -> dict[str, Any]:
    """Runs of the PyOpenGL peer (pyopengl_frames' results) as one figure per variant, the median over
    the runs of each run's median frame, the fastest variant, and what its frame held (triangles, the
    covered fraction)."""
    variants = {
        name: statistics.median(run[name]["median_ms_per_frame"] for run in found) for name in found[0]
    }
    fastest = min(variants, key=variants.__getitem__)
    first = found[0][fastest]
    return {
        "variants_ms_per_frame": variants,
        "fastest": fastest,
        "ms_per_frame": variants[fastest],
        "best_ms_per_frame": min(run[fastest]["min_ms_per_frame"] for run in found),
        "triangles_per_frame": first["triangles_per_frame"],
        "covered": first["covered"],
        "platform": first["platform"],
        "gl": first["gl"].replace("_", " "),
    }


class GLPeer:
    """The PyOpenGL peer of one bench run: a call is one run (pyopengl_frames), None once the peer was
    skipped (the reason kept in ``skipped``)."""

    def __init__(self, enabled: bool = True) -> None:
        self.skipped: str | None = None if enabled else "not asked for"
        self.platform: str | None = None

    def __call__(
        self, scene: str, width: int, height: int, frames: int, draws: int = 1
    ) -> dict[str, Any] | None:
        if self.skipped is not None:
            return None
        try:
            found = pyopengl_frames(scene, width, height, frames, draws)
        except PeerSkipped as reason:
            self.skipped = str(reason)
            return None
        first = next(iter(found.values()))
        self.platform = f"{first['platform']}, GL {first['gl'].replace('_', ' ')}"
        return found


def read_back_rgb(scene: Scene) -> np.ndarray:
    """The scene's last read-back (the system-memory X8R8G8B8 surface) as (h, w, 3) RGB."""
    locked = scene.system.LockRect(None, 0)
    height = locked.pBits.shape[0]
    rgb = locked.pBits.reshape(height, -1, 4)[:, :, 2::-1].copy()
    scene.system.UnlockRect()
    return rgb


def picture_agreement(emulator: np.ndarray, peer: np.ndarray | None, tolerance: int = 8) -> float | None:
    """The fraction of pixels whose channels all lie within ``tolerance``/255 of the native frame's."""
    if peer is None:
        return None
    return float((np.abs(emulator.astype(int) - peer.astype(int)).max(axis=2) <= tolerance).mean())


@dataclasses.dataclass(frozen=True)
class Paired:
    """ms per frame of one workload on both sides: medians (of the runs' median frames) and bests (the
    fastest frame of all runs, the figure least disturbed by other work on the machine)."""

    emulator: float
    native: float | None
    emulator_best: float
    native_best: float | None


def alternating(
    work: Callable[[int], None],
    frames: int,
    peer: Callable[[], dict[str, float] | None] | None,
    runs: int = 3,
    warmup: int = 3,
) -> Paired:
    """``runs`` alternating measurements: the emulator over ``frames`` frames, then one native run
    (``peer``, a native_frames call), and again, so that both sides see the same machine load."""
    medians: list[float] = []
    best = math.inf
    natives: list[dict[str, float]] = []
    for _ in range(runs):
        median, fastest = emulator_frames(work, frames, warmup)
        medians.append(median)
        best = min(best, fastest)
        found = peer() if peer is not None else None
        if found is not None:
            natives.append(found)
    return Paired(
        statistics.median(medians),
        statistics.median(n["median"] for n in natives) if natives else None,
        best,
        min(n["min"] for n in natives) if natives else None,
    )


def set_texture_us(calls: int) -> float:
    """us per SetTexture call alone (alternating between two textures, no draw)."""
    scene = TexturedScene(64, 64)
    dev, first, second = scene.device, scene.textures[0], scene.textures[1]
    start = time.perf_counter()
    for _ in range(calls // 2):
        dev.SetTexture(0, first)
        dev.SetTexture(0, second)
    return 1e6 * (time.perf_counter() - start) / (2 * (calls // 2))


BOX_VARIANTS = {
    # name: (emulator box_draws arguments textured, interval; native scene, interval)
    "untextured": (False, 0, "box_draws", 0),
    "one_texture": (True, 0, "textured_draws", 0),
    "every_10": (True, 10, "textured_draws", 10),
    "every_draw": (True, 1, "textured_draws", 1),
}


def textured(
    quick: bool, with_native: bool = True, sizes: tuple[int, int, int] | None = None
) -> dict[str, Any]:
    """The textured rows: Tut05 at 640x480 (ms per frame) and lit box draws from one vertex buffer with a
    texture change every 10 draws, beside the same boxes untextured, with one texture and with a change
    every draw; per-draw costs are (frame - the frame with no draws) / draws, the bind cost per change is
    (change every draw - one texture) / draws, both from the fastest frames. Emulator and native
    alternate; the ms-per-frame rows are medians, with the fastest frames beside them.
    ``sizes``: (frames, draws per frame, runs) instead of the quick or full ones."""
    frames, count, runs = sizes or ((5, 100, 1) if quick else (20, 1000, 5))
    # One device per workload, as the peer runs each scene in its own process: tut05's stage and sampler
    # states must not reach the box draws.
    tut05, scene = TexturedScene(640, 480), TexturedScene(640, 480)

    Peer = Callable[[], dict[str, float] | None] | None

    def peer(name: str, draws: int = 1, interval: int = 10, n: int = frames) -> Peer:
        if not with_native:
            return None
        return lambda: native_frames(name, 640, 480, n, draws, interval)

    def ratio(emulator: float, peer: float | None) -> float | None:
        return emulator / peer if peer else None

    results: dict[str, Any] = {}
    tut05_frames = 20 if quick else 100
    t = alternating(tut05.tut05, tut05_frames, peer("tut05", n=tut05_frames), runs)
    results["tut05"] = {
        "emulator_ms_per_frame": t.emulator,
        "native_ms_per_frame": t.native,
        "ratio": ratio(t.emulator, t.native),
        "emulator_best_ms_per_frame": t.emulator_best,
        "native_best_ms_per_frame": t.native_best,
        "best_ratio": ratio(t.emulator_best, t.native_best),
    }
    frame_ms: dict[str, Paired] = {
        "empty": alternating(lambda f: scene.box_draws(f, 0, False), frames, peer("box_draws", 0), runs)
    }
    for name, (is_textured, interval, native_scene, native_interval) in BOX_VARIANTS.items():
        frame_ms[name] = alternating(
            lambda f, t=is_textured, i=interval: scene.box_draws(f, count, t, i),
            frames,
            peer(native_scene, count, native_interval),
            runs,
        )

    def per_draw(side: str) -> dict[str, float] | None:
        base = getattr(frame_ms["empty"], side)
        if base is None:
            return None
        costs = {}
        for name in BOX_VARIANTS:
            value = getattr(frame_ms[name], side)
            assert value is not None
            costs[f"{name}_us_per_draw"] = 1000 * (value - base) / count
        costs["bind_us_per_change"] = costs["every_draw_us_per_draw"] - costs["one_texture_us_per_draw"]
        # The target: a textured draw costs no more than an untextured draw plus the texture bind.
        costs["textured_minus_untextured_plus_bind_us"] = costs["every_10_us_per_draw"] - (
            costs["untextured_us_per_draw"] + costs["bind_us_per_change"] / 10
        )
        return costs

    d = frame_ms["every_10"]
    results[f"textured_draws_{count}"] = {
        "emulator_ms_per_frame": d.emulator,
        "native_ms_per_frame": d.native,
        "ratio": ratio(d.emulator, d.native),
        "emulator_best_ms_per_frame": d.emulator_best,
        "native_best_ms_per_frame": d.native_best,
        "best_ratio": ratio(d.emulator_best, d.native_best),
        "frame_ms": {name: dataclasses.asdict(p) for name, p in frame_ms.items()},
    }
    results["texture_draw_costs"] = {
        "draws_per_frame": count,
        # From the fastest frames: the per-draw differences are a few microseconds, below the noise of
        # medians when other work shares the machine.
        "emulator": per_draw("emulator_best"),
        "native": per_draw("native_best"),
        "emulator_set_texture_call_us": set_texture_us(2000 if quick else 20000),
    }
    if with_native:
        # The same picture on both sides (frame 5: the peer's last after 3 warm-up and 3 timed frames).
        tut05.tut05(5)
        results["tut05"]["pixels_within_8"] = picture_agreement(
            read_back_rgb(tut05), native_picture("tut05", 640, 480, 3, 1, 0)
        )
        scene.box_draws(5, count, True, 10)
        results[f"textured_draws_{count}"]["pixels_within_8"] = picture_agreement(
            read_back_rgb(scene), native_picture("textured_draws", 640, 480, 3, count, 10)
        )
    return results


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
    constants = dataclasses.replace(
        constants, **lights, fog_start=-1e30, fog_end=1e30, parts=(), batch=None, batch_index=0
    )
    return key, constants


def leaving_out(frames: int, mesh_triangles: int) -> dict[str, float]:
    """Time per frame with the shader specialised to the scene's key against one shader for everything."""
    results: dict[str, float] = {}
    tut04 = Scene(640, 480)
    mesh_scene, mesh, _ = mesh_frame(mesh_triangles)

    def everything(call: Any) -> Any:
        key, constants = _everything_key_and_constants(call)
        return dataclasses.replace(call, key=key, constants=constants)

    for name, scene, frame in (("tut04", tut04, tut04.tut04), ("mesh", mesh_scene, mesh)):
        specialised = median_ms(frame, frames)
        scene.device.emu.draw_rewriter = everything
        try:
            all_features = median_ms(frame, frames)
        finally:
            scene.device.emu.draw_rewriter = None
        results[f"{name}_specialised_ms"] = specialised
        results[f"{name}_everything_ms"] = all_features
        results[f"{name}_ratio"] = all_features / specialised
    return results


def reference_frame_ms(size: int, frames: int = 5) -> float:
    """ms per frame of the reference backend at ``size`` x ``size``: one lit triangle covering every pixel,
    cleared and read back each frame."""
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

    return median_ms(frame, frames, warmup=1)


def reference_megapixels(size: int) -> float:
    return size * size / 1e6 / (reference_frame_ms(size) / 1000.0)


def reference_scaling(sizes: tuple[int, ...]) -> list[dict[str, float]]:
    """The reference backend's cost per pixel at each size (the frame's fixed cost included)."""
    rows = []
    for size in sizes:
        ms = reference_frame_ms(size)
        rows.append(
            {
                "size": size,
                "ms_per_frame": ms,
                "megapixels_per_s": size * size / 1e3 / ms,
                "ns_per_pixel": 1e6 * ms / (size * size),
            }
        )
    return rows


@dataclasses.dataclass(frozen=True)
class Sides:
    """ms per frame of one workload on the emulator and both peers (None: the peer cannot run here):
    medians over the runs of each run's median frame, and the fastest frame of all runs on the emulator
    and the native side (the figures least disturbed by other work on the machine)."""

    emulator: float
    native: float | None
    gl: dict[str, Any] | None  # summarize_pyopengl's
    emulator_best: float
    native_best: float | None


def side_by_side(
    work: Callable[[int], None],
    frames: int,
    scene: str,
    size: tuple[int, int],
    draws: int,
    runs: int,
    gl_peer: GLPeer,
    with_native: bool = True,
    warmup: int = 3,
) -> Sides:
    """One workload on the three sides, ``runs`` times in turn (the emulator's ``work`` over ``frames``
    frames after ``warmup``, one native run of ``scene``, one PyOpenGL run), so that each side sees the
    same load on the machine. The native median is its mean where the program prints no median (the
    oracle's bench.exe)."""
    width, height = size
    emulator: list[float] = []
    best = math.inf
    natives: list[dict[str, float]] = []
    gls: list[dict[str, Any]] = []
    for _ in range(runs):
        median, fastest = emulator_frames(work, frames, warmup)
        emulator.append(median)
        best = min(best, fastest)
        found = native_frames(scene, width, height, frames, draws) if with_native else None
        if found is not None:
            natives.append(found)
        gl = gl_peer(scene, width, height, frames, draws)
        if gl is not None:
            gls.append(gl)
    return Sides(
        statistics.median(emulator),
        statistics.median(n.get("median", n["mean"]) for n in natives) if natives else None,
        summarize_pyopengl(gls) if gls else None,
        best,
        min(n["min"] for n in natives) if natives and all("min" in n for n in natives) else None,
    )


def ratio(emulator: float | None, peer: float | None) -> float | None:
    return emulator / peer if emulator is not None and peer else None


def scaling_row(sides: Sides) -> dict[str, Any]:
    """One row of a scaling table: ms per frame of each side and the ratios, of medians and of the
    fastest frames."""
    gl = sides.gl or {}
    return {
        "emulator_ms_per_frame": sides.emulator,
        "native_ms_per_frame": sides.native,
        "ratio": ratio(sides.emulator, sides.native),
        "pyopengl_ms_per_frame": gl.get("ms_per_frame"),
        "pyopengl_variant": gl.get("fastest"),
        "pyopengl_ratio": ratio(sides.emulator, gl.get("ms_per_frame")),
        "emulator_best_ms_per_frame": sides.emulator_best,
        "native_best_ms_per_frame": sides.native_best,
        "pyopengl_best_ms_per_frame": gl.get("best_ms_per_frame"),
        "best_ratio": ratio(sides.emulator_best, sides.native_best),
        "pyopengl_best_ratio": ratio(sides.emulator_best, gl.get("best_ms_per_frame")),
    }


def draw_scaling(
    counts: tuple[int, ...], runs: int, gl_peer: GLPeer, with_native: bool = True
) -> list[dict[str, Any]]:
    """The draws scene at 640x480 with each of ``counts`` draws per frame, ms per frame of the emulator,
    the native peer and the PyOpenGL peer's fastest variant (see side_by_side)."""
    scene = Scene(640, 480)
    rows = []
    for count in counts:
        frames = max(5, min(20, 20_000 // count))
        sides = side_by_side(
            lambda f, n=count: scene.draws(f, n),
            frames,
            "draws",
            (640, 480),
            count,
            runs,
            gl_peer,
            with_native,
        )
        rows.append({"draws": count, **scaling_row(sides)})
    return rows


def pixel_scaling(
    sizes: tuple[int, ...], frames: int, runs: int, gl_peer: GLPeer, with_native: bool = True
) -> list[dict[str, Any]]:
    """tut04 at ``size`` x ``size`` for each of ``sizes``, the three sides as in draw_scaling, and the cost
    per pixel (the frame's fixed cost included)."""
    rows = []
    for size in sizes:
        scene = Scene(size, size)
        sides = side_by_side(scene.tut04, frames, "tut04", (size, size), 1, runs, gl_peer, with_native)
        del scene
        row = scaling_row(sides)
        pixels = size * size
        row["emulator_ns_per_pixel"] = 1e6 * sides.emulator / pixels
        row["native_ns_per_pixel"] = 1e6 * sides.native / pixels if sides.native else None
        rows.append({"size": size, **row})
    return rows


def load_average() -> float | None:
    """The machine's load over the last minute (other work on it disturbs the native peer most)."""
    return os.getloadavg()[0] if hasattr(os, "getloadavg") else None


def run(quick: bool, with_pyopengl: bool = True) -> dict[str, Any]:
    frames = 20 if quick else 100
    runs = 1 if quick else 3
    gl_peer = GLPeer(with_pyopengl)
    results: dict[str, Any] = {}
    scene = Scene(640, 480)
    results["backend"] = scene.device.emu.backend
    results["load_average_at_start"] = load_average()
    results["native_d3d_config"] = native_config()
    t = side_by_side(scene.tut04, frames, "tut04", (640, 480), 1, runs, gl_peer)
    results["tut04"] = {
        "emulator_ms_per_frame": t.emulator,
        "native_ms_per_frame": t.native,
        "ratio": ratio(t.emulator, t.native),
        **pyopengl_fields(t.emulator, t.gl, 1),
        "fastest_frames": scaling_row(t),
    }
    for count in (10, 1000) if not quick else (10, 100):
        d = side_by_side(
            lambda f, n=count: scene.draws(f, n),
            5 if quick else 20,
            "draws",
            (640, 480),
            count,
            runs,
            gl_peer,
        )
        results[f"draws_{count}"] = {
            "emulator_us_per_draw": 1000 * d.emulator / count,
            "native_us_per_draw": 1000 * d.native / count if d.native else None,
            "ratio": ratio(d.emulator, d.native),
            **pyopengl_fields(d.emulator, d.gl, count),
            "fastest_frames": scaling_row(d),
        }
    results["first_frame_s"] = first_frame_seconds()
    results["state_churn"] = state_churn(40 if quick else 400)
    results["big_mesh"] = big_mesh(20_000 if quick else 1_000_000)
    results["leaving_out"] = leaving_out(5 if quick else 30, 20_000 if quick else 1_000_000)
    results["reference_megapixels_per_s"] = reference_megapixels(128 if quick else 512)
    results.update(textured(quick))
    results["scaling_draws"] = draw_scaling(
        (1, 10, 100) if quick else (1, 10, 100, 1000, 10_000), runs, gl_peer
    )
    sizes = (128, 256) if quick else (128, 256, 512, 1024, 2048)
    results["scaling_pixels"] = pixel_scaling(sizes, 10 if quick else 20, runs, gl_peer)
    results["reference_scaling"] = reference_scaling((32, 64, 128) if quick else (128, 256, 512, 1024))
    results["pyopengl"] = {"skipped": gl_peer.skipped, "platform": gl_peer.platform}
    results["load_average_at_end"] = load_average()
    return results


def pyopengl_fields(emulator_ms: float, gl: dict[str, Any] | None, draws: int) -> dict[str, Any]:
    """A main-table row's PyOpenGL figures: its fastest variant per frame (or per draw when ``draws`` > 1),
    every variant's, and the emulator's ratio to the fastest."""
    if gl is None:
        return {}
    unit, scale = ("us_per_draw", 1000 / draws) if draws > 1 else ("ms_per_frame", 1.0)
    return {
        f"pyopengl_{unit}": scale * gl["ms_per_frame"],
        "pyopengl_ratio": emulator_ms / gl["ms_per_frame"],
        "pyopengl_variant": gl["fastest"],
        f"pyopengl_variants_{unit}": {k: scale * v for k, v in gl["variants_ms_per_frame"].items()},
        "pyopengl_triangles_per_frame": gl["triangles_per_frame"],
        "pyopengl_covered": gl["covered"],
    }


def table(results: dict[str, Any]) -> str:
    fmt = format_number

    def gl_cells(row: dict[str, Any], unit: str) -> str:
        value = row.get(f"pyopengl_{unit}")
        if value is None:
            return "| | |"
        return f"| {fmt(value)} ({row['pyopengl_variant']}) | {fmt(row['pyopengl_ratio'])} |"

    lines = [f"backend: {results['backend']}"]
    if results.get("load_average_at_start") is not None:
        start, end = results["load_average_at_start"], results.get("load_average_at_end")
        lines.append(
            f"load average (1 min) at the start / end: {start:.2f} / {fmt(end)} on {os.cpu_count()} CPUs "
            "(other work disturbs the native peer most)"
        )
    if results.get("native_d3d_config") is not None:
        lines.append(f"native peer: Wine's d3d9 with WINE_D3D_CONFIG={results['native_d3d_config']!r}")
    lines += [
        "",
        "| workload | emulator | native | ratio | PyOpenGL (fastest) | ratio |",
        "| --- | --- | --- | --- | --- | --- |",
    ]
    t = results["tut04"]
    lines.append(
        f"| tut04 640x480, ms/frame | {fmt(t['emulator_ms_per_frame'])} | {fmt(t['native_ms_per_frame'])} "
        f"| {fmt(t['ratio'])} {gl_cells(t, 'ms_per_frame')}"
    )
    for key in [k for k in results if k.startswith("draws_")]:
        d = results[key]
        lines.append(
            f"| {key.split('_')[1]} draws/frame, us/draw | {fmt(d['emulator_us_per_draw'])} "
            f"| {fmt(d['native_us_per_draw'])} | {fmt(d['ratio'])} {gl_cells(d, 'us_per_draw')}"
        )
    lines.append(f"| first frame (import to PNG), s | {fmt(results['first_frame_s'])} | | | | |")
    c = results["state_churn"]
    lines.append(f"| state churn: compilations after warm-up | {c['compilations_after_warmup']:g} | | | | |")
    lines.append(
        f"| state churn: us/draw with a key change / same key | {fmt(c['us_per_draw_with_key_change'])} / "
        f"{fmt(c['us_per_draw_same_key'])} | | | | |"
    )
    b = results["big_mesh"]
    lines.append(
        f"| big mesh ({b['triangles']:.0f} triangles), ms/frame | {fmt(b['ms_per_frame'])} | | | | |"
    )
    lines.append(f"| reference backend, Mpixel/s | {fmt(results['reference_megapixels_per_s'])} | | | | |")
    o = results["leaving_out"]
    for name, label in (("tut04", "tut04 frame"), ("mesh", f"{b['triangles']:.0f}-triangle mesh frame")):
        lines.append(
            f"| {label}: one shader for everything / specialised, ms | {fmt(o[name + '_everything_ms'])} / "
            f"{fmt(o[name + '_specialised_ms'])} | | {fmt(o[name + '_ratio'])} | | |"
        )
    lines += pyopengl_table(results)
    if "tut05" in results:
        lines += ["", *textured_table(results)]
    lines += scaling_tables(results)
    return "\n".join(lines)


def pyopengl_table(results: dict[str, Any]) -> list[str]:
    """The PyOpenGL peer's variants for the rows it ran, or why it did not run."""
    peer = results.get("pyopengl") or {}
    if peer.get("skipped"):
        return ["", f"PyOpenGL peer skipped: {peer['skipped']}."]
    rows = [(k, results[k]) for k in ("tut04", *[k for k in results if k.startswith("draws_")])]
    rows = [(k, r) for k, r in rows if "pyopengl_variant" in r]
    if not rows:
        return []
    fmt = format_number
    lines = [
        "",
        f"PyOpenGL peer ({peer.get('platform')}), its variants (d3d9emu/lab/pyopengl_peer.py):",
        "",
        "| workload | arrays | lists | raw | triangles/frame | pixels covered |",
        "| --- | --- | --- | --- | --- | --- |",
    ]
    for key, row in rows:
        unit, label = (
            ("ms_per_frame", "tut04 640x480, ms/frame")
            if key == "tut04"
            else (
                "us_per_draw",
                f"{key.split('_')[1]} draws/frame, us/draw",
            )
        )
        variants = row[f"pyopengl_variants_{unit}"]
        cells = " | ".join(fmt(variants.get(name)) for name in ("arrays", "lists", "raw"))
        triangles, covered = row["pyopengl_triangles_per_frame"], row["pyopengl_covered"]
        lines.append(f"| {label} | {cells} | {triangles:g} | {fmt(covered)} |")
    return lines


def scaling_tables(results: dict[str, Any]) -> list[str]:
    """How the cost grows with draws per frame and with pixels, and the reference backend per pixel."""
    fmt = format_number
    lines: list[str] = []

    def sides(row: dict[str, Any]) -> str:
        gl = row["pyopengl_ms_per_frame"]
        gl_cell = f"{fmt(gl)} ({row['pyopengl_variant']})" if gl is not None else fmt(None)
        return (
            f"{fmt(row['emulator_ms_per_frame'])} | {fmt(row['native_ms_per_frame'])} | {fmt(row['ratio'])} "
            f"| {gl_cell} | {fmt(row['pyopengl_ratio'])} "
            f"| {fmt(row.get('best_ratio'))} / {fmt(row.get('pyopengl_best_ratio'))}"
        )

    if results.get("scaling_draws"):
        lines += [
            "",
            "Draws per frame (the draws scene at 640x480), ms/frame, median frames:",
            "",
            "| draws/frame | emulator | native | ratio | PyOpenGL (fastest) | ratio "
            "| ratios of the fastest frames, native / PyOpenGL | emulator us/draw | native us/draw |",
            "| --- | --- | --- | --- | --- | --- | --- | --- | --- |",
        ]
        for row in results["scaling_draws"]:
            n, native_ms = row["draws"], row["native_ms_per_frame"]
            lines.append(
                f"| {n} | {sides(row)} | {fmt(1000 * row['emulator_ms_per_frame'] / n)} "
                f"| {fmt(1000 * native_ms / n if native_ms else None)} |"
            )
    if results.get("scaling_pixels"):
        lines += [
            "",
            "Pixels (tut04 at size x size), ms/frame, median frames:",
            "",
            "| size | emulator | native | ratio | PyOpenGL (fastest) | ratio "
            "| ratios of the fastest frames, native / PyOpenGL | emulator ns/pixel | native ns/pixel |",
            "| --- | --- | --- | --- | --- | --- | --- | --- | --- |",
        ]
        for row in results["scaling_pixels"]:
            lines.append(
                f"| {row['size']}x{row['size']} | {sides(row)} | {fmt(row['emulator_ns_per_pixel'])} "
                f"| {fmt(row['native_ns_per_pixel'])} |"
            )
    if results.get("reference_scaling"):
        lines += [
            "",
            "Reference backend (one lit triangle covering every pixel, cleared and read back):",
            "",
            "| size | ms/frame | Mpixel/s | ns/pixel |",
            "| --- | --- | --- | --- |",
        ]
        for row in results["reference_scaling"]:
            size, ms, rate = row["size"], row["ms_per_frame"], row["megapixels_per_s"]
            lines.append(f"| {size}x{size} | {fmt(ms)} | {fmt(rate)} | {fmt(row['ns_per_pixel'])} |")
    return lines


def textured_table(results: dict[str, Any]) -> list[str]:
    fmt = format_number
    lines = ["| textured workload | emulator | native | ratio |", "| --- | --- | --- | --- |"]
    c = results["texture_draw_costs"]
    count = c["draws_per_frame"]
    for row, label in (
        (results["tut05"], "tut05 640x480"),
        (results[f"textured_draws_{count}"], f"{count} textured box draws/frame (SetTexture every 10)"),
    ):
        lines.append(
            f"| {label}, ms/frame | {fmt(row['emulator_ms_per_frame'])} | {fmt(row['native_ms_per_frame'])} "
            f"| {fmt(row['ratio'])} |"
        )
        lines.append(
            f"| {label}, fastest frame, ms | {fmt(row['emulator_best_ms_per_frame'])} "
            f"| {fmt(row['native_best_ms_per_frame'])} | {fmt(row['best_ratio'])} |"
        )
    emu, nat = c["emulator"] or {}, c["native"] or {}
    for key, label in (
        ("untextured_us_per_draw", "untextured box draw"),
        ("one_texture_us_per_draw", "textured box draw, one texture"),
        ("every_10_us_per_draw", "textured box draw, SetTexture every 10"),
        ("every_draw_us_per_draw", "textured box draw, SetTexture every draw"),
        ("bind_us_per_change", "texture bind (every draw - one texture)"),
        ("textured_minus_untextured_plus_bind_us", "every-10 draw - (untextured + bind / 10)"),
    ):
        e, n = emu.get(key), nat.get(key)
        ratio = e / n if e is not None and n and key != "textured_minus_untextured_plus_bind_us" else None
        lines.append(f"| {label}, us/draw (fastest frames) | {fmt(e)} | {fmt(n)} | {fmt(ratio)} |")
    lines.append(f"| SetTexture call alone, us | {fmt(c['emulator_set_texture_call_us'])} | | |")
    for name, row in (("tut05", results["tut05"]), ("textured draws", results[f"textured_draws_{count}"])):
        if row.get("pixels_within_8") is not None:
            agreement = fmt(row["pixels_within_8"])
            lines.append(f"| {name}: pixels within 8/255 of the native frame | {agreement} | | |")
    return lines


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m d3d9emu.lab.bench", description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="small sizes (CI): runs, asserts nothing")
    parser.add_argument("--json", default=None, help="also write the results as JSON here")
    parser.add_argument(
        "--no-pyopengl",
        action="store_true",
        help="leave out the PyOpenGL peer (d3d9emu/lab/pyopengl_peer.py)",
    )
    args = parser.parse_args(argv)
    results = run(args.quick, with_pyopengl=not args.no_pyopengl)
    print(table(results))
    if args.json:
        with open(args.json, "w", encoding="utf-8") as out:
            json.dump(results, out, indent=2)
    return 0


if __name__ == "__main__":
    sys.exit(main())
