"""Homogeneous clipping of triangles, lines and points, vectorised over primitives.

Vertices are rows ``[x, y, z, w, attributes...]`` in clip space; attributes are interpolated linearly
in clip space, which keeps the later perspective-correct interpolation exact.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

# A guard band of 8 viewports either way: x and y beyond it are clipped so that screen coordinates stay
# small enough for exact fixed-point edge functions; inside it the viewport scissor does the rest.
GUARD_BAND = 8.0
W_EPSILON = 1e-12


def clip_planes(z_planes: bool = True) -> np.ndarray:
    """(P, 4) plane coefficients: a vertex is inside a plane where ``plane . (x, y, z, w) >= 0``.

    Without ``z_planes`` the near and far planes become w >= 0, which the w > 0 plane already asks.
    """
    g = GUARD_BAND
    planes = np.array(
        [
            # D3D9: clip volume 0 <= z <= w (D3D9 "Clipping Volumes"); z >= 0 is the near plane.
            [0.0, 0.0, 1.0, 0.0],
            [0.0, 0.0, -1.0, 1.0],
            [0.0, 0.0, 0.0, 1.0],  # w > 0 (with W_EPSILON): nothing behind the eye
            [1.0, 0.0, 0.0, g],
            [-1.0, 0.0, 0.0, g],
            [0.0, 1.0, 0.0, g],
            [0.0, -1.0, 0.0, g],
        ]
    )
    if not z_planes:
        planes[:2] = [0.0, 0.0, 0.0, 1.0]
    return planes


def _distances(vertices: np.ndarray, plane: np.ndarray | int, index: int) -> np.ndarray:
    """Signed distances to ``plane``: a clip-space plane, or (an int) the column holding a user clip
    plane's distance."""
    if isinstance(plane, int):
        return vertices[..., plane]
    d = vertices[..., :4] @ plane
    return d - W_EPSILON if index == 2 else d


def all_planes(z_planes: bool, user: int, width: int) -> list[np.ndarray | int]:
    """The view-volume planes, then the columns of the ``user`` clip distances that end rows ``width``
    wide."""
    # D3D9: user clip planes clip like the view volume's, by the distance interpolated along the
    # primitive (SetClipPlane page); GL's gl_ClipDistance does the same
    return [*clip_planes(z_planes), *range(width - user, width)]


