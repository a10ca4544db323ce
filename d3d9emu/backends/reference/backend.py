"""The reference backend: the D3D9 fixed-function pipeline evaluated in float64 numpy.

It shares with the GL backend only the draw call (shader key, prepared constants, raster state,
vertex bytes); the equations, clipping and rasterisation are its own, so a disagreement between the
two backends exposes a bug in one of them.

A draw takes these steps, a chunk of primitives at a time: ``primitives.primitive_chunks`` (the vertex
stage, primitive assembly, flat shading), ``rasterise.rasterise`` (clipping, viewport, culling, fill
mode, coverage, interpolation), ``pixel.shade`` and ``pixel.alpha_passes`` (the pixel stage),
``output.merge`` (depth, blending, masks), each batch of fragments merged as it comes. ``memory`` refuses
a target or a draw larger than the memory available, with D3DError(E_OUTOFMEMORY).

Rules followed here and not spelled out elsewhere:

- Lines (line lists and strips, and WIREFRAME edges) follow the diamond-exit rule exactly on
  endpoints snapped to 1/256 pixel (``raster.line_fragments``): a segment draws its first pixel and
  not its last, as Wine does (it ignores LASTPIXEL). llvmpipe, under the oracle, differs on a few
  pixels: it leaves out the first pixel of y-major lines running up that start exactly on a pixel
  centre, and breaks some exact minor-axis ties the other way.
- POINT fill draws each vertex of every triangle kept by culling as a one-pixel point.
- Flat shading gives all vertices of a primitive the colours of its first vertex before clipping;
  the fog factor stays interpolated.
"""

from __future__ import annotations

import numpy as np

from ...color import d3dcolor_to_floats
from ...constants import D3DPRIMITIVETYPE, D3DPT_POINTLIST
from ...ffp.drawcall import DrawCall, RasterState
from .cascade import StageInputs
from .memory import allocating, reserve
from .output import (
    ReferenceColorBuffer,
    ReferenceDepthStencil,
    ReferenceTarget,
    linear_to_srgb,
    merge,
    quantize_depth,
    to_unorm8,
)
from .pixel import alpha_passes, quad_columns, shade, used_columns, viewport_depth
from .primitives import (
    ATTRIBUTES,
    CLIP_COLUMNS,
    VertexExtras,
    draws_nothing,
    primitive_chunks,
    texture_columns,
)
from .raster import CHUNK, Scissor
from .rasterise import Fragments, rasterise
from .texture import Levels


def shaded(
    call: DrawCall, fragments: Fragments, first_id: int, width: int, levels: Levels | None = None
) -> tuple[np.ndarray, ...] | None:
    """Shaded, alpha-tested fragments of ``call`` on a target ``width`` pixels wide: (flat pixel index,
    quantised depth, RGBA, primitive id, counter-clockwise), or None where none remain. ``levels``
    caches the texture levels the draw reads."""
    if fragments.x.size == 0:
        return None
    depth = viewport_depth(call.raster, fragments.z)
    stages = None
    if call.key.stages:
        stages = StageInputs(call.textures, call.samplers, fragments.quad, levels or Levels())
    color = shade(call.key, call.constants, fragments.attributes, depth, fragments.w, stages)
    depth = quantize_depth(biased(call.raster, fragments, depth))
    px, py, ids = fragments.x, fragments.y, first_id + fragments.primitive
    back = fragments.back if fragments.back is not None else np.zeros(px.size, dtype=bool)
    if call.key.alpha_test:
        keep = alpha_passes(call.constants, color)
        px, py, depth, color, ids, back = px[keep], py[keep], depth[keep], color[keep], ids[keep], back[keep]
    return py * width + px, depth, color, ids, back


def biased(raster: RasterState, fragments: Fragments, depth: np.ndarray) -> np.ndarray:
    """The depth of filled triangles' fragments with DEPTHBIAS and SLOPESCALEDEPTHBIAS added."""
    # D3D9: the bias is DEPTHBIAS + SLOPESCALEDEPTHBIAS * max(|dz/dx|, |dz/dy|), added to the window
    # depth of filled triangles (Direct3D 9 "Depth Bias"); lines, points and WIREFRAME or POINT fill
    # are not biased here (GL offsets only filled polygons, GL_POLYGON_OFFSET_FILL).
    if fragments.slope is None:
        return depth
    span = raster.depth_range[1] - raster.depth_range[0]
    return depth + (raster.depth_bias + raster.slope_scale_depth_bias * fragments.slope * span)


