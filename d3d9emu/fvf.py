"""Flexible vertex formats: where each vertex component lies in memory."""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum

import numpy as np

from . import constants as d3d

POSITION_MASK = int(d3d.D3DFVF_POSITION_MASK)
XYZ, XYZRHW, XYZW = int(d3d.D3DFVF_XYZ), int(d3d.D3DFVF_XYZRHW), int(d3d.D3DFVF_XYZW)
_BLEND_WEIGHTS = {
    int(d3d.D3DFVF_XYZB1): 1,
    int(d3d.D3DFVF_XYZB2): 2,
    int(d3d.D3DFVF_XYZB3): 3,
    int(d3d.D3DFVF_XYZB4): 4,
    int(d3d.D3DFVF_XYZB5): 5,
}
NORMAL, PSIZE = int(d3d.D3DFVF_NORMAL), int(d3d.D3DFVF_PSIZE)
DIFFUSE, SPECULAR = int(d3d.D3DFVF_DIFFUSE), int(d3d.D3DFVF_SPECULAR)
TEXCOUNT_MASK, TEXCOUNT_SHIFT = int(d3d.D3DFVF_TEXCOUNT_MASK), int(d3d.D3DFVF_TEXCOUNT_SHIFT)
LASTBETA_UBYTE4, LASTBETA_D3DCOLOR = int(d3d.D3DFVF_LASTBETA_UBYTE4), int(d3d.D3DFVF_LASTBETA_D3DCOLOR)
TEXCOORD_SIZES_BITS = 0xFFFF0000  # two D3DFVF_TEXTUREFORMATn bits per texture coordinate set
_KNOWN_BITS = POSITION_MASK | NORMAL | PSIZE | DIFFUSE | SPECULAR | TEXCOUNT_MASK | TEXCOORD_SIZES_BITS
_TEXCOORD_FLOATS = {
    int(d3d.D3DFVF_TEXTUREFORMAT1): 1,
    int(d3d.D3DFVF_TEXTUREFORMAT2): 2,
    int(d3d.D3DFVF_TEXTUREFORMAT3): 3,
    int(d3d.D3DFVF_TEXTUREFORMAT4): 4,
}


class PositionKind(Enum):
    NONE = "none"
    XYZ = "xyz"
    XYZRHW = "xyzrhw"
    XYZW = "xyzw"


@dataclass(frozen=True)
class VertexLayout:
    """Byte offsets of each component of an FVF vertex (-1 where the FVF lacks it)."""

    fvf: int
    size: int
    position_kind: PositionKind
    blend_weights: int
    normal: int
    psize: int
    diffuse: int
    specular: int
    texcoords: tuple[tuple[int, int], ...]  # (offset, float count) per set

    @property
    def has_normal(self) -> bool:
        return self.normal >= 0

    @property
    def has_diffuse(self) -> bool:
        return self.diffuse >= 0

    @property
    def has_specular(self) -> bool:
        return self.specular >= 0

    @property
    def position_floats(self) -> int:
        return {PositionKind.XYZ: 3, PositionKind.NONE: 0}.get(self.position_kind, 4)

    def fields(self) -> list[tuple[str, object, int]]:
        """(name, numpy format, byte offset) of each component the vertex has, in memory order."""
        found: list[tuple[str, object, int]] = []
        if self.position_kind is not PositionKind.NONE:
            found.append(("position", ("<f4", (4 if self.position_kind is PositionKind.XYZW else 3,)), 0))
        if self.position_kind is PositionKind.XYZRHW:
            found.append(("rhw", "<f4", 12))
        if self.blend_weights:
            found.append(("blend", ("<f4", (self.blend_weights,)), 12))
        optional = (
            ("normal", ("<f4", (3,)), self.normal),
            ("psize", "<f4", self.psize),
            ("diffuse", "<u4", self.diffuse),
            ("specular", "<u4", self.specular),
        )
        found += [field for field in optional if field[2] >= 0]
        found += [(f"tex{i}", ("<f4", (count,)), offset) for i, (offset, count) in enumerate(self.texcoords)]
        return found

    def numpy_dtype(self) -> np.dtype:
        """The structured dtype a locked vertex buffer of this FVF shows, laid out as in memory."""
        fields = self.fields()
        return np.dtype(
            {
                "names": [name for name, _, _ in fields],
                "formats": [fmt for _, fmt, _ in fields],
                "offsets": [offset for _, _, offset in fields],
                "itemsize": self.size,
            }
        )


def fvf_is_valid(fvf: int) -> bool:
    """Whether ``fvf`` decodes to a layout (no unknown bits, a known position type)."""
    position = fvf & POSITION_MASK
    if fvf & ~_KNOWN_BITS & ~(LASTBETA_UBYTE4 | LASTBETA_D3DCOLOR):
        return False
    return position in (0, XYZ, XYZRHW, XYZW) or position in _BLEND_WEIGHTS


_LAYOUTS: dict[int, VertexLayout] = {}


def decode_fvf(fvf: int) -> VertexLayout:
    """The layout of an FVF code (cached: the same code gives the same object)."""
    cached = _LAYOUTS.get(fvf)
    if cached is not None:
        return cached
    position = fvf & POSITION_MASK
    offset = 0
    blend = 0
    if position == XYZ:
        kind, offset = PositionKind.XYZ, 12
    elif position == XYZRHW:
        kind, offset = PositionKind.XYZRHW, 16
    elif position == XYZW:
        kind, offset = PositionKind.XYZW, 16
    elif position in _BLEND_WEIGHTS:
        blend = _BLEND_WEIGHTS[position]
        kind, offset = PositionKind.XYZ, 12 + 4 * blend
    else:
        kind = PositionKind.NONE

    def take(bit: int, size: int) -> int:
        nonlocal offset
        if not fvf & bit:
            return -1
        start = offset
        offset += size
        return start

    normal = take(NORMAL, 12)
    psize = take(PSIZE, 4)
    diffuse = take(DIFFUSE, 4)
    specular = take(SPECULAR, 4)
    texcoords = []
    for i in range((fvf & TEXCOUNT_MASK) >> TEXCOUNT_SHIFT):
        floats = _TEXCOORD_FLOATS[(fvf >> (16 + 2 * i)) & 3]
        texcoords.append((offset, floats))
        offset += 4 * floats
    layout = VertexLayout(fvf, offset, kind, blend, normal, psize, diffuse, specular, tuple(texcoords))
    _LAYOUTS[fvf] = layout
    return layout
