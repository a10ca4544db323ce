"""ID3DXMesh and the D3DX shape constructors, on top of the device's vertex and index buffers.

The D3DX functions take their arguments as C would (``arguments``' rules: a UINT that does not fit, a
float that is not a number fail) and share their device's error mode: on an ``errors="return"`` device a
failure returns the HRESULT, as D3DX's functions do.
"""

from __future__ import annotations

import copy
import math
import os
from typing import Any

import numpy as np

from ..arguments import dword, float32, of_type, uint
from ..constants import (
    D3D_OK,
    D3DDECLTYPE_D3DCOLOR,
    D3DDECLTYPE_FLOAT1,
    D3DDECLTYPE_FLOAT2,
    D3DDECLTYPE_FLOAT3,
    D3DDECLTYPE_FLOAT4,
    D3DDECLUSAGE_COLOR,
    D3DDECLUSAGE_NORMAL,
    D3DDECLUSAGE_POSITION,
    D3DDECLUSAGE_POSITIONT,
    D3DDECLUSAGE_PSIZE,
    D3DDECLUSAGE_TEXCOORD,
    D3DFMT_INDEX16,
    D3DFMT_INDEX32,
    D3DFVF_DIFFUSE,
    D3DFVF_NORMAL,
    D3DFVF_PSIZE,
    D3DFVF_SPECULAR,
    D3DFVF_TEX1,
    D3DFVF_TEXCOUNT_SHIFT,
    D3DFVF_XYZ,
    D3DFVF_XYZRHW,
    D3DLOCK_READONLY,
    D3DPOOL_DEFAULT,
    D3DPOOL_MANAGED,
    D3DPOOL_SYSTEMMEM,
    D3DPT_TRIANGLELIST,
    D3DXERR_INVALIDDATA,
    D3DXF_FILEFORMAT_BINARY,
    D3DXF_FILEFORMAT_TEXT,
    D3DXIFF_BMP,
    D3DXIFF_PNG,
    D3DXMESH_32BIT,
    D3DXMESH_MANAGED,
    D3DXMESH_VB_MANAGED,
    D3DXMESH_VB_SYSTEMMEM,
    D3DXMESHOPT_ATTRSORT,
    D3DXMESHOPT_STRIPREORDER,
    D3DXMESHOPT_VERTEXCACHE,
    E_FAIL,
    E_OUTOFMEMORY,
    HRESULT,
)
from ..fvf import DECLTYPE_SIZES, PositionKind, decode_fvf, fvf_is_valid
from ..fvf import declaration_of_fvf as runtime_declaration_of_fvf
from ..interface import D3DObject, d3d_method, d3dx_function, fail
from ..resources import IDirect3DIndexBuffer9, IDirect3DSurface9, IDirect3DVertexBuffer9
from ..structs import (
    D3DCOLORVALUE,
    D3DDECL_END,
    D3DMATERIAL9,
    D3DVERTEXELEMENT9,
    D3DXATTRIBUTERANGE,
    D3DXMATERIAL,
    RECT,
)
from . import shapes, xfile

FVF_XYZ_NORMAL = D3DFVF_XYZ | D3DFVF_NORMAL
BYTES_PER_VERTEX = 24  # D3DFVF_XYZ | D3DFVF_NORMAL: six floats
NO_NEIGHBOUR = 0xFFFFFFFF


def _made(result: Any, what: str) -> Any:
    """The object a device call made, or the failure its HRESULT (an errors="return" device's) stands for."""
    if isinstance(result, (D3DObject, np.ndarray)):
        return result
    raise fail(f"{what} failed", int(result))


def _pool(options: int) -> int:
    if options & D3DXMESH_VB_MANAGED:
        return D3DPOOL_MANAGED
    if options & D3DXMESH_VB_SYSTEMMEM:
        return D3DPOOL_SYSTEMMEM
    return D3DPOOL_DEFAULT


_DECL_OF_TEXCOORD = {
    1: D3DDECLTYPE_FLOAT1,
    2: D3DDECLTYPE_FLOAT2,
    3: D3DDECLTYPE_FLOAT3,
    4: D3DDECLTYPE_FLOAT4,
}


def declaration_of_fvf(fvf: int) -> list[D3DVERTEXELEMENT9]:
    """The declaration D3DX gives a mesh of ``fvf`` (D3DXDeclaratorFromFVF's), D3DDECL_END() last."""
    layout = decode_fvf(fvf)
    elements: list[D3DVERTEXELEMENT9] = []
    if layout.position_kind is PositionKind.XYZRHW:
        elements.append(D3DVERTEXELEMENT9(0, 0, D3DDECLTYPE_FLOAT4, 0, D3DDECLUSAGE_POSITIONT, 0))
    elif layout.position_kind is not PositionKind.NONE:
        elements.append(D3DVERTEXELEMENT9(0, 0, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_POSITION, 0))
    if layout.normal >= 0:
        elements.append(D3DVERTEXELEMENT9(0, layout.normal, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_NORMAL, 0))
    if layout.psize >= 0:
        elements.append(D3DVERTEXELEMENT9(0, layout.psize, D3DDECLTYPE_FLOAT1, 0, D3DDECLUSAGE_PSIZE, 0))
    if layout.diffuse >= 0:
        elements.append(D3DVERTEXELEMENT9(0, layout.diffuse, D3DDECLTYPE_D3DCOLOR, 0, D3DDECLUSAGE_COLOR, 0))
    if layout.specular >= 0:
        elements.append(D3DVERTEXELEMENT9(0, layout.specular, D3DDECLTYPE_D3DCOLOR, 0, D3DDECLUSAGE_COLOR, 1))
    for index, (offset, count) in enumerate(layout.texcoords):
        elements.append(
            D3DVERTEXELEMENT9(0, offset, _DECL_OF_TEXCOORD[count], 0, D3DDECLUSAGE_TEXCOORD, index)
        )
    elements.append(D3DDECL_END())
    return elements


def _key(element: D3DVERTEXELEMENT9) -> tuple[int, ...]:
    return (element.Stream, element.Offset, element.Type, element.Method, element.Usage, element.UsageIndex)


