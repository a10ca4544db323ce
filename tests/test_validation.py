"""Bad input: every rejected call raises D3DError naming the argument (or returns the HRESULT on an
``errors="return"`` device) and changes no device state and no resource.

What real D3D9 does with each input was measured on the oracle (Wine's d3d9) with
tests/golden/validation_probe.c; its HRESULTs are tests/golden/validation_probe.hr, which each test reads
so that its docstring stays true. Wine validates less than Windows' runtime. Where it returns D3D_OK for
a call that has no defined result (reading or writing past a buffer) d3d9emu rejects the call, because it
cannot reproduce undefined memory accesses and the issue asks for a clear error; each such case says so.
Where Windows is not known to reject what Wine accepts (a negative BaseVertexIndex, indices outside
MinVertexIndex .. MinVertexIndex + NumVertices - 1, strides below the FVF's size, viewports 0 wide,
zero-primitive draws), d3d9emu accepts it and draws what the oracle draws, on both backends. Type errors
have no C counterpart (the compiler catches them), and using a released object is a use-after-free in C,
which the probe cannot run.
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
    D3D_SDK_VERSION,
    D3DADAPTER_DEFAULT,
    D3DCLEAR_TARGET,
    D3DCLEAR_ZBUFFER,
    D3DCREATE_SOFTWARE_VERTEXPROCESSING,
    D3DCULL_NONE,
    D3DDEVTYPE_HAL,
    D3DERR_INVALIDCALL,
    D3DERR_OUTOFVIDEOMEMORY,
    D3DFMT_A8R8G8B8,
    D3DFMT_INDEX16,
    D3DFMT_X8R8G8B8,
    D3DFVF_NORMAL,
    D3DFVF_XYZ,
    D3DLIGHT9,
    D3DMATERIAL9,
    D3DPOOL_MANAGED,
    D3DPOOL_SYSTEMMEM,
    D3DPRESENT_PARAMETERS,
    D3DPT_POINTLIST,
    D3DPT_TRIANGLELIST,
    D3DPT_TRIANGLESTRIP,
    D3DRS_CULLMODE,
    D3DRS_LIGHTING,
    D3DVIEWPORT9,
    E_FAIL,
    E_INVALIDARG,
    FALSE,
    D3DError,
    Direct3DCreate9,
)

PROBE = [
    line.split()
    for line in (Path(__file__).parent / "golden" / "validation_probe.hr").read_text().splitlines()
]
ORACLE = {name: int(value, 16) for name, value in PROBE if value != "crash"}
CRASHED = {name for name, value in PROBE if value == "crash"}
XYZ_NORMAL = D3DFVF_XYZ | D3DFVF_NORMAL
TRIANGLELIST, TRIANGLESTRIP = D3DPT_TRIANGLELIST, D3DPT_TRIANGLESTRIP
ADAPTER, HAL, SOFTWARE_VP = D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, D3DCREATE_SOFTWARE_VERTEXPROCESSING
QUAD = np.array(
    [[-1, -1, 0.5, 0, 0, -1], [-1, 1, 0.5, 0, 0, -1], [1, -1, 0.5, 0, 0, -1], [1, 1, 0.5, 0, 0, -1]],
    dtype=np.float32,
)
INDICES = np.array([0, 1, 2, 2, 1, 3], dtype=np.uint16)


def oracle(check: str) -> int:
    """The HRESULT the oracle returned for ``check`` (validation_probe.c)."""
    return ORACLE[check]


class Scene:
    """The probe's setup: a 96-byte XYZ|NORMAL quad buffer and 6 indices, both bound, inside a scene."""

    def __init__(self, errors: str = "raise", backend: str = "reference") -> None:
        self.device = make_device(errors=errors, backend=backend)
        self.vb = self.device.CreateVertexBuffer(96, 0, XYZ_NORMAL, D3DPOOL_MANAGED, None)
        self.vb.Lock(0, 0, 0).view(np.uint8)[:] = QUAD.view(np.uint8).reshape(-1)
        self.vb.Unlock()
        self.ib = self.device.CreateIndexBuffer(12, 0, D3DFMT_INDEX16, D3DPOOL_MANAGED, None)
        self.ib.Lock(0, 0, 0)[:] = INDICES
        self.ib.Unlock()
        self.device.SetFVF(XYZ_NORMAL)
        self.device.SetStreamSource(0, self.vb, 0, 24)
        self.device.SetIndices(self.ib)
        self.device.BeginScene()

    def snapshot(self) -> tuple[Any, ...]:
        """Everything a call could change: the device state, bindings, scene flag, resources, the image."""
        device = self.device
        return (
            device.emu.snapshot(),
            self.vb.data.tobytes(),
            self.vb.lock_count,
            self.ib.data.tobytes(),
            self.ib.lock_count,
            device.GetRenderTarget(0).to_array().tobytes(),
        )


Call = Callable[[Scene], Any]
BACKENDS = ["gl", "reference"]


def drawing_scene(backend: str) -> Scene:
    """The probe's drawing setup (its issue-10 block): lighting off and no culling, so the quad is white."""
    scene = Scene(backend=backend)
    scene.device.SetRenderState(D3DRS_LIGHTING, FALSE)
    scene.device.SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE)
    return scene


def image(scene: Scene) -> np.ndarray:
    return scene.device.GetRenderTarget(0).to_array()


def drawn(scene: Scene, draw: Call) -> np.ndarray:
    """The image ``draw`` leaves on a black target (D3D_OK asserted), the target cleared again after."""
    device = scene.device
    device.Clear(0, None, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xFF000000, 1.0, 0)
    assert draw(scene) == D3D_OK
    result = image(scene)
    device.Clear(0, None, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xFF000000, 1.0, 0)
    return result


def quad_image(scene: Scene) -> np.ndarray:
    """The reference image of the probe: the quad drawn from the buffers with BaseVertexIndex 0."""
    image = drawn(scene, lambda s: s.device.DrawIndexedPrimitive(TRIANGLELIST, 0, 0, 4, 0, 2))
    assert image[:, :, :3].any()
    return image


def assert_rejected(
    call: Call, argument: str, hr: int = D3DERR_INVALIDCALL, setup: Callable[[Scene], Any] | None = None
) -> None:
    """``call`` raises D3DError(hr) naming ``argument``, returns hr on an errors="return" device, and
    changes nothing on either (``setup`` runs first, on both)."""
    raising = Scene()
    if setup is not None:
        setup(raising)
    before = raising.snapshot()
    with pytest.raises(D3DError, match=argument) as error:
        call(raising)
    assert error.value.hr == hr
    assert raising.snapshot() == before
    returning = Scene(errors="return")
    if setup is not None:
        setup(returning)
    before = returning.snapshot()
    assert call(returning) == hr
    assert returning.snapshot() == before


# --- wrong types ----------------------------------------------------------------------------------
WRONG_TYPES: list[tuple[str, Call, str]] = [
    ("SetRenderState float value", lambda s: s.device.SetRenderState(22, 1.5), "Value"),
    ("SetRenderState string state", lambda s: s.device.SetRenderState("22", 1), "State"),
    ("SetTransform string matrix", lambda s: s.device.SetTransform(256, "identity"), "pMatrix"),
    ("SetTransform 3x3 matrix", lambda s: s.device.SetTransform(256, np.eye(3)), "pMatrix"),
    ("SetMaterial None", lambda s: s.device.SetMaterial(None), "pMaterial"),
    ("SetLight a dict", lambda s: s.device.SetLight(0, {"Type": 3}), "pLight"),
    ("SetViewport a tuple", lambda s: s.device.SetViewport((0, 0, 8, 8, 0.0, 1.0)), "pViewport"),
    ("LightEnable float", lambda s: s.device.LightEnable(0, 0.5), "Enable"),
    ("SetFVF float", lambda s: s.device.SetFVF(18.0), "FVF"),
    ("SetStreamSource string buffer", lambda s: s.device.SetStreamSource(0, "vb", 0, 24), "pStreamData"),
    ("SetIndices an int", lambda s: s.device.SetIndices(7), "pIndexData"),
    (
        "CreateVertexBuffer float length",
        lambda s: s.device.CreateVertexBuffer(96.0, 0, 0x12, 1, None),
        "Length",
    ),
    ("DrawPrimitive float count", lambda s: s.device.DrawPrimitive(TRIANGLELIST, 0, 1.0), "PrimitiveCount"),
    (
        "DrawIndexedPrimitive string base",
        lambda s: s.device.DrawIndexedPrimitive(TRIANGLELIST, "0", 0, 4, 0, 2),
        "BaseVertexIndex",
    ),
    (
        "DrawPrimitiveUP an int as data",
        lambda s: s.device.DrawPrimitiveUP(TRIANGLESTRIP, 2, 7, 24),
        "pVertexStreamZeroData",
    ),
    (
        "DrawPrimitiveUP None as data",
        lambda s: s.device.DrawPrimitiveUP(TRIANGLESTRIP, 2, None, 24),
        "pVertexStreamZeroData",
    ),
    (
        "DrawIndexedPrimitiveUP None as indices",
        lambda s: s.device.DrawIndexedPrimitiveUP(TRIANGLELIST, 0, 4, 2, None, D3DFMT_INDEX16, QUAD, 24),
        "pIndexData",
    ),
    ("Clear string Z", lambda s: s.device.Clear(0, None, 2, 0, "1", 0), "Z"),
    ("Lock string offset", lambda s: s.vb.Lock("0", 0, 0), "OffsetToLock"),
    ("Lock float size", lambda s: s.ib.Lock(0, 4.0, 0), "SizeToLock"),
]


