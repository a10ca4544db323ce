"""The D3DX texture functions: textures and cube textures from image files (BMP, PNG, JPG, TGA, DDS), their
mip chains, D3DXFilterTexture, D3DXSaveTextureToFile and D3DXGetImageInfoFromFile.

Texels go through the device's textures (CreateTexture / CreateCubeTexture, LockRect, UnlockRect), so a
texture made here is an ordinary IDirect3DTexture9. Filters work on RGBA uint8 texels: D3DX_FILTER_NONE copies
into the top-left corner, D3DX_FILTER_POINT picks texel floor(x * source / destination), and BOX, LINEAR and
TRIANGLE average the source area each destination texel covers (at the exact halving of a mip level that is
D3DX's 2x2 box). D3DX_FILTER_DITHER, the MIRROR and the SRGB bits are accepted and ignored.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..arguments import dword, uint
from ..constants import (
    D3D_OK,
    D3DFMT_A1R5G5B5,
    D3DFMT_A8L8,
    D3DFMT_A8R8G8B8,
    D3DFMT_L8,
    D3DFMT_P8,
    D3DFMT_R5G6B5,
    D3DFMT_R8G8B8,
    D3DFMT_UNKNOWN,
    D3DFMT_X1R5G5B5,
    D3DFMT_X8R8G8B8,
    D3DLOCK_READONLY,
    D3DPOOL_MANAGED,
    D3DPOOL_SCRATCH,
    D3DRTYPE_CUBETEXTURE,
    D3DRTYPE_TEXTURE,
    D3DX_DEFAULT,
    D3DX_DEFAULT_NONPOW2,
    D3DX_FILTER_BOX,
    D3DX_FILTER_NONE,
    D3DX_FILTER_POINT,
    D3DX_FILTER_TRIANGLE,
    D3DX_FROM_FILE,
    D3DXERR_INVALIDDATA,
    D3DXIFF_BMP,
    D3DXIFF_DDS,
    D3DXIFF_JPG,
    D3DXIFF_PNG,
    D3DXIFF_TGA,
    E_FAIL,
    E_NOTIMPL,
    HRESULT,
)
from ..interface import D3DObject, d3dx_function, fail
from ..structs import D3DXIMAGE_INFO
from . import image_files
from .image_files import Image, InvalidImage

FILTER_KIND_MASK = 0xFF
PIL_SAVE = {D3DXIFF_BMP: "BMP", D3DXIFF_PNG: "PNG", D3DXIFF_JPG: "JPEG", D3DXIFF_TGA: "TGA"}

# D3D9: the texture format D3DX makes for a file format it cannot make a texture of (d3dx_texture_probe
# load:rgb24_8x8.bmp and fmt_r8g8b8 read X8R8G8B8, load:pal_8x8.png and fmt_p8 A8R8G8B8).
TEXTURE_FORMAT = {D3DFMT_R8G8B8: D3DFMT_X8R8G8B8, D3DFMT_P8: D3DFMT_A8R8G8B8}
# The format with alpha a colour key turns a format without alpha into (ex:key_bmp_* read A8R8G8B8 for a
# 24-bit BMP; the 16-bit and L8 rows are the same rule, not probed).
KEYED_FORMAT = {
    D3DFMT_X8R8G8B8: D3DFMT_A8R8G8B8,
    D3DFMT_R5G6B5: D3DFMT_A1R5G5B5,
    D3DFMT_X1R5G5B5: D3DFMT_A1R5G5B5,
    D3DFMT_L8: D3DFMT_A8L8,
}


# --------------------------------------------------------------------------------------------
# Filters (RGBA uint8)
# --------------------------------------------------------------------------------------------


def _area_weights(source: int, destination: int) -> np.ndarray:
    """(destination, source) weights: the share of each source texel in each destination texel's span."""
    edges = np.arange(destination + 1, dtype=np.float64) * source / destination
    left, right = edges[:-1, None], edges[1:, None]
    texel = np.arange(source, dtype=np.float64)[None, :]
    overlap = np.clip(np.minimum(right, texel + 1) - np.maximum(left, texel), 0, None)
    return overlap / overlap.sum(1, keepdims=True)


