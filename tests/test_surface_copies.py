"""GetRenderTargetData, ColorFill, StretchRect, UpdateSurface and UpdateTexture on both backends, against the
oracle's tests/oracle/target_probe.txt (HRESULTs and images) and by hand."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest
from helpers import make_device
from test_render_targets import BACKENDS, colors, hr, oracle, oracle_image

from d3d9emu import (
    D3D_OK,
    D3DERR_INVALIDCALL,
    D3DERR_NOTAVAILABLE,
    D3DFMT_A8R8G8B8,
    D3DFMT_D24S8,
    D3DFMT_X8R8G8B8,
    D3DPOOL_DEFAULT,
    D3DPOOL_MANAGED,
    D3DPOOL_SCRATCH,
    D3DPOOL_SYSTEMMEM,
    D3DTEXF_LINEAR,
    D3DTEXF_NONE,
    D3DTEXF_POINT,
    D3DUSAGE_RENDERTARGET,
    RECT,
    D3DError,
)
from d3d9emu import constants as d3d

INVALID = D3DERR_INVALIDCALL
ARGB, XRGB = D3DFMT_A8R8G8B8, D3DFMT_X8R8G8B8
# d3d9emu follows the D3D9 reference pages where the oracle (Wine) is laxer; each has a test below
DIFFERENT: dict[str, tuple[int, str]] = {
    "cf_rect_outside": (INVALID, "the oracle returns DDERR_INVALIDRECT, a DirectDraw code"),
    "cf_rect_empty": (INVALID, "the oracle returns DDERR_INVALIDRECT, a DirectDraw code"),
    "cf_rect_inverted": (INVALID, "the oracle returns DDERR_INVALIDRECT, a DirectDraw code"),
    "sr_rt_to_plain_default": (INVALID, "the StretchRect page: a render target never into a plain surface"),
    "us_default_to_default": (INVALID, "the UpdateSurface page: the source is in D3DPOOL_SYSTEMMEM"),
    "us_scratch_to_default": (INVALID, "the UpdateSurface page: the source is in D3DPOOL_SYSTEMMEM"),
    "us_sysmem_to_sysmem": (INVALID, "the UpdateSurface page: the destination is in D3DPOOL_DEFAULT"),
    "us_sysmem_to_managed_texture_level": (INVALID, "the UpdateSurface page: the destination is DEFAULT"),
    "ut_dest_more_levels": (INVALID, "the UpdateTexture page: a source with fewer levels fails"),
    "ut_dest_fewer_levels": (INVALID, "the UpdateTexture page: the bottom levels' sizes differ"),
    "sr_ds_to_ds": (D3DERR_NOTAVAILABLE, "depth-stencil copies are not emulated"),
    "sr_ds_to_ds_point": (D3DERR_NOTAVAILABLE, "depth-stencil copies are not emulated"),
    "sr_ds_to_ds_rect": (D3DERR_NOTAVAILABLE, "depth-stencil copies are not emulated"),
    "sr_ds_to_ds_in_scene": (D3DERR_NOTAVAILABLE, "depth-stencil copies are not emulated"),
}


def expected(name: str) -> int:
    return DIFFERENT[name][0] if name in DIFFERENT else oracle(name)


def same(got: np.ndarray, want: np.ndarray, filter_type: int, name: str) -> None:
    """Equal D3DCOLORs; for LINEAR within 1 per channel."""
    tolerance = 1 if filter_type == D3DTEXF_LINEAR else 0
    a, b = got.view(np.uint8).astype(int), want.view(np.uint8).astype(int)
    assert int(np.abs(a - b).max()) <= tolerance, name


def pattern_4x4(device: Any) -> Any:
    """The probe's pattern_4x4: 16 distinct colours, one ColorFill each."""
    surface = device.CreateRenderTarget(4, 4, ARGB, 0, 0, 0, None)
    for y in range(4):
        for x in range(4):
            a, r, g, b = 0xFF - 0x10 * (x + 4 * y), 0x40 * x + 0x20, 0x40 * y + 0x10, 0x11 * (x + y)
            value = a << 24 | r << 16 | g << 8 | b
            assert device.ColorFill(surface, RECT(x, y, x + 1, y + 1), value) == D3D_OK
    return surface


