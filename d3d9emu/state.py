"""Device state: the one table of render states with their D3D9 defaults, and the state a draw reads.

The table is the single place that knows each render state's default, how its DWORD is decoded and
whether the emulator renders it. ``docs/render_states.md`` is generated from it.
"""

from __future__ import annotations

import copy
import struct
from dataclasses import dataclass, field
from enum import Enum, IntFlag
from typing import Any

import numpy as np

from .constants import (
    D3DLIGHT_DIRECTIONAL,
    D3DLIGHT_POINT,
    D3DLIGHT_SPOT,
    D3DTS_PROJECTION,
    D3DTS_VIEW,
    D3DTS_WORLD,
    F2DW,
)
from .structs import D3DLIGHT9, D3DMATERIAL9, D3DVIEWPORT9


class Kind(Enum):
    """How a render state's DWORD is decoded."""

    BOOL = "bool"
    ENUM = "enum"
    DWORD = "dword"
    FLOAT = "float"
    COLOR = "color"


class Feeds(IntFlag):
    """What a piece of device state feeds: the prepared things a draw recomputes when it changes.

    KEY: the shader key (the code); RASTER: the raster state; the others: the constants part of
    that name (d3d9emu.ffp.constants.ConstantsCache).
    """

    NOTHING = 0
    KEY = 1
    RASTER = 2
    TRANSFORMS = 4
    VIEWPORT = 8
    MATERIAL = 16
    RENDER_STATE_CONSTANTS = 32
    LIGHTS = 64
    SAMPLERS = 128  # the sampler state a backend turns into sampler objects
    TEXTURE_CONSTANTS = 256  # TFACTOR, D3DTSS_CONSTANT, the bump-mapping matrices, texture transforms


K, R, C = Feeds.KEY, Feeds.RASTER, Feeds.RENDER_STATE_CONSTANTS
NONE = Feeds.NOTHING


@dataclass(frozen=True)
class RenderStateInfo:
    number: int
    name: str
    default: int
    kind: Kind
    feeds: Feeds

    @property
    def emulated(self) -> bool:
        """Whether rendering reads the state (a state that feeds nothing is stored only)."""
        return self.feeds != Feeds.NOTHING


_f = F2DW  # a float render state's default as its DWORD bits


