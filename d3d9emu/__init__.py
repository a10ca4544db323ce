"""d3d9emu: the Direct3D 9 fixed-function pipeline in Python, rendered on headless OpenGL.

``from d3d9emu import *`` brings the D3D9 names: constants, macros, structs, D3DX maths and shapes,
Direct3DCreate9 and D3DError, the SDK's pointer typedefs (LPDIRECT3DDEVICE9, ...), and what an SDK program
has from windows.h (d3d9emu.win32: windows, the message loop, timeGetTime, VK_* codes, ZeroMemory, memcpy,
sizeof).
"""

from . import constants as _constants
from .animation import animate
from .constants import *  # noqa: F403
from .d3dx import *  # noqa: F403
from .d3dx import ID3DXMesh
from .d3dx import __all__ as _d3dx_all
from .device import Direct3DCreate9, EmulatorWarning, IDirect3D9, IDirect3DDevice9
from .errors import D3DError, ShaderCompileError
from .resources import IDirect3DIndexBuffer9, IDirect3DSurface9, IDirect3DVertexBuffer9
from .structs import *  # noqa: F403
from .structs import __all__ as _structs_all
from .textures import IDirect3DBaseTexture9, IDirect3DCubeTexture9, IDirect3DTexture9
from .win32 import *  # noqa: F403
from .win32 import __all__ as _win32_all

# d3d9.h and d3dx9mesh.h: the interfaces' pointer typedefs. A Python variable holds the object, so each is
# the class: `g_pd3dDevice: LPDIRECT3DDEVICE9 | None = None` for `LPDIRECT3DDEVICE9 g_pd3dDevice = NULL;`.
LPDIRECT3D9 = PDIRECT3D9 = IDirect3D9
LPDIRECT3DDEVICE9 = PDIRECT3DDEVICE9 = IDirect3DDevice9
LPDIRECT3DVERTEXBUFFER9 = PDIRECT3DVERTEXBUFFER9 = IDirect3DVertexBuffer9
LPDIRECT3DINDEXBUFFER9 = PDIRECT3DINDEXBUFFER9 = IDirect3DIndexBuffer9
LPDIRECT3DSURFACE9 = PDIRECT3DSURFACE9 = IDirect3DSurface9
LPDIRECT3DBASETEXTURE9 = PDIRECT3DBASETEXTURE9 = IDirect3DBaseTexture9
LPDIRECT3DTEXTURE9 = PDIRECT3DTEXTURE9 = IDirect3DTexture9
LPDIRECT3DCUBETEXTURE9 = PDIRECT3DCUBETEXTURE9 = IDirect3DCubeTexture9
LPD3DXMESH = ID3DXMesh
_POINTER_TYPEDEFS = [
    "LPDIRECT3D9", "PDIRECT3D9", "LPDIRECT3DDEVICE9", "PDIRECT3DDEVICE9", "LPDIRECT3DVERTEXBUFFER9",
    "PDIRECT3DVERTEXBUFFER9", "LPDIRECT3DINDEXBUFFER9", "PDIRECT3DINDEXBUFFER9", "LPDIRECT3DSURFACE9",
    "PDIRECT3DSURFACE9", "LPDIRECT3DBASETEXTURE9", "PDIRECT3DBASETEXTURE9", "LPDIRECT3DTEXTURE9",
    "PDIRECT3DTEXTURE9", "LPDIRECT3DCUBETEXTURE9", "PDIRECT3DCUBETEXTURE9", "LPD3DXMESH",
]  # fmt: skip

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
    "IDirect3DBaseTexture9",
    "IDirect3DTexture9",
    "IDirect3DCubeTexture9",
    "D3DError",
    "ShaderCompileError",
    "EmulatorWarning",
    *_structs_all,
    *_POINTER_TYPEDEFS,
    *_win32_all,
]
