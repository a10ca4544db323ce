"""Textures through the cascade, against values computed by hand from the D3D9 equations.

Small A8R8G8B8 textures, point sampling, XYZRHW quads whose pixel centres fall on texel centres (the
quad spans -0.5 .. size - 0.5, D3D9's pixel centres being integers): every probe is exact to 1/255
(TOLERANCE), on both backends. GL-only checks (what GL caches, uploads and frees) say so in their name.
"""

from __future__ import annotations

import gc
from collections.abc import Callable, Iterator

import numpy as np
import pytest
from helpers import make_device

from d3d9emu import (
    D3DCLEAR_TARGET,
    D3DFMT_A8R8G8B8,
    D3DFMT_V8U8,
    D3DFVF_DIFFUSE,
    D3DFVF_SPECULAR,
    D3DFVF_TEX1,
    D3DFVF_TEX2,
    D3DFVF_TEXCOORDSIZE3,
    D3DFVF_XYZ,
    D3DFVF_XYZRHW,
    D3DMATRIX,
    D3DPOOL_MANAGED,
    D3DPT_TRIANGLESTRIP,
    D3DRS_LIGHTING,
    D3DRS_TEXTUREFACTOR,
    D3DSAMP_ADDRESSU,
    D3DSAMP_ADDRESSV,
    D3DSAMP_BORDERCOLOR,
    D3DSAMP_MAGFILTER,
    D3DSAMP_MAXMIPLEVEL,
    D3DSAMP_MINFILTER,
    D3DSAMP_MIPFILTER,
    D3DTA_ALPHAREPLICATE,
    D3DTA_COMPLEMENT,
    D3DTA_CONSTANT,
    D3DTA_CURRENT,
    D3DTA_DIFFUSE,
    D3DTA_SPECULAR,
    D3DTA_TEMP,
    D3DTA_TEXTURE,
    D3DTA_TFACTOR,
    D3DTADDRESS_BORDER,
    D3DTADDRESS_CLAMP,
    D3DTADDRESS_MIRROR,
    D3DTADDRESS_MIRRORONCE,
    D3DTADDRESS_WRAP,
    D3DTEXF_POINT,
    D3DTOP_ADD,
    D3DTOP_ADDSIGNED,
    D3DTOP_ADDSIGNED2X,
    D3DTOP_ADDSMOOTH,
    D3DTOP_BLENDCURRENTALPHA,
    D3DTOP_BLENDDIFFUSEALPHA,
    D3DTOP_BLENDFACTORALPHA,
    D3DTOP_BLENDTEXTUREALPHA,
    D3DTOP_BLENDTEXTUREALPHAPM,
    D3DTOP_BUMPENVMAP,
    D3DTOP_BUMPENVMAPLUMINANCE,
    D3DTOP_DISABLE,
    D3DTOP_DOTPRODUCT3,
    D3DTOP_LERP,
    D3DTOP_MODULATE,
    D3DTOP_MODULATE2X,
    D3DTOP_MODULATE4X,
    D3DTOP_MODULATEALPHA_ADDCOLOR,
    D3DTOP_MODULATECOLOR_ADDALPHA,
    D3DTOP_MODULATEINVALPHA_ADDCOLOR,
    D3DTOP_MODULATEINVCOLOR_ADDALPHA,
    D3DTOP_MULTIPLYADD,
    D3DTOP_SELECTARG1,
    D3DTOP_SELECTARG2,
    D3DTOP_SUBTRACT,
    D3DTS_TEXTURE0,
    D3DTSS_ALPHAARG0,
    D3DTSS_ALPHAARG1,
    D3DTSS_ALPHAARG2,
    D3DTSS_ALPHAOP,
    D3DTSS_BUMPENVLOFFSET,
    D3DTSS_BUMPENVLSCALE,
    D3DTSS_BUMPENVMAT00,
    D3DTSS_BUMPENVMAT01,
    D3DTSS_BUMPENVMAT10,
    D3DTSS_BUMPENVMAT11,
    D3DTSS_COLORARG0,
    D3DTSS_COLORARG1,
    D3DTSS_COLORARG2,
    D3DTSS_COLOROP,
    D3DTSS_CONSTANT,
    D3DTSS_RESULTARG,
    D3DTSS_TCI_CAMERASPACEPOSITION,
    D3DTSS_TEXCOORDINDEX,
    D3DTSS_TEXTURETRANSFORMFLAGS,
    D3DTTFF_COUNT1,
    D3DTTFF_COUNT2,
    D3DTTFF_COUNT3,
    D3DTTFF_PROJECTED,
    F2DW,
    IDirect3DDevice9,
)

TOLERANCE = 1  # in 1/255: every probe here is exact but for the 8-bit rounding of the result
BACKENDS = ("gl", "reference")
SIZE = 8

D = (204, 102, 51, 153)  # the vertex diffuse colour, RGBA bytes
S = (26, 77, 128, 230)  # the vertex specular colour
T = (51, 153, 255, 102)  # the texel
F = (128, 64, 191, 89)  # TFACTOR
K = (10, 200, 90, 40)  # stage 0's D3DTSS_CONSTANT


def argb(rgba: tuple[int, int, int, int]) -> int:
    r, g, b, a = rgba
    return (a << 24) | (r << 16) | (g << 8) | b


