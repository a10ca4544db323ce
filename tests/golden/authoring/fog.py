"""Golden scenes of fog: vertex and table fog over a receding ground, the specular alpha as the fog
factor, and FOGSTART == FOGEND."""

from __future__ import annotations

import numpy as np

import d3d9emu.constants as d3d9
from d3d9emu.d3dx.math import D3DXMatrixOrthoLH
from d3d9emu.scene import ScriptDevice
from d3d9emu.scene.kit import draw_triangles, grid, make_light, make_material, pack_vertices

from .common import BLACK, WHITE, argb, clear, draw_grid, gradient_colors, perspective
from .registry import scene


def _ground(dev: ScriptDevice, lit: bool = False) -> None:
    """A ground plane y = 0 receding from the camera (x -6..6, z -2..22), coloured per vertex."""
    points, indices = grid(16, -6, 6, -2, 22)
    positions = np.column_stack([points[:, 0], np.zeros(len(points)), points[:, 1]])
    normals = np.tile([0.0, 1.0, 0.0], (len(points), 1)) if lit else None
    # A light ground with a little variation, so the fog colour shows.
    colors = gradient_colors(points, scale=0.3) + argb(0.6, 0.5, 0.1, 0.0)
    draw_triangles(dev, positions, indices, normals, colors)


def _fogged_unlit(dev: ScriptDevice, color: int) -> None:
    """Unlit, two-sided, fog on in ``color``."""
    dev.SetRenderState(d3d9.D3DRS_LIGHTING, d3d9.FALSE)
    dev.SetRenderState(d3d9.D3DRS_CULLMODE, d3d9.D3DCULL_NONE)
    dev.SetRenderState(d3d9.D3DRS_FOGENABLE, d3d9.TRUE)
    dev.SetRenderState(d3d9.D3DRS_FOGCOLOR, color)


def _fog_camera(dev: ScriptDevice) -> None:
    perspective(dev, eye=(0, 2.0, -4.0), at=(0, 0, 6), near=0.5, far=40)


def _linear_fog_from(dev: ScriptDevice, color: int, start: float, end: float) -> None:
    """The fog camera, unlit, fog in ``color`` from ``start`` to ``end``."""
    _fog_camera(dev)
    _fogged_unlit(dev, color)
    dev.SetRenderState(d3d9.D3DRS_FOGSTART, d3d9.F2DW(start))
    dev.SetRenderState(d3d9.D3DRS_FOGEND, d3d9.F2DW(end))


@scene(96, 96)
def fog_vertex(dev: ScriptDevice) -> None:
    """Vertex fog LINEAR / EXP / EXP2 from view-space depth, and RANGEFOGENABLE (distance)."""
    # D3D9 interpolates per-vertex fog factors, Wine evaluates the formula per pixel from the
    # interpolated distance: the same for LINEAR (scene fog_crossing), not for EXP and EXP2, whose
    # factors here change little across each small triangle.
    _linear_fog_from(dev, 0xFF3050C0, 1.0, 30.0)
    for label, mode, density, rangefog in (
        ("linear", d3d9.D3DFOG_LINEAR, 0.0, d3d9.FALSE),
        ("linear_range", d3d9.D3DFOG_LINEAR, 0.0, d3d9.TRUE),
        ("exp", d3d9.D3DFOG_EXP, 0.12, d3d9.FALSE),
        ("exp2", d3d9.D3DFOG_EXP2, 0.09, d3d9.FALSE),
        ("exp2_range", d3d9.D3DFOG_EXP2, 0.09, d3d9.TRUE),
    ):
        clear(dev, 0xFF000000)
        dev.SetRenderState(d3d9.D3DRS_FOGVERTEXMODE, mode)
        dev.SetRenderState(d3d9.D3DRS_RANGEFOGENABLE, rangefog)
        if density:
            dev.SetRenderState(d3d9.D3DRS_FOGDENSITY, d3d9.F2DW(density))
        _ground(dev)
        dev.dump(label)
    clear(dev, 0xFF000000)
    dev.SetRenderState(d3d9.D3DRS_FOGVERTEXMODE, d3d9.D3DFOG_LINEAR)
    dev.SetRenderState(d3d9.D3DRS_RANGEFOGENABLE, d3d9.FALSE)
    dev.SetRenderState(d3d9.D3DRS_SHADEMODE, d3d9.D3DSHADE_FLAT)  # flat colours, interpolated fog factors
    _ground(dev)
    dev.dump("linear_flat")
    dev.SetRenderState(d3d9.D3DRS_SHADEMODE, d3d9.D3DSHADE_GOURAUD)
    clear(dev, 0xFF000000)
    dev.SetRenderState(d3d9.D3DRS_LIGHTING, d3d9.TRUE)
    dev.SetMaterial(make_material((0.9, 0.9, 0.9, 1), (0.3, 0.3, 0.3, 1), BLACK, BLACK, 0))
    dev.SetRenderState(d3d9.D3DRS_AMBIENT, 0xFF303030)
    dev.SetLight(0, make_light(d3d9.D3DLIGHT_DIRECTIONAL, diffuse=(1, 0.9, 0.8, 1), direction=(0.3, -1, 0.5)))
    dev.LightEnable(0, d3d9.TRUE)
    _ground(dev, lit=True)
    dev.dump("linear_lit")


