"""Geometry of the D3DX mesh shapes (box, sphere, cylinder, torus, teapot) as numpy arrays.

Every builder returns ``(vertices, faces)``: ``vertices`` is an ``(N, 6)`` float32 array laid out
as D3DFVF_XYZ | D3DFVF_NORMAL (position xyz, normal xyz, 24 bytes a vertex) and ``faces`` an
``(F, 3)`` uint16 array (uint32 once N > 65535) of triangle-list indices.

Facts (read from Wine's d3dx9_36 and checked against the oracle's D3DX bit for bit in its vertex
and index buffers and pixel for pixel in renders; the oracle's notes say its D3DX shapes agree
with Windows):

* All maths is float32. Angles advance by repeated float32 addition of a float32 step
  (``D3DX_PI`` is 3.141592654f) and go through ``sinf``/``cosf``.
* Faces are wound so that a triangle seen from outside is clockwise on screen: with D3D's
  left-handed axes ``(v1 - v0) x (v2 - v0)`` points out of the surface, and the default
  ``D3DCULL_CCW`` keeps the outside.
* Box: 24 vertices, 4 per side, sides in the order -x, +y, +x, -y, +z, -z, each side with its
  flat normal; positions are ``size * (+-0.5)``; 12 faces, side k gives (4k, 4k+1, 4k+2) and
  (4k+2, 4k+3, 4k).
* Sphere: centred at the origin with its poles on z. Vertex 0 is the +z pole (normal +z), then
  ``stacks - 1`` rings of ``slices`` vertices, then the -z pole. Ring angle theta starts at
  pi/stacks; the slice angle starts at pi/2 (the +y axis) and steps by -2 pi/slices, so slice 0
  is at +y and slice 1 towards +x. Normals are the unit directions (sin t cos p, sin t sin p,
  cos t), positions are radius times them. Faces: the top fan, then two triangles per quad
  ring by ring, then the bottom fan; ``2 + slices (stacks - 1)`` vertices and
  ``2 slices (stacks - 1)`` faces.
* Cylinder: axis z, radius1 at z = -length/2, radius2 at +length/2. Vertices: bottom centre,
  bottom cap ring (normal -z), ``stacks + 1`` side rings bottom to top (normal
  ``normalize(cos, sin, (radius1 - radius2) / length)``, 0 for the z part when that is 0/0),
  top cap ring (normal +z), top centre; rings use the sphere's slice angles. Faces: bottom fan,
  two triangles per side quad ring by ring, top fan; ``2 + slices (stacks + 3)`` vertices and
  ``2 slices (stacks + 1)`` faces. The cap rings duplicate the end side rings.
* Torus: the ring (radius ``outer_radius``) lies in the xy plane, the tube has radius
  ``inner_radius``. Vertex ``ring * sides + side``; the ring angle starts at 0 (+x) and steps by
  -2 pi/rings, the tube angle starts at 0 (outermost point) and steps by +2 pi/sides (towards
  +z). ``sides * rings`` vertices, twice as many faces: for vertex k with next side k' in the
  same ring and the same two in the next ring (k + sides, k' + sides, wrapping to ring 0), the
  faces (k, k', k + sides) and (k + sides, k', k' + sides).
* Arguments D3DX rejects with D3DERR_INVALIDCALL (ValueError here): any negative box size,
  radius or length; sphere slices < 2 or stacks < 2; cylinder slices < 2 or stacks < 1; torus
  sides < 3 or rings < 3. Zero sizes, -0.0, +inf and NaN are accepted (the checks are ``x < 0``).
  All tried on the oracle: tests/golden/d3dx_probe.hr (sphere_*, cylinder_*, torus_*, box_*);
  Wine's d3dx9 tests record the same sphere minima on Windows. A mesh whose buffers would exceed
  ``MAX_BUFFER_BYTES`` raises MeshTooLarge (a ValueError; D3DX's E_OUTOFMEMORY) before any
  geometry is computed.
* Meshes are created D3DXMESH_MANAGED, i.e. with 16-bit indices even past 65535 vertices; there
  Wine stores each index modulo 65536 (a garbled mesh) and what Windows does is not verified.
  These functions return uint32 indices in that case; ``faces.astype(np.uint16)`` reproduces
  Wine's buffer.
* Teapot: see :func:`teapot_geometry` (Wine's D3DXCreateTeapot is a stand-in sphere, so that one
  is not checked against an oracle).
"""

from __future__ import annotations

