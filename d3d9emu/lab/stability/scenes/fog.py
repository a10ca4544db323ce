"""Scenes of the fog cases: a receding ground plane under linear and exponential, vertex and table fog,
and checks of the colours D3D9 gives it."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from .... import constants as d3d9
from ....backends.reference.vertex import fog_from_distance
from ....d3dx.math import D3DXVECTOR3, D3DXMatrixLookAtLH, D3DXMatrixPerspectiveFovLH
from ....scene.kit import draw_triangles, grid
from ..finite import reference_outputs
from ..harness import CLEAR, render
from ..vocabulary import Check, Draw
from .geometry import solid, unlit_two_sided

FOG_COLOUR = np.array([0x80, 0xA0, 0xFF])
GROUND = np.array([0x60, 0x60, 0x60])
CLEAR_COLOUR = np.array([(CLEAR >> 16) & 0xFF, (CLEAR >> 8) & 0xFF, CLEAR & 0xFF])


def fog_scene(device: Any, mode: int, table: bool, start: float, end: float, density: float) -> None:
    # A receding ground plane (view z 1..21) seen by a perspective camera, unlit, grey.
    unlit_two_sided(device)
    device.SetTransform(
        d3d9.D3DTS_VIEW, D3DXMatrixLookAtLH(D3DXVECTOR3(0, 2, -1), D3DXVECTOR3(0, 0, 8), D3DXVECTOR3(0, 1, 0))
    )
    device.SetTransform(d3d9.D3DTS_PROJECTION, D3DXMatrixPerspectiveFovLH(math.pi / 4, 1.0, 0.5, 40.0))
    device.SetRenderState(d3d9.D3DRS_FOGENABLE, d3d9.TRUE)
    device.SetRenderState(d3d9.D3DRS_FOGCOLOR, 0xFF80A0FF)
    device.SetRenderState(d3d9.D3DRS_FOGTABLEMODE if table else d3d9.D3DRS_FOGVERTEXMODE, mode)
    device.SetRenderState(d3d9.D3DRS_FOGSTART, d3d9.F2DW(start))
    device.SetRenderState(d3d9.D3DRS_FOGEND, d3d9.F2DW(end))
    device.SetRenderState(d3d9.D3DRS_FOGDENSITY, d3d9.F2DW(density))
    points, indices = grid(16, -6, 6, 0, 22)
    positions = np.column_stack([points[:, 0], np.zeros(len(points)), points[:, 1]])
    draw_triangles(device, positions, indices, diffuse=solid(0xFF606060, len(points)))


def fog_linear(table: bool, start: float | None, end: float | None) -> Draw:
    """LINEAR fog with the stiff input x as the start or the end (the one left None)."""

    def draw(device: Any, x: float) -> None:
        linear = (x if start is None else start, x if end is None else end)
        fog_scene(device, d3d9.D3DFOG_LINEAR, table, *linear, 1.0)

    return draw


def fog_exp(mode: int, table: bool) -> Draw:
    """EXP or EXP2 fog of density x."""

    def draw(device: Any, x: float) -> None:
        fog_scene(device, mode, table, 0.0, 1.0, x)

    return draw


def ground_pixels(image: np.ndarray) -> np.ndarray:
    """The ground's pixels (those not of the clear colour)."""
    pixels = image.reshape(-1, 3).astype(int)
    return pixels[np.abs(pixels - CLEAR_COLOUR).max(axis=1) > 0]


def all_fogged(image: np.ndarray) -> str | None:
    d = int(np.abs(ground_pixels(image) - FOG_COLOUR).max())
    return None if d <= 2 else f"the ground is not fully fogged (off by {d}/255)"


def unfogged(image: np.ndarray) -> str | None:
    d = int(np.abs(ground_pixels(image) - GROUND).max())
    return None if d <= 2 else f"the ground is fogged (off by {d}/255)"


def inverted_ramp(image: np.ndarray) -> str | None:
    # end < start: f = (end - d)/(end - start) grows with d: the near ground fogged, the far clear.
    rows = [r for r in image.astype(int) if (np.abs(r - CLEAR_COLOUR).max(axis=1) > 0).all()]
    near, far = rows[-1].mean(axis=0), rows[0].mean(axis=0)
    near_fog = np.abs(near - FOG_COLOUR).max() <= 8
    far_clear = np.abs(far - GROUND).max() <= 8
    return None if near_fog and far_clear else f"near row {near.round()}, far row {far.round()}"


def rule_factors(table: bool, start: float, end: float) -> np.ndarray:
    """The distinct fog factors over the ground's depths of LINEAR fog from ``start`` to ``end``, as the
    reference's fog function (D3D9's rule, spelled there) gives them."""
    _, calls = render("reference", fog_linear(table, start, end), start)
    call = calls[0]
    depth = reference_outputs(call)["clip"][:, 3]  # view z: the vertex fog distance and table fog's w
    factors = fog_from_distance(call.key, call.constants, np.linspace(depth.min(), depth.max(), 256))
    return np.unique(factors.round(6))


def fogged_as_the_rule_gives(table: bool, start: float, end: float) -> Check:
    """The ground shows exactly the colours of ``rule_factors``: each of them, and nothing else but at
    the edges between them (3% of the pixels where there are two or more)."""

    def check(image: np.ndarray) -> str | None:
        factors = rule_factors(table, start, end)
        ground = ground_pixels(image)
        colours = [f * GROUND + (1 - f) * FOG_COLOUR for f in factors]
        near = np.stack([np.abs(ground - colour).max(axis=1) <= 2 for colour in colours])
        share = float(near.any(axis=0).mean())
        wanted = 1.0 if len(factors) == 1 else 0.97
        if share >= wanted and near.any(axis=1).all():
            return None
        return f"{share:.1%} of the ground has the colour of fog factors {factors.tolist()}"

    return check
