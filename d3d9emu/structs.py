"""Direct3D 9 structures as mutable dataclasses.

Every struct uses the C field names and is all-zero when constructed without
arguments, so ``D3DLIGHT9()`` plays the part of ``ZeroMemory(&light, sizeof(light))``.
Float fields store ``float(value)`` exactly as given (no float32 rounding; TypeError for what is
not a real number, ValueError for an integer no double can hold), integer fields store
``operator.index(value)``, and nested struct fields hold a private copy
of whatever is assigned to them, which mirrors C's by-value struct assignment.
Assigning to a name that is not a field raises ``AttributeError`` so typos surface.

``from d3d9emu.structs import *`` brings the d3d9types.h / d3d9caps.h names; the helpers
(``Struct``, ``d3dstruct``, ``to_matrix_array``, ``emulator_caps``, ...) are imported by name.
"""

import copy
import dataclasses
import math
import operator
import sys
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field
from typing import Any, ClassVar, TypeVar

import numpy as np

from .constants import (
    D3DDEVCAPS2_CAN_STRETCHRECT_FROM_TEXTURES,
    D3DDEVCAPS_DRAWPRIMTLVERTEX,
    D3DDEVCAPS_HWRASTERIZATION,
    D3DDEVCAPS_HWTRANSFORMANDLIGHT,
    D3DDEVTYPE_HAL,
    D3DFVFCAPS_PSIZE,
    D3DPBLENDCAPS_BLENDFACTOR,
    D3DPBLENDCAPS_DESTALPHA,
    D3DPBLENDCAPS_DESTCOLOR,
    D3DPBLENDCAPS_INVDESTALPHA,
    D3DPBLENDCAPS_INVDESTCOLOR,
    D3DPBLENDCAPS_INVSRCALPHA,
    D3DPBLENDCAPS_INVSRCCOLOR,
    D3DPBLENDCAPS_ONE,
    D3DPBLENDCAPS_SRCALPHA,
    D3DPBLENDCAPS_SRCALPHASAT,
    D3DPBLENDCAPS_SRCCOLOR,
    D3DPBLENDCAPS_ZERO,
    D3DPCMPCAPS_ALWAYS,
    D3DPCMPCAPS_EQUAL,
    D3DPCMPCAPS_GREATER,
    D3DPCMPCAPS_GREATEREQUAL,
    D3DPCMPCAPS_LESS,
    D3DPCMPCAPS_LESSEQUAL,
    D3DPCMPCAPS_NEVER,
    D3DPCMPCAPS_NOTEQUAL,
    D3DPMISCCAPS_BLENDOP,
    D3DPMISCCAPS_CLIPTLVERTS,
    D3DPMISCCAPS_COLORWRITEENABLE,
    D3DPMISCCAPS_CULLCCW,
    D3DPMISCCAPS_CULLCW,
    D3DPMISCCAPS_CULLNONE,
    D3DPMISCCAPS_MASKZ,
    D3DPMISCCAPS_PERSTAGECONSTANT,
    D3DPMISCCAPS_SEPARATEALPHABLEND,
    D3DPMISCCAPS_TSSARGTEMP,
    D3DPRASTERCAPS_FOGRANGE,
    D3DPRASTERCAPS_FOGTABLE,
    D3DPRASTERCAPS_FOGVERTEX,
    D3DPRASTERCAPS_WFOG,
    D3DPRASTERCAPS_ZFOG,
    D3DPRASTERCAPS_ZTEST,
    D3DPSHADECAPS_COLORGOURAUDRGB,
    D3DPSHADECAPS_FOGGOURAUD,
    D3DPSHADECAPS_SPECULARGOURAUDRGB,
    D3DPTADDRESSCAPS_BORDER,
    D3DPTADDRESSCAPS_CLAMP,
    D3DPTADDRESSCAPS_INDEPENDENTUV,
    D3DPTADDRESSCAPS_MIRROR,
    D3DPTADDRESSCAPS_MIRRORONCE,
    D3DPTADDRESSCAPS_WRAP,
    D3DPTEXTURECAPS_ALPHA,
    D3DPTEXTURECAPS_CUBEMAP,
    D3DPTEXTURECAPS_MIPCUBEMAP,
    D3DPTEXTURECAPS_MIPMAP,
    D3DPTEXTURECAPS_MIPVOLUMEMAP,
    D3DPTEXTURECAPS_PERSPECTIVE,
    D3DPTEXTURECAPS_PROJECTED,
    D3DPTEXTURECAPS_VOLUMEMAP,
    D3DPTFILTERCAPS_MAGFANISOTROPIC,
    D3DPTFILTERCAPS_MAGFLINEAR,
    D3DPTFILTERCAPS_MAGFPOINT,
    D3DPTFILTERCAPS_MINFANISOTROPIC,
    D3DPTFILTERCAPS_MINFLINEAR,
    D3DPTFILTERCAPS_MINFPOINT,
    D3DPTFILTERCAPS_MIPFLINEAR,
    D3DPTFILTERCAPS_MIPFPOINT,
    D3DTEXOPCAPS_PREMODULATE,
    D3DVTXPCAPS_DIRECTIONALLIGHTS,
    D3DVTXPCAPS_LOCALVIEWER,
    D3DVTXPCAPS_MATERIALSOURCE7,
    D3DVTXPCAPS_POSITIONALLIGHTS,
    D3DVTXPCAPS_TEXGEN,
    D3DVTXPCAPS_TEXGEN_SPHEREMAP,
    D3DVTXPCAPS_TWEENING,
)

