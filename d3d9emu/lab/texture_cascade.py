"""The texture cascade lab's figures: what each D3DTOP makes of a texture and the diffuse colour, rendered.

``python -m d3d9emu.lab.texture_cascade [--out docs/labs/images] [--backend gl|reference]`` writes
one 64 x 64 image per case (``cascade_<label>.png``), a labelled contact sheet
(``texture_cascade.png``) and the lab page docs/labs/texture_cascade.md. Every case draws one
pretransformed quad: stage 0's COLORARG1 is the texture (an orange and blue checker whose alpha rises
from 0 at the left to 1 at the right), COLORARG2 the diffuse colour (white with alpha 1 at the top to
magenta with alpha 0 at the bottom), COLORARG0 and the BLENDFACTORALPHA factor D3DRS_TEXTUREFACTOR
(grey 0x40 with alpha 0x80). ``expected_rgb`` computes each case's image from the same inputs with the
D3DTEXTUREOP equations in float64, independently of the shader code, for the lab's test.
"""

from __future__ import annotations

import argparse
import os
import sys
import textwrap
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from PIL import Image, ImageDraw

from ..constants import (
    D3DCLEAR_TARGET,
    D3DFMT_A8R8G8B8,
    D3DFVF_DIFFUSE,
    D3DFVF_TEX1,
    D3DFVF_XYZRHW,
    D3DPOOL_MANAGED,
    D3DPT_TRIANGLESTRIP,
    D3DRS_LIGHTING,
    D3DRS_TEXTUREFACTOR,
    D3DTA_ALPHAREPLICATE,
    D3DTA_COMPLEMENT,
    D3DTA_CURRENT,
    D3DTA_DIFFUSE,
    D3DTA_TEMP,
    D3DTA_TEXTURE,
    D3DTA_TFACTOR,
    D3DTOP_ADD,
    D3DTOP_ADDSIGNED,
    D3DTOP_ADDSIGNED2X,
    D3DTOP_ADDSMOOTH,
    D3DTOP_BLENDCURRENTALPHA,
    D3DTOP_BLENDDIFFUSEALPHA,
    D3DTOP_BLENDFACTORALPHA,
    D3DTOP_BLENDTEXTUREALPHA,
    D3DTOP_BLENDTEXTUREALPHAPM,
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
    D3DTOP_PREMODULATE,
    D3DTOP_SELECTARG1,
    D3DTOP_SELECTARG2,
    D3DTOP_SUBTRACT,
    D3DTSS_ALPHAOP,
    D3DTSS_COLORARG0,
    D3DTSS_COLORARG1,
    D3DTSS_COLORARG2,
    D3DTSS_COLOROP,
    D3DTSS_RESULTARG,
    FALSE,
)
from ..device import IDirect3DDevice9
from ..headless import headless_device, to_rgb_array
from ..progress import progress

SIZE = 64  # each case's image, in pixels
TEXTURE_SIZE = 32  # the checker texture: every texel covers 2 x 2 pixels, sampled at its centre
SQUARE = 8  # texels per checker square
ORANGE = (255, 140, 0)
BLUE = (30, 110, 230)
DIFFUSE_TOP = 0xFFFFFFFF  # white, alpha 1
DIFFUSE_BOTTOM = 0x00C81E78  # magenta (200, 30, 120), alpha 0
TEXTURE_FACTOR = 0x80404040  # grey 64/255, alpha 128/255

Setup = Callable[[IDirect3DDevice9], None]


@dataclass(frozen=True)
class Case:
    """One image: stage 0's colour op and arguments (and what more stages do), with its equation."""

    label: str
    title: str
    equation: str  # markdown: R is the result, A0 A1 A2 the arguments, .a an alpha
    op: int
    arg1: int = D3DTA_TEXTURE
    arg2: int = D3DTA_DIFFUSE
    arg0: int = D3DTA_TFACTOR
    more: Setup | None = None  # further stages, set after stage 0


