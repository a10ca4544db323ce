"""The texture-stage part of the shader key: the active stages of the cascade, canonical.

Only what changes the generated code is kept: each active stage's operations, the arguments they read
(with their modifiers), where the result goes, the texture type it samples and where its coordinates
come from. Stages after the first DISABLE, arguments an operation does not read, and sampler states
(GL sampler objects, not code) leave no trace here.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from enum import IntEnum
from typing import Any

from ..constants import (
    D3DRS_WRAP0,
    D3DRS_WRAP8,
    D3DSAMP_SRGBTEXTURE,
    D3DTA_ALPHAREPLICATE,
    D3DTA_COMPLEMENT,
    D3DTA_CURRENT,
    D3DTA_DIFFUSE,
    D3DTA_SELECTMASK,
    D3DTA_TEMP,
    D3DTA_TEXTURE,
    D3DTOP_ADD,
    D3DTOP_ADDSIGNED,
    D3DTOP_ADDSIGNED2X,
    D3DTOP_ADDSMOOTH,
    D3DTOP_BLENDTEXTUREALPHA,
    D3DTOP_BLENDTEXTUREALPHAPM,
    D3DTOP_BUMPENVMAP,
    D3DTOP_BUMPENVMAPLUMINANCE,
    D3DTOP_DISABLE,
    D3DTOP_DOTPRODUCT3,
    D3DTOP_LERP,
    D3DTOP_MODULATE,
    D3DTOP_MODULATE2X,
    D3DTOP_MODULATE4X,
    D3DTOP_MULTIPLYADD,
    D3DTOP_PREMODULATE,
    D3DTOP_SELECTARG1,
    D3DTOP_SELECTARG2,
    D3DTSS_ALPHAARG0,
    D3DTSS_ALPHAARG1,
    D3DTSS_ALPHAARG2,
    D3DTSS_ALPHAOP,
    D3DTSS_COLORARG0,
    D3DTSS_COLORARG1,
    D3DTSS_COLORARG2,
    D3DTSS_COLOROP,
    D3DTSS_RESULTARG,
    D3DTSS_TEXCOORDINDEX,
    D3DTSS_TEXTURETRANSFORMFLAGS,
    D3DTTFF_PROJECTED,
)
from ..fvf import VertexLayout
from ..state import MAX_TEXTURE_STAGES, DeviceState

NO_ARG = -1
"""An argument slot the operation does not read."""

LAST_OP = D3DTOP_LERP
_TWO_ARGUMENTS = frozenset(range(D3DTOP_MODULATE, D3DTOP_BUMPENVMAP)) | {D3DTOP_DOTPRODUCT3}
_THREE_ARGUMENTS = frozenset({D3DTOP_MULTIPLYADD, D3DTOP_LERP})
_NO_ARGUMENTS = frozenset({D3DTOP_BUMPENVMAP, D3DTOP_BUMPENVMAPLUMINANCE})
_COMMUTATIVE = frozenset(
    {
        D3DTOP_MODULATE,
        D3DTOP_MODULATE2X,
        D3DTOP_MODULATE4X,
        D3DTOP_ADD,
        D3DTOP_ADDSIGNED,
        D3DTOP_ADDSIGNED2X,
        D3DTOP_ADDSMOOTH,
        D3DTOP_DOTPRODUCT3,
    }
)
_READS_TEXTURE_ALPHA = frozenset({D3DTOP_BLENDTEXTUREALPHA, D3DTOP_BLENDTEXTUREALPHAPM})
_ARGUMENT_BITS = D3DTA_SELECTMASK | D3DTA_COMPLEMENT | D3DTA_ALPHAREPLICATE


class TextureKind(IntEnum):
    """What a stage samples: no texture, a 2D texture, a cube map, a volume texture."""

    NONE = 0
    TEX2D = 1
    CUBE = 2
    VOLUME = 3


class TexCoordSource(IntEnum):
    """D3DTSS_TEXCOORDINDEX's generation mode (its high word) without the D3DTSS_TCI_ prefix."""

    PASSTHRU = 0
    CAMERASPACENORMAL = 1
    CAMERASPACEPOSITION = 2
    CAMERASPACEREFLECTIONVECTOR = 3
    SPHEREMAP = 4


