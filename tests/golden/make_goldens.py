"""Captures the golden suite from a real Direct3D 9: a development tool, the tests never run it.

Each scene below is written as a scene script (``tests/golden/scenes/NAME.txt``), played by the
oracle's player on a real IDirect3DDevice9 (Wine's d3d9 under a virtual X server, see the oracle's
README), and what it produced is committed next to the script: every dump as
``tests/golden/images/NAME__DUMP.png`` (RGB) and the player's output (``op HRESULT`` per command) as
``tests/golden/scenes/NAME.hr``. tests/test_golden.py then plays the same scripts on d3d9emu.

    python tests/golden/make_goldens.py                 # every scene
    python tests/golden/make_goldens.py fog_table tut04 # some of them
    python tests/golden/make_goldens.py --list

The player is run by d3d9emu.scene.run_oracle; its environment (D3D9EMU_ORACLE_PLAYER, WINEPREFIX,
DISPLAY, WINEDEBUG and their defaults) is described there.

Where Windows is known to differ from Wine (the input W of D3DFVF_XYZW) no scene is captured.
"""

from __future__ import annotations

import argparse
import math
import sys
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np
from PIL import Image

from d3d9emu.d3dx.math import (
    D3DX_PI,
    D3DXVECTOR3,
    D3DXMatrixLookAtLH,
    D3DXMatrixMultiply,
    D3DXMatrixOrthoLH,
    D3DXMatrixPerspectiveFovLH,
    D3DXMatrixRotationX,
    D3DXMatrixRotationY,
    D3DXMatrixScaling,
    D3DXMatrixTranslation,
    D3DXVec3Normalize,
)
from d3d9emu.lab.stability import golden_cases as stability_golden_cases
from d3d9emu.lab.stability import scene_script as stability_scene_script
from d3d9emu.scene import SceneScript, run_oracle
from d3d9emu.structs import to_matrix_array

HERE = Path(__file__).resolve().parent
SCENES_DIR = HERE / "scenes"
IMAGES_DIR = HERE / "images"

# D3D9 numbers used by the scenes (d3d9types.h).
RS_ZENABLE, RS_FILLMODE, RS_SHADEMODE, RS_ZWRITEENABLE, RS_CULLMODE, RS_ZFUNC = 7, 8, 9, 14, 22, 23
RS_FOGENABLE, RS_SPECULARENABLE, RS_FOGCOLOR, RS_FOGTABLEMODE = 28, 29, 34, 35
RS_FOGSTART, RS_FOGEND, RS_FOGDENSITY, RS_RANGEFOGENABLE = 36, 37, 38, 48
RS_LIGHTING, RS_AMBIENT, RS_FOGVERTEXMODE, RS_COLORVERTEX = 137, 139, 140, 141
RS_LOCALVIEWER, RS_NORMALIZENORMALS = 142, 143
RS_DIFFUSEMATERIALSOURCE, RS_SPECULARMATERIALSOURCE = 145, 146
RS_AMBIENTMATERIALSOURCE, RS_EMISSIVEMATERIALSOURCE = 147, 148
TS_VIEW, TS_PROJECTION, TS_WORLD = 2, 3, 256
POINT, SPOT, DIRECTIONAL = 1, 2, 3
PT_POINTLIST, PT_LINELIST, PT_LINESTRIP, PT_TRIANGLELIST, PT_TRIANGLESTRIP, PT_TRIANGLEFAN = 1, 2, 3, 4, 5, 6
CULL_NONE, CULL_CW, CULL_CCW = 1, 2, 3
FILL_POINT, FILL_WIREFRAME, FILL_SOLID = 1, 2, 3
SHADE_FLAT, SHADE_GOURAUD, SHADE_PHONG = 1, 2, 3
FOG_NONE, FOG_EXP, FOG_EXP2, FOG_LINEAR = 0, 1, 2, 3
MCS_MATERIAL, MCS_COLOR1, MCS_COLOR2 = 0, 1, 2
CMP = {"never": 1, "less": 2, "equal": 3, "lessequal": 4, "greater": 5, "notequal": 6, "greaterequal": 7,
       "always": 8}
FVF_XYZ, FVF_XYZRHW, FVF_NORMAL, FVF_DIFFUSE, FVF_SPECULAR = 0x002, 0x004, 0x010, 0x040, 0x080

WHITE = (1.0, 1.0, 1.0, 1.0)
BLACK = (0.0, 0.0, 0.0, 0.0)


# --- vertex data ----------------------------------------------------------------------------------
def argb(r: float, g: float, b: float, a: float = 1.0) -> int:
    """A D3DCOLOR from float channels."""
    return (round(a * 255) << 24) | (round(r * 255) << 16) | (round(g * 255) << 8) | round(b * 255)


def pack(positions: Sequence | np.ndarray, normals: Sequence | np.ndarray | None = None,
         diffuse: Sequence[int] | np.ndarray | None = None,
         specular: Sequence[int] | np.ndarray | None = None,
         rhw: bool = False) -> tuple[np.ndarray, int, int]:
    """(DWORDs of the vertices, FVF, stride in bytes) in FVF order; positions (x, y, z) or (x, y, z, rhw)."""
    pos = np.asarray(positions, dtype=np.float32).reshape(len(positions), -1)
    columns = [pos.view(np.uint32)]
    fvf = FVF_XYZRHW if rhw else FVF_XYZ
    if rhw and pos.shape[1] == 3:
        columns.append(np.ones((len(pos), 1), np.float32).view(np.uint32))
    if normals is not None:
        fvf |= FVF_NORMAL
        columns.append(np.asarray(normals, dtype=np.float32).reshape(-1, 3).view(np.uint32))
    if diffuse is not None:
        fvf |= FVF_DIFFUSE
        columns.append(np.asarray(diffuse, dtype=np.uint32).reshape(-1, 1))
    if specular is not None:
        fvf |= FVF_SPECULAR
        columns.append(np.asarray(specular, dtype=np.uint32).reshape(-1, 1))
    words = np.ascontiguousarray(np.concatenate(columns, axis=1))
    return words, fvf, 4 * words.shape[1]


def grid(n: int, x0: float = -1.0, x1: float = 1.0, y0: float = -1.0, y1: float = 1.0
         ) -> tuple[np.ndarray, np.ndarray]:
    """An n x n quad grid in the xy plane: ((n+1)^2, 2) points and the triangle-list indices.

    Triangles wind clockwise on screen under an identity projection (D3D9's front faces).
    """
    xs = np.linspace(x0, x1, n + 1)
    ys = np.linspace(y0, y1, n + 1)
    points = np.array([(x, y) for y in ys for x in xs])
    indices = []
    for j in range(n):
        for i in range(n):
            a = j * (n + 1) + i
            b, c, d = a + n + 1, a + 1, a + n + 2
            indices += [a, b, c, c, b, d]
    return points, np.array(indices)


def normalized(v: np.ndarray) -> np.ndarray:
    v = np.asarray(v, dtype=np.float64)
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def dome_normals(points: np.ndarray, k: float = 0.8) -> np.ndarray:
    """Unit normals tilting outwards from the grid's centre, facing the viewer (-z)."""
    return normalized(np.column_stack([points[:, 0] * k, points[:, 1] * k, -np.ones(len(points))]))