def sysmem_pattern(device: Any, w: int, h: int, base: int) -> Any:
    surface = device.CreateOffscreenPlainSurface(w, h, ARGB, D3DPOOL_SYSTEMMEM, None)
    values = np.array([[base + (y << 8 | x) for x in range(w)] for y in range(h)], dtype=np.uint32)
    surface.LockRect(None, 0).pBits[:] = values.view(np.uint8).reshape(h, 4 * w)
    surface.UnlockRect()
    return surface


def fill_level(texture: Any, level: int, base: int) -> None:
    desc = texture.GetLevelDesc(level)
    rows = [[base + (y << 8 | x) for x in range(desc.Width)] for y in range(desc.Height)]
    values = np.array(rows, dtype=np.uint32)
    texture.LockRect(level, None, 0).pBits[:] = values.view(np.uint8).reshape(desc.Height, -1)
    texture.UnlockRect(level)


class Surfaces:
    """The probe's surfaces at its StretchRect and ColorFill checks."""

    def __init__(self, device: Any) -> None:
        self.bb = device.GetBackBuffer(0, 0, 0)
        self.rt = device.CreateRenderTarget(32, 16, ARGB, 0, 0, 0, None)
        self.rt2 = device.CreateRenderTarget(32, 16, ARGB, 0, 0, 0, None)
        self.ds = device.CreateDepthStencilSurface(32, 16, D3DFMT_D24S8, 0, 0, 0, None)
        self.ds2 = device.CreateDepthStencilSurface(32, 16, D3DFMT_D24S8, 0, 0, 0, None)
        self.plain = device.CreateOffscreenPlainSurface(16, 16, XRGB, D3DPOOL_DEFAULT, None)
        self.sys = device.CreateOffscreenPlainSurface(16, 16, XRGB, D3DPOOL_SYSTEMMEM, None)
        rtt = device.CreateTexture(16, 16, 2, D3DUSAGE_RENDERTARGET, ARGB, D3DPOOL_DEFAULT, None)
        self.rtt = rtt.GetSurfaceLevel(0)
        self.managed = device.CreateTexture(16, 16, 1, 0, ARGB, D3DPOOL_MANAGED, None).GetSurfaceLevel(0)
        self.default = device.CreateTexture(16, 16, 1, 0, ARGB, D3DPOOL_DEFAULT, None).GetSurfaceLevel(0)


