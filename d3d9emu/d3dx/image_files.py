"""Image files for D3DX: BMP, PNG, JPG and TGA through Pillow, DDS (with mip chains and cube maps) read and
written here, and the texel layouts of the formats those files carry.

An image is held as ``Image``: per face (1, or 6 for a cube map) a list of levels, each the level's texels in
the memory layout of its D3DFORMAT as a ``(rows, row_bytes)`` uint8 array (rows of 4x4 blocks for DXT).
``decode`` turns a level into RGBA uint8 ``(h, w, 4)``; ``encode`` does the reverse.
"""

from __future__ import annotations

import io
import struct
from dataclasses import dataclass, field

import numpy as np
from PIL import Image as PILImage

from ..constants import (
    D3DFMT_A1R5G5B5,
    D3DFMT_A4R4G4B4,
    D3DFMT_A8,
    D3DFMT_A8B8G8R8,
    D3DFMT_A8L8,
    D3DFMT_A8R8G8B8,
    D3DFMT_DXT1,
    D3DFMT_DXT2,
    D3DFMT_DXT3,
    D3DFMT_DXT4,
    D3DFMT_DXT5,
    D3DFMT_L8,
    D3DFMT_P8,
    D3DFMT_R5G6B5,
    D3DFMT_R8G8B8,
    D3DFMT_X1R5G5B5,
    D3DFMT_X4R4G4B4,
    D3DFMT_X8B8G8R8,
    D3DFMT_X8R8G8B8,
    D3DRTYPE_CUBETEXTURE,
    D3DRTYPE_TEXTURE,
    D3DXIFF_BMP,
    D3DXIFF_DDS,
    D3DXIFF_JPG,
    D3DXIFF_PNG,
    D3DXIFF_TGA,
)


class InvalidImage(ValueError):
    """The bytes are no image file D3DX reads."""


# --------------------------------------------------------------------------------------------
# Texel layouts
# --------------------------------------------------------------------------------------------

# bits per texel and the (R, G, B, A) masks; luminance formats keep L in the R mask.
MASKS: dict[int, tuple[int, tuple[int, int, int, int]]] = {
    D3DFMT_A8R8G8B8: (32, (0xFF0000, 0xFF00, 0xFF, 0xFF000000)),
    D3DFMT_X8R8G8B8: (32, (0xFF0000, 0xFF00, 0xFF, 0)),
    D3DFMT_A8B8G8R8: (32, (0xFF, 0xFF00, 0xFF0000, 0xFF000000)),
    D3DFMT_X8B8G8R8: (32, (0xFF, 0xFF00, 0xFF0000, 0)),
    D3DFMT_R8G8B8: (24, (0xFF0000, 0xFF00, 0xFF, 0)),
    D3DFMT_R5G6B5: (16, (0xF800, 0x7E0, 0x1F, 0)),
    D3DFMT_X1R5G5B5: (16, (0x7C00, 0x3E0, 0x1F, 0)),
    D3DFMT_A1R5G5B5: (16, (0x7C00, 0x3E0, 0x1F, 0x8000)),
    D3DFMT_A4R4G4B4: (16, (0xF00, 0xF0, 0xF, 0xF000)),
    D3DFMT_X4R4G4B4: (16, (0xF00, 0xF0, 0xF, 0)),
    D3DFMT_A8: (8, (0, 0, 0, 0xFF)),
    D3DFMT_L8: (8, (0xFF, 0, 0, 0)),
    D3DFMT_A8L8: (16, (0xFF, 0, 0, 0xFF00)),
}
LUMINANCE = {D3DFMT_L8, D3DFMT_A8L8}
DXT_BLOCK_BYTES = {D3DFMT_DXT1: 8, D3DFMT_DXT2: 16, D3DFMT_DXT3: 16, D3DFMT_DXT4: 16, D3DFMT_DXT5: 16}


def is_dxt(fmt: int) -> bool:
    return fmt in DXT_BLOCK_BYTES


