"""The shader key: a frozen, canonical summary of only what changes the generated code."""

from __future__ import annotations

import dataclasses
from collections.abc import Iterable
from dataclasses import dataclass
from enum import IntEnum, IntFlag

import numpy as np

from ..constants import (
    D3DCMP_ALWAYS,
    D3DFOG_EXP,
    D3DFOG_EXP2,
    D3DFOG_LINEAR,
    D3DFOG_NONE,
    D3DLIGHT_DIRECTIONAL,
    D3DLIGHT_POINT,
    D3DLIGHT_SPOT,
    D3DMCS_COLOR1,
    D3DMCS_COLOR2,
    D3DMCS_MATERIAL,
    D3DRS_ALPHAFUNC,
    D3DRS_ALPHATESTENABLE,
    D3DRS_AMBIENTMATERIALSOURCE,
    D3DRS_CLIPPING,
    D3DRS_CLIPPLANEENABLE,
    D3DRS_COLORVERTEX,
    D3DRS_DIFFUSEMATERIALSOURCE,
    D3DRS_EMISSIVEMATERIALSOURCE,
    D3DRS_FOGENABLE,
    D3DRS_FOGTABLEMODE,
    D3DRS_FOGVERTEXMODE,
    D3DRS_INDEXEDVERTEXBLENDENABLE,
    D3DRS_LIGHTING,
    D3DRS_LOCALVIEWER,
    D3DRS_NORMALIZENORMALS,
    D3DRS_POINTSCALEENABLE,
    D3DRS_POINTSPRITEENABLE,
    D3DRS_RANGEFOGENABLE,
    D3DRS_SHADEMODE,
    D3DRS_SPECULARENABLE,
    D3DRS_SPECULARMATERIALSOURCE,
    D3DRS_VERTEXBLEND,
    D3DSHADE_FLAT,
    D3DTA_SPECULAR,
    D3DTS_PROJECTION,
    D3DVBF_0WEIGHTS,
    D3DVBF_1WEIGHTS,
    D3DVBF_2WEIGHTS,
    D3DVBF_3WEIGHTS,
    D3DVBF_TWEENING,
)
from ..fvf import LASTBETA_D3DCOLOR, LASTBETA_UBYTE4, PositionKind, VertexLayout
from ..state import MAX_USER_CLIP_PLANES, DeviceState
from .stages import StageKey, TexCoordSource, reads_argument, stage_keys

LIGHT_GROUPS: tuple[tuple[str, int], ...] = (
    ("directional", D3DLIGHT_DIRECTIONAL),
    ("point", D3DLIGHT_POINT),
    ("spot", D3DLIGHT_SPOT),
)
"""The one order of the light groups, by D3DLIGHTTYPE: the key counts them, the constants list them and
the shaders loop over them in this order (the order of enabling within a group is kept)."""


class Source(IntEnum):
    """Where a material colour comes from: D3DMATERIALCOLORSOURCE without its D3DMCS_ prefix."""

    MATERIAL = D3DMCS_MATERIAL
    COLOR1 = D3DMCS_COLOR1
    COLOR2 = D3DMCS_COLOR2


class Fog(IntEnum):
    """D3DFOGMODE without its D3DFOG_ prefix (short names for the key's description)."""

    NONE = D3DFOG_NONE
    EXP = D3DFOG_EXP
    EXP2 = D3DFOG_EXP2
    LINEAR = D3DFOG_LINEAR


class FogSource(IntEnum):
    """Which quantity the fog factor is computed from."""

    NONE = 0
    SPECULAR_ALPHA = 1  # fog enabled with both fog modes NONE, or vertex fog on pretransformed vertices
    VERTEX_DEPTH = 2  # |z| in view space, per vertex
    VERTEX_RANGE = 3  # |V| in view space, per vertex
    TABLE_Z = 4  # per pixel, z/w
    TABLE_W = 5  # per pixel, w


class BlendIndices(IntEnum):
    """Where indexed vertex blending reads a vertex's matrix indices (D3DRS_INDEXEDVERTEXBLENDENABLE)."""

    NONE = 0  # not indexed: weight i goes with D3DTS_WORLDMATRIX(i)
    UBYTE4 = 1  # D3DFVF_LASTBETA_UBYTE4: the last beta's bytes 0..3
    D3DCOLOR = 2  # D3DFVF_LASTBETA_D3DCOLOR: the last beta read as a colour, bytes 2, 1, 0, 3


