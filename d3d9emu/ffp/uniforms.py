"""Every uniform of the generated GLSL, declared once: its name, GLSL type, size and constants source.

The GLSL generator declares in each stage exactly the uniforms of this table that the stage's code
reads; the GL uploader walks the same rows to pack the values from FFConstants.
"""

from __future__ import annotations

import struct
from dataclasses import dataclass

import numpy as np

from .constants import PART_OF_FIELD, FFConstants
from .key import ShaderKey

MATRIX_TYPES = ("mat2", "mat3", "mat4")
_int32, _float32 = struct.Struct("<i"), struct.Struct("<f")


@dataclass(frozen=True)
class Uniform:
    """One uniform: an FFConstants field, or (``group`` set) one attribute of each light of a group."""

    name: str
    glsl_type: str
    source: str  # the FFConstants field, or the LightConstants attribute of a per-light array
    group: str | None = None  # the light group (ffp.key.LIGHT_GROUPS) of a per-light array
    length: int = 0  # a fixed array length (per texture stage: indexed by the D3D9 stage number)
    sized_by: str = ""  # a ShaderKey property giving the array length

    @property
    def constants_field(self) -> str:
        """The FFConstants field the value comes from (the light list of a per-light array)."""
        return self.group or self.source

    @property
    def part(self) -> int:
        """The index in ffp.constants.PARTS of the constants part that holds the value."""
        return PART_OF_FIELD[self.constants_field]

    def count(self, key: ShaderKey) -> int:
        """The array length: the fixed one, or the lights of the group in ``key``; 0 for a single value."""
        if self.length:
            return self.length
        if self.sized_by:
            return int(getattr(key, self.sized_by))
        return key.lights_in(self.group) if self.group else 0

    def declaration(self, key: ShaderKey) -> str:
        count = self.count(key)
        return f"uniform {self.glsl_type} {self.name}" + (f"[{count}];" if count else ";")

    def data(self, constants: FFConstants) -> bytes:
        """The bytes to upload: float32 (int32 for int), a vec3 of an RGBA colour its RGB, matrices
        column by column."""
        if self.group is not None:
            lights = getattr(constants, self.group)
            values = np.array([getattr(light, self.source) for light in lights], dtype=np.float64)
            return _floats(values, self.glsl_type)
        value = getattr(constants, self.source)
        if self.sized_by:
            value = np.asarray(value, dtype=np.float64)
            if self.glsl_type in MATRIX_TYPES:
                return np.ascontiguousarray(np.swapaxes(value, -1, -2), dtype=np.float32).tobytes()
            return _floats(value, self.glsl_type)
        if self.glsl_type == "int" and not self.length:
            return _int32.pack(int(value))
        if self.glsl_type == "float" and not self.length:
            return _float32.pack(float(value))
        return self._packed(np.asarray(value, dtype=np.float64))

    def _packed(self, values: np.ndarray) -> bytes:
        if self.glsl_type in MATRIX_TYPES:
            # GLSL matrices are column-major; uploading D3D's matrix column by column makes the GLSL
            # matrix equal to the D3D one, so `position * world_view` in GLSL is D3D's row-vector product.
            return np.ascontiguousarray(np.swapaxes(values, -1, -2), dtype=np.float32).tobytes()
        return _floats(values, self.glsl_type)

    def rows(self, values: np.ndarray) -> list[bytes]:
        """``data`` of a single (not per-light, not array) float uniform for each of N draws, from its
        values stacked on axis 0 (a float's bytes are the float32 ``struct`` packs)."""
        packed = self._packed(np.asarray(values, dtype=np.float64))
        size = len(packed) // len(values)
        return [packed[start : start + size] for start in range(0, len(packed), size)]


def _floats(values: np.ndarray, glsl_type: str) -> bytes:
    if glsl_type == "vec3":
        values = values[..., :3]
    return np.ascontiguousarray(values, dtype=np.float32).tobytes()


