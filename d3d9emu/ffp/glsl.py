"""GLSL generated from a shader key: one step per line, named like the float64 equations.

Each stage declares exactly the uniforms its code reads: the writer notes, line by line, which names
of the one uniform table (ffp.uniforms) a line uses, and declares those where the stage asks.
"""

from __future__ import annotations

import functools
import re
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass

from ..constants import (
    D3DCMP_ALWAYS,
    D3DCMP_EQUAL,
    D3DCMP_GREATER,
    D3DCMP_GREATEREQUAL,
    D3DCMP_LESS,
    D3DCMP_LESSEQUAL,
    D3DCMP_NOTEQUAL,
    D3DTA_ALPHAREPLICATE,
    D3DTA_COMPLEMENT,
    D3DTA_CONSTANT,
    D3DTA_CURRENT,
    D3DTA_DIFFUSE,
    D3DTA_SELECTMASK,
    D3DTA_SPECULAR,
    D3DTA_TEMP,
    D3DTA_TEXTURE,
    D3DTA_TFACTOR,
    D3DTEXTUREOP,
    D3DTOP_ADD,
    D3DTOP_ADDSIGNED,
    D3DTOP_ADDSIGNED2X,
    D3DTOP_ADDSMOOTH,
    D3DTOP_BLENDCURRENTALPHA,
    D3DTOP_BLENDDIFFUSEALPHA,
    D3DTOP_BLENDFACTORALPHA,
    D3DTOP_BLENDTEXTUREALPHA,
    D3DTOP_BLENDTEXTUREALPHAPM,
    D3DTOP_BUMPENVMAP,
    D3DTOP_BUMPENVMAPLUMINANCE,
    D3DTOP_DOTPRODUCT3,
    D3DTOP_LERP,
    D3DTOP_MODULATE,
    D3DTOP_MODULATE2X,
    D3DTOP_MODULATE4X,
    D3DTOP_MODULATEALPHA_ADDCOLOR,
    D3DTOP_MODULATECOLOR_ADDALPHA,
    D3DTOP_MODULATEINVALPHA_ADDCOLOR,
    D3DTOP_MODULATEINVCOLOR_ADDALPHA,
    D3DTOP_MULTIPLYADD,
    D3DTOP_PREMODULATE,
    D3DTOP_SELECTARG1,
    D3DTOP_SUBTRACT,
)
from .key import BlendIndices, Fog, FogSource, LightingTerm, ShaderKey, Source
from .stages import NO_ARG, StageKey, TexCoordKey, TexCoordSource, TextureKind
from .uniforms import UNIFORM_BY_NAME, UNIFORMS, Uniform

GLSL_VERSION = "#version 330 core"
VERTEX_FOG = (FogSource.VERTEX_DEPTH, FogSource.VERTEX_RANGE)
TABLE_FOG = (FogSource.TABLE_Z, FogSource.TABLE_W)
COMPARISON_OPERATORS: dict[int, str] = {
    D3DCMP_LESS: "<",
    D3DCMP_EQUAL: "==",
    D3DCMP_LESSEQUAL: "<=",
    D3DCMP_GREATER: ">",
    D3DCMP_NOTEQUAL: "!=",
    D3DCMP_GREATEREQUAL: ">=",
}
"""The D3DCMPFUNC values that compare, as GLSL's (and moderngl's) operators."""

COORDINATE_LIMIT = "16777216.0"  # 2^24: texture coordinates beyond +-this are sampled at it
_IDENTIFIER = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")


@dataclass(frozen=True)
class StageSource:
    """The GLSL of one stage and the uniforms it declares (in UNIFORMS order)."""

    text: str
    uniforms: tuple[Uniform, ...]


class GlslWriter:
    """Indented GLSL text, one statement per line, and the uniforms those lines read."""

    def __init__(self) -> None:
        self.lines: list[str] = []
        self.depth = 0
        self.uniforms_read: set[str] = set()
        self.uniforms_at: int | None = None

    def line(self, text: str = "") -> None:
        code = text.split("//", 1)[0]
        self.uniforms_read.update(name for name in _IDENTIFIER.findall(code) if name in UNIFORM_BY_NAME)
        self.lines.append(("    " * self.depth + text) if text else "")

    @contextmanager
    def block(self, head: str) -> Iterator[None]:
        self.line(head + " {")
        self.depth += 1
        yield
        self.depth -= 1
        self.line("}")

    def uniforms_here(self) -> None:
        """Marks where ``stage`` declares the uniforms that the lines read."""
        self.uniforms_at = len(self.lines)

    def lines_of(self, text: str) -> None:
        """Writes ``text`` line by line, keeping its own indentation."""
        for line in text.splitlines():
            self.line(line)

    def stage(self, key: ShaderKey) -> StageSource:
        uniforms = tuple(uniform for uniform in UNIFORMS if uniform.name in self.uniforms_read)
        at = len(self.lines) if self.uniforms_at is None else self.uniforms_at
        lines = self.lines[:at] + [uniform.declaration(key) for uniform in uniforms] + self.lines[at:]
        return StageSource("\n".join(lines) + "\n", uniforms)


# --- the vertex stage ---------------------------------------------------------------------------


@functools.lru_cache(maxsize=512)
def vertex_stage(key: ShaderKey, saturate_colors: bool = True) -> StageSource:
    """The vertex stage for ``key``: its GLSL and the uniforms it reads.

    ``saturate_colors=False`` (for tools, never for drawing) leaves the lit colours as summed, before
    D3D9's clamp would turn a NaN into 0.
    """
    w = GlslWriter()
    _header(w, key, "vertex")
    _vertex_inputs(w, key)
    w.uniforms_here()
    w.line()
    _vertex_outputs(w, key)
    w.line()
    w.lines_of(HELPERS)
    if key.lighting and not key.per_pixel:
        _lighting_function(w, key, saturate_colors)
        w.line()
    with w.block("void main()"):
        _vertex_colors(w, key)
        if key.transformed:
            _screen_position(w)
        else:
            _projected_position(w, key)
        _vertex_lighting(w, key)
        vertex_texcoords(w, key)
        _vertex_fog(w, key)
        _point_size(w, key)
    return w.stage(key)


def vertex_shader(key: ShaderKey, saturate_colors: bool = True) -> str:
    """GLSL of the vertex stage for ``key`` (``saturate_colors``: see ``vertex_stage``)."""
    return vertex_stage(key, saturate_colors).text


def _header(w: GlslWriter, key: ShaderKey, stage: str) -> None:
    w.line(GLSL_VERSION)
    w.line(f"// d3d9emu fixed-function {stage} stage for {key.describe()}")
    w.line()


