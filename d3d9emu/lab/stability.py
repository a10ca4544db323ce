"""The stability catalogue: stiff and extreme inputs rendered on the GL and the float64 reference backend.

Each ``Case`` sets up a device and draws with one *stiff input* (the value a term is most sensitive to:
a specular power, a distance to a light, a cone angle, a fog distance, a depth separation). For every
case ``run_case`` measures

- the GL backend's error against the reference (max per-channel difference in 1/255, and the share of
  pixels within 1/255),
- the reference's own sensitivity: how much its float64 output (vertex colours and fog, and the image)
  changes when the stiff input changes by a relative 1e-6 either way; a large value means the case is
  ill-conditioned in itself and no float32 renderer can be expected to agree closely,
- the time per frame of each backend,
- that nothing is NaN or Inf where the inputs are finite: in the uniforms the GL backend uploads, in the
  reference's vertex outputs and in the GL vertex stage's outputs (captured by transform feedback),
- pass or fail against the case's tolerance, and, where real D3D9 defines the result, that result.

``python -m d3d9emu.lab.stability`` prints the table and writes docs/stability.md.
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import os
import platform
import statistics
import sys
import time
import warnings
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from ..constants import F2DW
from ..d3dx.math import (
    D3DXVECTOR3,
    D3DXMatrixLookAtLH,
    D3DXMatrixMultiply,
    D3DXMatrixPerspectiveFovLH,
    D3DXMatrixRotationX,
    D3DXMatrixScaling,
    D3DXMatrixTranslation,
)
from ..ffp.constants import FFConstants
from ..ffp.drawcall import DrawCall
from ..ffp.glsl import stage_uniforms, uniform_declarations, vertex_shader
from ..ffp.key import FogSource
from ..fvf import PositionKind
from ..headless import headless_device

D3DFMT_X8R8G8B8, D3DFMT_D24S8 = 22, 75
CLEAR_TARGET_ZBUFFER = 3
FVF_XYZ, FVF_XYZRHW, FVF_NORMAL, FVF_DIFFUSE, FVF_SPECULAR = 0x002, 0x004, 0x010, 0x040, 0x080
PT_TRIANGLELIST, PT_TRIANGLESTRIP = 4, 5
INDEX16 = 101
TS_VIEW, TS_PROJECTION, TS_WORLD = 2, 3, 256
LIGHT_POINT, LIGHT_SPOT, LIGHT_DIRECTIONAL = 1, 2, 3
RS_ZENABLE, RS_CULLMODE, RS_ZFUNC, RS_FOGENABLE, RS_SPECULARENABLE, RS_FOGCOLOR = 7, 22, 23, 28, 29, 34
RS_FOGTABLEMODE, RS_FOGSTART, RS_FOGEND, RS_FOGDENSITY = 35, 36, 37, 38
RS_LIGHTING, RS_AMBIENT, RS_FOGVERTEXMODE, RS_LOCALVIEWER, RS_NORMALIZENORMALS = 137, 139, 140, 142, 143
FOG_EXP, FOG_EXP2, FOG_LINEAR = 1, 2, 3
FLT_MAX = float(np.finfo(np.float32).max)
RELATIVE_STEP = 1e-6
SIZE = 48


# --- the catalogue's vocabulary -------------------------------------------------------------------
@dataclass(frozen=True)
class Tolerance:
    """GL against the reference: ``share`` of the pixels within ``level``/255, none beyond ``max_level``."""

    level: int
    share: float
    max_level: int
    why: str

    def holds(self, diff: np.ndarray) -> bool:
        return bool((diff <= self.level).mean() >= self.share and diff.max(initial=0) <= self.max_level)

    def text(self) -> str:
        return f"{self.share:.0%} <= {self.level}, max {self.max_level}"


ROUNDING = Tolerance(
    1,
    0.99,
    2,
    "well-conditioned: float32 against float64 moves a colour by far less than 1/255, so only 8-bit "
    "rounding ties differ (by 1)",
)
EDGES = Tolerance(
    1,
    0.98,
    255,
    "well-conditioned colours; triangle edges of extreme geometry may land a pixel centre differently "
    "(float32 clip coordinates against float64), up to 2% of the pixels",
)


Draw = Callable[[Any, float], None]
Check = Callable[[np.ndarray], str | None]


@dataclass(frozen=True)
class Case:
    """One extreme input: ``draw(device, x)`` sets up the state and draws, ``x`` being the stiff input."""

    name: str
    group: str
    stiff: str
    value: float
    draw: Draw
    tolerance: Tolerance = ROUNDING
    perturb: bool = True
    # What real D3D9 defines for this input: a check of the image (None when it holds), and the rule.
    d3d9: Check | None = None
    d3d9_rule: str = ""
    # Why GL may differ from the reference beyond rounding here (documented divergence).
    divergence: str = ""
    # NaN/Inf cases: the clean draw that must come out unchanged, and the mask of pixels it owns.
    clean: Draw | None = None
    clean_mask: Callable[[int, int], np.ndarray] | None = None
    # Large-coordinate cases: the same scene at the origin, which the image must match.
    same_as: Draw | None = None
    nonfinite_inputs: bool = False
    # False where only part of the image is defined (the rest is decided by rounding): no golden image.
    golden: bool = True


@dataclass
class Row:
    """What ``run_case`` measured for one case."""

    case: Case
    gl_max: int = 0
    gl_within: float = 1.0
    sensitivity: float = 0.0  # max change of the reference's float output (1/255) for a relative 1e-6
    sensitivity_pixels: float = 0.0  # share of pixels whose 8-bit value changed
    gl_ms: float = 0.0
    reference_ms: float = 0.0
    finite: bool = True
    within_tolerance: bool = True
    d3d9_ok: bool | None = None
    problems: list[str] = field(default_factory=list)

    @property
    def passed(self) -> bool:
        return not self.problems


# --- devices, frames and recorded draws -----------------------------------------------------------
def make_device(backend: str, size: int = SIZE) -> Any:
    return headless_device(size, size, backend)


def frame(device: Any, draw: Draw, x: float, clear: int = 0xFF202040) -> np.ndarray:
    """Clears, draws one scene with stiff input ``x`` and reads the (H, W, 3) image back."""
    device.Clear(0, None, CLEAR_TARGET_ZBUFFER, clear, 1.0, 0)
    device.BeginScene()
    draw(device, x)
    device.EndScene()
    return device.GetRenderTarget(0).to_array()[:, :, :3]


def render(backend: str, draw: Draw, x: float, size: int = SIZE) -> tuple[np.ndarray, list[DrawCall]]:
    """The image of ``draw`` at ``x`` on a fresh device of ``backend``, and its draw calls."""
    device = make_device(backend, size)
    try:
        with device.emu.recorded_draws() as calls:
            image = frame(device, draw, x)
        return image, calls
    finally:
        device.Release()


def image_diff(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Per-pixel max channel difference in 1/255."""
    return np.abs(a.astype(np.int16) - b.astype(np.int16)).max(axis=2)


# --- float outputs of the reference and the GL vertex stage ----------------------------------------
def reference_outputs(call: DrawCall, saturated: bool = True) -> dict[str, np.ndarray]:
    """The reference vertex stage's float64 outputs of a recorded draw: colours, fog and clip position."""
    from ..backends.reference.vertex import process_vertices

    with np.errstate(all="ignore"):
        out = process_vertices(
            call.key, call.constants, call.layout, call.vertices, call.stride, call.vertex_count, saturated
        )
    result = {"color0": out.color0, "color1": out.color1, "clip": out.clip}
    if out.fog is not None:
        result["fog"] = out.fog[:, None]
    return result


def finite_input_vertices(call: DrawCall) -> np.ndarray:
    """Which vertices of a draw have only finite position and normal data."""
    from ..backends.reference.vertex import decode_vertices

    data = decode_vertices(call.layout, call.vertices, call.stride, call.vertex_count)
    ok = np.isfinite(data.positions).all(axis=1)
    if data.normals is not None:
        ok &= np.isfinite(data.normals).all(axis=1)
    return ok


def float32_range_vertices(call: DrawCall) -> np.ndarray:
    """Which vertices a float32 pipeline can transform without overflow: every product of a position
    or normal component with a matrix entry, and the clip position, stay below FLT_MAX / 4."""
    from ..backends.reference.vertex import decode_vertices

    data = decode_vertices(call.layout, call.vertices, call.stride, call.vertex_count)
    limit = FLT_MAX / 4
    with np.errstate(all="ignore"):
        if call.key.transformed:
            ok = np.abs(data.positions).max(axis=1) < limit
            clip = reference_outputs(call)["clip"]
            return ok & (np.abs(clip).max(axis=1) < limit)
        ok = np.ones(call.vertex_count, dtype=bool)
        for matrix in (call.constants.world_view, call.constants.world_view_projection):
            ok &= (np.abs(data.positions[:, :, None] * matrix[None]).max(axis=(1, 2))) < limit
        if data.normals is not None:
            ok &= (
                np.abs(data.normals[:, :, None] * call.constants.normal_matrix[None]).max(axis=(1, 2))
            ) < limit
    return ok


def constants_finite(constants: FFConstants) -> bool:
    """True when every number prepared for the draw is finite in float32 (as the GL uniforms hold it):
    a World x View of a 1e30 scale and a 1e30 translation is finite in float64 and overflows float32,
    in real D3D9 as here."""

    def ok(value: Any) -> bool:
        with np.errstate(invalid="ignore"):
            return bool((np.abs(np.asarray(value, dtype=np.float64)) <= FLT_MAX).all())

    for f in dataclasses.fields(constants):
        value = getattr(constants, f.name)
        if f.name == "parts":
            continue  # bookkeeping of the constants cache, not numbers
        if isinstance(value, list):
            if not all(ok(getattr(light, lf.name)) for light in value for lf in dataclasses.fields(light)):
                return False
        elif not ok(value):
            return False
    return True


def uniform_problems(call: DrawCall) -> list[str]:
    """Uniforms of the draw that would upload a NaN or an Inf (only meaningful for finite inputs)."""
    from ..backends.gl.backend import uniform_bytes

    bad = []
    for name, glsl_type, count in uniform_declarations(call.key):
        data = np.frombuffer(uniform_bytes(name, glsl_type, count, call.constants), dtype=np.uint8)
        values = data.view(np.int32) if glsl_type == "int" else data.view(np.float32)
        if not np.isfinite(values.astype(np.float64)).all():
            bad.append(name)
    return bad


