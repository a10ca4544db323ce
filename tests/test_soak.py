"""Soak: GL objects freed as D3D objects go. Device create/Release cycles, vertex buffers dropped without
Release, index-buffer relocks: the live GL object counts stay flat (the GL backend's census asks GL itself,
glIsBuffer and its kin, so an object leaked anywhere counts)."""

from __future__ import annotations

import gc

import numpy as np
import pytest
from helpers import make_device

from d3d9emu import (
    D3DBACKBUFFER_TYPE_MONO,
    D3DCLEAR_TARGET,
    D3DCULL_NONE,
    D3DFMT_INDEX16,
    D3DFVF_XYZ,
    D3DPOOL_MANAGED,
    D3DPT_TRIANGLELIST,
    D3DRS_CULLMODE,
    D3DRS_LIGHTING,
    FALSE,
    D3DXCreateBox,
    IDirect3DDevice9,
)
from d3d9emu.backends import create_backend
from d3d9emu.backends.reference import ReferenceBackend

needs_gl = pytest.mark.skipif(isinstance(create_backend("gl"), ReferenceBackend),
                              reason="no GL context on this machine")
TRIANGLE = np.array([[0, 0, 0.5], [1, 0, 0.5], [0, 1, 0.5]], np.float32)


def gl_objects(device: IDirect3DDevice9) -> dict[str, int]:
    """The live GL objects of the device's context, after a collection (dropped D3D objects in cycles)."""
    gc.collect()
    counts: dict[str, int] = device.emu.renderer.gl_objects()
    return counts


def device_cycle(release: bool = True) -> None:
    device = make_device(16, 16)
    box = D3DXCreateBox(device, 1.0, 1.0, 1.0, None)
    device.BeginScene()
    box.DrawSubset(0)
    device.EndScene()
    if release:
        device.Release()


def draw_dropped_vertex_buffer(device: IDirect3DDevice9) -> None:
    buffer = device.CreateVertexBuffer(TRIANGLE.nbytes, 0, D3DFVF_XYZ, D3DPOOL_MANAGED, None)
    buffer.Lock(0, 0, 0).view(np.uint8)[:] = TRIANGLE.view(np.uint8).reshape(-1)
    buffer.Unlock()
    device.SetStreamSource(0, buffer, 0, 12)
    device.DrawPrimitive(D3DPT_TRIANGLELIST, 0, 1)
    device.SetStreamSource(0, None, 0, 0)  # the buffer is dropped here, never released


def relock_and_draw(device: IDirect3DDevice9, indices: object, count: int) -> None:
    for i in range(count):
        indices.Lock(0, 0, 0)[:] = (0, 1, 2) if i % 2 else (2, 1, 0)  # type: ignore[attr-defined]
        indices.Unlock()  # type: ignore[attr-defined]
        device.DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, 0, 3, 0, 1)


def scene_device() -> IDirect3DDevice9:
    device = make_device(16, 16)
    device.SetFVF(D3DFVF_XYZ)
    device.BeginScene()
    return device


@needs_gl
def test_device_release_frees_its_gl_objects_over_1000_cycles() -> None:
    device_cycle()  # the program compiled, the backend's scratch framebuffer made
    probe = make_device(8, 8)
    before = gl_objects(probe)
    for _ in range(1000):
        device_cycle()
    assert gl_objects(probe) == before


@needs_gl
def test_devices_dropped_without_release_free_their_gl_objects_when_collected() -> None:
    device_cycle(release=False)
    probe = make_device(8, 8)
    before = gl_objects(probe)
    for _ in range(1000):
        device_cycle(release=False)
    assert gl_objects(probe) == before


@needs_gl
def test_released_device_frees_framebuffer_and_renderbuffers_at_once() -> None:
    probe = make_device(8, 8)
    before = gl_objects(probe)
    device = make_device(32, 32)
    grown = gl_objects(probe)
    added = {kind: grown[kind] - before[kind] for kind in before}
    # the back buffer: a colour texture and a depth renderbuffer in one framebuffer
    assert added == {"buffers": 0, "renderbuffers": 1, "framebuffers": 1, "vertex_arrays": 0, "programs": 0,
                     "textures": 1, "samplers": 0}
    device.Release()
    assert probe.emu.renderer.gl_objects() == before  # no collection needed


