"""State blocks: CreateStateBlock's three types hold D3D9's lists of states, BeginStateBlock/EndStateBlock
record without changing the device, Capture and Apply go through the device's setters.

What real D3D9 does was measured on the oracle with tests/oracle/device_probe.c (its results:
tests/oracle/device_probe.hr); each test compares with the check it names.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from helpers import make_device

from d3d9emu import (
    D3D_OK,
    D3DERR_INVALIDCALL,
    D3DLIGHT9,
    D3DLIGHT_DIRECTIONAL,
    D3DMATERIAL9,
    D3DVIEWPORT9,
    D3DError,
)
from d3d9emu.constants import (
    D3DCMP_ALWAYS,
    D3DCMP_GREATER,
    D3DCULL_CW,
    D3DCULL_NONE,
    D3DFVF_XYZ,
    D3DFVF_XYZRHW,
    D3DRS_AMBIENT,
    D3DRS_CULLMODE,
    D3DRS_FOGCOLOR,
    D3DRS_FOGSTART,
    D3DRS_SHADEMODE,
    D3DRS_TEXTUREFACTOR,
    D3DRS_ZFUNC,
    D3DSAMP_DMAPOFFSET,
    D3DSAMP_MAXANISOTROPY,
    D3DSBT_ALL,
    D3DSBT_PIXELSTATE,
    D3DSBT_VERTEXSTATE,
    D3DSHADE_FLAT,
    D3DSHADE_PHONG,
    D3DTA_DIFFUSE,
    D3DTA_SPECULAR,
    D3DTS_WORLD,
    D3DTSS_COLORARG1,
    D3DTSS_CONSTANT,
    D3DTSS_TEXCOORDINDEX,
)

PROBE = [
    line.split() for line in (Path(__file__).parent / "oracle" / "device_probe.hr").read_text().splitlines()
]
ORACLE = {name: int(value, 16) for name, value in PROBE if value != "crash"}


def set_mixed(device, v: int) -> None:
    """device_probe.c's set_mixed: pixel-only, vertex-only and shared states to values 1 or 2 apart."""
    light = D3DLIGHT9(Type=D3DLIGHT_DIRECTIONAL)
    light.Diffuse.r, light.Direction.z, light.Range = float(v), 1.0, 10.0
    device.SetRenderState(D3DRS_ZFUNC, D3DCMP_ALWAYS if v == 1 else D3DCMP_GREATER)
    device.SetRenderState(D3DRS_AMBIENT, v)
    device.SetRenderState(D3DRS_FOGSTART, v)
    device.SetRenderState(D3DRS_SHADEMODE, D3DSHADE_FLAT if v == 1 else D3DSHADE_PHONG)
    device.SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE if v == 1 else D3DCULL_CW)
    device.SetRenderState(D3DRS_TEXTUREFACTOR, v)
    device.SetRenderState(D3DRS_FOGCOLOR, v)
    device.SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_DIFFUSE if v == 1 else D3DTA_SPECULAR)
    device.SetTextureStageState(0, D3DTSS_TEXCOORDINDEX, v)
    device.SetTextureStageState(0, D3DTSS_CONSTANT, v)
    device.SetSamplerState(0, D3DSAMP_MAXANISOTROPY, v + 4)
    device.SetSamplerState(0, D3DSAMP_DMAPOFFSET, v)
    device.SetFVF(D3DFVF_XYZ if v == 1 else D3DFVF_XYZRHW)
    world = np.diag([float(v), 1.0, 1.0, 1.0])
    device.SetTransform(D3DTS_WORLD, world)
    device.SetMaterial(D3DMATERIAL9(Power=float(v)))
    device.SetLight(0, light)
    device.LightEnable(0, v == 1)
    device.SetViewport(D3DVIEWPORT9(0, 0, 60 + v, 60, 0.0, 1.0))


