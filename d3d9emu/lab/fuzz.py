"""A seeded fuzzer of the D3D surface: random call sequences mixing valid and invalid arguments.

``python -m d3d9emu.lab.fuzz --sequences 10000 --backend gl`` plays that many sequences and prints what
broke a promise:

- only D3DError escapes a D3D call (or an HRESULT comes back, on ``errors="return"`` devices);
- a call that fails changes nothing: ``device.emu.snapshot()`` and the back buffer's pixels are as before;
- a sequence is deterministic: played twice on fresh devices it gives the same results and pixels.

Sequence ``i`` of seed ``s`` is always the same calls, so a finding replays with ``--first i --sequences 1``.
"""

from __future__ import annotations

import argparse
import math
import sys
import traceback
import warnings
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .. import constants as d3d
from ..d3dx import (
    D3DXCreateBox,
    D3DXCreateCylinder,
    D3DXCreateSphere,
    D3DXCreateTorus,
    D3DXMatrixRotationY,
    D3DXMatrixTranslation,
)
from ..errors import D3DError
from ..headless import headless_device
from ..scene.kit import make_light, make_material
from ..structs import D3DRECT, D3DVIEWPORT9

SIZE = 16
CALLS_PER_SEQUENCE = 24

# Argument values that a careless or hostile program passes: wrong types, out-of-range integers, floats
# beyond float32, NaN.
HOSTILE: list[Any] = [
    None,
    -1,
    2**32,
    10**30,
    10**400,
    1.5,
    math.nan,
    math.inf,
    1e39,
    "3",
    1j,
    [1, 2],
    object(),
    True,
    np.int64(7),
    np.float32(0.5),
]
FLOATS = [0.0, 1.0, -1.0, 0.5, 1e-30, 1e30, 3.4e38, 1e39, math.nan, math.inf, -math.inf]


@dataclass
class Finding:
    sequence: int
    call: int
    method: str
    problem: str


@dataclass
class Outcome:
    """What one sequence gave: a result per call (an HRESULT or "ok"), and the final pixels."""

    results: list[str] = field(default_factory=list)
    pixels: bytes = b""


# An argument maker: from the generator, the device and what the sequence made so far (buffers, meshes),
# one call as (method name, the object to call it on, its arguments).
Maker = Callable[[Any, dict[str, Any]], tuple[str, Any, tuple[Any, ...]]]


def _pick(rng: np.random.Generator, values: Sequence[Any]) -> Any:
    return values[int(rng.integers(len(values)))]


def _maybe_hostile(rng: np.random.Generator, value: Any, rate: float = 0.15) -> Any:
    return _pick(rng, HOSTILE) if rng.random() < rate else value


def _float(rng: np.random.Generator) -> float:
    return float(_pick(rng, FLOATS)) if rng.random() < 0.3 else float(rng.uniform(-2.0, 2.0))


def _matrix(rng: np.random.Generator) -> Any:
    choice = rng.random()
    if choice < 0.4:
        return D3DXMatrixRotationY(float(rng.uniform(0, 6.3)))
    if choice < 0.6:
        return D3DXMatrixTranslation(_float(rng), _float(rng), _float(rng))
    if choice < 0.8:
        return np.array([_float(rng) for _ in range(16)]).reshape(4, 4)
    return _pick(rng, [None, [1.0] * 15, [10**400] + [0] * 15, ["a"] * 16, [1j] * 16, np.eye(3)])


def _colour(rng: np.random.Generator) -> tuple[float, float, float, float]:
    return (_float(rng), _float(rng), _float(rng), _float(rng))


def _material(rng: np.random.Generator) -> Any:
    if rng.random() < 0.1:
        return _pick(rng, [None, 5, "material"])
    return make_material(_colour(rng), _colour(rng), _colour(rng), _colour(rng), _float(rng))


