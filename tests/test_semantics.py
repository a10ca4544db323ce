"""Focused checks of the D3D9 behaviours the golden suite found, with hand-computed expectations.

Each test is named after the behaviour; the oracle scene that shows it on a real D3D9 is named in its
docstring (tests/golden/scenes/). Most draw one large primitive and probe its centre.
"""

from __future__ import annotations

import functools
import math
import struct
import warnings
from pathlib import Path

import numpy as np
import pytest
from helpers import make_device

from d3d9emu import D3D_OK, D3DCOLORVALUE, D3DERR_INVALIDCALL, D3DLIGHT9, D3DTS_PROJECTION, D3DVECTOR
from d3d9emu.device import EmulatorWarning
from d3d9emu.scene import SceneScript, play

GOLDEN = Path(__file__).parent / "golden"
XYZ, XYZRHW, NORMAL, DIFFUSE, SPECULAR = 0x002, 0x004, 0x010, 0x040, 0x080
RS_SHADEMODE, RS_CULLMODE, RS_FOGENABLE, RS_SPECULARENABLE, RS_FOGCOLOR = 9, 22, 28, 29, 34
RS_FOGTABLEMODE, RS_FOGSTART, RS_FOGEND, RS_LIGHTING, RS_FOGVERTEXMODE = 35, 36, 37, 137, 140
RS_EMISSIVEMATERIALSOURCE = 148
POINT, SPOT, DIRECTIONAL = 1, 2, 3
FOG_LINEAR = 3
TRIANGLESTRIP = 5


def _f(x: float) -> int:
    return struct.unpack("<I", struct.pack("<f", x))[0]


