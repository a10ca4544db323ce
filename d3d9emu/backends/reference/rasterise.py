"""The rasterise step: a draw's primitives to fragments, through clipping, the viewport, snapping,
culling, the fill mode, coverage and perspective-correct interpolation.

The reference backend draws with it, and d3d9emu.lab.explain evaluates one primitive at one pixel
with it, so an explanation takes exactly the steps the rendering took.

Derivatives (for texture LOD) come as a GPU takes them, in 2x2 quads: asked for ``quad_columns``, a
triangle's fragment at (x, y) also carries those columns, perspective-correct, at the centres of its
quad's top-left pixel (x & ~1, y & ~1), of the pixel right of that and of the pixel below it, from the
triangle's plane equations (covered or not), so that ddx and ddy are coarse differences shared by the
quad, as llvmpipe takes them. Points and lines carry their own values three times (no derivatives).
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np

from ...constants import D3DFILL_POINT, D3DFILL_WIREFRAME
from ...ffp.drawcall import RasterState
from .clip import clip_lines, clip_points, clip_triangles
from .primitives import CLIP_COLUMNS, VertexExtras
from .raster import (
    CHUNK,
    SUBPIXEL,
    Scissor,
    front_kept,
    line_fragments,
    point_pixels,
    signed_area,
    snap,
    square_pixels,
    to_screen,
    triangle_fragments,
)


@dataclass
class Fragments:
    """A batch of fragments in draw order: covered pixels and what is interpolated at each."""

    primitive: np.ndarray  # (F,) index of the primitive (before clipping) among those rasterised
    x: np.ndarray  # (F,) pixel column
    y: np.ndarray  # (F,) pixel row
    z: np.ndarray  # (F,) z/w, linear in screen space
    w: np.ndarray  # (F,) clip-space w, perspective-correct
    attributes: np.ndarray  # (F, A) the attribute columns, perspective-correct
    weights: np.ndarray | None = None  # (F, k) perspective-correct weights of the primitive's own vertices
    quad: np.ndarray | None = None  # (F, 3, Q) the quad columns at the quad's top-left, right, below
    back: np.ndarray | None = None  # (F,) bool: of a counter-clockwise triangle (None: all front)
    slope: np.ndarray | None = None  # (F,) the filled triangle's largest |dz/dx|, |dz/dy| (z/w per pixel)


def rasterise(
    vertices: np.ndarray,
    raster: RasterState,
    scissor: Scissor,
    columns: np.ndarray | None = None,
    with_weights: bool = False,
    quad_columns: np.ndarray | None = None,
    extras: VertexExtras | None = None,
) -> Iterator[Fragments]:
    """The fragments of (P, k, CLIP_COLUMNS + A) primitives (k = 1 points, 2 lines, 3 triangles).

    ``columns`` names the attribute columns the caller reads (all when None); of the others a
    fragment may hold zero. ``with_weights`` adds to each fragment the weights of its primitive's own
    k vertices (before clipping), as the attributes were interpolated. ``quad_columns`` (among
    ``columns``) adds ``Fragments.quad``, the values at the fragment's quad's pixels. ``extras`` names the
    columns after the texture ones: point sizes, user clip distances, point sprite coordinates.
    """
    extras = extras or VertexExtras()
    count, k, width = vertices.shape
    n_attributes = width - CLIP_COLUMNS
    columns = np.arange(n_attributes) if columns is None else np.asarray(columns)
    quad = None if quad_columns is None or len(quad_columns) == 0 else np.asarray(quad_columns)
    if with_weights:
        # Columns of the identity travel through clipping and interpolation beside the attributes, so
        # that they come out as the weights of the primitive's own vertices.
        vertices = np.concatenate([vertices, np.broadcast_to(np.eye(k), (count, k, k))], axis=2)
        columns = np.concatenate([columns, n_attributes + np.arange(k)])
    for batch in _primitive_fragments(vertices, raster, scissor, columns, quad, extras):
        if quad is not None and batch.quad is None:
            batch.quad = np.repeat(batch.attributes[:, None, quad], 3, axis=1)
        if with_weights:
            batch.weights = batch.attributes[:, n_attributes:]
            batch.attributes = batch.attributes[:, :n_attributes]
        yield batch


def _primitive_fragments(
    vertices: np.ndarray,
    raster: RasterState,
    scissor: Scissor,
    columns: np.ndarray,
    quad: np.ndarray | None,
    extras: VertexExtras,
) -> Iterator[Fragments]:
    user = extras.clip_distances
    if vertices.shape[1] == 3:
        yield from _triangles(vertices, raster, scissor, columns, quad, user)
    elif vertices.shape[1] == 2:
        segments, parent = clip_lines(vertices, raster.z_clip, user)
        yield from _lines(segments, parent, raster, scissor, columns)
    else:
        points = vertices[:, 0]
        keep = clip_points(points, raster.z_clip, user, raster.viewport[2:])
        yield from _point_squares(points[keep], keep, raster, scissor, extras, quad)


def _triangles(
    vertices: np.ndarray,
    raster: RasterState,
    scissor: Scissor,
    columns: np.ndarray,
    quad: np.ndarray | None,
    user: int = 0,
) -> Iterator[Fragments]:
    clipped = clip_triangles(vertices, raster.z_clip, user)
    tri = clipped.vertices
    if tri.shape[0] == 0:
        return
    sx, sy, _, _ = to_screen(tri, raster.viewport)
    x, y = snap(sx), snap(sy)
    area = signed_area(x, y)
    kept = front_kept(area, raster.cull) & on_screen(sx, sy)
    tri, x, y, area = tri[kept], x[kept], y[kept], area[kept]
    primitive = clipped.parent[kept]
    # D3D9: a triangle running counter-clockwise on screen is a back face (two-sided stencil)
    back_of = np.zeros(vertices.shape[0], dtype=bool)
    back_of[primitive] = area < 0
    if raster.fill == D3DFILL_POINT:
        batches = _points(tri.reshape(-1, tri.shape[2]), np.repeat(primitive, 3), raster, scissor)
    elif raster.fill == D3DFILL_WIREFRAME:
        edges = clipped.edges[kept]
        segments = np.stack([tri, np.roll(tri, -1, axis=1)], axis=2)  # (T, 3, 2, C)
        edge_primitive = np.repeat(primitive, 3)[edges.reshape(-1)]
        batches = _lines(segments[edges], edge_primitive, raster, scissor, columns)
    else:
        batches = _filled_triangles(tri, x, y, area, primitive, raster, scissor, columns, quad)
    for batch in batches:
        batch.back = back_of[batch.primitive]
        yield batch


def _filled_triangles(
    tri: np.ndarray,
    x: np.ndarray,
    y: np.ndarray,
    area: np.ndarray,
    primitive: np.ndarray,
    raster: RasterState,
    scissor: Scissor,
    columns: np.ndarray,
    quad: np.ndarray | None = None,
) -> Iterator[Fragments]:
    # Make every triangle clockwise so that one edge-function sign and one top-left test serve all.
    flip = area < 0
    tri[flip] = tri[flip][:, [0, 2, 1]]
    x[flip] = x[flip][:, [0, 2, 1]]
    y[flip] = y[flip][:, [0, 2, 1]]
    _, _, z, inv_w = to_screen(tri, raster.viewport)
    values = tri[:, :, CLIP_COLUMNS + columns]
    n_attributes = tri.shape[2] - CLIP_COLUMNS
    slope = None
    if raster.depth_bias or raster.slope_scale_depth_bias:
        slope = depth_slopes(x / SUBPIXEL, y / SUBPIXEL, z)
    for frag in triangle_fragments(x, y, scissor):
        t = frag.triangle
        # D3D9: depth (z/w) is interpolated linearly in screen space, colours, fog and texture
        # coordinates perspective-correctly, with 1/w (D3D9 "Rasterization Rules", "Fog Formulas").
        # Written from vertex 0 so that a constant depth stays bitwise constant (24-bit ties).
        zt = z[t]
        depth = (
            zt[:, 0] + frag.weights[:, 1] * (zt[:, 1] - zt[:, 0]) + frag.weights[:, 2] * (zt[:, 2] - zt[:, 0])
        )
        q = frag.weights * inv_w[t]
        batch = _perspective_correct(primitive[t], frag.x, frag.y, depth, q, values[t], columns, n_attributes)
        if quad is not None:
            batch.quad = _quad_values(x[t], y[t], inv_w[t], tri[t][:, :, CLIP_COLUMNS + quad], batch, quad)
        if slope is not None:
            batch.slope = slope[t]
        yield batch


def depth_slopes(x: np.ndarray, y: np.ndarray, z: np.ndarray) -> np.ndarray:
    """The largest of |dz/dx| and |dz/dy| of (T, 3) screen triangles (pixels, z/w), their plane's slopes."""
    # D3D9: SLOPESCALEDEPTHBIAS multiplies max(|dz/dx|, |dz/dy|) of the triangle's depth plane
    # (Direct3D 9 "Depth Bias"; GL's polygon offset factor takes the same slope).
    x1, y1, z1 = x[:, 1] - x[:, 0], y[:, 1] - y[:, 0], z[:, 1] - z[:, 0]
    x2, y2, z2 = x[:, 2] - x[:, 0], y[:, 2] - y[:, 0], z[:, 2] - z[:, 0]
    det = x1 * y2 - x2 * y1
    with np.errstate(divide="ignore", invalid="ignore"):
        dzdx = (z1 * y2 - z2 * y1) / det
        dzdy = (z2 * x1 - z1 * x2) / det
    slope = np.maximum(np.abs(dzdx), np.abs(dzdy))
    return np.where(np.isfinite(slope), slope, 0.0)


