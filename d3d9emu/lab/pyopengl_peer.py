"""``python -m d3d9emu.lab.pyopengl_peer SCENE W H FRAMES [DRAWS]``: the bench's scenes written by hand in
PyOpenGL's legacy fixed-function GL, the program a Python user could write instead of porting to d3d9emu.

A second peer of ``python -m d3d9emu.lab.bench`` beside the native D3D9 program (benchmarks/bench.c), on the
same llvmpipe (Mesa's OSMesa, or EGL when OSMesa is missing; PYOPENGL_PLATFORM chooses). Scenes:

- ``tut04``: the Tut04_Lights cylinder (a 100-vertex strip with normals, 1 directional light), world =
  RotationX(frame * 16 / 500).
- ``draws``: DRAWS boxes of 0.1 (24 vertices, 12 triangles, as D3DXCreateBox makes them) per frame, each
  after its own material (glMaterial) and world translation (glLoadMatrix + glTranslate), 3 lights
  (directional, point, spot) set each frame.

Each frame clears colour and depth and ends with a glReadPixels of the whole frame (the D3D programs'
GetRenderTargetData + LockRect). The light and material values are bench.c's; GL's lighting differs from
D3D9's in details (the spot light's falloff between its cones, no light range), so the pictures are close,
not equal; the geometry is the same.

Variants (``--variant``), the ways a Python GL program could be written:

- ``arrays``: PyOpenGL's wrapped functions (argument conversion, error checks), client-side vertex arrays
  from numpy, glDrawElements / glDrawArrays per draw;
- ``lists``: the same wrapped functions, the geometry compiled once into a display list, glCallList per draw;
- ``raw``: the display lists through PyOpenGL's raw ctypes entry points (OpenGL.raw), called with ctypes
  prototypes that take plain addresses, so that no argument goes through PyOpenGL's conversions.

Prints one line ``key=value ...``: ``ms_per_frame`` (mean of the timed frames), ``median_ms_per_frame``,
``min_ms_per_frame``, ``triangles_per_frame`` (GL_PRIMITIVES_GENERATED over one more frame),
``covered`` (the fraction of that frame's pixels that are not the clear colour), ``platform`` and ``gl``;
or ``skipped=REASON`` (and exit status 0) when PyOpenGL or a compatibility-profile context is missing.
``--dump PATH`` writes that frame as a PNG (top row first, as D3D's surfaces are).
"""

from __future__ import annotations

import argparse
import ctypes
import ctypes.util
import math
import os
import statistics
import sys
import time
from collections.abc import Callable
from typing import Any

import numpy as np

from .bench import cylinder, textured_box

SCENES = ("tut04", "draws")
VARIANTS = ("arrays", "lists", "raw")
WARMUP = 3


class Skipped(Exception):
    """PyOpenGL, or a GL context with the fixed-function pipeline, is not available here."""


def choose_platform() -> str:
    """PYOPENGL_PLATFORM when set, else osmesa when libOSMesa is installed, else egl."""
    chosen = os.environ.get("PYOPENGL_PLATFORM")
    if chosen:
        return chosen
    return "osmesa" if ctypes.util.find_library("OSMesa") else "egl"


def make_context(platform: str, width: int, height: int) -> Any:
    """Make a compatibility-profile context of ``width`` x ``height`` (24-bit depth, 8-bit stencil, as the
    D3D programs' D24S8) current; returns what must stay alive while it is used."""
    os.environ["PYOPENGL_PLATFORM"] = platform  # PyOpenGL reads it at its first import
    try:
        import OpenGL
    except ImportError as error:
        raise Skipped("PyOpenGL is not installed") from error
    del OpenGL
    if platform == "osmesa":
        return _osmesa_context(width, height)
    if platform == "egl":
        return _egl_context(width, height)
    raise Skipped(f"PYOPENGL_PLATFORM={platform} is neither osmesa nor egl")


