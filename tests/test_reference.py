"""The float64 reference backend: its lighting equations against hand-computed values, its rasterisation
rules on hand cases, and the GL backend against it on seeded random scenes."""

from __future__ import annotations

import math
import subprocess
import sys

import numpy as np
import pytest
from helpers import make_device, random_material_sources

from d3d9emu import (
    D3DBLEND_ONE,
    D3DCLEAR_TARGET,
    D3DCLEAR_ZBUFFER,
    D3DCULL_CCW,
    D3DCULL_CW,
    D3DCULL_NONE,
    D3DFILL_POINT,
    D3DFILL_WIREFRAME,
    D3DFVF_DIFFUSE,
    D3DFVF_NORMAL,
    D3DFVF_SPECULAR,
    D3DFVF_XYZ,
    D3DFVF_XYZRHW,
    D3DLIGHT9,
    D3DLIGHT_DIRECTIONAL,
    D3DLIGHT_POINT,
    D3DLIGHT_SPOT,
    D3DMATERIAL9,
    D3DPT_TRIANGLEFAN,
    D3DPT_TRIANGLELIST,
    D3DPT_TRIANGLESTRIP,
    D3DRS_ALPHABLENDENABLE,
    D3DRS_AMBIENT,
    D3DRS_CULLMODE,
    D3DRS_DESTBLEND,
    D3DRS_DIFFUSEMATERIALSOURCE,
    D3DRS_FILLMODE,
    D3DRS_FOGCOLOR,
    D3DRS_FOGDENSITY,
    D3DRS_FOGENABLE,
    D3DRS_FOGEND,
    D3DRS_FOGSTART,
    D3DRS_FOGTABLEMODE,
    D3DRS_FOGVERTEXMODE,
    D3DRS_LIGHTING,
    D3DRS_LOCALVIEWER,
    D3DRS_NORMALIZENORMALS,
    D3DRS_RANGEFOGENABLE,
    D3DRS_SHADEMODE,
    D3DRS_SPECULARENABLE,
    D3DRS_SRCBLEND,
    D3DSHADE_FLAT,
    D3DTS_PROJECTION,
    D3DTS_VIEW,
    D3DTS_WORLD,
    D3DXVECTOR3,
    F2DW,
    D3DXMatrixLookAtLH,
    D3DXMatrixPerspectiveFovLH,
)
from d3d9emu.backends import create_backend
from d3d9emu.backends.reference import ReferenceBackend, light_vertices
from d3d9emu.backends.reference.vertex import fog_from_distance
from d3d9emu.ffp.constants import FLT_MAX, FFConstants, LightConstants
from d3d9emu.ffp.key import Fog, FogSource, ShaderKey, Source

RTOL = 1e-12


# --- lighting equations against hand-computed values ------------------------------------------------
def _constants(**fields: object) -> FFConstants:
    """Identity transforms, black material; the lights and colours a case sets."""
    values: dict[str, object] = dict(
        world_view=np.eye(4),
        world_view_projection=np.eye(4),
        projection=np.eye(4),
        normal_matrix=np.eye(3),
        viewport=np.array([0.0, 0.0, 64.0, 64.0]),
        depth_range=np.array([0.0, 1.0]),
        material_diffuse=np.zeros(4),
        material_ambient=np.zeros(4),
        material_specular=np.zeros(4),
        material_emissive=np.zeros(4),
        material_power=0.0,
        global_ambient=np.zeros(4),
        fog_color=np.zeros(4),
        fog_start=0.0,
        fog_end=1.0,
        fog_density=1.0,
        alpha_ref=0.0,
        alpha_func=8,
    )
    values.update(fields)
    return FFConstants(**values)  # type: ignore[arg-type]


def _light(kind: int, **fields: object) -> LightConstants:
    values: dict[str, object] = dict(
        type=kind,
        diffuse=np.zeros(4),
        specular=np.zeros(4),
        ambient=np.zeros(4),
        position=np.zeros(3),
        direction_to_light=np.array([0.0, 0.0, -1.0]),
        spot_direction=np.array([0.0, 0.0, 1.0]),
        range=100.0,
        attenuation=np.array([1.0, 0.0, 0.0]),
        falloff=1.0,
        cos_half_theta=1.0,
        cos_half_phi=0.0,
    )
    values.update(fields)
    return LightConstants(**values)  # type: ignore[arg-type]


def _key(**fields: object) -> ShaderKey:
    return ShaderKey(lighting=True, has_normal=True, **fields)  # type: ignore[arg-type]


def _lit(key: ShaderKey, constants: FFConstants, positions, normals, diffuse=None, specular=None):
    positions = np.atleast_2d(np.asarray(positions, dtype=np.float64))
    normals = np.atleast_2d(np.asarray(normals, dtype=np.float64))
    n = positions.shape[0]
    diffuse = np.ones((n, 4)) if diffuse is None else np.atleast_2d(np.asarray(diffuse, dtype=np.float64))
    specular = np.zeros((n, 4)) if specular is None else np.atleast_2d(np.asarray(specular, dtype=np.float64))
    return light_vertices(key, constants, positions, normals, diffuse, specular)


