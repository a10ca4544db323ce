"""Windows' results of Wine's d3d9 conformance tests (dlls/d3d9/tests/visual.c): the texture stages.

Each test names the visual.c test it transcribes: the same textures, states, probe pixels and
``color_match`` tolerance, on a 640x480 device as visual.c's create_device makes (D24S8 depth).
visual.c's expectations are what Windows drivers draw; where it accepts one result per vendor, so does
the test. visual.c's vertex declarations are written as the equal FVFs (D3DFVF_TEXCOORDSIZEn for the
component count), with the vertex data in FVF order. The cases and colours are in windows_texture_cases.py.
"""

from __future__ import annotations

import warnings
from collections.abc import Iterator, Sequence

import numpy as np
import pytest
from windows_texture_cases import (
    BLENDING_DEFAULT_STAGE,
    BUMP,
    PROJECTED_GROUPS,
    QUARTERS,
    RED,
    TEXOP_CASES,
    TEXTURE_BLENDING_CASES,
)
from windows_visual_helpers import (
    BACKENDS,
    IDENTITY,
    color_match,
    device_640x480,
    matrix,
    mismatches,
    pack,
    pixel,
    pixels,
)

from d3d9emu import (
    D3DCLEAR_TARGET,
    D3DCLEAR_ZBUFFER,
    D3DFMT_A8R8G8B8,
    D3DFMT_L8,
    D3DFMT_V8U8,
    D3DFMT_X8R8G8B8,
    D3DFVF_DIFFUSE,
    D3DFVF_TEX1,
    D3DFVF_TEX3,
    D3DFVF_TEXCOORDSIZE2,
    D3DFVF_TEXCOORDSIZE3,
    D3DFVF_TEXCOORDSIZE4,
    D3DFVF_XYZ,
    D3DFVF_XYZRHW,
    D3DPOOL_MANAGED,
    D3DPT_TRIANGLESTRIP,
    D3DRS_LIGHTING,
    D3DRS_TEXTUREFACTOR,
    D3DSAMP_ADDRESSU,
    D3DSAMP_ADDRESSV,
    D3DSAMP_ADDRESSW,
    D3DSAMP_MAGFILTER,
    D3DSAMP_MINFILTER,
    D3DSAMP_MIPFILTER,
    D3DSAMP_SRGBTEXTURE,
    D3DTA_ALPHAREPLICATE,
    D3DTA_CURRENT,
    D3DTA_DIFFUSE,
    D3DTA_SPECULAR,
    D3DTA_TEMP,
    D3DTA_TEXTURE,
    D3DTA_TFACTOR,
    D3DTADDRESS_CLAMP,
    D3DTEXF_NONE,
    D3DTEXF_POINT,
    D3DTOP_ADD,
    D3DTOP_DISABLE,
    D3DTOP_DOTPRODUCT3,
    D3DTOP_MODULATE,
    D3DTOP_SELECTARG1,
    D3DTOP_SUBTRACT,
    D3DTS_TEXTURE0,
    D3DTS_TEXTURE1,
    D3DTSS_ALPHAARG1,
    D3DTSS_ALPHAOP,
    D3DTSS_COLORARG0,
    D3DTSS_COLORARG1,
    D3DTSS_COLORARG2,
    D3DTSS_COLOROP,
    D3DTSS_RESULTARG,
    D3DTSS_TEXCOORDINDEX,
    D3DTSS_TEXTURETRANSFORMFLAGS,
    D3DTTFF_COUNT1,
    D3DTTFF_COUNT2,
    D3DTTFF_COUNT4,
    D3DTTFF_DISABLE,
    FALSE,
    IDirect3DDevice9,
    IDirect3DTexture9,
)
from d3d9emu.device import EmulatorWarning

XYZ_DIFFUSE = D3DFVF_XYZ | D3DFVF_DIFFUSE
ZERO = ((0.0,) * 4,) * 4