import math
from functools import lru_cache
from pathlib import Path

import numpy as np

__all__ = [
    "D3DX_PI",
    "box_geometry",
    "sphere_geometry",
    "cylinder_geometry",
    "torus_geometry",
    "teapot_geometry",
]

Geometry = tuple[np.ndarray, np.ndarray]

D3DX_PI = np.float32(3.141592654)

_f32 = np.float32


# sinf/cosf as the C runtime under the oracle's d3dx9 computes them (bit-identical on 5e5 samples in
# [-7, 7]): the argument is shifted by a multiple of pi/2 in double precision (thresholds on the float
# bits at ~pi/4, 3pi/4, 5pi/4, 7pi/4, 9pi/4), then a truncated Taylor series in double (exactly so near
# 0) is rounded to float. Correctly rounded sin/cos differ from it in about 0.1% of arguments.
_SIN_TAYLOR = (-1 / 6, 1 / 120, -1 / 5040, 1 / 362880)
_COS_TAYLOR = (-1 / 2, 1 / 24, -1 / 720, 1 / 40320, -1 / 3628800)
_HALF_PI = math.pi / 2


def _sin_kernel(x: np.ndarray) -> np.ndarray:
    s1, s2, s3, s4 = _SIN_TAYLOR
    z = x * x
    s = z * x
    full = (x + s * (s1 + z * s2)) + s * (z * z) * (s3 + z * s4)
    return np.where(np.abs(x) < 7.8175831586122513e-03, x * (1 + s1 * z), full)


def _cos_kernel(x: np.ndarray) -> np.ndarray:
    c0, c1, c2, c3, c4 = _COS_TAYLOR
    z = x * x
    full = 1.0 + z * (c0 + z * (c1 + z * (c2 + z * (c3 + z * c4))))
    return np.where(np.abs(x) < 7.8163146972656250e-03, 1 + c0 * z, full)


def _trig(angle: np.ndarray, cosine: bool) -> np.ndarray:
    xf = np.atleast_1d(np.asarray(angle, np.float32))
    bits = xf.view(np.uint32) & np.uint32(0x7FFFFFFF)
    x = xf.astype(np.float64)
    a = np.abs(x)
    sign = np.where(np.signbit(xf), -1.0, 1.0)
    # quadrant k: x = sign * (k * pi/2 + r), |r| <= pi/4; bounds are the float bits D3DX's CRT uses.
    k = np.select(
        [bits <= 0x3F490FDA, bits <= 0x4016CBE3, bits <= 0x407B53D1, bits <= 0x40AFEDDF, bits <= 0x40E231D5],
        [0, 1, 2, 3, 4],
        -1,
    )
    r = a - k * _HALF_PI
    sin_r, cos_r = _sin_kernel(r), _cos_kernel(r)
    q = (k + (1 if cosine else 0)) % 4
    value = np.select([q == 0, q == 1, q == 2], [sin_r, cos_r, -sin_r], -cos_r)
    if not cosine:
        value = value * sign
    far = k < 0
    if np.any(far):  # beyond 9 pi/4, which no D3DX shape reaches: correctly rounded instead
        with np.errstate(invalid="ignore"):
            value = np.where(far, np.cos(x) if cosine else np.sin(x), value)
    out = value.astype(np.float32)
    tiny = bits < 0x39800000
    out = np.where(tiny, np.float32(1.0) if cosine else xf, out)
    return out.reshape(np.shape(angle))


def crt_sinf(angle: np.ndarray) -> np.ndarray:
    """float32 sinf as the C runtime's (D3DX's own shapes are built with it)."""
    return _trig(angle, cosine=False)


def crt_cosf(angle: np.ndarray) -> np.ndarray:
    """float32 cosf as the C runtime's."""
    return _trig(angle, cosine=True)


def _accumulate(start: np.float32, step: np.float32, count: int, add: np.ufunc = np.add) -> np.ndarray:
    """``start, start + step, ...`` (``add`` np.subtract: ``start - step, ...``) one float32 operation at a
    time, as a C loop adds: a ufunc's accumulate is sequential."""
    terms = np.full(count, step, np.float32)
    if count:
        terms[0] = start
    return add.accumulate(terms, dtype=np.float32)


# The largest vertex or index buffer a device creates (0x7FFFFFFF bytes, as d3d9emu.device's limit): a mesh
# needing more is refused before any geometry is computed.
MAX_BUFFER_BYTES = 0x7FFFFFFF


