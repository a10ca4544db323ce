"""Helpers for the tests transcribed from Wine's dlls/d3d9/tests/visual.c (Windows' results).

visual.c draws on a 640x480 A8R8G8B8 back buffer with a D24S8 depth buffer, reads single pixels back
and compares them channel by channel with ``color_match(color, expected, max_diff)``. These helpers
give the same device, vertex packing and comparison, so a transcribed test reads like the original.
"""

from __future__ import annotations

import struct
from collections.abc import Iterable, Sequence

import numpy as np

from d3d9emu import (
    D3DCOLORVALUE,
    D3DFMT_D24S8,
    D3DFMT_INDEX16,
    D3DFMT_X8R8G8B8,
    D3DMATRIX,
    D3DVECTOR,
    IDirect3DDevice9,
)
from d3d9emu.headless import headless_device, to_rgb_array

WIDTH, HEIGHT = 640, 480
BACKENDS = ["gl", "reference"]

IDENTITY = ((1.0, 0.0, 0.0, 0.0), (0.0, 1.0, 0.0, 0.0), (0.0, 0.0, 1.0, 0.0), (0.0, 0.0, 0.0, 1.0))


def device_640x480(
    backend: str, depth: bool = True, back_buffer_format: int = D3DFMT_X8R8G8B8
) -> IDirect3DDevice9:
    """visual.c's create_device: 640x480 with an automatic D24S8 depth buffer (or none)."""
    return headless_device(
        WIDTH,
        HEIGHT,
        backend,
        back_buffer_format=back_buffer_format,
        depth_format=D3DFMT_D24S8 if depth else None,
    )


def matrix(rows: Sequence[Sequence[float]]) -> D3DMATRIX:
    m = D3DMATRIX()
    for i, row in enumerate(rows):
        for j, value in enumerate(row):
            setattr(m, f"_{i + 1}{j + 1}", value)
    return m


def color(r: float, g: float, b: float, a: float) -> D3DCOLORVALUE:
    return D3DCOLORVALUE(r=r, g=g, b=b, a=a)


def vector(x: float, y: float, z: float) -> D3DVECTOR:
    return D3DVECTOR(x=x, y=y, z=z)


def pack(layout: str, rows: Iterable[Sequence[float | int]]) -> bytes:
    """Vertices as C lays them out: ``layout`` is a struct format per vertex ('f' float, 'I' DWORD)."""
    row_format = struct.Struct("<" + layout)
    return b"".join(row_format.pack(*row) for row in rows)


def indices16(values: Sequence[int]) -> bytes:
    return struct.pack(f"<{len(values)}H", *values)


INDEX16 = D3DFMT_INDEX16


def pixels(device: IDirect3DDevice9) -> np.ndarray:
    """The render target as an (H, W, 3) uint8 RGB array."""
    return to_rgb_array(device)


def pixel(image: np.ndarray, x: int, y: int) -> int:
    """visual.c's getPixelColor: 0x00RRGGBB (the X channel removed)."""
    r, g, b = (int(v) for v in image[y, x])
    return (r << 16) | (g << 8) | b


def color_match(c1: int, c2: int, max_diff: int) -> bool:
    """visual.c's color_match on the three colour channels (alpha is not read back here)."""
    return all(abs(((c1 >> s) & 0xFF) - ((c2 >> s) & 0xFF)) <= max_diff for s in (0, 8, 16))


def mismatches(image: np.ndarray, expected: Iterable[tuple[int, int, int]], max_diff: int) -> list[str]:
    """Every (x, y, expected colour) the image misses by more than ``max_diff``, described."""
    return [
        f"({x}, {y}): got 0x{pixel(image, x, y):06x}, expected 0x{want:06x}"
        for x, y, want in expected
        if not color_match(pixel(image, x, y), want, max_diff)
    ]