@pytest.fixture(autouse=True)
def _stored_only_states_are_expected() -> Iterator[None]:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", EmulatorWarning)
        yield


def _texture(device: IDirect3DDevice9, rows: np.ndarray, fmt: int) -> IDirect3DTexture9:
    """A one-level MANAGED texture whose level 0 holds ``rows``: (height, width * bytes per texel) bytes."""
    height, row_bytes = rows.shape
    bytes_per_texel = {D3DFMT_L8: 1, D3DFMT_V8U8: 2}.get(fmt, 4)
    texture = device.CreateTexture(row_bytes // bytes_per_texel, height, 1, 0, fmt, D3DPOOL_MANAGED, None)
    locked = texture.LockRect(0, None, 0)
    locked.pBits[:height, :row_bytes] = rows
    texture.UnlockRect(0)
    return texture


def _dwords(values: Sequence[Sequence[int]]) -> np.ndarray:
    """Rows of D3DCOLOR texels as their little-endian bytes."""
    return np.array(values, dtype="<u4").view(np.uint8).reshape(len(values), -1)


def _draw_strip(device: IDirect3DDevice9, data: bytes, stride: int) -> None:
    device.BeginScene()
    device.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, data, stride)
    device.EndScene()


def _full_quad(diffuse: int) -> bytes:
    return pack("3fI", [(x, y, 0.1, diffuse) for x, y in ((-1, -1), (-1, 1), (1, -1), (1, 1))])


def _argb(device: IDirect3DDevice9, x: int, y: int) -> int:
    """visual.c's get_readback_color on an A8R8G8B8 render target: 0xAARRGGBB."""
    r, g, b, a = (int(v) for v in device.GetRenderTarget(0).to_array()[y, x])
    return (a << 24) | (r << 16) | (g << 8) | b


def _argb_match(c1: int, c2: int, max_diff: int) -> bool:
    return all(abs(((c1 >> s) & 0xFF) - ((c2 >> s) & 0xFF)) <= max_diff for s in (0, 8, 16, 24))


def _unlit(backend: str, **kwargs: int) -> IDirect3DDevice9:
    device = device_640x480(backend, **kwargs)
    device.SetRenderState(D3DRS_LIGHTING, FALSE)
    return device


# --- texop_test -------------------------------------------------------------------------------------
@pytest.mark.parametrize("op", list(TEXOP_CASES))
@pytest.mark.parametrize("backend", BACKENDS)
def test_texop_test(backend: str, op: str) -> None:
    """visual.c texop_test (Windows): every plain D3DTOP with ARG0 DIFFUSE (0x55ff0000), ARG1 TEXTURE
    (0x9900ff00), ARG2 TFACTOR (0xdd333333). Tolerance 3, as visual.c."""
    top, expected = TEXOP_CASES[op]
    device = _unlit(backend)
    device.SetTexture(0, _texture(device, _dwords([[0x9900FF00]]), D3DFMT_A8R8G8B8))
    device.SetTextureStageState(0, D3DTSS_COLORARG0, D3DTA_DIFFUSE)
    device.SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TEXTURE)
    device.SetTextureStageState(0, D3DTSS_COLORARG2, D3DTA_TFACTOR)
    device.SetTextureStageState(1, D3DTSS_COLOROP, D3DTOP_DISABLE)
    device.SetRenderState(D3DRS_TEXTUREFACTOR, 0xDD333333)
    device.Clear(0, None, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0x00000000, 1.0, 0)
    device.SetTextureStageState(0, D3DTSS_COLOROP, top)
    device.SetFVF(XYZ_DIFFUSE | D3DFVF_TEX1)
    quad = pack("3fI2f", [(x, y, 0.1, 0x55FF0000, x, y) for x, y in ((-1, -1), (-1, 1), (1, -1), (1, 1))])
    _draw_strip(device, quad, 24)
    assert color_match(got := pixel(pixels(device), 320, 240), expected, 3), f"0x{got:06x}"


