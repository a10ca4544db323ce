"""Scenes of the lighting cases: specular powers, attenuation and range, spot cones, normals of odd
lengths and world matrices, huge light colours, grazing light and an eye on a vertex."""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

from .... import constants as d3d9
from ....d3dx.math import D3DXMatrixMultiply, D3DXMatrixScaling, D3DXMatrixTranslation
from ....scene.kit import dome_normals, draw_triangles, flat_normals, grid
from ..vocabulary import FLT_MAX, Draw
from .common import WHITE, at_depth, light, material, pixel, plane


# --- specular ---------------------------------------------------------------------------------------
def specular_scene(device: Any, power: float) -> None:
    device.SetRenderState(d3d9.D3DRS_SPECULARENABLE, d3d9.TRUE)
    device.SetRenderState(d3d9.D3DRS_LOCALVIEWER, d3d9.TRUE)
    material(device, diffuse=(0.2, 0.2, 0.4, 1), specular=(1.0, 0.9, 0.6, 1), power=power)
    grey = (0.5, 0.5, 0.5, 1)
    light(device, 0, d3d9.D3DLIGHT_DIRECTIONAL, diffuse=grey, specular=WHITE, direction=(0.1, -0.1, 1))
    plane(device, 12, normals="dome")


def specular_power_0_check(image: np.ndarray) -> str | None:
    # Inside the gate (N.L > 0, N.H > 0) (N.H)^0 is 1: the full specular colour on the whole dome.
    centre = pixel(image, 0.0, 0.0).astype(int)
    expected = np.array([255, 255, 255 * 0.6 + 0.5 * 0.4 * 255])
    return (
        None
        if np.abs(centre - np.minimum(expected, 255)).max() <= 3
        else f"centre {centre}, want ~{expected}"
    )


def nh_near_one(device: Any, x: float) -> None:
    # H = (0, 0, -1) exactly (light along +z, no local viewer); normals (t, 0, -1) normalised by
    # NORMALIZENORMALS with t from 0 to 2x across the grid: N.H = 1/sqrt(1 + t^2) ~ 1 - t^2/2 runs
    # from 1 to 1 - 4e-7, and Power 1e6 turns that into a gradient from 1 to exp(-0.4).
    device.SetRenderState(d3d9.D3DRS_SPECULARENABLE, d3d9.TRUE)
    device.SetRenderState(d3d9.D3DRS_LOCALVIEWER, d3d9.FALSE)
    device.SetRenderState(d3d9.D3DRS_NORMALIZENORMALS, d3d9.TRUE)
    material(device, specular=WHITE, power=1e6)
    light(device, 0, d3d9.D3DLIGHT_DIRECTIONAL, specular=WHITE, direction=(0, 0, 1))
    points, indices = grid(12)
    tilt = (points[:, 0] + 1.0) * x
    normals = np.column_stack([tilt, np.zeros(len(points)), -np.ones(len(points))])
    draw_triangles(device, at_depth(points, 0.5), indices, normals)


# --- attenuation ------------------------------------------------------------------------------------
def attenuated(
    device: Any,
    position: Sequence[float],
    attenuation: Sequence[float],
    colour: float,
    range_: float = 100.0,
    ambient: float = 0.0,
    mtrl_ambient: Sequence[float] = WHITE,
) -> None:
    """A point light of grey ``colour`` (and ``ambient``) over a flat plane."""
    material(device, diffuse=(1, 0.8, 0.6, 1), ambient=mtrl_ambient)
    c = (colour, colour, colour, 1.0)
    a = (ambient, ambient, ambient, 1.0)
    light(device, 0, d3d9.D3DLIGHT_POINT, diffuse=c, ambient=a, position=position, range_=range_,
          attenuation=attenuation)
    plane(device, 12)


def light_at_vertex(device: Any, x: float) -> None:
    # The light exactly on the centre vertex (d = 0) with a0 = 0: 1/0 must stay finite, 0*inf never NaN.
    attenuated(device, (0, 0, 0.5 - x), (0, 1, 0), 0.05, ambient=0.04, mtrl_ambient=(1, 0, 0.5, 1))


def a2_close(device: Any, x: float) -> None:
    attenuated(device, (0, 0, 0.5 - x), (0, 0, 1), 0.02)


def coefficients(device: Any, x: float) -> None:
    # a0 = a1 = a2 = x and light colour 0.6 x: the image does not depend on the scale.
    attenuated(device, (0.2, 0.1, 0.1), (x, x, x), 0.6 * x)


