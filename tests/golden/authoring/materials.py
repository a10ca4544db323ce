"""Golden scenes of what a surface is made of: specular (Wine's grid and a dome), the material sources,
unlit vertex colours, normals scaled by the world matrix and no normals at all."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

import d3d9emu.constants as d3d9
from d3d9emu.d3dx.math import D3DXMatrixScaling
from d3d9emu.scene import ScriptDevice
from d3d9emu.scene.kit import (
    dome_normals,
    draw_indexed,
    flat_normals,
    grid,
    make_light,
    make_material,
    pack_vertices,
)

from .common import BLACK, WHITE, clear, draw_grid, gradient_colors, identity
from .registry import scene

# Wine's test_specular_lighting (dlls/d3d9/tests/visual.c): the Windows-verified specular cases.
_SPEC_LIGHTS: dict[str, tuple[int, dict[str, Any]]] = {
    "directional": (d3d9.D3DLIGHT_DIRECTIONAL, dict(direction=(0, 0, 1))),
    "point": (d3d9.D3DLIGHT_POINT, dict(position=(0, 0, 0), range_=100, attenuation=(0, 0, 1))),
    "spot": (d3d9.D3DLIGHT_SPOT, dict(position=(0, 0, 0), direction=(0, 0, 1), range_=100, falloff=1,
                                      attenuation=(0, 0, 1), theta=math.pi / 12, phi=math.pi / 3)),
    "point_range": (d3d9.D3DLIGHT_POINT, dict(position=(0, 0, 0), range_=1.2, attenuation=(0, 0, 1))),
    "point_side": (d3d9.D3DLIGHT_POINT, dict(position=(-1.1, 0, 1.1), range_=100, attenuation=(0, 0, 1))),
}
# (light, LOCALVIEWER, Power)
SPECULAR_GRID_CASES = (
    *(("directional", local, 30.0) for local in (False, True)),
    *(("point", local, 30.0) for local in (False, True)),
    *(("spot", local, 30.0) for local in (False, True)),
    ("point_range", False, 30.0),
    ("point_side", True, 0.0),
    *((light, False, 0.0) for light in ("directional", "point", "spot", "point_range")),
)


def specular_grid_label(light: str, local: bool, power: float) -> str:
    return f"{light}_{'local' if local else 'nonlocal'}_p{int(power)}"


@scene(160, 120)
def specular_wine_grid(dev: ScriptDevice) -> None:
    """Wine's test_specular_lighting: a grid at z = 1 facing the viewer, identity matrices, specular only."""
    identity(dev)
    dev.SetRenderState(d3d9.D3DRS_ZENABLE, d3d9.D3DZB_FALSE)
    dev.SetRenderState(d3d9.D3DRS_SPECULARENABLE, d3d9.TRUE)
    points, indices = grid(4)
    vertices = pack_vertices(np.column_stack([points, np.ones(len(points))]), flat_normals(len(points)))
    for light, local, power in SPECULAR_GRID_CASES:
        clear(dev, 0xFF000000)
        dev.SetRenderState(d3d9.D3DRS_LOCALVIEWER, int(local))
        dev.SetMaterial(make_material(BLACK, BLACK, WHITE, BLACK, power))
        light_type, fields = _SPEC_LIGHTS[light]
        dev.SetLight(0, make_light(light_type, specular=(1, 1, 1, 0), **fields))
        dev.LightEnable(0, d3d9.TRUE)
        draw_indexed(dev, *vertices, indices)
        dev.dump(specular_grid_label(light, local, power))


@scene(96, 96)
def specular(dev: ScriptDevice) -> None:
    """Specular on a dome: LOCALVIEWER on/off, Power 0, 1, 10 and 200, a point light, SPECULARENABLE off."""
    dev.SetRenderState(d3d9.D3DRS_SPECULARENABLE, d3d9.TRUE)
    lights = {
        d3d9.D3DLIGHT_DIRECTIONAL: dict(direction=(-0.3, 0.3, 1)),
        d3d9.D3DLIGHT_POINT: dict(position=(0.3, 0.3, -0.4), range_=50, attenuation=(0.5, 0.5, 0)),
    }
    cases = (
        ("p10_local", True, 10.0, d3d9.D3DLIGHT_DIRECTIONAL),
        ("p10_nonlocal", False, 10.0, d3d9.D3DLIGHT_DIRECTIONAL),
        ("p0", True, 0.0, d3d9.D3DLIGHT_DIRECTIONAL),
        ("p1", True, 1.0, d3d9.D3DLIGHT_DIRECTIONAL),
        ("p200", True, 200.0, d3d9.D3DLIGHT_DIRECTIONAL),
        ("point_p20", True, 20.0, d3d9.D3DLIGHT_POINT),
        ("point_p20_nonlocal", False, 20.0, d3d9.D3DLIGHT_POINT),
    )
    for label, local, power, light_type in cases:
        clear(dev, 0xFF000020)
        dev.SetRenderState(d3d9.D3DRS_LOCALVIEWER, int(local))
        dev.SetMaterial(make_material((0.3, 0.3, 0.6, 1), BLACK, (1.0, 0.9, 0.5, 1), BLACK, power))
        grey = (0.6, 0.6, 0.6, 1)
        dev.SetLight(0, make_light(light_type, diffuse=grey, specular=WHITE, **lights[light_type]))
        dev.LightEnable(0, d3d9.TRUE)
        draw_grid(dev, 16, normals="dome")
        dev.dump(label)
    clear(dev, 0xFF000020)
    dev.SetRenderState(d3d9.D3DRS_SPECULARENABLE, d3d9.FALSE)
    draw_grid(dev, 16, normals="dome")
    dev.dump("disabled")


