"""The D3DX9 maths library: vector, colour and matrix types and functions.

Conventions are D3DX's: row vectors (``v' = v * M``), left-handed unless a function
says RH.  Every function takes either the C form, with the output object first
(``D3DXMatrixRotationX(mat, angle)`` fills ``mat`` and returns it), or the Python form
without it (``mat = D3DXMatrixRotationX(angle)`` returns a new object); the number of
arguments decides which.  Results are computed in float64 and each stored component
is then rounded to float32, so they agree with D3DX's single-precision results to
float32 precision.  Constructors store the values they are given unchanged.

The functions are written for per-draw use: the arithmetic runs on Python floats where it is elementwise
(the same IEEE doubles numpy would compute), numpy is called only where its result could differ (dot
products and matrix products go through BLAS, which may fuse multiply-adds; ``np.tan``), and a
D3DXMATRIX keeps the float64 arrays its readers want (see ``D3DXMATRIX``).
"""

import math
import numbers
import operator
import struct
from array import array
from collections.abc import Callable, Iterator, Sequence
from functools import partial
from typing import Any, ClassVar, TypeVar

import numpy as np

from d3d9emu.arguments import MATRIX_MEMO
from d3d9emu.structs import (
    D3DCOLORVALUE,
    D3DMATRIX,
    D3DVECTOR,
    MATRIX_FIELDS,
    Struct,
    d3dstruct,
    to_matrix_array,
)

__all__ = [
    "D3DX_1BYPI",
    "D3DX_PI",
    "D3DXCOLOR",
    "D3DXMATRIX",
    "D3DXMATRIXA16",
    "D3DXVECTOR2",
    "D3DXVECTOR3",
    "D3DXVECTOR4",
    "D3DXColorAdd",
    "D3DXColorLerp",
    "D3DXColorModulate",
    "D3DXColorNegative",
    "D3DXColorScale",
    "D3DXColorSubtract",
    "D3DXMatrixDeterminant",
    "D3DXMatrixIdentity",
    "D3DXMatrixInverse",
    "D3DXMatrixIsIdentity",
    "D3DXMatrixLookAtLH",
    "D3DXMatrixLookAtRH",
    "D3DXMatrixMultiply",
    "D3DXMatrixOrthoLH",
    "D3DXMatrixOrthoOffCenterLH",
    "D3DXMatrixOrthoOffCenterRH",
    "D3DXMatrixOrthoRH",
    "D3DXMatrixPerspectiveFovLH",
    "D3DXMatrixPerspectiveFovRH",
    "D3DXMatrixPerspectiveLH",
    "D3DXMatrixPerspectiveOffCenterLH",
    "D3DXMatrixPerspectiveOffCenterRH",
    "D3DXMatrixPerspectiveRH",
    "D3DXMatrixRotationAxis",
    "D3DXMatrixRotationX",
    "D3DXMatrixRotationY",
    "D3DXMatrixRotationYawPitchRoll",
    "D3DXMatrixRotationZ",
    "D3DXMatrixScaling",
    "D3DXMatrixTranslation",
    "D3DXMatrixTranspose",
    "D3DXToDegree",
    "D3DXToRadian",
    "D3DXVec3Add",
    "D3DXVec3Cross",
    "D3DXVec3Dot",
    "D3DXVec3Length",
    "D3DXVec3LengthSq",
    "D3DXVec3Lerp",
    "D3DXVec3Normalize",
    "D3DXVec3Scale",
    "D3DXVec3Subtract",
    "D3DXVec3Transform",
    "D3DXVec3TransformCoord",
    "D3DXVec3TransformNormal",
    "D3DXVec4Transform",
]

D3DX_PI: float = 3.141592654
D3DX_1BYPI: float = 0.318309886

_V = TypeVar("_V", bound="_Value")
_Compute = Callable[..., Any]


def _ieee() -> np.errstate:
    return np.errstate(divide="ignore", invalid="ignore", over="ignore")


def _f32_list(values: Any) -> list[float]:
    """``values`` (a list, or an array of any shape) rounded to float32, D3DX's FLOAT.

    ``array("f")`` rounds to nearest like numpy's float32 cast, and overflows to inf without a warning.
    """
    if isinstance(values, np.ndarray):
        values = values.ravel().tolist()
    return array("f", values).tolist()


def _f32(x: Any) -> float:
    return array("f", (x,))[0]


def _is_scalar(x: Any) -> bool:
    return isinstance(x, numbers.Real)


def _scalars(*values: Any) -> list[np.float64]:
    return [np.float64(v) for v in values]


def _real(value: Any) -> float:
    """``np.float64(value)`` as a Python float: the same double, which Python's arithmetic keeps."""
    return value if type(value) is float else float(np.float64(value))


def _plain_floats(values: Sequence[Any]) -> list[float] | None:
    """``values`` as the floats the fields' own check would store, when each is a float or an int (the
    common case, taken in one step); None for anything else, which goes through that check."""
    for value in values:
        if type(value) is not float and type(value) is not int:
            return None
    try:
        return [float(value) for value in values]
    except OverflowError:
        return None


def _nan_free(values: Sequence[float]) -> bool:
    """No NaN among ``values`` (or an inf beside a -inf: a false alarm costs only the numpy way).

    The Python-float paths here compute what numpy computed, IEEE operation for IEEE operation, and so
    the same bits, but for which NaN survives where two NaNs meet: numpy's loops and CPython's float
    operations choose differently (CPython not even always alike). A result holding a NaN is computed
    again the numpy way."""
    total = sum(values)
    return total == total


def _quotient(a: float, b: float) -> float:
    """``a / b`` as C divides doubles: by zero it is +-inf, or nan for 0 / 0 (Python raises)."""
    if b:
        return a / b
    with _ieee():
        return float(np.float64(a) / b)


def D3DXToRadian(degree: float) -> float:
    """D3DXToRadian(degree): degrees to radians, ``degree * (D3DX_PI / 180)``."""
    return degree * (D3DX_PI / 180.0)


def D3DXToDegree(radian: float) -> float:
    """D3DXToDegree(radian): radians to degrees, ``radian * (180 / D3DX_PI)``."""
    return radian * (180.0 / D3DX_PI)


# --------------------------------------------------------------------------- the types


def _operator(compute: _Compute, in_place: bool = False) -> Callable[[Any, Any], Any]:
    """An arithmetic operator from ``compute(self, other)``, the float64 result or None (not supported)."""

    def method(self: "_Value", other: Any) -> Any:
        values = compute(self, other)
        if values is None:
            return NotImplemented
        return self._store(self if in_place else None, values)

    return method