# --- texop_range_test, alphareplicate_test, dp3_alpha_test, tssargtemp_test, test_color_clamping ---------
@pytest.mark.parametrize("backend", BACKENDS)
def test_texop_range_test_saturates_each_stage(backend: str) -> None:
    """visual.c texop_range_test (Windows): D3D9 saturates each stage's result: white + white then - 0.5
    gives 0x808080; black - 0.5 then + white gives white. Tolerance 1."""
    device = _unlit(backend)
    device.SetFVF(XYZ_DIFFUSE)
    device.SetRenderState(D3DRS_TEXTUREFACTOR, 0x80808080)
    for stage, op, arg1, arg2 in (
        (0, D3DTOP_ADD, D3DTA_DIFFUSE, D3DTA_DIFFUSE),
        (1, D3DTOP_SUBTRACT, D3DTA_CURRENT, D3DTA_TFACTOR),
    ):
        device.SetTextureStageState(stage, D3DTSS_COLORARG1, arg1)
        device.SetTextureStageState(stage, D3DTSS_COLORARG2, arg2)
        device.SetTextureStageState(stage, D3DTSS_COLOROP, op)
    device.Clear(0, None, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0x00000000, 1.0, 0)
    _draw_strip(device, _full_quad(0xFFFFFFFF), 16)
    assert color_match(got := pixel(pixels(device), 320, 240), 0x808080, 1), f"above 1: 0x{got:06x}"

    device.SetTexture(0, _texture(device, _dwords([[0x00000000]]), D3DFMT_A8R8G8B8))
    for stage, op, arg1, arg2 in (
        (0, D3DTOP_SUBTRACT, D3DTA_TEXTURE, D3DTA_TFACTOR),
        (1, D3DTOP_ADD, D3DTA_CURRENT, D3DTA_DIFFUSE),
    ):
        device.SetTextureStageState(stage, D3DTSS_COLORARG1, arg1)
        device.SetTextureStageState(stage, D3DTSS_COLORARG2, arg2)
        device.SetTextureStageState(stage, D3DTSS_COLOROP, op)
    _draw_strip(device, _full_quad(0xFFFFFFFF), 16)
    assert color_match(got := pixel(pixels(device), 320, 240), 0xFFFFFF, 1), f"below 0: 0x{got:06x}"


@pytest.mark.parametrize("backend", BACKENDS)
def test_alphareplicate_test(backend: str) -> None:
    """visual.c alphareplicate_test (Windows): DIFFUSE | ALPHAREPLICATE of 0x80ff00ff is grey
    0x808080. Tolerance 1."""
    device = _unlit(backend)
    device.Clear(0, None, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0x00000000, 1.0, 0)
    device.SetFVF(XYZ_DIFFUSE)
    device.SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1)
    device.SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_DIFFUSE | D3DTA_ALPHAREPLICATE)
    _draw_strip(device, _full_quad(0x80FF00FF), 16)
    assert color_match(got := pixel(pixels(device), 320, 240), 0x808080, 1), f"0x{got:06x}"


