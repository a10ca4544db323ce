"""Every argument becomes its C type or the call fails with a D3DError naming it (issue 10, items 1 and 2).

The rules (d3d9emu/arguments.py): a float is rounded to float32 as C's cast rounds it, beyond FLT_MAX to
+-inf, because a C program cannot pass 1e39 as a FLOAT; what is not a real number (a string, a complex
number, None, an integer no double holds) is rejected. A DWORD / UINT / INT takes what fits the C type and
rejects the rest (no wrapping). The D3DX functions check their arguments the same way and return the
HRESULT on an ``errors="return"`` device. A rejected call changes nothing (``device.emu.snapshot()`` and
the pixels before and after). What real D3DX does was measured on the oracle with
tests/golden/d3dx_probe.c, whose output tests/golden/d3dx_probe.hr these tests read.
"""

from __future__ import annotations

import math
import struct
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from helpers import make_device
from PIL import Image

from d3d9emu import (
    D3D_OK,
    D3DBACKBUFFER_TYPE_MONO,
    D3DCLEAR_TARGET,
    D3DCLEAR_ZBUFFER,
    D3DERR_INVALIDCALL,
    D3DFVF_NORMAL,
    D3DFVF_XYZ,
    D3DFVF_XYZRHW,
    D3DLIGHT9,
    D3DLIGHT_POINT,
    D3DMATERIAL9,
    D3DPOOL_MANAGED,
    D3DRECT,
    D3DRS_AMBIENT,
    D3DRS_LIGHTING,
    D3DTS_VIEW,
    D3DTS_WORLD,
    D3DXIFF_BMP,
    D3DXIFF_PNG,
    E_OUTOFMEMORY,
    RECT,
    TRUE,
    D3DError,
    D3DXCreateBox,
    D3DXCreateCylinder,
    D3DXCreateSphere,
    D3DXCreateTeapot,
    D3DXCreateTorus,
    D3DXMatrixIdentity,
    D3DXSaveSurfaceToFile,
    IDirect3DDevice9,
    arguments,
)
from d3d9emu.interface import CallFailure

FLT_MAX = struct.unpack("<f", struct.pack("<f", 3.4028234663852886e38))[0]
PROBE = [
    line.split() for line in (Path(__file__).parent / "golden" / "d3dx_probe.hr").read_text().splitlines()
]
D3DX_ORACLE = {name: int(value, 16) for name, value in PROBE if value != "crash"}
XYZ_NORMAL = D3DFVF_XYZ | D3DFVF_NORMAL

Call = Callable[[IDirect3DDevice9], Any]


def _state(device: IDirect3DDevice9) -> tuple[Any, ...]:
    return device.emu.snapshot(), device.GetRenderTarget(0).to_array().tobytes()


def assert_rejected(call: Call, argument: str, hr: int = D3DERR_INVALIDCALL) -> None:
    """``call`` raises D3DError(hr) naming ``argument`` on an errors="raise" device, returns hr on an
    errors="return" one, and changes nothing on either."""
    raising = make_device(16, 16, backend="reference")
    before = _state(raising)
    with pytest.raises(D3DError, match=argument) as error:
        call(raising)
    assert error.value.hr == hr
    assert _state(raising) == before
    returning = make_device(16, 16, errors="return", backend="reference")
    before = _state(returning)
    assert call(returning) == hr
    assert _state(returning) == before


def assert_accepted(call: Call) -> list[IDirect3DDevice9]:
    """``call`` returns D3D_OK (or an object) on both kinds of device; the two devices, for reading back."""
    devices = [
        make_device(16, 16, backend="reference"),
        make_device(16, 16, errors="return", backend="reference"),
    ]
    for device in devices:
        result = call(device)
        assert result == D3D_OK or not isinstance(result, int), result
    return devices


def _material(power: Any = 8.0) -> D3DMATERIAL9:
    material = D3DMATERIAL9()
    material.Diffuse.r = 1.0
    material.Power = power
    return material