def _osmesa_context(width: int, height: int) -> Any:
    from OpenGL import GL

    try:
        from OpenGL import osmesa

        context = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_BGRA, 24, 8, 0, None)
    except Exception as error:  # PyOpenGL raises several kinds when libOSMesa cannot be loaded
        raise Skipped(f"no OSMesa context: {error}") from error
    if not context:
        raise Skipped("OSMesaCreateContextExt failed")
    buffer = (ctypes.c_ubyte * (width * height * 4))()
    if not osmesa.OSMesaMakeCurrent(context, buffer, GL.GL_UNSIGNED_BYTE, width, height):
        raise Skipped("OSMesaMakeCurrent failed")
    return context, buffer


def _egl_context(width: int, height: int) -> Any:
    # Mesa's surfaceless platform needs no display server; a pbuffer gives the default framebuffer.
    os.environ.setdefault("EGL_PLATFORM", "surfaceless")
    try:
        from OpenGL import EGL
    except Exception as error:
        raise Skipped(f"no EGL: {error}") from error
    display = EGL.eglGetDisplay(EGL.EGL_DEFAULT_DISPLAY)
    major, minor = EGL.EGLint(), EGL.EGLint()
    if not display or not EGL.eglInitialize(display, ctypes.pointer(major), ctypes.pointer(minor)):
        raise Skipped("eglInitialize failed")
    if not EGL.eglBindAPI(EGL.EGL_OPENGL_API):
        raise Skipped("EGL offers no desktop OpenGL")
    wanted = [EGL.EGL_SURFACE_TYPE, EGL.EGL_PBUFFER_BIT, EGL.EGL_RENDERABLE_TYPE, EGL.EGL_OPENGL_BIT]
    wanted += [EGL.EGL_RED_SIZE, 8, EGL.EGL_GREEN_SIZE, 8, EGL.EGL_BLUE_SIZE, 8, EGL.EGL_ALPHA_SIZE, 8]
    wanted += [EGL.EGL_DEPTH_SIZE, 24, EGL.EGL_STENCIL_SIZE, 8, EGL.EGL_NONE]
    config, count = EGL.EGLConfig(), EGL.EGLint()
    attributes = (EGL.EGLint * len(wanted))(*wanted)
    if not EGL.eglChooseConfig(display, attributes, ctypes.pointer(config), 1, ctypes.pointer(count)):
        raise Skipped("eglChooseConfig failed")
    if count.value < 1:
        raise Skipped("no EGL config with a pbuffer, RGBA8 and D24S8")
    size = (EGL.EGLint * 5)(EGL.EGL_WIDTH, width, EGL.EGL_HEIGHT, height, EGL.EGL_NONE)
    surface = EGL.eglCreatePbufferSurface(display, config, size)
    # No profile asked for: EGL then gives the compatibility profile, where the fixed-function calls live.
    context = EGL.eglCreateContext(display, config, EGL.EGL_NO_CONTEXT, None)
    if not surface or not context or not EGL.eglMakeCurrent(display, surface, surface, context):
        raise Skipped("no current EGL context")
    return display, surface, context


def d3d_view_projection(width: int, height: int) -> tuple[np.ndarray, np.ndarray]:
    """bench.c's view (LookAtLH from (0, 3, -5) to the origin) and projection (PerspectiveFovLH, pi/4,
    near 1, far 100), as GL column-major matrices: D3D's row-vector matrices read as column-major are the
    same maps, and the projection's depth 0..1 becomes GL's -1..1 (z' = 2z - w)."""
    eye, at, up = np.array([0.0, 3, -5]), np.zeros(3), np.array([0.0, 1, 0])
    z = (at - eye) / np.linalg.norm(at - eye)
    x = np.cross(up, z)
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    view = np.identity(4)
    view[:3, 0], view[:3, 1], view[:3, 2] = x, y, z
    view[3, :3] = -x @ eye, -y @ eye, -z @ eye
    y_scale = 1 / math.tan(math.pi / 8)
    near, far = 1.0, 100.0
    projection = np.zeros((4, 4))
    projection[0, 0], projection[1, 1] = y_scale / (width / height), y_scale
    projection[2, 2], projection[2, 3] = far / (far - near), 1
    projection[3, 2] = -near * far / (far - near)
    to_gl = np.identity(4)
    to_gl[2, 2], to_gl[3, 2] = 2, -1
    return view.astype(np.float32), (projection @ to_gl).astype(np.float32)


