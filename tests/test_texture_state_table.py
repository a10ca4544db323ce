"""The texture-stage-state and sampler-state tables, and docs/texture_states.md generated from them."""

from __future__ import annotations

from pathlib import Path

import pytest

from d3d9emu.constants import (
    D3DSAMPLERSTATETYPE,
    D3DTA_CURRENT,
    D3DTA_TEXTURE,
    D3DTADDRESS_WRAP,
    D3DTEXF_NONE,
    D3DTEXF_POINT,
    D3DTEXTURESTAGESTATETYPE,
    D3DTOP_DISABLE,
    D3DTOP_MODULATE,
    D3DTOP_SELECTARG1,
    D3DTSS_ALPHAOP,
    D3DTSS_COLORARG1,
    D3DTSS_COLORARG2,
    D3DTSS_COLOROP,
    D3DTSS_TEXCOORDINDEX,
    D3DTTFF_DISABLE,
)
from d3d9emu.lab.render_state_doc import coverage_markdown, texture_coverage_markdown
from d3d9emu.state import MAX_TEXTURE_STAGES, SAMPLER_STATES, TEXTURE_STAGE_STATES, Feeds

DOCS = Path(__file__).resolve().parent.parent / "docs"


def test_texture_states_page_is_current() -> None:
    expected = texture_coverage_markdown()
    page = DOCS / "texture_states.md"
    assert page.read_text(encoding="utf-8") == expected, "run: python -m d3d9emu.lab.render_state_doc"


def test_render_states_page_links_the_texture_page_and_names_the_texture_feed() -> None:
    page = coverage_markdown()
    assert "[texture_states.md](texture_states.md)" in page
    assert "| 60 | `D3DRS_TEXTUREFACTOR` | 0xFFFFFFFF | color | emulated: texture constants |" in page


def test_every_texture_stage_state_and_sampler_state_has_a_row_with_its_name() -> None:
    assert {m.value: m.name for m in D3DTEXTURESTAGESTATETYPE} == {
        n: info.name for n, info in TEXTURE_STAGE_STATES.items()
    }
    assert {m.value: m.name for m in D3DSAMPLERSTATETYPE} == {
        n: info.name for n, info in SAMPLER_STATES.items()
    }
    page = texture_coverage_markdown()
    for info in [*TEXTURE_STAGE_STATES.values(), *SAMPLER_STATES.values()]:
        assert f"| {info.number} | `{info.name}` |" in page


@pytest.mark.parametrize(
    ("state", "stage", "value"),
    [
        (D3DTSS_COLOROP, 0, D3DTOP_MODULATE),
        (D3DTSS_COLOROP, 1, D3DTOP_DISABLE),
        (D3DTSS_COLOROP, 7, D3DTOP_DISABLE),
        (D3DTSS_ALPHAOP, 0, D3DTOP_SELECTARG1),
        (D3DTSS_ALPHAOP, 3, D3DTOP_DISABLE),
        (D3DTSS_COLORARG1, 5, D3DTA_TEXTURE),
        (D3DTSS_COLORARG2, 5, D3DTA_CURRENT),
        (D3DTSS_TEXCOORDINDEX, 6, 6),
    ],
)
def test_stage_defaults_are_d3d9s(state: int, stage: int, value: int) -> None:
    """The D3DTEXTURESTAGESTATETYPE reference page's defaults, per stage where they differ."""
    assert TEXTURE_STAGE_STATES[state].default(stage) == value


def test_page_shows_per_stage_defaults_by_name() -> None:
    page = texture_coverage_markdown()
    assert (
        "| 1 | `D3DTSS_COLOROP` | `D3DTOP_MODULATE` (stage 0), `D3DTOP_DISABLE` (1 .. 7) | enum | "
        "emulated: shader key |" in page
    )
    assert f"the stage number (0 .. {MAX_TEXTURE_STAGES - 1})" in page
    assert "| 24 | `D3DTSS_TEXTURETRANSFORMFLAGS` | `D3DTTFF_DISABLE` |" in page
    assert D3DTTFF_DISABLE == 0


def test_page_shows_sampler_defaults_by_name() -> None:
    page = texture_coverage_markdown()
    assert "| 1 | `D3DSAMP_ADDRESSU` | `D3DTADDRESS_WRAP` | enum | emulated: sampler state |" in page
    assert "| 5 | `D3DSAMP_MAGFILTER` | `D3DTEXF_POINT` | enum | emulated: sampler state |" in page
    assert "| 7 | `D3DSAMP_MIPFILTER` | `D3DTEXF_NONE` | enum | emulated: sampler state |" in page
    assert (D3DTADDRESS_WRAP, D3DTEXF_POINT, D3DTEXF_NONE) == (1, 1, 0)


def test_counts_in_the_headings_follow_the_tables() -> None:
    page = texture_coverage_markdown()
    stage_emulated = sum(info.emulated for info in TEXTURE_STAGE_STATES.values())
    sampler_emulated = sum(info.emulated for info in SAMPLER_STATES.values())
    assert f"## Texture stage states ({stage_emulated} of {len(TEXTURE_STAGE_STATES)} emulated)" in page
    assert f"## Sampler states ({sampler_emulated} of {len(SAMPLER_STATES)} emulated)" in page


def test_every_stored_only_state_says_why_it_changes_no_fixed_function_draw() -> None:
    """Issue 12: no "stored only" entry that Windows renders; each one left says why it draws nothing."""
    page = texture_coverage_markdown()
    for info in [*TEXTURE_STAGE_STATES.values(), *SAMPLER_STATES.values()]:
        if info.feeds == Feeds.NOTHING:
            assert f"| {info.number} | `{info.name}` |" in page
            assert f"- `{info.name}`: " in page, f"{info.name} is stored only without a reason"
