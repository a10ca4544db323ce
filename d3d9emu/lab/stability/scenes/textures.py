"""Scenes of the texture cases: an unlit white grid over the clip square whose texture coordinates,
sampler states, texture matrix or bump matrix carry the stiff input, and checks of the images D3D9
defines.

Every texture is A8R8G8B8 (MANAGED, usage 0, whole levels through LockRect) as the scene language's
``tex`` carries them, but the bump map of ``bump_nan``, which is V8U8. 8-bit texels cannot hold a NaN or
an Inf, so the non-finite inputs here are coordinates, matrices and sampler values, never texels.
The stage is D3D9's default (MODULATE of the texture and the white diffuse colour): the image shows
the texels as sampled.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

from .... import constants as d3d9
from ....scene.kit import draw_indexed, grid, pack_vertices
from ..vocabulary import Check, Draw
from .geometry import unlit_two_sided

WHITE = 0xFFFFFFFF
CHECKER = 8  # the coordinate cases' texture is CHECKER x CHECKER texels, each a colour of its own
UV = Callable[[np.ndarray, float], np.ndarray]  # (N, 2) unit grid positions, stiff input -> (N, k) floats


def texel_colour(i: int, j: int) -> int:
    """The A8R8G8B8 texel (i, j) of the coordinate cases' texture: r 16 + 32 i, g 16 + 32 j, b 128."""
    return 0xFF000000 | ((16 + 32 * i) << 16) | ((16 + 32 * j) << 8) | 0x80


def texel_rgb(i: int, j: int) -> np.ndarray:
    return np.array([16 + 32 * i, 16 + 32 * j, 0x80])


def checker() -> np.ndarray:
    return np.array([[texel_colour(i, j) for i in range(CHECKER)] for j in range(CHECKER)], dtype=np.uint32)


# The mip cases' levels: one solid colour each, so that the image names the level sampled.
LEVEL_COLOURS = (0xFFFF0000, 0xFF00FF00, 0xFF0000FF, 0xFFFFFF00, 0xFF00FFFF, 0xFFFF00FF)


def level_rgb(level: int) -> np.ndarray:
    colour = LEVEL_COLOURS[level]
    return np.array([(colour >> 16) & 0xFF, (colour >> 8) & 0xFF, colour & 0xFF])


def set_texture(
    device: Any, stage: int, levels: Sequence[np.ndarray], fmt: int = d3d9.D3DFMT_A8R8G8B8
) -> None:
    """CreateTexture of ``levels`` ((h, w) D3DCOLORs, or (h, w) uint16 V8U8 words), LockRect of each
    level, SetTexture(stage), and Release of the application's reference."""
    height, width = levels[0].shape
    texture = device.CreateTexture(width, height, len(levels), 0, fmt, d3d9.D3DPOOL_MANAGED, None)
    for level, texels in enumerate(levels):
        locked = texture.LockRect(level, None, 0)
        rows = np.ascontiguousarray(texels).view(np.uint8).reshape(texels.shape[0], -1)
        locked.pBits[: rows.shape[0], : rows.shape[1]] = rows
        texture.UnlockRect(level)
    device.SetTexture(stage, texture)
    texture.Release()


def sampler(device: Any, stage: int, address: int, filter_: int, mip: int = d3d9.D3DTEXF_NONE) -> None:
    device.SetSamplerState(stage, d3d9.D3DSAMP_ADDRESSU, address)
    device.SetSamplerState(stage, d3d9.D3DSAMP_ADDRESSV, address)
    device.SetSamplerState(stage, d3d9.D3DSAMP_MAGFILTER, filter_)
    device.SetSamplerState(stage, d3d9.D3DSAMP_MINFILTER, filter_)
    device.SetSamplerState(stage, d3d9.D3DSAMP_MIPFILTER, mip)


