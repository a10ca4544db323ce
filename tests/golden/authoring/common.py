"""What the golden scenes share: colours, a dense grid drawn at a depth, the camera and the clear."""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np

from d3d9emu.constants import D3DCLEAR_TARGET, D3DCLEAR_ZBUFFER, D3DTS_PROJECTION, D3DTS_VIEW, D3DTS_WORLD
from d3d9emu.d3dx.math import D3DX_PI, D3DXVECTOR3, D3DXMatrixLookAtLH, D3DXMatrixPerspectiveFovLH
from d3d9emu.scene import ScriptDevice
from d3d9emu.scene.kit import dome_normals, draw_triangles, flat_normals, grid

WHITE = (1.0, 1.0, 1.0, 1.0)
BLACK = (0.0, 0.0, 0.0, 0.0)

Colours = np.ndarray | Callable[[np.ndarray], np.ndarray] | None


def argb(r: float, g: float, b: float, a: float = 1.0) -> int:
    """A D3DCOLOR from float channels (rounded to the nearest of 255 levels)."""
    return (round(a * 255) << 24) | (round(r * 255) << 16) | (round(g * 255) << 8) | round(b * 255)


def gradient_colors(points: np.ndarray, alpha: float | np.ndarray = 1.0, swap: bool = False,
                    scale: float = 1.0) -> np.ndarray:
    """A per-point colour that changes across the grid (red along x, green along y, blue diagonal)."""
    u = (points[:, 0] - points[:, 0].min()) / np.ptp(points[:, 0])
    v = (points[:, 1] - points[:, 1].min()) / np.ptp(points[:, 1])
    r, g, b = (v, u, 1 - (u + v) / 2) if swap else (u, v, (u + v) / 2)
    r, g, b = r * scale, g * scale, b * scale
    a = np.broadcast_to(np.asarray(alpha, dtype=np.float64), u.shape)
    return np.array([argb(*c) for c in zip(r, g, b, a, strict=True)], dtype=np.uint32)


def draw_grid(dev: ScriptDevice, n: int, z: float | np.ndarray = 0.5,
              normals: np.ndarray | str | None = "flat", diffuse: Colours = None, specular: Colours = None,
              extent: tuple[float, float, float, float] = (-1.0, 1.0, -1.0, 1.0)) -> None:
    """A dense indexed triangle-list grid at depth z; normals "flat" (0, 0, -1), "dome", given or None;
    vertex colours given, or made from the grid's points by a function."""
    points, indices = grid(n, *extent)
    zs = np.broadcast_to(np.asarray(z, dtype=np.float64), (len(points),))
    if isinstance(normals, str):
        normals = dome_normals(points) if normals == "dome" else flat_normals(len(points))
    d = diffuse(points) if callable(diffuse) else diffuse
    sp = specular(points) if callable(specular) else specular
    draw_triangles(dev, np.column_stack([points, zs]), indices, normals, d, sp)


def perspective(dev: ScriptDevice, eye: Sequence[float], at: Sequence[float] = (0, 0, 0),
                fov: float = D3DX_PI / 4, near: float = 1.0, far: float = 100.0) -> None:
    """View LookAtLH(eye, at, +y) and projection PerspectiveFovLH(fov, W/H, near, far)."""
    view = D3DXMatrixLookAtLH(D3DXVECTOR3(*eye), D3DXVECTOR3(*at), D3DXVECTOR3(0, 1, 0))
    aspect = dev.script.width / dev.script.height
    dev.SetTransform(D3DTS_VIEW, view)
    dev.SetTransform(D3DTS_PROJECTION, D3DXMatrixPerspectiveFovLH(fov, aspect, near, far))


def identity(dev: ScriptDevice) -> None:
    for state in (D3DTS_WORLD, D3DTS_VIEW, D3DTS_PROJECTION):
        dev.SetTransform(state, np.eye(4))


def clear(dev: ScriptDevice, color: int, z: float = 1.0) -> None:
    """Clear of the render target and the depth buffer."""
    dev.Clear(0, None, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, color, z, 0)
