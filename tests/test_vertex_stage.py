"""The GL vertex stage against the reference's float64 per-vertex lighting, through transform feedback.

The generated vertex shader runs on the GL context with its colour outputs captured, so lighting is
compared without rasterisation, interpolation or 8-bit output in between.

Two facts make the capture work on a headless context: the EGL context is surfaceless, so with no
framebuffer object bound every draw (even with rasterisation discarded) fails with
GL_INVALID_FRAMEBUFFER_OPERATION and the capture buffer keeps its zeros; a 1x1 framebuffer is bound
for the capture and the previous one restored afterwards. The D3DCOLOR attributes are bound as
unnormalised bytes ("4f1"), which the shader divides by 255.

Tolerance. Both sides read the same float32 vertex data and the same prepared constants (uploaded
as float32), so the difference is float32 arithmetic in the shader: a few ulps per operation over a
few dozen operations per light. Over 300 seeds of this test on llvmpipe the worst colour-0
difference was 2.5e-6; ``COLOR0_ATOL`` = 2e-5 leaves a margin of eight. The specular term raises N.H
to Power, so a relative error e of N.H becomes Power * e in the result: colour 1 gets
``COLOR0_ATOL * max(1, Power)`` (worst measured 1.0e-5, or 1.8e-6 * Power). Vertices within
``GATE_MARGIN`` of a discontinuity of the equations (N.L = 0, N.H = 0, the spot cone's two edges,
the light's Range) are left out: there a float32 rounding may land on the other side, a step of up
to the whole light (none of the 300 seeds had such a vertex, but a test must not depend on luck).

Normals are kept within a factor of about two of unit length. Much longer ones (|N| = 5 with Power
58 was seen) make N.H ** Power overflow float32 to inf in GLSL, and inf times a zero attenuation or
spot factor is NaN, which clamps to 0 on llvmpipe where float64 gives a saturated 1.
"""

from __future__ import annotations

import functools

import moderngl
import numpy as np
import pytest
from helpers import make_device, random_material_sources

from d3d9emu import (
    D3DFVF_DIFFUSE,
    D3DFVF_NORMAL,
    D3DFVF_SPECULAR,
    D3DFVF_XYZ,
    D3DLIGHT9,
    D3DLIGHT_DIRECTIONAL,
    D3DLIGHT_POINT,
    D3DLIGHT_SPOT,
    D3DRS_AMBIENT,
    D3DRS_COLORVERTEX,
    D3DRS_LOCALVIEWER,
    D3DRS_NORMALIZENORMALS,
    D3DRS_SPECULARENABLE,
    D3DTS_PROJECTION,
    D3DTS_VIEW,
    D3DTS_WORLD,
    D3DXVECTOR3,
    D3DXMatrixLookAtLH,
    D3DXMatrixPerspectiveFovLH,
)
from d3d9emu.backends.gl.context import get_context
from d3d9emu.backends.reference.vertex import (
    decode_vertices,
    eye_directions,
    light_directions,
    lights_in_order,
    process_vertices,
    safe_normalize_rows,
    view_normals,
    view_positions,
)
from d3d9emu.ffp.constants import FFConstants
from d3d9emu.ffp.glsl import uniform_declarations, vertex_shader
from d3d9emu.ffp.key import ShaderKey
from d3d9emu.ffp.uniforms import uniform_bytes
from d3d9emu.fvf import decode_fvf

FVF = D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_DIFFUSE | D3DFVF_SPECULAR
VERTICES = 512
COLOR0_ATOL = 2e-5
GATE_MARGIN = 1e-4
SEEDS = list(range(7100, 7116))


