"""Primitive assembly: a draw call's vertices through the vertex stage, as rows grouped into its primitives.

A vertex row holds clip x, y, z, w and then the attributes (the column slices below count from the
first attribute). Clipping and interpolation treat every attribute column alike. A key whose stages
sample textures adds four columns (s, t, r, q) per sampling stage after the ATTRIBUTES fixed ones,
from TEXCOORDS on; an untextured key's rows are exactly the fixed ones.
"""

from __future__ import annotations

from collections.abc import Iterator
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
from ...ffp.key import ShaderKey
from .texcoord import sampling_stages, stage_coordinates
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
TEXCOORDS = ATTRIBUTES  # the first texture column: 4 per sampling stage from here
# Flat shading copies the colours; in per-pixel lighting those are the unlit vertex colours.
FLAT_COLUMNS = [
    CLIP_COLUMNS + c
    for part in (COLOR0, COLOR1, VERTEX_DIFFUSE, VERTEX_SPECULAR)
    for c in range(part.start, part.stop)
]


def texture_columns(key: ShaderKey) -> int:
    """How many texture columns the rows of ``key`` carry (4 per sampling stage)."""
    return 4 * len(sampling_stages(key)) if key.stages else 0


@dataclass(frozen=True)
class VertexExtras:
    """The columns after the texture ones (attribute numbers): the point size, the user clip distances."""

    point_size: int | None = None  # the column of each point's size (None: the raster state's size)
    clip_distances: int = 0  # how many user clip distances end each row
    sprite_columns: tuple[int, ...] = ()  # the first of each sampling stage's (s, t, r, q) for sprites

    @staticmethod
    def of(key: ShaderKey, points: bool) -> VertexExtras:
        texture = texture_columns(key)
        size = TEXCOORDS + texture if key.writes_point_size else None
        sprites = tuple(range(TEXCOORDS, TEXCOORDS + texture, 4)) if points and key.point_sprite else ()
        return VertexExtras(size, key.clip_plane_count, sprites)


def vertex_rows(out: VertexOutput) -> np.ndarray:
    """(N, CLIP_COLUMNS + ATTRIBUTES + texture columns + extras) rows of the vertex stage's output;
    absent attributes are zero. The extras (VertexExtras) follow: the point size, the clip distances."""
    texture = 0 if out.texcoords is None else out.texcoords.shape[1]
    size = 0 if out.point_sizes is None else 1
    distances = 0 if out.clip_distances is None else out.clip_distances.shape[1]
    rows = np.zeros((out.clip.shape[0], CLIP_COLUMNS + ATTRIBUTES + texture + size + distances))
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
    if out.texcoords is not None:
        attributes[:, TEXCOORDS : TEXCOORDS + texture] = out.texcoords
    if out.point_sizes is not None:
        attributes[:, TEXCOORDS + texture] = out.point_sizes
    if out.clip_distances is not None:
        attributes[:, TEXCOORDS + texture + size :] = out.clip_distances
    return rows


def primitive_slots(primitive_type: int, first: int, count: int) -> np.ndarray:
    """(count, k) positions in the draw's vertex (or index) sequence of primitives first .. first + count - 1,
    the provoking (flat-shading) vertex first."""
    i = np.arange(first, first + count, dtype=np.int64)
    if primitive_type == D3DPT_POINTLIST:
        return i[:, None]
    if primitive_type == D3DPT_LINELIST:
        return np.stack([2 * i, 2 * i + 1], axis=1)
    if primitive_type == D3DPT_LINESTRIP:
        return np.stack([i, i + 1], axis=1)
    if primitive_type == D3DPT_TRIANGLELIST:
        return np.stack([3 * i, 3 * i + 1, 3 * i + 2], axis=1)
    if primitive_type == D3DPT_TRIANGLESTRIP:
        # D3D9: odd strip triangles are wound the other way; the first vertex of triangle i is vertex i
        # (D3DSHADEMODE reference page: flat strip triangles take vertex i).
        odd = (i % 2).astype(bool)
        return np.stack([i, np.where(odd, i + 2, i + 1), np.where(odd, i + 1, i + 2)], axis=1)
    # D3D9: fan triangle i is (0, i+1, i+2) and flat shading takes vertex i+1; the rotation keeps the
    # winding (D3DSHADEMODE reference page).
    return np.stack([i + 1, i + 2, np.zeros_like(i)], axis=1)


def primitive_indices(primitive_type: int, count: int, indices: np.ndarray) -> np.ndarray:
    """(P, k) vertex indices per primitive, the provoking (flat-shading) vertex first."""
    return indices[primitive_slots(primitive_type, 0, count)]


@dataclass
class Primitives:
    """A draw call's primitives after the vertex stage, ready to rasterise."""

    output: VertexOutput  # the vertex stage's output, one row per vertex of the draw
    indices: np.ndarray  # (P, k) the vertex indices of each primitive, the flat-shading vertex first
    vertices: np.ndarray  # (P, k, CLIP_COLUMNS + ATTRIBUTES) their rows, flat shading applied


