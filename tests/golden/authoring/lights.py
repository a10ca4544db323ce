"""Golden scenes of the lights: directional, point and spot lights, Range, odd values, ambient and
emissive, negative colours, the default light and more lights than slots."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from d3d9emu.constants import D3DLIGHT_DIRECTIONAL, D3DLIGHT_POINT, D3DLIGHT_SPOT, D3DRS_AMBIENT, FALSE, TRUE
from d3d9emu.scene import ScriptDevice
from d3d9emu.scene.kit import grid, make_light, make_material

from .common import BLACK, WHITE, clear, draw_grid
from .registry import scene


@scene(96, 96)
def light_directional(dev: ScriptDevice) -> None:
    """Directional lights on a dome of normals: N.L per vertex, clamped at 0, sums of lights, overbright."""
    clear(dev, 0xFF000040)
    dev.SetMaterial(make_material((1.0, 0.8, 0.6, 1.0)))
    dev.SetLight(0, make_light(D3DLIGHT_DIRECTIONAL, diffuse=WHITE, direction=(0.6, -0.4, 1.0)))
    dev.LightEnable(0, TRUE)
    draw_grid(dev, 12, normals="dome")
    dev.dump("one")
    clear(dev, 0xFF000040)
    dev.SetLight(0, make_light(D3DLIGHT_DIRECTIONAL, diffuse=(0.2, 0.6, 1.0, 1), direction=(-1.0, 0.5, 0.6)))
    dev.SetLight(1, make_light(D3DLIGHT_DIRECTIONAL, diffuse=(0.9, 0.5, 0.1, 1), direction=(1.0, 0.2, 0.4)))
    dev.LightEnable(1, TRUE)
    draw_grid(dev, 12, normals="dome")
    dev.dump("two")
    clear(dev, 0xFF000040)
    dev.SetLight(2, make_light(D3DLIGHT_DIRECTIONAL, diffuse=(0.8, 0.8, 0.8, 1), direction=(0, 0, 1)))
    dev.LightEnable(2, TRUE)
    draw_grid(dev, 12, normals="dome")
    dev.dump("overbright")



@scene(96, 96)
def light_point(dev: ScriptDevice) -> None:
    """A point light near a plane: direction per vertex and attenuation a0, a1, a2 (and mixed)."""
    dev.SetMaterial(make_material(WHITE))
    cases = (("a0", (1, 0, 0)), ("a1", (0, 2.5, 0)), ("a2", (0, 0, 3.0)), ("mixed", (0.3, 0.8, 1.5)))
    for label, att in cases:
        clear(dev, 0xFF202020)
        dev.SetLight(0, make_light(D3DLIGHT_POINT, diffuse=(1.0, 0.9, 0.7, 1), position=(0.25, 0.2, 0.1),
                                   range_=100, attenuation=att))
        dev.LightEnable(0, TRUE)
        draw_grid(dev, 16)
        dev.dump(label)



def _range_between_vertices(points: np.ndarray, z: float, light: Sequence[float], wanted: float) -> float:
    """A Range near ``wanted`` that lies well between the distances of two grid vertices."""
    positions = np.column_stack([points, np.full(len(points), z)])
    d = np.sort(np.linalg.norm(positions - np.asarray(light), axis=1))
    i = int(np.searchsorted(d, wanted))
    return float((d[i - 1] + d[i]) / 2)



@scene(96, 96)
def light_range(dev: ScriptDevice) -> None:
    """Range: vertices beyond it (Euclidean distance) get no light, ambient included; a spot's too."""
    points, _ = grid(16)
    light_pos = (-0.3, 0.1, 0.0)
    r = _range_between_vertices(points, 0.5, light_pos, 1.0)
    dev.SetMaterial(make_material(WHITE, (0.3, 0.3, 0.3, 1)))
    clear(dev, 0xFF000000)
    dev.SetLight(0, make_light(D3DLIGHT_POINT, diffuse=(0.9, 0.9, 0.6, 1), ambient=(0.5, 0.5, 1.0, 1),
                               position=light_pos, range_=r, attenuation=(1, 0, 0)))
    dev.LightEnable(0, TRUE)
    draw_grid(dev, 16)
    dev.dump("point")
    clear(dev, 0xFF000000)
    r2 = _range_between_vertices(points, 0.5, (0.2, -0.2, -0.2), 1.2)
    dev.SetLight(0, make_light(D3DLIGHT_SPOT, diffuse=(0.3, 1.0, 0.3, 1), ambient=(0.6, 0.2, 0.2, 1),
                               position=(0.2, -0.2, -0.2), direction=(0, 0, 1), range_=r2, falloff=1,
                               attenuation=(1, 0, 0), theta=0.8, phi=2.2))
    draw_grid(dev, 16)
    dev.dump("spot")