def _quad_values(
    x: np.ndarray, y: np.ndarray, inv_w: np.ndarray, values: np.ndarray, batch: Fragments, quad: np.ndarray
) -> np.ndarray:
    """(F, 3, Q) perspective-correct ``values`` (F, 3, Q) of the fragments' triangles (snapped (F, 3)
    ``x``, ``y``, clockwise) at their quads' top-left pixel centre, the one right of it and the one below."""
    s = SUBPIXEL
    dx = np.roll(x, -1, axis=1) - x
    dy = np.roll(y, -1, axis=1) - y
    area = signed_area(x, y).astype(np.float64)
    x0, y0 = batch.x & ~1, batch.y & ~1
    out = np.empty((x.shape[0], 3, values.shape[2]))
    own = batch.attributes[:, quad]
    for k, (px, py) in enumerate(((x0, y0), (x0 + 1, y0), (x0, y0 + 1))):
        # The edge functions of raster.triangle_fragments, evaluated at any pixel centre.
        edges = dx * (py[:, None] * s - y) - dy * (px[:, None] * s - x)
        q = edges[:, [1, 2, 0]].astype(np.float64) / area[:, None] * inv_w
        total = q.sum(axis=1)
        with np.errstate(divide="ignore", invalid="ignore"):
            at = np.einsum("fi,fic->fc", q, values) / total[:, None]
        # Beyond the horizon of a steep perspective the plane has no value: no derivative there.
        usable = (total > 0) & np.isfinite(at).all(axis=1)
        out[:, k] = np.where(usable[:, None], at, own)
    return out


