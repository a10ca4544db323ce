"""D3DX geometry: planes, projection, reflection and shadow matrices, bounds, ray probes and picking.

The functions compute in float32, one IEEE operation at a time in the order D3DX evaluates its
formulas, so their results equal D3DX's to the last bit (tests/oracle/d3dx_geometry_probe.c checks
them on the oracle's D3DX). Inputs are rounded to float32 first, as a C caller's FLOATs would be.
Like the maths functions, each takes the C form with its output object first or the Python form
without it (``D3DXPlaneNormalize(out, p)`` or ``p2 = D3DXPlaneNormalize(p)``); functions with
several outputs return them as a tuple.
"""

from __future__ import annotations

import operator
from collections.abc import Iterator
from typing import Any, NamedTuple

import numpy as np

from ..interface import d3dx_function, fail
from ..structs import D3DMATRIX, D3DVIEWPORT9, Struct, d3dstruct, to_matrix_array
from .math import D3DXMATRIX, D3DXVECTOR3

__all__ = [
    "D3DXINTERSECTINFO",
    "D3DXPLANE",
    "D3DXBoxBoundProbe",
    "D3DXComputeBoundingBox",
    "D3DXComputeBoundingSphere",
    "D3DXFresnelTerm",
    "D3DXIntersect",
    "D3DXIntersectTri",
    "D3DXMatrixReflect",
    "D3DXMatrixShadow",
    "D3DXPlaneDot",
    "D3DXPlaneDotCoord",
    "D3DXPlaneDotNormal",
    "D3DXPlaneFromPointNormal",
    "D3DXPlaneFromPoints",
    "D3DXPlaneIntersectLine",
    "D3DXPlaneNormalize",
    "D3DXPlaneTransform",
    "D3DXSphereBoundProbe",
    "D3DXVec3Project",
    "D3DXVec3ProjectArray",
    "D3DXVec3Unproject",
    "D3DXVec3UnprojectArray",
]

F = np.float32
_Vec = tuple[np.float32, np.float32, np.float32]


@d3dstruct
class D3DXPLANE(Struct):
    """D3DXPLANE(a, b, c, d): the plane a*x + b*y + c*z + d*w = 0."""

    a: float = 0.0
    b: float = 0.0
    c: float = 0.0
    d: float = 0.0

    def __len__(self) -> int:
        return 4

    def __iter__(self) -> Iterator[float]:
        return iter((self.a, self.b, self.c, self.d))

    def __getitem__(self, i: int) -> float:
        return getattr(self, "abcd"[operator.index(i)])


class D3DXINTERSECTINFO(NamedTuple):
    """D3DXINTERSECTINFO: one hit of D3DXIntersect's ppAllHits."""

    FaceIndex: int
    U: float
    V: float
    Dist: float


def _ieee() -> np.errstate:
    return np.errstate(divide="ignore", invalid="ignore", over="ignore", under="ignore")


# --------------------------------------------------------------------------- float32 reading and storing


def _floats(value: Any, n: int, what: str) -> tuple[np.float32, ...]:
    """The ``n`` components of a D3D struct or sequence as float32, as D3DX receives them."""
    if isinstance(value, Struct):
        values = [getattr(value, name) for name in value.field_names]
    elif isinstance(value, (list, tuple, np.ndarray)):
        values = list(value)
    else:
        raise TypeError(f"{what}: expected {n} floats, got {value!r}")
    if len(values) != n:
        raise TypeError(f"{what}: expected {n} floats, got {len(values)}")
    with _ieee():
        return tuple(F(float(v)) for v in values)


def _v3(value: Any, what: str) -> _Vec:
    if value is None:
        raise fail(f"{what} is NULL")
    return _floats(value, 3, what)  # type: ignore[return-value]


def _plane(value: Any, what: str = "pP") -> tuple[np.float32, ...]:
    if value is None:
        raise fail(f"{what} is NULL")
    return _floats(value, 4, what)


def _matrix(value: Any) -> np.ndarray:
    return to_matrix_array(value).astype(np.float32)


def _split(name: str, args: tuple[Any, ...], n: int) -> tuple[Any, tuple[Any, ...]]:
    if len(args) == n:
        return None, args
    if len(args) == n + 1:
        return args[0], args[1:]
    raise TypeError(f"{name}() takes {n} arguments, or {n + 1} with the output object first; got {len(args)}")


def _store(out: Any, kind: type, values: Any) -> Any:
    """Fill ``out`` (None: a new ``kind``) with the float32 ``values``; return it."""
    values = [float(v) for v in values]
    if out is None:
        return kind(*values)
    for name, v in zip(out.field_names, values, strict=True):
        setattr(out, name, v)
    return out


# --------------------------------------------------------------------------- float32 kernels (D3DX's order)