def _temp_then_add(device: IDirect3DDevice9) -> None:
    """Stage 0 writes the texture to TEMP; stage 1 modulates diffuse by TFACTOR into CURRENT; stage 2
    adds TEMP."""
    device.SetTextureStageState(0, D3DTSS_RESULTARG, D3DTA_TEMP)
    for stage, (op, arg1, arg2) in ((1, (D3DTOP_MODULATE, D3DTA_DIFFUSE, D3DTA_TFACTOR)),
                                    (2, (D3DTOP_ADD, D3DTA_TEMP, D3DTA_CURRENT))):  # fmt: skip
        device.SetTextureStageState(stage, D3DTSS_COLOROP, op)
        device.SetTextureStageState(stage, D3DTSS_COLORARG1, arg1)
        device.SetTextureStageState(stage, D3DTSS_COLORARG2, arg2)
        device.SetTextureStageState(stage, D3DTSS_ALPHAOP, D3DTOP_SELECTARG1)


INPUTS: tuple[Case, ...] = (
    Case("texture", "TEXTURE", "the texel's rgb", D3DTOP_SELECTARG1),
    Case("texture_alpha", "TEXTURE | ALPHAREPLICATE", "the texel's alpha in r, g and b",
         D3DTOP_SELECTARG1, arg1=D3DTA_TEXTURE | D3DTA_ALPHAREPLICATE),  # fmt: skip
    Case("diffuse", "DIFFUSE", "the interpolated vertex colour", D3DTOP_SELECTARG1, arg1=D3DTA_DIFFUSE),
    Case("diffuse_alpha", "DIFFUSE | ALPHAREPLICATE", "the vertex alpha in r, g and b", D3DTOP_SELECTARG1,
         arg1=D3DTA_DIFFUSE | D3DTA_ALPHAREPLICATE),  # fmt: skip
    Case("texture_complement", "TEXTURE | COMPLEMENT", "1 - the texel", D3DTOP_SELECTARG1,
         arg1=D3DTA_TEXTURE | D3DTA_COMPLEMENT),  # fmt: skip
)

