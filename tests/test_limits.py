"""Limits: no draw and no render target takes more memory than it needs, and what truly does not fit fails at
once with a D3DError naming the size (issue 10, items 4 and 8).

- A draw hands the backend only the vertex bytes that exist: a huge stride with one vertex is a few bytes
  (it took 4.2 GB on GL), a stride D3D9 could not copy is D3DERR_OUTOFVIDEOMEMORY, as on the oracle.
- The reference backend draws a bounded chunk of primitives at a time and merges each batch of fragments as
  it comes, so its memory stays flat however large the draw (a 1M-triangle draw passed 16 GB), with the
  image unchanged bit for bit; a target or a draw larger than the memory available (or than
  $D3D9EMU_MEMORY_LIMIT) is D3DError(E_OUTOFMEMORY) before anything is allocated.

No test here allocates more than a few megabytes.
"""

from __future__ import annotations

import importlib
import json
import os
import subprocess
import sys
import textwrap
import tracemalloc
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from helpers import make_device
from test_validation import BACKENDS, CRASHED, Scene, oracle

from d3d9emu import (
    D3D_OK,
    D3DBLEND_INVSRCALPHA,
    D3DBLEND_SRCALPHA,
    D3DCLEAR_TARGET,
    D3DCLEAR_ZBUFFER,
    D3DCMP_LESSEQUAL,
    D3DCULL_NONE,
    D3DERR_OUTOFVIDEOMEMORY,
    D3DFILL_SOLID,
    D3DFILL_WIREFRAME,
    D3DFMT_INDEX16,
    D3DFMT_INDEX32,
    D3DFMT_X8R8G8B8,
    D3DFVF_DIFFUSE,
    D3DFVF_NORMAL,
    D3DFVF_XYZ,
    D3DLIGHT9,
    D3DLIGHT_POINT,
    D3DMATERIAL9,
    D3DPOOL_SYSTEMMEM,
    D3DPT_LINELIST,
    D3DPT_LINESTRIP,
    D3DPT_POINTLIST,
    D3DPT_TRIANGLEFAN,
    D3DPT_TRIANGLELIST,
    D3DPT_TRIANGLESTRIP,
    D3DRS_ALPHABLENDENABLE,
    D3DRS_CULLMODE,
    D3DRS_DESTBLEND,
    D3DRS_FILLMODE,
    D3DRS_LIGHTING,
    D3DRS_SHADEMODE,
    D3DRS_SRCBLEND,
    D3DRS_ZFUNC,
    D3DSHADE_FLAT,
    D3DSHADE_GOURAUD,
    E_OUTOFMEMORY,
    FALSE,
    TRUE,
    D3DError,
    IDirect3DDevice9,
)
from d3d9emu import device as device_module
from d3d9emu.backends.reference import backend as reference_backend
from d3d9emu.backends.reference import memory as reference_memory
from d3d9emu.backends.reference import raster as reference_raster

# The package exports the function rasterise under the module's name.
reference_rasterise = importlib.import_module("d3d9emu.backends.reference.rasterise")
ROOT = Path(__file__).resolve().parent.parent
POINT = np.array([0.0, 0.0, 0.5], dtype=np.float32)  # the centre pixel's, XYZ


def point_device(backend: str, errors: str = "raise") -> IDirect3DDevice9:
    device = make_device(16, 16, errors=errors, backend=backend)
    device.SetRenderState(D3DRS_LIGHTING, FALSE)
    device.SetFVF(D3DFVF_XYZ)
    device.BeginScene()
    return device


