"""The shader key: only what changes the code, equal for equivalent states; programs cached by key."""

from __future__ import annotations

import dataclasses
import re

import numpy as np
from helpers import make_device

from d3d9emu import (
    D3DCMP_GREATER,
    D3DCOLORVALUE,
    D3DFMT_A8R8G8B8,
    D3DFOG_LINEAR,
    D3DFOGMODE,
    D3DFVF_DIFFUSE,
    D3DFVF_NORMAL,
    D3DFVF_TEX2,
    D3DFVF_XYZ,
    D3DFVF_XYZRHW,
    D3DLIGHT9,
    D3DLIGHT_DIRECTIONAL,
    D3DLIGHT_POINT,
    D3DLIGHT_SPOT,
    D3DMATERIAL9,
    D3DMATERIALCOLORSOURCE,
    D3DMCS_COLOR1,
    D3DMCS_COLOR2,
    D3DPOOL_MANAGED,
    D3DPT_TRIANGLELIST,
    D3DPT_TRIANGLESTRIP,
    D3DRS_ALPHAFUNC,
    D3DRS_ALPHATESTENABLE,
    D3DRS_AMBIENT,
    D3DRS_COLORVERTEX,
    D3DRS_DIFFUSEMATERIALSOURCE,
    D3DRS_FOGENABLE,
    D3DRS_FOGTABLEMODE,
    D3DRS_FOGVERTEXMODE,
    D3DRS_LIGHTING,
    D3DRS_LOCALVIEWER,
    D3DRS_NORMALIZENORMALS,
    D3DRS_SPECULARENABLE,
    D3DRS_TEXTUREFACTOR,
    D3DSAMP_ADDRESSU,
    D3DSAMP_MIPMAPLODBIAS,
    D3DTA_CURRENT,
    D3DTA_DIFFUSE,
    D3DTA_TEXTURE,
    D3DTA_TFACTOR,
    D3DTADDRESS_MIRROR,
    D3DTOP_ADD,
    D3DTOP_BLENDFACTORALPHA,
    D3DTOP_DISABLE,
    D3DTOP_LERP,
    D3DTOP_MODULATE,
    D3DTOP_SELECTARG1,
    D3DTOP_SELECTARG2,
    D3DTSS_COLORARG0,
    D3DTSS_COLORARG1,
    D3DTSS_COLORARG2,
    D3DTSS_COLOROP,
    D3DTSS_CONSTANT,
    D3DTSS_TEXTURETRANSFORMFLAGS,
    D3DTTFF_COUNT2,
    D3DVECTOR,
    IDirect3DDevice9,
)
from d3d9emu.ffp.constants import PART_OF_FIELD, FFConstants, LightConstants
from d3d9emu.ffp.glsl import fragment_shader, fragment_stage, stage_uniforms, vertex_shader, vertex_stage
from d3d9emu.ffp.key import LIGHT_GROUPS, Fog, FogSource, ShaderKey, Source
from d3d9emu.ffp.uniforms import UNIFORM_BY_NAME, UNIFORMS


def _lit_device(fvf: int = D3DFVF_XYZ | D3DFVF_NORMAL):
    device = make_device(16, 16, backend="gl")  # the program cache is the GL backend's
    device.SetFVF(fvf)
    device.SetMaterial(D3DMATERIAL9(Diffuse=D3DCOLORVALUE(1, 1, 1, 1)))
    return device


def _point(range_: float = 10.0) -> D3DLIGHT9:
    return D3DLIGHT9(Type=D3DLIGHT_POINT, Diffuse=D3DCOLORVALUE(1, 1, 1, 1), Range=range_, Attenuation0=1)


def test_light_counts_by_type_not_order_or_index() -> None:
    a, b = _lit_device(), _lit_device()
    a.SetLight(0, _point())
    a.SetLight(5, D3DLIGHT9(Type=D3DLIGHT_DIRECTIONAL, Direction=D3DVECTOR(0, 0, 1)))
    a.LightEnable(0, 1)
    a.LightEnable(5, 1)
    b.SetLight(9, D3DLIGHT9(Type=D3DLIGHT_DIRECTIONAL, Direction=D3DVECTOR(1, 0, 0)))
    b.SetLight(2, _point(range_=3))
    b.LightEnable(9, 1)
    b.LightEnable(2, 1)
    assert a.emu.current_key() == b.emu.current_key()
    assert a.emu.current_key().point_lights == 1 and a.emu.current_key().directional_lights == 1


