"""``python -m d3d9emu.lab.report``: error against run time, for the GL backend and for shading methods.

Table 1 (implementation error): fixed scenes rendered by the GL backend and by the float64 reference
backend; per scene the GL image's error against the reference's and each backend's time per frame.
Table 2 (shading method error): a sphere and a torus lit by each light type with specular, at
tessellations from coarse to fine, shaded flat, Gouraud and per pixel on both backends, each image
compared with the exact evaluation of the same D3D9 lighting on the analytic surface (one ray per
pixel through the same camera, analytic normals, float64).

Errors are in units of 1/255 over the RGB channels of the pixels drawn (covered by both images, for
table 2). Times are medians over repeated frames: Clear, draws, EndScene and the read-back
(GetRenderTargetData into system memory). ``--quick`` runs small sizes with few repeats.
Writes report.md, table1.csv, table2.csv, slopes.csv, report.json and accuracy.png to ``--out``.
"""

from __future__ import annotations

import argparse
import csv
import io
import itertools
import json
import math
import statistics
import sys
import time
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from .. import d3dutil as d3d
from ..backends.reference.vertex import light_vertices, safe_normalize_rows
from ..constants import (
    D3DCLEAR_TARGET,
    D3DCLEAR_ZBUFFER,
    D3DCULL_NONE,
    D3DFMT_A8R8G8B8,
    D3DFOG_EXP2,
    D3DFOG_LINEAR,
    D3DFVF_NORMAL,
    D3DFVF_XYZ,
    D3DLIGHT_DIRECTIONAL,
    D3DLIGHT_POINT,
    D3DLIGHT_SPOT,
    D3DPOOL_SYSTEMMEM,
    D3DPT_TRIANGLESTRIP,
    D3DRS_AMBIENT,
    D3DRS_CULLMODE,
    D3DRS_FOGCOLOR,
    D3DRS_FOGDENSITY,
    D3DRS_FOGENABLE,
    D3DRS_FOGEND,
    D3DRS_FOGSTART,
    D3DRS_FOGTABLEMODE,
    D3DRS_FOGVERTEXMODE,
    D3DRS_LIGHTING,
    D3DRS_LOCALVIEWER,
    D3DRS_NORMALIZENORMALS,
    D3DRS_SHADEMODE,
    D3DRS_SPECULARENABLE,
    D3DRS_ZENABLE,
    D3DSHADE_FLAT,
    D3DSHADE_GOURAUD,
    D3DTS_PROJECTION,
    D3DTS_VIEW,
    D3DTS_WORLD,
    F2DW,
)
from ..d3dx import (
    D3DX_PI,
    D3DXVECTOR3,
    D3DXCreateBox,
    D3DXCreateSphere,
    D3DXCreateTorus,
    D3DXMatrixLookAtLH,
    D3DXMatrixPerspectiveFovLH,
    D3DXMatrixRotationX,
    D3DXMatrixRotationY,
    D3DXMatrixTranslation,
    D3DXVec3Normalize,
)
from ..headless import headless_device
from ..progress import progress
from ..scene.kit import make_light, make_material
from ..structs import D3DLIGHT9, D3DMATERIAL9
from .common import format_number, machine
from .stability import main as stability_main
from .texture_filters import FILTERS, run_table3, table3_lines

BACKENDS = ("gl", "reference")
METHODS = ("flat", "gouraud", "per-pixel")
CLEAR_ALPHA0 = 0x00000000  # alpha 0: a drawn pixel (material alpha 1) is told from the background by alpha


# --- devices and frames -------------------------------------------------------------------------


def make_device(width: int, height: int, backend: str) -> Any:
    """A windowed A8R8G8B8 device with a D24S8 depth buffer on ``backend`` ("gl" or "reference")."""
    return headless_device(width, height, backend, back_buffer_format=D3DFMT_A8R8G8B8)


class Frames:
    """Renders frames of one device and reads each back the way a D3D9 program does."""

    def __init__(self, device: Any) -> None:
        self.device = device
        self.target = target = device.GetRenderTarget(0)
        self.system = device.CreateOffscreenPlainSurface(target.width, target.height, D3DFMT_A8R8G8B8,
                                                         D3DPOOL_SYSTEMMEM, None)

    def render(self, draw: Callable[[Any], None], clear: int = CLEAR_ALPHA0) -> np.ndarray:
        dev = self.device
        dev.Clear(0, None, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, clear, 1.0, 0)
        dev.BeginScene()
        draw(dev)
        dev.EndScene()
        dev.GetRenderTargetData(self.target, self.system)
        return self.system.to_array()

    def timed(self, draw: Callable[[Any], None], repeats: int, clear: int = CLEAR_ALPHA0,
              warmup: int = 1) -> tuple[float, np.ndarray]:
        """(median ms per frame, the last image); the warm-up frames (shader compilation) are not timed."""
        image = None
        for _ in range(warmup):
            image = self.render(draw, clear)
        times = []
        for _ in range(max(repeats, 1)):
            start = time.perf_counter()
            image = self.render(draw, clear)
            times.append(time.perf_counter() - start)
        assert image is not None
        return 1000.0 * statistics.median(times), image


def _material(diffuse: Sequence[float], specular: Sequence[float] = (0, 0, 0), power: float = 0.0,
              ambient: Sequence[float] | None = None) -> D3DMATERIAL9:
    """An opaque material: rgb colours, alpha 1; the ambient colour is the diffuse one unless given."""
    return make_material(diffuse=(*diffuse, 1.0), ambient=(*(diffuse if ambient is None else ambient), 1.0),
                         specular=(*specular, 1.0), power=power)


