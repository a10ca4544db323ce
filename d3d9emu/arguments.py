"""Python arguments as the C types of D3D9's signatures: DWORD, INT, UINT, FLOAT, vertex memory, float32
structs and matrices.

The rule: an argument becomes what the C type can hold, or the call fails. An integer that does not fit
its C type (``10**30`` or ``-1`` for a DWORD) is rejected, not wrapped; a float is rounded to float32 as
C's cast rounds it, beyond FLT_MAX to +-inf (a C program cannot pass 1e39 as a FLOAT: its cast makes
inf); what is not a number (a string, a complex number, None, an integer no double can hold) is
rejected. Each coercion raises ``fail(...)`` naming the argument; the D3D method it runs in adds its own
name.
"""

from __future__ import annotations

import numbers
import operator
import struct
from array import array
from collections.abc import Sequence
from typing import Any

import numpy as np

from .interface import fail
from .structs import D3DCOLORVALUE, D3DMATERIAL9, D3DMATRIX, MATRIX_FIELDS, to_matrix_array

DWORD_MAX = 0xFFFFFFFF
INT_MIN, INT_MAX = -(1 << 31), (1 << 31) - 1
# Python and numpy real numbers; complex numbers (numpy's too) are not among them.
_REALS = (int, float, np.integer, np.floating)


# --- integers --------------------------------------------------------------------------------------
def _integer(name: str, value: Any, c_type: str) -> int:
    """``value`` as a plain int, or the failure naming the argument (floats and non-numbers)."""
    if isinstance(value, (float, np.floating)):
        hint = "; pass a float render state as F2DW(value)" if c_type == "DWORD" else ""
        raise fail(f"{name} must be a {c_type}, got the float {value!r}{hint}")
    try:
        return int(operator.index(value))
    except TypeError:
        raise fail(f"{name} must be an integer {c_type}, got {type(value).__name__}") from None


def dword(name: str, value: Any) -> int:
    """A DWORD argument: an integer 0 .. 0xFFFFFFFF (a bool is C's BOOL, 0 or 1)."""
    if type(value) is int and 0 <= value <= DWORD_MAX:
        return value
    if isinstance(value, int) and 0 <= value <= DWORD_MAX:
        return int(value)
    number = _integer(name, value, "DWORD")
    if not 0 <= number <= DWORD_MAX:
        raise fail(f"{name} {number} does not fit a DWORD (0 .. 0xFFFFFFFF)")
    return number


def int32(name: str, value: Any) -> int:
    """A signed INT argument: an integer in -2^31 .. 2^31 - 1."""
    if isinstance(value, bool):
        raise fail(f"{name} must be an INT, got bool")
    number = _integer(name, value, "INT")
    if not INT_MIN <= number <= INT_MAX:
        raise fail(f"{name} {number} does not fit an INT (-2^31 .. 2^31 - 1)")
    return number


def c_bool(name: str, value: Any) -> bool:
    """A BOOL argument: C's BOOL is an INT, so True, False and any INT fit; nonzero is TRUE."""
    if (type(value) is int and INT_MIN <= value <= INT_MAX) or isinstance(value, bool):
        return value != 0
    return int32(name, value) != 0


def uint(name: str, value: Any, negative_wraps: bool = False) -> int:
    """A UINT argument: an integer 0 .. 0xFFFFFFFF.

    ``negative_wraps``: an INT-range negative becomes the UINT C's conversion makes of it (-16 is
    0xFFFFFFF0) instead of failing; Lock's offsets keep that reading (the range check then rejects them).
    """
    if isinstance(value, bool):
        raise fail(f"{name} must be an integer, got bool")
    number = _integer(name, value, "UINT")
    if negative_wraps and INT_MIN <= number < 0:
        return number + (1 << 32)
    if not 0 <= number <= DWORD_MAX:
        raise fail(f"{name} {number} does not fit a UINT (0 .. 0xFFFFFFFF)")
    return number


