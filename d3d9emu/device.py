"""IDirect3D9 and IDirect3DDevice9: D3D names, validation and HRESULT semantics. No GL here.

Every method validates like real D3D9 (what the oracle showed Wine's d3d9 and Windows reject) and
raises D3DError naming the argument, or, on a device created with ``errors="return"``, returns the
HRESULT. A rejected call changes no state.
"""

from __future__ import annotations

import contextlib
import copy
import dataclasses
import warnings
import weakref
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import Any

import numpy as np

from .arguments import (
    c_bool,
    dword,
    float32,
    int32,
    material_copy,
    matrix,
    memory,
    of_type,
    rounded_copy,
    rounded_product,
    uint,
)
from .backends import create_backend
from .constants import (
    D3D_OK,
    D3DADAPTER_DEFAULT,
    D3DCLEAR_STENCIL,
    D3DCLEAR_TARGET,
    D3DCLEAR_ZBUFFER,
    D3DCREATE_HARDWARE_VERTEXPROCESSING,
    D3DCREATE_MIXED_VERTEXPROCESSING,
    D3DCREATE_MULTITHREADED,
    D3DCREATE_SOFTWARE_VERTEXPROCESSING,
    D3DDEVTYPE_HAL,
    D3DDEVTYPE_REF,
    D3DDEVTYPE_SW,
    D3DERR_DEVICELOST,
    D3DERR_DEVICENOTRESET,
    D3DERR_NOTAVAILABLE,
    D3DERR_NOTFOUND,
    D3DERR_OUTOFVIDEOMEMORY,
    D3DFMT_A2R10G10B10,
    D3DFMT_A8,
    D3DFMT_A8R8G8B8,
    D3DFMT_A16B16G16R16F,
    D3DFMT_A32B32G32R32F,
    D3DFMT_D15S1,
    D3DFMT_D16,
    D3DFMT_D16_LOCKABLE,
    D3DFMT_D24FS8,
    D3DFMT_D24S8,
    D3DFMT_D24X4S4,
    D3DFMT_D24X8,
    D3DFMT_D32,
    D3DFMT_D32F_LOCKABLE,
    D3DFMT_INDEX16,
    D3DFMT_INDEX32,
    D3DFMT_L8,
    D3DFMT_R5G6B5,
    D3DFMT_R8G8B8,
    D3DFMT_R32F,
    D3DFMT_UNKNOWN,
    D3DFMT_X1R5G5B5,
    D3DFMT_X8R8G8B8,
    D3DISSUE_BEGIN,
    D3DISSUE_END,
    D3DLIGHT_POINT,
    D3DLIGHT_SPOT,
    D3DMULTISAMPLE_NONE,
    D3DMULTISAMPLE_NONMASKABLE,
    D3DPOOL_DEFAULT,
    D3DPOOL_MANAGED,
    D3DPOOL_SCRATCH,
    D3DPOOL_SYSTEMMEM,
    D3DPRESENTFLAG_LOCKABLE_BACKBUFFER,
    D3DPRIMITIVETYPE,
    D3DPT_POINTLIST,
    D3DPV_DONOTCOPYDATA,
    D3DQUERYTYPE_EVENT,
    D3DQUERYTYPE_OCCLUSION,
    D3DRS_SCISSORTESTENABLE,
    D3DRS_SRGBWRITEENABLE,
    D3DRS_ZENABLE,
    D3DSTREAMSOURCE_INDEXEDDATA,
    D3DSTREAMSOURCE_INSTANCEDATA,
    D3DTEXF_LINEAR,
    D3DTEXF_NONE,
    D3DTEXF_POINT,
    D3DTS_PROJECTION,
    D3DTS_TEXTURE0,
    D3DTS_TEXTURE7,
    D3DTS_VIEW,
    D3DTS_WORLD,
    D3DTS_WORLDMATRIX,
    D3DUSAGE_DEPTHSTENCIL,
    D3DUSAGE_RENDERTARGET,
    D3DZB_FALSE,
    D3DZB_TRUE,
    E_INVALIDARG,
    E_NOINTERFACE,
    E_OUTOFMEMORY,
    HRESULT,
    S_FALSE,
    S_OK,
)
from .d3dx.math import matrix_from_array
from .emu import EmuExtras, Prepared
from .errors import D3DError
from .ffp.constants import ConstantsCache, FFConstants, PendingConstants
from .ffp.drawcall import (
    Backend,
    DrawCall,
    RasterState,
    SamplerState,
    StreamInput,
    TextureSource,
    vertex_indices,
)
from .ffp.key import ShaderKey, shader_key
from .ffp.queue import FlushPoint, QueuedBackend
from .fvf import MAX_STREAMS, PositionKind, VertexLayout, declaration_of_fvf, decode_fvf, fvf_is_valid
from .interface import CallFailure, D3DObject, ReferenceCounted, as_hresult, d3d_method, fail, name_failure
from .resources import (
    IDirect3DIndexBuffer9,
    IDirect3DSurface9,
    IDirect3DVertexBuffer9,
)
from .state import (
    CLIP_PLANE_FEEDS,
    D3D9_LIGHT_TYPES,
    FVF_FEEDS,
    LIGHT_FEEDS,
    MATERIAL_FEEDS,
    MAX_TEXTURE_STAGES,
    MAX_USER_CLIP_PLANES,
    RENDER_STATES,
    SAMPLER_SLOTS,
    SAMPLER_STATES,
    SCISSOR_FEEDS,
    TEXTURE_STAGE_STATES,
    TRANSFORM_FEEDS,
    VIEWPORT_FEEDS,
    DeviceState,
    Feeds,
    default_light,
)
from .stateblock import IDirect3DStateBlock9, Key, block_type, keys_of_type
from .structs import (
    D3DCAPS9,
    D3DLIGHT9,
    D3DMATERIAL9,
    D3DPRESENT_PARAMETERS,
    D3DRECT,
    D3DVIEWPORT9,
    RECT,
    Struct,
    d3dstruct,
    emulator_caps,
)
from .textures import (
    RENDER_TARGET_FORMATS,
    IDirect3DBaseTexture9,
    IDirect3DCubeTexture9,
    IDirect3DTexture9,
    IDirect3DVolumeTexture9,
    TextureLevelSurface,
    create_cube_texture,
    create_texture,
    create_volume_texture,
)
from .vertex_input import IDirect3DVertexDeclaration9, checked_elements, processed_vertices, write_vertices

VERTEX_PROCESSING = (
    D3DCREATE_SOFTWARE_VERTEXPROCESSING
    | D3DCREATE_HARDWARE_VERTEXPROCESSING
    | D3DCREATE_MIXED_VERTEXPROCESSING
)
DEPTH_FORMATS = {
    D3DFMT_D16_LOCKABLE,
    D3DFMT_D32,
    D3DFMT_D15S1,
    D3DFMT_D24S8,
    D3DFMT_D24X8,
    D3DFMT_D24X4S4,
    D3DFMT_D16,
    D3DFMT_D32F_LOCKABLE,
    D3DFMT_D24FS8,
}
# D3D9: the depth-stencil formats with a stencil buffer (D3DFORMAT reference page)
STENCIL_FORMATS = {D3DFMT_D24S8, D3DFMT_D24X4S4, D3DFMT_D15S1, D3DFMT_D24FS8}
# plain ints: the checks of SetTransform run on every call
VIEW_AND_PROJECTION = (int(D3DTS_VIEW), int(D3DTS_PROJECTION))
TEXTURE_TRANSFORMS = (int(D3DTS_TEXTURE0), int(D3DTS_TEXTURE7))
WORLD_MATRICES = (int(D3DTS_WORLD), int(D3DTS_WORLDMATRIX(255)))
BACK_BUFFER_FORMATS = (D3DFMT_X8R8G8B8, D3DFMT_A8R8G8B8)
SIMULTANEOUS_RENDER_TARGETS = emulator_caps().NumSimultaneousRTs
# Render-target formats D3D9 offers (oracle target_probe crt_*) that the backends do not draw into
OTHER_RENDER_TARGET_FORMATS = (
    D3DFMT_R5G6B5, D3DFMT_X1R5G5B5, D3DFMT_A2R10G10B10, D3DFMT_A16B16G16R16F, D3DFMT_A32B32G32R32F,
    D3DFMT_R32F, D3DFMT_A8, D3DFMT_L8, D3DFMT_R8G8B8,
)  # fmt: skip
# D3D9: CreateDepthStencilSurface's formats (oracle target_probe cds_*; D32, D15S1 and D24X4S4 are refused)
DEPTH_STENCIL_FORMATS = (
    D3DFMT_D24S8, D3DFMT_D16, D3DFMT_D24X8, D3DFMT_D16_LOCKABLE, D3DFMT_D32F_LOCKABLE, D3DFMT_D24FS8,
)  # fmt: skip
BUFFER_POOLS = (D3DPOOL_DEFAULT, D3DPOOL_MANAGED, D3DPOOL_SYSTEMMEM)
# Types 4 and 5 are DirectDraw's parallel point light and an internal GL spot: Wine's d3d9 accepts them
D3DLIGHT_PARALLELPOINT, D3DLIGHT_GLSPOT = 4, 5
ACCEPTED_LIGHT_TYPES = {*D3D9_LIGHT_TYPES, D3DLIGHT_PARALLELPOINT, D3DLIGHT_GLSPOT}
ATTENUATED_LIGHT_TYPES = {D3DLIGHT_POINT, D3DLIGHT_SPOT, D3DLIGHT_GLSPOT}
_SLOT_OF_SAMPLER = {sampler: slot for slot, sampler in enumerate(SAMPLER_SLOTS)}


class EmulatorWarning(UserWarning):
    """A state d3d9emu stores but does not render yet."""


# The largest render target the GL backends create (GL_MAX_RENDERBUFFER_SIZE of llvmpipe; GPUs allow as
# much or more).
MAX_TARGET_SIZE = 16384
# Larger buffers are refused before any memory is taken (Wine fails 0xFFFFFFF0 bytes the same way).
MAX_BUFFER_LENGTH = 0x7FFFFFFF
# The widest vertex stride every backend binds (OpenGL 4.4's minimum GL_MAX_VERTEX_ATTRIB_STRIDE).
MAX_BOUND_STRIDE = 2048
NO_STREAM: tuple[Any, int, int] = (None, 0, 0)
FREQUENCY_FLAGS = D3DSTREAMSOURCE_INDEXEDDATA | D3DSTREAMSOURCE_INSTANCEDATA


def _buffer_length_and_pool(Length: Any, Pool: Any) -> tuple[int, int]:
    """The Length and Pool of CreateVertexBuffer and CreateIndexBuffer, checked."""
    length, pool = dword("Length", Length), dword("Pool", Pool)
    # D3D9: a Length of 0 gives E_INVALIDARG, a length no memory can hold D3DERR_OUTOFVIDEOMEMORY
    # (scene validation_probe: vb_length_0, ib_length_0, vb_length_huge).
    if length == 0:
        raise fail("Length is 0", E_INVALIDARG)
    if length > MAX_BUFFER_LENGTH:
        raise fail(f"Length {length} exceeds {MAX_BUFFER_LENGTH} bytes", D3DERR_OUTOFVIDEOMEMORY)
    if pool not in BUFFER_POOLS:
        raise fail(f"Pool {pool} is not D3DPOOL_DEFAULT, MANAGED or SYSTEMMEM")
    return length, pool


RECT_FIELDS = ("x1", "y1", "x2", "y2")


def _four_integers(value: Any) -> bool:
    if isinstance(value, np.ndarray):
        return value.shape == (4,) and value.dtype.kind in "iu"
    return (
        isinstance(value, (tuple, list))
        and len(value) == 4
        and all(isinstance(v, (int, np.integer)) and not isinstance(v, bool) for v in value)
    )


def _clear_rect(name: str, item: Any) -> tuple[int, int, int, int]:
    if isinstance(item, D3DRECT):
        values = (item.x1, item.y1, item.x2, item.y2)
    elif _four_integers(item):
        values = tuple(item)
    else:
        raise fail(f"{name} must be a D3DRECT or 4 integers, got {item!r:.60}")
    x1, y1, x2, y2 = (int32(f"{name}.{field}", v) for field, v in zip(RECT_FIELDS, values, strict=True))
    return x1, y1, x2, y2


def _clear_rects(pRects: Any, count: int) -> list[tuple[int, int, int, int]]:
    """Clear's ``const D3DRECT *pRects``: a D3DRECT, 4 integers (one rectangle) or a sequence of either;
    the first ``count`` as (x1, y1, x2, y2) LONGs."""
    if isinstance(pRects, D3DRECT) or _four_integers(pRects):
        items = [pRects]
    elif isinstance(pRects, (list, tuple, np.ndarray)):
        items = list(pRects[:count])
    else:
        raise fail(f"pRects must be a D3DRECT, 4 integers or a list of them, got {type(pRects).__name__}")
    return [_clear_rect(f"pRects[{i}]", item) for i, item in enumerate(items)]


def _surface_rect(name: str, pRect: Any, surface: Any) -> tuple[int, int, int, int]:
    """(left, top, right, bottom) of a RECT inside ``surface``, the whole surface for None."""
    if pRect is None:
        return 0, 0, surface.width, surface.height
    rect = of_type(name, pRect, RECT)
    left, top, right, bottom = rect.left, rect.top, rect.right, rect.bottom
    if not (0 <= left < right <= surface.width and 0 <= top < bottom <= surface.height):
        # D3D9: empty, inverted, mirrored and outside rectangles fail (oracle target_probe
        # sr_src_rect_empty, sr_src_rect_inverted, sr_src_rect_mirrored, us_rect_outside; for ColorFill the
        # oracle returns DDERR_INVALIDRECT, a DirectDraw code no D3D9 page lists: cf_rect_outside)
        raise fail(f"{name} ({left}, {top}, {right}, {bottom}) is not inside the {surface.width}x"
                   f"{surface.height} surface")
    return left, top, right, bottom


def _point(name: str, point: Any) -> tuple[int, int]:
    if point is None:
        return 0, 0
    if isinstance(point, (tuple, list)) and len(point) == 2:
        x, y = point
    elif hasattr(point, "x") and hasattr(point, "y"):
        x, y = point.x, point.y
    else:
        raise fail(f"{name} must be a POINT or (x, y), got {point!r:.60}")
    return int32(f"{name}.x", x), int32(f"{name}.y", y)


def _stretched(pixels: np.ndarray, rect: tuple[int, int, int, int], width: int, height: int,
               linear: bool) -> np.ndarray:
    """(height, width, 4) uint8 pixels scaled from ``rect`` (left, top, right, bottom) of (h, w, 4)
    ``pixels``: the texel under each destination pixel centre, or the bilinear mean of the four nearest,
    which may lie outside ``rect`` (clamped at the surface's edges), rounded to nearest."""
    left, top, right, bottom = rect
    src_w, src_h = right - left, bottom - top
    if (src_w, src_h) == (width, height):
        return np.array(pixels[top:bottom, left:right])
    # D3D9: destination pixel centres map onto the source rectangle's (oracle target_probe sr_up_point_image,
    # sr_down_point_image, sr_up_linear_image, sr_down_linear_image); LINEAR reads the texels next to the
    # rectangle (sr_rects_linear_image)
    u = left + (np.arange(width) + 0.5) * src_w / width
    v = top + (np.arange(height) + 0.5) * src_h / height
    if not linear:
        xs = np.minimum(np.floor(u).astype(np.int64), right - 1)
        ys = np.minimum(np.floor(v).astype(np.int64), bottom - 1)
        return np.ascontiguousarray(pixels[ys][:, xs])
    last_x, last_y = pixels.shape[1] - 1, pixels.shape[0] - 1
    u, v = u - 0.5, v - 0.5
    x0, y0 = np.floor(u).astype(np.int64), np.floor(v).astype(np.int64)
    fx, fy = (u - x0)[None, :, None], (v - y0)[:, None, None]
    x1, y1 = np.clip(x0 + 1, 0, last_x), np.clip(y0 + 1, 0, last_y)
    x0, y0 = np.clip(x0, 0, last_x), np.clip(y0, 0, last_y)
    p = pixels.astype(np.float64)
    upper = p[y0][:, x0] * (1 - fx) + p[y0][:, x1] * fx
    lower = p[y1][:, x0] * (1 - fx) + p[y1][:, x1] * fx
    return np.floor(upper * (1 - fy) + lower * fy + 0.5).astype(np.uint8)


def _packed_vertices(vertices: np.ndarray, stride: int, count: int, size: int) -> np.ndarray:
    """The ``count`` vertices of ``size`` bytes that lie every ``stride`` bytes of ``vertices``, copied next
    to each other (the caller checked that the bytes exist)."""
    if count * size > MAX_BUFFER_LENGTH:
        raise fail(
            f"the vertices take {count} x {size} = {count * size} bytes; a draw may take at most "
            f"{MAX_BUFFER_LENGTH}",
            D3DERR_OUTOFVIDEOMEMORY,
        )
    rows = np.lib.stride_tricks.as_strided(vertices, (count, size), (stride, 1), writeable=False)
    return np.ascontiguousarray(rows).reshape(-1)


# --- structs of the device methods below (d3d9types.h) ---------------------------------------------
@d3dstruct
class D3DDISPLAYMODE(Struct):
    Width: int = 0
    Height: int = 0
    RefreshRate: int = 0
    Format: int = 0


@d3dstruct
class D3DDEVICE_CREATION_PARAMETERS(Struct):
    AdapterOrdinal: int = 0
    DeviceType: int = 0
    hFocusWindow: Any = None
    BehaviorFlags: int = 0


@d3dstruct
class D3DRASTER_STATUS(Struct):
    InVBlank: int = 0
    ScanLine: int = 0


@d3dstruct
class D3DCLIPSTATUS9(Struct):
    ClipUnion: int = 0
    ClipIntersection: int = 0


class D3DGAMMARAMP:
    """``D3DGAMMARAMP``: three arrays of 256 WORDs (``red``, ``green``, ``blue``)."""

    def __init__(self) -> None:
        # D3D9: the default ramp is the identity, entry i = i * 257 (the GetGammaRamp page; Wine under a
        # virtual X server reads zeros: oracle device_probe gamma_default_red_255).
        identity = np.arange(256, dtype=np.uint16) * 257
        self.red, self.green, self.blue = identity.copy(), identity.copy(), identity.copy()

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, D3DGAMMARAMP):
            return NotImplemented
        return all(np.array_equal(getattr(self, c), getattr(other, c)) for c in ("red", "green", "blue"))

    __hash__ = None  # type: ignore[assignment]


class _BackendSeam:
    """What the device's resources may ask of its backend (a resources.BackendSeam)."""

    def __init__(self, backend: QueuedBackend) -> None:
        self._backend = backend

    def before_cpu_write(self) -> None:
        """A Lock is about to hand the CPU memory that queued draws may read: they run first."""
        self._backend.queue.flush(FlushPoint.LOCK)

    def read_target_bgra(self, target: Any, out: Any) -> None:
        direct = getattr(self._backend, "read_bgra_into", None)
        if direct is not None:
            direct(target, out)
            return
        rgba = self._backend.read_color(target)
        out.reshape(rgba.shape)[:] = rgba[:, :, [2, 1, 0, 3]]

    def forget_buffer(self, buffer: Any) -> None:
        forget = getattr(self._backend, "forget_buffer", None)
        if forget is not None:
            forget(buffer)

    def forget_texture(self, texture: Any) -> None:
        forget = getattr(self._backend, "forget_texture", None)
        if forget is not None:
            forget(texture)

    def _freed_with(self, owner: Any, made: Any) -> Any:
        if owner is not None:
            self.free_with(owner, made)
        return made

    def free_with(self, owner: Any, made: Any) -> None:
        """Where the backend holds GL objects for ``made``, they are freed when ``owner`` is
        garbage-collected unreleased."""
        free_with = getattr(self._backend, "free_with", None)
        if free_with is not None:
            free_with(owner, made)

    def create_color_buffer(self, owner: Any, width: int, height: int) -> Any:
        """A colour buffer of the backend's (a render target's pixels), freed with ``owner``."""
        return self._freed_with(owner, self._backend.create_color_buffer(width, height))

    def create_depth_stencil(self, owner: Any, width: int, height: int) -> Any:
        """A depth-stencil buffer of the backend's, freed with ``owner``."""
        return self._freed_with(owner, self._backend.create_depth_stencil(width, height))

    def texture_color_buffer(self, texture: Any, face: int, level: int, width: int, height: int) -> Any:
        """The colour buffer of a render-target texture level (freed with the texture)."""
        buffer = self._backend.texture_color_buffer(texture, face, level, width, height)
        return self._freed_with(texture, buffer)

    def texture_rendered(self, texture: Any, face: int, level: int) -> None:
        note = getattr(self._backend, "texture_rendered", None)
        if note is not None:
            note(texture, face, level)

    def write_target_bgra(self, target: Any, x: int, y: int, bgra: np.ndarray) -> None:
        height, width = bgra.shape[0], bgra.shape[1] // 4
        self._backend.write_color(target, x, y, bgra.reshape(height, width, 4)[:, :, [2, 1, 0, 3]])

    def release_buffer(self, buffer: Any) -> None:
        self._backend.release_buffer(buffer)

    def target(self, color: Any, depth_stencil: Any) -> Any:
        return self._backend.target(color, depth_stencil)


PROGRAMMABLE = (
    "programmable vertex and pixel shaders are outside d3d9emu, an emulator of the fixed-function "
    "pipeline; set NULL (None) to draw with the fixed-function pipeline"
)
# What GetAvailableTextureMem reports: 512 MB, rounded to 1 MB as D3D9 rounds it.
AVAILABLE_TEXTURE_MEMORY = 512 * 1024 * 1024


