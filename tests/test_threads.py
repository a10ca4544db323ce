"""Threads: devices render from any thread. Two threads drawing different scenes at once, their calls
interleaved draw by draw, give the images each scene gives alone; a device made on one thread renders on
another."""

from __future__ import annotations

import threading
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from typing import Any

import numpy as np
from helpers import make_device

from d3d9emu import (
    D3D_SDK_VERSION,
    D3DADAPTER_DEFAULT,
    D3DBACKBUFFER_TYPE_MONO,
    D3DCLEAR_TARGET,
    D3DCLEAR_ZBUFFER,
    D3DCMP_GREATER,
    D3DCOLOR_XRGB,
    D3DCREATE_MULTITHREADED,
    D3DCREATE_SOFTWARE_VERTEXPROCESSING,
    D3DCULL_CW,
    D3DDEVTYPE_HAL,
    D3DFILL_SOLID,
    D3DFILL_WIREFRAME,
    D3DFVF_DIFFUSE,
    D3DFVF_XYZRHW,
    D3DLIGHT_DIRECTIONAL,
    D3DLIGHT_POINT,
    D3DPOOL_MANAGED,
    D3DPRESENT_PARAMETERS,
    D3DPT_TRIANGLELIST,
    D3DRS_AMBIENT,
    D3DRS_CULLMODE,
    D3DRS_FILLMODE,
    D3DRS_LIGHTING,
    D3DRS_ZFUNC,
    D3DSWAPEFFECT_DISCARD,
    D3DX_PI,
    D3DXVECTOR3,
    FALSE,
    TRUE,
    D3DXCreateBox,
    D3DXCreateSphere,
    D3DXMatrixLookAtLH,
    D3DXMatrixPerspectiveFovLH,
    D3DXMatrixTranslation,
    Direct3DCreate9,
    IDirect3DDevice9,
)
from d3d9emu.constants import D3DTS_PROJECTION, D3DTS_VIEW, D3DTS_WORLD
from d3d9emu.scene.kit import make_light, make_material

DRAWS = 16
TIMEOUT_S = 60  # a deadlock fails the test instead of hanging it


def _camera(device: IDirect3DDevice9, aspect: float) -> None:
    device.SetTransform(D3DTS_VIEW, D3DXMatrixLookAtLH(D3DXVECTOR3(0, 3, -6), D3DXVECTOR3(0, 0, 0),
                                                       D3DXVECTOR3(0, 1, 0)))
    device.SetTransform(D3DTS_PROJECTION, D3DXMatrixPerspectiveFovLH(D3DX_PI / 4, aspect, 1.0, 100.0))


def spheres(step: Callable[[], None], device: IDirect3DDevice9 | None = None) -> np.ndarray:
    """48x48: spheres in a row under a directional light, each in its own material."""
    device = device or make_device(48, 48)
    device.SetLight(0, make_light(D3DLIGHT_DIRECTIONAL, diffuse=(1, 1, 1, 1), direction=(1, -1, 1)))
    device.LightEnable(0, True)
    device.SetRenderState(D3DRS_AMBIENT, D3DCOLOR_XRGB(30, 30, 30))
    _camera(device, 1.0)
    sphere = D3DXCreateSphere(device, 0.6, 16, 8, None)
    device.Clear(0, None, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, D3DCOLOR_XRGB(0, 0, 64), 1.0, 0)
    device.BeginScene()
    for i in range(DRAWS):
        colour = (i / DRAWS, 1 - i / DRAWS, 0.5, 1.0)
        device.SetMaterial(make_material(diffuse=colour, ambient=colour))
        device.SetTransform(D3DTS_WORLD, D3DXMatrixTranslation(i / 4 - 2, (i % 3) - 1, i % 2))
        sphere.DrawSubset(0)
        step()
    device.EndScene()
    return device.GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO).to_array()


def boxes(step: Callable[[], None]) -> np.ndarray:
    """40x32: wireframe and solid boxes under a point light, front faces culled, depth test GREATER after
    a clear to 0: the same shader as ``spheres`` for the directional draws, other raster states."""
    device = make_device(40, 32)
    device.SetLight(0, make_light(D3DLIGHT_POINT, diffuse=(1, 0.8, 0.6, 1), position=(0, 2, -2), range_=100,
                                  attenuation=(1, 0, 0)))
    device.LightEnable(0, True)
    device.SetRenderState(D3DRS_CULLMODE, D3DCULL_CW)
    device.SetRenderState(D3DRS_ZFUNC, D3DCMP_GREATER)
    _camera(device, 40 / 32)
    box = D3DXCreateBox(device, 0.8, 0.5, 0.7, None)
    device.Clear(0, None, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, D3DCOLOR_XRGB(40, 0, 0), 0.0, 0)
    device.BeginScene()
    for i in range(DRAWS):
        device.SetRenderState(D3DRS_FILLMODE, D3DFILL_WIREFRAME if i % 3 == 0 else D3DFILL_SOLID)
        colour = (0.3, i / DRAWS, 1 - i / DRAWS, 1.0)
        device.SetMaterial(make_material(diffuse=colour, ambient=colour))
        device.SetTransform(D3DTS_WORLD, D3DXMatrixTranslation(2 - i / 4, i % 2, (i % 4) - 1))
        box.DrawSubset(0)
        step()
    device.EndScene()
    return device.GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO).to_array()


