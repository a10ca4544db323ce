"""D3DVBF_TWEENING: POSITION = POSITION1 (1 - TWEENFACTOR) + POSITION2 TWEENFACTOR, the normal likewise, the
second position and normal declared as POSITION and NORMAL usage index 1 ("Vertex Tweening" and "Using
Vertex Tweening" pages); by hand on both backends.

A 16 x 16 pixel quad (x, y in -0.5..0.5 on a 32 x 32 target) has its first position 8 pixels left of the
centre and its second 8 pixels right: at tween factor t it lies 16 t - 8 pixels off the centre, bounding
boxes exact (whole-pixel moves, as in tests/test_vertex_blend.py). Lit probes: tolerance 1/255 (float32
against float64). Wine's d3d9 does not tween (it reports no D3DVTXPCAPS_TWEENING and draws the first
position), so the oracle cannot judge these.
"""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np
import pytest
from helpers import make_device
from vertexops_helpers import BACKENDS, box, f, lit, unlit_device

from d3d9emu import (
    D3DCLEAR_TARGET,
    D3DCLEAR_ZBUFFER,
    D3DDECL_END,
    D3DDECLTYPE_D3DCOLOR,
    D3DDECLTYPE_FLOAT3,
    D3DDECLUSAGE_COLOR,
    D3DDECLUSAGE_NORMAL,
    D3DDECLUSAGE_POSITION,
    D3DFVF_DIFFUSE,
    D3DFVF_NORMAL,
    D3DFVF_XYZ,
    D3DLIGHT9,
    D3DLIGHT_DIRECTIONAL,
    D3DMATERIAL9,
    D3DPOOL_MANAGED,
    D3DPT_TRIANGLESTRIP,
    D3DRS_LIGHTING,
    D3DRS_NORMALIZENORMALS,
    D3DRS_TWEENFACTOR,
    D3DRS_VERTEXBLEND,
    D3DVBF_DISABLE,
    D3DVBF_TWEENING,
    D3DVERTEXELEMENT9,
    D3DVTXPCAPS_TWEENING,
    F2DW,
    IDirect3DDevice9,
)
from d3d9emu.ffp.constants import prepare_constants
from d3d9emu.ffp.glsl import vertex_shader
from d3d9emu.ffp.key import ShaderKey, shader_key
from d3d9emu.fvf import decode_declaration, decode_fvf
from d3d9emu.state import DeviceState

WHITE = 0xFFFFFFFF
CORNERS = ((-0.5, -0.5), (-0.5, 0.5), (0.5, -0.5), (0.5, 0.5))
HOME = (8, 23, 8, 23)  # the quad's pixels unmoved
FRONT, SIDE = (0.0, 0.0, -1.0), (1.0, 0.0, 0.0)  # normals: facing the light, across it


def moved(dx: int) -> tuple[int, int, int, int]:
    return HOME[0] + dx, HOME[1] + dx, HOME[2], HOME[3]


def element(stream: int, offset: int, decltype: int, usage: int, index: int = 0) -> D3DVERTEXELEMENT9:
    return D3DVERTEXELEMENT9(stream, offset, decltype, 0, usage, index)


# the "Using Vertex Tweening" page's vertex (position, normal, position2, normal2), and a colour
DOCUMENTED = (
    element(0, 0, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_POSITION),
    element(0, 12, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_NORMAL),
    element(0, 24, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_POSITION, 1),
    element(0, 36, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_NORMAL, 1),
    element(0, 48, D3DDECLTYPE_D3DCOLOR, D3DDECLUSAGE_COLOR),
)


def _tuples(elements: tuple[D3DVERTEXELEMENT9, ...]) -> tuple[tuple[int, ...], ...]:
    return tuple((e.Stream, e.Offset, e.Type, e.Method, e.Usage, e.UsageIndex) for e in elements)


@pytest.fixture(params=BACKENDS)
def device(request: pytest.FixtureRequest) -> Iterator[IDirect3DDevice9]:
    yield from unlit_device(request.param)


def draw_up(device: IDirect3DDevice9, elements: tuple[D3DVERTEXELEMENT9, ...],
            rows: list[list[int]]) -> np.ndarray:
    """Clears to black, draws the DWORD ``rows`` as a strip of two triangles through a declaration of
    ``elements``; the (H, W, 4) RGBA target."""
    words = np.array(rows, dtype=np.uint32)
    device.Clear(0, None, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xFF000000, 1.0, 0)
    device.BeginScene()
    device.SetVertexDeclaration(device.CreateVertexDeclaration([*elements, D3DDECL_END()]))
    device.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, words, 4 * words.shape[1])
    device.EndScene()
    return device.GetRenderTarget(0).to_array()