def mixed(device) -> dict[str, int]:
    """device_probe.c's report_mixed: the values it reads, as the probe prints them."""
    try:
        light: D3DLIGHT9 | None = device.GetLight(0)
        enabled = device.GetLightEnable(0)
    except D3DError:  # the probe's light_r and light_enabled print 0xFFFFFFFF for a light never set
        light, enabled = None, 0xFFFFFFFF
    return {
        "zfunc": device.GetRenderState(D3DRS_ZFUNC),
        "ambient": device.GetRenderState(D3DRS_AMBIENT),
        "fogstart": device.GetRenderState(D3DRS_FOGSTART),
        "shademode": device.GetRenderState(D3DRS_SHADEMODE),
        "cullmode": device.GetRenderState(D3DRS_CULLMODE),
        "texturefactor": device.GetRenderState(D3DRS_TEXTUREFACTOR),
        "fogcolor": device.GetRenderState(D3DRS_FOGCOLOR),
        "colorarg1": device.GetTextureStageState(0, D3DTSS_COLORARG1),
        "texcoordindex": device.GetTextureStageState(0, D3DTSS_TEXCOORDINDEX),
        "constant": device.GetTextureStageState(0, D3DTSS_CONSTANT),
        "maxanisotropy": device.GetSamplerState(0, D3DSAMP_MAXANISOTROPY),
        "dmapoffset": device.GetSamplerState(0, D3DSAMP_DMAPOFFSET),
        "fvf": device.GetFVF(),
        "world_11": int(device.GetTransform(D3DTS_WORLD)._11 * 100),
        "material_power": int(device.GetMaterial().Power),
        "light0_r": int(light.Diffuse.r * 100) if light is not None else 0xFFFFFFFF,
        "light0_enabled": enabled,
        "viewport_w": device.GetViewport().Width,
    }


def oracle_mixed(prefix: str) -> dict[str, int]:
    return {name[len(prefix) + 1 :]: value for name, value in ORACLE.items() if name.startswith(prefix + "_")}


@pytest.mark.parametrize(("block_type", "prefix"), [(D3DSBT_ALL, "all"), (D3DSBT_PIXELSTATE, "pixel"),
                                                    (D3DSBT_VERTEXSTATE, "vertex")])  # fmt: skip
def test_each_state_block_type_holds_d3d9s_states(block_type: int, prefix: str) -> None:
    # oracle device_probe all_*, pixel_*, vertex_*: set 1, create, set 2, apply
    device = make_device()
    set_mixed(device, 1)
    block = device.CreateStateBlock(block_type)
    set_mixed(device, 2)
    assert block.Apply() == D3D_OK
    assert mixed(device) == oracle_mixed(prefix)


def test_recording_changes_nothing_until_applied() -> None:
    # oracle device_probe recording_get_zfunc, after_recording_*, recorded_applied_*, recorded_captured_*
    device = make_device()
    before = device.emu.snapshot()
    assert device.BeginStateBlock() == D3D_OK
    set_mixed(device, 1)
    bad = D3DLIGHT9(Type=0)
    with pytest.raises(D3DError) as error:
        device.SetLight(3, bad)
    assert error.value.hr == ORACLE["recording_set_light_type_0"] == D3DERR_INVALIDCALL
    assert device.GetRenderState(D3DRS_ZFUNC) == ORACLE["recording_get_zfunc"]
    block = device.EndStateBlock()
    assert device.emu.snapshot() == before
    assert mixed(device) == oracle_mixed("after_recording")
    assert block.Apply() == D3D_OK
    assert mixed(device) == oracle_mixed("recorded_applied")
    with pytest.raises(D3DError):
        device.GetLight(3)  # recorded_light3_after_apply: the failed SetLight recorded nothing
    set_mixed(device, 2)
    assert block.Capture() == D3D_OK
    set_mixed(device, 1)
    block.Apply()
    assert mixed(device) == oracle_mixed("recorded_captured")


def test_state_block_calls_rejected_as_d3d9_rejects_them() -> None:
    device = make_device(errors="return")
    assert device.CreateStateBlock(0) == ORACLE["create_state_block_0"]
    assert device.CreateStateBlock(4) == ORACLE["create_state_block_4"]
    assert device.EndStateBlock() == ORACLE["end_state_block_without_begin"]
    made = device.CreateStateBlock(D3DSBT_ALL)
    assert device.BeginStateBlock() == ORACLE["begin_state_block"]
    assert device.BeginStateBlock() == ORACLE["begin_state_block_twice"]
    assert device.CreateStateBlock(D3DSBT_ALL) == ORACLE["create_state_block_while_recording"]
    assert made.Apply() == ORACLE["apply_while_recording"]
    assert made.Capture() == ORACLE["capture_while_recording"]
    device.EndStateBlock()
    assert device.EndStateBlock() == ORACLE["end_state_block_twice"]