# --- floats ----------------------------------------------------------------------------------------
def _real(name: str, value: Any) -> float:
    """``value`` as a double that C's float cast rounds next, or the failure naming it."""
    if not isinstance(value, _REALS) and not isinstance(value, numbers.Real):
        raise fail(f"{name} must be a number, got {type(value).__name__}")
    try:
        return float(value)
    except OverflowError:
        bits = int(value).bit_length()
        raise fail(f"{name}, an integer of {bits} bits, is beyond the range of a double") from None


def _c_floats(values: Sequence[Any], name: str, fields: Sequence[str]) -> list[float]:
    """``values`` as C floats (float32, beyond FLT_MAX +-inf); a failure names ``name.field``."""
    return array("f", [_real(f"{name}.{f}", v) for f, v in zip(fields, values, strict=True)]).tolist()


def float32(name: str, value: Any) -> float:
    """A FLOAT argument: a real number (not a bool) rounded to float32 as C's cast rounds it."""
    if isinstance(value, bool):
        raise fail(f"{name} must be a float, got bool")
    return array("f", (_real(name, value),))[0]


def _packed(layout: struct.Struct, values: Sequence[Any], name: str, fields: Sequence[str]) -> bytes:
    """``values`` (the ``fields`` of argument ``name``) packed as C floats. The fast path is struct's; it
    refuses what overflows a float (C makes inf) and non-numbers (C has none), which the slow path rounds
    or rejects by name."""
    try:
        return layout.pack(*values)
    except (OverflowError, struct.error):
        return layout.pack(*_c_floats(values, name, fields))


# --- memory, matrices, structs ---------------------------------------------------------------------
def memory(name: str, data: Any) -> np.ndarray:
    """A ``const void *`` argument: the bytes of a buffer-protocol object or a numpy array."""
    if data is None:
        raise fail(f"{name} is NULL")
    if isinstance(data, np.ndarray):
        return np.ascontiguousarray(data).reshape(-1).view(np.uint8)
    try:
        return np.frombuffer(memoryview(data).cast("B"), dtype=np.uint8)
    except TypeError:
        raise fail(
            f"{name} must be a buffer-protocol object or a numpy array, got {type(data).__name__}"
        ) from None


_matrix_fields = operator.attrgetter(*MATRIX_FIELDS)
_sixteen_floats = struct.Struct("<16f")

MATRIX_MEMO = "_matrix_memo"
"""The ``__dict__`` key under which a D3DMATRIX keeps what ``matrix`` made of it: a struct whose
``__dict__`` holds this key (a D3DXMATRIX) sets it to None whenever a field changes."""


def matrix(name: str, value: Any) -> np.ndarray:
    """A ``const D3DMATRIX *`` argument as a float64 4x4 array holding float32 values.

    The array is read-only and may be shared: the same unchanged D3DXMATRIX gives the same array again
    (it keeps it under ``MATRIX_MEMO``, and a D3DX function that fills one makes it then). Nothing
    writes into it afterwards, so a caller may keep it as it is.
    """
    fields = None
    if isinstance(value, D3DMATRIX):
        fields = value.__dict__
        kept = fields.get(MATRIX_MEMO)
        if kept is not None:
            return kept
        values: Sequence[Any] = _matrix_fields(value)
    elif value is None:
        raise fail(f"{name} is NULL")
    else:
        try:
            values = to_matrix_array(value).ravel().tolist()
        except (TypeError, ValueError) as error:
            raise fail(f"{name}: {error}") from None
    floats = _packed(_sixteen_floats, values, name, MATRIX_FIELDS)
    result = np.ndarray((4, 4), np.float32, floats).astype(np.float64)
    result.setflags(write=False)
    if fields is not None and MATRIX_MEMO in fields:
        fields[MATRIX_MEMO] = result
    return result


