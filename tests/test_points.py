"""Point lists: D3DRS_POINTSIZE, POINTSIZE_MIN/MAX, POINTSCALEENABLE with POINTSCALE_A/B/C, D3DFVF_PSIZE and
POINTSPRITEENABLE, by hand on both backends (exact: the square rule decides every pixel centre).

tests/golden/ replays the oracle's points, point_psize, point_clamp, point_min, point_scale, point_scale_ab
and point_sprites scenes on both backends.
"""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np
import pytest
from vertexops_helpers import BACKENDS, draw, f, lit, unlit_device

from d3d9emu import (
    D3DFMT_A8R8G8B8,
    D3DFVF_DIFFUSE,
    D3DFVF_PSIZE,
    D3DFVF_TEX1,
    D3DFVF_XYZ,
    D3DFVF_XYZRHW,
    D3DPOOL_MANAGED,
    D3DPT_POINTLIST,
    D3DPT_TRIANGLELIST,
    D3DRS_POINTSCALE_A,
    D3DRS_POINTSCALE_B,
    D3DRS_POINTSCALE_C,
    D3DRS_POINTSCALEENABLE,
    D3DRS_POINTSIZE,
    D3DRS_POINTSIZE_MAX,
    D3DRS_POINTSIZE_MIN,
    D3DRS_POINTSPRITEENABLE,
    D3DTOP_SELECTARG1,
    D3DTSS_COLOROP,
    F2DW,
    IDirect3DDevice9,
)
from d3d9emu.ffp.drawcall import RasterState
from d3d9emu.ffp.key import shader_key
from d3d9emu.fvf import decode_fvf
from d3d9emu.state import DeviceState

WHITE = 0xFFFFFFFF
RHW = D3DFVF_XYZRHW | D3DFVF_DIFFUSE

@pytest.fixture(params=BACKENDS)
def device(request: pytest.FixtureRequest) -> Iterator[IDirect3DDevice9]:
    yield from unlit_device(request.param)



def square(x: float, y: float, size: float) -> set[tuple[int, int]]:
    """The pixel centres (column, row) inside the size x size square centred on (x, y), top-left edges in."""
    columns = [i for i in range(32) if x - size / 2 <= i < x + size / 2]
    rows = [j for j in range(32) if y - size / 2 <= j < y + size / 2]
    return {(i, j) for i in columns for j in rows}


def pixels(mask: np.ndarray) -> set[tuple[int, int]]:
    ys, xs = np.nonzero(mask)
    return set(zip(xs.tolist(), ys.tolist(), strict=True))


def screen_points(positions: list[tuple[float, float]]) -> list[list[int]]:
    return [[f(x), f(y), f(0.5), f(1.0), WHITE] for x, y in positions]


POSITIONS = [(5, 5), (15.5, 5), (25.25, 5.75), (5, 15.5), (25.4, 15.6), (15, 25)]


@pytest.mark.parametrize("size", [1.0, 2.0, 3.0, 4.0, 5.0, 2.5])
def test_point_is_a_square_of_its_size_top_left_edges_in(device: IDirect3DDevice9, size: float) -> None:
    # D3D9: "Point Rules", the oracle scene points (integer, half and quarter positions)
    device.SetRenderState(D3DRS_POINTSIZE, F2DW(size))
    image = draw(device, RHW, D3DPT_POINTLIST, len(POSITIONS), screen_points(POSITIONS))
    assert pixels(lit(image)) == set().union(*(square(x, y, size) for x, y in POSITIONS))


def test_point_centre_outside_the_viewport_draws_nothing(device: IDirect3DDevice9) -> None:
    # D3D9: oracle scene points: a size-5 point at x = -1 covers columns 0 and 1 but is not drawn
    device.SetRenderState(D3DRS_POINTSIZE, F2DW(5.0))
    assert not lit(draw(device, RHW, D3DPT_POINTLIST, 1, screen_points([(-1, 20)]))).any()


def test_psize_is_in_pixels_and_clamped(device: IDirect3DDevice9) -> None:
    rows = [[f(10), f(10), f(0.5), f(1), f(3.0), WHITE], [f(20), f(20), f(0.5), f(1), f(0.0), WHITE]]
    image = draw(device, RHW | D3DFVF_PSIZE, D3DPT_POINTLIST, 2, rows)
    assert pixels(lit(image)) == square(10, 10, 3) | square(20, 20, 1)  # size 0 raised to POINTSIZE_MIN 1


def test_min_and_max_clamp_the_size(device: IDirect3DDevice9) -> None:
    centre = [[f(0), f(0), f(0.5), WHITE]]
    device.SetRenderState(D3DRS_POINTSIZE, F2DW(10.0))
    device.SetRenderState(D3DRS_POINTSIZE_MAX, F2DW(6.0))
    fvf = D3DFVF_XYZ | D3DFVF_DIFFUSE
    assert pixels(lit(draw(device, fvf, D3DPT_POINTLIST, 1, centre))) == square(16, 16, 6)
    device.SetRenderState(D3DRS_POINTSIZE_MIN, F2DW(8.0))  # the minimum wins over the maximum
    assert pixels(lit(draw(device, fvf, D3DPT_POINTLIST, 1, centre))) == square(16, 16, 8)


def test_max_point_size_caps_the_maximum() -> None:
    state = DeviceState(8, 8)
    state.render_states[D3DRS_POINTSIZE] = F2DW(1000.0)
    state.render_states[D3DRS_POINTSIZE_MAX] = F2DW(1e6)
    assert RasterState.from_state(state).point_size == 255.0