@scene(96, 96)
def light_spot(dev: ScriptDevice) -> None:
    """Spot cones on a plane: Falloff 0.5, 1 and 4, Theta == Phi, Theta 0, a tilted cone, Theta > Phi."""
    dev.SetMaterial(make_material(WHITE))
    cases = (
        ("falloff_0_5", 0.5, 0.5, 1.4, (0, 0, 1)),
        ("falloff_1", 1.0, 0.5, 1.4, (0, 0, 1)),
        ("falloff_4", 4.0, 0.5, 1.4, (0, 0, 1)),
        ("falloff_0", 0.0, 0.5, 1.4, (0, 0, 1)),
        ("theta_eq_phi", 1.0, 1.0, 1.0, (0, 0, 1)),
        ("theta_0", 1.0, 0.0, 1.6, (0, 0, 1)),
        ("tilted", 2.0, 0.4, 1.2, (0.4, 0.3, 1)),
        ("theta_gt_phi", 1.0, 1.4, 0.7, (0, 0, 1)),
    )
    for label, falloff, theta, phi, direction in cases:
        clear(dev, 0xFF101010)
        dev.SetLight(0, make_light(D3DLIGHT_SPOT, diffuse=(1.0, 1.0, 0.8, 1), position=(0, 0, -0.3),
                                   direction=direction, range_=100, falloff=falloff, attenuation=(1, 0, 0),
                                   theta=theta, phi=phi))
        dev.LightEnable(0, TRUE)
        draw_grid(dev, 16)
        dev.dump(label)



@scene(64, 64)
def light_odd_values(dev: ScriptDevice) -> None:
    """Accepted out-of-range light values: negative, zero and huge Range, unnormalised and huge directions."""
    dev.SetMaterial(make_material(WHITE, (0.5, 0.5, 0.5, 1)))
    at_origin: dict[str, Any] = dict(position=(0, 0, 0), attenuation=(1, 0, 0))
    cases = (
        ("range_negative", D3DLIGHT_POINT, dict(at_origin, range_=-5.0)),
        ("range_zero", D3DLIGHT_POINT, dict(at_origin, range_=0.0)),
        ("range_huge", D3DLIGHT_POINT, dict(at_origin, range_=1e30)),
        ("direction_long", D3DLIGHT_DIRECTIONAL, dict(direction=(0, 0, 50))),
        ("spot_direction_long", D3DLIGHT_SPOT, dict(position=(0, 0, -0.5), direction=(0, 0, 20), range_=10,
                                                    falloff=1, attenuation=(1, 0, 0), theta=0.5, phi=1.0)),
    )
    for label, light_type, fields in cases:
        clear(dev, 0xFF000000)
        colours = dict(diffuse=(0.9, 0.6, 0.3, 1), ambient=(0.2, 0.2, 0.4, 1))
        dev.SetLight(0, make_light(light_type, **colours, **fields))
        dev.LightEnable(0, TRUE)
        draw_grid(dev, 12, normals="dome")
        dev.dump(label)



@scene(64, 64)
def ambient_emissive(dev: ScriptDevice) -> None:
    """Global ambient, emissive, per-light ambient attenuated by distance, range and spot cone."""
    dev.SetMaterial(make_material(WHITE, (0.8, 0.6, 1.0, 1), BLACK, BLACK, 0))
    clear(dev, 0xFF000000)
    dev.SetRenderState(D3DRS_AMBIENT, 0xFF336699)
    draw_grid(dev, 8)
    dev.dump("global")
    clear(dev, 0xFF000000)
    dev.SetMaterial(make_material(WHITE, (0.8, 0.6, 1.0, 1), BLACK, (0.2, 0.1, 0.0, 1), 0))
    draw_grid(dev, 8)
    dev.dump("emissive")
    clear(dev, 0xFF000000)
    dev.SetRenderState(D3DRS_AMBIENT, 0)
    dev.SetMaterial(make_material(BLACK, WHITE, BLACK, BLACK, 0))
    dev.SetLight(0, make_light(D3DLIGHT_POINT, ambient=(1.0, 0.8, 0.6, 1), position=(0.4, 0.3, 0.2),
                               range_=100, attenuation=(0.2, 1.0, 1.0)))
    dev.LightEnable(0, TRUE)
    draw_grid(dev, 16)
    dev.dump("point_ambient")
    clear(dev, 0xFF000000)
    dev.SetLight(0, make_light(D3DLIGHT_SPOT, ambient=(0.6, 1.0, 0.6, 1), position=(0, 0, -0.2),
                               direction=(0.2, 0, 1), range_=100, falloff=1, attenuation=(1, 0, 0), theta=0.6,
                               phi=1.5))
    draw_grid(dev, 16)
    dev.dump("spot_ambient")
    clear(dev, 0xFF000000)
    dev.SetLight(0, make_light(D3DLIGHT_DIRECTIONAL, ambient=(0.3, 0.5, 0.7, 1), direction=(0, 0, 1)))
    dev.SetRenderState(D3DRS_AMBIENT, 0xFF202020)
    draw_grid(dev, 8)
    dev.dump("directional_ambient")



