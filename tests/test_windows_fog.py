"""Windows' fog results, transcribed from Wine's d3d9 conformance tests (dlls/d3d9/tests/visual.c).

Each test replays one fixed-function fog test of visual.c with its geometry, states, probe pixels and
tolerances on a 640 x 480 device, on both backends, and asserts what Windows drivers draw there (the
expectation of its ``ok()``; where visual.c also accepts a ``broken()`` result of some drivers, the
primary one is asserted). ``color_match`` is visual.c's per-channel tolerance; ``==`` in visual.c is
an exact comparison here too.

Left out: fog_with_shader_test (every case there runs a vertex or pixel shader) and the shader cases of
fog_special_test.
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

import numpy as np
import pytest

import d3d9emu.constants as d3d9
from d3d9emu import (
    D3DCLEAR_TARGET,
    D3DCLEAR_ZBUFFER,
    D3DFMT_INDEX16,
    D3DFOG_EXP,
    D3DFOG_LINEAR,
    D3DFOG_NONE,
    D3DFVF_DIFFUSE,
    D3DFVF_SPECULAR,
    D3DFVF_XYZ,
    D3DFVF_XYZRHW,
    D3DPT_TRIANGLELIST,
    D3DPT_TRIANGLESTRIP,
    D3DSHADE_FLAT,
    D3DSHADE_GOURAUD,
    D3DTS_PROJECTION,
    D3DTS_WORLD,
    D3DZB_FALSE,
    D3DZB_TRUE,
    F2DW,
    FALSE,
    TRUE,
    IDirect3DDevice9,
)
from d3d9emu.headless import headless_device

BACKENDS = ["gl", "reference"]
# visual.c sets D3DRS_CLIPPING FALSE in two tests; the emulator stores it and warns that it ignores it.
pytestmark = pytest.mark.filterwarnings("ignore:D3DRS_CLIPPING is stored but not emulated")
WIDTH, HEIGHT = 640, 480  # visual.c's create_device
IDENTITY = np.eye(4)
QUAD_LIST = np.array([0, 1, 2, 2, 3, 0], np.uint16)  # visual.c's Indices

XYZ_COLOURS = np.dtype([("position", "<f4", 3), ("diffuse", "<u4"), ("specular", "<u4")])
RHW_COLOURS = np.dtype([("position", "<f4", 4), ("diffuse", "<u4"), ("specular", "<u4")])
XYZ_DIFFUSE = np.dtype([("position", "<f4", 3), ("diffuse", "<u4")])
RHW_DIFFUSE = np.dtype([("position", "<f4", 4), ("diffuse", "<u4")])


def vertices(dtype: np.dtype, positions: list[tuple[float, ...]], diffuse: Any, specular: Any = None) -> Any:
    data = np.zeros(len(positions), dtype)
    data["position"] = positions
    data["diffuse"] = diffuse
    if specular is not None:
        data["specular"] = specular
    return data


def color_match(got: int, expected: int, tolerance: int) -> bool:
    """visual.c's color_match: every channel of the two D3DCOLORs within ``tolerance``."""
    return all(abs(((got >> s) & 0xFF) - ((expected >> s) & 0xFF)) <= tolerance for s in (0, 8, 16, 24))


