"""device.emu.explain_pixel: the primitive that last wrote a pixel and every step to its 8-bit colour."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
import pytest
from helpers import make_device

from d3d9emu import (
    D3DCLEAR_TARGET,
    D3DCLEAR_ZBUFFER,
    D3DCMP_ALWAYS,
    D3DCMP_GREATEREQUAL,
    D3DCOLORVALUE,
    D3DCULL_NONE,
    D3DFILL_POINT,
    D3DFILL_WIREFRAME,
    D3DFMT_A8R8G8B8,
    D3DFOG_LINEAR,
    D3DFVF_DIFFUSE,
    D3DFVF_TEX1,
    D3DFVF_XYZ,
    D3DFVF_XYZRHW,
    D3DLIGHT9,
    D3DLIGHT_DIRECTIONAL,
    D3DLIGHT_POINT,
    D3DLIGHT_SPOT,
    D3DMATERIAL9,
    D3DPOOL_MANAGED,
    D3DPT_LINELIST,
    D3DPT_LINESTRIP,
    D3DPT_POINTLIST,
    D3DPT_TRIANGLESTRIP,
    D3DRECT,
    D3DRS_ALPHAFUNC,
    D3DRS_ALPHAREF,
    D3DRS_ALPHATESTENABLE,
    D3DRS_AMBIENT,
    D3DRS_CULLMODE,
    D3DRS_FILLMODE,
    D3DRS_FOGCOLOR,
    D3DRS_FOGENABLE,
    D3DRS_FOGEND,
    D3DRS_FOGSTART,
    D3DRS_FOGVERTEXMODE,
    D3DRS_LIGHTING,
    D3DRS_SHADEMODE,
    D3DRS_SPECULARENABLE,
    D3DRS_TEXTUREFACTOR,
    D3DRS_ZFUNC,
    D3DSAMP_MAGFILTER,
    D3DSAMP_MINFILTER,
    D3DSAMP_MIPFILTER,
    D3DSHADE_FLAT,
    D3DTA_CURRENT,
    D3DTA_DIFFUSE,
    D3DTA_TEXTURE,
    D3DTA_TFACTOR,
    D3DTEXF_LINEAR,
    D3DTEXF_POINT,
    D3DTOP_ADD,
    D3DTOP_MODULATE,
    D3DTOP_SELECTARG1,
    D3DTS_PROJECTION,
    D3DTS_VIEW,
    D3DTSS_COLORARG1,
    D3DTSS_COLORARG2,
    D3DTSS_COLOROP,
    D3DXVECTOR3,
    F2DW,
    D3DXCreateSphere,
    D3DXMatrixLookAtLH,
    D3DXMatrixOrthoLH,
    D3DXMatrixPerspectiveFovLH,
    IDirect3DDevice9,
)
from d3d9emu.backends.reference.vertex import LightingBreakdown, light_vertices
from d3d9emu.ffp.constants import FFConstants, LightConstants
from d3d9emu.ffp.key import LIGHT_GROUPS, ShaderKey
from d3d9emu.lab.explain import AlphaTest, PixelExplanation, StageArgument, VertexLighting

BACKENDS = ["gl", "reference"]
QUAD_VERTEX = np.dtype([("position", "<f4", (3,)), ("diffuse", "<u4")])


def _light(kind: int, diffuse: tuple[float, float, float], **fields: float) -> D3DLIGHT9:
    light = D3DLIGHT9()
    light.Type = kind
    light.Diffuse = D3DCOLORVALUE(*diffuse, 1.0)
    light.Specular = D3DCOLORVALUE(0.25, 0.25, 0.25, 1.0)
    light.Ambient = D3DCOLORVALUE(0.05, 0.04, 0.03, 1.0)
    light.Range = 100.0
    light.Attenuation0 = 1.0
    for name, value in fields.items():
        setattr(light, name, value)
    return light


def _lit_sphere(backend: str, setup: Callable[[IDirect3DDevice9], object] | None = None) -> IDirect3DDevice9:
    """A sphere lit by a directional, a point and a spot light, with specular, ambient and emissive."""
    device = make_device(64, 64, backend=backend)
    device.emu.record_explanations = True
    eye, at, up = D3DXVECTOR3(0, 0, -3), D3DXVECTOR3(0, 0, 0), D3DXVECTOR3(0, 1, 0)
    device.SetTransform(D3DTS_VIEW, D3DXMatrixLookAtLH(None, eye, at, up))
    device.SetTransform(D3DTS_PROJECTION, D3DXMatrixPerspectiveFovLH(None, 0.9, 1.0, 0.5, 10.0))
    material = D3DMATERIAL9()
    material.Diffuse = D3DCOLORVALUE(0.5, 0.45, 0.3, 1.0)
    material.Ambient = D3DCOLORVALUE(0.4, 0.4, 0.4, 1.0)
    material.Specular = D3DCOLORVALUE(1.0, 1.0, 1.0, 1.0)
    material.Emissive = D3DCOLORVALUE(0.05, 0.0, 0.02, 1.0)
    material.Power = 12.0
    device.SetMaterial(material)
    directional = _light(D3DLIGHT_DIRECTIONAL, (0.2, 0.3, 0.5))
    directional.Direction.x, directional.Direction.z = -1.0, 1.0
    point = _light(D3DLIGHT_POINT, (0.8, 0.8, 0.7), Attenuation0=0.5, Attenuation1=0.2)
    point.Position.x, point.Position.y, point.Position.z = 1.5, 1.5, -2.0
    spot = _light(D3DLIGHT_SPOT, (0.4, 0.2, 0.2), Theta=0.4, Phi=1.2, Falloff=1.0)
    spot.Position.x, spot.Position.y, spot.Position.z = -0.5, 0.3, -2.5
    spot.Direction.x, spot.Direction.y, spot.Direction.z = 0.2, -0.1, 1.0
    for index, light in ((0, point), (2, directional), (5, spot)):
        device.SetLight(index, light)
        device.LightEnable(index, 1)
    device.SetRenderState(D3DRS_LIGHTING, 1)
    device.SetRenderState(D3DRS_SPECULARENABLE, 1)
    device.SetRenderState(D3DRS_AMBIENT, 0xFF181818)
    if setup is not None:
        setup(device)
    sphere = D3DXCreateSphere(device, 1.0, 24, 12)
    device.Clear(0, None, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xFF102030, 1.0, 0)
    device.BeginScene()
    sphere.DrawSubset(0)
    device.EndScene()
    return device


def _read_back(device: IDirect3DDevice9, x: int, y: int) -> tuple[int, ...]:
    return tuple(int(v) for v in device.GetBackBuffer(0, 0, 0).to_array()[y, x])


def _inner_pixel(device: IDirect3DDevice9) -> PixelExplanation:
    """An explained pixel well inside its triangle (every weight at least 0.15), near the centre."""
    for radius in range(12):
        for y in range(32 - radius, 33 + radius):
            for x in range(32 - radius, 33 + radius):
                e = device.emu.explain_pixel(x, y)
                if min(e.weights) >= 0.15:
                    return e
    raise AssertionError("no pixel lies well inside a triangle")


def _check_sums(lighting: VertexLighting) -> None:
    sum0, sum1 = lighting.unclamped()
    np.testing.assert_allclose(np.clip(sum0, 0.0, 1.0), lighting.color0[:3], atol=1e-12)
    np.testing.assert_allclose(np.clip(sum1, 0.0, 1.0), lighting.color1[:3], atol=1e-12)


@pytest.mark.parametrize("backend", BACKENDS)
def test_lit_sphere_pixel_is_explained(backend: str) -> None:
    device = _lit_sphere(backend)
    e = _inner_pixel(device)
    assert e.color == _read_back(device, e.x, e.y)
    assert (e.draw, e.primitive_type, len(e.vertices)) == (0, 4, 3)
    assert sum(e.weights) == pytest.approx(1.0, abs=1e-12)
    assert sum(e.screen_weights) == pytest.approx(1.0, abs=1e-12)
    # Every light of the scene is in each vertex's breakdown, under its D3D9 index and type.
    for lighting in e.vertex_lighting:
        assert lighting.lit
        assert [(c.light, c.type) for c in lighting.lights] == [(2, "directional"), (0, "point"), (5, "spot")]
        _check_sums(lighting)
    assert any(c.specular[0] > 0.0 for v in e.vertex_lighting for c in v.lights)
    # The weights reproduce the interpolated colours and, within 1/255, the pixel as rendered.
    weights = np.array(e.weights)
    color0 = weights @ np.array([v.color0 for v in e.vertex_lighting])
    color1 = weights @ np.array([v.color1 for v in e.vertex_lighting])
    np.testing.assert_allclose(color0, e.color0, atol=1e-12)
    np.testing.assert_allclose(color1, e.color1, atol=1e-12)
    rgb = np.clip(color0[:3] + color1[:3], 0.0, 1.0)
    assert rgb.max() < 0.98  # not saturated, so that the check below means something
    assert np.abs(rgb - np.array(e.color[:3]) / 255.0).max() <= 1.0 / 255.0
    assert np.abs(np.array(e.difference[:3])).max() <= 1.0
    assert e.computed8 == e.reference_color


@pytest.mark.parametrize("backend", BACKENDS)
def test_every_covered_pixel_matches_the_read_back(backend: str) -> None:
    device = _lit_sphere(backend)
    image = device.GetBackBuffer(0, 0, 0).to_array()
    explainer = device.emu.explainer
    assert explainer is not None
    explained = 0
    for y in range(0, 64, 3):
        for x in range(0, 64, 3):
            if explainer.owner.primitive[y, x] < 0:
                continue
            e = device.emu.explain_pixel(x, y)
            assert e.color == tuple(int(v) for v in image[y, x])
            assert np.abs(np.array(e.difference[:3])).max() <= 1.5
            explained += 1
    assert explained > 50


def _quads(backend: str, zfunc: int | None) -> IDirect3DDevice9:
    """A near green quad drawn first, then a far red one over the same pixels."""
    device = make_device(32, 32, backend=backend)
    device.emu.record_explanations = True
    device.SetRenderState(D3DRS_LIGHTING, 0)
    device.SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE)
    if zfunc is not None:
        device.SetRenderState(D3DRS_ZFUNC, zfunc)
    device.SetFVF(D3DFVF_XYZ | D3DFVF_DIFFUSE)
    device.SetTransform(D3DTS_PROJECTION, D3DXMatrixOrthoLH(2, 2, 0, 1))
    device.Clear(0, None, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xFF000000, 1.0, 0)
    device.BeginScene()
    for x0, z, color in ((-0.8, 0.2, 0xFF00FF00), (-0.5, 0.6, 0xFFFF0000)):
        quad = np.zeros(4, QUAD_VERTEX)
        quad["position"] = [(x0, -0.8, z), (x0, 0.8, z), (x0 + 1.2, -0.8, z), (x0 + 1.2, 0.8, z)]
        quad["diffuse"] = color
        device.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, quad, QUAD_VERTEX.itemsize)
    device.EndScene()
    return device


@pytest.mark.parametrize("backend", BACKENDS)
def test_the_depth_test_decides_the_owner(backend: str) -> None:
    device = _quads(backend, None)
    front = device.emu.explain_pixel(12, 16)  # both quads cover it: the near one wins
    assert front.draw == 0 and front.color[:3] == (0, 255, 0)
    assert not front.vertex_lighting[0].lit
    only_far = device.emu.explain_pixel(26, 16)
    assert only_far.draw == 1 and only_far.color[:3] == (255, 0, 0)
    assert front.color == _read_back(device, 12, 16)


@pytest.mark.parametrize("backend", BACKENDS)
def test_zfunc_always_gives_the_later_draw(backend: str) -> None:
    device = _quads(backend, D3DCMP_ALWAYS)
    e = device.emu.explain_pixel(12, 16)
    assert e.draw == 1 and e.color[:3] == (255, 0, 0)
    assert e.primitive in (0, 1)
    assert e.color == _read_back(device, 12, 16)


def test_clear_resets_the_owner() -> None:
    device = _quads("reference", None)
    device.Clear(1, [D3DRECT(0, 0, 16, 32)], D3DCLEAR_TARGET, 0xFF0000FF, 1.0, 0)
    with pytest.raises(ValueError, match="no recorded primitive covers pixel"):
        device.emu.explain_pixel(12, 16)
    assert device.emu.explain_pixel(20, 16).draw == 0
    with pytest.raises(ValueError, match="outside"):
        device.emu.explain_pixel(32, 0)


def test_recording_is_off_by_default_and_creates_nothing() -> None:
    device = make_device(32, 32, backend="reference")
    assert device.emu.record_explanations is False
    device.SetRenderState(D3DRS_LIGHTING, 0)
    device.SetFVF(D3DFVF_XYZ | D3DFVF_DIFFUSE)
    device.Clear(0, None, D3DCLEAR_TARGET, 0xFF000000, 1.0, 0)
    device.BeginScene()
    quad = np.zeros(4, QUAD_VERTEX)
    quad["position"] = [(-1, -1, 0.5), (-1, 1, 0.5), (1, -1, 0.5), (1, 1, 0.5)]
    device.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, quad, QUAD_VERTEX.itemsize)
    device.EndScene()
    assert device.emu.explainer is None, "an Explainer was made with recording off"
    assert device.emu.observers == []
    with pytest.raises(ValueError, match="record_explanations"):
        device.emu.explain_pixel(16, 16)


def test_flat_shading_takes_the_first_vertex() -> None:
    device = _lit_sphere("reference", lambda d: d.SetRenderState(D3DRS_SHADEMODE, D3DSHADE_FLAT))
    e = _inner_pixel(device)
    first = e.vertex_lighting[0]
    np.testing.assert_allclose(e.color0, first.color0, atol=1e-12)
    np.testing.assert_allclose(e.color1, first.color1, atol=1e-12)
    assert e.color == _read_back(device, e.x, e.y)


def _fog(device: IDirect3DDevice9) -> None:
    device.SetRenderState(D3DRS_FOGENABLE, 1)
    device.SetRenderState(D3DRS_FOGCOLOR, 0xFF00FF00)
    device.SetRenderState(D3DRS_FOGVERTEXMODE, D3DFOG_LINEAR)
    device.SetRenderState(D3DRS_FOGSTART, F2DW(1.5))
    device.SetRenderState(D3DRS_FOGEND, F2DW(4.0))


@pytest.mark.parametrize("backend", BACKENDS)
def test_fog_is_explained(backend: str) -> None:
    device = _lit_sphere(backend, _fog)
    e = _inner_pixel(device)
    assert e.fog is not None and 0.0 < e.fog < 1.0
    assert e.fog_color == (0.0, 1.0, 0.0)
    fogged = e.fog * np.array(e.before_fog[:3]) + (1.0 - e.fog) * np.array(e.fog_color)
    np.testing.assert_allclose(np.clip(fogged, 0.0, 1.0), e.computed[:3], atol=1e-12)
    assert e.color == _read_back(device, e.x, e.y)


def test_per_pixel_lighting_is_broken_down_at_the_pixel() -> None:
    device = _lit_sphere("reference", lambda d: setattr(d.emu, "per_pixel_lighting", True))
    e = _inner_pixel(device)
    assert e.pixel_lighting is not None and e.pixel_lighting.vertex == -1
    _check_sums(e.pixel_lighting)
    assert e.color0 == e.pixel_lighting.color0
    assert e.color == _read_back(device, e.x, e.y)


def test_the_printout_is_a_readable_table() -> None:
    device = _lit_sphere("reference")
    e = _inner_pixel(device)
    text = str(e)
    assert text.startswith(f"Pixel ({e.x}, {e.y}): draw 0, triangle {e.primitive} of a D3DPT_TRIANGLELIST")
    for part in (
        "light 0 (point)",
        "light 2 (directional)",
        "light 5 (spot)",
        "N.L",
        "N.H",
        "attenuation",
        "spot",
        "emissive",
        "global ambient",
        "fog factor off",
        "color: read back (8-bit)",
    ):
        assert part in text
    assert " ".join(str(v) for v in e.color) in " ".join(text.split())


# --- the breakdown of light_vertices itself -----------------------------------------------------------
def _constants(lights: list[LightConstants]) -> FFConstants:
    return FFConstants(
        world_view=np.eye(4),
        world_view_projection=np.eye(4),
        projection=np.eye(4),
        normal_matrix=np.eye(3),
        viewport=np.array([0.0, 0.0, 64.0, 64.0]),
        depth_range=np.array([0.0, 1.0]),
        material_diffuse=np.array([0.9, 0.6, 0.3, 0.5]),
        material_ambient=np.array([0.5, 0.5, 0.5, 1.0]),
        material_specular=np.array([1.0, 0.8, 0.6, 1.0]),
        material_emissive=np.array([0.1, 0.0, 0.05, 1.0]),
        material_power=8.0,
        global_ambient=np.array([0.1, 0.1, 0.1, 1.0]),
        fog_color=np.zeros(4),
        fog_start=0.0,
        fog_end=1.0,
        fog_density=1.0,
        alpha_ref=0.0,
        alpha_func=D3DCMP_ALWAYS,
        **{group: [light for light in lights if light.type == kind] for group, kind in LIGHT_GROUPS},
    )


def _light_constants(kind: int, rng: np.random.Generator) -> LightConstants:
    direction = rng.normal(size=3)
    direction /= np.linalg.norm(direction)
    return LightConstants(
        type=kind,
        diffuse=np.append(rng.uniform(-0.2, 1.0, 3), 1.0),
        specular=np.append(rng.uniform(0.0, 1.0, 3), 1.0),
        ambient=np.append(rng.uniform(0.0, 0.3, 3), 1.0),
        position=rng.normal(size=3) * 2.0,
        direction_to_light=-direction,
        spot_direction=direction,
        range=3.0,
        attenuation=np.array([0.5, 0.3, 0.1]),
        falloff=2.0,
        cos_half_theta=0.9,
        cos_half_phi=0.3,
    )


@pytest.mark.parametrize(
    "terms",
    [
        frozenset({"ambient", "diffuse", "specular", "emissive"}),
        frozenset({"diffuse", "specular"}),
        frozenset({"ambient", "emissive"}),
    ],
)
def test_light_vertices_breakdown_sums_to_the_colours(terms: frozenset[str]) -> None:
    rng = np.random.default_rng(5)
    kinds = (D3DLIGHT_POINT, D3DLIGHT_SPOT, D3DLIGHT_DIRECTIONAL, D3DLIGHT_POINT, D3DLIGHT_SPOT)
    lights = [_light_constants(kind, rng) for kind in kinds]
    constants = _constants(lights)
    key = ShaderKey(
        lighting=True,
        has_normal=True,
        specular=True,
        normalize_normals=True,
        local_viewer=True,
        directional_lights=1,
        point_lights=2,
        spot_lights=2,
        lighting_terms=terms,
    )
    n = 200
    positions = rng.normal(size=(n, 3))
    normals = rng.normal(size=(n, 3))
    diffuse, specular = np.ones((n, 4)), np.zeros((n, 4))
    plain = light_vertices(key, constants, positions, normals, diffuse, specular)
    breakdown = LightingBreakdown()
    color0, color1 = light_vertices(
        key, constants, positions, normals, diffuse, specular, breakdown=breakdown
    )
    # The breakdown changes nothing of the result, bit for bit.
    np.testing.assert_array_equal(plain[0], color0)
    np.testing.assert_array_equal(plain[1], color1)
    in_group_order = [D3DLIGHT_DIRECTIONAL, D3DLIGHT_POINT, D3DLIGHT_POINT, D3DLIGHT_SPOT, D3DLIGHT_SPOT]
    assert [share.type for share in breakdown.lights] == in_group_order
    assert breakdown.emissive is not None and breakdown.global_ambient is not None
    sum0 = breakdown.emissive + breakdown.global_ambient
    sum1 = np.zeros((n, 3))
    for share in breakdown.lights:
        assert share.ambient is not None and share.diffuse is not None and share.specular is not None
        sum0 = sum0 + share.ambient + share.diffuse
        sum1 = sum1 + share.specular
    np.testing.assert_allclose(np.clip(sum0, 0.0, 1.0), color0[:, :3], atol=1e-12)
    np.testing.assert_allclose(np.clip(sum1, 0.0, 1.0), color1[:, :3], atol=1e-12)
    beyond = [share for share in breakdown.lights if share.distance is not None]
    assert all(np.all(share.attenuation[share.distance > 3.0] == 0.0) for share in beyond)


def test_a_full_clear_drops_earlier_frames() -> None:
    device = _quads("reference", None)
    for _ in range(3):
        device.Clear(0, None, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xFF000000, 1.0, 0)
        device.BeginScene()
        quad = np.zeros(4, QUAD_VERTEX)
        quad["position"] = [(-1, -1, 0.5), (-1, 1, 0.5), (1, -1, 0.5), (1, 1, 0.5)]
        quad["diffuse"] = 0xFF0000FF
        device.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, quad, QUAD_VERTEX.itemsize)
        device.EndScene()
    explainer = device.emu.explainer
    assert explainer is not None and explainer.draws_recorded == 5
    e = device.emu.explain_pixel(3, 3)
    assert e.draw == 4 and e.color[:3] == (0, 0, 255)
    assert explainer.draws_kept == 1


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("fill", [D3DFILL_WIREFRAME, D3DFILL_POINT])
def test_wireframe_and_point_fill_are_explained(backend: str, fill: int) -> None:
    device = _lit_sphere(backend, lambda d: d.SetRenderState(D3DRS_FILLMODE, fill))
    explainer = device.emu.explainer
    assert explainer is not None
    ys, xs = np.nonzero(explainer.owner.primitive >= 0)
    assert xs.size > 10
    for x, y in list(zip(xs.tolist(), ys.tolist(), strict=True))[:: max(xs.size // 15, 1)]:
        e = device.emu.explain_pixel(x, y)
        assert e.fill == fill and len(e.vertices) == 3
        assert sum(e.weights) == pytest.approx(1.0, abs=1e-12)
        assert e.color == _read_back(device, x, y)
        assert e.computed8 == e.reference_color


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("primitive_type", [D3DPT_POINTLIST, D3DPT_LINELIST, D3DPT_LINESTRIP])
def test_points_and_lines_are_explained(backend: str, primitive_type: int) -> None:
    device = make_device(32, 32, backend=backend)
    device.emu.record_explanations = True
    device.SetRenderState(D3DRS_LIGHTING, 0)
    device.SetFVF(D3DFVF_XYZ | D3DFVF_DIFFUSE)
    device.SetTransform(D3DTS_PROJECTION, D3DXMatrixOrthoLH(2, 2, 0, 1))
    device.Clear(0, None, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xFF000000, 1.0, 0)
    vertices = np.zeros(4, QUAD_VERTEX)
    vertices["position"] = [(-0.7, -0.6, 0.5), (0.6, 0.5, 0.5), (-0.5, 0.7, 0.5), (0.7, -0.3, 0.5)]
    vertices["diffuse"] = [0xFFFF0000, 0xFF00FF00, 0xFF0000FF, 0xFFFFFFFF]
    count = {D3DPT_POINTLIST: 4, D3DPT_LINELIST: 2, D3DPT_LINESTRIP: 3}[primitive_type]
    device.BeginScene()
    device.DrawPrimitiveUP(primitive_type, count, vertices, QUAD_VERTEX.itemsize)
    device.EndScene()
    explainer = device.emu.explainer
    assert explainer is not None
    ys, xs = np.nonzero(explainer.owner.primitive >= 0)
    assert xs.size >= 4
    for x, y in zip(xs.tolist(), ys.tolist(), strict=True):
        e = device.emu.explain_pixel(x, y)
        assert len(e.vertices) == (1 if primitive_type == D3DPT_POINTLIST else 2)
        assert sum(e.weights) == pytest.approx(1.0, abs=1e-12)
        assert e.color == _read_back(device, x, y)
        assert e.computed8 == e.reference_color


# --- the texture cascade ----------------------------------------------------------------------------
TEXTURED_VERTEX = np.dtype([("position", "<f4", (4,)), ("diffuse", "<u4"), ("uv", "<f4", (2,))])
DIFFUSE = 0xFFCC6633  # (0.8, 0.4, 0.2, 1.0)
TFACTOR = 0xFF2040C0  # (32, 64, 192) / 255


def _texel(i: int, j: int) -> int:
    """The A8R8G8B8 texel (i, j) of the 4x4 test texture: r 40 + 40 i, g 50 + 50 j, b 200, a 128 + 20 i."""
    return ((128 + 20 * i) << 24) | ((40 + 40 * i) << 16) | ((50 + 50 * j) << 8) | 200


def _texture(device: IDirect3DDevice9, size: int = 4, levels: int = 1) -> Any:
    texture = device.CreateTexture(size, size, levels, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, None)
    for level in range(levels):
        n = max(size >> level, 1)
        texels = np.array([[_texel(i, j) + 16 * level for i in range(n)] for j in range(n)], dtype="<u4")
        locked = texture.LockRect(level, None, 0)
        locked.pBits[:n, : 4 * n] = texels.view(np.uint8).reshape(n, 4 * n)
        texture.UnlockRect(level)
    return texture


def _two_stage_cascade(backend: str, filter_: int = D3DTEXF_POINT, uv1: float = 1.0) -> IDirect3DDevice9:
    """A 32x32 XYZRHW quad with the 4x4 texture over it (8 pixels a texel): stage 0 MODULATE of the
    texture and the diffuse colour, stage 1 ADD of TFACTOR."""
    device = make_device(32, 32, backend=backend)
    device.emu.record_explanations = True
    device.SetRenderState(D3DRS_LIGHTING, 0)
    device.SetRenderState(D3DRS_TEXTUREFACTOR, TFACTOR)
    device.SetTexture(0, _texture(device, levels=1 if uv1 == 1.0 else 3))
    device.SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_MODULATE)
    device.SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TEXTURE)
    device.SetTextureStageState(0, D3DTSS_COLORARG2, D3DTA_DIFFUSE)
    device.SetTextureStageState(1, D3DTSS_COLOROP, D3DTOP_ADD)
    device.SetTextureStageState(1, D3DTSS_COLORARG1, D3DTA_CURRENT)
    device.SetTextureStageState(1, D3DTSS_COLORARG2, D3DTA_TFACTOR)
    for state in (D3DSAMP_MAGFILTER, D3DSAMP_MINFILTER, D3DSAMP_MIPFILTER):
        device.SetSamplerState(0, state, filter_)
    quad = np.zeros(4, TEXTURED_VERTEX)
    lo, hi = -0.5, 31.5
    quad["position"] = [(lo, lo, 0.5, 1), (hi, lo, 0.5, 1), (lo, hi, 0.5, 1), (hi, hi, 0.5, 1)]
    quad["diffuse"] = DIFFUSE
    quad["uv"] = [(0, 0), (uv1, 0), (0, uv1), (uv1, uv1)]
    device.SetFVF(D3DFVF_XYZRHW | D3DFVF_DIFFUSE | D3DFVF_TEX1)
    device.Clear(0, None, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xFF000000, 1.0, 0)
    device.BeginScene()
    device.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, quad, TEXTURED_VERTEX.itemsize)
    device.EndScene()
    return device


def _by_source(arguments: tuple[StageArgument, ...]) -> dict[str, tuple[float, ...]]:
    return {a.source: a.value for a in arguments}


@pytest.mark.parametrize("backend", BACKENDS)
def test_two_stage_cascade_is_explained_stage_by_stage(backend: str) -> None:
    device = _two_stage_cascade(backend)
    # Pixel (12, 20) samples at u = 12.5 / 32, v = 20.5 / 32: texel (1, 2) of the 4x4 texture (POINT).
    stages = device.emu.stage_outputs(12, 20)
    assert stages == device.emu.explain_pixel(12, 20).stages
    assert [s.stage for s in stages] == [0, 1]
    first, second = stages
    texel = np.array([80, 150, 200, 148]) / 255.0
    diffuse = np.array([0.8, 0.4, 0.2, 1.0])
    tfactor = np.array([32, 64, 192, 255]) / 255.0
    # Stage 0: MODULATE(TEXTURE, DIFFUSE) on rgb, SELECTARG1(TEXTURE) on alpha (D3D9's defaults).
    ops = (first.color_op, first.alpha_op, first.target)
    assert ops == ("D3DTOP_MODULATE", "D3DTOP_SELECTARG1", "D3DTA_CURRENT")
    assert first.texture == "TEX2D"
    np.testing.assert_allclose(first.texcoords, (12.5 / 32, 20.5 / 32, 0.0, 1.0), atol=1e-6)
    assert [(t.level, t.x, t.y, t.weight) for t in first.texels] == [(0, 1, 2, 1.0)]
    np.testing.assert_allclose(first.texels[0].value, texel, atol=1e-12)
    np.testing.assert_allclose(first.sample, texel, atol=1e-12)
    color_args = _by_source(first.color_args)
    assert set(color_args) == {"D3DTA_TEXTURE", "D3DTA_DIFFUSE"}
    np.testing.assert_allclose(color_args["D3DTA_TEXTURE"], texel, atol=1e-12)
    np.testing.assert_allclose(color_args["D3DTA_DIFFUSE"], diffuse, atol=1e-12)
    assert [(a.slot, a.source) for a in first.alpha_args] == [("D3DTSS_ALPHAARG1", "D3DTA_TEXTURE")]
    after_first = np.append(texel[:3] * diffuse[:3], texel[3])
    np.testing.assert_allclose(first.result, after_first, atol=1e-12)
    np.testing.assert_allclose(first.current, after_first, atol=1e-12)
    # Stage 1: ADD(CURRENT, TFACTOR); its ALPHAOP DISABLE passes the alpha on.
    assert (second.color_op, second.texture, second.texels, second.sample) == ("D3DTOP_ADD", None, (), None)
    color_args = _by_source(second.color_args)
    assert set(color_args) == {"D3DTA_CURRENT", "D3DTA_TFACTOR"}
    np.testing.assert_allclose(color_args["D3DTA_CURRENT"], after_first, atol=1e-12)
    np.testing.assert_allclose(color_args["D3DTA_TFACTOR"], tfactor, atol=1e-12)
    after_second = np.append(after_first[:3] + tfactor[:3], after_first[3])
    assert after_second.max() < 1.0  # nothing saturates: the sum is what the stage gives
    np.testing.assert_allclose(second.result, after_second, atol=1e-12)
    np.testing.assert_allclose(second.temp, (0.0, 0.0, 0.0, 0.0), atol=0.0)


@pytest.mark.parametrize("backend", BACKENDS)
def test_explained_cascade_colour_is_the_rendered_pixel(backend: str) -> None:
    device = _two_stage_cascade(backend)
    e = device.emu.explain_pixel(12, 20)
    assert e.after_stages == e.stages[-1].current
    np.testing.assert_allclose(e.computed, e.after_stages, atol=1e-12)  # no specular, fog or blending
    # (80 * 0.8 + 32, 150 * 0.4 + 64, 200 * 0.2 + 192) = (96, 124, 232) exactly, as 8 bits store it
    assert e.computed8[:3] == (96, 124, 232)
    assert e.color == _read_back(device, 12, 20)
    # GL within 1/255 (float32 products of 8-bit values); the reference exactly
    assert np.abs(np.array(e.color[:3]) - np.array(e.computed8[:3])).max() <= (1 if backend == "gl" else 0)
    assert e.computed8 == e.reference_color


@pytest.mark.parametrize("backend", BACKENDS)
def test_every_textured_pixel_matches_the_read_back(backend: str) -> None:
    """Bilinear, wrapped and trilinear: the explanation reproduces each pixel (GL within the tolerance
    below), and the texels read, weighted, give the filtered sample."""
    # uv 0..12 over 32 pixels on a 4x4 texture: lod log2(1.5), levels 0 and 1 blended 0.415 : 0.585
    for filter_, uv1 in ((D3DTEXF_LINEAR, 1.0), (D3DTEXF_POINT, 3.0), (D3DTEXF_LINEAR, 12.0)):
        device = _two_stage_cascade(backend, filter_, uv1)
        image = device.GetBackBuffer(0, 0, 0).to_array()
        for y in range(1, 32, 5):
            for x in range(1, 32, 5):
                e = device.emu.explain_pixel(x, y)
                assert e.color == tuple(int(v) for v in image[y, x])
                assert np.abs(np.array(e.difference[:3])).max() <= (2.5 if backend == "gl" else 0.5)
                first = e.stages[0]
                assert first.sample is not None
                weights = np.array([t.weight for t in first.texels])
                assert weights.sum() == pytest.approx(1.0, abs=1e-12)
                filtered = weights @ np.array([t.value for t in first.texels])
                np.testing.assert_allclose(filtered, first.sample, atol=1e-12)
                if uv1 == 12.0:
                    assert first.lod == pytest.approx(np.log2(1.5), abs=1e-9)
                    assert {t.level for t in first.texels} == {0, 1}


def test_minified_stage_reads_the_level_its_lod_selects() -> None:
    # uv 0..3 over 32 pixels on a 4x4 texture: 12 texels across 32 pixels, rho = 0.375, magnified
    # (lod < 0) on level 0; uv 0..16 instead: 64 texels across 32 pixels, lod 1: level 1 (POINT mip).
    device = _two_stage_cascade("reference", D3DTEXF_POINT, 3.0)
    first = device.emu.stage_outputs(9, 9)[0]
    assert first.lod == pytest.approx(np.log2(12 / 32), abs=1e-9)
    assert {t.level for t in first.texels} == {0}
    device = _two_stage_cascade("reference", D3DTEXF_POINT, 16.0)
    first = device.emu.stage_outputs(9, 9)[0]
    assert first.lod == pytest.approx(1.0, abs=1e-9)
    assert {t.level for t in first.texels} == {1}


def test_a_later_lock_does_not_change_the_explanation() -> None:
    device = _two_stage_cascade("reference")
    before = device.emu.explain_pixel(12, 20)
    texture = device.GetTexture(0)
    locked = texture.LockRect(0, None, 0)
    locked.pBits[...] = 0
    texture.UnlockRect(0)
    after = device.emu.explain_pixel(12, 20)
    assert after.stages == before.stages and after.computed == before.computed


def test_the_printout_shows_the_stages() -> None:
    device = _two_stage_cascade("reference")
    text = str(device.emu.explain_pixel(12, 20))
    for part in (
        "texture stages",
        "stage 0: colour D3DTOP_MODULATE, alpha D3DTOP_SELECTARG1 -> D3DTA_CURRENT",
        "texel (1, 2) level 0, weight 1.0000",
        "COLORARG1 D3DTA_",
        "stage 1: colour D3DTOP_ADD",
        "D3DTA_TFACTOR",
        "after the stages (CURRENT)",
    ):
        assert part in text, part
    assert "texture stages" not in str(_quads("reference", None).emu.explain_pixel(12, 16))


def test_specular_and_alpha_test_after_the_stages() -> None:
    def setup(device: IDirect3DDevice9) -> None:
        device.SetRenderState(D3DRS_ALPHATESTENABLE, 1)
        device.SetRenderState(D3DRS_ALPHAFUNC, D3DCMP_GREATEREQUAL)
        device.SetRenderState(D3DRS_ALPHAREF, 0x10)
        device.SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1)
        device.SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TFACTOR)
        device.SetRenderState(D3DRS_TEXTUREFACTOR, 0x80402010)

    device = _lit_sphere("reference", setup)
    e = _inner_pixel(device)
    assert [s.color_op for s in e.stages] == ["D3DTOP_SELECTARG1"]
    assert e.specular_added == e.color1[:3]
    np.testing.assert_allclose(e.before_fog[:3], np.array(e.after_stages[:3]) + e.color1[:3], atol=1e-12)
    assert e.alpha_test == AlphaTest("D3DCMP_GREATEREQUAL", 255, 0x10, True)  # the material's alpha 1
    assert "alpha test: alpha 255 D3DCMP_GREATEREQUAL ALPHAREF 16: passes" in str(e)