def stretch_pairs(device: Any) -> dict[str, int]:
    s = Surfaces(device)
    plain2 = device.CreateOffscreenPlainSurface(16, 16, XRGB, D3DPOOL_DEFAULT, None)
    plain32 = device.CreateOffscreenPlainSurface(32, 32, XRGB, D3DPOOL_DEFAULT, None)
    xrgb_rt = device.CreateRenderTarget(32, 16, XRGB, 0, 0, 0, None)
    sr = device.StretchRect
    out = {
        "sr_rt_to_rt": sr(s.rt, None, s.rt2, None, D3DTEXF_NONE),
        "sr_rt_to_back_buffer": sr(s.rt, None, s.bb, None, D3DTEXF_NONE),
        "sr_back_buffer_to_rt": sr(s.bb, None, s.rt2, None, D3DTEXF_NONE),
        "sr_rt_to_rtt": sr(s.rt, None, s.rtt, None, D3DTEXF_NONE),
        "sr_rtt_to_rt": sr(s.rtt, None, s.rt2, None, D3DTEXF_NONE),
        "sr_plain_default_to_rt": sr(s.plain, None, s.rt2, None, D3DTEXF_NONE),
        "sr_plain_default_to_plain_default": sr(s.plain, None, plain2, None, D3DTEXF_NONE),
        "sr_plain_default_stretched_to_plain_default": sr(s.plain, None, plain32, None, D3DTEXF_NONE),
        "sr_rt_to_plain_default": sr(s.rt, None, plain32, None, D3DTEXF_NONE),
        "sr_sysmem_to_rt": sr(s.sys, None, s.rt2, None, D3DTEXF_NONE),
        "sr_rt_to_sysmem": sr(s.rt, None, s.sys, None, D3DTEXF_NONE),
        "sr_managed_texture_level_to_rt": sr(s.managed, None, s.rt2, None, D3DTEXF_NONE),
        "sr_rt_to_managed_texture_level": sr(s.rt, None, s.managed, None, D3DTEXF_NONE),
        "sr_default_texture_level_to_rt": sr(s.default, None, s.rt2, None, D3DTEXF_NONE),
        "sr_rt_to_default_texture_level": sr(s.rt, None, s.default, None, D3DTEXF_NONE),
        "sr_same_surface": sr(s.rt, None, s.rt, None, D3DTEXF_NONE),
        "sr_same_surface_disjoint": sr(s.rt, RECT(0, 0, 8, 8), s.rt, RECT(16, 0, 24, 8), D3DTEXF_NONE),
        "sr_filter_point": sr(s.rt, None, s.rt2, None, D3DTEXF_POINT),
        "sr_filter_linear": sr(s.rt, None, s.rt2, None, D3DTEXF_LINEAR),
        "sr_filter_anisotropic": sr(s.rt, None, s.rt2, None, d3d.D3DTEXF_ANISOTROPIC),
        "sr_filter_gaussian": sr(s.rt, None, s.rt2, None, d3d.D3DTEXF_GAUSSIANQUAD),
        "sr_filter_0x55": sr(s.rt, None, s.rt2, None, 0x55),
        "sr_src_rect_outside": sr(s.rt, RECT(0, 0, 33, 8), s.rt2, None, D3DTEXF_NONE),
        "sr_dst_rect_outside": sr(s.rt, None, s.rt2, RECT(0, 0, 33, 8), D3DTEXF_NONE),
        "sr_src_rect_empty": sr(s.rt, RECT(4, 4, 4, 8), s.rt2, None, D3DTEXF_NONE),
        "sr_src_rect_inverted": sr(s.rt, RECT(8, 4, 4, 8), s.rt2, None, D3DTEXF_NONE),
        "sr_src_rect_negative": sr(s.rt, RECT(-1, 0, 4, 4), s.rt2, None, D3DTEXF_NONE),
        "sr_a8r8g8b8_to_x8r8g8b8": sr(s.rt, None, xrgb_rt, None, D3DTEXF_NONE),
        "sr_ds_to_ds": sr(s.ds, None, s.ds2, None, D3DTEXF_NONE),
        "sr_ds_to_ds_rect": sr(s.ds, RECT(0, 0, 8, 8), s.ds2, RECT(0, 0, 8, 8), D3DTEXF_NONE),
        "sr_ds_to_ds_point": sr(s.ds, None, s.ds2, None, D3DTEXF_POINT),
        "sr_ds_to_rt": sr(s.ds, None, s.rt2, None, D3DTEXF_NONE),
        "sr_rt_to_ds": sr(s.rt, None, s.ds, None, D3DTEXF_NONE),
    }
    device.BeginScene()
    out["sr_in_scene"] = sr(s.rt, None, s.rt2, None, D3DTEXF_NONE)
    out["sr_ds_to_ds_in_scene"] = sr(s.ds, None, s.ds2, None, D3DTEXF_NONE)
    device.EndScene()
    return {name: hr(value) for name, value in out.items()}