def _dot3(a: Any, b: Any) -> np.float32:
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def _sub3(a: Any, b: Any) -> _Vec:
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def _cross(a: Any, b: Any) -> _Vec:
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _normalize3(v: _Vec) -> _Vec:
    norm = np.sqrt(_dot3(v, v))
    if not norm:  # D3D9: D3DXVec3Normalize of a zero vector is zero (NaN stays NaN: NaN is "true")
        return (F(0), F(0), F(0))
    return (v[0] / norm, v[1] / norm, v[2] / norm)


def _normalize_plane(p: tuple[np.float32, ...]) -> tuple[np.float32, ...]:
    norm = np.sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2])
    if not norm:
        return (F(0), F(0), F(0), F(0))
    return tuple(x / norm for x in p)


def _multiply(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """D3DXMatrixMultiply: each entry summed left to right over k in float32."""
    return ((a[:, 0:1] * b[0:1, :] + a[:, 1:2] * b[1:2, :]) + a[:, 2:3] * b[2:3, :]) + a[:, 3:4] * b[3:4, :]


def _inverse(m: np.ndarray) -> np.ndarray | None:
    """D3DXMatrixInverse in float32 (cofactors by 2x2 minors, then times 1/det); None when det == 0."""
    a = [[m[i, j] for j in range(4)] for i in range(4)]
    v = [F(0)] * 16

    def minors(r0: int, r1: int, r2: int, c: int = 2) -> tuple[np.float32, np.float32, np.float32]:
        return (
            a[r1][c] * a[r2][c + 1] - a[r1][c + 1] * a[r2][c],
            a[r0][c] * a[r2][c + 1] - a[r0][c + 1] * a[r2][c],
            a[r0][c] * a[r1][c + 1] - a[r0][c + 1] * a[r1][c],
        )

    # columns 0 and 1 of the adjugate, from the 2x2 minors of columns 2 and 3
    t = (a[2][2] * a[3][3] - a[2][3] * a[3][2], a[1][2] * a[3][3] - a[1][3] * a[3][2],
         a[1][2] * a[2][3] - a[1][3] * a[2][2])  # fmt: skip
    v[0] = a[1][1] * t[0] - a[2][1] * t[1] + a[3][1] * t[2]
    v[4] = -a[1][0] * t[0] + a[2][0] * t[1] - a[3][0] * t[2]
    t = (a[1][0] * a[2][1] - a[2][0] * a[1][1], a[1][0] * a[3][1] - a[3][0] * a[1][1],
         a[2][0] * a[3][1] - a[3][0] * a[2][1])  # fmt: skip
    v[8] = a[3][3] * t[0] - a[2][3] * t[1] + a[1][3] * t[2]
    v[12] = -a[3][2] * t[0] + a[2][2] * t[1] - a[1][2] * t[2]
    det = a[0][0] * v[0] + a[0][1] * v[4] + a[0][2] * v[8] + a[0][3] * v[12]
    if det == 0.0:
        return None
    t = (a[2][2] * a[3][3] - a[2][3] * a[3][2], a[0][2] * a[3][3] - a[0][3] * a[3][2],
         a[0][2] * a[2][3] - a[0][3] * a[2][2])  # fmt: skip
    v[1] = -a[0][1] * t[0] + a[2][1] * t[1] - a[3][1] * t[2]
    v[5] = a[0][0] * t[0] - a[2][0] * t[1] + a[3][0] * t[2]
    t = (a[0][0] * a[2][1] - a[2][0] * a[0][1], a[3][0] * a[0][1] - a[0][0] * a[3][1],
         a[2][0] * a[3][1] - a[3][0] * a[2][1])  # fmt: skip
    v[9] = -a[3][3] * t[0] - a[2][3] * t[1] - a[0][3] * t[2]
    v[13] = a[3][2] * t[0] + a[2][2] * t[1] + a[0][2] * t[2]
    t = (a[1][2] * a[3][3] - a[1][3] * a[3][2], a[0][2] * a[3][3] - a[0][3] * a[3][2],
         a[0][2] * a[1][3] - a[0][3] * a[1][2])  # fmt: skip
    v[2] = a[0][1] * t[0] - a[1][1] * t[1] + a[3][1] * t[2]
    v[6] = -a[0][0] * t[0] + a[1][0] * t[1] - a[3][0] * t[2]
    t = (a[0][0] * a[1][1] - a[1][0] * a[0][1], a[3][0] * a[0][1] - a[0][0] * a[3][1],
         a[1][0] * a[3][1] - a[3][0] * a[1][1])  # fmt: skip
    v[10] = a[3][3] * t[0] + a[1][3] * t[1] + a[0][3] * t[2]
    v[14] = -a[3][2] * t[0] - a[1][2] * t[1] - a[0][2] * t[2]
    t = (a[1][2] * a[2][3] - a[1][3] * a[2][2], a[0][2] * a[2][3] - a[0][3] * a[2][2],
         a[0][2] * a[1][3] - a[0][3] * a[1][2])  # fmt: skip
    v[3] = -a[0][1] * t[0] + a[1][1] * t[1] - a[2][1] * t[2]
    v[7] = a[0][0] * t[0] - a[1][0] * t[1] + a[2][0] * t[2]
    v[11] = (-a[0][0] * (a[1][1] * a[2][3] - a[1][3] * a[2][1])
             + a[1][0] * (a[0][1] * a[2][3] - a[0][3] * a[2][1])
             - a[2][0] * (a[0][1] * a[1][3] - a[0][3] * a[1][1]))  # fmt: skip
    v[15] = (a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1])
             - a[1][0] * (a[0][1] * a[2][2] - a[0][2] * a[2][1])
             + a[2][0] * (a[0][1] * a[1][2] - a[0][2] * a[1][1]))  # fmt: skip
    inv = F(1) / det
    return np.array([x * inv for x in v], dtype=np.float32).reshape(4, 4)


