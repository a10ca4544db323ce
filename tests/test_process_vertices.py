"""ProcessVertices: the fixed-function vertex stage on the CPU into a vertex buffer of screen-space
vertices, compared with what tests/oracle/vertex_input_probe.c read back on the oracle (pv_* checks of
tests/oracle/vertex_input_probe.hr) and with Windows' values recorded by Wine's visual.c
test_process_vertices. The engine is the reference backend's, so the device's backend does not matter;
both are run.
"""

from __future__ import annotations

import numpy as np
import pytest
from helpers import make_device
from vertex_input_oracle import element, oracle

from d3d9emu import (
    D3D_OK,
    D3DDECL_END,
    D3DDECLTYPE_D3DCOLOR,
    D3DDECLTYPE_FLOAT2,
    D3DDECLTYPE_FLOAT3,
    D3DDECLTYPE_FLOAT4,
    D3DDECLUSAGE_COLOR,
    D3DDECLUSAGE_POSITION,
    D3DDECLUSAGE_POSITIONT,
    D3DDECLUSAGE_TEXCOORD,
    D3DERR_INVALIDCALL,
    D3DFOG_LINEAR,
    D3DFVF_DIFFUSE,
    D3DFVF_NORMAL,
    D3DFVF_SPECULAR,
    D3DFVF_TEX1,
    D3DFVF_XYZ,
    D3DFVF_XYZRHW,
    D3DLIGHT9,
    D3DLIGHT_DIRECTIONAL,
    D3DMATERIAL9,
    D3DMATRIX,
    D3DPOOL_SYSTEMMEM,
    D3DPV_DONOTCOPYDATA,
    D3DRS_FOGENABLE,
    D3DRS_FOGEND,
    D3DRS_FOGSTART,
    D3DRS_FOGVERTEXMODE,
    D3DRS_LIGHTING,
    D3DRS_SPECULARENABLE,
    D3DTS_PROJECTION,
    D3DTS_WORLD,
    D3DVIEWPORT9,
    F2DW,
    D3DError,
)

BACKENDS = ["gl", "reference"]
SOURCE_FVF = D3DFVF_XYZ | D3DFVF_DIFFUSE | D3DFVF_TEX1
DEST_FVF = D3DFVF_XYZRHW | D3DFVF_DIFFUSE | D3DFVF_TEX1
SOURCE = np.zeros(4, [("p", "<f4", 3), ("c", "<u4"), ("t", "<f4", 2)])
SOURCE["p"] = [(-0.5, -0.5, 0.0), (-0.5, 0.5, 0.25), (0.5, -0.5, 0.5), (0.5, 0.5, 1.0)]
SOURCE["c"] = [0xFFFF0000, 0xFF00FF00, 0xFF0000FF, 0xFFFFFFFF]
SOURCE["t"] = [(0.0, 0.25), (0.25, 0.5), (0.5, 0.75), (1.0, 1.0)]
FLOAT_TOLERANCE = 1e-5  # the oracle computes in float32; the reference in float64 then rounds to float32


def _matrix(values: dict[str, float]) -> D3DMATRIX:
    m = D3DMATRIX()
    for name, value in values.items():
        setattr(m, name, value)
    return m


def _buffer(device: object, data: np.ndarray | int, fvf: int) -> object:
    size = data if isinstance(data, int) else data.nbytes
    vb = device.CreateVertexBuffer(size, 0, fvf, D3DPOOL_SYSTEMMEM)  # type: ignore[attr-defined]
    raw = vb.Lock(0, 0, 0).view(np.uint8)
    if isinstance(data, int):
        raw[:] = 0xAB
    else:
        raw[:] = np.ascontiguousarray(data).view(np.uint8).reshape(-1)
    vb.Unlock()
    return vb