class Probe:
    """A 640 x 480 device on one backend, and the visual.c checks made on it."""

    def __init__(self, backend: str) -> None:
        self.device: IDirect3DDevice9 = headless_device(WIDTH, HEIGHT, backend)
        self.failures: list[str] = []

    def state(self, **states: int) -> None:
        """SetRenderState(D3DRS_<name>, value) for each keyword."""
        for name, value in states.items():
            self.device.SetRenderState(getattr(d3d9, f"D3DRS_{name}"), value)

    def draw_quads(self, data: Any, fvf: int, indices: np.ndarray = QUAD_LIST) -> None:
        """DrawIndexedPrimitiveUP of triangle-list quads, inside BeginScene / EndScene."""
        self.device.SetFVF(fvf)
        self.device.BeginScene()
        self.device.DrawIndexedPrimitiveUP(
            D3DPT_TRIANGLELIST, 0, len(data), len(indices) // 3, indices, D3DFMT_INDEX16, data, data.itemsize
        )
        self.device.EndScene()

    def draw_strip(self, data: Any, fvf: int) -> None:
        self.device.SetFVF(fvf)
        self.device.BeginScene()
        self.device.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, data, data.itemsize)
        self.device.EndScene()

    def color(self, x: int, y: int) -> int:
        """visual.c's getPixelColor: the pixel as 0x00RRGGBB."""
        r, g, b = (int(c) for c in self.device.GetRenderTarget(0).to_array()[y, x, :3])
        return (r << 16) | (g << 8) | b

    def expect(self, what: str, x: int, y: int, expected: int, tolerance: int = 0) -> None:
        got = self.color(x, y)
        if not color_match(got, expected, tolerance):
            self.failures.append(f"{what} at ({x}, {y}): 0x{got:08x}, Windows 0x{expected:08x} +-{tolerance}")

    def check(self) -> None:
        assert not self.failures, "\n".join(self.failures)


@pytest.fixture(params=BACKENDS)
def probe(request: pytest.FixtureRequest) -> Iterator[Probe]:
    p = Probe(request.param)
    yield p
    p.device.Release()


# --- fog_test -------------------------------------------------------------------------------------
def _xyz_quad(x0: float, y0: float, z: float, diffuse: int = 0xFFFF0000, specular: int = 0xFF000000) -> Any:
    """One of fog_test's clip-space quads (x0..x0+1, y0..y0+1, at z), in its vertex order."""
    corners = [(x0, y0, z), (x0, y0 + 1, z), (x0 + 1, y0 + 1, z), (x0 + 1, y0, z)]
    return vertices(XYZ_COLOURS, corners, diffuse, specular)


UNTRANSFORMED_1 = _xyz_quad(-1.0, -1.0, 0.1)  # bottom left
UNTRANSFORMED_2 = _xyz_quad(-1.0, 0.0, 1.0)  # top left
UNTRANSFORMED_3 = vertices(XYZ_COLOURS, [(-1, -1, 0.5), (-1, 1, 0.5), (1, -1, 0.5), (1, 1, 0.5)],
                           0xFFFF0000, 0xFF000000)  # the whole screen, a strip
FAR_QUAD_1 = _xyz_quad(-1.0, -1.0, 0.5)
FAR_QUAD_2 = _xyz_quad(-1.0, 0.0, 1.5)
TRANSFORMED_1 = vertices(RHW_COLOURS, [(320, 0, 1, 1), (640, 0, 1, 1), (640, 240, 1, 1), (320, 240, 1, 1)],
                         0xFFFFFF00, 0xFF000000)  # top right
TRANSFORMED_2 = vertices(RHW_COLOURS, [(320, 240, 1, 1), (640, 240, 1, 1), (640, 480, 1, 1),
                                       (320, 480, 1, 1)], 0xFFFFFF00, 0xFF000000)  # bottom right
REVERSED_FOG_QUADS = vertices(
    XYZ_DIFFUSE,
    [(-1, -1, 0.1), (-1, 0, 0.1), (0, 0, 0.1), (0, -1, 0.1),
     (0, -1, 0.9), (0, 0, 0.9), (1, 0, 0.9), (1, -1, 0.9),
     (0, 0, 0.4), (0, 1, 0.4), (1, 1, 0.4), (1, 0, 0.4),
     (-1, 0, 0.7), (-1, 1, 0.7), (0, 1, 0.7), (0, 0, 0.7)],
    0x000000FF,
)
FOUR_QUADS = np.concatenate([QUAD_LIST + 4 * i for i in range(4)]).astype(np.uint16)  # visual.c's Indices2
TRANSLATE_Z = {-0.5: np.eye(4), 1.0: np.eye(4)}
for _dz, _m in TRANSLATE_Z.items():
    _m[3, 2] = _dz  # fog_test's world_mat1 (z - 0.5) and world_mat2 (z + 1)
ORTHO_SHIFTED = np.eye(4)
ORTHO_SHIFTED[3, 2] = -1.0  # fog_test's proj_mat: affine, z - 1
XYZ_DS = D3DFVF_XYZ | D3DFVF_DIFFUSE | D3DFVF_SPECULAR
RHW_DS = D3DFVF_XYZRHW | D3DFVF_DIFFUSE | D3DFVF_SPECULAR


