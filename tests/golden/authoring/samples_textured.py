"""Golden scenes of the textured samples: the SDK's Tutorial 5 in both SHOW_HOW_TO_USE_TCI branches
(samples/tut05_textures.py) and the lecture's cube textured (samples/lecture_textured.py).

Each scene makes the calls the sample makes, with the sample's own data: Tutorial 5 loads the sample's
stand-in banana.bmp (committed as tests/golden/textures/tut05_banana.bmp, which tests/test_samples.py
checks is the file the sample writes) with D3DXCreateTextureFromFile; the crate's texels are the sample's
FillTexture, level by level. The vertex buffers are drawn from memory (DrawPrimitiveUP,
DrawIndexedPrimitiveUP) with the vertices the samples lock into theirs.
"""

from __future__ import annotations

import importlib.util
import math
from pathlib import Path
from types import ModuleType

import numpy as np

import d3d9emu.d3dutil as d3d
from d3d9emu.constants import (
    D3DCULL_NONE,
    D3DFMT_A8R8G8B8,
    D3DFMT_INDEX16,
    D3DPOOL_MANAGED,
    D3DPT_TRIANGLELIST,
    D3DPT_TRIANGLESTRIP,
    D3DRS_CULLMODE,
    D3DRS_LIGHTING,
    D3DRS_NORMALIZENORMALS,
    D3DRS_SPECULARENABLE,
    D3DRS_ZENABLE,
    D3DSAMP_MAGFILTER,
    D3DSAMP_MINFILTER,
    D3DSAMP_MIPFILTER,
    D3DTA_DIFFUSE,
    D3DTA_TEXTURE,
    D3DTEXF_LINEAR,
    D3DTEXF_POINT,
    D3DTOP_DISABLE,
    D3DTOP_MODULATE,
    D3DTS_PROJECTION,
    D3DTS_TEXTURE0,
    D3DTS_VIEW,
    D3DTS_WORLD,
    D3DTSS_ALPHAOP,
    D3DTSS_COLORARG1,
    D3DTSS_COLORARG2,
    D3DTSS_COLOROP,
    D3DTSS_TCI_CAMERASPACEPOSITION,
    D3DTSS_TEXCOORDINDEX,
    D3DTSS_TEXTURETRANSFORMFLAGS,
    D3DTTFF_COUNT2,
    D3DZB_TRUE,
    FALSE,
    TRUE,
)
from d3d9emu.d3dx.math import (
    D3DX_PI,
    D3DXMATRIX,
    D3DXVECTOR3,
    D3DXMatrixLookAtLH,
    D3DXMatrixPerspectiveFovLH,
    D3DXMatrixRotationX,
    D3DXMatrixRotationY,
)
from d3d9emu.scene import ScriptDevice, script_d3dx

from .common import clear
from .registry import scene

SAMPLES = Path(__file__).resolve().parents[3] / "samples"
TUT05_TEXTURE = "textures\\tut05_banana.bmp"  # relative to tests/golden, where the scenes are played
TUT05_TIMES = (0, 1000, 2500, 6000)


def load_sample(name: str) -> ModuleType:
    """A fresh copy of samples/NAME.py (its globals are the sample's state)."""
    spec = importlib.util.spec_from_file_location(f"golden_sample_{name}", SAMPLES / f"{name}.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def tut05_vertices(tci: bool) -> np.ndarray:
    """The cylinder InitGeometry locks into its vertex buffer, in the branch's CUSTOMVERTEX."""
    sample = load_sample("tut05_textures")
    sample.preprocess(tci)
    vertices = np.zeros(100, dtype=sample.CUSTOMVERTEX)
    for i in range(50):
        theta = (2 * D3DX_PI * i) / (50 - 1)
        for k, (y, color, tv) in enumerate(((-1.0, 0xFFFFFFFF, 1.0), (1.0, 0xFF808080, 0.0))):
            vertices[2 * i + k]["position"] = (math.sin(theta), y, math.cos(theta))
            vertices[2 * i + k]["color"] = color
            if not tci:
                vertices[2 * i + k]["tu"] = i / (50 - 1)
                vertices[2 * i + k]["tv"] = tv
    return vertices


def _tut05_setup(dev: ScriptDevice) -> None:
    """InitD3D's states and InitGeometry's texture."""
    dev.SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE)
    dev.SetRenderState(D3DRS_LIGHTING, FALSE)
    dev.SetRenderState(D3DRS_ZENABLE, D3DZB_TRUE)
    dev.SetTexture(0, script_d3dx.D3DXCreateTextureFromFile(dev, TUT05_TEXTURE))


