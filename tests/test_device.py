"""The Device API: D3D9 defaults, struct copy semantics, validation and HRESULTs (no images needed)."""

from __future__ import annotations

import numpy as np
import pytest
from helpers import make_device

from d3d9emu import (
    D3D_OK,
    D3DCLEAR_TARGET,
    D3DCLEAR_ZBUFFER,
    D3DCOLORVALUE,
    D3DCULL_CCW,
    D3DERR_INVALIDCALL,
    D3DERR_NOTFOUND,
    D3DFMT_INDEX16,
    D3DFMT_X8R8G8B8,
    D3DFVF_DIFFUSE,
    D3DFVF_NORMAL,
    D3DFVF_XYZ,
    D3DLIGHT9,
    D3DLIGHT_DIRECTIONAL,
    D3DLIGHT_POINT,
    D3DMATERIAL9,
    D3DMCS_COLOR1,
    D3DMCS_COLOR2,
    D3DMCS_MATERIAL,
    D3DPOOL_DEFAULT,
    D3DPOOL_MANAGED,
    D3DPOOL_SYSTEMMEM,
    D3DPT_TRIANGLELIST,
    D3DRS_AMBIENT,
    D3DRS_AMBIENTMATERIALSOURCE,
    D3DRS_COLORVERTEX,
    D3DRS_CULLMODE,
    D3DRS_DIFFUSEMATERIALSOURCE,
    D3DRS_FOGDENSITY,
    D3DRS_FOGEND,
    D3DRS_FOGSTART,
    D3DRS_LIGHTING,
    D3DRS_LOCALVIEWER,
    D3DRS_SPECULARENABLE,
    D3DRS_SPECULARMATERIALSOURCE,
    D3DRS_ZENABLE,
    D3DRS_ZFUNC,
    D3DTS_PROJECTION,
    D3DTS_VIEW,
    D3DTS_WORLD,
    D3DVIEWPORT9,
    D3DXMATRIX,
    F2DW,
    FAILED,
    D3DError,
    D3DXMatrixScaling,
    D3DXMatrixTranslation,
)


def test_render_state_defaults_are_d3d9s(device) -> None:
    assert device.GetRenderState(D3DRS_LIGHTING) == 1
    assert device.GetRenderState(D3DRS_CULLMODE) == D3DCULL_CCW
    assert device.GetRenderState(D3DRS_ZFUNC) == 4  # D3DCMP_LESSEQUAL
    assert device.GetRenderState(D3DRS_AMBIENT) == 0
    assert device.GetRenderState(D3DRS_SPECULARENABLE) == 0
    assert device.GetRenderState(D3DRS_COLORVERTEX) == 1
    assert device.GetRenderState(D3DRS_LOCALVIEWER) == 1
    assert device.GetRenderState(D3DRS_DIFFUSEMATERIALSOURCE) == D3DMCS_COLOR1
    assert device.GetRenderState(D3DRS_SPECULARMATERIALSOURCE) == D3DMCS_COLOR2
    assert device.GetRenderState(D3DRS_AMBIENTMATERIALSOURCE) == D3DMCS_MATERIAL
    assert device.GetRenderState(D3DRS_FOGSTART) == F2DW(0.0)
    assert device.GetRenderState(D3DRS_FOGEND) == F2DW(1.0)
    assert device.GetRenderState(D3DRS_FOGDENSITY) == F2DW(1.0)


def test_zenable_default_follows_auto_depth_stencil() -> None:
    with_depth, without_depth = make_device(), make_device(depth=False)
    assert with_depth.GetRenderState(D3DRS_ZENABLE) == 1
    assert without_depth.GetRenderState(D3DRS_ZENABLE) == 0


def test_transforms_default_to_identity_and_round_to_float32(device) -> None:
    for state in (D3DTS_WORLD, D3DTS_VIEW, D3DTS_PROJECTION):
        m = device.GetTransform(state)
        assert [m.m[i][j] for i in range(4) for j in range(4)] == list(np.eye(4).reshape(-1))
    device.SetTransform(D3DTS_WORLD, D3DXMatrixTranslation(0.1, 0, 0))
    assert device.GetTransform(D3DTS_WORLD)._41 == float(np.float32(0.1))


def test_multiply_transform_applies_the_given_matrix_first(device) -> None:
    device.SetTransform(D3DTS_WORLD, D3DXMatrixTranslation(1, 2, 3))
    device.MultiplyTransform(D3DTS_WORLD, D3DXMatrixScaling(2, 2, 2))
    m = device.GetTransform(D3DTS_WORLD)
    # row vectors: v * (S * T) scales, then translates
    assert (m._11, m._41, m._42, m._43) == (2.0, 1.0, 2.0, 3.0)