@pytest.mark.parametrize("psize", [None, 0.75])
def test_scaled_size_follows_the_distance_formula(device: IDirect3DDevice9, psize: float | None) -> None:
    # D3D9: S = Vh * Si * sqrt(1 / (A + B De + C De^2)) ("Point Sprites" page; oracle scene point_scale_ab);
    # Si is the vertex's D3DFVF_PSIZE where it has one (the page; Wine scales POINTSIZE instead)
    a, b, c, size = 1.0, 2.0, 0.5, 0.5
    for state, value in ((D3DRS_POINTSCALE_A, a), (D3DRS_POINTSCALE_B, b), (D3DRS_POINTSCALE_C, c),
                         (D3DRS_POINTSIZE, size)):
        device.SetRenderState(state, F2DW(value))
    device.SetRenderState(D3DRS_POINTSCALEENABLE, 1)
    x, y, z = -0.5, 0.25, 0.75
    row = [f(x), f(y), f(z)] + ([] if psize is None else [f(psize)]) + [WHITE]
    fvf = D3DFVF_XYZ | D3DFVF_DIFFUSE | (0 if psize is None else D3DFVF_PSIZE)
    image = draw(device, fvf, D3DPT_POINTLIST, 1, [row])
    distance = np.sqrt(x * x + y * y + z * z)
    expected = 32 * (psize or size) * np.sqrt(1 / (a + b * distance + c * distance**2))
    centre = (16 + 16 * x, 16 - 16 * y)  # identity projection: the screen from x and y
    assert pixels(lit(image)) == square(*centre, expected)


def test_pretransformed_points_are_not_scaled(device: IDirect3DDevice9) -> None:
    # D3D9: "the distance-based function is not applied" to post-transformed vertices ("Point Sprites")
    device.SetRenderState(D3DRS_POINTSCALEENABLE, 1)
    device.SetRenderState(D3DRS_POINTSCALE_A, F2DW(0.0))
    device.SetRenderState(D3DRS_POINTSCALE_C, F2DW(1.0))
    device.SetRenderState(D3DRS_POINTSIZE, F2DW(4.0))
    image = draw(device, RHW, D3DPT_POINTLIST, 1, [[f(10), f(10), f(0.5), f(0.5), WHITE]])
    assert pixels(lit(image)) == square(10, 10, 4)


def sprite_texture(device: IDirect3DDevice9) -> None:
    """2 x 2: red, green over blue, white; stage 0 selects it."""
    texture = device.CreateTexture(2, 2, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, None)
    locked = texture.LockRect(0, None, 0)
    locked.pBits[0, :8] = [0, 0, 255, 255, 0, 255, 0, 255]
    locked.pBits[1, :8] = [255, 0, 0, 255, 255, 255, 255, 255]
    texture.UnlockRect(0)
    device.SetTexture(0, texture)
    device.SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1)


def test_sprite_coordinates_run_from_the_top_left(device: IDirect3DDevice9) -> None:
    # D3D9: (0, 0) at the sprite's top left (oracle scene point_sprites, dump sprite)
    sprite_texture(device)
    device.SetRenderState(D3DRS_POINTSPRITEENABLE, 1)
    device.SetRenderState(D3DRS_POINTSIZE, F2DW(8.0))
    row = [f(16), f(16), f(0.5), f(1), WHITE, f(0.9), f(0.9)]
    image = draw(device, RHW | D3DFVF_TEX1, D3DPT_POINTLIST, 1, [row])
    assert image[13, 13, :3].tolist() == [255, 0, 0]
    assert image[13, 18, :3].tolist() == [0, 255, 0]
    assert image[18, 13, :3].tolist() == [0, 0, 255]
    assert image[18, 18, :3].tolist() == [255, 255, 255]
    device.SetRenderState(D3DRS_POINTSPRITEENABLE, 0)  # the vertex's (0.9, 0.9): white over the point
    image = draw(device, RHW | D3DFVF_TEX1, D3DPT_POINTLIST, 1, [row])
    assert (image[12:20, 12:20, :3] == 255).all()


def test_sprites_and_sizes_act_on_point_lists_only(device: IDirect3DDevice9) -> None:
    sprite_texture(device)
    rows = [[f(x), f(y), f(0.5), f(1), WHITE, f(u), f(v)] for x, y, u, v in
            ((-0.5, -0.5, 0.0, 0.0), (31.5, -0.5, 1.0, 0.0), (-0.5, 31.5, 0.0, 1.0))]
    plain = draw(device, RHW | D3DFVF_TEX1, D3DPT_TRIANGLELIST, 1, rows)
    device.SetRenderState(D3DRS_POINTSPRITEENABLE, 1)
    device.SetRenderState(D3DRS_POINTSCALEENABLE, 1)
    assert (draw(device, RHW | D3DFVF_TEX1, D3DPT_TRIANGLELIST, 1, rows) == plain).all()


def test_the_key_leaves_points_out_unless_asked() -> None:
    state = DeviceState(8, 8)
    layout = decode_fvf(D3DFVF_XYZ | D3DFVF_DIFFUSE)
    key = shader_key(state, layout)
    assert not key.has_point_fields and not key.writes_point_size
    state.render_states[D3DRS_POINTSIZE] = F2DW(7.0)  # the raster state's size: no new code
    assert shader_key(state, layout) == key
    assert shader_key(state, decode_fvf(D3DFVF_XYZ | D3DFVF_PSIZE)).point_size_input
    state.render_states[D3DRS_POINTSCALEENABLE] = 1
    assert shader_key(state, layout).point_scale
    assert not shader_key(state, decode_fvf(RHW)).point_scale