def _transform_coord(v: Any, m: np.ndarray) -> _Vec:
    """D3DXVec3TransformCoord: (x, y, z, 1) * M divided by its w."""
    x, y, z = v
    w = m[0, 3] * x + m[1, 3] * y + m[2, 3] * z + m[3, 3]
    return tuple(  # type: ignore[return-value]
        (m[0, j] * x + m[1, j] * y + m[2, j] * z + m[3, j]) / w for j in range(3)
    )


def _transform_coord_rows(v: np.ndarray, m: np.ndarray) -> np.ndarray:
    """_transform_coord over the rows of an (n, 3) float32 array, operation for operation."""
    x, y, z = v[:, 0], v[:, 1], v[:, 2]
    w = m[0, 3] * x + m[1, 3] * y + m[2, 3] * z + m[3, 3]
    return np.stack([(m[0, j] * x + m[1, j] * y + m[2, j] * z + m[3, j]) / w for j in range(3)], axis=1)


# --------------------------------------------------------------------------- planes


def _plane_function(name: str, arity: int, compute: Any, doc: str) -> Any:
    def function(*args: Any) -> Any:
        out, inputs = _split(name, args, arity)
        with _ieee():
            return _store(out, D3DXPLANE, compute(*inputs))

    function.__name__ = function.__qualname__ = name
    function.__doc__ = doc
    return function


def _from_point_normal(point: Any, normal: Any) -> tuple[np.float32, ...]:
    p, n = _v3(point, "pPoint"), _v3(normal, "pNormal")
    return (n[0], n[1], n[2], -_dot3(p, n))


def _from_points(v1: Any, v2: Any, v3: Any) -> tuple[np.float32, ...]:
    p1, p2, p3 = _v3(v1, "pV1"), _v3(v2, "pV2"), _v3(v3, "pV3")
    n = _normalize3(_cross(_sub3(p2, p1), _sub3(p3, p1)))
    return (n[0], n[1], n[2], -_dot3(p1, n))


def _transform_plane(plane: Any, matrix: Any) -> list[np.float32]:
    p, m = _plane(plane), _matrix(matrix)
    return [m[0, j] * p[0] + m[1, j] * p[1] + m[2, j] * p[2] + m[3, j] * p[3] for j in range(4)]


D3DXPlaneFromPointNormal = _plane_function(
    "D3DXPlaneFromPointNormal", 2, _from_point_normal,
    "D3DXPLANE* D3DXPlaneFromPointNormal(D3DXPLANE *pOut, CONST D3DXVECTOR3 *pPoint,\n"
    "CONST D3DXVECTOR3 *pNormal)\n\n"
    "(a, b, c) = the normal as given, d = -dot(point, normal).",
)  # fmt: skip
D3DXPlaneFromPoints = _plane_function(
    "D3DXPlaneFromPoints", 3, _from_points,
    "D3DXPLANE* D3DXPlaneFromPoints(D3DXPLANE *pOut, CONST D3DXVECTOR3 *pV1, CONST D3DXVECTOR3 *pV2,\n"
    "CONST D3DXVECTOR3 *pV3)\n\nThe normal is normalize(cross(V2 - V1, V3 - V1)); three points on a line\n"
    "give (0, 0, 0, 0).",
)  # fmt: skip
D3DXPlaneNormalize = _plane_function(
    "D3DXPlaneNormalize", 1, lambda p: _normalize_plane(_plane(p)),
    "D3DXPLANE* D3DXPlaneNormalize(D3DXPLANE *pOut, CONST D3DXPLANE *pP)\n\n"
    "Divides a, b, c and d by |(a, b, c)|; a plane with a zero normal gives (0, 0, 0, 0).",
)  # fmt: skip
D3DXPlaneTransform = _plane_function(
    "D3DXPlaneTransform", 2, _transform_plane,
    "D3DXPLANE* D3DXPlaneTransform(D3DXPLANE *pOut, CONST D3DXPLANE *pP, CONST D3DXMATRIX *pM)\n\n"
    "The plane as a column (a, b, c, d) times M: pass the inverse transpose of a point transform.",
)  # fmt: skip


