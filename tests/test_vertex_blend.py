"""Vertex blending: D3DRS_VERTEXBLEND with XYZB1..5 weights, indexed blending through D3DFVF_LASTBETA_UBYTE4
and D3DFVF_LASTBETA_D3DCOLOR with D3DTS_WORLDMATRIX(n), normals blended by each matrix's inverse-transpose;
by hand on both backends.

A 16 x 16 pixel quad (x, y in -0.5..0.5) is moved by translations of half a viewport (8 pixels) per unit
of weight; bounding boxes are exact (whole-pixel moves, no edge on a pixel centre but by the fill rule).
The lit probe's tolerance is 1/255 (float32 against float64). tests/golden/ replays the oracle's
vertex_blend scene on both backends. D3DVBF_TWEENING: tests/test_tweening.py.
"""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np
import pytest
from vertexops_helpers import BACKENDS, box, draw, f, lit, unlit_device

from d3d9emu import (
    D3DFVF_DIFFUSE,
    D3DFVF_LASTBETA_D3DCOLOR,
    D3DFVF_LASTBETA_UBYTE4,
    D3DFVF_NORMAL,
    D3DFVF_XYZB1,
    D3DFVF_XYZB2,
    D3DFVF_XYZB3,
    D3DFVF_XYZB4,
    D3DLIGHT9,
    D3DLIGHT_DIRECTIONAL,
    D3DMATERIAL9,
    D3DPT_TRIANGLESTRIP,
    D3DRS_INDEXEDVERTEXBLENDENABLE,
    D3DRS_LIGHTING,
    D3DRS_VERTEXBLEND,
    D3DTS_WORLD,
    D3DVBF_0WEIGHTS,
    D3DVBF_1WEIGHTS,
    D3DVBF_2WEIGHTS,
    D3DVBF_3WEIGHTS,
    D3DVBF_TWEENING,
    IDirect3DDevice9,
)
from d3d9emu.ffp.key import BlendIndices, shader_key
from d3d9emu.fvf import decode_fvf
from d3d9emu.state import DeviceState

WHITE = 0xFFFFFFFF
CORNERS = ((-0.5, -0.5), (-0.5, 0.5), (0.5, -0.5), (0.5, 0.5))
HOME = (8, 23, 8, 23)  # the quad's pixels unmoved

@pytest.fixture(params=BACKENDS)
def device(request: pytest.FixtureRequest) -> Iterator[IDirect3DDevice9]:
    yield from unlit_device(request.param)



def translation(x: float = 0.0, y: float = 0.0) -> np.ndarray:
    m = np.eye(4)
    m[3, :2] = x, y
    return m


def quad(device: IDirect3DDevice9, fvf: int, betas: list[int]) -> tuple[int, int, int, int] | None:
    """The bounding box of the quad drawn with the same ``betas`` (DWORDs) at every corner."""
    rows = [[f(x), f(y), f(0.5), *betas, WHITE] for x, y in CORNERS]
    return box(lit(draw(device, fvf, D3DPT_TRIANGLESTRIP, 2, rows)))


def moved(dx: int, dy: int) -> tuple[int, int, int, int]:
    """HOME moved by dx, dy pixels (y down)."""
    return HOME[0] + dx, HOME[1] + dx, HOME[2] + dy, HOME[3] + dy


@pytest.fixture
def matrices(device: IDirect3DDevice9) -> IDirect3DDevice9:
    """World matrices 0..3 move by -8, +8 columns, -8, +8 rows; matrix 200 by +4 columns."""
    moves = (translation(x=-0.5), translation(x=0.5), translation(y=0.5), translation(y=-0.5))
    for index, m in enumerate(moves):
        device.SetTransform(D3DTS_WORLD + index, m)
    device.SetTransform(D3DTS_WORLD + 200, translation(x=0.25))
    return device


B1 = D3DFVF_XYZB1 | D3DFVF_DIFFUSE


@pytest.mark.parametrize(
    ("blend", "weight", "expected"),
    [
        (0, 0.0, moved(-8, 0)),  # D3DVBF_DISABLE: the world matrix alone, the weight ignored
        (D3DVBF_0WEIGHTS, 0.0, moved(-8, 0)),  # one matrix of weight 1
        (D3DVBF_1WEIGHTS, 1.0, moved(-8, 0)),
        (D3DVBF_1WEIGHTS, 0.0, moved(8, 0)),
        (D3DVBF_1WEIGHTS, 0.25, moved(4, 0)),  # 0.25 (-8) + 0.75 (+8)
        (D3DVBF_TWEENING, 0.25, moved(-8, 0)),  # no second position: drawn as DISABLE
    ],
)
def test_one_weight_blends_two_matrices(matrices: IDirect3DDevice9, blend: int, weight: float,
                                        expected: tuple[int, int, int, int]) -> None:
    matrices.SetRenderState(D3DRS_VERTEXBLEND, blend)
    assert quad(matrices, B1, [f(weight)]) == expected


def test_the_last_weight_is_one_minus_the_others(matrices: IDirect3DDevice9) -> None:
    # D3D9: 3WEIGHTS: w3 = 1 - w0 - w1 - w2; 2WEIGHTS with XYZB3 reads two (oracle scene vertex_blend)
    b3 = D3DFVF_XYZB3 | D3DFVF_DIFFUSE
    matrices.SetRenderState(D3DRS_VERTEXBLEND, D3DVBF_3WEIGHTS)
    assert quad(matrices, b3, [f(0.0), f(0.0), f(0.5)]) == moved(0, 0)  # 0.5 up + 0.5 down
    assert quad(matrices, b3, [f(0.5), f(0.0), f(0.5)]) == moved(-4, -4)
    matrices.SetRenderState(D3DRS_VERTEXBLEND, D3DVBF_2WEIGHTS)
    assert quad(matrices, b3, [f(0.0), f(0.5), f(0.5)]) == moved(4, -4)