if sys.version_info >= (3, 11):
    from typing import dataclass_transform
else:  # Python 3.10 lacks it; it only tells type checkers that d3dstruct makes dataclasses

    def dataclass_transform(**_: Any) -> Any:
        return lambda decorated: decorated


__all__ = [
    "D3DCAPS9",
    "D3DCOLORVALUE",
    "D3DINDEXBUFFER_DESC",
    "D3DLIGHT9",
    "D3DLOCKED_RECT",
    "D3DMATERIAL9",
    "D3DMATRIX",
    "D3DPRESENT_PARAMETERS",
    "D3DPSHADERCAPS2_0",
    "D3DRECT",
    "D3DSURFACE_DESC",
    "D3DVECTOR",
    "D3DVERTEXBUFFER_DESC",
    "D3DVIEWPORT9",
    "D3DVSHADERCAPS2_0",
    "RECT",
]

_T = TypeVar("_T")


def _too_big(value: Any) -> str:
    return f"an integer of {int(value).bit_length()} bits" if isinstance(value, int) else repr(value)


def _as_float(owner: str, name: str, value: Any) -> float:
    """A float field's value: a real number as a double (TypeError for what is not one, ValueError for an
    integer beyond a double's range). ``owner`` and ``name`` (may be empty) name it in the error."""
    if not isinstance(value, (str, bytes, complex, np.complexfloating)):
        try:
            return float(value)
        except OverflowError:
            label = f"{owner}.{name}" if name else owner
            raise ValueError(f"{label}: {_too_big(value)} is beyond the range of a double") from None
        except (TypeError, ValueError):
            pass
    label = f"{owner}.{name}" if name else owner
    raise TypeError(f"{label} expects a number, got {type(value).__name__}")


def _as_int(owner: str, name: str, value: Any) -> int:
    try:
        return operator.index(value)
    except TypeError:
        pass
    if isinstance(value, (float, np.floating)) and math.isfinite(value) and float(value).is_integer():
        return int(value)
    raise TypeError(f"{owner}.{name} expects an integer, got {value!r}")


class Struct:
    """Shared behaviour of the struct dataclasses (see the module docstring).

    ``d3dstruct`` fills the field tables below; code that copies or converts structs reads them.
    """

    field_names: ClassVar[tuple[str, ...]] = ()
    float_fields: ClassVar[frozenset[str]] = frozenset()
    int_fields: ClassVar[frozenset[str]] = frozenset()
    struct_fields: ClassVar[dict[str, type]] = {}

    def __setattr__(self, name: str, value: Any) -> None:
        cls = type(self)
        if name in cls.float_fields:
            value = _as_float(cls.__name__, name, value)
        elif name in cls.int_fields:
            value = _as_int(cls.__name__, name, value)
        elif name in cls.struct_fields:
            value = _as_struct(cls.__name__, name, cls.struct_fields[name], value)
        elif name not in cls.field_names and not isinstance(getattr(cls, name, None), property):
            raise AttributeError(f"{cls.__name__} has no field {name!r}")
        object.__setattr__(self, name, value)

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Struct):
            return NotImplemented
        if not (isinstance(other, type(self)) or isinstance(self, type(other))):
            return NotImplemented
        return all(getattr(self, n) == getattr(other, n) for n in self.field_names)

    __hash__ = None  # type: ignore[assignment]

    def __copy__(self: _T) -> _T:
        new = type(self).__new__(type(self))
        for key, value in self.__dict__.items():
            object.__setattr__(new, key, copy.copy(value) if isinstance(value, Struct) else value)
        return new