def draw_grid(s: SceneScript, n: int, z: float | np.ndarray = 0.5, normals: np.ndarray | str | None = "flat",
              diffuse: np.ndarray | None = None, specular: np.ndarray | None = None,
              extent: tuple[float, float, float, float] = (-1.0, 1.0, -1.0, 1.0)) -> None:
    """A dense indexed triangle-list grid at depth z; normals "flat" (0, 0, -1), "dome" or given."""
    points, indices = grid(n, *extent)
    zs = np.broadcast_to(np.asarray(z, dtype=np.float64), (len(points),))
    positions = np.column_stack([points, zs])
    if isinstance(normals, str):
        normals = dome_normals(points) if normals == "dome" else np.tile([0.0, 0.0, -1.0], (len(points), 1))
    d = diffuse(points) if callable(diffuse) else diffuse
    sp = specular(points) if callable(specular) else specular
    words, fvf, stride = pack(positions, normals, d, sp)
    s.fvf(fvf)
    s.upi(PT_TRIANGLELIST, len(indices) // 3, indices, words, stride)


def gradient_colors(points: np.ndarray, alpha: float | np.ndarray = 1.0, swap: bool = False,
                    scale: float = 1.0) -> np.ndarray:
    """A per-point colour that changes across the grid (red along x, green along y, blue diagonal)."""
    u = (points[:, 0] - points[:, 0].min()) / np.ptp(points[:, 0])
    v = (points[:, 1] - points[:, 1].min()) / np.ptp(points[:, 1])
    r, g, b = (v, u, 1 - (u + v) / 2) if swap else (u, v, (u + v) / 2)
    r, g, b = r * scale, g * scale, b * scale
    a = np.broadcast_to(np.asarray(alpha, dtype=np.float64), u.shape)
    return np.array([argb(*c) for c in zip(r, g, b, a, strict=True)], dtype=np.uint32)


def matrix(m: object) -> np.ndarray:
    return to_matrix_array(m)


def perspective(s: SceneScript, eye: Sequence[float], at: Sequence[float] = (0, 0, 0),
                fov: float = D3DX_PI / 4, near: float = 1.0, far: float = 100.0) -> None:
    """View LookAtLH(eye, at, +y) and projection PerspectiveFovLH(fov, W/H, near, far)."""
    view = D3DXMatrixLookAtLH(D3DXVECTOR3(*eye), D3DXVECTOR3(*at), D3DXVECTOR3(0, 1, 0))
    projection = D3DXMatrixPerspectiveFovLH(fov, s.width / s.height, near, far)
    s.xform(TS_VIEW, matrix(view))
    s.xform(TS_PROJECTION, matrix(projection))


def identity(s: SceneScript) -> None:
    for state in (TS_WORLD, TS_VIEW, TS_PROJECTION):
        s.xform(state, np.eye(4))


def lit_setup(s: SceneScript, diffuse: Sequence[float] = (1.0, 0.8, 0.6, 1.0),
              ambient: Sequence[float] = BLACK, specular: Sequence[float] = BLACK,
              emissive: Sequence[float] = BLACK, power: float = 0.0) -> None:
    s.mat(diffuse, ambient, specular, emissive, power)


def disable_lights(s: SceneScript, count: int = 10) -> None:
    for i in range(count):
        s.enable(i, False)


# --- the scenes -----------------------------------------------------------------------------------
SceneFunc = Callable[[], SceneScript]
SCENES: dict[str, SceneFunc] = {}


def scene(func: SceneFunc) -> SceneFunc:
    SCENES[func.__name__] = func
    return func


@scene
def light_directional() -> SceneScript:
    """Directional lights on a dome of normals: N.L per vertex, clamped at 0, sums of lights, overbright."""
    s = SceneScript(96, 96)
    s.clear(0xFF000040)
    lit_setup(s)
    s.light(0, DIRECTIONAL, diffuse=(1, 1, 1, 1), direction=(0.6, -0.4, 1.0))
    s.enable(0)
    draw_grid(s, 12, normals="dome")
    s.dump("one")
    s.clear(0xFF000040)
    s.light(0, DIRECTIONAL, diffuse=(0.2, 0.6, 1.0, 1), direction=(-1.0, 0.5, 0.6))
    s.light(1, DIRECTIONAL, diffuse=(0.9, 0.5, 0.1, 1), direction=(1.0, 0.2, 0.4))
    s.enable(1)
    draw_grid(s, 12, normals="dome")
    s.dump("two")
    s.clear(0xFF000040)
    s.light(2, DIRECTIONAL, diffuse=(0.8, 0.8, 0.8, 1), direction=(0, 0, 1))
    s.enable(2)
    draw_grid(s, 12, normals="dome")
    s.dump("overbright")
    return s


@scene
def light_point() -> SceneScript:
    """A point light near a plane: direction per vertex and attenuation a0, a1, a2 (and mixed)."""
    s = SceneScript(96, 96)
    lit_setup(s, diffuse=(1, 1, 1, 1))
    cases = (("a0", (1, 0, 0)), ("a1", (0, 2.5, 0)), ("a2", (0, 0, 3.0)), ("mixed", (0.3, 0.8, 1.5)))
    for label, att in cases:
        s.clear(0xFF202020)
        s.light(0, POINT, diffuse=(1.0, 0.9, 0.7, 1), position=(0.25, 0.2, 0.1), range_=100, attenuation=att)
        s.enable(0)
        draw_grid(s, 16)
        s.dump(label)
    return s


def _range_between_vertices(points: np.ndarray, z: float, light: Sequence[float], wanted: float) -> float:
    """A Range near ``wanted`` that lies well between the distances of two grid vertices."""
    positions = np.column_stack([points, np.full(len(points), z)])
    d = np.sort(np.linalg.norm(positions - np.asarray(light), axis=1))
    i = int(np.searchsorted(d, wanted))
    return float((d[i - 1] + d[i]) / 2)


@scene
def light_range() -> SceneScript:
    """Range: vertices beyond it (Euclidean distance) get no light, ambient included; a spot's too."""
    s = SceneScript(96, 96)
    points, _ = grid(16)
    light_pos = (-0.3, 0.1, 0.0)
    r = _range_between_vertices(points, 0.5, light_pos, 1.0)
    lit_setup(s, diffuse=(1, 1, 1, 1), ambient=(0.3, 0.3, 0.3, 1))
    s.clear(0xFF000000)
    s.light(0, POINT, diffuse=(0.9, 0.9, 0.6, 1), ambient=(0.5, 0.5, 1.0, 1), position=light_pos, range_=r,
            attenuation=(1, 0, 0))
    s.enable(0)
    draw_grid(s, 16)
    s.dump("point")
    s.clear(0xFF000000)
    r2 = _range_between_vertices(points, 0.5, (0.2, -0.2, -0.2), 1.2)
    s.light(0, SPOT, diffuse=(0.3, 1.0, 0.3, 1), ambient=(0.6, 0.2, 0.2, 1), position=(0.2, -0.2, -0.2),
            direction=(0, 0, 1), range_=r2, falloff=1, attenuation=(1, 0, 0), theta=0.8, phi=2.2)
    draw_grid(s, 16)
    s.dump("spot")
    return s


@scene
def light_spot() -> SceneScript:
    """Spot cones on a plane: Falloff 0.5, 1 and 4, Theta == Phi, Theta 0, a tilted cone, Theta > Phi."""
    s = SceneScript(96, 96)
    lit_setup(s, diffuse=(1, 1, 1, 1))
    cases = (
        ("falloff_0_5", 0.5, 0.5, 1.4, (0, 0, 1)),
        ("falloff_1", 1.0, 0.5, 1.4, (0, 0, 1)),
        ("falloff_4", 4.0, 0.5, 1.4, (0, 0, 1)),
        ("falloff_0", 0.0, 0.5, 1.4, (0, 0, 1)),
        ("theta_eq_phi", 1.0, 1.0, 1.0, (0, 0, 1)),
        ("theta_0", 1.0, 0.0, 1.6, (0, 0, 1)),
        ("tilted", 2.0, 0.4, 1.2, (0.4, 0.3, 1)),
        ("theta_gt_phi", 1.0, 1.4, 0.7, (0, 0, 1)),
    )
    for label, falloff, theta, phi, direction in cases:
        s.clear(0xFF101010)
        s.light(0, SPOT, diffuse=(1.0, 1.0, 0.8, 1), position=(0, 0, -0.3), direction=direction, range_=100,
                falloff=falloff, attenuation=(1, 0, 0), theta=theta, phi=phi)
        s.enable(0)
        draw_grid(s, 16)
        s.dump(label)
    return s


@scene
def light_odd_values() -> SceneScript:
    """Accepted out-of-range light values: negative, zero and huge Range, unnormalised and huge directions."""
    s = SceneScript(64, 64)
    lit_setup(s, diffuse=(1, 1, 1, 1), ambient=(0.5, 0.5, 0.5, 1))
    cases = (
        ("range_negative", dict(light_type=POINT, position=(0, 0, 0), range_=-5.0, attenuation=(1, 0, 0))),
        ("range_zero", dict(light_type=POINT, position=(0, 0, 0), range_=0.0, attenuation=(1, 0, 0))),
        ("range_huge", dict(light_type=POINT, position=(0, 0, 0), range_=1e30, attenuation=(1, 0, 0))),
        ("direction_long", dict(light_type=DIRECTIONAL, direction=(0, 0, 50))),
        ("spot_direction_long", dict(light_type=SPOT, position=(0, 0, -0.5), direction=(0, 0, 20),
                                     range_=10, falloff=1, attenuation=(1, 0, 0), theta=0.5, phi=1.0)),
    )
    for label, kw in cases:
        s.clear(0xFF000000)
        light_type = kw.pop("light_type")
        s.light(0, light_type, diffuse=(0.9, 0.6, 0.3, 1), ambient=(0.2, 0.2, 0.4, 1), **kw)
        s.enable(0)
        draw_grid(s, 12, normals="dome")
        s.dump(label)
    return s


# Wine's test_specular_lighting (dlls/d3d9/tests/visual.c): the Windows-verified specular cases.
_SPEC_LIGHTS = {
    "directional": dict(light_type=DIRECTIONAL, direction=(0, 0, 1)),
    "point": dict(light_type=POINT, position=(0, 0, 0), range_=100, attenuation=(0, 0, 1)),
    "spot": dict(light_type=SPOT, position=(0, 0, 0), direction=(0, 0, 1), range_=100, falloff=1,
                 attenuation=(0, 0, 1), theta=math.pi / 12, phi=math.pi / 3),
    "point_range": dict(light_type=POINT, position=(0, 0, 0), range_=1.2, attenuation=(0, 0, 1)),
    "point_side": dict(light_type=POINT, position=(-1.1, 0, 1.1), range_=100, attenuation=(0, 0, 1)),
}
SPECULAR_GRID_CASES = (
    ("directional", False, 30.0),
    ("directional", True, 30.0),
    ("point", False, 30.0),
    ("point", True, 30.0),
    ("spot", False, 30.0),
    ("spot", True, 30.0),
    ("point_range", False, 30.0),
    ("point_side", True, 0.0),
    ("directional", False, 0.0),
    ("point", False, 0.0),
    ("spot", False, 0.0),
    ("point_range", False, 0.0),
)


def specular_grid_label(light: str, local: bool, power: float) -> str:
    return f"{light}_{'local' if local else 'nonlocal'}_p{int(power)}"


@scene
def specular_wine_grid() -> SceneScript:
    """Wine's test_specular_lighting: a grid at z = 1 facing the viewer, identity matrices, specular only."""
    s = SceneScript(160, 120)
    identity(s)
    s.rs(RS_ZENABLE, 0)
    s.rs(RS_SPECULARENABLE, 1)
    points, indices = grid(4)
    words, fvf, stride = pack(np.column_stack([points, np.ones(len(points))]),
                              np.tile([0.0, 0.0, -1.0], (len(points), 1)))
    for light, local, power in SPECULAR_GRID_CASES:
        s.clear(0xFF000000)
        s.rs(RS_LOCALVIEWER, int(local))
        s.mat(BLACK, BLACK, WHITE, BLACK, power)
        kw = dict(_SPEC_LIGHTS[light])
        s.light(0, kw.pop("light_type"), specular=(1, 1, 1, 0), **kw)
        s.enable(0)
        s.fvf(fvf)
        s.upi(PT_TRIANGLELIST, len(indices) // 3, indices, words, stride)
        s.dump(specular_grid_label(light, local, power))
    return s


@scene
def specular() -> SceneScript:
    """Specular on a dome: LOCALVIEWER on/off, Power 0, 1, 10 and 200, a point light, SPECULARENABLE off."""
    s = SceneScript(96, 96)
    s.rs(RS_SPECULARENABLE, 1)
    cases = (
        ("p10_local", True, 10.0, DIRECTIONAL),
        ("p10_nonlocal", False, 10.0, DIRECTIONAL),
        ("p0", True, 0.0, DIRECTIONAL),
        ("p1", True, 1.0, DIRECTIONAL),
        ("p200", True, 200.0, DIRECTIONAL),
        ("point_p20", True, 20.0, POINT),
        ("point_p20_nonlocal", False, 20.0, POINT),
    )
    for label, local, power, light_type in cases:
        s.clear(0xFF000020)
        s.rs(RS_LOCALVIEWER, int(local))
        s.mat((0.3, 0.3, 0.6, 1), BLACK, (1.0, 0.9, 0.5, 1), BLACK, power)
        if light_type == DIRECTIONAL:
            s.light(0, DIRECTIONAL, diffuse=(0.6, 0.6, 0.6, 1), specular=(1, 1, 1, 1),
                    direction=(-0.3, 0.3, 1))
        else:
            s.light(0, POINT, diffuse=(0.6, 0.6, 0.6, 1), specular=(1, 1, 1, 1), position=(0.3, 0.3, -0.4),
                    range_=50, attenuation=(0.5, 0.5, 0))
        s.enable(0)
        draw_grid(s, 16, normals="dome")
        s.dump(label)
    s.clear(0xFF000020)
    s.rs(RS_SPECULARENABLE, 0)
    draw_grid(s, 16, normals="dome")
    s.dump("disabled")
    return s


@scene
def material_source() -> SceneScript:
    """D3DRS_*MATERIALSOURCE with vertex colours, COLORVERTEX off, sources naming absent vertex colours."""
    s = SceneScript(96, 96)
    s.rs(RS_SPECULARENABLE, 1)
    s.rs(RS_AMBIENT, 0xFF404040)
    s.mat((0.2, 0.4, 0.9, 0.5), (0.5, 0.2, 0.2, 1), (0.2, 0.8, 0.2, 1), (0.05, 0.1, 0.0, 1), 8.0)
    s.light(0, DIRECTIONAL, diffuse=(0.8, 0.8, 0.8, 1), specular=(0.7, 0.7, 0.7, 1),
            ambient=(0.2, 0.2, 0.2, 1), direction=(0.3, -0.3, 1))
    s.enable(0)

    def draw(diffuse: bool = True, specular: bool = True) -> None:
        draw_grid(s, 12, normals="dome",
                  diffuse=(lambda p: gradient_colors(p, alpha=0.5)) if diffuse else None,
                  specular=(lambda p: gradient_colors(p, swap=True)) if specular else None)

    def sources(d: int, sp: int, a: int, e: int) -> None:
        s.rs(RS_DIFFUSEMATERIALSOURCE, d)
        s.rs(RS_SPECULARMATERIALSOURCE, sp)
        s.rs(RS_AMBIENTMATERIALSOURCE, a)
        s.rs(RS_EMISSIVEMATERIALSOURCE, e)

    cases = (
        ("defaults", (MCS_COLOR1, MCS_COLOR2, MCS_MATERIAL, MCS_MATERIAL), True, True, True),
        ("all_material", (MCS_MATERIAL, MCS_MATERIAL, MCS_MATERIAL, MCS_MATERIAL), True, True, True),
        ("ambient_color1", (MCS_MATERIAL, MCS_MATERIAL, MCS_COLOR1, MCS_MATERIAL), True, True, True),
        ("emissive_color2", (MCS_MATERIAL, MCS_MATERIAL, MCS_MATERIAL, MCS_COLOR2), True, True, True),
        ("specular_color1", (MCS_COLOR2, MCS_COLOR1, MCS_MATERIAL, MCS_MATERIAL), True, True, True),
        ("colorvertex_off", (MCS_COLOR1, MCS_COLOR2, MCS_COLOR1, MCS_COLOR2), False, True, True),
        ("no_specular_in_fvf", (MCS_COLOR2, MCS_COLOR2, MCS_COLOR2, MCS_COLOR2), True, True, False),
        ("no_colors_in_fvf", (MCS_COLOR1, MCS_COLOR2, MCS_COLOR1, MCS_COLOR1), True, False, False),
    )
    for label, srcs, colorvertex, has_diffuse, has_specular in cases:
        s.clear(0xFF000000)
        sources(*srcs)
        s.rs(RS_COLORVERTEX, int(colorvertex))
        draw(has_diffuse, has_specular)
        s.dump(label)
    return s


@scene
def unlit() -> SceneScript:
    """Lighting off: vertex colours pass through, no diffuse is white, SPECULARENABLE adds vertex specular."""
    s = SceneScript(64, 64)
    s.rs(RS_LIGHTING, 0)
    s.mat((0.1, 0.2, 0.3, 1))
    cases = (
        ("diffuse", True, False, 0),
        ("no_diffuse", False, False, 0),
        ("specular_enabled", True, True, 1),
        ("specular_disabled", True, True, 0),
        ("specular_only", False, True, 1),
    )
    for label, has_diffuse, has_specular, spec_enable in cases:
        s.clear(0xFF000000)
        s.rs(RS_SPECULARENABLE, spec_enable)
        draw_grid(s, 8, normals=None,
                  diffuse=(lambda p: gradient_colors(p, scale=0.75)) if has_diffuse else None,
                  specular=(lambda p: gradient_colors(p, swap=True, scale=0.5)) if has_specular else None)
        s.dump(label)
    return s


@scene
def ambient_emissive() -> SceneScript:
    """Global ambient, emissive, per-light ambient attenuated by distance, range and spot cone."""
    s = SceneScript(64, 64)
    s.mat((1, 1, 1, 1), (0.8, 0.6, 1.0, 1), BLACK, BLACK, 0)
    s.clear(0xFF000000)
    s.rs(RS_AMBIENT, 0xFF336699)
    draw_grid(s, 8)
    s.dump("global")
    s.clear(0xFF000000)
    s.mat((1, 1, 1, 1), (0.8, 0.6, 1.0, 1), BLACK, (0.2, 0.1, 0.0, 1), 0)
    draw_grid(s, 8)
    s.dump("emissive")
    s.clear(0xFF000000)
    s.rs(RS_AMBIENT, 0)
    s.mat(BLACK, (1, 1, 1, 1), BLACK, BLACK, 0)
    s.light(0, POINT, ambient=(1.0, 0.8, 0.6, 1), position=(0.4, 0.3, 0.2), range_=100,
            attenuation=(0.2, 1.0, 1.0))
    s.enable(0)
    draw_grid(s, 16)
    s.dump("point_ambient")
    s.clear(0xFF000000)
    s.light(0, SPOT, ambient=(0.6, 1.0, 0.6, 1), position=(0, 0, -0.2), direction=(0.2, 0, 1), range_=100,
            falloff=1, attenuation=(1, 0, 0), theta=0.6, phi=1.5)
    draw_grid(s, 16)
    s.dump("spot_ambient")
    s.clear(0xFF000000)
    s.light(0, DIRECTIONAL, ambient=(0.3, 0.5, 0.7, 1), direction=(0, 0, 1))
    s.rs(RS_AMBIENT, 0xFF202020)
    draw_grid(s, 8)
    s.dump("directional_ambient")
    return s


@scene
def negative_light() -> SceneScript:
    """Negative light colours subtract before the final clamp."""
    s = SceneScript(64, 64)
    s.mat((1, 1, 1, 1), (1, 1, 1, 1), BLACK, BLACK, 0)
    s.rs(RS_AMBIENT, 0xFF404040)
    s.clear(0xFF000000)
    s.light(0, DIRECTIONAL, diffuse=(1.0, 1.0, 1.0, 1), direction=(0.5, 0, 1))
    s.light(1, DIRECTIONAL, diffuse=(-0.7, -0.2, 0.0, 1), direction=(-0.5, 0.3, 1))
    s.enable(0)
    s.enable(1)
    draw_grid(s, 12, normals="dome")
    s.dump("diffuse")
    s.clear(0xFF000000)
    s.light(2, POINT, ambient=(-0.2, -0.1, -0.25, 1), position=(0, 0, 0), range_=100, attenuation=(1, 0, 0))
    s.enable(2)
    draw_grid(s, 12, normals="dome")
    s.dump("ambient")
    return s


@scene
def default_light() -> SceneScript:
    """LightEnable on indices never set installs a white directional light along +z."""
    s = SceneScript(64, 64)
    s.mat((0.9, 0.7, 0.3, 1), (1, 1, 1, 1), BLACK, BLACK, 0)
    s.clear(0xFF000000)
    s.enable(7)
    draw_grid(s, 12, normals="dome")
    s.dump("index7")
    s.clear(0xFF000000)
    s.enable(7, False)
    s.enable(123456)
    s.rs(RS_AMBIENT, 0xFF202020)
    draw_grid(s, 12, normals="dome")
    s.dump("index123456")
    return s


@scene
def many_lights() -> SceneScript:
    """Nine enabled lights: only eight light a vertex; the ninth LightEnable succeeds and is ignored."""
    s = SceneScript(64, 64)
    s.mat((1, 1, 1, 1), BLACK, BLACK, BLACK, 0)
    for i in range(8):
        s.light(i, DIRECTIONAL, diffuse=(0.1, 0.05 * i, 0.0, 1), direction=(0, 0, 1))
    s.light(8, DIRECTIONAL, diffuse=(0.0, 0.0, 1.0, 1), direction=(0, 0, 1))
    s.clear(0xFF000000)
    for i in range(9):
        s.enable(i)
    draw_grid(s, 4)
    s.dump("nine")
    s.clear(0xFF000000)
    s.enable(0, False)
    draw_grid(s, 4)
    s.dump("first_disabled")
    s.clear(0xFF000000)
    s.enable(8)  # enabled already, but without a slot: this LightEnable takes the free one
    draw_grid(s, 4)
    s.dump("enabled_again")
    s.clear(0xFF000000)
    s.enable(0)  # all eight slots taken again: light 0 is now the one left out
    draw_grid(s, 4)
    s.dump("first_reenabled")
    return s


@scene
def normalize_normals() -> SceneScript:
    """A scaled world matrix scales normals (inverse transpose) unless NORMALIZENORMALS; long normals."""
    s = SceneScript(64, 64)
    s.mat((1, 1, 1, 1), BLACK, (1, 1, 1, 1), BLACK, 12)
    s.rs(RS_SPECULARENABLE, 1)
    dim = dict(diffuse=(0.35, 0.3, 0.25, 1), specular=(0.4, 0.4, 0.4, 1))
    s.light(0, DIRECTIONAL, direction=(0.3, -0.3, 1), **dim)
    s.enable(0)
    for label, world, normalize in (
        ("shrunk_off", D3DXMatrixScaling(0.6, 0.6, 0.6), 0),
        ("shrunk_on", D3DXMatrixScaling(0.6, 0.6, 0.6), 1),
        ("grown_off", D3DXMatrixScaling(1.8, 1.8, 1.8), 0),
        ("nonuniform_off", D3DXMatrixScaling(0.9, 0.4, 1.0), 0),
        ("nonuniform_on", D3DXMatrixScaling(0.9, 0.4, 1.0), 1),
    ):
        s.clear(0xFF000000)
        s.xform(TS_WORLD, matrix(world))
        s.rs(RS_NORMALIZENORMALS, normalize)
        draw_grid(s, 12, normals="dome")
        s.dump(label)
    s.clear(0xFF000000)
    s.rs(RS_NORMALIZENORMALS, 0)
    s.xform(TS_WORLD, matrix(D3DXMatrixScaling(1.0, 0.7, 0.0)))  # singular: normals by the matrix itself
    s.light(0, DIRECTIONAL, direction=(-1, 0.5, 0.3), **dim)
    draw_grid(s, 12, normals="dome")
    s.dump("singular_world")
    s.xform(TS_WORLD, np.eye(4))
    for label, normalize in (("long_normals_off", 0), ("long_normals_on", 1)):
        s.clear(0xFF000000)
        s.rs(RS_NORMALIZENORMALS, normalize)
        points, _ = grid(12)
        draw_grid(s, 12, normals=dome_normals(points) * (0.5 + 1.5 * (points[:, :1] + 1) / 2))
        s.dump(label)
    return s


@scene
def no_normal() -> SceneScript:
    """Lighting on with an FVF without normals: N.L = 0, only emissive and ambient remain."""
    s = SceneScript(64, 64)
    s.rs(RS_AMBIENT, 0xFF303030)
    s.rs(RS_SPECULARENABLE, 1)
    s.mat((1, 1, 1, 1), (0.5, 0.7, 1.0, 1), (1, 1, 1, 1), (0.2, 0.0, 0.1, 1), 4)
    s.light(0, DIRECTIONAL, diffuse=(1, 1, 1, 1), specular=(1, 1, 1, 1), ambient=(0.2, 0.2, 0.2, 1),
            direction=(0, 0, 1))
    s.enable(0)
    s.clear(0xFF000000)
    draw_grid(s, 8, normals=None)
    s.dump("xyz")
    s.clear(0xFF000000)
    s.rs(RS_AMBIENTMATERIALSOURCE, MCS_COLOR1)
    draw_grid(s, 8, normals=None, diffuse=gradient_colors)
    s.dump("xyz_diffuse")
    s.clear(0xFF000000)
    s.rs(RS_AMBIENTMATERIALSOURCE, MCS_MATERIAL)
    draw_grid(s, 8, normals=None, diffuse=gradient_colors, specular=lambda p: gradient_colors(p, swap=True))
    s.dump("xyz_specular")
    s.clear(0xFF000000)
    s.enable(0, False)
    s.rs(RS_EMISSIVEMATERIALSOURCE, MCS_COLOR2)
    draw_grid(s, 8, normals="flat", diffuse=gradient_colors,
              specular=lambda p: gradient_colors(p, swap=True, scale=0.25))
    s.dump("no_lights_specular")
    return s


def _shade_primitives(s: SceneScript) -> None:
    """A triangle list (2 triangles), strip (4) and fan (3), pretransformed, with per-vertex colours."""
    palette = [argb(1, 0, 0), argb(0, 1, 0), argb(0, 0, 1), argb(1, 1, 0), argb(0, 1, 1), argb(1, 0, 1)]
    tri_list = [(4, 4), (44, 4), (4, 28), (48, 6), (60, 30), (20, 30)]
    words, fvf, stride = pack([(x, y, 0.5) for x, y in tri_list], diffuse=palette, rhw=True)
    s.fvf(fvf)
    s.up(PT_TRIANGLELIST, 2, words, stride)
    strip = [(4, 60), (10, 36), (22, 62), (30, 38), (44, 62), (56, 36)]
    words, fvf, stride = pack([(x, y, 0.5) for x, y in strip], diffuse=palette[::-1], rhw=True)
    s.up(PT_TRIANGLESTRIP, 4, words, stride)
    fan = [(46, 50), (62, 40), (62, 62), (40, 63), (32, 44)]
    words, fvf, stride = pack([(x, y, 0.5) for x, y in fan], diffuse=palette[1:], rhw=True)
    s.up(PT_TRIANGLEFAN, 3, words, stride)


@scene
def shade_modes() -> SceneScript:
    """FLAT takes the first vertex of a triangle (list 3i, strip i, fan i+1); GOURAUD, PHONG interpolate."""
    s = SceneScript(64, 64)
    s.rs(RS_CULLMODE, CULL_NONE)
    for label, mode in (("flat", SHADE_FLAT), ("gouraud", SHADE_GOURAUD), ("phong", SHADE_PHONG)):
        s.clear(0xFF000000)
        s.rs(RS_SHADEMODE, mode)
        _shade_primitives(s)
        s.dump(label)
    s.clear(0xFF000000)
    s.rs(RS_SHADEMODE, SHADE_FLAT)
    s.rs(RS_SPECULARENABLE, 1)
    s.mat((0.8, 0.8, 0.8, 1), BLACK, (1, 1, 1, 1), BLACK, 10)
    s.light(0, DIRECTIONAL, diffuse=(1, 1, 1, 1), specular=(1, 1, 1, 1), direction=(-0.3, 0.4, 1))
    s.enable(0)
    draw_grid(s, 6, normals="dome")
    s.dump("flat_lit")
    return s


@scene
def cull_modes() -> SceneScript:
    """CULLMODE NONE / CW / CCW with clockwise and counter-clockwise triangles, pretransformed and not."""
    s = SceneScript(64, 64)
    s.rs(RS_LIGHTING, 0)
    cw = [(4, 4), (28, 4), (4, 28)]  # clockwise on screen (y down)
    ccw = [(36, 4), (36, 28), (60, 4)]
    words_cw, fvf, stride = pack([(x, y, 0.5) for x, y in cw], diffuse=[argb(1, 0, 0)] * 3, rhw=True)
    words_ccw, _, _ = pack([(x, y, 0.5) for x, y in ccw], diffuse=[argb(0, 1, 0)] * 3, rhw=True)
    world_cw = [(-0.9, -0.1, 0.5), (-0.9, -0.9, 0.5), (-0.1, -0.9, 0.5)]  # y up: clockwise once flipped
    world_ccw = [(0.1, -0.1, 0.5), (0.9, -0.9, 0.5), (0.1, -0.9, 0.5)]
    words_wcw, fvf_xyz, stride_xyz = pack(world_cw, diffuse=[argb(1, 1, 0)] * 3)
    words_wccw, _, _ = pack(world_ccw, diffuse=[argb(0, 1, 1)] * 3)
    for label, mode in (("none", CULL_NONE), ("cw", CULL_CW), ("ccw", CULL_CCW)):
        s.clear(0xFF000000)
        s.rs(RS_CULLMODE, mode)
        s.fvf(fvf)
        s.up(PT_TRIANGLELIST, 1, words_cw, stride)
        s.up(PT_TRIANGLELIST, 1, words_ccw, stride)
        s.fvf(fvf_xyz)
        s.up(PT_TRIANGLELIST, 1, words_wcw, stride_xyz)
        s.up(PT_TRIANGLELIST, 1, words_wccw, stride_xyz)
        s.dump(label)
    return s


@scene
def fill_modes() -> SceneScript:
    """FILLMODE POINT / WIREFRAME / SOLID on triangles, and point and line primitives."""
    s = SceneScript(64, 64)
    s.rs(RS_LIGHTING, 0)
    s.rs(RS_CULLMODE, CULL_NONE)
    tris = [(5, 5), (40, 8), (10, 40), (40, 20), (60, 58), (22, 50)]
    colors = [argb(1, 1, 1)] * 3 + [argb(1, 0.5, 0)] * 3
    words, fvf, stride = pack([(x, y, 0.5) for x, y in tris], diffuse=colors, rhw=True)
    points, indices = grid(3, -0.9, -0.1, 0.1, 0.9)
    gw, gfvf, gstride = pack(np.column_stack([points, np.full(len(points), 0.5)]),
                             diffuse=[argb(0, 1, 1)] * len(points))
    for label, mode in (("point", FILL_POINT), ("wireframe", FILL_WIREFRAME), ("solid", FILL_SOLID)):
        s.clear(0xFF000000)
        s.rs(RS_FILLMODE, mode)
        s.fvf(fvf)
        s.up(PT_TRIANGLELIST, 2, words, stride)
        s.fvf(gfvf)
        s.upi(PT_TRIANGLELIST, len(indices) // 3, indices, gw, gstride)
        s.dump(label)
    s.clear(0xFF000000)
    s.rs(RS_FILLMODE, FILL_SOLID)
    pts = [(3 + 4 * i, 60 - 3 * i, 0.5) for i in range(12)]
    words, fvf, stride = pack(pts, diffuse=[argb(1, 1, 0)] * len(pts), rhw=True)
    s.fvf(fvf)
    s.up(PT_POINTLIST, len(pts), words, stride)
    lines = [(2, 2), (60, 10), (5, 20), (30, 50), (40, 40), (62, 62)]
    words, fvf, stride = pack([(x, y, 0.5) for x, y in lines], diffuse=[argb(1, 0, 1)] * 6, rhw=True)
    s.up(PT_LINELIST, 3, words, stride)
    strip = [(10.5, 60.5), (20.5, 30.5), (50.5, 25.5), (58.5, 50.5)]
    words, fvf, stride = pack([(x, y, 0.5) for x, y in strip], diffuse=[argb(0, 1, 0)] * 4, rhw=True)
    s.up(PT_LINESTRIP, 3, words, stride)
    s.dump("points_lines")
    return s


@scene
def pixel_centres() -> SceneScript:
    """D3D9 pixel centres are integers: a quad from 10.5 to 20.5 covers pixels 11..20; top-left fill rule."""
    s = SceneScript(64, 64)
    s.rs(RS_LIGHTING, 0)
    s.rs(RS_CULLMODE, CULL_NONE)
    s.clear(0xFF000000)

    def quad(x0: float, y0: float, x1: float, y1: float, color: int) -> None:
        words, fvf, stride = pack([(x0, y0, 0.5), (x1, y0, 0.5), (x0, y1, 0.5), (x1, y1, 0.5)],
                                  diffuse=[color] * 4, rhw=True)
        s.fvf(fvf)
        s.up(PT_TRIANGLESTRIP, 2, words, stride)

    quad(10.5, 10.5, 20.5, 20.5, argb(1, 1, 1))
    quad(30, 10, 40, 20, argb(1, 0, 0))
    quad(44.25, 10.75, 52.75, 19.25, argb(0, 1, 0))
    # Four quads sharing edges at a pixel centre: each pixel is drawn by exactly one (top-left rule).
    quad(10, 30, 20, 40, argb(1, 0, 0))
    quad(20, 30, 30, 40, argb(0, 1, 0))
    quad(10, 40, 20, 50, argb(0, 0, 1))
    quad(20, 40, 30, 50, argb(1, 1, 0))
    # Triangles sharing a diagonal edge.
    words, fvf, stride = pack([(36, 30, 0.5), (60, 30, 0.5), (36, 54, 0.5), (60, 54, 0.5)],
                              diffuse=[argb(0, 1, 1), argb(0, 1, 1), argb(0, 1, 1), argb(1, 0, 1)], rhw=True)
    s.rs(RS_SHADEMODE, SHADE_FLAT)
    s.up(PT_TRIANGLESTRIP, 2, words, stride)
    s.rs(RS_SHADEMODE, SHADE_GOURAUD)
    # A transformed quad through identity matrices: clip [-0.5, 0.5] covers screen 16..48 minus half a pixel.
    words, fvf, stride = pack([(-0.5, -0.75, 0.5), (-0.5, -0.6, 0.5), (0.5, -0.75, 0.5), (0.5, -0.6, 0.5)],
                              diffuse=[argb(1, 0.5, 0)] * 4)
    s.fvf(fvf)
    s.up(PT_TRIANGLESTRIP, 2, words, stride)
    s.dump("quads")
    return s


@scene
def blend_and_masks() -> SceneScript:
    """Alpha blending (factors and ops), separate alpha off, alpha test, and COLORWRITEENABLE."""
    s = SceneScript(64, 64)
    s.rs(RS_LIGHTING, 0)
    s.rs(RS_CULLMODE, CULL_NONE)

    def quad(x0: float, y0: float, x1: float, y1: float, colors: Sequence[int]) -> None:
        words, fvf, stride = pack([(x0, y0, 0.5), (x1, y0, 0.5), (x0, y1, 0.5), (x1, y1, 0.5)],
                                  diffuse=list(colors), rhw=True)
        s.fvf(fvf)
        s.up(PT_TRIANGLESTRIP, 2, words, stride)

    def background() -> None:
        s.clear(0xFF204080)
        quad(0, 0, 64, 32, [argb(0.9, 0.1, 0.1)] * 4)

    # SRCALPHA / INVSRCALPHA with an alpha gradient, then ONE / ONE (additive), then REVSUBTRACT
    for name, src, dst, op in (("alpha", 5, 6, 1), ("additive", 2, 2, 1), ("revsubtract", 2, 2, 3),
                               ("destcolor", 9, 1, 1)):
        background()
        s.rs(27, 1)  # D3DRS_ALPHABLENDENABLE
        s.rs(19, src)
        s.rs(20, dst)
        s.rs(171, op)
        quad(8, 8, 56, 56, [argb(0.2, 0.9, 0.3, 0.0), argb(0.2, 0.9, 0.3, 1.0), argb(0.2, 0.9, 0.3, 0.25),
                            argb(0.2, 0.9, 0.3, 0.75)])
        s.rs(27, 0)
        s.rs(171, 1)
        s.dump(name)
    # alpha test: GREATER than 0x80 keeps the right half of an alpha ramp
    background()
    s.rs(15, 1)  # D3DRS_ALPHATESTENABLE
    s.rs(24, 0x80)  # D3DRS_ALPHAREF
    s.rs(25, 5)  # D3DCMP_GREATER
    quad(8, 8, 56, 56, [argb(1, 1, 0, 0.0), argb(1, 1, 0, 1.0), argb(1, 1, 0, 0.0), argb(1, 1, 0, 1.0)])
    s.rs(15, 0)
    s.dump("alpha_test")
    # COLORWRITEENABLE: red and blue only
    background()
    s.rs(168, 1 | 4)
    quad(8, 8, 56, 56, [argb(1, 1, 1)] * 4)
    s.rs(168, 0xF)
    s.dump("color_write")
    return s


@scene
def zbuffer() -> SceneScript:
    """ZENABLE, ZWRITEENABLE and ZFUNC with two intersecting triangles and a coplanar redraw."""
    s = SceneScript(64, 64)
    s.rs(RS_LIGHTING, 0)
    s.rs(RS_CULLMODE, CULL_NONE)
    a = pack([(4, 8, 0.2), (60, 8, 0.8), (4, 56, 0.2), (60, 56, 0.8)], diffuse=[argb(1, 0, 0)] * 4, rhw=True)
    b = pack([(4, 4, 0.8), (60, 4, 0.2), (32, 60, 0.5)], diffuse=[argb(0, 1, 0)] * 3, rhw=True)
    c = pack([(4, 8, 0.2), (60, 8, 0.8), (4, 56, 0.2), (60, 56, 0.8)], diffuse=[argb(0, 0, 1)] * 4, rhw=True)

    def draw_ab() -> None:
        s.fvf(a[1])
        s.up(PT_TRIANGLESTRIP, 2, a[0], a[2])
        s.up(PT_TRIANGLELIST, 1, b[0], b[2])

    cases = (
        ("lessequal", 1, 1, "lessequal"),
        ("disabled", 0, 1, "lessequal"),
        ("less", 1, 1, "less"),
        ("greater", 1, 1, "greater"),
        ("always", 1, 1, "always"),
        ("never", 1, 1, "never"),
        ("notequal", 1, 1, "notequal"),
        ("zwrite_off", 1, 0, "lessequal"),
    )
    for label, zenable, zwrite, func in cases:
        s.rs(RS_ZENABLE, 1)
        s.rs(RS_ZWRITEENABLE, 1)
        s.rs(RS_ZFUNC, CMP["lessequal"])
        s.clear(0xFF000000, 0.6 if func == "greater" else 1.0)
        s.rs(RS_ZENABLE, zenable)
        s.rs(RS_ZWRITEENABLE, zwrite)
        s.rs(RS_ZFUNC, CMP[func])
        draw_ab()
        s.dump(label)
    # Coplanar redraw: EQUAL passes everywhere the first draw wrote, LESS nowhere.
    redraws = (("equal_redraw", "equal"), ("less_redraw", "less"), ("greaterequal_redraw", "greaterequal"))
    for label, func in redraws:
        s.rs(RS_ZENABLE, 1)
        s.rs(RS_ZWRITEENABLE, 1)
        s.rs(RS_ZFUNC, CMP["lessequal"])
        s.clear(0xFF000000)
        draw_ab()
        s.rs(RS_ZFUNC, CMP[func])
        s.up(PT_TRIANGLESTRIP, 2, c[0], c[2])
        s.dump(label)
    return s


def _ground(s: SceneScript, n: int = 16, lit: bool = False) -> None:
    """A ground plane y = 0 receding from the camera (x -6..6, z -2..22), coloured per vertex."""
    points, indices = grid(n, -6, 6, -2, 22)
    positions = np.column_stack([points[:, 0], np.zeros(len(points)), points[:, 1]])
    normals = np.tile([0.0, 1.0, 0.0], (len(points), 1)) if lit else None
    # A light ground with a little variation, so the fog colour shows.
    colors = gradient_colors(points, scale=0.3) + argb(0.6, 0.5, 0.1, 0.0)
    words, fvf, stride = pack(positions, normals, colors)
    s.fvf(fvf)
    s.upi(PT_TRIANGLELIST, len(indices) // 3, indices, words, stride)


def _fog_camera(s: SceneScript) -> None:
    perspective(s, eye=(0, 2.0, -4.0), at=(0, 0, 6), near=0.5, far=40)


@scene
def fog_vertex() -> SceneScript:
    """Vertex fog LINEAR / EXP / EXP2 from view-space depth, and RANGEFOGENABLE (distance)."""
    s = SceneScript(96, 96)
    _fog_camera(s)
    s.rs(RS_LIGHTING, 0)
    s.rs(RS_CULLMODE, CULL_NONE)
    s.rs(RS_FOGENABLE, 1)
    s.rs(RS_FOGCOLOR, 0xFF3050C0)
    # D3D9 interpolates per-vertex fog factors, Wine evaluates the formula per pixel: the two differ
    # where a triangle crosses FOGSTART or FOGEND, so every vertex lies between them here.
    s.rs_float(RS_FOGSTART, 1.0)
    s.rs_float(RS_FOGEND, 30.0)
    for label, mode, density, rangefog in (
        ("linear", FOG_LINEAR, 0.0, 0),
        ("linear_range", FOG_LINEAR, 0.0, 1),
        ("exp", FOG_EXP, 0.12, 0),
        ("exp2", FOG_EXP2, 0.09, 0),
        ("exp2_range", FOG_EXP2, 0.09, 1),
    ):
        s.clear(0xFF000000)
        s.rs(RS_FOGVERTEXMODE, mode)
        s.rs(RS_RANGEFOGENABLE, rangefog)
        if density:
            s.rs_float(RS_FOGDENSITY, density)
        _ground(s)
        s.dump(label)
    s.clear(0xFF000000)
    s.rs(RS_FOGVERTEXMODE, FOG_LINEAR)
    s.rs(RS_RANGEFOGENABLE, 0)
    s.rs(RS_SHADEMODE, SHADE_FLAT)  # the colours are flat, the fog factor is still interpolated
    _ground(s)
    s.dump("linear_flat")
    s.rs(RS_SHADEMODE, SHADE_GOURAUD)
    s.clear(0xFF000000)
    s.rs(RS_LIGHTING, 1)
    s.mat((0.9, 0.9, 0.9, 1), (0.3, 0.3, 0.3, 1), BLACK, BLACK, 0)
    s.rs(RS_AMBIENT, 0xFF303030)
    s.light(0, DIRECTIONAL, diffuse=(1, 0.9, 0.8, 1), direction=(0.3, -1, 0.5))
    s.enable(0)
    _ground(s, lit=True)
    s.dump("linear_lit")
    return s


@scene
def fog_table() -> SceneScript:
    """Table (pixel) fog LINEAR / EXP / EXP2: eye depth w with a perspective projection, z with ortho."""
    s = SceneScript(96, 96)
    s.rs(RS_LIGHTING, 0)
    s.rs(RS_CULLMODE, CULL_NONE)
    s.rs(RS_FOGENABLE, 1)
    s.rs(RS_FOGCOLOR, 0xFF30A0C0)
    _fog_camera(s)
    for label, mode, start, end, density in (
        ("linear", FOG_LINEAR, 1.0, 18.0, 0.0),
        ("exp", FOG_EXP, 0.0, 1.0, 0.12),
        ("exp2", FOG_EXP2, 0.0, 1.0, 0.09),
    ):
        s.clear(0xFF000000)
        s.rs(RS_FOGTABLEMODE, mode)
        s.rs_float(RS_FOGSTART, start)
        s.rs_float(RS_FOGEND, end)
        s.rs_float(RS_FOGDENSITY, density or 1.0)
        _ground(s)
        s.dump(label)
    # Orthographic: the projection's fourth column is (0, 0, 0, 1), so table fog takes z in [0, 1].
    s.xform(TS_PROJECTION, matrix(D3DXMatrixOrthoLH(14, 14, 0.5, 30)))
    for label, mode, start, end, density in (
        ("ortho_linear", FOG_LINEAR, 0.1, 0.7, 0.0),
        ("ortho_exp", FOG_EXP, 0.0, 1.0, 2.0),
        ("ortho_exp2", FOG_EXP2, 0.0, 1.0, 2.0),
    ):
        s.clear(0xFF000000)
        s.rs(RS_FOGTABLEMODE, mode)
        s.rs_float(RS_FOGSTART, start)
        s.rs_float(RS_FOGEND, end)
        s.rs_float(RS_FOGDENSITY, density or 1.0)
        _ground(s)
        s.dump(label)
    s.clear(0xFF000000)
    s.rs(RS_FOGTABLEMODE, FOG_LINEAR)
    s.rs(RS_FOGVERTEXMODE, FOG_EXP)
    s.rs_float(RS_FOGSTART, 0.1)
    s.rs_float(RS_FOGEND, 0.7)
    _ground(s)
    s.dump("table_over_vertex")
    # Not captured: table fog on pretransformed vertices, where Wine takes z and Windows w (DXVK,
    # verified on Windows); d3d9emu follows Windows.
    return s


@scene
def fog_specular_alpha() -> SceneScript:
    """Fog on with both fog modes NONE: the factor is the specular alpha; without a specular colour."""
    s = SceneScript(64, 64)
    s.rs(RS_LIGHTING, 0)
    s.rs(RS_FOGENABLE, 1)
    s.rs(RS_FOGCOLOR, 0xFFFF8000)
    for label, has_specular, spec_enable in (("specular", True, 0), ("specular_enabled", True, 1),
                                             ("no_specular", False, 0)):
        s.clear(0xFF000000)
        s.rs(RS_SPECULARENABLE, spec_enable)
        draw_grid(s, 8, normals=None, diffuse=lambda p: gradient_colors(p, scale=0.6),
                  specular=(lambda p: gradient_colors(p, alpha=(p[:, 0] + 1) / 2, scale=0.15))
                  if has_specular else None)
        s.dump(label)
    s.clear(0xFF000000)
    s.rs(RS_SPECULARENABLE, 0)
    s.rs(RS_SHADEMODE, SHADE_FLAT)
    draw_grid(s, 4, normals=None, diffuse=lambda p: gradient_colors(p, scale=0.6),
              specular=lambda p: gradient_colors(p, alpha=(p[:, 0] + 1) / 2, scale=0.15))
    s.dump("flat")
    s.rs(RS_SHADEMODE, SHADE_GOURAUD)
    s.clear(0xFF000000)
    s.rs(RS_FOGVERTEXMODE, FOG_LINEAR)  # vertex fog on pretransformed vertices: specular alpha too
    alphas = [0.0, 1.0, 0.5, 1.0]
    words, fvf, stride = pack([(8, 8, 0.5), (56, 8, 0.5), (8, 56, 0.5), (56, 56, 0.5)],
                              diffuse=[argb(0, 0, 1)] * 4, specular=[argb(0, 0, 0, a) for a in alphas],
                              rhw=True)
    s.fvf(fvf)
    s.rs(RS_CULLMODE, CULL_NONE)
    s.up(PT_TRIANGLESTRIP, 2, words, stride)
    s.dump("pretransformed")
    s.clear(0xFF000000)
    s.rs(RS_FOGVERTEXMODE, FOG_NONE)
    s.rs(RS_LIGHTING, 1)
    s.rs(RS_SPECULARENABLE, 1)
    s.mat((0.2, 0.8, 0.2, 1), BLACK, (0.5, 0.5, 0.5, 0.5), BLACK, 5)
    s.light(0, DIRECTIONAL, diffuse=(1, 1, 1, 1), specular=(1, 1, 1, 1), direction=(0, 0, 1))
    s.enable(0)
    draw_grid(s, 8, normals="dome")
    s.dump("lit_material_specular_alpha")
    return s


@scene
def fog_start_equals_end() -> SceneScript:
    """LINEAR fog with FOGSTART == FOGEND, vertex and table."""
    s = SceneScript(64, 64)
    _fog_camera(s)
    s.rs(RS_LIGHTING, 0)
    s.rs(RS_CULLMODE, CULL_NONE)
    s.rs(RS_FOGENABLE, 1)
    s.rs(RS_FOGCOLOR, 0xFF80A0FF)
    s.rs_float(RS_FOGSTART, 8.0)
    s.rs_float(RS_FOGEND, 8.0)
    s.clear(0xFF000000)
    s.rs(RS_FOGVERTEXMODE, FOG_LINEAR)
    _ground(s)
    s.dump("vertex")
    s.clear(0xFF000000)
    s.rs(RS_FOGVERTEXMODE, FOG_NONE)
    s.rs(RS_FOGTABLEMODE, FOG_LINEAR)
    _ground(s)
    s.dump("table")
    return s


@scene
def d3dx_shapes() -> SceneScript:
    """D3DXCreateBox / Sphere / Cylinder / Torus, lit with specular, from a perspective camera."""
    s = SceneScript(96, 96)
    perspective(s, eye=(2.2, 2.6, -3.8), near=1.0, far=20)
    s.rs(RS_SPECULARENABLE, 1)
    s.rs(RS_AMBIENT, 0xFF202020)
    s.mat((0.8, 0.5, 0.2, 1), (0.8, 0.5, 0.2, 1), (0.9, 0.9, 0.9, 1), BLACK, 16)
    s.light(0, DIRECTIONAL, diffuse=(1, 1, 1, 1), specular=(1, 1, 1, 1), ambient=(0.1, 0.1, 0.1, 1),
            direction=(-0.4, -1.0, 0.7))
    s.light(1, POINT, diffuse=(0.3, 0.4, 0.9, 1), specular=(0.5, 0.5, 0.5, 1), position=(-2.5, 0.5, -1.5),
            range_=50, attenuation=(1, 0.1, 0))
    s.enable(0)
    s.enable(1)
    for label, args, world in (
        ("box", ("box", 1.6, 1.2, 1.4), D3DXMatrixRotationY(0.4)),
        ("sphere", ("sphere", 1.1, 24, 16), D3DXMatrixRotationY(0.0)),
        ("cylinder", ("cylinder", 0.8, 0.5, 2.0, 20, 4), D3DXMatrixRotationX(1.2)),
        ("torus", ("torus", 0.35, 1.0, 16, 24), D3DXMatrixRotationX(-0.9)),
    ):
        s.clear(0xFF102030)
        s.xform(TS_WORLD, matrix(world))
        s.shape(*args)
        s.drawsubset(0)
        s.dump(label)
    s.clear(0xFF102030)
    s.rs(RS_SHADEMODE, SHADE_FLAT)
    s.shape("sphere", 1.1, 12, 8)
    s.drawsubset(0)
    s.dump("sphere_flat")
    return s


@scene
def validation() -> SceneScript:
    """HRESULTs of calls real D3D9 rejects or accepts: SetLight, SetRenderState, SetFVF, draws."""
    s = SceneScript(32, 32)
    s.clear(0xFF000000)
    white = (1, 1, 1, 1)
    for light_type in (0, 4, 5, 6, 0xFFFFFFFF):
        s.light(0, light_type, diffuse=white, direction=(0, 0, 1), range_=10, attenuation=(1, 0, 0))
    for light_type in (POINT, SPOT, 5):
        for att in ((-1, 0, 0), (0, -0.5, 0), (0, 0, -2)):
            s.light(1, light_type, diffuse=white, direction=(0, 0, 1), range_=10, attenuation=att,
                    theta=0.5, phi=1)
    s.light(1, DIRECTIONAL, diffuse=white, direction=(0, 0, 1), attenuation=(-1, -1, -1))
    s.light(1, 4, diffuse=white, direction=(0, 0, 1), attenuation=(-1, 0, 0))
    s.light(1, POINT, diffuse=white, range_=1e30, attenuation=(1, 0, 0))
    s.light(1, POINT, diffuse=white, range_=-5, attenuation=(1, 0, 0))
    s.light(1, POINT, diffuse=white, range_=0, attenuation=(0, 0, 0))
    s.light(1, DIRECTIONAL, diffuse=white, direction=(0, 0, 0))
    s.light(1, SPOT, diffuse=white, direction=(0, 0, 1), range_=10, attenuation=(1, 0, 0), theta=2, phi=1)
    s.light(1, SPOT, diffuse=white, direction=(0, 0, 1), range_=10, attenuation=(1, 0, 0), theta=-1, phi=4)
    s.light(1, SPOT, diffuse=white, direction=(0, 0, 1), range_=10, attenuation=(1, 0, 0), falloff=-3,
            theta=0.5, phi=1)
    s.enable(0xFFFFFFFF)
    s.enable(77, False)
    for state in (0, 1, 6, 10, 13, 210, 255, 256, 9999, 0xFFFFFFFF):
        s.rs(state, 1)
    for fvf in (0, 0x1, 0x3, 0x4004, 0x10, 0xFFFFFFFF, 0x2):
        s.fvf(fvf)
    tri, fvf, stride = pack([(-1, -1, 0.5), (-1, 1, 0.5), (1, -1, 0.5)], diffuse=[argb(1, 1, 1)] * 3)
    s.rs(RS_LIGHTING, 0)
    s.fvf(fvf)
    s.up(PT_TRIANGLELIST, 0, tri, stride)
    s.upi(PT_TRIANGLELIST, 0, [0, 1, 2], tri, stride)
    for pt in (0, 7, 8):
        s.up(pt, 1, tri, stride)
        s.upi(pt, 1, [0, 1, 2], tri, stride)
    s.dump("after")
    return s


@scene
def odd_fvf_draws() -> SceneScript:
    """Draws after SetFVF with odd values: reserved bit 0 is ignored, no position draws nothing."""
    s = SceneScript(32, 32)
    s.rs(RS_LIGHTING, 0)
    s.rs(RS_CULLMODE, CULL_NONE)
    tri = np.array([[-1, -1, 0.5, 0, 0, -1], [-1, 1, 0.5, 0, 0, -1], [1, -1, 0.5, 0, 0, -1]], np.float32)
    for label, fvf in (("reserved_bit", 0x3), ("no_position", 0x10), ("bit0_only", 0x1), ("xyzb1", 0x6)):
        s.clear(0xFF000040)
        s.fvf(fvf)
        s.up(PT_TRIANGLELIST, 1, tri, 24)
        s.dump(label)
    return s


def _tut04_frame(s: SceneScript, t: float) -> None:
    """Tutorial 4 "Lights" of the DirectX SDK at time t (ms)."""
    s.clear(0xFF0000FF)
    s.xform(TS_WORLD, matrix(D3DXMatrixRotationX(t / 500.0)))
    direction = D3DXVec3Normalize(D3DXVECTOR3(math.cos(t / 350.0), 1.0, math.sin(t / 350.0)))
    s.light(0, DIRECTIONAL, diffuse=(1, 1, 1, 1), direction=(direction.x, direction.y, direction.z),
            range_=1000)
    s.enable(0)
    s.rs(RS_LIGHTING, 1)
    s.rs(RS_AMBIENT, 0x00202020)
    s.fvf(FVF_XYZ | FVF_NORMAL)
    s.up(PT_TRIANGLESTRIP, 2 * 50 - 2, _TUT04_CYLINDER, 24)


def _tut04_cylinder() -> np.ndarray:
    vertices = np.zeros((100, 6), np.float32)
    for i in range(50):
        theta = np.float32(2 * D3DX_PI * i) / np.float32(50 - 1)
        sin, cos = np.float32(math.sin(theta)), np.float32(math.cos(theta))
        vertices[2 * i] = (sin, -1.0, cos, sin, 0.0, cos)
        vertices[2 * i + 1] = (sin, 1.0, cos, sin, 0.0, cos)
    return vertices


_TUT04_CYLINDER = _tut04_cylinder()
TUT04_TIMES = (0, 1000, 2500, 6000)


def _tut04_setup(s: SceneScript) -> None:
    s.rs(RS_CULLMODE, CULL_NONE)
    s.rs(RS_ZENABLE, 1)
    s.mat((1, 1, 0, 1), (1, 1, 0, 1))
    view = D3DXMatrixLookAtLH(D3DXVECTOR3(0, 3, -5), D3DXVECTOR3(0, 0, 0), D3DXVECTOR3(0, 1, 0))
    s.xform(TS_VIEW, matrix(view))
    s.xform(TS_PROJECTION, matrix(D3DXMatrixPerspectiveFovLH(D3DX_PI / 4, 1.0, 1.0, 100.0)))


@scene
def tut04() -> SceneScript:
    """The SDK's Tutorial 4 "Lights" at t = 0, 1000, 2500 and 6000 ms (160 x 160)."""
    s = SceneScript(160, 160)
    _tut04_setup(s)
    for t in TUT04_TIMES:
        _tut04_frame(s, t)
        s.dump(f"t{t:04d}")
    return s


@scene
def tut04_300() -> SceneScript:
    """Tutorial 4 at the SDK's window size, 300 x 300, t = 0."""
    s = SceneScript(300, 300)
    _tut04_setup(s)
    _tut04_frame(s, 0)
    s.dump("t0000")
    return s


def _lecture_sample() -> object:
    samples = HERE.parent.parent / "samples"
    sys.path.insert(0, str(samples))
    try:
        import lecture_exercise  # noqa: PLC0415
    finally:
        sys.path.remove(str(samples))
    return lecture_exercise


@scene
def lecture_exercise() -> SceneScript:
    """The lecture's exercise as samples/lecture_exercise.py sets it up: red cube, yellow and white lights."""
    import d3d9emu.d3dutil as d3d  # noqa: PLC0415

    sample = _lecture_sample()
    s = SceneScript(160, 120)
    direction = D3DXVECTOR3(*sample.YELLOW_DIRECTION)
    lights = (d3d.InitDirectionalLight(direction, d3d.YELLOW),
              d3d.InitPointLight(D3DXVECTOR3(*sample.WHITE_POSITION), d3d.WHITE))
    for index, light in enumerate(lights):
        s.light(index, light.Type, diffuse=_rgba(light.Diffuse), specular=_rgba(light.Specular),
                ambient=_rgba(light.Ambient), position=_xyz(light.Position), direction=_xyz(light.Direction),
                range_=light.Range, falloff=light.Falloff,
                attenuation=(light.Attenuation0, light.Attenuation1, light.Attenuation2),
                theta=light.Theta, phi=light.Phi)
        s.enable(index)
    s.rs(RS_NORMALIZENORMALS, 1)
    s.rs(RS_SPECULARENABLE, 1)
    view = D3DXMatrixLookAtLH(D3DXVECTOR3(*sample.EYE), D3DXVECTOR3(0, 0, 0), D3DXVECTOR3(0, 1, 0))
    s.xform(TS_VIEW, matrix(view))
    s.xform(TS_PROJECTION, matrix(D3DXMatrixPerspectiveFovLH(D3DX_PI * 0.25, 160 / 120, 1.0, 1000.0)))
    s.shape("box", sample.BOX_SIZE, sample.BOX_SIZE, sample.BOX_SIZE)
    red = d3d.RED_MTRL
    lecture_red = ((1, 0, 0, 1), (1, 0, 0, 1), (1, 0, 0, 1), (0, 0, 0, 1), 5.0)  # the lecture's `red`
    for label, t, material in (
        ("t0000", 0.0, (_rgba(red.Diffuse), _rgba(red.Ambient), _rgba(red.Specular), _rgba(red.Emissive),
                        red.Power)),
        ("t0800", 800.0, None),
        ("power5", 0.0, lecture_red),
    ):
        s.xform(TS_WORLD, matrix(D3DXMatrixRotationY(t * sample.SPIN_RADIANS_PER_MS)))
        s.clear(0xFF000000)
        if material is not None:
            s.mat(*material)
        s.drawsubset(0)
        s.dump(label)
    return s


def _rgba(c: object) -> tuple[float, float, float, float]:
    return (c.r, c.g, c.b, c.a)  # type: ignore[attr-defined]


def _xyz(v: object) -> tuple[float, float, float]:
    return (v.x, v.y, v.z)  # type: ignore[attr-defined]


@scene
def transforms() -> SceneScript:
    """World * View * Projection composed with row vectors: a translated, rotated grid under a camera."""
    s = SceneScript(96, 96)
    perspective(s, eye=(1.0, 1.5, -3.5), near=0.5, far=20)
    world = D3DXMatrixMultiply(D3DXMatrixRotationY(0.6), D3DXMatrixTranslation(0.2, -0.1, 0.5))
    s.xform(TS_WORLD, matrix(world))
    s.rs(RS_CULLMODE, CULL_NONE)
    s.rs(RS_SPECULARENABLE, 1)
    s.mat((0.7, 0.7, 0.9, 1), (0.2, 0.2, 0.2, 1), (1, 1, 1, 1), BLACK, 20)
    s.rs(RS_AMBIENT, 0xFF404040)
    s.light(0, POINT, diffuse=(1, 1, 1, 1), specular=(1, 1, 1, 1), position=(0.5, 0.8, -1.0), range_=10,
            attenuation=(0.5, 0.3, 0.1))
    s.enable(0)
    s.clear(0xFF000000)
    draw_grid(s, 16, normals="dome")
    s.dump("lit_grid")
    return s


@scene
def stability_defined() -> SceneScript:
    """Stability catalogue cases D3D9 defines: d == Range, Theta == Phi, Power 0, fog edges, rhw 0."""
    return stability_scene_script(stability_golden_cases()["stability_defined"])


@scene
def stability_nonfinite() -> SceneScript:
    """Stability catalogue cases with NaN and Inf in matrices, vertices, lights, material and fog."""
    return stability_scene_script(stability_golden_cases()["stability_nonfinite"])


# --- capture --------------------------------------------------------------------------------------
def capture(name: str) -> None:
    """Writes the scene's script, plays it on the oracle and stores its images and HRESULTs."""
    text = SCENES[name]().text()
    SCENES_DIR.mkdir(parents=True, exist_ok=True)
    IMAGES_DIR.mkdir(parents=True, exist_ok=True)
    (SCENES_DIR / f"{name}.txt").write_text(text)
    result = run_oracle(text)
    (SCENES_DIR / f"{name}.hr").write_text(result.stdout)
    for old in IMAGES_DIR.glob(f"{name}__*.png"):
        old.unlink()
    for dump, image in result.images.items():
        Image.fromarray(image, "RGB").save(IMAGES_DIR / f"{name}__{dump}.png", optimize=True)
    print(f"{name}: {len(result.calls)} calls, {len(result.images)} images")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("names", nargs="*", help="scenes to capture (default: all)")
    parser.add_argument("--list", action="store_true", help="list the scenes and exit")
    args = parser.parse_args(argv)
    if args.list:
        for name, func in SCENES.items():
            print(f"{name:24} {(func.__doc__ or '').strip().splitlines()[0]}")
        return 0
    unknown = [n for n in args.names if n not in SCENES]
    if unknown:
        parser.error(f"unknown scenes: {', '.join(unknown)} (see --list)")
    for name in args.names or list(SCENES):
        capture(name)
    return 0


if __name__ == "__main__":
    sys.exit(main())