def resample(rgba: np.ndarray, width: int, height: int, filter_kind: int) -> np.ndarray:
    """``rgba`` (h, w, 4) uint8 scaled to (height, width) with a D3DX_FILTER kind."""
    source_height, source_width = rgba.shape[:2]
    if (source_width, source_height) == (width, height):
        return rgba.copy()
    if filter_kind == D3DX_FILTER_NONE:
        # D3D9: no filter copies the source into the top-left corner and leaves the rest zero
        # (d3dx_texture_probe ex:5x3_filter_none, ex:8x8_to_12x12_none, ex:mip_none).
        out = np.zeros((height, width, 4), np.uint8)
        h, w = min(height, source_height), min(width, source_width)
        out[:h, :w] = rgba[:h, :w]
        return out
    if filter_kind == D3DX_FILTER_POINT:
        # D3D9: point filtering takes source texel floor(x * source / destination) (ex:5x3_filter_point,
        # ex:8x8_to_6x6_point, the mip levels of ex:mip_point).
        xs = np.arange(width) * source_width // width
        ys = np.arange(height) * source_height // height
        return rgba[ys][:, xs].copy()
    across = _area_weights(source_width, width)
    down = _area_weights(source_height, height)
    value = np.einsum("ys,sxc,Xx->yXc", down, rgba.astype(np.float64), across)
    return np.floor(value + 0.5).astype(np.uint8)


def filter_kind(value: int, what: str, mip: bool) -> int:
    """The filter kind of a D3DX_FILTER value (D3DX_DEFAULT: TRIANGLE for images, BOX for mip levels)."""
    if value == D3DX_DEFAULT:
        return D3DX_FILTER_BOX if mip else D3DX_FILTER_TRIANGLE
    kind = value & FILTER_KIND_MASK
    if kind == 0:
        return D3DX_FILTER_BOX if mip else D3DX_FILTER_TRIANGLE
    if kind > D3DX_FILTER_BOX:
        if mip:
            # D3D9: an unknown mip filter fails (d3dx_texture_probe ex:mip_bad, filter:bad_9)
            raise fail(f"{what} {value:#x} is not a D3DX_FILTER value")
        # D3D9: an unknown image filter is accepted (ex:filter_bad)
        return D3DX_FILTER_TRIANGLE
    return kind


def _extend(
    levels: list[np.ndarray], count: int, fmt: int, kind: int, size: tuple[int, int]
) -> list[np.ndarray]:
    width, height = size
    out = list(levels)
    while len(out) < count:
        level = len(out)
        w0, h0 = max(width >> (level - 1), 1), max(height >> (level - 1), 1)
        w1, h1 = max(width >> level, 1), max(height >> level, 1)
        previous = image_files.decode(out[-1], fmt, w0, h0)
        out.append(image_files.encode(resample(previous, w1, h1, kind), fmt))
    return out


def build_levels(
    levels: list[np.ndarray], count: int, fmt: int, kind: int, width: int, height: int
) -> list[np.ndarray]:
    """The first ``count`` levels: those given, then each next one filtered from the one before it."""
    return _extend(levels[:count], count, fmt, kind, (width, height))


# --------------------------------------------------------------------------------------------
# Arguments
# --------------------------------------------------------------------------------------------


def _device(pDevice: Any) -> Any:
    """The ``LPDIRECT3DDEVICE9 pDevice`` of a D3DX function: a live IDirect3DDevice9."""
    if pDevice is None:
        raise fail("pDevice is NULL")
    if not isinstance(pDevice, D3DObject) or pDevice.interface_name != "IDirect3DDevice9":
        raise fail(f"pDevice must be an IDirect3DDevice9, got {type(pDevice).__name__}")
    pDevice.check_alive()
    return pDevice


def _file_bytes(pSrcFile: Any) -> bytes:
    if pSrcFile is None:
        raise fail("pSrcFile is NULL")
    if not isinstance(pSrcFile, (str, bytes, os.PathLike)):
        raise fail(f"pSrcFile must be a file name, got {type(pSrcFile).__name__}")
    try:
        with open(pSrcFile, "rb") as file:
            return file.read()
    except OSError as error:
        # D3D9: a file that cannot be read is D3DXERR_INVALIDDATA (d3dx_texture_probe load:missing.bmp,
        # getinfo:missing.bmp, loadcube:missing.bmp)
        raise fail(f"cannot read {os.fsdecode(pSrcFile)!r}: {error.strerror}", D3DXERR_INVALIDDATA) from None