class MeshTooLarge(ValueError):
    """A mesh whose vertex or index buffer would exceed MAX_BUFFER_BYTES (D3DX: E_OUTOFMEMORY)."""


def _check_buffers(vertex_count: int, face_count: int) -> None:
    vertex_bytes = vertex_count * 24
    index_bytes = face_count * 3 * (4 if vertex_count > 65535 else 2)
    if max(vertex_bytes, index_bytes) > MAX_BUFFER_BYTES:
        raise MeshTooLarge(
            f"{vertex_count} vertices and {face_count} faces need {vertex_bytes} + {index_bytes} bytes of "
            f"buffers, beyond the {MAX_BUFFER_BYTES} a buffer may hold"
        )


def _index_array(faces: np.ndarray, vertex_count: int) -> np.ndarray:
    return faces.astype(np.uint32 if vertex_count > 65535 else np.uint16)


def _check_size(name: str, value: float) -> np.float32:
    v = _f32(value)
    if v < 0:
        raise ValueError(f"{name} must not be negative (got {value!r}); D3DX returns D3DERR_INVALIDCALL")
    return v


def _check_count(name: str, value: int, minimum: int) -> int:
    if isinstance(value, bool) or int(value) != value:
        raise ValueError(f"{name} must be an integer (got {value!r})")
    n = int(value)
    if n < minimum:
        raise ValueError(f"{name} must be at least {minimum} (got {n}); D3DX returns D3DERR_INVALIDCALL")
    return n


def box_geometry(width: float, height: float, depth: float) -> Geometry:
    """D3DXCreateBox: an axis-aligned box centred at the origin, 24 vertices and 12 faces."""
    size = np.array(
        [_check_size("width", width), _check_size("height", height), _check_size("depth", depth)],
        np.float32,
    )
    corners = {
        0: (-1, -1, -1), 1: (-1, -1, 1), 2: (-1, 1, 1), 3: (-1, 1, -1),
        4: (1, 1, 1), 5: (1, 1, -1), 6: (1, -1, 1), 7: (1, -1, -1),
    }  # fmt: skip
    sides = [
        ((-1, 0, 0), (0, 1, 2, 3)),
        ((0, 1, 0), (3, 2, 4, 5)),
        ((1, 0, 0), (5, 4, 6, 7)),
        ((0, -1, 0), (1, 0, 7, 6)),
        ((0, 0, 1), (1, 6, 4, 2)),
        ((0, 0, -1), (0, 3, 5, 7)),
    ]
    vertices = np.zeros((24, 6), np.float32)
    for s, (normal, quad) in enumerate(sides):
        for k, c in enumerate(quad):
            vertices[4 * s + k, :3] = size * (np.array(corners[c], np.float32) * _f32(0.5))
            vertices[4 * s + k, 3:] = normal
    base = 4 * np.arange(6)[:, None]
    faces = np.concatenate([base + [0, 1, 2], base + [2, 3, 0]], axis=1).reshape(12, 3)
    return vertices, _index_array(faces, 24)


def _slice_table(slices: int) -> tuple[np.ndarray, np.ndarray]:
    step = _f32(_f32(_f32(-2.0) * D3DX_PI) / _f32(slices))
    angles = _accumulate(_f32(D3DX_PI / _f32(2.0)), step, slices)
    return crt_sinf(angles), crt_cosf(angles)


def sphere_geometry(radius: float, slices: int, stacks: int) -> Geometry:
    """D3DXCreateSphere: poles on z, ``2 + slices*(stacks-1)`` vertices, ``2*slices*(stacks-1)`` faces."""
    r = _check_size("radius", radius)
    slices = _check_count("slices", slices, 2)
    stacks = _check_count("stacks", stacks, 2)
    _check_buffers(2 + slices * (stacks - 1), 2 * slices * (stacks - 1))
    sin_p, cos_p = _slice_table(slices)
    theta_step = _f32(D3DX_PI / _f32(stacks))
    theta = _accumulate(theta_step, theta_step, stacks - 1)
    sin_t, cos_t = crt_sinf(theta), crt_cosf(theta)

    n = 2 + slices * (stacks - 1)
    vertices = np.zeros((n, 6), np.float32)
    vertices[0] = (0, 0, r, 0, 0, 1)
    vertices[-1] = (0, 0, -r, 0, 0, -1)
    ring = vertices[1:-1].reshape(stacks - 1, slices, 6)
    ring[..., 3] = sin_t[:, None] * cos_p[None, :]
    ring[..., 4] = sin_t[:, None] * sin_p[None, :]
    ring[..., 5] = cos_t[:, None]
    rs = (r * sin_t)[:, None]
    ring[..., 0] = rs * cos_p[None, :]
    ring[..., 1] = rs * sin_p[None, :]
    ring[..., 2] = (r * cos_t)[:, None]

    s = np.arange(slices)
    s_next = (s + 1) % slices
    top = np.stack([np.zeros(slices, np.int64), s_next + 1, s + 1], axis=1)
    up = 1 + np.arange(stacks - 2)[:, None] * slices  # the upper ring of each band, stack by stack
    down = up + slices
    quads = np.stack([up + s, up + s_next, down + s, up + s_next, down + s_next, down + s], axis=-1)
    parts = [top, quads.reshape(-1, 3)]
    last = 1 + (stacks - 2) * slices
    bottom = np.stack([last + s, last + s_next, np.full(slices, n - 1)], axis=1)
    parts.append(bottom)
    faces = np.concatenate(parts)
    return vertices, _index_array(faces, n)