OPERATIONS: tuple[Case, ...] = (
    Case("disable", "DISABLE (stage 0)", "R = DIFFUSE: no stage runs, no texture is read", D3DTOP_DISABLE),
    Case("selectarg1", "SELECTARG1", "R = A1", D3DTOP_SELECTARG1),
    Case("selectarg2", "SELECTARG2", "R = A2", D3DTOP_SELECTARG2),
    Case("modulate", "MODULATE", "R = A1 A2", D3DTOP_MODULATE),
    Case("modulate2x", "MODULATE2X", "R = 2 A1 A2", D3DTOP_MODULATE2X),
    Case("modulate4x", "MODULATE4X", "R = 4 A1 A2", D3DTOP_MODULATE4X),
    Case("add", "ADD", "R = A1 + A2", D3DTOP_ADD),
    Case("addsigned", "ADDSIGNED", "R = A1 + A2 - 0.5", D3DTOP_ADDSIGNED),
    Case("addsigned2x", "ADDSIGNED2X", "R = 2 (A1 + A2 - 0.5)", D3DTOP_ADDSIGNED2X),
    Case("subtract", "SUBTRACT", "R = A1 - A2", D3DTOP_SUBTRACT),
    Case("addsmooth", "ADDSMOOTH", "R = A1 + A2 - A1 A2 = A1 + (1 - A1) A2", D3DTOP_ADDSMOOTH),
    Case("blenddiffusealpha", "BLENDDIFFUSEALPHA", "R = A1 D.a + A2 (1 - D.a), D the diffuse colour",
         D3DTOP_BLENDDIFFUSEALPHA),  # fmt: skip
    Case("blendtexturealpha", "BLENDTEXTUREALPHA", "R = A1 T.a + A2 (1 - T.a), T this stage's texel",
         D3DTOP_BLENDTEXTUREALPHA),  # fmt: skip
    Case("blendfactoralpha", "BLENDFACTORALPHA", "R = A1 F.a + A2 (1 - F.a), F = D3DRS_TEXTUREFACTOR",
         D3DTOP_BLENDFACTORALPHA),  # fmt: skip
    Case("blendtexturealphapm", "BLENDTEXTUREALPHAPM", "R = A1 + A2 (1 - T.a): A1 premultiplied by its alpha",
         D3DTOP_BLENDTEXTUREALPHAPM),  # fmt: skip
    Case("blendcurrentalpha", "BLENDCURRENTALPHA",
         "R = A1 C.a + A2 (1 - C.a), C the current colour (at stage 0, the diffuse colour)",
         D3DTOP_BLENDCURRENTALPHA),  # fmt: skip
    Case("premodulate", "PREMODULATE", "R = CURRENT: no D3D9 driver offers it (TextureOpCaps), and real D3D9"
         " passes the current colour on (the oracle's scene texture_premodulate_bump)",
         D3DTOP_PREMODULATE),  # fmt: skip
    Case("modulatealpha_addcolor", "MODULATEALPHA_ADDCOLOR", "R = A1 + A1.a A2",
         D3DTOP_MODULATEALPHA_ADDCOLOR),  # fmt: skip
    Case("modulatecolor_addalpha", "MODULATECOLOR_ADDALPHA", "R = A1 A2 + A1.a",
         D3DTOP_MODULATECOLOR_ADDALPHA),  # fmt: skip
    Case("modulateinvalpha_addcolor", "MODULATEINVALPHA_ADDCOLOR", "R = (1 - A1.a) A2 + A1",
         D3DTOP_MODULATEINVALPHA_ADDCOLOR),  # fmt: skip
    Case("modulateinvcolor_addalpha", "MODULATEINVCOLOR_ADDALPHA", "R = (1 - A1) A2 + A1.a",
         D3DTOP_MODULATEINVCOLOR_ADDALPHA),  # fmt: skip
    Case("dotproduct3", "DOTPRODUCT3",
         "R = 4 ((A1.r - 0.5)(A2.r - 0.5) + (A1.g - 0.5)(A2.g - 0.5) + (A1.b - 0.5)(A2.b - 0.5)) in r, g, b"
         " (and alpha)", D3DTOP_DOTPRODUCT3),  # fmt: skip
    Case("multiplyadd", "MULTIPLYADD (A0 = TFACTOR)", "R = A0 + A1 A2", D3DTOP_MULTIPLYADD),
    Case("lerp", "LERP (A0 = TFACTOR)", "R = A0 A1 + (1 - A0) A2", D3DTOP_LERP),
    Case("modulate_complement", "MODULATE, A1 = TEXTURE | COMPLEMENT", "R = (1 - T) A2", D3DTOP_MODULATE,
         arg1=D3DTA_TEXTURE | D3DTA_COMPLEMENT),  # fmt: skip
    Case("modulate_alphareplicate", "MODULATE, A1 = TEXTURE | ALPHAREPLICATE", "R = T.a A2", D3DTOP_MODULATE,
         arg1=D3DTA_TEXTURE | D3DTA_ALPHAREPLICATE),  # fmt: skip
    Case("temp_three_stages", "stage 0 -> TEMP; 1: MODULATE(DIFFUSE, TFACTOR); 2: ADD(TEMP, CURRENT)",
         "R = T + D F: stage 0 writes the texel to TEMP (RESULTARG), CURRENT still holds D for stage 1",
         D3DTOP_SELECTARG1, more=_temp_then_add),  # fmt: skip
)

CASES: tuple[Case, ...] = INPUTS + OPERATIONS