def _light(**fields: Any) -> D3DLIGHT9:
    return D3DLIGHT9(**{"Type": D3DLIGHT_POINT, "Range": 10.0, "Attenuation0": 1.0, **fields})


def _bypassing(struct_value: Any, name: str, value: Any) -> Any:
    """``struct_value`` with ``name`` holding ``value`` past the struct's own check (as a D3DX helper or a
    __dict__ update can leave it): the device must still reject it by name."""
    object.__setattr__(struct_value, name, value)
    return struct_value


# --- the float rule -------------------------------------------------------------------------------
def test_floats_beyond_float32_become_inf_as_the_c_cast_makes_them() -> None:
    """Power = 1e39 used to raise OverflowError while Range = 1e39 was stored as inf: both are inf now,
    -1e39 is -inf, and a value that rounds to FLT_MAX stays FLT_MAX, as C's (float) cast gives."""
    for device in assert_accepted(lambda d: d.SetMaterial(_material(1e39))):
        assert device.GetMaterial().Power == math.inf
    for device in assert_accepted(lambda d: d.SetLight(0, _light(Falloff=-1e39, Theta=3.4028235e38))):
        light = device.GetLight(0)
        assert (light.Falloff, light.Theta) == (-math.inf, FLT_MAX)
    for device in assert_accepted(lambda d: d.SetLight(1, _light(Range=1e39))):
        assert device.GetLight(1).Range == math.inf
    for device in assert_accepted(lambda d: d.SetTransform(D3DTS_WORLD, [1e39] + [0.1] * 15)):
        world = device.GetTransform(D3DTS_WORLD)
        assert world._11 == math.inf and world._12 == struct.unpack("<f", struct.pack("<f", 0.1))[0]


def test_multiply_transform_overflowing_float32_gives_inf() -> None:
    def call(device: IDirect3DDevice9) -> Any:
        device.SetTransform(D3DTS_VIEW, [3e38] + [0] * 4 + [1] + [0] * 4 + [1] + [0] * 4 + [1])
        return device.MultiplyTransform(D3DTS_VIEW, [2.0] + [0] * 4 + [1] + [0] * 4 + [1] + [0] * 4 + [1])

    for device in assert_accepted(call):
        assert device.GetTransform(D3DTS_VIEW)._11 == math.inf


@pytest.mark.parametrize(
    "matrix,what",
    [
        ([10**400] + [0] * 15, "beyond the range of a double"),
        (["1"] * 16, "numbers"),
        ([1j] * 16, "numbers"),
        (np.eye(4, dtype=np.complex128), "numbers"),
        ([None] * 16, "expects a number"),
        ([0.0] * 15 + [object()], "expects a number"),
    ],
)
def test_matrices_of_what_no_c_float_holds_are_rejected(matrix: Any, what: str) -> None:
    """SetTransform(D3DTS_WORLD, [10**400] + [0]*15) raised OverflowError; strings and complex numbers were
    accepted. Both SetTransform and MultiplyTransform reject them, naming pMatrix."""
    assert_rejected(lambda d: d.SetTransform(D3DTS_WORLD, matrix), f"pMatrix.*{what}")
    assert_rejected(lambda d: d.MultiplyTransform(D3DTS_WORLD, matrix), f"pMatrix.*{what}")


@pytest.mark.parametrize("value", [10**400, "1.0", 1j, None])
def test_struct_float_fields_holding_no_float_are_rejected_by_name(value: Any) -> None:
    """A struct's own check refuses these at assignment; a field that holds one anyway is rejected by
    the device, naming the field."""
    assert_rejected(lambda d: d.SetMaterial(_bypassing(_material(), "Power", value)), "pMaterial.Power")
    assert_rejected(lambda d: d.SetLight(0, _bypassing(_light(), "Range", value)), "pLight.Range")
    light = _light()
    _bypassing(light.Diffuse, "g", value)
    assert_rejected(lambda d: d.SetLight(0, light), "pLight.Diffuse.g")


