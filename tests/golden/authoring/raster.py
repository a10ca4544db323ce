"""Golden scenes of the rasteriser and the output merger: shade, cull and fill modes, pixel centres,
blending, the alpha test, colour write masks and the depth test."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

import d3d9emu.constants as d3d9
from d3d9emu.scene import ScriptDevice
from d3d9emu.scene.kit import draw_indexed, grid, make_light, make_material, pack_vertices

from .common import BLACK, WHITE, argb, clear, draw_grid
from .registry import scene


def unlit_two_sided(dev: ScriptDevice) -> None:
    dev.SetRenderState(d3d9.D3DRS_LIGHTING, d3d9.FALSE)
    dev.SetRenderState(d3d9.D3DRS_CULLMODE, d3d9.D3DCULL_NONE)


def pretransformed(points: Sequence[tuple[float, float]], colors: Sequence[int]
                   ) -> tuple[np.ndarray, int, int]:
    """Vertices at screen (x, y), depth 0.5, RHW 1, of the given diffuse colours."""
    return pack_vertices([(x, y, 0.5) for x, y in points], diffuse=list(colors), rhw=True)


def quad(dev: ScriptDevice, x0: float, y0: float, x1: float, y1: float, colors: Sequence[int]) -> None:
    """A pretransformed triangle-strip quad from (x0, y0) to (x1, y1), corner colours in strip order."""
    words, fvf, stride = pretransformed([(x0, y0), (x1, y0), (x0, y1), (x1, y1)], colors)
    dev.SetFVF(fvf)
    dev.DrawPrimitiveUP(d3d9.D3DPT_TRIANGLESTRIP, 2, words, stride)


def _shade_primitives(dev: ScriptDevice) -> None:
    """A triangle list (2 triangles), strip (4) and fan (3), pretransformed, with per-vertex colours."""
    palette = [argb(1, 0, 0), argb(0, 1, 0), argb(0, 0, 1), argb(1, 1, 0), argb(0, 1, 1), argb(1, 0, 1)]
    words, fvf, stride = pretransformed([(4, 4), (44, 4), (4, 28), (48, 6), (60, 30), (20, 30)], palette)
    dev.SetFVF(fvf)
    dev.DrawPrimitiveUP(d3d9.D3DPT_TRIANGLELIST, 2, words, stride)
    words, _, _ = pretransformed([(4, 60), (10, 36), (22, 62), (30, 38), (44, 62), (56, 36)], palette[::-1])
    dev.DrawPrimitiveUP(d3d9.D3DPT_TRIANGLESTRIP, 4, words, stride)
    words, _, _ = pretransformed([(46, 50), (62, 40), (62, 62), (40, 63), (32, 44)], palette[1:])
    dev.DrawPrimitiveUP(d3d9.D3DPT_TRIANGLEFAN, 3, words, stride)


@scene(64, 64)
def shade_modes(dev: ScriptDevice) -> None:
    """FLAT takes the first vertex of a triangle (list 3i, strip i, fan i+1); GOURAUD, PHONG interpolate."""
    dev.SetRenderState(d3d9.D3DRS_CULLMODE, d3d9.D3DCULL_NONE)
    modes = (("flat", d3d9.D3DSHADE_FLAT), ("gouraud", d3d9.D3DSHADE_GOURAUD), ("phong", d3d9.D3DSHADE_PHONG))
    for label, mode in modes:
        clear(dev, 0xFF000000)
        dev.SetRenderState(d3d9.D3DRS_SHADEMODE, mode)
        _shade_primitives(dev)
        dev.dump(label)
    clear(dev, 0xFF000000)
    dev.SetRenderState(d3d9.D3DRS_SHADEMODE, d3d9.D3DSHADE_FLAT)
    dev.SetRenderState(d3d9.D3DRS_SPECULARENABLE, d3d9.TRUE)
    dev.SetMaterial(make_material((0.8, 0.8, 0.8, 1), BLACK, WHITE, BLACK, 10))
    light = make_light(d3d9.D3DLIGHT_DIRECTIONAL, diffuse=WHITE, specular=WHITE, direction=(-0.3, 0.4, 1))
    dev.SetLight(0, light)
    dev.LightEnable(0, d3d9.TRUE)
    draw_grid(dev, 6, normals="dome")
    dev.dump("flat_lit")


@scene(64, 64)
def cull_modes(dev: ScriptDevice) -> None:
    """CULLMODE NONE / CW / CCW with clockwise and counter-clockwise triangles, pretransformed and not."""
    dev.SetRenderState(d3d9.D3DRS_LIGHTING, d3d9.FALSE)
    words_cw, fvf, stride = pretransformed([(4, 4), (28, 4), (4, 28)], [argb(1, 0, 0)] * 3)  # clockwise
    words_ccw, _, _ = pretransformed([(36, 4), (36, 28), (60, 4)], [argb(0, 1, 0)] * 3)
    world_cw = [(-0.9, -0.1, 0.5), (-0.9, -0.9, 0.5), (-0.1, -0.9, 0.5)]  # y up: clockwise once flipped
    world_ccw = [(0.1, -0.1, 0.5), (0.9, -0.9, 0.5), (0.1, -0.9, 0.5)]
    words_wcw, fvf_xyz, stride_xyz = pack_vertices(world_cw, diffuse=[argb(1, 1, 0)] * 3)
    words_wccw, _, _ = pack_vertices(world_ccw, diffuse=[argb(0, 1, 1)] * 3)
    for label, mode in (("none", d3d9.D3DCULL_NONE), ("cw", d3d9.D3DCULL_CW), ("ccw", d3d9.D3DCULL_CCW)):
        clear(dev, 0xFF000000)
        dev.SetRenderState(d3d9.D3DRS_CULLMODE, mode)
        dev.SetFVF(fvf)
        dev.DrawPrimitiveUP(d3d9.D3DPT_TRIANGLELIST, 1, words_cw, stride)
        dev.DrawPrimitiveUP(d3d9.D3DPT_TRIANGLELIST, 1, words_ccw, stride)
        dev.SetFVF(fvf_xyz)
        dev.DrawPrimitiveUP(d3d9.D3DPT_TRIANGLELIST, 1, words_wcw, stride_xyz)
        dev.DrawPrimitiveUP(d3d9.D3DPT_TRIANGLELIST, 1, words_wccw, stride_xyz)
        dev.dump(label)


@scene(64, 64)
def fill_modes(dev: ScriptDevice) -> None:
    """FILLMODE POINT / WIREFRAME / SOLID on triangles, and point and line primitives."""
    unlit_two_sided(dev)
    colors = [argb(1, 1, 1)] * 3 + [argb(1, 0.5, 0)] * 3
    words, fvf, stride = pretransformed([(5, 5), (40, 8), (10, 40), (40, 20), (60, 58), (22, 50)], colors)
    points, indices = grid(3, -0.9, -0.1, 0.1, 0.9)
    cyan = [argb(0, 1, 1)] * len(points)
    mesh = pack_vertices(np.column_stack([points, np.full(len(points), 0.5)]), diffuse=cyan)
    for label, mode in (
        ("point", d3d9.D3DFILL_POINT),
        ("wireframe", d3d9.D3DFILL_WIREFRAME),
        ("solid", d3d9.D3DFILL_SOLID),
    ):
        clear(dev, 0xFF000000)
        dev.SetRenderState(d3d9.D3DRS_FILLMODE, mode)
        dev.SetFVF(fvf)
        dev.DrawPrimitiveUP(d3d9.D3DPT_TRIANGLELIST, 2, words, stride)
        draw_indexed(dev, *mesh, indices)
        dev.dump(label)
    clear(dev, 0xFF000000)
    dev.SetRenderState(d3d9.D3DRS_FILLMODE, d3d9.D3DFILL_SOLID)
    dots = [(3 + 4 * i, 60 - 3 * i) for i in range(12)]
    words, fvf, stride = pretransformed(dots, [argb(1, 1, 0)] * len(dots))
    dev.SetFVF(fvf)
    dev.DrawPrimitiveUP(d3d9.D3DPT_POINTLIST, len(dots), words, stride)
    lines = [(2, 2), (60, 10), (5, 20), (30, 50), (40, 40), (62, 62)]
    words, _, _ = pretransformed(lines, [argb(1, 0, 1)] * 6)
    dev.DrawPrimitiveUP(d3d9.D3DPT_LINELIST, 3, words, stride)
    strip = [(10.5, 60.5), (20.5, 30.5), (50.5, 25.5), (58.5, 50.5)]
    words, _, _ = pretransformed(strip, [argb(0, 1, 0)] * 4)
    dev.DrawPrimitiveUP(d3d9.D3DPT_LINESTRIP, 3, words, stride)
    dev.dump("points_lines")


@scene(64, 64)
def pixel_centres(dev: ScriptDevice) -> None:
    """D3D9 pixel centres are integers: a quad from 10.5 to 20.5 covers pixels 11..20; top-left fill rule."""
    unlit_two_sided(dev)
    clear(dev, 0xFF000000)
    quad(dev, 10.5, 10.5, 20.5, 20.5, [argb(1, 1, 1)] * 4)
    quad(dev, 30, 10, 40, 20, [argb(1, 0, 0)] * 4)
    quad(dev, 44.25, 10.75, 52.75, 19.25, [argb(0, 1, 0)] * 4)
    # Four quads sharing edges at a pixel centre: each pixel is drawn by exactly one (top-left rule).
    quad(dev, 10, 30, 20, 40, [argb(1, 0, 0)] * 4)
    quad(dev, 20, 30, 30, 40, [argb(0, 1, 0)] * 4)
    quad(dev, 10, 40, 20, 50, [argb(0, 0, 1)] * 4)
    quad(dev, 20, 40, 30, 50, [argb(1, 1, 0)] * 4)
    # Triangles sharing a diagonal edge.
    cyan, magenta = argb(0, 1, 1), argb(1, 0, 1)
    words, fvf, stride = pretransformed([(36, 30), (60, 30), (36, 54), (60, 54)], [cyan, cyan, cyan, magenta])
    dev.SetRenderState(d3d9.D3DRS_SHADEMODE, d3d9.D3DSHADE_FLAT)
    dev.DrawPrimitiveUP(d3d9.D3DPT_TRIANGLESTRIP, 2, words, stride)
    dev.SetRenderState(d3d9.D3DRS_SHADEMODE, d3d9.D3DSHADE_GOURAUD)
    # A transformed quad through identity matrices: clip [-0.5, 0.5] covers screen 16..48 minus half a pixel.
    corners = [(-0.5, -0.75, 0.5), (-0.5, -0.6, 0.5), (0.5, -0.75, 0.5), (0.5, -0.6, 0.5)]
    words, fvf, stride = pack_vertices(corners, diffuse=[argb(1, 0.5, 0)] * 4)
    dev.SetFVF(fvf)
    dev.DrawPrimitiveUP(d3d9.D3DPT_TRIANGLESTRIP, 2, words, stride)
    dev.dump("quads")


def _blend(dev: ScriptDevice, source: int, destination: int, operation: int) -> None:
    dev.SetRenderState(d3d9.D3DRS_ALPHABLENDENABLE, d3d9.TRUE)
    dev.SetRenderState(d3d9.D3DRS_SRCBLEND, source)
    dev.SetRenderState(d3d9.D3DRS_DESTBLEND, destination)
    dev.SetRenderState(d3d9.D3DRS_BLENDOP, operation)


@scene(64, 64)
def blend_and_masks(dev: ScriptDevice) -> None:
    """Alpha blending (factors and ops), separate alpha off, alpha test, and COLORWRITEENABLE."""
    unlit_two_sided(dev)

    def background() -> None:
        clear(dev, 0xFF204080)
        quad(dev, 0, 0, 64, 32, [argb(0.9, 0.1, 0.1)] * 4)

    # SRCALPHA / INVSRCALPHA with an alpha gradient, then ONE / ONE (additive), then REVSUBTRACT
    for name, src, dst, op in (
        ("alpha", d3d9.D3DBLEND_SRCALPHA, d3d9.D3DBLEND_INVSRCALPHA, d3d9.D3DBLENDOP_ADD),
        ("additive", d3d9.D3DBLEND_ONE, d3d9.D3DBLEND_ONE, d3d9.D3DBLENDOP_ADD),
        ("revsubtract", d3d9.D3DBLEND_ONE, d3d9.D3DBLEND_ONE, d3d9.D3DBLENDOP_REVSUBTRACT),
        ("destcolor", d3d9.D3DBLEND_DESTCOLOR, d3d9.D3DBLEND_ZERO, d3d9.D3DBLENDOP_ADD),
    ):
        background()
        _blend(dev, src, dst, op)
        green = [argb(0.2, 0.9, 0.3, alpha) for alpha in (0.0, 1.0, 0.25, 0.75)]
        quad(dev, 8, 8, 56, 56, green)
        dev.SetRenderState(d3d9.D3DRS_ALPHABLENDENABLE, d3d9.FALSE)
        dev.SetRenderState(d3d9.D3DRS_BLENDOP, d3d9.D3DBLENDOP_ADD)
        dev.dump(name)
    # alpha test: GREATER than 0x80 keeps the right half of an alpha ramp
    background()
    dev.SetRenderState(d3d9.D3DRS_ALPHATESTENABLE, d3d9.TRUE)
    dev.SetRenderState(d3d9.D3DRS_ALPHAREF, 0x80)
    dev.SetRenderState(d3d9.D3DRS_ALPHAFUNC, d3d9.D3DCMP_GREATER)
    quad(dev, 8, 8, 56, 56, [argb(1, 1, 0, alpha) for alpha in (0.0, 1.0, 0.0, 1.0)])
    dev.SetRenderState(d3d9.D3DRS_ALPHATESTENABLE, d3d9.FALSE)
    dev.dump("alpha_test")
    # COLORWRITEENABLE: red and blue only
    background()
    red, green = d3d9.D3DCOLORWRITEENABLE_RED, d3d9.D3DCOLORWRITEENABLE_GREEN
    blue, alpha = d3d9.D3DCOLORWRITEENABLE_BLUE, d3d9.D3DCOLORWRITEENABLE_ALPHA
    dev.SetRenderState(d3d9.D3DRS_COLORWRITEENABLE, red | blue)
    quad(dev, 8, 8, 56, 56, [argb(1, 1, 1)] * 4)
    dev.SetRenderState(d3d9.D3DRS_COLORWRITEENABLE, red | green | blue | alpha)
    dev.dump("color_write")


def _depth_defaults(dev: ScriptDevice) -> None:
    dev.SetRenderState(d3d9.D3DRS_ZENABLE, d3d9.D3DZB_TRUE)
    dev.SetRenderState(d3d9.D3DRS_ZWRITEENABLE, d3d9.TRUE)
    dev.SetRenderState(d3d9.D3DRS_ZFUNC, d3d9.D3DCMP_LESSEQUAL)


@scene(64, 64)
def zbuffer(dev: ScriptDevice) -> None:
    """ZENABLE, ZWRITEENABLE and ZFUNC with two intersecting triangles and a coplanar redraw."""
    unlit_two_sided(dev)
    sloped = [(4, 8, 0.2), (60, 8, 0.8), (4, 56, 0.2), (60, 56, 0.8)]  # depth 0.2 left, 0.8 right
    red = pack_vertices(sloped, diffuse=[argb(1, 0, 0)] * 4, rhw=True)
    green = pack_vertices([(4, 4, 0.8), (60, 4, 0.2), (32, 60, 0.5)], diffuse=[argb(0, 1, 0)] * 3, rhw=True)
    blue = pack_vertices(sloped, diffuse=[argb(0, 0, 1)] * 4, rhw=True)

    def draw_red_and_green() -> None:
        dev.SetFVF(red[1])
        dev.DrawPrimitiveUP(d3d9.D3DPT_TRIANGLESTRIP, 2, red[0], red[2])
        dev.DrawPrimitiveUP(d3d9.D3DPT_TRIANGLELIST, 1, green[0], green[2])

    cases = (
        ("lessequal", d3d9.D3DZB_TRUE, d3d9.TRUE, d3d9.D3DCMP_LESSEQUAL),
        ("disabled", d3d9.D3DZB_FALSE, d3d9.TRUE, d3d9.D3DCMP_LESSEQUAL),
        ("less", d3d9.D3DZB_TRUE, d3d9.TRUE, d3d9.D3DCMP_LESS),
        ("greater", d3d9.D3DZB_TRUE, d3d9.TRUE, d3d9.D3DCMP_GREATER),
        ("always", d3d9.D3DZB_TRUE, d3d9.TRUE, d3d9.D3DCMP_ALWAYS),
        ("never", d3d9.D3DZB_TRUE, d3d9.TRUE, d3d9.D3DCMP_NEVER),
        ("notequal", d3d9.D3DZB_TRUE, d3d9.TRUE, d3d9.D3DCMP_NOTEQUAL),
        ("zwrite_off", d3d9.D3DZB_TRUE, d3d9.FALSE, d3d9.D3DCMP_LESSEQUAL),
    )
    for label, zenable, zwrite, func in cases:
        _depth_defaults(dev)
        clear(dev, 0xFF000000, 0.6 if func == d3d9.D3DCMP_GREATER else 1.0)
        dev.SetRenderState(d3d9.D3DRS_ZENABLE, zenable)
        dev.SetRenderState(d3d9.D3DRS_ZWRITEENABLE, zwrite)
        dev.SetRenderState(d3d9.D3DRS_ZFUNC, func)
        draw_red_and_green()
        dev.dump(label)
    # Coplanar redraw: EQUAL passes everywhere the first draw wrote, LESS nowhere.
    for label, func in (
        ("equal_redraw", d3d9.D3DCMP_EQUAL),
        ("less_redraw", d3d9.D3DCMP_LESS),
        ("greaterequal_redraw", d3d9.D3DCMP_GREATEREQUAL),
    ):
        _depth_defaults(dev)
        clear(dev, 0xFF000000)
        draw_red_and_green()
        dev.SetRenderState(d3d9.D3DRS_ZFUNC, func)
        dev.DrawPrimitiveUP(d3d9.D3DPT_TRIANGLESTRIP, 2, blue[0], blue[2])
        dev.dump(label)