def _light(kind: int, diffuse: Sequence[float] = (1, 1, 1), specular: Sequence[float] = (0, 0, 0),
           position: Sequence[float] = (0, 0, 0), direction: Sequence[float] = (0, 0, 1),
           attenuation: Sequence[float] = (1, 0, 0), range_: float = 100.0, theta: float = 0.0,
           phi: float = 0.0, falloff: float = 1.0) -> D3DLIGHT9:
    """A light of rgb colours (alpha 0) reaching 100 units with constant attenuation unless told."""
    return make_light(kind, (*diffuse, 0.0), (*specular, 0.0), position=position, direction=direction,
                      range_=range_, falloff=falloff, attenuation=attenuation, theta=theta, phi=phi)


def _camera(dev: Any, eye: Sequence[float], aspect: float, far: float = 50.0) -> None:
    dev.SetTransform(D3DTS_VIEW, D3DXMatrixLookAtLH(D3DXVECTOR3(*eye), D3DXVECTOR3(0, 0, 0),
                                                    D3DXVECTOR3(0, 1, 0)))
    dev.SetTransform(D3DTS_PROJECTION, D3DXMatrixPerspectiveFovLH(D3DX_PI / 4, aspect, 1.0, far))


def _set_lights(dev: Any, lights: Iterable[D3DLIGHT9]) -> None:
    for i, light in enumerate(lights):
        dev.SetLight(i, light)
        dev.LightEnable(i, 1)


# --- table 1: GL against the reference ------------------------------------------------------------


@dataclass
class Scene1:
    """A table-1 scene: ``setup(device, size)`` sets the state and returns the per-frame draw."""

    name: str
    what: str
    size: tuple[int, int]
    quick_size: tuple[int, int]
    setup: Callable[[Any, bool], Callable[[Any], None]]
    clear: int = CLEAR_ALPHA0


def _tut04(time_ms: float) -> Callable[[Any, bool], Callable[[Any], None]]:
    """The SDK's Tutorial 4 at ``time_ms``: a yellow cylinder under a circling directional light (here
    with the D24S8 depth buffer of every report scene, where the sample asks for D16)."""

    def setup(dev: Any, quick: bool) -> Callable[[Any], None]:
        vertices = np.zeros((100, 6), np.float32)
        theta = 2 * np.float32(D3DX_PI) * np.arange(50, dtype=np.float32) / np.float32(49)
        for k, y in enumerate((-1.0, 1.0)):
            vertices[k::2, 0], vertices[k::2, 1], vertices[k::2, 2] = np.sin(theta), y, np.cos(theta)
            vertices[k::2, 3], vertices[k::2, 5] = np.sin(theta), np.cos(theta)
        dev.SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE)
        dev.SetRenderState(D3DRS_ZENABLE, 1)
        dev.SetRenderState(D3DRS_AMBIENT, 0x00202020)
        dev.SetMaterial(_material((1, 1, 0)))
        light = _light(D3DLIGHT_DIRECTIONAL, range_=1000.0)
        D3DXVec3Normalize(light.Direction, D3DXVECTOR3(math.cos(time_ms / 350), 1.0, math.sin(time_ms / 350)))
        _set_lights(dev, [light])
        dev.SetTransform(D3DTS_WORLD, D3DXMatrixRotationX(time_ms / 500.0))
        dev.SetTransform(D3DTS_VIEW, D3DXMatrixLookAtLH(D3DXVECTOR3(0, 3, -5), D3DXVECTOR3(0, 0, 0),
                                                        D3DXVECTOR3(0, 1, 0)))
        dev.SetTransform(D3DTS_PROJECTION, D3DXMatrixPerspectiveFovLH(D3DX_PI / 4, 1.0, 1.0, 100.0))

        def draw(dev: Any) -> None:
            dev.SetFVF(D3DFVF_XYZ | D3DFVF_NORMAL)
            dev.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 98, vertices, 24)

        return draw

    return setup


def _lecture(time_ms: float) -> Callable[[Any, bool], Callable[[Any], None]]:
    """The lecture's exercise (samples/lecture_exercise.py): a red box, a yellow directional and a
    white point light, specular, normalised normals, turned about y by the time."""

    def setup(dev: Any, quick: bool) -> Callable[[Any], None]:
        box = D3DXCreateBox(dev, 2.0, 2.0, 2.0, None)
        _set_lights(dev, [d3d.InitDirectionalLight(D3DXVECTOR3(1.0, -1.0, 1.0), d3d.YELLOW),
                          d3d.InitPointLight(D3DXVECTOR3(-2.0, 2.5, -3.0), d3d.WHITE)])
        dev.SetRenderState(D3DRS_NORMALIZENORMALS, 1)
        dev.SetRenderState(D3DRS_SPECULARENABLE, 1)
        desc = dev.GetRenderTarget(0)
        dev.SetTransform(D3DTS_VIEW, D3DXMatrixLookAtLH(D3DXVECTOR3(3.0, 3.5, -5.0), D3DXVECTOR3(0, 0, 0),
                                                        D3DXVECTOR3(0, 1, 0)))
        dev.SetTransform(D3DTS_PROJECTION,
                         D3DXMatrixPerspectiveFovLH(D3DX_PI * 0.25, desc.width / desc.height, 1.0, 1000.0))
        dev.SetTransform(D3DTS_WORLD, D3DXMatrixRotationY(time_ms * 0.001))

        def draw(dev: Any) -> None:
            dev.SetMaterial(d3d.RED_MTRL)
            box.DrawSubset(0)

        return draw

    return setup


