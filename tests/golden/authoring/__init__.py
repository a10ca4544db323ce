"""The golden scenes, authored against the device API.

Each scene is a function that makes IDirect3DDevice9 calls (and D3DX shape calls) on a recording device,
``d3d9emu.scene.ScriptDevice``, which writes them as the scene script that real D3D9 and d3d9emu both
play. By topic: ``lights``, ``materials`` (specular, material sources, normals), ``raster`` (shading,
culling, fill modes, pixel centres, blending, depth), ``fog``, ``programs`` (transforms, D3DX shapes,
the SDK tutorial, the lecture's exercise), ``validation`` (HRESULTs) and ``catalogue`` (the stability
catalogue's cases).
"""

from . import (
    catalogue,
    fog,
    lights,
    materials,
    pixel_ops,
    programs,
    raster,
    samples_chapters,
    samples_sdk,
    samples_textured,
    textures,
    validation,
    vertexops,
)
from .registry import SCENES, Scene, scene

__all__ = ["SCENES", "Scene", "catalogue", "fog", "lights", "materials", "pixel_ops", "programs",
           "raster", "samples_chapters", "samples_sdk", "samples_textured", "scene", "textures", "validation",
           "vertexops"]