@dataclass(frozen=True, slots=True)
class TexCoordKey:
    """Where a stage's texture coordinates come from and how they are transformed.

    ``index``: the vertex's coordinate set (PASSTHRU), ``components`` its floats in the FVF (0: the
    vertex lacks that set); ``count``: D3DTTFF_COUNTn (0 = DISABLE); ``transform``: the stage's
    D3DTS_TEXTUREn multiplies the coordinates; ``projected``: D3DTTFF_PROJECTED; ``wrap``: bit k set
    where component k (u, v, w, q) of the interpolated coordinates wraps (D3DRS_WRAPn), only the
    components that exist and that sampling reads.
    """

    source: TexCoordSource
    index: int
    components: int
    count: int
    transform: bool
    projected: bool
    wrap: int = 0


@dataclass(frozen=True, slots=True)
class StageKey:
    """One active stage of the cascade. Argument triples are (ARG0, ARG1, ARG2), NO_ARG where unread.

    A DOTPRODUCT3 colour op also writes the alpha (its alpha half here is the identity); a BUMPENVMAP or
    BUMPENVMAPLUMINANCE stage writes nothing and only moves the next stage's coordinates.
    """

    stage: int  # the D3D9 stage number: its texture, coordinates, matrix and constants
    color_op: int
    color_args: tuple[int, int, int]
    alpha_op: int
    alpha_args: tuple[int, int, int]
    result_temp: bool = False
    texture: TextureKind = TextureKind.NONE
    texcoord: TexCoordKey | None = None
    srgb: bool = False

    def describe(self) -> str:
        parts = [
            f"stage={self.stage}",
            f"color={self.color_op}{_args(self.color_args)}",
            f"alpha={self.alpha_op}{_args(self.alpha_args)}",
        ]
        if self.result_temp:
            parts.append("result=TEMP")
        if self.texture is not TextureKind.NONE:
            parts.append(f"texture={self.texture.name}")
        if self.texcoord is not None:
            tc = self.texcoord
            parts.append(
                f"coords={tc.source.name}:{tc.index}/{tc.components}"
                + (f",count{tc.count}" if tc.count else "")
                + (",matrix" if tc.transform else "")
                + (",projected" if tc.projected else "")
                + (f",wrap={''.join(c for k, c in enumerate('uvwq') if tc.wrap >> k & 1)}" if tc.wrap else "")
            )
        if self.srgb:
            parts.append("srgb")
        return "(" + " ".join(parts) + ")"


def _args(args: tuple[int, int, int]) -> str:
    return "[" + ",".join(f"{a:#x}" for a in args if a != NO_ARG) + "]"


def argument_reads(op: int) -> tuple[bool, bool, bool]:
    """Which of ARG0, ARG1, ARG2 the D3DTEXTUREOP ``op`` reads."""
    if op == D3DTOP_SELECTARG1:
        return (False, True, False)
    if op == D3DTOP_SELECTARG2:
        return (False, False, True)
    if op in _THREE_ARGUMENTS:
        return (True, True, True)
    if op in _TWO_ARGUMENTS:
        return (False, True, True)
    return (False, False, False)


def reads_texture(op: int, args: tuple[int, int, int]) -> bool:
    """Whether an operation with ``args`` reads the stage's texture."""
    if op in _READS_TEXTURE_ALPHA or op in _NO_ARGUMENTS:
        return True
    return any(arg != NO_ARG and arg & D3DTA_SELECTMASK == D3DTA_TEXTURE for arg in args)


def reads_argument(stages: tuple[StageKey, ...], source: int) -> bool:
    """Whether any active stage reads the argument ``source`` (a D3DTA_ selector, e.g. D3DTA_SPECULAR)."""
    return any(
        arg != NO_ARG and arg & D3DTA_SELECTMASK == source
        for stage in stages
        for arg in (*stage.color_args, *stage.alpha_args)
    )


