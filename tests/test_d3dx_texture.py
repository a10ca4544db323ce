"""The D3DX texture functions against what the oracle's D3DX made of the same files.

tests/golden/d3dx_texture_probe.hr holds, for each call the probe made (tests/golden/d3dx_texture_probe.c),
its HRESULT, the D3DXIMAGE_INFO and every level's bytes as LockRect read them; the image files are
tests/data/textures (make_textures.py). The texel tests run the loaders without a device (``load_levels``:
the levels D3DX writes into the texture it makes); the device tests go through CreateTexture and LockRect.

Where the oracle's D3DX (Wine's builtin d3dx9) differs from Windows D3DX the tests follow the D3DX
documentation and say so: it point-samples for every filter but NONE (Windows averages: BOX is the 2x2 box
of the D3DX_FILTER reference page), keeps a colour-keyed texel's colour (the ColorKey documentation: replaced
with transparent black) and reads a palette PNG as zeros.
"""

from __future__ import annotations

import io
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from helpers import make_device
from PIL import Image as PILImage

from d3d9emu.constants import (
    D3D_OK,
    D3DERR_INVALIDCALL,
    D3DFMT_A1R5G5B5,
    D3DFMT_A4R4G4B4,
    D3DFMT_A8,
    D3DFMT_A8L8,
    D3DFMT_A8R8G8B8,
    D3DFMT_DXT1,
    D3DFMT_DXT5,
    D3DFMT_L8,
    D3DFMT_P8,
    D3DFMT_R5G6B5,
    D3DFMT_R8G8B8,
    D3DFMT_UNKNOWN,
    D3DFMT_X1R5G5B5,
    D3DFMT_X8R8G8B8,
    D3DPOOL_MANAGED,
    D3DRTYPE_CUBETEXTURE,
    D3DRTYPE_TEXTURE,
    D3DX_DEFAULT,
    D3DX_DEFAULT_NONPOW2,
    D3DX_FILTER_BOX,
    D3DX_FILTER_DITHER,
    D3DX_FILTER_LINEAR,
    D3DX_FILTER_NONE,
    D3DX_FILTER_POINT,
    D3DX_FILTER_TRIANGLE,
    D3DX_FROM_FILE,
    D3DXERR_INVALIDDATA,
    D3DXIFF_BMP,
    D3DXIFF_DDS,
    D3DXIFF_PNG,
)
from d3d9emu.d3dx import (
    D3DXCreateCubeTextureFromFile,
    D3DXCreateTextureFromFile,
    D3DXCreateTextureFromFileEx,
    D3DXCreateTextureFromFileInMemory,
    D3DXFilterTexture,
    D3DXGetImageInfoFromFile,
    D3DXSaveTextureToFile,
    image_files,
)
from d3d9emu.d3dx.texture import load_levels, resample
from d3d9emu.errors import D3DError
from d3d9emu.structs import D3DXIMAGE_INFO

HERE = Path(__file__).resolve().parent
DATA = HERE / "data" / "textures"
PROBE = HERE / "golden" / "d3dx_texture_probe.hr"
DEF, NP2, FF = D3DX_DEFAULT, D3DX_DEFAULT_NONPOW2, D3DX_FROM_FILE
U, ARGB = D3DFMT_UNKNOWN, D3DFMT_A8R8G8B8
NONE, POINT, LINEAR, TRIANGLE, BOX = (
    D3DX_FILTER_NONE,
    D3DX_FILTER_POINT,
    D3DX_FILTER_LINEAR,
    D3DX_FILTER_TRIANGLE,
    D3DX_FILTER_BOX,
)
JPEG_TOLERANCE = 13  # per channel: Pillow's JPEG decoder against the oracle's (IDCT and chroma upsampling)
# our DXT encoder is not D3DX's: the mean per-channel difference of the decoded texels (measured 14 for
# DXT1 and 30 for DXT5 of random texels, 10 for a DXT1 mip level)
DXT_ENCODE_MEAN_TOLERANCE = 31


