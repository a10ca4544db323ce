"""The conventions of docs/conventions.md, each with a test that fails if the convention were wrong."""

from __future__ import annotations

import numpy as np
import pytest
from helpers import make_device

from d3d9emu import (
    D3DCLEAR_TARGET,
    D3DCLEAR_ZBUFFER,
    D3DCULL_NONE,
    D3DFOG_LINEAR,
    D3DFVF_DIFFUSE,
    D3DFVF_XYZ,
    D3DFVF_XYZRHW,
    D3DPT_TRIANGLESTRIP,
    D3DRS_CULLMODE,
    D3DRS_FOGCOLOR,
    D3DRS_FOGENABLE,
    D3DRS_FOGEND,
    D3DRS_FOGSTART,
    D3DRS_FOGTABLEMODE,
    D3DRS_LIGHTING,
    D3DTS_PROJECTION,
    D3DTS_VIEW,
    D3DTS_WORLD,
    D3DXVECTOR3,
    F2DW,
    D3DXMatrixLookAtLH,
    D3DXMatrixOrthoLH,
    D3DXMatrixTranslation,
)

BACKENDS = ["gl"]
try:
    from d3d9emu.backends.reference import ReferenceBackend  # noqa: F401

    BACKENDS.append("reference")
except ImportError:
    pass

DIFFUSE_VERTEX = np.dtype([("position", "<f4", (3,)), ("diffuse", "<u4")])
RHW_VERTEX = np.dtype([("position", "<f4", (4,)), ("diffuse", "<u4")])


def _quad(x0: float, y0: float, x1: float, y1: float, z: float, color: int) -> np.ndarray:
    quad = np.zeros(4, DIFFUSE_VERTEX)
    quad["position"] = [(x0, y0, z), (x0, y1, z), (x1, y0, z), (x1, y1, z)]
    quad["diffuse"] = color
    return quad


def _unlit_device(backend: str):
    device = make_device(32, 32, backend=backend)
    device.SetRenderState(D3DRS_LIGHTING, 0)
    device.SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE)
    device.SetFVF(D3DFVF_XYZ | D3DFVF_DIFFUSE)
    device.SetTransform(D3DTS_PROJECTION, D3DXMatrixOrthoLH(2, 2, 0, 1))
    device.Clear(0, None, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xFF000000, 1.0, 0)
    device.BeginScene()
    return device


@pytest.mark.parametrize("backend", BACKENDS)
def test_row_vectors_translation_in_the_fourth_row(backend: str) -> None:
    device = _unlit_device(backend)
    # D3DXMatrixTranslation puts (x, y, z) in _41.._43: with row vectors v * M moves the quad right.
    device.SetTransform(D3DTS_WORLD, D3DXMatrixTranslation(0.5, 0, 0))
    device.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, _quad(-0.25, -0.25, 0.25, 0.25, 0.5, 0xFFFFFFFF), 16)
    device.EndScene()
    pixels = device.GetRenderTarget(0).to_array()
    assert pixels[16, 24, 0] == 255  # x = 0.5 maps to column 24
    assert pixels[16, 12, 0] == 0  # where an untranslated (or transposed) quad would be


@pytest.mark.parametrize("backend", BACKENDS)
def test_left_handed_view_x_right_y_up_z_into_the_screen(backend: str) -> None:
    device = _unlit_device(backend)
    device.SetTransform(D3DTS_VIEW, D3DXMatrixLookAtLH(D3DXVECTOR3(0, 0, -5), D3DXVECTOR3(0, 0, 0),
                                                       D3DXVECTOR3(0, 1, 0)))
    device.SetTransform(D3DTS_PROJECTION, D3DXMatrixOrthoLH(2, 2, 1, 10))
    device.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, _quad(0.2, 0.2, 0.8, 0.8, 0.0, 0xFFFF0000), 16)
    # the same square further away (+z) in green, drawn later: the z test keeps the red one in front
    device.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, _quad(0.2, 0.2, 0.8, 0.8, 1.0, 0xFF00FF00), 16)
    device.EndScene()
    pixels = device.GetRenderTarget(0).to_array()
    assert pixels[8, 24].tolist()[:3] == [255, 0, 0]  # +x right, +y up: the top-right quadrant
    assert pixels[24, 8].tolist()[:3] == [0, 0, 0]


@pytest.mark.parametrize("backend", BACKENDS)
def test_pixel_centres_at_integer_coordinates(backend: str) -> None:
    device = make_device(32, 32, backend=backend)
    device.SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE)
    device.SetFVF(D3DFVF_XYZRHW | D3DFVF_DIFFUSE)
    device.Clear(0, None, D3DCLEAR_TARGET, 0xFF000000, 1.0, 0)
    device.BeginScene()
    quad = np.zeros(4, RHW_VERTEX)
    quad["position"] = [(10.5, 4.5, 0.5, 1), (20.5, 4.5, 0.5, 1), (10.5, 14.5, 0.5, 1), (20.5, 14.5, 0.5, 1)]
    quad["diffuse"] = 0xFFFFFFFF
    device.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, quad, 20)
    device.EndScene()
    covered = device.GetRenderTarget(0).to_array()[:, :, 0] > 0
    columns = np.nonzero(covered.any(axis=0))[0]
    rows = np.nonzero(covered.any(axis=1))[0]
    assert (columns.min(), columns.max()) == (11, 20)  # GL's half-integer centres would give 10..19
    assert (rows.min(), rows.max()) == (5, 14)


@pytest.mark.parametrize("backend", BACKENDS)
def test_d3dcolor_is_aarrggbb(backend: str) -> None:
    device = _unlit_device(backend)
    device.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, _quad(-1, -1, 1, 1, 0.5, 0x80102030), 16)
    device.EndScene()
    pixel = device.GetRenderTarget(0).to_array()[16, 16]
    assert pixel[:3].tolist() == [0x10, 0x20, 0x30]
    device.Clear(0, None, D3DCLEAR_TARGET, 0xFFA0B0C0, 1.0, 0)
    assert device.GetRenderTarget(0).to_array()[3, 3, :3].tolist() == [0xA0, 0xB0, 0xC0]


@pytest.mark.parametrize("backend", BACKENDS)
def test_float_render_states_take_the_float_bits(backend: str) -> None:
    device = _unlit_device(backend)
    device.SetRenderState(D3DRS_FOGENABLE, 1)
    device.SetRenderState(D3DRS_FOGTABLEMODE, D3DFOG_LINEAR)
    device.SetRenderState(D3DRS_FOGCOLOR, 0xFF0000FF)
    device.SetRenderState(D3DRS_FOGSTART, F2DW(0.0))
    device.SetRenderState(D3DRS_FOGEND, F2DW(1.0))
    # orthographic projection: table fog from z; z = 0.75 leaves 25% of the colour
    device.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, _quad(-1, -1, 1, 1, 0.75, 0xFFFFFFFF), 16)
    device.EndScene()
    pixel = device.GetRenderTarget(0).to_array()[16, 16, :3].astype(int)
    assert abs(pixel[0] - 64) <= 1 and abs(pixel[2] - 255) <= 1