def _memory_bytes(pSrcData: Any, SrcDataSize: int) -> bytes:
    size = uint("SrcDataSize", SrcDataSize)
    # D3D9: NULL data or a size of 0 is D3DERR_INVALIDCALL (d3dx_texture_probe memory:null_data, size_0)
    if pSrcData is None:
        raise fail("pSrcData is NULL")
    if size == 0:
        raise fail("SrcDataSize is 0")
    data = bytes(memoryview(pSrcData).cast("B"))
    if size > len(data):
        raise fail(f"SrcDataSize {size} is beyond the {len(data)} bytes of pSrcData")
    return data[:size]


def _image(data: bytes) -> tuple[Image, bool]:
    try:
        return image_files.read_image(data)
    except InvalidImage as error:
        # D3D9: bytes that are no image D3DX reads are D3DXERR_INVALIDDATA (d3dx_texture_probe
        # load:not_an_image.txt, memory:truncated_png, memory:truncated_dds)
        raise fail(str(error), D3DXERR_INVALIDDATA) from None


def _info(image: Image) -> D3DXIMAGE_INFO:
    return D3DXIMAGE_INFO(
        Width=image.width,
        Height=image.height,
        Depth=image.depth,
        MipLevels=image.levels,
        Format=image.fmt,
        ResourceType=image.resource_type,
        ImageFileFormat=image.file_format,
    )


def _size(value: int, file_size: int, what: str) -> int:
    value = uint(what, value)
    if value == D3DX_DEFAULT:
        # D3D9: D3DX_DEFAULT rounds the file's size up to a power of two (d3dx_texture_probe ex:5x3_default
        # 8x4, ex:12x6_default 16x8)
        return 1 << (file_size - 1).bit_length()
    if value in (0, D3DX_DEFAULT_NONPOW2, D3DX_FROM_FILE):
        # D3D9: 0, D3DX_DEFAULT_NONPOW2 and D3DX_FROM_FILE keep the file's size (ex:5x3_zero, 5x3_nonpow2,
        # 5x3_fromfile)
        return file_size
    return value


def _level_count(value: int, image: Image, width: int, height: int) -> int:
    value = uint("MipLevels", value)
    full = max(width, height).bit_length()
    if value == D3DX_FROM_FILE:
        # D3D9: the file's levels (ex:mips_fromfile_png, ex:dds_mips_fromfile)
        return min(image.levels, full)
    if value in (0, D3DX_DEFAULT):
        return full
    return min(value, full)  # D3D9: more levels than the chain has make the whole chain (ex:mips_9)


def _format(value: int, image: Image, colour_key: int) -> int:
    value = dword("Format", value)
    if value in (D3DFMT_UNKNOWN, D3DX_DEFAULT, D3DX_FROM_FILE):
        value = image.fmt
    fmt = TEXTURE_FORMAT.get(value, value)
    if colour_key:
        fmt = KEYED_FORMAT.get(fmt, fmt)
    if not image_files.supported(fmt):
        raise fail(f"Format {value:#x} is not a texture format D3DX makes here")
    return fmt


# --------------------------------------------------------------------------------------------
# Loading
# --------------------------------------------------------------------------------------------


def _face_levels(
    image: Image,
    is_rgba: bool,
    face: int,
    fmt: int,
    width: int,
    height: int,
    count: int,
    kind: int,
    mip_kind: int,
    colour_key: int,
) -> list[np.ndarray]:
    """One face's ``count`` levels in ``fmt``'s layout, (width, height) at level 0."""
    same_size = (image.width, image.height) == (width, height)
    if not is_rgba and same_size and fmt == image.fmt and not colour_key:
        # the file's own levels as stored (DXT blocks untouched), the rest filtered from them
        return build_levels(image.faces[face], count, fmt, mip_kind, width, height)
    levels: list[np.ndarray] = []
    # D3D9: a DDS file's level i becomes texture level i, scaled to its size when the sizes differ
    # (d3dx_texture_probe ex:dds_mips_to_4x4: level 1 is the file's level 1 point-sampled)
    sources = 1 if is_rgba else min(image.levels, count)
    for level in range(sources):
        rgba = image.faces[face][0] if is_rgba else image.rgba(face, level)
        w, h = max(width >> level, 1), max(height >> level, 1)
        rgba = resample(rgba, w, h, kind)
        if colour_key:
            rgba = _key(rgba, colour_key)
        levels.append(image_files.encode(rgba, fmt))
    return build_levels(levels, count, fmt, mip_kind, width, height)