def _quad(s: SceneScript, x0: float, y0: float, x1: float, y1: float, z: float = 0.5, *,
          rhw: float | None = None, normal: bool = False, diffuse: int | None = None,
          specular: int | None = None) -> None:
    """A two-triangle strip, in clip space (identity matrices) or pretransformed (``rhw`` given)."""
    fvf = (XYZRHW if rhw is not None else XYZ) | (NORMAL if normal else 0)
    fvf |= (DIFFUSE if diffuse is not None else 0) | (SPECULAR if specular is not None else 0)
    words = []
    for x, y in ((x0, y0), (x0, y1), (x1, y0), (x1, y1)):
        words += [_f(x), _f(y), _f(z)] + ([_f(rhw)] if rhw is not None else [])
        words += [_f(0.0), _f(0.0), _f(-1.0)] if normal else []
        words += [diffuse] if diffuse is not None else []
        words += [specular] if specular is not None else []
    data = np.array(words, dtype=np.uint32)
    s.fvf(fvf)
    s.rs(RS_CULLMODE, 1)
    s.up(TRIANGLESTRIP, 2, data, 4 * (len(words) // 4))


def _render(s: SceneScript, name: str = "out") -> np.ndarray:
    s.dump(name)
    result = play(s.text())
    try:
        assert all(hr == 0 for _, hr in result.calls), result.calls
        return result.images[name]
    finally:
        result.device.Release()


def test_spot_inner_cone_is_tested_first_when_theta_exceeds_phi() -> None:
    """Theta > Phi: inside cos(Theta/2) the spot factor is 1, even outside Phi (scene light_spot)."""
    s = SceneScript(32, 32)
    s.mat(ambient=(1, 1, 1, 1))
    # A ray 0.5 rad off the axis: outside Phi/2 = 0.35, inside Theta/2 = 0.7. Ambient shows the factor.
    s.light(0, SPOT, ambient=(0.5, 0.5, 0.5, 1), position=(0, 0, 0), direction=(0, 0, 1), range_=10,
            falloff=1, attenuation=(1, 0, 0), theta=1.4, phi=0.7)
    s.enable(0)
    x = math.tan(0.5)
    _quad(s, x - 0.05, -0.05, x + 0.05, 0.05, z=1.0)
    image = _render(s)
    column = round((x + 1) / 2 * 32)  # D3D9 samples pixel i at screen x = i
    assert abs(int(image[16, column, 0]) - 128) <= 1


def test_vertex_fog_with_start_equal_to_end_fogs_everything() -> None:
    """FOGVERTEXMODE LINEAR with FOGSTART == FOGEND: every pixel takes the fog colour (scene
    fog_start_equals_end)."""
    s = SceneScript(32, 32)
    s.rs(RS_LIGHTING, 0)
    s.rs(RS_FOGENABLE, 1)
    s.rs(RS_FOGCOLOR, 0xFF2040C0)
    s.rs(RS_FOGVERTEXMODE, FOG_LINEAR)
    s.rs_float(RS_FOGSTART, 5.0)
    s.rs_float(RS_FOGEND, 5.0)
    _quad(s, -1, -1, 1, 1, z=0.5, diffuse=0xFFFF0000)  # depth 0.5, far nearer than 5
    assert _render(s)[16, 16].tolist() == [0x20, 0x40, 0xC0]


def test_table_fog_with_start_equal_to_end_fogs_only_beyond_start() -> None:
    """FOGTABLEMODE LINEAR with FOGSTART == FOGEND: nearer than start is clear, beyond is fogged
    (scene fog_start_equals_end)."""
    s = SceneScript(32, 32)
    s.rs(RS_LIGHTING, 0)
    s.rs(RS_FOGENABLE, 1)
    s.rs(RS_FOGCOLOR, 0xFF2040C0)
    s.rs(RS_FOGTABLEMODE, FOG_LINEAR)
    s.rs_float(RS_FOGSTART, 0.5)
    s.rs_float(RS_FOGEND, 0.5)
    _quad(s, -1, -1, 0, 1, z=0.25, diffuse=0xFFFF0000)  # identity projection: table fog from z
    _quad(s, 0, -1, 1, 1, z=0.75, diffuse=0xFFFF0000)
    image = _render(s)
    assert image[16, 4].tolist() == [255, 0, 0]
    assert image[16, 28].tolist() == [0x20, 0x40, 0xC0]


def test_fog_factor_is_the_vertex_specular_alpha_even_when_lit() -> None:
    """Both fog modes NONE: the factor is the vertex's specular alpha (0 without one), not the lit
    specular's alpha (scene fog_specular_alpha, dump lit_material_specular_alpha)."""
    results = []
    for specular in (0xFF000000, None):
        s = SceneScript(32, 32)
        s.rs(RS_FOGENABLE, 1)
        s.rs(RS_FOGCOLOR, 0xFF0000FF)
        s.rs(RS_SPECULARENABLE, 1)
        s.mat(emissive=(1, 0, 0, 1), specular=(0, 0, 0, 0.5))
        _quad(s, -1, -1, 1, 1, specular=specular)
        results.append(_render(s)[16, 16].tolist())
    assert results == [[255, 0, 0], [0, 0, 255]]


def test_lit_specular_without_lights_or_normals_is_black() -> None:
    """Lighting on and SPECULARENABLE: with no light reaching the vertex the specular sum is 0, and
    the vertex's own specular colour is not added (scene no_normal, dumps xyz_specular and
    no_lights_specular)."""
    s = SceneScript(32, 32)
    s.rs(RS_SPECULARENABLE, 1)
    s.mat(emissive=(0.2, 0.2, 0.2, 1), specular=(1, 1, 1, 1))
    _quad(s, -1, -1, 1, 1, specular=0xFF808080)
    assert _render(s)[16, 16].tolist() == [51, 51, 51]


def test_ninth_light_stays_unlit_after_a_slot_frees() -> None:
    """A LightEnable with all 8 slots taken succeeds; that light stays unlit until LightEnable is
    called again with a slot free, though GetLightEnable reports it (scene many_lights; Wine's d3d9
    device tests for Windows)."""
    s = SceneScript(16, 16)
    s.mat(diffuse=(1, 1, 1, 1))
    for i in range(8):
        s.light(i, DIRECTIONAL, diffuse=(0.1, 0, 0, 1), direction=(0, 0, 1))
    s.light(8, DIRECTIONAL, diffuse=(0, 0, 1, 1), direction=(0, 0, 1))
    for i in range(9):
        s.enable(i)
    _quad(s, -1, -1, 1, 1, normal=True)
    s.dump("nine")
    s.enable(0, False)
    _quad(s, -1, -1, 1, 1, normal=True)
    s.dump("first_disabled")
    s.enable(8)
    _quad(s, -1, -1, 1, 1, normal=True)
    s.dump("enabled_again")
    s.enable(8, False)
    s.enable(8)
    _quad(s, -1, -1, 1, 1, normal=True)
    s.dump("reenabled")
    result = play(s.text())
    try:
        pixels = {name: image[8, 8].tolist() for name, image in result.images.items()}
        assert result.device.GetLightEnable(8) == 128
    finally:
        result.device.Release()
    assert pixels == {
        "nine": [204, 0, 0],  # 8 * 0.1, the ninth light ignored
        "first_disabled": [179, 0, 0],  # 7 * 0.1: the freed slot is not given to the ninth light
        "enabled_again": [179, 0, 255],  # a new LightEnable takes the free slot
        "reenabled": [179, 0, 255],
    }


def test_undefined_render_state_is_accepted_and_ignored() -> None:
    """SetRenderState with a number that is no D3DRENDERSTATETYPE returns D3D_OK (scene validation)."""
    device = make_device(16, 16)
    try:
        with pytest.warns(EmulatorWarning, match="9999"):
            assert device.SetRenderState(9999, 1) == D3D_OK
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            assert device.SetRenderState(9999, 2) == D3D_OK  # warned once only
        for state in (0, 1, 6, 10, 210, 255, 256, 0xFFFFFFFF):
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                assert device.SetRenderState(state, 1) == D3D_OK
    finally:
        device.Release()


def test_setfvf_accepts_odd_values_and_a_draw_without_position_draws_nothing() -> None:
    """SetFVF validates nothing; reserved bit 0 is ignored; no position draws nothing (scenes
    validation and odd_fvf_draws)."""
    s = SceneScript(16, 16)
    s.rs(RS_LIGHTING, 0)
    s.rs(RS_CULLMODE, 1)
    tri = np.array([_f(v) for v in (-1, -1, 0.5, -1, 1, 0.5, 1, -1, 0.5)], dtype=np.uint32)
    for name, fvf in (("reserved_bit", XYZ | 1), ("no_position", NORMAL), ("bit0_only", 1)):
        s.clear(0xFF000000)
        s.fvf(fvf)
        s.up(4, 1, tri, 12)
        s.dump(name)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", EmulatorWarning)
        result = play(s.text())
    try:
        assert all(hr == 0 for _, hr in result.calls)
        assert result.images["reserved_bit"][12, 2].tolist() == [255, 255, 255]
        assert result.images["no_position"].max() == 0
        assert result.images["bit0_only"].max() == 0
    finally:
        result.device.Release()


def test_draw_with_an_undefined_primitive_type_draws_nothing() -> None:
    """DrawPrimitiveUP / DrawIndexedPrimitiveUP with PrimitiveType 0 or 7 return D3D_OK and draw
    nothing; PrimitiveCount 0 likewise (scene validation)."""
    s = SceneScript(16, 16)
    s.rs(RS_LIGHTING, 0)
    tri = np.array([_f(v) for v in (-1, -1, 0.5, -1, 1, 0.5, 1, -1, 0.5)], dtype=np.uint32)
    s.fvf(XYZ)
    for primitive_type, count in ((0, 1), (7, 1), (4, 0)):
        s.up(primitive_type, count, tri, 12)
        s.upi(primitive_type, count, [0, 1, 2], tri, 12)
    s.dump("out")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", EmulatorWarning)
        result = play(s.text())
    try:
        assert all(hr == 0 for _, hr in result.calls)
        assert result.images["out"].max() == 0
    finally:
        result.device.Release()


def _light(light_type: int, attenuation: tuple[float, float, float] = (1, 0, 0)) -> D3DLIGHT9:
    return D3DLIGHT9(Type=light_type, Diffuse=D3DCOLORVALUE(1, 1, 1, 1), Direction=D3DVECTOR(0, 0, 1),
                     Range=10, Attenuation0=attenuation[0], Attenuation1=attenuation[1],
                     Attenuation2=attenuation[2])


def test_setlight_accepts_types_1_to_5_and_checks_attenuation_of_1_2_and_5() -> None:
    """SetLight: Type 0 and types above 5 fail; 4 and 5 succeed; negative attenuation fails for point,
    spot and type 5, not for directional and type 4 (scene validation)."""
    device = make_device(16, 16, errors="return")
    try:
        results = {t: device.SetLight(0, _light(t)) for t in (0, 1, 2, 3, 4, 5, 6, 0xFFFFFFFF)}
        assert results == {0: D3DERR_INVALIDCALL, 1: D3D_OK, 2: D3D_OK, 3: D3D_OK, 4: D3D_OK, 5: D3D_OK,
                           6: D3DERR_INVALIDCALL, 0xFFFFFFFF: D3DERR_INVALIDCALL}
        negative = {t: device.SetLight(1, _light(t, (0, -0.5, 0))) for t in (1, 2, 3, 4, 5)}
        assert negative == {1: D3DERR_INVALIDCALL, 2: D3DERR_INVALIDCALL, 3: D3D_OK, 4: D3D_OK,
                            5: D3DERR_INVALIDCALL}
    finally:
        device.Release()


def test_light_types_4_and_5_light_nothing() -> None:
    """Types 4 and 5 are accepted but are no D3D9 light: they light nothing (DXVK skips them too)."""
    s = SceneScript(16, 16)
    s.mat(diffuse=(1, 1, 1, 1), ambient=(1, 1, 1, 1))
    for index, light_type in ((0, 4), (1, 5)):
        s.light(index, light_type, diffuse=(1, 1, 1, 1), ambient=(1, 1, 1, 1), position=(0, 0, 0),
                direction=(0, 0, 1), range_=10, attenuation=(1, 0, 0), theta=1, phi=2)
        s.enable(index)
    _quad(s, -1, -1, 1, 1, normal=True)
    assert _render(s).max() == 0


def test_attenuation_all_zero_renders_finite() -> None:
    """Attenuation (0, 0, 0) is accepted; 1/0 is kept finite, so the light saturates instead of
    producing NaN (Wine gives NaN-dependent pixels here, so no golden captures it)."""
    s = SceneScript(16, 16)
    s.mat(ambient=(1, 1, 1, 1))
    s.light(0, POINT, ambient=(0.5, 0.25, 0.1, 1), position=(0, 0, 0), range_=10, attenuation=(0, 0, 0))
    s.enable(0)
    _quad(s, -1, -1, 1, 1, normal=True)
    assert _render(s)[8, 8].tolist() == [255, 255, 255]


def test_table_fog_on_pretransformed_vertices_uses_w() -> None:
    """XYZRHW with table fog under a perspective projection takes w = 1/rhw (DXVK, verified on Windows).
    Under an affine (identity) projection Windows takes z (visual.c test_table_fog_zw, transcribed in
    tests/test_windows_fog.py), so this test, which expected w with none set, now sets one."""
    s = SceneScript(16, 16)
    # D3D9 reads the projection's fourth column even for pretransformed vertices ("Pixel Fog" page).
    s.xform(D3DTS_PROJECTION, np.array([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 1], [0, 0, -0.5, 0]], float))
    s.rs(RS_LIGHTING, 0)
    s.rs(RS_FOGENABLE, 1)
    s.rs(RS_FOGCOLOR, 0xFF000000)
    s.rs(RS_FOGTABLEMODE, FOG_LINEAR)
    s.rs_float(RS_FOGSTART, 0.0)
    s.rs_float(RS_FOGEND, 8.0)
    _quad(s, 0, 0, 16, 16, z=0.9, rhw=0.25, diffuse=0xFFFFFFFF)  # w = 4: factor (8 - 4) / 8
    assert abs(int(_render(s)[8, 8, 0]) - 128) <= 1


def test_pretransformed_pixel_centres_are_integers() -> None:
    """An XYZRHW quad from x = 10.5 to 20.5 covers pixels 11..20 (scene pixel_centres)."""
    s = SceneScript(32, 32)
    s.rs(RS_LIGHTING, 0)
    _quad(s, 10.5, 10.5, 20.5, 20.5, rhw=1.0, diffuse=0xFFFFFFFF)
    covered = np.nonzero(_render(s)[15, :, 0])[0]
    assert covered.tolist() == list(range(11, 21))


def test_flat_shading_takes_the_first_vertex_of_each_triangle() -> None:
    """SHADEMODE FLAT: list triangle i takes vertex 3i, strip i vertex i, fan i vertex i + 1 (scene
    shade_modes)."""
    colors = [0xFFFF0000, 0xFF00FF00, 0xFF0000FF, 0xFFFFFF00, 0xFF00FFFF, 0xFFFF00FF]
    s = SceneScript(64, 16)
    s.rs(RS_LIGHTING, 0)
    s.rs(RS_CULLMODE, 1)
    s.rs(RS_SHADEMODE, 1)

    def draw(primitive_type: int, points: list[tuple[float, float]], count: int) -> None:
        words: list[int] = []
        for (x, y), color in zip(points, colors, strict=False):
            words += [_f(x), _f(y), _f(0.5), _f(1.0), color]
        s.fvf(XYZRHW | DIFFUSE)
        s.up(primitive_type, count, np.array(words, dtype=np.uint32), 20)

    draw(4, [(0, 0), (14, 0), (0, 14), (16, 16), (2, 16), (16, 2)], 2)  # list: colours 0 and 3
    draw(5, [(20, 0), (20, 16), (28, 0), (28, 16)], 2)  # strip: colours 0 and 1
    draw(6, [(48, 8), (40, 0), (56, 0), (56, 16)], 2)  # fan: colours 1 and 2
    image = _render(s)
    probes = ((3, 3), (13, 13), (22, 3), (26, 13), (48, 2), (54, 8))
    assert [tuple(image[y, x].tolist()) for x, y in probes] == [
        (255, 0, 0), (255, 255, 0),  # list: vertices 0 and 3
        (255, 0, 0), (0, 255, 0),  # strip: vertices 0 and 1
        (0, 255, 0), (0, 0, 255),  # fan: vertices 1 and 2
    ]


@functools.cache
def _specular_grid_images() -> dict[str, np.ndarray]:
    result = play((GOLDEN / "scenes" / "specular_wine_grid.txt").read_text())
    result.device.Release()
    return result.images


@pytest.mark.parametrize(
    "light, local, power, corner, edge, centre",
    [
        ("directional", False, 30, 0xFF, 0xFF, 0xFF),
        ("directional", True, 30, 0x3C, 0x71, 0xFF),
        ("point", False, 30, 0x28, 0x5A, 0xFF),
        ("point", True, 30, 0x00, 0x07, 0xFF),
        ("spot", False, 30, 0x00, 0x14, 0xFF),
        ("spot", True, 30, 0x00, 0x02, 0xFF),
        ("point_range", False, 30, 0x00, 0x5A, 0xFF),
        ("point_side", True, 0, 0x00, 0x00, 0x00),
        ("directional", False, 0, 0xFF, 0xFF, 0xFF),
        ("point", False, 0, 0xAA, 0xCC, 0xFF),
        ("spot", False, 0, 0x00, 0x2E, 0xFF),
        ("point_range", False, 0, 0x00, 0xCC, 0xFF),
    ],
)
def test_specular_matches_the_windows_verified_table(light: str, local: bool, power: int, corner: int,
                                                     edge: int, centre: int) -> None:
    """Wine's test_specular_lighting values, verified on Windows (scene specular_wine_grid): the grid
    at z = 1, probed at a corner (-0.5, 0.5), an edge (0, 0.5) and the centre."""
    image = _specular_grid_images()[f"{light}_{'local' if local else 'nonlocal'}_p{power}"]
    for (x, y), expected in (((40, 30), corner), ((80, 30), edge), ((80, 60), centre)):
        assert image[y, x].tolist() == [expected] * 3, (x, y)
