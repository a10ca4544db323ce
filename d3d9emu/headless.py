"""Headless conveniences: a ready device in one call, and any rendered image as an RGB array.

Everything here is plain D3D9 underneath (``Direct3DCreate9(D3D_SDK_VERSION).CreateDevice``), so a
device made here behaves exactly like one a ported program makes.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .constants import (
    D3D_SDK_VERSION,
    D3DADAPTER_DEFAULT,
    D3DCREATE_SOFTWARE_VERTEXPROCESSING,
    D3DDEVTYPE_HAL,
    D3DFMT_D24S8,
    D3DFMT_X8R8G8B8,
    D3DSWAPEFFECT_DISCARD,
    TRUE,
)
from .device import Direct3DCreate9, IDirect3DDevice9
from .structs import D3DPRESENT_PARAMETERS


def headless_device(
    width: int = 64,
    height: int = 64,
    backend: str | None = None,
    errors: str = "raise",
    back_buffer_format: int = D3DFMT_X8R8G8B8,
    depth_format: int | None = D3DFMT_D24S8,
) -> IDirect3DDevice9:
    """A windowed device with a ``width`` x ``height`` back buffer and, unless ``depth_format`` is None,
    an automatic depth stencil (D24S8 by default); software vertex processing on the HAL."""
    pp = D3DPRESENT_PARAMETERS(
        Windowed=TRUE,
        SwapEffect=D3DSWAPEFFECT_DISCARD,
        BackBufferWidth=width,
        BackBufferHeight=height,
        BackBufferFormat=back_buffer_format,
        EnableAutoDepthStencil=0 if depth_format is None else 1,
        AutoDepthStencilFormat=0 if depth_format is None else depth_format,
    )
    return Direct3DCreate9(D3D_SDK_VERSION).CreateDevice(
        D3DADAPTER_DEFAULT,
        D3DDEVTYPE_HAL,
        None,
        D3DCREATE_SOFTWARE_VERTEXPROCESSING,
        pp,
        backend=backend,
        errors=errors,
    )


def to_rgb_array(image: Any) -> np.ndarray:
    """An (H, W, 3) uint8 array from a device (its render target), a surface, an array or a PIL image."""
    if hasattr(image, "GetRenderTarget"):
        image = image.GetRenderTarget(0)
    if hasattr(image, "to_array"):
        return np.ascontiguousarray(image.to_array()[:, :, :3])
    if hasattr(image, "convert") and hasattr(image, "mode"):  # a PIL image
        return np.asarray(image.convert("RGB"))
    array = np.asarray(image)
    if array.ndim == 3 and array.shape[2] in (3, 4) and array.dtype == np.uint8:
        return np.ascontiguousarray(array[:, :, :3])
    raise TypeError(
        f"cannot compare {type(image).__name__}: give a device, a surface, an (H, W, 3|4) uint8 "
        "array or a PIL image"
    )
