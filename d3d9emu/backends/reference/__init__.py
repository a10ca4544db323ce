"""The float64 numpy reference backend: an independent evaluation of the D3D9 fixed-function pipeline."""

from .backend import ReferenceBackend
from .output import ReferenceTarget
from .vertex import light_vertices, process_vertices

__all__ = ["ReferenceBackend", "ReferenceTarget", "light_vertices", "process_vertices"]