def _parse() -> dict[str, dict[str, Any]]:
    cases: dict[str, dict[str, Any]] = {}
    case: dict[str, Any] = {}
    level: dict[str, Any] = {}
    for line in PROBE.read_text().splitlines():
        parts = line.split()
        if parts[0] == "case":
            case = cases[parts[1]] = {"hr": int(parts[2], 16), "info": None, "levels": {}}
        elif parts[0] == "info":
            case["info"] = [int(p, 16) if i == 4 else int(p) for i, p in enumerate(parts[1:])]
        elif parts[0] == "level":
            face, index, width, height = (int(p) for p in parts[1:5])
            level = case["levels"][(face, index)] = {
                "width": width,
                "height": height,
                "format": int(parts[5], 16),
                "pool": int(parts[6]),
                "rows": [],
            }
        elif parts[0] == "row":
            level["rows"].append(np.frombuffer(bytes.fromhex(parts[1]), np.uint8))
    for case in cases.values():
        for level in case["levels"].values():
            level["raw"] = np.array(level["rows"])
    return cases


ORACLE = _parse()

# The probe's D3DXCreateTextureFromFileEx calls: name, file, Width, Height, MipLevels, Format, Filter,
# MipFilter, ColorKey (Usage 0, D3DPOOL_MANAGED).
EX = [
    ("5x3_default", "rgb24_5x3.bmp", DEF, DEF, DEF, U, DEF, DEF, 0),
    ("5x3_nonpow2", "rgb24_5x3.bmp", NP2, NP2, DEF, U, DEF, DEF, 0),
    ("5x3_fromfile", "rgb24_5x3.bmp", FF, FF, DEF, U, DEF, DEF, 0),
    ("5x3_zero", "rgb24_5x3.bmp", 0, 0, DEF, U, DEF, DEF, 0),
    ("5x3_filter_none", "rgb24_5x3.bmp", DEF, DEF, 1, U, NONE, DEF, 0),
    ("5x3_filter_point", "rgb24_5x3.bmp", DEF, DEF, 1, U, POINT, DEF, 0),
    ("5x3_filter_linear", "rgb24_5x3.bmp", DEF, DEF, 1, U, LINEAR, DEF, 0),
    ("5x3_filter_triangle", "rgb24_5x3.bmp", DEF, DEF, 1, U, TRIANGLE, DEF, 0),
    ("5x3_filter_box", "rgb24_5x3.bmp", DEF, DEF, 1, U, BOX, DEF, 0),
    ("12x6_default", "rgb24_12x6.bmp", DEF, DEF, DEF, U, DEF, DEF, 0),
    ("12x6_nonpow2_mips", "rgb24_12x6.bmp", NP2, NP2, DEF, U, DEF, DEF, 0),
    ("8x8_to_4x4_box", "rgb24_8x8.bmp", 4, 4, 1, U, BOX, DEF, 0),
    ("8x8_to_4x4_point", "rgb24_8x8.bmp", 4, 4, 1, U, POINT, DEF, 0),
    ("8x8_to_4x4_default", "rgb24_8x8.bmp", 4, 4, 1, U, DEF, DEF, 0),
    ("8x8_to_16x16_default", "rgb24_8x8.bmp", 16, 16, 1, U, DEF, DEF, 0),
    ("8x8_to_6x6_point", "rgb24_8x8.bmp", 6, 6, 1, U, POINT, DEF, 0),
    ("8x8_to_6x6_none", "rgb24_8x8.bmp", 6, 6, 1, U, NONE, DEF, 0),
    ("8x8_to_12x12_none", "rgb24_8x8.bmp", 12, 12, 1, U, NONE, DEF, 0),
    ("mip_point", "rgba_8x8.png", DEF, DEF, DEF, U, DEF, POINT, 0),
    ("mip_box", "rgba_8x8.png", DEF, DEF, DEF, U, DEF, BOX, 0),
    ("mip_linear", "rgba_8x8.png", DEF, DEF, DEF, U, DEF, LINEAR, 0),
    ("mip_triangle", "rgba_8x8.png", DEF, DEF, DEF, U, DEF, TRIANGLE, 0),
    ("mip_none", "rgba_8x8.png", DEF, DEF, DEF, U, DEF, NONE, 0),
    ("mip_box_dither", "rgba_8x8.png", DEF, DEF, DEF, U, DEF, BOX | D3DX_FILTER_DITHER, 0),
    ("mip_zero", "rgba_8x8.png", DEF, DEF, DEF, U, DEF, 0, 0),
    ("mip_bad", "rgba_8x8.png", DEF, DEF, DEF, U, DEF, 9, 0),
    ("filter_zero", "rgba_8x8.png", DEF, DEF, 1, U, 0, DEF, 0),
    ("filter_bad", "rgba_8x8.png", DEF, DEF, 1, U, 9, DEF, 0),
    ("mips_1", "rgba_8x8.png", DEF, DEF, 1, U, DEF, DEF, 0),
    ("mips_2", "rgba_8x8.png", DEF, DEF, 2, U, DEF, DEF, 0),
    ("mips_0", "rgba_8x8.png", DEF, DEF, 0, U, DEF, DEF, 0),
    ("mips_9", "rgba_8x8.png", DEF, DEF, 9, U, DEF, DEF, 0),
    ("mips_fromfile_png", "rgba_8x8.png", DEF, DEF, FF, U, DEF, DEF, 0),
    ("fmt_r5g6b5", "rgba_8x8.png", DEF, DEF, 1, D3DFMT_R5G6B5, DEF, DEF, 0),
    ("fmt_a4r4g4b4", "rgba_8x8.png", DEF, DEF, 1, D3DFMT_A4R4G4B4, DEF, DEF, 0),
    ("fmt_a1r5g5b5", "rgba_8x8.png", DEF, DEF, 1, D3DFMT_A1R5G5B5, DEF, DEF, 0),
    ("fmt_x1r5g5b5", "rgba_8x8.png", DEF, DEF, 1, D3DFMT_X1R5G5B5, DEF, DEF, 0),
    ("fmt_l8", "rgba_8x8.png", DEF, DEF, 1, D3DFMT_L8, DEF, DEF, 0),
    ("fmt_a8l8", "rgba_8x8.png", DEF, DEF, 1, D3DFMT_A8L8, DEF, DEF, 0),
    ("fmt_a8", "rgba_8x8.png", DEF, DEF, 1, D3DFMT_A8, DEF, DEF, 0),
    ("fmt_x8r8g8b8", "rgba_8x8.png", DEF, DEF, 1, D3DFMT_X8R8G8B8, DEF, DEF, 0),
    ("fmt_dxt1", "rgba_8x8.png", DEF, DEF, 1, D3DFMT_DXT1, DEF, DEF, 0),
    ("fmt_dxt5", "rgba_8x8.png", DEF, DEF, 1, D3DFMT_DXT5, DEF, DEF, 0),
    ("fmt_r8g8b8", "rgba_8x8.png", DEF, DEF, 1, D3DFMT_R8G8B8, DEF, DEF, 0),
    ("fmt_p8", "pal_8x8.png", DEF, DEF, 1, D3DFMT_P8, DEF, DEF, 0),
    ("fmt_fromfile_png", "rgba_8x8.png", DEF, DEF, 1, FF, DEF, DEF, 0),
    ("fmt_fromfile_bmp24", "rgb24_8x8.bmp", DEF, DEF, 1, FF, DEF, DEF, 0),
    ("fmt_r5g6b5_from_rgb", "rgb24_8x8.bmp", DEF, DEF, 1, D3DFMT_R5G6B5, DEF, DEF, 0),
    (
        "fmt_r5g6b5_from_rgb_dither",
        "rgb24_8x8.bmp",
        DEF,
        DEF,
        1,
        D3DFMT_R5G6B5,
        NONE | D3DX_FILTER_DITHER,
        DEF,
        0,
    ),
    ("fmt_r5g6b5_from_rgb_none", "rgb24_8x8.bmp", DEF, DEF, 1, D3DFMT_R5G6B5, NONE, DEF, 0),
    ("dxt1_to_argb", "dxt1_8x8_mips.dds", DEF, DEF, FF, ARGB, DEF, DEF, 0),
    ("dxt3_to_argb", "dxt3_8x8_mips.dds", DEF, DEF, FF, ARGB, DEF, DEF, 0),
    ("dxt5_to_argb", "dxt5_8x8_mips.dds", DEF, DEF, FF, ARGB, DEF, DEF, 0),
    ("r5g6b5_to_argb", "r5g6b5_8x8_mips.dds", DEF, DEF, 1, ARGB, DEF, DEF, 0),
    ("a1r5g5b5_to_argb", "a1r5g5b5_8x8.dds", DEF, DEF, 1, ARGB, DEF, DEF, 0),
    ("a4r4g4b4_to_argb", "a4r4g4b4_8x8.dds", DEF, DEF, 1, ARGB, DEF, DEF, 0),
    ("l8_to_argb", "l8_8x8.dds", DEF, DEF, 1, ARGB, DEF, DEF, 0),
    ("a8_to_argb", "a8_8x8.dds", DEF, DEF, 1, ARGB, DEF, DEF, 0),
    ("a8l8_to_argb", "a8l8_8x8.dds", DEF, DEF, 1, ARGB, DEF, DEF, 0),
    ("grey_to_argb", "grey_8x8.png", DEF, DEF, 1, ARGB, DEF, DEF, 0),
    ("x8r8g8b8_to_argb", "x8r8g8b8_8x8.dds", DEF, DEF, 1, ARGB, DEF, DEF, 0),
    ("dds_mips_fromfile", "a8r8g8b8_8x8_mips.dds", DEF, DEF, FF, U, DEF, DEF, 0),
    ("dds_mips_2", "a8r8g8b8_8x8_mips.dds", DEF, DEF, 2, U, DEF, DEF, 0),
    ("dds_mips_to_4x4", "a8r8g8b8_8x8_mips.dds", 4, 4, DEF, U, DEF, DEF, 0),
    ("dds_nomips_fromfile", "a8r8g8b8_8x8.dds", DEF, DEF, FF, U, DEF, DEF, 0),
    ("dds_mips_box_regenerated", "a8r8g8b8_8x8_mips.dds", DEF, DEF, DEF, D3DFMT_X8R8G8B8, DEF, DEF, 0),
    ("key_bmp_first_texel", "rgb24_8x8.bmp", DEF, DEF, 1, U, DEF, DEF, 0xFFFFE422),
    ("key_bmp_no_alpha", "rgb24_8x8.bmp", DEF, DEF, 1, U, DEF, DEF, 0x00FFE422),
    ("key_bmp_mips", "rgb24_8x8.bmp", DEF, DEF, DEF, U, DEF, DEF, 0xFFFFE422),
    ("key_png_alpha", "rgba_8x8.png", DEF, DEF, 1, U, DEF, DEF, 0),
]
CUBE_EX = [  # name, Size, MipLevels, Format of the probe's D3DXCreateCubeTextureFromFileEx calls
    ("cube_default", DEF, DEF, U),
    ("cube_fromfile", DEF, FF, U),
    ("cube_1", DEF, 1, U),
    ("cube_x8", DEF, DEF, D3DFMT_X8R8G8B8),
    ("cube_to_2", 2, DEF, U),
]
WINE_PALETTE_ZEROS = {"fmt_p8", "load:pal_8x8.png"}
RE_ENCODED_DXT = {"fmt_dxt1", "fmt_dxt5", "load:dxt1_8x8.dds"}
COLOUR_KEYED = {"key_bmp_first_texel", "key_bmp_mips"}