def test_values_that_are_uniforms_do_not_change_the_key() -> None:
    device = _lit_device()
    device.SetLight(0, _point())
    device.LightEnable(0, 1)
    key = device.emu.current_key()
    device.SetRenderState(D3DRS_AMBIENT, 0x00404040)
    device.SetLight(0, _point(range_=2))
    device.SetMaterial(D3DMATERIAL9(Diffuse=D3DCOLORVALUE(0, 1, 0, 1), Power=20))
    assert device.emu.current_key() == key


def test_states_without_effect_are_canonicalised_away() -> None:
    device = _lit_device(D3DFVF_XYZ | D3DFVF_DIFFUSE)
    device.SetRenderState(D3DRS_LIGHTING, 0)
    base = device.emu.current_key()
    # lighting off: local viewer, normalisation and colour sources cannot matter
    device.SetRenderState(D3DRS_LOCALVIEWER, 0)
    device.SetRenderState(D3DRS_NORMALIZENORMALS, 1)
    device.SetRenderState(D3DRS_DIFFUSEMATERIALSOURCE, D3DMCS_COLOR2)
    assert device.emu.current_key() == base


def test_colour_source_naming_a_missing_vertex_colour_falls_back_to_material() -> None:
    device = _lit_device()  # no diffuse, no specular in the FVF
    device.LightEnable(0, 1)
    device.SetRenderState(D3DRS_DIFFUSEMATERIALSOURCE, D3DMCS_COLOR1)
    assert device.emu.current_key().diffuse_source is Source.MATERIAL
    with_colour = _lit_device(D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_DIFFUSE)
    with_colour.LightEnable(0, 1)
    assert with_colour.emu.current_key().diffuse_source is Source.COLOR1
    with_colour.SetRenderState(D3DRS_COLORVERTEX, 0)
    assert with_colour.emu.current_key().diffuse_source is Source.MATERIAL


def test_shader_leaves_out_what_the_scene_does_not_need() -> None:
    device = _lit_device()
    device.LightEnable(0, 1)  # the default directional light
    vs, fs = device.emu.shader_source()
    assert "directional_diffuse" in vs
    assert "spot" not in vs and "point_" not in vs
    assert "pow(" not in vs and "specular_sum +=" not in vs  # SPECULARENABLE is FALSE by default
    assert "fog" not in vs + fs
    device.SetRenderState(D3DRS_SPECULARENABLE, 1)
    device.SetRenderState(D3DRS_FOGENABLE, 1)
    device.SetRenderState(D3DRS_FOGVERTEXMODE, D3DFOG_LINEAR)
    vs, fs = device.emu.shader_source()
    assert "pow(n_dot_h, material_power)" in vs and "fog_factor" in vs and "fog_color" in fs
    unlit = make_device(16, 16)
    unlit.SetFVF(D3DFVF_XYZRHW | D3DFVF_DIFFUSE)
    vs, _ = unlit.emu.shader_source()
    assert "light_vertex" not in vs and "in_normal" not in vs


def test_spot_code_only_with_an_enabled_spot_light() -> None:
    device = _lit_device()
    device.SetLight(
        0,
        D3DLIGHT9(
            Type=D3DLIGHT_SPOT,
            Diffuse=D3DCOLORVALUE(1, 1, 1, 1),
            Range=9,
            Attenuation0=1,
            Direction=D3DVECTOR(0, 0, 1),
            Theta=0.2,
            Phi=0.4,
            Falloff=1,
        ),
    )
    assert "rho" not in device.emu.shader_source()[0]
    device.LightEnable(0, 1)
    assert "rho" in device.emu.shader_source()[0]


def test_the_header_comment_names_the_key() -> None:
    device = _lit_device()
    device.LightEnable(0, 1)
    key = device.emu.current_key()
    assert (
        vertex_shader(key).splitlines()[1] == f"// d3d9emu fixed-function vertex stage for {key.describe()}"
    )
    assert "directional_lights=1" in fragment_shader(key).splitlines()[1]


def test_fog_source_follows_the_fog_modes() -> None:
    device = _lit_device()
    device.SetRenderState(D3DRS_FOGENABLE, 1)
    assert device.emu.current_key().fog_source is FogSource.SPECULAR_ALPHA
    device.SetRenderState(D3DRS_FOGVERTEXMODE, D3DFOG_LINEAR)
    assert device.emu.current_key().fog_source is FogSource.VERTEX_DEPTH


