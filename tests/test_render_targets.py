"""Render targets, depth-stencil surfaces and render-to-texture, on both backends, against the oracle.

The oracle's values come from tests/oracle/target_probe.c (captured in tests/oracle/target_probe.txt by
tests/oracle/probe_targets.py): each check here replays a probe check and compares its HRESULT, value or
image; where d3d9emu follows Windows or the D3D9 pages instead, DIFFERENT says why.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pytest
from helpers import make_device

from d3d9emu import (
    D3D_OK,
    D3DCLEAR_STENCIL,
    D3DCLEAR_TARGET,
    D3DCLEAR_ZBUFFER,
    D3DERR_INVALIDCALL,
    D3DERR_NOTAVAILABLE,
    D3DERR_NOTFOUND,
    D3DFMT_A8R8G8B8,
    D3DFMT_D24S8,
    D3DFMT_X8R8G8B8,
    D3DFVF_DIFFUSE,
    D3DFVF_TEX1,
    D3DFVF_XYZRHW,
    D3DPOOL_DEFAULT,
    D3DPOOL_MANAGED,
    D3DPOOL_SYSTEMMEM,
    D3DPT_TRIANGLESTRIP,
    D3DRS_LIGHTING,
    D3DRS_ZENABLE,
    D3DTA_TEXTURE,
    D3DTOP_SELECTARG1,
    D3DTSS_ALPHAARG1,
    D3DTSS_ALPHAOP,
    D3DTSS_COLORARG1,
    D3DTSS_COLOROP,
    D3DUSAGE_RENDERTARGET,
    D3DVIEWPORT9,
    D3DError,
)
from d3d9emu import constants as d3d

ORACLE = Path(__file__).parent / "oracle" / "target_probe.txt"
BACKENDS = ["gl", "reference"]
INVALID = D3DERR_INVALIDCALL


def _read_oracle() -> dict[str, str]:
    values = {}
    for line in ORACLE.read_text().splitlines():
        name, value = line.split(" ", 1)
        values[name] = value
    return values


PROBE = _read_oracle()


def oracle(name: str) -> int:
    return int(PROBE[name], 16)


def oracle_image(name: str, width: int, height: int) -> np.ndarray:
    """A probe image as (height, width) D3DCOLORs."""
    values = [int(v, 16) for v in PROBE[name].split(",")]
    return np.array(values, dtype=np.uint32).reshape(height, width)


def hr(value: Any) -> int:
    return value if isinstance(value, int) else D3D_OK


def colors(surface: Any) -> np.ndarray:
    """A surface's pixels as (H, W) D3DCOLORs (through GetRenderTargetData for a render target)."""
    device = surface.GetDevice()
    desc = surface.GetDesc()
    system = device.CreateOffscreenPlainSurface(desc.Width, desc.Height, desc.Format, D3DPOOL_SYSTEMMEM,
                                                None)
    if surface.render_target is not None:
        assert device.GetRenderTargetData(surface, system) == D3D_OK
    else:
        system.memory[:] = surface.bgrx_pixels()
    return system.memory.reshape(desc.Height, desc.Width, 4).view(np.uint32)[:, :, 0]


def rhw_quad(x1: float, y1: float, x2: float, y2: float, z: float, color: int) -> np.ndarray:
    """The probe's quad(): pretransformed, over [x1, x2) x [y1, y2)."""
    vertex = np.dtype([("position", "<f4", (4,)), ("diffuse", "<u4")])
    v = np.zeros(4, dtype=vertex)
    v["position"] = [(x1 - 0.5, y1 - 0.5, z, 1), (x2 - 0.5, y1 - 0.5, z, 1), (x1 - 0.5, y2 - 0.5, z, 1),
                     (x2 - 0.5, y2 - 0.5, z, 1)]
    v["diffuse"] = color
    return v


