"""Flexible vertex formats and vertex declarations: where each vertex component lies in memory.

A ``VertexLayout`` describes the vertex a draw reads, from an FVF code (``decode_fvf``) or from the
elements of a vertex declaration (``decode_declaration``): its ``elements`` name each component the
fixed-function pipeline reads, with the stream, byte offset and D3DDECLTYPE it is read from.
"""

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


T = d3d.D3DDECLTYPE
U = d3d.D3DDECLUSAGE
# D3DDECLTYPE -> (components, bytes) (D3DDECLTYPE reference page)
DECLTYPE_SIZES: dict[int, tuple[int, int]] = {
    int(T.D3DDECLTYPE_FLOAT1): (1, 4),
    int(T.D3DDECLTYPE_FLOAT2): (2, 8),
    int(T.D3DDECLTYPE_FLOAT3): (3, 12),
    int(T.D3DDECLTYPE_FLOAT4): (4, 16),
    int(T.D3DDECLTYPE_D3DCOLOR): (4, 4),
    int(T.D3DDECLTYPE_UBYTE4): (4, 4),
    int(T.D3DDECLTYPE_SHORT2): (2, 4),
    int(T.D3DDECLTYPE_SHORT4): (4, 8),
    int(T.D3DDECLTYPE_UBYTE4N): (4, 4),
    int(T.D3DDECLTYPE_SHORT2N): (2, 4),
    int(T.D3DDECLTYPE_SHORT4N): (4, 8),
    int(T.D3DDECLTYPE_USHORT2N): (2, 4),
    int(T.D3DDECLTYPE_USHORT4N): (4, 8),
    int(T.D3DDECLTYPE_UDEC3): (3, 4),
    int(T.D3DDECLTYPE_DEC3N): (3, 4),
    int(T.D3DDECLTYPE_FLOAT16_2): (2, 4),
    int(T.D3DDECLTYPE_FLOAT16_4): (4, 8),
}
FLOAT_TYPES = {1: int(T.D3DDECLTYPE_FLOAT1), 2: int(T.D3DDECLTYPE_FLOAT2), 3: int(T.D3DDECLTYPE_FLOAT3),
               4: int(T.D3DDECLTYPE_FLOAT4)}
D3DCOLOR_TYPE = int(T.D3DDECLTYPE_D3DCOLOR)
UNUSED_TYPE = int(T.D3DDECLTYPE_UNUSED)
END_STREAM = 0xFF
MAX_STREAMS = 16
TEXCOORD_SETS = 8
# (usage, usage index) -> the component the fixed-function pipeline reads from it
_USAGE_NAMES: dict[tuple[int, int], str] = {
    (int(U.D3DDECLUSAGE_POSITION), 0): "position",
    (int(U.D3DDECLUSAGE_POSITIONT), 0): "position",
    (int(U.D3DDECLUSAGE_BLENDWEIGHT), 0): "blend",
    (int(U.D3DDECLUSAGE_BLENDINDICES), 0): "blend_indices",
    (int(U.D3DDECLUSAGE_NORMAL), 0): "normal",
    # the second position and normal D3DVBF_TWEENING blends with the first ("Using Vertex Tweening" page)
    (int(U.D3DDECLUSAGE_POSITION), 1): "position2",
    (int(U.D3DDECLUSAGE_NORMAL), 1): "normal2",
    (int(U.D3DDECLUSAGE_PSIZE), 0): "psize",
    (int(U.D3DDECLUSAGE_COLOR), 0): "diffuse",
    (int(U.D3DDECLUSAGE_COLOR), 1): "specular",
    **{(int(U.D3DDECLUSAGE_TEXCOORD), i): f"tex{i}" for i in range(TEXCOORD_SETS)},
}
COLOR_NAMES = ("diffuse", "specular")


@dataclass(frozen=True)
class VertexElement:
    """One component a fixed-function draw reads: ``name`` (position, blend, blend_indices, normal, psize,
    diffuse, specular, tex0..tex7, and the tweened position2 and normal2), the stream and byte offset it
    lies at, its D3DDECLTYPE."""

    name: str
    stream: int
    offset: int
    type: int

    @property
    def components(self) -> int:
        return DECLTYPE_SIZES[self.type][0]

    @property
    def size(self) -> int:
        return DECLTYPE_SIZES[self.type][1]