def test_struct_float_fields_refuse_what_no_double_holds() -> None:
    material = D3DMATERIAL9()
    with pytest.raises(ValueError, match="Power.*beyond the range of a double"):
        material.Power = 10**400
    with pytest.raises(TypeError, match="Power"):
        material.Power = 1j
    material.Power = 1e39  # a double: stored as given, rounded to inf when SetMaterial copies it
    assert material.Power == 1e39


# --- Clear ----------------------------------------------------------------------------------------
def test_clear_z_follows_the_float_rule_then_the_clamp() -> None:
    """Clear(0, None, D3DCLEAR_ZBUFFER, 0, 10**400, 0) raised OverflowError: rejected naming Z; 1e39 is
    inf as a float, then clamped to 1 like any Z beyond [0, 1] (validation_probe clear_z_2)."""
    assert_rejected(lambda d: d.Clear(0, None, D3DCLEAR_ZBUFFER, 0, 10**400, 0), "Z")
    assert_rejected(lambda d: d.Clear(0, None, D3DCLEAR_ZBUFFER, 0, "1", 0), "Z")
    assert_rejected(lambda d: d.Clear(0, None, D3DCLEAR_ZBUFFER, 0, True, 0), "Z")
    assert_rejected(lambda d: d.Clear(0, None, D3DCLEAR_ZBUFFER, 0, 1.0, -1), "Stencil")
    assert_accepted(lambda d: d.Clear(0, None, D3DCLEAR_ZBUFFER, 0, 1e39, 0))


RED = 0xFFFF0000


def _red_pixels(device: IDirect3DDevice9) -> list[tuple[int, int]]:
    rgba = device.GetRenderTarget(0).to_array()
    ys, xs = np.nonzero(rgba[:, :, 0] == 255)
    return sorted(zip(xs.tolist(), ys.tolist(), strict=True))


@pytest.mark.parametrize(
    "rects",
    [[(1, 2, 3, 4)], (1, 2, 3, 4), D3DRECT(1, 2, 3, 4), [D3DRECT(1, 2, 3, 4)], np.array([[1, 2, 3, 4]])],
)
def test_clear_takes_d3drects_and_4_tuples(rects: Any) -> None:
    """Clear(1, [(0, 0, 4, 4)], ...) raised AttributeError: a D3DRECT, 4 integers, or a list of either
    clear that rectangle (x1 <= x < x2, y1 <= y < y2)."""
    for device in assert_accepted(lambda d: d.Clear(1, rects, D3DCLEAR_TARGET, RED, 1.0, 0)):
        assert _red_pixels(device) == [(1, 2), (1, 3), (2, 2), (2, 3)]


def test_clear_mixes_d3drects_and_tuples_and_reads_only_count_of_them() -> None:
    rects = [D3DRECT(0, 0, 1, 1), (2, 2, 3, 3), "never read"]
    for device in assert_accepted(lambda d: d.Clear(2, rects, D3DCLEAR_TARGET, RED, 1.0, 0)):
        assert _red_pixels(device) == [(0, 0), (2, 2)]


@pytest.mark.parametrize(
    "count,rects,argument",
    [
        (1, 5, "pRects must be a D3DRECT"),
        (0, 5, "pRects must be a D3DRECT"),
        (1, "abcd", "pRects must be a D3DRECT"),
        (1, [5], "pRects\\[0\\] must be a D3DRECT"),
        (2, [(0, 0, 1, 1), (0, 0, 1)], "pRects\\[1\\] must be a D3DRECT"),
        (1, [(0, 0, 1.5, 1)], "pRects\\[0\\] must be a D3DRECT"),
        (1, [D3DRECT(0, 0, 2**40, 1)], "pRects\\[0\\].x2 .* does not fit an INT"),
        (2, [(0, 0, 1, 1)], "Count is 2 but pRects holds 1"),
    ],
)
def test_clear_rejects_other_rects_naming_prects(count: int, rects: Any, argument: str) -> None:
    """Clear(1, 5, ...) raised TypeError: anything but a D3DRECT or 4 integers (LONGs) is rejected."""
    assert_rejected(lambda d: d.Clear(count, rects, D3DCLEAR_TARGET, RED, 1.0, 0), argument)