def fvf_of_declaration(declaration: Any) -> int:
    """The FVF whose declaration is ``declaration`` (elements up to D3DDECL_END()); ValueError if none is.

    The device here has no vertex declarations, so a mesh's vertices must be laid out as an FVF lays them
    out: position first, then normal, point size, diffuse, specular and texture coordinate sets 0.. in
    order, on stream 0 with no gaps (what D3DXFVFFromDeclarator accepts, less the blend weights).
    """
    elements: list[D3DVERTEXELEMENT9] = []
    for element in declaration:
        of_type("pDeclaration element", element, D3DVERTEXELEMENT9)
        if element.Stream == 0xFF:
            break
        elements.append(element)
    else:
        raise ValueError("the declaration does not end with D3DDECL_END()")
    fvf = 0
    usages = [(e.Usage, e.UsageIndex) for e in elements]
    if (D3DDECLUSAGE_POSITIONT, 0) in usages:
        fvf |= D3DFVF_XYZRHW
    elif (D3DDECLUSAGE_POSITION, 0) in usages:
        fvf |= D3DFVF_XYZ
    if (D3DDECLUSAGE_NORMAL, 0) in usages:
        fvf |= D3DFVF_NORMAL
    if (D3DDECLUSAGE_PSIZE, 0) in usages:
        fvf |= D3DFVF_PSIZE
    if (D3DDECLUSAGE_COLOR, 0) in usages:
        fvf |= D3DFVF_DIFFUSE
    if (D3DDECLUSAGE_COLOR, 1) in usages:
        fvf |= D3DFVF_SPECULAR
    sets = sorted(e.UsageIndex for e in elements if e.Usage == D3DDECLUSAGE_TEXCOORD)
    if sets != list(range(len(sets))):
        raise ValueError(f"texture coordinate sets {sets} are not 0, 1, ... in order")
    sizes = {e.UsageIndex: e.Type + 1 for e in elements if e.Usage == D3DDECLUSAGE_TEXCOORD}
    fvf |= len(sets) << D3DFVF_TEXCOUNT_SHIFT
    for index, size in sizes.items():
        if size not in (1, 2, 3, 4):
            raise ValueError(f"texture coordinate set {index} is not FLOAT1..FLOAT4")
        fvf |= {1: 3, 2: 0, 3: 1, 4: 2}[size] << (index * 2 + 16)
    if sorted(map(_key, elements)) != sorted(map(_key, declaration_of_fvf(fvf)[:-1])):
        raise ValueError(
            "the declaration is not laid out as an FVF (without vertex declarations here, a "
            "mesh's vertices must be)"
        )
    return fvf


