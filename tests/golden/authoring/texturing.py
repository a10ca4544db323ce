"""What the texture scenes share: textures filled through LockRect, pretransformed textured quads, the
stage-state shorthands and the dump of the cascade's alpha."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

import d3d9emu.constants as d3d9
from d3d9emu.scene import ScriptDevice
from d3d9emu.scene.kit import pack_vertices

# 16 texels of distinct colours and alphas (rows top to bottom), for ops and arguments
TEXELS_4X4 = np.array(
    [
        [0xFF000000, 0xFFFFFFFF, 0x80FF8000, 0x40204080],
        [0xC0C04020, 0x00808080, 0xFF3060F0, 0x20E0E0E0],
        [0xFFFF0000, 0x6000FF00, 0xA00000FF, 0xE0806040],
        [0x10404040, 0xF0C0C0C0, 0x90102030, 0x50F0A070],
    ],
    dtype=np.uint32,
)
TEXELS_2X2 = np.array([[0xFF2040C0, 0x80C0A020], [0x40E02080, 0xC020C0A0]], dtype=np.uint32)
# one colour per quadrant (top left, top right, bottom left, bottom right)
QUADRANT_DIFFUSE = (0x80C08040, 0xFF4080C0, 0x20FFFFFF, 0xC0602010)
QUADRANT_SPECULAR = (0x40208040, 0xC0F04080, 0xFF404040, 0x0080C0FF)
TFACTOR = 0x60A0C0E0
STAGE_CONSTANT = 0x9030C060


def texture(dev: ScriptDevice, levels: Sequence[np.ndarray]) -> Any:
    """CreateTexture (A8R8G8B8, MANAGED) of these levels (each (h, w) D3DCOLORs), each filled by LockRect."""
    first = levels[0]
    tex = dev.CreateTexture(first.shape[1], first.shape[0], len(levels), 0, d3d9.D3DFMT_A8R8G8B8,
                            d3d9.D3DPOOL_MANAGED, None)
    for index, level in enumerate(levels):
        locked = tex.LockRect(index, None, 0)
        rows = np.asarray(locked.pBits).reshape(level.shape[0], -1)
        rows[:, : 4 * level.shape[1]] = np.ascontiguousarray(level, dtype="<u4").view(np.uint8)
        tex.UnlockRect(index)
    return tex


def bind(dev: ScriptDevice, stage: int, levels: Sequence[np.ndarray] | np.ndarray) -> None:
    """SetTexture(stage) of a new texture of these levels (one array: one level), released after."""
    tex = texture(dev, [levels] if isinstance(levels, np.ndarray) else levels)
    dev.SetTexture(stage, tex)
    tex.Release()


def tss(dev: ScriptDevice, stage: int, **states: int) -> None:
    """SetTextureStageState of each D3DTSS_<NAME>=value."""
    for name, value in states.items():
        dev.SetTextureStageState(stage, getattr(d3d9, f"D3DTSS_{name}"), int(value))


def ss(dev: ScriptDevice, sampler: int, **states: int) -> None:
    """SetSamplerState of each D3DSAMP_<NAME>=value."""
    for name, value in states.items():
        dev.SetSamplerState(sampler, getattr(d3d9, f"D3DSAMP_{name}"), int(value))


def point(dev: ScriptDevice, sampler: int = 0) -> None:
    ss(dev, sampler, MAGFILTER=d3d9.D3DTEXF_POINT, MINFILTER=d3d9.D3DTEXF_POINT, MIPFILTER=d3d9.D3DTEXF_NONE)


def tquad(dev: ScriptDevice, x0: float, y0: float, x1: float, y1: float,
          uv: Sequence[Sequence[float]] = ((0.0, 0.0, 1.0, 1.0),), diffuse: int | Sequence[int] = 0xFFFFFFFF,
          specular: int | Sequence[int] | None = None, z: float = 0.5) -> None:
    """A pretransformed triangle-strip quad from (x0, y0) to (x1, y1) with a diffuse (and specular) colour
    and texture coordinate sets, each (u0, v0, u1, v1) at the corners (or 4 rows of coordinates, in strip
    order: top left, top right, bottom left, bottom right)."""
    corners = [(x0, y0, z), (x1, y0, z), (x0, y1, z), (x1, y1, z)]
    sets = []
    for s in uv:
        if len(s) == 4 and not isinstance(s[0], Sequence):
            u0, v0, u1, v1 = s
            sets.append([(u0, v0), (u1, v0), (u0, v1), (u1, v1)])
        else:
            sets.append(s)
    colours = [diffuse] * 4 if isinstance(diffuse, int) else list(diffuse)
    spec = None if specular is None else [specular] * 4 if isinstance(specular, int) else list(specular)
    words, fvf, stride = pack_vertices(corners, diffuse=colours, specular=spec, rhw=True, texcoords=sets)
    dev.SetFVF(fvf)
    dev.DrawPrimitiveUP(d3d9.D3DPT_TRIANGLESTRIP, 2, words, stride)


def quadrants(dev: ScriptDevice, size: int = 32, sets: int = 1, specular: bool = False) -> None:
    """The whole size x size target in four quads, each of its own diffuse (and specular) colour, the
    texture coordinates spanning [0, 1] over the target with texel centres at pixel centres' side (the
    quads reach half a pixel beyond, so a 4x4 texture shows 8x8-pixel blocks). Set 1 (if any) is set 0
    flipped in u."""
    half = size / 2
    for q in range(4):
        qx, qy = q % 2, q // 2
        u0, v0 = qx * 0.5, qy * 0.5
        uvs = [(u0, v0, u0 + 0.5, v0 + 0.5), (1 - u0, v0, 0.5 - u0, v0 + 0.5)][:sets]
        tquad(dev, qx * half - 0.5, qy * half - 0.5, (qx + 1) * half - 0.5, (qy + 1) * half - 0.5, uvs,
              QUADRANT_DIFFUSE[q], QUADRANT_SPECULAR[q] if specular else None)


def show_alpha(dev: ScriptDevice, stage: int) -> None:
    """Stage ``stage`` replaces the colour by the alpha of CURRENT, so the dump shows the cascade's alpha."""
    tss(dev, stage, COLOROP=d3d9.D3DTOP_SELECTARG1, COLORARG1=d3d9.D3DTA_CURRENT | d3d9.D3DTA_ALPHAREPLICATE,
        ALPHAOP=d3d9.D3DTOP_SELECTARG1, ALPHAARG1=d3d9.D3DTA_CURRENT)