@pytest.mark.parametrize(
    ("call", "argument"), [(c, a) for _, c, a in WRONG_TYPES], ids=[name for name, _, _ in WRONG_TYPES]
)
def test_wrong_argument_types_are_rejected_naming_the_argument(call: Call, argument: str) -> None:
    """A value of the wrong type is D3DERR_INVALIDCALL. C has no such call (the compiler rejects it);
    for the NULL pointers the oracle has one: Wine dereferences NULL vertex data, NULL indices and a NULL
    material and crashes, Windows' runtime returns D3DERR_INVALIDCALL, which d3d9emu follows."""
    assert {"dpup_null_data", "dipup_null_indices", "material_null"} <= CRASHED
    assert_rejected(call, argument)


# --- enums out of range ---------------------------------------------------------------------------
def test_undefined_transform_state_is_rejected() -> None:
    """SetTransform(4): Windows returns D3DERR_INVALIDCALL (Wine crashes, the oracle README); followed."""
    assert_rejected(lambda s: s.device.SetTransform(4, np.eye(4)), "State 4")


def test_undefined_pool_is_rejected() -> None:
    """CreateVertexBuffer/CreateIndexBuffer with D3DPOOL 7: Wine returns D3D_OK (vb_pool_7, ib_pool_7).
    No D3D9 pool has that number, so no program can mean one; d3d9emu rejects it. D3DPOOL_SCRATCH, which
    vertex buffers cannot use, is rejected by both (vb_pool_scratch)."""
    assert oracle("vb_pool_7") == D3D_OK and oracle("ib_pool_7") == D3D_OK
    assert oracle("vb_pool_scratch") == D3DERR_INVALIDCALL
    assert_rejected(lambda s: s.device.CreateVertexBuffer(96, 0, XYZ_NORMAL, 7, None), "Pool 7")
    assert_rejected(lambda s: s.device.CreateVertexBuffer(96, 0, XYZ_NORMAL, 3, None), "Pool 3")
    assert_rejected(lambda s: s.device.CreateIndexBuffer(12, 0, D3DFMT_INDEX16, 7, None), "Pool 7")


def test_index_format_other_than_index16_or_index32_is_rejected() -> None:
    """D3DFMT_A8R8G8B8 as an index format: Wine returns D3D_OK for CreateIndexBuffer and
    DrawIndexedPrimitiveUP (ib_format_a8r8g8b8, dipup_format_a8r8g8b8); the D3D9 reference pages allow only
    D3DFMT_INDEX16 and D3DFMT_INDEX32 and an index of another format cannot be read: rejected."""
    assert oracle("ib_format_a8r8g8b8") == D3D_OK and oracle("dipup_format_a8r8g8b8") == D3D_OK
    assert_rejected(lambda s: s.device.CreateIndexBuffer(12, 0, D3DFMT_A8R8G8B8, 1, None), "Format 21")
    assert_rejected(
        lambda s: s.device.DrawIndexedPrimitiveUP(TRIANGLELIST, 0, 4, 2, INDICES, D3DFMT_A8R8G8B8, QUAD, 24),
        "IndexDataFormat 21",
    )


def test_stream_number_16_is_rejected() -> None:
    """SetStreamSource(16, ...): D3DERR_INVALIDCALL on the oracle (ss_stream_16); followed."""
    assert oracle("ss_stream_16") == D3DERR_INVALIDCALL
    assert_rejected(lambda s: s.device.SetStreamSource(16, s.vb, 0, 24), "StreamNumber 16")


def test_render_state_values_out_of_range_are_accepted_and_draw() -> None:
    """CULLMODE 7, FILLMODE 0, ZFUNC 9, SRCBLEND 99: the oracle accepts, stores and draws with them
    (rs_cullmode_7 .. dpup_after_bad_states); so does d3d9emu, on both backends alike."""
    for check in (
        "rs_cullmode_7",
        "rs_fillmode_0",
        "rs_zfunc_9",
        "rs_srcblend_99",
        "dpup_after_bad_states",
        "rs_cullmode_7_reads_back",
    ):
        assert oracle(check) == D3D_OK, check
    images = []
    for backend in ("gl", "reference"):
        device = make_device(backend=backend)
        for state, value in ((22, 7), (8, 0), (23, 9), (19, 99), (27, 1), (137, 0)):
            assert device.SetRenderState(state, value) == D3D_OK
        assert device.GetRenderState(22) == 7
        device.SetFVF(XYZ_NORMAL)
        device.BeginScene()
        assert device.DrawPrimitiveUP(TRIANGLESTRIP, 2, QUAD, 24) == D3D_OK
        device.EndScene()
        images.append(device.GetRenderTarget(0).to_array())
        device.Release()
    assert np.abs(images[0].astype(int) - images[1]).max() <= 1


def test_draw_without_fvf_is_rejected() -> None:
    """DrawPrimitive on a device that never had an FVF, SetFVF(0) included: D3DERR_INVALIDCALL on the oracle
    (dp_fvf_0); followed. After an FVF was set, SetFVF(0) keeps it (set_fvf_0,
    get_fvf_after_set_fvf_0_is_the_previous, fvf_0_draws_render_the_previous_fvf)."""
    assert oracle("dp_fvf_0") == D3DERR_INVALIDCALL
    assert oracle("set_fvf_0") == D3D_OK and oracle("get_fvf_after_set_fvf_0_is_the_previous") == D3D_OK
    for errors in ("raise", "return"):
        device = make_device(errors=errors, backend="reference")
        assert device.SetFVF(0) == D3D_OK
        device.BeginScene()
        before = device.emu.snapshot()
        if errors == "return":
            assert device.DrawPrimitive(TRIANGLELIST, 0, 1) == D3DERR_INVALIDCALL
        else:
            with pytest.raises(D3DError, match="no FVF") as error:
                device.DrawPrimitive(TRIANGLELIST, 0, 1)
            assert error.value.hr == D3DERR_INVALIDCALL
        assert device.emu.snapshot() == before
        device.Release()
    scene = Scene()
    assert scene.device.SetFVF(0) == D3D_OK
    assert scene.device.GetFVF() == XYZ_NORMAL


# --- PrimitiveCount against the data --------------------------------------------------------------
def test_draw_primitive_beyond_the_vertex_buffer_is_rejected() -> None:
    """DrawPrimitive reading vertices past the bound buffer's end: Wine returns D3D_OK and reads past it
    (dp_count_beyond_vb, dp_start_beyond_vb, dp_start_far_beyond_vb); what it draws is undefined and
    there is no memory there in d3d9emu: rejected."""
    for check in ("dp_count_beyond_vb", "dp_start_beyond_vb", "dp_start_far_beyond_vb"):
        assert oracle(check) == D3D_OK, check
    assert_rejected(lambda s: s.device.DrawPrimitive(TRIANGLELIST, 0, 2), "beyond the vertex buffer")
    assert_rejected(lambda s: s.device.DrawPrimitive(TRIANGLELIST, 2, 1), "beyond the vertex buffer")
    assert_rejected(lambda s: s.device.DrawPrimitive(TRIANGLELIST, 1000000, 1), "beyond the vertex buffer")


def test_draw_indexed_primitive_beyond_the_index_buffer_is_rejected() -> None:
    """DrawIndexedPrimitive reading indices past the index buffer: Wine returns D3D_OK
    (dip_count_beyond_ib, dip_start_index_beyond_ib); undefined, rejected."""
    assert oracle("dip_count_beyond_ib") == D3D_OK and oracle("dip_start_index_beyond_ib") == D3D_OK
    assert_rejected(lambda s: s.device.DrawIndexedPrimitive(TRIANGLELIST, 0, 0, 4, 0, 3), "startIndex")
    assert_rejected(lambda s: s.device.DrawIndexedPrimitive(TRIANGLELIST, 0, 0, 4, 4, 1), "startIndex")