def _alone() -> None:
    pass


def test_two_threads_rendering_at_once_give_the_serial_images() -> None:
    serial = [spheres(_alone), boxes(_alone)]
    # after every draw both threads meet: their calls alternate, draw by draw, on the one GL context
    barrier = threading.Barrier(2, timeout=TIMEOUT_S)
    with ThreadPoolExecutor(2) as pool:
        running = [pool.submit(scene, barrier.wait) for scene in (spheres, boxes)]
        together = [future.result(timeout=TIMEOUT_S) for future in running]
    assert serial[0][:, :, :3].any() and serial[1][:, :, :3].any()
    assert not np.array_equal(serial[0][:32, :40], serial[1])
    for alone, concurrent in zip(serial, together, strict=True):
        np.testing.assert_array_equal(concurrent, alone)


def test_a_device_made_on_one_thread_renders_on_another() -> None:
    expected = spheres(_alone)
    device = make_device(48, 48)
    with ThreadPoolExecutor(1) as pool:
        image = pool.submit(spheres, _alone, device).result(timeout=TIMEOUT_S)
    np.testing.assert_array_equal(image, expected)
    # and back on this thread
    np.testing.assert_array_equal(device.GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO).to_array(), expected)


def test_many_threads_making_devices_at_once_render_alike() -> None:
    expected = spheres(_alone)
    barrier = threading.Barrier(4, timeout=TIMEOUT_S)
    with ThreadPoolExecutor(4) as pool:
        images = [f.result(timeout=TIMEOUT_S) for f in [pool.submit(spheres, barrier.wait) for _ in range(4)]]
    for image in images:
        np.testing.assert_array_equal(image, expected)


def _multithreaded_device() -> Any:
    pp = D3DPRESENT_PARAMETERS(
        Windowed=TRUE, SwapEffect=D3DSWAPEFFECT_DISCARD, BackBufferWidth=16, BackBufferHeight=16
    )
    flags = D3DCREATE_SOFTWARE_VERTEXPROCESSING | D3DCREATE_MULTITHREADED
    return Direct3DCreate9(D3D_SDK_VERSION).CreateDevice(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, None, flags, pp)


class _HoldingDraw:
    """A device observer that keeps the draw it is told of from returning until released."""

    def __init__(self) -> None:
        self.inside = threading.Event()
        self.go_on = threading.Event()

    def on_draw(self, call: Any) -> None:
        self.inside.set()
        assert self.go_on.wait(timeout=30)

    def on_clear(self, rects: Any, color: Any, z: Any) -> None:
        pass


def test_multithreaded_device_serialises_its_calls() -> None:
    """D3DCREATE_MULTITHREADED (the D3DCREATE reference page: the runtime serialises calls): while one thread
    is inside DrawPrimitiveUP, another thread's SetRenderState waits for it; without the flag it does not."""
    for multithreaded in (True, False):
        device = _multithreaded_device() if multithreaded else make_device()
        assert device.serializes_calls is multithreaded
        buffer = device.CreateVertexBuffer(64, 0, 0, D3DPOOL_MANAGED, None)
        assert buffer.serializes_calls is multithreaded  # what the device makes shares its lock
        holding = _HoldingDraw()
        device.emu.observers.append(holding)
        device.SetFVF(D3DFVF_XYZRHW | D3DFVF_DIFFUSE)
        device.SetRenderState(D3DRS_LIGHTING, FALSE)
        triangle = np.zeros(3, dtype=[("p", "<f4", 4), ("c", "<u4")])
        triangle["p"] = [(0, 0, 0.5, 1), (8, 0, 0.5, 1), (0, 8, 0.5, 1)]
        device.BeginScene()
        drawing = threading.Thread(target=device.DrawPrimitiveUP, args=(D3DPT_TRIANGLELIST, 1, triangle, 20))
        drawing.start()
        assert holding.inside.wait(timeout=30)
        setting = threading.Thread(target=device.SetRenderState, args=(D3DRS_AMBIENT, 0xFF102030))
        setting.start()
        setting.join(timeout=0.5)
        assert setting.is_alive() is multithreaded  # waiting for the draw only on a multithreaded device
        holding.go_on.set()
        drawing.join(timeout=30)
        setting.join(timeout=30)
        assert not drawing.is_alive() and not setting.is_alive()
        assert device.GetRenderState(D3DRS_AMBIENT) == 0xFF102030
        device.EndScene()
        device.Release()
