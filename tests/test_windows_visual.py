"""Windows' results of Wine's d3d9 conformance tests (dlls/d3d9/tests/visual.c), fixed-function parts.

Each test names the visual.c test it transcribes: the same geometry, states, probe pixels and
``color_match`` tolerance, on a 640x480 device as visual.c's create_device makes (D24S8 depth).
visual.c's expectations are what Windows drivers draw; where Wine differs (``todo_wine``) the
expectation here is Windows'. Parts that need what the emulator lacks (texture stages, vertex
declarations, shaders, extra render targets, clip planes, stencil) are listed as pending in
docs/testing.md ("Windows' results from Wine's visual.c"), not transcribed.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Iterator

import numpy as np
import pytest
from windows_visual_helpers import (
    BACKENDS,
    HEIGHT,
    IDENTITY,
    INDEX16,
    WIDTH,
    color,
    color_match,
    device_640x480,
    indices16,
    matrix,
    mismatches,
    pack,
    pixel,
    pixels,
    vector,
)

from d3d9emu import (
    D3D_OK,
    D3D_SDK_VERSION,
    D3DADAPTER_DEFAULT,
    D3DBLEND_DESTALPHA,
    D3DBLEND_INVDESTALPHA,
    D3DBLEND_INVSRCALPHA,
    D3DBLEND_SRCALPHA,
    D3DCLEAR_TARGET,
    D3DCLEAR_ZBUFFER,
    D3DCMP_ALWAYS,
    D3DCMP_EQUAL,
    D3DCMP_GREATER,
    D3DCMP_GREATEREQUAL,
    D3DCMP_LESS,
    D3DCMP_LESSEQUAL,
    D3DCMP_NEVER,
    D3DCMP_NOTEQUAL,
    D3DCREATE_HARDWARE_VERTEXPROCESSING,
    D3DCULL_NONE,
    D3DDEVTYPE_HAL,
    D3DFMT_A8R8G8B8,
    D3DFMT_D24S8,
    D3DFMT_X8R8G8B8,
    D3DFVF_DIFFUSE,
    D3DFVF_NORMAL,
    D3DFVF_SPECULAR,
    D3DFVF_XYZ,
    D3DFVF_XYZRHW,
    D3DFVF_XYZW,
    D3DLIGHT9,
    D3DLIGHT_DIRECTIONAL,
    D3DLIGHT_POINT,
    D3DLIGHT_SPOT,
    D3DLOCK_DISCARD,
    D3DMATERIAL9,
    D3DMCS_COLOR1,
    D3DMCS_COLOR2,
    D3DMCS_MATERIAL,
    D3DPMISCCAPS_CLIPTLVERTS,
    D3DPOOL_DEFAULT,
    D3DPOOL_MANAGED,
    D3DPOOL_SYSTEMMEM,
    D3DPRESENT_PARAMETERS,
    D3DPT_TRIANGLELIST,
    D3DPT_TRIANGLESTRIP,
    D3DRS_ALPHABLENDENABLE,
    D3DRS_ALPHAFUNC,
    D3DRS_ALPHAREF,
    D3DRS_ALPHATESTENABLE,
    D3DRS_AMBIENT,
    D3DRS_AMBIENTMATERIALSOURCE,
    D3DRS_CLIPPING,
    D3DRS_COLORVERTEX,
    D3DRS_CULLMODE,
    D3DRS_DESTBLEND,
    D3DRS_EMISSIVEMATERIALSOURCE,
    D3DRS_FOGENABLE,
    D3DRS_LIGHTING,
    D3DRS_LOCALVIEWER,
    D3DRS_SHADEMODE,
    D3DRS_SPECULARENABLE,
    D3DRS_SRCBLEND,
    D3DRS_STENCILENABLE,
    D3DRS_ZENABLE,
    D3DRS_ZFUNC,
    D3DRS_ZWRITEENABLE,
    D3DSHADE_FLAT,
    D3DSHADE_GOURAUD,
    D3DSHADE_PHONG,
    D3DSWAPEFFECT_DISCARD,
    D3DTS_PROJECTION,
    D3DTS_VIEW,
    D3DTS_WORLD,
    D3DUSAGE_DYNAMIC,
    D3DUSAGE_WRITEONLY,
    D3DVIEWPORT9,
    D3DZB_FALSE,
    D3DZB_TRUE,
    FALSE,
    TRUE,
    Direct3DCreate9,
    IDirect3DDevice9,
)
from d3d9emu.device import EmulatorWarning
from d3d9emu.ffp.constants import normal_matrix

XYZ_DIFFUSE = D3DFVF_XYZ | D3DFVF_DIFFUSE
XYZ_NORMAL_DIFFUSE = D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_DIFFUSE
XYZRHW_DIFFUSE = D3DFVF_XYZRHW | D3DFVF_DIFFUSE
QUAD_INDICES = indices16([0, 1, 2, 2, 3, 0])

# Windows' results that need changes outside this test's area (see docs/testing.md, "Windows' results
# from Wine's visual.c"); strict, so each turns into a failure to remove once the emulator follows Windows.


@pytest.fixture(autouse=True)
def _stored_only_states_are_expected() -> Iterator[None]:
    # visual.c sets D3DRS_CLIPPING and the like, which the emulator stores without rendering them.
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", EmulatorWarning)
        yield


def _identity_transforms(device: IDirect3DDevice9) -> None:
    for state in (D3DTS_WORLD, D3DTS_VIEW, D3DTS_PROJECTION):
        device.SetTransform(state, matrix(IDENTITY))


def _draw_strip(device: IDirect3DDevice9, data: bytes, stride: int, count: int = 2) -> None:
    device.BeginScene()
    device.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, count, data, stride)
    device.EndScene()


# --- lighting_test ---------------------------------------------------------------------------------
def _xyz_diffuse_quad(x0: float, y0: float, x1: float, y1: float, z: float, diffuse: int) -> bytes:
    """A quad in visual.c's order for the indices 0, 1, 2, 2, 3, 0: (x0,y0) (x0,y1) (x1,y1) (x1,y0)."""
    return pack(
        "3fI", [(x0, y0, z, diffuse), (x0, y1, z, diffuse), (x1, y1, z, diffuse), (x1, y0, z, diffuse)]
    )


def _xyz_normal_diffuse(rows: list[tuple[float, ...]]) -> bytes:
    return pack("6fI", rows)


def _lighting_test_device(backend: str) -> IDirect3DDevice9:
    device = device_640x480(backend)
    device.Clear(0, None, D3DCLEAR_TARGET, 0xFFFFFFFF, 0.0, 0)
    _identity_transforms(device)
    device.SetRenderState(D3DRS_CLIPPING, FALSE)
    device.SetRenderState(D3DRS_ZENABLE, FALSE)
    device.SetRenderState(D3DRS_FOGENABLE, FALSE)
    device.SetRenderState(D3DRS_STENCILENABLE, FALSE)
    device.SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE)
    return device