def _componentwise(combine: Callable[[Any, Any], Any]) -> _Compute:
    """``combine(mine, theirs)`` component by component on Python floats, or on numpy arrays where that
    gives a NaN (see ``_nan_free``)."""

    def compute(value: "_Value", other: Any) -> Any:
        if not isinstance(other, value._stands_in):
            return None
        mine, theirs = value._components(value), value._components(other)
        result = [combine(a, b) for a, b in zip(mine, theirs, strict=True)]
        if _nan_free(result):
            return result
        return combine(np.array(mine, dtype=np.float64), np.array(theirs, dtype=np.float64))

    return compute


def _scaled(value: "_Value", s: Any) -> Any:
    if not _is_scalar(s):
        return None
    s = float(s)
    components = value._components(value)
    result = [a * s for a in components]
    return result if _nan_free(result) else np.array(components, dtype=np.float64) * s


def _divided(value: "_Value", s: Any) -> Any:
    if not _is_scalar(s):
        return None
    divisor = np.float64(s)
    components = value._components(value)
    if divisor:
        result = [a / float(divisor) for a in components]
        if _nan_free(result):
            return result
    with _ieee():
        return np.array(components, dtype=np.float64) / divisor


_sum = _componentwise(operator.add)
_difference = _componentwise(operator.sub)
_difference_from = _componentwise(lambda mine, theirs: theirs - mine)


class _Value:
    """What the D3DX vector, colour and matrix types share: construction, filling and arithmetic.

    Each type extends a D3D struct (``_stands_in``: D3DVECTOR for D3DXVECTOR3, itself where D3D has none),
    whose instances it reads as its own and fills as an output.  Arithmetic runs in float64 and every
    result is rounded to float32, like D3DX's operators on FLOATs.
    """

    __array_ufunc__ = None  # so that numpy scalars defer to the reflected operators
    field_names: ClassVar[tuple[str, ...]]
    _stands_in: ClassVar[type]
    _all_or_none: ClassVar[bool] = False  # a constructor takes all the numbers or none (D3DXMATRIX)

    def __init_subclass__(cls, **kwargs: Any) -> None:
        super().__init_subclass__(**kwargs)
        if "_stands_in" not in cls.__dict__:
            cls._stands_in = cls

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        names = self.field_names
        if len(args) == len(names) and not kwargs:
            floats = _plain_floats(args)
            if floats is not None:
                self.__dict__.update(zip(names, floats, strict=True))
                return
        if not args:
            self.__dict__.update(dict.fromkeys(names, 0.0))
        elif len(args) == 1 and not _is_scalar(args[0]):
            self.__dict__.update(zip(names, self._read(args[0]), strict=True))
        elif len(args) > len(names) or (self._all_or_none and len(args) < len(names)):
            count = f"{len(names)}" if self._all_or_none else f"at most {len(names)}"
            raise TypeError(
                f"{type(self).__name__}() takes {count} numbers or a {self._kinds()}, got {len(args)}"
            )
        else:
            for name, value in zip(names, args + (0.0,) * (len(names) - len(args)), strict=True):
                setattr(self, name, value)
        for key, value in kwargs.items():
            if key not in names:
                raise TypeError(f"{type(self).__name__}() got an unexpected keyword {key!r}")
            setattr(self, key, value)

    @classmethod
    def _kinds(cls) -> str:
        return " or ".join(dict.fromkeys((cls._stands_in.__name__, cls.__name__)))

    @classmethod
    def _read(cls, value: Any, what: str = "") -> list[float]:
        """The components of ``value``: an instance of the struct this type extends, or as many numbers.

        ``what`` names the argument in the error; the constructor's by default.
        """
        names = cls.field_names
        if isinstance(value, cls._stands_in):
            fields = value.__dict__
            return [fields[name] for name in names]
        if isinstance(value, (Sequence, np.ndarray)) and not isinstance(value, (str, bytes)):
            if len(value) == len(names):
                return [float(v) for v in value]
        what = what or f"{cls.__name__}()"
        raise TypeError(f"{what}: expected a {cls._kinds()} or {len(names)} numbers, got {value!r}")

    @classmethod
    def _components(cls, value: Any) -> Sequence[float]:
        """The fields of ``value``, an instance of the struct this type extends, as they are."""
        fields = value.__dict__
        return [fields[name] for name in cls.field_names]

    @classmethod
    def _array(cls, value: Any, what: str = "argument") -> np.ndarray:
        return np.array(cls._read(value, what), dtype=np.float64)

    @classmethod
    def _store(cls: type[_V], out: Any, values: Any) -> _V:
        """Fill ``out`` (None: a new object) with ``values`` rounded to float32, and return it."""
        if out is None:
            out = cls.__new__(cls)
        elif not isinstance(out, cls._stands_in):
            raise TypeError(f"output must be a {cls._kinds()}, got {type(out).__name__}")
        out.__dict__.update(zip(cls.field_names, _f32_list(values), strict=True))
        return out

    __add__ = __radd__ = _operator(_sum)
    __sub__ = _operator(_difference)
    __rsub__ = _operator(_difference_from)
    __mul__ = __rmul__ = _operator(_scaled)
    __truediv__ = _operator(_divided)
    __iadd__ = _operator(_sum, in_place=True)
    __isub__ = _operator(_difference, in_place=True)
    __imul__ = _operator(_scaled, in_place=True)
    __itruediv__ = _operator(_divided, in_place=True)

    def __neg__(self: _V) -> _V:
        return self._store(None, [-a for a in self._components(self)])

    def __pos__(self: _V) -> _V:
        return self._store(None, self._components(self))

    def __repr__(self) -> str:
        return f"{type(self).__name__}({', '.join(repr(v) for v in self._read(self))})"


class _Indexable:
    """Iteration and indexing over the components, for unpacking ``x, y, z = v``."""

    field_names: ClassVar[tuple[str, ...]]

    def __len__(self) -> int:
        return len(self.field_names)

    def __iter__(self) -> Iterator[float]:
        return iter([getattr(self, n) for n in self.field_names])

    def __getitem__(self, i: int) -> float:
        return getattr(self, self.field_names[operator.index(i)])

    def __setitem__(self, i: int, value: float) -> None:
        setattr(self, self.field_names[operator.index(i)], value)


@d3dstruct
class D3DXVECTOR2(_Value, _Indexable, Struct):
    """D3DXVECTOR2(x, y): a 2D vector."""

    x: float = 0.0
    y: float = 0.0