# --- the integer rule -----------------------------------------------------------------------------
@pytest.mark.parametrize(
    "call,argument",
    [
        (lambda d: d.CreateVertexBuffer(10**30, 0, XYZ_NORMAL, D3DPOOL_MANAGED), "Length 10+ does not fit"),
        (lambda d: d.SetRenderState(D3DRS_LIGHTING + 2**32, 0), "State 4294967433 does not fit a DWORD"),
        (lambda d: d.LightEnable(-1, TRUE), "Index -1 does not fit a DWORD"),
        (lambda d: d.SetRenderState(D3DRS_AMBIENT, -1), "Value -1 does not fit a DWORD"),
        (lambda d: d.SetRenderState(D3DRS_AMBIENT, 2**32), "Value 4294967296"),
        (lambda d: d.SetLight(2**32, _light()), "Index 4294967296"),
        (lambda d: d.SetLight(0, _light(Type=2**32 + D3DLIGHT_POINT)), "pLight.Type 4294967297"),
        (lambda d: d.SetFVF(-1), "FVF -1"),
        (lambda d: d.LightEnable(0, 2**31), "Enable 2147483648 does not fit an INT"),
        (lambda d: d.SetRenderState(D3DRS_LIGHTING, None), "Value must be an integer DWORD, got NoneType"),
        (lambda d: d.SetRenderState(D3DRS_LIGHTING, 1.0), "Value must be a DWORD, got the float"),
    ],
)
def test_integers_that_do_not_fit_the_c_type_are_rejected(call: Call, argument: str) -> None:
    """They used to wrap: CreateVertexBuffer(10**30) made a 1 GiB buffer, SetRenderState(D3DRS_LIGHTING +
    2**32, 0) set LIGHTING, LightEnable(-1, TRUE) enabled light 0xFFFFFFFF."""
    assert_rejected(call, argument)


def test_integers_that_fit_are_accepted() -> None:
    """0xFFFFFFFF fits a DWORD (validation_probe light_enable_huge_index: D3D_OK), numpy integers fit like
    ints, and a bool is C's BOOL (an int, 0 or 1). BOOL is an INT: -1 is TRUE."""
    for device in assert_accepted(lambda d: d.LightEnable(0xFFFFFFFF, TRUE)):
        assert device.GetLightEnable(0xFFFFFFFF) == 128
    for device in assert_accepted(lambda d: d.SetRenderState(np.uint32(D3DRS_AMBIENT), np.int64(0xFFFFFFFF))):
        assert device.GetRenderState(D3DRS_AMBIENT) == 0xFFFFFFFF
    for device in assert_accepted(lambda d: d.SetRenderState(D3DRS_LIGHTING, False)):
        assert (
            device.GetRenderState(D3DRS_LIGHTING) == 0 and type(device.GetRenderState(D3DRS_LIGHTING)) is int
        )
    for device in assert_accepted(lambda d: d.LightEnable(np.int16(3), -1)):
        assert device.GetLightEnable(3) == 128