class GLVertexProbe:
    """Runs the GL vertex stage of a draw with transform feedback and returns its float outputs."""

    def __init__(self, backend: Any) -> None:
        self.ctx = backend.ctx
        self.programs: dict[Any, tuple[Any, list[str]]] = {}
        self.scratch = self.ctx.framebuffer([self.ctx.renderbuffer((1, 1))])

    def _program(self, call: DrawCall, saturated: bool) -> tuple[Any, list[str]]:
        cached = self.programs.get((call.key, saturated))
        if cached is None:
            varyings = ["gl_Position", "color0", "color1"]
            if call.key.fog_source in (
                FogSource.SPECULAR_ALPHA,
                FogSource.VERTEX_DEPTH,
                FogSource.VERTEX_RANGE,
            ):
                varyings.append("fog_factor")
            # unsaturated: the lit colours as summed, before saturate() would turn a NaN into 0
            source = vertex_shader(call.key, saturate_colors=saturated)
            program = self.ctx.program(vertex_shader=source, varyings=varyings)
            cached = self.programs[(call.key, saturated)] = (program, varyings)
        return cached

    def outputs(self, call: DrawCall, saturated: bool = True) -> dict[str, np.ndarray]:
        import moderngl

        from ..backends.gl.backend import uniform_bytes

        program, varyings = self._program(call, saturated)
        vertex_uniforms = stage_uniforms(call.key, "vertex")
        for name, glsl_type, count in uniform_declarations(call.key):
            if name in vertex_uniforms and name in program:
                program[name].write(uniform_bytes(name, glsl_type, count, call.constants))
        n, stride, layout = call.vertex_count, call.stride, call.layout
        data = np.zeros(n * stride, dtype=np.uint8)
        raw = np.asarray(call.vertices, dtype=np.uint8).reshape(-1)[: n * stride]
        data[: raw.size] = raw
        vbo = self.ctx.buffer(data.tobytes())
        widths = {"gl_Position": 4, "color0": 4, "color1": 4, "fog_factor": 1}
        total = sum(widths[v] for v in varyings)
        out = self.ctx.buffer(reserve=max(n, 1) * total * 4)
        vao = self.ctx.vertex_array(program, [])
        try:
            formats = {
                "in_position": ("4f" if layout.position_kind is PositionKind.XYZRHW else "3f", 0),
                "in_normal": ("3f", layout.normal),
                "in_diffuse": ("4f1", layout.diffuse),
                "in_specular": ("4f1", layout.specular),
            }
            for name, (fmt, offset) in formats.items():
                if name in program:
                    location = program[name].location  # type: ignore[union-attr]
                    vao.bind(location, "f", vbo, fmt, offset=offset, stride=stride)
            previous = self.ctx.fbo
            self.scratch.use()
            try:
                vao.transform(out, mode=moderngl.POINTS, vertices=n)
            finally:
                if previous is not None:
                    previous.use()
            values = np.frombuffer(out.read(), dtype=np.float32).reshape(max(n, 1), total)[:n]
        finally:
            vao.release()
            vbo.release()
            out.release()
        result, column = {}, 0
        for name in varyings:
            result[name.replace("gl_Position", "clip").replace("fog_factor", "fog")] = values[
                :, column : column + widths[name]
            ].astype(np.float64)
            column += widths[name]
        return result


def _not_nan(values: np.ndarray) -> np.ndarray:
    return ~np.isnan(values)


def nonfinite_problems(calls: Sequence[DrawCall], probe: GLVertexProbe | None) -> list[str]:
    """NaN or Inf in uniforms, reference outputs or GL vertex outputs of draws with finite inputs (whose
    transformation stays within the float32 range: beyond it any float32 pipeline overflows)."""
    problems = []
    for i, call in enumerate(calls):
        if not constants_finite(call.constants):
            continue
        bad = uniform_problems(call)
        if bad:
            problems.append(f"draw {i}: non-finite uniforms {', '.join(bad)}")
        ok = finite_input_vertices(call) & float32_range_vertices(call)
        stages = [("reference", reference_outputs(call), np.isfinite)]
        stages.append(("reference before saturation", reference_outputs(call, False), _not_nan))
        if probe is not None and not call.key.per_pixel:
            stages.append(("GL", probe.outputs(call), np.isfinite))
            stages.append(("GL before saturation", probe.outputs(call, False), _not_nan))
        for stage, outputs, good in stages:
            for name, values in outputs.items():
                bad_rows = ~good(values[ok]).all(axis=1)
                if bad_rows.any():
                    what = "NaN" if good is _not_nan else "NaN or Inf"
                    problems.append(f"draw {i}: {stage} {name}: {what} at {int(bad_rows.sum())} vertices")
    return problems


def sensitivity(draw: Draw, x: float, size: int = SIZE) -> tuple[float, float]:
    """(max float output change in 1/255, share of pixels changed) of the reference for x -> x(1 +- 1e-6).

    The float output is the vertex stage's colours and fog factor; an input of 0 moves by +-1e-6.
    """
    base_image, base_calls = render("reference", draw, x, size)
    base = [reference_outputs(c) for c in base_calls]
    worst, pixels = 0.0, 0.0
    for sign in (1.0, -1.0):
        moved = x * (1.0 + sign * RELATIVE_STEP) if x != 0.0 else sign * RELATIVE_STEP
        image, calls = render("reference", draw, moved, size)
        pixels = max(pixels, float((image_diff(image, base_image) > 0).mean()))
        moved_levels = float(image_diff(image, base_image).max(initial=0))
        if moved_levels > 1:  # a single level is a pixel sitting on an 8-bit rounding tie
            worst = max(worst, moved_levels)
        for before, call in zip(base, calls, strict=False):
            after = reference_outputs(call)
            for name in ("color0", "color1", "fog"):
                if name in before and name in after and before[name].shape == after[name].shape:
                    a, b = before[name], after[name]
                    finite = np.isfinite(a) & np.isfinite(b)
                    if finite.any():
                        worst = max(worst, 255.0 * float(np.abs(a - b)[finite].max()))
    return worst, pixels


def _timed(backend: str, draw: Draw, x: float, repeats: int, size: int = SIZE) -> tuple[float, np.ndarray]:
    device = make_device(backend, size)
    try:
        image = frame(device, draw, x)  # the first frame compiles shaders
        times = []
        for _ in range(repeats):
            start = time.perf_counter()
            image = frame(device, draw, x)
            times.append(time.perf_counter() - start)
        return 1000.0 * statistics.median(times), image
    finally:
        device.Release()


