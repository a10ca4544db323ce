"""The output merger: depth test and write, alpha blending and the colour write mask, in draw order.

Fragments of one draw are merged in layers: layer k holds, for every pixel, its k-th fragment in
primitive order, so each layer touches a pixel at most once and a vectorised pass over the layers
gives exactly the result of processing the fragments one by one.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ...ffp.drawcall import RasterState
from .raster import compare

BLEND_ZERO, BLEND_ONE, BLEND_SRCCOLOR, BLEND_INVSRCCOLOR = 1, 2, 3, 4
BLEND_SRCALPHA, BLEND_INVSRCALPHA, BLEND_DESTALPHA, BLEND_INVDESTALPHA = 5, 6, 7, 8
BLEND_DESTCOLOR, BLEND_INVDESTCOLOR, BLEND_SRCALPHASAT = 9, 10, 11
BLEND_BOTHSRCALPHA, BLEND_BOTHINVSRCALPHA, BLEND_BLENDFACTOR, BLEND_INVBLENDFACTOR = 12, 13, 14, 15
OP_ADD, OP_SUBTRACT, OP_REVSUBTRACT, OP_MIN, OP_MAX = 1, 2, 3, 4, 5


@dataclass
class ReferenceTarget:
    """A render target: 8-bit RGBA colour, float64 depth, and the primitive that wrote each pixel."""

    width: int
    height: int
    color: np.ndarray  # (H, W, 4) uint8 RGBA, row 0 the top row
    depth: np.ndarray  # (H, W) float64
    primitive: np.ndarray  # (H, W) int64: id of the primitive last written (-1 after a colour clear)

    @staticmethod
    def create(width: int, height: int) -> ReferenceTarget:
        return ReferenceTarget(
            width,
            height,
            np.zeros((height, width, 4), dtype=np.uint8),
            np.ones((height, width), dtype=np.float64),
            np.full((height, width), -1, dtype=np.int64),
        )


DEPTH_STEPS = float((1 << 24) - 1)


def quantize_depth(depth: np.ndarray) -> np.ndarray:
    """Depth as a 24-bit depth buffer holds it (still float64, on the 24-bit grid)."""
    # D3D9: D3DFMT_D24S8 (the format of the golden scenes' depth buffer) stores z as 24-bit unsigned
    # normalised values, so depths closer than 1/(2^24 - 1) compare equal, as in the oracle.
    return np.rint(np.clip(depth, 0.0, 1.0) * DEPTH_STEPS) / DEPTH_STEPS


def to_unorm8(values: np.ndarray) -> np.ndarray:
    """Colours in [0, 1] to 8 bits, rounding to nearest like a UNORM render target."""
    return np.floor(np.clip(values, 0.0, 1.0) * 255.0 + 0.5).astype(np.uint8)


def _argb(color: int) -> np.ndarray:
    c = color & 0xFFFFFFFF
    return np.array([(c >> 16) & 255, (c >> 8) & 255, c & 255, (c >> 24) & 255], dtype=np.float64) / 255.0


def _factor(code: int, src: np.ndarray, dst: np.ndarray, constant: np.ndarray) -> np.ndarray:
    one = np.ones_like(src)
    sa = src[:, 3:4]
    da = dst[:, 3:4]
    if code == BLEND_ZERO:
        return np.zeros_like(src)
    if code == BLEND_SRCCOLOR:
        return src
    if code == BLEND_INVSRCCOLOR:
        return one - src
    if code in (BLEND_SRCALPHA, BLEND_BOTHSRCALPHA):
        return np.broadcast_to(sa, src.shape)
    if code in (BLEND_INVSRCALPHA, BLEND_BOTHINVSRCALPHA):
        return np.broadcast_to(1.0 - sa, src.shape)
    if code == BLEND_DESTALPHA:
        return np.broadcast_to(da, src.shape)
    if code == BLEND_INVDESTALPHA:
        return np.broadcast_to(1.0 - da, src.shape)
    if code == BLEND_DESTCOLOR:
        return dst
    if code == BLEND_INVDESTCOLOR:
        return one - dst
    if code == BLEND_SRCALPHASAT:
        f = np.minimum(sa, 1.0 - da)
        return np.concatenate([np.broadcast_to(f, (src.shape[0], 3)), one[:, 3:4]], axis=1)
    if code == BLEND_BLENDFACTOR:
        return np.broadcast_to(constant, src.shape)
    if code == BLEND_INVBLENDFACTOR:
        return np.broadcast_to(1.0 - constant, src.shape)
    return one


def blend(raster: RasterState, src: np.ndarray, dst: np.ndarray) -> np.ndarray:
    """D3D9 alpha blending of (F, 4) source and destination colours in [0, 1]."""
    # D3D9: result = src * SRCBLEND op dest * DESTBLEND per channel, alpha by the *ALPHA states when
    # SEPARATEALPHABLENDENABLE (D3DBLEND, D3DBLENDOP reference pages); BLENDFACTOR is a D3DCOLOR.
    constant = _argb(raster.blend_factor)
    result = np.empty_like(src)
    for channels, s_code, d_code, op in (
        (slice(0, 3), raster.src_blend, raster.dest_blend, raster.blend_op),
        (slice(3, 4), raster.src_blend_alpha, raster.dest_blend_alpha, raster.blend_op_alpha),
    ):
        # D3D9: BOTHSRCALPHA and BOTHINVSRCALPHA as SRCBLEND also set the destination factor to the
        # inverse (D3DBLEND reference page), whatever DESTBLEND says.
        if s_code == BLEND_BOTHSRCALPHA:
            d_code = BLEND_INVSRCALPHA
        elif s_code == BLEND_BOTHINVSRCALPHA:
            d_code = BLEND_SRCALPHA
        s = src * _factor(s_code, src, dst, constant)
        d = dst * _factor(d_code, src, dst, constant)
        if op == OP_SUBTRACT:
            value = s - d
        elif op == OP_REVSUBTRACT:
            value = d - s
        elif op == OP_MIN:
            value = np.minimum(src, dst)  # D3D9: MIN and MAX ignore the blend factors
        elif op == OP_MAX:
            value = np.maximum(src, dst)
        else:
            value = s + d
        result[:, channels] = value[:, channels]
    return np.clip(result, 0.0, 1.0)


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
    order = np.argsort(pixel, kind="stable")
    pixel, depth, color, primitive = pixel[order], depth[order], color[order], primitive[order]
    first = np.empty(pixel.size, dtype=bool)
    first[0] = True
    first[1:] = pixel[1:] != pixel[:-1]
    starts = np.nonzero(first)[0]
    rank = np.arange(pixel.size) - starts[np.cumsum(first) - 1]
    by_rank = np.argsort(rank, kind="stable")
    bounds = np.searchsorted(rank[by_rank], np.arange(int(rank.max()) + 2))

    z_buffer = target.depth.reshape(-1)
    rgba = target.color.reshape(-1, 4)
    ids = target.primitive.reshape(-1)
    mask = np.array([bool(raster.color_write & (1 << c)) for c in range(4)])
    for k in range(bounds.size - 1):
        layer = by_rank[bounds[k] : bounds[k + 1]]
        p = pixel[layer]
        # D3D9: the depth test runs after the alpha test and before blending; with ZENABLE FALSE there
        # is neither test nor write, whatever ZWRITEENABLE says (D3DRS_ZENABLE, D3DRS_ZWRITEENABLE).
        if raster.z_enable:
            passed = compare(raster.z_func, depth[layer], z_buffer[p])
            layer, p = layer[passed], p[passed]
            if raster.z_write:
                z_buffer[p] = depth[layer]
        if layer.size == 0:
            continue
        src = np.clip(color[layer], 0.0, 1.0)
        if raster.blend:
            src = blend(raster, src, rgba[p].astype(np.float64) / 255.0)
        written = to_unorm8(src)
        # D3D9: COLORWRITEENABLE bits 0..3 enable red, green, blue and alpha (D3DCOLORWRITEENABLE).
        if mask.all():
            rgba[p] = written
        elif mask.any():
            current = rgba[p]
            current[:, mask] = written[:, mask]
            rgba[p] = current
        ids[p] = primitive[layer]