class D3DXVECTOR3(_Value, _Indexable, D3DVECTOR):
    """D3DXVECTOR3(x, y, z), D3DXVECTOR3(D3DVECTOR) or D3DXVECTOR3((x, y, z)): a 3D vector."""

    _stands_in = D3DVECTOR


@d3dstruct
class D3DXVECTOR4(_Value, _Indexable, Struct):
    """D3DXVECTOR4(x, y, z, w), D3DXVECTOR4(D3DXVECTOR4), D3DXVECTOR4(D3DVECTOR, w)."""

    x: float = 0.0
    y: float = 0.0
    z: float = 0.0
    w: float = 0.0

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        if len(args) == 2 and isinstance(args[0], D3DVECTOR):
            v = args[0]
            args = (v.x, v.y, v.z, args[1])
        super().__init__(*args, **kwargs)


_INV255 = np.float32(1.0) / np.float32(255.0)
_F255 = np.float32(255.0)
_FHALF = np.float32(0.5)


def _channel_to_byte(v: float) -> int:
    f = np.float32(v)
    if f >= 1.0:
        return 0xFF
    if not f > 0.0:
        return 0
    return int(f * _F255 + _FHALF)


class D3DXCOLOR(_Value, D3DCOLORVALUE):
    """D3DXCOLOR(r, g, b, a), D3DXCOLOR(0xAARRGGBB) or D3DXCOLOR(D3DCOLORVALUE).

    ``int(color)`` is the D3DCOLOR DWORD, as D3DX's ``operator DWORD`` computes it.
    """

    _stands_in = D3DCOLORVALUE

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        if len(args) == 1 and not kwargs and not isinstance(args[0], (D3DCOLORVALUE, Sequence, np.ndarray)):
            src = args[0]
            if isinstance(src, (float, np.floating)):
                raise TypeError("D3DXCOLOR() takes four float channels or one integer D3DCOLOR")
            dw = operator.index(src) & 0xFFFFFFFF
            for name, shift in (("r", 16), ("g", 8), ("b", 0), ("a", 24)):
                object.__setattr__(self, name, float(_INV255 * np.float32((dw >> shift) & 0xFF)))
            return
        super().__init__(*args, **kwargs)

    def __int__(self) -> int:
        return (
            (_channel_to_byte(self.a) << 24)
            | (_channel_to_byte(self.r) << 16)
            | (_channel_to_byte(self.g) << 8)
            | _channel_to_byte(self.b)
        )

    __index__ = __int__


# A D3DXMATRIX keeps two read-only float64 4x4 arrays in its __dict__ once they are made: what
# arguments.matrix gives for it (MATRIX_MEMO: SetTransform's float32 values) and what to_matrix_array
# gives (_ARRAY_MEMO: the fields as they are, which the functions here read).
_ARRAY_MEMO = "_array_memo"
_matrix_doubles = struct.Struct("<16d")


def _frozen(floats: Sequence[float]) -> np.ndarray:
    """A float64 4x4 array of 16 floats that nothing can write into (its memory is a bytes object)."""
    return np.ndarray((4, 4), np.float64, _matrix_doubles.pack(*floats))


def _matrix_array(m: Any) -> np.ndarray:
    """``to_matrix_array(m)``; a D3DXMATRIX's is kept (read-only) until one of its fields changes."""
    if not isinstance(m, D3DXMATRIX):
        return to_matrix_array(m)
    fields = m.__dict__
    kept = fields.get(_ARRAY_MEMO)
    if kept is None:
        kept = to_matrix_array(m)
        kept.setflags(write=False)
        if _ARRAY_MEMO in fields:
            fields[_ARRAY_MEMO] = kept
    return kept


def _fill(out: Any, floats: Sequence[float], kept: np.ndarray) -> None:
    """Fill the D3DMATRIX ``out`` with 16 float32 values; ``kept``, their frozen array, is what both
    memos of a D3DXMATRIX hold then (the fields are float32, so matrix() would give the same)."""
    fields = out.__dict__
    fields.update(zip(MATRIX_FIELDS, floats, strict=True))
    if isinstance(out, D3DXMATRIX):
        fields[MATRIX_MEMO] = fields[_ARRAY_MEMO] = kept


def _filled_translation(out: Any, x: float, y: float, z: float) -> Any:
    """``_store_rounded`` of a translation by float32 x, y, z, from templates."""
    kept = np.ndarray((4, 4), np.float64, _IDENTITY_ROWS_1_TO_3_BYTES + _xyz1_doubles.pack(x, y, z, 1.0))
    if out is None:
        out = D3DXMATRIX.__new__(D3DXMATRIX)
    elif not isinstance(out, D3DMATRIX):
        raise TypeError(f"output must be a {D3DXMATRIX._kinds()}, got {type(out).__name__}")
    fields = out.__dict__
    fields.update(_IDENTITY_ROWS_1_TO_3_FIELDS)
    fields["_41"], fields["_42"], fields["_43"], fields["_44"] = x, y, z, 1.0
    if isinstance(out, D3DXMATRIX):
        fields[MATRIX_MEMO] = fields[_ARRAY_MEMO] = kept
    return out


def _matrix_product(value: Any, other: Any) -> np.ndarray | None:
    return _matrix_array(value) @ _matrix_array(other) if isinstance(other, D3DMATRIX) else None


def _matrix_product_from(value: Any, other: Any) -> np.ndarray | None:
    return _matrix_array(other) @ _matrix_array(value) if isinstance(other, D3DMATRIX) else None


# A matrix's arithmetic stays numpy's on the kept arrays: its loops over 16 doubles keep another NaN than
# Python's arithmetic does where both operands are NaN.
def _on_arrays(combine: Callable[[np.ndarray, np.ndarray], np.ndarray]) -> _Compute:
    def compute(value: Any, other: Any) -> np.ndarray | None:
        if not isinstance(other, D3DMATRIX):
            return None
        return combine(_matrix_array(value), _matrix_array(other))

    return compute


def _matrix_scaled(value: Any, s: Any) -> np.ndarray | None:
    return _matrix_array(value) * float(s) if _is_scalar(s) else None


def _matrix_divided(value: Any, s: Any) -> np.ndarray | None:
    if not _is_scalar(s):
        return None
    with _ieee():
        return _matrix_array(value) / np.float64(s)


def _product(value: Any, other: Any) -> np.ndarray | None:
    return _matrix_scaled(value, other) if _is_scalar(other) else _matrix_product(value, other)


def _product_from(value: Any, other: Any) -> np.ndarray | None:
    return _matrix_scaled(value, other) if _is_scalar(other) else _matrix_product_from(value, other)