# (name, number, default DWORD, kind, what it feeds: K key, R raster state, C render-state constants;
# NONE: stored only, not emulated yet). Defaults are those of the D3DRENDERSTATETYPE reference
# page; D3DRS_ZENABLE's default depends on EnableAutoDepthStencil and is fixed up at CreateDevice.
_TABLE: tuple[tuple[str, int, int, Kind, Feeds], ...] = (
    ("D3DRS_ZENABLE", 7, 1, Kind.ENUM, R),
    ("D3DRS_FILLMODE", 8, 3, Kind.ENUM, R),
    ("D3DRS_SHADEMODE", 9, 2, Kind.ENUM, K),
    ("D3DRS_ZWRITEENABLE", 14, 1, Kind.BOOL, R),
    ("D3DRS_ALPHATESTENABLE", 15, 0, Kind.BOOL, K),
    ("D3DRS_LASTPIXEL", 16, 1, Kind.BOOL, R),
    ("D3DRS_SRCBLEND", 19, 2, Kind.ENUM, R),
    ("D3DRS_DESTBLEND", 20, 1, Kind.ENUM, R),
    ("D3DRS_CULLMODE", 22, 3, Kind.ENUM, R),
    ("D3DRS_ZFUNC", 23, 4, Kind.ENUM, R),
    ("D3DRS_ALPHAREF", 24, 0, Kind.DWORD, C),
    ("D3DRS_ALPHAFUNC", 25, 8, Kind.ENUM, K | C),
    ("D3DRS_DITHERENABLE", 26, 0, Kind.BOOL, R),
    ("D3DRS_ALPHABLENDENABLE", 27, 0, Kind.BOOL, R),
    ("D3DRS_FOGENABLE", 28, 0, Kind.BOOL, K),
    ("D3DRS_SPECULARENABLE", 29, 0, Kind.BOOL, K),
    ("D3DRS_FOGCOLOR", 34, 0, Kind.COLOR, C),
    ("D3DRS_FOGTABLEMODE", 35, 0, Kind.ENUM, K),
    ("D3DRS_FOGSTART", 36, _f(0.0), Kind.FLOAT, C),
    ("D3DRS_FOGEND", 37, _f(1.0), Kind.FLOAT, C),
    ("D3DRS_FOGDENSITY", 38, _f(1.0), Kind.FLOAT, C),
    ("D3DRS_RANGEFOGENABLE", 48, 0, Kind.BOOL, K),
    ("D3DRS_STENCILENABLE", 52, 0, Kind.BOOL, R),
    ("D3DRS_STENCILFAIL", 53, 1, Kind.ENUM, R),
    ("D3DRS_STENCILZFAIL", 54, 1, Kind.ENUM, R),
    ("D3DRS_STENCILPASS", 55, 1, Kind.ENUM, R),
    ("D3DRS_STENCILFUNC", 56, 8, Kind.ENUM, R),
    ("D3DRS_STENCILREF", 57, 0, Kind.DWORD, R),
    ("D3DRS_STENCILMASK", 58, 0xFFFFFFFF, Kind.DWORD, R),
    ("D3DRS_STENCILWRITEMASK", 59, 0xFFFFFFFF, Kind.DWORD, R),
    ("D3DRS_TEXTUREFACTOR", 60, 0xFFFFFFFF, Kind.COLOR, Feeds.TEXTURE_CONSTANTS),
    *((f"D3DRS_WRAP{i}", 128 + i, 0, Kind.DWORD, K) for i in range(8)),
    ("D3DRS_CLIPPING", 136, 1, Kind.BOOL, K),
    ("D3DRS_LIGHTING", 137, 1, Kind.BOOL, K),
    ("D3DRS_AMBIENT", 139, 0, Kind.COLOR, C),
    ("D3DRS_FOGVERTEXMODE", 140, 0, Kind.ENUM, K),
    ("D3DRS_COLORVERTEX", 141, 1, Kind.BOOL, K),
    ("D3DRS_LOCALVIEWER", 142, 1, Kind.BOOL, K),
    ("D3DRS_NORMALIZENORMALS", 143, 0, Kind.BOOL, K),
    ("D3DRS_DIFFUSEMATERIALSOURCE", 145, 1, Kind.ENUM, K),
    ("D3DRS_SPECULARMATERIALSOURCE", 146, 2, Kind.ENUM, K),
    ("D3DRS_AMBIENTMATERIALSOURCE", 147, 0, Kind.ENUM, K),
    ("D3DRS_EMISSIVEMATERIALSOURCE", 148, 0, Kind.ENUM, K),
    ("D3DRS_VERTEXBLEND", 151, 0, Kind.ENUM, K),
    ("D3DRS_CLIPPLANEENABLE", 152, 0, Kind.DWORD, K),
    ("D3DRS_POINTSIZE", 154, _f(1.0), Kind.FLOAT, R | C),
    ("D3DRS_POINTSIZE_MIN", 155, _f(1.0), Kind.FLOAT, R | C),
    ("D3DRS_POINTSPRITEENABLE", 156, 0, Kind.BOOL, K),
    ("D3DRS_POINTSCALEENABLE", 157, 0, Kind.BOOL, K),
    ("D3DRS_POINTSCALE_A", 158, _f(1.0), Kind.FLOAT, C),
    ("D3DRS_POINTSCALE_B", 159, _f(0.0), Kind.FLOAT, C),
    ("D3DRS_POINTSCALE_C", 160, _f(0.0), Kind.FLOAT, C),
    ("D3DRS_MULTISAMPLEANTIALIAS", 161, 1, Kind.BOOL, NONE),
    ("D3DRS_MULTISAMPLEMASK", 162, 0xFFFFFFFF, Kind.DWORD, NONE),
    ("D3DRS_PATCHEDGESTYLE", 163, 0, Kind.ENUM, NONE),
    ("D3DRS_DEBUGMONITORTOKEN", 165, 0, Kind.ENUM, NONE),
    ("D3DRS_POINTSIZE_MAX", 166, _f(64.0), Kind.FLOAT, R | C),
    ("D3DRS_INDEXEDVERTEXBLENDENABLE", 167, 0, Kind.BOOL, K),
    ("D3DRS_COLORWRITEENABLE", 168, 0xF, Kind.DWORD, R),
    ("D3DRS_TWEENFACTOR", 170, _f(0.0), Kind.FLOAT, C),
    ("D3DRS_BLENDOP", 171, 1, Kind.ENUM, R),
    ("D3DRS_POSITIONDEGREE", 172, 3, Kind.ENUM, NONE),
    ("D3DRS_NORMALDEGREE", 173, 1, Kind.ENUM, NONE),
    ("D3DRS_SCISSORTESTENABLE", 174, 0, Kind.BOOL, R),
    ("D3DRS_SLOPESCALEDEPTHBIAS", 175, _f(0.0), Kind.FLOAT, R),
    ("D3DRS_ANTIALIASEDLINEENABLE", 176, 0, Kind.BOOL, NONE),
    ("D3DRS_MINTESSELLATIONLEVEL", 178, _f(1.0), Kind.FLOAT, NONE),
    ("D3DRS_MAXTESSELLATIONLEVEL", 179, _f(1.0), Kind.FLOAT, NONE),
    ("D3DRS_ADAPTIVETESS_X", 180, _f(0.0), Kind.FLOAT, NONE),
    ("D3DRS_ADAPTIVETESS_Y", 181, _f(0.0), Kind.FLOAT, NONE),
    ("D3DRS_ADAPTIVETESS_Z", 182, _f(1.0), Kind.FLOAT, NONE),
    ("D3DRS_ADAPTIVETESS_W", 183, _f(0.0), Kind.FLOAT, NONE),
    ("D3DRS_ENABLEADAPTIVETESSELLATION", 184, 0, Kind.BOOL, NONE),
    ("D3DRS_TWOSIDEDSTENCILMODE", 185, 0, Kind.BOOL, R),
    ("D3DRS_CCW_STENCILFAIL", 186, 1, Kind.ENUM, R),
    ("D3DRS_CCW_STENCILZFAIL", 187, 1, Kind.ENUM, R),
    ("D3DRS_CCW_STENCILPASS", 188, 1, Kind.ENUM, R),
    ("D3DRS_CCW_STENCILFUNC", 189, 8, Kind.ENUM, R),
    ("D3DRS_COLORWRITEENABLE1", 190, 0xF, Kind.DWORD, NONE),
    ("D3DRS_COLORWRITEENABLE2", 191, 0xF, Kind.DWORD, NONE),
    ("D3DRS_COLORWRITEENABLE3", 192, 0xF, Kind.DWORD, NONE),
    ("D3DRS_BLENDFACTOR", 193, 0xFFFFFFFF, Kind.COLOR, R),
    ("D3DRS_SRGBWRITEENABLE", 194, 0, Kind.BOOL, R),
    ("D3DRS_DEPTHBIAS", 195, _f(0.0), Kind.FLOAT, R),
    *((f"D3DRS_WRAP{i}", 198 + i - 8, 0, Kind.DWORD, K) for i in range(8, 16)),
    ("D3DRS_SEPARATEALPHABLENDENABLE", 206, 0, Kind.BOOL, R),
    ("D3DRS_SRCBLENDALPHA", 207, 2, Kind.ENUM, R),
    ("D3DRS_DESTBLENDALPHA", 208, 1, Kind.ENUM, R),
    ("D3DRS_BLENDOPALPHA", 209, 1, Kind.ENUM, R),
)

