"""Golden scenes of whole programs: transforms under a camera, the D3DX shapes, the SDK's Tutorial 4
and the lecture's exercise (samples/lecture_exercise.py)."""

from __future__ import annotations

import importlib
import math
import sys
from pathlib import Path
from types import ModuleType

import numpy as np

import d3d9emu.d3dutil as d3d
from d3d9emu.constants import (
    D3DCULL_NONE,
    D3DFVF_NORMAL,
    D3DFVF_XYZ,
    D3DLIGHT_DIRECTIONAL,
    D3DLIGHT_POINT,
    D3DPT_TRIANGLESTRIP,
    D3DRS_AMBIENT,
    D3DRS_CULLMODE,
    D3DRS_LIGHTING,
    D3DRS_NORMALIZENORMALS,
    D3DRS_SHADEMODE,
    D3DRS_SPECULARENABLE,
    D3DRS_ZENABLE,
    D3DSHADE_FLAT,
    D3DTS_PROJECTION,
    D3DTS_VIEW,
    D3DTS_WORLD,
    D3DZB_TRUE,
    TRUE,
)
from d3d9emu.d3dx.math import (
    D3DX_PI,
    D3DXVECTOR3,
    D3DXMatrixLookAtLH,
    D3DXMatrixMultiply,
    D3DXMatrixPerspectiveFovLH,
    D3DXMatrixRotationX,
    D3DXMatrixRotationY,
    D3DXMatrixTranslation,
    D3DXVec3Normalize,
)
from d3d9emu.scene import ScriptDevice
from d3d9emu.scene import script_d3dx as d3dx
from d3d9emu.scene.kit import make_light, make_material, xyz_tuple

from .common import BLACK, WHITE, clear, draw_grid, perspective
from .registry import scene

SAMPLES = Path(__file__).resolve().parents[3] / "samples"


@scene(96, 96)
def transforms(dev: ScriptDevice) -> None:
    """World * View * Projection composed with row vectors: a translated, rotated grid under a camera."""
    perspective(dev, eye=(1.0, 1.5, -3.5), near=0.5, far=20)
    world = D3DXMatrixMultiply(D3DXMatrixRotationY(0.6), D3DXMatrixTranslation(0.2, -0.1, 0.5))
    dev.SetTransform(D3DTS_WORLD, world)
    dev.SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE)
    dev.SetRenderState(D3DRS_SPECULARENABLE, TRUE)
    dev.SetMaterial(make_material((0.7, 0.7, 0.9, 1), (0.2, 0.2, 0.2, 1), WHITE, BLACK, 20))
    dev.SetRenderState(D3DRS_AMBIENT, 0xFF404040)
    dev.SetLight(0, make_light(D3DLIGHT_POINT, diffuse=WHITE, specular=WHITE, position=(0.5, 0.8, -1.0),
                               range_=10, attenuation=(0.5, 0.3, 0.1)))
    dev.LightEnable(0, TRUE)
    clear(dev, 0xFF000000)
    draw_grid(dev, 16, normals="dome")
    dev.dump("lit_grid")


@scene(96, 96)
def d3dx_shapes(dev: ScriptDevice) -> None:
    """D3DXCreateBox / Sphere / Cylinder / Torus, lit with specular, from a perspective camera."""
    perspective(dev, eye=(2.2, 2.6, -3.8), near=1.0, far=20)
    dev.SetRenderState(D3DRS_SPECULARENABLE, TRUE)
    dev.SetRenderState(D3DRS_AMBIENT, 0xFF202020)
    dev.SetMaterial(make_material((0.8, 0.5, 0.2, 1), (0.8, 0.5, 0.2, 1), (0.9, 0.9, 0.9, 1), BLACK, 16))
    dev.SetLight(0, make_light(D3DLIGHT_DIRECTIONAL, diffuse=WHITE, specular=WHITE,
                               ambient=(0.1, 0.1, 0.1, 1), direction=(-0.4, -1.0, 0.7)))
    dev.SetLight(1, make_light(D3DLIGHT_POINT, diffuse=(0.3, 0.4, 0.9, 1), specular=(0.5, 0.5, 0.5, 1),
                               position=(-2.5, 0.5, -1.5), range_=50, attenuation=(1, 0.1, 0)))
    dev.LightEnable(0, TRUE)
    dev.LightEnable(1, TRUE)
    for label, make_mesh, world in (
        ("box", lambda: d3dx.D3DXCreateBox(dev, 1.6, 1.2, 1.4), D3DXMatrixRotationY(0.4)),
        ("sphere", lambda: d3dx.D3DXCreateSphere(dev, 1.1, 24, 16), D3DXMatrixRotationY(0.0)),
        ("cylinder", lambda: d3dx.D3DXCreateCylinder(dev, 0.8, 0.5, 2.0, 20, 4), D3DXMatrixRotationX(1.2)),
        ("torus", lambda: d3dx.D3DXCreateTorus(dev, 0.35, 1.0, 16, 24), D3DXMatrixRotationX(-0.9)),
    ):
        clear(dev, 0xFF102030)
        dev.SetTransform(D3DTS_WORLD, world)
        make_mesh().DrawSubset(0)
        dev.dump(label)
    clear(dev, 0xFF102030)
    dev.SetRenderState(D3DRS_SHADEMODE, D3DSHADE_FLAT)
    d3dx.D3DXCreateSphere(dev, 1.1, 12, 8).DrawSubset(0)
    dev.dump("sphere_flat")