def _tut05_frame(dev: ScriptDevice, t: float, tci: bool, vertices: np.ndarray) -> None:
    """Render() at timeGetTime() == t."""
    clear(dev, 0xFF0000FF)
    dev.SetTransform(D3DTS_WORLD, D3DXMatrixRotationX(t / 1000.0))
    dev.SetTransform(D3DTS_VIEW, D3DXMatrixLookAtLH(D3DXVECTOR3(0, 3, -5), D3DXVECTOR3(0, 0, 0),
                                                    D3DXVECTOR3(0, 1, 0)))  # fmt: skip
    dev.SetTransform(D3DTS_PROJECTION, D3DXMatrixPerspectiveFovLH(D3DX_PI / 4, 1.0, 1.0, 100.0))
    dev.SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_MODULATE)
    dev.SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TEXTURE)
    dev.SetTextureStageState(0, D3DTSS_COLORARG2, D3DTA_DIFFUSE)
    dev.SetTextureStageState(0, D3DTSS_ALPHAOP, D3DTOP_DISABLE)
    if tci:
        mat = D3DXMATRIX()
        mat._11, mat._22, mat._33, mat._44 = 0.25, -0.25, 1.0, 1.0
        mat._41, mat._42 = 0.5, 0.5
        dev.SetTransform(D3DTS_TEXTURE0, mat)
        dev.SetTextureStageState(0, D3DTSS_TEXTURETRANSFORMFLAGS, D3DTTFF_COUNT2)
        dev.SetTextureStageState(0, D3DTSS_TEXCOORDINDEX, D3DTSS_TCI_CAMERASPACEPOSITION)
    fvf = load_sample("tut05_textures")
    fvf.preprocess(tci)
    dev.SetFVF(fvf.D3DFVF_CUSTOMVERTEX)
    dev.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2 * 50 - 2, vertices, vertices.dtype.itemsize)


def _tut05_frames(dev: ScriptDevice, tci: bool, times: tuple[int, ...], prefix: str = "") -> None:
    vertices = tut05_vertices(tci)
    for t in times:
        _tut05_frame(dev, t, tci, vertices)
        dev.dump(f"{prefix}t{t:04d}")


@scene(160, 160)
def tut05(dev: ScriptDevice) -> None:
    """The SDK's Tutorial 5 "Textures", coordinates in the vertices, at t = 0, 1000, 2500, 6000 ms."""
    _tut05_setup(dev)
    _tut05_frames(dev, False, TUT05_TIMES)


@scene(160, 160)
def tut05_tci(dev: ScriptDevice) -> None:
    """Tutorial 5 with SHOW_HOW_TO_USE_TCI: camera-space positions through the texture matrix, COUNT2."""
    _tut05_setup(dev)
    _tut05_frames(dev, True, TUT05_TIMES)


@scene(300, 300)
def tut05_300(dev: ScriptDevice) -> None:
    """Tutorial 5 at the SDK's window size, 300 x 300, t = 0, in both branches."""
    _tut05_setup(dev)
    _tut05_frames(dev, False, (0,))
    _tut05_frames(dev, True, (0,), prefix="tci_")


@scene(160, 120)
def lecture_textured(dev: ScriptDevice) -> None:
    """The lecture's cube textured, as samples/lecture_textured.py draws it, at t = 0 and 800 ms."""
    sample = load_sample("lecture_textured")
    texture = dev.CreateTexture(sample.TEXTURE_SIZE, sample.TEXTURE_SIZE, 0, 0, D3DFMT_A8R8G8B8,
                                D3DPOOL_MANAGED, None)  # fmt: skip
    sample.FillTexture(texture)
    dev.SetTexture(0, texture)
    dev.SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_MODULATE)
    dev.SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TEXTURE)
    dev.SetTextureStageState(0, D3DTSS_COLORARG2, D3DTA_DIFFUSE)
    dev.SetSamplerState(0, D3DSAMP_MAGFILTER, D3DTEXF_LINEAR)
    dev.SetSamplerState(0, D3DSAMP_MINFILTER, D3DTEXF_LINEAR)
    dev.SetSamplerState(0, D3DSAMP_MIPFILTER, D3DTEXF_POINT)
    lights = (d3d.InitDirectionalLight(D3DXVECTOR3(*sample.YELLOW_DIRECTION), d3d.YELLOW),
              d3d.InitPointLight(D3DXVECTOR3(*sample.WHITE_POSITION), d3d.WHITE))  # fmt: skip
    for index, light in enumerate(lights):
        dev.SetLight(index, light)
        dev.LightEnable(index, TRUE)
    dev.SetRenderState(D3DRS_NORMALIZENORMALS, TRUE)
    dev.SetRenderState(D3DRS_SPECULARENABLE, TRUE)
    dev.SetTransform(D3DTS_VIEW, D3DXMatrixLookAtLH(D3DXVECTOR3(*sample.EYE), D3DXVECTOR3(0, 0, 0),
                                                    D3DXVECTOR3(0, 1, 0)))  # fmt: skip
    dev.SetTransform(D3DTS_PROJECTION, D3DXMatrixPerspectiveFovLH(D3DX_PI * 0.25, 160 / 120, 1.0, 1000.0))
    dev.SetMaterial(sample.CrateMtrl)
    dev.SetFVF(sample.FVF)
    vertices, indices = sample.CUBE_VERTICES, sample.CUBE_INDICES
    for label, t in (("t0000", 0.0), ("t0800", 800.0)):
        dev.SetTransform(D3DTS_WORLD, D3DXMatrixRotationY(t * sample.SPIN_RADIANS_PER_MS))
        clear(dev, 0xFF000000)
        dev.DrawIndexedPrimitiveUP(D3DPT_TRIANGLELIST, 0, len(vertices), len(indices) // 3, indices,
                                   D3DFMT_INDEX16, vertices, vertices.dtype.itemsize)  # fmt: skip
        dev.dump(label)
