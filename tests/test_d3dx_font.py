"""ID3DXFont against the oracle's D3DX (tests/oracle/sprite_font_probe.txt and sprite_font/font_*.png).

Glyph pixels cannot equal Windows' font rasteriser (nor Wine's): these tests check placement (the
DT_CALCRECT rectangle and DrawText's value for each format; the bounding box of drawn pixels against the
rectangle and the format, and against the oracle's within 2 pixels), colour (a fully covered pixel is
Color exactly), alpha blending (coverage x Color's alpha over the background, within 1 per channel for
rounding) and clipping. The rectangles equal the oracle's exactly when fontconfig gives Arial's metric twin
Liberation Sans, as the oracle's Wine does; with another face only what holds for any face is checked.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from helpers import make_device
from PIL import Image

from d3d9emu import constants as c
from d3d9emu.d3dx import D3DXCreateFont, D3DXCreateFontIndirect, D3DXCreateSprite
from d3d9emu.d3dx.font import font_file
from d3d9emu.structs import D3DXFONT_DESC, RECT

HERE = Path(__file__).resolve().parent
PROBE = HERE / "oracle" / "sprite_font_probe.txt"
IMAGES = HERE / "oracle" / "sprite_font"
BACKENDS = ["gl", "reference"]
ARIAL_TWIN = "LiberationSans-Regular" in (font_file("Arial", False, False) or "")
FORMATS = {
    "left_top": c.DT_LEFT | c.DT_TOP, "center": c.DT_CENTER, "right": c.DT_RIGHT,
    "vcenter": c.DT_VCENTER | c.DT_SINGLELINE, "bottom": c.DT_BOTTOM | c.DT_SINGLELINE,
    "center_vcenter": c.DT_CENTER | c.DT_VCENTER | c.DT_SINGLELINE, "noclip": c.DT_NOCLIP,
    "wordbreak": c.DT_WORDBREAK, "singleline": c.DT_SINGLELINE,
}  # fmt: skip
# the probe's other DT_CALCRECT calls: (text, Count, rect, format)
OTHERS = {
    "wrap": ("one two three", -1, (4, 8, 40, 56), c.DT_WORDBREAK),
    "newline": ("a\nb", -1, (4, 8, 60, 56), 0),
    "vcenter_multiline": ("a\nb", -1, (4, 8, 60, 56), c.DT_VCENTER),
    "singleline_newline": ("a\nb", -1, (4, 8, 60, 56), c.DT_SINGLELINE),
    "count0": ("Hi g", 0, (4, 8, 60, 56), 0),
    "count2": ("Hi g", 2, (4, 8, 60, 56), 0),
    "empty": ("", -1, (4, 8, 60, 56), 0),
}


def _probe() -> dict[str, list[int]]:
    lines = [line.split() for line in PROBE.read_text().splitlines()]
    draws = {f"draw_{name}" for name in (*FORMATS, "halfred", "sprite")}
    wanted = [p for p in lines if p and (p[0].startswith("calcrect_") or p[0] in draws)]
    return {p[0]: [int(v) for v in p[1:]] for p in wanted}


def _font(device, height: int = 16, weight: int = c.FW_NORMAL):
    return D3DXCreateFont(
        device, height, 0, weight, 1, 0, c.DEFAULT_CHARSET, c.OUT_DEFAULT_PRECIS, c.DEFAULT_QUALITY,
        c.DEFAULT_PITCH | c.FF_DONTCARE, "Arial",
    )  # fmt: skip


def _calc(font, text: str, count: int, rect: tuple[int, int, int, int], fmt: int) -> list[int]:
    r = RECT(*rect)
    height = font.DrawText(None, text, count, r, fmt | c.DT_CALCRECT, 0xFFFFFFFF)
    return [height, r.left, r.top, r.right, r.bottom]


@pytest.mark.skipif(not ARIAL_TWIN, reason="fontconfig gives no Liberation Sans for Arial here")
def test_font_calcrect_matches_the_oracle_for_every_format() -> None:
    probe = _probe()
    font = _font(make_device(16, 16))
    for name, fmt in FORMATS.items():
        assert _calc(font, "Hi g", -1, (4, 8, 60, 56), fmt) == probe[f"calcrect_{name}"], name
    for name, args in OTHERS.items():
        assert _calc(font, *args) == probe[f"calcrect_{name}"], name


def test_font_calcrect_follows_the_format_for_any_face() -> None:
    font = _font(make_device(16, 16))
    height, left, top, right, bottom = _calc(font, "Hi g", -1, (4, 8, 60, 56), 0)
    width = right - left
    assert (height, left, top, bottom) == (16, 4, 8, 24)  # one line of the 16-pixel cell
    # D3D9: DT_CENTER rounds the left edge down, DT_RIGHT ends at the right edge (sprite_font_probe)
    assert _calc(font, "Hi g", -1, (4, 8, 60, 56), c.DT_CENTER)[1:4:2] == [4 + (56 - width) // 2,
                                                                          4 + (56 - width) // 2 + width]
    assert _calc(font, "Hi g", -1, (4, 8, 60, 56), c.DT_RIGHT)[1:4:2] == [60 - width, 60]
    # D3D9: DT_VCENTER/DT_BOTTOM return the offset from the top to the text's bottom (32 and 48)
    assert _calc(font, "Hi g", -1, (4, 8, 60, 56), c.DT_VCENTER | c.DT_SINGLELINE)[:3:2] == [32, 24]
    assert _calc(font, "Hi g", -1, (4, 8, 60, 56), c.DT_BOTTOM | c.DT_SINGLELINE)[:3:2] == [48, 40]
    assert _calc(font, "a\nb", -1, (4, 8, 60, 56), 0)[0] == 32
    assert _calc(font, "", -1, (4, 8, 60, 56), 0) == [0, 4, 8, 60, 56]


def _draw(backend: str, fmt: int, color: int = 0xFFFFFFFF, background: int = 0xFF000000, text: str = "Hi g",
          rect: tuple[int, int, int, int] = (4, 8, 60, 56), height: int = 16):
    device = make_device(64, 64, backend=backend)
    font = _font(device, height)
    device.Clear(0, None, c.D3DCLEAR_TARGET | c.D3DCLEAR_ZBUFFER, background, 1.0, 0)
    device.BeginScene()
    value = font.DrawText(None, text, -1, RECT(*rect), fmt, color)
    device.EndScene()
    return device, font, value, device.GetRenderTarget(0).to_array()[:, :, :3].astype(int)


def _bbox(pixels: np.ndarray, background: tuple[int, int, int]) -> tuple[int, int, int, int]:
    ys, xs = np.nonzero((pixels != background).any(-1))
    return int(xs.min()), int(ys.min()), int(xs.max()), int(ys.max())


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("name", list(FORMATS))
def test_font_drawn_text_lies_where_the_format_puts_it(backend: str, name: str) -> None:
    probe = _probe()
    _, font, value, pixels = _draw(backend, FORMATS[name])
    calc = _calc(font, "Hi g", -1, (4, 8, 60, 56), FORMATS[name])
    assert value == calc[0]
    x0, y0, x1, y1 = _bbox(pixels, (0, 0, 0))
    # the drawn pixels lie in the DT_CALCRECT rectangle (tolerance 0)
    assert calc[1] <= x0 and x1 < calc[3] and calc[2] <= y0 and y1 < calc[4]
    if ARIAL_TWIN:
        assert value == probe[f"draw_{name}"][0]
        oracle = _bbox(np.asarray(Image.open(IMAGES / f"font_{name}.png")).astype(int), (0, 0, 0))
        assert np.abs(np.array((x0, y0, x1, y1)) - oracle).max() <= 2  # different rasterisers: 2 pixels


@pytest.mark.parametrize("backend", BACKENDS)
def test_font_fully_covered_pixels_are_color_exactly(backend: str) -> None:
    color = 0xFF20C040
    *_, pixels = _draw(backend, 0, color=color, text="H", height=40)
    rgb = np.array([0x20, 0xC0, 0x40])
    drawn = pixels[(pixels != 0).any(-1)]
    assert (drawn == rgb).all(-1).sum() >= 20  # the bar and stems of a 40-pixel H
    # every other pixel is Color scaled by its coverage (blended over black; 1 per channel for rounding)
    scale = drawn[:, 1:2] / 0xC0
    assert np.abs(drawn - scale * rgb).max() <= 1


@pytest.mark.parametrize("backend", BACKENDS)
def test_font_color_alpha_blends_over_the_background(backend: str) -> None:
    *_, pixels = _draw(backend, 0, color=0x80FF0000, background=0xFF0000FF, text="H", height=40)
    full = pixels[(pixels[:, :, 0] > 0) & (pixels[:, :, 0] == pixels[:, :, 0].max())]
    alpha = 0x80 / 255
    assert np.abs(full[0] - np.array([255 * alpha, 0, 255 * (1 - alpha)])).max() <= 1
    assert tuple(pixels[2, 2]) == (0, 0, 255)


@pytest.mark.parametrize("backend", BACKENDS)
def test_font_clips_to_the_rectangle_unless_noclip(backend: str) -> None:
    rect = (4, 8, 14, 18)
    *_, clipped = _draw(backend, 0, text="Hello", rect=rect)
    x0, y0, x1, y1 = _bbox(clipped, (0, 0, 0))
    assert rect[0] <= x0 and x1 < rect[2] and rect[1] <= y0 and y1 < rect[3]
    *_, free = _draw(backend, c.DT_NOCLIP, text="Hello", rect=rect)
    assert _bbox(free, (0, 0, 0))[2] >= rect[2]


@pytest.mark.parametrize("backend", BACKENDS)
def test_font_through_a_sprite_draws_the_same_pixels(backend: str) -> None:
    *_, alone = _draw(backend, 0, color=0xFF00FF00)
    device = make_device(64, 64, backend=backend)
    font, sprite = _font(device), D3DXCreateSprite(device)
    device.Clear(0, None, c.D3DCLEAR_TARGET | c.D3DCLEAR_ZBUFFER, 0xFF000000, 1.0, 0)
    device.BeginScene()
    sprite.Begin(c.D3DXSPRITE_ALPHABLEND)
    assert font.DrawText(sprite, "Hi g", -1, RECT(4, 8, 60, 56), 0, 0xFF00FF00) == _probe()["draw_sprite"][0]
    sprite.End()
    device.EndScene()
    assert np.array_equal(device.GetRenderTarget(0).to_array()[:, :, :3].astype(int), alone)


def test_font_drawtext_leaves_the_device_state_as_it_was() -> None:
    device = make_device(32, 32, backend="reference")
    font = _font(device)
    device.SetRenderState(c.D3DRS_CULLMODE, c.D3DCULL_CW)
    device.SetSamplerState(0, c.D3DSAMP_ADDRESSU, c.D3DTADDRESS_MIRROR)
    device.BeginScene()
    font.DrawText(None, "x", -1, RECT(0, 0, 32, 32), 0, 0xFFFFFFFF)
    device.EndScene()
    assert device.GetRenderState(c.D3DRS_CULLMODE) == c.D3DCULL_CW
    assert device.GetRenderState(c.D3DRS_ALPHABLENDENABLE) == 0
    assert device.GetSamplerState(0, c.D3DSAMP_ADDRESSU) == c.D3DTADDRESS_MIRROR
    assert device.GetTexture(0) is None


def test_font_desc_round_trips_as_the_oracle_reports_it() -> None:
    device = make_device(16, 16)
    desc = _font(device).GetDesc()
    height, width, weight, levels, italic, charset, precision, quality, pitch = _oracle_desc()
    assert (desc.Height, desc.Width, desc.Weight, desc.MipLevels, desc.Italic, desc.CharSet) == (
        height, width, weight, levels, italic, charset)  # fmt: skip
    assert (desc.OutputPrecision, desc.Quality, desc.PitchAndFamily, desc.FaceName) == (
        precision, quality, pitch, "Arial")  # fmt: skip
    again = D3DXCreateFontIndirect(device, desc).GetDesc()
    assert again == desc
    bold = D3DXFONT_DESC(Height=-20, Weight=c.FW_BOLD, FaceName="DejaVu Sans")
    font = D3DXCreateFontIndirect(device, bold)
    assert font.PreloadCharacters(32, 127) == c.D3D_OK
    assert font.PreloadText("Hello", -1) == c.D3D_OK


def _oracle_desc() -> list[int]:
    line = next(p for p in (x.split() for x in PROBE.read_text().splitlines()) if p and p[0] == "desc")
    return [int(v) for v in line[1:10]]