def quad(device: Any, x1: float, y1: float, x2: float, y2: float, z: float, color: int) -> int:
    device.SetFVF(D3DFVF_XYZRHW | D3DFVF_DIFFUSE)
    return hr(device.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, rhw_quad(x1, y1, x2, y2, z, color), 20))


def textured_quad(device: Any, w: float, h: float) -> int:
    vertex = np.dtype([("position", "<f4", (4,)), ("tex0", "<f4", (2,))])
    v = np.zeros(4, dtype=vertex)
    x, y = w - 0.5, h - 0.5
    v["position"] = [(-0.5, -0.5, 0, 1), (x, -0.5, 0, 1), (-0.5, y, 0, 1), (x, y, 0, 1)]
    v["tex0"] = [(0, 0), (1, 0), (0, 1), (1, 1)]
    device.SetFVF(D3DFVF_XYZRHW | D3DFVF_TEX1)
    return hr(device.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, v, 24))


def new_device(backend: str, errors: str = "return") -> Any:
    device = make_device(64, 64, errors=errors, backend=backend)
    device.SetRenderState(D3DRS_LIGHTING, 0)
    device.SetRenderState(D3DRS_ZENABLE, 0)
    return device


# --- creation ------------------------------------------------------------------------------------------
CREATE_RT = {
    "crt_x8r8g8b8": (32, 32, D3DFMT_X8R8G8B8, 0, 0, 0),
    "crt_a8r8g8b8_lockable": (32, 32, D3DFMT_A8R8G8B8, 0, 0, 1),
    "crt_a1r5g5b5": (32, 32, d3d.D3DFMT_A1R5G5B5, 0, 0, 0),
    "crt_a4r4g4b4": (32, 32, d3d.D3DFMT_A4R4G4B4, 0, 0, 0),
    "crt_dxt1": (32, 32, d3d.D3DFMT_DXT1, 0, 0, 0),
    "crt_d24s8": (32, 32, D3DFMT_D24S8, 0, 0, 0),
    "crt_unknown": (32, 32, d3d.D3DFMT_UNKNOWN, 0, 0, 0),
    "crt_width_0": (0, 32, D3DFMT_X8R8G8B8, 0, 0, 0),
    "crt_height_0": (32, 0, D3DFMT_X8R8G8B8, 0, 0, 0),
    "crt_16384": (16384, 4, D3DFMT_X8R8G8B8, 0, 0, 0),
    "crt_npot_33x17": (33, 17, D3DFMT_X8R8G8B8, 0, 0, 0),
    "crt_quality_1": (32, 32, D3DFMT_X8R8G8B8, 0, 1, 0),
    "crt_multisample_2": (32, 32, D3DFMT_X8R8G8B8, 2, 0, 0),
    "crt_nonmaskable_q0": (32, 32, D3DFMT_X8R8G8B8, 1, 0, 0),
    "crt_multisample_17": (32, 32, D3DFMT_X8R8G8B8, 17, 0, 0),
    # the formats the oracle makes and the backends do not draw into: D3DERR_NOTAVAILABLE (DIFFERENT)
    "crt_r5g6b5": (32, 32, d3d.D3DFMT_R5G6B5, 0, 0, 0),
    "crt_a16b16g16r16f": (32, 32, d3d.D3DFMT_A16B16G16R16F, 0, 0, 0),
    "crt_16385": (16385, 4, D3DFMT_X8R8G8B8, 0, 0, 0),
}
CREATE_DS = {
    "cds_d24s8": (32, 32, D3DFMT_D24S8, 0, 0, 0),
    "cds_d16": (32, 32, d3d.D3DFMT_D16, 0, 0, 0),
    "cds_d24x8": (32, 32, d3d.D3DFMT_D24X8, 0, 0, 0),
    "cds_d32": (32, 32, d3d.D3DFMT_D32, 0, 0, 0),
    "cds_d15s1": (32, 32, d3d.D3DFMT_D15S1, 0, 0, 0),
    "cds_d24x4s4": (32, 32, d3d.D3DFMT_D24X4S4, 0, 0, 0),
    "cds_d16_lockable": (32, 32, d3d.D3DFMT_D16_LOCKABLE, 0, 0, 0),
    "cds_d32f_lockable": (32, 32, d3d.D3DFMT_D32F_LOCKABLE, 0, 0, 0),
    "cds_d24fs8": (32, 32, d3d.D3DFMT_D24FS8, 0, 0, 0),
    "cds_x8r8g8b8": (32, 32, D3DFMT_X8R8G8B8, 0, 0, 0),
    "cds_unknown": (32, 32, d3d.D3DFMT_UNKNOWN, 0, 0, 0),
    "cds_width_0": (0, 32, D3DFMT_D24S8, 0, 0, 0),
    "cds_discard": (32, 32, D3DFMT_D24S8, 0, 0, 1),
    "cds_quality_1": (32, 32, D3DFMT_D24S8, 0, 1, 0),
    "cds_16385": (16385, 4, D3DFMT_D24S8, 0, 0, 0),
}
DIFFERENT: dict[str, tuple[int, str]] = {
    "crt_r5g6b5": (D3DERR_NOTAVAILABLE, "the backends draw into 8-bit BGRA only"),
    "crt_a16b16g16r16f": (D3DERR_NOTAVAILABLE, "the backends draw into 8-bit BGRA only"),
    "crt_16385": (INVALID, "beyond the GL render-target limit nothing could draw into it"),
    "cds_16385": (INVALID, "beyond the GL render-target limit nothing could draw into it"),
    "srt_1_rt": (INVALID, "NumSimultaneousRTs is 1 here, 4 on the oracle"),
    "srt_1_null": (INVALID, "NumSimultaneousRTs is 1 here, 4 on the oracle"),
    "srt_3_null": (INVALID, "NumSimultaneousRTs is 1 here, 4 on the oracle"),
}


