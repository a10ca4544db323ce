"""Textures: creation checks, level and face locks, level surfaces, versions, LOD, priority, references.

What real D3D9 returns was measured on the oracle with tests/golden/texture_probe.c; its results are
tests/golden/texture_probe.hr. ``test_probe_replayed`` makes every creation and lock check of the probe on
an ``errors="return"`` device and compares the HRESULT, except the checks in ``DIFFERENT``, each of which
says why d3d9emu returns something else (Windows recorded differently by Wine's own tests, or a texture
the emulator cannot sample) and has its own test.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from helpers import make_device

from d3d9emu import (
    D3D_OK,
    D3DCUBEMAP_FACE_NEGATIVE_Z,
    D3DCUBEMAP_FACE_POSITIVE_X,
    D3DCUBEMAP_FACE_POSITIVE_Y,
    D3DERR_INVALIDCALL,
    D3DFMT_A8,
    D3DFMT_A8L8,
    D3DFMT_A8R8G8B8,
    D3DFMT_D24S8,
    D3DFMT_DXT1,
    D3DFMT_DXT2,
    D3DFMT_DXT3,
    D3DFMT_DXT4,
    D3DFMT_DXT5,
    D3DFMT_INDEX16,
    D3DFMT_L8,
    D3DFMT_L16,
    D3DFMT_P8,
    D3DFMT_Q8W8V8U8,
    D3DFMT_R5G6B5,
    D3DFMT_R8G8B8,
    D3DFMT_UNKNOWN,
    D3DFMT_V8U8,
    D3DFMT_VERTEXDATA,
    D3DFMT_X1R5G5B5,
    D3DFMT_X4R4G4B4,
    D3DFMT_X8B8G8R8,
    D3DFMT_X8R8G8B8,
    D3DLOCK_DISCARD,
    D3DLOCK_NO_DIRTY_UPDATE,
    D3DLOCK_READONLY,
    D3DPOOL_DEFAULT,
    D3DPOOL_MANAGED,
    D3DPOOL_SCRATCH,
    D3DPOOL_SYSTEMMEM,
    D3DRTYPE_CUBETEXTURE,
    D3DRTYPE_SURFACE,
    D3DRTYPE_TEXTURE,
    D3DTEXF_ANISOTROPIC,
    D3DTEXF_LINEAR,
    D3DTEXF_NONE,
    D3DTEXF_POINT,
    D3DUSAGE_AUTOGENMIPMAP,
    D3DUSAGE_DEPTHSTENCIL,
    D3DUSAGE_DYNAMIC,
    D3DUSAGE_RENDERTARGET,
    D3DUSAGE_WRITEONLY,
    RECT,
    D3DError,
)
from d3d9emu.constants import D3DFMT_A1R5G5B5, D3DFMT_A4R4G4B4, D3DFMT_A8B8G8R8
from d3d9emu.ffp.stages import TextureKind
from d3d9emu.structs import emulator_caps
from d3d9emu.textures import IDirect3DBaseTexture9, box_filter

PROBE = dict(
    line.split() for line in (Path(__file__).parent / "golden" / "texture_probe.hr").read_text().splitlines()
)
MANAGED, DEFAULT, SYSTEMMEM, SCRATCH = D3DPOOL_MANAGED, D3DPOOL_DEFAULT, D3DPOOL_SYSTEMMEM, D3DPOOL_SCRATCH
ARGB = D3DFMT_A8R8G8B8
FAILED_CREATION = 0xDEAD0000


def oracle(check: str) -> int:
    return int(PROBE[check], 16)


@pytest.fixture
def device() -> Any:
    return make_device(16, 16, errors="return", backend="reference")


def hr(result: Any) -> int:
    """The HRESULT of a call on an errors="return" device: D3D_OK for what is not an HRESULT."""
    if isinstance(result, IDirect3DBaseTexture9):
        result.Release()
        return D3D_OK
    if result is None or not isinstance(result, int):
        return D3D_OK
    return int(result)


def tex(device: Any, w: int, h: int, levels: int, usage: int, fmt: int, pool: int) -> int:
    return hr(device.CreateTexture(w, h, levels, usage, fmt, pool, None))


def levels_of(device: Any, w: int, h: int, levels: int, usage: int, fmt: int, pool: int) -> int:
    """The probe's levels_of: the level count, or 0xdead0000 | the HRESULT's low word."""
    texture = device.CreateTexture(w, h, levels, usage, fmt, pool, None)
    if not isinstance(texture, IDirect3DBaseTexture9):
        return FAILED_CREATION | (int(texture) & 0xFFFF)
    count = texture.GetLevelCount()
    texture.Release()
    return count


def cube(device: Any, edge: int, levels: int, usage: int, fmt: int, pool: int) -> int:
    return hr(device.CreateCubeTexture(edge, levels, usage, fmt, pool, None))


def cube_levels(device: Any, edge: int, levels: int, usage: int, fmt: int, pool: int) -> int:
    texture = device.CreateCubeTexture(edge, levels, usage, fmt, pool, None)
    if not isinstance(texture, IDirect3DBaseTexture9):
        return FAILED_CREATION | (int(texture) & 0xFFFF)
    count = texture.GetLevelCount()
    texture.Release()
    return count


def format_check(fmt: int) -> Callable[[Any], int]:
    """The probe's fmt_* check: an 8x8 one-level managed texture of ``fmt``."""
    return lambda d: tex(d, 8, 8, 1, 0, fmt, MANAGED)


