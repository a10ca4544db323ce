"""ID3DXSprite against the oracle's D3DX (tests/oracle/sprite_font_probe.c; its output
tests/oracle/sprite_font_probe.txt and images tests/oracle/sprite_font/*.png).

The states Begin sets and End restores are compared value by value; point-sampled sprite draws pixel for
pixel (exact, tolerance 0) on both backends. The oracle's default sprite filter (ANISOTROPIC, which
llvmpipe blurs even at one texel per pixel) is not compared by pixels. Where Wine's d3dx9 differs from
Windows (it blends and alpha-tests without D3DXSPRITE_ALPHABLEND, and changes render states under
DONOTMODIFY_RENDERSTATE) the tests follow the D3DX documentation and say so.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from helpers import make_device
from PIL import Image

from d3d9emu import constants as c
from d3d9emu.d3dx import (
    D3DXVECTOR3,
    D3DXCreateSprite,
    D3DXMatrixMultiply,
    D3DXMatrixRotationZ,
    D3DXMatrixScaling,
    D3DXMatrixTranslation,
)
from d3d9emu.errors import D3DError
from d3d9emu.structs import RECT

HERE = Path(__file__).resolve().parent
PROBE = HERE / "oracle" / "sprite_font_probe.txt"
IMAGES = HERE / "oracle" / "sprite_font"
BACKENDS = ["gl", "reference"]
TEXELS = [
    0xFFFF0000, 0xFF00FF00, 0xFF0000FF, 0x80FFFFFF,
    0xFFFFFF00, 0xFF00FFFF, 0xFFFF00FF, 0x80808080,
    0xFF400000, 0xFF004000, 0xFF000040, 0x80FF8000,
    0x00FF0000, 0x0000FF00, 0x000000FF, 0x00FFFFFF,
]  # fmt: skip


def _probe_lines() -> list[list[str]]:
    return [line.split() for line in PROBE.read_text().splitlines() if line.strip()]


def _states(flags: int, where: str) -> dict[str, str]:
    return {
        p[3]: " ".join(p[4:])
        for p in _probe_lines()
        if p[0] == "state" and int(p[1], 16) == flags and p[2] == where
    }


def _texture(device):
    texture = device.CreateTexture(4, 4, 1, 0, c.D3DFMT_A8R8G8B8, c.D3DPOOL_MANAGED, None)
    locked = texture.LockRect(0, None, 0)
    locked.pBits.view("<u4")[:4, :4] = np.array(TEXELS, np.uint32).reshape(4, 4)
    texture.UnlockRect(0)
    return texture


def _marker_states(device) -> None:
    """The probe's marker_states: every probed state at a value no sprite uses."""
    markers = {
        c.D3DRS_FILLMODE: c.D3DFILL_WIREFRAME, c.D3DRS_SHADEMODE: c.D3DSHADE_FLAT,
        c.D3DRS_SRCBLEND: c.D3DBLEND_ONE, c.D3DRS_DESTBLEND: c.D3DBLEND_ZERO, c.D3DRS_CULLMODE: c.D3DCULL_CW,
        c.D3DRS_ZFUNC: c.D3DCMP_ALWAYS, c.D3DRS_ALPHAREF: 0x40, c.D3DRS_ALPHAFUNC: c.D3DCMP_LESS,
        c.D3DRS_DIFFUSEMATERIALSOURCE: c.D3DMCS_MATERIAL, c.D3DRS_VERTEXBLEND: c.D3DVBF_1WEIGHTS,
        c.D3DRS_CLIPPLANEENABLE: 1, c.D3DRS_COLORWRITEENABLE: 7, c.D3DRS_BLENDOP: c.D3DBLENDOP_SUBTRACT,
        c.D3DRS_TEXTUREFACTOR: 0x12345678, c.D3DRS_AMBIENT: 0x00102030, c.D3DRS_WRAP0: 1,
        c.D3DRS_ZENABLE: 0, c.D3DRS_ALPHABLENDENABLE: 0, c.D3DRS_ALPHATESTENABLE: 0, c.D3DRS_CLIPPING: 0,
    }  # fmt: skip
    for name in _states(0, "end"):
        if name.startswith("D3DRS_"):
            state = getattr(c, name)
            device.SetRenderState(state, markers.get(state, 1))
    for kind, value in [
        (c.D3DTSS_COLOROP, c.D3DTOP_ADD), (c.D3DTSS_COLORARG1, c.D3DTA_SPECULAR),
        (c.D3DTSS_COLORARG2, c.D3DTA_TFACTOR), (c.D3DTSS_ALPHAOP, c.D3DTOP_ADD),
        (c.D3DTSS_ALPHAARG1, c.D3DTA_SPECULAR), (c.D3DTSS_ALPHAARG2, c.D3DTA_TFACTOR),
        (c.D3DTSS_TEXCOORDINDEX, 1), (c.D3DTSS_TEXTURETRANSFORMFLAGS, c.D3DTTFF_COUNT2),
        (c.D3DTSS_RESULTARG, c.D3DTA_TEMP),
    ]:  # fmt: skip
        device.SetTextureStageState(0, kind, value)
    device.SetTextureStageState(1, c.D3DTSS_COLOROP, c.D3DTOP_ADD)
    device.SetTextureStageState(1, c.D3DTSS_ALPHAOP, c.D3DTOP_ADD)
    for kind, value in [
        (c.D3DSAMP_ADDRESSU, c.D3DTADDRESS_MIRROR), (c.D3DSAMP_ADDRESSV, c.D3DTADDRESS_MIRROR),
        (c.D3DSAMP_ADDRESSW, c.D3DTADDRESS_MIRROR), (c.D3DSAMP_MAGFILTER, c.D3DTEXF_POINT),
        (c.D3DSAMP_MINFILTER, c.D3DTEXF_POINT), (c.D3DSAMP_MIPFILTER, c.D3DTEXF_POINT),
        (c.D3DSAMP_MIPMAPLODBIAS, 0x3F800000), (c.D3DSAMP_MAXMIPLEVEL, 2), (c.D3DSAMP_MAXANISOTROPY, 3),
        (c.D3DSAMP_SRGBTEXTURE, 1),
    ]:  # fmt: skip
        device.SetSamplerState(0, kind, value)
    device.SetFVF(c.D3DFVF_XYZ)