@pytest.mark.parametrize("backend", BACKENDS)
def test_lighting_test_quads_without_lights(backend: str) -> None:
    """visual.c lighting_test, first scene: with no light, lit quads are black whether or not they have
    normals; unlit quads keep their vertex colour. Exact (visual.c compares with ==)."""
    device = _lighting_test_device(backend)
    n = (1.0, 1.0, 1.0)
    unlitnquad = _xyz_normal_diffuse(
        [
            (0.0, -1.0, 0.1, *n, 0xFF0000FF),
            (0.0, 0.0, 0.1, *n, 0xFF0000FF),
            (1.0, 0.0, 0.1, *n, 0xFF0000FF),
            (1.0, -1.0, 0.1, *n, 0xFF0000FF),
        ]
    )
    litnquad = _xyz_normal_diffuse(
        [
            (0.0, 0.0, 0.1, *n, 0xFFFFFF00),
            (0.0, 1.0, 0.1, *n, 0xFFFFFF00),
            (1.0, 1.0, 0.1, *n, 0xFFFFFF00),
            (1.0, 0.0, 0.1, *n, 0xFFFFFF00),
        ]
    )
    device.SetFVF(XYZ_DIFFUSE)
    device.BeginScene()
    for lighting, quad, fvf, stride in (
        (FALSE, _xyz_diffuse_quad(-1.0, -1.0, 0.0, 0.0, 0.1, 0xFFFF0000), XYZ_DIFFUSE, 16),
        (TRUE, _xyz_diffuse_quad(-1.0, 0.0, 0.0, 1.0, 0.1, 0xFF00FF00), XYZ_DIFFUSE, 16),
        (FALSE, unlitnquad, XYZ_NORMAL_DIFFUSE, 28),
        (TRUE, litnquad, XYZ_NORMAL_DIFFUSE, 28),
    ):
        device.SetFVF(fvf)
        device.SetRenderState(D3DRS_LIGHTING, lighting)
        device.DrawIndexedPrimitiveUP(D3DPT_TRIANGLELIST, 0, 4, 2, QUAD_INDICES, INDEX16, quad, stride)
    device.EndScene()
    image = pixels(device)
    assert (
        mismatches(
            image, [(160, 360, 0xFF0000), (160, 120, 0x000000), (480, 360, 0x0000FF), (480, 120, 0x000000)], 0
        )
        == []
    )


_NQUAD = [(-1.0, -1.0, 0.0), (-1.0, 1.0, 0.0), (1.0, 1.0, 0.0), (1.0, -1.0, 0.0)]
_ROTATED = [(-10.0, -11.0, 11.0), (-10.0, -9.0, 11.0), (-10.0, -9.0, 9.0), (-10.0, -11.0, 9.0)]
_TRANSLATED = [(-11.0, -11.0, -10.0), (-11.0, -9.0, -10.0), (-9.0, -9.0, -10.0), (-9.0, -11.0, -10.0)]
LIGHTING_TEST_WORLDS = {
    # name: (world matrix rows, positions, normal, expected colour at (320, 240))
    "identity": (IDENTITY, _NQUAD, (0.0, 0.0, -1.0), 0x0000FF),
    "singular": (
        ((1, 0, 1, 0), (0, 1, 0, 0), (1, 0, 1, 0), (0, 0, 0.5, 1)),
        _NQUAD,
        (0.0, 0.0, -1.0),
        0x0000FF,
    ),
    "transformation": (
        ((0, 0, 1, 0), (0, 1, 0, 0), (-1, 0, 0, 0), (10, 10, 10, 1)),
        _ROTATED,
        (-1.0, 0.0, 0.0),
        0x0000FF,
    ),
    "non_affine": (
        ((1, 0, 0, 0), (0, 1, 0, 0), (0, 0, 1, -1), (10, 10, 10, 0)),
        _TRANSLATED,
        (0.0, 0.0, -1.0),
        0x000000,
    ),
}


@pytest.mark.parametrize("case", sorted(LIGHTING_TEST_WORLDS))
@pytest.mark.parametrize("backend", BACKENDS)
def test_lighting_test_default_light_under_world_matrices(backend: str, case: str) -> None:
    """visual.c lighting_test, "Lit quad with light / singular world matrix / transformation matrix /
    non-affine matrix": light 0 enabled without SetLight (the default white directional light along
    +z) lights a blue quad facing -z; a non-affine world matrix draws black. Exact."""
    world, positions, normal, expected = LIGHTING_TEST_WORLDS[case]
    device = _lighting_test_device(backend)
    device.SetFVF(XYZ_NORMAL_DIFFUSE)
    device.SetRenderState(D3DRS_LIGHTING, TRUE)
    device.LightEnable(0, TRUE)
    device.SetTransform(D3DTS_WORLD, matrix(world))
    device.Clear(0, None, D3DCLEAR_TARGET, 0xFFFFFFFF, 0.0, 0)
    quad = _xyz_normal_diffuse([(*p, *normal, 0xFF0000FF) for p in positions])
    device.BeginScene()
    device.DrawIndexedPrimitiveUP(D3DPT_TRIANGLELIST, 0, 4, 2, QUAD_INDICES, INDEX16, quad, 28)
    device.EndScene()
    assert pixel(pixels(device), 320, 240) == expected


def test_non_affine_world_view_transforms_normals_by_the_4x4_inverse_transpose() -> None:
    """The rule behind lighting_test's non-affine case: normals go through the upper 3x3 of the whole
    4x4's inverse-transpose (its normal (0, 0, -1) becomes 0, so the quad is black); an affine matrix
    keeps the 3x3 inverse-transpose and a singular one is used un-inverted. rtol 1e-12."""
    non_affine = np.array(LIGHTING_TEST_WORLDS["non_affine"][0], dtype=np.float64)
    assert np.allclose(np.array([0.0, 0.0, -1.0]) @ normal_matrix(non_affine), 0.0, rtol=0.0, atol=1e-15)
    affine = np.array(LIGHTING_TEST_WORLDS["transformation"][0], dtype=np.float64)
    assert np.allclose(normal_matrix(affine), np.linalg.inv(affine[:3, :3]).T, rtol=1e-12, atol=0.0)
    singular = np.array([[1, 0, 1, 0], [0, 1, 0, 0], [1, 0, 1, 0], [0, 0, 0.5, 0]], dtype=np.float64)
    assert np.array_equal(normal_matrix(singular), singular[:3, :3])


# --- test_specular_lighting --------------------------------------------------------------------------
def _light(
    kind: int,
    position: tuple[float, float, float] = (0.0, 0.0, 0.0),
    direction: tuple[float, float, float] = (0.0, 0.0, 0.0),
    range_: float = 0.0,
    falloff: float = 0.0,
    attenuation2: float = 0.0,
    theta: float = 0.0,
    phi: float = 0.0,
) -> D3DLIGHT9:
    return D3DLIGHT9(
        Type=kind,
        Specular=color(1.0, 1.0, 1.0, 0.0),
        Position=vector(*position),
        Direction=vector(*direction),
        Range=range_,
        Falloff=falloff,
        Attenuation2=attenuation2,
        Theta=theta,
        Phi=phi,
    )


