"""The reference backend: the D3D9 fixed-function pipeline evaluated in float64 numpy.

It shares with the GL backend only the draw call (shader key, prepared constants, raster state,
vertex bytes); the equations, clipping and rasterisation are its own, so a disagreement between the
two backends exposes a bug in one of them.

Rules followed here and not spelled out elsewhere:

- Lines (line lists and strips, and WIREFRAME edges) follow the diamond-exit rule exactly on
  endpoints snapped to 1/256 pixel (``raster.line_fragments``): a segment draws its first pixel and
  not its last, as Wine does (it ignores LASTPIXEL). llvmpipe, under the oracle, differs on a few
  pixels: it leaves out the first pixel of y-major lines running up that start exactly on a pixel
  centre, and breaks some exact minor-axis ties the other way.
- POINT fill draws each vertex of every triangle kept by culling as a one-pixel point.
- Flat shading gives all vertices of a primitive the colours of its first vertex before clipping;
  the fog factor stays interpolated.
"""

from __future__ import annotations

import numpy as np

from ...ffp.constants import FFConstants
from ...ffp.drawcall import DrawCall, vertex_indices
from ...ffp.key import FogSource, ShaderKey
from .clip import clip_lines, clip_points, clip_triangles
from .output import ReferenceTarget, merge, quantize_depth
from .raster import (
    Scissor,
    compare,
    front_kept,
    line_fragments,
    point_pixels,
    signed_area,
    snap,
    to_screen,
    triangle_fragments,
)
from .vertex import VertexOutput, fog_from_distance, light_vertices, process_vertices

FILL_POINT, FILL_WIREFRAME = 1, 2

# A vertex row: clip x, y, z, w, then the attributes below (indices relative to the attributes).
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


def _used_columns(key: ShaderKey) -> np.ndarray:
    """The attribute columns the pixel stage of ``key`` reads (the others need no interpolation)."""
    parts = [VERTEX_DIFFUSE, VERTEX_SPECULAR, VIEW_POSITION, NORMAL] if key.per_pixel else [COLOR0, COLOR1]
    columns = [c for part in parts for c in range(part.start, part.stop)]
    if key.fog_source in (FogSource.SPECULAR_ALPHA, FogSource.VERTEX_DEPTH, FogSource.VERTEX_RANGE):
        columns.append(FOG)
    return np.array(columns)


def _interpolate(weights: np.ndarray, corners: np.ndarray, columns: np.ndarray) -> np.ndarray:
    """(F, ATTRIBUTES) rows: sum of ``weights`` (F, k) times ``corners`` (F, k, n) in ``columns``."""
    rows = np.empty((weights.shape[0], ATTRIBUTES))
    rows[:, columns] = np.einsum("fi,fic->fc", weights, corners)
    return rows


def _vertex_rows(out: VertexOutput) -> np.ndarray:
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


def _primitives(primitive_type: int, count: int, indices: np.ndarray) -> np.ndarray:
    """(P, k) vertex indices per primitive, the provoking (flat-shading) vertex first."""
    if primitive_type == 1:
        return indices[:count, None]
    if primitive_type == 2:
        return indices[: 2 * count].reshape(-1, 2)
    if primitive_type == 3:
        return np.stack([indices[:count], indices[1 : count + 1]], axis=1)
    if primitive_type == 4:
        return indices[: 3 * count].reshape(-1, 3)
    i = np.arange(count)
    if primitive_type == 5:
        # D3D9: odd strip triangles are wound the other way; the first vertex of triangle i is vertex i
        # (D3DSHADEMODE reference page: flat strip triangles take vertex i).
        odd = (i % 2).astype(bool)
        second = np.where(odd, i + 2, i + 1)
        third = np.where(odd, i + 1, i + 2)
        return np.stack([indices[i], indices[second], indices[third]], axis=1)
    # D3D9: fan triangle i is (0, i+1, i+2) and flat shading takes vertex i+1; the rotation keeps the
    # winding (D3DSHADEMODE reference page).
    return np.stack([indices[i + 1], indices[i + 2], np.repeat(indices[0], count)], axis=1)


def shade(
    key: ShaderKey, constants: FFConstants, rows: np.ndarray, depth: np.ndarray, w: np.ndarray
) -> np.ndarray:
    """(F, 4) fragment colours from interpolated vertex rows (without the clip columns)."""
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
    color = np.array(color0)
    if key.specular:
        # D3D9: SPECULARENABLE adds the specular rgb after the texture stages, before fog; wined3d and
        # DXVK add it unsaturated, the render target clamps at the end.
        color[:, :3] += color1[:, :3]
    source = key.fog_source
    if source is FogSource.NONE:
        return color
    if source is FogSource.TABLE_Z:
        fog = fog_from_distance(key, constants, depth)
    elif source is FogSource.TABLE_W:
        fog = fog_from_distance(key, constants, w)
    else:
        fog = np.clip(rows[:, FOG], 0.0, 1.0)
    # D3D9: C = f * C + (1 - f) * FOGCOLOR (D3D9 "Fog Formulas"), alpha untouched.
    color[:, :3] = fog[:, None] * color[:, :3] + (1.0 - fog[:, None]) * constants.fog_color[None, :3]
    return color


