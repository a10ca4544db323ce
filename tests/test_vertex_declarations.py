"""Vertex declarations: CreateVertexDeclaration's checks, SetFVF and SetVertexDeclaration replacing each
other, and what a fixed-function draw reads from each D3DDECLTYPE and for absent elements, on both backends.

The expected values are what tests/oracle/vertex_input_probe.c captured on the oracle
(tests/oracle/vertex_input_probe.hr, read through vertex_input_oracle); each test names its checks.
"""

from __future__ import annotations

import numpy as np
import pytest
from helpers import make_device
from vertex_input_oracle import POSITIONT, QUAD_T, Probe, channels_within, element, oracle

from d3d9emu import (
    D3D_OK,
    D3DDECL_END,
    D3DDECLTYPE_D3DCOLOR,
    D3DDECLTYPE_DEC3N,
    D3DDECLTYPE_FLOAT1,
    D3DDECLTYPE_FLOAT2,
    D3DDECLTYPE_FLOAT3,
    D3DDECLTYPE_FLOAT4,
    D3DDECLTYPE_FLOAT16_2,
    D3DDECLTYPE_FLOAT16_4,
    D3DDECLTYPE_SHORT2,
    D3DDECLTYPE_SHORT2N,
    D3DDECLTYPE_SHORT4,
    D3DDECLTYPE_SHORT4N,
    D3DDECLTYPE_UBYTE4,
    D3DDECLTYPE_UBYTE4N,
    D3DDECLTYPE_UDEC3,
    D3DDECLTYPE_UNUSED,
    D3DDECLTYPE_USHORT2N,
    D3DDECLTYPE_USHORT4N,
    D3DDECLUSAGE_BLENDINDICES,
    D3DDECLUSAGE_BLENDWEIGHT,
    D3DDECLUSAGE_COLOR,
    D3DDECLUSAGE_NORMAL,
    D3DDECLUSAGE_POSITION,
    D3DDECLUSAGE_POSITIONT,
    D3DDECLUSAGE_PSIZE,
    D3DDECLUSAGE_TANGENT,
    D3DDECLUSAGE_TEXCOORD,
    D3DERR_INVALIDCALL,
    D3DFMT_A8R8G8B8,
    D3DFVF_DIFFUSE,
    D3DFVF_LASTBETA_UBYTE4,
    D3DFVF_NORMAL,
    D3DFVF_PSIZE,
    D3DFVF_SPECULAR,
    D3DFVF_TEX2,
    D3DFVF_TEXCOORDSIZE1,
    D3DFVF_TEXCOORDSIZE4,
    D3DFVF_XYZ,
    D3DFVF_XYZB3,
    D3DFVF_XYZRHW,
    D3DFVF_XYZW,
    D3DLIGHT9,
    D3DLIGHT_DIRECTIONAL,
    D3DMATERIAL9,
    D3DPOOL_MANAGED,
    D3DPT_TRIANGLESTRIP,
    D3DRS_AMBIENT,
    D3DRS_LIGHTING,
    D3DRS_SPECULARENABLE,
    D3DSAMP_MAGFILTER,
    D3DSAMP_MINFILTER,
    D3DTA_SPECULAR,
    D3DTA_TEXTURE,
    D3DTEXF_POINT,
    D3DTOP_SELECTARG1,
    D3DTSS_COLORARG1,
    D3DTSS_COLOROP,
    D3DVERTEXELEMENT9,
    E_FAIL,
    D3DError,
)
from d3d9emu.fvf import declaration_of_fvf, decode_declaration

BACKENDS = ["gl", "reference"]
END = D3DDECL_END()


# --- CreateVertexDeclaration ------------------------------------------------------------------------
def _hr(call: object) -> int:
    try:
        call()  # type: ignore[operator]
    except D3DError as error:
        return error.hr
    return D3D_OK