def test_set_transform_rejects_an_undefined_state(device) -> None:
    # D3D9: Windows returns D3DERR_INVALIDCALL (the oracle's Wine crashes instead; its README).
    with pytest.raises(D3DError, match="State 4 is not a D3DTRANSFORMSTATETYPE") as error:
        device.SetTransform(4, D3DXMATRIX())
    assert error.value.hr == D3DERR_INVALIDCALL


def test_set_material_and_set_light_copy_the_struct(device) -> None:
    material = D3DMATERIAL9(Diffuse=D3DCOLORVALUE(1, 0, 0, 1), Power=5)
    device.SetMaterial(material)
    material.Diffuse.r = 0.25
    assert device.GetMaterial().Diffuse.r == 1.0
    light = D3DLIGHT9(Type=D3DLIGHT_POINT, Range=10, Attenuation0=1)
    device.SetLight(3, light)
    light.Range = 1
    assert device.GetLight(3).Range == 10.0


def test_light_enable_on_an_index_never_set_installs_the_default_light(device) -> None:
    assert device.LightEnable(7, 1) == D3D_OK
    light = device.GetLight(7)
    assert light.Type == D3DLIGHT_DIRECTIONAL
    assert (light.Diffuse.r, light.Diffuse.g, light.Diffuse.b, light.Diffuse.a) == (1.0, 1.0, 1.0, 0.0)
    assert (light.Direction.x, light.Direction.y, light.Direction.z) == (0.0, 0.0, 1.0)
    assert (light.Specular.r, light.Ambient.r, light.Range) == (0.0, 0.0, 0.0)


def test_get_light_enable_returns_128(device) -> None:
    device.LightEnable(0, 1)
    assert device.GetLightEnable(0) == 128
    device.LightEnable(0, 0)
    assert device.GetLightEnable(0) == 0


def test_get_light_of_an_index_never_set_fails(device) -> None:
    with pytest.raises(D3DError) as error:
        device.GetLight(12)
    assert error.value.hr == D3DERR_INVALIDCALL


def test_set_light_rejects_type_0_and_negative_point_attenuation(device) -> None:
    with pytest.raises(D3DError, match="Type 0"):
        device.SetLight(0, D3DLIGHT9())
    with pytest.raises(D3DError, match="Attenuation1"):
        device.SetLight(0, D3DLIGHT9(Type=D3DLIGHT_POINT, Attenuation1=-1))
    # directional lights ignore attenuation, so a negative one is accepted (oracle: setlight_validation)
    assert device.SetLight(0, D3DLIGHT9(Type=D3DLIGHT_DIRECTIONAL, Attenuation0=-1)) == D3D_OK


def test_errors_return_gives_the_hresult_and_changes_nothing() -> None:
    device = make_device(errors="return")
    good = D3DLIGHT9(Type=D3DLIGHT_POINT, Range=5, Attenuation0=1)
    assert device.SetLight(1, good) == D3D_OK
    hr = device.SetLight(1, D3DLIGHT9(Type=D3DLIGHT_POINT, Range=9, Attenuation2=-3))
    assert hr == D3DERR_INVALIDCALL and FAILED(hr)
    assert device.GetLight(1).Range == 5.0
    assert device.DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, np.zeros(9, np.float32), 12) == D3DERR_INVALIDCALL


def test_error_messages_name_method_argument_and_value(device) -> None:
    with pytest.raises(D3DError) as error:
        device.SetRenderState(D3DRS_FOGSTART, 0.5)
    text = str(error.value)
    assert "SetRenderState" in text and "Value" in text and "0.5" in text and "F2DW" in text
    assert "0x8876086C" in text


def test_scene_brackets(device) -> None:
    with pytest.raises(D3DError, match="outside BeginScene"):
        device.SetFVF(D3DFVF_XYZ)
        device.DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, np.zeros(9, np.float32), 12)
    assert device.BeginScene() == D3D_OK
    with pytest.raises(D3DError, match="already"):
        device.BeginScene()
    assert device.EndScene() == D3D_OK
    with pytest.raises(D3DError, match="without BeginScene"):
        device.EndScene()


def test_clear_zbuffer_without_a_depth_buffer_fails() -> None:
    device = make_device(depth=False)
    assert device.Clear(0, None, D3DCLEAR_TARGET, 0xFF102030, 1.0, 0) == D3D_OK
    with pytest.raises(D3DError, match="depth stencil"):
        device.Clear(0, None, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0, 1.0, 0)


