"""The output merger: depth test and write, alpha blending and the colour write mask, in draw order.

Fragments of one draw are merged in layers: layer k holds, for every pixel, its k-th fragment in
primitive order, so each layer touches a pixel at most once and a vectorised pass over the layers
gives exactly the result of processing the fragments one by one.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ...color import d3dcolor_to_floats
from ...constants import (
    D3DBLEND_BLENDFACTOR,
    D3DBLEND_BOTHINVSRCALPHA,
    D3DBLEND_BOTHSRCALPHA,
    D3DBLEND_DESTALPHA,
    D3DBLEND_DESTCOLOR,
    D3DBLEND_INVBLENDFACTOR,
    D3DBLEND_INVDESTALPHA,
    D3DBLEND_INVDESTCOLOR,
    D3DBLEND_INVSRCALPHA,
    D3DBLEND_INVSRCCOLOR,
    D3DBLEND_ONE,
    D3DBLEND_SRCALPHA,
    D3DBLEND_SRCALPHASAT,
    D3DBLEND_SRCCOLOR,
    D3DBLEND_ZERO,
    D3DBLENDOP_MAX,
    D3DBLENDOP_MIN,
    D3DBLENDOP_REVSUBTRACT,
    D3DBLENDOP_SUBTRACT,
)
from ...ffp.drawcall import RasterState
from .raster import compare


@dataclass
class ReferenceTarget:
    """A render target: 8-bit RGBA colour, float64 depth, and the primitive that wrote each pixel."""

    width: int
    height: int
    color: np.ndarray  # (H, W, 4) uint8 RGBA, row 0 the top row
    depth: np.ndarray  # (H, W) float64
    primitive: np.ndarray  # (H, W) int64: id of the primitive last written (-1 after a colour clear)

    BYTES_PER_PIXEL = 4 + 8 + 8  # RGBA8 colour, float64 depth, int64 primitive id

    @staticmethod
    def create(width: int, height: int) -> ReferenceTarget:
        return ReferenceTarget(
            width,
            height,
            np.zeros((height, width, 4), dtype=np.uint8),
            np.ones((height, width), dtype=np.float64),
            np.full((height, width), -1, dtype=np.int64),
        )


Batch = tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]
"""Fragments for the merger: (flat pixel index, depth, RGBA in [0, 1], primitive id)."""

DEPTH_STEPS = float((1 << 24) - 1)


def quantize_depth(depth: np.ndarray) -> np.ndarray:
    """Depth as a 24-bit depth buffer holds it (still float64, on the 24-bit grid)."""
    # D3D9: D3DFMT_D24S8 (the format of the golden scenes' depth buffer) stores z as 24-bit unsigned
    # normalised values, so depths closer than 1/(2^24 - 1) compare equal, as in the oracle.
    return np.rint(np.clip(depth, 0.0, 1.0) * DEPTH_STEPS) / DEPTH_STEPS


def to_unorm8(values: np.ndarray) -> np.ndarray:
    """Colours in [0, 1] to 8 bits, rounding to nearest like a UNORM render target."""
    return np.floor(np.clip(values, 0.0, 1.0) * 255.0 + 0.5).astype(np.uint8)


def _source_alpha_saturated(src: np.ndarray, dst: np.ndarray, constant: np.ndarray) -> np.ndarray:
    f = np.minimum(src[:, 3:4], 1.0 - dst[:, 3:4])
    return np.concatenate([np.broadcast_to(f, (src.shape[0], 3)), np.ones((src.shape[0], 1))], axis=1)


Factor = Callable[[np.ndarray, np.ndarray, np.ndarray], np.ndarray]
# D3DBLEND: the factor (F, 4) of the source colour src, the destination dst and the BLENDFACTOR constant.
BLEND_FACTORS: dict[int, Factor] = {
    D3DBLEND_ZERO: lambda src, dst, constant: np.zeros_like(src),
    D3DBLEND_ONE: lambda src, dst, constant: np.ones_like(src),
    D3DBLEND_SRCCOLOR: lambda src, dst, constant: src,
    D3DBLEND_INVSRCCOLOR: lambda src, dst, constant: 1.0 - src,
    D3DBLEND_SRCALPHA: lambda src, dst, constant: np.broadcast_to(src[:, 3:4], src.shape),
    D3DBLEND_INVSRCALPHA: lambda src, dst, constant: np.broadcast_to(1.0 - src[:, 3:4], src.shape),
    D3DBLEND_DESTALPHA: lambda src, dst, constant: np.broadcast_to(dst[:, 3:4], src.shape),
    D3DBLEND_INVDESTALPHA: lambda src, dst, constant: np.broadcast_to(1.0 - dst[:, 3:4], src.shape),
    D3DBLEND_DESTCOLOR: lambda src, dst, constant: dst,
    D3DBLEND_INVDESTCOLOR: lambda src, dst, constant: 1.0 - dst,
    D3DBLEND_SRCALPHASAT: _source_alpha_saturated,
    D3DBLEND_BOTHSRCALPHA: lambda src, dst, constant: np.broadcast_to(src[:, 3:4], src.shape),
    D3DBLEND_BOTHINVSRCALPHA: lambda src, dst, constant: np.broadcast_to(1.0 - src[:, 3:4], src.shape),
    D3DBLEND_BLENDFACTOR: lambda src, dst, constant: np.broadcast_to(constant, src.shape),
    D3DBLEND_INVBLENDFACTOR: lambda src, dst, constant: np.broadcast_to(1.0 - constant, src.shape),
}


def _factor(code: int, src: np.ndarray, dst: np.ndarray, constant: np.ndarray) -> np.ndarray:
    """The blend factor ``code``; ONE for a code without a factor here (the dual-source ones)."""
    return BLEND_FACTORS.get(code, BLEND_FACTORS[D3DBLEND_ONE])(src, dst, constant)


def blend(raster: RasterState, src: np.ndarray, dst: np.ndarray) -> np.ndarray:
    """D3D9 alpha blending of (F, 4) source and destination colours in [0, 1]."""
    # D3D9: result = src * SRCBLEND op dest * DESTBLEND per channel, alpha by the *ALPHA states when
    # SEPARATEALPHABLENDENABLE (D3DBLEND, D3DBLENDOP reference pages); BLENDFACTOR is a D3DCOLOR.
    constant = d3dcolor_to_floats(raster.blend_factor)
    result = np.empty_like(src)
    for channels, s_code, d_code, op in (
        (slice(0, 3), raster.src_blend, raster.dest_blend, raster.blend_op),
        (slice(3, 4), raster.src_blend_alpha, raster.dest_blend_alpha, raster.blend_op_alpha),
    ):
        # D3D9: BOTHSRCALPHA and BOTHINVSRCALPHA as SRCBLEND also set the destination factor to the
        # inverse (D3DBLEND reference page), whatever DESTBLEND says.
        if s_code == D3DBLEND_BOTHSRCALPHA:
            d_code = D3DBLEND_INVSRCALPHA
        elif s_code == D3DBLEND_BOTHINVSRCALPHA:
            d_code = D3DBLEND_SRCALPHA
        s = src * _factor(s_code, src, dst, constant)
        d = dst * _factor(d_code, src, dst, constant)
        if op == D3DBLENDOP_SUBTRACT:
            value = s - d
        elif op == D3DBLENDOP_REVSUBTRACT:
            value = d - s
        elif op == D3DBLENDOP_MIN:
            value = np.minimum(src, dst)  # D3D9: MIN and MAX ignore the blend factors
        elif op == D3DBLENDOP_MAX:
            value = np.maximum(src, dst)
        else:
            value = s + d
        result[:, channels] = value[:, channels]
    return np.clip(result, 0.0, 1.0)


def _layers(pixel: np.ndarray) -> list[np.ndarray]:
    """Indices of the fragments at flat pixel indices ``pixel`` (in draw order), by layer: layer k holds
    every pixel's k-th fragment, so a layer touches a pixel at most once."""
    order = np.argsort(pixel, kind="stable")
    sorted_pixel = pixel[order]
    first = np.empty(pixel.size, dtype=bool)
    first[0] = True
    first[1:] = sorted_pixel[1:] != sorted_pixel[:-1]
    starts = np.nonzero(first)[0]
    rank = np.arange(pixel.size) - starts[np.cumsum(first) - 1]
    by_rank = np.argsort(rank, kind="stable")
    bounds = np.searchsorted(rank[by_rank], np.arange(int(rank.max()) + 2))
    return [order[by_rank[bounds[k] : bounds[k + 1]]] for k in range(bounds.size - 1)]


