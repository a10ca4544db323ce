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
    D3DSTENCILOP_DECR,
    D3DSTENCILOP_DECRSAT,
    D3DSTENCILOP_INCR,
    D3DSTENCILOP_INCRSAT,
    D3DSTENCILOP_INVERT,
    D3DSTENCILOP_REPLACE,
    D3DSTENCILOP_ZERO,
)
from ...ffp.drawcall import STENCIL_BITS, RasterState, StencilState
from .raster import compare


@dataclass(eq=False)
class ReferenceColorBuffer:
    """A colour buffer: 8-bit RGBA and the primitive that wrote each pixel (the back buffer's, a render
    target surface's or a render-target texture level's)."""

    width: int
    height: int
    color: np.ndarray  # (H, W, 4) uint8 RGBA, row 0 the top row
    primitive: np.ndarray  # (H, W) int64: id of the primitive last written (-1 after a colour clear)

    BYTES_PER_PIXEL = 4 + 8

    @staticmethod
    def create(width: int, height: int) -> ReferenceColorBuffer:
        return ReferenceColorBuffer(
            width,
            height,
            np.zeros((height, width, 4), dtype=np.uint8),
            np.full((height, width), -1, dtype=np.int64),
        )


@dataclass(eq=False)
class ReferenceDepthStencil:
    """A depth-stencil buffer: float64 depth on the 24-bit grid and 8-bit stencil (D3DFMT_D24S8's)."""

    width: int
    height: int
    depth: np.ndarray  # (H, W) float64
    stencil: np.ndarray  # (H, W) uint8

    BYTES_PER_PIXEL = 8 + 1

    @staticmethod
    def create(width: int, height: int) -> ReferenceDepthStencil:
        depth = np.ones((height, width), dtype=np.float64)
        return ReferenceDepthStencil(width, height, depth, np.zeros((height, width), dtype=np.uint8))


@dataclass(eq=False)
class ReferenceTarget:
    """A render target: 8-bit RGBA colour, float64 depth, 8-bit stencil, and the primitive that wrote
    each pixel.

    ``color`` and ``primitive`` are the colour buffer's arrays, ``depth`` and ``stencil`` the
    depth-stencil buffer's (its top-left corner where it is larger than the colour buffer; buffers of
    their own, never tested, where there is none).
    """

    width: int
    height: int
    color: np.ndarray  # (H, W, 4) uint8 RGBA, row 0 the top row
    depth: np.ndarray  # (H, W) float64
    primitive: np.ndarray  # (H, W) int64: id of the primitive last written (-1 after a colour clear)
    stencil: np.ndarray  # (H, W) uint8 (D3DFMT_D24S8's stencil)
    samples_passed: int = 0  # fragments that passed depth and stencil (occlusion queries)
    color_buffer: ReferenceColorBuffer | None = None
    depth_stencil: ReferenceDepthStencil | None = None

    BYTES_PER_PIXEL = 4 + 8 + 8 + 1  # RGBA8 colour, float64 depth, int64 primitive id, stencil

    @staticmethod
    def create(width: int, height: int) -> ReferenceTarget:
        color = ReferenceColorBuffer.create(width, height)
        return ReferenceTarget.of(color, ReferenceDepthStencil.create(width, height))

    @staticmethod
    def of(color: ReferenceColorBuffer, depth_stencil: ReferenceDepthStencil | None) -> ReferenceTarget:
        """The target drawing into ``color`` with ``depth_stencil`` (None: no depth-stencil buffer)."""
        width, height = color.width, color.height
        if depth_stencil is None:
            depth = np.ones((height, width), dtype=np.float64)
            stencil = np.zeros((height, width), dtype=np.uint8)
        else:
            # D3D9: a depth buffer larger than the render target is used from its top-left corner
            # (oracle target_probe bigds_pixel_left, bigds_pixel_right); the device never pairs a
            # smaller one
            depth = depth_stencil.depth[:height, :width]
            stencil = depth_stencil.stencil[:height, :width]
        return ReferenceTarget(width, height, color.color, depth, color.primitive, stencil,
                               color_buffer=color, depth_stencil=depth_stencil)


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


def linear_to_srgb(values: np.ndarray) -> np.ndarray:
    """Linear values in [0, 1] encoded to sRGB (IEC 61966-2-1)."""
    values = np.clip(values, 0.0, 1.0)
    return np.where(values <= 0.0031308, values * 12.92, 1.055 * np.power(values, 1.0 / 2.4) - 0.055)


def srgb_to_linear(values: np.ndarray) -> np.ndarray:
    """sRGB values in [0, 1] decoded to linear."""
    return np.where(values <= 0.04045, values / 12.92, np.power((values + 0.055) / 1.055, 2.4))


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


STENCIL_TOP = (1 << STENCIL_BITS) - 1