def test_clear_fills_the_viewport_only(device) -> None:
    device.Clear(0, None, D3DCLEAR_TARGET, 0xFF000000, 1.0, 0)
    device.SetViewport(D3DVIEWPORT9(X=8, Y=16, Width=10, Height=4, MinZ=0, MaxZ=1))
    device.Clear(0, None, D3DCLEAR_TARGET, 0xFF336699, 1.0, 0)
    pixels = device.GetRenderTarget(0).to_array()
    assert pixels[16, 8].tolist() == [0x33, 0x66, 0x99, 255]
    assert pixels[19, 17].tolist() == [0x33, 0x66, 0x99, 255]
    assert pixels[15, 8].tolist() == [0, 0, 0, 255] and pixels[16, 18].tolist() == [0, 0, 0, 255]


def test_viewport_may_reach_beyond_the_render_target(device) -> None:
    """Windows accepts it (Wine's visual.c test_viewport; tests/test_validation.py has the oracle's word)."""
    device.SetViewport(D3DVIEWPORT9(X=60, Y=0, Width=10, Height=10, MinZ=0, MaxZ=1))
    assert (device.GetViewport().X, device.GetViewport().Width) == (60, 10)


def test_vertex_buffer_lock_gives_the_fvf_layout(device) -> None:
    fvf = D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_DIFFUSE
    vb = device.CreateVertexBuffer(3 * 28, 0, fvf, D3DPOOL_MANAGED, None)
    vertices = vb.Lock(0, 0, 0)
    assert vertices.dtype.names == ("position", "normal", "diffuse") and len(vertices) == 3
    vertices[1].position = (1.0, 2.0, 3.0)
    vertices[1].diffuse = 0xFF112233
    vb.Unlock()
    raw = vb.Lock(28, 28, 0)
    assert raw.position.tolist() == [[1.0, 2.0, 3.0]] and int(raw.diffuse[0]) == 0xFF112233
    assert vb.Lock(1, 4, 0).dtype == np.uint8
    with pytest.raises(D3DError, match="exceeds"):
        vb.Lock(80, 8, 0)


def test_create_vertex_buffer_validation(device) -> None:
    with pytest.raises(D3DError, match="Length is 0"):
        device.CreateVertexBuffer(0, 0, D3DFVF_XYZ, D3DPOOL_DEFAULT, None)
    with pytest.raises(D3DError, match="Format"):
        device.CreateIndexBuffer(12, 0, D3DFMT_X8R8G8B8, D3DPOOL_DEFAULT, None)
    ib = device.CreateIndexBuffer(12, 0, D3DFMT_INDEX16, D3DPOOL_DEFAULT, None)
    assert ib.Lock(0, 0, 0).dtype == np.dtype("<u2")


def test_released_objects_are_rejected(device) -> None:
    vb = device.CreateVertexBuffer(36, 0, D3DFVF_XYZ, D3DPOOL_MANAGED, None)
    vb.Release()
    with pytest.raises(D3DError, match="released"):
        vb.Lock(0, 0, 0)


def test_get_render_target_data_needs_a_system_memory_surface(device) -> None:
    rt = device.GetRenderTarget(0)
    wrong_pool = device.CreateOffscreenPlainSurface(64, 64, D3DFMT_X8R8G8B8, D3DPOOL_DEFAULT, None)
    with pytest.raises(D3DError, match="SYSTEMMEM"):
        device.GetRenderTargetData(rt, wrong_pool)
    wrong_size = device.CreateOffscreenPlainSurface(32, 64, D3DFMT_X8R8G8B8, D3DPOOL_SYSTEMMEM, None)
    with pytest.raises(D3DError, match="32x64"):
        device.GetRenderTargetData(rt, wrong_size)
    device.Clear(0, None, D3DCLEAR_TARGET, 0xFF0080FF, 1.0, 0)
    surface = device.CreateOffscreenPlainSurface(64, 64, D3DFMT_X8R8G8B8, D3DPOOL_SYSTEMMEM, None)
    assert device.GetRenderTargetData(rt, surface) == D3D_OK
    locked = surface.LockRect(None, 0)
    assert locked.Pitch == 256
    # D3DFMT_X8R8G8B8 in memory: B, G, R, X
    assert locked.pBits[10, 40:43].tolist() == [0xFF, 0x80, 0x00]
    surface.UnlockRect()


def test_render_target_index_1_is_not_found(device) -> None:
    with pytest.raises(D3DError) as error:
        device.GetRenderTarget(1)
    assert error.value.hr == D3DERR_NOTFOUND


def test_device_caps(device) -> None:
    caps = device.GetDeviceCaps()
    assert caps.MaxActiveLights == 8


def test_surfaces_and_devices_show_inline_as_png(device) -> None:
    import io

    from PIL import Image

    device.Clear(0, None, D3DCLEAR_TARGET, 0xFF204080, 1.0, 0)
    for shown in (device, device.GetRenderTarget(0)):
        image = Image.open(io.BytesIO(shown._repr_png_()))
        assert image.size == (64, 64) and image.getpixel((5, 5)) == (0x20, 0x40, 0x80)