# --- strides D3D9 cannot copy, strides no backend binds ------------------------------------------------
@pytest.mark.parametrize("backend", BACKENDS)
def test_a_stride_d3d9_cannot_copy_is_out_of_video_memory_at_once(backend: str) -> None:
    """DrawPrimitiveUP(POINTLIST, 1, 12 bytes, 0xFFFFFFFF): D3D9 copies 1 x 0xFFFFFFFF bytes first and the
    oracle returns D3DERR_OUTOFVIDEOMEMORY (dpup_stride_max_one_point); d3d9emu returns it at once, naming
    the size (it returned D3D_OK after 7-14 s and 4.2 GB on GL), and changes nothing."""
    assert oracle("dpup_stride_max_one_point") == D3DERR_OUTOFVIDEOMEMORY
    scene = Scene(backend=backend)
    before = scene.snapshot()
    with pytest.raises(D3DError, match="4294967295 bytes") as error:
        scene.device.DrawPrimitiveUP(D3DPT_POINTLIST, 1, np.zeros(3, np.float32), 0xFFFFFFFF)
    assert error.value.hr == D3DERR_OUTOFVIDEOMEMORY
    assert scene.snapshot() == before
    returning = Scene(errors="return", backend=backend)
    result = returning.device.DrawPrimitiveUP(D3DPT_POINTLIST, 1, np.zeros(3, np.float32), 0xFFFFFFFF)
    assert result == D3DERR_OUTOFVIDEOMEMORY


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("stride", [4096, 0x7FFFFFFF])
def test_one_vertex_of_a_huge_stride_draws_that_vertex(backend: str, stride: int) -> None:
    """One point of stride 4096 or 0x7FFFFFFF: only its 12 bytes are read. D3D_OK on the oracle for 4096
    (dpup_stride_4096_one_point); at 0x7FFFFFFF Wine copies 2 GiB from the 12-byte array and crashes
    (dpup_stride_huge_one_point); d3d9emu draws the point, as with a stride of 12."""
    assert oracle("dpup_stride_4096_one_point") == D3D_OK and "dpup_stride_huge_one_point" in CRASHED
    device = point_device(backend)
    assert device.DrawPrimitiveUP(D3DPT_POINTLIST, 1, POINT, 12) == D3D_OK
    expected = device.GetRenderTarget(0).to_array()
    assert np.count_nonzero(expected[:, :, 0]) == 1
    device.Clear(0, None, D3DCLEAR_TARGET, 0xFF000000, 1.0, 0)
    assert device.DrawPrimitiveUP(D3DPT_POINTLIST, 1, POINT, stride) == D3D_OK
    assert np.array_equal(device.GetRenderTarget(0).to_array(), expected)


@pytest.mark.parametrize("backend", BACKENDS)
def test_vertices_of_a_stride_no_backend_binds_are_drawn(backend: str) -> None:
    """Two points 5000 bytes apart in a vertex buffer and in user memory (wider than GL's 2048-byte attribute
    stride) draw as the same two points side by side."""
    device = point_device(backend)
    data = np.zeros(5000 + 12, dtype=np.uint8)
    data[:12] = np.array([-0.5, 0.0, 0.5], np.float32).view(np.uint8)
    data[5000:] = np.array([0.5, 0.0, 0.5], np.float32).view(np.uint8)
    whole = np.concatenate([data[:12], data[5000:]])
    assert device.DrawPrimitiveUP(D3DPT_POINTLIST, 2, whole, 12) == D3D_OK
    expected = device.GetRenderTarget(0).to_array()
    assert np.count_nonzero(expected[:, :, 0]) == 2
    for draw in ("up", "buffer"):
        device.Clear(0, None, D3DCLEAR_TARGET, 0xFF000000, 1.0, 0)
        if draw == "up":
            assert device.DrawPrimitiveUP(D3DPT_POINTLIST, 2, data, 5000) == D3D_OK
        else:
            vb = device.CreateVertexBuffer(data.nbytes, 0, D3DFVF_XYZ, 1, None)
            vb.Lock(0, 0, 0).view(np.uint8)[:] = data
            vb.Unlock()
            device.SetStreamSource(0, vb, 0, 5000)
            assert device.DrawPrimitive(D3DPT_POINTLIST, 0, 2) == D3D_OK
        assert np.array_equal(device.GetRenderTarget(0).to_array(), expected), draw


@pytest.mark.parametrize("backend", BACKENDS)
def test_a_stride_0_stream_of_many_vertices_is_bounded(backend: str) -> None:
    """Stride 0 reads vertex 0 for every vertex: 2^32 - 1 points of it would be 48 GiB laid out whole, which
    is D3DERR_OUTOFVIDEOMEMORY naming the size, before anything is allocated."""
    device = point_device(backend)
    vb = device.CreateVertexBuffer(12, 0, D3DFVF_XYZ, 1, None)
    device.SetStreamSource(0, vb, 0, 0)
    with pytest.raises(D3DError, match=f"{0xFFFFFFFF * 12} bytes") as error:
        device.DrawPrimitive(D3DPT_POINTLIST, 0, 0xFFFFFFFF)
    assert error.value.hr == D3DERR_OUTOFVIDEOMEMORY