class _ImplicitSurface(IDirect3DSurface9):
    """The back buffer (or, with ``depth``, the automatic depth stencil): made with the device, counted
    from 0, never destroyed by Release."""

    def __init__(
        self, device: Any, seam: Any, pp: D3DPRESENT_PARAMETERS, buffer: Any, depth: bool = False
    ) -> None:
        if depth:
            width, height, fmt = pp.BackBufferWidth, pp.BackBufferHeight, pp.AutoDepthStencilFormat
            super().__init__(device, seam, width, height, fmt, D3DPOOL_DEFAULT, usage=D3DUSAGE_DEPTHSTENCIL,
                             lockable=False, depth_stencil=buffer)
        else:
            super().__init__(
                device,
                seam,
                pp.BackBufferWidth,
                pp.BackBufferHeight,
                pp.BackBufferFormat,
                D3DPOOL_DEFAULT,
                usage=D3DUSAGE_RENDERTARGET,
                render_target=buffer,
                lockable=bool(pp.Flags & D3DPRESENTFLAG_LOCKABLE_BACKBUFFER),
            )
        self._implicit_refs = 0

    @property
    def reference_count(self) -> int:
        """Beyond D3D9: the references the program holds."""
        return self._implicit_refs

    # D3D9: the implicit back buffer starts with no reference; Get* counts one, Release to 0 keeps it
    # (Wine's device.c test_refcount records Windows; oracle device_probe refs_back_buffer_release).
    def AddRef(self) -> int:
        """ULONG AddRef()"""
        self._implicit_refs += 1
        return self._implicit_refs

    def Release(self) -> int:
        """ULONG Release()"""
        self._implicit_refs = max(self._implicit_refs - 1, 0)
        return self._implicit_refs


class IDirect3DSwapChain9(D3DObject):
    """The device's implicit swap chain: its back buffer, presentation parameters and Present."""

    def __init__(self, device: IDirect3DDevice9) -> None:
        super().__init__(owner=device)
        self._device = device
        self._refs = 0

    @property
    def reference_count(self) -> int:
        """Beyond D3D9: the references the program holds (the implicit swap chain counts from 0)."""
        return self._refs

    def AddRef(self) -> int:
        """ULONG AddRef()"""
        self._refs += 1
        return self._refs

    def Release(self) -> int:
        """ULONG Release()"""
        # D3D9: oracle device_probe swap_chain_release (0, and the swap chain lives on with the device).
        self._refs = max(self._refs - 1, 0)
        return self._refs

    @d3d_method
    def Present(
        self,
        pSourceRect: Any = None,
        pDestRect: Any = None,
        hDestWindowOverride: Any = None,
        pDirtyRegion: Any = None,
        dwFlags: int = 0,
    ) -> HRESULT:
        """HRESULT Present(const RECT *pSourceRect, const RECT *pDestRect, HWND hDestWindowOverride,
        const RGNDATA *pDirtyRegion, DWORD dwFlags)"""
        dword("dwFlags", dwFlags)
        return self._device.Present(pSourceRect, pDestRect, hDestWindowOverride, pDirtyRegion)

    @d3d_method
    def GetFrontBufferData(self, pDestSurface: IDirect3DSurface9) -> HRESULT:
        """HRESULT GetFrontBufferData(IDirect3DSurface9 *pDestSurface)"""
        return self._device.GetFrontBufferData(0, pDestSurface)

    @d3d_method
    def GetBackBuffer(self, iBackBuffer: int, Type: int) -> IDirect3DSurface9:
        """HRESULT GetBackBuffer(UINT iBackBuffer, D3DBACKBUFFER_TYPE Type,
        IDirect3DSurface9 **ppBackBuffer)"""
        return self._device.GetBackBuffer(0, iBackBuffer, Type)

    @d3d_method
    def GetRasterStatus(self) -> D3DRASTER_STATUS:
        """HRESULT GetRasterStatus(D3DRASTER_STATUS *pRasterStatus)"""
        return self._device.GetRasterStatus(0)

    @d3d_method
    def GetDisplayMode(self) -> D3DDISPLAYMODE:
        """HRESULT GetDisplayMode(D3DDISPLAYMODE *pMode)"""
        return self._device.GetDisplayMode(0)

    @d3d_method
    def GetDevice(self) -> IDirect3DDevice9:
        """HRESULT GetDevice(IDirect3DDevice9 **ppDevice)"""
        return self._device

    @d3d_method
    def GetPresentParameters(self) -> D3DPRESENT_PARAMETERS:
        """HRESULT GetPresentParameters(D3DPRESENT_PARAMETERS *pPresentationParameters)

        The parameters as CreateDevice or Reset completed them (oracle device_probe swap_chain_pp_width,
        swap_chain_pp_count).
        """
        return self._device.present_parameters


class AdditionalSwapChain(ReferenceCounted, IDirect3DSwapChain9):
    """A swap chain of CreateAdditionalSwapChain: a back buffer of its own (a render target the program
    draws into through SetRenderTarget), its presentation parameters, Present and its front buffer. There
    is no window: Present keeps the back buffer's pixels as the front buffer."""

    _interface = "IDirect3DSwapChain9"

    def __init__(
        self, device: IDirect3DDevice9, pp: D3DPRESENT_PARAMETERS, back_buffer: IDirect3DSurface9
    ) -> None:
        super().__init__(device)
        self._refs = 1
        self._pp = pp
        self._back_buffer = back_buffer
        self._front: np.ndarray | None = None
        # D3D9: Reset fails until additional swap chains are released (IDirect3DDevice9::Reset page), as
        # for D3DPOOL_DEFAULT resources
        self.pool = D3DPOOL_DEFAULT

    def _destroy(self) -> None:
        self._back_buffer.Release()

    @d3d_method
    def Present(
        self,
        pSourceRect: Any = None,
        pDestRect: Any = None,
        hDestWindowOverride: Any = None,
        pDirtyRegion: Any = None,
        dwFlags: int = 0,
    ) -> HRESULT:
        """HRESULT Present(const RECT *pSourceRect, const RECT *pDestRect, HWND hDestWindowOverride,
        const RGNDATA *pDirtyRegion, DWORD dwFlags)"""
        dword("dwFlags", dwFlags)
        self._front = self._back_buffer.bgrx_pixels().copy()
        return D3D_OK

    @d3d_method
    def GetBackBuffer(self, iBackBuffer: int, Type: int) -> IDirect3DSurface9:
        """HRESULT GetBackBuffer(UINT iBackBuffer, D3DBACKBUFFER_TYPE Type,
        IDirect3DSurface9 **ppBackBuffer)"""
        index = uint("iBackBuffer", iBackBuffer)
        dword("Type", Type)
        if index != 0:
            raise fail(f"iBackBuffer {index}: the swap chain has one back buffer")
        self._back_buffer.AddRef()
        return self._back_buffer

    @d3d_method
    def GetFrontBufferData(self, pDestSurface: IDirect3DSurface9) -> HRESULT:
        """HRESULT GetFrontBufferData(IDirect3DSurface9 *pDestSurface)

        The back buffer as the last Present left it (black before the first), alpha 255."""
        dst = of_type("pDestSurface", pDestSurface, IDirect3DSurface9)
        dst.check_alive()
        if dst.pool != D3DPOOL_SYSTEMMEM or dst.memory is None:
            raise fail("pDestSurface must be a D3DPOOL_SYSTEMMEM surface")
        back = self._back_buffer
        if (dst.width, dst.height) != (back.width, back.height):
            raise fail(
                f"pDestSurface is {dst.width}x{dst.height}; the swap chain is {back.width}x{back.height}"
            )
        dst.memory[:] = self._front if self._front is not None else 0
        dst.memory.reshape(back.height, back.width, 4)[:, :, 3] = 255
        return D3D_OK

    @d3d_method
    def GetPresentParameters(self) -> D3DPRESENT_PARAMETERS:
        """HRESULT GetPresentParameters(D3DPRESENT_PARAMETERS *pPresentationParameters)"""
        return copy.deepcopy(self._pp)


class IDirect3DQuery9(ReferenceCounted):
    """An event query (signalled once issued, as every call before it has run when it returns here) or
    an occlusion query (the samples that passed depth and stencil between Issue(BEGIN) and Issue(END))."""

    def __init__(self, device: IDirect3DDevice9, kind: int) -> None:
        super().__init__(owner=device)
        self._device = device
        self._kind = kind
        self._refs = 1
        self._begun: int | None = None  # the device's sample count at BEGIN, while issued BEGIN
        self._result: int | None = None  # the count at the last END

    def _destroy(self) -> None:
        if self._begun is not None:
            self._device._count_samples(self, False)

    @d3d_method
    def GetType(self) -> int:
        """D3DQUERYTYPE GetType()"""
        return self._kind

    @d3d_method
    def GetDataSize(self) -> int:
        """DWORD GetDataSize()

        4: an event query's data is a BOOL (oracle device_probe event_get_data_size), an occlusion query's a
        DWORD.
        """
        return 4

    @d3d_method
    def GetDevice(self) -> IDirect3DDevice9:
        """HRESULT GetDevice(IDirect3DDevice9 **ppDevice)"""
        return self._device

    @d3d_method
    def Issue(self, dwIssueFlags: int) -> HRESULT:
        """HRESULT Issue(DWORD dwIssueFlags)"""
        # D3D9: an event query accepts D3DISSUE_END, D3DISSUE_BEGIN and 0 (oracle device_probe
        # event_issue_end, event_issue_begin, event_issue_0).
        flags = dword("dwIssueFlags", dwIssueFlags)
        if self._kind != D3DQUERYTYPE_OCCLUSION:
            return D3D_OK
        if flags & D3DISSUE_BEGIN:
            # D3D9: a BEGIN while begun starts the count again (oracle pixelops_probe occlusion_begin_twice)
            self._begun = self._device._count_samples(self, True)
        elif flags & D3DISSUE_END:
            now = self._device._count_samples(self, False)
            if self._begun is not None:
                self._result = now - self._begun
            elif self._result is None:
                # D3D9: an END that no BEGIN preceded counts nothing: 0 (occlusion_end_only); a second END
                # leaves the count (occlusion_end_twice)
                self._result = 0
            self._begun = None
        return D3D_OK

    @d3d_method
    def GetData(self, pData: Any = None, dwSize: int = 4, dwGetDataFlags: int = 0) -> Any:
        """HRESULT GetData(void *pData, DWORD dwSize, DWORD dwGetDataFlags)

        An event query: S_OK and the event's BOOL, TRUE: d3d9emu runs each call to its end before it
        returns, so every event is reached as soon as it is issued (real D3D9 may return S_FALSE while the
        GPU is behind: the oracle does at the first poll, device_probe event_get_data_flush). An occlusion
        query: the DWORD count of samples that passed depth and stencil between Issue(BEGIN) and
        Issue(END), as soon as END is issued; S_FALSE (an HRESULT, not an int count) between the two.
        ``pData=None`` with ``dwSize=0`` only polls, as in C.
        """
        size = dword("dwSize", dwSize)
        dword("dwGetDataFlags", dwGetDataFlags)
        if size and size < 4:
            raise fail(f"dwSize {size} is smaller than the query's data (GetDataSize 4)")
        if self._kind != D3DQUERYTYPE_OCCLUSION:
            return S_OK if size == 0 else 1
        if self._begun is not None:
            # D3D9: S_FALSE while BEGIN is issued and END not yet (oracle pixelops_probe
            # occlusion_get_data_begun): the data is not there
            return S_FALSE
        if size == 0:
            return S_OK
        # D3D9: a query never issued answers S_OK with undefined data (occlusion_get_data_unissued): 0 here
        return 0 if self._result is None else self._result


