"""D3DRS_WRAP0..15: texture coordinates interpolated the shorter way round a cylinder, by hand.

An 8-texel row (or column) of distinct texels, POINT-sampled under ADDRESS WRAP, on a 16 x 16 XYZRHW quad
(pixel centres on x = 0..15). Every probe is a whole texel away from a texel boundary, so it is exact
(TOLERANCE 0) on both backends; the wrap rule is backends/reference/primitives.py's ``wrap_texcoords``.
"""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np
import pytest
from helpers import make_device

from d3d9emu import (
    D3DCLEAR_TARGET,
    D3DFMT_A8R8G8B8,
    D3DFVF_DIFFUSE,
    D3DFVF_TEX1,
    D3DFVF_TEX2,
    D3DFVF_XYZ,
    D3DFVF_XYZRHW,
    D3DPOOL_MANAGED,
    D3DPT_LINELIST,
    D3DPT_TRIANGLEFAN,
    D3DPT_TRIANGLESTRIP,
    D3DRS_LIGHTING,
    D3DRS_WRAP0,
    D3DRS_WRAP1,
    D3DSAMP_ADDRESSU,
    D3DSAMP_ADDRESSV,
    D3DSAMP_MAGFILTER,
    D3DSAMP_MINFILTER,
    D3DTA_TEXTURE,
    D3DTADDRESS_WRAP,
    D3DTEXF_POINT,
    D3DTOP_SELECTARG1,
    D3DTSS_COLORARG1,
    D3DTSS_COLOROP,
    D3DTSS_TCI_CAMERASPACEPOSITION,
    D3DTSS_TEXCOORDINDEX,
    D3DWRAP_U,
    D3DWRAP_V,
    D3DWRAPCOORD_3,
    IDirect3DDevice9,
)
from d3d9emu.ffp.key import shader_key
from d3d9emu.fvf import decode_fvf
from d3d9emu.state import DeviceState

BACKENDS = ("gl", "reference")
SIZE = 16
TOLERANCE = 0  # in 1/255: POINT sampling of texels whose boundaries no probe comes near
TEXELS = 8


def red(texel: int) -> int:
    """The red byte of texel ``texel`` of the strip."""
    return 16 + 32 * texel


@pytest.fixture(params=BACKENDS)
def device(request: pytest.FixtureRequest) -> Iterator[IDirect3DDevice9]:
    dev = make_device(SIZE, SIZE, backend=request.param)
    dev.SetRenderState(D3DRS_LIGHTING, 0)
    for state, value in ((D3DSAMP_MAGFILTER, D3DTEXF_POINT), (D3DSAMP_MINFILTER, D3DTEXF_POINT),
                         (D3DSAMP_ADDRESSU, D3DTADDRESS_WRAP), (D3DSAMP_ADDRESSV, D3DTADDRESS_WRAP)):
        dev.SetSamplerState(0, state, value)
    dev.SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1)
    dev.SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TEXTURE)
    yield dev
    dev.Release()


def strip_texture(device: IDirect3DDevice9, vertical: bool = False) -> None:
    """An 8 x 1 (``vertical``: 1 x 8) texture, texel i red = red(i), on stage 0."""
    texels = np.array([0xFF000000 | red(i) << 16 | 0x80 for i in range(TEXELS)], dtype="<u4")
    width, height = (1, TEXELS) if vertical else (TEXELS, 1)
    texture = device.CreateTexture(width, height, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, None)
    locked = texture.LockRect(0, None, 0)
    locked.pBits[:height, : 4 * width] = texels.view(np.uint8).reshape(height, 4 * width)
    texture.UnlockRect(0)
    device.SetTexture(0, texture)


VERTEX = np.dtype([("p", "<f4", 4), ("diffuse", "<u4"), ("t0", "<f4", 2), ("t1", "<f4", 2)])
FVF = D3DFVF_XYZRHW | D3DFVF_DIFFUSE | D3DFVF_TEX2


def draw(device: IDirect3DDevice9, primitive: int, corners: list[tuple[float, float]],
         uvs: list[tuple[float, float]], count: int) -> np.ndarray:
    """Draws the XYZRHW vertices at ``corners`` with coordinate sets 0 and 1 ``uvs``; the red channel."""
    v = np.zeros(len(corners), VERTEX)
    v["p"] = [(x, y, 0.5, 1.0) for x, y in corners]
    v["diffuse"] = 0xFFFFFFFF
    v["t0"] = v["t1"] = uvs
    device.SetFVF(FVF)
    device.Clear(0, None, D3DCLEAR_TARGET, 0xFF000000, 1.0, 0)
    device.BeginScene()
    device.DrawPrimitiveUP(primitive, count, v, v.itemsize)
    device.EndScene()
    return device.GetRenderTarget(0).to_array()[:, :, 0].astype(np.int64)