def D3DXPlaneDot(*args: Any) -> float:
    """FLOAT D3DXPlaneDot(CONST D3DXPLANE *pP, CONST D3DXVECTOR4 *pV): a*x + b*y + c*z + d*w"""
    plane, v = args
    p, q = _plane(plane), _floats(v, 4, "pV")
    with _ieee():
        return float(p[0] * q[0] + p[1] * q[1] + p[2] * q[2] + p[3] * q[3])


def D3DXPlaneDotCoord(*args: Any) -> float:
    """FLOAT D3DXPlaneDotCoord(CONST D3DXPLANE *pP, CONST D3DXVECTOR3 *pV): a*x + b*y + c*z + d"""
    plane, v = args
    p, q = _plane(plane), _v3(v, "pV")
    with _ieee():
        return float(p[0] * q[0] + p[1] * q[1] + p[2] * q[2] + p[3])


def D3DXPlaneDotNormal(*args: Any) -> float:
    """FLOAT D3DXPlaneDotNormal(CONST D3DXPLANE *pP, CONST D3DXVECTOR3 *pV): a*x + b*y + c*z"""
    plane, v = args
    p, q = _plane(plane), _v3(v, "pV")
    with _ieee():
        return float(p[0] * q[0] + p[1] * q[1] + p[2] * q[2])


def D3DXPlaneIntersectLine(*args: Any) -> D3DXVECTOR3 | None:
    """D3DXVECTOR3* D3DXPlaneIntersectLine(D3DXVECTOR3 *pOut, CONST D3DXPLANE *pP, CONST D3DXVECTOR3 *pV1,
    CONST D3DXVECTOR3 *pV2)

    Where the line through V1 and V2 (not only the segment) meets the plane. Returns None (C's NULL,
    the output left untouched) when the line is parallel to the plane: dot(normal, V2 - V1) == 0.
    """
    out, (plane, v1, v2) = _split("D3DXPlaneIntersectLine", args, 3)
    p, a, b = _plane(plane), _v3(v1, "pV1"), _v3(v2, "pV2")
    with _ieee():
        direction = _sub3(b, a)
        dot = _dot3(p, direction)
        if dot == 0.0:
            return None
        t = (p[3] + _dot3(p, a)) / dot
        return _store(out, D3DXVECTOR3, [a[i] - t * direction[i] for i in range(3)])


# --------------------------------------------------------------------------- matrices


def D3DXMatrixReflect(*args: Any) -> D3DXMATRIX:
    """D3DXMATRIX* D3DXMatrixReflect(D3DXMATRIX *pOut, CONST D3DXPLANE *pPlane)

    The reflection through the plane (normalised first): I - 2 n n^T, and -2 d n in the last row.
    """
    out, (plane,) = _split("D3DXMatrixReflect", args, 1)
    with _ieee():
        a, b, c, d = _normalize_plane(_plane(plane, "pPlane"))
        two = F(-2)
        m = [
            F(1) - F(2) * a * a, two * a * b, two * a * c, F(0),
            two * a * b, F(1) - F(2) * b * b, two * b * c, F(0),
            two * c * a, two * c * b, F(1) - F(2) * c * c, F(0),
            two * d * a, two * d * b, two * d * c, F(1),
        ]  # fmt: skip
    return _store_matrix(out, m)


def D3DXMatrixShadow(*args: Any) -> D3DXMATRIX:
    """D3DXMATRIX* D3DXMatrixShadow(D3DXMATRIX *pOut, CONST D3DXVECTOR4 *pLight, CONST D3DXPLANE *pPlane)

    Flattens geometry onto the plane (normalised first) as seen from the light: w = 0 a directional
    light (towards it), w = 1 a point light. Entry (i, j) is dot * [i == j] - P[i] * L[j].
    """
    out, (light, plane) = _split("D3DXMatrixShadow", args, 2)
    if light is None:
        raise fail("pLight is NULL")
    lv = _floats(light, 4, "pLight")
    with _ieee():
        p = _normalize_plane(_plane(plane, "pPlane"))
        dot = p[0] * lv[0] + p[1] * lv[1] + p[2] * lv[2] + p[3] * lv[3]
        m = [(dot - p[i] * lv[j]) if i == j else -p[i] * lv[j] for i in range(4) for j in range(4)]
    return _store_matrix(out, m)


def _store_matrix(out: Any, values: list[Any]) -> D3DXMATRIX:
    result = D3DXMATRIX([float(v) for v in values])
    if out is None:
        return result
    if not isinstance(out, D3DMATRIX):
        raise TypeError(f"output must be a D3DMATRIX or D3DXMATRIX, got {type(out).__name__}")
    for name in out.field_names:
        setattr(out, name, getattr(result, name))
    return out  # type: ignore[return-value]


# --------------------------------------------------------------------------- projection


