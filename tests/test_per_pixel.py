"""Per-pixel lighting (device.emu.per_pixel_lighting) is the lecture's Phong shading: the normal is
interpolated and normalised at every pixel, whatever D3DRS_NORMALIZENORMALS says."""

from __future__ import annotations

import numpy as np
import pytest

from d3d9emu import (
    D3DCLEAR_TARGET,
    D3DCLEAR_ZBUFFER,
    D3DFVF_NORMAL,
    D3DFVF_XYZ,
    D3DLIGHT9,
    D3DLIGHT_DIRECTIONAL,
    D3DMATERIAL9,
    D3DRS_NORMALIZENORMALS,
    D3DRS_SPECULARENABLE,
    D3DTS_PROJECTION,
    D3DTS_VIEW,
    D3DVECTOR,
    D3DX_PI,
    D3DXCOLOR,
    D3DXVECTOR3,
    D3DXCreateSphere,
    D3DXMatrixLookAtLH,
    D3DXMatrixPerspectiveFovLH,
)
from d3d9emu.headless import headless_device

SIZE = 128


def _sphere(slices: int, per_pixel: bool, normalize: bool = False) -> np.ndarray:
    device = headless_device(SIZE, SIZE, "gl")
    device.emu.per_pixel_lighting = per_pixel
    material = D3DMATERIAL9(Diffuse=D3DXCOLOR(1, 0.2, 0.2, 1), Specular=D3DXCOLOR(1, 1, 1, 1), Power=20.0)
    device.SetMaterial(material)
    white = D3DXCOLOR(1, 1, 1, 1)
    light = D3DLIGHT9(Type=D3DLIGHT_DIRECTIONAL, Diffuse=white, Specular=white)
    light.Direction = D3DVECTOR(1.0, -1.0, 1.0)
    device.SetLight(0, light)
    device.LightEnable(0, True)
    device.SetRenderState(D3DRS_SPECULARENABLE, True)
    device.SetRenderState(D3DRS_NORMALIZENORMALS, normalize)
    eye, at, up = D3DXVECTOR3(0, 0, -3), D3DXVECTOR3(0, 0, 0), D3DXVECTOR3(0, 1, 0)
    device.SetTransform(D3DTS_VIEW, D3DXMatrixLookAtLH(eye, at, up))
    device.SetTransform(D3DTS_PROJECTION, D3DXMatrixPerspectiveFovLH(D3DX_PI / 4, 1.0, 1.0, 10.0))
    sphere = D3DXCreateSphere(device, 1.0, slices, slices // 2, None)
    device.Clear(0, None, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0, 1.0, 0)
    device.BeginScene()
    sphere.DrawSubset(0)
    device.EndScene()
    image = device.GetRenderTarget(0).to_array()[:, :, :3].astype(np.float64)
    device.Release()
    return image


def _mean_error(image: np.ndarray, exact: np.ndarray) -> float:
    covered = (image.sum(axis=2) > 0) & (exact.sum(axis=2) > 0)
    return float(np.abs(image - exact)[covered].mean())


def test_per_pixel_lighting_renormalises_the_normal_without_normalizenormals() -> None:
    """A 10-slice sphere lit per pixel against a 160-slice one lit per vertex with NORMALIZENORMALS (as good
    as exact): measured 4.25/255 mean error, the same as with NORMALIZENORMALS TRUE, against Gouraud's
    15.9/255 (per-pixel lighting without renormalisation was 17.2/255). Asserted: per pixel is at most a
    third of Gouraud's error, and D3DRS_NORMALIZENORMALS changes nothing."""
    exact = _sphere(160, per_pixel=False, normalize=True)
    per_pixel = _sphere(10, per_pixel=True)
    gouraud_error = _mean_error(_sphere(10, per_pixel=False), exact)
    assert _mean_error(per_pixel, exact) < gouraud_error / 3
    assert np.array_equal(per_pixel, _sphere(10, per_pixel=True, normalize=True))


@pytest.mark.parametrize("normalize", [False, True])
def test_the_per_pixel_key_always_normalises(normalize: bool) -> None:
    device = headless_device(8, 8, "reference")
    device.SetFVF(D3DFVF_XYZ | D3DFVF_NORMAL)
    device.LightEnable(0, True)
    device.SetRenderState(D3DRS_NORMALIZENORMALS, normalize)
    device.emu.per_pixel_lighting = True
    assert device.emu.current_key().normalize_normals
    device.emu.per_pixel_lighting = False
    assert device.emu.current_key().normalize_normals is normalize
