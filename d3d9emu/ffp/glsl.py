"""GLSL generated from a shader key: one step per line, named like the float64 equations.

The uniform declarations come from ``uniform_declarations(key)``, the one list the GL uploader also
walks, so declarations and uploads cannot drift apart.
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager

from .key import Fog, FogSource, LightingTerm, ShaderKey, Source

GLSL_VERSION = "#version 330 core"


class GlslWriter:
    """Indented GLSL text, one statement per line."""

    def __init__(self) -> None:
        self.lines: list[str] = []
        self.depth = 0

    def line(self, text: str = "") -> None:
        self.lines.append(("    " * self.depth + text) if text else "")

    @contextmanager
    def block(self, head: str) -> Iterator[None]:
        self.line(head + " {")
        self.depth += 1
        yield
        self.depth -= 1
        self.line("}")

    def text(self) -> str:
        return "\n".join(self.lines) + "\n"


def uniform_declarations(key: ShaderKey) -> list[tuple[str, str, int]]:
    """(name, GLSL type, array length or 0) for every uniform the programs of ``key`` read."""
    decls: list[tuple[str, str, int]] = []
    if key.transformed:
        decls.append(("viewport", "vec4", 0))
    else:
        decls += [("world_view_projection", "mat4", 0), ("viewport", "vec4", 0)]
        if key.lighting or key.fog_source in (FogSource.VERTEX_DEPTH, FogSource.VERTEX_RANGE):
            decls.append(("world_view", "mat4", 0))
    if key.lighting:
        decls += [
            ("material_diffuse", "vec4", 0),
            ("material_ambient", "vec4", 0),
            ("material_specular", "vec4", 0),
            ("material_emissive", "vec4", 0),
            ("global_ambient", "vec3", 0),
        ]
        if key.has_normal:
            decls.append(("normal_matrix", "mat3", 0))
            if key.specular:
                decls.append(("material_power", "float", 0))
        for prefix, count in (
            ("directional", key.directional_lights),
            ("point", key.point_lights),
            ("spot", key.spot_lights),
        ):
            if not count:
                continue
            decls += [(f"{prefix}_diffuse", "vec3", count), (f"{prefix}_ambient", "vec3", count)]
            if key.specular and key.has_normal:
                decls.append((f"{prefix}_specular", "vec3", count))
            if prefix == "directional":
                decls.append(("directional_direction_to_light", "vec3", count))
            else:
                decls += [
                    (f"{prefix}_position", "vec3", count),
                    (f"{prefix}_range", "float", count),
                    (f"{prefix}_attenuation", "vec3", count),
                ]
            if prefix == "spot":
                decls += [
                    ("spot_direction", "vec3", count),
                    ("spot_cos_half_theta", "float", count),
                    ("spot_cos_half_phi", "float", count),
                    ("spot_falloff", "float", count),
                ]
    if key.fog_source is not FogSource.NONE:
        decls.append(("fog_color", "vec3", 0))
        if key.fog_mode is Fog.LINEAR:
            decls += [("fog_start", "float", 0), ("fog_end", "float", 0)]
        elif key.fog_mode in (Fog.EXP, Fog.EXP2):
            decls.append(("fog_density", "float", 0))
    if key.alpha_test:
        decls += [("alpha_ref", "float", 0), ("alpha_func", "int", 0)]
    return decls


def _declare(w: GlslWriter, key: ShaderKey, names: set[str] | None = None) -> None:
    for name, glsl_type, count in uniform_declarations(key):
        if names is None or name in names:
            w.line(f"uniform {glsl_type} {name}" + (f"[{count}];" if count else ";"))


_VERTEX_ONLY = {"world_view_projection", "viewport", "world_view", "normal_matrix"}
_FRAGMENT_ONLY = {"fog_color", "alpha_ref", "alpha_func"}


_FOG_PARAMETERS = {"fog_start", "fog_end", "fog_density"}


def stage_uniforms(key: ShaderKey, stage: str) -> set[str]:
    """The uniforms of ``key`` that the "vertex" or the "fragment" stage reads."""
    names = {name for name, _, _ in uniform_declarations(key)}
    fragment = set(_FRAGMENT_ONLY)
    if key.fog_source in (FogSource.TABLE_Z, FogSource.TABLE_W):
        fragment |= _FOG_PARAMETERS
    if key.per_pixel:
        fragment |= names - _VERTEX_ONLY - _FRAGMENT_ONLY - _FOG_PARAMETERS
    fragment &= names
    return fragment if stage == "fragment" else names - fragment


def _fog_factor_lines(w: GlslWriter, key: ShaderKey, distance: str) -> None:
    if key.fog_mode is Fog.LINEAR:
        w.line("float fog_span = fog_end - fog_start;")
        if key.fog_source in (FogSource.VERTEX_DEPTH, FogSource.VERTEX_RANGE):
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
    # D3D9: the factor saturates, a NaN one (FOGDENSITY NaN) to 0: all fog (oracle scene
    # stability_nonfinite, dump nan_fog_density).
    w.line("fog_factor = isnan(fog_factor) ? 0.0 : clamp(fog_factor, 0.0, 1.0);")


def _material(key: ShaderKey, which: str) -> str:
    source = getattr(key, f"{which}_source")
    return {
        Source.MATERIAL: f"material_{which}",
        Source.COLOR1: "vertex_diffuse",
        Source.COLOR2: "vertex_specular",
    }[source]


def _helpers(w: GlslWriter) -> None:
    w.line("const float FLT_MAX = 3.402823466e38;")
    w.line()
    # Scaled by the largest component first, so that no float32 length (1e-20 or 1e20) underflows or
    # overflows when squared; a zero, NaN or Inf vector gives 0 (as the reference's safe_normalize_rows).
    w.line("// normalize() of any finite float32 vector; 0 for a zero or non-finite one instead of NaN")
    with w.block("vec3 safe_normalize(vec3 v)"):
        w.line("float largest = max(max(abs(v.x), abs(v.y)), abs(v.z));")
        with w.block("if (!(largest > 0.0) || isinf(largest))"):
            w.line("return vec3(0.0);")
        w.line("vec3 u = v / largest;")
        w.line("return u * inversesqrt(dot(u, u));")
    w.line()
    # min() and clamp() may turn NaN into a bound (IEEE minNum); these keep a NaN, which saturate()
    # later makes 0, as a plain float32 D3D9 pipeline does (the reference propagates NaN the same way).
    w.line("// normalize() of a sum of two unit vectors (no under- or overflow to fear); 0 for a zero one")
    with w.block("vec3 normalize_unit_sum(vec3 v)"):
        w.line("float length_squared = dot(v, v);")
        w.line("return length_squared > 0.0 ? v * inversesqrt(length_squared) : vec3(0.0);")
    w.line()
    w.line("// a value kept within the float32 range, so that 0 * huge is 0 and huge - huge is not NaN")
    with w.block("float capped(float x)"):
        w.line("return isnan(x) ? x : min(x, FLT_MAX);")
    w.line()
    with w.block("vec3 finite(vec3 v)"):
        w.line("return mix(clamp(v, -FLT_MAX, FLT_MAX), v, isnan(v));")
    w.line()
    w.line("// D3D9's saturation of a colour: NaN -> 0, then [0, 1]")
    with w.block("vec4 saturate(vec4 v)"):
        w.line("return clamp(mix(v, vec4(0.0), isnan(v)), 0.0, 1.0);")
    w.line()


def _lighting_function(w: GlslWriter, key: ShaderKey, saturate_colors: bool = True) -> None:
    """``void light_vertex(position, normal, vertex colours, out colour0, out colour1)``: D3D9 lighting."""
    terms = key.lighting_terms
    lit_specular = key.specular and key.has_normal
    params = "vec3 view_position, vec3 normal, vec4 vertex_diffuse, vec4 vertex_specular"
    with w.block(f"void light_vertex({params}, out vec4 color0, out vec4 color1)"):
        w.line("vec3 ambient_sum = vec3(0.0);")
        w.line("vec3 diffuse_sum = vec3(0.0);")
        w.line("vec3 specular_sum = vec3(0.0);")
        if lit_specular:
            if key.local_viewer:
                w.line("vec3 to_eye = -safe_normalize(view_position);")
            else:
                w.line("vec3 to_eye = vec3(0.0, 0.0, -1.0);  // LOCALVIEWER FALSE: the view direction")
        for prefix, count in (
            ("directional", key.directional_lights),
            ("point", key.point_lights),
            ("spot", key.spot_lights),
        ):
            if not count:
                continue
            with w.block(f"for (int i = 0; i < {count}; i++)"):
                if prefix == "directional":
                    w.line("vec3 to_light = directional_direction_to_light[i];")
                    w.line("float atten = 1.0;")
                else:
                    w.line(f"vec3 light_vector = {prefix}_position[i] - view_position;")
                    w.line("float light_distance = length(light_vector);")
                    w.line("vec3 to_light = safe_normalize(light_vector);")
                    w.line(f"vec3 k = {prefix}_attenuation[i];")
                    w.line(
                        "float atten_denominator = k.x + k.y * light_distance"
                        " + k.z * light_distance * light_distance;"
                    )
                    w.line("float atten = capped(1.0 / atten_denominator);")
                    w.line(f"atten = light_distance <= {prefix}_range[i] ? atten : 0.0;")
                if prefix == "spot":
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
                # Each light's terms and their sums are kept finite like the attenuation (DXVK's
                # min(att, FLT_MAX)), so that a light of colour 1e30 never gives 0 * inf = NaN.
                w.line(f"ambient_sum += finite({prefix}_ambient[i] * atten);")
                if key.has_normal:
                    w.line("float n_dot_l = dot(normal, to_light);")
                    w.line("float lambert = clamp(n_dot_l, 0.0, 1.0) * atten;")
                    w.line(f"diffuse_sum += finite({prefix}_diffuse[i] * lambert);")
                    if lit_specular:
                        w.line("vec3 half_vector = normalize_unit_sum(to_light + to_eye);")
                        w.line("float n_dot_h = dot(normal, half_vector);")
                        with w.block("if (n_dot_l > 0.0 && n_dot_h > 0.0)"):
                            # unnormalised normals make N.H > 1: a large Power then overflows float32
                            w.line("float highlight = capped(pow(n_dot_h, material_power));")
                            w.line("highlight = capped(highlight * atten);")
                            w.line(f"specular_sum += finite({prefix}_specular[i] * highlight);")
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
        if lit_specular:
            w.line(f"vec4 specular_color = {_material(key, 'specular')};")
            scale = "specular_sum" if LightingTerm.SPECULAR in terms else "vec3(0.0)"
            w.line(f"color1 = {clamp}(vec4(specular_color.rgb * finite({scale}), specular_color.a));")
        else:
            w.line("color1 = vec4(0.0);")


def vertex_shader(key: ShaderKey, saturate_colors: bool = True) -> str:
    """GLSL of the vertex stage for ``key``.

    ``saturate_colors=False`` (for tools, never for drawing) leaves the lit colours as summed, before
    D3D9's clamp would turn a NaN into 0.
    """
    w = GlslWriter()
    w.line(GLSL_VERSION)
    w.line(f"// d3d9emu fixed-function vertex stage for {key.describe()}")
    w.line()
    w.line("in vec4 in_position;" if key.transformed else "in vec3 in_position;")
    if key.has_normal:
        w.line("in vec3 in_normal;")
    if key.has_diffuse:
        w.line("in vec4 in_diffuse;  // D3DCOLOR bytes B, G, R, A as 0..255")
    if key.has_specular:
        w.line("in vec4 in_specular;  // D3DCOLOR bytes B, G, R, A as 0..255")
    _declare(w, key, stage_uniforms(key, "vertex"))
    w.line()
    flat = "flat " if key.flat else ""
    w.line(f"{flat}out vec4 color0;")
    w.line(f"{flat}out vec4 color1;")
    if key.per_pixel:
        w.line("out vec3 view_position_varying;")
        w.line("out vec3 normal_varying;")
    if key.fog_source is not FogSource.NONE:
        w.line("out float fog_factor;" if key.fog_source is not FogSource.TABLE_W else "out float fog_w;")
    w.line()
    _helpers(w)
    if key.lighting and not key.per_pixel:
        _lighting_function(w, key, saturate_colors)
        w.line()
    with w.block("void main()"):
        diffuse_in = "in_diffuse.zyxw / 255.0;" if key.has_diffuse else "vec4(1.0);"
        specular_in = "in_specular.zyxw / 255.0;" if key.has_specular else "vec4(0.0);"
        w.line("vec4 vertex_diffuse = " + diffuse_in)
        w.line("vec4 vertex_specular = " + specular_in)
        if key.transformed:
            w.line("// XYZRHW: screen coordinates; D3D9 pixel centres are integers, GL's half-integers")
            w.line("float clip_w = in_position.w != 0.0 ? 1.0 / in_position.w : 1.0;")
            w.line("vec2 ndc = (in_position.xy + 0.5 - viewport.xy) * 2.0 / viewport.zw - 1.0;")
            w.line("gl_Position = vec4(ndc * clip_w, in_position.z * clip_w, clip_w);")
        else:
            w.line("vec4 position = vec4(in_position, 1.0);  // D3D9 ignores the input W of XYZW")
            w.line("vec4 clip = position * world_view_projection;")
            w.line("// D3D9 -> GL: flip y (GL row 0 is D3D's top row) and move by half a pixel")
            w.line(
                "gl_Position = vec4(clip.x + clip.w / viewport.z, -clip.y + clip.w / viewport.w,"
                " clip.z, clip.w);"
            )
            if key.lighting or key.fog_source in (FogSource.VERTEX_DEPTH, FogSource.VERTEX_RANGE):
                w.line("vec4 view_position4 = position * world_view;")
                w.line(
                    "vec3 view_position = view_position4.w != 0.0 ? view_position4.xyz / view_position4.w"
                    " : view_position4.xyz;"
                )
        if key.lighting:
            w.line("vec3 normal = " + ("in_normal * normal_matrix;" if key.has_normal else "vec3(0.0);"))
            if key.normalize_normals:
                w.line("normal = safe_normalize(normal);")
            if key.per_pixel:
                w.line("view_position_varying = view_position;")
                w.line("normal_varying = normal;")
                w.line("color0 = vertex_diffuse;")
                w.line("color1 = vertex_specular;")
            else:
                w.line(
                    "light_vertex(view_position, normal, vertex_diffuse, vertex_specular, color0, color1);"
                )
        else:
            w.line("color0 = vertex_diffuse;")
            w.line("color1 = vertex_specular;")
        if key.fog_source is FogSource.SPECULAR_ALPHA:
            # D3D9: the fog factor is the alpha of the vertex's own specular colour, 0 without one,
            # whatever lighting computes (oracle scene fog_specular_alpha, dump lit_material_specular_alpha).
            w.line("fog_factor = vertex_specular.a;")
        elif key.fog_source is FogSource.VERTEX_DEPTH:
            _fog_factor_lines(w, key, "abs(view_position.z)")
        elif key.fog_source is FogSource.VERTEX_RANGE:
            _fog_factor_lines(w, key, "length(view_position)")
        elif key.fog_source is FogSource.TABLE_W:
            w.line("fog_w = gl_Position.w;")
        elif key.fog_source is FogSource.TABLE_Z:
            w.line("// table fog from z: evaluated per pixel from gl_FragCoord.z")
    return w.text()


def fragment_shader(key: ShaderKey) -> str:
    """GLSL of the pixel stage for ``key``."""
    w = GlslWriter()
    w.line(GLSL_VERSION)
    w.line(f"// d3d9emu fixed-function pixel stage for {key.describe()}")
    w.line()
    flat = "flat " if key.flat else ""
    w.line(f"{flat}in vec4 color0;")
    w.line(f"{flat}in vec4 color1;")
    if key.per_pixel:
        w.line("in vec3 view_position_varying;")
        w.line("in vec3 normal_varying;")
    if key.fog_source not in (FogSource.NONE, FogSource.TABLE_Z):
        w.line("in float fog_factor;" if key.fog_source is not FogSource.TABLE_W else "in float fog_w;")
    _declare(w, key, stage_uniforms(key, "fragment"))
    w.line("out vec4 frag_color;")
    w.line()
    if key.per_pixel:
        _helpers(w)
        _lighting_function(w, key)
        w.line()
    with w.block("void main()"):
        if key.per_pixel:
            w.line("vec3 normal = normal_varying;")
            if key.normalize_normals:
                w.line("normal = safe_normalize(normal);")
            w.line("vec4 lit_color0;")
            w.line("vec4 lit_color1;")
            w.line("light_vertex(view_position_varying, normal, color0, color1, lit_color0, lit_color1);")
            w.line("vec4 color = lit_color0;")
            specular_rgb = "lit_color1.rgb"
        else:
            w.line("vec4 color = color0;")
            specular_rgb = "color1.rgb"
        if key.specular:
            w.line(f"color.rgb += {specular_rgb};")
        if key.fog_source is FogSource.TABLE_Z or key.fog_source is FogSource.TABLE_W:
            w.line("float fog_factor;")
            distance = "gl_FragCoord.z" if key.fog_source is FogSource.TABLE_Z else "fog_w"
            _fog_factor_lines(w, key, distance)
        if key.fog_source is not FogSource.NONE:
            w.line("color.rgb = mix(fog_color, color.rgb, clamp(fog_factor, 0.0, 1.0));")
        if key.alpha_test:
            w.line("float alpha8 = floor(clamp(color.a, 0.0, 1.0) * 255.0 + 0.5) / 255.0;")
            w.line("bool alpha_pass = alpha_func == 2 ? alpha8 < alpha_ref")
            w.line("    : alpha_func == 3 ? alpha8 == alpha_ref : alpha_func == 4 ? alpha8 <= alpha_ref")
            w.line("    : alpha_func == 5 ? alpha8 > alpha_ref : alpha_func == 6 ? alpha8 != alpha_ref")
            w.line("    : alpha_func == 7 ? alpha8 >= alpha_ref : alpha_func == 8;")
            with w.block("if (!alpha_pass)"):
                w.line("discard;")
        w.line("frag_color = color;")
    return w.text()