def run_case(case: Case, quick: bool = False, probe: GLVertexProbe | None = None, timed: bool = True) -> Row:
    """Renders ``case`` on both backends and measures it (see the module docstring)."""
    row = Row(case)
    repeats = 2 if quick else 5
    with warnings.catch_warnings():
        # NaN and Inf inputs make numpy warn in the reference; what they produce is checked below
        warnings.simplefilter("ignore", RuntimeWarning)
        gl_image, gl_calls = render("gl", case.draw, case.value)
        ref_image, ref_calls = render("reference", case.draw, case.value)
        if timed:
            row.gl_ms, _ = _timed("gl", case.draw, case.value, repeats)
            row.reference_ms, _ = _timed("reference", case.draw, case.value, max(1, repeats // 2))
    diff = image_diff(gl_image, ref_image)
    row.gl_max = int(diff.max(initial=0))
    row.gl_within = float((diff <= 1).mean())
    row.within_tolerance = case.tolerance.holds(diff)
    if not row.within_tolerance:
        row.problems.append(f"GL differs from the reference beyond {case.tolerance.text()}")
    if case.perturb:
        row.sensitivity, row.sensitivity_pixels = sensitivity(case.draw, case.value)
    problems = nonfinite_problems(ref_calls, None) + nonfinite_problems(gl_calls, probe)
    row.finite = not problems
    row.problems += problems
    images = {"gl": gl_image, "reference": ref_image}
    if case.d3d9 is not None:
        verdicts = {name: case.d3d9(image) for name, image in images.items()}
        row.d3d9_ok = all(v is None for v in verdicts.values())
        row.problems += [f"{name}: not D3D9's result: {v}" for name, v in verdicts.items() if v]
    if case.clean is not None:
        clean, _ = render("reference", case.clean, case.value)
        mask = case.clean_mask(*clean.shape[:2]) if case.clean_mask else np.ones(clean.shape[:2], bool)
        for name, image in images.items():
            worst = int(image_diff(image, clean)[mask].max(initial=0))
            if worst > 1:
                row.problems.append(f"{name}: the clean draw changed by {worst}/255 next to the NaN/Inf one")
    if case.same_as is not None:
        for name, image in images.items():
            origin, _ = render(name, case.same_as, case.value)
            d = image_diff(image, origin)
            if not EDGES.holds(d):
                row.problems.append(
                    f"{name}: differs from the scene at the origin (max {int(d.max())}/255, "
                    f"{(d > 1).mean():.1%} of pixels beyond 1)"
                )
    return row


# --- scene helpers ----------------------------------------------------------------------------------
def _f32(values: Any) -> np.ndarray:
    return np.ascontiguousarray(np.asarray(values, dtype=np.float32))


def grid(
    n: int, x0: float = -1.0, x1: float = 1.0, y0: float = -1.0, y1: float = 1.0
) -> tuple[np.ndarray, np.ndarray]:
    """((n+1)^2, 2) points of an n x n quad grid and its triangle-list indices (clockwise on screen)."""
    xs = np.linspace(x0, x1, n + 1)
    ys = np.linspace(y0, y1, n + 1)
    points = np.array([(x, y) for y in ys for x in xs])
    indices = []
    for j in range(n):
        for i in range(n):
            a = j * (n + 1) + i
            indices += [a, a + n + 1, a + 1, a + 1, a + n + 1, a + n + 2]
    return points, np.array(indices, dtype=np.uint16)


def dome_normals(points: np.ndarray, k: float = 0.8, length: float = 1.0) -> np.ndarray:
    """Normals tilting outwards from the grid's centre, facing the viewer (-z), of the given length."""
    n = np.column_stack([points[:, 0] * k, points[:, 1] * k, -np.ones(len(points))])
    return length * n / np.linalg.norm(n, axis=1, keepdims=True)


def draw_mesh(
    device: Any,
    positions: np.ndarray,
    indices: np.ndarray,
    normals: np.ndarray | None = None,
    diffuse: np.ndarray | None = None,
    specular: np.ndarray | None = None,
    rhw: bool = False,
) -> None:
    """DrawIndexedPrimitiveUP of a triangle list; positions (N, 3), or (N, 4) with ``rhw``."""
    columns = [_f32(positions).view(np.uint32)]
    fvf = FVF_XYZRHW if rhw else FVF_XYZ
    if normals is not None:
        fvf |= FVF_NORMAL
        columns.append(_f32(normals).view(np.uint32))
    for bit, colours in ((FVF_DIFFUSE, diffuse), (FVF_SPECULAR, specular)):
        if colours is not None:
            fvf |= bit
            columns.append(np.asarray(colours, dtype=np.uint32).reshape(-1, 1))
    words = np.ascontiguousarray(np.concatenate(columns, axis=1))
    device.SetFVF(fvf)
    device.DrawIndexedPrimitiveUP(
        PT_TRIANGLELIST,
        0,
        len(words),
        len(indices) // 3,
        _as_u16(indices),
        INDEX16,
        words,
        4 * words.shape[1],
    )


def _as_u16(indices: np.ndarray) -> np.ndarray:
    return np.ascontiguousarray(np.asarray(indices, dtype=np.uint16))


def plane(device: Any, n: int = 8, z: float = 0.5, normals: np.ndarray | str = "flat", **kw: Any) -> None:
    """An n x n grid over the whole clip square at depth z (identity matrices: view space = clip space)."""
    points, indices = grid(n, **kw)
    if isinstance(normals, str):
        normals = dome_normals(points) if normals == "dome" else np.tile([0.0, 0.0, -1.0], (len(points), 1))
    draw_mesh(device, np.column_stack([points, np.full(len(points), z)]), indices, normals)


def material(
    device: Any,
    diffuse: Sequence[float] = (0, 0, 0, 1),
    ambient: Sequence[float] = (0, 0, 0, 0),
    specular: Sequence[float] = (0, 0, 0, 0),
    emissive: Sequence[float] = (0, 0, 0, 0),
    power: float = 0.0,
) -> None:
    from ..structs import D3DCOLORVALUE, D3DMATERIAL9

    device.SetMaterial(
        D3DMATERIAL9(
            Diffuse=D3DCOLORVALUE(*diffuse),
            Ambient=D3DCOLORVALUE(*ambient),
            Specular=D3DCOLORVALUE(*specular),
            Emissive=D3DCOLORVALUE(*emissive),
            Power=power,
        )
    )


def light(
    device: Any,
    index: int,
    kind: int,
    diffuse: Sequence[float] = (0, 0, 0, 0),
    specular: Sequence[float] = (0, 0, 0, 0),
    ambient: Sequence[float] = (0, 0, 0, 0),
    position: Sequence[float] = (0, 0, 0),
    direction: Sequence[float] = (0, 0, 1),
    range_: float = 100.0,
    falloff: float = 1.0,
    attenuation: Sequence[float] = (1, 0, 0),
    theta: float = 0.5,
    phi: float = 1.0,
) -> None:
    from ..structs import D3DCOLORVALUE, D3DLIGHT9, D3DVECTOR

    device.SetLight(
        index,
        D3DLIGHT9(
            Type=kind,
            Diffuse=D3DCOLORVALUE(*diffuse),
            Specular=D3DCOLORVALUE(*specular),
            Ambient=D3DCOLORVALUE(*ambient),
            Position=D3DVECTOR(*position),
            Direction=D3DVECTOR(*direction),
            Range=range_,
            Falloff=falloff,
            Attenuation0=attenuation[0],
            Attenuation1=attenuation[1],
            Attenuation2=attenuation[2],
            Theta=theta,
            Phi=phi,
        ),
    )
    device.LightEnable(index, 1)


def pixel(image: np.ndarray, x: float, y: float) -> np.ndarray:
    """The pixel at clip-space (x, y) of an identity-projection scene."""
    h, w = image.shape[:2]
    return image[min(h - 1, int(round((1 - y) / 2 * h))), min(w - 1, int(round((x + 1) / 2 * w)))]


def left_half(h: int, w: int) -> np.ndarray:
    mask = np.zeros((h, w), dtype=bool)
    mask[:, : w // 2 - 1] = True
    return mask


def right_half(h: int, w: int) -> np.ndarray:
    mask = np.zeros((h, w), dtype=bool)
    mask[:, w // 2 + 1 :] = True
    return mask


# --- specular ------------------------------------------------------------------------------------
def _specular_scene(
    device: Any, power: float, normals: np.ndarray | str = "dome", local: bool = True
) -> None:
    device.SetRenderState(RS_SPECULARENABLE, 1)
    device.SetRenderState(RS_LOCALVIEWER, int(local))
    material(device, diffuse=(0.2, 0.2, 0.4, 1), specular=(1.0, 0.9, 0.6, 1), power=power)
    light(
        device,
        0,
        LIGHT_DIRECTIONAL,
        diffuse=(0.5, 0.5, 0.5, 1),
        specular=(1, 1, 1, 1),
        direction=(0.1, -0.1, 1),
    )
    plane(device, 12, normals=normals)


def _specular(power: float) -> Draw:
    def draw(device: Any, x: float) -> None:
        _specular_scene(device, x)

    return draw


def _specular_power_0(image: np.ndarray) -> str | None:
    # Inside the gate (N.L > 0, N.H > 0) (N.H)^0 is 1: the full specular colour on the whole dome.
    centre = pixel(image, 0.0, 0.0).astype(int)
    expected = np.array([255, 255, 255 * 0.6 + 0.5 * 0.4 * 255])
    return (
        None
        if np.abs(centre - np.minimum(expected, 255)).max() <= 3
        else f"centre {centre}, want ~{expected}"
    )


def _nh_near_one(device: Any, x: float) -> None:
    # H = (0, 0, -1) exactly (light along +z, no local viewer); normals (t, 0, -1) normalised by
    # NORMALIZENORMALS with t from 0 to 2x across the grid: N.H = 1/sqrt(1 + t^2) ~ 1 - t^2/2 runs
    # from 1 to 1 - 4e-7, and Power 1e6 turns that into a gradient from 1 to exp(-0.4).
    device.SetRenderState(RS_SPECULARENABLE, 1)
    device.SetRenderState(RS_LOCALVIEWER, 0)
    device.SetRenderState(RS_NORMALIZENORMALS, 1)
    material(device, diffuse=(0, 0, 0, 1), specular=(1, 1, 1, 1), power=1e6)
    light(device, 0, LIGHT_DIRECTIONAL, specular=(1, 1, 1, 1), direction=(0, 0, 1))
    points, indices = grid(12)
    tilt = (points[:, 0] + 1.0) * x
    normals = np.column_stack([tilt, np.zeros(len(points)), -np.ones(len(points))])
    draw_mesh(device, np.column_stack([points, np.full(len(points), 0.5)]), indices, normals)


# --- attenuation ---------------------------------------------------------------------------------
def _attenuated(
    device: Any,
    position: Sequence[float],
    attenuation: Sequence[float],
    colour: float,
    range_: float = 100.0,
    ambient: float = 0.0,
    mtrl_ambient: Sequence[float] = (1, 1, 1, 1),
) -> None:
    material(device, diffuse=(1, 0.8, 0.6, 1), ambient=mtrl_ambient)
    c = (colour, colour, colour, 1.0)
    a = (ambient, ambient, ambient, 1.0)
    light(
        device,
        0,
        LIGHT_POINT,
        diffuse=c,
        ambient=a,
        position=position,
        range_=range_,
        attenuation=attenuation,
    )
    plane(device, 12)


def _light_at_vertex(device: Any, x: float) -> None:
    # The light exactly on the centre vertex (d = 0) with a0 = 0: 1/0 must stay finite, 0*inf never NaN.
    _attenuated(device, (0, 0, 0.5 - x), (0, 1, 0), 0.05, ambient=0.04, mtrl_ambient=(1, 0, 0.5, 1))


def _a2_close(device: Any, x: float) -> None:
    _attenuated(device, (0, 0, 0.5 - x), (0, 0, 1), 0.02)


def _coefficients(scale: float) -> Draw:
    def draw(device: Any, x: float) -> None:
        # a0 = a1 = a2 = x and light colour 0.6 x: the image does not depend on the scale.
        _attenuated(device, (0.2, 0.1, 0.1), (x, x, x), 0.6 * x)

    return draw


def _range_huge(device: Any, x: float) -> None:
    # The light 1.5e19 in front of the plane, Range sqrt(FLT_MAX): d^2 = 2.25e38 is just inside float32,
    # and a2 = 2e-38 (the smallest normal float32 is 1.18e-38) makes the attenuation 1/(1 + 4.5) there.
    _attenuated(device, (0.0, 0.0, -1.5e19), (1, 0, 2e-38), 0.9, range_=x)


def _denormal_a2(device: Any, x: float) -> None:
    _attenuated(device, (0.0, 0.0, -1.5e19), (1, 0, x), 0.9, range_=FLT_MAX)


def _range_tiny(device: Any, x: float) -> None:
    # Only the centre vertex lies within Range of a light x/2 in front of it.
    _attenuated(device, (0, 0, 0.5 - x / 2), (1, 0, 0), 1.0, range_=x)


def _range_exact_scene(device: Any, x: float) -> None:
    # Integer grid -5..5 in the plane z = 0 of view space, the light at its centre: the 12 vertices
    # (+-5, 0), (0, +-5), (+-3, +-4), (+-4, +-3) lie exactly at d = Range = 5 (exact in float32 too).
    device.SetTransform(
        TS_PROJECTION,
        D3DXMatrixMultiply(D3DXMatrixScaling(1 / 6, 1 / 6, 1.0), D3DXMatrixTranslation(0, 0, 0.5)),
    )
    material(device, ambient=(1, 1, 1, 1))
    light(device, 0, LIGHT_POINT, ambient=(1, 1, 1, 1), position=(0, 0, 0), range_=x, attenuation=(1, 0, 0))
    points, indices = grid(10, -5, 5, -5, 5)
    draw_mesh(
        device, np.column_stack([points, np.zeros(len(points))]), indices, np.tile([0, 0, -1.0], (121, 1))
    )


def _range_includes_boundary(image: np.ndarray) -> str | None:
    # D3D9 lights a vertex at d == Range: the pixel centre on the vertex (-5, 0) (a left edge, so
    # covered by the top-left rule) is lit (ambient 1).
    h, w = image.shape[:2]
    value = int(image[h // 2, round((1 - 5 / 6) / 2 * w), 0])
    return None if value >= 200 else f"the vertex at d == Range has {value}/255, D3D9 lights it"


# --- spot ----------------------------------------------------------------------------------------
def _spot_scene(device: Any, theta: float, phi: float, falloff: float) -> None:
    # Ambient only, a0 = 1: the colour is the spot factor itself, on a plane at z = 1 before the light.
    material(device, ambient=(1, 1, 1, 1))
    light(
        device,
        0,
        LIGHT_SPOT,
        ambient=(1, 1, 1, 1),
        position=(0, 0, 0),
        direction=(0, 0, 1),
        falloff=falloff,
        theta=theta,
        phi=phi,
    )
    plane(device, 8, z=1.0)


RHO_EDGE_PHI = 2.0 * math.acos(0.8)  # the vertices (+-0.75, 0, 1), (0, +-0.75, 1) have rho = 0.8 exactly


def _spot(theta: float | None, phi: float | None, falloff: float | None) -> Draw:
    def draw(device: Any, x: float) -> None:
        _spot_scene(
            device,
            x if theta is None else theta,
            x if phi is None else phi,
            x if falloff is None else falloff,
        )

    return draw


def _spot_hard_edge(device: Any, x: float) -> None:
    _spot_scene(device, x, x, 1.0)


def _spot_edge_check(image: np.ndarray) -> str | None:
    # Theta == Phi: 1 inside cos(Phi/2), 0 outside: the centre is lit, the corners dark.
    centre, corner = int(pixel(image, 0, 0)[0]), int(image[0, 0, 0])
    return None if centre >= 250 and corner <= 40 else f"centre {centre}, corner {corner}"


# --- normals -------------------------------------------------------------------------------------
def _normal_scene(device: Any, length: float, normalize: bool, world: Any = None) -> None:
    device.SetRenderState(RS_NORMALIZENORMALS, int(normalize))
    device.SetRenderState(RS_SPECULARENABLE, 1)
    if world is not None:
        device.SetTransform(TS_WORLD, world)
    material(
        device, diffuse=(0.9, 0.6, 0.3, 1), ambient=(0.2, 0.2, 0.2, 1), specular=(0.8, 0.8, 0.0, 1), power=20
    )
    device.SetRenderState(RS_AMBIENT, 0xFF404040)
    light(device, 0, LIGHT_DIRECTIONAL, diffuse=(1, 1, 1, 1), specular=(1, 1, 0, 1), direction=(0.3, -0.2, 1))
    points, indices = grid(12)
    draw_mesh(
        device,
        np.column_stack([points, np.full(len(points), 0.5)]),
        indices,
        dome_normals(points, 0.8, length),
    )


def _normals(normalize: bool) -> Draw:
    def draw(device: Any, x: float) -> None:
        _normal_scene(device, x, normalize)

    return draw


def _world_normals(world: Callable[[float], Any], normalize: bool = True) -> Draw:
    def draw(device: Any, x: float) -> None:
        _normal_scene(device, 1.0, normalize, world(x))

    return draw


# --- light colours -------------------------------------------------------------------------------
def _colour_scene(device: Any, x: float) -> None:
    # A light of colour x close to the centre vertex (a0 = 0, so the attenuation reaches FLT_MAX
    # there) on a material with zero channels: 0 * huge must give 0, never NaN.
    device.SetRenderState(RS_SPECULARENABLE, 1)
    material(device, diffuse=(1, 0, 0.5, 1), ambient=(0, 1, 0.5, 1), specular=(0.5, 0, 1, 1), power=8)
    light(
        device,
        0,
        LIGHT_POINT,
        diffuse=(x, x, x, 1),
        ambient=(x, 0, x, 1),
        specular=(x, x, 0, 1),
        position=(0, 0, 0.5),
        attenuation=(0, 1, 0),
    )
    plane(device, 12, normals="dome")


def _opposite_colours(device: Any, x: float) -> None:
    # +x and -x lights at the same place: float32 products overflow to +-inf, whose sum would be NaN.
    device.SetRenderState(RS_SPECULARENABLE, 1)
    material(device, diffuse=(1, 0.5, 0.5, 1), ambient=(0.5, 1, 0.5, 1), specular=(0.5, 0.5, 1, 1), power=8)
    for i, sign in enumerate((1.0, -1.0)):
        c = (sign * x,) * 3 + (1.0,)
        light(
            device,
            i,
            LIGHT_POINT,
            diffuse=c,
            ambient=c,
            specular=c,
            position=(0, 0, 0.499),
            attenuation=(0, 0, 1),
        )
    light(device, 2, LIGHT_DIRECTIONAL, diffuse=(0.3, 0.3, 0.3, 1), direction=(0, 0, 1))
    plane(device, 12, normals="dome")


def _many_lights(device: Any, x: float) -> None:
    material(device, diffuse=(0.5, 0.5, 0.5, 1), ambient=(0.1, 0.1, 0.1, 1))
    for i in range(8):
        angle = i * math.pi / 4
        light(
            device,
            i,
            LIGHT_POINT,
            diffuse=(x, x * 0.5, x * 0.25, 1),
            ambient=(x, x, x, 1),
            position=(0.6 * math.cos(angle), 0.6 * math.sin(angle), 0.3),
            attenuation=(0, 0, 1),
        )
    plane(device, 12, normals="dome")


# --- grazing light, eye at the vertex ------------------------------------------------------------
def _grazing(specular: bool) -> Draw:
    def draw(device: Any, x: float) -> None:
        # N = (0, 0, -1) everywhere and the light direction (1, 0, x): N.L = x / sqrt(1 + x^2).
        device.SetRenderState(RS_SPECULARENABLE, int(specular))
        material(device, diffuse=(1, 1, 1, 1), specular=(1, 1, 1, 1), power=2)
        light(
            device,
            0,
            LIGHT_DIRECTIONAL,
            diffuse=(1.1e6,) * 3 + (1,),
            specular=(1, 1, 1, 1),
            direction=(1, 0, x),
        )
        plane(device, 8)

    return draw


def _eye_at_vertex(device: Any, x: float) -> None:
    # LOCALVIEWER with the centre vertex exactly at the eye (view-space origin): the direction to the
    # eye is undefined there and taken as 0, so H = normalize(L).
    device.SetRenderState(RS_SPECULARENABLE, 1)
    device.SetTransform(TS_VIEW, D3DXMatrixTranslation(0, 0, x))
    material(device, diffuse=(0.3, 0.3, 0.3, 1), specular=(1, 1, 1, 1), power=4)
    light(device, 0, LIGHT_DIRECTIONAL, diffuse=(1, 1, 1, 1), specular=(1, 1, 1, 1), direction=(0.5, 0.2, 1))
    plane(device, 8, z=0.0, normals="dome")


# --- large coordinates and depth -----------------------------------------------------------------
def _far_away_scene(offset: float) -> Draw:
    def draw(device: Any, x: float) -> None:
        # An object at (t, t, t) seen from 3 units away by a camera looking along +z, lit by a point light
        # next to it. Every number is exact in float32, so this is the scene at the origin moved by t.
        device.SetRenderState(RS_SPECULARENABLE, 1)
        t = x * offset
        device.SetTransform(
            TS_WORLD, D3DXMatrixMultiply(D3DXMatrixRotationX(0.6), D3DXMatrixTranslation(t, t, t))
        )
        device.SetTransform(TS_VIEW, D3DXMatrixTranslation(-t, -(t + 1), -(t - 3)))
        device.SetTransform(TS_PROJECTION, D3DXMatrixPerspectiveFovLH(math.pi / 4, 1.0, 0.5, 20.0))
        material(
            device, diffuse=(0.8, 0.5, 0.3, 1), ambient=(0.2, 0.2, 0.2, 1), specular=(1, 1, 1, 1), power=16
        )
        light(
            device,
            0,
            LIGHT_POINT,
            diffuse=(1, 1, 1, 1),
            specular=(1, 1, 1, 1),
            position=(t + 1, t + 2, t - 2),
            attenuation=(1, 0, 0),
        )
        points, indices = grid(12)
        z = 0.3 * (points[:, 0] ** 2 + points[:, 1] ** 2)
        draw_mesh(device, np.column_stack([points, z]), indices, dome_normals(points, 0.6))

    return draw


def _depth_pair(distance: float) -> Draw:
    def draw(device: Any, x: float) -> None:
        # Two screen-filling quads at distance and (1 + x) * distance, near plane 1e-4, far 1e6; the near
        # one (green) is drawn first, the far one (red) must fail LESSEQUAL everywhere.
        device.SetRenderState(RS_LIGHTING, 0)
        device.SetRenderState(RS_CULLMODE, 1)
        device.SetTransform(TS_PROJECTION, D3DXMatrixPerspectiveFovLH(math.pi / 2, 1.0, 1e-4, 1e6))
        for z, colour in ((distance, 0xFF00FF00), (distance * (1 + x), 0xFFFF0000)):
            points, indices = grid(2, -z, z, -z, z)
            positions = np.column_stack([points, np.full(len(points), z)])
            draw_mesh(device, positions, indices, diffuse=np.full(len(points), colour, dtype=np.uint32))

    return draw


def _no_fighting(image: np.ndarray) -> str | None:
    red = float((image[:, :, 0] > 128).mean())
    return None if red == 0.0 else f"{red:.1%} of the pixels show the farther surface"


DEPTH_NEAR, DEPTH_FAR = 0.5, 200.0


def depth_at_row(row: float, height: int = SIZE) -> float:
    """The view depth of the receding surfaces of ``_receding_pair`` at a pixel row."""
    v = 1.0 - 2.0 * row / height
    return DEPTH_NEAR * (DEPTH_FAR / DEPTH_NEAR) ** ((v + 1.0) / 2.0)


def _receding_pair(device: Any, x: float) -> None:
    # A surface receding from z = 0.5 (bottom row) to z = 200 (top row), near plane 1e-4, far 1e6, in
    # green; then the same surface scaled by 1 + x about the eye (same pixels, depth x farther) in red,
    # which must fail LESSEQUAL wherever the depth buffer can tell the two apart.
    device.SetRenderState(RS_LIGHTING, 0)
    device.SetRenderState(RS_CULLMODE, 1)
    device.SetTransform(TS_PROJECTION, D3DXMatrixPerspectiveFovLH(math.pi / 2, 1.0, 1e-4, 1e6))
    points, indices = grid(8)
    z = DEPTH_NEAR * (DEPTH_FAR / DEPTH_NEAR) ** ((points[:, 1] + 1.0) / 2.0)
    near = np.column_stack([points[:, 0] * z, points[:, 1] * z, z])
    for scale, colour in ((1.0, 0xFF00FF00), (1.0 + x, 0xFFFF0000)):
        draw_mesh(device, near * scale, indices, diffuse=np.full(len(points), colour, dtype=np.uint32))


def _no_fighting_before_5(image: np.ndarray) -> str | None:
    # 1% apart at z < 5 is more than 3.3 D24 steps: D3D9 never shows the farther surface there.
    rows = [r for r in range(image.shape[0]) if depth_at_row(r + 0.5, image.shape[0]) < 5.0]
    red = image[rows, :, 0] > 128
    return (
        None if not red.any() else f"the farther surface shows at {int(red.sum())} pixels nearer than z = 5"
    )


# --- clipping and rasterisation ------------------------------------------------------------------
def _behind_eye(device: Any, x: float) -> None:
    # Perspective camera; triangles with vertices behind the eye (view z < 0) and exactly at z = 0 (w = 0).
    device.SetRenderState(RS_LIGHTING, 0)
    device.SetRenderState(RS_CULLMODE, 1)
    device.SetTransform(TS_PROJECTION, D3DXMatrixPerspectiveFovLH(math.pi / 4, 1.0, 0.1, 10.0))
    positions = np.array([[-1, -1, 2], [1, -1, 2], [0, 1, -x], [-2, 0.5, 0], [2, 0.5, 3], [0, -0.5, -5]])
    colours = np.array(
        [0xFFFF0000, 0xFF00FF00, 0xFF0000FF, 0xFFFFFF00, 0xFF00FFFF, 0xFFFF00FF], dtype=np.uint32
    )
    draw_mesh(device, positions, np.arange(6), diffuse=colours)


def _rhw(device: Any, x: float) -> None:
    # Pretransformed quads: rhw = x on the left one, 1 on the right one.
    device.SetRenderState(RS_CULLMODE, 1)
    for x0, rhw in ((4.0, x), (26.0, 1.0)):
        positions = np.array(
            [[x0, 8, 0.5, rhw], [x0 + 18, 8, 0.5, rhw], [x0, 40, 0.5, rhw], [x0 + 18, 40, 0.5, rhw]]
        )
        colours = np.array([0xFFFF0000, 0xFF00FF00, 0xFF0000FF, 0xFFFFFFFF], dtype=np.uint32)
        draw_mesh(device, positions, np.array([0, 1, 2, 2, 1, 3]), diffuse=colours, rhw=True)


def _rhw_zero_draws(image: np.ndarray) -> str | None:
    # D3D9 draws an RHW-0 quad like an RHW-1 one: same coverage and colours as the right-hand quad.
    left, right = image[8:41, 4:23], image[8:41, 26:45]
    d = int(image_diff(left, right).max())
    return None if d <= 2 else f"the rhw = 0 quad differs from the rhw = 1 quad by {d}/255"


def _degenerate(device: Any, x: float) -> None:
    # Zero-area triangles (coincident and collinear vertices) and sub-pixel ones of size x pixels.
    device.SetRenderState(RS_CULLMODE, 1)
    tris = []
    for i in range(6):
        cx, cy = 6.0 + 7 * i, 10.0
        tris += [[cx, cy, 0.5, 1], [cx, cy, 0.5, 1], [cx, cy, 0.5, 1]]  # a point
        tris += [[cx - 3, cy + 8, 0.5, 1], [cx, cy + 8, 0.5, 1], [cx + 3, cy + 8, 0.5, 1]]  # a line
        s = x * (i + 1)
        tris += [
            [cx + 0.3, cy + 20, 0.5, 1],
            [cx + 0.3 + s, cy + 20, 0.5, 1],
            [cx + 0.3, cy + 20 + s, 0.5, 1],
        ]
        tris += [[cx - 0.1, cy + 29.9, 0.5, 1], [cx + s, cy + 29.9, 0.5, 1], [cx - 0.1, cy + 30 + s, 0.5, 1]]
    positions = np.array(tris)
    draw_mesh(
        device,
        positions,
        np.arange(len(positions)),
        diffuse=np.full(len(positions), 0xFFFFFFFF, np.uint32),
        rhw=True,
    )


def _long_thin(device: Any, x: float) -> None:
    # Slivers x viewports long and 0.75 pixel thick, through the screen at several slopes.
    device.SetRenderState(RS_LIGHTING, 0)
    device.SetRenderState(RS_CULLMODE, 1)
    positions, colours = [], []
    for i, slope in enumerate((0.0, 0.01, 0.3, 1.0, 3.0)):
        y = -0.8 + 0.4 * i
        half = 1.5 / SIZE
        for px, py in ((-x, y - x * slope), (x, y + x * slope), (-x, y - x * slope + half)):
            positions.append([px, py, 0.5])
        colours += [0xFFFF8000, 0xFF00FF80, 0xFF8000FF]
    draw_mesh(device, np.array(positions), np.arange(len(positions)), diffuse=np.array(colours, np.uint32))


# --- fog -----------------------------------------------------------------------------------------
def _fog_scene(device: Any, mode: int, table: bool, start: float, end: float, density: float) -> None:
    # A receding ground plane (view z 1..21) seen by a perspective camera, unlit, grey.
    device.SetRenderState(RS_LIGHTING, 0)
    device.SetRenderState(RS_CULLMODE, 1)
    device.SetTransform(
        TS_VIEW, D3DXMatrixLookAtLH(D3DXVECTOR3(0, 2, -1), D3DXVECTOR3(0, 0, 8), D3DXVECTOR3(0, 1, 0))
    )
    device.SetTransform(TS_PROJECTION, D3DXMatrixPerspectiveFovLH(math.pi / 4, 1.0, 0.5, 40.0))
    device.SetRenderState(RS_FOGENABLE, 1)
    device.SetRenderState(RS_FOGCOLOR, 0xFF80A0FF)
    device.SetRenderState(RS_FOGTABLEMODE if table else RS_FOGVERTEXMODE, mode)
    device.SetRenderState(RS_FOGSTART, F2DW(start))
    device.SetRenderState(RS_FOGEND, F2DW(end))
    device.SetRenderState(RS_FOGDENSITY, F2DW(density))
    points, indices = grid(16, -6, 6, 0, 22)
    positions = np.column_stack([points[:, 0], np.zeros(len(points)), points[:, 1]])
    draw_mesh(device, positions, indices, diffuse=np.full(len(points), 0xFF606060, np.uint32))


FOG_COLOUR = np.array([0x80, 0xA0, 0xFF])
GROUND = np.array([0x60, 0x60, 0x60])


def _fog_linear(table: bool, start: float | None, end: float | None) -> Draw:
    def draw(device: Any, x: float) -> None:
        _fog_scene(device, FOG_LINEAR, table, x if start is None else start, x if end is None else end, 1.0)

    return draw


def _fog_exp(mode: int, table: bool) -> Draw:
    def draw(device: Any, x: float) -> None:
        _fog_scene(device, mode, table, 0.0, 1.0, x)

    return draw


CLEAR_COLOUR = np.array([0x20, 0x20, 0x40])


def _ground_rows(image: np.ndarray) -> np.ndarray:
    """The ground's pixels (those not of the clear colour)."""
    pixels = image.reshape(-1, 3).astype(int)
    return pixels[np.abs(pixels - CLEAR_COLOUR).max(axis=1) > 0]


def _all_fogged(image: np.ndarray) -> str | None:
    d = int(np.abs(_ground_rows(image) - FOG_COLOUR).max())
    return None if d <= 2 else f"the ground is not fully fogged (off by {d}/255)"


def _unfogged(image: np.ndarray) -> str | None:
    d = int(np.abs(_ground_rows(image) - GROUND).max())
    return None if d <= 2 else f"the ground is fogged (off by {d}/255)"


def _table_start_equals_end(image: np.ndarray) -> str | None:
    # Table fog with start == end: nearer than start unfogged, beyond fully fogged (no ramp).
    ground = _ground_rows(image)
    near = np.abs(ground - GROUND).max(axis=1) <= 2
    far = np.abs(ground - FOG_COLOUR).max(axis=1) <= 2
    share = float((near | far).mean())
    return None if share >= 0.97 and near.any() and far.any() else f"only {share:.1%} are fogged or clear"


def _inverted_ramp(image: np.ndarray) -> str | None:
    # end < start: f = (end - d)/(end - start) grows with d: the near ground fogged, the far clear.
    rows = [r for r in image.astype(int) if (np.abs(r - CLEAR_COLOUR).max(axis=1) > 0).all()]
    near, far = rows[-1].mean(axis=0), rows[0].mean(axis=0)
    near_fog = np.abs(near - FOG_COLOUR).max() <= 8
    far_clear = np.abs(far - GROUND).max() <= 8
    return None if near_fog and far_clear else f"near row {near.round()}, far row {far.round()}"


# --- NaN and Inf ---------------------------------------------------------------------------------
def _halves(poisoned: Callable[[Any, float], None], clean_only: bool = False) -> Draw:
    """A poisoned draw on the left half, then a clean lit draw on the right half."""

    def draw(device: Any, x: float) -> None:
        device.SetRenderState(RS_SPECULARENABLE, 1)
        device.SetRenderState(RS_FOGVERTEXMODE, FOG_LINEAR)
        device.SetRenderState(RS_FOGSTART, F2DW(0.0))
        device.SetRenderState(RS_FOGEND, F2DW(4.0))
        if not clean_only:
            material(
                device, diffuse=(1, 0.6, 0.3, 1), ambient=(0.2, 0.2, 0.2, 1), specular=(1, 1, 1, 1), power=10
            )
            light(
                device,
                0,
                LIGHT_POINT,
                diffuse=(1, 1, 1, 1),
                specular=(1, 1, 1, 1),
                position=(-0.5, 0, 0),
                attenuation=(0.5, 0.5, 0),
            )
            poisoned(device, x)
        # The clean draw sets everything the poisoned one may have touched back to finite values.
        device.SetTransform(TS_WORLD, np.eye(4))
        device.SetTransform(TS_VIEW, np.eye(4))
        device.SetTransform(TS_PROJECTION, np.eye(4))
        device.SetRenderState(RS_FOGDENSITY, F2DW(1.0))
        material(
            device, diffuse=(0.3, 0.6, 1, 1), ambient=(0.2, 0.2, 0.2, 1), specular=(1, 1, 1, 1), power=10
        )
        light(
            device,
            0,
            LIGHT_POINT,
            diffuse=(1, 1, 1, 1),
            specular=(1, 1, 1, 1),
            position=(0.5, 0, 0),
            attenuation=(0.5, 0.5, 0),
        )
        plane(device, 6, normals="dome", x0=0.05, x1=1.0)

    return draw


def _left_plane(device: Any, normals: np.ndarray | str = "dome", positions: np.ndarray | None = None) -> None:
    points, indices = grid(6, -1.0, -0.05)
    pos = np.column_stack([points, np.full(len(points), 0.5)]) if positions is None else positions
    n = dome_normals(points) if isinstance(normals, str) else normals
    draw_mesh(device, pos, indices, n)


def _nan_world(device: Any, x: float) -> None:
    device.SetTransform(TS_WORLD, np.full((4, 4), x))
    _left_plane(device)


def _inf_projection(device: Any, x: float) -> None:
    device.SetTransform(TS_PROJECTION, np.diag([x, 1.0, 1.0, 1.0]))
    _left_plane(device)


def _bad_vertex(column: str) -> Callable[[Any, float], None]:
    def poison(device: Any, x: float) -> None:
        points, _ = grid(6, -1.0, -0.05)
        positions = np.column_stack([points, np.full(len(points), 0.5)])
        normals = dome_normals(points)
        target = positions if column == "position" else normals
        target[17, 0] = x
        _left_plane(device, normals, positions)

    return poison


def _bad_light(attribute: str) -> Callable[[Any, float], None]:
    def poison(device: Any, x: float) -> None:
        kw: dict[str, Any] = {
            "diffuse": (1, 1, 1, 1),
            "specular": (1, 1, 1, 1),
            "position": (-0.5, 0, 0),
            "attenuation": (0.5, 0.5, 0),
        }
        if attribute == "diffuse":
            kw["diffuse"] = (x, 1, 1, 1)
        elif attribute == "position":
            kw["position"] = (x, 0, 0)
        else:
            kw["attenuation"] = (x, 0.5, 0)
        light(device, 0, LIGHT_POINT, **kw)
        _left_plane(device)

    return poison


def _bad_material(device: Any, x: float) -> None:
    material(device, diffuse=(1, x, 0.3, 1), ambient=(0.2, 0.2, 0.2, 1), specular=(1, 1, 1, 1), power=x)
    _left_plane(device)


def _bad_fog(device: Any, x: float) -> None:
    device.SetRenderState(RS_FOGVERTEXMODE, FOG_EXP)
    device.SetRenderState(RS_FOGDENSITY, F2DW(x))
    _left_plane(device)
    device.SetRenderState(RS_FOGVERTEXMODE, FOG_LINEAR)


def _nonfinite(
    name: str,
    stiff: str,
    value: float,
    poison: Callable[[Any, float], None],
    why: str,
    tolerance: Tolerance | None = None,
) -> Case:
    return Case(
        name,
        "nan-inf",
        stiff,
        value,
        _halves(poison),
        tolerance or ROUNDING,
        perturb=False,
        clean=_halves(poison, clean_only=True),
        clean_mask=right_half,
        nonfinite_inputs=True,
        divergence=why,
    )


# --- the catalogue -------------------------------------------------------------------------------
STEEP = Tolerance(
    1,
    0.9,
    255,
    "ill-conditioned: float32 rounding of N.H, rho or d (relative 6e-8) moves the output by the "
    "sensitivity times 0.06; only the vertices where that exceeds 1/255 may differ",
)
STEP = Tolerance(
    1,
    0.9,
    255,
    "a discontinuity (a gate, a range or cone edge) lies exactly on vertices: float32 and float64 may "
    "fall on opposite sides there, which changes the triangles around those vertices",
)


def catalogue() -> list[Case]:
    """Every case, in report order."""
    cases = []
    for power in (0.0, 1e-6, 0.5, 1.0, 128.0, 1e4, 1e30):
        cases.append(
            Case(
                f"specular_power_{power:g}",
                "specular",
                "Power",
                power,
                _specular(power),
                d3d9=_specular_power_0 if power == 0.0 else None,
                d3d9_rule="Power 0 gives (N.H)^0 = 1 inside the gate (scene specular, dump p0)"
                if power == 0
                else "",
            )
        )
    cases.append(
        Case(
            "specular_nh_1e-7_from_1",
            "specular",
            "normal tilt (N.H = 1 .. 1 - 4e-7)",
            4.47e-4,
            _nh_near_one,
            Tolerance(
                20,
                1.0,
                20,
                "float32 holds N.H near 1 only to 6e-8 (one ulp below 1): with Power 1e6 that is a factor "
                "exp(+-0.06) on the highlight, up to 15/255, plus rounding",
            ),
            divergence="(N.H)^1e6 with N.H within 4e-7 of 1: well-conditioned in the tilt (the reference's "
            "sensitivity is small), but float32 cannot represent N.H = 1 - 1e-7 closer than 6e-8, 60% of its "
            "distance from 1, so GL's highlight is off by up to exp(0.06): 17/255 measured",
        )
    )
    cases += [
        Case(
            "atten_light_at_vertex",
            "attenuation",
            "light offset from the vertex (d = 0, a0 = 0)",
            0.0,
            _light_at_vertex,
            EDGES,
            divergence="d = 0 is a singularity of 1/(a1 d); near it the output saturates in both",
        ),
        Case("atten_a2_at_1e-6", "attenuation", "d (a2 only)", 1e-6, _a2_close),
        Case("atten_coefficients_1e-30", "attenuation", "a0 = a1 = a2", 1e-30, _coefficients(1e-30)),
        Case("atten_coefficients_1e30", "attenuation", "a0 = a1 = a2", 1e30, _coefficients(1e30)),
        Case("range_sqrt_flt_max", "attenuation", "Range", math.sqrt(FLT_MAX), _range_huge),
        Case("range_1e-6", "attenuation", "Range", 1e-6, _range_tiny),
        Case(
            "atten_a2_denormal",
            "attenuation",
            "a2 (a float32 denormal)",
            1e-38,
            _denormal_a2,
            Tolerance(0, 0.0, 255, "documented divergence: GL flushes float32 denormals to 0"),
            divergence="a2 = 1e-38 is below the smallest normal float32 (1.18e-38): llvmpipe (like GPUs "
            "and D3D9 hardware vertex processing) flushes it to 0 and lights at full strength; the float64 "
            "reference keeps it and attenuates by 1/(1 + 2.25)",
        ),
        Case(
            "range_equals_d",
            "attenuation",
            "Range (vertices at d == Range)",
            5.0,
            _range_exact_scene,
            STEP,
            d3d9=_range_includes_boundary,
            d3d9_rule="d == Range is lit (scene stability_defined, dump range_equals_d)",
            divergence="a vertex exactly at d == Range is lit and one ulp beyond is not: the rule's step",
        ),
    ]
    cases += [
        Case(
            "spot_theta_eq_phi",
            "spot",
            "Theta = Phi",
            1.0,
            _spot_hard_edge,
            STEP,
            d3d9=_spot_edge_check,
            d3d9_rule="Theta == Phi is a hard edge (scene light_spot, dump theta_eq_phi)",
        ),
        Case("spot_theta_0", "spot", "Theta", 0.0, _spot(None, 1.6, 1.0)),
        Case("spot_phi_pi", "spot", "Phi", math.pi, _spot(0.5, None, 1.0)),
        Case(
            "spot_falloff_0",
            "spot",
            "Falloff",
            0.0,
            _spot(0.5, 1.4, None),
            STEP,
            divergence="Falloff 0 makes the cone a hard edge at Phi (ramp^0 = 1 inside, 0 outside)",
        ),
        Case("spot_falloff_1e-6", "spot", "Falloff", 1e-6, _spot(0.5, 1.4, None)),
        Case(
            "spot_falloff_1e6",
            "spot",
            "Falloff",
            1e6,
            _spot(0.5, 1.4, None),
            STEEP,
            divergence="ramp^1e6 near the inner cone: a float32 rho error of 6e-8 can change it by a "
            "factor 1.06 (no vertex of this grid lies in that band, so GL agrees here)",
        ),
        Case(
            "spot_rho_at_cos_half_phi",
            "spot",
            "Phi (rho = cos(Phi/2) at 4 vertices)",
            RHO_EDGE_PHI,
            _spot(0.5, None, 1.0),
        ),
        Case(
            "spot_rho_at_hard_edge",
            "spot",
            "Theta = Phi (rho = cos(Phi/2) at 4 vertices)",
            RHO_EDGE_PHI,
            _spot_hard_edge,
            STEP,
            divergence="Theta == Phi with 4 vertices exactly on the edge (rho = 0.8 = cos(Phi/2)): the last "
            "bit of rho decides between 0 and 1 there (here GL and the reference both leave them dark)",
        ),
    ]
    for length in (0.0, 1e-20, 1e20):
        for normalize in (False, True):
            cases.append(
                Case(
                    f"normal_length_{length:g}_{'normalized' if normalize else 'raw'}",
                    "normals",
                    "normal length",
                    length,
                    _normals(normalize),
                    divergence="normalising a zero normal gives 0, a normal of length 1e-6 a unit one"
                    if normalize and length == 0.0
                    else "",
                )
            )
    cases += [
        Case(
            "world_nonuniform_scale",
            "normals",
            "scale y (x 1, z 0.25)",
            4.0,
            _world_normals(lambda x: D3DXMatrixScaling(1.0, x, 0.25)),
        ),
        Case(
            "world_negative_scale",
            "normals",
            "scale x",
            -1.0,
            _world_normals(lambda x: D3DXMatrixScaling(x, 1.0, 1.0), False),
        ),
        Case(
            "world_singular",
            "normals",
            "scale z (0: singular)",
            0.0,
            _world_normals(lambda x: D3DXMatrixScaling(1.0, 1.0, x), False),
            EDGES,
            divergence="a singular world matrix uses normals un-inverted (D3D9's rule); at 1e-6 the "
            "inverse-transpose is 1e6 times longer, so the case is a discontinuity by definition",
        ),
        Case("light_colour_1e30", "colours", "light colour", 1e30, _colour_scene),
        Case("light_colour_-1e30", "colours", "light colour", -1e30, _colour_scene),
        Case("light_colours_plus_minus_1e35", "colours", "light colours +-x", 1e35, _opposite_colours),
        Case("many_lights_saturating", "colours", "8 light colours", 1e38, _many_lights),
        Case("grazing_diffuse_+1e-7", "grazing", "N.L", 1e-7, _grazing(False)),
        Case("grazing_diffuse_-1e-7", "grazing", "N.L", -1e-7, _grazing(False)),
        Case(
            "grazing_specular_+1e-7",
            "grazing",
            "N.L (specular gate)",
            1e-7,
            _grazing(True),
            STEP,
            divergence="specular is gated by N.L > 0: at N.L = 1e-7 the gate is open and (N.H)^2 = 0.5, "
            "a step of 128/255 if float32 rounding puts N.L on the other side of 0",
        ),
        Case(
            "localviewer_eye_at_vertex",
            "grazing",
            "eye offset from the vertex",
            0.0,
            _eye_at_vertex,
            EDGES,
            divergence="the direction to an eye at distance 0 is undefined (taken as 0): a discontinuity",
        ),
    ]
    cases += [
        Case(
            "translation_1e6",
            "coordinates",
            "translation / 1e6",
            1e6,
            _far_away_scene(1.0),
            EDGES,
            same_as=_far_away_scene(0.0),
        ),
        Case(
            "translation_1e7",
            "coordinates",
            "translation / 1e7",
            1e7,
            _far_away_scene(1.0),
            EDGES,
            same_as=_far_away_scene(0.0),
        ),
        Case(
            "depth_near_1e-4_at_1",
            "coordinates",
            "depth separation (1%) at distance 1",
            0.01,
            _depth_pair(1.0),
            d3d9=_no_fighting,
            d3d9_rule="surfaces 17 D24 steps apart never fight (D24S8, LESSEQUAL)",
        ),
        Case(
            "depth_near_1e-4_receding",
            "coordinates",
            "depth separation (1%), z 0.5 .. 200",
            0.01,
            _receding_pair,
            Tolerance(
                1,
                0.5,
                255,
                "beyond z = 8 the two surfaces are 2 D24 steps apart or less "
                "and which one wins is decided by rounding",
            ),
            d3d9=_no_fighting_before_5,
            golden=False,
            d3d9_rule="no fighting nearer than z = 5 (the oracle's first fighting row is at z = 10.6)",
            divergence="1% apart is 16.6/z D24 steps: the reference fights beyond z = 16.6 (under 1 step), "
            "GL and the oracle from z = 9-11, their float32 clip z adding about one step of error",
        ),
    ]
    cases += [
        Case("clip_behind_eye", "clipping", "z of the vertex behind the eye", 1.0, _behind_eye, EDGES),
        Case(
            "xyzrhw_rhw_0",
            "clipping",
            "rhw",
            0.0,
            _rhw,
            d3d9=_rhw_zero_draws,
            d3d9_rule="rhw 0 draws like rhw 1 (scene stability_defined, dump xyzrhw_rhw_0)",
            perturb=False,
        ),
        Case("degenerate_and_subpixel", "clipping", "sub-triangle size (pixels)", 0.3, _degenerate, EDGES),
        Case(
            "long_thin_triangles",
            "clipping",
            "sliver length (viewports)",
            1e4,
            _long_thin,
            Tolerance(
                1,
                0.97,
                255,
                "llvmpipe's edges of triangles 1e4 viewports long are off by up to "
                "half a pixel; the reference's are exact",
            ),
            divergence="at 1e4 viewports llvmpipe (GL, and the oracle, which draws the same pixels) covers a "
            "diagonal sliver 0.375 px thick that passes no pixel centre; up to 3e3 and at 1e5 it agrees with "
            "the exact reference",
        ),
    ]
    cases += [
        Case(
            "fog_vertex_start_eq_end",
            "fog",
            "FOGEND = FOGSTART",
            8.0,
            _fog_linear(False, 8.0, None),
            STEP,
            d3d9=_all_fogged,
            d3d9_rule="vertex fog with start == end fogs everything (scene fog_start_equals_end)",
            divergence="start == end fogs everything; end = start(1 + 1e-6) is a ramp of slope 1e6",
        ),
        Case(
            "fog_table_start_eq_end",
            "fog",
            "FOGEND = FOGSTART",
            8.0,
            _fog_linear(True, 8.0, None),
            STEP,
            d3d9=_table_start_equals_end,
            d3d9_rule="table fog, start == end: clear before start, fogged from it on (fog_start_equals_end)",
            divergence="a hard edge at d = start: pixels there may land on either side",
        ),
        Case(
            "fog_vertex_end_lt_start",
            "fog",
            "FOGEND",
            4.0,
            _fog_linear(False, 12.0, None),
            d3d9=_inverted_ramp,
            d3d9_rule="end < start inverts the ramp (scene stability_defined, dump fog_vertex_end_lt_start)",
        ),
        Case(
            "fog_table_end_lt_start",
            "fog",
            "FOGEND",
            4.0,
            _fog_linear(True, 12.0, None),
            d3d9=_inverted_ramp,
            d3d9_rule="end < start inverts the ramp (scene stability_defined)",
        ),
        Case(
            "fog_exp_density_0",
            "fog",
            "FOGDENSITY",
            0.0,
            _fog_exp(FOG_EXP, False),
            d3d9=_unfogged,
            d3d9_rule="density 0 leaves everything clear (scene stability_defined)",
        ),
        Case(
            "fog_exp_density_1e30",
            "fog",
            "FOGDENSITY",
            1e30,
            _fog_exp(FOG_EXP, False),
            d3d9=_all_fogged,
            d3d9_rule="density 1e30 fogs everything (scene stability_defined)",
        ),
        Case(
            "fog_exp2_table_density_1e30",
            "fog",
            "FOGDENSITY",
            1e30,
            _fog_exp(FOG_EXP2, True),
            d3d9=_all_fogged,
            d3d9_rule="density 1e30 fogs everything (scene stability_defined)",
        ),
    ]
    nan, inf = float("nan"), float("inf")
    cases += [
        _nonfinite(
            "nan_world_matrix",
            "World (all NaN)",
            nan,
            _nan_world,
            "every vertex of the draw is NaN: the draw vanishes, later draws are intact",
        ),
        _nonfinite(
            "inf_projection",
            "Projection _11",
            inf,
            _inf_projection,
            "x/w is NaN or Inf for every vertex: the draw vanishes",
        ),
        _nonfinite(
            "nan_vertex_position",
            "one vertex's x",
            nan,
            _bad_vertex("position"),
            "only the 6 triangles sharing the vertex vanish",
        ),
        _nonfinite(
            "inf_vertex_position",
            "one vertex's x",
            inf,
            _bad_vertex("position"),
            "only the 6 triangles sharing the vertex vanish",
        ),
        _nonfinite(
            "nan_normal",
            "one vertex's normal x",
            nan,
            _bad_vertex("normal"),
            "the vertex's lit colour saturates to 0 (NaN -> 0, as the oracle shows)",
        ),
        _nonfinite(
            "nan_light_diffuse",
            "light Diffuse.r",
            nan,
            _bad_light("diffuse"),
            "the red channel of the draw saturates to 0",
        ),
        _nonfinite(
            "inf_light_position",
            "light Position.x",
            inf,
            _bad_light("position"),
            "the light is infinitely far: d = inf, attenuation 0",
        ),
        _nonfinite(
            "nan_attenuation",
            "light Attenuation0",
            nan,
            _bad_light("attenuation"),
            "the attenuation is NaN: light terms saturate to 0",
        ),
        _nonfinite(
            "nan_material",
            "material Diffuse.g and Power",
            nan,
            _bad_material,
            "the green channel and the specular saturate to 0",
        ),
        _nonfinite("nan_fog_density", "FOGDENSITY", nan, _bad_fog, "the fog factor saturates to 0 (all fog)"),
    ]
    return cases


# --- the cases as scene scripts for the oracle -----------------------------------------------------
class ScriptDevice:
    """Takes the calls a catalogue draw makes and writes them as a scene script (d3d9emu.scene)."""

    def __init__(self, script: Any) -> None:
        self.script = script

    def SetRenderState(self, State: int, Value: int) -> None:
        self.script.rs(State, Value)

    def SetTransform(self, State: int, pMatrix: Any) -> None:
        self.script.xform(State, pMatrix)

    def SetMaterial(self, m: Any) -> None:
        c = _rgba_tuple
        self.script.mat(c(m.Diffuse), c(m.Ambient), c(m.Specular), c(m.Emissive), m.Power)

    def SetLight(self, Index: int, l: Any) -> None:
        c, v = _rgba_tuple, _xyz_tuple
        self.script.light(
            Index,
            l.Type,
            c(l.Diffuse),
            c(l.Specular),
            c(l.Ambient),
            v(l.Position),
            v(l.Direction),
            l.Range,
            l.Falloff,
            (l.Attenuation0, l.Attenuation1, l.Attenuation2),
            l.Theta,
            l.Phi,
        )

    def LightEnable(self, Index: int, Enable: int) -> None:
        self.script.enable(Index, bool(Enable))

    def SetFVF(self, FVF: int) -> None:
        self.script.fvf(FVF)

    def DrawIndexedPrimitiveUP(
        self,
        PrimitiveType: int,
        MinVertexIndex: int,
        NumVertices: int,
        PrimitiveCount: int,
        pIndexData: Any,
        IndexDataFormat: int,
        pVertexStreamZeroData: Any,
        VertexStreamZeroStride: int,
    ) -> None:
        if MinVertexIndex != 0 or IndexDataFormat != INDEX16:
            raise ValueError("the scene player draws INDEX16 indices from MinVertexIndex 0")
        self.script.upi(
            PrimitiveType, PrimitiveCount, pIndexData, pVertexStreamZeroData, VertexStreamZeroStride
        )


def _rgba_tuple(c: Any) -> tuple[float, float, float, float]:
    return (c.r, c.g, c.b, c.a)


def _xyz_tuple(v: Any) -> tuple[float, float, float]:
    return (v.x, v.y, v.z)


# The states the catalogue sets, with their defaults: written before each case of a script so that every
# dump starts from a fresh device's state, as ``frame`` does.
_RESET_STATES = {
    RS_CULLMODE: 3,
    RS_ZFUNC: 4,
    RS_FOGENABLE: 0,
    RS_SPECULARENABLE: 0,
    RS_FOGCOLOR: 0,
    RS_FOGTABLEMODE: 0,
    RS_FOGSTART: F2DW(0.0),
    RS_FOGEND: F2DW(1.0),
    RS_FOGDENSITY: F2DW(1.0),
    RS_LIGHTING: 1,
    RS_AMBIENT: 0,
    RS_FOGVERTEXMODE: 0,
    RS_LOCALVIEWER: 1,
    RS_NORMALIZENORMALS: 0,
}


def scene_script(cases: Sequence[Case], clear: int = 0xFF202040) -> Any:
    """One scene script that draws each case at its value and dumps it under the case's name."""
    from ..scene import SceneScript

    script = SceneScript(SIZE, SIZE)
    device = script.device
    for case in cases:
        for state in (TS_WORLD, TS_VIEW, TS_PROJECTION):
            script.xform(state, np.eye(4))
        for state, value in _RESET_STATES.items():
            script.rs(state, value)
        for index in range(8):
            script.enable(index, False)
        script.clear(clear)
        case.draw(device, case.value)
        script.dump(case.name)
    return script


def golden_cases() -> dict[str, list[Case]]:
    """The catalogue's golden scenes: the cases whose result real D3D9 defines, and the NaN/Inf cases."""
    cases = catalogue()
    return {
        "stability_defined": [c for c in cases if c.d3d9 is not None and c.golden],
        "stability_nonfinite": [c for c in cases if c.nonfinite_inputs],
    }


# --- the report ----------------------------------------------------------------------------------
def run_catalogue(quick: bool = False, names: Sequence[str] | None = None) -> list[Row]:
    """Measures every case (or those named); ``quick`` times fewer frames."""
    cases = [c for c in catalogue() if not names or c.name in names]
    probe = None
    device = make_device("gl", 8)
    try:
        probe = GLVertexProbe(device.emu.renderer)
        return [run_case(case, quick, probe) for case in cases]
    finally:
        device.Release()


def _fmt(value: float) -> str:
    if value == 0:
        return "0"
    if abs(value) >= 1e4 or abs(value) < 1e-2:
        return f"{value:.1e}"
    return f"{value:.3g}"


def table(rows: Sequence[Row]) -> list[str]:
    """The table as Markdown lines."""
    lines = [
        "| case | stiff input | value | GL max err (1/255) | GL within 1/255 "
        "| ref sensitivity (1/255 per 1e-6) "
        "| ref pixels moved | GL ms | ref ms | finite | D3D9 | tolerance | result |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        c = r.case
        d3d9 = "" if r.d3d9_ok is None else ("yes" if r.d3d9_ok else "NO")
        sens = _fmt(r.sensitivity) if c.perturb else "n/a"
        moved = f"{r.sensitivity_pixels:.1%}" if c.perturb else "n/a"
        lines.append(
            f"| {c.name} | {c.stiff} | {_fmt(c.value)} | {r.gl_max} | {r.gl_within:.1%} | {sens} | {moved} "
            f"| {r.gl_ms:.2f} | {r.reference_ms:.1f} | {'yes' if r.finite else 'NO'} | {d3d9} "
            f"| {c.tolerance.text()} | {'pass' if r.passed else 'FAIL'} |"
        )
    return lines


def machine() -> str:
    return (
        f"{platform.system()} {platform.machine()}, {os.cpu_count()} CPUs, "
        f"Python {platform.python_version()}, numpy {np.__version__}"
    )


def renderer() -> str:
    device = make_device("gl", 8)
    try:
        return str(device.emu.backend)
    finally:
        device.Release()


NOTES = """\
## What the columns mean

- **GL max err / within 1/255**: the GL backend's image against the float64 reference's, per channel.
- **ref sensitivity**: the largest change of the reference's float64 vertex colours or fog factor, or of
  its 8-bit image, in 1/255, when the stiff input moves by a relative 1e-6 up or down (by 1e-6 where it
  is 0). float32 rounds to a relative 6e-8, so a float32 renderer can be expected to agree with the
  reference within about 0.06 x sensitivity x (a few roundings) + 1 (8-bit rounding). A sensitivity
  near 255 means the output is discontinuous at that input: any renderer may land on either side.
- **finite**: no NaN or Inf in the uniforms, the reference's vertex outputs or the GL vertex stage's
  outputs (read back by transform feedback), and no NaN in the lit colours before saturation, for every
  draw whose inputs are finite.
- **D3D9**: the result real D3D9 defines for that input; the cases marked so are also captured from the
  oracle as tests/golden/scenes/stability_defined.txt, the NaN/Inf ones as stability_nonfinite.txt
  (real D3D9 leaves NaN undefined; the oracle's result is what both backends reproduce).

## Guards (GLSL and the reference alike)

- normalize() of normals, light vectors and the eye vector scales by the largest component first:
  normals of length 1e-20 or 1e20 normalise (their squared length would underflow or overflow float32),
  a light 1.5e19 away still has a direction; a zero, NaN or Inf vector gives 0. (The half vector, a sum
  of two unit vectors, needs no scaling.)
- the attenuation, spot factor and N.H^Power are kept at or below FLT_MAX, each light's terms and their
  sums within +-FLT_MAX: 0 x huge is 0, +huge - huge is not NaN (lights of colour 1e30 or -1e35 close
  to a vertex).
- colours and fog factors saturate with NaN -> 0, as the oracle does; min() and clamp() in the guards
  are written so that a NaN input stays NaN until then (GLSL's min may otherwise turn it into FLT_MAX).
- a primitive with a NaN or Inf clip position is dropped (the oracle drops exactly those), the rest of
  the draw and later draws are unaffected; an RHW of 0 is taken as 1.

## Where the oracle (Wine's d3d9 on llvmpipe) differs, and why d3d9emu does not follow it

- NORMALIZENORMALS with normals of length 1e-20 or 1e20: Wine squares the length in float32 (1e-40
  flushes to 0, 1e40 overflows) and lights those vertices black; hardware vertex processing (dp3 +
  rsq) does the same. d3d9emu normalises them, which is what the render state defines.
- A point light exactly on a vertex with a0 = 0 (`atten_light_at_vertex`) and LOCALVIEWER with the eye
  exactly on a vertex (`localviewer_eye_at_vertex`): Wine computes 1/0 = inf and normalize(0) = NaN and
  that vertex goes black. d3d9emu keeps the attenuation at FLT_MAX and the undefined direction at 0
  (as DXVK does), so the ambient saturates and H = normalize(L) there. Only that vertex's triangles
  differ.
- A float32 denormal attenuation coefficient (`atten_a2_denormal`): GL and the oracle flush it to 0;
  the float64 reference keeps it (documented divergence of the reference, not of GL).

## Depth precision with near 1e-4, far 1e6

D3D9's depth is z_ndc = f/(f-n) (1 - n/z), about 1 - n/z. Two surfaces at z and 1.01 z differ by
n/z * 0.0099 in depth. A D24 buffer resolves 1/(2^24 - 1) = 5.96e-8, so with n = 1e-4 they are
16.6/z steps apart: 17 at z = 1, 3.3 at z = 5, 1.7 at z = 10, 0.17 at z = 100. The reference, which
computes z in float64 and rounds once to 24 bits, fights from z = 16.6 on (under one step). The GL
vertex stage computes clip z = z - 1e-4 in float32, off by up to z * 6e-8, about one more D24 step at
any distance, so GL fights from z = 9-10 on; the oracle (real D3D9 on llvmpipe, D24S8) fights from
z = 10.6 on (`depth_near_1e-4_receding`: receding surfaces from z = 0.5 to 200). Nearer than z = 5 no
renderer fights. A 32-bit float depth buffer would not help with D3D9's mapping (near -> 0, far -> 1):
depths near 1 have a float32 spacing of 2^-24 = 5.96e-8, the same as D24, and the float32 clip z
rounding stays. Only reversing the depth range (MinZ = 1, MaxZ = 0 with ZFUNC GREATEREQUAL on
D3DFMT_D32F_LOCKABLE) puts far depths near 0 where floats are dense; that is the application's choice.

## Large coordinates

The constants are composed in float64 on the CPU (World x View x Projection), so a translation of 1e6
or 1e7 with the camera next to the object cancels exactly before anything reaches float32: the image
equals the same scene at the origin (`translation_*`, checked on both backends). The cases use a camera
whose view matrix is exact in float32. With D3DXMatrixLookAtLH the view's translation is
-dot(axis, eye), computed and stored in float32: at 1e6 its spacing is 0.0625, at 1e7 it is 1, so the
whole scene moves by up to that much, in real D3D9 as well.
"""


def ill_conditioned(rows: Sequence[Row]) -> list[Row]:
    """Rows whose reference output moves by 1/255 or more for a relative 1e-6 change of the stiff input."""
    return [r for r in rows if r.case.perturb and r.sensitivity >= 1.0]


def write_markdown(rows: Sequence[Row], path: Path, quick: bool) -> None:
    text = [
        "# Numerical stability: the catalogue of extreme cases",
        "",
        "Generated by `python -m d3d9emu.lab.stability` (also `python -m d3d9emu.lab.report --stability`); "
        "the same cases run as tests in tests/test_stability.py.",
        "",
        f"- Machine: {machine()}",
        f"- GL renderer: {renderer()}",
        f"- Images {SIZE}x{SIZE}; time per frame is the median of {'2' if quick else '5'} frames "
        "(clear, draw, read-back), the first frame (shader compilation) not counted.",
        f"- {sum(r.passed for r in rows)} of {len(rows)} cases pass.",
        "",
        *table(rows),
        "",
        "## The ill-conditioned cases",
        "",
        "Sensitivity of 1/255 or more for a relative 1e-6 change of the stiff input:",
        "",
    ]
    for r in ill_conditioned(rows):
        why = r.case.divergence or "a discontinuity of D3D9's rule at this input"
        text.append(
            f"- `{r.case.name}` ({_fmt(r.sensitivity)}/255, {r.sensitivity_pixels:.1%} of pixels): {why}"
        )
    text += ["", "## Tolerances, divergences and what D3D9 defines", ""]
    for r in rows:
        c = r.case
        notes = [n for n in (c.divergence, c.d3d9_rule) if n]
        if notes or r.problems or c.tolerance is not ROUNDING:
            text.append(f"- `{c.name}`: " + "; ".join([*notes, *r.problems, f"tolerance: {c.tolerance.why}"]))
    text += [f"- every other case: {ROUNDING.why}", "", NOTES]
    path.write_text("\n".join(text))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="d3d9emu.lab.stability", description=__doc__.splitlines()[0])
    parser.add_argument("names", nargs="*", help="cases to run (default: all)")
    parser.add_argument("--quick", action="store_true", help="time fewer frames")
    parser.add_argument("--list", action="store_true", help="list the cases and exit")
    parser.add_argument(
        "--markdown",
        type=Path,
        default=None,
        help="where to write the table (default docs/stability.md when run on all cases)",
    )
    args = parser.parse_args(argv)
    if args.list:
        for case in catalogue():
            print(f"{case.name:34} {case.group:12} {case.stiff}")
        return 0
    known = {c.name for c in catalogue()}
    unknown = [n for n in args.names if n not in known]
    if unknown:
        parser.error(f"unknown cases: {', '.join(unknown)} (see --list)")
    rows = run_catalogue(args.quick, args.names or None)
    for line in table(rows):
        print(line)
    failed = [r for r in rows if not r.passed]
    for r in failed:
        print(f"FAIL {r.case.name}: " + "; ".join(r.problems))
    target = args.markdown
    if target is None and not args.names:
        target = Path(__file__).resolve().parent.parent / "docs" / "stability.md"
    if target is not None:
        write_markdown(rows, target, args.quick)
        print(f"wrote {target}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