def test_draw_indexed_primitive_vertices_beyond_the_vertex_buffer_are_rejected() -> None:
    """BaseVertexIndex + index past the vertex buffer's end or before its start: Wine returns D3D_OK and
    reads memory that is not the buffer (dip_base_beyond_vb, dip_base_negative: base -1 + index 0);
    undefined, rejected. NumVertices past the end reads nothing the indices do not name
    (dip_numvertices_beyond_vb): accepted, test_indices_outside_the_declared_range_are_drawn."""
    for check in ("dip_numvertices_beyond_vb", "dip_base_beyond_vb", "dip_base_negative"):
        assert oracle(check) == D3D_OK, check
    assert_rejected(lambda s: s.device.DrawIndexedPrimitive(TRIANGLELIST, 10, 0, 4, 0, 2), "vertex buffer")
    assert_rejected(lambda s: s.device.DrawIndexedPrimitive(TRIANGLELIST, -1, 1, 3, 0, 2), "BaseVertexIndex")


def test_up_draws_with_too_little_data_are_rejected() -> None:
    """DrawPrimitiveUP / DrawIndexedPrimitiveUP whose count needs more vertices or indices than given:
    D3D9 takes a bare pointer and cannot know the size, so it reads past the caller's array; d3d9emu
    knows the Python object's size and rejects the call."""
    assert_rejected(lambda s: s.device.DrawPrimitiveUP(TRIANGLESTRIP, 3, QUAD, 24), "pVertexStreamZeroData")
    assert_rejected(
        lambda s: s.device.DrawPrimitiveUP(TRIANGLELIST, 1, QUAD[:2], 24), "pVertexStreamZeroData"
    )
    assert_rejected(
        lambda s: s.device.DrawIndexedPrimitiveUP(TRIANGLELIST, 0, 4, 3, INDICES, D3DFMT_INDEX16, QUAD, 24),
        "pIndexData",
    )
    assert_rejected(
        lambda s: s.device.DrawIndexedPrimitiveUP(TRIANGLELIST, 0, 5, 2, INDICES, D3DFMT_INDEX16, QUAD, 24),
        "pVertexStreamZeroData",
    )


def test_primitive_count_0_draws_nothing() -> None:
    """PrimitiveCount 0: D3D_OK on the oracle (dp_count_0, dpup_count_0); followed."""
    assert oracle("dp_count_0") == D3D_OK and oracle("dpup_count_0") == D3D_OK
    scene = Scene()
    before = scene.snapshot()
    assert scene.device.DrawPrimitive(TRIANGLELIST, 0, 0) == D3D_OK
    assert scene.snapshot() == before


# --- zero primitives ------------------------------------------------------------------------------
ZERO_PRIMITIVE_DRAWS: list[tuple[str, Call]] = [
    ("dp_count_0", lambda s: s.device.DrawPrimitive(TRIANGLELIST, 0, 0)),
    ("dp_count_0_start_beyond_vb", lambda s: s.device.DrawPrimitive(TRIANGLELIST, 1000, 0)),
    ("dip_count_0", lambda s: s.device.DrawIndexedPrimitive(TRIANGLELIST, 0, 0, 4, 0, 0)),
    ("dip_count_0_numvertices_0", lambda s: s.device.DrawIndexedPrimitive(TRIANGLELIST, 0, 0, 0, 0, 0)),
    ("dip_count_0_start_beyond_ib", lambda s: s.device.DrawIndexedPrimitive(TRIANGLELIST, 0, 0, 4, 100, 0)),
    ("dip_count_0_base_beyond_vb", lambda s: s.device.DrawIndexedPrimitive(TRIANGLELIST, 1000, 0, 4, 0, 0)),
    ("dpup_count_0", lambda s: s.device.DrawPrimitiveUP(TRIANGLESTRIP, 0, QUAD, 24)),
    ("dpup_count_0_null_data", lambda s: s.device.DrawPrimitiveUP(TRIANGLELIST, 0, None, 24)),
    ("dpup_count_0_null_data", lambda s: s.device.DrawPrimitiveUP(TRIANGLELIST, 0, b"", 12)),
    (
        "dipup_count_0",
        lambda s: s.device.DrawIndexedPrimitiveUP(TRIANGLELIST, 0, 4, 0, INDICES, D3DFMT_INDEX16, QUAD, 24),
    ),
    (
        "dipup_count_0_numvertices_0",
        lambda s: s.device.DrawIndexedPrimitiveUP(TRIANGLELIST, 0, 0, 0, INDICES, D3DFMT_INDEX16, QUAD, 24),
    ),
    (
        "dipup_count_0_format_a8r8g8b8",
        lambda s: s.device.DrawIndexedPrimitiveUP(TRIANGLELIST, 0, 4, 0, INDICES, D3DFMT_A8R8G8B8, QUAD, 24),
    ),
    (
        "dipup_count_0_null_data",
        lambda s: s.device.DrawIndexedPrimitiveUP(TRIANGLELIST, 0, 0, 0, None, D3DFMT_INDEX16, None, 24),
    ),
]


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize(
    ("check", "draw"), ZERO_PRIMITIVE_DRAWS, ids=[f"{c}-{i}" for i, (c, _) in enumerate(ZERO_PRIMITIVE_DRAWS)]
)
def test_zero_primitive_draws_succeed_and_change_nothing(check: str, draw: Call, backend: str) -> None:
    """Every Draw* of 0 primitives returns D3D_OK on the oracle whatever the data, the ranges and the index
    format (the checks named), reads no data and leaves stream 0 and the index buffer bound
    (count_0_up_draws_keep_stream_0, count_0_up_draws_keep_indices, count_0_draws_render_nothing); so
    does d3d9emu: "0 vertices of stride 12 need 12 bytes" no more (issue 10, item 9)."""
    assert oracle(check) == D3D_OK
    kept = ("count_0_up_draws_keep_stream_0", "count_0_up_draws_keep_indices", "count_0_draws_render_nothing")
    assert all(oracle(check) == D3D_OK for check in kept)
    scene = Scene(backend=backend)
    before = scene.snapshot()
    assert draw(scene) == D3D_OK
    assert scene.snapshot() == before
    assert scene.device.GetStreamSource(0)[0] is scene.vb and scene.device.GetIndices() is scene.ib


def test_zero_primitive_draws_keep_the_checks_d3d9_makes_first() -> None:
    """What the oracle rejects even for 0 primitives: a stride of 0 for the *UP draws (dpup_count_0_stride_0,
    dipup_count_0_stride_0; documented: "This value may not be 0"), DrawIndexedPrimitive without an index
    buffer (dip_count_0_no_indices) and DrawPrimitive on a device that never had an FVF
    (fresh_device_dp_count_0_without_fvf); DrawPrimitiveUP of none needs no FVF
    (fresh_device_dpup_count_0_without_fvf), DrawPrimitive of none no stream (dp_count_0_no_stream)."""
    for check in ("dpup_count_0_stride_0", "dipup_count_0_stride_0", "dip_count_0_no_indices"):
        assert oracle(check) == D3DERR_INVALIDCALL, check
    assert oracle("fresh_device_dp_count_0_without_fvf") == D3DERR_INVALIDCALL
    assert oracle("fresh_device_dpup_count_0_without_fvf") == D3D_OK
    assert oracle("dp_count_0_no_stream") == D3D_OK
    assert_rejected(lambda s: s.device.DrawPrimitiveUP(TRIANGLELIST, 0, QUAD, 0), "VertexStreamZeroStride 0")
    assert_rejected(
        lambda s: s.device.DrawIndexedPrimitiveUP(TRIANGLELIST, 0, 4, 0, INDICES, D3DFMT_INDEX16, QUAD, 0),
        "VertexStreamZeroStride 0",
    )
    assert_rejected(
        lambda s: s.device.DrawIndexedPrimitive(TRIANGLELIST, 0, 0, 4, 0, 0),
        "SetIndices",
        setup=lambda s: s.device.SetIndices(None),
    )
    assert oracle("dp_count_0_fvf_0") == D3D_OK  # after SetFVF(0), which keeps the FVF
    fresh = make_device(backend="reference")
    fresh.BeginScene()
    with pytest.raises(D3DError, match="no FVF"):  # fresh_device_dp_count_0_without_fvf
        fresh.DrawPrimitive(TRIANGLELIST, 0, 0)
    fresh.Release()
    scene = Scene()
    scene.device.SetFVF(0)
    scene.device.SetStreamSource(0, None, 0, 0)
    before = scene.snapshot()
    assert scene.device.DrawPrimitiveUP(TRIANGLELIST, 0, QUAD, 24) == D3D_OK
    assert scene.snapshot() == before
    scene.device.SetFVF(XYZ_NORMAL)
    assert scene.device.DrawPrimitive(TRIANGLELIST, 0, 0) == D3D_OK