def _table_fog(dev: ScriptDevice, label: str, mode: int, start: float, end: float, density: float) -> None:
    clear(dev, 0xFF000000)
    dev.SetRenderState(d3d9.D3DRS_FOGTABLEMODE, mode)
    dev.SetRenderState(d3d9.D3DRS_FOGSTART, d3d9.F2DW(start))
    dev.SetRenderState(d3d9.D3DRS_FOGEND, d3d9.F2DW(end))
    dev.SetRenderState(d3d9.D3DRS_FOGDENSITY, d3d9.F2DW(density))
    _ground(dev)
    dev.dump(label)


@scene(96, 96)
def fog_table(dev: ScriptDevice) -> None:
    """Table (pixel) fog LINEAR / EXP / EXP2: eye depth w with a perspective projection, z with ortho."""
    _fogged_unlit(dev, 0xFF30A0C0)
    _fog_camera(dev)
    _table_fog(dev, "linear", d3d9.D3DFOG_LINEAR, 1.0, 18.0, 1.0)
    _table_fog(dev, "exp", d3d9.D3DFOG_EXP, 0.0, 1.0, 0.12)
    _table_fog(dev, "exp2", d3d9.D3DFOG_EXP2, 0.0, 1.0, 0.09)
    # Orthographic: the projection's fourth column is (0, 0, 0, 1), so table fog takes z in [0, 1].
    dev.SetTransform(d3d9.D3DTS_PROJECTION, D3DXMatrixOrthoLH(14, 14, 0.5, 30))
    _table_fog(dev, "ortho_linear", d3d9.D3DFOG_LINEAR, 0.1, 0.7, 1.0)
    _table_fog(dev, "ortho_exp", d3d9.D3DFOG_EXP, 0.0, 1.0, 2.0)
    _table_fog(dev, "ortho_exp2", d3d9.D3DFOG_EXP2, 0.0, 1.0, 2.0)
    clear(dev, 0xFF000000)
    dev.SetRenderState(d3d9.D3DRS_FOGTABLEMODE, d3d9.D3DFOG_LINEAR)
    dev.SetRenderState(d3d9.D3DRS_FOGVERTEXMODE, d3d9.D3DFOG_EXP)
    dev.SetRenderState(d3d9.D3DRS_FOGSTART, d3d9.F2DW(0.1))
    dev.SetRenderState(d3d9.D3DRS_FOGEND, d3d9.F2DW(0.7))
    _ground(dev)
    dev.dump("table_over_vertex")
    # Table fog on pretransformed vertices under an identity projection: scene fog_crossing. Not
    # captured: under a perspective projection, where Windows takes w (DXVK) and Wine z.