@pytest.mark.parametrize(
    ("check", "elements"),
    [
        ("create_position", [element(0, 0, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_POSITION), END]),
        ("create_empty", [END]),
        ("create_unaligned", [element(0, 2, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_POSITION), END]),
        (
            "create_unaligned_color",
            [
                element(0, 0, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_POSITION),
                element(0, 13, D3DDECLTYPE_D3DCOLOR, D3DDECLUSAGE_COLOR),
                END,
            ],
        ),
        (
            "create_duplicate_usage",
            [
                element(0, 0, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_POSITION),
                element(0, 12, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_POSITION),
                END,
            ],
        ),
        (
            "create_overlapping",
            [
                element(0, 0, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_POSITION),
                element(0, 4, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_NORMAL),
                END,
            ],
        ),
        ("create_stream_15", [element(15, 0, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_POSITION), END]),
        ("create_stream_16", [element(16, 0, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_POSITION), END]),
        ("create_type_unused", [element(0, 0, D3DDECLTYPE_UNUSED, D3DDECLUSAGE_POSITION), END]),
        ("create_type_18", [element(0, 0, 18, D3DDECLUSAGE_POSITION), END]),
        ("create_usage_14", [element(0, 0, D3DDECLTYPE_FLOAT3, 14), END]),
        ("create_usage_index_15", [element(0, 0, D3DDECLTYPE_FLOAT2, D3DDECLUSAGE_TEXCOORD, 15), END]),
        ("create_usage_index_16", [element(0, 0, D3DDECLTYPE_FLOAT2, D3DDECLUSAGE_TEXCOORD, 16), END]),
        ("create_method_1", [D3DVERTEXELEMENT9(0, 0, D3DDECLTYPE_FLOAT3, 1, D3DDECLUSAGE_POSITION, 0), END]),
        ("create_method_7", [D3DVERTEXELEMENT9(0, 0, D3DDECLTYPE_FLOAT3, 7, D3DDECLUSAGE_POSITION, 0), END]),
        ("create_position_short4", [element(0, 0, D3DDECLTYPE_SHORT4, D3DDECLUSAGE_POSITION), END]),
        ("create_color_udec3", [element(0, 0, D3DDECLTYPE_UDEC3, D3DDECLUSAGE_COLOR), END]),
        ("create_normal_dec3n", [element(0, 0, D3DDECLTYPE_DEC3N, D3DDECLUSAGE_NORMAL), END]),
        ("create_offset_4096", [element(0, 4096, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_POSITION), END]),
        (
            "create_tangent",
            [
                element(0, 0, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_POSITION),
                element(0, 12, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_TANGENT),
                END,
            ],
        ),
    ],
)
def test_create_vertex_declaration_hresults_match_the_oracle(check: str, elements: list) -> None:
    device = make_device(8, 8, backend="reference")
    assert _hr(lambda: device.CreateVertexDeclaration(elements)) == oracle(check)


def test_create_vertex_declaration_rejects_unaligned_and_unused_elements_with_e_fail() -> None:
    device = make_device(8, 8, backend="reference")
    assert oracle("create_unaligned") == E_FAIL and oracle("create_type_unused") == E_FAIL
    with pytest.raises(D3DError, match=r"Offset 2 is not a multiple of 4") as raised:
        device.CreateVertexDeclaration([element(0, 2, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_POSITION), END])
    assert raised.value.hr == E_FAIL


def test_create_vertex_declaration_null_and_unterminated_are_invalid_calls() -> None:
    device = make_device(8, 8, backend="reference")
    # D3D9: NULL crashes the oracle (create_null_elements is "crash"): Windows rejects it
    assert "create_null_elements" not in {k for k, v in _oracle_items() if v != "crash"}
    with pytest.raises(D3DError, match="pVertexElements is NULL") as raised:
        device.CreateVertexDeclaration(None)
    assert raised.value.hr == D3DERR_INVALIDCALL
    with pytest.raises(D3DError, match="does not end with D3DDECL_END"):
        device.CreateVertexDeclaration([element(0, 0, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_POSITION)])


def _oracle_items() -> list[tuple[str, str]]:
    from vertex_input_oracle import ORACLE

    return list(ORACLE.items())