def _key(rgba: np.ndarray, colour_key: int) -> np.ndarray:
    """Texels equal to the ARGB ``colour_key`` (alpha included) become transparent black (D3DX docs:
    ColorKey)."""
    key = np.array(
        [(colour_key >> 16) & 0xFF, (colour_key >> 8) & 0xFF, colour_key & 0xFF, colour_key >> 24], np.uint8
    )
    out = rgba.copy()
    out[(rgba == key).all(-1)] = 0
    return out


def _lock(texture: Any, face: int | None, level: int, flags: int) -> np.ndarray:
    locked = (
        texture.LockRect(level, None, flags) if face is None else texture.LockRect(face, level, None, flags)
    )
    if not hasattr(locked, "pBits"):
        raise fail("the texture's LockRect failed", int(locked))
    return locked.pBits


def _unlock(texture: Any, face: int | None, level: int) -> None:
    hr = texture.UnlockRect(level) if face is None else texture.UnlockRect(face, level)
    if hr != D3D_OK:
        raise fail("the texture's UnlockRect failed", int(hr))


def _write(texture: Any, face: int | None, level: int, raw: np.ndarray) -> None:
    bits = _lock(texture, face, level, 0)
    try:
        rows, row_bytes = raw.shape
        bits[:rows, :row_bytes] = raw
    finally:
        _unlock(texture, face, level)


def _create(
    device: Any, cube: bool, width: int, height: int, levels: int, usage: int, fmt: int, pool: int
) -> Any:
    if cube:
        made = device.CreateCubeTexture(width, levels, usage, fmt, pool, None)
    else:
        made = device.CreateTexture(width, height, levels, usage, fmt, pool, None)
    if not isinstance(made, D3DObject):
        raise fail("CreateCubeTexture failed" if cube else "CreateTexture failed", int(made))
    return made


@dataclass
class Loaded:
    """What a D3DX loader puts in the texture it makes: ``chains[face][level]`` in ``fmt``'s layout."""

    width: int
    height: int
    fmt: int
    chains: list[list[np.ndarray]]
    info: D3DXIMAGE_INFO


def load_levels(
    data: bytes,
    cube: bool,
    Width: int,
    Height: int,
    MipLevels: int,
    Format: int,
    Filter: int,
    MipFilter: int,
    ColorKey: int,
) -> Loaded:
    """The texture D3DXCreate(Cube)TextureFromFileInMemoryEx makes of ``data``, as texels (no device)."""
    colour_key = dword("ColorKey", ColorKey)
    kind = filter_kind(dword("Filter", Filter), "Filter", mip=False)
    mip_kind = filter_kind(dword("MipFilter", MipFilter), "MipFilter", mip=True)
    image, is_rgba = _image(data)
    if cube and image.resource_type != D3DRTYPE_CUBETEXTURE:
        # D3D9: a cube texture needs a cube-map DDS (d3dx_texture_probe loadcube:rgb24_8x8.bmp,
        # loadcube:a8r8g8b8_8x8.dds, excube:cube_from_2d)
        raise fail("the file holds no cube map", D3DXERR_INVALIDDATA)
    width = _size(Width, image.width, "Size" if cube else "Width")
    height = width if cube else _size(Height, image.height, "Height")
    count = _level_count(MipLevels, image, width, height)
    fmt = _format(Format, image, colour_key)
    # D3D9: a cube map read into a 2D texture gives its first face, +X (d3dx_texture_probe
    # load2d:cube_a8r8g8b8_4_mips.dds)
    chains = [
        _face_levels(image, is_rgba, face, fmt, width, height, count, kind, mip_kind, colour_key)
        for face in (range(6) if cube else range(1))
    ]
    return Loaded(width, height, fmt, chains, _info(image))