def _vertex_inputs(w: GlslWriter, key: ShaderKey) -> None:
    w.line("in vec4 in_position;" if key.transformed else "in vec3 in_position;")
    if key.tweening:
        w.line("in vec3 in_position2;")
    if key.has_normal:
        w.line("in vec3 in_normal;")
        if key.tween_normals:
            w.line("in vec3 in_normal2;")
    if key.has_diffuse:
        w.line("in vec4 in_diffuse;  // D3DCOLOR bytes B, G, R, A as 0..255")
    if key.has_specular:
        w.line("in vec4 in_specular;  // D3DCOLOR bytes B, G, R, A as 0..255")
    if key.point_size_input:
        w.line("in float in_psize;")
    if key.blend_weights:
        w.line(f"in {_float_type(key.blend_weights)} in_blend_weights;")
    if key.blend_indices:
        w.line("in vec4 in_blend_indices;  // the last beta's four bytes as 0..255")
    vertex_texcoord_inputs(w, key)


def _float_type(count: int) -> str:
    return "float" if count == 1 else f"vec{count}"


def _normal_value(key: ShaderKey) -> str:
    """The view-space normal before NORMALIZENORMALS: blended, or through the normal matrix."""
    if not key.has_normal:
        return "vec3(0.0)"
    if key.tween_normals:
        # D3D9: N = N1 (1 - TWEENFACTOR) + N2 TWEENFACTOR in object space ("Vertex Tweening" page)
        return "mix(in_normal, in_normal2, tween_factor) * normal_matrix"
    return "blended_normal" if key.blend_matrices else "in_normal * normal_matrix"


# D3DCOLOR indices: colour component i is memory byte 2, 1, 0, 3
_INDEX_COMPONENTS = {BlendIndices.UBYTE4: "xyzw", BlendIndices.D3DCOLOR: "zyxw"}


def _blended_position(w: GlslWriter, key: ShaderKey) -> None:
    """``view_position4`` (and ``blended_normal``): the vertex blended between the world matrices."""
    # D3D9: the position is sum_i w_i (P W_i V), the last weight 1 - the sum of the others; normals
    # are blended by the inverse-transpose of each W_i V (D3D9 "Geometry Blending" and "Indexed Vertex
    # Blending" pages; oracle probe of 1WEIGHTS, 2WEIGHTS, 3WEIGHTS)
    w.line("vec4 view_position4 = vec4(0.0);")
    if key.has_normal:
        w.line("vec3 blended_normal = vec3(0.0);")
    w.line("float weight_sum = 0.0;")
    components = _INDEX_COMPONENTS.get(BlendIndices(key.blend_indices), "")
    for i in range(key.blend_matrices):
        if i < key.blend_weights:
            weight = "in_blend_weights" if key.blend_weights == 1 else f"in_blend_weights[{i}]"
            w.line(f"float weight_{i} = {weight};")
            w.line(f"weight_sum += weight_{i};")
        else:
            w.line(f"float weight_{i} = 1.0 - weight_sum;")
        index = f"int(in_blend_indices.{components[i]})" if components else str(i)
        w.line(f"int matrix_{i} = {index};")
        w.line(f"view_position4 += weight_{i} * (position * blend_world_view[matrix_{i}]);")
        if key.has_normal:
            w.line(f"blended_normal += weight_{i} * (in_normal * blend_normal_matrix[matrix_{i}]);")


def _vertex_outputs(w: GlslWriter, key: ShaderKey) -> None:
    _varyings(w, key, "out")
    if key.fog_source is not FogSource.NONE:
        w.line("out float fog_factor;" if key.fog_source is not FogSource.TABLE_W else "out float fog_w;")
    texture_varyings(w, key, "out")


def _varyings(w: GlslWriter, key: ShaderKey, direction: str) -> None:
    """The colours (and for per-pixel lighting the view-space position and normal) between stages."""
    flat = "flat " if key.flat else ""
    w.line(f"{flat}{direction} vec4 color0;")
    w.line(f"{flat}{direction} vec4 color1;")
    if key.per_pixel:
        w.line(f"{direction} vec3 view_position_varying;")
        w.line(f"{direction} vec3 normal_varying;")


def _vertex_colors(w: GlslWriter, key: ShaderKey) -> None:
    diffuse_in = "in_diffuse.zyxw / 255.0;" if key.has_diffuse else "vec4(1.0);"
    specular_in = "in_specular.zyxw / 255.0;" if key.has_specular else "vec4(0.0);"
    w.line("vec4 vertex_diffuse = " + diffuse_in)
    w.line("vec4 vertex_specular = " + specular_in)


def _screen_position(w: GlslWriter) -> None:
    w.line("// XYZRHW: screen coordinates; D3D9 pixel centres are integers, GL's half-integers")
    w.line("float clip_w = in_position.w != 0.0 ? 1.0 / in_position.w : 1.0;")
    w.line("vec2 ndc = (in_position.xy + 0.5 - viewport.xy) * 2.0 / viewport.zw - 1.0;")
    w.line("gl_Position = vec4(ndc * clip_w, in_position.z * clip_w, clip_w);")


def _projected_position(w: GlslWriter, key: ShaderKey) -> None:
    if key.tweening:
        # D3D9: POSITION = POSITION1 (1 - TWEENFACTOR) + POSITION2 TWEENFACTOR, before the transforms,
        # lighting and clipping ("Vertex Tweening" page); mix(a, b, t) is a (1 - t) + b t
        w.line("vec4 position = vec4(mix(in_position, in_position2, tween_factor), 1.0);")
    else:
        w.line("vec4 position = vec4(in_position, 1.0);  // D3D9 ignores the input W of XYZW")
    if key.blend_matrices:
        _blended_position(w, key)
        w.line("vec4 clip = view_position4 * projection;")
    else:
        w.line("vec4 clip = position * world_view_projection;")
    w.line("// D3D9 -> GL: flip y (GL row 0 is D3D's top row) and move by half a pixel")
    w.line("gl_Position = vec4(clip.x + clip.w / viewport.z, -clip.y + clip.w / viewport.w, clip.z, clip.w);")
    view = key.lighting or key.fog_source in VERTEX_FOG or vertex_view_position(key) or key.point_scale
    if (view or key.clip_planes) and not key.blend_matrices:
        w.line("vec4 view_position4 = position * world_view;")
    if view:
        w.line(
            "vec3 view_position = view_position4.w != 0.0 ? view_position4.xyz / view_position4.w"
            " : view_position4.xyz;"
        )
    for k in range(key.clip_plane_count):
        w.line(f"gl_ClipDistance[{k}] = dot(view_position4, clip_plane[{k}]);")


def _point_size(w: GlslWriter, key: ShaderKey) -> None:
    """``gl_PointSize``: the vertex's or D3DRS_POINTSIZE, scaled by distance, clamped."""
    if not key.writes_point_size:
        return
    w.line(f"float size = {'in_psize' if key.point_size_input else 'point_size'};")
    if key.point_scale:
        # D3D9: S = Vh * Si * sqrt(1 / (A + B De + C De^2)), De the distance to the eye in view space
        # ("Point Sprites" page; oracle scene points, dumps scale_*)
        w.line("float eye_distance = length(view_position);")
        w.line("float scale_denominator = point_scale.x + point_scale.y * eye_distance"
               " + point_scale.z * eye_distance * eye_distance;")
        w.line("size = viewport.w * size * sqrt(1.0 / scale_denominator);")
    # D3D9: S = max(Pmin, min(Pmax, S)) ("Point Sprites" page)
    w.line("gl_PointSize = max(point_size_min, min(point_size_max, size));")