def test_get_declaration_returns_the_elements_and_their_count_with_the_end() -> None:
    device = make_device(8, 8, backend="reference")
    elements = [
        element(0, 0, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_POSITION),
        element(1, 0, D3DDECLTYPE_D3DCOLOR, D3DDECLUSAGE_COLOR),
        element(1, 4, D3DDECLTYPE_FLOAT2, D3DDECLUSAGE_TEXCOORD),
        END,
    ]
    declaration = device.CreateVertexDeclaration(elements)
    assert declaration.GetDeclaration(None) == oracle("get_declaration_count") == 4
    got = declaration.GetDeclaration()
    assert got[3].Stream == oracle("get_declaration_end_stream") == 0xFF
    assert got[3].Type == oracle("get_declaration_end_type") == D3DDECLTYPE_UNUSED
    assert got[2].Offset == oracle("get_declaration_2_offset") == 4
    assert [(e.Stream, e.Offset, e.Type, e.Usage, e.UsageIndex) for e in got] == [
        (e.Stream, e.Offset, e.Type, e.Usage, e.UsageIndex) for e in elements
    ]
    assert declaration.GetDevice() is device
    assert declaration.Release() == 0 == oracle("refs_a_release")


# --- SetVertexDeclaration and SetFVF ---------------------------------------------------------------
def _element_code(e: D3DVERTEXELEMENT9) -> int:
    """The probe's current_element() packing."""
    return (e.Stream | (e.UsageIndex << 4)) | (e.Offset << 8) | (e.Type << 16) | (e.Usage << 24)


def _decl_code(declaration: object) -> int:
    """The probe's current_decl() packing: count, first element's Type, Usage and Offset."""
    if declaration is None:
        return 0
    elements = declaration.GetDeclaration()  # type: ignore[attr-defined]
    first = elements[0]
    return len(elements) | (first.Type << 8) | (first.Usage << 16) | (first.Offset << 24)


def test_fresh_device_has_no_declaration_and_no_fvf() -> None:
    device = make_device(8, 8, backend="reference")
    assert _decl_code(device.GetVertexDeclaration()) == oracle("fresh_get_vertex_declaration") == 0
    assert device.GetFVF() == oracle("fresh_get_fvf") == 0


def test_set_vertex_declaration_gives_get_fvf_of_windows() -> None:
    device = make_device(8, 8, backend="reference")
    position = device.CreateVertexDeclaration([element(0, 0, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_POSITION), END])
    position_color = device.CreateVertexDeclaration(
        [element(0, 0, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_POSITION), element(0, 12, 4, D3DDECLUSAGE_COLOR), END]
    )
    positiont = device.CreateVertexDeclaration([POSITIONT, END])
    # D3D9: Windows reports D3DFVF_XYZ / XYZRHW for position-only declarations (Wine's
    # test_fvf_decl_conversion, todo_wine: the oracle reads 0, fvf_after_decl_position); others give 0.
    device.SetVertexDeclaration(position)
    assert device.GetFVF() == D3DFVF_XYZ and oracle("fvf_after_decl_position") == 0
    device.SetVertexDeclaration(positiont)
    assert device.GetFVF() == D3DFVF_XYZRHW
    device.SetVertexDeclaration(position_color)
    assert device.GetFVF() == oracle("fvf_after_decl_position_color") == 0


def test_set_vertex_declaration_holds_no_reference_the_program_sees() -> None:
    device = make_device(8, 8, backend="reference")
    declaration = device.CreateVertexDeclaration(
        [element(0, 0, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_POSITION), END]
    )
    assert declaration.reference_count == oracle("refs_a_created") == 1
    assert device.SetVertexDeclaration(declaration) == oracle("set_decl_position") == D3D_OK
    assert declaration.reference_count == oracle("refs_a_set") == 1
    got = device.GetVertexDeclaration()
    assert (got is declaration) == bool(oracle("get_decl_is_a"))
    assert declaration.reference_count == oracle("refs_a_after_get") == 2
    got.Release()
    # D3D9: released to 0 while set, it stays the device's declaration (refs_b_set_released,
    # decl_b_after_release_still_current)
    assert declaration.Release() == oracle("refs_b_set_released") == 0
    assert device.GetVertexDeclaration() is declaration


def test_set_fvf_makes_the_declaration_d3d9_makes_of_it() -> None:
    device = make_device(8, 8, backend="reference")
    device.SetFVF(D3DFVF_XYZ | D3DFVF_DIFFUSE)
    made = device.GetVertexDeclaration()
    assert _decl_code(made) == oracle("decl_after_fvf_xyz_diffuse")
    assert _element_code(made.GetDeclaration()[1]) == oracle("decl_after_fvf_xyz_diffuse_element_1")
    device.SetFVF(D3DFVF_XYZ | D3DFVF_DIFFUSE)
    assert (device.GetVertexDeclaration() is made) == bool(oracle("decl_after_same_fvf_is_same"))
    device.SetFVF(D3DFVF_XYZ)
    other = device.GetVertexDeclaration()
    device.SetFVF(D3DFVF_XYZ | D3DFVF_DIFFUSE)
    assert (device.GetVertexDeclaration() is made) == bool(oracle("decl_after_fvf_again_is_first"))
    assert (other is not made) == bool(oracle("decl_after_other_fvf_differs"))