def unit(rgba: tuple[int, int, int, int]) -> np.ndarray:
    return np.array(rgba, dtype=np.float64) / 255.0


@pytest.fixture(params=BACKENDS)
def device(request: pytest.FixtureRequest) -> Iterator[IDirect3DDevice9]:
    dev = make_device(SIZE, SIZE, backend=request.param)
    dev.SetRenderState(D3DRS_LIGHTING, 0)
    for state in (D3DSAMP_MAGFILTER, D3DSAMP_MINFILTER):
        dev.SetSamplerState(0, state, D3DTEXF_POINT)
        dev.SetSamplerState(1, state, D3DTEXF_POINT)
    yield dev
    dev.Release()


def make_texture(device: IDirect3DDevice9, levels: list[np.ndarray]) -> object:
    """An A8R8G8B8 texture whose level i holds ``levels[i]`` ((h, w) uint32 D3DCOLORs)."""
    height, width = levels[0].shape
    texture = device.CreateTexture(width, height, len(levels), 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, None)
    for level, texels in enumerate(levels):
        locked = texture.LockRect(level, None, 0)
        h, w = texels.shape
        locked.pBits[:h, : 4 * w] = np.ascontiguousarray(texels, dtype="<u4").view(np.uint8).reshape(h, 4 * w)
        texture.UnlockRect(level)
    return texture


def solid(color: tuple[int, int, int, int], width: int = 1, height: int = 1) -> np.ndarray:
    return np.full((height, width), argb(color), dtype=np.uint32)


QUAD_DTYPE = np.dtype([("p", "<f4", 4), ("diffuse", "<u4"), ("specular", "<u4"), ("t0", "<f4", 2),
                       ("t1", "<f4", 2)])
QUAD_FVF = D3DFVF_XYZRHW | D3DFVF_DIFFUSE | D3DFVF_SPECULAR | D3DFVF_TEX2


def draw_quad(device: IDirect3DDevice9, uv0: tuple[float, float] = (0.0, 0.0),
              uv1: tuple[float, float] = (1.0, 1.0), size: int = SIZE) -> np.ndarray:
    """A size x size XYZRHW quad over the target's top-left (texel centres on pixel centres); the image."""
    v = np.zeros(4, QUAD_DTYPE)
    lo, hi = -0.5, size - 0.5
    v["p"] = [[lo, lo, 0.5, 1], [hi, lo, 0.5, 1], [lo, hi, 0.5, 1], [hi, hi, 0.5, 1]]
    v["diffuse"], v["specular"] = argb(D), argb(S)
    (u0, v0), (u1, v1) = uv0, uv1
    v["t0"] = v["t1"] = [[u0, v0], [u1, v0], [u0, v1], [u1, v1]]
    device.SetFVF(QUAD_FVF)
    device.Clear(0, None, D3DCLEAR_TARGET, 0xFF000000, 1.0, 0)
    device.BeginScene()
    device.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, v, v.itemsize)
    device.EndScene()
    return device.GetRenderTarget(0).to_array()[:, :, :3].astype(np.int64)


def expect(image_pixel: np.ndarray, expected: np.ndarray) -> None:
    want = np.clip(np.round(np.clip(expected, 0.0, 1.0) * 255.0), 0, 255).astype(np.int64)
    assert np.abs(image_pixel - want).max() <= TOLERANCE, (image_pixel.tolist(), want.tolist())


def stage(device: IDirect3DDevice9, number: int, color_op: int, args: tuple[int, int, int],
          alpha_op: int = D3DTOP_SELECTARG1, alpha_args: tuple[int, int, int] = (D3DTA_CURRENT,) * 3) -> None:
    device.SetTextureStageState(number, D3DTSS_COLOROP, color_op)
    device.SetTextureStageState(number, D3DTSS_COLORARG0, args[0])
    device.SetTextureStageState(number, D3DTSS_COLORARG1, args[1])
    device.SetTextureStageState(number, D3DTSS_COLORARG2, args[2])
    device.SetTextureStageState(number, D3DTSS_ALPHAOP, alpha_op)
    device.SetTextureStageState(number, D3DTSS_ALPHAARG0, alpha_args[0])
    device.SetTextureStageState(number, D3DTSS_ALPHAARG1, alpha_args[1])
    device.SetTextureStageState(number, D3DTSS_ALPHAARG2, alpha_args[2])


def show_alpha(device: IDirect3DDevice9, number: int) -> None:
    """Stage ``number`` shows the current alpha as the colour (the back buffer keeps no alpha)."""
    replicated = D3DTA_CURRENT | D3DTA_ALPHAREPLICATE
    stage(device, number, D3DTOP_SELECTARG1, (D3DTA_CURRENT, replicated, D3DTA_CURRENT))
    device.SetTextureStageState(number + 1, D3DTSS_COLOROP, D3DTOP_DISABLE)


def _cascade_setup(device: IDirect3DDevice9) -> None:
    device.SetTexture(0, make_texture(device, [solid(T)]))
    device.SetRenderState(D3DRS_TEXTUREFACTOR, argb(F))
    device.SetTextureStageState(0, D3DTSS_CONSTANT, argb(K))


