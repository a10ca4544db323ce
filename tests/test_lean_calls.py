"""The per-draw D3DX and argument paths (issue 14's lean layer) give the bits the plain computation gives.

Each reference below is the slow, obvious computation: float64 numpy as D3DX's formulas read, then every
stored value rounded to float32 by ``array("f")`` (C's cast). Results are compared bit for bit, NaNs'
payloads and the sign of zero included (tolerance: none), over a seeded set of inputs with NaN, +-inf,
values beyond FLT_MAX, subnormals and -0.0 among them.
"""

from __future__ import annotations

import copy
import math
import pickle
import random
import struct
from array import array
from typing import Any

import numpy as np
import pytest
from helpers import make_device

from d3d9emu import D3DTS_VIEW, D3DTS_WORLD, D3DXMATRIX, D3DXVECTOR3, D3DXMatrixLookAtLH, D3DXMatrixLookAtRH
from d3d9emu.arguments import material_copy, matrix
from d3d9emu.d3dx.math import (
    D3DXMatrixMultiply,
    D3DXMatrixPerspectiveFovLH,
    D3DXMatrixPerspectiveFovRH,
    D3DXMatrixRotationX,
    D3DXMatrixRotationY,
    D3DXMatrixRotationZ,
    D3DXMatrixTranslation,
    D3DXVec3Cross,
)
from d3d9emu.structs import D3DCOLORVALUE, D3DMATERIAL9, D3DMATRIX, MATRIX_FIELDS, to_matrix_array
from d3d9emu.win32 import ZeroMemory, sizeof

NAN_PAYLOAD = struct.unpack("<d", struct.pack("<Q", 0xFFF8_0000_1234_5678))[0]
SPECIAL = [0.0, -0.0, 1.0, -1.0, 0.5, math.inf, -math.inf, math.nan, NAN_PAYLOAD, 1e39, -1e39, 3.4028235e38,
           3.4028236e38, 1e-46, -1e-46, 1.4e-45, 1e300, 5e-324, 0.1]  # fmt: skip


def values(seed: int, count: int) -> list[float]:
    rng = random.Random(seed)
    return [rng.choice(SPECIAL) if rng.random() < 0.3 else rng.uniform(-5.0, 5.0) for _ in range(count)]


def bits(values: Any) -> list[str]:
    return [struct.pack("<d", v).hex() for v in values]


def f32(values: Any) -> list[float]:
    return array("f", np.asarray(values, dtype=np.float64).ravel().tolist()).tolist()


def fields(m: Any) -> list[float]:
    return [getattr(m, name) for name in MATRIX_FIELDS]


def assert_matrix(m: Any, expected: Any) -> None:
    assert type(m) is D3DXMATRIX
    assert bits(fields(m)) == bits(f32(expected))


def reference_matrix(m: Any) -> np.ndarray:
    """arguments.matrix as it reads: the fields rounded to float32, as float64."""
    return np.array(f32(fields(m)), dtype=np.float64).reshape(4, 4)


SEEDS = range(60)


# --- the builders -----------------------------------------------------------------------------------
@pytest.mark.parametrize("seed", SEEDS)
def test_translation_and_rotations_round_as_the_float64_formula_does(seed: int) -> None:
    x, y, z, angle = values(seed, 4)
    expected = np.eye(4)
    expected[3, :3] = x, y, z
    assert_matrix(D3DXMatrixTranslation(x, y, z), expected)
    out = D3DXMATRIX()
    assert D3DXMatrixTranslation(out, x, y, z) is out
    assert_matrix(out, expected)
    if math.isinf(angle):
        with pytest.raises(ValueError, match="math domain error"):  # math.cos(inf), as before
            D3DXMatrixRotationX(angle)
        return
    c, s = math.cos(angle), math.sin(angle)
    for builder, (i, j) in (
        (D3DXMatrixRotationX, (1, 2)),
        (D3DXMatrixRotationY, (2, 0)),
        (D3DXMatrixRotationZ, (0, 1)),
    ):
        expected = np.eye(4)
        expected[i, i], expected[i, j], expected[j, i], expected[j, j] = c, s, -s, c
        assert_matrix(builder(angle), expected)