class ID3DXMesh(D3DObject):
    """A D3DX mesh: a vertex buffer of one FVF, an index buffer, a DWORD attribute per face and the
    attribute table that OptimizeInplace(D3DXMESHOPT_ATTRSORT) makes."""

    _released_message = "the mesh was released"

    def __init__(
        self,
        device: Any,
        num_faces: int,
        num_vertices: int,
        options: int,
        fvf: int,
        declaration: list[D3DVERTEXELEMENT9] | None = None,
    ) -> None:
        super().__init__(owner=device)
        self._device = device
        self._fvf = fvf
        self._options = options
        self._stride = decode_fvf(fvf).size if declaration is None else declaration_vertex_size(declaration)
        # a declaration no FVF stands for (GetFVF 0), with D3DDECL_END() last, and the device's object of it
        self._declaration = declaration
        self._device_declaration: Any = None
        self._num_vertices = num_vertices
        self._num_faces = num_faces
        index_format = D3DFMT_INDEX32 if options & D3DXMESH_32BIT else D3DFMT_INDEX16
        index_size = 4 if options & D3DXMESH_32BIT else 2
        pool = _pool(options)
        self._vb: IDirect3DVertexBuffer9 = _made(
            device.CreateVertexBuffer(num_vertices * self._stride, 0, fvf, pool), "CreateVertexBuffer"
        )
        try:
            self._ib: IDirect3DIndexBuffer9 = _made(
                device.CreateIndexBuffer(num_faces * 3 * index_size, 0, index_format, _pool(options >> 4)),
                "CreateIndexBuffer",
            )
        except BaseException:
            self._vb.Release()
            raise
        self._attributes = np.zeros(num_faces, dtype=np.uint32)
        # DrawSubset's runs of faces per attribute id, for the attribute buffer object they were found in;
        # a writable LockAttributeBuffer and its Unlock forget them
        self._runs: dict[int, list[tuple[int, int]]] = {}
        self._runs_of: np.ndarray | None = None
        self._attribute_table: list[D3DXATTRIBUTERANGE] = []

    @classmethod
    def from_arrays(
        cls,
        device: Any,
        fvf: int,
        vertices: np.ndarray,
        faces: np.ndarray,
        options: int = D3DXMESH_MANAGED,
        attributes: np.ndarray | None = None,
    ) -> ID3DXMesh:
        """A mesh holding ``vertices`` (raw bytes or float32 rows of the FVF) and ``faces`` ((F, 3))."""
        if faces.dtype == np.uint32:
            options |= D3DXMESH_32BIT
        raw = np.ascontiguousarray(vertices).view(np.uint8).reshape(-1)
        stride = decode_fvf(fvf).size
        mesh = cls(device, int(faces.shape[0]), raw.nbytes // stride, options, fvf)
        mesh.write_vertex_bytes(raw)
        mesh.write_indices(faces.reshape(-1))
        if attributes is not None:
            mesh._attributes[:] = attributes
        return mesh

    def write_vertex_bytes(self, raw: np.ndarray) -> None:
        _made(self._vb.Lock(0, 0, 0), "the vertex buffer's Lock").view(np.uint8)[:] = raw
        self._vb.Unlock()

    def vertex_bytes(self) -> np.ndarray:
        """A copy of the vertex buffer's bytes, (NumVertices, NumBytesPerVertex) uint8."""
        data = _made(self._vb.Lock(0, 0, D3DLOCK_READONLY), "the vertex buffer's Lock").view(np.uint8).copy()
        self._vb.Unlock()
        return data.reshape(self._num_vertices, self._stride)

    def write_indices(self, indices: np.ndarray) -> None:
        dtype = np.uint32 if self._options & D3DXMESH_32BIT else np.uint16
        _made(self._ib.Lock(0, 0, 0), "the index buffer's Lock").view(dtype)[:] = indices.astype(dtype)
        self._ib.Unlock()

    def faces(self) -> np.ndarray:
        """A copy of the index buffer as (NumFaces, 3) uint32."""
        dtype = np.uint32 if self._options & D3DXMESH_32BIT else np.uint16
        data = _made(self._ib.Lock(0, 0, D3DLOCK_READONLY), "the index buffer's Lock").view(dtype)
        faces = data.astype(np.uint32).reshape(-1, 3)
        self._ib.Unlock()
        return faces

    def attributes(self) -> np.ndarray:
        """A copy of the attribute buffer, one DWORD per face."""
        return self._attributes.copy()

    def positions(self) -> np.ndarray:
        return np.ascontiguousarray(self.vertex_bytes()[:, :12]).view(np.float32).reshape(-1, 3)

    @d3d_method
    def DrawSubset(self, AttribId: int) -> HRESULT:
        """HRESULT DrawSubset(DWORD AttribId)

        Sets the mesh's FVF, stream 0 and index buffer on the device, as D3DX does, then draws the faces
        whose attribute is AttribId: the attribute table's range after OptimizeInplace(ATTRSORT), else
        each run of such faces in the attribute buffer.
        """
        attribute = dword("AttribId", AttribId)
        device = self._device
        # D3D9: D3DX sets the mesh's vertex declaration, stream 0 (offset 0, the mesh's stride) and indices
        # first and leaves them set whatever follows: a draw that fails (outside BeginScene here) and a
        # subset the mesh lacks, which draws nothing, change them too (d3dx_probe drawsubset_outside_*,
        # drawsubset_absent_*, drawsubset_huge_id). With no vertex declarations here the mesh's FVF stands
        # for it, so GetFVF then reads the mesh's FVF where Wine reads 0 (Wine never turns a declaration
        # into an FVF; Windows does for position-only ones: Wine's d3d9 test_fvf_decl_conversion).
        if self._declaration is None:
            hr = device.SetFVF(self._fvf)
        else:
            if self._device_declaration is None:
                self._device_declaration = _made(
                    device.CreateVertexDeclaration(self._declaration), "CreateVertexDeclaration"
                )
            hr = device.SetVertexDeclaration(self._device_declaration)
        if hr == D3D_OK:
            hr = device.SetStreamSource(0, self._vb, 0, self._stride)
        if hr == D3D_OK:
            hr = device.SetIndices(self._ib)
        if hr != D3D_OK:
            return hr
        if self._attribute_table:
            for entry in self._attribute_table:
                if entry.AttribId == attribute and entry.FaceCount:
                    return device.DrawIndexedPrimitive(
                        D3DPT_TRIANGLELIST,
                        0,
                        entry.VertexStart,
                        entry.VertexCount,
                        entry.FaceStart * 3,
                        entry.FaceCount,
                    )
            return D3D_OK
        for start, count in self._face_runs(attribute):
            hr = device.DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, 0, self._num_vertices, start * 3, count)
            if hr != D3D_OK:
                return hr
        return D3D_OK

    def _face_runs(self, attribute: int) -> list[tuple[int, int]]:
        """(first face, face count) of each run of faces whose attribute is ``attribute``."""
        if self._runs_of is not self._attributes:
            self._runs, self._runs_of = {}, self._attributes
        runs = self._runs.get(attribute)
        if runs is None:
            hits = self._attributes == attribute
            edges = np.flatnonzero(np.diff(np.concatenate(([0], hits.astype(np.int8), [0]))))
            starts, stops = edges[::2], edges[1::2]
            runs = [(int(start), int(stop - start)) for start, stop in zip(starts, stops, strict=True)]
            self._runs[attribute] = runs
        return runs

    def GetNumVertices(self) -> int:
        """DWORD GetNumVertices()"""
        return self._num_vertices

    def GetNumFaces(self) -> int:
        """DWORD GetNumFaces()"""
        return self._num_faces

    def GetFVF(self) -> int:
        """DWORD GetFVF()"""
        return self._fvf

    def GetOptions(self) -> int:
        """DWORD GetOptions()"""
        return self._options

    def GetNumBytesPerVertex(self) -> int:
        """DWORD GetNumBytesPerVertex()"""
        return self._stride

    @d3d_method
    def GetDeclaration(self) -> list[D3DVERTEXELEMENT9]:
        """HRESULT GetDeclaration(D3DVERTEXELEMENT9 Declaration[MAX_FVF_DECL_SIZE]): the elements, with
        D3DDECL_END() last."""
        if self._declaration is not None:
            return [copy.copy(element) for element in self._declaration]
        return declaration_of_fvf(self._fvf)

    def GetDevice(self) -> Any:
        """HRESULT GetDevice(LPDIRECT3DDEVICE9 *ppDevice)"""
        return self._device

    def GetVertexBuffer(self) -> IDirect3DVertexBuffer9:
        """HRESULT GetVertexBuffer(LPDIRECT3DVERTEXBUFFER9 *ppVB)"""
        return self._vb

    def GetIndexBuffer(self) -> IDirect3DIndexBuffer9:
        """HRESULT GetIndexBuffer(LPDIRECT3DINDEXBUFFER9 *ppIB)"""
        return self._ib

    @d3d_method
    def LockVertexBuffer(self, Flags: int = 0) -> np.ndarray:
        """HRESULT LockVertexBuffer(DWORD Flags, LPVOID *ppData)"""
        return self._vb.Lock(0, 0, dword("Flags", Flags))

    def UnlockVertexBuffer(self) -> HRESULT:
        """HRESULT UnlockVertexBuffer()"""
        return self._vb.Unlock()

    @d3d_method
    def LockIndexBuffer(self, Flags: int = 0) -> np.ndarray:
        """HRESULT LockIndexBuffer(DWORD Flags, LPVOID *ppData)"""
        return self._ib.Lock(0, 0, dword("Flags", Flags))

    def UnlockIndexBuffer(self) -> HRESULT:
        """HRESULT UnlockIndexBuffer()"""
        return self._ib.Unlock()

    @d3d_method
    def LockAttributeBuffer(self, Flags: int = 0) -> np.ndarray:
        """HRESULT LockAttributeBuffer(DWORD Flags, DWORD **ppData): the attributes as a writable uint32
        array, one per face."""
        flags = dword("Flags", Flags)
        view = self._attributes.view()
        if flags & D3DLOCK_READONLY:
            view.flags.writeable = False
        else:
            # D3D9: a lock that may write drops the attribute table (oracle: mesh_probe special
            # attribute_table_after_attribute_lock).
            self._attribute_table = []
            self._runs = {}
        return view

    @d3d_method
    def UnlockAttributeBuffer(self) -> HRESULT:
        """HRESULT UnlockAttributeBuffer()"""
        self._runs = {}
        return D3D_OK

    @d3d_method
    def GetAttributeTable(self) -> list[D3DXATTRIBUTERANGE]:
        """HRESULT GetAttributeTable(D3DXATTRIBUTERANGE *pAttribTable, DWORD *pAttribTableSize): the
        entries (empty until OptimizeInplace sorts the faces by attribute)."""
        return [copy.copy(entry) for entry in self._attribute_table]

    @d3d_method
    def SetAttributeTable(self, pAttribTable: Any, cAttribTableSize: int | None = None) -> HRESULT:
        """HRESULT SetAttributeTable(const D3DXATTRIBUTERANGE *pAttribTable, DWORD cAttribTableSize)"""
        entries = list(pAttribTable or [])
        count = len(entries) if cAttribTableSize is None else dword("cAttribTableSize", cAttribTableSize)
        self._attribute_table = [
            copy.copy(of_type("pAttribTable", e, D3DXATTRIBUTERANGE)) for e in entries[:count]
        ]
        return D3D_OK

    @d3d_method
    def OptimizeInplace(
        self,
        Flags: int,
        pAdjacencyIn: Any = None,
        pAdjacencyOut: Any = None,
        pFaceRemap: Any = None,
        ppVertexRemap: Any = None,
    ) -> HRESULT:
        """HRESULT OptimizeInplace(DWORD Flags, const DWORD *pAdjacencyIn, DWORD *pAdjacencyOut,
        DWORD *pFaceRemap, LPD3DXBUFFER *ppVertexRemap)

        Sorts the faces by attribute (stable) and builds the attribute table, for D3DXMESHOPT_ATTRSORT and
        the flags that imply it (VERTEXCACHE, STRIPREORDER); COMPACT alone changes nothing here. Vertices
        keep their order. pAdjacencyOut and pFaceRemap, when lists, receive the new adjacency and for each
        new face its old index.
        """
        flags = dword("Flags", Flags)
        if not flags & (D3DXMESHOPT_ATTRSORT | D3DXMESHOPT_VERTEXCACHE | D3DXMESHOPT_STRIPREORDER):
            return D3D_OK
        # D3D9: ATTRSORT keeps the faces of each attribute in their order and leaves the vertices where
        # they are; an entry's vertex range spans its faces' lowest to highest index (oracle: mesh_probe
        # special optimize_attrsort).
        order = np.argsort(self._attributes, kind="stable")
        faces = self.faces()[order]
        self.write_indices(faces.reshape(-1))
        self._attributes = self._attributes[order]
        self._attribute_table = _attribute_table(self._attributes, faces)
        if pAdjacencyIn is not None and isinstance(pAdjacencyOut, list):
            old = np.asarray(pAdjacencyIn, dtype=np.uint32).reshape(-1, 3)[order]
            new_index = np.empty(len(order), dtype=np.uint32)
            new_index[order] = np.arange(len(order), dtype=np.uint32)
            remapped = np.where(old == NO_NEIGHBOUR, NO_NEIGHBOUR, new_index[np.minimum(old, len(order) - 1)])
            pAdjacencyOut[:] = [int(v) for v in remapped.reshape(-1)]
        if isinstance(pFaceRemap, list):
            pFaceRemap[:] = [int(v) for v in order]
        return D3D_OK

    @d3d_method
    def GenerateAdjacency(self, Epsilon: float) -> np.ndarray:
        """HRESULT GenerateAdjacency(FLOAT Epsilon, DWORD *pAdjacency): three neighbours per face
        (0xFFFFFFFF for none). Vertices at the same position count as one (Epsilon 0 only: other values
        are accepted and treated as 0 here)."""
        float32("Epsilon", Epsilon)
        return adjacency_of(self.positions(), self.faces())

    @d3d_method
    def CloneMeshFVF(self, Options: int, FVF: int, pDevice: Any) -> ID3DXMesh:
        """HRESULT CloneMeshFVF(DWORD Options, DWORD FVF, LPDIRECT3DDEVICE9 pD3DDevice,
        LPD3DXMESH *ppCloneMesh)

        Components both FVFs have are copied, the others are zero (oracle: mesh_probe special clone_fvf);
        faces, attributes and the attribute table are copied.
        """
        options, fvf = dword("Options", Options), dword("FVF", FVF)
        device = _device(pDevice)
        if not fvf_is_valid(fvf) or not decode_fvf(fvf).size:
            raise fail(f"FVF {fvf:#x} is not a vertex format")
        clone = ID3DXMesh(device, self._num_faces, self._num_vertices, options, fvf)
        clone.write_vertex_bytes(_convert_vertices(self.vertex_bytes(), self._fvf, fvf).reshape(-1))
        clone.write_indices(self.faces().reshape(-1))
        clone._attributes[:] = self._attributes
        clone._attribute_table = [copy.copy(entry) for entry in self._attribute_table]
        return clone

    def Release(self) -> int:
        """ULONG Release()"""
        if not self._released:
            self._released = True
            self._vb.Release()
            self._ib.Release()
        return 0