UNIFORMS: tuple[Uniform, ...] = (
    Uniform("world_view_projection", "mat4", "world_view_projection"),
    Uniform("viewport", "vec4", "viewport"),
    Uniform("world_view", "mat4", "world_view"),
    Uniform("projection", "mat4", "projection"),
    Uniform("material_diffuse", "vec4", "material_diffuse"),
    Uniform("material_ambient", "vec4", "material_ambient"),
    Uniform("material_specular", "vec4", "material_specular"),
    Uniform("material_emissive", "vec4", "material_emissive"),
    Uniform("global_ambient", "vec3", "global_ambient"),
    Uniform("normal_matrix", "mat3", "normal_matrix"),
    Uniform("material_power", "float", "material_power"),
    Uniform("fog_color", "vec3", "fog_color"),
    Uniform("fog_start", "float", "fog_start"),
    Uniform("fog_end", "float", "fog_end"),
    Uniform("fog_density", "float", "fog_density"),
    Uniform("alpha_ref", "float", "alpha_ref"),
    Uniform("alpha_func", "int", "alpha_func"),
    Uniform("point_size", "float", "point_size"),
    Uniform("point_size_min", "float", "point_size_min"),
    Uniform("point_size_max", "float", "point_size_max"),
    Uniform("point_scale", "vec3", "point_scale"),
    Uniform("tween_factor", "float", "tween_factor"),
    Uniform("texture_factor", "vec4", "texture_factor"),
    Uniform("stage_constant", "vec4", "stage_constants", length=8),
    Uniform("texture_matrix", "mat4", "texture_matrices", length=8),
    Uniform("bump_env_matrix", "mat2", "bump_env_matrices", length=8),
    Uniform("bump_env_lscale", "float", "bump_env_lscale", length=8),
    Uniform("bump_env_loffset", "float", "bump_env_loffset", length=8),
    Uniform("clip_plane", "vec4", "clip_planes", sized_by="clip_plane_count"),
    Uniform("blend_world_view", "mat4", "blend_world_view", sized_by="blend_matrix_count"),
    Uniform("blend_normal_matrix", "mat3", "blend_normal_matrices", sized_by="blend_matrix_count"),
    Uniform("directional_diffuse", "vec3", "diffuse", "directional"),
    Uniform("directional_ambient", "vec3", "ambient", "directional"),
    Uniform("directional_specular", "vec3", "specular", "directional"),
    Uniform("directional_direction_to_light", "vec3", "direction_to_light", "directional"),
    Uniform("point_diffuse", "vec3", "diffuse", "point"),
    Uniform("point_ambient", "vec3", "ambient", "point"),
    Uniform("point_specular", "vec3", "specular", "point"),
    Uniform("point_position", "vec3", "position", "point"),
    Uniform("point_range", "float", "range", "point"),
    Uniform("point_attenuation", "vec3", "attenuation", "point"),
    Uniform("spot_diffuse", "vec3", "diffuse", "spot"),
    Uniform("spot_ambient", "vec3", "ambient", "spot"),
    Uniform("spot_specular", "vec3", "specular", "spot"),
    Uniform("spot_position", "vec3", "position", "spot"),
    Uniform("spot_range", "float", "range", "spot"),
    Uniform("spot_attenuation", "vec3", "attenuation", "spot"),
    Uniform("spot_direction", "vec3", "spot_direction", "spot"),
    Uniform("spot_cos_half_theta", "float", "cos_half_theta", "spot"),
    Uniform("spot_cos_half_phi", "float", "cos_half_phi", "spot"),
    Uniform("spot_falloff", "float", "falloff", "spot"),
)
"""In declaration order: the single values, the per-stage arrays (indexed by the D3D9 stage number),
then the per-light arrays by LIGHT_GROUPS."""

UNIFORM_BY_NAME: dict[str, Uniform] = {uniform.name: uniform for uniform in UNIFORMS}


def uniform_bytes(name: str, constants: FFConstants) -> bytes:
    """The bytes of uniform ``name`` for ``constants``."""
    return UNIFORM_BY_NAME[name].data(constants)
