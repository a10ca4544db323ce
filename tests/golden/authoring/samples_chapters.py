"""Golden scenes of the chapter-style samples: the stencil mirror (samples/stencil_mirror.py) and the
point-sprite fountain (samples/point_sprites.py).

Each scene makes the calls the sample's Display makes, with the sample's own data: its room vertices,
materials, light and camera, its TeapotWorld / ReflectedWorld matrices, its particles at each frame's time
(ParticleVertices) and its blob texture (FillBlob, through LockRect). The vertex buffers are drawn from
memory (DrawPrimitiveUP) with the vertices the samples lock into theirs.

The teapot is d3d9emu's D3DXCreateTeapot mesh, its vertices and indices drawn with DrawIndexedPrimitiveUP
(D3DFVF_XYZ | D3DFVF_NORMAL, as DrawSubset(0) draws them): the oracle's D3DX (Wine's) makes a box for
D3DXCreateTeapot (shared/oracle's README), so these scenes judge the stencil, reflection, culling, lighting
and blending of the mirror against real D3D9, not D3DX's teapot (d3d9emu.d3dx.shapes says what of it is
unverified).

The oracle's player has a D24S8 depth-stencil buffer, as d3d::InitD3D asks for. The point scene keeps
clear of what Wine's d3d9 does unlike Windows (tests/golden/authoring/vertexops.py): its points are
untransformed XYZ points without D3DFVF_PSIZE, and it sets D3DRS_POINTSIZE_MAX itself.
"""

from __future__ import annotations

import importlib.util
from pathlib import Path
from types import ModuleType

import numpy as np

import d3d9emu.constants as d3d9
import d3d9emu.d3dutil as d3d
from d3d9emu.d3dx.math import (
    D3DX_PI,
    D3DXVECTOR3,
    D3DXMatrixLookAtLH,
    D3DXMatrixPerspectiveFovLH,
)
from d3d9emu.d3dx.shapes import teapot_geometry
from d3d9emu.scene import ScriptDevice

from .registry import scene

SAMPLES = Path(__file__).resolve().parents[3] / "samples"
MIRROR_TIMES = (0, 1000, 2500)
SPRITE_TIMES = (0, 700, 1500)


