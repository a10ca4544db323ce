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
from collections.abc import Iterator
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
    D3DERR_NOTAVAILABLE,
    D3DERR_NOTFOUND,
    D3DERR_OUTOFVIDEOMEMORY,
    D3DFMT_A8R8G8B8,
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
    D3DFMT_UNKNOWN,
    D3DFMT_X8R8G8B8,
    D3DLIGHT_POINT,
    D3DLIGHT_SPOT,
    D3DPOOL_DEFAULT,
    D3DPOOL_MANAGED,
    D3DPOOL_SCRATCH,
    D3DPOOL_SYSTEMMEM,
    D3DPRESENTFLAG_LOCKABLE_BACKBUFFER,
    D3DPRIMITIVETYPE,
    D3DRS_ZENABLE,
    D3DTS_PROJECTION,
    D3DTS_TEXTURE0,
    D3DTS_TEXTURE7,
    D3DTS_VIEW,
    D3DTS_WORLD,
    D3DTS_WORLDMATRIX,
    D3DUSAGE_RENDERTARGET,
    D3DZB_FALSE,
    D3DZB_TRUE,
    E_INVALIDARG,
    E_OUTOFMEMORY,
    HRESULT,
)
from .d3dx.math import matrix_from_array
from .emu import EmuExtras, Prepared
from .errors import D3DError
from .ffp.constants import ConstantsCache
from .ffp.drawcall import Backend, DrawCall, RasterState, SamplerState, TextureSource, vertex_indices
from .ffp.key import ShaderKey, shader_key
from .fvf import PositionKind, VertexLayout, decode_fvf, fvf_is_valid
from .interface import CallFailure, D3DObject, as_hresult, d3d_method, fail, name_failure
from .resources import (
    IDirect3DIndexBuffer9,
    IDirect3DSurface9,
    IDirect3DVertexBuffer9,
)
from .state import (
    D3D9_LIGHT_TYPES,
    FVF_FEEDS,
    LIGHT_FEEDS,
    MATERIAL_FEEDS,
    MAX_TEXTURE_STAGES,
    RENDER_STATES,
    SAMPLER_SLOTS,
    SAMPLER_STATES,
    TEXTURE_STAGE_STATES,
    TRANSFORM_FEEDS,
    VIEWPORT_FEEDS,
    DeviceState,
    Feeds,
    default_light,
)
from .structs import (
    D3DCAPS9,
    D3DLIGHT9,
    D3DMATERIAL9,
    D3DPRESENT_PARAMETERS,
    D3DRECT,
    D3DVIEWPORT9,
    emulator_caps,
)
from .textures import (
    IDirect3DBaseTexture9,
    IDirect3DCubeTexture9,
    IDirect3DTexture9,
    create_cube_texture,
    create_texture,
)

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
# plain ints: the checks of SetTransform run on every call
VIEW_AND_PROJECTION = (int(D3DTS_VIEW), int(D3DTS_PROJECTION))
TEXTURE_TRANSFORMS = (int(D3DTS_TEXTURE0), int(D3DTS_TEXTURE7))
WORLD_MATRICES = (int(D3DTS_WORLD), int(D3DTS_WORLDMATRIX(255)))
BACK_BUFFER_FORMATS = (D3DFMT_X8R8G8B8, D3DFMT_A8R8G8B8)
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