def _load(
    pDevice: Any,
    data: bytes,
    cube: bool,
    Width: int,
    Height: int,
    MipLevels: int,
    Usage: int,
    Format: int,
    Pool: int,
    Filter: int,
    MipFilter: int,
    ColorKey: int,
    pSrcInfo: Any,
) -> Any:
    device = _device(pDevice)
    usage, pool = dword("Usage", Usage), dword("Pool", Pool)
    if pool > D3DPOOL_SCRATCH:
        raise fail(f"Pool {pool} is not a D3DPOOL")  # D3D9: d3dx_texture_probe ex:pool_bad
    if pSrcInfo is not None and not isinstance(pSrcInfo, D3DXIMAGE_INFO):
        raise fail(f"pSrcInfo must be a D3DXIMAGE_INFO, got {type(pSrcInfo).__name__}")
    loaded = load_levels(data, cube, Width, Height, MipLevels, Format, Filter, MipFilter, ColorKey)
    count = len(loaded.chains[0])
    texture = _create(device, cube, loaded.width, loaded.height, count, usage, loaded.fmt, pool)
    try:
        for face, chain in enumerate(loaded.chains):
            for level, raw in enumerate(chain):
                _write(texture, face if cube else None, level, raw)
    except BaseException:
        texture.Release()
        raise
    if pSrcInfo is not None:
        for name, value in vars(loaded.info).items():
            setattr(pSrcInfo, name, value)
    return texture


# What the functions without Ex pass: D3DX_DEFAULT sizes and filters, the whole chain, the file's format,
# the managed pool, no colour key, no image info
_DEFAULT_LOAD = (
    D3DX_DEFAULT,
    D3DX_DEFAULT,
    D3DX_DEFAULT,
    0,
    D3DFMT_UNKNOWN,
    D3DPOOL_MANAGED,
    D3DX_DEFAULT,
    D3DX_DEFAULT,
    0,
    None,
)


@d3dx_function
def D3DXCreateTextureFromFileInMemoryEx(
    pDevice: Any,
    pSrcData: Any,
    SrcDataSize: int,
    Width: int,
    Height: int,
    MipLevels: int,
    Usage: int,
    Format: int,
    Pool: int,
    Filter: int,
    MipFilter: int,
    ColorKey: int,
    pSrcInfo: D3DXIMAGE_INFO | None = None,
    pPalette: Any = None,
) -> Any:
    """HRESULT D3DXCreateTextureFromFileInMemoryEx(LPDIRECT3DDEVICE9 pDevice, LPCVOID pSrcData,
    UINT SrcDataSize, UINT Width, UINT Height, UINT MipLevels, DWORD Usage, D3DFORMAT Format, D3DPOOL Pool,
    DWORD Filter, DWORD MipFilter, D3DCOLOR ColorKey, D3DXIMAGE_INFO *pSrcInfo, PALETTEENTRY *pPalette,
    LPDIRECT3DTEXTURE9 *ppTexture)

    Returns the texture; pSrcInfo, when given, is filled in. Palettes are not written (pPalette ignored).
    """
    _device(pDevice)
    data = _memory_bytes(pSrcData, SrcDataSize)
    return _load(
        pDevice,
        data,
        False,
        Width,
        Height,
        MipLevels,
        Usage,
        Format,
        Pool,
        Filter,
        MipFilter,
        ColorKey,
        pSrcInfo,
    )


@d3dx_function
def D3DXCreateTextureFromFileInMemory(pDevice: Any, pSrcData: Any, SrcDataSize: int) -> Any:
    """HRESULT D3DXCreateTextureFromFileInMemory(LPDIRECT3DDEVICE9 pDevice, LPCVOID pSrcData,
    UINT SrcDataSize, LPDIRECT3DTEXTURE9 *ppTexture)"""
    _device(pDevice)
    data = _memory_bytes(pSrcData, SrcDataSize)
    return _load(
        pDevice,
        data,
        False,
        *_DEFAULT_LOAD,
    )