def _combined(world: Any, view: Any, projection: Any) -> np.ndarray:
    m = np.eye(4, dtype=np.float32)
    for factor in (world, view, projection):
        if factor is not None:  # D3D9: a NULL matrix counts as the identity (d3dx9math.h)
            m = _multiply(m, _matrix(factor))
    return m


def _viewport(vp: Any) -> tuple[np.float32, ...] | None:
    if vp is None:
        return None
    if not isinstance(vp, D3DVIEWPORT9):
        raise TypeError(f"pViewport must be a D3DVIEWPORT9, got {type(vp).__name__}")
    return (F(vp.X), F(vp.Y), F(vp.Width), F(vp.Height), F(vp.MinZ), F(vp.MaxZ))


def _project_rows(v: np.ndarray, vp: tuple[np.float32, ...] | None, m: np.ndarray) -> np.ndarray:
    r = _transform_coord_rows(v, m)
    if vp is not None:
        x, y, w, h, zmin, zmax = vp
        r = np.stack(
            [
                x + (F(1) + r[:, 0]) * w / F(2),
                y + (F(1) - r[:, 1]) * h / F(2),
                zmin + r[:, 2] * (zmax - zmin),
            ],
            axis=1,
        )
    return r


def _unproject_matrix(world: Any, view: Any, projection: Any) -> np.ndarray:
    m = _combined(world, view, projection)
    inverse = _inverse(m)
    # D3D9: a singular World*View*Projection is not inverted: D3DXMatrixInverse fails and leaves its output
    # (the product itself) as it was, so the point goes through the product (d3dx_geometry_probe's
    # D3DXVec3Unproject lines with a zero world matrix).
    return m if inverse is None else inverse


def _unproject_rows(v: np.ndarray, vp: tuple[np.float32, ...] | None, m: np.ndarray) -> np.ndarray:
    if vp is not None:
        x, y, w, h, zmin, zmax = vp
        v = np.stack(
            [
                F(2) * (v[:, 0] - x) / w - F(1),
                F(1) - F(2) * (v[:, 1] - y) / h,
                (v[:, 2] - zmin) / (zmax - zmin),
            ],
            axis=1,
        )
    return _transform_coord_rows(v, m)


def D3DXVec3Project(*args: Any) -> D3DXVECTOR3:
    """D3DXVECTOR3* D3DXVec3Project(D3DXVECTOR3 *pOut, CONST D3DXVECTOR3 *pV, CONST D3DVIEWPORT9 *pViewport,
    CONST D3DXMATRIX *pProjection, CONST D3DXMATRIX *pView, CONST D3DXMATRIX *pWorld)

    Object space to screen space: V * World * View * Projection divided by w, then x and y to viewport
    pixels (y down) and z to [MinZ, MaxZ]. Any of the four may be None (no viewport: clip-space x, y, z).
    """
    out, (v, vp, proj, view, world) = _split("D3DXVec3Project", args, 5)
    with _ieee():
        rows = np.array([_v3(v, "pV")], dtype=np.float32)
        r = _project_rows(rows, _viewport(vp), _combined(world, view, proj))[0]
    return _store(out, D3DXVECTOR3, r)


def D3DXVec3Unproject(*args: Any) -> D3DXVECTOR3:
    """D3DXVECTOR3* D3DXVec3Unproject(D3DXVECTOR3 *pOut, CONST D3DXVECTOR3 *pV, CONST D3DVIEWPORT9 *pViewport,
    CONST D3DXMATRIX *pProjection, CONST D3DXMATRIX *pView, CONST D3DXMATRIX *pWorld)

    Screen space back to object space: the inverse of D3DXVec3Project. A point whose transformed w is 0
    divides by zero (inf or NaN components), as in D3DX.
    """
    out, (v, vp, proj, view, world) = _split("D3DXVec3Unproject", args, 5)
    with _ieee():
        rows = np.array([_v3(v, "pV")], dtype=np.float32)
        r = _unproject_rows(rows, _viewport(vp), _unproject_matrix(world, view, proj))[0]
    return _store(out, D3DXVECTOR3, r)


def _read_positions(data: Any, count: int, stride: int, what: str) -> np.ndarray:
    """``count`` float3 positions, one every ``stride`` bytes from the start of ``data`` (an (n, 3) float
    array, a vertex record array whose first field is the position, or bytes), as an (n, 3) float32 array."""
    if data is None:
        raise fail(f"{what} is NULL")
    raw = np.ascontiguousarray(data)
    if count and stride < 12 and not (raw.dtype == np.float32 and stride == 0):
        raise fail(f"the stride {stride} is less than a D3DXVECTOR3 (12 bytes)")
    buffer = raw.view(np.uint8).reshape(-1)
    needed = (count - 1) * stride + 12 if count else 0
    if buffer.nbytes < needed:
        raise fail(
            f"{what} holds {buffer.nbytes} bytes; {count} positions every {stride} bytes need {needed}"
        )
    if not count:
        return np.zeros((0, 3), dtype=np.float32)
    view = np.lib.stride_tricks.as_strided(buffer, shape=(count, 12), strides=(stride, 1))
    return np.ascontiguousarray(view).view("<f4").reshape(count, 3)