# --- the inputs ---------------------------------------------------------------------------------
def texture_argb() -> np.ndarray:
    """The texture's texels, (32, 32, 4) uint8 (a, r, g, b)."""
    y, x = np.mgrid[0:TEXTURE_SIZE, 0:TEXTURE_SIZE]
    checker = ((x // SQUARE + y // SQUARE) % 2).astype(bool)
    rgb = np.where(checker[..., None], np.array(BLUE, np.uint8), np.array(ORANGE, np.uint8))
    alpha = np.rint(255 * x / (TEXTURE_SIZE - 1)).astype(np.uint8)
    return np.concatenate([alpha[..., None], rgb], axis=-1)


def _unpack(color: int) -> np.ndarray:
    """A D3DCOLOR as float64 (r, g, b, a) in [0, 1]."""
    return np.array([(color >> 16) & 255, (color >> 8) & 255, color & 255, color >> 24], np.float64) / 255


def input_rgba() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """What the stages read at each pixel centre, float64 (SIZE, SIZE, 4) rgba: the texel, the diffuse
    colour (the quad's vertex colours interpolated in y: pixel row j lies (j + 0.5) / SIZE of the way
    down), and D3DRS_TEXTUREFACTOR."""
    argb = texture_argb().astype(np.float64) / 255
    texel = argb[..., [1, 2, 3, 0]].repeat(SIZE // TEXTURE_SIZE, axis=0).repeat(SIZE // TEXTURE_SIZE, axis=1)
    t = ((np.arange(SIZE) + 0.5) / SIZE)[:, None, None]
    diffuse = np.broadcast_to(_unpack(DIFFUSE_TOP) + (_unpack(DIFFUSE_BOTTOM) - _unpack(DIFFUSE_TOP)) * t,
                              (SIZE, SIZE, 4))  # fmt: skip
    factor = np.broadcast_to(_unpack(TEXTURE_FACTOR), (SIZE, SIZE, 4))
    return texel, diffuse, factor


def _argument(arg: int, texel: np.ndarray, diffuse: np.ndarray, factor: np.ndarray) -> np.ndarray:
    source = {D3DTA_TEXTURE: texel, D3DTA_DIFFUSE: diffuse, D3DTA_CURRENT: diffuse, D3DTA_TFACTOR: factor}[
        arg & 0xF
    ]
    value = np.array(source)
    if arg & D3DTA_COMPLEMENT:
        value = 1.0 - value
    if arg & D3DTA_ALPHAREPLICATE:
        value = np.repeat(value[..., 3:4], 4, axis=-1)
    return value


def expected_rgb(case: Case) -> np.ndarray:
    """The case's image from the D3DTEXTUREOP equations in float64, (SIZE, SIZE, 3) in [0, 1]."""
    texel, diffuse, factor = input_rgba()
    if case.label == "temp_three_stages":
        return np.clip(texel[..., :3] + diffuse[..., :3] * factor[..., :3], 0, 1)
    a0, a1, a2 = (
        _argument(arg, texel, diffuse, factor)[..., :3] for arg in (case.arg0, case.arg1, case.arg2)
    )
    alpha1 = _argument(case.arg1, texel, diffuse, factor)[..., 3:4]
    blend = {D3DTOP_BLENDDIFFUSEALPHA: diffuse, D3DTOP_BLENDTEXTUREALPHA: texel,
             D3DTOP_BLENDFACTORALPHA: factor, D3DTOP_BLENDCURRENTALPHA: diffuse}  # fmt: skip
    op = case.op
    if op in blend:
        result = a1 * blend[op][..., 3:4] + a2 * (1 - blend[op][..., 3:4])
    else:
        result = {
            D3DTOP_DISABLE: diffuse[..., :3],
            D3DTOP_SELECTARG1: a1,
            D3DTOP_PREMODULATE: diffuse[..., :3],  # CURRENT, which is the diffuse colour at stage 0
            D3DTOP_SELECTARG2: a2,
            D3DTOP_MODULATE: a1 * a2,
            D3DTOP_MODULATE2X: 2 * a1 * a2,
            D3DTOP_MODULATE4X: 4 * a1 * a2,
            D3DTOP_ADD: a1 + a2,
            D3DTOP_ADDSIGNED: a1 + a2 - 0.5,
            D3DTOP_ADDSIGNED2X: 2 * (a1 + a2 - 0.5),
            D3DTOP_SUBTRACT: a1 - a2,
            D3DTOP_ADDSMOOTH: a1 + a2 - a1 * a2,
            D3DTOP_BLENDTEXTUREALPHAPM: a1 + a2 * (1 - texel[..., 3:4]),
            D3DTOP_MODULATEALPHA_ADDCOLOR: a1 + alpha1 * a2,
            D3DTOP_MODULATECOLOR_ADDALPHA: a1 * a2 + alpha1,
            D3DTOP_MODULATEINVALPHA_ADDCOLOR: (1 - alpha1) * a2 + a1,
            D3DTOP_MODULATEINVCOLOR_ADDALPHA: (1 - a1) * a2 + alpha1,
            D3DTOP_DOTPRODUCT3: np.repeat(4 * ((a1 - 0.5) * (a2 - 0.5)).sum(axis=-1, keepdims=True), 3, -1),
            D3DTOP_MULTIPLYADD: a0 + a1 * a2,
            D3DTOP_LERP: a0 * a1 + (1 - a0) * a2,
        }[op]
    return np.clip(result, 0, 1)


# --- rendering ----------------------------------------------------------------------------------
def _quad() -> np.ndarray:
    """The pretransformed quad over the whole target (pixel centres at integers: edges at -0.5)."""
    vertex = np.dtype([("position", "<f4", (3,)), ("rhw", "<f4"), ("diffuse", "<u4"), ("tex0", "<f4", (2,))])
    lo, hi = -0.5, SIZE - 0.5
    corners = [((lo, lo, 0.5), 1.0, DIFFUSE_TOP, (0, 0)), ((hi, lo, 0.5), 1.0, DIFFUSE_TOP, (1, 0)),
               ((lo, hi, 0.5), 1.0, DIFFUSE_BOTTOM, (0, 1)), ((hi, hi, 0.5), 1.0, DIFFUSE_BOTTOM, (1, 1))]
    return np.array(corners, dtype=vertex)


def make_device(backend: str | None = None) -> IDirect3DDevice9:
    """A SIZE x SIZE device with the checker texture on stage 0, unlit, TFACTOR set."""
    device = headless_device(SIZE, SIZE, backend=backend, depth_format=None)
    texture = device.CreateTexture(TEXTURE_SIZE, TEXTURE_SIZE, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, None)
    rect = texture.LockRect(0, None, 0)
    argb = texture_argb().astype(np.uint32)
    rows = rect.pBits.view(np.uint32)
    rows[:, :TEXTURE_SIZE] = (argb[..., 0] << 24) | (argb[..., 1] << 16) | (argb[..., 2] << 8) | argb[..., 3]
    texture.UnlockRect(0)
    device.SetTexture(0, texture)
    texture.Release()  # the device holds it while bound
    device.SetRenderState(D3DRS_LIGHTING, FALSE)
    device.SetRenderState(D3DRS_TEXTUREFACTOR, TEXTURE_FACTOR)
    return device


def render(device: IDirect3DDevice9, case: Case) -> np.ndarray:
    """The case drawn on a device from make_device, (SIZE, SIZE, 3) uint8."""
    for stage in range(1, 4):
        device.SetTextureStageState(stage, D3DTSS_COLOROP, D3DTOP_DISABLE)
        device.SetTextureStageState(stage, D3DTSS_ALPHAOP, D3DTOP_DISABLE)
    device.SetTextureStageState(0, D3DTSS_RESULTARG, D3DTA_CURRENT)
    device.SetTextureStageState(0, D3DTSS_COLOROP, case.op)
    device.SetTextureStageState(0, D3DTSS_COLORARG0, case.arg0)
    device.SetTextureStageState(0, D3DTSS_COLORARG1, case.arg1)
    device.SetTextureStageState(0, D3DTSS_COLORARG2, case.arg2)
    device.SetTextureStageState(0, D3DTSS_ALPHAOP, D3DTOP_SELECTARG1)
    if case.more is not None:
        case.more(device)
    device.Clear(0, None, D3DCLEAR_TARGET, 0xFF000000, 1.0, 0)
    device.BeginScene()
    device.SetFVF(D3DFVF_XYZRHW | D3DFVF_DIFFUSE | D3DFVF_TEX1)
    quad = _quad()
    device.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, quad, quad.dtype.itemsize)
    device.EndScene()
    return to_rgb_array(device)


def contact_sheet(images: dict[str, np.ndarray], columns: int = 6, scale: int = 2) -> Image.Image:
    """The images side by side, each under its case's label, enlarged ``scale`` times (nearest)."""
    tile_w, tile_h, caption = SIZE * scale, SIZE * scale, 14
    rows = (len(images) + columns - 1) // columns
    sheet = Image.new("RGB", (columns * (tile_w + 8) + 8, rows * (tile_h + caption + 8) + 8), (255, 255, 255))
    draw = ImageDraw.Draw(sheet)
    for k, (label, image) in enumerate(images.items()):
        x, y = 8 + (k % columns) * (tile_w + 8), 8 + (k // columns) * (tile_h + caption + 8)
        draw.text((x, y), label[:24], fill=(0, 0, 0))
        sheet.paste(Image.fromarray(image, "RGB").resize((tile_w, tile_h), Image.NEAREST), (x, y + caption))
    return sheet


def write_figures(out: str, backend: str | None = None) -> dict[str, np.ndarray]:
    """Renders every case into ``out``: cascade_<label>.png each, and texture_cascade.png."""
    os.makedirs(out, exist_ok=True)
    device = make_device(backend)
    images: dict[str, np.ndarray] = {}
    for case in progress(CASES, label="texture cascade"):
        images[case.label] = render(device, case)
        Image.fromarray(images[case.label], "RGB").save(os.path.join(out, f"cascade_{case.label}.png"),
                                                        optimize=True)  # fmt: skip
    contact_sheet(images).save(os.path.join(out, "texture_cascade.png"), optimize=True)
    device.Release()
    return images


PAGE = os.path.join("docs", "labs", "texture_cascade.md")


def _cell(text: str) -> str:
    return text.replace("|", "\\|")


def _paragraph(*parts: str) -> list[str]:
    """One markdown paragraph from its parts, wrapped at 104 columns."""
    return [*textwrap.wrap(" ".join(parts), 104), ""]


def cascade_markdown() -> str:
    """docs/labs/texture_cascade.md: the lab's steps and one table row per case, with its equation."""
    def rows(cases: tuple[Case, ...]) -> list[str]:
        return [f"| {_cell(c.title)} | {_cell(c.equation)} | ![{c.label}](images/cascade_{c.label}.png) |"
                for c in cases]  # fmt: skip

    steps = (
        "Before rendering, predict the colour of the top-left square (orange texel, alpha near 0; white "
        "diffuse) and of the bottom-right square (blue texel, alpha near 1; magenta diffuse, alpha near 0) "
        "for `MODULATE`, `ADD`, `ADDSIGNED`, `BLENDTEXTUREALPHA` and `BLENDDIFFUSEALPHA`. Where does "
        "saturation change the answer?",
        "Render a case with `render(make_device(), case)` (`d3d9emu.lab.texture_cascade`) and compare a "
        "pixel with your prediction; `device.emu.shader_source()` shows the stage's generated code.",
        "`SUBTRACT` of (TEXTURE, DIFFUSE) is almost black: why? Swap the arguments (ARG1 = DIFFUSE).",
        "`DOTPRODUCT3` treats colours as vectors in [-1, 1]: which inputs give white? (It is the operation "
        "of normal-map lighting: a normal map as the texture, the light direction in TFACTOR.)",
        "Build the last row's three-stage cascade yourself, then change stage 2 to `D3DTOP_MODULATE`.",
    )
    lines = [
        "# Lab 5: the texture cascade",
        "",
        *_paragraph(
            "**Goal.** See what each texture operation (`D3DTOP_*`) of a texture stage makes of its",
            "arguments, and predict a pixel from the equation before rendering it.",
        ),
        *_paragraph(
            "Generated by `python -m d3d9emu.lab.texture_cascade`, which renders",
            "every image below with the",
            "emulator and writes this page; tests/test_texture_cascade_lab.py renders each case on both",
            "backends and checks it against the equation evaluated in float64 (measured: within 1/255).",
        ),
        "## How a stage computes",
        "",
        *_paragraph(
            "Each of the eight stages computes `R = OP(ARG1, ARG2)` (with `ARG0` too for `MULTIPLYADD` and",
            "`LERP`) on rgb with `D3DTSS_COLOROP` and on alpha with",
            "`D3DTSS_ALPHAOP`, saturates R to [0, 1]",
            "and writes it to CURRENT (or to TEMP with `D3DTSS_RESULTARG`). CURRENT starts as the diffuse",
            "colour: the vertex colour, or the lit colour when lighting is on. The",
            "first stage whose `COLOROP`",
            "is `D3DTOP_DISABLE` ends the cascade; then the specular colour is added",
            "(`D3DRS_SPECULARENABLE`), then fog. The arguments are",
            "`D3DTA_DIFFUSE`, `CURRENT`, `TEXTURE` (this",
            "stage's texel), `TFACTOR` (`D3DRS_TEXTUREFACTOR`), `SPECULAR`, `TEMP` and `CONSTANT`",
            "(`D3DTSS_CONSTANT`), each optionally with `D3DTA_COMPLEMENT` (1 - x)",
            "or `D3DTA_ALPHAREPLICATE`",
            "(x.a in every channel).",
        ),
        "## The inputs",
        "",
        *_paragraph(
            f"Every image is one {SIZE} x {SIZE} quad, pretransformed and unlit. Unless its row says",
            "otherwise, stage 0 has ARG1 = `D3DTA_TEXTURE`: a checker of orange (255, 140, 0) and blue",
            f"(30, 110, 230) squares, {TEXTURE_SIZE} x {TEXTURE_SIZE} texels,",
            "point-sampled, its alpha rising",
            "from 0 at the left edge to 1 at the right; ARG2 = `D3DTA_DIFFUSE`:",
            "white with alpha 1 at the top",
            "to magenta (200, 30, 120) with alpha 0 at the bottom; ARG0 = `D3DTA_TFACTOR` = 0x80404040",
            "(grey 0.25, alpha 0.5). In the equations T is the texel, D the diffuse colour, F the texture",
            "factor and `.a` an alpha.",
        ),
        "| argument | what it reads | image |",
        "| --- | --- | --- |",
        *rows(INPUTS),
        "",
        "## The operations",
        "",
        "| operation | equation (per channel, then saturated) | image |",
        "| --- | --- | --- |",
        *rows(OPERATIONS),
        "",
        "All of them at once:",
        "",
        "![the contact sheet](images/texture_cascade.png)",
        "",
        "## Steps",
        "",
        *(line for k, step in enumerate(steps, 1)
          for line in textwrap.wrap(step, 104, initial_indent=f"{k}. ", subsequent_indent="   ")),
        "",
        "## How the teacher grades it",
        "",
        *_paragraph(
            "Give the student a case (an operation and its arguments) and a pixel; the answer is",
            "`expected_rgb(case)` at that pixel, which the emulator's image matches within 1/255.",
        ),
    ]
    return "\n".join(lines).rstrip("\n") + "\n"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=os.path.join("docs", "labs", "images"))
    parser.add_argument("--backend", default=None, help='"gl" (default) or "reference"')
    parser.add_argument("--page", default=PAGE, help="the lab page to write")
    args = parser.parse_args(argv)
    images = write_figures(args.out, args.backend)
    with open(args.page, "w", encoding="utf-8") as page:
        page.write(cascade_markdown())
    worst = max(
        int(np.abs(images[c.label].astype(np.int16) - np.rint(expected_rgb(c) * 255).astype(np.int16)).max())
        for c in CASES
    )
    print(f"wrote {args.page}, and {len(images)} images and texture_cascade.png to {args.out}; largest "
          f"difference from the float64 equations: {worst}/255")  # fmt: skip
    return 0


if __name__ == "__main__":
    sys.exit(main())