def range_huge(device: Any, x: float) -> None:
    # The light 1.5e19 in front of the plane, Range sqrt(FLT_MAX): d^2 = 2.25e38 is just inside float32,
    # and a2 = 2e-38 (the smallest normal float32 is 1.18e-38) makes the attenuation 1/(1 + 4.5) there.
    attenuated(device, (0.0, 0.0, -1.5e19), (1, 0, 2e-38), 0.9, range_=x)


def denormal_a2(device: Any, x: float) -> None:
    attenuated(device, (0.0, 0.0, -1.5e19), (1, 0, x), 0.9, range_=FLT_MAX)


def range_tiny(device: Any, x: float) -> None:
    # Only the centre vertex lies within Range of a light x/2 in front of it.
    attenuated(device, (0, 0, 0.5 - x / 2), (1, 0, 0), 1.0, range_=x)


def range_exact(device: Any, x: float) -> None:
    # Integer grid -5..5 in the plane z = 0 of view space, the light at its centre: the 12 vertices
    # (+-5, 0), (0, +-5), (+-3, +-4), (+-4, +-3) lie exactly at d = Range = 5 (exact in float32 too).
    device.SetTransform(
        d3d9.D3DTS_PROJECTION,
        D3DXMatrixMultiply(D3DXMatrixScaling(1 / 6, 1 / 6, 1.0), D3DXMatrixTranslation(0, 0, 0.5)),
    )
    material(device, ambient=WHITE)
    light(device, 0, d3d9.D3DLIGHT_POINT, ambient=WHITE, position=(0, 0, 0), range_=x, attenuation=(1, 0, 0))
    points, indices = grid(10, -5, 5, -5, 5)
    draw_triangles(device, at_depth(points, 0.0), indices, flat_normals(len(points)))