def test_directional_diffuse_ambient_emissive() -> None:
    light = _light(
        D3DLIGHT_DIRECTIONAL,
        diffuse=np.array([0.8, 0.6, 0.4, 1.0]),
        ambient=np.array([0.1, 0.2, 0.3, 1.0]),
        direction_to_light=np.array([0.0, 0.0, -1.0]),
    )
    constants = _constants(
        directional=[light],
        material_diffuse=np.array([0.5, 0.25, 1.0, 0.7]),
        material_ambient=np.array([1.0, 0.5, 0.5, 1.0]),
        material_emissive=np.array([0.05, 0.0, 0.1, 1.0]),
        global_ambient=np.array([0.2, 0.2, 0.2, 1.0]),
    )
    # N.L = 0.8 for the tilted normal, 0 (clamped) for the one facing away
    color0, color1 = _lit(
        _key(directional_lights=1), constants, [[0, 0, 5], [0, 0, 5]], [[0, 0.6, -0.8], [0, 0, 1]]
    )
    lit = [
        0.05 + 1.0 * (0.2 + 0.1) + 0.5 * 0.8 * 0.8,
        0.0 + 0.5 * (0.2 + 0.2) + 0.25 * 0.6 * 0.8,
        0.1 + 0.5 * (0.2 + 0.3) + 1.0 * 0.4 * 0.8,
    ]
    unlit = [0.05 + 0.3, 0.0 + 0.5 * 0.4, 0.1 + 0.5 * 0.5]
    np.testing.assert_allclose(color0, [[*lit, 0.7], [*unlit, 0.7]], rtol=RTOL)
    np.testing.assert_allclose(color1, 0.0)


def test_point_light_attenuation_and_range() -> None:
    light = _light(
        D3DLIGHT_POINT,
        diffuse=np.array([1.0, 1.0, 1.0, 1.0]),
        ambient=np.array([0.3, 0.3, 0.3, 1.0]),
        position=np.array([0.0, 0.0, 0.0]),
        attenuation=np.array([1.0, 0.5, 0.25]),
        range=3.0,
    )
    constants = _constants(
        point=[light],
        material_diffuse=np.array([1.0, 0.5, 0.25, 1.0]),
        material_ambient=np.array([1.0, 1.0, 1.0, 1.0]),
    )
    # d = 2: 1 / (1 + 0.5*2 + 0.25*4) = 1/3; d = 3 (== Range) still lit: 1 / (1 + 1.5 + 2.25);
    # just beyond Range: nothing, not even the light's ambient.
    positions = [[0, 0, 2], [0, 0, 3], [0, 0, 3 * (1 + 1e-15)]]
    normals = [[0, 0, -1], [0, 0.6, -0.8], [0, 0, -1]]
    color0, _ = _lit(_key(point_lights=1), constants, positions, normals)
    a2, a3 = 1 / 3, 1 / 4.75
    expected = [
        [0.3 * a2 + 1.0 * a2, 0.3 * a2 + 0.5 * a2, 0.3 * a2 + 0.25 * a2, 1.0],
        [0.3 * a3 + 0.8 * a3, 0.3 * a3 + 0.5 * 0.8 * a3, 0.3 * a3 + 0.25 * 0.8 * a3, 1.0],
        [0.0, 0.0, 0.0, 1.0],
    ]
    np.testing.assert_allclose(color0, expected, rtol=RTOL, atol=1e-15)


def test_attenuation_stays_finite() -> None:
    light = _light(D3DLIGHT_POINT, ambient=np.array([0.5, 0.5, 0.5, 1.0]), attenuation=np.zeros(3))
    constants = _constants(point=[light], material_ambient=np.array([1e-40, 0.0, 0.0, 1.0]))
    color0, _ = _lit(_key(point_lights=1), constants, [[0, 0, 1]], [[0, 0, -1]])
    # 1/0 is FLT_MAX, not inf: the tiny ambient stays finite (inf would give inf * 0 = NaN for green)
    np.testing.assert_allclose(color0, [[min(1e-40 * 0.5 * FLT_MAX, 1.0), 0.0, 0.0, 0.0]], rtol=RTOL)
    assert np.isfinite(color0).all()