def _as_struct(owner: str, name: str, ftype: type[Struct], value: Any) -> Any:
    if isinstance(value, ftype):
        return copy.copy(value)
    if isinstance(value, Sequence) and not isinstance(value, (str, bytes)):
        if len(value) == len(ftype.field_names):
            return ftype(*value)
    raise TypeError(f"{owner}.{name} expects a {ftype.__name__}, got {value!r}")


def _inherits(cls: type, method: str) -> bool:
    return getattr(cls, method) is not getattr(object, method)


@dataclass_transform()
def d3dstruct(cls: type[_T]) -> type[_T]:
    """Turn a ``Struct`` subclass into a dataclass with typed, checked fields.

    An ``__init__`` or ``__repr__`` the class inherits from a base (D3DX's types have their own) is kept.
    """
    dc = dataclass(eq=False, init=not _inherits(cls, "__init__"), repr=not _inherits(cls, "__repr__"))(cls)
    floats, ints, structs, names = set(), set(), {}, []
    for f in dataclasses.fields(dc):  # type: ignore[arg-type]
        names.append(f.name)
        if f.type in (float, "float"):
            floats.add(f.name)
        elif f.type in (int, "int"):
            ints.add(f.name)
        elif isinstance(f.type, type) and issubclass(f.type, Struct):
            structs[f.name] = f.type
    dc.float_fields = frozenset(floats)  # type: ignore[attr-defined]
    dc.int_fields = frozenset(ints)  # type: ignore[attr-defined]
    dc.struct_fields = structs  # type: ignore[attr-defined]
    dc.field_names = tuple(names)  # type: ignore[attr-defined]
    return dc


def _nested(cls: type[_T]) -> Any:
    return field(default_factory=cls)


@d3dstruct
class D3DCOLORVALUE(Struct):
    r: float = 0.0
    g: float = 0.0
    b: float = 0.0
    a: float = 0.0


@d3dstruct
class D3DVECTOR(Struct):
    x: float = 0.0
    y: float = 0.0
    z: float = 0.0


@d3dstruct
class D3DRECT(Struct):
    x1: int = 0
    y1: int = 0
    x2: int = 0
    y2: int = 0


@d3dstruct
class RECT(Struct):
    left: int = 0
    top: int = 0
    right: int = 0
    bottom: int = 0


MATRIX_FIELDS: tuple[str, ...] = tuple(f"_{i}{j}" for i in range(1, 5) for j in range(1, 5))
_get_matrix_fields = operator.attrgetter(*MATRIX_FIELDS)


class _MatrixRow:
    __slots__ = ("_mat", "_names")

    def __init__(self, mat: "D3DMATRIX", row: int) -> None:
        self._mat = mat
        self._names = MATRIX_FIELDS[4 * row : 4 * row + 4]

    def __len__(self) -> int:
        return 4

    def __getitem__(self, j: int) -> float:
        return getattr(self._mat, self._names[operator.index(j)])

    def __setitem__(self, j: int, value: float) -> None:
        setattr(self._mat, self._names[operator.index(j)], value)

    def __iter__(self) -> Iterator[float]:
        return iter([getattr(self._mat, n) for n in self._names])

    def __repr__(self) -> str:
        return repr(list(self))


