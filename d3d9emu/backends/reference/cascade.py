"""The texture-stage cascade in float64: each active stage's sample, arguments and colour/alpha ops.

Registers: CURRENT starts as the diffuse colour (colour0, lit or interpolated), TEMP as 0. Each stage
(``key.stages``, canonical: see ffp.stages) computes its colour op on rgb and its alpha op on alpha,
each saturated to [0, 1], into CURRENT or TEMP (RESULTARG). The output is CURRENT. Equations: the
D3DTEXTUREOP reference page. Choices where it is silent:

- COMPLEMENT (1 - x) and ALPHAREPLICATE (x.aaaa) commute, so their order does not matter.
- DOTPRODUCT3 as the colour op writes its (saturated) dot product to alpha too, whatever the alpha op
  ("replicates to all channels" on the D3DTEXTUREOP page).
- BUMPENVMAP and BUMPENVMAPLUMINANCE pass the current colour (and, as alpha ops, alpha) through; their
  texture's (du, dv) = (r, g) times the stage's BUMPENVMAT perturbs the next stage's u, v when that is
  the next D3D9 stage, and LUMINANCE scales its sampled rgb by saturate(b * LSCALE + LOFFSET) (the
  luminance channel of L6V5U5 and X8L8V8U8 is the third). An unsigned texture's (du, dv) is used as
  it reads (0..1).
- PREMODULATE: arg1 times the next D3D9 stage's texture when that stage samples one, else arg1.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from ...constants import (
    D3DTA_ALPHAREPLICATE,
    D3DTA_COMPLEMENT,
    D3DTA_CONSTANT,
    D3DTA_CURRENT,
    D3DTA_DIFFUSE,
    D3DTA_SELECTMASK,
    D3DTA_SPECULAR,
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
    D3DTOP_BUMPENVMAP,
    D3DTOP_BUMPENVMAPLUMINANCE,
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
)
from ...ffp.constants import FFConstants
from ...ffp.drawcall import SamplerState, TextureSource
from ...ffp.key import ShaderKey
from ...ffp.stages import NO_ARG, StageKey, TextureKind
from .texcoord import divided
from .texture import Levels, sample
from .vertex import saturate

_BUMP_OPS = (D3DTOP_BUMPENVMAP, D3DTOP_BUMPENVMAPLUMINANCE)


@dataclass
class StageInputs:
    """What the cascade samples: per entry of ``key.stages`` its texture and sampler (None where it
    samples nothing), and the fragments' coordinates at their quads' pixels for derivatives."""

    textures: Sequence[TextureSource | None] = ()
    samplers: Sequence[SamplerState | None] = ()
    quad: np.ndarray | None = None  # (F, 3, 4 S): texture columns at the quad's top-left, right, below
    levels: Levels = field(default_factory=Levels)


@dataclass
class StageOutput:
    """One stage's part, for tools: its sample and the registers after it."""

    stage: int
    sample: np.ndarray | None  # (F, 4), None where the stage samples nothing
    current: np.ndarray  # (F, 4) after the stage
    temp: np.ndarray