def test_spot_inside_ramp_outside() -> None:
    light = _light(
        D3DLIGHT_SPOT,
        diffuse=np.array([1.0, 1.0, 1.0, 1.0]),
        position=np.zeros(3),
        spot_direction=np.array([0.0, 0.0, 1.0]),
        cos_half_theta=0.9,
        cos_half_phi=0.5,
        falloff=2.0,
    )
    constants = _constants(spot=[light], material_diffuse=np.ones(4))
    # vertices on z = 1 with rho = 1 (inside), 0.7 (on the ramp), 0.45 and 0.3 (outside)
    rho = np.array([1.0, 0.7, 0.45, 0.3])
    x = np.sqrt(1 / rho**2 - 1)
    positions = np.stack([x, np.zeros(4), np.ones(4)], axis=1)
    normals = -positions / np.linalg.norm(positions, axis=1, keepdims=True)  # N.L = 1
    color0, _ = _lit(_key(spot_lights=1), constants, positions, normals)
    ramp = ((0.7 - 0.5) / (0.9 - 0.5)) ** 2.0
    np.testing.assert_allclose(color0[:, 0], [1.0, ramp, 0.0, 0.0], rtol=RTOL, atol=1e-15)
    # rho exactly on cos(Phi/2) is outside; exactly on cos(Theta/2) the ramp's end, 1
    for z, expected in ((0.8, 0.0), (0.9, 1.0)):
        direction = np.array([math.sqrt(1 - z * z), 0.0, z])
        light = _light(
            D3DLIGHT_SPOT,
            diffuse=np.ones(4),
            spot_direction=direction,
            cos_half_theta=0.9,
            cos_half_phi=0.8,
            falloff=2.0,
        )
        edge = _constants(spot=[light], material_diffuse=np.ones(4))
        color0, _ = _lit(_key(spot_lights=1), edge, [[0, 0, 1]], [[0, 0, -1]])
        np.testing.assert_allclose(color0[:, 0], [expected], rtol=RTOL)
    # Theta wider than Phi: the inner test comes first, so the whole inner cone is fully lit
    wide = _constants(
        spot=[_light(D3DLIGHT_SPOT, diffuse=np.ones(4), cos_half_theta=0.5, cos_half_phi=0.9)],
        material_diffuse=np.ones(4),
    )
    color0, _ = _lit(_key(spot_lights=1), wide, positions, normals)
    np.testing.assert_allclose(color0[:, 0], [1.0, 1.0, 0.0, 0.0], rtol=RTOL)


def _specular_case(local_viewer: bool, power: float, position, normal, light_position):
    light = _light(
        D3DLIGHT_POINT,
        specular=np.array([1.0, 0.5, 0.25, 0.0]),
        position=np.asarray(light_position, dtype=np.float64),
        attenuation=np.array([0.0, 0.0, 1.0]),
    )
    constants = _constants(
        point=[light], material_specular=np.array([1.0, 1.0, 1.0, 0.6]), material_power=power
    )
    key = _key(point_lights=1, specular=True, local_viewer=local_viewer)
    return _lit(key, constants, [position], [normal])[1][0]


def test_specular_non_local_viewer() -> None:
    v = np.array([0.5, 0.0, 1.0])
    to_light = -v / np.linalg.norm(v)
    half = to_light + np.array([0.0, 0.0, -1.0])
    half /= np.linalg.norm(half)
    n_dot_h = -half[2]
    expected = n_dot_h**30 / 1.25
    color1 = _specular_case(False, 30.0, v, [0, 0, -1], [0, 0, 0])
    np.testing.assert_allclose(color1, [expected, 0.5 * expected, 0.25 * expected, 0.6], rtol=RTOL)


def test_specular_local_viewer() -> None:
    # light at the eye: H = normalize(L + normalize(eye - V)) = L, so N.H = N.L = 1 / sqrt(1.25)
    expected = (1 / math.sqrt(1.25)) ** 30 / 1.25
    color1 = _specular_case(True, 30.0, [0.5, 0.0, 1.0], [0, 0, -1], [0, 0, 0])
    np.testing.assert_allclose(color1, [expected, 0.5 * expected, 0.25 * expected, 0.6], rtol=RTOL)


def test_power_zero_is_gated_by_n_dot_l() -> None:
    # Power 0: (N.H)^0 = 1 where N.L > 0 and N.H > 0 ...
    lit = _specular_case(True, 0.0, [-0.5, 0.5, 1.0], [0, 0, -1], [0, 0, 0])
    np.testing.assert_allclose(lit, [1 / 1.5, 0.5 / 1.5, 0.25 / 1.5, 0.6], rtol=RTOL)
    # ... and nothing for a light behind the surface (Wine's point_side case: light at (-1.1, 0, 1.1))
    side = _specular_case(True, 0.0, [0.0, 0.0, 1.0], [0, 0, -1], [-1.1, 0, 1.1])
    np.testing.assert_allclose(side, [0.0, 0.0, 0.0, 0.6])