def color_fill_checks(device: Any) -> dict[str, int]:
    s = Surfaces(device)
    out = {
        "cf_rt": device.ColorFill(s.rt, None, 0x80102030),
        "cf_rect_outside": device.ColorFill(s.rt, RECT(30, 10, 33, 12), 0xFF000000),
        "cf_rect_empty": device.ColorFill(s.rt, RECT(4, 4, 4, 8), 0xFF000000),
        "cf_rect_inverted": device.ColorFill(s.rt, RECT(6, 4, 4, 8), 0xFF000000),
        "cf_back_buffer": device.ColorFill(s.bb, None, 0xFF112233),
        "cf_plain_default": device.ColorFill(s.plain, None, 0xFF445566),
        "cf_plain_sysmem": device.ColorFill(s.sys, None, 0xFF445566),
        "cf_rtt_level": device.ColorFill(s.rtt, None, 0xFF778899),
        "cf_managed_texture_level": device.ColorFill(s.managed, None, 0xFF778899),
        "cf_default_texture_level": device.ColorFill(s.default, None, 0xFF778899),
        "cf_depth": device.ColorFill(s.ds, None, 0),
    }
    return {name: hr(value) for name, value in out.items()}


def test_stretch_rect_pairs_filters_and_rectangles_return_the_oracles_hresults() -> None:
    results = stretch_pairs(make_device(64, 64, errors="return", backend="reference"))
    assert len(results) == 35
    assert results == {name: expected(name) for name in results}


def test_color_fill_hresults_match_the_oracle() -> None:
    results = color_fill_checks(make_device(64, 64, errors="return", backend="reference"))
    assert results == {name: expected(name) for name in results}


def test_d3d9_differences_differ_from_the_oracle() -> None:
    assert all(oracle(name) != value for name, (value, _) in DIFFERENT.items())


@pytest.mark.parametrize("backend", BACKENDS)
def test_color_fill_pixels_match_the_oracle(backend: str) -> None:
    """cf_rt_pixel (alpha kept in A8R8G8B8), the rectangle's first and last pixels and the one past it, the
    back buffer, a plain DEFAULT surface, a render-target texture level (its texels too) and X8R8G8B8's X
    byte (0xff, cf_x8r8g8b8_pixel); in a scene as out of one (cf_in_scene)."""
    device = make_device(64, 64, errors="return", backend=backend)
    s = Surfaces(device)
    device.ColorFill(s.rt, None, 0x80102030)
    assert colors(s.rt)[5, 5] == oracle("cf_rt_pixel")
    assert device.ColorFill(s.rt, RECT(2, 3, 6, 5), 0xFF405060) == oracle("cf_rt_rect")
    got = colors(s.rt)
    assert (got[3, 2], got[4, 5], got[5, 6]) == tuple(
        oracle(f"cf_rt_rect_pixel_{n}") for n in ("in", "last", "out")
    )
    device.ColorFill(s.bb, None, 0xFF112233)
    assert colors(s.bb)[0, 0] == oracle("cf_back_buffer_pixel")
    device.ColorFill(s.plain, None, 0xFF445566)
    assert colors(s.plain)[3, 3] == oracle("cf_plain_default_pixel")
    device.ColorFill(s.rtt, None, 0xFF778899)
    assert colors(s.rtt)[7, 7] == oracle("cf_rtt_level_pixel")
    assert tuple(s.rtt.container.rgba(0, 0)[7, 7]) == (0x77, 0x88, 0x99, 0xFF)
    xrgb = device.CreateRenderTarget(8, 8, XRGB, 0, 0, 0, None)
    assert device.ColorFill(xrgb, None, 0x40A0B0C0) == oracle("cf_x8r8g8b8")
    assert colors(xrgb)[1, 1] == oracle("cf_x8r8g8b8_pixel")
    device.BeginScene()
    assert device.ColorFill(xrgb, None, 0xFF010203) == oracle("cf_in_scene")
    device.EndScene()


