"""The texture scenes of tests/golden/texture_scenes.c, drawn through d3d9emu on both backends and compared
with the images real D3D9 drew (tests/golden/capture_texture_scenes.py captured them on the oracle).

Cube textures (every face's orientation, directions near edges and corners, CAMERASPACENORMAL and
CAMERASPACEREFLECTIONVECTOR on a D3DX sphere), BUMPENVMAP and BUMPENVMAPLUMINANCE with V8U8 and X8L8V8U8
bump textures, the ANISOTROPIC min filter, TEMP never written, D3DTSS_CONSTANT per stage, a texture changed
between two draws of a frame, and a texture rewritten between frames and between draws. Each scene below
mirrors its C function line for line (keep them in step). The oracle's own images are also checked against
values worked out by hand (test_oracle_*), so that a wrong capture cannot pass for a right one.
"""

from __future__ import annotations

import warnings
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest
from helpers import make_device
from PIL import Image

import d3d9emu.constants as d3d9
from d3d9emu import RECT, D3DXCreateSphere, IDirect3DDevice9
from d3d9emu.constants import F2DW
from d3d9emu.device import EmulatorWarning

IMAGES = Path(__file__).parent / "golden" / "images" / "texture_scenes"
BACKENDS = ("gl", "reference")
BLACK = 0xFF000000
TA, CUR, DIFF, TF, TEMP, CONST = (d3d9.D3DTA_TEXTURE, d3d9.D3DTA_CURRENT, d3d9.D3DTA_DIFFUSE,
                                  d3d9.D3DTA_TFACTOR, d3d9.D3DTA_TEMP, d3d9.D3DTA_CONSTANT)
AREP = d3d9.D3DTA_ALPHAREPLICATE
SEL1 = d3d9.D3DTOP_SELECTARG1


# --- the scenes, as texture_scenes.c draws them -----------------------------------------------------


class Scene:
    """A device of the scene's size and the images dumped from it."""

    def __init__(self, backend: str, width: int, height: int, images: dict[str, np.ndarray]) -> None:
        self.dev: IDirect3DDevice9 = make_device(width, height, backend=backend)
        self.images = images
        self.dev.SetRenderState(d3d9.D3DRS_LIGHTING, 0)
        self.dev.SetRenderState(d3d9.D3DRS_CULLMODE, d3d9.D3DCULL_NONE)
        self.dev.SetRenderState(d3d9.D3DRS_ZENABLE, d3d9.D3DZB_FALSE)
        self.reset_stages()

    def clear(self, colour: int) -> None:
        self.dev.Clear(0, None, d3d9.D3DCLEAR_TARGET | d3d9.D3DCLEAR_ZBUFFER, colour, 1.0, 0)
        self.dev.BeginScene()

    def dump(self, name: str) -> None:
        self.dev.EndScene()
        self.images[name] = self.dev.GetRenderTarget(0).to_array()[:, :, :3].copy()

    def tss(self, stage: int, **states: int) -> None:
        for name, value in states.items():
            self.dev.SetTextureStageState(stage, getattr(d3d9, f"D3DTSS_{name}"), value)

    def ss(self, sampler: int, **states: int) -> None:
        for name, value in states.items():
            self.dev.SetSamplerState(sampler, getattr(d3d9, f"D3DSAMP_{name}"), value)

    def point(self, sampler: int) -> None:
        self.ss(sampler, MINFILTER=d3d9.D3DTEXF_POINT, MAGFILTER=d3d9.D3DTEXF_POINT,
                MIPFILTER=d3d9.D3DTEXF_NONE)

    def stage(self, s: int, cop: int, c1: int, c2: int, aop: int, a1: int, a2: int) -> None:
        self.tss(s, COLOROP=cop, COLORARG1=c1, COLORARG2=c2, ALPHAOP=aop, ALPHAARG1=a1, ALPHAARG2=a2)

    def reset_stages(self) -> None:
        for s in range(8):
            self.stage(s, d3d9.D3DTOP_DISABLE if s else d3d9.D3DTOP_MODULATE, TA, CUR,
                       d3d9.D3DTOP_DISABLE if s else SEL1, TA, CUR)
            self.tss(s, RESULTARG=CUR, CONSTANT=0, TEXCOORDINDEX=s,
                     TEXTURETRANSFORMFLAGS=d3d9.D3DTTFF_DISABLE)
            self.dev.SetTexture(s, None)

    def quad(self, x0: float, y0: float, x1: float, y1: float, diffuse: int, t: np.ndarray) -> None:
        """XYZRHW over pixels [x0, x1) x [y0, y1); t: (4, nt) per corner TL, TR, BL, BR (nt 2: one 2D
        set, 3: one 3D set, 4: two 2D sets)."""
        nt = t.shape[1]
        fvf = d3d9.D3DFVF_XYZRHW | d3d9.D3DFVF_DIFFUSE | {
            2: d3d9.D3DFVF_TEX1, 3: d3d9.D3DFVF_TEX1 | d3d9.D3DFVF_TEXCOORDSIZE3(0), 4: d3d9.D3DFVF_TEX2}[nt]
        v = np.zeros(4, np.dtype([("p", "<f4", 4), ("diffuse", "<u4"), ("t", "<f4", nt)]))
        v["p"] = [[x - 0.5, y - 0.5, 0.5, 1.0] for y in (y0, y1) for x in (x0, x1)]
        v["diffuse"] = diffuse
        v["t"] = t
        self.dev.SetFVF(fvf)
        self.dev.DrawPrimitiveUP(d3d9.D3DPT_TRIANGLESTRIP, 2, v, v.itemsize)

    def uv_quad(self, x0: float, y0: float, x1: float, y1: float, diffuse: int, u1: float, v1: float) -> None:
        corners = [(0, 0), (u1, 0), (0, v1), (u1, v1)]
        self.quad(x0, y0, x1, y1, diffuse, np.array([[u, v, u, v] for u, v in corners], dtype=np.float32))

    def texture(self, w: int, h: int, levels: int, fmt: int) -> object:
        return self.dev.CreateTexture(w, h, levels, 0, fmt, d3d9.D3DPOOL_MANAGED, None)

    def release(self) -> None:
        self.dev.Release()