class IDirect3DDevice9(D3DObject):
    """A device rendering the D3D9 fixed-function pipeline through a backend (GL or the reference)."""

    _released_message = "the device was released"

    def __init__(
        self,
        d3d: IDirect3D9,
        pp: D3DPRESENT_PARAMETERS,
        backend: Backend,
        errors: str,
        multithreaded: bool = False,
        creation: D3DDEVICE_CREATION_PARAMETERS | None = None,
    ) -> None:
        # D3D9: D3DCREATE_MULTITHREADED makes the runtime serialise the calls on the device (the
        # D3DCREATE reference page); without it the program promises one thread at a time.
        super().__init__(return_hresults=errors == "return", serialized=multithreaded)
        self._d3d = d3d
        # draws and clears wait in the queue until something needs them (ffp/queue.py's flush points)
        self._backend = QueuedBackend(backend)
        self._seam = _BackendSeam(self._backend)
        self._creation = creation if creation is not None else D3DDEVICE_CREATION_PARAMETERS(0, 1, None, 0)
        width, height = pp.BackBufferWidth, pp.BackBufferHeight
        self._state = DeviceState(width, height)
        self._has_depth = bool(pp.EnableAutoDepthStencil)
        self._has_stencil = self._has_depth and pp.AutoDepthStencilFormat in STENCIL_FORMATS
        self._counting: list[IDirect3DQuery9] = []  # occlusion queries between BEGIN and END
        # D3D9: D3DRS_ZENABLE defaults to D3DZB_TRUE only with an automatic depth stencil
        # (D3DRENDERSTATETYPE reference page).
        self._state.render_states[D3DRS_ZENABLE] = D3DZB_TRUE if self._has_depth else D3DZB_FALSE
        self._pp = copy.copy(pp)
        self._make_implicit_surfaces(pp)
        self._swap_chain = IDirect3DSwapChain9(self)
        # D3D9: a device starts with one reference; every object it creates holds one more until it is
        # released, as do its back buffer and swap chain while the program holds them (Wine's device.c
        # test_refcount records Windows; oracle device_probe refs_*).
        self._refs = 1
        self._children: list[weakref.ref[Any]] = []
        self._recording: IDirect3DStateBlock9 | None = None
        self._lost = False
        self._software_vp = False
        self._gamma = D3DGAMMARAMP()
        self._cursor_shown = False
        self._clip_status = D3DCLIPSTATUS9()
        self._front: np.ndarray | None = None
        self._front_wanted = False
        self._drawn_since_present = False
        self._in_scene = False
        self._presented = False
        self._stream: tuple[IDirect3DVertexBuffer9 | None, int, int] = (None, 0, 0)
        self._extra_clip_planes: dict[int, tuple[float, float, float, float]] = {}
        # streams 1..15 (stream 0 is ``_stream``, read by every draw), their SetStreamSourceFreq settings
        self._streams: dict[int, tuple[IDirect3DVertexBuffer9 | None, int, int]] = {}
        self._frequencies = [1] * MAX_STREAMS
        # the declaration SetVertexDeclaration set (None: the FVF's layout is drawn), and the ones D3D9 made
        # of FVFs for GetVertexDeclaration
        self._declaration: IDirect3DVertexDeclaration9 | None = None
        self._fvf_declarations: dict[int, IDirect3DVertexDeclaration9] = {}
        self._unbound_layouts: dict[tuple[VertexLayout, frozenset[int]], VertexLayout] = {}
        # what an FVF DrawIndexedPrimitive found valid, by its arguments and the bindings it read
        self._indexed_draws: dict[tuple[Any, ...], tuple[Any, ...]] = {}
        self._indices: IDirect3DIndexBuffer9 | None = None
        self._warned: set[object] = set()
        self._key_cache: tuple[tuple[Any, ...], ShaderKey] | None = None
        self._lines_key_cache: tuple[ShaderKey, ShaderKey] | None = None
        self._raster_cache: tuple[tuple[int, bool], RasterState] | None = None
        self._sampler_cache: tuple[tuple[Any, ...], tuple[SamplerState | None, ...]] | None = None
        self._constants = ConstantsCache()
        self.emu = EmuExtras(
            self, self._state, self._backend, self._target, self._has_depth, self._prepare, self._snapshot
        )
        # D3D9 leaves a new depth-stencil buffer's contents undefined; a known stencil lets clears go faster
        self._backend.clear(self._target, [(0, 0, width, height)], 0xFF000000, 1.0, 0)

    def _make_implicit_surfaces(self, pp: D3DPRESENT_PARAMETERS) -> None:
        """The back buffer and the automatic depth stencil of ``pp``, bound (the target drawn into)."""
        width, height = pp.BackBufferWidth, pp.BackBufferHeight
        color = self._seam.create_color_buffer(self, width, height)
        self._back_buffer = _ImplicitSurface(self, self._seam, pp, color)
        self._auto_depth: _ImplicitSurface | None = None
        if pp.EnableAutoDepthStencil:
            depth = self._seam.create_depth_stencil(self, width, height)
            self._auto_depth = _ImplicitSurface(self, self._seam, pp, depth, depth=True)
        self._render_target: IDirect3DSurface9 = self._back_buffer
        self._depth_surface: IDirect3DSurface9 | None = self._auto_depth
        self._back_buffer.bindings = 1
        if self._auto_depth is not None:
            self._auto_depth.bindings = 1
        self._rebind()

    def _rebind(self) -> None:
        """The backend's target of the bound render target and depth stencil."""
        rt, ds = self._render_target, self._depth_surface
        # D3D9: a depth stencil smaller than the render target is accepted and drawing and clearing reach
        # every pixel (oracle target_probe sds_smaller, smallds_clear, smallds_pixel_outside): here it
        # draws as without a depth buffer (the SetDepthStencilSurface page requires one at least as large)
        usable = ds is not None and ds.width >= rt.width and ds.height >= rt.height
        self._target = self._seam.target(rt.render_target, ds.depth_stencil if usable else None)
        self._has_depth = usable
        self._depth_bound = ds is not None
        self._has_stencil = ds is not None and ds.format in STENCIL_FORMATS
        self._drawn_texture = rt if isinstance(rt, TextureLevelSurface) else None
        self._state.changed(Feeds.RASTER)

    def _release_buffers(self) -> None:
        """Frees the back buffer's and automatic depth stencil's buffers and unbinds every surface."""
        self._bind_surface(self._render_target, None)
        self._bind_surface(self._depth_surface, None)
        self._back_buffer.free_buffers()
        if self._auto_depth is not None:
            self._auto_depth.free_buffers()

    def _bind_surface(self, old: IDirect3DSurface9 | None, new: IDirect3DSurface9 | None) -> None:
        """Counts a surface bound in place of another; frees one released while bound once unbound."""
        if new is not None:
            new.bindings += 1
        if old is not None:
            old.bindings -= 1
            if old.is_released and not old.bindings:
                old.free_buffers()

    # --- helpers --------------------------------------------------------------------------------
    def _warn_once(self, what: object, message: str, stacklevel: int = 4) -> None:
        if what not in self._warned:
            self._warned.add(what)
            warnings.warn(message, EmulatorWarning, stacklevel=stacklevel)

    def _snapshot(self) -> tuple[Any, ...]:
        state = self._state
        return (
            dict(state.render_states),
            {k: v.tobytes() for k, v in state.transforms.items()},
            repr(state.material),  # repr: a NaN field compares equal to itself
            repr(state.lights),
            list(state.enabled_lights),
            list(state.light_slots),
            repr(state.viewport),
            list(state.clip_planes),
            state.fvf,
            self._declaration,
            dict(self._streams),
            list(self._frequencies),
            [dict(stage) for stage in state.texture_stage_states],
            [dict(sampler) for sampler in state.sampler_states],
            [id(texture) for texture in state.textures],
            state.version,
            self._stream,
            self._indices,
            self._in_scene,
        )

    # --- render states --------------------------------------------------------------------------
    @d3d_method
    def SetRenderState(self, State: int, Value: int) -> HRESULT:
        """HRESULT SetRenderState(D3DRENDERSTATETYPE State, DWORD Value)"""
        state = dword("State", State)
        value = dword("Value", Value)
        info = RENDER_STATES.get(state)
        if info is None:
            # D3D9: an undefined state number is accepted and ignored (oracle scene validation; DXVK
            # returns D3D_OK likewise).
            self._warn_once(
                ("SetRenderState", state),
                f"SetRenderState: State {state} is not a D3DRENDERSTATETYPE; D3D9 ignores it and "
                "returns D3D_OK",
            )
            return D3D_OK
        if self._recording is not None:
            return self._record(("rs", state), value)
        if self._state.render_states[state] != value:
            self._state.render_states[state] = value
            self._state.changed(info.feeds)
            if not info.emulated and value != info.default and state not in self._warned:
                self._warned.add(state)
                warnings.warn(
                    f"{info.name} is stored but not emulated yet; rendering ignores it",
                    EmulatorWarning,
                    stacklevel=3,
                )
        return D3D_OK

    @d3d_method
    def GetRenderState(self, State: int) -> int:
        """HRESULT GetRenderState(D3DRENDERSTATETYPE State, DWORD *pValue)"""
        state = dword("State", State)
        if state not in RENDER_STATES:
            raise fail(f"State {state} is not a D3DRENDERSTATETYPE")
        return self._state.render_states[state]

    # --- transforms -----------------------------------------------------------------------------
    def _transform_state(self, State: Any) -> int:
        state = dword("State", State)
        if not (
            state in VIEW_AND_PROJECTION
            or TEXTURE_TRANSFORMS[0] <= state <= TEXTURE_TRANSFORMS[1]
            or WORLD_MATRICES[0] <= state <= WORLD_MATRICES[1]
        ):
            raise fail(
                f"State {state} is not a D3DTRANSFORMSTATETYPE (VIEW 2, PROJECTION 3, "
                "TEXTURE0..7 16..23, WORLDMATRIX(n) 256..511)",
            )
        return state

    @d3d_method
    def SetTransform(self, State: int, pMatrix: Any) -> HRESULT:
        """HRESULT SetTransform(D3DTRANSFORMSTATETYPE State, const D3DMATRIX *pMatrix)"""
        state = self._transform_state(State)
        value = matrix("pMatrix", pMatrix)
        if self._recording is not None:
            return self._record(("transform", state), value)
        self._state.transforms[state] = value
        self._state.changed(TRANSFORM_FEEDS.get(state, Feeds.NOTHING))
        return D3D_OK

    @d3d_method
    def GetTransform(self, State: int) -> Any:
        """HRESULT GetTransform(D3DTRANSFORMSTATETYPE State, D3DMATRIX *pMatrix)"""
        return matrix_from_array(self._state.transform(self._transform_state(State)))

    @d3d_method
    def MultiplyTransform(self, State: int, pMatrix: Any) -> HRESULT:
        """HRESULT MultiplyTransform(D3DTRANSFORMSTATETYPE State, const D3DMATRIX *pMatrix)

        The new transform is pMatrix times the current one (row vectors: pMatrix applies first).
        """
        state = self._transform_state(State)
        product = rounded_product(matrix("pMatrix", pMatrix), self._state.transform(state))
        if self._recording is not None:
            # the product of the device's transform: a recording does not change the device's state
            return self._record(("transform", state), product)
        self._state.transforms[state] = product
        self._state.changed(TRANSFORM_FEEDS.get(state, Feeds.NOTHING))
        return D3D_OK

    # --- material and lights --------------------------------------------------------------------
    @d3d_method
    def SetMaterial(self, pMaterial: D3DMATERIAL9) -> HRESULT:
        """HRESULT SetMaterial(const D3DMATERIAL9 *pMaterial)"""
        of_type("pMaterial", pMaterial, D3DMATERIAL9)
        if self._recording is not None:
            return self._record(("material",), material_copy(pMaterial))
        self._state.material = material_copy(pMaterial)
        self._state.changed(MATERIAL_FEEDS)
        return D3D_OK

    @d3d_method
    def GetMaterial(self) -> D3DMATERIAL9:
        """HRESULT GetMaterial(D3DMATERIAL9 *pMaterial)"""
        return copy.deepcopy(self._state.material)

    @d3d_method
    def SetLight(self, Index: int, pLight: D3DLIGHT9) -> HRESULT:
        """HRESULT SetLight(DWORD Index, const D3DLIGHT9 *pLight)"""
        index = dword("Index", Index)
        light = rounded_copy(of_type("pLight", pLight, D3DLIGHT9), "pLight")
        # D3D9: Type 0 and types above 5 are rejected, and negative attenuation on types 1, 2 and 5;
        # types 4 and 5 are accepted (and light nothing here); Range, Theta, Phi, Falloff and the
        # direction are not checked (oracle scene validation).
        light_type = dword("pLight.Type", light.Type)
        if light_type not in ACCEPTED_LIGHT_TYPES:
            raise fail(
                f"pLight.Type {light_type} is not D3DLIGHT_POINT (1), "
                "D3DLIGHT_SPOT (2) or D3DLIGHT_DIRECTIONAL (3)",
            )
        if light_type in ATTENUATED_LIGHT_TYPES:
            for name in ("Attenuation0", "Attenuation1", "Attenuation2"):
                value = getattr(light, name)
                if value < 0:
                    raise fail(f"pLight.{name} is {value}; attenuation must not be negative")
        if self._recording is not None:
            return self._record(("light", index), light)
        previous = self._state.lights.get(index)
        self._state.lights[index] = light
        # the key counts the enabled lights by type: a light keeping its type changes constants only
        same_type = previous is not None and previous.Type == light.Type
        self._state.changed(Feeds.LIGHTS if same_type else LIGHT_FEEDS)
        return D3D_OK

    @d3d_method
    def GetLight(self, Index: int) -> D3DLIGHT9:
        """HRESULT GetLight(DWORD Index, D3DLIGHT9 *pLight)"""
        index = dword("Index", Index)
        if index not in self._state.lights:
            raise fail(f"light {index} was never set")
        return copy.deepcopy(self._state.lights[index])

    @d3d_method
    def LightEnable(self, Index: int, Enable: int) -> HRESULT:
        """HRESULT LightEnable(DWORD Index, BOOL Enable)"""
        index = dword("Index", Index)
        enable = c_bool("Enable", Enable)
        if self._recording is not None:
            return self._record(("light_enable", index), enable)
        if index not in self._state.lights:
            # D3D9: enabling (or disabling) a light never set installs the default light
            # (IDirect3DDevice9::LightEnable reference page; oracle scene default_light).
            self._state.lights[index] = default_light()
        before = [light.Type for _, light in self._state.active_lights()]
        self._state.enable_light(index, enable)
        after = [light.Type for _, light in self._state.active_lights()]
        # the key counts the enabled lights by type
        self._state.changed(Feeds.LIGHTS if before == after else LIGHT_FEEDS)
        return D3D_OK

    @d3d_method
    def GetLightEnable(self, Index: int) -> int:
        """HRESULT GetLightEnable(DWORD Index, BOOL *pEnable)

        Nonzero when enabled: 128, the value Windows and Wine write for TRUE.
        """
        index = dword("Index", Index)
        if index not in self._state.lights:
            raise fail(f"light {index} was never set")
        # D3D9: TRUE comes back as 128 (DXVK d3d9_device.cpp "weird quirk"; Wine's d3d9 tests).
        return 128 if index in self._state.enabled_lights else 0

    # --- viewport, FVF, streams -----------------------------------------------------------------
    @d3d_method
    def GetViewport(self) -> D3DVIEWPORT9:
        """HRESULT GetViewport(D3DVIEWPORT9 *pViewport)"""
        return copy.deepcopy(self._state.viewport)

    @d3d_method
    def SetViewport(self, pViewport: D3DVIEWPORT9) -> HRESULT:
        """HRESULT SetViewport(const D3DVIEWPORT9 *pViewport)"""
        of_type("pViewport", pViewport, D3DVIEWPORT9)
        # D3D9: any viewport is accepted, one reaching beyond the render target included (Windows in Wine's
        # visual.c test_viewport, 1280x960 and 8192x8192 on a 640x480 target; the oracle: vp_beyond_target,
        # vp_huge), although the SetViewport reference page says INVALIDCALL; drawing and clearing stay
        # inside the target. An empty one (0 wide or high) draws and clears nothing (vp_width_0,
        # vp_height_0, vp_width_0_draw_renders_nothing, vp_width_0_clear_clears_nothing).
        vp = rounded_copy(pViewport, "pViewport")
        if self._recording is not None:
            return self._record(("viewport",), vp)
        self._state.viewport = vp
        self._state.changed(VIEWPORT_FEEDS)
        return D3D_OK

    # --- user clip planes -----------------------------------------------------------------------
    @d3d_method
    def SetClipPlane(self, Index: int, pPlane: Any) -> HRESULT:
        """HRESULT SetClipPlane(DWORD Index, const float *pPlane)

        pPlane: the four floats A, B, C, D of the plane A x + B y + C z + D w = 0 in world space; a point
        is clipped where the sum is negative.
        """
        index = dword("Index", Index)
        plane = _plane("pPlane", pPlane)
        if self._recording is not None:
            return self._record(("clip_plane", index), plane)
        if index >= MAX_USER_CLIP_PLANES:
            # D3D9: an index beyond MaxUserClipPlanes is accepted and clips nothing (oracle scene
            # clip_plane_index: SetClipPlane(6, 7, 31, 32, 0xFFFFFFFF) return D3D_OK, and plane 7 does not
            # become plane 5); kept for GetClipPlane
            self._extra_clip_planes[index] = plane
            return D3D_OK
        self._state.clip_planes[index] = plane
        self._state.changed(CLIP_PLANE_FEEDS)
        return D3D_OK

    @d3d_method
    def GetClipPlane(self, Index: int) -> tuple[float, float, float, float]:
        """HRESULT GetClipPlane(DWORD Index, float *pPlane)

        Returns the four floats of the plane (0, 0, 0, 0 until one is set).
        """
        index = dword("Index", Index)
        if index >= MAX_USER_CLIP_PLANES:
            return self._extra_clip_planes.get(index, (0.0, 0.0, 0.0, 0.0))
        return self._state.clip_planes[index]

    @d3d_method
    def SetFVF(self, FVF: int) -> HRESULT:
        """HRESULT SetFVF(DWORD FVF)"""
        fvf = dword("FVF", FVF)
        if fvf == 0:
            # D3D9: SetFVF(0) returns D3D_OK and changes nothing: GetFVF and draws keep the previous FVF
            # (oracle validation probe: set_fvf_0, get_fvf_after_set_fvf_0_is_the_previous,
            # fvf_0_draws_render_the_previous_fvf); a device that never had one still cannot draw
            # (dp_fvf_0).
            return D3D_OK
        if not fvf_is_valid(fvf):
            # D3D9: SetFVF does not validate; draws decode what they can (reserved bit 0 is ignored,
            # no position draws nothing) (oracle scenes validation and odd_fvf_draws).
            self._warn_once(
                ("SetFVF", fvf),
                f"SetFVF: FVF 0x{fvf:08X} is not a valid flexible vertex format; D3D9 accepts it",
            )
        if self._recording is not None:
            return self._record(("fvf",), fvf)
        if self._state.fvf != fvf or self._declaration is not None:
            # D3D9: SetFVF replaces the vertex declaration (oracle vertex_input_probe decl_after_fvf_*)
            self._state.fvf = fvf
            self._declaration = None
            self._state.changed(FVF_FEEDS)
        return D3D_OK

    @d3d_method
    def GetFVF(self) -> int:
        """HRESULT GetFVF(DWORD *pFVF)

        After SetVertexDeclaration: D3DFVF_XYZ or D3DFVF_XYZRHW for a declaration of that position alone,
        else 0 (fvf.fvf_of_declaration).
        """
        return self._state.fvf

    # --- vertex declarations ----------------------------------------------------------------------
    @d3d_method
    def CreateVertexDeclaration(self, pVertexElements: Any) -> IDirect3DVertexDeclaration9:
        """HRESULT CreateVertexDeclaration(const D3DVERTEXELEMENT9 *pVertexElements,
        IDirect3DVertexDeclaration9 **ppDecl)

        ``pVertexElements``: a list of D3DVERTEXELEMENT9 ending with D3DDECL_END().
        """
        return self._adopt(IDirect3DVertexDeclaration9(self, checked_elements(pVertexElements)))

    @d3d_method
    def SetVertexDeclaration(self, pDecl: IDirect3DVertexDeclaration9 | None) -> HRESULT:
        """HRESULT SetVertexDeclaration(IDirect3DVertexDeclaration9 *pDecl)

        Replaces the FVF: draws read the declaration's elements; NULL leaves neither (GetFVF 0).
        """
        if pDecl is not None:
            of_type("pDecl", pDecl, IDirect3DVertexDeclaration9)
            pDecl.check_alive()
            if pDecl.device is not self:
                raise fail("pDecl belongs to another device")
        if self._recording is not None:
            return self._record(("vertex_declaration",), pDecl)
        # D3D9: SetVertexDeclaration(NULL) is D3D_OK and leaves no declaration and FVF 0 (oracle
        # vertex_input_probe set_decl_null, decl_after_null, fvf_after_decl_null); the device keeps a
        # declaration it holds alive without a reference the program sees (refs_a_set).
        self._declaration = pDecl
        self._state.fvf = 0 if pDecl is None else pDecl.fvf
        self._state.changed(FVF_FEEDS)
        return D3D_OK

    @d3d_method
    def GetVertexDeclaration(self) -> IDirect3DVertexDeclaration9 | None:
        """HRESULT GetVertexDeclaration(IDirect3DVertexDeclaration9 **ppDecl)

        After SetFVF, the declaration D3D9 makes of the FVF (the same object for the same FVF).
        """
        declaration = self._declaration
        if declaration is None and self._state.fvf:
            # D3D9: oracle vertex_input_probe decl_after_fvf_xyz_diffuse, decl_after_same_fvf_is_same,
            # decl_after_fvf_again_is_first.
            declaration = self._fvf_declarations.get(self._state.fvf)
            if declaration is None:
                elements = tuple(declaration_of_fvf(self._state.fvf))
                declaration = IDirect3DVertexDeclaration9(self, elements)
                declaration.Release()  # the device's own: the program's references start from 0
                self._fvf_declarations[self._state.fvf] = declaration
        if declaration is not None:
            # D3D9: the program gets a reference (oracle refs_a_after_get).
            declaration.AddRef()
        return declaration

    @d3d_method
    def CreateVertexBuffer(
        self, Length: int, Usage: int, FVF: int, Pool: int, pSharedHandle: Any = None
    ) -> IDirect3DVertexBuffer9:
        """HRESULT CreateVertexBuffer(UINT Length, DWORD Usage, DWORD FVF, D3DPOOL Pool,
        IDirect3DVertexBuffer9 **ppVertexBuffer, HANDLE *pSharedHandle)"""
        fvf = dword("FVF", FVF)
        length, pool = _buffer_length_and_pool(Length, Pool)
        if fvf and not fvf_is_valid(fvf):
            raise fail(f"FVF 0x{fvf:08X} is not a valid flexible vertex format")
        if fvf and length < decode_fvf(fvf).size:
            raise fail(
                f"Length {length} is smaller than one vertex of FVF 0x{fvf:X} ({decode_fvf(fvf).size} bytes)",
            )
        return self._adopt(IDirect3DVertexBuffer9(self, self._seam, length, dword("Usage", Usage), fvf, pool))

    @d3d_method
    def CreateIndexBuffer(
        self, Length: int, Usage: int, Format: int, Pool: int, pSharedHandle: Any = None
    ) -> IDirect3DIndexBuffer9:
        """HRESULT CreateIndexBuffer(UINT Length, DWORD Usage, D3DFORMAT Format, D3DPOOL Pool,
        IDirect3DIndexBuffer9 **ppIndexBuffer, HANDLE *pSharedHandle)"""
        fmt = dword("Format", Format)
        length, pool = _buffer_length_and_pool(Length, Pool)
        if fmt not in (D3DFMT_INDEX16, D3DFMT_INDEX32):
            raise fail(f"Format {fmt} is not D3DFMT_INDEX16 (101) or D3DFMT_INDEX32 (102)")
        return self._adopt(IDirect3DIndexBuffer9(self, self._seam, length, dword("Usage", Usage), fmt, pool))

    @d3d_method
    def SetStreamSource(
        self, StreamNumber: int, pStreamData: IDirect3DVertexBuffer9 | None, OffsetInBytes: int, Stride: int
    ) -> HRESULT:
        """HRESULT SetStreamSource(UINT StreamNumber, IDirect3DVertexBuffer9 *pStreamData, UINT OffsetInBytes,
        UINT Stride)"""
        stream = dword("StreamNumber", StreamNumber)
        offset = dword("OffsetInBytes", OffsetInBytes)
        stride = dword("Stride", Stride)
        if stream >= 16:
            raise fail(f"StreamNumber {stream} is not below 16")
        if pStreamData is not None and not isinstance(pStreamData, IDirect3DVertexBuffer9):
            raise fail(
                f"pStreamData must be an IDirect3DVertexBuffer9, got {type(pStreamData).__name__}",
            )
        if pStreamData is not None:
            pStreamData.check_alive()
        if self._recording is not None:
            return self._record(("stream", stream), (pStreamData, offset, stride))
        # D3D9: any offset and stride are accepted, 0 and beyond the buffer included (oracle
        # vertex_input_probe set_stream_1_stride_0, set_stream_1_offset_beyond, set_stream_1_stride_huge);
        # draws check the vertices they read.
        self._bind_stream((pStreamData, offset, stride), stream)
        return D3D_OK

    def _bind_stream(self, binding: tuple[IDirect3DVertexBuffer9 | None, int, int], stream: int = 0) -> None:
        # D3D9: the device holds a reference to bound buffers, so a buffer released while bound stays
        # usable until it is unbound (IDirect3DDevice9::SetStreamSource reference page).
        previous = self._stream if stream == 0 else self._streams.get(stream, NO_STREAM)
        if binding[0] is not None:
            binding[0].AddRef()
        if previous[0] is not None:
            previous[0].Release()
        if stream == 0:
            self._stream = binding
        elif binding[0] is None:
            self._streams.pop(stream, None)
        else:
            self._streams[stream] = binding

    def _bind_indices(self, buffer: IDirect3DIndexBuffer9 | None) -> None:
        # D3D9: as for streams, SetIndices holds a reference to the index buffer.
        if buffer is not None:
            buffer.AddRef()
        if self._indices is not None:
            self._indices.Release()
        self._indices = buffer

    @d3d_method
    def GetStreamSource(self, StreamNumber: int) -> tuple[IDirect3DVertexBuffer9 | None, int, int]:
        """HRESULT GetStreamSource(UINT StreamNumber, IDirect3DVertexBuffer9 **ppStreamData,
        UINT *pOffsetInBytes, UINT *pStride)"""
        stream = dword("StreamNumber", StreamNumber)
        if stream >= MAX_STREAMS:
            raise fail(f"StreamNumber {stream} is not below 16")  # D3D9: oracle get_stream_16
        return self._stream if stream == 0 else self._streams.get(stream, NO_STREAM)

    @d3d_method
    def SetStreamSourceFreq(self, StreamNumber: int, Setting: int) -> HRESULT:
        """HRESULT SetStreamSourceFreq(UINT StreamNumber, UINT Setting)

        Instancing: D3DSTREAMSOURCE_INDEXEDDATA | n on stream 0 draws n instances, a stream of
        D3DSTREAMSOURCE_INSTANCEDATA | d reads its vertex instance / d for every vertex of an instance.
        """
        stream = dword("StreamNumber", StreamNumber)
        setting = dword("Setting", Setting)
        flags, value = setting & FREQUENCY_FLAGS, setting & ~FREQUENCY_FLAGS
        # D3D9: oracle vertex_input_probe set_freq_*: stream 0 may not hold instance data, no stream both
        # flags, no setting a divider or count of 0; a StreamNumber of 16 or more is accepted and stores
        # nothing here.
        if flags == FREQUENCY_FLAGS:
            raise fail(f"Setting 0x{setting:08X} holds both INDEXEDDATA and INSTANCEDATA")
        if stream == 0 and flags == D3DSTREAMSOURCE_INSTANCEDATA:
            raise fail("stream 0 cannot hold D3DSTREAMSOURCE_INSTANCEDATA")
        if value == 0:
            raise fail(f"Setting 0x{setting:08X} has a count or divider of 0")
        if self._recording is not None:
            return self._record(("stream_frequency", stream), setting)
        if stream < MAX_STREAMS:
            self._frequencies[stream] = setting
        return D3D_OK

    @d3d_method
    def GetStreamSourceFreq(self, StreamNumber: int) -> int:
        """HRESULT GetStreamSourceFreq(UINT StreamNumber, UINT *pSetting)"""
        stream = dword("StreamNumber", StreamNumber)
        return self._frequencies[stream] if stream < MAX_STREAMS else 1

    @d3d_method
    def SetIndices(self, pIndexData: IDirect3DIndexBuffer9 | None) -> HRESULT:
        """HRESULT SetIndices(IDirect3DIndexBuffer9 *pIndexData)"""
        if pIndexData is not None and not isinstance(pIndexData, IDirect3DIndexBuffer9):
            raise fail(f"pIndexData must be an IDirect3DIndexBuffer9, got {type(pIndexData).__name__}")
        if pIndexData is not None:
            pIndexData.check_alive()
        if self._recording is not None:
            return self._record(("indices",), pIndexData)
        self._bind_indices(pIndexData)
        return D3D_OK

    @d3d_method
    def GetIndices(self) -> IDirect3DIndexBuffer9 | None:
        """HRESULT GetIndices(IDirect3DIndexBuffer9 **ppIndexData)"""
        return self._indices

    # --- scene, clear, present ------------------------------------------------------------------
    @d3d_method
    def BeginScene(self) -> HRESULT:
        """HRESULT BeginScene()"""
        if self._in_scene:
            raise fail("BeginScene was already called (no EndScene since)")
        self._in_scene = True
        return D3D_OK

    @d3d_method
    def EndScene(self) -> HRESULT:
        """HRESULT EndScene()"""
        if not self._in_scene:
            raise fail("EndScene without BeginScene")
        self._in_scene = False
        return D3D_OK

    @d3d_method
    def Clear(self, Count: int, pRects: Any, Flags: int, Color: int, Z: float, Stencil: int) -> HRESULT:
        """HRESULT Clear(DWORD Count, const D3DRECT *pRects, DWORD Flags, D3DCOLOR Color, float Z,
        DWORD Stencil)

        Clears the viewport, or the given rectangles inside it.
        """
        count = dword("Count", Count)
        rect_list = None if pRects is None else _clear_rects(pRects, count)
        flags = dword("Flags", Flags)
        color = dword("Color", Color)
        # D3D9: a Z outside [0, 1] is accepted (oracle validation probe clear_z_2); the depth buffer
        # holds [0, 1], so the value is clamped as GL clamps a depth clear value.
        z = float32("Z", Z)
        z = 0.0 if z != z else min(max(z, 0.0), 1.0)  # NaN clears to 0, as GL's clamp gives
        dword("Stencil", Stencil)
        # D3D9: bits beyond TARGET, ZBUFFER and STENCIL are ignored (D3D_OK on the oracle: validation probe
        # clear_flags_unknown_bit, clear_flags_only_unknown_bits, clear_flags_all_bits; no Windows result
        # or documentation says otherwise).
        flags &= D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER | D3DCLEAR_STENCIL
        if not flags:
            # D3D9: Flags 0 clears nothing and returns D3D_OK (oracle validation probe clear_flags_0).
            return D3D_OK
        if flags & (D3DCLEAR_ZBUFFER | D3DCLEAR_STENCIL) and not self._depth_bound:
            # D3D9: oracle target_probe nods_clear_zbuffer, nods_clear_stencil
            raise fail("D3DCLEAR_ZBUFFER or STENCIL without a depth stencil surface")
        if flags & D3DCLEAR_STENCIL and not self._has_stencil:
            # D3D9: "if you specify the D3DCLEAR_STENCIL flag when the depth-buffer format does not contain
            # stencil buffer information, this method will fail" (IDirect3DDevice9::Clear reference page):
            # D3DERR_INVALIDCALL for D16, D24X8, D32. Wine returns D3D_OK (oracle pixelops_probe
            # clear_stencil_d16, clear_stencil_d24x8); Windows is followed.
            raise fail(
                f"D3DCLEAR_STENCIL: the depth buffer's format {self._pp.AutoDepthStencilFormat} has no "
                "stencil"
            )
        if count and rect_list is None:
            raise fail(f"Count is {count} but pRects is NULL")
        vp = self._state.viewport
        box = (vp.X, vp.Y, vp.X + vp.Width, vp.Y + vp.Height)
        rects = [box]
        if count and rect_list is not None:
            if len(rect_list) < count:
                raise fail(f"Count is {count} but pRects holds {len(rect_list)} rectangles")
            rects = [
                (max(x1, box[0]), max(y1, box[1]), min(x2, box[2]), min(y2, box[3]))
                for x1, y1, x2, y2 in rect_list
            ]
        clear_color = color if flags & D3DCLEAR_TARGET else None
        # a depth stencil smaller than the render target is not drawn into (_rebind): nothing to clear there
        clear_z = z if flags & D3DCLEAR_ZBUFFER and self._has_depth else None
        clear_stencil = int(Stencil) & 0xFF if flags & D3DCLEAR_STENCIL and self._has_depth else None
        if clear_color is None and clear_z is None and clear_stencil is None:
            return D3D_OK
        if self._state.render_states[D3DRS_SCISSORTESTENABLE]:
            # D3D9: with SCISSORTESTENABLE a clear stays inside the scissor rectangle too (oracle scene
            # scissor_srgb, dump scissor)
            left, top, right, bottom = self._state.scissor_rect
            rects = [
                (max(x1, left), max(y1, top), min(x2, right), min(y2, bottom)) for x1, y1, x2, y2 in rects
            ]
        # D3D9: a colour clear is encoded to sRGB while SRGBWRITEENABLE is on (oracle scene scissor_srgb,
        # dump srgb; Wine's visual.c clear_test: 0x7f clears to 0xbb)
        srgb = bool(self._state.render_states[D3DRS_SRGBWRITEENABLE])
        self._backend.clear(self._target, rects, clear_color, clear_z, clear_stencil, srgb)
        if self._drawn_texture is not None:
            self._drawn_texture.written()
        if self._render_target is self._back_buffer:
            self._drawn_since_present = True
            for observer in self.emu.observers:
                observer.on_clear(rects, clear_color, clear_z)
        return D3D_OK

    @d3d_method
    def Present(
        self,
        pSourceRect: Any = None,
        pDestRect: Any = None,
        hDestWindowOverride: Any = None,
        pDirtyRegion: Any = None,
    ) -> HRESULT:
        """HRESULT Present(const RECT *pSourceRect, const RECT *pDestRect, HWND hDestWindowOverride,
        const RGNDATA *pDirtyRegion)

        There is no window: the back buffer keeps its contents (read it with GetRenderTargetData); it is
        also the front buffer GetFrontBufferData reads.
        """
        if self._lost:
            # D3D9: Present on a device whose Reset failed is D3DERR_DEVICELOST (oracle device_probe
            # present_after_failed_reset).
            raise fail("the device is lost: a Reset failed; Reset it again", D3DERR_DEVICELOST)
        # the frame's draws run now, as D3D9 submits its command buffer at Present
        self._backend.queue.flush(FlushPoint.PRESENT)
        if self._front_wanted:
            self._front = self._back_buffer.bgrx_pixels().copy()
        else:
            self._front = None
        self._drawn_since_present = False
        self._presented = True
        return D3D_OK

    @d3d_method
    def TestCooperativeLevel(self) -> HRESULT:
        """HRESULT TestCooperativeLevel()"""
        if self._lost:
            # D3D9: after a failed Reset (oracle device_probe test_cooperative_level_after_failed_reset).
            raise fail("a Reset failed; the device must be Reset", D3DERR_DEVICENOTRESET)
        return D3D_OK

    # --- surfaces -------------------------------------------------------------------------------
    @d3d_method
    def GetBackBuffer(self, iSwapChain: int, iBackBuffer: int, Type: int) -> IDirect3DSurface9:
        """HRESULT GetBackBuffer(UINT iSwapChain, UINT iBackBuffer, D3DBACKBUFFER_TYPE Type,
        IDirect3DSurface9 **ppBackBuffer)"""
        if dword("iSwapChain", iSwapChain) != 0:
            raise fail(f"iSwapChain {iSwapChain} does not exist (only 0)")
        if dword("iBackBuffer", iBackBuffer) != 0:
            raise fail(f"iBackBuffer {iBackBuffer} does not exist (only 0)")
        self._back_buffer.AddRef()
        return self._back_buffer

    @d3d_method
    def GetRenderTarget(self, RenderTargetIndex: int) -> IDirect3DSurface9:
        """HRESULT GetRenderTarget(DWORD RenderTargetIndex, IDirect3DSurface9 **ppRenderTarget)"""
        index = dword("RenderTargetIndex", RenderTargetIndex)
        if index >= 4:
            # D3D9: oracle target_probe grt_4
            raise fail(f"RenderTargetIndex {index} is not below 4")
        if index != 0:
            # D3D9: oracle target_probe grt_1 (D3DERR_NOTFOUND, NULL)
            raise fail(f"no render target is set at index {index}", D3DERR_NOTFOUND)
        # D3D9: the surface gains a reference (oracle target_probe refs_rt_after_get)
        self._render_target.AddRef()
        return self._render_target

    @d3d_method
    def SetRenderTarget(self, RenderTargetIndex: int, pRenderTarget: IDirect3DSurface9 | None) -> HRESULT:
        """HRESULT SetRenderTarget(DWORD RenderTargetIndex, IDirect3DSurface9 *pRenderTarget)

        Draws and clears go to ``pRenderTarget`` (a surface of CreateRenderTarget, the back buffer, or a
        level of a D3DUSAGE_RENDERTARGET texture); the viewport becomes the whole target.
        """
        index = dword("RenderTargetIndex", RenderTargetIndex)
        if index >= SIMULTANEOUS_RENDER_TARGETS:
            # D3D9: an index at or beyond D3DCAPS9.NumSimultaneousRTs (1 here) is D3DERR_INVALIDCALL, NULL
            # included (the SetRenderTarget page; the oracle, with 4, takes 1..3: srt_1_rt, srt_3_null,
            # and rejects 4: srt_4_null)
            raise fail(f"RenderTargetIndex {index} is not below NumSimultaneousRTs (1)")
        if pRenderTarget is None:
            # D3D9: oracle target_probe srt_0_null
            raise fail("pRenderTarget is NULL: render target 0 cannot be unset")
        surface = of_type("pRenderTarget", pRenderTarget, IDirect3DSurface9)
        surface.check_alive()
        if surface.render_target is None:
            # D3D9: depth stencils, plain surfaces and levels of textures without D3DUSAGE_RENDERTARGET are
            # refused (oracle target_probe srt_0_depth_surface, srt_0_plain_default, srt_0_plain_sysmem,
            # srt_0_managed_texture_level, srt_0_default_texture_level)
            raise fail("pRenderTarget is not a render target (D3DUSAGE_RENDERTARGET)")
        self._bind_surface(self._render_target, surface)
        self._render_target = surface
        self._rebind()
        # D3D9: the viewport becomes the whole target, MinZ 0 and MaxZ 1, even for the target already set
        # (oracle target_probe srt_viewport_*, srt_same_again_viewport_width)
        self._state.viewport = D3DVIEWPORT9(X=0, Y=0, Width=surface.width, Height=surface.height, MinZ=0.0,
                                            MaxZ=1.0)
        self._state.changed(VIEWPORT_FEEDS)
        # D3D9: the scissor rectangle becomes the whole target too (IDirect3DDevice9::SetRenderTarget page)
        self._state.scissor_rect = (0, 0, surface.width, surface.height)  # type: ignore[assignment]
        self._state.changed(SCISSOR_FEEDS)
        return D3D_OK

    @d3d_method
    def GetDepthStencilSurface(self) -> IDirect3DSurface9:
        """HRESULT GetDepthStencilSurface(IDirect3DSurface9 **ppZStencilSurface)"""
        if self._depth_surface is None:
            # D3D9: oracle target_probe gds_null (D3DERR_NOTFOUND, NULL)
            raise fail("no depth stencil surface is set", D3DERR_NOTFOUND)
        self._depth_surface.AddRef()
        return self._depth_surface

    @d3d_method
    def SetDepthStencilSurface(self, pNewZStencil: IDirect3DSurface9 | None) -> HRESULT:
        """HRESULT SetDepthStencilSurface(IDirect3DSurface9 *pNewZStencil)

        None draws without a depth buffer (no depth test or write; Clear of the z-buffer fails).
        """
        surface = None
        if pNewZStencil is not None:
            surface = of_type("pNewZStencil", pNewZStencil, IDirect3DSurface9)
            surface.check_alive()
            if surface.depth_stencil is None:
                # D3D9: oracle target_probe sds_rt_surface, sds_plain
                raise fail("pNewZStencil is not a depth stencil surface (D3DUSAGE_DEPTHSTENCIL)")
        self._bind_surface(self._depth_surface, surface)
        self._depth_surface = surface
        self._rebind()
        return D3D_OK

    def _size_and_multisample(self, Width: Any, Height: Any, MultiSample: Any,
                              MultisampleQuality: Any) -> tuple[int, int, int, int]:
        width, height = dword("Width", Width), dword("Height", Height)
        multisample = dword("MultiSample", MultiSample)
        quality = dword("MultisampleQuality", MultisampleQuality)
        if width == 0 or height == 0:
            # D3D9: oracle target_probe crt_width_0, crt_height_0, cds_width_0
            raise fail(f"the size {width}x{height} is empty")
        if width > MAX_TARGET_SIZE or height > MAX_TARGET_SIZE:
            # D3D9: the oracle makes 16385 wide ones (crt_16385, cds_16385); nothing could draw into them
            raise fail(f"the size {width}x{height} exceeds {MAX_TARGET_SIZE} (the GL render-target limit)")
        # D3D9: NONE with any quality and NONMASKABLE with quality 0 are taken (oracle target_probe
        # crt_quality_1, crt_nonmaskable_q0); sample counts are refused where the device has none
        # (crt_multisample_2, crt_multisample_17): they draw single-sampled here
        if multisample not in (D3DMULTISAMPLE_NONE, D3DMULTISAMPLE_NONMASKABLE) or (
            multisample == D3DMULTISAMPLE_NONMASKABLE and quality
        ):
            raise fail(f"MultiSample {multisample} with quality {quality}: only D3DMULTISAMPLE_NONE (0) and "
                       "NONMASKABLE (1) quality 0 exist here")
        return width, height, multisample, quality

    @d3d_method
    def CreateRenderTarget(
        self,
        Width: int,
        Height: int,
        Format: int,
        MultiSample: int,
        MultisampleQuality: int,
        Lockable: int,
        pSharedHandle: Any = None,
    ) -> IDirect3DSurface9:
        """HRESULT CreateRenderTarget(UINT Width, UINT Height, D3DFORMAT Format, D3DMULTISAMPLE_TYPE
        MultiSample, DWORD MultisampleQuality, BOOL Lockable, IDirect3DSurface9 **ppSurface, HANDLE
        *pSharedHandle)"""
        fmt = dword("Format", Format)
        lockable = bool(dword("Lockable", Lockable))
        width, height, multisample, quality = self._size_and_multisample(Width, Height, MultiSample,
                                                                         MultisampleQuality)
        if fmt not in RENDER_TARGET_FORMATS:
            if fmt in OTHER_RENDER_TARGET_FORMATS:
                # D3D9: the oracle makes them (target_probe crt_r5g6b5, crt_a16b16g16r16f, ...)
                raise fail(f"Format {fmt}: render targets are emulated in D3DFMT_A8R8G8B8 (21) and "
                           "X8R8G8B8 (22) only", D3DERR_NOTAVAILABLE)
            # D3D9: oracle target_probe crt_a1r5g5b5, crt_dxt1, crt_d24s8, crt_unknown
            raise fail(f"Format {fmt} is not a render-target format")
        surface = IDirect3DSurface9(self, self._seam, width, height, fmt, D3DPOOL_DEFAULT,
                                    usage=D3DUSAGE_RENDERTARGET, lockable=lockable,
                                    render_target=self._seam.create_color_buffer(None, width, height),
                                    multisample=(multisample, quality))
        self._seam.free_with(surface, surface.render_target)
        return self._adopt(surface)

    @d3d_method
    def CreateDepthStencilSurface(
        self,
        Width: int,
        Height: int,
        Format: int,
        MultiSample: int,
        MultisampleQuality: int,
        Discard: int,
        pSharedHandle: Any = None,
    ) -> IDirect3DSurface9:
        """HRESULT CreateDepthStencilSurface(UINT Width, UINT Height, D3DFORMAT Format, D3DMULTISAMPLE_TYPE
        MultiSample, DWORD MultisampleQuality, BOOL Discard, IDirect3DSurface9 **ppSurface, HANDLE
        *pSharedHandle)

        Every format holds depth on the 24-bit grid of D3DFMT_D24S8 (D16's coarser steps are not
        emulated); Discard is accepted and changes nothing.
        """
        fmt = dword("Format", Format)
        dword("Discard", Discard)
        width, height, multisample, quality = self._size_and_multisample(Width, Height, MultiSample,
                                                                         MultisampleQuality)
        if fmt not in DEPTH_STENCIL_FORMATS:
            # D3D9: oracle target_probe cds_d32, cds_d15s1, cds_d24x4s4, cds_x8r8g8b8, cds_unknown
            raise fail(f"Format {fmt} is not a depth-stencil format the device offers")
        surface = IDirect3DSurface9(self, self._seam, width, height, fmt, D3DPOOL_DEFAULT,
                                    usage=D3DUSAGE_DEPTHSTENCIL, lockable=False,
                                    depth_stencil=self._seam.create_depth_stencil(None, width, height),
                                    multisample=(multisample, quality))
        self._seam.free_with(surface, surface.depth_stencil)
        return self._adopt(surface)

    @d3d_method
    def CreateOffscreenPlainSurface(
        self, Width: int, Height: int, Format: int, Pool: int, pSharedHandle: Any = None
    ) -> IDirect3DSurface9:
        """HRESULT CreateOffscreenPlainSurface(UINT Width, UINT Height, D3DFORMAT Format, D3DPOOL Pool,
        IDirect3DSurface9 **ppSurface, HANDLE *pSharedHandle)"""
        width = dword("Width", Width)
        height = dword("Height", Height)
        fmt = dword("Format", Format)
        pool = dword("Pool", Pool)
        if width == 0 or height == 0 or width > MAX_TARGET_SIZE or height > MAX_TARGET_SIZE:
            raise fail(f"size {width}x{height} must be 1..{MAX_TARGET_SIZE} on each side")
        if fmt not in (D3DFMT_X8R8G8B8, D3DFMT_A8R8G8B8):
            raise fail(
                f"Format {fmt} is not D3DFMT_X8R8G8B8 (22) or D3DFMT_A8R8G8B8 (21)",
                D3DERR_NOTAVAILABLE,
            )
        if pool == D3DPOOL_MANAGED or pool > D3DPOOL_SCRATCH:
            raise fail(f"Pool {pool} must be DEFAULT, SYSTEMMEM or SCRATCH")
        try:
            return self._adopt(IDirect3DSurface9(self, self._seam, width, height, fmt, pool))
        except MemoryError:
            # Host memory exhausted: E_OUTOFMEMORY naming the size, as for the reference backend's targets.
            needed = width * height * 4
            raise fail(f"a {width}x{height} surface needs {needed} bytes", E_OUTOFMEMORY) from None

    @d3d_method
    def GetRenderTargetData(
        self, pRenderTarget: IDirect3DSurface9, pDestSurface: IDirect3DSurface9
    ) -> HRESULT:
        """HRESULT GetRenderTargetData(IDirect3DSurface9 *pRenderTarget, IDirect3DSurface9 *pDestSurface)"""
        src, dst = pRenderTarget, pDestSurface
        if not isinstance(src, IDirect3DSurface9) or src.render_target is None:
            # D3D9: oracle target_probe grtd_depth_src; the oracle also reads system-memory and plain
            # surfaces (grtd_src_sysmem, grtd_src_plain_default), which the GetRenderTargetData page excludes
            raise fail("pRenderTarget must be a render target surface")
        if not isinstance(dst, IDirect3DSurface9) or dst.pool != D3DPOOL_SYSTEMMEM or dst.memory is None:
            # D3D9: the GetRenderTargetData page (the oracle also writes DEFAULT and SCRATCH surfaces:
            # grtd_dest_default, grtd_dest_scratch); a level of a SYSTEMMEM texture is one
            # (grtd_rtt_to_sysmem_texture_level)
            raise fail("pDestSurface must be a D3DPOOL_SYSTEMMEM surface")
        src.check_alive()
        dst.check_alive()
        if (src.width, src.height) != (dst.width, dst.height):
            raise fail(
                f"pDestSurface is {dst.width}x{dst.height}, the render target {src.width}x{src.height}",
            )
        if dst.format != src.format and {dst.format, src.format} != {D3DFMT_X8R8G8B8, D3DFMT_A8R8G8B8}:
            raise fail("pDestSurface's format differs from the render target's")
        memory = dst.memory
        if memory.shape == (src.height, 4 * src.width) and memory.flags.c_contiguous:
            src.bgrx_pixels(out=memory)  # read straight into the surface: no 1.2 MB copy per 640x480 frame
            dst.written()
        else:
            dst.write_bgra(0, 0, src.bgrx_pixels())
        return D3D_OK

    # --- surface copies -----------------------------------------------------------------------------
    def _default_pool_color(self, name: str, surface: Any, render_target: bool,
                            texture_levels: bool = False) -> IDirect3DSurface9:
        """A live D3DPOOL_DEFAULT colour surface: a render target (surface, back buffer or render-target
        texture level), or where not ``render_target`` also a plain offscreen surface (and with
        ``texture_levels`` any texture's level)."""
        surface = of_type(name, surface, IDirect3DSurface9)
        surface.check_alive()
        if surface.pool != D3DPOOL_DEFAULT:
            raise fail(f"{name} must be in D3DPOOL_DEFAULT (its pool is {surface.pool})")
        level = isinstance(surface, TextureLevelSurface) and not texture_levels
        if surface.render_target is None and (render_target or level):
            raise fail(f"{name} must be a render target (a surface or level of D3DUSAGE_RENDERTARGET)")
        return surface

    @d3d_method
    def ColorFill(self, pSurface: IDirect3DSurface9, pRect: RECT | None, color: int) -> HRESULT:
        """HRESULT ColorFill(IDirect3DSurface9 *pSurface, const RECT *pRect, D3DCOLOR color)"""
        value = dword("color", color)
        if isinstance(pSurface, IDirect3DSurface9) and pSurface.depth_stencil is not None:
            raise fail("pSurface is a depth stencil surface")  # D3D9: oracle target_probe cf_depth
        # D3D9: render targets, render-target texture levels and DEFAULT-pool plain surfaces (oracle
        # target_probe cf_rt, cf_rtt_level, cf_plain_default); system memory and levels of other textures
        # are refused (cf_plain_sysmem, cf_managed_texture_level, cf_default_texture_level)
        surface = self._default_pool_color("pSurface", pSurface, render_target=False)
        left, top, right, bottom = _surface_rect("pRect", pRect, surface)
        b, g, r, a = value & 255, (value >> 8) & 255, (value >> 16) & 255, value >> 24
        if surface.format == D3DFMT_X8R8G8B8:
            a = 255  # D3D9: the X byte reads back 0xff (oracle target_probe cf_x8r8g8b8_pixel)
        block = np.empty((bottom - top, right - left, 4), dtype=np.uint8)
        block[:] = (b, g, r, a)
        surface.write_bgra(left, top, block.reshape(bottom - top, -1))
        return D3D_OK

    @d3d_method
    def StretchRect(
        self,
        pSourceSurface: IDirect3DSurface9,
        pSourceRect: RECT | None,
        pDestSurface: IDirect3DSurface9,
        pDestRect: RECT | None,
        Filter: int,
    ) -> HRESULT:
        """HRESULT StretchRect(IDirect3DSurface9 *pSourceSurface, const RECT *pSourceRect,
        IDirect3DSurface9 *pDestSurface, const RECT *pDestRect, D3DTEXTUREFILTERTYPE Filter)

        Copies (and scales) a rectangle between D3DPOOL_DEFAULT surfaces into a render target: POINT (and
        NONE) take the texel under each destination pixel's centre, LINEAR filters between the four nearest.
        """
        filter_type = dword("Filter", Filter)
        src = of_type("pSourceSurface", pSourceSurface, IDirect3DSurface9)
        dst = of_type("pDestSurface", pDestSurface, IDirect3DSurface9)
        if src.depth_stencil is not None or dst.depth_stencil is not None:
            # D3D9: depth stencils only to depth stencils (oracle target_probe sr_ds_to_rt, sr_rt_to_ds)
            if src.depth_stencil is None or dst.depth_stencil is None:
                raise fail("a depth stencil surface copies only to another depth stencil surface")
            raise fail("StretchRect between depth stencil surfaces is not emulated", D3DERR_NOTAVAILABLE)
        if filter_type not in (D3DTEXF_NONE, D3DTEXF_POINT, D3DTEXF_LINEAR):
            # D3D9: oracle target_probe sr_filter_anisotropic, sr_filter_gaussian, sr_filter_0x55
            raise fail(f"Filter {filter_type} is not D3DTEXF_NONE, POINT or LINEAR")
        # D3D9: the sources are D3DPOOL_DEFAULT surfaces, texture levels included (oracle target_probe
        # sr_default_texture_level_to_rt; sr_sysmem_to_rt, sr_managed_texture_level_to_rt refused)
        src = self._default_pool_color("pSourceSurface", src, render_target=False, texture_levels=True)
        src.check_alive()
        dst = of_type("pDestSurface", dst, IDirect3DSurface9)
        dst.check_alive()
        if dst.pool != D3DPOOL_DEFAULT:
            raise fail(f"pDestSurface must be in D3DPOOL_DEFAULT (its pool is {dst.pool})")  # sr_rt_to_sysmem
        if dst.render_target is None:
            # D3D9: a plain surface receives only from a plain surface (the StretchRect page's table, and the
            # oracle: sr_plain_default_to_plain_default); texture levels without D3DUSAGE_RENDERTARGET never
            # (sr_rt_to_default_texture_level). The oracle also copies render targets into plain surfaces
            # (sr_rt_to_plain_default), which the StretchRect page forbids.
            if isinstance(dst, TextureLevelSurface) or src.render_target is not None:
                raise fail("pDestSurface must be a render target (a plain surface only from a plain surface)")
        sx0, sy0, sx1, sy1 = _surface_rect("pSourceRect", pSourceRect, src)
        dx0, dy0, dx1, dy1 = _surface_rect("pDestRect", pDestRect, dst)
        pixels = src.bgrx_pixels().reshape(src.height, src.width, 4)
        block = _stretched(pixels, (sx0, sy0, sx1, sy1), dx1 - dx0, dy1 - dy0, filter_type == D3DTEXF_LINEAR)
        if src.format == D3DFMT_X8R8G8B8 and dst.format != D3DFMT_X8R8G8B8:
            block[:, :, 3] = 255
        dst.write_bgra(dx0, dy0, block.reshape(dy1 - dy0, -1))
        return D3D_OK

    @d3d_method
    def UpdateSurface(
        self,
        pSourceSurface: IDirect3DSurface9,
        pSourceRect: RECT | None,
        pDestinationSurface: IDirect3DSurface9,
        pDestPoint: Any = None,
    ) -> HRESULT:
        """HRESULT UpdateSurface(IDirect3DSurface9 *pSourceSurface, const RECT *pSourceRect,
        IDirect3DSurface9 *pDestinationSurface, const POINT *pDestPoint)

        Copies a rectangle of a D3DPOOL_SYSTEMMEM surface into a D3DPOOL_DEFAULT one of the same format,
        unscaled, at ``pDestPoint`` (an object with x and y, or (x, y); None: (0, 0)).
        """
        src = of_type("pSourceSurface", pSourceSurface, IDirect3DSurface9)
        dst = of_type("pDestinationSurface", pDestinationSurface, IDirect3DSurface9)
        src.check_alive()
        dst.check_alive()
        if src.depth_stencil is not None or dst.depth_stencil is not None:
            raise fail("depth stencil surfaces cannot be updated")  # D3D9: oracle us_sysmem_to_depth
        # D3D9: the UpdateSurface page: the source in D3DPOOL_SYSTEMMEM, the destination in D3DPOOL_DEFAULT
        # (the oracle also copies DEFAULT to DEFAULT, SYSTEMMEM to SYSTEMMEM and SCRATCH to DEFAULT:
        # target_probe us_default_to_default, us_sysmem_to_sysmem, us_scratch_to_default)
        if src.pool != D3DPOOL_SYSTEMMEM:
            raise fail(f"pSourceSurface must be in D3DPOOL_SYSTEMMEM (its pool is {src.pool})")
        if dst.pool != D3DPOOL_DEFAULT:
            raise fail(f"pDestinationSurface must be in D3DPOOL_DEFAULT (its pool is {dst.pool})")
        if src.format != dst.format:
            raise fail(f"the formats differ ({src.format} and {dst.format})")  # D3D9: us_format_mismatch
        left, top, right, bottom = _surface_rect("pSourceRect", pSourceRect, src)
        x, y = _point("pDestPoint", pDestPoint)
        width, height = right - left, bottom - top
        if x < 0 or y < 0 or x + width > dst.width or y + height > dst.height:
            # D3D9: oracle target_probe us_rect_point_beyond, us_point_only, us_larger_into_smaller
            raise fail(f"a {width}x{height} rectangle at ({x}, {y}) does not fit the "
                       f"{dst.width}x{dst.height} destination")
        if src.format not in RENDER_TARGET_FORMATS:
            raise fail(f"UpdateSurface of Format {src.format} is not emulated (A8R8G8B8, X8R8G8B8)",
                       D3DERR_NOTAVAILABLE)
        rows = src.bgrx_pixels()[top:bottom, 4 * left : 4 * right]
        dst.write_bgra(x, y, np.array(rows))
        return D3D_OK

    @d3d_method
    def UpdateTexture(
        self, pSourceTexture: IDirect3DBaseTexture9, pDestinationTexture: IDirect3DBaseTexture9
    ) -> HRESULT:
        """HRESULT UpdateTexture(IDirect3DBaseTexture9 *pSourceTexture, IDirect3DBaseTexture9
        *pDestinationTexture)

        Copies every level of a D3DPOOL_SYSTEMMEM texture into a D3DPOOL_DEFAULT texture of the same type
        and format; with fewer destination levels, the source's smallest levels are matched (the
        UpdateTexture page).
        """
        src = of_type("pSourceTexture", pSourceTexture, IDirect3DBaseTexture9)
        dst = of_type("pDestinationTexture", pDestinationTexture, IDirect3DBaseTexture9)
        src.check_alive()
        dst.check_alive()
        if src.GetType() != dst.GetType():
            raise fail("the textures are of different types")  # D3D9: oracle target_probe ut_cube_to_2d
        if src.pool != D3DPOOL_SYSTEMMEM or dst.pool != D3DPOOL_DEFAULT:
            # D3D9: oracle target_probe ut_default_to_default, ut_sysmem_to_sysmem, ut_sysmem_to_managed
            raise fail("pSourceTexture must be in D3DPOOL_SYSTEMMEM, pDestinationTexture in D3DPOOL_DEFAULT")
        if src.format != dst.format:
            raise fail(f"the formats differ ({src.format} and {dst.format})")  # ut_format_mismatch
        src_levels, dst_levels = src.GetLevelCount(), dst.GetLevelCount()
        skip = src_levels - dst_levels
        # D3D9: the UpdateTexture page: the destination's levels match the source's smallest ones, their
        # sizes equal; a source with fewer levels fails. The oracle accepts a source with fewer levels and
        # levels of other sizes, copying nothing there (ut_dest_more_levels, ut_dest_fewer_levels).
        if skip < 0:
            raise fail(f"the source has {src_levels} levels, fewer than the destination's {dst_levels}")
        for level in range(dst_levels):
            src_desc, dst_desc = src.GetLevelDesc(level + skip), dst.GetLevelDesc(level)
            src_size, dst_size = _level_size(src_desc), _level_size(dst_desc)
            if src_size != dst_size:
                raise fail(
                    f"level {level + skip} of the source is {src_size}, "
                    f"level {level} of the destination {dst_size}"
                )
        for face in range(dst.face_count):
            for level in range(dst_levels):
                dst.write_level(face, level, 0, 0, np.array(src.level_memory(face, level + skip)))
        return D3D_OK

    @d3d_method
    def GetDeviceCaps(self) -> D3DCAPS9:
        """HRESULT GetDeviceCaps(D3DCAPS9 *pCaps)"""
        return emulator_caps()

    @d3d_method
    def GetDirect3D(self) -> IDirect3D9:
        """HRESULT GetDirect3D(IDirect3D9 **ppD3D9)"""
        # D3D9: the IDirect3D9 gains a reference (oracle device_probe refs_d3d_after_get_direct3d).
        self._d3d.AddRef()
        return self._d3d

    @property
    def present_parameters(self) -> D3DPRESENT_PARAMETERS:
        """Beyond D3D9: a copy of the presentation parameters as CreateDevice or Reset completed them."""
        return copy.copy(self._pp)

    # --- textures, texture stages and samplers ---------------------------------------------------
    def _sampler_slot(self, name: str, value: Any) -> int:
        """The SAMPLER_SLOTS index of a sampler (0..15, D3DDMAPSAMPLER, D3DVERTEXTEXTURESAMPLERn)."""
        sampler = dword(name, value)
        slot = _SLOT_OF_SAMPLER.get(sampler)
        if slot is None:
            raise fail(
                f"{name} {sampler} is not a sampler (0..15, D3DDMAPSAMPLER 256, "
                "D3DVERTEXTEXTURESAMPLER0..3 257..260)"
            )
        return slot

    @d3d_method
    def CreateTexture(
        self,
        Width: int,
        Height: int,
        Levels: int,
        Usage: int,
        Format: int,
        Pool: int,
        pSharedHandle: Any = None,
    ) -> IDirect3DTexture9:
        """HRESULT CreateTexture(UINT Width, UINT Height, UINT Levels, DWORD Usage, D3DFORMAT Format,
        D3DPOOL Pool, IDirect3DTexture9 **ppTexture, HANDLE *pSharedHandle)"""
        if pSharedHandle is not None:
            raise fail("pSharedHandle must be NULL (shared resources need a D3D9Ex device)")
        return self._adopt(
            create_texture(
                self,
                self._seam,
                uint("Width", Width),
                uint("Height", Height),
                uint("Levels", Levels),
                dword("Usage", Usage),
                dword("Format", Format),
                dword("Pool", Pool),
            )
        )

    @d3d_method
    def CreateCubeTexture(
        self, EdgeLength: int, Levels: int, Usage: int, Format: int, Pool: int, pSharedHandle: Any = None
    ) -> IDirect3DCubeTexture9:
        """HRESULT CreateCubeTexture(UINT EdgeLength, UINT Levels, DWORD Usage, D3DFORMAT Format,
        D3DPOOL Pool, IDirect3DCubeTexture9 **ppCubeTexture, HANDLE *pSharedHandle)"""
        if pSharedHandle is not None:
            raise fail("pSharedHandle must be NULL (shared resources need a D3D9Ex device)")
        return self._adopt(
            create_cube_texture(
                self,
                self._seam,
                uint("EdgeLength", EdgeLength),
                uint("Levels", Levels),
                dword("Usage", Usage),
                dword("Format", Format),
                dword("Pool", Pool),
            )
        )

    @d3d_method
    def CreateVolumeTexture(
        self,
        Width: int,
        Height: int,
        Depth: int,
        Levels: int,
        Usage: int,
        Format: int,
        Pool: int,
        pSharedHandle: Any = None,
    ) -> IDirect3DVolumeTexture9:
        """HRESULT CreateVolumeTexture(UINT Width, UINT Height, UINT Depth, UINT Levels, DWORD Usage,
        D3DFORMAT Format, D3DPOOL Pool, IDirect3DVolumeTexture9 **ppVolumeTexture, HANDLE *pSharedHandle)"""
        if pSharedHandle is not None:
            raise fail("pSharedHandle must be NULL (shared resources need a D3D9Ex device)")
        return self._adopt(
            create_volume_texture(self, self._seam, Width, Height, Depth, Levels, Usage, Format, Pool)
        )

    @d3d_method
    def SetTexture(self, Stage: int, pTexture: IDirect3DBaseTexture9 | None) -> HRESULT:
        """HRESULT SetTexture(DWORD Stage, IDirect3DBaseTexture9 *pTexture)

        D3D9 keeps its own reference to a bound texture without changing the count Release reports.
        """
        slot = self._sampler_slot("Stage", Stage)
        if pTexture is not None:
            of_type("pTexture", pTexture, IDirect3DBaseTexture9)
            pTexture.check_alive()
            if pTexture.GetDevice() is not self:
                raise fail("pTexture belongs to another device")
        if self._recording is not None:
            return self._record(("texture", SAMPLER_SLOTS[slot]), pTexture)
        textures = self._state.textures
        previous = textures[slot]
        if previous is pTexture:
            return D3D_OK
        textures[slot] = pTexture
        kind_changed = (previous is None) != (pTexture is None) or (
            previous is not None and pTexture is not None and previous.kind != pTexture.kind
        )
        # the draw reads the bound textures afresh; only a change of texture type changes the key (the
        # sampler states, cached per Feeds.SAMPLERS, are not the binding's)
        self._state.changed(Feeds.KEY if kind_changed else Feeds.NOTHING)
        return D3D_OK

    @d3d_method
    def GetTexture(self, Stage: int) -> IDirect3DBaseTexture9 | None:
        """HRESULT GetTexture(DWORD Stage, IDirect3DBaseTexture9 **ppTexture)"""
        texture: IDirect3DBaseTexture9 | None = self._state.textures[self._sampler_slot("Stage", Stage)]
        return texture

    def _stage(self, Stage: Any) -> int:
        stage = dword("Stage", Stage)
        if stage >= MAX_TEXTURE_STAGES:
            raise fail(f"Stage {stage} is beyond the {MAX_TEXTURE_STAGES} texture stages (0..7)")
        return stage

    @d3d_method
    def SetTextureStageState(self, Stage: int, Type: int, Value: int) -> HRESULT:
        """HRESULT SetTextureStageState(DWORD Stage, D3DTEXTURESTAGESTATETYPE Type, DWORD Value)"""
        stage = self._stage(Stage)
        number = dword("Type", Type)
        value = dword("Value", Value)
        info = TEXTURE_STAGE_STATES.get(number)
        if info is None:
            self._warn_once(
                ("SetTextureStageState", number),
                f"SetTextureStageState: Type {number} is not a D3DTEXTURESTAGESTATETYPE; D3D9 ignores it and "
                "returns D3D_OK",
            )
            return D3D_OK
        if self._recording is not None:
            return self._record(("tss", stage, number), value)
        states = self._state.texture_stage_states[stage]
        if states[number] != value:
            states[number] = value
            self._state.changed(info.feeds)
        return D3D_OK

    @d3d_method
    def GetTextureStageState(self, Stage: int, Type: int) -> int:
        """HRESULT GetTextureStageState(DWORD Stage, D3DTEXTURESTAGESTATETYPE Type, DWORD *pValue)"""
        stage = self._stage(Stage)
        number = dword("Type", Type)
        if number not in TEXTURE_STAGE_STATES:
            raise fail(f"Type {number} is not a D3DTEXTURESTAGESTATETYPE")
        return self._state.texture_stage_states[stage][number]

    @d3d_method
    def SetSamplerState(self, Sampler: int, Type: int, Value: int) -> HRESULT:
        """HRESULT SetSamplerState(DWORD Sampler, D3DSAMPLERSTATETYPE Type, DWORD Value)"""
        slot = self._sampler_slot("Sampler", Sampler)
        number = dword("Type", Type)
        value = dword("Value", Value)
        info = SAMPLER_STATES.get(number)
        states = self._state.sampler_states[slot]
        if self._recording is not None:
            return self._record(("samp", SAMPLER_SLOTS[slot], number), value)
        if info is None:
            # D3D9: an undefined Type is accepted and stored: GetSamplerState returns it (oracle validation
            # probe: samp_type_0, samp_type_14, samp_type_256 and their gsamp_type_*_value); it draws nothing.
            self._warn_once(
                ("SetSamplerState", number),
                f"SetSamplerState: Type {number} is not a D3DSAMPLERSTATETYPE; D3D9 stores it and draws "
                "nothing different",
            )
            states[number] = value
            return D3D_OK
        if states[number] != value:
            states[number] = value
            self._state.changed(info.feeds)
        return D3D_OK

    @d3d_method
    def GetSamplerState(self, Sampler: int, Type: int) -> int:
        """HRESULT GetSamplerState(DWORD Sampler, D3DSAMPLERSTATETYPE Type, DWORD *pValue)"""
        slot = self._sampler_slot("Sampler", Sampler)
        return self._state.sampler_states[slot].get(dword("Type", Type), 0)

    def _stage_bindings(
        self, key: ShaderKey
    ) -> tuple[tuple[TextureSource | None, ...], tuple[SamplerState | None, ...]]:
        """The texture and sampler state of each stage of ``key`` (None where the stage samples none)."""
        if not key.stages:
            return (), ()
        stamp = (self._state.versions[Feeds.SAMPLERS], key.stages)
        cached = self._sampler_cache
        if cached is None or cached[0] != stamp:
            samplers = tuple(
                SamplerState.from_states(self._state.sampler_states[stage.stage]) if stage.texcoord else None
                for stage in key.stages
            )
            cached = self._sampler_cache = (stamp, samplers)
        textures = tuple(
            self._state.textures[stage.stage] if stage.texcoord else None for stage in key.stages
        )
        for texture in textures:
            if texture is not None and texture.locked:
                raise fail("a texture bound to a stage the draw samples is locked (UnlockRect it first)")
        return textures, cached[1]

    # --- drawing --------------------------------------------------------------------------------
    def _check_draw(self, PrimitiveType: Any, PrimitiveCount: Any) -> tuple[int, int]:
        """PrimitiveType and PrimitiveCount of a draw inside a scene, as given."""
        self.check_alive()
        if not self._in_scene:
            raise fail("drawing outside BeginScene/EndScene")
        return dword("PrimitiveType", PrimitiveType), dword("PrimitiveCount", PrimitiveCount)

    def _layout(self) -> VertexLayout:
        """The layout of the vertex declaration or FVF set; a draw without either is D3DERR_INVALIDCALL."""
        if self._declaration is not None:
            return self._declaration.layout
        # D3D9: a device that never had an FVF rejects draws of one or more primitives (dp_fvf_0,
        # fresh_device_dpup_without_fvf) and DrawPrimitive even of none (fresh_device_dp_count_0_without_fvf).
        if self._state.fvf == 0:
            raise fail("no FVF or vertex declaration is set (SetFVF, SetVertexDeclaration)")
        return decode_fvf(self._state.fvf)

    def _primitives(self, primitive_type: int, count: int) -> tuple[int, int]:
        """(primitives drawn, vertices they read) of ``count`` primitives of ``primitive_type``."""
        if primitive_type not in D3DPRIMITIVETYPE._value2member_map_:
            # D3D9: a PrimitiveType outside 1..6 draws nothing and returns D3D_OK (oracle scene
            # validation).
            self._warn_once(
                ("PrimitiveType", primitive_type),
                f"PrimitiveType {primitive_type} is not a D3DPRIMITIVETYPE (1..6); "
                "D3D9 draws nothing and returns D3D_OK",
                stacklevel=5,
            )
            return 0, 0
        return count, vertex_indices(primitive_type, count)[0]

    def _prepare(self) -> Prepared:
        """The key, constants and raster state a draw with the FVF's or the declaration's layout would use."""
        return Prepared(*self._prepared())

    def _prepared(
        self, layout: VertexLayout | None = None, deferred: bool = False
    ) -> tuple[ShaderKey, FFConstants | PendingConstants, RasterState, tuple[Any, ...], tuple[Any, ...]]:
        """The key, constants, raster state, textures and samplers of a draw now; each recomputed only when
        its inputs changed. ``layout``: a declared draw's layout (less the elements of streams without a
        buffer); None for the FVF's or the declaration's. ``deferred``: a draw the queue runs later, whose
        transforms and material may be computed there, with other draws' (PendingConstants)."""
        v = self._state.versions
        terms = self.emu.terms
        key_stamp: tuple[Any, ...] = (v[Feeds.KEY], terms, self.emu.per_pixel_lighting)
        if self._declaration is not None:
            layout = layout or self._declaration.layout
            key_stamp = (*key_stamp, layout)
        if self._key_cache is None or self._key_cache[0] != key_stamp:
            layout = layout or decode_fvf(self._state.fvf)
            self._key_cache = (key_stamp, shader_key(self._state, layout, terms, self.emu.per_pixel_lighting))
        key = self._key_cache[1]
        raster_stamp = (v[Feeds.RASTER], key.transformed)
        if self._raster_cache is None or self._raster_cache[0] != raster_stamp:
            raster = RasterState.from_state(self._state)
            if not self._has_depth:
                raster = dataclasses.replace(raster, z_enable=False)
            stencil_buffer = self._has_stencil and self._has_depth
            if raster.stencil is not None and raster.stencil.enabled and not stencil_buffer:
                # D3D9: without a stencil buffer the stencil test passes and nothing is written
                no_test = dataclasses.replace(raster.stencil, enabled=False)
                raster = dataclasses.replace(raster, stencil=no_test)
            if key.transformed and not raster.z_enable:
                # D3D9: pretransformed vertices are not clipped in z when there is no depth test (Windows in
                # Wine's visual.c zenable_test: quads at z -0.5 .. 1.5 draw whole with ZENABLE FALSE, or
                # with no depth buffer).
                raster = dataclasses.replace(raster, z_clip=False)
            self._raster_cache = (raster_stamp, raster)
        textures, samplers = self._stage_bindings(key)
        if deferred and not key.clip_planes and not key.blend_matrices:
            constants: FFConstants | PendingConstants = self._constants.pending(self._state, key)
        else:
            constants = self._constants.prepare(self._state, key)
        return key, constants, self._raster_cache[1], textures, samplers

    def _submit(
        self,
        primitive_type: int,
        count: int,
        vertices: np.ndarray,
        stride: int,
        vertex_count: int,
        indices: np.ndarray | None,
        source: Any = None,
        source_offset: int = 0,
        index_source: Any = None,
        index_start: int = 0,
        layout: VertexLayout | None = None,
        streams: tuple[StreamInput, ...] = (),
    ) -> None:
        declared = layout is not None
        if layout is None:
            layout = decode_fvf(self._state.fvf)
        if count == 0 or layout.position_kind is PositionKind.NONE:
            # D3D9: an FVF without a position draws nothing (oracle scene odd_fvf_draws).
            return
        if self._state.viewport.Width == 0 or self._state.viewport.Height == 0:
            # D3D9: nor does a viewport 0 wide or high (vp_width_0_draw_renders_nothing); the backends never
            # see one (its pixel size would divide by 0).
            return
        if stride < layout.size or stride > MAX_BOUND_STRIDE:
            # Overlapping vertices (stride below the FVF's size, 0 included) and strides wider than a
            # backend binds reach the backend as whole vertices side by side; they read the same bytes.
            vertices, stride = _packed_vertices(vertices, stride, vertex_count, layout.size), layout.size
            source, source_offset = None, 0
        # observers are handed the call now, with its constants
        deferred = self._backend.queue.deferred and not self.emu.observers
        key, constants, raster, textures, samplers = self._prepared(layout if declared else None, deferred)
        if key.has_point_fields and primitive_type != D3DPT_POINTLIST:
            key = self._lines_key(key)
        call = DrawCall(
            key,
            constants,
            raster,
            primitive_type,
            count,
            layout,
            stride,
            vertices,
            vertex_count,
            indices,
            source,
            source_offset,
            source.version if source is not None else 0,
            index_source,
            index_start,
            textures,
            samplers,
            streams,
        )
        self._backend.draw(self._target, call)
        if self._drawn_texture is not None:
            self._drawn_texture.written()
        elif self._render_target is self._back_buffer:
            # observers (the explainer replays into a back buffer of its own) see the back buffer's draws
            self._drawn_since_present = True
            for observer in self.emu.observers:
                observer.on_draw(call)

    def _lines_key(self, key: ShaderKey) -> ShaderKey:
        """``key`` for a draw of lines or triangles (the same object while ``key`` is)."""
        # D3D9: point sizes and sprite coordinates act on point lists only (D3DRS_POINTSPRITEENABLE page)
        if self._lines_key_cache is None or self._lines_key_cache[0] is not key:
            self._lines_key_cache = (key, key.without_points())
        return self._lines_key_cache[1]

    def _stream_vertices(
        self, first_vertex: int, vertex_count: int, stream: int = 0, size: int | None = None
    ) -> tuple[Any, np.ndarray, int, int]:
        """(buffer, its bytes from ``first_vertex``, stride, byte offset) of ``stream``, whose buffer must
        hold ``vertex_count`` vertices of ``size`` bytes (the FVF's) from ``first_vertex``."""
        buffer, offset, stride = self._stream if stream == 0 else self._streams.get(stream, NO_STREAM)
        if buffer is None:
            raise fail(f"no vertex buffer is bound to stream {stream} (SetStreamSource)")
        buffer.check_alive()
        if size is None:
            size = decode_fvf(self._state.fvf).size
        # D3D9: a stride below the FVF's size, 0 included, reads overlapping vertices and draws
        # (dp_stride_12_renders, dp_stride_0_triangles_render_nothing); only the bytes read must exist.
        start = offset + first_vertex * stride
        end = start + max(vertex_count - 1, 0) * stride + size
        if first_vertex < 0 or end > buffer.data.nbytes:
            raise fail(
                f"vertices {first_vertex}..{first_vertex + vertex_count - 1} of stream {stream} lie beyond "
                f"the vertex buffer's {buffer.data.nbytes} bytes",
            )
        return buffer, buffer.data[start:], stride, start

    def _draw_declared(
        self,
        primitive_type: int,
        count: int,
        first_vertex: int,
        vertex_count: int,
        indices: np.ndarray | None = None,
        index_source: Any = None,
        index_start: int = 0,
        up: tuple[np.ndarray, int] | None = None,
    ) -> None:
        """Draws through the vertex declaration: its elements on streams with a buffer (stream 0 ``up``'s
        bytes and stride for the *UP draws), vertices ``first_vertex`` .. of each, once per instance."""
        assert self._declaration is not None
        layout = self._declaration.layout
        unbound = frozenset(
            number
            for number in layout.streams
            if (up is None and self._stream[0] is None if number == 0 else number not in self._streams)
        )
        if unbound:
            # D3D9: elements on a stream without a buffer read as absent (oracle vertex_input_probe
            # draw_stream_3_unbound draws the default white); without stream 0's position nothing is drawn
            # (draw_stream_0_unbound).
            drawn = self._unbound_layouts.get((layout, unbound))
            if drawn is None:
                drawn = self._unbound_layouts[(layout, unbound)] = layout.without_streams(unbound)
            layout = drawn
        if layout.position_kind is PositionKind.NONE:
            return
        frequency = self._frequencies[0]
        # D3D9: stream 0's INDEXEDDATA count is the number of instances; a stream of INSTANCEDATA | d reads
        # vertex instance / d for all vertices of the instance (oracle instanced_draw_centre,
        # instanced_draw_corner: the fixed-function draw reads stream 1's vertex 0 everywhere).
        instances = frequency & ~FREQUENCY_FLAGS if frequency & D3DSTREAMSOURCE_INDEXEDDATA else 1
        for instance in range(instances):
            buffer, offset = None, 0
            if up is not None:
                vertices, stride = up
            elif 0 in layout.streams:
                buffer, vertices, stride, offset = self._stream_vertices(
                    first_vertex, vertex_count, 0, layout.extent(0)
                )
            else:
                vertices, stride = np.zeros(0, np.uint8), 0
            streams = tuple(
                self._stream_input(number, layout.extent(number), first_vertex, vertex_count, instance)
                for number in layout.streams
                if number != 0
            )
            self._submit(
                primitive_type, count, vertices, stride, vertex_count, indices, buffer, offset,
                index_source, index_start, layout, streams,
            )  # fmt: skip

    def _stream_input(
        self, stream: int, size: int, first_vertex: int, count: int, instance: int
    ) -> StreamInput:
        """Stream ``stream``'s vertices of a declared draw, as the backends read them."""
        frequency = self._frequencies[stream]
        if frequency & D3DSTREAMSOURCE_INSTANCEDATA:
            buffer, vertices, stride, offset = self._stream_vertices(
                instance // (frequency & ~FREQUENCY_FLAGS), 1, stream, size
            )
            stride = 0
        else:
            buffer, vertices, stride, offset = self._stream_vertices(first_vertex, count, stream, size)
        if stride < size or stride > MAX_BOUND_STRIDE:
            # as for stream 0 in _submit: overlapping or too widely spaced vertices go side by side
            return StreamInput(stream, _packed_vertices(vertices, stride, count, size), size)
        return StreamInput(stream, vertices, stride, buffer, offset, buffer.version)

    @d3d_method
    def DrawPrimitive(self, PrimitiveType: int, StartVertex: int, PrimitiveCount: int) -> HRESULT:
        """HRESULT DrawPrimitive(D3DPRIMITIVETYPE PrimitiveType, UINT StartVertex, UINT PrimitiveCount)"""
        primitive_type, given = self._check_draw(PrimitiveType, PrimitiveCount)
        start = dword("StartVertex", StartVertex)
        self._layout()
        if given == 0:
            # D3D9: no primitive reads nothing: D3D_OK whatever stream 0 holds (dp_count_0,
            # dp_count_0_start_beyond_vb, dp_count_0_no_stream).
            return D3D_OK
        count, needed = self._primitives(primitive_type, given)
        if self._declaration is not None:
            self._draw_declared(primitive_type, count, start, needed)
            return D3D_OK
        buffer, vertices, stride, offset = self._stream_vertices(start, needed)
        self._submit(primitive_type, count, vertices, stride, needed, None, buffer, offset)
        return D3D_OK

    @d3d_method
    def DrawIndexedPrimitive(
        self,
        PrimitiveType: int,
        BaseVertexIndex: int,
        MinVertexIndex: int,
        NumVertices: int,
        startIndex: int,
        primCount: int,
    ) -> HRESULT:
        """HRESULT DrawIndexedPrimitive(D3DPRIMITIVETYPE PrimitiveType, INT BaseVertexIndex,
        UINT MinVertexIndex, UINT NumVertices, UINT startIndex, UINT primCount)"""
        primitive_type, given = self._check_draw(PrimitiveType, primCount)
        base = int32("BaseVertexIndex", BaseVertexIndex)
        dword("MinVertexIndex", MinVertexIndex)
        dword("NumVertices", NumVertices)
        start_index = dword("startIndex", startIndex)
        # the same draw of the same bindings again (a mesh drawn in a loop): what the checks below found
        repeat = (primitive_type, given, base, start_index, self._indices,
                  self._indices.version if self._indices is not None else 0, self._stream, self._state.fvf)
        found = self._indexed_draws.get(repeat) if self._declaration is None else None
        if found is not None:
            count, vertex_count, indices, buffer, vertices, stride, offset = found
            self._indices.check_alive()  # type: ignore[union-attr]
            buffer.check_alive()
            self._submit(primitive_type, count, vertices, stride, vertex_count, indices, buffer, offset,
                         self._indices, start_index)
            return D3D_OK
        self._layout()
        if self._indices is None:
            # D3D9: even of no primitive (dip_no_indices, dip_count_0_no_indices).
            raise fail("no index buffer is set (SetIndices)")
        self._indices.check_alive()
        if given == 0:
            # D3D9: no primitive reads nothing (dip_count_0, dip_count_0_numvertices_0,
            # dip_count_0_start_beyond_ib, dip_count_0_base_beyond_vb).
            return D3D_OK
        count, needed = self._primitives(primitive_type, given)
        all_indices = self._indices.indices()
        if start_index + needed > all_indices.size:
            raise fail(
                f"startIndex {start_index} + {needed} indices exceed the index buffer's {all_indices.size}",
            )
        indices = all_indices[start_index : start_index + needed]
        if count == 0:
            return D3D_OK
        lowest, highest = self._indices.index_range(start_index, needed)
        # D3D9: MinVertexIndex and NumVertices only describe the range; an index outside it draws the
        # vertex it names (dip_numvertices_0_renders, dip_min_index_2_renders, dip_numvertices_beyond_vb),
        # and BaseVertexIndex may be negative while base + index >= 0 (dip_base_negative_in_range,
        # dip_base_negative_renders_as_base_0). The vertices named must lie in the buffer.
        if base + lowest < 0:
            raise fail(f"BaseVertexIndex {base} + index {lowest} is negative: before the vertex buffer")
        if self._declaration is not None:
            if base >= 0:
                self._draw_declared(
                    primitive_type, count, base, highest + 1, indices, self._indices, start_index
                )
            else:
                rebased = indices.astype(np.int64) - lowest
                self._draw_declared(primitive_type, count, base + lowest, highest - lowest + 1, rebased)
            return D3D_OK
        if base >= 0:
            buffer, vertices, stride, offset = self._stream_vertices(base, highest + 1)
            if len(self._indexed_draws) >= 256:
                self._indexed_draws.clear()
            self._indexed_draws[repeat] = (count, highest + 1, indices, buffer, vertices, stride, offset)
            self._submit(
                primitive_type,
                count,
                vertices,
                stride,
                highest + 1,
                indices,
                buffer,
                offset,
                self._indices,
                start_index,
            )
            return D3D_OK
        # The draw's vertex 0 lies before the buffer: it starts at its lowest vertex, the indices follow.
        buffer, vertices, stride, offset = self._stream_vertices(base + lowest, highest - lowest + 1)
        rebased = indices.astype(np.int64) - lowest
        self._submit(primitive_type, count, vertices, stride, highest - lowest + 1, rebased, buffer, offset)
        return D3D_OK

    def _up_stride(self, value: Any) -> int:
        stride = dword("VertexStreamZeroStride", value)
        # D3D9: "This value may not be 0" (DrawPrimitiveUP and DrawIndexedPrimitiveUP reference pages);
        # checked before anything else (dpup_stride_0, dpup_count_0_stride_0, dipup_count_0_stride_0).
        if stride == 0:
            raise fail("VertexStreamZeroStride 0 is not allowed")
        return stride

    def _up_vertices(
        self, data: Any, stride: int, copied: int, read: int, layout: VertexLayout
    ) -> np.ndarray:
        """pVertexStreamZeroData, of which D3D9 copies ``copied`` vertices and the draw reads ``read``."""
        vertices = memory("pVertexStreamZeroData", data)
        # D3D9 copies the vertices into a buffer of copied * stride bytes first: beyond what a buffer may
        # hold that is D3DERR_OUTOFVIDEOMEMORY (dpup_stride_max_one_point; CreateVertexBuffer's limit).
        if copied * stride > MAX_BUFFER_LENGTH:
            raise fail(
                f"the vertices take {copied} x VertexStreamZeroStride {stride} = {copied * stride} bytes; "
                f"a draw may take at most {MAX_BUFFER_LENGTH}",
                D3DERR_OUTOFVIDEOMEMORY,
            )
        if layout.position_kind is PositionKind.NONE:
            # D3D9: an FVF without a position draws nothing (oracle scene odd_fvf_draws): no vertex is read,
            # however large the FVF's vertex (dpup_fvf_all_bits).
            read = 0
        needed_bytes = (read - 1) * stride + layout.size if read else 0
        if vertices.nbytes < needed_bytes:
            raise fail(
                f"pVertexStreamZeroData holds {vertices.nbytes} bytes; {read} vertices "
                f"of stride {stride} need {needed_bytes}",
            )
        # a copy of what the draw reads: the caller may change its memory before the queue runs the draw
        return vertices[:needed_bytes].copy()

    def _after_up(self) -> None:
        # D3D9: the *UP draws leave stream 0 and the index buffer unset (DrawPrimitiveUP reference page).
        self._bind_stream((None, 0, 0))
        self._bind_indices(None)

    @d3d_method
    def DrawPrimitiveUP(
        self, PrimitiveType: int, PrimitiveCount: int, pVertexStreamZeroData: Any, VertexStreamZeroStride: int
    ) -> HRESULT:
        """HRESULT DrawPrimitiveUP(D3DPRIMITIVETYPE PrimitiveType, UINT PrimitiveCount,
        const void *pVertexStreamZeroData, UINT VertexStreamZeroStride)"""
        primitive_type, given = self._check_draw(PrimitiveType, PrimitiveCount)
        stride = self._up_stride(VertexStreamZeroStride)
        if given == 0:
            # D3D9: no primitive reads no data, needs no FVF and leaves stream 0 and the indices bound
            # (dpup_count_0, dpup_count_0_null_data, fresh_device_dpup_count_0_without_fvf,
            # count_0_up_draws_keep_stream_0).
            return D3D_OK
        layout = self._layout()
        count, needed = self._primitives(primitive_type, given)
        vertices = self._up_vertices(pVertexStreamZeroData, stride, needed, needed, layout)
        if self._declaration is not None:
            self._draw_declared(primitive_type, count, 0, needed, up=(vertices, stride))
        else:
            self._submit(primitive_type, count, vertices, stride, needed, None)
        self._after_up()
        return D3D_OK

    @d3d_method
    def DrawIndexedPrimitiveUP(
        self,
        PrimitiveType: int,
        MinVertexIndex: int,
        NumVertices: int,
        PrimitiveCount: int,
        pIndexData: Any,
        IndexDataFormat: int,
        pVertexStreamZeroData: Any,
        VertexStreamZeroStride: int,
    ) -> HRESULT:
        """HRESULT DrawIndexedPrimitiveUP(D3DPRIMITIVETYPE PrimitiveType, UINT MinVertexIndex,
        UINT NumVertices, UINT PrimitiveCount, const void *pIndexData, D3DFORMAT IndexDataFormat,
        const void *pVertexStreamZeroData, UINT VertexStreamZeroStride)"""
        primitive_type, given = self._check_draw(PrimitiveType, PrimitiveCount)
        min_index = dword("MinVertexIndex", MinVertexIndex)
        num_vertices = dword("NumVertices", NumVertices)
        fmt = dword("IndexDataFormat", IndexDataFormat)
        stride = self._up_stride(VertexStreamZeroStride)
        if given == 0:
            # D3D9: as DrawPrimitiveUP (dipup_count_0, dipup_count_0_numvertices_0,
            # dipup_count_0_format_a8r8g8b8, dipup_count_0_null_data, count_0_up_draws_keep_indices).
            return D3D_OK
        layout = self._layout()
        count, needed = self._primitives(primitive_type, given)
        if fmt not in (D3DFMT_INDEX16, D3DFMT_INDEX32):
            raise fail(f"IndexDataFormat {fmt} is not D3DFMT_INDEX16 (101) or D3DFMT_INDEX32 (102)")
        index_bytes = memory("pIndexData", pIndexData)
        dtype = np.dtype("<u2") if fmt == D3DFMT_INDEX16 else np.dtype("<u4")
        if index_bytes.nbytes < needed * dtype.itemsize:
            raise fail(
                f"pIndexData holds {index_bytes.nbytes // dtype.itemsize} indices; "
                f"{count} primitives need {needed}",
            )
        # a copy: D3D9 copies the indices at the call, and the caller may change them before the draw runs
        indices = index_bytes[: needed * dtype.itemsize].view(dtype).copy()
        # D3D9 copies the vertices MinVertexIndex .. MinVertexIndex + NumVertices - 1; an index outside
        # them is still drawn (dipup_index_beyond_numvertices_in_data), from memory D3D9 did not copy (the
        # oracle draws stale data: dipup_index_beyond_numvertices_renders). d3d9emu draws the vertex the
        # index names, which pVertexStreamZeroData must hold.
        declared = min_index + num_vertices
        vertex_count = max(declared, int(indices.max()) + 1 if indices.size else 0)
        vertices = self._up_vertices(pVertexStreamZeroData, stride, declared, vertex_count, layout)
        if self._declaration is not None:
            self._draw_declared(primitive_type, count, 0, vertex_count, indices, up=(vertices, stride))
        else:
            self._submit(primitive_type, count, vertices, stride, vertex_count, indices)
        self._after_up()
        return D3D_OK

    # --- ProcessVertices ------------------------------------------------------------------------------
    @d3d_method
    def ProcessVertices(
        self,
        SrcStartIndex: int,
        DestIndex: int,
        VertexCount: int,
        pDestBuffer: IDirect3DVertexBuffer9,
        pVertexDecl: IDirect3DVertexDeclaration9 | None,
        Flags: int,
    ) -> HRESULT:
        """HRESULT ProcessVertices(UINT SrcStartIndex, UINT DestIndex, UINT VertexCount,
        IDirect3DVertexBuffer9 *pDestBuffer, IDirect3DVertexDeclaration9 *pVertexDecl, DWORD Flags)

        Runs the fixed-function vertex stage (transforms, lighting, vertex fog) on VertexCount vertices of
        the streams from SrcStartIndex and writes them, in screen space (x, y, z, RHW), with their lit
        colours (the fog factor in the specular alpha) and texture coordinates, from vertex DestIndex of
        pDestBuffer, laid out as pVertexDecl says (NULL: as the buffer's FVF). Components the destination
        lacks are not written; vertices beyond its end are left out.
        """
        first = dword("SrcStartIndex", SrcStartIndex)
        destination_index = dword("DestIndex", DestIndex)
        count = dword("VertexCount", VertexCount)
        flags = dword("Flags", Flags)
        if pDestBuffer is None:
            # D3D9: the oracle crashes (vertex_input_probe pv_null_dest): Windows rejects it.
            raise fail("pDestBuffer is NULL")
        destination = of_type("pDestBuffer", pDestBuffer, IDirect3DVertexBuffer9)
        destination.check_alive()
        if pVertexDecl is not None:
            of_type("pVertexDecl", pVertexDecl, IDirect3DVertexDeclaration9).check_alive()
            out_layout = pVertexDecl.layout
        else:
            out_layout = decode_fvf(destination.fvf)
        if flags & ~D3DPV_DONOTCOPYDATA:
            raise fail(f"Flags 0x{flags:X} holds bits beyond D3DPV_DONOTCOPYDATA")
        layout = self._layout()
        out_stride = out_layout.extent(0)
        # D3D9: no vertex, or a destination of FVF 0 without a declaration, writes nothing and returns
        # D3D_OK (oracle pv_count_0, pv_dest_no_fvf_no_decl); D3DPV_DONOTCOPYDATA writes the same here (the
        # oracle copies the colours and coordinates all the same: pv_donotcopydata_dword_*).
        if count == 0 or out_stride == 0 or layout.position_kind is PositionKind.NONE:
            return D3D_OK
        # D3D9: vertices beyond the source or the destination are D3D_OK (oracle pv_beyond_source,
        # pv_beyond_dest): those beyond the destination are left out, those beyond a source read zeros.
        if self._declaration is None:
            buffer, offset, stride = self._stream
            if buffer is None:
                raise fail("no vertex buffer is bound to stream 0 (SetStreamSource)")
            data, streams = buffer.data[min(buffer.data.nbytes, offset + first * stride) :], {}
        else:
            data, stride = np.zeros(0, np.uint8), 0
            streams = {}
            for number in layout.streams:
                bound, offset, step = self._stream if number == 0 else self._streams.get(number, NO_STREAM)
                if bound is None:
                    continue
                start = min(bound.data.nbytes, offset + first * step)
                if number == 0:
                    data, stride = bound.data[start:], step
                else:
                    streams[number] = (bound.data[start:], step)
        prepared = self._prepare()
        values = processed_vertices(
            prepared.key, prepared.constants, layout, data, stride, count, streams, self._state.viewport
        )
        self._backend.queue.flush(FlushPoint.LOCK)  # recorded draws may read the destination's old vertices
        write_vertices(destination.data, out_layout, out_stride, destination_index, values)
        destination.version += 1
        return D3D_OK

    # --- reference counts and the objects the device made -----------------------------------------
    def _adopt(self, child: Any) -> Any:
        """A created object: it holds a reference to the device until it is released."""
        if isinstance(child, D3DObject):
            self._children.append(weakref.ref(child))
        return child

    def _live_children(self) -> list[Any]:
        alive = [c for ref in self._children if (c := ref()) is not None and not c.is_released]
        if len(alive) < len(self._children):
            self._children = [weakref.ref(c) for c in alive]
        return alive

    @property
    def reference_count(self) -> int:
        """Beyond D3D9: the count AddRef and Release report (the program's references, one per live
        object the device made, one for the back buffer and one for the swap chain while held)."""
        implicit = int(self._back_buffer.reference_count > 0) + int(self._swap_chain.reference_count > 0)
        return self._refs + len(self._live_children()) + implicit

    def AddRef(self) -> int:
        """ULONG AddRef()"""
        self._refs += 1
        return self.reference_count

    # --- state blocks ---------------------------------------------------------------------------
    @property
    def is_recording_state_block(self) -> bool:
        """Beyond D3D9: whether BeginStateBlock was called without EndStateBlock since."""
        return self._recording is not None

    def _record(self, key: Key, value: Any) -> HRESULT:
        # D3D9: between BeginStateBlock and EndStateBlock a Set* call is recorded and changes nothing on the
        # device (Wine's stateblock.c abort_stateblock_events records Windows; oracle device_probe
        # recording_get_zfunc, after_recording_*); a rejected call records nothing
        # (recording_set_light_type_0, recorded_light3_after_apply).
        assert self._recording is not None
        self._recording.record(key, value)
        return D3D_OK

    def _read_state(self, key: Key) -> Any:
        """A state block's ``read``: the device's value of ``key`` (KeyError: a light it does not have)."""
        kind, state = key[0], self._state
        if kind == "rs":
            return state.render_states[key[1]]
        if kind == "tss":
            return state.texture_stage_states[key[1]][key[2]]
        if kind == "samp":
            return state.sampler_states[_SLOT_OF_SAMPLER[key[1]]].get(key[2], 0)
        if kind == "transform":
            return state.transform(key[1]).copy()
        if kind == "light":
            return copy.deepcopy(state.lights[key[1]])
        if kind == "light_enable":
            if key[1] not in state.lights:
                raise KeyError(key)
            return key[1] in state.enabled_lights
        if kind == "material":
            return copy.deepcopy(state.material)
        if kind == "viewport":
            return copy.deepcopy(state.viewport)
        if kind == "fvf":
            return state.fvf
        if kind == "vertex_declaration":
            return self._declaration
        if kind == "stream_frequency":
            return self._frequencies[key[1]] if key[1] < MAX_STREAMS else 1
        if kind == "stream":
            return self._stream if key[1] == 0 else self._streams.get(key[1], NO_STREAM)
        if kind == "indices":
            return self._indices
        if kind == "texture":
            return state.textures[_SLOT_OF_SAMPLER[key[1]]]
        if kind == "clip_plane":
            return self.GetClipPlane(key[1])
        if kind == "scissor":
            return state.scissor_rect
        raise KeyError(key)

    def _write_state(self, key: Key, value: Any) -> None:
        """A state block's ``write``: sets ``key`` through the device's own Set* method."""
        kind = key[0]
        if kind == "rs":
            self.SetRenderState(key[1], value)
        elif kind == "tss":
            self.SetTextureStageState(key[1], key[2], value)
        elif kind == "samp":
            self.SetSamplerState(key[1], key[2], value)
        elif kind == "transform":
            self.SetTransform(key[1], value)
        elif kind == "light":
            self.SetLight(key[1], value)
        elif kind == "light_enable":
            self.LightEnable(key[1], value)
        elif kind == "material":
            self.SetMaterial(value)
        elif kind == "viewport":
            self.SetViewport(value)
        elif kind == "fvf":
            self.SetFVF(value)
        elif kind == "vertex_declaration":
            if value is not None:  # None: the FVF was in effect, and the block's FVF restores it
                self.SetVertexDeclaration(value)
        elif kind == "stream_frequency":
            self.SetStreamSourceFreq(key[1], value)
        elif kind == "stream":
            self.SetStreamSource(key[1], *value)
        elif kind == "indices":
            self.SetIndices(value)
        elif kind == "texture":
            self.SetTexture(key[1], value)
        elif kind == "clip_plane":
            self.SetClipPlane(key[1], value)
        elif kind == "scissor":
            self.SetScissorRect(value)

    def _new_state_block(self) -> IDirect3DStateBlock9:
        return self._adopt(IDirect3DStateBlock9(self, self._read_state, self._write_state, lambda _: None))

    @d3d_method
    def CreateStateBlock(self, Type: int) -> IDirect3DStateBlock9:
        """HRESULT CreateStateBlock(D3DSTATEBLOCKTYPE Type, IDirect3DStateBlock9 **ppSB)

        The block holds D3D9's list of states for ``Type`` with their current values (d3d9emu.stateblock).
        """
        kind = block_type(Type)
        if self._recording is not None:
            # D3D9: oracle device_probe create_state_block_while_recording.
            raise fail("a state block is being recorded (BeginStateBlock)")
        block = self._new_state_block()
        block.capture_keys(keys_of_type(kind, sorted(self._state.lights)))
        return block

    @d3d_method
    def BeginStateBlock(self) -> HRESULT:
        """HRESULT BeginStateBlock()"""
        if self._recording is not None:
            # D3D9: oracle device_probe begin_state_block_twice.
            raise fail("BeginStateBlock was already called (no EndStateBlock since)")
        self._recording = IDirect3DStateBlock9(self, self._read_state, self._write_state, lambda _: None)
        return D3D_OK

    @d3d_method
    def EndStateBlock(self) -> IDirect3DStateBlock9:
        """HRESULT EndStateBlock(IDirect3DStateBlock9 **ppSB)"""
        if self._recording is None:
            # D3D9: oracle device_probe end_state_block_without_begin, end_state_block_twice.
            raise fail("EndStateBlock without BeginStateBlock")
        block, self._recording = self._recording, None
        return self._adopt(block)

    # --- the vertex and pixel shaders a fixed-function program selects --------------------------
    @d3d_method
    def SetVertexShader(self, pShader: Any) -> HRESULT:
        """HRESULT SetVertexShader(IDirect3DVertexShader9 *pShader)

        Only NULL, the fixed-function vertex pipeline: programmable shaders are outside d3d9emu.
        """
        if pShader is not None:
            raise fail(PROGRAMMABLE, D3DERR_NOTAVAILABLE)
        # D3D9: NULL selects the fixed-function pipeline (oracle device_probe set_vertex_shader_null).
        return D3D_OK

    @d3d_method
    def GetVertexShader(self) -> None:
        """HRESULT GetVertexShader(IDirect3DVertexShader9 **ppShader)"""
        return None

    @d3d_method
    def SetPixelShader(self, pShader: Any) -> HRESULT:
        """HRESULT SetPixelShader(IDirect3DPixelShader9 *pShader)

        Only NULL, the fixed-function pixel pipeline: programmable shaders are outside d3d9emu.
        """
        if pShader is not None:
            raise fail(PROGRAMMABLE, D3DERR_NOTAVAILABLE)
        return D3D_OK

    @d3d_method
    def GetPixelShader(self) -> None:
        """HRESULT GetPixelShader(IDirect3DPixelShader9 **ppShader)"""
        return None

    @d3d_method
    def SetNPatchMode(self, nSegments: float) -> HRESULT:
        """HRESULT SetNPatchMode(float nSegments)

        Accepted and ignored: the device tessellates no N-patches (D3DCAPS9.MaxNpatchTessellationLevel 0).
        """
        float32("nSegments", nSegments)
        # D3D9: D3D_OK, and GetNPatchMode still returns 0 (oracle device_probe set_npatch_mode_2,
        # get_npatch_mode_after_set).
        return D3D_OK

    @d3d_method
    def GetNPatchMode(self) -> float:
        """float GetNPatchMode()"""
        return 0.0

    # --- scissor --------------------------------------------------------------------------------
    @d3d_method
    def SetScissorRect(self, pRect: RECT) -> HRESULT:
        """HRESULT SetScissorRect(const RECT *pRect)

        Takes effect while D3DRS_SCISSORTESTENABLE is TRUE. A RECT or 4 integers (left, top, right,
        bottom).
        """
        if pRect is None:
            raise fail("pRect is NULL")
        if isinstance(pRect, RECT):
            values: tuple[Any, ...] = (pRect.left, pRect.top, pRect.right, pRect.bottom)
        elif _four_integers(pRect):
            values = tuple(pRect)
        else:
            raise fail(f"pRect must be a RECT or 4 integers, got {pRect!r:.60}")
        names = ("left", "top", "right", "bottom")
        rect = tuple(int32(f"pRect.{name}", v) for name, v in zip(names, values, strict=True))
        if self._recording is not None:
            return self._record(("scissor",), rect)
        if rect != self._state.scissor_rect:
            self._state.scissor_rect = rect  # type: ignore[assignment]
            self._state.changed(SCISSOR_FEEDS)
        return D3D_OK

    @d3d_method
    def GetScissorRect(self) -> RECT:
        """HRESULT GetScissorRect(RECT *pRect)

        D3D9: the whole back buffer until SetScissorRect (oracle pixelops_probe scissor_default_*).
        """
        return RECT(*self._state.scissor_rect)

    # --- queries --------------------------------------------------------------------------------
    @d3d_method
    def CreateQuery(self, Type: int, ppQuery: Any = True) -> Any:
        """HRESULT CreateQuery(D3DQUERYTYPE Type, IDirect3DQuery9 **ppQuery)

        D3DQUERYTYPE_EVENT and D3DQUERYTYPE_OCCLUSION. ``ppQuery=None`` asks whether the type is
        supported, as C's NULL does: D3D_OK, or D3DERR_NOTAVAILABLE.
        """
        kind = dword("Type", Type)
        if kind not in (D3DQUERYTYPE_EVENT, D3DQUERYTYPE_OCCLUSION):
            # D3D9: unsupported types are D3DERR_NOTAVAILABLE (oracle device_probe create_query_vcache_null,
            # create_query_0_null). The oracle supports TIMESTAMP too; d3d9emu has no GPU clock.
            raise fail(
                f"query Type {kind}: unsupported; d3d9emu supports D3DQUERYTYPE_EVENT (8) and "
                "D3DQUERYTYPE_OCCLUSION (9)",
                D3DERR_NOTAVAILABLE,
            )
        if ppQuery is None:
            return D3D_OK
        return self._adopt(IDirect3DQuery9(self, kind))

    def _count_samples(self, query: IDirect3DQuery9, on: bool) -> int:
        """An occlusion query's BEGIN (on) or END: the backend's sample counter now, counting while any
        query is between the two."""
        if on and query not in self._counting:
            self._counting.append(query)
        elif not on and query in self._counting:
            self._counting.remove(query)
        self._backend.count_samples(self._target, bool(self._counting))
        return self._backend.samples_passed(self._target)

    # --- swap chain, display, creation parameters ----------------------------------------------
    def _swap_chain_index(self, iSwapChain: Any) -> None:
        if dword("iSwapChain", iSwapChain) != 0:
            # D3D9: oracle device_probe get_swap_chain_1, get_front_buffer_data_swap_chain_1.
            raise fail(f"iSwapChain {iSwapChain} does not exist (only 0)")

    @d3d_method
    def CreateAdditionalSwapChain(
        self, pPresentationParameters: D3DPRESENT_PARAMETERS
    ) -> IDirect3DSwapChain9:
        """HRESULT CreateAdditionalSwapChain(D3DPRESENT_PARAMETERS *pPresentationParameters,
        IDirect3DSwapChain9 **pSwapChain)

        A windowed swap chain with one back buffer: BackBufferWidth/Height 0 take the device's back buffer
        size, D3DFMT_UNKNOWN the display's format (X8R8G8B8). GetSwapChain and GetBackBuffer reach the
        implicit swap chain only, as in D3D9; the program keeps the interface this returns.
        """
        pp = copy.deepcopy(of_type("pPresentationParameters", pPresentationParameters, D3DPRESENT_PARAMETERS))
        width = uint("BackBufferWidth", pp.BackBufferWidth) or self._pp.BackBufferWidth
        height = uint("BackBufferHeight", pp.BackBufferHeight) or self._pp.BackBufferHeight
        fmt = dword("BackBufferFormat", pp.BackBufferFormat) or D3DFMT_X8R8G8B8
        if fmt not in BACK_BUFFER_FORMATS:
            raise fail(f"BackBufferFormat {fmt} is not a back-buffer format (X8R8G8B8 22, A8R8G8B8 21)")
        if uint("BackBufferCount", pp.BackBufferCount) > 1:
            raise fail(
                "BackBufferCount: additional swap chains have one back buffer here", D3DERR_NOTAVAILABLE
            )
        pp.BackBufferWidth, pp.BackBufferHeight, pp.BackBufferFormat = width, height, fmt
        pp.BackBufferCount = 1
        lockable = bool(pp.Flags & D3DPRESENTFLAG_LOCKABLE_BACKBUFFER)
        back_buffer = self.CreateRenderTarget(width, height, fmt, 0, 0, lockable)
        return self._adopt(AdditionalSwapChain(self, pp, back_buffer))

    @d3d_method
    def GetSwapChain(self, iSwapChain: int) -> IDirect3DSwapChain9:
        """HRESULT GetSwapChain(UINT iSwapChain, IDirect3DSwapChain9 **pSwapChain)"""
        self._swap_chain_index(iSwapChain)
        self._swap_chain.AddRef()
        return self._swap_chain

    @d3d_method
    def GetNumberOfSwapChains(self) -> int:
        """UINT GetNumberOfSwapChains()"""
        return 1

    @d3d_method
    def GetDisplayMode(self, iSwapChain: int) -> D3DDISPLAYMODE:
        """HRESULT GetDisplayMode(UINT iSwapChain, D3DDISPLAYMODE *pMode)

        There is no desktop: the display is as large as the back buffer, X8R8G8B8, refresh rate 0 (the
        oracle's windowed rate: device_probe display_mode_refresh_rate).
        """
        self._swap_chain_index(iSwapChain)
        return D3DDISPLAYMODE(self._pp.BackBufferWidth, self._pp.BackBufferHeight, 0, D3DFMT_X8R8G8B8)

    @d3d_method
    def GetCreationParameters(self) -> D3DDEVICE_CREATION_PARAMETERS:
        """HRESULT GetCreationParameters(D3DDEVICE_CREATION_PARAMETERS *pParameters)"""
        return copy.copy(self._creation)

    @d3d_method
    def GetRasterStatus(self, iSwapChain: int) -> D3DRASTER_STATUS:
        """HRESULT GetRasterStatus(UINT iSwapChain, D3DRASTER_STATUS *pRasterStatus)

        There is no display: never in vertical blank, scan line 0.
        """
        self._swap_chain_index(iSwapChain)
        return D3DRASTER_STATUS(0, 0)

    @d3d_method
    def GetFrontBufferData(self, iSwapChain: int, pDestSurface: IDirect3DSurface9) -> HRESULT:
        """HRESULT GetFrontBufferData(UINT iSwapChain, IDirect3DSurface9 *pDestSurface)

        The front buffer is the back buffer as the last Present left it (black before the first), alpha
        255; pDestSurface is a D3DPOOL_SYSTEMMEM surface of the display mode's size.
        """
        self._swap_chain_index(iSwapChain)
        dst = of_type("pDestSurface", pDestSurface, IDirect3DSurface9)
        dst.check_alive()
        if dst.pool != D3DPOOL_SYSTEMMEM or dst.memory is None:
            raise fail("pDestSurface must be a D3DPOOL_SYSTEMMEM surface")
        width, height = self._pp.BackBufferWidth, self._pp.BackBufferHeight
        if (dst.width, dst.height) != (width, height):
            # D3D9: the surface must be as large as the display (the GetFrontBufferData page; the oracle
            # rejects a smaller one: device_probe get_front_buffer_data_back_buffer_size).
            raise fail(f"pDestSurface is {dst.width}x{dst.height}; the display is {width}x{height}")
        self._front_wanted = True
        if self._presented and not self._drawn_since_present:
            pixels = self._back_buffer.bgrx_pixels()
        elif self._front is not None:
            pixels = self._front
        else:
            pixels = np.zeros_like(dst.memory)  # nothing presented since the front buffer was first asked for
        dst.memory[:] = pixels
        dst.memory.reshape(height, width, 4)[:, :, 3] = 255
        return D3D_OK

    # --- vertex processing, validation, memory ------------------------------------------------
    @d3d_method
    def SetSoftwareVertexProcessing(self, bSoftware: int) -> HRESULT:
        """HRESULT SetSoftwareVertexProcessing(BOOL bSoftware)

        Stored: software and hardware vertex processing draw the same here.
        """
        # D3D9: accepted on every device type, and GetSoftwareVertexProcessing returns it as TRUE/FALSE
        # (oracle device_probe set_software_vp_true_on_hardware_device, get_software_vp_on_mixed_after_7).
        self._software_vp = c_bool("bSoftware", bSoftware)
        return D3D_OK

    @d3d_method
    def GetSoftwareVertexProcessing(self) -> int:
        """BOOL GetSoftwareVertexProcessing()"""
        # D3D9: FALSE until set, even on a D3DCREATE_SOFTWARE_VERTEXPROCESSING device (oracle device_probe
        # get_software_vp_on_software_device).
        return int(self._software_vp)

    @d3d_method
    def ValidateDevice(self, pNumPasses: Any = None) -> int:
        """HRESULT ValidateDevice(DWORD *pNumPasses)

        Returns the number of passes: 1. Every stage setup the state accepts renders in one pass here.
        """
        # D3D9: D3D_OK and 1 pass for stage setups the fixed-function pipeline accepts, invalid COLOROP,
        # COLORARG and ALPHAOP values and float textures with LINEAR filters included (oracle device_probe
        # validate_*). A NULL pNumPasses crashes the oracle (validate_null_passes); there is no
        # pointer to write through in Python, so it is accepted.
        return 1

    @d3d_method
    def GetAvailableTextureMem(self) -> int:
        """UINT GetAvailableTextureMem()"""
        return AVAILABLE_TEXTURE_MEMORY

    @d3d_method
    def EvictManagedResources(self) -> HRESULT:
        """HRESULT EvictManagedResources()

        Managed resources live in host memory here: nothing to evict.
        """
        return D3D_OK

    # --- gamma, cursor, dialog boxes, clip status -----------------------------------------------
    @d3d_method
    def SetGammaRamp(self, iSwapChain: int, Flags: int, pRamp: D3DGAMMARAMP) -> None:
        """void SetGammaRamp(UINT iSwapChain, DWORD Flags, const D3DGAMMARAMP *pRamp)

        Stored: there is no display for the ramp to change.
        """
        self._swap_chain_index(iSwapChain)
        dword("Flags", Flags)
        ramp = of_type("pRamp", pRamp, D3DGAMMARAMP)
        stored = D3DGAMMARAMP()
        for channel in ("red", "green", "blue"):
            values = np.asarray(getattr(ramp, channel))
            if values.shape != (256,):
                raise fail(f"pRamp.{channel} must hold 256 WORDs, got shape {values.shape}")
            setattr(stored, channel, values.astype(np.uint16))
        self._gamma = stored

    @d3d_method
    def GetGammaRamp(self, iSwapChain: int) -> D3DGAMMARAMP:
        """void GetGammaRamp(UINT iSwapChain, D3DGAMMARAMP *pRamp)"""
        self._swap_chain_index(iSwapChain)
        return copy.deepcopy(self._gamma)

    @d3d_method
    def SetCursorProperties(self, XHotSpot: int, YHotSpot: int, pCursorBitmap: IDirect3DSurface9) -> HRESULT:
        """HRESULT SetCursorProperties(UINT XHotSpot, UINT YHotSpot, IDirect3DSurface9 *pCursorBitmap)

        Checked and stored; there is no cursor to draw.
        """
        dword("XHotSpot", XHotSpot)
        dword("YHotSpot", YHotSpot)
        if pCursorBitmap is None:
            raise fail("pCursorBitmap is NULL")  # D3D9: oracle device_probe set_cursor_properties_null
        bitmap = of_type("pCursorBitmap", pCursorBitmap, IDirect3DSurface9)
        bitmap.check_alive()
        # D3D9: an A8R8G8B8 bitmap whose sides are powers of two (the SetCursorProperties page; oracle
        # device_probe set_cursor_properties_32, _x8r8g8b8, _24).
        if bitmap.format != D3DFMT_A8R8G8B8:
            raise fail(f"pCursorBitmap's format is {bitmap.format}; it must be D3DFMT_A8R8G8B8 (21)")
        for side in (bitmap.width, bitmap.height):
            if side & (side - 1):
                raise fail(
                    f"pCursorBitmap is {bitmap.width}x{bitmap.height}; its sides must be powers of two"
                )
        return D3D_OK

    @d3d_method
    def SetCursorPosition(self, X: int, Y: int, Flags: int) -> None:
        """void SetCursorPosition(int X, int Y, DWORD Flags)"""
        int32("X", X)
        int32("Y", Y)
        dword("Flags", Flags)

    @d3d_method
    def ShowCursor(self, bShow: int) -> int:
        """BOOL ShowCursor(BOOL bShow)

        Returns whether the cursor was shown before (D3D9: oracle device_probe show_cursor_true,
        show_cursor_false).
        """
        previous, self._cursor_shown = self._cursor_shown, c_bool("bShow", bShow)
        return int(previous)

    @d3d_method
    def SetDialogBoxMode(self, bEnableDialogs: int) -> HRESULT:
        """HRESULT SetDialogBoxMode(BOOL bEnableDialogs)

        Accepted: there are no dialog boxes over a windowed device's back buffer (D3D9: D3D_OK on a
        windowed device, oracle device_probe set_dialog_box_mode_true).
        """
        c_bool("bEnableDialogs", bEnableDialogs)
        return D3D_OK

    @d3d_method
    def SetClipStatus(self, pClipStatus: D3DCLIPSTATUS9) -> HRESULT:
        """HRESULT SetClipStatus(const D3DCLIPSTATUS9 *pClipStatus)

        Stored: draws do not update the clip status.
        """
        if pClipStatus is None:
            raise fail("pClipStatus is NULL")  # D3D9: oracle device_probe set_clip_status_null
        status = of_type("pClipStatus", pClipStatus, D3DCLIPSTATUS9)
        self._clip_status = D3DCLIPSTATUS9(
            dword("pClipStatus.ClipUnion", status.ClipUnion),
            dword("pClipStatus.ClipIntersection", status.ClipIntersection),
        )
        return D3D_OK

    @d3d_method
    def GetClipStatus(self) -> D3DCLIPSTATUS9:
        """HRESULT GetClipStatus(D3DCLIPSTATUS9 *pClipStatus)"""
        return copy.copy(self._clip_status)

    # --- Reset ----------------------------------------------------------------------------------
    @d3d_method
    def Reset(self, pPresentationParameters: D3DPRESENT_PARAMETERS) -> HRESULT:
        """HRESULT Reset(D3DPRESENT_PARAMETERS *pPresentationParameters)

        A new back buffer of the given size and every state back to its default, bindings released. It
        fails while a D3DPOOL_DEFAULT resource, or the back buffer or swap chain the program got, is alive;
        a failed Reset leaves the device lost until a Reset succeeds.
        """
        if pPresentationParameters is None:
            # D3D9: Windows rejects a NULL pointer (the oracle crashes: device_probe reset_null).
            raise fail("pPresentationParameters is NULL")
        try:
            self._reset(pPresentationParameters)
        except CallFailure:
            # D3D9: "If this method fails, the device is lost" (Reset page; oracle device_probe
            # test_cooperative_level_after_failed_reset).
            self._lost = True
            raise
        self._lost = False
        return D3D_OK

    def _reset(self, pp_in: D3DPRESENT_PARAMETERS) -> None:
        creation = self._creation
        blocking = [
            child for child in self._live_children() if getattr(child, "pool", None) == D3DPOOL_DEFAULT
        ]
        if blocking:
            # D3D9: oracle device_probe reset_with_default_texture, reset_with_default_vb,
            # reset_with_default_surface; managed and system-memory resources, state blocks and queries
            # may stay (reset_with_managed_vb, reset_with_systemmem_surface, reset_with_state_block,
            # reset_with_event_query).
            names = ", ".join(sorted({c.interface_name for c in blocking}))
            raise fail(f"{len(blocking)} D3DPOOL_DEFAULT resource(s) are alive ({names}); release them first")
        held = [self._back_buffer, self._swap_chain] + ([self._auto_depth] if self._auto_depth else [])
        if any(each.reference_count for each in held):
            # D3D9: the automatic depth stencil too (oracle target_probe reset_holding_auto_depth_stencil)
            raise fail("the program still holds the back buffer, the automatic depth stencil or the swap "
                       "chain; release them first")
        pp = self._d3d.checked_parameters(
            creation.AdapterOrdinal, creation.DeviceType, creation.hFocusWindow, creation.BehaviorFlags, pp_in
        )
        width, height = pp.BackBufferWidth, pp.BackBufferHeight
        self._release_buffers()
        self._make_implicit_surfaces(pp)
        old = self.emu
        self.emu = EmuExtras(
            self, self._state, self._backend, self._target, bool(pp.EnableAutoDepthStencil),
            self._prepare, self._snapshot,
        )  # fmt: skip
        self.emu.terms, self.emu.per_pixel_lighting = old.terms, old.per_pixel_lighting
        self.emu.observers[:] = old.observers
        self._pp = copy.copy(pp)
        self._bind_stream((None, 0, 0))
        for number in list(self._streams):
            self._bind_stream(NO_STREAM, number)
        self._frequencies = [1] * MAX_STREAMS
        self._declaration = None
        self._bind_indices(None)
        # D3D9: every state back to its default (oracle device_probe after_reset_lighting, after_reset_light2,
        # after_reset_fvf, after_reset_viewport_width); the versions only move on, so no cache is stale.
        fresh = DeviceState(width, height)
        fresh.render_states[D3DRS_ZENABLE] = D3DZB_TRUE if self._has_depth else D3DZB_FALSE
        for f in dataclasses.fields(DeviceState):
            if f.name not in ("version", "versions"):
                setattr(self._state, f.name, getattr(fresh, f.name))
        self._state.changed(Feeds(sum(Feeds)))
        self._front, self._presented, self._drawn_since_present = None, False, False
        # D3D9 leaves a new depth-stencil buffer's contents undefined; a known stencil lets clears go faster
        self._backend.clear(self._target, [(0, 0, width, height)], 0xFF000000, 1.0, 0)

    # --- lifetime -------------------------------------------------------------------------------
    def Release(self) -> int:
        """ULONG Release()

        Returns the count D3D9 reports: the program's references plus one per live object the device made
        (Wine's device.c test_refcount records Windows). The device is destroyed when the program's own
        references are gone: D3D9 keeps it for the objects it made, which a program may only reach
        through those objects, and a Python program drops such objects without releasing them.
        """
        with self._call_lock or contextlib.nullcontext():
            if self._released:
                return 0
            self._refs = max(self._refs - 1, 0)
            count = self.reference_count
            if self._refs == 0:
                self._released = True
                self._release_buffers()
                # the buffers still bound are no longer kept alive by the device
                self._stream = (None, 0, 0)
                self._streams.clear()
                self._declaration = None
                self._indices = None
                self._d3d.device_released()
        return count

    def __enter__(self) -> IDirect3DDevice9:
        return self

    def __exit__(self, *exc: object) -> None:
        self.Release()

    def _repr_png_(self) -> bytes:
        return self._back_buffer._repr_png_()