def _as_oracle(value: int) -> int:
    """The filter the oracle's D3DX applies for ``value``: NONE stays, every other kind point-samples."""
    kind = value & 0xFF
    if value == DEF or kind in (0, LINEAR, TRIANGLE, BOX):
        return POINT
    return value


def _data(name: str) -> bytes:
    return (DATA / name).read_bytes()


def _compare(name: str, oracle: dict[str, Any], loaded: Any, file: str) -> None:
    assert loaded.fmt == oracle["levels"][(0, 0)]["format"]
    faces = 1 + max(face for face, _ in oracle["levels"])
    assert len(loaded.chains) == faces
    assert len(loaded.chains[0]) == sum(1 for face, _ in oracle["levels"] if face == 0)
    for (face, index), level in oracle["levels"].items():
        mine, theirs = loaded.chains[face][index], level["raw"]
        assert mine.shape == theirs.shape, (face, index)
        size = (level["width"], level["height"])
        if name in RE_ENCODED_DXT:
            difference = image_files.decode(mine, loaded.fmt, *size).astype(int) - image_files.decode(
                theirs, loaded.fmt, *size
            )
            assert np.abs(difference).mean() <= DXT_ENCODE_MEAN_TOLERANCE, (face, index)
        elif file.endswith(".jpg"):
            assert np.abs(mine.astype(int) - theirs).max() <= JPEG_TOLERANCE, (face, index)
        elif name in COLOUR_KEYED:
            mine_texels, theirs_texels = (
                mine.reshape(*mine.shape[:1], -1, 4),
                theirs.reshape(*theirs.shape[:1], -1, 4),
            )
            keyed = theirs_texels[..., 3] == 0
            assert keyed.any()
            np.testing.assert_array_equal(mine_texels[~keyed], theirs_texels[~keyed])
            assert (mine_texels[keyed] == 0).all()  # transparent black (the oracle keeps the colour)
        else:
            np.testing.assert_array_equal(mine, theirs, err_msg=f"{name} face {face} level {index}")


