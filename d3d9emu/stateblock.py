"""IDirect3DStateBlock9: which states each state-block type holds, and Capture/Apply over them.

A state block holds a set of *keys*, one per piece of device state, and a value for each:

    ("rs", D3DRENDERSTATETYPE)          ("tss", stage, D3DTEXTURESTAGESTATETYPE)
    ("samp", sampler, D3DSAMPLERSTATETYPE)  ("transform", D3DTRANSFORMSTATETYPE)
    ("light", index)  ("light_enable", index)  ("material",)  ("viewport",)  ("fvf",)
    ("stream", number)  ("indices",)  ("texture", sampler)

The device reads and writes a key through two callables it hands the block (``read`` and ``write``);
``write`` goes through the device's own Set* methods, so Apply moves every version a draw's caches
compare. This module knows only which keys each D3DSTATEBLOCKTYPE holds, never the device's insides.

What each type holds: D3D9's lists of pixel and vertex states (the "Predefined State Blocks" pages of
the Direct3D 9 documentation, and the D3DSTATEBLOCKTYPE page: FOGDENSITY, FOGSTART, FOGEND,
TEXCOORDINDEX and TEXTURETRANSFORMFLAGS are both), measured on the oracle with tests/oracle/device_probe.c
(checks pixel_*, vertex_*, all_*).
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from typing import Any

from .arguments import dword
from .constants import (
    D3D_OK,
    D3DSBT_ALL,
    D3DSBT_PIXELSTATE,
    D3DSBT_VERTEXSTATE,
    HRESULT,
)
from .interface import ReferenceCounted, d3d_method, fail
from .state import (
    MAX_TEXTURE_STAGES,
    RENDER_STATES,
    SAMPLER_SLOTS,
    SAMPLER_STATES,
    TEXTURE_STAGE_STATES,
)

Key = tuple[Any, ...]

_RENDER_NUMBERS = {info.name: number for number, info in RENDER_STATES.items()}
_STAGE_NUMBERS = {info.name: number for number, info in TEXTURE_STAGE_STATES.items()}
_SAMPLER_NUMBERS = {info.name: number for number, info in SAMPLER_STATES.items()}

# D3D9: the render states of a D3DSBT_PIXELSTATE block (Predefined State Blocks: Pixel State; oracle
# device_probe pixel_zfunc, pixel_shademode, pixel_texturefactor, pixel_fogstart).
PIXEL_RENDER_STATES: tuple[str, ...] = (
    "ALPHABLENDENABLE", "ALPHAFUNC", "ALPHAREF", "ALPHATESTENABLE", "ANTIALIASEDLINEENABLE", "BLENDOP",
    "BLENDOPALPHA", "CCW_STENCILFAIL", "CCW_STENCILPASS", "CCW_STENCILZFAIL", "COLORWRITEENABLE",
    "COLORWRITEENABLE1", "COLORWRITEENABLE2", "COLORWRITEENABLE3", "DEPTHBIAS", "DESTBLEND",
    "DESTBLENDALPHA", "DITHERENABLE", "FILLMODE", "FOGDENSITY", "FOGEND", "FOGSTART", "LASTPIXEL",
    "SCISSORTESTENABLE", "SEPARATEALPHABLENDENABLE", "SHADEMODE", "SLOPESCALEDEPTHBIAS", "SRCBLEND",
    "SRCBLENDALPHA", "SRGBWRITEENABLE", "STENCILENABLE", "STENCILFAIL", "STENCILFUNC", "STENCILMASK",
    "STENCILPASS", "STENCILREF", "STENCILWRITEMASK", "STENCILZFAIL", "TEXTUREFACTOR",
    "TWOSIDEDSTENCILMODE", *(f"WRAP{i}" for i in range(16)), "ZENABLE", "ZFUNC", "ZWRITEENABLE",
)  # fmt: skip
# D3D9: the render states of a D3DSBT_VERTEXSTATE block (Predefined State Blocks: Vertex State; oracle
# device_probe vertex_ambient, vertex_cullmode, vertex_fogcolor, vertex_shademode).
VERTEX_RENDER_STATES: tuple[str, ...] = (
    "ADAPTIVETESS_W", "ADAPTIVETESS_X", "ADAPTIVETESS_Y", "ADAPTIVETESS_Z", "AMBIENT",
    "AMBIENTMATERIALSOURCE", "CLIPPING", "CLIPPLANEENABLE", "COLORVERTEX", "CULLMODE",
    "DIFFUSEMATERIALSOURCE", "EMISSIVEMATERIALSOURCE", "ENABLEADAPTIVETESSELLATION", "FOGCOLOR",
    "FOGDENSITY", "FOGENABLE", "FOGEND", "FOGSTART", "FOGTABLEMODE", "FOGVERTEXMODE",
    "INDEXEDVERTEXBLENDENABLE", "LIGHTING", "LOCALVIEWER", "MAXTESSELLATIONLEVEL", "MINTESSELLATIONLEVEL",
    "MULTISAMPLEANTIALIAS", "MULTISAMPLEMASK", "NORMALDEGREE", "NORMALIZENORMALS", "PATCHEDGESTYLE",
    "POINTSCALE_A", "POINTSCALE_B", "POINTSCALE_C", "POINTSCALEENABLE", "POINTSIZE", "POINTSIZE_MAX",
    "POINTSIZE_MIN", "POINTSPRITEENABLE", "POSITIONDEGREE", "RANGEFOGENABLE", "SHADEMODE",
    "SPECULARENABLE", "SPECULARMATERIALSOURCE", "TWEENFACTOR", "VERTEXBLEND",
)  # fmt: skip
# D3D9: every stage state but D3DTSS_CONSTANT is pixel state (oracle device_probe pixel_constant); only
# TEXCOORDINDEX and TEXTURETRANSFORMFLAGS are vertex state (vertex_texcoordindex, vertex_colorarg1).
PIXEL_STAGE_STATES: tuple[str, ...] = tuple(
    name[len("D3DTSS_") :] for name in _STAGE_NUMBERS if name != "D3DTSS_CONSTANT"
)
VERTEX_STAGE_STATES: tuple[str, ...] = ("TEXCOORDINDEX", "TEXTURETRANSFORMFLAGS")
# D3D9: every sampler state but DMAPOFFSET is pixel state; DMAPOFFSET alone is vertex state
# (pixel_maxanisotropy, pixel_dmapoffset, vertex_dmapoffset).
VERTEX_SAMPLER_STATES: tuple[str, ...] = ("DMAPOFFSET",)
PIXEL_SAMPLER_STATES: tuple[str, ...] = tuple(
    name[len("D3DSAMP_") :] for name in _SAMPLER_NUMBERS if name != "D3DSAMP_DMAPOFFSET"
)
TRANSFORMS: tuple[int, ...] = (
    2,
    3,
    *range(16, 24),
    *range(256, 512),
)  # VIEW, PROJECTION, TEXTURE0..7, WORLDMATRIX(n)
STREAMS = 16


def _render_keys(names: Iterable[str]) -> list[Key]:
    return [("rs", _RENDER_NUMBERS[f"D3DRS_{name}"]) for name in names if f"D3DRS_{name}" in _RENDER_NUMBERS]


def _stage_keys(names: Iterable[str]) -> list[Key]:
    numbers = [_STAGE_NUMBERS[f"D3DTSS_{name}"] for name in names]
    return [("tss", stage, n) for stage in range(MAX_TEXTURE_STAGES) for n in numbers]


def _sampler_keys(names: Iterable[str]) -> list[Key]:
    numbers = [_SAMPLER_NUMBERS[f"D3DSAMP_{name}"] for name in names]
    return [("samp", sampler, n) for sampler in SAMPLER_SLOTS for n in numbers]


def _light_keys(lights: Iterable[int]) -> list[Key]:
    return [key for index in lights for key in (("light", index), ("light_enable", index))]


CLIP_PLANES = 6  # MaxUserClipPlanes: the planes an ALL block captures (D3D9 "Predefined state blocks")


def keys_of_type(block_type: int, lights: Iterable[int]) -> list[Key]:
    """The keys a CreateStateBlock(``block_type``) block holds, ``lights`` being the indices of the lights
    the device has now (D3D9: a light set later is not in the block, even after Capture: oracle
    device_probe light6_after_apply)."""
    if block_type == D3DSBT_ALL:
        return [
            *(("rs", n) for n in RENDER_STATES),
            *_stage_keys(name[len("D3DTSS_") :] for name in _STAGE_NUMBERS),
            *_sampler_keys(name[len("D3DSAMP_") :] for name in _SAMPLER_NUMBERS),
            *(("transform", n) for n in TRANSFORMS),
            *_light_keys(lights),
            ("material",),
            ("viewport",),
            ("fvf",),
            *(("stream", n) for n in range(STREAMS)),
            ("indices",),
            *(("texture", s) for s in SAMPLER_SLOTS),
            *(("clip_plane", i) for i in range(CLIP_PLANES)),
            ("vertex_declaration",),
            *(("stream_frequency", n) for n in range(STREAMS)),
        ]
    if block_type == D3DSBT_PIXELSTATE:
        return [
            *_render_keys(PIXEL_RENDER_STATES),
            *_stage_keys(PIXEL_STAGE_STATES),
            *_sampler_keys(PIXEL_SAMPLER_STATES),
        ]
    if block_type == D3DSBT_VERTEXSTATE:
        return [
            *_render_keys(VERTEX_RENDER_STATES),
            *_stage_keys(VERTEX_STAGE_STATES),
            *_sampler_keys(VERTEX_SAMPLER_STATES),
            *_light_keys(lights),
            ("fvf",),
            ("vertex_declaration",),
        ]
    raise fail(f"Type {block_type} is not D3DSBT_ALL (1), D3DSBT_PIXELSTATE (2) or D3DSBT_VERTEXSTATE (3)")


# Apply sets lights before their enables (LightEnable of a light the block also sets must enable that
# light, not the default one), and the vertex declaration after the FVF (a captured declaration replaces
# the FVF it was captured with; a captured "none" leaves the FVF in effect); the rest is independent.
_APPLY_ORDER = {"light": 0, "light_enable": 1, "vertex_declaration": 3}


class IDirect3DStateBlock9(ReferenceCounted):
    """A state block: the values of its keys, captured from the device or recorded between
    BeginStateBlock and EndStateBlock.

    ``read(key)`` returns the device's value of a key, or raises KeyError where the device has none (a
    light that no longer exists); ``write(key, value)`` sets it through the device's Set* method.
    """

    def __init__(
        self,
        device: Any,
        read: Callable[[Key], Any],
        write: Callable[[Key, Any], None],
        on_release: Callable[[IDirect3DStateBlock9], None],
    ) -> None:
        super().__init__(owner=device)
        self._device = device
        self._read = read
        self._write = write
        self._on_release = on_release
        self._values: dict[Key, Any] = {}
        self._refs = 1

    # --- filled by the device -----------------------------------------------------------------------
    def record(self, key: Key, value: Any) -> None:
        """Beyond D3D9: what a Set* call made while recording stores (the last value of a key wins)."""
        self._values[key] = value

    def capture_keys(self, keys: Iterable[Key]) -> None:
        """Beyond D3D9: adds ``keys`` with the device's current values (CreateStateBlock)."""
        for key in keys:
            self._values[key] = self._read(key)

    @property
    def keys(self) -> list[Key]:
        """Beyond D3D9: the keys the block holds."""
        return list(self._values)

    def value(self, key: Key) -> Any:
        """Beyond D3D9: the block's value of ``key``."""
        return self._values[key]

    # --- IDirect3DStateBlock9 -----------------------------------------------------------------------
    @d3d_method
    def Capture(self) -> HRESULT:
        """HRESULT Capture()

        Reads again, from the device, the value of every state the block holds (and no other).
        """
        self._check_not_recording()
        for key in self._values:
            try:
                self._values[key] = self._read(key)
            except KeyError:
                continue  # a light the device no longer has keeps the captured value
        return D3D_OK

    @d3d_method
    def Apply(self) -> HRESULT:
        """HRESULT Apply()

        Sets every state the block holds on the device, through the device's Set* methods.
        """
        self._check_not_recording()
        for key in sorted(self._values, key=lambda k: _APPLY_ORDER.get(k[0], 2)):
            self._write(key, self._values[key])
        return D3D_OK

    @d3d_method
    def GetDevice(self) -> Any:
        """HRESULT GetDevice(IDirect3DDevice9 **ppDevice)"""
        return self._device

    def _destroy(self) -> None:
        self._values.clear()
        self._on_release(self)

    def _check_not_recording(self) -> None:
        # D3D9: Capture and Apply while the device records a state block are D3DERR_INVALIDCALL (oracle
        # device_probe apply_while_recording, capture_while_recording).
        if getattr(self._device, "is_recording_state_block", False):
            raise fail("the device is recording a state block (BeginStateBlock)")


def block_type(value: Any) -> int:
    """CreateStateBlock's Type, checked."""
    number = dword("Type", value)
    if number not in (D3DSBT_ALL, D3DSBT_PIXELSTATE, D3DSBT_VERTEXSTATE):
        # D3D9: Type 0 and 4 are D3DERR_INVALIDCALL (oracle device_probe create_state_block_0, _4).
        raise fail(f"Type {number} is not D3DSBT_ALL (1), D3DSBT_PIXELSTATE (2) or D3DSBT_VERTEXSTATE (3)")
    return number
