"""Programs cached by key, uniforms uploaded when changed, vertex data in GL buffers, read-back."""

from __future__ import annotations

import weakref
from collections import deque
from dataclasses import dataclass, field
from typing import Any

import moderngl
import numpy as np

from ... import constants as d3d
from ...errors import ShaderCompileError
from ...ffp.constants import BATCHED_PARTS, PARTS, ConstantsBatch, FFConstants
from ...ffp.drawcall import DrawCall, RasterState, vertex_indices
from ...ffp.glsl import (
    COMPARISON_OPERATORS,
    fragment_stage,
    geometry_shader,
    program_uniforms,
    vertex_stage,
    wrapped_vertex_shader,
    wraps,
)
from ...ffp.key import ShaderKey
from ...ffp.queue import Command
from ...ffp.uniforms import Uniform
from ...fvf import PositionKind
from .context import GLContext, GLFunctions, shared_context
from .pixel_ops import PixelOps
from .textures import GLTexture, GLTextures, TextureFunctions
from .vertex_input import ATTRIBUTE_ELEMENTS, converted, direct_format

GL_FRONT_AND_BACK, GL_POINT, GL_LINE, GL_FILL = 0x0408, 0x1B00, 0x1B01, 0x1B02
GL_PACK_ALIGNMENT, GL_BGRA, GL_UNSIGNED_BYTE = 0x0D05, 0x80E1, 0x1401
GL_UPPER_LEFT, GL_LOWER_LEFT, GL_ZERO_TO_ONE = 0x8CA2, 0x8CA1, 0x935F
GL_DEPTH_CLAMP = 0x864F
GL_CLIP_DISTANCE0, GL_PROGRAM_POINT_SIZE = 0x3000, 0x8642
GL_SRC_ALPHA_SATURATE, GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_COLOR = 0x0308, 0x8001, 0x8002
_MODES = {
    "points": moderngl.POINTS,
    "lines": moderngl.LINES,
    "line_strip": moderngl.LINE_STRIP,
    "triangles": moderngl.TRIANGLES,
    "triangle_strip": moderngl.TRIANGLE_STRIP,
    "triangle_fan": moderngl.TRIANGLE_FAN,
}
# The geometry stage's input primitive for each drawing mode (a key that wraps coordinates has one).
_GEOMETRY_INPUTS = {
    "points": "points",
    "lines": "lines",
    "line_strip": "lines",
    "triangles": "triangles",
    "triangle_strip": "triangles",
    "triangle_fan": "triangles",
}
_DEPTH_FUNCS = {d3d.D3DCMP_NEVER: "0", **COMPARISON_OPERATORS, d3d.D3DCMP_ALWAYS: "1"}
_BLEND = {
    d3d.D3DBLEND_ZERO: moderngl.ZERO,
    d3d.D3DBLEND_ONE: moderngl.ONE,
    d3d.D3DBLEND_SRCCOLOR: moderngl.SRC_COLOR,
    d3d.D3DBLEND_INVSRCCOLOR: moderngl.ONE_MINUS_SRC_COLOR,
    d3d.D3DBLEND_SRCALPHA: moderngl.SRC_ALPHA,
    d3d.D3DBLEND_INVSRCALPHA: moderngl.ONE_MINUS_SRC_ALPHA,
    d3d.D3DBLEND_DESTALPHA: moderngl.DST_ALPHA,
    d3d.D3DBLEND_INVDESTALPHA: moderngl.ONE_MINUS_DST_ALPHA,
    d3d.D3DBLEND_DESTCOLOR: moderngl.DST_COLOR,
    d3d.D3DBLEND_INVDESTCOLOR: moderngl.ONE_MINUS_DST_COLOR,
    d3d.D3DBLEND_SRCALPHASAT: GL_SRC_ALPHA_SATURATE,
    d3d.D3DBLEND_BLENDFACTOR: GL_CONSTANT_COLOR,
    d3d.D3DBLEND_INVBLENDFACTOR: GL_ONE_MINUS_CONSTANT_COLOR,
}
_BLEND_OPS = {
    d3d.D3DBLENDOP_ADD: moderngl.FUNC_ADD,
    d3d.D3DBLENDOP_SUBTRACT: moderngl.FUNC_SUBTRACT,
    d3d.D3DBLENDOP_REVSUBTRACT: moderngl.FUNC_REVERSE_SUBTRACT,
    d3d.D3DBLENDOP_MIN: moderngl.MIN,
    d3d.D3DBLENDOP_MAX: moderngl.MAX,
}
_POLYGON_MODES = {d3d.D3DFILL_POINT: GL_POINT, d3d.D3DFILL_WIREFRAME: GL_LINE}  # any other: GL_FILL
_COLOR_WRITE_BITS = (
    d3d.D3DCOLORWRITEENABLE_RED,
    d3d.D3DCOLORWRITEENABLE_GREEN,
    d3d.D3DCOLORWRITEENABLE_BLUE,
    d3d.D3DCOLORWRITEENABLE_ALPHA,
)
# Vertex arrays kept at most (the oldest is released first): a buffer drawn at ever new offsets, or
# programs without end, must not grow them without bound.
MAX_VERTEX_ARRAYS = 512
MAX_TEXCOORD_SETS = 8


GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_DEPTH_ATTACHMENT = 0x8D40, 0x8CE0, 0x8D00
GL_DEPTH_STENCIL_ATTACHMENT, GL_SRGB8_ALPHA8 = 0x821A, 0x8C43
GL_RENDERBUFFER, GL_FRAMEBUFFER_COMPLETE, GL_TEXTURE_2D, GL_RGBA = 0x8D41, 0x8CD5, 0x0DE1, 0x1908
GL_TEXTURE0, GL_TEXTURE_CUBE_MAP_POSITIVE_X = 0x84C0, 0x8515


@dataclass(eq=False)
class GLColorBuffer:
    """A colour buffer: a GL texture level a framebuffer draws into. ``texture`` is the backend's own
    texture (the back buffer, a render-target surface); a render-target texture level attaches the GL
    texture the samplers read (``source``, ``face``, ``level``), so rendering into it needs no copy."""

    width: int
    height: int
    name: int  # the GL texture
    target: int  # GL_TEXTURE_2D or a cube face
    level: int = 0
    texture: moderngl.Texture | None = None
    source: weakref.ref[Any] | None = None
    face: int = 0
    finalizer: weakref.finalize | None = None
    freed: bool = False