def _random_light(rng: np.random.Generator, kind: int) -> D3DLIGHT9:
    light = D3DLIGHT9(Type=kind)
    for name in ("Diffuse", "Specular", "Ambient"):
        color = getattr(light, name)
        color.r, color.g, color.b = rng.uniform(0.0, 1.0, 3) * (0.3 if name == "Ambient" else 1.0)
        color.a = 1.0
    light.Position.x, light.Position.y, light.Position.z = rng.uniform(-3.0, 3.0, 3)
    direction = rng.normal(0.0, 1.0, 3)
    light.Direction.x, light.Direction.y, light.Direction.z = direction
    light.Range = float(rng.uniform(2.0, 8.0))
    light.Attenuation0 = float(rng.uniform(0.2, 1.0))
    light.Attenuation1 = float(rng.uniform(0.0, 0.5))
    light.Attenuation2 = float(rng.uniform(0.0, 0.3))
    light.Theta = float(rng.uniform(0.3, 1.2))
    light.Phi = light.Theta + float(rng.uniform(0.2, 1.0))
    light.Falloff = float(rng.uniform(0.5, 3.0))
    return light


def _random_state(seed: int) -> tuple[ShaderKey, FFConstants, np.ndarray]:
    """Key, prepared constants and vertex bytes of a random lit state, prepared by a real device."""
    rng = np.random.default_rng(seed)
    device = make_device(8, 8, backend="reference")
    device.SetRenderState(D3DRS_AMBIENT, int(rng.integers(0, 2**24)))
    device.SetRenderState(D3DRS_SPECULARENABLE, 1)
    device.SetRenderState(D3DRS_LOCALVIEWER, int(rng.random() < 0.5))
    device.SetRenderState(D3DRS_NORMALIZENORMALS, int(rng.random() < 0.5))
    device.SetRenderState(D3DRS_COLORVERTEX, 1)
    material = random_material_sources(device, rng)
    material.Power = float(rng.choice([0.0, rng.uniform(1.0, 64.0)], p=[0.1, 0.9]))
    device.SetMaterial(material)
    kinds = [D3DLIGHT_DIRECTIONAL, D3DLIGHT_POINT, D3DLIGHT_SPOT]
    for i in range(int(rng.integers(1, 9))):
        device.SetLight(i, _random_light(rng, kinds[i % 3] if i < 3 else int(rng.choice(kinds))))
        device.LightEnable(i, 1)
    eye = rng.normal(0.0, 1.0, 3)
    eye = eye / np.linalg.norm(eye) * rng.uniform(3.0, 5.0)
    view = D3DXMatrixLookAtLH(D3DXVECTOR3(*eye), D3DXVECTOR3(0, 0, 0), D3DXVECTOR3(0, 1, 0))
    device.SetTransform(D3DTS_VIEW, view)
    device.SetTransform(D3DTS_PROJECTION, D3DXMatrixPerspectiveFovLH(0.8, 1.0, 0.5, 20.0))
    q, _ = np.linalg.qr(rng.normal(0.0, 1.0, (3, 3)))
    world = np.eye(4)
    world[:3, :3] = q * rng.uniform(0.6, 1.4, 3)[None, :]  # non-uniform scale: normals are not unit
    world[3, :3] = rng.normal(0.0, 0.3, 3)
    device.SetTransform(D3DTS_WORLD, world)
    device.SetFVF(FVF)
    prepared = device.emu.prepared()
    key, constants = prepared.key, prepared.constants
    device.Release()

    layout = decode_fvf(FVF)
    data = np.zeros((VERTICES, layout.size), np.uint8)
    # Normals of length 0.7 to 1.3: unnormalised, but not so long that N.H ** Power overflows float32
    # (see the module docstring).
    normals = safe_normalize_rows(rng.normal(0.0, 1.0, (VERTICES, 3))) * rng.uniform(0.7, 1.3, (VERTICES, 1))
    floats = np.concatenate([rng.uniform(-1.5, 1.5, (VERTICES, 3)), normals], axis=1).astype("<f4")
    data[:, :24] = floats.view(np.uint8)
    data[:, layout.diffuse : layout.diffuse + 4] = rng.integers(0, 256, (VERTICES, 4))
    data[:, layout.specular : layout.specular + 4] = rng.integers(0, 256, (VERTICES, 4))
    return key, constants, data


@functools.cache
def _scratch_framebuffer(ctx: moderngl.Context) -> moderngl.Framebuffer:
    return ctx.framebuffer([ctx.renderbuffer((1, 1))])


