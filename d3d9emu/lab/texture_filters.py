"""Table 3 of the report: texture filtering and mip selection, error against run time.

A checkerboard ground plane seen at a grazing angle is minified by up to a factor of about 60, the case
where the filters trade speed for accuracy. Each filter setting (MINFILTER x MIPFILTER, and ANISOTROPIC)
is drawn on both backends and compared with the exact image: at each pixel, the mean of the texture
(nearest-texel reconstruction, wrapped) over the pixel's square footprint, integrated with 16 x 16 rays
through the same camera in float64. Errors are in 1/255 over RGB on the pixels whose whole footprint
lies on the plane.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np

from ..constants import (
    D3DCULL_NONE,
    D3DFMT_A8R8G8B8,
    D3DFVF_TEX1,
    D3DFVF_XYZ,
    D3DPOOL_MANAGED,
    D3DPT_TRIANGLESTRIP,
    D3DRS_CULLMODE,
    D3DRS_LIGHTING,
    D3DSAMP_MAGFILTER,
    D3DSAMP_MAXANISOTROPY,
    D3DSAMP_MINFILTER,
    D3DSAMP_MIPFILTER,
    D3DTA_TEXTURE,
    D3DTEXF_ANISOTROPIC,
    D3DTEXF_LINEAR,
    D3DTEXF_NONE,
    D3DTEXF_POINT,
    D3DTOP_SELECTARG1,
    D3DTS_PROJECTION,
    D3DTS_VIEW,
    D3DTSS_ALPHAARG1,
    D3DTSS_ALPHAOP,
    D3DTSS_COLORARG1,
    D3DTSS_COLOROP,
)
from ..d3dx.math import D3DXVECTOR3, D3DXMatrixLookAtLH, D3DXMatrixPerspectiveFovLH
from ..structs import to_matrix_array

TEXTURE_SIZE = 256
CHECK = 16  # texels per check
PLANE_HALF_WIDTH = 8.0
PLANE_NEAR, PLANE_FAR = 0.0, 60.0
REPEAT = 8.0  # the texture repeats this often along each side of the plane
EYE = (0.0, 1.0, -1.0)
LOOK_AT = (0.0, 0.0, 6.0)
SUPERSAMPLES = 16

FILTERS: tuple[tuple[str, int, int, int], ...] = (
    ("POINT, no mips", D3DTEXF_POINT, D3DTEXF_NONE, 1),
    ("LINEAR, no mips", D3DTEXF_LINEAR, D3DTEXF_NONE, 1),
    ("POINT, POINT mips", D3DTEXF_POINT, D3DTEXF_POINT, 1),
    ("LINEAR, POINT mips", D3DTEXF_LINEAR, D3DTEXF_POINT, 1),
    ("LINEAR, LINEAR mips (trilinear)", D3DTEXF_LINEAR, D3DTEXF_LINEAR, 1),
    ("ANISOTROPIC 16, LINEAR mips", D3DTEXF_ANISOTROPIC, D3DTEXF_LINEAR, 16),
)
"""(name, MINFILTER, MIPFILTER, MAXANISOTROPY); MAGFILTER is LINEAR throughout."""


def checkerboard() -> np.ndarray:
    """(256, 256) texels of a black and white checkerboard, as 0 / 1 floats."""
    i = np.arange(TEXTURE_SIZE) // CHECK
    return ((i[:, None] + i[None, :]) % 2).astype(np.float64)


def mip_chain(level0: np.ndarray) -> list[np.ndarray]:
    """The box-filtered chain down to 1x1 (what D3DX's default filter gives for power-of-two sizes)."""
    levels = [level0]
    while levels[-1].shape[0] > 1:
        last = levels[-1]
        levels.append(0.25 * (last[0::2, 0::2] + last[1::2, 0::2] + last[0::2, 1::2] + last[1::2, 1::2]))
    return levels


def _plane_vertices() -> np.ndarray:
    """A triangle strip of 4 XYZ|TEX1 vertices: the plane y = 0, texture coordinates over REPEAT tiles."""
    corners = [(-PLANE_HALF_WIDTH, PLANE_FAR), (PLANE_HALF_WIDTH, PLANE_FAR), (-PLANE_HALF_WIDTH, PLANE_NEAR),
               (PLANE_HALF_WIDTH, PLANE_NEAR)]
    rows = [(x, 0.0, z, *_uv(x, z)) for x, z in corners]
    return np.array(rows, dtype=np.float32)


def _uv(x: float | np.ndarray, z: float | np.ndarray) -> tuple[Any, Any]:
    u = (x + PLANE_HALF_WIDTH) / (2 * PLANE_HALF_WIDTH) * REPEAT
    # the same texel size along both axes: REPEAT tiles across the width, as many per width along z
    v = (PLANE_FAR - z) / (2 * PLANE_HALF_WIDTH) * REPEAT
    return u, v


def _matrices(width: int, height: int) -> tuple[Any, Any]:
    view = D3DXMatrixLookAtLH(D3DXVECTOR3(*EYE), D3DXVECTOR3(*LOOK_AT), D3DXVECTOR3(0, 1, 0))
    projection = D3DXMatrixPerspectiveFovLH(math.pi / 4, width / height, 0.1, 100.0)
    return view, projection


def setup(device: Any, minfilter: int, mipfilter: int, anisotropy: int) -> Callable[[Any], None]:
    """Sets the plane's state on ``device``; returns the per-frame draw."""
    target = device.GetRenderTarget(0).GetDesc()
    view, projection = _matrices(target.Width, target.Height)
    device.SetTransform(D3DTS_VIEW, view)
    device.SetTransform(D3DTS_PROJECTION, projection)
    device.SetRenderState(D3DRS_LIGHTING, 0)
    device.SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE)
    levels = mip_chain(checkerboard())
    texture = device.CreateTexture(
        TEXTURE_SIZE, TEXTURE_SIZE, len(levels), 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, None
    )
    for level, texels in enumerate(levels):
        grey = np.round(texels * 255.0).astype(np.uint32)
        argb = 0xFF000000 | (grey << 16) | (grey << 8) | grey
        locked = texture.LockRect(level, None, 0)
        side = texels.shape[0]
        locked.pBits[:side, : 4 * side] = argb.astype("<u4").view(np.uint8).reshape(side, 4 * side)
        texture.UnlockRect(level)
    device.SetTexture(0, texture)
    texture.Release()
    device.SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1)
    device.SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TEXTURE)
    device.SetTextureStageState(0, D3DTSS_ALPHAOP, D3DTOP_SELECTARG1)
    device.SetTextureStageState(0, D3DTSS_ALPHAARG1, D3DTA_TEXTURE)
    device.SetSamplerState(0, D3DSAMP_MAGFILTER, D3DTEXF_LINEAR)
    device.SetSamplerState(0, D3DSAMP_MINFILTER, minfilter)
    device.SetSamplerState(0, D3DSAMP_MIPFILTER, mipfilter)
    device.SetSamplerState(0, D3DSAMP_MAXANISOTROPY, anisotropy)
    vertices = _plane_vertices()
    device.SetFVF(D3DFVF_XYZ | D3DFVF_TEX1)

    def draw(dev: Any) -> None:
        dev.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, vertices, 20)

    return draw