SPECULAR_LIGHTS = {
    "directional": lambda: _light(D3DLIGHT_DIRECTIONAL, direction=(0.0, 0.0, 1.0)),
    "point": lambda: _light(D3DLIGHT_POINT, range_=100.0, attenuation2=1.0),
    "spot": lambda: _light(
        D3DLIGHT_SPOT,
        direction=(0.0, 0.0, 1.0),
        range_=100.0,
        falloff=1.0,
        attenuation2=1.0,
        theta=math.pi / 12.0,
        phi=math.pi / 3.0,
    ),
    # The range makes a Manhattan distance metric fail where the Euclidean one passes.
    "point_range": lambda: _light(D3DLIGHT_POINT, range_=1.2, attenuation2=1.0),
    "point_side": lambda: _light(D3DLIGHT_POINT, position=(-1.1, 0.0, 1.1), range_=100.0, attenuation2=1.0),
}
_PROBES = [(x, y) for y in (120, 240, 360) for x in (160, 320, 480)]


def _nine(corner: int, edge: int, centre: int = 0xFFFFFF) -> list[int]:
    """The 3x3 probes of a pattern symmetric about the centre: corners, edge midpoints, centre."""
    return [corner, edge, corner, edge, centre, edge, corner, edge, corner]


SPECULAR_CASES = {
    # name: (light, local viewer, power, expected colours at _PROBES)
    "directional": ("directional", FALSE, 30.0, _nine(0xFFFFFF, 0xFFFFFF)),
    "directional_local": ("directional", TRUE, 30.0, _nine(0x3C3C3C, 0x717171)),
    "point": ("point", FALSE, 30.0, _nine(0x282828, 0x5A5A5A)),
    "point_local": ("point", TRUE, 30.0, _nine(0x000000, 0x070707)),
    "spot": ("spot", FALSE, 30.0, _nine(0x000000, 0x141414)),
    "spot_local": ("spot", TRUE, 30.0, _nine(0x000000, 0x020202)),
    "point_range": ("point_range", FALSE, 30.0, _nine(0x000000, 0x5A5A5A)),
    "point_side": ("point_side", TRUE, 0.0, _nine(0x000000, 0x000000, 0x000000)),
    "directional_0": ("directional", FALSE, 0.0, _nine(0xFFFFFF, 0xFFFFFF)),
    "directional_local_0": ("directional", TRUE, 0.0, _nine(0xFFFFFF, 0xFFFFFF)),
    "point_0": ("point", FALSE, 0.0, _nine(0xAAAAAA, 0xCCCCCC)),
    "point_local_0": ("point", TRUE, 0.0, _nine(0xAAAAAA, 0xCCCCCC)),
    "spot_0": ("spot", FALSE, 0.0, _nine(0x000000, 0x2E2E2E)),
    "spot_local_0": ("spot", TRUE, 0.0, _nine(0x000000, 0x2E2E2E)),
    "point_range_0": ("point_range", FALSE, 0.0, _nine(0x000000, 0xCCCCCC)),
}


def _specular_grid(side: int = 5) -> tuple[bytes, bytes]:
    """visual.c's 5x5 grid at z = 1 with normals (0, 0, -1) and its index list."""
    rows = []
    for y in range(side):
        for x in range(side):
            rows.append((x * 2.0 / (side - 1) - 1.0, y * 2.0 / (side - 1) - 1.0, 1.0, 0.0, 0.0, -1.0))
    indices = []
    for y in range(side - 1):
        for x in range(side - 1):
            i = y * side + x
            indices += [i + 1, i, i + side, i + 1, i + side, i + side + 1]
    return pack("6f", rows), indices16(indices)


@pytest.mark.parametrize("case", list(SPECULAR_CASES))
@pytest.mark.parametrize("backend", BACKENDS)
def test_specular_lighting(backend: str, case: str) -> None:
    """visual.c test_specular_lighting: specular only (material specular white, no diffuse or ambient)
    from one light over a 5x5 vertex grid, nine probes, color_match tolerance 1."""
    light_name, local_viewer, power, expected = SPECULAR_CASES[case]
    device = device_640x480(backend)
    _identity_transforms(device)
    device.SetRenderState(D3DRS_CLIPPING, FALSE)
    device.SetRenderState(D3DRS_ZENABLE, FALSE)
    device.SetRenderState(D3DRS_FOGENABLE, FALSE)
    device.SetFVF(D3DFVF_XYZ | D3DFVF_NORMAL)
    device.LightEnable(0, TRUE)
    device.SetRenderState(D3DRS_SPECULARENABLE, TRUE)
    device.SetLight(0, SPECULAR_LIGHTS[light_name]())
    device.SetRenderState(D3DRS_LOCALVIEWER, local_viewer)
    device.SetMaterial(D3DMATERIAL9(Specular=color(1.0, 1.0, 1.0, 1.0), Power=power))
    device.Clear(0, None, D3DCLEAR_TARGET, 0xFF00FF00, 0.0, 0)
    vertices, indices = _specular_grid()
    device.BeginScene()
    device.DrawIndexedPrimitiveUP(
        D3DPT_TRIANGLELIST, 0, 25, len(indices) // 6, indices, INDEX16, vertices, 24
    )
    device.EndScene()
    probes = [(x, y, want) for (x, y), want in zip(_PROBES, expected, strict=True)]
    assert mismatches(pixels(device), probes, 1) == []


# --- test_color_vertex -------------------------------------------------------------------------------
COLOR_VERTEX_CASES = [
    # (FVF beyond D3DFVF_XYZ, COLORVERTEX, ambient source, emissive source, expected at (320, 240))
    (D3DFVF_DIFFUSE | D3DFVF_SPECULAR, FALSE, D3DMCS_COLOR1, D3DMCS_COLOR2, 0x0000C0),
    (D3DFVF_DIFFUSE | D3DFVF_SPECULAR, TRUE, D3DMCS_COLOR1, D3DMCS_COLOR2, 0xFFFF00),
    (D3DFVF_DIFFUSE | D3DFVF_SPECULAR, TRUE, D3DMCS_MATERIAL, D3DMCS_COLOR2, 0x00FF80),
    (D3DFVF_DIFFUSE | D3DFVF_SPECULAR, TRUE, D3DMCS_COLOR1, D3DMCS_MATERIAL, 0xFF0040),
    (D3DFVF_DIFFUSE | D3DFVF_SPECULAR, TRUE, D3DMCS_COLOR1, D3DMCS_COLOR1, 0xFF0000),
    (D3DFVF_DIFFUSE | D3DFVF_SPECULAR, TRUE, D3DMCS_COLOR2, D3DMCS_COLOR2, 0x00FF00),
    (D3DFVF_SPECULAR, TRUE, D3DMCS_COLOR1, D3DMCS_COLOR2, 0xFF0080),
    (D3DFVF_SPECULAR, TRUE, D3DMCS_COLOR1, D3DMCS_MATERIAL, 0x0000C0),
    (D3DFVF_SPECULAR, TRUE, D3DMCS_MATERIAL, D3DMCS_COLOR2, 0xFF0080),
    (D3DFVF_DIFFUSE, TRUE, D3DMCS_COLOR1, D3DMCS_COLOR2, 0xFF0040),
    (D3DFVF_DIFFUSE, TRUE, D3DMCS_COLOR1, D3DMCS_MATERIAL, 0xFF0040),
    (D3DFVF_DIFFUSE, TRUE, D3DMCS_COLOR2, D3DMCS_MATERIAL, 0x0000C0),
    (0, TRUE, D3DMCS_COLOR1, D3DMCS_COLOR2, 0x0000C0),
]


