"""The lecture gallery renders every figure, and the figures show what their labels say."""

from __future__ import annotations

import numpy as np
from PIL import Image

from d3d9emu.lab.gallery import Renderer, Shot, figures, render_gallery


def test_gallery_writes_each_figure_and_the_sheet(tmp_path) -> None:
    paths = render_gallery(str(tmp_path), size=48, show_progress=False)
    assert [p.rsplit("/", 1)[1] for p in paths] == [f"{f.name}.png" for f in figures()] + [
        "lecture_gallery.png"
    ]
    sheet = Image.open(paths[-1])
    assert sheet.width == 8 + 4 * (48 + 8)


def test_flat_has_one_colour_per_facet_and_gouraud_blends() -> None:
    renderer = Renderer(96, slices=12, stacks=6)
    flat = np.asarray(renderer.render(Shot("flat", shade=1, specular=False)))
    gouraud = np.asarray(renderer.render(Shot("gouraud", specular=False)))
    flat_colours = len(np.unique(flat.reshape(-1, 3), axis=0))
    gouraud_colours = len(np.unique(gouraud.reshape(-1, 3), axis=0))
    assert flat_colours < 80 < gouraud_colours


def test_per_term_images_add_up_to_the_lit_image() -> None:
    renderer = Renderer(64)
    parts = [
        np.asarray(renderer.render(Shot(t, terms={t}, kd=0.5, ks=0.3)), dtype=int)
        for t in ("ambient", "diffuse", "specular")
    ]
    lit = np.asarray(renderer.render(Shot("lit", kd=0.5, ks=0.3)), dtype=int)
    total = np.clip(sum(parts), 0, 255)
    # unsaturated (ka (1 + 0.25) + kd <= 1): only the 8-bit rounding of each term differs
    assert np.abs(total - lit).max() <= 2