def _vertex_stage(call: DrawCall, used: np.ndarray | None = None) -> VertexOutput:
    """The vertex stage's output for every vertex of ``call``, or for the vertices ``used`` only."""
    data, stride, count = call.vertices, call.stride, call.vertex_count
    streams = {s.stream: (s.vertices, s.stride) for s in call.streams} if call.streams else None
    if used is not None:
        data, stride, count = _gathered(call.vertices, call.stride, call.layout.extent(0), call, used)
        if streams is not None:
            streams = {
                number: _gathered(vertices, step, call.layout.extent(number), call, used)[:2]
                for number, (vertices, step) in streams.items()
            }
    # D3D9 accepts NaN and Inf inputs; the guards downstream keep them to their own primitives
    with np.errstate(invalid="ignore", over="ignore"):
        out = process_vertices(call.key, call.constants, call.layout, data, stride, count, streams=streams)
        if call.key.stages:
            out.texcoords = stage_coordinates(
                call.key, call.constants, out.texcoord_sets, out.view_positions, out.object_normals, count
            )
    return out


def _gathered(
    vertices: np.ndarray, stride: int, size: int, call: DrawCall, used: np.ndarray
) -> tuple[np.ndarray, int, int]:
    """(bytes, stride, count) of the vertices ``used`` of one stream of ``call``, next to each other
    (missing bytes read as zero)."""
    raw = np.asarray(vertices, dtype=np.uint8).reshape(-1)
    needed = (call.vertex_count - 1) * stride + size
    if raw.size < needed:
        raw = np.concatenate([raw, np.zeros(needed - raw.size, dtype=np.uint8)])
    rows = np.lib.stride_tricks.as_strided(raw, (call.vertex_count, size), (stride, 1), writeable=False)
    return np.ascontiguousarray(rows[used]).reshape(-1), size, used.size


def _rows(call: DrawCall, out: VertexOutput, indices: np.ndarray) -> np.ndarray:
    """(P, k, C) rows of the primitives whose vertices are ``indices`` (P, k) into ``out``."""
    vertices = vertex_rows(out)[indices]
    if call.key.flat and indices.shape[1] > 1:
        # D3D9: flat shading takes colour and specular from the first vertex; the specular alpha
        # (the fog factor) stays interpolated (D3DSHADEMODE reference page).
        vertices[:, 1:, FLAT_COLUMNS] = vertices[:, :1, FLAT_COLUMNS]
    if indices.shape[1] > 1:
        wrap_texcoords(call.key, vertices)
    return vertices


def wrap_texcoords(key: ShaderKey, vertices: np.ndarray) -> None:
    """Moves, in place, each wrapped coordinate of the (P, k, C) ``vertices`` by +-1 where it lies more than
    0.5 from the first vertex's, so that interpolation takes the shorter way round."""
    # D3D9: D3DRS_WRAPn interpolates set n's wrapped coordinates "as if the texture map is a cylinder
    # where 0 and 1 are coincidental", along "the shortest path" between two vertices (D3D "Texture
    # Coordinate Wrapping" and Direct3D 9 "Texture Wrapping" pages): the rasteriser sees the coordinates
    # of the vertex stage's output (after generation and the texture matrix). Per primitive the first
    # vertex (the flat-shading one) stays; another moves by -1 when its coordinate exceeds the first's
    # by more than 0.5, by +1 when it falls short by more than 0.5 (a NaN difference moves nothing).
    for i, stage in enumerate(sampling_stages(key)):
        wrap = stage.texcoord.wrap if stage.texcoord is not None else 0
        for component in range(4):
            if wrap >> component & 1:
                column = CLIP_COLUMNS + TEXCOORDS + 4 * i + component
                with np.errstate(invalid="ignore"):
                    difference = vertices[:, 1:, column] - vertices[:, :1, column]
                    vertices[:, 1:, column] -= (difference > 0.5).astype(np.float64)
                    vertices[:, 1:, column] += (difference < -0.5).astype(np.float64)


def draws_nothing(call: DrawCall) -> bool:
    """Whether ``call`` has no vertex or no primitive to draw."""
    return call.vertex_count <= 0 or vertex_indices(call.primitive_type, call.primitive_count)[0] <= 0


def assemble(call: DrawCall) -> Primitives | None:
    """Runs the vertex stage on ``call`` and groups its vertices into primitives; None if it draws nothing."""
    if draws_nothing(call):
        return None
    out = _vertex_stage(call)
    needed, _ = vertex_indices(call.primitive_type, call.primitive_count)
    if call.indices is not None:
        drawn = np.asarray(call.indices[:needed], dtype=np.int64)
    else:
        drawn = np.arange(needed, dtype=np.int64)
    drawn = np.clip(drawn, 0, call.vertex_count - 1)
    indices = primitive_indices(call.primitive_type, call.primitive_count, drawn)
    return Primitives(out, indices, _rows(call, out, indices))


def primitive_chunks(call: DrawCall, size: int) -> Iterator[tuple[int, np.ndarray]]:
    """(index of the first primitive, the (P, k, C) rows ``assemble`` gives them) for the primitives of
    ``call``, ``size`` at a time; the vertex stage runs on just the vertices each chunk reads, so memory
    stays bounded however large the draw."""
    if draws_nothing(call):
        return
    for first in range(0, call.primitive_count, size):
        slots = primitive_slots(call.primitive_type, first, min(size, call.primitive_count - first))
        named = slots if call.indices is None else call.indices[slots].astype(np.int64)
        named = np.clip(named, 0, call.vertex_count - 1)
        used, inverse = np.unique(named.reshape(-1), return_inverse=True)
        yield first, _rows(call, _vertex_stage(call, used), inverse.reshape(named.shape))
