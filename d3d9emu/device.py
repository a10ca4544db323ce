"""IDirect3D9 and IDirect3DDevice9: D3D names, validation and HRESULT semantics. No GL here.

Every method validates like real D3D9 (what the oracle showed Wine's d3d9 and Windows reject) and
raises D3DError naming the argument, or, on a device created with ``errors="return"``, returns the
HRESULT. A rejected call changes no state.
"""

from __future__ import annotations

import copy
import dataclasses
import functools
import struct
import warnings
from collections.abc import Callable
from typing import Any, TypeVar

import numpy as np

from .backends import create_backend
from .constants import (
    D3D_OK,
    D3DERR_INVALIDCALL,
    D3DERR_NOTAVAILABLE,
    D3DERR_NOTFOUND,
    D3DERR_OUTOFVIDEOMEMORY,
    E_INVALIDARG,
    HRESULT,
)
from .emu import EmuExtras, Prepared
from .errors import D3DError
from .ffp.constants import ConstantsCache
from .ffp.drawcall import Backend, DrawCall, RasterState, vertex_indices
from .ffp.key import ShaderKey, shader_key
from .fvf import PositionKind, decode_fvf, fvf_is_valid
from .resources import (
    FMT_A8R8G8B8,
    FMT_INDEX16,
    FMT_INDEX32,
    FMT_X8R8G8B8,
    POOL_DEFAULT,
    POOL_SYSTEMMEM,
    IDirect3DIndexBuffer9,
    IDirect3DSurface9,
    IDirect3DVertexBuffer9,
)
from .state import RENDER_STATES, TRANSFORM_GROUPS, DeviceState, default_light
from .structs import (
    D3DCAPS9,
    D3DCOLORVALUE,
    D3DLIGHT9,
    D3DMATERIAL9,
    D3DPRESENT_PARAMETERS,
    D3DRECT,
    D3DVIEWPORT9,
    emulator_caps,
    matrix_from_array,
    to_matrix_array,
)

F = TypeVar("F", bound=Callable[..., Any])

CREATE_SOFTWARE_VP, CREATE_HARDWARE_VP, CREATE_MIXED_VP = 0x20, 0x40, 0x80
CLEAR_TARGET, CLEAR_ZBUFFER, CLEAR_STENCIL = 1, 2, 4
POOL_MANAGED, POOL_SCRATCH = 1, 3
FMT_UNKNOWN = 0
DEPTH_FORMATS = {70, 71, 73, 75, 77, 79, 80, 82, 83}  # D3DFMT_D16_LOCKABLE .. D3DFMT_D24FS8, D16 = 80
ACCEPTED_LIGHT_TYPES = {1, 2, 3, 4, 5}
ATTENUATED_LIGHT_TYPES = {1, 2, 5}
MAX_LIGHT_INDEX = 0xFFFFFFFF


class EmulatorWarning(UserWarning):
    """A state d3d9emu stores but does not render yet."""


def d3d_method(func: F) -> F:
    """Returns the HRESULT of a D3DError on ``errors="return"`` devices; raises it otherwise."""

    @functools.wraps(func)
    def wrapper(self: Any, *args: Any, **kwargs: Any) -> Any:
        try:
            return func(self, *args, **kwargs)
        except D3DError as error:
            if getattr(self, "_errors", "raise") == "return":
                return _as_hresult(error)
            raise

    return wrapper  # type: ignore[return-value]


def _as_hresult(error: D3DError) -> Any:
    return HRESULT(error.hr) if error.hr in HRESULT._value2member_map_ else error.hr


def _f32(value: float) -> float:
    return float(np.float32(value))


_LAYOUTS: dict[type, tuple[type, tuple[str, ...], tuple[str, ...], tuple[tuple[str, Any], ...]]] = {}


def _struct_layout(kind: type) -> tuple[type, tuple[str, ...], tuple[str, ...], tuple[tuple[str, Any], ...]]:
    """(the D3D9 struct type, its float fields, its other plain fields, its nested struct fields)."""
    layout = _LAYOUTS.get(kind)
    if layout is None:
        cls = next(c for c in kind.__mro__ if "_field_names" in vars(c) and not c.__name__.startswith("D3DX"))
        floats = tuple(n for n in cls._field_names if n in cls._float_fields)
        nested = tuple((n, cls._struct_fields[n]) for n in cls._field_names if n in cls._struct_fields)
        plain = tuple(
            n for n in cls._field_names if n not in cls._float_fields and n not in cls._struct_fields
        )
        layout = _LAYOUTS[kind] = (cls, floats, plain, nested)
    return layout


def _copy_rounded(struct: Any) -> Any:
    """A deep copy with every float field rounded to float32, as the C struct would hold it.

    The copy is of the D3D9 struct type itself (a D3DXCOLOR field becomes a D3DCOLORVALUE), like C's.
    """
    cls, floats, plain, nested = _struct_layout(type(struct))
    result = cls.__new__(cls)
    fields = result.__dict__
    if floats:
        values = [getattr(struct, name) for name in floats]
        fields.update(
            zip(
                floats,
                _pack.unpack(_pack.pack(*values))
                if len(values) == 4
                else np.array(values, dtype=np.float32).tolist(),
                strict=True,
            )
        )
    for name in plain:
        fields[name] = getattr(struct, name)
    for name, _ in nested:
        fields[name] = _copy_rounded(getattr(struct, name))
    return result


def _copy_material(material: D3DMATERIAL9) -> D3DMATERIAL9:
    """SetMaterial's copy: _copy_rounded's result, with the 17 floats rounded in one step."""
    colours = (material.Diffuse, material.Ambient, material.Specular, material.Emissive)
    rounded = _material_pack.unpack(
        _material_pack.pack(*[v for c in colours for v in (c.r, c.g, c.b, c.a)], material.Power)
    )
    result = D3DMATERIAL9.__new__(D3DMATERIAL9)
    for index, name in enumerate(("Diffuse", "Ambient", "Specular", "Emissive")):
        colour = D3DCOLORVALUE.__new__(D3DCOLORVALUE)
        colour.__dict__.update(zip("rgba", rounded[4 * index : 4 * index + 4], strict=True))
        result.__dict__[name] = colour
    result.__dict__["Power"] = rounded[16]
    return result