class _MatrixRows:
    __slots__ = ("_mat",)

    def __init__(self, mat: "D3DMATRIX") -> None:
        self._mat = mat

    def __len__(self) -> int:
        return 4

    def __getitem__(self, i: int) -> _MatrixRow:
        i = operator.index(i)
        if i < 0:
            i += 4
        if not 0 <= i < 4:
            raise IndexError("matrix row index out of range")
        return _MatrixRow(self._mat, i)

    def __iter__(self) -> Iterator[_MatrixRow]:
        return (_MatrixRow(self._mat, i) for i in range(4))

    def __repr__(self) -> str:
        return repr([list(r) for r in self])


@d3dstruct
class D3DMATRIX(Struct):
    """The 4x4 float matrix; ``mat.m[i][j]`` is the field ``_{i+1}{j+1}``."""

    _11: float = 0.0
    _12: float = 0.0
    _13: float = 0.0
    _14: float = 0.0
    _21: float = 0.0
    _22: float = 0.0
    _23: float = 0.0
    _24: float = 0.0
    _31: float = 0.0
    _32: float = 0.0
    _33: float = 0.0
    _34: float = 0.0
    _41: float = 0.0
    _42: float = 0.0
    _43: float = 0.0
    _44: float = 0.0

    @property
    def m(self) -> _MatrixRows:
        return _MatrixRows(self)

    @m.setter
    def m(self, rows: Any) -> None:
        arr = to_matrix_array(rows)
        for name, value in zip(MATRIX_FIELDS, arr.ravel().tolist(), strict=True):
            object.__setattr__(self, name, value)


@d3dstruct
class D3DLIGHT9(Struct):
    Type: int = 0
    Diffuse: D3DCOLORVALUE = _nested(D3DCOLORVALUE)
    Specular: D3DCOLORVALUE = _nested(D3DCOLORVALUE)
    Ambient: D3DCOLORVALUE = _nested(D3DCOLORVALUE)
    Position: D3DVECTOR = _nested(D3DVECTOR)
    Direction: D3DVECTOR = _nested(D3DVECTOR)
    Range: float = 0.0
    Falloff: float = 0.0
    Attenuation0: float = 0.0
    Attenuation1: float = 0.0
    Attenuation2: float = 0.0
    Theta: float = 0.0
    Phi: float = 0.0


@d3dstruct
class D3DMATERIAL9(Struct):
    Diffuse: D3DCOLORVALUE = _nested(D3DCOLORVALUE)
    Ambient: D3DCOLORVALUE = _nested(D3DCOLORVALUE)
    Specular: D3DCOLORVALUE = _nested(D3DCOLORVALUE)
    Emissive: D3DCOLORVALUE = _nested(D3DCOLORVALUE)
    Power: float = 0.0


@d3dstruct
class D3DPRESENT_PARAMETERS(Struct):
    BackBufferWidth: int = 0
    BackBufferHeight: int = 0
    BackBufferFormat: int = 0
    BackBufferCount: int = 0
    MultiSampleType: int = 0
    MultiSampleQuality: int = 0
    SwapEffect: int = 0
    hDeviceWindow: Any = None
    Windowed: int = 0
    EnableAutoDepthStencil: int = 0
    AutoDepthStencilFormat: int = 0
    Flags: int = 0
    FullScreen_RefreshRateInHz: int = 0
    PresentationInterval: int = 0


@d3dstruct
class D3DVIEWPORT9(Struct):
    X: int = 0
    Y: int = 0
    Width: int = 0
    Height: int = 0
    MinZ: float = 0.0
    MaxZ: float = 0.0


@d3dstruct
class D3DLOCKED_RECT(Struct):
    Pitch: int = 0
    pBits: Any = None


@d3dstruct
class D3DSURFACE_DESC(Struct):
    Format: int = 0
    Type: int = 0
    Usage: int = 0
    Pool: int = 0
    MultiSampleType: int = 0
    MultiSampleQuality: int = 0
    Width: int = 0
    Height: int = 0


@d3dstruct
class D3DVERTEXBUFFER_DESC(Struct):
    Format: int = 0
    Type: int = 0
    Usage: int = 0
    Pool: int = 0
    Size: int = 0
    FVF: int = 0


@d3dstruct
class D3DINDEXBUFFER_DESC(Struct):
    Format: int = 0
    Type: int = 0
    Usage: int = 0
    Pool: int = 0
    Size: int = 0