# --- strides --------------------------------------------------------------------------------------
def test_up_stride_0_is_rejected() -> None:
    """VertexStreamZeroStride 0: D3DERR_INVALIDCALL on the oracle (dpup_stride_0, dipup_stride_0);
    followed."""
    assert oracle("dpup_stride_0") == D3DERR_INVALIDCALL and oracle("dipup_stride_0") == D3DERR_INVALIDCALL
    assert_rejected(lambda s: s.device.DrawPrimitiveUP(TRIANGLESTRIP, 2, QUAD, 0), "VertexStreamZeroStride 0")
    assert_rejected(
        lambda s: s.device.DrawIndexedPrimitiveUP(TRIANGLELIST, 0, 4, 2, INDICES, D3DFMT_INDEX16, QUAD, 0),
        "VertexStreamZeroStride 0",
    )


def overlapped(words: np.ndarray, stride: int, count: int, size: int) -> np.ndarray:
    """The ``count`` vertices of ``size`` bytes that lie every ``stride`` bytes of ``words``, side by side."""
    raw = words.view(np.uint8).reshape(-1)
    return np.concatenate([raw[i * stride : i * stride + size] for i in range(count)])


@pytest.mark.parametrize("backend", BACKENDS)
def test_stride_smaller_than_the_fvf_reads_overlapping_vertices(backend: str) -> None:
    """A stride of 12 for a 24-byte FVF: D3D_OK on the oracle, which draws the overlapping vertices
    (dpup_stride_below_fvf, dp_stride_below_fvf, dpup_stride_12_renders_as_repacked, dp_stride_12_renders;
    the golden scene draws_d3d9_accepts shows the pixels); Windows is not known to reject it. d3d9emu draws
    vertex i from bytes 12 i .. 12 i + 23, as the same vertices laid out whole do."""
    for check in ("dpup_stride_below_fvf", "dp_stride_below_fvf", "dpup_stride_12_renders_as_repacked"):
        assert oracle(check) == D3D_OK, check
    assert oracle("dp_stride_12_renders") == D3D_OK
    scene = drawing_scene(backend)
    whole = overlapped(QUAD, 12, 3, 24)
    expected = drawn(scene, lambda s: s.device.DrawPrimitiveUP(TRIANGLESTRIP, 1, whole, 24))
    assert expected[:, :, :3].any()
    overlapping = drawn(scene, lambda s: s.device.DrawPrimitiveUP(TRIANGLESTRIP, 1, QUAD, 12))
    assert np.array_equal(overlapping, expected)
    scene.device.SetStreamSource(0, scene.vb, 0, 12)
    assert np.array_equal(drawn(scene, lambda s: s.device.DrawPrimitive(TRIANGLESTRIP, 0, 1)), expected)
    assert_rejected(
        lambda s: s.device.DrawPrimitiveUP(TRIANGLESTRIP, 1, QUAD.reshape(-1)[:11], 12),
        "pVertexStreamZeroData",
    )


@pytest.mark.parametrize("backend", BACKENDS)
def test_stream_stride_0_is_accepted_and_every_vertex_reads_vertex_0(backend: str) -> None:
    """SetStreamSource with stride 0 or an offset past the buffer: D3D_OK on the oracle (ss_stride_0,
    ss_offset_beyond_vb); followed. Drawing from stride 0: D3D_OK (dp_stride_0), every vertex is vertex 0,
    so triangles draw nothing (dp_stride_0_triangles_render_nothing) and points one pixel; followed. The
    *UP draws' stride 0 stays rejected (test_up_stride_0_is_rejected)."""
    assert oracle("ss_stride_0") == D3D_OK and oracle("ss_offset_beyond_vb") == D3D_OK
    assert oracle("dp_stride_0") == D3D_OK and oracle("dp_stride_0_triangles_render_nothing") == D3D_OK
    scene = drawing_scene(backend)
    assert scene.device.SetStreamSource(0, scene.vb, 200, 24) == D3D_OK
    assert scene.device.SetStreamSource(0, scene.vb, 0, 0) == D3D_OK
    assert not drawn(scene, lambda s: s.device.DrawPrimitive(TRIANGLESTRIP, 0, 2))[:, :, :3].any()
    centre = scene.device.CreateVertexBuffer(24, 0, XYZ_NORMAL, D3DPOOL_MANAGED, None)
    centre.Lock(0, 0, 0).view(np.float32)[:] = [0, 0, 0.5, 0, 0, -1]
    centre.Unlock()
    scene.device.SetStreamSource(0, centre, 0, 0)
    points = drawn(scene, lambda s: s.device.DrawPrimitive(D3DPT_POINTLIST, 0, 3))
    scene.device.SetStreamSource(0, centre, 0, 24)
    assert np.array_equal(points, drawn(scene, lambda s: s.device.DrawPrimitive(D3DPT_POINTLIST, 0, 1)))
    assert np.count_nonzero(points[:, :, 0]) == 1


def test_draw_without_a_stream_or_indices_is_rejected() -> None:
    """DrawIndexedPrimitive without SetIndices: D3DERR_INVALIDCALL on the oracle (dip_no_indices); followed.
    DrawPrimitive with stream 0 unset: Wine returns D3D_OK (dp_no_stream) and draws nothing; d3d9emu
    rejects it naming SetStreamSource, since the program certainly forgot a call."""
    assert oracle("dip_no_indices") == D3DERR_INVALIDCALL and oracle("dp_no_stream") == D3D_OK

    assert_rejected(
        lambda s: s.device.DrawIndexedPrimitive(TRIANGLELIST, 0, 0, 4, 0, 2),
        "SetIndices",
        setup=lambda s: s.device.SetIndices(None),
    )
    assert_rejected(
        lambda s: s.device.DrawPrimitive(TRIANGLELIST, 0, 1),
        "SetStreamSource",
        setup=lambda s: s.device.SetStreamSource(0, None, 0, 0),
    )


# --- indices and BaseVertexIndex ------------------------------------------------------------------
@pytest.mark.parametrize("backend", BACKENDS)
def test_negative_base_vertex_index_is_drawn(backend: str) -> None:
    """BaseVertexIndex -1 with indices 1..4, so base + index >= 0: D3D_OK on the oracle, which draws the
    quad of base 0 and indices 0..3 (dip_base_negative_in_range, dip_base_negative_renders_as_base_0,
    dip_base_negative_min_0, dip_base_negative_min_0_renders); followed (issue 10, item 5)."""
    for check in (
        "dip_base_negative_in_range",
        "dip_base_negative_renders_as_base_0",
        "dip_base_negative_min_0",
        "dip_base_negative_min_0_renders",
    ):
        assert oracle(check) == D3D_OK, check
    scene = drawing_scene(backend)
    expected = quad_image(scene)
    scene.ib.Lock(0, 0, 0)[:] = INDICES + 1
    scene.ib.Unlock()
    for min_index, num_vertices in ((1, 4), (0, 5)):

        def draw(s: Scene, m: int = min_index, n: int = num_vertices) -> Any:
            return s.device.DrawIndexedPrimitive(TRIANGLELIST, -1, m, n, 0, 2)

        assert np.array_equal(drawn(scene, draw), expected)
    assert_rejected(
        lambda s: s.device.DrawIndexedPrimitive(TRIANGLELIST, -2, 0, 4, 0, 2), "BaseVertexIndex -2"
    )


@pytest.mark.parametrize("backend", BACKENDS)
def test_indices_outside_the_declared_range_are_drawn(backend: str) -> None:
    """Indices outside MinVertexIndex .. MinVertexIndex + NumVertices - 1: D3D_OK on the oracle for
    DrawIndexedPrimitive and DrawIndexedPrimitiveUP (dip_index_beyond_numvertices, dip_numvertices_0,
    dip_numvertices_beyond_vb, dipup_index_beyond_numvertices, dipup_index_beyond_numvertices_in_data,
    dipup_numvertices_0), and the vertices the indices name are drawn from the buffer
    (dip_numvertices_0_renders, dip_min_index_2_renders). Windows is not known to reject them: followed.
    DrawIndexedPrimitiveUP copies only the declared range first, so there the oracle draws stale memory
    (dipup_index_beyond_numvertices_renders fails); d3d9emu draws the vertices named, which the data must
    hold."""
    for check in (
        "dip_index_beyond_numvertices",
        "dip_numvertices_0",
        "dip_numvertices_beyond_vb",
        "dipup_index_beyond_numvertices",
        "dipup_index_beyond_numvertices_in_data",
        "dipup_numvertices_0",
        "dip_numvertices_0_renders",
        "dip_min_index_2_renders",
        "dipup_numvertices_8_renders",
    ):
        assert oracle(check) == D3D_OK, check
    assert oracle("dipup_index_beyond_numvertices_renders") == E_FAIL
    scene = drawing_scene(backend)
    expected = quad_image(scene)
    for min_index, num_vertices in ((0, 3), (0, 0), (1, 3), (2, 2), (0, 40)):

        def draw(s: Scene, m: int = min_index, n: int = num_vertices) -> Any:
            return s.device.DrawIndexedPrimitive(TRIANGLELIST, 0, m, n, 0, 2)

        assert np.array_equal(drawn(scene, draw), expected), (min_index, num_vertices)
    high = INDICES + 4
    quad8 = np.concatenate([QUAD, QUAD])
    for min_index, num_vertices in ((0, 4), (4, 4), (0, 8), (0, 0)):

        def draw_up(s: Scene, m: int = min_index, n: int = num_vertices) -> Any:
            return s.device.DrawIndexedPrimitiveUP(TRIANGLELIST, m, n, 2, high, D3DFMT_INDEX16, quad8, 24)

        assert np.array_equal(drawn(scene, draw_up), expected), (min_index, num_vertices)
    assert_rejected(
        lambda s: s.device.DrawIndexedPrimitiveUP(TRIANGLELIST, 0, 4, 2, high, D3DFMT_INDEX16, QUAD, 24),
        "pVertexStreamZeroData holds 96 bytes; 8 vertices",
    )


