"""The shader key: a frozen, canonical summary of only what changes the generated code."""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from enum import IntEnum, IntFlag

import numpy as np

from ..constants import D3DLIGHT_DIRECTIONAL, D3DLIGHT_POINT, D3DLIGHT_SPOT
from ..fvf import PositionKind, VertexLayout
from ..state import DeviceState

RS_SHADEMODE, RS_ALPHATESTENABLE, RS_ALPHAFUNC = 9, 15, 25
RS_FOGENABLE, RS_SPECULARENABLE, RS_FOGTABLEMODE, RS_RANGEFOGENABLE = 28, 29, 35, 48
RS_LIGHTING, RS_FOGVERTEXMODE, RS_COLORVERTEX, RS_LOCALVIEWER, RS_NORMALIZENORMALS = 137, 140, 141, 142, 143
RS_DIFFUSEMATERIALSOURCE, RS_SPECULARMATERIALSOURCE = 145, 146
RS_AMBIENTMATERIALSOURCE, RS_EMISSIVEMATERIALSOURCE = 147, 148
LIGHT_POINT, LIGHT_SPOT, LIGHT_DIRECTIONAL = 1, 2, 3
SHADE_FLAT = 1
CMP_ALWAYS = 8


LIGHT_GROUPS: tuple[tuple[str, int], ...] = (
    ("directional", D3DLIGHT_DIRECTIONAL),
    ("point", D3DLIGHT_POINT),
    ("spot", D3DLIGHT_SPOT),
)
"""The one order of the light groups, by D3DLIGHTTYPE: the key counts them, the constants list them and
the shaders loop over them in this order (the order of enabling within a group is kept)."""


class Source(IntEnum):
    """Where a material colour comes from (D3DMATERIALCOLORSOURCE)."""

    MATERIAL = 0
    COLOR1 = 1
    COLOR2 = 2


class Fog(IntEnum):
    """D3DFOGMODE."""

    NONE = 0
    EXP = 1
    EXP2 = 2
    LINEAR = 3


class FogSource(IntEnum):
    """Which quantity the fog factor is computed from."""

    NONE = 0
    SPECULAR_ALPHA = 1  # fog enabled with both fog modes NONE, or vertex fog on pretransformed vertices
    VERTEX_DEPTH = 2  # |z| in view space, per vertex
    VERTEX_RANGE = 3  # |V| in view space, per vertex
    TABLE_Z = 4  # per pixel, z/w
    TABLE_W = 5  # per pixel, w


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

    def __post_init__(self) -> None:
        object.__setattr__(self, "lighting_terms", lighting_terms(self.lighting_terms))

    @property
    def light_count(self) -> int:
        return self.directional_lights + self.point_lights + self.spot_lights

    def describe(self) -> str:
        """The fields that differ from the default key, for the GLSL header comment."""
        default = ShaderKey()
        parts = []
        for name in self.__slots__:
            value = getattr(self, name)
            if value != getattr(default, name):
                if isinstance(value, IntEnum):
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


def shader_key(
    state: DeviceState,
    layout: VertexLayout,
    terms: LightingTerm = ALL_TERMS,
    per_pixel: bool = False,
) -> ShaderKey:
    """The canonical key of the state a draw with ``layout`` would see."""
    rs = state.render_states
    transformed = layout.position_kind is PositionKind.XYZRHW
    lighting = bool(rs[RS_LIGHTING]) and not transformed
    specular = bool(rs[RS_SPECULARENABLE])
    flat = rs[RS_SHADEMODE] == SHADE_FLAT
    alpha_test = bool(rs[RS_ALPHATESTENABLE]) and rs[RS_ALPHAFUNC] != CMP_ALWAYS

    fog_source, fog_mode = FogSource.NONE, Fog.NONE
    if rs[RS_FOGENABLE]:
        table = rs[RS_FOGTABLEMODE]
        vertex = rs[RS_FOGVERTEXMODE]
        if table in (Fog.EXP, Fog.EXP2, Fog.LINEAR):
            fog_mode = Fog(table)
            # D3D9: pretransformed vertices and perspective projections take w; an affine projection z
            # (D3D9 "Pixel Fog" page, "Eye-relative vs. Z-based depth").
            affine = is_affine_projection(state.transform(3))
            fog_source = FogSource.TABLE_Z if affine and not transformed else FogSource.TABLE_W
        elif vertex in (Fog.EXP, Fog.EXP2, Fog.LINEAR) and not transformed:
            fog_mode = Fog(vertex)
            fog_source = FogSource.VERTEX_RANGE if rs[RS_RANGEFOGENABLE] else FogSource.VERTEX_DEPTH
        else:
            fog_source = FogSource.SPECULAR_ALPHA

    if not lighting:
        uses_specular_colour = specular or fog_source is FogSource.SPECULAR_ALPHA
        return ShaderKey(
            transformed=transformed,
            has_diffuse=layout.has_diffuse,
            has_specular=layout.has_specular and uses_specular_colour,
            specular=specular,
            fog_source=fog_source,
            fog_mode=fog_mode,
            flat=flat,
            alpha_test=alpha_test,
        )

    counts = {LIGHT_DIRECTIONAL: 0, LIGHT_POINT: 0, LIGHT_SPOT: 0}
    for _, light in state.active_lights():
        counts[light.Type] += 1
    sources = [Source.MATERIAL] * 4
    if rs[RS_COLORVERTEX]:
        sources = [
            _source(rs[RS_DIFFUSEMATERIALSOURCE], layout),
            _source(rs[RS_AMBIENTMATERIALSOURCE], layout),
            _source(rs[RS_SPECULARMATERIALSOURCE], layout),
            _source(rs[RS_EMISSIVEMATERIALSOURCE], layout),
        ]
    has_lights = sum(counts.values()) > 0
    has_normal = layout.has_normal and has_lights
    lit_specular = specular and has_normal
    if not lit_specular:
        sources[2] = Source.MATERIAL
    # The vertex specular alpha is the fog factor when both fog modes are NONE, lit or not.
    fog_specular = fog_source is FogSource.SPECULAR_ALPHA and layout.has_specular
    return ShaderKey(
        lighting=True,
        has_normal=has_normal,
        has_diffuse=Source.COLOR1 in sources,
        has_specular=Source.COLOR2 in sources or fog_specular,
        directional_lights=counts[LIGHT_DIRECTIONAL],
        point_lights=counts[LIGHT_POINT],
        spot_lights=counts[LIGHT_SPOT],
        specular=specular,
        local_viewer=bool(rs[RS_LOCALVIEWER]) and lit_specular,
        normalize_normals=bool(rs[RS_NORMALIZENORMALS]) and has_normal,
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
    )