def test_a_buffer_released_while_bound_stays_usable(device) -> None:
    # D3D9: SetStreamSource and SetIndices hold a reference (the SetStreamSource reference page).
    from d3d9emu import D3DFMT_INDEX16, D3DPT_TRIANGLELIST

    vb = device.CreateVertexBuffer(3 * 12, 0, D3DFVF_XYZ, D3DPOOL_MANAGED, None)
    ib = device.CreateIndexBuffer(6, 0, D3DFMT_INDEX16, D3DPOOL_MANAGED, None)
    device.SetStreamSource(0, vb, 0, 12)
    device.SetIndices(ib)
    assert vb.Release() == 1 and ib.Release() == 1
    device.SetFVF(D3DFVF_XYZ)
    device.BeginScene()
    assert device.DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, 0, 3, 0, 1) == D3D_OK
    device.EndScene()
    device.SetStreamSource(0, None, 0, 0)
    with pytest.raises(D3DError, match="released"):
        vb.Lock(0, 0, 0)


def test_create_device_returns_the_hresult_on_an_errors_return_call() -> None:
    from d3d9emu import D3DPRESENT_PARAMETERS, Direct3DCreate9

    d3d = Direct3DCreate9(32)
    pp = D3DPRESENT_PARAMETERS(Windowed=1, BackBufferWidth=16, BackBufferHeight=16)
    assert d3d.CreateDevice(0, 1, None, 0, pp, errors="return") == D3DERR_INVALIDCALL  # no vertex processing
    with pytest.raises(D3DError, match="BehaviorFlags"):
        d3d.CreateDevice(0, 1, None, 0, pp)


def test_clear_with_flags_0_does_nothing_and_z_outside_0_1_is_clamped(device) -> None:
    # D3D9: both return D3D_OK (oracle validation probe: clear_flags_0, clear_z_2).
    from d3d9emu import D3DFVF_DIFFUSE, D3DFVF_XYZRHW, D3DPT_TRIANGLESTRIP, D3DRS_ZFUNC

    device.Clear(0, None, D3DCLEAR_TARGET, 0xFF102030, 1.0, 0)
    assert device.Clear(0, None, 0, 0xFFFFFFFF, 1.0, 0) == D3D_OK
    assert device.GetRenderTarget(0).to_array()[3, 3, :3].tolist() == [0x10, 0x20, 0x30]
    assert device.Clear(0, None, D3DCLEAR_ZBUFFER, 0, 2.0, 0) == D3D_OK
    # the depth buffer now holds 1.0: a quad at z = 0.999 passes LESS, one at 1.0 does not
    device.SetRenderState(D3DRS_ZFUNC, 2)  # D3DCMP_LESS
    device.SetFVF(D3DFVF_XYZRHW | D3DFVF_DIFFUSE)
    quad = np.zeros(4, np.dtype([("position", "<f4", (4,)), ("diffuse", "<u4")]))
    quad["position"] = [(0, 0, 1.0, 1), (64, 0, 1.0, 1), (0, 64, 1.0, 1), (64, 64, 1.0, 1)]
    quad["diffuse"] = 0xFFFF0000
    device.BeginScene()
    device.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, quad, 20)
    assert device.GetRenderTarget(0).to_array()[30, 30, 0] == 0x10
    quad["position"][:, 2] = 0.999
    device.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, quad, 20)
    device.EndScene()
    assert device.GetRenderTarget(0).to_array()[30, 30, :3].tolist() == [255, 0, 0]


@pytest.mark.parametrize("backend", ["gl", "reference"])
def test_colorwriteenable_masks_channels_after_a_depth_only_clear(backend: str) -> None:
    from d3d9emu import D3DFVF_DIFFUSE, D3DFVF_XYZRHW, D3DPT_TRIANGLESTRIP, D3DRS_COLORWRITEENABLE

    device = make_device(backend=backend)
    device.Clear(0, None, D3DCLEAR_TARGET, 0xFF000000, 1.0, 0)
    device.Clear(0, None, D3DCLEAR_ZBUFFER, 0, 1.0, 0)  # leaves GL's colour mask off until rebound
    quad = np.zeros(4, np.dtype([("position", "<f4", (4,)), ("diffuse", "<u4")]))
    quad["position"] = [(0, 0, 0.5, 1), (64, 0, 0.5, 1), (0, 64, 0.5, 1), (64, 64, 0.5, 1)]
    quad["diffuse"] = 0xFFFFFFFF
    device.SetFVF(D3DFVF_XYZRHW | D3DFVF_DIFFUSE)
    device.BeginScene()
    device.SetRenderState(D3DRS_COLORWRITEENABLE, 1 | 4)  # red and blue only
    device.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, quad, 20)
    device.EndScene()
    assert device.GetRenderTarget(0).to_array()[30, 30, :3].tolist() == [255, 0, 255]