def textured_grid(device: Any, uv: UV, x: float, n: int = 6, sets: int = 1, **extent: float) -> None:
    """An unlit white n x n grid over the clip square (or ``extent``) at depth 0.5 whose texture
    coordinates are ``uv(points in [0, 1]^2, x)`` (the same for each of ``sets`` sets)."""
    unlit_two_sided(device)
    points, indices = grid(n, **extent)
    x0, x1 = extent.get("x0", -1.0), extent.get("x1", 1.0)
    y0, y1 = extent.get("y0", -1.0), extent.get("y1", 1.0)
    # u grows to the right, v downwards (row 0 of a texture is the top), 0..1 over the grid
    unit = np.column_stack([(points[:, 0] - x0) / (x1 - x0), (y1 - points[:, 1]) / (y1 - y0)])
    coords = np.asarray(uv(unit, x), dtype=np.float64)
    positions = np.column_stack([points, np.full(len(points), 0.5)])
    diffuse = np.full(len(points), WHITE, dtype=np.uint32)
    words, fvf, stride = pack_vertices(positions, diffuse=diffuse, texcoords=[coords] * sets)
    draw_indexed(device, words, fvf, stride, indices)


def shifted(unit: np.ndarray, x: float) -> np.ndarray:
    """u, v of 0..1 across the grid plus the stiff input (an offset)."""
    return unit + x


def scaled(unit: np.ndarray, x: float) -> np.ndarray:
    """u, v of 0..x across the grid (a scale)."""
    return unit * x


def constant(unit: np.ndarray, x: float) -> np.ndarray:
    """The same u, v = x at every vertex: zero derivatives."""
    return np.full_like(unit, x)


def coordinates(uv: UV, address: int) -> Draw:
    """The checker, POINT-sampled under ``address``, at coordinates ``uv`` of the stiff input."""

    def draw(device: Any, x: float) -> None:
        set_texture(device, 0, [checker()])
        sampler(device, 0, address, d3d9.D3DTEXF_POINT)
        textured_grid(device, uv, x)

    return draw


def poisoned_vertex(value_at: int = 17) -> UV:
    """0..1 across the grid with vertex ``value_at``'s u set to the stiff input (NaN or Inf)."""

    def uv(unit: np.ndarray, x: float) -> np.ndarray:
        out = np.array(unit)
        out[value_at, 0] = x
        return out

    return uv


def texture_halves(poisoned: Draw, clean_only: bool = False) -> Draw:
    """A poisoned textured draw on the left half (unless ``clean_only``), then a clean one on the right
    half with every state the poisoned one set back (the texture matrix, its flags, the bump matrix)."""

    def draw(device: Any, x: float) -> None:
        if not clean_only:
            poisoned(device, x)
        device.SetTransform(d3d9.D3DTS_TEXTURE0, np.eye(4))
        device.SetTextureStageState(0, d3d9.D3DTSS_TEXTURETRANSFORMFLAGS, d3d9.D3DTTFF_DISABLE)
        for stage in (0, 1):
            device.SetTextureStageState(stage, d3d9.D3DTSS_COLOROP, d3d9.D3DTOP_DISABLE)
        device.SetTextureStageState(0, d3d9.D3DTSS_COLOROP, d3d9.D3DTOP_MODULATE)
        device.SetTexture(1, None)
        set_texture(device, 0, [checker()])
        sampler(device, 0, d3d9.D3DTADDRESS_WRAP, d3d9.D3DTEXF_LINEAR)
        textured_grid(device, shifted, 0.0, x0=0.05, x1=1.0)

    return draw


def left_grid(device: Any, uv: UV, x: float, sets: int = 1) -> None:
    textured_grid(device, uv, x, sets=sets, x0=-1.0, x1=-0.05)


def nonfinite_coordinate(device: Any, x: float) -> None:
    set_texture(device, 0, [checker()])
    sampler(device, 0, d3d9.D3DTADDRESS_WRAP, d3d9.D3DTEXF_LINEAR)
    left_grid(device, poisoned_vertex(), x)