def test_colour_sources() -> None:
    light = _light(
        D3DLIGHT_DIRECTIONAL,
        diffuse=np.array([0.5, 0.5, 0.5, 1.0]),
        specular=np.ones(4),
        ambient=np.array([0.25, 0.25, 0.25, 1.0]),
    )
    constants = _constants(
        directional=[light],
        material_diffuse=np.array([0.9, 0.9, 0.9, 0.9]),
        material_specular=np.array([0.1, 0.1, 0.1, 0.1]),
        material_power=1.0,
        global_ambient=np.array([0.5, 0.5, 0.5, 1.0]),
    )
    key = _key(
        directional_lights=1,
        specular=True,
        diffuse_source=Source.COLOR2,
        ambient_source=Source.COLOR1,
        emissive_source=Source.COLOR1,
        specular_source=Source.COLOR1,
        has_diffuse=True,
        has_specular=True,
    )
    c1 = np.array([0.2, 0.4, 0.4, 0.8])
    c2 = np.array([0.3, 0.1, 0.5, 0.25])
    color0, color1 = _lit(key, constants, [[0, 0, 5]], [[0, 0, -1]], [c1], [c2])
    # emissive = c1, ambient = c1 * (0.5 + 0.25), diffuse = c2 * 0.5, alpha = c2's; specular = c1 * 1
    np.testing.assert_allclose(color0[0], [*(c1[:3] + c1[:3] * 0.75 + c2[:3] * 0.5), 0.25], rtol=RTOL)
    np.testing.assert_allclose(color1[0], c1, rtol=RTOL)


def test_no_specular_lighting_gives_no_specular_colour() -> None:
    # SPECULARENABLE FALSE, or specular on without a normal: colour1 is 0, not the vertex specular
    constants = _constants(
        directional=[_light(D3DLIGHT_DIRECTIONAL, specular=np.ones(4))], material_specular=np.ones(4)
    )
    for key in (
        _key(directional_lights=1, has_specular=True),
        ShaderKey(lighting=True, directional_lights=1, specular=True, has_specular=True),
    ):
        _, color1 = _lit(key, constants, [[0, 0, 1]], [[0, 0, -1]], specular=[[0.1, 0.2, 0.3, 0.4]])
        np.testing.assert_allclose(color1, [[0.0, 0.0, 0.0, 0.0]])


def test_no_normal_lights_with_ambient_only() -> None:
    light = _light(D3DLIGHT_DIRECTIONAL, diffuse=np.ones(4), ambient=np.array([0.25, 0.5, 0.75, 1.0]))
    constants = _constants(directional=[light], material_diffuse=np.ones(4), material_ambient=np.ones(4))
    key = ShaderKey(lighting=True, has_normal=False, directional_lights=1)
    color0, _ = _lit(key, constants, [[0, 0, 1]], [[0, 0, -1]])
    np.testing.assert_allclose(color0, [[0.25, 0.5, 0.75, 1.0]], rtol=RTOL)


def test_sums_are_clamped_after_all_lights() -> None:
    plus = _light(D3DLIGHT_DIRECTIONAL, diffuse=np.array([1.5, 0.5, 0.0, 1.0]))
    minus = _light(D3DLIGHT_DIRECTIONAL, diffuse=np.array([-1.0, -1.0, 0.0, 1.0]))
    constants = _constants(directional=[plus, minus], material_diffuse=np.ones(4))
    color0, _ = _lit(_key(directional_lights=2), constants, [[0, 0, 1]], [[0, 0, -1]])
    np.testing.assert_allclose(color0, [[0.5, 0.0, 0.0, 1.0]], rtol=RTOL)


def test_fog_formulas() -> None:
    constants = _constants(fog_start=2.0, fog_end=6.0, fog_density=0.5)
    d = np.array([1.0, 3.0, 7.0])
    linear = ShaderKey(fog_source=FogSource.VERTEX_DEPTH, fog_mode=Fog.LINEAR)
    np.testing.assert_allclose(fog_from_distance(linear, constants, d), [1.0, 0.75, 0.0], rtol=RTOL)
    exp = ShaderKey(fog_source=FogSource.VERTEX_DEPTH, fog_mode=Fog.EXP)
    np.testing.assert_allclose(fog_from_distance(exp, constants, d), np.exp(-0.5 * d), rtol=RTOL)
    exp2 = ShaderKey(fog_source=FogSource.VERTEX_DEPTH, fog_mode=Fog.EXP2)
    np.testing.assert_allclose(fog_from_distance(exp2, constants, d), np.exp(-((0.5 * d) ** 2)), rtol=RTOL)
    # FOGSTART == FOGEND: vertex fog fogs everything, table fog what lies at or beyond start
    same = _constants(fog_start=3.0, fog_end=3.0)
    np.testing.assert_allclose(fog_from_distance(linear, same, d), [0.0, 0.0, 0.0])
    table = ShaderKey(fog_source=FogSource.TABLE_W, fog_mode=Fog.LINEAR)
    np.testing.assert_allclose(fog_from_distance(table, same, d), [1.0, 0.0, 0.0])