RENDER_STATES: dict[int, RenderStateInfo] = {
    number: RenderStateInfo(number, name, default, kind, feeds)
    for name, number, default, kind, feeds in _TABLE
}


def dword_to_float(value: int) -> float:
    """The float whose bits are ``value`` (the decoding of float render states such as D3DRS_FOGSTART)."""
    return float(struct.unpack("<f", struct.pack("<I", value & 0xFFFFFFFF))[0])


def decode_color(value: int) -> tuple[float, float, float, float]:
    """A D3DCOLOR 0xAARRGGBB as (r, g, b, a) floats in [0, 1]."""
    value &= 0xFFFFFFFF
    return (
        ((value >> 16) & 0xFF) / 255.0,
        ((value >> 8) & 0xFF) / 255.0,
        (value & 0xFF) / 255.0,
        ((value >> 24) & 0xFF) / 255.0,
    )


def default_light() -> D3DLIGHT9:
    """The light LightEnable installs on an index that SetLight never filled."""
    # D3D9: a white directional light along +z, diffuse alpha 0 (D3D9 LightEnable reference page; DXVK
    # and Wine install the same light; the oracle's default_light scene shows it lighting).
    light = D3DLIGHT9()
    light.Type = D3DLIGHT_DIRECTIONAL
    light.Diffuse.r = light.Diffuse.g = light.Diffuse.b = 1.0
    light.Direction.z = 1.0
    return light