@pytest.mark.parametrize(
    ("fvf", "check", "count"),
    [
        (
            D3DFVF_XYZRHW
            | D3DFVF_NORMAL
            | D3DFVF_PSIZE
            | D3DFVF_DIFFUSE
            | D3DFVF_SPECULAR
            | D3DFVF_TEX2
            | D3DFVF_TEXCOORDSIZE1(0)
            | D3DFVF_TEXCOORDSIZE4(1),
            "decl_after_fvf_all",
            8,
        ),
        (D3DFVF_XYZB3 | D3DFVF_LASTBETA_UBYTE4 | D3DFVF_NORMAL, "decl_after_fvf_xyzb3_ubyte4", 5),
    ],
)
def test_declaration_of_an_fvf_matches_the_oracle_element_by_element(
    fvf: int, check: str, count: int
) -> None:
    device = make_device(8, 8, backend="reference")
    device.SetFVF(fvf)
    made = device.GetVertexDeclaration()
    assert _decl_code(made) == oracle(check)
    elements = made.GetDeclaration()
    assert [_element_code(e) for e in elements] == [oracle(f"{check}_element_{i}") for i in range(count)]


def test_declaration_of_xyzw_is_a_float4_position_and_get_fvf_keeps_the_fvf() -> None:
    device = make_device(8, 8, backend="reference")
    device.SetFVF(D3DFVF_XYZW | D3DFVF_DIFFUSE)
    assert _decl_code(device.GetVertexDeclaration()) == oracle("decl_after_fvf_xyzw")
    assert device.GetFVF() == oracle("fvf_after_fvf_xyzw") == D3DFVF_XYZW | D3DFVF_DIFFUSE


def test_set_fvf_0_keeps_the_declaration_and_null_clears_both() -> None:
    device = make_device(8, 8, backend="reference")
    declaration = device.CreateVertexDeclaration(
        [element(0, 0, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_POSITION), END]
    )
    device.SetVertexDeclaration(declaration)
    assert device.SetFVF(0) == oracle("set_fvf_0_after_decl") == D3D_OK
    assert (device.GetVertexDeclaration() is declaration) == bool(oracle("decl_after_fvf_0"))
    assert device.SetVertexDeclaration(None) == oracle("set_decl_null") == D3D_OK
    assert _decl_code(device.GetVertexDeclaration()) == oracle("decl_after_null") == 0
    assert device.GetFVF() == oracle("fvf_after_decl_null") == 0
    device.SetFVF(D3DFVF_XYZ)
    device.SetVertexDeclaration(None)
    assert device.GetFVF() == oracle("fvf_after_fvf_then_decl_null") == 0


def test_set_vertex_declaration_rejects_other_objects_and_other_devices() -> None:
    device = make_device(8, 8, backend="reference")
    other = make_device(8, 8, backend="reference")
    foreign = other.CreateVertexDeclaration([POSITIONT, END])
    with pytest.raises(D3DError, match="another device"):
        device.SetVertexDeclaration(foreign)
    with pytest.raises(D3DError, match="pDecl must be a IDirect3DVertexDeclaration9"):
        device.SetVertexDeclaration(D3DFVF_XYZ)
    assert device.GetVertexDeclaration() is None


def test_fvf_declarations_convert_both_ways() -> None:
    fvf = D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_DIFFUSE | D3DFVF_TEX2 | D3DFVF_TEXCOORDSIZE4(1)
    layout = decode_declaration(tuple(declaration_of_fvf(fvf)))
    from d3d9emu.fvf import decode_fvf

    fvf_layout = decode_fvf(fvf)
    assert layout.elements == fvf_layout.elements
    assert layout.texcoords == fvf_layout.texcoords and layout.size == fvf_layout.size