@d3dstruct
class D3DVSHADERCAPS2_0(Struct):
    Caps: int = 0
    DynamicFlowControlDepth: int = 0
    NumTemps: int = 0
    StaticFlowControlDepth: int = 0


@d3dstruct
class D3DPSHADERCAPS2_0(Struct):
    Caps: int = 0
    DynamicFlowControlDepth: int = 0
    NumTemps: int = 0
    StaticFlowControlDepth: int = 0
    NumInstructionSlots: int = 0


@d3dstruct
class D3DCAPS9(Struct):
    DeviceType: int = 0
    AdapterOrdinal: int = 0
    Caps: int = 0
    Caps2: int = 0
    Caps3: int = 0
    PresentationIntervals: int = 0
    CursorCaps: int = 0
    DevCaps: int = 0
    PrimitiveMiscCaps: int = 0
    RasterCaps: int = 0
    ZCmpCaps: int = 0
    SrcBlendCaps: int = 0
    DestBlendCaps: int = 0
    AlphaCmpCaps: int = 0
    ShadeCaps: int = 0
    TextureCaps: int = 0
    TextureFilterCaps: int = 0
    CubeTextureFilterCaps: int = 0
    VolumeTextureFilterCaps: int = 0
    TextureAddressCaps: int = 0
    VolumeTextureAddressCaps: int = 0
    LineCaps: int = 0
    MaxTextureWidth: int = 0
    MaxTextureHeight: int = 0
    MaxVolumeExtent: int = 0
    MaxTextureRepeat: int = 0
    MaxTextureAspectRatio: int = 0
    MaxAnisotropy: int = 0
    MaxVertexW: float = 0.0
    GuardBandLeft: float = 0.0
    GuardBandTop: float = 0.0
    GuardBandRight: float = 0.0
    GuardBandBottom: float = 0.0
    ExtentsAdjust: float = 0.0
    StencilCaps: int = 0
    FVFCaps: int = 0
    TextureOpCaps: int = 0
    MaxTextureBlendStages: int = 0
    MaxSimultaneousTextures: int = 0
    VertexProcessingCaps: int = 0
    MaxActiveLights: int = 0
    MaxUserClipPlanes: int = 0
    MaxVertexBlendMatrices: int = 0
    MaxVertexBlendMatrixIndex: int = 0
    MaxPointSize: float = 0.0
    MaxPrimitiveCount: int = 0
    MaxVertexIndex: int = 0
    MaxStreams: int = 0
    MaxStreamStride: int = 0
    VertexShaderVersion: int = 0
    MaxVertexShaderConst: int = 0
    PixelShaderVersion: int = 0
    PixelShader1xMaxValue: float = 0.0
    DevCaps2: int = 0
    MaxNpatchTessellationLevel: float = 0.0
    Reserved5: int = 0
    MasterAdapterOrdinal: int = 0
    AdapterOrdinalInGroup: int = 0
    NumberOfAdaptersInGroup: int = 0
    DeclTypes: int = 0
    NumSimultaneousRTs: int = 0
    StretchRectFilterCaps: int = 0
    VS20Caps: D3DVSHADERCAPS2_0 = _nested(D3DVSHADERCAPS2_0)
    PS20Caps: D3DPSHADERCAPS2_0 = _nested(D3DPSHADERCAPS2_0)
    VertexTextureFilterCaps: int = 0
    MaxVShaderInstructionsExecuted: int = 0
    MaxPShaderInstructionsExecuted: int = 0
    MaxVertexShader30InstructionSlots: int = 0
    MaxPixelShader30InstructionSlots: int = 0


