"""The render-state table: one row per D3DRENDERSTATETYPE, and docs/render_states.md generated from it."""

from __future__ import annotations

from pathlib import Path

from d3d9emu.constants import D3DRENDERSTATETYPE
from d3d9emu.lab.render_state_doc import coverage_markdown
from d3d9emu.state import RENDER_STATES


def test_every_render_state_has_a_row_with_its_name() -> None:
    assert {member.value: member.name for member in D3DRENDERSTATETYPE} == {
        number: info.name for number, info in RENDER_STATES.items()
    }


def test_coverage_page_is_current() -> None:
    page = Path(__file__).resolve().parent.parent / "docs" / "render_states.md"
    expected = coverage_markdown()
    assert page.read_text(encoding="utf-8") == expected, "run: python -m d3d9emu.lab.render_state_doc"