@pytest.mark.parametrize("backend", BACKENDS)
def test_dp3_alpha_test_dotproduct3_writes_alpha(backend: str) -> None:
    """visual.c dp3_alpha_test (Windows): DOTPRODUCT3 as the colour op writes its result to alpha too,
    whatever ALPHAOP says; the next stage's ALPHAOP DISABLE passes it on and CURRENT | ALPHAREPLICATE
    reads it: (0.5, 0.5, 0.75) . white -> 0.5 -> 0x808080. Tolerance 4, as visual.c."""
    device = _unlit(backend)
    device.Clear(0, None, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0x00000000, 1.0, 0)
    device.SetFVF(XYZ_DIFFUSE)
    for stage, state, value in (
        (0, D3DTSS_COLOROP, D3DTOP_DOTPRODUCT3),
        (0, D3DTSS_COLORARG1, D3DTA_DIFFUSE),
        (0, D3DTSS_COLORARG2, D3DTA_TFACTOR),
        (0, D3DTSS_ALPHAOP, D3DTOP_SELECTARG1),
        (0, D3DTSS_ALPHAARG1, D3DTA_DIFFUSE),
        (1, D3DTSS_COLOROP, D3DTOP_SELECTARG1),
        (1, D3DTSS_COLORARG1, D3DTA_CURRENT | D3DTA_ALPHAREPLICATE),
        (1, D3DTSS_ALPHAOP, D3DTOP_DISABLE),
    ):
        device.SetTextureStageState(stage, state, value)
    device.SetRenderState(D3DRS_TEXTUREFACTOR, 0xFFFFFFFF)
    _draw_strip(device, _full_quad(0x408080C0), 16)
    assert color_match(got := pixel(pixels(device), 320, 240), 0x808080, 4), f"0x{got:06x}"


@pytest.mark.parametrize("backend", BACKENDS)
def test_tssargtemp_test(backend: str) -> None:
    """visual.c tssargtemp_test (Windows): stage 1 writes TFACTOR to TEMP and leaves CURRENT red; stage 2
    adds them: yellow. Exact."""
    device = _unlit(backend)
    device.Clear(0, None, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xFF000000, 1.0, 0)
    for stage, state, value in (
        (0, D3DTSS_COLOROP, D3DTOP_SELECTARG1),
        (0, D3DTSS_COLORARG1, D3DTA_DIFFUSE),
        (1, D3DTSS_COLOROP, D3DTOP_SELECTARG1),
        (1, D3DTSS_COLORARG1, D3DTA_TFACTOR),
        (1, D3DTSS_RESULTARG, D3DTA_TEMP),
        (2, D3DTSS_COLOROP, D3DTOP_ADD),
        (2, D3DTSS_COLORARG1, D3DTA_CURRENT),
        (2, D3DTSS_COLORARG2, D3DTA_TEMP),
        (3, D3DTSS_COLOROP, D3DTOP_DISABLE),
    ):
        device.SetTextureStageState(stage, state, value)
    device.SetRenderState(D3DRS_TEXTUREFACTOR, 0x0000FF00)
    device.SetFVF(XYZ_DIFFUSE)
    _draw_strip(device, _full_quad(0x00FF0000), 16)
    assert pixel(pixels(device), 320, 240) == 0xFFFF00


@pytest.mark.parametrize("backend", BACKENDS)
def test_color_clamping_fixed_function(backend: str) -> None:
    """visual.c test_color_clamping, its fixed-function case (Windows): a vertex without colours is diffuse
    white, specular black; ADD(DIFFUSE, SPECULAR) then MODULATE(TFACTOR 0x404040,
    CURRENT) -> 0x404040. Tolerance 1."""
    device = _unlit(backend)
    device.SetRenderState(D3DRS_TEXTUREFACTOR, 0xFF404040)
    for stage, state, value in (
        (0, D3DTSS_COLOROP, D3DTOP_ADD),
        (0, D3DTSS_COLORARG1, D3DTA_DIFFUSE),
        (0, D3DTSS_COLORARG2, D3DTA_SPECULAR),
        (1, D3DTSS_COLOROP, D3DTOP_MODULATE),
        (1, D3DTSS_COLORARG1, D3DTA_TFACTOR),
        (1, D3DTSS_COLORARG2, D3DTA_CURRENT),
    ):
        device.SetTextureStageState(stage, state, value)
    device.SetFVF(D3DFVF_XYZ)
    device.Clear(0, None, D3DCLEAR_TARGET, 0xFF00FF00, 0.0, 0)
    quad = pack("3f", [(x, y, 0.1) for x, y in ((-1, -1), (-1, 1), (1, -1), (1, 1))])
    _draw_strip(device, quad, 12)
    assert color_match(got := pixel(pixels(device), 320, 240), 0x404040, 1), f"0x{got:06x}"