def merge(
    target: ReferenceTarget,
    raster: RasterState,
    pixel: np.ndarray,
    depth: np.ndarray,
    color: np.ndarray,
    primitive: np.ndarray,
) -> None:
    """Writes fragments (flat pixel index, depth, RGBA in [0, 1], primitive id) given in draw order."""
    if pixel.size == 0:
        return
    for layer in _layers(pixel):
        _merge_layer(target, raster, (pixel[layer], depth[layer], color[layer], primitive[layer]))


def _merge_layer(target: ReferenceTarget, raster: RasterState, fragments: Batch) -> None:
    """Writes fragments of which no two share a pixel."""
    pixel, depth, color, primitive = fragments
    z_buffer = target.depth.reshape(-1)
    # D3D9: the depth test runs after the alpha test and before blending; with ZENABLE FALSE there
    # is neither test nor write, whatever ZWRITEENABLE says (D3DRS_ZENABLE, D3DRS_ZWRITEENABLE).
    if raster.z_enable:
        passed = compare(raster.z_func, depth, z_buffer[pixel])
        pixel, depth, color, primitive = pixel[passed], depth[passed], color[passed], primitive[passed]
        if raster.z_write:
            z_buffer[pixel] = depth
    if pixel.size == 0:
        return
    rgba = target.color.reshape(-1, 4)
    src = np.clip(color, 0.0, 1.0)
    if raster.blend:
        src = blend(raster, src, rgba[pixel].astype(np.float64) / 255.0)
    written = to_unorm8(src)
    # D3D9: COLORWRITEENABLE bits 0..3 enable red, green, blue and alpha (D3DCOLORWRITEENABLE).
    mask = np.array([bool(raster.color_write & (1 << c)) for c in range(4)])
    if mask.all():
        rgba[pixel] = written
    elif mask.any():
        current = rgba[pixel]
        current[:, mask] = written[:, mask]
        rgba[pixel] = current
    target.primitive.reshape(-1)[pixel] = primitive