def _lit_shape(
    lights: Callable[[], list[D3DLIGHT9]],
    shape: str = "sphere",
    specular: bool = False,
    local_viewer: bool = False,
    dense: bool = False,
) -> Callable[[Any, bool], Callable[[Any], None]]:
    def setup(dev: Any, quick: bool) -> Callable[[Any], None]:
        if shape == "sphere":
            mesh = D3DXCreateSphere(dev, 1.0, 32, 16, None)
        elif dense:
            mesh = D3DXCreateTorus(dev, 0.4, 1.0, 48 if quick else 128, 96 if quick else 256, None)
        else:
            mesh = D3DXCreateTorus(dev, 0.4, 1.0, 24, 48, None)
        dev.SetRenderState(D3DRS_AMBIENT, 0x00202020)
        dev.SetRenderState(D3DRS_SPECULARENABLE, int(specular))
        dev.SetRenderState(D3DRS_LOCALVIEWER, int(local_viewer))
        dev.SetMaterial(_material((0.8, 0.6, 0.3), (1.0, 1.0, 1.0) if specular else (0, 0, 0), 30.0))
        _set_lights(dev, lights())
        desc = dev.GetRenderTarget(0)
        _camera(dev, (1.2, 1.6, -3.2) if shape == "sphere" else (0.8, 2.2, -2.6), desc.width / desc.height)
        dev.SetTransform(D3DTS_WORLD, D3DXMatrixRotationX(0.3))

        def draw(dev: Any) -> None:
            mesh.DrawSubset(0)

        return draw

    return setup


def _fog(table: bool) -> Callable[[Any, bool], Callable[[Any], None]]:
    """Five spheres receding from 0 to 12 in depth, fogged: linear vertex fog, or exp2 table fog."""

    def setup(dev: Any, quick: bool) -> Callable[[Any], None]:
        mesh = D3DXCreateSphere(dev, 1.0, 24, 12, None)
        dev.SetRenderState(D3DRS_AMBIENT, 0x00303030)
        dev.SetMaterial(_material((0.9, 0.5, 0.2)))
        _set_lights(dev, [_light(D3DLIGHT_DIRECTIONAL, direction=(0.6, -1.0, 0.8))])
        dev.SetRenderState(D3DRS_FOGENABLE, 1)
        dev.SetRenderState(D3DRS_FOGCOLOR, 0x0080A0C0)
        if table:
            dev.SetRenderState(D3DRS_FOGTABLEMODE, D3DFOG_EXP2)
            dev.SetRenderState(D3DRS_FOGDENSITY, F2DW(0.09))
        else:
            dev.SetRenderState(D3DRS_FOGVERTEXMODE, D3DFOG_LINEAR)
            dev.SetRenderState(D3DRS_FOGSTART, F2DW(4.0))
            dev.SetRenderState(D3DRS_FOGEND, F2DW(18.0))
        desc = dev.GetRenderTarget(0)
        _camera(dev, (-2.5, 2.0, -4.0), desc.width / desc.height)
        worlds = [D3DXMatrixTranslation(1.2 * k - 2.0, 0.0, 3.0 * k) for k in range(5)]

        def draw(dev: Any) -> None:
            for world in worlds:
                dev.SetTransform(D3DTS_WORLD, world)
                mesh.DrawSubset(0)

        return draw

    return setup


def _directional() -> list[D3DLIGHT9]:
    return [_light(D3DLIGHT_DIRECTIONAL, specular=(1, 1, 1), direction=(0.5, -1.0, 0.8))]


def _point() -> list[D3DLIGHT9]:
    return [_light(D3DLIGHT_POINT, specular=(1, 1, 1), position=(-1.5, 1.8, -2.0),
                   attenuation=(0.5, 0.2, 0.05), range_=10.0)]


def _spot() -> list[D3DLIGHT9]:
    position = np.array([-1.0, 2.5, -2.5])
    return [_light(D3DLIGHT_SPOT, specular=(1, 1, 1), position=position, direction=-position,
                   attenuation=(1.0, 0.0, 0.0), range_=20.0, theta=0.35, phi=0.8, falloff=2.0)]


def _two_lights() -> list[D3DLIGHT9]:
    fill = _light(D3DLIGHT_DIRECTIONAL, (0.3, 0.3, 0.5), (0.5, 0.5, 0.5), direction=(-1, -0.5, 1))
    return [*_point(), fill]


def _eight_lights() -> list[D3DLIGHT9]:
    lights = [_light(D3DLIGHT_DIRECTIONAL, c, c, direction=d) for c, d in (
        ((0.4, 0.1, 0.1), (1, -1, 1)), ((0.1, 0.4, 0.1), (-1, -1, 1)), ((0.1, 0.1, 0.4), (0, 1, 1)))]
    lights += [_light(D3DLIGHT_POINT, c, c, position=p, attenuation=(0.6, 0.1, 0.05), range_=6.0)
               for c, p in (((0.5, 0.4, 0.2), (-1.5, 1.5, -1.5)), ((0.2, 0.5, 0.4), (1.5, 1.0, -1.0)),
                            ((0.4, 0.2, 0.5), (0.0, -1.5, -1.5)))]
    spots = (((0.6, 0.6, 0.6), (0.5, 2.5, -2.0), 1.0), ((0.5, 0.3, 0.1), (-2.0, 0.5, -2.0), 3.0))
    lights += [_light(D3DLIGHT_SPOT, c, c, position=p, direction=-np.array(p), attenuation=(1, 0, 0),
                      range_=10.0, theta=0.3, phi=0.7, falloff=f) for c, p, f in spots]
    return lights