def exact_image(width: int, height: int) -> tuple[np.ndarray, np.ndarray]:
    """(grey (H, W) in [0, 1], mask of pixels whose footprint lies wholly on the plane)."""
    view, projection = (to_matrix_array(m) for m in _matrices(width, height))
    inverse = np.linalg.inv(view @ projection)
    n = SUPERSAMPLES
    offsets = (np.arange(n) + 0.5) / n - 0.5
    total = np.zeros((height, width))
    inside = np.ones((height, width), bool)
    texels = checkerboard()
    ys, xs = np.mgrid[0:height, 0:width].astype(np.float64)
    for dy in offsets:
        for dx in offsets:
            # D3D9 pixel centres are at integer coordinates: pixel (x, y) covers x - 0.5 .. x + 0.5
            ndc_x = (xs + dx) / width * 2.0 - 1.0
            ndc_y = 1.0 - (ys + dy) / height * 2.0
            near = np.stack([ndc_x, ndc_y, np.zeros_like(xs), np.ones_like(xs)], axis=-1) @ inverse
            far = np.stack([ndc_x, ndc_y, np.ones_like(xs), np.ones_like(xs)], axis=-1) @ inverse
            near, far = near[..., :3] / near[..., 3:], far[..., :3] / far[..., 3:]
            direction = far - near
            with np.errstate(divide="ignore", invalid="ignore"):
                t = -near[..., 1] / direction[..., 1]
            hit = near + t[..., None] * direction
            on_plane = (t > 0) & (np.abs(hit[..., 0]) < PLANE_HALF_WIDTH) & (hit[..., 2] > PLANE_NEAR) & (
                hit[..., 2] < PLANE_FAR)
            inside &= on_plane
            u, v = _uv(hit[..., 0], hit[..., 2])
            i = np.floor(np.nan_to_num(v) * TEXTURE_SIZE).astype(np.int64) % TEXTURE_SIZE
            j = np.floor(np.nan_to_num(u) * TEXTURE_SIZE).astype(np.int64) % TEXTURE_SIZE
            total += texels[i, j]
    return total / (n * n), inside