_matrix_sum = _on_arrays(operator.add)
_matrix_difference = _on_arrays(operator.sub)
_matrix_difference_from = _on_arrays(lambda mine, theirs: theirs - mine)


class D3DXMATRIX(_Value, D3DMATRIX):
    """D3DXMATRIX(), D3DXMATRIX(16 floats), D3DXMATRIX(D3DMATRIX) or D3DXMATRIX(4x4 array).

    ``a * b`` is the matrix product (apply ``a`` then ``b`` to row vectors);
    ``mat * s`` scales; ``mat[i, j]`` and ``mat(i, j)`` read an entry.

    It keeps the float64 arrays that SetTransform and the D3DX functions read (the D3DX functions that
    fill it make them with the values); every write of a field (by name, by index, through ``m``) drops
    them, and so does ZeroMemory, which copies a fresh matrix's ``__dict__``. A field written past
    ``__setattr__`` (``object.__setattr__``, one ``__dict__`` key) is not seen.
    """

    _stands_in = D3DMATRIX
    _all_or_none = True
    __repr__ = D3DMATRIX.__repr__

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        fields = self.__dict__
        if kwargs:
            super().__init__(*args, **kwargs)
            fields[MATRIX_MEMO] = fields[_ARRAY_MEMO] = None
        elif not args:
            fields.update(_ZERO_FIELDS)
            fields[MATRIX_MEMO] = fields[_ARRAY_MEMO] = _FROZEN_ZERO
        elif len(args) == 1 and not _is_scalar(args[0]):
            kept = to_matrix_array(args[0])
            kept.setflags(write=False)
            fields.update(zip(MATRIX_FIELDS, kept.ravel().tolist(), strict=True))
            fields[MATRIX_MEMO], fields[_ARRAY_MEMO] = None, kept
        else:
            floats = _plain_floats(args) if len(args) == 16 else None
            if floats is None:
                super().__init__(*args)
            else:
                fields.update(zip(MATRIX_FIELDS, floats, strict=True))
            fields[MATRIX_MEMO] = fields[_ARRAY_MEMO] = None

    def __setattr__(self, name: str, value: Any) -> None:
        Struct.__setattr__(self, name, value)
        fields = self.__dict__
        fields[MATRIX_MEMO] = fields[_ARRAY_MEMO] = None

    def __getstate__(self) -> dict[str, Any]:
        # a deep copy or a pickle makes the arrays again (a deep copy of one would be writable)
        return {**self.__dict__, MATRIX_MEMO: None, _ARRAY_MEMO: None}

    @classmethod
    def _read(cls, value: Any, what: str = "") -> list[float]:
        return to_matrix_array(value).ravel().tolist()

    @classmethod
    def _array(cls, value: Any, what: str = "argument") -> np.ndarray:
        return _matrix_array(value)

    @classmethod
    def _store(cls: type[_V], out: Any, values: Any) -> _V:
        if out is None:
            out = cls.__new__(cls)
        elif not isinstance(out, D3DMATRIX):
            raise TypeError(f"output must be a {cls._kinds()}, got {type(out).__name__}")
        floats = _f32_list(values)
        _fill(out, floats, _frozen(floats))
        return out

    @classmethod
    def _store_rounded(cls, out: Any, floats: list[float]) -> "D3DXMATRIX":
        """``_store`` of 16 values that are float32 already."""
        if out is None:
            out = cls.__new__(cls)
        elif not isinstance(out, D3DMATRIX):
            raise TypeError(f"output must be a {cls._kinds()}, got {type(out).__name__}")
        _fill(out, floats, _frozen(floats))
        return out

    __add__ = __radd__ = _operator(_matrix_sum)
    __sub__ = _operator(_matrix_difference)
    __rsub__ = _operator(_matrix_difference_from)
    __truediv__ = _operator(_matrix_divided)
    __iadd__ = _operator(_matrix_sum, in_place=True)
    __isub__ = _operator(_matrix_difference, in_place=True)
    __itruediv__ = _operator(_matrix_divided, in_place=True)
    __mul__ = _operator(_product)
    __rmul__ = _operator(_product_from)
    __imul__ = _operator(_product, in_place=True)
    __matmul__ = _operator(_matrix_product)
    __rmatmul__ = _operator(_matrix_product_from)

    def __neg__(self) -> "D3DXMATRIX":
        return self._store(None, -_matrix_array(self))

    def __pos__(self) -> "D3DXMATRIX":
        return self._store(None, _matrix_array(self))

    @staticmethod
    def _name(index: Any) -> str:
        if not (isinstance(index, tuple) and len(index) == 2):
            raise TypeError("D3DXMATRIX indices are pairs: mat[row, col]")
        i, j = (operator.index(k) for k in index)
        if not (0 <= i < 4 and 0 <= j < 4):
            raise IndexError("D3DXMATRIX index out of range")
        return MATRIX_FIELDS[4 * i + j]

    def __getitem__(self, index: tuple[int, int]) -> float:
        return getattr(self, self._name(index))

    def __setitem__(self, index: tuple[int, int], value: float) -> None:
        setattr(self, self._name(index), value)

    def __call__(self, row: int, col: int) -> float:
        return self[row, col]


_ZERO_FIELDS = dict.fromkeys(MATRIX_FIELDS, 0.0)
_FROZEN_ZERO = _frozen([0.0] * 16)

# d3dx9math.h: D3DXMATRIXA16 is a D3DXMATRIX that the compiler aligns to 16 bytes (for SSE); Python objects
# have no alignment, so it is the same type and every D3DX function fills or returns one.
D3DXMATRIXA16 = D3DXMATRIX


def matrix_from_array(a: Any) -> D3DXMATRIX:
    """A D3DXMATRIX holding the values of a 4x4 (or flat 16) array, stored as given."""
    return D3DXMATRIX(to_matrix_array(a))


# --------------------------------------------------------------------------- how the functions are made


def _split(name: str, args: tuple[Any, ...], n: int) -> tuple[Any, tuple[Any, ...]]:
    if len(args) == n:
        return None, args
    if len(args) == n + 1:
        return args[0], args[1:]
    raise TypeError(f"{name}() takes {n} arguments, or {n + 1} with the output object first; got {len(args)}")