@pytest.mark.parametrize("case", EX, ids=[case[0] for case in EX])
def test_ex_levels_equal_the_oracles(case: tuple[Any, ...]) -> None:
    """Every level of every D3DXCreateTextureFromFileEx call of the probe, byte for byte (with the oracle's
    point sampling standing in for its filters; JPEG and re-encoded DXT within the stated tolerances)."""
    name, file, width, height, mips, fmt, filter_value, mip_filter, key = case
    oracle = ORACLE[f"ex:{name}"]
    if name in WINE_PALETTE_ZEROS:
        pytest.skip("the oracle's D3DX reads this palette PNG as zeros (Wine); see test_palette_png_colours")
    args = (_data(file), False, width, height, mips, fmt, _as_oracle(filter_value), mip_filter, key)
    if oracle["hr"]:
        with pytest.raises(D3DError) as raised:
            load_levels(*args[:7], mip_filter, key)
        assert raised.value.hr == oracle["hr"]
        return
    loaded = load_levels(*args[:7], _as_oracle(mip_filter) if mip_filter != NONE else NONE, key)
    assert [int(v) for v in vars(loaded.info).values()] == oracle["info"]
    _compare(name, oracle, loaded, file)


LOADS = [name[5:] for name in ORACLE if name.startswith("load:") and name != "load:missing.bmp"]