LO, HI = -0.5, SIZE - 0.5
QUAD = [(LO, LO), (HI, LO), (LO, HI), (HI, HI)]  # strip order: top-left, top-right, bottom-left, ...


def across(left: float, right: float) -> list[tuple[float, float]]:
    """Strip coordinates with u going ``left`` -> ``right`` across the quad, v = 0.5."""
    return [(left, 0.5), (right, 0.5), (left, 0.5), (right, 0.5)]


def down(top: float, bottom: float) -> list[tuple[float, float]]:
    """Strip coordinates with v going ``top`` -> ``bottom`` down the quad, u = 0.5."""
    return [(0.5, top), (0.5, top), (0.5, bottom), (0.5, bottom)]


def assert_texels(values: np.ndarray, expected: dict[int, int]) -> None:
    """``values`` (a row or column of reds) at each probed position is the red of the expected texel."""
    got = {at: int(values[at]) for at in expected}
    want = {at: red(texel) for at, texel in expected.items()}
    assert all(abs(got[at] - want[at]) <= TOLERANCE for at in expected), (got, want)


# u = 0.9 + 0.2 t across the quad (t = (x + 0.5) / 16) when wrapped: texel 7 left of x = 8, texel 0 right
# of it. Unwrapped u = 0.9 - 0.8 t: x = 0 reads 7 (u 0.875), x = 4 reads 5 (0.675), x = 8 reads 3
# (0.475), x = 15 reads 1 (0.125).
WRAPPED_ROW = {0: 7, 3: 7, 6: 7, 9: 0, 12: 0, 15: 0}
PLANAR_ROW = {0: 7, 4: 5, 8: 3, 15: 1}


def test_wrap_u_takes_the_seam_not_the_middle(device: IDirect3DDevice9) -> None:
    strip_texture(device)
    device.SetRenderState(D3DRS_WRAP0, D3DWRAP_U)
    image = draw(device, D3DPT_TRIANGLESTRIP, QUAD, across(0.9, 0.1), 2)
    for y in (1, 7, 14):  # both triangles of the strip
        assert_texels(image[y], WRAPPED_ROW)


def test_wrap_off_interpolates_through_the_middle(device: IDirect3DDevice9) -> None:
    strip_texture(device)
    image = draw(device, D3DPT_TRIANGLESTRIP, QUAD, across(0.9, 0.1), 2)
    for y in (1, 7, 14):
        assert_texels(image[y], PLANAR_ROW)


def test_wrap_u_without_a_seam_changes_nothing(device: IDirect3DDevice9) -> None:
    strip_texture(device)
    device.SetRenderState(D3DRS_WRAP0, D3DWRAP_U)
    image = draw(device, D3DPT_TRIANGLESTRIP, QUAD, across(0.2, 0.6), 2)
    # u = 0.2 + 0.4 t: x = 0 reads 1 (0.2125), x = 8 reads 3 (0.4125), x = 15 reads 4 (0.5875)
    assert_texels(image[5], {0: 1, 8: 3, 15: 4})


def test_wrap_v_only(device: IDirect3DDevice9) -> None:
    strip_texture(device, vertical=True)
    device.SetRenderState(D3DRS_WRAP0, D3DWRAP_V)
    image = draw(device, D3DPT_TRIANGLESTRIP, QUAD, down(0.9, 0.1), 2)
    for x in (1, 8, 14):
        assert_texels(image[:, x], WRAPPED_ROW)


def test_wrap_u_leaves_a_v_seam_alone(device: IDirect3DDevice9) -> None:
    strip_texture(device, vertical=True)
    device.SetRenderState(D3DRS_WRAP0, D3DWRAP_U)
    image = draw(device, D3DPT_TRIANGLESTRIP, QUAD, down(0.9, 0.1), 2)
    for x in (1, 8, 14):
        assert_texels(image[:, x], PLANAR_ROW)


def test_wrap_follows_the_set_texcoordindex_names(device: IDirect3DDevice9) -> None:
    strip_texture(device)
    device.SetTextureStageState(0, D3DTSS_TEXCOORDINDEX, 1)
    device.SetRenderState(D3DRS_WRAP0, D3DWRAP_U)  # set 0: no stage reads it
    assert_texels(draw(device, D3DPT_TRIANGLESTRIP, QUAD, across(0.9, 0.1), 2)[7], PLANAR_ROW)
    device.SetRenderState(D3DRS_WRAP1, D3DWRAP_U)
    assert_texels(draw(device, D3DPT_TRIANGLESTRIP, QUAD, across(0.9, 0.1), 2)[7], WRAPPED_ROW)