@needs_gl
def test_10000_dropped_vertex_buffers_leave_no_gl_buffer() -> None:
    device = scene_device()
    draw_dropped_vertex_buffer(device)
    before = gl_objects(device)
    for _ in range(10_000):
        draw_dropped_vertex_buffer(device)
    assert gl_objects(device) == before


@needs_gl
def test_released_vertex_buffer_frees_its_gl_buffer_and_vertex_arrays_at_once() -> None:
    device = scene_device()
    draw_dropped_vertex_buffer(device)
    before = gl_objects(device)
    buffer = device.CreateVertexBuffer(TRIANGLE.nbytes, 0, D3DFVF_XYZ, D3DPOOL_MANAGED, None)
    device.SetStreamSource(0, buffer, 0, 12)
    device.DrawPrimitive(D3DPT_TRIANGLELIST, 0, 1)
    device.SetStreamSource(0, None, 0, 0)
    drawn = device.emu.renderer.gl_objects()
    added = {kind: drawn[kind] - before[kind] for kind in before}
    assert added == {"buffers": 1, "renderbuffers": 0, "framebuffers": 0, "vertex_arrays": 1, "programs": 0,
                     "textures": 0, "samplers": 0}
    buffer.Release()
    assert device.emu.renderer.gl_objects() == before
    del buffer  # the weak reference's callback finds the GL copy already freed
    assert gl_objects(device) == before


@needs_gl
def test_10000_index_buffer_relocks_reuse_one_gl_buffer_and_one_vertex_array() -> None:
    device = scene_device()
    vertices = device.CreateVertexBuffer(TRIANGLE.nbytes, 0, D3DFVF_XYZ, D3DPOOL_MANAGED, None)
    vertices.Lock(0, 0, 0).view(np.uint8)[:] = TRIANGLE.view(np.uint8).reshape(-1)
    vertices.Unlock()
    indices = device.CreateIndexBuffer(6, 0, D3DFMT_INDEX16, D3DPOOL_MANAGED, None)
    device.SetStreamSource(0, vertices, 0, 12)
    device.SetIndices(indices)
    relock_and_draw(device, indices, 2)
    before = gl_objects(device)
    relock_and_draw(device, indices, 10_000)
    assert gl_objects(device) == before


@needs_gl
def test_relocked_index_buffer_draws_its_new_indices() -> None:
    device = scene_device()
    device.SetRenderState(D3DRS_LIGHTING, FALSE)  # unlit: the vertices' default colour, white
    device.SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE)
    vertices = device.CreateVertexBuffer(2 * TRIANGLE.nbytes, 0, D3DFVF_XYZ, D3DPOOL_MANAGED, None)
    right = TRIANGLE * np.float32([-1, -1, 1])  # the same triangle mirrored into the bottom left quadrant
    vertices.Lock(0, 0, 0).view(np.uint8)[:] = np.concatenate([TRIANGLE, right]).view(np.uint8).reshape(-1)
    vertices.Unlock()
    indices = device.CreateIndexBuffer(6, 0, D3DFMT_INDEX16, D3DPOOL_MANAGED, None)
    device.SetStreamSource(0, vertices, 0, 12)
    device.SetIndices(indices)
    drawn = []
    for triangle in ((0, 1, 2), (3, 4, 5)):
        device.Clear(0, None, D3DCLEAR_TARGET, 0, 1.0, 0)
        indices.Lock(0, 0, 0)[:] = triangle
        indices.Unlock()
        device.DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, 0, 6, 0, 1)
        drawn.append(device.GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO).to_array()[:, :, :3].any(axis=2))
    # top right quadrant first (y up in clip space is the top rows), then bottom left
    assert drawn[0][:8, 8:].sum() > 20 and not drawn[0][8:, :8].any()
    assert drawn[1][8:, :8].sum() > 20 and not drawn[1][:8, 8:].any()
