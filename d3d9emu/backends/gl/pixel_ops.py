"""GL state moderngl does not wrap: the depth-stencil buffer, the stencil test, polygon offset, sRGB writes.

The GL backend's depth-stencil buffers are GL_DEPTH24_STENCIL8 renderbuffers (D3DFMT_D24S8) and its own
colour buffers GL_SRGB8_ALPHA8 textures: with GL_FRAMEBUFFER_SRGB disabled GL reads, writes and blends
their bytes as they are (as RGBA8 ones), and enabled it encodes writes and clears to sRGB and blends in
linear space. Render-target texture levels are the RGBA8 textures the samplers read: no sRGB encoding.
"""

from __future__ import annotations

import ctypes
from typing import Any

from ... import constants as d3d
from ...constants import D3DERR_NOTAVAILABLE
from ...errors import D3DError
from ...ffp.drawcall import RasterState, StencilFace, StencilState
from .context import GLContext

GL_FRAMEBUFFER, GL_RENDERBUFFER = 0x8D40, 0x8D41
GL_STENCIL_ATTACHMENT, GL_DEPTH24_STENCIL8, GL_SRGB8_ALPHA8 = 0x8D20, 0x88F0, 0x8C43
GL_STENCIL_TEST, GL_STENCIL_BUFFER_BIT, GL_SCISSOR_TEST = 0x0B90, 0x0400, 0x0C11
GL_FRONT, GL_BACK, GL_FRONT_AND_BACK = 0x0404, 0x0405, 0x0408
GL_POLYGON_OFFSET_FILL, GL_FRAMEBUFFER_SRGB = 0x8037, 0x8DB9
GL_NEVER, GL_ALWAYS = 0x0200, 0x0207
GL_KEEP, GL_ZERO, GL_REPLACE, GL_INCR, GL_DECR, GL_INVERT = 0x1E00, 0, 0x1E01, 0x1E02, 0x1E03, 0x150A
GL_INCR_WRAP, GL_DECR_WRAP = 0x8507, 0x8508
GL_FRAMEBUFFER_COMPLETE = 0x8CD5
# D3DCMPFUNC 1..8 and GL's comparison functions 0x0200..0x0207 run in the same order
_GL_FUNCS = {
    func: GL_NEVER + func - d3d.D3DCMP_NEVER for func in range(d3d.D3DCMP_NEVER, d3d.D3DCMP_ALWAYS + 1)
}
_GL_OPS = {
    d3d.D3DSTENCILOP_KEEP: GL_KEEP,
    d3d.D3DSTENCILOP_ZERO: GL_ZERO,
    d3d.D3DSTENCILOP_REPLACE: GL_REPLACE,
    d3d.D3DSTENCILOP_INCRSAT: GL_INCR,
    d3d.D3DSTENCILOP_DECRSAT: GL_DECR,
    d3d.D3DSTENCILOP_INVERT: GL_INVERT,
    d3d.D3DSTENCILOP_INCR: GL_INCR_WRAP,
    d3d.D3DSTENCILOP_DECR: GL_DECR_WRAP,
}
# GL's polygon-offset unit on a 24-bit unsigned depth buffer (llvmpipe's minimum resolvable difference)
DEPTH_UNIT = 1.0 / ((1 << 24) - 1)