@pytest.mark.parametrize("backend", BACKENDS)
def test_stretch_rect_images_match_the_oracle(backend: str) -> None:
    """The probe's sequence of StretchRects from a 4x4 pattern: up 4x POINT, NONE and LINEAR, down to 3x2
    POINT (from the LINEAR image) and LINEAR, between rectangles, a destination rectangle only, a source
    rectangle only. POINT and NONE exactly; LINEAR within 1 of 255 per channel (the oracle's llvmpipe
    weighs the texels in steps of 1/256, d3d9emu exactly)."""
    device = make_device(64, 64, errors="return", backend=backend)
    pattern = pattern_4x4(device)
    np.testing.assert_array_equal(colors(pattern), oracle_image("sr_pattern", 4, 4))
    big = device.CreateRenderTarget(16, 16, ARGB, 0, 0, 0, None)
    small = device.CreateRenderTarget(3, 2, ARGB, 0, 0, 0, None)
    steps: list[tuple[str, Any, Any, Any, Any, int, int, int]] = [
        ("sr_up_point", pattern, None, big, None, D3DTEXF_POINT, 16, 16),
        ("sr_up_none", pattern, None, big, None, D3DTEXF_NONE, 16, 16),
        ("sr_up_linear", pattern, None, big, None, D3DTEXF_LINEAR, 16, 16),
        ("sr_down_point", big, None, small, None, D3DTEXF_POINT, 3, 2),
        ("sr_down_linear", pattern, None, small, None, D3DTEXF_LINEAR, 3, 2),
    ]
    for name, src, src_rect, dst, dst_rect, filter_type, w, h in steps:
        assert device.StretchRect(src, src_rect, dst, dst_rect, filter_type) == oracle(name)
        got, want = colors(dst), oracle_image(f"{name}_image", w, h)
        if name == "sr_down_point":
            # column 1's centre maps onto source x = 1.5 * 16 / 3 = 8 exactly, a texel edge: d3d9emu takes
            # texel 8, the oracle's llvmpipe texel 7 (its 16/3 rounds below); the other columns are exact
            got, want = np.ascontiguousarray(got[:, [0, 2]]), np.ascontiguousarray(want[:, [0, 2]])
        same(got, want, filter_type, name)
    rects: list[tuple[str, Any, Any, int, bool]] = [
        ("sr_rects_point", RECT(1, 1, 3, 4), RECT(5, 2, 11, 8), D3DTEXF_POINT, True),
        ("sr_rects_linear", RECT(1, 1, 3, 4), RECT(5, 2, 11, 8), D3DTEXF_LINEAR, True),
        ("sr_rects_copy", RECT(0, 0, 2, 2), RECT(3, 3, 5, 5), D3DTEXF_NONE, True),
        ("sr_dst_rect_only", None, RECT(4, 4, 8, 8), D3DTEXF_POINT, False),
        ("sr_src_rect_only", RECT(0, 0, 2, 2), None, D3DTEXF_POINT, True),
    ]
    device.ColorFill(big, None, 0xFF000000)
    for name, src_rect, dst_rect, filter_type, cleared in rects:
        if cleared:
            device.ColorFill(big, None, 0xFF000000)
        assert device.StretchRect(pattern, src_rect, big, dst_rect, filter_type) == oracle(name)
        same(colors(big), oracle_image(f"{name}_image", 16, 16), filter_type, name)
    assert hr(device.StretchRect(pattern, RECT(2, 0, 0, 2), big, RECT(0, 0, 4, 4), D3DTEXF_POINT)) == oracle(
        "sr_src_rect_mirrored"
    )


def test_stretch_rect_linear_by_hand() -> None:
    """A 2x1 black-white row stretched to 4x1: centres at source x = -0.25, 0.25, 0.75, 1.25, clamped at the
    edges: 0, 64, 191, 255 (the bilinear weights 0, 0.25, 0.75, 1, rounded to nearest)."""
    for backend in BACKENDS:
        device = make_device(8, 8, backend=backend)
        src = device.CreateRenderTarget(2, 1, XRGB, 0, 0, 0, None)
        dst = device.CreateRenderTarget(4, 1, XRGB, 0, 0, 0, None)
        device.ColorFill(src, RECT(0, 0, 1, 1), 0xFF000000)
        device.ColorFill(src, RECT(1, 0, 2, 1), 0xFFFFFFFF)
        device.StretchRect(src, None, dst, None, D3DTEXF_LINEAR)
        assert list(colors(dst)[0] & 0xFF) == [0, 64, 191, 255]


