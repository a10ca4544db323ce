"""The scissor test, depth bias, sRGB writes, LASTPIXEL, DITHERENABLE and occlusion queries on both
backends: hand-computed values, and the oracle's HRESULTs and counts (tests/oracle/pixelops_probe.hr)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from test_stencil import BACKENDS, draw, pixel, quad, setup

import d3d9emu.constants as d3d
from d3d9emu.headless import to_rgb_array
from d3d9emu.structs import RECT

PROBE = {
    name: int(value, 16)
    for name, value in (
        line.split()
        for line in (Path(__file__).parent / "oracle" / "pixelops_probe.hr").read_text().splitlines()
    )
}


def test_scissor_rect_defaults_to_the_target_and_is_stored_as_given() -> None:
    dev = setup("reference")
    r = dev.GetScissorRect()
    assert (r.left, r.top, r.right, r.bottom) == (0, 0, 32, 32)  # oracle: 64 x 48 for a 64 x 48 device
    assert (PROBE["scissor_default_right"], PROBE["scissor_default_bottom"]) == (64, 48)
    assert dev.SetScissorRect(RECT(10, 20, 5, 2)) == PROBE["scissor_set_inverted"] == d3d.D3D_OK
    assert dev.SetScissorRect((-10, -20, 500, 400)) == PROBE["scissor_set_beyond"]
    r = dev.GetScissorRect()
    assert (r.left, r.right, r.bottom) == (-10, 500, 400)
    assert PROBE["scissor_beyond_left"] == 0xFFFFFFF6 and PROBE["scissor_beyond_right"] == 500


@pytest.mark.parametrize("backend", BACKENDS)
def test_scissor_test_keeps_drawing_inside_the_rectangle(backend: str) -> None:
    dev = setup(backend)
    dev.SetScissorRect((4, 6, 20, 10))
    draw(dev, quad(0, 0, 32, 32, 0xFFFF0000))
    assert to_rgb_array(dev)[:, :, 0].sum() == 32 * 32 * 255  # not enabled: everything
    dev.SetRenderState(d3d.D3DRS_SCISSORTESTENABLE, 1)
    dev.Clear(0, None, d3d.D3DCLEAR_TARGET, 0xFF000000, 1.0, 0)
    draw(dev, quad(0, 0, 32, 32, 0xFF00FF00))
    green = to_rgb_array(dev)[:, :, 1] == 255
    expected = np.zeros((32, 32), dtype=bool)
    expected[6:10, 4:20] = True
    assert np.array_equal(green, expected)
    dev.SetScissorRect((10, 5, 3, 2))  # inverted: nothing
    draw(dev, quad(0, 0, 32, 32, 0xFF0000FF))
    assert to_rgb_array(dev)[:, :, 2].sum() == 0


def _occlusion(dev, draws) -> int:  # noqa: ANN001
    query = dev.CreateQuery(d3d.D3DQUERYTYPE_OCCLUSION)
    query.Issue(d3d.D3DISSUE_BEGIN)
    draws()
    query.Issue(d3d.D3DISSUE_END)
    return query.GetData(None, 4, d3d.D3DGETDATA_FLUSH)


@pytest.mark.parametrize("backend", BACKENDS)
def test_occlusion_query_counts_as_the_oracle(backend: str) -> None:
    dev = setup(backend)
    first = _occlusion(dev, lambda: draw(dev, quad(4, 4, 14, 9, 0xFFFF0000)))
    assert first == PROBE["occlusion_count_quad_10x5"] == 50
    hidden = _occlusion(dev, lambda: draw(dev, quad(0, 0, 20, 20, 0xFFFF0000, z=0.7)))
    assert hidden == PROBE["occlusion_count_partly_hidden"] == 350
    dev.SetRenderState(d3d.D3DRS_ZFUNC, d3d.D3DCMP_LESSEQUAL)
    dev.SetRenderState(d3d.D3DRS_STENCILENABLE, 1)
    dev.SetRenderState(d3d.D3DRS_STENCILFUNC, d3d.D3DCMP_NEVER)
    assert _occlusion(dev, lambda: draw(dev, quad(30, 30, 32, 32, 0xFFFF0000, z=0.1))) == 0
    dev.SetRenderState(d3d.D3DRS_STENCILENABLE, 0)
    dev.SetRenderState(d3d.D3DRS_COLORWRITEENABLE, 0)
    assert _occlusion(dev, lambda: draw(dev, quad(20, 20, 30, 30, 0xFFFF0000, z=0.1))) == 100
    assert PROBE["occlusion_count_no_color_write"] == 100 and PROBE["occlusion_count_stencil_never"] == 0
    dev.SetRenderState(d3d.D3DRS_COLORWRITEENABLE, 0xF)
    dev.SetRenderState(d3d.D3DRS_SCISSORTESTENABLE, 1)
    dev.SetScissorRect((2, 2, 6, 5))
    assert _occlusion(dev, lambda: draw(dev, quad(0, 0, 20, 20, 0xFFFF0000, z=0.0))) == PROBE[
        "occlusion_count_scissored"] == 12


@pytest.mark.parametrize("backend", BACKENDS)
def test_occlusion_query_issue_and_get_data_as_the_oracle(backend: str) -> None:
    dev = setup(backend)
    query = dev.CreateQuery(d3d.D3DQUERYTYPE_OCCLUSION)
    assert query.GetDataSize() == PROBE["occlusion_data_size"] == 4
    assert query.GetData(None, 0, 0) == PROBE["occlusion_get_data_unissued"] == d3d.S_OK
    assert query.Issue(d3d.D3DISSUE_BEGIN) == PROBE["occlusion_issue_begin"]
    result = query.GetData(None, 4, 0)
    assert isinstance(result, d3d.HRESULT) and result == PROBE["occlusion_get_data_begun"] == d3d.S_FALSE
    draw(dev, quad(0, 0, 8, 8, 0xFFFF0000, z=0.2))
    assert query.Issue(d3d.D3DISSUE_BEGIN) == d3d.D3D_OK  # starts again
    draw(dev, quad(20, 20, 23, 23, 0xFFFF0000, z=0.2))
    query.Issue(d3d.D3DISSUE_END)
    assert query.GetData(None, 4, 0) == PROBE["occlusion_begin_twice"] == 9
    query.Issue(d3d.D3DISSUE_END)
    assert query.GetData(None, 4, 0) == PROBE["occlusion_end_twice"] == 9
    fresh = dev.CreateQuery(d3d.D3DQUERYTYPE_OCCLUSION)
    assert fresh.Issue(d3d.D3DISSUE_END) == PROBE["occlusion_issue_end_only"]
    assert fresh.GetData(None, 4, 0) == PROBE["occlusion_end_only"] == 0


def test_occlusion_counts_equal_on_both_backends() -> None:
    counts = []
    for backend in BACKENDS:
        dev = setup(backend)
        dev.SetRenderState(d3d.D3DRS_CULLMODE, d3d.D3DCULL_NONE)

        def scene(dev=dev) -> None:  # noqa: ANN001
            import struct
            tri = b"".join(struct.pack("<4fI", x, y, z, 1.0, 0xFF808080)
                           for x, y, z in ((1.3, 2.7, 0.3), (29.1, 5.2, 0.6), (9.6, 30.4, 0.9)))
            dev.SetFVF(d3d.D3DFVF_XYZRHW | d3d.D3DFVF_DIFFUSE)
            dev.DrawPrimitiveUP(d3d.D3DPT_TRIANGLELIST, 1, tri, 20)
            draw(dev, quad(5, 5, 25, 25, 0xFFFF0000, z=0.5))

        counts.append(_occlusion(dev, scene))
    # Tolerance: exact (GL_SAMPLES_PASSED against the reference's merged fragments)
    assert counts[0] == counts[1] > 0


@pytest.mark.parametrize("backend", BACKENDS)
def test_depth_bias_lets_a_coplanar_draw_win_or_lose(backend: str) -> None:
    dev = setup(backend)
    dev.SetRenderState(d3d.D3DRS_ZFUNC, d3d.D3DCMP_LESS)
    draw(dev, quad(0, 0, 32, 32, 0xFFFF0000, z=0.5))
    draw(dev, quad(0, 0, 16, 32, 0xFF00FF00, z=0.5))  # coplanar, LESS: hidden
    assert pixel(dev, 8, 8) == (255, 0, 0)
    # D3D9: DEPTHBIAS is in depth units: -1e-4 is about 1678 steps of a 24-bit buffer
    dev.SetRenderState(d3d.D3DRS_DEPTHBIAS, d3d.F2DW(-1e-4))
    draw(dev, quad(0, 0, 16, 32, 0xFF00FF00, z=0.5))
    assert pixel(dev, 8, 8) == (0, 255, 0)
    dev.SetRenderState(d3d.D3DRS_DEPTHBIAS, d3d.F2DW(1e-4))
    draw(dev, quad(16, 0, 32, 32, 0xFF0000FF, z=0.5 - 5e-5))  # nearer, but pushed back behind
    assert pixel(dev, 24, 8) == (255, 0, 0)
    dev.SetRenderState(d3d.D3DRS_DEPTHBIAS, 0)


@pytest.mark.parametrize("backend", BACKENDS)
def test_slope_scaled_depth_bias_multiplies_the_depth_slope(backend: str) -> None:
    import struct
    dev = setup(backend)
    dev.SetRenderState(d3d.D3DRS_ZFUNC, d3d.D3DCMP_LESS)

    def ramp(color: int) -> bytes:  # depth from 0.2 at x = 0 to 0.52 at x = 32: slope 0.01 per pixel
        corners = [(-0.5, -0.5, 0.2), (31.5, -0.5, 0.52), (-0.5, 31.5, 0.2), (31.5, 31.5, 0.52)]
        order = [corners[i] for i in (0, 1, 2, 2, 1, 3)]
        return b"".join(struct.pack("<4fI", x, y, z, 1.0, color) for x, y, z in order)

    dev.SetFVF(d3d.D3DFVF_XYZRHW | d3d.D3DFVF_DIFFUSE)
    dev.DrawPrimitiveUP(d3d.D3DPT_TRIANGLELIST, 2, ramp(0xFFFF0000), 20)
    dev.SetRenderState(d3d.D3DRS_SLOPESCALEDEPTHBIAS, d3d.F2DW(-0.5))  # -0.005: wins
    dev.DrawPrimitiveUP(d3d.D3DPT_TRIANGLELIST, 2, ramp(0xFF00FF00), 20)
    assert pixel(dev, 10, 10) == (0, 255, 0)
    dev.SetRenderState(d3d.D3DRS_SLOPESCALEDEPTHBIAS, d3d.F2DW(0.5))
    dev.SetRenderState(d3d.D3DRS_DEPTHBIAS, d3d.F2DW(-0.004))  # -0.004 + 0.005 > 0: loses
    dev.DrawPrimitiveUP(d3d.D3DPT_TRIANGLELIST, 2, ramp(0xFF0000FF), 20)
    assert pixel(dev, 10, 10) == (0, 255, 0)


SRGB_7F = 0xBB  # Wine's visual.c clear_test: 0x7f clears to 0xbb with SRGBWRITEENABLE


@pytest.mark.parametrize("backend", BACKENDS)
def test_srgb_write_encodes_draws_and_clears(backend: str) -> None:
    dev = setup(backend)
    dev.SetRenderState(d3d.D3DRS_SRGBWRITEENABLE, 1)
    dev.Clear(0, None, d3d.D3DCLEAR_TARGET, 0xFF7F7F7F, 1.0, 0)
    assert pixel(dev, 30, 30) == (SRGB_7F,) * 3
    draw(dev, quad(0, 0, 8, 8, 0xFF7F4000))
    # sRGB of 127/255, 64/255, 0 (IEC 61966-2-1), within 1 (llvmpipe's encoder)
    assert np.abs(np.array(pixel(dev, 4, 4)) - (0xBB, 0x89, 0)).max() <= 1
    dev.SetRenderState(d3d.D3DRS_SRGBWRITEENABLE, 0)
    draw(dev, quad(8, 0, 16, 8, 0xFF7F4000))
    assert pixel(dev, 12, 4) == (0x7F, 0x40, 0)


@pytest.mark.parametrize("backend", BACKENDS)
def test_srgb_write_blends_in_linear_space(backend: str) -> None:
    dev = setup(backend)
    dev.Clear(0, None, d3d.D3DCLEAR_TARGET, 0xFFFFFFFF, 1.0, 0)  # linear 1.0 either way
    dev.SetRenderState(d3d.D3DRS_SRGBWRITEENABLE, 1)
    dev.SetRenderState(d3d.D3DRS_ALPHABLENDENABLE, 1)
    dev.SetRenderState(d3d.D3DRS_SRCBLEND, d3d.D3DBLEND_SRCALPHA)
    dev.SetRenderState(d3d.D3DRS_DESTBLEND, d3d.D3DBLEND_INVSRCALPHA)
    draw(dev, quad(0, 0, 8, 8, 0x80000000))  # half black over white: linear 0.498 -> sRGB 0xBB-ish
    value = pixel(dev, 4, 4)[0]
    assert abs(value - 0xBC) <= 1  # Tolerance: 1 (8-bit alpha 128/255 and llvmpipe's encoder)


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("last_pixel", [1, 0])
def test_lastpixel_draws_the_end_of_a_line(backend: str, last_pixel: int) -> None:
    import struct
    dev = setup(backend)
    dev.SetRenderState(d3d.D3DRS_LASTPIXEL, last_pixel)
    line = b"".join(struct.pack("<4fI", x, 4.0, 0.5, 1.0, 0xFFFFFFFF) for x in (2.0, 10.0))
    dev.SetFVF(d3d.D3DFVF_XYZRHW | d3d.D3DFVF_DIFFUSE)
    dev.DrawPrimitiveUP(d3d.D3DPT_LINELIST, 1, line, 20)
    row = to_rgb_array(dev)[4, :, 0] == 255
    # D3D9: pixels 2..9 by the diamond-exit rule, and 10 with LASTPIXEL TRUE (Windows; Wine never draws it)
    assert np.nonzero(row)[0].tolist() == list(range(2, 11 if last_pixel else 10))


@pytest.mark.parametrize("backend", BACKENDS)
def test_lastpixel_of_a_strip_is_its_last_vertex_only(backend: str) -> None:
    import struct
    dev = setup(backend)
    dev.SetRenderState(d3d.D3DRS_ALPHABLENDENABLE, 1)
    dev.SetRenderState(d3d.D3DRS_SRCBLEND, d3d.D3DBLEND_ONE)
    dev.SetRenderState(d3d.D3DRS_DESTBLEND, d3d.D3DBLEND_ONE)
    strip = b"".join(struct.pack("<4fI", x, y, 0.5, 1.0, 0xFF404040) for x, y in ((2, 4), (10, 4), (10, 12)))
    dev.SetFVF(d3d.D3DFVF_XYZRHW | d3d.D3DFVF_DIFFUSE)
    dev.DrawPrimitiveUP(d3d.D3DPT_LINESTRIP, 2, strip, 20)
    image = to_rgb_array(dev)[:, :, 0]
    assert image[4, 10] == 0x40  # the shared vertex once
    assert image[12, 10] == 0x40  # the strip's end
    assert image[13, 10] == 0


@pytest.mark.parametrize("backend", BACKENDS)
def test_ditherenable_changes_nothing_on_8_bit_targets(backend: str) -> None:
    images = []
    for dither in (0, 1):
        dev = setup(backend)
        dev.SetRenderState(d3d.D3DRS_DITHERENABLE, dither)
        draw(dev, quad(0, 0, 32, 32, 0xFF7F3F1F))
        images.append(to_rgb_array(dev))
    assert np.array_equal(images[0], images[1])
