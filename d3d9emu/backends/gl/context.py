"""The one place a GL context is made (moderngl on EGL, or OSMesa), and the rules of its use.

Threads: the process has one context, current on one thread at a time. ``with context:`` takes its
lock and makes it current on the calling thread; every GL call of the backend runs inside one, so
devices work from any thread. An EGL context current on one thread cannot be made current on another
until the first releases it, so while other threads exist it is released when the outermost ``with``
ends (without the implicit flush, where EGL_KHR_context_flush_control allows). While the process has
one thread it stays current between calls, which saves the release and the next bind (about 5 us a
draw); starting a thread (the audit events ``_thread.start_new_thread`` and ``start_joinable_thread``,
raised on the starting thread before the new one runs, from Python 3.12 on; before 3.12 the context is
always released) releases it first. OSMesa lets a context move between threads without a
release: it is made current again only when another thread takes over.

Processes: Mesa's GL does not survive fork (the driver's rasteriser threads stay in the parent: the
child hangs at its first draw). A forked child therefore drops the context it inherited (devices made
before the fork raise D3DError) and makes its own on a display no process it was forked from used:
EGL's device platform, then EGL's surfaceless platform, then OSMesa. A child made by a plain
``os.fork()`` that ends by returning from Python (not by ``os._exit``, as multiprocessing's children
end) still hangs in Mesa's exit handler, which joins the parent's shader-cache thread;
MESA_SHADER_CACHE_DISABLE=true in the parent avoids that.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import os
import sys
import threading
from collections.abc import Callable
from typing import Any, Protocol

import moderngl

from ...constants import D3DERR_NOTAVAILABLE
from ...errors import D3DError
from ...interface import fail

GL_UNSIGNED_BYTE = 0x1401
PACKAGES_HINT = (
    "install Mesa's EGL (Debian: apt-get install libegl1 libgl1-mesa-dri) "
    "or OSMesa (Debian: apt-get install libosmesa6)"
)
FORK_HINT = (
    "Mesa's GL contexts do not survive fork: start worker processes with multiprocessing's "
    '"spawn" or "forkserver" method, or make the first device only in the children'
)

EGL_NONE, EGL_SUCCESS, EGL_BAD_ACCESS, EGL_EXTENSIONS = 0x3038, 0x3000, 0x3002, 0x3055
EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_OPENGL_API = 0x3040, 0x0008, 0x30A2
EGL_SURFACE_TYPE, EGL_PBUFFER_BIT = 0x3033, 0x0001
EGL_CONTEXT_MAJOR_VERSION, EGL_CONTEXT_MINOR_VERSION = 0x3098, 0x30FB
EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT = 0x30FD, 0x1
EGL_CONTEXT_RELEASE_BEHAVIOR_KHR, EGL_CONTEXT_RELEASE_BEHAVIOR_NONE_KHR = 0x2097, 0
EGL_PLATFORM_DEVICE_EXT, EGL_PLATFORM_SURFACELESS_MESA = 0x313F, 0x31DD


class Binding(Protocol):
    """How a context is made current on the calling thread and released again."""

    sticky: bool  # True: stays usable on a thread until another thread binds it (no release needed)

    def bind(self) -> int:
        """Makes the context current on this thread; 0 on success, else the platform's error code."""

    def unbind(self) -> None: ...