def _vertex_lighting(w: GlslWriter, key: ShaderKey) -> None:
    """Lights the vertex, or hands the view-space position and normal on to per-pixel lighting."""
    if key.lighting:
        _view_normal(w, key, _normal_value(key))
        if not key.per_pixel:
            w.line("light_vertex(view_position, normal, vertex_diffuse, vertex_specular, color0, color1);")
            return
        w.line("view_position_varying = view_position;")
        w.line("normal_varying = normal;")
    w.line("color0 = vertex_diffuse;")
    w.line("color1 = vertex_specular;")


def _view_normal(w: GlslWriter, key: ShaderKey, value: str) -> None:
    w.line(f"vec3 normal = {value};")
    if key.normalize_normals:
        w.line("normal = safe_normalize(normal);")


def _vertex_fog(w: GlslWriter, key: ShaderKey) -> None:
    if key.fog_source is FogSource.SPECULAR_ALPHA:
        # D3D9: the fog factor is the alpha of the vertex's own specular colour, 0 without one,
        # whatever lighting computes (oracle scene fog_specular_alpha, dump lit_material_specular_alpha).
        w.line("fog_factor = vertex_specular.a;")
    elif key.fog_source in VERTEX_FOG:
        depth = key.fog_source is FogSource.VERTEX_DEPTH
        distance = "abs(view_position.z)" if depth else "length(view_position)"
        _fog_factor_lines(w, key, distance)
        # D3D9: vertex fog (EXP and EXP2 too) is evaluated per vertex and handed on unclamped; the
        # pixel stage clamps after interpolation (Windows driver documentation, "Clamping fog intensity
        # per pixel"; visual.c test_fog_interpolation). Kept within float32 so that interpolating never
        # multiplies an infinity by 0; a NaN stays NaN.
        w.line("fog_factor = isnan(fog_factor) ? fog_factor : clamp(fog_factor, -FLT_MAX, FLT_MAX);")
    elif key.fog_source is FogSource.TABLE_W:
        w.line("fog_w = gl_Position.w;")
    elif key.fog_source is FogSource.TABLE_Z:
        w.line("// table fog from z: evaluated per pixel from gl_FragCoord.z")


# --- the geometry stage: texture wrapping ---------------------------------------------------------

GEOMETRY_PRIMITIVES = {"points": 1, "lines": 2, "triangles": 3}
"""The geometry stage's input primitives and their vertex counts."""
_GEOMETRY_OUTPUTS = {"points": "points", "lines": "line_strip", "triangles": "triangle_strip"}
_VARYING = re.compile(r"^(flat )?out (\w+) (\w+);$")


def wraps(key: ShaderKey) -> bool:
    """Whether a stage of ``key`` wraps its coordinates (D3DRS_WRAPn): its program has a geometry stage."""
    return any(stage.texcoord is not None and stage.texcoord.wrap for stage in key.stages)


def _vertex_varyings(key: ShaderKey) -> list[tuple[str, str, str]]:
    """(qualifier, type, name) of each output of the vertex stage, in declaration order."""
    w = GlslWriter()
    _vertex_outputs(w, key)
    found = [_VARYING.match(line) for line in w.lines]
    return [(match.group(1) or "", match.group(2), match.group(3)) for match in found if match]


@functools.lru_cache(maxsize=512)
def wrapped_vertex_shader(key: ShaderKey) -> str:
    """The vertex stage of a key that wraps, its outputs renamed ``vs_<name>`` for the geometry stage."""
    text = vertex_stage(key).text
    for _, _, name in _vertex_varyings(key):
        text = re.sub(rf"\b{name}\b", f"vs_{name}", text)
    return text


@functools.lru_cache(maxsize=512)
def geometry_shader(key: ShaderKey, primitive: str) -> str:
    """The geometry stage of a key that wraps, for ``primitive`` (a name of GEOMETRY_PRIMITIVES): it hands
    every vertex on unchanged, in the order it came (the first one still provokes flat shading), with
    the wrapped texture coordinates moved the shorter way round from the first vertex's."""
    count = GEOMETRY_PRIMITIVES[primitive]
    w = GlslWriter()
    _header(w, key, f"geometry ({primitive})")
    w.line(f"layout({primitive}) in;")
    w.line(f"layout({_GEOMETRY_OUTPUTS[primitive]}, max_vertices = {count}) out;")
    varyings = _vertex_varyings(key)
    for qualifier, kind, name in varyings:
        w.line(f"{qualifier}in {kind} vs_{name}[];")
        w.line(f"{qualifier}out {kind} {name};")
    w.line()
    # D3D9: D3DRS_WRAPn interpolates coordinate set n's wrapped components "as if the texture map is a
    # cylinder where 0 and 1 are coincidental", along the shortest path (D3D "Texture Coordinate Wrapping"
    # and Direct3D 9 "Texture Wrapping" pages); the first vertex of the primitive stays, another moves
    # by -1 / +1 where it lies more than 0.5 above / below it (as backends/reference/primitives.py)
    with w.block("float wrap_shift(float difference)"):
        w.line("return difference > 0.5 ? -1.0 : (difference < -0.5 ? 1.0 : 0.0);")
    w.line()
    wrapped = {
        f"texcoord_{stage.stage}": stage.texcoord.wrap
        for stage in key.stages
        if stage.texcoord is not None and stage.texcoord.wrap and count > 1
    }
    with w.block("void main()"):
        for name, wrap in wrapped.items():
            for k in range(count):
                w.line(f"vec4 {name}_{k} = vs_{name}[{k}];")
            for component in (c for i, c in enumerate("xyzw") if wrap >> i & 1):
                for k in range(1, count):
                    value = f"{name}_{k}.{component}"
                    w.line(f"{value} += wrap_shift({value} - {name}_0.{component});")
        for k in range(count):
            w.line(f"gl_Position = gl_in[{k}].gl_Position;")
            for j in range(key.clip_plane_count):
                w.line(f"gl_ClipDistance[{j}] = gl_in[{k}].gl_ClipDistance[{j}];")
            if key.writes_point_size and primitive == "points":
                w.line(f"gl_PointSize = gl_in[{k}].gl_PointSize;")
            for _, _, name in varyings:
                w.line(f"{name} = {name}_{k};" if name in wrapped else f"{name} = vs_{name}[{k}];")
            w.line("EmitVertex();")
        w.line("EndPrimitive();")
    return w.stage(key).text


# --- the pixel stage ----------------------------------------------------------------------------


