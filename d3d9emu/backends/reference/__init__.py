"""The float64 numpy reference backend: an independent evaluation of the D3D9 fixed-function pipeline.

Its steps, in the order a draw takes them: ``vertex`` (decoding, transforms, lighting, vertex fog),
``primitives`` (assembly into points, lines and triangles), ``rasterise`` (with ``clip`` and the
coverage rules of ``raster``), ``pixel`` (per-pixel lighting, fog, alpha test) and ``output`` (depth
test, blending, write masks); ``backend`` composes them.
"""

from .backend import ReferenceBackend
from .output import ReferenceTarget, to_unorm8
from .pixel import fog_factor, shade, unfogged_color, used_columns, viewport_depth
from .primitives import (
    ATTRIBUTES,
    CLIP_COLUMNS,
    COLOR0,
    COLOR1,
    FOG,
    NORMAL,
    VERTEX_DIFFUSE,
    VERTEX_SPECULAR,
    VIEW_POSITION,
    Primitives,
    assemble,
)
from .raster import Scissor
from .rasterise import Fragments, rasterise
from .vertex import LightingBreakdown, LightShare, light_vertices, process_vertices

__all__ = [
    "ATTRIBUTES",
    "CLIP_COLUMNS",
    "COLOR0",
    "COLOR1",
    "FOG",
    "NORMAL",
    "VERTEX_DIFFUSE",
    "VERTEX_SPECULAR",
    "VIEW_POSITION",
    "Fragments",
    "LightShare",
    "LightingBreakdown",
    "Primitives",
    "ReferenceBackend",
    "ReferenceTarget",
    "Scissor",
    "assemble",
    "fog_factor",
    "light_vertices",
    "process_vertices",
    "rasterise",
    "shade",
    "to_unorm8",
    "unfogged_color",
    "used_columns",
    "viewport_depth",
]
