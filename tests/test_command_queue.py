"""The command queue (ffp/queue.py) and the batched constants (ffp/constants.complete_pending).

Deferred draws must draw what draws run at their calls draw (the same pixels, exactly), flush at their
named points, and have constants equal bit for bit to ``ConstantsCache.prepare``'s, the singular and
non-affine normal-matrix rules and non-finite matrices included.
"""

from __future__ import annotations

import dataclasses
from typing import Any

import numpy as np
import pytest

import d3d9emu as d3d
from d3d9emu.backends import create_backend
from d3d9emu.backends.reference import ReferenceBackend
from d3d9emu.d3dx import D3DXCreateBox, D3DXMatrixRotationYawPitchRoll, D3DXMatrixTranslation
from d3d9emu.ffp.constants import (
    ConstantsCache,
    FFConstants,
    PendingConstants,
    complete_pending,
    normal_matrices,
    normal_matrix,
)
from d3d9emu.ffp.key import ShaderKey
from d3d9emu.ffp.queue import FlushPoint
from d3d9emu.headless import headless_device
from d3d9emu.state import DeviceState, Feeds

needs_gl = pytest.mark.skipif(
    isinstance(create_backend("gl"), ReferenceBackend), reason="no GL context on this machine"
)

BATCHED_FIELDS = (
    "world_view",
    "world_view_projection",
    "projection",
    "normal_matrix",
    "material_diffuse",
    "material_ambient",
    "material_specular",
    "material_emissive",
    "material_power",
)


