"""Several vertex streams: SetStreamSource/GetStreamSource on streams 0..15, SetStreamSourceFreq, and draws
whose declared elements lie on several streams with their own offsets and strides, on both backends.

The oracle's values come from tests/oracle/vertex_input_probe.hr (vertex_input_oracle); each test names
the checks it compares with.
"""

from __future__ import annotations

import numpy as np
import pytest
from helpers import make_device
from vertex_input_oracle import POSITIONT, QUAD_T, Probe, element, oracle

from d3d9emu import (
    D3D_OK,
    D3DDECLTYPE_D3DCOLOR,
    D3DDECLTYPE_FLOAT2,
    D3DDECLTYPE_FLOAT3,
    D3DDECLUSAGE_COLOR,
    D3DDECLUSAGE_POSITION,
    D3DDECLUSAGE_TEXCOORD,
    D3DERR_INVALIDCALL,
    D3DFMT_INDEX16,
    D3DFVF_XYZ,
    D3DPOOL_MANAGED,
    D3DPT_TRIANGLELIST,
    D3DPT_TRIANGLESTRIP,
    D3DRS_SPECULARENABLE,
    D3DSTREAMSOURCE_INDEXEDDATA,
    D3DSTREAMSOURCE_INSTANCEDATA,
    D3DError,
)

BACKENDS = ["gl", "reference"]


def _hr(call: object) -> int:
    try:
        result = call()  # type: ignore[operator]
    except D3DError as error:
        return error.hr
    return result if isinstance(result, int) else D3D_OK


def test_caps_report_16_streams() -> None:
    caps = make_device(8, 8, backend="reference").GetDeviceCaps()
    assert caps.MaxStreams == oracle("caps_max_streams") == 16
    assert caps.MaxStreamStride == oracle("caps_max_stream_stride") == 1024


def test_set_and_get_stream_source_on_streams_1_to_15() -> None:
    device = make_device(8, 8, backend="reference")
    vb = device.CreateVertexBuffer(256, 0, 0, D3DPOOL_MANAGED)
    assert device.SetStreamSource(15, vb, 8, 20) == oracle("set_stream_15") == D3D_OK
    got, offset, stride = device.GetStreamSource(15)
    assert (got is vb) == bool(oracle("get_stream_15_is_vb"))
    assert (offset, stride) == (oracle("get_stream_15_offset"), oracle("get_stream_15_stride")) == (8, 20)
    assert _hr(lambda: device.SetStreamSource(16, vb, 0, 20)) == oracle("set_stream_16") == D3DERR_INVALIDCALL
    assert _hr(lambda: device.GetStreamSource(16)) == oracle("get_stream_16") == D3DERR_INVALIDCALL
    for check, args in (
        ("set_stream_1_stride_0", (1, vb, 0, 0)),
        ("set_stream_1_offset_beyond", (1, vb, 1000, 16)),
        ("set_stream_1_offset_odd", (1, vb, 3, 16)),
        ("set_stream_1_stride_huge", (1, vb, 0, 4096)),
        ("set_stream_null", (15, None, 0, 0)),
    ):
        assert device.SetStreamSource(*args) == oracle(check) == D3D_OK
    assert device.GetStreamSource(15) == (None, 0, 0)
    assert device.GetStreamSource(1)[0] is vb


def test_bound_streams_hold_their_buffers_until_unbound() -> None:
    device = make_device(8, 8, backend="reference")
    vb = device.CreateVertexBuffer(64, 0, 0, D3DPOOL_MANAGED)
    device.SetStreamSource(3, vb, 0, 16)
    assert vb.Release() == 1  # the device's reference (as for stream 0)
    assert not vb.is_released
    device.SetStreamSource(3, None, 0, 0)
    assert vb.is_released


def test_stream_source_frequencies_match_the_oracle() -> None:
    device = make_device(8, 8, backend="reference")
    assert device.GetStreamSourceFreq(0) == oracle("get_freq_default") == 1
    for check, stream, setting in (
        ("set_freq_0_indexed_2", 0, D3DSTREAMSOURCE_INDEXEDDATA | 2),
        ("set_freq_1_instance_1", 1, D3DSTREAMSOURCE_INSTANCEDATA | 1),
        ("set_freq_0_instance_1", 0, D3DSTREAMSOURCE_INSTANCEDATA | 1),
        ("set_freq_0_both", 0, D3DSTREAMSOURCE_INSTANCEDATA | D3DSTREAMSOURCE_INDEXEDDATA | 1),
        ("set_freq_1_3", 1, 3),
        ("set_freq_1_0", 1, 0),
        ("set_freq_16", 16, 1),
    ):
        assert _hr(lambda s=stream, v=setting: device.SetStreamSourceFreq(s, v)) == oracle(check), check
    assert device.GetStreamSourceFreq(1) == oracle("get_freq_1") == 3
    assert device.GetStreamSourceFreq(0) == oracle("get_freq_0") == D3DSTREAMSOURCE_INDEXEDDATA | 2


