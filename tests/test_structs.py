import copy
import dataclasses

import numpy as np
import pytest

from d3d9emu.d3dx.math import D3DXCOLOR, D3DXMATRIX, matrix_from_array
from d3d9emu.structs import (
    D3DCAPS9,
    D3DCOLORVALUE,
    D3DINDEXBUFFER_DESC,
    D3DLIGHT9,
    D3DLOCKED_RECT,
    D3DMATERIAL9,
    D3DMATRIX,
    D3DPRESENT_PARAMETERS,
    D3DPSHADERCAPS2_0,
    D3DRECT,
    D3DSURFACE_DESC,
    D3DVECTOR,
    D3DVERTEXBUFFER_DESC,
    D3DVIEWPORT9,
    D3DVSHADERCAPS2_0,
    RECT,
    color_value_to_tuple,
    emulator_caps,
    to_matrix_array,
)

ALL_STRUCTS = [
    D3DCAPS9,
    D3DCOLORVALUE,
    D3DINDEXBUFFER_DESC,
    D3DLIGHT9,
    D3DLOCKED_RECT,
    D3DMATERIAL9,
    D3DMATRIX,
    D3DPRESENT_PARAMETERS,
    D3DPSHADERCAPS2_0,
    D3DRECT,
    D3DSURFACE_DESC,
    D3DVECTOR,
    D3DVERTEXBUFFER_DESC,
    D3DVIEWPORT9,
    D3DVSHADERCAPS2_0,
    RECT,
]


def _all_zero(obj: object) -> bool:
    for f in dataclasses.fields(obj):  # type: ignore[arg-type]
        value = getattr(obj, f.name)
        if dataclasses.is_dataclass(value):
            if not _all_zero(value):
                return False
        elif value not in (0, None):
            return False
    return True


@pytest.mark.parametrize("cls", ALL_STRUCTS, ids=lambda c: c.__name__)
def test_default_construction_is_all_zero(cls: type) -> None:
    assert _all_zero(cls())


def test_field_order_and_names_follow_c() -> None:
    names = [f.name for f in dataclasses.fields(D3DLIGHT9)]
    assert names == [
        "Type", "Diffuse", "Specular", "Ambient", "Position", "Direction", "Range", "Falloff",
        "Attenuation0", "Attenuation1", "Attenuation2", "Theta", "Phi",
    ]  # fmt: skip
    assert [f.name for f in dataclasses.fields(D3DMATERIAL9)] == [
        "Diffuse", "Ambient", "Specular", "Emissive", "Power",
    ]  # fmt: skip
    assert [f.name for f in dataclasses.fields(D3DVIEWPORT9)] == ["X", "Y", "Width", "Height", "MinZ", "MaxZ"]
    pp = [f.name for f in dataclasses.fields(D3DPRESENT_PARAMETERS)]
    assert pp[0] == "BackBufferWidth" and pp[7] == "hDeviceWindow" and pp[-1] == "PresentationInterval"
    assert len(pp) == 14
    caps = [f.name for f in dataclasses.fields(D3DCAPS9)]
    assert caps[:3] == ["DeviceType", "AdapterOrdinal", "Caps"]
    assert caps[-1] == "MaxPixelShader30InstructionSlots"
    assert "VS20Caps" in caps and "PS20Caps" in caps and "MaxNpatchTessellationLevel" in caps
    assert len(caps) == 69


def test_present_parameters_window_defaults_to_none() -> None:
    pp = D3DPRESENT_PARAMETERS()
    assert pp.hDeviceWindow is None
    pp.hDeviceWindow = "window"
    assert pp.hDeviceWindow == "window"


def test_keyword_construction_and_nested_defaults_are_independent() -> None:
    a = D3DLIGHT9(Type=3, Range=100.0)
    b = D3DLIGHT9()
    assert a.Type == 3 and a.Range == 100.0
    a.Diffuse.r = 1.0
    assert b.Diffuse.r == 0.0
    assert a.Diffuse == D3DCOLORVALUE(1.0, 0.0, 0.0, 0.0)