MEASURE = textwrap.dedent(
    """
    import json, resource, sys
    import numpy as np
    sys.path.insert(0, "tests")
    from helpers import make_device
    from d3d9emu import D3DFVF_XYZ, D3DPT_POINTLIST, D3DRS_LIGHTING
    peaks = {}
    for backend in ("gl", "reference"):
        device = make_device(16, 16, backend=backend)
        device.SetRenderState(D3DRS_LIGHTING, 0)
        device.SetFVF(D3DFVF_XYZ)
        device.BeginScene()
        before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
        assert device.DrawPrimitiveUP(D3DPT_POINTLIST, 1, np.zeros(3, np.float32), 0x7FFFFFFF) == 0
        peaks[backend] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - before
    print(json.dumps(peaks))
    """
)


def test_a_huge_stride_draw_takes_no_memory() -> None:
    """The peak RSS a one-vertex draw of stride 0x7FFFFFFF adds, in a fresh process: under 64 MB on both
    backends (it was 4.2 GB on GL, for a stride of 0xFFFFFFFF)."""
    run = subprocess.run(
        [sys.executable, "-c", MEASURE], cwd=ROOT, capture_output=True, text=True, timeout=120, check=True
    )
    peaks = json.loads(run.stdout.splitlines()[-1])
    assert set(peaks) == {"gl", "reference"}
    assert all(kilobytes < 64 * 1024 for kilobytes in peaks.values()), peaks


# --- the reference backend's memory --------------------------------------------------------------------
def test_a_reference_target_larger_than_the_memory_available_is_e_outofmemory(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    """A 16384x16384 reference back buffer needs 3 GiB for its colour (RGBA8, int64 primitive ids) and
    2.25 GiB for its depth and stencil: with 1 GiB available CreateDevice fails at once with E_OUTOFMEMORY
    naming the size (it died of a bare MemoryError after a minute), and returns it on an errors="return"
    device; with 512 KiB a 256x256 colour buffer (768 KiB) does not fit."""
    monkeypatch.setenv(reference_memory.LIMIT_VARIABLE, str(1 << 30))
    with pytest.raises(
        D3DError, match="16384x16384 reference colour buffer .* needs 3221225472 bytes"
    ) as error:
        make_device(16384, 16384, backend="reference")
    assert error.value.hr == E_OUTOFMEMORY
    assert make_device(16384, 16384, backend="reference", errors="return") == E_OUTOFMEMORY
    monkeypatch.setenv(reference_memory.LIMIT_VARIABLE, str(1 << 19))
    with pytest.raises(D3DError, match=f"needs {256 * 256 * 12} bytes; 524288 bytes are available"):
        make_device(256, 256, backend="reference")
    monkeypatch.setenv(reference_memory.LIMIT_VARIABLE, str(2 << 20))
    make_device(256, 256, backend="reference").Release()


def triangles(count: int, seed: int = 0) -> np.ndarray:
    """``count`` small random XYZ|DIFFUSE triangles over the screen, of random colours."""
    rng = np.random.default_rng(seed)
    vertices = np.zeros(3 * count, dtype=[("p", "<f4", 3), ("c", "<u4")])
    centres = rng.uniform(-1, 1, (count, 1, 2))
    vertices["p"][:, :2] = (centres + rng.uniform(-0.05, 0.05, (count, 3, 2))).reshape(-1, 2)
    vertices["p"][:, 2] = rng.uniform(0.1, 0.9, 3 * count)
    vertices["c"] = rng.integers(0, 2**32, 3 * count, dtype=np.uint32)
    return vertices


def triangle_device(errors: str = "raise") -> IDirect3DDevice9:
    device = make_device(errors=errors, backend="reference")
    device.SetFVF(D3DFVF_XYZ | D3DFVF_DIFFUSE)
    device.SetRenderState(D3DRS_LIGHTING, FALSE)
    device.SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE)
    device.BeginScene()
    return device