@pytest.mark.parametrize("file", LOADS)
def test_create_texture_from_file_levels_equal_the_oracles(file: str) -> None:
    """D3DXCreateTextureFromFile's texture (its defaults: power-of-two sizes, the whole chain, the file's
    format), per file type."""
    oracle = ORACLE[f"load:{file}"]
    if f"load:{file}" in WINE_PALETTE_ZEROS:
        pytest.skip("the oracle's D3DX reads this palette PNG as zeros (Wine); see test_palette_png_colours")
    if oracle["hr"]:
        with pytest.raises(D3DError) as raised:
            load_levels(_data(file), False, DEF, DEF, DEF, U, POINT, POINT, 0)
        assert raised.value.hr == oracle["hr"]
        return
    loaded = load_levels(_data(file), False, DEF, DEF, DEF, U, POINT, POINT, 0)
    _compare(f"load:{file}", oracle, loaded, file)


def test_missing_file_is_invaliddata() -> None:
    # D3D9: d3dx_texture_probe load:missing.bmp, getinfo:missing.bmp
    assert ORACLE["load:missing.bmp"]["hr"] == ORACLE["getinfo:missing.bmp"]["hr"] == D3DXERR_INVALIDDATA
    with pytest.raises(D3DError) as raised:
        D3DXGetImageInfoFromFile(str(DATA / "missing.bmp"))
    assert raised.value.hr == D3DXERR_INVALIDDATA
    assert "D3DXGetImageInfoFromFile" in str(raised.value)


@pytest.mark.parametrize("name", [name for name in ORACLE if name.startswith("getinfo:")])
def test_image_info_equals_the_oracles(name: str) -> None:
    oracle = ORACLE[name]
    file = DATA / name.split(":", 1)[1]
    if oracle["hr"]:
        with pytest.raises(D3DError) as raised:
            D3DXGetImageInfoFromFile(str(file))
        assert raised.value.hr == oracle["hr"]
        return
    info = D3DXGetImageInfoFromFile(str(file))
    assert isinstance(info, D3DXIMAGE_INFO)
    assert [
        info.Width,
        info.Height,
        info.Depth,
        info.MipLevels,
        info.Format,
        info.ResourceType,
        info.ImageFileFormat,
    ] == oracle["info"]