class IDirect3D9(D3DObject):
    """The Direct3D 9 object: adapters, caps and device creation."""

    def __init__(self) -> None:
        super().__init__()
        self._refs = 1
        self._devices = 0

    def AddRef(self) -> int:
        """ULONG AddRef()"""
        self._refs += 1
        return self._refs + self._devices

    def device_released(self) -> None:
        """Beyond D3D9: a device it created was destroyed (each device holds a reference)."""
        self._devices = max(self._devices - 1, 0)

    @d3d_method
    def GetAdapterCount(self) -> int:
        """UINT GetAdapterCount()"""
        return 1

    @d3d_method
    def GetDeviceCaps(self, Adapter: int, DeviceType: int) -> D3DCAPS9:
        """HRESULT GetDeviceCaps(UINT Adapter, D3DDEVTYPE DeviceType, D3DCAPS9 *pCaps)"""
        if dword("Adapter", Adapter) != D3DADAPTER_DEFAULT:
            raise fail(f"Adapter {Adapter} does not exist")
        caps = emulator_caps()
        caps.DeviceType = dword("DeviceType", DeviceType)
        return caps

    def CreateDevice(
        self,
        Adapter: int,
        DeviceType: int,
        hFocusWindow: Any,
        BehaviorFlags: int,
        pPresentationParameters: D3DPRESENT_PARAMETERS,
        backend: str | None = None,
        errors: str = "raise",
    ) -> IDirect3DDevice9:
        """HRESULT CreateDevice(UINT Adapter, D3DDEVTYPE DeviceType, HWND hFocusWindow, DWORD BehaviorFlags,
        D3DPRESENT_PARAMETERS *pPresentationParameters, IDirect3DDevice9 **ppReturnedDeviceInterface)

        Beyond D3D9: ``backend`` ("gl", "egl", "osmesa", "reference"; default D3D9EMU_BACKEND or GL) and
        ``errors`` ("raise", or "return" for a device whose failing calls return HRESULTs, CreateDevice's
        own included). A window, if given, may be a (width, height) pair that sizes a back buffer of width
        or height 0.
        """
        if errors not in ("raise", "return"):
            raise ValueError(f'errors must be "raise" or "return", not {errors!r}')
        try:
            pp = self.checked_parameters(
                Adapter, DeviceType, hFocusWindow, BehaviorFlags, pPresentationParameters
            )
            multithreaded = bool(int(BehaviorFlags) & D3DCREATE_MULTITHREADED)
            creation = D3DDEVICE_CREATION_PARAMETERS(
                int(Adapter), int(DeviceType), hFocusWindow, int(BehaviorFlags) & 0xFFFFFFFF
            )
            device = IDirect3DDevice9(self, pp, create_backend(backend), errors, multithreaded, creation)
            # D3D9: a device holds a reference to its IDirect3D9 (oracle device_probe refs_d3d).
            self._devices += 1
            for watcher in _creation_watchers:
                watcher.append(device)
            return device
        except CallFailure as failure:
            error = name_failure(self, "CreateDevice", failure)
            if errors == "return":
                return as_hresult(error)
            raise error from None
        except D3DError as error:
            if errors == "return":
                return as_hresult(error)
            raise

    def checked_parameters(
        self,
        Adapter: int,
        DeviceType: int,
        hFocusWindow: Any,
        BehaviorFlags: int,
        pPresentationParameters: D3DPRESENT_PARAMETERS,
    ) -> D3DPRESENT_PARAMETERS:
        """Beyond D3D9: the validation of CreateDevice and Reset; writes back the sizes and the format D3D9
        chose."""
        if dword("Adapter", Adapter) != D3DADAPTER_DEFAULT:
            raise fail(f"Adapter {Adapter} does not exist (only 0)")
        if dword("DeviceType", DeviceType) not in (D3DDEVTYPE_HAL, D3DDEVTYPE_REF, D3DDEVTYPE_SW):
            raise fail(f"DeviceType {DeviceType} is not HAL (1), REF (2) or SW (3)")
        flags = dword("BehaviorFlags", BehaviorFlags)
        if (flags & VERTEX_PROCESSING) not in (
            D3DCREATE_SOFTWARE_VERTEXPROCESSING,
            D3DCREATE_HARDWARE_VERTEXPROCESSING,
            D3DCREATE_MIXED_VERTEXPROCESSING,
        ):
            raise fail(
                f"BehaviorFlags 0x{flags:X} must hold exactly one of "
                "D3DCREATE_SOFTWARE/HARDWARE/MIXED_VERTEXPROCESSING"
            )
        pp = of_type("pPresentationParameters", pPresentationParameters, D3DPRESENT_PARAMETERS)
        width, height = _back_buffer_size(pp, hFocusWindow)
        fmt = pp.BackBufferFormat
        if fmt == D3DFMT_UNKNOWN and pp.Windowed:
            fmt = D3DFMT_X8R8G8B8
        if fmt not in BACK_BUFFER_FORMATS:
            raise fail(
                f"BackBufferFormat {fmt} is not supported (D3DFMT_X8R8G8B8 or D3DFMT_A8R8G8B8)",
                D3DERR_NOTAVAILABLE,
            )
        if pp.EnableAutoDepthStencil and pp.AutoDepthStencilFormat not in DEPTH_FORMATS:
            raise fail(f"AutoDepthStencilFormat {pp.AutoDepthStencilFormat} is not a depth format")
        # D3D9 writes back the sizes and the format it chose.
        pp.BackBufferWidth, pp.BackBufferHeight, pp.BackBufferFormat = width, height, fmt
        if pp.BackBufferCount == 0:
            pp.BackBufferCount = 1
        return pp

    def Release(self) -> int:
        """ULONG Release()"""
        # D3D9: the object lives on while a device it made does (oracle device_probe refs_d3d).
        self._refs = max(self._refs - 1, 0)
        if self._refs == 0:
            self._released = True
        return self._refs + self._devices