def _d3dx_function(name: str, doc: str | None, result: type[_Value], compute: _Compute, arity: int,
                   ieee: bool = False, rounded: bool = False) -> Callable[..., Any]:  # fmt: skip
    """A D3DX function in both forms: C (the output object first, filled and returned) and Python (a new
    ``result``).  ``compute`` maps the inputs to float64 values; ``ieee``: let them overflow to inf and
    divide to inf or nan silently, as the C code does; ``rounded``: ``compute`` gives the 16 float32
    values of a matrix itself."""
    store = D3DXMATRIX._store_rounded if rounded else result._store

    def function(*args: Any) -> Any:
        out, inputs = _split(name, args, arity)
        if not ieee:
            return store(out, compute(*inputs))
        with _ieee():
            return store(out, compute(*inputs))

    function.__name__ = function.__qualname__ = name
    function.__doc__ = doc
    return function


def _fills(
    result: type[_Value], ieee: bool = False, rounded: bool = False
) -> Callable[[_Compute], Callable[..., Any]]:
    """Make ``compute(*inputs) -> values`` the D3DX function of its name, filling a ``result``."""

    def decorate(compute: _Compute) -> Callable[..., Any]:
        arity = compute.__code__.co_argcount
        return _d3dx_function(compute.__name__, compute.__doc__, result, compute, arity, ieee, rounded)

    return decorate


def _vector_and_colour(operation: str, params: str, compute: _Compute) -> tuple[Callable[..., Any], ...]:
    """D3DXVec3<operation> and D3DXColor<operation>: one component-wise definition for both types.

    ``compute(read, *inputs)`` gets ``read``, which turns an input into its float64 components.
    """
    functions = []
    for result, family, pointer in ((D3DXVECTOR3, "Vec3", "pV"), (D3DXCOLOR, "Color", "pC")):
        name, c_type = f"D3DX{family}{operation}", result.__name__
        doc = f"{c_type}* {name}({c_type} *pOut, {params.format(T=c_type, p=pointer)})"
        arity = compute.__code__.co_argcount - 1
        functions.append(_d3dx_function(name, doc, result, partial(compute, result._array), arity))
    return tuple(functions)


def _both_handed(
    kind: str, params: str, build: _Compute, ieee: bool = True
) -> tuple[Callable[..., Any], ...]:
    """D3DXMatrix<kind>LH and D3DXMatrix<kind>RH from one ``build(right_handed, *inputs)``; ``ieee`` as
    for ``_d3dx_function`` (a build on Python floats that divides with ``_quotient`` needs none)."""
    functions = []
    for hand, right_handed in (("LH", False), ("RH", True)):
        name = f"D3DXMatrix{kind}{hand}"
        doc = f"D3DXMATRIX* {name}(D3DXMATRIX *pOut, {params})"
        arity = build.__code__.co_argcount - 1
        functions.append(
            _d3dx_function(name, doc, D3DXMATRIX, partial(build, right_handed), arity, ieee=ieee)
        )
    return tuple(functions)


def _vec3(v: Any, what: str = "vector") -> np.ndarray:
    return D3DXVECTOR3._array(v, what)


def _vec4(v: Any, what: str = "vector") -> np.ndarray:
    return D3DXVECTOR4._array(v, what)


def _normalized(v: np.ndarray) -> np.ndarray:
    n = math.sqrt(float(v @ v))
    return np.zeros(3) if n == 0.0 else v / n


# The same three on Python floats, for LookAt; the dot products stay numpy's (its BLAS may fuse a multiply
# and an add, which Python's arithmetic cannot).
def _normalized3(v: Sequence[float]) -> tuple[float, float, float]:
    a = np.array(v, dtype=np.float64)
    n = math.sqrt(float(a @ a))
    if n == 0.0:
        return (0.0, 0.0, 0.0)
    x, y, z = v
    return (x / n, y / n, z / n)


def _cross(a: Sequence[float], b: Sequence[float]) -> tuple[float, float, float]:
    """np.cross of two 3-vectors, operation for operation (a product each, then the difference)."""
    a0, a1, a2 = a
    b0, b1, b2 = b
    return (a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0)


def _dot(a: Sequence[float], b: np.ndarray) -> float:
    return float(np.array(a, dtype=np.float64) @ b)


# --------------------------------------------------------------------------- vectors


def D3DXVec3Length(*args: Any) -> float:
    """FLOAT D3DXVec3Length(CONST D3DXVECTOR3 *pV)"""
    (v,) = args
    a = _vec3(v)
    return _f32(math.sqrt(float(a @ a)))


def D3DXVec3LengthSq(*args: Any) -> float:
    """FLOAT D3DXVec3LengthSq(CONST D3DXVECTOR3 *pV)"""
    (v,) = args
    a = _vec3(v)
    return _f32(float(a @ a))


def D3DXVec3Dot(*args: Any) -> float:
    """FLOAT D3DXVec3Dot(CONST D3DXVECTOR3 *pV1, CONST D3DXVECTOR3 *pV2)"""
    a, b = args
    return _f32(float(_vec3(a) @ _vec3(b)))


@_fills(D3DXVECTOR3, ieee=True)
def D3DXVec3Normalize(v: Any) -> np.ndarray:
    """D3DXVECTOR3* D3DXVec3Normalize(D3DXVECTOR3 *pOut, CONST D3DXVECTOR3 *pV)

    A zero vector normalises to zero.
    """
    return _normalized(_vec3(v))


@_fills(D3DXVECTOR3)
def D3DXVec3Cross(a: Any, b: Any) -> np.ndarray:
    """D3DXVECTOR3* D3DXVec3Cross(D3DXVECTOR3 *pOut, CONST D3DXVECTOR3 *pV1, CONST D3DXVECTOR3 *pV2)"""
    a, b = D3DXVECTOR3._read(a, "vector"), D3DXVECTOR3._read(b, "vector")
    result = _cross(a, b)
    return (
        result
        if _nan_free(result)
        else np.cross(np.array(a, dtype=np.float64), np.array(b, dtype=np.float64))
    )


D3DXVec3Add, D3DXColorAdd = _vector_and_colour(
    "Add", "CONST {T} *{p}1, CONST {T} *{p}2", lambda read, a, b: read(a) + read(b)
)
D3DXVec3Subtract, D3DXColorSubtract = _vector_and_colour(
    "Subtract", "CONST {T} *{p}1, CONST {T} *{p}2", lambda read, a, b: read(a) - read(b)
)
D3DXVec3Scale, D3DXColorScale = _vector_and_colour(
    "Scale", "CONST {T} *{p}, FLOAT s", lambda read, v, s: read(v) * float(s)
)
D3DXVec3Lerp, D3DXColorLerp = _vector_and_colour(
    "Lerp",
    "CONST {T} *{p}1, CONST {T} *{p}2, FLOAT s",
    lambda read, a, b, s: (1.0 - float(s)) * read(a) + float(s) * read(b),
)


