import copy
import math
import operator

import numpy as np
import pytest

from d3d9emu.d3dx import math as d3dx_math
from d3d9emu.d3dx.math import (
    D3DX_1BYPI,
    D3DX_PI,
    D3DXCOLOR,
    D3DXMATRIX,
    D3DXVECTOR2,
    D3DXVECTOR3,
    D3DXVECTOR4,
    D3DXColorLerp,
    D3DXColorModulate,
    D3DXColorNegative,
    D3DXColorScale,
    D3DXMatrixDeterminant,
    D3DXMatrixIdentity,
    D3DXMatrixInverse,
    D3DXMatrixIsIdentity,
    D3DXMatrixLookAtLH,
    D3DXMatrixLookAtRH,
    D3DXMatrixMultiply,
    D3DXMatrixOrthoLH,
    D3DXMatrixOrthoOffCenterLH,
    D3DXMatrixOrthoOffCenterRH,
    D3DXMatrixOrthoRH,
    D3DXMatrixPerspectiveFovLH,
    D3DXMatrixPerspectiveFovRH,
    D3DXMatrixPerspectiveLH,
    D3DXMatrixPerspectiveOffCenterLH,
    D3DXMatrixPerspectiveOffCenterRH,
    D3DXMatrixPerspectiveRH,
    D3DXMatrixRotationAxis,
    D3DXMatrixRotationX,
    D3DXMatrixRotationY,
    D3DXMatrixRotationYawPitchRoll,
    D3DXMatrixRotationZ,
    D3DXMatrixScaling,
    D3DXMatrixTranslation,
    D3DXMatrixTranspose,
    D3DXToDegree,
    D3DXToRadian,
    D3DXVec3Add,
    D3DXVec3Cross,
    D3DXVec3Dot,
    D3DXVec3Length,
    D3DXVec3LengthSq,
    D3DXVec3Lerp,
    D3DXVec3Normalize,
    D3DXVec3Scale,
    D3DXVec3Subtract,
    D3DXVec3Transform,
    D3DXVec3TransformCoord,
    D3DXVec3TransformNormal,
    D3DXVec4Transform,
)
from d3d9emu.structs import D3DCOLORVALUE, D3DLIGHT9, D3DMATRIX, D3DVECTOR, to_matrix_array


def f32(x: float) -> float:
    return float(np.float32(x))


def rows(m: D3DMATRIX) -> list[list[float]]:
    return to_matrix_array(m).tolist()


def assert_matrix(m: D3DMATRIX, expected: list[list[float]], tol: float = 1e-6) -> None:
    np.testing.assert_allclose(to_matrix_array(m), np.array(expected, dtype=np.float64), rtol=0, atol=tol)


def assert_vec(v: object, expected: tuple[float, ...], tol: float = 1e-6) -> None:
    assert list(v) == pytest.approx(list(expected), abs=tol)  # type: ignore[call-overload]


def all_float32(m: D3DMATRIX) -> bool:
    a = to_matrix_array(m)
    return bool(np.array_equal(a, a.astype(np.float32).astype(np.float64)))


# ---------------------------------------------------------------- constants


def test_every_function_carries_its_name_and_c_prototype() -> None:
    for name in d3dx_math.__all__:
        function = getattr(d3dx_math, name)
        if callable(function) and not isinstance(function, type):
            assert function.__name__ == name
            assert f" {name}(" in function.__doc__ or function.__doc__.startswith(f"{name}(")
    assert D3DXMatrixPerspectiveFovRH.__doc__ == (
        "D3DXMATRIX* D3DXMatrixPerspectiveFovRH(D3DXMATRIX *pOut, FLOAT fovy, FLOAT Aspect, FLOAT zn,"
        " FLOAT zf)"
    )
    assert D3DXColorLerp.__doc__ == (
        "D3DXCOLOR* D3DXColorLerp(D3DXCOLOR *pOut, CONST D3DXCOLOR *pC1, CONST D3DXCOLOR *pC2, FLOAT s)"
    )


def test_constants_and_angle_conversions() -> None:
    assert D3DX_PI == 3.141592654
    assert D3DX_1BYPI == 0.318309886
    assert D3DXToRadian(180.0) == pytest.approx(3.141592654)
    assert D3DXToRadian(90) == pytest.approx(1.570796327)
    assert D3DXToDegree(D3DX_PI) == pytest.approx(180.0)
    assert D3DXToDegree(1.0) == pytest.approx(57.29577951)


# ---------------------------------------------------------------- D3DXCOLOR