@functools.lru_cache(maxsize=512)
def fragment_stage(key: ShaderKey) -> StageSource:
    """The pixel stage for ``key``: its GLSL and the uniforms it reads."""
    w = GlslWriter()
    _header(w, key, "pixel")
    _varyings(w, key, "in")
    if key.fog_source not in (FogSource.NONE, FogSource.TABLE_Z):
        w.line("in float fog_factor;" if key.fog_source is not FogSource.TABLE_W else "in float fog_w;")
    texture_varyings(w, key, "in")
    w.uniforms_here()
    texture_declarations(w, key)
    w.line("out vec4 frag_color;")
    w.line()
    if key.per_pixel or key.stages:
        w.lines_of(HELPERS)
    if key.per_pixel:
        _lighting_function(w, key)
        w.line()
    with w.block("void main()"):
        _pixel_color(w, key)
        _pixel_fog(w, key)
        if key.alpha_test:
            _alpha_test(w)
        w.line("frag_color = color;")
    return w.stage(key)


def fragment_shader(key: ShaderKey) -> str:
    """GLSL of the pixel stage for ``key``."""
    return fragment_stage(key).text


def _pixel_color(w: GlslWriter, key: ShaderKey) -> None:
    """``color``: the interpolated (or, per pixel, the lit) diffuse colour plus the specular one."""
    if key.per_pixel:
        _view_normal(w, key, "normal_varying")
        w.line("vec4 lit_color0;")
        w.line("vec4 lit_color1;")
        w.line("light_vertex(view_position_varying, normal, color0, color1, lit_color0, lit_color1);")
        diffuse, specular = "lit_color0", "lit_color1"
    else:
        diffuse, specular = "color0", "color1"
    if key.stages:
        pixel_cascade(w, key, diffuse, specular)
    else:
        w.line(f"vec4 color = {diffuse};")
    specular_rgb = f"{specular}.rgb"
    if key.specular:
        w.line(f"color.rgb += {specular_rgb};")


def _pixel_fog(w: GlslWriter, key: ShaderKey) -> None:
    if key.fog_source in TABLE_FOG:
        w.line("float fog_factor;")
        distance = "gl_FragCoord.z" if key.fog_source is FogSource.TABLE_Z else "fog_w"
        _fog_factor_lines(w, key, distance)
    if key.fog_source is not FogSource.NONE:
        # D3D9: the factor saturates per pixel, after interpolation, a NaN one (FOGDENSITY NaN) to 0:
        # all fog (Windows driver documentation, "Clamping fog intensity per pixel"; oracle scene
        # stability_nonfinite, dump nan_fog_density).
        w.line("float fog = isnan(fog_factor) ? 0.0 : clamp(fog_factor, 0.0, 1.0);")
        w.line("color.rgb = mix(fog_color, color.rgb, fog);")


def _alpha_test(w: GlslWriter) -> None:
    """Discards the pixel unless its alpha, in 8 bits, passes ALPHAFUNC against ALPHAREF."""
    w.line("float alpha8 = floor(clamp(color.a, 0.0, 1.0) * 255.0 + 0.5) / 255.0;")
    tests = [
        f"alpha_func == {int(func)} ? alpha8 {op} alpha_ref" for func, op in COMPARISON_OPERATORS.items()
    ]
    w.line(f"bool alpha_pass = {tests[0]}")
    for test in tests[1:]:
        w.line(f"    : {test}")
    w.line(f"    : alpha_func == {int(D3DCMP_ALWAYS)};  // D3DCMP_ALWAYS passes, D3DCMP_NEVER fails")
    with w.block("if (!alpha_pass)"):
        w.line("discard;")


# --- the texture stages -------------------------------------------------------------------------

_OP_NAMES: dict[int, str] = {op.value: op.name for op in D3DTEXTUREOP}
_ARG_NAMES: dict[int, str] = {
    D3DTA_DIFFUSE: "D3DTA_DIFFUSE",
    D3DTA_CURRENT: "D3DTA_CURRENT",
    D3DTA_TEXTURE: "D3DTA_TEXTURE",
    D3DTA_TFACTOR: "D3DTA_TFACTOR",
    D3DTA_SPECULAR: "D3DTA_SPECULAR",
    D3DTA_TEMP: "D3DTA_TEMP",
    D3DTA_CONSTANT: "D3DTA_CONSTANT",
}
_NORMAL_SOURCES = (
    TexCoordSource.CAMERASPACENORMAL,
    TexCoordSource.CAMERASPACEREFLECTIONVECTOR,
    TexCoordSource.SPHEREMAP,
)
_BUMP_OPS = (D3DTOP_BUMPENVMAP, D3DTOP_BUMPENVMAPLUMINANCE)
_COORDINATE_TYPES = {TextureKind.TEX2D: "vec2", TextureKind.VOLUME: "vec3"}
_SAMPLER_TYPES = {
    TextureKind.TEX2D: "sampler2D",
    TextureKind.CUBE: "samplerCube",
    TextureKind.VOLUME: "sampler3D",
}


def _coordinate_stages(key: ShaderKey) -> list[StageKey]:
    return [stage for stage in key.stages if stage.texcoord is not None]


def _applies_matrix(texcoord: TexCoordKey) -> bool:
    # D3D9: D3DTTFF_COUNT1 leaves the coordinates untransformed, whatever the texture matrix (Windows
    # in visual.c texture_transform_flags_test: a zero matrix with COUNT1 draws the vertex's own
    # coordinates; wined3d's compute_texture_matrix uses the identity for COUNT1 too).
    return texcoord.transform and texcoord.count != 1


def vertex_view_position(key: ShaderKey) -> bool:
    """Whether a stage generates its coordinates from the view-space position."""
    return any(
        stage.texcoord.source is not TexCoordSource.PASSTHRU for stage in _coordinate_stages(key)
        if stage.texcoord is not None
    )


def vertex_texcoord_inputs(w: GlslWriter, key: ShaderKey) -> None:
    """``in_texcoord<i>``: the FVF coordinate sets the stages pass through (GL fills (0, 0, 0, 1))."""
    sets = sorted(
        {
            stage.texcoord.index
            for stage in _coordinate_stages(key)
            if stage.texcoord is not None
            and stage.texcoord.source is TexCoordSource.PASSTHRU
            and stage.texcoord.components
        }
    )
    for index in sets:
        w.line(f"in vec4 in_texcoord{index};")


def texture_varyings(w: GlslWriter, key: ShaderKey, direction: str) -> None:
    """``texcoord_<stage>``: the coordinates, interpolated perspective-correct, divided per pixel."""
    for stage in _coordinate_stages(key):
        w.line(f"{direction} vec4 texcoord_{stage.stage};")


def texture_declarations(w: GlslWriter, key: ShaderKey) -> None:
    """The sampler of each stage that samples, bound to texture unit = the D3D9 stage number."""
    for stage in key.stages:
        if stage.texture is not TextureKind.NONE:
            w.line(f"uniform {_SAMPLER_TYPES[stage.texture]} texture_{stage.stage};")


