"""What the catalogue's scenes share: their light and material, a plane over the clip square, pixels
and halves of the image."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from ....constants import TRUE
from ....scene.kit import dome_normals, draw_triangles, flat_normals, grid, make_light, make_material

OPAQUE_BLACK = (0.0, 0.0, 0.0, 1.0)
WHITE = (1.0, 1.0, 1.0, 1.0)
# A case's light is a plain unattenuated one in what the case does not set.
LIGHT_DEFAULTS: dict[str, Any] = {
    "direction": (0, 0, 1),
    "range_": 100.0,
    "falloff": 1.0,
    "attenuation": (1, 0, 0),
    "theta": 0.5,
    "phi": 1.0,
}


def material(device: Any, diffuse: Sequence[float] = OPAQUE_BLACK, **fields: Any) -> None:
    """SetMaterial of ``make_material`` (the diffuse opaque black unless given)."""
    device.SetMaterial(make_material(diffuse, **fields))


def light(device: Any, index: int, kind: int, **fields: Any) -> None:
    """SetLight of a catalogue light (``LIGHT_DEFAULTS`` where ``fields`` say nothing), and LightEnable."""
    device.SetLight(index, make_light(kind, **{**LIGHT_DEFAULTS, **fields}))
    device.LightEnable(index, TRUE)


def plane(
    device: Any, n: int = 8, z: float = 0.5, normals: np.ndarray | str = "flat", **extent: float
) -> None:
    """An n x n grid over the clip square (or ``extent``: x0, x1, y0, y1) at depth z; identity matrices
    make view space clip space. Normals "flat" (facing the viewer), "dome" or given."""
    points, indices = grid(n, **extent)
    if isinstance(normals, str):
        normals = dome_normals(points) if normals == "dome" else flat_normals(len(points))
    draw_triangles(device, at_depth(points, z), indices, normals)


def at_depth(points: np.ndarray, z: float | np.ndarray) -> np.ndarray:
    """(x, y, z) positions of (x, y) points at depth z."""
    return np.column_stack([points, np.broadcast_to(np.asarray(z, dtype=np.float64), (len(points),))])


def pixel(image: np.ndarray, x: float, y: float) -> np.ndarray:
    """The pixel at clip-space (x, y) of an identity-projection scene."""
    h, w = image.shape[:2]
    return image[min(h - 1, int(round((1 - y) / 2 * h))), min(w - 1, int(round((x + 1) / 2 * w)))]


def left_half(h: int, w: int) -> np.ndarray:
    mask = np.zeros((h, w), dtype=bool)
    mask[:, : w // 2 - 1] = True
    return mask


def right_half(h: int, w: int) -> np.ndarray:
    mask = np.zeros((h, w), dtype=bool)
    mask[:, w // 2 + 1 :] = True
    return mask