def expected(name: str) -> int:
    return DIFFERENT[name][0] if name in DIFFERENT else oracle(name)


@pytest.mark.parametrize("name", sorted(CREATE_RT))
def test_create_render_target_returns_the_oracles_hresult(name: str) -> None:
    device = make_device(16, 16, errors="return", backend="reference")
    assert hr(device.CreateRenderTarget(*CREATE_RT[name], None)) == expected(name)


@pytest.mark.parametrize("name", sorted(CREATE_DS))
def test_create_depth_stencil_surface_returns_the_oracles_hresult(name: str) -> None:
    device = make_device(16, 16, errors="return", backend="reference")
    assert hr(device.CreateDepthStencilSurface(*CREATE_DS[name], None)) == expected(name)


def test_d3d9_render_targets_beyond_the_gl_limit_are_refused() -> None:
    """The oracle makes a 16385-wide render target and depth stencil; no backend could draw into them."""
    assert oracle("crt_16385") == oracle("cds_16385") == D3D_OK
    device = make_device(16, 16)
    with pytest.raises(D3DError, match=r"CreateRenderTarget: the size 16385x4 exceeds 16384"):
        device.CreateRenderTarget(16385, 4, D3DFMT_X8R8G8B8, 0, 0, 0, None)


def test_surface_descriptions_match_the_oracle() -> None:
    device = make_device(16, 16, backend="reference")
    rt = device.CreateRenderTarget(32, 16, D3DFMT_A8R8G8B8, 0, 0, 0, None)
    desc = rt.GetDesc()
    got = (desc.Format, desc.Usage, desc.Pool, desc.Type, desc.MultiSampleType, desc.Width, desc.Height)
    names = ("format", "usage", "pool", "type", "multisample", "width", "height")
    assert got == tuple(oracle(f"crt_desc_{n}") for n in names)
    ds = device.CreateDepthStencilSurface(32, 16, D3DFMT_D24S8, 0, 0, 0, None)
    desc = ds.GetDesc()
    assert (desc.Format, desc.Usage, desc.Pool, desc.Type) == tuple(
        oracle(f"cds_desc_{n}") for n in ("format", "usage", "pool", "type")
    )
    auto = device.GetDepthStencilSurface()
    auto_desc = auto.GetDesc()
    assert (auto_desc.Format, auto_desc.Usage) == (oracle("gds_desc_format"), oracle("gds_desc_usage"))