def test_redrawing_an_earlier_state_compiles_nothing() -> None:
    device = _lit_device()
    triangle = np.array([[-1, -1, 0.5, 0, 0, -1], [-1, 1, 0.5, 0, 0, -1], [1, -1, 0.5, 0, 0, -1]], np.float32)
    device.BeginScene()

    def draw_both() -> None:
        device.LightEnable(0, 1)
        device.DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, triangle, 24)
        device.LightEnable(0, 0)
        device.DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, triangle, 24)

    draw_both()
    before = device.emu.cache_info()
    for _ in range(3):
        draw_both()
    after = device.emu.cache_info()
    assert after["programs"] == before["programs"]
    assert after["compilations"] == before["compilations"]
    assert after["hits"] == before["hits"] + 6
    device.EndScene()


def test_fog_and_source_are_the_d3d9_enums_without_their_prefix() -> None:
    assert [(f"D3DFOG_{m.name}", m.value) for m in Fog] == [(m.name, m.value) for m in D3DFOGMODE]
    assert [(f"D3DMCS_{m.name}", m.value) for m in Source] == [
        (m.name, m.value) for m in D3DMATERIALCOLORSOURCE
    ]
    assert ShaderKey(fog_mode=Fog.LINEAR, diffuse_source=Source.COLOR1).describe() == (
        "ShaderKey(diffuse_source=COLOR1, fog_mode=LINEAR)"
    )


def test_every_uniform_reads_a_constant_of_its_own_part() -> None:
    constants_fields = {f.name for f in dataclasses.fields(FFConstants)}
    light_fields = {f.name for f in dataclasses.fields(LightConstants)}
    groups = {group for group, _ in LIGHT_GROUPS}
    assert len(UNIFORM_BY_NAME) == len(UNIFORMS)
    for uniform in UNIFORMS:
        if uniform.group is None:
            assert uniform.source in constants_fields, uniform
        else:
            assert uniform.group in groups and uniform.source in light_fields, uniform
        assert uniform.part == PART_OF_FIELD[uniform.constants_field]


def _spotlit_fogged_device():
    device = _lit_device()
    device.SetLight(
        1,
        D3DLIGHT9(Type=D3DLIGHT_SPOT, Diffuse=D3DCOLORVALUE(1, 0.5, 0.25, 1), Range=9, Attenuation0=1,
                  Direction=D3DVECTOR(0, 0.6, 0.8), Theta=0.2, Phi=0.4, Falloff=1),
    )
    device.SetLight(2, _point())
    for index in range(3):
        device.LightEnable(index, 1)
    device.SetRenderState(D3DRS_SPECULARENABLE, 1)
    device.SetRenderState(D3DRS_FOGENABLE, 1)
    device.SetRenderState(D3DRS_FOGTABLEMODE, D3DFOG_LINEAR)
    device.SetRenderState(D3DRS_ALPHATESTENABLE, 1)
    device.SetRenderState(D3DRS_ALPHAFUNC, D3DCMP_GREATER)
    return device


def test_each_stage_declares_exactly_the_uniforms_its_code_reads() -> None:
    key = _spotlit_fogged_device().emu.current_key()
    for stage in (vertex_stage(key), fragment_stage(key)):
        declared = re.findall(r"^uniform \w+ (\w+)", stage.text, re.MULTILINE)
        code_lines = [line for line in stage.text.splitlines() if not line.startswith("uniform ")]
        code = "\n".join(line.split("//")[0] for line in code_lines)
        read = {name for name in re.findall(r"\w+", code) if name in UNIFORM_BY_NAME}
        assert sorted(declared) == sorted(read) == sorted(u.name for u in stage.uniforms)
    assert {"world_view_projection", "spot_cos_half_phi", "material_power"} <= stage_uniforms(key, "vertex")
    assert {"fog_color", "fog_start", "fog_end", "alpha_ref", "alpha_func"} == stage_uniforms(key, "fragment")
    assert "uniform vec3 point_position[1];" in vertex_shader(key)


def test_per_light_uniforms_pack_the_lights_of_their_group() -> None:
    prepared = _spotlit_fogged_device().emu.prepared()
    (spot,) = prepared.constants.spot
    direction = np.frombuffer(UNIFORM_BY_NAME["spot_direction"].data(prepared.constants), np.float32)
    assert np.array_equal(direction, spot.spot_direction.astype(np.float32))
    diffuse = np.frombuffer(UNIFORM_BY_NAME["spot_diffuse"].data(prepared.constants), np.float32)
    assert np.array_equal(diffuse, np.float32([1, 0.5, 0.25]))
    assert UNIFORM_BY_NAME["spot_diffuse"].count(prepared.key) == 1