def test_lock_offsets_keep_c_s_conversion_of_negatives() -> None:
    """Lock(-16, ...) is what a C caller's Lock(0xFFFFFFF0) passes (validation_probe vb_lock_offset_wraps),
    so it is read as that UINT and the range check rejects it; beyond a UINT it is rejected as such."""

    def locked(offset: Any) -> Call:
        return lambda d: d.CreateVertexBuffer(96, 0, XYZ_NORMAL, D3DPOOL_MANAGED).Lock(offset, 0, 0)

    with pytest.raises(D3DError, match="OffsetToLock 4294967280"):
        locked(-16)(make_device(16, 16, backend="reference"))
    with pytest.raises(D3DError, match="OffsetToLock 4294967296 does not fit a UINT"):
        locked(2**32)(make_device(16, 16, backend="reference"))
    with pytest.raises(D3DError, match="Flags -1 does not fit a DWORD"):
        make_device(16, 16, backend="reference").CreateVertexBuffer(96, 0, 0, D3DPOOL_MANAGED).Lock(0, 0, -1)


def test_the_coercions_at_their_bounds() -> None:
    assert arguments.dword("x", 0xFFFFFFFF) == 0xFFFFFFFF and arguments.dword("x", True) == 1
    assert arguments.int32("x", -(2**31)) == -(2**31) and arguments.int32("x", np.int8(-3)) == -3
    assert arguments.uint("x", -1, negative_wraps=True) == 0xFFFFFFFF
    halfway = 3.4028235677973366e38  # FLT_MAX + half an ulp: C rounds it to even, i.e. to inf
    assert arguments.float32("x", math.nextafter(halfway, 0)) == FLT_MAX
    assert arguments.float32("x", halfway) == math.inf
    assert arguments.float32("x", np.float64(-1e300)) == -math.inf
    assert arguments.float32("x", 0.1) == struct.unpack("<f", struct.pack("<f", 0.1))[0]
    assert math.isnan(arguments.float32("x", math.nan))
    for coerce, value in [
        (arguments.dword, 2**32),
        (arguments.dword, -1),
        (arguments.int32, 2**31),
        (arguments.uint, -1),
        (arguments.uint, True),
        (arguments.uint, -(2**31) - 1),
        (arguments.float32, True),
        (arguments.float32, 10**400),
        (arguments.float32, "1"),
        (arguments.float32, 1j),
        (arguments.float32, None),
    ]:
        with pytest.raises(CallFailure, match="^x"):
            coerce("x", value)


# --- D3DX -----------------------------------------------------------------------------------------
D3DX_CALLS: list[tuple[str, Call, str]] = [
    ("sphere None slices", lambda d: D3DXCreateSphere(d, 1.0, None, 8), "Slices must be an integer UINT"),
    ("sphere float stacks", lambda d: D3DXCreateSphere(d, 1.0, 8, 2.0), "Stacks must be a UINT"),
    ("sphere string radius", lambda d: D3DXCreateSphere(d, "1", 8, 8), "Radius must be a number"),
    ("sphere negative slices", lambda d: D3DXCreateSphere(d, 1.0, -3, 8), "Slices -3 does not fit a UINT"),
    ("torus None sides", lambda d: D3DXCreateTorus(d, 0.25, 1.0, None, 8), "Sides"),
    ("torus huge rings", lambda d: D3DXCreateTorus(d, 0.25, 1.0, 8, 2**32), "Rings 4294967296"),
    ("cylinder None stacks", lambda d: D3DXCreateCylinder(d, 1.0, 1.0, 1.0, 8, None), "Stacks"),
    ("cylinder complex length", lambda d: D3DXCreateCylinder(d, 1.0, 1.0, 1j, 8, 2), "Length"),
    ("box 10**400 depth", lambda d: D3DXCreateBox(d, 1.0, 1.0, 10**400), "Depth"),
    ("sphere slices 1", lambda d: D3DXCreateSphere(d, 1.0, 1, 8), "slices must be at least 2"),
    ("box negative", lambda d: D3DXCreateBox(d, -1.0, 1.0, 1.0), "width must not be negative"),
]


@pytest.mark.parametrize("call,argument", [c[1:] for c in D3DX_CALLS], ids=[c[0] for c in D3DX_CALLS])
def test_d3dx_shapes_reject_bad_arguments_and_return_the_hresult(call: Call, argument: str) -> None:
    """D3DXCreateSphere(dev, 1.0, None, 8) raised TypeError, and D3DX raised on an errors="return" device:
    the D3DError names the function and the argument; on an errors="return" device the function returns
    the HRESULT, as D3DX's do."""
    assert_rejected(call, f"^D3DXCreate[A-Za-z]+: {argument}")