# --- test_texture_blending ------------------------------------------------------------------------------
@pytest.mark.parametrize("case", range(len(TEXTURE_BLENDING_CASES)))
@pytest.mark.parametrize("backend", BACKENDS)
def test_texture_blending(backend: str, case: int) -> None:
    """visual.c test_texture_blending (Windows): every stage reset (stage 0 COLOROP DISABLE too), then the
    case's states; diffuse 0x80ffff02 without texture coordinates; BUMP is a 1x1 V8U8 (0, -1), RED a 1x1
    A8R8G8B8 0x00ff0000. Checks alpha too (A8R8G8B8 back buffer), tolerance 1 on each channel. Covers:
    DISABLE at stage 0 outputs the diffuse colour; TEMP starts as 0; a BUMPENVMAP stage writes nothing
    (its alpha op and RESULTARG are ignored); per-stage D3DTSS_CONSTANT."""
    expected, stages = TEXTURE_BLENDING_CASES[case]
    device = _unlit(backend, back_buffer_format=D3DFMT_A8R8G8B8)
    textures = {
        BUMP: _texture(device, np.array([[0x00, 0xFF]], np.uint8), D3DFMT_V8U8),
        RED: _texture(device, _dwords([[0x00FF0000]]), D3DFMT_A8R8G8B8),
    }
    device.SetFVF(XYZ_DIFFUSE)
    for stage in range(8):
        for state, value in BLENDING_DEFAULT_STAGE:
            device.SetTextureStageState(stage, state, value)
        kind, states = stages[stage] if stage < len(stages) else ("", ())
        for state, value in states:
            device.SetTextureStageState(stage, state, value)
        device.SetTexture(stage, textures.get(kind))
    device.Clear(0, None, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xFF00FF00, 1.0, 0)
    _draw_strip(device, _full_quad(0x80FFFF02), 16)
    assert _argb_match(got := _argb(device, 320, 240), expected, 1), f"0x{got:08x}, expected 0x{expected:08x}"


# --- texture_transform_flags_test -----------------------------------------------------------------------
def _gradient_device(backend: str) -> IDirect3DDevice9:
    """texture_transform_flags_test's setup: a 1024x1024 X8R8G8B8 texture with red = y / 1024 and green =
    x / 1024, point sampled and clamped, stage 0 SELECTARG1 TEXTURE."""
    device = _unlit(backend)
    size = 1024
    ramp = (np.arange(size, dtype=np.float64) / size * 255.0).astype(np.uint8)
    texels = np.zeros((size, size, 4), np.uint8)
    texels[:, :, 1] = ramp[None, :]
    texels[:, :, 2] = ramp[:, None]
    texels[:, :, 3] = 255
    device.SetTexture(0, _texture(device, texels.reshape(size, size * 4), D3DFMT_X8R8G8B8))
    device.SetSamplerState(0, D3DSAMP_SRGBTEXTURE, FALSE)
    device.SetSamplerState(0, D3DSAMP_MAGFILTER, D3DTEXF_POINT)
    device.SetSamplerState(0, D3DSAMP_MINFILTER, D3DTEXF_POINT)
    device.SetSamplerState(0, D3DSAMP_MIPFILTER, D3DTEXF_NONE)
    for address in (D3DSAMP_ADDRESSU, D3DSAMP_ADDRESSV, D3DSAMP_ADDRESSW):
        device.SetSamplerState(0, address, D3DTADDRESS_CLAMP)
    device.SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1)
    device.SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TEXTURE)
    device.Clear(0, None, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xFF0000FF, 1.0, 0)
    return device


def _tex_quad(x0: float, y0: float, coords: Sequence[float]) -> bytes:
    """A quarter-screen strip (x0..x0+1, y0..y0+1) whose vertices all carry ``coords``."""
    rows = [(x, y, 0.1, *coords) for x, y in ((x0, y0), (x0, y0 + 1), (x0 + 1, y0), (x0 + 1, y0 + 1))]
    return pack(f"3f{len(coords)}f", rows)