def _read(device, name: str) -> int:
    if ":" in name:
        stage, kind = name.split(":")
        return device.GetTextureStageState(int(stage), getattr(c, kind))
    if name.startswith("D3DSAMP_"):
        return device.GetSamplerState(0, getattr(c, name))
    if name == "FVF":
        return device.GetFVF()
    if name == "TEXTURE0":
        return int(device.GetTexture(0) is not None)
    return device.GetRenderState(getattr(c, name))


def _run_states(flags: int):
    """The probe's states(): markers, Begin(flags), the states read back, a Draw, Flush, End, read again."""
    device = make_device(64, 64, backend="reference")
    texture = _texture(device)
    sprite = D3DXCreateSprite(device)
    _marker_states(device)
    # the probe runs the flags one after another: a texture left by DONOTSAVESTATE's run stays bound
    device.SetTexture(0, texture if _states(flags, "begin")["TEXTURE0"] == "1" else None)
    device.BeginScene()
    sprite.Begin(flags)
    names = [n for n in _states(flags, "begin") if n not in ("PROJECTION", "WORLD", "VIEW")]
    begin = {name: _read(device, name) for name in names}
    projection = device.GetTransform(c.D3DTS_PROJECTION)
    sprite.Draw(texture, None, None, D3DXVECTOR3(4, 4, 0), 0xFFFFFFFF)
    sprite.Flush()
    flush = {name: _read(device, name) for name in names}
    sprite.End()
    end = {name: _read(device, name) for name in names}
    device.EndScene()
    return device, begin, flush, end, projection