@_fills(D3DXVECTOR3, ieee=True)
def D3DXVec3TransformCoord(v: Any, m: Any) -> np.ndarray:
    """D3DXVECTOR3* D3DXVec3TransformCoord(D3DXVECTOR3 *pOut, CONST D3DXVECTOR3 *pV, CONST D3DXMATRIX *pM)

    Transforms (x, y, z, 1) and divides the result by its w.
    """
    r = np.append(_vec3(v), 1.0) @ _matrix_array(m)
    return r[:3] / r[3]


@_fills(D3DXVECTOR3)
def D3DXVec3TransformNormal(v: Any, m: Any) -> np.ndarray:
    """D3DXVECTOR3* D3DXVec3TransformNormal(D3DXVECTOR3 *pOut, CONST D3DXVECTOR3 *pV, CONST D3DXMATRIX *pM)

    Transforms (x, y, z, 0): the translation row is ignored.
    """
    return _vec3(v) @ _matrix_array(m)[:3, :3]


@_fills(D3DXVECTOR4)
def D3DXVec3Transform(v: Any, m: Any) -> np.ndarray:
    """D3DXVECTOR4* D3DXVec3Transform(D3DXVECTOR4 *pOut, CONST D3DXVECTOR3 *pV, CONST D3DXMATRIX *pM)

    Transforms (x, y, z, 1) and returns the 4D result without dividing.
    """
    return np.append(_vec3(v), 1.0) @ _matrix_array(m)


@_fills(D3DXVECTOR4)
def D3DXVec4Transform(v: Any, m: Any) -> np.ndarray:
    """D3DXVECTOR4* D3DXVec4Transform(D3DXVECTOR4 *pOut, CONST D3DXVECTOR4 *pV, CONST D3DXMATRIX *pM)"""
    return _vec4(v) @ _matrix_array(m)


# --------------------------------------------------------------------------- matrices

_IDENTITY = np.eye(4).ravel().tolist()


@_fills(D3DXMATRIX, rounded=True)
def D3DXMatrixIdentity() -> list[float]:
    """D3DXMATRIX* D3DXMatrixIdentity(D3DXMATRIX *pOut)"""
    return _IDENTITY


def D3DXMatrixIsIdentity(*args: Any) -> bool:
    """BOOL D3DXMatrixIsIdentity(CONST D3DXMATRIX *pM): exact comparison with the identity."""
    (m,) = args
    return _matrix_array(m).ravel().tolist() == _IDENTITY


@_fills(D3DXMATRIX)
def D3DXMatrixMultiply(a: Any, b: Any) -> np.ndarray:
    """D3DXMATRIX* D3DXMatrixMultiply(D3DXMATRIX *pOut, CONST D3DXMATRIX *pM1, CONST D3DXMATRIX *pM2)

    The product M1 * M2: a row vector is transformed by M1 first, then by M2.
    """
    return _matrix_array(a) @ _matrix_array(b)


@_fills(D3DXMATRIX)
def D3DXMatrixTranspose(m: Any) -> np.ndarray:
    """D3DXMATRIX* D3DXMatrixTranspose(D3DXMATRIX *pOut, CONST D3DXMATRIX *pM)"""
    return _matrix_array(m).T


_PAIRS = ((0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3))


def _pair_minors(top: list[float], bottom: list[float]) -> list[float]:
    """The 2x2 determinants of two rows over each pair of columns, in ``_PAIRS`` order."""
    return [top[i] * bottom[j] - bottom[i] * top[j] for i, j in _PAIRS]


def _adjugate_and_det(m: np.ndarray) -> tuple[list[list[float]], float]:
    """Cofactor-based 4x4 inverse pieces, exact for small integer matrices (no LU round-off)."""
    rows = m.tolist()
    (a00, a01, a02, a03), (a10, a11, a12, a13), (a20, a21, a22, a23), (a30, a31, a32, a33) = rows
    s0, s1, s2, s3, s4, s5 = _pair_minors(rows[0], rows[1])
    c0, c1, c2, c3, c4, c5 = _pair_minors(rows[2], rows[3])
    det = s0 * c5 - s1 * c4 + s2 * c3 + s3 * c2 - s4 * c1 + s5 * c0
    adj = [
        [a11 * c5 - a12 * c4 + a13 * c3, -a01 * c5 + a02 * c4 - a03 * c3,
         a31 * s5 - a32 * s4 + a33 * s3, -a21 * s5 + a22 * s4 - a23 * s3],
        [-a10 * c5 + a12 * c2 - a13 * c1, a00 * c5 - a02 * c2 + a03 * c1,
         -a30 * s5 + a32 * s2 - a33 * s1, a20 * s5 - a22 * s2 + a23 * s1],
        [a10 * c4 - a11 * c2 + a13 * c0, -a00 * c4 + a01 * c2 - a03 * c0,
         a30 * s4 - a31 * s2 + a33 * s0, -a20 * s4 + a21 * s2 - a23 * s0],
        [-a10 * c3 + a11 * c1 - a12 * c0, a00 * c3 - a01 * c1 + a02 * c0,
         -a30 * s3 + a31 * s1 - a32 * s0, a20 * s3 - a21 * s1 + a22 * s0],
    ]  # fmt: skip
    return adj, det


def D3DXMatrixDeterminant(*args: Any) -> float:
    """FLOAT D3DXMatrixDeterminant(CONST D3DXMATRIX *pM)"""
    (m,) = args
    with _ieee():
        return _f32(_adjugate_and_det(_matrix_array(m))[1])


def D3DXMatrixInverse(*args: Any) -> D3DXMATRIX | None:
    """D3DXMATRIX* D3DXMatrixInverse(D3DXMATRIX *pOut, FLOAT *pDeterminant, CONST D3DXMATRIX *pM)

    Python form: ``D3DXMatrixInverse(m)``.  Returns None (the C NULL) when the
    determinant is zero, leaving the output and pDeterminant untouched.
    pDeterminant is None or a one-element list that receives the determinant.
    """
    if len(args) == 1:
        out, det_out, m = None, None, args[0]
    elif len(args) == 3:
        out, det_out, m = args
    else:
        raise TypeError(
            f"D3DXMatrixInverse() takes (pOut, pDeterminant, pM) or (pM); got {len(args)} arguments"
        )
    with _ieee():
        adj, det = _adjugate_and_det(_matrix_array(m))
        det32 = _f32(det)
        if det32 == 0.0 or math.isnan(det32):
            return None
        if det_out is not None:
            if isinstance(det_out, list) and not det_out:
                det_out.append(det32)
            else:
                det_out[0] = det32
        return D3DXMATRIX._store(out, np.array(adj, dtype=np.float64) / np.float64(det))


