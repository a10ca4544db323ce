"""The SDK's Tutorials 1 "CreateDevice", 2 "Vertices" and 3 "Matrices" (samples/tut01_create_device.py,
tut02_vertices.py, tut03_matrices.py) draw what real Direct3D 9 drew for the same program: the goldens are
tests/golden/images/tut01*, tut02*, tut03*, captured from the oracle by tests/golden/make_goldens.py from
the scenes of tests/golden/authoring/samples_sdk.py (the samples' own vertices and SetupMatrices)."""

from __future__ import annotations

import importlib.util
import math
from pathlib import Path
from types import ModuleType

import numpy as np
import pytest
from PIL import Image

from d3d9emu import win32
from d3d9emu.lab.goldens import image_difference

ROOT = Path(__file__).resolve().parent.parent
GOLDEN = ROOT / "tests" / "golden" / "images"


def load_sample(name: str) -> ModuleType:
    spec = importlib.util.spec_from_file_location(f"sample_{name}", ROOT / "samples" / f"{name}.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _png(path: Path) -> np.ndarray:
    return np.asarray(Image.open(path).convert("RGB"))


# (sample, timeGetTime(), back buffer size, golden)
FRAMES = [
    ("tut01_create_device", 0, "300x300", "tut01__t0000"),
    ("tut01_create_device", 1000, "300x300", "tut01__t1000"),
    ("tut01_create_device", 0, "160x120", "tut01_160x120__t0000"),
    ("tut02_vertices", 0, "300x300", "tut02__t0000"),
    ("tut02_vertices", 1000, "300x300", "tut02__t1000"),
    ("tut02_vertices", 0, "160x160", "tut02_160__t0000"),
    ("tut02_vertices", 0, "400x300", "tut02_400x300__t0000"),
    *(("tut03_matrices", t, "160x160", f"tut03__t{t:04d}") for t in (0, 150, 400, 600, 875)),
    ("tut03_matrices", 0, "300x300", "tut03_300__t0000"),
    ("tut03_matrices", 2150, "300x300", "tut03_300__t2150"),
    ("tut03_matrices", 400, "400x300", "tut03_400x300__t0400"),
]


# Tolerance: image_difference's (d3d9emu.lab.goldens, the core goldens' one): at least 99% of pixels within
# 2/255 and at most 0.2% beyond 24/255. Measured: both backends within 1/255 on every pixel of all 15
# frames; GL equal on 99.5-100% of pixels (Tut01 and Tut03 exactly), the reference on 99.4-100%.
@pytest.mark.parametrize("backend", ["gl", "reference"])
@pytest.mark.parametrize(("name", "time_ms", "size", "golden"), FRAMES, ids=[f[3] for f in FRAMES])
def test_sdk_tutorial_matches_real_d3d9(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, backend: str, name: str, time_ms: int, size: str,
    golden: str,
) -> None:
    monkeypatch.setenv("D3D9EMU_BACKEND", backend)
    out = tmp_path / "frame.png"
    assert load_sample(name).main(["--time-ms", str(time_ms), "--size", size, "--out", str(out)]) == 0
    assert image_difference(_png(out), _png(GOLDEN / f"{golden}.png")) is None


def test_tut01_clears_to_blue_and_writes_tut01_create_device_png(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(tmp_path)
    assert load_sample("tut01_create_device").main([]) == 0
    frame = _png(tmp_path / "tut01_create_device.png")
    assert frame.shape == (300, 300, 3)
    assert (frame == (0, 0, 255)).all()


def test_tut01_render_without_a_device_does_nothing() -> None:
    """Render() returns at once while g_pd3dDevice is NULL, as the SDK's does."""
    sample = load_sample("tut01_create_device")
    assert sample.g_pd3dDevice is None
    sample.Render()
    assert sample.g_pd3dDevice is None


def test_tut01_message_loop_paints_once_on_wm_paint(tmp_path: Path) -> None:
    """Tutorial 1 waits in GetMessage and renders on WM_PAINT, then validates the window: however many
    frames the run allows, one is presented (UpdateWindow's paint), and the loop ends when the window
    closes."""
    sample = load_sample("tut01_create_device")
    with win32.simulate(frames=5, record=True) as desktop:
        assert sample.wWinMain(sample.GetModuleHandle(None), None, "", sample.SW_SHOWDEFAULT) == 0
    assert desktop.frame_count == 1 and len(desktop.frames) == 1
    assert desktop.windows == []
    frame = np.asarray(desktop.frames[0].convert("RGB"))
    assert frame.shape == (300, 300, 3) and (frame == (0, 0, 255)).all()
    gif = tmp_path / "w.gif"
    assert load_sample("tut01_create_device").main(["--window", "--frames", "5", "--gif", str(gif)]) == 0
    assert Image.open(gif).n_frames == 1


def test_tut02_vertex_buffer_holds_the_sdks_triangle() -> None:
    sample = load_sample("tut02_vertices")
    assert sample.D3DFVF_CUSTOMVERTEX == sample.D3DFVF_XYZRHW | sample.D3DFVF_DIFFUSE
    assert sample.sizeof(sample.CUSTOMVERTEX) == 20
    assert sample.InitD3D((32, 32)) == sample.S_OK and sample.InitVB() == sample.S_OK
    vertices = sample.g_pVB.Lock(0, 0, sample.D3DLOCK_READONLY)
    assert vertices.position.tolist() == [[150.0, 50.0, 0.5], [250.0, 250.0, 0.5], [50.0, 250.0, 0.5]]
    assert vertices.rhw.tolist() == [1.0, 1.0, 1.0]
    assert [int(c) for c in vertices.diffuse] == [0xFFFF0000, 0xFF00FF00, 0xFF00FFFF]
    sample.g_pVB.Unlock()
    sample.Cleanup()


def test_tut02_draws_its_vertex_colours_at_its_pixels(tmp_path: Path) -> None:
    out = tmp_path / "f.png"
    assert load_sample("tut02_vertices").main(["--out", str(out)]) == 0
    frame = _png(out).astype(int)
    # a pixel a little inside each corner is nearly that vertex's colour; outside, the clear colour
    for (x, y), colour in (((150, 56), (255, 0, 0)), ((244, 247), (0, 255, 0)), ((56, 247), (0, 255, 255))):
        assert np.abs(frame[y, x] - colour).max() <= 16, (x, y, frame[y, x])
    assert frame[20, 20].tolist() == [0, 0, 255] and frame[280, 280].tolist() == [0, 0, 255]


def test_tut02_writes_frames_a_gif_and_runs_its_message_loop(tmp_path: Path) -> None:
    sample = load_sample("tut02_vertices")
    assert sample.main(["--frames", "2", "--fps", "10", "--size", "32x32", "--out", str(tmp_path / "f"),
                        "--gif", str(tmp_path / "a.gif")]) == 0  # fmt: skip
    assert sorted(p.name for p in (tmp_path / "f").iterdir()) == ["tut02_0000.png", "tut02_0001.png"]
    # the two frames are equal, and GIF writing merges equal frames: one frame shown for both periods
    gif = Image.open(tmp_path / "a.gif")
    assert (gif.n_frames, gif.info["duration"]) == (1, 200)
    # the loop renders whenever no message waits (PeekMessage), once per frame of the run
    sample = load_sample("tut02_vertices")
    with win32.simulate(frames=3, record=True) as desktop:
        assert sample.wWinMain(sample.GetModuleHandle(None), None, "", sample.SW_SHOWDEFAULT) == 0
    assert desktop.frame_count == 3 and len(desktop.frames) == 3
    # Tolerance: image_difference's, as above
    last = np.asarray(desktop.frames[2].convert("RGB"))
    assert image_difference(last, _png(GOLDEN / "tut02__t0000.png")) is None


def test_tut03_sets_the_sdks_states_and_has_no_depth_buffer() -> None:
    sample = load_sample("tut03_matrices")
    assert sample.D3DFVF_CUSTOMVERTEX == sample.D3DFVF_XYZ | sample.D3DFVF_DIFFUSE
    assert sample.InitD3D((32, 32)) == sample.S_OK and sample.InitGeometry() == sample.S_OK
    device = sample.g_pd3dDevice
    assert device.GetRenderState(sample.D3DRS_CULLMODE) == sample.D3DCULL_NONE
    assert device.GetRenderState(sample.D3DRS_LIGHTING) == sample.FALSE
    # no EnableAutoDepthStencil: D3D9 starts such a device with depth testing off (the golden scenes set it)
    assert device.GetRenderState(sample.D3DRS_ZENABLE) == sample.D3DZB_FALSE
    vertices = sample.g_pVB.Lock(0, 0, sample.D3DLOCK_READONLY)
    assert vertices.position.tolist() == [[-1.0, -1.0, 0.0], [1.0, -1.0, 0.0], [0.0, 1.0, 0.0]]
    assert [int(c) for c in vertices.diffuse] == [0xFFFF0000, 0xFF0000FF, 0xFFFFFFFF]
    sample.g_pVB.Unlock()
    sample.Cleanup()


@pytest.mark.parametrize(("time_ms", "angle"), [(0, 0.0), (250, math.pi / 2), (1250, math.pi / 2),
                                                (875, 1.75 * math.pi), (10_400, 0.8 * math.pi)])
def test_tut03_world_turns_once_a_second_about_y(time_ms: int, angle: float) -> None:
    """SetupMatrices: iTime = timeGetTime() % 1000, fAngle = iTime * 2 pi / 1000, D3DXMatrixRotationY."""
    sample = load_sample("tut03_matrices")
    assert sample.InitD3D((32, 32)) == sample.S_OK
    with win32.simulate(start_ms=time_ms):
        sample.SetupMatrices()
    world = sample.g_pd3dDevice.GetTransform(sample.D3DTS_WORLD)
    # float32 matrix entries: within 1e-6 of the double-precision angle's cosine and sine
    assert world._11 == pytest.approx(math.cos(angle), abs=1e-6)
    assert world._13 == pytest.approx(-math.sin(angle), abs=1e-6)
    assert world._31 == pytest.approx(math.sin(angle), abs=1e-6)
    assert (world._22, world._44) == (1.0, 1.0)
    view = sample.g_pd3dDevice.GetTransform(sample.D3DTS_VIEW)
    assert view._43 == pytest.approx(math.sqrt(34.0), abs=1e-5)  # the eye (0, 3, -5) is sqrt(34) away
    projection = sample.g_pd3dDevice.GetTransform(sample.D3DTS_PROJECTION)
    assert projection._11 == pytest.approx(1 / math.tan(math.pi / 8), abs=1e-5)
    assert projection._33 == pytest.approx(100.0 / 99.0, abs=1e-6)
    sample.Cleanup()


@pytest.mark.parametrize("backend", ["gl", "reference"])
def test_tut03_repeats_every_second(tmp_path: Path, monkeypatch: pytest.MonkeyPatch, backend: str) -> None:
    """t = 3150 ms is the frame of t = 150 ms: the real D3D9's."""
    monkeypatch.setenv("D3D9EMU_BACKEND", backend)
    out = tmp_path / "f.png"
    args = ["--time-ms", "3150", "--size", "160x160", "--out", str(out)]
    assert load_sample("tut03_matrices").main(args) == 0
    # Tolerance: image_difference's, as above
    assert image_difference(_png(out), _png(GOLDEN / "tut03__t0150.png")) is None


def test_tut03_writes_frames_a_gif_and_runs_its_message_loop(tmp_path: Path) -> None:
    sample = load_sample("tut03_matrices")
    assert sample.main(["--frames", "3", "--fps", "10", "--size", "32x32", "--out", str(tmp_path / "f"),
                        "--gif", str(tmp_path / "a.gif")]) == 0  # fmt: skip
    assert sorted(p.name for p in (tmp_path / "f").iterdir()) == ["tut03_0000.png", "tut03_0001.png",
                                                                  "tut03_0002.png"]  # fmt: skip
    gif = Image.open(tmp_path / "a.gif")
    assert gif.n_frames == 3
    window_gif = tmp_path / "w.gif"
    assert load_sample("tut03_matrices").main(["--window", "--frames", "4", "--gif", str(window_gif)]) == 0
    assert Image.open(window_gif).n_frames == 4
