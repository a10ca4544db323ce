"""Volume textures: CreateVolumeTexture, LockBox layout, and sampling on both backends.

The sampled values are computed by hand from D3D9's conventions: slice k of a level of depth d has its
centre at w = (k + 0.5) / d; POINT takes slice floor(w d), LINEAR weighs the two slices around
w d - 0.5; D3DSAMP_ADDRESSW addresses the slices as ADDRESSU addresses columns.
"""

from __future__ import annotations

import numpy as np
import pytest
from helpers import make_device

from d3d9emu import D3DError, IDirect3DDevice9
from d3d9emu.constants import (
    D3DCLEAR_TARGET,
    D3DERR_INVALIDCALL,
    D3DERR_NOTAVAILABLE,
    D3DFMT_A8R8G8B8,
    D3DFMT_DXT1,
    D3DFMT_R5G6B5,
    D3DFVF_TEX1,
    D3DFVF_TEXCOORDSIZE3,
    D3DFVF_XYZRHW,
    D3DPOOL_DEFAULT,
    D3DPOOL_MANAGED,
    D3DPOOL_SCRATCH,
    D3DPOOL_SYSTEMMEM,
    D3DPT_TRIANGLESTRIP,
    D3DPTEXTURECAPS_MIPVOLUMEMAP,
    D3DPTEXTURECAPS_VOLUMEMAP,
    D3DRS_LIGHTING,
    D3DRTYPE_VOLUME,
    D3DRTYPE_VOLUMETEXTURE,
    D3DSAMP_ADDRESSU,
    D3DSAMP_ADDRESSV,
    D3DSAMP_ADDRESSW,
    D3DSAMP_BORDERCOLOR,
    D3DSAMP_MAGFILTER,
    D3DSAMP_MINFILTER,
    D3DSAMP_MIPFILTER,
    D3DTA_TEXTURE,
    D3DTADDRESS_BORDER,
    D3DTADDRESS_CLAMP,
    D3DTADDRESS_MIRROR,
    D3DTADDRESS_WRAP,
    D3DTEXF_LINEAR,
    D3DTEXF_POINT,
    D3DTOP_SELECTARG1,
    D3DTSS_ALPHAARG1,
    D3DTSS_ALPHAOP,
    D3DTSS_COLORARG1,
    D3DTSS_COLOROP,
    D3DUSAGE_AUTOGENMIPMAP,
    D3DUSAGE_DYNAMIC,
)
from d3d9emu.structs import D3DBOX, emulator_caps

BACKENDS = ("gl", "reference")
SIZE = 8
# texel (x, y, z) of the 2x2x2 texture, RGBA bytes: slice 0 reddish, slice 1 greenish
TEXELS = {
    (0, 0, 0): (200, 0, 0, 255),
    (1, 0, 0): (180, 20, 0, 255),
    (0, 1, 0): (160, 40, 0, 255),
    (1, 1, 0): (140, 60, 0, 255),
    (0, 0, 1): (0, 200, 100, 255),
    (1, 0, 1): (0, 180, 120, 255),
    (0, 1, 1): (0, 160, 140, 255),
    (1, 1, 1): (0, 140, 160, 255),
}
BORDER = (10, 20, 30, 255)


def argb(rgba: tuple[int, int, int, int]) -> int:
    r, g, b, a = rgba
    return (a << 24) | (r << 16) | (g << 8) | b


def volume_2x2x2(device: IDirect3DDevice9) -> object:
    texture = device.CreateVolumeTexture(2, 2, 2, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, None)
    locked = texture.LockBox(0, None, 0)
    for (x, y, z), color in TEXELS.items():
        locked.pBits[z, y, 4 * x : 4 * x + 4] = np.array([argb(color)], dtype="<u4").view(np.uint8)
    texture.UnlockBox(0)
    return texture


