"""D3D9 rasterisation rules in numpy: coverage of triangles, lines and points, and the output merger.

Screen space is D3D's: x right, y down, pixel centre (i, j) at the integer coordinates (i, j).
Vertices are snapped to 1/256 pixel and edge functions evaluated in exact integer arithmetic, so the
top-left rule decides every pixel centre that lies on an edge and adjacent triangles never share or
miss a pixel. Coverage is generated for many triangles at once from their bounding boxes.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from dataclasses import dataclass

import numpy as np

from ...constants import (
    D3DCMP_EQUAL,
    D3DCMP_GREATER,
    D3DCMP_GREATEREQUAL,
    D3DCMP_LESS,
    D3DCMP_LESSEQUAL,
    D3DCMP_NEVER,
    D3DCMP_NOTEQUAL,
    D3DCULL_CCW,
    D3DCULL_CW,
)

SUBPIXEL = 256  # D3D10-class hardware and llvmpipe snap to 8 fractional bits
CHUNK = 1 << 18  # candidate pixels per batch


def to_screen(clip: np.ndarray, viewport: tuple[int, int, int, int]) -> tuple[np.ndarray, ...]:
    """(sx, sy, z/w, 1/w) of clip-space rows ``clip[..., :4]`` (w > 0 after clipping)."""
    x0, y0, width, height = viewport
    inv_w = 1.0 / clip[..., 3]
    # D3D9: screen x = X + (1 + x/w) * Width/2 and y = Y + (1 - y/w) * Height/2, pixel centres at
    # integers (D3D9 "Viewports and Clipping", "Rasterization Rules").
    sx = x0 + (1.0 + clip[..., 0] * inv_w) * (width / 2.0)
    sy = y0 + (1.0 - clip[..., 1] * inv_w) * (height / 2.0)
    return sx, sy, clip[..., 2] * inv_w, inv_w


def snap(coordinate: np.ndarray) -> np.ndarray:
    """Screen coordinates in integer 1/256 pixel units."""
    return np.rint(coordinate * SUBPIXEL).astype(np.int64)


def signed_area(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Twice the signed area of (T, 3) snapped triangles; positive is clockwise on screen (y down)."""
    return (x[:, 1] - x[:, 0]) * (y[:, 2] - y[:, 0]) - (x[:, 2] - x[:, 0]) * (y[:, 1] - y[:, 0])


def front_kept(area: np.ndarray, cull: int) -> np.ndarray:
    """Which triangles survive CULLMODE (degenerate ones never do)."""
    # D3D9: D3DCULL_CCW (the default) culls triangles whose vertices run counter-clockwise on screen,
    # D3DCULL_CW the clockwise ones (D3DCULL reference page; oracle culling scenes).
    if cull == D3DCULL_CCW:
        return area > 0
    if cull == D3DCULL_CW:
        return area < 0
    return area != 0


@dataclass
class Scissor:
    """The pixel rectangle [x0, x1) x [y0, y1) drawing may touch: the viewport inside the target."""

    x0: int
    y0: int
    x1: int
    y1: int

    @staticmethod
    def of(viewport: tuple[int, int, int, int], width: int, height: int) -> Scissor:
        x, y, w, h = viewport
        return Scissor(max(x, 0), max(y, 0), min(x + w, width), min(y + h, height))


@dataclass
class TriangleFragments:
    """Covered pixel centres of a batch of triangles, in triangle order."""

    triangle: np.ndarray  # (F,) index into the triangles given
    x: np.ndarray  # (F,) pixel column
    y: np.ndarray  # (F,) pixel row
    weights: np.ndarray  # (F, 3) screen-space barycentric weights of the three vertices