def table1_scenes() -> list[Scene1]:
    sq, small = (256, 256), (96, 96)
    scenes = [Scene1(f"tut04_t{t}", f"Tutorial 4 at {t} ms (cylinder, 1 directional)", (300, 300), small,
                     _tut04(float(t)), clear=0x000000FF) for t in (0, 700, 1500)]
    scenes += [Scene1(f"lecture_t{t}", f"the lecture's exercise at {t} ms (box, directional + point, "
                      "specular)", (320, 240), (128, 96), _lecture(float(t))) for t in (0, 800)]
    scenes += [
        Scene1("directional", "sphere 32x16, one directional light", sq, small, _lit_shape(_directional)),
        Scene1("point", "sphere 32x16, one point light (attenuated, Range)", sq, small, _lit_shape(_point)),
        Scene1("spot", "sphere 32x16, one spot light (Falloff 2)", sq, small, _lit_shape(_spot)),
        Scene1("specular", "sphere 32x16, point + directional, specular Power 30, LOCALVIEWER FALSE", sq,
               small, _lit_shape(_two_lights, specular=True)),
        Scene1("specular_local", "the same with LOCALVIEWER TRUE", sq, small,
               _lit_shape(_two_lights, specular=True, local_viewer=True)),
        Scene1("fog_vertex", "five spheres, linear vertex fog 4..18", sq, small, _fog(table=False)),
        Scene1("fog_table", "five spheres, exp2 table fog, density 0.09", sq, small, _fog(table=True)),
        Scene1("lights_8", "torus 24x48, 3 directional + 3 point + 2 spot, specular", sq, small,
               _lit_shape(_eight_lights, shape="torus", specular=True)),
        Scene1("dense_mesh", "torus 128x256 (65,536 triangles; 48x96 in --quick), point + directional, "
               "specular", sq, small, _lit_shape(_two_lights, shape="torus", specular=True, dense=True)),
    ]
    return scenes


def interior_mask(primitive: np.ndarray) -> np.ndarray:
    """Pixels whose 3x3 neighbourhood the same primitive wrote: away from every triangle edge."""
    h, w = primitive.shape
    padded = np.pad(primitive, 1, constant_values=-2)
    same = primitive >= 0
    for dy in range(3):
        for dx in range(3):
            same &= padded[dy : dy + h, dx : dx + w] == primitive
    return same


def compare_images(gl: np.ndarray, reference: np.ndarray, interior: np.ndarray) -> dict[str, float]:
    """GL against the reference over the pixels either drew (alpha 255 in either image)."""
    covered = (gl[:, :, 3] == 255) | (reference[:, :, 3] == 255)
    diff = np.abs(gl[:, :, :3].astype(np.int64) - reference[:, :, :3].astype(np.int64))[covered]
    per_pixel = diff.max(axis=1) if diff.size else np.zeros(0, np.int64)
    rmse = float(np.sqrt(np.mean(diff.astype(np.float64) ** 2))) if diff.size else 0.0
    inner = (np.abs(gl[:, :, :3].astype(np.int64) - reference[:, :, :3].astype(np.int64)).max(axis=2)
             [interior & covered])
    return {
        "pixels": int(covered.sum()),
        "max_abs": float(diff.max()) if diff.size else 0.0,
        "mean_abs": float(diff.mean()) if diff.size else 0.0,
        "rmse": rmse,
        "psnr_db": float(20 * math.log10(255.0 / rmse)) if rmse > 0 else math.inf,
        "within_1": float((per_pixel <= 1).mean()) if per_pixel.size else 1.0,
        "identical": float((per_pixel == 0).mean()) if per_pixel.size else 1.0,
        "interior_pixels": int(inner.size),
        "within_1_interior": float((inner <= 1).mean()) if inner.size else 1.0,
    }


# --- table 2: shading methods against the exact surface -------------------------------------------


@dataclass
class Shape:
    name: str
    levels: list[tuple[int, int]]  # (slices, stacks) of the sphere, (sides, rings) of the torus
    eye: tuple[float, float, float]

    def mesh(self, dev: Any, level: tuple[int, int]) -> Any:
        if self.name == "sphere":
            return D3DXCreateSphere(dev, SPHERE_RADIUS, level[0], level[1], None)
        return D3DXCreateTorus(dev, TORUS_TUBE, TORUS_RING, level[0], level[1], None)


SPHERE_RADIUS, TORUS_TUBE, TORUS_RING = 1.0, 0.35, 0.9
SHAPES_FULL = [
    Shape("sphere", [(6, 3), (12, 6), (24, 12), (48, 24), (96, 48)], (2.0, 1.5, -3.0)),
    Shape("torus", [(6, 12), (12, 24), (24, 48), (48, 96), (96, 192)], (0.0, 2.0, -2.8)),
]
LIGHTS2: dict[str, Callable[[], list[D3DLIGHT9]]] = {"directional": _directional, "point": _point,
                                                      "spot": _spot}


def _setup_shading(dev: Any, shape: Shape, light: str) -> None:
    dev.SetRenderState(D3DRS_AMBIENT, 0x00202020)
    dev.SetRenderState(D3DRS_SPECULARENABLE, 1)
    # Interpolated normals are renormalised per pixel, as Phong shading does.
    dev.SetRenderState(D3DRS_NORMALIZENORMALS, 1)
    dev.SetRenderState(D3DRS_LIGHTING, 1)
    dev.SetMaterial(_material((0.2, 0.5, 0.9), (0.8, 0.8, 0.8), 20.0))
    _set_lights(dev, LIGHTS2[light]())
    desc = dev.GetRenderTarget(0)
    _camera(dev, shape.eye, desc.width / desc.height, far=20.0)
    dev.SetTransform(D3DTS_WORLD, np.eye(4))
    dev.SetFVF(D3DFVF_XYZ | D3DFVF_NORMAL)


def _set_method(dev: Any, method: str) -> None:
    dev.SetRenderState(D3DRS_SHADEMODE, D3DSHADE_FLAT if method == "flat" else D3DSHADE_GOURAUD)
    dev.emu.per_pixel_lighting = method == "per-pixel"