class ReferenceBackend:
    """Renders draw calls in float64 numpy, following the D3D9 rules directly."""

    description = "reference: numpy float64"
    # each draw runs at its call: batching saves nothing here, and a draw beyond the memory available
    # must fail at its own call (E_OUTOFMEMORY)
    defers_commands = False

    def __init__(self) -> None:
        self._next_primitive = 0
        # the target of each (colour buffer, depth-stencil buffer) pair, by their ids (the target holds both)
        self._targets: dict[tuple[int, int], ReferenceTarget] = {}

    @property
    def next_primitive_id(self) -> int:
        """The id the next primitive drawn will write into a target's ``primitive`` array."""
        return self._next_primitive

    def create_target(self, width: int, height: int) -> ReferenceTarget:
        what = (f"a {width}x{height} reference render target (RGBA8, float64 depth, int64 primitive ids, "
                "8-bit stencil)")
        nbytes = width * height * ReferenceTarget.BYTES_PER_PIXEL
        reserve(nbytes, what)
        with allocating(what, nbytes):
            return ReferenceTarget.create(width, height)

    def create_color_buffer(self, width: int, height: int) -> ReferenceColorBuffer:
        what = f"a {width}x{height} reference colour buffer (RGBA8, int64 primitive ids)"
        nbytes = width * height * ReferenceColorBuffer.BYTES_PER_PIXEL
        reserve(nbytes, what)
        with allocating(what, nbytes):
            return ReferenceColorBuffer.create(width, height)

    def texture_color_buffer(self, texture: object, face: int, level: int, width: int,
                             height: int) -> ReferenceColorBuffer:
        """The colour buffer of a render-target texture level: a buffer of its own, which the texture
        reads its texels back from after a draw (``read_color``)."""
        return self.create_color_buffer(width, height)

    def create_depth_stencil(self, width: int, height: int) -> ReferenceDepthStencil:
        what = f"a {width}x{height} reference depth-stencil buffer (float64 depth, 8-bit stencil)"
        nbytes = width * height * ReferenceDepthStencil.BYTES_PER_PIXEL
        reserve(nbytes, what)
        with allocating(what, nbytes):
            return ReferenceDepthStencil.create(width, height)

    def target(
        self, color: ReferenceColorBuffer, depth_stencil: ReferenceDepthStencil | None
    ) -> ReferenceTarget:
        """The target drawing into ``color`` with ``depth_stencil`` (None: none), made once per pair (its
        occlusion count lives on while the pair is bound again)."""
        key = (id(color), id(depth_stencil))
        target = self._targets.get(key)
        if target is None:
            target = self._targets[key] = ReferenceTarget.of(color, depth_stencil)
        return target

    def write_color(self, buffer: ReferenceColorBuffer, x: int, y: int, rgba: np.ndarray) -> None:
        """Writes (h, w, 4) uint8 RGBA pixels at (x, y) of ``buffer``."""
        height, width = rgba.shape[:2]
        buffer.color[y : y + height, x : x + width] = rgba
        buffer.primitive[y : y + height, x : x + width] = -1

    def release_buffer(self, buffer: object) -> None:
        for key, target in list(self._targets.items()):
            if buffer is target.color_buffer or buffer is target.depth_stencil:
                del self._targets[key]

    def clear(
        self,
        target: ReferenceTarget,
        rects: list[tuple[int, int, int, int]],
        color: int | None,
        z: float | None,
        stencil: int | None = None,
        srgb: bool = False,
    ) -> None:
        rgba = None
        if color is not None:
            floats = d3dcolor_to_floats(color)
            if srgb:
                # D3D9: a colour clear is encoded to sRGB while SRGBWRITEENABLE is on (oracle scene
                # scissor_srgb; Wine's visual.c clear_test: 0x7f clears to 0xbb)
                floats = np.concatenate([linear_to_srgb(floats[:3]), floats[3:]])
            rgba = to_unorm8(floats)
        for x1, y1, x2, y2 in rects:
            x1, y1 = max(x1, 0), max(y1, 0)
            x2, y2 = min(x2, target.width), min(y2, target.height)
            if x2 <= x1 or y2 <= y1:
                continue
            if rgba is not None:
                target.color[y1:y2, x1:x2] = rgba
                target.primitive[y1:y2, x1:x2] = -1
            if z is not None:
                target.depth[y1:y2, x1:x2] = quantize_depth(np.float64(z))
            if stencil is not None:
                target.stencil[y1:y2, x1:x2] = stencil & 0xFF

    def count_samples(self, target: ReferenceTarget, on: bool) -> None:
        """The reference counts always (a sum per merged layer)."""

    def samples_passed(self, target: ReferenceTarget) -> int:
        return target.samples_passed

    def read_color(self, target: ReferenceTarget | ReferenceColorBuffer) -> np.ndarray:
        return target.color.copy()

    def read_bgra_into(self, target: ReferenceTarget | ReferenceColorBuffer, out: np.ndarray) -> None:
        """The target's pixels as B, G, R, A bytes into ``out`` (no copy of the whole target on the way)."""
        bgra = out.reshape(target.height, target.width, 4)
        for channel, source in enumerate((2, 1, 0, 3)):
            bgra[:, :, channel] = target.color[:, :, source]

    def cache_info(self) -> dict[str, int]:
        return {"programs": 0, "hits": 0, "misses": 0, "compilations": 0}

    def release_target(self, target: ReferenceTarget) -> None:
        pass

    def draw(self, target: ReferenceTarget, call: DrawCall) -> None:
        """Draws ``call`` PRIMITIVES_PER_CHUNK primitives at a time, merging each batch of fragments as it
        comes: memory stays bounded, and the result is the one-by-one result (merge keeps draw order)."""
        if draws_nothing(call):
            return
        what = f"a reference draw of {call.primitive_count} primitives"
        nbytes = draw_bytes(call, target)
        reserve(nbytes, what)
        first_id = self._next_primitive
        self._next_primitive += call.primitive_count
        scissor = Scissor(*call.raster.draw_box(target.width, target.height))
        if scissor.x1 <= scissor.x0 or scissor.y1 <= scissor.y0:
            return  # a viewport 0 wide or high: no pixel to draw (and no division by its size)
        columns = used_columns(call.key)
        quad = quad_columns(call.key)
        levels = Levels()
        extras = VertexExtras.of(call.key, call.primitive_type == D3DPT_POINTLIST)
        with allocating(what, nbytes):
            for first, rows in primitive_chunks(call, PRIMITIVES_PER_CHUNK):
                batches = rasterise(rows, call.raster, scissor, columns, quad_columns=quad, extras=extras)
                for fragments in batches:
                    batch = shaded(call, fragments, first_id + first, target.width, levels)
                    if batch is not None:
                        merge(target, call.raster, *batch)
            if call.raster.last_pixel and call.primitive_type in LINES:
                self._last_pixels(target, call, scissor, columns, first_id, levels)

    def _last_pixels(self, target: ReferenceTarget, call: DrawCall, scissor: Scissor, columns: np.ndarray,
                     first_id: int, levels: Levels) -> None:
        """D3DRS_LASTPIXEL TRUE: after the lines, each line-list segment's end vertex (a line strip's last
        vertex) as a one-pixel point, as the GL backend draws it."""
        # D3D9: LASTPIXEL TRUE (the default) draws a line's last pixel, which the diamond-exit rule leaves
        # out (D3DRENDERSTATETYPE reference page; Windows draws it, Wine never does: the oracle's README).
        strip = call.primitive_type == D3DPRIMITIVETYPE.D3DPT_LINESTRIP
        for first, rows in primitive_chunks(call, PRIMITIVES_PER_CHUNK):
            ends = rows[:, 1:2]
            ids = np.arange(rows.shape[0])
            if strip:
                keep = first + ids == call.primitive_count - 1
                ends, ids = ends[keep], ids[keep]
            if ends.shape[0] == 0:
                continue
            for fragments in rasterise(ends, call.raster, scissor, columns):
                fragments.primitive = ids[fragments.primitive]
                batch = shaded(call, fragments, first_id + first, target.width, levels)
                if batch is not None:
                    merge(target, call.raster, *batch)