MAX_ACTIVE_LIGHTS = 8
MAX_USER_CLIP_PLANES = 6  # D3DCAPS9.MaxUserClipPlanes of the emulated device
D3D9_LIGHT_TYPES = (D3DLIGHT_POINT, D3DLIGHT_SPOT, D3DLIGHT_DIRECTIONAL)
IDENTITY = np.eye(4, dtype=np.float64)
# What the device state other than render states feeds. World and view make the transforms; the view
# also moves the lights into view space; the projection decides z or w table fog (the key).
TRANSFORM_FEEDS: dict[int, Feeds] = {
    D3DTS_WORLD: Feeds.TRANSFORMS,
    D3DTS_VIEW: Feeds.TRANSFORMS | Feeds.LIGHTS,
    D3DTS_PROJECTION: Feeds.TRANSFORMS | Feeds.KEY,
    **{16 + stage: Feeds.TEXTURE_CONSTANTS for stage in range(8)},  # D3DTS_TEXTURE0..7
    # D3DTS_WORLDMATRIX(1..255): the matrices of vertex blending
    **{256 + index: Feeds.TRANSFORMS for index in range(1, 256)},
}
# SetClipPlane: the planes are moved into view space with the transforms
CLIP_PLANE_FEEDS = Feeds.TRANSFORMS
MATERIAL_FEEDS = Feeds.MATERIAL
LIGHT_FEEDS = Feeds.KEY | Feeds.LIGHTS
VIEWPORT_FEEDS = Feeds.VIEWPORT | Feeds.RASTER
SCISSOR_FEEDS = Feeds.RASTER
FVF_FEEDS = Feeds.KEY


@dataclass
class DeviceState:
    """Everything a draw reads. Plain data: the Device validates before it writes here."""

    width: int
    height: int
    render_states: dict[int, int] = field(
        default_factory=lambda: {n: i.default for n, i in RENDER_STATES.items()}
    )
    transforms: dict[int, np.ndarray] = field(default_factory=dict)
    material: D3DMATERIAL9 = field(default_factory=D3DMATERIAL9)
    lights: dict[int, D3DLIGHT9] = field(default_factory=dict)
    enabled_lights: list[int] = field(default_factory=list)
    # The eight light slots a vertex is lit by: light indices, or None where a slot is free.
    light_slots: list[int | None] = field(default_factory=lambda: [None] * MAX_ACTIVE_LIGHTS)
    viewport: D3DVIEWPORT9 = field(default_factory=D3DVIEWPORT9)
    # SetClipPlane's six planes (A, B, C, D) in world space, as float32 values
    clip_planes: list[tuple[float, float, float, float]] = field(
        default_factory=lambda: [(0.0, 0.0, 0.0, 0.0)] * MAX_USER_CLIP_PLANES
    )
    # SetScissorRect's RECT (left, top, right, bottom); the whole target until set
    scissor_rect: tuple[int, int, int, int] = (0, 0, 0, 0)
    fvf: int = 0
    texture_stage_states: list[dict[int, int]] = field(
        default_factory=lambda: [default_stage_states(stage) for stage in range(MAX_TEXTURE_STAGES)]
    )
    # per SAMPLER_SLOTS entry, in that order
    sampler_states: list[dict[int, int]] = field(
        default_factory=lambda: [default_sampler_states() for _ in SAMPLER_SLOTS]
    )
    # the texture bound to each sampler slot (SAMPLER_SLOTS order), or None
    textures: list[Any] = field(default_factory=lambda: [None] * len(SAMPLER_SLOTS))
    # ``version`` counts every change; ``versions`` counts, per Feeds member, the changes that feed it,
    # so a draw recomputes only what changed (the key, the raster state, each constants part).
    version: int = 0
    versions: dict[Feeds, int] = field(default_factory=lambda: dict.fromkeys(Feeds, 0))

    def __post_init__(self) -> None:
        self.viewport = D3DVIEWPORT9(X=0, Y=0, Width=self.width, Height=self.height, MinZ=0.0, MaxZ=1.0)
        self.scissor_rect = (0, 0, self.width, self.height)

    def changed(self, feeds: Feeds) -> None:
        """Counts a change of state that feeds ``feeds``."""
        self.version += 1
        for member in _MEMBERS[feeds]:
            self.versions[member] += 1

    def rs(self, number: int) -> int:
        return self.render_states[number]

    def rs_float(self, number: int) -> float:
        return dword_to_float(self.render_states[number])

    def tss(self, stage: int, number: int) -> int:
        return self.texture_stage_states[stage][number]

    def tss_float(self, stage: int, number: int) -> float:
        return dword_to_float(self.texture_stage_states[stage][number])

    def sampler(self, sampler: int) -> dict[int, int]:
        """The D3DSAMP_* values of sampler ``sampler`` (0..15, D3DDMAPSAMPLER, D3DVERTEXTEXTURESAMPLERn)."""
        return self.sampler_states[SAMPLER_SLOTS.index(sampler)]

    def texture(self, sampler: int) -> Any:
        return self.textures[SAMPLER_SLOTS.index(sampler)]

    def transform(self, number: int) -> np.ndarray:
        return self.transforms.get(number, IDENTITY)

    def enable_light(self, index: int, enable: bool) -> None:
        """LightEnable's bookkeeping; the light must exist."""
        # D3D9: at most 8 lights light a vertex. A LightEnable while all eight slots are taken succeeds
        # and the light stays unlit, even after another light frees a slot, until it is enabled again
        # (oracle scene many_lights; Wine's tests show Windows returning D3D_OK).
        if enable:
            if index not in self.enabled_lights:
                self.enabled_lights.append(index)
            if index not in self.light_slots and None in self.light_slots:
                self.light_slots[self.light_slots.index(None)] = index
        else:
            if index in self.enabled_lights:
                self.enabled_lights.remove(index)
            if index in self.light_slots:
                self.light_slots[self.light_slots.index(index)] = None

    def active_lights(self) -> list[tuple[int, D3DLIGHT9]]:
        """The lights that light a vertex, in slot order: at most 8, only the three D3D9 light types."""
        # Wine's d3d9 also accepts types 4 and 5 (DirectDraw's parallel point, an internal GL spot); they
        # take a slot but light nothing here, as DXVK skips lights of unknown types.
        return [
            (i, self.lights[i])
            for i in self.light_slots
            if i is not None and self.lights[i].Type in D3D9_LIGHT_TYPES
        ]

    def snapshot(self) -> DeviceState:
        """A deep copy of the state; bound textures are shared, not copied."""
        memo = {id(texture): texture for texture in self.textures if texture is not None}
        return copy.deepcopy(self, memo)