MAX = emulator_caps().MaxTextureWidth
CREATION: dict[str, Callable[[Any], int]] = {
    "tex_ok": lambda d: tex(d, 64, 64, 1, 0, ARGB, MANAGED),
    "tex_width_0": lambda d: tex(d, 0, 64, 1, 0, ARGB, MANAGED),
    "tex_height_0": lambda d: tex(d, 64, 0, 1, 0, ARGB, MANAGED),
    "tex_width_max": lambda d: tex(d, MAX, 1, 1, 0, ARGB, MANAGED),
    "tex_width_max_plus_1": lambda d: tex(d, MAX + 1, 1, 1, 0, ARGB, MANAGED),
    "tex_height_max_plus_1": lambda d: tex(d, 1, MAX + 1, 1, 0, ARGB, MANAGED),
    "tex_width_max_plus_1_scratch": lambda d: tex(d, MAX + 1, 1, 1, 0, ARGB, SCRATCH),
    "tex_width_max_plus_1_systemmem": lambda d: tex(d, MAX + 1, 1, 1, 0, ARGB, SYSTEMMEM),
    "tex_npot_5x3": lambda d: tex(d, 5, 3, 1, 0, ARGB, MANAGED),
    "tex_npot_5x3_levels_0": lambda d: levels_of(d, 5, 3, 0, 0, ARGB, MANAGED),
    "tex_npot_5x3_levels_3": lambda d: levels_of(d, 5, 3, 3, 0, ARGB, MANAGED),
    "tex_npot_5x3_levels_4": lambda d: levels_of(d, 5, 3, 4, 0, ARGB, MANAGED),
    "tex_64x64_levels_0": lambda d: levels_of(d, 64, 64, 0, 0, ARGB, MANAGED),
    "tex_64x64_levels_7": lambda d: levels_of(d, 64, 64, 7, 0, ARGB, MANAGED),
    "tex_64x64_levels_8": lambda d: levels_of(d, 64, 64, 8, 0, ARGB, MANAGED),
    "tex_64x64_levels_100": lambda d: levels_of(d, 64, 64, 100, 0, ARGB, MANAGED),
    "tex_64x1_levels_0": lambda d: levels_of(d, 64, 1, 0, 0, ARGB, MANAGED),
    "tex_1x1_levels_0": lambda d: levels_of(d, 1, 1, 0, 0, ARGB, MANAGED),
    **{
        f"fmt_{name}": format_check(fmt)
        for name, fmt in {
            "a8r8g8b8": ARGB,
            "x8r8g8b8": D3DFMT_X8R8G8B8,
            "r5g6b5": D3DFMT_R5G6B5,
            "x1r5g5b5": D3DFMT_X1R5G5B5,
            "a1r5g5b5": D3DFMT_A1R5G5B5,
            "a4r4g4b4": D3DFMT_A4R4G4B4,
            "x4r4g4b4": D3DFMT_X4R4G4B4,
            "a8": D3DFMT_A8,
            "l8": D3DFMT_L8,
            "a8l8": D3DFMT_A8L8,
            "l16": D3DFMT_L16,
            "a8b8g8r8": D3DFMT_A8B8G8R8,
            "x8b8g8r8": D3DFMT_X8B8G8R8,
            "dxt1": D3DFMT_DXT1,
            "dxt2": D3DFMT_DXT2,
            "dxt3": D3DFMT_DXT3,
            "dxt4": D3DFMT_DXT4,
            "dxt5": D3DFMT_DXT5,
            "v8u8": D3DFMT_V8U8,
            "q8w8v8u8": D3DFMT_Q8W8V8U8,
            "r8g8b8": D3DFMT_R8G8B8,
            "p8": D3DFMT_P8,
            "unknown": D3DFMT_UNKNOWN,
            "0x12345": 0x12345,
            "index16": D3DFMT_INDEX16,
            "vertexdata": D3DFMT_VERTEXDATA,
            "d24s8_managed": D3DFMT_D24S8,
        }.items()
    },
    "fmt_d24s8_default_depthstencil": lambda d: tex(d, 8, 8, 1, D3DUSAGE_DEPTHSTENCIL, D3DFMT_D24S8, DEFAULT),
    "fmt_a8r8g8b8_scratch_any": lambda d: tex(d, 8, 8, 1, 0, D3DFMT_D24S8, SCRATCH),
    "dxt1_5x5_managed": lambda d: tex(d, 5, 5, 1, 0, D3DFMT_DXT1, MANAGED),
    "dxt1_2x2_managed": lambda d: tex(d, 2, 2, 1, 0, D3DFMT_DXT1, MANAGED),
    "dxt1_1x1_managed": lambda d: tex(d, 1, 1, 1, 0, D3DFMT_DXT1, MANAGED),
    "dxt1_6x4_managed": lambda d: tex(d, 6, 4, 1, 0, D3DFMT_DXT1, MANAGED),
    "dxt5_5x5_managed": lambda d: tex(d, 5, 5, 1, 0, D3DFMT_DXT5, MANAGED),
    "dxt1_5x5_default": lambda d: tex(d, 5, 5, 1, 0, D3DFMT_DXT1, DEFAULT),
    "dxt1_5x5_systemmem": lambda d: tex(d, 5, 5, 1, 0, D3DFMT_DXT1, SYSTEMMEM),
    "dxt1_5x5_scratch": lambda d: tex(d, 5, 5, 1, 0, D3DFMT_DXT1, SCRATCH),
    "dxt1_16x16_levels_0": lambda d: levels_of(d, 16, 16, 0, 0, D3DFMT_DXT1, MANAGED),
    "dxt1_12x8_levels_0": lambda d: levels_of(d, 12, 8, 0, 0, D3DFMT_DXT1, MANAGED),
    "pool_default": lambda d: tex(d, 8, 8, 1, 0, ARGB, DEFAULT),
    "pool_systemmem": lambda d: tex(d, 8, 8, 1, 0, ARGB, SYSTEMMEM),
    "pool_scratch": lambda d: tex(d, 8, 8, 1, 0, ARGB, SCRATCH),
    "pool_7": lambda d: tex(d, 8, 8, 1, 0, ARGB, 7),
    "usage_rendertarget_default": lambda d: tex(d, 8, 8, 1, D3DUSAGE_RENDERTARGET, ARGB, DEFAULT),
    "usage_rendertarget_managed": lambda d: tex(d, 8, 8, 1, D3DUSAGE_RENDERTARGET, ARGB, MANAGED),
    "usage_rendertarget_systemmem": lambda d: tex(d, 8, 8, 1, D3DUSAGE_RENDERTARGET, ARGB, SYSTEMMEM),
    "usage_rendertarget_scratch": lambda d: tex(d, 8, 8, 1, D3DUSAGE_RENDERTARGET, ARGB, SCRATCH),
    "usage_rendertarget_dxt1": lambda d: tex(d, 8, 8, 1, D3DUSAGE_RENDERTARGET, D3DFMT_DXT1, DEFAULT),
    "usage_dynamic_default": lambda d: tex(d, 8, 8, 1, D3DUSAGE_DYNAMIC, ARGB, DEFAULT),
    "usage_dynamic_managed": lambda d: tex(d, 8, 8, 1, D3DUSAGE_DYNAMIC, ARGB, MANAGED),
    "usage_dynamic_systemmem": lambda d: tex(d, 8, 8, 1, D3DUSAGE_DYNAMIC, ARGB, SYSTEMMEM),
    "usage_dynamic_scratch": lambda d: tex(d, 8, 8, 1, D3DUSAGE_DYNAMIC, ARGB, SCRATCH),
    "usage_dynamic_rendertarget": lambda d: tex(
        d, 8, 8, 1, D3DUSAGE_DYNAMIC | D3DUSAGE_RENDERTARGET, ARGB, DEFAULT
    ),
    "usage_writeonly": lambda d: tex(d, 8, 8, 1, D3DUSAGE_WRITEONLY, ARGB, MANAGED),
    "usage_0x80000000": lambda d: tex(d, 8, 8, 1, 0x80000000, ARGB, MANAGED),
    "usage_depthstencil_a8r8g8b8": lambda d: tex(d, 8, 8, 1, D3DUSAGE_DEPTHSTENCIL, ARGB, DEFAULT),
    "autogen_managed_levels_0": lambda d: levels_of(d, 64, 64, 0, D3DUSAGE_AUTOGENMIPMAP, ARGB, MANAGED),
    "autogen_managed_levels_1": lambda d: levels_of(d, 64, 64, 1, D3DUSAGE_AUTOGENMIPMAP, ARGB, MANAGED),
    "autogen_managed_levels_2": lambda d: levels_of(d, 64, 64, 2, D3DUSAGE_AUTOGENMIPMAP, ARGB, MANAGED),
    "autogen_default_levels_0": lambda d: levels_of(d, 64, 64, 0, D3DUSAGE_AUTOGENMIPMAP, ARGB, DEFAULT),
    "autogen_systemmem": lambda d: levels_of(d, 64, 64, 0, D3DUSAGE_AUTOGENMIPMAP, ARGB, SYSTEMMEM),
    "autogen_scratch": lambda d: levels_of(d, 64, 64, 0, D3DUSAGE_AUTOGENMIPMAP, ARGB, SCRATCH),
    "autogen_dxt1": lambda d: levels_of(d, 64, 64, 0, D3DUSAGE_AUTOGENMIPMAP, D3DFMT_DXT1, MANAGED),
    "autogen_dynamic_default": lambda d: levels_of(
        d, 64, 64, 0, D3DUSAGE_AUTOGENMIPMAP | D3DUSAGE_DYNAMIC, ARGB, DEFAULT
    ),
    "cube_ok": lambda d: cube(d, 16, 0, 0, ARGB, MANAGED),
    "cube_edge_0": lambda d: cube(d, 0, 0, 0, ARGB, MANAGED),
    "cube_edge_max_plus_1": lambda d: cube(d, MAX + 1, 1, 0, ARGB, MANAGED),
    "cube_npot_5": lambda d: cube(d, 5, 1, 0, ARGB, MANAGED),
    "cube_16_levels_0": lambda d: cube_levels(d, 16, 0, 0, ARGB, MANAGED),
    "cube_16_levels_6": lambda d: cube_levels(d, 16, 6, 0, ARGB, MANAGED),
    "cube_5_levels_0": lambda d: cube_levels(d, 5, 0, 0, ARGB, MANAGED),
    "cube_dxt1_16": lambda d: cube(d, 16, 0, 0, D3DFMT_DXT1, MANAGED),
    "cube_unknown_format": lambda d: cube(d, 16, 0, 0, 0x12345, MANAGED),
    "cube_rendertarget_managed": lambda d: cube(d, 16, 1, D3DUSAGE_RENDERTARGET, ARGB, MANAGED),
    "cube_rendertarget_default": lambda d: cube(d, 16, 1, D3DUSAGE_RENDERTARGET, ARGB, DEFAULT),
    "cube_dynamic_managed": lambda d: cube(d, 16, 1, D3DUSAGE_DYNAMIC, ARGB, MANAGED),
    "cube_autogen_levels": lambda d: cube_levels(d, 16, 0, D3DUSAGE_AUTOGENMIPMAP, ARGB, MANAGED),
    "cube_pool_scratch": lambda d: cube(d, 16, 1, 0, ARGB, SCRATCH),
    "cube_pool_systemmem": lambda d: cube(d, 16, 1, 0, ARGB, SYSTEMMEM),
}


