"""GL textures of D3D textures and GL sampler objects of D3D sampler states, bound per texture stage.

A D3D texture (a ffp.drawcall.TextureSource) gets one GL texture, held by a weak reference like the
GL copies of buffers: a collected D3D texture frees its GL texture. Its levels are uploaded from
``rgba(face, level)`` only when their ``level_version`` moved (an UnlockRect). Sampler states are GL
sampler objects, one per distinct SamplerState: changing a sampler state or binding another texture
compiles nothing and uploads nothing. Texture unit = D3D9 stage number.
"""

from __future__ import annotations

import ctypes
import weakref
from collections import deque
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ... import constants as d3d
from ...ffp.drawcall import SamplerState, TextureSource
from ...ffp.stages import StageKey, TextureKind
from .context import GLContext

GL_TEXTURE_2D, GL_TEXTURE_CUBE_MAP, GL_TEXTURE_CUBE_MAP_POSITIVE_X = 0x0DE1, 0x8513, 0x8515
GL_TEXTURE_3D = 0x806F
GL_TEXTURE0, GL_UNPACK_ALIGNMENT = 0x84C0, 0x0CF5
GL_RGBA, GL_RGBA8, GL_RGBA8_SNORM, GL_UNSIGNED_BYTE, GL_BYTE = 0x1908, 0x8058, 0x8F97, 0x1401, 0x1400
GL_RGBA32F, GL_FLOAT = 0x8814, 0x1406
# texels by numpy dtype code: unsigned and signed normalised bytes, and float32 for mixed-sign formats
_TEXEL_FORMATS = {
    np.dtype(np.uint8).char: (GL_RGBA8, GL_UNSIGNED_BYTE),
    np.dtype(np.int8).char: (GL_RGBA8_SNORM, GL_BYTE),
    np.dtype(np.float32).char: (GL_RGBA32F, GL_FLOAT),
}
GL_TEXTURE_BASE_LEVEL, GL_TEXTURE_MAX_LEVEL = 0x813C, 0x813D
GL_TEXTURE_MAG_FILTER, GL_TEXTURE_MIN_FILTER = 0x2800, 0x2801
GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R = 0x2802, 0x2803, 0x8072
GL_TEXTURE_BORDER_COLOR, GL_TEXTURE_LOD_BIAS, GL_TEXTURE_MAX_ANISOTROPY = 0x1004, 0x8501, 0x84FE
GL_NEAREST, GL_LINEAR = 0x2600, 0x2601
GL_REPEAT, GL_MIRRORED_REPEAT, GL_CLAMP_TO_EDGE = 0x2901, 0x8370, 0x812F
GL_CLAMP_TO_BORDER, GL_MIRROR_CLAMP_TO_EDGE = 0x812D, 0x8743

ADDRESS_MODES = {
    d3d.D3DTADDRESS_WRAP: GL_REPEAT,
    d3d.D3DTADDRESS_MIRROR: GL_MIRRORED_REPEAT,
    d3d.D3DTADDRESS_CLAMP: GL_CLAMP_TO_EDGE,
    d3d.D3DTADDRESS_BORDER: GL_CLAMP_TO_BORDER,
    # D3D9: MIRRORONCE mirrors once about 0, then clamps (D3DTEXTUREADDRESS page): GL's
    # MIRROR_CLAMP_TO_EDGE (core since 4.4; llvmpipe offers it to 3.3 contexts as ARB/EXT)
    d3d.D3DTADDRESS_MIRRORONCE: GL_MIRROR_CLAMP_TO_EDGE,
}
"""D3DTEXTUREADDRESS -> GL wrap mode (any other value: WRAP, D3D9's default)."""

# GL min filter by (D3D MINFILTER is linear, MIPFILTER): NONE samples the base level only
_MIN_FILTERS = {
    (False, d3d.D3DTEXF_NONE): GL_NEAREST,
    (True, d3d.D3DTEXF_NONE): GL_LINEAR,
    (False, d3d.D3DTEXF_POINT): 0x2700,  # GL_NEAREST_MIPMAP_NEAREST
    (True, d3d.D3DTEXF_POINT): 0x2701,  # GL_LINEAR_MIPMAP_NEAREST
    (False, d3d.D3DTEXF_LINEAR): 0x2702,  # GL_NEAREST_MIPMAP_LINEAR
    (True, d3d.D3DTEXF_LINEAR): 0x2703,  # GL_LINEAR_MIPMAP_LINEAR
}
MAX_SAMPLERS = 1024
"""Sampler objects kept at most (the oldest is deleted first): LOD biases without end must not grow them."""