# Each D3DTOP's equation by hand, on arguments a0, a1, a2 (RGBA in 0..1; d, t, f, c: diffuse, texel,
# TFACTOR, current), for the colour half.
Equation = Callable[[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray], np.ndarray]
COLOR_OPS: dict[str, tuple[int, Equation]] = {
    "SELECTARG1": (D3DTOP_SELECTARG1, lambda a0, a1, a2, d, t, f: a1),
    "SELECTARG2": (D3DTOP_SELECTARG2, lambda a0, a1, a2, d, t, f: a2),
    "MODULATE": (D3DTOP_MODULATE, lambda a0, a1, a2, d, t, f: a1 * a2),
    "MODULATE2X": (D3DTOP_MODULATE2X, lambda a0, a1, a2, d, t, f: 2 * a1 * a2),
    "MODULATE4X": (D3DTOP_MODULATE4X, lambda a0, a1, a2, d, t, f: 4 * a1 * a2),
    "ADD": (D3DTOP_ADD, lambda a0, a1, a2, d, t, f: a1 + a2),
    "ADDSIGNED": (D3DTOP_ADDSIGNED, lambda a0, a1, a2, d, t, f: a1 + a2 - 0.5),
    "ADDSIGNED2X": (D3DTOP_ADDSIGNED2X, lambda a0, a1, a2, d, t, f: 2 * (a1 + a2 - 0.5)),
    "SUBTRACT": (D3DTOP_SUBTRACT, lambda a0, a1, a2, d, t, f: a1 - a2),
    "ADDSMOOTH": (D3DTOP_ADDSMOOTH, lambda a0, a1, a2, d, t, f: a1 + a2 - a1 * a2),
    "BLENDDIFFUSEALPHA": (D3DTOP_BLENDDIFFUSEALPHA, lambda a0, a1, a2, d, t, f: a1 * d[3] + a2 * (1 - d[3])),
    "BLENDTEXTUREALPHA": (D3DTOP_BLENDTEXTUREALPHA, lambda a0, a1, a2, d, t, f: a1 * t[3] + a2 * (1 - t[3])),
    "BLENDFACTORALPHA": (D3DTOP_BLENDFACTORALPHA, lambda a0, a1, a2, d, t, f: a1 * f[3] + a2 * (1 - f[3])),
    "BLENDTEXTUREALPHAPM": (D3DTOP_BLENDTEXTUREALPHAPM, lambda a0, a1, a2, d, t, f: a1 + a2 * (1 - t[3])),
    # at stage 0 the current colour is the diffuse one
    "BLENDCURRENTALPHA": (D3DTOP_BLENDCURRENTALPHA, lambda a0, a1, a2, d, t, f: a1 * d[3] + a2 * (1 - d[3])),
    "MODULATEALPHA_ADDCOLOR": (D3DTOP_MODULATEALPHA_ADDCOLOR, lambda a0, a1, a2, d, t, f: a1 + a1[3] * a2),
    "MODULATECOLOR_ADDALPHA": (D3DTOP_MODULATECOLOR_ADDALPHA, lambda a0, a1, a2, d, t, f: a1 * a2 + a1[3]),
    "MODULATEINVALPHA_ADDCOLOR": (D3DTOP_MODULATEINVALPHA_ADDCOLOR,
                                  lambda a0, a1, a2, d, t, f: (1 - a1[3]) * a2 + a1),
    "MODULATEINVCOLOR_ADDALPHA": (D3DTOP_MODULATEINVCOLOR_ADDALPHA,
                                  lambda a0, a1, a2, d, t, f: (1 - a1) * a2 + a1[3]),
    "DOTPRODUCT3": (D3DTOP_DOTPRODUCT3,
                    lambda a0, a1, a2, d, t, f: np.full(4, 4 * np.dot(a1[:3] - 0.5, a2[:3] - 0.5))),
    "MULTIPLYADD": (D3DTOP_MULTIPLYADD, lambda a0, a1, a2, d, t, f: a0 + a1 * a2),
    "LERP": (D3DTOP_LERP, lambda a0, a1, a2, d, t, f: a0 * a1 + (1 - a0) * a2),
}


@pytest.mark.parametrize("name", list(COLOR_OPS))
def test_each_color_op_against_its_equation(device: IDirect3DDevice9, name: str) -> None:
    op, equation = COLOR_OPS[name]
    _cascade_setup(device)
    # ARG0 TFACTOR, ARG1 TEXTURE, ARG2 DIFFUSE: every argument distinct
    stage(device, 0, op, (D3DTA_TFACTOR, D3DTA_TEXTURE, D3DTA_DIFFUSE))
    d, t, f = unit(D), unit(T), unit(F)
    image = draw_quad(device)
    expect(image[3, 3], equation(f, t, d, d, t, f)[:3])


@pytest.mark.parametrize("name", ["SELECTARG1", "MODULATE2X", "ADDSIGNED", "SUBTRACT", "BLENDFACTORALPHA",
                                  "BLENDTEXTUREALPHAPM", "MULTIPLYADD", "LERP"])
