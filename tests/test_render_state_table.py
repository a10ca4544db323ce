"""The render-state table: one row per D3DRENDERSTATETYPE, and docs/render_states.md generated from it."""

from __future__ import annotations

from pathlib import Path

import pytest

from d3d9emu.constants import (
    D3DBLEND_INVSRCALPHA,
    D3DBLEND_SRCALPHA,
    D3DBLENDOP_SUBTRACT,
    D3DCMP_GREATER,
    D3DFOG_LINEAR,
    D3DFVF_DIFFUSE,
    D3DFVF_LASTBETA_UBYTE4,
    D3DFVF_NORMAL,
    D3DFVF_SPECULAR,
    D3DFVF_XYZB2,
    D3DLIGHT_DIRECTIONAL,
    D3DLIGHT_POINT,
    D3DLIGHT_SPOT,
    D3DRENDERSTATETYPE,
    D3DRS_ALPHAFUNC,
    D3DRS_ALPHATESTENABLE,
    D3DRS_BLENDOPALPHA,
    D3DRS_CLIPPLANEENABLE,
    D3DRS_DESTBLENDALPHA,
    D3DRS_FOGENABLE,
    D3DRS_FOGVERTEXMODE,
    D3DRS_SEPARATEALPHABLENDENABLE,
    D3DRS_SPECULARENABLE,
    D3DRS_SRCBLENDALPHA,
    D3DRS_VERTEXBLEND,
    D3DVBF_1WEIGHTS,
    F2DW,
    TRUE,
)
from d3d9emu.ffp.constants import PART_FIELDS, FFConstants, prepare_constants
from d3d9emu.ffp.drawcall import RasterState
from d3d9emu.ffp.key import ShaderKey, shader_key
from d3d9emu.fvf import decode_fvf
from d3d9emu.lab.render_state_doc import coverage_markdown
from d3d9emu.state import RENDER_STATES, DeviceState, Feeds
from d3d9emu.structs import D3DLIGHT9


def test_every_render_state_has_a_row_with_its_name() -> None:
    assert {member.value: member.name for member in D3DRENDERSTATETYPE} == {
        number: info.name for number, info in RENDER_STATES.items()
    }


def test_coverage_page_is_current() -> None:
    page = Path(__file__).resolve().parent.parent / "docs" / "render_states.md"
    expected = coverage_markdown()
    assert page.read_text(encoding="utf-8") == expected, "run: python -m d3d9emu.lab.render_state_doc"


# --- what each render state feeds -----------------------------------------------------------------
def _lit_fogged_state() -> DeviceState:
    """A state in which every emulated render state matters: lit, specular, fogged, alpha-tested."""
    state = DeviceState(16, 16)
    rs = state.render_states
    rs[D3DRS_SPECULARENABLE] = TRUE
    rs[D3DRS_FOGENABLE] = TRUE
    rs[D3DRS_FOGVERTEXMODE] = D3DFOG_LINEAR
    rs[D3DRS_ALPHATESTENABLE] = TRUE
    rs[D3DRS_ALPHAFUNC] = D3DCMP_GREATER
    rs[D3DRS_SEPARATEALPHABLENDENABLE] = TRUE
    rs[D3DRS_SRCBLENDALPHA] = D3DBLEND_SRCALPHA
    rs[D3DRS_DESTBLENDALPHA] = D3DBLEND_INVSRCALPHA
    rs[D3DRS_BLENDOPALPHA] = D3DBLENDOP_SUBTRACT
    rs[D3DRS_CLIPPLANEENABLE] = 1  # D3DRS_CLIPPING acts on the enabled planes
    rs[D3DRS_VERTEXBLEND] = D3DVBF_1WEIGHTS  # INDEXEDVERTEXBLENDENABLE acts on blending
    for index, light_type in enumerate((D3DLIGHT_POINT, D3DLIGHT_SPOT, D3DLIGHT_DIRECTIONAL)):
        light = D3DLIGHT9(Type=light_type, Range=10.0, Attenuation0=1.0, Theta=0.5, Phi=1.0, Falloff=1.0)
        light.Direction.z = 1.0
        state.lights[index] = light
        state.enable_light(index, True)
    return state


def _prepared(state: DeviceState, key: ShaderKey | None) -> tuple[ShaderKey, FFConstants, RasterState]:
    """The key of ``state``, and its constants prepared for ``key`` (for the state's own key if None):
    constants that differ only because the key differs are the key's doing, which the cache stamps hold."""
    own_key = shader_key(state, decode_fvf(LIT_FVF))
    return own_key, prepare_constants(state, key or own_key), RasterState.from_state(state)


PART_FEEDS = {
    "transforms": Feeds.TRANSFORMS,
    "viewport": Feeds.VIEWPORT,
    "material": Feeds.MATERIAL,
    "rs": Feeds.RENDER_STATE_CONSTANTS,
    "lights": Feeds.LIGHTS,
    "textures": Feeds.TEXTURE_CONSTANTS,
}


def _constants_feeds(one: FFConstants, other: FFConstants) -> Feeds:
    """The constants parts (as Feeds members) in which ``one`` and ``other`` differ."""
    feeds = Feeds.NOTHING
    for part, fields in PART_FIELDS.items():
        if any(repr(getattr(one, name)) != repr(getattr(other, name)) for name in fields):
            feeds |= PART_FEEDS[part]
    return feeds


# two betas, the last the blend indices: VERTEXBLEND and INDEXEDVERTEXBLENDENABLE act on them
LIT_FVF = D3DFVF_XYZB2 | D3DFVF_LASTBETA_UBYTE4 | D3DFVF_NORMAL | D3DFVF_DIFFUSE | D3DFVF_SPECULAR
TRIAL_VALUES = (0, 1, 2, 3, 4, 5, 6, 7, 8, 15, 0x80FF4020, F2DW(0.25), F2DW(3.0))


@pytest.mark.parametrize("number", sorted(RENDER_STATES), ids=lambda n: RENDER_STATES[n].name)
def test_a_render_state_changes_only_what_the_table_says_it_feeds(number: int) -> None:
    """The Feeds column decides which prepared things a SetRenderState recomputes: a state that changed
    the key (or the constants, or the raster state) without saying so would leave a stale cache."""
    info = RENDER_STATES[number]
    base = _lit_fogged_state()
    key, constants, raster = _prepared(base, None)
    seen = Feeds.NOTHING
    for value in TRIAL_VALUES:
        state = _lit_fogged_state()
        state.render_states[number] = value
        other_key, other_constants, other_raster = _prepared(state, key)
        seen |= Feeds.KEY if other_key != key else Feeds.NOTHING
        seen |= _constants_feeds(other_constants, constants)
        seen |= Feeds.RASTER if other_raster != raster else Feeds.NOTHING
    assert seen & ~info.feeds == Feeds.NOTHING, f"{info.name} also feeds {seen & ~info.feeds!r}"
    # D3DRS_WRAPn changes only the key of a draw that samples set n (tests/test_texture_wrap.py), not this one
    if info.emulated and not info.name.startswith("D3DRS_WRAP"):
        assert seen != Feeds.NOTHING, f"{info.name} is marked emulated but changes nothing a draw prepares"