def test_blend_usages_and_psize_are_read_into_the_layout() -> None:
    layout = decode_declaration(
        (
            (0, 0, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_POSITION, 0),
            (0, 12, D3DDECLTYPE_FLOAT2, 0, D3DDECLUSAGE_BLENDWEIGHT, 0),
            (0, 20, D3DDECLTYPE_UBYTE4, 0, D3DDECLUSAGE_BLENDINDICES, 0),
            (0, 24, D3DDECLTYPE_FLOAT1, 0, D3DDECLUSAGE_PSIZE, 0),
            (0, 28, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_TANGENT, 0),
        )
    )
    assert [e.name for e in layout.elements] == ["position", "blend", "blend_indices", "psize"]
    assert layout.blend_weights == 2 and layout.psize == 24 and layout.size == 28


# --- what draws read from each type -----------------------------------------------------------------
COLOR_DATA = {
    "d3dcolor": (D3DDECLTYPE_D3DCOLOR, np.full(4, 0x80204060, np.uint32), 4),
    "ubyte4n": (D3DDECLTYPE_UBYTE4N, np.tile(np.array([0x20, 0x40, 0x60, 0x80], np.uint8), 4), 4),
    "float4": (D3DDECLTYPE_FLOAT4, np.tile(np.array([0.25, 0.5, 0.75, 1], np.float32), 4), 16),
    "float3": (D3DDECLTYPE_FLOAT3, np.tile(np.array([0.25, 0.5, 0.75], np.float32), 4), 12),
    "float1": (D3DDECLTYPE_FLOAT1, np.full(4, 0.5, np.float32), 4),
    "short4n": (D3DDECLTYPE_SHORT4N, np.tile(np.array([8192, 16384, 24576, 32767], np.int16), 4), 8),
    "ushort4n": (D3DDECLTYPE_USHORT4N, np.tile(np.array([16384, 32768, 49152, 65535], np.uint16), 4), 8),
    "float16_4": (
        D3DDECLTYPE_FLOAT16_4,
        np.tile(np.array([0x3400, 0x3800, 0x3A00, 0x3C00], np.uint16), 4),
        8,
    ),
    "ubyte4": (D3DDECLTYPE_UBYTE4, np.tile(np.array([0, 1, 0, 1], np.uint8), 4), 4),
    "short4": (D3DDECLTYPE_SHORT4, np.tile(np.array([0, 1, 0, 1], np.int16), 4), 8),
}


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("name", sorted(COLOR_DATA))
def test_color0_of_each_type_draws_as_on_the_oracle(backend: str, name: str) -> None:
    decltype, data, stride = COLOR_DATA[name]
    probe = Probe(backend)
    probe.declare(POSITIONT, element(1, 0, decltype, D3DDECLUSAGE_COLOR))
    probe.bind(0, QUAD_T, 16)
    probe.bind(1, data, stride)
    # exact: each value is a colour the 8-bit target holds after D3D9's rounding
    assert probe.draw_quad() == oracle(f"color_{name}")


@pytest.mark.parametrize("backend", BACKENDS)
def test_udec3_and_dec3n_colours_decode_their_10_bit_fields(backend: str) -> None:
    # hand-computed: UDEC3 (0, 1, 0) is green; DEC3N (511, 256, -512) is (1, 256/511, -1): r 255, g 128, b 0
    probe = Probe(backend)
    probe.declare(POSITIONT, element(1, 0, D3DDECLTYPE_UDEC3, D3DDECLUSAGE_COLOR))
    probe.bind(0, QUAD_T, 16)
    probe.bind(1, np.full(4, 1 << 10, np.uint32), 4)
    assert probe.draw_quad() == 0x00FF00
    probe.declare(POSITIONT, element(1, 0, D3DDECLTYPE_DEC3N, D3DDECLUSAGE_COLOR))
    probe.bind(1, np.full(4, 511 | (256 << 10) | (512 << 20), np.uint32), 4)
    assert channels_within(probe.draw_quad(), 0xFF8000, 1)  # 256/511 * 255 = 127.75


@pytest.mark.parametrize("backend", BACKENDS)
def test_absent_colours_read_white_diffuse_and_black_specular(backend: str) -> None:
    probe = Probe(backend)
    probe.declare(POSITIONT)
    probe.bind(0, QUAD_T, 16)
    assert probe.draw_quad() == oracle("absent_color") == 0xFFFFFF
    probe.device.SetRenderState(D3DRS_SPECULARENABLE, 1)
    assert probe.draw_quad() == oracle("absent_color_specular_enabled")
    probe.device.SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1)
    probe.device.SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_SPECULAR)
    assert probe.draw_quad() == oracle("absent_specular_selected") == 0


