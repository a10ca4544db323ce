"""Python arguments as the C types of D3D9's signatures: DWORD, INT, UINT, vertex memory, float32 structs.

Each coercion raises ``fail(...)`` naming the argument; the D3D method it runs in adds its own name.
"""

from __future__ import annotations

import struct
from typing import Any

import numpy as np

from .interface import fail
from .structs import D3DCOLORVALUE, D3DMATERIAL9, to_matrix_array


def dword(name: str, value: Any) -> int:
    """A DWORD argument: an integer, wrapped to 32 bits as the C cast does."""
    if isinstance(value, float):
        raise fail(
            f"{name} must be a DWORD, got the float {value!r}; pass a float render state as F2DW(value)"
        )
    try:
        return int(value.__index__()) & 0xFFFFFFFF
    except (AttributeError, TypeError):
        raise fail(f"{name} must be an integer DWORD, got {type(value).__name__}") from None


def int32(name: str, value: Any) -> int:
    """A signed INT argument: an integer in -2^31 .. 2^31 - 1."""
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        raise fail(f"{name} must be an INT, got {type(value).__name__}")
    if not -(1 << 31) <= int(value) < 1 << 31:
        raise fail(f"{name} {value} is outside the INT range")
    return int(value)


def uint(name: str, value: Any) -> int:
    """A UINT argument: an integer (a negative one is the huge UINT it would be in C)."""
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        raise fail(f"{name} must be an integer, got {type(value).__name__}")
    return int(value) & 0xFFFFFFFF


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


def matrix(name: str, value: Any) -> np.ndarray:
    """A ``const D3DMATRIX *`` argument as a float64 4x4 array holding float32 values."""
    if value is None:
        raise fail(f"{name} is NULL")
    try:
        array = to_matrix_array(value)
    except (TypeError, ValueError) as error:
        raise fail(f"{name}: {error}") from None
    return array.astype(np.float32).astype(np.float64)


def of_type(name: str, value: Any, kind: type) -> Any:
    """A pointer-to-struct argument that must be a ``kind``."""
    if not isinstance(value, kind):
        raise fail(f"{name} must be a {kind.__name__}, got {type(value).__name__}")
    return value


# --- struct copies: what a C struct of floats holds ------------------------------------------------
StructLayout = tuple[type, tuple[str, ...], tuple[str, ...], tuple[tuple[str, Any], ...]]
_layouts: dict[type, StructLayout] = {}
_four_floats = struct.Struct("<4f")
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


def rounded_copy(value: Any) -> Any:
    """A deep copy with every float field rounded to float32, as the C struct would hold it.

    The copy is of the D3D9 struct type itself (a D3DXCOLOR field becomes a D3DCOLORVALUE), like C's.
    """
    cls, floats, plain, nested = _struct_layout(type(value))
    result = cls.__new__(cls)
    fields = result.__dict__
    if floats:
        values = [getattr(value, name) for name in floats]
        if len(values) == 4:
            rounded = _four_floats.unpack(_four_floats.pack(*values))
        else:
            rounded = tuple(np.array(values, dtype=np.float32).tolist())
        fields.update(zip(floats, rounded, strict=True))
    for name in plain:
        fields[name] = getattr(value, name)
    for name, _ in nested:
        fields[name] = rounded_copy(getattr(value, name))
    return result


MATERIAL_COLOURS = ("Diffuse", "Ambient", "Specular", "Emissive")


def material_copy(material: D3DMATERIAL9) -> D3DMATERIAL9:
    """SetMaterial's copy: ``rounded_copy``'s result, with the 17 floats rounded in one step."""
    colours = (material.Diffuse, material.Ambient, material.Specular, material.Emissive)
    rounded = _material_floats.unpack(
        _material_floats.pack(*[v for c in colours for v in (c.r, c.g, c.b, c.a)], material.Power)
    )
    result = D3DMATERIAL9.__new__(D3DMATERIAL9)
    for index, name in enumerate(MATERIAL_COLOURS):
        colour = D3DCOLORVALUE.__new__(D3DCOLORVALUE)
        colour.__dict__.update(zip("rgba", rounded[4 * index : 4 * index + 4], strict=True))
        result.__dict__[name] = colour
    result.__dict__["Power"] = rounded[16]
    return result