def _plane(name: str, value: Any) -> tuple[float, float, float, float]:
    """Four floats A, B, C, D (rounded to float32) of a plane argument."""
    if value is None:
        # D3D9: a NULL plane is D3DERR_INVALIDCALL (Wine's device tests)
        raise fail(f"{name} is NULL")
    if isinstance(value, (str, bytes)) or not hasattr(value, "__len__") or len(value) != 4:
        raise fail(f"{name} must be four floats A, B, C, D, got {value!r}")
    a, b, c, d = (float32(f"{name}[{i}]", v) for i, v in enumerate(value))
    return (a, b, c, d)


def _back_buffer_size(pp: D3DPRESENT_PARAMETERS, focus_window: Any) -> tuple[int, int]:
    width, height = pp.BackBufferWidth, pp.BackBufferHeight
    window = focus_window if focus_window is not None else pp.hDeviceWindow
    if (width == 0 or height == 0) and isinstance(window, tuple) and len(window) == 2:
        width, height = width or int(window[0]), height or int(window[1])
    if width <= 0 or height <= 0:
        raise fail(
            f"the back buffer is {width}x{height}; give BackBufferWidth and BackBufferHeight "
            "(there is no window to take a size from)"
        )
    if width > MAX_TARGET_SIZE or height > MAX_TARGET_SIZE:
        # D3D9: Wine creates back buffers beyond the GL limit (scene validation_probe,
        # create_device_16385); nothing could be rendered into one here, so it is refused.
        raise fail(
            f"the back buffer is {width}x{height}; BackBufferWidth and BackBufferHeight "
            f"must not exceed {MAX_TARGET_SIZE} (the GL render-target limit)"
        )
    return width, height