def setup(device: IDirect3DDevice9, texture: object, filter_: int, address_w: int = D3DTADDRESS_WRAP) -> None:
    device.SetRenderState(D3DRS_LIGHTING, 0)
    device.SetTexture(0, texture)
    device.SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1)
    device.SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TEXTURE)
    device.SetTextureStageState(0, D3DTSS_ALPHAOP, D3DTOP_SELECTARG1)
    device.SetTextureStageState(0, D3DTSS_ALPHAARG1, D3DTA_TEXTURE)
    for state in (D3DSAMP_MAGFILTER, D3DSAMP_MINFILTER):
        device.SetSamplerState(0, state, filter_)
    device.SetSamplerState(0, D3DSAMP_ADDRESSU, D3DTADDRESS_CLAMP)
    device.SetSamplerState(0, D3DSAMP_ADDRESSV, D3DTADDRESS_CLAMP)
    device.SetSamplerState(0, D3DSAMP_ADDRESSW, address_w)
    device.SetSamplerState(0, D3DSAMP_BORDERCOLOR, argb(BORDER))


def draw(device: IDirect3DDevice9, uv0: tuple[float, float], uv1: tuple[float, float],
         w: float) -> np.ndarray:
    """A SIZE x SIZE XYZRHW quad, u and v from uv0 (top left) to uv1, w constant; the image (RGBA)."""
    dtype = np.dtype([("p", "<f4", 4), ("t", "<f4", 3)])
    v = np.zeros(4, dtype)
    lo, hi = -0.5, SIZE - 0.5
    v["p"] = [[lo, lo, 0.5, 1], [hi, lo, 0.5, 1], [lo, hi, 0.5, 1], [hi, hi, 0.5, 1]]
    (u0, v0), (u1, v1) = uv0, uv1
    v["t"] = [[u0, v0, w], [u1, v0, w], [u0, v1, w], [u1, v1, w]]
    device.SetFVF(D3DFVF_XYZRHW | D3DFVF_TEX1 | D3DFVF_TEXCOORDSIZE3(0))
    device.Clear(0, None, D3DCLEAR_TARGET, 0xFF000000, 1.0, 0)
    device.BeginScene()
    device.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, v, v.itemsize)
    device.EndScene()
    image = device.GetRenderTarget(0).to_array()
    return image


def rgb(color: tuple[int, ...]) -> list[int]:
    return list(color[:3])


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize(("w", "z"), [(0.25, 0), (0.75, 1), (0.49, 0), (0.51, 1)])
def test_point_w_selects_the_slice(backend: str, w: float, z: int) -> None:
    device = make_device(SIZE, SIZE, backend=backend)
    setup(device, volume_2x2x2(device), D3DTEXF_POINT)
    image = draw(device, (0.0, 0.0), (1.0, 1.0), w)
    # pixels (2, 2) and (5, 5): u = v = 0.3125 and 0.6875, texels 0 and 1 (exact: POINT)
    assert image[2, 2, :3].tolist() == rgb(TEXELS[(0, 0, z)]), backend
    assert image[2, 5, :3].tolist() == rgb(TEXELS[(1, 0, z)]), backend
    assert image[5, 2, :3].tolist() == rgb(TEXELS[(0, 1, z)]), backend
    assert image[5, 5, :3].tolist() == rgb(TEXELS[(1, 1, z)]), backend
    device.Release()


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize(("w", "weight"), [(0.5, 0.5), (0.375, 0.25), (0.625, 0.75)])
def test_linear_blends_between_slices(backend: str, w: float, weight: float) -> None:
    """At u = v = 0.25 (texel (0, 0)'s centre) LINEAR weighs slice 1 by w * 2 - 0.5."""
    device = make_device(SIZE, SIZE, backend=backend)
    setup(device, volume_2x2x2(device), D3DTEXF_LINEAR)
    image = draw(device, (0.25, 0.25), (0.25, 0.25), w)
    near, far = np.array(TEXELS[(0, 0, 0)][:3]), np.array(TEXELS[(0, 0, 1)][:3])
    expected = (1.0 - weight) * near + weight * far
    # tolerance 1: the rounding of the blended value to 8 bits
    assert np.abs(image[4, 4, :3].astype(float) - expected).max() <= 1.0, (backend, image[4, 4, :3], expected)
    device.Release()


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize(
    ("mode", "w", "z"),
    [
        (D3DTADDRESS_WRAP, 1.25, 0),
        (D3DTADDRESS_WRAP, -0.25, 1),
        (D3DTADDRESS_CLAMP, 1.25, 1),
        (D3DTADDRESS_CLAMP, -0.25, 0),
        (D3DTADDRESS_MIRROR, 1.25, 1),
        (D3DTADDRESS_MIRROR, -0.25, 0),
        (D3DTADDRESS_MIRROR, 1.75, 0),
        (D3DTADDRESS_BORDER, 1.25, None),
        (D3DTADDRESS_BORDER, -0.25, None),
        (D3DTADDRESS_BORDER, 0.75, 1),
    ],
)
def test_addressw_modes(backend: str, mode: int, w: float, z: int | None) -> None:
    """POINT at slice index floor(2 w): WRAP mod 2, CLAMP to [0, 1], MIRROR with period 4, BORDER the
    border colour outside [0, 1]."""
    device = make_device(SIZE, SIZE, backend=backend)
    setup(device, volume_2x2x2(device), D3DTEXF_POINT, address_w=mode)
    image = draw(device, (0.0, 0.0), (1.0, 1.0), w)
    expected = BORDER if z is None else TEXELS[(1, 1, z)]
    assert image[5, 5, :3].tolist() == rgb(expected), (backend, mode, w)
    device.Release()