def _lines(
    segments: np.ndarray,
    primitive: np.ndarray,
    raster: RasterState,
    scissor: Scissor,
    columns: np.ndarray,
) -> Iterator[Fragments]:
    if segments.shape[0] == 0:
        return
    sx, sy, z, inv_w = to_screen(segments, raster.viewport)
    kept = on_screen(sx, sy)
    if not kept.all():
        segments, primitive, sx, sy, z, inv_w = (a[kept] for a in (segments, primitive, sx, sy, z, inv_w))
    n_attributes = segments.shape[2] - CLIP_COLUMNS
    for group in _segment_groups(sx, sy):
        frag = line_fragments(sx[group], sy[group], scissor)
        s, t = frag.segment + group.start, frag.t
        depth = z[s, 0] + t * (z[s, 1] - z[s, 0])
        q = np.stack([(1.0 - t) * inv_w[s, 0], t * inv_w[s, 1]], axis=1)
        values = segments[:, :, CLIP_COLUMNS + columns][s]
        yield _perspective_correct(primitive[s], frag.x, frag.y, depth, q, values, columns, n_attributes)


def _segment_groups(sx: np.ndarray, sy: np.ndarray) -> Iterator[slice]:
    """Consecutive (S, 2) screen segments in groups of about CHUNK pixels (a long one alone), so that the
    fragments of a batch stay bounded like a triangle batch's."""
    pixels = np.maximum(np.abs(sx[:, 1] - sx[:, 0]), np.abs(sy[:, 1] - sy[:, 0])) + 2.0
    ends = np.cumsum(pixels)
    start = 0
    while start < sx.shape[0]:
        base = ends[start - 1] if start else 0.0
        stop = max(int(np.searchsorted(ends, base + CHUNK, side="right")), start + 1)
        yield slice(start, stop)
        start = stop