def test_nested_assignment_writes_through() -> None:
    light = D3DLIGHT9()
    light.Diffuse.r = 1.0
    light.Diffuse.g = 0.5
    light.Direction.z = -1
    assert light.Diffuse.r == 1.0
    assert light.Diffuse.g == 0.5
    assert light.Direction.z == -1.0 and isinstance(light.Direction.z, float)


def test_assigning_a_nested_struct_copies_it_like_c() -> None:
    mat = D3DMATERIAL9()
    colour = D3DCOLORVALUE(0.25, 0.5, 0.75, 1.0)
    mat.Diffuse = colour
    colour.r = 9.0
    assert mat.Diffuse.r == 0.25
    mat.Ambient = (0.1, 0.2, 0.3, 0.4)
    assert mat.Ambient == D3DCOLORVALUE(0.1, 0.2, 0.3, 0.4)
    with pytest.raises(TypeError):
        mat.Emissive = 5
    with pytest.raises(TypeError):
        mat.Emissive = (1.0, 2.0)


def test_floats_are_stored_unrounded() -> None:
    c = D3DCOLORVALUE(0.1, 1, 2, 3)
    assert c.r == 0.1
    assert c.g == 1.0 and isinstance(c.g, float)
    vp = D3DVIEWPORT9(MinZ=0.3, MaxZ=np.float32(1.0))
    assert vp.MinZ == 0.3 and type(vp.MaxZ) is float


def test_int_fields_take_integers() -> None:
    vp = D3DVIEWPORT9(0, 0, 640.0, np.int64(480))
    assert vp.Width == 640 and type(vp.Width) is int
    assert vp.Height == 480 and type(vp.Height) is int
    with pytest.raises(TypeError):
        vp.Width = 1.5
    with pytest.raises(TypeError):
        vp.X = "0"
    with pytest.raises(TypeError):
        D3DCOLORVALUE(r="red")


def test_float_fields_take_real_numbers_a_double_holds() -> None:
    """A float field stores a double: 1e39 and NaN as given (SetMaterial rounds them as C does), an
    integer beyond a double's range is a ValueError, a complex number (numpy's too) a TypeError."""
    light = D3DLIGHT9()
    light.Range = 1e39
    light.Falloff = 10**300
    assert light.Range == 1e39 and light.Falloff == 1e300
    with pytest.raises(ValueError, match="D3DLIGHT9.Range: an integer of 1329 bits"):
        light.Range = 10**400
    for value in (1j, np.complex128(1), None, "1.0", b"1"):
        with pytest.raises(TypeError, match="D3DLIGHT9.Range expects a number"):
            light.Range = value
    assert light.Range == 1e39


def test_unknown_field_is_rejected() -> None:
    light = D3DLIGHT9()
    with pytest.raises(AttributeError):
        light.diffuse = D3DCOLORVALUE()  # type: ignore[attr-defined]


def test_equality_is_by_value() -> None:
    assert D3DVECTOR(1, 2, 3) == D3DVECTOR(1.0, 2.0, 3.0)
    assert D3DVECTOR(1, 2, 3) != D3DVECTOR(1, 2, 4)
    assert D3DRECT(0, 0, 4, 4) == D3DRECT(x2=4, y2=4)
    assert RECT(1, 2, 3, 4) != D3DRECT(1, 2, 3, 4)


def test_deepcopy_is_independent() -> None:
    light = D3DLIGHT9(Type=1)
    light.Diffuse.r = 0.5
    dup = copy.deepcopy(light)
    assert dup == light and dup is not light
    dup.Diffuse.r = 0.75
    dup.Range = 10.0
    assert light.Diffuse.r == 0.5 and light.Range == 0.0


def test_shallow_copy_also_copies_nested_structs() -> None:
    mat = D3DMATERIAL9(Power=8.0)
    dup = copy.copy(mat)
    dup.Specular.g = 1.0
    assert mat.Specular.g == 0.0
    assert dup.Power == 8.0