_IDENTITY_ROWS_1_TO_3_FIELDS = dict(zip(MATRIX_FIELDS[:12], _IDENTITY[:12], strict=True))
_IDENTITY_ROWS_1_TO_3_BYTES = _matrix_doubles.pack(*_IDENTITY)[:96]
_xyz1_doubles = struct.Struct("<4d")


def D3DXMatrixTranslation(*args: Any) -> Any:
    """D3DXMATRIX* D3DXMatrixTranslation(D3DXMATRIX *pOut, FLOAT x, FLOAT y, FLOAT z)"""
    out, (x, y, z) = _split("D3DXMatrixTranslation", args, 3)
    x, y, z = array("f", (float(x), float(y), float(z)))
    return _filled_translation(out, x, y, z)


@_fills(D3DXMATRIX)
def D3DXMatrixScaling(sx: Any, sy: Any, sz: Any) -> list[float]:
    """D3DXMATRIX* D3DXMatrixScaling(D3DXMATRIX *pOut, FLOAT sx, FLOAT sy, FLOAT sz)"""
    sx, sy, sz = float(sx), float(sy), float(sz)
    return [sx, 0.0, 0.0, 0.0, 0.0, sy, 0.0, 0.0, 0.0, 0.0, sz, 0.0, 0.0, 0.0, 0.0, 1.0]


def _rotation_entries(axis: int, c: float, s: float, minus_s: float) -> list[float]:
    """The entries of the rotation with cosine ``c``, sine ``s`` about the x (0), y (1) or z (2) axis."""
    i, j = (axis + 1) % 3, (axis + 2) % 3
    r = _IDENTITY.copy()
    r[5 * i], r[4 * i + j], r[4 * j + i], r[5 * j] = c, s, minus_s, c
    return r


def _rotation(axis: int, angle: Any) -> np.ndarray:
    """The rotation by ``angle`` about the x (0), y (1) or z (2) axis, clockwise looking down the axis."""
    c, s = math.cos(float(angle)), math.sin(float(angle))
    return np.array(_rotation_entries(axis, c, s, -s)).reshape(4, 4)


def _rotation_rounded(axis: int, angle: Any) -> list[float]:
    """``_rotation``'s entries rounded to float32 (only c, s and -s need it)."""
    c, s = math.cos(float(angle)), math.sin(float(angle))
    return _rotation_entries(axis, *array("f", (c, s, -s)))


def _rotation_about(axis: int) -> Callable[..., Any]:
    name = f"D3DXMatrixRotation{'XYZ'[axis]}"
    doc = f"D3DXMATRIX* {name}(D3DXMATRIX *pOut, FLOAT Angle)"
    return _d3dx_function(name, doc, D3DXMATRIX, partial(_rotation_rounded, axis), 1, rounded=True)


D3DXMatrixRotationX, D3DXMatrixRotationY, D3DXMatrixRotationZ = (_rotation_about(axis) for axis in range(3))


@_fills(D3DXMATRIX)
def D3DXMatrixRotationAxis(axis: Any, angle: Any) -> np.ndarray:
    """D3DXMATRIX* D3DXMatrixRotationAxis(D3DXMATRIX *pOut, CONST D3DXVECTOR3 *pV, FLOAT Angle)

    The axis is normalised first.
    """
    x, y, z = _normalized(_vec3(axis, "axis")).tolist()
    c, s = math.cos(float(angle)), math.sin(float(angle))
    t = 1.0 - c
    return np.array(
        [
            [t * x * x + c, t * x * y + s * z, t * x * z - s * y, 0.0],
            [t * x * y - s * z, t * y * y + c, t * y * z + s * x, 0.0],
            [t * x * z + s * y, t * y * z - s * x, t * z * z + c, 0.0],
            [0.0, 0.0, 0.0, 1.0],
        ]
    )


@_fills(D3DXMATRIX)
def D3DXMatrixRotationYawPitchRoll(yaw: Any, pitch: Any, roll: Any) -> np.ndarray:
    """D3DXMATRIX* D3DXMatrixRotationYawPitchRoll(D3DXMATRIX *pOut, FLOAT Yaw, FLOAT Pitch, FLOAT Roll)

    Roll about z first, then pitch about x, then yaw about y: Rz * Rx * Ry.
    """
    return _rotation(2, roll) @ _rotation(0, pitch) @ _rotation(1, yaw)


def _look_at(right_handed: bool, eye: Any, at: Any, up: Any) -> Any:
    e, a, u = D3DXVECTOR3._read(eye, "eye"), D3DXVECTOR3._read(at, "at"), D3DXVECTOR3._read(up, "up")
    if right_handed:
        zaxis = _normalized3([e[0] - a[0], e[1] - a[1], e[2] - a[2]])
    else:
        zaxis = _normalized3([a[0] - e[0], a[1] - e[1], a[2] - e[2]])
    xaxis = _normalized3(_cross(u, zaxis))
    yaxis = _cross(zaxis, xaxis)
    eye_array = np.array(e, dtype=np.float64)
    result = [
        xaxis[0], yaxis[0], zaxis[0], 0.0,
        xaxis[1], yaxis[1], zaxis[1], 0.0,
        xaxis[2], yaxis[2], zaxis[2], 0.0,
        -_dot(xaxis, eye_array), -_dot(yaxis, eye_array), -_dot(zaxis, eye_array), 1.0,
    ]  # fmt: skip
    if _nan_free(result):
        return result
    return _look_at_arrays(
        right_handed, eye_array, np.array(a, dtype=np.float64), np.array(u, dtype=np.float64)
    )


def _look_at_arrays(right_handed: bool, e: np.ndarray, a: np.ndarray, u: np.ndarray) -> np.ndarray:
    zaxis = _normalized(e - a if right_handed else a - e)
    xaxis = _normalized(np.cross(u, zaxis))
    yaxis = np.cross(zaxis, xaxis)
    r = np.eye(4)
    r[:3, 0], r[:3, 1], r[:3, 2] = xaxis, yaxis, zaxis
    r[3, :3] = (-(xaxis @ e), -(yaxis @ e), -(zaxis @ e))
    return r