def pixel_rays(projection: np.ndarray, viewport: np.ndarray, width: int, height: int) -> np.ndarray:
    """(H, W, 3) unit view-space directions through the D3D9 pixel centres (integer screen coordinates)."""
    x0, y0, vw, vh = viewport
    i, j = np.meshgrid(np.arange(width, dtype=np.float64), np.arange(height, dtype=np.float64))
    ndc = np.stack([2.0 * (i - x0) / vw - 1.0, 1.0 - 2.0 * (j - y0) / vh, np.full_like(i, 0.5),
                    np.ones_like(i)], axis=-1)
    points = ndc @ np.linalg.inv(projection)
    return safe_normalize_rows(points[..., :3] / points[..., 3:])


def _torus_hits(origin: np.ndarray, dirs: np.ndarray, tube: float, ring: float) -> np.ndarray:
    """Distance along each unit ray (object space) to the first hit of the torus, inf where none."""
    t = np.full(dirs.shape[0], np.inf)
    b = dirs @ origin
    bound = b * b - (origin @ origin - (ring + tube) ** 2)
    cand = np.nonzero(bound > 0)[0]
    if cand.size == 0:
        return t
    d = dirs[cand]
    c = origin @ origin + ring * ring - tube * tube
    alpha = d[:, 0] ** 2 + d[:, 1] ** 2
    beta = d[:, 0] * origin[0] + d[:, 1] * origin[1]
    gamma = origin[0] ** 2 + origin[1] ** 2
    bc = b[cand]
    r2 = 4.0 * ring * ring
    # (|p|^2 + R^2 - r^2)^2 = 4 R^2 (x^2 + y^2) along p = o + t d, |d| = 1, as a monic quartic in t.
    coeffs = np.stack([4 * bc, 4 * bc * bc + 2 * c - r2 * alpha, 4 * bc * c - 2 * r2 * beta,
                       np.full_like(bc, c * c - r2 * gamma)], axis=1)
    companion = np.zeros((cand.size, 4, 4))
    companion[:, 0, :] = -coeffs
    companion[:, 1, 0] = companion[:, 2, 1] = companion[:, 3, 2] = 1.0
    roots = np.linalg.eigvals(companion)
    real = np.where((np.abs(roots.imag) <= 1e-6 * (1 + np.abs(roots.real))) & (roots.real > 0), roots.real,
                    np.inf)
    first = real.min(axis=1)
    ok = np.isfinite(first)
    r = first[ok]
    a3, a2, a1, a0 = coeffs[ok].T
    for _ in range(3):  # Newton polishing of the eigenvalue root to float64 precision
        f = (((r + a3) * r + a2) * r + a1) * r + a0
        df = ((4 * r + 3 * a3) * r + 2 * a2) * r + a1
        r = r - np.divide(f, df, out=np.zeros_like(f), where=df != 0)
    t[cand[ok]] = r
    return t


def exact_image(dev: Any, shape: Shape) -> tuple[np.ndarray, np.ndarray]:
    """(H, W, 3) colours of the D3D9 lighting of the device's state on the analytic shape, float64, and
    the (H, W) mask of pixels whose ray hits it."""
    prepared = dev.emu.prepared()
    # the same prepared state (view-space lights) both backends draw
    key, constants = prepared.key, prepared.constants
    desc = dev.GetRenderTarget(0)
    width, height = desc.width, desc.height
    rays = pixel_rays(constants.projection, constants.viewport, width, height).reshape(-1, 3)
    world_view = constants.world_view
    if shape.name == "sphere":
        centre = world_view[3, :3] / world_view[3, 3]
        b = rays @ centre
        disc = b * b - (centre @ centre - SPHERE_RADIUS**2)
        t = np.where(disc >= 0, b - np.sqrt(np.maximum(disc, 0.0)), np.inf)
        hit = np.isfinite(t) & (t > 0)
        points = rays[hit] * t[hit, None]
        normals = (points - centre) / SPHERE_RADIUS
    else:
        inverse = np.linalg.inv(world_view)
        origin = inverse[3, :3] / inverse[3, 3]
        dirs = safe_normalize_rows(rays @ inverse[:3, :3])
        t = _torus_hits(origin, dirs, TORUS_TUBE, TORUS_RING)
        hit = np.isfinite(t)
        p = origin + dirs[hit] * t[hit, None]
        radial = safe_normalize_rows(np.stack([p[:, 0], p[:, 1], np.zeros(len(p))], axis=1))
        normals = safe_normalize_rows((p - TORUS_RING * radial) @ constants.normal_matrix)
        view = np.concatenate([p, np.ones((len(p), 1))], axis=1) @ world_view
        points = view[:, :3] / view[:, 3:]
    n = len(points)
    color0, color1 = light_vertices(key, constants, points, normals, np.ones((n, 4)), np.zeros((n, 4)))
    rgb = np.zeros((height * width, 3))
    rgb[hit] = np.clip(color0[:, :3] + color1[:, :3], 0.0, 1.0)
    return rgb.reshape(height, width, 3), hit.reshape(height, width)


def shading_error(image: np.ndarray, exact: np.ndarray, hit: np.ndarray) -> dict[str, float]:
    both = hit & (image[:, :, 3] == 255)
    diff = np.abs(image[:, :, :3][both].astype(np.float64) - 255.0 * exact[both])
    return {"pixels": int(both.sum()), "mean_abs": float(diff.mean()),
            "rmse": float(np.sqrt(np.mean(diff**2))), "max_abs": float(diff.max())}


def slope(triangles: Sequence[float], errors: Sequence[float], above: float = 0.0) -> float | None:
    """Least-squares slope of log(error) against log(triangles), over the points with error > ``above``
    (None with fewer than two)."""
    x, y = np.asarray(triangles, float), np.asarray(errors, float)
    keep = y > max(above, 1e-12)
    if keep.sum() < 2:
        return None
    return float(np.polyfit(np.log(x[keep]), np.log(y[keep]), 1)[0])