@pytest.mark.parametrize("case", range(len(COLOR_VERTEX_CASES)))
@pytest.mark.parametrize("backend", BACKENDS)
def test_color_vertex(backend: str, case: int) -> None:
    """visual.c test_color_vertex (its FVF cases): D3DRS_AMBIENT white, material ambient blue 0.5 and
    emissive blue 0.25, ambient and emissive taken from colour 1, colour 2 or the material; a source
    the FVF lacks falls back to the material. The vertices are always {position, red, green} with a
    20-byte stride, so with D3DFVF_SPECULAR alone the red DWORD is the specular colour. Tolerance 1."""
    fvf, color_vertex, ambient, emissive, expected = COLOR_VERTEX_CASES[case]
    device = device_640x480(backend)
    device.SetRenderState(D3DRS_LIGHTING, TRUE)
    device.SetRenderState(D3DRS_AMBIENT, 0xFFFFFFFF)
    device.SetMaterial(D3DMATERIAL9(Ambient=color(0.0, 0.0, 0.5, 0.0), Emissive=color(0.0, 0.0, 0.25, 0.0)))
    device.SetRenderState(D3DRS_COLORVERTEX, color_vertex)
    device.SetRenderState(D3DRS_AMBIENTMATERIALSOURCE, ambient)
    device.SetRenderState(D3DRS_EMISSIVEMATERIALSOURCE, emissive)
    device.SetFVF(D3DFVF_XYZ | fvf)
    device.Clear(0, None, D3DCLEAR_TARGET, 0x77777777, 0.0, 0)
    quad = pack(
        "3fII", [(x, y, 0.0, 0xFFFF0000, 0xFF00FF00) for x, y in ((-1, -1), (-1, 1), (1, -1), (1, 1))]
    )
    _draw_strip(device, quad, 20)
    assert color_match(got := pixel(pixels(device), 320, 240), expected, 1), f"0x{got:06x}"


# --- test_default_diffuse ----------------------------------------------------------------------------
@pytest.mark.parametrize(
    ("fvf", "expected"), [(XYZ_DIFFUSE, 0x0000FF), (D3DFVF_XYZ, 0xFFFFFF)], ids=["with_diffuse", "no_diffuse"]
)
@pytest.mark.parametrize("backend", BACKENDS)
def test_default_diffuse(backend: str, fvf: int, expected: int) -> None:
    """visual.c test_default_diffuse, fixed-function vertex processing with stage 0 selecting the diffuse
    colour: a vertex without a diffuse colour is opaque white. visual.c's vertex declarations
    (position + colour 0, position only) are written here as the equal FVFs; the emulator's pixel stage
    outputs the diffuse colour, as stage 0 SELECTARG1(D3DTA_DIFFUSE or D3DTA_CURRENT) does. Exact."""
    device = device_640x480(backend)
    device.SetRenderState(D3DRS_ZENABLE, FALSE)
    device.SetRenderState(D3DRS_LIGHTING, FALSE)
    quad = pack("3fI", [(x, y, 0.1, 0xFF0000FF) for x, y in ((-1, -1), (-1, 1), (1, -1), (1, 1))])
    buffer = device.CreateVertexBuffer(len(quad), D3DUSAGE_DYNAMIC | D3DUSAGE_WRITEONLY, 0, D3DPOOL_DEFAULT)
    buffer.Lock(0, 0, D3DLOCK_DISCARD).view(np.uint8)[:] = np.frombuffer(quad, np.uint8)
    buffer.Unlock()
    device.SetStreamSource(0, buffer, 0, 16)
    device.SetFVF(fvf)
    device.Clear(0, None, D3DCLEAR_TARGET, 0xFFFF0000, 0.0, 0)
    device.BeginScene()
    device.DrawPrimitive(D3DPT_TRIANGLESTRIP, 0, 2)
    device.EndScene()
    assert pixel(pixels(device), 320, 240) == expected


# --- test_ffp_w --------------------------------------------------------------------------------------
@pytest.mark.parametrize("backend", BACKENDS)
def test_ffp_w(backend: str) -> None:
    """visual.c test_ffp_w (the FVF case): D3DFVF_XYZW vertices with w = 0.5 are drawn as if w were 1,
    so the quad spans x in [-0.5, 0.5] (pixels 160..480), and a world translation by one unit moves it
    by one unit, not two. Exact."""
    device = device_640x480(backend)
    device.SetRenderState(D3DRS_LIGHTING, FALSE)
    device.SetFVF(D3DFVF_XYZW | D3DFVF_DIFFUSE)
    quad = pack(
        "4fI", [(x, y, 0.5, 0.5, 0xFF0000FF) for x, y in ((-0.5, -0.5), (-0.5, 0.5), (0.5, -0.5), (0.5, 0.5))]
    )
    results = []
    for translate_x, probes in (
        (0.0, ((161, 0x0000FF), (159, 0xFF0000))),
        (1.0, ((481, 0x0000FF), (479, 0xFF0000))),
    ):
        world = [list(row) for row in IDENTITY]
        world[3][0] = translate_x
        device.SetTransform(D3DTS_WORLD, matrix(world))
        device.BeginScene()
        device.Clear(0, None, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xFFFF0000, 1.0, 0)
        device.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, quad, 20)
        device.EndScene()
        image = pixels(device)
        results += mismatches(image, [(x, 240, want) for x, want in probes], 0)
    assert results == []


# --- test_sysmem_draw ------------------------------------------------------------------------------
@pytest.mark.parametrize("backend", BACKENDS)
def test_sysmem_draw_interpolated_colour(backend: str) -> None:
    """visual.c test_sysmem_draw, first draw: a D3DPOOL_SYSTEMMEM vertex buffer, a strip with red, green,
    blue and white corners; the centre lies on the edge green-blue the two triangles share: 0x007f7f,
    tolerance 1."""
    device = device_640x480(backend)
    device.SetRenderState(D3DRS_LIGHTING, FALSE)
    quad = pack(
        "3fI",
        [
            (-0.5, -0.5, 0.0, 0xFFFF0000),
            (-0.5, 0.5, 0.0, 0xFF00FF00),
            (0.5, -0.5, 0.0, 0xFF0000FF),
            (0.5, 0.5, 0.0, 0xFFFFFFFF),
        ],
    )
    buffer = device.CreateVertexBuffer(len(quad), 0, 0, D3DPOOL_SYSTEMMEM)
    buffer.Lock(0, len(quad), 0).view(np.uint8)[:] = np.frombuffer(quad, np.uint8)
    buffer.Unlock()
    device.Clear(0, None, D3DCLEAR_TARGET, 0x77777777, 0.0, 0)
    device.SetFVF(XYZ_DIFFUSE)
    device.SetStreamSource(0, buffer, 0, 16)
    device.BeginScene()
    device.DrawPrimitive(D3DPT_TRIANGLESTRIP, 0, 2)
    device.EndScene()
    assert color_match(got := pixel(pixels(device), 320, 240), 0x007F7F, 1), f"0x{got:06x}"