def test_fog_test_picks_the_fog_source_by_modes_and_position_type(probe: Probe) -> None:
    """visual.c fog_test, first part: vertex and table fog NONE take the specular alpha; vertex LINEAR on
    XYZ vertices takes z; on XYZRHW vertices the specular alpha again; table LINEAR on XYZRHW takes z."""
    dev = probe.device
    dev.Clear(0, None, D3DCLEAR_TARGET, 0xFFFF00FF, 0.0, 0)
    probe.state(ZENABLE=FALSE, LIGHTING=FALSE, FOGENABLE=TRUE, FOGCOLOR=0xFF00FF00)
    dev.SetTransform(D3DTS_PROJECTION, IDENTITY)
    probe.state(FOGTABLEMODE=D3DFOG_NONE, FOGVERTEXMODE=D3DFOG_NONE, FOGSTART=F2DW(0.0), FOGEND=F2DW(1.0))
    probe.draw_quads(UNTRANSFORMED_1, XYZ_DS)
    probe.state(FOGVERTEXMODE=D3DFOG_LINEAR)
    probe.draw_quads(UNTRANSFORMED_2, XYZ_DS)
    probe.draw_quads(TRANSFORMED_1, RHW_DS)
    probe.state(FOGTABLEMODE=D3DFOG_LINEAR)
    probe.draw_quads(TRANSFORMED_2, RHW_DS)
    probe.expect("untransformed, no table or vertex fog", 160, 360, 0x00FF0000)
    probe.expect("untransformed, linear vertex fog", 160, 120, 0x0000FF00, 1)
    probe.expect("transformed, linear vertex fog", 480, 120, 0x00FFFF00)
    probe.expect("transformed, linear table fog", 480, 360, 0x0000FF00, 1)
    probe.check()


def test_fog_test_vertex_fog_with_fogstart_equal_to_fogend_fogs_everything(probe: Probe) -> None:
    """visual.c fog_test: FOGSTART == FOGEND == 512 fogs both XYZ quads fully although they lie nearer
    than the start; the XYZRHW quad keeps its specular alpha of 1 (unfogged)."""
    dev = probe.device
    probe.state(ZENABLE=FALSE, LIGHTING=FALSE, FOGENABLE=TRUE, FOGCOLOR=0xFF00FF00)
    dev.SetTransform(D3DTS_PROJECTION, IDENTITY)
    dev.Clear(0, None, D3DCLEAR_TARGET, 0xFF0000FF, 0.0, 0)
    probe.state(FOGSTART=F2DW(512.0), FOGEND=F2DW(512.0))
    probe.state(FOGVERTEXMODE=D3DFOG_LINEAR, FOGTABLEMODE=D3DFOG_NONE)
    probe.draw_quads(UNTRANSFORMED_1, XYZ_DS)
    probe.draw_quads(UNTRANSFORMED_2, XYZ_DS)
    probe.draw_quads(TRANSFORMED_1, RHW_DS)
    probe.expect("untransformed, vertex fog, z = 0.1", 160, 360, 0x0000FF00, 1)
    probe.expect("untransformed, vertex fog, z = 1.0", 160, 120, 0x0000FF00, 1)
    probe.expect("transformed, linear vertex fog", 480, 120, 0x00FFFF00)
    probe.check()


def test_fog_test_reversed_linear_vertex_fog(probe: Probe) -> None:
    """visual.c fog_test: FOGSTART 0.8 > FOGEND 0.2 with vertex fog; the factor (0.2 - z) / -0.6
    clamps to 0 at z = 0.1 and to 1 at z = 0.9."""
    dev = probe.device
    probe.state(ZENABLE=FALSE, LIGHTING=FALSE, FOGENABLE=TRUE, FOGCOLOR=0xFF00FF00)
    dev.SetTransform(D3DTS_PROJECTION, IDENTITY)
    probe.state(FOGSTART=F2DW(0.8), FOGEND=F2DW(0.2))
    dev.Clear(0, None, D3DCLEAR_TARGET, 0xFFFF0000, 0.0, 0)
    probe.state(FOGVERTEXMODE=D3DFOG_LINEAR, FOGTABLEMODE=D3DFOG_NONE)
    probe.draw_quads(REVERSED_FOG_QUADS, D3DFVF_XYZ | D3DFVF_DIFFUSE, FOUR_QUADS)
    probe.expect("reversed vertex fog, z = 0.1", 160, 360, 0x0000FF00, 1)
    probe.expect("reversed vertex fog, z = 0.7", 160, 120, 0x00002BD4, 2)
    probe.expect("reversed vertex fog, z = 0.4", 480, 120, 0x0000AA55, 2)
    probe.expect("reversed vertex fog, z = 0.9", 480, 360, 0x000000FF)
    probe.check()