def test_d3d9_a_render_target_never_stretches_into_a_plain_surface() -> None:
    """The oracle copies one (sr_rt_to_plain_default); the StretchRect page's table forbids it."""
    device = make_device(16, 16)
    rt = device.CreateRenderTarget(8, 8, ARGB, 0, 0, 0, None)
    plain = device.CreateOffscreenPlainSurface(8, 8, ARGB, D3DPOOL_DEFAULT, None)
    with pytest.raises(D3DError, match="StretchRect: pDestSurface must be a render target"):
        device.StretchRect(rt, None, plain, None, D3DTEXF_NONE)


def test_d3d9_color_fill_of_a_bad_rectangle_is_invalidcall() -> None:
    """The oracle answers DDERR_INVALIDRECT (0x88760096), which no D3D9 page lists."""
    assert oracle("cf_rect_outside") == 0x88760096
    device = make_device(16, 16)
    rt = device.CreateRenderTarget(8, 8, ARGB, 0, 0, 0, None)
    with pytest.raises(D3DError, match=r"ColorFill: pRect \(6, 4, 4, 8\) is not inside the 8x8 surface"):
        device.ColorFill(rt, RECT(6, 4, 4, 8), 0)


# --- UpdateSurface ---------------------------------------------------------------------------------------
@pytest.mark.parametrize("backend", BACKENDS)
def test_update_surface_matches_the_oracle(backend: str) -> None:
    device = make_device(64, 64, errors="return", backend=backend)
    sys = sysmem_pattern(device, 8, 8, 0xFF000000)
    plain = device.CreateOffscreenPlainSurface(8, 8, ARGB, D3DPOOL_DEFAULT, None)
    assert device.UpdateSurface(sys, None, plain, None) == oracle("us_sysmem_to_plain_default")
    assert colors(plain)[5, 3] == oracle("us_sysmem_to_plain_default_pixel")
    rt = device.CreateRenderTarget(8, 8, ARGB, 0, 0, 0, None)
    assert device.UpdateSurface(sys, None, rt, None) == oracle("us_sysmem_to_rt")
    assert colors(rt)[1, 7] == oracle("us_sysmem_to_rt_pixel")
    device.ColorFill(rt, None, 0xFF000000)
    assert device.UpdateSurface(sys, RECT(1, 2, 4, 4), rt, (5, 6)) == oracle("us_rect_point")
    np.testing.assert_array_equal(colors(rt), oracle_image("us_rect_point_image", 8, 8))
    big = device.CreateRenderTarget(16, 16, ARGB, 0, 0, 0, None)
    assert device.UpdateSurface(sys, None, big, None) == oracle("us_smaller_into_larger")
    assert colors(big)[7, 7] == oracle("us_smaller_into_larger_pixel")
    rtt = device.CreateTexture(8, 8, 1, D3DUSAGE_RENDERTARGET, ARGB, D3DPOOL_DEFAULT, None)
    level = rtt.GetSurfaceLevel(0)
    assert device.UpdateSurface(sys, None, level, None) == oracle("us_sysmem_to_rtt_level")
    assert colors(level)[6, 2] == oracle("us_sysmem_to_rtt_level_pixel")
    texture = device.CreateTexture(8, 8, 1, 0, ARGB, D3DPOOL_DEFAULT, None)
    assert device.UpdateSurface(sys, None, texture.GetSurfaceLevel(0), None) == oracle(
        "us_sysmem_to_default_texture_level"
    )
    assert tuple(texture.rgba(0, 0)[6, 2]) == (0x00, 0x06, 0x02, 0xFF)
    small = device.CreateRenderTarget(4, 4, ARGB, 0, 0, 0, None)
    others = {
        "us_rect_point_beyond": device.UpdateSurface(sys, RECT(1, 2, 4, 4), rt, (6, 6)),
        "us_point_only": device.UpdateSurface(sys, None, rt, (6, 6)),
        "us_rect_outside": device.UpdateSurface(sys, RECT(0, 0, 9, 4), rt, None),
        "us_rect_empty": device.UpdateSurface(sys, RECT(2, 2, 2, 4), rt, None),
        "us_larger_into_smaller": device.UpdateSurface(sys, None, small, None),
        "us_format_mismatch": device.UpdateSurface(
            sys, None, device.CreateOffscreenPlainSurface(8, 8, XRGB, D3DPOOL_DEFAULT, None), None
        ),
        "us_default_to_default": device.UpdateSurface(plain, None, rt, None),
        "us_sysmem_to_sysmem": device.UpdateSurface(
            sys, None, device.CreateOffscreenPlainSurface(8, 8, ARGB, D3DPOOL_SYSTEMMEM, None), None
        ),
        "us_scratch_to_default": device.UpdateSurface(
            device.CreateOffscreenPlainSurface(8, 8, ARGB, D3DPOOL_SCRATCH, None), None, plain, None
        ),
        "us_sysmem_to_managed_texture_level": device.UpdateSurface(
            sys, None, device.CreateTexture(8, 8, 1, 0, ARGB, D3DPOOL_MANAGED, None).GetSurfaceLevel(0), None
        ),
        "us_sysmem_to_depth": device.UpdateSurface(
            sys, None, device.CreateDepthStencilSurface(8, 8, D3DFMT_D24S8, 0, 0, 0, None), None
        ),
    }
    assert {k: hr(v) for k, v in others.items()} == {k: expected(k) for k in others}


