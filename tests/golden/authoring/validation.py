"""Golden scenes of argument validation: the HRESULTs real D3D9 gives for odd and invalid values, and the
draws after SetFVF with odd formats. The numbers are the odd values themselves, so they stay numbers."""

from __future__ import annotations

import numpy as np

from d3d9emu.constants import (
    D3DCULL_NONE,
    D3DFMT_INDEX16,
    D3DFVF_DIFFUSE,
    D3DFVF_SPECULAR,
    D3DFVF_XYZ,
    D3DLIGHT_DIRECTIONAL,
    D3DLIGHT_POINT,
    D3DLIGHT_SPOT,
    D3DPT_TRIANGLELIST,
    D3DPT_TRIANGLESTRIP,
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


def _overlapping_strip() -> np.ndarray:
    """A strip of 2 triangles, XYZ|DIFFUSE|SPECULAR (20 bytes) every 16 bytes: each vertex's specular colour
    (unused: lighting and specular are off) is the next vertex's x. D3D9 copies 4 x 16 bytes first, so the
    last vertex's specular is not what is given; it draws nothing here, and the golden stays defined."""
    positions = [(-0.97, -0.93, 0.5), (-0.63, 0.96, 0.5), (0.61, -0.97, 0.5), (0.93, 0.81, 0.5)]
    colours = [argb(1, 0, 0), argb(0, 1, 0), argb(0, 0, 1), argb(1, 1, 1)]
    words = np.zeros(20, dtype="<u4")
    for i, (position, colour) in enumerate(zip(positions, colours, strict=True)):
        words[4 * i : 4 * i + 3] = np.array(position, np.float32).view("<u4")
        words[4 * i + 3] = colour
    return words


@scene(32, 32)
def draws_d3d9_accepts(dev: ScriptDevice) -> None:
    """Draws real D3D9 accepts: a stride below the FVF's size (overlapping vertices), unknown FVF bits."""
    dev.SetRenderState(D3DRS_LIGHTING, FALSE)
    dev.SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE)
    clear(dev, 0xFF000040)
    dev.SetFVF(D3DFVF_XYZ | D3DFVF_DIFFUSE | D3DFVF_SPECULAR)
    dev.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, _overlapping_strip(), 16)
    dev.dump("stride_below_fvf")
    clear(dev, 0xFF000040)
    colours = [argb(1, 0, 0), argb(0, 1, 0), argb(0, 0, 1)]
    for unknown_bits, x in ((0x8000, -1.0), (0x80000000, 0.0)):
        tri, fvf, stride = pack_vertices([(x, -1, 0.5), (x, 1, 0.5), (x + 1, -1, 0.5)], diffuse=colours)
        fvf |= unknown_bits
        dev.SetFVF(fvf)
        dev.DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, tri, stride)
    dev.dump("fvf_unknown_bits")