@dataclass(eq=False)
class GLDepthStencil:
    """A depth-stencil buffer: one renderbuffer, attached to every framebuffer that tests against it."""

    width: int
    height: int
    renderbuffer: moderngl.Renderbuffer
    attachment: int = GL_DEPTH_ATTACHMENT
    finalizer: weakref.finalize | None = None
    freed: bool = False
    # the value every stencil sample holds, while one does (a whole-buffer stencil clear, and no
    # stencil-testing draw since); None: unknown
    stencil_value: int | None = None


@dataclass(eq=False)
class GLTarget:
    """A framebuffer: a colour buffer and a depth-stencil buffer (or none) drawn into together."""

    width: int
    height: int
    fbo: moderngl.Framebuffer
    color: GLColorBuffer
    depth: GLDepthStencil | None  # D24S8
    finalizer: weakref.finalize | None = None  # frees the objects when the owner is collected
    framebuffer_name: int = 0  # a framebuffer made here (not by moderngl): deleted here
    owns_buffers: bool = False  # the back buffer's target: its buffers go with it
    samples_passed: int = 0  # samples that passed depth and stencil while counting (occlusion queries)
    counting: bool = False


@dataclass(eq=False)
class GLBuffer:
    """The GL copy of a D3D vertex or index buffer, held by a weak reference to the D3D buffer (the
    backend keeps no D3D object alive: a garbage-collected buffer frees its GL buffer)."""

    key: int  # identity(D3D buffer)
    source: weakref.ref[Any]
    version: int
    buffer: moderngl.Buffer
    vertex_arrays: set[tuple[Any, ...]] = field(default_factory=set)  # the cached ones that read it
    freed: bool = False


@dataclass
class CachedProgram:
    program: moderngl.Program
    vertex_source: str
    fragment_source: str
    uploaded: dict[str, bytes] = field(default_factory=dict)
    attributes: dict[str, int] = field(default_factory=dict)
    # the active uniforms, each with its moderngl uniform
    uniforms: list[tuple[Uniform, Any]] = field(default_factory=list)
    # the FFConstants value each uniform was last packed from: unchanged objects are not re-packed
    sources: dict[str, object] = field(default_factory=dict)
    # the active uniforms per constants part, and the part objects last uploaded
    by_part: list[list[tuple[Uniform, Any]]] = field(default_factory=list)
    part_tokens: list[object | None] = field(default_factory=list)
    geometry_source: str | None = None  # a key that wraps texture coordinates: D3DRS_WRAPn
    # the batch last drawn from, and per batched part its uniforms' (name, location, bytes per draw)
    batch: ConstantsBatch | None = None
    batch_rows: dict[int, list[tuple[str, Any, list[bytes]]]] = field(default_factory=dict)