class LightingTerm(IntFlag):
    """The terms of the lighting equation that are rendered (``device.emu.lighting_terms``)."""

    AMBIENT = 1
    DIFFUSE = 2
    SPECULAR = 4
    EMISSIVE = 8


ALL_TERMS = LightingTerm.AMBIENT | LightingTerm.DIFFUSE | LightingTerm.SPECULAR | LightingTerm.EMISSIVE
TERM_NAMES: dict[str, LightingTerm] = {term.name.lower(): term for term in LightingTerm}  # type: ignore[union-attr]


def lighting_terms(terms: LightingTerm | Iterable[str]) -> LightingTerm:
    """A LightingTerm from itself or from names ("ambient", "diffuse", "specular", "emissive")."""
    if isinstance(terms, LightingTerm):
        return terms
    if isinstance(terms, str):
        raise ValueError(f"lighting terms are a set of names, not the string {terms!r}")
    result = LightingTerm(0)
    for name in terms:
        term = TERM_NAMES.get(name) if isinstance(name, str) else None
        if term is None:
            raise ValueError(f"unknown lighting term {name!r}: the terms are {', '.join(TERM_NAMES)}")
        result |= term
    return result


def term_names(terms: LightingTerm) -> set[str]:
    return {name for name, term in TERM_NAMES.items() if term in terms}


@dataclass(frozen=True, slots=True)
class ShaderKey:
    """Everything that changes the generated GLSL, and nothing else."""

    transformed: bool = False
    lighting: bool = False
    has_normal: bool = False
    has_diffuse: bool = False
    has_specular: bool = False
    directional_lights: int = 0
    point_lights: int = 0
    spot_lights: int = 0
    specular: bool = False
    local_viewer: bool = False
    normalize_normals: bool = False
    diffuse_source: Source = Source.MATERIAL
    ambient_source: Source = Source.MATERIAL
    specular_source: Source = Source.MATERIAL
    emissive_source: Source = Source.MATERIAL
    fog_source: FogSource = FogSource.NONE
    fog_mode: Fog = Fog.NONE
    flat: bool = False
    alpha_test: bool = False
    lighting_terms: LightingTerm = ALL_TERMS
    per_pixel: bool = False
    stages: tuple[StageKey, ...] = ()  # the active texture stages; () passes the diffuse colour on
    clip_planes: int = 0  # the mask of user clip planes that clip (D3DRS_CLIPPLANEENABLE)
    # point lists: a size per vertex (D3DFVF_PSIZE), scaled by distance, sprite texture coordinates
    point_size_input: bool = False
    point_scale: bool = False
    point_sprite: bool = False
    # vertex blending: the world matrices blended (0: the world matrix alone), the weights read from
    # the vertex, and where the indices of indexed blending come from (BlendIndices)
    blend_matrices: int = 0
    blend_weights: int = 0
    blend_indices: int = 0
    # D3DVBF_TWEENING: the position (and the normal) blended with the declaration's second one
    tweening: bool = False
    tween_normals: bool = False

    def __post_init__(self) -> None:
        object.__setattr__(self, "lighting_terms", lighting_terms(self.lighting_terms))

    @property
    def clip_plane_count(self) -> int:
        return bin(self.clip_planes).count("1")

    @property
    def blend_matrix_count(self) -> int:
        """The world*view matrices the vertex stage reads: all 256 when indexed."""
        return 256 if self.blend_indices else self.blend_matrices

    @property
    def writes_point_size(self) -> bool:
        """Whether the vertex stage computes each point's size (else the raster state's size is drawn)."""
        return self.point_size_input or self.point_scale

    @property
    def has_point_fields(self) -> bool:
        return self.point_size_input or self.point_scale or self.point_sprite

    def without_points(self) -> ShaderKey:
        """The key of a draw of lines or triangles: the point fields act on point lists only."""
        return dataclasses.replace(self, point_size_input=False, point_scale=False, point_sprite=False)

    @property
    def light_count(self) -> int:
        return self.directional_lights + self.point_lights + self.spot_lights

    def lights_in(self, group: str) -> int:
        """How many lights of ``group`` (a name of LIGHT_GROUPS) are enabled."""
        return int(getattr(self, f"{group}_lights"))

    def light_groups(self) -> list[tuple[str, int]]:
        """(group, light count) of the groups with lights, in LIGHT_GROUPS order."""
        return [(group, self.lights_in(group)) for group, _ in LIGHT_GROUPS if self.lights_in(group)]

    def describe(self) -> str:
        """The fields that differ from the default key, for the GLSL header comment."""
        default = ShaderKey()
        parts = []
        for name in self.__slots__:
            value = getattr(self, name)
            if value != getattr(default, name):
                if name == "stages":
                    value = "[" + " ".join(stage.describe() for stage in value) + "]"
                elif isinstance(value, IntEnum):
                    value = value.name
                elif isinstance(value, LightingTerm):
                    value = "{" + ",".join(sorted(term_names(value))) + "}"
                parts.append(f"{name}={value}")
        return "ShaderKey(" + ", ".join(parts) + ")"