def test_lockable_render_targets_lock_and_write_back() -> None:
    """crt_lock_not_lockable, crt_lock_lockable, crt_lock_lockable_written; a depth stencil never locks
    (cds_lock_d24s8)."""
    for backend in BACKENDS:
        device = make_device(16, 16, errors="return", backend=backend)
        rt = device.CreateRenderTarget(32, 16, D3DFMT_A8R8G8B8, 0, 0, 0, None)
        assert hr(rt.LockRect(None, 0)) == oracle("crt_lock_not_lockable")
        lockable = device.CreateRenderTarget(8, 8, D3DFMT_A8R8G8B8, 0, 0, 1, None)
        locked = lockable.LockRect(None, 0)
        locked.pBits[0, 0:4] = (0x78, 0x56, 0x34, 0x12)
        assert lockable.UnlockRect() == D3D_OK
        assert colors(lockable)[0, 0] == oracle("crt_lock_lockable_written")
        ds = device.CreateDepthStencilSurface(8, 8, D3DFMT_D24S8, 0, 0, 0, None)
        assert hr(ds.LockRect(None, 0)) == oracle("cds_lock_d24s8")


# --- Set/GetRenderTarget and the viewport ----------------------------------------------------------------
def test_set_render_target_hresults_match_the_oracle() -> None:
    device = new_device("reference")
    bb = device.GetBackBuffer(0, 0, 0)
    got = device.GetRenderTarget(0)
    assert got is bb and oracle("grt_0_is_back_buffer") == 1
    assert hr(device.GetRenderTarget(1)) == oracle("grt_1") == D3DERR_NOTFOUND
    assert hr(device.GetRenderTarget(4)) == oracle("grt_4")
    rt = device.CreateRenderTarget(32, 16, D3DFMT_A8R8G8B8, 0, 0, 0, None)
    ds = device.CreateDepthStencilSurface(32, 16, D3DFMT_D24S8, 0, 0, 0, None)
    plain = device.CreateOffscreenPlainSurface(16, 16, D3DFMT_X8R8G8B8, D3DPOOL_DEFAULT, None)
    sysmem = device.CreateOffscreenPlainSurface(16, 16, D3DFMT_X8R8G8B8, D3DPOOL_SYSTEMMEM, None)
    managed = device.CreateTexture(16, 16, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, None).GetSurfaceLevel(0)
    default = device.CreateTexture(16, 16, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT, None).GetSurfaceLevel(0)
    results = {
        "srt_0_rt": device.SetRenderTarget(0, rt),
        "srt_0_null": device.SetRenderTarget(0, None),
        "srt_1_rt": device.SetRenderTarget(1, rt),
        "srt_1_null": device.SetRenderTarget(1, None),
        "srt_3_null": device.SetRenderTarget(3, None),
        "srt_4_null": device.SetRenderTarget(4, None),
        "srt_4_rt": device.SetRenderTarget(4, rt),
        "srt_0_depth_surface": device.SetRenderTarget(0, ds),
        "srt_0_plain_default": device.SetRenderTarget(0, plain),
        "srt_0_plain_sysmem": device.SetRenderTarget(0, sysmem),
        "srt_0_managed_texture_level": device.SetRenderTarget(0, managed),
        "srt_0_default_texture_level": device.SetRenderTarget(0, default),
    }
    assert {k: hr(v) for k, v in results.items()} == {k: expected(k) for k in results}
    assert device.GetRenderTarget(0) is rt and oracle("grt_0_after_failures_is_rt") == 1