def _texture(probe: Probe) -> None:
    """The probe's 4x4 texture: texel (x, y) = x * 0x40 red, y * 0x40 green, 0x11 blue; point sampled."""
    device = probe.device
    texture = device.CreateTexture(4, 4, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED)
    locked = texture.LockRect(0, None, 0)
    texels = np.zeros((4, 4), np.uint32)
    for y in range(4):
        for x in range(4):
            texels[y, x] = 0xFF000000 | (x * 0x40 << 16) | (y * 0x40 << 8) | 0x11
    rows = locked.pBits.reshape(4, -1)
    rows[:, :16] = texels.view(np.uint8).reshape(4, 16)
    texture.UnlockRect(0)
    device.SetTexture(0, texture)
    device.SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1)
    device.SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TEXTURE)
    device.SetSamplerState(0, D3DSAMP_MINFILTER, D3DTEXF_POINT)
    device.SetSamplerState(0, D3DSAMP_MAGFILTER, D3DTEXF_POINT)


TEXCOORD_DATA = {
    "float2": (D3DDECLTYPE_FLOAT2, np.array([0.6, 0.1], np.float32)),
    "float1": (D3DDECLTYPE_FLOAT1, np.array([0.6], np.float32)),
    "short2n": (D3DDECLTYPE_SHORT2N, np.array([19661, 29491], np.int16)),
    "ushort2n": (D3DDECLTYPE_USHORT2N, np.array([39321, 6554], np.uint16)),
    "float16_2": (D3DDECLTYPE_FLOAT16_2, np.array([0x38CD, 0x3666], np.uint16)),
    "short2": (D3DDECLTYPE_SHORT2, np.array([0, 0], np.int16)),
    "ubyte4n": (D3DDECLTYPE_UBYTE4N, np.array([0x99, 0xE6, 0, 0], np.uint8)),
    "d3dcolor": (D3DDECLTYPE_D3DCOLOR, np.array([0x0019E699], np.uint32)),
}


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("name", sorted(TEXCOORD_DATA))
def test_texcoord0_of_each_type_samples_the_oracle_texel(backend: str, name: str) -> None:
    decltype, one = TEXCOORD_DATA[name]
    probe = Probe(backend)
    _texture(probe)
    probe.declare(POSITIONT, element(1, 0, decltype, D3DDECLUSAGE_TEXCOORD))
    probe.bind(0, QUAD_T, 16)
    raw = one.view(np.uint8)
    probe.bind(1, np.tile(raw, 4), raw.nbytes)
    # exact: the same coordinate at every vertex names one texel
    assert probe.draw_quad() == oracle(f"texcoord_{name}")


@pytest.mark.parametrize("backend", BACKENDS)
def test_absent_texcoord_reads_0_0(backend: str) -> None:
    probe = Probe(backend)
    _texture(probe)
    probe.declare(POSITIONT)
    probe.bind(0, QUAD_T, 16)
    assert probe.draw_quad() == oracle("absent_texcoord") == 0x000011