def test_d3dx_without_a_device_raises_as_no_error_mode_is_known() -> None:
    """With no D3D object among its arguments a D3DX function cannot know an error mode: it raises."""
    with pytest.raises(D3DError, match="^D3DXCreateTeapot: pDevice is NULL") as error:
        D3DXCreateTeapot(None)
    assert error.value.hr == D3DERR_INVALIDCALL
    with pytest.raises(D3DError, match="pDevice must be an IDirect3DDevice9, got str"):
        D3DXCreateSphere("device", 1.0, 8, 8)


def test_d3dx_shape_too_large_for_a_buffer_fails_before_computing_it() -> None:
    """4294967295 slices fit a UINT; the mesh's buffers would not (more than 0x7FFFFFFF bytes):
    E_OUTOFMEMORY, at once, naming the size."""
    assert_rejected(lambda d: D3DXCreateSphere(d, 1.0, 0xFFFFFFFF, 8), "bytes of buffers", E_OUTOFMEMORY)


def _released_calls(errors: str) -> list[Callable[[], Any]]:
    """D3DX calls on a device that was released, with a mesh and a back buffer made before."""
    device = make_device(16, 16, errors=errors, backend="reference")
    mesh = D3DXCreateSphere(device, 1.0, 8, 8)
    surface = device.GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO)
    device.Release()
    return [
        lambda: D3DXCreateSphere(device, 1.0, 8, 8),
        lambda: D3DXCreateBox(device, 1.0, 1.0, 1.0),
        lambda: D3DXCreateTeapot(device),
        lambda: D3DXSaveSurfaceToFile("never-written.png", D3DXIFF_PNG, surface),
        lambda: mesh.DrawSubset(0),
    ]


def test_d3dx_on_a_released_device_fails_cleanly() -> None:
    """It raised AttributeError: 'HRESULT' object has no attribute 'Lock' on an errors="return" device."""
    for call in _released_calls("raise"):
        with pytest.raises(D3DError, match="released") as error:
            call()
        assert error.value.hr == D3DERR_INVALIDCALL
    for call in _released_calls("return"):
        assert call() == D3DERR_INVALIDCALL
    assert not Path("never-written.png").exists()


def test_d3dx_shape_limits_agree_with_the_oracle() -> None:
    """D3DX's minima (d3dx_probe: sphere slices and stacks >= 2, cylinder slices >= 2 and stacks >= 1,
    torus sides and rings >= 3, no negative size; NaN, inf and -0 accepted), through the D3DX functions."""
    device = make_device(16, 16, errors="return", backend="reference")
    calls: dict[str, Callable[[], Any]] = {
        "sphere_slices_1": lambda: D3DXCreateSphere(device, 1, 1, 8),
        "sphere_slices_2": lambda: D3DXCreateSphere(device, 1, 2, 8),
        "sphere_stacks_1": lambda: D3DXCreateSphere(device, 1, 8, 1),
        "sphere_stacks_2": lambda: D3DXCreateSphere(device, 1, 8, 2),
        "sphere_radius_negative": lambda: D3DXCreateSphere(device, -1, 8, 8),
        "sphere_radius_minus_zero": lambda: D3DXCreateSphere(device, -0.0, 8, 8),
        "sphere_radius_nan": lambda: D3DXCreateSphere(device, math.nan, 8, 8),
        "sphere_radius_inf": lambda: D3DXCreateSphere(device, math.inf, 8, 8),
        "cylinder_slices_1": lambda: D3DXCreateCylinder(device, 1, 1, 1, 1, 3),
        "cylinder_stacks_0": lambda: D3DXCreateCylinder(device, 1, 1, 1, 8, 0),
        "cylinder_stacks_1": lambda: D3DXCreateCylinder(device, 1, 1, 1, 8, 1),
        "cylinder_length_zero": lambda: D3DXCreateCylinder(device, 1, 1, 0, 8, 3),
        "cylinder_radius2_negative": lambda: D3DXCreateCylinder(device, 1, -1, 1, 8, 3),
        "torus_sides_2": lambda: D3DXCreateTorus(device, 0.25, 1, 2, 8),
        "torus_rings_3": lambda: D3DXCreateTorus(device, 0.25, 1, 8, 3),
        "torus_outer_negative": lambda: D3DXCreateTorus(device, 0.25, -1, 8, 8),
        "box_zero": lambda: D3DXCreateBox(device, 0, 0, 0),
        "box_width_nan": lambda: D3DXCreateBox(device, math.nan, 1, 1),
        "box_depth_negative": lambda: D3DXCreateBox(device, 1, 1, -1),
    }
    got = {name: call() for name, call in calls.items()}
    got = {name: D3D_OK if not isinstance(result, int) else int(result) for name, result in got.items()}
    assert got == {name: D3DX_ORACLE[name] for name in calls}