# Where the emulator's values differ from the oracle's for a stated reason.
WINDOWS = {
    # D3D9: ALPHATESTENABLE is set to the device's AlphaCmpCaps (ID3DXSprite::Begin page): 0xff on the oracle
    "D3DRS_ALPHATESTENABLE": None,
    # the FVF stands for D3DX's vertex declaration (GetFVF reads 0 on the oracle while a declaration is set)
    "FVF": c.D3DFVF_XYZ | c.D3DFVF_DIFFUSE | c.D3DFVF_TEX1,
}


def test_sprite_begin_sets_the_states_the_oracle_reads_back() -> None:
    device, begin, flush, _, projection = _run_states(c.D3DXSPRITE_ALPHABLEND)
    oracle = _states(c.D3DXSPRITE_ALPHABLEND, "begin")
    oracle_flush = _states(c.D3DXSPRITE_ALPHABLEND, "flush")
    caps = device.GetDeviceCaps()
    for name, value in begin.items():
        if name == "D3DRS_ALPHATESTENABLE":
            assert value == caps.AlphaCmpCaps
        else:
            assert value == int(oracle[name], 16), name
    for name, value in flush.items():
        if name in WINDOWS:
            if WINDOWS[name] is not None:
                assert value == WINDOWS[name]
        else:
            assert value == int(oracle_flush[name], 16), name
    expected = [float(v) for v in oracle["PROJECTION"].split()]
    got = [projection.m[i][j] for i in range(4) for j in range(4)]
    assert got == pytest.approx(expected, abs=1e-5)  # the oracle prints 6 significant digits


@pytest.mark.parametrize("flags", [c.D3DXSPRITE_ALPHABLEND, 0, c.D3DXSPRITE_OBJECTSPACE])
def test_sprite_end_restores_every_state_as_the_oracle(flags: int) -> None:
    _, _, _, end, _ = _run_states(flags)
    oracle = _states(flags, "end")
    for name, value in end.items():
        assert value == int(oracle[name], 16), name


def test_sprite_donotsavestate_leaves_the_sprite_states_set() -> None:
    flags = c.D3DXSPRITE_DONOTSAVESTATE | c.D3DXSPRITE_ALPHABLEND
    device, begin, _, end, _ = _run_states(flags)
    oracle = _states(flags, "end")
    for name, value in end.items():
        if name not in WINDOWS:
            assert value == int(oracle[name], 16), name
    assert device.GetTexture(0) is not None


def test_sprite_without_alphablend_sets_blending_off_as_on_windows() -> None:
    # D3D9: the D3DXSPRITE page: ALPHABLEND "enables alpha blending with D3DRS_ALPHATESTENABLE set to TRUE";
    # without it Windows draws sprites opaque. The oracle (Wine's d3dx9) reads 1 and 0xff back.
    _, begin, _, _, _ = _run_states(0)
    assert begin["D3DRS_ALPHABLENDENABLE"] == 0
    assert begin["D3DRS_ALPHATESTENABLE"] == 0


def test_sprite_donotmodify_renderstate_changes_no_render_state_as_documented() -> None:
    # D3D9: the D3DXSPRITE page: "the device render state is not to be changed when Begin is called";
    # the oracle (Wine's d3dx9) sets them all the same
    _, begin, _, _, _ = _run_states(c.D3DXSPRITE_DONOTMODIFY_RENDERSTATE)
    assert begin["D3DRS_FILLMODE"] == c.D3DFILL_WIREFRAME
    assert begin["D3DRS_CULLMODE"] == c.D3DCULL_CW
    assert begin["D3DSAMP_ADDRESSU"] == c.D3DTADDRESS_MIRROR