def _probe_device(backend: str) -> tuple[object, object, object]:
    """The probe's ProcessVertices setup: world half scale moved 0.25 in x, a projection whose w is
    1 + z / 2, viewport (8, 4, 48, 40, 0.25, 0.75), FVF XYZ | DIFFUSE | TEX1 on stream 0; the destination
    holds 8 vertices of XYZRHW | DIFFUSE | TEX1, every byte 0xAB."""
    device = make_device(64, 64, backend=backend)
    source = _buffer(device, SOURCE, SOURCE_FVF)
    destination = _buffer(device, 8 * 28, DEST_FVF)
    device.SetRenderState(D3DRS_LIGHTING, 0)
    device.SetTransform(D3DTS_WORLD, _matrix({"_11": 0.5, "_22": 0.5, "_33": 1, "_44": 1, "_41": 0.25}))
    device.SetTransform(D3DTS_PROJECTION, _matrix({"_11": 1, "_22": 1, "_33": 1, "_34": 0.5, "_44": 1}))
    device.SetViewport(D3DVIEWPORT9(8, 4, 48, 40, 0.25, 0.75))
    device.SetFVF(SOURCE_FVF)
    device.SetStreamSource(0, source, 0, 24)
    return device, source, destination


def _dwords(vb: object) -> np.ndarray:
    data = vb.Lock(0, 0, 0).view(np.uint8).copy()  # type: ignore[attr-defined]
    vb.Unlock()  # type: ignore[attr-defined]
    return data.view("<u4")


def _agree(got: np.ndarray, checks: list[str]) -> None:
    """Each DWORD equals the oracle's: D3DCOLORs exactly, floats within FLOAT_TOLERANCE."""
    for value, check in zip(got, checks, strict=True):
        expected = oracle(check)
        if value == expected:
            continue
        as_float = np.array([value, expected], "<u4").view("<f4")
        assert abs(float(as_float[0]) - float(as_float[1])) <= FLOAT_TOLERANCE * max(
            1.0, abs(float(as_float[1]))
        ), (check, hex(int(value)), hex(expected))


@pytest.mark.parametrize("backend", BACKENDS)
def test_process_vertices_writes_screen_positions_colours_and_texcoords(backend: str) -> None:
    device, _, destination = _probe_device(backend)
    assert device.ProcessVertices(0, 1, 4, destination, None, 0) == oracle("pv_fvf") == D3D_OK
    got = _dwords(destination)
    # vertex 0 and vertices 5..7 are left as they were (0xABABABAB)
    _agree(got[:42], [f"pv_fvf_dword_{i}" for i in range(42)])


def test_windows_values_of_wine_visual_test_process_vertices() -> None:
    # D3D9: Windows in Wine's visual.c test_process_vertices: world scale 0.5 on a 640x480 device gives
    # (240, 300, 0, 1), (240, 180, 0, 1), (400, 300, 0, 1), (400, 180, 0, 1), colours and coordinates copied
    device = make_device(640, 480, backend="reference")
    source = _buffer(device, SOURCE, SOURCE_FVF)
    destination = _buffer(device, 4 * 28, DEST_FVF)
    points = SOURCE.copy()
    points["p"][:, 2] = 0
    source.Lock(0, 0, 0).view(np.uint8)[:] = points.view(np.uint8)
    source.Unlock()
    device.SetRenderState(D3DRS_LIGHTING, 0)
    device.SetTransform(D3DTS_WORLD, _matrix({"_11": 0.5, "_22": 0.5, "_33": 1, "_44": 1}))
    device.SetFVF(SOURCE_FVF)
    device.SetStreamSource(0, source, 0, 24)
    device.ProcessVertices(0, 0, 4, destination, None, 0)
    out = destination.Lock(0, 0, 0)
    assert np.array_equal(out["position"], [[240, 300, 0], [240, 180, 0], [400, 300, 0], [400, 180, 0]])
    assert np.array_equal(out["rhw"], [1, 1, 1, 1])
    assert list(out["diffuse"]) == list(SOURCE["c"])
    assert np.array_equal(out["tex0"], SOURCE["t"])
    destination.Unlock()