def _unbind(device: IDirect3DDevice9) -> None:
    device.SetFVF(D3DFVF_XYZRHW)
    device.SetStreamSource(0, None, 0, 0)
    device.SetIndices(None)


def _bindings(device: IDirect3DDevice9) -> tuple[Any, ...]:
    buffer, offset, stride = device.GetStreamSource(0)
    return device.GetFVF(), buffer, offset, stride, device.GetIndices()


def test_drawsubset_leaves_the_mesh_bound_as_d3dx_does() -> None:
    """D3DX sets the mesh's declaration, stream 0 (offset 0, stride 24) and indices before drawing and
    leaves them set: after a DrawSubset outside a scene and after one of a subset the mesh lacks
    (d3dx_probe drawsubset_outside_*, drawsubset_absent_*). Wine's draw outside a scene succeeds
    (drawsubset_outside_scene D3D_OK); d3d9emu rejects draws outside a scene (test_validation), so here
    the DrawSubset fails and still leaves the bindings, as D3DX's does when its draw fails. GetFVF reads
    the mesh's FVF, where Wine (which never turns a declaration into an FVF) reads 0."""
    for prefix in ("drawsubset_outside", "drawsubset_absent", "drawsubset_inside"):
        assert D3DX_ORACLE[f"{prefix}_stream_is_mesh"] == 1 and D3DX_ORACLE[f"{prefix}_indices_are_mesh"] == 1
        assert (D3DX_ORACLE[f"{prefix}_stream_offset"], D3DX_ORACLE[f"{prefix}_stream_stride"]) == (0, 24)
        assert D3DX_ORACLE[f"{prefix}_declaration_set"] == 1 and D3DX_ORACLE[f"{prefix}_fvf"] == 0
    assert D3DX_ORACLE["drawsubset_absent_outside_scene"] == D3DX_ORACLE["drawsubset_huge_id"] == D3D_OK
    for errors in ("raise", "return"):
        device = make_device(16, 16, errors=errors, backend="reference")
        mesh = D3DXCreateSphere(device, 1.0, 8, 8)
        expected = (XYZ_NORMAL, mesh.GetVertexBuffer(), 0, 24, mesh.GetIndexBuffer())
        _unbind(device)
        if errors == "raise":
            with pytest.raises(D3DError, match="BeginScene"):
                mesh.DrawSubset(0)
        else:
            assert mesh.DrawSubset(0) == D3DERR_INVALIDCALL
        assert _bindings(device) == expected
        _unbind(device)
        assert mesh.DrawSubset(1) == D3D_OK
        assert _bindings(device) == expected
        _unbind(device)
        assert mesh.DrawSubset(0xFFFFFFFF) == D3D_OK
        assert _bindings(device) == expected