def range_includes_boundary(image: np.ndarray) -> str | None:
    # D3D9 lights a vertex at d == Range: the pixel centre on the vertex (-5, 0) (a left edge, so
    # covered by the top-left rule) is lit (ambient 1).
    h, w = image.shape[:2]
    value = int(image[h // 2, round((1 - 5 / 6) / 2 * w), 0])
    return None if value >= 200 else f"the vertex at d == Range has {value}/255, D3D9 lights it"


# --- spot -------------------------------------------------------------------------------------------
RHO_EDGE_PHI = 2.0 * math.acos(0.8)  # the vertices (+-0.75, 0, 1), (0, +-0.75, 1) have rho = 0.8 exactly


def spot_scene(device: Any, theta: float, phi: float, falloff: float) -> None:
    # Ambient only, a0 = 1: the colour is the spot factor itself, on a plane at z = 1 before the light.
    material(device, ambient=WHITE)
    cone = {"falloff": falloff, "theta": theta, "phi": phi}
    light(device, 0, d3d9.D3DLIGHT_SPOT, ambient=WHITE, position=(0, 0, 0), direction=(0, 0, 1), **cone)
    plane(device, 8, z=1.0)


def spot(theta: float | None, phi: float | None, falloff: float | None) -> Draw:
    """The spot scene with the stiff input x in the place left None."""

    def draw(device: Any, x: float) -> None:
        spot_scene(
            device,
            x if theta is None else theta,
            x if phi is None else phi,
            x if falloff is None else falloff,
        )

    return draw


def spot_hard_edge(device: Any, x: float) -> None:
    spot_scene(device, x, x, 1.0)


def spot_edge_check(image: np.ndarray) -> str | None:
    # Theta == Phi: 1 inside cos(Phi/2), 0 outside: the centre is lit, the corners dark.
    centre, corner = int(pixel(image, 0, 0)[0]), int(image[0, 0, 0])
    return None if centre >= 250 and corner <= 40 else f"centre {centre}, corner {corner}"


# --- normals ----------------------------------------------------------------------------------------
def normal_scene(device: Any, length: float, normalize: bool, world: Any = None) -> None:
    device.SetRenderState(d3d9.D3DRS_NORMALIZENORMALS, int(normalize))
    device.SetRenderState(d3d9.D3DRS_SPECULARENABLE, d3d9.TRUE)
    if world is not None:
        device.SetTransform(d3d9.D3DTS_WORLD, world)
    material(
        device, diffuse=(0.9, 0.6, 0.3, 1), ambient=(0.2, 0.2, 0.2, 1), specular=(0.8, 0.8, 0.0, 1), power=20
    )
    device.SetRenderState(d3d9.D3DRS_AMBIENT, 0xFF404040)
    yellow = (1, 1, 0, 1)
    light(device, 0, d3d9.D3DLIGHT_DIRECTIONAL, diffuse=WHITE, specular=yellow, direction=(0.3, -0.2, 1))
    points, indices = grid(12)
    draw_triangles(device, at_depth(points, 0.5), indices, dome_normals(points, 0.8, length))


def normals_of_length(normalize: bool) -> Draw:
    def draw(device: Any, x: float) -> None:
        normal_scene(device, x, normalize)

    return draw


def world_normals(world: Callable[[float], Any], normalize: bool = True) -> Draw:
    def draw(device: Any, x: float) -> None:
        normal_scene(device, 1.0, normalize, world(x))

    return draw


# --- light colours ----------------------------------------------------------------------------------
def colour_scene(device: Any, x: float) -> None:
    # A light of colour x close to the centre vertex (a0 = 0, so the attenuation reaches FLT_MAX
    # there) on a material with zero channels: 0 * huge must give 0, never NaN.
    device.SetRenderState(d3d9.D3DRS_SPECULARENABLE, d3d9.TRUE)
    material(device, diffuse=(1, 0, 0.5, 1), ambient=(0, 1, 0.5, 1), specular=(0.5, 0, 1, 1), power=8)
    light(device, 0, d3d9.D3DLIGHT_POINT, diffuse=(x, x, x, 1), ambient=(x, 0, x, 1), specular=(x, x, 0, 1),
          position=(0, 0, 0.5), attenuation=(0, 1, 0))
    plane(device, 12, normals="dome")


def opposite_colours(device: Any, x: float) -> None:
    # +x and -x lights at the same place: float32 products overflow to +-inf, whose sum would be NaN.
    device.SetRenderState(d3d9.D3DRS_SPECULARENABLE, d3d9.TRUE)
    material(device, diffuse=(1, 0.5, 0.5, 1), ambient=(0.5, 1, 0.5, 1), specular=(0.5, 0.5, 1, 1), power=8)
    for i, sign in enumerate((1.0, -1.0)):
        c = (sign * x,) * 3 + (1.0,)
        light(device, i, d3d9.D3DLIGHT_POINT, diffuse=c, ambient=c, specular=c, position=(0, 0, 0.499),
              attenuation=(0, 0, 1))
    light(device, 2, d3d9.D3DLIGHT_DIRECTIONAL, diffuse=(0.3, 0.3, 0.3, 1), direction=(0, 0, 1))
    plane(device, 12, normals="dome")


def many_lights(device: Any, x: float) -> None:
    material(device, diffuse=(0.5, 0.5, 0.5, 1), ambient=(0.1, 0.1, 0.1, 1))
    for i in range(8):
        angle = i * math.pi / 4
        light(device, i, d3d9.D3DLIGHT_POINT, diffuse=(x, x * 0.5, x * 0.25, 1), ambient=(x, x, x, 1),
              position=(0.6 * math.cos(angle), 0.6 * math.sin(angle), 0.3), attenuation=(0, 0, 1))
    plane(device, 12, normals="dome")


# --- grazing light, eye at the vertex ---------------------------------------------------------------
def grazing(specular: bool) -> Draw:
    def draw(device: Any, x: float) -> None:
        # N = (0, 0, -1) everywhere and the light direction (1, 0, x): N.L = x / sqrt(1 + x^2).
        device.SetRenderState(d3d9.D3DRS_SPECULARENABLE, int(specular))
        material(device, diffuse=WHITE, specular=WHITE, power=2)
        bright = (1.1e6, 1.1e6, 1.1e6, 1.0)
        light(device, 0, d3d9.D3DLIGHT_DIRECTIONAL, diffuse=bright, specular=WHITE, direction=(1, 0, x))
        plane(device, 8)

    return draw


def eye_at_vertex(device: Any, x: float) -> None:
    # LOCALVIEWER with the centre vertex exactly at the eye (view-space origin): the direction to the
    # eye is undefined there and taken as 0, so H = normalize(L).
    device.SetRenderState(d3d9.D3DRS_SPECULARENABLE, d3d9.TRUE)
    device.SetTransform(d3d9.D3DTS_VIEW, D3DXMatrixTranslation(0, 0, x))
    material(device, diffuse=(0.3, 0.3, 0.3, 1), specular=WHITE, power=4)
    light(device, 0, d3d9.D3DLIGHT_DIRECTIONAL, diffuse=WHITE, specular=WHITE, direction=(0.5, 0.2, 1))
    plane(device, 8, z=0.0, normals="dome")