def filter_error(image: np.ndarray, exact: np.ndarray, inside: np.ndarray) -> dict[str, float]:
    """The RGB error (1/255) of ``image`` against the exact grey image, over ``inside``."""
    diff = np.abs(image[:, :, :3].astype(np.float64) - 255.0 * exact[..., None])[inside]
    if diff.size == 0:
        return {"mean_abs": 0.0, "rmse": 0.0, "max_abs": 0.0, "pixels": 0}
    return {
        "mean_abs": float(diff.mean()),
        "rmse": float(np.sqrt(np.mean(diff**2))),
        "max_abs": float(diff.max()),
        "pixels": int(inside.sum()),
    }


def run_table3(
    size: tuple[int, int],
    repeats: dict[str, int],
    make_device: Callable[[int, int, str], Any],
    timed: Callable[[Any, Callable[[Any], None], int], tuple[float, np.ndarray]],
    tick: Callable[[], None],
) -> list[dict[str, Any]]:
    """One row per filter setting and backend: ms per frame and the error against the exact image."""
    width, height = size
    exact, inside = exact_image(width, height)
    rows = []
    for name, minfilter, mipfilter, anisotropy in FILTERS:
        for backend in repeats:
            device = make_device(width, height, backend)
            draw = setup(device, minfilter, mipfilter, anisotropy)
            ms, image = timed(device, draw, repeats[backend])
            device.Release()
            rows.append({"filter": name, "backend": backend, "ms": ms, **filter_error(image, exact, inside)})
            tick()
    return rows


def table3_lines(rows: list[dict[str, Any]], size: tuple[int, int]) -> list[str]:
    lines = [
        "## Table 3: texture filters and mip selection against the exact image",
        "",
        f"{size[0]}x{size[1]} pixels: a {TEXTURE_SIZE}x{TEXTURE_SIZE} checkerboard ({CHECK}-texel checks, "
        f"box-filtered mip chain) on a ground plane seen at a grazing angle, MAGFILTER LINEAR. Error in 1/255"
        f" against the mean of the texture over each pixel's footprint ({SUPERSAMPLES}x{SUPERSAMPLES} rays,"
        " float64), over the pixels wholly on the plane: mean absolute / RMSE, and ms per frame.",
        "",
        "| filter | GL error | GL ms | reference error | reference ms |",
        "| --- | --- | --- | --- | --- |",
    ]
    by = {(r["filter"], r["backend"]): r for r in rows}
    for name, *_ in FILTERS:
        cells = []
        for backend in ("gl", "reference"):
            r = by.get((name, backend))
            if r is None:
                cells += ["n/a", "n/a"]
            else:
                cells += [f"{r['mean_abs']:.2f} / {r['rmse']:.2f}", f"{r['ms']:.2f}"]
        lines.append(f"| {name} | " + " | ".join(cells) + " |")
    return [*lines, ""]