@scene(96, 96)
def fog_crossing(dev: ScriptDevice) -> None:
    """Linear vertex fog across FOGSTART and FOGEND, and table fog of pretransformed vertices from z."""
    # D3D9 interpolates the per-vertex factor unclamped and clamps per pixel; Wine evaluates linear fog
    # per pixel from the interpolated distance, which gives the same. A per-vertex clamp would bend
    # the ramp inside each triangle that crosses FOGSTART or FOGEND.
    _linear_fog_from(dev, 0xFF3050C0, 4.0, 12.0)
    dev.SetRenderState(d3d9.D3DRS_FOGVERTEXMODE, d3d9.D3DFOG_LINEAR)
    for label, rangefog, start, end in (
        ("linear", d3d9.FALSE, 4.0, 12.0),
        ("linear_range", d3d9.TRUE, 4.0, 12.0),
        ("reversed", d3d9.FALSE, 12.0, 4.0),
    ):
        clear(dev, 0xFF000000)
        dev.SetRenderState(d3d9.D3DRS_RANGEFOGENABLE, rangefog)
        dev.SetRenderState(d3d9.D3DRS_FOGSTART, d3d9.F2DW(start))
        dev.SetRenderState(d3d9.D3DRS_FOGEND, d3d9.F2DW(end))
        _ground(dev)
        dev.dump(label)
    clear(dev, 0xFF000000)
    dev.SetRenderState(d3d9.D3DRS_RANGEFOGENABLE, d3d9.FALSE)
    dev.SetRenderState(d3d9.D3DRS_FOGSTART, d3d9.F2DW(6.0))
    dev.SetRenderState(d3d9.D3DRS_FOGEND, d3d9.F2DW(14.0))
    corners = [(-8.0, 0.0, 1.0), (0.0, 0.0, 30.0), (8.0, 0.0, 1.0)]
    draw_triangles(dev, corners, np.array([0, 1, 2], np.uint16), diffuse=[argb(0.9, 0.75, 0.5)] * 3)
    dev.dump("one_triangle")
    # Pretransformed vertices, identity projection: table fog from z (0.2 on the left, 0.8 on the
    # right), not from w = 2, which would fog everything (visual.c test_table_fog_zw). One rhw for
    # all four: with rhw varying Wine interpolates z with perspective, d3d9emu linearly on screen as
    # the depth buffer does, and which of the two Windows does is not known here.
    clear(dev, 0xFF000000)
    dev.SetTransform(d3d9.D3DTS_PROJECTION, np.eye(4))
    dev.SetRenderState(d3d9.D3DRS_FOGVERTEXMODE, d3d9.D3DFOG_NONE)
    dev.SetRenderState(d3d9.D3DRS_FOGTABLEMODE, d3d9.D3DFOG_LINEAR)
    dev.SetRenderState(d3d9.D3DRS_FOGSTART, d3d9.F2DW(0.1))
    dev.SetRenderState(d3d9.D3DRS_FOGEND, d3d9.F2DW(0.9))
    words, fvf, stride = pack_vertices([(8, 8, 0.2, 0.5), (88, 8, 0.8, 0.5), (8, 88, 0.2, 0.5),
                                        (88, 88, 0.8, 0.5)], diffuse=[argb(0.9, 0.75, 0.5)] * 4, rhw=True)
    dev.SetFVF(fvf)
    dev.DrawPrimitiveUP(d3d9.D3DPT_TRIANGLESTRIP, 2, words, stride)
    dev.dump("pretransformed_table")


def _dim_gradient(points: np.ndarray) -> np.ndarray:
    return gradient_colors(points, scale=0.6)


def _alpha_ramp(points: np.ndarray) -> np.ndarray:
    """A faint specular colour whose alpha (the fog factor here) rises from 0 on the left to 1."""
    return gradient_colors(points, alpha=(points[:, 0] + 1) / 2, scale=0.15)