def lock_sequence(device: Any) -> dict[str, int]:
    """The probe's "level descriptions, locks" block on a 5x3 managed texture, in its order."""
    t = device.CreateTexture(5, 3, 0, 0, ARGB, MANAGED, None)
    out: dict[str, int] = {}
    for level in range(4):
        out[f"desc_level_{level}"] = hr(t.GetLevelDesc(level))
    out["surface_level_3"] = hr(t.GetSurfaceLevel(3))
    out["lock_level_3"] = hr(t.LockRect(3, None, 0))
    out["unlock_level_3"] = hr(t.UnlockRect(3))
    out["unlock_not_locked"] = hr(t.UnlockRect(0))
    out["lock_level_0"] = hr(t.LockRect(0, None, 0))
    out["lock_level_0_again"] = hr(t.LockRect(0, None, 0))
    out["lock_level_1_while_0_locked"] = hr(t.LockRect(1, None, 0))
    out["unlock_level_1"] = hr(t.UnlockRect(1))
    out["unlock_level_0"] = hr(t.UnlockRect(0))
    out["unlock_level_0_again"] = hr(t.UnlockRect(0))
    out["lock_rect_inside"] = hr(t.LockRect(0, RECT(1, 1, 3, 3), 0))
    out["unlock_rect_inside"] = hr(t.UnlockRect(0))
    for name, rect in (
        ("outside", RECT(0, 0, 65, 1)),
        ("empty", RECT(2, 2, 2, 3)),
        ("inverted", RECT(3, 1, 1, 3)),
    ):
        out[f"lock_rect_{name}"] = hr(t.LockRect(0, rect, 0))
        t.UnlockRect(0)
    for name, flags in (("readonly", D3DLOCK_READONLY), ("discard_managed", D3DLOCK_DISCARD)):
        out[f"lock_{name}"] = hr(t.LockRect(0, None, flags))
        t.UnlockRect(0)
    out["lock_flags_0xffffffff"] = hr(t.LockRect(0, None, 0xFFFFFFFF))
    t.UnlockRect(0)
    out["add_dirty_rect_null"] = hr(t.AddDirtyRect(None))
    out["add_dirty_rect_outside"] = hr(t.AddDirtyRect(RECT(0, 0, 65, 1)))
    return out