def _m(**entries: float) -> object:
    """A matrix of zeros but the entries named m<row><column> (visual.c's U(mat).m[row][column])."""
    rows = [[0.0] * 4 for _ in range(4)]
    for name, value in entries.items():
        rows[int(name[1])][int(name[2])] = value
    return matrix(rows)


@pytest.mark.parametrize("backend", BACKENDS)
def test_texture_transform_flags_test_untransformed_and_pretransformed(backend: str) -> None:
    """visual.c texture_transform_flags_test, first scene (Windows): TTFF DISABLE ignores the (zero) texture
    matrix; COUNT2 applies it; a 2-component set reaches the matrix as (u, v, 1, 0); a pretransformed
    (XYZRHW) vertex's coordinates skip the matrix. visual.c: exact for the black quad, else tolerance 1."""
    device = _gradient_device(backend)
    device.SetFVF(D3DFVF_XYZ | D3DFVF_TEX1)
    device.BeginScene()
    device.SetTransform(D3DTS_TEXTURE0, matrix(ZERO))
    device.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, _tex_quad(-1, -1, (1.0, 1.0)), 20)
    device.SetTextureStageState(0, D3DTSS_TEXTURETRANSFORMFLAGS, D3DTTFF_COUNT2)
    device.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, _tex_quad(-1, 0, (1.0, 1.0)), 20)
    device.SetTransform(D3DTS_TEXTURE0, _m(m20=1.0, m31=1.0))
    device.SetTextureStageState(0, D3DTSS_TEXTURETRANSFORMFLAGS, D3DTTFF_COUNT4)
    device.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, _tex_quad(0, 0, (0.5, 0.5)), 20)
    device.SetTransform(D3DTS_TEXTURE0, matrix(ZERO))
    device.SetFVF(D3DFVF_XYZRHW | D3DFVF_TEX1)
    device.SetTextureStageState(0, D3DTSS_TEXTURETRANSFORMFLAGS, D3DTTFF_COUNT2)
    rhw = pack(
        "6f", [(x, y, 0.1, 1.0, 0.0, 1.0) for x, y in ((320, 480), (320, 240), (640, 480), (640, 240))]
    )
    device.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, rhw, 24)
    device.EndScene()
    image = pixels(device)
    assert pixel(image, 160, 120) == 0x000000
    assert mismatches(image, [(160, 360, 0xFFFF00), (480, 120, 0x00FF00), (480, 360, 0xFF0000)], 1) == []


@pytest.mark.parametrize("backend", BACKENDS)
def test_texture_transform_flags_test_padding_and_count1(backend: str) -> None:
    """visual.c texture_transform_flags_test, second scene (Windows): the padded third component (1) reaches
    the matrix under COUNT2; COUNT1 on a 2D texture is DISABLE on Nvidia and COUNT2 on ATI, and visual.c
    accepts both. Exact for the black quad, else tolerance 1."""
    device = _gradient_device(backend)
    device.SetFVF(D3DFVF_XYZ | D3DFVF_TEX1)
    device.BeginScene()
    device.SetTransform(D3DTS_TEXTURE0, _m(m21=1.0))
    device.SetTextureStageState(0, D3DTSS_TEXTURETRANSFORMFLAGS, D3DTTFF_COUNT2)
    device.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, _tex_quad(-1, -1, (0.8, 0.2)), 20)
    device.SetTextureStageState(0, D3DTSS_TEXTURETRANSFORMFLAGS, D3DTTFF_COUNT1)
    device.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, _tex_quad(0, -1, (0.8, 0.2)), 20)
    device.SetTransform(D3DTS_TEXTURE0, matrix(ZERO))
    device.SetTextureStageState(0, D3DTSS_TEXTURETRANSFORMFLAGS, D3DTTFF_COUNT2)
    device.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, _tex_quad(-1, 0, (0.5, 1.0)), 20)
    device.SetTextureStageState(0, D3DTSS_TEXTURETRANSFORMFLAGS, D3DTTFF_COUNT1)
    device.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, _tex_quad(0, 0, (0.5, 1.0)), 20)
    device.EndScene()
    image = pixels(device)
    assert color_match(got := pixel(image, 160, 360), 0xFF0000, 1), f"bottom left 0x{got:06x}"
    assert pixel(image, 160, 120) == 0x000000
    top_right, bottom_right = pixel(image, 480, 120), pixel(image, 480, 360)
    nvidia = color_match(top_right, 0xFF8000, 1) and color_match(bottom_right, 0x33CC00, 1)
    ati = top_right == 0x000000 and color_match(bottom_right, 0xFF0000, 1)
    assert nvidia or ati, f"COUNT1: top right 0x{top_right:06x}, bottom right 0x{bottom_right:06x}"