def _three_streams(probe: Probe) -> None:
    """The probe's three_streams scene: position on 0, diffuse on 1, specular at offset 4 of 12-byte
    vertices on 2. The probe's stream 2 buffer holds 10 DWORDs, so its vertex 3 reads beyond the buffer, which
    Wine draws (as 0); here the buffer holds 12, zero beyond the 10, since d3d9emu rejects draws reading
    beyond a buffer."""
    probe.declare(
        POSITIONT,
        element(2, 4, D3DDECLTYPE_D3DCOLOR, D3DDECLUSAGE_COLOR, 1),
        element(1, 0, D3DDECLTYPE_D3DCOLOR, D3DDECLUSAGE_COLOR),
    )
    probe.bind(0, QUAD_T, 16)
    probe.bind(1, np.full(4, 0xFF200000, np.uint32), 4)
    specular = np.array([0, 0xFF000040, 0, 0, 0xFF000040, 0, 0, 0xFF000040, 0, 0xFF000040, 0, 0], np.uint32)
    probe.bind(2, specular, 12)


@pytest.mark.parametrize("backend", BACKENDS)
def test_three_streams_with_their_offsets_and_strides(backend: str) -> None:
    probe = Probe(backend)
    _three_streams(probe)
    probe.device.SetRenderState(D3DRS_SPECULARENABLE, 1)
    # exact: 0x20 red plus the blue specular of vertices 0..2 (0x40) and a little of vertex 3's (0), each
    # vertex's specular read at offset 4 of its 12 bytes
    assert probe.draw_quad() == oracle("three_streams_specular") == 0x20003F
    probe.device.SetRenderState(D3DRS_SPECULARENABLE, 0)
    assert probe.draw_quad() == oracle("three_streams") == 0x200000


@pytest.mark.parametrize("backend", BACKENDS)
def test_an_element_on_a_stream_without_a_buffer_reads_as_absent(backend: str) -> None:
    probe = Probe(backend)
    _three_streams(probe)
    probe.device.SetStreamSource(2, None, 0, 0)
    assert probe.draw_quad() == oracle("stream_unbound") == 0x200000
    probe.declare(POSITIONT, element(3, 0, D3DDECLTYPE_D3DCOLOR, D3DDECLUSAGE_COLOR))
    assert probe.draw_quad() == oracle("draw_stream_3_unbound") == 0xFFFFFF
    probe.device.SetStreamSource(0, None, 0, 0)
    assert probe.draw_quad() == oracle("draw_stream_0_unbound") == 0x336699


@pytest.mark.parametrize("backend", BACKENDS)
def test_stream_offset_moves_every_vertex_of_that_stream(backend: str) -> None:
    probe = Probe(backend)
    _three_streams(probe)
    probe.device.SetStreamSource(2, probe.buffers[2], 4, 12)
    probe.device.SetRenderState(D3DRS_SPECULARENABLE, 1)
    # offset 4 + 4: each vertex's specular word is 0 now
    assert probe.draw_quad() == oracle("stream_offset_4") == 0x200000


@pytest.mark.parametrize("backend", BACKENDS)
def test_instance_data_is_read_per_instance(backend: str) -> None:
    probe = Probe(backend)
    probe.declare(POSITIONT, element(1, 0, D3DDECLTYPE_D3DCOLOR, D3DDECLUSAGE_COLOR))
    probe.bind(0, QUAD_T, 16)
    probe.bind(1, np.array([0xFF00FF00, 0xFFFF0000, 0xFFFF0000, 0xFFFF0000], np.uint32), 4)
    device = probe.device
    device.SetStreamSourceFreq(0, D3DSTREAMSOURCE_INDEXEDDATA | 1)
    device.SetStreamSourceFreq(1, D3DSTREAMSOURCE_INSTANCEDATA | 1)
    assert probe.draw_quad() == oracle("instanced_draw_centre") == 0x00FF00
    assert probe.pixel(60, 60) == oracle("instanced_draw_corner") == 0x00FF00
    device.SetStreamSourceFreq(0, 1)
    device.SetStreamSourceFreq(1, 1)
    assert probe.draw_quad(60, 60) == oracle("plain_draw_corner") == 0xFF0000