POSITION_DATA = {
    "short4": (
        D3DDECLTYPE_SHORT4,
        np.array([[-1, -1, 0, 1], [1, -1, 0, 1], [-1, 1, 0, 1], [1, 1, 0, 1]], np.int16),
    ),
    "short2": (D3DDECLTYPE_SHORT2, np.array([[-1, -1], [1, -1], [-1, 1], [1, 1]], np.int16)),
    "float16_4": (
        D3DDECLTYPE_FLOAT16_4,
        np.array(
            [
                [0xBC00, 0xBC00, 0, 0x3C00],
                [0x3C00, 0xBC00, 0, 0x3C00],
                [0xBC00, 0x3C00, 0, 0x3C00],
                [0x3C00, 0x3C00, 0, 0x3C00],
            ],
            np.uint16,
        ),
    ),
    "float4_w2_centre": (
        D3DDECLTYPE_FLOAT4,
        np.array([[-1, -1, 0, 2], [1, -1, 0, 2], [-1, 1, 0, 2], [1, 1, 0, 2]], np.float32),
    ),
    "float2_centre": (
        D3DDECLTYPE_FLOAT2,
        np.array([[-0.5, -0.5], [0.5, -0.5], [-0.5, 0.5], [0.5, 0.5]], np.float32),
    ),
}


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("name", sorted(POSITION_DATA))
def test_untransformed_positions_of_other_types_draw(backend: str, name: str) -> None:
    decltype, data = POSITION_DATA[name]
    probe = Probe(backend)
    probe.declare(element(0, 0, decltype, D3DDECLUSAGE_POSITION))
    probe.bind(0, data, data.nbytes // 4)
    assert probe.draw_quad() == oracle(f"position_{name}") == 0xFFFFFF
    if name == "float2_centre":
        assert probe.pixel(4, 4) == oracle("position_float2_corner")


@pytest.mark.parametrize("backend", BACKENDS)
def test_a_declaration_without_position_draws_nothing(backend: str) -> None:
    probe = Probe(backend)
    probe.declare(element(0, 0, D3DDECLTYPE_D3DCOLOR, D3DDECLUSAGE_COLOR))
    probe.bind(0, np.full(4, 0xFFFF0000, np.uint32), 4)
    assert probe.draw_quad() == oracle("no_position")


NORMALS = {
    "float3": (D3DDECLTYPE_FLOAT3, np.tile(np.array([0, 0.6, -0.8], np.float32), 4), 12),
    "float16_4": (D3DDECLTYPE_FLOAT16_4, np.tile(np.array([0, 0x38CD, 0xBA66, 0], np.uint16), 4), 8),
    "short4n": (D3DDECLTYPE_SHORT4N, np.tile(np.array([0, 19661, -26214, 0], np.int16), 4), 8),
}


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("name", sorted(NORMALS))
def test_lit_normals_of_each_type(backend: str, name: str) -> None:
    decltype, data, stride = NORMALS[name]
    probe = Probe(backend)
    device = probe.device
    light = D3DLIGHT9(Type=D3DLIGHT_DIRECTIONAL)
    light.Diffuse.r = light.Diffuse.g = light.Diffuse.b = light.Diffuse.a = 1.0
    light.Direction.z = 1.0
    material = D3DMATERIAL9()
    material.Diffuse.r = material.Diffuse.g = material.Diffuse.b = material.Diffuse.a = 1.0
    device.SetLight(0, light)
    device.LightEnable(0, 1)
    device.SetMaterial(material)
    device.SetRenderState(D3DRS_LIGHTING, 1)
    device.SetRenderState(D3DRS_AMBIENT, 0)
    positions = np.array([[-1, -1, 0.5], [1, -1, 0.5], [-1, 1, 0.5], [1, 1, 0.5]], np.float32)
    probe.declare(
        element(0, 0, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_POSITION), element(1, 0, decltype, D3DDECLUSAGE_NORMAL)
    )
    probe.bind(0, positions, 12)
    probe.bind(1, data, stride)
    # N.L = 0.8 (0xCC); FLOAT16 and SHORT4N store 0.6 and -0.8 to within 1e-4
    assert probe.draw_quad() == oracle(f"lit_normal_{name}") == 0xCCCCCC
    probe.declare(element(0, 0, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_POSITION))
    assert probe.draw_quad() == oracle("lit_absent_normal") == 0


@pytest.mark.parametrize("backend", BACKENDS)
def test_declared_draw_primitive_up_reads_stream_zero_data(backend: str) -> None:
    probe = Probe(backend)
    vertices = np.zeros((4, 5), np.float32)
    vertices[:, :4] = QUAD_T
    vertices.view(np.uint8).reshape(4, 20)[:, 16:] = [0x00, 0x80, 0xFF, 0xFF]
    probe.declare(POSITIONT, element(0, 16, D3DDECLTYPE_UBYTE4N, D3DDECLUSAGE_COLOR))
    device = probe.device
    device.Clear(0, None, 1, 0xFF336699, 1.0, 0)
    device.BeginScene()
    assert device.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, vertices, 20) == oracle("draw_up_decl")
    device.EndScene()
    assert probe.pixel(32, 32) == oracle("draw_up_decl_pixel") == 0x0080FF