def reset_stages(dev: ScriptDevice, count: int = 4) -> None:
    """Every stage back to D3D9's defaults (stage 0 MODULATE / SELECTARG1, others DISABLE)."""
    for stage in range(count):
        tss(dev, stage, COLOROP=d3d9.D3DTOP_MODULATE if stage == 0 else d3d9.D3DTOP_DISABLE,
            COLORARG1=d3d9.D3DTA_TEXTURE, COLORARG2=d3d9.D3DTA_CURRENT, COLORARG0=d3d9.D3DTA_CURRENT,
            ALPHAOP=d3d9.D3DTOP_SELECTARG1 if stage == 0 else d3d9.D3DTOP_DISABLE,
            ALPHAARG1=d3d9.D3DTA_TEXTURE, ALPHAARG2=d3d9.D3DTA_CURRENT, ALPHAARG0=d3d9.D3DTA_CURRENT,
            RESULTARG=d3d9.D3DTA_CURRENT, TEXCOORDINDEX=stage, TEXTURETRANSFORMFLAGS=d3d9.D3DTTFF_DISABLE)


def unlit(dev: ScriptDevice) -> None:
    dev.SetRenderState(d3d9.D3DRS_LIGHTING, d3d9.FALSE)
    dev.SetRenderState(d3d9.D3DRS_CULLMODE, d3d9.D3DCULL_NONE)
