"""Golden scenes of the pixel pipeline beyond blending: the stencil test and its operations (one- and
two-sided), stencil clears, the scissor test against draws and clears, sRGB writes."""

from __future__ import annotations

import d3d9emu.constants as d3d9
from d3d9emu.scene import ScriptDevice

from .common import argb
from .raster import quad, unlit_two_sided
from .registry import scene

ALL = d3d9.D3DCLEAR_TARGET | d3d9.D3DCLEAR_ZBUFFER | d3d9.D3DCLEAR_STENCIL


def _stencil(dev: ScriptDevice, func: int, ref: int, fail: int, zfail: int, pass_: int) -> None:
    rs = dev.SetRenderState
    rs(d3d9.D3DRS_STENCILENABLE, d3d9.TRUE)
    rs(d3d9.D3DRS_STENCILFUNC, func)
    rs(d3d9.D3DRS_STENCILREF, ref)
    rs(d3d9.D3DRS_STENCILFAIL, fail)
    rs(d3d9.D3DRS_STENCILZFAIL, zfail)
    rs(d3d9.D3DRS_STENCILPASS, pass_)


def _show_stencil(dev: ScriptDevice) -> None:
    """Paints each pixel by its stencil value 0..5 (EQUAL tests), full-screen quads."""
    dev.SetRenderState(d3d9.D3DRS_ZENABLE, d3d9.FALSE)
    colors = [argb(0, 0, 0), argb(1, 0, 0), argb(0, 1, 0), argb(0, 0, 1), argb(1, 1, 0), argb(0, 1, 1)]
    for value, color in enumerate(colors):
        _stencil(dev, d3d9.D3DCMP_EQUAL, value, d3d9.D3DSTENCILOP_KEEP, d3d9.D3DSTENCILOP_KEEP,
                 d3d9.D3DSTENCILOP_KEEP)
        quad(dev, 0, 0, 64, 64, [color] * 4)
    dev.SetRenderState(d3d9.D3DRS_ZENABLE, d3d9.TRUE)


@scene(64, 64)
def stencil_ops(dev: ScriptDevice) -> None:
    """Stencil clears (whole and by rectangle), INCR/INCRSAT/DECR/REPLACE/ZERO/INVERT with the depth test
    failing and passing, STENCILMASK, and two-sided stencil (CCW_* on counter-clockwise triangles)."""
    unlit_two_sided(dev)
    dev.Clear(0, None, ALL, 0xFF000000, 1.0, 1)
    dev.Clear(1, [(40, 40, 64, 64)], d3d9.D3DCLEAR_STENCIL, 0, 1.0, 3)
    quad(dev, 0, 32, 64, 64, [argb(0.2, 0.2, 0.2)] * 4)  # depth 0.5 in the bottom half
    dev.SetRenderState(d3d9.D3DRS_ZFUNC, d3d9.D3DCMP_LESS)
    _stencil(dev, d3d9.D3DCMP_ALWAYS, 4, d3d9.D3DSTENCILOP_KEEP, d3d9.D3DSTENCILOP_INCRSAT,
             d3d9.D3DSTENCILOP_INCR)
    quad(dev, 4, 4, 30, 60, [argb(0.5, 0, 0)] * 4)  # top: +1 (pass), bottom: +1 (z fails)
    _stencil(dev, d3d9.D3DCMP_LESSEQUAL, 2, d3d9.D3DSTENCILOP_ZERO, d3d9.D3DSTENCILOP_DECR,
             d3d9.D3DSTENCILOP_REPLACE)
    dev.SetRenderState(d3d9.D3DRS_STENCILMASK, 0x3)
    quad(dev, 20, 10, 50, 56, [argb(0, 0.5, 0)] * 4)
    dev.SetRenderState(d3d9.D3DRS_STENCILMASK, 0xFF)
    dev.dump("drawn")
    _show_stencil(dev)
    dev.dump("stencil")
    dev.Clear(0, None, ALL, 0xFF000000, 1.0, 2)
    rs = dev.SetRenderState
    keep = d3d9.D3DSTENCILOP_KEEP
    _stencil(dev, d3d9.D3DCMP_ALWAYS, 5, keep, keep, d3d9.D3DSTENCILOP_INCR)
    rs(d3d9.D3DRS_TWOSIDEDSTENCILMODE, d3d9.TRUE)
    rs(d3d9.D3DRS_CCW_STENCILFUNC, d3d9.D3DCMP_ALWAYS)
    rs(d3d9.D3DRS_CCW_STENCILPASS, d3d9.D3DSTENCILOP_REPLACE)
    quad(dev, 4, 4, 28, 60, [argb(0.3, 0.3, 0.3)] * 4)  # strip order: clockwise first, then ccw
    quad(dev, 60, 4, 36, 60, [argb(0.3, 0.3, 0.3)] * 4)
    rs(d3d9.D3DRS_TWOSIDEDSTENCILMODE, d3d9.FALSE)
    _show_stencil(dev)
    dev.dump("two_sided")


@scene(64, 64)
def scissor_srgb(dev: ScriptDevice) -> None:
    """The scissor test on draws and on clears, and SRGBWRITEENABLE on draws, blends and clears."""
    unlit_two_sided(dev)
    dev.Clear(0, None, d3d9.D3DCLEAR_TARGET | d3d9.D3DCLEAR_ZBUFFER, 0xFF000040, 1.0, 0)
    dev.SetScissorRect((8, 12, 40, 30))
    dev.SetRenderState(d3d9.D3DRS_SCISSORTESTENABLE, d3d9.TRUE)
    quad(dev, 0, 0, 64, 64, [argb(1, 0, 0), argb(0, 1, 0), argb(0, 0, 1), argb(1, 1, 1)])
    dev.Clear(1, [(30, 20, 60, 60)], d3d9.D3DCLEAR_TARGET, 0xFF00FF00, 1.0, 0)
    dev.dump("scissor")
    dev.SetRenderState(d3d9.D3DRS_SCISSORTESTENABLE, d3d9.FALSE)
    dev.SetRenderState(d3d9.D3DRS_SRGBWRITEENABLE, d3d9.TRUE)
    dev.Clear(0, None, d3d9.D3DCLEAR_TARGET, 0xFF7F7F7F, 1.0, 0)
    quad(dev, 0, 0, 32, 64, [argb(1, 0, 0), argb(0, 1, 0), argb(0, 0, 1), argb(0, 0, 0)])
    dev.SetRenderState(d3d9.D3DRS_ALPHABLENDENABLE, d3d9.TRUE)
    dev.SetRenderState(d3d9.D3DRS_SRCBLEND, d3d9.D3DBLEND_SRCALPHA)
    dev.SetRenderState(d3d9.D3DRS_DESTBLEND, d3d9.D3DBLEND_INVSRCALPHA)
    corners = [argb(1, 1, 1, 0.25), argb(0, 0, 0, 0.5), argb(1, 0, 1, 0.75), argb(0, 1, 0, 1)]
    quad(dev, 16, 16, 60, 48, corners)
    dev.dump("srgb")