def stage_samples(
    key: ShaderKey, constants: FFConstants, coords: np.ndarray | None, inputs: StageInputs
) -> list[np.ndarray | None]:
    """(F, 4) samples per entry of ``key.stages`` (None where it samples nothing), in stage order, with
    BUMPENVMAP's perturbation and luminance applied to the stage after it."""
    samples: list[np.ndarray | None] = []
    column = 0
    offset: np.ndarray | None = None
    luminance: np.ndarray | None = None
    previous: StageKey | None = None
    for i, stage in enumerate(key.stages):
        if previous is None or previous.stage != stage.stage - 1:
            offset = luminance = None
        value: np.ndarray | None = None
        if stage.texcoord is not None and coords is not None:
            texture = inputs.textures[i] if i < len(inputs.textures) else None
            sampler = inputs.samplers[i] if i < len(inputs.samplers) else None
            columns = slice(4 * column, 4 * column + 4)
            column += 1
            if texture is None:
                value = np.tile(np.array([0.0, 0.0, 0.0, 1.0]), (coords.shape[0], 1))
            else:
                here = divided(stage.texcoord, coords[:, columns])
                quad = None if inputs.quad is None else divided(stage.texcoord, inputs.quad[:, :, columns])
                value = sample(
                    texture, sampler or SamplerState(), stage.texture, here, quad, inputs.levels, offset
                )
                if luminance is not None:
                    value[:, :3] *= luminance[:, None]
        samples.append(value)
        offset = luminance = None
        if stage.color_op in _BUMP_OPS and value is not None:
            # D3D9: [du dv] * BUMPENVMAT of the bump stage moves the next stage's u, v (D3DTSS_BUMPENVMAT00
            # ... 11: u' = u + du M00 + dv M10, v' = v + du M01 + dv M11).
            offset = value[:, :2] @ constants.bump_env_matrices[stage.stage]
            if stage.color_op == D3DTOP_BUMPENVMAPLUMINANCE:
                scale = constants.bump_env_lscale[stage.stage]
                luminance = saturate(value[:, 2] * scale + constants.bump_env_loffset[stage.stage])
        previous = stage
    return samples


def operate(
    op: int,
    args: tuple[np.ndarray | None, np.ndarray | None, np.ndarray | None],
    diffuse: np.ndarray,
    texture: np.ndarray,
    current: np.ndarray,
    tfactor: np.ndarray,
    next_texture: np.ndarray | None,
) -> np.ndarray:
    """(F, 4) unsaturated result of D3DTEXTUREOP ``op`` on all four channels."""
    a0, a1, a2 = args
    if op == D3DTOP_SELECTARG1:
        assert a1 is not None
        return a1
    if op == D3DTOP_SELECTARG2:
        assert a2 is not None
        return a2
    if op in _BUMP_OPS:
        return current
    if op == D3DTOP_PREMODULATE:
        assert a1 is not None
        return a1 if next_texture is None else a1 * next_texture
    if op in (D3DTOP_MULTIPLYADD, D3DTOP_LERP):
        assert a0 is not None and a1 is not None and a2 is not None
        if op == D3DTOP_MULTIPLYADD:
            return a0 + a1 * a2
        return a0 * a1 + (1.0 - a0) * a2
    assert a1 is not None and a2 is not None
    if op == D3DTOP_MODULATE:
        return a1 * a2
    if op == D3DTOP_MODULATE2X:
        return 2.0 * a1 * a2
    if op == D3DTOP_MODULATE4X:
        return 4.0 * a1 * a2
    if op == D3DTOP_ADD:
        return a1 + a2
    if op == D3DTOP_ADDSIGNED:
        return a1 + a2 - 0.5
    if op == D3DTOP_ADDSIGNED2X:
        return 2.0 * (a1 + a2 - 0.5)
    if op == D3DTOP_SUBTRACT:
        return a1 - a2
    if op == D3DTOP_ADDSMOOTH:
        return a1 + a2 - a1 * a2
    blend_alpha = {
        D3DTOP_BLENDDIFFUSEALPHA: diffuse,
        D3DTOP_BLENDTEXTUREALPHA: texture,
        D3DTOP_BLENDFACTORALPHA: np.broadcast_to(tfactor, diffuse.shape),
        D3DTOP_BLENDCURRENTALPHA: current,
    }.get(op)
    if blend_alpha is not None:
        alpha = blend_alpha[:, 3:4]
        return a1 * alpha + a2 * (1.0 - alpha)
    if op == D3DTOP_BLENDTEXTUREALPHAPM:
        return a1 + a2 * (1.0 - texture[:, 3:4])
    if op == D3DTOP_MODULATEALPHA_ADDCOLOR:
        return a1 + a1[:, 3:4] * a2
    if op == D3DTOP_MODULATECOLOR_ADDALPHA:
        return a1 * a2 + a1[:, 3:4]
    if op == D3DTOP_MODULATEINVALPHA_ADDCOLOR:
        return (1.0 - a1[:, 3:4]) * a2 + a1
    if op == D3DTOP_MODULATEINVCOLOR_ADDALPHA:
        return (1.0 - a1) * a2 + a1[:, 3:4]
    if op == D3DTOP_DOTPRODUCT3:
        dot = 4.0 * np.einsum("fc,fc->f", a1[:, :3] - 0.5, a2[:, :3] - 0.5)
        return np.repeat(dot[:, None], 4, axis=1)
    raise ValueError(f"unknown D3DTEXTUREOP {op} in a canonical stage key")