def test_default_light_through_the_device() -> None:
    device = make_device(16, 16, backend="reference")
    material = D3DMATERIAL9()
    material.Diffuse.r, material.Diffuse.g, material.Diffuse.b, material.Diffuse.a = 0.5, 0.25, 1.0, 1.0
    device.SetMaterial(material)
    device.LightEnable(3, 1)  # never set: the default directional light, white, along +z
    device.SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE)
    device.SetFVF(D3DFVF_XYZ | D3DFVF_NORMAL)
    vertices = np.array(
        [[-1, -1, 0.5, 0, 0, -1], [-1, 3, 0.5, 0, 0, -1], [3, -1, 0.5, 0, 0, -1]], dtype=np.float32
    )
    device.BeginScene()
    device.DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, vertices, 24)
    device.EndScene()
    assert device.GetRenderTarget(0).to_array()[8, 8, :3].tolist() == [128, 64, 255]


# --- rasterisation rules on hand cases --------------------------------------------------------------
RHW = np.dtype([("position", "<f4", (4,)), ("diffuse", "<u4")])


def _rhw_device(width: int = 32, height: int = 32, cull: int = D3DCULL_NONE):
    device = make_device(width, height, backend="reference")
    device.SetRenderState(D3DRS_CULLMODE, cull)
    device.SetFVF(D3DFVF_XYZRHW | D3DFVF_DIFFUSE)
    device.Clear(0, None, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xFF000000, 1.0, 0)
    device.BeginScene()
    return device


def _rhw(points, colors=0xFFFFFFFF) -> np.ndarray:
    vertices = np.zeros(len(points), RHW)
    vertices["position"] = [(x, y, 0.5, 1.0) for x, y in points]
    vertices["diffuse"] = colors
    return vertices


def _image(device) -> np.ndarray:
    device.EndScene()
    return device.GetRenderTarget(0).to_array()


def test_pixel_centres_quad_covers_11_to_20() -> None:
    device = _rhw_device()
    device.DrawPrimitiveUP(
        D3DPT_TRIANGLESTRIP, 2, _rhw([(10.5, 4.5), (20.5, 4.5), (10.5, 14.5), (20.5, 14.5)]), 20
    )
    covered = _image(device)[:, :, 0] > 0
    assert np.nonzero(covered.any(axis=0))[0].tolist() == list(range(11, 21))
    assert np.nonzero(covered.any(axis=1))[0].tolist() == list(range(5, 15))
    assert covered.sum() == 100


def _additive(device) -> None:
    device.SetRenderState(D3DRS_ALPHABLENDENABLE, 1)
    device.SetRenderState(D3DRS_SRCBLEND, D3DBLEND_ONE)
    device.SetRenderState(D3DRS_DESTBLEND, D3DBLEND_ONE)


def test_top_left_rule_shared_diagonal_and_fan() -> None:
    device = _rhw_device()
    _additive(device)
    # Edges through pixel centres: a square from (2, 2) to (12, 12) split along both diagonals' way,
    # and an 8-triangle fan around the centre pixel (22, 20); each pixel must be added exactly once.
    grey = 0xFF404040
    device.DrawPrimitiveUP(
        D3DPT_TRIANGLELIST, 2, _rhw([(2, 2), (12, 2), (12, 12), (2, 2), (12, 12), (2, 12)], grey), 20
    )
    ring = [(22 + 6 * math.cos(a), 20 + 6 * math.sin(a)) for a in np.linspace(0, 2 * math.pi, 9)]
    ring = [(round(x), round(y)) for x, y in ring]
    device.DrawPrimitiveUP(D3DPT_TRIANGLEFAN, 8, _rhw([(22, 20), *ring], grey), 20)
    red = _image(device)[:, :, 0]
    assert set(np.unique(red).tolist()) <= {0, 0x40}  # no pixel twice
    square = red[:14, :14] > 0
    assert square[2:12, 2:12].all() and square.sum() == 100  # left/top edges in, right/bottom out
    assert red[20, 22] == 0x40  # the shared fan vertex is covered once


def test_culling_modes() -> None:
    cw = [(2, 2), (14, 2), (2, 14)]  # clockwise on screen (y down)
    ccw = [(18, 2), (18, 14), (30, 2)]
    for cull, expect_cw, expect_ccw in (
        (D3DCULL_CCW, True, False),
        (D3DCULL_CW, False, True),
        (D3DCULL_NONE, True, True),
    ):
        device = _rhw_device(cull=cull)
        device.DrawPrimitiveUP(D3DPT_TRIANGLELIST, 2, _rhw(cw + ccw), 20)
        image = _image(device)[:, :, 0]
        assert (image[4, 4] > 0) == expect_cw, cull
        assert (image[4, 20] > 0) == expect_ccw, cull