_ALL_COMPARISONS = 0xFF  # D3DPCMPCAPS_NEVER .. D3DPCMPCAPS_ALWAYS
_BLEND_CAPS = (
    D3DPBLENDCAPS_ZERO
    | D3DPBLENDCAPS_ONE
    | D3DPBLENDCAPS_SRCCOLOR
    | D3DPBLENDCAPS_INVSRCCOLOR
    | D3DPBLENDCAPS_SRCALPHA
    | D3DPBLENDCAPS_INVSRCALPHA
    | D3DPBLENDCAPS_DESTALPHA
    | D3DPBLENDCAPS_INVDESTALPHA
    | D3DPBLENDCAPS_DESTCOLOR
    | D3DPBLENDCAPS_INVDESTCOLOR
    | D3DPBLENDCAPS_SRCALPHASAT
    | D3DPBLENDCAPS_BLENDFACTOR
)
_ADDRESS_CAPS = (
    D3DPTADDRESSCAPS_WRAP
    | D3DPTADDRESSCAPS_MIRROR
    | D3DPTADDRESSCAPS_CLAMP
    | D3DPTADDRESSCAPS_BORDER
    | D3DPTADDRESSCAPS_INDEPENDENTUV
    | D3DPTADDRESSCAPS_MIRRORONCE
)
MAX_VOLUME_EXTENT = 2048
"""D3DCAPS9.MaxVolumeExtent: the largest width, height and depth of a volume texture."""
_FILTER_CAPS = (
    D3DPTFILTERCAPS_MINFPOINT
    | D3DPTFILTERCAPS_MINFLINEAR
    | D3DPTFILTERCAPS_MINFANISOTROPIC
    | D3DPTFILTERCAPS_MIPFPOINT
    | D3DPTFILTERCAPS_MIPFLINEAR
    | D3DPTFILTERCAPS_MAGFPOINT
    | D3DPTFILTERCAPS_MAGFLINEAR
    | D3DPTFILTERCAPS_MAGFANISOTROPIC
)


