"""ID3DXMesh and the D3DX shape constructors, on top of the device's vertex and index buffers.

The D3DX functions take their arguments as C would (``arguments``' rules: a UINT that does not fit, a
float that is not a number fail) and share their device's error mode: on an ``errors="return"`` device a
failure returns the HRESULT, as D3DX's functions do.
"""

from __future__ import annotations

import os
from typing import Any

import numpy as np

from ..arguments import dword, float32, of_type, uint
from ..constants import (
    D3D_OK,
    D3DFMT_INDEX16,
    D3DFMT_INDEX32,
    D3DFVF_NORMAL,
    D3DFVF_XYZ,
    D3DPOOL_MANAGED,
    D3DPT_TRIANGLELIST,
    D3DXIFF_BMP,
    D3DXIFF_PNG,
    E_FAIL,
    E_OUTOFMEMORY,
    HRESULT,
)
from ..interface import D3DObject, d3d_method, d3dx_function, fail
from ..resources import IDirect3DIndexBuffer9, IDirect3DSurface9, IDirect3DVertexBuffer9
from ..structs import RECT
from . import shapes

FVF_XYZ_NORMAL = D3DFVF_XYZ | D3DFVF_NORMAL
BYTES_PER_VERTEX = 24  # D3DFVF_XYZ | D3DFVF_NORMAL: six floats


def _made(result: Any, what: str) -> Any:
    """The object a device call made, or the failure its HRESULT (an errors="return" device's) stands for."""
    if isinstance(result, (D3DObject, np.ndarray)):
        return result
    raise fail(f"{what} failed", int(result))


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
        self._vb: IDirect3DVertexBuffer9 = _made(
            device.CreateVertexBuffer(vertices.nbytes, 0, self._fvf, D3DPOOL_MANAGED), "CreateVertexBuffer"
        )
        try:
            self._ib: IDirect3DIndexBuffer9 = _made(
                device.CreateIndexBuffer(faces.nbytes, 0, index_format, D3DPOOL_MANAGED), "CreateIndexBuffer"
            )
        except BaseException:
            self._vb.Release()
            raise
        self._fill(vertices, faces)

    def _fill(self, vertices: np.ndarray, faces: np.ndarray) -> None:
        _made(self._vb.Lock(0, 0, 0), "the vertex buffer's Lock").view(np.uint8)[:] = (
            np.ascontiguousarray(vertices, dtype=np.float32).view(np.uint8).reshape(-1)
        )
        self._vb.Unlock()
        _made(self._ib.Lock(0, 0, 0), "the index buffer's Lock").view(np.uint8)[:] = (
            np.ascontiguousarray(faces).view(np.uint8).reshape(-1)
        )
        self._ib.Unlock()

    @d3d_method
    def DrawSubset(self, AttribId: int) -> HRESULT:
        """HRESULT DrawSubset(DWORD AttribId)

        Sets the mesh's FVF, stream 0 and index buffer on the device, as D3DX does, then draws the subset.
        """
        attribute = dword("AttribId", AttribId)
        device = self._device
        # D3D9: D3DX sets the mesh's vertex declaration, stream 0 (offset 0, stride 24) and indices first and
        # leaves them set whatever follows: a draw that fails (outside BeginScene here) and a subset the
        # mesh lacks, which draws nothing, change them too (d3dx_probe drawsubset_outside_*,
        # drawsubset_absent_*, drawsubset_huge_id). With no vertex declarations here the mesh's FVF stands
        # for it, so GetFVF then reads D3DFVF_XYZ | D3DFVF_NORMAL where Wine reads 0 (Wine never turns a
        # declaration into an FVF; Windows does for position-only ones: Wine's d3d9 test_fvf_decl_conversion).
        hr = device.SetFVF(self._fvf)
        if hr == D3D_OK:
            hr = device.SetStreamSource(0, self._vb, 0, BYTES_PER_VERTEX)
        if hr == D3D_OK:
            hr = device.SetIndices(self._ib)
        if hr != D3D_OK or attribute != 0:  # every face is in subset 0
            return hr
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

    def Release(self) -> int:
        """ULONG Release()"""
        if not self._released:
            self._released = True
            self._vb.Release()
            self._ib.Release()
        return 0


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
        return ID3DXMesh(device, vertices, faces)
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