_material_pack = struct.Struct("<17f")
_pack = struct.Struct("<4f")


def _as_dword(method: str, name: str, value: Any) -> int:
    if isinstance(value, float):
        raise D3DError(
            D3DERR_INVALIDCALL,
            f"{method}: {name} must be a DWORD, got the float {value!r}; "
            "pass a float render state as F2DW(value)",
        )
    try:
        return int(value.__index__()) & 0xFFFFFFFF
    except (AttributeError, TypeError):
        raise D3DError(
            D3DERR_INVALIDCALL, f"{method}: {name} must be an integer DWORD, got {type(value).__name__}"
        ) from None


def _as_int(method: str, name: str, value: Any) -> int:
    """A signed INT argument: an integer in -2^31 .. 2^31 - 1."""
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        raise D3DError(D3DERR_INVALIDCALL, f"{method}: {name} must be an INT, got {type(value).__name__}")
    if not -(1 << 31) <= int(value) < 1 << 31:
        raise D3DError(D3DERR_INVALIDCALL, f"{method}: {name} {value} is outside the INT range")
    return int(value)


def _vertex_bytes(method: str, name: str, data: Any) -> np.ndarray:
    if data is None:
        raise D3DError(D3DERR_INVALIDCALL, f"{method}: {name} is NULL")
    if isinstance(data, np.ndarray):
        return np.ascontiguousarray(data).reshape(-1).view(np.uint8)
    try:
        return np.frombuffer(memoryview(data).cast("B"), dtype=np.uint8)
    except TypeError:
        raise D3DError(
            D3DERR_INVALIDCALL,
            f"{method}: {name} must be a buffer-protocol object or a numpy array, got {type(data).__name__}",
        ) from None


# The largest render target the GL backends create (GL_MAX_RENDERBUFFER_SIZE of llvmpipe; GPUs allow as
# much or more).
MAX_TARGET_SIZE = 16384
# Larger buffers are refused before any memory is taken (Wine fails 0xFFFFFFF0 bytes the same way).
MAX_BUFFER_LENGTH = 0x7FFFFFFF


def _check_buffer_length(device: IDirect3DDevice9, method: str, length: int) -> None:
    # D3D9: a Length of 0 gives E_INVALIDARG, a length no memory can hold D3DERR_OUTOFVIDEOMEMORY
    # (scene validation_probe: vb_length_0, ib_length_0, vb_length_huge).
    if length == 0:
        raise device._fail(method, "Length is 0", E_INVALIDARG)
    if length > MAX_BUFFER_LENGTH:
        raise device._fail(
            method, f"Length {length} exceeds {MAX_BUFFER_LENGTH} bytes", D3DERR_OUTOFVIDEOMEMORY
        )