def _material_sources(dev: ScriptDevice, diffuse: int, specular: int, ambient: int, emissive: int) -> None:
    dev.SetRenderState(d3d9.D3DRS_DIFFUSEMATERIALSOURCE, diffuse)
    dev.SetRenderState(d3d9.D3DRS_SPECULARMATERIALSOURCE, specular)
    dev.SetRenderState(d3d9.D3DRS_AMBIENTMATERIALSOURCE, ambient)
    dev.SetRenderState(d3d9.D3DRS_EMISSIVEMATERIALSOURCE, emissive)


@scene(96, 96)
def material_source(dev: ScriptDevice) -> None:
    """D3DRS_*MATERIALSOURCE with vertex colours, COLORVERTEX off, sources naming absent vertex colours."""
    dev.SetRenderState(d3d9.D3DRS_SPECULARENABLE, d3d9.TRUE)
    dev.SetRenderState(d3d9.D3DRS_AMBIENT, 0xFF404040)
    dev.SetMaterial(make_material(diffuse=(0.2, 0.4, 0.9, 0.5), ambient=(0.5, 0.2, 0.2, 1),
                                  specular=(0.2, 0.8, 0.2, 1), emissive=(0.05, 0.1, 0.0, 1), power=8.0))
    greys = dict(diffuse=(0.8, 0.8, 0.8, 1), specular=(0.7, 0.7, 0.7, 1), ambient=(0.2, 0.2, 0.2, 1))
    dev.SetLight(0, make_light(d3d9.D3DLIGHT_DIRECTIONAL, **greys, direction=(0.3, -0.3, 1)))
    dev.LightEnable(0, d3d9.TRUE)
    material, color1, color2 = d3d9.D3DMCS_MATERIAL, d3d9.D3DMCS_COLOR1, d3d9.D3DMCS_COLOR2
    # (dump, diffuse, specular, ambient and emissive sources, COLORVERTEX, vertex diffuse, vertex specular)
    cases = (
        ("defaults", (color1, color2, material, material), True, True, True),
        ("all_material", (material, material, material, material), True, True, True),
        ("ambient_color1", (material, material, color1, material), True, True, True),
        ("emissive_color2", (material, material, material, color2), True, True, True),
        ("specular_color1", (color2, color1, material, material), True, True, True),
        ("colorvertex_off", (color1, color2, color1, color2), False, True, True),
        ("no_specular_in_fvf", (color2, color2, color2, color2), True, True, False),
        ("no_colors_in_fvf", (color1, color2, color1, color1), True, False, False),
    )
    for label, sources, colorvertex, has_diffuse, has_specular in cases:
        clear(dev, 0xFF000000)
        _material_sources(dev, *sources)
        dev.SetRenderState(d3d9.D3DRS_COLORVERTEX, int(colorvertex))
        draw_grid(dev, 12, normals="dome",
                  diffuse=(lambda p: gradient_colors(p, alpha=0.5)) if has_diffuse else None,
                  specular=(lambda p: gradient_colors(p, swap=True)) if has_specular else None)
        dev.dump(label)


@scene(64, 64)
def unlit(dev: ScriptDevice) -> None:
    """Lighting off: vertex colours pass through, no diffuse is white, SPECULARENABLE adds vertex specular."""
    dev.SetRenderState(d3d9.D3DRS_LIGHTING, d3d9.FALSE)
    dev.SetMaterial(make_material((0.1, 0.2, 0.3, 1)))
    cases = (
        ("diffuse", True, False, d3d9.FALSE),
        ("no_diffuse", False, False, d3d9.FALSE),
        ("specular_enabled", True, True, d3d9.TRUE),
        ("specular_disabled", True, True, d3d9.FALSE),
        ("specular_only", False, True, d3d9.TRUE),
    )
    for label, has_diffuse, has_specular, spec_enable in cases:
        clear(dev, 0xFF000000)
        dev.SetRenderState(d3d9.D3DRS_SPECULARENABLE, spec_enable)
        draw_grid(dev, 8, normals=None,
                  diffuse=(lambda p: gradient_colors(p, scale=0.75)) if has_diffuse else None,
                  specular=(lambda p: gradient_colors(p, swap=True, scale=0.5)) if has_specular else None)
        dev.dump(label)