def emulator_caps() -> D3DCAPS9:
    """The capabilities this emulator reports for its HAL fixed-function device."""
    return D3DCAPS9(
        DeviceType=D3DDEVTYPE_HAL,
        AdapterOrdinal=0,
        DevCaps=D3DDEVCAPS_HWTRANSFORMANDLIGHT | D3DDEVCAPS_DRAWPRIMTLVERTEX | D3DDEVCAPS_HWRASTERIZATION,
        # D3D9: pretransformed vertices are clipped as by a driver reporting CLIPTLVERTS (Windows' results in
        # visual.c z_range_test and depth_clamp_test assume that driver; Wine reports the bit too)
        PrimitiveMiscCaps=D3DPMISCCAPS_CULLNONE
        | D3DPMISCCAPS_CULLCW
        | D3DPMISCCAPS_CULLCCW
        | D3DPMISCCAPS_CLIPTLVERTS
        | D3DPMISCCAPS_TSSARGTEMP
        | D3DPMISCCAPS_PERSTAGECONSTANT
        | D3DPMISCCAPS_MASKZ
        | D3DPMISCCAPS_COLORWRITEENABLE
        | D3DPMISCCAPS_BLENDOP
        | D3DPMISCCAPS_SEPARATEALPHABLEND,
        RasterCaps=D3DPRASTERCAPS_FOGVERTEX
        | D3DPRASTERCAPS_FOGTABLE
        | D3DPRASTERCAPS_FOGRANGE
        | D3DPRASTERCAPS_ZTEST
        | D3DPRASTERCAPS_ZFOG
        | D3DPRASTERCAPS_WFOG,
        # the alpha test compares with every D3DCMPFUNC; the blend factors GL maps (not BOTHSRCALPHA)
        AlphaCmpCaps=_ALL_COMPARISONS,
        SrcBlendCaps=_BLEND_CAPS,
        DestBlendCaps=_BLEND_CAPS,
        ZCmpCaps=D3DPCMPCAPS_NEVER
        | D3DPCMPCAPS_LESS
        | D3DPCMPCAPS_EQUAL
        | D3DPCMPCAPS_LESSEQUAL
        | D3DPCMPCAPS_GREATER
        | D3DPCMPCAPS_NOTEQUAL
        | D3DPCMPCAPS_GREATEREQUAL
        | D3DPCMPCAPS_ALWAYS,
        ShadeCaps=D3DPSHADECAPS_COLORGOURAUDRGB | D3DPSHADECAPS_SPECULARGOURAUDRGB | D3DPSHADECAPS_FOGGOURAUD,
        # non-power-of-two sizes unconditionally (no POW2 bit), as the GL backend's textures allow
        TextureCaps=D3DPTEXTURECAPS_PERSPECTIVE
        | D3DPTEXTURECAPS_ALPHA
        | D3DPTEXTURECAPS_PROJECTED
        | D3DPTEXTURECAPS_CUBEMAP
        | D3DPTEXTURECAPS_MIPMAP
        | D3DPTEXTURECAPS_MIPCUBEMAP
        | D3DPTEXTURECAPS_VOLUMEMAP
        | D3DPTEXTURECAPS_MIPVOLUMEMAP,
        TextureFilterCaps=_FILTER_CAPS,
        CubeTextureFilterCaps=_FILTER_CAPS,
        VolumeTextureFilterCaps=_FILTER_CAPS,
        TextureAddressCaps=_ADDRESS_CAPS,
        VolumeTextureAddressCaps=_ADDRESS_CAPS,
        MaxVolumeExtent=MAX_VOLUME_EXTENT,
        MaxTextureWidth=16384,
        MaxTextureHeight=16384,
        MaxTextureRepeat=32768,
        MaxTextureAspectRatio=16384,
        MaxAnisotropy=16,
        # every D3DTOP, DISABLE (bit 0) .. LERP (bit 25), but PREMODULATE (ffp/stages.py says why)
        TextureOpCaps=((1 << 26) - 1) & ~D3DTEXOPCAPS_PREMODULATE,
        MaxTextureBlendStages=8,
        # the D3DFVFCAPS_TEXCOORDCOUNTMASK field: 8 texture coordinate sets; DONOTSTRIPELEMENTS clear
        FVFCaps=8 | D3DFVFCAPS_PSIZE,
        MaxSimultaneousTextures=8,
        VertexProcessingCaps=D3DVTXPCAPS_DIRECTIONALLIGHTS
        | D3DVTXPCAPS_POSITIONALLIGHTS
        | D3DVTXPCAPS_LOCALVIEWER
        | D3DVTXPCAPS_MATERIALSOURCE7
        | D3DVTXPCAPS_TEXGEN
        | D3DVTXPCAPS_TEXGEN_SPHEREMAP
        | D3DVTXPCAPS_TWEENING,  # D3DVBF_TWEENING ("Using Vertex Tweening" page: the cap to check)
        MaxActiveLights=8,
        MaxUserClipPlanes=6,
        # VERTEXBLEND 3WEIGHTS blends four matrices; indexed blending picks from D3DTS_WORLDMATRIX(0..255)
        MaxVertexBlendMatrices=4,
        MaxVertexBlendMatrixIndex=255,
        MaxPointSize=255.0,
        MaxPrimitiveCount=0xFFFFF,
        MaxVertexIndex=0xFFFFFF,
        # D3D9: 16 streams, strides up to 1024 bytes (oracle vertex_input_probe caps_max_streams,
        # caps_max_stream_stride); every D3DDECLTYPE draws (D3DDTCAPS_UBYTE4 .. FLOAT16_4).
        MaxStreams=16,
        MaxStreamStride=1024,
        DeclTypes=0x3FF,
        # one render target at a time; StretchRect filters POINT and LINEAR (the oracle's too:
        # target_probe caps_stretch_rect_filter_caps), and from DEFAULT-pool textures
        NumSimultaneousRTs=1,
        StretchRectFilterCaps=D3DPTFILTERCAPS_MINFPOINT
        | D3DPTFILTERCAPS_MAGFPOINT
        | D3DPTFILTERCAPS_MINFLINEAR
        | D3DPTFILTERCAPS_MAGFLINEAR,
        DevCaps2=D3DDEVCAPS2_CAN_STRETCHRECT_FROM_TEXTURES,
        VertexShaderVersion=0,
        PixelShaderVersion=0,
    )