class PixelOps:
    """The entry points, and what the backend last set of each (so unchanged state costs no call)."""

    def __init__(self, context: GLContext) -> None:
        def fn(name: str, *argtypes: Any, restype: Any = None) -> Any:
            address = context.get_proc(name.encode())
            if not address:
                raise D3DError(D3DERR_NOTAVAILABLE, f"the GL driver lacks {name}")
            return ctypes.CFUNCTYPE(restype, *argtypes)(address)

        u, i, f = ctypes.c_uint, ctypes.c_int, ctypes.c_float
        self._bind_renderbuffer = fn("glBindRenderbuffer", u, u)
        self._storage = fn("glRenderbufferStorage", u, u, i, i)
        self._bind_framebuffer = fn("glBindFramebuffer", u, u)
        self._attach = fn("glFramebufferRenderbuffer", u, u, u, u)
        self._status = fn("glCheckFramebufferStatus", u, restype=u)
        self._enable = fn("glEnable", u)
        self._disable = fn("glDisable", u)
        self._stencil_func = fn("glStencilFuncSeparate", u, u, i, u)
        self._stencil_op = fn("glStencilOpSeparate", u, u, u, u)
        self._stencil_mask = fn("glStencilMask", u)
        self._clear_stencil = fn("glClearStencil", i)
        self._clear = fn("glClear", u)
        self._scissor = fn("glScissor", i, i, i, i)
        self._polygon_offset = fn("glPolygonOffset", f, f)
        self.stencil: StencilState | None | bool = False  # False: unknown (set at the next draw)
        self.offset: tuple[float, float] | None | bool = False
        self.srgb: bool | None = None

    def forget(self) -> None:
        """After other code (a clear) changed the state: set everything again at the next draw."""
        self.stencil = self.offset = False
        self.srgb = None

    def make_storage(self, color: int, depth: int, width: int, height: int) -> None:
        """Gives moderngl's renderbuffers (GL names) their D3D9 formats: sRGB-capable colour, D24S8."""
        self._bind_renderbuffer(GL_RENDERBUFFER, color)
        self._storage(GL_RENDERBUFFER, GL_SRGB8_ALPHA8, width, height)
        self._bind_renderbuffer(GL_RENDERBUFFER, depth)
        self._storage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width, height)
        self._bind_renderbuffer(GL_RENDERBUFFER, 0)

    def depth_stencil_storage(self, depth: int, width: int, height: int) -> None:
        """Gives a moderngl depth renderbuffer (GL name) D3DFMT_D24S8's storage, GL_DEPTH24_STENCIL8."""
        self._bind_renderbuffer(GL_RENDERBUFFER, depth)
        self._storage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width, height)
        self._bind_renderbuffer(GL_RENDERBUFFER, 0)

    def attach_stencil(self, framebuffer: int, depth: int, restore: int) -> None:
        """Attaches the depth renderbuffer's stencil too (moderngl attaches depth only), then binds
        framebuffer ``restore`` again (the one moderngl believes bound)."""
        self._bind_framebuffer(GL_FRAMEBUFFER, framebuffer)
        self._attach(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth)
        status = self._status(GL_FRAMEBUFFER)
        self._bind_framebuffer(GL_FRAMEBUFFER, restore)
        if status != GL_FRAMEBUFFER_COMPLETE:
            raise D3DError(D3DERR_NOTAVAILABLE, f"the GL framebuffer with D24S8 is incomplete (0x{status:X})")

    def clear_stencil(self, boxes: list[tuple[int, int, int, int]], value: int, srgb: bool) -> None:
        """Clears the stencil of the bound framebuffer inside each (x, y, w, h) box to ``value``."""
        self._stencil_mask(0xFF)
        self._clear_stencil(value & 0xFF)
        self._enable(GL_SCISSOR_TEST)
        for box in boxes:
            self._scissor(*box)
            self._clear(GL_STENCIL_BUFFER_BIT)
        self.stencil = False  # the write mask moved

    def set_srgb(self, on: bool) -> None:
        if self.srgb is not on:
            (self._enable if on else self._disable)(GL_FRAMEBUFFER_SRGB)
            self.srgb = on

    def apply(self, raster: RasterState) -> None:
        """The stencil test, polygon offset and sRGB writes of ``raster``."""
        stencil = raster.stencil_test
        if stencil != self.stencil:
            self._apply_stencil(stencil)
            self.stencil = stencil
        offset = None
        if raster.depth_bias or raster.slope_scale_depth_bias:
            # D3D9: DEPTHBIAS is in depth units (added to z in [0, 1]); SLOPESCALEDEPTHBIAS multiplies the
            # triangle's largest depth slope per pixel, as GL's factor does (D3DRENDERSTATETYPE, "Depth
            # Bias" in the Direct3D 9 documentation); GL's units count its resolvable steps.
            offset = (raster.slope_scale_depth_bias, raster.depth_bias / DEPTH_UNIT)
        if offset != self.offset:
            if offset is None:
                self._disable(GL_POLYGON_OFFSET_FILL)
            else:
                self._enable(GL_POLYGON_OFFSET_FILL)
                self._polygon_offset(*offset)
            self.offset = offset
        self.set_srgb(raster.srgb_write)

    def _apply_stencil(self, stencil: StencilState | None) -> None:
        if stencil is None:
            self._disable(GL_STENCIL_TEST)
            return
        self._enable(GL_STENCIL_TEST)
        self._stencil_mask(stencil.write_mask)
        # D3D9 front faces (clockwise on screen) are GL's counter-clockwise ones once y is flipped
        for face, side in ((GL_FRONT, stencil.front), (GL_BACK, stencil.back)):
            self._face(face, side, stencil)

    def _face(self, face: int, side: StencilFace, stencil: StencilState) -> None:
        func = _GL_FUNCS.get(side.func, GL_ALWAYS)
        self._stencil_func(face, func, stencil.ref, stencil.mask)
        self._stencil_op(face, _op(side.fail), _op(side.z_fail), _op(side.pass_op))


def _op(op: int) -> int:
    return _GL_OPS.get(op, GL_KEEP)