def _gl_vertex_colours(key: ShaderKey, constants: FFConstants, data: np.ndarray) -> np.ndarray:
    """(N, 8): colour0 and colour1 as the generated GLSL computes them, captured by transform feedback."""
    ctx = get_context().ctx
    program = ctx.program(vertex_shader=vertex_shader(key), varyings=["color0", "color1"])
    for name, _, _ in uniform_declarations(key):
        if name in program:
            program[name].write(uniform_bytes(name, constants))  # type: ignore[union-attr]
    layout = decode_fvf(FVF)
    buffer = ctx.buffer(np.ascontiguousarray(data).tobytes())
    vao = ctx.vertex_array(program, [])
    offsets = {"in_position": (0, "3f"), "in_normal": (layout.normal, "3f"),
               "in_diffuse": (layout.diffuse, "4f1"), "in_specular": (layout.specular, "4f1")}
    for name, (offset, fmt) in offsets.items():
        if name in program:
            vao.bind(program[name].location, "f", buffer, fmt, offset=offset, stride=layout.size)  # type: ignore[union-attr]
    captured = ctx.buffer(reserve=len(data) * 8 * 4)
    previous = ctx.fbo
    _scratch_framebuffer(ctx).use()
    try:
        vao.transform(captured, moderngl.POINTS, vertices=len(data))
    finally:
        if previous is not None:  # the GL backend assumes its own target is still bound
            previous.use()
    result = np.frombuffer(captured.read(), np.float32).reshape(len(data), 8).astype(np.float64)
    for resource in (vao, buffer, captured, program):
        resource.release()
    return result


def _away_from_gates(key: ShaderKey, constants: FFConstants, data: np.ndarray) -> np.ndarray:
    """Vertices no closer than GATE_MARGIN to a discontinuity of any light's terms (float64)."""
    layout = decode_fvf(FVF)
    decoded = decode_vertices(layout, data.reshape(-1), layout.size, len(data))
    assert decoded.normals is not None
    position = view_positions(constants, decoded.positions)
    normal = safe_normalize_rows(view_normals(key, constants, decoded.normals))
    to_eye = eye_directions(key, position)
    keep = np.ones(len(data), dtype=bool)
    for light in lights_in_order(constants):
        to_light, distance = light_directions(light, position)
        if distance is not None:
            keep &= np.abs(distance - light.range) > GATE_MARGIN * max(1.0, light.range)
            if light.type == D3DLIGHT_SPOT:
                rho = -to_light @ light.spot_direction
                keep &= np.abs(rho - light.cos_half_theta) > GATE_MARGIN
                keep &= np.abs(rho - light.cos_half_phi) > GATE_MARGIN
        keep &= np.abs(np.einsum("ij,ij->i", normal, to_light)) > GATE_MARGIN
        half = safe_normalize_rows(to_light + to_eye)
        keep &= np.abs(np.einsum("ij,ij->i", normal, half)) > GATE_MARGIN
    return keep


@pytest.mark.parametrize("seed", SEEDS)
def test_gl_vertex_stage_matches_reference_lighting(seed: int) -> None:
    key, constants, data = _random_state(seed)
    assert key.lighting and key.specular and key.has_normal and key.light_count >= 1
    layout = decode_fvf(FVF)
    reference = process_vertices(key, constants, layout, data.reshape(-1), layout.size, len(data))
    gl = _gl_vertex_colours(key, constants, data)
    keep = _away_from_gates(key, constants, data)
    assert keep.mean() > 0.8, f"seed {seed}: too many vertices near a gate ({keep.mean():.1%} kept)"
    color0 = np.abs(gl[:, :4] - reference.color0)[keep].max()
    color1 = np.abs(gl[:, 4:] - reference.color1)[keep].max()
    specular_atol = COLOR0_ATOL * max(1.0, constants.material_power)
    assert color0 <= COLOR0_ATOL, f"seed {seed}: colour0 differs by {color0:.3g} ({key.describe()})"
    assert color1 <= specular_atol, (
        f"seed {seed}: colour1 differs by {color1:.3g} > {specular_atol:.3g} (Power "
        f"{constants.material_power:g}, {key.describe()})"
    )
    assert np.abs(reference.color0).max() > 0.05  # the comparison is not between two black images