class _BackendSeam:
    """What the device's resources may ask of its backend (a resources.BackendSeam)."""

    def __init__(self, backend: Backend) -> None:
        self._backend = backend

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

    def create_target(self, owner: Any, width: int, height: int) -> Any:
        """The back buffer's render target; where the backend holds GL objects for it, they are freed
        when ``owner`` (the device) is garbage-collected without Release."""
        target = self._backend.create_target(width, height)
        free_with = getattr(self._backend, "free_with", None)
        if free_with is not None:
            free_with(owner, target)
        return target

    def release_target(self, target: Any) -> None:
        self._backend.release_target(target)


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
    ) -> None:
        # D3D9: D3DCREATE_MULTITHREADED makes the runtime serialise the calls on the device (the
        # D3DCREATE reference page); without it the program promises one thread at a time.
        super().__init__(return_hresults=errors == "return", serialized=multithreaded)
        self._d3d = d3d
        self._backend = backend
        self._seam = _BackendSeam(backend)
        width, height = pp.BackBufferWidth, pp.BackBufferHeight
        self._state = DeviceState(width, height)
        self._has_depth = bool(pp.EnableAutoDepthStencil)
        # D3D9: D3DRS_ZENABLE defaults to D3DZB_TRUE only with an automatic depth stencil
        # (D3DRENDERSTATETYPE reference page).
        self._state.render_states[D3DRS_ZENABLE] = D3DZB_TRUE if self._has_depth else D3DZB_FALSE
        self._target = self._seam.create_target(self, width, height)
        self._back_buffer = IDirect3DSurface9(
            self,
            self._seam,
            width,
            height,
            pp.BackBufferFormat,
            D3DPOOL_DEFAULT,
            usage=D3DUSAGE_RENDERTARGET,
            render_target=self._target,
            lockable=bool(pp.Flags & D3DPRESENTFLAG_LOCKABLE_BACKBUFFER),
        )
        self._in_scene = False
        self._stream: tuple[IDirect3DVertexBuffer9 | None, int, int] = (None, 0, 0)
        self._indices: IDirect3DIndexBuffer9 | None = None
        self._warned: set[object] = set()
        self._key_cache: tuple[tuple[Any, ...], ShaderKey] | None = None
        self._raster_cache: tuple[tuple[int, bool], RasterState] | None = None
        self._sampler_cache: tuple[tuple[Any, ...], tuple[SamplerState | None, ...]] | None = None
        self._constants = ConstantsCache()
        self.emu = EmuExtras(
            self, self._state, backend, self._target, self._has_depth, self._prepare, self._snapshot
        )
        backend.clear(self._target, [(0, 0, width, height)], 0xFF000000, 1.0)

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
            state.fvf,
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
        self._state.transforms[state] = matrix("pMatrix", pMatrix)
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
        self._state.transforms[state] = product
        self._state.changed(TRANSFORM_FEEDS.get(state, Feeds.NOTHING))
        return D3D_OK

    # --- material and lights --------------------------------------------------------------------
    @d3d_method
    def SetMaterial(self, pMaterial: D3DMATERIAL9) -> HRESULT:
        """HRESULT SetMaterial(const D3DMATERIAL9 *pMaterial)"""
        of_type("pMaterial", pMaterial, D3DMATERIAL9)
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
        self._state.lights[index] = light
        self._state.changed(LIGHT_FEEDS)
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
        if index not in self._state.lights:
            # D3D9: enabling (or disabling) a light never set installs the default light
            # (IDirect3DDevice9::LightEnable reference page; oracle scene default_light).
            self._state.lights[index] = default_light()
        self._state.enable_light(index, enable)
        self._state.changed(LIGHT_FEEDS)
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
        vp = pViewport
        self._state.viewport = rounded_copy(vp, "pViewport")
        self._state.changed(VIEWPORT_FEEDS)
        return D3D_OK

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
        if self._state.fvf != fvf:
            self._state.fvf = fvf
            self._state.changed(FVF_FEEDS)
        return D3D_OK

    @d3d_method
    def GetFVF(self) -> int:
        """HRESULT GetFVF(DWORD *pFVF)"""
        return self._state.fvf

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
        return IDirect3DVertexBuffer9(self, self._seam, length, dword("Usage", Usage), fvf, pool)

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
        return IDirect3DIndexBuffer9(self, self._seam, length, dword("Usage", Usage), fmt, pool)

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
        if stream == 0:
            self._bind_stream((pStreamData, offset, stride))
        return D3D_OK

    def _bind_stream(self, binding: tuple[IDirect3DVertexBuffer9 | None, int, int]) -> None:
        # D3D9: the device holds a reference to bound buffers, so a buffer released while bound stays
        # usable until it is unbound (IDirect3DDevice9::SetStreamSource reference page).
        if binding[0] is not None:
            binding[0].AddRef()
        if self._stream[0] is not None:
            self._stream[0].Release()
        self._stream = binding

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
        return self._stream if dword("StreamNumber", StreamNumber) == 0 else (None, 0, 0)

    @d3d_method
    def SetIndices(self, pIndexData: IDirect3DIndexBuffer9 | None) -> HRESULT:
        """HRESULT SetIndices(IDirect3DIndexBuffer9 *pIndexData)"""
        if pIndexData is not None and not isinstance(pIndexData, IDirect3DIndexBuffer9):
            raise fail(f"pIndexData must be an IDirect3DIndexBuffer9, got {type(pIndexData).__name__}")
        if pIndexData is not None:
            pIndexData.check_alive()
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
        if flags & (D3DCLEAR_ZBUFFER | D3DCLEAR_STENCIL) and not self._has_depth:
            raise fail("D3DCLEAR_ZBUFFER or STENCIL without a depth stencil surface")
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
        clear_z = z if flags & D3DCLEAR_ZBUFFER else None
        self._backend.clear(self._target, rects, clear_color, clear_z)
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

        There is no window: the back buffer keeps its contents (read it with GetRenderTargetData).
        """
        return D3D_OK

    @d3d_method
    def TestCooperativeLevel(self) -> HRESULT:
        """HRESULT TestCooperativeLevel()"""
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
            raise fail(f"RenderTargetIndex {index} is not below 4")
        if index != 0:
            raise fail(f"no render target is set at index {index}", D3DERR_NOTFOUND)
        self._back_buffer.AddRef()
        return self._back_buffer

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
            return IDirect3DSurface9(self, self._seam, width, height, fmt, pool)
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
            raise fail("pRenderTarget must be a render target surface")
        if not isinstance(dst, IDirect3DSurface9) or dst.pool != D3DPOOL_SYSTEMMEM or dst.memory is None:
            raise fail("pDestSurface must be a D3DPOOL_SYSTEMMEM surface")
        src.check_alive()
        dst.check_alive()
        if (src.width, src.height) != (dst.width, dst.height):
            raise fail(
                f"pDestSurface is {dst.width}x{dst.height}, the render target {src.width}x{src.height}",
            )
        if dst.format != src.format and {dst.format, src.format} != {D3DFMT_X8R8G8B8, D3DFMT_A8R8G8B8}:
            raise fail("pDestSurface's format differs from the render target's")
        src.bgrx_pixels(out=dst.memory)
        return D3D_OK

    @d3d_method
    def GetDeviceCaps(self) -> D3DCAPS9:
        """HRESULT GetDeviceCaps(D3DCAPS9 *pCaps)"""
        return emulator_caps()

    @d3d_method
    def GetDirect3D(self) -> IDirect3D9:
        """HRESULT GetDirect3D(IDirect3D9 **ppD3D9)"""
        self._alive("GetDirect3D")
        return self._d3d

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
        return create_texture(
            self,
            self._seam,
            uint("Width", Width),
            uint("Height", Height),
            uint("Levels", Levels),
            dword("Usage", Usage),
            dword("Format", Format),
            dword("Pool", Pool),
        )

    @d3d_method
    def CreateCubeTexture(
        self, EdgeLength: int, Levels: int, Usage: int, Format: int, Pool: int, pSharedHandle: Any = None
    ) -> IDirect3DCubeTexture9:
        """HRESULT CreateCubeTexture(UINT EdgeLength, UINT Levels, DWORD Usage, D3DFORMAT Format,
        D3DPOOL Pool, IDirect3DCubeTexture9 **ppCubeTexture, HANDLE *pSharedHandle)"""
        if pSharedHandle is not None:
            raise fail("pSharedHandle must be NULL (shared resources need a D3D9Ex device)")
        return create_cube_texture(
            self,
            self._seam,
            uint("EdgeLength", EdgeLength),
            uint("Levels", Levels),
            dword("Usage", Usage),
            dword("Format", Format),
            dword("Pool", Pool),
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
        textures = self._state.textures
        previous = textures[slot]
        if previous is pTexture:
            return D3D_OK
        textures[slot] = pTexture
        kind_changed = (previous is None) != (pTexture is None) or (
            previous is not None and pTexture is not None and previous.kind != pTexture.kind
        )
        self._state.changed(Feeds.SAMPLERS | (Feeds.KEY if kind_changed else Feeds.NOTHING))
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
        """The layout of the FVF set; a draw without one is D3DERR_INVALIDCALL."""
        # D3D9: a device that never had an FVF rejects draws of one or more primitives (dp_fvf_0,
        # fresh_device_dpup_without_fvf) and DrawPrimitive even of none (fresh_device_dp_count_0_without_fvf).
        if self._state.fvf == 0:
            raise fail("no FVF is set (SetFVF)")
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
        """The key, constants and raster state of a draw now; each recomputed only when its inputs changed."""
        v = self._state.versions
        terms = self.emu.terms
        key_stamp = (v[Feeds.KEY], terms, self.emu.per_pixel_lighting)
        if self._key_cache is None or self._key_cache[0] != key_stamp:
            layout = decode_fvf(self._state.fvf)
            self._key_cache = (key_stamp, shader_key(self._state, layout, terms, self.emu.per_pixel_lighting))
        key = self._key_cache[1]
        raster_stamp = (v[Feeds.RASTER], key.transformed)
        if self._raster_cache is None or self._raster_cache[0] != raster_stamp:
            raster = RasterState.from_state(self._state)
            if not self._has_depth:
                raster = dataclasses.replace(raster, z_enable=False)
            if key.transformed and not raster.z_enable:
                # D3D9: pretransformed vertices are not clipped in z when there is no depth test (Windows in
                # Wine's visual.c zenable_test: quads at z -0.5 .. 1.5 draw whole with ZENABLE FALSE, or
                # with no depth buffer).
                raster = dataclasses.replace(raster, z_clip=False)
            self._raster_cache = (raster_stamp, raster)
        textures, samplers = self._stage_bindings(key)
        return Prepared(
            key, self._constants.prepare(self._state, key), self._raster_cache[1], textures, samplers
        )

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
    ) -> None:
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
        prepared = self._prepare()
        call = DrawCall(
            prepared.key,
            prepared.constants,
            prepared.raster,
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
            prepared.textures,
            prepared.samplers,
        )
        self._backend.draw(self._target, call)
        for observer in self.emu.observers:
            observer.on_draw(call)

    def _stream_vertices(self, first_vertex: int, vertex_count: int) -> tuple[Any, np.ndarray, int, int]:
        """(buffer, its bytes from ``first_vertex``, stride, byte offset) of stream 0, whose buffer must hold
        ``vertex_count`` vertices from ``first_vertex``."""
        buffer, offset, stride = self._stream
        if buffer is None:
            raise fail("no vertex buffer is bound to stream 0 (SetStreamSource)")
        buffer.check_alive()
        layout = decode_fvf(self._state.fvf)
        # D3D9: a stride below the FVF's size, 0 included, reads overlapping vertices and draws
        # (dp_stride_12_renders, dp_stride_0_triangles_render_nothing); only the bytes read must exist.
        start = offset + first_vertex * stride
        end = start + max(vertex_count - 1, 0) * stride + layout.size
        if first_vertex < 0 or end > buffer.data.nbytes:
            raise fail(
                f"vertices {first_vertex}..{first_vertex + vertex_count - 1} lie beyond the "
                f"vertex buffer's {buffer.data.nbytes} bytes",
            )
        return buffer, buffer.data[start:], stride, start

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
        if base >= 0:
            buffer, vertices, stride, offset = self._stream_vertices(base, highest + 1)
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
        return vertices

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
        indices = index_bytes[: needed * dtype.itemsize].view(dtype)
        # D3D9 copies the vertices MinVertexIndex .. MinVertexIndex + NumVertices - 1; an index outside
        # them is still drawn (dipup_index_beyond_numvertices_in_data), from memory D3D9 did not copy (the
        # oracle draws stale data: dipup_index_beyond_numvertices_renders). d3d9emu draws the vertex the
        # index names, which pVertexStreamZeroData must hold.
        declared = min_index + num_vertices
        vertex_count = max(declared, int(indices.max()) + 1 if indices.size else 0)
        vertices = self._up_vertices(pVertexStreamZeroData, stride, declared, vertex_count, layout)
        self._submit(primitive_type, count, vertices, stride, vertex_count, indices)
        self._after_up()
        return D3D_OK

    # --- lifetime -------------------------------------------------------------------------------
    def Release(self) -> int:
        """ULONG Release()"""
        with self._call_lock or contextlib.nullcontext():
            if not self._released:
                self._released = True
                self._seam.release_target(self._target)
                # the buffers still bound are no longer kept alive by the device
                self._stream = (None, 0, 0)
                self._indices = None
        return 0

    def __enter__(self) -> IDirect3DDevice9:
        return self

    def __exit__(self, *exc: object) -> None:
        self.Release()

    def _repr_png_(self) -> bytes:
        return self._back_buffer._repr_png_()


class IDirect3D9(D3DObject):
    """The Direct3D 9 object: adapters, caps and device creation."""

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
            pp = self._checked_parameters(
                Adapter, DeviceType, hFocusWindow, BehaviorFlags, pPresentationParameters
            )
            multithreaded = bool(int(BehaviorFlags) & D3DCREATE_MULTITHREADED)
            device = IDirect3DDevice9(self, pp, create_backend(backend), errors, multithreaded)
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

    def _checked_parameters(
        self,
        Adapter: int,
        DeviceType: int,
        hFocusWindow: Any,
        BehaviorFlags: int,
        pPresentationParameters: D3DPRESENT_PARAMETERS,
    ) -> D3DPRESENT_PARAMETERS:
        """CreateDevice's validation; writes back the sizes and the format D3D9 chose."""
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
        self._released = True
        return 0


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