def test_color_dword_conversion_rounds_like_d3dx() -> None:
    # 0.5*255+0.5 = 128 -> 0x80, 0.25*255+0.5 = 64.25 -> 0x40
    assert int(D3DXCOLOR(1, 0.5, 0.25, 1)) == 0xFF8040 | 0xFF000000
    assert D3DXCOLOR(1, 0.5, 0.25, 1).__index__() == 0xFFFF8040
    assert operator.index(D3DXCOLOR(0, 0, 1, 0)) == 0x000000FF
    # 0.2*255+0.5 = 51.5 -> 51 (0x33); 0.999*255+0.5 = 255.245 -> 255
    assert int(D3DXCOLOR(0.2, 0.999, 0.0, 0.5)) == 0x80_33_FF_00


def test_color_dword_conversion_clamps() -> None:
    assert int(D3DXCOLOR(2.0, -1.0, 0.5, 0.0)) == 0x00FF0080
    assert int(D3DXCOLOR(1.5, 1.5, 1.5, 1.5)) == 0xFFFFFFFF
    assert int(D3DXCOLOR()) == 0
    assert int(D3DXCOLOR(float("nan"), 0, 0, 1)) == 0xFF000000


def test_color_from_dword() -> None:
    c = D3DXCOLOR(0xFF336699)
    assert (c.r, c.g, c.b, c.a) == pytest.approx((0.2, 0.4, 0.6, 1.0), abs=1e-7)
    inv = np.float32(1.0) / np.float32(255.0)
    assert c.r == float(inv * np.float32(0x33))
    assert c.a == 1.0
    assert int(c) == 0xFF336699
    black = D3DXCOLOR(0x00000000)
    assert (black.r, black.g, black.b, black.a) == (0.0, 0.0, 0.0, 0.0)
    half_alpha = D3DXCOLOR(0x80FF0000)
    assert half_alpha.r == 1.0 and half_alpha.g == 0.0
    assert half_alpha.a == pytest.approx(128 / 255, abs=1e-7)


def test_color_constructors() -> None:
    c = D3DXCOLOR(0.1, 0.2, 0.3, 0.4)
    assert (c.r, c.g, c.b, c.a) == (0.1, 0.2, 0.3, 0.4)
    assert isinstance(c, D3DCOLORVALUE)
    from_value = D3DXCOLOR(D3DCOLORVALUE(0.5, 0.25, 0.125, 1.0))
    assert (from_value.r, from_value.g, from_value.b, from_value.a) == (0.5, 0.25, 0.125, 1.0)
    assert D3DXCOLOR(b=1.0) == D3DCOLORVALUE(0, 0, 1, 0)
    with pytest.raises(TypeError):
        D3DXCOLOR(0.5)


def test_color_arithmetic_stays_d3dxcolor() -> None:
    white = D3DXCOLOR(1.0, 1.0, 1.0, 1.0)
    c = white * 0.4
    assert isinstance(c, D3DXCOLOR)
    assert (c.r, c.g, c.b, c.a) == (f32(0.4),) * 4
    assert 0.5 * white == D3DXCOLOR(0.5, 0.5, 0.5, 0.5)
    assert white / 4 == D3DXCOLOR(0.25, 0.25, 0.25, 0.25)
    assert white + D3DXCOLOR(0, 0.5, 0, 0) == D3DXCOLOR(1.0, 1.5, 1.0, 1.0)
    assert white - D3DXCOLOR(0.5, 0, 0.25, 1) == D3DXCOLOR(0.5, 1.0, 0.75, 0.0)
    assert -D3DXCOLOR(1, 0, 0.5, 1) == D3DXCOLOR(-1, 0, -0.5, -1)
    assert D3DXCOLOR(1, 0, 0, 1) != D3DXCOLOR(1, 0, 0, 0)
    acc = D3DXCOLOR(0.25, 0.25, 0.25, 0.25)
    alias = acc
    acc += white
    assert alias is acc and acc == D3DXCOLOR(1.25, 1.25, 1.25, 1.25)


def test_color_product_assigns_into_a_light() -> None:
    light = D3DLIGHT9()
    colour = D3DXCOLOR(1.0, 0.5, 0.0, 1.0)
    light.Diffuse = colour
    light.Ambient = colour * 0.4
    light.Specular = colour * 0.6
    assert light.Diffuse.g == 0.5
    assert (light.Ambient.r, light.Ambient.g, light.Ambient.b) == (f32(0.4), f32(0.2), 0.0)
    assert light.Specular.r == f32(0.6)