def texture_matrix(entries: Callable[[float], np.ndarray], flags: int) -> Draw:
    """The checker (LINEAR, CLAMP) through D3DTS_TEXTURE0 = ``entries(x)`` under TEXTURETRANSFORMFLAGS
    ``flags``, on the left half."""

    def draw(device: Any, x: float) -> None:
        set_texture(device, 0, [checker()])
        sampler(device, 0, d3d9.D3DTADDRESS_CLAMP, d3d9.D3DTEXF_LINEAR)
        device.SetTransform(d3d9.D3DTS_TEXTURE0, entries(x))
        device.SetTextureStageState(0, d3d9.D3DTSS_TEXTURETRANSFORMFLAGS, flags)
        left_grid(device, shifted, 0.0)

    return draw


def all_entries(x: float) -> np.ndarray:
    return np.full((4, 4), x)


def scale_u(x: float) -> np.ndarray:
    matrix = np.eye(4)
    matrix[0, 0] = x
    return matrix


def zero_divisor(x: float) -> np.ndarray:
    """COUNT3 | PROJECTED: the third output is x (0: a zero divisor everywhere)."""
    matrix = np.eye(4)
    matrix[2, 2] = 0.0
    matrix[3, 2] = x
    return matrix


def bump_nan(device: Any, x: float) -> None:
    """Stage 0 BUMPENVMAP of a V8U8 map (du, dv) = (0.5, 0.25) with BUMPENVMAT00 and 11 = x; stage 1
    samples the checker at the perturbed coordinates. Left half."""
    du, dv = 64, 32  # V8U8: U in the low byte, V in the high byte, signed / 127
    set_texture(device, 0, [np.full((4, 4), (dv << 8) | du, dtype="<u2")], d3d9.D3DFMT_V8U8)
    set_texture(device, 1, [checker()])
    sampler(device, 0, d3d9.D3DTADDRESS_WRAP, d3d9.D3DTEXF_POINT)
    sampler(device, 1, d3d9.D3DTADDRESS_WRAP, d3d9.D3DTEXF_POINT)
    device.SetTextureStageState(0, d3d9.D3DTSS_COLOROP, d3d9.D3DTOP_BUMPENVMAP)
    for state, value in (
        (d3d9.D3DTSS_BUMPENVMAT00, x),
        (d3d9.D3DTSS_BUMPENVMAT01, 0.0),
        (d3d9.D3DTSS_BUMPENVMAT10, 0.0),
        (d3d9.D3DTSS_BUMPENVMAT11, x),
    ):
        device.SetTextureStageState(0, state, d3d9.F2DW(value))
    device.SetTextureStageState(1, d3d9.D3DTSS_COLOROP, d3d9.D3DTOP_SELECTARG1)
    device.SetTextureStageState(1, d3d9.D3DTSS_COLORARG1, d3d9.D3DTA_TEXTURE)
    device.SetTextureStageState(1, d3d9.D3DTSS_TEXCOORDINDEX, 1)
    left_grid(device, shifted, 0.0, sets=2)


def mip_chain(size: int = 32) -> list[np.ndarray]:
    """Levels of ``size`` down to 1x1, each of its own solid colour (LEVEL_COLOURS)."""
    count = size.bit_length()
    return [np.full((size >> k, size >> k), LEVEL_COLOURS[k], dtype=np.uint32) for k in range(count)]


def lod_bias(device: Any, x: float) -> None:
    """The 32x32 mip chain, trilinear, over 0..2 across 48 pixels (lambda = log2(64 / 48) = 0.415)
    with MIPMAPLODBIAS x (as float bits)."""
    set_texture(device, 0, mip_chain())
    sampler(device, 0, d3d9.D3DTADDRESS_WRAP, d3d9.D3DTEXF_LINEAR, d3d9.D3DTEXF_LINEAR)
    device.SetSamplerState(0, d3d9.D3DSAMP_MIPMAPLODBIAS, d3d9.F2DW(x))
    textured_grid(device, scaled, 2.0)