# --- the whole IDirect3DDevice9 interface -------------------------------------------------------------
# The 119 methods of IDirect3DDevice9 in d3d9.h's order (its vtable).
IDIRECT3DDEVICE9_METHODS: tuple[str, ...] = (
    "QueryInterface", "AddRef", "Release", "TestCooperativeLevel", "GetAvailableTextureMem",
    "EvictManagedResources", "GetDirect3D", "GetDeviceCaps", "GetDisplayMode", "GetCreationParameters",
    "SetCursorProperties", "SetCursorPosition", "ShowCursor", "CreateAdditionalSwapChain", "GetSwapChain",
    "GetNumberOfSwapChains", "Reset", "Present", "GetBackBuffer", "GetRasterStatus", "SetDialogBoxMode",
    "SetGammaRamp", "GetGammaRamp", "CreateTexture", "CreateVolumeTexture", "CreateCubeTexture",
    "CreateVertexBuffer", "CreateIndexBuffer", "CreateRenderTarget", "CreateDepthStencilSurface",
    "UpdateSurface", "UpdateTexture", "GetRenderTargetData", "GetFrontBufferData", "StretchRect", "ColorFill",
    "CreateOffscreenPlainSurface", "SetRenderTarget", "GetRenderTarget", "SetDepthStencilSurface",
    "GetDepthStencilSurface", "BeginScene", "EndScene", "Clear", "SetTransform", "GetTransform",
    "MultiplyTransform", "SetViewport", "GetViewport", "SetMaterial", "GetMaterial", "SetLight", "GetLight",
    "LightEnable", "GetLightEnable", "SetClipPlane", "GetClipPlane", "SetRenderState", "GetRenderState",
    "CreateStateBlock", "BeginStateBlock", "EndStateBlock", "SetClipStatus", "GetClipStatus", "GetTexture",
    "SetTexture", "GetTextureStageState", "SetTextureStageState", "GetSamplerState", "SetSamplerState",
    "ValidateDevice", "SetPaletteEntries", "GetPaletteEntries", "SetCurrentTexturePalette",
    "GetCurrentTexturePalette", "SetScissorRect", "GetScissorRect", "SetSoftwareVertexProcessing",
    "GetSoftwareVertexProcessing", "SetNPatchMode", "GetNPatchMode", "DrawPrimitive", "DrawIndexedPrimitive",
    "DrawPrimitiveUP", "DrawIndexedPrimitiveUP", "ProcessVertices", "CreateVertexDeclaration",
    "SetVertexDeclaration", "GetVertexDeclaration", "SetFVF", "GetFVF", "CreateVertexShader",
    "SetVertexShader", "GetVertexShader", "SetVertexShaderConstantF", "GetVertexShaderConstantF",
    "SetVertexShaderConstantI", "GetVertexShaderConstantI", "SetVertexShaderConstantB",
    "GetVertexShaderConstantB", "SetStreamSource", "GetStreamSource", "SetStreamSourceFreq",
    "GetStreamSourceFreq", "SetIndices", "GetIndices", "CreatePixelShader", "SetPixelShader",
    "GetPixelShader", "SetPixelShaderConstantF", "GetPixelShaderConstantF", "SetPixelShaderConstantI",
    "GetPixelShaderConstantI", "SetPixelShaderConstantB", "GetPixelShaderConstantB", "DrawRectPatch",
    "DrawTriPatch", "DeletePatch", "CreateQuery",
)  # fmt: skip

