"""What tests/oracle/vertex_input_probe.c captured on the oracle, and the scenes it drew, on a d3d9emu device.

The probe's drawing checks clear a 64x64 target to 0x336699, draw a screen-filling quad (a triangle strip of
four vertices) with lighting off, culling off and no depth test, and read the centre pixel as 0x00RRGGBB;
``Probe`` repeats them on either backend with the same vertex bytes.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from helpers import make_device

from d3d9emu import (
    D3DCLEAR_TARGET,
    D3DCLEAR_ZBUFFER,
    D3DCULL_NONE,
    D3DDECL_END,
    D3DDECLTYPE_FLOAT4,
    D3DDECLUSAGE_POSITIONT,
    D3DPOOL_MANAGED,
    D3DPT_TRIANGLESTRIP,
    D3DRS_CULLMODE,
    D3DRS_LIGHTING,
    D3DRS_ZENABLE,
    D3DVERTEXELEMENT9,
    D3DZB_FALSE,
    IDirect3DDevice9,
)

ORACLE: dict[str, str] = dict(
    line.split()
    for line in (Path(__file__).parent / "oracle" / "vertex_input_probe.hr").read_text().splitlines()
)
BACKGROUND = 0x336699
SIZE = 64
# The probe's pretransformed quad over the whole target (x, y, z, rhw), 16 bytes a vertex.
QUAD_T = np.array(
    [
        [-0.5, -0.5, 0.5, 1],
        [SIZE - 0.5, -0.5, 0.5, 1],
        [-0.5, SIZE - 0.5, 0.5, 1],
        [SIZE - 0.5, SIZE - 0.5, 0.5, 1],
    ],
    np.float32,
)


def oracle(check: str) -> int:
    """The value the probe printed for ``check`` (KeyError for a check that crashed the oracle)."""
    return int(ORACLE[check], 16)


def element(stream: int, offset: int, decltype: int, usage: int, index: int = 0) -> D3DVERTEXELEMENT9:
    return D3DVERTEXELEMENT9(stream, offset, decltype, 0, usage, index)


POSITIONT = element(0, 0, D3DDECLTYPE_FLOAT4, D3DDECLUSAGE_POSITIONT)


class Probe:
    """A 64x64 device set up as the probe's drawing checks set the oracle's."""

    def __init__(self, backend: str) -> None:
        self.device: IDirect3DDevice9 = make_device(SIZE, SIZE, backend=backend)
        self.device.SetRenderState(D3DRS_LIGHTING, 0)
        self.device.SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE)
        self.device.SetRenderState(D3DRS_ZENABLE, D3DZB_FALSE)
        self.buffers: dict[int, object] = {}

    def fill(self, stream: int, data: np.ndarray) -> object:
        raw = np.ascontiguousarray(data).view(np.uint8).reshape(-1)
        vb = self.device.CreateVertexBuffer(raw.nbytes, 0, 0, D3DPOOL_MANAGED)
        vb.Lock(0, 0, 0)[:] = raw
        vb.Unlock()
        self.buffers[stream] = vb
        return vb

    def declare(self, *elements: D3DVERTEXELEMENT9) -> object:
        declaration = self.device.CreateVertexDeclaration([*elements, D3DDECL_END()])
        self.device.SetVertexDeclaration(declaration)
        return declaration

    def bind(self, stream: int, data: np.ndarray, stride: int, offset: int = 0) -> None:
        self.device.SetStreamSource(stream, self.fill(stream, data), offset, stride)

    def draw_quad(self, x: int = SIZE // 2, y: int = SIZE // 2) -> int:
        """Clears, draws the strip of two triangles, and returns pixel (x, y) as 0x00RRGGBB."""
        device = self.device
        device.Clear(0, None, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xFF000000 | BACKGROUND, 1.0, 0)
        device.BeginScene()
        device.DrawPrimitive(D3DPT_TRIANGLESTRIP, 0, 2)
        device.EndScene()
        return self.pixel(x, y)

    def pixel(self, x: int, y: int) -> int:
        rgba = self.device.emu.renderer.read_color(self.device.emu.render_target)
        r, g, b = (int(v) for v in rgba[y, x, :3])
        return (r << 16) | (g << 8) | b


def channels_within(got: int, expected: int, tolerance: int) -> bool:
    """Whether each channel of two 0x00RRGGBB colours differs by at most ``tolerance``."""
    return all(abs(((got >> s) & 255) - ((expected >> s) & 255)) <= tolerance for s in (16, 8, 0))