def derivatives(uv: UV) -> Draw:
    """The 32x32 mip chain, trilinear, at coordinates ``uv`` of the stiff input."""

    def draw(device: Any, x: float) -> None:
        set_texture(device, 0, mip_chain())
        sampler(device, 0, d3d9.D3DTADDRESS_WRAP, d3d9.D3DTEXF_LINEAR, d3d9.D3DTEXF_LINEAR)
        textured_grid(device, uv, x)

    return draw


def one_texel(device: Any, x: float) -> None:
    """A 1x1 texture, bilinear, WRAP, coordinates 0..x across the grid."""
    set_texture(device, 0, [np.full((1, 1), 0xFF3366CC, dtype=np.uint32)])
    sampler(device, 0, d3d9.D3DTADDRESS_WRAP, d3d9.D3DTEXF_LINEAR)
    textured_grid(device, scaled, x)


WIDE = 16384  # D3DCAPS9.MaxTextureWidth
WIDE_FIRST = 8000  # the first texel the wide case shows


def wide_texel(i: np.ndarray) -> np.ndarray:
    """Texel i of the 16384x1 texture: r i & 0xFF, g (i >> 6) & 0xFC, b 0x40."""
    return 0xFF000040 | ((i & 0xFF) << 16) | (((i >> 6) & 0xFC) << 8)


def wide(device: Any, x: float) -> None:
    """The 16384x1 texture, POINT, magnified: u from texel WIDE_FIRST's left edge, x texels across
    48 pixels (x = 48: one texel a pixel)."""
    set_texture(device, 0, [wide_texel(np.arange(WIDE, dtype=np.uint32))[None]])
    sampler(device, 0, d3d9.D3DTADDRESS_CLAMP, d3d9.D3DTEXF_POINT)

    def uv(unit: np.ndarray, x: float) -> np.ndarray:
        return np.column_stack([(WIDE_FIRST + unit[:, 0] * x) / WIDE, np.full(len(unit), 0.5)])

    textured_grid(device, uv, x)


# --- what D3D9 defines ---------------------------------------------------------------------------------
def share_near(image: np.ndarray, rgb: np.ndarray, level: int = 2) -> float:
    return float((np.abs(image.astype(int) - rgb).max(axis=2) <= level).mean())


def uniform(rgb: np.ndarray, share: float = 1.0, rule: str = "") -> Check:
    """The image (a grid over every pixel) shows ``rgb`` within 2/255 on ``share`` of its pixels."""

    def check(image: np.ndarray) -> str | None:
        got = share_near(image, rgb)
        return None if got >= share else f"{got:.1%} of the pixels show {rgb.tolist()} {rule}".strip()

    return check


def wide_texels_in_order(image: np.ndarray) -> str | None:
    """Pixel column c shows texel WIDE_FIRST + c (one texel a pixel), in every row."""
    expected = wide_texel(WIDE_FIRST + np.arange(image.shape[1], dtype=np.uint32))
    rgb = np.stack([(expected >> 16) & 0xFF, (expected >> 8) & 0xFF, expected & 0xFF], axis=1)
    wrong = np.abs(image.astype(int) - rgb[None].astype(int)).max(axis=2) > 0
    return None if not wrong.any() else f"{int(wrong.sum())} pixels show another texel than their column's"


def left_channel(channel: int, value: int, share: float, rule: str) -> Check:
    """On the left half (the poisoned draw), ``share`` of the pixels have ``channel`` == ``value``."""

    def check(image: np.ndarray) -> str | None:
        left = image[:, : image.shape[1] // 2 - 1, channel].astype(int)
        got = float((left == value).mean())
        return None if got >= share else f"{got:.1%} of the left half has channel {channel} = {value} {rule}"

    return check