def _padded_set(texcoord: TexCoordKey) -> str:
    """The vertex's coordinate set as the texture matrix reads it."""
    name = f"in_texcoord{texcoord.index}"
    # D3D9 pads a set before the texture matrix with 1 in the first missing component and 0 after it:
    # (u) -> (u, 1, 0, 0), (u, v) -> (u, v, 1, 0), (u, v, w) -> (u, v, w, 1) (Windows in visual.c
    # texture_transform_flags_test: a 2-float set under a matrix whose third row maps to v reads v = 1;
    # wined3d's compute_texture_matrix: "Direct3D passes the default 1.0 in the 2nd coord").
    return {
        0: "vec4(0.0, 0.0, 0.0, 1.0)",
        1: f"vec4({name}.x, 1.0, 0.0, 0.0)",
        2: f"vec4({name}.xy, 1.0, 0.0)",
        3: f"vec4({name}.xyz, 1.0)",
        4: name,
    }[texcoord.components]


def vertex_texcoords(w: GlslWriter, key: ShaderKey) -> None:
    """Each stage's ``texcoord_<stage>``: the vertex's set or a generated one, times its texture matrix."""
    stages = _coordinate_stages(key)
    if not stages:
        return
    if any(stage.texcoord is not None and stage.texcoord.source in _NORMAL_SOURCES for stage in stages):
        if not key.lighting:
            _view_normal(w, key, _normal_value(key))
        if any(
            stage.texcoord is not None and stage.texcoord.source is not TexCoordSource.CAMERASPACENORMAL
            for stage in stages
        ):
            # D3D9: the reflection vector is 2 (E.N) N - E with E the unit vector from the vertex to the
            # eye, whatever D3DRS_LOCALVIEWER says (oracle scene texture_texgen, dumps reflectionvector
            # and reflectionvector_nonlocal); reflect() of the unit vector from the eye is that vector
            w.line("vec3 reflection = reflect(safe_normalize(view_position), normal);")
    for stage in stages:
        tc = stage.texcoord
        assert tc is not None
        s = stage.stage
        if tc.source is TexCoordSource.PASSTHRU:
            w.line(f"// stage {s}: vertex coordinate set {tc.index} ({tc.components} floats)")
            generated = _padded_set(tc) if _applies_matrix(tc) else (
                f"in_texcoord{tc.index}" if tc.components else "vec4(0.0, 0.0, 0.0, 1.0)"
            )
        else:
            w.line(f"// stage {s}: D3DTSS_TCI_{tc.source.name}, in view space")
            generated = {
                TexCoordSource.CAMERASPACENORMAL: "vec4(normal, 1.0)",
                TexCoordSource.CAMERASPACEPOSITION: "vec4(view_position, 1.0)",
                TexCoordSource.CAMERASPACEREFLECTIONVECTOR: "vec4(reflection, 1.0)",
                TexCoordSource.SPHEREMAP: f"sphere_map_{s}",
            }[tc.source]
            if tc.source is TexCoordSource.SPHEREMAP:
                # D3D9: SPHEREMAP is (r.x / m + 0.5, r.y / m + 0.5), m = 2 |r + (0, 0, 1)|, on the view-space
                # reflection vector r, as GL's sphere map (oracle scene texture_texgen, dump spheremap:
                # 99.9% of the pixels exact; not checked against Windows)
                w.line(f"float sphere_m_{s} = 2.0 * length(vec3(reflection.xy, reflection.z + 1.0));")
                w.line(
                    f"vec4 sphere_map_{s} = vec4(reflection.x / sphere_m_{s} + 0.5,"
                    f" reflection.y / sphere_m_{s} + 0.5, 0.0, 1.0);"
                )
        if _applies_matrix(tc):
            w.line(f"texcoord_{s} = {generated} * texture_matrix[{s}];")
            if tc.count < 4:
                # D3D9: COUNTn keeps n components of the product and zeroes the others (Windows in
                # visual.c texture_transform_flags_test: COUNT2 on a volume texture loses w, "an output
                # modification")
                kept = "xyzw"[tc.count:]
                w.line(f"texcoord_{s}.{kept} = vec{len(kept)}(0.0);" if len(kept) > 1
                       else f"texcoord_{s}.{kept} = 0.0;")
        else:
            w.line(f"texcoord_{s} = {generated};")


def _reads(stage: StageKey, source: int) -> bool:
    return any(
        arg != NO_ARG and arg & D3DTA_SELECTMASK == source for arg in (*stage.color_args, *stage.alpha_args)
    )


def _argument(stage: StageKey, arg: int, alpha: bool) -> str:
    """The GLSL value of a D3DTA argument: vec4 for a colour argument, float for an alpha one."""
    s = stage.stage
    base = {
        D3DTA_DIFFUSE: "diffuse",
        D3DTA_CURRENT: "current",
        D3DTA_TEXTURE: f"texel_{s}" if stage.texture is not TextureKind.NONE else "vec4(1.0)",
        D3DTA_TFACTOR: "texture_factor",
        D3DTA_SPECULAR: "specular",
        D3DTA_TEMP: "temp",
        D3DTA_CONSTANT: f"stage_constant[{s}]",
    }[arg & D3DTA_SELECTMASK]
    # D3D9: COMPLEMENT and ALPHAREPLICATE commute: 1 - x.a either way (D3DTA page).
    if alpha:
        return f"1.0 - {base}.a" if arg & D3DTA_COMPLEMENT else f"{base}.a"
    value = f"vec4({base}.a)" if arg & D3DTA_ALPHAREPLICATE else base
    return f"vec4(1.0) - {value}" if arg & D3DTA_COMPLEMENT else value


def _op_text(op: int, args: tuple[int, int, int]) -> str:
    names = [_ARG_NAMES[arg & D3DTA_SELECTMASK]
             + ("|D3DTA_COMPLEMENT" if arg & D3DTA_COMPLEMENT else "")
             + ("|D3DTA_ALPHAREPLICATE" if arg & D3DTA_ALPHAREPLICATE else "")
             for arg in args if arg != NO_ARG]
    return f"{_OP_NAMES.get(op, str(op))}({', '.join(names)})"


def _blend_alpha(op: int, s: int) -> str:
    return {
        D3DTOP_BLENDDIFFUSEALPHA: "diffuse.a",
        D3DTOP_BLENDTEXTUREALPHA: f"texel_{s}.a",
        D3DTOP_BLENDFACTORALPHA: "texture_factor.a",
        D3DTOP_BLENDCURRENTALPHA: "current.a",
    }[op]