def _write_positions(out: Any, rows: np.ndarray, stride: int) -> Any:
    if out is None:
        return rows
    buffer = np.asarray(out).view(np.uint8).reshape(-1)
    needed = (len(rows) - 1) * stride + 12 if len(rows) else 0
    if buffer.nbytes < needed or (len(rows) > 1 and stride < 12):
        raise fail(
            f"pOut holds {buffer.nbytes} bytes; {len(rows)} positions every {stride} bytes need {needed}"
        )
    data = rows.astype("<f4").view(np.uint8).reshape(len(rows), 12)
    for i in range(len(rows)):
        buffer[i * stride : i * stride + 12] = data[i]
    return out


def _array_function(name: str, rows_of: Any, matrix_of: Any, doc: str) -> Any:
    @d3dx_function
    def function(*args: Any) -> Any:
        if len(args) == 7:
            out, out_stride, (v, v_stride, vp, proj, view, world, n) = None, 12, args
        elif len(args) == 9:
            out, out_stride, v, v_stride, vp, proj, view, world, n = args
        else:
            raise TypeError(f"{name}() takes 9 arguments, or 7 without pOut and OutStride; got {len(args)}")
        count = operator.index(n)
        with _ieee():
            rows = _read_positions(v, count, operator.index(v_stride), "pV")
            result = rows_of(rows, _viewport(vp), matrix_of(world, view, proj))
        return _write_positions(out, result.astype(np.float32), operator.index(out_stride))

    function.__name__ = function.__qualname__ = name
    function.__doc__ = doc
    return function


D3DXVec3ProjectArray = _array_function(
    "D3DXVec3ProjectArray", _project_rows, _combined,
    "D3DXVECTOR3* D3DXVec3ProjectArray(D3DXVECTOR3 *pOut, UINT OutStride, CONST D3DXVECTOR3 *pV,\n"
    "UINT VStride, "
    "CONST D3DVIEWPORT9 *pViewport, CONST D3DXMATRIX *pProjection, CONST D3DXMATRIX *pView,\n"
    "CONST D3DXMATRIX *pWorld, UINT n)\n\n"
    "D3DXVec3Project on n positions every VStride bytes of pV; without pOut and OutStride, returns an\n"
    "(n, 3) "
    "float32 array, else writes pOut's bytes every OutStride bytes and returns pOut.",
)  # fmt: skip
D3DXVec3UnprojectArray = _array_function(
    "D3DXVec3UnprojectArray", _unproject_rows, _unproject_matrix,
    "D3DXVECTOR3* D3DXVec3UnprojectArray(D3DXVECTOR3 *pOut, UINT OutStride, CONST D3DXVECTOR3 *pV,\n"
    "UINT VStride, CONST D3DVIEWPORT9 *pViewport, CONST D3DXMATRIX *pProjection, CONST D3DXMATRIX *pView,\n"
    "CONST D3DXMATRIX *pWorld, UINT n)\n\nD3DXVec3Unproject on n positions, as D3DXVec3ProjectArray.",
)  # fmt: skip


# --------------------------------------------------------------------------- bounds


def _first_min(column: np.ndarray, smaller: Any) -> np.float32:
    """D3DX's running ``if (v < best) best = v`` from the first value: NaNs after the first are skipped,
    a NaN first stays, and of -0 and +0 the first seen wins."""
    best = column[0]
    if np.isnan(best):
        return best
    finite = column[~np.isnan(column)]
    extreme = smaller(finite)
    if extreme == best:
        return best
    return finite[np.flatnonzero(finite == extreme)[0]]


@d3dx_function
def D3DXComputeBoundingBox(
    pFirstPosition: Any, NumVertices: int, dwStride: int, pMin: Any = None, pMax: Any = None
) -> tuple[D3DXVECTOR3, D3DXVECTOR3]:
    """HRESULT D3DXComputeBoundingBox(CONST D3DXVECTOR3 *pFirstPosition, DWORD NumVertices, DWORD dwStride,
    D3DXVECTOR3 *pMin, D3DXVECTOR3 *pMax)

    Returns (min, max), filling pMin and pMax when given. pFirstPosition: an (n, 3) float array, a vertex
    record array with the position first, or its bytes; positions every dwStride bytes. With no vertices
    both corners are the first position (D3DX reads it anyway).
    """
    count, stride = operator.index(NumVertices), operator.index(dwStride)
    rows = _read_positions(pFirstPosition, max(count, 1), stride, "pFirstPosition")
    if count == 0:
        rows = rows[:1]
    low = [_first_min(rows[:, i], np.min) for i in range(3)]
    high = [_first_min(rows[:, i], np.max) for i in range(3)]
    return _store(pMin, D3DXVECTOR3, low), _store(pMax, D3DXVECTOR3, high)