def _operation(
    current: int, op: int, given: tuple[int, int, int], alpha: bool, has_texture: bool
) -> tuple[int, tuple[int, int, int]]:
    """The canonical (op, args) of one half (colour or alpha) of a stage; ``current`` is what D3DTA_CURRENT
    reads there (D3DTA_DIFFUSE while no earlier stage wrote the current register)."""
    reads = argument_reads(op)
    args = []
    for read, arg in zip(reads, given, strict=True):
        if not read:
            args.append(NO_ARG)
            continue
        arg &= _ARGUMENT_BITS
        if alpha:
            arg &= ~D3DTA_ALPHAREPLICATE  # an alpha argument is an alpha already
        if arg & D3DTA_SELECTMASK == D3DTA_CURRENT:
            arg = (arg & ~D3DTA_SELECTMASK) | current
        args.append(arg)
    triple = (args[0], args[1], args[2])
    if op == D3DTOP_SELECTARG2:
        op, triple = D3DTOP_SELECTARG1, (NO_ARG, triple[2], NO_ARG)
    if op == D3DTOP_PREMODULATE:
        # D3D9: no driver this emulator follows implements PREMODULATE; the oracle passes the current colour
        # on (scene texture_premodulate_bump), and GetDeviceCaps leaves D3DTEXOPCAPS_PREMODULATE out.
        op, triple = D3DTOP_SELECTARG1, (NO_ARG, current, NO_ARG)
    if op in _COMMUTATIVE and triple[2] < triple[1]:
        triple = (triple[0], triple[2], triple[1])
    if not has_texture and reads_texture(op, triple):
        # D3D9: an operation that reads the texture of a stage with no texture bound passes the current
        # colour through (oracle: SELECTARG1, ADD and MODULATE of TEXTURE, and the default stage 0,
        # give the diffuse colour and alpha on an untextured quad).
        op, triple = D3DTOP_SELECTARG1, (NO_ARG, current, NO_ARG)
    return op, triple


def _is_identity(op: int, args: tuple[int, int, int], current: int) -> bool:
    return op == D3DTOP_SELECTARG1 and args[1] == current


def texture_kind(texture: Any) -> TextureKind:
    """The TextureKind of a bound texture (None: NONE)."""
    if texture is None:
        return TextureKind.NONE
    return TextureKind(texture.kind)


def wrap_render_state(coordinate_set: int) -> int:
    """D3DRS_WRAPn of texture coordinate set n (0..15)."""
    return D3DRS_WRAP0 + coordinate_set if coordinate_set < 8 else D3DRS_WRAP8 + coordinate_set - 8


def _wrapped_components(state: DeviceState, coordinate_set: int, tc: TexCoordKey, kind: TextureKind) -> int:
    """The ``wrap`` bits of TexCoordKey: D3DRS_WRAPn's bits for the components that exist and are read."""
    if coordinate_set >= 16:
        return 0
    wrap = state.render_states[wrap_render_state(coordinate_set)] & 0xF
    if not wrap:
        return 0
    # D3D9: the flags of coordinates that do not exist are ignored (D3D "Texture Wrapping" pages).
    if tc.transform:
        exist = tc.count
    elif tc.source is TexCoordSource.PASSTHRU:
        exist = tc.components
    else:
        exist = 2 if tc.source is TexCoordSource.SPHEREMAP else 3
    read = 0b0111 if kind in (TextureKind.CUBE, TextureKind.VOLUME) else 0b0011
    if tc.projected and kind is not TextureKind.CUBE:
        divisor = tc.count - 1 if tc.count >= 2 else (tc.components - 1 if tc.count == 0 else -1)
        if divisor >= 1:
            read |= 1 << divisor
    return wrap & read & ((1 << exist) - 1)


def texcoord_key(
    state: DeviceState,
    stage: int,
    layout: VertexLayout,
    transformed: bool,
    kind: TextureKind = TextureKind.TEX2D,
) -> TexCoordKey:
    tss = state.texture_stage_states[stage]
    tci = tss[D3DTSS_TEXCOORDINDEX]
    mode = tci >> 16
    source = TexCoordSource(mode) if mode in TexCoordSource._value2member_map_ else TexCoordSource.PASSTHRU
    index = tci & 0xFFFF
    # D3D9: D3DRS_WRAPn wraps coordinate set n, the set D3DTSS_TEXCOORDINDEX names; with a D3DTSS_TCI_
    # generation mode "the index is used strictly to determine texture wrapping mode"
    # (D3DTEXTURESTAGESTATETYPE page, D3DTSS_TEXCOORDINDEX).
    coordinate_set = index
    if transformed:
        # D3D9: pretransformed vertices take their coordinates as given: no generation, no matrix.
        source = TexCoordSource.PASSTHRU
    if source is TexCoordSource.PASSTHRU:
        components = layout.texcoords[index][1] if index < len(layout.texcoords) else 0
    else:
        index, components = 0, 3
    flags = tss[D3DTSS_TEXTURETRANSFORMFLAGS]
    count = flags & 0xFF
    count = count if count <= 4 else 0
    projected = bool(flags & D3DTTFF_PROJECTED)
    if count == 1:
        # D3D9: COUNT1 on a 2D texture leaves the coordinates as they are, unprojected, as Windows on Nvidia
        # draws it (visual.c texture_transform_flags_test accepts that or ATI's COUNT2): the key of DISABLE
        count, projected = 0, False
    key = TexCoordKey(
        source=source,
        index=index,
        components=components,
        count=count,
        transform=count != 0 and not transformed,
        projected=projected,
    )
    wrap = _wrapped_components(state, coordinate_set, key, kind)
    return replace(key, wrap=wrap) if wrap else key