def level_shape(fmt: int, width: int, height: int) -> tuple[int, int]:
    """(rows, row_bytes) of one level: texel rows, or rows of 4x4 blocks for DXT."""
    if is_dxt(fmt):
        return (height + 3) // 4, (width + 3) // 4 * DXT_BLOCK_BYTES[fmt]
    if fmt == D3DFMT_P8:
        return height, width
    return height, width * MASKS[fmt][0] // 8


def supported(fmt: int) -> bool:
    return fmt in MASKS or is_dxt(fmt)


def _words(raw: np.ndarray, fmt: int, width: int, height: int) -> np.ndarray:
    bits = MASKS[fmt][0]
    data = np.ascontiguousarray(raw[:height, : width * bits // 8]).reshape(height, width, bits // 8)
    words = np.zeros((height, width), np.uint32)
    for i in range(bits // 8):
        words |= data[..., i].astype(np.uint32) << (8 * i)
    return words


def _field(words: np.ndarray, mask: int) -> np.ndarray | None:
    if not mask:
        return None
    shift = (mask & -mask).bit_length() - 1
    top = mask >> shift
    value = (words >> shift) & top
    bits = top.bit_length()
    # D3D9: narrow fields widen by repeating their bits (6-bit 31 reads 125, not the nearest 126:
    # d3dx_texture_probe ex:r5g6b5_to_argb)
    out = np.zeros_like(value)
    filled = 0
    while filled < 8:
        out |= (value << (8 - bits)) >> filled if bits <= 8 else value >> (bits - 8)
        filled += bits
    return (out & 0xFF).astype(np.uint8)


def decode(raw: np.ndarray, fmt: int, width: int, height: int) -> np.ndarray:
    """A level's texels as RGBA uint8 (height, width, 4); absent channels read 1 (D3D9: the oracle's D3DX
    turns A8 into white A8R8G8B8: d3dx_texture_probe ex:a8_to_argb), luminance replicates to r, g and b."""
    if is_dxt(fmt):
        return decode_dxt(raw, fmt, width, height)
    words = _words(raw, fmt, width, height)
    masks = MASKS[fmt][1]
    out = np.full((height, width, 4), 255, np.uint8)
    channels = [_field(words, mask) for mask in masks]
    if fmt in LUMINANCE:
        channels[1] = channels[2] = channels[0]
    for i, channel in enumerate(channels):
        if channel is not None:
            out[..., i] = channel
    return out


def quantize(value: np.ndarray, top: int) -> np.ndarray:
    """8-bit channel values to fields of ``top + 1`` steps (a power of two): their top bits (D3D9: the
    oracle's D3DX truncates, 168 becomes 5-bit 21: d3dx_texture_probe ex:fmt_r5g6b5_from_rgb_none)."""
    return value.astype(np.uint32) >> (8 - top.bit_length())


def encode(rgba: np.ndarray, fmt: int) -> np.ndarray:
    """RGBA uint8 (h, w, 4) texels in ``fmt``'s layout, (rows, row_bytes) uint8; luminance is the green-
    weighted grey of r, g, b."""
    height, width = rgba.shape[:2]
    if is_dxt(fmt):
        return encode_dxt(rgba, fmt)
    bits, masks = MASKS[fmt]
    source = rgba.astype(np.uint32)
    channels = [source[..., i] for i in range(4)]
    if fmt in LUMINANCE:
        grey = np.rint(rgba[..., :3].astype(np.float64) @ np.array([0.2125, 0.7154, 0.0721]))
        channels[0] = np.clip(grey, 0, 255).astype(np.uint32)
    words = np.zeros((height, width), np.uint32)
    for channel, mask in zip(channels, masks, strict=True):
        if mask:
            shift = (mask & -mask).bit_length() - 1
            words |= quantize(channel, mask >> shift) << shift
    out = np.empty((height, width, bits // 8), np.uint8)
    for i in range(bits // 8):
        out[..., i] = (words >> (8 * i)) & 0xFF
    return out.reshape(height, width * bits // 8)


# --------------------------------------------------------------------------------------------
# DXT (BC1-3)
# --------------------------------------------------------------------------------------------


def _565(word: np.ndarray) -> np.ndarray:
    """(..., 3) float RGB 0..255 of 5:6:5 words."""
    r = (word >> 11) & 31
    g = (word >> 5) & 63
    b = word & 31
    return np.stack([(r << 3) | (r >> 2), (g << 2) | (g >> 4), (b << 3) | (b >> 2)], -1).astype(np.float64)


def _blocks(raw: np.ndarray, fmt: int, width: int, height: int) -> np.ndarray:
    rows, row_bytes = level_shape(fmt, width, height)
    size = DXT_BLOCK_BYTES[fmt]
    return np.ascontiguousarray(raw[:rows, :row_bytes]).reshape(rows, row_bytes // size, size)


def _colour_block(blocks: np.ndarray, four_colour: bool | None) -> tuple[np.ndarray, np.ndarray]:
    """RGB (by, bx, 16, 3) and the 1-bit transparency (by, bx, 16) of the 8-byte colour part; four_colour
    None: DXT1's rule (c0 > c1), True: always four colours (DXT2-5)."""
    c0 = blocks[..., 0].astype(np.uint32) | (blocks[..., 1].astype(np.uint32) << 8)
    c1 = blocks[..., 2].astype(np.uint32) | (blocks[..., 3].astype(np.uint32) << 8)
    bits = np.zeros(c0.shape, np.uint32)
    for i in range(4):
        bits |= blocks[..., 4 + i].astype(np.uint32) << (8 * i)
    e0, e1 = _565(c0), _565(c1)
    four = np.ones(c0.shape, bool) if four_colour else c0 > c1
    f = four[..., None]
    palette = np.stack(
        [
            e0,
            e1,
            np.where(f, (2 * e0 + e1) / 3, (e0 + e1) / 2),
            np.where(f, (e0 + 2 * e1) / 3, 0),
        ],
        -2,
    )
    index = (bits[..., None] >> (2 * np.arange(16, dtype=np.uint32))) & 3
    rgb = np.take_along_axis(palette, index[..., None].astype(np.intp), -2)
    transparent = (~four[..., None]) & (index == 3)
    # D3D9: the interpolated colours are rounded down (d3dx_texture_probe ex:dxt1_to_argb, dxt3_to_argb)
    return np.floor(rgb), transparent


def decode_dxt(raw: np.ndarray, fmt: int, width: int, height: int) -> np.ndarray:
    """DXT1/2/3/4/5 texels as RGBA uint8 (height, width, 4) (DXT2/4's premultiplied colour as stored)."""
    blocks = _blocks(raw, fmt, width, height)
    by, bx = blocks.shape[:2]
    if fmt == D3DFMT_DXT1:
        rgb, transparent = _colour_block(blocks, None)
        alpha = np.where(transparent, 0.0, 255.0)
        rgb = np.where(transparent[..., None], 0.0, rgb)
    else:
        rgb, _ = _colour_block(blocks[..., 8:], True)
        if fmt in (D3DFMT_DXT2, D3DFMT_DXT3):
            nibbles = blocks[..., :8].astype(np.uint32)
            lo, hi = nibbles & 15, nibbles >> 4
            alpha = np.stack([lo, hi], -1).reshape(by, bx, 16) * 17.0
        else:
            a0 = blocks[..., 0].astype(np.float64)
            a1 = blocks[..., 1].astype(np.float64)
            bits = np.zeros((by, bx), np.uint64)
            for i in range(6):
                bits |= blocks[..., 2 + i].astype(np.uint64) << np.uint64(8 * i)
            index = (
                (bits[..., None] >> (np.uint64(3) * np.arange(16, dtype=np.uint64))) & np.uint64(7)
            ).astype(np.intp)
            eight = (a0 > a1)[..., None]
            k = np.arange(8, dtype=np.float64)
            a0e, a1e = a0[..., None], a1[..., None]
            # 8 alphas: a0, a1, then 6 interpolated (a0 > a1) or 4 interpolated, 0 and 255
            interp8 = ((8 - k) * a0e + (k - 1) * a1e) / 7
            interp6 = ((6 - k) * a0e + (k - 1) * a1e) / 5
            table8 = np.concatenate([a0e, a1e, interp8[..., 2:8]], -1)
            table6 = np.concatenate(
                [a0e, a1e, interp6[..., 2:6], np.zeros_like(a0e), np.full_like(a0e, 255)], -1
            )
            table = np.where(eight, table8, table6)
            alpha = np.floor(np.take_along_axis(table, index, -1))  # rounded down, as the colours
    texels = np.concatenate([rgb, alpha[..., None]], -1).reshape(by, bx, 4, 4, 4)
    image = texels.transpose(0, 2, 1, 3, 4).reshape(by * 4, bx * 4, 4)
    return np.clip(image[:height, :width], 0, 255).astype(np.uint8)


def _to_565(rgb: np.ndarray) -> np.ndarray:
    r = quantize(rgb[..., 0], 31)
    g = quantize(rgb[..., 1], 63)
    b = quantize(rgb[..., 2], 31)
    return (r << 11) | (g << 5) | b


def encode_dxt(rgba: np.ndarray, fmt: int) -> np.ndarray:
    """A simple DXT encoder (bounding-box endpoints, nearest palette entry): D3DX's own compressor is not
    reproduced, so re-encoded blocks may differ from D3DX's bit for bit."""
    height, width = rgba.shape[:2]
    ph, pw = (height + 3) // 4 * 4, (width + 3) // 4 * 4
    padded = np.zeros((ph, pw, 4), np.uint8)
    padded[:height, :width] = rgba
    padded[height:, :] = padded[height - 1 : height, :] if height else 0
    padded[:, width:] = padded[:, width - 1 : width] if width else 0
    by, bx = ph // 4, pw // 4
    tiles = padded.reshape(by, 4, bx, 4, 4).transpose(0, 2, 1, 3, 4).reshape(by, bx, 16, 4).astype(np.int64)
    punch = fmt == D3DFMT_DXT1
    opaque = tiles[..., 3] >= 128 if punch else np.ones(tiles.shape[:3], bool)
    rgb = tiles[..., :3]
    big = np.where(opaque[..., None], rgb, -1).max(-2)
    small = np.where(opaque[..., None], rgb, 256).min(-2)
    empty = ~opaque.any(-1)
    big = np.where(empty[..., None], 0, big)
    small = np.where(empty[..., None], 0, small)
    c0, c1 = _to_565(big.astype(np.uint32)), _to_565(small.astype(np.uint32))
    has_transparent = (~opaque).any(-1)
    # four colours need c0 > c1; three colours + transparent need c0 <= c1
    swap = np.where(has_transparent, c0 > c1, c0 < c1)
    c0, c1 = np.where(swap, c1, c0), np.where(swap, c0, c1)
    four = ~has_transparent & (c0 != c1)
    e0, e1 = _565(c0), _565(c1)
    f = four[..., None]
    palette = np.stack(
        [e0, e1, np.where(f, (2 * e0 + e1) / 3, (e0 + e1) / 2), np.where(f, (e0 + 2 * e1) / 3, 1e9)], -2
    )
    distance = ((rgb[..., None, :] - palette[..., None, :, :]) ** 2).sum(-1)
    index = distance.argmin(-1).astype(np.uint32)
    index = np.where(opaque, index, 3)
    bits = (index << (2 * np.arange(16, dtype=np.uint32))).sum(-1, dtype=np.uint64).astype(np.uint32)
    colour = np.zeros((by, bx, 8), np.uint8)
    for i, word in enumerate((c0, c0 >> 8, c1, c1 >> 8)):
        colour[..., i] = word & 0xFF
    for i in range(4):
        colour[..., 4 + i] = (bits >> (8 * i)) & 0xFF
    if fmt == D3DFMT_DXT1:
        return colour.reshape(by, bx * 8)
    alpha = tiles[..., 3]
    if fmt in (D3DFMT_DXT2, D3DFMT_DXT3):
        nibble = quantize(alpha, 15).astype(np.uint8).reshape(by, bx, 8, 2)
        alpha_part = nibble[..., 0] | (nibble[..., 1] << 4)
    else:
        a0, a1 = alpha.max(-1), alpha.min(-1)
        k = np.arange(8)
        table = np.concatenate(
            [a0[..., None], a1[..., None], ((8 - k[2:]) * a0[..., None] + (k[2:] - 1) * a1[..., None]) / 7],
            -1,
        )
        table = np.where((a0 == a1)[..., None], a0[..., None], table)
        index = np.abs(alpha[..., :, None] - table[..., None, :]).argmin(-1).astype(np.uint64)
        packed = (index << (np.uint64(3) * np.arange(16, dtype=np.uint64))).sum(-1, dtype=np.uint64)
        alpha_part = np.zeros((by, bx, 8), np.uint8)
        alpha_part[..., 0], alpha_part[..., 1] = a0, a1
        for i in range(6):
            alpha_part[..., 2 + i] = (packed >> np.uint64(8 * i)) & np.uint64(0xFF)
    return np.concatenate([alpha_part, colour], -1).reshape(by, bx * 16)


# --------------------------------------------------------------------------------------------
# Images
# --------------------------------------------------------------------------------------------


@dataclass
class Image:
    """What a file holds: ``faces[face][level]`` in ``fmt``'s layout, and the D3DXIMAGE_INFO fields."""

    width: int
    height: int
    fmt: int
    file_format: int
    resource_type: int = D3DRTYPE_TEXTURE
    depth: int = 1
    faces: list[list[np.ndarray]] = field(default_factory=list)

    @property
    def levels(self) -> int:
        return len(self.faces[0])

    def level_size(self, level: int) -> tuple[int, int]:
        return max(self.width >> level, 1), max(self.height >> level, 1)

    def rgba(self, face: int, level: int) -> np.ndarray:
        width, height = self.level_size(level)
        return decode(self.faces[face][level], self.fmt, width, height)


# --------------------------------------------------------------------------------------------
# DDS
# --------------------------------------------------------------------------------------------

DDS_MAGIC = b"DDS "
DDSD_CAPS, DDSD_HEIGHT, DDSD_WIDTH, DDSD_PITCH = 0x1, 0x2, 0x4, 0x8
DDSD_PIXELFORMAT, DDSD_MIPMAPCOUNT, DDSD_LINEARSIZE, DDSD_DEPTH = 0x1000, 0x20000, 0x80000, 0x800000
DDPF_ALPHAPIXELS, DDPF_ALPHA, DDPF_FOURCC, DDPF_RGB, DDPF_LUMINANCE = 0x1, 0x2, 0x4, 0x40, 0x20000
DDSCAPS_COMPLEX, DDSCAPS_TEXTURE, DDSCAPS_MIPMAP = 0x8, 0x1000, 0x400000
DDSCAPS2_CUBEMAP, DDSCAPS2_CUBEMAP_ALLFACES, DDSCAPS2_VOLUME = 0x200, 0xFC00, 0x200000
CUBE_FACE_BITS = (0x400, 0x800, 0x1000, 0x2000, 0x4000, 0x8000)  # +X, -X, +Y, -Y, +Z, -Z


def _dds_format(flags: int, fourcc: int, bits: int, masks: tuple[int, int, int, int]) -> int:
    if flags & DDPF_FOURCC:
        if fourcc in DXT_BLOCK_BYTES or fourcc in MASKS:
            return fourcc
        raise InvalidImage(f"DDS FourCC {fourcc:#x} is not a format read here")
    if flags & DDPF_ALPHA and not flags & (DDPF_RGB | DDPF_LUMINANCE):
        masks = (0, 0, 0, masks[3])
    elif not flags & DDPF_ALPHAPIXELS:
        masks = (*masks[:3], 0)
    if flags & DDPF_LUMINANCE:
        masks = (masks[0], 0, 0, masks[3])
    for fmt, (fmt_bits, fmt_masks) in MASKS.items():
        if fmt_bits == bits and fmt_masks == masks:
            return fmt
    raise InvalidImage(f"DDS pixel format of {bits} bits, masks {[hex(m) for m in masks]} is not read here")


def read_dds(data: bytes) -> Image:
    if len(data) < 128 or data[:4] != DDS_MAGIC:
        raise InvalidImage("not a DDS file")
    (size, _flags, height, width, _pitch, depth, mips) = struct.unpack_from("<7I", data, 4)
    pf_size, pf_flags, fourcc, bits, rm, gm, bm, am = struct.unpack_from("<8I", data, 76)
    caps, caps2 = struct.unpack_from("<2I", data, 108)
    if size != 124 or pf_size != 32 or width == 0 or height == 0:
        raise InvalidImage("the DDS header is malformed")
    fmt = _dds_format(pf_flags, fourcc, bits, (rm, gm, bm, am))
    levels = max(mips, 1)
    if caps2 & DDSCAPS2_VOLUME:
        raise InvalidImage("volume DDS files are not read here")
    cube = bool(caps2 & DDSCAPS2_CUBEMAP)
    if cube and (caps2 & DDSCAPS2_CUBEMAP_ALLFACES) != DDSCAPS2_CUBEMAP_ALLFACES:
        raise InvalidImage("a cube map DDS without all six faces is not read here")
    image = Image(width, height, fmt, D3DXIFF_DDS, D3DRTYPE_CUBETEXTURE if cube else D3DRTYPE_TEXTURE)
    offset = 128
    for _face in range(6 if cube else 1):
        levels_data = []
        for level in range(levels):
            rows, row_bytes = level_shape(fmt, *image.level_size(level))
            end = offset + rows * row_bytes
            if end > len(data):
                raise InvalidImage("the DDS file is shorter than its header says")
            levels_data.append(
                np.frombuffer(data, np.uint8, rows * row_bytes, offset).reshape(rows, row_bytes).copy()
            )
            offset = end
        image.faces.append(levels_data)
    return image


def write_dds(image: Image) -> bytes:
    fmt = image.fmt
    cube = image.resource_type == D3DRTYPE_CUBETEXTURE
    flags = DDSD_CAPS | DDSD_HEIGHT | DDSD_WIDTH | DDSD_PIXELFORMAT
    rows, row_bytes = level_shape(fmt, image.width, image.height)
    if is_dxt(fmt):
        flags |= DDSD_LINEARSIZE
        pitch = rows * row_bytes
        pf = (32, DDPF_FOURCC, fmt, 0, 0, 0, 0, 0)
    else:
        flags |= DDSD_PITCH
        pitch = row_bytes
        bits, (rm, gm, bm, am) = MASKS[fmt]
        if fmt in LUMINANCE:
            kind = DDPF_LUMINANCE
        elif fmt == D3DFMT_A8:
            kind = DDPF_ALPHA
        else:
            kind = DDPF_RGB
        pf = (32, kind | (DDPF_ALPHAPIXELS if am and kind != DDPF_ALPHA else 0), 0, bits, rm, gm, bm, am)
    caps, caps2 = DDSCAPS_TEXTURE, 0
    if image.levels > 1:
        flags |= DDSD_MIPMAPCOUNT
        caps |= DDSCAPS_COMPLEX | DDSCAPS_MIPMAP
    if cube:
        caps |= DDSCAPS_COMPLEX
        caps2 = DDSCAPS2_CUBEMAP | DDSCAPS2_CUBEMAP_ALLFACES
    header = struct.pack(
        "<4s7I44x8I4I4x",
        DDS_MAGIC,
        124,
        flags,
        image.height,
        image.width,
        pitch,
        0,
        image.levels if image.levels > 1 else 0,
        *pf,
        caps,
        caps2,
        0,
        0,
    )
    body = b"".join(level.tobytes() for face in image.faces for level in face)
    return header + body


# --------------------------------------------------------------------------------------------
# Pillow files
# --------------------------------------------------------------------------------------------

PIL_FORMATS = {
    "BMP": D3DXIFF_BMP,
    "DIB": D3DXIFF_BMP,
    "JPEG": D3DXIFF_JPG,
    "PNG": D3DXIFF_PNG,
    "TGA": D3DXIFF_TGA,
}


def _pil_info_format(picture: PILImage.Image) -> int:
    """The D3DXIMAGE_INFO.Format D3DX reports for a file Pillow opened."""
    mode = picture.mode
    if mode == "P" and "transparency" not in picture.info:
        return D3DFMT_P8
    if mode in ("L", "1"):
        return D3DFMT_L8
    # D3D9: a grey PNG with alpha reads as A8R8G8B8 (d3dx_texture_probe getinfo:greya_8x8.png)
    if mode in ("RGBA", "PA", "LA", "P"):
        return D3DFMT_A8R8G8B8
    return D3DFMT_R8G8B8


def _bmp32(data: bytes) -> np.ndarray | None:
    """The RGBA texels of an uncompressed 32-bit BMP, its fourth byte as alpha (D3D9: the oracle's D3DX reads
    a 32-bit BI_RGB BMP as A8R8G8B8 with that alpha: d3dx_texture_probe getinfo:rgba32_8x8.bmp,
    load:rgba32_8x8.bmp; Pillow drops it), None for any other BMP."""
    if len(data) < 54 or data[:2] != b"BM":
        return None
    offset = struct.unpack_from("<I", data, 10)[0]
    width, height, _planes, bits, compression = struct.unpack_from("<iiHHI", data, 18)
    if bits != 32 or compression != 0 or width <= 0 or height == 0:
        return None
    rows = abs(height)
    if offset + rows * width * 4 > len(data):
        raise InvalidImage("the BMP file is shorter than its header says")
    bgra = np.frombuffer(data, np.uint8, rows * width * 4, offset).reshape(rows, width, 4)
    if height > 0:
        bgra = bgra[::-1]
    return np.ascontiguousarray(bgra[..., [2, 1, 0, 3]])


def read_pil(data: bytes) -> Image:
    try:
        picture = PILImage.open(io.BytesIO(data))
        picture.load()
    except (OSError, SyntaxError, ValueError) as error:
        raise InvalidImage(f"not an image file D3DX reads ({error})") from None
    file_format = PIL_FORMATS.get(picture.format or "")
    if file_format is None:
        raise InvalidImage(f"{picture.format} files are not read by D3DX")
    fmt = _pil_info_format(picture)
    rgba = _bmp32(data) if file_format == D3DXIFF_BMP else None
    if rgba is not None:
        fmt = D3DFMT_A8R8G8B8
    else:
        rgba = np.asarray(picture.convert("RGBA"))
    image = Image(picture.width, picture.height, fmt, file_format)
    image.faces = [[rgba.copy()]]  # held as RGBA: the ``fmt`` field is the file's, see read_image
    return image


def read_image(data: bytes) -> tuple[Image, bool]:
    """The file's image, and whether its levels are RGBA (Pillow files) rather than in its format's layout."""
    if data[:4] == DDS_MAGIC:
        return read_dds(data), False
    return read_pil(data), True


def write_pil(rgba: np.ndarray, fmt: int, pil_format: str) -> bytes:
    """Level texels as a BMP, PNG, JPEG or TGA file: with alpha where the texture format has alpha and the
    file format holds it (D3D9: the oracle's D3DX writes an A8R8G8B8 texture as a 24-bit BMP and a 32-bit
    PNG: d3dx_texture_probe save:saved_rgba.bmp, save:saved_rgba.png)."""
    has_alpha = bool(MASKS.get(fmt, (0, (0, 0, 0, 1)))[1][3]) or is_dxt(fmt)
    keep_alpha = has_alpha and pil_format in ("PNG", "TGA")
    picture = PILImage.fromarray(
        np.ascontiguousarray(rgba if keep_alpha else rgba[..., :3]), "RGBA" if keep_alpha else "RGB"
    )
    out = io.BytesIO()
    picture.save(out, format=pil_format)
    return out.getvalue()