def stencil_op(op: np.ndarray, value: np.ndarray, ref: int) -> np.ndarray:
    """The D3DSTENCILOP per fragment ``op`` applied to stencil values ``value`` (int64)."""
    # D3D9: INCRSAT and DECRSAT clamp to 0 .. 2^bits - 1, INCR and DECR wrap, INVERT flips every bit,
    # REPLACE writes STENCILREF; KEEP and an unknown op leave the value (D3DSTENCILOP reference page).
    result = value.copy()
    for code, new in (
        (D3DSTENCILOP_ZERO, np.zeros_like(value)),
        (D3DSTENCILOP_REPLACE, np.full_like(value, ref)),
        (D3DSTENCILOP_INCRSAT, np.minimum(value + 1, STENCIL_TOP)),
        (D3DSTENCILOP_DECRSAT, np.maximum(value - 1, 0)),
        (D3DSTENCILOP_INVERT, ~value & STENCIL_TOP),
        (D3DSTENCILOP_INCR, (value + 1) & STENCIL_TOP),
        (D3DSTENCILOP_DECR, (value - 1) & STENCIL_TOP),
    ):
        chosen = op == code
        result[chosen] = new[chosen]
    return result


def merge(
    target: ReferenceTarget,
    raster: RasterState,
    pixel: np.ndarray,
    depth: np.ndarray,
    color: np.ndarray,
    primitive: np.ndarray,
    back: np.ndarray | None = None,
) -> None:
    """Writes fragments (flat pixel index, depth, RGBA in [0, 1], primitive id, and whether each is of a
    counter-clockwise triangle) given in draw order."""
    if pixel.size == 0:
        return
    if back is None:
        back = np.zeros(pixel.size, dtype=bool)
    for layer in _layers(pixel):
        fragments = (pixel[layer], depth[layer], color[layer], primitive[layer])
        _merge_layer(target, raster, fragments, back[layer])


def _stencil_tested(
    target: ReferenceTarget,
    stencil: StencilState,
    pixel: np.ndarray,
    back: np.ndarray,
    depth_passed: np.ndarray,
) -> np.ndarray:
    """Runs the stencil test of fragments at distinct ``pixel``s, writes the ops' results, and gives which
    fragments passed it and the depth test."""
    # a buffer larger than the colour buffer is a strided view: index it through .flat
    buffer = target.stencil.reshape(-1) if target.stencil.flags.c_contiguous else target.stencil.flat
    current = buffer[pixel].astype(np.int64)
    sides = (stencil.front, stencil.back)

    def per_fragment(field: str) -> np.ndarray:
        return np.where(back, getattr(sides[1], field), getattr(sides[0], field))

    passed = np.empty(pixel.size, dtype=bool)
    for side, chosen in ((sides[0], ~back), (sides[1], back)):
        # D3D9: the test is (STENCILREF & STENCILMASK) FUNC (stencil & STENCILMASK)
        passed[chosen] = compare(side.func, np.full(int(chosen.sum()), stencil.ref & stencil.mask),
                                 current[chosen] & stencil.mask)
    op = np.where(~passed, per_fragment("fail"), np.where(depth_passed, per_fragment("pass_op"),
                                                         per_fragment("z_fail")))
    new = stencil_op(op, current, stencil.ref)
    mask = stencil.write_mask
    buffer[pixel] = ((current & ~mask) | (new & mask)).astype(np.uint8)
    return passed & depth_passed


def _merge_layer(target: ReferenceTarget, raster: RasterState, fragments: Batch, back: np.ndarray) -> None:
    """Writes fragments of which no two share a pixel."""
    pixel, depth, color, primitive = fragments
    # a depth buffer larger than the colour buffer is a strided view: index it through .flat
    z_buffer = target.depth.reshape(-1) if target.depth.flags.c_contiguous else target.depth.flat
    # D3D9: the depth test runs after the alpha test and before blending; with ZENABLE FALSE there
    # is neither test nor write, whatever ZWRITEENABLE says (D3DRS_ZENABLE, D3DRS_ZWRITEENABLE).
    if raster.z_enable:
        depth_passed = compare(raster.z_func, depth, z_buffer[pixel])
    else:
        depth_passed = np.ones(pixel.size, dtype=bool)
    stencil = raster.stencil_test
    if stencil is not None:
        # D3D9: the stencil test runs with the depth test: a fragment failing it takes STENCILFAIL, one
        # passing it and failing depth STENCILZFAIL, one passing both STENCILPASS (D3DRS_STENCILFAIL..).
        passed = _stencil_tested(target, stencil, pixel, back, depth_passed)
    else:
        passed = depth_passed
    if not passed.all():
        pixel, depth, color, primitive = pixel[passed], depth[passed], color[passed], primitive[passed]
    if raster.z_enable and raster.z_write:
        z_buffer[pixel] = depth
    target.samples_passed += int(pixel.size)
    if pixel.size == 0:
        return
    rgba = target.color.reshape(-1, 4)
    src = np.clip(color, 0.0, 1.0)
    if raster.srgb_write:
        # D3D9: SRGBWRITEENABLE encodes the colour to sRGB on write; blending reads the target decoded
        # to linear and blends in linear space (oracle scene scissor_srgb).
        if raster.blend:
            dst = rgba[pixel].astype(np.float64) / 255.0
            dst[:, :3] = srgb_to_linear(dst[:, :3])
            src = blend(raster, src, dst)
        src = src.copy()
        src[:, :3] = linear_to_srgb(src[:, :3])
    elif raster.blend:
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