def test_fog_test_table_fog_through_world_and_affine_projection(probe: Probe) -> None:
    """visual.c fog_test: linear table fog (0 to 1) of XYZ quads moved by a world matrix, then under an
    orthographic projection that is not the identity (table fog from z in both)."""
    dev = probe.device
    probe.state(ZENABLE=FALSE, LIGHTING=FALSE, FOGENABLE=TRUE, FOGCOLOR=0xFF00FF00)
    dev.SetTransform(D3DTS_PROJECTION, IDENTITY)
    dev.SetTransform(D3DTS_WORLD, TRANSLATE_Z[-0.5])
    probe.state(FOGSTART=F2DW(0.0), FOGEND=F2DW(1.0), FOGTABLEMODE=D3DFOG_LINEAR, FOGVERTEXMODE=D3DFOG_NONE)
    dev.Clear(0, None, D3DCLEAR_TARGET, 0xFFFF00FF, 0.0, 0)
    probe.draw_quads(FAR_QUAD_1, XYZ_DS)
    probe.draw_quads(FAR_QUAD_2, XYZ_DS)
    probe.expect("unfogged quad", 160, 360, 0x00FF0000, 4)
    probe.expect("fogged out quad", 160, 120, 0x0000FF00, 1)
    dev.SetTransform(D3DTS_WORLD, TRANSLATE_Z[1.0])
    dev.SetTransform(D3DTS_PROJECTION, ORTHO_SHIFTED)
    dev.Clear(0, None, D3DCLEAR_TARGET, 0xFFFF00FF, 0.0, 0)
    probe.draw_quads(UNTRANSFORMED_1, XYZ_DS)
    probe.draw_quads(UNTRANSFORMED_2, XYZ_DS)
    probe.expect("partially fogged quad", 160, 360, 0x00E51900, 4)
    probe.expect("fogged out quad", 160, 120, 0x0000FF00, 1)
    probe.check()


def test_fog_test_range_fog_applies_to_vertex_fog_only(probe: Probe) -> None:
    """visual.c fog_test: RANGEFOGENABLE with FOGSTART 0.75, FOGEND 0.75001 over a quad at z = 0.5: table
    fog ignores it (z 0.5, unfogged); vertex fog takes the distance 1.5 of each corner and interpolates
    it (fogged everywhere, the centre too, though it lies at distance 0.5)."""
    dev = probe.device
    probe.state(ZENABLE=FALSE, LIGHTING=FALSE, FOGENABLE=TRUE, FOGCOLOR=0xFF00FF00)
    dev.SetTransform(D3DTS_PROJECTION, IDENTITY)
    dev.Clear(0, None, D3DCLEAR_TARGET, 0xFFFF00FF, 0.0, 0)
    probe.state(RANGEFOGENABLE=TRUE, FOGSTART=F2DW(0.75), FOGEND=F2DW(0.75001), FOGVERTEXMODE=D3DFOG_NONE)
    probe.state(FOGTABLEMODE=D3DFOG_LINEAR)
    probe.draw_strip(UNTRANSFORMED_3, XYZ_DS)
    corners = [(10, 10), (630, 10), (10, 470), (630, 470)]
    for x, y in corners:
        probe.expect("range fog with table fog", x, y, 0x00FF0000)
    probe.state(FOGTABLEMODE=D3DFOG_NONE, FOGVERTEXMODE=D3DFOG_LINEAR)
    probe.draw_strip(UNTRANSFORMED_3, XYZ_DS)
    for x, y in corners:
        probe.expect("range fog with vertex fog", x, y, 0x0000FF00, 1)
    probe.check()