Element = tuple[int, int, int, int, int, int]
"""A D3DVERTEXELEMENT9 as (Stream, Offset, Type, Method, Usage, UsageIndex)."""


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
    texcoords: tuple[tuple[int, int], ...]  # (offset, float count) per set; (-1, 0) for a set it lacks
    # every component a draw reads, with its stream, offset and type (FVF layouts: all on stream 0)
    elements: tuple[VertexElement, ...] = ()
    declared: bool = False  # from a vertex declaration (fvf is then 0)
    # the bytes of one vertex each stream holds that the elements reach, (stream, bytes), by stream
    extents: tuple[tuple[int, int], ...] = ()

    def element(self, name: str) -> VertexElement | None:
        """The element named ``name``, or None where the vertex lacks it."""
        for element in self.elements:
            if element.name == name:
                return element
        return None

    @property
    def streams(self) -> tuple[int, ...]:
        """The streams the elements read, in order."""
        return tuple(stream for stream, _ in self.extents)

    def extent(self, stream: int) -> int:
        """The bytes of a vertex of ``stream`` the elements reach (0 for a stream they do not read)."""
        for number, size in self.extents:
            if number == stream:
                return size
        return 0

    def without_streams(self, streams: frozenset[int]) -> VertexLayout:
        """This layout less the elements on ``streams`` (a declaration's streams that have no buffer)."""
        kept = tuple(e for e in self.elements if e.stream not in streams)
        return _declared_layout(kept, self.position_kind if any(e.name == "position" for e in kept) else None)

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
        """(name, numpy format, byte offset) of each component an FVF vertex has, in memory order."""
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
    elements = _fvf_elements(fvf, kind, blend, normal, psize, diffuse, specular, texcoords)
    layout = VertexLayout(
        fvf, offset, kind, blend, normal, psize, diffuse, specular, tuple(texcoords), elements,
        extents=((0, offset),) if offset else (),
    )  # fmt: skip
    _LAYOUTS[fvf] = layout
    return layout


def _fvf_elements(
    fvf: int,
    kind: PositionKind,
    blend: int,
    normal: int,
    psize: int,
    diffuse: int,
    specular: int,
    texcoords: list[tuple[int, int]],
) -> tuple[VertexElement, ...]:
    found: list[VertexElement] = []
    if kind is not PositionKind.NONE:
        found.append(VertexElement("position", 0, 0, FLOAT_TYPES[3 if kind is PositionKind.XYZ else 4]))
    last_beta = fvf & (LASTBETA_UBYTE4 | LASTBETA_D3DCOLOR) if blend else 0
    weights = blend - 1 if last_beta else blend
    if weights:
        found.append(VertexElement("blend", 0, 12, FLOAT_TYPES[min(weights, 4)]))
    if last_beta:
        index_type = int(T.D3DDECLTYPE_UBYTE4) if last_beta & LASTBETA_UBYTE4 else D3DCOLOR_TYPE
        found.append(VertexElement("blend_indices", 0, 12 + 4 * weights, index_type))
    for name, offset, decltype in (
        ("normal", normal, FLOAT_TYPES[3]),
        ("psize", psize, FLOAT_TYPES[1]),
        ("diffuse", diffuse, D3DCOLOR_TYPE),
        ("specular", specular, D3DCOLOR_TYPE),
    ):
        if offset >= 0:
            found.append(VertexElement(name, 0, offset, decltype))
    found += [VertexElement(f"tex{i}", 0, offset, FLOAT_TYPES[n]) for i, (offset, n) in enumerate(texcoords)]
    return tuple(found)


# --- vertex declarations --------------------------------------------------------------------------
def declaration_of_fvf(fvf: int) -> list[Element]:
    """The elements of the declaration D3D9 makes of an FVF (GetVertexDeclaration after SetFVF), without
    D3DDECL_END()."""
    # D3D9: oracle vertex_input_probe decl_after_fvf_all_element_*, decl_after_fvf_xyzb3_ubyte4_element_*,
    # decl_after_fvf_xyzw: POSITIONT FLOAT4 for XYZRHW, POSITION FLOAT4 for XYZW; XYZBn gives BLENDWEIGHT of
    # n floats, or n - 1 and BLENDINDICES (UBYTE4 or D3DCOLOR) with a LASTBETA flag; then NORMAL, PSIZE,
    # COLOR 0 and 1, TEXCOORD n, each at its FVF offset.
    layout = decode_fvf(fvf)
    found: list[Element] = []
    position, usage = fvf & POSITION_MASK, int(U.D3DDECLUSAGE_POSITION)
    if layout.position_kind is PositionKind.XYZRHW:
        found.append((0, 0, FLOAT_TYPES[4], 0, int(U.D3DDECLUSAGE_POSITIONT), 0))
    elif layout.position_kind is PositionKind.XYZW:
        found.append((0, 0, FLOAT_TYPES[4], 0, usage, 0))
    elif layout.position_kind is PositionKind.XYZ:
        found.append((0, 0, FLOAT_TYPES[3], 0, usage, 0))
    if position in _BLEND_WEIGHTS:
        weights = layout.blend_weights
        last = fvf & (LASTBETA_UBYTE4 | LASTBETA_D3DCOLOR)
        if last:
            weights -= 1
        if weights:
            found.append((0, 12, FLOAT_TYPES[min(weights, 4)], 0, int(U.D3DDECLUSAGE_BLENDWEIGHT), 0))
        if last:
            index_type = int(T.D3DDECLTYPE_UBYTE4) if last & LASTBETA_UBYTE4 else D3DCOLOR_TYPE
            found.append((0, 12 + 4 * weights, index_type, 0, int(U.D3DDECLUSAGE_BLENDINDICES), 0))
    for offset, decltype, usage_of, index in (
        (layout.normal, FLOAT_TYPES[3], U.D3DDECLUSAGE_NORMAL, 0),
        (layout.psize, FLOAT_TYPES[1], U.D3DDECLUSAGE_PSIZE, 0),
        (layout.diffuse, D3DCOLOR_TYPE, U.D3DDECLUSAGE_COLOR, 0),
        (layout.specular, D3DCOLOR_TYPE, U.D3DDECLUSAGE_COLOR, 1),
    ):
        if offset >= 0:
            found.append((0, offset, decltype, 0, int(usage_of), index))
    for i, (offset, floats) in enumerate(layout.texcoords):
        found.append((0, offset, FLOAT_TYPES[floats], 0, int(U.D3DDECLUSAGE_TEXCOORD), i))
    return found


