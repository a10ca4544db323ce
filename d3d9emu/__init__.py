"""d3d9emu: the Direct3D 9 fixed-function pipeline in Python, rendered on headless OpenGL.

``from d3d9emu import *`` brings the D3D9 names: constants, macros, structs, D3DX maths and shapes,
Direct3DCreate9 and D3DError.
"""

from . import constants as _constants
from .animation import animate
from .constants import *  # noqa: F403
from .d3dx import *  # noqa: F403
from .d3dx import __all__ as _d3dx_all
from .device import Direct3DCreate9, EmulatorWarning, IDirect3D9, IDirect3DDevice9
from .errors import D3DError, ShaderCompileError
from .resources import IDirect3DIndexBuffer9, IDirect3DSurface9, IDirect3DVertexBuffer9
from .structs import *  # noqa: F403
from .structs import __all__ as _structs_all

__version__ = "0.1.0"

__all__ = [
    *_constants.__all__,
    *_d3dx_all,
    "animate",
    "Direct3DCreate9",
    "IDirect3D9",
    "IDirect3DDevice9",
    "IDirect3DVertexBuffer9",
    "IDirect3DIndexBuffer9",
    "IDirect3DSurface9",
    "D3DError",
    "ShaderCompileError",
    "EmulatorWarning",
    *_structs_all,
]