_SIZE_FVF = {2: D3DFVF_TEXCOORDSIZE2(0), 3: D3DFVF_TEXCOORDSIZE3(0), 4: D3DFVF_TEXCOORDSIZE4(0)}


def _check_rect(image: np.ndarray, rect: tuple[int, int, int, int]) -> list[str]:
    """visual.c check_rect: white 1 pixel inside each corner of ``rect``, black 1 pixel outside."""
    left, top, right, bottom = rect
    probes = []
    for xs in ((left - 1, left + 1), (right + 1, right - 1)):
        for ys in ((top - 1, top + 1), (bottom + 1, bottom - 1)):
            for x_side, x in enumerate(xs):
                for y_side, y in enumerate(ys):
                    probes.append((x, y, 0xFFFFFF if x_side == 1 and y_side == 1 else 0x000000))
    return mismatches(image, probes, 0)


@pytest.mark.parametrize("group", list(PROJECTED_GROUPS))
@pytest.mark.parametrize("backend", BACKENDS)
def test_texture_transform_flags_test_projected(backend: str, group: str) -> None:
    """visual.c texture_transform_flags_test, projected textures (Windows): COUNTn | PROJECTED divides by the
    n-th component; PROJECTED alone or 0xFFFFFFFF divides by the set's last component; a 2-component set
    divides by its padded 1 (draws as non-projected); GetTextureStageState returns the flags as set. A 4x4
    L8 texture with only texel (1, 1) white, coordinates (0..4, 0..4, 4, 6). Exact, as visual.c."""
    device = _unlit(backend)
    texels = np.zeros((4, 4), np.uint8)
    texels[1, 1] = 0xFF
    device.SetTexture(0, _texture(device, texels, D3DFMT_L8))
    for state, value in (
        (D3DSAMP_MAGFILTER, D3DTEXF_POINT),
        (D3DSAMP_MINFILTER, D3DTEXF_POINT),
        (D3DSAMP_MIPFILTER, D3DTEXF_NONE),
        (D3DSAMP_ADDRESSU, D3DTADDRESS_CLAMP),
        (D3DSAMP_ADDRESSV, D3DTADDRESS_CLAMP),
    ):
        device.SetSamplerState(0, state, value)
    device.SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1)
    device.SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TEXTURE)
    device.SetTransform(D3DTS_TEXTURE0, matrix(IDENTITY))
    device.Clear(0, None, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xFF203040, 1.0, 0)
    device.BeginScene()
    for flags, components, quarter, _ in PROJECTED_GROUPS[group]:
        x0, y0 = QUARTERS[quarter]
        device.SetFVF(D3DFVF_XYZ | D3DFVF_TEX1 | _SIZE_FVF[components])
        device.SetTextureStageState(0, D3DTSS_TEXTURETRANSFORMFLAGS, flags)
        assert device.GetTextureStageState(0, D3DTSS_TEXTURETRANSFORMFLAGS) == flags
        rows = [
            (x, y, 0.1, *(s, t, 4.0, 6.0)[:components])
            for x, y, s, t in ((x0, y0, 0, 0), (x0, y0 + 1, 0, 4), (x0 + 1, y0, 4, 0), (x0 + 1, y0 + 1, 4, 4))
        ]
        device.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, pack(f"{3 + components}f", rows), 4 * (3 + components))
    device.EndScene()
    image = pixels(device)
    failures = [
        f"{hex(flags)}: {miss}"
        for flags, _, _, rect in PROJECTED_GROUPS[group]
        for miss in _check_rect(image, rect)
    ]
    assert failures == []