@pytest.mark.parametrize("backend", BACKENDS)
def test_process_vertices_from_a_start_index_and_with_donotcopydata(backend: str) -> None:
    device, _, destination = _probe_device(backend)
    device.ProcessVertices(0, 1, 4, destination, None, 0)
    assert device.ProcessVertices(2, 0, 2, destination, None, 0) == oracle("pv_src_start_2")
    x = _dwords(destination)[:1].view("<f4")[0]
    assert int(x * np.float32(1000)) == oracle(
        "pv_src_start_2_x"
    )  # 41.6: vertex 2's x, times 1000 in float32
    assert device.ProcessVertices(0, 5, 1, destination, None, D3DPV_DONOTCOPYDATA) == oracle(
        "pv_donotcopydata"
    )
    _agree(_dwords(destination)[35:42], [f"pv_donotcopydata_dword_{i}" for i in range(35, 42)])


@pytest.mark.parametrize("backend", BACKENDS)
def test_process_vertices_writes_vertices_outside_the_viewport_and_behind_the_eye(backend: str) -> None:
    device, source, destination = _probe_device(backend)
    far = SOURCE[:2].copy()
    far["p"] = [(4.0, 0.0, 0.5), (0.0, 0.0, -3.0)]
    far["c"] = [0xFF123456, 0xFF654321]
    far["t"] = 0
    source.Lock(0, 0, 0).view(np.uint8)[: far.nbytes] = far.view(np.uint8)
    source.Unlock()
    assert device.ProcessVertices(0, 0, 2, destination, None, 0) == oracle("pv_outside")
    _agree(_dwords(destination)[:14], [f"pv_outside_dword_{i}" for i in range(14)])


@pytest.mark.parametrize("backend", BACKENDS)
def test_process_vertices_lights_and_fogs(backend: str) -> None:
    device, _, _ = _probe_device(backend)
    light = D3DLIGHT9(Type=D3DLIGHT_DIRECTIONAL)
    light.Diffuse.r, light.Diffuse.g, light.Diffuse.b, light.Diffuse.a = 1.0, 0.5, 0.25, 1.0
    light.Specular.r = light.Specular.g = light.Specular.b = light.Specular.a = 1.0
    light.Direction.z = 1.0
    material = D3DMATERIAL9(Power=10.0)
    material.Diffuse.r = material.Diffuse.g = material.Diffuse.b = 1.0
    material.Diffuse.a = 0.5
    material.Specular.r = material.Specular.g = material.Specular.b = material.Specular.a = 1.0
    device.SetLight(0, light)
    device.LightEnable(0, 1)
    device.SetMaterial(material)
    device.SetRenderState(D3DRS_LIGHTING, 1)
    device.SetRenderState(D3DRS_SPECULARENABLE, 1)
    vertices = np.array([[0, 0, 0.5, 0, 0, -1], [0.25, 0.25, 0.5, 0, 0.6, -0.8]], np.float32)
    source = _buffer(device, vertices, D3DFVF_XYZ | D3DFVF_NORMAL)
    destination = _buffer(device, 2 * 24, D3DFVF_XYZRHW | D3DFVF_DIFFUSE | D3DFVF_SPECULAR)
    device.SetFVF(D3DFVF_XYZ | D3DFVF_NORMAL)
    device.SetStreamSource(0, source, 0, 24)
    assert device.ProcessVertices(0, 0, 2, destination, None, 0) == oracle("pv_lit")
    _agree(_dwords(destination), [f"pv_lit_dword_{i}" for i in range(12)])
    device.SetRenderState(D3DRS_FOGENABLE, 1)
    device.SetRenderState(D3DRS_FOGVERTEXMODE, D3DFOG_LINEAR)
    device.SetRenderState(D3DRS_FOGSTART, F2DW(0.25))
    device.SetRenderState(D3DRS_FOGEND, F2DW(1.0))
    assert device.ProcessVertices(0, 0, 2, destination, None, 0) == oracle("pv_fog")
    # the fog factor (1 - 0.5) / 0.75 = 2/3 goes out as the specular alpha 0xAA
    _agree(_dwords(destination), [f"pv_fog_dword_{i}" for i in range(12)])


