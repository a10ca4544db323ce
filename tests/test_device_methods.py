"""The IDirect3DDevice9 methods beyond drawing: every one of d3d9.h's 119 exists; shaders, patches and
palettes are D3DERR_NOTAVAILABLE (NULL shaders select the fixed pipeline); queries, the swap chain,
Reset, reference counts, ValidateDevice, gamma, cursor and clip status as real D3D9 answers them.

Real D3D9's answers were measured on the oracle with tests/oracle/device_probe.c
(tests/oracle/device_probe.hr); each test names the checks it compares with.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest
from helpers import make_device

from d3d9emu import (
    D3D_OK,
    D3DCLEAR_TARGET,
    D3DERR_INVALIDCALL,
    D3DERR_NOTAVAILABLE,
    D3DFMT_A8R8G8B8,
    D3DFMT_X8R8G8B8,
    D3DFVF_XYZ,
    D3DLIGHT9,
    D3DLIGHT_DIRECTIONAL,
    D3DPOOL_DEFAULT,
    D3DPOOL_MANAGED,
    D3DPOOL_SCRATCH,
    D3DPOOL_SYSTEMMEM,
    D3DPRESENT_PARAMETERS,
    D3DError,
)
from d3d9emu.constants import (
    D3DERR_DEVICELOST,
    D3DERR_DEVICENOTRESET,
    D3DFMT_D24S8,
    D3DQUERYTYPE_EVENT,
    D3DQUERYTYPE_OCCLUSION,
    D3DQUERYTYPE_VCACHE,
    D3DRS_LIGHTING,
    D3DRS_ZENABLE,
    D3DSBT_ALL,
    D3DSWAPEFFECT_DISCARD,
    E_NOINTERFACE,
    S_OK,
)
from d3d9emu.device import (
    D3DCLIPSTATUS9,
    D3DGAMMARAMP,
    IDIRECT3DDEVICE9_METHODS,
    NOT_YET,
    OUT_OF_SCOPE,
    IDirect3DDevice9,
)
from d3d9emu.lab.device_methods_doc import methods_markdown

PROBE = [
    line.split() for line in (Path(__file__).parent / "oracle" / "device_probe.hr").read_text().splitlines()
]
ORACLE = {name: int(value, 16) for name, value in PROBE if value != "crash"}
CRASHED = {name for name, value in PROBE if value == "crash"}
HEADER = Path("/usr/share/mingw-w64/include/d3d9.h")


def pp(width: int = 64, height: int = 64) -> D3DPRESENT_PARAMETERS:
    return D3DPRESENT_PARAMETERS(
        BackBufferWidth=width, BackBufferHeight=height, BackBufferFormat=D3DFMT_X8R8G8B8, Windowed=1,
        SwapEffect=D3DSWAPEFFECT_DISCARD, EnableAutoDepthStencil=1, AutoDepthStencilFormat=D3DFMT_D24S8,
    )  # fmt: skip


def test_every_method_of_d3d9h_exists() -> None:
    assert len(IDIRECT3DDEVICE9_METHODS) == len(set(IDIRECT3DDEVICE9_METHODS)) == 119
    assert all(callable(getattr(IDirect3DDevice9, name)) for name in IDIRECT3DDEVICE9_METHODS)
    if HEADER.exists():  # the mingw-w64 header the oracle's programs are built against
        text = HEADER.read_text()
        body = text[text.index("DECLARE_INTERFACE_(IDirect3DDevice9,") :]
        body = body[: body.index("};")]
        names = re.findall(r"STDMETHOD_?\((?:[A-Za-z_]+,\s*)?([A-Za-z0-9_]+)\)", body)
        assert tuple(names) == IDIRECT3DDEVICE9_METHODS


def test_query_interface_and_cursor_position() -> None:
    device = make_device(errors="return")
    assert device.QueryInterface(None) == E_NOINTERFACE
    assert device.SetCursorPosition(10, 20, 0) is None
    assert device.SetCursorPosition(2**31, 0, 0) == D3DERR_INVALIDCALL


def test_device_methods_page_is_current() -> None:
    page = Path(__file__).resolve().parent.parent / "docs" / "device_methods.md"
    expected = methods_markdown()
    assert page.read_text(encoding="utf-8") == expected, "run: python -m d3d9emu.lab.device_methods_doc"
    assert "| 119 |" not in expected and "| 118 | `CreateQuery` | implemented |" in expected


@pytest.mark.parametrize("name", sorted(OUT_OF_SCOPE))
def test_out_of_scope_methods_say_so(name: str) -> None:
    device = make_device()
    with pytest.raises(D3DError, match="outside d3d9emu") as error:
        getattr(device, name)(0, None, 0)
    assert error.value.hr == D3DERR_NOTAVAILABLE
    assert getattr(make_device(errors="return"), name)(0) == D3DERR_NOTAVAILABLE


def test_every_method_is_implemented_or_out_of_scope() -> None:
    """No method is left "not emulated yet": each is implemented or raises its out-of-scope error."""
    assert NOT_YET == {}
    pending = [name for name in dir(IDirect3DDevice9)
               if getattr(getattr(IDirect3DDevice9, name), "d3d9emu_status", None) == "not yet"]
    assert pending == []


def test_null_shaders_select_the_fixed_pipeline() -> None:
    # oracle device_probe set_vertex_shader_null, get_vertex_shader_is_null, set_pixel_shader_null
    device = make_device()
    assert device.SetVertexShader(None) == ORACLE["set_vertex_shader_null"] == D3D_OK
    assert device.GetVertexShader() is None and ORACLE["get_vertex_shader_is_null"] == 1
    assert device.SetPixelShader(None) == ORACLE["set_pixel_shader_null"] == D3D_OK
    assert device.GetPixelShader() is None and ORACLE["get_pixel_shader_is_null"] == 1
    with pytest.raises(D3DError, match="fixed-function") as error:
        device.SetVertexShader(object())
    assert error.value.hr == D3DERR_NOTAVAILABLE


def test_npatch_mode_is_accepted_and_reads_0() -> None:
    device = make_device()
    assert device.SetNPatchMode(2.0) == ORACLE["set_npatch_mode_2"]
    assert int(device.GetNPatchMode() * 100) == ORACLE["get_npatch_mode_after_set"] == 0


def test_event_queries() -> None:
    # oracle device_probe create_query_*, event_*: the oracle's first poll is S_FALSE (still pending);
    # d3d9emu has run every call when it returns, so S_OK and TRUE
    device = make_device(errors="return")
    assert device.CreateQuery(D3DQUERYTYPE_EVENT, None) == ORACLE["create_query_event_null"]
    assert device.CreateQuery(D3DQUERYTYPE_VCACHE, None) == ORACLE["create_query_vcache_null"]
    assert device.CreateQuery(0, None) == ORACLE["create_query_0_null"] == D3DERR_NOTAVAILABLE
    assert device.CreateQuery(D3DQUERYTYPE_OCCLUSION, None) == ORACLE["create_query_occlusion_null"] == D3D_OK
    query = device.CreateQuery(D3DQUERYTYPE_EVENT)
    assert (
        query.GetType() == ORACLE["event_get_type"] and query.GetDataSize() == ORACLE["event_get_data_size"]
    )
    assert query.Issue(1) == ORACLE["event_issue_end"] == D3D_OK
    assert query.Issue(2) == ORACLE["event_issue_begin"] and query.Issue(0) == ORACLE["event_issue_0"]
    assert query.GetData(None, 0, 1) == S_OK
    assert query.GetData(None, 4, 1) == 1
    assert query.GetData(None, 3, 0) == D3DERR_INVALIDCALL
    assert query.GetDevice() is device


def test_reference_counts_as_d3d9_reports_them() -> None:
    # oracle device_probe refs_*, swap_chain_release, query_release, refs_d3d_after_get_direct3d
    device = make_device()
    assert device.AddRef() - 1 == ORACLE["refs_device"] == 1
    device.Release()
    vb = device.CreateVertexBuffer(64, 0, D3DFVF_XYZ, D3DPOOL_MANAGED, None)
    assert device.AddRef() - 1 == ORACLE["refs_device_with_vb"]
    device.Release()
    assert vb.Release() == ORACLE["refs_vb_release"]
    back = device.GetBackBuffer(0, 0, 0)
    assert device.AddRef() - 1 == ORACLE["refs_device_with_back_buffer"]
    device.Release()
    assert back.Release() == ORACLE["refs_back_buffer_release"] == 0
    assert not back.is_released  # the implicit back buffer lives with the device
    chain = device.GetSwapChain(0)
    assert device.AddRef() - 1 == ORACLE["refs_device_with_swap_chain"]
    device.Release()
    assert chain.Release() == ORACLE["swap_chain_release"]
    query = device.CreateQuery(D3DQUERYTYPE_EVENT)
    assert device.AddRef() - 1 == ORACLE["refs_device_with_query"]
    device.Release()
    assert query.Release() == ORACLE["query_release"]
    d3d = device.GetDirect3D()
    assert d3d.AddRef() - 1 == ORACLE["refs_d3d_after_get_direct3d"]
    d3d.Release()
    d3d.Release()
    assert device.Release() == 0 and device.is_released


def test_swap_chain() -> None:
    # oracle device_probe get_swap_chain_*, swap_chain_*, get_number_of_swap_chains
    device = make_device(errors="return")
    assert device.GetSwapChain(1) == ORACLE["get_swap_chain_1"] == D3DERR_INVALIDCALL
    assert device.GetNumberOfSwapChains() == ORACLE["get_number_of_swap_chains"]
    chain = device.GetSwapChain(0)
    assert chain.GetBackBuffer(0, 0) is device.GetBackBuffer(0, 0, 0)
    assert chain.GetBackBuffer(1, 0) == ORACLE["swap_chain_get_back_buffer_1"]
    params = chain.GetPresentParameters()
    assert (params.BackBufferWidth, params.BackBufferCount) == (
        ORACLE["swap_chain_pp_width"], ORACLE["swap_chain_pp_count"])  # fmt: skip
    assert chain.Present(None, None, None, None, 0) == ORACLE["swap_chain_present"]
    assert chain.GetDisplayMode().Format == ORACLE["display_mode_format"]


def test_creation_parameters_display_mode_raster_status() -> None:
    device = make_device(errors="return")
    params = device.GetCreationParameters()
    assert (params.AdapterOrdinal, params.DeviceType, params.BehaviorFlags) == (
        ORACLE["creation_adapter"], ORACLE["creation_device_type"], ORACLE["creation_behavior"])  # fmt: skip
    mode = device.GetDisplayMode(0)
    assert (mode.Format, mode.RefreshRate) == (
        ORACLE["display_mode_format"],
        ORACLE["display_mode_refresh_rate"],
    )
    assert device.GetDisplayMode(1) == ORACLE["get_display_mode_1"]
    assert device.GetRasterStatus(1) == ORACLE["get_raster_status_1"]
    assert device.GetRasterStatus(0).InVBlank == 0
    assert (device.GetAvailableTextureMem() != 0) == ORACLE["available_texture_mem_nonzero"]
    assert device.EvictManagedResources() == ORACLE["evict_managed_resources"]


def test_software_vertex_processing_is_stored() -> None:
    # oracle device_probe get_software_vp_on_software_device, get_software_vp_on_mixed_after_7
    device = make_device()
    assert device.GetSoftwareVertexProcessing() == ORACLE["get_software_vp_on_software_device"]
    assert device.SetSoftwareVertexProcessing(7) == ORACLE["set_software_vp_7_on_mixed_device"]
    assert device.GetSoftwareVertexProcessing() == ORACLE["get_software_vp_on_mixed_after_7"] == 1


def test_validate_device_is_one_pass() -> None:
    # oracle device_probe validate_default, validate_colorop_27, validate_float_texture_linear
    device = make_device()
    assert device.ValidateDevice() == ORACLE["validate_default_passes"] == 1
    device.SetTextureStageState(0, 1, 27)
    assert device.ValidateDevice() == 1 and ORACLE["validate_colorop_27"] == D3D_OK
    assert "validate_null_passes" in CRASHED


def test_gamma_cursor_dialogs_clip_status() -> None:
    device = make_device(errors="return")
    ramp = device.GetGammaRamp(0)
    assert ramp.red[255] == 0xFFFF and ramp.red[1] == 257  # the identity (the oracle's X server reads 0)
    ramp.red[1] = 0x1234
    device.SetGammaRamp(0, 0, ramp)
    assert device.GetGammaRamp(0).red[1] == 0x1234 and device.GetGammaRamp(0) == ramp != D3DGAMMARAMP()
    assert device.SetCursorProperties(0, 0, None) == ORACLE["set_cursor_properties_null"]
    for fmt, size, check in ((D3DFMT_A8R8G8B8, 32, "set_cursor_properties_32"),
                             (D3DFMT_X8R8G8B8, 32, "set_cursor_properties_x8r8g8b8"),
                             (D3DFMT_A8R8G8B8, 24, "set_cursor_properties_24")):  # fmt: skip
        surface = device.CreateOffscreenPlainSurface(size, size, fmt, D3DPOOL_SCRATCH, None)
        assert device.SetCursorProperties(0, 0, surface) == ORACLE[check], check
    assert device.ShowCursor(1) == ORACLE["show_cursor_true"]
    assert device.ShowCursor(0) == ORACLE["show_cursor_false"]
    assert device.ShowCursor(0) == ORACLE["show_cursor_false_again"]
    assert device.SetDialogBoxMode(1) == ORACLE["set_dialog_box_mode_true"]
    assert device.SetClipStatus(None) == ORACLE["set_clip_status_null"]
    assert device.SetClipStatus(D3DCLIPSTATUS9(0x12, 0x34)) == ORACLE["set_clip_status"]
    assert device.GetClipStatus() == D3DCLIPSTATUS9(0x12, 0x34)


def test_front_buffer_is_the_last_presented_back_buffer() -> None:
    # oracle device_probe get_front_buffer_data_*: a surface of the display's size, swap chain 0
    device = make_device(16, 8, errors="return")
    dest = device.CreateOffscreenPlainSurface(16, 8, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM, None)
    small = device.CreateOffscreenPlainSurface(8, 8, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM, None)
    assert device.GetFrontBufferData(0, small) == D3DERR_INVALIDCALL
    assert device.GetFrontBufferData(1, dest) == ORACLE["get_front_buffer_data_swap_chain_1"]
    assert device.GetFrontBufferData(0, dest) == ORACLE["get_front_buffer_data_screen_size"]
    device.Clear(0, None, D3DCLEAR_TARGET, 0xFF102030, 1.0, 0)
    device.Present(None, None, None, None)
    device.Clear(0, None, D3DCLEAR_TARGET, 0xFF405060, 1.0, 0)  # the next frame, not yet presented
    device.GetFrontBufferData(0, dest)
    assert dest.to_array()[4, 8].tolist() == [0x10, 0x20, 0x30, 255]
    device.Present(None, None, None, None)
    device.GetFrontBufferData(0, dest)
    assert dest.to_array()[4, 8].tolist() == [0x40, 0x50, 0x60, 255]


def test_reset_restores_defaults_and_resizes() -> None:
    # oracle device_probe reset_same_size, after_reset_*, reset_32x16
    device = make_device()
    device.SetRenderState(D3DRS_LIGHTING, 0)
    device.SetLight(2, D3DLIGHT9(Type=D3DLIGHT_DIRECTIONAL))
    device.SetFVF(D3DFVF_XYZ)
    managed = device.CreateVertexBuffer(64, 0, D3DFVF_XYZ, D3DPOOL_MANAGED, None)
    block = device.CreateStateBlock(D3DSBT_ALL)
    assert device.Reset(pp()) == ORACLE["reset_same_size"] == D3D_OK
    assert device.GetRenderState(D3DRS_LIGHTING) == ORACLE["after_reset_lighting"]
    assert device.GetRenderState(D3DRS_ZENABLE) == ORACLE["after_reset_zenable"]
    assert device.GetFVF() == ORACLE["after_reset_fvf"]
    with pytest.raises(D3DError):
        device.GetLight(2)  # after_reset_light2
    assert device.Reset(pp(32, 16)) == ORACLE["reset_32x16"]
    assert device.GetBackBuffer(0, 0, 0).GetDesc().Width == ORACLE["after_reset_back_buffer_width"]
    assert device.GetViewport().Width == ORACLE["after_reset_viewport_width"]
    device.GetBackBuffer(0, 0, 0).Release()
    device.GetBackBuffer(0, 0, 0).Release()
    device.Clear(0, None, D3DCLEAR_TARGET, 0xFF00FF00, 1.0, 0)
    assert device.GetBackBuffer(0, 0, 0).to_array().shape == (16, 32, 4)
    device.GetBackBuffer(0, 0, 0).Release()
    assert not managed.is_released and block.Apply() == D3D_OK


def test_reset_with_default_resources_fails_and_loses_the_device() -> None:
    # oracle device_probe reset_with_default_texture, reset_with_default_vb, *_after_failed_reset
    device = make_device(errors="return")
    texture = device.CreateTexture(4, 4, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT, None)
    assert device.Reset(pp()) == ORACLE["reset_with_default_texture"] == D3DERR_INVALIDCALL
    assert device.TestCooperativeLevel() == ORACLE["test_cooperative_level_after_failed_reset"]
    assert ORACLE["test_cooperative_level_after_failed_reset"] == D3DERR_DEVICENOTRESET
    assert device.SetRenderState(D3DRS_LIGHTING, 1) == ORACLE["set_render_state_after_failed_reset"]
    assert device.Clear(0, None, D3DCLEAR_TARGET, 0, 1.0, 0) == ORACLE["clear_after_failed_reset"]
    assert device.Present(None, None, None, None) == ORACLE["present_after_failed_reset"] == D3DERR_DEVICELOST
    texture.Release()
    # Windows: a Reset after the resources are released succeeds (the oracle crashes: Wine's bug)
    assert device.Reset(pp()) == D3D_OK and device.TestCooperativeLevel() == D3D_OK
    vb = device.CreateVertexBuffer(64, 0, D3DFVF_XYZ, D3DPOOL_DEFAULT, None)
    assert device.Reset(pp()) == ORACLE["reset_with_default_vb"]
    vb.Release()
    assert device.Reset(None) == D3DERR_INVALIDCALL and "reset_null" not in ORACLE


def test_reset_keeps_drawing_on_both_backends() -> None:
    for backend in ("gl", "reference"):
        device = make_device(8, 8, backend=backend)
        device.Reset(pp(12, 10))
        device.Clear(0, None, D3DCLEAR_TARGET, 0xFF336699, 1.0, 0)
        pixels = device.GetBackBuffer(0, 0, 0).to_array()
        assert pixels.shape == (10, 12, 4) and np.all(pixels[5, 6] == [0x33, 0x66, 0x99, 255]), backend