def test_a_light_set_after_creation_is_not_in_the_block() -> None:
    # oracle device_probe light6_after_apply: the block holds the lights the device had when it was made
    device = make_device()
    block = device.CreateStateBlock(D3DSBT_ALL)
    light = D3DLIGHT9(Type=1, Range=10.0)
    light.Diffuse.r = 5.0
    device.SetLight(6, light)
    block.Capture()
    light.Diffuse.r = 7.0
    device.SetLight(6, light)
    block.Apply()
    assert int(device.GetLight(6).Diffuse.r * 100) == ORACLE["light6_after_apply"]


def test_apply_moves_the_versions_the_draw_caches_compare() -> None:
    device = make_device()
    set_mixed(device, 1)
    block = device.CreateStateBlock(D3DSBT_ALL)
    key_before, raster_before = device.emu.current_key(), device.emu.prepared().raster
    set_mixed(device, 2)
    key_changed = device.emu.current_key()
    block.Apply()
    assert device.emu.current_key() == key_before != key_changed
    assert device.emu.prepared().raster == raster_before


def test_state_blocks_count_on_the_device() -> None:
    # oracle device_probe refs_device_with_state_block, state_block_release
    device = make_device()
    block = device.CreateStateBlock(D3DSBT_ALL)
    assert device.AddRef() - 1 == ORACLE["refs_device_with_state_block"]
    device.Release()
    assert block.Release() == ORACLE["state_block_release"]
    assert device.AddRef() - 1 == ORACLE["refs_device_vb_released"] == 1
    device.Release()


def test_d3d9_an_all_state_block_captures_the_clip_planes() -> None:
    """D3D9 "Predefined state blocks": D3DSBT_ALL holds the user clip planes; Apply puts them back."""
    from d3d9emu.constants import D3DSBT_ALL
    from d3d9emu.headless import headless_device

    device = headless_device(16, 16, "reference")
    device.SetClipPlane(2, (1.0, 2.0, 3.0, 4.0))
    block = device.CreateStateBlock(D3DSBT_ALL)
    device.SetClipPlane(2, (0.0, 0.0, 0.0, 0.0))
    block.Apply()
    assert device.GetClipPlane(2) == (1.0, 2.0, 3.0, 4.0)
    device.Release()


def test_d3d9_a_state_block_restores_a_vertex_declaration_or_the_fvf() -> None:
    """D3DSBT_ALL and VERTEXSTATE hold the vertex input: a declaration captured comes back over a later
    FVF, and an FVF captured comes back over a later declaration."""
    from d3d9emu.constants import (
        D3DDECLTYPE_FLOAT3,
        D3DDECLUSAGE_POSITION,
        D3DFVF_DIFFUSE,
        D3DFVF_XYZ,
        D3DSBT_ALL,
        D3DSBT_VERTEXSTATE,
    )
    from d3d9emu.headless import headless_device
    from d3d9emu.structs import D3DDECL_END, D3DVERTEXELEMENT9

    device = headless_device(16, 16, "reference")
    declaration = device.CreateVertexDeclaration(
        [D3DVERTEXELEMENT9(0, 0, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_POSITION, 0), D3DDECL_END()]
    )
    for block_type in (D3DSBT_ALL, D3DSBT_VERTEXSTATE):
        device.SetVertexDeclaration(declaration)
        block = device.CreateStateBlock(block_type)
        device.SetFVF(D3DFVF_XYZ | D3DFVF_DIFFUSE)
        block.Apply()
        assert device.GetVertexDeclaration() is declaration
        device.SetFVF(D3DFVF_XYZ | D3DFVF_DIFFUSE)
        block = device.CreateStateBlock(block_type)
        device.SetVertexDeclaration(declaration)
        block.Apply()
        assert device.GetFVF() == D3DFVF_XYZ | D3DFVF_DIFFUSE
    device.Release()