def rounded_product(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``a @ b`` of two float64 4x4 arrays holding float32 values, stored as C stores a float: rounded to
    float32, beyond FLT_MAX +-inf, inf * 0 NaN, all without numpy's warnings."""
    with np.errstate(over="ignore", invalid="ignore"):
        return (a @ b).astype(np.float32).astype(np.float64)


def of_type(name: str, value: Any, kind: type) -> Any:
    """A pointer-to-struct argument that must be a ``kind``."""
    if not isinstance(value, kind):
        raise fail(f"{name} must be a {kind.__name__}, got {type(value).__name__}")
    return value


# --- struct copies: what a C struct of floats holds ------------------------------------------------
StructLayout = tuple[type, tuple[str, ...], tuple[str, ...], tuple[tuple[str, Any], ...]]
_layouts: dict[type, StructLayout] = {}
_float_layouts: dict[int, struct.Struct] = {}
_material_floats = struct.Struct("<17f")


def _struct_layout(kind: type) -> StructLayout:
    """(the D3D9 struct type, its float fields, its other plain fields, its nested struct fields)."""
    layout = _layouts.get(kind)
    if layout is None:
        cls = next(c for c in kind.__mro__ if "field_names" in vars(c) and not c.__name__.startswith("D3DX"))
        names = cls.field_names
        floats = tuple(n for n in names if n in cls.float_fields)
        nested = tuple((n, cls.struct_fields[n]) for n in names if n in cls.struct_fields)
        plain = tuple(n for n in names if n not in cls.float_fields and n not in cls.struct_fields)
        layout = _layouts[kind] = (cls, floats, plain, nested)
    return layout


def _floats_layout(count: int) -> struct.Struct:
    layout = _float_layouts.get(count)
    if layout is None:
        layout = _float_layouts[count] = struct.Struct(f"<{count}f")
    return layout


def rounded_copy(value: Any, name: str = "the struct") -> Any:
    """A deep copy with every float field rounded to float32, as the C struct would hold it.

    The copy is of the D3D9 struct type itself (a D3DXCOLOR field becomes a D3DCOLORVALUE), like C's.
    ``name`` names the argument in a failure ("pLight.Range must be a number").
    """
    cls, floats, plain, nested = _struct_layout(type(value))
    result = cls.__new__(cls)
    fields = result.__dict__
    if floats:
        layout = _floats_layout(len(floats))
        values = [getattr(value, field) for field in floats]
        packed = _packed(layout, values, name, floats)
        fields.update(zip(floats, layout.unpack(packed), strict=True))
    for field in plain:
        fields[field] = getattr(value, field)
    for field, _ in nested:
        fields[field] = rounded_copy(getattr(value, field), f"{name}.{field}")
    return result


MATERIAL_COLOURS = ("Diffuse", "Ambient", "Specular", "Emissive")
_MATERIAL_FIELDS = tuple(f"{c}.{v}" for c in MATERIAL_COLOURS for v in "rgba") + ("Power",)


_new_colour = D3DCOLORVALUE.__new__
_new_material = D3DMATERIAL9.__new__


def material_copy(material: D3DMATERIAL9, name: str = "pMaterial") -> D3DMATERIAL9:
    """SetMaterial's copy: ``rounded_copy``'s result, with the 17 floats rounded in one step."""
    d, a, s, e = material.Diffuse, material.Ambient, material.Specular, material.Emissive
    values = (
        d.r, d.g, d.b, d.a, a.r, a.g, a.b, a.a, s.r, s.g, s.b, s.a, e.r, e.g, e.b, e.a, material.Power,
    )  # fmt: skip
    try:
        rounded = _material_floats.unpack(_material_floats.pack(*values))
    except (OverflowError, struct.error):
        rounded = _material_floats.unpack(_packed(_material_floats, values, name, _MATERIAL_FIELDS))
    result = _new_material(D3DMATERIAL9)
    fields = result.__dict__
    for start, colour_name in zip((0, 4, 8, 12), MATERIAL_COLOURS, strict=True):
        colour = _new_colour(D3DCOLORVALUE)
        channels = colour.__dict__
        channels["r"], channels["g"], channels["b"], channels["a"] = rounded[start : start + 4]
        fields[colour_name] = colour
    fields["Power"] = rounded[16]
    return result