def default_pools(device: Any) -> dict[str, int]:
    out: dict[str, int] = {}
    for name, usage, pool in (
        ("default", 0, DEFAULT),
        ("dynamic", D3DUSAGE_DYNAMIC, DEFAULT),
        ("systemmem", 0, SYSTEMMEM),
        ("scratch", 0, SCRATCH),
    ):
        t = device.CreateTexture(8, 8, 0, usage, ARGB, pool, None)
        out[f"{name}_lock"] = hr(t.LockRect(0, None, 0))
        t.UnlockRect(0)
    autogen = device.CreateTexture(64, 64, 0, D3DUSAGE_AUTOGENMIPMAP, ARGB, MANAGED, None)
    out["autogen_lock_level_0"] = hr(autogen.LockRect(0, None, 0))
    autogen.UnlockRect(0)
    out["autogen_lock_level_1"] = hr(autogen.LockRect(1, None, 0))
    out["autogen_desc_level_1"] = hr(autogen.GetLevelDesc(1))
    out["autogen_surface_level_1"] = hr(autogen.GetSurfaceLevel(1))
    out["autogen_set_filter_point"] = hr(autogen.SetAutoGenFilterType(D3DTEXF_POINT))
    out["autogen_set_filter_none"] = hr(autogen.SetAutoGenFilterType(D3DTEXF_NONE))
    out["autogen_set_filter_anisotropic"] = hr(autogen.SetAutoGenFilterType(D3DTEXF_ANISOTROPIC))
    return out


def cube_sequence(device: Any) -> dict[str, int]:
    c = device.CreateCubeTexture(8, 0, 0, ARGB, MANAGED, None)
    out: dict[str, int] = {}
    out["cube_lock_face_5"] = hr(c.LockRect(D3DCUBEMAP_FACE_NEGATIVE_Z, 0, None, 0))
    out["cube_lock_face_0_while_5_locked"] = hr(c.LockRect(D3DCUBEMAP_FACE_POSITIVE_X, 0, None, 0))
    out["cube_lock_face_5_again"] = hr(c.LockRect(D3DCUBEMAP_FACE_NEGATIVE_Z, 0, None, 0))
    out["cube_unlock_face_0"] = hr(c.UnlockRect(D3DCUBEMAP_FACE_POSITIVE_X, 0))
    out["cube_unlock_face_5"] = hr(c.UnlockRect(D3DCUBEMAP_FACE_NEGATIVE_Z, 0))
    out["cube_unlock_face_5_again"] = hr(c.UnlockRect(D3DCUBEMAP_FACE_NEGATIVE_Z, 0))
    out["cube_lock_face_6"] = hr(c.LockRect(6, 0, None, 0))
    out["cube_unlock_face_6"] = hr(c.UnlockRect(6, 0))
    out["cube_lock_level_4"] = hr(c.LockRect(D3DCUBEMAP_FACE_POSITIVE_X, 4, None, 0))
    out["cube_surface_face_6"] = hr(c.GetCubeMapSurface(6, 0))
    out["cube_surface_level_4"] = hr(c.GetCubeMapSurface(D3DCUBEMAP_FACE_POSITIVE_X, 4))
    out["cube_desc_level_3"] = hr(c.GetLevelDesc(3))
    out["cube_desc_level_4"] = hr(c.GetLevelDesc(4))
    out["cube_add_dirty_rect_face_6"] = hr(c.AddDirtyRect(6, None))
    out["cube_add_dirty_rect_null"] = hr(c.AddDirtyRect(D3DCUBEMAP_FACE_POSITIVE_Y, None))
    return out


INVALID = D3DERR_INVALIDCALL
DIFFERENT: dict[str, tuple[int, str]] = {
    "tex_64x64_levels_8": (FAILED_CREATION | (INVALID & 0xFFFF), "Levels beyond the chain"),
    "tex_64x64_levels_100": (FAILED_CREATION | (INVALID & 0xFFFF), "Levels beyond the chain"),
    "tex_npot_5x3_levels_4": (FAILED_CREATION | (INVALID & 0xFFFF), "Levels beyond the chain"),
    "cube_16_levels_6": (FAILED_CREATION | (INVALID & 0xFFFF), "Levels beyond the chain"),
    "fmt_index16": (INVALID, "not a colour format a stage samples"),
    "fmt_d24s8_managed": (INVALID, "depth textures are not emulated"),
    "fmt_d24s8_default_depthstencil": (INVALID, "depth textures are not emulated"),
    "fmt_a8r8g8b8_scratch_any": (INVALID, "depth textures are not emulated"),
    "pool_7": (INVALID, "no D3DPOOL has the value 7"),
    "lock_rect_outside": (INVALID, "Windows 7 (Wine's surface.c test_lockrect_invalid)"),
    "lock_rect_empty": (INVALID, "Windows 7 (Wine's surface.c test_lockrect_invalid)"),
    "lock_rect_inverted": (INVALID, "Windows 7 (Wine's surface.c test_lockrect_invalid)"),
    "cube_lock_level_4": (INVALID, "the level does not exist (the oracle locks another face's level)"),
}


