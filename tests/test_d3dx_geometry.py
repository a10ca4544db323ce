"""D3DX geometry against the oracle's D3DX 9 (tests/oracle/d3dx_geometry_probe.txt, captured by
tests/oracle/run_d3dx_geometry_probe.py from seeded inputs) and against hand-worked cases.

Tolerance: none. Every float32 result must have the bits D3DX gave (any NaN equals any NaN, since NaN
payloads are not part of the D3DX contract); booleans and HRESULTs must be equal.
"""

from __future__ import annotations

import struct
from collections import defaultdict
from pathlib import Path

import numpy as np
import pytest

from d3d9emu.constants import D3DERR_INVALIDCALL, D3DFVF_NORMAL, D3DFVF_XYZ
from d3d9emu.d3dx import (
    D3DXMATRIX,
    D3DXPLANE,
    D3DXVECTOR3,
    D3DXVECTOR4,
    D3DXBoxBoundProbe,
    D3DXComputeBoundingBox,
    D3DXComputeBoundingSphere,
    D3DXFresnelTerm,
    D3DXIntersect,
    D3DXIntersectTri,
    D3DXMatrixReflect,
    D3DXMatrixShadow,
    D3DXPlaneDot,
    D3DXPlaneDotCoord,
    D3DXPlaneDotNormal,
    D3DXPlaneFromPointNormal,
    D3DXPlaneFromPoints,
    D3DXPlaneIntersectLine,
    D3DXPlaneNormalize,
    D3DXPlaneTransform,
    D3DXSphereBoundProbe,
    D3DXVec3Project,
    D3DXVec3ProjectArray,
    D3DXVec3Unproject,
    D3DXVec3UnprojectArray,
    ID3DXMesh,
)
from d3d9emu.errors import D3DError
from d3d9emu.structs import D3DVIEWPORT9, to_matrix_array

PROBE = Path(__file__).parent / "oracle" / "d3dx_geometry_probe.txt"


def _f(token: str) -> float:
    return struct.unpack("<f", struct.pack("<I", int(token, 16)))[0]


def _records() -> dict[str, list[tuple[list[str], list[str]]]]:
    calls: dict[str, list[tuple[list[str], list[str]]]] = defaultdict(list)
    for line in PROBE.read_text().splitlines():
        name, rest = line.split(" ", 1)
        parts = rest.split(";")
        calls[name].append((parts[0].split(), [p.split() for p in parts[1:]]))  # type: ignore[misc]
    return calls


CALLS = _records()


def same(got: float, want: float) -> bool:
    g, w = np.float32(got), np.float32(want)
    if np.isnan(g) and np.isnan(w):
        return True
    return g.tobytes() == w.tobytes()


def floats(tokens: list[str]) -> list[float]:
    return [_f(t) for t in tokens]


def vec(tokens: list[str]) -> D3DXVECTOR3:
    return D3DXVECTOR3(*floats(tokens))


def plane(tokens: list[str]) -> D3DXPLANE:
    return D3DXPLANE(*floats(tokens))


def matrix(tokens: list[str]) -> D3DXMATRIX:
    return D3DXMATRIX(floats(tokens))


def viewport(tokens: list[str]) -> D3DVIEWPORT9:
    x, y, w, h = (int(t, 16) for t in tokens[:4])
    return D3DVIEWPORT9(x, y, w, h, _f(tokens[4]), _f(tokens[5]))


def agreement(name: str, check) -> tuple[int, int]:  # type: ignore[no-untyped-def]
    """(agreeing calls, calls) of the probe's ``name`` lines; ``check(inputs, outputs)``: one agrees."""
    rows = CALLS[name]
    assert rows, name
    good = sum(bool(check(i, o)) for i, o in rows)
    return good, len(rows)


def all_same(got: list[float], want: list[float]) -> bool:
    return len(got) == len(want) and all(same(g, w) for g, w in zip(got, want, strict=True))


def test_probe_has_every_function() -> None:
    assert {name: len(rows) for name, rows in CALLS.items()} == {
        "D3DXPlaneFromPoints": 300, "D3DXPlaneFromPointNormal": 300, "D3DXPlaneNormalize": 300,
        "D3DXPlaneDot": 300, "D3DXPlaneIntersectLine": 300, "D3DXPlaneTransform": 300,
        "D3DXMatrixReflect": 300, "D3DXMatrixShadow": 300, "D3DXVec3Project": 300, "D3DXVec3Unproject": 300,
        "D3DXVec3ProjectArray": 10, "D3DXVec3UnprojectArray": 10, "D3DXComputeBounds": 100,
        "D3DXBoxBoundProbe": 400, "D3DXSphereBoundProbe": 400, "D3DXIntersectTri": 400,
        "D3DXFresnelTerm": 200, "D3DXIntersect": 30,
    }  # fmt: skip