def _operation(op: int, s: int, a0: str, a1: str, a2: str, alpha: bool) -> str:
    """The equation of D3DTEXTUREOP ``op`` on the named arguments (``.rgb`` of vec4s, or floats)."""
    c = "" if alpha else ".rgb"
    x0, x1, x2 = f"{a0}{c}", f"{a1}{c}", f"{a2}{c}"
    # the alpha of a colour argument; an alpha argument is its own alpha
    alpha1 = a1 if alpha else f"{a1}.a"
    one = "1.0"
    if op in (D3DTOP_SELECTARG1, D3DTOP_PREMODULATE):
        # D3D9: PREMODULATE passes ARG1 on, the next stage unchanged (oracle scene
        # texture_premodulate_bump, dump premodulate; the D3DTEXTUREOP page's "modulate with the next
        # stage's texture" is not what it draws; not recorded on Windows)
        return x1
    if op == D3DTOP_MODULATE:
        return f"{x1} * {x2}"
    if op == D3DTOP_MODULATE2X:
        return f"2.0 * {x1} * {x2}"
    if op == D3DTOP_MODULATE4X:
        return f"4.0 * {x1} * {x2}"
    if op == D3DTOP_ADD:
        return f"{x1} + {x2}"
    if op == D3DTOP_ADDSIGNED:
        return f"{x1} + {x2} - 0.5"
    if op == D3DTOP_ADDSIGNED2X:
        return f"2.0 * ({x1} + {x2} - 0.5)"
    if op == D3DTOP_SUBTRACT:
        return f"{x1} - {x2}"
    if op == D3DTOP_ADDSMOOTH:
        return f"{x1} + {x2} - {x1} * {x2}"
    if op in (D3DTOP_BLENDDIFFUSEALPHA, D3DTOP_BLENDTEXTUREALPHA, D3DTOP_BLENDFACTORALPHA,
              D3DTOP_BLENDCURRENTALPHA):
        return f"mix({x2}, {x1}, {_blend_alpha(op, s)})"
    if op == D3DTOP_BLENDTEXTUREALPHAPM:
        return f"{x1} + {x2} * (1.0 - texel_{s}.a)"
    if op == D3DTOP_MODULATEALPHA_ADDCOLOR:
        return f"{x1} + {alpha1} * {x2}"
    if op == D3DTOP_MODULATECOLOR_ADDALPHA:
        return f"{x1} * {x2} + {alpha1}"
    if op == D3DTOP_MODULATEINVALPHA_ADDCOLOR:
        return f"({one} - {alpha1}) * {x2} + {x1}"
    if op == D3DTOP_MODULATEINVCOLOR_ADDALPHA:
        return f"({one} - {x1}) * {x2} + {alpha1}"
    if op == D3DTOP_DOTPRODUCT3:
        return f"vec3(4.0 * dot({x1} - 0.5, {x2} - 0.5))"
    if op == D3DTOP_MULTIPLYADD:
        return f"{x0} + {x1} * {x2}"
    if op == D3DTOP_LERP:
        return f"mix({x2}, {x1}, {x0})"
    raise ValueError(f"no equation for D3DTEXTUREOP {op}")


def _stage_coords(w: GlslWriter, key: ShaderKey, stage: StageKey) -> str:
    """The coordinates stage ``stage`` samples at, divided per pixel where D3DTTFF_PROJECTED asks."""
    tc = stage.texcoord
    s = stage.stage
    if key.point_sprite and stage.texture is TextureKind.TEX2D:
        # D3D9: a point sprite's coordinates run from (0, 0) at its top left to (1, 1) ("Point Sprites"
        # page; oracle scene points, dump sprite). GL's origin is the upper left in GL's window, which
        # is D3D's bottom row.
        w.line(f"vec2 coords_{s} = vec2(gl_PointCoord.x, 1.0 - gl_PointCoord.y);")
    elif stage.texture is TextureKind.CUBE:
        w.line(f"vec3 coords_{s} = texcoord_{s}.xyz;")
    else:
        dims = "xyz" if stage.texture is TextureKind.VOLUME else "xy"
        vec = "vec3" if stage.texture is TextureKind.VOLUME else "vec2"
        divisor = _divisor(tc) if tc is not None else None
        if divisor is not None:
            # Divided here, after interpolation, as the rasteriser does.
            w.line(f"{vec} coords_{s} = texcoord_{s}.{dims} / texcoord_{s}.{divisor};")
        else:
            w.line(f"{vec} coords_{s} = texcoord_{s}.{dims};")
    previous = _stage_numbered(key, s - 1)
    if previous is not None and previous.color_op in _BUMP_OPS and stage.texture is TextureKind.TEX2D:
        w.line(f"coords_{s} += bump_{s - 1};")
    return f"coords_{s}"


def _divisor(tc: TexCoordKey) -> str | None:
    """The component D3DTTFF_PROJECTED divides by, None where nothing is divided."""
    if not tc.projected:
        return None
    # D3D9: COUNTn | PROJECTED divides by the n-th component of the product; PROJECTED without a count
    # (or with an invalid one) by the set's last float; COUNT1 divides nothing (Windows in visual.c
    # texture_transform_flags_test, its projected groups; the oracle, Wine, differs: by w under COUNT2)
    if tc.count >= 2:
        return "xyzw"[tc.count - 1]
    if tc.count == 0 and tc.components >= 2:
        return "xyzw"[tc.components - 1]
    return None


def _stage_numbered(key: ShaderKey, number: int) -> StageKey | None:
    for stage in key.stages:
        if stage.stage == number:
            return stage
    return None


def _sample(w: GlslWriter, key: ShaderKey, stage: StageKey) -> None:
    s = stage.stage
    coords = _stage_coords(w, key, stage)
    w.line(f"vec4 texel_{s} = texture(texture_{s}, {coords});")
    if stage.texture is not TextureKind.CUBE:
        _far_coordinates(w, stage, coords)
    if stage.srgb:
        # D3D9: SRGBTEXTURE decodes the texel's rgb from sRGB to linear before the cascade
        w.line(f"texel_{s}.rgb = mix(texel_{s}.rgb / 12.92, pow((texel_{s}.rgb + 0.055) / 1.055, vec3(2.4)),"
               f" greaterThan(texel_{s}.rgb, vec3(0.04045)));")
    previous = _stage_numbered(key, s - 1)
    if previous is not None and previous.color_op == D3DTOP_BUMPENVMAPLUMINANCE:
        w.line(f"texel_{s} *= luminance_{s - 1};")
    if stage.color_op in _BUMP_OPS:
        # D3D9: the stage's (du, dv) times its BUMPENVMAT moves the next stage's coordinates:
        # u += du M00 + dv M10, v += du M01 + dv M11 (D3DTOP_BUMPENVMAP page); LUMINANCE scales
        # the next stage's texel by L * LSCALE + LOFFSET, saturated
        w.line(f"vec2 bump_{s} = texel_{s}.rg * bump_env_matrix[{s}];")
        if stage.color_op == D3DTOP_BUMPENVMAPLUMINANCE:
            w.line(f"float luminance_{s} = clamp(texel_{s}.b * bump_env_lscale[{s}] + bump_env_loffset[{s}],"
                   " 0.0, 1.0);")


def _far_coordinates(w: GlslWriter, stage: StageKey, coords: str) -> None:
    """Samples again, at coordinates clamped to +-COORDINATE_LIMIT, where a coordinate lies beyond it."""
    s = stage.stage
    # D3D9: a coordinate beyond every texel samples as any huge one of its sign does (CLAMP: the last or
    # the first texel, D3DTEXTUREADDRESS page; stability case texcoord_3e38_clamp), but llvmpipe reads
    # texel 0 for u = 3e38 (and 2^64) under POINT CLAMP. Every float32 beyond 2^24 is an even integer,
    # so every address mode reads it as it reads 2^24. The derivatives (the mip level) stay those of
    # the coordinates themselves, taken here where every pixel of the quad runs; a NaN stays NaN.
    vec = _COORDINATE_TYPES[stage.texture]
    w.line(f"{vec} far_{s} = {vec}({COORDINATE_LIMIT});")
    w.line(f"{vec} dx_{s} = dFdx({coords});")
    w.line(f"{vec} dy_{s} = dFdy({coords});")
    with w.block(f"if (any(greaterThan(abs({coords}), far_{s})))"):
        w.line(f"{coords} = mix(clamp({coords}, -far_{s}, far_{s}), {coords}, isnan({coords}));")
        w.line(f"texel_{s} = textureGrad(texture_{s}, {coords}, dx_{s}, dy_{s});")