# --- Lock ranges ----------------------------------------------------------------------------------
def test_lock_ranges_outside_the_buffer_are_rejected() -> None:
    """Lock past the end of a 96-byte vertex buffer or a 12-byte index buffer: Wine returns D3D_OK and a
    pointer past the end, even for an offset that wraps (vb_lock_offset_beyond_end, vb_lock_range_beyond_end,
    vb_lock_size_beyond_end, vb_lock_offset_wraps, ib_lock_*). Writing there corrupts memory; d3d9emu has
    no memory to hand out and rejects the call, naming OffsetToLock and SizeToLock."""
    for check in (
        "vb_lock_offset_beyond_end",
        "vb_lock_range_beyond_end",
        "vb_lock_size_beyond_end",
        "vb_lock_offset_wraps",
        "ib_lock_offset_beyond_end",
        "ib_lock_range_beyond_end",
    ):
        assert oracle(check) == D3D_OK, check
    assert_rejected(lambda s: s.vb.Lock(97, 0, 0), "OffsetToLock 97")
    assert_rejected(lambda s: s.vb.Lock(80, 32, 0), "OffsetToLock 80 \\+ SizeToLock 32")
    assert_rejected(lambda s: s.vb.Lock(0, 97, 0), "SizeToLock 97")
    assert_rejected(lambda s: s.vb.Lock(0xFFFFFFF0, 32, 0), "OffsetToLock 4294967280")
    assert_rejected(lambda s: s.vb.Lock(-16, 0, 0), "OffsetToLock 4294967280")
    assert_rejected(lambda s: s.ib.Lock(13, 0, 0), "OffsetToLock 13")
    assert_rejected(lambda s: s.ib.Lock(8, 8, 0), "SizeToLock 8")


def test_lock_at_the_end_and_unbalanced_unlock_are_accepted() -> None:
    """Lock(96, 0) of a 96-byte buffer, Unlock without Lock and nested Locks: D3D_OK on the oracle
    (vb_lock_offset_at_end, vb_unlock_not_locked, vb_lock_twice_*, vb_unlock_twice_*); followed (the lock
    at the end is an empty view)."""
    for check in (
        "vb_lock_offset_at_end",
        "vb_unlock_not_locked",
        "vb_lock_twice_first",
        "vb_lock_twice_second",
        "vb_unlock_twice_first",
        "vb_unlock_twice_second",
    ):
        assert oracle(check) == D3D_OK, check
    scene = Scene()
    assert scene.vb.Lock(96, 0, 0).size == 0
    assert scene.vb.Unlock() == D3D_OK
    assert scene.vb.Unlock() == D3D_OK
    scene.vb.Lock(0, 0, 0)
    scene.vb.Lock(0, 0, 0)
    assert scene.vb.Unlock() == D3D_OK and scene.vb.Unlock() == D3D_OK


# --- buffer sizes ---------------------------------------------------------------------------------
def test_buffer_length_0_is_e_invalidarg() -> None:
    """Length 0: E_INVALIDARG on the oracle for vertex and index buffers (vb_length_0, ib_length_0);
    followed."""
    assert oracle("vb_length_0") == E_INVALIDARG and oracle("ib_length_0") == E_INVALIDARG
    assert_rejected(
        lambda s: s.device.CreateVertexBuffer(0, 0, XYZ_NORMAL, 1, None), "Length is 0", E_INVALIDARG
    )
    assert_rejected(
        lambda s: s.device.CreateIndexBuffer(0, 0, D3DFMT_INDEX16, 1, None), "Length is 0", E_INVALIDARG
    )


def test_buffer_too_large_for_memory_is_out_of_video_memory() -> None:
    """Length 0xFFFFFFF0: D3DERR_OUTOFVIDEOMEMORY on the oracle (vb_length_huge); followed, before any
    memory is taken."""
    assert oracle("vb_length_huge") == D3DERR_OUTOFVIDEOMEMORY
    assert_rejected(
        lambda s: s.device.CreateVertexBuffer(0xFFFFFFF0, 0, 0, D3DPOOL_SYSTEMMEM, None),
        "Length 4294967280",
        D3DERR_OUTOFVIDEOMEMORY,
    )


def test_vertex_buffer_shorter_than_one_vertex_is_rejected() -> None:
    """Length 10 for a 24-byte FVF: Wine returns D3D_OK (vb_length_below_fvf); the CreateVertexBuffer
    reference page requires room for at least one vertex of an FVF buffer: rejected. Without an FVF any
    length is fine (vb_length_no_fvf_10)."""
    assert oracle("vb_length_below_fvf") == D3D_OK and oracle("vb_length_no_fvf_10") == D3D_OK
    assert_rejected(lambda s: s.device.CreateVertexBuffer(10, 0, XYZ_NORMAL, 1, None), "Length 10")
    assert Scene().device.CreateVertexBuffer(10, 0, 0, 1, None).GetDesc().Size == 10


# --- scenes ---------------------------------------------------------------------------------------
@pytest.mark.parametrize(
    "draw", ["DrawPrimitive", "DrawIndexedPrimitive", "DrawPrimitiveUP", "DrawIndexedPrimitiveUP"]
)
def test_drawing_outside_begin_scene_end_scene_is_rejected(draw: str) -> None:
    """Draws outside BeginScene/EndScene: Wine returns D3D_OK (dp_outside_scene, dip_outside_scene,
    dpup_outside_scene, dipup_outside_scene). The issue counts them as bad input (a frame drawn outside a
    scene is a missing BeginScene): rejected, naming BeginScene. Clear outside a scene is valid
    (clear_outside_scene) and accepted."""
    for check in (
        "dp_outside_scene",
        "dip_outside_scene",
        "dpup_outside_scene",
        "dipup_outside_scene",
        "clear_outside_scene",
    ):
        assert oracle(check) == D3D_OK, check
    calls: dict[str, Call] = {
        "DrawPrimitive": lambda s: s.device.DrawPrimitive(TRIANGLELIST, 0, 1),
        "DrawIndexedPrimitive": lambda s: s.device.DrawIndexedPrimitive(TRIANGLELIST, 0, 0, 4, 0, 2),
        "DrawPrimitiveUP": lambda s: s.device.DrawPrimitiveUP(TRIANGLESTRIP, 2, QUAD, 24),
        "DrawIndexedPrimitiveUP": lambda s: s.device.DrawIndexedPrimitiveUP(
            TRIANGLELIST, 0, 4, 2, INDICES, D3DFMT_INDEX16, QUAD, 24
        ),
    }

    assert_rejected(calls[draw], "BeginScene", setup=lambda s: s.device.EndScene())
    scene = Scene()
    scene.device.EndScene()
    assert scene.device.Clear(0, None, 1, 0xFF000000, 1.0, 0) == D3D_OK


def test_begin_scene_twice_and_end_scene_without_begin_are_rejected() -> None:
    """BeginScene in a scene and EndScene outside one: D3DERR_INVALIDCALL on the oracle (begin_scene_twice,
    end_scene_twice); followed."""
    assert (
        oracle("begin_scene_twice") == D3DERR_INVALIDCALL and oracle("end_scene_twice") == D3DERR_INVALIDCALL
    )
    assert_rejected(lambda s: s.device.BeginScene(), "BeginScene was already called")

    assert_rejected(
        lambda s: s.device.EndScene(), "EndScene without BeginScene", setup=lambda s: s.device.EndScene()
    )


# --- released objects -----------------------------------------------------------------------------
RELEASED: list[tuple[str, Call]] = [
    ("Lock", lambda s: s.vb.Lock(0, 0, 0)),
    ("Unlock", lambda s: s.ib.Unlock()),
    ("SetStreamSource", lambda s: s.device.SetStreamSource(0, s.vb, 0, 24)),
    ("SetIndices", lambda s: s.device.SetIndices(s.ib)),
]