class GLContext:
    """A moderngl context, its lock, and its binding to the calling thread (``with context: ...``)."""

    def __init__(self, ctx: moderngl.Context, kind: str, display: str, get_proc: Callable[[bytes], int],
                 binding: Binding) -> None:
        self.ctx = ctx
        self.kind = kind  # "egl" or "osmesa"
        self.display = display  # "egl-device", "egl-surfaceless" or "osmesa"
        self.get_proc = get_proc
        self.binding = binding
        self.backend: Any = None  # the one GLBackend that renders with this context
        self.abandoned: str | None = None  # why this context may no longer be used (a fork)
        self._lock = threading.RLock()
        self._depth = 0
        self._thread: int | None = None  # the thread the context is current on (None: released)
        # other threads may use the context: release it after each use (bindings that are not sticky)
        self._shared = threading.active_count() > 1 or not watching_thread_starts()

    @property
    def description(self) -> str:
        with self:
            return f"moderngl {self.kind.upper()}: {self.ctx.info['GL_RENDERER']}"

    def __enter__(self) -> moderngl.Context:
        self._lock.acquire()
        if self._depth == 0:
            try:
                self._bind()
            except BaseException:
                self._lock.release()
                raise
        self._depth += 1
        return self.ctx

    def __exit__(self, *exc: object) -> None:
        self._depth -= 1
        if self._depth == 0 and self._shared and not self.binding.sticky:
            if watching_thread_starts() and threading.active_count() == 1:
                self._shared = False  # the other threads have ended: it may stay current here
            else:
                self.binding.unbind()
                self._thread = None
        self._lock.release()

    def share(self) -> None:
        """Called on a thread that starts another: from now on the context is released after each use,
        and at once if it was left current on this thread."""
        if self._shared:
            return
        with self._lock:
            self._shared = True
            if self._depth == 0 and self._thread == threading.get_ident() and not self.binding.sticky:
                self.binding.unbind()
                self._thread = None

    def check_usable(self) -> None:
        """Raises D3DError(D3DERR_NOTAVAILABLE) when this process may not use the context (a fork)."""
        if self.abandoned is not None:
            raise fail(self.abandoned, D3DERR_NOTAVAILABLE)  # named after the D3D method that ran into it

    def _bind(self) -> None:
        self.check_usable()
        me = threading.get_ident()
        if self._thread == me:
            return
        error = self.binding.bind()
        if error:
            cause = " (it is left current on another thread)" if error == EGL_BAD_ACCESS else ""
            raise fail(
                f"the {self.display} GL context cannot be made current on this thread "
                f"(error 0x{error:X}){cause}; use the context only inside `with context:`",
                D3DERR_NOTAVAILABLE,
            )
        self._thread = me

    def make_current_here(self) -> None:
        """Leaves the context current on the calling thread, for direct moderngl use outside ``with``
        (single-threaded code only: the next ``with`` on this thread may release it)."""
        with self._lock:
            self._bind()

    def abandon(self, reason: str) -> None:
        """Marks the context unusable (a forked child's copy): every later ``with`` raises D3DError."""
        self.abandoned = reason
        self._lock = threading.RLock()  # a thread of the parent may have held it at the fork
        self._depth = 0
        self._thread = None