def is_affine_projection(projection: np.ndarray) -> bool:
    """An orthographic-style projection (fourth column 0, 0, 0, 1): table fog then uses z, not w."""
    return bool(
        projection[0, 3] == 0 and projection[1, 3] == 0 and projection[2, 3] == 0 and projection[3, 3] == 1
    )


def _source(value: int, layout: VertexLayout) -> Source:
    # D3D9: a source naming a vertex colour the FVF lacks falls back to the material (D3D9 "Diffuse
    # Lighting" page; the oracle's colour_source_fallback scene).
    if value == Source.COLOR1 and layout.has_diffuse:
        return Source.COLOR1
    if value == Source.COLOR2 and layout.has_specular:
        return Source.COLOR2
    return Source.MATERIAL


_FOG_MODES = (Fog.EXP, Fog.EXP2, Fog.LINEAR)
_NORMAL_TEXGEN = {
    TexCoordSource.CAMERASPACENORMAL,
    TexCoordSource.CAMERASPACEREFLECTIONVECTOR,
    TexCoordSource.SPHEREMAP,
}
_EYE_TEXGEN = {TexCoordSource.CAMERASPACEREFLECTIONVECTOR, TexCoordSource.SPHEREMAP}
_MATERIAL_SOURCE_STATES = (
    D3DRS_DIFFUSEMATERIALSOURCE,
    D3DRS_AMBIENTMATERIALSOURCE,
    D3DRS_SPECULARMATERIALSOURCE,
    D3DRS_EMISSIVEMATERIALSOURCE,
)


def _fog(state: DeviceState, transformed: bool) -> tuple[FogSource, Fog]:
    """Where the fog factor comes from, and its equation."""
    rs = state.render_states
    if not rs[D3DRS_FOGENABLE]:
        return FogSource.NONE, Fog.NONE
    table, vertex = rs[D3DRS_FOGTABLEMODE], rs[D3DRS_FOGVERTEXMODE]
    if table in _FOG_MODES:
        # D3D9: the projection's fourth column decides, for pretransformed vertices too: an affine one
        # takes z, a perspective one w (D3D9 "Pixel Fog" page: the current projection is used "even if
        # it does not use the Direct3D transformation pipeline"). Windows fogs XYZRHW vertices under an
        # identity projection from z whatever their rhw (visual.c test_table_fog_zw,
        # test_negative_fixedfunction_fog's XYZRHW cases).
        affine = is_affine_projection(state.transform(D3DTS_PROJECTION))
        return (FogSource.TABLE_Z if affine else FogSource.TABLE_W), Fog(table)
    if vertex in _FOG_MODES and not transformed:
        return (FogSource.VERTEX_RANGE if rs[D3DRS_RANGEFOGENABLE] else FogSource.VERTEX_DEPTH), Fog(vertex)
    return FogSource.SPECULAR_ALPHA, Fog.NONE