@pytest.mark.parametrize("call", [c for _, c in RELEASED], ids=[n for n, _ in RELEASED])
def test_using_a_released_buffer_is_rejected(call: Call) -> None:
    """A buffer whose last reference was released: in C a use-after-free (the probe cannot run it);
    d3d9emu raises D3DERR_INVALIDCALL naming the release. The device's own references (a bound stream
    or index buffer) are dropped first: while bound, a buffer stays alive, as in D3D9
    (test_a_buffer_released_while_bound_stays_usable)."""

    def release(s: Scene) -> None:
        s.device.SetStreamSource(0, None, 0, 0)
        s.device.SetIndices(None)
        s.vb.Release()
        s.ib.Release()

    assert_rejected(call, "released", setup=release)


def test_using_a_released_device_is_rejected() -> None:
    """Every call on a released device: D3DERR_INVALIDCALL (C: a use-after-free)."""
    calls: list[Callable[[Any], Any]] = [
        lambda d: d.SetRenderState(22, 1),
        lambda d: d.SetMaterial(D3DMATERIAL9()),
        lambda d: d.SetLight(0, D3DLIGHT9(Type=3)),
        lambda d: d.BeginScene(),
        lambda d: d.Clear(0, None, 1, 0, 1.0, 0),
        lambda d: d.DrawPrimitiveUP(4, 1, QUAD, 24),
        lambda d: d.CreateVertexBuffer(96, 0, 0, 1, None),
        lambda d: d.GetRenderState(22),
    ]
    raising, returning = make_device(), make_device(errors="return")
    raising.Release()
    returning.Release()
    for call in calls:
        with pytest.raises(D3DError, match="released") as error:
            call(raising)
        assert error.value.hr == D3DERR_INVALIDCALL
        assert call(returning) == D3DERR_INVALIDCALL


# --- render-target sizes --------------------------------------------------------------------------
def _create(width: int, height: int, window: Any = None) -> Any:
    """CreateDevice on a raising device (an errors="return" CreateDevice returns the HRESULT instead)."""
    pp = D3DPRESENT_PARAMETERS(
        Windowed=1,
        SwapEffect=1,
        BackBufferWidth=width,
        BackBufferHeight=height,
        BackBufferFormat=D3DFMT_X8R8G8B8,
    )
    return Direct3DCreate9(D3D_SDK_VERSION).CreateDevice(ADAPTER, HAL, window, SOFTWARE_VP, pp)


def test_back_buffer_of_size_0_without_a_window_is_rejected() -> None:
    """BackBufferWidth/Height 0 take the window's client size: D3D_OK with a window on the oracle
    (create_device_0x0_with_window), and with no window Wine fails with D3DERR_OUTOFVIDEOMEMORY
    (create_device_0x0_without_window). d3d9emu takes a (width, height) pair as the window and, without
    one, returns D3DERR_INVALIDCALL naming BackBufferWidth: there is nothing to size from, memory is not
    the problem."""
    assert oracle("create_device_0x0_with_window") == D3D_OK
    assert oracle("create_device_0x0_without_window") == D3DERR_OUTOFVIDEOMEMORY
    with pytest.raises(D3DError, match="BackBufferWidth") as error:
        _create(0, 0)
    assert error.value.hr == D3DERR_INVALIDCALL
    with pytest.raises(D3DError, match="BackBufferWidth"):
        pp = D3DPRESENT_PARAMETERS(Windowed=1, SwapEffect=1, BackBufferWidth=0, BackBufferHeight=16)
        Direct3DCreate9(D3D_SDK_VERSION).CreateDevice(ADAPTER, HAL, None, SOFTWARE_VP, pp)
    device = _create(0, 0, (40, 30))
    assert device.GetRenderTarget(0).GetDesc().Width == 40
    device.Release()


def test_back_buffer_beyond_the_gl_limit_is_rejected() -> None:
    """A 16385-pixel-wide back buffer: Wine returns D3D_OK even at 100000 (create_device_16385,
    create_device_100000) although llvmpipe renders at most 16384 (GL_MAX_RENDERBUFFER_SIZE); d3d9emu cannot
    render into it and returns D3DERR_INVALIDCALL naming the limit. 16384 itself is accepted
    (create_device_16384)."""
    assert oracle("create_device_16385") == D3D_OK and oracle("create_device_100000") == D3D_OK
    assert oracle("create_device_16384") == D3D_OK
    with pytest.raises(D3DError, match="must not exceed 16384") as error:
        _create(16385, 16)
    assert error.value.hr == D3DERR_INVALIDCALL
    with pytest.raises(D3DError, match="16384"):
        pp = D3DPRESENT_PARAMETERS(Windowed=1, SwapEffect=1, BackBufferWidth=100000, BackBufferHeight=16)
        Direct3DCreate9(D3D_SDK_VERSION).CreateDevice(ADAPTER, HAL, None, SOFTWARE_VP, pp)
    device = _create(16384, 4)
    assert device.GetRenderTarget(0).GetDesc().Width == 16384
    device.Release()


def test_offscreen_surface_of_size_0_is_rejected() -> None:
    """CreateOffscreenPlainSurface 0 wide: D3DERR_INVALIDCALL on the oracle (surface_0_wide); followed.
    16385 wide: Wine accepts (surface_16385_wide); d3d9emu keeps the render-target limit, since such a
    surface can never receive GetRenderTargetData."""
    assert oracle("surface_0_wide") == D3DERR_INVALIDCALL and oracle("surface_16385_wide") == D3D_OK
    assert_rejected(
        lambda s: s.device.CreateOffscreenPlainSurface(0, 16, D3DFMT_X8R8G8B8, 2, None), "size 0x16"
    )
    assert_rejected(
        lambda s: s.device.CreateOffscreenPlainSurface(16385, 16, D3DFMT_X8R8G8B8, 2, None), "size 16385x16"
    )


@pytest.mark.parametrize("backend", BACKENDS)
def test_viewport_beyond_the_render_target_is_accepted(backend: str) -> None:
    """A viewport reaching past the 64x64 target: the oracle accepts (vp_beyond_target, vp_beyond_target_y,
    vp_x_beyond_target, vp_huge, vp_wraps) and so does Windows (Wine's visual.c test_viewport sets
    1280x960 and 8192x8192 viewports on a 640x480 target and expects D3D_OK), although the SetViewport
    reference page documents D3DERR_INVALIDCALL. Clearing and drawing in it stay inside the target.
    MinZ > MaxZ and MaxZ 2 are accepted too (vp_minz_gt_maxz, vp_maxz_2)."""
    for check in ("vp_beyond_target", "vp_beyond_target_y", "vp_x_beyond_target", "vp_huge", "vp_wraps"):
        assert oracle(check) == D3D_OK, check
    assert oracle("vp_minz_gt_maxz") == D3D_OK and oracle("vp_maxz_2") == D3D_OK
    device = make_device(backend=backend)
    for x, y, width, height in ((32, 0, 64, 64), (0, 32, 64, 64), (65, 0, 1, 1), (0, 0, 10000, 10000)):
        viewport = D3DVIEWPORT9(X=x, Y=y, Width=width, Height=height, MaxZ=1.0)
        assert device.SetViewport(viewport) == D3D_OK
        assert (device.GetViewport().X, device.GetViewport().Width) == (x, width)
        assert device.Clear(0, None, D3DCLEAR_TARGET, 0xFF00FF00, 1.0, 0) == D3D_OK
        image = device.GetRenderTarget(0).to_array()
        inside = image[y : y + height, x : x + width]
        assert (inside[:, :, 1] == 255).all() and image.shape == (64, 64, 4)
        device.Clear(0, None, D3DCLEAR_TARGET, 0xFF000000, 1.0, 0)  # clears only the viewport's part
    device.Release()
    scene = Scene()
    assert scene.device.SetViewport(D3DVIEWPORT9(X=0, Y=0, Width=64, Height=64, MinZ=0.9, MaxZ=0.1)) == D3D_OK


@pytest.mark.parametrize("backend", BACKENDS)
def test_viewport_of_size_0_is_accepted_and_draws_and_clears_nothing(backend: str) -> None:
    """A viewport 0 wide or high inside the target, at its right edge too: D3D_OK on the oracle
    (vp_width_0, vp_height_0, vp_x_at_right_edge_width_0); a draw and a Clear in it change no pixel
    (vp_width_0_draw_renders_nothing, vp_width_0_clear_clears_nothing). An empty region exists within the
    target, so the SetViewport reference page's rejection does not apply: followed."""
    for check in (
        "vp_width_0",
        "vp_height_0",
        "vp_x_at_right_edge_width_0",
        "vp_width_0_draw_renders_nothing",
        "vp_width_0_clear_clears_nothing",
    ):
        assert oracle(check) == D3D_OK, check
    scene = drawing_scene(backend)
    device = scene.device
    for x, y, width, height in ((0, 0, 0, 64), (0, 0, 64, 0), (64, 0, 0, 64), (0, 64, 64, 0)):
        viewport = D3DVIEWPORT9(X=x, Y=y, Width=width, Height=height, MaxZ=1.0)
        assert device.SetViewport(viewport) == D3D_OK
        assert (device.GetViewport().Width, device.GetViewport().Height) == (width, height)
        before = image(scene)
        assert device.DrawPrimitiveUP(TRIANGLESTRIP, 2, QUAD, 24) == D3D_OK
        assert device.Clear(0, None, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xFFFFFFFF, 1.0, 0) == D3D_OK
        assert np.array_equal(image(scene), before)