# --- EGL ----------------------------------------------------------------------------------------
class _EGL:
    """libEGL through ctypes: what making, binding and releasing a context needs."""

    def __init__(self) -> None:
        lib = ctypes.CDLL(ctypes.util.find_library("EGL") or "libEGL.so.1")
        vp, i32 = ctypes.c_void_p, ctypes.c_int
        lib.eglGetProcAddress.restype = vp
        lib.eglGetProcAddress.argtypes = [ctypes.c_char_p]
        lib.eglGetError.restype = i32
        lib.eglInitialize.argtypes = [vp, vp, vp]
        lib.eglQueryString.restype = ctypes.c_char_p
        lib.eglQueryString.argtypes = [vp, i32]
        lib.eglChooseConfig.argtypes = [vp, ctypes.POINTER(i32), ctypes.POINTER(vp), i32, ctypes.POINTER(i32)]
        lib.eglBindAPI.argtypes = [ctypes.c_uint]
        lib.eglCreateContext.restype = vp
        lib.eglCreateContext.argtypes = [vp, vp, vp, ctypes.POINTER(i32)]
        lib.eglMakeCurrent.argtypes = [vp, vp, vp, vp]
        self.lib = lib
        self.query_devices = self._extension(
            "eglQueryDevicesEXT", ctypes.c_uint, i32, ctypes.POINTER(vp), ctypes.POINTER(i32)
        )
        self.platform_display = self._extension(
            "eglGetPlatformDisplayEXT", vp, ctypes.c_uint, vp, ctypes.POINTER(i32)
        )

    def _extension(self, name: str, restype: Any, *argtypes: Any) -> Any:
        address = self.lib.eglGetProcAddress(name.encode())
        if not address:
            raise OSError(f"libEGL lacks {name}")
        return ctypes.CFUNCTYPE(restype, *argtypes)(address)

    def proc(self, name: bytes) -> int:
        return int(self.lib.eglGetProcAddress(name) or 0)

    def display(self, platform: int) -> int:
        native = None
        if platform == EGL_PLATFORM_DEVICE_EXT:
            devices, count = (ctypes.c_void_p * 1)(), ctypes.c_int(0)
            if not self.query_devices(1, devices, ctypes.byref(count)) or count.value < 1:
                raise OSError(f"eglQueryDevicesEXT found no device (0x{self.lib.eglGetError():X})")
            native = devices[0]
        display = self.platform_display(platform, native, (ctypes.c_int * 1)(EGL_NONE))
        if not display or not self.lib.eglInitialize(display, None, None):
            raise OSError(f"no EGL display on platform 0x{platform:X} (0x{self.lib.eglGetError():X})")
        return int(display)

    def context(self, display: int) -> int:
        config, count = ctypes.c_void_p(), ctypes.c_int(0)
        # no surface is ever made (surfaceless); a pbuffer config is what every headless driver offers
        wanted = (ctypes.c_int * 5)(EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                    EGL_NONE)
        if not self.lib.eglChooseConfig(display, wanted, ctypes.byref(config), 1, ctypes.byref(count)) \
                or count.value < 1:
            raise OSError(f"eglChooseConfig found no OpenGL config (0x{self.lib.eglGetError():X})")
        if not self.lib.eglBindAPI(EGL_OPENGL_API):
            raise OSError(f"eglBindAPI(EGL_OPENGL_API) failed (0x{self.lib.eglGetError():X})")
        attributes = [EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                      EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT]
        extensions = (self.lib.eglQueryString(display, EGL_EXTENSIONS) or b"").split()
        if b"EGL_KHR_context_flush_control" in extensions:
            # released after every call: without this, each release would flush the pipeline
            attributes += [EGL_CONTEXT_RELEASE_BEHAVIOR_KHR, EGL_CONTEXT_RELEASE_BEHAVIOR_NONE_KHR]
        attributes.append(EGL_NONE)
        packed = (ctypes.c_int * len(attributes))(*attributes)
        context = self.lib.eglCreateContext(display, config, None, packed)
        if not context:
            raise OSError(f"eglCreateContext (OpenGL 3.3 core) failed (0x{self.lib.eglGetError():X})")
        return int(context)


class _EGLBinding:
    sticky = False

    def __init__(self, egl: _EGL, display: int, context: int) -> None:
        self._make_current = egl.lib.eglMakeCurrent
        self._error = egl.lib.eglGetError
        self._display, self._context = display, context

    def bind(self) -> int:
        return 0 if self._make_current(self._display, None, None, self._context) else self._error() or 1

    def unbind(self) -> None:
        self._make_current(self._display, None, None, None)


class _Loader:
    """Hands moderngl the GL functions of a context made here."""

    def __init__(self, get_proc: Callable[[bytes], int]) -> None:
        self._get_proc = get_proc

    def load_opengl_function(self, name: str) -> int:
        return self._get_proc(name.encode())

    def release(self) -> None:
        pass


def _wrap(kind: str, display: str, get_proc: Callable[[bytes], int], binding: Binding) -> GLContext:
    error = binding.bind()
    if error:
        raise OSError(f"the new context cannot be made current (0x{error:X})")
    moderngl.init_context(_Loader(get_proc))
    context = GLContext(moderngl.get_context(), kind, display, get_proc, binding)
    if not binding.sticky:
        binding.unbind()
    return context


def _egl_on(platform: int, display_name: str) -> GLContext:
    egl = _EGL()
    display = egl.display(platform)
    return _wrap("egl", display_name, egl.proc, _EGLBinding(egl, display, egl.context(display)))


def _egl_device() -> GLContext:
    return _egl_on(EGL_PLATFORM_DEVICE_EXT, "egl-device")


def _egl_surfaceless() -> GLContext:
    return _egl_on(EGL_PLATFORM_SURFACELESS_MESA, "egl-surfaceless")