@d3dx_function
def D3DXCreateTextureFromFileEx(
    pDevice: Any,
    pSrcFile: Any,
    Width: int,
    Height: int,
    MipLevels: int,
    Usage: int,
    Format: int,
    Pool: int,
    Filter: int,
    MipFilter: int,
    ColorKey: int,
    pSrcInfo: D3DXIMAGE_INFO | None = None,
    pPalette: Any = None,
) -> Any:
    """HRESULT D3DXCreateTextureFromFileEx(LPDIRECT3DDEVICE9 pDevice, LPCTSTR pSrcFile, UINT Width,
    UINT Height, UINT MipLevels, DWORD Usage, D3DFORMAT Format, D3DPOOL Pool, DWORD Filter, DWORD MipFilter,
    D3DCOLOR ColorKey, D3DXIMAGE_INFO *pSrcInfo, PALETTEENTRY *pPalette, LPDIRECT3DTEXTURE9 *ppTexture)

    Returns the texture; pSrcInfo, when given, is filled in. Palettes are not written (pPalette ignored).
    """
    _device(pDevice)
    data = _file_bytes(pSrcFile)
    return _load(
        pDevice,
        data,
        False,
        Width,
        Height,
        MipLevels,
        Usage,
        Format,
        Pool,
        Filter,
        MipFilter,
        ColorKey,
        pSrcInfo,
    )


@d3dx_function
def D3DXCreateTextureFromFile(pDevice: Any, pSrcFile: Any) -> Any:
    """HRESULT D3DXCreateTextureFromFile(LPDIRECT3DDEVICE9 pDevice, LPCTSTR pSrcFile,
    LPDIRECT3DTEXTURE9 *ppTexture)

    The whole mip chain at power-of-two sizes, the file's format (R8G8B8 as X8R8G8B8), in D3DPOOL_MANAGED.
    """
    _device(pDevice)
    data = _file_bytes(pSrcFile)
    return _load(
        pDevice,
        data,
        False,
        *_DEFAULT_LOAD,
    )


@d3dx_function
def D3DXCreateCubeTextureFromFileInMemoryEx(
    pDevice: Any,
    pSrcData: Any,
    SrcDataSize: int,
    Size: int,
    MipLevels: int,
    Usage: int,
    Format: int,
    Pool: int,
    Filter: int,
    MipFilter: int,
    ColorKey: int,
    pSrcInfo: D3DXIMAGE_INFO | None = None,
    pPalette: Any = None,
) -> Any:
    """HRESULT D3DXCreateCubeTextureFromFileInMemoryEx(LPDIRECT3DDEVICE9 pDevice, LPCVOID pSrcData,
    UINT SrcDataSize, UINT Size, UINT MipLevels, DWORD Usage, D3DFORMAT Format, D3DPOOL Pool, DWORD Filter,
    DWORD MipFilter, D3DCOLOR ColorKey, D3DXIMAGE_INFO *pSrcInfo, PALETTEENTRY *pPalette,
    LPDIRECT3DCUBETEXTURE9 *ppCubeTexture)"""
    _device(pDevice)
    data = _memory_bytes(pSrcData, SrcDataSize)
    return _load(
        pDevice, data, True, Size, Size, MipLevels, Usage, Format, Pool, Filter, MipFilter, ColorKey, pSrcInfo
    )


@d3dx_function
def D3DXCreateCubeTextureFromFileInMemory(pDevice: Any, pSrcData: Any, SrcDataSize: int) -> Any:
    """HRESULT D3DXCreateCubeTextureFromFileInMemory(LPDIRECT3DDEVICE9 pDevice, LPCVOID pSrcData,
    UINT SrcDataSize, LPDIRECT3DCUBETEXTURE9 *ppCubeTexture)"""
    _device(pDevice)
    data = _memory_bytes(pSrcData, SrcDataSize)
    return _load(
        pDevice,
        data,
        True,
        *_DEFAULT_LOAD,
    )


