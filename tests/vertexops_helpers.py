"""What tests/test_clip_planes.py, test_points.py and test_vertex_blend.py share: a device per backend
and drawing of raw vertex rows."""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np
from helpers import make_device

from d3d9emu import (
    D3DCLEAR_TARGET,
    D3DCLEAR_ZBUFFER,
    D3DCULL_NONE,
    D3DRS_CULLMODE,
    D3DRS_LIGHTING,
    IDirect3DDevice9,
)

BACKENDS = ["gl", "reference"]
SIZE = 32


def unlit_device(backend: str) -> Iterator[IDirect3DDevice9]:
    """A SIZE x SIZE device on ``backend``, lighting and culling off (for a fixture to yield from)."""
    dev = make_device(SIZE, SIZE, backend=backend)
    dev.SetRenderState(D3DRS_LIGHTING, 0)
    dev.SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE)
    yield dev
    dev.Release()


def f(value: float) -> int:
    """A float's bits, for a vertex row of DWORDs."""
    return int(np.array(value, np.float32).view(np.uint32))


def draw(device: IDirect3DDevice9, fvf: int, primitive: int, count: int, rows: list[list[int]]) -> np.ndarray:
    """Clears to black, draws the DWORD ``rows`` as ``count`` primitives; the (H, W, 4) RGBA target."""
    words = np.array(rows, dtype=np.uint32)
    device.Clear(0, None, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xFF000000, 1.0, 0)
    device.BeginScene()
    device.SetFVF(fvf)
    device.DrawPrimitiveUP(primitive, count, words, 4 * words.shape[1])
    device.EndScene()
    return device.GetRenderTarget(0).to_array()


def lit(image: np.ndarray) -> np.ndarray:
    """Which pixels are not black."""
    return image[:, :, :3].max(axis=2) > 0


def box(mask: np.ndarray) -> tuple[int, int, int, int] | None:
    """(x0, x1, y0, y1) inclusive of the lit pixels, None when none are."""
    ys, xs = np.nonzero(mask)
    return (int(xs.min()), int(xs.max()), int(ys.min()), int(ys.max())) if xs.size else None