def test_flat_shading_takes_the_first_vertex() -> None:
    colors = [0xFF000000 | ((i + 1) * 0x20) << 16 for i in range(6)]
    cases = {
        D3DPT_TRIANGLELIST: ([(1, 1), (15, 1), (1, 15), (17, 1), (31, 1), (17, 15)], 2, [0, 3]),
        D3DPT_TRIANGLESTRIP: ([(1, 1), (1, 15), (15, 1), (15, 15), (29, 1)], 3, [0, 1, 2]),
        D3DPT_TRIANGLEFAN: ([(16, 16), (2, 2), (30, 2), (30, 30), (2, 30)], 3, [1, 2, 3]),
    }
    for primitive, (points, count, provoking) in cases.items():
        device = _rhw_device()
        device.SetRenderState(D3DRS_SHADEMODE, D3DSHADE_FLAT)
        device.DrawPrimitiveUP(primitive, count, _rhw(points, colors[: len(points)]), 20)
        device.EndScene()
        written = device.emu.primitive_ids()  # which primitive wrote each pixel
        red = device.GetRenderTarget(0).to_array()[:, :, 0].astype(int)
        ids = written - written[written >= 0].min()
        for i, vertex in enumerate(provoking):
            mine = ids == i
            assert mine.any(), (primitive, i)
            assert (red[mine] == ((vertex + 1) * 0x20)).all(), (primitive, i)


def test_point_and_wireframe_fill() -> None:
    device = _rhw_device()
    device.SetRenderState(D3DRS_FILLMODE, D3DFILL_POINT)
    device.DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, _rhw([(3.4, 3.6), (20.5, 4.49), (9.0, 25.0)]), 20)
    lit = np.argwhere(_image(device)[:, :, 0] > 0).tolist()
    assert sorted(lit) == [[4, 3], [4, 21], [25, 9]]  # nearest centre, ties to the right
    device = _rhw_device()
    device.SetRenderState(D3DRS_FILLMODE, D3DFILL_WIREFRAME)
    device.DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, _rhw([(2, 2), (12, 2), (2, 12)]), 20)
    image = _image(device)[:, :, 0] > 0
    assert image[2, 2:12].all() and image[2:12, 2].all()  # the two straight edges
    assert not image[5, 5]  # interior empty
    assert (
        image.sum() == 3 * 10
    )  # each edge: its start pixel drawn, its end pixel not (the next edge's start)


# --- GL against the reference on random scenes ------------------------------------------------------
SCENE_VERTEX = np.dtype(
    [("position", "<f4", (3,)), ("normal", "<f4", (3,)), ("diffuse", "<u4"), ("specular", "<u4")]
)
SCENE_FVF = D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_DIFFUSE | D3DFVF_SPECULAR


