"""The two backends side by side, and the one factory that knows both.

``gl``: GLSL generated from the shader key, on a headless moderngl context. ``reference``: the same
equations in float64 numpy. Both implement ``d3d9emu.ffp.drawcall.Backend``.
"""

from __future__ import annotations

import os
import warnings

from ..constants import D3DERR_NOTAVAILABLE
from ..errors import D3DError
from ..ffp.drawcall import Backend
from .reference import ReferenceBackend


def create_backend(name: str | None = None) -> Backend:
    """The backend named ``name`` ("gl", "egl", "osmesa" or "reference"), or D3D9EMU_BACKEND's, or GL.

    Where no GL context can be made the reference backend renders instead, with a one-line warning;
    a forced "egl" or "osmesa" that cannot be made raises D3DError(D3DERR_NOTAVAILABLE) instead.
    """
    choice = (name or os.environ.get("D3D9EMU_BACKEND") or "gl").lower()
    if choice not in ("gl", "egl", "osmesa", "reference"):
        raise ValueError(f'backend must be "gl", "egl", "osmesa" or "reference", not {choice!r}')
    if choice == "reference":
        return ReferenceBackend()
    try:
        from .gl import shared_backend  # moderngl is imported only when GL is asked for

        # One GL backend per process: devices share its context and its program cache.
        return shared_backend(None if choice == "gl" else choice)
    except ImportError as error:
        if choice != "gl":
            raise
        return _fallback(f"the GL backend cannot be imported ({error})")
    except D3DError as error:
        if error.hr != D3DERR_NOTAVAILABLE or choice != "gl":
            raise
        return _fallback(str(error))


def _fallback(reason: str) -> Backend:
    warnings.warn(f"d3d9emu: no GL, rendering with the float64 reference backend: {reason}", stacklevel=3)
    return ReferenceBackend()