# A fit over the levels whose mean error is above this (about four times the 8-bit rounding floor of
# ~0.23) measures the shading error itself; the finest levels sit on the floor and flatten a fit.
ABOVE_FLOOR = 1.0


# --- the run ----------------------------------------------------------------------------------------


@dataclass
class Settings:
    quick: bool
    repeats: dict[str, int]
    size2: int
    shapes: list[Shape]
    scenes: list[Scene1] = field(default_factory=table1_scenes)
    size3: tuple[int, int] = (256, 192)

    @staticmethod
    def of(quick: bool) -> Settings:
        if quick:
            shapes = [Shape(s.name, s.levels[:4], s.eye) for s in SHAPES_FULL]
            return Settings(True, {"gl": 5, "reference": 2}, 96, shapes, size3=(96, 72))
        return Settings(False, {"gl": 31, "reference": 5}, 256, SHAPES_FULL)


def _timed_frames(device: Any, draw: Callable[[Any], None], repeats: int) -> tuple[float, np.ndarray]:
    return Frames(device).timed(draw, repeats)


def run_table1(settings: Settings, tick: Callable[[], None]) -> list[dict[str, Any]]:
    rows = []
    for scene in settings.scenes:
        width, height = scene.quick_size if settings.quick else scene.size
        images, times = {}, {}
        interior = np.zeros((height, width), bool)
        for backend in BACKENDS:
            dev = make_device(width, height, backend)
            draw = scene.setup(dev, settings.quick)
            frames = Frames(dev)
            times[backend], images[backend] = frames.timed(draw, settings.repeats[backend], scene.clear)
            if backend == "reference":
                interior = interior_mask(dev.emu.primitive_ids())
            dev.Release()
            tick()
        row: dict[str, Any] = {"scene": scene.name, "what": scene.what, "width": width, "height": height}
        row.update(compare_images(images["gl"], images["reference"], interior))
        row.update({"gl_ms": times["gl"], "reference_ms": times["reference"]})
        rows.append(row)
    return rows


def run_table2(
    settings: Settings, tick: Callable[[], None]
) -> tuple[list[dict[str, Any]], list[dict[str, Any]], list[dict[str, Any]]]:
    rows: list[dict[str, Any]] = []
    exact_rows: list[dict[str, Any]] = []
    size = settings.size2
    for shape in settings.shapes:
        for light in LIGHTS2:
            exact = hit = None
            for backend in BACKENDS:
                dev = make_device(size, size, backend)
                _setup_shading(dev, shape, light)
                if exact is None:
                    start = time.perf_counter()
                    exact, hit = exact_image(dev, shape)
                    ms = 1000 * (time.perf_counter() - start)
                    scaled = 255.0 * exact[hit]
                    # What a perfect 8-bit image would still show: the rounding of the exact colours.
                    floor = float(np.abs(np.round(scaled) - scaled).mean())
                    exact_rows.append({"object": shape.name, "light": light, "ms": ms,
                                       "pixels": int(hit.sum()), "rounding_floor_mean_abs": floor})
                assert hit is not None
                frames = Frames(dev)
                for level in shape.levels:
                    mesh = shape.mesh(dev, level)
                    for method in METHODS:
                        _set_method(dev, method)
                        ms, image = frames.timed(lambda d, m=mesh: m.DrawSubset(0), settings.repeats[backend])
                        row = {"object": shape.name, "light": light, "tessellation": f"{level[0]}x{level[1]}",
                               "triangles": mesh.GetNumFaces(), "method": method, "backend": backend}
                        row.update(shading_error(image, exact, hit))
                        row["ms"] = ms
                        rows.append(row)
                        tick()
                    mesh.Release()
                dev.Release()
    return rows, _slopes(rows, settings), exact_rows


def _slopes(rows: list[dict[str, Any]], settings: Settings) -> list[dict[str, Any]]:
    """How fast each method's error falls with the triangle count, per object, light and backend."""
    slopes = []
    for shape, light, backend, method in itertools.product(settings.shapes, LIGHTS2, BACKENDS, METHODS):
        sel = [r for r in rows if (r["object"], r["light"], r["backend"], r["method"])
               == (shape.name, light, backend, method)]
        triangles = [r["triangles"] for r in sel]
        errors = [r["mean_abs"] for r in sel]
        slopes.append({"object": shape.name, "light": light, "backend": backend, "method": method,
                       "slope_mean_abs": slope(triangles, errors),
                       "slope_rmse": slope(triangles, [r["rmse"] for r in sel]),
                       "slope_above_floor": slope(triangles, errors, ABOVE_FLOOR)})
    return slopes


def run(quick: bool, show_progress: bool = True, settings: Settings | None = None) -> dict[str, Any]:
    """Measures both tables; returns everything the files are written from."""
    settings = settings or Settings.of(quick)
    start = time.perf_counter()
    n1 = len(settings.scenes) * len(BACKENDS)
    n2 = sum(len(s.levels) for s in settings.shapes) * len(LIGHTS2) * len(BACKENDS) * len(METHODS)
    n3 = len(FILTERS) * len(BACKENDS)
    bar = iter(progress(range(n1 + n2 + n3), label="report", enabled=show_progress))

    def tick() -> None:
        next(bar, None)

    probe = make_device(8, 8, "gl")
    renderer = probe.emu.backend
    probe.Release()
    reference = make_device(8, 8, "reference")
    reference_name = reference.emu.backend
    reference.Release()
    table1 = run_table1(settings, tick)
    table2, slopes, exact_rows = run_table2(settings, tick)
    table3 = run_table3(settings.size3, settings.repeats, make_device, _timed_frames, tick)
    next(bar, None)
    return {"quick": settings.quick, "gl_renderer": renderer, "reference": reference_name,
            "machine": machine(), "repeats": settings.repeats, "table2_size": settings.size2,
            "table1": table1, "table2": table2, "slopes": slopes, "exact": exact_rows,
            "table3": table3, "table3_size": settings.size3,
            "seconds": time.perf_counter() - start}


