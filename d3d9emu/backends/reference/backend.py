"""The reference backend: the D3D9 fixed-function pipeline evaluated in float64 numpy.

It shares with the GL backend only the draw call (shader key, prepared constants, raster state,
vertex bytes); the equations, clipping and rasterisation are its own, so a disagreement between the
two backends exposes a bug in one of them.

A draw takes these steps: ``primitives.assemble`` (the vertex stage, primitive assembly, flat
shading), ``rasterise.rasterise`` (clipping, viewport, culling, fill mode, coverage, interpolation),
``pixel.shade`` and ``pixel.alpha_passes`` (the pixel stage), ``output.merge`` (depth, blending, masks).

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
from ...ffp.drawcall import DrawCall
from .output import Batch, ReferenceTarget, merge, quantize_depth, to_unorm8
from .pixel import alpha_passes, shade, used_columns, viewport_depth
from .primitives import assemble
from .raster import Scissor
from .rasterise import Fragments, rasterise


def shaded(call: DrawCall, fragments: Fragments, first_id: int, width: int) -> Batch | None:
    """Shaded, alpha-tested fragments of ``call`` on a target ``width`` pixels wide: (flat pixel index,
    quantised depth, RGBA, primitive id), or None where none remain."""
    if fragments.x.size == 0:
        return None
    depth = viewport_depth(call.raster, fragments.z)
    color = shade(call.key, call.constants, fragments.attributes, depth, fragments.w)
    depth = quantize_depth(depth)
    px, py, ids = fragments.x, fragments.y, first_id + fragments.primitive
    if call.key.alpha_test:
        keep = alpha_passes(call.constants, color)
        px, py, depth, color, ids = px[keep], py[keep], depth[keep], color[keep], ids[keep]
    return py * width + px, depth, color, ids


class ReferenceBackend:
    """Renders draw calls in float64 numpy, following the D3D9 rules directly."""

    description = "reference: numpy float64"

    def __init__(self) -> None:
        self._next_primitive = 0

    @property
    def next_primitive_id(self) -> int:
        """The id the next primitive drawn will write into a target's ``primitive`` array."""
        return self._next_primitive

    def create_target(self, width: int, height: int) -> ReferenceTarget:
        return ReferenceTarget.create(width, height)

    def clear(
        self,
        target: ReferenceTarget,
        rects: list[tuple[int, int, int, int]],
        color: int | None,
        z: float | None,
    ) -> None:
        rgba = None if color is None else to_unorm8(d3dcolor_to_floats(color))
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

    def read_color(self, target: ReferenceTarget) -> np.ndarray:
        return target.color.copy()

    def cache_info(self) -> dict[str, int]:
        return {"programs": 0, "hits": 0, "misses": 0, "compilations": 0}

    def release_target(self, target: ReferenceTarget) -> None:
        pass

    def draw(self, target: ReferenceTarget, call: DrawCall) -> None:
        primitives = assemble(call)
        if primitives is None:
            return
        first_id = self._next_primitive
        self._next_primitive += primitives.indices.shape[0]
        scissor = Scissor.of(call.raster.viewport, target.width, target.height)
        fragments = rasterise(primitives.vertices, call.raster, scissor, used_columns(call.key))
        batches = [shaded(call, batch, first_id, target.width) for batch in fragments]
        kept = [batch for batch in batches if batch is not None]
        if kept:
            merge(target, call.raster, *(np.concatenate([batch[i] for batch in kept]) for i in range(4)))