def test_drawsubset_rejects_an_attribute_that_is_no_dword_and_changes_nothing() -> None:
    def call(device: IDirect3DDevice9) -> Any:
        return D3DXCreateBox(device, 1, 1, 1).DrawSubset(None)

    raising = make_device(16, 16, backend="reference")
    mesh = D3DXCreateBox(raising, 1, 1, 1)
    before = _state(raising)
    for bad in (None, -1, 2**32, 0.0):
        with pytest.raises(D3DError, match="ID3DXMesh::DrawSubset: AttribId"):
            mesh.DrawSubset(bad)
        assert _state(raising) == before
    returning = make_device(16, 16, errors="return", backend="reference")
    mesh = D3DXCreateBox(returning, 1, 1, 1)
    before = _state(returning)
    assert mesh.DrawSubset(-1) == D3DERR_INVALIDCALL
    assert _state(returning) == before


def test_d3dx_save_surface_to_file_checks_as_d3dx(tmp_path: Path) -> None:
    """d3dx_probe save_*: a NULL file or surface, format 99 and a rectangle outside the surface or
    inverted give D3DERR_INVALIDCALL; a rectangle inside it and an empty one succeed."""
    for check in (
        "save_null_file",
        "save_null_surface",
        "save_format_99",
        "save_rect_beyond",
        "save_rect_negative",
        "save_rect_inverted",
    ):
        assert D3DX_ORACLE[check] == D3DERR_INVALIDCALL, check
    for check in ("save_bmp", "save_png", "save_rect_inside", "save_rect_empty"):
        assert D3DX_ORACLE[check] == D3D_OK, check
    path = tmp_path / "out.png"

    def save(fmt: Any, rect: Any = None, file: Any = path, surface: Any = "back buffer") -> Call:
        def call(device: IDirect3DDevice9) -> Any:
            source = (
                device.GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO) if surface == "back buffer" else surface
            )
            return D3DXSaveSurfaceToFile(file, fmt, source, None, rect)

        return call

    assert_rejected(save(D3DXIFF_PNG, file=None), "^D3DXSaveSurfaceToFile: pDestFile is NULL")
    assert_rejected(save(D3DXIFF_PNG, file=5), "pDestFile must be a file name")
    assert_rejected(save(99), "DestFormat 99")
    assert_rejected(save(None), "DestFormat must be an integer DWORD")
    assert_rejected(save(D3DXIFF_BMP, RECT(0, 0, 128, 8)), "pSrcRect")
    assert_rejected(save(D3DXIFF_BMP, RECT(-4, 0, 8, 8)), "pSrcRect")
    assert_rejected(save(D3DXIFF_BMP, RECT(8, 0, 0, 8)), "pSrcRect")
    assert_rejected(save(D3DXIFF_BMP, (0, 0, 8, 8)), "pSrcRect must be a RECT")
    assert not path.exists()
    assert_accepted(save(D3DXIFF_BMP, RECT(8, 0, 8, 8)))
    assert not path.exists()  # nothing to write for an empty rectangle
    assert_accepted(save(D3DXIFF_PNG, RECT(0, 0, 8, 4)))
    with Image.open(path) as image:
        assert image.size == (8, 4)
    with pytest.raises(D3DError, match="pSrcSurface is NULL"):
        save(D3DXIFF_PNG, surface=None)(make_device(16, 16))
    bad_directory = tmp_path / "missing" / "out.png"
    assert_rejected(save(D3DXIFF_PNG, file=bad_directory), "cannot write", 0x80004005)


def test_a_mesh_works_with_d3dx_identity_matrices() -> None:
    """A D3DXMATRIX (a D3DMATRIX) takes the matrix rule's fast path and draws like any matrix."""
    device = make_device(16, 16, backend="reference")
    device.SetTransform(D3DTS_WORLD, D3DXMatrixIdentity())
    assert device.GetTransform(D3DTS_WORLD).m[2][2] == 1.0