LEVEL_COLORS = [(200, 0, 0, 255), (0, 200, 0, 255), (0, 0, 200, 255)]


def volume_with_levels(device: IDirect3DDevice9) -> object:
    """A 4x4x4 texture of 3 levels (4x4x4, 2x2x2, 1x1x1), each level one colour."""
    texture = device.CreateVolumeTexture(4, 4, 4, 0, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, None)
    assert texture.GetLevelCount() == 3
    for level, color in enumerate(LEVEL_COLORS):
        locked = texture.LockBox(level, None, 0)
        locked.pBits.view("<u4")[...] = argb(color)
        texture.UnlockBox(level)
    return texture


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize(("span", "level"), [(1.0, 0), (4.0, 1), (8.0, 2)])
def test_mip_level_chosen_by_minification(backend: str, span: float, level: int) -> None:
    """u and v over ``span`` texture widths across 8 pixels: rho = 4 span / 8, POINT mip level log2(rho)."""
    device = make_device(SIZE, SIZE, backend=backend)
    setup(device, volume_with_levels(device), D3DTEXF_POINT)
    device.SetSamplerState(0, D3DSAMP_ADDRESSU, D3DTADDRESS_WRAP)
    device.SetSamplerState(0, D3DSAMP_ADDRESSV, D3DTADDRESS_WRAP)
    device.SetSamplerState(0, D3DSAMP_MIPFILTER, D3DTEXF_POINT)
    image = draw(device, (0.0, 0.0), (span, span), 0.4)
    assert image[3, 3, :3].tolist() == rgb(LEVEL_COLORS[level]), (backend, span)
    device.Release()


@pytest.mark.parametrize("backend", BACKENDS)
def test_unlock_reaches_the_next_draw(backend: str) -> None:
    device = make_device(SIZE, SIZE, backend=backend)
    texture = volume_2x2x2(device)
    setup(device, texture, D3DTEXF_POINT)
    assert draw(device, (0.0, 0.0), (1.0, 1.0), 0.75)[5, 5, :3].tolist() == rgb(TEXELS[(1, 1, 1)])
    volume = texture.GetVolumeLevel(0)
    box = D3DBOX(Left=1, Top=1, Right=2, Bottom=2, Front=1, Back=2)
    locked = volume.LockBox(box, 0)
    locked.pBits[0, 0, :4] = np.array([argb((1, 2, 3, 255))], dtype="<u4").view(np.uint8)
    volume.UnlockBox()
    assert draw(device, (0.0, 0.0), (1.0, 1.0), 0.75)[5, 5, :3].tolist() == [1, 2, 3]
    device.Release()