def _linear(filter_: int) -> bool:
    # D3D9: NONE and POINT sample the nearest texel; LINEAR, ANISOTROPIC and the cubic/gaussian filters
    # (which no D3D9 driver exposes) filter linearly
    return filter_ not in (d3d.D3DTEXF_NONE, d3d.D3DTEXF_POINT)


def mip_filter(sampler: SamplerState) -> int:
    """MIPFILTER as NONE, POINT or LINEAR (ANISOTROPIC and beyond filter linearly between levels)."""
    if sampler.mip_filter in (d3d.D3DTEXF_NONE, d3d.D3DTEXF_POINT):
        return sampler.mip_filter
    return d3d.D3DTEXF_LINEAR


def base_level(texture: TextureSource, sampler: SamplerState) -> int:
    """The most detailed level GL may sample: GL_TEXTURE_BASE_LEVEL.

    MAXMIPLEVEL is applied as the base level, not as GL_TEXTURE_MIN_LOD: GL measures the LOD from the
    base level's size, so the base level m selects level max(lambda, m), which is D3D9's "most detailed
    level sampled" exactly, for point and linear mip filtering alike; MIN_LOD would be relative to
    SetLOD's base level (giving lod + MAXMIPLEVEL) and would make every pixel minified.
    """
    last = max(texture.level_count - 1, 0)
    if mip_filter(sampler) == d3d.D3DTEXF_NONE:
        # D3D9: without mip filtering the LOD-th level is sampled, whatever MAXMIPLEVEL says (wined3d's
        # reading of the Windows drivers: its texture base level is the LOD alone under MIPFILTER NONE)
        return min(texture.lod, last)
    return min(max(texture.lod, sampler.max_mip_level), last)


class TextureFunctions:
    """The GL entry points for textures and sampler objects (moderngl wraps neither cube-map levels nor
    sampler objects with D3D9's address modes)."""

    def __init__(self, context: GLContext) -> None:
        def fn(name: str, *argtypes: Any) -> Any:
            address = context.get_proc(name.encode())
            if not address:
                raise OSError(f"the GL driver lacks {name}")
            return ctypes.CFUNCTYPE(None, *argtypes)(address)

        u, i, f, p = ctypes.c_uint, ctypes.c_int, ctypes.c_float, ctypes.c_void_p
        names = ctypes.POINTER(ctypes.c_uint)
        self.gen_textures = fn("glGenTextures", i, names)
        self.delete_textures = fn("glDeleteTextures", i, names)
        self.bind_texture = fn("glBindTexture", u, u)
        self.active_texture = fn("glActiveTexture", u)
        self.tex_image_2d = fn("glTexImage2D", u, i, i, i, i, i, u, u, p)
        self.tex_sub_image_2d = fn("glTexSubImage2D", u, i, i, i, i, i, u, u, p)
        self.tex_image_3d = fn("glTexImage3D", u, i, i, i, i, i, i, u, u, p)
        self.tex_sub_image_3d = fn("glTexSubImage3D", u, i, i, i, i, i, i, i, u, u, p)
        self.tex_parameter_i = fn("glTexParameteri", u, u, i)
        self.pixel_store = fn("glPixelStorei", u, i)
        self.gen_samplers = fn("glGenSamplers", i, names)
        self.delete_samplers = fn("glDeleteSamplers", i, names)
        self.bind_sampler = fn("glBindSampler", u, u)
        self.sampler_i = fn("glSamplerParameteri", u, u, i)
        self.sampler_f = fn("glSamplerParameterf", u, u, f)
        self.sampler_fv = fn("glSamplerParameterfv", u, u, ctypes.POINTER(ctypes.c_float))

    def new_texture(self) -> int:
        name = ctypes.c_uint(0)
        self.gen_textures(1, ctypes.byref(name))
        return name.value

    def new_sampler(self) -> int:
        name = ctypes.c_uint(0)
        self.gen_samplers(1, ctypes.byref(name))
        return name.value


@dataclass(eq=False)
class GLTexture:
    """The GL copy of a D3D texture, held by a weak reference to the D3D texture."""

    key: int  # identity(D3D texture)
    source: weakref.ref[Any]
    name: int  # the GL texture
    target: int
    texels: np.dtype  # of the source's rgba(): uint8, int8 (signed) or float32 (mixed signs)
    uploaded: list[list[int]]  # per face and level: the level_version last uploaded (-1: never)
    version: int = -1  # the texture's version when its levels were last compared
    base: int = -1  # GL_TEXTURE_BASE_LEVEL as last set
    freed: bool = False