def test_wrap_on_a_fan(device: IDirect3DDevice9) -> None:
    # the fan's triangles (1, 2, 0) and (2, 3, 0) in D3D9 order: each first vertex stays
    strip_texture(device)
    device.SetRenderState(D3DRS_WRAP0, D3DWRAP_U)
    corners = [(LO, LO), (HI, LO), (HI, HI), (LO, HI)]
    uvs = [(0.9, 0.5), (0.1, 0.5), (0.1, 0.5), (0.9, 0.5)]
    image = draw(device, D3DPT_TRIANGLEFAN, corners, uvs, 2)
    for y in (1, 7, 14):
        assert_texels(image[y], WRAPPED_ROW)


def test_wrap_on_lines(device: IDirect3DDevice9) -> None:
    # A line from x = 0 to x = 16 on row 3 (it draws pixels 0..15): u = 0.9 + 0.2 x / 16 wrapped, texel 7
    # up to x = 7 and 0 from x = 9; unwrapped u = 0.9 - 0.8 x / 16: x = 0 reads 7, x = 8 reads 3 (0.5 is
    # the boundary: not probed), x = 12 reads 2 (0.3).
    strip_texture(device)
    corners = [(0.0, 3.0), (16.0, 3.0)]
    uvs = [(0.9, 0.5), (0.1, 0.5)]
    assert_texels(draw(device, D3DPT_LINELIST, corners, uvs, 1)[3], {0: 7, 4: 5, 12: 2})
    device.SetRenderState(D3DRS_WRAP0, D3DWRAP_U)
    assert_texels(draw(device, D3DPT_LINELIST, corners, uvs, 1)[3], {0: 7, 3: 7, 6: 7, 9: 0, 12: 0, 15: 0})


# --- the key -------------------------------------------------------------------------------------


def _key_state(texcoord_index: int = 0, textured: bool = True) -> DeviceState:
    state = DeviceState(SIZE, SIZE)
    state.texture_stage_states[0][D3DTSS_COLOROP] = D3DTOP_SELECTARG1
    state.texture_stage_states[0][D3DTSS_COLORARG1] = D3DTA_TEXTURE
    state.texture_stage_states[0][D3DTSS_TEXCOORDINDEX] = texcoord_index
    if textured:
        state.textures[0] = _Texture2D()
    return state


class _Texture2D:
    kind = 1  # TextureKind.TEX2D


LAYOUT = decode_fvf(D3DFVF_XYZRHW | D3DFVF_TEX1)


def test_key_without_wrap_bits_is_unchanged() -> None:
    state = _key_state()
    plain = shader_key(state, LAYOUT)
    assert plain.stages[0].texcoord is not None and plain.stages[0].texcoord.wrap == 0
    state.render_states[D3DRS_WRAP0] = D3DWRAP_U
    wrapped = shader_key(state, LAYOUT)
    assert wrapped != plain and wrapped.stages[0].texcoord.wrap == 0b0001
    state.render_states[D3DRS_WRAP0] = 0
    assert shader_key(state, LAYOUT) == plain


def test_key_ignores_wrap_of_a_set_no_stage_reads() -> None:
    state = _key_state()
    plain = shader_key(state, LAYOUT)
    state.render_states[D3DRS_WRAP1] = D3DWRAP_U | D3DWRAP_V
    assert shader_key(state, LAYOUT) == plain


def test_key_ignores_wrap_on_an_untextured_draw() -> None:
    state = _key_state(textured=False)
    plain = shader_key(state, LAYOUT)
    state.render_states[D3DRS_WRAP0] = D3DWRAP_U | D3DWRAP_V
    assert shader_key(state, LAYOUT) == plain


def test_key_keeps_only_components_that_exist_and_are_read() -> None:
    state = _key_state()
    # a 2D texture on a 2-float set: W and the fourth direction have nothing to wrap
    state.render_states[D3DRS_WRAP0] = D3DWRAP_V | D3DWRAPCOORD_3 | 4
    assert shader_key(state, LAYOUT).stages[0].texcoord.wrap == 0b0010


def test_key_of_generated_coordinates_wraps_by_the_index() -> None:
    # D3D9: with a D3DTSS_TCI_ mode the index only picks D3DRS_WRAPn
    state = _key_state(texcoord_index=D3DTSS_TCI_CAMERASPACEPOSITION | 1)
    layout = decode_fvf(D3DFVF_XYZ | D3DFVF_TEX1)
    state.render_states[D3DRS_WRAP0] = D3DWRAP_U
    assert shader_key(state, layout).stages[0].texcoord.wrap == 0
    state.render_states[D3DRS_WRAP1] = D3DWRAP_U
    assert shader_key(state, layout).stages[0].texcoord.wrap == 0b0001
