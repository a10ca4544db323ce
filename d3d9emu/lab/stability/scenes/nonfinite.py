"""Scenes of the NaN and Inf cases: a poisoned draw on the left half of the image, then a clean lit
draw on the right half that must come out as if the poisoned one had not been."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from ....constants import (
    D3DFOG_EXP,
    D3DFOG_LINEAR,
    D3DLIGHT_POINT,
    D3DRS_FOGDENSITY,
    D3DRS_FOGEND,
    D3DRS_FOGSTART,
    D3DRS_FOGVERTEXMODE,
    D3DRS_SPECULARENABLE,
    D3DTS_PROJECTION,
    D3DTS_VIEW,
    D3DTS_WORLD,
    F2DW,
    TRUE,
)
from ....scene.kit import dome_normals, draw_triangles, grid
from ..vocabulary import Draw
from .common import WHITE, at_depth, light, material, plane

Poison = Callable[[Any, float], None]
SHINY = {"ambient": (0.2, 0.2, 0.2, 1), "specular": WHITE, "power": 10}
NEAR_LIGHT = {"diffuse": WHITE, "specular": WHITE, "attenuation": (0.5, 0.5, 0)}


def halves(poisoned: Poison, clean_only: bool = False) -> Draw:
    """A poisoned draw on the left half (unless ``clean_only``), then a clean lit draw on the right half."""

    def draw(device: Any, x: float) -> None:
        device.SetRenderState(D3DRS_SPECULARENABLE, TRUE)
        device.SetRenderState(D3DRS_FOGVERTEXMODE, D3DFOG_LINEAR)
        device.SetRenderState(D3DRS_FOGSTART, F2DW(0.0))
        device.SetRenderState(D3DRS_FOGEND, F2DW(4.0))
        if not clean_only:
            material(device, diffuse=(1, 0.6, 0.3, 1), **SHINY)
            light(device, 0, D3DLIGHT_POINT, position=(-0.5, 0, 0), **NEAR_LIGHT)
            poisoned(device, x)
        # The clean draw sets everything the poisoned one may have touched back to finite values.
        for state in (D3DTS_WORLD, D3DTS_VIEW, D3DTS_PROJECTION):
            device.SetTransform(state, np.eye(4))
        device.SetRenderState(D3DRS_FOGDENSITY, F2DW(1.0))
        material(device, diffuse=(0.3, 0.6, 1, 1), **SHINY)
        light(device, 0, D3DLIGHT_POINT, position=(0.5, 0, 0), **NEAR_LIGHT)
        plane(device, 6, normals="dome", x0=0.05, x1=1.0)

    return draw


def left_plane(device: Any, normals: np.ndarray | None = None, positions: np.ndarray | None = None) -> None:
    points, indices = grid(6, -1.0, -0.05)
    pos = at_depth(points, 0.5) if positions is None else positions
    draw_triangles(device, pos, indices, dome_normals(points) if normals is None else normals)


def nan_world(device: Any, x: float) -> None:
    device.SetTransform(D3DTS_WORLD, np.full((4, 4), x))
    left_plane(device)


def inf_projection(device: Any, x: float) -> None:
    device.SetTransform(D3DTS_PROJECTION, np.diag([x, 1.0, 1.0, 1.0]))
    left_plane(device)


def bad_vertex(column: str) -> Poison:
    """One vertex's position or normal x set to the stiff input."""

    def poison(device: Any, x: float) -> None:
        points, _ = grid(6, -1.0, -0.05)
        positions = at_depth(points, 0.5)
        normals = dome_normals(points)
        target = positions if column == "position" else normals
        target[17, 0] = x
        left_plane(device, normals, positions)

    return poison


def bad_light(attribute: str) -> Poison:
    """The light's diffuse red, position x or Attenuation0 set to the stiff input."""

    def poison(device: Any, x: float) -> None:
        fields: dict[str, Any] = {**NEAR_LIGHT, "position": (-0.5, 0, 0)}
        if attribute == "diffuse":
            fields["diffuse"] = (x, 1, 1, 1)
        elif attribute == "position":
            fields["position"] = (x, 0, 0)
        else:
            fields["attenuation"] = (x, 0.5, 0)
        light(device, 0, D3DLIGHT_POINT, **fields)
        left_plane(device)

    return poison


def bad_material(device: Any, x: float) -> None:
    material(device, diffuse=(1, x, 0.3, 1), ambient=(0.2, 0.2, 0.2, 1), specular=WHITE, power=x)
    left_plane(device)


def bad_fog(device: Any, x: float) -> None:
    device.SetRenderState(D3DRS_FOGVERTEXMODE, D3DFOG_EXP)
    device.SetRenderState(D3DRS_FOGDENSITY, F2DW(x))
    left_plane(device)
    device.SetRenderState(D3DRS_FOGVERTEXMODE, D3DFOG_LINEAR)