def _random_mesh(rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """A bumpy sphere with random vertex colours and perturbed (unnormalised) normals."""
    stacks, slices = 8, 12
    theta = np.linspace(0.0, math.pi, stacks + 1)[:, None]
    phi = np.linspace(0.0, 2 * math.pi, slices + 1)[None, :]
    r = 1.0 + 0.1 * np.sin(3 * phi + rng.uniform(0, 6)) * np.sin(2 * theta)
    points = np.stack(
        [r * np.sin(theta) * np.cos(phi), r * np.cos(theta), r * np.sin(theta) * np.sin(phi)], -1
    )
    normals = points / np.linalg.norm(points, axis=-1, keepdims=True)
    normals = normals * rng.uniform(0.7, 1.3) + rng.normal(0, 0.1, normals.shape)
    vertices = np.zeros(points.shape[:2], SCENE_VERTEX).reshape(-1)
    vertices["position"] = points.reshape(-1, 3)
    vertices["normal"] = normals.reshape(-1, 3)
    vertices["diffuse"] = rng.integers(0, 2**32, vertices.size, dtype=np.uint64).astype(np.uint32)
    vertices["specular"] = rng.integers(0, 2**32, vertices.size, dtype=np.uint64).astype(np.uint32)
    grid = np.arange((stacks + 1) * (slices + 1)).reshape(stacks + 1, slices + 1)
    a, b, c, d = grid[:-1, :-1], grid[:-1, 1:], grid[1:, :-1], grid[1:, 1:]
    indices = np.stack([a, b, c, b, d, c], axis=-1).reshape(-1)
    return vertices, indices.astype(np.uint16)


def _random_light(rng: np.random.Generator) -> D3DLIGHT9:
    light = D3DLIGHT9()
    light.Type = int(rng.integers(1, 4))
    for name, scale in (("Diffuse", 1.0), ("Specular", 1.0), ("Ambient", 0.3)):
        color = getattr(light, name)
        color.r, color.g, color.b = rng.uniform(-0.2, 1.0, 3) * scale
        color.a = 1.0
    position = rng.normal(0, 1, 3)
    position = position / np.linalg.norm(position) * rng.uniform(1.6, 4.0)
    light.Position.x, light.Position.y, light.Position.z = position
    aim = -position + rng.normal(0, 0.3, 3)
    light.Direction.x, light.Direction.y, light.Direction.z = aim
    light.Range = float(rng.uniform(2.5, 8.0))
    light.Attenuation0 = float(rng.uniform(0.2, 1.0))
    light.Attenuation1 = float(rng.uniform(0.0, 0.5))
    light.Attenuation2 = float(rng.uniform(0.0, 0.3))
    light.Theta = float(rng.uniform(0.2, 0.8))
    light.Phi = light.Theta + float(rng.uniform(0.2, 0.8))
    light.Falloff = float(rng.uniform(0.5, 2.0))
    return light


def _render_random_scene(backend: str, seed: int, width: int = 128, height: int = 112):
    rng = np.random.default_rng(seed)
    device = make_device(width, height, backend=backend)
    device.SetRenderState(D3DRS_CULLMODE, int(rng.choice([D3DCULL_NONE, D3DCULL_CCW, D3DCULL_CW])))
    device.SetRenderState(D3DRS_AMBIENT, int(rng.integers(0, 2**24)) | 0xFF000000)
    device.SetRenderState(D3DRS_SPECULARENABLE, int(rng.random() < 0.7))
    device.SetRenderState(D3DRS_LOCALVIEWER, int(rng.random() < 0.5))
    device.SetRenderState(D3DRS_NORMALIZENORMALS, int(rng.random() < 0.5))
    if rng.random() < 0.2:
        device.SetRenderState(D3DRS_SHADEMODE, D3DSHADE_FLAT)
    material = random_material_sources(device, rng)
    material.Power = float(rng.uniform(1.0, 40.0))
    device.SetMaterial(material)
    for i in range(int(rng.integers(1, 5))):
        device.SetLight(i, _random_light(rng))
        device.LightEnable(i, 1)
    fog = rng.integers(0, 5)  # none, table, vertex, vertex range, specular alpha
    if fog:
        device.SetRenderState(D3DRS_FOGENABLE, 1)
        device.SetRenderState(D3DRS_FOGCOLOR, int(rng.integers(0, 2**24)))
        device.SetRenderState(D3DRS_FOGSTART, F2DW(float(rng.uniform(2.0, 4.0))))
        device.SetRenderState(D3DRS_FOGEND, F2DW(float(rng.uniform(5.0, 8.0))))
        device.SetRenderState(D3DRS_FOGDENSITY, F2DW(float(rng.uniform(0.05, 0.3))))
        mode = int(rng.integers(1, 4)) if fog < 4 else 0
        device.SetRenderState(D3DRS_FOGTABLEMODE if fog == 1 else D3DRS_FOGVERTEXMODE, mode)
        device.SetRenderState(D3DRS_RANGEFOGENABLE, int(fog == 3))
    eye = rng.normal(0, 1, 3)
    eye = eye / np.linalg.norm(eye) * rng.uniform(2.5, 4.0)
    device.SetTransform(
        D3DTS_VIEW, D3DXMatrixLookAtLH(D3DXVECTOR3(*eye), D3DXVECTOR3(0, 0, 0), D3DXVECTOR3(0, 1, 0))
    )
    device.SetTransform(
        D3DTS_PROJECTION, D3DXMatrixPerspectiveFovLH(float(rng.uniform(0.6, 1.0)), width / height, 0.5, 20.0)
    )
    q, _ = np.linalg.qr(rng.normal(0, 1, (3, 3)))
    world = np.eye(4)
    world[:3, :3] = q * rng.uniform(0.6, 1.3, 3)[None, :]
    world[3, :3] = rng.normal(0, 0.3, 3)
    device.SetTransform(D3DTS_WORLD, world)
    device.SetFVF(SCENE_FVF)
    device.Clear(
        0, None, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xFF000000 | int(rng.integers(0, 2**24)), 1.0, 0
    )
    vertices, indices = _random_mesh(rng)
    device.BeginScene()
    device.DrawIndexedPrimitiveUP(
        D3DPT_TRIANGLELIST, 0, vertices.size, indices.size // 3, indices, 101, vertices, SCENE_VERTEX.itemsize
    )
    device.SetRenderState(D3DRS_LIGHTING, int(rng.random() < 0.3))
    device.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, vertices[[0, 20, 40, 60]], SCENE_VERTEX.itemsize)
    device.EndScene()
    image = device.GetRenderTarget(0).to_array()[:, :, :3].astype(int)
    return image, device


def interior_mask(primitive: np.ndarray) -> np.ndarray:
    """Pixels whose 3x3 neighbourhood was written by one primitive only (so no triangle edge)."""
    padded = np.pad(primitive, 1, constant_values=-2)
    same = np.ones(primitive.shape, dtype=bool)
    for dy in (0, 1, 2):
        for dx in (0, 1, 2):
            same &= padded[dy : dy + primitive.shape[0], dx : dx + primitive.shape[1]] == primitive
    return same & (primitive >= 0)


SEEDS = list(range(20240, 20256))


def _gl_available() -> bool:
    return not isinstance(create_backend("gl"), ReferenceBackend)


needs_gl = pytest.mark.skipif(not _gl_available(), reason="no GL context on this machine")


@needs_gl
@pytest.mark.parametrize("seed", SEEDS)
def test_gl_matches_reference_on_random_scenes(seed: int) -> None:
    reference, device = _render_random_scene("reference", seed)
    gl, _ = _render_random_scene("gl", seed)
    interior = interior_mask(device.emu.primitive_ids())
    assert interior.sum() > 200, f"seed {seed}: scene too empty to compare"
    error = np.abs(gl - reference).max(axis=2)[interior]
    within = float((error <= 1).mean())
    assert within >= 0.995, f"seed {seed}: {within:.4%} of interior pixels within 1/255 (worst {error.max()})"


