"""IDirect3DVertexDeclaration9, the checks of CreateVertexDeclaration, and ProcessVertices' vertex stage.

ProcessVertices runs the fixed-function vertex stage on the CPU with the reference backend's public
functions (d3d9emu.backends.reference.vertex) and writes screen-space vertices into a vertex buffer.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .arguments import dword, of_type
from .backends.reference.vertex import decode_vertices, process_vertices
from .constants import D3DDECLTYPE, E_FAIL
from .ffp.constants import FFConstants
from .ffp.key import FogSource, ShaderKey
from .fvf import (
    DECLTYPE_SIZES,
    END_STREAM,
    TEXCOORD_SETS,
    UNUSED_TYPE,
    Element,
    VertexLayout,
    decode_declaration,
    fvf_of_declaration,
)
from .interface import D3DObject, d3d_method, fail
from .structs import D3DDECL_END, D3DVERTEXELEMENT9, D3DVIEWPORT9

# The most elements a declaration holds before D3DDECL_END() (MAXD3DDECLLENGTH).
MAX_ELEMENTS = 64


def checked_elements(pVertexElements: Any) -> tuple[Element, ...]:
    """CreateVertexDeclaration's elements up to D3DDECL_END(), as (Stream, Offset, Type, Method, Usage,
    UsageIndex) tuples, checked as D3D9 checks them."""
    if pVertexElements is None:
        # D3D9: a NULL list crashes the oracle (vertex_input_probe create_null_elements): Windows rejects it.
        raise fail("pVertexElements is NULL")
    if isinstance(pVertexElements, D3DVERTEXELEMENT9):
        pVertexElements = [pVertexElements]
    found: list[Element] = []
    for i, element in enumerate(pVertexElements):
        name = f"pVertexElements[{i}]"
        of_type(name, element, D3DVERTEXELEMENT9)
        values = tuple(
            dword(f"{name}.{field}", getattr(element, field))
            for field in ("Stream", "Offset", "Type", "Method", "Usage", "UsageIndex")
        )
        stream, offset, decltype, method, usage, index = values
        if stream == END_STREAM:
            return tuple(found)
        if len(found) == MAX_ELEMENTS:
            raise fail(f"pVertexElements holds more than {MAX_ELEMENTS} elements before D3DDECL_END()")
        if decltype not in DECLTYPE_SIZES:
            # D3D9: D3DDECLTYPE_UNUSED before the end and types beyond it are E_FAIL (oracle
            # vertex_input_probe create_type_unused, create_type_18).
            kind = "D3DDECLTYPE_UNUSED" if decltype == UNUSED_TYPE else "not a D3DDECLTYPE"
            raise fail(f"{name}.Type {decltype} is {kind}", E_FAIL)
        if offset & 3:
            # D3D9: elements lie on 4-byte boundaries (oracle create_unaligned, create_unaligned_color;
            # Wine's d3d9 test_vertex_declaration_alignment records E_FAIL on Windows).
            raise fail(f"{name}.Offset {offset} is not a multiple of 4", E_FAIL)
        if stream > 0xFF or usage > 0xFF or index > 0xFF or method > 0xFF or offset > 0xFFFF:
            raise fail(f"{name}: Stream, Method, Usage and UsageIndex are BYTEs and Offset a WORD")
        # D3D9: repeated usages, overlapping elements, Stream 16, Method and Usage values the fixed-function
        # pipeline does not read are accepted (oracle create_duplicate_usage, create_overlapping,
        # create_stream_16, create_method_7, create_usage_14, create_usage_index_16); draws ignore what they
        # cannot read.
        found.append((stream, offset, decltype, method, usage, index))
    raise fail("pVertexElements does not end with D3DDECL_END()")


class IDirect3DVertexDeclaration9(D3DObject):
    """A vertex declaration: the elements a draw reads, and the layout they give the fixed-function
    pipeline (``layout``)."""

    _released_message = "the vertex declaration was released"

    def __init__(self, device: Any, elements: tuple[Element, ...]) -> None:
        super().__init__(owner=device)
        self._device = device
        self.elements = elements
        self.layout: VertexLayout = decode_declaration(elements)
        self.fvf = fvf_of_declaration(elements)
        self._refs = 1

    @property
    def reference_count(self) -> int:
        """Beyond D3D9: the references the program holds."""
        return self._refs

    @property
    def device(self) -> Any:
        """Beyond D3D9: the device that made it (GetDevice without the reference)."""
        return self._device

    def AddRef(self) -> int:
        """ULONG AddRef()"""
        # D3D9: a declaration released while set stays the device's (oracle vertex_input_probe
        # refs_b_set_released, decl_b_after_release_still_current): GetVertexDeclaration hands it out again.
        self._refs += 1
        self._released = False
        return self._refs

    def Release(self) -> int:
        """ULONG Release()"""
        if self._refs > 0:
            self._refs -= 1
            self._released = self._refs == 0
        return self._refs

    @d3d_method
    def GetDevice(self) -> Any:
        """HRESULT GetDevice(IDirect3DDevice9 **ppDevice)"""
        # D3D9: the device gains a reference (oracle get_declaration_get_device).
        self._device.AddRef()
        return self._device

    @d3d_method
    def GetDeclaration(self, pElement: Any = True) -> Any:
        """HRESULT GetDeclaration(D3DVERTEXELEMENT9 *pElement, UINT *pNumElements)

        Returns the elements, D3DDECL_END() last; ``pElement=None`` asks for their number only, as C's NULL
        does (D3DDECL_END() counted: oracle get_declaration_count).
        """
        if pElement is None:
            return len(self.elements) + 1
        return [D3DVERTEXELEMENT9(*element) for element in self.elements] + [D3DDECL_END()]


# --- ProcessVertices ---------------------------------------------------------------------------------
def _d3dcolors(rgba: np.ndarray) -> np.ndarray:
    """(N,) D3DCOLOR DWORDs of (N, 4) RGBA in [0, 1], rounded to nearest."""
    # D3D9: 0.5 writes 0x80, 0.25 0x40 (oracle vertex_input_probe pv_lit_dword_4).
    q = np.rint(np.clip(np.nan_to_num(rgba), 0.0, 1.0) * 255.0).astype(np.uint32)
    return (q[:, 3] << 24) | (q[:, 0] << 16) | (q[:, 1] << 8) | q[:, 2]


def processed_vertices(
    key: ShaderKey,
    constants: FFConstants,
    layout: VertexLayout,
    data: np.ndarray,
    stride: int,
    count: int,
    streams: dict[int, tuple[np.ndarray, int]],
    viewport: D3DVIEWPORT9,
) -> dict[str, np.ndarray]:
    """What ProcessVertices writes for ``count`` source vertices: "position" (N, 4) screen x, y, z and
    RHW, "diffuse" and "specular" (N,) D3DCOLORs, "texN" (N, 4) coordinates (copied)."""
    with np.errstate(invalid="ignore", over="ignore", divide="ignore"):
        out = process_vertices(key, constants, layout, data, stride, count, streams=streams)
        decoded = decode_vertices(layout, data, stride, count, tuple(range(TEXCOORD_SETS)), streams)
        if key.transformed:
            position = decoded.positions
        else:
            # D3D9: x = X + (1 + x/w) W/2, y = Y + (1 - y/w) H/2, z = MinZ + z/w (MaxZ - MinZ), RHW = 1/w,
            # with no half-pixel offset and no clipping (Windows in Wine's visual.c test_process_vertices:
            # (-0.5, -0.5, 0) at half scale on 640x480 gives (240, 300, 0, 1); oracle vertex_input_probe
            # pv_fvf_dword_*, pv_outside_dword_*: beyond the viewport and behind the eye as computed).
            clip = out.clip
            w = clip[:, 3]
            ndc = clip[:, :3] / w[:, None]
            position = np.empty((count, 4))
            position[:, 0] = viewport.X + (1.0 + ndc[:, 0]) * viewport.Width / 2.0
            position[:, 1] = viewport.Y + (1.0 - ndc[:, 1]) * viewport.Height / 2.0
            position[:, 2] = viewport.MinZ + ndc[:, 2] * (viewport.MaxZ - viewport.MinZ)
            position[:, 3] = 1.0 / w
    specular = out.color1.copy()
    if out.fog is not None and key.fog_source in (FogSource.VERTEX_DEPTH, FogSource.VERTEX_RANGE):
        # D3D9: vertex fog goes out as the specular alpha (oracle pv_fog_dword_5: linear fog 0.25 .. 1 at
        # view depth 0.5 writes alpha 0xAA).
        specular[:, 3] = np.clip(out.fog, 0.0, 1.0)
    written = {
        "position": position,
        "diffuse": _d3dcolors(out.color0),
        "specular": _d3dcolors(specular),
    }
    for index, coords in decoded.texcoords.items():
        padded = np.zeros((count, 4))
        padded[:, : coords.shape[1]] = coords
        written[f"tex{index}"] = padded
    return written


def write_vertices(
    destination: np.ndarray, layout: VertexLayout, stride: int, first: int, values: dict[str, np.ndarray]
) -> int:
    """Writes ``values`` (``processed_vertices``) as vertices ``first`` .. of ``layout`` into the bytes
    ``destination``, each component the layout has (others untouched); returns how many were written (those
    that fit)."""
    count = next(iter(values.values())).shape[0]
    fits = max(min(count, (destination.nbytes - first * stride) // stride if stride else 0), 0)
    rows = destination[first * stride : (first + fits) * stride].reshape(fits, stride)
    for element in layout.elements:
        if element.stream != 0 or element.name not in values:
            continue
        source = values[element.name][:fits]
        target = rows[:, element.offset : element.offset + element.size]
        if element.type == D3DDECLTYPE.D3DDECLTYPE_D3DCOLOR:
            target[:] = source.astype("<u4").reshape(fits, 1).view(np.uint8)
        elif element.type in (
            D3DDECLTYPE.D3DDECLTYPE_FLOAT1,
            D3DDECLTYPE.D3DDECLTYPE_FLOAT2,
            D3DDECLTYPE.D3DDECLTYPE_FLOAT3,
            D3DDECLTYPE.D3DDECLTYPE_FLOAT4,
        ):
            n = element.components
            floats = np.zeros((fits, n))
            floats[:, : min(n, source.shape[1])] = source[:, :n]
            target[:] = floats.astype("<f4").view(np.uint8).reshape(fits, element.size)
    return fits
