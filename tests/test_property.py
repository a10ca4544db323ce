"""Property-based tests: random sequences of state changes and draws, with random and extreme values.

Every sequence is played on a GL device and a reference device alike (hypothesis, derandomised, so a
failure replays). The properties:

- no call fails other than with D3DError, and both backends accept or reject the same calls;
- a rejected call leaves the device state, the bindings and the image as they were;
- no NaN or Inf reaches the output: none in the uniforms, the reference's vertex outputs or the GL vertex
  stage's outputs (transform feedback), and none in the lit colours before saturation, for every draw
  whose inputs are finite (d3d9emu.lab.stability.nonfinite_problems);
- GL and the reference agree where the draw is well-conditioned. A vertex is well-conditioned when the
  reference's colours and fog factor move by less than 0.5/255 under random relative perturbations of
  1e-5 (about 170 float32 ulps) of every vertex position and normal and every prepared constant (matrices,
  material, lights, fog). There float32 rounding cannot move GL's colours by 1/255, so GL's vertex
  outputs must be within 1/255 of the reference's; vertices next to a discontinuity (a Range, a cone edge,
  the specular gate, a saturation knee is fine) or amplified by a huge exponent are left out by the
  definition itself.
"""

from __future__ import annotations

import dataclasses
import functools
import math
import warnings
from collections.abc import Callable
from typing import Any

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from d3d9emu import D3DLIGHT9, D3DMATERIAL9, D3DVIEWPORT9, F2DW, D3DError
from d3d9emu.emu import DrawRecorder
from d3d9emu.ffp.drawcall import DrawCall
from d3d9emu.fvf import decode_fvf
from d3d9emu.lab import stability as stab
from d3d9emu.structs import D3DCOLORVALUE, D3DVECTOR

SIZE = 24
PROPERTY = settings(
    derandomize=True,
    deadline=None,
    max_examples=80,
    database=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
)
# XYZ|NORMAL (|DIFFUSE|SPECULAR), more often than XYZ|DIFFUSE|SPECULAR, XYZ and XYZRHW|DIFFUSE(|SPECULAR)
FVFS = [0x012, 0x012, 0x052, 0x0D2, 0x0D2, 0x0C2, 0x002, 0x044, 0x0C4]
RS_FLOAT_STATES = [36, 37, 38]  # FOGSTART, FOGEND, FOGDENSITY
RS_CHOICES: dict[int, list[int]] = {
    7: [0, 1, 2],  # ZENABLE
    8: [1, 2, 3, 0, 9],  # FILLMODE, with values out of range
    9: [1, 2, 3, 0],  # SHADEMODE
    14: [0, 1],  # ZWRITEENABLE
    22: [1, 2, 3, 7],  # CULLMODE
    23: [1, 2, 4, 8, 0, 9],  # ZFUNC
    27: [0, 1],  # ALPHABLENDENABLE
    19: [2, 5, 99],  # SRCBLEND
    20: [1, 6, 99],  # DESTBLEND
    28: [0, 1],  # FOGENABLE
    29: [0, 1],  # SPECULARENABLE
    34: [0xFF80A0FF, 0],  # FOGCOLOR
    35: [0, 1, 2, 3, 4],  # FOGTABLEMODE
    48: [0, 1],  # RANGEFOGENABLE
    137: [0, 1],  # LIGHTING
    139: [0, 0xFF404040, 0xFFFFFFFF],  # AMBIENT
    140: [0, 1, 2, 3],  # FOGVERTEXMODE
    141: [0, 1],  # COLORVERTEX
    142: [0, 1],  # LOCALVIEWER
    143: [0, 1],  # NORMALIZENORMALS
    145: [0, 1, 2, 5],  # DIFFUSEMATERIALSOURCE
    146: [0, 1, 2],  # SPECULARMATERIALSOURCE
    147: [0, 1, 2],  # AMBIENTMATERIALSOURCE
    148: [0, 1, 2],  # EMISSIVEMATERIALSOURCE
}

EXTREME = [
    0.0,
    -0.0,
    1e-38,
    1e-30,
    1e-20,
    1e-7,
    1e-6,
    0.5,
    1.0,
    1e6,
    1e20,
    1e30,
    3.4e38,
    -1e30,
    -1.0,
    math.nan,
    math.inf,
    -math.inf,
]


def extreme_floats(mode: str) -> st.SearchStrategy[float]:
    """Extreme float32 values; with ``mode`` "nonfinite" NaN and Inf too."""
    if mode == "nonfinite":
        return st.one_of(st.sampled_from(EXTREME), st.floats(width=32))
    finite = [v for v in EXTREME if math.isfinite(v)]
    return st.one_of(st.sampled_from(finite), st.floats(width=32, allow_nan=False, allow_infinity=False))


