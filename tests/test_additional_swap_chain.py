"""CreateAdditionalSwapChain: a swap chain of its own back buffer, drawn into through SetRenderTarget,
presented into its own front buffer; both backends."""

from __future__ import annotations

import pytest

from d3d9emu.constants import (
    D3D_OK,
    D3DBACKBUFFER_TYPE_MONO,
    D3DCLEAR_TARGET,
    D3DERR_INVALIDCALL,
    D3DFMT_A8R8G8B8,
    D3DFMT_UNKNOWN,
    D3DFMT_X8R8G8B8,
    D3DPOOL_SYSTEMMEM,
    D3DSWAPEFFECT_DISCARD,
    TRUE,
)
from d3d9emu.errors import D3DError
from d3d9emu.headless import headless_device
from d3d9emu.structs import D3DPRESENT_PARAMETERS


def _pp(width: int = 0, height: int = 0, fmt: int = D3DFMT_UNKNOWN) -> D3DPRESENT_PARAMETERS:
    return D3DPRESENT_PARAMETERS(Windowed=TRUE, SwapEffect=D3DSWAPEFFECT_DISCARD, BackBufferWidth=width,
                                 BackBufferHeight=height, BackBufferFormat=fmt)


@pytest.mark.parametrize("backend", ["gl", "reference"])
def test_drawing_into_an_additional_swap_chain_and_presenting_it(backend: str) -> None:
    device = headless_device(32, 16, backend)
    chain = device.CreateAdditionalSwapChain(_pp(8, 4))
    pp = chain.GetPresentParameters()
    assert (pp.BackBufferWidth, pp.BackBufferHeight, pp.BackBufferFormat) == (8, 4, D3DFMT_X8R8G8B8)
    back = chain.GetBackBuffer(0, D3DBACKBUFFER_TYPE_MONO)
    assert (back.GetDesc().Width, back.GetDesc().Height) == (8, 4)
    implicit = device.GetRenderTarget(0)
    device.SetRenderTarget(0, back)
    device.Clear(0, None, D3DCLEAR_TARGET, 0xFF2040C0, 1.0, 0)
    front = device.CreateOffscreenPlainSurface(8, 4, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM, None)
    assert chain.GetFrontBufferData(front) == D3D_OK
    assert front.to_array()[2, 3].tolist() == [0, 0, 0, 255]  # nothing presented yet: black
    assert chain.Present(None, None, None, None, 0) == D3D_OK
    chain.GetFrontBufferData(front)
    assert front.to_array()[2, 3].tolist() == [0x20, 0x40, 0xC0, 255]
    # the implicit back buffer kept its own pixels
    device.SetRenderTarget(0, implicit)
    assert implicit.to_array()[8, 16].tolist()[:3] == [0, 0, 0]
    for surface in (back, implicit, front):
        surface.Release()
    assert chain.Release() == 0
    device.Release()


def test_additional_swap_chain_defaults_and_errors() -> None:
    device = headless_device(32, 16, "reference")
    chain = device.CreateAdditionalSwapChain(_pp())
    pp = chain.GetPresentParameters()
    # 0 sizes take the device's back buffer size, D3DFMT_UNKNOWN the display's format
    assert (pp.BackBufferWidth, pp.BackBufferHeight, pp.BackBufferFormat) == (32, 16, D3DFMT_X8R8G8B8)
    with pytest.raises(D3DError) as error:
        chain.GetBackBuffer(1, D3DBACKBUFFER_TYPE_MONO)
    assert error.value.hr == D3DERR_INVALIDCALL
    with pytest.raises(D3DError):
        device.CreateAdditionalSwapChain(_pp(8, 8, 50))  # L8 is no back-buffer format
    # D3D9: Reset needs the additional swap chains released first (IDirect3DDevice9::Reset page)
    reset = D3DPRESENT_PARAMETERS(Windowed=TRUE, SwapEffect=D3DSWAPEFFECT_DISCARD, BackBufferWidth=32,
                                  BackBufferHeight=16)
    with pytest.raises(D3DError):
        device.Reset(reset)
    chain.Release()
    device.Release()