def test_d3d9_set_render_target_beyond_num_simultaneous_rts_fails() -> None:
    """D3DCAPS9.NumSimultaneousRTs is 1: indices 1..3 are D3DERR_INVALIDCALL (the oracle has 4)."""
    device = make_device(16, 16)
    assert device.GetDeviceCaps().NumSimultaneousRTs == 1 and oracle("caps_num_simultaneous_rts") == 4
    with pytest.raises(D3DError, match="RenderTargetIndex 1 is not below NumSimultaneousRTs"):
        device.SetRenderTarget(1, None)


def test_get_render_target_adds_a_reference() -> None:
    device = new_device("reference")
    rt = device.CreateRenderTarget(32, 16, D3DFMT_A8R8G8B8, 0, 0, 0, None)
    assert rt.AddRef() - 1 == rt.Release() == oracle("refs_rt_before_set")
    device.SetRenderTarget(0, rt)
    assert rt.AddRef() - 1 == rt.Release() == oracle("refs_rt_after_set")
    device.GetRenderTarget(0)
    assert rt.AddRef() - 1 == rt.Release() == oracle("refs_rt_after_get")


def test_set_render_target_resets_the_viewport_to_the_whole_target() -> None:
    device = new_device("reference")
    rt = device.CreateRenderTarget(32, 16, D3DFMT_A8R8G8B8, 0, 0, 0, None)
    device.SetViewport(D3DVIEWPORT9(5, 6, 10, 8, 0.25, 0.75))
    device.SetRenderTarget(0, rt)
    vp = device.GetViewport()
    assert (vp.X, vp.Y, vp.Width, vp.Height, round(vp.MinZ * 100), round(vp.MaxZ * 100)) == tuple(
        oracle(f"srt_viewport_{n}") for n in ("x", "y", "width", "height", "minz_x100", "maxz_x100")
    )
    device.SetViewport(D3DVIEWPORT9(1, 2, 3, 4, 0.25, 0.75))
    device.SetRenderTarget(0, rt)
    assert device.GetViewport().Width == oracle("srt_same_again_viewport_width") == 32
    device.SetRenderTarget(0, device.GetBackBuffer(0, 0, 0))
    vp = device.GetViewport()
    assert (vp.Width, vp.Height) == (oracle("srt_back_buffer_viewport_width"),
                                     oracle("srt_back_buffer_viewport_height"))


# --- drawing into render targets ------------------------------------------------------------------------
@pytest.mark.parametrize("backend", BACKENDS)
def test_drawing_into_a_render_target_matches_the_oracle(backend: str) -> None:
    """rt_image: cleared red, a green quad over (8, 4)-(24, 12), exactly; the back buffer is untouched."""
    device = new_device(backend)
    rt = device.CreateRenderTarget(32, 16, D3DFMT_A8R8G8B8, 0, 0, 0, None)
    device.SetRenderTarget(0, rt)
    assert device.BeginScene() == D3D_OK
    assert device.Clear(0, None, D3DCLEAR_TARGET, 0xFFFF0000, 1.0, 0) == oracle("rt_clear")
    assert device.Clear(0, None, D3DCLEAR_ZBUFFER, 0, 1.0, 0) == oracle("rt_clear_zbuffer")
    assert quad(device, 8, 4, 24, 12, 0.5, 0xFF00FF00) == oracle("rt_draw")
    device.EndScene()
    np.testing.assert_array_equal(colors(rt), oracle_image("rt_image", 32, 16))
    assert (colors(device.GetBackBuffer(0, 0, 0)) == 0xFF000000).all()


