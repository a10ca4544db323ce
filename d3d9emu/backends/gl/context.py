"""The one place a GL context is made: moderngl on EGL, or OSMesa made current and wrapped."""

from __future__ import annotations

import ctypes
import ctypes.util
import os
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import moderngl

from ...constants import D3DERR_NOTAVAILABLE
from ...errors import D3DError

GL_UNSIGNED_BYTE = 0x1401
PACKAGES_HINT = (
    "install Mesa's EGL (Debian: apt-get install libegl1 libgl1-mesa-dri) "
    "or OSMesa (Debian: apt-get install libosmesa6)"
)


@dataclass
class GLContext:
    ctx: moderngl.Context
    kind: str  # "egl" or "osmesa"
    get_proc: Callable[[bytes], int]
    keepalive: Any = None

    @property
    def description(self) -> str:
        return f"moderngl {self.kind.upper()}: {self.ctx.info['GL_RENDERER']}"


_context: GLContext | None = None


def _egl() -> GLContext:
    ctx = moderngl.create_standalone_context(backend="egl", require=330)
    egl = ctypes.CDLL(ctypes.util.find_library("EGL") or "libEGL.so.1")
    egl.eglGetProcAddress.restype = ctypes.c_void_p
    egl.eglGetProcAddress.argtypes = [ctypes.c_char_p]
    return GLContext(ctx, "egl", lambda name: egl.eglGetProcAddress(name) or 0, egl)


class _OSMesaLoader:
    """Hands moderngl the functions of an OSMesa context current on this thread."""

    def __init__(self) -> None:
        path = ctypes.util.find_library("OSMesa") or "libOSMesa.so.8"
        lib = ctypes.CDLL(path)
        lib.OSMesaCreateContextExt.restype = ctypes.c_void_p
        lib.OSMesaCreateContextExt.argtypes = [
            ctypes.c_uint,
            ctypes.c_int,
            ctypes.c_int,
            ctypes.c_int,
            ctypes.c_void_p,
        ]
        lib.OSMesaCreateContextAttribs.restype = ctypes.c_void_p
        lib.OSMesaCreateContextAttribs.argtypes = [ctypes.POINTER(ctypes.c_int), ctypes.c_void_p]
        lib.OSMesaMakeCurrent.argtypes = [
            ctypes.c_void_p,
            ctypes.c_void_p,
            ctypes.c_uint,
            ctypes.c_int,
            ctypes.c_int,
        ]
        lib.OSMesaGetProcAddress.restype = ctypes.c_void_p
        lib.OSMesaGetProcAddress.argtypes = [ctypes.c_char_p]
        osmesa_format, osmesa_rgba, profile, core, major, minor = 0x22, 0x1908, 0x33, 0x34, 0x36, 0x37
        attribs = (ctypes.c_int * 11)(osmesa_format, osmesa_rgba, profile, core, major, 3, minor, 3, 0, 0, 0)
        handle = lib.OSMesaCreateContextAttribs(attribs, None)
        if not handle:
            raise OSError("OSMesaCreateContextAttribs failed")
        self.buffer = (ctypes.c_ubyte * (4 * 4))()
        if not lib.OSMesaMakeCurrent(handle, self.buffer, GL_UNSIGNED_BYTE, 1, 1):
            raise OSError("OSMesaMakeCurrent failed")
        self.lib = lib
        self.handle = handle

    def load_opengl_function(self, name: str) -> int:
        return int(self.lib.OSMesaGetProcAddress(name.encode()) or 0)

    def release(self) -> None:
        pass


def _osmesa() -> GLContext:
    loader = _OSMesaLoader()
    moderngl.init_context(loader)
    ctx = moderngl.get_context()
    return GLContext(ctx, "osmesa", lambda name: loader.load_opengl_function(name.decode()), loader)


def get_context(kind: str | None = None) -> GLContext:
    """The process's GL context, made on first use (D3D9EMU_BACKEND=egl|osmesa forces one)."""
    global _context
    if _context is not None:
        return _context
    forced = kind or os.environ.get("D3D9EMU_BACKEND", "").lower()
    makers = {"egl": [_egl], "osmesa": [_osmesa]}.get(forced, [_egl, _osmesa])
    failures: list[str] = []
    for make in makers:
        try:
            _context = make()
            return _context
        except Exception as error:  # each failure is reported in the D3DError below
            failures.append(f"{make.__name__.strip('_')}: {error}")
    raise D3DError(
        D3DERR_NOTAVAILABLE,
        "no headless OpenGL 3.3 context could be made (" + "; ".join(failures) + "); " + PACKAGES_HINT,
    )


class GLFunctions:
    """GL entry points moderngl does not wrap (polygon mode, clip control, depth range)."""

    def __init__(self, context: GLContext) -> None:
        def fn(name: str, *argtypes: Any) -> Any:
            address = context.get_proc(name.encode())
            if not address:
                raise D3DError(D3DERR_NOTAVAILABLE, f"the GL driver lacks {name}")
            return ctypes.CFUNCTYPE(None, *argtypes)(address)

        self.polygon_mode = fn("glPolygonMode", ctypes.c_uint, ctypes.c_uint)
        self.clip_control = fn("glClipControl", ctypes.c_uint, ctypes.c_uint)
        self.depth_range = fn("glDepthRange", ctypes.c_double, ctypes.c_double)
        self.read_pixels = fn("glReadPixels", ctypes.c_int, ctypes.c_int, ctypes.c_int, ctypes.c_int,
                              ctypes.c_uint, ctypes.c_uint, ctypes.c_void_p)
        self.pixel_store = fn("glPixelStorei", ctypes.c_uint, ctypes.c_int)