@d3dx_function
def D3DXCreateCubeTextureFromFileEx(
    pDevice: Any,
    pSrcFile: Any,
    Size: int,
    MipLevels: int,
    Usage: int,
    Format: int,
    Pool: int,
    Filter: int,
    MipFilter: int,
    ColorKey: int,
    pSrcInfo: D3DXIMAGE_INFO | None = None,
    pPalette: Any = None,
) -> Any:
    """HRESULT D3DXCreateCubeTextureFromFileEx(LPDIRECT3DDEVICE9 pDevice, LPCTSTR pSrcFile, UINT Size,
    UINT MipLevels, DWORD Usage, D3DFORMAT Format, D3DPOOL Pool, DWORD Filter, DWORD MipFilter,
    D3DCOLOR ColorKey, D3DXIMAGE_INFO *pSrcInfo, PALETTEENTRY *pPalette,
    LPDIRECT3DCUBETEXTURE9 *ppCubeTexture)"""
    _device(pDevice)
    data = _file_bytes(pSrcFile)
    return _load(
        pDevice, data, True, Size, Size, MipLevels, Usage, Format, Pool, Filter, MipFilter, ColorKey, pSrcInfo
    )


@d3dx_function
def D3DXCreateCubeTextureFromFile(pDevice: Any, pSrcFile: Any) -> Any:
    """HRESULT D3DXCreateCubeTextureFromFile(LPDIRECT3DDEVICE9 pDevice, LPCTSTR pSrcFile,
    LPDIRECT3DCUBETEXTURE9 *ppCubeTexture)"""
    _device(pDevice)
    data = _file_bytes(pSrcFile)
    return _load(
        pDevice,
        data,
        True,
        *_DEFAULT_LOAD,
    )


@d3dx_function
def D3DXGetImageInfoFromFile(pSrcFile: Any) -> D3DXIMAGE_INFO:
    """HRESULT D3DXGetImageInfoFromFile(LPCTSTR pSrcFile, D3DXIMAGE_INFO *pSrcInfo)

    Returns the D3DXIMAGE_INFO.
    """
    image, _ = _image(_file_bytes(pSrcFile))
    return _info(image)


@d3dx_function
def D3DXGetImageInfoFromFileInMemory(pSrcData: Any, SrcDataSize: int) -> D3DXIMAGE_INFO:
    """HRESULT D3DXGetImageInfoFromFileInMemory(LPCVOID pSrcData, UINT SrcDataSize, D3DXIMAGE_INFO *pSrcInfo)

    Returns the D3DXIMAGE_INFO.
    """
    image, _ = _image(_memory_bytes(pSrcData, SrcDataSize))
    return _info(image)


# --------------------------------------------------------------------------------------------
# Textures already made
# --------------------------------------------------------------------------------------------


def _base_texture(value: Any, what: str) -> tuple[Any, bool]:
    """A live texture or cube texture, and whether it is a cube."""
    if value is None:
        raise fail(f"{what} is NULL")
    kind = value.GetType() if isinstance(value, D3DObject) and hasattr(value, "GetType") else None
    if kind not in (D3DRTYPE_TEXTURE, D3DRTYPE_CUBETEXTURE):
        raise fail(
            f"{what} must be an IDirect3DTexture9 or IDirect3DCubeTexture9, got {type(value).__name__}"
        )
    value.check_alive()
    return value, kind == D3DRTYPE_CUBETEXTURE


def _read(texture: Any, face: int | None, level: int) -> tuple[np.ndarray, int, int, int]:
    """A level's bytes, (rows, row_bytes) in its format's layout, with its width, height and format."""
    desc = texture.GetLevelDesc(level)
    rows, row_bytes = image_files.level_shape(desc.Format, desc.Width, desc.Height)
    bits = _lock(texture, face, level, D3DLOCK_READONLY)
    try:
        raw = np.array(bits[:rows, :row_bytes], np.uint8)
    finally:
        _unlock(texture, face, level)
    return raw, desc.Width, desc.Height, desc.Format