def pixel_cascade(w: GlslWriter, key: ShaderKey, diffuse: str, specular: str) -> None:
    """``color``: the texture stages' cascade over the diffuse colour (D3D9's current register)."""
    w.line(f"vec4 diffuse = {diffuse};")
    if any(_reads(stage, D3DTA_SPECULAR) for stage in key.stages):
        w.line(f"vec4 specular = {specular};")
    # D3D9: CURRENT starts as the diffuse colour (canonicalised in the key: reads before the first
    # write name D3DTA_DIFFUSE), TEMP as 0 (D3DTA_TEMP page)
    w.line("vec4 current = diffuse;")
    if any(stage.result_temp or _reads(stage, D3DTA_TEMP) for stage in key.stages):
        w.line("vec4 temp = vec4(0.0);")
    for stage in key.stages:
        s = stage.stage
        w.line(f"// stage {s}: COLOROP {_op_text(stage.color_op, stage.color_args)},"
               f" ALPHAOP {_op_text(stage.alpha_op, stage.alpha_args)}"
               + (" -> D3DTA_TEMP" if stage.result_temp else ""))
        if stage.texture is not TextureKind.NONE:
            _sample(w, key, stage)
        if stage.color_op in _BUMP_OPS:
            # D3D9: a bump stage writes neither CURRENT nor TEMP (the key's note on StageKey)
            continue
        for k, arg in enumerate(stage.color_args):
            if arg != NO_ARG:
                w.line(f"vec4 color_arg{k}_{s} = {_argument(stage, arg, False)};")
        # D3D9: DOTPRODUCT3 as the alpha operation dots the arguments' rgb, as the colour operation does
        # (oracle scene texture_ops, dump dotproduct3_alpha; not recorded on Windows)
        alpha_dot = stage.alpha_op == D3DTOP_DOTPRODUCT3
        for k, arg in enumerate(stage.alpha_args):
            if arg != NO_ARG:
                kind = "vec4" if alpha_dot else "float"
                w.line(f"{kind} alpha_arg{k}_{s} = {_argument(stage, arg, not alpha_dot)};")
        color_names = [f"color_arg{k}_{s}" for k in range(3)]
        alpha_names = [f"alpha_arg{k}_{s}" for k in range(3)]
        w.line(f"vec3 color_result_{s} = {_operation(stage.color_op, s, *color_names, False)};")
        if stage.color_op == D3DTOP_DOTPRODUCT3:
            # D3D9: DOTPRODUCT3 as the colour operation replicates its result to alpha too, whatever
            # the alpha operation (D3DTEXTUREOP page)
            w.line(f"float alpha_result_{s} = color_result_{s}.r;")
        elif alpha_dot:
            w.line(f"float alpha_result_{s} = {_operation(stage.alpha_op, s, *alpha_names, False)}.r;")
        else:
            w.line(f"float alpha_result_{s} = {_operation(stage.alpha_op, s, *alpha_names, True)};")
        target = "temp" if stage.result_temp else "current"
        # D3D9: every stage's result is saturated to [0, 1] (D3DTEXTUREOP page)
        w.line(f"{target} = saturate(vec4(color_result_{s}, alpha_result_{s}));")
    w.line("vec4 color = current;")


# --- shared by the stages -----------------------------------------------------------------------


def _fog_factor_lines(w: GlslWriter, key: ShaderKey, distance: str) -> None:
    """``fog_factor`` from ``distance`` by the fog mode of ``key``, unclamped (the reference's copy in
    backends/reference/vertex.py is independent on purpose)."""
    if key.fog_mode is Fog.LINEAR:
        w.line("float fog_span = fog_end - fog_start;")
        if key.fog_source in VERTEX_FOG:
            # D3D9: vertex fog with FOGSTART == FOGEND fogs everything (oracle scene
            # fog_start_equals_end, dump vertex; wined3d's get_fog_start_end says the same).
            unequal = f"(fog_end - {distance}) / fog_span : 0.0"
        else:
            # D3D9: table fog with FOGSTART == FOGEND fogs what lies beyond start, nothing nearer
            # (oracle scene fog_start_equals_end, dump table).
            unequal = f"(fog_end - {distance}) / fog_span : ({distance} < fog_start ? 1.0 : 0.0)"
        w.line(f"fog_factor = fog_span != 0.0 ? {unequal};")
    elif key.fog_mode is Fog.EXP:
        w.line(f"fog_factor = exp(-fog_density * {distance});")
    else:
        w.line(f"float fog_exponent = fog_density * {distance};")
        w.line("fog_factor = exp(-fog_exponent * fog_exponent);")


# safe_normalize scales by the largest component first, so that no float32 length (1e-20 or 1e20)
# underflows or overflows when squared; a zero, NaN or Inf vector gives 0 (as the reference's
# safe_normalize_rows). min() and clamp() may turn NaN into a bound (IEEE minNum); normalize_unit_sum,
# capped and finite keep a NaN, which saturate() later makes 0, as a plain float32 D3D9 pipeline does
# (the reference propagates NaN the same way).
HELPERS = """\
const float FLT_MAX = 3.402823466e38;

// normalize() of any finite float32 vector; 0 for a zero or non-finite one instead of NaN
vec3 safe_normalize(vec3 v) {
    float largest = max(max(abs(v.x), abs(v.y)), abs(v.z));
    if (!(largest > 0.0) || isinf(largest)) {
        return vec3(0.0);
    }
    vec3 u = v / largest;
    return u * inversesqrt(dot(u, u));
}

// normalize() of a sum of two unit vectors (no under- or overflow to fear); 0 for a zero one
vec3 normalize_unit_sum(vec3 v) {
    float length_squared = dot(v, v);
    return length_squared > 0.0 ? v * inversesqrt(length_squared) : vec3(0.0);
}

// a value kept within the float32 range, so that 0 * huge is 0 and huge - huge is not NaN
float capped(float x) {
    return isnan(x) ? x : min(x, FLT_MAX);
}

vec3 finite(vec3 v) {
    return mix(clamp(v, -FLT_MAX, FLT_MAX), v, isnan(v));
}

// D3D9's saturation of a colour: NaN -> 0, then [0, 1]
vec4 saturate(vec4 v) {
    return clamp(mix(v, vec4(0.0), isnan(v)), 0.0, 1.0);
}

"""
"""The GLSL functions both stages may call, the same for every key."""


# --- the lighting function ----------------------------------------------------------------------