def test_a_reference_draw_larger_than_the_memory_available_is_e_outofmemory(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    """A draw whose working set exceeds the memory available fails before drawing anything, with
    E_OUTOFMEMORY naming the size, and changes nothing (stream 0 stays bound, no pixel moves)."""
    device = triangle_device()
    data = triangles(2000)
    vb = device.CreateVertexBuffer(data.nbytes, 0, D3DFVF_XYZ | D3DFVF_DIFFUSE, 1, None)
    vb.Lock(0, 0, 0).view(np.uint8)[:] = data.view(np.uint8)
    vb.Unlock()
    device.SetStreamSource(0, vb, 0, 16)
    before = (device.emu.snapshot(), device.GetRenderTarget(0).to_array().tobytes())
    monkeypatch.setenv(reference_memory.LIMIT_VARIABLE, str(1 << 20))
    with pytest.raises(D3DError, match=r"a reference draw of 2000 primitives needs \d+ bytes") as error:
        device.DrawPrimitiveUP(D3DPT_TRIANGLELIST, 2000, data, 16)
    assert error.value.hr == E_OUTOFMEMORY
    with pytest.raises(D3DError, match="2000 primitives"):
        device.DrawPrimitive(D3DPT_TRIANGLELIST, 0, 2000)
    assert (device.emu.snapshot(), device.GetRenderTarget(0).to_array().tobytes()) == before
    monkeypatch.delenv(reference_memory.LIMIT_VARIABLE)
    assert device.DrawPrimitive(D3DPT_TRIANGLELIST, 0, 2000) == D3D_OK


def small_chunks(monkeypatch: pytest.MonkeyPatch, primitives: int, pixels: int) -> None:
    monkeypatch.setattr(reference_backend, "PRIMITIVES_PER_CHUNK", primitives)
    monkeypatch.setattr(reference_raster, "CHUNK", pixels)
    monkeypatch.setattr(reference_rasterise, "CHUNK", pixels)


def test_a_reference_draw_takes_flat_memory_however_many_primitives(monkeypatch: pytest.MonkeyPatch) -> None:
    """The numpy memory a draw takes at its peak (tracemalloc) does not grow with its primitives beyond the
    data given: 16,000 triangles take less than 1.5 times what 2,000 take, a chunk at a time (drawn whole,
    they took 8 times as much)."""
    small_chunks(monkeypatch, 512, 1 << 13)
    peaks = []
    for count in (2000, 16000):
        device = triangle_device()
        data = triangles(count)
        tracemalloc.start()
        assert device.DrawPrimitiveUP(D3DPT_TRIANGLELIST, count, data, 16) == D3D_OK
        peaks.append(tracemalloc.get_traced_memory()[1])
        tracemalloc.stop()
    assert peaks[1] < 1.5 * peaks[0], peaks


def varied_draws(device: IDirect3DDevice9, seed: int) -> None:
    """Lit and unlit, flat and Gouraud, blended and depth-tested draws of every primitive type, indexed and
    not, some crossing the near plane and the guard band (clipped), some in wireframe."""
    rng = np.random.default_rng(seed)
    light = D3DLIGHT9(Type=D3DLIGHT_POINT, Range=100.0, Attenuation0=1.0)
    light.Diffuse.r = light.Diffuse.g = light.Diffuse.b = 1.0
    light.Position.z = -2.0
    device.SetLight(0, light)
    device.LightEnable(0, TRUE)
    material = D3DMATERIAL9()
    material.Diffuse.r, material.Diffuse.g, material.Diffuse.a = 1.0, 0.5, 0.6
    device.SetMaterial(material)
    device.SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE)
    device.SetRenderState(D3DRS_ZFUNC, D3DCMP_LESSEQUAL)
    device.SetRenderState(D3DRS_SRCBLEND, D3DBLEND_SRCALPHA)
    device.SetRenderState(D3DRS_DESTBLEND, D3DBLEND_INVSRCALPHA)
    lit = np.zeros(60, dtype=[("p", "<f4", 3), ("n", "<f4", 3)])
    lit["p"] = rng.uniform(-1.4, 1.4, (60, 3)) * [1, 1, 0.8] + [0, 0, 0.3]
    lit["n"] = rng.normal(size=(60, 3))
    unlit = triangles(20, seed)
    device.BeginScene()
    for index, primitive in enumerate(
        (
            D3DPT_TRIANGLELIST,
            D3DPT_TRIANGLESTRIP,
            D3DPT_TRIANGLEFAN,
            D3DPT_LINELIST,
            D3DPT_LINESTRIP,
            D3DPT_POINTLIST,
        )
    ):
        device.SetRenderState(D3DRS_SHADEMODE, D3DSHADE_FLAT if index % 2 else D3DSHADE_GOURAUD)
        device.SetRenderState(D3DRS_ALPHABLENDENABLE, TRUE if index % 3 == 0 else FALSE)
        device.SetRenderState(D3DRS_FILLMODE, D3DFILL_WIREFRAME if index == 1 else D3DFILL_SOLID)
        device.SetRenderState(D3DRS_LIGHTING, TRUE)
        device.SetFVF(D3DFVF_XYZ | D3DFVF_NORMAL)
        count = {D3DPT_TRIANGLELIST: 20, D3DPT_LINELIST: 30, D3DPT_POINTLIST: 60}.get(primitive, 29)
        count = count - 1 if primitive == D3DPT_LINESTRIP else count
        device.DrawPrimitiveUP(primitive, count, lit, 24)
        indices = rng.integers(0, 60, 3 * 20).astype(np.uint16 if index % 2 else np.uint32)
        fmt = D3DFMT_INDEX16 if index % 2 else D3DFMT_INDEX32
        device.DrawIndexedPrimitiveUP(primitive, 0, 60, min(count, 20), indices, fmt, lit, 24)
        device.SetRenderState(D3DRS_LIGHTING, FALSE)
        device.SetFVF(D3DFVF_XYZ | D3DFVF_DIFFUSE)
        device.DrawPrimitiveUP(primitive, min(count, 20), unlit, 16)
    device.EndScene()


