"""Writes the small image files the D3DX texture tests and the oracle probe load (a development tool; the
files are committed).

    python tests/data/textures/make_textures.py
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from PIL import Image as PILImage

from d3d9emu.constants import (
    D3DFMT_A1R5G5B5,
    D3DFMT_A4R4G4B4,
    D3DFMT_A8,
    D3DFMT_A8L8,
    D3DFMT_A8R8G8B8,
    D3DFMT_DXT1,
    D3DFMT_DXT3,
    D3DFMT_DXT5,
    D3DFMT_L8,
    D3DFMT_R5G6B5,
    D3DFMT_R8G8B8,
    D3DFMT_X8R8G8B8,
    D3DRTYPE_CUBETEXTURE,
    D3DXIFF_DDS,
)
from d3d9emu.d3dx.image_files import Image, encode, write_dds

HERE = Path(__file__).resolve().parent


def texels(width: int, height: int, seed: int, alpha: bool = True) -> np.ndarray:
    """RGBA uint8 texels with no two neighbours alike, so point and box filtering differ."""
    rgba = np.random.default_rng(seed).integers(0, 256, (height, width, 4), dtype=np.uint8)
    if not alpha:
        rgba[..., 3] = 255
    return rgba


def dds(name: str, fmt: int, width: int, height: int, levels: int, seed: int, faces: int = 1) -> None:
    image = Image(width, height, fmt, D3DXIFF_DDS, D3DRTYPE_CUBETEXTURE if faces == 6 else 3)
    for face in range(faces):
        chain = []
        for level in range(levels):
            w, h = image.level_size(level)
            chain.append(encode(texels(w, h, seed + 10 * face + level), fmt))
        image.faces.append(chain)
    (HERE / name).write_bytes(write_dds(image))


def main() -> None:
    rgb = texels(8, 8, 1, alpha=False)[..., :3]
    PILImage.fromarray(rgb, "RGB").save(HERE / "rgb24_8x8.bmp")
    PILImage.fromarray(texels(5, 3, 2, alpha=False)[..., :3], "RGB").save(HERE / "rgb24_5x3.bmp")
    PILImage.fromarray(texels(12, 6, 3, alpha=False)[..., :3], "RGB").save(HERE / "rgb24_12x6.bmp")
    PILImage.fromarray(texels(8, 8, 4), "RGBA").save(HERE / "rgba32_8x8.bmp")
    PILImage.fromarray(rgb, "RGB").save(HERE / "rgb_8x8.png")
    PILImage.fromarray(texels(8, 8, 5), "RGBA").save(HERE / "rgba_8x8.png")
    PILImage.fromarray(texels(8, 8, 6)[..., 0], "L").save(HERE / "grey_8x8.png")
    PILImage.fromarray(texels(8, 8, 7)[..., :2], "LA").save(HERE / "greya_8x8.png")
    palette = PILImage.fromarray(texels(8, 8, 8)[..., 0] % 16, "P")
    palette.putpalette(texels(16, 1, 9)[0, :, :3].reshape(-1).tolist())
    palette.save(HERE / "pal_8x8.png")
    smooth = np.zeros((8, 8, 3), np.uint8)
    smooth[..., 0] = np.arange(8)[None, :] * 32
    smooth[..., 1] = np.arange(8)[:, None] * 32
    smooth[..., 2] = 128
    PILImage.fromarray(smooth, "RGB").save(HERE / "rgb_8x8.jpg", quality=95)
    PILImage.fromarray(rgb, "RGB").save(HERE / "rgb24_8x8.tga")
    PILImage.fromarray(texels(8, 8, 10), "RGBA").save(HERE / "rgba32_8x8.tga")
    dds("a8r8g8b8_8x8_mips.dds", D3DFMT_A8R8G8B8, 8, 8, 4, 20)
    dds("a8r8g8b8_8x8.dds", D3DFMT_A8R8G8B8, 8, 8, 1, 30)
    dds("x8r8g8b8_8x8.dds", D3DFMT_X8R8G8B8, 8, 8, 1, 40)
    dds("r8g8b8_8x8.dds", D3DFMT_R8G8B8, 8, 8, 1, 45)
    dds("r5g6b5_8x8_mips.dds", D3DFMT_R5G6B5, 8, 8, 4, 50)
    dds("a1r5g5b5_8x8.dds", D3DFMT_A1R5G5B5, 8, 8, 1, 60)
    dds("a4r4g4b4_8x8.dds", D3DFMT_A4R4G4B4, 8, 8, 1, 70)
    dds("l8_8x8.dds", D3DFMT_L8, 8, 8, 1, 80)
    dds("a8_8x8.dds", D3DFMT_A8, 8, 8, 1, 90)
    dds("a8l8_8x8.dds", D3DFMT_A8L8, 8, 8, 1, 100)
    dds("dxt1_8x8_mips.dds", D3DFMT_DXT1, 8, 8, 4, 110)
    dds("dxt3_8x8_mips.dds", D3DFMT_DXT3, 8, 8, 4, 120)
    dds("dxt5_8x8_mips.dds", D3DFMT_DXT5, 8, 8, 4, 130)
    dds("dxt1_8x8.dds", D3DFMT_DXT1, 8, 8, 1, 135)
    dds("cube_a8r8g8b8_4_mips.dds", D3DFMT_A8R8G8B8, 4, 4, 3, 140, faces=6)
    (HERE / "not_an_image.txt").write_text("this is not an image\n")


if __name__ == "__main__":
    main()