def emulator_results() -> dict[str, int]:
    device = make_device(16, 16, errors="return", backend="reference")
    out = {name: call(device) for name, call in CREATION.items()}
    out.update(lock_sequence(device))
    out.update(default_pools(device))
    out.update(cube_sequence(device))
    return out


def test_probe_replayed() -> None:
    """Every replayed check returns the oracle's value, or what DIFFERENT says and why."""
    results = emulator_results()
    assert len(results) == 147
    wrong = {}
    for name, value in results.items():
        expected = DIFFERENT[name][0] if name in DIFFERENT else oracle(name)
        if value != expected:
            wrong[name] = (hex(value), hex(expected))
    assert wrong == {}
    assert set(DIFFERENT) <= set(results)
    assert all(oracle(name) != value for name, (value, _) in DIFFERENT.items())


# --- the differences, one test each ----------------------------------------------------------------
def test_d3d9_levels_beyond_the_chain_are_rejected(device: Any) -> None:
    """The oracle reports 8 levels for a 64x64 texture asked for 8 (the chain has 7); the D3D9 pages
    allow the chain down to 1x1 at most, so d3d9emu fails the call."""
    assert oracle("tex_64x64_levels_8") == 8
    assert hr(device.CreateTexture(64, 64, 8, 0, ARGB, MANAGED, None)) == INVALID
    raising = make_device(16, 16)
    with pytest.raises(D3DError, match=r"CreateTexture: Levels 8 exceeds the 7 levels"):
        raising.CreateTexture(64, 64, 8, 0, ARGB, MANAGED, None)


def test_d3d9_unlock_of_an_unlocked_level_is_ok_for_2d_textures_only(device: Any) -> None:
    """D3D_OK for a 2D texture's level (unlock_not_locked, unlock_level_0_again), and nothing changes;
    D3DERR_INVALIDCALL for a cube face (cube_unlock_face_5_again)."""
    assert oracle("unlock_not_locked") == oracle("unlock_level_0_again") == D3D_OK
    assert oracle("cube_unlock_face_5_again") == INVALID
    t = device.CreateTexture(4, 4, 1, 0, ARGB, MANAGED, None)
    assert t.UnlockRect(0) == D3D_OK and t.level_version(0, 0) == 0 and not t.locked
    assert t.LockRect(0, None, 0).Pitch == 16
    assert t.UnlockRect(0) == D3D_OK and t.level_version(0, 0) == 1
    assert t.UnlockRect(0) == D3D_OK and t.level_version(0, 0) == 1
    assert t.GetSurfaceLevel(0).UnlockRect() == D3D_OK
    c = device.CreateCubeTexture(4, 1, 0, ARGB, MANAGED, None)
    assert c.UnlockRect(D3DCUBEMAP_FACE_POSITIVE_X, 0) == INVALID
    assert c.GetCubeMapSurface(D3DCUBEMAP_FACE_POSITIVE_X, 0).UnlockRect() == INVALID


def test_d3d9_invalid_lock_rectangles_fail(device: Any) -> None:
    t = device.CreateTexture(4, 4, 1, 0, ARGB, MANAGED, None)
    for rect in (RECT(0, 0, 5, 1), RECT(2, 2, 2, 3), RECT(3, 1, 1, 3), RECT(-1, 0, 1, 1)):
        assert t.LockRect(0, rect, 0) == INVALID
        assert not t.locked


def test_d3d9_depth_and_index_textures_are_not_created(device: Any) -> None:
    """Render-target textures are (tests/test_render_targets.py)."""
    assert tex(device, 8, 8, 1, 0, D3DFMT_INDEX16, MANAGED) == INVALID
    assert tex(device, 8, 8, 1, D3DUSAGE_DEPTHSTENCIL, D3DFMT_D24S8, DEFAULT) == INVALID
    assert tex(device, 8, 8, 1, D3DUSAGE_RENDERTARGET, ARGB, DEFAULT) == D3D_OK


def test_d3d9_cube_lock_of_a_missing_level_fails(device: Any) -> None:
    c = device.CreateCubeTexture(8, 0, 0, ARGB, MANAGED, None)
    assert c.GetLevelCount() == 4
    assert c.LockRect(D3DCUBEMAP_FACE_POSITIVE_X, 4, None, 0) == INVALID
    assert not c.locked


# --- values read back --------------------------------------------------------------------------------
def test_level_descriptions_of_a_5x3_chain() -> None:
    t = make_device(16, 16).CreateTexture(5, 3, 0, 0, ARGB, MANAGED, None)
    descs = [t.GetLevelDesc(i) for i in range(3)]
    assert (
        [(d.Width, d.Height) for d in descs]
        == [
            (oracle("desc_level_0_width"), oracle("desc_level_0_height")),
            (oracle("desc_level_1_width"), oracle("desc_level_1_height")),
            (oracle("desc_level_2_width"), oracle("desc_level_2_height")),
        ]
        == [(5, 3), (2, 1), (1, 1)]
    )
    assert descs[0].Type == oracle("desc_level_0_type") == D3DRTYPE_SURFACE
    assert descs[0].Pool == oracle("desc_level_0_pool") == MANAGED
    assert descs[0].Format == oracle("desc_level_0_format") == ARGB
    assert descs[0].Usage == oracle("desc_level_0_usage") == 0