# --- fog_special_test ---------------------------------------------------------------------------------
SPECIAL_QUAD = vertices(XYZ_DIFFUSE, [(-1, -1, 0), (-1, 1, 0), (1, -1, 1), (1, 1, 1)], 0xFF00FF00)


@pytest.mark.parametrize(
    ("vertex_mode", "table_mode", "left", "right"),
    [
        (D3DFOG_LINEAR, D3DFOG_NONE, 0x00FF0000, 0x00FF0000),
        (D3DFOG_NONE, D3DFOG_LINEAR, 0x0000FF00, 0x00FF0000),
    ],
    ids=["vertex", "table"],
)
def test_fog_special_test_fogstart_equal_to_fogend(
    probe: Probe, vertex_mode: int, table_mode: int, left: int, right: int
) -> None:
    """visual.c fog_special_test (its cases without shaders): FOGSTART == FOGEND == 0.5 over a quad from
    z = 0 (left) to z = 1 (right): vertex fog fogs all of it, table fog only the half beyond 0.5."""
    dev = probe.device
    dev.SetTransform(D3DTS_PROJECTION, IDENTITY)
    probe.state(LIGHTING=FALSE, FOGENABLE=TRUE, FOGCOLOR=0xFFFF0000, FOGSTART=F2DW(0.5), FOGEND=F2DW(0.5))
    dev.Clear(0, None, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xFF0000FF, 1.0, 0)
    probe.state(FOGVERTEXMODE=vertex_mode, FOGTABLEMODE=table_mode)
    probe.draw_strip(SPECIAL_QUAD, D3DFVF_XYZ | D3DFVF_DIFFUSE)
    probe.expect("left", 310, 240, left, 1)
    probe.expect("right", 330, 240, right, 1)
    probe.check()


# --- test_fog_interpolation ----------------------------------------------------------------------------
# visual.c colours this quad with TEXTUREFACTOR 0x000000ff through texture stage 0 (SELECTARG1 TFACTOR);
# the emulator has no texture stages yet, so the quad's diffuse carries the same blue instead. The
# specular alpha is 1 on the left and 0 on the right.
INTERPOLATION_QUAD = vertices(
    XYZ_COLOURS, [(-1, -1, 0), (-1, 1, 0), (1, -1, 1), (1, 1, 1)], 0xFF0000FF,
    [0xFF000000, 0xFF000000, 0x00000000, 0x00000000],
)


@pytest.mark.parametrize("shade", [D3DSHADE_FLAT, D3DSHADE_GOURAUD], ids=["flat", "gouraud"])
@pytest.mark.parametrize(
    ("vertex_mode", "table_mode", "middle"),
    [
        (D3DFOG_NONE, D3DFOG_NONE, 0x00007F80),
        # todo_wine in visual.c: Wine evaluates EXP per pixel; Windows per vertex, so the middle is the
        # mean of exp(0) and exp(-5).
        (D3DFOG_EXP, D3DFOG_NONE, 0x00007F80),
        (D3DFOG_NONE, D3DFOG_EXP, 0x0000EA15),
        (D3DFOG_EXP, D3DFOG_EXP, 0x0000EA15),
    ],
    ids=["specular_alpha", "vertex_exp", "table_exp", "table_over_vertex_exp"],
)
def test_fog_interpolation_vertex_exp_is_evaluated_per_vertex(
    probe: Probe, shade: int, vertex_mode: int, table_mode: int, middle: int
) -> None:
    """visual.c test_fog_interpolation: density 5 over a quad from z = 0 (left) to z = 1 (right). Vertex
    EXP fog interpolates the per-vertex factors (the middle is half fogged), table EXP evaluates per
    pixel (exp(-2.5) in the middle); flat shading interpolates the fog factor all the same."""
    dev = probe.device
    probe.state(LIGHTING=FALSE, ZENABLE=FALSE, FOGENABLE=TRUE, FOGCOLOR=0x0000FF00, FOGDENSITY=F2DW(5.0))
    dev.SetTransform(D3DTS_PROJECTION, IDENTITY)
    dev.Clear(0, None, D3DCLEAR_TARGET, 0x00808080, 0.0, 0)
    probe.state(SHADEMODE=shade, FOGVERTEXMODE=vertex_mode, FOGTABLEMODE=table_mode)
    probe.draw_strip(INTERPOLATION_QUAD, XYZ_DS)
    probe.expect("left edge", 0, 240, 0x000000FF, 2)
    probe.expect("middle", 320, 240, middle, 2)
    probe.expect("right edge", 639, 240, 0x0000FD02, 2)
    probe.check()


