"""ID3DXMesh and the D3DX shape constructors, on top of the device's vertex and index buffers."""

from __future__ import annotations

from typing import Any

import numpy as np

from ..constants import (
    D3D_OK,
    D3DERR_INVALIDCALL,
    D3DFMT_INDEX16,
    D3DFMT_INDEX32,
    D3DFVF_NORMAL,
    D3DFVF_XYZ,
    D3DPOOL_MANAGED,
    D3DPT_TRIANGLELIST,
    D3DXIFF_BMP,
    D3DXIFF_PNG,
    HRESULT,
)
from ..errors import D3DError
from ..interface import D3DObject, d3d_method
from ..resources import IDirect3DIndexBuffer9, IDirect3DSurface9, IDirect3DVertexBuffer9
from . import shapes

FVF_XYZ_NORMAL = D3DFVF_XYZ | D3DFVF_NORMAL
BYTES_PER_VERTEX = 24  # D3DFVF_XYZ | D3DFVF_NORMAL: six floats


class ID3DXMesh(D3DObject):
    """A D3DX mesh: one vertex buffer (D3DFVF_XYZ | D3DFVF_NORMAL), one index buffer, one subset."""

    _released_message = "the mesh was released"

    def __init__(self, device: Any, vertices: np.ndarray, faces: np.ndarray) -> None:
        super().__init__(owner=device)
        self._device = device
        self._fvf = FVF_XYZ_NORMAL
        self._num_vertices = int(vertices.shape[0])
        self._num_faces = int(faces.shape[0])
        index_format = D3DFMT_INDEX32 if faces.dtype == np.uint32 else D3DFMT_INDEX16
        self._vb: IDirect3DVertexBuffer9 = device.CreateVertexBuffer(
            vertices.nbytes, 0, self._fvf, D3DPOOL_MANAGED
        )
        self._ib: IDirect3DIndexBuffer9 = device.CreateIndexBuffer(
            faces.nbytes, 0, index_format, D3DPOOL_MANAGED
        )
        self._vb.Lock(0, 0, 0).view(np.uint8)[:] = (
            np.ascontiguousarray(vertices, dtype=np.float32).view(np.uint8).reshape(-1)
        )
        self._vb.Unlock()
        self._ib.Lock(0, 0, 0).view(np.uint8)[:] = np.ascontiguousarray(faces).view(np.uint8).reshape(-1)
        self._ib.Unlock()

    @d3d_method
    def DrawSubset(self, AttribId: int) -> HRESULT:
        """HRESULT DrawSubset(DWORD AttribId)

        Sets the mesh's FVF, stream 0 and index buffer on the device, as D3DX does, then draws.
        """
        if AttribId != 0:
            return D3D_OK  # D3DX: a subset the mesh lacks draws nothing
        device = self._device
        device.SetFVF(self._fvf)
        device.SetStreamSource(0, self._vb, 0, BYTES_PER_VERTEX)
        device.SetIndices(self._ib)
        return device.DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, 0, self._num_vertices, 0, self._num_faces)

    def GetNumVertices(self) -> int:
        """DWORD GetNumVertices()"""
        return self._num_vertices

    def GetNumFaces(self) -> int:
        """DWORD GetNumFaces()"""
        return self._num_faces

    def GetFVF(self) -> int:
        """DWORD GetFVF()"""
        return self._fvf

    def GetNumBytesPerVertex(self) -> int:
        """DWORD GetNumBytesPerVertex()"""
        return BYTES_PER_VERTEX

    def GetVertexBuffer(self) -> IDirect3DVertexBuffer9:
        """HRESULT GetVertexBuffer(LPDIRECT3DVERTEXBUFFER9 *ppVB)"""
        return self._vb

    def GetIndexBuffer(self) -> IDirect3DIndexBuffer9:
        """HRESULT GetIndexBuffer(LPDIRECT3DINDEXBUFFER9 *ppIB)"""
        return self._ib

    @d3d_method
    def LockVertexBuffer(self, Flags: int = 0) -> np.ndarray:
        """HRESULT LockVertexBuffer(DWORD Flags, LPVOID *ppData)"""
        return self._vb.Lock(0, 0, Flags)

    def UnlockVertexBuffer(self) -> HRESULT:
        """HRESULT UnlockVertexBuffer()"""
        return self._vb.Unlock()

    @d3d_method
    def LockIndexBuffer(self, Flags: int = 0) -> np.ndarray:
        """HRESULT LockIndexBuffer(DWORD Flags, LPVOID *ppData)"""
        return self._ib.Lock(0, 0, Flags)

    def UnlockIndexBuffer(self) -> HRESULT:
        """HRESULT UnlockIndexBuffer()"""
        return self._ib.Unlock()

    def Release(self) -> int:
        """ULONG Release()"""
        if not self._released:
            self._released = True
            self._vb.Release()
            self._ib.Release()
        return 0