def test_plane_from_points_matches_d3dx() -> None:
    def check(i: list[str], o: list[list[str]]) -> bool:
        return all_same(list(D3DXPlaneFromPoints(vec(i[0:3]), vec(i[3:6]), vec(i[6:9]))), floats(o[0]))

    assert agreement("D3DXPlaneFromPoints", check) == (300, 300)


def test_plane_from_point_normal_matches_d3dx() -> None:
    def check(i: list[str], o: list[list[str]]) -> bool:
        return all_same(list(D3DXPlaneFromPointNormal(vec(i[0:3]), vec(i[3:6]))), floats(o[0]))

    assert agreement("D3DXPlaneFromPointNormal", check) == (300, 300)


def test_plane_normalize_matches_d3dx() -> None:
    def check(i: list[str], o: list[list[str]]) -> bool:
        return all_same(list(D3DXPlaneNormalize(plane(i))), floats(o[0]))

    assert agreement("D3DXPlaneNormalize", check) == (300, 300)


def test_plane_dots_match_d3dx() -> None:
    def check(i: list[str], o: list[list[str]]) -> bool:
        p, w = plane(i[0:4]), floats(i[4:8])
        got = [D3DXPlaneDot(p, D3DXVECTOR4(*w)), D3DXPlaneDotCoord(p, w[:3]), D3DXPlaneDotNormal(p, w[:3])]
        return all_same(got, floats(o[0]))

    assert agreement("D3DXPlaneDot", check) == (300, 300)


def test_plane_intersect_line_matches_d3dx() -> None:
    def check(i: list[str], o: list[list[str]]) -> bool:
        got = D3DXPlaneIntersectLine(plane(i[0:4]), vec(i[4:7]), vec(i[7:10]))
        if o[0][0] == "0":
            return got is None
        return got is not None and all_same(list(got), floats(o[0][1:4]))

    assert agreement("D3DXPlaneIntersectLine", check) == (300, 300)
    parallel = sum(o[0][0] == "0" for _, o in CALLS["D3DXPlaneIntersectLine"])
    assert parallel >= 20  # the probe's parallel lines and degenerate planes reach the NULL branch


def test_plane_transform_matches_d3dx() -> None:
    def check(i: list[str], o: list[list[str]]) -> bool:
        return all_same(list(D3DXPlaneTransform(plane(i[0:4]), matrix(i[4:20]))), floats(o[0]))

    assert agreement("D3DXPlaneTransform", check) == (300, 300)


def test_matrix_reflect_matches_d3dx() -> None:
    def check(i: list[str], o: list[list[str]]) -> bool:
        got = to_matrix_array(D3DXMatrixReflect(plane(i))).ravel().tolist()
        return all_same(got, floats(o[0]))

    assert agreement("D3DXMatrixReflect", check) == (300, 300)


def test_matrix_shadow_matches_d3dx() -> None:
    def check(i: list[str], o: list[list[str]]) -> bool:
        got = to_matrix_array(D3DXMatrixShadow(D3DXVECTOR4(*floats(i[0:4])), plane(i[4:8]))).ravel().tolist()
        return all_same(got, floats(o[0]))

    assert agreement("D3DXMatrixShadow", check) == (300, 300)


def _camera_args(i: list[str]) -> tuple[int, list[str], D3DVIEWPORT9, D3DXMATRIX, D3DXMATRIX, D3DXMATRIX]:
    nulls = int(i[0], 16)
    return nulls, i[1:4], viewport(i[4:10]), matrix(i[10:26]), matrix(i[26:42]), matrix(i[42:58])


@pytest.mark.parametrize("name, function", [("D3DXVec3Project", D3DXVec3Project),
                                            ("D3DXVec3Unproject", D3DXVec3Unproject)])  # fmt: skip
def test_project_and_unproject_match_d3dx(name: str, function) -> None:  # type: ignore[no-untyped-def]
    def check(i: list[str], o: list[list[str]]) -> bool:
        nulls, v, vp, proj, view, world = _camera_args(i)
        got = function(
            vec(v),
            None if nulls & 8 else vp,
            None if nulls & 4 else proj,
            None if nulls & 2 else view,
            None if nulls & 1 else world,
        )
        return all_same(list(got), floats(o[0]))

    assert agreement(name, check) == (300, 300)


@pytest.mark.parametrize("name, function", [("D3DXVec3ProjectArray", D3DXVec3ProjectArray),
                                            ("D3DXVec3UnprojectArray", D3DXVec3UnprojectArray)])  # fmt: skip