# --- test_negative_fixedfunction_fog ---------------------------------------------------------------------
NEGATIVE_QUAD = vertices(XYZ_DIFFUSE, [(-1, -1, -0.5), (-1, 1, -0.5), (1, -1, -0.5), (1, 1, -0.5)],
                         0xFFFF0000)
NEGATIVE_RHW_QUAD = vertices(RHW_DIFFUSE, [(0, 0, -0.5, 1), (640, 0, -0.5, 1), (0, 480, -0.5, 1),
                                           (640, 480, -0.5, 1)], 0xFFFF0000)
FLATTEN_Z = np.diag([1.0, 1.0, 0.0, 1.0])  # visual.c's "zero" projection: z becomes 0
# The test draws with ZENABLE FALSE, so the XYZRHW quad at z = -0.5 is not clipped (visual.c zenable_test's
# rule). The reference clamps table fog's z to the viewport's [MinZ, MaxZ] where Windows fogs from z = -0.5:
# the one case whose answer depends on it waits for that (GL fogs from the unclamped fragment z).
REFERENCE_CLAMPS_FOG_Z = pytest.mark.xfail(
    reason="the reference clamps table fog's z to [MinZ, MaxZ]; Windows fogs from z = -0.5", strict=True
)


@pytest.mark.parametrize(
    ("rhw", "start", "end", "vertex_mode", "table_mode", "expected"),
    [
        # Table fog takes the pretransformed z = -0.5 as it is (GeForce 8 and later take |z|: broken()).
        (True, 0.0, 1.0, D3DFOG_NONE, D3DFOG_LINEAR, 0x00FF0000),
        (True, -1.0, 0.0, D3DFOG_NONE, D3DFOG_LINEAR, 0x00808000),
        # Vertex fog takes |z| of the view-space z = -0.5, before the fog equation.
        (False, 0.0, 1.0, D3DFOG_LINEAR, D3DFOG_NONE, 0x00808000),
        (False, -1.0, 0.0, D3DFOG_LINEAR, D3DFOG_NONE, 0x0000FF00),
        (False, 0.0, 1.0, D3DFOG_EXP, D3DFOG_NONE, 0x009B6400),
    ],
    ids=["rhw_table_0_1", "rhw_table_-1_0", "xyz_vertex_0_1", "xyz_vertex_-1_0", "xyz_vertex_exp"],
)
def test_negative_fixedfunction_fog(
    probe: Probe,
    rhw: bool,
    start: float,
    end: float,
    vertex_mode: int,
    table_mode: int,
    expected: int,
    request: pytest.FixtureRequest,
) -> None:
    """visual.c test_negative_fixedfunction_fog: a negative z, table fog from z on XYZRHW vertices under
    an identity projection, vertex fog from |z|."""
    dev = probe.device
    if rhw and start < 0 and dev.emu.backend.startswith("reference"):
        request.applymarker(REFERENCE_CLAMPS_FOG_Z)
    probe.state(LIGHTING=FALSE, ZENABLE=D3DZB_FALSE, FOGENABLE=TRUE, FOGCOLOR=0x0000FF00, CLIPPING=FALSE)
    dev.Clear(0, None, D3DCLEAR_TARGET, 0x000000FF, 0.0, 0)
    dev.SetTransform(D3DTS_PROJECTION, IDENTITY if rhw else FLATTEN_Z)
    probe.state(FOGSTART=F2DW(start), FOGEND=F2DW(end), FOGVERTEXMODE=vertex_mode, FOGTABLEMODE=table_mode)
    if rhw:
        probe.draw_strip(NEGATIVE_RHW_QUAD, D3DFVF_XYZRHW | D3DFVF_DIFFUSE)
    else:
        probe.draw_strip(NEGATIVE_QUAD, D3DFVF_XYZ | D3DFVF_DIFFUSE)
    probe.expect("centre", 320, 240, expected, 2)
    probe.check()


