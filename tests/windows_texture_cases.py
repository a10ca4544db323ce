"""Windows' texture results from Wine's dlls/d3d9/tests/visual.c, as data (used by test_windows_textures.py).

Each table names the visual.c test it transcribes. The colours are what visual.c asserts, that is what
Windows drivers draw; where visual.c accepts several (one per vendor) the tuple lists them all.
"""

from __future__ import annotations

import struct

from d3d9emu import (
    D3DTA_CONSTANT,
    D3DTA_CURRENT,
    D3DTA_DIFFUSE,
    D3DTA_TEMP,
    D3DTA_TEXTURE,
    D3DTOP_ADD,
    D3DTOP_ADDSIGNED,
    D3DTOP_ADDSIGNED2X,
    D3DTOP_ADDSMOOTH,
    D3DTOP_BLENDCURRENTALPHA,
    D3DTOP_BLENDDIFFUSEALPHA,
    D3DTOP_BLENDFACTORALPHA,
    D3DTOP_BLENDTEXTUREALPHA,
    D3DTOP_BLENDTEXTUREALPHAPM,
    D3DTOP_BUMPENVMAP,
    D3DTOP_DISABLE,
    D3DTOP_DOTPRODUCT3,
    D3DTOP_LERP,
    D3DTOP_MODULATE,
    D3DTOP_MODULATE2X,
    D3DTOP_MODULATE4X,
    D3DTOP_MODULATEALPHA_ADDCOLOR,
    D3DTOP_MODULATECOLOR_ADDALPHA,
    D3DTOP_MODULATEINVALPHA_ADDCOLOR,
    D3DTOP_MODULATEINVCOLOR_ADDALPHA,
    D3DTOP_MULTIPLYADD,
    D3DTOP_SELECTARG1,
    D3DTOP_SELECTARG2,
    D3DTOP_SUBTRACT,
    D3DTSS_ALPHAARG0,
    D3DTSS_ALPHAARG1,
    D3DTSS_ALPHAARG2,
    D3DTSS_ALPHAOP,
    D3DTSS_BUMPENVLOFFSET,
    D3DTSS_BUMPENVLSCALE,
    D3DTSS_BUMPENVMAT00,
    D3DTSS_BUMPENVMAT01,
    D3DTSS_BUMPENVMAT10,
    D3DTSS_BUMPENVMAT11,
    D3DTSS_COLORARG0,
    D3DTSS_COLORARG1,
    D3DTSS_COLORARG2,
    D3DTSS_COLOROP,
    D3DTSS_CONSTANT,
    D3DTSS_RESULTARG,
    D3DTSS_TEXTURETRANSFORMFLAGS,
    D3DTTFF_COUNT1,
    D3DTTFF_COUNT3,
    D3DTTFF_COUNT4,
    D3DTTFF_DISABLE,
    D3DTTFF_PROJECTED,
)


def float_bits(value: float) -> int:
    """A float's bits as the DWORD a D3D9 float state takes (visual.c's *(DWORD *)&f)."""
    bits: int = struct.unpack("<I", struct.pack("<f", value))[0]
    return bits


# --- texop_test ------------------------------------------------------------------------------------
# 1x1 A8R8G8B8 texel 0x9900ff00, diffuse 0x55ff0000, TFACTOR 0xdd333333; stage 0 ARG0 DIFFUSE, ARG1 TEXTURE,
# ARG2 TFACTOR; stage 1 DISABLE. Tolerance 3.
TEXOP_CASES: dict[str, tuple[int, int]] = {
    "SELECTARG1": (D3DTOP_SELECTARG1, 0x00FF00),
    "SELECTARG2": (D3DTOP_SELECTARG2, 0x333333),
    "MODULATE": (D3DTOP_MODULATE, 0x003300),
    "MODULATE2X": (D3DTOP_MODULATE2X, 0x006600),
    "MODULATE4X": (D3DTOP_MODULATE4X, 0x00CC00),
    "ADD": (D3DTOP_ADD, 0x33FF33),
    "ADDSIGNED": (D3DTOP_ADDSIGNED, 0x00B200),
    "ADDSIGNED2X": (D3DTOP_ADDSIGNED2X, 0x00FF00),
    "SUBTRACT": (D3DTOP_SUBTRACT, 0x00CC00),
    "ADDSMOOTH": (D3DTOP_ADDSMOOTH, 0x33FF33),
    "BLENDDIFFUSEALPHA": (D3DTOP_BLENDDIFFUSEALPHA, 0x227722),
    "BLENDTEXTUREALPHA": (D3DTOP_BLENDTEXTUREALPHA, 0x14AD14),
    "BLENDFACTORALPHA": (D3DTOP_BLENDFACTORALPHA, 0x07E407),
    "BLENDTEXTUREALPHAPM": (D3DTOP_BLENDTEXTUREALPHAPM, 0x14FF14),
    "BLENDCURRENTALPHA": (D3DTOP_BLENDCURRENTALPHA, 0x227722),
    "MODULATEALPHA_ADDCOLOR": (D3DTOP_MODULATEALPHA_ADDCOLOR, 0x1FFF1F),
    "MODULATECOLOR_ADDALPHA": (D3DTOP_MODULATECOLOR_ADDALPHA, 0x99CC99),
    "MODULATEINVALPHA_ADDCOLOR": (D3DTOP_MODULATEINVALPHA_ADDCOLOR, 0x14FF14),
    "MODULATEINVCOLOR_ADDALPHA": (D3DTOP_MODULATEINVCOLOR_ADDALPHA, 0xCC99CC),
    "DOTPRODUCT3": (D3DTOP_DOTPRODUCT3, 0x999999),
    "MULTIPLYADD": (D3DTOP_MULTIPLYADD, 0xFF3300),
    "LERP": (D3DTOP_LERP, 0x003333),
}