def test_each_alpha_op_against_its_equation(device: IDirect3DDevice9, name: str) -> None:
    op, equation = COLOR_OPS[name]
    _cascade_setup(device)
    stage(device, 0, D3DTOP_SELECTARG1, (D3DTA_CURRENT, D3DTA_TEXTURE, D3DTA_CURRENT), op,
          (D3DTA_TFACTOR, D3DTA_TEXTURE, D3DTA_DIFFUSE))
    show_alpha(device, 1)
    d, t, f = unit(D), unit(T), unit(F)
    alpha = equation(f[3:], t[3:], d[3:], d, t, f)[0]
    expect(draw_quad(device)[3, 3], np.full(3, alpha))


def test_dotproduct3_as_color_op_writes_alpha_too(device: IDirect3DDevice9) -> None:
    # D3D9: DOTPRODUCT3 replicates to alpha as well, whatever ALPHAOP says (Windows in visual.c
    # dp3_alpha_test)
    _cascade_setup(device)
    stage(device, 0, D3DTOP_DOTPRODUCT3, (D3DTA_CURRENT, D3DTA_TEXTURE, D3DTA_DIFFUSE), D3DTOP_SELECTARG1,
          (D3DTA_DIFFUSE, D3DTA_DIFFUSE, D3DTA_DIFFUSE))
    show_alpha(device, 1)
    dot = 4 * np.dot(unit(T)[:3] - 0.5, unit(D)[:3] - 0.5)
    expect(draw_quad(device)[3, 3], np.full(3, dot))


@pytest.mark.parametrize(
    ("modifier", "transform"),
    [
        (D3DTA_COMPLEMENT, lambda x: 1 - x),
        (D3DTA_ALPHAREPLICATE, lambda x: np.full(4, x[3])),
        (D3DTA_COMPLEMENT | D3DTA_ALPHAREPLICATE, lambda x: np.full(4, 1 - x[3])),
    ],
    ids=["COMPLEMENT", "ALPHAREPLICATE", "COMPLEMENT|ALPHAREPLICATE"],
)
def test_argument_modifiers(device: IDirect3DDevice9, modifier: int, transform: Callable) -> None:
    _cascade_setup(device)
    stage(device, 0, D3DTOP_MODULATE, (D3DTA_CURRENT, D3DTA_TEXTURE | modifier, D3DTA_DIFFUSE))
    expect(draw_quad(device)[3, 3], (transform(unit(T)) * unit(D))[:3])


def test_alpha_argument_complement(device: IDirect3DDevice9) -> None:
    _cascade_setup(device)
    stage(device, 0, D3DTOP_SELECTARG1, (D3DTA_CURRENT, D3DTA_DIFFUSE, D3DTA_CURRENT), D3DTOP_SELECTARG1,
          (D3DTA_CURRENT, D3DTA_TEXTURE | D3DTA_COMPLEMENT, D3DTA_CURRENT))
    show_alpha(device, 1)
    expect(draw_quad(device)[3, 3], np.full(3, 1 - unit(T)[3]))


def test_specular_tfactor_and_constant_arguments(device: IDirect3DDevice9) -> None:
    _cascade_setup(device)
    stage(device, 0, D3DTOP_ADD, (D3DTA_CURRENT, D3DTA_SPECULAR, D3DTA_CONSTANT))
    stage(device, 1, D3DTOP_MODULATE, (D3DTA_CURRENT, D3DTA_CURRENT, D3DTA_TFACTOR))
    expect(draw_quad(device)[3, 3], (np.minimum(unit(S) + unit(K), 1.0) * unit(F))[:3])


def test_temp_register_starts_at_zero_and_keeps_a_stage_result(device: IDirect3DDevice9) -> None:
    _cascade_setup(device)
    # stage 0 writes TEXTURE * DIFFUSE to TEMP; current stays the diffuse colour; stage 1 adds TEMP
    stage(device, 0, D3DTOP_MODULATE, (D3DTA_CURRENT, D3DTA_TEXTURE, D3DTA_DIFFUSE))
    device.SetTextureStageState(0, D3DTSS_RESULTARG, D3DTA_TEMP)
    stage(device, 1, D3DTOP_SUBTRACT, (D3DTA_CURRENT, D3DTA_CURRENT, D3DTA_TEMP))
    expect(draw_quad(device)[3, 3], np.maximum(unit(D) - unit(T) * unit(D), 0.0)[:3])
    stage(device, 1, D3DTOP_ADD, (D3DTA_CURRENT, D3DTA_TFACTOR, D3DTA_TEMP))
    device.SetTextureStageState(0, D3DTSS_RESULTARG, D3DTA_CURRENT)
    expect(draw_quad(device)[3, 3], unit(F)[:3])  # TEMP never written: 0


def test_each_stage_result_is_saturated(device: IDirect3DDevice9) -> None:
    _cascade_setup(device)
    # 4 T D saturates to 1 in blue at stage 0; stage 1 halves it: 0.5, not 2 * T.b * D.b
    stage(device, 0, D3DTOP_MODULATE4X, (D3DTA_CURRENT, D3DTA_TEXTURE, D3DTA_TFACTOR))
    stage(device, 1, D3DTOP_SUBTRACT, (D3DTA_CURRENT, D3DTA_CURRENT, D3DTA_TFACTOR | D3DTA_COMPLEMENT))
    first = np.minimum(4 * unit(T) * unit(F), 1.0)
    expect(draw_quad(device)[3, 3], np.maximum(first - (1 - unit(F)), 0.0)[:3])


# --- addressing -----------------------------------------------------------------------------------