def test_lock_rect_layout_and_pitch() -> None:
    """pBits is the level in memory order: rows of B, G, R, A at the pitch; writes reach the texels."""
    t = make_device(16, 16).CreateTexture(5, 3, 0, 0, ARGB, MANAGED, None)
    locked = t.LockRect(0, None, 0)
    assert locked.Pitch == 20 and locked.pBits.shape == (3, 20) and locked.pBits.dtype == np.uint8
    locked.pBits[2, 4 * 4 : 4 * 5] = [0x10, 0x20, 0x30, 0x40]
    t.UnlockRect(0)
    assert t.rgba(0, 0)[2, 4].tolist() == [0x30, 0x20, 0x10, 0x40]
    assert t.rgba(0, 0)[0, 0].tolist() == [0, 0, 0, 0]


def test_lock_rect_of_a_sub_rectangle_is_a_view_at_its_offset() -> None:
    """The probe's a8r8g8b8_rect_offset (140) and r5g6b5_rect_offset (70) on 16x16 textures."""
    device = make_device(16, 16)
    for fmt, check, bpp in ((ARGB, "a8r8g8b8_rect_offset", 4), (D3DFMT_R5G6B5, "r5g6b5_rect_offset", 2)):
        t = device.CreateTexture(16, 16, 1, 0, fmt, MANAGED, None)
        whole = t.LockRect(0, None, 0)
        t.UnlockRect(0)
        part = t.LockRect(0, RECT(3, 2, 5, 4), 0)
        assert part.Pitch == whole.Pitch
        assert part.pBits.shape == (2, 2 * bpp)
        offset = part.pBits.__array_interface__["data"][0] - whole.pBits.__array_interface__["data"][0]
        assert offset == oracle(check)
        part.pBits[:] = 0xFF
        t.UnlockRect(0)
        assert int(t.LockRect(0, None, 0).pBits.sum()) == 255 * 4 * bpp
        t.UnlockRect(0)


def test_dxt_lock_rects_are_in_blocks() -> None:
    """A DXT rectangle locks whole 4x4 blocks: (4, 4)-(8, 8) of a 16x16 DXT1 level starts 40 bytes in
    (one row of blocks at pitch 32 and one 8-byte block); a rectangle through blocks rounds out to them
    outside the default pool (dxt1_rect_misaligned_managed: offset 0) and fails in it."""
    device = make_device(16, 16, errors="return")
    for fmt, rect, check in (
        (D3DFMT_DXT1, RECT(4, 4, 8, 8), "dxt1_rect_aligned_offset"),
        (D3DFMT_DXT1, RECT(4, 4, 6, 6), "dxt1_rect_partial_block"),
        (D3DFMT_DXT1, RECT(1, 1, 5, 5), "dxt1_rect_misaligned_managed"),
        (D3DFMT_DXT5, RECT(8, 4, 12, 8), "dxt5_rect_aligned_offset"),
    ):
        t = device.CreateTexture(16, 16, 1, 0, fmt, MANAGED, None)
        whole = t.LockRect(0, None, 0)
        t.UnlockRect(0)
        part = t.LockRect(0, rect, 0)
        offset = part.pBits.__array_interface__["data"][0] - whole.pBits.__array_interface__["data"][0]
        assert offset == oracle(check), check
        t.UnlockRect(0)
    dynamic = device.CreateTexture(16, 16, 1, D3DUSAGE_DYNAMIC, D3DFMT_DXT1, DEFAULT, None)
    assert dynamic.LockRect(0, RECT(1, 1, 5, 5), 0) == INVALID
    assert oracle("dxt1_rect_misaligned_dynamic") == FAILED_CREATION | (INVALID & 0xFFFF)
    locked = dynamic.LockRect(0, RECT(4, 0, 12, 8), 0)
    assert locked.pBits.shape == (2, 16) and locked.Pitch == 32


def test_dxt_texture_decodes_what_was_locked_in() -> None:
    t = make_device(16, 16).CreateTexture(8, 4, 1, 0, D3DFMT_DXT1, MANAGED, None)
    locked = t.LockRect(0, None, 0)
    assert locked.pBits.shape == (1, 16)
    locked.pBits[0, 8:16] = [0x1F, 0x00, 0x1F, 0x00, 0, 0, 0, 0]  # second block: blue
    t.UnlockRect(0)
    rgba = t.rgba(0, 0)
    assert rgba.shape == (4, 8, 4)
    assert rgba[1, 5].tolist() == [0, 0, 255, 255] and rgba[1, 1].tolist() == [0, 0, 0, 255]


def test_versions_move_on_unlock_only_for_the_level_unlocked() -> None:
    """Outside the managed pool an UnlockRect re-uploads exactly the level unlocked."""
    t = make_device(16, 16).CreateTexture(8, 8, 0, D3DUSAGE_DYNAMIC, ARGB, D3DPOOL_DEFAULT, None)
    start = t.version
    assert [t.level_version(0, i) for i in range(4)] == [0, 0, 0, 0]
    t.LockRect(1, None, 0)
    assert t.version == start and t.locked
    t.UnlockRect(1)
    assert [t.level_version(0, i) for i in range(4)] == [0, 1, 0, 0]
    assert t.version == start + 1 and not t.locked


def test_d3d9_managed_texture_dirty_regions_are_recorded_for_level_0_only() -> None:
    """IDirect3DTexture9::LockRect page and the oracle (texture_scenes frame3_level1_rect): a managed
    texture's sublevel lock reaches no draw until level 0 is dirtied, and then every level goes along."""
    t = make_device(16, 16).CreateTexture(8, 8, 0, 0, ARGB, MANAGED, None)
    t.LockRect(1, None, 0)
    t.UnlockRect(1)
    assert [t.level_version(0, i) for i in range(4)] == [0, 0, 0, 0]
    t.LockRect(0, None, 0)
    t.UnlockRect(0)
    assert [t.level_version(0, i) for i in range(4)] == [1, 1, 1, 1]


