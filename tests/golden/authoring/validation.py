"""Golden scenes of argument validation: the HRESULTs real D3D9 gives for odd and invalid values, and the
draws after SetFVF with odd formats. The numbers are the odd values themselves, so they stay numbers."""

from __future__ import annotations

import numpy as np

from d3d9emu.constants import (
    D3DCULL_NONE,
    D3DFMT_INDEX16,
    D3DLIGHT_DIRECTIONAL,
    D3DLIGHT_POINT,
    D3DLIGHT_SPOT,
    D3DPT_TRIANGLELIST,
    D3DRS_CULLMODE,
    D3DRS_LIGHTING,
    FALSE,
    TRUE,
)
from d3d9emu.scene import ScriptDevice
from d3d9emu.scene.kit import make_light, pack_vertices

from .common import WHITE, argb, clear
from .registry import scene

UNDEFINED_LIGHT_TYPES = (0, 4, 5, 6, 0xFFFFFFFF)
UNDEFINED_STATES = (0, 1, 6, 10, 13, 210, 255, 256, 9999, 0xFFFFFFFF)
ODD_FVFS = (0, 0x1, 0x3, 0x4004, 0x10, 0xFFFFFFFF, 0x2)
UNDEFINED_PRIMITIVE_TYPES = (0, 7, 8)


def _lights(dev: ScriptDevice) -> None:
    """Undefined types, negative attenuation, huge, negative and zero Range, a zero direction, odd cones."""
    along_z = dict(diffuse=WHITE, direction=(0, 0, 1))
    for light_type in UNDEFINED_LIGHT_TYPES:
        dev.SetLight(0, make_light(light_type, **along_z, range_=10, attenuation=(1, 0, 0)))
    for light_type in (D3DLIGHT_POINT, D3DLIGHT_SPOT, 5):
        for att in ((-1, 0, 0), (0, -0.5, 0), (0, 0, -2)):
            dev.SetLight(1, make_light(light_type, **along_z, range_=10, attenuation=att, theta=0.5, phi=1))
    dev.SetLight(1, make_light(D3DLIGHT_DIRECTIONAL, **along_z, attenuation=(-1, -1, -1)))
    dev.SetLight(1, make_light(4, **along_z, attenuation=(-1, 0, 0)))
    for range_, attenuation in ((1e30, (1, 0, 0)), (-5, (1, 0, 0)), (0, (0, 0, 0))):
        dev.SetLight(1, make_light(D3DLIGHT_POINT, diffuse=WHITE, range_=range_, attenuation=attenuation))
    dev.SetLight(1, make_light(D3DLIGHT_DIRECTIONAL, diffuse=WHITE, direction=(0, 0, 0)))
    for cone in (dict(theta=2, phi=1), dict(theta=-1, phi=4), dict(falloff=-3, theta=0.5, phi=1)):
        dev.SetLight(1, make_light(D3DLIGHT_SPOT, **along_z, range_=10, attenuation=(1, 0, 0), **cone))


@scene(32, 32)
def validation(dev: ScriptDevice) -> None:
    """HRESULTs of calls real D3D9 rejects or accepts: SetLight, SetRenderState, SetFVF, draws."""
    clear(dev, 0xFF000000)
    _lights(dev)
    dev.LightEnable(0xFFFFFFFF, TRUE)
    dev.LightEnable(77, FALSE)
    for state in UNDEFINED_STATES:
        dev.SetRenderState(state, 1)
    for fvf in ODD_FVFS:
        dev.SetFVF(fvf)
    tri, fvf, stride = pack_vertices([(-1, -1, 0.5), (-1, 1, 0.5), (1, -1, 0.5)], diffuse=[argb(1, 1, 1)] * 3)
    dev.SetRenderState(D3DRS_LIGHTING, FALSE)
    dev.SetFVF(fvf)
    for primitive, count in ((D3DPT_TRIANGLELIST, 0), *((pt, 1) for pt in UNDEFINED_PRIMITIVE_TYPES)):
        dev.DrawPrimitiveUP(primitive, count, tri, stride)
        dev.DrawIndexedPrimitiveUP(primitive, 0, len(tri), count, [0, 1, 2], D3DFMT_INDEX16, tri, stride)
    dev.dump("after")


@scene(32, 32)
def odd_fvf_draws(dev: ScriptDevice) -> None:
    """Draws after SetFVF with odd values: reserved bit 0 is ignored, no position draws nothing."""
    dev.SetRenderState(D3DRS_LIGHTING, FALSE)
    dev.SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE)
    tri = np.array([[-1, -1, 0.5, 0, 0, -1], [-1, 1, 0.5, 0, 0, -1], [1, -1, 0.5, 0, 0, -1]], np.float32)
    for label, fvf in (("reserved_bit", 0x3), ("no_position", 0x10), ("bit0_only", 0x1), ("xyzb1", 0x6)):
        clear(dev, 0xFF000040)
        dev.SetFVF(fvf)
        dev.DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, tri, 24)
        dev.dump(label)