# --- the texture stages ---------------------------------------------------------------------------


def _textured_device() -> IDirect3DDevice9:
    device = make_device(8, 8, backend="gl")
    device.SetFVF(D3DFVF_XYZRHW | D3DFVF_DIFFUSE | D3DFVF_TEX2)
    device.SetRenderState(D3DRS_LIGHTING, 0)
    for stage in (0, 1):
        texture = device.CreateTexture(2, 2, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, None)
        device.SetTexture(stage, texture)
    return device


def _key_after(*states: tuple[int, int, int]) -> ShaderKey:
    device = _textured_device()
    for stage, state, value in states:
        device.SetTextureStageState(stage, state, value)
    return device.emu.current_key()


def test_equivalent_cascades_give_equal_keys() -> None:
    modulate = (0, D3DTSS_COLOROP, D3DTOP_MODULATE)
    # the arguments of a commutative op in either order; an unread ARG0
    diffuse_texture = ((0, D3DTSS_COLORARG1, D3DTA_DIFFUSE), (0, D3DTSS_COLORARG2, D3DTA_TEXTURE))
    texture_diffuse = ((0, D3DTSS_COLORARG1, D3DTA_TEXTURE), (0, D3DTSS_COLORARG2, D3DTA_DIFFUSE))
    assert _key_after(modulate, *diffuse_texture) == \
        _key_after(modulate, *texture_diffuse, (0, D3DTSS_COLORARG0, D3DTA_TFACTOR))
    # SELECTARG2 of x is SELECTARG1 of x
    assert _key_after((0, D3DTSS_COLOROP, D3DTOP_SELECTARG2), (0, D3DTSS_COLORARG2, D3DTA_TFACTOR)) == \
        _key_after((0, D3DTSS_COLOROP, D3DTOP_SELECTARG1), (0, D3DTSS_COLORARG1, D3DTA_TFACTOR))
    # what follows the first DISABLE
    assert _key_after((2, D3DTSS_COLOROP, D3DTOP_ADD), (3, D3DTSS_COLOROP, D3DTOP_LERP)) == _key_after()
    # CURRENT before any stage wrote it is the diffuse colour
    current = _key_after((0, D3DTSS_COLORARG2, D3DTA_CURRENT))
    assert current == _key_after((0, D3DTSS_COLORARG2, D3DTA_DIFFUSE))


def test_unused_stages_and_arguments_leave_no_trace_in_the_code() -> None:
    key = _key_after((1, D3DTSS_COLOROP, D3DTOP_DISABLE), (2, D3DTSS_COLOROP, D3DTOP_LERP),
                     (0, D3DTSS_COLORARG0, D3DTA_TFACTOR), (0, D3DTSS_TEXTURETRANSFORMFLAGS, D3DTTFF_COUNT2))
    source = vertex_shader(key) + fragment_shader(key)
    assert len(key.stages) == 1
    absent_names = ("texture_1", "texcoord_1", "in_texcoord1", "stage 2", "texture_factor", "texture_matrix",
                    "color_arg0", "temp")
    for absent in absent_names:
        assert absent not in source, absent
    assert "uniform sampler2D texture_0;" in source and "texcoord_0" in source


def test_binding_another_texture_or_changing_sampler_states_and_tfactor_compiles_nothing() -> None:
    device = _textured_device()
    device.SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_BLENDFACTORALPHA)
    device.SetTextureStageState(0, D3DTSS_COLORARG2, D3DTA_TFACTOR)
    device.SetTextureStageState(1, D3DTSS_COLOROP, D3DTOP_MODULATE)
    vertices = np.zeros((4, 9), np.float32)  # XYZRHW, DIFFUSE, two 2-float sets
    device.BeginScene()
    device.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, vertices, 36)
    key, compiled = device.emu.current_key(), device.emu.cache_info()["compilations"]
    for value in range(3):
        device.SetTexture(1, device.CreateTexture(4, 4, 0, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, None))
        device.SetSamplerState(1, D3DSAMP_ADDRESSU, D3DTADDRESS_MIRROR + value)
        device.SetSamplerState(0, D3DSAMP_MIPMAPLODBIAS, value)
        device.SetRenderState(D3DRS_TEXTUREFACTOR, 0x10203040 * value)
        device.SetTextureStageState(0, D3DTSS_CONSTANT, value)
        device.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, vertices, 36)
        assert device.emu.current_key() == key
    device.EndScene()
    assert device.emu.cache_info()["compilations"] == compiled
