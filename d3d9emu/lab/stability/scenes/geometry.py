"""Scenes of the geometry cases: large coordinates, depth precision, clipping and rasterisation."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from .... import constants as d3d9
from ....d3dx.math import (
    D3DXMatrixMultiply,
    D3DXMatrixPerspectiveFovLH,
    D3DXMatrixRotationX,
    D3DXMatrixTranslation,
)
from ....scene.kit import dome_normals, draw_triangles, grid
from ..harness import image_diff
from ..vocabulary import SIZE, Draw
from .common import WHITE, light, material

GREEN, RED = 0xFF00FF00, 0xFFFF0000


def unlit_two_sided(device: Any) -> None:
    device.SetRenderState(d3d9.D3DRS_LIGHTING, d3d9.FALSE)
    device.SetRenderState(d3d9.D3DRS_CULLMODE, d3d9.D3DCULL_NONE)


def solid(colour: int, count: int) -> np.ndarray:
    return np.full(count, colour, dtype=np.uint32)


# --- large coordinates and depth --------------------------------------------------------------------
def far_away(offset: float) -> Draw:
    def draw(device: Any, x: float) -> None:
        # An object at (t, t, t) seen from 3 units away by a camera looking along +z, lit by a point light
        # next to it. Every number is exact in float32, so this is the scene at the origin moved by t.
        device.SetRenderState(d3d9.D3DRS_SPECULARENABLE, d3d9.TRUE)
        t = x * offset
        device.SetTransform(
            d3d9.D3DTS_WORLD, D3DXMatrixMultiply(D3DXMatrixRotationX(0.6), D3DXMatrixTranslation(t, t, t))
        )
        device.SetTransform(d3d9.D3DTS_VIEW, D3DXMatrixTranslation(-t, -(t + 1), -(t - 3)))
        device.SetTransform(d3d9.D3DTS_PROJECTION, D3DXMatrixPerspectiveFovLH(math.pi / 4, 1.0, 0.5, 20.0))
        material(device, diffuse=(0.8, 0.5, 0.3, 1), ambient=(0.2, 0.2, 0.2, 1), specular=WHITE, power=16)
        light(device, 0, d3d9.D3DLIGHT_POINT, diffuse=WHITE, specular=WHITE, position=(t + 1, t + 2, t - 2),
              attenuation=(1, 0, 0))
        points, indices = grid(12)
        z = 0.3 * (points[:, 0] ** 2 + points[:, 1] ** 2)
        draw_triangles(device, np.column_stack([points, z]), indices, dome_normals(points, 0.6))

    return draw


def deep_frustum(device: Any) -> None:
    """Unlit, two-sided, near plane 1e-4 and far 1e6."""
    unlit_two_sided(device)
    device.SetTransform(d3d9.D3DTS_PROJECTION, D3DXMatrixPerspectiveFovLH(math.pi / 2, 1.0, 1e-4, 1e6))


def depth_pair(distance: float) -> Draw:
    def draw(device: Any, x: float) -> None:
        # Two screen-filling quads at distance and (1 + x) * distance, near plane 1e-4, far 1e6; the near
        # one (green) is drawn first, the far one (red) must fail LESSEQUAL everywhere.
        deep_frustum(device)
        for z, colour in ((distance, GREEN), (distance * (1 + x), RED)):
            points, indices = grid(2, -z, z, -z, z)
            positions = np.column_stack([points, np.full(len(points), z)])
            draw_triangles(device, positions, indices, diffuse=solid(colour, len(points)))

    return draw


def no_fighting(image: np.ndarray) -> str | None:
    red = float((image[:, :, 0] > 128).mean())
    return None if red == 0.0 else f"{red:.1%} of the pixels show the farther surface"


DEPTH_NEAR, DEPTH_FAR = 0.5, 200.0


def depth_at_row(row: float, height: int = SIZE) -> float:
    """The view depth of the receding surfaces of ``receding_pair`` at a pixel row."""
    v = 1.0 - 2.0 * row / height
    return DEPTH_NEAR * (DEPTH_FAR / DEPTH_NEAR) ** ((v + 1.0) / 2.0)


def receding_pair(device: Any, x: float) -> None:
    # A surface receding from z = 0.5 (bottom row) to z = 200 (top row), near plane 1e-4, far 1e6, in
    # green; then the same surface scaled by 1 + x about the eye (same pixels, depth x farther) in red,
    # which must fail LESSEQUAL wherever the depth buffer can tell the two apart.
    deep_frustum(device)
    points, indices = grid(8)
    z = DEPTH_NEAR * (DEPTH_FAR / DEPTH_NEAR) ** ((points[:, 1] + 1.0) / 2.0)
    near = np.column_stack([points[:, 0] * z, points[:, 1] * z, z])
    for scale, colour in ((1.0, GREEN), (1.0 + x, RED)):
        draw_triangles(device, near * scale, indices, diffuse=solid(colour, len(points)))


def no_fighting_before_5(image: np.ndarray) -> str | None:
    # 1% apart at z < 5 is more than 3.3 D24 steps: D3D9 never shows the farther surface there.
    rows = [r for r in range(image.shape[0]) if depth_at_row(r + 0.5, image.shape[0]) < 5.0]
    red = image[rows, :, 0] > 128
    return (
        None if not red.any() else f"the farther surface shows at {int(red.sum())} pixels nearer than z = 5"
    )


# --- clipping and rasterisation ---------------------------------------------------------------------
def behind_eye(device: Any, x: float) -> None:
    # Perspective camera; triangles with vertices behind the eye (view z < 0) and exactly at z = 0 (w = 0).
    unlit_two_sided(device)
    device.SetTransform(d3d9.D3DTS_PROJECTION, D3DXMatrixPerspectiveFovLH(math.pi / 4, 1.0, 0.1, 10.0))
    positions = np.array([[-1, -1, 2], [1, -1, 2], [0, 1, -x], [-2, 0.5, 0], [2, 0.5, 3], [0, -0.5, -5]])
    colours = np.array(
        [0xFFFF0000, 0xFF00FF00, 0xFF0000FF, 0xFFFFFF00, 0xFF00FFFF, 0xFFFF00FF], dtype=np.uint32
    )
    draw_triangles(device, positions, np.arange(6), diffuse=colours)


def rhw_quads(device: Any, x: float) -> None:
    # Pretransformed quads: rhw = x on the left one, 1 on the right one.
    device.SetRenderState(d3d9.D3DRS_CULLMODE, d3d9.D3DCULL_NONE)
    for x0, rhw in ((4.0, x), (26.0, 1.0)):
        positions = np.array(
            [[x0, 8, 0.5, rhw], [x0 + 18, 8, 0.5, rhw], [x0, 40, 0.5, rhw], [x0 + 18, 40, 0.5, rhw]]
        )
        colours = np.array([0xFFFF0000, 0xFF00FF00, 0xFF0000FF, 0xFFFFFFFF], dtype=np.uint32)
        draw_triangles(device, positions, np.array([0, 1, 2, 2, 1, 3]), diffuse=colours, rhw=True)


def rhw_zero_draws(image: np.ndarray) -> str | None:
    # D3D9 draws an RHW-0 quad like an RHW-1 one: same coverage and colours as the right-hand quad.
    left, right = image[8:41, 4:23], image[8:41, 26:45]
    d = int(image_diff(left, right).max())
    return None if d <= 2 else f"the rhw = 0 quad differs from the rhw = 1 quad by {d}/255"


def degenerate(device: Any, x: float) -> None:
    # Zero-area triangles (coincident and collinear vertices) and sub-pixel ones of size x pixels.
    device.SetRenderState(d3d9.D3DRS_CULLMODE, d3d9.D3DCULL_NONE)
    tris = []
    for i in range(6):
        cx, cy = 6.0 + 7 * i, 10.0
        tris += [[cx, cy, 0.5, 1], [cx, cy, 0.5, 1], [cx, cy, 0.5, 1]]  # a point
        tris += [[cx - 3, cy + 8, 0.5, 1], [cx, cy + 8, 0.5, 1], [cx + 3, cy + 8, 0.5, 1]]  # a line
        s = x * (i + 1)
        tris += [
            [cx + 0.3, cy + 20, 0.5, 1],
            [cx + 0.3 + s, cy + 20, 0.5, 1],
            [cx + 0.3, cy + 20 + s, 0.5, 1],
        ]
        tris += [[cx - 0.1, cy + 29.9, 0.5, 1], [cx + s, cy + 29.9, 0.5, 1], [cx - 0.1, cy + 30 + s, 0.5, 1]]
    positions = np.array(tris)
    draw_triangles(
        device, positions, np.arange(len(positions)), diffuse=solid(0xFFFFFFFF, len(positions)), rhw=True
    )


def long_thin(device: Any, x: float) -> None:
    # Slivers x viewports long and 0.75 pixel thick, through the screen at several slopes.
    unlit_two_sided(device)
    positions, colours = [], []
    for i, slope in enumerate((0.0, 0.01, 0.3, 1.0, 3.0)):
        y = -0.8 + 0.4 * i
        half = 1.5 / SIZE
        for px, py in ((-x, y - x * slope), (x, y + x * slope), (-x, y - x * slope + half)):
            positions.append([px, py, 0.5])
        colours += [0xFFFF8000, 0xFF00FF80, 0xFF8000FF]
    draw_triangles(
        device, np.array(positions), np.arange(len(positions)), diffuse=np.array(colours, np.uint32)
    )
