"""The draw-call contract: what the device hands a backend, and what a backend must offer. No GL here.

Two backends implement ``Backend``: the GL one (d3d9emu.backends.gl) and the float64 reference
(d3d9emu.backends.reference). Both receive the same ``DrawCall``: the key, the prepared constants,
the raster state and the raw vertex bytes.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import numpy as np

from ..constants import (
    D3DPRIMITIVETYPE,
    D3DRS_ALPHABLENDENABLE,
    D3DRS_BLENDFACTOR,
    D3DRS_BLENDOP,
    D3DRS_BLENDOPALPHA,
    D3DRS_CCW_STENCILFAIL,
    D3DRS_CCW_STENCILFUNC,
    D3DRS_CCW_STENCILPASS,
    D3DRS_CCW_STENCILZFAIL,
    D3DRS_COLORWRITEENABLE,
    D3DRS_CULLMODE,
    D3DRS_DEPTHBIAS,
    D3DRS_DESTBLEND,
    D3DRS_DESTBLENDALPHA,
    D3DRS_DITHERENABLE,
    D3DRS_FILLMODE,
    D3DRS_LASTPIXEL,
    D3DRS_POINTSIZE,
    D3DRS_POINTSIZE_MAX,
    D3DRS_POINTSIZE_MIN,
    D3DRS_SCISSORTESTENABLE,
    D3DRS_SEPARATEALPHABLENDENABLE,
    D3DRS_SLOPESCALEDEPTHBIAS,
    D3DRS_SRCBLEND,
    D3DRS_SRCBLENDALPHA,
    D3DRS_SRGBWRITEENABLE,
    D3DRS_STENCILENABLE,
    D3DRS_STENCILFAIL,
    D3DRS_STENCILFUNC,
    D3DRS_STENCILMASK,
    D3DRS_STENCILPASS,
    D3DRS_STENCILREF,
    D3DRS_STENCILWRITEMASK,
    D3DRS_STENCILZFAIL,
    D3DRS_TWOSIDEDSTENCILMODE,
    D3DRS_ZENABLE,
    D3DRS_ZFUNC,
    D3DRS_ZWRITEENABLE,
    D3DSAMP_ADDRESSU,
    D3DSAMP_ADDRESSV,
    D3DSAMP_ADDRESSW,
    D3DSAMP_BORDERCOLOR,
    D3DSAMP_MAGFILTER,
    D3DSAMP_MAXANISOTROPY,
    D3DSAMP_MAXMIPLEVEL,
    D3DSAMP_MINFILTER,
    D3DSAMP_MIPFILTER,
    D3DSAMP_MIPMAPLODBIAS,
    D3DSAMP_SRGBTEXTURE,
)
from ..fvf import VertexLayout
from ..state import DeviceState, dword_to_float
from .constants import MAX_POINT_SIZE, FFConstants, PendingConstants
from .key import ShaderKey

MIN_DEPTH_SPAN = 0.001
STENCIL_BITS = 8  # D3DFMT_D24S8's stencil, the one stencil format emulated


@dataclass(frozen=True)
class StencilFace:
    """The stencil test and operations of one winding: D3DCMPFUNC and three D3DSTENCILOPs."""

    func: int
    fail: int
    z_fail: int
    pass_op: int


@dataclass(frozen=True)
class StencilState:
    """D3DRS_STENCIL*: the test (ref & mask) FUNC (stencil & mask), ops by winding, the write mask."""

    enabled: bool  # STENCILENABLE, and the buffer has stencil bits
    two_sided: bool  # TWOSIDEDSTENCILMODE
    front: StencilFace  # clockwise triangles (D3D9's front faces), lines and points
    ccw: StencilFace  # the CCW_* states
    ref: int
    mask: int
    write_mask: int

    @property
    def back(self) -> StencilFace:
        """What counter-clockwise triangles take."""
        # D3D9: with TWOSIDEDSTENCILMODE the CCW_* states apply to counter-clockwise triangles
        # (D3DRENDERSTATETYPE reference page), whatever CULLMODE says; without it the front states.
        return self.ccw if self.two_sided else self.front

    @staticmethod
    def from_states(rs: dict[int, int]) -> StencilState:
        front = StencilFace(rs[D3DRS_STENCILFUNC], rs[D3DRS_STENCILFAIL], rs[D3DRS_STENCILZFAIL],
                            rs[D3DRS_STENCILPASS])
        ccw = StencilFace(rs[D3DRS_CCW_STENCILFUNC], rs[D3DRS_CCW_STENCILFAIL], rs[D3DRS_CCW_STENCILZFAIL],
                          rs[D3DRS_CCW_STENCILPASS])
        top = (1 << STENCIL_BITS) - 1
        # D3D9: the reference and the masks act on the buffer's stencil bits only.
        return StencilState(bool(rs[D3DRS_STENCILENABLE]), bool(rs[D3DRS_TWOSIDEDSTENCILMODE]), front, ccw,
                            rs[D3DRS_STENCILREF] & top, rs[D3DRS_STENCILMASK] & top,
                            rs[D3DRS_STENCILWRITEMASK] & top)


@dataclass(frozen=True)
class RasterState:
    """Render states that act after the vertex stage (culling, fill, depth, blending)."""

    cull: int
    fill: int
    z_enable: bool
    z_write: bool
    z_func: int
    color_write: int
    blend: bool
    src_blend: int
    dest_blend: int
    blend_op: int
    src_blend_alpha: int
    dest_blend_alpha: int
    blend_op_alpha: int
    blend_factor: int
    viewport: tuple[int, int, int, int]
    depth_range: tuple[float, float]
    z_clip: bool = True  # clip at 0 <= z <= w (False: pretransformed vertices without a depth test)
    point_size: float = 1.0  # the size of points whose key computes none, clamped as D3D9 clamps it
    stencil: StencilState | None = None  # None or not enabled: no stencil test
    scissor: tuple[int, int, int, int] | None = None  # (x, y, width, height) with SCISSORTESTENABLE
    depth_bias: float = 0.0  # D3DRS_DEPTHBIAS: added to the depth of triangles
    slope_scale_depth_bias: float = 0.0  # times the triangle's largest depth slope per pixel
    srgb_write: bool = False  # linear colour to sRGB on write, blending in linear space
    last_pixel: bool = True  # lines draw their last pixel
    dither: bool = False  # accepted, no effect: 8-bit targets are not dithered

    @staticmethod
    def from_state(state: DeviceState) -> RasterState:
        rs = state.render_states
        vp = state.viewport
        separate = bool(rs[D3DRS_SEPARATEALPHABLENDENABLE])
        scissor = None
        if rs[D3DRS_SCISSORTESTENABLE]:
            left, top, right, bottom = state.scissor_rect
            scissor = (left, top, max(right - left, 0), max(bottom - top, 0))
        return RasterState(
            cull=rs[D3DRS_CULLMODE],
            fill=rs[D3DRS_FILLMODE],
            z_enable=rs[D3DRS_ZENABLE] != 0,
            z_write=bool(rs[D3DRS_ZWRITEENABLE]),
            z_func=rs[D3DRS_ZFUNC],
            color_write=rs[D3DRS_COLORWRITEENABLE] & 0xF,
            blend=bool(rs[D3DRS_ALPHABLENDENABLE]),
            src_blend=rs[D3DRS_SRCBLEND],
            dest_blend=rs[D3DRS_DESTBLEND],
            blend_op=rs[D3DRS_BLENDOP],
            src_blend_alpha=rs[D3DRS_SRCBLENDALPHA] if separate else rs[D3DRS_SRCBLEND],
            dest_blend_alpha=rs[D3DRS_DESTBLENDALPHA] if separate else rs[D3DRS_DESTBLEND],
            blend_op_alpha=rs[D3DRS_BLENDOPALPHA] if separate else rs[D3DRS_BLENDOP],
            blend_factor=rs[D3DRS_BLENDFACTOR],
            viewport=(vp.X, vp.Y, vp.Width, vp.Height),
            # D3D9: a depth range that is empty or inverted draws as MinZ .. MinZ + 0.001 (Windows in
            # Wine's visual.c test_viewport: MinZ = MaxZ = 0 gives depth 0.001, MinZ 0.5, MaxZ 0 gives 0.501).
            depth_range=(vp.MinZ, max(vp.MaxZ, vp.MinZ + MIN_DEPTH_SPAN)),
            point_size=clamped_point_size(state, state.rs_float(D3DRS_POINTSIZE)),
            stencil=StencilState.from_states(rs),
            scissor=scissor,
            depth_bias=dword_to_float(rs[D3DRS_DEPTHBIAS]),
            slope_scale_depth_bias=dword_to_float(rs[D3DRS_SLOPESCALEDEPTHBIAS]),
            srgb_write=bool(rs[D3DRS_SRGBWRITEENABLE]),
            last_pixel=bool(rs[D3DRS_LASTPIXEL]),
            # D3D9: DITHERENABLE dithers only targets of fewer than 8 bits a channel; X8R8G8B8 and
            # A8R8G8B8 look the same either way (Windows drivers and the oracle draw the same pixels).
            dither=bool(rs[D3DRS_DITHERENABLE]),
        )

    def draw_box(self, width: int, height: int) -> tuple[int, int, int, int]:
        """The pixels a draw may touch, (x0, y0, x1, y1): the viewport, inside the scissor rectangle
        when the scissor test is on, inside the target."""
        x, y, w, h = self.viewport
        x0, y0, x1, y1 = max(x, 0), max(y, 0), min(x + w, width), min(y + h, height)
        if self.scissor is not None:
            sx, sy, sw, sh = self.scissor
            x0, y0, x1, y1 = max(x0, sx), max(y0, sy), min(x1, sx + sw), min(y1, sy + sh)
        return x0, y0, max(x1, x0), max(y1, y0)

    @property
    def stencil_test(self) -> StencilState | None:
        """The stencil state when the stencil test runs, else None."""
        return self.stencil if self.stencil is not None and self.stencil.enabled else None




def clamped_point_size(state: DeviceState, size: float) -> float:
    """``size`` clamped to [POINTSIZE_MIN, min(POINTSIZE_MAX, MaxPointSize)], the minimum winning."""
    # D3D9: S = max(Pmin, min(Pmax, S)), Pmax the smaller of D3DRS_POINTSIZE_MAX and MaxPointSize
    # ("Point Sprites" page; oracle scene points, dumps min_4 and max_6)
    largest = min(state.rs_float(D3DRS_POINTSIZE_MAX), MAX_POINT_SIZE)
    return float(max(state.rs_float(D3DRS_POINTSIZE_MIN), min(largest, size)))


class TextureSource(Protocol):
    """What a backend reads of a bound texture (d3d9emu.textures implements it).

    ``kind`` is a ffp.stages.TextureKind value; ``rgba(face, level)`` gives the level's texels as
    (height, width, 4) uint8 R, G, B, A ((depth, height, width, 4) for a volume texture, ``depth`` slices
    at level 0; 1 for the others) (int8 for signed formats, float32 values for the formats mixing
    signed and unsigned channels), with what D3D9 reads for channels the format lacks filled in;
    ``version`` moves whenever any texel changes, ``level_version(face, level)`` when that level's do.
    ``lod`` is SetLOD's most detailed level.
    """

    kind: int
    width: int
    height: int
    depth: int
    level_count: int
    face_count: int
    version: int
    lod: int

    def level_version(self, face: int, level: int) -> int: ...

    def rgba(self, face: int, level: int) -> np.ndarray: ...


@dataclass(frozen=True)
class SamplerState:
    """The D3DSAMP_* values of one sampler that filtering and addressing read (not shader code)."""

    address_u: int = 1
    address_v: int = 1
    address_w: int = 1
    border_color: int = 0  # D3DCOLOR
    mag_filter: int = 1
    min_filter: int = 1
    mip_filter: int = 0
    mip_lod_bias: float = 0.0
    max_mip_level: int = 0
    max_anisotropy: int = 1
    srgb: bool = False

    @staticmethod
    def from_states(states: dict[int, int]) -> SamplerState:
        return SamplerState(
            address_u=states[D3DSAMP_ADDRESSU],
            address_v=states[D3DSAMP_ADDRESSV],
            address_w=states[D3DSAMP_ADDRESSW],
            border_color=states[D3DSAMP_BORDERCOLOR],
            mag_filter=states[D3DSAMP_MAGFILTER],
            min_filter=states[D3DSAMP_MINFILTER],
            mip_filter=states[D3DSAMP_MIPFILTER],
            mip_lod_bias=dword_to_float(states[D3DSAMP_MIPMAPLODBIAS]),
            max_mip_level=states[D3DSAMP_MAXMIPLEVEL],
            max_anisotropy=states[D3DSAMP_MAXANISOTROPY],
            srgb=bool(states[D3DSAMP_SRGBTEXTURE]),
        )


@dataclass(frozen=True)
class StreamInput:
    """A vertex stream other than 0 that a declared layout reads: its bytes from vertex 0 of the draw (as
    ``DrawCall.vertices`` for stream 0), its stride (at least the bytes of a vertex the elements reach),
    and the vertex buffer they come from (None: a copy)."""

    stream: int
    vertices: np.ndarray
    stride: int
    source: object | None = None
    source_offset: int = 0
    source_version: int = 0


@dataclass
class DrawCall:
    """One Draw* call, fully resolved.

    ``vertices`` holds stream 0's bytes from vertex 0 of the draw (the stream offset and the start or base
    vertex already applied); ``indices`` the indices to draw, relative to it, or None. ``layout.elements``
    say where each component lies; those on other streams read ``streams``.
    """

    key: ShaderKey
    # PendingConstants while the call waits in a device's command queue; a backend is handed FFConstants
    constants: FFConstants | PendingConstants
    raster: RasterState
    primitive_type: int
    primitive_count: int
    layout: VertexLayout
    stride: int
    vertices: np.ndarray
    vertex_count: int
    indices: np.ndarray | None
    source: object | None = None  # the vertex buffer drawn from (for caching uploads), None for *UP
    source_offset: int = 0  # byte offset of ``vertices`` inside ``source``
    source_version: int = 0
    index_source: object | None = None  # the index buffer drawn from, None for *UP
    index_start: int = 0  # position of ``indices[0]`` inside ``index_source``
    # per entry of key.stages: the texture it samples and its sampler (None where it samples none)
    textures: tuple[TextureSource | None, ...] = ()
    samplers: tuple[SamplerState | None, ...] = ()
    streams: tuple[StreamInput, ...] = ()  # the streams besides 0 that the layout reads


class RenderTarget(Protocol):
    width: int
    height: int


class Backend(Protocol):
    """A renderer of draw calls into render targets."""

    description: str

    def create_target(self, width: int, height: int) -> RenderTarget: ...

    def clear(
        self,
        target: RenderTarget,
        rects: list[tuple[int, int, int, int]],
        color: int | None,
        z: float | None,
        stencil: int | None = None,
        srgb: bool = False,
    ) -> None:
        """Clears ``rects`` (x1, y1, x2, y2) of the buffers whose value is not None; ``srgb``: the colour
        is encoded to sRGB (SRGBWRITEENABLE)."""

    def draw(self, target: RenderTarget, call: DrawCall) -> None: ...

    def count_samples(self, target: RenderTarget, on: bool) -> None:
        """Starts or stops counting the samples of draws to ``target`` that pass depth and stencil."""

    def samples_passed(self, target: RenderTarget) -> int:
        """The samples counted on ``target`` so far (occlusion queries read differences of it)."""

    def read_color(self, target: RenderTarget) -> np.ndarray: ...

    def cache_info(self) -> dict[str, int]: ...

    def release_target(self, target: RenderTarget) -> None:
        """Frees what the backend holds for a released device's target."""


_TOPOLOGIES = {
    D3DPRIMITIVETYPE.D3DPT_POINTLIST: (1, 0, "points"),
    D3DPRIMITIVETYPE.D3DPT_LINELIST: (2, 0, "lines"),
    D3DPRIMITIVETYPE.D3DPT_LINESTRIP: (1, 1, "line_strip"),
    D3DPRIMITIVETYPE.D3DPT_TRIANGLELIST: (3, 0, "triangles"),
    D3DPRIMITIVETYPE.D3DPT_TRIANGLESTRIP: (1, 2, "triangle_strip"),
    D3DPRIMITIVETYPE.D3DPT_TRIANGLEFAN: (1, 2, "triangle_fan"),
}
"""D3DPRIMITIVETYPE -> (vertices per primitive, extra vertices, topology)."""


def vertex_indices(primitive_type: int, primitive_count: int) -> tuple[int, str]:
    """(vertices needed, topology) for a D3DPRIMITIVETYPE and a primitive count."""
    topology = _TOPOLOGIES.get(primitive_type)
    if topology is not None:
        per_primitive, extra, name = topology
        return per_primitive * primitive_count + extra, name
    raise ValueError(f"unknown D3DPRIMITIVETYPE {primitive_type}")