@pytest.mark.parametrize("last_beta", [D3DFVF_LASTBETA_UBYTE4, D3DFVF_LASTBETA_D3DCOLOR])
def test_indexed_blending_picks_world_matrices_by_the_last_beta(matrices: IDirect3DDevice9,
                                                                 last_beta: int) -> None:
    # D3D9: the indices are the last beta's bytes, D3DCOLOR's in colour order (R, G, B, A = bytes 2, 1, 0, 3)
    # ("Indexed Vertex Blending" page); Wine ignores the indices, so the oracle cannot judge this
    fvf = D3DFVF_XYZB2 | last_beta | D3DFVF_DIFFUSE
    matrices.SetRenderState(D3DRS_VERTEXBLEND, D3DVBF_1WEIGHTS)
    matrices.SetRenderState(D3DRS_INDEXEDVERTEXBLENDENABLE, 1)
    first, second = 200, 3  # weight 0.5 on matrix 200 (+4 columns), 0.5 on matrix 3 (-8 rows)
    indices = first | second << 8 if last_beta == D3DFVF_LASTBETA_UBYTE4 else first << 16 | second << 8
    assert quad(matrices, fvf, [f(0.5), indices]) == moved(2, 4)
    matrices.SetRenderState(D3DRS_VERTEXBLEND, D3DVBF_0WEIGHTS)  # one matrix, the first index's
    b1 = D3DFVF_XYZB1 | last_beta | D3DFVF_DIFFUSE
    assert quad(matrices, b1, [indices]) == moved(4, 0)
    matrices.SetRenderState(D3DRS_INDEXEDVERTEXBLENDENABLE, 0)  # not indexed: matrices 0 and 1
    matrices.SetRenderState(D3DRS_VERTEXBLEND, D3DVBF_1WEIGHTS)
    assert quad(matrices, fvf, [f(0.5), indices]) == moved(0, 0)


def test_normals_are_blended_by_each_inverse_transpose(device: IDirect3DDevice9) -> None:
    # D3D9: n = sum w_i n (W_i V)^-T ("Geometry Blending"). World 0 turns the normal (0, 0, -1) by 60
    # degrees about y and scales by 2 (its inverse-transpose halves the normal), world 1 keeps it; the
    # light shines along +z: N.L = w (0.5 cos 60) + (1 - w) 1 at weight w = 0.5: 0.625 (unnormalised).
    device.SetRenderState(D3DRS_LIGHTING, 1)
    device.SetRenderState(D3DRS_VERTEXBLEND, D3DVBF_1WEIGHTS)
    material = D3DMATERIAL9()
    material.Diffuse.r = material.Diffuse.g = material.Diffuse.b = material.Diffuse.a = 1.0
    device.SetMaterial(material)
    light = D3DLIGHT9(Type=D3DLIGHT_DIRECTIONAL)
    light.Diffuse.r = light.Diffuse.g = light.Diffuse.b = 1.0
    light.Direction.z = 1.0
    device.SetLight(0, light)
    device.LightEnable(0, 1)
    angle = np.pi / 3
    turn = np.eye(4)
    turn[0, 0] = turn[2, 2] = np.cos(angle)
    turn[0, 2], turn[2, 0] = np.sin(angle), -np.sin(angle)
    lift = np.eye(4)
    lift[3, 2] = 0.5  # both matrices keep the quad's centre at z = 0.5
    device.SetTransform(D3DTS_WORLD, turn @ np.diag([2.0, 2.0, 2.0, 1.0]) @ lift)
    device.SetTransform(D3DTS_WORLD + 1, lift)
    fvf = D3DFVF_XYZB1 | D3DFVF_NORMAL | D3DFVF_DIFFUSE
    rows = [[f(x / 2), f(y / 2), f(0.0), f(0.5), f(0.0), f(0.0), f(-1.0), WHITE] for x, y in CORNERS]
    image = draw(device, fvf, D3DPT_TRIANGLESTRIP, 2, rows)
    expected = 255 * (0.5 * 0.5 * np.cos(angle) + 0.5)
    assert abs(int(image[16, 16, 0]) - expected) <= 1, image[16, 16]


def test_the_key_canonicalises_blending() -> None:
    state = DeviceState(8, 8)
    plain = decode_fvf(D3DFVF_XYZB4 | D3DFVF_DIFFUSE)
    assert shader_key(state, plain).blend_matrices == 0
    state.render_states[D3DRS_VERTEXBLEND] = D3DVBF_0WEIGHTS
    assert shader_key(state, plain) == shader_key(DeviceState(8, 8), plain)  # one matrix, weight 1
    state.render_states[D3DRS_VERTEXBLEND] = D3DVBF_3WEIGHTS
    key = shader_key(state, plain)
    assert (key.blend_matrices, key.blend_weights, key.blend_indices) == (4, 3, 0)
    state.render_states[D3DRS_INDEXEDVERTEXBLENDENABLE] = 1
    indexed = shader_key(state, decode_fvf(D3DFVF_XYZB4 | D3DFVF_LASTBETA_D3DCOLOR))
    assert (indexed.blend_matrices, indexed.blend_weights) == (4, 3)
    assert indexed.blend_indices == BlendIndices.D3DCOLOR and indexed.blend_matrix_count == 256
    assert shader_key(state, decode_fvf(D3DFVF_XYZB2 | D3DFVF_DIFFUSE)).blend_matrices == 3  # 2 weights