@pytest.mark.filterwarnings("ignore:overflow encountered in matmul:RuntimeWarning")  # numpy's, as before
@pytest.mark.parametrize("seed", SEEDS)
def test_multiply_look_at_and_perspective_round_as_the_numpy_formula_does(seed: int) -> None:
    v = values(seed, 36)
    a, b = D3DXMATRIX(*v[:16]), D3DXMATRIX(*v[16:32])
    with np.errstate(all="ignore"):
        product = to_matrix_array(a) @ to_matrix_array(b)
    assert_matrix(D3DXMatrixMultiply(a, b), product)
    assert_matrix(a * b, product)
    eye, at, up = (np.array(v[k : k + 3]) for k in (0, 3, 6))
    for look_at, right_handed in ((D3DXMatrixLookAtLH, False), (D3DXMatrixLookAtRH, True)):
        with np.errstate(all="ignore"):
            z = eye - at if right_handed else at - eye
            z = z / math.sqrt(z @ z) if math.sqrt(z @ z) != 0.0 else np.zeros(3)
            x = np.cross(up, z)
            x = x / math.sqrt(x @ x) if math.sqrt(x @ x) != 0.0 else np.zeros(3)
            y = np.cross(z, x)
            expected = np.eye(4)
            expected[:3, 0], expected[:3, 1], expected[:3, 2] = x, y, z
            expected[3, :3] = -(x @ eye), -(y @ eye), -(z @ eye)
        assert_matrix(look_at(D3DXVECTOR3(*eye), D3DXVECTOR3(*at), D3DXVECTOR3(*up)), expected)
    fovy, aspect, zn, zf = (np.float64(value) for value in v[32:36])
    with np.errstate(all="ignore"):
        ys = 1.0 / np.tan(fovy / 2.0)
        lh = [ys / aspect, 0, 0, 0, 0, ys, 0, 0, 0, 0, zf / (zf - zn), 1, 0, 0, -zn * zf / (zf - zn), 0]
        rh = [ys / aspect, 0, 0, 0, 0, ys, 0, 0, 0, 0, zf / (zn - zf), -1, 0, 0, zn * zf / (zn - zf), 0]
    assert_matrix(D3DXMatrixPerspectiveFovLH(fovy, aspect, zn, zf), lh)
    assert_matrix(D3DXMatrixPerspectiveFovRH(fovy, aspect, zn, zf), rh)


@pytest.mark.parametrize("seed", SEEDS)
def test_vector_construction_and_arithmetic_round_as_numpy_does(seed: int) -> None:
    v = values(seed, 7)
    a, b, s = np.array(v[:3]), np.array(v[3:6]), v[6]
    va, vb = D3DXVECTOR3(*v[:3]), D3DXVECTOR3(*v[3:6])
    assert bits([va.x, va.y, va.z]) == bits(v[:3])  # stored as given
    with np.errstate(all="ignore"):
        cases = [(va + vb, a + b), (va - vb, a - b), (va * s, a * s), (s * va, a * s), (-va, -a),
                 (va / s, a / np.float64(s)), (D3DXVec3Cross(va, vb), np.cross(a, b))]  # fmt: skip
    for got, expected in cases:
        assert type(got) is D3DXVECTOR3
        assert bits([got.x, got.y, got.z]) == bits(f32(expected))


def test_nan_payloads_where_two_nans_meet_are_numpys() -> None:
    """Which NaN survives where two meet differs between numpy's loops and Python's float operations:
    these results are numpy's, whose payload they keep."""
    quiet = struct.unpack("<d", struct.pack("<Q", 0xFFFC_386B_CD61_3E31))[0]
    signalling = struct.unpack("<d", struct.pack("<Q", 0xFFF0_A5D2_6BAA_9455))[0]
    other = struct.unpack("<d", struct.pack("<Q", 0x7FFD_5F4B_E4B0_6CE7))[0]
    with np.errstate(all="ignore"):
        for a, b in ((quiet, signalling), (quiet, other), (other, quiet)):
            got = D3DXVECTOR3(a, 1.0, 2.0) + D3DXVECTOR3(b, 3.0, 4.0)
            assert bits([got.x]) == bits(f32(np.array([a]) + np.array([b])))
            got = D3DXMatrixPerspectiveFovRH(0.8, 1.3, a, b)
            expected = np.float64(a) * np.float64(b) / (np.float64(a) - np.float64(b))
            assert bits([got._43]) == bits(f32([expected]))


def test_failed_calls_raise_as_before_and_leave_the_output_alone() -> None:
    out = D3DXMatrixTranslation(1.0, 2.0, 3.0)
    before = fields(out)
    with pytest.raises(ValueError, match="could not convert string to float"):
        D3DXMatrixTranslation(out, "a", 0.0, 0.0)
    with pytest.raises(TypeError, match="must be a string or a real number, not 'NoneType'"):
        D3DXMatrixRotationY(out, None)
    with pytest.raises(OverflowError, match="int too large to convert to float"):
        D3DXMatrixTranslation(out, 10**400, 0.0, 0.0)
    with pytest.raises(TypeError, match=r"takes 3 arguments, or 4 with the output object first; got 2"):
        D3DXMatrixTranslation(1.0, 2.0)
    with pytest.raises(TypeError, match="output must be a D3DMATRIX or D3DXMATRIX, got int"):
        D3DXMatrixTranslation(5, 1.0, 2.0, 3.0)
    with pytest.raises(TypeError, match="D3DXVECTOR3.x expects a number, got str"):
        D3DXVECTOR3("1", 2.0, 3.0)
    assert bits(fields(out)) == bits(before)
    assert bits(matrix("pMatrix", out).ravel()) == bits(before)
    plain = D3DMATRIX()
    assert D3DXMatrixTranslation(plain, 1.0, 2.0, 3e39) is plain  # a D3DMATRIX output is filled too
    assert (plain._41, plain._43, plain._44) == (1.0, math.inf, 1.0)