# Outside a fixed-function emulator: programmable shaders and their constants, patches, palettes (what
# reaches them is named in the message). Each raises D3DError(D3DERR_NOTAVAILABLE).
PATCHES = (
    "higher-order patches are outside d3d9emu (the fixed-function pipeline draws triangles, lines, points)"
)
PALETTES = "palettized textures (D3DFMT_P8) are outside d3d9emu: CreateTexture accepts no palette format"
OUT_OF_SCOPE: dict[str, tuple[str, str]] = {
    "CreateVertexShader": (
        "HRESULT CreateVertexShader(const DWORD *pFunction, IDirect3DVertexShader9 **ppShader)",
        PROGRAMMABLE,
    ),
    "SetVertexShaderConstantF": (
        "HRESULT SetVertexShaderConstantF(UINT StartRegister, const float *pConstantData, UINT FCount)",
        PROGRAMMABLE,
    ),
    "SetVertexShaderConstantI": (
        "HRESULT SetVertexShaderConstantI(UINT StartRegister, const int *pConstantData, UINT ICount)",
        PROGRAMMABLE,
    ),
    "SetVertexShaderConstantB": (
        "HRESULT SetVertexShaderConstantB(UINT StartRegister, const BOOL *pConstantData, UINT BCount)",
        PROGRAMMABLE,
    ),
    "GetVertexShaderConstantF": (
        "HRESULT GetVertexShaderConstantF(UINT StartRegister, float *pConstantData, UINT FCount)",
        PROGRAMMABLE,
    ),
    "GetVertexShaderConstantI": (
        "HRESULT GetVertexShaderConstantI(UINT StartRegister, int *pConstantData, UINT ICount)",
        PROGRAMMABLE,
    ),
    "GetVertexShaderConstantB": (
        "HRESULT GetVertexShaderConstantB(UINT StartRegister, BOOL *pConstantData, UINT BCount)",
        PROGRAMMABLE,
    ),
    "SetPixelShaderConstantF": (
        "HRESULT SetPixelShaderConstantF(UINT StartRegister, const float *pConstantData, UINT FCount)",
        PROGRAMMABLE,
    ),
    "SetPixelShaderConstantI": (
        "HRESULT SetPixelShaderConstantI(UINT StartRegister, const int *pConstantData, UINT ICount)",
        PROGRAMMABLE,
    ),
    "SetPixelShaderConstantB": (
        "HRESULT SetPixelShaderConstantB(UINT StartRegister, const BOOL *pConstantData, UINT BCount)",
        PROGRAMMABLE,
    ),
    "GetPixelShaderConstantF": (
        "HRESULT GetPixelShaderConstantF(UINT StartRegister, float *pConstantData, UINT FCount)",
        PROGRAMMABLE,
    ),
    "GetPixelShaderConstantI": (
        "HRESULT GetPixelShaderConstantI(UINT StartRegister, int *pConstantData, UINT ICount)",
        PROGRAMMABLE,
    ),
    "GetPixelShaderConstantB": (
        "HRESULT GetPixelShaderConstantB(UINT StartRegister, BOOL *pConstantData, UINT BCount)",
        PROGRAMMABLE,
    ),
    "CreatePixelShader": (
        "HRESULT CreatePixelShader(const DWORD *pFunction, IDirect3DPixelShader9 **ppShader)",
        PROGRAMMABLE,
    ),
    "DrawRectPatch": (
        "HRESULT DrawRectPatch(UINT Handle, const float *pNumSegs, const D3DRECTPATCH_INFO *pRectPatchInfo)",
        PATCHES,
    ),
    "DrawTriPatch": (
        "HRESULT DrawTriPatch(UINT Handle, const float *pNumSegs, const D3DTRIPATCH_INFO *pTriPatchInfo)",
        PATCHES,
    ),
    "DeletePatch": (
        "HRESULT DeletePatch(UINT Handle)",
        PATCHES,
    ),
    "SetPaletteEntries": (
        "HRESULT SetPaletteEntries(UINT PaletteNumber, const PALETTEENTRY *pEntries)",
        PALETTES,
    ),
    "GetPaletteEntries": (
        "HRESULT GetPaletteEntries(UINT PaletteNumber, PALETTEENTRY *pEntries)",
        PALETTES,
    ),
    "SetCurrentTexturePalette": (
        "HRESULT SetCurrentTexturePalette(UINT PaletteNumber)",
        PALETTES,
    ),
    "GetCurrentTexturePalette": (
        "HRESULT GetCurrentTexturePalette(UINT *PaletteNumber)",
        PALETTES,
    ),
}

