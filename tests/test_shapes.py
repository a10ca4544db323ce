"""d3d9emu.d3dx.shapes: counts, surfaces, winding and the exact D3DX vertex and face orders.

The hard-coded values were read back from the oracle's D3DX (tests/oracle_scenes/verify_shapes.py
--buffers compares every vertex and index bit for bit), the argument limits from tests/golden/d3dx_probe.hr
(tests/golden/probe_d3dx.py); no Wine is needed here.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from d3d9emu import D3D_OK, D3DERR_INVALIDCALL
from d3d9emu.d3dx import shapes


def _bits(a: np.ndarray) -> np.ndarray:
    return np.asarray(a, np.float32).view(np.uint32)


def _cross(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    p = vertices[:, :3].astype(np.float64)
    f = faces.astype(np.int64)
    return np.cross(p[f[:, 1]] - p[f[:, 0]], p[f[:, 2]] - p[f[:, 0]])


def _check_layout(vertices: np.ndarray, faces: np.ndarray, nv: int, nf: int) -> None:
    assert vertices.shape == (nv, 6) and vertices.dtype == np.float32
    assert faces.shape == (nf, 3)
    assert faces.dtype == (np.uint32 if nv > 65535 else np.uint16)
    assert faces.min() == 0 and faces.max() == nv - 1
    assert len(np.unique(faces)) == nv


def _check_unit_normals(vertices: np.ndarray) -> None:
    length = np.linalg.norm(vertices[:, 3:].astype(np.float64), axis=1)
    np.testing.assert_allclose(length, 1.0, atol=1e-6)


def _check_outward(vertices: np.ndarray, faces: np.ndarray) -> None:
    """D3D's front faces are clockwise; in its left-handed frame (v1-v0)x(v2-v0) then points out."""
    cross = _cross(vertices, faces)
    normal = vertices[faces.astype(np.int64), 3:].astype(np.float64).sum(axis=1)
    area = np.linalg.norm(cross, axis=1)
    live = area > 1e-9 * area.max()
    assert np.all(np.einsum("ij,ij->i", cross[live], normal[live]) > 0)


# --- box -------------------------------------------------------------------------------------


def test_box_counts_layout_and_faces() -> None:
    vertices, faces = shapes.box_geometry(1, 2, 3)
    _check_layout(vertices, faces, 24, 12)
    expected = [[4 * s, 4 * s + 1, 4 * s + 2] for s in range(6)]
    expected = [row for s in range(6) for row in (expected[s], [4 * s + 2, 4 * s + 3, 4 * s])]
    assert faces.tolist() == expected


def test_box_vertices_in_d3dx_order() -> None:
    vertices, _ = shapes.box_geometry(1, 2, 3)
    assert vertices[:8].tolist() == [
        [-0.5, -1.0, -1.5, -1.0, 0.0, 0.0],
        [-0.5, -1.0, 1.5, -1.0, 0.0, 0.0],
        [-0.5, 1.0, 1.5, -1.0, 0.0, 0.0],
        [-0.5, 1.0, -1.5, -1.0, 0.0, 0.0],
        [-0.5, 1.0, -1.5, 0.0, 1.0, 0.0],
        [-0.5, 1.0, 1.5, 0.0, 1.0, 0.0],
        [0.5, 1.0, 1.5, 0.0, 1.0, 0.0],
        [0.5, 1.0, -1.5, 0.0, 1.0, 0.0],
    ]
    side_normals = vertices[::4, 3:].tolist()
    assert side_normals == [[-1, 0, 0], [0, 1, 0], [1, 0, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]]
    assert np.all(vertices.reshape(6, 4, 6)[:, :, 3:] == vertices[::4, None, 3:])


@pytest.mark.parametrize("size", [(1, 2, 3), (2.5, 0.75, 1.25), (0.1, 0.1, 0.1)])
def test_box_surface_and_winding(size: tuple[float, float, float]) -> None:
    vertices, faces = shapes.box_geometry(*size)
    half = np.array(size, np.float32) / 2
    np.testing.assert_array_equal(np.abs(vertices[:, :3]), np.broadcast_to(half, (24, 3)))
    p, n = vertices[:, :3], vertices[:, 3:]
    assert np.all(np.sum(p * n, axis=1) == np.sum(half * np.abs(n), axis=1))
    _check_unit_normals(vertices)
    _check_outward(vertices, faces)


def test_box_zero_size_is_accepted() -> None:
    vertices, faces = shapes.box_geometry(0, 0, 0)
    assert vertices.shape == (24, 6) and faces.shape == (12, 3)
    assert np.all(vertices[:, :3] == 0)