# --- texture stages and samplers ------------------------------------------------------------------

MAX_TEXTURE_STAGES = 8
MAX_SAMPLERS = 16
# D3D9: besides samplers 0..15, SetTexture and SetSamplerState accept the displacement-map sampler and
# the four vertex-texture samplers (D3DDMAPSAMPLER, D3DVERTEXTEXTURESAMPLER0..3 in d3d9types.h).
D3DDMAPSAMPLER = 256
VERTEX_TEXTURE_SAMPLERS = (257, 258, 259, 260)
SAMPLER_SLOTS: tuple[int, ...] = (*range(MAX_SAMPLERS), D3DDMAPSAMPLER, *VERTEX_TEXTURE_SAMPLERS)


@dataclass(frozen=True)
class StageStateInfo:
    """A D3DTEXTURESTAGESTATETYPE or D3DSAMPLERSTATETYPE: its default (which may depend on the stage)."""

    number: int
    name: str
    defaults: tuple[int, ...]  # per stage (or sampler slot), or one value for all
    kind: Kind
    feeds: Feeds

    def default(self, stage: int) -> int:
        return self.defaults[stage] if len(self.defaults) > 1 else self.defaults[0]

    @property
    def emulated(self) -> bool:
        return self.feeds != Feeds.NOTHING