ROW = np.array([[argb((40 * i + 10, 0, 0, 255)) for i in range(4)]], dtype=np.uint32)  # 4 x 1 texels
BORDER = (0, 255, 0, 255)


def _texel_for(mode: int, index: int) -> int:
    """The texel index (-1: the border) D3D9's address ``mode`` reads at unwrapped texel ``index``."""
    if mode == D3DTADDRESS_WRAP:
        return index % 4
    if mode == D3DTADDRESS_MIRROR:
        period = index % 8
        return period if period < 4 else 7 - period
    if mode == D3DTADDRESS_CLAMP:
        return min(max(index, 0), 3)
    if mode == D3DTADDRESS_BORDER:
        return index if 0 <= index < 4 else -1
    # MIRRORONCE: mirrored once about 0, then clamped
    return min(index if index >= 0 else -index - 1, 3)


@pytest.mark.parametrize(
    "mode",
    [D3DTADDRESS_WRAP, D3DTADDRESS_MIRROR, D3DTADDRESS_CLAMP, D3DTADDRESS_BORDER, D3DTADDRESS_MIRRORONCE],
    ids=["WRAP", "MIRROR", "CLAMP", "BORDER", "MIRRORONCE"],
)
def test_address_modes_and_border_color(mode: int) -> None:
    width = 16
    for backend in BACKENDS:
        device = make_device(width, 4, backend=backend)
        device.SetRenderState(D3DRS_LIGHTING, 0)
        device.SetTexture(0, make_texture(device, [ROW]))
        for state in (D3DSAMP_MAGFILTER, D3DSAMP_MINFILTER):
            device.SetSamplerState(0, state, D3DTEXF_POINT)
        device.SetSamplerState(0, D3DSAMP_ADDRESSU, mode)
        device.SetSamplerState(0, D3DSAMP_ADDRESSV, D3DTADDRESS_CLAMP)
        device.SetSamplerState(0, D3DSAMP_BORDERCOLOR, argb(BORDER))
        stage(device, 0, D3DTOP_SELECTARG1, (D3DTA_CURRENT, D3DTA_TEXTURE, D3DTA_CURRENT))
        # u from -2 to 2 over 16 pixels: pixel i reads unwrapped texel i - 8
        image = draw_quad(device, (-2.0, 0.0), (2.0, 1.0), size=width)
        for x in range(width):
            texel = _texel_for(mode, x - 8)
            want = BORDER[:3] if texel < 0 else (40 * texel + 10, 0, 0)
            assert image[1, x].tolist() == list(want), (backend, x, image[1, x].tolist(), want)
        device.Release()


# --- coordinates ----------------------------------------------------------------------------------

GRID = np.array([[argb((64 * x + 20, 64 * y + 20, 0, 255)) for x in range(4)] for y in range(4)],
                dtype=np.uint32)  # texel (x, y): red 64 x + 20, green 64 y + 20


def _grid_color(x: int, y: int) -> list[int]:
    return [64 * x + 20, 64 * y + 20, 0]


def _xyz_quad(device: IDirect3DDevice9, texcoords: np.ndarray, floats: int, size: int = 4) -> np.ndarray:
    """A quad through the identity transforms whose pixel centres fall on the texel centres of 4 x 4."""
    fvf = D3DFVF_XYZ | D3DFVF_TEX1 | (D3DFVF_TEXCOORDSIZE3(0) if floats == 3 else 0)
    dtype = np.dtype([("p", "<f4", 3), ("t", "<f4", floats)])
    v = np.zeros(4, dtype)
    lo, hi = -1 - 1 / size, 1 - 1 / size  # screen -0.5 .. size - 0.5
    top, bottom = 1 + 1 / size, -1 + 1 / size
    v["p"] = [[lo, top, 0.5], [hi, top, 0.5], [lo, bottom, 0.5], [hi, bottom, 0.5]]
    v["t"] = texcoords
    device.SetFVF(fvf)
    device.Clear(0, None, D3DCLEAR_TARGET, 0xFF000000, 1.0, 0)
    device.BeginScene()
    device.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, v, v.itemsize)
    device.EndScene()
    return device.GetRenderTarget(0).to_array()[:, :, :3].astype(np.int64)


@pytest.fixture(params=BACKENDS)
def grid_device(request: pytest.FixtureRequest) -> Iterator[IDirect3DDevice9]:
    dev = make_device(4, 4, backend=request.param)
    dev.SetRenderState(D3DRS_LIGHTING, 0)
    dev.SetTexture(0, make_texture(dev, [GRID]))
    for state in (D3DSAMP_MAGFILTER, D3DSAMP_MINFILTER):
        dev.SetSamplerState(0, state, D3DTEXF_POINT)
    stage(dev, 0, D3DTOP_SELECTARG1, (D3DTA_CURRENT, D3DTA_TEXTURE, D3DTA_CURRENT))
    yield dev
    dev.Release()


UV = np.array([[0, 0], [1, 0], [0, 1], [1, 1]], dtype=np.float32)


def _matrix(rows: list[list[float]]) -> D3DMATRIX:
    return D3DMATRIX(*[value for row in rows for value in row])