# --- test_viewport -----------------------------------------------------------------------------------
def _check_rect(image: np.ndarray, rect: tuple[int, int, int, int]) -> list[str]:
    """visual.c check_rect: just inside each corner of ``rect`` (left, top, right, bottom; inclusive) is
    the white quad, just outside is the black clear; a rect of negative coordinates means all black."""
    if all(v < 0 for v in rect):
        black = np.all(image == 0, axis=2)
        return [] if black.all() else [f"{np.count_nonzero(~black)} pixels not black"]
    left, top, right, bottom = rect
    problems = []
    for xs in ((left - 1, left + 1), (right + 1, right - 1)):
        for ys in ((top - 1, top + 1), (bottom + 1, bottom - 1)):
            for x_side in (0, 1):
                for y_side in (0, 1):
                    x, y = xs[x_side], ys[y_side]
                    if not (0 <= x < WIDTH and 0 <= y < HEIGHT):
                        continue
                    want = 0xFFFFFF if x_side == 1 and y_side == 1 else 0x000000
                    if pixel(image, x, y) != want:
                        problems.append(f"({x}, {y}): got 0x{pixel(image, x, y):06x}, expected 0x{want:06x}")
    return problems


VIEWPORT_CASES = {
    # name: ((X, Y, Width, Height, MinZ, MaxZ), expected depth of the z = 1 quad, expected rect)
    "0_0_640_480": ((0, 0, 640, 480, 0.0, 0.0), 0.001, (0, 120, 479, 359)),
    "0_0_640_480_minz_half": ((0, 0, 640, 480, 0.5, 0.0), 0.501, (0, 120, 479, 359)),
    "0_0_320_240": ((0, 0, 320, 240, 0.0, 0.0), 0.001, (0, 60, 239, 179)),
    "0_0_1280_960": ((0, 0, 1280, 960, 0.0, 0.0), 0.001, (0, 240, 639, 479)),
    "0_0_2000_1600": ((0, 0, 2000, 1600, 0.0, 0.0), 0.001, (0, 400, 639, 479)),
    "100_100_640_480": ((100, 100, 640, 480, 0.0, 0.0), 0.001, (100, 220, 579, 459)),
    "0_0_8192_8192": ((0, 0, 8192, 8192, 0.0, 0.0), 0.001, (-10, -10, -10, -10)),
}


@pytest.mark.parametrize("case", list(VIEWPORT_CASES))
@pytest.mark.parametrize("backend", BACKENDS)
def test_viewport(backend: str, case: str) -> None:
    """visual.c test_viewport: a white quad x in [-1.5, 0.5], y in [-0.5, 0.5] at z = 1 under viewports
    of every size (larger than the target and offset ones included); its corners land where Windows puts
    them, and its depth is MinZ + 0.001 when MaxZ <= MinZ (the quad passes GREATER against the expected
    depth - 0.0001 and LESS against + 0.0001). Exact colours."""
    (x, y, w, h, min_z, max_z), depth, rect = VIEWPORT_CASES[case]
    device = device_640x480(backend)
    device.SetRenderState(D3DRS_LIGHTING, FALSE)
    device.SetRenderState(D3DRS_ZENABLE, TRUE)
    device.SetFVF(D3DFVF_XYZ)
    quad = pack("3f", [(-1.5, -0.5, 1.0), (-1.5, 0.5, 1.0), (0.5, -0.5, 1.0), (0.5, 0.5, 1.0)])
    viewport = D3DVIEWPORT9(X=x, Y=y, Width=w, Height=h, MinZ=min_z, MaxZ=max_z)
    problems = []
    for clear_z, func in ((depth - 0.0001, D3DCMP_GREATER), (depth + 0.0001, D3DCMP_LESS)):
        device.Clear(0, None, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xFF000000, clear_z, 0)
        assert device.SetViewport(viewport) == D3D_OK
        device.SetRenderState(D3DRS_ZFUNC, func)
        _draw_strip(device, quad, 12)
        problems += [f"ZFUNC {func}: {p}" for p in _check_rect(pixels(device), rect)]
    assert problems == []


# --- zenable_test ------------------------------------------------------------------------------------
ZENABLE_PROBES = [(80 * (2 * j + 1), 60 * (2 * i + 1)) for i in range(4) for j in range(4)]


@pytest.mark.parametrize("setup", ["no_depth_buffer", "zenable_false"])
@pytest.mark.parametrize("backend", BACKENDS)
def test_zenable_test(backend: str, setup: str) -> None:
    """visual.c zenable_test (fixed-function part): a pretransformed quad whose z runs from -0.5 to 1.5
    is drawn whole, not z-clipped, when there is no depth test: D3DRS_ZENABLE TRUE without a depth
    buffer (visual.c unsets the depth stencil surface), or D3DRS_ZENABLE FALSE. 16 probes, tolerance 1."""
    device = device_640x480(backend, depth=setup == "zenable_false")
    if setup == "no_depth_buffer":
        device.SetRenderState(D3DRS_ZENABLE, D3DZB_TRUE)
    else:
        device.SetRenderState(D3DRS_ZENABLE, D3DZB_FALSE)
        device.Clear(0, None, D3DCLEAR_ZBUFFER, 0x00000000, 0.0, 0)
    device.SetFVF(XYZRHW_DIFFUSE)
    device.Clear(0, None, D3DCLEAR_TARGET, 0xFFFF0000, 0.0, 0)
    tquad = pack(
        "4fI",
        [
            (0.0, 480.0, -0.5, 1.0, 0xFF00FF00),
            (0.0, 0.0, -0.5, 1.0, 0xFF00FF00),
            (640.0, 480.0, 1.5, 1.0, 0xFF00FF00),
            (640.0, 0.0, 1.5, 1.0, 0xFF00FF00),
        ],
    )
    _draw_strip(device, tquad, 20)
    assert mismatches(pixels(device), [(x, y, 0x00FF00) for x, y in ZENABLE_PROBES], 1) == []