def _mesh(device: Any, method: str, make: Any, *args: Any) -> ID3DXMesh:
    if device is None:
        raise D3DError(D3DERR_INVALIDCALL, f"{method}: pDevice is NULL")
    try:
        vertices, faces = make(*args)
    except ValueError as error:
        raise D3DError(D3DERR_INVALIDCALL, f"{method}: {error}") from None
    return ID3DXMesh(device, vertices, faces)


def D3DXCreateBox(
    pDevice: Any, Width: float, Height: float, Depth: float, ppAdjacency: Any = None
) -> ID3DXMesh:
    """HRESULT D3DXCreateBox(LPDIRECT3DDEVICE9 pDevice, FLOAT Width, FLOAT Height, FLOAT Depth,
    LPD3DXMESH *ppMesh, LPD3DXBUFFER *ppAdjacency)"""
    return _mesh(pDevice, "D3DXCreateBox", shapes.box_geometry, Width, Height, Depth)


def D3DXCreateSphere(
    pDevice: Any, Radius: float, Slices: int, Stacks: int, ppAdjacency: Any = None
) -> ID3DXMesh:
    """HRESULT D3DXCreateSphere(LPDIRECT3DDEVICE9 pDevice, FLOAT Radius, UINT Slices, UINT Stacks,
    LPD3DXMESH *ppMesh, LPD3DXBUFFER *ppAdjacency)"""
    return _mesh(pDevice, "D3DXCreateSphere", shapes.sphere_geometry, Radius, Slices, Stacks)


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
    return _mesh(
        pDevice, "D3DXCreateCylinder", shapes.cylinder_geometry, Radius1, Radius2, Length, Slices, Stacks
    )


def D3DXCreateTorus(
    pDevice: Any, InnerRadius: float, OuterRadius: float, Sides: int, Rings: int, ppAdjacency: Any = None
) -> ID3DXMesh:
    """HRESULT D3DXCreateTorus(LPDIRECT3DDEVICE9 pDevice, FLOAT InnerRadius, FLOAT OuterRadius, UINT Sides,
    UINT Rings, LPD3DXMESH *ppMesh, LPD3DXBUFFER *ppAdjacency)"""
    return _mesh(pDevice, "D3DXCreateTorus", shapes.torus_geometry, InnerRadius, OuterRadius, Sides, Rings)


def D3DXCreateTeapot(pDevice: Any, ppAdjacency: Any = None) -> ID3DXMesh:
    """HRESULT D3DXCreateTeapot(LPDIRECT3DDEVICE9 pDevice, LPD3DXMESH *ppMesh, LPD3DXBUFFER *ppAdjacency)"""
    return _mesh(pDevice, "D3DXCreateTeapot", shapes.teapot_geometry)


def D3DXSaveSurfaceToFile(
    pDestFile: str,
    DestFormat: int,
    pSrcSurface: IDirect3DSurface9,
    pSrcPalette: Any = None,
    pSrcRect: Any = None,
) -> HRESULT:
    """HRESULT D3DXSaveSurfaceToFile(LPCTSTR pDestFile, D3DXIMAGE_FILEFORMAT DestFormat,
    LPDIRECT3DSURFACE9 pSrcSurface, const PALETTEENTRY *pSrcPalette, const RECT *pSrcRect)"""
    if not isinstance(pSrcSurface, IDirect3DSurface9):
        raise D3DError(D3DERR_INVALIDCALL, "D3DXSaveSurfaceToFile: pSrcSurface must be an IDirect3DSurface9")
    formats = {D3DXIFF_BMP: "BMP", D3DXIFF_PNG: "PNG"}
    if DestFormat not in formats:
        raise D3DError(
            D3DERR_INVALIDCALL,
            f"D3DXSaveSurfaceToFile: DestFormat {DestFormat} is not D3DXIFF_BMP (0) or D3DXIFF_PNG (3)",
        )
    image = pSrcSurface.to_image()
    if pSrcRect is not None:
        image = image.crop((pSrcRect.left, pSrcRect.top, pSrcRect.right, pSrcRect.bottom))
    image.save(str(pDestFile), format=formats[DestFormat])
    return D3D_OK