# --- test_texture_blending ---------------------------------------------------------------------------
NONE, BUMP, RED = "none", "bump", "red"
Stage = tuple[str, tuple[tuple[int, int], ...]]

# What visual.c sets on every stage 0..7 before each case (stage 0's COLOROP DISABLE included).
BLENDING_DEFAULT_STAGE: tuple[tuple[int, int], ...] = (
    (D3DTSS_COLOROP, D3DTOP_DISABLE),
    (D3DTSS_COLORARG1, D3DTA_TEXTURE),
    (D3DTSS_COLORARG2, D3DTA_CURRENT),
    (D3DTSS_ALPHAOP, D3DTOP_DISABLE),
    (D3DTSS_ALPHAARG1, D3DTA_TEXTURE),
    (D3DTSS_ALPHAARG2, D3DTA_CURRENT),
    (D3DTSS_BUMPENVMAT00, 0),
    (D3DTSS_BUMPENVMAT01, 0),
    (D3DTSS_BUMPENVMAT10, 0),
    (D3DTSS_BUMPENVMAT11, 0),
    (D3DTSS_BUMPENVLSCALE, 0),
    (D3DTSS_BUMPENVLOFFSET, 0),
    (D3DTSS_TEXTURETRANSFORMFLAGS, D3DTTFF_DISABLE),
    (D3DTSS_COLORARG0, D3DTA_CURRENT),
    (D3DTSS_ALPHAARG0, D3DTA_CURRENT),
    (D3DTSS_RESULTARG, D3DTA_CURRENT),
    (D3DTSS_CONSTANT, 0),
)

_BUMPMAT = (
    (D3DTSS_COLOROP, D3DTOP_BUMPENVMAP),
    (D3DTSS_BUMPENVMAT00, float_bits(1.0)),
    (D3DTSS_BUMPENVMAT01, float_bits(1.0)),
    (D3DTSS_BUMPENVMAT10, float_bits(0.0)),
    (D3DTSS_BUMPENVMAT11, float_bits(0.0)),
)


def _bump(*alpha: tuple[int, int]) -> Stage:
    return (BUMP, _BUMPMAT + alpha)


def _sel(arg: int, alpha: bool = True, result: int | None = None, constant: int | None = None) -> tuple:
    states: tuple[tuple[int, int], ...] = ((D3DTSS_COLOROP, D3DTOP_SELECTARG1), (D3DTSS_COLORARG1, arg))
    if alpha:
        states += ((D3DTSS_ALPHAOP, D3DTOP_SELECTARG1), (D3DTSS_ALPHAARG1, arg))
    if result is not None:
        states += ((D3DTSS_RESULTARG, result),)
    if constant is not None:
        states += ((D3DTSS_CONSTANT, constant),)
    return states