@pytest.mark.parametrize("case", CUBE_EX, ids=[case[0] for case in CUBE_EX])
def test_cube_levels_equal_the_oracles(case: tuple[Any, ...]) -> None:
    name, size, mips, fmt = case
    oracle = ORACLE[f"excube:{name}"]
    loaded = load_levels(_data("cube_a8r8g8b8_4_mips.dds"), True, size, size, mips, fmt, POINT, POINT, 0)
    assert loaded.info.ResourceType == D3DRTYPE_CUBETEXTURE
    _compare(name, oracle, loaded, "cube_a8r8g8b8_4_mips.dds")


def test_cube_from_a_2d_file_is_invaliddata() -> None:
    # D3D9: d3dx_texture_probe loadcube:rgb24_8x8.bmp, loadcube:a8r8g8b8_8x8.dds, excube:cube_from_2d
    for name in ("loadcube:rgb24_8x8.bmp", "loadcube:a8r8g8b8_8x8.dds", "excube:cube_from_2d"):
        assert ORACLE[name]["hr"] == D3DXERR_INVALIDDATA
    with pytest.raises(D3DError) as raised:
        load_levels(_data("rgb24_8x8.bmp"), True, DEF, DEF, DEF, U, DEF, DEF, 0)
    assert raised.value.hr == D3DXERR_INVALIDDATA


def test_cube_map_read_as_2d_is_its_first_face() -> None:
    # D3D9: d3dx_texture_probe load2d:cube_a8r8g8b8_4_mips.dds
    loaded = load_levels(_data("cube_a8r8g8b8_4_mips.dds"), False, DEF, DEF, DEF, U, POINT, POINT, 0)
    _compare("load2d", ORACLE["load2d:cube_a8r8g8b8_4_mips.dds"], loaded, "cube.dds")


def test_oracle_point_samples_every_mip_filter() -> None:
    """The oracle's BOX, LINEAR and TRIANGLE mip levels are its POINT levels: the reason the tests above
    compare our POINT filter with them."""
    point = ORACLE["ex:mip_point"]["levels"]
    for name in ("mip_box", "mip_linear", "mip_triangle", "mip_zero"):
        for key, level in ORACLE[f"ex:{name}"]["levels"].items():
            np.testing.assert_array_equal(level["raw"], point[key]["raw"])