def _perspective(scale: tuple[Any, Any], shift: tuple[Any, Any], depth: tuple[Any, Any, Any]) -> list[Any]:
    """A perspective projection: x and y ``scale`` and ``shift`` (off-centre), ``depth`` = (z scale,
    w = +-z, z offset)."""
    (sx, sy), (dx, dy), (z_scale, w, z_offset) = scale, shift, depth
    return [sx, 0.0, 0.0, 0.0, 0.0, sy, 0.0, 0.0, dx, dy, z_scale, w, 0.0, 0.0, z_offset, 0.0]


def _perspective_depth(right_handed: bool, zn: np.float64, zf: np.float64) -> tuple[Any, Any, Any]:
    if right_handed:
        return zf / (zn - zf), -1.0, zn * zf / (zn - zf)
    return zf / (zf - zn), 1.0, zn * zf / (zn - zf)


def _perspective_fov(right_handed: bool, fovy: Any, aspect: Any, zn: Any, zf: Any) -> list[Any]:
    fovy, aspect, zn, zf = _real(fovy), _real(aspect), _real(zn), _real(zf)
    if math.isfinite(fovy):  # np.tan warns of inf
        result = _perspective_fov_of(right_handed, fovy, aspect, zn, zf)
        if _nan_free(result):
            return result
    with _ieee():
        return _perspective_fov_of(right_handed, *_scalars(fovy, aspect, zn, zf))


def _perspective_fov_of(right_handed: bool, fovy: Any, aspect: Any, zn: Any, zf: Any) -> list[Any]:
    """The FOV projection of Python floats or numpy scalars (``np.tan`` is not always the C library's)."""
    ys = _quotient(1.0, float(np.tan(fovy / 2.0)))
    if right_handed:
        depth = (_quotient(zf, zn - zf), -1.0, _quotient(zn * zf, zn - zf))
    else:  # the offset as D3DX documents it for FovLH: -zn*zf/(zf-zn), another sign of inf when zn == zf
        depth = (_quotient(zf, zf - zn), 1.0, _quotient(-zn * zf, zf - zn))
    return _perspective((_quotient(ys, aspect), ys), (0.0, 0.0), depth)


def _perspective_size(right_handed: bool, w: Any, h: Any, zn: Any, zf: Any) -> np.ndarray:
    w, h, zn, zf = _scalars(w, h, zn, zf)
    return _perspective((2.0 * zn / w, 2.0 * zn / h), (0.0, 0.0), _perspective_depth(right_handed, zn, zf))


def _perspective_off_center(
    right_handed: bool, left: Any, right: Any, bottom: Any, top: Any, zn: Any, zf: Any
) -> np.ndarray:
    lo, hi, b, t, zn, zf = _scalars(left, right, bottom, top, zn, zf)
    shift = (
        ((lo + hi) / (hi - lo), (t + b) / (t - b))
        if right_handed
        else ((lo + hi) / (lo - hi), (t + b) / (b - t))
    )
    return _perspective(
        (2.0 * zn / (hi - lo), 2.0 * zn / (t - b)), shift, _perspective_depth(right_handed, zn, zf)
    )


def _orthographic(
    right_handed: bool, scale: tuple[Any, Any], shift: tuple[Any, Any], zn: Any, zf: Any
) -> np.ndarray:
    r = np.eye(4)
    r[0, 0], r[1, 1] = scale
    r[2, 2] = 1.0 / (zn - zf) if right_handed else 1.0 / (zf - zn)
    r[3, :3] = (*shift, zn / (zn - zf))
    return r


def _ortho_size(right_handed: bool, w: Any, h: Any, zn: Any, zf: Any) -> np.ndarray:
    w, h, zn, zf = _scalars(w, h, zn, zf)
    return _orthographic(right_handed, (2.0 / w, 2.0 / h), (0.0, 0.0), zn, zf)


def _ortho_off_center(
    right_handed: bool, left: Any, right: Any, bottom: Any, top: Any, zn: Any, zf: Any
) -> np.ndarray:
    lo, hi, b, t, zn, zf = _scalars(left, right, bottom, top, zn, zf)
    shift = ((lo + hi) / (lo - hi), (t + b) / (b - t))
    return _orthographic(right_handed, (2.0 / (hi - lo), 2.0 / (t - b)), shift, zn, zf)


_EYE_AT_UP = "CONST D3DXVECTOR3 *pEye, CONST D3DXVECTOR3 *pAt, CONST D3DXVECTOR3 *pUp"
_SIZE = "FLOAT w, FLOAT h, FLOAT zn, FLOAT zf"
_BOUNDS = "FLOAT l, FLOAT r, FLOAT b, FLOAT t, FLOAT zn, FLOAT zf"
D3DXMatrixLookAtLH, D3DXMatrixLookAtRH = _both_handed("LookAt", _EYE_AT_UP, _look_at)
D3DXMatrixPerspectiveFovLH, D3DXMatrixPerspectiveFovRH = _both_handed(
    "PerspectiveFov", "FLOAT fovy, FLOAT Aspect, FLOAT zn, FLOAT zf", _perspective_fov, ieee=False
)
D3DXMatrixPerspectiveLH, D3DXMatrixPerspectiveRH = _both_handed("Perspective", _SIZE, _perspective_size)
D3DXMatrixPerspectiveOffCenterLH, D3DXMatrixPerspectiveOffCenterRH = _both_handed(
    "PerspectiveOffCenter", _BOUNDS, _perspective_off_center
)
D3DXMatrixOrthoLH, D3DXMatrixOrthoRH = _both_handed("Ortho", _SIZE, _ortho_size)
D3DXMatrixOrthoOffCenterLH, D3DXMatrixOrthoOffCenterRH = _both_handed(
    "OrthoOffCenter", _BOUNDS, _ortho_off_center
)


# --------------------------------------------------------------------------- colours


def _colour(c: Any, what: str = "color") -> np.ndarray:
    return D3DXCOLOR._array(c, what)


@_fills(D3DXCOLOR)
def D3DXColorModulate(a: Any, b: Any) -> np.ndarray:
    """D3DXCOLOR* D3DXColorModulate(D3DXCOLOR *pOut, CONST D3DXCOLOR *pC1, CONST D3DXCOLOR *pC2)"""
    return _colour(a) * _colour(b)


@_fills(D3DXCOLOR)
def D3DXColorNegative(c: Any) -> np.ndarray:
    """D3DXCOLOR* D3DXColorNegative(D3DXCOLOR *pOut, CONST D3DXCOLOR *pC): 1 - r, g, b; alpha kept."""
    v = _colour(c)
    v[:3] = 1.0 - v[:3]
    return v