def tame_floats(low: float = -1.0, high: float = 1.0) -> st.SearchStrategy[float]:
    return st.floats(float(np.float32(low)), float(np.float32(high)), width=32)


def colours(values: st.SearchStrategy[float]) -> st.SearchStrategy[D3DCOLORVALUE]:
    return st.builds(D3DCOLORVALUE, values, values, values, values)


def vectors(values: st.SearchStrategy[float]) -> st.SearchStrategy[D3DVECTOR]:
    return st.builds(D3DVECTOR, values, values, values)


def materials(values: st.SearchStrategy[float], power: st.SearchStrategy[float]) -> st.SearchStrategy[Any]:
    return st.builds(
        D3DMATERIAL9,
        Diffuse=colours(values),
        Ambient=colours(values),
        Specular=colours(values),
        Emissive=colours(values),
        Power=power,
    )


def lights(extreme: str) -> st.SearchStrategy[Any]:
    if extreme:
        f = extreme_floats(extreme)
        return st.builds(
            D3DLIGHT9,
            Type=st.sampled_from([1, 2, 3, 0, 4, 7]),
            Diffuse=colours(f),
            Specular=colours(f),
            Ambient=colours(f),
            Position=vectors(f),
            Direction=vectors(f),
            Range=f,
            Falloff=f,
            Attenuation0=f,
            Attenuation1=f,
            Attenuation2=f,
            Theta=f,
            Phi=f,
        )
    # Lights in front of the geometry (which faces -z), bright enough to matter in 8 bits.
    c, p = tame_floats(0.1, 1.0), tame_floats(-1.5, 1.5)
    return st.builds(
        D3DLIGHT9,
        Type=st.sampled_from([1, 2, 3]),
        Diffuse=colours(c),
        Specular=colours(c),
        Ambient=colours(tame_floats(0.0, 0.3)),
        Position=st.builds(D3DVECTOR, p, p, tame_floats(-1.5, -0.2)),
        Direction=st.builds(D3DVECTOR, p, p, tame_floats(0.3, 1.0)),
        Range=tame_floats(2.0, 10.0),
        Falloff=tame_floats(0.2, 4.0),
        Attenuation0=tame_floats(0.3, 1.0),
        Attenuation1=tame_floats(0.0, 1.0),
        Attenuation2=tame_floats(0.0, 1.0),
        Theta=tame_floats(0.0, 1.5),
        Phi=tame_floats(0.5, 3.0),
    )


def matrices(extreme: str) -> st.SearchStrategy[np.ndarray]:
    f = extreme_floats(extreme) if extreme else tame_floats(-2.0, 2.0)
    scale = extreme_floats(extreme) if extreme else tame_floats(0.3, 2.0)

    def rotation(a: float, b: float) -> np.ndarray:
        ca, sa, cb, sb = math.cos(a), math.sin(a), math.cos(b), math.sin(b)
        rx = np.array([[1, 0, 0, 0], [0, ca, sa, 0], [0, -sa, ca, 0], [0, 0, 0, 1.0]])
        ry = np.array([[cb, 0, -sb, 0], [0, 1, 0, 0], [sb, 0, cb, 0], [0, 0, 0, 1.0]])
        return rx @ ry

    def trs(a: float, b: float, s: float, tx: float, ty: float, tz: float) -> np.ndarray:
        with np.errstate(invalid="ignore", over="ignore"):  # an Inf scale times the rotation's zeros
            m = rotation(a, b) @ np.diag([s, s, s, 1.0])
        m[3, :3] = (tx * 0.2, ty * 0.2, tz * 0.2) if not extreme else (tx, ty, tz)
        return m

    angle = st.floats(-math.pi, math.pi)
    built = st.builds(trs, angle, angle, scale, f, f, f)
    if not extreme:
        return built
    arbitrary = st.lists(extreme_floats(extreme), min_size=16, max_size=16).map(
        lambda v: np.array(v).reshape(4, 4)
    )
    return st.one_of(built, arbitrary, st.just(np.zeros((4, 4))), st.just(np.diag([1.0, 1.0, 0.0, 1.0])))


