"""Golden scenes of the SDK's first three tutorials: Tutorial 1 "CreateDevice"
(samples/tut01_create_device.py), Tutorial 2 "Vertices" (samples/tut02_vertices.py) and Tutorial 3
"Matrices" (samples/tut03_matrices.py).

Each scene makes the calls the sample's Render makes, with the sample's own data: the vertices are the ones
its InitVB / InitGeometry locks into its vertex buffer (read back from that buffer on d3d9emu), drawn from
memory (DrawPrimitiveUP) with the sample's FVF; Tutorial 3's matrices are set by the sample's own
SetupMatrices, run on the recording device at each frame's timeGetTime().

The samples create their devices without a depth buffer, so D3D9 starts them with D3DRS_ZENABLE
D3DZB_FALSE; the oracle's player always has a D24S8 one, so the scenes turn depth testing off first, and
clear as the samples do: the render target alone.
"""

from __future__ import annotations

import importlib.util
from pathlib import Path
from types import ModuleType

import numpy as np

from d3d9emu import win32
from d3d9emu.constants import (
    D3DCLEAR_TARGET,
    D3DCULL_NONE,
    D3DLOCK_READONLY,
    D3DPT_TRIANGLELIST,
    D3DPT_TRIANGLESTRIP,
    D3DRS_CULLMODE,
    D3DRS_LIGHTING,
    D3DRS_ZENABLE,
    D3DZB_FALSE,
    FALSE,
)
from d3d9emu.scene import ScriptDevice

from .registry import scene

SAMPLES = Path(__file__).resolve().parents[3] / "samples"
BLUE = 0xFF0000FF  # D3DCOLOR_XRGB(0, 0, 255): Tutorials 1 and 2 clear to it
BLACK = 0xFF000000  # D3DCOLOR_XRGB(0, 0, 0): Tutorial 3's
TUT03_TIMES = (0, 150, 400, 600, 875)  # avoiding 250 and 750 ms, where the triangle is edge-on


def load_sample(name: str) -> ModuleType:
    """A fresh copy of samples/NAME.py (its globals are the sample's state)."""
    spec = importlib.util.spec_from_file_location(f"golden_sample_{name}", SAMPLES / f"{name}.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def sample_vertices(name: str, init: str) -> tuple[np.ndarray, int]:
    """The vertices the sample's ``init`` (InitVB or InitGeometry) locks into its vertex buffer, in its
    CUSTOMVERTEX, and its FVF."""
    sample = load_sample(name)
    assert sample.InitD3D((16, 16)) == sample.S_OK and getattr(sample, init)() == sample.S_OK
    locked = sample.g_pVB.Lock(0, 0, D3DLOCK_READONLY)
    vertices = np.frombuffer(locked.tobytes(), dtype=sample.CUSTOMVERTEX).copy()
    sample.g_pVB.Unlock()
    sample.Cleanup()
    return vertices, sample.D3DFVF_CUSTOMVERTEX


def _clear_target(dev: ScriptDevice, color: int) -> None:
    """Render()'s Clear( 0, NULL, D3DCLEAR_TARGET, color, 1.0f, 0 )."""
    dev.Clear(0, None, D3DCLEAR_TARGET, color, 1.0, 0)


def _tut01_frames(dev: ScriptDevice, times: tuple[int, ...]) -> None:
    for t in times:
        _clear_target(dev, BLUE)
        dev.dump(f"t{t:04d}")


@scene(300, 300)
def tut01(dev: ScriptDevice) -> None:
    """The SDK's Tutorial 1 "CreateDevice" at its window size: the back buffer cleared to blue, t = 0, 1 s."""
    _tut01_frames(dev, (0, 1000))


@scene(160, 120)
def tut01_160x120(dev: ScriptDevice) -> None:
    """Tutorial 1 on a 160 x 120 back buffer."""
    _tut01_frames(dev, (0,))


def _tut02_frames(dev: ScriptDevice, times: tuple[int, ...]) -> None:
    vertices, fvf = sample_vertices("tut02_vertices", "InitVB")
    # D3D9: ZENABLE starts D3DZB_FALSE without EnableAutoDepthStencil (D3DRENDERSTATETYPE reference page)
    dev.SetRenderState(D3DRS_ZENABLE, D3DZB_FALSE)
    for t in times:
        _clear_target(dev, BLUE)
        dev.SetFVF(fvf)
        dev.DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, vertices, vertices.dtype.itemsize)
        dev.dump(f"t{t:04d}")


@scene(300, 300)
def tut02(dev: ScriptDevice) -> None:
    """The SDK's Tutorial 2 "Vertices" at its window size: the pretransformed triangle, t = 0, 1000."""
    _tut02_frames(dev, (0, 1000))


@scene(160, 160)
def tut02_160(dev: ScriptDevice) -> None:
    """Tutorial 2 on a 160 x 160 back buffer: the triangle's pixel positions reach past its edges."""
    _tut02_frames(dev, (0,))


@scene(400, 300)
def tut02_400x300(dev: ScriptDevice) -> None:
    """Tutorial 2 on a 400 x 300 back buffer: the same pixels, more blue to the right."""
    _tut02_frames(dev, (0,))


def _tut03_frames(dev: ScriptDevice, times: tuple[int, ...]) -> None:
    sample = load_sample("tut03_matrices")
    vertices, fvf = sample_vertices("tut03_matrices", "InitGeometry")
    # D3D9: as in Tutorial 2, the sample's device has no depth buffer, so depth testing starts off
    dev.SetRenderState(D3DRS_ZENABLE, D3DZB_FALSE)
    dev.SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE)
    dev.SetRenderState(D3DRS_LIGHTING, FALSE)
    sample.g_pd3dDevice = dev  # the sample's SetupMatrices records its SetTransform calls
    for t in times:
        _clear_target(dev, BLACK)
        with win32.simulate(start_ms=t):
            sample.SetupMatrices()
        dev.SetFVF(fvf)
        dev.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 1, vertices, vertices.dtype.itemsize)
        dev.dump(f"t{t:04d}")


@scene(160, 160)
def tut03(dev: ScriptDevice) -> None:
    """The SDK's Tutorial 3 "Matrices": the triangle turning about y, t = 0, 150, 400, 600, 875 ms."""
    _tut03_frames(dev, TUT03_TIMES)


@scene(300, 300)
def tut03_300(dev: ScriptDevice) -> None:
    """Tutorial 3 at the SDK's window size, 300 x 300, t = 0 and 2150 ms."""
    _tut03_frames(dev, (0, 2150))


@scene(400, 300)
def tut03_400x300(dev: ScriptDevice) -> None:
    """Tutorial 3 on a 400 x 300 back buffer (the sample's aspect ratio stays 1: the triangle is wider)."""
    _tut03_frames(dev, (400,))
