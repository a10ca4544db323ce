"""The pixel stage: the viewport's depth range, per-pixel lighting, the texture cascade, the specular add,
fog and the alpha test.

Rows here are interpolated attribute rows (the layout of ``primitives``, without the clip columns).
"""

from __future__ import annotations

import numpy as np

from ...ffp.constants import FFConstants
from ...ffp.drawcall import RasterState
from ...ffp.key import FogSource, ShaderKey
from .cascade import StageInputs, run_cascade
from .primitives import (
    COLOR0,
    COLOR1,
    FOG,
    NORMAL,
    TEXCOORDS,
    VERTEX_DIFFUSE,
    VERTEX_SPECULAR,
    VIEW_POSITION,
    texture_columns,
)
from .raster import compare
from .vertex import fog_from_distance, light_vertices, saturate


def used_columns(key: ShaderKey) -> np.ndarray:
    """The attribute columns the pixel stage of ``key`` reads (the others need no interpolation)."""
    parts = [VERTEX_DIFFUSE, VERTEX_SPECULAR, VIEW_POSITION, NORMAL] if key.per_pixel else [COLOR0, COLOR1]
    columns = [c for part in parts for c in range(part.start, part.stop)]
    if key.fog_source in (FogSource.SPECULAR_ALPHA, FogSource.VERTEX_DEPTH, FogSource.VERTEX_RANGE):
        columns.append(FOG)
    columns.extend(quad_columns(key))
    return np.array(columns)


def quad_columns(key: ShaderKey) -> np.ndarray:
    """The texture columns of ``key``'s rows (their derivatives choose mip levels); empty untextured."""
    return TEXCOORDS + np.arange(texture_columns(key))


def viewport_depth(raster: RasterState, z: np.ndarray) -> np.ndarray:
    """Depth of fragments at ``z`` = z/w, before the depth buffer's quantisation."""
    min_z, max_z = raster.depth_range
    # D3D9: the viewport maps z/w in [0, 1] to [MinZ, MaxZ] (D3DVIEWPORT9).
    return min_z + np.clip(z, 0.0, 1.0) * (max_z - min_z)


def unfogged_color(
    key: ShaderKey, constants: FFConstants, rows: np.ndarray, stages: StageInputs | None = None
) -> np.ndarray:
    """(F, 4) fragment colours before fog: colour0 (lit here with per-pixel lighting) through the texture
    stages of ``key``, plus colour1. ``stages`` gives the textures sampled (None: none bound)."""
    if key.per_pixel:
        color0, color1 = light_vertices(
            key,
            constants,
            rows[:, VIEW_POSITION],
            rows[:, NORMAL],
            rows[:, VERTEX_DIFFUSE],
            rows[:, VERTEX_SPECULAR],
        )
    else:
        color0, color1 = rows[:, COLOR0], rows[:, COLOR1]
    if key.stages:
        coords = rows[:, TEXCOORDS:] if texture_columns(key) else None
        color = run_cascade(key, constants, color0, color1, coords, stages or StageInputs())
    else:
        color = np.array(color0)
    if key.specular:
        # D3D9: SPECULARENABLE adds the specular rgb after the texture stages, before fog; wined3d and
        # DXVK add it unsaturated, the render target clamps at the end.
        color[:, :3] += color1[:, :3]
    return color


def fog_factor(
    key: ShaderKey, constants: FFConstants, rows: np.ndarray, depth: np.ndarray, w: np.ndarray
) -> np.ndarray | None:
    """(F,) fog factors (1 unfogged) of fragments at ``depth`` and clip ``w``; None without fog."""
    source = key.fog_source
    if source is FogSource.NONE:
        return None
    if source is FogSource.TABLE_Z:
        return fog_from_distance(key, constants, depth)
    if source is FogSource.TABLE_W:
        return fog_from_distance(key, constants, w)
    # D3D9: the interpolated per-vertex factor is clamped here, per pixel, not at the vertices
    # (Windows driver documentation, "Clamping fog intensity per pixel"); a NaN one fogs fully (oracle
    # scene stability_nonfinite, dump nan_fog_density).
    return saturate(rows[:, FOG])


def shade(
    key: ShaderKey,
    constants: FFConstants,
    rows: np.ndarray,
    depth: np.ndarray,
    w: np.ndarray,
    stages: StageInputs | None = None,
) -> np.ndarray:
    """(F, 4) fragment colours from interpolated rows, at ``depth`` and clip ``w``; ``stages``: the
    textures the stages sample and the fragments' quad values (see ``unfogged_color``)."""
    color = unfogged_color(key, constants, rows, stages)
    fog = fog_factor(key, constants, rows, depth, w)
    if fog is None:
        return color
    # D3D9: C = f * C + (1 - f) * FOGCOLOR (D3D9 "Fog Formulas"), alpha untouched.
    color[:, :3] = fog[:, None] * color[:, :3] + (1.0 - fog[:, None]) * constants.fog_color[None, :3]
    return color


def alpha_passes(constants: FFConstants, color: np.ndarray) -> np.ndarray:
    """Which of the (F, 4) colours pass the alpha test."""
    # D3D9: the alpha test compares the 8-bit fragment alpha with ALPHAREF's low byte (D3DRS_ALPHAREF).
    alpha8 = np.floor(np.clip(color[:, 3], 0.0, 1.0) * 255.0 + 0.5)
    return compare(constants.alpha_func, alpha8, round(constants.alpha_ref * 255.0))