@scene(64, 64)
def fog_specular_alpha(dev: ScriptDevice) -> None:
    """Fog on with both fog modes NONE: the factor is the specular alpha; without a specular colour."""
    dev.SetRenderState(d3d9.D3DRS_LIGHTING, d3d9.FALSE)
    dev.SetRenderState(d3d9.D3DRS_FOGENABLE, d3d9.TRUE)
    dev.SetRenderState(d3d9.D3DRS_FOGCOLOR, 0xFFFF8000)
    for label, has_specular, spec_enable in (
        ("specular", True, d3d9.FALSE),
        ("specular_enabled", True, d3d9.TRUE),
        ("no_specular", False, d3d9.FALSE),
    ):
        clear(dev, 0xFF000000)
        dev.SetRenderState(d3d9.D3DRS_SPECULARENABLE, spec_enable)
        draw_grid(dev, 8, normals=None, diffuse=_dim_gradient, specular=_alpha_ramp if has_specular else None)
        dev.dump(label)
    clear(dev, 0xFF000000)
    dev.SetRenderState(d3d9.D3DRS_SPECULARENABLE, d3d9.FALSE)
    dev.SetRenderState(d3d9.D3DRS_SHADEMODE, d3d9.D3DSHADE_FLAT)
    draw_grid(dev, 4, normals=None, diffuse=_dim_gradient, specular=_alpha_ramp)
    dev.dump("flat")
    dev.SetRenderState(d3d9.D3DRS_SHADEMODE, d3d9.D3DSHADE_GOURAUD)
    clear(dev, 0xFF000000)
    dev.SetRenderState(d3d9.D3DRS_FOGVERTEXMODE, d3d9.D3DFOG_LINEAR)  # pretransformed: the specular alpha
    alphas = [0.0, 1.0, 0.5, 1.0]
    words, fvf, stride = pack_vertices([(8, 8, 0.5), (56, 8, 0.5), (8, 56, 0.5), (56, 56, 0.5)],
                                       diffuse=[argb(0, 0, 1)] * 4,
                                       specular=[argb(0, 0, 0, a) for a in alphas], rhw=True)
    dev.SetFVF(fvf)
    dev.SetRenderState(d3d9.D3DRS_CULLMODE, d3d9.D3DCULL_NONE)
    dev.DrawPrimitiveUP(d3d9.D3DPT_TRIANGLESTRIP, 2, words, stride)
    dev.dump("pretransformed")
    clear(dev, 0xFF000000)
    dev.SetRenderState(d3d9.D3DRS_FOGVERTEXMODE, d3d9.D3DFOG_NONE)
    dev.SetRenderState(d3d9.D3DRS_LIGHTING, d3d9.TRUE)
    dev.SetRenderState(d3d9.D3DRS_SPECULARENABLE, d3d9.TRUE)
    dev.SetMaterial(make_material((0.2, 0.8, 0.2, 1), BLACK, (0.5, 0.5, 0.5, 0.5), BLACK, 5))
    dev.SetLight(0, make_light(d3d9.D3DLIGHT_DIRECTIONAL, diffuse=WHITE, specular=WHITE, direction=(0, 0, 1)))
    dev.LightEnable(0, d3d9.TRUE)
    draw_grid(dev, 8, normals="dome")
    dev.dump("lit_material_specular_alpha")


@scene(64, 64)
def fog_start_equals_end(dev: ScriptDevice) -> None:
    """LINEAR fog with FOGSTART == FOGEND, vertex and table."""
    _linear_fog_from(dev, 0xFF80A0FF, 8.0, 8.0)
    clear(dev, 0xFF000000)
    dev.SetRenderState(d3d9.D3DRS_FOGVERTEXMODE, d3d9.D3DFOG_LINEAR)
    _ground(dev)
    dev.dump("vertex")
    clear(dev, 0xFF000000)
    dev.SetRenderState(d3d9.D3DRS_FOGVERTEXMODE, d3d9.D3DFOG_NONE)
    dev.SetRenderState(d3d9.D3DRS_FOGTABLEMODE, d3d9.D3DFOG_LINEAR)
    _ground(dev)
    dev.dump("table")