LINES = (D3DPRIMITIVETYPE.D3DPT_LINELIST, D3DPRIMITIVETYPE.D3DPT_LINESTRIP)


# Primitives through the vertex stage, clipping and rasterisation at a time (with CHUNK candidate pixels per
# batch of fragments, this bounds a draw's memory).
PRIMITIVES_PER_CHUNK = 1 << 14
# Peak bytes per primitive of a chunk (its rows, clipping's polygons, the vertex stage) and per candidate
# pixel of a batch (coverage, interpolated attributes, shading, merging), from above: measured with
# tracemalloc, about 3.5 KB a small unlit triangle and 1.1 KB a candidate pixel lit per pixel.
BYTES_PER_PRIMITIVE = 8 * (CLIP_COLUMNS + ATTRIBUTES) * 3 * 12
BYTES_PER_FRAGMENT = 8 * ATTRIBUTES * 8
# A textured draw adds per texture column what a fixed column costs, four times over (its values at the
# quad's pixels), and per sampling stage the texels fetched and filtered: 8 fetches of 4 float64 with
# their temporaries, from above.
BYTES_PER_TEXTURE_COLUMN = 8 * 8 * 4
BYTES_PER_SAMPLING_STAGE = 8 * 4 * 8 * 6


def draw_bytes(call: DrawCall, target: ReferenceTarget) -> int:
    """The memory ``draw`` takes at most for ``call`` on ``target`` (an estimate from above); the texel
    arrays of the textures it samples are the textures' own and not counted."""
    primitives = min(call.primitive_count, PRIMITIVES_PER_CHUNK)
    fragments = min(CHUNK, target.width * target.height * max(primitives, 1))
    columns = texture_columns(call.key)
    per_primitive = BYTES_PER_PRIMITIVE + 8 * columns * 3 * 12
    per_fragment = BYTES_PER_FRAGMENT + columns * BYTES_PER_TEXTURE_COLUMN
    per_fragment += (columns // 4) * BYTES_PER_SAMPLING_STAGE
    return primitives * per_primitive + fragments * per_fragment
