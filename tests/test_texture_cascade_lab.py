"""docs/labs/texture_cascade.md: each D3DTOP's image, rendered on both backends, equals its equation."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from d3d9emu import IDirect3DDevice9
from d3d9emu.constants import D3DTEXTUREOP
from d3d9emu.lab.texture_cascade import CASES, OPERATIONS, cascade_markdown, expected_rgb, make_device, render

ROOT = Path(__file__).resolve().parent.parent
IMAGES = ROOT / "docs" / "labs" / "images"
# The cascade computes in float (GL: 32-bit; reference: float64) and the target stores 8 bits: the image is
# the float64 equation rounded, within 1/255 (measured: 1/255 at most, on both backends).
TOLERANCE = 1


@pytest.fixture(scope="module", params=["gl", "reference"])
def lab_device(request: pytest.FixtureRequest) -> Iterator[IDirect3DDevice9]:
    device = make_device(request.param)
    yield device
    device.Release()


@pytest.mark.parametrize("case", CASES, ids=lambda case: case.label)
def test_each_case_renders_its_equation(lab_device: IDirect3DDevice9, case: object) -> None:
    image = render(lab_device, case).astype(np.int16)
    expected = np.rint(expected_rgb(case) * 255).astype(np.int16)
    assert int(np.abs(image - expected).max()) <= TOLERANCE


def test_the_page_is_current() -> None:
    page = ROOT / "docs" / "labs" / "texture_cascade.md"
    expected = cascade_markdown()
    assert page.read_text(encoding="utf-8") == expected, "run: python -m d3d9emu.lab.texture_cascade"


def test_the_images_are_current() -> None:
    """The committed images are what the GL backend renders now (within the same 1/255)."""
    device = make_device("gl")
    try:
        for case in CASES:
            committed = np.asarray(Image.open(IMAGES / f"cascade_{case.label}.png").convert("RGB"))
            rendered = render(device, case)
            assert int(np.abs(committed.astype(np.int16) - rendered).max()) <= TOLERANCE, case.label
    finally:
        device.Release()
    assert (IMAGES / "texture_cascade.png").exists()


def test_every_blending_operation_has_a_row() -> None:
    """Every D3DTEXTUREOP but the two bump-mapping ones (which move the next stage's coordinates rather
    than blend colours: the golden scene texture_premodulate_bump shows them) has its image and equation."""
    shown = {case.op for case in OPERATIONS}
    missing = {op.name for op in D3DTEXTUREOP if op not in shown}
    assert missing == {"D3DTOP_BUMPENVMAP", "D3DTOP_BUMPENVMAPLUMINANCE"}
    page = cascade_markdown()
    for case in OPERATIONS:
        assert f"images/cascade_{case.label}.png" in page


def test_a_modulated_pixel_by_hand() -> None:
    """MODULATE at the top-left pixel: the orange texel (255, 140, 0) times white diffuse interpolated
    half a pixel in, (1 - 0.5/64) white + (0.5/64) magenta (200, 30, 120)."""
    case = next(c for c in CASES if c.label == "modulate")
    t = 0.5 / 64
    diffuse = (1 - t) * np.array([255, 255, 255]) + t * np.array([200, 30, 120])
    by_hand = np.rint(np.array([255, 140, 0]) * diffuse / 255)
    assert np.rint(expected_rgb(case)[0, 0] * 255).tolist() == by_hand.tolist()