# --- sphere ----------------------------------------------------------------------------------


@pytest.mark.parametrize("slices,stacks", [(2, 2), (4, 3), (3, 5), (20, 20), (37, 23), (7, 2)])
def test_sphere_counts(slices: int, stacks: int) -> None:
    vertices, faces = shapes.sphere_geometry(1.0, slices, stacks)
    _check_layout(vertices, faces, 2 + slices * (stacks - 1), 2 * slices * (stacks - 1))


def test_sphere_4_3_exact() -> None:
    vertices, faces = shapes.sphere_geometry(1, 4, 3)
    assert faces.tolist() == [
        [0, 2, 1], [0, 3, 2], [0, 4, 3], [0, 1, 4],
        [1, 2, 5], [2, 6, 5], [2, 3, 6], [3, 7, 6], [3, 4, 7], [4, 8, 7], [4, 1, 8], [1, 5, 8],
        [5, 6, 9], [6, 7, 9], [7, 8, 9], [8, 5, 9],
    ]  # fmt: skip
    assert vertices[0].tolist() == [0, 0, 1, 0, 0, 1]
    assert vertices[9].tolist() == [0, 0, -1, 0, 0, -1]
    # Float32 sinf/cosf of float32 angles, bit for bit: slice 0 at +y, slice 1 at +x.
    assert _bits(vertices[1]).tolist() == [
        0xB3229634, 0x3F5DB3D8, 0x3EFFFFFF, 0xB3229634, 0x3F5DB3D8, 0x3EFFFFFF,
    ]  # fmt: skip
    assert _bits(vertices[2, :3]).tolist() == [0x3F5DB3D8, 0x00000000, 0x3EFFFFFF]
    assert _bits(vertices[5, 1:3]).tolist() == [0x3F5DB3D7, 0xBF000001]


@pytest.mark.parametrize("radius,slices,stacks", [(1.0, 4, 3), (2.5, 20, 13), (0.3, 3, 7), (1.7, 64, 63)])
def test_sphere_surface_and_winding(radius: float, slices: int, stacks: int) -> None:
    vertices, faces = shapes.sphere_geometry(radius, slices, stacks)
    p = vertices[:, :3].astype(np.float64)
    np.testing.assert_allclose(np.linalg.norm(p, axis=1), radius, rtol=1e-6)
    np.testing.assert_allclose(vertices[:, 3:], vertices[:, :3] / np.float32(radius), atol=1e-6)
    _check_unit_normals(vertices)
    _check_outward(vertices, faces)
    assert np.all(np.einsum("ij,ij->i", _cross(vertices, faces), p[faces.astype(np.int64)].sum(axis=1)) > 0)


def test_sphere_poles_and_rings() -> None:
    vertices, _ = shapes.sphere_geometry(2.0, 6, 4)
    rings = vertices[1:-1].reshape(3, 6, 6)
    np.testing.assert_allclose(rings[:, 0, 2], 2 * np.cos(np.pi / 4 * np.arange(1, 4)), atol=1e-6)
    np.testing.assert_allclose(rings[0, :, 0] / rings[0, 0, 1], np.cos(np.pi / 2 - np.arange(6) * np.pi / 3),
                               atol=1e-6)


def test_sphere_big_uses_32bit_indices() -> None:
    vertices, faces = shapes.sphere_geometry(1.0, 256, 257)
    assert vertices.shape[0] == 65538 and faces.dtype == np.uint32
    assert faces.max() == 65537


# --- cylinder --------------------------------------------------------------------------------


@pytest.mark.parametrize("slices,stacks", [(2, 1), (3, 1), (7, 4), (20, 2), (32, 13)])
def test_cylinder_counts(slices: int, stacks: int) -> None:
    vertices, faces = shapes.cylinder_geometry(1.0, 0.5, 2.0, slices, stacks)
    _check_layout(vertices, faces, 2 + slices * (stacks + 3), 2 * slices * (stacks + 1))


def test_cylinder_3_1_exact() -> None:
    vertices, faces = shapes.cylinder_geometry(1, 0.5, 2, 3, 1)
    assert faces.tolist() == [
        [0, 1, 2], [0, 2, 3], [0, 3, 1],
        [4, 7, 5], [5, 7, 8], [5, 8, 6], [6, 8, 9], [6, 9, 4], [4, 9, 7],
        [10, 13, 11], [11, 13, 12], [12, 13, 10],
    ]  # fmt: skip
    assert vertices[0].tolist() == [0, 0, -1, 0, 0, -1]
    assert vertices[13].tolist() == [0, 0, 1, 0, 0, 1]
    assert _bits(vertices[1]).tolist() == [0xB33BBD2E, 0x3F800000, 0xBF800000, 0, 0, 0xBF800000]
    side = [0xB33BBD2E, 0x3F800000, 0xBF800000, 0xB3362232, 0x3F785B43, 0x3E785B43]
    assert _bits(vertices[4]).tolist() == side
    assert _bits(vertices[7, :3]).tolist() == [0xB2BBBD2E, 0x3F000000, 0x3F800000]