@pytest.mark.parametrize("backend", BACKENDS)
def test_process_vertices_into_a_declared_destination(backend: str) -> None:
    # D3D9: pVertexDecl lays out the output (Windows: Wine's visual.c test_process_vertices writes through
    # a POSITIONT, COLOR0, TEXCOORD0 declaration into an FVF-0 buffer; the oracle writes nothing there,
    # pv_dest_decl_dword_*, as Wine reads only the buffer's FVF)
    device, _, _ = _probe_device(backend)
    declaration = device.CreateVertexDeclaration(
        [
            element(0, 0, D3DDECLTYPE_FLOAT4, D3DDECLUSAGE_POSITIONT),
            element(0, 16, D3DDECLTYPE_D3DCOLOR, D3DDECLUSAGE_COLOR),
            element(0, 20, D3DDECLTYPE_FLOAT2, D3DDECLUSAGE_TEXCOORD),
            D3DDECL_END(),
        ]
    )
    destination = _buffer(device, 4 * 28, 0)
    assert device.ProcessVertices(0, 0, 4, destination, declaration, 0) == oracle("pv_dest_decl")
    fvf_destination = _buffer(device, 5 * 28, DEST_FVF)
    device.ProcessVertices(0, 1, 4, fvf_destination, None, 0)
    assert np.array_equal(_dwords(destination), _dwords(fvf_destination)[7:35])


@pytest.mark.parametrize("backend", BACKENDS)
def test_process_vertices_from_a_declaration_of_two_streams(backend: str) -> None:
    device, _, destination = _probe_device(backend)
    positions = np.ascontiguousarray(SOURCE["p"]).astype(np.float32)
    rest = np.zeros(4, [("c", "<u4"), ("t", "<f4", 2)])
    rest["c"], rest["t"] = SOURCE["c"], SOURCE["t"]
    first = _buffer(device, positions, 0)
    second = _buffer(device, rest, 0)
    declaration = device.CreateVertexDeclaration(
        [
            element(0, 0, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_POSITION),
            element(1, 0, D3DDECLTYPE_D3DCOLOR, D3DDECLUSAGE_COLOR),
            element(1, 4, D3DDECLTYPE_FLOAT2, D3DDECLUSAGE_TEXCOORD),
            D3DDECL_END(),
        ]
    )
    device.SetVertexDeclaration(declaration)
    device.SetStreamSource(0, first, 0, 12)
    device.SetStreamSource(1, second, 0, 12)
    assert device.ProcessVertices(0, 1, 4, destination, None, 0) == D3D_OK
    _agree(_dwords(destination)[:42], [f"pv_fvf_dword_{i}" for i in range(42)])


def test_process_vertices_hresults_of_odd_calls() -> None:
    device, _, destination = _probe_device("reference")
    before = _dwords(destination).copy()
    assert device.ProcessVertices(0, 0, 0, destination, None, 0) == oracle("pv_count_0") == D3D_OK
    assert device.ProcessVertices(0, 6, 4, destination, None, 0) == oracle("pv_beyond_dest") == D3D_OK
    assert device.ProcessVertices(2, 0, 4, destination, None, 0) == oracle("pv_beyond_source") == D3D_OK
    no_fvf = _buffer(device, 4 * 28, 0)
    assert device.ProcessVertices(0, 0, 1, no_fvf, None, 0) == oracle("pv_dest_no_fvf_no_decl") == D3D_OK
    assert np.all(_dwords(no_fvf) == 0xABABABAB)
    # D3D9: a NULL destination crashes the oracle (pv_null_dest): Windows rejects it
    assert "pv_null_dest" in __import__("vertex_input_oracle").ORACLE
    with pytest.raises(D3DError, match="pDestBuffer is NULL") as raised:
        device.ProcessVertices(0, 0, 1, None, None, 0)
    assert raised.value.hr == D3DERR_INVALIDCALL
    assert not np.array_equal(before, _dwords(destination))  # the beyond-destination call wrote vertices 6, 7


def test_process_vertices_without_an_fvf_or_declaration_is_an_invalid_call() -> None:
    device = make_device(8, 8, backend="reference")
    destination = _buffer(device, 28, DEST_FVF)
    with pytest.raises(D3DError, match="no FVF or vertex declaration"):
        device.ProcessVertices(0, 0, 1, destination, None, 0)
    assert D3DDECLUSAGE_POSITION == 0 and D3DDECLTYPE_FLOAT3 == 2