def _lighting_function(w: GlslWriter, key: ShaderKey, saturate_colors: bool = True) -> None:
    """``void light_vertex(position, normal, vertex colours, out colour0, out colour1)``: D3D9 lighting."""
    params = "vec3 view_position, vec3 normal, vec4 vertex_diffuse, vec4 vertex_specular"
    with w.block(f"void light_vertex({params}, out vec4 color0, out vec4 color1)"):
        w.line("vec3 ambient_sum = vec3(0.0);")
        w.line("vec3 diffuse_sum = vec3(0.0);")
        w.line("vec3 specular_sum = vec3(0.0);")
        if _lit_specular(key):
            if key.local_viewer:
                w.line("vec3 to_eye = -safe_normalize(view_position);")
            else:
                w.line("vec3 to_eye = vec3(0.0, 0.0, -1.0);  // LOCALVIEWER FALSE: the view direction")
        for group, count in key.light_groups():
            with w.block(f"for (int i = 0; i < {count}; i++)"):
                _light_direction_and_attenuation(w, group)
                if group == "spot":
                    _spot_cone(w)
                _light_terms(w, key, group)
        _lit_colors(w, key, saturate_colors)


def _lit_specular(key: ShaderKey) -> bool:
    return key.specular and key.has_normal


def _light_direction_and_attenuation(w: GlslWriter, group: str) -> None:
    """``to_light`` and ``atten`` of light i of ``group``."""
    if group == "directional":
        w.line("vec3 to_light = directional_direction_to_light[i];")
        w.line("float atten = 1.0;")
        return
    w.line(f"vec3 light_vector = {group}_position[i] - view_position;")
    w.line("float light_distance = length(light_vector);")
    w.line("vec3 to_light = safe_normalize(light_vector);")
    w.line(f"vec3 k = {group}_attenuation[i];")
    w.line("float atten_denominator = k.x + k.y * light_distance + k.z * light_distance * light_distance;")
    w.line("float atten = capped(1.0 / atten_denominator);")
    w.line(f"atten = light_distance <= {group}_range[i] ? atten : 0.0;")


def _spot_cone(w: GlslWriter) -> None:
    """Scales ``atten`` by the spot cone of spot light i."""
    w.line("float rho = dot(-to_light, spot_direction[i]);")
    w.line("float cos_half_theta = spot_cos_half_theta[i];")
    w.line("float cos_half_phi = spot_cos_half_phi[i];")
    # D3D9: inside the inner cone is tested first, so a Theta wider than Phi lights
    # the whole inner cone fully (oracle scene light_spot, dump theta_gt_phi).
    w.line("float spot = 0.0;")
    with w.block("if (rho > cos_half_theta)"):
        w.line("spot = 1.0;")
    with w.block("else if (rho > cos_half_phi)"):
        w.line("float ramp = (rho - cos_half_phi) / (cos_half_theta - cos_half_phi);")
        w.line("spot = capped(pow(ramp, spot_falloff[i]));")
    w.line("atten = capped(atten * spot);")


def _light_terms(w: GlslWriter, key: ShaderKey, group: str) -> None:
    """Adds light i of ``group`` to the ambient, diffuse and specular sums."""
    # Each light's terms and their sums are kept finite like the attenuation (DXVK's
    # min(att, FLT_MAX)), so that a light of colour 1e30 never gives 0 * inf = NaN.
    w.line(f"ambient_sum += finite({group}_ambient[i] * atten);")
    if not key.has_normal:
        return
    w.line("float n_dot_l = dot(normal, to_light);")
    w.line("float lambert = clamp(n_dot_l, 0.0, 1.0) * atten;")
    w.line(f"diffuse_sum += finite({group}_diffuse[i] * lambert);")
    if _lit_specular(key):
        w.line("vec3 half_vector = normalize_unit_sum(to_light + to_eye);")
        w.line("float n_dot_h = dot(normal, half_vector);")
        with w.block("if (n_dot_l > 0.0 && n_dot_h > 0.0)"):
            # unnormalised normals make N.H > 1: a large Power then overflows float32
            w.line("float highlight = capped(pow(n_dot_h, material_power));")
            w.line("highlight = capped(highlight * atten);")
            w.line(f"specular_sum += finite({group}_specular[i] * highlight);")


def _material(key: ShaderKey, which: str) -> str:
    source = getattr(key, f"{which}_source")
    return {
        Source.MATERIAL: f"material_{which}",
        Source.COLOR1: "vertex_diffuse",
        Source.COLOR2: "vertex_specular",
    }[source]


def _lit_colors(w: GlslWriter, key: ShaderKey, saturate_colors: bool) -> None:
    """``color0`` and ``color1`` from the sums, the material and the rendered lighting terms."""
    terms = key.lighting_terms
    w.line(f"vec4 diffuse_color = {_material(key, 'diffuse')};")
    w.line(f"vec4 ambient_color = {_material(key, 'ambient')};")
    w.line(f"vec4 emissive_color = {_material(key, 'emissive')};")
    w.line("vec3 lit = vec3(0.0);")
    if LightingTerm.EMISSIVE in terms:
        w.line("lit += emissive_color.rgb;")
    if LightingTerm.AMBIENT in terms:
        w.line("lit += finite(ambient_color.rgb * (global_ambient + finite(ambient_sum)));")
    if LightingTerm.DIFFUSE in terms:
        w.line("lit += finite(diffuse_color.rgb * finite(diffuse_sum));")
    clamp = "saturate" if saturate_colors else ""
    w.line(f"color0 = {clamp}(vec4(lit, diffuse_color.a));")
    if _lit_specular(key):
        w.line(f"vec4 specular_color = {_material(key, 'specular')};")
        scale = "specular_sum" if LightingTerm.SPECULAR in terms else "vec3(0.0)"
        w.line(f"color1 = {clamp}(vec4(specular_color.rgb * finite({scale}), specular_color.a));")
    else:
        w.line("color1 = vec4(0.0);")


# --- what the stages read -----------------------------------------------------------------------


def program_uniforms(key: ShaderKey) -> tuple[Uniform, ...]:
    """The uniforms that the vertex or the pixel stage of ``key`` reads, in UNIFORMS order."""
    read = set(vertex_stage(key).uniforms) | set(fragment_stage(key).uniforms)
    return tuple(uniform for uniform in UNIFORMS if uniform in read)


def stage_uniforms(key: ShaderKey, stage: str) -> set[str]:
    """The names of the uniforms that the "vertex" or the "fragment" stage of ``key`` reads."""
    if stage not in ("vertex", "fragment"):
        raise ValueError(f"the stages are 'vertex' and 'fragment', not {stage!r}")
    source = vertex_stage(key) if stage == "vertex" else fragment_stage(key)
    return {uniform.name for uniform in source.uniforms}


def uniform_declarations(key: ShaderKey) -> list[tuple[str, str, int]]:
    """(name, GLSL type, array length or 0) of every uniform the programs of ``key`` read."""
    return [(uniform.name, uniform.glsl_type, uniform.count(key)) for uniform in program_uniforms(key)]
