# ruff: noqa: F403, F405  (the port reads as C++ does: every D3D9 name from one star import)
"""docs/porting.md's "Textures" rows: each C++ -> Python line of Tut05_Textures-style code, run."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from d3d9emu import *  # #include <d3dx9.h>
from d3d9emu.headless import headless_device, to_rgb_array


@pytest.fixture
def dev() -> Iterator[IDirect3DDevice9]:
    device = headless_device(16, 16)
    yield device
    device.Release()


def test_texture_pointer_typedefs_are_the_classes() -> None:
    g_pTexture: LPDIRECT3DTEXTURE9 | None = NULL
    assert g_pTexture is None
    assert LPDIRECT3DTEXTURE9 is IDirect3DTexture9 and LPDIRECT3DBASETEXTURE9 is IDirect3DBaseTexture9


def test_d3dxcreatetexturefromfile_returns_the_texture(dev: IDirect3DDevice9, tmp_path: Path) -> None:
    Image.new("RGB", (8, 4), (10, 20, 30)).save(tmp_path / "banana.bmp")
    g_pTexture = D3DXCreateTextureFromFile(dev, str(tmp_path / "banana.bmp"))
    desc = g_pTexture.GetLevelDesc(0)
    assert (desc.Width, desc.Height, g_pTexture.GetLevelCount()) == (8, 4, 4)  # the whole mip chain
    rect = g_pTexture.LockRect(0, NULL, D3DLOCK_READONLY)
    assert desc.Format == D3DFMT_X8R8G8B8  # a 24-bit BMP: what D3DX makes of it
    assert rect.pBits[0, :3].tolist() == [30, 20, 10]  # B, G, R of the BMP's texel
    g_pTexture.UnlockRect(0)
    assert g_pTexture.Release() == 0


def test_d3dxcreatetexturefromfile_failure_raises_or_returns_the_hresult(tmp_path: Path) -> None:
    raising = headless_device(8, 8)
    with pytest.raises(D3DError) as failure:
        D3DXCreateTextureFromFile(raising, str(tmp_path / "missing.bmp"))
    assert failure.value.hr == D3DXERR_INVALIDDATA
    returning = headless_device(8, 8, errors="return")
    assert FAILED(D3DXCreateTextureFromFile(returning, str(tmp_path / "missing.bmp")))
    raising.Release()
    returning.Release()


def test_createtexture_and_lockrect_of_a_level(dev: IDirect3DDevice9) -> None:
    tex = dev.CreateTexture(64, 64, 0, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, NULL)
    assert tex.GetLevelCount() == 7
    desc = tex.GetLevelDesc(2)
    assert (desc.Width, desc.Height, desc.Format) == (16, 16, D3DFMT_A8R8G8B8)
    rect = tex.LockRect(2, NULL, 0)
    assert rect.pBits.dtype == np.uint8 and rect.pBits.shape == (16, rect.Pitch) and rect.Pitch >= 64
    tex.UnlockRect(2)
    tex.Release()


def test_lockrect_rows_through_pitch_as_dwords(dev: IDirect3DDevice9) -> None:
    """`DWORD* row = (DWORD*)((BYTE*)rect.pBits + y * rect.Pitch); row[x] = color;`"""
    tex = dev.CreateTexture(4, 4, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, NULL)
    rect = tex.LockRect(0, NULL, 0)
    rows = rect.pBits.view(np.uint32)
    rows[1, 2] = D3DCOLOR_ARGB(0x80, 0x10, 0x20, 0x30)
    tex.UnlockRect(0)
    check = tex.LockRect(0, NULL, D3DLOCK_READONLY)
    assert check.pBits[1, 8:12].tolist() == [0x30, 0x20, 0x10, 0x80]  # little-endian B, G, R, A
    tex.UnlockRect(0)
    tex.Release()


def test_lockrect_bytes_of_a_16_bit_format(dev: IDirect3DDevice9) -> None:
    """`WORD* row = (WORD*)((BYTE*)rect.pBits + y * rect.Pitch);` for R5G6B5: two bytes a texel."""
    tex = dev.CreateTexture(4, 4, 1, 0, D3DFMT_R5G6B5, D3DPOOL_MANAGED, NULL)
    rect = tex.LockRect(0, NULL, 0)
    assert rect.Pitch >= 8
    rect.pBits.view(np.uint16)[0, 0] = 0xF800  # pure red
    tex.UnlockRect(0)
    tex.Release()


def test_texture_coordinates_are_field_tex0(dev: IDirect3DDevice9) -> None:
    """`pVertices[i].tu = u; pVertices[i].tv = v;` with D3DFVF_TEX1: the locked records name the set tex0."""
    vb = dev.CreateVertexBuffer(2 * 24, 0, D3DFVF_XYZ | D3DFVF_DIFFUSE | D3DFVF_TEX1, D3DPOOL_MANAGED, NULL)
    pVertices = vb.Lock(0, 0, 0)
    assert pVertices.dtype.names == ("position", "diffuse", "tex0")
    pVertices[0].tex0 = (0.25, 0.5)
    pVertices[1].tex0[0] = 0.75  # pVertices[1].tu = 0.75f;
    assert pVertices[0].tex0.tolist() == [0.25, 0.5] and pVertices[1].tex0.tolist() == [0.75, 0.0]
    vb.Unlock()
    vb.Release()


def test_texcoordsize_sets_the_field_width(dev: IDirect3DDevice9) -> None:
    fvf = D3DFVF_XYZ | D3DFVF_TEX2 | D3DFVF_TEXCOORDSIZE3(0) | D3DFVF_TEXCOORDSIZE1(1)
    vb = dev.CreateVertexBuffer(2 * 28, 0, fvf, D3DPOOL_MANAGED, NULL)
    fields = vb.Lock(0, 0, 0).dtype.fields
    assert fields["tex0"][0].shape == (3,) and fields["tex1"][0].shape == (1,)
    vb.Unlock()
    vb.Release()


def test_set_texture_stage_and_sampler_states_port_unchanged(dev: IDirect3DDevice9) -> None:
    tex = dev.CreateTexture(2, 2, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, NULL)
    dev.SetTexture(0, tex)
    dev.SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_MODULATE)
    dev.SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TEXTURE)
    dev.SetTextureStageState(0, D3DTSS_COLORARG2, D3DTA_DIFFUSE)
    dev.SetSamplerState(0, D3DSAMP_MAGFILTER, D3DTEXF_LINEAR)
    assert dev.GetTexture(0) is tex
    assert dev.GetTextureStageState(0, D3DTSS_COLORARG2) == D3DTA_DIFFUSE
    assert dev.GetSamplerState(0, D3DSAMP_MAGFILTER) == D3DTEXF_LINEAR
    dev.SetTexture(0, NULL)
    assert dev.GetTexture(0) is None
    tex.Release()


def test_texture_matrix_fields_and_settransform(dev: IDirect3DDevice9) -> None:
    """Tut05's `mat._11 = 0.25f; ... mat._41 = 0.50f;` then SetTransform(D3DTS_TEXTURE0, &mat)."""
    mat = D3DXMATRIXA16()
    mat._11 = 0.25; mat._22 = -0.25; mat._33 = 1.00; mat._41 = 0.50; mat._42 = 0.50; mat._44 = 1.00  # noqa: E702
    dev.SetTransform(D3DTS_TEXTURE0, mat)
    got = dev.GetTransform(D3DTS_TEXTURE0)
    assert (got._11, got._22, got._41, got._42, got._12) == (0.25, -0.25, 0.5, 0.5, 0.0)