@d3dx_function
def D3DXFilterTexture(
    pBaseTexture: Any, pPalette: Any = None, SrcLevel: int = D3DX_DEFAULT, MipFilter: int = D3DX_DEFAULT
) -> HRESULT:
    """HRESULT D3DXFilterTexture(LPDIRECT3DBASETEXTURE9 pBaseTexture, const PALETTEENTRY *pPalette,
    UINT SrcLevel, DWORD MipFilter)

    Refills every level below SrcLevel (D3DX_DEFAULT: 0), each from the one above it.
    """
    texture, cube = _base_texture(pBaseTexture, "pBaseTexture")
    source = uint("SrcLevel", SrcLevel)
    if source == D3DX_DEFAULT:
        source = 0
    count = texture.GetLevelCount()
    if source >= count:
        # D3D9: a source level the texture lacks fails (d3dx_texture_probe filter:src_4)
        raise fail(f"SrcLevel {source} is beyond the texture's {count} levels")
    kind = filter_kind(dword("MipFilter", MipFilter), "MipFilter", mip=True)
    for face in range(6) if cube else [None]:
        raw, width, height, fmt = _read(texture, face, source)
        if not image_files.supported(fmt):
            raise fail(f"D3DXFilterTexture does not filter format {fmt:#x} here")
        previous = image_files.decode(raw, fmt, width, height)
        for level in range(source + 1, count):
            width, height = max(width >> 1, 1), max(height >> 1, 1)
            raw = image_files.encode(resample(previous, width, height, kind), fmt)
            _write(texture, face, level, raw)
            previous = image_files.decode(raw, fmt, width, height)
    return D3D_OK


@d3dx_function
def D3DXSaveTextureToFile(
    pDestFile: Any, DestFormat: int, pSrcTexture: Any, pSrcPalette: Any = None
) -> HRESULT:
    """HRESULT D3DXSaveTextureToFile(LPCTSTR pDestFile, D3DXIMAGE_FILEFORMAT DestFormat,
    LPDIRECT3DBASETEXTURE9 pSrcTexture, const PALETTEENTRY *pSrcPalette)

    BMP, PNG, JPG and TGA files hold level 0 (face +X of a cube); DDS files hold every level and face in the
    texture's own format.
    """
    texture, cube = _base_texture(pSrcTexture, "pSrcTexture")
    if pDestFile is None:
        raise fail("pDestFile is NULL")
    if not isinstance(pDestFile, (str, os.PathLike)):
        raise fail(f"pDestFile must be a file name, got {type(pDestFile).__name__}")
    fmt = dword("DestFormat", DestFormat)
    if fmt == D3DXIFF_DDS:
        data = _dds_bytes(texture, cube)
    elif fmt in PIL_SAVE:
        raw, width, height, tex_fmt = _read(texture, 0 if cube else None, 0)
        if not image_files.supported(tex_fmt):
            raise fail(f"cannot save format {tex_fmt:#x}", E_NOTIMPL)
        data = image_files.write_pil(image_files.decode(raw, tex_fmt, width, height), tex_fmt, PIL_SAVE[fmt])
    elif fmt <= max(PIL_SAVE.keys() | {D3DXIFF_DDS}) + 4:
        # D3D9: PPM, DIB, HDR and PFM are D3DX formats not written here (the oracle's D3DX fails them with
        # E_NOTIMPL: d3dx_texture_probe save:saved_rgba.ppm)
        raise fail(f"DestFormat {fmt} is not written here", E_NOTIMPL)
    else:
        raise fail(f"DestFormat {fmt} is not a D3DXIMAGE_FILEFORMAT")  # D3D9: save:saved_rgba.bad
    try:
        with open(pDestFile, "wb") as file:
            file.write(data)
    except OSError as error:
        raise fail(f"cannot write {os.fsdecode(pDestFile)!r}: {error.strerror}", E_FAIL) from None
    return D3D_OK


def _dds_bytes(texture: Any, cube: bool) -> bytes:
    count = texture.GetLevelCount()
    faces = []
    fmt = width = height = 0
    for face in range(6) if cube else [None]:
        chain = []
        for level in range(count):
            raw, w, h, fmt = _read(texture, face, level)
            if level == 0:
                width, height = w, h
            chain.append(raw)
        faces.append(chain)
    if not image_files.supported(fmt):
        raise fail(f"cannot save format {fmt:#x} as DDS", E_NOTIMPL)
    image = Image(
        width, height, fmt, D3DXIFF_DDS, D3DRTYPE_CUBETEXTURE if cube else D3DRTYPE_TEXTURE, 1, faces
    )
    return image_files.write_dds(image)