@scene(64, 64)
def negative_light(dev: ScriptDevice) -> None:
    """Negative light colours subtract before the final clamp."""
    dev.SetMaterial(make_material(WHITE, WHITE, BLACK, BLACK, 0))
    dev.SetRenderState(D3DRS_AMBIENT, 0xFF404040)
    clear(dev, 0xFF000000)
    dev.SetLight(0, make_light(D3DLIGHT_DIRECTIONAL, diffuse=(1.0, 1.0, 1.0, 1), direction=(0.5, 0, 1)))
    dev.SetLight(1, make_light(D3DLIGHT_DIRECTIONAL, diffuse=(-0.7, -0.2, 0.0, 1), direction=(-0.5, 0.3, 1)))
    dev.LightEnable(0, TRUE)
    dev.LightEnable(1, TRUE)
    draw_grid(dev, 12, normals="dome")
    dev.dump("diffuse")
    clear(dev, 0xFF000000)
    dev.SetLight(2, make_light(D3DLIGHT_POINT, ambient=(-0.2, -0.1, -0.25, 1), position=(0, 0, 0), range_=100,
                               attenuation=(1, 0, 0)))
    dev.LightEnable(2, TRUE)
    draw_grid(dev, 12, normals="dome")
    dev.dump("ambient")



@scene(64, 64)
def default_light(dev: ScriptDevice) -> None:
    """LightEnable on indices never set installs a white directional light along +z."""
    dev.SetMaterial(make_material((0.9, 0.7, 0.3, 1), WHITE, BLACK, BLACK, 0))
    clear(dev, 0xFF000000)
    dev.LightEnable(7, TRUE)
    draw_grid(dev, 12, normals="dome")
    dev.dump("index7")
    clear(dev, 0xFF000000)
    dev.LightEnable(7, FALSE)
    dev.LightEnable(123456, TRUE)
    dev.SetRenderState(D3DRS_AMBIENT, 0xFF202020)
    draw_grid(dev, 12, normals="dome")
    dev.dump("index123456")



@scene(64, 64)
def many_lights(dev: ScriptDevice) -> None:
    """Nine enabled lights: only eight light a vertex; the ninth LightEnable succeeds and is ignored."""
    dev.SetMaterial(make_material(WHITE, BLACK, BLACK, BLACK, 0))
    for i in range(8):
        dim = (0.1, 0.05 * i, 0.0, 1)
        dev.SetLight(i, make_light(D3DLIGHT_DIRECTIONAL, diffuse=dim, direction=(0, 0, 1)))
    dev.SetLight(8, make_light(D3DLIGHT_DIRECTIONAL, diffuse=(0.0, 0.0, 1.0, 1), direction=(0, 0, 1)))
    clear(dev, 0xFF000000)
    for i in range(9):
        dev.LightEnable(i, TRUE)
    draw_grid(dev, 4)
    dev.dump("nine")
    clear(dev, 0xFF000000)
    dev.LightEnable(0, FALSE)
    draw_grid(dev, 4)
    dev.dump("first_disabled")
    clear(dev, 0xFF000000)
    dev.LightEnable(8, TRUE)  # enabled already, but without a slot: this LightEnable takes the free one
    draw_grid(dev, 4)
    dev.dump("enabled_again")
    clear(dev, 0xFF000000)
    dev.LightEnable(0, TRUE)  # all eight slots taken again: light 0 is now the one left out
    draw_grid(dev, 4)
    dev.dump("first_reenabled")