# --- test_texcoordindex ---------------------------------------------------------------------------------
_TEXCOORDINDEX_QUAD = pack(
    "9f",
    [
        (-1.0, -1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0),
        (-1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 0.0),
        (1.0, -1.0, 0.0, 1.0, 1.0, 1.0, 0.0, 0.0, 1.0),
        (1.0, 1.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 0.0),
    ],
)
_CORNERS = [(160, 120), (480, 120), (160, 360), (480, 360)]


@pytest.mark.parametrize("backend", BACKENDS)
def test_texcoordindex(backend: str) -> None:
    """visual.c test_texcoordindex (Windows): stage 0 samples with set 1, stage 1 with set 0, then set 2; a
    COUNT2 D3DTS_TEXTURE1 keeping only u applies to stage 1 (the stage, not the set). Two 2x2 point-sampled
    textures, tolerance 2."""
    device = _unlit(backend)
    device.SetTexture(
        0, _texture(device, _dwords([[0xFF000000, 0xFF00FF00], [0xFF0000FF, 0xFF00FFFF]]), D3DFMT_A8R8G8B8)
    )
    device.SetTexture(
        1, _texture(device, _dwords([[0xFF000000, 0xFF0000FF], [0xFFFF0000, 0xFFFF00FF]]), D3DFMT_A8R8G8B8)
    )
    device.SetFVF(D3DFVF_XYZ | D3DFVF_TEX3)
    for stage, state, value in (
        (0, D3DTSS_COLOROP, D3DTOP_SELECTARG1),
        (0, D3DTSS_COLORARG1, D3DTA_TEXTURE),
        (1, D3DTSS_COLOROP, D3DTOP_ADD),
        (1, D3DTSS_COLORARG1, D3DTA_TEXTURE),
        (1, D3DTSS_COLORARG2, D3DTA_CURRENT),
        (2, D3DTSS_COLOROP, D3DTOP_DISABLE),
        (0, D3DTSS_TEXCOORDINDEX, 1),
        (1, D3DTSS_TEXCOORDINDEX, 0),
    ):
        device.SetTextureStageState(stage, state, value)

    def draw(expected: list[int]) -> list[str]:
        device.Clear(0, None, D3DCLEAR_TARGET, 0xFFFFFF00, 1.0, 0)
        _draw_strip(device, _TEXCOORDINDEX_QUAD, 36)
        return mismatches(
            pixels(device), [(x, y, c) for (x, y), c in zip(_CORNERS, expected, strict=True)], 2
        )

    assert draw([0x0000FF, 0x00FFFF, 0xFF0000, 0xFFFFFF]) == []
    device.SetTextureStageState(1, D3DTSS_TEXTURETRANSFORMFLAGS, D3DTTFF_COUNT2)
    device.SetTransform(D3DTS_TEXTURE1, _m(m00=1.0))
    assert draw([0x0000FF, 0x00FFFF, 0x000000, 0x00FFFF]) == []
    device.SetTextureStageState(1, D3DTSS_TEXTURETRANSFORMFLAGS, D3DTTFF_DISABLE)
    device.SetTextureStageState(1, D3DTSS_TEXCOORDINDEX, 2)
    assert draw([0x0000FF, 0x00FFFF, 0xFF00FF, 0xFFFF00]) == []