# --- OSMesa -------------------------------------------------------------------------------------
class _OSMesaBinding:
    """An OSMesa context; OSMesa lets a context move between threads without a release."""

    sticky = True

    def __init__(self) -> None:
        path = ctypes.util.find_library("OSMesa") or "libOSMesa.so.8"
        lib = ctypes.CDLL(path)
        vp, i32 = ctypes.c_void_p, ctypes.c_int
        lib.OSMesaCreateContextAttribs.restype = vp
        lib.OSMesaCreateContextAttribs.argtypes = [ctypes.POINTER(i32), vp]
        lib.OSMesaMakeCurrent.argtypes = [vp, vp, ctypes.c_uint, i32, i32]
        lib.OSMesaGetProcAddress.restype = vp
        lib.OSMesaGetProcAddress.argtypes = [ctypes.c_char_p]
        osmesa_format, osmesa_rgba, profile, core, major, minor = 0x22, 0x1908, 0x33, 0x34, 0x36, 0x37
        attribs = (i32 * 11)(osmesa_format, osmesa_rgba, profile, core, major, 3, minor, 3, 0, 0, 0)
        handle = lib.OSMesaCreateContextAttribs(attribs, None)
        if not handle:
            raise OSError("OSMesaCreateContextAttribs failed")
        self.buffer = (ctypes.c_ubyte * (4 * 4))()
        self.lib = lib
        self.handle = handle

    def proc(self, name: bytes) -> int:
        return int(self.lib.OSMesaGetProcAddress(name) or 0)

    def bind(self) -> int:
        return 0 if self.lib.OSMesaMakeCurrent(self.handle, self.buffer, GL_UNSIGNED_BYTE, 1, 1) else 1

    def unbind(self) -> None:
        pass


def _osmesa() -> GLContext:
    binding = _OSMesaBinding()
    return _wrap("osmesa", "osmesa", binding.proc, binding)


# --- the process's context ----------------------------------------------------------------------
_MAKERS: dict[str, Callable[[], GLContext]] = {
    "egl-device": _egl_device,
    "egl-surfaceless": _egl_surfaceless,
    "osmesa": _osmesa,
}
_KINDS = {"egl": ("egl-device", "egl-surfaceless"), "osmesa": ("osmesa",)}
_context: GLContext | None = None
_making = threading.Lock()
# The displays this process, or a process it was forked from, made a context on: in a forked child
# their driver state is unusable.
_displays_used: set[str] = set()


def get_context(kind: str | None = None) -> GLContext:
    """The process's GL context, made on first use (D3D9EMU_BACKEND=egl|osmesa forces one), left
    current on the calling thread for direct moderngl use; use it inside ``with context:`` where other
    threads render too."""
    context = shared_context(kind)
    context.make_current_here()
    return context


def shared_context(kind: str | None = None) -> GLContext:
    """The process's GL context, made on first use; current nowhere until used ``with context:``."""
    global _context
    with _making:
        if _context is None:
            _context = _make(kind or os.environ.get("D3D9EMU_BACKEND", "").lower())
        return _context


def _make(forced: str) -> GLContext:
    failures: list[str] = []
    forked = False
    for display in _KINDS.get(forced, tuple(_MAKERS)):
        if display in _displays_used:
            forked = True
            failures.append(f"{display}: its driver state was inherited through fork")
            continue
        try:
            context = _MAKERS[display]()
        except Exception as error:  # each failure is reported in the D3DError below
            failures.append(f"{display}: {error}")
            continue
        _displays_used.add(display)
        return context
    raise D3DError(
        D3DERR_NOTAVAILABLE,
        "no headless OpenGL 3.3 context could be made (" + "; ".join(failures) + "); "
        + (FORK_HINT if forked else PACKAGES_HINT),
    )


def _after_fork_in_child() -> None:
    global _context, _making
    _making = threading.Lock()
    if _context is not None:
        _context.abandon(
            f"this process was forked from process {os.getppid()} after that process made its GL "
            "context, and the devices made there cannot render here; make devices in this process "
            f"instead ({FORK_HINT})"
        )
        _context = None


os.register_at_fork(after_in_child=_after_fork_in_child)


_HOOK_CHECK = "d3d9emu.gl.thread_watch"
_thread_watch: set[str] = set()  # holds _HOOK_CHECK once the audit hook is seen to run


# raised on the starting thread before the new thread runs (3.12: start_new_thread, 3.13: joinable)
_THREAD_STARTS = frozenset(("_thread.start_new_thread", "_thread.start_joinable_thread"))