def test_project_arrays_match_d3dx(name: str, function) -> None:  # type: ignore[no-untyped-def]
    def check(i: list[str], o: list[list[str]]) -> bool:
        data = np.array(floats(i[0:32]), dtype=np.float32)
        vp, proj, view, world = viewport(i[32:38]), matrix(i[38:54]), matrix(i[54:70]), matrix(i[70:86])
        out = np.zeros(40, dtype=np.float32)
        function(out, 20, data, 16, vp, proj, view, world, 8)
        compact = function(data, 16, vp, proj, view, world, 8)
        want = np.array(floats(o[0]), dtype=np.float32).reshape(8, 5)
        return all_same(out.tolist(), want.ravel().tolist()) and all_same(
            compact.ravel().tolist(), want[:, :3].ravel().tolist()
        )

    assert agreement(name, check) == (10, 10)


def test_bounding_box_and_sphere_match_d3dx() -> None:
    def check(i: list[str], o: list[list[str]]) -> bool:
        n = int(i[0], 16)
        data = np.array(floats(i[1:]), dtype=np.float32)
        lo, hi = D3DXComputeBoundingBox(data, n, 16)
        center, radius = D3DXComputeBoundingSphere(data, n, 16)
        want = o[0]
        return all_same([*lo, *hi], floats(want[1:7])) and all_same([*center, radius], floats(want[8:12]))

    assert agreement("D3DXComputeBounds", check) == (100, 100)


def test_box_bound_probe_matches_d3dx() -> None:
    def check(i: list[str], o: list[list[str]]) -> bool:
        return D3DXBoxBoundProbe(vec(i[0:3]), vec(i[3:6]), vec(i[6:9]), vec(i[9:12])) == bool(
            int(o[0][0], 16)
        )

    assert agreement("D3DXBoxBoundProbe", check) == (400, 400)


def test_sphere_bound_probe_matches_d3dx() -> None:
    """D3D9: the origin inside or on the sphere and a tangent ray hit (Windows in Wine's d3dx9 tests/mesh.c
    D3DXBoundProbeTest; the oracle's D3DX, which the probe ran, follows the same rule)."""

    def check(i: list[str], o: list[list[str]]) -> bool:
        got = D3DXSphereBoundProbe(vec(i[0:3]), _f(i[3]), vec(i[4:7]), vec(i[7:10]))
        return got == bool(int(o[0][0], 16))

    assert agreement("D3DXSphereBoundProbe", check) == (400, 400)


def test_sphere_bound_probe_windows_cases() -> None:
    """The cases Wine's D3DXBoundProbeTest records for Windows."""
    center, radius = D3DXVECTOR3(1, 2, 3), float(np.sqrt(np.float32(77)))
    down, up = D3DXVECTOR3(2, -4, 2), D3DXVECTOR3(-2, 4, -2)
    assert D3DXSphereBoundProbe(center, radius, D3DXVECTOR3(5, 5, 9), down)
    assert not D3DXSphereBoundProbe(center, radius, D3DXVECTOR3(45, -75, 49), down)
    assert D3DXSphereBoundProbe(center, radius, D3DXVECTOR3(45, -75, 49), up)
    assert not D3DXSphereBoundProbe(center, radius, D3DXVECTOR3(5, 11, 9), up)
    assert not D3DXSphereBoundProbe(center, radius, D3DXVECTOR3(5, 11, 9), down)
    assert not D3DXSphereBoundProbe(center, 1.0, D3DXVECTOR3(2, 2, 3), down)
    assert D3DXSphereBoundProbe(center, 1.0, D3DXVECTOR3(2, 2, 3), D3DXVECTOR3(0, 0, 1))


def test_intersect_tri_matches_d3dx() -> None:
    def check(i: list[str], o: list[list[str]]) -> bool:
        hit, u, v, dist = D3DXIntersectTri(*(vec(i[k : k + 3]) for k in range(0, 15, 3)))
        if o[0][0] == "0":
            return not hit and u is None
        return hit and all_same([u, v, dist], floats(o[0][1:4]))  # type: ignore[list-item]

    assert agreement("D3DXIntersectTri", check) == (400, 400)
    hits = sum(o[0][0] == "1" for _, o in CALLS["D3DXIntersectTri"])
    assert 40 <= hits <= 360  # the probe reaches both branches


def test_fresnel_term_matches_d3dx() -> None:
    def check(i: list[str], o: list[list[str]]) -> bool:
        return same(D3DXFresnelTerm(_f(i[0]), _f(i[1])), _f(o[0][0]))

    assert agreement("D3DXFresnelTerm", check) == (200, 200)