@scene(64, 64)
def normalize_normals(dev: ScriptDevice) -> None:
    """A scaled world matrix scales normals (inverse transpose) unless NORMALIZENORMALS; long normals."""
    dev.SetMaterial(make_material(WHITE, BLACK, WHITE, BLACK, 12))
    dev.SetRenderState(d3d9.D3DRS_SPECULARENABLE, d3d9.TRUE)
    dim = dict(diffuse=(0.35, 0.3, 0.25, 1), specular=(0.4, 0.4, 0.4, 1))
    dev.SetLight(0, make_light(d3d9.D3DLIGHT_DIRECTIONAL, direction=(0.3, -0.3, 1), **dim))
    dev.LightEnable(0, d3d9.TRUE)
    for label, world, normalize in (
        ("shrunk_off", D3DXMatrixScaling(0.6, 0.6, 0.6), d3d9.FALSE),
        ("shrunk_on", D3DXMatrixScaling(0.6, 0.6, 0.6), d3d9.TRUE),
        ("grown_off", D3DXMatrixScaling(1.8, 1.8, 1.8), d3d9.FALSE),
        ("nonuniform_off", D3DXMatrixScaling(0.9, 0.4, 1.0), d3d9.FALSE),
        ("nonuniform_on", D3DXMatrixScaling(0.9, 0.4, 1.0), d3d9.TRUE),
    ):
        clear(dev, 0xFF000000)
        dev.SetTransform(d3d9.D3DTS_WORLD, world)
        dev.SetRenderState(d3d9.D3DRS_NORMALIZENORMALS, normalize)
        draw_grid(dev, 12, normals="dome")
        dev.dump(label)
    clear(dev, 0xFF000000)
    dev.SetRenderState(d3d9.D3DRS_NORMALIZENORMALS, d3d9.FALSE)
    dev.SetTransform(d3d9.D3DTS_WORLD, D3DXMatrixScaling(1.0, 0.7, 0.0))  # singular: normals by it
    dev.SetLight(0, make_light(d3d9.D3DLIGHT_DIRECTIONAL, direction=(-1, 0.5, 0.3), **dim))
    draw_grid(dev, 12, normals="dome")
    dev.dump("singular_world")
    dev.SetTransform(d3d9.D3DTS_WORLD, np.eye(4))
    for label, normalize in (("long_normals_off", d3d9.FALSE), ("long_normals_on", d3d9.TRUE)):
        clear(dev, 0xFF000000)
        dev.SetRenderState(d3d9.D3DRS_NORMALIZENORMALS, normalize)
        points, _ = grid(12)
        draw_grid(dev, 12, normals=dome_normals(points) * (0.5 + 1.5 * (points[:, :1] + 1) / 2))
        dev.dump(label)


@scene(64, 64)
def no_normal(dev: ScriptDevice) -> None:
    """Lighting on with an FVF without normals: N.L = 0, only emissive and ambient remain."""
    dev.SetRenderState(d3d9.D3DRS_AMBIENT, 0xFF303030)
    dev.SetRenderState(d3d9.D3DRS_SPECULARENABLE, d3d9.TRUE)
    dev.SetMaterial(make_material(WHITE, (0.5, 0.7, 1.0, 1), WHITE, (0.2, 0.0, 0.1, 1), 4))
    dev.SetLight(0, make_light(d3d9.D3DLIGHT_DIRECTIONAL, diffuse=WHITE, specular=WHITE,
                               ambient=(0.2, 0.2, 0.2, 1), direction=(0, 0, 1)))
    dev.LightEnable(0, d3d9.TRUE)
    clear(dev, 0xFF000000)
    draw_grid(dev, 8, normals=None)
    dev.dump("xyz")
    clear(dev, 0xFF000000)
    dev.SetRenderState(d3d9.D3DRS_AMBIENTMATERIALSOURCE, d3d9.D3DMCS_COLOR1)
    draw_grid(dev, 8, normals=None, diffuse=gradient_colors)
    dev.dump("xyz_diffuse")
    clear(dev, 0xFF000000)
    dev.SetRenderState(d3d9.D3DRS_AMBIENTMATERIALSOURCE, d3d9.D3DMCS_MATERIAL)
    draw_grid(dev, 8, normals=None, diffuse=gradient_colors, specular=lambda p: gradient_colors(p, swap=True))
    dev.dump("xyz_specular")
    clear(dev, 0xFF000000)
    dev.LightEnable(0, d3d9.FALSE)
    dev.SetRenderState(d3d9.D3DRS_EMISSIVEMATERIALSOURCE, d3d9.D3DMCS_COLOR2)
    draw_grid(dev, 8, normals="flat", diffuse=gradient_colors,
              specular=lambda p: gradient_colors(p, swap=True, scale=0.25))
    dev.dump("no_lights_specular")