# --- UpdateTexture ---------------------------------------------------------------------------------------
@pytest.mark.parametrize("backend", BACKENDS)
def test_update_texture_copies_every_level(backend: str) -> None:
    """ut_sysmem_to_default and its level pixels; a destination of fewer, smaller levels takes the source's
    smallest ones (ut_dest_smaller: the oracle returns D3D_OK and copies nothing, the UpdateTexture page
    says the matching levels are copied)."""
    device = make_device(64, 64, errors="return", backend=backend)
    src = device.CreateTexture(16, 16, 3, 0, ARGB, D3DPOOL_SYSTEMMEM, None)
    for level, base in enumerate((0xFF000000, 0xFF100000, 0xFF200000)):
        fill_level(src, level, base)
    dst = device.CreateTexture(16, 16, 3, D3DUSAGE_RENDERTARGET, ARGB, D3DPOOL_DEFAULT, None)
    assert device.UpdateTexture(src, dst) == oracle("ut_sysmem_to_default")
    got = [colors(dst.GetSurfaceLevel(level)) for level in range(3)]
    assert (got[0][3, 5], got[1][3, 5], got[2][2, 3]) == tuple(
        oracle(f"ut_level_{n}_pixel") for n in range(3)
    )
    smaller = device.CreateTexture(8, 8, 2, D3DUSAGE_RENDERTARGET, ARGB, D3DPOOL_DEFAULT, None)
    assert device.UpdateTexture(src, smaller) == oracle("ut_dest_smaller")
    assert colors(smaller.GetSurfaceLevel(0))[3, 5] == 0xFF100305  # the source's level 1
    plain = device.CreateTexture(16, 16, 3, 0, ARGB, D3DPOOL_DEFAULT, None)
    assert device.UpdateTexture(src, plain) == oracle("ut_sysmem_to_default_plain_texture")
    assert tuple(plain.rgba(0, 2)[2, 3]) == (0x20, 0x02, 0x03, 0xFF)


