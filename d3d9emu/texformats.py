"""Texel formats: how each D3DFMT a texture may have lies in memory, and what D3D9 reads of it.

One table, ``FORMATS``, holds per D3DFMT the bytes of a texel (or of a 4x4 block for the DXT formats),
whether it is block-compressed or signed, and its decoder: ``decode(memory, width, height)`` takes a
level as D3D9 lays it out under LockRect (``(rows, pitch)`` uint8: rows of texels, or rows of 4x4
blocks for DXT) and returns ``(height, width, 4)`` R, G, B, A texels, uint8 (int8 for the signed bump
formats), with the channels a format lacks filled as D3D9 reads them. ``encode`` writes the unsigned
uncompressed formats back.

n-bit channels widen to 8 bits by bit replication (x5 -> x5 << 3 | x5 >> 2), as hardware does.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from .constants import (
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
    D3DFMT_L6V5U5,
    D3DFMT_L8,
    D3DFMT_L16,
    D3DFMT_Q8W8V8U8,
    D3DFMT_R5G6B5,
    D3DFMT_V8U8,
    D3DFMT_X1R5G5B5,
    D3DFMT_X4R4G4B4,
    D3DFMT_X8B8G8R8,
    D3DFMT_X8L8V8U8,
    D3DFMT_X8R8G8B8,
)

Decoder = Callable[[np.ndarray, int, int], np.ndarray]
Encoder = Callable[[np.ndarray], np.ndarray]

PITCH_ALIGNMENT = 4
"""D3D9: the pitch of an uncompressed level is its row of texels rounded up to 4 bytes (texture_probe
pitch_r5g6b5_5: a 5-texel R5G6B5 row has pitch 12, pitch_l8_1: a 1-texel L8 row 4)."""

BLOCK = 4
"""The edge of a DXT block in texels."""

LUMINANCE_WEIGHTS = (0.2125, 0.7154, 0.0721)
"""The R, G, B weights of the luminance ``encode`` writes into L8, A8L8 and L16 (D3DX's conversion)."""


@dataclass(frozen=True)
class TexelFormat:
    """One D3DFMT a texture may have. ``size``: bytes per texel, or per 4x4 block when ``block``."""

    fmt: int
    name: str
    size: int
    block: bool
    signed: bool
    decode: Decoder
    encode: Encoder | None = None


def widen(value: np.ndarray, bits: int) -> np.ndarray:
    """An n-bit channel value widened to 8 bits by bit replication (uint8)."""
    v = value.astype(np.uint16)
    if bits >= 8:
        return (v >> (bits - 8)).astype(np.uint8)
    out = np.zeros_like(v)
    shift = 8 - bits
    while shift > -bits:
        out |= (v << shift) if shift >= 0 else (v >> -shift)
        shift -= bits
    return (out & 0xFF).astype(np.uint8)


def narrow(value: np.ndarray, bits: int) -> np.ndarray:
    """8-bit channel values rounded to n bits (the inverse of ``widen`` for every n-bit value)."""
    return ((value.astype(np.uint32) * ((1 << bits) - 1) + 127) // 255).astype(np.uint32)


def _texels(memory: np.ndarray, width: int, height: int, size: int) -> np.ndarray:
    """The level's texels as little-endian integers of ``size`` bytes, (height, width)."""
    rows = np.ascontiguousarray(memory[:height, : width * size])
    dtype = {1: np.uint8, 2: np.dtype("<u2"), 4: np.dtype("<u4")}[size]
    return rows.view(dtype).reshape(height, width)


Channel = tuple[int, int] | None  # (shift, bits) inside the texel, None: absent


def _packed(size: int, r: Channel, g: Channel, b: Channel, a: Channel) -> tuple[Decoder, Encoder]:
    """Decoder and encoder of a packed RGB(A) format; absent colour reads 0, absent alpha 255."""

    def decode(memory: np.ndarray, width: int, height: int) -> np.ndarray:
        texels = _texels(memory, width, height, size).astype(np.uint32)
        out = np.empty((height, width, 4), dtype=np.uint8)
        for i, channel in enumerate((r, g, b, a)):
            if channel is None:
                out[:, :, i] = 255 if i == 3 else 0
            else:
                shift, bits = channel
                out[:, :, i] = widen((texels >> shift) & ((1 << bits) - 1), bits)
        return out

    def encode(rgba: np.ndarray) -> np.ndarray:
        height, width = rgba.shape[:2]
        texels = np.zeros((height, width), dtype=np.uint32)
        for i, channel in enumerate((r, g, b, a)):
            if channel is not None:
                shift, bits = channel
                texels |= narrow(rgba[:, :, i], bits) << shift
        return _rows(texels, size, width)

    return decode, encode


def _rows(texels: np.ndarray, size: int, width: int) -> np.ndarray:
    """(height, width) integer texels as a D3D9 level: (height, pitch) uint8, little-endian."""
    height = texels.shape[0]
    dtype = {1: np.uint8, 2: np.dtype("<u2"), 4: np.dtype("<u4")}[size]
    out = np.zeros((height, _aligned(width * size)), dtype=np.uint8)
    out[:, : width * size] = np.ascontiguousarray(texels.astype(dtype)).view(np.uint8).reshape(height, -1)
    return out


def _luminance(rgba: np.ndarray) -> np.ndarray:
    wr, wg, wb = LUMINANCE_WEIGHTS
    rgb = rgba[:, :, :3].astype(np.float64)
    return np.clip(np.rint(rgb[:, :, 0] * wr + rgb[:, :, 1] * wg + rgb[:, :, 2] * wb), 0, 255).astype(
        np.uint32
    )


def _decode_a8(memory: np.ndarray, width: int, height: int) -> np.ndarray:
    # D3D9: A8 reads colour 0 (texture_probe read_a8_texture: black; read_a8_alpha: the alpha)
    out = np.zeros((height, width, 4), dtype=np.uint8)
    out[:, :, 3] = _texels(memory, width, height, 1)
    return out


def _encode_a8(rgba: np.ndarray) -> np.ndarray:
    return _rows(rgba[:, :, 3].astype(np.uint32), 1, rgba.shape[1])


def _decode_l8(memory: np.ndarray, width: int, height: int) -> np.ndarray:
    # D3D9: L8 replicates L into R, G, B and reads alpha 1 (texture_probe read_l8_texture, read_l8_alpha)
    out = np.full((height, width, 4), 255, dtype=np.uint8)
    out[:, :, :3] = _texels(memory, width, height, 1)[:, :, None]
    return out


def _encode_l8(rgba: np.ndarray) -> np.ndarray:
    return _rows(_luminance(rgba), 1, rgba.shape[1])


def _decode_a8l8(memory: np.ndarray, width: int, height: int) -> np.ndarray:
    # D3D9: A8L8 holds L in the low byte, A in the high one (texture_probe read_a8l8_alpha)
    texels = _texels(memory, width, height, 2)
    out = np.empty((height, width, 4), dtype=np.uint8)
    out[:, :, :3] = (texels & 0xFF).astype(np.uint8)[:, :, None]
    out[:, :, 3] = texels >> 8
    return out


def _encode_a8l8(rgba: np.ndarray) -> np.ndarray:
    return _rows(_luminance(rgba) | (rgba[:, :, 3].astype(np.uint32) << 8), 2, rgba.shape[1])


def _decode_l16(memory: np.ndarray, width: int, height: int) -> np.ndarray:
    # 16-bit luminance, kept to its high 8 bits (what an 8-bit-per-channel texel can hold)
    out = np.full((height, width, 4), 255, dtype=np.uint8)
    out[:, :, :3] = (_texels(memory, width, height, 2) >> 8).astype(np.uint8)[:, :, None]
    return out


def _encode_l16(rgba: np.ndarray) -> np.ndarray:
    return _rows(_luminance(rgba) * 257, 2, rgba.shape[1])


def _decode_v8u8(memory: np.ndarray, width: int, height: int) -> np.ndarray:
    # D3D9: V8U8 reads (U, V, 1, 1): U is the low byte, V the high one, the absent blue and alpha read 1
    # (texture_probe read_v8u8_texture: U 0x40 V 0xc0 draws 0x8100ff, read_v8u8_alpha: alpha 1)
    texels = np.ascontiguousarray(memory[:height, : 2 * width]).view(np.int8).reshape(height, width, 2)
    out = np.full((height, width, 4), 127, dtype=np.int8)
    out[:, :, :2] = texels
    return out


def _decode_q8w8v8u8(memory: np.ndarray, width: int, height: int) -> np.ndarray:
    # D3D9: Q8W8V8U8's bytes U, V, W, Q read as R, G, B, A (texture_probe read_q8w8v8u8_texture)
    return np.ascontiguousarray(memory[:height, : 4 * width]).view(np.int8).reshape(height, width, 4).copy()


def _snorm(value: np.ndarray, bits: int) -> np.ndarray:
    """Two's-complement fields of ``bits`` bits as D3D9 reads them: / (2^(bits-1) - 1), the lowest to -1."""
    top = 1 << (bits - 1)
    signed = np.where(value >= top, value.astype(np.int32) - 2 * top, value.astype(np.int32))
    return np.maximum(signed / (top - 1), -1.0).astype(np.float32)


def _decode_x8l8v8u8(memory: np.ndarray, width: int, height: int) -> np.ndarray:
    # D3D9: X8L8V8U8 holds a signed U and V and an unsigned luminance: (U, V, L, 1), L the luminance
    # BUMPENVMAPLUMINANCE scales by (oracle texture_scenes bumpenvmapluminance_x8l8v8u8). Mixed signs
    # decode to float32.
    texels = np.ascontiguousarray(memory[:height, : 4 * width]).reshape(height, width, 4)
    out = np.ones((height, width, 4), dtype=np.float32)
    out[:, :, 0] = _snorm(texels[:, :, 0], 8)
    out[:, :, 1] = _snorm(texels[:, :, 1], 8)
    out[:, :, 2] = texels[:, :, 2] / np.float32(255.0)
    return out


def _decode_l6v5u5(memory: np.ndarray, width: int, height: int) -> np.ndarray:
    # D3D9: L6V5U5: U bits 0-4 and V bits 5-9 signed, L bits 10-15 unsigned: (U, V, L, 1) in float32
    words = np.ascontiguousarray(memory[:height, : 2 * width]).view("<u2").reshape(height, width)
    out = np.ones((height, width, 4), dtype=np.float32)
    out[:, :, 0] = _snorm(words & 0x1F, 5)
    out[:, :, 1] = _snorm((words >> 5) & 0x1F, 5)
    out[:, :, 2] = (words >> 10) / np.float32(63.0)
    return out


def _blocks(memory: np.ndarray, width: int, height: int, size: int) -> np.ndarray:
    """The level's 4x4 blocks, (blocks down, blocks across, size) uint8."""
    across, down = _block_count(width), _block_count(height)
    return np.ascontiguousarray(memory[:down, : across * size]).reshape(down, across, size)


def _block_count(texels: int) -> int:
    return max(1, (texels + BLOCK - 1) // BLOCK)


def _unblock(texels: np.ndarray, width: int, height: int) -> np.ndarray:
    """(down, across, 16, 4) texels of 4x4 blocks (row-major inside a block) as (height, width, 4)."""
    down, across = texels.shape[:2]
    image = texels.reshape(down, across, BLOCK, BLOCK, 4).transpose(0, 2, 1, 3, 4)
    return np.ascontiguousarray(image.reshape(down * BLOCK, across * BLOCK, 4)[:height, :width])


def _rgb565(value: np.ndarray) -> np.ndarray:
    """(..., 3) int32 R, G, B of RGB565 values, widened by bit replication."""
    v = value.astype(np.uint32)
    return np.stack(
        [widen((v >> 11) & 0x1F, 5), widen((v >> 5) & 0x3F, 6), widen(v & 0x1F, 5)], axis=-1
    ).astype(np.int32)


def _color_block(block: np.ndarray, three_colour_mode: bool) -> np.ndarray:
    """(down, across, 16, 4) uint8 texels of DXT colour blocks (down, across, 8).

    ``three_colour_mode``: DXT1, where c0 <= c1 selects 3 colours and transparent black; the colour
    blocks of DXT2-5 always hold 4 colours.
    """
    c0 = block[..., 0].astype(np.uint32) | (block[..., 1].astype(np.uint32) << 8)
    c1 = block[..., 2].astype(np.uint32) | (block[..., 3].astype(np.uint32) << 8)
    bits = np.ascontiguousarray(block[..., 4:8]).view("<u4")[..., 0]
    rgb0, rgb1 = _rgb565(c0), _rgb565(c1)
    four = (c0 > c1) if three_colour_mode else np.ones(c0.shape, dtype=bool)
    four3 = four[..., None]
    # integer thirds and halves of the widened colours, truncated as the S3TC decoders do
    c2 = np.where(four3, (2 * rgb0 + rgb1) // 3, (rgb0 + rgb1) // 2)
    c3 = np.where(four3, (rgb0 + 2 * rgb1) // 3, 0)
    palette = np.stack([rgb0, rgb1, c2, c3], axis=-2)  # (down, across, 4, 3)
    alpha = np.full(palette.shape[:-1], 255, dtype=np.int32)
    # D3D9: in DXT1's 3-colour mode (c0 <= c1) index 3 is transparent black (D3D9 "Compressed Texture
    # Resources" page; the 1-bit alpha of DXT1)
    alpha[..., 3] = np.where(four, 255, 0)
    palette = np.concatenate([palette, alpha[..., None]], axis=-1).astype(np.uint8)
    index = (bits[..., None] >> (2 * np.arange(16, dtype=np.uint32))) & 3
    return np.take_along_axis(palette, index[..., None].astype(np.intp), axis=-2)


def _decode_dxt1(memory: np.ndarray, width: int, height: int) -> np.ndarray:
    return _unblock(_color_block(_blocks(memory, width, height, 8), True), width, height)


def _decode_dxt3(memory: np.ndarray, width: int, height: int) -> np.ndarray:
    # D3D9: DXT2 samples as DXT3 (its colour is stored premultiplied; the texel is read as stored)
    blocks = _blocks(memory, width, height, 16)
    texels = _color_block(blocks[..., 8:], False)
    nibbles = np.stack([blocks[..., :8] & 0xF, blocks[..., :8] >> 4], axis=-1).reshape(*blocks.shape[:2], 16)
    texels[..., 3] = nibbles * 17
    return _unblock(texels, width, height)


def _decode_dxt5(memory: np.ndarray, width: int, height: int) -> np.ndarray:
    # D3D9: DXT4 samples as DXT5 (premultiplied colour, read as stored)
    blocks = _blocks(memory, width, height, 16)
    texels = _color_block(blocks[..., 8:], False)
    a0 = blocks[..., 0].astype(np.int32)
    a1 = blocks[..., 1].astype(np.int32)
    bits = np.zeros(blocks.shape[:2], dtype=np.uint64)
    for i in range(6):
        bits |= blocks[..., 2 + i].astype(np.uint64) << np.uint64(8 * i)
    index = ((bits[..., None] >> (3 * np.arange(16, dtype=np.uint64))) & np.uint64(7)).astype(np.int32)
    eight = (a0 > a1)[..., None]
    a0, a1 = a0[..., None], a1[..., None]
    # codes 2..7 interpolate in sevenths (a0 > a1) or 2..5 in fifths with 6 = 0 and 7 = 255, truncated
    seventh = (a0 * (8 - index) + a1 * (index - 1)) // 7
    fifth = np.where(index == 6, 0, np.where(index == 7, 255, (a0 * (6 - index) + a1 * (index - 1)) // 5))
    alpha = np.where(index == 0, a0, np.where(index == 1, a1, np.where(eight, seventh, fifth)))
    texels[..., 3] = alpha.astype(np.uint8)
    return _unblock(texels, width, height)


def _table() -> dict[int, TexelFormat]:
    formats: list[TexelFormat] = []

    def packed(fmt: int, name: str, size: int, r: Channel, g: Channel, b: Channel, a: Channel) -> None:
        decode, encode = _packed(size, r, g, b, a)
        formats.append(TexelFormat(fmt, name, size, False, False, decode, encode))

    # D3D9: memory layouts of the D3DFORMAT page (bit fields of a little-endian texel; A8R8G8B8 lies as
    # bytes B, G, R, A); X channels read 1 (texture_probe read_x8r8g8b8_alpha)
    packed(D3DFMT_A8R8G8B8, "D3DFMT_A8R8G8B8", 4, (16, 8), (8, 8), (0, 8), (24, 8))
    packed(D3DFMT_X8R8G8B8, "D3DFMT_X8R8G8B8", 4, (16, 8), (8, 8), (0, 8), None)
    packed(D3DFMT_A8B8G8R8, "D3DFMT_A8B8G8R8", 4, (0, 8), (8, 8), (16, 8), (24, 8))
    packed(D3DFMT_X8B8G8R8, "D3DFMT_X8B8G8R8", 4, (0, 8), (8, 8), (16, 8), None)
    # D3D9: 5- and 6-bit channels widen by bit replication (texture_probe read_r5g6b5_texture: 0x8410
    # draws 0x848284)
    packed(D3DFMT_R5G6B5, "D3DFMT_R5G6B5", 2, (11, 5), (5, 6), (0, 5), None)
    packed(D3DFMT_X1R5G5B5, "D3DFMT_X1R5G5B5", 2, (10, 5), (5, 5), (0, 5), None)
    packed(D3DFMT_A1R5G5B5, "D3DFMT_A1R5G5B5", 2, (10, 5), (5, 5), (0, 5), (15, 1))
    # D3D9: texture_probe read_a4r4g4b4_texture: 0x8421 draws 0x442211
    packed(D3DFMT_A4R4G4B4, "D3DFMT_A4R4G4B4", 2, (8, 4), (4, 4), (0, 4), (12, 4))
    packed(D3DFMT_X4R4G4B4, "D3DFMT_X4R4G4B4", 2, (8, 4), (4, 4), (0, 4), None)
    formats += [
        TexelFormat(D3DFMT_A8, "D3DFMT_A8", 1, False, False, _decode_a8, _encode_a8),
        TexelFormat(D3DFMT_L8, "D3DFMT_L8", 1, False, False, _decode_l8, _encode_l8),
        TexelFormat(D3DFMT_A8L8, "D3DFMT_A8L8", 2, False, False, _decode_a8l8, _encode_a8l8),
        TexelFormat(D3DFMT_L16, "D3DFMT_L16", 2, False, False, _decode_l16, _encode_l16),
        TexelFormat(D3DFMT_V8U8, "D3DFMT_V8U8", 2, False, True, _decode_v8u8),
        TexelFormat(D3DFMT_Q8W8V8U8, "D3DFMT_Q8W8V8U8", 4, False, True, _decode_q8w8v8u8),
        TexelFormat(D3DFMT_X8L8V8U8, "D3DFMT_X8L8V8U8", 4, False, True, _decode_x8l8v8u8),
        TexelFormat(D3DFMT_L6V5U5, "D3DFMT_L6V5U5", 2, False, True, _decode_l6v5u5),
        TexelFormat(D3DFMT_DXT1, "D3DFMT_DXT1", 8, True, False, _decode_dxt1),
        TexelFormat(D3DFMT_DXT2, "D3DFMT_DXT2", 16, True, False, _decode_dxt3),
        TexelFormat(D3DFMT_DXT3, "D3DFMT_DXT3", 16, True, False, _decode_dxt3),
        TexelFormat(D3DFMT_DXT4, "D3DFMT_DXT4", 16, True, False, _decode_dxt5),
        TexelFormat(D3DFMT_DXT5, "D3DFMT_DXT5", 16, True, False, _decode_dxt5),
    ]
    return {f.fmt: f for f in formats}


FORMATS: dict[int, TexelFormat] = _table()
"""Every texture format the emulator samples, by D3DFMT value."""


def texel_format(fmt: int) -> TexelFormat:
    """The format's entry; KeyError for a format textures cannot have here."""
    return FORMATS[fmt]


def _aligned(row_bytes: int) -> int:
    return (row_bytes + PITCH_ALIGNMENT - 1) // PITCH_ALIGNMENT * PITCH_ALIGNMENT


def pitch(fmt: int, width: int) -> int:
    """D3DLOCKED_RECT.Pitch of a level ``width`` texels wide: bytes per row of texels, or, for DXT, per
    row of 4x4 blocks (texture_probe dxt1_16x16_pitch_*: 8 bytes per DXT1 block, a 1x1 level one block)."""
    f = FORMATS[fmt]
    if f.block:
        return _block_count(width) * f.size
    return _aligned(width * f.size)


def level_rows(fmt: int, height: int) -> int:
    """Rows of a level's memory: its height, or its rows of 4x4 blocks for DXT."""
    return _block_count(height) if FORMATS[fmt].block else height


def level_bytes(fmt: int, width: int, height: int) -> int:
    """The bytes of one level (pitch times rows)."""
    return pitch(fmt, width) * level_rows(fmt, height)


def level_size(width: int, height: int, level: int) -> tuple[int, int]:
    """(width, height) of mip level ``level``: each halved, truncated, at least 1."""
    return max(1, width >> level), max(1, height >> level)


def chain_length(width: int, height: int) -> int:
    """Levels of a full mip chain down to 1x1 (what Levels 0 asks for)."""
    return max(width, height).bit_length()


def decode(fmt: int, memory: np.ndarray, width: int, height: int) -> np.ndarray:
    """A level's texels, (height, width, 4) R, G, B, A: uint8, int8 for the signed formats, float32 (the
    values read) for those mixing signed and unsigned channels (X8L8V8U8, L6V5U5)."""
    return FORMATS[fmt].decode(memory, width, height)


def encode(rgba: np.ndarray, fmt: int) -> np.ndarray:
    """(height, width, 4) uint8 RGBA written in ``fmt``'s memory layout: (height, pitch) uint8.

    Only the unsigned uncompressed formats encode; ValueError for the others.
    """
    encoder = FORMATS[fmt].encode
    if encoder is None:
        raise ValueError(f"{FORMATS[fmt].name} has no encoder (block-compressed or signed)")
    rgba = np.asarray(rgba)
    if rgba.ndim != 3 or rgba.shape[2] != 4 or rgba.dtype != np.uint8:
        raise ValueError(f"expected (height, width, 4) uint8 RGBA, got {rgba.shape} {rgba.dtype}")
    return encoder(rgba)