@d3dx_function
def D3DXComputeBoundingSphere(
    pFirstPosition: Any, NumVertices: int, dwStride: int, pCenter: Any = None
) -> tuple[D3DXVECTOR3, float]:
    """HRESULT D3DXComputeBoundingSphere(CONST D3DXVECTOR3 *pFirstPosition, DWORD NumVertices,
    DWORD dwStride, D3DXVECTOR3 *pCenter, FLOAT *pRadius)

    Returns (center, radius): the centre is the mean of the positions (summed in order in float32, times
    1/n), the radius the largest distance from it. With no vertices the centre is NaN and the radius 0.
    """
    count, stride = operator.index(NumVertices), operator.index(dwStride)
    rows = _read_positions(pFirstPosition, count, stride, "pFirstPosition")
    with _ieee():
        total = np.cumsum(rows, axis=0, dtype=np.float32)[-1] if count else np.zeros(3, dtype=np.float32)
        scale = F(1) / F(count)
        center = total * scale
        diff = rows - center
        distances = np.sqrt((diff[:, 0] * diff[:, 0] + diff[:, 1] * diff[:, 1]) + diff[:, 2] * diff[:, 2])
        distances = distances[~np.isnan(distances)]
        radius = max(F(0), distances.max()) if distances.size else F(0)
    return _store(pCenter, D3DXVECTOR3, center), float(radius)


# --------------------------------------------------------------------------- ray probes


def D3DXBoxBoundProbe(*args: Any) -> bool:
    """BOOL D3DXBoxBoundProbe(CONST D3DXVECTOR3 *pMin, CONST D3DXVECTOR3 *pMax,
    CONST D3DXVECTOR3 *pRayPosition, CONST D3DXVECTOR3 *pRayDirection)

    Whether the ray meets the box (slab test on the reciprocal of each direction component).
    """
    names = ("pMin", "pMax", "pRayPosition", "pRayDirection")
    low, high, pos, direction = (_v3(a, n) for a, n in zip(args, names, strict=True))
    with _ieee():
        tmin = tmax = F(0)
        for axis in range(3):
            div = F(1) / direction[axis]
            near, far = (low, high) if div >= 0.0 else (high, low)
            t0, t1 = (near[axis] - pos[axis]) * div, (far[axis] - pos[axis]) * div
            if axis == 0:
                tmin, tmax = t0, t1
                if tmax < 0.0:
                    return False
                continue
            if t1 < 0.0 or tmin > t1 or t0 > tmax:
                return False
            if t0 > tmin:
                tmin = t0
            if t1 < tmax:
                tmax = t1
        return True


def D3DXSphereBoundProbe(*args: Any) -> bool:
    """BOOL D3DXSphereBoundProbe(CONST D3DXVECTOR3 *pCenter, FLOAT Radius, CONST D3DXVECTOR3 *pRayPosition,
    CONST D3DXVECTOR3 *pRayDirection)

    Whether the ray meets the sphere: its origin inside, or the sphere ahead of it.
    """
    center, radius, pos, direction = args
    c, p, d = _v3(center, "pCenter"), _v3(pos, "pRayPosition"), _v3(direction, "pRayDirection")
    r = F(float(radius))
    with _ieee():
        diff = _sub3(p, c)
        cc = _dot3(diff, diff) - r * r
        # D3D9: an origin inside the sphere hits whatever the direction, and a ray that only touches it (one
        # root) hits too (Windows in Wine's d3dx9 tests/mesh.c D3DXBoundProbeTest; the oracle's D3DX agrees on
        # all 400 D3DXSphereBoundProbe lines of d3dx_geometry_probe, on the surface and tangent ones too).
        if cc < 0.0:
            return True
        a = _dot3(d, d)
        b = _dot3(diff, d)
        disc = b * b - a * cc
        return bool(disc >= 0.0 and (b <= 0.0 or disc > b * b))


def _intersect_tri(p0: _Vec, p1: _Vec, p2: _Vec, pos: _Vec, d: _Vec) -> tuple[np.float32, ...] | None:
    """(u, v, dist) where the ray meets the triangle, or None: solves [e1 e2 -d] (u v t) = pos - p0 through
    D3DX's 4x4 inverse."""
    m = np.array(
        [[p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2], 0],
         [p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2], 0],
         [-d[0], -d[1], -d[2], 0],
         [0, 0, 0, 1]],
        dtype=np.float32,
    )  # fmt: skip
    inverse = _inverse(m)
    if inverse is None:
        return None
    vec = (pos[0] - p0[0], pos[1] - p0[1], pos[2] - p0[2], F(0))
    u, v, t = (
        inverse[0, j] * vec[0] + inverse[1, j] * vec[1] + inverse[2, j] * vec[2] + inverse[3, j] * vec[3]
        for j in range(3)
    )
    if u >= 0.0 and v >= 0.0 and u + v <= 1.0 and t >= 0.0:
        return (u, v, np.abs(t))
    return None