# --- z_range_test ------------------------------------------------------------------------------------
@pytest.mark.parametrize("backend", BACKENDS)
def test_z_range_test(backend: str) -> None:
    """visual.c z_range_test (fixed-function part): quads whose z runs from 1.1 to -1.1 across the
    target, clipped outside 0 <= z <= 1, tested GREATER / LESS against a depth cleared to 0.75 with z
    writes off; untransformed ones (top half) always clipped, pretransformed ones (bottom half) clipped
    when the device reports D3DPMISCCAPS_CLIPTLVERTS. Tolerance 0."""
    device = device_640x480(backend)
    clips_tl = bool(device.GetDeviceCaps().PrimitiveMiscCaps & D3DPMISCCAPS_CLIPTLVERTS)
    device.Clear(0, None, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xFFFFFFFF, 0.75, 0)
    device.Present(None, None, None, None)
    device.Clear(0, None, D3DCLEAR_TARGET, 0xFFFFFFFF, 0.0, 0)
    device.SetRenderState(D3DRS_LIGHTING, FALSE)
    device.SetRenderState(D3DRS_CLIPPING, TRUE)
    device.SetRenderState(D3DRS_ZENABLE, D3DZB_TRUE)
    device.SetRenderState(D3DRS_ZWRITEENABLE, FALSE)
    device.SetRenderState(D3DRS_ZFUNC, D3DCMP_GREATER)
    device.SetFVF(XYZ_DIFFUSE)

    def quad(c: int) -> bytes:
        return pack(
            "3fI", [(-1.0, 0.0, 1.1, c), (-1.0, 1.0, 1.1, c), (1.0, 0.0, -1.1, c), (1.0, 1.0, -1.1, c)]
        )

    def tquad(c: int) -> bytes:
        return pack(
            "4fI",
            [
                (640.0, 240.0, -1.1, 1.0, c),
                (640.0, 480.0, -1.1, 1.0, c),
                (0.0, 240.0, 1.1, 1.0, c),
                (0.0, 480.0, 1.1, 1.0, c),
            ],
        )

    device.BeginScene()
    device.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, quad(0xFFFF0000), 16)
    device.SetRenderState(D3DRS_ZFUNC, D3DCMP_LESS)
    device.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, quad(0xFF0000FF), 16)
    device.SetFVF(XYZRHW_DIFFUSE)
    device.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, tquad(0xFF00FF00), 20)
    device.SetRenderState(D3DRS_ZFUNC, D3DCMP_GREATER)
    device.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, tquad(0xFFFFFF00), 20)
    device.EndScene()
    expected = [
        (28, 238, 0xFFFFFF),
        (28, 241, 0xFFFFFF if clips_tl else 0xFFFF00),  # z > 1
        (31, 238, 0xFF0000),
        (31, 241, 0xFFFF00),
        (100, 238, 0xFF0000),
        (100, 241, 0xFFFF00),  # > 0.75
        (104, 238, 0x0000FF),
        (104, 241, 0x00FF00),
        (318, 238, 0x0000FF),
        (318, 241, 0x00FF00),  # < 0.75
        (321, 238, 0xFFFFFF),
        (321, 241, 0xFFFFFF if clips_tl else 0x00FF00),  # z < 0
    ]
    assert mismatches(pixels(device), expected, 0) == []


# --- zwriteenable_test -------------------------------------------------------------------------------
@pytest.mark.parametrize("backend", BACKENDS)
def test_zwriteenable_test(backend: str) -> None:
    """visual.c zwriteenable_test: with D3DRS_ZENABLE FALSE and D3DRS_ZWRITEENABLE TRUE a draw writes no
    depth, so a later z = 0.9 quad passes LESSEQUAL against the cleared 1.0: green, tolerance 1."""
    device = device_640x480(backend)
    device.Clear(0, None, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0x000000FF, 1.0, 0)
    device.SetFVF(XYZ_DIFFUSE)
    device.SetRenderState(D3DRS_ZENABLE, D3DZB_FALSE)
    device.SetRenderState(D3DRS_ZWRITEENABLE, TRUE)
    device.SetRenderState(D3DRS_ZFUNC, D3DCMP_LESSEQUAL)
    device.SetRenderState(D3DRS_LIGHTING, FALSE)
    corners = ((-1, -1), (-1, 1), (1, -1), (1, 1))
    device.BeginScene()
    device.DrawPrimitiveUP(
        D3DPT_TRIANGLESTRIP, 2, pack("3fI", [(x, y, 0.1, 0x00FF0000) for x, y in corners]), 16
    )
    device.SetRenderState(D3DRS_ZENABLE, D3DZB_TRUE)
    device.DrawPrimitiveUP(
        D3DPT_TRIANGLESTRIP, 2, pack("3fI", [(x, y, 0.9, 0x0000FF00) for x, y in corners]), 16
    )
    device.EndScene()
    assert color_match(got := pixel(pixels(device), 320, 240), 0x00FF00, 1), f"0x{got:06x}"


# --- alphatest_test ----------------------------------------------------------------------------------
PASSED, FAILED = 0x00FF00, 0xFF0000
ALPHATEST_CASES = {
    # func: (alpha 0x80 < ref 0x90, == ref 0x80, > ref 0x70)
    D3DCMP_NEVER: (FAILED, FAILED, FAILED),
    D3DCMP_LESS: (PASSED, FAILED, FAILED),
    D3DCMP_EQUAL: (FAILED, PASSED, FAILED),
    D3DCMP_LESSEQUAL: (PASSED, PASSED, FAILED),
    D3DCMP_GREATER: (FAILED, FAILED, PASSED),
    D3DCMP_NOTEQUAL: (PASSED, FAILED, PASSED),
    D3DCMP_GREATEREQUAL: (FAILED, PASSED, PASSED),
    D3DCMP_ALWAYS: (PASSED, PASSED, PASSED),
}


@pytest.mark.parametrize("func", list(ALPHATEST_CASES))
@pytest.mark.parametrize("backend", BACKENDS)
def test_alphatest_test(backend: str, func: int) -> None:
    """visual.c alphatest_test (fixed-function part): a green quad of alpha 0x80 against D3DRS_ALPHAREF
    0x90, 0x80, 0x70 and 0xff70 (only the low byte counts: as 0x70), every D3DRS_ALPHAFUNC. Tolerance 1."""
    less, equal, greater = ALPHATEST_CASES[func]
    device = device_640x480(backend)
    device.Clear(0, None, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xFF0000FF, 1.0, 0)
    device.SetRenderState(D3DRS_LIGHTING, FALSE)
    device.SetRenderState(D3DRS_ALPHATESTENABLE, TRUE)
    device.SetFVF(XYZ_DIFFUSE)
    device.SetRenderState(D3DRS_ALPHAFUNC, func)
    quad = pack("3fI", [(x, y, 0.1, 0x8000FF00) for x, y in ((-1, -1), (-1, 1), (1, -1), (1, 1))])
    problems = []
    for ref, want in ((0x90, less), (0x80, equal), (0x70, greater), (0xFF70, greater)):
        device.Clear(0, None, D3DCLEAR_TARGET, FAILED, 0.0, 0)
        device.SetRenderState(D3DRS_ALPHAREF, ref)
        assert device.GetRenderState(D3DRS_ALPHAREF) == ref
        _draw_strip(device, quad, 16)
        got = pixel(pixels(device), 320, 240)
        if not color_match(got, want, 1):
            problems.append(f"ALPHAREF 0x{ref:x}: got 0x{got:06x}, expected 0x{want:06x}")
    assert problems == []


# --- depth_clamp_test --------------------------------------------------------------------------------
def _hardware_vp_device(backend: str) -> IDirect3DDevice9:
    """visual.c's create_device exactly: hardware vertex processing (D3DRS_CLIPPING then has no effect)."""
    pp = D3DPRESENT_PARAMETERS(
        Windowed=TRUE,
        SwapEffect=D3DSWAPEFFECT_DISCARD,
        BackBufferWidth=WIDTH,
        BackBufferHeight=HEIGHT,
        BackBufferFormat=D3DFMT_X8R8G8B8,
        EnableAutoDepthStencil=TRUE,
        AutoDepthStencilFormat=D3DFMT_D24S8,
    )
    return Direct3DCreate9(D3D_SDK_VERSION).CreateDevice(
        D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, None, D3DCREATE_HARDWARE_VERTEXPROCESSING, pp, backend=backend
    )