@dataclass
class GLTextures:
    """The GL textures and sampler objects of one GL backend (its caller holds the context's lock)."""

    functions: TextureFunctions
    doomed: deque[Any]
    textures: dict[int, GLTexture] = field(default_factory=dict)
    samplers: dict[SamplerState, int] = field(default_factory=dict)
    uploads: int = 0  # levels uploaded
    sampler_objects: int = 0  # sampler objects made
    # per texture unit: (identity of the texture source, its version, base level, sampler object) bound
    # there last, so that a draw with the same texture and sampler makes no GL call (a freed texture
    # clears it: a collected source's identity may be reused only after its GL texture was freed)
    units: dict[int, tuple[int, int, int, int]] = field(default_factory=dict)
    last_sampler: dict[int, tuple[SamplerState, int]] = field(default_factory=dict)

    def bind(self, stages: tuple[StageKey, ...], textures: tuple[TextureSource | None, ...],
             samplers: tuple[SamplerState | None, ...]) -> None:
        """Binds each sampling stage's texture and sampler object to the unit of its stage number."""
        fns = self.functions
        switched = False
        for stage, texture, sampler in zip(stages, textures, samplers, strict=False):
            if texture is None or stage.texture is TextureKind.NONE:
                continue
            state = sampler or SamplerState()
            base = base_level(texture, state)
            # the device hands the same SamplerState object while the sampler states are unchanged: look
            # its sampler object up by identity, not by hashing its eleven fields
            memo = self.last_sampler.get(stage.stage)
            if memo is not None and memo[0] is state:
                sampler_name = memo[1]
            else:
                sampler_name = self.sampler(state)
                self.last_sampler[stage.stage] = (state, sampler_name)
            bound = (object.__hash__(texture), texture.version, base, sampler_name)
            if self.units.get(stage.stage) == bound:
                continue
            fns.active_texture(GL_TEXTURE0 + stage.stage)
            switched = True
            record = self.texture(texture)
            fns.bind_texture(record.target, record.name)
            if record.base != base:
                fns.tex_parameter_i(record.target, GL_TEXTURE_BASE_LEVEL, base)
                record.base = base
            fns.bind_sampler(stage.stage, sampler_name)
            self.units[stage.stage] = bound
        if switched:
            fns.active_texture(GL_TEXTURE0)

    # --- textures -------------------------------------------------------------------------------
    def texture(self, source: TextureSource) -> GLTexture:
        """The GL texture of ``source``, its changed levels uploaded (left bound to the active unit)."""
        key = object.__hash__(source)
        record = self.textures.get(key)
        if record is not None and record.source() is not source:
            self.free(record)  # its D3D texture died and another one took its id
            record = None
        if record is None:
            record = self._new(source, key)
        if record.version != source.version:
            self._upload(record, source)
        return record

    def _new(self, source: TextureSource, key: int) -> GLTexture:
        cube = source.kind == TextureKind.CUBE
        volume = source.kind == TextureKind.VOLUME
        record = GLTexture(
            key,
            weakref.ref(source),
            self.functions.new_texture(),
            GL_TEXTURE_CUBE_MAP if cube else (GL_TEXTURE_3D if volume else GL_TEXTURE_2D),
            source.rgba(0, 0).dtype,
            [[-1] * source.level_count for _ in range(source.face_count)],
        )
        doomed = self.doomed
        record.source = weakref.ref(source, lambda _ref: doomed.append(record))
        fns = self.functions
        fns.bind_texture(record.target, record.name)
        fns.tex_parameter_i(record.target, GL_TEXTURE_MAX_LEVEL, max(source.level_count - 1, 0))
        internal, kind = _TEXEL_FORMATS[record.texels.char]
        for face in range(source.face_count):
            target = GL_TEXTURE_CUBE_MAP_POSITIVE_X + face if cube else GL_TEXTURE_2D
            for level in range(source.level_count):
                width, height = max(source.width >> level, 1), max(source.height >> level, 1)
                if volume:
                    depth = max(source.depth >> level, 1)
                    size = (width, height, depth)
                    fns.tex_image_3d(GL_TEXTURE_3D, level, internal, *size, 0, GL_RGBA, kind, None)
                    continue
                fns.tex_image_2d(target, level, internal, width, height, 0, GL_RGBA, kind, None)
        self.textures[key] = record
        return record

    def _upload(self, record: GLTexture, source: TextureSource) -> None:
        fns = self.functions
        fns.bind_texture(record.target, record.name)
        fns.pixel_store(GL_UNPACK_ALIGNMENT, 1)
        kind = _TEXEL_FORMATS[record.texels.char][1]
        cube = record.target == GL_TEXTURE_CUBE_MAP
        for face in range(source.face_count):
            # D3DCUBEMAP_FACES and GL's cube faces share the order +X, -X, +Y, -Y, +Z, -Z and the
            # orientation of each face (row 0 at the face's top, t = 0): no flip
            target = GL_TEXTURE_CUBE_MAP_POSITIVE_X + face if cube else GL_TEXTURE_2D
            uploaded = record.uploaded[face]
            for level in range(source.level_count):
                version = source.level_version(face, level)
                if uploaded[level] == version:
                    continue
                # D3D9's row 0 is the top of the texture, v = 0; GL's t = 0 is the first row given
                texels = np.ascontiguousarray(source.rgba(face, level), dtype=record.texels)
                if record.target == GL_TEXTURE_3D:
                    # slice 0 of a volume is GL's r = 0 (D3D9's w = 0), as row 0 is t = 0
                    depth, height, width = texels.shape[:3]
                    fns.tex_sub_image_3d(GL_TEXTURE_3D, level, 0, 0, 0, width, height, depth, GL_RGBA, kind,
                                         texels.ctypes.data)
                else:
                    height, width = texels.shape[:2]
                    data = texels.ctypes.data
                    fns.tex_sub_image_2d(target, level, 0, 0, width, height, GL_RGBA, kind, data)
                uploaded[level] = version
                self.uploads += 1
        record.version = source.version

    def free(self, record: GLTexture) -> None:
        if record.freed:
            return
        record.freed = True
        if self.textures.get(record.key) is record:
            del self.textures[record.key]
        # deleting a texture unbinds it from every unit: forget what the units held
        self.units.clear()
        name = ctypes.c_uint(record.name)
        self.functions.delete_textures(1, ctypes.byref(name))

    def forget(self, source: object) -> None:
        """Frees the GL texture of a released D3D texture."""
        record = self.textures.get(object.__hash__(source))
        if record is not None and record.source() is source:
            self.free(record)

    # --- sampler objects ------------------------------------------------------------------------
    def sampler(self, state: SamplerState) -> int:
        """The GL sampler object of ``state``, made on first use."""
        name = self.samplers.get(state)
        if name is not None:
            return name
        if len(self.samplers) >= MAX_SAMPLERS:
            oldest = next(iter(self.samplers))
            doomed = ctypes.c_uint(self.samplers.pop(oldest))
            self.functions.delete_samplers(1, ctypes.byref(doomed))
            self.units.clear()
            self.last_sampler.clear()
        name = self.functions.new_sampler()
        self._configure(name, state)
        self.samplers[state] = name
        self.sampler_objects += 1
        return name

    def _configure(self, name: int, state: SamplerState) -> None:
        fns = self.functions
        for wrap, mode in ((GL_TEXTURE_WRAP_S, state.address_u), (GL_TEXTURE_WRAP_T, state.address_v),
                           (GL_TEXTURE_WRAP_R, state.address_w)):
            fns.sampler_i(name, wrap, ADDRESS_MODES.get(mode, GL_REPEAT))
        fns.sampler_i(name, GL_TEXTURE_MAG_FILTER, GL_LINEAR if _linear(state.mag_filter) else GL_NEAREST)
        minify = _MIN_FILTERS[(_linear(state.min_filter), mip_filter(state))]
        fns.sampler_i(name, GL_TEXTURE_MIN_FILTER, minify)
        c = state.border_color & 0xFFFFFFFF
        border = (ctypes.c_float * 4)(
            ((c >> 16) & 255) / 255.0, ((c >> 8) & 255) / 255.0, (c & 255) / 255.0, ((c >> 24) & 255) / 255.0
        )
        fns.sampler_fv(name, GL_TEXTURE_BORDER_COLOR, border)
        bias = state.mip_lod_bias
        fns.sampler_f(name, GL_TEXTURE_LOD_BIAS, bias if np.isfinite(bias) else 0.0)
        anisotropic = d3d.D3DTEXF_ANISOTROPIC in (state.min_filter, state.mag_filter)
        # D3D9: ANISOTROPIC filters linearly over up to MAXANISOTROPY samples (D3DSAMP_MAXANISOTROPY)
        fns.sampler_f(name, GL_TEXTURE_MAX_ANISOTROPY,
                      float(min(max(state.max_anisotropy, 1), 16)) if anisotropic else 1.0)

    def release(self) -> None:
        """Deletes every texture and sampler object (the backend's context is going away)."""
        for record in list(self.textures.values()):
            self.free(record)
        for name in self.samplers.values():
            doomed = ctypes.c_uint(name)
            self.functions.delete_samplers(1, ctypes.byref(doomed))
        self.samplers.clear()
