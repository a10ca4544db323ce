"""SetClipPlane/GetClipPlane and D3DRS_CLIPPLANEENABLE, D3DRS_CLIPPING: planes in world space, by hand.

A white quad over the whole 32 x 32 viewport (x, y in -1..1, identity transforms) is cut by planes whose
image rows and columns are computed here; probes lie at least two pixels from every cut (exact on both
backends). tests/golden/ replays the oracle's clip_planes scene on both backends.
"""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np
import pytest
from vertexops_helpers import BACKENDS, draw, f, lit, unlit_device

from d3d9emu import (
    D3DCLIPPLANE0,
    D3DCLIPPLANE1,
    D3DCLIPPLANE3,
    D3DERR_INVALIDCALL,
    D3DFVF_DIFFUSE,
    D3DFVF_XYZ,
    D3DFVF_XYZRHW,
    D3DPT_TRIANGLESTRIP,
    D3DRS_CLIPPING,
    D3DRS_CLIPPLANEENABLE,
    D3DTS_VIEW,
    D3DTS_WORLD,
    D3DError,
    IDirect3DDevice9,
)
from d3d9emu.ffp.key import ShaderKey, shader_key
from d3d9emu.fvf import decode_fvf
from d3d9emu.state import DeviceState

WHITE = 0xFFFFFFFF
QUAD = [[f(x), f(y), f(0.5), WHITE] for x, y in ((-1, -1), (-1, 1), (1, -1), (1, 1))]
SCREEN_QUAD = [[f(x), f(y), f(0.5), f(1.0), WHITE] for x, y in ((-0.5, -0.5), (31.5, -0.5), (-0.5, 31.5),
                                                                  (31.5, 31.5))]
FVF = D3DFVF_XYZ | D3DFVF_DIFFUSE

@pytest.fixture(params=BACKENDS)
def device(request: pytest.FixtureRequest) -> Iterator[IDirect3DDevice9]:
    yield from unlit_device(request.param)



def translation(y: float) -> np.ndarray:
    m = np.eye(4)
    m[3, 1] = y
    return m


def quad(device: IDirect3DDevice9) -> np.ndarray:
    return lit(draw(device, FVF, D3DPT_TRIANGLESTRIP, 2, QUAD))


def test_clip_planes_start_zero_and_read_back_as_float32(device: IDirect3DDevice9) -> None:
    assert device.GetClipPlane(3) == (0.0, 0.0, 0.0, 0.0)
    device.SetClipPlane(3, [0.1, 2, -3.5, 1e-3])
    assert device.GetClipPlane(3) == tuple(np.array([0.1, 2, -3.5, 1e-3], np.float32).tolist())


def test_clip_plane_index_beyond_max_user_clip_planes_is_accepted_and_clips_nothing(
    device: IDirect3DDevice9,
) -> None:
    # D3D9: oracle scene probe: SetClipPlane(6, 7, 31, 32, 0xFFFFFFFF) return D3D_OK; plane 7 is not plane 5
    assert device.GetDeviceCaps().MaxUserClipPlanes == 6
    device.SetClipPlane(7, [0.0, -1.0, 0.0, 0.0])
    assert device.GetClipPlane(7) == (0.0, -1.0, 0.0, 0.0)
    device.SetRenderState(D3DRS_CLIPPLANEENABLE, 0x20)
    assert quad(device).all()


def test_null_plane_is_invalid_call(device: IDirect3DDevice9) -> None:
    with pytest.raises(D3DError) as caught:
        device.SetClipPlane(0, None)
    assert caught.value.hr == D3DERR_INVALIDCALL
    with pytest.raises(D3DError):
        device.SetClipPlane(0, [1.0, 2.0])


def test_plane_keeps_where_the_sum_is_not_negative(device: IDirect3DDevice9) -> None:
    device.SetClipPlane(0, [0.0, 1.0, 0.0, 0.0])  # y >= 0: the top half, rows 0..15
    device.SetRenderState(D3DRS_CLIPPLANEENABLE, D3DCLIPPLANE0)
    kept = quad(device)
    assert kept[:14].all() and not kept[18:].any()


def test_planes_are_in_world_space_under_the_view_of_the_draw(device: IDirect3DDevice9) -> None:
    # D3D9: world space (SetClipPlane page; oracle scene clip_planes). y >= 0 in world, the view moving
    # the quad down half a viewport: the quad covers rows 8..31 and the plane keeps view y >= -0.5,
    # rows 8..23 (a clip-space plane would keep rows 8..15).
    device.SetTransform(D3DTS_VIEW, translation(-0.5))  # set before the plane: the draw's view applies
    device.SetClipPlane(0, [0.0, 1.0, 0.0, 0.0])
    device.SetRenderState(D3DRS_CLIPPLANEENABLE, D3DCLIPPLANE0)
    kept = quad(device)
    assert not kept[:6].any() and kept[10:22].all() and not kept[26:].any()
    device.SetTransform(D3DTS_VIEW, np.eye(4))
    device.SetTransform(D3DTS_WORLD, translation(-0.5))  # world y of the quad -1.5..0.5: rows 8..15
    kept = quad(device)
    assert not kept[:6].any() and kept[10:14].all() and not kept[18:].any()


def test_several_planes_clip_together(device: IDirect3DDevice9) -> None:
    device.SetClipPlane(1, [1.0, 0.0, 0.0, 0.0])  # x >= 0: columns 16..31
    device.SetClipPlane(3, [0.0, -1.0, 0.0, 0.5])  # y <= 0.5: rows 8..31
    device.SetClipPlane(2, [0.0, 0.0, 0.0, -1.0])  # clips everything, but is not enabled
    device.SetRenderState(D3DRS_CLIPPLANEENABLE, D3DCLIPPLANE1 | D3DCLIPPLANE3)
    kept = quad(device)
    assert kept[10:, 18:].all() and not kept[:6].any() and not kept[:, :14].any()


def test_pretransformed_vertices_and_clipping_false_are_not_clipped_by_planes(
    device: IDirect3DDevice9,
) -> None:
    # D3D9: oracle scene clip_planes, dumps pretransformed and clipping_false
    device.SetClipPlane(0, [0.0, 1.0, 0.0, 0.0])
    device.SetRenderState(D3DRS_CLIPPLANEENABLE, D3DCLIPPLANE0)
    assert lit(draw(device, D3DFVF_XYZRHW | D3DFVF_DIFFUSE, D3DPT_TRIANGLESTRIP, 2, SCREEN_QUAD)).all()
    device.SetRenderState(D3DRS_CLIPPING, 0)
    assert quad(device).all()


def test_the_key_holds_the_enabled_planes_only_where_they_clip() -> None:
    state = DeviceState(8, 8)
    xyz, rhw = decode_fvf(FVF), decode_fvf(D3DFVF_XYZRHW | D3DFVF_DIFFUSE)
    assert shader_key(state, xyz) == shader_key(DeviceState(8, 8), xyz)
    assert shader_key(state, xyz).clip_planes == 0
    state.render_states[D3DRS_CLIPPLANEENABLE] = 0xFFFFFF05
    assert shader_key(state, xyz).clip_planes == 0b101  # planes 0..5 only
    assert shader_key(state, rhw).clip_planes == 0
    state.render_states[D3DRS_CLIPPING] = 0
    assert shader_key(state, xyz).clip_planes == 0
    assert ShaderKey().clip_plane_count == 0
