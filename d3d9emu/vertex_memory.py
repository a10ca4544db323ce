"""What ``IDirect3DVertexBuffer9.Lock`` returns for whole vertices: a record array in the FVF's layout that
also takes what a C program would ``memcpy`` into the locked pointer.

The fields are the library's (``VertexLayout.fields()``: position, rhw, blend, normal, psize, diffuse,
specular, tex0..). A program's own vertex type rarely uses those names: ``pVertices[:] = g_Vertices`` with
``g_Vertices`` an array of its CUSTOMVERTEX dtype (x, y, z, rhw, color), a ctypes array, ``bytes``, or a list
of flat tuples ``(x, y, z, rhw, color)`` copies the bytes in, as ``memcpy`` does, whenever the bytes per
vertex match.
"""

from __future__ import annotations

from typing import Any

import numpy as np


class VertexArray(np.recarray):
    """A record array over locked vertex memory whose item assignment also copies same-sized bytes in."""

    def __setitem__(self, index: Any, value: Any) -> None:
        raw = _same_layout_bytes(value, self.dtype)
        if raw is not None:
            super().__setitem__(index, raw)
            return
        try:
            super().__setitem__(index, value)
        except (TypeError, ValueError) as error:
            converted = _converted(value, self.dtype)
            if converted is None:
                raise TypeError(
                    f"cannot copy {type(value).__name__} into vertices of {self.dtype.itemsize} bytes "
                    f"(fields {', '.join(self.dtype.names or ())}): {error}"
                ) from None
            super().__setitem__(index, converted)


def as_vertices(raw: bytes | memoryview, dtype: np.dtype, what: str = "the source") -> np.ndarray:
    """``raw`` read as vertices of ``dtype``; ValueError when it is not a whole number of them."""
    size = len(memoryview(raw).cast("B"))
    if size % dtype.itemsize:
        raise ValueError(f"{what} holds {size} bytes, not a whole number of {dtype.itemsize}-byte vertices")
    return np.frombuffer(raw, dtype=np.dtype((np.record, dtype)))


def _same_layout_bytes(value: Any, dtype: np.dtype) -> np.ndarray | None:
    """``value`` as vertices of ``dtype`` when it is memory of the same bytes per vertex in another type."""
    if isinstance(value, np.void):  # one vertex of the program's own type: g_Vertices[0]
        value = np.asarray(value)
    if isinstance(value, np.ndarray):
        if value.dtype == dtype or value.dtype.names is None:
            return None
        if value.dtype.itemsize != dtype.itemsize:
            # numpy would cast field by field, by position: nothing a C program's memcpy does
            raise TypeError(
                f"cannot copy vertices of {value.dtype.itemsize} bytes into vertices of {dtype.itemsize} "
                f"bytes (fields {', '.join(dtype.names or ())})"
            )
        return as_vertices(np.ascontiguousarray(value).tobytes(), dtype).reshape(value.shape)
    if isinstance(value, (str, np.generic)):
        return None
    try:
        view = memoryview(value)
    except TypeError:
        return None
    return as_vertices(view.cast("B").tobytes(), dtype)


def _converted(value: Any, dtype: np.dtype) -> np.ndarray | None:
    """The vertices of ``value`` after numpy could not assign it: an unstructured array of the same bytes,
    or flat tuples of the scalar components, ``(x, y, z, rhw, color)`` for ``(position[3], rhw, diffuse)``."""
    if isinstance(value, np.ndarray) and value.dtype.names is None:
        data = np.ascontiguousarray(value)
        return as_vertices(data.tobytes(), dtype) if data.nbytes % dtype.itemsize == 0 else None
    try:
        flat = np.array(value, dtype=flat_dtype(dtype))
    except (TypeError, ValueError):
        return None
    return as_vertices(flat.tobytes(), dtype).reshape(flat.shape)


def flat_dtype(dtype: np.dtype) -> np.dtype:
    """``dtype`` with each element of a sub-array field as a field of its own (position -> position0..2)."""
    names, formats, offsets = [], [], []
    assert dtype.names is not None and dtype.fields is not None
    for name in dtype.names:
        field, offset = dtype.fields[name][:2]
        base, shape = (field.subdtype if field.subdtype else (field, ()))
        count = int(np.prod(shape)) if shape else 1
        for k in range(count):
            names.append(f"{name}{k}" if shape else name)
            formats.append(base)
            offsets.append(offset + k * base.itemsize)
    return np.dtype({"names": names, "formats": formats, "offsets": offsets, "itemsize": dtype.itemsize})