def _light(rng: np.random.Generator) -> Any:
    if rng.random() < 0.1:
        return _pick(rng, [None, 3])
    light_type = int(_pick(rng, [1, 2, 3, 3, 3, 1, 2, 0, 4, 5, 6, -1, 2**32]))
    xyz = (_float(rng), _float(rng), _float(rng))
    attenuation = (abs(_float(rng)), _float(rng) if rng.random() < 0.1 else 0.0, 0.0)
    return make_light(
        light_type,
        _colour(rng),
        _colour(rng),
        _colour(rng),
        xyz,
        xyz,
        _float(rng),
        _float(rng),
        attenuation,
        _float(rng),
        _float(rng),
    )


FVFS = [
    d3d.D3DFVF_XYZ | d3d.D3DFVF_NORMAL,
    d3d.D3DFVF_XYZ | d3d.D3DFVF_DIFFUSE,
    d3d.D3DFVF_XYZ | d3d.D3DFVF_NORMAL | d3d.D3DFVF_DIFFUSE | d3d.D3DFVF_SPECULAR,
    d3d.D3DFVF_XYZRHW | d3d.D3DFVF_DIFFUSE,
    d3d.D3DFVF_XYZ | d3d.D3DFVF_TEX1,
    d3d.D3DFVF_XYZ | d3d.D3DFVF_NORMAL | d3d.D3DFVF_TEX2 | d3d.D3DFVF_TEXCOORDSIZE3(1),
    d3d.D3DFVF_XYZRHW | d3d.D3DFVF_DIFFUSE | d3d.D3DFVF_TEX1,
    0,
    0x12345,
]
TEXTURE_FORMATS = [
    d3d.D3DFMT_A8R8G8B8,
    d3d.D3DFMT_X8R8G8B8,
    d3d.D3DFMT_R5G6B5,
    d3d.D3DFMT_A4R4G4B4,
    d3d.D3DFMT_L8,
    d3d.D3DFMT_A8,
    d3d.D3DFMT_DXT1,
    d3d.D3DFMT_DXT5,
    d3d.D3DFMT_D24S8,
    0,
    12345,
]
PRIMITIVES = [1, 2, 3, 4, 5, 6, 0, 7]