@pytest.mark.parametrize("backend", BACKENDS)
def test_depth_stencil_surfaces_test_depth_as_the_oracle(backend: str) -> None:
    """sds_own with ds_*, sds_null with nods_* (no depth test; Clear of Z or stencil fails), the automatic
    64x64 one under a 32x16 target (bigds_*), and a smaller one (smallds_*: drawn as without one)."""
    device = new_device(backend)
    rt = device.CreateRenderTarget(32, 16, D3DFMT_A8R8G8B8, 0, 0, 0, None)
    ds = device.CreateDepthStencilSurface(32, 16, D3DFMT_D24S8, 0, 0, 0, None)
    auto = device.GetDepthStencilSurface()
    device.SetRenderTarget(0, rt)
    assert device.SetDepthStencilSurface(ds) == oracle("sds_own")
    assert device.GetDepthStencilSurface() is ds
    device.SetRenderState(D3DRS_ZENABLE, 1)
    device.BeginScene()
    device.Clear(0, None, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xFF000000, 1.0, 0)
    quad(device, 0, 0, 32, 16, 0.75, 0xFF0000FF)
    quad(device, 0, 0, 16, 16, 0.25, 0xFFFF0000)
    quad(device, 0, 0, 32, 16, 0.5, 0xFF00FF00)
    device.EndScene()
    assert (colors(rt)[8, 8], colors(rt)[8, 24]) == (oracle("ds_pixel_left"), oracle("ds_pixel_right"))
    assert device.SetDepthStencilSurface(rt) == oracle("sds_rt_surface")
    assert device.SetDepthStencilSurface(None) == oracle("sds_null")
    assert hr(device.GetDepthStencilSurface()) == oracle("gds_null") == D3DERR_NOTFOUND
    assert device.Clear(0, None, D3DCLEAR_ZBUFFER, 0, 1.0, 0) == oracle("nods_clear_zbuffer")
    assert device.Clear(0, None, D3DCLEAR_STENCIL, 0, 1.0, 0) == oracle("nods_clear_stencil")
    assert device.Clear(0, None, D3DCLEAR_TARGET, 0xFF000000, 1.0, 0) == oracle("nods_clear_target")
    device.BeginScene()
    quad(device, 0, 0, 32, 16, 0.75, 0xFF0000FF)
    quad(device, 0, 0, 16, 16, 0.25, 0xFFFF0000)
    device.EndScene()
    assert (colors(rt)[8, 8], colors(rt)[8, 24]) == (oracle("nods_pixel_left"), oracle("nods_pixel_right"))
    small = device.CreateDepthStencilSurface(16, 8, D3DFMT_D24S8, 0, 0, 0, None)
    assert device.SetDepthStencilSurface(small) == oracle("sds_smaller")
    both = D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER
    assert device.Clear(0, None, both, 0xFF000000, 1.0, 0) == oracle("smallds_clear")
    device.BeginScene()
    assert quad(device, 0, 0, 32, 16, 0.5, 0xFF00FF00) == oracle("smallds_draw")
    device.EndScene()
    assert (colors(rt)[4, 4], colors(rt)[12, 24]) == (oracle("smallds_pixel_inside"),
                                                      oracle("smallds_pixel_outside"))
    assert device.SetDepthStencilSurface(auto) == oracle("sds_auto")
    device.BeginScene()
    device.Clear(0, None, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xFF000000, 0.5, 0)
    quad(device, 0, 0, 32, 16, 0.75, 0xFF0000FF)
    quad(device, 0, 0, 16, 16, 0.25, 0xFFFF0000)
    device.EndScene()
    assert (colors(rt)[8, 8], colors(rt)[8, 24]) == (oracle("bigds_pixel_left"), oracle("bigds_pixel_right"))