def _light_counts(state: DeviceState) -> dict[str, int]:
    """The enabled lights of each group of LIGHT_GROUPS."""
    group_of_type = {light_type: group for group, light_type in LIGHT_GROUPS}
    counts = {group: 0 for group, _ in LIGHT_GROUPS}
    for _, light in state.active_lights():
        counts[group_of_type[light.Type]] += 1
    return counts


def _material_sources(state: DeviceState, layout: VertexLayout) -> list[Source]:
    """The diffuse, ambient, specular and emissive colour sources."""
    rs = state.render_states
    if not rs[D3DRS_COLORVERTEX]:
        return [Source.MATERIAL] * 4
    return [_source(rs[render_state], layout) for render_state in _MATERIAL_SOURCE_STATES]


def shader_key(
    state: DeviceState,
    layout: VertexLayout,
    terms: LightingTerm = ALL_TERMS,
    per_pixel: bool = False,
) -> ShaderKey:
    """The canonical key of the state a draw with ``layout`` would see."""
    rs = state.render_states
    transformed = layout.position_kind is PositionKind.XYZRHW
    lighting = bool(rs[D3DRS_LIGHTING]) and not transformed
    specular = bool(rs[D3DRS_SPECULARENABLE])
    flat = rs[D3DRS_SHADEMODE] == D3DSHADE_FLAT
    alpha_test = bool(rs[D3DRS_ALPHATESTENABLE]) and rs[D3DRS_ALPHAFUNC] != D3DCMP_ALWAYS
    fog_source, fog_mode = _fog(state, transformed)
    stages = stage_keys(state, layout, transformed)
    generated = {stage.texcoord.source for stage in stages if stage.texcoord is not None}
    # Generated coordinates read the view-space normal (and the eye direction) whether or not lighting is on.
    texgen_normal = bool(generated & _NORMAL_TEXGEN) and layout.has_normal
    texgen_eye = bool(generated & _EYE_TEXGEN)
    vertex_fields = _vertex_op_fields(state, layout, transformed)
    if not lighting:
        if not texgen_normal:
            vertex_fields.pop("tween_normals", None)
        uses_specular_colour = (
            specular or fog_source is FogSource.SPECULAR_ALPHA or reads_argument(stages, D3DTA_SPECULAR)
        )
        return ShaderKey(
            transformed=transformed,
            has_normal=texgen_normal,
            local_viewer=bool(rs[D3DRS_LOCALVIEWER]) and texgen_eye,
            normalize_normals=bool(rs[D3DRS_NORMALIZENORMALS]) and texgen_normal,
            has_diffuse=layout.has_diffuse,
            has_specular=layout.has_specular and uses_specular_colour,
            specular=specular,
            fog_source=fog_source,
            fog_mode=fog_mode,
            flat=flat,
            alpha_test=alpha_test,
            stages=stages,
            **vertex_fields,
        )

    counts = _light_counts(state)
    sources = _material_sources(state, layout)
    has_lights = sum(counts.values()) > 0
    has_normal = layout.has_normal and (has_lights or texgen_normal)
    lit_specular = specular and layout.has_normal and has_lights
    if not has_normal:
        vertex_fields.pop("tween_normals", None)
    if not lit_specular:
        sources[2] = Source.MATERIAL
    # The vertex specular alpha is the fog factor when both fog modes are NONE, lit or not.
    fog_specular = fog_source is FogSource.SPECULAR_ALPHA and layout.has_specular
    return ShaderKey(
        lighting=True,
        has_normal=has_normal,
        has_diffuse=Source.COLOR1 in sources,
        has_specular=Source.COLOR2 in sources or fog_specular,
        directional_lights=counts["directional"],
        point_lights=counts["point"],
        spot_lights=counts["spot"],
        specular=specular,
        local_viewer=bool(rs[D3DRS_LOCALVIEWER]) and (lit_specular or texgen_eye),
        # Beyond D3D9, per-pixel lighting is Phong shading: the interpolated normal is normalised at every
        # pixel whatever D3DRS_NORMALIZENORMALS says (the lecture's Phong model).
        normalize_normals=bool(rs[D3DRS_NORMALIZENORMALS] or (per_pixel and has_lights)) and has_normal,
        diffuse_source=sources[0],
        ambient_source=sources[1],
        specular_source=sources[2],
        emissive_source=sources[3],
        fog_source=fog_source,
        fog_mode=fog_mode,
        flat=flat,
        alpha_test=alpha_test,
        lighting_terms=terms,
        per_pixel=per_pixel and has_lights,
        stages=stages,
        **vertex_fields,
    )


