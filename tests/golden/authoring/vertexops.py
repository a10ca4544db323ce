"""Golden scenes of the vertex pipeline's issue-13 part: user clip planes and D3DRS_CLIPPING, point sizes,
point scaling and sprites, vertex blending."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

import d3d9emu.constants as d3d9
from d3d9emu.constants import F2DW
from d3d9emu.scene import ScriptDevice
from d3d9emu.scene.kit import make_light, make_material, pack_vertices

from .common import BLACK, WHITE, argb, clear
from .registry import scene


def _unlit(dev: ScriptDevice) -> None:
    dev.SetRenderState(d3d9.D3DRS_LIGHTING, d3d9.FALSE)
    dev.SetRenderState(d3d9.D3DRS_CULLMODE, d3d9.D3DCULL_NONE)


def _translation(x: float = 0.0, y: float = 0.0, z: float = 0.0) -> np.ndarray:
    m = np.eye(4)
    m[3, :3] = x, y, z
    return m


def _gradient_quad(dev: ScriptDevice, z: float = 0.5, extent: float = 1.0) -> None:
    """A quad over the viewport (x, y in -extent..extent) with a colour per corner."""
    e = extent
    colors = [argb(1, 0, 0), argb(0, 1, 0), argb(0, 0, 1), argb(1, 1, 1)]
    words, fvf, stride = pack_vertices([(-e, -e, z), (-e, e, z), (e, -e, z), (e, e, z)], diffuse=colors)
    dev.SetFVF(fvf)
    dev.DrawPrimitiveUP(d3d9.D3DPT_TRIANGLESTRIP, 2, words, stride)


@scene(32, 32)
def clip_planes(dev: ScriptDevice) -> None:
    """User clip planes in world space (under world, view and projection transforms), several at once,
    pretransformed vertices and D3DRS_CLIPPING FALSE (the planes do not clip)."""
    _unlit(dev)
    dev.SetClipPlane(0, [0.0, 1.0, 0.0, 0.0])
    dev.SetRenderState(d3d9.D3DRS_CLIPPLANEENABLE, d3d9.D3DCLIPPLANE0)
    clear(dev, 0xFF000000)
    _gradient_quad(dev)
    dev.dump("identity")
    for label, state in (("view", d3d9.D3DTS_VIEW), ("projection", d3d9.D3DTS_PROJECTION),
                         ("world", d3d9.D3DTS_WORLD)):
        clear(dev, 0xFF000000)
        dev.SetTransform(state, _translation(y=-0.5))
        _gradient_quad(dev)
        dev.SetTransform(state, np.eye(4))
        dev.dump(label)
    # the plane is set under another view: the view of the draw applies
    clear(dev, 0xFF000000)
    dev.SetTransform(d3d9.D3DTS_VIEW, _translation(y=-0.5))
    dev.SetClipPlane(0, [0.0, 1.0, 0.0, 0.0])
    dev.SetTransform(d3d9.D3DTS_VIEW, np.eye(4))
    _gradient_quad(dev)
    dev.dump("set_under_other_view")
    # three planes: a slanted one, x <= 0.5 and a disabled one that would clip everything
    dev.SetClipPlane(1, [1.0, 1.0, 0.0, 0.25])
    dev.SetClipPlane(2, [-1.0, 0.0, 0.0, 0.5])
    dev.SetClipPlane(4, [0.0, 0.0, 0.0, -1.0])
    dev.SetRenderState(d3d9.D3DRS_CLIPPLANEENABLE, d3d9.D3DCLIPPLANE1 | d3d9.D3DCLIPPLANE2)
    clear(dev, 0xFF000000)
    _gradient_quad(dev)
    dev.dump("two_planes")
    # a line strip and points are clipped too
    dev.SetRenderState(d3d9.D3DRS_CLIPPLANEENABLE, d3d9.D3DCLIPPLANE0)
    clear(dev, 0xFF000000)
    strip = [(-0.9, -0.9, 0.5), (0.9, 0.8, 0.5), (-0.5, 0.9, 0.5), (0.3, -0.95, 0.5)]
    words, fvf, stride = pack_vertices(strip, diffuse=[argb(1, 1, 0)] * 4)
    dev.SetFVF(fvf)
    dev.DrawPrimitiveUP(d3d9.D3DPT_LINESTRIP, 3, words, stride)
    dots = [(x, y, 0.5) for x in (-0.7, -0.2, 0.3, 0.8) for y in (-0.6, -0.1, 0.4, 0.9)]
    words, fvf, stride = pack_vertices(dots, diffuse=[argb(0, 1, 1)] * len(dots))
    dev.DrawPrimitiveUP(d3d9.D3DPT_POINTLIST, len(dots), words, stride)
    dev.dump("lines_points")
    # pretransformed vertices are not clipped by user planes
    clear(dev, 0xFF000000)
    corners = [(0, 0), (32, 0), (0, 32), (32, 32)]
    words, fvf, stride = pack_vertices([(x, y, 0.5) for x, y in corners], diffuse=[WHITE_ARGB] * 4, rhw=True)
    dev.SetFVF(fvf)
    dev.DrawPrimitiveUP(d3d9.D3DPT_TRIANGLESTRIP, 2, words, stride)
    dev.dump("pretransformed")
    # D3DRS_CLIPPING FALSE: the planes do not clip
    dev.SetRenderState(d3d9.D3DRS_CLIPPING, d3d9.FALSE)
    clear(dev, 0xFF000000)
    _gradient_quad(dev)
    dev.dump("clipping_false")


WHITE_ARGB = argb(1, 1, 1)


def _points(dev: ScriptDevice, positions: Sequence[Sequence[float]], color: int = WHITE_ARGB,
            rhw: bool = False, psize: Sequence[float] | None = None, texcoords: bool = False) -> None:
    """A point list of XYZ (or XYZRHW) points, a D3DFVF_PSIZE each if given, one diffuse colour."""
    pos = np.asarray(positions, dtype=np.float32)
    if rhw and pos.shape[1] == 3:
        pos = np.column_stack([pos, np.ones(len(pos), np.float32)])
    columns = [pos.view(np.uint32)]
    fvf = d3d9.D3DFVF_XYZRHW if rhw else d3d9.D3DFVF_XYZ
    if psize is not None:
        fvf |= d3d9.D3DFVF_PSIZE
        columns.append(np.asarray(psize, np.float32).reshape(-1, 1).view(np.uint32))
    fvf |= d3d9.D3DFVF_DIFFUSE
    columns.append(np.full((len(pos), 1), color, np.uint32))
    if texcoords:
        fvf |= d3d9.D3DFVF_TEX1
        columns.append(np.full((len(pos), 2), 0.9, np.float32).view(np.uint32))
    words = np.ascontiguousarray(np.concatenate(columns, axis=1))
    dev.SetFVF(fvf)
    dev.DrawPrimitiveUP(d3d9.D3DPT_POINTLIST, len(pos), words, 4 * words.shape[1])


def _rs_float(dev: ScriptDevice, state: int, value: float) -> None:
    dev.SetRenderState(state, F2DW(value))


@scene(32, 32)
def points(dev: ScriptDevice) -> None:
    """Point sizes 1 to 5 and 2.5 at integer, half and quarter pixel positions; centres outside the
    viewport draw nothing."""
    _unlit(dev)
    positions = [(5, 5), (15.5, 5), (25.25, 5.75), (5, 15.5), (15.5, 15.5), (25.4, 15.6), (5, 25), (15, 25),
                 (25, 25)]
    for size in (1.0, 2.0, 3.0, 4.0, 5.0, 2.5):
        clear(dev, 0xFF000000)
        _rs_float(dev, d3d9.D3DRS_POINTSIZE, size)
        _points(dev, [(x, y, 0.5) for x, y in positions], rhw=True)
        _points(dev, [(0, 31, 0.5), (31, 31, 0.5), (-1, 20, 0.5)], argb(1, 0, 0), rhw=True)
        dev.dump(f"size_{str(size).replace('.', '_')}")


# Each of the following starts on a device of its own: Wine's d3d9 keeps drawing later points one pixel
# wide after some sequences of point-size changes (seen on the oracle; Windows has no such state leak).
@scene(32, 32)
def point_psize(dev: ScriptDevice) -> None:
    """D3DFVF_PSIZE: pretransformed points in pixels, an XYZ point unscaled."""
    _unlit(dev)
    clear(dev, 0xFF000000)
    _points(dev, [(10, 10, 0.5), (20, 20, 0.5)], rhw=True, psize=[3.0, 6.0])
    dev.dump("rhw")
    clear(dev, 0xFF000000)
    _points(dev, [(0.5, -0.5, 0.5)], argb(0, 1, 0), psize=[4.0])
    dev.dump("xyz")


@scene(32, 32)
def point_clamp(dev: ScriptDevice) -> None:
    """D3DRS_POINTSIZE_MAX and POINTSIZE_MIN clamp the size."""
    _unlit(dev)
    _rs_float(dev, d3d9.D3DRS_POINTSIZE, 10.0)
    _rs_float(dev, d3d9.D3DRS_POINTSIZE_MAX, 6.0)
    clear(dev, 0xFF000000)
    _points(dev, [(0.0, 0.0, 0.5)])
    dev.dump("max_6")


@scene(32, 32)
def point_min(dev: ScriptDevice) -> None:
    """D3DRS_POINTSIZE_MIN raises a size 1 point to 4."""
    _unlit(dev)
    _rs_float(dev, d3d9.D3DRS_POINTSIZE_MIN, 4.0)
    clear(dev, 0xFF000000)
    _points(dev, [(0.0, 0.0, 0.5)])
    dev.dump("min_4")


@scene(32, 32)
def point_scale(dev: ScriptDevice) -> None:
    """POINTSCALEENABLE: Vh * S * sqrt(1 / (A + B De + C De^2)) at De = 2/3 and sqrt(0.75) with C = 1."""
    _unlit(dev)
    dev.SetRenderState(d3d9.D3DRS_POINTSCALEENABLE, d3d9.TRUE)
    _rs_float(dev, d3d9.D3DRS_POINTSCALE_A, 0.0)
    _rs_float(dev, d3d9.D3DRS_POINTSCALE_C, 1.0)
    _rs_float(dev, d3d9.D3DRS_POINTSIZE, 0.25)
    clear(dev, 0xFF000000)
    _points(dev, [(0.0, 0.0, 2.0 / 3.0)])
    dev.dump("c")
    clear(dev, 0xFF000000)
    _points(dev, [(0.5, 0.5, 0.5)], argb(1, 1, 0))
    dev.dump("c_far")


@scene(32, 32)
def point_scale_ab(dev: ScriptDevice) -> None:
    """POINTSCALEENABLE with A = 1, B = 2, C = 0 at De = 1."""
    _unlit(dev)
    dev.SetRenderState(d3d9.D3DRS_POINTSCALEENABLE, d3d9.TRUE)
    _rs_float(dev, d3d9.D3DRS_POINTSCALE_A, 1.0)
    _rs_float(dev, d3d9.D3DRS_POINTSCALE_B, 2.0)
    _rs_float(dev, d3d9.D3DRS_POINTSIZE, 0.5)
    clear(dev, 0xFF000000)
    _points(dev, [(0.0, 0.0, 1.0)])
    # Not captured: Wine scales D3DRS_POINTSIZE where the vertex has a D3DFVF_PSIZE (the oracle draws a
    # per-vertex size 0.75 as 0.5); D3D9 scales the vertex's size ("Point Sprites" page: Si is "either
    # per-vertex or the value of the D3DRS_POINTSIZE render state"): tests/test_points.py checks it.
    dev.dump("ab")


@scene(32, 32)
def point_sprites(dev: ScriptDevice) -> None:
    """POINTSPRITEENABLE: a 2x2 texture over an 8-pixel sprite, (0, 0) at its top left, whatever the
    vertex's own coordinates; without sprites the vertex's coordinates colour the whole point."""
    _unlit(dev)
    texture = dev.CreateTexture(2, 2, 1, 0, d3d9.D3DFMT_A8R8G8B8, d3d9.D3DPOOL_MANAGED, None)
    locked = texture.LockRect(0, None, 0)
    locked.pBits[0, :8] = [0, 0, 255, 255, 0, 255, 0, 255]  # red, green (B, G, R, A)
    locked.pBits[1, :8] = [255, 0, 0, 255, 255, 255, 255, 255]  # blue, white
    texture.UnlockRect(0)
    dev.SetTexture(0, texture)
    dev.SetTextureStageState(0, d3d9.D3DTSS_COLOROP, d3d9.D3DTOP_SELECTARG1)
    dev.SetRenderState(d3d9.D3DRS_POINTSPRITEENABLE, d3d9.TRUE)
    _rs_float(dev, d3d9.D3DRS_POINTSIZE, 8.0)
    clear(dev, 0xFF000000)
    _points(dev, [(8, 8, 0.5)], rhw=True)
    _points(dev, [(22.5, 9.5, 0.5)], rhw=True, texcoords=True)
    _rs_float(dev, d3d9.D3DRS_POINTSIZE, 11.0)
    _points(dev, [(9.25, 22.75, 0.5)], rhw=True)
    dev.dump("sprite")
    # triangles are not sprites
    clear(dev, 0xFF000000)
    words, fvf, stride = pack_vertices([(-1, -1, 0.5), (-1, 1, 0.5), (1, -1, 0.5)], diffuse=[WHITE_ARGB] * 3,
                                       texcoords=[[(0.0, 1.0), (0.0, 0.0), (1.0, 1.0)]])
    dev.SetFVF(fvf)
    dev.DrawPrimitiveUP(d3d9.D3DPT_TRIANGLELIST, 1, words, stride)
    dev.SetRenderState(d3d9.D3DRS_POINTSPRITEENABLE, d3d9.FALSE)
    _points(dev, [(24, 24, 0.5)], rhw=True, texcoords=True)
    dev.dump("no_sprite")


def _blend_quad(dev: ScriptDevice, weights: Sequence[Sequence[float]], fvf: int,
                normal: bool = False, extent: float = 0.5) -> None:
    """A quad (x, y in -extent..extent) of XYZBn vertices, the betas given per corner."""
    e = extent
    rows = []
    for (x, y), betas in zip([(-e, -e), (-e, e), (e, -e), (e, e)], weights, strict=True):
        row = [F2DW(x), F2DW(y), F2DW(0.5)] + [F2DW(b) if isinstance(b, float) else b for b in betas]
        if normal:
            row += [F2DW(0.0), F2DW(0.0), F2DW(-1.0)]
        rows.append(row + [WHITE_ARGB])
    words = np.array(rows, dtype=np.uint32)
    dev.SetFVF(fvf)
    dev.DrawPrimitiveUP(d3d9.D3DPT_TRIANGLESTRIP, 2, words, 4 * words.shape[1])


@scene(32, 32)
def vertex_blend(dev: ScriptDevice) -> None:
    """VERTEXBLEND DISABLE, 0WEIGHTS, 1WEIGHTS (weights 1, 0, 0.25 and per corner), 3WEIGHTS and 2WEIGHTS
    with XYZB3 (the last weight 1 - the others), and blended normals lit by a directional light."""
    _unlit(dev)
    for index, matrix in enumerate((_translation(x=-0.5), _translation(x=0.5), _translation(y=0.5),
                                    _translation(y=-0.5))):
        dev.SetTransform(d3d9.D3DTS_WORLD + index, matrix)
    b1 = d3d9.D3DFVF_XYZB1 | d3d9.D3DFVF_DIFFUSE
    b3 = d3d9.D3DFVF_XYZB3 | d3d9.D3DFVF_DIFFUSE
    cases = (
        ("disable", d3d9.D3DVBF_DISABLE, [(1.0,)] * 4, b1),
        ("weights0", d3d9.D3DVBF_0WEIGHTS, [(0.0,)] * 4, b1),
        ("one_w1", d3d9.D3DVBF_1WEIGHTS, [(1.0,)] * 4, b1),
        ("one_w0", d3d9.D3DVBF_1WEIGHTS, [(0.0,)] * 4, b1),
        ("one_w25", d3d9.D3DVBF_1WEIGHTS, [(0.25,)] * 4, b1),
        ("one_mixed", d3d9.D3DVBF_1WEIGHTS, [(1.0,), (1.0,), (0.0,), (0.0,)], b1),
        ("three", d3d9.D3DVBF_3WEIGHTS, [(0.0, 0.0, 0.5)] * 4, b3),
        ("two_of_three", d3d9.D3DVBF_2WEIGHTS, [(0.0, 0.5, 0.5)] * 4, b3),
    )
    for label, blend, weights, fvf in cases:
        dev.SetRenderState(d3d9.D3DRS_VERTEXBLEND, blend)
        clear(dev, 0xFF000000)
        _blend_quad(dev, weights, fvf)
        dev.dump(label)
    # normals: world 0 turns the normal away from the light, world 1 keeps it; the light sees the mix
    dev.SetRenderState(d3d9.D3DRS_LIGHTING, d3d9.TRUE)
    dev.SetRenderState(d3d9.D3DRS_VERTEXBLEND, d3d9.D3DVBF_1WEIGHTS)
    dev.SetMaterial(make_material(WHITE, BLACK, BLACK, BLACK, 0))
    dev.SetLight(0, make_light(d3d9.D3DLIGHT_DIRECTIONAL, diffuse=WHITE, direction=(0, 0, 1)))
    dev.LightEnable(0, d3d9.TRUE)
    angle = np.pi / 3
    turn = np.eye(4)
    turn[0, 0] = turn[2, 2] = np.cos(angle)
    turn[0, 2], turn[2, 0] = np.sin(angle), -np.sin(angle)
    dev.SetTransform(d3d9.D3DTS_WORLD, turn @ _translation(z=0.0))
    dev.SetTransform(d3d9.D3DTS_WORLD1, np.eye(4))
    clear(dev, 0xFF000000)
    fvf = d3d9.D3DFVF_XYZB1 | d3d9.D3DFVF_NORMAL | d3d9.D3DFVF_DIFFUSE
    _blend_quad(dev, [(0.0,), (1.0,), (0.5,), (0.25,)], fvf, normal=True, extent=0.8)
    dev.dump("lit_normals")