def load_sample(name: str) -> ModuleType:
    """A fresh copy of samples/NAME.py (its globals are the sample's state)."""
    spec = importlib.util.spec_from_file_location(f"golden_chapter_{name}", SAMPLES / f"{name}.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _camera(dev: ScriptDevice, eye: tuple[float, ...], target: tuple[float, ...]) -> None:
    """Setup's view and projection (the aspect ratio of the back buffer, near 1, far 100)."""
    view = D3DXMatrixLookAtLH(D3DXVECTOR3(*eye), D3DXVECTOR3(*target), D3DXVECTOR3(0, 1, 0))
    dev.SetTransform(d3d9.D3DTS_VIEW, view)
    aspect = dev.script.width / dev.script.height
    dev.SetTransform(d3d9.D3DTS_PROJECTION, D3DXMatrixPerspectiveFovLH(D3DX_PI * 0.25, aspect, 1.0, 100.0))


def _draw_part(dev: ScriptDevice, sample: ModuleType, name: str) -> None:
    """DrawPrimitive(D3DPT_TRIANGLELIST, first, triangles) of one part of the room's vertex buffer."""
    first, triangles = sample.PARTS[name]
    vertices = sample.SCENE_VERTICES[first:first + 3 * triangles]
    dev.SetFVF(sample.FVF)
    dev.DrawPrimitiveUP(d3d9.D3DPT_TRIANGLELIST, triangles, vertices, vertices.dtype.itemsize)


class _Teapot:
    """The sample's teapot mesh for a scene: DrawSubset(0) as DrawIndexedPrimitiveUP of its triangles."""

    def __init__(self, dev: ScriptDevice) -> None:
        self.dev = dev
        vertices, indices = teapot_geometry()
        self.vertices = np.ascontiguousarray(vertices, dtype=np.float32)
        self.indices = np.ascontiguousarray(indices, dtype=np.uint16).reshape(-1)

    def DrawSubset(self, AttribId: int) -> None:
        """HRESULT DrawSubset(DWORD AttribId): the teapot has one subset, 0."""
        assert AttribId == 0
        self.dev.SetFVF(d3d9.D3DFVF_XYZ | d3d9.D3DFVF_NORMAL)
        count, triangles = len(self.vertices), len(self.indices) // 3
        self.dev.DrawIndexedPrimitiveUP(d3d9.D3DPT_TRIANGLELIST, 0, count, triangles, self.indices,
                                        d3d9.D3DFMT_INDEX16, self.vertices, 24)  # fmt: skip


def _mirror_frames(dev: ScriptDevice, times: tuple[int, ...]) -> None:
    sample = load_sample("stencil_mirror")
    rs = dev.SetRenderState
    # Setup
    teapot = _Teapot(dev)
    dev.SetLight(0, d3d.InitDirectionalLight(D3DXVECTOR3(*sample.LIGHT_DIRECTION), d3d.WHITE))
    dev.LightEnable(0, d3d9.TRUE)
    rs(d3d9.D3DRS_NORMALIZENORMALS, d3d9.TRUE)
    _camera(dev, sample.EYE, sample.TARGET)
    identity = np.eye(4)
    for t in times:
        angle = t / 1000.0 * sample.SPIN_RADIANS_PER_S
        all_three = d3d9.D3DCLEAR_TARGET | d3d9.D3DCLEAR_ZBUFFER | d3d9.D3DCLEAR_STENCIL
        dev.Clear(0, None, all_three, sample.CLEAR_COLOR, 1.0, 0)
        # RenderScene
        dev.SetTransform(d3d9.D3DTS_WORLD, identity)
        for name, material in (("floor", sample.FloorMtrl), ("wall", sample.WallMtrl),
                               ("mirror", sample.MirrorMtrl)):  # fmt: skip
            dev.SetMaterial(material)
            _draw_part(dev, sample, name)
        dev.SetTransform(d3d9.D3DTS_WORLD, sample.TeapotWorld(angle))
        dev.SetMaterial(sample.TeapotMtrl)
        teapot.DrawSubset(0)
        # RenderMirror: pass 1, the mirror into the stencil only
        rs(d3d9.D3DRS_STENCILENABLE, d3d9.TRUE)
        rs(d3d9.D3DRS_STENCILFUNC, d3d9.D3DCMP_ALWAYS)
        rs(d3d9.D3DRS_STENCILREF, 0x1)
        rs(d3d9.D3DRS_STENCILMASK, 0xFFFFFFFF)
        rs(d3d9.D3DRS_STENCILWRITEMASK, 0xFFFFFFFF)
        rs(d3d9.D3DRS_STENCILZFAIL, d3d9.D3DSTENCILOP_KEEP)
        rs(d3d9.D3DRS_STENCILFAIL, d3d9.D3DSTENCILOP_KEEP)
        rs(d3d9.D3DRS_STENCILPASS, d3d9.D3DSTENCILOP_REPLACE)
        rs(d3d9.D3DRS_COLORWRITEENABLE, 0)
        rs(d3d9.D3DRS_ZWRITEENABLE, d3d9.FALSE)
        dev.SetTransform(d3d9.D3DTS_WORLD, identity)
        _draw_part(dev, sample, "mirror")
        # pass 2: the reflection where the stencil is 1
        rs(d3d9.D3DRS_ZWRITEENABLE, d3d9.TRUE)
        rs(d3d9.D3DRS_COLORWRITEENABLE, sample.COLORWRITE_ALL)
        rs(d3d9.D3DRS_STENCILFUNC, d3d9.D3DCMP_EQUAL)
        rs(d3d9.D3DRS_STENCILPASS, d3d9.D3DSTENCILOP_KEEP)
        dev.Clear(0, None, d3d9.D3DCLEAR_ZBUFFER, 0, 1.0, 0)
        rs(d3d9.D3DRS_ALPHABLENDENABLE, d3d9.TRUE)
        rs(d3d9.D3DRS_SRCBLEND, d3d9.D3DBLEND_DESTCOLOR)
        rs(d3d9.D3DRS_DESTBLEND, d3d9.D3DBLEND_ZERO)
        rs(d3d9.D3DRS_CULLMODE, d3d9.D3DCULL_CW)
        dev.SetTransform(d3d9.D3DTS_WORLD, sample.ReflectedWorld(angle))
        dev.SetMaterial(sample.TeapotMtrl)
        teapot.DrawSubset(0)
        rs(d3d9.D3DRS_ALPHABLENDENABLE, d3d9.FALSE)
        rs(d3d9.D3DRS_STENCILENABLE, d3d9.FALSE)
        rs(d3d9.D3DRS_CULLMODE, d3d9.D3DCULL_CCW)
        dev.dump(f"t{t:04d}")


@scene(160, 120)
def stencil_mirror(dev: ScriptDevice) -> None:
    """The stencil mirror: a lit teapot and its reflection, kept to the mirror by the stencil buffer and
    blended with it (DESTCOLOR, ZERO), at t = 0, 1000, 2500 ms."""
    _mirror_frames(dev, MIRROR_TIMES)


@scene(320, 240)
def stencil_mirror_320(dev: ScriptDevice) -> None:
    """The stencil mirror at the sample's window size, 320 x 240, t = 1500 ms."""
    _mirror_frames(dev, (1500,))


# RenderParticles' stage 0: texture x vertex colour, for the colour and for the alpha
STAGE0 = (
    (d3d9.D3DTSS_COLOROP, d3d9.D3DTOP_MODULATE),
    (d3d9.D3DTSS_COLORARG1, d3d9.D3DTA_TEXTURE),
    (d3d9.D3DTSS_COLORARG2, d3d9.D3DTA_DIFFUSE),
    (d3d9.D3DTSS_ALPHAOP, d3d9.D3DTOP_MODULATE),
    (d3d9.D3DTSS_ALPHAARG1, d3d9.D3DTA_TEXTURE),
    (d3d9.D3DTSS_ALPHAARG2, d3d9.D3DTA_DIFFUSE),
)


def _sprite_frames(dev: ScriptDevice, times: tuple[int, ...]) -> None:
    sample = load_sample("point_sprites")
    rs = dev.SetRenderState
    # Setup
    texture = dev.CreateTexture(sample.BlobSize, sample.BlobSize, 1, 0, d3d9.D3DFMT_A8R8G8B8,
                                d3d9.D3DPOOL_MANAGED, None)  # fmt: skip
    sample.FillBlob(texture)
    rs(d3d9.D3DRS_LIGHTING, d3d9.FALSE)
    dev.SetSamplerState(0, d3d9.D3DSAMP_MAGFILTER, d3d9.D3DTEXF_LINEAR)
    dev.SetSamplerState(0, d3d9.D3DSAMP_MINFILTER, d3d9.D3DTEXF_LINEAR)
    _camera(dev, sample.EYE, sample.TARGET)
    floor = sample.FloorVertices()
    for t in times:
        particles = sample.ParticleVertices(t / 1000.0)
        dev.Clear(0, None, d3d9.D3DCLEAR_TARGET | d3d9.D3DCLEAR_ZBUFFER, sample.CLEAR_COLOR, 1.0, 0)
        dev.SetTransform(d3d9.D3DTS_WORLD, np.eye(4))
        dev.SetTexture(0, None)
        dev.SetFVF(sample.FVF)
        dev.DrawPrimitiveUP(d3d9.D3DPT_TRIANGLELIST, 2, floor, floor.dtype.itemsize)
        # RenderParticles
        rs(d3d9.D3DRS_POINTSPRITEENABLE, d3d9.TRUE)
        rs(d3d9.D3DRS_POINTSCALEENABLE, d3d9.TRUE)
        rs(d3d9.D3DRS_POINTSIZE, d3d9.F2DW(sample.PointSize))
        rs(d3d9.D3DRS_POINTSIZE_MIN, d3d9.F2DW(sample.PointSizeMin))
        rs(d3d9.D3DRS_POINTSIZE_MAX, d3d9.F2DW(sample.PointSizeMax))
        rs(d3d9.D3DRS_POINTSCALE_A, d3d9.F2DW(sample.PointScaleA))
        rs(d3d9.D3DRS_POINTSCALE_B, d3d9.F2DW(sample.PointScaleB))
        rs(d3d9.D3DRS_POINTSCALE_C, d3d9.F2DW(sample.PointScaleC))
        rs(d3d9.D3DRS_ZWRITEENABLE, d3d9.FALSE)
        rs(d3d9.D3DRS_ALPHABLENDENABLE, d3d9.TRUE)
        rs(d3d9.D3DRS_SRCBLEND, d3d9.D3DBLEND_SRCALPHA)
        rs(d3d9.D3DRS_DESTBLEND, d3d9.D3DBLEND_ONE)
        dev.SetTexture(0, texture)
        for stage_state in STAGE0:
            dev.SetTextureStageState(0, *stage_state)
        dev.SetFVF(sample.FVF)
        dev.DrawPrimitiveUP(d3d9.D3DPT_POINTLIST, len(particles), particles, particles.dtype.itemsize)
        rs(d3d9.D3DRS_POINTSPRITEENABLE, d3d9.FALSE)
        rs(d3d9.D3DRS_POINTSCALEENABLE, d3d9.FALSE)
        rs(d3d9.D3DRS_ZWRITEENABLE, d3d9.TRUE)
        rs(d3d9.D3DRS_ALPHABLENDENABLE, d3d9.FALSE)
        dev.dump(f"t{t:04d}")


@scene(160, 120)
def point_sprites_fountain(dev: ScriptDevice) -> None:
    """The point-sprite fountain: 300 scaled, textured, additively blended point sprites over a floor, at
    t = 0, 700, 1500 ms."""
    _sprite_frames(dev, SPRITE_TIMES)


@scene(320, 240)
def point_sprites_fountain_320(dev: ScriptDevice) -> None:
    """The fountain at the sample's window size, 320 x 240, t = 1000 ms."""
    _sprite_frames(dev, (1000,))