def _finite_only(vertices: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(which primitives of (P, k, C) rows have finite positions, the rows with the others zeroed)."""
    # D3D9: a primitive with a NaN or Inf position is dropped and the others of the draw are drawn
    # (oracle scene stability_nonfinite, dumps nan_position and inf_position).
    finite = np.isfinite(vertices[..., :4]).all(axis=(1, 2))
    return finite, np.where(finite[:, None, None], vertices, 0.0)


@dataclass
class ClippedTriangles:
    """Triangles after clipping: each row of ``vertices`` is one triangle's three vertex rows."""

    vertices: np.ndarray  # (T, 3, 4 + K)
    parent: np.ndarray  # (T,) index of the input triangle each came from
    edges: np.ndarray  # (T, 3) bool: edge i -> i+1 lies on the boundary of the input polygon


def _clip_polygons(
    polygons: np.ndarray, counts: np.ndarray, flags: np.ndarray, plane: np.ndarray, index: int
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """One Sutherland-Hodgman pass over (P, M, C) polygons with ``counts`` valid vertices each."""
    n_poly, m, _ = polygons.shape
    slot = np.arange(m)[None, :]
    valid = slot < counts[:, None]
    following = (slot + 1) % np.maximum(counts, 1)[:, None]
    d = _distances(polygons, plane, index)
    d_next = np.take_along_axis(d, following, axis=1)
    nxt = np.take_along_axis(polygons, following[:, :, None], axis=1)
    inside = d >= 0.0
    inside_next = d_next >= 0.0
    crossing = valid & (inside != inside_next)
    # Interpolate from the inside vertex towards the outside one, so that an edge shared by two
    # triangles gets bitwise the same new vertex in both and no crack opens.
    d_in = np.where(inside, d, d_next)
    d_out = np.where(inside, d_next, d)
    v_in = np.where(inside[:, :, None], polygons, nxt)
    v_out = np.where(inside[:, :, None], nxt, polygons)
    denominator = np.where(crossing, d_in - d_out, 1.0)
    t = np.where(crossing, d_in / denominator, 0.0)
    new_vertex = v_in + t[:, :, None] * (v_out - v_in)

    emitted = np.empty((n_poly, 2 * m, polygons.shape[2]))
    emitted[:, 0::2] = polygons
    emitted[:, 1::2] = new_vertex
    emitted_flags = np.empty((n_poly, 2 * m), dtype=bool)
    emitted_flags[:, 0::2] = flags
    # Leaving the half-space the new edge runs along the plane (drawn in wireframe); entering it, the
    # rest of the original edge follows.
    emitted_flags[:, 1::2] = np.where(inside, True, flags)
    keep = np.empty((n_poly, 2 * m), dtype=bool)
    keep[:, 0::2] = valid & inside
    keep[:, 1::2] = crossing
    order = np.argsort(~keep, axis=1, kind="stable")
    new_counts = keep.sum(axis=1)
    width = max(int(new_counts.max()) if n_poly else 0, 1)
    order = order[:, :width]
    return (
        np.take_along_axis(emitted, order[:, :, None], axis=1),
        new_counts,
        np.take_along_axis(emitted_flags, order, axis=1),
    )


def clip_triangles(vertices: np.ndarray, z_planes: bool = True, user: int = 0) -> ClippedTriangles:
    """Clips (T, 3, 4 + K) triangles against the planes of ``clip_planes`` and the ``user`` clip distances
    that end each row; fans the polygons back."""
    n_tri = vertices.shape[0]
    planes = all_planes(z_planes, user, vertices.shape[2])
    finite, vertices = _finite_only(vertices)
    d = np.stack([_distances(vertices, p, i) for i, p in enumerate(planes)], axis=-1)  # (T, 3, P)
    needs = (d < 0.0).any(axis=(1, 2)) | ~finite
    rejected = (d < 0.0).all(axis=1).any(axis=1) | ~finite  # all three outside one plane
    simple = ~needs
    out_vertices = [vertices[simple]]
    out_parent = [np.nonzero(simple)[0]]
    out_edges = [np.ones((int(simple.sum()), 3), dtype=bool)]
    todo = np.nonzero(needs & ~rejected)[0]
    if todo.size:
        polygons = vertices[todo]
        counts = np.full(todo.size, 3)
        flags = np.ones((todo.size, 3), dtype=bool)
        for i, plane in enumerate(planes):
            polygons, counts, flags = _clip_polygons(polygons, counts, flags, plane, i)
        m = polygons.shape[1]
        for k in range(1, m - 1):
            has = counts >= k + 2
            if not has.any():
                continue
            rows = np.nonzero(has)[0]
            tri = np.stack([polygons[rows, 0], polygons[rows, k], polygons[rows, k + 1]], axis=1)
            edges = np.stack(
                [
                    flags[rows, 0] & (k == 1),
                    flags[rows, k],
                    flags[rows, k + 1] & (counts[rows] == k + 2),
                ],
                axis=1,
            )
            out_vertices.append(tri)
            out_parent.append(todo[rows])
            out_edges.append(edges)
    all_parent = np.concatenate(out_parent)
    # Keep the draw order: sub-triangles follow their parent's place.
    order = np.argsort(all_parent, kind="stable")
    return ClippedTriangles(
        vertices=np.concatenate(out_vertices)[order] if n_tri else np.zeros((0, 3, vertices.shape[2])),
        parent=all_parent[order],
        edges=np.concatenate(out_edges)[order],
    )


def clip_lines(vertices: np.ndarray, z_planes: bool = True, user: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """Clips (S, 2, 4 + K) segments (Liang-Barsky), the last ``user`` columns user clip distances;
    returns the kept segments and their input index."""
    t0 = np.zeros(vertices.shape[0])
    t1 = np.ones(vertices.shape[0])
    alive, vertices = _finite_only(vertices)
    for i, plane in enumerate(all_planes(z_planes, user, vertices.shape[2])):
        d = _distances(vertices, plane, i)
        d0, d1 = d[:, 0], d[:, 1]
        alive &= ~((d0 < 0.0) & (d1 < 0.0))
        crossing = (d0 < 0.0) != (d1 < 0.0)
        t = np.where(crossing, d0 / np.where(crossing, d0 - d1, 1.0), 0.0)
        t0 = np.where(crossing & (d0 < 0.0), np.maximum(t0, t), t0)
        t1 = np.where(crossing & (d1 < 0.0), np.minimum(t1, t), t1)
    alive &= t0 < t1
    keep = np.nonzero(alive)[0]
    a, b = vertices[keep, 0], vertices[keep, 1]
    start = a + t0[keep, None] * (b - a)
    end = a + t1[keep, None] * (b - a)
    # Leave unclipped endpoints bitwise unchanged.
    start = np.where((t0[keep] == 0.0)[:, None], a, start)
    end = np.where((t1[keep] == 1.0)[:, None], b, end)
    return np.stack([start, end], axis=1), keep


def clip_points(
    vertices: np.ndarray, z_planes: bool = True, user: int = 0, viewport: tuple[int, int] | None = None
) -> np.ndarray:
    """Indices of the (N, 4 + K) points inside every clip plane (the last ``user`` columns user clip
    distances). With the ``viewport``'s (width, height) a point must also lie inside the viewport, as
    GL's clip volume sees it, half a pixel up and left of D3D9's (pixel centres at integers)."""
    inside, rows = _finite_only(vertices[:, None, :])
    for i, plane in enumerate(all_planes(z_planes, user, vertices.shape[1])):
        inside &= _distances(rows[:, 0], plane, i) >= 0.0
    if viewport is not None:
        # D3D9: a point whose centre lies outside the viewport is not drawn, however large (oracle scene
        # points: a size-5 point one pixel left of the target draws nothing)
        x, y, w = rows[:, 0, 0], rows[:, 0, 1], rows[:, 0, 3]
        gx, gy = x + w / viewport[0], -y + w / viewport[1]
        inside &= (np.abs(gx) <= w) & (np.abs(gy) <= w)
    return np.nonzero(inside)[0]
