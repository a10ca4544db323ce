"""The catalogue: every case as a row of data, in report order.

A row names the case, its group, the stiff input and its value, the scene that draws it and the
tolerance of GL against the reference; then, where they apply, what D3D9 defines (a check of the image
and the rule), why GL may diverge, and the clean or origin scene to compare with.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from ...constants import (
    D3DFOG_EXP,
    D3DFOG_EXP2,
    D3DTADDRESS_CLAMP,
    D3DTADDRESS_MIRROR,
    D3DTADDRESS_WRAP,
    D3DTTFF_COUNT2,
    D3DTTFF_COUNT3,
    D3DTTFF_PROJECTED,
)
from ...d3dx.math import D3DXMatrixScaling
from .scenes import geometry as geo
from .scenes import lighting as lit
from .scenes import textures as tex
from .scenes.common import right_half
from .scenes.fog import (
    all_fogged,
    fog_exp,
    fog_linear,
    fogged_as_the_rule_gives,
    inverted_ramp,
    unfogged,
)
from .scenes.nonfinite import (
    Poison,
    bad_fog,
    bad_light,
    bad_material,
    bad_vertex,
    halves,
    inf_projection,
    nan_world,
)
from .vocabulary import EDGES, FLT_MAX, ROUNDING, STEEP, STEP, Case, Tolerance

NAN, INF = float("nan"), float("inf")

NH_ROUNDING = Tolerance(
    20,
    1.0,
    20,
    "float32 holds N.H near 1 only to 6e-8 (one ulp below 1): with Power 1e6 that is a factor "
    "exp(+-0.06) on the highlight, up to 15/255, plus rounding",
)
DENORMAL = Tolerance(0, 0.0, 255, "documented divergence: GL flushes float32 denormals to 0")
RECEDING = Tolerance(
    1,
    0.5,
    255,
    "beyond z = 8 the two surfaces are 2 D24 steps apart or less and which one wins is decided by rounding",
)
LLVMPIPE_SLIVERS = Tolerance(
    1,
    0.97,
    255,
    "llvmpipe's edges of triangles 1e4 viewports long are off by up to half a pixel; the reference's "
    "are exact",
)


def nonfinite(name: str, stiff: str, value: float, poison: Poison, why: str) -> Case:
    """A NaN/Inf case: the poisoned draw beside a clean one, which must come out unchanged."""
    return Case(
        name,
        "nan-inf",
        stiff,
        value,
        halves(poison),
        perturb=False,
        clean=halves(poison, clean_only=True),
        clean_mask=right_half,
        nonfinite_inputs=True,
        divergence=why,
    )


SPECULAR = (
    Case(
        "specular_power_0", "specular", "Power", 0.0, lit.specular_scene,
        d3d9=lit.specular_power_0_check,
        d3d9_rule="Power 0 gives (N.H)^0 = 1 inside the gate (scene specular, dump p0)",
    ),
    *(
        Case(f"specular_power_{power:g}", "specular", "Power", power, lit.specular_scene)
        for power in (1e-6, 0.5, 1.0, 128.0, 1e4, 1e30)
    ),
    Case(
        "specular_nh_1e-7_from_1", "specular", "normal tilt (N.H = 1 .. 1 - 4e-7)", 4.47e-4, lit.nh_near_one,
        NH_ROUNDING,
        divergence="(N.H)^1e6 with N.H within 4e-7 of 1: well-conditioned in the tilt (the reference's "
        "sensitivity is small), but float32 cannot represent N.H = 1 - 1e-7 closer than 6e-8, 60% of its "
        "distance from 1, so GL's highlight is off by up to exp(0.06): 17/255 measured",
    ),
)
ATTENUATION = (
    Case(
        "atten_light_at_vertex", "attenuation", "light offset from the vertex (d = 0, a0 = 0)", 0.0,
        lit.light_at_vertex, EDGES,
        divergence="d = 0 is a singularity of 1/(a1 d); near it the output saturates in both",
    ),
    Case("atten_a2_at_1e-6", "attenuation", "d (a2 only)", 1e-6, lit.a2_close),
    Case("atten_coefficients_1e-30", "attenuation", "a0 = a1 = a2", 1e-30, lit.coefficients),
    Case("atten_coefficients_1e30", "attenuation", "a0 = a1 = a2", 1e30, lit.coefficients),
    Case("range_sqrt_flt_max", "attenuation", "Range", math.sqrt(FLT_MAX), lit.range_huge),
    Case("range_1e-6", "attenuation", "Range", 1e-6, lit.range_tiny),
    Case(
        "atten_a2_denormal", "attenuation", "a2 (a float32 denormal)", 1e-38, lit.denormal_a2, DENORMAL,
        divergence="a2 = 1e-38 is below the smallest normal float32 (1.18e-38): llvmpipe (like GPUs "
        "and D3D9 hardware vertex processing) flushes it to 0 and lights at full strength; the float64 "
        "reference keeps it and attenuates by 1/(1 + 2.25)",
    ),
    Case(
        "range_equals_d", "attenuation", "Range (vertices at d == Range)", 5.0, lit.range_exact, STEP,
        d3d9=lit.range_includes_boundary,
        d3d9_rule="d == Range is lit (scene stability_defined, dump range_equals_d)",
        divergence="a vertex exactly at d == Range is lit and one ulp beyond is not: the rule's step",
    ),
)

SPOT = (
    Case(
        "spot_theta_eq_phi", "spot", "Theta = Phi", 1.0, lit.spot_hard_edge, STEP,
        d3d9=lit.spot_edge_check,
        d3d9_rule="Theta == Phi is a hard edge (scene light_spot, dump theta_eq_phi)",
    ),
    Case("spot_theta_0", "spot", "Theta", 0.0, lit.spot(None, 1.6, 1.0)),
    Case("spot_phi_pi", "spot", "Phi", math.pi, lit.spot(0.5, None, 1.0)),
    Case(
        "spot_falloff_0", "spot", "Falloff", 0.0, lit.spot(0.5, 1.4, None), STEP,
        divergence="Falloff 0 makes the cone a hard edge at Phi (ramp^0 = 1 inside, 0 outside)",
    ),
    Case("spot_falloff_1e-6", "spot", "Falloff", 1e-6, lit.spot(0.5, 1.4, None)),
    Case(
        "spot_falloff_1e6", "spot", "Falloff", 1e6, lit.spot(0.5, 1.4, None), STEEP,
        divergence="ramp^1e6 near the inner cone: a float32 rho error of 6e-8 can change it by a "
        "factor 1.06 (no vertex of this grid lies in that band, so GL agrees here)",
    ),
    Case(
        "spot_rho_at_cos_half_phi", "spot", "Phi (rho = cos(Phi/2) at 4 vertices)", lit.RHO_EDGE_PHI,
        lit.spot(0.5, None, 1.0),
    ),
    Case(
        "spot_rho_at_hard_edge", "spot", "Theta = Phi (rho = cos(Phi/2) at 4 vertices)", lit.RHO_EDGE_PHI,
        lit.spot_hard_edge, STEP,
        divergence="Theta == Phi with 4 vertices exactly on the edge (rho = 0.8 = cos(Phi/2)): the last "
        "bit of rho decides between 0 and 1 there (here GL and the reference both leave them dark)",
    ),
)

NORMALS = (
    *(
        Case(
            f"normal_length_{length:g}_{'normalized' if normalize else 'raw'}", "normals", "normal length",
            length, lit.normals_of_length(normalize),
            divergence="normalising a zero normal gives 0, a normal of length 1e-6 a unit one"
            if normalize and length == 0.0
            else "",
        )
        for length in (0.0, 1e-20, 1e20)
        for normalize in (False, True)
    ),
    Case(
        "world_nonuniform_scale", "normals", "scale y (x 1, z 0.25)", 4.0,
        lit.world_normals(lambda x: D3DXMatrixScaling(1.0, x, 0.25)),
    ),
    Case(
        "world_negative_scale", "normals", "scale x", -1.0,
        lit.world_normals(lambda x: D3DXMatrixScaling(x, 1.0, 1.0), False),
    ),
    Case(
        "world_singular", "normals", "scale z (0: singular)", 0.0,
        lit.world_normals(lambda x: D3DXMatrixScaling(1.0, 1.0, x), False), EDGES,
        divergence="a singular world matrix uses normals un-inverted (D3D9's rule); at 1e-6 the "
        "inverse-transpose is 1e6 times longer, so the case is a discontinuity by definition",
    ),
)

COLOURS_AND_GRAZING = (
    Case("light_colour_1e30", "colours", "light colour", 1e30, lit.colour_scene),
    Case("light_colour_-1e30", "colours", "light colour", -1e30, lit.colour_scene),
    Case("light_colours_plus_minus_1e35", "colours", "light colours +-x", 1e35, lit.opposite_colours),
    Case("many_lights_saturating", "colours", "8 light colours", 1e38, lit.many_lights),
    Case("grazing_diffuse_+1e-7", "grazing", "N.L", 1e-7, lit.grazing(False)),
    Case("grazing_diffuse_-1e-7", "grazing", "N.L", -1e-7, lit.grazing(False)),
    Case(
        "grazing_specular_+1e-7", "grazing", "N.L (specular gate)", 1e-7, lit.grazing(True), STEP,
        divergence="specular is gated by N.L > 0: at N.L = 1e-7 the gate is open and (N.H)^2 = 0.5, "
        "a step of 128/255 if float32 rounding puts N.L on the other side of 0",
    ),
    Case(
        "localviewer_eye_at_vertex", "grazing", "eye offset from the vertex", 0.0, lit.eye_at_vertex, EDGES,
        divergence="the direction to an eye at distance 0 is undefined (taken as 0): a discontinuity",
    ),
)

COORDINATES = (
    *(
        Case(
            f"translation_{offset}", "coordinates", f"translation / {offset}", float(offset),
            geo.far_away(1.0), EDGES, same_as=geo.far_away(0.0),
        )
        for offset in ("1e6", "1e7")
    ),
    Case(
        "depth_near_1e-4_at_1", "coordinates", "depth separation (1%) at distance 1", 0.01,
        geo.depth_pair(1.0),
        d3d9=geo.no_fighting,
        d3d9_rule="surfaces 17 D24 steps apart never fight (D24S8, LESSEQUAL)",
    ),
    Case(
        "depth_near_1e-4_receding", "coordinates", "depth separation (1%), z 0.5 .. 200", 0.01,
        geo.receding_pair, RECEDING,
        d3d9=geo.no_fighting_before_5,
        golden=False,
        d3d9_rule="no fighting nearer than z = 5 (the oracle's first fighting row is at z = 10.6)",
        divergence="1% apart is 16.6/z D24 steps: the reference fights beyond z = 16.6 (under 1 step), "
        "GL and the oracle from z = 9-11, their float32 clip z adding about one step of error",
    ),
)

CLIPPING = (
    Case("clip_behind_eye", "clipping", "z of the vertex behind the eye", 1.0, geo.behind_eye, EDGES),
    Case(
        "xyzrhw_rhw_0", "clipping", "rhw", 0.0, geo.rhw_quads,
        d3d9=geo.rhw_zero_draws,
        d3d9_rule="rhw 0 draws like rhw 1 (scene stability_defined, dump xyzrhw_rhw_0)",
        perturb=False,
    ),
    Case("degenerate_and_subpixel", "clipping", "sub-triangle size (pixels)", 0.3, geo.degenerate, EDGES),
    Case(
        "long_thin_triangles", "clipping", "sliver length (viewports)", 1e4, geo.long_thin, LLVMPIPE_SLIVERS,
        divergence="at 1e4 viewports llvmpipe (GL, and the oracle, which draws the same pixels) covers a "
        "diagonal sliver 0.375 px thick that passes no pixel centre; up to 3e3 and at 1e5 it agrees with "
        "the exact reference",
    ),
)

INVERTED = "end < start inverts the ramp (scene stability_defined)"
CLEAR_AT_0 = "density 0 leaves everything clear (scene stability_defined)"
ALL_FOG = "density 1e30 fogs everything (scene stability_defined)"
# (name, stiff input, value, scene, D3D9's result, its rule)
FOG_RESULTS = (
    ("fog_vertex_end_lt_start", "FOGEND", 4.0, fog_linear(False, 12.0, None), inverted_ramp, INVERTED),
    ("fog_table_end_lt_start", "FOGEND", 4.0, fog_linear(True, 12.0, None), inverted_ramp, INVERTED),
    ("fog_exp_density_0", "FOGDENSITY", 0.0, fog_exp(D3DFOG_EXP, False), unfogged, CLEAR_AT_0),
    ("fog_exp_density_1e30", "FOGDENSITY", 1e30, fog_exp(D3DFOG_EXP, False), all_fogged, ALL_FOG),
    ("fog_exp2_table_density_1e30", "FOGDENSITY", 1e30, fog_exp(D3DFOG_EXP2, True), all_fogged, ALL_FOG),
)
# What D3D9 gives for FOGSTART == FOGEND is the reference's fog function's (rule_factors): stated once.
FOG = (
    Case(
        "fog_vertex_start_eq_end", "fog", "FOGEND = FOGSTART", 8.0, fog_linear(False, 8.0, None), STEP,
        d3d9=fogged_as_the_rule_gives(False, 8.0, 8.0),
        d3d9_rule="vertex fog with start == end fogs everything (scene fog_start_equals_end)",
        divergence="start == end fogs everything; end = start(1 + 1e-6) is a ramp of slope 1e6",
    ),
    Case(
        "fog_table_start_eq_end", "fog", "FOGEND = FOGSTART", 8.0, fog_linear(True, 8.0, None), STEP,
        d3d9=fogged_as_the_rule_gives(True, 8.0, 8.0),
        d3d9_rule="table fog, start == end: clear before start, fogged from it on (fog_start_equals_end)",
        divergence="a hard edge at d = start: pixels there may land on either side",
    ),
    *(
        Case(name, "fog", stiff, value, draw, d3d9=check, d3d9_rule=rule)
        for name, stiff, value, draw, check, rule in FOG_RESULTS
    ),
)

# What a NaN or Inf input does to its draw (the draw beside it must stay as it is).
NONFINITE_EFFECTS = {
    "nan_world_matrix": "every vertex of the draw is NaN: the draw vanishes, later draws are intact",
    "inf_projection": "x/w is NaN or Inf for every vertex: the draw vanishes",
    "nan_vertex_position": "only the 6 triangles sharing the vertex vanish",
    "inf_vertex_position": "only the 6 triangles sharing the vertex vanish",
    "nan_normal": "the vertex's lit colour saturates to 0 (NaN -> 0, as the oracle shows)",
    "nan_light_diffuse": "the red channel of the draw saturates to 0",
    "inf_light_position": "the light is infinitely far: d = inf, attenuation 0",
    "nan_attenuation": "the attenuation is NaN: light terms saturate to 0",
    "nan_material": "the green channel and the specular saturate to 0",
    "nan_fog_density": "the fog factor saturates to 0 (all fog)",
}
NONFINITE = tuple(
    nonfinite(name, stiff, value, poison, NONFINITE_EFFECTS[name])
    for name, stiff, value, poison in (
        ("nan_world_matrix", "World (all NaN)", NAN, nan_world),
        ("inf_projection", "Projection _11", INF, inf_projection),
        ("nan_vertex_position", "one vertex's x", NAN, bad_vertex("position")),
        ("inf_vertex_position", "one vertex's x", INF, bad_vertex("position")),
        ("nan_normal", "one vertex's normal x", NAN, bad_vertex("normal")),
        ("nan_light_diffuse", "light Diffuse.r", NAN, bad_light("diffuse")),
        ("inf_light_position", "light Position.x", INF, bad_light("position")),
        ("nan_attenuation", "light Attenuation0", NAN, bad_light("attenuation")),
        ("nan_material", "material Diffuse.g and Power", NAN, bad_material),
        ("nan_fog_density", "FOGDENSITY", NAN, bad_fog),
    )
)

# Textures. The texels are 8-bit (every format emulated is 8 bits a channel or less, or DXT): a
# texel cannot hold a NaN or an Inf, so the non-finite inputs are coordinates, matrices and sampler
# values. The cases draw scenes the scene language carries but are not captured from the oracle
# (golden=False): what D3D9 defines is the address mode's, filter's and mip selection's own rule.
TEXEL_STEP = Tolerance(
    1,
    0.9,
    255,
    "at u = 1e6 float32 resolves 1/16, half a texel of the 8-texel texture: GL's float32 interpolation "
    "puts texel boundaries up to one texel away from the float64 reference's (a neighbour, 32/255 apart)",
)
CLAMP_EDGE = Tolerance(
    1,
    0.97,
    255,
    "u = 1e30 u0 clamps to the last texel but in the pixel column nearest u0 = 0, where float32 and "
    "float64 round u0 differently",
)
UNDEFINED = Tolerance(0, 0.0, 255, "documented divergence: D3D9 leaves the result undefined (see the row)")
CLAMP_RULE = "CLAMP reads the texel at 1.0 for coordinates beyond 1 (D3DTEXTUREADDRESS)"
ZERO_RULE = "coordinates within 1e-30 of 0 read texel (0, 0) under POINT, whatever the address mode"
EVEN_RULE = "3e38 is an even integer in float32 (a multiple of 2^104): WRAP and MIRROR read u = v = 0"
MIRROR_TURN = "; 1e6 (1 +- 1e-6) moves u by 1, which turns MIRROR's direction: a discontinuity"
ADDRESS_MODES = (("wrap", D3DTADDRESS_WRAP), ("clamp", D3DTADDRESS_CLAMP), ("mirror", D3DTADDRESS_MIRROR))


def texture_case(
    name: str, stiff: str, value: float, draw: Any, tolerance: Tolerance = ROUNDING, **more: Any
) -> Case:
    return Case(name, "textures", stiff, value, draw, tolerance, golden=False, **more)


def texture_nonfinite(name: str, stiff: str, value: float, poison: Any, why: str, **more: Any) -> Case:
    """A NaN/Inf texture case: the poisoned draw on the left, a clean textured one on the right."""
    return texture_case(
        name,
        stiff,
        value,
        tex.texture_halves(poison),
        perturb=False,
        clean=tex.texture_halves(poison, clean_only=True),
        clean_mask=right_half,
        divergence=why,
        **more,
    )


def _coordinate_case(offset: str, mode: str, address: int) -> Case:
    value = {"1e6": 1e6, "1e-30": 1e-30, "3e38": 3e38}[offset]
    uv, stiff = (
        (tex.scaled, "u, v scale (0..x)") if offset == "1e-30" else (tex.shifted, "u, v offset (x + 0..1)")
    )
    draw = tex.coordinates(uv, address)
    if offset == "1e-30":
        return texture_case(
            f"texcoord_{offset}_{mode}",
            stiff,
            value,
            draw,
            d3d9=tex.uniform(tex.texel_rgb(0, 0)),
            d3d9_rule=ZERO_RULE,
        )
    if mode == "clamp":
        return texture_case(
            f"texcoord_{offset}_{mode}",
            stiff,
            value,
            draw,
            d3d9=tex.uniform(tex.texel_rgb(7, 7)),
            d3d9_rule=CLAMP_RULE,
        )
    if offset == "3e38":
        return texture_case(
            f"texcoord_{offset}_{mode}",
            stiff,
            value,
            draw,
            d3d9=tex.uniform(tex.texel_rgb(0, 0)),
            d3d9_rule=EVEN_RULE,
        )
    return texture_case(
        f"texcoord_{offset}_{mode}",
        stiff,
        value,
        draw,
        TEXEL_STEP,
        divergence="1e6 + u keeps 4 bits of the fraction in float32 (the vertex data): each texel of the "
        "8-texel texture is 2 steps, and where the interpolated u falls between them is float32 rounding"
        + (MIRROR_TURN if mode == "mirror" else ""),
    )


TEXTURE_COORDINATES = tuple(
    _coordinate_case(offset, mode, address)
    for offset in ("1e6", "1e-30", "3e38")
    for mode, address in ADDRESS_MODES
)
NONFINITE_TEXCOORDS = tuple(
    texture_nonfinite(
        name,
        "one vertex's u",
        value,
        tex.nonfinite_coordinate,
        "D3D9 leaves a NaN or Inf coordinate undefined; it poisons the triangles sharing the vertex "
        "(0 x NaN is NaN in the interpolation), which both backends sample as u = 0 (WRAP, LINEAR)",
    )
    for name, value in (("texcoord_nan", NAN), ("texcoord_inf", INF), ("texcoord_-inf", -INF))
)
LOD = (
    texture_case(
        "lod_bias_-1e30",
        "MIPMAPLODBIAS",
        -1e30,
        tex.lod_bias,
        d3d9=tex.uniform(tex.level_rgb(0)),
        d3d9_rule="a bias of -1e30 magnifies: level 0 through MAGFILTER",
    ),
    texture_case(
        "lod_bias_1e30",
        "MIPMAPLODBIAS",
        1e30,
        tex.lod_bias,
        d3d9=tex.uniform(tex.level_rgb(5)),
        d3d9_rule="a lambda beyond the chain samples its last level (the 1x1)",
    ),
    texture_case(
        "lod_bias_nan",
        "MIPMAPLODBIAS (NaN float bits)",
        NAN,
        tex.lod_bias,
        UNDEFINED,
        perturb=False,
        divergence="D3D9 leaves a NaN bias undefined: llvmpipe ignores it (lambda 0.415, 58% level 0 and "
        "42% level 1: (156, 99, 0)), the reference takes the NaN lambda as magnification (level 0, red)",
    ),
    texture_case(
        "derivatives_zero",
        "u = v (the same at every vertex)",
        0.3,
        tex.derivatives(tex.constant),
        d3d9=tex.uniform(tex.level_rgb(0)),
        d3d9_rule="zero derivatives magnify: level 0",
    ),
    texture_case(
        "derivatives_1e6_per_pixel",
        "u, v scale (0..x over 48 pixels)",
        48e6,
        tex.derivatives(tex.scaled),
        d3d9=tex.uniform(tex.level_rgb(5)),
        d3d9_rule="1e6 texture repeats a pixel minify beyond the chain: the last level (1x1)",
    ),
    texture_case(
        "texture_1x1",
        "u, v scale (0..x)",
        5.0,
        tex.one_texel,
        d3d9=tex.uniform(np.array([0x33, 0x66, 0xCC])),
        d3d9_rule="a 1x1 texture reads its one texel everywhere (bilinear, WRAP)",
    ),
    texture_case(
        "texture_16384x1",
        "texels across 48 pixels",
        48.0,
        tex.wide,
        d3d9=tex.wide_texels_in_order,
        d3d9_rule="MaxTextureWidth 16384: magnified POINT, one texel a pixel, shows texels 8000..8047 in "
        "order",
    ),
)
TEXTURE_MATRIX = (
    texture_nonfinite(
        "texture_matrix_nan",
        "D3DTS_TEXTURE0 (all NaN), COUNT2",
        NAN,
        tex.texture_matrix(tex.all_entries, D3DTTFF_COUNT2),
        "D3D9 leaves NaN coordinates undefined: llvmpipe reads them as +Inf (under CLAMP the last texel, "
        "(7, 7)), and the reference does the same",
        tolerance=UNDEFINED,
    ),
    texture_nonfinite(
        "texture_matrix_inf",
        "D3DTS_TEXTURE0 _11, COUNT2",
        INF,
        tex.texture_matrix(tex.scale_u, D3DTTFF_COUNT2),
        "u = Inf x u0: +Inf clamps to 1.0 (r 240) under CLAMP",
        d3d9=tex.left_channel(0, 240, 0.9, "(CLAMP of u = +Inf)"),
        d3d9_rule=CLAMP_RULE,
    ),
    texture_case(
        "texture_matrix_1e30",
        "D3DTS_TEXTURE0 _11, COUNT2",
        1e30,
        tex.texture_halves(tex.texture_matrix(tex.scale_u, D3DTTFF_COUNT2)),
        CLAMP_EDGE,
        d3d9=tex.left_channel(0, 240, 0.9, "(CLAMP of u = 1e30 u0)"),
        d3d9_rule=CLAMP_RULE,
    ),
    texture_nonfinite(
        "projected_zero_divisor",
        "q (COUNT3 with PROJECTED), 0 everywhere",
        0.0,
        tex.texture_matrix(tex.zero_divisor, D3DTTFF_COUNT3 | D3DTTFF_PROJECTED),
        "u / 0 and v / 0 are +Inf (0 / 0 NaN on the edges): CLAMP reads texel (7, 7)",
        d3d9=tex.left_channel(1, 240, 0.9, "(CLAMP of v = +Inf)"),
        d3d9_rule=CLAMP_RULE,
    ),
    texture_nonfinite(
        "bumpenvmat_nan",
        "BUMPENVMAT00 = 11",
        NAN,
        tex.bump_nan,
        "D3D9 leaves a NaN bump matrix undefined: the perturbed coordinates are NaN, which both backends "
        "sample as u = v = 0 (texel (0, 0))",
    ),
)
TEXTURES = (*TEXTURE_COORDINATES, *NONFINITE_TEXCOORDS, *LOD, *TEXTURE_MATRIX)

CATALOGUE: tuple[Case, ...] = (
    *SPECULAR,
    *ATTENUATION,
    *SPOT,
    *NORMALS,
    *COLOURS_AND_GRAZING,
    *COORDINATES,
    *CLIPPING,
    *FOG,
    *NONFINITE,
    *TEXTURES,
)


def catalogue() -> list[Case]:
    """Every case, in report order."""
    return list(CATALOGUE)


def golden_cases() -> dict[str, list[Case]]:
    """The catalogue's golden scenes: the cases whose result real D3D9 defines, and the NaN/Inf ones."""
    return {
        "stability_defined": [c for c in CATALOGUE if c.d3d9 is not None and c.golden],
        "stability_nonfinite": [c for c in CATALOGUE if c.nonfinite_inputs and c.golden],
    }