def _normalize3(x: np.ndarray, y: np.ndarray, z: np.ndarray) -> tuple[np.ndarray, ...]:
    """D3DXVec3Normalize in float32: v / sqrtf(x*x + y*y + z*z), zero stays zero."""
    x, y, z = (np.asarray(a, np.float32) for a in (x, y, z))
    with np.errstate(invalid="ignore", divide="ignore"):
        norm = np.sqrt((x * x + y * y) + z * z)
        zero = norm == 0
        safe = np.where(zero, np.float32(1), norm)
        return tuple(np.where(zero, np.float32(0), a / safe) for a in (x, y, z))


def cylinder_geometry(radius1: float, radius2: float, length: float, slices: int, stacks: int) -> Geometry:
    """D3DXCreateCylinder: axis z, ``2 + slices*(stacks+3)`` vertices, ``2*slices*(stacks+1)`` faces."""
    r1 = _check_size("radius1", radius1)
    r2 = _check_size("radius2", radius2)
    ln = _check_size("length", length)
    slices = _check_count("slices", slices, 2)
    stacks = _check_count("stacks", stacks, 1)
    _check_buffers(2 + slices * (stacks + 3), 2 * slices * (stacks + 1))
    sin_a, cos_a = _slice_table(slices)
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        delta = _f32(r1 - r2)
        radius_step = _f32(delta / _f32(stacks))
        z0 = _f32(_f32(-ln) / _f32(2.0))
        z_step = _f32(ln / _f32(stacks))
        z_normal = _f32(delta / ln)
    if np.isnan(z_normal):
        z_normal = _f32(0.0)

    with np.errstate(invalid="ignore", over="ignore"):
        radii = _accumulate(r1, radius_step, stacks + 1, np.subtract)
        zs = _accumulate(z0, z_step, stacks + 1)

    n = 2 + slices * (stacks + 3)
    vertices = np.zeros((n, 6), np.float32)
    vertices[0] = (0, 0, z0, 0, 0, -1)
    vertices[-1] = (0, 0, zs[-1], 0, 0, 1)
    rings = vertices[1:-1].reshape(stacks + 3, slices, 6)
    ring_radius = np.concatenate([radii[:1], radii, radii[-1:]])
    ring_z = np.concatenate([zs[:1], zs, zs[-1:]])
    rings[..., 0] = ring_radius[:, None] * cos_a[None, :]
    rings[..., 1] = ring_radius[:, None] * sin_a[None, :]
    rings[..., 2] = ring_z[:, None]
    nx, ny, nz = _normalize3(cos_a, sin_a, np.full(slices, z_normal, np.float32))
    rings[1:-1, :, 3] = nx
    rings[1:-1, :, 4] = ny
    rings[1:-1, :, 5] = nz
    rings[0, :, 5] = -1
    rings[-1, :, 5] = 1

    s = np.arange(slices)
    s_next = (s + 1) % slices
    lo = 1 + np.arange(1, stacks + 1)[:, None] * slices  # the lower ring of each side band
    hi = lo + slices
    sides = np.stack([lo + s, hi + s, lo + s_next, lo + s_next, hi + s, hi + s_next], axis=-1)
    parts = [np.stack([np.zeros(slices, np.int64), s + 1, s_next + 1], axis=1), sides.reshape(-1, 3)]
    top = 1 + (stacks + 2) * slices
    parts.append(np.stack([top + s, np.full(slices, n - 1), top + s_next], axis=1))
    faces = np.concatenate(parts)
    return vertices, _index_array(faces, n)