def _vertex_data(rng: np.random.Generator, vertices: int, stride: int) -> np.ndarray:
    floats = rng.uniform(-1.5, 1.5, (vertices, max(stride // 4, 1))).astype(np.float32)
    if rng.random() < 0.1:
        floats[int(rng.integers(vertices)), 0] = _pick(rng, [np.nan, np.inf, 1e30])
    return floats


def _up_draw(rng: np.random.Generator, device: Any, made: dict[str, Any]) -> tuple[str, Any, tuple[Any, ...]]:
    primitive = int(_pick(rng, PRIMITIVES))
    count = int(rng.integers(0, 5))
    stride = int(_pick(rng, [12, 16, 24, 28, 40, 0, 4]))
    data = _vertex_data(rng, int(rng.integers(1, 16)), stride or 12)
    if rng.random() < 0.5:
        return "DrawPrimitiveUP", device, (primitive, count, _maybe_hostile(rng, data, 0.05), stride)
    indices = rng.integers(0, len(data) + 1, int(rng.integers(1, 16))).astype(np.uint16)
    index_format = _pick(rng, [d3d.D3DFMT_INDEX16, d3d.D3DFMT_INDEX16, d3d.D3DFMT_INDEX32, 0])
    return (
        "DrawIndexedPrimitiveUP",
        device,
        (primitive, 0, len(data), count, indices, index_format, data, stride),
    )


def _buffer_draw(
    rng: np.random.Generator, device: Any, made: dict[str, Any]
) -> tuple[str, Any, tuple[Any, ...]]:
    primitive = int(_pick(rng, PRIMITIVES))
    if rng.random() < 0.5:
        return "DrawPrimitive", device, (primitive, int(rng.integers(0, 4)), int(rng.integers(0, 5)))
    base = int(_pick(rng, [0, 0, 1, -1, -4]))
    args = (primitive, base, int(rng.integers(0, 3)), int(rng.integers(0, 12)), int(rng.integers(0, 4)))
    return "DrawIndexedPrimitive", device, (*args, int(rng.integers(0, 4)))


def _create_buffer(
    rng: np.random.Generator, device: Any, made: dict[str, Any]
) -> tuple[str, Any, tuple[Any, ...]]:
    length = _maybe_hostile(rng, int(_pick(rng, [24, 96, 240, 0, 7])), 0.1)
    pool = _pick(rng, [d3d.D3DPOOL_MANAGED, d3d.D3DPOOL_DEFAULT, d3d.D3DPOOL_SYSTEMMEM, 3, 9])
    if rng.random() < 0.5:
        return "CreateVertexBuffer", device, (length, 0, _pick(rng, FVFS), pool, None)
    return "CreateIndexBuffer", device, (length, 0, _pick(rng, [101, 102, 0]), pool, None)


def _use_buffer(
    rng: np.random.Generator, device: Any, made: dict[str, Any]
) -> tuple[str, Any, tuple[Any, ...]]:
    buffers = made.get("buffers", [])
    if not buffers:
        return _create_buffer(rng, device, made)
    buffer = _pick(rng, buffers)
    choice = rng.random()
    if choice < 0.3:
        offset, size = _maybe_hostile(rng, int(rng.integers(0, 64)), 0.1), int(rng.integers(0, 64))
        return "Lock", buffer, (offset, size, 0)
    if choice < 0.45:
        return "Unlock", buffer, ()
    if choice < 0.6:
        return "Release", buffer, ()
    if choice < 0.8:
        stride = int(_pick(rng, [12, 16, 24, 0]))
        return (
            "SetStreamSource",
            device,
            (_pick(rng, [0, 0, 1, 16]), buffer, int(rng.integers(0, 32)), stride),
        )
    return "SetIndices", device, (buffer,)


def _state_call(
    rng: np.random.Generator, device: Any, made: dict[str, Any]
) -> tuple[str, Any, tuple[Any, ...]]:
    choice = rng.random()
    if choice < 0.3:
        state = int(
            _pick(
                rng,
                [
                    7,
                    8,
                    9,
                    14,
                    15,
                    19,
                    20,
                    22,
                    23,
                    25,
                    27,
                    28,
                    29,
                    34,
                    35,
                    36,
                    37,
                    137,
                    139,
                    140,
                    141,
                    143,
                    145,
                    168,
                    171,
                    0,
                    300,
                ],
            )
        )
        value = _maybe_hostile(rng, int(rng.integers(0, 10)) if rng.random() < 0.8 else d3d.F2DW(_float(rng)))
        return "SetRenderState", device, (_maybe_hostile(rng, state, 0.05), value)
    if choice < 0.45:
        state = _pick(rng, [d3d.D3DTS_WORLD, d3d.D3DTS_VIEW, d3d.D3DTS_PROJECTION, 0, 24, 512])
        method = _pick(rng, ["SetTransform", "SetTransform", "MultiplyTransform"])
        return method, device, (state, _matrix(rng))
    if choice < 0.55:
        return "SetMaterial", device, (_material(rng),)
    if choice < 0.7:
        return "SetLight", device, (_maybe_hostile(rng, int(rng.integers(0, 10)), 0.1), _light(rng))
    if choice < 0.8:
        return (
            "LightEnable",
            device,
            (_maybe_hostile(rng, int(rng.integers(0, 10)), 0.1), int(rng.integers(0, 2))),
        )
    if choice < 0.9:
        return "SetFVF", device, (_maybe_hostile(rng, _pick(rng, FVFS), 0.05),)
    x, y, w, h = (int(rng.integers(-2, SIZE + 2)) for _ in range(4))
    return "SetViewport", device, (D3DVIEWPORT9(X=x, Y=y, Width=w, Height=h, MinZ=0.0, MaxZ=_float(rng)),)


def _scene_call(
    rng: np.random.Generator, device: Any, made: dict[str, Any]
) -> tuple[str, Any, tuple[Any, ...]]:
    choice = rng.random()
    if choice < 0.25:
        return "BeginScene", device, ()
    if choice < 0.35:
        return "EndScene", device, ()
    rects: Any = None
    count = 0
    if rng.random() < 0.3:
        count = int(rng.integers(0, 3))
        rects = _pick(rng, [[D3DRECT(0, 0, 8, 8), D3DRECT(4, 4, 20, 12)], [(0, 0, 4, 4)], 5, None])
    flags = _pick(
        rng, [d3d.D3DCLEAR_TARGET, d3d.D3DCLEAR_TARGET | d3d.D3DCLEAR_ZBUFFER, 0, 8, d3d.D3DCLEAR_STENCIL]
    )
    z = _maybe_hostile(rng, float(rng.uniform(-0.5, 1.5)), 0.1)
    return "Clear", device, (count, rects, flags, int(rng.integers(0, 2**32)), z, 0)


def _getter(rng: np.random.Generator, device: Any, made: dict[str, Any]) -> tuple[str, Any, tuple[Any, ...]]:
    name, args = _pick(
        rng,
        [
            ("GetRenderState", (int(_pick(rng, [7, 137, 0, 2**32])),)),
            ("GetTransform", (_pick(rng, [256, 2, 3, 1]),)),
            ("GetMaterial", ()),
            ("GetLight", (int(rng.integers(0, 10)),)),
            ("GetLightEnable", (int(rng.integers(0, 10)),)),
            ("GetViewport", ()),
            ("GetFVF", ()),
            ("GetStreamSource", (0,)),
            ("GetIndices", ()),
            ("GetBackBuffer", (0, int(rng.integers(0, 2)), 0)),
            ("GetRenderTarget", (int(rng.integers(0, 5)),)),
            ("GetTexture", (int(_pick(rng, [0, 1, 8, 256, 261])),)),
            ("GetTextureStageState", (int(rng.integers(0, 9)), int(_pick(rng, [1, 11, 24, 32, 0])))),
            ("GetSamplerState", (int(_pick(rng, [0, 16, 257])), int(_pick(rng, [1, 5, 11, 0])))),
        ],
    )
    return name, device, args


def _mesh_call(
    rng: np.random.Generator, device: Any, made: dict[str, Any]
) -> tuple[str, Any, tuple[Any, ...]]:
    meshes = made.get("meshes", [])
    if meshes and rng.random() < 0.6:
        mesh = _pick(rng, meshes)
        if rng.random() < 0.2:
            return "Release", mesh, ()
        return "DrawSubset", mesh, (_maybe_hostile(rng, int(rng.integers(0, 2)), 0.1),)
    maker = _pick(rng, [D3DXCreateBox, D3DXCreateSphere, D3DXCreateCylinder, D3DXCreateTorus])
    count = {D3DXCreateBox: 3, D3DXCreateSphere: 3, D3DXCreateCylinder: 5, D3DXCreateTorus: 4}[maker]
    args = [
        _maybe_hostile(rng, float(rng.uniform(0.2, 1.0)) if i < 2 else int(rng.integers(1, 9)), 0.1)
        for i in range(count)
    ]
    return maker.__name__, None, (device, *args)


def _texture_call(
    rng: np.random.Generator, device: Any, made: dict[str, Any]
) -> tuple[str, Any, tuple[Any, ...]]:
    """CreateTexture, LockRect/UnlockRect of a level, SetTexture, and the stage and sampler states."""
    textures = made.get("textures", [])
    choice = rng.random()
    if choice < 0.15 or (not textures and choice < 0.3):
        size = lambda: _maybe_hostile(rng, int(_pick(rng, [1, 2, 4, 5, 8, 0])), 0.05)  # noqa: E731
        levels = int(_pick(rng, [0, 1, 2, 9]))
        pool = _pick(
            rng, [d3d.D3DPOOL_MANAGED, d3d.D3DPOOL_DEFAULT, d3d.D3DPOOL_SYSTEMMEM, d3d.D3DPOOL_SCRATCH, 7]
        )
        usage = _pick(
            rng, [0, 0, d3d.D3DUSAGE_DYNAMIC, d3d.D3DUSAGE_AUTOGENMIPMAP, d3d.D3DUSAGE_RENDERTARGET]
        )
        if rng.random() < 0.2:
            return (
                "CreateCubeTexture",
                device,
                (size(), levels, usage, _pick(rng, TEXTURE_FORMATS), pool, None),
            )
        return (
            "CreateTexture",
            device,
            (size(), size(), levels, usage, _pick(rng, TEXTURE_FORMATS), pool, None),
        )
    if textures and choice < 0.45:
        texture = _pick(rng, textures)
        level = _maybe_hostile(rng, int(rng.integers(0, 3)), 0.05)
        if type(texture).__name__ == "IDirect3DCubeTexture9":
            face = int(rng.integers(0, 7))
            return (
                ("LockRect", texture, (face, level, None, 0))
                if rng.random() < 0.5
                else ("UnlockRect", texture, (face, level))
            )
        if rng.random() < 0.2:
            return "Release", texture, ()
        return (
            ("LockRect", texture, (level, None, 0))
            if rng.random() < 0.5
            else ("UnlockRect", texture, (level,))
        )
    if choice < 0.65:
        stage = _maybe_hostile(rng, int(_pick(rng, [0, 0, 1, 2, 7, 8, 16, 256, 257, 261])), 0.05)
        texture = _pick(rng, [*textures, None, None]) if rng.random() < 0.95 else _pick(rng, HOSTILE)
        return "SetTexture", device, (stage, texture)
    if choice < 0.85:
        stage = _maybe_hostile(rng, int(_pick(rng, [0, 0, 1, 2, 7, 8])), 0.05)
        state = int(_pick(rng, [1, 2, 3, 4, 5, 6, 7, 11, 22, 24, 26, 27, 28, 32, 0, 12, 33]))
        value = _pick(rng, [*range(0, 27), 0x12, 0x22, 0x30003, 0x10000, 0x103, 2**31, d3d.F2DW(_float(rng))])
        return "SetTextureStageState", device, (stage, state, _maybe_hostile(rng, value, 0.05))
    sampler = _maybe_hostile(rng, int(_pick(rng, [0, 0, 1, 7, 15, 16, 256, 260, 261])), 0.05)
    state = int(_pick(rng, [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 0, 14]))
    value = _pick(rng, [0, 1, 2, 3, 4, 5, 6, 0xFF00FF00, 16, d3d.F2DW(_float(rng))])
    return "SetSamplerState", device, (sampler, state, _maybe_hostile(rng, value, 0.05))


MAKERS: list[tuple[float, Maker]] = [
    (0.3, _state_call),
    (0.15, _scene_call),
    (0.15, _up_draw),
    (0.08, _buffer_draw),
    (0.1, _use_buffer),
    (0.05, _create_buffer),
    (0.1, _getter),
    (0.07, _mesh_call),
    (0.12, _texture_call),
]
D3DX_MAKERS = {f.__name__: f for f in (D3DXCreateBox, D3DXCreateSphere, D3DXCreateCylinder, D3DXCreateTorus)}


def calls(seed: int, index: int, device: Any) -> Iterator[tuple[str, Any, tuple[Any, ...], dict[str, Any]]]:
    """The calls of sequence ``index``: (method, object, arguments, the objects made so far)."""
    rng = np.random.default_rng([seed, index])
    weights = np.array([w for w, _ in MAKERS])
    made: dict[str, Any] = {"buffers": [], "meshes": [], "textures": []}
    for _ in range(CALLS_PER_SEQUENCE):
        maker = MAKERS[int(rng.choice(len(MAKERS), p=weights / weights.sum()))][1]
        name, target, args = maker(rng, device, made)
        yield name, target, args, made


def _result_text(result: Any) -> str:
    if isinstance(result, (int, np.integer)) and not isinstance(result, bool):
        return f"0x{int(result) & 0xFFFFFFFF:08X}"
    return type(result).__name__


def _pixels(device: Any) -> bytes:
    return device.GetRenderTarget(0).to_array().tobytes()


def play(seed: int, index: int, backend: str, errors: str, findings: list[Finding]) -> Outcome:
    """Plays sequence ``index`` on a fresh device, checking each call; appends what broke a promise."""
    device = headless_device(SIZE, SIZE, backend, errors=errors)
    outcome = Outcome()
    try:
        for number, (name, target, args, made) in enumerate(calls(seed, index, device)):
            outcome.results.append(_checked_call(device, name, target, args, made, index, number, findings))
        outcome.pixels = _pixels(device)
    finally:
        device.Release()
    return outcome


def _checked_call(
    device: Any,
    name: str,
    target: Any,
    args: tuple[Any, ...],
    made: dict[str, Any],
    index: int,
    number: int,
    findings: list[Finding],
) -> str:
    before, pixels = device.emu.snapshot(), _pixels(device)
    function = D3DX_MAKERS[name] if target is None else getattr(target, name)
    failed = False
    try:
        result = function(*args)
    except D3DError as error:
        failed, result = True, error.hr
    except Exception as error:  # noqa: BLE001 - the promise under test is that nothing else escapes
        where = traceback.extract_tb(error.__traceback__)[-1]
        problem = f"{type(error).__name__}: {error} ({where.filename.rsplit('/', 1)[-1]}:{where.lineno})"
        findings.append(Finding(index, number, name, problem[:300]))
        return "exception"
    if isinstance(result, d3d.HRESULT) or (
        isinstance(result, int) and not isinstance(result, bool) and result < 0
    ):
        failed = failed or int(result) & 0x80000000 != 0
    # D3D9: ID3DXMesh::DrawSubset binds the mesh's FVF, stream 0 and indices before it draws, and a
    # failed draw leaves them bound (tests/golden/d3dx_probe.hr): only its pixels must stay.
    state_kept = name == "DrawSubset" or device.emu.snapshot() == before
    if failed and (not state_kept or _pixels(device) != pixels):
        findings.append(Finding(index, number, name, "a failed call changed the device state or the pixels"))
    _keep(result, made)
    return _result_text(result)


def _keep(result: Any, made: dict[str, Any]) -> None:
    """Remembers the buffers and meshes a call made, for later calls of the sequence."""
    kind = type(result).__name__
    if kind in ("IDirect3DVertexBuffer9", "IDirect3DIndexBuffer9"):
        made["buffers"].append(result)
    elif kind == "ID3DXMesh":
        made["meshes"].append(result)
    elif kind in ("IDirect3DTexture9", "IDirect3DCubeTexture9"):
        made["textures"].append(result)


def fuzz(seed: int, first: int, count: int, backend: str, errors: str = "raise") -> list[Finding]:
    """Plays ``count`` sequences from ``first``, each twice; returns every broken promise."""
    findings: list[Finding] = []
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        with np.errstate(all="ignore"):
            for index in range(first, first + count):
                once = play(seed, index, backend, errors, findings)
                twice = play(seed, index, backend, errors, [])
                if (once.results, once.pixels) != (twice.results, twice.pixels):
                    findings.append(Finding(index, -1, "-", "two plays of the sequence differ"))
    return findings


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m d3d9emu.lab.fuzz", description=__doc__.splitlines()[0])
    parser.add_argument("--sequences", type=int, default=300)
    parser.add_argument("--first", type=int, default=0)
    parser.add_argument("--seed", type=int, default=9)
    parser.add_argument("--backend", default="gl", choices=["gl", "reference"])
    parser.add_argument("--errors", default="raise", choices=["raise", "return"])
    args = parser.parse_args(argv)
    findings = fuzz(args.seed, args.first, args.sequences, args.backend, args.errors)
    by_problem: dict[str, list[Finding]] = {}
    for finding in findings:
        by_problem.setdefault(f"{finding.method}: {finding.problem}", []).append(finding)
    for problem, found in sorted(by_problem.items(), key=lambda item: -len(item[1])):
        print(f"{len(found):6d}  {problem}  (first: sequence {found[0].sequence}, call {found[0].call})")
    calls_made = args.sequences * CALLS_PER_SEQUENCE
    print(f"{len(findings)} findings in {args.sequences} sequences ({calls_made} calls) on {args.backend}")
    return 1 if findings else 0


if __name__ == "__main__":
    sys.exit(main())