def test_texture_matrix_swaps_u_and_v(grid_device: IDirect3DDevice9) -> None:
    swap = [[0, 1, 0, 0], [1, 0, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
    grid_device.SetTransform(D3DTS_TEXTURE0, _matrix(swap))
    grid_device.SetTextureStageState(0, D3DTSS_TEXTURETRANSFORMFLAGS, D3DTTFF_COUNT2)
    image = _xyz_quad(grid_device, UV, 2)
    assert image[1, 3].tolist() == _grid_color(1, 3) and image[2, 0].tolist() == _grid_color(2, 0)


def test_d3d9_pads_a_two_float_set_with_1_in_the_third_component(grid_device: IDirect3DDevice9) -> None:
    # D3D9: (u, v) enters the matrix as (u, v, 1, 0): a 2D translation sits in the third row, the fourth
    # row does nothing (Windows in visual.c texture_transform_flags_test)
    quarter = 0.25
    grid_device.SetTransform(D3DTS_TEXTURE0, _matrix([[1, 0, 0, 0], [0, 1, 0, 0], [quarter, 0, 1, 0],
                                                      [0, 0.5, 0, 1]]))
    grid_device.SetTextureStageState(0, D3DTSS_TEXTURETRANSFORMFLAGS, D3DTTFF_COUNT2)
    grid_device.SetSamplerState(0, D3DSAMP_ADDRESSU, D3DTADDRESS_WRAP)
    image = _xyz_quad(grid_device, UV, 2)
    assert [image[0, x].tolist() for x in range(4)] == [_grid_color((x + 1) % 4, 0) for x in range(4)]


def test_d3d9_count1_leaves_the_coordinates_untransformed(grid_device: IDirect3DDevice9) -> None:
    # D3D9: a zero texture matrix under D3DTTFF_COUNT1 draws the vertex's own coordinates (Windows in
    # visual.c texture_transform_flags_test, quads 3 and 4 of its second image)
    grid_device.SetTransform(D3DTS_TEXTURE0, _matrix([[0] * 4] * 4))
    grid_device.SetTextureStageState(0, D3DTSS_TEXTURETRANSFORMFLAGS, D3DTTFF_COUNT1)
    image = _xyz_quad(grid_device, UV, 2)
    assert image[2, 1].tolist() == _grid_color(1, 2)


def test_projected_coordinates_divide_per_pixel(grid_device: IDirect3DDevice9) -> None:
    # (u q, v q, q) with q 1 on the left and 3 on the right, interpolated linearly on screen (w = 1):
    # pixel x, at t = (x + 0.5) / 4 across, reads u = 3 t / (1 + 2 t), divided after interpolation
    q = np.array([1.0, 3.0, 1.0, 3.0], dtype=np.float32)
    uv = np.array([[0, 0.6], [1, 0.6], [0, 0.6], [1, 0.6]], dtype=np.float32)  # v 0.6: texel row 2
    coords = np.concatenate([uv * q[:, None], q[:, None]], axis=1)
    grid_device.SetTextureStageState(0, D3DTSS_TEXTURETRANSFORMFLAGS, D3DTTFF_COUNT3 | D3DTTFF_PROJECTED)
    image = _xyz_quad(grid_device, coords, 3)
    t = (np.arange(4) + 0.5) / 4
    texels = np.floor(4 * 3 * t / (1 + 2 * t)).astype(int)  # 1, 2, 3, 3 (undivided: 0, 1, 2, 3)
    assert [image[1, x].tolist() for x in range(4)] == [_grid_color(int(u), 2) for u in texels]


def test_camera_space_position_through_a_texture_matrix(grid_device: IDirect3DDevice9) -> None:
    # D3DTSS_TCI_CAMERASPACEPOSITION: the view-space position (x, y) in -1..1 -> u = x/2 + 0.5, v = -y/2 + 0.5
    grid_device.SetTextureStageState(0, D3DTSS_TEXCOORDINDEX, D3DTSS_TCI_CAMERASPACEPOSITION)
    grid_device.SetTransform(D3DTS_TEXTURE0, _matrix([[0.5, 0, 0, 0], [0, -0.5, 0, 0], [0, 0, 1, 0],
                                                      [0.5, 0.5, 0, 1]]))
    grid_device.SetTextureStageState(0, D3DTSS_TEXTURETRANSFORMFLAGS, D3DTTFF_COUNT2)
    image = _xyz_quad(grid_device, UV, 2)
    # pixel x samples view x = -1 + (2 x + 1) / 4 - 1/4... i.e. u = x / 4 - 1/8 + ... : texel x - (x == 0)
    for x in range(4):
        view_x = -1 - 1 / 4 + (x + 0.5) / 4 * 2
        u = view_x / 2 + 0.5
        assert image[1, x].tolist()[0] == _grid_color(int(np.floor(u * 4)) % 4 if u >= 0 else 0, 0)[0]


# --- cube maps ------------------------------------------------------------------------------------

FACE_COLORS = [(255, 0, 0, 255), (0, 255, 0, 255), (0, 0, 255, 255), (255, 255, 0, 255),
               (0, 255, 255, 255), (255, 0, 255, 255)]


@pytest.mark.parametrize("backend", BACKENDS)
def test_cube_map_face_selection(backend: str) -> None:
    device = make_device(SIZE, SIZE, backend=backend)
    device.SetRenderState(D3DRS_LIGHTING, 0)
    cube = device.CreateCubeTexture(2, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, None)
    for face, color in enumerate(FACE_COLORS):
        locked = cube.LockRect(face, 0, None, 0)
        locked.pBits[:2, :8] = solid(color, 2, 2).view(np.uint8).reshape(2, 8)
        cube.UnlockRect(face, 0)
    device.SetTexture(0, cube)
    stage(device, 0, D3DTOP_SELECTARG1, (D3DTA_CURRENT, D3DTA_TEXTURE, D3DTA_CURRENT))
    dtype = np.dtype([("p", "<f4", 4), ("t", "<f4", 3)])
    directions = [(1, 0.2, 0.1), (-1, 0.2, 0.1), (0.2, 1, 0.1), (0.2, -1, 0.1), (0.1, 0.2, 1), (0.1, 0.2, -1)]
    device.SetFVF(D3DFVF_XYZRHW | D3DFVF_TEX1 | D3DFVF_TEXCOORDSIZE3(0))
    for face, direction in enumerate(directions):
        v = np.zeros(4, dtype)
        v["p"] = [[-0.5, -0.5, 0.5, 1], [SIZE - 0.5, -0.5, 0.5, 1], [-0.5, SIZE - 0.5, 0.5, 1],
                  [SIZE - 0.5, SIZE - 0.5, 0.5, 1]]
        v["t"] = direction
        device.BeginScene()
        device.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, v, v.itemsize)
        device.EndScene()
        pixel = device.GetRenderTarget(0).to_array()[4, 4, :3].tolist()
        assert pixel == list(FACE_COLORS[face][:3]), (backend, face, pixel)
    device.Release()


# --- mip levels -----------------------------------------------------------------------------------

LEVEL_COLORS = [(200, 0, 0, 255), (0, 200, 0, 255), (0, 0, 200, 255), (200, 200, 0, 255), (0, 200, 200, 255)]


@pytest.mark.parametrize("backend", BACKENDS)
def test_mip_level_selected_by_minification_and_by_maxmiplevel(backend: str) -> None:
    device = make_device(16, 16, backend=backend)
    device.SetRenderState(D3DRS_LIGHTING, 0)
    levels = [solid(color, 16 >> i, 16 >> i) for i, color in enumerate(LEVEL_COLORS)]
    device.SetTexture(0, make_texture(device, levels))
    for state in (D3DSAMP_MAGFILTER, D3DSAMP_MINFILTER, D3DSAMP_MIPFILTER):
        device.SetSamplerState(0, state, D3DTEXF_POINT)
    stage(device, 0, D3DTOP_SELECTARG1, (D3DTA_CURRENT, D3DTA_TEXTURE, D3DTA_CURRENT))
    for size, level in ((16, 0), (8, 1), (4, 2)):
        # the whole texture over size x size pixels: LOD log2(16 / size)
        image = draw_quad(device, size=size)
        assert image[size // 2 - 1, size // 2 - 1].tolist() == list(LEVEL_COLORS[level][:3]), (backend, size)
    device.SetSamplerState(0, D3DSAMP_MAXMIPLEVEL, 3)
    image = draw_quad(device, size=16)
    assert image[7, 7].tolist() == list(LEVEL_COLORS[3][:3])
    device.SetSamplerState(0, D3DSAMP_MAXMIPLEVEL, 1)
    image = draw_quad(device, size=4)  # LOD 2 is less detailed than MAXMIPLEVEL 1: level 2
    assert image[1, 1].tolist() == list(LEVEL_COLORS[2][:3])
    device.Release()


# --- what GL caches, uploads and frees ------------------------------------------------------------


def test_gl_binding_another_texture_or_changing_sampler_states_compiles_and_uploads_nothing() -> None:
    device = make_device(SIZE, SIZE, backend="gl")
    device.SetRenderState(D3DRS_LIGHTING, 0)
    first, second = make_texture(device, [solid(T, 2, 2)]), make_texture(device, [solid(D, 2, 2)])
    device.SetTexture(0, first)
    draw_quad(device)
    device.SetTexture(0, second)
    draw_quad(device)
    device.SetSamplerState(0, D3DSAMP_BORDERCOLOR, 0x13579BDF)  # a sampler state no other test makes
    before = device.emu.cache_info()
    for _ in range(3):
        for texture in (first, second):
            device.SetTexture(0, texture)
            device.SetSamplerState(0, D3DSAMP_ADDRESSU, D3DTADDRESS_MIRROR)
            device.SetRenderState(D3DRS_TEXTUREFACTOR, 0x12345678)
            image = draw_quad(device)
            device.SetSamplerState(0, D3DSAMP_ADDRESSU, D3DTADDRESS_WRAP)
            draw_quad(device)
    after = device.emu.cache_info()
    assert after["compilations"] == before["compilations"]
    assert after["texture_uploads"] == before["texture_uploads"]
    assert after["sampler_objects"] == before["sampler_objects"] + 2  # MIRROR and WRAP ones, once each
    expect(image[3, 3], (unit(D) * unit(D))[:3])  # the default MODULATE of the second texture
    # an UnlockRect uploads that level once
    locked = first.LockRect(0, None, 0)
    locked.pBits[:2, :8] = solid(F, 2, 2).view(np.uint8).reshape(2, 8)
    first.UnlockRect(0)
    device.SetTexture(0, first)
    image = draw_quad(device)
    draw_quad(device)
    assert device.emu.cache_info()["texture_uploads"] == after["texture_uploads"] + 1
    expect(image[3, 3], (unit(F) * unit(D))[:3])
    device.Release()


def test_gl_texture_of_a_collected_d3d_texture_is_freed() -> None:
    device = make_device(SIZE, SIZE, backend="gl")
    device.SetRenderState(D3DRS_LIGHTING, 0)
    renderer = device.emu.renderer
    draw_quad(device)
    gc.collect()  # the textures of earlier tests, held in reference cycles
    before = renderer.gl_objects()["textures"]
    texture = make_texture(device, [solid(T, 2, 2)])
    device.SetTexture(0, texture)
    draw_quad(device)
    assert renderer.gl_objects()["textures"] == before + 1
    device.SetTexture(0, None)
    texture.Release()
    del texture
    gc.collect()
    assert renderer.gl_objects()["textures"] == before
    device.Release()


# --- bump mapping ---------------------------------------------------------------------------------


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("luminance", [False, True], ids=["BUMPENVMAP", "BUMPENVMAPLUMINANCE"])
def test_bump_env_map_moves_the_next_stage_coordinates(backend: str, luminance: bool) -> None:
    # D3D9: u += du M00 + dv M10, v += du M01 + dv M11 (D3DTOP_BUMPENVMAP page); LUMINANCE scales the
    # next stage's texel by L LSCALE + LOFFSET, L of V8U8 reading 1 (the format has no luminance)
    device = make_device(4, 4, backend=backend)
    device.SetRenderState(D3DRS_LIGHTING, 0)
    bump = device.CreateTexture(1, 1, 1, 0, D3DFMT_V8U8, D3DPOOL_MANAGED, None)
    locked = bump.LockRect(0, None, 0)
    locked.pBits[0, :2] = np.array([127, 0], dtype=np.int8).view(np.uint8)  # du 1, dv 0
    bump.UnlockRect(0)
    device.SetTexture(0, bump)
    device.SetTexture(1, make_texture(device, [GRID]))
    for sampler in (0, 1):
        for state in (D3DSAMP_MAGFILTER, D3DSAMP_MINFILTER):
            device.SetSamplerState(sampler, state, D3DTEXF_POINT)
    op = D3DTOP_BUMPENVMAPLUMINANCE if luminance else D3DTOP_BUMPENVMAP
    device.SetTextureStageState(0, D3DTSS_COLOROP, op)
    for state, value in ((D3DTSS_BUMPENVMAT00, 0.25), (D3DTSS_BUMPENVMAT01, 0.5), (D3DTSS_BUMPENVMAT10, 3.0),
                         (D3DTSS_BUMPENVMAT11, 3.0), (D3DTSS_BUMPENVLSCALE, 0.5),
                         (D3DTSS_BUMPENVLOFFSET, 0.25)):
        device.SetTextureStageState(0, state, F2DW(value))
    stage(device, 1, D3DTOP_SELECTARG1, (D3DTA_CURRENT, D3DTA_TEXTURE, D3DTA_CURRENT))
    image = draw_quad(device, size=4)
    scale = 0.75 if luminance else 1.0
    for y in range(4):
        for x in range(4):
            want = np.array(_grid_color((x + 1) % 4, (y + 2) % 4)) / 255.0 * scale
            expect(image[y, x], want)
    device.Release()


@pytest.mark.parametrize("backend", BACKENDS)
def test_setlod_sets_the_most_detailed_level_with_and_without_mip_filtering(backend: str) -> None:
    device = make_device(16, 16, backend=backend)
    device.SetRenderState(D3DRS_LIGHTING, 0)
    levels = [solid(color, 16 >> i, 16 >> i) for i, color in enumerate(LEVEL_COLORS)]
    texture = make_texture(device, levels)
    texture.SetLOD(1)
    device.SetTexture(0, texture)
    for state in (D3DSAMP_MAGFILTER, D3DSAMP_MINFILTER):
        device.SetSamplerState(0, state, D3DTEXF_POINT)
    stage(device, 0, D3DTOP_SELECTARG1, (D3DTA_CURRENT, D3DTA_TEXTURE, D3DTA_CURRENT))
    # MIPFILTER NONE samples the LOD-th level, whatever MAXMIPLEVEL says
    device.SetSamplerState(0, D3DSAMP_MAXMIPLEVEL, 3)
    assert draw_quad(device, size=16)[7, 7].tolist() == list(LEVEL_COLORS[1][:3])
    # with mip filtering the most detailed level is the larger of LOD and MAXMIPLEVEL
    device.SetSamplerState(0, D3DSAMP_MIPFILTER, D3DTEXF_POINT)
    assert draw_quad(device, size=16)[7, 7].tolist() == list(LEVEL_COLORS[3][:3])
    device.SetSamplerState(0, D3DSAMP_MAXMIPLEVEL, 0)
    assert draw_quad(device, size=16)[7, 7].tolist() == list(LEVEL_COLORS[1][:3])
    assert draw_quad(device, size=4)[1, 1].tolist() == list(LEVEL_COLORS[2][:3])  # LOD 2 by minification
    device.Release()