@pytest.mark.parametrize(
    "r1,r2,length,slices,stacks", [(1.0, 1.0, 2.0, 3, 1), (0.5, 1.2, 2.5, 7, 4), (0.9, 0.4, 1.7, 32, 13)]
)
def test_cylinder_surface_and_winding(r1: float, r2: float, length: float, slices: int, stacks: int) -> None:
    vertices, faces = shapes.cylinder_geometry(r1, r2, length, slices, stacks)
    rings = vertices[1:-1].reshape(stacks + 3, slices, 6).astype(np.float64)
    radius = np.linalg.norm(rings[..., :2], axis=-1)
    t = (rings[..., 2] + length / 2) / length
    np.testing.assert_allclose(radius, r1 + (r2 - r1) * t, atol=1e-5)
    np.testing.assert_allclose(rings[0, :, 2], -length / 2)
    np.testing.assert_allclose(rings[-1, :, 2], length / 2, atol=1e-5)
    assert np.all(rings[0, :, 3:] == [0, 0, -1]) and np.all(rings[-1, :, 3:] == [0, 0, 1])
    side = rings[1:-1, :, 3:]
    np.testing.assert_allclose(side[..., 2], (r1 - r2) / np.hypot(length, r1 - r2), atol=1e-6)
    _check_unit_normals(vertices)
    _check_outward(vertices, faces)


def test_cylinder_cone_and_flat() -> None:
    vertices, faces = shapes.cylinder_geometry(1.0, 0.0, 1.5, 20, 2)
    assert np.all(vertices[-21:, :2] == 0)
    _check_outward(vertices, faces)
    vertices, _ = shapes.cylinder_geometry(0.6, 0.6, 0.0, 9, 3)
    assert np.all(vertices[:, 2] == 0)
    assert np.all(vertices[10:-10, 5] == 0)  # 0/0 slope: the side normals stay radial


# --- torus -----------------------------------------------------------------------------------


@pytest.mark.parametrize("sides,rings", [(3, 3), (7, 12), (20, 30), (9, 5)])
def test_torus_counts(sides: int, rings: int) -> None:
    vertices, faces = shapes.torus_geometry(0.25, 1.0, sides, rings)
    _check_layout(vertices, faces, sides * rings, 2 * sides * rings)


def test_torus_exact() -> None:
    vertices, faces = shapes.torus_geometry(0.5, 2, 3, 4)
    assert faces[:8].tolist() == [[0, 1, 3], [3, 1, 4], [1, 2, 4], [4, 2, 5], [2, 0, 5], [5, 0, 3],
                                  [3, 4, 6], [6, 4, 7]]
    assert faces[-4:].tolist() == [[10, 11, 1], [1, 11, 2], [11, 9, 2], [2, 9, 0]]
    assert vertices[0].tolist() == [2.5, 0, 0, 1, 0, 0]
    assert _bits(vertices[1]).tolist() == [0x3FE00000, 0, 0x3EDDB3D7, 0xBF000001, 0x80000000, 0x3F5DB3D7]
    assert _bits(vertices[3, :2]).tolist() == [0xB3EAAC7A, 0xC0200000]  # ring 1 is towards -y


@pytest.mark.parametrize(
    "inner,outer,sides,rings", [(0.3, 1.0, 3, 3), (0.25, 0.9, 7, 12), (0.4, 1.0, 20, 30)]
)
def test_torus_surface_and_winding(inner: float, outer: float, sides: int, rings: int) -> None:
    vertices, faces = shapes.torus_geometry(inner, outer, sides, rings)
    p = vertices[:, :3].astype(np.float64)
    ring_distance = np.hypot(np.hypot(p[:, 0], p[:, 1]) - outer, p[:, 2])
    np.testing.assert_allclose(ring_distance, inner, atol=1e-6)
    centre = p - inner * vertices[:, 3:].astype(np.float64)
    np.testing.assert_allclose(np.hypot(centre[:, 0], centre[:, 1]), outer, atol=1e-6)
    np.testing.assert_allclose(centre[:, 2], 0, atol=1e-6)
    _check_unit_normals(vertices)
    _check_outward(vertices, faces)