def D3DXIntersectTri(*args: Any) -> tuple[bool, float | None, float | None, float | None]:
    """BOOL D3DXIntersectTri(CONST D3DXVECTOR3 *p0, CONST D3DXVECTOR3 *p1, CONST D3DXVECTOR3 *p2,
    CONST D3DXVECTOR3 *pRayPos, CONST D3DXVECTOR3 *pRayDir, FLOAT *pU, FLOAT *pV, FLOAT *pDist)

    Returns (hit, U, V, Dist): the hit point is p0 + U (p1 - p0) + V (p2 - p0), Dist times the direction's
    length from the origin; both faces count. On a miss U, V and Dist are None (D3DX leaves them unwritten).
    A ray parallel to the triangle's plane misses (the system is singular).
    """
    names = ("p0", "p1", "p2", "pRayPos", "pRayDir")
    vectors = [_v3(a, n) for a, n in zip(args, names, strict=True)]
    with _ieee():
        hit = _intersect_tri(*vectors)
    if hit is None:
        return False, None, None, None
    return True, float(hit[0]), float(hit[1]), float(hit[2])


def _mesh_triangles(mesh: Any) -> tuple[np.ndarray, np.ndarray]:
    """The mesh's positions ((n, 3) float32, the first 12 bytes of each vertex) and faces ((f, 3) indices)."""
    stride = mesh.GetNumBytesPerVertex()
    vertices = mesh.LockVertexBuffer(0)
    try:
        positions = _read_positions(vertices, mesh.GetNumVertices(), stride, "the mesh's vertex buffer")
    finally:
        mesh.UnlockVertexBuffer()
    indices = mesh.LockIndexBuffer(0)
    try:
        faces = np.array(indices, copy=True).reshape(-1)[: 3 * mesh.GetNumFaces()].reshape(-1, 3)
    finally:
        mesh.UnlockIndexBuffer()
    return positions, faces.astype(np.int64)


@d3dx_function
def D3DXIntersect(
    pMesh: Any, pRayPos: Any, pRayDir: Any
) -> tuple[bool, int, float, float, float, list[D3DXINTERSECTINFO], int]:
    """HRESULT D3DXIntersect(LPD3DXBASEMESH pMesh, CONST D3DXVECTOR3 *pRayPos, CONST D3DXVECTOR3 *pRayDir,
    BOOL *pHit, DWORD *pFaceIndex, FLOAT *pU, FLOAT *pV, FLOAT *pDist, LPD3DXBUFFER *ppAllHits,
    DWORD *pCountOfHits)

    Returns (Hit, FaceIndex, U, V, Dist, AllHits, CountOfHits): the nearest face the ray meets (the lowest
    face index among equal distances) with D3DXIntersectTri's barycentrics and distance, every hit as
    D3DXINTERSECTINFO in face order, and their count. Without a hit: (False, 0, 0.0, 0.0, 0.0, [], 0).
    """
    if pMesh is None:
        raise fail("pMesh is NULL")
    pos, direction = _v3(pRayPos, "pRayPos"), _v3(pRayDir, "pRayDir")
    positions, faces = _mesh_triangles(pMesh)
    if faces.size and (faces.max() >= len(positions)):
        raise fail(f"the mesh's index buffer refers to vertex {int(faces.max())} of {len(positions)}")
    hits: list[D3DXINTERSECTINFO] = []
    with _ieee():
        for index, (i0, i1, i2) in enumerate(faces.tolist()):
            hit = _intersect_tri(
                tuple(positions[i0]), tuple(positions[i1]), tuple(positions[i2]), pos, direction
            )
            if hit is not None:
                hits.append(D3DXINTERSECTINFO(index, float(hit[0]), float(hit[1]), float(hit[2])))
    if not hits:
        return False, 0, 0.0, 0.0, 0.0, [], 0
    nearest = min(hits, key=lambda h: h.Dist)
    return True, nearest.FaceIndex, nearest.U, nearest.V, nearest.Dist, hits, len(hits)


def D3DXFresnelTerm(*args: Any) -> float:
    """FLOAT D3DXFresnelTerm(FLOAT CosTheta, FLOAT RefractionIndex)

    The unpolarised Fresnel reflectance for the cosine of the incidence angle and the ratio of indices.
    """
    costheta, index = (F(float(a)) for a in args)
    with _ieee():
        g = np.sqrt(index * index + costheta * costheta - F(1))
        a = g + costheta
        d = g - costheta
        ca = costheta * a - F(1)
        cd = costheta * d + F(1)
        result = ca * ca / (cd * cd) + F(1)
        result = result * (F(0.5) * d * d / (a * a))
    return float(result)