def test_matrix_positional_construction_and_m_view() -> None:
    m = D3DMATRIX(*range(16))
    assert m._11 == 0.0 and m._12 == 1.0 and m._24 == 7.0 and m._41 == 12.0 and m._44 == 15.0
    assert m.m[0][1] == 1.0
    assert m.m[2][3] == 11.0
    assert m.m[3][0] == 12.0
    assert [list(r) for r in m.m] == [[0, 1, 2, 3], [4, 5, 6, 7], [8, 9, 10, 11], [12, 13, 14, 15]]


def test_matrix_m_writes_through_to_fields() -> None:
    m = D3DMATRIX()
    m.m[1][2] = 5
    m.m[3][0] = -2.5
    assert m._23 == 5.0 and isinstance(m._23, float)
    assert m._41 == -2.5
    m._34 = 7.0
    assert m.m[2][3] == 7.0
    with pytest.raises(IndexError):
        m.m[4]
    m.m = [[1, 0, 0, 0], [0, 2, 0, 0], [0, 0, 3, 0], [4, 5, 6, 1]]
    assert (m._11, m._22, m._33, m._41, m._42, m._43, m._44) == (1, 2, 3, 4, 5, 6, 1)


def test_matrix_deepcopy_is_independent() -> None:
    m = D3DMATRIX(*range(16))
    dup = copy.deepcopy(m)
    dup.m[0][0] = 99.0
    assert m._11 == 0.0 and dup._11 == 99.0


def test_emulator_caps() -> None:
    caps = emulator_caps()
    assert isinstance(caps, D3DCAPS9)
    assert caps.DeviceType == 1 and caps.AdapterOrdinal == 0
    assert caps.MaxActiveLights == 8
    assert caps.MaxUserClipPlanes == 6
    assert caps.MaxVertexBlendMatrices == 4 and caps.MaxVertexBlendMatrixIndex == 255
    assert caps.MaxStreams == 16
    assert caps.MaxPrimitiveCount == 0xFFFFF
    assert caps.MaxVertexIndex == 0xFFFFFF
    assert caps.MaxTextureWidth == 16384 and caps.MaxTextureHeight == 16384
    assert caps.MaxPointSize == 255.0
    assert caps.VertexShaderVersion == 0 and caps.PixelShaderVersion == 0
    assert caps.MaxSimultaneousTextures == 8 and caps.MaxTextureBlendStages == 8
    assert caps.TextureOpCaps == 0x3FFFFFF & ~0x10000  # every D3DTOP, DISABLE .. LERP, but PREMODULATE
    assert caps.TextureAddressCaps == 0x01 | 0x02 | 0x04 | 0x08 | 0x10 | 0x20
    min_filters = 0x100 | 0x200 | 0x400
    mip_filters = 0x10000 | 0x20000
    mag_filters = 0x1000000 | 0x2000000 | 0x4000000
    assert caps.TextureFilterCaps == min_filters | mip_filters | mag_filters
    # 0x2000 VOLUMEMAP, 0x8000 MIPVOLUMEMAP
    assert caps.TextureCaps == 0x01 | 0x04 | 0x400 | 0x800 | 0x2000 | 0x4000 | 0x8000 | 0x10000
    assert (caps.VolumeTextureFilterCaps, caps.MaxVolumeExtent) == (caps.TextureFilterCaps, 2048)
    assert caps.FVFCaps & 0xFFFF == 8
    assert caps.FVFCaps & 0x80000 == 0
    # lights, local viewer, material source, TEXGEN, TEXGEN_SPHEREMAP
    assert caps.VertexProcessingCaps == 0x08 | 0x10 | 0x20 | 0x02 | 0x01 | 0x100 | 0x40  # 0x40: TWEENING
    assert caps.ShadeCaps == 0x00008 | 0x00200 | 0x80000
    assert caps.RasterCaps == 0x80 | 0x100 | 0x10000 | 0x10 | 0x200000 | 0x100000
    assert caps.ZCmpCaps == 0xFF
    # CULLNONE, CULLCW, CULLCCW, CLIPTLVERTS, TSSARGTEMP, PERSTAGECONSTANT, MASKZ, COLORWRITEENABLE, BLENDOP,
    # SEPARATEALPHABLEND
    assert caps.PrimitiveMiscCaps == 0x10 | 0x20 | 0x40 | 0x200 | 0x400 | 0x8000 | 0x2 | 0x80 | 0x800 | 0x20000  # noqa: E501
    assert caps.AlphaCmpCaps == 0xFF
    assert caps.SrcBlendCaps == caps.DestBlendCaps == 0x27FF
    assert caps.DevCaps == 0x10000 | 0x400 | 0x80000
    assert caps.VS20Caps == D3DVSHADERCAPS2_0()
    assert emulator_caps() is not caps


