"""Vertex buffers, index buffers and surfaces: CPU memory that the device hands to a backend."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, Protocol

import numpy as np

from .arguments import dword, of_type, uint
from .constants import (
    D3D_OK,
    D3DERR_INVALIDCALL,
    D3DFMT_INDEX16,
    D3DFMT_VERTEXDATA,
    D3DFMT_X8R8G8B8,
    D3DLOCK_READONLY,
    D3DRTYPE_INDEXBUFFER,
    D3DRTYPE_SURFACE,
    D3DRTYPE_VERTEXBUFFER,
    HRESULT,
)
from .errors import D3DError
from .fvf import decode_fvf
from .interface import ReferenceCounted, d3d_method, fail
from .structs import D3DINDEXBUFFER_DESC, D3DLOCKED_RECT, D3DSURFACE_DESC, D3DVERTEXBUFFER_DESC, RECT
from .vertex_memory import VertexArray

if TYPE_CHECKING:
    from PIL import Image


class BackendSeam(Protocol):
    """What a resource may ask of the backend behind its device."""

    def read_target_bgra(self, target: Any, out: np.ndarray) -> None:
        """Reads a render target into ``out`` ((H, 4 W) uint8) in D3DFMT_X8R8G8B8's byte order."""

    def forget_buffer(self, buffer: Any) -> None:
        """Frees what the backend keeps for a released buffer."""

    def write_target_bgra(self, target: Any, x: int, y: int, bgra: np.ndarray) -> None:
        """Writes (h, 4 w) uint8 pixels in D3DFMT_A8R8G8B8's byte order at (x, y) of a colour buffer."""

    def release_buffer(self, buffer: Any) -> None:
        """Frees a colour or depth-stencil buffer of the backend's."""

    def before_cpu_write(self) -> None:
        """The CPU is about to write memory that recorded draws may read: they run first."""


class Resource(ReferenceCounted):
    """Reference counting and the released-object check shared by every resource.

    ``device`` is the creating IDirect3DDevice9 (GetDevice returns it; the resource shares its error
    mode), ``seam`` what the resource may ask of the backend.
    """

    def __init__(self, device: Any, seam: BackendSeam) -> None:
        super().__init__(owner=device)
        self._device = device
        self._seam = seam
        self._refs = 1

    def GetDevice(self) -> Any:
        """HRESULT GetDevice(IDirect3DDevice9 **ppDevice)"""
        return self._device


class Buffer(Resource):
    """Shared Lock/Unlock of vertex and index buffers over a byte array."""

    def __init__(self, device: Any, seam: BackendSeam, length: int, usage: int, pool: int) -> None:
        super().__init__(device, seam)
        self.data = np.zeros(length, dtype=np.uint8)
        self.usage = usage
        self.pool = pool
        self.version = 0
        self._locks = 0

    def _desc(self, resource_type: int) -> dict[str, int]:
        """The fields the buffer descriptions share."""
        return {"Type": resource_type, "Usage": self.usage, "Pool": self.pool, "Size": self.data.nbytes}

    @property
    def lock_count(self) -> int:
        """Beyond D3D9: how many Locks are not yet matched by an Unlock."""
        return self._locks

    def _lock_range(self, offset: int, size: int) -> tuple[int, int]:
        length = self.data.nbytes
        if offset < 0 or size < 0:
            raise fail(f"OffsetToLock {offset} and SizeToLock {size} must not be negative")
        # D3D9: Wine returns D3D_OK and a pointer past the end for ranges beyond the buffer (scene
        # validation_probe, vb_lock_*_beyond_end); no memory lies there, so they are rejected.
        if offset > length:
            raise fail(f"OffsetToLock {offset} lies beyond the buffer's {length} bytes")
        if size == 0:
            size = length - offset
        if offset + size > length:
            raise fail(f"OffsetToLock {offset} + SizeToLock {size} exceeds the buffer's {length} bytes")
        return offset, size

    def _lock_bytes(self, offset: int, size: int, flags: int) -> tuple[int, np.ndarray]:
        """(the offset, the locked bytes) of a Lock(OffsetToLock, SizeToLock, Flags)."""
        # D3D9: a C caller's Lock(-16, ...) passes the UINT 0xFFFFFFF0, which the range check then rejects
        # (validation_probe vb_lock_offset_wraps; test_validation's Lock ranges).
        start, size = self._lock_range(
            uint("OffsetToLock", offset, negative_wraps=True), uint("SizeToLock", size, negative_wraps=True)
        )
        dword("Flags", flags)
        self._seam.before_cpu_write()
        self._locks += 1
        return start, self.data[start : start + size]

    @d3d_method
    def Unlock(self) -> HRESULT:
        """HRESULT Unlock()"""
        if self._locks > 0:
            self._locks -= 1
        self.version += 1
        return D3D_OK

    def _destroy(self) -> None:
        self._seam.forget_buffer(self)