@pytest.mark.parametrize("backend", BACKENDS)
def test_clear_ignores_unknown_flag_bits(backend: str) -> None:
    """Clear with bits beyond TARGET | ZBUFFER | STENCIL: D3D_OK on the oracle (clear_flags_unknown_bit,
    clear_flags_only_unknown_bits, clear_flags_all_bits); the known bits clear, the others do nothing."""
    for check in ("clear_flags_unknown_bit", "clear_flags_only_unknown_bits", "clear_flags_all_bits"):
        assert oracle(check) == D3D_OK, check
    device = make_device(backend=backend)
    assert device.Clear(0, None, D3DCLEAR_TARGET | 0x10, 0xFF204060, 1.0, 0) == D3D_OK
    assert tuple(device.GetRenderTarget(0).to_array()[3, 3]) == (0x20, 0x40, 0x60, 255)
    assert device.Clear(0, None, 0xFFFFFFF0, 0xFF000000, 1.0, 0) == D3D_OK
    assert tuple(device.GetRenderTarget(0).to_array()[3, 3]) == (0x20, 0x40, 0x60, 255)
    assert device.Clear(0, None, 0xFFFFFFFF, 0xFF0000FF, 0.5, 0) == D3D_OK
    assert tuple(device.GetRenderTarget(0).to_array()[3, 3]) == (0, 0, 255, 255)
    device.Release()


# --- issue 12: texture stages, samplers, textures (probe block "issue 12") -------------------------
TSS_UNKNOWN_TYPES = [
    0,
    12,
    13,
    14,
    15,
    16,
    17,
    18,
    19,
    20,
    21,
    25,
    29,
    30,
    31,
    33,
    34,
    0x100,
    0x7FFFFFFF,
    0xFFFFFFFF,
]


def _name(value: int) -> str:
    return f"0x{value:x}" if value > 0xFFFF else str(value)


def test_texture_stage_beyond_7_is_rejected() -> None:
    """SetTextureStageState(8 / 31 / 0xFFFFFFFF, ...): Wine returns D3D_OK and stores nothing (tss_stage_8,
    gtss_stage_8_value 0, stage 0 unchanged); the reference page allows stages 0..7 and the issue asks
    for a rejection naming the stage: d3d9emu rejects, Get too (Wine crashes on stage 0xFFFFFFFF)."""
    for stage in (8, 31, 0xFFFFFFFF):
        assert oracle(f"tss_stage_{_name(stage)}") == D3D_OK
    assert oracle("gtss_stage_8") == D3D_OK and oracle("gtss_stage_8_value") == 0
    assert "gtss_stage_0xffffffff" in CRASHED
    assert oracle("gtss_stage_0_colorop_after_bad_stages_value") == 4  # D3DTOP_MODULATE, unchanged
    for stage in (8, 31, 0xFFFFFFFF):
        assert_rejected(lambda s, st=stage: s.device.SetTextureStageState(st, 1, 2), f"Stage {stage}")
        assert_rejected(lambda s, st=stage: s.device.GetTextureStageState(st, 1), f"Stage {stage}")


@pytest.mark.parametrize("state", TSS_UNKNOWN_TYPES, ids=_name)
def test_unknown_texture_stage_state_types_are_accepted_and_ignored(state: int) -> None:
    """SetTextureStageState with a Type D3D9 does not define (0, 12..21, 25, 29..31, 33, 34, huge): D3D_OK on
    the oracle, nothing stored (tss_type_N D3D_OK; gtss_type_N D3D_OK but the output is left unwritten,
    gtss_type_N_value 0xdeadbeef). d3d9emu: Set returns D3D_OK and changes nothing (with a warning);
    Get has no defined value to return, so it is rejected naming the Type."""
    assert oracle(f"tss_type_{_name(state)}") == D3D_OK
    assert oracle(f"gtss_type_{_name(state)}_value") == 0xDEADBEEF
    scene = Scene(errors="return")
    before = scene.snapshot()
    with pytest.warns(Warning):
        assert scene.device.SetTextureStageState(0, state, 0x12345678) == D3D_OK
    assert scene.snapshot() == before
    assert_rejected(lambda s: s.device.GetTextureStageState(0, state), f"Type {state}")


TSS_UNDEFINED_VALUES = [
    ("colorop_0", 1, 0),
    ("colorop_27", 1, 27),
    ("colorarg1_7", 2, 7),
    ("resultarg_texture", 28, 2),
    ("texcoordindex_8", 11, 8),
    ("ttff_0xffffffff", 24, 0xFFFFFFFF),
]


@pytest.mark.parametrize(
    ("check", "state", "value"), TSS_UNDEFINED_VALUES, ids=[c for c, _, _ in TSS_UNDEFINED_VALUES]
)
def test_undefined_values_of_texture_stage_states_are_stored(check: str, state: int, value: int) -> None:
    """COLOROP 0 or 27, COLORARG1 7, RESULTARG TEXTURE, TEXCOORDINDEX 8, TEXTURETRANSFORMFLAGS 0xFFFFFFFF on
    stage 1: the oracle returns D3D_OK and GetTextureStageState returns the value as set; so does d3d9emu."""
    assert oracle(f"tss_{check}") == D3D_OK and oracle(f"gtss_{check}_value") == value
    device = make_device()
    assert device.SetTextureStageState(1, state, value) == D3D_OK
    assert device.GetTextureStageState(1, state) == value


def test_texture_stage_defaults_of_stage_7() -> None:
    """Stage 7 defaults on the oracle: COLOROP DISABLE, TEXCOORDINDEX 7; d3d9emu's alike."""
    assert oracle("gtss_stage_7_colorop_default_value") == 1
    assert oracle("gtss_stage_7_texcoordindex_default_value") == 7
    device = make_device()
    assert device.GetTextureStageState(7, 1) == 1 and device.GetTextureStageState(7, 11) == 7


SAMPLERS_STORED = [15, 257, 258, 259, 260]


@pytest.mark.parametrize("sampler", SAMPLERS_STORED)
def test_sampler_slots_of_d3d9_are_accepted_and_stored(sampler: int) -> None:
    """SetSamplerState on samplers 15 and D3DVERTEXTEXTURESAMPLER0..3 (257..260): D3D_OK and stored on the
    oracle (gsamp_sampler_N_value 2 = D3DTEXF_LINEAR); d3d9emu alike. D3DDMAPSAMPLER (256) is accepted by
    both; Wine stores nothing there (gsamp_sampler_256_value 0), d3d9emu stores it."""
    assert oracle(f"samp_sampler_{sampler}") == D3D_OK and oracle(f"gsamp_sampler_{sampler}_value") == 2
    assert oracle("samp_sampler_256") == D3D_OK
    device = make_device()
    assert device.SetSamplerState(sampler, 5, 2) == D3D_OK
    assert device.GetSamplerState(sampler, 5) == 2
    assert device.GetSamplerState(0, 5) == 1


@pytest.mark.parametrize("sampler", [16, 255, 261, 0xFFFFFFFF], ids=_name)
def test_samplers_d3d9_does_not_have_are_rejected(sampler: int) -> None:
    """Samplers 16, 255, 261, 0xFFFFFFFF: Wine returns D3D_OK; for 255, 261 and 0xFFFFFFFF it stores nothing
    (value 0), and 16 aliases Wine's first vertex sampler (gsamp_sampler_16_value 2, an artefact of its
    sampler numbering). No D3D9 sampler has these numbers: d3d9emu rejects them naming the Sampler."""
    assert oracle(f"samp_sampler_{_name(sampler)}") == D3D_OK
    assert_rejected(lambda s: s.device.SetSamplerState(sampler, 5, 2), f"Sampler {sampler}")
    assert_rejected(lambda s: s.device.GetSamplerState(sampler, 5), f"Sampler {sampler}")