def fill(texture: object, level: int, rect: RECT | None, texels: np.ndarray) -> None:
    """Writes ``texels`` ((h, w) uint32, or uint16 for 2-byte formats) into the level (its rect only)."""
    h, w = texels.shape
    locked = texture.LockRect(level, rect, 0)  # type: ignore[attr-defined]
    row = np.ascontiguousarray(texels).view(np.uint8).reshape(h, w * texels.itemsize)
    locked.pBits[:h, : w * texels.itemsize] = row
    texture.UnlockRect(level)  # type: ignore[attr-defined]


def cube_texel(f: int, i: int, j: int) -> int:
    return 0xFF000000 | (20 + 40 * f) << 16 | (30 + 60 * i) << 8 | (30 + 60 * j)


def face_direction(f: int, s: float, t: float) -> tuple[float, float, float]:
    """The direction at face coordinates s, t in [-1, 1] of face f (D3D9's face conventions)."""
    return [(1, -t, -s), (-1, -t, s), (s, 1, t), (s, -1, -t), (s, -t, 1), (-s, -t, -1)][f]


CUBE_DIRECTIONS = [(1.0, 0.96, 0.92), (1.0, -0.96, -0.92), (-1.0, 0.92, 0.96), (0.96, 1.0, -0.92),
                   (-0.92, -1.0, 0.96), (0.92, -0.96, 1.0), (-0.96, 0.92, -1.0), (0.5, 0.9, 0.98),
                   (-0.3, 0.99, 0.97), (0.3, -2.88, -3.0)]


def cube_texture(sc: Scene) -> object:
    cube = sc.dev.CreateCubeTexture(4, 1, 0, d3d9.D3DFMT_A8R8G8B8, d3d9.D3DPOOL_MANAGED, None)
    for f in range(6):
        texels = np.array([[cube_texel(f, i, j) for i in range(4)] for j in range(4)], dtype="<u4")
        locked = cube.LockRect(f, 0, None, 0)
        locked.pBits[:4, :16] = texels.view(np.uint8).reshape(4, 16)
        cube.UnlockRect(f, 0)
    return cube