_STAGE_COUNT = range(MAX_TEXTURE_STAGES)
# D3D9: stage 0 modulates and selects the texture's alpha, the other stages are disabled; the texture
# coordinate index of stage n is n (D3DTEXTURESTAGESTATETYPE reference page).
_COLOR_OP_DEFAULTS = (4, *(1 for _ in range(1, MAX_TEXTURE_STAGES)))
_ALPHA_OP_DEFAULTS = (2, *(1 for _ in range(1, MAX_TEXTURE_STAGES)))
T = Feeds.TEXTURE_CONSTANTS
_STAGE_TABLE: tuple[tuple[str, int, tuple[int, ...], Kind, Feeds], ...] = (
    ("D3DTSS_COLOROP", 1, _COLOR_OP_DEFAULTS, Kind.ENUM, K),
    ("D3DTSS_COLORARG1", 2, (2,), Kind.DWORD, K),
    ("D3DTSS_COLORARG2", 3, (1,), Kind.DWORD, K),
    ("D3DTSS_ALPHAOP", 4, _ALPHA_OP_DEFAULTS, Kind.ENUM, K),
    ("D3DTSS_ALPHAARG1", 5, (2,), Kind.DWORD, K),
    ("D3DTSS_ALPHAARG2", 6, (1,), Kind.DWORD, K),
    ("D3DTSS_BUMPENVMAT00", 7, (_f(0.0),), Kind.FLOAT, T),
    ("D3DTSS_BUMPENVMAT01", 8, (_f(0.0),), Kind.FLOAT, T),
    ("D3DTSS_BUMPENVMAT10", 9, (_f(0.0),), Kind.FLOAT, T),
    ("D3DTSS_BUMPENVMAT11", 10, (_f(0.0),), Kind.FLOAT, T),
    ("D3DTSS_TEXCOORDINDEX", 11, tuple(_STAGE_COUNT), Kind.DWORD, K),
    ("D3DTSS_BUMPENVLSCALE", 22, (_f(0.0),), Kind.FLOAT, T),
    ("D3DTSS_BUMPENVLOFFSET", 23, (_f(0.0),), Kind.FLOAT, T),
    ("D3DTSS_TEXTURETRANSFORMFLAGS", 24, (0,), Kind.DWORD, K),
    ("D3DTSS_COLORARG0", 26, (1,), Kind.DWORD, K),
    ("D3DTSS_ALPHAARG0", 27, (1,), Kind.DWORD, K),
    ("D3DTSS_RESULTARG", 28, (1,), Kind.DWORD, K),
    ("D3DTSS_CONSTANT", 32, (0,), Kind.COLOR, T),
)
TEXTURE_STAGE_STATES: dict[int, StageStateInfo] = {
    number: StageStateInfo(number, name, defaults, kind, feeds)
    for name, number, defaults, kind, feeds in _STAGE_TABLE
}

S = Feeds.SAMPLERS
# Defaults from the D3DSAMPLERSTATETYPE reference page.
_SAMPLER_TABLE: tuple[tuple[str, int, tuple[int, ...], Kind, Feeds], ...] = (
    ("D3DSAMP_ADDRESSU", 1, (1,), Kind.ENUM, S),
    ("D3DSAMP_ADDRESSV", 2, (1,), Kind.ENUM, S),
    ("D3DSAMP_ADDRESSW", 3, (1,), Kind.ENUM, S),
    ("D3DSAMP_BORDERCOLOR", 4, (0,), Kind.COLOR, S),
    ("D3DSAMP_MAGFILTER", 5, (1,), Kind.ENUM, S),
    ("D3DSAMP_MINFILTER", 6, (1,), Kind.ENUM, S),
    ("D3DSAMP_MIPFILTER", 7, (0,), Kind.ENUM, S),
    ("D3DSAMP_MIPMAPLODBIAS", 8, (_f(0.0),), Kind.FLOAT, S),
    ("D3DSAMP_MAXMIPLEVEL", 9, (0,), Kind.DWORD, S),
    ("D3DSAMP_MAXANISOTROPY", 10, (1,), Kind.DWORD, S),
    ("D3DSAMP_SRGBTEXTURE", 11, (0,), Kind.BOOL, K | S),
    ("D3DSAMP_ELEMENTINDEX", 12, (0,), Kind.DWORD, NONE),
    ("D3DSAMP_DMAPOFFSET", 13, (0,), Kind.DWORD, NONE),
)
SAMPLER_STATES: dict[int, StageStateInfo] = {
    number: StageStateInfo(number, name, defaults, kind, feeds)
    for name, number, defaults, kind, feeds in _SAMPLER_TABLE
}


def default_stage_states(stage: int) -> dict[int, int]:
    return {number: info.default(stage) for number, info in TEXTURE_STAGE_STATES.items()}


def default_sampler_states() -> dict[int, int]:
    return {number: info.default(0) for number, info in SAMPLER_STATES.items()}


# the single members of every combination, so that changed() loops over a tuple
_MEMBERS: dict[Feeds, tuple[Feeds, ...]] = {
    Feeds(value): tuple(m for m in Feeds if m and m & value) for value in range(2 ** len(Feeds))
}