def test_reference_backend_identifies_itself() -> None:
    backend = ReferenceBackend()
    assert "float64" in backend.description
    assert backend.cache_info()["programs"] == 0


FLOOR_VERTEX = np.dtype([("position", "<f4", (3,)), ("normal", "<f4", (3,)), ("diffuse", "<u4")])


def _floor_scene(backend: str):
    """A lit floor reaching from behind the eye to the far distance: clipped at w = 0 and the near plane."""
    device = make_device(96, 72, backend=backend)
    device.SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE)
    device.SetTransform(
        D3DTS_VIEW, D3DXMatrixLookAtLH(D3DXVECTOR3(0, 1, -3), D3DXVECTOR3(0, 0, 0), D3DXVECTOR3(0, 1, 0))
    )
    device.SetTransform(D3DTS_PROJECTION, D3DXMatrixPerspectiveFovLH(0.9, 96 / 72, 0.5, 20.0))
    light = D3DLIGHT9()
    light.Type = D3DLIGHT_POINT
    light.Diffuse.r = light.Diffuse.g = light.Diffuse.b = 1.0
    light.Position.y, light.Position.z = 2.0, -1.0
    light.Range, light.Attenuation0, light.Attenuation1 = 50.0, 0.5, 0.1
    device.SetLight(0, light)
    device.LightEnable(0, 1)
    device.SetRenderState(D3DRS_DIFFUSEMATERIALSOURCE, 1)
    floor = np.zeros(4, FLOOR_VERTEX)
    floor["position"] = [(-20, -0.5, -10), (-20, -0.5, 60), (20, -0.5, -10), (20, -0.5, 60)]
    floor["normal"] = (0, 1, 0)
    floor["diffuse"] = [0xFFFF0000, 0xFF00FF00, 0xFF0000FF, 0xFFFFFFFF]
    device.SetFVF(D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_DIFFUSE)
    device.Clear(0, None, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xFF102030, 1.0, 0)
    device.BeginScene()
    device.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, floor, FLOOR_VERTEX.itemsize)
    return _image(device)[:, :, :3].astype(int), device


@needs_gl
def test_near_plane_clipping_matches_gl() -> None:
    reference, device = _floor_scene("reference")
    gl, _ = _floor_scene("gl")
    drawn = device.emu.primitive_ids() >= 0
    assert drawn[-1].all() and not drawn[0].any()  # the floor fills the bottom rows, the sky stays clear
    interior = interior_mask(device.emu.primitive_ids())
    assert interior.sum() > 3000
    assert np.abs(gl - reference).max(axis=2)[interior].max() <= 1


FALLBACK_PROGRAM = """
import sys
import warnings

sys.modules["moderngl"] = None  # importing moderngl now fails, as where it is not installed
import numpy as np
from d3d9emu import D3DCLEAR_TARGET, D3DFVF_DIFFUSE, D3DFVF_XYZRHW, D3DPT_TRIANGLESTRIP
from d3d9emu.backends import create_backend
from d3d9emu.backends.reference import ReferenceBackend
from d3d9emu.headless import headless_device

with warnings.catch_warnings(record=True) as caught:
    warnings.simplefilter("always")
    backend = create_backend("gl")
    device = headless_device(16, 16, backend="gl")
assert isinstance(backend, ReferenceBackend), backend
assert isinstance(device.emu.renderer, ReferenceBackend), device.emu.renderer
fallbacks = [str(w.message) for w in caught if issubclass(w.category, UserWarning)]
assert fallbacks and all("reference backend" in message for message in fallbacks), fallbacks
quad = np.zeros(4, [("position", "<f4", (4,)), ("diffuse", "<u4")])
quad["position"] = [(0, 0, 0.5, 1), (16, 0, 0.5, 1), (0, 16, 0.5, 1), (16, 16, 0.5, 1)]
quad["diffuse"] = 0xFF336699
device.Clear(0, None, D3DCLEAR_TARGET, 0xFF000000, 1.0, 0)
device.SetFVF(D3DFVF_XYZRHW | D3DFVF_DIFFUSE)
device.BeginScene()
device.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, quad, quad.itemsize)
device.EndScene()
assert device.GetRenderTarget(0).to_array()[8, 8, :3].tolist() == [0x33, 0x66, 0x99]
print(fallbacks[0])
"""


def test_create_backend_falls_back_to_the_reference() -> None:
    # A process of its own in which moderngl cannot be imported: GL is asked for, the reference renders.
    result = subprocess.run(
        [sys.executable, "-c", FALLBACK_PROGRAM], capture_output=True, text=True, timeout=120, check=False
    )
    assert result.returncode == 0, result.stderr
    assert "rendering with the float64 reference backend" in result.stdout