def documented_rows(first: tuple[float, ...] = FRONT, second: tuple[float, ...] = FRONT,
                    dx0: float = -0.5, dx1: float = 0.5) -> list[list[int]]:
    """Rows of DOCUMENTED: the quad moved by ``dx0`` with normal ``first``, then by ``dx1`` with
    ``second``."""
    return [
        [f(x + dx0), f(y), f(0.5), *map(f, first), f(x + dx1), f(y), f(0.5), *map(f, second), WHITE]
        for x, y in CORNERS
    ]


@pytest.mark.parametrize(("t", "expected"), [(0.0, moved(-8)), (0.25, moved(-4)), (0.5, moved(0)),
                                             (1.0, moved(8))])
def test_tweening_blends_the_first_and_the_second_position(device: IDirect3DDevice9, t: float,
                                                            expected: tuple[int, int, int, int]) -> None:
    # D3D9: POSITION1 (1 - t) + POSITION2 t, POSITION1 being usage index 0 ("Vertex Tweening" page)
    device.SetRenderState(D3DRS_VERTEXBLEND, D3DVBF_TWEENING)
    device.SetRenderState(D3DRS_TWEENFACTOR, F2DW(t))
    assert box(lit(draw_up(device, DOCUMENTED, documented_rows()))) == expected


def test_tweening_off_draws_the_first_position(device: IDirect3DDevice9) -> None:
    device.SetRenderState(D3DRS_TWEENFACTOR, F2DW(1.0))
    assert box(lit(draw_up(device, DOCUMENTED, documented_rows()))) == moved(-8)  # D3DVBF_DISABLE