def test_color_functions() -> None:
    a = D3DXCOLOR(1.0, 0.5, 0.25, 1.0)
    b = D3DXCOLOR(0.5, 0.5, 0.5, 0.5)
    assert D3DXColorModulate(a, b) == D3DXCOLOR(0.5, 0.25, 0.125, 0.5)
    assert D3DXColorScale(a, 2.0) == D3DXCOLOR(2.0, 1.0, 0.5, 2.0)
    assert D3DXColorLerp(D3DXCOLOR(0, 0, 0, 0), D3DXCOLOR(1, 0.5, 2, 4), 0.25) == D3DXCOLOR(
        0.25, 0.125, 0.5, 1.0
    )
    assert D3DXColorNegative(a) == D3DXCOLOR(0.0, 0.5, 0.75, 1.0)
    out = D3DXCOLOR()
    assert D3DXColorModulate(out, a, b) is out
    assert out == D3DXCOLOR(0.5, 0.25, 0.125, 0.5)
    plain = D3DCOLORVALUE()
    assert D3DXColorScale(plain, a, 0.5) is plain and plain.r == 0.5


# ---------------------------------------------------------------- vectors


def test_vector3_construction_and_unpacking() -> None:
    v = D3DXVECTOR3(1, 2, 3)
    assert isinstance(v, D3DVECTOR)
    assert (v.x, v.y, v.z) == (1.0, 2.0, 3.0)
    x, y, z = v
    assert (x, y, z) == (1.0, 2.0, 3.0)
    assert v[0] == 1.0 and v[2] == 3.0 and len(v) == 3
    v[1] = 5
    assert v.y == 5.0
    assert repr(D3DXVECTOR3(1, 2, 3)) == "D3DXVECTOR3(1.0, 2.0, 3.0)"
    assert D3DXVECTOR3() == D3DVECTOR(0, 0, 0)
    assert D3DXVECTOR3(D3DVECTOR(4, 5, 6)) == D3DXVECTOR3(4, 5, 6)
    assert D3DXVECTOR3((7, 8, 9)) == D3DXVECTOR3(7, 8, 9)
    assert D3DXVECTOR3(z=2) == D3DXVECTOR3(0, 0, 2)
    with pytest.raises(TypeError):
        D3DXVECTOR3(1, 2, 3, 4)


def test_vector3_arithmetic() -> None:
    a = D3DXVECTOR3(1, 2, 3)
    b = D3DXVECTOR3(4, 5, 6)
    assert a + b == D3DXVECTOR3(5, 7, 9)
    assert b - a == D3DXVECTOR3(3, 3, 3)
    assert a * 2 == D3DXVECTOR3(2, 4, 6)
    assert 2 * a == D3DXVECTOR3(2, 4, 6)
    assert np.float32(2) * a == D3DXVECTOR3(2, 4, 6)
    assert a / 2 == D3DXVECTOR3(0.5, 1, 1.5)
    assert -a == D3DXVECTOR3(-1, -2, -3)
    assert a == D3DVECTOR(1, 2, 3) and D3DVECTOR(1, 2, 3) == a
    assert a != b
    assert isinstance(a + D3DVECTOR(1, 1, 1), D3DXVECTOR3)
    assert D3DVECTOR(1, 1, 1) - a == D3DXVECTOR3(0, -1, -2)
    assert a * 0.1 == D3DXVECTOR3(f32(0.1), f32(0.2), f32(0.1 * 3))
    c = copy.deepcopy(a)
    c += b
    assert c == D3DXVECTOR3(5, 7, 9) and a == D3DXVECTOR3(1, 2, 3)


def test_vector2_and_vector4() -> None:
    v2 = D3DXVECTOR2(1, 2)
    assert v2 * 3 == D3DXVECTOR2(3, 6) and (v2 + v2).y == 4.0
    v4 = D3DXVECTOR4(1, 2, 3, 4)
    assert tuple(v4) == (1.0, 2.0, 3.0, 4.0)
    assert v4 - D3DXVECTOR4(1, 1, 1, 1) == D3DXVECTOR4(0, 1, 2, 3)
    assert -v4 / 2 == D3DXVECTOR4(-0.5, -1, -1.5, -2)
    assert D3DXVECTOR4(D3DXVECTOR3(1, 2, 3), 1) == D3DXVECTOR4(1, 2, 3, 1)
    assert repr(D3DXVECTOR4()) == "D3DXVECTOR4(0.0, 0.0, 0.0, 0.0)"