@pytest.mark.parametrize("backend", BACKENDS)
def test_two_instances_draw_the_second_instance_colour_last(backend: str) -> None:
    # hand-computed: instance 1 reads stream 1's vertex 1 (red) and is drawn after instance 0 (green)
    probe = Probe(backend)
    probe.declare(POSITIONT, element(1, 0, D3DDECLTYPE_D3DCOLOR, D3DDECLUSAGE_COLOR))
    probe.bind(0, QUAD_T, 16)
    probe.bind(1, np.array([0xFF00FF00, 0xFFFF0000], np.uint32), 4)
    probe.device.SetStreamSourceFreq(0, D3DSTREAMSOURCE_INDEXEDDATA | 2)
    probe.device.SetStreamSourceFreq(1, D3DSTREAMSOURCE_INSTANCEDATA | 1)
    with probe.device.emu.recorded_draws() as calls:
        assert probe.draw_quad() == 0xFF0000
    assert len(calls) == 2


@pytest.mark.parametrize("backend", BACKENDS)
def test_indexed_draw_reads_every_stream_at_the_base_vertex(backend: str) -> None:
    # hand-computed: a quad of two triangles at base vertex 2; position and texture-free colours on two
    # streams of different strides; vertices 0 and 1 of each stream are never read
    probe = Probe(backend)
    device = probe.device
    positions = np.zeros((6, 4), np.float32)
    positions[2:] = QUAD_T
    colors = np.zeros((6, 2), np.uint32)  # 8-byte vertices, the colour first
    colors[:2, 0] = 0xFFFFFFFF
    colors[2:, 0] = 0xFF0080FF
    probe.declare(POSITIONT, element(1, 0, D3DDECLTYPE_D3DCOLOR, D3DDECLUSAGE_COLOR))
    probe.bind(0, positions, 16)
    probe.bind(1, colors, 8)
    ib = device.CreateIndexBuffer(12, 0, D3DFMT_INDEX16, D3DPOOL_MANAGED)
    ib.Lock(0, 0, 0).view(np.uint16)[:] = [0, 1, 2, 2, 1, 3]
    ib.Unlock()
    device.SetIndices(ib)
    device.Clear(0, None, 1, 0xFF336699, 1.0, 0)
    device.BeginScene()
    assert device.DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 2, 0, 4, 0, 2) == D3D_OK
    device.EndScene()
    assert probe.pixel(32, 32) == probe.pixel(10, 50) == 0x0080FF


@pytest.mark.parametrize("backend", BACKENDS)
def test_stream_of_stride_0_repeats_its_first_vertex(backend: str) -> None:
    # hand-computed: stride 0 reads the same colour for every vertex
    probe = Probe(backend)
    probe.declare(POSITIONT, element(1, 0, D3DDECLTYPE_D3DCOLOR, D3DDECLUSAGE_COLOR))
    probe.bind(0, QUAD_T, 16)
    probe.bind(1, np.array([0xFF123456], np.uint32), 0)
    assert probe.draw_quad() == probe.pixel(2, 60) == 0x123456


@pytest.mark.parametrize("backend", BACKENDS)
def test_vertices_beyond_a_streams_buffer_are_rejected(backend: str) -> None:
    probe = Probe(backend)
    probe.declare(POSITIONT, element(1, 0, D3DDECLTYPE_D3DCOLOR, D3DDECLUSAGE_COLOR))
    probe.bind(0, QUAD_T, 16)
    probe.bind(1, np.zeros(3, np.uint32), 4)  # 3 colours for 4 vertices
    device = probe.device
    device.BeginScene()
    with pytest.raises(D3DError, match="of stream 1 lie beyond the vertex buffer's 12 bytes"):
        device.DrawPrimitive(D3DPT_TRIANGLESTRIP, 0, 2)
    device.EndScene()