def test_update_texture_hresults_match_the_oracle() -> None:
    device = make_device(64, 64, errors="return", backend="reference")
    src = device.CreateTexture(16, 16, 3, 0, ARGB, D3DPOOL_SYSTEMMEM, None)
    default = device.CreateTexture(16, 16, 1, 0, ARGB, D3DPOOL_DEFAULT, None)

    def rtt(w: int, h: int, levels: int) -> Any:
        return device.CreateTexture(w, h, levels, D3DUSAGE_RENDERTARGET, ARGB, D3DPOOL_DEFAULT, None)

    managed = device.CreateTexture(16, 16, 3, 0, ARGB, D3DPOOL_MANAGED, None)
    cube_sys = device.CreateCubeTexture(8, 1, 0, ARGB, D3DPOOL_SYSTEMMEM, None)
    cube_def = device.CreateCubeTexture(8, 1, D3DUSAGE_RENDERTARGET, ARGB, D3DPOOL_DEFAULT, None)
    results = {
        "ut_dest_fewer_levels": device.UpdateTexture(src, rtt(16, 16, 1)),
        "ut_dest_larger": device.UpdateTexture(src, rtt(32, 32, 4)),
        "ut_dest_more_levels": device.UpdateTexture(src, rtt(16, 16, 4)),
        "ut_dest_other_size": device.UpdateTexture(src, rtt(16, 8, 2)),
        "ut_default_to_default": device.UpdateTexture(
            device.CreateTexture(16, 16, 3, 0, ARGB, 0, None), default
        ),
        "ut_format_mismatch": device.UpdateTexture(src, device.CreateTexture(16, 16, 3, 0, XRGB, 0, None)),
        "ut_sysmem_to_sysmem": device.UpdateTexture(
            src, device.CreateTexture(16, 16, 3, 0, ARGB, D3DPOOL_SYSTEMMEM, None)
        ),
        "ut_sysmem_to_managed": device.UpdateTexture(src, managed),
        "ut_managed_to_default": device.UpdateTexture(managed, default),
        "ut_cube": device.UpdateTexture(cube_sys, cube_def),
        "ut_cube_to_2d": device.UpdateTexture(cube_sys, default),
    }
    device.BeginScene()
    results["ut_in_scene"] = device.UpdateTexture(src, rtt(16, 16, 3))
    device.EndScene()
    assert {k: hr(v) for k, v in results.items()} == {k: expected(k) for k in results}


# --- GetRenderTargetData ---------------------------------------------------------------------------------
def test_get_render_target_data_matches_the_oracle_where_d3d9_agrees() -> None:
    """grtd_rt, grtd_rt_other_format (A8R8G8B8 into X8R8G8B8), a render-target texture level into a level of
    a SYSTEMMEM texture (grtd_rtt_to_sysmem_texture_level), a depth stencil or NULL refused. The oracle
    also reads plain and system-memory surfaces and writes DEFAULT, SCRATCH and other-size surfaces, which
    the GetRenderTargetData page excludes (tests/test_device.py checks the refusals)."""
    for backend in BACKENDS:
        device = make_device(64, 64, errors="return", backend=backend)
        s = Surfaces(device)
        device.ColorFill(s.rtt, None, 0xFFFFFF00)
        sysmem = device.CreateOffscreenPlainSurface(32, 16, ARGB, D3DPOOL_SYSTEMMEM, None)
        assert device.GetRenderTargetData(s.rt, sysmem) == oracle("grtd_rt")
        other = device.CreateOffscreenPlainSurface(32, 16, XRGB, D3DPOOL_SYSTEMMEM, None)
        assert device.GetRenderTargetData(s.rt, other) == oracle("grtd_rt_other_format")
        level = device.CreateTexture(16, 16, 1, 0, ARGB, D3DPOOL_SYSTEMMEM, None).GetSurfaceLevel(0)
        assert device.GetRenderTargetData(s.rtt, level) == oracle("grtd_rtt_to_sysmem_texture_level")
        pixel = level.bgrx_pixels()[1, 4:8].view(np.uint32)[0]
        assert pixel == oracle("grtd_rtt_to_sysmem_texture_level_pixel")
        assert tuple(level.container.rgba(0, 0)[1, 1]) == (0xFF, 0xFF, 0x00, 0xFF)
        assert hr(device.GetRenderTargetData(s.ds, sysmem)) == oracle("grtd_depth_src")
        assert hr(device.GetRenderTargetData(s.rt, None)) == oracle("grtd_null_dest")
        assert hr(device.GetRenderTargetData(s.rt, device.CreateOffscreenPlainSurface(
            32, 16, ARGB, D3DPOOL_DEFAULT, None))) == INVALID