def test_chunked_reference_draws_equal_whole_draws_bit_for_bit(monkeypatch: pytest.MonkeyPatch) -> None:
    """The reference backend's chunks (of primitives, and of candidate pixels) change no bit of the colour,
    depth and primitive-id buffers: tiny chunks (5 primitives, 1000 candidate pixels) against chunks larger
    than the draws, on varied draws."""
    targets: list[Any] = []
    for primitives, pixels in ((1 << 20, 1 << 22), (5, 1000)):
        small_chunks(monkeypatch, primitives, pixels)
        device = make_device(backend="reference")
        device.Clear(0, None, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xFF102030, 1.0, 0)
        for seed in range(2):
            varied_draws(device, seed)
        targets.append(device.emu.render_target)
    whole, chunked = targets
    assert whole.color[:, :, :3].any() and np.count_nonzero(whole.primitive >= 0) > 500
    assert np.array_equal(whole.color, chunked.color)
    assert np.array_equal(whole.depth, chunked.depth)
    assert np.array_equal(whole.primitive, chunked.primitive)


def test_the_memory_limit_variable_must_be_a_number(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv(reference_memory.LIMIT_VARIABLE, "lots")
    with pytest.raises(ValueError, match="D3D9EMU_MEMORY_LIMIT must be a number of bytes"):
        make_device(2048, 2048, backend="reference")
    assert os.environ[reference_memory.LIMIT_VARIABLE] == "lots"


def test_a_memory_error_on_the_way_is_e_outofmemory_naming_the_size(monkeypatch: pytest.MonkeyPatch) -> None:
    """Where the estimate let a request through and numpy still runs out, the MemoryError comes back as
    E_OUTOFMEMORY naming the size: for a reference draw and for CreateOffscreenPlainSurface."""
    device = triangle_device()

    def exhausted(*args: Any) -> Any:
        raise MemoryError

    monkeypatch.setattr(reference_backend, "primitive_chunks", exhausted)
    with pytest.raises(D3DError, match=r"a reference draw of 10 primitives needs \d+ bytes") as error:
        device.DrawPrimitiveUP(D3DPT_TRIANGLELIST, 10, triangles(10), 16)
    assert error.value.hr == E_OUTOFMEMORY
    monkeypatch.setattr(device_module, "IDirect3DSurface9", exhausted)
    with pytest.raises(D3DError, match=f"a 4096x4096 surface needs {4096 * 4096 * 4} bytes") as error:
        device.CreateOffscreenPlainSurface(4096, 4096, D3DFMT_X8R8G8B8, D3DPOOL_SYSTEMMEM, None)
    assert error.value.hr == E_OUTOFMEMORY