def on_screen(sx: np.ndarray, sy: np.ndarray) -> np.ndarray:
    """Which (P, k) primitives have finite screen positions. Clipping keeps w > 0, but a finite position
    near the float range (a 1e30 matrix entry) can still divide to Inf or NaN: such a primitive is
    dropped, as one with a NaN or Inf input position is."""
    with np.errstate(invalid="ignore"):
        return np.isfinite(sx).all(axis=1) & np.isfinite(sy).all(axis=1)


def _points(
    points: np.ndarray, primitive: np.ndarray, raster: RasterState, scissor: Scissor
) -> Iterator[Fragments]:
    if points.shape[0] == 0:
        return
    sx, sy, z, inv_w = to_screen(points, raster.viewport)
    index, px, py = point_pixels(sx, sy, scissor)
    yield Fragments(primitive[index], px, py, z[index], 1.0 / inv_w[index], points[index, CLIP_COLUMNS:])


def _point_squares(
    points: np.ndarray,
    primitive: np.ndarray,
    raster: RasterState,
    scissor: Scissor,
    extras: VertexExtras,
    quad: np.ndarray | None,
) -> Iterator[Fragments]:
    """The pixels of point-list points: squares of their sizes, sprite coordinates where asked."""
    if points.shape[0] == 0:
        return
    sx, sy, z, inv_w = to_screen(points, raster.viewport)
    if extras.point_size is None:
        sizes = np.full(points.shape[0], raster.point_size)
    else:
        sizes = points[:, CLIP_COLUMNS + extras.point_size]
    index, px, py = square_pixels(sx, sy, sizes, scissor)
    attributes = points[index, CLIP_COLUMNS:].copy()
    batch = Fragments(primitive[index], px, py, z[index], 1.0 / inv_w[index], attributes)
    if extras.sprite_columns:
        size = sizes[index]
        left, top = sx[index] - size / 2.0, sy[index] - size / 2.0

        def sprite(x: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
            # D3D9: a sprite's coordinates run from (0, 0) at its top left to (1, 1) at its bottom right
            # over the square, taken at the pixel centres ("Point Sprites" page; oracle scene points,
            # dump sprite)
            return (x - left) / size, (y - top) / size

        s, t = sprite(px.astype(np.float64), py.astype(np.float64))
        for column in extras.sprite_columns:
            attributes[:, column : column + 4] = np.stack([s, t, np.ones_like(s), np.ones_like(s)], axis=1)
        if quad is not None:
            batch.quad = np.repeat(attributes[:, None, quad], 3, axis=1)
            x0, y0 = (px & ~1).astype(np.float64), (py & ~1).astype(np.float64)
            for k, (qx, qy) in enumerate(((x0, y0), (x0 + 1, y0), (x0, y0 + 1))):
                qs, qt = sprite(qx, qy)
                for column in extras.sprite_columns:
                    for offset, value in ((0, qs), (1, qt)):
                        where = np.nonzero(quad == column + offset)[0]
                        if where.size:
                            batch.quad[:, k, where[0]] = value
    yield batch


def _perspective_correct(
    primitive: np.ndarray,
    x: np.ndarray,
    y: np.ndarray,
    z: np.ndarray,
    q: np.ndarray,
    values: np.ndarray,
    columns: np.ndarray,
    n_attributes: int,
) -> Fragments:
    """Fragments whose ``columns`` are the (F, k, n) corner ``values`` weighted by ``q`` (F, k), the
    screen-space weights times each corner's 1/w, normalised here."""
    total = q.sum(axis=1)
    q = q / total[:, None]
    attributes = np.zeros((q.shape[0], n_attributes))
    attributes[:, columns] = np.einsum("fi,fic->fc", q, values)
    return Fragments(primitive, x, y, z, 1.0 / total, attributes)
