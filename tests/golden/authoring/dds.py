"""A tiny DDS writer for the texture files the golden scenes load (``texfile``): A8R8G8B8 and DXT1/3/5
2D textures with their mip levels, and A8R8G8B8 cube maps; block data is given, not encoded."""

from __future__ import annotations

import struct
from collections.abc import Sequence
from pathlib import Path

import numpy as np

DDSD_CAPS, DDSD_HEIGHT, DDSD_WIDTH, DDSD_PITCH = 0x1, 0x2, 0x4, 0x8
DDSD_PIXELFORMAT, DDSD_MIPMAPCOUNT, DDSD_LINEARSIZE = 0x1000, 0x20000, 0x80000
DDPF_ALPHAPIXELS, DDPF_FOURCC, DDPF_RGB = 0x1, 0x4, 0x40
DDSCAPS_COMPLEX, DDSCAPS_TEXTURE, DDSCAPS_MIPMAP = 0x8, 0x1000, 0x400000
DDSCAPS2_CUBEMAP_ALLFACES = 0x200 | 0xFC00


def write_dds(path: Path, width: int, height: int, levels: Sequence[bytes], fourcc: bytes | None = None,
              cube: bool = False) -> None:
    """Writes the DDS file: ``levels`` the bytes of each mip level (of every face in order +X -X +Y -Y +Z
    -Z for a cube, all levels of a face before the next face); ``fourcc`` DXT1/3/5 or None for A8R8G8B8."""
    flags = DDSD_CAPS | DDSD_HEIGHT | DDSD_WIDTH | DDSD_PIXELFORMAT
    mips = len(levels) // (6 if cube else 1)
    if mips > 1:
        flags |= DDSD_MIPMAPCOUNT
    if fourcc is None:
        flags |= DDSD_PITCH
        pitch = 4 * width
        pixel_format = struct.pack("<II4sIIIII", 32, DDPF_RGB | DDPF_ALPHAPIXELS, b"\0\0\0\0", 32,
                                   0x00FF0000, 0x0000FF00, 0x000000FF, 0xFF000000)
    else:
        flags |= DDSD_LINEARSIZE
        pitch = len(levels[0])
        pixel_format = struct.pack("<II4sIIIII", 32, DDPF_FOURCC, fourcc, 0, 0, 0, 0, 0)
    caps = DDSCAPS_TEXTURE | (DDSCAPS_COMPLEX | DDSCAPS_MIPMAP if mips > 1 else 0)
    caps |= DDSCAPS_COMPLEX if cube else 0
    header = struct.pack("<IIIIIII", 124, flags, height, width, pitch, 0, mips) + bytes(44) + pixel_format
    header += struct.pack("<IIIII", caps, DDSCAPS2_CUBEMAP_ALLFACES if cube else 0, 0, 0, 0)
    assert len(header) == 124
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(b"DDS " + header + b"".join(levels))


def argb_bytes(texels: np.ndarray) -> bytes:
    """(h, w) D3DCOLORs as A8R8G8B8 memory (B, G, R, A bytes)."""
    return np.ascontiguousarray(texels, dtype="<u4").tobytes()


def rgb565(r: int, g: int, b: int) -> int:
    """A 5:6:5 colour of 5-, 6- and 5-bit channels."""
    return (r << 11) | (g << 5) | b


def colour_block(c0: int, c1: int, indices: Sequence[Sequence[int]]) -> bytes:
    """A DXT1 colour block: two 5:6:5 endpoints and a 4x4 grid of 2-bit indices (rows top to bottom)."""
    bits = 0
    for i, index in enumerate(v for row in indices for v in row):
        bits |= index << (2 * i)
    return struct.pack("<HHI", c0, c1, bits)


def explicit_alpha_block(alphas: Sequence[Sequence[int]]) -> bytes:
    """A DXT3 alpha block: 4-bit alphas of a 4x4 grid."""
    bits = 0
    for i, a in enumerate(v for row in alphas for v in row):
        bits |= a << (4 * i)
    return struct.pack("<Q", bits)


def interpolated_alpha_block(a0: int, a1: int, indices: Sequence[Sequence[int]]) -> bytes:
    """A DXT5 alpha block: two 8-bit endpoints and a 4x4 grid of 3-bit indices."""
    bits = 0
    for i, index in enumerate(v for row in indices for v in row):
        bits |= index << (3 * i)
    return struct.pack("<BB", a0, a1) + bits.to_bytes(6, "little")