@pytest.mark.parametrize("backend", BACKENDS)
def test_changing_a_streams_data_redraws_with_the_new_bytes(backend: str) -> None:
    # the GL backend caches vertex arrays per stream binding and re-uploads a buffer after Unlock
    probe = Probe(backend)
    probe.declare(
        element(0, 0, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_POSITION),
        element(1, 4, D3DDECLTYPE_D3DCOLOR, D3DDECLUSAGE_COLOR),
        element(1, 0, D3DDECLTYPE_FLOAT2, D3DDECLUSAGE_TEXCOORD, 3),
    )
    positions = np.array([[-1, -1, 0.5], [1, -1, 0.5], [-1, 1, 0.5], [1, 1, 0.5]], np.float32)
    probe.bind(0, positions, 12)
    second = np.zeros((4, 3), np.uint32)
    second[:, 1] = 0xFF00FF00
    probe.bind(1, second, 12)
    assert probe.draw_quad() == 0x00FF00
    vb = probe.buffers[1]
    vb.Lock(0, 0, 0).view(np.uint32).reshape(4, 3)[:, 1] = 0xFF0000FF
    vb.Unlock()
    assert probe.draw_quad() == 0x0000FF


def test_get_stream_source_of_stream_0_after_an_up_draw_of_a_declaration() -> None:
    device = make_device(8, 8, backend="reference")
    vb = device.CreateVertexBuffer(64, 0, D3DFVF_XYZ, D3DPOOL_MANAGED)
    device.SetStreamSource(0, vb, 0, 12)
    device.SetStreamSource(1, vb, 0, 12)
    declaration = device.CreateVertexDeclaration(
        [
            element(0, 0, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_POSITION),
            element(1, 0, D3DDECLTYPE_FLOAT2, D3DDECLUSAGE_TEXCOORD),
        ]
        + [__import__("d3d9emu").D3DDECL_END()]
    )
    device.SetVertexDeclaration(declaration)
    device.BeginScene()
    data = np.zeros((3, 3), np.float32)
    assert device.DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, data, 12) == oracle("draw_up_with_decl_stream_3")
    device.EndScene()
    # D3D9: the *UP draws unset stream 0 only (DrawPrimitiveUP page)
    assert device.GetStreamSource(0) == (None, 0, 0)
    assert device.GetStreamSource(1)[0] is vb


@pytest.mark.parametrize("backend", BACKENDS)
def test_explain_pixel_replays_a_draw_of_two_streams(backend: str) -> None:
    probe = Probe(backend)
    probe.device.emu.record_explanations = True
    probe.declare(POSITIONT, element(1, 0, D3DDECLTYPE_D3DCOLOR, D3DDECLUSAGE_COLOR))
    probe.bind(0, QUAD_T, 16)
    probe.bind(1, np.full(4, 0xFF4080C0, np.uint32), 4)
    assert probe.draw_quad() == 0x4080C0
    # the buffer changes after the draw: the explanation reads the bytes drawn
    probe.buffers[1].Lock(0, 0, 0).view(np.uint32)[:] = 0xFF000000
    probe.buffers[1].Unlock()
    explained = probe.device.emu.explain_pixel(32, 32)
    assert explained.computed8[:3] == (0x40, 0x80, 0xC0)


@pytest.mark.parametrize("backend", BACKENDS)
def test_vertex_blending_reads_blend_weights_from_another_stream(backend: str) -> None:
    # hand-computed: 1WEIGHTS blends world 0 by the weight and world 1 by 1 - weight; a weight of 0 on
    # stream 1 draws the quad through world 1 (identity) while world 0 moves it off the target
    from d3d9emu import (
        D3DDECLTYPE_FLOAT1,
        D3DDECLUSAGE_BLENDWEIGHT,
        D3DRS_VERTEXBLEND,
        D3DTS_WORLDMATRIX,
        D3DVBF_1WEIGHTS,
        D3DXMatrixIdentity,
        D3DXMatrixTranslation,
    )

    probe = Probe(backend)
    device = probe.device
    device.SetRenderState(D3DRS_VERTEXBLEND, D3DVBF_1WEIGHTS)
    device.SetTransform(D3DTS_WORLDMATRIX(0), D3DXMatrixTranslation(10, 0, 0))
    device.SetTransform(D3DTS_WORLDMATRIX(1), D3DXMatrixIdentity())
    probe.declare(
        element(0, 0, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_POSITION),
        element(1, 0, D3DDECLTYPE_FLOAT1, D3DDECLUSAGE_BLENDWEIGHT),
    )
    probe.bind(0, np.array([[-1, -1, 0.5], [1, -1, 0.5], [-1, 1, 0.5], [1, 1, 0.5]], np.float32), 12)
    probe.bind(1, np.zeros(4, np.float32), 4)
    assert probe.draw_quad() == 0xFFFFFF
    probe.bind(1, np.ones(4, np.float32), 4)
    assert probe.draw_quad() == 0x336699