def test_d3d9_readonly_and_no_dirty_update_locks_leave_the_texture_clean() -> None:
    """D3DLOCK page: READONLY writes nothing, NO_DIRTY_UPDATE adds no dirty region; AddDirtyRect dirties
    every level."""
    t = make_device(16, 16).CreateTexture(8, 8, 0, 0, ARGB, MANAGED, None)
    for flags in (D3DLOCK_READONLY, D3DLOCK_NO_DIRTY_UPDATE):
        t.LockRect(0, None, flags)
        t.UnlockRect(0)
    assert t.level_version(0, 0) == 0
    t.AddDirtyRect(None)
    assert [t.level_version(0, i) for i in range(4)] == [1, 1, 1, 1]


def test_rgba_is_decoded_once_per_level_version() -> None:
    t = make_device(16, 16).CreateTexture(4, 4, 1, 0, ARGB, MANAGED, None)
    first = t.rgba(0, 0)
    assert t.rgba(0, 0) is first
    assert not first.flags.writeable
    t.LockRect(0, None, 0).pBits[0, :4] = [1, 2, 3, 4]
    assert t.rgba(0, 0) is first  # still locked: not yet unlocked, the decoded texels stand
    t.UnlockRect(0)
    second = t.rgba(0, 0)
    assert second is not first and second[0, 0].tolist() == [3, 2, 1, 4]


def test_texture_source_attributes() -> None:
    device = make_device(16, 16)
    t = device.CreateTexture(8, 4, 0, 0, D3DFMT_V8U8, MANAGED, None)
    assert (t.kind, t.width, t.height, t.level_count, t.face_count, t.lod, t.signed) == (
        TextureKind.TEX2D,
        8,
        4,
        4,
        1,
        0,
        True,
    )
    assert t.rgba(0, 0).dtype == np.int8
    c = device.CreateCubeTexture(4, 0, 0, ARGB, MANAGED, None)
    assert (c.kind, c.width, c.height, c.level_count, c.face_count, c.signed) == (
        TextureKind.CUBE,
        4,
        4,
        3,
        6,
        False,
    )


def test_cube_faces_are_separate_memory() -> None:
    c = make_device(16, 16).CreateCubeTexture(4, 1, 0, ARGB, MANAGED, None)
    for face in range(6):
        locked = c.LockRect(face, 0, None, 0)
        assert locked.Pitch == 16
        locked.pBits[:] = np.tile(np.array([0, 0, 40 * face, 255], np.uint8), 4)
        c.UnlockRect(face, 0)
    assert [c.rgba(face, 0)[1, 1, 0] for face in range(6)] == [40 * f for f in range(6)]
    assert [c.level_version(face, 0) for face in range(6)] == [1] * 6
    assert c.GetType() == oracle("cube_get_type") == D3DRTYPE_CUBETEXTURE
    assert c.GetLevelDesc(0).Width == 4


def test_cube_desc_and_pitch() -> None:
    c = make_device(16, 16).CreateCubeTexture(8, 0, 0, ARGB, MANAGED, None)
    assert c.LockRect(D3DCUBEMAP_FACE_NEGATIVE_Z, 0, None, 0).Pitch == oracle("cube_lock_face_5_pitch") == 32
    d = c.GetLevelDesc(3)
    assert (
        (d.Width, d.Type) == (oracle("cube_desc_level_3_width"), oracle("cube_desc_level_3_type")) == (1, 1)
    )


# --- level surfaces and references ----------------------------------------------------------------
def test_surfaces_share_the_texture_reference_count() -> None:
    t = make_device(16, 16).CreateTexture(5, 3, 0, 0, ARGB, MANAGED, None)
    s = t.GetSurfaceLevel(1)
    assert t.AddRef() - 1 == oracle("refs_with_surface") == 2
    t.Release()
    assert s.AddRef() - 1 == oracle("surface_refs") == 2
    s.Release()
    s2 = t.GetSurfaceLevel(1)
    assert (s is s2) == bool(oracle("surface_same_object"))
    assert s.interface_name == "IDirect3DSurface9"
    desc = s.GetDesc()
    assert (desc.Width, desc.Type, desc.Usage) == (
        oracle("surface_desc_width"),
        oracle("surface_desc_type"),
        oracle("surface_desc_usage"),
    )
    assert s2.Release() == oracle("surface_release_1") == 2
    assert s.Release() == oracle("surface_release_2") == 1
    assert t.Release() == oracle("texture_release") == 0
    assert s.is_released and t.is_released


def test_surface_lock_is_the_level_lock() -> None:
    device = make_device(16, 16, errors="return")
    t = device.CreateTexture(5, 3, 0, 0, ARGB, MANAGED, None)
    s = t.GetSurfaceLevel(1)
    locked = s.LockRect(None, 0)
    assert locked.Pitch == 8 and locked.pBits.shape == (1, 8)
    assert t.LockRect(1, None, 0) == oracle("texture_lock_while_surface_locked") == INVALID
    locked.pBits[0, :4] = [9, 8, 7, 6]
    assert t.UnlockRect(1) == oracle("texture_unlock_surface_lock") == D3D_OK
    assert t.rgba(0, 1)[0, 0].tolist() == [7, 8, 9, 6]
    assert s.to_array()[0, 0].tolist() == [7, 8, 9, 6]
    assert s.GetContainer() is t


def test_cube_surface_shares_references() -> None:
    c = make_device(16, 16).CreateCubeTexture(8, 0, 0, ARGB, MANAGED, None)
    s = c.GetCubeMapSurface(D3DCUBEMAP_FACE_POSITIVE_Y, 1)
    assert c.AddRef() - 1 == oracle("cube_refs_with_surface") == 2
    c.Release()
    s.Release()
    assert c.Release() == oracle("cube_release") == 0