# --- creation, descriptions and locks ----------------------------------------------------------------
def test_caps_report_volume_maps() -> None:
    caps = emulator_caps()
    assert caps.TextureCaps & D3DPTEXTURECAPS_VOLUMEMAP
    assert caps.TextureCaps & D3DPTEXTURECAPS_MIPVOLUMEMAP
    assert caps.VolumeTextureFilterCaps == caps.TextureFilterCaps
    assert caps.VolumeTextureAddressCaps == caps.TextureAddressCaps
    assert caps.MaxVolumeExtent == 2048


def test_mip_chain_halves_width_height_and_depth() -> None:
    device = make_device(8, 8)
    texture = device.CreateVolumeTexture(8, 4, 2, 0, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, None)
    assert texture.GetType() == D3DRTYPE_VOLUMETEXTURE
    assert texture.GetLevelCount() == 4
    sizes = [(d.Width, d.Height, d.Depth) for d in (texture.GetLevelDesc(i) for i in range(4))]
    assert sizes == [(8, 4, 2), (4, 2, 1), (2, 1, 1), (1, 1, 1)]
    desc = texture.GetLevelDesc(1)
    expected = (D3DFMT_A8R8G8B8, D3DRTYPE_VOLUME, D3DPOOL_MANAGED, 0)
    assert (desc.Format, desc.Type, desc.Pool, desc.Usage) == expected
    volume = texture.GetVolumeLevel(2)
    assert (volume.GetDesc().Width, volume.GetDesc().Depth) == (2, 1)
    assert volume.GetContainer() is texture
    assert texture.GetVolumeLevel(2) is volume  # one object per level
    with pytest.raises(D3DError, match="Level 4 does not exist"):
        texture.GetLevelDesc(4)
    device.Release()


def test_lock_box_layout_and_pitches() -> None:
    device = make_device(8, 8)
    texture = device.CreateVolumeTexture(3, 5, 2, 1, 0, D3DFMT_R5G6B5, D3DPOOL_SYSTEMMEM, None)
    locked = texture.LockBox(0, None, 0)
    # rows of 3 texels of 2 bytes, padded to 4-byte pitches as 2D levels are; a slice is 5 such rows
    assert (locked.RowPitch, locked.SlicePitch) == (8, 40)
    assert locked.pBits.shape == (2, 5, 8)
    assert locked.pBits.dtype == np.uint8
    locked.pBits[1, 4, 4:6] = [0x1F, 0x00]  # texel (2, 4, 1): blue 31
    texture.UnlockBox(0)
    texels = texture.GetVolumeLevel(0).to_array()
    assert texels.shape == (2, 5, 3, 4)
    assert texels[1, 4, 2].tolist() == [0, 0, 255, 255]
    assert texels[0, 0, 0].tolist() == [0, 0, 0, 255]
    box = D3DBOX(Left=1, Top=2, Right=3, Bottom=4, Front=1, Back=2)
    part = texture.LockBox(0, box, 0)
    assert (part.RowPitch, part.SlicePitch) == (8, 40)
    assert part.pBits.shape == (1, 2, 4)
    texture.UnlockBox(0)
    device.Release()