def test_vector3_functions() -> None:
    assert D3DXVec3Length((3, 4, 12)) == 13.0
    assert D3DXVec3LengthSq(D3DXVECTOR3(3, 4, 12)) == 169.0
    assert D3DXVec3Dot((1, 2, 3), D3DVECTOR(4, 5, 6)) == 32.0
    assert D3DXVec3Cross((1, 0, 0), (0, 1, 0)) == D3DXVECTOR3(0, 0, 1)
    assert D3DXVec3Cross((1, 2, 3), (4, 5, 6)) == D3DXVECTOR3(-3, 6, -3)
    assert D3DXVec3Add((1, 2, 3), (1, 1, 1)) == D3DXVECTOR3(2, 3, 4)
    assert D3DXVec3Subtract((1, 2, 3), (1, 1, 1)) == D3DXVECTOR3(0, 1, 2)
    assert D3DXVec3Scale((1, 2, 3), 2) == D3DXVECTOR3(2, 4, 6)
    assert D3DXVec3Lerp((0, 0, 0), (10, 20, 30), 0.25) == D3DXVECTOR3(2.5, 5, 7.5)
    n = D3DXVec3Normalize(D3DXVECTOR3(3, 4, 0))
    assert n == D3DXVECTOR3(f32(0.6), f32(0.8), 0.0)
    assert D3DXVec3Normalize((0, 0, 0)) == D3DXVECTOR3(0, 0, 0)
    with pytest.raises(TypeError):
        D3DXVec3Length((1, 2))


def test_vector_c_form_fills_and_returns_out() -> None:
    out = D3DXVECTOR3(9, 9, 9)
    assert D3DXVec3Normalize(out, (0, 0, 5)) is out
    assert out == D3DXVECTOR3(0, 0, 1)
    plain = D3DVECTOR()
    assert D3DXVec3Cross(plain, (1, 0, 0), (0, 1, 0)) is plain
    assert plain == D3DVECTOR(0, 0, 1)
    v = D3DXVECTOR3(0, 3, 4)
    assert D3DXVec3Normalize(v, v) is v and v == D3DXVECTOR3(0, f32(0.6), f32(0.8))
    with pytest.raises(TypeError):
        D3DXVec3Normalize(D3DXMATRIX(), (1, 0, 0))


def test_transform_coord_divides_by_w() -> None:
    m = D3DXMatrixIdentity()
    m._44 = 2.0
    assert D3DXVec3TransformCoord((2, 4, 6), m) == D3DXVECTOR3(1, 2, 3)
    proj = D3DXMatrixPerspectiveFovLH(D3DX_PI / 2, 1.0, 1.0, 100.0)
    assert D3DXVec3TransformCoord((0, 0, 1), proj).z == pytest.approx(0.0, abs=1e-6)
    assert D3DXVec3TransformCoord((0, 0, 100), proj).z == pytest.approx(1.0, abs=1e-6)
    # x = 10 at depth 10 with a 90-degree fov lands on the right edge
    assert D3DXVec3TransformCoord((10, 0, 10), proj).x == pytest.approx(1.0, abs=1e-6)


def test_transform_normal_ignores_translation_and_transform_keeps_w() -> None:
    m = D3DXMatrixScaling(2, 3, 4) * D3DXMatrixTranslation(10, 20, 30)
    assert D3DXVec3TransformNormal((1, 1, 1), m) == D3DXVECTOR3(2, 3, 4)
    assert D3DXVec3TransformCoord((1, 1, 1), m) == D3DXVECTOR3(12, 23, 34)
    p = D3DXMatrixIdentity()
    p._34, p._44 = 1.0, 0.0
    v4 = D3DXVec3Transform((1, 2, 5), p)
    assert isinstance(v4, D3DXVECTOR4) and v4 == D3DXVECTOR4(1, 2, 5, 5)
    assert D3DXVec4Transform((1, 2, 3, 1), D3DXMatrixTranslation(1, 1, 1)) == D3DXVECTOR4(2, 3, 4, 1)
    out = D3DXVECTOR4()
    assert D3DXVec4Transform(out, D3DXVECTOR4(1, 0, 0, 0), D3DXMatrixTranslation(5, 5, 5)) is out
    assert out == D3DXVECTOR4(1, 0, 0, 0)


# ---------------------------------------------------------------- rotations


def test_rotation_conventions() -> None:
    half_pi = math.pi / 2
    assert_vec(D3DXVec3TransformCoord((1, 0, 0), D3DXMatrixRotationY(half_pi)), (0, 0, -1))
    assert_vec(D3DXVec3TransformCoord((1, 0, 0), D3DXMatrixRotationZ(half_pi)), (0, 1, 0))
    assert_vec(D3DXVec3TransformCoord((0, 1, 0), D3DXMatrixRotationX(half_pi)), (0, 0, 1))
    assert_vec(D3DXVec3TransformCoord((0, 0, 1), D3DXMatrixRotationX(half_pi)), (0, -1, 0))


