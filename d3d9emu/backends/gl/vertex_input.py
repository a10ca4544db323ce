"""How the GL backend feeds each vertex element to the program: a moderngl format where GL reads the
D3DDECLTYPE as the fixed-function GLSL expects it, else a float32 copy converted here.

The vertex stage reads ``in_diffuse`` and ``in_specular`` as D3DCOLOR bytes B, G, R, A (0..255, swizzled in
the shader) and every other input as the float values of its components. moderngl 5 binds no normalised
integer format, so the normalised types, the packed 10-bit ones, D3DCOLOR outside the colours and any
other type in the colours are converted on the CPU for each draw (into values the shader reads unchanged).
"""

from __future__ import annotations

import numpy as np

from ...constants import D3DDECLTYPE
from ...fvf import COLOR_NAMES, VertexElement

T = D3DDECLTYPE
# Inputs of the vertex stage -> the element each reads.
ATTRIBUTE_ELEMENTS = {
    "in_position": "position",
    "in_position2": "position2",
    "in_normal": "normal",
    "in_normal2": "normal2",
    "in_diffuse": "diffuse",
    "in_specular": "specular",
    "in_psize": "psize",
    "in_blend_weights": "blend",
    "in_blend_indices": "blend_indices",
    **{f"in_texcoord{i}": f"tex{i}" for i in range(8)},
}
# D3DDECLTYPE -> the moderngl format GL reads as the type's float values (unnormalised)
DIRECT_FORMATS = {
    int(T.D3DDECLTYPE_FLOAT1): "1f",
    int(T.D3DDECLTYPE_FLOAT2): "2f",
    int(T.D3DDECLTYPE_FLOAT3): "3f",
    int(T.D3DDECLTYPE_FLOAT4): "4f",
    int(T.D3DDECLTYPE_UBYTE4): "4u1",
    int(T.D3DDECLTYPE_SHORT2): "2i2",
    int(T.D3DDECLTYPE_SHORT4): "4i2",
    int(T.D3DDECLTYPE_FLOAT16_2): "2f2",
    int(T.D3DDECLTYPE_FLOAT16_4): "4f2",
}
D3DCOLOR_BYTES = "4f1"  # the colours' bytes B, G, R, A as 0..255
# the integer types a normalised type stores, with the divisor that normalises them
_NORMALISED = {
    int(T.D3DDECLTYPE_UBYTE4N): ("u1", 4, 255.0),
    int(T.D3DDECLTYPE_SHORT2N): ("<i2", 2, 32767.0),
    int(T.D3DDECLTYPE_SHORT4N): ("<i2", 4, 32767.0),
    int(T.D3DDECLTYPE_USHORT2N): ("<u2", 2, 65535.0),
    int(T.D3DDECLTYPE_USHORT4N): ("<u2", 4, 65535.0),
}
_STORED = {
    int(T.D3DDECLTYPE_FLOAT1): ("<f4", 1),
    int(T.D3DDECLTYPE_FLOAT2): ("<f4", 2),
    int(T.D3DDECLTYPE_FLOAT3): ("<f4", 3),
    int(T.D3DDECLTYPE_FLOAT4): ("<f4", 4),
    int(T.D3DDECLTYPE_UBYTE4): ("u1", 4),
    int(T.D3DDECLTYPE_SHORT2): ("<i2", 2),
    int(T.D3DDECLTYPE_SHORT4): ("<i2", 4),
    int(T.D3DDECLTYPE_FLOAT16_2): ("<f2", 2),
    int(T.D3DDECLTYPE_FLOAT16_4): ("<f2", 4),
}


def direct_format(element: VertexElement) -> str | None:
    """The moderngl format that binds ``element`` as the shader reads it, or None where it is converted."""
    if element.name in COLOR_NAMES:
        return D3DCOLOR_BYTES if element.type == T.D3DDECLTYPE_D3DCOLOR else None
    if element.name == "blend_indices":
        # the shader reads the last beta's four bytes in memory order as 0..255, D3DCOLOR or UBYTE4
        return D3DCOLOR_BYTES if element.type in (T.D3DDECLTYPE_D3DCOLOR, T.D3DDECLTYPE_UBYTE4) else None
    return DIRECT_FORMATS.get(element.type)


def converted(element: VertexElement, data: np.ndarray, stride: int, count: int) -> np.ndarray:
    """(count, 4) float32 values of ``element`` for the shader, from the ``count`` vertices every ``stride``
    bytes of ``data`` (bytes beyond its end read as zero): D3D9's expansion to (x, 0, 0, 1), and for the
    colours their B, G, R, A times 255."""
    raw = np.asarray(data, dtype=np.uint8).reshape(-1)
    needed = (count - 1) * stride + element.offset + element.size if count else 0
    if raw.size < needed:
        raw = np.concatenate([raw, np.zeros(needed - raw.size, np.uint8)])
    start = raw[element.offset :]
    rows = np.lib.stride_tricks.as_strided(start, (count, element.size), (stride, 1), writeable=False)
    rows = np.ascontiguousarray(rows)
    values = np.zeros((count, 4), np.float32)
    values[:, 3] = 1.0
    kind = element.type
    if kind == T.D3DDECLTYPE_D3DCOLOR:
        values[:] = rows[:, [2, 1, 0, 3]] / np.float32(255.0)
    elif kind in (T.D3DDECLTYPE_UDEC3, T.D3DDECLTYPE_DEC3N):
        word = rows.view("<u4").reshape(count)
        for axis, shift in enumerate((0, 10, 20)):
            field = ((word >> shift) & 0x3FF).astype(np.float32)
            if kind == T.D3DDECLTYPE_DEC3N:
                field = np.maximum(np.where(field >= 512, field - 1024, field) / np.float32(511.0), -1.0)
            values[:, axis] = field
    elif kind in _NORMALISED:
        dtype, n, divisor = _NORMALISED[kind]
        values[:, :n] = np.maximum(rows.view(dtype).reshape(count, n) / np.float32(divisor), -1.0)
    else:
        dtype, n = _STORED[kind]
        values[:, :n] = rows.view(dtype).reshape(count, n)
    if element.name in COLOR_NAMES:
        values = values[:, [2, 1, 0, 3]] * np.float32(255.0)
    return np.ascontiguousarray(values, dtype=np.float32)