@pytest.mark.parametrize("backend", BACKENDS)
def test_render_to_texture_then_sample_it(backend: str) -> None:
    """rtt_level_0_image (a half-alpha red quad over a blue clear), level 1's clear, then the texture sampled
    point-filtered over the back buffer (rtt_sample_left/right), rendered into again and sampled again
    (rtt_resample_left); the texture's TextureSource texels follow every draw."""
    device = new_device(backend)
    texture = device.CreateTexture(16, 16, 2, D3DUSAGE_RENDERTARGET, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT, None)
    level0, level1 = texture.GetSurfaceLevel(0), texture.GetSurfaceLevel(1)
    assert level0.GetDesc().Usage == oracle("rtt_level_desc_usage")
    assert device.SetRenderTarget(0, level0) == oracle("srt_rtt_level_0")
    assert device.GetViewport().Width == oracle("srt_rtt_viewport_width")
    device.BeginScene()
    device.Clear(0, None, D3DCLEAR_TARGET, 0xFF0000FF, 1.0, 0)
    quad(device, 0, 0, 8, 16, 0.5, 0x80FF0000)
    device.EndScene()
    image = oracle_image("rtt_level_0_image", 16, 16)
    np.testing.assert_array_equal(colors(level0), image)
    bgra = image.view(np.uint8).reshape(16, 16, 4)
    np.testing.assert_array_equal(texture.rgba(0, 0), bgra[:, :, [2, 1, 0, 3]])
    assert device.SetRenderTarget(0, level1) == oracle("srt_rtt_level_1")
    assert device.GetViewport().Width == oracle("srt_rtt_level_1_viewport_width")
    device.Clear(0, None, D3DCLEAR_TARGET, 0xFF00FF00, 1.0, 0)
    assert colors(level1)[3, 3] == oracle("rtt_level_1_pixel")
    bb = device.GetBackBuffer(0, 0, 0)
    device.SetRenderTarget(0, bb)
    device.SetTexture(0, texture)
    for state, value in ((D3DTSS_COLOROP, D3DTOP_SELECTARG1), (D3DTSS_COLORARG1, D3DTA_TEXTURE),
                         (D3DTSS_ALPHAOP, D3DTOP_SELECTARG1), (D3DTSS_ALPHAARG1, D3DTA_TEXTURE)):
        device.SetTextureStageState(0, state, value)
    point = ((d3d.D3DSAMP_MINFILTER, 1), (d3d.D3DSAMP_MAGFILTER, 1), (d3d.D3DSAMP_MIPFILTER, 0))
    for sampler_state, value in point:
        device.SetSamplerState(0, sampler_state, value)
    device.BeginScene()
    device.Clear(0, None, D3DCLEAR_TARGET, 0xFF000000, 1.0, 0)
    textured_quad(device, 64, 64)
    device.EndScene()
    # the X8R8G8B8 back buffer: the oracle reads its X byte back as 0xff, d3d9emu as the alpha drawn
    rgb = colors(bb) & 0xFFFFFF
    left, right = oracle("rtt_sample_left") & 0xFFFFFF, oracle("rtt_sample_right") & 0xFFFFFF
    assert (rgb[32, 10], rgb[32, 50]) == (left, right)
    device.SetTexture(0, None)
    device.SetRenderTarget(0, level0)
    device.Clear(0, None, D3DCLEAR_TARGET, 0xFFFFFF00, 1.0, 0)
    device.SetRenderTarget(0, bb)
    device.SetTexture(0, texture)
    device.BeginScene()
    textured_quad(device, 64, 64)
    device.EndScene()
    assert colors(bb)[32, 10] & 0xFFFFFF == oracle("rtt_resample_left") & 0xFFFFFF
    assert tuple(texture.rgba(0, 0)[5, 5]) == (255, 255, 0, 255)


@pytest.mark.parametrize("backend", BACKENDS)
def test_a_cube_face_is_a_render_target(backend: str) -> None:
    """srt_cube_face, cube_face_clear, cube_face_pixel."""
    device = new_device(backend)
    cube = device.CreateCubeTexture(8, 1, D3DUSAGE_RENDERTARGET, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT, None)
    face = cube.GetCubeMapSurface(d3d.D3DCUBEMAP_FACE_NEGATIVE_Y, 0)
    assert device.SetRenderTarget(0, face) == oracle("srt_cube_face")
    assert device.Clear(0, None, D3DCLEAR_TARGET, 0xFF123456, 1.0, 0) == oracle("cube_face_clear")
    assert colors(face)[1, 1] == oracle("cube_face_pixel")
    assert tuple(cube.rgba(d3d.D3DCUBEMAP_FACE_NEGATIVE_Y, 0)[1, 1]) == (0x12, 0x34, 0x56, 0xFF)