def lit_scene(device: d3d.IDirect3DDevice9, draws: int) -> None:
    """``draws`` lit boxes, each with its own material and world matrix, some sharing them."""
    device.SetTransform(d3d.D3DTS_VIEW, D3DXMatrixTranslation(0, 0, 4))
    device.SetTransform(
        d3d.D3DTS_PROJECTION, d3d.D3DMATRIX(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 1, 0, 0, -0.5, 0)
    )
    light = d3d.D3DLIGHT9(Type=d3d.D3DLIGHT_DIRECTIONAL)
    light.Diffuse.r = light.Diffuse.g = light.Diffuse.b = 1.0
    light.Direction.x, light.Direction.y, light.Direction.z = 0.3, -0.5, 1.0
    device.SetLight(0, light)
    device.LightEnable(0, 1)
    device.SetRenderState(d3d.D3DRS_AMBIENT, 0x00202020)
    box = D3DXCreateBox(device, 0.3, 0.3, 0.3, None)
    device.Clear(0, None, d3d.D3DCLEAR_TARGET | d3d.D3DCLEAR_ZBUFFER, 0xFF000040, 1.0, 0)
    device.BeginScene()
    for i in range(draws):
        material = d3d.D3DMATERIAL9()
        material.Diffuse.r, material.Diffuse.g, material.Diffuse.b, material.Diffuse.a = (
            (i % 7) / 7,
            (i % 5) / 5,
            1,
            1,
        )
        material.Ambient.r = 0.5
        if i % 3:
            device.SetMaterial(material)
        world = D3DXMatrixRotationYawPitchRoll(i * 0.3, i * 0.2, 0) * D3DXMatrixTranslation(
            (i % 8) / 4 - 1, (i // 8 % 8) / 4 - 1, (i % 5) * 0.1
        )
        if i % 4:
            device.SetTransform(d3d.D3DTS_WORLD, world)
        box.DrawSubset(0)
    device.EndScene()


def frame(deferred: bool, draws: int = 64) -> tuple[np.ndarray, dict[str, int]]:
    device = headless_device(64, 64, "gl")
    device.emu.deferred = deferred
    lit_scene(device, draws)
    info = device.emu.queue_info()
    return device.GetRenderTarget(0).to_array(), info


@needs_gl
def test_deferred_draws_equal_draws_run_at_their_calls_pixel_for_pixel() -> None:
    deferred, info = frame(True)
    immediate, immediate_info = frame(False)
    np.testing.assert_array_equal(deferred, immediate)  # tolerance 0
    assert info["queued"] == 65 and info["flushed_commands"] == 1  # 64 draws and the clear; creation's clear
    assert immediate_info["queued"] == 0 and immediate_info["immediate"] == 65
    assert len(np.unique(deferred.reshape(-1, deferred.shape[-1]), axis=0)) > 20  # boxes of many colours


@needs_gl
def test_a_read_back_is_a_flush_point_and_the_queue_counts_it() -> None:
    device = headless_device(16, 16, "gl")
    before = device.emu.queue_info()
    device.Clear(0, None, d3d.D3DCLEAR_TARGET, 0xFF112233, 1.0, 0)
    assert device.emu.queue_info()["queued"] == before["queued"] + 1
    pixels = device.GetRenderTarget(0).to_array()  # reads the colour buffer through the backend
    after = device.emu.queue_info()
    assert after["queued"] == 0 and after[FlushPoint.BACKEND.value] >= 1
    assert tuple(pixels[8, 8][:3]) == (0x11, 0x22, 0x33)


@needs_gl
def test_a_lock_of_a_vertex_buffer_runs_the_draws_that_read_it_first() -> None:
    device = headless_device(16, 16, "gl")
    vertices = np.array(
        [
            ((-0.5, -0.5, 0.5, 1.0), 0xFFFF0000),
            ((15.5, -0.5, 0.5, 1.0), 0xFFFF0000),
            ((-0.5, 15.5, 0.5, 1.0), 0xFFFF0000),
        ],
        dtype=[("p", "<f4", (4,)), ("c", "<u4")],
    )
    fvf = d3d.D3DFVF_XYZRHW | d3d.D3DFVF_DIFFUSE
    buffer = device.CreateVertexBuffer(vertices.nbytes, 0, fvf, d3d.D3DPOOL_MANAGED, None)
    buffer.Lock(0, 0, 0)[:] = vertices.view(np.uint8)
    buffer.Unlock()
    device.SetFVF(fvf)
    device.SetStreamSource(0, buffer, 0, vertices.itemsize)
    device.BeginScene()
    device.DrawPrimitive(d3d.D3DPT_TRIANGLELIST, 0, 1)
    locks = device.emu.queue_info()[FlushPoint.LOCK.value]
    buffer.Lock(0, 0, 0)
    assert device.emu.queue_info()[FlushPoint.LOCK.value] == locks + 1
    assert device.emu.queue_info()["queued"] == 0
    buffer.Unlock()
    device.EndScene()


def test_the_reference_backend_runs_each_command_at_its_call() -> None:
    device = headless_device(16, 16, "reference")
    assert device.emu.deferred is False
    device.Clear(0, None, d3d.D3DCLEAR_TARGET, 0xFF000000, 1.0, 0)
    assert device.emu.queue_info()["queued"] == 0


def pending_and_prepared(
    state: DeviceState, draws: list[tuple[np.ndarray, d3d.D3DMATERIAL9]], has_normal: bool
) -> tuple[list[FFConstants], list[FFConstants]]:
    """The constants of each (world, material) draw: batched, and prepared draw by draw."""
    key = ShaderKey(has_normal=has_normal)
    cache = ConstantsCache()
    pending: list[PendingConstants] = []
    prepared: list[FFConstants] = []
    for world, material in draws:
        state.transforms[d3d.D3DTS_WORLD] = world
        state.material = material
        state.changed(Feeds.TRANSFORMS | Feeds.MATERIAL)
        pending.append(cache.pending(state, key))
        prepared.append(cache.prepare(state, key))
    return complete_pending(pending), prepared


def seeded_worlds(count: int) -> list[np.ndarray]:
    rng = np.random.default_rng(14)
    worlds = []
    for n in range(count):
        m = rng.standard_normal((4, 4)) * 10.0 ** rng.integers(-6, 6)
        kind = n % 7
        if kind < 3:
            m[:3, 3], m[3, 3] = 0.0, 1.0  # affine
        elif kind == 3:
            m[1] = 0.0  # singular
            m[:3, 3], m[3, 3] = 0.0, 1.0
        elif kind == 4:
            m[n % 4, (n // 4) % 4] = (np.nan, np.inf, -np.inf, 0.0)[n % 4]
        elif kind == 5:
            m[:, :] = 0.0  # all zero: singular and non-affine
        worlds.append(m.astype(np.float32).astype(np.float64))  # as SetTransform stores them
    return worlds


@pytest.mark.parametrize("has_normal", [True, False])
def test_batched_constants_equal_draw_by_draw_constants_bit_for_bit(has_normal: bool) -> None:
    state = DeviceState(64, 64)
    view = np.eye(4)
    view[:3, :3] = [[0.8, 0.0, -0.6], [0.0, 1.0, 0.0], [0.6, 0.0, 0.8]]
    view[3, :3] = [0.25, -1.0, 3.0]
    state.transforms[d3d.D3DTS_VIEW] = view.astype(np.float32).astype(np.float64)
    materials = []
    for n in range(7):
        material = d3d.D3DMATERIAL9()
        material.Diffuse.r, material.Specular.g, material.Power = n / 7, 1 - n / 7, float(n)
        materials.append(material)
    worlds = seeded_worlds(300)
    draws = [(worlds[n], materials[n % 7]) for n in range(300)]
    draws += [(worlds[5], materials[2])] * 3  # repeated objects share their parts
    with np.errstate(all="ignore"):
        batched, prepared = pending_and_prepared(state, draws, has_normal)
    for one, other in zip(batched, prepared, strict=True):
        for name in BATCHED_FIELDS:
            np.testing.assert_array_equal(getattr(one, name), getattr(other, name), err_msg=name)  # bits
        assert one.parts[1] is other.parts[1] and one.parts[3:] == other.parts[3:]  # the other parts
        assert one.viewport is other.viewport and one.directional is other.directional
    assert batched[-1].parts[0] is batched[-2].parts[0]  # the same world, view and projection: one part
    assert batched[-1].parts[2] is batched[-2].parts[2]


def test_normal_matrices_of_a_batch_equal_each_matrix_alone() -> None:
    worlds = np.array(seeded_worlds(700))
    with np.errstate(all="ignore"):
        batch = normal_matrices(worlds)
        for index, world in enumerate(worlds):
            np.testing.assert_array_equal(batch[index], normal_matrix(world))
    # the rules themselves, by hand: the singular matrix is used as it is; the affine one inverted
    singular = np.diag([2.0, 0.0, 1.0, 1.0])
    np.testing.assert_array_equal(normal_matrix(singular), np.diag([2.0, 0.0, 1.0]))
    np.testing.assert_array_equal(normal_matrix(np.diag([2.0, 4.0, 0.5, 1.0])), np.diag([0.5, 0.25, 2.0]))


@needs_gl
def test_setlight_keeping_the_type_compiles_nothing_new() -> None:
    device = headless_device(16, 16, "gl")
    lit_scene(device, 2)
    key = device.emu.prepared().key
    light = d3d.D3DLIGHT9(Type=d3d.D3DLIGHT_DIRECTIONAL)
    light.Direction.y = -1.0
    device.SetLight(0, light)
    device.LightEnable(0, 1)
    assert device.emu.prepared().key == key
    point = d3d.D3DLIGHT9(Type=d3d.D3DLIGHT_POINT, Range=10.0, Attenuation0=1.0)
    device.SetLight(0, point)
    assert device.emu.prepared().key.point_lights == 1 and device.emu.prepared().key.directional_lights == 0
    device.LightEnable(0, 0)
    assert device.emu.prepared().key.light_count == 0


@pytest.mark.parametrize("backend", ["gl", "reference"])
def test_a_depth_clear_keeps_the_stencil_a_draw_wrote(backend: str) -> None:
    """The known-stencil fast clear must stop once a draw may have written stencil values."""
    device = headless_device(16, 16, backend)
    device.Clear(0, None, d3d.D3DCLEAR_STENCIL, 0, 1.0, 3)
    vertices = np.array(
        [
            ((-0.5, -0.5, 0.5, 1.0), 0xFF00FF00),
            ((7.5, -0.5, 0.5, 1.0), 0xFF00FF00),
            ((-0.5, 15.5, 0.5, 1.0), 0xFF00FF00),
            ((7.5, 15.5, 0.5, 1.0), 0xFF00FF00),
        ],
        dtype=[("p", "<f4", (4,)), ("c", "<u4")],
    )
    device.SetFVF(d3d.D3DFVF_XYZRHW | d3d.D3DFVF_DIFFUSE)
    device.SetRenderState(d3d.D3DRS_STENCILENABLE, 1)
    device.SetRenderState(d3d.D3DRS_STENCILFUNC, d3d.D3DCMP_ALWAYS)
    device.SetRenderState(d3d.D3DRS_STENCILPASS, d3d.D3DSTENCILOP_INCR)
    device.BeginScene()
    device.DrawPrimitiveUP(d3d.D3DPT_TRIANGLESTRIP, 2, vertices, vertices.itemsize)  # left half: 4
    device.EndScene()
    device.Clear(0, None, d3d.D3DCLEAR_TARGET | d3d.D3DCLEAR_ZBUFFER, 0xFF000000, 1.0, 0)
    # draw white where the stencil is 4: the left half only
    device.SetRenderState(d3d.D3DRS_STENCILFUNC, d3d.D3DCMP_EQUAL)
    device.SetRenderState(d3d.D3DRS_STENCILREF, 4)
    device.SetRenderState(d3d.D3DRS_STENCILPASS, d3d.D3DSTENCILOP_KEEP)
    whole = vertices.copy()
    whole["p"][1][0] = whole["p"][3][0] = 15.5
    whole["c"] = 0xFFFFFFFF
    device.BeginScene()
    device.DrawPrimitiveUP(d3d.D3DPT_TRIANGLESTRIP, 2, whole, whole.itemsize)
    device.EndScene()
    pixels = device.GetRenderTarget(0).to_array()
    assert tuple(pixels[8, 3][:3]) == (255, 255, 255)
    assert tuple(pixels[8, 12][:3]) == (0, 0, 0)


@needs_gl
def test_present_runs_the_frame() -> None:
    device = headless_device(16, 16, "gl")
    device.Clear(0, None, d3d.D3DCLEAR_TARGET, 0xFF0000FF, 1.0, 0)
    assert device.emu.queue_info()["queued"] >= 1
    device.Present(None, None, None, None)
    info = device.emu.queue_info()
    assert info["queued"] == 0 and info[FlushPoint.PRESENT.value] == 1


@needs_gl
def test_a_draw_rewriter_changes_what_the_backend_draws_and_none_restores_it() -> None:
    device = headless_device(16, 16, "gl")
    quad = np.array(
        [
            ((-0.5, -0.5, 0.5, 1.0), 0xFF00FF00),
            ((15.5, -0.5, 0.5, 1.0), 0xFF00FF00),
            ((-0.5, 15.5, 0.5, 1.0), 0xFF00FF00),
            ((15.5, 15.5, 0.5, 1.0), 0xFF00FF00),
        ],
        dtype=[("p", "<f4", (4,)), ("c", "<u4")],
    )
    device.SetFVF(d3d.D3DFVF_XYZRHW | d3d.D3DFVF_DIFFUSE)
    culled: list[int] = []

    def cull_everything(call: Any) -> Any:
        culled.append(call.primitive_count)
        return dataclasses.replace(call, primitive_count=0)

    for rewriter, expected in ((cull_everything, (0, 0, 0)), (None, (0, 255, 0))):
        device.emu.draw_rewriter = rewriter
        device.Clear(0, None, d3d.D3DCLEAR_TARGET, 0xFF000000, 1.0, 0)
        device.BeginScene()
        device.DrawPrimitiveUP(d3d.D3DPT_TRIANGLESTRIP, 2, quad, quad.itemsize)
        device.EndScene()
        assert tuple(device.GetRenderTarget(0).to_array()[8, 8][:3]) == expected
    assert culled == [2]


@pytest.mark.parametrize("backend", ["gl", "reference"])
def test_a_repeated_indexed_draw_reads_the_buffers_bound_at_its_call(backend: str) -> None:
    """DrawIndexedPrimitive remembers what it validated for the same arguments and bindings; a rebound
    stream, a rewritten index buffer and a new FVF must still be drawn as they are."""
    device = headless_device(16, 16, backend)
    fvf = d3d.D3DFVF_XYZRHW | d3d.D3DFVF_DIFFUSE
    layout = [("p", "<f4", (4,)), ("c", "<u4")]
    corners = [(-0.5, -0.5), (15.5, -0.5), (-0.5, 15.5), (15.5, 15.5)]
    buffers = []
    for colour in (0xFFFF0000, 0xFF0000FF):
        quad = np.array([((x, y, 0.5, 1.0), colour) for x, y in corners], dtype=layout)
        buffer = device.CreateVertexBuffer(quad.nbytes, 0, fvf, d3d.D3DPOOL_MANAGED, None)
        buffer.Lock(0, 0, 0)[:] = quad.view(np.uint8)
        buffer.Unlock()
        buffers.append(buffer)
    indices = device.CreateIndexBuffer(12, 0, d3d.D3DFMT_INDEX16, d3d.D3DPOOL_MANAGED, None)
    indices.Lock(0, 0, 0).view(np.uint8)[:] = np.array([0, 1, 2, 2, 1, 3], "<u2").view(np.uint8)
    indices.Unlock()
    device.SetFVF(fvf)
    device.SetIndices(indices)
    seen = []
    for buffer, rewrite in ((buffers[0], None), (buffers[1], None), (buffers[1], [0, 1, 2, 0, 0, 0])):
        if rewrite is not None:  # the bottom-right triangle is gone
            indices.Lock(0, 0, 0).view(np.uint8)[:] = np.array(rewrite, "<u2").view(np.uint8)
            indices.Unlock()
        device.SetStreamSource(0, buffer, 0, 20)
        device.Clear(0, None, d3d.D3DCLEAR_TARGET, 0xFF000000, 1.0, 0)
        device.BeginScene()
        device.DrawIndexedPrimitive(d3d.D3DPT_TRIANGLELIST, 0, 0, 4, 0, 2)
        device.EndScene()
        pixels = device.GetRenderTarget(0).to_array()
        seen.append((tuple(pixels[3, 3][:3]), tuple(pixels[12, 12][:3])))
    assert seen == [((255, 0, 0), (255, 0, 0)), ((0, 0, 255), (0, 0, 255)), ((0, 0, 255), (0, 0, 0))]
