"""The chapter-style samples, samples/stencil_mirror.py and samples/point_sprites.py, draw what real
Direct3D 9 drew for the same program: the goldens are tests/golden/images/stencil_mirror*,
point_sprites_fountain*, captured from the oracle by tests/golden/make_goldens.py from the scenes of
tests/golden/authoring/samples_chapters.py (the samples' own data). Then the states each sample sets for
its stencil passes and its point sprites, checked by value at the draws that use them."""

from __future__ import annotations

import importlib.util
import math
from collections.abc import Callable, Iterator
from pathlib import Path
from types import ModuleType
from typing import Any

import numpy as np
import pytest
from PIL import Image

import d3d9emu.constants as d3d9
from d3d9emu import D3DXVECTOR3, F2DW, D3DXVec3Project, win32
from d3d9emu.lab.goldens import image_difference

ROOT = Path(__file__).resolve().parent.parent
GOLDEN = ROOT / "tests" / "golden" / "images"
BACKENDS = ("gl", "reference")


def load_sample(name: str) -> ModuleType:
    spec = importlib.util.spec_from_file_location(f"chapter_{name}", ROOT / "samples" / f"{name}.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _png(path: Path) -> np.ndarray:
    return np.asarray(Image.open(path).convert("RGB"))


# (sample, time in ms, back buffer size, golden)
FRAMES = [
    *(("stencil_mirror", t, "160x120", f"stencil_mirror__t{t:04d}") for t in (0, 1000, 2500)),
    ("stencil_mirror", 1500, "320x240", "stencil_mirror_320__t1500"),
    *(("point_sprites", t, "160x120", f"point_sprites_fountain__t{t:04d}") for t in (0, 700, 1500)),
    ("point_sprites", 1000, "320x240", "point_sprites_fountain_320__t1000"),
]


# Tolerance: image_difference's (d3d9emu.lab.goldens, the core goldens' one): at least 99% of pixels within
# 2/255 and at most 0.2% beyond 24/255. Measured: GL equal to real D3D9 on every pixel of the 8 frames but
# one pixel off by 1/255 (the fountain at 320 x 240); the reference within 3/255 on 99.99-100% of the
# mirror's pixels (99.5-99.6% equal) and within 4/255 on the fountain's (99.97% within 2/255, 97% equal).
@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize(("name", "time_ms", "size", "golden"), FRAMES, ids=[f[3] for f in FRAMES])
def test_chapter_sample_matches_real_d3d9(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, backend: str, name: str, time_ms: int, size: str,
    golden: str,
) -> None:
    monkeypatch.setenv("D3D9EMU_BACKEND", backend)
    out = tmp_path / "frame.png"
    assert load_sample(name).main(["--time-ms", str(time_ms), "--size", size, "--out", str(out)]) == 0
    assert image_difference(_png(out), _png(GOLDEN / f"{golden}.png")) is None


class _Spy:
    """Forwards every attribute to ``target``; calls of the methods named in ``hooks`` call the hook with
    the call's arguments first."""

    def __init__(self, target: Any, hooks: dict[str, Callable[..., None]]) -> None:
        self._target = target
        self._hooks = hooks

    def __getattr__(self, name: str) -> Any:
        value = getattr(self._target, name)
        hook = self._hooks.get(name)
        if hook is None:
            return value

        def call(*args: Any) -> Any:
            hook(*args)
            return value(*args)

        return call


MIRROR_STATES = {
    "STENCILENABLE": d3d9.D3DRS_STENCILENABLE, "STENCILFUNC": d3d9.D3DRS_STENCILFUNC,
    "STENCILREF": d3d9.D3DRS_STENCILREF, "STENCILPASS": d3d9.D3DRS_STENCILPASS,
    "STENCILZFAIL": d3d9.D3DRS_STENCILZFAIL, "STENCILFAIL": d3d9.D3DRS_STENCILFAIL,
    "STENCILMASK": d3d9.D3DRS_STENCILMASK, "STENCILWRITEMASK": d3d9.D3DRS_STENCILWRITEMASK,
    "COLORWRITEENABLE": d3d9.D3DRS_COLORWRITEENABLE, "ZWRITEENABLE": d3d9.D3DRS_ZWRITEENABLE,
    "CULLMODE": d3d9.D3DRS_CULLMODE, "ALPHABLENDENABLE": d3d9.D3DRS_ALPHABLENDENABLE,
    "SRCBLEND": d3d9.D3DRS_SRCBLEND, "DESTBLEND": d3d9.D3DRS_DESTBLEND,
}  # fmt: skip


def _mirror_device(size: tuple[int, int], backend: str) -> ModuleType:
    sample = load_sample("stencil_mirror")
    sample.Width, sample.Height = size
    with win32.simulate():
        sample.Device = sample.d3d.InitD3D(sample.GetModuleHandle(None), *size, True, d3d9.D3DDEVTYPE_HAL)
    assert sample.Device.emu.backend.startswith("reference") == (backend == "reference")
    assert sample.Setup()
    return sample


@pytest.fixture(params=BACKENDS)
def mirror(request: pytest.FixtureRequest, monkeypatch: pytest.MonkeyPatch) -> Iterator[ModuleType]:
    monkeypatch.setenv("D3D9EMU_BACKEND", request.param)
    sample = _mirror_device((160, 120), request.param)
    yield sample
    sample.Cleanup()
    sample.Device.Release()


def test_stencil_mirror_has_a_d24s8_depth_stencil_buffer(mirror: ModuleType) -> None:
    pp = mirror.Device.GetSwapChain(0).GetPresentParameters()
    assert (pp.EnableAutoDepthStencil, pp.AutoDepthStencilFormat) == (d3d9.TRUE, d3d9.D3DFMT_D24S8)
    assert (pp.BackBufferWidth, pp.BackBufferHeight) == (160, 120)


def test_stencil_mirror_sets_the_stencil_states_of_each_pass(mirror: ModuleType) -> None:
    """The mirror's second draw writes the stencil only (ALWAYS, REPLACE with 1, colour and depth writes
    off); the reflection is drawn where the stencil EQUALs 1, culled CW, multiplied into the mirror
    (DESTCOLOR, ZERO); afterwards stencil, blending and culling are back to the plain scene's."""
    device = mirror.Device
    seen: list[tuple[str, dict[str, int]]] = []

    def states(what: str) -> Callable[..., None]:
        def record(*args: Any) -> None:
            seen.append((what, {k: device.GetRenderState(v) for k, v in MIRROR_STATES.items()}))

        return record

    mirror.Device = _Spy(device, {"DrawPrimitive": states("room")})
    mirror.Teapot = _Spy(mirror.Teapot, {"DrawSubset": states("teapot")})
    mirror.Display(0.0)
    assert [what for what, _ in seen] == ["room", "room", "room", "teapot", "room", "teapot"]
    plain = {"STENCILENABLE": d3d9.FALSE, "COLORWRITEENABLE": 0xF, "ZWRITEENABLE": d3d9.TRUE,
             "CULLMODE": d3d9.D3DCULL_CCW, "ALPHABLENDENABLE": d3d9.FALSE}  # fmt: skip
    for _, drawn in seen[:4]:
        assert {k: drawn[k] for k in plain} == plain
    stencil_pass = {"STENCILENABLE": d3d9.TRUE, "STENCILFUNC": d3d9.D3DCMP_ALWAYS, "STENCILREF": 1,
                    "STENCILPASS": d3d9.D3DSTENCILOP_REPLACE, "STENCILZFAIL": d3d9.D3DSTENCILOP_KEEP,
                    "STENCILFAIL": d3d9.D3DSTENCILOP_KEEP, "STENCILMASK": 0xFFFFFFFF,
                    "STENCILWRITEMASK": 0xFFFFFFFF, "COLORWRITEENABLE": 0, "ZWRITEENABLE": d3d9.FALSE,
                    "ALPHABLENDENABLE": d3d9.FALSE}  # fmt: skip
    assert {k: seen[4][1][k] for k in stencil_pass} == stencil_pass
    reflection = {"STENCILENABLE": d3d9.TRUE, "STENCILFUNC": d3d9.D3DCMP_EQUAL, "STENCILREF": 1,
                  "STENCILPASS": d3d9.D3DSTENCILOP_KEEP, "COLORWRITEENABLE": 0xF, "ZWRITEENABLE": d3d9.TRUE,
                  "CULLMODE": d3d9.D3DCULL_CW, "ALPHABLENDENABLE": d3d9.TRUE,
                  "SRCBLEND": d3d9.D3DBLEND_DESTCOLOR, "DESTBLEND": d3d9.D3DBLEND_ZERO}  # fmt: skip
    assert {k: seen[5][1][k] for k in reflection} == reflection
    after = {k: device.GetRenderState(MIRROR_STATES[k]) for k in plain}
    assert after == plain


def test_stencil_mirror_reflects_through_the_mirror_plane(mirror: ModuleType) -> None:
    """ReflectedWorld = TeapotWorld * D3DXMatrixReflect(z = 0): z negated, x and y kept."""
    angle = 0.7
    world = np.array(mirror.TeapotWorld(angle).m, dtype=np.float64).reshape(4, 4)
    reflected = np.array(mirror.ReflectedWorld(angle).m, dtype=np.float64).reshape(4, 4)
    # float32 products: within 1e-6
    np.testing.assert_allclose(reflected, world @ np.diag([1.0, 1.0, -1.0, 1.0]), atol=1e-6)
    assert reflected[3, 2] == pytest.approx(-mirror.TEAPOT_POSITION[2], abs=1e-6)  # behind the wall


def _projected(sample: ModuleType, x: float, y: float, z: float) -> tuple[float, float]:
    device = sample.Device
    projection, view = device.GetTransform(d3d9.D3DTS_PROJECTION), device.GetTransform(d3d9.D3DTS_VIEW)
    out = D3DXVec3Project(D3DXVECTOR3(x, y, z), device.GetViewport(), projection, view, np.eye(4))
    return float(out.x), float(out.y)


def _stencil_equals_one(sample: ModuleType) -> np.ndarray:
    """Which pixels hold stencil 1 after a frame: a white pretransformed quad over the whole back buffer,
    drawn where the stencil EQUALs 1 with the depth test off, read back."""
    device = sample.Device
    w, h = sample.Width, sample.Height
    rs = device.SetRenderState
    rs(d3d9.D3DRS_LIGHTING, d3d9.FALSE)
    rs(d3d9.D3DRS_ZFUNC, d3d9.D3DCMP_ALWAYS)
    rs(d3d9.D3DRS_STENCILENABLE, d3d9.TRUE)
    rs(d3d9.D3DRS_STENCILFUNC, d3d9.D3DCMP_EQUAL)
    rs(d3d9.D3DRS_STENCILREF, 1)
    device.Clear(0, None, d3d9.D3DCLEAR_TARGET, 0xFF000000, 1.0, 0)
    quad = np.array([[0, 0, 0.5, 1.0], [w, 0, 0.5, 1.0], [0, h, 0.5, 1.0], [w, h, 0.5, 1.0]], np.float32)
    words = np.column_stack([quad.view(np.uint32), np.full((4, 1), 0xFFFFFFFF, np.uint32)])
    device.SetFVF(d3d9.D3DFVF_XYZRHW | d3d9.D3DFVF_DIFFUSE)
    device.BeginScene()
    device.DrawPrimitiveUP(d3d9.D3DPT_TRIANGLESTRIP, 2, np.ascontiguousarray(words), 20)
    device.EndScene()
    back = np.asarray(device.GetBackBuffer(0, 0, d3d9.D3DBACKBUFFER_TYPE_MONO).to_image().convert("RGB"))
    return (back == 255).all(axis=2)


def test_stencil_mirror_marks_the_visible_mirror_and_not_the_teapot_in_front(mirror: ModuleType) -> None:
    mirror.Display(0.0)
    marked = _stencil_equals_one(mirror)
    x0, y0, x1, y1 = mirror.MIRROR_RECT
    corners = [_projected(mirror, x, y, 0.0) for x in (x0, x1) for y in (y0, y1)]
    xs, ys = [c[0] for c in corners], [c[1] for c in corners]
    inside = np.zeros_like(marked)
    inside[math.floor(min(ys)):math.ceil(max(ys)) + 1, math.floor(min(xs)):math.ceil(max(xs)) + 1] = True
    assert not (marked & ~inside).any()  # nothing outside the mirror's screen box
    # most of the box: the mirror (a trapezoid in perspective) less the teapot's part of it
    assert 0.6 * inside.sum() < marked.sum() < inside.sum()
    # the mirror's upper middle, above the teapot, is marked
    cx, cy = _projected(mirror, 0.0, y1 - 0.2, 0.0)
    assert marked[round(cy), round(cx)]
    # the teapot's body stands in front of the mirror's lower part: the depth test kept its stencil 0
    px, py, pz = mirror.TEAPOT_POSITION
    tx, ty = _projected(mirror, px, py + 0.2, pz)  # a little above the pot's centre
    assert min(xs) < tx < max(xs) and min(ys) < ty < max(ys)
    assert not marked[round(ty), round(tx)]
    # and the wall beside the mirror is unmarked
    wx, wy = _projected(mirror, x1 + 0.5, 0.5, 0.0)
    assert not marked[round(wy), round(wx)]


# --- the fountain -------------------------------------------------------------------------------------

POINT_STATES = {
    "POINTSPRITEENABLE": d3d9.D3DRS_POINTSPRITEENABLE, "POINTSCALEENABLE": d3d9.D3DRS_POINTSCALEENABLE,
    "POINTSIZE": d3d9.D3DRS_POINTSIZE, "POINTSIZE_MIN": d3d9.D3DRS_POINTSIZE_MIN,
    "POINTSIZE_MAX": d3d9.D3DRS_POINTSIZE_MAX, "POINTSCALE_A": d3d9.D3DRS_POINTSCALE_A,
    "POINTSCALE_B": d3d9.D3DRS_POINTSCALE_B, "POINTSCALE_C": d3d9.D3DRS_POINTSCALE_C,
    "ZWRITEENABLE": d3d9.D3DRS_ZWRITEENABLE, "ZENABLE": d3d9.D3DRS_ZENABLE,
    "ALPHABLENDENABLE": d3d9.D3DRS_ALPHABLENDENABLE, "SRCBLEND": d3d9.D3DRS_SRCBLEND,
    "DESTBLEND": d3d9.D3DRS_DESTBLEND, "LIGHTING": d3d9.D3DRS_LIGHTING,
}  # fmt: skip


@pytest.fixture(params=BACKENDS)
def fountain(request: pytest.FixtureRequest, monkeypatch: pytest.MonkeyPatch) -> Iterator[ModuleType]:
    monkeypatch.setenv("D3D9EMU_BACKEND", request.param)
    sample = load_sample("point_sprites")
    sample.Width, sample.Height = 160, 120
    with win32.simulate():
        sample.Device = sample.d3d.InitD3D(sample.GetModuleHandle(None), 160, 120, True, d3d9.D3DDEVTYPE_HAL)
    assert sample.Setup()
    yield sample
    sample.Cleanup()
    sample.Device.Release()


def test_point_sprites_sets_the_point_states_at_its_point_list(fountain: ModuleType) -> None:
    device = fountain.Device
    seen: list[tuple[int, int, int, dict[str, int], list[int]]] = []

    def record(primitive: int, start: int, count: int) -> None:
        stage = [device.GetTextureStageState(0, s) for s in (d3d9.D3DTSS_COLOROP, d3d9.D3DTSS_COLORARG1,
                 d3d9.D3DTSS_COLORARG2, d3d9.D3DTSS_ALPHAOP, d3d9.D3DTSS_ALPHAARG1, d3d9.D3DTSS_ALPHAARG2)]
        seen.append((primitive, start, count, {k: device.GetRenderState(v) for k, v in POINT_STATES.items()},
                     stage))  # fmt: skip

    fountain.Device = _Spy(device, {"DrawPrimitive": record})
    fountain.Display(0.5)
    assert [(p, s, c) for p, s, c, _, _ in seen] == [(d3d9.D3DPT_TRIANGLELIST, 0, 2),
                                                     (d3d9.D3DPT_POINTLIST, 0, 300)]  # fmt: skip
    floor, points = seen[0][3], seen[1][3]
    assert (floor["POINTSPRITEENABLE"], floor["ZWRITEENABLE"], floor["ALPHABLENDENABLE"]) == (0, 1, 0)
    assert points == {
        "POINTSPRITEENABLE": d3d9.TRUE, "POINTSCALEENABLE": d3d9.TRUE, "POINTSIZE": F2DW(0.16),
        "POINTSIZE_MIN": F2DW(2.0), "POINTSIZE_MAX": F2DW(48.0), "POINTSCALE_A": F2DW(0.0),
        "POINTSCALE_B": F2DW(0.0), "POINTSCALE_C": F2DW(1.0), "ZWRITEENABLE": d3d9.FALSE,
        "ZENABLE": d3d9.D3DZB_TRUE, "ALPHABLENDENABLE": d3d9.TRUE, "SRCBLEND": d3d9.D3DBLEND_SRCALPHA,
        "DESTBLEND": d3d9.D3DBLEND_ONE, "LIGHTING": d3d9.FALSE,
    }  # fmt: skip
    assert seen[1][4] == [d3d9.D3DTOP_MODULATE, d3d9.D3DTA_TEXTURE, d3d9.D3DTA_DIFFUSE,
                          d3d9.D3DTOP_MODULATE, d3d9.D3DTA_TEXTURE, d3d9.D3DTA_DIFFUSE]  # fmt: skip
    # afterwards: no sprites, depth writes and no blending, as the floor is drawn
    assert device.GetRenderState(d3d9.D3DRS_POINTSPRITEENABLE) == d3d9.FALSE
    assert device.GetRenderState(d3d9.D3DRS_ZWRITEENABLE) == d3d9.TRUE
    assert device.GetRenderState(d3d9.D3DRS_ALPHABLENDENABLE) == d3d9.FALSE


def test_point_sprites_buffer_is_a_dynamic_points_buffer(fountain: ModuleType) -> None:
    desc = fountain.VB.GetDesc()
    usage = d3d9.D3DUSAGE_DYNAMIC | d3d9.D3DUSAGE_POINTS | d3d9.D3DUSAGE_WRITEONLY
    assert (desc.Usage & usage, desc.Pool, desc.FVF) == (usage, d3d9.D3DPOOL_DEFAULT, fountain.FVF)
    assert desc.Size == 300 * 16


def test_point_sprites_blob_is_white_with_a_round_soft_alpha(fountain: ModuleType) -> None:
    rect = fountain.Tex.LockRect(0, None, d3d9.D3DLOCK_READONLY)
    texels = rect.pBits.view(np.uint32)[:16, :16].copy()
    fountain.Tex.UnlockRect(0)
    assert (texels & 0xFFFFFF == 0xFFFFFF).all()
    alpha = texels >> 24
    # (1 - r^2)^2 with r the distance from the centre (7.5, 7.5) over 8 texels: at (7, 7) r^2 = 1/128
    assert alpha[7, 7] == alpha[8, 8] == round(255 * (1 - 1 / 128) ** 2) == 251
    assert alpha[0, 0] == alpha[15, 15] == alpha[0, 15] == 0  # the corners lie outside the circle
    assert (alpha == alpha.T).all() and (alpha == alpha[::-1, ::-1]).all()  # round: symmetric
    assert (np.diff(alpha[7, 8:].astype(int)) <= 0).all()  # falling from the centre outwards


def test_point_sprites_particles_are_seeded_and_follow_their_throw() -> None:
    sample = load_sample("point_sprites")
    again = sample.MakeParticles()
    assert len(sample.PARTICLES) == 300
    assert [(a.velocity.x, a.lifeTime, a.phase) for a in again] == [
        (a.velocity.x, a.lifeTime, a.phase) for a in sample.PARTICLES]
    t = 0.9
    vertices = sample.ParticleVertices(t)
    for i in (0, 17, 299):
        a = sample.PARTICLES[i]
        age = (t + a.phase) % a.lifeTime
        v = np.array([a.velocity.x, a.velocity.y, a.velocity.z])
        expected = v * age + 0.5 * np.array(sample.Gravity) * age * age
        np.testing.assert_allclose(vertices[i]["position"], expected, atol=1e-5)  # float32 positions
        alpha = int(vertices[i]["diffuse"]) >> 24
        assert alpha == round(255 * (1 - age / a.lifeTime))  # fading with age


def test_point_sprites_sizes_stay_below_pointsize_max() -> None:
    """Vh * POINTSIZE / De (A = B = 0, C = 1) at 320 x 240 for every particle at several times: below
    POINTSIZE_MAX 48, so neither the clamp nor Wine's unclamped default 64 (vertexops.py) decides a size;
    every particle is in front of the near plane."""
    sample = load_sample("point_sprites")
    eye = np.array(sample.EYE)
    for t in np.linspace(0.0, 3.0, 13):
        distances = np.linalg.norm(sample.ParticleVertices(float(t))["position"] - eye, axis=1)
        sizes = 240 * sample.PointSize / distances
        assert distances.min() > 1.0
        assert sizes.max() < sample.PointSizeMax


@pytest.mark.parametrize("name", ["stencil_mirror", "point_sprites"])
def test_chapter_sample_writes_frames_a_gif_and_runs_its_message_loop(tmp_path: Path, name: str) -> None:
    sample = load_sample(name)
    assert sample.main(["--frames", "3", "--fps", "10", "--size", "48x36", "--out", str(tmp_path / "f"),
                        "--gif", str(tmp_path / "a.gif")]) == 0  # fmt: skip
    assert len(list((tmp_path / "f").iterdir())) == 3
    assert Image.open(tmp_path / "a.gif").n_frames == 3
    window_gif = tmp_path / "w.gif"
    assert load_sample(name).main(["--window", "--frames", "4", "--gif", str(window_gif)]) == 0
    assert Image.open(window_gif).n_frames == 4