_BLEND_WEIGHTS = {D3DVBF_0WEIGHTS: 0, D3DVBF_1WEIGHTS: 1, D3DVBF_2WEIGHTS: 2, D3DVBF_3WEIGHTS: 3}


def _tween_fields(layout: VertexLayout) -> dict[str, bool]:
    """tweening and tween_normals of the key, under D3DVBF_TWEENING."""
    # D3D9: POSITION = POSITION1 (1 - TWEENFACTOR) + POSITION2 TWEENFACTOR, the same for normals, before
    # lighting and clipping; the vertex type "uses a second normal or a second position", declared as
    # POSITION and NORMAL usage index 1 ("Vertex Tweening" and "Using Vertex Tweening" pages). The pages
    # do not say what a vertex without the second one draws: here the first one, as under DISABLE (Wine
    # never tweens, so the oracle cannot tell).
    fields = {}
    if layout.element("position2") is not None:
        fields["tweening"] = True
    if layout.has_normal and layout.element("normal2") is not None:
        fields["tween_normals"] = True
    return fields


def _blend_fields(state: DeviceState, layout: VertexLayout, transformed: bool) -> dict[str, int | bool]:
    """blend_matrices, blend_weights and blend_indices of the key (tweening and tween_normals under
    D3DVBF_TWEENING)."""
    rs = state.render_states
    if transformed:
        return {}
    if rs[D3DRS_VERTEXBLEND] == D3DVBF_TWEENING:
        return dict(_tween_fields(layout))
    weights = _BLEND_WEIGHTS.get(rs[D3DRS_VERTEXBLEND])
    if weights is None:
        return {}  # D3DVBF_DISABLE
    last_beta = layout.fvf & (LASTBETA_UBYTE4 | LASTBETA_D3DCOLOR)
    betas = layout.blend_weights
    indexed = bool(rs[D3DRS_INDEXEDVERTEXBLENDENABLE]) and bool(last_beta) and betas > 0
    available = betas - 1 if last_beta and betas else betas
    # D3D9: VERTEXBLEND nWEIGHTS blends n + 1 matrices with the vertex's first n weights, the last
    # matrix taking 1 - their sum (D3DVERTEXBLENDFLAGS page; oracle probe: 2WEIGHTS with XYZB3 reads
    # two weights). A vertex with fewer weights than that blends the ones it has.
    used = min(weights, available)
    if not indexed:
        if used == 0:
            return {}  # one matrix of weight 1: the world matrix, as without blending
        return {"blend_matrices": used + 1, "blend_weights": used}
    indices = BlendIndices.D3DCOLOR if last_beta == LASTBETA_D3DCOLOR else BlendIndices.UBYTE4
    return {"blend_matrices": used + 1, "blend_weights": used, "blend_indices": int(indices)}


def _vertex_op_fields(state: DeviceState, layout: VertexLayout, transformed: bool) -> dict[str, object]:
    """The key's fields of user clip planes, points and vertex blending."""
    rs = state.render_states
    fields: dict[str, object] = {}
    # D3D9: user clip planes clip only vertices the device transforms, and only while D3DRS_CLIPPING is TRUE
    # (oracle scene clip_planes: XYZRHW quads and CLIPPING FALSE draw whole)
    if rs[D3DRS_CLIPPING] and not transformed:
        fields["clip_planes"] = rs[D3DRS_CLIPPLANEENABLE] & ((1 << MAX_USER_CLIP_PLANES) - 1)
    if layout.psize >= 0:
        fields["point_size_input"] = True
    # D3D9: pretransformed points are never scaled: their size is in pixels ("Point Sprites" page)
    if rs[D3DRS_POINTSCALEENABLE] and not transformed:
        fields["point_scale"] = True
    if rs[D3DRS_POINTSPRITEENABLE]:
        fields["point_sprite"] = True
    fields.update(_blend_fields(state, layout, transformed))
    return fields
