"""Processes: a child forked after this process made its GL context renders the parent's image on a context
of its own (Mesa's contexts do not survive fork), a spawned child too; a device made before the fork
fails in the child with a D3DError that names the cause. Every pool has a timeout: a hang fails."""

from __future__ import annotations

import multiprocessing
import os
import signal
from typing import Any

import numpy as np
import pytest

from d3d9emu import (
    D3DBACKBUFFER_TYPE_MONO,
    D3DCLEAR_TARGET,
    D3DCLEAR_ZBUFFER,
    D3DCOLOR_XRGB,
    D3DLIGHT9,
    D3DLIGHT_DIRECTIONAL,
    D3DMATERIAL9,
    D3DTS_PROJECTION,
    D3DTS_VIEW,
    D3DX_PI,
    D3DXCOLOR,
    D3DXVECTOR3,
    D3DError,
    D3DXCreateTorus,
    D3DXMatrixLookAtLH,
    D3DXMatrixPerspectiveFovLH,
    IDirect3DDevice9,
)
from d3d9emu.backends import create_backend
from d3d9emu.backends.reference import ReferenceBackend
from d3d9emu.headless import headless_device

TIMEOUT_S = 120
_BACKEND = create_backend("gl")
needs_gl = pytest.mark.skipif(isinstance(_BACKEND, ReferenceBackend), reason="no GL context on this machine")
# a forked child makes its context on a display this process did not use: this process must be on the
# first of them, EGL's device platform
needs_egl_device = pytest.mark.skipif(getattr(getattr(_BACKEND, "gl", None), "display", None) != "egl-device",
                                      reason="this process's GL context is not on EGL's device platform")
_made_before_fork: list[IDirect3DDevice9] = []


def render_torus() -> tuple[str, np.ndarray]:
    """A lit torus on a fresh 48x48 device: the backend's description and the image."""
    device = headless_device(48, 48, "gl")
    material = D3DMATERIAL9()
    material.Diffuse = material.Ambient = D3DXCOLOR(0.9, 0.6, 0.2, 1.0)
    device.SetMaterial(material)
    device.SetLight(0, D3DLIGHT9(Type=D3DLIGHT_DIRECTIONAL, Diffuse=D3DXCOLOR(1, 1, 1, 1),
                                 Direction=D3DXVECTOR3(1, -1, 1)))
    device.LightEnable(0, True)
    device.SetTransform(D3DTS_VIEW, D3DXMatrixLookAtLH(D3DXVECTOR3(0, 2, -4), D3DXVECTOR3(0, 0, 0),
                                                       D3DXVECTOR3(0, 1, 0)))
    device.SetTransform(D3DTS_PROJECTION, D3DXMatrixPerspectiveFovLH(D3DX_PI / 4, 1.0, 1.0, 100.0))
    torus = D3DXCreateTorus(device, 0.4, 1.0, 16, 24, None)
    device.Clear(0, None, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, D3DCOLOR_XRGB(0, 0, 64), 1.0, 0)
    device.BeginScene()
    torus.DrawSubset(0)
    device.EndScene()
    return device.emu.backend, device.GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO).to_array()


def use_parent_device() -> str:
    """What a device made before the fork says when the child clears it."""
    try:
        _made_before_fork[0].Clear(0, None, D3DCLEAR_TARGET, 0, 1.0, 0)
    except D3DError as error:
        return str(error)
    return "no error"


def egl_in_a_grandchild() -> str:
    """This child makes its context, forks, and the grandchild asks for EGL: what it is told."""
    render_torus()
    read, write = os.pipe()
    pid = os.fork()
    if pid == 0:  # the grandchild: plain fork, so it ends with os._exit as multiprocessing's children do
        signal.alarm(TIMEOUT_S)  # a hang ends it
        try:
            message = f"made {create_backend('egl').description}"
        except D3DError as error:
            message = str(error)
        os.write(write, message.encode())
        os._exit(0)
    os.close(write)
    with os.fdopen(read, "rb") as pipe:
        told = pipe.read().decode()
    os.waitpid(pid, 0)
    return told


def in_child(method: str, function: Any) -> Any:
    pool = multiprocessing.get_context(method).Pool(1)
    try:
        return pool.apply_async(function).get(timeout=TIMEOUT_S)
    finally:
        pool.terminate()
        pool.join()


@needs_egl_device
def test_forked_child_renders_the_parents_image() -> None:
    backend, expected = render_torus()  # this process has made its GL context
    assert expected[:, :, :3].any()
    child_backend, image = in_child("fork", render_torus)
    assert child_backend == backend
    np.testing.assert_array_equal(image, expected)


@needs_egl_device
def test_device_made_before_fork_fails_in_the_child_naming_the_cause() -> None:
    _made_before_fork.append(headless_device(8, 8, "gl"))
    try:
        message = in_child("fork", use_parent_device)
    finally:
        _made_before_fork.clear()
    assert message.startswith("IDirect3DDevice9::Clear: this process was forked from process ")
    assert "make devices in this process" in message and '"spawn"' in message


@needs_gl
def test_spawned_child_renders_the_parents_image() -> None:
    backend, expected = render_torus()
    child_backend, image = in_child("spawn", render_torus)
    assert child_backend == backend
    np.testing.assert_array_equal(image, expected)


@needs_egl_device
def test_a_fork_of_a_fork_is_told_why_egl_is_spent() -> None:
    render_torus()
    message = in_child("fork", egl_in_a_grandchild)
    # the parent made its context on EGL's device platform, the child on the surfaceless one
    assert message.startswith("no headless OpenGL 3.3 context could be made (egl-device: its driver state "
                              "was inherited through fork; egl-surfaceless: its driver state was inherited")
    assert "do not survive fork" in message and '"spawn"' in message