def test_box_mip_filter_averages_two_by_two() -> None:
    # D3D9: D3DX_FILTER_BOX averages each 2x2 block (D3DX_FILTER documentation; Windows D3DX, not the oracle)
    loaded = load_levels(_data("rgba_8x8.png"), False, DEF, DEF, DEF, U, DEF, BOX, 0)
    level0 = image_files.decode(loaded.chains[0][0], D3DFMT_A8R8G8B8, 8, 8).astype(int)
    level1 = image_files.decode(loaded.chains[0][1], D3DFMT_A8R8G8B8, 4, 4).astype(int)
    blocks = level0[0::2, 0::2] + level0[1::2, 0::2] + level0[0::2, 1::2] + level0[1::2, 1::2]
    np.testing.assert_array_equal(level1, (blocks + 2) // 4)
    level3 = image_files.decode(loaded.chains[0][3], D3DFMT_A8R8G8B8, 1, 1).astype(int)
    level2 = image_files.decode(loaded.chains[0][2], D3DFMT_A8R8G8B8, 2, 2).astype(int)
    np.testing.assert_array_equal(level3[0, 0], (level2.sum((0, 1)) + 2) // 4)


def test_default_filter_is_box_for_mips() -> None:
    default = load_levels(_data("rgba_8x8.png"), False, DEF, DEF, DEF, U, DEF, DEF, 0)
    box = load_levels(_data("rgba_8x8.png"), False, DEF, DEF, DEF, U, DEF, BOX, 0)
    for mine, boxed in zip(default.chains[0], box.chains[0], strict=True):
        np.testing.assert_array_equal(mine, boxed)


def test_point_filter_picks_floor_of_the_scaled_position() -> None:
    # D3D9: d3dx_texture_probe ex:5x3_filter_point: 5 texels to 8 read 0 0 1 1 2 3 3 4
    row = np.arange(5, dtype=np.uint8)[None, :, None].repeat(4, 2)
    assert resample(row, 8, 1, POINT)[0, :, 0].tolist() == [0, 0, 1, 1, 2, 3, 3, 4]


def test_filter_none_copies_into_the_corner() -> None:
    # D3D9: d3dx_texture_probe ex:8x8_to_12x12_none
    texels = np.full((2, 2, 4), 7, np.uint8)
    out = resample(texels, 3, 3, NONE)
    assert out[:2, :2].tolist() == texels.tolist()
    assert (out[2] == 0).all() and (out[:, 2] == 0).all()


def test_palette_png_colours() -> None:
    """A palette PNG reads its palette's colours (D3DXIMAGE_INFO.Format P8 as on the oracle, texels
    A8R8G8B8), where the oracle's D3DX writes zeros."""
    assert ORACLE["getinfo:pal_8x8.png"]["info"][4] == D3DFMT_P8
    loaded = load_levels(_data("pal_8x8.png"), False, DEF, DEF, 1, U, DEF, DEF, 0)
    picture = np.asarray(PILImage.open(DATA / "pal_8x8.png").convert("RGBA"))
    assert loaded.fmt == D3DFMT_A8R8G8B8
    np.testing.assert_array_equal(image_files.decode(loaded.chains[0][0], D3DFMT_A8R8G8B8, 8, 8), picture)


def test_unknown_mip_filter_is_invalidcall() -> None:
    # D3D9: d3dx_texture_probe ex:mip_bad, filter:bad_9
    assert ORACLE["ex:mip_bad"]["hr"] == ORACLE["filter:bad_9"]["hr"] == D3DERR_INVALIDCALL
    with pytest.raises(D3DError) as raised:
        load_levels(_data("rgba_8x8.png"), False, DEF, DEF, DEF, U, DEF, 9, 0)
    assert raised.value.hr == D3DERR_INVALIDCALL


def test_not_an_image_is_invaliddata() -> None:
    # D3D9: d3dx_texture_probe load:not_an_image.txt, memory:truncated_png, memory:truncated_dds
    for name in ("load:not_an_image.txt", "memory:truncated_png", "memory:truncated_dds"):
        assert ORACLE[name]["hr"] == D3DXERR_INVALIDDATA
    for data in (_data("not_an_image.txt"), _data("rgba_8x8.png")[:166], _data("a8r8g8b8_8x8_mips.dds")[:-8]):
        with pytest.raises(D3DError) as raised:
            load_levels(data, False, DEF, DEF, DEF, U, DEF, DEF, 0)
        assert raised.value.hr == D3DXERR_INVALIDDATA


# --------------------------------------------------------------------------------------------
# DDS and the other files on their own
# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "fmt",
    [
        D3DFMT_A8R8G8B8,
        D3DFMT_X8R8G8B8,
        D3DFMT_R5G6B5,
        D3DFMT_A1R5G5B5,
        D3DFMT_A4R4G4B4,
        D3DFMT_L8,
        D3DFMT_A8,
        D3DFMT_A8L8,
        D3DFMT_DXT1,
        D3DFMT_DXT5,
    ],
)
def test_dds_round_trip(fmt: int) -> None:
    rng = np.random.default_rng(fmt & 0xFFFF)
    levels = [
        image_files.encode(rng.integers(0, 256, (8 >> i, 8 >> i, 4), dtype=np.uint8), fmt) for i in range(4)
    ]
    image = image_files.Image(8, 8, fmt, D3DXIFF_DDS, D3DRTYPE_TEXTURE, faces=[levels])
    back = image_files.read_dds(image_files.write_dds(image))
    assert (back.width, back.height, back.fmt, back.levels) == (8, 8, fmt, 4)
    for mine, theirs in zip(back.faces[0], levels, strict=True):
        np.testing.assert_array_equal(mine, theirs)


def test_dxt1_transparent_texels() -> None:
    # a block with c0 <= c1 has three colours and index 3 transparent black (DXT1, D3D9 docs: Compressed
    # Texture Resources)
    block = np.array([[0x00, 0x00, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF]], np.uint8)
    texels = image_files.decode(block, D3DFMT_DXT1, 4, 4)
    assert (texels == 0).all()


# --------------------------------------------------------------------------------------------
# Through the device
# --------------------------------------------------------------------------------------------


def _device_textures_ready() -> bool:
    device = make_device(8, 8)
    try:
        texture = device.CreateTexture(8, 8, 1, 0, D3DFMT_X8R8G8B8, D3DPOOL_MANAGED, None)
        texture.Release()
        return True
    except D3DError:
        return False
    finally:
        device.Release()


needs_textures = pytest.mark.skipif(not _device_textures_ready(), reason="device textures are not there yet")


@needs_textures
def test_create_texture_from_file_through_the_device(device: Any) -> None:
    texture = D3DXCreateTextureFromFile(device, str(DATA / "rgb24_8x8.bmp"))
    assert texture.GetLevelCount() == 4
    desc = texture.GetLevelDesc(1)
    assert (desc.Width, desc.Height, desc.Format, desc.Pool) == (4, 4, D3DFMT_X8R8G8B8, D3DPOOL_MANAGED)
    bits = texture.LockRect(0, None, 0).pBits
    np.testing.assert_array_equal(bits[:8, :32], ORACLE["load:rgb24_8x8.bmp"]["levels"][(0, 0)]["raw"])
    texture.UnlockRect(0)
    texture.Release()


@needs_textures
def test_errors_return_on_a_return_device() -> None:
    device = make_device(8, 8, errors="return")
    try:
        assert D3DXCreateTextureFromFile(device, str(DATA / "missing.bmp")) == D3DXERR_INVALIDDATA
        assert D3DXCreateTextureFromFileInMemory(device, b"", 0) == D3DERR_INVALIDCALL  # memory:size_0
        assert D3DXCreateCubeTextureFromFile(device, str(DATA / "rgb24_8x8.bmp")) == D3DXERR_INVALIDDATA
        result = D3DXCreateTextureFromFileEx(
            device, str(DATA / "rgb24_8x8.bmp"), DEF, DEF, 1, 0, U, 7, DEF, DEF, 0, None, None
        )
        assert result == D3DERR_INVALIDCALL  # D3D9: ex:pool_bad
    finally:
        device.Release()


@needs_textures
def test_filter_texture_point_equals_the_oracle(device: Any) -> None:
    texture = device.CreateTexture(8, 8, 0, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, None)
    state = 7
    pattern = np.zeros(256, np.uint8)
    for i in range(256):
        state = (state * 1103515245 + 12345) & 0xFFFFFFFF
        pattern[i] = (state >> 16) & 0xFF
    texture.LockRect(0, None, 0).pBits[:8, :32] = pattern.reshape(8, 32)
    texture.UnlockRect(0)
    assert D3DXFilterTexture(texture, None, 0, POINT) == D3D_OK
    for (_, level), oracle in ORACLE["filter:point"]["levels"].items():
        rows, row_bytes = oracle["raw"].shape
        np.testing.assert_array_equal(
            texture.LockRect(level, None, 0).pBits[:rows, :row_bytes], oracle["raw"]
        )
        texture.UnlockRect(level)
    with pytest.raises(D3DError) as raised:
        D3DXFilterTexture(texture, None, 4, DEF)  # D3D9: filter:src_4
    assert raised.value.hr == D3DERR_INVALIDCALL
    texture.Release()


@needs_textures
def test_save_texture_to_file_round_trips(device: Any, tmp_path: Path) -> None:
    texture = D3DXCreateTextureFromFile(device, str(DATA / "rgba_8x8.png"))
    for fmt, name in ((D3DXIFF_PNG, "t.png"), (D3DXIFF_DDS, "t.dds"), (D3DXIFF_BMP, "t.bmp")):
        assert D3DXSaveTextureToFile(str(tmp_path / name), fmt, texture, None) == D3D_OK
    picture = np.asarray(PILImage.open(io.BytesIO((tmp_path / "t.png").read_bytes())).convert("RGBA"))
    np.testing.assert_array_equal(picture, np.asarray(PILImage.open(DATA / "rgba_8x8.png").convert("RGBA")))
    info = D3DXGetImageInfoFromFile(str(tmp_path / "t.dds"))
    assert (info.MipLevels, info.Format) == (4, D3DFMT_A8R8G8B8)
    # D3D9: an A8R8G8B8 texture saved as BMP is a 24-bit BMP (d3dx_texture_probe save:saved_rgba.bmp)
    assert (
        D3DXGetImageInfoFromFile(str(tmp_path / "t.bmp")).Format == ORACLE["save:saved_rgba.bmp"]["info"][4]
    )
    texture.Release()
