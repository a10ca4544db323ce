"""D3DX: maths, meshes (shapes, D3DXCreateMesh*, .x files), D3DXSaveSurfaceToFile and texture files."""

from .font import D3DXCreateFont, D3DXCreateFontIndirect, ID3DXFont
from .geometry import *  # noqa: F403
from .geometry import __all__ as _geometry_all
from .math import *  # noqa: F403
from .math import __all__ as _math_all
from .mesh import (
    D3DXComputeNormals,
    D3DXCreateBox,
    D3DXCreateCylinder,
    D3DXCreateMesh,
    D3DXCreateMeshFVF,
    D3DXCreateSphere,
    D3DXCreateTeapot,
    D3DXCreateTorus,
    D3DXDeclaratorFromFVF,
    D3DXFVFFromDeclarator,
    D3DXLoadMeshFromX,
    D3DXLoadMeshFromXInMemory,
    D3DXSaveMeshToX,
    D3DXSaveSurfaceToFile,
    ID3DXMesh,
)
from .sprite import D3DXCreateSprite, ID3DXSprite
from .texture import (
    D3DXCreateCubeTextureFromFile,
    D3DXCreateCubeTextureFromFileEx,
    D3DXCreateCubeTextureFromFileInMemory,
    D3DXCreateCubeTextureFromFileInMemoryEx,
    D3DXCreateTextureFromFile,
    D3DXCreateTextureFromFileEx,
    D3DXCreateTextureFromFileInMemory,
    D3DXCreateTextureFromFileInMemoryEx,
    D3DXFilterTexture,
    D3DXGetImageInfoFromFile,
    D3DXGetImageInfoFromFileInMemory,
    D3DXSaveTextureToFile,
)

__all__ = [
    *_math_all,
    *_geometry_all,
    "D3DXCreateBox",
    "D3DXCreateCylinder",
    "D3DXCreateSphere",
    "D3DXCreateTeapot",
    "D3DXCreateTorus",
    "D3DXDeclaratorFromFVF",
    "D3DXFVFFromDeclarator",
    "D3DXSaveSurfaceToFile",
    "ID3DXMesh",
    "D3DXComputeNormals",
    "D3DXCreateMesh",
    "D3DXCreateMeshFVF",
    "D3DXLoadMeshFromX",
    "D3DXLoadMeshFromXInMemory",
    "D3DXSaveMeshToX",
    "D3DXCreateCubeTextureFromFile",
    "D3DXCreateCubeTextureFromFileEx",
    "D3DXCreateCubeTextureFromFileInMemory",
    "D3DXCreateCubeTextureFromFileInMemoryEx",
    "D3DXCreateTextureFromFile",
    "D3DXCreateTextureFromFileEx",
    "D3DXCreateTextureFromFileInMemory",
    "D3DXCreateTextureFromFileInMemoryEx",
    "D3DXFilterTexture",
    "D3DXGetImageInfoFromFile",
    "D3DXGetImageInfoFromFileInMemory",
    "D3DXSaveTextureToFile",
    "D3DXCreateSprite",
    "ID3DXSprite",
    "D3DXCreateFont",
    "D3DXCreateFontIndirect",
    "ID3DXFont",
]
