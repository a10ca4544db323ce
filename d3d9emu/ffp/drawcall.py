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
    D3DRS_COLORWRITEENABLE,
    D3DRS_CULLMODE,
    D3DRS_DESTBLEND,
    D3DRS_DESTBLENDALPHA,
    D3DRS_FILLMODE,
    D3DRS_POINTSIZE,
    D3DRS_POINTSIZE_MAX,
    D3DRS_POINTSIZE_MIN,
    D3DRS_SEPARATEALPHABLENDENABLE,
    D3DRS_SRCBLEND,
    D3DRS_SRCBLENDALPHA,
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
from .constants import MAX_POINT_SIZE, FFConstants
from .key import ShaderKey

MIN_DEPTH_SPAN = 0.001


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

    @staticmethod
    def from_state(state: DeviceState) -> RasterState:
        rs = state.render_states
        vp = state.viewport
        separate = bool(rs[D3DRS_SEPARATEALPHABLENDENABLE])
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
        )




def clamped_point_size(state: DeviceState, size: float) -> float:
    """``size`` clamped to [POINTSIZE_MIN, min(POINTSIZE_MAX, MaxPointSize)], the minimum winning."""
    # D3D9: S = max(Pmin, min(Pmax, S)), Pmax the smaller of D3DRS_POINTSIZE_MAX and MaxPointSize
    # ("Point Sprites" page; oracle scene points, dumps min_4 and max_6)
    largest = min(state.rs_float(D3DRS_POINTSIZE_MAX), MAX_POINT_SIZE)
    return float(max(state.rs_float(D3DRS_POINTSIZE_MIN), min(largest, size)))


class TextureSource(Protocol):
    """What a backend reads of a bound texture (d3d9emu.textures implements it).

    ``kind`` is a ffp.stages.TextureKind value; ``rgba(face, level)`` gives the level's texels as
    (height, width, 4) uint8 R, G, B, A (int8 for signed formats, float32 values for the formats mixing
    signed and unsigned channels), with what D3D9 reads for channels the format lacks filled in;
    ``version`` moves whenever any texel changes, ``level_version(face, level)`` when that level's do.
    ``lod`` is SetLOD's most detailed level.
    """

    kind: int
    width: int
    height: int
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


@dataclass
class DrawCall:
    """One Draw* call, fully resolved.

    ``vertices`` holds the vertex stream's bytes from vertex 0 of the draw (the stream offset and the
    start or base vertex already applied); ``indices`` the indices to draw, relative to it, or None.
    """

    key: ShaderKey
    constants: FFConstants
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
    ) -> None: ...

    def draw(self, target: RenderTarget, call: DrawCall) -> None: ...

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