def test_to_matrix_array_accepts_the_documented_forms() -> None:
    expected = np.arange(16, dtype=np.float64).reshape(4, 4)
    for src in (
        D3DMATRIX(*range(16)),
        [[0, 1, 2, 3], [4, 5, 6, 7], [8, 9, 10, 11], [12, 13, 14, 15]],
        tuple(range(16)),
        np.arange(16, dtype=np.float32).reshape(4, 4),
        np.arange(16),
    ):
        arr = to_matrix_array(src)
        assert arr.dtype == np.float64 and arr.shape == (4, 4)
        assert np.array_equal(arr, expected)


def test_to_matrix_array_returns_a_copy() -> None:
    src = np.eye(4)
    arr = to_matrix_array(src)
    arr[0, 0] = 5.0
    assert src[0, 0] == 1.0


def test_to_matrix_array_rejects_bad_input() -> None:
    with pytest.raises(TypeError):
        to_matrix_array(5)
    with pytest.raises(TypeError):
        to_matrix_array("abcdefghijklmnop")
    with pytest.raises(TypeError):
        to_matrix_array(D3DVECTOR())
    with pytest.raises(ValueError):
        to_matrix_array(np.eye(3))
    with pytest.raises(ValueError):
        to_matrix_array([1, 2, 3])
    with pytest.raises(ValueError):
        to_matrix_array([[1, 2], [3]])
    # The elements must be real numbers a double holds: no strings, complex numbers or None.
    with pytest.raises(TypeError, match="numbers"):
        to_matrix_array(["1"] * 16)
    with pytest.raises(TypeError, match="numbers"):
        to_matrix_array(np.eye(4) * 1j)
    with pytest.raises(TypeError, match="matrix element 3 expects a number"):
        to_matrix_array([0, 0, 0, None] + [0] * 12)
    with pytest.raises(ValueError, match="matrix element 0: an integer of 1329 bits"):
        to_matrix_array([10**400] + [0] * 15)
    assert to_matrix_array([2**64] + [0] * 15)[0, 0] == 2.0**64  # an object array of ints a double holds


def test_matrix_from_array() -> None:
    m = matrix_from_array(np.arange(16).reshape(4, 4) * 0.1)
    assert isinstance(m, D3DXMATRIX)
    assert m._12 == 0.1 and m._44 == pytest.approx(1.5)
    assert m._13 == 0.2


def test_color_value_to_tuple() -> None:
    assert color_value_to_tuple(D3DCOLORVALUE(0.1, 0.2, 0.3, 0.4)) == (0.1, 0.2, 0.3, 0.4)
    assert color_value_to_tuple(D3DXCOLOR(1, 0.5, 0, 1)) == (1.0, 0.5, 0.0, 1.0)
    with pytest.raises(TypeError):
        color_value_to_tuple((1.0, 1.0, 1.0, 1.0))  # type: ignore[arg-type]
    with pytest.raises(TypeError):
        color_value_to_tuple(0xFFFFFFFF)  # type: ignore[arg-type]


def test_locked_rect_holds_any_buffer() -> None:
    buf = bytearray(16)
    lr = D3DLOCKED_RECT(Pitch=4, pBits=buf)
    assert lr.pBits is buf and lr.Pitch == 4


def test_field_tables_are_public() -> None:
    assert D3DLIGHT9.field_names[:3] == ("Type", "Diffuse", "Specular")
    assert "Range" in D3DLIGHT9.float_fields and "Type" in D3DLIGHT9.int_fields
    assert D3DLIGHT9.struct_fields["Position"] is D3DVECTOR
    assert D3DMATRIX.field_names == tuple(f"_{i}{j}" for i in range(1, 5) for j in range(1, 5))