# --- invalid arguments -----------------------------------------------------------------------


@pytest.mark.parametrize(
    "build,args",
    [
        (shapes.box_geometry, (-1, 1, 1)),
        (shapes.box_geometry, (1, -0.5, 1)),
        (shapes.box_geometry, (1, 1, -2)),
        (shapes.sphere_geometry, (-0.5, 3, 3)),
        (shapes.sphere_geometry, (1, 1, 3)),
        (shapes.sphere_geometry, (1, 3, 1)),
        (shapes.sphere_geometry, (1, 0, 0)),
        (shapes.cylinder_geometry, (-1, 1, 1, 3, 1)),
        (shapes.cylinder_geometry, (1, -1, 1, 3, 1)),
        (shapes.cylinder_geometry, (1, 1, -1, 3, 1)),
        (shapes.cylinder_geometry, (1, 1, 1, 1, 1)),
        (shapes.cylinder_geometry, (1, 1, 1, 2, 0)),
        (shapes.torus_geometry, (-1, 2, 3, 3)),
        (shapes.torus_geometry, (1, -2, 3, 3)),
        (shapes.torus_geometry, (1, 2, 2, 3)),
        (shapes.torus_geometry, (1, 2, 3, 2)),
        (shapes.sphere_geometry, (1, 3.5, 3)),
    ],
)
def test_invalid_arguments_raise(build: object, args: tuple[float, ...]) -> None:
    with pytest.raises(ValueError):
        build(*args)  # type: ignore[operator]


PROBE_FILE = Path(__file__).parent / "golden" / "d3dx_probe.hr"
D3DX_ORACLE = {name: int(value, 16) for name, value in map(str.split, PROBE_FILE.read_text().splitlines())}
ORACLE_CASES = {
    "sphere_slices_0": (shapes.sphere_geometry, (1, 0, 8)),
    "sphere_slices_1": (shapes.sphere_geometry, (1, 1, 8)),
    "sphere_slices_2": (shapes.sphere_geometry, (1, 2, 8)),
    "sphere_slices_3": (shapes.sphere_geometry, (1, 3, 8)),
    "sphere_stacks_0": (shapes.sphere_geometry, (1, 8, 0)),
    "sphere_stacks_1": (shapes.sphere_geometry, (1, 8, 1)),
    "sphere_stacks_2": (shapes.sphere_geometry, (1, 8, 2)),
    "sphere_radius_negative": (shapes.sphere_geometry, (-1, 8, 8)),
    "sphere_radius_minus_zero": (shapes.sphere_geometry, (-0.0, 8, 8)),
    "sphere_radius_zero": (shapes.sphere_geometry, (0, 8, 8)),
    "sphere_radius_nan": (shapes.sphere_geometry, (np.nan, 8, 8)),
    "sphere_radius_inf": (shapes.sphere_geometry, (np.inf, 8, 8)),
    "cylinder_slices_1": (shapes.cylinder_geometry, (1, 1, 1, 1, 3)),
    "cylinder_slices_2": (shapes.cylinder_geometry, (1, 1, 1, 2, 3)),
    "cylinder_stacks_0": (shapes.cylinder_geometry, (1, 1, 1, 8, 0)),
    "cylinder_stacks_1": (shapes.cylinder_geometry, (1, 1, 1, 8, 1)),
    "cylinder_radius1_negative": (shapes.cylinder_geometry, (-1, 1, 1, 8, 3)),
    "cylinder_radius2_negative": (shapes.cylinder_geometry, (1, -1, 1, 8, 3)),
    "cylinder_length_negative": (shapes.cylinder_geometry, (1, 1, -1, 8, 3)),
    "cylinder_length_zero": (shapes.cylinder_geometry, (1, 1, 0, 8, 3)),
    "torus_sides_2": (shapes.torus_geometry, (0.25, 1, 2, 8)),
    "torus_sides_3": (shapes.torus_geometry, (0.25, 1, 3, 8)),
    "torus_rings_2": (shapes.torus_geometry, (0.25, 1, 8, 2)),
    "torus_rings_3": (shapes.torus_geometry, (0.25, 1, 8, 3)),
    "torus_inner_negative": (shapes.torus_geometry, (-0.25, 1, 8, 8)),
    "torus_outer_negative": (shapes.torus_geometry, (0.25, -1, 8, 8)),
    "box_zero": (shapes.box_geometry, (0, 0, 0)),
    "box_width_negative": (shapes.box_geometry, (-1, 1, 1)),
    "box_height_negative": (shapes.box_geometry, (1, -1, 1)),
    "box_depth_negative": (shapes.box_geometry, (1, 1, -1)),
    "box_width_nan": (shapes.box_geometry, (np.nan, 1, 1)),
}