def _oracle_image(name: str) -> np.ndarray:
    return np.asarray(Image.open(IMAGES / f"{name}.png")).astype(int)


def _point(device) -> None:
    device.SetSamplerState(0, c.D3DSAMP_MAGFILTER, c.D3DTEXF_POINT)
    device.SetSamplerState(0, c.D3DSAMP_MINFILTER, c.D3DTEXF_POINT)
    device.SetSamplerState(0, c.D3DSAMP_MIPFILTER, c.D3DTEXF_NONE)


def _scene(backend: str):
    device = make_device(64, 64, backend=backend)
    device.Clear(0, None, c.D3DCLEAR_TARGET | c.D3DCLEAR_ZBUFFER, 0xFF203040, 1.0, 0)
    device.BeginScene()
    return device, _texture(device), D3DXCreateSprite(device)


def _pixels(device) -> np.ndarray:
    device.EndScene()
    return device.GetRenderTarget(0).to_array()[:, :, :3].astype(int)


@pytest.mark.parametrize("backend", BACKENDS)
def test_sprite_positions_src_rect_centre_and_colour_match_the_oracle_exactly(backend: str) -> None:
    device, texture, sprite = _scene(backend)
    sprite.Begin(c.D3DXSPRITE_ALPHABLEND)
    _point(device)
    sprite.Draw(texture, None, None, D3DXVECTOR3(10, 12, 0), 0xFFFFFFFF)
    sprite.Draw(texture, None, None, D3DXVECTOR3(40, 3, 0), 0x80FF8040)
    sprite.Draw(texture, RECT(1, 1, 3, 4), D3DXVECTOR3(1, 1, 0), D3DXVECTOR3(30, 30, 0), 0xFFFFFFFF)
    sprite.Draw(texture, None, None, None, 0xFF00FFFF)
    sprite.End()
    assert np.array_equal(_pixels(device), _oracle_image("sprite_basic_point"))  # tolerance 0


@pytest.mark.parametrize("backend", BACKENDS)
def test_sprite_transform_scales_and_rotates_as_the_oracle_exactly(backend: str) -> None:
    device, texture, sprite = _scene(backend)
    sprite.Begin(c.D3DXSPRITE_ALPHABLEND)
    _point(device)
    sprite.SetTransform(D3DXMatrixMultiply(D3DXMatrixScaling(3, 2, 1), D3DXMatrixTranslation(20, 8, 0)))
    sprite.Draw(texture, None, None, None, 0xFFFFFFFF)
    quarter = D3DXMatrixRotationZ(np.float32(3.14159265) / 2)
    rotation = D3DXMatrixMultiply(quarter, D3DXMatrixTranslation(20, 40, 0))
    sprite.SetTransform(rotation)
    sprite.Draw(texture, None, None, D3DXVECTOR3(2, 1, 0), 0xFFFFFFFF)
    sprite.End()
    assert np.array_equal(_pixels(device), _oracle_image("sprite_transform"))  # tolerance 0


@pytest.mark.parametrize("backend", BACKENDS)
def test_sprite_without_alphablend_draws_opaque_as_on_windows(backend: str) -> None:
    device, texture, sprite = _scene(backend)
    sprite.Begin(0)
    _point(device)
    sprite.Draw(texture, None, None, D3DXVECTOR3(10, 10, 0), 0xFFFFFFFF)
    sprite.End()
    pixels, oracle = _pixels(device), _oracle_image("sprite_noblend_point")
    opaque = (np.array(TEXELS, np.uint32).reshape(4, 4) >> 24) == 0xFF
    # where the texels are opaque Windows and the oracle agree exactly
    assert np.array_equal(pixels[10:14, 10:14][opaque], oracle[10:14, 10:14][opaque])
    # D3D9: Windows writes the other texels' colours unblended (see the test above); the oracle blends
    rgb = np.array([[(t >> 16) & 255, (t >> 8) & 255, t & 255] for t in TEXELS]).reshape(4, 4, 3)
    assert np.array_equal(pixels[10:14, 10:14][~opaque], rgb[~opaque])