def _alpha_passes(constants: FFConstants, color: np.ndarray) -> np.ndarray:
    # D3D9: the alpha test compares the 8-bit fragment alpha with ALPHAREF's low byte (D3DRS_ALPHAREF).
    alpha8 = np.floor(np.clip(color[:, 3], 0.0, 1.0) * 255.0 + 0.5)
    return compare(constants.alpha_func, alpha8, round(constants.alpha_ref * 255.0))


Batch = tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]


def _fragments(
    call: DrawCall,
    px: np.ndarray,
    py: np.ndarray,
    z: np.ndarray,
    w: np.ndarray,
    rows: np.ndarray,
    ids: np.ndarray,
    target: ReferenceTarget,
) -> Batch | None:
    """Shaded, alpha-tested fragments: (flat pixel index, depth, RGBA, primitive id)."""
    if px.size == 0:
        return None
    min_z, max_z = call.raster.depth_range
    # D3D9: the viewport maps z/w in [0, 1] to [MinZ, MaxZ] (D3DVIEWPORT9).
    depth = min_z + np.clip(z, 0.0, 1.0) * (max_z - min_z)
    color = shade(call.key, call.constants, rows, depth, w)
    depth = quantize_depth(depth)
    if call.key.alpha_test:
        keep = _alpha_passes(call.constants, color)
        px, py, depth, color, ids = px[keep], py[keep], depth[keep], color[keep], ids[keep]
    return py * target.width + px, depth, color, ids


def _merge(target: ReferenceTarget, call: DrawCall, batches: list[Batch | None]) -> None:
    kept = [b for b in batches if b is not None]
    if kept:
        merge(target, call.raster, *(np.concatenate([b[i] for b in kept]) for i in range(4)))