# --- arguments.matrix -------------------------------------------------------------------------------
@pytest.mark.parametrize("seed", SEEDS)
def test_matrix_reads_every_kind_of_matrix_as_float32_values(seed: int) -> None:
    v = values(seed, 16)
    plain = D3DMATRIX()
    for name, value in zip(MATRIX_FIELDS, v, strict=True):
        setattr(plain, name, value)
    expected = bits(f32(v))
    for argument in (D3DXMATRIX(*v), plain, np.array(v).reshape(4, 4), v, D3DXMATRIX(np.array(v))):
        result = matrix("pMatrix", argument)
        assert result.dtype == np.float64 and result.shape == (4, 4)
        assert bits(result.ravel()) == expected
        assert not result.flags.writeable


def test_a_d3dxmatrix_gives_its_array_again_until_a_field_changes() -> None:
    """The array matrix() gives for an unchanged D3DXMATRIX is the same read-only object; each way of
    changing a field makes the next call give a new one, and the earlier array keeps its values."""
    changes = [
        lambda m: setattr(m, "_42", -0.0),
        lambda m: m.__setitem__((3, 2), 7.5),
        lambda m: m.m[0].__setitem__(1, 1e39),
        lambda m: setattr(m, "m", np.arange(16.0).reshape(4, 4)),
        lambda m: D3DXMatrixRotationZ(m, 0.25),
        lambda m: m.__imul__(D3DXMatrixTranslation(1.0, 0.0, 0.0)),
        lambda m: m.__iadd__(m),
        lambda m: ZeroMemory(m, sizeof(m)),
    ]
    for change in changes:
        m = D3DXMatrixRotationY(-0.0)
        first = matrix("pMatrix", m)
        kept = first.tobytes()
        assert matrix("pMatrix", m) is first
        change(m)
        again = matrix("pMatrix", m)
        assert again is not first and first.tobytes() == kept
        assert bits(again.ravel()) == bits(reference_matrix(m).ravel())
        assert bits(to_matrix_array(m).ravel()) == bits(fields(m))
        with pytest.raises(ValueError):
            again[0, 0] = 2.0


def test_copies_of_a_d3dxmatrix_read_their_own_fields() -> None:
    m = D3DXMatrixTranslation(1.0, 2.0, 3.0)
    matrix("pMatrix", m)
    for duplicate in (copy.copy(m), copy.deepcopy(m), pickle.loads(pickle.dumps(m))):
        assert bits(matrix("pMatrix", duplicate).ravel()) == bits(fields(m))
        duplicate._41 = 9.0
        assert matrix("pMatrix", duplicate)[3, 0] == 9.0 and matrix("pMatrix", m)[3, 0] == 1.0
        assert not matrix("pMatrix", duplicate).flags.writeable


def test_set_transform_keeps_what_was_set_when_the_matrix_changes_after() -> None:
    device = make_device(16, 16, backend="reference")
    world = D3DXMatrixTranslation(1.0, 2.0, 3.0)
    view = D3DXMATRIX(*[0.1 * k for k in range(16)])
    device.SetTransform(D3DTS_WORLD, world)
    device.SetTransform(D3DTS_VIEW, view)
    world._41 = 5.0
    world[3, 1] = -0.0
    D3DXMatrixRotationX(view, 1.0)
    got_world, got_view = device.GetTransform(D3DTS_WORLD), device.GetTransform(D3DTS_VIEW)
    assert bits(fields(got_world)) == bits([1.0, 0, 0, 0, 0, 1.0, 0, 0, 0, 0, 1.0, 0, 1.0, 2.0, 3.0, 1.0])
    assert bits(fields(got_view)) == bits(f32([0.1 * k for k in range(16)]))
    device.SetTransform(D3DTS_WORLD, world)
    assert (device.GetTransform(D3DTS_WORLD)._41, str(device.GetTransform(D3DTS_WORLD)._42)) == (5.0, "-0.0")


# --- SetMaterial's copy -----------------------------------------------------------------------------
@pytest.mark.parametrize("seed", SEEDS)
def test_material_copy_rounds_the_17_floats_into_plain_structs(seed: int) -> None:
    v = values(seed, 17)
    material = D3DMATERIAL9()
    for index, colour in enumerate(("Diffuse", "Ambient", "Specular", "Emissive")):
        setattr(material, colour, D3DCOLORVALUE(*v[4 * index : 4 * index + 4]))
    material.Power = v[16]
    copied = material_copy(material)
    assert type(copied) is D3DMATERIAL9 and list(vars(copied)) == list(vars(material))
    colours = [copied.Diffuse, copied.Ambient, copied.Specular, copied.Emissive]
    assert all(type(c) is D3DCOLORVALUE and list(vars(c)) == ["r", "g", "b", "a"] for c in colours)
    got = [getattr(c, channel) for c in colours for channel in "rgba"] + [copied.Power]
    assert bits(got) == bits(f32(v))
    assert copied.Diffuse is not material.Diffuse