def box() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The 0.1 box's positions (24, 3), normals (24, 3) and 36 16-bit indices (D3DXCreateBox's geometry)."""
    vertices, indices = textured_box()
    return np.ascontiguousarray(vertices[:, :3]), np.ascontiguousarray(vertices[:, 3:6]), indices


def materials() -> list[np.ndarray]:
    """bench.c's 35 diffuse colours of the draws: ((i % 7) / 7, (i % 5) / 5, 1, 1)."""
    return [np.array([(i % 7) / 7.0, (i % 5) / 5.0, 1.0, 1.0], np.float32) for i in range(35)]


def light_direction(frame: int) -> tuple[float, float, float]:
    """Light 0's direction at ``frame``: normalize(cos(t / 350), 1, sin(t / 350)) with t = 16 * frame."""
    tm = frame * 16.0
    x, y, z = math.cos(tm / 350), 1.0, math.sin(tm / 350)
    length = math.sqrt(x * x + y * y + z * z)
    return x / length, y / length, z / length


class Program:
    """One scene in one variant: setup() once, frame(f) per frame, read() the last read-back."""

    def __init__(self, scene: str, variant: str, width: int, height: int, draws: int) -> None:
        from OpenGL import GL

        self.gl = GL
        self.scene, self.variant, self.width, self.height, self.draws = scene, variant, width, height, draws
        self.pixels = np.zeros((height, width, 4), np.uint8)
        self.view, self.projection = d3d_view_projection(width, height)
        if scene == "draws":
            self.positions, self.normals, self.indices = box()
        else:
            strip = cylinder()
            self.positions, self.normals = (
                np.ascontiguousarray(strip[:, :3]),
                np.ascontiguousarray(strip[:, 3:]),
            )
            self.indices = np.zeros(0, np.uint16)  # tut04 draws its strip unindexed
        self.colours = materials()
        self.frame: Callable[[int], None] = getattr(self, f"{scene}_{variant}")

    def setup(self) -> None:
        GL = self.gl
        GL.glViewport(0, 0, self.width, self.height)
        GL.glClearColor(0.0, 0.0, 0.0, 1.0)
        GL.glClearDepth(1.0)
        GL.glEnable(GL.GL_DEPTH_TEST)
        GL.glDepthFunc(GL.GL_LEQUAL)  # D3DRS_ZFUNC's default
        GL.glDisable(GL.GL_CULL_FACE)  # D3DCULL_NONE
        GL.glEnable(GL.GL_LIGHTING)
        GL.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, np.array([32 / 255] * 3 + [1.0], np.float32))
        white, black = np.ones(4, np.float32), np.array([0, 0, 0, 1], np.float32)
        for light in (GL.GL_LIGHT0, GL.GL_LIGHT1, GL.GL_LIGHT2):
            GL.glLightfv(light, GL.GL_DIFFUSE, white)
            GL.glLightfv(light, GL.GL_SPECULAR, black)
            GL.glLightfv(light, GL.GL_AMBIENT, black)
        GL.glLightf(GL.GL_LIGHT2, GL.GL_SPOT_CUTOFF, math.degrees(1.0 / 2))  # Phi = 1 (the outer cone)
        GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_SPECULAR, black)
        GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_EMISSION, black)
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glLoadMatrixf(self.projection)
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
        GL.glEnableClientState(GL.GL_NORMAL_ARRAY)
        self.list = 0
        if self.variant != "arrays":
            self.list = GL.glGenLists(1)
            GL.glNewList(self.list, GL.GL_COMPILE)
            self.draw_geometry()
            GL.glEndList()
        if self.variant == "raw":
            self.bind_raw()

    def draw_geometry(self) -> None:
        """The scene's geometry from client-side arrays (what the arrays variant draws per draw)."""
        GL = self.gl
        GL.glVertexPointer(3, GL.GL_FLOAT, 0, self.positions)
        GL.glNormalPointer(GL.GL_FLOAT, 0, self.normals)
        if self.scene == "tut04":
            GL.glDrawArrays(GL.GL_TRIANGLE_STRIP, 0, len(self.positions))
        else:
            GL.glDrawElements(GL.GL_TRIANGLES, len(self.indices), GL.GL_UNSIGNED_SHORT, self.indices)

    # The wrapped API, arrays and lists -------------------------------------------------------------

    def lights(self, frame: int) -> None:
        """bench.c's light 0 (directional), and for draws its point and spot lights at (0, 2, 0); GL
        transforms light positions by the modelview matrix, so the view is loaded first."""
        GL = self.gl
        GL.glLoadMatrixf(self.view)
        x, y, z = light_direction(frame)
        GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, np.array([-x, -y, -z, 0.0], np.float32))
        GL.glEnable(GL.GL_LIGHT0)
        if self.scene == "draws":
            above = np.array([0.0, 2.0, 0.0, 1.0], np.float32)
            GL.glLightfv(GL.GL_LIGHT1, GL.GL_POSITION, above)
            GL.glEnable(GL.GL_LIGHT1)
            GL.glLightfv(GL.GL_LIGHT2, GL.GL_POSITION, above)
            GL.glLightfv(GL.GL_LIGHT2, GL.GL_SPOT_DIRECTION, np.array([0.0, -1.0, 0.0], np.float32))
            GL.glEnable(GL.GL_LIGHT2)

    def read_back(self) -> None:
        GL = self.gl
        GL.glReadPixels(0, 0, self.width, self.height, GL.GL_BGRA, GL.GL_UNSIGNED_BYTE, self.pixels)

    def tut04_frame(self, frame: int, draw: Callable[[], None]) -> None:
        GL = self.gl
        GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
        self.lights(frame)
        yellow = np.array([1.0, 1.0, 0.0, 1.0], np.float32)
        GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_AMBIENT_AND_DIFFUSE, yellow)
        GL.glRotatef(math.degrees(frame * 16.0 / 500), 1.0, 0.0, 0.0)
        draw()
        self.read_back()

    def tut04_arrays(self, frame: int) -> None:
        self.tut04_frame(frame, self.draw_geometry)

    def tut04_lists(self, frame: int) -> None:
        self.tut04_frame(frame, lambda: self.gl.glCallList(self.list))

    def draws_frame(self, frame: int, draw: Callable[[], None]) -> None:
        GL = self.gl
        GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
        self.lights(frame)
        GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_AMBIENT, np.array([0, 0, 0, 1], np.float32))
        material, load, translate = GL.glMaterialfv, GL.glLoadMatrixf, GL.glTranslatef
        face, diffuse, view, colours = GL.GL_FRONT_AND_BACK, GL.GL_DIFFUSE, self.view, self.colours
        for i in range(self.draws):
            material(face, diffuse, colours[i % 35])
            load(view)
            translate((i % 32) / 8.0 - 2, (i // 32 % 32) / 8.0 - 2, float(i // 1024))
            draw()
        self.read_back()

    def draws_arrays(self, frame: int) -> None:
        GL = self.gl
        GL.glVertexPointer(3, GL.GL_FLOAT, 0, self.positions)
        GL.glNormalPointer(GL.GL_FLOAT, 0, self.normals)
        elements, triangles, count, kind, indices = (
            GL.glDrawElements,
            GL.GL_TRIANGLES,
            len(self.indices),
            GL.GL_UNSIGNED_SHORT,
            self.indices,
        )
        self.draws_frame(frame, lambda: elements(triangles, count, kind, indices))

    def draws_lists(self, frame: int) -> None:
        call, box_list = self.gl.glCallList, self.list
        self.draws_frame(frame, lambda: call(box_list))

    # Raw entry points --------------------------------------------------------------------------------

    def bind_raw(self) -> None:
        """ctypes prototypes over the raw entry points' addresses: arrays go in as integers (their
        addresses), so no call goes through PyOpenGL's argument conversion or error check."""
        from OpenGL.raw.GL.VERSION import GL_1_0

        def entry(name: str, *argtypes: Any) -> Any:
            resolved = getattr(GL_1_0, name).load()  # PyOpenGL resolves its entry points lazily
            address = ctypes.cast(resolved, ctypes.c_void_p).value if resolved is not None else None
            if address is None:
                raise Skipped(f"GL has no {name}")
            return ctypes.CFUNCTYPE(None, *argtypes)(address)

        u, f, p, i = ctypes.c_uint, ctypes.c_float, ctypes.c_void_p, ctypes.c_int
        self.raw_clear = entry("glClear", u)
        self.raw_material = entry("glMaterialfv", u, u, p)
        self.raw_load = entry("glLoadMatrixf", p)
        self.raw_translate = entry("glTranslatef", f, f, f)
        self.raw_rotate = entry("glRotatef", f, f, f, f)
        self.raw_call = entry("glCallList", u)
        self.raw_light = entry("glLightfv", u, u, p)
        self.raw_enable = entry("glEnable", u)
        self.raw_read = entry("glReadPixels", i, i, i, i, u, u, p)
        self.view_address = self.view.ctypes.data
        self.colour_addresses = [colour.ctypes.data for colour in self.colours]
        self.light_values = np.zeros((3, 4), np.float32)  # light 0's position, the point, the spot direction
        self.light_values[1] = 0, 2, 0, 1
        self.light_values[2] = 0, -1, 0, 0
        self.black_address = np.array([0, 0, 0, 1], np.float32)
        self.yellow = np.array([1, 1, 0, 1], np.float32)

    def raw_lights(self, frame: int) -> None:
        GL, light = self.gl, self.raw_light
        self.raw_load(self.view_address)
        self.light_values[0, :3] = [-c for c in light_direction(frame)]
        values = self.light_values.ctypes.data
        light(GL.GL_LIGHT0, GL.GL_POSITION, values)
        self.raw_enable(GL.GL_LIGHT0)
        if self.scene == "draws":
            light(GL.GL_LIGHT1, GL.GL_POSITION, values + 16)
            self.raw_enable(GL.GL_LIGHT1)
            light(GL.GL_LIGHT2, GL.GL_POSITION, values + 16)
            light(GL.GL_LIGHT2, GL.GL_SPOT_DIRECTION, values + 32)
            self.raw_enable(GL.GL_LIGHT2)

    def raw_read_back(self) -> None:
        GL = self.gl
        self.raw_read(0, 0, self.width, self.height, GL.GL_BGRA, GL.GL_UNSIGNED_BYTE, self.pixels.ctypes.data)

    def tut04_raw(self, frame: int) -> None:
        GL = self.gl
        self.raw_clear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
        self.raw_lights(frame)
        self.raw_material(GL.GL_FRONT_AND_BACK, GL.GL_AMBIENT_AND_DIFFUSE, self.yellow.ctypes.data)
        self.raw_rotate(math.degrees(frame * 16.0 / 500), 1.0, 0.0, 0.0)
        self.raw_call(self.list)
        self.raw_read_back()

    def draws_raw(self, frame: int) -> None:
        GL = self.gl
        self.raw_clear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
        self.raw_lights(frame)
        material, load, translate, call = self.raw_material, self.raw_load, self.raw_translate, self.raw_call
        face, diffuse, view, colours, box_list = (
            GL.GL_FRONT_AND_BACK,
            GL.GL_DIFFUSE,
            self.view_address,
            self.colour_addresses,
            self.list,
        )
        material(face, GL.GL_AMBIENT, self.black_address.ctypes.data)
        for i in range(self.draws):
            material(face, diffuse, colours[i % 35])
            load(view)
            translate((i % 32) / 8.0 - 2, (i // 32 % 32) / 8.0 - 2, float(i // 1024))
            call(box_list)
        self.raw_read_back()

    # -------------------------------------------------------------------------------------------------

    def picture(self) -> np.ndarray:
        """The last read-back as (h, w, 3) RGB, top row first."""
        return self.pixels[::-1, :, 2::-1].copy()

    def triangles(self, frame: int) -> int:
        """Triangles GL assembled over one frame (GL_PRIMITIVES_GENERATED)."""
        GL = self.gl
        query = int(GL.glGenQueries(1)[0])
        GL.glBeginQuery(GL.GL_PRIMITIVES_GENERATED, query)
        self.frame(frame)
        GL.glEndQuery(GL.GL_PRIMITIVES_GENERATED)
        count = GL.glGetQueryObjectuiv(query, GL.GL_QUERY_RESULT)
        GL.glDeleteQueries(1, [query])
        return int(count)


def check_context() -> str:
    """The current context's GL_VERSION; Skipped when it lacks the fixed-function pipeline."""
    from OpenGL import GL

    version = GL.glGetString(GL.GL_VERSION).decode()
    if int(version.split(".")[0]) >= 3 and "Compatibility" not in version:
        raise Skipped(f"the GL context is {version}, without the fixed-function pipeline")
    return version


def run(
    scene: str, width: int, height: int, frames: int, draws: int, variant: str, dump: str | None = None
) -> dict[str, Any]:
    """Time ``frames`` frames of ``variant`` on the current context after 3 warm-up frames (as bench.c
    does); the figures main() prints."""
    program = Program(scene, variant, width, height, draws)
    program.setup()
    for f in range(WARMUP):
        program.frame(f)
    times = []
    for f in range(frames):
        start = time.perf_counter()
        program.frame(WARMUP + f)
        times.append(time.perf_counter() - start)
    triangles = program.triangles(WARMUP + frames)
    picture = program.picture()
    if dump:
        from PIL import Image

        Image.fromarray(picture).save(dump)
    return {
        "ms_per_frame": 1000 * statistics.fmean(times),
        "median_ms_per_frame": 1000 * statistics.median(times),
        "min_ms_per_frame": 1000 * min(times),
        "triangles_per_frame": triangles,
        "covered": float(picture.any(axis=2).mean()),
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m d3d9emu.lab.pyopengl_peer", description=__doc__.splitlines()[0]
    )
    parser.add_argument("scene", choices=SCENES)
    parser.add_argument("width", type=int)
    parser.add_argument("height", type=int)
    parser.add_argument("frames", type=int)
    parser.add_argument("draws", type=int, nargs="?", default=1000, help="draws per frame (draws scene)")
    parser.add_argument(
        "--variant", choices=(*VARIANTS, "all"), default="all", help="all: each in turn, one line each"
    )
    parser.add_argument(
        "--dump",
        default=None,
        help="write the frame after the timed ones as a PNG here ({variant}: the variant's name)",
    )
    args = parser.parse_args(argv)
    draws = args.draws if args.scene == "draws" else 1
    platform = choose_platform()
    try:
        make_context(platform, args.width, args.height)
        version = check_context()
    except Skipped as reason:
        print("skipped=" + str(reason).replace(" ", "_"))
        return 0
    for variant in VARIANTS if args.variant == "all" else (args.variant,):
        dump = args.dump.replace("{variant}", variant) if args.dump else None
        found = run(args.scene, args.width, args.height, args.frames, draws, variant, dump)
        values = " ".join(f"{k}={v:.4f}" if isinstance(v, float) else f"{k}={v}" for k, v in found.items())
        print(
            f"scene={args.scene} variant={variant} size={args.width}x{args.height} frames={args.frames} "
            f"draws={draws} {values} platform={platform} gl={version.replace(' ', '_')}",
            flush=True,
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
