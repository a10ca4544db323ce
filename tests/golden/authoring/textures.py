"""Golden scenes of the texture stages and samplers: every D3DTOP, every argument and modifier, cascades,
address modes, filters, mip selection, texture files (DDS, DXT, PNG through D3DX) and textured lit geometry.

Small targets, pretransformed quads and POINT sampling of few-texel textures wherever sampling is not the
point, so that a scene isolates its op and matches exactly.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from PIL import Image

import d3d9emu.constants as d3d9
from d3d9emu.constants import F2DW
from d3d9emu.scene import ScriptDevice, script_d3dx
from d3d9emu.scene.kit import dome_normals, draw_indexed, grid, make_light, make_material, pack_vertices
from d3d9emu.structs import D3DVIEWPORT9

from .common import clear, identity, perspective
from .dds import argb_bytes, colour_block, explicit_alpha_block, interpolated_alpha_block, rgb565, write_dds
from .registry import scene
from .texturing import (
    STAGE_CONSTANT,
    TEXELS_2X2,
    TEXELS_4X4,
    TFACTOR,
    bind,
    point,
    quadrants,
    reset_stages,
    show_alpha,
    ss,
    tquad,
    tss,
    unlit,
)

TA = d3d9.D3DTA_TEXTURE
DIFF = d3d9.D3DTA_DIFFUSE
CUR = d3d9.D3DTA_CURRENT
TF = d3d9.D3DTA_TFACTOR
SPEC = d3d9.D3DTA_SPECULAR
TEMP = d3d9.D3DTA_TEMP
CONST = d3d9.D3DTA_CONSTANT
COMP = d3d9.D3DTA_COMPLEMENT
AREP = d3d9.D3DTA_ALPHAREPLICATE
BLACK = 0xFF000000

# the ops a stage computes on its own (BUMPENVMAP and BUMPENVMAPLUMINANCE act on the next stage: their scene)
STAGE_OPS = [
    op for op in d3d9.D3DTEXTUREOP if op not in (d3d9.D3DTOP_BUMPENVMAP, d3d9.D3DTOP_BUMPENVMAPLUMINANCE)
]


def _textured_start(dev: ScriptDevice) -> None:
    unlit(dev)
    bind(dev, 0, TEXELS_4X4)
    point(dev, 0)
    dev.SetRenderState(d3d9.D3DRS_TEXTUREFACTOR, TFACTOR)


@scene(32, 32)
def texture_ops(dev: ScriptDevice) -> None:
    """Every D3DTOP of one stage as colour op and as alpha op: ARG1 TEXTURE, ARG2 DIFFUSE, ARG0 TFACTOR."""
    _textured_start(dev)
    for op in STAGE_OPS:
        name = op.name.removeprefix("D3DTOP_").lower()
        clear(dev, BLACK)
        reset_stages(dev, 2)
        tss(dev, 0, COLOROP=op, COLORARG1=TA, COLORARG2=DIFF, COLORARG0=TF)
        quadrants(dev)
        dev.dump(f"{name}_color")
        clear(dev, BLACK)
        reset_stages(dev, 2)
        tss(dev, 0, COLOROP=d3d9.D3DTOP_SELECTARG1, ALPHAOP=op, ALPHAARG1=TA, ALPHAARG2=DIFF, ALPHAARG0=TF)
        show_alpha(dev, 1)
        quadrants(dev)
        dev.dump(f"{name}_alpha")


@scene(32, 32)
def texture_args(dev: ScriptDevice) -> None:
    """Each D3DTA source (DIFFUSE, CURRENT, TEXTURE, TFACTOR, SPECULAR, TEMP, CONSTANT) and modifier."""
    _textured_start(dev)
    cases: dict[str, list[dict[str, int]]] = {
        "diffuse": [dict(COLOROP=d3d9.D3DTOP_SELECTARG1, COLORARG1=DIFF)],
        "texture": [dict(COLOROP=d3d9.D3DTOP_SELECTARG1, COLORARG1=TA)],
        "tfactor": [dict(COLOROP=d3d9.D3DTOP_SELECTARG1, COLORARG1=TF)],
        "specular": [dict(COLOROP=d3d9.D3DTOP_SELECTARG1, COLORARG1=SPEC)],
        "constant": [dict(COLOROP=d3d9.D3DTOP_SELECTARG1, COLORARG1=CONST, CONSTANT=STAGE_CONSTANT)],
        "current_stage0": [dict(COLOROP=d3d9.D3DTOP_SELECTARG1, COLORARG1=CUR)],
        "current_stage1": [dict(COLOROP=d3d9.D3DTOP_MODULATE, COLORARG1=TA, COLORARG2=DIFF),
                           dict(COLOROP=d3d9.D3DTOP_ADD, COLORARG1=CUR, COLORARG2=TF)],
        "temp": [dict(COLOROP=d3d9.D3DTOP_SELECTARG1, COLORARG1=TA, RESULTARG=TEMP),
                 dict(COLOROP=d3d9.D3DTOP_SUBTRACT, COLORARG1=TEMP, COLORARG2=CUR)],
        "temp_alpha": [dict(COLOROP=d3d9.D3DTOP_SELECTARG1, COLORARG1=DIFF, ALPHAOP=d3d9.D3DTOP_SELECTARG1,
                            ALPHAARG1=TA, RESULTARG=TEMP),
                       dict(COLOROP=d3d9.D3DTOP_SELECTARG1, COLORARG1=TEMP | AREP,
                            ALPHAOP=d3d9.D3DTOP_SELECTARG1, ALPHAARG1=CUR)],
        "complement": [dict(COLOROP=d3d9.D3DTOP_SELECTARG1, COLORARG1=TA | COMP)],
        "alphareplicate": [dict(COLOROP=d3d9.D3DTOP_SELECTARG1, COLORARG1=TA | AREP)],
        "complement_alphareplicate": [dict(COLOROP=d3d9.D3DTOP_SELECTARG1, COLORARG1=TA | COMP | AREP)],
        "diffuse_modifiers": [dict(COLOROP=d3d9.D3DTOP_MODULATE, COLORARG1=DIFF | AREP, COLORARG2=TA | COMP)],
        "specular_alphareplicate": [dict(COLOROP=d3d9.D3DTOP_ADD,
                                         COLORARG1=SPEC | AREP, COLORARG2=DIFF | COMP)],
        "arg0_specular": [dict(COLOROP=d3d9.D3DTOP_MULTIPLYADD,
                               COLORARG0=SPEC, COLORARG1=TA, COLORARG2=DIFF)],
        "arg0_lerp_texture_alpha": [dict(COLOROP=d3d9.D3DTOP_LERP, COLORARG0=TA | AREP, COLORARG1=DIFF,
                                         COLORARG2=CONST, CONSTANT=STAGE_CONSTANT)],
    }
    alpha_cases: dict[str, list[dict[str, int]]] = {
        "alpha_complement": [dict(ALPHAOP=d3d9.D3DTOP_SELECTARG1, ALPHAARG1=TA | COMP)],
        "alpha_diffuse": [dict(ALPHAOP=d3d9.D3DTOP_SELECTARG1, ALPHAARG1=DIFF)],
        "alpha_specular": [dict(ALPHAOP=d3d9.D3DTOP_SELECTARG1, ALPHAARG1=SPEC)],
        "alpha_tfactor_constant": [dict(ALPHAOP=d3d9.D3DTOP_ADD, ALPHAARG1=TF, ALPHAARG2=CONST,
                                        CONSTANT=STAGE_CONSTANT)],
        "alpha_arg0": [dict(ALPHAOP=d3d9.D3DTOP_MULTIPLYADD,
                            ALPHAARG0=TF, ALPHAARG1=TA, ALPHAARG2=DIFF | COMP)],
        "alpha_alphareplicate_ignored": [dict(ALPHAOP=d3d9.D3DTOP_SELECTARG1, ALPHAARG1=DIFF | AREP)],
    }
    for name, stages in {**cases, **alpha_cases}.items():
        clear(dev, BLACK)
        reset_stages(dev, 3)
        for stage, states in enumerate(stages):
            tss(dev, stage, **states)
        if stage == 0 and "COLOROP" not in states:
            tss(dev, 0, COLOROP=d3d9.D3DTOP_SELECTARG1, COLORARG1=TA)
        if name in alpha_cases:
            show_alpha(dev, len(stages))
        quadrants(dev, specular=True)
        dev.dump(name)


@scene(32, 32)
def texture_cascade(dev: ScriptDevice) -> None:
    """Multi-stage cascades: two textures, TEMP and CONSTANT across three stages, the first DISABLE ending
    the cascade, stages sampling no texture, alpha DISABLE under a colour op, TEXCOORDINDEX remaps."""
    unlit(dev)
    dev.SetRenderState(d3d9.D3DRS_TEXTUREFACTOR, TFACTOR)
    point(dev, 0)
    point(dev, 1)
    point(dev, 2)

    def case(name: str, *stages: dict[str, int], sets: int = 2, alpha: bool = False) -> None:
        clear(dev, BLACK)
        reset_stages(dev, 4)
        for stage, states in enumerate(stages):
            tss(dev, stage, **states)
        if alpha:
            show_alpha(dev, len(stages))
        quadrants(dev, sets=sets, specular=True)
        dev.dump(name)

    bind(dev, 0, TEXELS_4X4)
    bind(dev, 1, TEXELS_2X2)
    case("two_textures", dict(COLOROP=d3d9.D3DTOP_MODULATE, COLORARG1=TA, COLORARG2=DIFF),
         dict(COLOROP=d3d9.D3DTOP_ADD, COLORARG1=TA, COLORARG2=CUR))
    case("two_textures_alpha", dict(ALPHAOP=d3d9.D3DTOP_MODULATE, ALPHAARG1=TA, ALPHAARG2=DIFF),
         dict(COLOROP=d3d9.D3DTOP_SELECTARG1, COLORARG1=CUR, ALPHAOP=d3d9.D3DTOP_ADDSIGNED, ALPHAARG1=TA,
              ALPHAARG2=CUR), alpha=True)
    case("temp_constant_three_stages",
         dict(COLOROP=d3d9.D3DTOP_SELECTARG1, COLORARG1=TA, RESULTARG=TEMP),
         dict(COLOROP=d3d9.D3DTOP_MODULATE, COLORARG1=TA, COLORARG2=DIFF),
         dict(COLOROP=d3d9.D3DTOP_MULTIPLYADD, COLORARG0=CUR, COLORARG1=TEMP, COLORARG2=CONST,
              CONSTANT=STAGE_CONSTANT))
    case("disable_ends_cascade", dict(COLOROP=d3d9.D3DTOP_MODULATE, COLORARG1=TA, COLORARG2=DIFF),
         dict(COLOROP=d3d9.D3DTOP_DISABLE), dict(COLOROP=d3d9.D3DTOP_SELECTARG1, COLORARG1=TF))
    case("stage0_disabled", dict(COLOROP=d3d9.D3DTOP_DISABLE),
         dict(COLOROP=d3d9.D3DTOP_SELECTARG1, COLORARG1=TA))
    case("alpha_disable_under_colour_op",
         dict(COLOROP=d3d9.D3DTOP_MODULATE, COLORARG1=TA, COLORARG2=DIFF, ALPHAOP=d3d9.D3DTOP_SELECTARG1,
              ALPHAARG1=TA),
         dict(COLOROP=d3d9.D3DTOP_ADD, COLORARG1=TA, COLORARG2=CUR, ALPHAOP=d3d9.D3DTOP_DISABLE), alpha=True)
    case("texcoordindex_swapped", dict(COLOROP=d3d9.D3DTOP_SELECTARG1, COLORARG1=TA, TEXCOORDINDEX=1),
         dict(COLOROP=d3d9.D3DTOP_MODULATE, COLORARG1=TA, COLORARG2=CUR, TEXCOORDINDEX=0))
    case("texcoordindex_missing_set", dict(COLOROP=d3d9.D3DTOP_SELECTARG1, COLORARG1=TA, TEXCOORDINDEX=1),
         sets=1)
    case("result_temp_last_stage", dict(COLOROP=d3d9.D3DTOP_MODULATE, COLORARG1=TA, COLORARG2=DIFF),
         dict(COLOROP=d3d9.D3DTOP_SELECTARG1, COLORARG1=TA, RESULTARG=TEMP))
    # stage 1 samples a texture of its own: none is bound there
    dev.SetTexture(1, None)
    case("unbound_stage1", dict(COLOROP=d3d9.D3DTOP_MODULATE, COLORARG1=TA, COLORARG2=DIFF),
         dict(COLOROP=d3d9.D3DTOP_ADD, COLORARG1=TA, COLORARG2=CUR))
    case("unbound_stage1_alpha", dict(COLOROP=d3d9.D3DTOP_MODULATE, COLORARG1=TA, COLORARG2=DIFF),
         dict(COLOROP=d3d9.D3DTOP_SELECTARG1, COLORARG1=CUR, ALPHAOP=d3d9.D3DTOP_SELECTARG1, ALPHAARG1=TA),
         alpha=True)
    dev.SetTexture(0, None)
    bind(dev, 1, TEXELS_2X2)
    case("unbound_stage0_default", dict())
    case("unbound_stage0_select_texture", dict(COLOROP=d3d9.D3DTOP_SELECTARG1, COLORARG1=TA))
    case("untextured_stage0_then_texture", dict(COLOROP=d3d9.D3DTOP_SELECTARG1, COLORARG1=DIFF),
         dict(COLOROP=d3d9.D3DTOP_MODULATE, COLORARG1=TA, COLORARG2=CUR))


@scene(32, 32)
def texture_premodulate_bump(dev: ScriptDevice) -> None:
    """PREMODULATE (modulates with the next stage's texture) and BUMPENVMAP / BUMPENVMAPLUMINANCE of an
    A8R8G8B8 texture perturbing stage 1's coordinates."""
    _textured_start(dev)
    bind(dev, 1, TEXELS_2X2)
    point(dev, 1)
    clear(dev, BLACK)
    reset_stages(dev, 3)
    tss(dev, 0, COLOROP=d3d9.D3DTOP_PREMODULATE, COLORARG1=TA, COLORARG2=DIFF)
    tss(dev, 1, COLOROP=d3d9.D3DTOP_SELECTARG1, COLORARG1=CUR)
    quadrants(dev, sets=2)
    dev.dump("premodulate")
    bump = 0xFF000000 | np.arange(16, dtype=np.uint32).reshape(4, 4) * 0x0F0F0F
    bind(dev, 0, bump)
    matrix = dict(BUMPENVMAT00=F2DW(0.25), BUMPENVMAT01=F2DW(0.0), BUMPENVMAT10=F2DW(0.0),
                  BUMPENVMAT11=F2DW(0.25), BUMPENVLSCALE=F2DW(0.5), BUMPENVLOFFSET=F2DW(0.25))
    bump_ops = (("bumpenvmap", d3d9.D3DTOP_BUMPENVMAP),
                ("bumpenvmapluminance", d3d9.D3DTOP_BUMPENVMAPLUMINANCE))
    for name, op in bump_ops:
        clear(dev, BLACK)
        reset_stages(dev, 3)
        tss(dev, 0, COLOROP=op, COLORARG1=TA, COLORARG2=DIFF, **matrix)
        tss(dev, 1, COLOROP=d3d9.D3DTOP_SELECTARG1, COLORARG1=TA)
        quadrants(dev, sets=2)
        dev.dump(name)


# --- samplers ---------------------------------------------------------------------------------------
ADDRESS_MODES = {
    "wrap": d3d9.D3DTADDRESS_WRAP,
    "mirror": d3d9.D3DTADDRESS_MIRROR,
    "clamp": d3d9.D3DTADDRESS_CLAMP,
    "border": d3d9.D3DTADDRESS_BORDER,
    "mirroronce": d3d9.D3DTADDRESS_MIRRORONCE,
}


def _address_quad(dev: ScriptDevice) -> None:
    # u and v from -1 to 3 over the target: 16 texels in 32 pixels, sampled half a texel off their edges
    tquad(dev, -0.5, -0.5, 31.5, 31.5, ((-1.0, -1.0, 3.0, 3.0),), 0xFFFFFFFF)


@scene(32, 32)
def texture_address(dev: ScriptDevice) -> None:
    """Each address mode on u and v (WRAP, MIRROR, CLAMP, BORDER with BORDERCOLOR, MIRRORONCE), POINT."""
    unlit(dev)
    bind(dev, 0, TEXELS_4X4)
    point(dev, 0)
    tss(dev, 0, COLOROP=d3d9.D3DTOP_SELECTARG1, COLORARG1=TA)
    ss(dev, 0, BORDERCOLOR=0xFF40C080)
    pairs = [(m, m) for m in ADDRESS_MODES]
    pairs += [("wrap", "clamp"), ("mirror", "border"), ("clamp", "mirroronce"), ("border", "wrap"),
              ("mirroronce", "mirror")]
    for u, v in pairs:
        clear(dev, BLACK)
        ss(dev, 0, ADDRESSU=ADDRESS_MODES[u], ADDRESSV=ADDRESS_MODES[v])
        _address_quad(dev)
        dev.dump(u if u == v else f"u_{u}_v_{v}")


@scene(32, 32)
def texture_filter(dev: ScriptDevice) -> None:
    """MAG and MIN filters POINT and LINEAR (magnified 4x4, minified 64x64 without mips), LINEAR at the
    address modes' edges."""
    unlit(dev)
    tss(dev, 0, COLOROP=d3d9.D3DTOP_SELECTARG1, COLORARG1=TA)
    bind(dev, 0, TEXELS_4X4)
    for name, f in (("mag_point", d3d9.D3DTEXF_POINT), ("mag_linear", d3d9.D3DTEXF_LINEAR)):
        clear(dev, BLACK)
        ss(dev, 0, MAGFILTER=f, MINFILTER=d3d9.D3DTEXF_POINT, MIPFILTER=d3d9.D3DTEXF_NONE)
        tquad(dev, -0.5, -0.5, 31.5, 31.5)
        dev.dump(name)
    ss(dev, 0, BORDERCOLOR=0xFF40C080)
    for mode in ("wrap", "clamp", "border", "mirror"):
        clear(dev, BLACK)
        ss(dev, 0, MAGFILTER=d3d9.D3DTEXF_LINEAR, ADDRESSU=ADDRESS_MODES[mode], ADDRESSV=ADDRESS_MODES[mode])
        _address_quad(dev)
        dev.dump(f"mag_linear_{mode}")
    ss(dev, 0, ADDRESSU=d3d9.D3DTADDRESS_WRAP, ADDRESSV=d3d9.D3DTADDRESS_WRAP)
    rng = np.random.default_rng(12)
    big = (0xFF000000 | rng.integers(0, 1 << 24, (64, 64))).astype(np.uint32)
    bind(dev, 0, big)
    for name, f in (("min_point", d3d9.D3DTEXF_POINT), ("min_linear", d3d9.D3DTEXF_LINEAR)):
        clear(dev, BLACK)
        ss(dev, 0, MAGFILTER=d3d9.D3DTEXF_POINT, MINFILTER=f, MIPFILTER=d3d9.D3DTEXF_NONE)
        # two texels a pixel, each pixel centre a quarter texel from a texel centre
        tquad(dev, -0.75, -0.75, 31.25, 31.25)
        dev.dump(name)


LEVEL_COLOURS = (0xFFFF0000, 0xFF00FF00, 0xFF0000FF, 0xFFFFFF00, 0xFFFF00FF, 0xFF00FFFF)


@scene(64, 64)
def texture_mips(dev: ScriptDevice) -> None:
    """Mip selection on minified quads of a 32x32 texture whose levels are flat colours: MIPFILTER NONE /
    POINT / LINEAR, MAXMIPLEVEL, MIPMAPLODBIAS; quads of 32, 20, 16, 12, 8, 4 pixels (LOD 0, .68, 1, 1.42,
    2, 3)."""
    unlit(dev)
    tss(dev, 0, COLOROP=d3d9.D3DTOP_SELECTARG1, COLORARG1=TA)
    levels = [np.full((32 >> i, 32 >> i), c, dtype=np.uint32) for i, c in enumerate(LEVEL_COLOURS)]
    bind(dev, 0, levels)
    ss(dev, 0, MAGFILTER=d3d9.D3DTEXF_POINT, MINFILTER=d3d9.D3DTEXF_POINT)
    boxes = ((0, 0, 32), (34, 0, 20), (0, 34, 16), (18, 34, 12), (32, 34, 8), (42, 34, 4))
    cases = [
        ("none", dict(MIPFILTER=d3d9.D3DTEXF_NONE)),
        ("point", dict(MIPFILTER=d3d9.D3DTEXF_POINT)),
        ("linear", dict(MIPFILTER=d3d9.D3DTEXF_LINEAR)),
        ("point_maxmiplevel_2", dict(MIPFILTER=d3d9.D3DTEXF_POINT, MAXMIPLEVEL=2)),
        ("none_maxmiplevel_2", dict(MIPFILTER=d3d9.D3DTEXF_NONE, MAXMIPLEVEL=2)),
        ("point_lodbias_plus1", dict(MIPFILTER=d3d9.D3DTEXF_POINT, MIPMAPLODBIAS=F2DW(1.0))),
        ("point_lodbias_minus1", dict(MIPFILTER=d3d9.D3DTEXF_POINT, MIPMAPLODBIAS=F2DW(-1.0))),
        ("linear_lodbias_half", dict(MIPFILTER=d3d9.D3DTEXF_LINEAR, MIPMAPLODBIAS=F2DW(0.5))),
    ]
    for name, states in cases:
        clear(dev, BLACK)
        ss(dev, 0, MAXMIPLEVEL=0, MIPMAPLODBIAS=F2DW(0.0))
        ss(dev, 0, **states)
        for x, y, size in boxes:
            tquad(dev, x - 0.5, y - 0.5, x + size - 0.5, y + size - 0.5)
        # magnified: what a MAXMIPLEVEL does to the mag filter's level
        tquad(dev, 47.5, 47.5, 63.5, 63.5, ((0.0, 0.0, 0.25, 0.25),))
        dev.dump(name)


# --- texture files ----------------------------------------------------------------------------------
TEXTURES_DIR = Path(__file__).resolve().parent.parent / "textures"


def _dxt_colour_blocks() -> list[bytes]:
    """Four DXT1 colour blocks (2x2 blocks of an 8x8 texture): endpoints of 0 or full channels, so the
    1/3 and 2/3 interpolants are exact (85, 170); one 3-colour block with transparent black."""
    red, green, blue, white = rgb565(31, 0, 0), rgb565(0, 63, 0), rgb565(0, 0, 31), rgb565(31, 63, 31)
    ramp = [[0, 2, 3, 1]] * 4
    diagonal = [[(x + y) % 4 for x in range(4)] for y in range(4)]
    return [
        colour_block(red, blue, ramp),
        colour_block(white, green, diagonal),
        colour_block(blue, white, [[3, 2, 1, 0], [0, 1, 2, 3], [1, 1, 2, 2], [3, 3, 0, 0]]),
        colour_block(green, red, [[0, 1, 2, 3]] * 4),  # c0 <= c1: 3 colours, index 3 transparent black
    ]


def write_texture_files(folder: Path = TEXTURES_DIR) -> None:
    """The DDS files ``texture_files`` loads (and a PNG), written by the scene's authoring."""
    levels = [TEXELS_4X4, np.array([[0xFF804020, 0x80FFFFFF], [0x40000000, 0xFF20A0E0]], np.uint32),
              np.array([[0xC0408040]], np.uint32)]
    write_dds(folder / "argb_mips.dds", 4, 4, [argb_bytes(level) for level in levels])
    blocks = _dxt_colour_blocks()
    dxt1 = [b"".join(blocks)]
    write_dds(folder / "dxt1.dds", 8, 8, dxt1, b"DXT1")
    alphas = [[[(x + 4 * y) for x in range(4)] for y in range(4)], [[15 - x for x in range(4)]] * 4,
              [[0, 15, 0, 15]] * 4, [[8] * 4] * 4]
    dxt3 = [b"".join(explicit_alpha_block(a) + c for a, c in zip(alphas, blocks, strict=True))]
    write_dds(folder / "dxt3.dds", 8, 8, dxt3, b"DXT3")
    alpha5 = [
        interpolated_alpha_block(252, 0, [[x + 4 * (y % 2) for x in range(4)] for y in range(4)]),
        interpolated_alpha_block(0, 250, [[(x + y) % 8 for x in range(4)] for y in range(4)]),
        interpolated_alpha_block(36, 252, [[0, 1, 2, 3], [4, 5, 6, 7], [7, 6, 5, 4], [3, 2, 1, 0]]),
        interpolated_alpha_block(255, 255, [[0] * 4] * 4),
    ]
    dxt5 = [b"".join(a + c for a, c in zip(alpha5, blocks, strict=True))]
    write_dds(folder / "dxt5.dds", 8, 8, dxt5, b"DXT5")
    # 8x8 RGBA PNG: D3DX builds its mip chain (a box filter)
    rgba = np.zeros((8, 8, 4), np.uint8)
    yy, xx = np.mgrid[0:8, 0:8]
    rgba[..., 0], rgba[..., 1], rgba[..., 2] = xx * 32 + 16, yy * 32 + 16, ((xx + yy) % 2) * 255
    rgba[..., 3] = 255 - (xx * 8 + yy * 16)
    Image.fromarray(rgba, "RGBA").save(folder / "gradient.png")


TEXTURE_FILES = ("argb_mips.dds", "dxt1.dds", "dxt3.dds", "dxt5.dds", "gradient.png")


@scene(32, 32)
def texture_files(dev: ScriptDevice) -> None:
    """D3DXCreateTextureFromFile of DDS files (A8R8G8B8 with mips, DXT1 with a 3-colour block, DXT3, DXT5)
    and a PNG (D3DX's mip chain): each level magnified POINT through MAXMIPLEVEL, colour and alpha."""
    write_texture_files()
    unlit(dev)
    ss(dev, 0, MAGFILTER=d3d9.D3DTEXF_POINT, MINFILTER=d3d9.D3DTEXF_POINT, MIPFILTER=d3d9.D3DTEXF_POINT)
    for file, levels in (("argb_mips.dds", 3), ("dxt1.dds", 1), ("dxt3.dds", 1), ("dxt5.dds", 1),
                         ("gradient.png", 4)):
        bind_file = script_d3dx.D3DXCreateTextureFromFile(dev, f"textures\\{file}")
        dev.SetTexture(0, bind_file)
        bind_file.Release()
        stem = file.split(".")[0]
        for level in range(levels):
            ss(dev, 0, MAXMIPLEVEL=level)
            for show in ("color", "alpha"):
                clear(dev, BLACK)
                reset_stages(dev, 2)
                tss(dev, 0, COLOROP=d3d9.D3DTOP_SELECTARG1, COLORARG1=TA)
                if show == "alpha":
                    show_alpha(dev, 1)
                tquad(dev, -0.5, -0.5, 31.5, 31.5)
                dev.dump(f"{stem}_level{level}_{show}")
    ss(dev, 0, MAXMIPLEVEL=0)
    dev.SetTexture(0, script_d3dx.D3DXCreateTextureFromFile(dev, "textures\\missing.dds"))
    clear(dev, BLACK)
    dev.dump("missing_file")


# --- texture coordinates ------------------------------------------------------------------------------
HALF_OFFSET = np.array([[0.5, 0, 0, 0], [0, -0.5, 0, 0], [0, 0, 1, 0], [0.5, 0.5, 0, 1]], dtype=np.float64)


@scene(64, 64)
def texture_texgen(dev: ScriptDevice) -> None:
    """Each D3DTSS_TCI mode on a D3DX sphere (CAMERASPACENORMAL, CAMERASPACEPOSITION,
    CAMERASPACEREFLECTIONVECTOR with and without LOCALVIEWER, SPHEREMAP) mapped by a texture matrix; PASSTHRU
    with an index remap on a projected quad."""
    unlit(dev)
    dev.SetRenderState(d3d9.D3DRS_CULLMODE, d3d9.D3DCULL_CCW)
    dev.SetRenderState(d3d9.D3DRS_ZENABLE, d3d9.D3DZB_TRUE)
    perspective(dev, (0.0, 0.0, -3.5))
    dev.SetTransform(d3d9.D3DTS_WORLD, np.eye(4))
    bind(dev, 0, TEXELS_4X4)
    point(dev, 0)
    tss(dev, 0, COLOROP=d3d9.D3DTOP_SELECTARG1, COLORARG1=TA)
    dev.SetTransform(d3d9.D3DTS_TEXTURE0, HALF_OFFSET)
    mesh = script_d3dx.D3DXCreateSphere(dev, 1.2, 24, 12)
    modes = (("cameraspacenormal", d3d9.D3DTSS_TCI_CAMERASPACENORMAL, True),
             ("cameraspaceposition", d3d9.D3DTSS_TCI_CAMERASPACEPOSITION, True),
             ("reflectionvector", d3d9.D3DTSS_TCI_CAMERASPACEREFLECTIONVECTOR, True),
             ("spheremap", d3d9.D3DTSS_TCI_SPHEREMAP, False))
    for name, mode, transformed in modes:
        for local in (True, False) if mode == d3d9.D3DTSS_TCI_CAMERASPACEREFLECTIONVECTOR else (True,):
            clear(dev, BLACK)
            dev.SetRenderState(d3d9.D3DRS_LOCALVIEWER, int(local))
            flags = d3d9.D3DTTFF_COUNT2 if transformed else d3d9.D3DTTFF_DISABLE
            tss(dev, 0, TEXCOORDINDEX=mode, TEXTURETRANSFORMFLAGS=flags)
            mesh.DrawSubset(0)
            dev.dump(name if local else f"{name}_nonlocal")
    mesh.Release()
    dev.SetRenderState(d3d9.D3DRS_LOCALVIEWER, d3d9.TRUE)
    # PASSTHRU of set 1 (index remap) on a projected quad; set 0 is a constant
    clear(dev, BLACK)
    tss(dev, 0, TEXCOORDINDEX=1, TEXTURETRANSFORMFLAGS=d3d9.D3DTTFF_DISABLE)
    corners = [(-1.1, 1.1, 0.0), (1.1, 1.1, 0.0), (-1.1, -1.1, 0.0), (1.1, -1.1, 0.0)]
    sets = [[(0.9, 0.9)] * 4, [(0.0, 0.0), (1.0, 0.0), (0.0, 1.0), (1.0, 1.0)]]
    words, fvf, stride = pack_vertices(corners, texcoords=sets)
    dev.SetFVF(fvf)
    dev.DrawPrimitiveUP(d3d9.D3DPT_TRIANGLESTRIP, 2, words, stride)
    dev.dump("passthru_index1")


TRANSFORM = np.array([[0.0, 1.0, 0.25, 0.5], [1.0, 0.0, 0.5, 0.25], [0.25, 0.5, 1.0, 0.5],
                      [0.1, 0.2, 0.5, 1.0]], dtype=np.float64)


@scene(32, 32)
def texture_transform(dev: ScriptDevice) -> None:
    """D3DTSS_TEXTURETRANSFORMFLAGS COUNT1..4 with and without PROJECTED on 1- to 4-component coordinates
    through a texture matrix, on a transformed quad; pretransformed vertices (the matrix ignored)."""
    unlit(dev)
    identity(dev)
    bind(dev, 0, TEXELS_4X4)
    point(dev, 0)
    ss(dev, 0, ADDRESSU=d3d9.D3DTADDRESS_CLAMP, ADDRESSV=d3d9.D3DTADDRESS_CLAMP)
    tss(dev, 0, COLOROP=d3d9.D3DTOP_SELECTARG1, COLORARG1=TA)
    dev.SetTransform(d3d9.D3DTS_TEXTURE0, TRANSFORM)
    corners = [(-1.0, 1.0, 0.5), (1.0, 1.0, 0.5), (-1.0, -1.0, 0.5), (1.0, -1.0, 0.5)]
    full = np.array([(0.05, 0.1, 0.9, 1.0), (0.95, 0.05, 0.6, 0.5), (0.1, 0.9, 0.3, 2.0),
                     (0.85, 0.95, 1.2, 1.5)])
    for size in (1, 2, 3, 4):
        words, fvf, stride = pack_vertices(corners, texcoords=[full[:, :size]])
        dev.SetFVF(fvf)
        for count in (0, 1, 2, 3, 4):
            for projected in (False, True):
                if projected and count < 2:
                    continue
                clear(dev, BLACK)
                flags = count | (d3d9.D3DTTFF_PROJECTED if projected else 0)
                tss(dev, 0, TEXTURETRANSFORMFLAGS=flags)
                dev.DrawPrimitiveUP(d3d9.D3DPT_TRIANGLESTRIP, 2, words, stride)
                dev.dump(f"tc{size}_count{count}{'_projected' if projected else ''}")
    # pretransformed: coordinates as given; PROJECTED still divides
    screen = [(-0.5, -0.5, 0.5), (31.5, -0.5, 0.5), (-0.5, 31.5, 0.5), (31.5, 31.5, 0.5)]
    for size, flags in ((2, d3d9.D3DTTFF_COUNT2), (3, d3d9.D3DTTFF_COUNT3 | d3d9.D3DTTFF_PROJECTED),
                        (4, d3d9.D3DTTFF_COUNT4 | d3d9.D3DTTFF_PROJECTED)):
        words, fvf, stride = pack_vertices(screen, rhw=True, texcoords=[full[:, :size]])
        dev.SetFVF(fvf)
        clear(dev, BLACK)
        tss(dev, 0, TEXTURETRANSFORMFLAGS=flags)
        dev.DrawPrimitiveUP(d3d9.D3DPT_TRIANGLESTRIP, 2, words, stride)
        dev.dump(f"pretransformed_tc{size}_flags{flags:x}")


@scene(64, 64)
def texture_lit(dev: ScriptDevice) -> None:
    """Textured lit geometry: texture x Gouraud lighting (MODULATE), specular added after the cascade
    (SPECULARENABLE), fog after it; SELECTARG1 TEXTURE ignores lighting but not specular."""
    dev.SetRenderState(d3d9.D3DRS_CULLMODE, d3d9.D3DCULL_NONE)
    identity(dev)
    bind(dev, 0, TEXELS_4X4)
    point(dev, 0)
    dev.SetMaterial(make_material((0.9, 0.8, 0.7, 1), (0.2, 0.2, 0.2, 1), (1, 1, 1, 1), (0, 0, 0, 0), 12))
    dev.SetRenderState(d3d9.D3DRS_AMBIENT, 0xFF202020)
    light = make_light(d3d9.D3DLIGHT_DIRECTIONAL, diffuse=(1, 1, 1, 1), specular=(1, 1, 1, 1),
                       direction=(-0.3, 0.4, 1))
    dev.SetLight(0, light)
    dev.LightEnable(0, d3d9.TRUE)
    points, indices = grid(8)
    normals = dome_normals(points)
    uv = np.column_stack([(points[:, 0] + 1) / 2 * 0.999, (1 - points[:, 1]) / 2 * 0.999])
    zs = 0.2 + 0.6 * (points[:, 0] + 1) / 2
    mesh = pack_vertices(np.column_stack([points, zs]), normals, texcoords=[uv])
    cases = [
        ("modulate", dict(COLOROP=d3d9.D3DTOP_MODULATE), False, False),
        ("modulate_specular", dict(COLOROP=d3d9.D3DTOP_MODULATE), True, False),
        ("selecttexture_specular", dict(COLOROP=d3d9.D3DTOP_SELECTARG1), True, False),
        ("modulate_specular_fog", dict(COLOROP=d3d9.D3DTOP_MODULATE), True, True),
        ("modulate2x_fog", dict(COLOROP=d3d9.D3DTOP_MODULATE2X), False, True),
    ]
    for name, states, specular, fog in cases:
        clear(dev, 0xFF000040)
        reset_stages(dev, 1)
        tss(dev, 0, COLORARG1=TA, COLORARG2=CUR, **states)
        dev.SetRenderState(d3d9.D3DRS_SPECULARENABLE, int(specular))
        dev.SetRenderState(d3d9.D3DRS_FOGENABLE, int(fog))
        dev.SetRenderState(d3d9.D3DRS_FOGVERTEXMODE, d3d9.D3DFOG_LINEAR)
        dev.SetRenderState(d3d9.D3DRS_FOGCOLOR, 0xFF4080FF)
        dev.SetRenderState(d3d9.D3DRS_FOGSTART, F2DW(0.1))
        dev.SetRenderState(d3d9.D3DRS_FOGEND, F2DW(0.9))
        draw_indexed(dev, *mesh, indices)
        dev.dump(name)


@scene(32, 32)
def clears_viewport(dev: ScriptDevice) -> None:
    """Clear of the target only (clearx), of rectangles (clearr), inside a viewport (viewport)."""
    unlit(dev)
    dev.Clear(0, None, d3d9.D3DCLEAR_TARGET, 0xFF204060, 1.0, 0)
    dev.Clear(2, [(2, 2, 10, 12), (20, 4, 40, 9)], d3d9.D3DCLEAR_TARGET | d3d9.D3DCLEAR_ZBUFFER, 0xFFC08040,
              1.0, 0)
    dev.SetViewport(D3DVIEWPORT9(X=8, Y=14, Width=16, Height=12, MinZ=0.0, MaxZ=1.0))
    dev.Clear(0, None, d3d9.D3DCLEAR_TARGET | d3d9.D3DCLEAR_STENCIL, 0xFF30A030, 1.0, 5)
    dev.Clear(1, [(0, 0, 12, 18)], d3d9.D3DCLEAR_TARGET, 0xFFFFFFFF, 1.0, 0)
    tquad(dev, 0.0, 0.0, 40.0, 40.0, (), diffuse=0xFFFF0000)
    dev.dump("viewport_and_rects")