def test_tweening_reads_the_second_position_from_another_stream(device: IDirect3DDevice9) -> None:
    """Position 0 on stream 0, position 1 on stream 1 (12-byte vertices each), the colour on stream 0."""
    first = np.array([[f(x - 0.5), f(y), f(0.5), WHITE] for x, y in CORNERS], np.uint32)
    second = np.array([[f(x + 0.5), f(y), f(0.5)] for x, y in CORNERS], np.uint32)
    for stream, data in ((0, first), (1, second)):
        raw = data.view(np.uint8).reshape(-1)
        vb = device.CreateVertexBuffer(raw.nbytes, 0, 0, D3DPOOL_MANAGED)
        vb.Lock(0, 0, 0)[:] = raw
        vb.Unlock()
        device.SetStreamSource(stream, vb, 0, raw.nbytes // 4)
    device.SetVertexDeclaration(device.CreateVertexDeclaration([
        element(0, 0, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_POSITION),
        element(0, 12, D3DDECLTYPE_D3DCOLOR, D3DDECLUSAGE_COLOR),
        element(1, 0, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_POSITION, 1),
        D3DDECL_END(),
    ]))
    device.SetRenderState(D3DRS_VERTEXBLEND, D3DVBF_TWEENING)
    device.SetRenderState(D3DRS_TWEENFACTOR, F2DW(0.25))
    device.Clear(0, None, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xFF000000, 1.0, 0)
    device.BeginScene()
    device.DrawPrimitive(D3DPT_TRIANGLESTRIP, 0, 2)
    device.EndScene()
    assert box(lit(device.GetRenderTarget(0).to_array())) == moved(-4)


def _light(device: IDirect3DDevice9, normalize: bool) -> None:
    """A white directional light along +z on a white material; N.L is the red channel / 255."""
    device.SetRenderState(D3DRS_LIGHTING, 1)
    device.SetRenderState(D3DRS_NORMALIZENORMALS, int(normalize))
    material = D3DMATERIAL9()
    material.Diffuse.r = material.Diffuse.g = material.Diffuse.b = material.Diffuse.a = 1.0
    device.SetMaterial(material)
    light = D3DLIGHT9(Type=D3DLIGHT_DIRECTIONAL)
    light.Diffuse.r = light.Diffuse.g = light.Diffuse.b = 1.0
    light.Direction.z = 1.0
    device.SetLight(0, light)
    device.LightEnable(0, 1)


@pytest.mark.parametrize(
    ("t", "normalize", "expected"),
    [
        (0.0, False, 1.0),
        (1.0, False, 0.0),
        (0.25, False, 0.75),  # n = (0.25, 0, -0.75): N.L = 0.75
        (0.25, True, 0.75 / np.sqrt(0.625)),  # |n| = sqrt(0.25^2 + 0.75^2): 0.9487
    ],
)
def test_tweening_blends_the_normals_before_lighting(device: IDirect3DDevice9, t: float, normalize: bool,
                                                      expected: float) -> None:
    # D3D9: "The same approach is used for calculating normals", before lighting ("Vertex Tweening" page);
    # D3DRS_NORMALIZENORMALS normalises the tweened normal
    _light(device, normalize)
    device.SetRenderState(D3DRS_VERTEXBLEND, D3DVBF_TWEENING)
    device.SetRenderState(D3DRS_TWEENFACTOR, F2DW(t))
    image = draw_up(device, DOCUMENTED, documented_rows(FRONT, SIDE, 0.0, 0.0))
    assert abs(int(image[16, 16, 0]) - 255 * expected) <= 1, image[16, 16]


def test_a_second_normal_alone_is_tweened(device: IDirect3DDevice9) -> None:
    # D3D9: the vertex type "uses a second normal or a second position" ("Using Vertex Tweening" page)
    _light(device, False)
    device.SetRenderState(D3DRS_VERTEXBLEND, D3DVBF_TWEENING)
    device.SetRenderState(D3DRS_TWEENFACTOR, F2DW(0.25))
    elements = (
        element(0, 0, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_POSITION),
        element(0, 12, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_NORMAL),
        element(0, 24, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_NORMAL, 1),
        element(0, 36, D3DDECLTYPE_D3DCOLOR, D3DDECLUSAGE_COLOR),
    )
    rows = [[f(x), f(y), f(0.5), *map(f, FRONT), *map(f, SIDE), WHITE] for x, y in CORNERS]
    image = draw_up(device, elements, rows)
    assert box(lit(image)) == HOME
    assert abs(int(image[16, 16, 0]) - 255 * 0.75) <= 1, image[16, 16]


def test_without_a_second_position_tweening_draws_the_first(device: IDirect3DDevice9) -> None:
    device.SetRenderState(D3DRS_VERTEXBLEND, D3DVBF_TWEENING)
    device.SetRenderState(D3DRS_TWEENFACTOR, F2DW(1.0))
    elements = (element(0, 0, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_POSITION),
                element(0, 12, D3DDECLTYPE_D3DCOLOR, D3DDECLUSAGE_COLOR))
    rows = [[f(x - 0.5), f(y), f(0.5), WHITE] for x, y in CORNERS]
    assert box(lit(draw_up(device, elements, rows))) == moved(-8)


# --- the key and the constants ----------------------------------------------------------------------
def _key(blend: int, layout_elements: tuple[D3DVERTEXELEMENT9, ...] | None, lighting: bool = False,
         factor: float = 0.0) -> ShaderKey:
    state = DeviceState(8, 8)
    state.render_states[D3DRS_LIGHTING] = int(lighting)
    state.render_states[D3DRS_VERTEXBLEND] = blend
    state.render_states[D3DRS_TWEENFACTOR] = F2DW(factor)
    if lighting:
        state.lights[0] = D3DLIGHT9(Type=D3DLIGHT_DIRECTIONAL)
        state.enable_light(0, True)
    layout = (decode_fvf(D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_DIFFUSE) if layout_elements is None
              else decode_declaration(_tuples(layout_elements)))
    return shader_key(state, layout)


def test_the_key_tweens_only_with_a_second_position() -> None:
    key = _key(D3DVBF_TWEENING, DOCUMENTED, lighting=True)
    assert (key.tweening, key.tween_normals) == (True, True)
    assert "mix(in_position, in_position2, tween_factor)" in vertex_shader(key)
    # unlit: the second normal is not read
    assert (_key(D3DVBF_TWEENING, DOCUMENTED).tweening, _key(D3DVBF_TWEENING, DOCUMENTED).tween_normals) == (
        True, False)
    # not tweening: the key is that of DISABLE, whatever the declaration or TWEENFACTOR
    untweened = DOCUMENTED[:2] + DOCUMENTED[4:]
    assert _key(D3DVBF_DISABLE, DOCUMENTED, True, 0.5) == _key(D3DVBF_DISABLE, untweened, True)
    assert _key(D3DVBF_TWEENING, None, True, 0.5) == _key(D3DVBF_DISABLE, None, True)
    assert _key(D3DVBF_TWEENING, DOCUMENTED, True, 0.5) == _key(D3DVBF_TWEENING, DOCUMENTED, True, 0.75)


def test_tweenfactor_feeds_the_render_state_constants() -> None:
    state = DeviceState(8, 8)
    state.render_states[D3DRS_TWEENFACTOR] = F2DW(0.25)
    assert prepare_constants(state, ShaderKey()).tween_factor == 0.25
    assert prepare_constants(DeviceState(8, 8), ShaderKey()).tween_factor == 0.0  # the default


def test_caps_report_tweening() -> None:
    # D3D9: an application checks D3DVTXPCAPS_TWEENING in VertexProcessingCaps ("Using Vertex Tweening")
    caps = make_device(8, 8).GetDeviceCaps()
    assert caps.VertexProcessingCaps & D3DVTXPCAPS_TWEENING == D3DVTXPCAPS_TWEENING