def triangle_fragments(x: np.ndarray, y: np.ndarray, scissor: Scissor) -> Iterator[TriangleFragments]:
    """Pixels covered by (T, 3) snapped triangles of positive area, in batches of bounding boxes."""
    n_tri = x.shape[0]
    if n_tri == 0:
        return
    s = SUBPIXEL
    xmin = np.maximum(-((-x.min(axis=1)) // s), scissor.x0)
    xmax = np.minimum(x.max(axis=1) // s, scissor.x1 - 1)
    ymin = np.maximum(-((-y.min(axis=1)) // s), scissor.y0)
    ymax = np.minimum(y.max(axis=1) // s, scissor.y1 - 1)
    box_w = np.maximum(xmax - xmin + 1, 0)
    box_h = np.maximum(ymax - ymin + 1, 0)
    # Bounding boxes larger than a batch are cut into bands of rows, so memory stays bounded.
    band_rows = np.maximum(CHUNK // np.maximum(box_w, 1), 1)
    bands = np.where(box_h > 0, -(-box_h // band_rows), 0)
    band_tri = np.repeat(np.arange(n_tri), bands)
    band_index = np.arange(band_tri.size) - np.repeat(np.cumsum(bands) - bands, bands)
    band_y0 = ymin[band_tri] + band_index * band_rows[band_tri]
    band_h = np.minimum(band_rows[band_tri], ymax[band_tri] + 1 - band_y0)
    sizes = box_w[band_tri] * band_h
    ends = np.cumsum(sizes)
    area = signed_area(x, y).astype(np.float64)

    # Edge k runs from vertex k to vertex k+1; the weight of vertex k is the edge opposite it.
    ax = x
    ay = y
    dx = np.roll(x, -1, axis=1) - x
    dy = np.roll(y, -1, axis=1) - y
    # D3D9: top-left fill rule: a centre exactly on an edge is inside only for a top edge (horizontal,
    # interior below) or a left edge (D3D9 "Rasterization Rules"). With clockwise order in y-down
    # screen space those are dy == 0, dx > 0 and dy < 0.
    top_left = ((dy == 0) & (dx > 0)) | (dy < 0)

    start = 0
    while start < band_tri.size:
        base = ends[start - 1] if start else 0
        stop = int(np.searchsorted(ends, base + CHUNK, side="right"))
        stop = max(stop, start + 1)
        counts = sizes[start:stop]
        total = int(counts.sum())
        if total:
            band = np.repeat(np.arange(start, stop), counts)
            offsets = np.repeat(np.cumsum(counts) - counts, counts)
            local = np.arange(total) - offsets
            tri = band_tri[band]
            width = box_w[tri]
            px = xmin[tri] + local % width
            py = band_y0[band] + local // width
            cx = px * s
            cy = py * s
            edges = dx[tri] * (cy[:, None] - ay[tri]) - dy[tri] * (cx[:, None] - ax[tri])  # (F, 3)
            inside = ((edges > 0) | ((edges == 0) & top_left[tri])).all(axis=1)
            tri, px, py, edges = tri[inside], px[inside], py[inside], edges[inside]
            weights = edges[:, [1, 2, 0]].astype(np.float64) / area[tri, None]
            yield TriangleFragments(tri, px, py, weights)
        start = stop


@dataclass
class LineFragments:
    """Pixels of a batch of segments, each with its screen-space parameter t from vertex 0 to 1."""

    segment: np.ndarray
    x: np.ndarray
    y: np.ndarray
    t: np.ndarray


def line_fragments(sx: np.ndarray, sy: np.ndarray, scissor: Scissor) -> LineFragments:
    """Pixels of (S, 2) screen segments by the diamond-exit rule.

    A pixel is drawn when the segment meets its diamond |x - i| + |y - j| < 1/2 and does not end inside
    it; so a segment's first pixel is drawn and its last is not, and a strip or the edges of a wireframe
    triangle draw each shared vertex once.
    """
    # D3D9: lines follow the diamond-exit rule, like GL (D3D9 "Rasterization Rules", line section; Wine
    # ignores D3DRS_LASTPIXEL, so the last pixel stays undrawn as in the oracle).
    sx = snap(sx) / SUBPIXEL
    sy = snap(sy) / SUBPIXEL
    x0, x1 = sx[:, 0], sx[:, 1]
    y0, y1 = sy[:, 0], sy[:, 1]
    x_major = np.abs(x1 - x0) >= np.abs(y1 - y0)
    a0 = np.where(x_major, x0, y0)
    a1 = np.where(x_major, x1, y1)
    b0 = np.where(x_major, y0, x0)
    b1 = np.where(x_major, y1, x1)
    # Mirror the major axis so that every segment runs towards +a; the diamonds are symmetric.
    sign = np.where(a1 >= a0, 1.0, -1.0)
    a0, a1 = a0 * sign, a1 * sign
    first = np.ceil(a0 - 0.5).astype(np.int64)
    last = np.floor(a1 + 0.5).astype(np.int64)
    counts = np.maximum(last - first + 1, 0)
    seg = np.repeat(np.arange(sx.shape[0]), counts)
    k = np.arange(int(counts.sum())) - np.repeat(np.cumsum(counts) - counts, counts)
    i = (first[seg] + k).astype(np.float64)
    sa0, sa1, sb0, sb1 = a0[seg], a1[seg], b0[seg], b1[seg]
    span = sa1 - sa0
    t = np.clip(np.divide(i - sa0, span, out=np.zeros_like(span), where=span != 0), 0.0, 1.0)
    crosses = (sa0 <= i) & (i <= sa1)
    # Crossing the diamond's minor diagonal meets the diamond nearest the crossing (|slope| <= 1); a
    # segment starting past that diagonal meets only the diamond it starts in.
    # A tie on the minor axis goes to the side the top-left rule gives the line's one-pixel-wide
    # parallelogram: the upper (left) boundary is inclusive unless an x-major line runs down-right.
    minor_exact = np.where(crosses, sb0 + t * (sb1 - sb0), sb0)
    upper_exclusive = x_major[seg] & ((y1 - y0) * (x1 - x0) > 0)[seg]
    j = np.where(upper_exclusive, np.floor(minor_exact + 0.5), np.ceil(minor_exact - 0.5))
    starts_inside = np.abs(sa0 - i) + np.abs(sb0 - j) < 0.5
    ends_inside = np.abs(sa1 - i) + np.abs(sb1 - j) < 0.5
    drawn = (crosses | ((i < sa0) & starts_inside)) & ~ends_inside
    seg, i, j, t = seg[drawn], i[drawn], j[drawn], t[drawn]
    major = (i * sign[seg]).astype(np.int64)
    minor = j.astype(np.int64)
    px = np.where(x_major[seg], major, minor)
    py = np.where(x_major[seg], minor, major)
    inside = (px >= scissor.x0) & (px < scissor.x1) & (py >= scissor.y0) & (py < scissor.y1)
    return LineFragments(seg[inside], px[inside], py[inside], t[inside])


def point_pixels(sx: np.ndarray, sy: np.ndarray, scissor: Scissor) -> tuple[np.ndarray, ...]:
    """(index, x, y) of one-pixel points: the pixel whose centre is nearest, ties to the right/below."""
    # D3D9: a point is a one-pixel square centred on the vertex, filled by the top-left rule
    # (D3D9 "Point Rules"), so pixel i takes the points with i - 0.5 <= x < i + 0.5.
    px = np.floor(sx + 0.5).astype(np.int64)
    py = np.floor(sy + 0.5).astype(np.int64)
    inside = (px >= scissor.x0) & (px < scissor.x1) & (py >= scissor.y0) & (py < scissor.y1)
    index = np.nonzero(inside)[0]
    return index, px[index], py[index]


def square_pixels(
    sx: np.ndarray, sy: np.ndarray, sizes: np.ndarray, scissor: Scissor
) -> tuple[np.ndarray, ...]:
    """(index, x, y) of the pixels of points drawn as squares ``sizes`` wide centred on (sx, sy)."""
    # D3D9: a point of size S covers the pixel centres inside the S x S square centred on it, the top
    # and left edges included, the bottom and right ones not (D3D9 "Point Rules"; oracle scene points:
    # sizes 1 to 5 and 2.5 at integer, half and quarter positions)
    # The square's edges are snapped to 1/256 pixel like vertices (a size 12 computed as 11.9999996 covers
    # 12 pixels, as on the oracle: scene point_scale, dump c).
    half = sizes / 2.0
    s = SUBPIXEL
    x0, x1 = -((-snap(sx - half)) // s), -((-snap(sx + half)) // s)
    y0, y1 = -((-snap(sy - half)) // s), -((-snap(sy + half)) // s)
    x0, x1 = np.maximum(x0, scissor.x0), np.minimum(x1, scissor.x1)
    y0, y1 = np.maximum(y0, scissor.y0), np.minimum(y1, scissor.y1)
    width, height = np.maximum(x1 - x0, 0), np.maximum(y1 - y0, 0)
    counts = width * height
    index = np.repeat(np.arange(sx.shape[0]), counts)
    local = np.arange(int(counts.sum())) - np.repeat(np.cumsum(counts) - counts, counts)
    px = x0[index] + local % np.maximum(width[index], 1)
    py = y0[index] + local // np.maximum(width[index], 1)
    return index, px, py


COMPARISONS: dict[int, Callable[[np.ndarray, np.ndarray | float], np.ndarray]] = {
    D3DCMP_LESS: np.less,
    D3DCMP_EQUAL: np.equal,
    D3DCMP_LESSEQUAL: np.less_equal,
    D3DCMP_GREATER: np.greater,
    D3DCMP_NOTEQUAL: np.not_equal,
    D3DCMP_GREATEREQUAL: np.greater_equal,
}


def compare(func: int, value: np.ndarray, reference: np.ndarray | float) -> np.ndarray:
    """D3DCMPFUNC ``value func reference``: NEVER passes nothing, ALWAYS (or an unknown func) all."""
    if func == D3DCMP_NEVER:
        return np.zeros(np.shape(value), dtype=bool)
    test = COMPARISONS.get(func)
    return np.ones(np.shape(value), dtype=bool) if test is None else test(value, reference)