def vertex_data(fvf: int, count: int, extreme: str, draw: st.DrawFn) -> np.ndarray:
    """``count`` vertices of ``fvf`` as uint32 words."""
    layout = decode_fvf(fvf)
    words = np.zeros((count, layout.size // 4), dtype=np.uint32)
    f = extreme_floats(extreme) if extreme else tame_floats()
    for i in range(count):
        row = words[i].view(np.float32)
        if layout.position_floats == 4:
            xy = [draw(extreme_floats(extreme) if extreme else tame_floats(0.0, SIZE)) for _ in range(2)]
            row[:4] = [
                *xy,
                draw(f if extreme else tame_floats(0.0, 1.0)),
                draw(f if extreme else tame_floats(0.5, 2)),
            ]
        else:
            row[:3] = [draw(f), draw(f), draw(f if extreme else tame_floats(0.1, 0.9))]
        if layout.has_normal:
            n = [draw(f) for _ in range(3)]
            if not extreme:
                n[2] = -1.0
            row[layout.normal // 4 : layout.normal // 4 + 3] = n
        for offset in (layout.diffuse, layout.specular):
            if offset >= 0:
                words[i, offset // 4] = draw(st.integers(0, 0xFFFFFFFF))
    return words


@st.composite
def operations(draw: st.DrawFn, extreme: str) -> list[tuple[str, tuple[Any, ...]]]:
    """A sequence of (method, arguments) calls on a device inside a scene, ending with a draw."""
    fvf = draw(st.sampled_from(FVFS))
    ops: list[tuple[str, tuple[Any, ...]]] = [("SetFVF", (fvf,))]
    # A random starting state: up to four enabled lights, a material, some render states, a world matrix.
    for index in range(draw(st.integers(0, 4))):
        ops += [("SetLight", (index, draw(lights(extreme)))), ("LightEnable", (index, True))]
    values = extreme_floats(extreme) if extreme else tame_floats(0.1, 1.0)
    ops.append(
        (
            "SetMaterial",
            (draw(materials(values, extreme_floats(extreme) if extreme else tame_floats(1.0, 40.0))),),
        )
    )
    for state in draw(st.lists(st.sampled_from(sorted(RS_CHOICES)), max_size=8, unique=True)):
        ops.append(("SetRenderState", (state, draw(st.sampled_from(RS_CHOICES[state])))))
    ops.append(("SetTransform", (256, draw(matrices(extreme)))))
    n = draw(st.integers(1, 6))
    for _ in range(n):
        kind = draw(
            st.sampled_from(
                ["rs", "rs_float", "xform", "material", "light", "enable", "fvf", "draw", "viewport", "bad"]
            )
        )
        if kind == "rs":
            state = draw(st.sampled_from(sorted(RS_CHOICES)))
            ops.append(("SetRenderState", (state, draw(st.sampled_from(RS_CHOICES[state])))))
        elif kind == "rs_float":
            value = draw(extreme_floats(extreme) if extreme else tame_floats(0.0, 10.0))
            ops.append(("SetRenderState", (draw(st.sampled_from(RS_FLOAT_STATES)), F2DW(value))))
        elif kind == "xform":
            ops.append(("SetTransform", (draw(st.sampled_from([256, 2, 3])), draw(matrices(extreme)))))
        elif kind == "material":
            values = extreme_floats(extreme) if extreme else tame_floats(0.0, 1.0)
            power = extreme_floats(extreme) if extreme else tame_floats(1.0, 40.0)
            ops.append(("SetMaterial", (draw(materials(values, power)),)))
        elif kind == "light":
            ops.append(("SetLight", (draw(st.integers(0, 9)), draw(lights(extreme)))))
        elif kind == "enable":
            ops.append(("LightEnable", (draw(st.integers(0, 9)), draw(st.booleans()))))
        elif kind == "fvf":
            fvf = draw(st.sampled_from(FVFS))
            ops.append(("SetFVF", (fvf,)))
        elif kind == "viewport":
            x, y = draw(st.integers(0, SIZE)), draw(st.integers(0, SIZE))
            w, h = draw(st.integers(0, SIZE)), draw(st.integers(0, SIZE))
            minz, maxz = sorted([draw(tame_floats(0.0, 1.0)), draw(tame_floats(0.0, 1.0))])
            ops.append(("SetViewport", (D3DVIEWPORT9(X=x, Y=y, Width=w, Height=h, MinZ=minz, MaxZ=maxz),)))
        elif kind == "bad":
            ops.append(draw(bad_calls()))
        else:
            ops.append(draw(draws(fvf, extreme)))
    ops.append(draw(draws(fvf, extreme)))
    return ops


@st.composite
def draws(draw: st.DrawFn, fvf: int, extreme: str) -> tuple[str, tuple[Any, ...]]:
    primitive = draw(st.sampled_from([4, 5, 6, 1, 2, 3]))
    count = draw(st.integers(1, 4))
    needed = {1: count, 2: 2 * count, 3: count + 1, 4: 3 * count, 5: count + 2, 6: count + 2}[primitive]
    given_count = needed if not extreme else draw(st.sampled_from([needed, needed, max(needed - 1, 0)]))
    data = vertex_data(fvf, max(given_count, 1), extreme, draw)
    if draw(st.booleans()):
        return ("DrawPrimitiveUP", (primitive, count, data, data.shape[1] * 4))
    indices = np.array(
        draw(st.lists(st.integers(0, len(data) - 1), min_size=needed, max_size=needed)), np.uint16
    )
    return ("DrawIndexedPrimitiveUP", (primitive, 0, len(data), count, indices, 101, data, data.shape[1] * 4))


@st.composite
def bad_calls(draw: st.DrawFn) -> tuple[str, tuple[Any, ...]]:
    """A call real D3D9 rejects (Windows' runtime, or the oracle)."""
    light = D3DLIGHT9(Type=1, Range=10.0, Attenuation0=-draw(st.floats(0.001, 10.0)))
    data = np.zeros((2, 6), np.float32)
    return draw(
        st.sampled_from(
            [
                ("SetTransform", (draw(st.sampled_from([0, 1, 4, 24, 512])), np.eye(4))),
                ("SetLight", (0, D3DLIGHT9(Type=draw(st.sampled_from([0, 6, 0xFFFFFFFF]))))),
                ("SetLight", (1, light)),
                ("SetMaterial", (None,)),
                ("SetViewport", (None,)),
                ("DrawPrimitiveUP", (4, 1, data, 24)),
                ("DrawPrimitiveUP", (4, 1, data, 0)),
                ("DrawIndexedPrimitiveUP", (4, 0, 2, 1, np.array([0, 1, 2], np.uint16), 101, data, 24)),
                ("BeginScene", ()),
                ("SetRenderState", (22, 1.5)),
                ("Clear", (1, None, 1, 0, 1.0, 0)),  # Count 1 with pRects NULL
            ]
        )
    )


# --- running a sequence ---------------------------------------------------------------------------
def snapshot(device: Any) -> tuple[Any, ...]:
    return device.emu.snapshot()


@functools.cache
def gl_probe() -> stab.GLVertexProbe:
    """One transform-feedback probe for the module, on the GL context every device shares."""
    return stab.GLVertexProbe(stab.make_device("gl", 8).emu.renderer)


Played = tuple[dict[str, Any], dict[str, list[DrawCall]], list[int]]


def play(ops: list[tuple[str, tuple[Any, ...]]]) -> Played:
    """Plays ``ops`` on a GL and a reference device; returns their images, recorded draws and HRESULTs."""
    devices = {name: stab.make_device(name, SIZE) for name in ("gl", "reference")}
    calls = {name: DrawRecorder() for name in devices}
    for name, device in devices.items():
        device.emu.observers.append(calls[name])
    results = []
    try:
        for device in devices.values():
            device.Clear(0, None, 3, 0xFF203040, 1.0, 0)
            device.BeginScene()
        for method, args in ops:
            outcomes = {}
            for name, device in devices.items():
                before = snapshot(device)
                image_before = device.GetRenderTarget(0).to_array()
                try:
                    getattr(device, method)(*args)
                    outcomes[name] = 0
                except D3DError as error:
                    outcomes[name] = error.hr
                    assert snapshot(device) == before, f"{method} failed and changed the state"
                    assert np.array_equal(device.GetRenderTarget(0).to_array(), image_before), (
                        f"{method} failed and changed the image"
                    )
            assert outcomes["gl"] == outcomes["reference"], f"{method}: {outcomes}"
            results.append(outcomes["gl"])
        images = {}
        for name, device in devices.items():
            device.EndScene()
            images[name] = device.GetRenderTarget(0).to_array()
        return images, {name: list(calls[name].calls) for name in devices}, results
    finally:
        for device in devices.values():
            device.Release()


# --- well-conditioning ----------------------------------------------------------------------------
def _jitter(value: Any, rng: np.random.Generator, scale: float) -> Any:
    if isinstance(value, np.ndarray) and value.dtype.kind == "f":
        return value * (1.0 + scale * rng.uniform(-1.0, 1.0, value.shape))
    if isinstance(value, float):
        return value * (1.0 + scale * rng.uniform(-1.0, 1.0))
    return value


def perturbed(call: DrawCall, rng: np.random.Generator, scale: float) -> DrawCall:
    """The draw with every vertex position and normal and every prepared float moved by up to ``scale``."""
    layout = call.layout
    rows = np.array(call.vertices[: call.vertex_count * call.stride], dtype=np.uint8, copy=True)
    rows = np.pad(rows, (0, call.vertex_count * call.stride - rows.size)).reshape(
        call.vertex_count, call.stride
    )
    for offset, floats in ((0, layout.position_floats), (layout.normal, 3)):
        if offset >= 0 and floats:
            block = np.ascontiguousarray(rows[:, offset : offset + 4 * floats]).view(np.float32)
            moved = (block.astype(np.float64) * (1.0 + scale * rng.uniform(-1, 1, block.shape))).astype(
                np.float32
            )
            rows[:, offset : offset + 4 * floats] = moved.view(np.uint8)
    constants = call.constants
    changes = {}
    for f in dataclasses.fields(constants):
        value = getattr(constants, f.name)
        if isinstance(value, list):
            changes[f.name] = [
                dataclasses.replace(
                    light,
                    **{
                        lf.name: _jitter(getattr(light, lf.name), rng, scale)
                        for lf in dataclasses.fields(light)
                        if lf.name != "type"
                    },
                )
                for light in value
            ]
        elif f.name not in ("alpha_func", "parts"):
            changes[f.name] = _jitter(value, rng, scale)
    return dataclasses.replace(
        call, vertices=rows.reshape(-1), constants=dataclasses.replace(constants, **changes)
    )


def well_conditioned(call: DrawCall, trials: int = 3, scale: float = 1e-5) -> np.ndarray:
    """Per vertex: the reference's colours and fog move by less than 0.5/255 under ``scale`` perturbations."""
    base = stab.reference_outputs(call)
    ok = np.ones(call.vertex_count, dtype=bool)
    rng = np.random.default_rng(1)
    for _ in range(trials):
        moved = stab.reference_outputs(perturbed(call, rng, scale))
        for name in ("color0", "color1", "fog"):
            if name in base:
                with np.errstate(invalid="ignore"):
                    ok &= (np.abs(moved[name] - base[name]) < 0.5 / 255).all(axis=1)
    return ok & stab.finite_input_vertices(call) & stab.constants_finite(call.constants)


# --- the properties -------------------------------------------------------------------------------
def _quiet(test: Callable[..., None]) -> Callable[..., None]:
    @functools.wraps(test)
    def run(*args: Any, **kwargs: Any) -> None:
        with warnings.catch_warnings():
            # NaN and Inf inputs make numpy warn in the reference; the properties check what they produce
            warnings.simplefilter("ignore", RuntimeWarning)
            warnings.filterwarnings("ignore", category=UserWarning, module="d3d9emu")
            test(*args, **kwargs)

    return run


@PROPERTY
@given(st.sampled_from(["finite", "nonfinite"]).flatmap(lambda mode: operations(extreme=mode)))
@_quiet
def test_extreme_sequences_never_crash_and_never_produce_nan(ops: list[tuple[str, tuple[Any, ...]]]) -> None:
    images, calls, _ = play(ops)
    for image in images.values():
        assert image.dtype == np.uint8 and image.shape == (SIZE, SIZE, 4)
    problems = stab.nonfinite_problems(calls["reference"], None) + stab.nonfinite_problems(
        calls["gl"], gl_probe()
    )
    assert not problems, problems


@PROPERTY
@given(operations(extreme=""))
@_quiet
def test_well_conditioned_draws_agree_between_gl_and_reference(
    ops: list[tuple[str, tuple[Any, ...]]],
) -> None:
    _, calls, _ = play(ops)
    assert len(calls["gl"]) == len(calls["reference"])
    probe_ = gl_probe()
    for call in calls["reference"]:
        if call.key.per_pixel or call.vertex_count == 0:
            continue
        ok = well_conditioned(call)
        reference = stab.reference_outputs(call)
        gl = probe_.outputs(call)
        for name in ("color0", "color1", "fog"):
            if name in reference and ok.any():
                error = np.abs(gl[name][ok] - reference[name][ok]).max() * 255
                assert error <= 1.0, f"{name}: GL differs by {error:.2f}/255 at well-conditioned vertices"
    problems = stab.nonfinite_problems(calls["gl"], probe_)
    assert not problems, problems


@PROPERTY
@given(operations(extreme=""), bad_calls())
@_quiet
def test_a_rejected_call_leaves_the_state_as_it_was(
    ops: list[tuple[str, tuple[Any, ...]]], bad: tuple[str, tuple[Any, ...]]
) -> None:
    """Any state, then a call D3D9 rejects: D3DError, and device state, bindings and image unchanged
    (play() checks every rejected call the same way; this makes sure every kind of rejection is met)."""
    _, _, results = play([*ops, bad])
    assert results[-1] != 0, f"{bad[0]} was accepted"