def _tut04_cylinder() -> np.ndarray:
    vertices = np.zeros((100, 6), np.float32)
    for i in range(50):
        theta = np.float32(2 * D3DX_PI * i) / np.float32(50 - 1)
        sin, cos = np.float32(math.sin(theta)), np.float32(math.cos(theta))
        vertices[2 * i] = (sin, -1.0, cos, sin, 0.0, cos)
        vertices[2 * i + 1] = (sin, 1.0, cos, sin, 0.0, cos)
    return vertices


_TUT04_CYLINDER = _tut04_cylinder()
TUT04_TIMES = (0, 1000, 2500, 6000)


def _tut04_setup(dev: ScriptDevice) -> None:
    dev.SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE)
    dev.SetRenderState(D3DRS_ZENABLE, D3DZB_TRUE)
    dev.SetMaterial(make_material((1, 1, 0, 1), (1, 1, 0, 1)))
    view = D3DXMatrixLookAtLH(D3DXVECTOR3(0, 3, -5), D3DXVECTOR3(0, 0, 0), D3DXVECTOR3(0, 1, 0))
    dev.SetTransform(D3DTS_VIEW, view)
    dev.SetTransform(D3DTS_PROJECTION, D3DXMatrixPerspectiveFovLH(D3DX_PI / 4, 1.0, 1.0, 100.0))


def _tut04_frame(dev: ScriptDevice, t: float) -> None:
    """Tutorial 4 "Lights" of the DirectX SDK at time t (ms)."""
    clear(dev, 0xFF0000FF)
    dev.SetTransform(D3DTS_WORLD, D3DXMatrixRotationX(t / 500.0))
    direction = D3DXVec3Normalize(D3DXVECTOR3(math.cos(t / 350.0), 1.0, math.sin(t / 350.0)))
    light = make_light(D3DLIGHT_DIRECTIONAL, diffuse=WHITE, direction=xyz_tuple(direction), range_=1000)
    dev.SetLight(0, light)
    dev.LightEnable(0, TRUE)
    dev.SetRenderState(D3DRS_LIGHTING, TRUE)
    dev.SetRenderState(D3DRS_AMBIENT, 0x00202020)
    dev.SetFVF(D3DFVF_XYZ | D3DFVF_NORMAL)
    dev.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2 * 50 - 2, _TUT04_CYLINDER, 24)


@scene(160, 160)
def tut04(dev: ScriptDevice) -> None:
    """The SDK's Tutorial 4 "Lights" at t = 0, 1000, 2500 and 6000 ms (160 x 160)."""
    _tut04_setup(dev)
    for t in TUT04_TIMES:
        _tut04_frame(dev, t)
        dev.dump(f"t{t:04d}")


@scene(300, 300)
def tut04_300(dev: ScriptDevice) -> None:
    """Tutorial 4 at the SDK's window size, 300 x 300, t = 0."""
    _tut04_setup(dev)
    _tut04_frame(dev, 0)
    dev.dump("t0000")


def _lecture_sample() -> ModuleType:
    sys.path.insert(0, str(SAMPLES))
    try:
        return importlib.import_module("lecture_exercise")
    finally:
        sys.path.remove(str(SAMPLES))


@scene(160, 120)
def lecture_exercise(dev: ScriptDevice) -> None:
    """The lecture's exercise as samples/lecture_exercise.py sets it up: red cube, yellow and white lights."""
    sample = _lecture_sample()
    lights = (d3d.InitDirectionalLight(D3DXVECTOR3(*sample.YELLOW_DIRECTION), d3d.YELLOW),
              d3d.InitPointLight(D3DXVECTOR3(*sample.WHITE_POSITION), d3d.WHITE))
    for index, light in enumerate(lights):
        dev.SetLight(index, light)
        dev.LightEnable(index, TRUE)
    dev.SetRenderState(D3DRS_NORMALIZENORMALS, TRUE)
    dev.SetRenderState(D3DRS_SPECULARENABLE, TRUE)
    dev.SetTransform(D3DTS_VIEW, D3DXMatrixLookAtLH(D3DXVECTOR3(*sample.EYE), D3DXVECTOR3(0, 0, 0),
                                                    D3DXVECTOR3(0, 1, 0)))
    dev.SetTransform(D3DTS_PROJECTION, D3DXMatrixPerspectiveFovLH(D3DX_PI * 0.25, 160 / 120, 1.0, 1000.0))
    box = d3dx.D3DXCreateBox(dev, sample.BOX_SIZE, sample.BOX_SIZE, sample.BOX_SIZE)
    red = (1, 0, 0, 1)
    lecture_red = make_material(red, red, red, (0, 0, 0, 1), 5.0)  # the lecture's `red`
    frames = (("t0000", 0.0, d3d.RED_MTRL), ("t0800", 800.0, None), ("power5", 0.0, lecture_red))
    for label, t, material in frames:
        dev.SetTransform(D3DTS_WORLD, D3DXMatrixRotationY(t * sample.SPIN_RADIANS_PER_MS))
        clear(dev, 0xFF000000)
        if material is not None:
            dev.SetMaterial(material)
        box.DrawSubset(0)
        dev.dump(label)