def test_a_textured_quad_draws_the_texel(dev: IDirect3DDevice9) -> None:
    """The whole chain: a 1x1 texture, COLOROP SELECTARG1 TEXTURE, a pretransformed quad."""
    tex = dev.CreateTexture(1, 1, 1, 0, D3DFMT_X8R8G8B8, D3DPOOL_MANAGED, NULL)
    tex.LockRect(0, NULL, 0).pBits.view(np.uint32)[0, 0] = D3DCOLOR_XRGB(200, 100, 50)
    tex.UnlockRect(0)
    dev.SetTexture(0, tex)
    dev.SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1)
    quad = np.array([(-0.5, -0.5, 0.5, 1, 0, 0), (15.5, -0.5, 0.5, 1, 1, 0), (-0.5, 15.5, 0.5, 1, 0, 1),
                     (15.5, 15.5, 0.5, 1, 1, 1)], dtype=np.float32)  # fmt: skip
    dev.Clear(0, NULL, D3DCLEAR_TARGET, 0, 1.0, 0)
    dev.BeginScene()
    dev.SetFVF(D3DFVF_XYZRHW | D3DFVF_TEX1)
    dev.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, quad, 24)
    dev.EndScene()
    assert to_rgb_array(dev)[8, 8].tolist() == [200, 100, 50]
    tex.Release()
