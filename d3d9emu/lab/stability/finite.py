"""Float outputs of recorded draws, and where they are NaN or Inf though the inputs are finite.

The outputs are the reference vertex stage's (float64) and the GL vertex stage's (float32, captured by
transform feedback through ``GLVertexProbe``); the inputs the uniforms GL uploads.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

from ...backends.gl.probe import GLVertexProbe
from ...backends.reference.vertex import decode_vertices, process_vertices
from ...ffp.constants import FFConstants
from ...ffp.drawcall import DrawCall
from ...ffp.glsl import program_uniforms
from .vocabulary import FLT_MAX


def reference_outputs(call: DrawCall, saturated: bool = True) -> dict[str, np.ndarray]:
    """The reference vertex stage's float64 outputs of a recorded draw: colours, fog and clip position."""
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
    data = decode_vertices(call.layout, call.vertices, call.stride, call.vertex_count)
    ok = np.isfinite(data.positions).all(axis=1)
    if data.normals is not None:
        ok &= np.isfinite(data.normals).all(axis=1)
    return ok


def _below(values: np.ndarray, limit: float) -> np.ndarray:
    """Per row of ``values`` (N, ...): every entry's magnitude is below ``limit``."""
    return np.abs(values).max(axis=tuple(range(1, values.ndim))) < limit


def float32_range_vertices(call: DrawCall) -> np.ndarray:
    """Which vertices a float32 pipeline can transform without overflow: every product of a position
    or normal component with a matrix entry, and the clip position, stay below FLT_MAX / 4."""
    data = decode_vertices(call.layout, call.vertices, call.stride, call.vertex_count)
    limit = FLT_MAX / 4
    with np.errstate(all="ignore"):
        if call.key.transformed:
            return _below(data.positions, limit) & _below(reference_outputs(call)["clip"], limit)
        ok = np.ones(call.vertex_count, dtype=bool)
        for matrix in (call.constants.world_view, call.constants.world_view_projection):
            ok &= _below(data.positions[:, :, None] * matrix[None], limit)
        if data.normals is not None:
            ok &= _below(data.normals[:, :, None] * call.constants.normal_matrix[None], limit)
    return ok


def _finite32(value: Any) -> bool:
    with np.errstate(invalid="ignore"):
        return bool((np.abs(np.asarray(value, dtype=np.float64)) <= FLT_MAX).all())


def _numbers(value: Any) -> list[Any]:
    """The numbers of a constants field: every attribute of each light of a light list, else the value."""
    if isinstance(value, list):
        return [getattr(light, f.name) for light in value for f in dataclasses.fields(light)]
    return [value]


def constants_finite(constants: FFConstants) -> bool:
    """True when every number prepared for the draw is finite in float32 (as the GL uniforms hold it):
    a World x View of a 1e30 scale and a 1e30 translation is finite in float64 and overflows float32,
    in real D3D9 as here."""
    for f in dataclasses.fields(constants):
        if f.name == "parts":
            continue  # bookkeeping of the constants cache, not numbers
        value = getattr(constants, f.name)
        if not all(_finite32(n) for n in _numbers(value)):
            return False
    return True


def uniform_problems(call: DrawCall) -> list[str]:
    """Uniforms of the draw that would upload a NaN or an Inf (only meaningful for finite inputs)."""
    bad = []
    for uniform in program_uniforms(call.key):
        data = np.frombuffer(uniform.data(call.constants), dtype=np.uint8)
        values = data.view(np.int32) if uniform.glsl_type == "int" else data.view(np.float32)
        if not np.isfinite(values.astype(np.float64)).all():
            bad.append(uniform.name)
    return bad


def not_nan(values: np.ndarray) -> np.ndarray:
    return ~np.isnan(values)


Stage = tuple[str, dict[str, np.ndarray], Callable[[np.ndarray], np.ndarray]]


def output_stages(call: DrawCall, probe: GLVertexProbe | None) -> list[Stage]:
    """(stage, outputs, the test each value must pass): saturated outputs finite, unsaturated not NaN."""
    stages: list[Stage] = [
        ("reference", reference_outputs(call), np.isfinite),
        ("reference before saturation", reference_outputs(call, False), not_nan),
    ]
    if probe is not None and not call.key.per_pixel:
        stages.append(("GL", probe.outputs(call), np.isfinite))
        stages.append(("GL before saturation", probe.outputs(call, False), not_nan))
    return stages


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
        for stage, outputs, good in output_stages(call, probe):
            for name, values in outputs.items():
                bad_rows = ~good(values[ok]).all(axis=1)
                if bad_rows.any():
                    what = "NaN" if good is not_nan else "NaN or Inf"
                    problems.append(f"draw {i}: {stage} {name}: {what} at {int(bad_rows.sum())} vertices")
    return problems