class IDirect3DDevice9:
    """A device rendering the D3D9 fixed-function pipeline through a backend (GL or the reference)."""

    def __init__(
        self, d3d: IDirect3D9, pp: D3DPRESENT_PARAMETERS, backend: Backend, errors: str, behavior_flags: int
    ) -> None:
        self._d3d = d3d
        self._errors = errors
        self._backend = backend
        self._pp = copy.deepcopy(pp)
        self._behavior_flags = behavior_flags
        width, height = pp.BackBufferWidth, pp.BackBufferHeight
        self._state = DeviceState(width, height)
        self._has_depth = bool(pp.EnableAutoDepthStencil)
        # D3D9: D3DRS_ZENABLE defaults to D3DZB_TRUE only with an automatic depth stencil
        # (D3DRENDERSTATETYPE reference page).
        self._state.render_states[7] = 1 if self._has_depth else 0
        self._target = backend.create_target(width, height)
        lockable = bool(pp.Flags & 1)
        self._back_buffer = IDirect3DSurface9(
            self,
            width,
            height,
            pp.BackBufferFormat,
            POOL_DEFAULT,
            usage=1,
            render_target=self._target,
            lockable=lockable,
        )
        self._in_scene = False
        self._released = False
        self._stream: tuple[IDirect3DVertexBuffer9 | None, int, int] = (None, 0, 0)
        self._indices: IDirect3DIndexBuffer9 | None = None
        self._warned: set[object] = set()
        self._key_cache: tuple[tuple[Any, ...], ShaderKey] | None = None
        self._raster_cache: tuple[tuple[Any, ...], RasterState] | None = None
        self._constants = ConstantsCache()
        self.emu = EmuExtras(
            self, self._state, backend, self._target, self._has_depth, self._prepare, self._snapshot
        )
        backend.clear(self._target, [(0, 0, width, height)], 0xFF000000, 1.0)

    # --- helpers --------------------------------------------------------------------------------
    def _fail(self, method: str, message: str, hr: int = D3DERR_INVALIDCALL) -> D3DError:
        return D3DError(hr, f"IDirect3DDevice9::{method}: {message}")

    def _warn_once(self, what: object, message: str, stacklevel: int = 4) -> None:
        if what not in self._warned:
            self._warned.add(what)
            warnings.warn(message, EmulatorWarning, stacklevel=stacklevel)

    def _alive(self, method: str) -> None:
        if self._released:
            raise self._fail(method, "the device was released")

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
            state.version,
            self._stream,
            self._indices,
            self._in_scene,
        )

    def _changed(self, group: str) -> None:
        self._state.version += 1
        self._state.versions[group] += 1

    def _read_target_bgra(self, target: Any, out: np.ndarray) -> None:
        direct = getattr(self._backend, "read_bgra_into", None)
        if direct is not None:
            direct(target, out)
            return
        rgba = self._backend.read_color(target)
        out.reshape(rgba.shape)[:] = rgba[:, :, [2, 1, 0, 3]]

    def _forget_buffer(self, buffer: Any) -> None:
        forget = getattr(self._backend, "forget_buffer", None)
        if forget is not None:
            forget(buffer)

    # --- render states --------------------------------------------------------------------------
    @d3d_method
    def SetRenderState(self, State: int, Value: int) -> HRESULT:
        """HRESULT SetRenderState(D3DRENDERSTATETYPE State, DWORD Value)"""
        self._alive("SetRenderState")
        state = _as_dword("SetRenderState", "State", State)
        value = _as_dword("SetRenderState", "Value", Value)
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
            self._changed("rs")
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
        self._alive("GetRenderState")
        state = _as_dword("GetRenderState", "State", State)
        if state not in RENDER_STATES:
            raise self._fail("GetRenderState", f"State {state} is not a D3DRENDERSTATETYPE")
        return self._state.render_states[state]

    # --- transforms -----------------------------------------------------------------------------
    def _transform_state(self, method: str, State: Any) -> int:
        state = _as_dword(method, "State", State)
        if not (state in (2, 3) or 16 <= state <= 23 or 256 <= state <= 511):
            raise self._fail(
                method,
                f"State {state} is not a D3DTRANSFORMSTATETYPE (VIEW 2, PROJECTION 3, "
                "TEXTURE0..7 16..23, WORLDMATRIX(n) 256..511)",
            )
        return state

    def _matrix(self, method: str, pMatrix: Any) -> np.ndarray:
        if pMatrix is None:
            raise self._fail(method, "pMatrix is NULL")
        try:
            matrix = to_matrix_array(pMatrix)
        except (TypeError, ValueError) as error:
            raise self._fail(method, f"pMatrix: {error}") from None
        return matrix.astype(np.float32).astype(np.float64)

    @d3d_method
    def SetTransform(self, State: int, pMatrix: Any) -> HRESULT:
        """HRESULT SetTransform(D3DTRANSFORMSTATETYPE State, const D3DMATRIX *pMatrix)"""
        self._alive("SetTransform")
        state = self._transform_state("SetTransform", State)
        self._state.transforms[state] = self._matrix("SetTransform", pMatrix)
        self._changed(TRANSFORM_GROUPS.get(state, "other"))
        return D3D_OK

    @d3d_method
    def GetTransform(self, State: int) -> Any:
        """HRESULT GetTransform(D3DTRANSFORMSTATETYPE State, D3DMATRIX *pMatrix)"""
        self._alive("GetTransform")
        return matrix_from_array(self._state.transform(self._transform_state("GetTransform", State)))

    @d3d_method
    def MultiplyTransform(self, State: int, pMatrix: Any) -> HRESULT:
        """HRESULT MultiplyTransform(D3DTRANSFORMSTATETYPE State, const D3DMATRIX *pMatrix)

        The new transform is pMatrix times the current one (row vectors: pMatrix applies first).
        """
        self._alive("MultiplyTransform")
        state = self._transform_state("MultiplyTransform", State)
        product = self._matrix("MultiplyTransform", pMatrix) @ self._state.transform(state)
        self._state.transforms[state] = product.astype(np.float32).astype(np.float64)
        self._changed(TRANSFORM_GROUPS.get(state, "other"))
        return D3D_OK

    # --- material and lights --------------------------------------------------------------------
    @d3d_method
    def SetMaterial(self, pMaterial: D3DMATERIAL9) -> HRESULT:
        """HRESULT SetMaterial(const D3DMATERIAL9 *pMaterial)"""
        self._alive("SetMaterial")
        if not isinstance(pMaterial, D3DMATERIAL9):
            raise self._fail(
                "SetMaterial", f"pMaterial must be a D3DMATERIAL9, got {type(pMaterial).__name__}"
            )
        self._state.material = _copy_material(pMaterial)
        self._changed("material")
        return D3D_OK

    @d3d_method
    def GetMaterial(self) -> D3DMATERIAL9:
        """HRESULT GetMaterial(D3DMATERIAL9 *pMaterial)"""
        self._alive("GetMaterial")
        return copy.deepcopy(self._state.material)

    def _light_index(self, method: str, Index: Any) -> int:
        return _as_dword(method, "Index", Index)

    @d3d_method
    def SetLight(self, Index: int, pLight: D3DLIGHT9) -> HRESULT:
        """HRESULT SetLight(DWORD Index, const D3DLIGHT9 *pLight)"""
        self._alive("SetLight")
        index = self._light_index("SetLight", Index)
        if not isinstance(pLight, D3DLIGHT9):
            raise self._fail("SetLight", f"pLight must be a D3DLIGHT9, got {type(pLight).__name__}")
        # D3D9: Type 0 and types above 5 are rejected, and negative attenuation on types 1, 2 and 5;
        # types 4 and 5 are accepted (and light nothing here); Range, Theta, Phi, Falloff and the
        # direction are not checked (oracle scene validation).
        light_type = _as_dword("SetLight", "pLight.Type", pLight.Type)
        if light_type not in ACCEPTED_LIGHT_TYPES:
            raise self._fail(
                "SetLight",
                f"pLight.Type {light_type} is not D3DLIGHT_POINT (1), "
                "D3DLIGHT_SPOT (2) or D3DLIGHT_DIRECTIONAL (3)",
            )
        if light_type in ATTENUATED_LIGHT_TYPES:
            for name in ("Attenuation0", "Attenuation1", "Attenuation2"):
                value = getattr(pLight, name)
                if value < 0:
                    raise self._fail(
                        "SetLight", f"pLight.{name} is {value}; attenuation must not be negative"
                    )
        self._state.lights[index] = _copy_rounded(pLight)
        self._changed("lights")
        return D3D_OK

    @d3d_method
    def GetLight(self, Index: int) -> D3DLIGHT9:
        """HRESULT GetLight(DWORD Index, D3DLIGHT9 *pLight)"""
        self._alive("GetLight")
        index = self._light_index("GetLight", Index)
        if index not in self._state.lights:
            raise self._fail("GetLight", f"light {index} was never set")
        return copy.deepcopy(self._state.lights[index])

    @d3d_method
    def LightEnable(self, Index: int, Enable: int) -> HRESULT:
        """HRESULT LightEnable(DWORD Index, BOOL Enable)"""
        self._alive("LightEnable")
        index = self._light_index("LightEnable", Index)
        enable = bool(_as_dword("LightEnable", "Enable", Enable))
        if index not in self._state.lights:
            # D3D9: enabling (or disabling) a light never set installs the default light
            # (IDirect3DDevice9::LightEnable reference page; oracle scene default_light).
            self._state.lights[index] = default_light()
        self._state.enable_light(index, enable)
        self._changed("lights")
        return D3D_OK

    @d3d_method
    def GetLightEnable(self, Index: int) -> int:
        """HRESULT GetLightEnable(DWORD Index, BOOL *pEnable)

        Nonzero when enabled: 128, the value Windows and Wine write for TRUE.
        """
        self._alive("GetLightEnable")
        index = self._light_index("GetLightEnable", Index)
        if index not in self._state.lights:
            raise self._fail("GetLightEnable", f"light {index} was never set")
        # D3D9: TRUE comes back as 128 (DXVK d3d9_device.cpp "weird quirk"; Wine's d3d9 tests).
        return 128 if index in self._state.enabled_lights else 0

    # --- viewport, FVF, streams -----------------------------------------------------------------
    @d3d_method
    def SetViewport(self, pViewport: D3DVIEWPORT9) -> HRESULT:
        """HRESULT SetViewport(const D3DVIEWPORT9 *pViewport)"""
        self._alive("SetViewport")
        if not isinstance(pViewport, D3DVIEWPORT9):
            raise self._fail(
                "SetViewport", f"pViewport must be a D3DVIEWPORT9, got {type(pViewport).__name__}"
            )
        vp = pViewport
        width, height = self._state.width, self._state.height
        if (
            vp.X < 0
            or vp.Y < 0
            or vp.Width <= 0
            or vp.Height <= 0
            or vp.X + vp.Width > width
            or vp.Y + vp.Height > height
        ):
            raise self._fail(
                "SetViewport",
                f"the viewport ({vp.X}, {vp.Y}, {vp.Width}x{vp.Height}) does not fit "
                f"the {width}x{height} render target",
            )
        self._state.viewport = _copy_rounded(vp)
        self._changed("viewport")
        return D3D_OK

    @d3d_method
    def GetViewport(self) -> D3DVIEWPORT9:
        """HRESULT GetViewport(D3DVIEWPORT9 *pViewport)"""
        self._alive("GetViewport")
        return copy.deepcopy(self._state.viewport)

    @d3d_method
    def SetFVF(self, FVF: int) -> HRESULT:
        """HRESULT SetFVF(DWORD FVF)"""
        self._alive("SetFVF")
        fvf = _as_dword("SetFVF", "FVF", FVF)
        if not fvf_is_valid(fvf):
            # D3D9: SetFVF does not validate; draws decode what they can (reserved bit 0 is ignored,
            # no position draws nothing) (oracle scenes validation and odd_fvf_draws).
            self._warn_once(
                ("SetFVF", fvf),
                f"SetFVF: FVF 0x{fvf:08X} is not a valid flexible vertex format; D3D9 accepts it",
            )
        if self._state.fvf != fvf:
            self._state.fvf = fvf
            self._changed("fvf")
        return D3D_OK

    @d3d_method
    def GetFVF(self) -> int:
        """HRESULT GetFVF(DWORD *pFVF)"""
        self._alive("GetFVF")
        return self._state.fvf

    @d3d_method
    def CreateVertexBuffer(
        self, Length: int, Usage: int, FVF: int, Pool: int, pSharedHandle: Any = None
    ) -> IDirect3DVertexBuffer9:
        """HRESULT CreateVertexBuffer(UINT Length, DWORD Usage, DWORD FVF, D3DPOOL Pool,
        IDirect3DVertexBuffer9 **ppVertexBuffer, HANDLE *pSharedHandle)"""
        self._alive("CreateVertexBuffer")
        length = _as_dword("CreateVertexBuffer", "Length", Length)
        fvf = _as_dword("CreateVertexBuffer", "FVF", FVF)
        pool = _as_dword("CreateVertexBuffer", "Pool", Pool)
        _check_buffer_length(self, "CreateVertexBuffer", length)
        if pool not in (POOL_DEFAULT, POOL_MANAGED, POOL_SYSTEMMEM):
            raise self._fail(
                "CreateVertexBuffer", f"Pool {pool} is not D3DPOOL_DEFAULT, MANAGED or SYSTEMMEM"
            )
        if fvf and not fvf_is_valid(fvf):
            raise self._fail("CreateVertexBuffer", f"FVF 0x{fvf:08X} is not a valid flexible vertex format")
        if fvf and length < decode_fvf(fvf).size:
            raise self._fail(
                "CreateVertexBuffer",
                f"Length {length} is smaller than one vertex of FVF 0x{fvf:X} ({decode_fvf(fvf).size} bytes)",
            )
        return IDirect3DVertexBuffer9(
            self, length, _as_dword("CreateVertexBuffer", "Usage", Usage), fvf, pool
        )

    @d3d_method
    def CreateIndexBuffer(
        self, Length: int, Usage: int, Format: int, Pool: int, pSharedHandle: Any = None
    ) -> IDirect3DIndexBuffer9:
        """HRESULT CreateIndexBuffer(UINT Length, DWORD Usage, D3DFORMAT Format, D3DPOOL Pool,
        IDirect3DIndexBuffer9 **ppIndexBuffer, HANDLE *pSharedHandle)"""
        self._alive("CreateIndexBuffer")
        length = _as_dword("CreateIndexBuffer", "Length", Length)
        fmt = _as_dword("CreateIndexBuffer", "Format", Format)
        pool = _as_dword("CreateIndexBuffer", "Pool", Pool)
        _check_buffer_length(self, "CreateIndexBuffer", length)
        if fmt not in (FMT_INDEX16, FMT_INDEX32):
            raise self._fail(
                "CreateIndexBuffer", f"Format {fmt} is not D3DFMT_INDEX16 (101) or D3DFMT_INDEX32 (102)"
            )
        if pool not in (POOL_DEFAULT, POOL_MANAGED, POOL_SYSTEMMEM):
            raise self._fail("CreateIndexBuffer", f"Pool {pool} is not D3DPOOL_DEFAULT, MANAGED or SYSTEMMEM")
        return IDirect3DIndexBuffer9(self, length, _as_dword("CreateIndexBuffer", "Usage", Usage), fmt, pool)

    @d3d_method
    def SetStreamSource(
        self, StreamNumber: int, pStreamData: IDirect3DVertexBuffer9 | None, OffsetInBytes: int, Stride: int
    ) -> HRESULT:
        """HRESULT SetStreamSource(UINT StreamNumber, IDirect3DVertexBuffer9 *pStreamData, UINT OffsetInBytes,
        UINT Stride)"""
        self._alive("SetStreamSource")
        stream = _as_dword("SetStreamSource", "StreamNumber", StreamNumber)
        offset = _as_dword("SetStreamSource", "OffsetInBytes", OffsetInBytes)
        stride = _as_dword("SetStreamSource", "Stride", Stride)
        if stream >= 16:
            raise self._fail("SetStreamSource", f"StreamNumber {stream} is not below 16")
        if pStreamData is not None and not isinstance(pStreamData, IDirect3DVertexBuffer9):
            raise self._fail(
                "SetStreamSource",
                f"pStreamData must be an IDirect3DVertexBuffer9, got {type(pStreamData).__name__}",
            )
        if pStreamData is not None:
            pStreamData._alive("SetStreamSource")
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
        self._alive("GetStreamSource")
        return (
            self._stream if _as_dword("GetStreamSource", "StreamNumber", StreamNumber) == 0 else (None, 0, 0)
        )

    @d3d_method
    def SetIndices(self, pIndexData: IDirect3DIndexBuffer9 | None) -> HRESULT:
        """HRESULT SetIndices(IDirect3DIndexBuffer9 *pIndexData)"""
        self._alive("SetIndices")
        if pIndexData is not None and not isinstance(pIndexData, IDirect3DIndexBuffer9):
            raise self._fail(
                "SetIndices", f"pIndexData must be an IDirect3DIndexBuffer9, got {type(pIndexData).__name__}"
            )
        if pIndexData is not None:
            pIndexData._alive("SetIndices")
        self._bind_indices(pIndexData)
        return D3D_OK

    @d3d_method
    def GetIndices(self) -> IDirect3DIndexBuffer9 | None:
        """HRESULT GetIndices(IDirect3DIndexBuffer9 **ppIndexData)"""
        self._alive("GetIndices")
        return self._indices

    # --- scene, clear, present ------------------------------------------------------------------
    @d3d_method
    def BeginScene(self) -> HRESULT:
        """HRESULT BeginScene()"""
        self._alive("BeginScene")
        if self._in_scene:
            raise self._fail("BeginScene", "BeginScene was already called (no EndScene since)")
        self._in_scene = True
        return D3D_OK

    @d3d_method
    def EndScene(self) -> HRESULT:
        """HRESULT EndScene()"""
        self._alive("EndScene")
        if not self._in_scene:
            raise self._fail("EndScene", "EndScene without BeginScene")
        self._in_scene = False
        return D3D_OK

    @d3d_method
    def Clear(self, Count: int, pRects: Any, Flags: int, Color: int, Z: float, Stencil: int) -> HRESULT:
        """HRESULT Clear(DWORD Count, const D3DRECT *pRects, DWORD Flags, D3DCOLOR Color, float Z,
        DWORD Stencil)

        Clears the viewport, or the given rectangles inside it.
        """
        self._alive("Clear")
        count = _as_dword("Clear", "Count", Count)
        flags = _as_dword("Clear", "Flags", Flags)
        color = _as_dword("Clear", "Color", Color)
        if flags & ~(CLEAR_TARGET | CLEAR_ZBUFFER | CLEAR_STENCIL):
            raise self._fail("Clear", f"Flags 0x{flags:X} must combine D3DCLEAR_TARGET, ZBUFFER and STENCIL")
        if not flags:
            # D3D9: Flags 0 clears nothing and returns D3D_OK (oracle validation probe clear_flags_0).
            return D3D_OK
        if flags & (CLEAR_ZBUFFER | CLEAR_STENCIL) and not self._has_depth:
            raise self._fail("Clear", "D3DCLEAR_ZBUFFER or STENCIL without a depth stencil surface")
        if count and pRects is None:
            raise self._fail("Clear", f"Count is {count} but pRects is NULL")
        if isinstance(Z, bool) or not isinstance(Z, (int, float, np.integer, np.floating)):
            raise self._fail("Clear", f"Z must be a float, got {type(Z).__name__}")
        # D3D9: a Z outside [0, 1] is accepted (oracle validation probe clear_z_2); the depth buffer
        # holds [0, 1], so the value is clamped as GL clamps a depth clear value.
        z = float(Z)
        z = 0.0 if z != z else min(max(z, 0.0), 1.0)  # NaN clears to 0, as GL's clamp gives
        vp = self._state.viewport
        box = (vp.X, vp.Y, vp.X + vp.Width, vp.Y + vp.Height)
        rects = [box]
        if count:
            rect_list = list(pRects) if not isinstance(pRects, D3DRECT) else [pRects]
            if len(rect_list) < count:
                raise self._fail("Clear", f"Count is {count} but pRects holds {len(rect_list)} rectangles")
            rects = [
                (max(r.x1, box[0]), max(r.y1, box[1]), min(r.x2, box[2]), min(r.y2, box[3]))
                for r in rect_list[:count]
            ]
        clear_color = color if flags & CLEAR_TARGET else None
        clear_z = z if flags & CLEAR_ZBUFFER else None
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
        self._alive("Present")
        return D3D_OK

    @d3d_method
    def TestCooperativeLevel(self) -> HRESULT:
        """HRESULT TestCooperativeLevel()"""
        self._alive("TestCooperativeLevel")
        return D3D_OK

    # --- surfaces -------------------------------------------------------------------------------
    @d3d_method
    def GetBackBuffer(self, iSwapChain: int, iBackBuffer: int, Type: int) -> IDirect3DSurface9:
        """HRESULT GetBackBuffer(UINT iSwapChain, UINT iBackBuffer, D3DBACKBUFFER_TYPE Type,
        IDirect3DSurface9 **ppBackBuffer)"""
        self._alive("GetBackBuffer")
        if _as_dword("GetBackBuffer", "iSwapChain", iSwapChain) != 0:
            raise self._fail("GetBackBuffer", f"iSwapChain {iSwapChain} does not exist (only 0)")
        if _as_dword("GetBackBuffer", "iBackBuffer", iBackBuffer) != 0:
            raise self._fail("GetBackBuffer", f"iBackBuffer {iBackBuffer} does not exist (only 0)")
        self._back_buffer.AddRef()
        return self._back_buffer

    @d3d_method
    def GetRenderTarget(self, RenderTargetIndex: int) -> IDirect3DSurface9:
        """HRESULT GetRenderTarget(DWORD RenderTargetIndex, IDirect3DSurface9 **ppRenderTarget)"""
        self._alive("GetRenderTarget")
        index = _as_dword("GetRenderTarget", "RenderTargetIndex", RenderTargetIndex)
        if index >= 4:
            raise self._fail("GetRenderTarget", f"RenderTargetIndex {index} is not below 4")
        if index != 0:
            raise self._fail("GetRenderTarget", f"no render target is set at index {index}", D3DERR_NOTFOUND)
        self._back_buffer.AddRef()
        return self._back_buffer

    @d3d_method
    def CreateOffscreenPlainSurface(
        self, Width: int, Height: int, Format: int, Pool: int, pSharedHandle: Any = None
    ) -> IDirect3DSurface9:
        """HRESULT CreateOffscreenPlainSurface(UINT Width, UINT Height, D3DFORMAT Format, D3DPOOL Pool,
        IDirect3DSurface9 **ppSurface, HANDLE *pSharedHandle)"""
        self._alive("CreateOffscreenPlainSurface")
        width = _as_dword("CreateOffscreenPlainSurface", "Width", Width)
        height = _as_dword("CreateOffscreenPlainSurface", "Height", Height)
        fmt = _as_dword("CreateOffscreenPlainSurface", "Format", Format)
        pool = _as_dword("CreateOffscreenPlainSurface", "Pool", Pool)
        if width == 0 or height == 0 or width > 16384 or height > 16384:
            raise self._fail(
                "CreateOffscreenPlainSurface", f"size {width}x{height} must be 1..16384 on each side"
            )
        if fmt not in (FMT_X8R8G8B8, FMT_A8R8G8B8):
            raise self._fail(
                "CreateOffscreenPlainSurface",
                f"Format {fmt} is not D3DFMT_X8R8G8B8 (22) or D3DFMT_A8R8G8B8 (21)",
                D3DERR_NOTAVAILABLE,
            )
        if pool == POOL_MANAGED or pool > POOL_SCRATCH:
            raise self._fail(
                "CreateOffscreenPlainSurface", f"Pool {pool} must be DEFAULT, SYSTEMMEM or SCRATCH"
            )
        return IDirect3DSurface9(self, width, height, fmt, pool)

    @d3d_method
    def GetRenderTargetData(
        self, pRenderTarget: IDirect3DSurface9, pDestSurface: IDirect3DSurface9
    ) -> HRESULT:
        """HRESULT GetRenderTargetData(IDirect3DSurface9 *pRenderTarget, IDirect3DSurface9 *pDestSurface)"""
        self._alive("GetRenderTargetData")
        src, dst = pRenderTarget, pDestSurface
        if not isinstance(src, IDirect3DSurface9) or src.render_target is None:
            raise self._fail("GetRenderTargetData", "pRenderTarget must be a render target surface")
        if not isinstance(dst, IDirect3DSurface9) or dst.pool != POOL_SYSTEMMEM or dst.memory is None:
            raise self._fail("GetRenderTargetData", "pDestSurface must be a D3DPOOL_SYSTEMMEM surface")
        src._alive("GetRenderTargetData")
        dst._alive("GetRenderTargetData")
        if (src.width, src.height) != (dst.width, dst.height):
            raise self._fail(
                "GetRenderTargetData",
                f"pDestSurface is {dst.width}x{dst.height}, the render target {src.width}x{src.height}",
            )
        if dst.format != src.format and {dst.format, src.format} != {FMT_X8R8G8B8, FMT_A8R8G8B8}:
            raise self._fail("GetRenderTargetData", "pDestSurface's format differs from the render target's")
        src._bgrx(out=dst.memory)
        return D3D_OK

    @d3d_method
    def GetDeviceCaps(self) -> D3DCAPS9:
        """HRESULT GetDeviceCaps(D3DCAPS9 *pCaps)"""
        self._alive("GetDeviceCaps")
        return emulator_caps()

    @d3d_method
    def GetDirect3D(self) -> IDirect3D9:
        """HRESULT GetDirect3D(IDirect3D9 **ppD3D9)"""
        self._alive("GetDirect3D")
        return self._d3d

    # --- drawing --------------------------------------------------------------------------------
    def _check_draw(self, method: str, PrimitiveType: Any, PrimitiveCount: Any) -> tuple[int, int, int]:
        self._alive(method)
        if not self._in_scene:
            raise self._fail(method, "drawing outside BeginScene/EndScene")
        primitive_type = _as_dword(method, "PrimitiveType", PrimitiveType)
        count = _as_dword(method, "PrimitiveCount", PrimitiveCount)
        if self._state.fvf == 0:
            raise self._fail(method, "no FVF is set (SetFVF)")
        if primitive_type not in range(1, 7):
            # D3D9: a PrimitiveType outside 1..6 draws nothing and returns D3D_OK (oracle scene
            # validation).
            self._warn_once(
                ("PrimitiveType", primitive_type),
                f"{method}: PrimitiveType {primitive_type} is not a D3DPRIMITIVETYPE (1..6); "
                "D3D9 draws nothing and returns D3D_OK",
                stacklevel=5,
            )
            return primitive_type, 0, 0
        needed, _ = vertex_indices(primitive_type, count)
        return primitive_type, count, needed

    def _prepare(self) -> Prepared:
        """The key, constants and raster state of a draw now; each recomputed only when its inputs changed."""
        v = self._state.versions
        terms = self.emu.terms
        key_stamp = (v["rs"], v["lights"], v["fvf"], v["projection"], terms, self.emu.per_pixel_lighting)
        if self._key_cache is None or self._key_cache[0] != key_stamp:
            layout = decode_fvf(self._state.fvf)
            self._key_cache = (key_stamp, shader_key(self._state, layout, terms, self.emu.per_pixel_lighting))
        key = self._key_cache[1]
        raster_stamp = (v["rs"], v["viewport"])
        if self._raster_cache is None or self._raster_cache[0] != raster_stamp:
            raster = RasterState.from_state(self._state)
            if not self._has_depth:
                raster = dataclasses.replace(raster, z_enable=False)
            self._raster_cache = (raster_stamp, raster)
        return Prepared(key, self._constants.prepare(self._state, key), self._raster_cache[1])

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
        )
        self._backend.draw(self._target, call)
        for observer in self.emu.observers:
            observer.on_draw(call)

    def _stream_vertices(
        self, method: str, first_vertex: int, vertex_count: int
    ) -> tuple[Any, np.ndarray, int, int]:
        buffer, offset, stride = self._stream
        if buffer is None:
            raise self._fail(method, "no vertex buffer is bound to stream 0 (SetStreamSource)")
        buffer._alive(method)
        layout = decode_fvf(self._state.fvf)
        if stride < layout.size:
            raise self._fail(
                method, f"stream 0's stride {stride} is smaller than the FVF's {layout.size} bytes"
            )
        start = offset + first_vertex * stride
        end = start + max(vertex_count - 1, 0) * stride + layout.size
        if first_vertex < 0 or end > buffer.data.nbytes:
            raise self._fail(
                method,
                f"vertices {first_vertex}..{first_vertex + vertex_count - 1} lie beyond the "
                f"vertex buffer's {buffer.data.nbytes} bytes",
            )
        return buffer, buffer.data[start:], stride, start

    @d3d_method
    def DrawPrimitive(self, PrimitiveType: int, StartVertex: int, PrimitiveCount: int) -> HRESULT:
        """HRESULT DrawPrimitive(D3DPRIMITIVETYPE PrimitiveType, UINT StartVertex, UINT PrimitiveCount)"""
        primitive_type, count, needed = self._check_draw("DrawPrimitive", PrimitiveType, PrimitiveCount)
        start = _as_dword("DrawPrimitive", "StartVertex", StartVertex)
        buffer, vertices, stride, offset = self._stream_vertices("DrawPrimitive", start, needed)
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
        method = "DrawIndexedPrimitive"
        primitive_type, count, needed = self._check_draw(method, PrimitiveType, primCount)
        base = _as_int(method, "BaseVertexIndex", BaseVertexIndex)
        min_index = _as_dword(method, "MinVertexIndex", MinVertexIndex)
        num_vertices = _as_dword(method, "NumVertices", NumVertices)
        start_index = _as_dword(method, "startIndex", startIndex)
        if self._indices is None:
            raise self._fail(method, "no index buffer is set (SetIndices)")
        self._indices._alive(method)
        all_indices = self._indices.indices()
        if start_index + needed > all_indices.size:
            raise self._fail(
                method,
                f"startIndex {start_index} + {needed} indices exceed the index buffer's {all_indices.size}",
            )
        indices = all_indices[start_index : start_index + needed]
        if count == 0:
            return D3D_OK
        lowest, highest = self._indices.index_range(start_index, needed)
        # D3D9: Wine draws indices outside MinVertexIndex .. MinVertexIndex + NumVertices - 1 (scene
        # validation_probe, dip_index_beyond_numvertices); software vertex processing only processes
        # that range, so such indices read unprocessed vertices: rejected, as DrawIndexedPrimitiveUP does.
        if lowest < min_index or highest >= min_index + num_vertices:
            raise self._fail(
                method,
                f"indices {lowest}..{highest} lie outside MinVertexIndex {min_index} .. MinVertexIndex + "
                f"NumVertices - 1 = {min_index + num_vertices - 1}",
            )
        if base + lowest < 0:
            raise self._fail(method, f"BaseVertexIndex {base} + index {lowest} is negative")
        buffer, vertices, stride, offset = self._stream_vertices(
            method, base, max(highest + 1, min_index + num_vertices)
        )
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

    def _up_vertices(
        self, method: str, data: Any, stride_value: Any, vertex_count: int
    ) -> tuple[np.ndarray, int]:
        stride = _as_dword(method, "VertexStreamZeroStride", stride_value)
        layout = decode_fvf(self._state.fvf)
        if stride == 0 or stride < layout.size:
            raise self._fail(
                method, f"VertexStreamZeroStride {stride} is smaller than the FVF's {layout.size} bytes"
            )
        vertices = _vertex_bytes(method, "pVertexStreamZeroData", data)
        needed_bytes = max(vertex_count - 1, 0) * stride + layout.size
        if vertices.nbytes < needed_bytes:
            raise self._fail(
                method,
                f"pVertexStreamZeroData holds {vertices.nbytes} bytes; {vertex_count} vertices "
                f"of stride {stride} need {needed_bytes}",
            )
        return vertices, stride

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
        primitive_type, count, needed = self._check_draw("DrawPrimitiveUP", PrimitiveType, PrimitiveCount)
        vertices, stride = self._up_vertices(
            "DrawPrimitiveUP", pVertexStreamZeroData, VertexStreamZeroStride, needed
        )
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
        method = "DrawIndexedPrimitiveUP"
        primitive_type, count, needed = self._check_draw(method, PrimitiveType, PrimitiveCount)
        min_index = _as_dword(method, "MinVertexIndex", MinVertexIndex)
        num_vertices = _as_dword(method, "NumVertices", NumVertices)
        fmt = _as_dword(method, "IndexDataFormat", IndexDataFormat)
        if fmt not in (FMT_INDEX16, FMT_INDEX32):
            raise self._fail(
                method, f"IndexDataFormat {fmt} is not D3DFMT_INDEX16 (101) or D3DFMT_INDEX32 (102)"
            )
        index_bytes = _vertex_bytes(method, "pIndexData", pIndexData)
        dtype = np.dtype("<u2") if fmt == FMT_INDEX16 else np.dtype("<u4")
        if index_bytes.nbytes < needed * dtype.itemsize:
            raise self._fail(
                method,
                f"pIndexData holds {index_bytes.nbytes // dtype.itemsize} indices; "
                f"{count} primitives need {needed}",
            )
        indices = index_bytes[: needed * dtype.itemsize].view(dtype)
        highest = int(indices.max()) if indices.size else 0
        if indices.size and (highest >= min_index + num_vertices or int(indices.min()) < min_index):
            raise self._fail(
                method,
                f"index {highest} lies outside MinVertexIndex {min_index} .. "
                f"MinVertexIndex + NumVertices - 1 = {min_index + num_vertices - 1}",
            )
        vertices, stride = self._up_vertices(
            method, pVertexStreamZeroData, VertexStreamZeroStride, min_index + num_vertices
        )
        self._submit(primitive_type, count, vertices, stride, min_index + num_vertices, indices)
        self._after_up()
        return D3D_OK

    # --- lifetime -------------------------------------------------------------------------------
    def Release(self) -> int:
        """ULONG Release()"""
        if not self._released:
            self._released = True
            release = getattr(self._backend, "release_target", None)
            if release is not None:
                release(self._target)
        return 0

    def __enter__(self) -> IDirect3DDevice9:
        return self

    def __exit__(self, *exc: object) -> None:
        self.Release()

    def _repr_png_(self) -> bytes:
        return self._back_buffer._repr_png_()