@pytest.mark.parametrize("state", [0, 14, 0x100], ids=_name)
def test_unknown_sampler_state_types_are_stored(state: int) -> None:
    """SetSamplerState(0, Type 0 / 14 / 256, 0x12345678): the oracle returns D3D_OK AND stores the value
    (gsamp_type_N_value 0x12345678), unlike texture stage states (Wine crashes on Type 0xFFFFFFFF). The
    issue: "store, as D3D9 does, if D3D9 accepts them"."""
    assert oracle(f"samp_type_{_name(state)}") == D3D_OK
    assert oracle(f"gsamp_type_{_name(state)}_value") == 0x12345678
    assert "samp_type_0xffffffff" in CRASHED
    device = make_device()
    with pytest.warns(Warning):
        assert device.SetSamplerState(0, state, 0x12345678) == D3D_OK
    assert device.GetSamplerState(0, state) == 0x12345678


def test_undefined_sampler_state_values_are_stored() -> None:
    """MAGFILTER 99 and ADDRESSU 0: stored and returned on the oracle; d3d9emu alike."""
    assert oracle("gsamp_magfilter_99_value") == 99 and oracle("gsamp_addressu_0_value") == 0
    device = make_device()
    device.SetSamplerState(0, 5, 99)
    device.SetSamplerState(0, 1, 0)
    assert device.GetSamplerState(0, 5) == 99 and device.GetSamplerState(0, 1) == 0


def _texture(device: Any) -> Any:
    return device.CreateTexture(4, 4, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, None)


@pytest.mark.parametrize("stage", [0, 8, 15, 257, 258, 259, 260])
def test_set_texture_on_d3d9_samplers_is_stored(stage: int) -> None:
    """SetTexture on stages 0, 8..15 (pixel samplers) and 257..260 (vertex samplers): D3D_OK and GetTexture
    returns the texture on the oracle (gettex_stage_N_is 1); d3d9emu alike."""
    assert oracle(f"settex_stage_{stage}") == D3D_OK and oracle(f"gettex_stage_{stage}_is") == 1
    device = make_device()
    texture = _texture(device)
    assert device.SetTexture(stage, texture) == D3D_OK
    assert device.GetTexture(stage) is texture
    assert device.SetTexture(stage, None) == D3D_OK and device.GetTexture(stage) is None


@pytest.mark.parametrize("stage", [16, 255, 261, 0xFFFFFFFF], ids=_name)
def test_set_texture_on_stages_d3d9_does_not_have_is_rejected(stage: int) -> None:
    """SetTexture on 16, 255, 261, 0xFFFFFFFF: Wine returns D3D_OK (16 aliases its vertex sampler 0,
    gettex_stage_16_is 1; 255 and 261 store nothing). No D3D9 sampler: rejected naming the Stage."""
    assert oracle(f"settex_stage_{_name(stage)}") == D3D_OK
    assert_rejected(lambda s: s.device.SetTexture(stage, _texture(s.device)), f"Stage {stage}")
    assert_rejected(lambda s: s.device.GetTexture(stage), f"Stage {stage}")


def test_set_texture_of_another_device_is_rejected() -> None:
    """A texture created by another device: Wine returns D3D_OK and binds it (settex_other_device,
    gettex_other_device_is 1); a resource of another device cannot be sampled (the reference page: the
    texture must belong to this device): d3d9emu rejects naming pTexture."""
    assert oracle("settex_other_device") == D3D_OK and oracle("gettex_other_device_is") == 1
    other = make_device()
    assert_rejected(lambda s: s.device.SetTexture(1, _texture(other)), "pTexture")


def test_draw_with_a_locked_sampled_texture_is_rejected() -> None:
    """A draw while the texture stage 0 samples is locked: Wine returns D3D_OK and draws the texture's
    content (dpup_texture_locked, _renders); the issue asks for a rejection (the texels are being written):
    d3d9emu rejects the draw. With stage 0 reading only the diffuse colour (colour and alpha) the locked
    texture is not sampled and d3d9emu draws (the probe's dpup_texture_locked_unsampled changed only the
    colour; Wine accepts every draw anyway)."""
    assert oracle("dpup_texture_locked") == D3D_OK and oracle("dpup_texture_locked_renders") == D3D_OK
    assert oracle("dpup_texture_locked_unsampled") == D3D_OK

    def bind_locked(s: Scene) -> None:
        texture = _texture(s.device)
        s.device.SetTexture(0, texture)
        texture.LockRect(0, None, 0)

    assert_rejected(
        lambda s: s.device.DrawPrimitiveUP(TRIANGLESTRIP, 2, QUAD, 24), "locked", setup=bind_locked
    )
    scene = Scene()
    bind_locked(scene)
    scene.device.SetTextureStageState(0, 1, 2)  # COLOROP SELECTARG1
    scene.device.SetTextureStageState(0, 2, 0)  # COLORARG1 DIFFUSE
    scene.device.SetTextureStageState(0, 5, 0)  # ALPHAARG1 DIFFUSE
    assert scene.device.DrawPrimitiveUP(TRIANGLESTRIP, 2, QUAD, 24) == D3D_OK


@pytest.mark.parametrize("state", range(16, 24))
def test_texture_transforms_are_accepted(state: int) -> None:
    """SetTransform/GetTransform D3DTS_TEXTURE0..7 (16..23): D3D_OK on the oracle and in d3d9emu."""
    assert oracle(f"xform_{state}") == D3D_OK and oracle(f"get_xform_{state}") == D3D_OK
    device = make_device()
    assert device.SetTransform(state, np.diag([2.0, 1.0, 1.0, 1.0])) == D3D_OK
    assert device.GetTransform(state)._11 == 2.0


@pytest.mark.parametrize("state", [15, 24, 25, 255])
def test_transform_states_between_the_defined_ones_are_rejected(state: int) -> None:
    """SetTransform 15, 24, 25, 255: Wine returns D3D_OK (xform_N); no D3DTRANSFORMSTATETYPE has these
    numbers and Windows rejects the undefined state 4 (test_undefined_transform_state_is_rejected):
    d3d9emu rejects them naming the State."""
    assert oracle(f"xform_{state}") == D3D_OK
    assert_rejected(lambda s: s.device.SetTransform(state, np.eye(4)), f"State {state}")


def test_texture_factor_default_and_value() -> None:
    """D3DRS_TEXTUREFACTOR defaults to 0xFFFFFFFF and returns what was set (tfactor_*); d3d9emu alike."""
    assert oracle("tfactor_default_value") == 0xFFFFFFFF and oracle("tfactor_value") == 0x12345678
    device = make_device()
    assert device.GetRenderState(60) == 0xFFFFFFFF
    device.SetRenderState(60, 0x12345678)
    assert device.GetRenderState(60) == 0x12345678


TEXTURE_CREATION_REJECTED = [
    ("tex_create_width_0", (0, 4, 1, 0, 21, 1), "Width|size"),
    ("tex_create_height_0", (4, 0, 1, 0, 21, 1), "Height|size"),
    ("tex_create_format_unknown", (4, 4, 1, 0, 0, 1), "Format"),
    ("tex_create_usage_rendertarget_managed", (4, 4, 1, 1, 21, 1), "Usage"),
    ("tex_create_huge", (65536, 65536, 1, 0, 21, 1), "Width|size"),
]


@pytest.mark.parametrize(
    ("check", "args", "argument"), TEXTURE_CREATION_REJECTED, ids=[c for c, _, _ in TEXTURE_CREATION_REJECTED]
)
def test_texture_creation_d3d9_rejects_is_rejected(check: str, args: tuple[int, ...], argument: str) -> None:
    """CreateTexture of width or height 0, D3DFMT_UNKNOWN, RENDERTARGET usage in MANAGED, 65536 texels:
    D3DERR_INVALIDCALL on the oracle; d3d9emu alike, naming the argument."""
    assert oracle(check) == D3DERR_INVALIDCALL
    assert_rejected(lambda s: s.device.CreateTexture(*args, None), argument)


def test_texture_lock_errors() -> None:
    """LockRect of a level that does not exist, UnlockRect of one, and a second LockRect of a locked level:
    D3DERR_INVALIDCALL on the oracle (tex_lock_level_1_of_1, tex_unlock_level_5, tex_lock_twice); d3d9emu
    alike. UnlockRect of an unlocked level is D3D_OK on the oracle (tex_unlock_not_locked)."""
    assert oracle("tex_lock_level_1_of_1") == D3DERR_INVALIDCALL
    assert (
        oracle("tex_unlock_level_5") == D3DERR_INVALIDCALL and oracle("tex_lock_twice") == D3DERR_INVALIDCALL
    )
    assert oracle("tex_unlock_not_locked") == D3D_OK
    device = make_device(errors="return")
    texture = _texture(device)
    assert texture.LockRect(1, None, 0) == D3DERR_INVALIDCALL
    assert texture.UnlockRect(5) == D3DERR_INVALIDCALL
    assert texture.UnlockRect(0) == D3D_OK
    texture.LockRect(0, None, 0)
    assert texture.LockRect(0, None, 0) == D3DERR_INVALIDCALL