class ReferenceBackend:
    """Renders draw calls in float64 numpy, following the D3D9 rules directly."""

    description = "reference: numpy float64"

    def __init__(self) -> None:
        self._next_primitive = 0

    @property
    def next_primitive_id(self) -> int:
        """The id the next primitive drawn will write into a target's ``primitive`` array."""
        return self._next_primitive

    def create_target(self, width: int, height: int) -> ReferenceTarget:
        return ReferenceTarget.create(width, height)

    def clear(
        self,
        target: ReferenceTarget,
        rects: list[tuple[int, int, int, int]],
        color: int | None,
        z: float | None,
    ) -> None:
        rgba = None
        if color is not None:
            c = color & 0xFFFFFFFF
            rgba = np.array([(c >> 16) & 255, (c >> 8) & 255, c & 255, (c >> 24) & 255], dtype=np.uint8)
        for x1, y1, x2, y2 in rects:
            x1, y1 = max(x1, 0), max(y1, 0)
            x2, y2 = min(x2, target.width), min(y2, target.height)
            if x2 <= x1 or y2 <= y1:
                continue
            if rgba is not None:
                target.color[y1:y2, x1:x2] = rgba
                target.primitive[y1:y2, x1:x2] = -1
            if z is not None:
                target.depth[y1:y2, x1:x2] = quantize_depth(np.float64(z))

    def read_color(self, target: ReferenceTarget) -> np.ndarray:
        return target.color.copy()

    def cache_info(self) -> dict[str, int]:
        return {"programs": 0, "hits": 0, "misses": 0, "compilations": 0}

    def release_target(self, target: ReferenceTarget) -> None:
        pass

    # --- drawing --------------------------------------------------------------------------------
    def draw(self, target: ReferenceTarget, call: DrawCall) -> None:
        needed, _ = vertex_indices(call.primitive_type, call.primitive_count)
        if call.vertex_count <= 0 or needed <= 0:
            return
        key, constants, raster = call.key, call.constants, call.raster
        # D3D9 accepts NaN and Inf inputs; the guards downstream keep them to their own primitives
        with np.errstate(invalid="ignore", over="ignore"):
            out = process_vertices(key, constants, call.layout, call.vertices, call.stride, call.vertex_count)
        rows = _vertex_rows(out)
        if call.indices is not None:
            indices = np.asarray(call.indices[:needed], dtype=np.int64)
        else:
            indices = np.arange(needed, dtype=np.int64)
        indices = np.clip(indices, 0, call.vertex_count - 1)
        primitives = _primitives(call.primitive_type, call.primitive_count, indices)
        vertices = rows[primitives]  # (P, k, C)
        if key.flat and primitives.shape[1] > 1:
            # D3D9: flat shading takes colour and specular from the first vertex; the specular alpha
            # (the fog factor) stays interpolated (D3DSHADEMODE reference page).
            vertices[:, 1:, FLAT_COLUMNS] = vertices[:, :1, FLAT_COLUMNS]
        first_id = self._next_primitive
        self._next_primitive += primitives.shape[0]
        scissor = Scissor.of(raster.viewport, target.width, target.height)
        if primitives.shape[1] == 3:
            self._triangles(target, call, vertices, first_id, scissor)
        elif primitives.shape[1] == 2:
            kept_lines, parent = clip_lines(vertices)
            self._lines(target, call, kept_lines, first_id + parent, scissor)
        else:
            points = vertices[:, 0]
            keep = clip_points(points)
            self._points(target, call, points[keep], first_id + keep, scissor)

    def _triangles(
        self, target: ReferenceTarget, call: DrawCall, vertices: np.ndarray, first_id: int, scissor: Scissor
    ) -> None:
        clipped = clip_triangles(vertices)
        tri = clipped.vertices
        if tri.shape[0] == 0:
            return
        sx, sy, _, _ = to_screen(tri, call.raster.viewport)
        x, y = snap(sx), snap(sy)
        area = signed_area(x, y)
        kept = front_kept(area, call.raster.cull)
        tri, x, y, area = tri[kept], x[kept], y[kept], area[kept]
        ids = first_id + clipped.parent[kept]
        edges = clipped.edges[kept]
        fill = call.raster.fill
        if fill == FILL_POINT:
            self._points(target, call, tri.reshape(-1, tri.shape[2]), np.repeat(ids, 3), scissor)
            return
        if fill == FILL_WIREFRAME:
            segments = np.stack([tri, np.roll(tri, -1, axis=1)], axis=2)  # (T, 3, 2, C)
            self._lines(target, call, segments[edges], np.repeat(ids, 3)[edges.reshape(-1)], scissor)
            return
        # Make every triangle clockwise so that one edge-function sign and one top-left test serve all.
        flip = area < 0
        tri[flip] = tri[flip][:, [0, 2, 1]]
        x[flip] = x[flip][:, [0, 2, 1]]
        y[flip] = y[flip][:, [0, 2, 1]]
        _, _, z, inv_w = to_screen(tri, call.raster.viewport)
        columns = _used_columns(call.key)
        attributes = tri[:, :, CLIP_COLUMNS + columns]
        batches: list[Batch | None] = []
        for frag in triangle_fragments(x, y, scissor):
            t = frag.triangle
            # D3D9: depth (z/w) is interpolated linearly in screen space, colours, fog and texture
            # coordinates perspective-correctly, with 1/w (D3D9 "Rasterization Rules", "Fog Formulas").
            # Written from vertex 0 so that a constant depth stays bitwise constant (24-bit ties).
            zt = z[t]
            depth = (
                zt[:, 0]
                + frag.weights[:, 1] * (zt[:, 1] - zt[:, 0])
                + frag.weights[:, 2] * (zt[:, 2] - zt[:, 0])
            )
            q = frag.weights * inv_w[t]
            total = q.sum(axis=1)
            q /= total[:, None]
            interpolated = _interpolate(q, attributes[t], columns)
            batches.append(_fragments(call, frag.x, frag.y, depth, 1.0 / total, interpolated, ids[t], target))
        _merge(target, call, batches)

    def _lines(
        self, target: ReferenceTarget, call: DrawCall, segments: np.ndarray, ids: np.ndarray, scissor: Scissor
    ) -> None:
        if segments.shape[0] == 0:
            return
        sx, sy, z, inv_w = to_screen(segments, call.raster.viewport)
        frag = line_fragments(sx, sy, scissor)
        s = frag.segment
        t = frag.t
        depth = z[s, 0] + t * (z[s, 1] - z[s, 0])
        q = np.stack([(1.0 - t) * inv_w[s, 0], t * inv_w[s, 1]], axis=1)
        total = q.sum(axis=1)
        q /= total[:, None]
        columns = _used_columns(call.key)
        interpolated = _interpolate(q, segments[:, :, CLIP_COLUMNS + columns][s], columns)
        _merge(
            target, call, [_fragments(call, frag.x, frag.y, depth, 1.0 / total, interpolated, ids[s], target)]
        )

    def _points(
        self, target: ReferenceTarget, call: DrawCall, points: np.ndarray, ids: np.ndarray, scissor: Scissor
    ) -> None:
        if points.shape[0] == 0:
            return
        sx, sy, z, inv_w = to_screen(points, call.raster.viewport)
        index, px, py = point_pixels(sx, sy, scissor)
        batch = _fragments(
            call, px, py, z[index], 1.0 / inv_w[index], points[index, CLIP_COLUMNS:], ids[index], target
        )
        _merge(target, call, [batch])