# --- output ---------------------------------------------------------------------------------------


def markdown(results: dict[str, Any]) -> str:
    """The report page: the run, table 1 (GL against the reference), table 2 and its slopes, table 3."""
    lines = _table1_lines(results) + _table2_lines(results) + _slope_lines(results)
    if "table3" in results:
        lines += table3_lines(results["table3"], results["table3_size"])
    return "\n".join(lines)


def _table1_lines(results: dict[str, Any]) -> list[str]:
    m = results["machine"]
    lines = [
        "# d3d9emu accuracy report" + (" (--quick)" if results["quick"] else ""),
        "",
        f"GL backend: `{results['gl_renderer']}`; reference backend: `{results['reference']}`; "
        f"{m['cpu_cores']} CPU cores, {m['system']}, Python {m['python']}, numpy {m['numpy']}. "
        f"Run time {results['seconds']:.0f} s; median of {results['repeats']['gl']} GL and "
        f"{results['repeats']['reference']} reference frames after one warm-up frame, read-back included.",
        "",
        "## Table 1: GL against the float64 reference",
        "",
        "Errors in 1/255 over the RGB channels of the pixels either backend drew; *identical* and *within 1*"
        " are the shares"
        " of those pixels whose three channels agree exactly or differ by at most 1, *interior* the share"
        " within 1 away from triangle"
        " edges (3x3 neighbourhood from one primitive in the reference).",
        "",
        "| scene | size | max | mean | RMSE | PSNR dB | identical | within 1 | interior within 1 (pixels) "
        "| GL ms | reference ms |",
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |",
    ]
    def interior(r: dict[str, Any]) -> str:
        return f"{100 * r['within_1_interior']:.2f}%" if r["interior_pixels"] else "n/a"

    for r in results["table1"]:
        lines.append(
            f"| {r['scene']} | {r['width']}x{r['height']} | {r['max_abs']:.0f} | {r['mean_abs']:.3f} "
            f"| {r['rmse']:.3f} | {format_number(r['psnr_db'], 4)} | {100 * r['identical']:.2f}% "
            f"| {100 * r['within_1']:.2f}% "
            f"| {interior(r)} ({r['interior_pixels']}) | {r['gl_ms']:.2f} "
            f"| {r['reference_ms']:.1f} |")
    lines += ["", "Scenes: " + "; ".join(f"`{r['scene']}` {r['what']}" for r in results["table1"]) + ".", ""]
    return lines


def _table2_lines(results: dict[str, Any]) -> list[str]:
    lines: list[str] = []
    size = results["table2_size"]
    lines += [
        "## Table 2: shading methods against the exact surface",
        "",
        f"{size}x{size} pixels. Error of each image against the exact D3D9 lighting of the analytic surface"
        " (float64, one ray per pixel centre), in 1/255 over the pixels both cover: mean absolute / RMSE.",
        "",
    ]
    rows = results["table2"]
    for shape in dict.fromkeys(r["object"] for r in rows):
        for backend in BACKENDS:
            lines += [f"**{shape}, {backend} backend** (mean abs / RMSE, ms per frame)", "",
                      "| light | tessellation | triangles | " + " | ".join(METHODS) + " | "
                      + " | ".join(f"{m} ms" for m in METHODS) + " |",
                      "| --- | --- | --- |" + " --- |" * (2 * len(METHODS))]
            for light in LIGHTS2:
                sel = [r for r in rows if (r["object"], r["backend"], r["light"]) == (shape, backend, light)]
                for level in dict.fromkeys(r["tessellation"] for r in sel):
                    by = {r["method"]: r for r in sel if r["tessellation"] == level}
                    errors = " | ".join(f"{by[m]['mean_abs']:.2f} / {by[m]['rmse']:.2f}" for m in METHODS)
                    times = " | ".join(f"{by[m]['ms']:.1f}" for m in METHODS)
                    lines.append(f"| {light} | {level} | {by['flat']['triangles']} | {errors} | {times} |")
            lines.append("")
    return lines


def _slope_lines(results: dict[str, Any]) -> list[str]:
    rows = results["table2"]
    lines: list[str] = []
    slopes = results["slopes"]

    def cell(value: float | None) -> str:
        return "n/a" if value is None else f"{value:.2f}"

    lines += ["**Slope of log(mean abs error) against log(triangles)**, GL backend: over all levels / over"
              f" the levels with a mean error above {ABOVE_FLOOR:g} (away from the 8-bit floor).", "",
              "| object | light | " + " | ".join(METHODS) + " |", "| --- | --- |" + " --- |" * len(METHODS)]
    for shape in dict.fromkeys(r["object"] for r in rows):
        for light in LIGHTS2:
            by = {s["method"]: s for s in slopes
                  if (s["object"], s["light"], s["backend"]) == (shape, light, "gl")}
            cells = [f"{cell(by[m]['slope_mean_abs'])} / {cell(by[m]['slope_above_floor'])}" for m in METHODS]
            lines.append(f"| {shape} | {light} | " + " | ".join(cells) + " |")
    medians = []
    for m in METHODS:
        every = [s["slope_mean_abs"] for s in slopes if s["method"] == m and s["backend"] == "gl"]
        above = [s["slope_above_floor"] for s in slopes if s["method"] == m and s["backend"] == "gl"
                 and s["slope_above_floor"] is not None]
        median_above = statistics.median(above) if above else None
        medians.append(f"{cell(statistics.median(every))} / {cell(median_above)}")
    lines.append("| **median** | | " + " | ".join(medians) + " |")
    pairs = {(s["object"], s["light"], s["method"], s["backend"]): s["slope_mean_abs"] for s in slopes}
    spread = max(abs(v - pairs[(o, li, m, "gl")]) for (o, li, m, b), v in pairs.items() if b == "reference")
    lines += ["", f"The reference backend's slopes (all levels) differ from these by at most {spread:.3f}."]
    exact = results["exact"]
    lines += ["", "Exact evaluation (ray cast and lighting in float64 numpy), time per frame and the mean"
              " error an exact image rounded to 8 bits would still have (the floor of every method): "
              + ", ".join(f"{e['object']}/{e['light']} {e['ms']:.0f} ms, {e['rounding_floor_mean_abs']:.3f}"
                          for e in exact) + ".", ""]
    return lines