@pytest.mark.parametrize("check", sorted(ORACLE_CASES))
def test_arguments_rejected_exactly_where_the_oracle_rejects(check: str) -> None:
    """d3dx_probe.hr: D3DX's D3DERR_INVALIDCALL (ValueError here) or D3D_OK for the same arguments: Slices 2
    is accepted for spheres and cylinders, Stacks 1 for cylinders; NaN, inf and -0 pass the ``< 0`` checks."""
    build, args = ORACLE_CASES[check]
    if D3DX_ORACLE[check] == D3D_OK:
        with np.errstate(invalid="ignore", over="ignore"):
            vertices, faces = build(*args)  # type: ignore[operator]
        assert len(vertices) > 0 and len(faces) > 0
    else:
        assert D3DX_ORACLE[check] == D3DERR_INVALIDCALL
        with pytest.raises(ValueError):
            build(*args)  # type: ignore[operator]


def test_a_mesh_beyond_a_buffer_is_refused_before_it_is_built() -> None:
    """0xFFFFFFFF slices of 8 stacks would need 721 GB of vertex buffer: MeshTooLarge at once."""
    with pytest.raises(shapes.MeshTooLarge, match="30064771067 vertices"):
        shapes.sphere_geometry(1.0, 0xFFFFFFFF, 8)
    with pytest.raises(shapes.MeshTooLarge):
        shapes.torus_geometry(1.0, 2.0, 0x10000, 0x10000)
    with pytest.raises(shapes.MeshTooLarge):
        shapes.cylinder_geometry(1.0, 1.0, 1.0, 3, 2**30)


def test_minimum_arguments_accepted() -> None:
    assert shapes.sphere_geometry(0, 2, 2)[0].shape == (4, 6)
    assert shapes.cylinder_geometry(0, 0, 0, 2, 1)[0].shape == (10, 6)
    assert shapes.torus_geometry(0, 0, 3, 3)[0].shape == (9, 6)


# --- the C runtime's sinf/cosf -----------------------------------------------------------------


def test_sinf_cosf_match_the_oracle_runtime() -> None:
    angles = np.array([2.35619497, 0.842866361, -6.9895, 0.5, 1e-5], np.float32)
    sines = [0x3F3504EE, 0x3F3F1E1D, 0xBF262722, 0x3EF57744, 0x3727C5AC]
    cosines = [0xBF3504F9, 0x3F2A52C9, 0x3F42C118, 0x3F60A940, 0x3F800000]
    assert _bits(shapes.crt_sinf(angles)).tolist() == sines  # the oracle's ucrtbase sinf, bit for bit
    assert _bits(shapes.crt_cosf(angles)).tolist() == cosines
    grid = np.linspace(-7, 7, 20001).astype(np.float32)
    exact = np.sin(grid.astype(np.float64))
    ulp = np.spacing(np.abs(exact).astype(np.float32)).astype(np.float64)
    assert np.all(np.abs(shapes.crt_sinf(grid) - exact) <= ulp)


# --- teapot ----------------------------------------------------------------------------------


def test_teapot_counts_and_layout() -> None:
    vertices, faces = shapes.teapot_geometry()
    _check_layout(vertices, faces, 1178, 2256)
    _check_unit_normals(vertices)
    _check_outward(vertices, faces)
    assert np.all(_cross(vertices, faces).any(axis=1))


def test_teapot_bounds() -> None:
    vertices, _ = shapes.teapot_geometry()
    lo, hi = vertices[:, :3].min(axis=0), vertices[:, :3].max(axis=0)
    np.testing.assert_allclose(lo, [-1.5, -0.7875, -1.0], atol=1e-6)
    np.testing.assert_allclose(hi, [1.7148148, 0.7875, 1.0], atol=1e-6)
    assert hi[0] - lo[0] == pytest.approx(3.215, abs=0.01)
    # Mirror-symmetric in z: every vertex has a partner at -z with the mirrored normal.
    rows = vertices.astype(np.float64)
    key = {tuple(np.round(v, 4) + 0.0) for v in rows}
    mirrored = {tuple(np.round(v * [1, 1, -1, 1, 1, -1], 4) + 0.0) for v in rows}
    assert key == mirrored


def test_teapot_is_fresh_copy() -> None:
    a, fa = shapes.teapot_geometry()
    a[:] = 0
    fa[:] = 0
    b, fb = shapes.teapot_geometry()
    assert b.any() and fb.any()