# --- test_table_fog_zw -----------------------------------------------------------------------------------
@pytest.mark.parametrize("z_test", [D3DZB_TRUE, D3DZB_FALSE], ids=["z_test", "no_z_test"])
@pytest.mark.parametrize(
    ("z", "rhw", "expected"),
    [(0.7, 0.0, 0x004CB200), (0.7, 0.3, 0x004CB200), (0.7, 3.0, 0x004CB200), (0.3, 0.0, 0x00B24C00)],
    ids=["z0.7_rhw0", "z0.7_rhw0.3", "z0.7_rhw3", "z0.3_rhw0"],
)
def test_table_fog_zw_takes_z_of_pretransformed_vertices(
    probe: Probe, z: float, rhw: float, z_test: int, expected: int
) -> None:
    """visual.c test_table_fog_zw: linear table fog (0 to 1) of a full-screen XYZRHW quad under an identity
    projection is 1 - z, whatever its rhw."""
    dev = probe.device
    probe.state(LIGHTING=FALSE, FOGENABLE=TRUE, FOGCOLOR=0x0000FF00, CLIPPING=FALSE)
    dev.SetTransform(D3DTS_PROJECTION, IDENTITY)
    probe.state(FOGTABLEMODE=D3DFOG_LINEAR)
    dev.Clear(0, None, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0x000000FF, 1.0, 0)
    quad = vertices(RHW_DIFFUSE, [(0, 0, z, rhw), (640, 0, z, rhw), (0, 480, z, rhw), (640, 480, z, rhw)],
                    0xFFFF0000)
    probe.state(ZENABLE=z_test)
    probe.draw_strip(quad, D3DFVF_XYZRHW | D3DFVF_DIFFUSE)
    probe.expect("centre", 320, 240, expected, 2)
    probe.check()


# --- the per-pixel clamp of vertex fog ---------------------------------------------------------------------
QUARTER_Z = np.diag([1.0, 1.0, 0.25, 1.0])  # an affine projection: view z 0..4 to clip z 0..1
CROSSING_QUAD = vertices(XYZ_DIFFUSE, [(-1, -1, 0), (-1, 1, 0), (1, -1, 4), (1, 1, 4)], 0xFFFF0000)


@pytest.mark.parametrize(
    ("x", "expected"),
    [(80, 0x00FF0000), (240, 0x00808000), (400, 0x0000FF00)],
    ids=["before_start", "halfway", "beyond_end"],
)
def test_vertex_fog_factor_is_clamped_per_pixel_after_interpolation(
    probe: Probe, x: int, expected: int
) -> None:
    """Linear vertex fog from 1 to 2 over a quad from view z = 0 (left) to 4 (right): the per-vertex
    factors 2 and -2 are interpolated unclamped and clamped per pixel (Windows driver documentation,
    "Clamping fog intensity per pixel": the DirectX 9 runtime no longer clamps the fog intensity before
    the driver, which clamps per pixel), so the ramp runs from x = 160 to 320. Clamped per vertex first
    (1 and 0) it would run across the whole quad: 0x009f6000 halfway instead of 0x00808000."""
    dev = probe.device
    probe.state(LIGHTING=FALSE, ZENABLE=FALSE, FOGENABLE=TRUE, FOGCOLOR=0xFF00FF00)
    dev.SetTransform(D3DTS_PROJECTION, QUARTER_Z)
    probe.state(FOGVERTEXMODE=D3DFOG_LINEAR, FOGSTART=F2DW(1.0), FOGEND=F2DW(2.0))
    dev.Clear(0, None, D3DCLEAR_TARGET, 0xFF000000, 0.0, 0)
    probe.draw_strip(CROSSING_QUAD, D3DFVF_XYZ | D3DFVF_DIFFUSE)
    probe.expect("fog ramp", x, 240, expected, 2)
    probe.check()