def _write_csv(path: Path, rows: list[dict[str, Any]]) -> None:
    with path.open("w", newline="", encoding="utf-8") as out:
        writer = csv.DictWriter(out, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)


def plot(results: dict[str, Any], path: Path) -> bool:
    """Log-log error against time per frame, one curve per method and backend; False without matplotlib."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        from matplotlib.ticker import NullFormatter, ScalarFormatter
    except ImportError:
        return False
    rows = results["table2"]
    shapes = list(dict.fromkeys(r["object"] for r in rows))
    fig, axes = plt.subplots(1, len(shapes), figsize=(4.4 * len(shapes) + 1.6, 3.6), squeeze=False)
    styles = {"gl": "-", "reference": "--"}
    colours = {"flat": "tab:red", "gouraud": "tab:blue", "per-pixel": "tab:green"}
    for ax, shape in zip(axes[0], shapes, strict=True):
        for backend in BACKENDS:
            for method in METHODS:
                sel = [r for r in rows if (r["object"], r["backend"], r["method"]) == (shape, backend,
                                                                                        method)]
                levels = list(dict.fromkeys(r["tessellation"] for r in sel))
                # Geometric means over the three lights at each tessellation.
                err = [math.exp(np.mean([math.log(r["mean_abs"]) for r in sel if r["tessellation"] == lv]))
                       for lv in levels]
                ms = [math.exp(np.mean([math.log(r["ms"]) for r in sel if r["tessellation"] == lv]))
                      for lv in levels]
                ax.loglog(ms, err, styles[backend], color=colours[method], marker="o", markersize=3,
                          label=f"{method} ({backend})")
        first, last = levels[0], levels[-1]
        ax.set_title(f"{shape} {first} to {last}, mean of 3 lights", fontsize=9)
        ax.set_xlabel("ms per frame (read-back included)", fontsize=8)
        ax.set_ylabel("mean abs error vs exact (1/255)", fontsize=8)
        ax.tick_params(labelsize=7)
        ax.grid(True, which="both", alpha=0.3)
        ax.xaxis.set_major_formatter(ScalarFormatter())
        ax.xaxis.set_minor_formatter(NullFormatter())
    handles, labels = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="center right", fontsize=7)
    fig.suptitle(f"error against time per frame, {results['table2_size']}x{results['table2_size']}, "
                 f"{results['gl_renderer']}", fontsize=8)
    fig.tight_layout(rect=(0, 0, 1 - 1.55 / fig.get_figwidth(), 1))
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=80)
    plt.close(fig)
    from PIL import Image

    # A 64-colour palette keeps the PNG a few tens of kilobytes (it is committed under docs/).
    Image.open(buffer).convert("RGB").quantize(colors=64).save(path, optimize=True)
    return True


def write(results: dict[str, Any], out: Path, with_plot: bool = True) -> list[Path]:
    out.mkdir(parents=True, exist_ok=True)
    names = ("report.md", "table1.csv", "table2.csv", "slopes.csv", "report.json", "table3.csv")
    written = [out / name for name in names]
    written[0].write_text(markdown(results), encoding="utf-8")
    _write_csv(written[1], results["table1"])
    _write_csv(written[2], results["table2"])
    _write_csv(written[3], results["slopes"])
    written[4].write_text(json.dumps(results, indent=1, default=float), encoding="utf-8")
    _write_csv(written[5], results["table3"])
    if with_plot:
        if plot(results, out / "accuracy.png"):
            written.append(out / "accuracy.png")
        else:
            print('matplotlib is not installed (pip install -e ".[report]"): the plot is skipped')
    return written


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m d3d9emu.lab.report", description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="small sizes and few repeats (under a minute)")
    parser.add_argument("--out", default="report", help="folder for report.md, CSV, JSON and the plot")
    parser.add_argument("--no-plot", action="store_true", help="do not draw accuracy.png")
    if argv and argv[0] == "--":  # `d3d9emu report -- --quick` hands the separator on
        argv = argv[1:]
    arguments = sys.argv[1:] if argv is None else list(argv)
    if "--stability" in arguments:
        # the numerical-stability catalogue has its own table (d3d9emu/stability.py, docs/stability.md)

        return stability_main([a for a in arguments if a != "--stability"])
    parser.add_argument("--stability", action="store_true",
                        help="run the numerical-stability catalogue instead (docs/stability.md)")
    args = parser.parse_args(arguments)
    results = run(args.quick, show_progress=True)
    written = write(results, Path(args.out), with_plot=not args.no_plot)
    print(markdown(results))
    print("wrote " + ", ".join(str(p) for p in written))
    return 0


if __name__ == "__main__":
    sys.exit(main())