@pytest.mark.parametrize("backend", BACKENDS)
def test_sprite_default_filter_maps_texels_to_pixels_one_to_one(backend: str) -> None:
    # D3D9: at one texel per pixel the sprite's ANISOTROPIC filter reads each texel centre, so Windows
    # hardware draws the texels themselves; llvmpipe (the oracle, and the GL backend on this machine)
    # blurs them, so only the coverage is compared with the oracle, and the reference's texels exactly
    device, texture, sprite = _scene(backend)
    sprite.Begin(c.D3DXSPRITE_ALPHABLEND)
    sprite.Draw(texture, None, None, D3DXVECTOR3(10, 12, 0), 0xFFFFFFFF)
    sprite.End()
    pixels = _pixels(device)
    if backend == "reference":
        assert tuple(pixels[12, 10]) == (255, 0, 0) and tuple(pixels[14, 12]) == (0, 0, 64)
    covered = (pixels != (32, 48, 64)).any(-1)
    oracle_covered = (_oracle_image("sprite_basic") != (32, 48, 64)).any(-1)
    # the oracle covers the 4x4 pixels at (10, 12) and nothing around them; row 15 holds the texels of
    # alpha 0, which blend to the background unblurred
    assert oracle_covered[12:16, 10:14].all() and not oracle_covered[8:20, 6:18].sum() > 16
    assert covered[12:15, 10:14].all() and not covered[8:20, 6:18].sum() > 16


def _errors() -> dict[str, int]:
    wanted = {"draw_outside_begin", "flush_outside_begin", "end_outside_begin", "begin_twice",
              "draw_null_texture", "settransform_null"}  # fmt: skip
    return {p[0]: int(p[1], 16) for p in _probe_lines() if p[0] in wanted}


def test_sprite_calls_out_of_order_fail_as_on_the_oracle() -> None:
    errors = _errors()
    assert set(errors.values()) == {c.D3DERR_INVALIDCALL}
    device = make_device(16, 16, errors="return")
    texture = _texture(device)
    sprite = D3DXCreateSprite(device)
    device.BeginScene()
    assert sprite.Draw(texture, None, None, None, 0xFFFFFFFF) == errors["draw_outside_begin"]
    assert sprite.Flush() == errors["flush_outside_begin"]
    assert sprite.End() == errors["end_outside_begin"]
    assert sprite.Begin(0) == c.D3D_OK
    assert sprite.Begin(0) == errors["begin_twice"]
    assert sprite.Draw(None, None, None, None, 0xFFFFFFFF) == errors["draw_null_texture"]
    assert sprite.SetTransform(None) == errors["settransform_null"]
    assert sprite.End() == c.D3D_OK


def test_sprite_failure_names_the_method() -> None:
    device = make_device(16, 16)
    sprite = D3DXCreateSprite(device)
    with pytest.raises(D3DError, match="ID3DXSprite::End: End needs Begin first"):
        sprite.End()
    with pytest.raises(D3DError, match="D3DXCreateSprite: pDevice is NULL"):
        D3DXCreateSprite(None)


def test_sprite_transform_round_trips_and_objectspace_keeps_the_device_transforms() -> None:
    device = make_device(16, 16)
    sprite = D3DXCreateSprite(device)
    matrix = D3DXMatrixTranslation(1, 2, 3)
    sprite.SetTransform(matrix)
    assert sprite.GetTransform() == matrix
    view = D3DXMatrixTranslation(0, 0, 5)
    device.SetTransform(c.D3DTS_VIEW, view)
    device.BeginScene()
    sprite.Begin(c.D3DXSPRITE_OBJECTSPACE)
    assert device.GetTransform(c.D3DTS_VIEW) == view
    sprite.End()
    device.EndScene()