def stage_keys(state: DeviceState, layout: VertexLayout, transformed: bool) -> tuple[StageKey, ...]:
    """The canonical active stages of the cascade; () when it only passes the diffuse colour on."""
    stages: list[StageKey] = []
    # D3D9: CURRENT at stage 0 is the diffuse colour (D3DTA reference page); so it stays until a stage
    # writes the current register.
    current = D3DTA_DIFFUSE
    for stage in range(MAX_TEXTURE_STAGES):
        tss = state.texture_stage_states[stage]
        color_op = tss[D3DTSS_COLOROP]
        if color_op == D3DTOP_DISABLE or not 1 <= color_op <= LAST_OP:
            # D3D9: the first stage whose COLOROP is DISABLE ends the cascade.
            break
        alpha_op = tss[D3DTSS_ALPHAOP]
        if not 1 <= alpha_op <= LAST_OP or alpha_op == D3DTOP_DISABLE:
            # D3D9 leaves an alpha DISABLE under an enabled colour op undefined; the alpha passes on.
            alpha_op, alpha_given = D3DTOP_SELECTARG1, (D3DTA_CURRENT, D3DTA_CURRENT, D3DTA_CURRENT)
        else:
            alpha_given = (tss[D3DTSS_ALPHAARG0], tss[D3DTSS_ALPHAARG1], tss[D3DTSS_ALPHAARG2])
        kind = texture_kind(state.texture(stage))
        has_texture = kind is not TextureKind.NONE
        color = _operation(
            current,
            color_op,
            (tss[D3DTSS_COLORARG0], tss[D3DTSS_COLORARG1], tss[D3DTSS_COLORARG2]),
            False,
            has_texture,
        )
        alpha = _operation(current, alpha_op, alpha_given, True, has_texture)
        result_temp = tss[D3DTSS_RESULTARG] & D3DTA_SELECTMASK == D3DTA_TEMP
        bump = color[0] in _NO_ARGUMENTS
        if bump:
            # D3D9: a BUMPENVMAP(LUMINANCE) stage writes nothing: its alpha op and RESULTARG are ignored,
            # CURRENT and TEMP pass through; its texture only moves the next stage's coordinates (Windows
            # in visual.c test_texture_blending, cases 7 to 18).
            alpha, result_temp = (D3DTOP_SELECTARG1, (NO_ARG, current, NO_ARG)), False
        elif color[0] == D3DTOP_DOTPRODUCT3:
            # D3D9: a DOTPRODUCT3 colour op writes its scalar to alpha too, whatever ALPHAOP says (Windows
            # in visual.c dp3_alpha_test): the alpha half is left out of the key.
            alpha = (D3DTOP_SELECTARG1, (NO_ARG, current, NO_ARG))
        samples = has_texture and (reads_texture(*color) or reads_texture(*alpha))
        if not result_temp and _is_identity(*color, current) and _is_identity(*alpha, current):
            continue
        if not result_temp and not bump:
            current = D3DTA_CURRENT
        stages.append(
            StageKey(
                stage=stage,
                color_op=color[0],
                color_args=color[1],
                alpha_op=alpha[0],
                alpha_args=alpha[1],
                result_temp=result_temp,
                texture=kind if samples else TextureKind.NONE,
                texcoord=texcoord_key(state, stage, layout, transformed, kind) if samples else None,
                srgb=bool(state.sampler(stage)[D3DSAMP_SRGBTEXTURE]) if samples else False,
            )
        )
    return tuple(stages)