def _attribute_table(attributes: np.ndarray, faces: np.ndarray) -> list[D3DXATTRIBUTERANGE]:
    table: list[D3DXATTRIBUTERANGE] = []
    start = 0
    while start < len(attributes):
        stop = start
        while stop < len(attributes) and attributes[stop] == attributes[start]:
            stop += 1
        used = faces[start:stop]
        low, high = int(used.min()), int(used.max())
        table.append(D3DXATTRIBUTERANGE(int(attributes[start]), start, stop - start, low, high - low + 1))
        start = stop
    return table


def _components(fvf: int) -> dict[str, tuple[int, int]]:
    """(offset, byte size) of each component of an FVF vertex."""
    layout = decode_fvf(fvf)
    found = {}
    for name, fmt, offset in layout.fields():
        found[name] = (offset, np.dtype(fmt).itemsize)  # type: ignore[call-overload]
    return found


def _convert_vertices(source: np.ndarray, source_fvf: int, fvf: int) -> np.ndarray:
    """(N, stride) uint8 vertices of ``source_fvf`` laid out as ``fvf``, absent components zero."""
    size = decode_fvf(fvf).size
    out = np.zeros((source.shape[0], size), dtype=np.uint8)
    have = _components(source_fvf)
    for name, (offset, nbytes) in _components(fvf).items():
        if name in have:
            src_offset, src_bytes = have[name]
            n = min(nbytes, src_bytes)
            out[:, offset : offset + n] = source[:, src_offset : src_offset + n]
    return out