@pytest.mark.parametrize("backend", BACKENDS)
def test_depth_clamp_test(backend: str) -> None:
    """visual.c depth_clamp_test: with hardware vertex processing D3DRS_CLIPPING is ignored, untransformed
    vertices beyond z = 1 are always clipped, pretransformed ones clipped when the device reports
    D3DPMISCCAPS_CLIPTLVERTS and clamped to the far plane otherwise; the viewport's MaxZ does not
    matter. Tolerance 1."""
    device = _hardware_vp_device(backend)
    clips_tl = bool(device.GetDeviceCaps().PrimitiveMiscCaps & D3DPMISCCAPS_CLIPTLVERTS)
    viewport = D3DVIEWPORT9(X=0, Y=0, Width=640, Height=480, MinZ=0.0, MaxZ=7.5)
    if device.SetViewport(viewport) != D3D_OK:  # Windows 7 rejects MaxZ > 1, Windows XP allows it
        viewport.MaxZ = 1.0
        device.SetViewport(viewport)
    device.Clear(0, None, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xFF00FF00, 1.0, 0)
    device.SetRenderState(D3DRS_CLIPPING, FALSE)
    device.SetRenderState(D3DRS_LIGHTING, FALSE)
    device.SetRenderState(D3DRS_ZWRITEENABLE, TRUE)
    device.SetRenderState(D3DRS_ZFUNC, D3DCMP_LESSEQUAL)

    def tquad(x0: float, y0: float, x1: float, y1: float, z: float, c: int) -> bytes:
        return pack(
            "4fI", [(x0, y0, z, 1.0, c), (x1, y0, z, 1.0, c), (x0, y1, z, 1.0, c), (x1, y1, z, 1.0, c)]
        )

    def quad(x0: float, y0: float, x1: float, y1: float, c: int) -> bytes:
        return pack("3fI", [(x0, y0, 10.0, c), (x1, y0, 10.0, c), (x0, y1, 10.0, c), (x1, y1, 10.0, c)])

    device.BeginScene()
    device.SetFVF(XYZRHW_DIFFUSE)
    device.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, tquad(0, 0, 640, 480, 5.0, 0xFF002B7F), 20)
    device.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, tquad(0, 300, 640, 360, 10.0, 0xFFF9E814), 20)
    device.SetRenderState(D3DRS_CLIPPING, TRUE)
    device.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, tquad(112, 108, 208, 204, 5.0, 0xFFFFFFFF), 20)
    device.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, tquad(42, 41, 112, 108, 10.0, 0xFFFFFFFF), 20)
    device.SetRenderState(D3DRS_CLIPPING, FALSE)
    device.SetFVF(XYZ_DIFFUSE)
    device.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, quad(-0.5, 0.5, 0.5, -0.5, 0xFF14F914), 16)
    device.SetRenderState(D3DRS_CLIPPING, TRUE)
    device.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, quad(-1.0, 0.5, 1.0, 0.25, 0xFFF91414), 16)
    device.EndScene()
    if clips_tl:
        expected = [(75, 75, 0x00FF00), (150, 150, 0x00FF00), (320, 240, 0x00FF00), (320, 330, 0x00FF00)]
    else:
        expected = [(75, 75, 0xFFFFFF), (150, 150, 0xFFFFFF), (320, 240, 0x002B7F), (320, 330, 0xF9E814)]
    assert mismatches(pixels(device), expected, 1) == []


# --- test_filling_convention -------------------------------------------------------------------------
LEFT, TOP, RIGHT, BOTTOM, CLEAR = 0xFF0000, 0x00FF00, 0x000000, 0xFFFF00, 0x0000FF
_LETTER = {"L": LEFT, "T": TOP, "R": RIGHT, "B": BOTTOM, " ": CLEAR}
# The eps of d3d10-class GPUs, which visual.c demands where it finds one (1/64 on older ones).
EPS = 1.0 / 512.0


def _tris(
    points: list[tuple[float, float]], dx: float = 0.0, dy: float = 0.0
) -> list[tuple[float, float, int]]:
    colours = [LEFT] * 3 + [TOP] * 3 + [RIGHT] * 3 + [BOTTOM] * 3
    return [(x / 4.0 + dx, y / 4.0 + dy, c) for (x, y), c in zip(points, colours, strict=True)]


_CENTER = [
    (-2.5, -1.5),
    (-2.5, 2.5),
    (-1.5, 0.5),
    (-1.5, 0.5),
    (-2.5, 2.5),
    (-0.5, 2.5),
    (-0.5, -1.5),
    (-1.5, 0.5),
    (-0.5, 2.5),
    (-2.5, -1.5),
    (-1.5, 0.5),
    (-0.5, -1.5),
]
_EDGE = [
    (-2.0, -1.0),
    (-2.0, 3.0),
    (-1.0, 1.0),
    (-1.0, 1.0),
    (-2.0, 3.0),
    (0.0, 3.0),
    (0.0, -1.0),
    (-1.0, 1.0),
    (0.0, 3.0),
    (-2.0, -1.0),
    (-1.0, 1.0),
    (0.0, -1.0),
]
_CENTER_T = [
    (1.5, 1.5),
    (2.5, 3.5),
    (1.5, 5.5),
    (1.5, 1.5),
    (3.5, 1.5),
    (2.5, 3.5),
    (3.5, 1.5),
    (3.5, 5.5),
    (2.5, 3.5),
    (2.5, 3.5),
    (3.5, 5.5),
    (1.5, 5.5),
]
_EDGE_T = [
    (2.0, 1.0),
    (3.0, 3.0),
    (2.0, 5.0),
    (2.0, 1.0),
    (4.0, 1.0),
    (3.0, 3.0),
    (4.0, 1.0),
    (4.0, 5.0),
    (3.0, 3.0),
    (3.0, 3.0),
    (4.0, 5.0),
    (2.0, 5.0),
]
_ROWS_CENTER = [
    "        ",
    "        ",
    "  TT    ",
    "  LR    ",
    "  LR    ",
    "  BB    ",
    "        ",
    "        ",
]
_ROWS_EDGE = ["        ", "  TT    ", "  LT    ", "  LR    ", "  LB    ", "        ", "        ", "        "]
FILLING_CASES = {
    # name: (FVF, vertices (x, y, colour), expected 8x8 letters; lower case where Wine is todo_wine)
    "center": (XYZ_DIFFUSE, _tris(_CENTER), _ROWS_CENTER),
    "edge": (XYZ_DIFFUSE, _tris(_EDGE), _ROWS_EDGE),
    "nudge_right": (
        XYZ_DIFFUSE,
        _tris(_EDGE, dx=EPS),
        ["        ", "   TT   ", "   TR   ", "   LR   ", "   BR   ", "        ", "        ", "        "],
    ),
    "nudge_left": (XYZ_DIFFUSE, _tris(_EDGE, dx=-EPS), _ROWS_EDGE),
    "nudge_top": (
        XYZ_DIFFUSE,
        _tris(_EDGE, dy=EPS),
        ["        ", "  LT    ", "  LT    ", "  LB    ", "  LB    ", "        ", "        ", "        "],
    ),
    "nudge_bottom": (
        XYZ_DIFFUSE,
        _tris(_EDGE, dy=-EPS),
        ["        ", "        ", "  LT    ", "  Lt    ", "  LB    ", "  lB    ", "        ", "        "],
    ),
    "center_t": (XYZRHW_DIFFUSE, [(x * 4.0, y * 4.0, c) for x, y, c in _tris(_CENTER_T)], _ROWS_CENTER),
    "edge_t": (XYZRHW_DIFFUSE, [(x * 4.0, y * 4.0, c) for x, y, c in _tris(_EDGE_T)], _ROWS_EDGE),
}