def test_rotation_matrix_entries() -> None:
    c, s = math.cos(0.3), math.sin(0.3)
    assert_matrix(D3DXMatrixRotationX(0.3), [[1, 0, 0, 0], [0, c, s, 0], [0, -s, c, 0], [0, 0, 0, 1]])
    assert_matrix(D3DXMatrixRotationY(0.3), [[c, 0, -s, 0], [0, 1, 0, 0], [s, 0, c, 0], [0, 0, 0, 1]])
    assert_matrix(D3DXMatrixRotationZ(0.3), [[c, s, 0, 0], [-s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])


def test_results_are_rounded_to_float32() -> None:
    m = D3DXMatrixRotationX(0.1)
    assert m._22 == float(np.float32(np.cos(0.1)))
    assert m._23 == float(np.float32(np.sin(0.1)))
    assert m._32 == -float(np.float32(np.sin(0.1)))
    assert m._22 != math.cos(0.1)
    for mat in (
        D3DXMatrixRotationYawPitchRoll(0.1, 0.2, 0.3),
        D3DXMatrixLookAtLH((0, 3, -5), (0, 0, 0), (0, 1, 0)),
        D3DXMatrixPerspectiveFovLH(0.7, 1.3, 0.1, 1000),
        D3DXMatrixInverse(D3DXMatrixRotationAxis((1, 2, 3), 0.7)),
        D3DXMatrixRotationZ(0.1) * D3DXMatrixRotationX(0.2),
    ):
        assert all_float32(mat)
    assert D3DXVec3Length((1, 1, 1)) == f32(math.sqrt(3))


def test_rotation_axis_normalises_the_axis() -> None:
    assert_matrix(D3DXMatrixRotationAxis((0, 2, 0), 0.4), rows(D3DXMatrixRotationY(0.4)))
    assert_matrix(D3DXMatrixRotationAxis(D3DXVECTOR3(5, 0, 0), 0.4), rows(D3DXMatrixRotationX(0.4)))
    assert_matrix(D3DXMatrixRotationAxis((0, 0, 0.5), 0.4), rows(D3DXMatrixRotationZ(0.4)))
    # 120 degrees about (1,1,1) cycles the axes x -> y -> z
    r = D3DXMatrixRotationAxis((1, 1, 1), 2 * math.pi / 3)
    assert_vec(D3DXVec3TransformCoord((1, 0, 0), r), (0, 1, 0))
    assert_vec(D3DXVec3TransformCoord((0, 1, 0), r), (0, 0, 1))


def test_yaw_pitch_roll_order() -> None:
    assert_matrix(D3DXMatrixRotationYawPitchRoll(0.5, 0, 0), rows(D3DXMatrixRotationY(0.5)))
    assert_matrix(D3DXMatrixRotationYawPitchRoll(0, 0.5, 0), rows(D3DXMatrixRotationX(0.5)))
    assert_matrix(D3DXMatrixRotationYawPitchRoll(0, 0, 0.5), rows(D3DXMatrixRotationZ(0.5)))
    combined = D3DXMatrixRotationZ(0.3) * D3DXMatrixRotationX(0.2) * D3DXMatrixRotationY(0.1)
    assert_matrix(D3DXMatrixRotationYawPitchRoll(0.1, 0.2, 0.3), rows(combined))
    # roll then pitch: x axis rolled 90 degrees is +y, pitching +y by 90 degrees gives +z
    ypr = D3DXMatrixRotationYawPitchRoll(0, math.pi / 2, math.pi / 2)
    assert_vec(D3DXVec3TransformCoord((1, 0, 0), ypr), (0, 0, 1))


# ---------------------------------------------------------------- view and projection


S34 = 1.0 / math.sqrt(34.0)


def test_look_at_lh_by_hand() -> None:
    # zaxis = (0,-3,5)/sqrt34, xaxis = (1,0,0), yaxis = (0,5,3)/sqrt34; translation (0, 0, sqrt34)
    m = D3DXMatrixLookAtLH(D3DXVECTOR3(0, 3, -5), D3DXVECTOR3(0, 0, 0), D3DXVECTOR3(0, 1, 0))
    assert_matrix(
        m,
        [
            [1, 0, 0, 0],
            [0, 5 * S34, -3 * S34, 0],
            [0, 3 * S34, 5 * S34, 0],
            [0, 0, math.sqrt(34.0), 1],
        ],
    )
    assert m._22 == pytest.approx(0.857492926, abs=1e-7)
    assert m._43 == pytest.approx(5.830951895, abs=1e-6)
    assert_vec(D3DXVec3TransformCoord((0, 0, 0), m), (0, 0, math.sqrt(34.0)))
    assert_vec(D3DXVec3TransformCoord((0, 3, -5), m), (0, 0, 0))


def test_look_at_rh_by_hand() -> None:
    m = D3DXMatrixLookAtRH((0, 3, -5), (0, 0, 0), (0, 1, 0))
    assert_matrix(
        m,
        [
            [-1, 0, 0, 0],
            [0, 5 * S34, 3 * S34, 0],
            [0, 3 * S34, -5 * S34, 0],
            [0, 0, -math.sqrt(34.0), 1],
        ],
    )


def test_perspective_fov_lh_entries() -> None:
    m = D3DXMatrixPerspectiveFovLH(math.pi / 4, 1.0, 1.0, 100.0)
    cot = 1.0 + math.sqrt(2.0)  # cot(pi/8)
    assert_matrix(m, [[cot, 0, 0, 0], [0, cot, 0, 0], [0, 0, 100 / 99, 1], [0, 0, -100 / 99, 0]])
    assert m._11 == f32(cot) and m._33 == f32(100 / 99) and m._43 == f32(-100 / 99)
    assert m._34 == 1.0 and m._44 == 0.0
    wide = D3DXMatrixPerspectiveFovLH(math.pi / 4, 2.0, 1.0, 100.0)
    assert wide._11 == pytest.approx(cot / 2, abs=1e-6) and wide._22 == pytest.approx(cot, abs=1e-6)


def test_perspective_fov_rh_entries() -> None:
    cot = 1.0 + math.sqrt(2.0)
    m = D3DXMatrixPerspectiveFovRH(math.pi / 4, 1.0, 1.0, 100.0)
    assert_matrix(m, [[cot, 0, 0, 0], [0, cot, 0, 0], [0, 0, -100 / 99, -1], [0, 0, -100 / 99, 0]])


def test_perspective_w_h() -> None:
    assert_matrix(
        D3DXMatrixPerspectiveLH(2, 1, 1, 10),
        [[1, 0, 0, 0], [0, 2, 0, 0], [0, 0, 10 / 9, 1], [0, 0, -10 / 9, 0]],
    )
    assert_matrix(
        D3DXMatrixPerspectiveRH(2, 1, 1, 10),
        [[1, 0, 0, 0], [0, 2, 0, 0], [0, 0, -10 / 9, -1], [0, 0, -10 / 9, 0]],
    )


def test_perspective_off_center() -> None:
    assert_matrix(
        D3DXMatrixPerspectiveOffCenterLH(0, 2, 0, 1, 1, 11),
        [[1, 0, 0, 0], [0, 2, 0, 0], [-1, -1, 1.1, 1], [0, 0, -1.1, 0]],
    )
    assert_matrix(
        D3DXMatrixPerspectiveOffCenterRH(0, 2, 0, 1, 1, 11),
        [[1, 0, 0, 0], [0, 2, 0, 0], [1, 1, -1.1, -1], [0, 0, -1.1, 0]],
    )
    assert_matrix(
        D3DXMatrixPerspectiveOffCenterLH(-1, 1, -1, 1, 1, 100), rows(D3DXMatrixPerspectiveLH(2, 2, 1, 100))
    )


def test_ortho() -> None:
    assert_matrix(
        D3DXMatrixOrthoLH(800, 600, 1, 11),
        [[0.0025, 0, 0, 0], [0, 1 / 300, 0, 0], [0, 0, 0.1, 0], [0, 0, -0.1, 1]],
    )
    assert_matrix(
        D3DXMatrixOrthoRH(800, 600, 1, 11),
        [[0.0025, 0, 0, 0], [0, 1 / 300, 0, 0], [0, 0, -0.1, 0], [0, 0, -0.1, 1]],
    )
    assert_matrix(
        D3DXMatrixOrthoOffCenterLH(0, 800, 600, 0, 0, 1),
        [[0.0025, 0, 0, 0], [0, -1 / 300, 0, 0], [0, 0, 1, 0], [-1, 1, 0, 1]],
    )
    assert_matrix(
        D3DXMatrixOrthoOffCenterRH(0, 800, 600, 0, 0, 1),
        [[0.0025, 0, 0, 0], [0, -1 / 300, 0, 0], [0, 0, -1, 0], [-1, 1, 0, 1]],
    )
    # pixel (800, 0) maps to the top-right corner of clip space
    assert_vec(
        D3DXVec3TransformCoord((800, 0, 0), D3DXMatrixOrthoOffCenterLH(0, 800, 600, 0, 0, 1)), (1, 1, 0)
    )


def test_degenerate_projection_gives_ieee_values() -> None:
    m = D3DXMatrixPerspectiveFovLH(1.0, 1.0, 5.0, 5.0)
    assert math.isinf(m._33) and math.isinf(m._43)


# ---------------------------------------------------------------- matrix algebra


def test_identity_and_is_identity() -> None:
    i = D3DXMatrixIdentity()
    assert isinstance(i, D3DXMATRIX)
    assert rows(i) == np.eye(4).tolist()
    assert D3DXMatrixIsIdentity(i)
    i._42 = 1e-7
    assert not D3DXMatrixIsIdentity(i)
    assert not D3DXMatrixIsIdentity(D3DXMATRIX())


def test_translation_scaling_transpose() -> None:
    assert_matrix(D3DXMatrixTranslation(1, 2, 3), [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [1, 2, 3, 1]])
    assert_matrix(D3DXMatrixScaling(2, 3, 4), [[2, 0, 0, 0], [0, 3, 0, 0], [0, 0, 4, 0], [0, 0, 0, 1]])
    t = D3DXMatrixTranspose(D3DXMATRIX(*range(16)))
    assert rows(t) == [[0, 4, 8, 12], [1, 5, 9, 13], [2, 6, 10, 14], [3, 7, 11, 15]]


def test_multiply_order() -> None:
    s = D3DXMatrixScaling(2, 2, 2)
    t = D3DXMatrixTranslation(1, 2, 3)
    assert_matrix(D3DXMatrixMultiply(s, t), [[2, 0, 0, 0], [0, 2, 0, 0], [0, 0, 2, 0], [1, 2, 3, 1]])
    assert_matrix(D3DXMatrixMultiply(t, s), [[2, 0, 0, 0], [0, 2, 0, 0], [0, 0, 2, 0], [2, 4, 6, 1]])
    assert s * t == D3DXMatrixMultiply(s, t)
    # a * b applies a first: translate (0,0,0) to (1,0,0), then rotate it onto +y
    tr = D3DXMatrixTranslation(1, 0, 0) * D3DXMatrixRotationZ(math.pi / 2)
    assert_vec(D3DXVec3TransformCoord((0, 0, 0), tr), (0, 1, 0))
    rt = D3DXMatrixRotationZ(math.pi / 2) * D3DXMatrixTranslation(1, 0, 0)
    assert_vec(D3DXVec3TransformCoord((0, 0, 0), rt), (1, 0, 0))
    a = D3DXMATRIX(*range(16))
    b = D3DXMATRIX(*range(16, 32))
    assert rows(a * b) == (np.arange(16).reshape(4, 4) @ np.arange(16, 32).reshape(4, 4)).tolist()


def test_multiply_c_form_and_aliasing() -> None:
    out = D3DXMATRIX()
    s = D3DXMatrixScaling(2, 2, 2)
    t = D3DXMatrixTranslation(1, 2, 3)
    assert D3DXMatrixMultiply(out, s, t) is out
    assert out._41 == 1.0 and out._11 == 2.0
    assert D3DXMatrixMultiply(s, s, t) is s
    assert rows(s) == rows(out)


def test_determinant() -> None:
    assert D3DXMatrixDeterminant(D3DXMatrixScaling(2, 3, 4)) == 24.0
    assert D3DXMatrixDeterminant(D3DXMATRIX(*range(16))) == 0.0
    m = D3DXMATRIX(2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4, 0, 1, 2, 3, 1)
    assert D3DXMatrixDeterminant(m) == 24.0
    swap = D3DXMATRIX(0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1)
    assert D3DXMatrixDeterminant(swap) == -1.0


def test_inverse_of_singular_matrix_returns_none() -> None:
    det = [123.0]
    out = D3DXMatrixIdentity()
    assert D3DXMatrixInverse(out, det, D3DXMATRIX(*range(16))) is None
    assert det == [123.0]
    assert D3DXMatrixIsIdentity(out)
    assert D3DXMatrixInverse(D3DXMATRIX()) is None
    assert D3DXMatrixInverse(D3DXMatrixScaling(1, 0, 1)) is None


def test_inverse_values() -> None:
    assert_matrix(D3DXMatrixInverse(D3DXMatrixTranslation(1, 2, 3)), rows(D3DXMatrixTranslation(-1, -2, -3)))
    det: list[float] = [0.0]
    inv = D3DXMatrixInverse(None, det, D3DXMatrixScaling(2, 4, 8))
    assert det == [64.0]
    assert rows(inv) == rows(D3DXMatrixScaling(0.5, 0.25, 0.125))
    out = D3DXMATRIX()
    m = D3DXMatrixRotationYawPitchRoll(0.3, -0.7, 1.1) * D3DXMatrixTranslation(4, -5, 6)
    assert D3DXMatrixInverse(out, None, m) is out
    assert_matrix(m * out, np.eye(4).tolist())
    general = D3DXMATRIX(2, 1, 0, 0, 1, 3, 1, 0, 0, 1, 4, 1, 1, 0, 0, 5)
    np.testing.assert_allclose(
        to_matrix_array(D3DXMatrixInverse(general)), np.linalg.inv(to_matrix_array(general)), atol=1e-6
    )
    empty: list[float] = []
    D3DXMatrixInverse(D3DXMATRIX(), empty, general)
    assert empty == [pytest.approx(np.linalg.det(to_matrix_array(general)))]


def test_c_form_fills_and_returns_same_object() -> None:
    out = D3DXMATRIX()
    assert D3DXMatrixRotationX(out, 0.5) is out
    assert out._22 == f32(math.cos(0.5))
    plain = D3DMATRIX()
    assert D3DXMatrixTranslation(plain, 1, 2, 3) is plain
    assert (plain._41, plain._42, plain._43) == (1.0, 2.0, 3.0)
    assert D3DXMatrixIdentity(out) is out and D3DXMatrixIsIdentity(out)
    assert D3DXMatrixLookAtLH(out, (0, 0, -1), (0, 0, 0), (0, 1, 0)) is out
    assert D3DXMatrixPerspectiveFovLH(out, 1, 1, 1, 10) is out and out._34 == 1.0


def test_python_form_returns_new_objects() -> None:
    a = D3DXMatrixRotationX(0.5)
    b = D3DXMatrixRotationX(0.5)
    assert isinstance(a, D3DXMATRIX) and a is not b and a == b
    a._11 = 7.0
    assert b._11 == 1.0


def test_wrong_argument_counts_and_types() -> None:
    with pytest.raises(TypeError):
        D3DXMatrixRotationX()
    with pytest.raises(TypeError):
        D3DXMatrixRotationX(D3DXMATRIX(), 1, 2)
    with pytest.raises(TypeError):
        D3DXMatrixInverse(D3DXMATRIX(), D3DXMatrixIdentity())
    with pytest.raises(TypeError):
        D3DXMatrixRotationX(D3DXVECTOR3(), 0.5)
    with pytest.raises(TypeError):
        D3DXMatrixLookAtLH((0, 0), (0, 0, 1), (0, 1, 0))


# ---------------------------------------------------------------- D3DXMATRIX type


def test_d3dxmatrix_constructors() -> None:
    z = D3DXMATRIX()
    assert rows(z) == np.zeros((4, 4)).tolist()
    m = D3DXMATRIX(*range(16))
    assert isinstance(m, D3DMATRIX)
    assert m._12 == 1.0 and m.m[3][3] == 15.0
    from_struct = D3DXMATRIX(D3DMATRIX(*range(16)))
    assert from_struct == m and from_struct == D3DMATRIX(*range(16))
    assert D3DXMATRIX(np.arange(16).reshape(4, 4)) == m
    assert D3DXMATRIX(_44=1.0)._44 == 1.0
    with pytest.raises(TypeError):
        D3DXMATRIX(1, 2, 3)


def test_d3dxmatrix_operators() -> None:
    a = D3DXMATRIX(*range(16))
    i = D3DXMatrixIdentity()
    assert a * i == a and i * a == a
    assert D3DMATRIX(*range(16)) * i == a
    assert rows(a * 2) == (np.arange(16).reshape(4, 4) * 2).tolist()
    assert 2 * a == a * 2
    assert a / 2 == a * 0.5
    assert rows(a + i) == (np.arange(16).reshape(4, 4) + np.eye(4)).tolist()
    assert rows(a - a) == np.zeros((4, 4)).tolist()
    assert rows(-i) == (-np.eye(4)).tolist()
    assert a[1, 2] == 6.0 and a(3, 0) == 12.0
    a[0, 0] = 42
    assert a._11 == 42.0
    alias = a
    a *= D3DXMatrixScaling(2, 2, 2)
    assert alias is a and a._11 == 84.0
    with pytest.raises(IndexError):
        a[4, 0]
    with pytest.raises(TypeError):
        a * "x"  # type: ignore[operator]


def test_d3dxmatrix_deepcopy() -> None:
    a = D3DXMatrixRotationY(0.25)
    b = copy.deepcopy(a)
    assert isinstance(b, D3DXMATRIX) and b == a
    b._11 = 0.0
    assert a._11 == f32(math.cos(0.25))