class IDirect3DVertexBuffer9(Buffer):
    """A vertex buffer. Lock returns a writable numpy view of the locked range."""

    def __init__(self, device: Any, seam: BackendSeam, length: int, usage: int, fvf: int, pool: int) -> None:
        super().__init__(device, seam, length, usage, pool)
        self.fvf = fvf

    @d3d_method
    def Lock(self, OffsetToLock: int, SizeToLock: int, Flags: int = 0) -> np.ndarray:
        """HRESULT Lock(UINT OffsetToLock, UINT SizeToLock, void **ppbData, DWORD Flags)

        Returns the locked bytes as a record array of the buffer's FVF when the range holds whole vertices
        (fields position, rhw, blend, normal, psize, diffuse, specular, tex0..), else as uint8 bytes.
        """
        start, view = self._lock_bytes(OffsetToLock, SizeToLock, Flags)
        if self.fvf:
            layout = decode_fvf(self.fvf)
            if layout.size and view.nbytes % layout.size == 0 and start % layout.size == 0:
                # A record array: `pVertices[i].position = D3DXVECTOR3(...)` reads like the C++, and
                # `pVertices[:] = g_Vertices` copies a program's own vertex type in as memcpy would.
                return view.view(layout.numpy_dtype()).view(VertexArray)
        return view

    @d3d_method
    def GetDesc(self) -> D3DVERTEXBUFFER_DESC:
        """HRESULT GetDesc(D3DVERTEXBUFFER_DESC *pDesc)"""
        return D3DVERTEXBUFFER_DESC(
            Format=D3DFMT_VERTEXDATA, FVF=self.fvf, **self._desc(D3DRTYPE_VERTEXBUFFER)
        )


class IDirect3DIndexBuffer9(Buffer):
    """An index buffer of 16- or 32-bit indices."""

    def __init__(self, device: Any, seam: BackendSeam, length: int, usage: int, fmt: int, pool: int) -> None:
        super().__init__(device, seam, length, usage, pool)
        self.format = fmt
        self.dtype = np.dtype("<u2") if fmt == D3DFMT_INDEX16 else np.dtype("<u4")
        self._range_cache: dict[tuple[int, int, int], tuple[int, int]] = {}

    @d3d_method
    def Lock(self, OffsetToLock: int, SizeToLock: int, Flags: int = 0) -> np.ndarray:
        """HRESULT Lock(UINT OffsetToLock, UINT SizeToLock, void **ppbData, DWORD Flags)"""
        start, view = self._lock_bytes(OffsetToLock, SizeToLock, Flags)
        if view.nbytes % self.dtype.itemsize == 0 and start % self.dtype.itemsize == 0:
            return view.view(self.dtype)
        return view

    def indices(self) -> np.ndarray:
        usable = self.data.nbytes - self.data.nbytes % self.dtype.itemsize
        return self.data[:usable].view(self.dtype)

    def index_range(self, start: int, count: int) -> tuple[int, int]:
        """(lowest, highest) index of ``count`` indices from ``start``; cached until the next Unlock."""
        key = (self.version, start, count)
        cached = self._range_cache.get(key)
        if cached is None:
            window = self.indices()[start : start + count]
            cached = (int(window.min()), int(window.max())) if window.size else (0, 0)
            if len(self._range_cache) > 64:
                self._range_cache.clear()
            self._range_cache[key] = cached
        return cached

    @d3d_method
    def GetDesc(self) -> D3DINDEXBUFFER_DESC:
        """HRESULT GetDesc(D3DINDEXBUFFER_DESC *pDesc)"""
        return D3DINDEXBUFFER_DESC(Format=self.format, **self._desc(D3DRTYPE_INDEXBUFFER))