def torus_geometry(inner_radius: float, outer_radius: float, sides: int, rings: int) -> Geometry:
    """D3DXCreateTorus: ring in the xy plane, ``sides*rings`` vertices, ``2*sides*rings`` faces."""
    ri = _check_size("inner_radius", inner_radius)
    ro = _check_size("outer_radius", outer_radius)
    sides = _check_count("sides", sides, 3)
    rings = _check_count("rings", rings, 3)
    _check_buffers(sides * rings, 2 * sides * rings)
    phi_step = _f32(_f32(D3DX_PI / _f32(sides)) * _f32(2.0))
    theta_step = _f32(_f32(D3DX_PI / _f32(rings)) * _f32(-2.0))
    phi = _accumulate(_f32(0.0), phi_step, sides)
    theta = _accumulate(_f32(0.0), theta_step, rings)
    sin_p, cos_p = crt_sinf(phi), crt_cosf(phi)
    sin_t, cos_t = crt_sinf(theta), crt_cosf(theta)

    n = sides * rings
    vertices = np.zeros((rings, sides, 6), np.float32)
    reach = (ri * cos_p + ro)[None, :]
    vertices[..., 0] = reach * cos_t[:, None]
    vertices[..., 1] = reach * sin_t[:, None]
    vertices[..., 2] = (ri * sin_p)[None, :]
    vertices[..., 3] = cos_p[None, :] * cos_t[:, None]
    vertices[..., 4] = cos_p[None, :] * sin_t[:, None]
    vertices[..., 5] = sin_p[None, :]

    k = np.arange(n)
    k_next = (k // sides) * sides + (k + 1) % sides
    k_up = (k + sides) % n
    k_next_up = (k_next + sides) % n
    faces = np.stack([k, k_next, k_up, k_up, k_next, k_next_up], axis=1).reshape(-1, 3)
    return vertices.reshape(n, 6), _index_array(faces, n)


# --- teapot ------------------------------------------------------------------------------------

_TEAPOT_DATA = Path(__file__).with_name("teapot.txt")
_TEAPOT_STEPS = 6
# Patch ranges (0-based, inclusive) welded together; the handle and the spout are welded on their own.
_TEAPOT_WELDS = ((0, 11, 28, 31), (12, 15), (16, 19), (20, 27))
_TEAPOT_SCALE = 0.5


def _load_teapot() -> tuple[np.ndarray, np.ndarray]:
    rows = []
    for line in _TEAPOT_DATA.read_text().splitlines():
        fields = line.split("#", 1)[0].split()
        if fields:
            rows.append(fields)
    patches = np.array(rows[:32], np.int64) - 1
    points = np.array(rows[32:], np.float64)
    if patches.shape != (32, 16) or points.shape != (306, 3):
        raise RuntimeError("teapot.txt must hold 32 patches of 16 indices and 306 control points")
    return patches, points


def _bezier_grid(ctrl: np.ndarray, steps: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Positions and u, v derivatives of bicubic patches ``ctrl`` (P, 4, 4, 3) on a (steps+1)^2 grid."""
    t = np.arange(steps + 1) / steps
    s = 1.0 - t
    basis = np.stack([s**3, 3 * t * s * s, 3 * t * t * s, t**3], axis=-1)
    deriv = np.stack([-3 * s * s, 3 * s * s - 6 * t * s, 6 * t * s - 3 * t * t, 3 * t * t], axis=-1)
    pos = np.einsum("iu,jv,puvc->pijc", basis, basis, ctrl)
    du = np.einsum("iu,jv,puvc->pijc", deriv, basis, ctrl)
    dv = np.einsum("iu,jv,puvc->pijc", basis, deriv, ctrl)
    return pos, du, dv


def _weld(points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Indices of the distinct points (first appearance order) and each point's distinct index."""
    key = np.round(points * 1e5).astype(np.int64)
    _, first, inverse = np.unique(key, axis=0, return_index=True, return_inverse=True)
    inverse = inverse.reshape(-1)
    order = np.argsort(first)
    rank = np.empty_like(order)
    rank[order] = np.arange(len(order))
    return first[order], rank[inverse]


@lru_cache(maxsize=1)
def _teapot() -> tuple[np.ndarray, np.ndarray]:
    patches, points = _load_teapot()
    steps = _TEAPOT_STEPS
    pos, du, dv = _bezier_grid(points[patches].reshape(32, 4, 4, 3), steps)
    # Newell's patches are parameterised so that dv x du points out of the (z-up, right-handed) pot.
    normal = np.cross(dv, du)

    positions: list[np.ndarray] = []
    normal_sums: list[np.ndarray] = []
    index = np.empty((32, steps + 1, steps + 1), np.int64)
    base = 0
    for group in _TEAPOT_WELDS:
        members = [p for a, b in zip(group[::2], group[1::2], strict=True) for p in range(a, b + 1)]
        pts = pos[members].reshape(-1, 3)
        keep, which = _weld(pts)
        sums = np.zeros((len(keep), 3))
        np.add.at(sums, which, normal[members].reshape(-1, 3))
        positions.append(pts[keep])
        normal_sums.append(sums)
        index[members] = (base + which).reshape(len(members), steps + 1, steps + 1)
        base += len(keep)
    position = np.concatenate(positions)
    normal_sum = np.concatenate(normal_sums)

    i, j = np.meshgrid(np.arange(steps), np.arange(steps), indexing="ij")
    a, b = index[:, i, j], index[:, i, j + 1]
    c, d = index[:, i + 1, j], index[:, i + 1, j + 1]
    tris = np.stack([np.stack([a, c, b], -1), np.stack([b, c, d], -1)], axis=3).reshape(-1, 3)
    distinct = (tris[:, 0] != tris[:, 1]) & (tris[:, 1] != tris[:, 2]) & (tris[:, 0] != tris[:, 2])
    tris = tris[distinct]

    # Collapsed patch edges (lid knob top, bottom centre) have no analytic normal: use the faces'.
    length = np.linalg.norm(normal_sum, axis=1)
    flat = length < 1e-9 * length.max()
    if np.any(flat):
        v0, v1, v2 = (position[tris[:, k]] for k in range(3))
        face_normal = np.cross(v2 - v0, v1 - v0)
        around = np.zeros_like(normal_sum)
        for k in range(3):
            np.add.at(around, tris[:, k], face_normal)
        normal_sum[flat] = around[flat]
    unit = normal_sum / np.linalg.norm(normal_sum, axis=1, keepdims=True)

    # z-up right-handed -> y-up left-handed: swap y and z. It is a mirror, so the faces (a, c, b),
    # inward in Newell's frame, come out clockwise seen from outside.
    swap = [0, 2, 1]
    position = position[:, swap] * _TEAPOT_SCALE
    position[:, 1] -= 0.5 * (position[:, 1].min() + position[:, 1].max())
    unit = unit[:, swap]
    vertices = np.concatenate([position, unit], axis=1).astype(np.float32)
    return vertices, _index_array(tris, len(vertices))


def teapot_geometry() -> Geometry:
    """D3DXCreateTeapot: the Utah teapot from Newell's 32 bicubic Bezier patches (306 control points).

    Matches the counts reported for D3DX's teapot: 2256 faces (counted by C. Petzold, who
    extracted the mesh from DirectX 9's Mesh.Teapot in 2007) and 1178 vertices (the commonly
    quoted figure; not checked here). The tessellation is inferred from those two numbers: each
    patch cut into 6 x 6 quads of 2 triangles, the 6 triangles per patch that collapse along the
    degenerate edges of the 4 lid-top and 4 bottom patches dropped (32 * 72 - 8 * 6 = 2256), and
    coincident vertices welded (1177 distinct points) except that the handle is welded on its own,
    which keeps its end where it touches the body as a second vertex (1178). Also as D3DX: y up,
    left-handed, outside faces clockwise (``(v1 - v0) x (v2 - v0)`` points out), smooth unit
    normals (the patches' analytic normals averaged over welded copies; at the lid knob and the
    bottom centre, where patches collapse to a point, the sum of the adjacent face normals),
    D3DFVF_XYZ | D3DFVF_NORMAL.

    Not verified, since no oracle has D3DX's teapot (Wine's is a placeholder sphere): the scale
    and placement, taken as half of Newell's units with the pot's axis on y and the bounding box
    centred vertically, so x runs from -1.5 (handle) to 1.715 (spout tip, +x), y from -0.7875 to
    0.7875 and z from -1 to 1; the order of vertices and of faces (here patch by patch in the data
    set's order); which diagonal splits each quad; the exact normals. Compare by eye, not by bits.
    """
    vertices, faces = _teapot()
    return vertices.copy(), faces.copy()