# --- LOD, priority, type, autogen --------------------------------------------------------------------
def test_d3d9_lod_is_kept_by_managed_textures_only() -> None:
    device = make_device(16, 16)
    t = device.CreateTexture(5, 3, 0, 0, ARGB, MANAGED, None)
    assert t.GetLOD() == oracle("lod_initial") == 0
    assert t.SetLOD(1) == oracle("set_lod_1_returns") == 0
    assert t.GetLOD() == oracle("lod_after_1") == 1 == t.lod
    assert t.SetLOD(100) == oracle("set_lod_100_returns") == 1
    assert t.GetLOD() == oracle("lod_after_100") == 2
    for pool, check in ((DEFAULT, "default"), (SYSTEMMEM, "systemmem")):
        other = device.CreateTexture(8, 8, 0, 0, ARGB, pool, None)
        assert other.SetLOD(2) == oracle(f"{check}_set_lod_returns") == 0
        assert other.GetLOD() == oracle(f"{check}_lod_after") == 0


def test_d3d9_priority_is_kept_by_managed_textures_only() -> None:
    device = make_device(16, 16)
    t = device.CreateTexture(5, 3, 0, 0, ARGB, MANAGED, None)
    assert t.GetPriority() == oracle("priority_initial") == 0
    assert t.SetPriority(5) == oracle("set_priority_5_returns") == 0
    assert t.GetPriority() == oracle("priority_after_5") == 5
    other = device.CreateTexture(8, 8, 0, 0, ARGB, DEFAULT, None)
    assert other.SetPriority(5) == oracle("default_set_priority_returns") == 0
    assert other.GetPriority() == oracle("default_priority_after") == 0
    t.PreLoad()


def test_get_type() -> None:
    assert make_device(16, 16).CreateTexture(4, 4, 1, 0, ARGB, MANAGED, None).GetType() == oracle("get_type")
    assert oracle("get_type") == D3DRTYPE_TEXTURE


def test_d3d9_autogenmipmap_reports_one_level_and_samples_a_box_filtered_chain() -> None:
    device = make_device(16, 16)
    t = device.CreateTexture(4, 2, 0, D3DUSAGE_AUTOGENMIPMAP, ARGB, MANAGED, None)
    assert t.GetLevelCount() == 1 and t.level_count == 3
    assert t.GetAutoGenFilterType() == oracle("autogen_filter_initial_autogen") == D3DTEXF_LINEAR
    locked = t.LockRect(0, None, 0)
    # B, G, R, A texels: red 0, 100, 200, 255 in row 0; 50 everywhere in row 1
    locked.pBits[0, 2::4] = [0, 100, 200, 255]
    locked.pBits[1, 2::4] = 50
    locked.pBits[:, 3::4] = 255
    t.UnlockRect(0)
    t.GenerateMipSubLevels()
    assert t.rgba(0, 1)[:, :, 0].tolist() == [[(0 + 100 + 50 + 50 + 2) // 4, (200 + 255 + 50 + 50 + 2) // 4]]
    assert t.rgba(0, 2)[:, :, 0].tolist() == [[(50 + 139 + 1) // 2]]
    assert t.level_version(0, 2) == t.level_version(0, 0) == 1
    assert t.SetAutoGenFilterType(D3DTEXF_POINT) == D3D_OK
    assert t.GetAutoGenFilterType() == oracle("autogen_filter_after_point") == D3DTEXF_POINT
    assert t.rgba(0, 1)[:, :, 0].tolist() == [[0, 200]]
    raising = make_device(16, 16)
    with pytest.raises(D3DError, match="Level 1 does not exist"):
        raising.CreateTexture(4, 4, 0, D3DUSAGE_AUTOGENMIPMAP, ARGB, MANAGED, None).LockRect(1, None, 0)


def test_autogen_filter_of_a_plain_texture_stays_none() -> None:
    t = make_device(16, 16).CreateTexture(4, 4, 0, 0, ARGB, MANAGED, None)
    assert t.GetAutoGenFilterType() == oracle("autogen_filter_initial") == D3DTEXF_NONE
    assert t.SetAutoGenFilterType(D3DTEXF_POINT) == oracle("set_autogen_filter_point_plain") == D3D_OK
    t.GenerateMipSubLevels()
    assert t.GetLevelCount() == 3


def test_box_filter_of_odd_sizes() -> None:
    """5x3 -> 2x1: boxes of the first 4 columns and 2 rows; 1-wide dimensions stay 1."""
    rgba = np.arange(5 * 3 * 4, dtype=np.uint8).reshape(3, 5, 4)
    half = box_filter(rgba)
    assert half.shape == (1, 2, 4)
    assert half[0, 0, 0] == (rgba[0, 0, 0] + rgba[0, 1, 0] + rgba[1, 0, 0] + rgba[1, 1, 0] + 2) // 4
    assert box_filter(np.zeros((1, 1, 4), np.uint8)).shape == (1, 1, 4)


# --- errors name the method and the argument -------------------------------------------------------
def test_failures_name_the_method_and_argument() -> None:
    device = make_device(16, 16)
    t = device.CreateTexture(4, 4, 1, 0, ARGB, MANAGED, None)
    with pytest.raises(D3DError, match=r"IDirect3DTexture9::LockRect: Level 1 does not exist"):
        t.LockRect(1, None, 0)
    with pytest.raises(D3DError, match=r"IDirect3DDevice9::CreateTexture: a D3DFMT_DXT1 texture of 5x5"):
        device.CreateTexture(5, 5, 1, 0, D3DFMT_DXT1, MANAGED, None)
    with pytest.raises(D3DError, match=r"CreateTexture: Format 74565 is not a texture format"):
        device.CreateTexture(4, 4, 1, 0, 0x12345, MANAGED, None)
    with pytest.raises(D3DError, match=r"CreateCubeTexture: FaceType|CreateCubeTexture: the size 0x0"):
        device.CreateCubeTexture(0, 1, 0, ARGB, MANAGED, None)
    c = device.CreateCubeTexture(4, 1, 0, ARGB, MANAGED, None)
    with pytest.raises(D3DError, match=r"IDirect3DCubeTexture9::LockRect: FaceType 6"):
        c.LockRect(6, 0, None, 0)
    t.Release()
    with pytest.raises(D3DError, match="released"):
        t.GetLevelCount()