class IDirect3DSurface9(Resource):
    """A surface: the back buffer (its pixels live in the backend) or an offscreen plain surface.

    Memory layout is D3D9's: X8R8G8B8 rows of B, G, R, X bytes.
    """

    def __init__(
        self,
        device: Any,
        seam: BackendSeam,
        width: int,
        height: int,
        fmt: int,
        pool: int,
        usage: int = 0,
        render_target: Any = None,
        lockable: bool = True,
        depth_stencil: Any = None,
        multisample: tuple[int, int] = (0, 0),
    ) -> None:
        super().__init__(device, seam)
        self.width = width
        self.height = height
        self.format = fmt
        self.pool = pool
        self.usage = usage
        self.render_target = render_target  # the backend's colour buffer of a render target
        self.depth_stencil = depth_stencil  # the backend's depth-stencil buffer of a depth-stencil surface
        self.lockable = lockable
        self.multisample = multisample  # (D3DMULTISAMPLE_TYPE, quality) as created
        self.pitch = 4 * width
        backed = render_target is not None or depth_stencil is not None
        self.memory = None if backed else np.zeros((height, self.pitch), dtype=np.uint8)
        self._locked: np.ndarray | None = None
        self._lock_flags = 0
        self.bindings = 0  # beyond D3D9: how often the device has it bound as render target or depth stencil

    @d3d_method
    def GetDesc(self) -> D3DSURFACE_DESC:
        """HRESULT GetDesc(D3DSURFACE_DESC *pDesc)"""
        return D3DSURFACE_DESC(
            Format=self.format,
            Type=D3DRTYPE_SURFACE,
            Usage=self.usage,
            Pool=self.pool,
            MultiSampleType=self.multisample[0],
            MultiSampleQuality=self.multisample[1],
            Width=self.width,
            Height=self.height,
        )

    def write_bgra(self, x: int, y: int, bgra: np.ndarray) -> None:
        """Beyond D3D9: writes (h, 4 w) uint8 pixels in memory order at (x, y): into the backend's colour
        buffer of a render target, else into the surface memory."""
        height, width = bgra.shape[0], bgra.shape[1] // 4
        if self.render_target is not None:
            self._seam.write_target_bgra(self.render_target, x, y, bgra)
        else:
            assert self.memory is not None
            self.memory[y : y + height, 4 * x : 4 * (x + width)] = bgra
        self.written()

    def written(self) -> None:
        """Beyond D3D9: called after the surface's pixels changed (a texture level moves its version)."""

    def _destroy(self) -> None:
        if not self.bindings:
            self.free_buffers()

    def free_buffers(self) -> None:
        """Beyond D3D9: frees the backend's buffers of a released surface (the device calls it when it
        unbinds a surface released while bound)."""
        for buffer in (self.render_target, self.depth_stencil):
            if buffer is not None:
                self._seam.release_buffer(buffer)

    def bgrx_pixels(self, out: np.ndarray | None = None) -> np.ndarray:
        """Beyond D3D9: the pixels in memory order (rows of B, G, R, X), read back for a render target,
        into ``out`` if given."""
        if self.render_target is None:
            assert self.memory is not None
            if out is not None:
                out[:] = self.memory
                return out
            return self.memory
        if out is None:
            out = np.empty((self.height, self.pitch), dtype=np.uint8)
        self._seam.read_target_bgra(self.render_target, out)
        return out

    @d3d_method
    def LockRect(self, pRect: RECT | None = None, Flags: int = 0) -> D3DLOCKED_RECT:
        """HRESULT LockRect(D3DLOCKED_RECT *pLockedRect, const RECT *pRect, DWORD Flags)

        pBits is a (rows, Pitch) uint8 numpy array over the surface memory (or over the locked rectangle).
        """
        if pRect is not None:
            of_type("pRect", pRect, RECT)
        dword("Flags", Flags)
        if not self.lockable:
            raise fail(
                "the surface is not lockable (a back buffer needs D3DPRESENTFLAG_LOCKABLE_BACKBUFFER)",
            )
        if self._locked is not None:
            raise fail("the surface is already locked")
        memory = self.bgrx_pixels()
        if self.render_target is not None:
            memory = memory.copy()  # a render target's pixels are read back: written back at UnlockRect
        self._locked = memory
        self._lock_flags = dword("Flags", Flags)
        if pRect is None:
            return D3DLOCKED_RECT(Pitch=self.pitch, pBits=memory)
        left, top, right, bottom = pRect.left, pRect.top, pRect.right, pRect.bottom
        if not (0 <= left < right <= self.width and 0 <= top < bottom <= self.height):
            self._locked = None
            raise fail(
                f"pRect ({left}, {top}, {right}, {bottom}) is outside the {self.width}x{self.height} surface",
            )
        return D3DLOCKED_RECT(Pitch=self.pitch, pBits=memory[top:bottom, 4 * left : 4 * right])

    @d3d_method
    def UnlockRect(self) -> HRESULT:
        """HRESULT UnlockRect()"""
        if self._locked is None:
            raise fail("the surface is not locked")
        locked, self._locked = self._locked, None
        if self.render_target is not None and not self._lock_flags & D3DLOCK_READONLY:
            self.write_bgra(0, 0, locked)
        elif self.render_target is None:
            self.written()
        return D3D_OK

    # --- beyond D3D9 ----------------------------------------------------------------------------
    def to_array(self) -> np.ndarray:
        """The pixels as an (Height, Width, 4) uint8 RGBA array (alpha 255 for X8R8G8B8)."""
        if self._released:
            raise D3DError(D3DERR_INVALIDCALL, f"{self._interface}::to_array: the object was released")
        bgrx = self.bgrx_pixels().reshape(self.height, self.width, 4)
        rgba = bgrx[:, :, [2, 1, 0, 3]].copy()
        if self.format == D3DFMT_X8R8G8B8:
            rgba[:, :, 3] = 255
        return rgba

    def to_image(self) -> Image.Image:
        """The pixels as a PIL image (RGB for X8R8G8B8, RGBA for A8R8G8B8)."""
        from PIL import Image

        rgba = self.to_array()
        if self.format == D3DFMT_X8R8G8B8:
            return Image.fromarray(np.ascontiguousarray(rgba[:, :, :3]), "RGB")
        return Image.fromarray(rgba, "RGBA")

    def _repr_png_(self) -> bytes:
        import io

        out = io.BytesIO()
        self.to_image().save(out, format="PNG")
        return out.getvalue()