def to_matrix_array(m: Any) -> np.ndarray:
    """A (4, 4) float64 array from a D3DMATRIX, a 4x4 nested sequence or array, or 16 numbers."""
    if isinstance(m, D3DMATRIX):
        return np.array(_get_matrix_fields(m), dtype=np.float64).reshape(4, 4)
    array_like = isinstance(m, (Sequence, np.ndarray)) or hasattr(m, "__array__")
    if isinstance(m, (str, bytes)) or not array_like:
        raise TypeError(f"expected a D3DMATRIX, a 4x4 sequence or 16 numbers, got {type(m).__name__}")
    try:
        arr = np.asarray(m)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"cannot read a 4x4 matrix from {m!r}: {exc}") from None
    if arr.dtype.kind == "O":
        flat = [_as_float(f"matrix element {i}", "", v) for i, v in enumerate(arr.ravel().tolist())]
        arr = np.array(flat, dtype=np.float64).reshape(arr.shape)
    elif arr.dtype.kind not in "biuf":
        raise TypeError(f"a matrix holds numbers, not {arr.dtype} values")
    arr = arr.astype(np.float64)
    if arr.shape == (4, 4):
        return arr.copy()
    if arr.shape == (16,):
        return arr.reshape(4, 4).copy()
    raise ValueError(f"expected a 4x4 matrix or 16 numbers, got shape {arr.shape}")


def color_value_to_tuple(c: D3DCOLORVALUE) -> tuple[float, float, float, float]:
    """The ``(r, g, b, a)`` floats of a D3DCOLORVALUE (or D3DXCOLOR)."""
    if not isinstance(c, D3DCOLORVALUE):
        raise TypeError(f"expected a D3DCOLORVALUE, got {type(c).__name__}")
    return (c.r, c.g, c.b, c.a)


@d3dstruct
class D3DXIMAGE_INFO(Struct):
    """What D3DXGetImageInfoFromFile reports of an image file (d3dx9tex.h)."""

    Width: int = 0
    Height: int = 0
    Depth: int = 0
    MipLevels: int = 0
    Format: int = 0
    ResourceType: int = 0
    ImageFileFormat: int = 0

__all__.append("D3DXIMAGE_INFO")


@d3dstruct
class D3DXFONT_DESC(Struct):
    """What D3DXCreateFontIndirect takes and ID3DXFont::GetDesc reports (d3dx9core.h's D3DXFONT_DESCW)."""

    Height: int = 0
    Width: int = 0
    Weight: int = 0
    MipLevels: int = 0
    Italic: int = 0
    CharSet: int = 0
    OutputPrecision: int = 0
    Quality: int = 0
    PitchAndFamily: int = 0
    FaceName: str = ""

__all__.append("D3DXFONT_DESC")


# --- D3DX meshes: appended by the D3DX mesh work --------------------------------------------------------
@d3dstruct
class D3DVERTEXELEMENT9(Struct):
    """One element of a vertex declaration (d3d9types.h); a list ends with D3DDECL_END()."""

    Stream: int = 0
    Offset: int = 0
    Type: int = 0
    Method: int = 0
    Usage: int = 0
    UsageIndex: int = 0


def D3DDECL_END() -> D3DVERTEXELEMENT9:
    """The element that ends a declaration: {0xFF, 0, D3DDECLTYPE_UNUSED, 0, 0, 0}."""
    return D3DVERTEXELEMENT9(0xFF, 0, 17, 0, 0, 0)


@d3dstruct
class D3DXMATERIAL(Struct):
    """A material of a loaded mesh (d3dx9mesh.h): the D3DMATERIAL9 and its texture file name or None."""

    MatD3D: D3DMATERIAL9 = _nested(D3DMATERIAL9)
    pTextureFilename: str | None = None


@d3dstruct
class D3DXATTRIBUTERANGE(Struct):
    """One entry of a mesh's attribute table (d3dx9mesh.h)."""

    AttribId: int = 0
    FaceStart: int = 0
    FaceCount: int = 0
    VertexStart: int = 0
    VertexCount: int = 0


__all__ += ["D3DVERTEXELEMENT9", "D3DDECL_END", "D3DXMATERIAL", "D3DXATTRIBUTERANGE"]


@d3dstruct
class D3DBOX(Struct):
    Left: int = 0
    Top: int = 0
    Right: int = 0
    Bottom: int = 0
    Front: int = 0
    Back: int = 0


@d3dstruct
class D3DVOLUME_DESC(Struct):
    Format: int = 0
    Type: int = 0
    Usage: int = 0
    Pool: int = 0
    Width: int = 0
    Height: int = 0
    Depth: int = 0


@d3dstruct
class D3DLOCKED_BOX(Struct):
    RowPitch: int = 0
    SlicePitch: int = 0
    pBits: Any = None