def _on_audit_event(event: str, args: tuple[Any, ...]) -> None:
    if event in _THREAD_STARTS:
        if _context is not None:
            _context.share()
    elif event == _HOOK_CHECK:
        _thread_watch.add(event)


if sys.version_info >= (3, 12):  # Python raises the thread-start audit event from 3.12 on
    sys.addaudithook(_on_audit_event)  # an application's own hook may refuse it silently: checked next
    sys.audit(_HOOK_CHECK)


def watching_thread_starts() -> bool:
    """Whether starting a thread is seen (else the context is released after every use)."""
    return bool(_thread_watch)


class GLFunctions:
    """GL entry points moderngl does not wrap (polygon mode, clip control, depth range, read-back), and
    the glIs* queries that count live objects."""

    def __init__(self, context: GLContext) -> None:
        def fn(name: str, *argtypes: Any, restype: Any = None) -> Any:
            address = context.get_proc(name.encode())
            if not address:
                raise D3DError(D3DERR_NOTAVAILABLE, f"the GL driver lacks {name}")
            return ctypes.CFUNCTYPE(restype, *argtypes)(address)

        self.polygon_mode = fn("glPolygonMode", ctypes.c_uint, ctypes.c_uint)
        self.enable = fn("glEnable", ctypes.c_uint)
        self.disable = fn("glDisable", ctypes.c_uint)
        self.clip_control = fn("glClipControl", ctypes.c_uint, ctypes.c_uint)
        self.depth_range = fn("glDepthRange", ctypes.c_double, ctypes.c_double)
        self.read_pixels = fn("glReadPixels", ctypes.c_int, ctypes.c_int, ctypes.c_int, ctypes.c_int,
                              ctypes.c_uint, ctypes.c_uint, ctypes.c_void_p)
        self.pixel_store = fn("glPixelStorei", ctypes.c_uint, ctypes.c_int)
        self.is_object = {
            kind: fn(f"glIs{name}", ctypes.c_uint, restype=ctypes.c_ubyte) for kind, name in GL_OBJECT_KINDS
        }
        names = ctypes.POINTER(ctypes.c_uint)
        generated = [kind for kind in GL_OBJECT_KINDS if kind[0] != "programs"]  # programs: one by one
        self.gen = {kind: fn(f"glGen{name}s", ctypes.c_int, names) for kind, name in generated}
        self.delete = {kind: fn(f"glDelete{name}s", ctypes.c_int, names) for kind, name in generated}
        self.create_program = fn("glCreateProgram", restype=ctypes.c_uint)
        self.delete_program = fn("glDeleteProgram", ctypes.c_uint)
        u, i = ctypes.c_uint, ctypes.c_int
        self.bind_framebuffer = fn("glBindFramebuffer", u, u)
        self.framebuffer_texture_2d = fn("glFramebufferTexture2D", u, u, u, u, i)
        self.framebuffer_renderbuffer = fn("glFramebufferRenderbuffer", u, u, u, u)
        self.check_framebuffer_status = fn("glCheckFramebufferStatus", u, restype=u)

    def new_framebuffer(self) -> int:
        """A framebuffer name of GL's (attachments set by the caller)."""
        made = ctypes.c_uint(0)
        self.gen["framebuffers"](1, ctypes.byref(made))
        return made.value

    def delete_framebuffer(self, name: int) -> None:
        doomed = ctypes.c_uint(name)
        self.delete["framebuffers"](1, ctypes.byref(doomed))

    def next_name(self, kind: str) -> int:
        """The name GL hands out next for ``kind`` (made and deleted again)."""
        if kind == "programs":
            name = self.create_program()
            self.delete_program(name)
            return int(name)
        made = ctypes.c_uint(0)
        self.gen[kind](1, ctypes.byref(made))
        self.delete[kind](1, ctypes.byref(made))
        return made.value


# (census key, GL object name): glIs<name>, glGen<name>s
GL_OBJECT_KINDS = (("buffers", "Buffer"), ("renderbuffers", "Renderbuffer"), ("framebuffers", "Framebuffer"),
                   ("vertex_arrays", "VertexArray"), ("programs", "Program"), ("textures", "Texture"),
                   ("samplers", "Sampler"))