def cube_scenes(backend: str, images: dict[str, np.ndarray]) -> None:
    sc = Scene(backend, 32, 32, images)
    cube = cube_texture(sc)
    sc.dev.SetTexture(0, cube)
    sc.point(0)
    sc.stage(0, SEL1, TA, CUR, SEL1, TA, CUR)
    sc.clear(BLACK)
    for cell in range(16):
        x, y = 8 * (cell % 4), 8 * (cell // 4)
        if cell < 6:
            t = [face_direction(cell, 1.0 if k & 1 else -1.0, 1.0 if k & 2 else -1.0) for k in range(4)]
        else:
            t = [CUBE_DIRECTIONS[cell - 6]] * 4
        sc.quad(x, y, x + 8, y + 8, 0xFFFFFFFF, np.array(t, dtype=np.float32))
    sc.dump("cube_faces")
    sc.release()


def sphere_view(dev: IDirect3DDevice9) -> None:
    cot, zn, zf = 1.0 / np.tan(np.float32(np.pi / 8)), 1.0, 10.0
    view = np.eye(4)
    view[3, 2] = 3.0
    proj = np.array([[cot, 0, 0, 0], [0, cot, 0, 0], [0, 0, zf / (zf - zn), 1],
                     [0, 0, -zn * zf / (zf - zn), 0]])
    dev.SetTransform(d3d9.D3DTS_WORLD, np.eye(4))
    dev.SetTransform(d3d9.D3DTS_VIEW, view)
    dev.SetTransform(d3d9.D3DTS_PROJECTION, proj)


def cube_texgen_scenes(backend: str, images: dict[str, np.ndarray]) -> None:
    sc = Scene(backend, 64, 64, images)
    sc.dev.SetRenderState(d3d9.D3DRS_ZENABLE, d3d9.D3DZB_TRUE)
    sc.dev.SetRenderState(d3d9.D3DRS_CULLMODE, d3d9.D3DCULL_CCW)
    cube = cube_texture(sc)
    sc.dev.SetTexture(0, cube)
    sc.point(0)
    sc.stage(0, SEL1, TA, CUR, SEL1, TA, CUR)
    sphere_view(sc.dev)
    mesh = D3DXCreateSphere(sc.dev, 1.0, 16, 16)
    for name, tci, world in (
        ("cube_normal_sphere", d3d9.D3DTSS_TCI_CAMERASPACENORMAL, None),
        ("cube_reflection_sphere", d3d9.D3DTSS_TCI_CAMERASPACEREFLECTIONVECTOR, None),
        ("cube_normal_sphere_rotated", d3d9.D3DTSS_TCI_CAMERASPACENORMAL,
         np.array([[0.8, 0, -0.6, 0], [0, 1, 0, 0], [0.6, 0, 0.8, 0], [0, 0, 0, 1]])),
    ):
        if world is not None:
            sc.dev.SetTransform(d3d9.D3DTS_WORLD, world)
        sc.tss(0, TEXCOORDINDEX=tci)
        sc.clear(BLACK)
        mesh.DrawSubset(0)
        sc.dump(name)
    mesh.Release()
    sc.release()


BUMP_DUDV = [(0, 0), (127, 0), (0, 127), (-127, 0), (0, -127), (64, 64), (-64, 64), (127, -127),
             (-128, 0), (0, -128), (64, -127), (-127, -64), (127, 127), (-64, -64), (32, -32), (-128, -128)]
BUMP_L = [0, 32, 64, 96, 128, 160, 192, 255, 255, 192, 160, 128, 96, 64, 32, 0]
BUMP_MATRIX = (0.25, -0.125, 0.125, 0.25)
BUMP_MATRIX2 = (-0.5, 0.25, 0.25, 0.5)


def bumped_texel(i: int, j: int) -> int:
    return 0xFF000080 | (16 + 32 * i) << 16 | (16 + 32 * j) << 8


def bump_matrix(sc: Scene, m: tuple[float, float, float, float]) -> None:
    sc.tss(0, BUMPENVMAT00=F2DW(m[0]), BUMPENVMAT01=F2DW(m[1]), BUMPENVMAT10=F2DW(m[2]),
           BUMPENVMAT11=F2DW(m[3]))


def dudv_words() -> np.ndarray:
    return np.array([(du & 0xFF) | (dv & 0xFF) << 8 for du, dv in BUMP_DUDV], dtype="<u2").reshape(4, 4)


def bump_scenes(backend: str, images: dict[str, np.ndarray]) -> None:
    sc = Scene(backend, 32, 32, images)
    dudv = dudv_words()
    ldudv = (dudv.astype("<u4") | np.array(BUMP_L, dtype="<u4").reshape(4, 4) << 16).astype("<u4")
    texels = np.array([[bumped_texel(i, j) for i in range(8)] for j in range(8)], dtype="<u4")
    v8u8 = sc.texture(4, 4, 1, d3d9.D3DFMT_V8U8)
    fill(v8u8, 0, None, dudv)
    target = sc.texture(8, 8, 1, d3d9.D3DFMT_A8R8G8B8)
    fill(target, 0, None, texels)
    sc.point(0)
    sc.point(1)
    sc.dev.SetTexture(1, target)
    sc.stage(1, SEL1, TA, CUR, SEL1, TA, CUR)
    sc.dev.SetTexture(0, v8u8)
    sc.tss(0, COLOROP=d3d9.D3DTOP_BUMPENVMAP)
    for name, matrix in (("bumpenvmap", BUMP_MATRIX), ("bumpenvmap_mat2", BUMP_MATRIX2)):
        bump_matrix(sc, matrix)
        sc.clear(BLACK)
        sc.uv_quad(0, 0, 32, 32, 0xFFFFFFFF, 1, 1)
        sc.dump(name)
    sc.tss(0, COLOROP=d3d9.D3DTOP_BUMPENVMAPLUMINANCE)
    bump_matrix(sc, BUMP_MATRIX)
    sc.tss(0, BUMPENVLSCALE=F2DW(0.5), BUMPENVLOFFSET=F2DW(0.25))
    sc.clear(BLACK)
    sc.uv_quad(0, 0, 32, 32, 0xFFFFFFFF, 1, 1)
    sc.dump("bumpenvmapluminance_v8u8")
    # the X8L8V8U8 dumps last: d3d9emu may not create the format (the test of each dump says so)
    x8l8v8u8 = sc.texture(4, 4, 1, d3d9.D3DFMT_X8L8V8U8)
    fill(x8l8v8u8, 0, None, ldudv)
    sc.dev.SetTexture(0, x8l8v8u8)
    sc.clear(BLACK)
    sc.uv_quad(0, 0, 32, 32, 0xFFFFFFFF, 1, 1)
    sc.dump("bumpenvmapluminance_x8l8v8u8")
    lum = sc.texture(1, 1, 1, d3d9.D3DFMT_X8L8V8U8)
    fill(lum, 0, None, np.array([[0x00400000]], dtype="<u4"))
    colour = sc.texture(1, 1, 1, d3d9.D3DFMT_X8R8G8B8)
    fill(colour, 0, None, np.array([[0x00FF80C0]], dtype="<u4"))
    sc.dev.SetTexture(0, lum)
    sc.dev.SetTexture(1, colour)
    bump_matrix(sc, (0.0, 0.5, -0.5, 0.0))
    for scale, offset, name in ((2.0, 0.1, "luminance_scale2_offset0.1"),
                                (10.0, 10.0, "luminance_scale10_offset10"),
                                (1000.0, -1.0, "luminance_scale1000_offset-1")):
        sc.tss(0, BUMPENVLSCALE=F2DW(scale), BUMPENVLOFFSET=F2DW(offset))
        sc.clear(BLACK)
        sc.uv_quad(0, 0, 32, 32, 0xFFFFFFFF, 1, 1)
        sc.dump(name)
    sc.release()


def floor_levels() -> list[np.ndarray]:
    """The 64x64 floor texture's 7 levels: 4x4-texel squares white / dark grey, a red row every 16; each
    smaller level the rounded mean of 2x2 texels of the one above (as texture_scenes.c computes it)."""
    j, i = np.mgrid[0:64, 0:64]
    level = np.where((i // 4 + j // 4) % 2 == 1, 0xFFFFFFFF, 0xFF202020).astype(np.uint32)
    level[j % 16 == 0] = 0xFFFF2020
    levels = [level]
    while levels[-1].shape[0] > 1:
        up = levels[-1].view(np.uint8).reshape(*levels[-1].shape, 4).astype(np.int32)
        total = up[0::2, 0::2] + up[0::2, 1::2] + up[1::2, 0::2] + up[1::2, 1::2]
        levels.append(np.ascontiguousarray(((total + 2) // 4).astype(np.uint8)).view("<u4")[..., 0])
    return levels


def aniso_scenes(backend: str, images: dict[str, np.ndarray]) -> None:
    sc = Scene(backend, 64, 64, images)
    texture = sc.texture(64, 64, 7, d3d9.D3DFMT_A8R8G8B8)
    for level, texels in enumerate(floor_levels()):
        fill(texture, level, None, texels)
    sc.dev.SetTexture(0, texture)
    sc.stage(0, SEL1, TA, CUR, SEL1, TA, CUR)
    zn, zf = np.float32(0.5), np.float32(30.0)
    proj = np.array([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, zf / (zf - zn), 1], [0, 0, -zn * zf / (zf - zn), 0]])
    sc.dev.SetTransform(d3d9.D3DTS_WORLD, np.eye(4))
    sc.dev.SetTransform(d3d9.D3DTS_VIEW, np.eye(4))
    sc.dev.SetTransform(d3d9.D3DTS_PROJECTION, proj)
    sc.ss(0, MAGFILTER=d3d9.D3DTEXF_LINEAR, MIPFILTER=d3d9.D3DTEXF_LINEAR)
    floor = np.array([[-2, -1, 20, 0, 16], [2, -1, 20, 4, 16], [-2, -1, 1, 0, 0], [2, -1, 1, 4, 0]],
                     dtype=np.float32)
    sc.dev.SetFVF(d3d9.D3DFVF_XYZ | d3d9.D3DFVF_TEX1)
    for name, minfilter, anisotropy in (("linear", d3d9.D3DTEXF_LINEAR, 1),
                                        ("anisotropic1", d3d9.D3DTEXF_ANISOTROPIC, 1),
                                        ("anisotropic4", d3d9.D3DTEXF_ANISOTROPIC, 4),
                                        ("anisotropic16", d3d9.D3DTEXF_ANISOTROPIC, 16)):
        sc.ss(0, MINFILTER=minfilter, MAXANISOTROPY=anisotropy)
        sc.clear(0xFF0000FF)
        sc.dev.DrawPrimitiveUP(d3d9.D3DPT_TRIANGLESTRIP, 2, floor, 20)
        sc.dump(name)
    sc.release()


TEXELS_A = np.array([[0xFFFF0000, 0xFF00FF00], [0xFF0000FF, 0xFFFFFFFF]], dtype="<u4")
TEXELS_B = np.array([[0xFF804020, 0xFF208040], [0xFF402080, 0xFF000000]], dtype="<u4")
STAGE_DIFFUSE = 0xFF408020
STAGE_TFACTOR = 0xFF204080


def stage_scenes(backend: str, images: dict[str, np.ndarray]) -> None:
    sc = Scene(backend, 32, 32, images)
    sc.dev.SetRenderState(d3d9.D3DRS_TEXTUREFACTOR, STAGE_TFACTOR)
    sc.clear(BLACK)
    sc.stage(0, d3d9.D3DTOP_ADD, DIFF, TEMP, SEL1, DIFF, CUR)
    sc.uv_quad(0, 0, 16, 16, STAGE_DIFFUSE, 1, 1)
    sc.stage(0, SEL1, TEMP, CUR, SEL1, DIFF, CUR)
    sc.uv_quad(16, 0, 32, 16, STAGE_DIFFUSE, 1, 1)
    sc.stage(0, SEL1, DIFF, CUR, SEL1, TEMP, CUR)
    sc.stage(1, SEL1, CUR | AREP, CUR, SEL1, CUR, CUR)
    sc.uv_quad(0, 16, 16, 32, STAGE_DIFFUSE, 1, 1)
    sc.stage(0, SEL1, TF, CUR, SEL1, DIFF, CUR)
    sc.tss(0, RESULTARG=TEMP)
    sc.stage(1, d3d9.D3DTOP_ADD, CUR, TEMP, SEL1, CUR, CUR)
    sc.uv_quad(16, 16, 32, 32, STAGE_DIFFUSE, 1, 1)
    sc.dump("temp")

    sc.reset_stages()
    sc.clear(BLACK)
    sc.tss(0, CONSTANT=0x80102030)
    sc.tss(1, CONSTANT=0x40302010)
    sc.tss(2, CONSTANT=0x808080FF)
    sc.stage(0, SEL1, CONST, CUR, SEL1, CONST, CUR)
    sc.stage(1, d3d9.D3DTOP_ADD, CUR, CONST, d3d9.D3DTOP_ADD, CUR, CONST)
    sc.stage(2, d3d9.D3DTOP_MODULATE, CUR, CONST, d3d9.D3DTOP_MODULATE, CUR, CONST)
    sc.uv_quad(0, 0, 16, 32, STAGE_DIFFUSE, 1, 1)
    sc.stage(3, SEL1, CUR | AREP, CUR, SEL1, CUR, CUR)
    sc.uv_quad(16, 0, 32, 32, STAGE_DIFFUSE, 1, 1)
    sc.dump("constant_per_stage")

    sc.reset_stages()
    a, b = sc.texture(2, 2, 1, d3d9.D3DFMT_A8R8G8B8), sc.texture(2, 2, 1, d3d9.D3DFMT_A8R8G8B8)
    fill(a, 0, None, TEXELS_A)
    fill(b, 0, None, TEXELS_B)
    sc.point(0)
    sc.stage(0, SEL1, TA, CUR, SEL1, TA, CUR)
    sc.clear(BLACK)
    sc.dev.SetTexture(0, a)
    sc.uv_quad(0, 0, 16, 32, STAGE_DIFFUSE, 1, 1)
    sc.dev.SetTexture(0, b)
    sc.uv_quad(16, 0, 32, 32, STAGE_DIFFUSE, 1, 1)
    sc.dev.SetTexture(0, a)
    sc.uv_quad(8, 12, 24, 20, STAGE_DIFFUSE, 1, 1)
    sc.dump("texture_switch_in_frame")
    sc.release()


def solid_texels(n: int, base: int, step: int, shape: tuple[int, int]) -> np.ndarray:
    k = np.arange(n, dtype=np.uint64)
    return (0xFF000000 | ((base + step * k) & 0x00FFFFFF)).astype("<u4").reshape(shape)


LEVEL0 = solid_texels(64, 0x200000, 0x030201, (8, 8))
LEVEL1 = solid_texels(16, 0x00C000, 0x0A000A, (4, 4))
LEVEL0B = solid_texels(64, 0x002000, 0x010302, (8, 8))
LEVEL0C = solid_texels(64, 0x000020, 0x020103, (8, 8))
PATCH = solid_texels(4, 0xFFFF00, 0x000040, (2, 2))


def dirty_scenes(backend: str, images: dict[str, np.ndarray]) -> None:
    sc = Scene(backend, 32, 32, images)
    texture = sc.texture(8, 8, 2, d3d9.D3DFMT_A8R8G8B8)
    fill(texture, 0, None, LEVEL0)
    fill(texture, 1, None, LEVEL1)
    sc.dev.SetTexture(0, texture)
    sc.ss(0, MINFILTER=d3d9.D3DTEXF_POINT, MAGFILTER=d3d9.D3DTEXF_POINT, MIPFILTER=d3d9.D3DTEXF_POINT)
    sc.stage(0, SEL1, TA, CUR, SEL1, TA, CUR)

    def level_quads(x: float, y: float) -> None:
        sc.uv_quad(x, y, x + 16, y + 16, 0xFFFFFFFF, 1, 1)
        sc.uv_quad(x + 16, y, x + 24, y + 8, 0xFFFFFFFF, 2, 2)

    sc.clear(BLACK)
    level_quads(0, 0)
    sc.dump("frame1")
    fill(texture, 0, None, LEVEL0B)
    sc.clear(BLACK)
    level_quads(0, 0)
    sc.dump("frame2_level0_rewritten")
    fill(texture, 1, RECT(1, 1, 3, 3), PATCH)
    sc.clear(BLACK)
    level_quads(0, 0)
    sc.dump("frame3_level1_rect")
    sc.clear(BLACK)
    level_quads(0, 0)
    fill(texture, 0, None, LEVEL0C)
    level_quads(0, 16)
    sc.dump("rewritten_between_draws")
    sc.release()


SCENES: dict[str, tuple[Callable[[str, dict[str, np.ndarray]], None], list[str]]] = {
    "cube": (cube_scenes, ["cube_faces"]),
    "cube_texgen": (cube_texgen_scenes, ["cube_normal_sphere", "cube_reflection_sphere",
                                         "cube_normal_sphere_rotated"]),
    "bump": (bump_scenes, ["bumpenvmap", "bumpenvmap_mat2", "bumpenvmapluminance_v8u8",
                           "bumpenvmapluminance_x8l8v8u8", "luminance_scale2_offset0.1",
                           "luminance_scale10_offset10", "luminance_scale1000_offset-1"]),
    "aniso": (aniso_scenes, ["linear", "anisotropic1", "anisotropic4", "anisotropic16"]),
    "stages": (stage_scenes, ["temp", "constant_per_stage", "texture_switch_in_frame"]),
    "dirty": (dirty_scenes, ["frame1", "frame2_level0_rewritten", "frame3_level1_rect",
                             "rewritten_between_draws"]),
}
DUMPS = [(group, dump) for group, (_, dumps) in SCENES.items() for dump in dumps]


@dataclass
class Rendered:
    images: dict[str, np.ndarray]
    error: BaseException | None  # what stopped the scene function before its last dump


_RENDERED: dict[tuple[str, str], Rendered] = {}


def rendered(group: str, backend: str) -> Rendered:
    key = (group, backend)
    if key not in _RENDERED:
        images: dict[str, np.ndarray] = {}
        error = None
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", EmulatorWarning)
            try:
                SCENES[group][0](backend, images)
            except Exception as exc:  # reported by the test of every dump the scene did not reach
                error = exc
        _RENDERED[key] = Rendered(images, error)
    return _RENDERED[key]


def oracle(name: str) -> np.ndarray:
    return np.asarray(Image.open(IMAGES / f"{name}.png").convert("RGB"))


# --- tolerances, by dump and backend -------------------------------------------------------------


@dataclass(frozen=True)
class Tolerance:
    """At most ``share`` of the pixels may differ from real D3D9's by more than ``level``/255 on a
    channel, and none by more than ``far``/255."""

    level: int = 1
    share: float = 0.0
    far: int = 255


EXACT = Tolerance(1, 0.0, 1)
# Point-sampled scenes whose texel edges and pixel centres never meet are exact to 1/255 (the cascade's
# 8-bit rounding): measured 0/255 on both backends. The sphere's generated coordinates cross texel edges at
# pixel centres along curves, where a pixel may take the neighbouring texel: measured GL 0, 11 and 11 of
# 4096 pixels (normal, reflection, rotated normal), reference 41, 59 and 72.
TOLERANCES: dict[tuple[str, str], Tolerance] = {}
for _dump in ("cube_normal_sphere", "cube_reflection_sphere", "cube_normal_sphere_rotated"):
    TOLERANCES[(_dump, "gl")] = Tolerance(1, 0.005)
    TOLERANCES[(_dump, "reference")] = Tolerance(1, 0.02)
# LINEAR min filter with LINEAR mips on the grazing floor: GL on llvmpipe (the oracle's rasterizer too)
# measured exact, ANISOTROPIC 1/4/16 included (another GL driver picks its own anisotropic footprint and
# LOD: measure it before widening); the reference's float64 trilinear against llvmpipe's 8-bit weights and
# LOD approximation: 234 of 4096 pixels off by more than 1/255, none by more than 5/255.
for _dump in ("linear", "anisotropic1"):
    TOLERANCES[(_dump, "reference")] = Tolerance(1, 0.06, 6)

# Dumps where d3d9emu differs from real D3D9 on purpose (strict xfail: they fail once they agree).
KNOWN_DIFFERENCES: dict[tuple[str, str], str] = {
    ("anisotropic4", "reference"): "the reference filters D3DTEXF_ANISOTROPIC as LINEAR (issue 12 contract): "
    "30% of the pixels up to 60/255 off where the floor grazes",
    ("anisotropic16", "reference"): "as anisotropic4",
}


def image_problem(got: np.ndarray, expected: np.ndarray, tolerance: Tolerance) -> str | None:
    diff = np.abs(got.astype(np.int16) - expected.astype(np.int16)).max(axis=2)
    share = float((diff > tolerance.level).mean())
    if share <= tolerance.share and int(diff.max()) <= tolerance.far:
        return None
    y, x = np.unravel_index(int(np.argmax(diff)), diff.shape)
    return (f"{share * 100:.2f}% of pixels off by more than {tolerance.level}/255, "
            f"worst {int(diff.max())}/255 at (x={x}, y={y}): got {tuple(got[y, x].tolist())}, "
            f"real D3D9 {tuple(expected[y, x].tolist())}")


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize(("group", "dump"), DUMPS, ids=[d for _, d in DUMPS])
def test_texture_scene_matches_real_d3d9(group: str, dump: str, backend: str) -> None:
    # Tolerance: TOLERANCES[(dump, backend)], else EXACT (1/255 on every channel of every pixel).
    result = rendered(group, backend)
    if dump not in result.images:
        raise AssertionError(f"the scene stopped before dumping {dump!r}: {result.error!r}")
    problem = image_problem(result.images[dump], oracle(dump), TOLERANCES.get((dump, backend), EXACT))
    if (dump, backend) in KNOWN_DIFFERENCES:
        assert problem is not None, f"{dump} on {backend} now matches real D3D9: leave KNOWN_DIFFERENCES"
        pytest.xfail(KNOWN_DIFFERENCES[(dump, backend)])
    assert problem is None, f"{dump} on {backend} differs from real D3D9: {problem}"


def test_reference_filters_anisotropic_as_linear() -> None:
    # the reason of KNOWN_DIFFERENCES' anisotropic dumps: the reference draws them as its LINEAR one
    images = rendered("aniso", "reference").images
    for name in ("anisotropic1", "anisotropic4", "anisotropic16"):
        assert (images[name] == images["linear"]).all(), name


# --- the oracle's images against values worked out by hand ---------------------------------------


def _cells(image: np.ndarray, cell: int) -> Iterator[tuple[int, int, np.ndarray]]:
    for k in range(image.shape[0] // cell * (image.shape[1] // cell)):
        x, y = cell * (k % (image.shape[1] // cell)), cell * (k // (image.shape[1] // cell))
        yield x, y, image[y : y + cell, x : x + cell]


def cube_lookup(d: tuple[float, float, float]) -> tuple[int, int, int]:
    """(face, column, row) that D3D9 reads for direction d: the major axis picks the face, then
    s = sc / |ma|, t = tc / |ma| per face (the D3D9 cube-map conventions, same as face_direction)."""
    x, y, z = d
    ax, ay, az = abs(x), abs(y), abs(z)
    if ax >= ay and ax >= az:
        face, sc, tc, ma = (0, -z, -y, ax) if x > 0 else (1, z, -y, ax)
    elif ay >= az:
        face, sc, tc, ma = (2, x, z, ay) if y > 0 else (3, x, -z, ay)
    else:
        face, sc, tc, ma = (4, x, -y, az) if z > 0 else (5, -x, -y, az)
    u, v = (sc / ma + 1) / 2, (tc / ma + 1) / 2
    return face, min(int(u * 4), 3), min(int(v * 4), 3)


def rgb(colour: int) -> list[int]:
    return [(colour >> 16) & 255, (colour >> 8) & 255, colour & 255]


def test_oracle_cube_faces_follow_the_d3d9_face_conventions() -> None:
    # D3D9 (oracle cube_faces): +X s=-z t=-y, -X s=z t=-y, +Y s=x t=z, -Y s=x t=-z, +Z s=x t=-y,
    # -Z s=-x t=-y, texel row 0 at t=-1; faces 0..5 are D3DCUBEMAP_FACE_POSITIVE_X..NEGATIVE_Z
    image = oracle("cube_faces")
    for k, (_, _, cell) in enumerate(_cells(image, 8)):
        if k < 6:  # the whole face, 2x2 pixels a texel, exactly as stored
            for j in range(4):
                for i in range(4):
                    assert cell[2 * j : 2 * j + 2, 2 * i : 2 * i + 2].reshape(-1, 3).tolist() == \
                        [rgb(cube_texel(k, i, j))] * 4, (k, i, j)
        else:
            assert (cell == rgb(cube_texel(*cube_lookup(CUBE_DIRECTIONS[k - 6])))).all(), k


def bump_expected(matrix: tuple[float, float, float, float], scale: np.ndarray | None = None) -> np.ndarray:
    """The bump scenes by hand: pixel centre (x + 0.5) / 32, bump texel at 4 texels, du dv = byte / 127
    (-128 reads -1), u' = u + du M00 + dv M10, v' = v + du M01 + dv M11, the 8x8 texture point-sampled
    with WRAP, times ``scale`` (4x4, per bump texel) when given."""
    m00, m01, m10, m11 = matrix
    out = np.zeros((32, 32, 3))
    for y in range(32):
        for x in range(32):
            u, v = (x + 0.5) / 32, (y + 0.5) / 32
            k = (y // 8) * 4 + x // 8
            du, dv = (max(c / 127, -1.0) for c in BUMP_DUDV[k])
            u2, v2 = u + du * m00 + dv * m10, v + du * m01 + dv * m11
            colour = np.array(rgb(bumped_texel(int(np.floor(u2 * 8)) % 8, int(np.floor(v2 * 8)) % 8)), float)
            out[y, x] = colour * (1.0 if scale is None else scale[y // 8, x // 8])
    return out


def test_oracle_bumpenvmap_moves_the_next_stage_coordinates() -> None:
    # D3D9 (BUMPENVMAP page; oracle bumpenvmap, bumpenvmap_mat2): exact but for rounding
    for name, matrix in (("bumpenvmap", BUMP_MATRIX), ("bumpenvmap_mat2", BUMP_MATRIX2)):
        assert np.abs(oracle(name) - bump_expected(matrix)).max() <= 1, name


def test_oracle_bumpenvmapluminance_scales_by_the_bump_luminance() -> None:
    # D3D9: the next stage's result times saturate(L LSCALE + LOFFSET), L the bump texel's unsigned
    # luminance byte / 255 (oracle bumpenvmapluminance_x8l8v8u8, LSCALE 0.5, LOFFSET 0.25)
    lum = np.array(BUMP_L, float).reshape(4, 4) / 255
    expected = bump_expected(BUMP_MATRIX, np.clip(lum * 0.5 + 0.25, 0, 1))
    assert np.abs(oracle("bumpenvmapluminance_x8l8v8u8") - expected).max() <= 1


def test_oracle_luminance_matches_windows_fixed_function_bumpmap_test() -> None:
    # Windows (visual.c fixed_function_bumpmap_test, no todo_wine): L 0.25, LSCALE 2, LOFFSET 0.1 on
    # 0x00ff80c0 gives 0x994c72 within 5; LSCALE 10 LOFFSET 10 and LSCALE 1000 LOFFSET -1 saturate to 1
    for name, want, tol in (("luminance_scale2_offset0.1", 0x994C72, 5),
                            ("luminance_scale10_offset10", 0xFF80C0, 1),
                            ("luminance_scale1000_offset-1", 0xFF80C0, 1)):
        image = oracle(name).astype(int)
        assert np.abs(image - rgb(want)).max() <= tol, (name, image[16, 16].tolist())


def test_oracle_temp_reads_zero_until_written() -> None:
    # D3D9 (visual.c test_texture_blending case 4, Windows: TEMP starts as 0x00000000; oracle temp)
    image = oracle("temp").astype(int)
    d, f = np.array(rgb(STAGE_DIFFUSE)), np.array(rgb(STAGE_TFACTOR))
    assert (image[:16, :16] == d).all()  # ADD(DIFFUSE, TEMP)
    assert (image[:16, 16:] == 0).all()  # SELECTARG1 TEMP
    assert (image[16:, :16] == 0).all()  # TEMP's alpha, replicated
    assert (image[16:, 16:] == np.minimum(d + f, 255)).all()  # TEMP written by stage 0, CURRENT kept


def test_oracle_constant_is_per_stage() -> None:
    # stage 0 CONSTANT 0x80102030, + stage 1's 0x40302010, * stage 2's 0x808080ff (oracle constant_per_stage)
    image = oracle("constant_per_stage").astype(int)
    summed = np.array([0x10 + 0x30, 0x20 + 0x20, 0x30 + 0x10, 0x80 + 0x40], float)
    want = np.round(summed * np.array([0x80, 0x80, 0xFF, 0x80]) / 255)
    assert np.abs(image[:, :16] - want[:3]).max() <= 1
    assert np.abs(image[:, 16:] - want[3]).max() <= 1


def _quad_texels(texels: np.ndarray, height: int, width: int) -> np.ndarray:
    """``texels`` ((h, w) D3DCOLORs) point-sampled over a height x width quad running 0..1."""
    h, w = texels.shape
    rows = (np.arange(height) + 0.5) * h // height
    cols = (np.arange(width) + 0.5) * w // width
    picked = texels[rows.astype(int)][:, cols.astype(int)]
    return np.stack([(picked >> s) & 255 for s in (16, 8, 0)], axis=-1).astype(int)


def test_oracle_texture_switched_between_draws_of_one_frame() -> None:
    # each draw samples the texture bound when it was made (oracle texture_switch_in_frame)
    image = oracle("texture_switch_in_frame").astype(int)
    expected = np.concatenate([_quad_texels(TEXELS_A, 32, 16), _quad_texels(TEXELS_B, 32, 16)], axis=1)
    expected[12:20, 8:24] = _quad_texels(TEXELS_A, 8, 16)
    assert (image == expected).all()


def _levels_image(level0: np.ndarray, level1: np.ndarray) -> np.ndarray:
    out = np.zeros((16, 24, 3), int)
    out[:, :16] = _quad_texels(level0, 16, 16)
    out[:8, 16:24] = _quad_texels(np.tile(level1, (2, 2)), 8, 8)
    return out


def test_oracle_rewritten_levels_show_in_the_next_draw_only() -> None:
    # D3D9 (oracle frame1..rewritten_between_draws): LockRect/UnlockRect of level 0 changes it for the
    # draws after it, a draw made before it keeps the old texels. A lock of level 1 alone (a rectangle, or
    # the whole level: same result) shows in no draw until level 0 is locked too: the D3D9 LockRect page
    # says dirty regions are recorded for level zero only; the emulator shows it at once (the test above
    # fails for frame3_level1_rect and rewritten_between_draws on both backends).
    patched = LEVEL1.copy()
    patched[1:3, 1:3] = PATCH
    cases = {"frame1": (LEVEL0, LEVEL1), "frame2_level0_rewritten": (LEVEL0B, LEVEL1),
             "frame3_level1_rect": (LEVEL0B, LEVEL1)}
    for name, (level0, level1) in cases.items():
        assert (oracle(name).astype(int)[:16, :24] == _levels_image(level0, level1)).all(), name
        assert (oracle(name)[16:] == 0).all(), name
    image = oracle("rewritten_between_draws").astype(int)
    assert (image[:16, :24] == _levels_image(LEVEL0B, LEVEL1)).all()
    assert (image[16:, :24] == _levels_image(LEVEL0C, patched)).all()


def test_oracle_anisotropic_filter_with_maxanisotropy_1_is_linear() -> None:
    # The oracle (llvmpipe) draws ANISOTROPIC with MAXANISOTROPY 1 exactly as LINEAR; 4 changes the grazing
    # floor (so the oracle really filters anisotropically: 1214 of 4096 pixels differ from LINEAR, by up to
    # 60/255); 16 draws what 4 draws (this floor's footprint needs no more than 4 samples)
    linear = oracle("linear")
    assert (oracle("anisotropic1") == linear).all()
    assert (np.abs(oracle("anisotropic4").astype(int) - linear).max(axis=2) > 1).sum() > 1000
    assert (oracle("anisotropic16") == oracle("anisotropic4")).all()