def fvf_of_declaration(elements: tuple[Element, ...]) -> int:
    """The FVF GetFVF reports after SetVertexDeclaration: D3DFVF_XYZ or D3DFVF_XYZRHW for a declaration of
    that position alone, else 0."""
    # D3D9: Windows turns only position-only declarations into an FVF, every other declaration gives 0
    # (Wine's d3d9 device.c test_fvf_decl_conversion records Windows, todo_wine: Wine's oracle gives 0 for
    # all, vertex_input_probe fvf_after_decl_position).
    if len(elements) == 1:
        stream, offset, decltype, _, usage, index = elements[0]
        if (stream, offset, index) == (0, 0, 0):
            if (decltype, usage) == (FLOAT_TYPES[3], int(U.D3DDECLUSAGE_POSITION)):
                return XYZ
            if (decltype, usage) == (FLOAT_TYPES[4], int(U.D3DDECLUSAGE_POSITIONT)):
                return XYZRHW
    return 0


_DECLARED: dict[tuple[Element, ...], VertexLayout] = {}


def decode_declaration(elements: tuple[Element, ...]) -> VertexLayout:
    """The layout a fixed-function draw reads through a declaration's elements (without D3DDECL_END();
    cached). Usages the fixed-function pipeline does not read (TANGENT, BINORMAL, FOG, ...) and usage
    indices beyond those it reads are left out; of two elements of one usage the first counts."""
    cached = _DECLARED.get(elements)
    if cached is not None:
        return cached
    found: dict[str, VertexElement] = {}
    kind: PositionKind | None = None
    for stream, offset, decltype, _, usage, index in elements:
        name = _USAGE_NAMES.get((usage, index))
        if name is None or name in found or decltype not in DECLTYPE_SIZES:
            continue
        found[name] = VertexElement(name, stream, offset, decltype)
        if name == "position":
            kind = PositionKind.XYZRHW if usage == int(U.D3DDECLUSAGE_POSITIONT) else PositionKind.XYZ
    layout = _declared_layout(tuple(found.values()), kind)
    _DECLARED[elements] = layout
    return layout


def _declared_layout(elements: tuple[VertexElement, ...], kind: PositionKind | None) -> VertexLayout:
    by_name = {e.name: e for e in elements}

    def offset(name: str) -> int:
        element = by_name.get(name)
        return -1 if element is None else element.offset

    texcoords = [
        (by_name[f"tex{i}"].offset, by_name[f"tex{i}"].components) if f"tex{i}" in by_name else (-1, 0)
        for i in range(TEXCOORD_SETS)
    ]
    while texcoords and texcoords[-1][1] == 0:
        texcoords.pop()
    extents: dict[int, int] = {}
    for e in elements:
        extents[e.stream] = max(extents.get(e.stream, 0), e.offset + e.size)
    blend = by_name.get("blend")
    return VertexLayout(
        fvf=0,
        size=extents.get(0, 0),
        position_kind=kind or PositionKind.NONE,
        blend_weights=0 if blend is None else blend.components,
        normal=offset("normal"),
        psize=offset("psize"),
        diffuse=offset("diffuse"),
        specular=offset("specular"),
        texcoords=tuple(texcoords),
        elements=elements,
        declared=True,
        extents=tuple(sorted(extents.items())),
    )