class GLBackend:
    """Renders draw calls with GLSL generated from their shader keys.

    One per GL context (``shared_backend``); every method that reaches GL runs inside ``with self.gl``
    (the context's lock, the context current on the calling thread), so devices render from any thread.
    """

    def __init__(self, context: GLContext | None = None) -> None:
        self.gl: GLContext = context or shared_context()
        self.ctx = self.gl.ctx
        self.description = self.gl.description
        # by key, or by (key, geometry input primitive) for a key that wraps texture coordinates
        self.programs: dict[ShaderKey | tuple[ShaderKey, str], CachedProgram] = {}
        self.hits = 0
        self.misses = 0
        self.compilations = 0
        self._buffers: dict[int, GLBuffer] = {}
        # GL copies of garbage-collected D3D buffers and targets of collected devices: freed at the next
        # call, under the lock
        self._doomed: deque[GLBuffer | GLTarget | GLTexture] = deque()
        self._vaos: dict[tuple[Any, ...], tuple[moderngl.VertexArray, tuple[GLBuffer, ...]]] = {}
        self._raster: RasterState | None = None
        self._target: GLTarget | None = None
        # the framebuffer of each (colour buffer, depth-stencil buffer) pair drawn into, by their ids
        self._targets: dict[tuple[int, int], GLTarget] = {}
        self._scratch: moderngl.Framebuffer | None = None
        self._last_key: ShaderKey | None = None
        self._clip_distances = 0  # the GL_CLIP_DISTANCEi enabled
        self._program_point_size = False
        self._last_program: CachedProgram | None = None
        with self.gl:
            self.functions = GLFunctions(self.gl)
            self.pixel_ops = PixelOps(self.gl)
            self._query = self.ctx.query(samples=True)
            self.textures = GLTextures(TextureFunctions(self.gl), self._doomed)
            self._stream = self.ctx.buffer(reserve=1 << 16, dynamic=True)
            self._index_stream = self.ctx.buffer(reserve=1 << 16, dynamic=True)
            # copies of streams 1..15 drawn from memory, and of elements converted on the CPU, by number/name
            self._streams: dict[int, moderngl.Buffer] = {}
            self._conversions: dict[str, moderngl.Buffer] = {}
            # the draw in progress's streams and conversions (None, None for an FVF draw)
            self._declared: tuple[Any, Any] = (None, None)
            self.ctx.provoking_vertex = moderngl.FIRST_VERTEX_CONVENTION
            # D3D9 depth is z/w in [0, 1]; GL's default maps [-1, 1].
            self.functions.clip_control(GL_LOWER_LEFT, GL_ZERO_TO_ONE)

    # --- programs -------------------------------------------------------------------------------
    def program(self, key: ShaderKey, topology: str = "triangles") -> CachedProgram:
        """The linked program of a key for drawing ``topology`` (a moderngl mode), compiled on first use."""
        with self.gl:
            return self._program(key, topology)

    def _program(self, key: ShaderKey, topology: str = "triangles") -> CachedProgram:
        if key is self._last_key:  # the device hands the same key object while its inputs are unchanged
            self.hits += 1
            return self._last_program  # type: ignore[return-value]
        primitive = _GEOMETRY_INPUTS[topology] if wraps(key) else None
        cache_key: ShaderKey | tuple[ShaderKey, str] = key if primitive is None else (key, primitive)
        cached = self.programs.get(cache_key)
        if cached is not None:
            self.hits += 1
            if primitive is None:
                self._last_key, self._last_program = key, cached
            return cached
        self.misses += 1
        fs = fragment_stage(key).text
        if primitive is None:
            vs, gs = vertex_stage(key).text, None
        else:
            vs, gs = wrapped_vertex_shader(key), geometry_shader(key, primitive)
        try:
            program = self.ctx.program(vertex_shader=vs, geometry_shader=gs, fragment_shader=fs)
        except moderngl.Error as error:
            stages = vs + ("" if gs is None else "\n// ---- geometry ----\n" + gs)
            raise ShaderCompileError(key, stages + "\n// ---- fragment ----\n" + fs, str(error)) from error
        self.compilations += 1
        attributes = {}
        texcoord_sets = [f"in_texcoord{index}" for index in range(MAX_TEXCOORD_SETS)]
        inputs = ("in_position", "in_position2", "in_normal", "in_normal2", "in_diffuse", "in_specular",
                  "in_psize", "in_blend_weights", "in_blend_indices", *texcoord_sets)
        for name in inputs:
            if name in program:
                attributes[name] = program[name].location  # type: ignore[union-attr]
        for stage in key.stages:
            sampler = f"texture_{stage.stage}"
            if sampler in program:
                program[sampler].value = stage.stage  # type: ignore[union-attr]  # unit = D3D9 stage
        uniforms = [
            (uniform, program[uniform.name])
            for uniform in program_uniforms(key)
            if uniform.name in program  # optimised away by the GLSL compiler otherwise
        ]
        by_part: list[list[tuple[Uniform, Any]]] = [[] for _ in PARTS]
        for uniform, location in uniforms:
            by_part[uniform.part].append((uniform, location))
        cached = CachedProgram(program, vs, fs, attributes=attributes, uniforms=uniforms, by_part=by_part,
                               part_tokens=[None] * len(PARTS), geometry_source=gs)
        self.programs[cache_key] = cached
        if primitive is None:
            self._last_key, self._last_program = key, cached
        return cached

    def cache_info(self) -> dict[str, int]:
        return {
            "programs": len(self.programs),
            "hits": self.hits,
            "misses": self.misses,
            "compilations": self.compilations,
            "textures": len(self.textures.textures),
            "texture_uploads": self.textures.uploads,
            "sampler_objects": self.textures.sampler_objects,
        }

    def _upload(self, cached: CachedProgram, constants: FFConstants) -> None:
        if constants.parts:
            batch = constants.batch
            for index, part in enumerate(constants.parts):
                if cached.part_tokens[index] is not part:
                    cached.part_tokens[index] = part
                    if batch is not None and index in BATCHED_PARTS:
                        self._upload_rows(cached, index, batch, constants.batch_index)
                    else:
                        self._upload_uniforms(cached, cached.by_part[index], constants)
        else:
            self._upload_uniforms(cached, cached.uniforms, constants)

    @staticmethod
    def _upload_rows(cached: CachedProgram, part: int, batch: ConstantsBatch, index: int) -> None:
        """A batched draw's uniforms of constants part ``part``: the bytes of every draw of the batch
        are packed at once, on the first draw that needs them."""
        if cached.batch is not batch:
            cached.batch, cached.batch_rows = batch, {}
        entries = cached.batch_rows.get(part)
        if entries is None:
            entries = []
            for uniform, location in cached.by_part[part]:
                rows = batch.packed.get(uniform.name)
                if rows is None:
                    rows = batch.packed[uniform.name] = uniform.rows(batch.arrays[uniform.source])
                entries.append((uniform.name, location, rows))
            cached.batch_rows[part] = entries
        uploaded, sources = cached.uploaded, cached.sources
        for name, location, rows in entries:
            data = rows[index]
            sources[name] = None  # packed from a batch: no FFConstants value to recognise
            if uploaded.get(name) != data:
                location.write(data)
                uploaded[name] = data

    @staticmethod
    def _upload_uniforms(cached: CachedProgram, uniforms: list[tuple[Uniform, Any]],
                         constants: FFConstants) -> None:
        for uniform, location in uniforms:
            name = uniform.name
            source = getattr(constants, uniform.constants_field)
            if cached.sources.get(name) is source:
                continue
            cached.sources[name] = source
            data = uniform.data(constants)
            elements = uniform.length or (len(source) if uniform.sized_by else 0)
            if elements and location.array_length < elements:
                # the GLSL compiler keeps an array only up to the highest index the code reads
                data = data[: len(data) // elements * location.array_length]
            if cached.uploaded.get(name) != data:
                location.write(data)
                cached.uploaded[name] = data

    # --- targets --------------------------------------------------------------------------------
    def create_target(self, width: int, height: int) -> GLTarget:
        """A colour buffer and a depth-stencil buffer of their own, in one framebuffer (the back buffer)."""
        with self.gl:
            self._free_doomed()
            target = self._new_target(self._color_buffer(width, height), self._depth_stencil(width, height))
            target.owns_buffers = True
            return target

    def create_color_buffer(self, width: int, height: int) -> GLColorBuffer:
        with self.gl:
            self._free_doomed()
            return self._color_buffer(width, height)

    def _color_buffer(self, width: int, height: int) -> GLColorBuffer:
        # sRGB-capable storage, read and written as RGBA8 while GL_FRAMEBUFFER_SRGB is off (pixel_ops)
        texture = self.ctx.texture((width, height), 4, internal_format=GL_SRGB8_ALPHA8)
        return GLColorBuffer(width, height, texture.glo, GL_TEXTURE_2D, texture=texture)

    def texture_color_buffer(
        self, texture: Any, face: int, level: int, width: int, height: int
    ) -> GLColorBuffer:
        """Level ``level`` of face ``face`` of the GL texture of ``texture`` (a TextureSource) as a colour
        buffer: draws into it are what the samplers read."""
        with self.gl:
            self._free_doomed()
            record = self.textures.texture(texture)
            self.textures.units.pop(0, None)  # texture() left it bound to unit 0
            target = GL_TEXTURE_CUBE_MAP_POSITIVE_X + face if texture.face_count > 1 else GL_TEXTURE_2D
            source = weakref.ref(texture)
            return GLColorBuffer(width, height, record.name, target, level, source=source, face=face)

    def create_depth_stencil(self, width: int, height: int) -> GLDepthStencil:
        with self.gl:
            self._free_doomed()
            return self._depth_stencil(width, height)

    def _depth_stencil(self, width: int, height: int) -> GLDepthStencil:
        renderbuffer = self.ctx.depth_renderbuffer((width, height))
        self.pixel_ops.depth_stencil_storage(renderbuffer.glo, width, height)  # D3DFMT_D24S8
        return GLDepthStencil(width, height, renderbuffer, GL_DEPTH_STENCIL_ATTACHMENT)

    def target(self, color: GLColorBuffer, depth: GLDepthStencil | None) -> GLTarget:
        """The framebuffer drawing into ``color`` with ``depth`` (None: no depth buffer), made once."""
        found = self._targets.get((id(color), id(depth)))
        if found is not None:
            return found
        with self.gl:
            self._free_doomed()
            return self._new_target(color, depth)

    def _new_target(self, color: GLColorBuffer, depth: GLDepthStencil | None) -> GLTarget:
        fns = self.functions
        name = fns.new_framebuffer()
        fns.bind_framebuffer(GL_FRAMEBUFFER, name)
        fns.framebuffer_texture_2d(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, color.target, color.name,
                                   color.level)
        if depth is not None:
            fns.framebuffer_renderbuffer(GL_FRAMEBUFFER, depth.attachment, GL_RENDERBUFFER,
                                         depth.renderbuffer.glo)
        status = fns.check_framebuffer_status(GL_FRAMEBUFFER)
        if status != GL_FRAMEBUFFER_COMPLETE:
            fns.delete_framebuffer(name)
            raise RuntimeError(f"the GL framebuffer of a {color.width}x{color.height} target is incomplete "
                               f"({status:#x})")
        fbo = self.ctx.detect_framebuffer(name)
        fbo.viewport = (0, 0, color.width, color.height)
        self._target = None  # moderngl still believes its framebuffer bound: bind through it next time
        target = GLTarget(color.width, color.height, fbo, color, depth, framebuffer_name=name)
        self._targets[(id(color), id(depth))] = target
        return target

    def write_color(self, buffer: GLColorBuffer, x: int, y: int, rgba: np.ndarray) -> None:
        """Writes (h, w, 4) uint8 RGBA pixels at (x, y) of ``buffer`` (row 0 the top row, as D3D9's)."""
        data = np.ascontiguousarray(rgba, dtype=np.uint8)
        height, width = data.shape[:2]
        with self.gl:
            if buffer.texture is not None:
                buffer.texture.write(data, viewport=(x, y, width, height), alignment=1)
                return
            tex = self.textures.functions
            tex.active_texture(GL_TEXTURE0)
            bind_target = GL_TEXTURE_2D if buffer.target == GL_TEXTURE_2D else 0x8513  # GL_TEXTURE_CUBE_MAP
            tex.bind_texture(bind_target, buffer.name)
            tex.pixel_store(0x0CF5, 1)  # GL_UNPACK_ALIGNMENT
            tex.tex_sub_image_2d(buffer.target, buffer.level, x, y, width, height, GL_RGBA, GL_UNSIGNED_BYTE,
                                 data.ctypes.data)
            self.textures.units.pop(0, None)

    def texture_rendered(self, texture: Any, face: int, level: int) -> None:
        """Says that level ``level`` of face ``face`` of ``texture`` was drawn or written into on the GPU
        (through its texture_color_buffer) at its current level version: nothing to upload."""
        record = self.textures.textures.get(identity(texture))
        if record is not None and record.source() is texture:
            record.uploaded[face][level] = texture.level_version(face, level)

    def release_buffer(self, buffer: GLColorBuffer | GLDepthStencil) -> None:
        """Frees a colour or depth-stencil buffer and the framebuffers that use it."""
        if buffer.finalizer is not None:
            buffer.finalizer.detach()
        if self.gl.abandoned is not None:
            return
        with self.gl:
            self._release_buffer(buffer)
            self._free_doomed()

    def _release_buffer(self, buffer: GLColorBuffer | GLDepthStencil) -> None:
        if buffer.freed:
            return
        buffer.freed = True
        for target in list(self._targets.values()):
            if target.color is buffer or target.depth is buffer:
                self._release_target(target)
        if isinstance(buffer, GLDepthStencil):
            buffer.renderbuffer.release()
        elif buffer.texture is not None:
            buffer.texture.release()

    def _use(self, target: GLTarget) -> None:
        # the context is shared: other code (a transform-feedback test, a second device) may have bound
        # another framebuffer since
        if self._target is not target or self.ctx.fbo is not target.fbo:
            target.fbo.use()
            self._target = target
            self._raster = None

    def clear(
        self,
        target: GLTarget,
        rects: list[tuple[int, int, int, int]],
        color: int | None,
        z: float | None,
        stencil: int | None = None,
        srgb: bool = False,
    ) -> None:
        with self.gl:
            self._clear(target, rects, color, z, stencil, srgb)

    def _clear(
        self,
        target: GLTarget,
        rects: list[tuple[int, int, int, int]],
        color: int | None,
        z: float | None,
        stencil: int | None = None,
        srgb: bool = False,
    ) -> None:
        self._use(target)
        fbo = target.fbo
        self._raster = None
        self.ctx.disable(moderngl.BLEND)
        self.functions.depth_range(0.0, 1.0)
        # D3D9: a colour clear is encoded to sRGB while SRGBWRITEENABLE is on (oracle scene scissor_srgb)
        self.pixel_ops.set_srgb(srgb and color is not None)
        depth = target.depth
        whole = [(0, 0, target.width, target.height)]
        if (stencil is None and z is not None and depth is not None and depth.stencil_value is not None
                and rects == whole):
            # A depth clear that keeps the stencil makes llvmpipe keep every sample's stencil bits (a
            # 640x480 D24S8 clear then takes twice as long); where the whole stencil holds one value,
            # clearing it to that value too leaves the same bits, faster.
            stencil = depth.stencil_value
        if stencil is not None:
            boxes = [(x1, y1, x2 - x1, y2 - y1) for x1, y1, x2, y2 in rects if x2 > x1 and y2 > y1]
            self.pixel_ops.clear_stencil(boxes, stencil, srgb)
            if depth is not None:
                depth.stencil_value = (stencil & 0xFF) if rects == whole else None
        if color is None and z is None:
            fbo.scissor = None
            fbo.use()
            return
        # D3D9: Clear ignores COLORWRITEENABLE and ZWRITEENABLE; the flags alone pick the buffers.
        fbo.color_mask = (color is not None,) * 4
        fbo.depth_mask = z is not None
        c = color or 0
        rgba = (
            ((c >> 16) & 255) / 255.0,
            ((c >> 8) & 255) / 255.0,
            (c & 255) / 255.0,
            ((c >> 24) & 255) / 255.0,
        )
        for x1, y1, x2, y2 in rects:
            if x2 > x1 and y2 > y1:
                box = (x1, y1, x2 - x1, y2 - y1)
                fbo.scissor = box
                fbo.clear(*rgba, depth=1.0 if z is None else z, viewport=box)
        fbo.scissor = None
        # back to writing everything (GL takes the masks at the next bind); draws apply their own
        fbo.color_mask = (True,) * 4
        fbo.depth_mask = True
        fbo.use()

    def read_color(self, target: GLTarget | GLColorBuffer) -> np.ndarray:
        if isinstance(target, GLColorBuffer):
            target = self.target(target, None)
        out = np.empty((target.height, target.width, 4), dtype=np.uint8)
        with self.gl:
            self.pixel_ops.set_srgb(False)  # read the bytes as stored
            target.fbo.read_into(out, viewport=(0, 0, target.width, target.height), components=4, alignment=1)
        # GL's row 0 is D3D's top row: the projection flips y, so no flip here.
        return out

    def read_bgra_into(self, target: GLTarget | GLColorBuffer, out: np.ndarray) -> None:
        """Reads the target straight into ``out`` ((H, 4 W) uint8) in D3DFMT_X8R8G8B8's byte order."""
        if isinstance(target, GLColorBuffer):
            target = self.target(target, None)
        if out.shape != (target.height, 4 * target.width) or not out.flags.c_contiguous:
            raise ValueError(f"read_bgra_into needs a contiguous ({target.height}, {4 * target.width}) array")
        with self.gl:
            self._use(target)
            self.pixel_ops.set_srgb(False)
            self.functions.pixel_store(GL_PACK_ALIGNMENT, 1)
            self.functions.read_pixels(0, 0, target.width, target.height, GL_BGRA, GL_UNSIGNED_BYTE,
                                       out.ctypes.data)

    # --- drawing --------------------------------------------------------------------------------
    def _apply_raster(self, raster: RasterState) -> None:
        # the device hands the same object while the state is unchanged: no field-by-field comparison
        if raster is self._raster or raster == self._raster:
            return
        fbo = self._target.fbo  # type: ignore[union-attr]
        self._apply_cull(raster.cull)
        self.functions.polygon_mode(GL_FRONT_AND_BACK, _POLYGON_MODES.get(raster.fill, GL_FILL))
        self._apply_depth_test(raster)
        fbo.depth_mask = raster.z_write
        fbo.color_mask = tuple(bool(raster.color_write & bit) for bit in _COLOR_WRITE_BITS)
        self._apply_blend(raster)
        x, y, w, h = raster.viewport
        fbo.viewport = (x, y, w, h)
        x0, y0, x1, y1 = raster.draw_box(self._target.width, self._target.height)  # type: ignore[union-attr]
        # D3D9: SCISSORTESTENABLE keeps drawing inside SetScissorRect's rectangle (and the viewport)
        fbo.scissor = (x0, y0, x1 - x0, y1 - y0) if raster.scissor is not None else (x, y, w, h)
        self.pixel_ops.apply(raster)
        # moderngl hands a framebuffer's colour and depth masks to GL when it is bound (use) or
        # cleared: bind again so the masks just set are the ones GL draws with
        fbo.use()
        self.functions.depth_range(*raster.depth_range)
        self._raster = raster

    def _apply_vertex_ops(self, key: ShaderKey, raster: RasterState) -> None:
        """The clip distances the program writes, and who sizes points: the program or glPointSize."""
        count = key.clip_plane_count
        if count != self._clip_distances:
            for i in range(min(count, self._clip_distances), max(count, self._clip_distances)):
                (self.functions.enable if i < count else self.functions.disable)(GL_CLIP_DISTANCE0 + i)
            self._clip_distances = count
        if key.writes_point_size != self._program_point_size:
            switch = self.functions.enable if key.writes_point_size else self.functions.disable
            switch(GL_PROGRAM_POINT_SIZE)
            self._program_point_size = key.writes_point_size
        if not key.writes_point_size and self.ctx.point_size != raster.point_size:
            self.ctx.point_size = raster.point_size

    def _apply_cull(self, cull: int) -> None:
        # D3D9 front faces are clockwise on screen; with y flipped into GL they are GL's CCW ones.
        culled = {d3d.D3DCULL_CW: "front", d3d.D3DCULL_CCW: "back"}.get(cull)
        if culled is None:
            self.ctx.disable(moderngl.CULL_FACE)
            return
        self.ctx.enable(moderngl.CULL_FACE)
        self.ctx.front_face, self.ctx.cull_face = "ccw", culled

    def _apply_depth_test(self, raster: RasterState) -> None:
        # without z clipping, fragments beyond the near and far planes are kept (their depth clamped,
        # which no depth test reads)
        (self.functions.disable if raster.z_clip else self.functions.enable)(GL_DEPTH_CLAMP)
        if raster.z_enable:
            self.ctx.enable(moderngl.DEPTH_TEST)
            self.ctx.depth_func = _DEPTH_FUNCS.get(raster.z_func, _DEPTH_FUNCS[d3d.D3DCMP_LESSEQUAL])
        else:
            self.ctx.disable(moderngl.DEPTH_TEST)

    def _apply_blend(self, raster: RasterState) -> None:
        if not raster.blend:
            self.ctx.disable(moderngl.BLEND)
            return
        self.ctx.enable(moderngl.BLEND)
        self.ctx.blend_func = (
            _BLEND.get(raster.src_blend, moderngl.ONE),
            _BLEND.get(raster.dest_blend, moderngl.ZERO),
            _BLEND.get(raster.src_blend_alpha, moderngl.ONE),
            _BLEND.get(raster.dest_blend_alpha, moderngl.ZERO),
        )
        self.ctx.blend_equation = (
            _BLEND_OPS.get(raster.blend_op, moderngl.FUNC_ADD),
            _BLEND_OPS.get(raster.blend_op_alpha, moderngl.FUNC_ADD),
        )

    def _vertex_buffer(self, call: DrawCall, size: int) -> tuple[moderngl.Buffer, GLBuffer | None, int]:
        if call.source is None:
            data = call.vertices[:size]
            if self._stream.size < size:
                self._stream.orphan(max(size, 2 * self._stream.size))
            self._stream.write(data)
            return self._stream, None, 0
        record = self._gl_buffer(call.source, call.source_version)
        return record.buffer, record, call.source_offset

    def _gl_buffer(self, source: Any, version: int) -> GLBuffer:
        """The GL copy of a D3D buffer, uploaded again when its version moved (after an Unlock)."""
        record = self._buffers.get(identity(source))
        if record is not None and record.source() is not source:
            self._free(record)  # its D3D buffer died and another one took its id
            record = None
        if record is None:
            record = GLBuffer(identity(source), weakref.ref(source), version, self.ctx.buffer(source.data))
            record.source = _watched(source, self._doomed, record)
            self._buffers[record.key] = record
        elif record.version != version:
            # the same GL buffer, its storage orphaned: vertex arrays that name it stay valid, and a
            # draw still reading the old contents does not stall the upload
            data = source.data
            record.buffer.orphan(data.nbytes)
            record.buffer.write(data)
            record.version = version
        return record

    def forget_buffer(self, source: object) -> None:
        """Frees the GL copy of a released D3D buffer and the vertex arrays that read it."""
        if self.gl.abandoned is not None:
            return
        with self.gl:
            record = self._buffers.get(identity(source))
            if record is not None and record.source() is source:
                self._free(record)
            self._free_doomed()

    def forget_texture(self, source: object) -> None:
        """Frees the GL texture of a released D3D texture."""
        if self.gl.abandoned is not None:
            return
        with self.gl:
            self.textures.forget(source)
            self._free_doomed()

    def _free(self, record: GLBuffer) -> None:
        if record.freed:
            return
        record.freed = True
        if self._buffers.get(record.key) is record:
            del self._buffers[record.key]
        for vao_key in list(record.vertex_arrays):
            self._drop_vertex_array(vao_key)
        record.buffer.release()

    def _free_doomed(self) -> None:
        while self._doomed:
            doomed = self._doomed.popleft()
            if isinstance(doomed, GLTarget):
                self._release_target(doomed)
            elif isinstance(doomed, (GLColorBuffer, GLDepthStencil)):
                self._release_buffer(doomed)
            elif isinstance(doomed, GLTexture):
                self.textures.free(doomed)
            else:
                self._free(doomed)

    def _drop_vertex_array(self, vao_key: tuple[Any, ...]) -> None:
        vao, records = self._vaos.pop(vao_key)
        for record in records:
            record.vertex_arrays.discard(vao_key)
        vao.release()

    def _vertex_array(
        self,
        cached: CachedProgram,
        call: DrawCall,
        buffer: moderngl.Buffer,
        offset: int,
        index_buffer: tuple[moderngl.Buffer, int] | None,
        sources: tuple[GLBuffer | None, ...],
        streams: dict[int, tuple[moderngl.Buffer, int, int]] | None = None,
        conversions: dict[str, moderngl.Buffer] | None = None,
    ) -> moderngl.VertexArray:
        index = index_buffer[0] if index_buffer is not None else None
        if streams is None:
            vao_key: tuple[Any, ...] = (cached.program, buffer, offset, call.layout.fvf, call.stride, index)
        else:
            vao_key = (cached.program, buffer, offset, call.layout, call.stride, index,
                       tuple(streams.items()), tuple(conversions or ()))
        found = self._vaos.get(vao_key)
        if found is not None:
            return found[0]
        if len(self._vaos) >= MAX_VERTEX_ARRAYS:
            self._drop_vertex_array(next(iter(self._vaos)))
        if index_buffer is not None:
            vao = self.ctx.vertex_array(
                cached.program, [], index_buffer=index_buffer[0], index_element_size=index_buffer[1]
            )
        else:
            vao = self.ctx.vertex_array(cached.program, [])
        bind_vertex_attributes(vao, cached.attributes, call.layout, buffer, offset, call.stride, streams,
                               conversions)
        records = tuple(record for record in sources if record is not None)  # the GL buffers it reads
        self._vaos[vao_key] = (vao, records)
        for record in records:
            record.vertex_arrays.add(vao_key)
        return vao

    def draw(self, target: GLTarget, call: DrawCall) -> None:
        with self.gl:
            if self._doomed:
                self._free_doomed()
            self._draw(target, call)

    defers_commands = True

    def admit(self) -> None:
        """Raises at a draw's or a clear's own call what running it would raise: a context this process
        may not use (a forked child's)."""
        self.gl.check_usable()

    def execute(self, commands: list[Command]) -> None:
        """Runs a device's recorded draws and clears in order, the context made current once."""
        with self.gl:
            if self._doomed:
                self._free_doomed()
            run: tuple[GLTarget, DrawCall, CachedProgram, moderngl.VertexArray] | None = None
            for target, command in commands:
                if not isinstance(command, DrawCall):
                    run = None
                    self._clear(target, command.rects, command.color, command.z, command.stencil,
                                command.srgb)
                elif run is not None and target is run[0] and _continues_run(run[1], command):
                    # the program, raster state, buffers, vertex array and textures of the run's first draw
                    cached, vao = run[2], run[3]
                    needed = vertex_indices(command.primitive_type, command.primitive_count)[0]
                    self._upload(cached, command.constants)  # type: ignore[arg-type]
                    self._count_render(target, vao, _RUN_MODES[command.primitive_type], needed,
                                       command.index_start)
                else:
                    run = self._draw(target, command)

    def _draw(
        self, target: GLTarget, call: DrawCall
    ) -> tuple[GLTarget, DrawCall, CachedProgram, moderngl.VertexArray] | None:
        """Draws ``call``; returns what a following draw of the same run reuses (None: the call cannot
        start a run)."""
        self._use(target)
        needed, topology = vertex_indices(call.primitive_type, call.primitive_count)
        cached = self._program(call.key, topology)
        self._upload(cached, call.constants)
        self._apply_raster(call.raster)
        size = call.vertex_count * call.stride
        buffer, vertex_record, offset = self._vertex_buffer(call, size)
        index_buffer: tuple[moderngl.Buffer, int] | None = None
        index_record = None
        first = 0
        if call.index_source is not None:
            index_record = self._gl_buffer(call.index_source, call.index_source.version)  # type: ignore[attr-defined]
            index_buffer = (index_record.buffer, call.index_source.dtype.itemsize)  # type: ignore[attr-defined]
            first = call.index_start
        elif call.indices is not None:
            indices = np.ascontiguousarray(call.indices, dtype=np.uint32)
            if self._index_stream.size < indices.nbytes:
                self._index_stream.orphan(max(indices.nbytes, 2 * self._index_stream.size))
            self._index_stream.write(indices)
            index_buffer = (self._index_stream, 4)
        if call.key.stages:
            self.textures.bind(call.key.stages, call.textures, call.samplers)
        if call.raster.stencil_test is not None and target.depth is not None:
            target.depth.stencil_value = None  # the draw may write stencil values
        self._apply_vertex_ops(call.key, call.raster)
        if call.layout.declared:
            streams, conversions, records = self._declared_inputs(cached, call)
            self._declared = (streams, conversions)
            vao = self._vertex_array(cached, call, buffer, offset, index_buffer,
                                     (vertex_record, index_record, *records), streams, conversions)
        else:
            self._declared = (None, None)
            sources = (vertex_record, index_record)
            vao = self._vertex_array(cached, call, buffer, offset, index_buffer, sources)
        if target.counting:
            with self._query:
                self._render(vao, call, topology, needed, first, buffer, offset, vertex_record)
            target.samples_passed += self._query.samples
        else:
            self._render(vao, call, topology, needed, first, buffer, offset, vertex_record)
        if call.source is None or call.layout.declared or call.primitive_type not in _RUN_MODES:
            return None  # memory vertices share one stream buffer; declared streams vary; lines add points
        if call.index_source is None and call.indices is not None:
            return None
        return target, call, cached, vao

    def _count_render(self, target: GLTarget, vao: moderngl.VertexArray, mode: int, needed: int,
                      first: int) -> None:
        if target.counting:
            with self._query:
                vao.render(mode, vertices=needed, first=first)
            target.samples_passed += self._query.samples
        else:
            vao.render(mode, vertices=needed, first=first)

    def _render(self, vao: moderngl.VertexArray, call: DrawCall, topology: str, needed: int, first: int,
                buffer: moderngl.Buffer, offset: int, vertex_record: GLBuffer | None) -> None:
        vao.render(_MODES[topology], vertices=needed, first=first)
        if call.raster.last_pixel and topology in ("lines", "line_strip"):
            # D3D9: LASTPIXEL TRUE (the default) draws a line's last pixel, which GL's diamond-exit
            # rule leaves out (D3DRENDERSTATETYPE; Windows draws it, Wine does not: the oracle's README):
            # each line-list segment's end vertex, a strip's last vertex, drawn as a one-pixel point.
            if call.indices is not None:
                drawn = np.asarray(call.indices[:needed], dtype=np.uint32)
            else:
                drawn = np.arange(first, first + needed, dtype=np.uint32)
            ends = np.ascontiguousarray(drawn[1::2] if topology == "lines" else drawn[-1:], dtype=np.uint32)
            if self._index_stream.size < ends.nbytes:
                self._index_stream.orphan(max(ends.nbytes, 2 * self._index_stream.size))
            self._index_stream.write(ends)
            points = self._program(call.key, "points")
            self._upload(points, call.constants)
            point_vao = self._vertex_array(points, call, buffer, offset, (self._index_stream, 4),
                                           (vertex_record, None), *self._declared)
            point_vao.render(moderngl.POINTS, vertices=ends.size)

    def count_samples(self, target: GLTarget, on: bool) -> None:
        """Starts (or stops) counting the samples of the target's draws that pass depth and stencil."""
        target.counting = on

    def samples_passed(self, target: GLTarget) -> int:
        """The samples counted so far (GL_SAMPLES_PASSED of every draw while counting)."""
        return target.samples_passed

    def _declared_inputs(
        self, cached: CachedProgram, call: DrawCall
    ) -> tuple[dict[int, tuple[moderngl.Buffer, int, int]], dict[str, moderngl.Buffer], list[GLBuffer]]:
        """The GL buffer, offset and stride of each stream besides 0 a declared draw reads, the buffers of
        the elements converted for it (written now), and the GL copies of D3D buffers they read."""
        streams: dict[int, tuple[moderngl.Buffer, int, int]] = {}
        records: list[GLBuffer] = []
        for stream in call.streams:
            if stream.source is None:
                data = stream.vertices[: call.vertex_count * stream.stride]
                scratch = self._streams.get(stream.stream)
                if scratch is None or scratch.size < max(data.nbytes, 1):
                    if scratch is not None:
                        scratch.release()
                    scratch = self._streams[stream.stream] = self.ctx.buffer(
                        reserve=max(data.nbytes, 1 << 12), dynamic=True)
                scratch.write(data)
                streams[stream.stream] = (scratch, 0, stream.stride)
            else:
                record = self._gl_buffer(stream.source, stream.source_version)
                records.append(record)
                streams[stream.stream] = (record.buffer, stream.source_offset, stream.stride)
        conversions: dict[str, moderngl.Buffer] = {}
        inputs = {s.stream: (s.vertices, s.stride) for s in call.streams}
        inputs[0] = (call.vertices, call.stride)
        for name in cached.attributes:
            element = call.layout.element(ATTRIBUTE_ELEMENTS.get(name, ""))
            if element is None or direct_format(element) is not None:
                continue
            data, stride = inputs.get(element.stream, (np.zeros(0, np.uint8), 0))
            values = converted(element, data, stride, call.vertex_count)
            scratch = self._conversions.get(element.name)
            if scratch is None or scratch.size < max(values.nbytes, 1):
                if scratch is not None:
                    scratch.release()
                scratch = self._conversions[element.name] = self.ctx.buffer(
                    reserve=max(values.nbytes, 1 << 12), dynamic=True)
                # a released buffer may be named by cached vertex arrays: drop those
                for vao_key in [k for k in self._vaos if len(k) > 7 and element.name in k[7]]:
                    self._drop_vertex_array(vao_key)
            scratch.write(values)
            conversions[element.name] = scratch
        return streams, conversions, records

    def free_with(self, owner: object, target: GLTarget | GLColorBuffer | GLDepthStencil) -> None:
        """Frees ``target``'s GL objects when ``owner`` is garbage-collected before release_target (or
        release_buffer)."""
        target.finalizer = weakref.finalize(owner, self._doomed.append, target)
        target.finalizer.atexit = False

    def release_target(self, target: GLTarget) -> None:
        """Frees a released device's framebuffer and its colour and depth buffers."""
        if target.finalizer is not None:
            target.finalizer.detach()
        if self.gl.abandoned is not None:
            return  # a forked child's copy of the parent's objects: nothing to free here
        with self.gl:
            self._release_target(target)
            self._free_doomed()

    def _release_target(self, target: GLTarget) -> None:
        key = (id(target.color), id(target.depth))
        if self._targets.get(key) is target:
            del self._targets[key]
        if self._target is target:
            self._target = None
            self._raster = None
        if self.ctx.fbo is target.fbo:
            # Leave the context bound to a live framebuffer, so code that restores the current one does
            # not meet a released object.
            self.scratch_framebuffer().use()
        if target.framebuffer_name:
            self.functions.delete_framebuffer(target.framebuffer_name)
            target.framebuffer_name = 0
        else:
            target.fbo.release()
        if target.owns_buffers:
            self._release_buffer(target.color)
            if target.depth is not None:
                self._release_buffer(target.depth)

    def scratch_framebuffer(self) -> moderngl.Framebuffer:
        """A 1x1 framebuffer of the backend's own, for work that draws no pixels (made once)."""
        with self.gl:
            if self._scratch is None:
                self._scratch = self.ctx.framebuffer([self.ctx.renderbuffer((1, 1))])
            return self._scratch

    # --- beyond D3D9 ----------------------------------------------------------------------------
    def gl_objects(self, margin: int = 1024) -> dict[str, int]:
        """How many buffers, renderbuffers, framebuffers, vertex arrays and programs GL holds alive in
        this context, after freeing the GL copies of garbage-collected buffers. GL is asked (glIs*) of every
        name up to the one it hands out next, or ``margin`` past the highest live one where names are
        reused. For soak tests: the counts stay flat when nothing leaks."""
        with self.gl:
            self._free_doomed()
            counts = {}
            for kind, alive in self.functions.is_object.items():
                bound = self.functions.next_name(kind)
                count, name, last = 0, 1, 0
                while name <= max(bound, last + margin):
                    if alive(name):
                        count, last = count + 1, name
                    name += 1
                counts[kind] = count
            return counts

def shared_backend(kind: str | None = None) -> GLBackend:
    """The GL backend of the process's GL context (one per context: devices share its program cache)."""
    context = shared_context(kind)
    with context:
        if context.backend is None:
            context.backend = GLBackend(context)
        backend: GLBackend = context.backend
        return backend


def identity(obj: object) -> int:
    """What id() gives (distinct for live objects; the callers check the object itself too), without the
    audit event id() raises on every call."""
    return object.__hash__(obj)


def _watched(source: Any, doomed: deque[GLBuffer], record: GLBuffer) -> weakref.ref[Any]:
    """A weak reference to ``source`` that queues ``record`` for freeing when ``source`` is collected
    (only queues: a collection may run on any thread, in the middle of any GL call)."""
    return weakref.ref(source, lambda _ref: doomed.append(record))


def bind_vertex_attributes(
    vao: moderngl.VertexArray,
    attributes: dict[str, int],
    layout: Any,
    buffer: moderngl.Buffer,
    offset: int,
    stride: int,
    streams: dict[int, tuple[moderngl.Buffer, int, int]] | None = None,
    conversions: dict[str, moderngl.Buffer] | None = None,
) -> None:
    """Binds a program's vertex inputs (name -> location) to the vertices' elements: those of stream 0 in
    ``buffer`` at ``offset`` every ``stride`` bytes, those of other streams where ``streams`` says, those
    converted on the CPU from ``conversions`` (four floats each). An input whose element the vertex lacks
    stays unbound: GL reads (0, 0, 0, 1) for it."""
    for name, location in attributes.items():
        element = layout.element(ATTRIBUTE_ELEMENTS.get(name, ""))
        if element is None:
            continue
        if conversions is not None and element.name in conversions:
            vao.bind(location, "f", conversions[element.name], "4f", offset=0, stride=16)
            continue
        fmt = direct_format(element)
        if fmt is None:
            continue  # converted elements come through ``conversions``
        if element.name == "position2" or (
            element.name == "position" and layout.position_kind is not PositionKind.XYZRHW
        ):
            # D3D9 ignores the input W of XYZW (the vertex stage reads a vec3)
            fmt = "3f" if fmt == "4f" else fmt
        if element.stream == 0:
            source, start, step = buffer, offset, stride
        elif streams is not None and element.stream in streams:
            source, start, step = streams[element.stream]
        else:
            continue
        vao.bind(location, "f", source, fmt, offset=start + element.offset, stride=step)


_RUN_MODES = {
    d3d.D3DPT_POINTLIST: moderngl.POINTS,
    d3d.D3DPT_TRIANGLELIST: moderngl.TRIANGLES,
    d3d.D3DPT_TRIANGLESTRIP: moderngl.TRIANGLE_STRIP,
    d3d.D3DPT_TRIANGLEFAN: moderngl.TRIANGLE_FAN,
}
"""The primitive types a run of draws may continue with (lines draw their last pixels apart)."""


def _continues_run(first: DrawCall, call: DrawCall) -> bool:
    """Whether ``call`` draws with everything ``first`` bound but its constants, its first index and its
    primitive count: the same key, raster state, vertex and index buffers at the same offsets, layout,
    textures and samplers."""
    return (
        call.key is first.key
        and call.raster is first.raster
        and call.source is first.source
        and call.source_offset == first.source_offset
        and call.source_version == first.source_version
        and call.index_source is first.index_source
        and call.primitive_type == first.primitive_type
        and call.layout is first.layout
        and call.stride == first.stride
        and call.textures == first.textures
        and call.samplers == first.samplers
        and not call.streams
    )