class IDirect3D9:
    """The Direct3D 9 object: adapters, caps and device creation."""

    def __init__(self) -> None:
        self._released = False

    @d3d_method
    def GetAdapterCount(self) -> int:
        """UINT GetAdapterCount()"""
        return 1

    @d3d_method
    def GetDeviceCaps(self, Adapter: int, DeviceType: int) -> D3DCAPS9:
        """HRESULT GetDeviceCaps(UINT Adapter, D3DDEVTYPE DeviceType, D3DCAPS9 *pCaps)"""
        if _as_dword("GetDeviceCaps", "Adapter", Adapter) != 0:
            raise D3DError(D3DERR_INVALIDCALL, f"IDirect3D9::GetDeviceCaps: Adapter {Adapter} does not exist")
        caps = emulator_caps()
        caps.DeviceType = _as_dword("GetDeviceCaps", "DeviceType", DeviceType)
        return caps

    @d3d_method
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
        ``errors`` ("raise", or "return" for a device whose failing calls return HRESULTs). A window, if
        given, may be a (width, height) pair that sizes a back buffer of width or height 0.
        """
        if errors not in ("raise", "return"):
            raise ValueError(f'errors must be "raise" or "return", not {errors!r}')
        try:
            return self._create_device(
                Adapter, DeviceType, hFocusWindow, BehaviorFlags, pPresentationParameters, backend, errors
            )
        except D3DError as error:
            # an errors="return" program tests FAILED(hr) on CreateDevice too
            if errors == "return":
                return _as_hresult(error)
            raise

    def _create_device(
        self,
        Adapter: int,
        DeviceType: int,
        hFocusWindow: Any,
        BehaviorFlags: int,
        pPresentationParameters: D3DPRESENT_PARAMETERS,
        backend: str | None,
        errors: str,
    ) -> IDirect3DDevice9:
        method = "IDirect3D9::CreateDevice"
        if _as_dword(method, "Adapter", Adapter) != 0:
            raise D3DError(D3DERR_INVALIDCALL, f"{method}: Adapter {Adapter} does not exist (only 0)")
        if _as_dword(method, "DeviceType", DeviceType) not in (1, 2, 3):
            raise D3DError(
                D3DERR_INVALIDCALL, f"{method}: DeviceType {DeviceType} is not HAL (1), REF (2) or SW (3)"
            )
        flags = _as_dword(method, "BehaviorFlags", BehaviorFlags)
        processing = flags & (CREATE_SOFTWARE_VP | CREATE_HARDWARE_VP | CREATE_MIXED_VP)
        if processing not in (CREATE_SOFTWARE_VP, CREATE_HARDWARE_VP, CREATE_MIXED_VP):
            raise D3DError(
                D3DERR_INVALIDCALL,
                f"{method}: BehaviorFlags 0x{flags:X} must hold exactly one of "
                "D3DCREATE_SOFTWARE/HARDWARE/MIXED_VERTEXPROCESSING",
            )
        pp = pPresentationParameters
        if not isinstance(pp, D3DPRESENT_PARAMETERS):
            raise D3DError(
                D3DERR_INVALIDCALL, f"{method}: pPresentationParameters must be a D3DPRESENT_PARAMETERS"
            )
        width, height = pp.BackBufferWidth, pp.BackBufferHeight
        window = hFocusWindow if hFocusWindow is not None else pp.hDeviceWindow
        if (width == 0 or height == 0) and isinstance(window, tuple) and len(window) == 2:
            width, height = width or int(window[0]), height or int(window[1])
        if width <= 0 or height <= 0:
            raise D3DError(
                D3DERR_INVALIDCALL,
                f"{method}: the back buffer is {width}x{height}; give BackBufferWidth and BackBufferHeight "
                "(there is no window to take a size from)",
            )
        if width > MAX_TARGET_SIZE or height > MAX_TARGET_SIZE:
            # D3D9: Wine creates back buffers beyond the GL limit (scene validation_probe,
            # create_device_16385); nothing could be rendered into one here, so it is refused.
            raise D3DError(
                D3DERR_INVALIDCALL,
                f"{method}: the back buffer is {width}x{height}; BackBufferWidth and BackBufferHeight "
                f"must not exceed {MAX_TARGET_SIZE} (the GL render-target limit)",
            )
        fmt = pp.BackBufferFormat
        if fmt == FMT_UNKNOWN and pp.Windowed:
            fmt = FMT_X8R8G8B8
        if fmt not in (FMT_X8R8G8B8, FMT_A8R8G8B8):
            raise D3DError(
                D3DERR_NOTAVAILABLE,
                f"{method}: BackBufferFormat {fmt} is not supported (D3DFMT_X8R8G8B8 or D3DFMT_A8R8G8B8)",
            )
        if pp.EnableAutoDepthStencil and pp.AutoDepthStencilFormat not in DEPTH_FORMATS:
            raise D3DError(
                D3DERR_INVALIDCALL,
                f"{method}: AutoDepthStencilFormat {pp.AutoDepthStencilFormat} is not a depth format",
            )
        # D3D9 writes back the sizes and the format it chose.
        pp.BackBufferWidth, pp.BackBufferHeight, pp.BackBufferFormat = width, height, fmt
        if pp.BackBufferCount == 0:
            pp.BackBufferCount = 1
        return IDirect3DDevice9(self, pp, create_backend(backend), errors, flags)

    def Release(self) -> int:
        """ULONG Release()"""
        self._released = True
        return 0


def Direct3DCreate9(SDKVersion: int) -> IDirect3D9:
    """IDirect3D9* Direct3DCreate9(UINT SDKVersion)"""
    return IDirect3D9()