@pytest.mark.parametrize("case", list(FILLING_CASES))
@pytest.mark.parametrize("backend", BACKENDS)
def test_filling_convention(backend: str, case: str) -> None:
    """visual.c test_filling_convention (fixed function, back buffer): four triangles meeting at pixel
    centres and edges in an 8x8 viewport, nudged by 1/512 of clip space, follow D3D9's top-left rule;
    every pixel of the 8x8 block is checked, tolerance 1 (visual.c's todo_wine pixels included)."""
    fvf, vertices, rows = FILLING_CASES[case]
    device = device_640x480(backend)
    device.SetRenderState(D3DRS_LIGHTING, FALSE)
    device.SetRenderState(D3DRS_ZENABLE, D3DZB_FALSE)
    device.SetFVF(fvf)
    device.Clear(0, None, D3DCLEAR_TARGET, CLEAR, 0.0, 0)
    device.SetViewport(D3DVIEWPORT9(X=0, Y=0, Width=8, Height=8, MinZ=0.0, MaxZ=1.0))
    if fvf == XYZ_DIFFUSE:
        data = pack("3fI", [(x, y, 0.0, c) for x, y, c in vertices])
        stride = 16
    else:
        data = pack("4fI", [(x, y, 0.0, 1.0, c) for x, y, c in vertices])
        stride = 20
    device.BeginScene()
    device.DrawPrimitiveUP(D3DPT_TRIANGLELIST, 4, data, stride)
    device.EndScene()
    expected = [(x, y, _LETTER[rows[y][x].upper()]) for y in range(8) for x in range(8)]
    assert mismatches(pixels(device), expected, 1) == []


# --- test_shademode ----------------------------------------------------------------------------------
SHADEMODE_CASES = {
    # name: (primitive type, D3DRS_SHADEMODE, colour at (100, 100), colour at (500, 350))
    "strip_flat": (D3DPT_TRIANGLESTRIP, D3DSHADE_FLAT, 0xFF0000, 0x00FF00),
    "strip_phong": (D3DPT_TRIANGLESTRIP, D3DSHADE_PHONG, 0x0DCA28, 0x0D45C7),
    "strip_gouraud": (D3DPT_TRIANGLESTRIP, D3DSHADE_GOURAUD, 0x0DCA28, 0x0D45C7),
    "list_flat": (D3DPT_TRIANGLELIST, D3DSHADE_FLAT, 0xFF0000, 0x0000FF),
    "list_gouraud": (D3DPT_TRIANGLELIST, D3DSHADE_GOURAUD, 0x0DCA28, 0x0D45C7),
}


@pytest.mark.parametrize("case", list(SHADEMODE_CASES))
@pytest.mark.parametrize("backend", BACKENDS)
def test_shademode(backend: str, case: str) -> None:
    """visual.c test_shademode (fixed-function cases; its strip PHONG case appears twice there): flat
    shading takes each triangle's first vertex colour, PHONG draws as GOURAUD; red, green, blue, white
    corners as a strip or as a list of the same two triangles, a managed vertex buffer, probes inside
    each triangle, tolerance 1."""
    primitive, mode, expected0, expected1 = SHADEMODE_CASES[case]
    device = device_640x480(backend)
    device.SetRenderState(D3DRS_LIGHTING, FALSE)
    device.SetRenderState(D3DRS_FOGENABLE, FALSE)
    device.SetFVF(XYZ_DIFFUSE)
    corners = [
        (-1.0, -1.0, 0.0, 0xFFFF0000),
        (-1.0, 1.0, 0.0, 0xFF00FF00),
        (1.0, -1.0, 0.0, 0xFF0000FF),
        (1.0, 1.0, 0.0, 0xFFFFFFFF),
    ]
    rows = corners if primitive == D3DPT_TRIANGLESTRIP else [corners[i] for i in (0, 1, 2, 2, 1, 3)]
    data = pack("3fI", rows)
    buffer = device.CreateVertexBuffer(len(data), 0, 0, D3DPOOL_MANAGED)
    buffer.Lock(0, len(data), 0).view(np.uint8)[:] = np.frombuffer(data, np.uint8)
    buffer.Unlock()
    device.SetStreamSource(0, buffer, 0, 16)
    device.Clear(0, None, D3DCLEAR_TARGET, 0xFFFFFFFF, 0.0, 0)
    device.SetRenderState(D3DRS_SHADEMODE, mode)
    device.BeginScene()
    device.DrawPrimitive(primitive, 0, 2)
    device.EndScene()
    assert mismatches(pixels(device), [(100, 100, expected0), (500, 350, expected1)], 1) == []


# --- test_blend --------------------------------------------------------------------------------------
@pytest.mark.parametrize("backend", BACKENDS)
def test_blend_on_the_frame_buffer(backend: str) -> None:
    """visual.c test_blend, the frame-buffer half: on an A8R8G8B8 back buffer cleared to 0x80ff0000, a
    green quad of alpha 0x40 blended SRCALPHA / INVSRCALPHA gives 0xbf4000 (tolerance 1), a blue quad of
    alpha 0xc0 blended DESTALPHA / INVDESTALPHA gives 0x7f0080 (tolerance 2)."""
    device = device_640x480(backend, back_buffer_format=D3DFMT_A8R8G8B8)
    device.Clear(0, None, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0x80FF0000, 1.0, 0)
    device.SetFVF(XYZ_DIFFUSE)
    device.SetRenderState(D3DRS_LIGHTING, FALSE)
    device.SetRenderState(D3DRS_ALPHABLENDENABLE, TRUE)

    def half(y0: float, y1: float, c: int) -> bytes:
        return pack("3fI", [(-1.0, y0, 0.1, c), (-1.0, y1, 0.1, c), (1.0, y0, 0.1, c), (1.0, y1, 0.1, c)])

    device.BeginScene()
    device.SetRenderState(D3DRS_SRCBLEND, D3DBLEND_SRCALPHA)
    device.SetRenderState(D3DRS_DESTBLEND, D3DBLEND_INVSRCALPHA)
    device.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, half(-1.0, 0.0, 0x4000FF00), 16)
    device.SetRenderState(D3DRS_SRCBLEND, D3DBLEND_DESTALPHA)
    device.SetRenderState(D3DRS_DESTBLEND, D3DBLEND_INVDESTALPHA)
    device.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, half(0.0, 1.0, 0xC00000FF), 16)
    device.EndScene()
    image = pixels(device)
    assert mismatches(image, [(160, 360, 0xBF4000)], 1) + mismatches(image, [(160, 120, 0x7F0080)], 2) == []
