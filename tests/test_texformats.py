"""Texel formats: every D3DFMT of d3d9emu.texformats decodes hand-written bytes into hand-computed RGBA,
the DXT blocks included, and the unsigned uncompressed ones encode back.

Values that real D3D9 showed on the oracle (tests/golden/texture_probe.c draws 1x1 textures with
SELECTARG1(TEXTURE) and reads the pixel back) are checked against texture_probe.hr directly.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from d3d9emu import texformats
from d3d9emu.constants import (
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
    D3DFMT_L16,
    D3DFMT_Q8W8V8U8,
    D3DFMT_R5G6B5,
    D3DFMT_V8U8,
    D3DFMT_X1R5G5B5,
    D3DFMT_X4R4G4B4,
    D3DFMT_X8B8G8R8,
    D3DFMT_X8R8G8B8,
)

PROBE = dict(
    line.split() for line in (Path(__file__).parent / "golden" / "texture_probe.hr").read_text().splitlines()
)


def oracle(check: str) -> int:
    return int(PROBE[check], 16)


def level(fmt: int, data: list[int], width: int, height: int = 1) -> np.ndarray:
    """A level of ``fmt`` whose rows start with ``data`` (bytes in memory order), padded to the pitch."""
    rows = texformats.level_rows(fmt, height)
    memory = np.zeros((rows, texformats.pitch(fmt, width)), dtype=np.uint8)
    flat = np.array(data, dtype=np.uint8).reshape(rows, -1)
    memory[:, : flat.shape[1]] = flat
    return memory


def texel(fmt: int, data: list[int]) -> list[int]:
    """The one texel of a 1x1 level holding ``data``."""
    return texformats.decode(fmt, level(fmt, data, 1), 1, 1)[0, 0].tolist()


def drawn(check: str) -> list[int]:
    """The X8R8G8B8 pixel a probe check drew, as [r, g, b]."""
    value = oracle(check)
    return [(value >> 16) & 0xFF, (value >> 8) & 0xFF, value & 0xFF]


# --- the table ---------------------------------------------------------------------------------------
def test_table_sizes() -> None:
    sizes = {f.name: (f.size, f.block, f.signed) for f in texformats.FORMATS.values()}
    assert sizes == {
        "D3DFMT_A8R8G8B8": (4, False, False),
        "D3DFMT_X8R8G8B8": (4, False, False),
        "D3DFMT_A8B8G8R8": (4, False, False),
        "D3DFMT_X8B8G8R8": (4, False, False),
        "D3DFMT_R5G6B5": (2, False, False),
        "D3DFMT_X1R5G5B5": (2, False, False),
        "D3DFMT_A1R5G5B5": (2, False, False),
        "D3DFMT_A4R4G4B4": (2, False, False),
        "D3DFMT_X4R4G4B4": (2, False, False),
        "D3DFMT_A8": (1, False, False),
        "D3DFMT_L8": (1, False, False),
        "D3DFMT_A8L8": (2, False, False),
        "D3DFMT_L16": (2, False, False),
        "D3DFMT_V8U8": (2, False, True),
        "D3DFMT_Q8W8V8U8": (4, False, True),
        "D3DFMT_X8L8V8U8": (4, False, True),
        "D3DFMT_L6V5U5": (2, False, True),
        "D3DFMT_DXT1": (8, True, False),
        "D3DFMT_DXT2": (16, True, False),
        "D3DFMT_DXT3": (16, True, False),
        "D3DFMT_DXT4": (16, True, False),
        "D3DFMT_DXT5": (16, True, False),
    }


def test_every_format_the_probe_creates_is_in_the_table_or_rejected_by_the_oracle() -> None:
    """The probe's fmt_* checks: each format D3D9 creates that a stage can sample as colour is in the
    table; the ones the oracle rejects are not."""
    assert oracle("fmt_r8g8b8") != 0 and oracle("fmt_p8") != 0
    for name in (
        "a8r8g8b8",
        "x8r8g8b8",
        "r5g6b5",
        "x1r5g5b5",
        "a1r5g5b5",
        "a4r4g4b4",
        "x4r4g4b4",
        "a8",
        "l8",
        "a8l8",
        "l16",
        "a8b8g8r8",
        "x8b8g8r8",
        "dxt1",
        "dxt2",
        "dxt3",
        "dxt4",
        "dxt5",
        "v8u8",
        "q8w8v8u8",
    ):
        assert oracle(f"fmt_{name}") == 0
        assert any(f.name == f"D3DFMT_{name.upper()}" for f in texformats.FORMATS.values())


# --- pitches and sizes (texture_probe pitch_*, dxt*_pitch_*) -----------------------------------------
def test_pitch_of_uncompressed_levels_is_rounded_up_to_4_bytes() -> None:
    assert texformats.pitch(D3DFMT_A8R8G8B8, 5) == oracle("pitch_a8r8g8b8_5") == 20
    assert texformats.pitch(D3DFMT_A8R8G8B8, 2) == oracle("pitch_a8r8g8b8_5_level_1") == 8
    assert texformats.pitch(D3DFMT_R5G6B5, 5) == oracle("pitch_r5g6b5_5") == 12
    assert texformats.pitch(D3DFMT_R5G6B5, 2) == oracle("pitch_r5g6b5_5_level_1") == 4
    assert texformats.pitch(D3DFMT_A8, 5) == oracle("pitch_a8_5") == 8
    assert texformats.pitch(D3DFMT_L8, 5) == oracle("pitch_l8_5") == 8
    assert texformats.pitch(D3DFMT_L8, 1) == oracle("pitch_l8_1") == 4
    assert texformats.pitch(D3DFMT_A8L8, 3) == oracle("pitch_a8l8_3") == 8
    assert texformats.pitch(D3DFMT_V8U8, 3) == oracle("pitch_v8u8_3") == 8
    assert texformats.pitch(D3DFMT_L8, 64) == oracle("pitch_l8_64") == 64


def test_pitch_of_dxt_levels_is_a_row_of_blocks() -> None:
    assert texformats.pitch(D3DFMT_DXT1, 16) == oracle("dxt1_16x16_pitch_0") == 32
    assert texformats.pitch(D3DFMT_DXT1, 4) == oracle("dxt1_16x16_pitch_2") == 8
    assert texformats.pitch(D3DFMT_DXT1, 1) == oracle("dxt1_16x16_pitch_4") == 8
    assert texformats.pitch(D3DFMT_DXT5, 16) == oracle("dxt5_16x16_pitch_0") == 64
    assert texformats.pitch(D3DFMT_DXT5, 2) == oracle("dxt5_16x16_pitch_3") == 16
    assert texformats.pitch(D3DFMT_DXT3, 12) == oracle("dxt3_12x8_pitch_0") == 48


def test_level_rows_and_bytes() -> None:
    assert texformats.level_rows(D3DFMT_DXT1, 16) == 4
    assert texformats.level_rows(D3DFMT_DXT1, 2) == 1
    assert texformats.level_rows(D3DFMT_A8R8G8B8, 3) == 3
    assert texformats.level_bytes(D3DFMT_DXT5, 8, 8) == 64
    assert texformats.level_bytes(D3DFMT_R5G6B5, 5, 3) == 36


def test_level_sizes_of_a_5x3_chain() -> None:
    """Each dimension halves, truncated, down to 1 (texture_probe desc_level_1_width ...)."""
    assert texformats.chain_length(5, 3) == oracle("tex_npot_5x3_levels_0") == 3
    assert [texformats.level_size(5, 3, i) for i in range(3)] == [(5, 3), (2, 1), (1, 1)]
    assert texformats.chain_length(64, 64) == oracle("tex_64x64_levels_0") == 7
    assert texformats.chain_length(64, 1) == oracle("tex_64x1_levels_0") == 7
    assert texformats.chain_length(1, 1) == 1


# --- channel widening ---------------------------------------------------------------------------------
def test_widen_replicates_bits() -> None:
    assert texformats.widen(np.array([0, 1, 16, 31]), 5).tolist() == [0, 8, 132, 255]
    assert texformats.widen(np.array([0, 1, 32, 63]), 6).tolist() == [0, 4, 130, 255]
    assert texformats.widen(np.array([0, 1, 8, 15]), 4).tolist() == [0, 17, 136, 255]
    assert texformats.widen(np.array([0, 1]), 1).tolist() == [0, 255]


def test_narrow_inverts_widen() -> None:
    for bits in (1, 4, 5, 6, 8):
        values = np.arange(1 << bits)
        assert texformats.narrow(texformats.widen(values, bits), bits).tolist() == values.tolist()


# --- every uncompressed format ----------------------------------------------------------------------
def test_a8r8g8b8_bytes_are_b_g_r_a() -> None:
    assert texel(D3DFMT_A8R8G8B8, [0x10, 0x20, 0x30, 0x40]) == [0x30, 0x20, 0x10, 0x40]


def test_d3d9_x8r8g8b8_alpha_reads_one() -> None:
    assert texel(D3DFMT_X8R8G8B8, [0x10, 0x20, 0x30, 0x00]) == [0x30, 0x20, 0x10, 255]
    assert drawn("read_x8r8g8b8_alpha") == [255, 255, 255]  # alpha replicated: 1


def test_a8b8g8r8_and_x8b8g8r8_bytes_are_r_g_b_a() -> None:
    assert texel(D3DFMT_A8B8G8R8, [0x10, 0x20, 0x30, 0x40]) == [0x10, 0x20, 0x30, 0x40]
    assert texel(D3DFMT_X8B8G8R8, [0x10, 0x20, 0x30, 0x00]) == [0x10, 0x20, 0x30, 255]


def test_d3d9_r5g6b5_widens_by_bit_replication() -> None:
    # 0x8410: R 10000b, G 100000b, B 10000b; the oracle draws 0x848284
    assert texel(D3DFMT_R5G6B5, [0x10, 0x84]) == [0x84, 0x82, 0x84, 255]
    assert drawn("read_r5g6b5_texture") == [0x84, 0x82, 0x84]
    assert texel(D3DFMT_R5G6B5, [0xFF, 0xFF]) == [255, 255, 255, 255]
    assert texel(D3DFMT_R5G6B5, [0x1F, 0x00]) == [0, 0, 255, 255]


def test_x1r5g5b5_and_a1r5g5b5() -> None:
    # 0x7C00: red 31; 0x83E0: A 1, green 31
    assert texel(D3DFMT_X1R5G5B5, [0x00, 0x7C]) == [255, 0, 0, 255]
    assert texel(D3DFMT_X1R5G5B5, [0x00, 0xFC]) == [255, 0, 0, 255]  # the X bit is ignored
    assert texel(D3DFMT_A1R5G5B5, [0xE0, 0x83]) == [0, 255, 0, 255]
    assert texel(D3DFMT_A1R5G5B5, [0x01, 0x00]) == [0, 0, 8, 0]


def test_d3d9_a4r4g4b4_widens_nibbles() -> None:
    assert texel(D3DFMT_A4R4G4B4, [0x21, 0x84]) == [0x44, 0x22, 0x11, 0x88]
    assert drawn("read_a4r4g4b4_texture") == [0x44, 0x22, 0x11]
    assert texel(D3DFMT_X4R4G4B4, [0x21, 0x84]) == [0x44, 0x22, 0x11, 255]


def test_d3d9_a8_reads_black_with_alpha() -> None:
    assert texel(D3DFMT_A8, [0x80]) == [0, 0, 0, 0x80]
    assert drawn("read_a8_texture") == [0, 0, 0]
    assert drawn("read_a8_alpha") == [0x80, 0x80, 0x80]


def test_d3d9_l8_replicates_with_alpha_one() -> None:
    assert texel(D3DFMT_L8, [0x80]) == [0x80, 0x80, 0x80, 255]
    assert drawn("read_l8_texture") == [0x80, 0x80, 0x80]
    assert drawn("read_l8_alpha") == [255, 255, 255]


def test_d3d9_a8l8_low_byte_luminance_high_byte_alpha() -> None:
    assert texel(D3DFMT_A8L8, [0x80, 0x40]) == [0x80, 0x80, 0x80, 0x40]
    assert drawn("read_a8l8_alpha") == [0x40, 0x40, 0x40]


def test_l16_keeps_its_high_byte() -> None:
    assert texel(D3DFMT_L16, [0xFF, 0x80]) == [0x80, 0x80, 0x80, 255]


def test_d3d9_v8u8_reads_u_v_1_1() -> None:
    """V8U8 0xc040: U 0x40 (64/127), V 0xc0 (-64/127); the oracle draws 0x8100ff (V clamped at 0 by the
    cascade, blue 1) and alpha 1."""
    values = texformats.decode(D3DFMT_V8U8, level(D3DFMT_V8U8, [0x40, 0xC0], 1), 1, 1)
    assert values.dtype == np.int8
    assert values[0, 0].tolist() == [64, -64, 127, 127]
    assert drawn("read_v8u8_texture") == [round(64 / 127 * 255), 0, 255]
    assert drawn("read_v8u8_alpha") == [255, 255, 255]


def test_d3d9_q8w8v8u8_bytes_are_u_v_w_q() -> None:
    values = texformats.decode(D3DFMT_Q8W8V8U8, level(D3DFMT_Q8W8V8U8, [0x20, 0xC0, 0x40, 0x7F], 1), 1, 1)
    assert values.dtype == np.int8
    assert values[0, 0].tolist() == [32, -64, 64, 127]
    assert drawn("read_q8w8v8u8_texture") == [round(32 / 127 * 255), 0, round(64 / 127 * 255)]


def test_decode_reads_rows_at_the_pitch() -> None:
    """A 3x2 R5G6B5 level: pitch 8, texels 6 bytes of each row; the 2 padding bytes are not texels."""
    memory = level(
        D3DFMT_R5G6B5, [0x1F, 0, 0xE0, 0x07, 0, 0xF8, 0xAA, 0xAA, 0, 0, 0xFF, 0xFF, 0, 0, 0, 0], 3, 2
    )
    rgba = texformats.decode(D3DFMT_R5G6B5, memory, 3, 2)
    assert rgba[0, :, :3].tolist() == [[0, 0, 255], [0, 255, 0], [255, 0, 0]]
    assert rgba[1, :, :3].tolist() == [[0, 0, 0], [255, 255, 255], [0, 0, 0]]


# --- DXT ------------------------------------------------------------------------------------------
RED, BLUE = 0xF800, 0x001F
INDICES_0123 = [0b11100100, 0b11100100, 0b11100100, 0b11100100]  # each row: texels 0, 1, 2, 3


def colour_block(c0: int, c1: int, indices: list[int]) -> list[int]:
    return [c0 & 0xFF, c0 >> 8, c1 & 0xFF, c1 >> 8, *indices]


def test_dxt1_four_colour_block() -> None:
    """c0 > c1: c2 = (2 c0 + c1) / 3, c3 = (c0 + 2 c1) / 3, truncated, opaque."""
    rgba = texformats.decode(
        D3DFMT_DXT1, level(D3DFMT_DXT1, colour_block(RED, BLUE, INDICES_0123), 4, 4), 4, 4
    )
    expected = [[255, 0, 0, 255], [0, 0, 255, 255], [170, 0, 85, 255], [85, 0, 170, 255]]
    for row in range(4):
        assert rgba[row].tolist() == expected


def test_d3d9_dxt1_three_colour_block_has_transparent_black() -> None:
    """c0 <= c1: c2 = (c0 + c1) / 2, c3 transparent black (DXT1's 1-bit alpha)."""
    rgba = texformats.decode(
        D3DFMT_DXT1, level(D3DFMT_DXT1, colour_block(BLUE, RED, INDICES_0123), 4, 4), 4, 4
    )
    assert rgba[0].tolist() == [[0, 0, 255, 255], [255, 0, 0, 255], [127, 0, 127, 255], [0, 0, 0, 0]]


def test_dxt1_texel_order_inside_a_block_is_row_major() -> None:
    """Index bits 2i of texel i = 4 y + x: texel (1, 2) alone uses colour 1."""
    bits = 1 << (2 * (2 * 4 + 1))
    indices = [(bits >> (8 * i)) & 0xFF for i in range(4)]
    rgba = texformats.decode(D3DFMT_DXT1, level(D3DFMT_DXT1, colour_block(RED, BLUE, indices), 4, 4), 4, 4)
    blue = np.all(rgba == [0, 0, 255, 255], axis=-1)
    assert np.argwhere(blue).tolist() == [[2, 1]]


def test_dxt1_blocks_tile_a_level_and_crop_small_levels() -> None:
    """An 8x4 level holds two blocks side by side; a 2x2 level is the top-left of one block."""
    left, right = colour_block(RED, RED, [0] * 4), colour_block(BLUE, BLUE, [0] * 4)
    rgba = texformats.decode(D3DFMT_DXT1, level(D3DFMT_DXT1, left + right, 8, 4), 8, 4)
    assert rgba[:, :4, :3].reshape(-1, 3).tolist() == [[255, 0, 0]] * 16
    assert rgba[:, 4:, :3].reshape(-1, 3).tolist() == [[0, 0, 255]] * 16
    small = texformats.decode(
        D3DFMT_DXT1, level(D3DFMT_DXT1, colour_block(RED, BLUE, INDICES_0123), 2, 2), 2, 2
    )
    assert small.shape == (2, 2, 4)
    assert small[0].tolist() == [[255, 0, 0, 255], [0, 0, 255, 255]]


def test_dxt3_explicit_alpha_and_four_colour_mode() -> None:
    """DXT3: 4-bit alphas (x 17), texel i in bits 4i; its colour block is 4-colour even when c0 <= c1."""
    alpha = [0x10, 0x32, 0x54, 0x76, 0x98, 0xBA, 0xDC, 0xFE]  # texel i has alpha i
    block = alpha + colour_block(BLUE, RED, INDICES_0123)
    for fmt in (D3DFMT_DXT2, D3DFMT_DXT3):
        rgba = texformats.decode(fmt, level(fmt, block, 4, 4), 4, 4)
        assert rgba[:, :, 3].reshape(-1).tolist() == [17 * i for i in range(16)]
        assert rgba[0, :, :3].tolist() == [[0, 0, 255], [255, 0, 0], [85, 0, 170], [170, 0, 85]]


def alpha_block(a0: int, a1: int, codes: list[int]) -> list[int]:
    bits = sum(code << (3 * i) for i, code in enumerate(codes))
    return [a0, a1, *[(bits >> (8 * i)) & 0xFF for i in range(6)]]


def test_dxt5_eight_alpha_mode() -> None:
    """a0 > a1: codes 2..7 are (a0 (8 - c) + a1 (c - 1)) / 7, truncated."""
    codes = list(range(8)) * 2
    block = alpha_block(255, 0, codes) + colour_block(RED, RED, [0] * 4)
    for fmt in (D3DFMT_DXT4, D3DFMT_DXT5):
        alphas = texformats.decode(fmt, level(fmt, block, 4, 4), 4, 4)[:, :, 3].reshape(-1).tolist()
        assert alphas == [255, 0, 218, 182, 145, 109, 72, 36] * 2


def test_dxt5_six_alpha_mode() -> None:
    """a0 <= a1: codes 2..5 are (a0 (6 - c) + a1 (c - 1)) / 5, truncated; 6 is 0 and 7 is 255."""
    codes = list(range(8)) * 2
    block = alpha_block(50, 200, codes) + colour_block(RED, RED, [0] * 4)
    alphas = (
        texformats.decode(D3DFMT_DXT5, level(D3DFMT_DXT5, block, 4, 4), 4, 4)[:, :, 3].reshape(-1).tolist()
    )
    assert alphas == [50, 200, 80, 110, 140, 170, 0, 255] * 2


# --- encode --------------------------------------------------------------------------------------
ENCODABLE = [
    D3DFMT_A8R8G8B8,
    D3DFMT_X8R8G8B8,
    D3DFMT_A8B8G8R8,
    D3DFMT_X8B8G8R8,
    D3DFMT_R5G6B5,
    D3DFMT_X1R5G5B5,
    D3DFMT_A1R5G5B5,
    D3DFMT_A4R4G4B4,
    D3DFMT_X4R4G4B4,
    D3DFMT_A8,
    D3DFMT_L8,
    D3DFMT_A8L8,
    D3DFMT_L16,
]


@pytest.mark.parametrize("fmt", ENCODABLE, ids=lambda f: texformats.FORMATS[f].name)
def test_encode_then_decode_returns_what_the_format_holds(fmt: int) -> None:
    """Values the format holds exactly (decoded ones) survive encode -> decode unchanged; pitch padded."""
    rng = np.random.default_rng(fmt)
    held = texformats.decode(fmt, rng.integers(0, 256, (3, 32), dtype=np.uint8), 5, 3)
    memory = texformats.encode(held, fmt)
    assert memory.shape == (3, texformats.pitch(fmt, 5))
    assert texformats.decode(fmt, memory, 5, 3).tolist() == held.tolist()


def test_encode_a8r8g8b8_writes_b_g_r_a() -> None:
    rgba = np.array([[[1, 2, 3, 4]]], dtype=np.uint8)
    assert texformats.encode(rgba, D3DFMT_A8R8G8B8)[0, :4].tolist() == [3, 2, 1, 4]


def test_encode_r5g6b5_rounds_to_nearest() -> None:
    rgba = np.array([[[132, 130, 4, 255]]], dtype=np.uint8)
    value = texformats.encode(rgba, D3DFMT_R5G6B5)[0, :2].view("<u2")[0]
    assert (value >> 11, (value >> 5) & 63, value & 31) == (16, 32, 0)


def test_encode_l8_uses_luminance_weights() -> None:
    rgba = np.array([[[255, 0, 0, 255], [0, 255, 0, 255], [0, 0, 255, 255]]], dtype=np.uint8)
    assert texformats.encode(rgba, D3DFMT_L8)[0, :3].tolist() == [54, 182, 18]


def test_encode_refuses_compressed_and_signed_formats() -> None:
    rgba = np.zeros((4, 4, 4), dtype=np.uint8)
    for fmt in (D3DFMT_DXT1, D3DFMT_DXT5, D3DFMT_V8U8, D3DFMT_Q8W8V8U8):
        with pytest.raises(ValueError, match="no encoder"):
            texformats.encode(rgba, fmt)
    with pytest.raises(ValueError, match="uint8 RGBA"):
        texformats.encode(np.zeros((4, 4, 3), dtype=np.uint8), D3DFMT_A8R8G8B8)


def test_d3d9_mixed_sign_formats_decode_to_float_values() -> None:
    """X8L8V8U8 (U, V signed, L unsigned) and L6V5U5 read (U, V, L, 1) as float32: -128 and -16 read -1."""
    x8l8v8u8 = np.array([[0x40, 0x80, 0xFF, 0x12, 0x7F, 0x01, 0x00, 0x00]], dtype=np.uint8)
    texels = texformats.decode(texformats.D3DFMT_X8L8V8U8, x8l8v8u8, 2, 1)
    assert texels.dtype == np.float32
    np.testing.assert_allclose(texels[0, 0], [64 / 127, -1.0, 1.0, 1.0], rtol=1e-6)
    np.testing.assert_allclose(texels[0, 1], [1.0, 1 / 127, 0.0, 1.0], rtol=1e-6)
    word = (63 << 10) | (0x10 << 5) | 0x0F  # L 63, V -16, U 15
    l6v5u5 = np.array([[word & 0xFF, word >> 8]], dtype=np.uint8)
    np.testing.assert_allclose(texformats.decode(texformats.D3DFMT_L6V5U5, l6v5u5, 1, 1)[0, 0], [1, -1, 1, 1])