# Not emulated yet: they need rendering work that other parts of issue 13 bring. Each raises
# D3DError(D3DERR_NOTAVAILABLE) saying so, until that part defines the method on the class.
NOT_YET: dict[str, tuple[str, str]] = {
}


def _level_size(desc: Any) -> str:
    """A D3DSURFACE_DESC's WxH, a D3DVOLUME_DESC's WxHxD."""
    depth = getattr(desc, "Depth", None)
    return f"{desc.Width}x{desc.Height}" + ("" if depth is None else f"x{depth}")


def _unavailable(name: str, signature: str, message: str, status: str) -> Callable[..., Any]:
    def method(self: IDirect3DDevice9, *args: Any, **kwargs: Any) -> Any:
        raise fail(message, D3DERR_NOTAVAILABLE)

    method.__name__ = method.__qualname__ = name
    method.__doc__ = f"{signature}\n\nNot available: {message}."
    method.d3d9emu_status = status  # type: ignore[attr-defined]
    return d3d_method(method)


def _query_interface(self: IDirect3DDevice9, riid: Any) -> Any:
    raise fail("COM interface queries do not exist in Python: use the object itself", E_NOINTERFACE)


for _name, (_signature, _why) in OUT_OF_SCOPE.items():
    setattr(IDirect3DDevice9, _name, _unavailable(_name, _signature, _why, "out of scope"))
for _name, (_signature, _what) in NOT_YET.items():
    if _name not in IDirect3DDevice9.__dict__:
        setattr(
            IDirect3DDevice9,
            _name,
            _unavailable(_name, _signature, f"{_what}: not emulated yet (issue 13)", "not yet"),
        )
_query_interface.__name__ = _query_interface.__qualname__ = "QueryInterface"
_query_interface.__doc__ = (
    "HRESULT QueryInterface(REFIID riid, void **ppvObj)\n\nE_NOINTERFACE: Python objects need no COM queries."
)
_query_interface.d3d9emu_status = "out of scope"  # type: ignore[attr-defined]
IDirect3DDevice9.QueryInterface = d3d_method(_query_interface)  # type: ignore[attr-defined]


_creation_watchers: list[list[IDirect3DDevice9]] = []


@contextmanager
def devices_created() -> Iterator[list[IDirect3DDevice9]]:
    """Beyond D3D9: ``with devices_created() as devices:`` lists the devices CreateDevice makes inside
    (``d3d9emu shader`` runs a sample this way and prints the GLSL of its last device)."""
    created: list[IDirect3DDevice9] = []
    _creation_watchers.append(created)
    try:
        yield created
    finally:
        _creation_watchers.remove(created)


def Direct3DCreate9(SDKVersion: int) -> IDirect3D9:
    """IDirect3D9* Direct3DCreate9(UINT SDKVersion)"""
    return IDirect3D9()