_RED_MODULATE_ALPHA_CURRENT: Stage = (
    RED,
    (
        (D3DTSS_COLOROP, D3DTOP_MODULATE),
        (D3DTSS_COLORARG1, D3DTA_TEXTURE),
        (D3DTSS_COLORARG2, D3DTA_CURRENT),
        (D3DTSS_ALPHAOP, D3DTOP_SELECTARG1),
        (D3DTSS_ALPHAARG1, D3DTA_CURRENT),
    ),
)
_CONST_TO_TEMP: Stage = (NONE, _sel(D3DTA_CONSTANT, result=D3DTA_TEMP, constant=0x01234567))
_SUB_CONSTANT = (
    (D3DTSS_COLOROP, D3DTOP_SUBTRACT),
    (D3DTSS_COLORARG1, D3DTA_CURRENT),
    (D3DTSS_COLORARG2, D3DTA_CONSTANT),
)

# (expected A8R8G8B8 at (320, 240), the stages 0.. the case sets); diffuse 0x80ffff02, tolerance 1 on ARGB.
TEXTURE_BLENDING_CASES: list[tuple[int, tuple[Stage, ...]]] = [
    (0x80FFFF02, ((NONE, ()),)),
    (0x80FFFF02, ((NONE, _sel(D3DTA_CURRENT, alpha=False)),)),
    (0x80FFFF02, ((NONE, _sel(D3DTA_CURRENT)),)),
    (0x80FFFF02, ((NONE, _sel(D3DTA_DIFFUSE)),)),
    (0x00000000, ((NONE, _sel(D3DTA_TEMP)),)),
    (
        0x80F0F000,
        ((NONE, _sel(D3DTA_CURRENT, alpha=False)), (NONE, _SUB_CONSTANT + ((D3DTSS_CONSTANT, 0x0F0F0F0F),))),
    ),
    (
        0x71F0F000,
        (
            (NONE, _sel(D3DTA_CURRENT)),
            (
                NONE,
                _SUB_CONSTANT
                + (
                    (D3DTSS_ALPHAOP, D3DTOP_SUBTRACT),
                    (D3DTSS_ALPHAARG1, D3DTA_CURRENT),
                    (D3DTSS_ALPHAARG2, D3DTA_CONSTANT),
                    (D3DTSS_CONSTANT, 0x0F0F0F0F),
                ),
            ),
        ),
    ),
    *[
        (
            0x80FF0000,
            (
                _bump((D3DTSS_ALPHAOP, D3DTOP_SELECTARG1), (D3DTSS_ALPHAARG1, arg)),
                (RED, ((D3DTSS_COLOROP, D3DTOP_MODULATE),)),
            ),
        )
        for arg in (D3DTA_TEXTURE, D3DTA_DIFFUSE)
    ],
    (
        0x80FF0000,
        (
            _bump((D3DTSS_ALPHAOP, D3DTOP_SELECTARG1), (D3DTSS_ALPHAARG1, D3DTA_TEMP)),
            (
                RED,
                (
                    (D3DTSS_COLOROP, D3DTOP_MODULATE),
                    (D3DTSS_ALPHAOP, D3DTOP_SELECTARG1),
                    (D3DTSS_ALPHAARG1, D3DTA_CURRENT),
                ),
            ),
        ),
    ),
    (
        0x00FF0000,
        (
            _bump((D3DTSS_ALPHAOP, D3DTOP_SELECTARG1), (D3DTSS_ALPHAARG1, D3DTA_TEMP)),
            (
                RED,
                (
                    (D3DTSS_COLOROP, D3DTOP_MODULATE),
                    (D3DTSS_COLORARG1, D3DTA_TEXTURE),
                    (D3DTSS_COLORARG2, D3DTA_CURRENT),
                    (D3DTSS_ALPHAOP, D3DTOP_SELECTARG1),
                    (D3DTSS_ALPHAARG1, D3DTA_TEMP),
                ),
            ),
        ),
    ),
    (
        0x80FF0000,
        (
            _bump((D3DTSS_ALPHAOP, D3DTOP_SELECTARG1), (D3DTSS_ALPHAARG1, D3DTA_CURRENT)),
            _RED_MODULATE_ALPHA_CURRENT,
        ),
    ),
    (
        0x80FF0000,
        (
            _bump(
                (D3DTSS_ALPHAOP, D3DTOP_ADD),
                (D3DTSS_ALPHAARG1, D3DTA_DIFFUSE),
                (D3DTSS_ALPHAARG2, D3DTA_CONSTANT),
                (D3DTSS_CONSTANT, 0x0FFFFFFF),
            ),
            _RED_MODULATE_ALPHA_CURRENT,
        ),
    ),
    (
        0x80FF0000,
        (
            _bump(
                (D3DTSS_ALPHAOP, D3DTOP_MODULATE2X),
                (D3DTSS_ALPHAARG1, D3DTA_DIFFUSE),
                (D3DTSS_ALPHAARG2, D3DTA_CONSTANT),
                (D3DTSS_CONSTANT, 0x01FFFFFF),
            ),
            _RED_MODULATE_ALPHA_CURRENT,
        ),
    ),
    (
        0x80FFFF00,
        (
            _bump(
                (D3DTSS_ALPHAOP, D3DTOP_MODULATE2X),
                (D3DTSS_ALPHAARG1, D3DTA_CURRENT),
                (D3DTSS_ALPHAARG2, D3DTA_CONSTANT),
                (D3DTSS_CONSTANT, 0x01FFFFFF),
            ),
            (
                RED,
                (
                    (D3DTSS_COLOROP, D3DTOP_MODULATE),
                    (D3DTSS_COLORARG1, D3DTA_CURRENT),
                    (D3DTSS_COLORARG2, D3DTA_CURRENT),
                    (D3DTSS_ALPHAOP, D3DTOP_SELECTARG1),
                    (D3DTSS_ALPHAARG1, D3DTA_CURRENT),
                    (D3DTSS_ALPHAARG2, D3DTA_CONSTANT),
                    (D3DTSS_ALPHAARG0, D3DTA_CONSTANT),
                ),
            ),
        ),
    ),
    *[
        (
            0x01234567,
            (
                _CONST_TO_TEMP,
                _bump(
                    (D3DTSS_ALPHAOP, D3DTOP_SELECTARG1),
                    (D3DTSS_ALPHAARG1, D3DTA_TEMP),
                    (D3DTSS_RESULTARG, D3DTA_TEMP),
                ),
                (RED, _sel(D3DTA_TEXTURE)),
                (NONE, _sel(D3DTA_TEMP)),
            ),
        )
        for _ in range(2)  # visual.c lists this case twice
    ],
    (
        0x00234567,
        (
            _CONST_TO_TEMP,
            _bump((D3DTSS_ALPHAOP, D3DTOP_SELECTARG1), (D3DTSS_ALPHAARG1, D3DTA_TEMP)),
            (RED, _sel(D3DTA_TEXTURE)),
            (NONE, _sel(D3DTA_TEMP, alpha=False)),
        ),
    ),
    (
        0x01234567,
        (
            (NONE, _sel(D3DTA_CONSTANT, result=D3DTA_CURRENT, constant=0x01234567)),
            _bump(
                (D3DTSS_ALPHAOP, D3DTOP_SELECTARG1),
                (D3DTSS_ALPHAARG1, D3DTA_TEMP),
                (D3DTSS_RESULTARG, D3DTA_TEMP),
            ),
            (RED, _sel(D3DTA_TEXTURE, result=D3DTA_TEMP)),
            (NONE, _sel(D3DTA_CURRENT, result=D3DTA_CURRENT)),
        ),
    ),
]