def argument(arg: int, registers: dict[int, np.ndarray]) -> np.ndarray | None:
    """(F, 4) value of a D3DTA_ argument with its modifiers; None for NO_ARG."""
    if arg == NO_ARG:
        return None
    # D3D9 defines selectors 0..6; the others read as DIFFUSE (selector 0)
    value = registers.get(arg & D3DTA_SELECTMASK, registers[D3DTA_DIFFUSE])
    if arg & D3DTA_COMPLEMENT:
        value = 1.0 - value
    if arg & D3DTA_ALPHAREPLICATE:
        value = np.repeat(value[:, 3:4], 4, axis=1)
    return value


def _result(
    op: int,
    args: tuple[int, int, int],
    registers: dict[int, np.ndarray],
    context: tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray | None],
) -> np.ndarray:
    values = (argument(args[0], registers), argument(args[1], registers), argument(args[2], registers))
    # D3D9: every stage's result is clamped to [0, 1] before the next stage reads it.
    return saturate(operate(op, values, *context))


def run_cascade(
    key: ShaderKey,
    constants: FFConstants,
    diffuse: np.ndarray,
    specular: np.ndarray,
    coords: np.ndarray | None,
    inputs: StageInputs,
    outputs: list[StageOutput] | None = None,
) -> np.ndarray:
    """(F, 4) CURRENT after the stages of ``key`` for fragments with (F, 4) ``diffuse`` and ``specular``
    colours and (F, 4 S) interpolated texture columns ``coords``; ``outputs`` collects each stage's."""
    count = diffuse.shape[0]
    samples = stage_samples(key, constants, coords, inputs)
    current = np.array(diffuse, dtype=np.float64)
    temp = np.zeros((count, 4))
    tfactor = constants.texture_factor
    no_texture = np.tile(np.array([0.0, 0.0, 0.0, 1.0]), (count, 1))
    for i, stage in enumerate(key.stages):
        texture = samples[i] if samples[i] is not None else no_texture
        next_texture = None
        if i + 1 < len(key.stages) and key.stages[i + 1].stage == stage.stage + 1:
            next_texture = samples[i + 1]
        registers = {
            D3DTA_DIFFUSE: diffuse,
            D3DTA_CURRENT: current,
            D3DTA_TEXTURE: texture,
            D3DTA_TFACTOR: np.broadcast_to(tfactor, (count, 4)),
            D3DTA_SPECULAR: specular,
            D3DTA_TEMP: temp,
            D3DTA_CONSTANT: np.broadcast_to(constants.stage_constants[stage.stage], (count, 4)),
        }
        context = (diffuse, texture, current, tfactor, next_texture)
        color = _result(stage.color_op, stage.color_args, registers, context)
        if stage.color_op == D3DTOP_DOTPRODUCT3:
            alpha = color[:, 3]  # D3D9: DOTPRODUCT3 replicates into alpha as well (D3DTEXTUREOP page)
        else:
            alpha = _result(stage.alpha_op, stage.alpha_args, registers, context)[:, 3]
        written = np.concatenate([color[:, :3], alpha[:, None]], axis=1)
        if stage.result_temp:
            temp = written
        else:
            current = written
        if outputs is not None:
            outputs.append(StageOutput(stage.stage, samples[i], current, temp))
    return current


def sampled(key: ShaderKey) -> bool:
    """Whether any stage of ``key`` samples a texture."""
    return any(stage.texture is not TextureKind.NONE for stage in key.stages)