def adjacency_of(positions: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """For each face edge (v0 v1, v1 v2, v2 v0) the other face with the same edge reversed, vertices at one
    position being one point; 0xFFFFFFFF where there is none (D3DX's GenerateAdjacency(0))."""
    # D3D9: duplicated vertices (a vertex split for its normals) still join their faces (oracle:
    # mesh_probe full.x adjacency).
    reps: dict[bytes, int] = {}
    point = np.array(
        [reps.setdefault(p.tobytes(), i) for i, p in enumerate(np.asarray(positions, np.float32))],
        dtype=np.int64,
    )
    edges: dict[tuple[int, int], list[tuple[int, int]]] = {}
    rep_faces = point[faces.astype(np.int64)] if len(faces) else np.zeros((0, 3), np.int64)
    for f, (a, b, c) in enumerate(rep_faces.tolist()):
        for k, edge in enumerate(((a, b), (b, c), (c, a))):
            edges.setdefault(edge, []).append((f, k))
    out = np.full((len(faces), 3), NO_NEIGHBOUR, dtype=np.uint32)
    # D3D9: an edge joins one neighbour only, the first unpaired one in face order (oracle: mesh_probe
    # dup_reuse, where a third face on an edge stays without a neighbour).
    for f, (a, b, c) in enumerate(rep_faces.tolist()):
        for k, (p, q) in enumerate(((a, b), (b, c), (c, a))):
            if out[f, k] != NO_NEIGHBOUR:
                continue
            for g, j in edges.get((q, p), ()):
                if g != f and out[g, j] == NO_NEIGHBOUR:
                    out[f, k], out[g, j] = g, f
                    break
    return out.reshape(-1)


def compute_normals(positions: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Each vertex's normal: the unit sum of the unit normals of its faces weighted by the face's angle
    at the vertex (D3DXComputeNormals; vertices are not joined by position)."""
    p = positions.astype(np.float64)
    total = np.zeros_like(p)
    for a, b, c in faces.astype(np.int64).tolist():
        normal = np.cross(p[b] - p[a], p[c] - p[a])
        length = np.linalg.norm(normal)
        if length == 0:
            continue
        normal /= length
        for i, j, k in ((a, b, c), (b, c, a), (c, a, b)):
            u, v = p[j] - p[i], p[k] - p[i]
            lengths = np.linalg.norm(u) * np.linalg.norm(v)
            if lengths:
                total[i] += normal * math.acos(max(-1.0, min(1.0, float(np.dot(u, v)) / lengths)))
    lengths = np.linalg.norm(total, axis=1)
    lengths[lengths == 0] = 1.0
    return (total / lengths[:, None]).astype(np.float32)


def _device(pDevice: Any) -> Any:
    """The ``LPDIRECT3DDEVICE9 pDevice`` of a D3DX function: a live IDirect3DDevice9."""
    if pDevice is None:
        raise fail("pDevice is NULL")
    if not isinstance(pDevice, D3DObject) or pDevice.interface_name != "IDirect3DDevice9":
        raise fail(f"pDevice must be an IDirect3DDevice9, got {type(pDevice).__name__}")
    pDevice.check_alive()
    return pDevice


def _mesh(device: Any, make: Any, *args: Any) -> ID3DXMesh:
    try:
        with np.errstate(invalid="ignore", over="ignore"):  # an infinite radius makes NaNs, as in C
            vertices, faces = make(*args)
        return ID3DXMesh.from_arrays(device, FVF_XYZ_NORMAL, vertices, faces)
    except shapes.MeshTooLarge as error:
        raise fail(str(error), E_OUTOFMEMORY) from None
    except ValueError as error:
        raise fail(str(error)) from None
    except MemoryError:
        raise fail(f"no memory for the mesh of {make.__name__}{args}", E_OUTOFMEMORY) from None


@d3dx_function
def D3DXCreateBox(
    pDevice: Any, Width: float, Height: float, Depth: float, ppAdjacency: Any = None
) -> ID3DXMesh:
    """HRESULT D3DXCreateBox(LPDIRECT3DDEVICE9 pDevice, FLOAT Width, FLOAT Height, FLOAT Depth,
    LPD3DXMESH *ppMesh, LPD3DXBUFFER *ppAdjacency)"""
    sizes = (float32("Width", Width), float32("Height", Height), float32("Depth", Depth))
    return _mesh(_device(pDevice), shapes.box_geometry, *sizes)


@d3dx_function
def D3DXCreateSphere(
    pDevice: Any, Radius: float, Slices: int, Stacks: int, ppAdjacency: Any = None
) -> ID3DXMesh:
    """HRESULT D3DXCreateSphere(LPDIRECT3DDEVICE9 pDevice, FLOAT Radius, UINT Slices, UINT Stacks,
    LPD3DXMESH *ppMesh, LPD3DXBUFFER *ppAdjacency)"""
    radius, slices, stacks = float32("Radius", Radius), uint("Slices", Slices), uint("Stacks", Stacks)
    return _mesh(_device(pDevice), shapes.sphere_geometry, radius, slices, stacks)


@d3dx_function
def D3DXCreateCylinder(
    pDevice: Any,
    Radius1: float,
    Radius2: float,
    Length: float,
    Slices: int,
    Stacks: int,
    ppAdjacency: Any = None,
) -> ID3DXMesh:
    """HRESULT D3DXCreateCylinder(LPDIRECT3DDEVICE9 pDevice, FLOAT Radius1, FLOAT Radius2, FLOAT Length,
    UINT Slices, UINT Stacks, LPD3DXMESH *ppMesh, LPD3DXBUFFER *ppAdjacency)"""
    sizes = (float32("Radius1", Radius1), float32("Radius2", Radius2), float32("Length", Length))
    counts = (uint("Slices", Slices), uint("Stacks", Stacks))
    return _mesh(_device(pDevice), shapes.cylinder_geometry, *sizes, *counts)


@d3dx_function
def D3DXCreateTorus(
    pDevice: Any, InnerRadius: float, OuterRadius: float, Sides: int, Rings: int, ppAdjacency: Any = None
) -> ID3DXMesh:
    """HRESULT D3DXCreateTorus(LPDIRECT3DDEVICE9 pDevice, FLOAT InnerRadius, FLOAT OuterRadius, UINT Sides,
    UINT Rings, LPD3DXMESH *ppMesh, LPD3DXBUFFER *ppAdjacency)"""
    radii = (float32("InnerRadius", InnerRadius), float32("OuterRadius", OuterRadius))
    counts = (uint("Sides", Sides), uint("Rings", Rings))
    return _mesh(_device(pDevice), shapes.torus_geometry, *radii, *counts)


@d3dx_function
def D3DXCreateTeapot(pDevice: Any, ppAdjacency: Any = None) -> ID3DXMesh:
    """HRESULT D3DXCreateTeapot(LPDIRECT3DDEVICE9 pDevice, LPD3DXMESH *ppMesh, LPD3DXBUFFER *ppAdjacency)"""
    return _mesh(_device(pDevice), shapes.teapot_geometry)


SAVE_FORMATS = {D3DXIFF_BMP: "BMP", D3DXIFF_PNG: "PNG"}


def _save_box(rect: Any, surface: IDirect3DSurface9) -> tuple[int, int, int, int] | None:
    """pSrcRect as a crop box, None for the whole surface."""
    if rect is None:
        return None
    of_type("pSrcRect", rect, RECT)
    box = (rect.left, rect.top, rect.right, rect.bottom)
    # D3D9: a rectangle reaching outside the surface or inverted is rejected (d3dx_probe save_rect_beyond,
    # save_rect_negative, save_rect_inverted).
    if not (0 <= box[0] <= box[2] <= surface.width and 0 <= box[1] <= box[3] <= surface.height):
        raise fail(f"pSrcRect {box} is not inside the {surface.width}x{surface.height} surface")
    return box


@d3dx_function
def D3DXSaveSurfaceToFile(
    pDestFile: str,
    DestFormat: int,
    pSrcSurface: IDirect3DSurface9,
    pSrcPalette: Any = None,
    pSrcRect: Any = None,
) -> HRESULT:
    """HRESULT D3DXSaveSurfaceToFile(LPCTSTR pDestFile, D3DXIMAGE_FILEFORMAT DestFormat,
    LPDIRECT3DSURFACE9 pSrcSurface, const PALETTEENTRY *pSrcPalette, const RECT *pSrcRect)

    Writes BMP and PNG files (D3DX writes more formats; the others fail with D3DERR_INVALIDCALL here).
    """
    # D3D9: a NULL file name or surface, and an unknown format, give D3DERR_INVALIDCALL (d3dx_probe
    # save_null_file, save_null_surface, save_format_99).
    if pSrcSurface is None:
        raise fail("pSrcSurface is NULL")
    surface = of_type("pSrcSurface", pSrcSurface, IDirect3DSurface9)
    surface.check_alive()
    _device(surface.GetDevice())
    if pDestFile is None:
        raise fail("pDestFile is NULL")
    if not isinstance(pDestFile, (str, os.PathLike)):
        raise fail(f"pDestFile must be a file name, got {type(pDestFile).__name__}")
    fmt = dword("DestFormat", DestFormat)
    if fmt not in SAVE_FORMATS:
        raise fail(f"DestFormat {fmt} is not D3DXIFF_BMP (0) or D3DXIFF_PNG (3)")
    box = _save_box(pSrcRect, surface)
    if box is not None and (box[0] == box[2] or box[1] == box[3]):
        return D3D_OK  # D3D9: an empty rectangle succeeds (d3dx_probe save_rect_empty); no pixels to write
    image = surface.to_image() if box is None else surface.to_image().crop(box)
    try:
        image.save(os.fspath(pDestFile), format=SAVE_FORMATS[fmt])
    except OSError as error:
        raise fail(f"cannot write {os.fspath(pDestFile)!r}: {error}", E_FAIL) from None
    return D3D_OK


# --- creating, loading and saving meshes -----------------------------------------------------------------


def declaration_vertex_size(declaration: list[D3DVERTEXELEMENT9]) -> int:
    """D3DXGetDeclVertexSize's value: the bytes of stream 0 the elements reach."""
    known = [e for e in declaration if e.Stream == 0 and e.Type in DECLTYPE_SIZES]
    sizes = [DECLTYPE_SIZES[e.Type][1] + e.Offset for e in known]
    return max(sizes, default=0)


def _new_mesh(
    num_faces: Any,
    num_vertices: Any,
    options: Any,
    fvf: int,
    pDevice: Any,
    declaration: list[D3DVERTEXELEMENT9] | None = None,
) -> ID3DXMesh:
    faces, vertices, flags = (
        dword("NumFaces", num_faces),
        dword("NumVertices", num_vertices),
        dword("Options", options),
    )
    # D3D9: no faces, no vertices or no device is D3DERR_INVALIDCALL (oracle: mesh_probe special
    # create_mesh_fvf_zero_faces, _zero_vertices, _null_device); 70000 vertices with 16-bit indices succeed.
    if faces == 0 or vertices == 0:
        raise fail(f"NumFaces {faces} and NumVertices {vertices} must both be above 0")
    device = _device(pDevice)
    if declaration is None and (not fvf_is_valid(fvf) or not decode_fvf(fvf).size):
        raise fail(f"FVF {fvf:#x} is not a vertex format")
    try:
        return ID3DXMesh(device, faces, vertices, flags, fvf, declaration)
    except MemoryError:
        raise fail(f"no memory for a mesh of {faces} faces and {vertices} vertices", E_OUTOFMEMORY) from None


@d3dx_function
def D3DXCreateMeshFVF(NumFaces: int, NumVertices: int, Options: int, FVF: int, pD3DDevice: Any) -> ID3DXMesh:
    """HRESULT D3DXCreateMeshFVF(DWORD NumFaces, DWORD NumVertices, DWORD Options, DWORD FVF,
    LPDIRECT3DDEVICE9 pD3DDevice, LPD3DXMESH *ppMesh)

    The buffers start zeroed, the attributes 0, the attribute table empty.
    """
    return _new_mesh(NumFaces, NumVertices, Options, dword("FVF", FVF), pD3DDevice)


@d3dx_function
def D3DXCreateMesh(
    NumFaces: int, NumVertices: int, Options: int, pDeclaration: Any, pD3DDevice: Any
) -> ID3DXMesh:
    """HRESULT D3DXCreateMesh(DWORD NumFaces, DWORD NumVertices, DWORD Options,
    const D3DVERTEXELEMENT9 *pDeclaration, LPDIRECT3DDEVICE9 pD3DDevice, LPD3DXMESH *ppMesh)

    A declaration an FVF stands for (position, normal, point size, diffuse, specular, texture coordinates,
    laid out as the FVF lays them out) makes a mesh of that FVF (what GetFVF reports, oracle: mesh_probe
    special create_mesh_decl); any other makes a mesh of the declaration, on stream 0 (GetFVF 0, DrawSubset
    sets the declaration; the FVF-based helpers, CloneMeshFVF, D3DXComputeNormals and D3DXSaveMeshToX,
    read such a mesh as FVF 0).
    """
    if pDeclaration is None:
        raise fail("pDeclaration is NULL")
    elements: list[D3DVERTEXELEMENT9] = []
    for element in pDeclaration:
        of_type("pDeclaration element", element, D3DVERTEXELEMENT9)
        elements.append(copy.copy(element))
        if element.Stream == 0xFF:
            break
    else:
        raise fail("pDeclaration does not end with D3DDECL_END()")
    try:
        fvf = fvf_of_declaration(elements)
    except ValueError:
        streams = {e.Stream for e in elements[:-1]}
        if streams - {0}:
            raise fail(f"pDeclaration reads streams {sorted(streams)}: a mesh has stream 0 only") from None
        if not declaration_vertex_size(elements):
            raise fail("pDeclaration has no element") from None
        return _new_mesh(NumFaces, NumVertices, Options, 0, pD3DDevice, elements)
    return _new_mesh(NumFaces, NumVertices, Options, fvf, pD3DDevice)


@d3dx_function
def D3DXDeclaratorFromFVF(FVF: int) -> list[D3DVERTEXELEMENT9]:
    """HRESULT D3DXDeclaratorFromFVF(DWORD FVF, D3DVERTEXELEMENT9 pDeclarator[MAX_FVF_DECL_SIZE])

    The elements, D3DDECL_END() last: those the runtime makes of the FVF for GetVertexDeclaration (blend
    weights and indices included; oracle vertex_input_probe decl_after_fvf_*).
    """
    fvf = dword("FVF", FVF)
    if not fvf_is_valid(fvf):
        raise fail(f"FVF {fvf:#x} is not a vertex format")
    return [D3DVERTEXELEMENT9(*element) for element in runtime_declaration_of_fvf(fvf)] + [D3DDECL_END()]


@d3dx_function
def D3DXFVFFromDeclarator(pDeclarator: Any) -> int:
    """HRESULT D3DXFVFFromDeclarator(const D3DVERTEXELEMENT9 *pDeclarator, DWORD *pFVF)

    The FVF laid out as the declaration (position, normal, point size, diffuse, specular, texture
    coordinates in that order on stream 0), else D3DERR_INVALIDCALL.
    """
    if pDeclarator is None:
        raise fail("pDeclarator is NULL")
    try:
        return fvf_of_declaration(pDeclarator)
    except ValueError as error:
        raise fail(f"pDeclarator: {error}") from None


def _mesh_argument(pMesh: Any) -> ID3DXMesh:
    if pMesh is None:
        raise fail("pMesh is NULL")
    mesh = of_type("pMesh", pMesh, ID3DXMesh)
    mesh.check_alive()
    return mesh


@d3dx_function
def D3DXComputeNormals(pMesh: Any, pAdjacency: Any = None) -> HRESULT:
    """HRESULT D3DXComputeNormals(LPD3DXBASEMESH pMesh, const DWORD *pAdjacency)

    Writes each vertex's normal: its faces' unit normals weighted by their angles at the vertex, then
    normalized. pAdjacency is accepted and not used.
    """
    mesh = _mesh_argument(pMesh)
    layout = decode_fvf(mesh.GetFVF())
    # D3D9: a mesh without normals is D3DERR_INVALIDCALL (oracle: mesh_probe special
    # compute_normals_without_normal); the normals are weighted by angle, not area (special compute_normals).
    if not layout.has_normal:
        raise fail("the mesh has no normals (its FVF lacks D3DFVF_NORMAL)")
    raw = mesh.vertex_bytes()
    normals = compute_normals(mesh.positions(), mesh.faces())
    raw[:, layout.normal : layout.normal + 12] = normals.view(np.uint8).reshape(-1, 12)
    mesh.write_vertex_bytes(raw.reshape(-1))
    return D3D_OK


DEFAULT_MATERIAL = xfile.XMaterial((0.5, 0.5, 0.5, 0.0), 0.0, (0.5, 0.5, 0.5), (0.0, 0.0, 0.0))


def _d3dx_material(material: xfile.XMaterial, default: bool) -> D3DXMATERIAL:
    # D3D9: a loaded material's Ambient is black, its specular and emissive alpha 1; a file without
    # materials gets one of diffuse and specular 0.5 grey, everything's alpha 0 (oracle: mesh_probe
    # full.x, plain.x; Wine's d3dx9 test D3DXLoadMeshTest box_materials and default_materials, on Windows).
    alpha = 0.0 if default else 1.0
    return D3DXMATERIAL(
        D3DMATERIAL9(
            D3DCOLORVALUE(*material.face_color),
            D3DCOLORVALUE(0.0, 0.0, 0.0, alpha),
            D3DCOLORVALUE(*material.specular, alpha),
            D3DCOLORVALUE(*material.emissive, alpha),
            material.power,
        ),
        material.texture_filename,
    )


def _loaded_geometry(
    meshes: list[xfile.XMesh],
) -> tuple[int, np.ndarray, np.ndarray, np.ndarray, list[D3DXMATERIAL]]:
    """(FVF, (N, stride) uint8 vertices, (F, 3) faces, attributes, materials) of the meshes of a file."""
    has_normals = any(m.normals is not None for m in meshes)
    has_colors = any(m.colors is not None for m in meshes)
    has_texcoords = any(m.texcoords is not None for m in meshes)
    fvf = D3DFVF_XYZ | (D3DFVF_NORMAL if has_normals else 0) | (D3DFVF_DIFFUSE if has_colors else 0)
    fvf |= D3DFVF_TEX1 if has_texcoords else 0
    layout = decode_fvf(fvf)
    dtype = layout.numpy_dtype()
    chunks, all_faces, all_attributes = [], [], []
    materials: list[D3DXMATERIAL] = []
    base = 0
    for mesh in meshes:
        count = len(mesh.positions)
        matrix = mesh.transform.astype(np.float64)
        rows = np.zeros(count, dtype=dtype)
        rows["position"] = (np.c_[mesh.positions.astype(np.float64), np.ones(count)] @ matrix)[:, :3]
        if has_colors and mesh.colors is not None:
            rows["diffuse"] = mesh.colors
        if has_texcoords and mesh.texcoords is not None:
            rows["tex0"] = mesh.texcoords
        normal_of: list[int] = [-1] * count  # the normal index each vertex has taken
        duplicates: dict[tuple[int, int], int] = {}
        extra: list[tuple[int, int]] = []  # (source vertex, normal index) of each duplicate
        triangles: list[tuple[int, int, int]] = []
        attributes: list[int] = []
        face_normals = mesh.face_normals if has_normals and mesh.normals is not None else None
        for f, polygon in enumerate(mesh.faces):
            corners = list(polygon)
            if face_normals is not None:
                # D3D9: a vertex takes the normal of its first corner; a corner with another normal gets
                # a copy of the vertex appended, one per (vertex, normal) (oracle: mesh_probe full.x; Wine's
                # d3dx9 test D3DXLoadMeshTest box_vertex_buffer, on Windows).
                for k, (v, n) in enumerate(zip(polygon, face_normals[f], strict=True)):
                    if normal_of[v] in (-1, n):
                        normal_of[v] = n
                    else:
                        if (v, n) not in duplicates:
                            duplicates[(v, n)] = count + len(extra)
                            extra.append((v, n))
                        corners[k] = duplicates[(v, n)]
            # D3D9: a polygon is a fan from its first corner (oracle: mesh_probe plain.x, full.x).
            for k in range(1, len(corners) - 1):
                triangles.append((corners[0], corners[k], corners[k + 1]))
                index = mesh.material_indices[f] if mesh.material_indices else 0
                attributes.append(index + len(materials))
        if extra:
            rows = np.concatenate([rows, rows[[v for v, _ in extra]]])
        if face_normals is not None and mesh.normals is not None:
            # Normals go through the inverse transpose of the frames' 3x3 (not checked on Windows; Wine
            # moves them as points, translation included: oracle mesh_probe frames.x).
            linear = np.linalg.inv(matrix[:3, :3]).T if np.linalg.det(matrix[:3, :3]) else matrix[:3, :3]
            taken = np.array([*normal_of, *(n for _, n in extra)])
            normals = np.zeros((len(rows), 3))
            mask = taken >= 0
            normals[mask] = mesh.normals.astype(np.float64)[taken[mask]] @ linear.T
            if np.allclose(linear, np.eye(3)):
                normals[mask] = mesh.normals[taken[mask]]
            rows["normal"] = normals
        chunks.append(rows)
        all_faces.append(np.array(triangles, dtype=np.int64).reshape(-1, 3) + base)
        all_attributes.append(np.array(attributes, dtype=np.uint32))
        materials += [_d3dx_material(m, False) for m in mesh.materials]
        base += len(rows)
    if not materials:
        materials = [_d3dx_material(DEFAULT_MATERIAL, True)]
    vertices = np.concatenate(chunks)
    faces = np.concatenate(all_faces)
    attributes = np.concatenate(all_attributes)
    # D3D9: the loaded faces are sorted by material, stably, with no attribute table (oracle: mesh_probe
    # full.x: attribute_table 0).
    order = np.argsort(attributes, kind="stable")
    raw = vertices.view(np.uint8).reshape(len(vertices), layout.size)
    return fvf, raw, faces[order], attributes[order], materials


def _load(
    data: bytes, options: Any, pD3DDevice: Any
) -> tuple[ID3DXMesh, np.ndarray, list[D3DXMATERIAL], int]:
    flags = dword("Options", options)
    device = _device(pD3DDevice)
    try:
        meshes = xfile.parse_xfile(data)
    except xfile.XFileError as error:
        # D3D9: what D3DX cannot read fails with E_FAIL (oracle: mesh_probe truncated, unbalanced_brace,
        # no_mesh, letters_in_numbers; Wine's d3dx9 test D3DXLoadMeshTest empty_xfile, on Windows).
        raise fail(f"the .x file is malformed: {error}", error.hr) from None
    fvf, raw, faces, attributes, materials = _loaded_geometry(meshes)
    if len(raw) > 0xFFFF:
        flags |= D3DXMESH_32BIT
    mesh = ID3DXMesh(device, len(faces), len(raw), flags, fvf)
    mesh.write_vertex_bytes(raw.reshape(-1))
    mesh.write_indices(faces.reshape(-1))
    mesh._attributes[:] = attributes
    adjacency = adjacency_of(mesh.positions(), faces)
    return mesh, adjacency, materials, len(materials)


@d3dx_function
def D3DXLoadMeshFromX(
    pFilename: str, Options: int, pD3DDevice: Any
) -> tuple[ID3DXMesh, np.ndarray, list[D3DXMATERIAL], int]:
    """HRESULT D3DXLoadMeshFromX(LPCTSTR pFilename, DWORD Options, LPDIRECT3DDEVICE9 pD3DDevice,
    LPD3DXBUFFER *ppAdjacency, LPD3DXBUFFER *ppMaterials, LPD3DXBUFFER *ppEffectInstances,
    DWORD *pNumMaterials, LPD3DXMESH *ppMesh)

    Returns ``(mesh, adjacency, materials, number of materials)``: the adjacency as three DWORDs a face,
    the materials as D3DXMATERIAL (MatD3D, pTextureFilename). Every mesh of the file is merged into one,
    moved by its frames' FrameTransformMatrix.
    """
    if pFilename is None:
        raise fail("pFilename is NULL")
    if not isinstance(pFilename, (str, os.PathLike)):
        raise fail(f"pFilename must be a file name, got {type(pFilename).__name__}")
    _device(pD3DDevice)
    try:
        with open(os.fspath(pFilename), "rb") as handle:
            data = handle.read()
    except OSError as error:
        raise fail(f"cannot read {os.fspath(pFilename)!r}: {error.strerror}", D3DXERR_INVALIDDATA) from None
    return _load(data, Options, pD3DDevice)


@d3dx_function
def D3DXLoadMeshFromXInMemory(
    Memory: bytes, SizeOfMemory: int, Options: int, pD3DDevice: Any
) -> tuple[ID3DXMesh, np.ndarray, list[D3DXMATERIAL], int]:
    """HRESULT D3DXLoadMeshFromXInMemory(LPCVOID Memory, DWORD SizeOfMemory, DWORD Options,
    LPDIRECT3DDEVICE9 pD3DDevice, LPD3DXBUFFER *ppAdjacency, LPD3DXBUFFER *ppMaterials,
    LPD3DXBUFFER *ppEffectInstances, DWORD *pNumMaterials, LPD3DXMESH *ppMesh)

    As D3DXLoadMeshFromX, from the first SizeOfMemory bytes of Memory.
    """
    size = dword("SizeOfMemory", SizeOfMemory)
    # D3D9: NULL memory or a size of 0 is D3DERR_INVALIDCALL (Wine's d3dx9 test D3DXLoadMeshTest, on Windows).
    if Memory is None or size == 0:
        raise fail("Memory is NULL or SizeOfMemory is 0")
    if not isinstance(Memory, (bytes, bytearray, memoryview)):
        raise fail(f"Memory must be bytes, got {type(Memory).__name__}")
    data = bytes(Memory)
    if size > len(data):
        raise fail(f"SizeOfMemory {size} is past the {len(data)} bytes of Memory")
    return _load(data[:size], Options, pD3DDevice)


def _xmesh_of(mesh: ID3DXMesh, materials: list[D3DXMATERIAL]) -> xfile.XMesh:
    layout = decode_fvf(mesh.GetFVF())
    raw = mesh.vertex_bytes()
    rows = np.ascontiguousarray(raw).view(layout.numpy_dtype()).reshape(-1)
    faces = mesh.faces()
    out = xfile.XMesh(np.asarray(rows["position"], np.float32)[:, :3].copy(), faces.tolist())
    if layout.has_normal:
        out.normals = np.asarray(rows["normal"], np.float32).copy()
        out.face_normals = faces.tolist()
    if layout.texcoords and layout.texcoords[0][1] == 2:
        out.texcoords = np.asarray(rows["tex0"], np.float32).copy()
    if layout.has_diffuse:
        out.colors = np.asarray(rows["diffuse"], np.uint32).copy()
    out.material_indices = [int(a) for a in mesh.attributes()]
    for m in materials:
        d = of_type("pMaterials element", m, D3DXMATERIAL).MatD3D
        out.materials.append(
            xfile.XMaterial(
                (d.Diffuse.r, d.Diffuse.g, d.Diffuse.b, d.Diffuse.a),
                d.Power,
                (d.Specular.r, d.Specular.g, d.Specular.b),
                (d.Emissive.r, d.Emissive.g, d.Emissive.b),
                m.pTextureFilename,
            )
        )
    return out


@d3dx_function
def D3DXSaveMeshToX(
    pFilename: str,
    pMesh: Any,
    pAdjacency: Any = None,
    pMaterials: Any = None,
    pEffectInstances: Any = None,
    NumMaterials: int = 0,
    Format: int = D3DXF_FILEFORMAT_TEXT,
) -> HRESULT:
    """HRESULT D3DXSaveMeshToX(LPCTSTR pFilename, LPD3DXMESH pMesh, const DWORD *pAdjacency,
    const D3DXMATERIAL *pMaterials, const D3DXEFFECTINSTANCE *pEffectInstances, DWORD NumMaterials,
    DWORD Format)

    Writes a Mesh with MeshNormals, MeshTextureCoords (a first set of two floats), MeshVertexColors and a
    MeshMaterialList of the NumMaterials materials, as text (D3DXF_FILEFORMAT_TEXT) or binary
    (D3DXF_FILEFORMAT_BINARY); compressed files are not written here (D3DERR_INVALIDCALL).
    """
    mesh = _mesh_argument(pMesh)
    if pFilename is None:
        raise fail("pFilename is NULL")
    count = dword("NumMaterials", NumMaterials)
    fmt = dword("Format", Format)
    if fmt not in (D3DXF_FILEFORMAT_TEXT, D3DXF_FILEFORMAT_BINARY):
        raise fail(f"Format {fmt} is not D3DXF_FILEFORMAT_BINARY (0) or D3DXF_FILEFORMAT_TEXT (1)")
    materials = list(pMaterials or [])[:count]
    if len(materials) < count:
        raise fail(f"NumMaterials {count} but pMaterials holds {len(materials)}")
    data = xfile.write_xfile([_xmesh_of(mesh, materials)], binary=fmt == D3DXF_FILEFORMAT_BINARY)
    try:
        with open(os.fspath(pFilename), "wb") as handle:
            handle.write(data)
    except OSError as error:
        raise fail(f"cannot write {os.fspath(pFilename)!r}: {error.strerror}", E_FAIL) from None
    return D3D_OK