# --- texture_transform_flags_test, projected part ------------------------------------------------------
# (flags, components of the vertex's set 0, quarter, white rect (left, top, right, bottom)); 4x4 L8 texture
# whose texel (1, 1) alone is white, identity D3DTS_TEXTURE0, texcoords (0..4, 0..4, 4, 6). Exact.
PROJECTED_GROUPS: dict[str, list[tuple[int, int, str, tuple[int, int, int, int]]]] = {
    "1": [
        (D3DTTFF_COUNT4 | D3DTTFF_PROJECTED, 4, "BL", (120, 300, 240, 390)),
        (D3DTTFF_COUNT3 | D3DTTFF_PROJECTED, 4, "BR", (400, 360, 480, 420)),
        (0xFFFFFFFF, 4, "TL", (120, 60, 240, 150)),
        (D3DTTFF_COUNT3 | D3DTTFF_PROJECTED, 2, "TR", (340, 210, 360, 225)),
    ],
    "2": [
        (D3DTTFF_PROJECTED, 4, "BL", (120, 300, 240, 390)),
        (D3DTTFF_PROJECTED, 3, "BR", (400, 360, 480, 420)),
        (0xFFFFFFFF, 3, "TL", (80, 120, 160, 180)),
        (D3DTTFF_COUNT1, 2, "TR", (340, 210, 360, 225)),
    ],
    # the rest of visual.c's third group draws with shaders
    "3": [(D3DTTFF_PROJECTED, 4, "TR", (440, 60, 560, 150))],
}
QUARTERS = {"BL": (-1.0, -1.0), "BR": (0.0, -1.0), "TL": (-1.0, 0.0), "TR": (0.0, 0.0)}