def test_intersect_matches_d3dx_intersect_tri_per_face(device) -> None:  # type: ignore[no-untyped-def]
    """D3DXIntersect on the probe's meshes: the probe's own D3DXIntersectTri loop is the judge (Wine's
    D3DXIntersect returns E_NOTIMPL, so real D3DX's nearest-face choice is not captured)."""
    for i, o in CALLS["D3DXIntersect"]:
        nv, nf = int(i[0], 16), int(i[1], 16)
        positions = np.array(floats(i[2 : 2 + 3 * nv]), dtype=np.float32).reshape(nv, 3)
        faces = np.array([int(t, 16) for t in i[2 + 3 * nv : 2 + 3 * nv + 3 * nf]], dtype=np.uint16).reshape(
            nf, 3
        )
        pos, direction = vec(i[-6:-3]), vec(i[-3:])
        assert o[0][0] == "80004001"
        expected = [(int(t[0], 16), *floats(t[1:4])) for t in np.array(o[1]).reshape(-1, 4).tolist()]
        vertices = np.zeros((nv, 6), dtype=np.float32)
        vertices[:, :3] = positions
        mesh = ID3DXMesh.from_arrays(device, D3DFVF_XYZ | D3DFVF_NORMAL, vertices, faces)
        hit, face, u, v, dist, all_hits, count = D3DXIntersect(mesh, pos, direction)
        assert count == len(expected) == len(all_hits)
        assert [(h.FaceIndex, h.U, h.V, h.Dist) for h in all_hits] == expected
        if expected:
            nearest = min(expected, key=lambda e: e[3])
            assert hit and (face, u, v, dist) == nearest
        else:
            assert (hit, face, u, v, dist) == (False, 0, 0.0, 0.0, 0.0)
        mesh.Release()


# --------------------------------------------------------------------------- hand-worked cases


def test_reflect_through_y_zero_plane_flips_y() -> None:
    m = to_matrix_array(D3DXMatrixReflect(D3DXPLANE(0, 2, 0, -2)))  # y = 1, not normalised
    assert m.tolist() == [[1, 0, 0, 0], [0, -1, 0, 0], [0, 0, 1, 0], [0, 2, 0, 1]]


def test_shadow_of_a_directional_light_on_the_ground() -> None:
    m = to_matrix_array(D3DXMatrixShadow(D3DXVECTOR4(0, 1, 0, 0), D3DXPLANE(0, 1, 0, 0)))
    point = np.array([3.0, 5.0, 7.0, 1.0]) @ m
    assert (point[:3] / point[3]).tolist() == [3.0, 0.0, 7.0]


def test_project_then_unproject_round_trips() -> None:
    proj = D3DXMATRIX(np.diag([1.0, 1.0, 1.0, 1.0]))
    vp = D3DVIEWPORT9(0, 0, 640, 480, 0.0, 1.0)
    screen = D3DXVec3Project(D3DXVECTOR3(0.5, -0.5, 0.25), vp, proj, None, None)
    assert list(screen) == [480.0, 360.0, 0.25]
    assert list(D3DXVec3Unproject(screen, vp, proj, None, None)) == [0.5, -0.5, 0.25]


def test_unproject_w_zero_divides_by_zero() -> None:
    """A projection whose inverse sends the point to w = 0 gives non-finite components, as D3DX does."""
    proj = D3DXMATRIX([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 1, 0])  # swaps z and w: its own inverse
    out = D3DXVec3Unproject(D3DXVECTOR3(0, 0, 0), None, proj, None, None)
    assert not np.isfinite(list(out)).all()


def test_plane_intersect_line_parallel_returns_null_and_keeps_output() -> None:
    out = D3DXVECTOR3(7, 7, 7)
    assert (
        D3DXPlaneIntersectLine(out, D3DXPLANE(0, 1, 0, 0), D3DXVECTOR3(0, 1, 0), D3DXVECTOR3(5, 1, 3)) is None
    )
    assert list(out) == [7, 7, 7]


def test_plane_from_collinear_points_is_zero() -> None:
    p = D3DXPlaneFromPoints(D3DXVECTOR3(0, 0, 0), D3DXVECTOR3(1, 1, 1), D3DXVECTOR3(2, 2, 2))
    assert list(p) == [0.0, 0.0, 0.0, 0.0]


def test_c_form_fills_the_output() -> None:
    out = D3DXPLANE()
    assert D3DXPlaneNormalize(out, D3DXPLANE(0, 0, 3, 6)) is out
    assert list(out) == [0.0, 0.0, 1.0, 2.0]


def test_bounds_of_a_record_array_and_bad_input() -> None:
    vertices = np.zeros(3, dtype=[("position", "<f4", 3), ("normal", "<f4", 3)])
    vertices["position"] = [[1, -2, 3], [-4, 5, 0], [2, 2, 9]]
    lo, hi = D3DXComputeBoundingBox(vertices, 3, 24)
    assert (list(lo), list(hi)) == ([-4, -2, 0], [2, 5, 9])
    with pytest.raises(D3DError) as error:
        D3DXComputeBoundingBox(None, 3, 24)
    assert error.value.hr == D3DERR_INVALIDCALL and "pFirstPosition" in str(error.value)
    with pytest.raises(D3DError):
        D3DXComputeBoundingSphere(vertices, 4, 24)  # reads past the array
