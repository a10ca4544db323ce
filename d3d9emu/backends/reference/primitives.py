"""Primitive assembly: a draw call's vertices through the vertex stage, as rows grouped into its primitives.

A vertex row holds clip x, y, z, w and then the attributes (the column slices below count from the
first attribute). Clipping and interpolation treat every attribute column alike.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ...constants import (
    D3DPT_LINELIST,
    D3DPT_LINESTRIP,
    D3DPT_POINTLIST,
    D3DPT_TRIANGLELIST,
    D3DPT_TRIANGLESTRIP,
)
from ...ffp.drawcall import DrawCall, vertex_indices
from .vertex import VertexOutput, process_vertices

CLIP_COLUMNS = 4
COLOR0 = slice(0, 4)
COLOR1 = slice(4, 8)
FOG = 8
VERTEX_DIFFUSE = slice(9, 13)
VERTEX_SPECULAR = slice(13, 17)
VIEW_POSITION = slice(17, 20)
NORMAL = slice(20, 23)
ATTRIBUTES = 23
# Flat shading copies the colours; in per-pixel lighting those are the unlit vertex colours.
FLAT_COLUMNS = [
    CLIP_COLUMNS + c
    for part in (COLOR0, COLOR1, VERTEX_DIFFUSE, VERTEX_SPECULAR)
    for c in range(part.start, part.stop)
]


def vertex_rows(out: VertexOutput) -> np.ndarray:
    """(N, CLIP_COLUMNS + ATTRIBUTES) rows of the vertex stage's output; absent attributes are zero."""
    rows = np.zeros((out.clip.shape[0], CLIP_COLUMNS + ATTRIBUTES))
    rows[:, :CLIP_COLUMNS] = out.clip
    attributes = rows[:, CLIP_COLUMNS:]
    attributes[:, COLOR0] = out.color0
    attributes[:, COLOR1] = out.color1
    if out.fog is not None:
        attributes[:, FOG] = out.fog
    attributes[:, VERTEX_DIFFUSE] = out.vertex_diffuse
    attributes[:, VERTEX_SPECULAR] = out.vertex_specular
    if out.view_positions is not None:
        attributes[:, VIEW_POSITION] = out.view_positions
    if out.normals is not None:
        attributes[:, NORMAL] = out.normals
    return rows


def primitive_indices(primitive_type: int, count: int, indices: np.ndarray) -> np.ndarray:
    """(P, k) vertex indices per primitive, the provoking (flat-shading) vertex first."""
    if primitive_type == D3DPT_POINTLIST:
        return indices[:count, None]
    if primitive_type == D3DPT_LINELIST:
        return indices[: 2 * count].reshape(-1, 2)
    if primitive_type == D3DPT_LINESTRIP:
        return np.stack([indices[:count], indices[1 : count + 1]], axis=1)
    if primitive_type == D3DPT_TRIANGLELIST:
        return indices[: 3 * count].reshape(-1, 3)
    i = np.arange(count)
    if primitive_type == D3DPT_TRIANGLESTRIP:
        # D3D9: odd strip triangles are wound the other way; the first vertex of triangle i is vertex i
        # (D3DSHADEMODE reference page: flat strip triangles take vertex i).
        odd = (i % 2).astype(bool)
        second = np.where(odd, i + 2, i + 1)
        third = np.where(odd, i + 1, i + 2)
        return np.stack([indices[i], indices[second], indices[third]], axis=1)
    # D3D9: fan triangle i is (0, i+1, i+2) and flat shading takes vertex i+1; the rotation keeps the
    # winding (D3DSHADEMODE reference page).
    return np.stack([indices[i + 1], indices[i + 2], np.repeat(indices[0], count)], axis=1)


@dataclass
class Primitives:
    """A draw call's primitives after the vertex stage, ready to rasterise."""

    output: VertexOutput  # the vertex stage's output, one row per vertex of the draw
    indices: np.ndarray  # (P, k) the vertex indices of each primitive, the flat-shading vertex first
    vertices: np.ndarray  # (P, k, CLIP_COLUMNS + ATTRIBUTES) their rows, flat shading applied


def assemble(call: DrawCall) -> Primitives | None:
    """Runs the vertex stage on ``call`` and groups its vertices into primitives; None if it draws nothing."""
    needed, _ = vertex_indices(call.primitive_type, call.primitive_count)
    if call.vertex_count <= 0 or needed <= 0:
        return None
    # D3D9 accepts NaN and Inf inputs; the guards downstream keep them to their own primitives
    with np.errstate(invalid="ignore", over="ignore"):
        out = process_vertices(
            call.key, call.constants, call.layout, call.vertices, call.stride, call.vertex_count
        )
    if call.indices is not None:
        drawn = np.asarray(call.indices[:needed], dtype=np.int64)
    else:
        drawn = np.arange(needed, dtype=np.int64)
    drawn = np.clip(drawn, 0, call.vertex_count - 1)
    indices = primitive_indices(call.primitive_type, call.primitive_count, drawn)
    vertices = vertex_rows(out)[indices]  # (P, k, C)
    if call.key.flat and indices.shape[1] > 1:
        # D3D9: flat shading takes colour and specular from the first vertex; the specular alpha
        # (the fog factor) stays interpolated (D3DSHADEMODE reference page).
        vertices[:, 1:, FLAT_COLUMNS] = vertices[:, :1, FLAT_COLUMNS]
    return Primitives(out, indices, vertices)