@pytest.mark.parametrize("backend", BACKENDS)
def test_psize_blend_and_unknown_usages_do_not_change_an_unlit_draw(backend: str) -> None:
    probe = Probe(backend)
    data = np.zeros((4, 12), np.float32)
    data[:, :4] = QUAD_T
    data[:, 4] = 5.0  # psize
    data[:, 5:7] = 0.5  # blend weights
    data.view(np.uint32)[:, 7] = 0xFF0000FF  # diffuse
    probe.declare(
        POSITIONT,
        element(0, 16, D3DDECLTYPE_FLOAT1, D3DDECLUSAGE_PSIZE),
        element(0, 20, D3DDECLTYPE_FLOAT2, D3DDECLUSAGE_BLENDWEIGHT),
        element(0, 28, D3DDECLTYPE_D3DCOLOR, D3DDECLUSAGE_COLOR),
        element(0, 32, D3DDECLTYPE_UBYTE4, D3DDECLUSAGE_BLENDINDICES),
        element(0, 36, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_TANGENT),
    )
    probe.bind(0, data, 48)
    assert probe.draw_quad() == 0x0000FF
    assert probe.device.GetFVF() == 0
    assert probe.device.GetVertexDeclaration().GetDeclaration(None) == 7
    assert D3DDECLUSAGE_POSITIONT == 9


@pytest.mark.parametrize("backend", BACKENDS)
def test_d3dx_create_mesh_of_any_declaration_draws_its_subset(backend: str) -> None:
    from d3d9emu.d3dx import D3DXCreateMesh

    probe = Probe(backend)
    device = probe.device
    declaration = [
        element(0, 0, D3DDECLTYPE_FLOAT4, D3DDECLUSAGE_POSITIONT),
        element(0, 16, D3DDECLTYPE_UBYTE4N, D3DDECLUSAGE_COLOR),
        END,
    ]
    mesh = D3DXCreateMesh(2, 4, 0x110, declaration, device)  # D3DXMESH_MANAGED
    assert mesh.GetFVF() == 0 and mesh.GetNumBytesPerVertex() == 20
    vertices = np.zeros((4, 5), np.float32)
    vertices[:, :4] = QUAD_T
    vertices.view(np.uint8).reshape(4, 20)[:, 16:] = [0xFF, 0x80, 0x00, 0xFF]
    mesh.LockVertexBuffer(0).view(np.uint8)[:] = vertices.view(np.uint8).reshape(-1)
    mesh.UnlockVertexBuffer()
    mesh.LockIndexBuffer(0).view(np.uint16)[:] = [0, 1, 2, 2, 1, 3]
    mesh.UnlockIndexBuffer()
    device.Clear(0, None, 1, 0xFF336699, 1.0, 0)
    device.BeginScene()
    assert mesh.DrawSubset(0) == D3D_OK
    device.EndScene()
    assert probe.pixel(32, 32) == probe.pixel(5, 58) == 0xFF8000
    assert device.GetVertexDeclaration().GetDeclaration()[1].Type == D3DDECLTYPE_UBYTE4N


def test_d3dx_declarator_from_fvf_and_back() -> None:
    from d3d9emu.d3dx import D3DXDeclaratorFromFVF, D3DXFVFFromDeclarator

    fvf = D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_DIFFUSE | D3DFVF_TEX2 | D3DFVF_TEXCOORDSIZE4(1)
    elements = D3DXDeclaratorFromFVF(fvf)
    assert [(e.Offset, e.Type, e.Usage, e.UsageIndex) for e in elements[:-1]] == [
        (0, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_POSITION, 0),
        (12, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_NORMAL, 0),
        (24, D3DDECLTYPE_D3DCOLOR, D3DDECLUSAGE_COLOR, 0),
        (28, D3DDECLTYPE_FLOAT2, D3DDECLUSAGE_TEXCOORD, 0),
        (36, D3DDECLTYPE_FLOAT4, D3DDECLUSAGE_TEXCOORD, 1),
    ]
    assert elements[-1].Stream == 0xFF
    assert D3DXFVFFromDeclarator(elements) == fvf
    swapped = [
        element(0, 12, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_POSITION),
        element(0, 0, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_NORMAL),
        END,
    ]
    with pytest.raises(D3DError, match="not laid out as an FVF"):
        D3DXFVFFromDeclarator(swapped)