def test_lock_errors() -> None:
    device = make_device(8, 8)
    texture = device.CreateVolumeTexture(2, 2, 2, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, None)
    with pytest.raises(D3DError, match="pBox"):
        texture.LockBox(0, D3DBOX(Left=0, Top=0, Right=2, Bottom=2, Front=0, Back=3), 0)
    with pytest.raises(D3DError, match="pBox"):
        texture.LockBox(0, D3DBOX(Left=1, Top=0, Right=1, Bottom=2, Front=0, Back=1), 0)
    texture.LockBox(0, None, 0)
    with pytest.raises(D3DError, match="already locked"):
        texture.LockBox(0, None, 0)
    texture.UnlockBox(0)
    # D3D9: a volume level that is not locked does not unlock (Wine's volume.c: INVALIDCALL)
    with pytest.raises(D3DError, match="not locked") as error:
        texture.UnlockBox(0)
    assert error.value.hr == D3DERR_INVALIDCALL
    default = device.CreateVolumeTexture(2, 2, 2, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT, None)
    with pytest.raises(D3DError, match="DYNAMIC"):
        default.LockBox(0, None, 0)
    dynamic = device.CreateVolumeTexture(2, 2, 2, 1, D3DUSAGE_DYNAMIC, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT, None)
    assert dynamic.LockBox(0, None, 0).RowPitch == 8
    dynamic.UnlockBox(0)
    texture.AddDirtyBox(None)
    with pytest.raises(D3DError, match="pBox"):
        texture.AddDirtyBox(D3DBOX(Left=0, Top=0, Right=3, Bottom=1, Front=0, Back=1))
    device.Release()


@pytest.mark.parametrize(
    ("size", "usage", "fmt", "pool", "hr"),
    [
        ((0, 2, 2), 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, D3DERR_INVALIDCALL),
        ((2, 0, 2), 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, D3DERR_INVALIDCALL),
        ((2, 2, 0), 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, D3DERR_INVALIDCALL),
        ((2, 2, 2049), 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, D3DERR_NOTAVAILABLE),
        ((2049, 2, 2), 0, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT, D3DERR_NOTAVAILABLE),
        ((4, 4, 4), 0, D3DFMT_DXT1, D3DPOOL_MANAGED, D3DERR_NOTAVAILABLE),
        ((4, 4, 4), D3DUSAGE_AUTOGENMIPMAP, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, D3DERR_INVALIDCALL),
    ],
)
def test_creation_errors(size: tuple[int, int, int], usage: int, fmt: int, pool: int, hr: int) -> None:
    device = make_device(8, 8)
    with pytest.raises(D3DError, match="CreateVolumeTexture") as error:
        device.CreateVolumeTexture(*size, 1, usage, fmt, pool, None)
    assert error.value.hr == hr
    device.Release()


def test_scratch_volume_may_exceed_max_volume_extent() -> None:
    """As 2D scratch textures may exceed MaxTextureWidth (texture_probe tex_width_max_plus_1_scratch)."""
    device = make_device(8, 8)
    texture = device.CreateVolumeTexture(1, 1, 2049, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_SCRATCH, None)
    assert texture.GetLevelDesc(0).Depth == 2049
    with pytest.raises(D3DError, match="Levels 3 exceeds the 2 levels"):
        device.CreateVolumeTexture(2, 1, 2, 3, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, None)
    device.Release()


def test_update_texture_copies_every_level_of_a_volume() -> None:
    device = make_device(8, 8)
    source = device.CreateVolumeTexture(4, 2, 2, 0, 0, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM, None)
    for level in range(source.GetLevelCount()):
        locked = source.LockBox(level, None, 0)
        locked.pBits[...] = np.arange(locked.pBits.size, dtype=np.uint8).reshape(locked.pBits.shape) + level
        source.UnlockBox(level)
    target = device.CreateVolumeTexture(4, 2, 2, 0, 0, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT, None)
    device.UpdateTexture(source, target)
    for level in range(3):
        copied = target.GetVolumeLevel(level).to_array()
        assert np.array_equal(copied, source.GetVolumeLevel(level).to_array()), level
    flat = device.CreateVolumeTexture(4, 2, 1, 0, 0, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT, None)
    with pytest.raises(D3DError, match="4x2x2, level 0 of the destination 4x2x1"):
        device.UpdateTexture(source, flat)
    device.Release()