def test_render_target_textures_of_other_formats_are_not_emulated() -> None:
    """The oracle makes R5G6B5 render-target textures (ctex_rt_r5g6b5); d3d9emu draws 8-bit BGRA only."""
    device = make_device(16, 16, errors="return", backend="reference")
    assert oracle("ctex_rt_default") == oracle("ctex_rt_x8r8g8b8") == D3D_OK
    assert hr(device.CreateTexture(16, 16, 1, D3DUSAGE_RENDERTARGET, D3DFMT_X8R8G8B8, 0, None)) == D3D_OK
    assert hr(device.CreateTexture(16, 16, 0, D3DUSAGE_RENDERTARGET, D3DFMT_A8R8G8B8, 0, None)) == D3D_OK
    assert oracle("ctex_rt_r5g6b5") == D3D_OK
    r5g6b5 = device.CreateTexture(16, 16, 1, D3DUSAGE_RENDERTARGET, d3d.D3DFMT_R5G6B5, 0, None)
    assert r5g6b5 == D3DERR_NOTAVAILABLE


def test_reset_needs_render_targets_and_the_automatic_depth_stencil_released() -> None:
    device = make_device(64, 64, errors="return", backend="reference")
    pp = device.present_parameters
    rt = device.CreateRenderTarget(8, 8, D3DFMT_A8R8G8B8, 0, 0, 0, None)
    device.SetRenderTarget(0, rt)
    assert device.Reset(pp) == oracle("reset_with_render_target")
    rt.Release()
    auto = device.GetDepthStencilSurface()
    assert device.Reset(pp) == oracle("reset_holding_auto_depth_stencil")
    auto.Release()
    assert device.Reset(pp) == oracle("reset_after_release")
    assert device.GetRenderTarget(0) is device.GetBackBuffer(0, 0, 0)
    assert hr(device.GetDepthStencilSurface()) == oracle("after_reset_gds")


@pytest.mark.parametrize("backend", BACKENDS)
def test_a_render_target_released_while_set_still_draws(backend: str) -> None:
    """D3D9 keeps a bound render target alive; its buffers go once another is set."""
    device = new_device(backend, errors="raise")
    rt = device.CreateRenderTarget(8, 8, D3DFMT_A8R8G8B8, 0, 0, 0, None)
    device.SetRenderTarget(0, rt)
    assert rt.Release() == 0
    device.Clear(0, None, D3DCLEAR_TARGET, 0xFF00FF00, 1.0, 0)
    device.SetRenderTarget(0, device.GetBackBuffer(0, 0, 0))
    device.Clear(0, None, D3DCLEAR_TARGET, 0xFF0000FF, 1.0, 0)
    assert colors(device.GetBackBuffer(0, 0, 0))[4, 4] == 0xFF0000FF


def test_d3d9_set_render_target_resets_the_scissor_rect() -> None:
    """IDirect3DDevice9::SetRenderTarget page: the viewport and the scissor rectangle become the whole new
    target."""
    from d3d9emu.constants import D3DFMT_X8R8G8B8, D3DMULTISAMPLE_NONE
    from d3d9emu.headless import headless_device

    device = headless_device(64, 32, "reference")
    device.SetScissorRect((1, 2, 3, 4))
    target = device.CreateRenderTarget(16, 8, D3DFMT_X8R8G8B8, D3DMULTISAMPLE_NONE, 0, False, None)
    device.SetRenderTarget(0, target)
    rect = device.GetScissorRect()
    assert (rect.left, rect.top, rect.right, rect.bottom) == (0, 0, 16, 8)
    device.Release()
