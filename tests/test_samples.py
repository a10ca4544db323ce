"""The samples run and draw what real Direct3D 9 drew for the same program (tests/golden/images)."""

from __future__ import annotations

import importlib.util
from pathlib import Path
from types import ModuleType

import numpy as np
import pytest
from PIL import Image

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


@pytest.mark.parametrize(("time_ms", "size", "golden"), [
    (0, 300, "tut04_300__t0000"), (1000, 160, "tut04__t1000"), (2500, 160, "tut04__t2500"),
    (6000, 160, "tut04__t6000"),
])
def test_tut04_lights_matches_real_d3d9(tmp_path: Path, time_ms: int, size: int, golden: str) -> None:
    out = tmp_path / "frame.png"
    assert load_sample("tut04_lights").main(["--time-ms", str(time_ms), "--size", f"{size}x{size}",
                                             "--out", str(out)]) == 0
    assert image_difference(_png(out), _png(GOLDEN / f"{golden}.png")) is None


def test_tut04_lights_writes_frames_and_a_gif(tmp_path: Path) -> None:
    sample = load_sample("tut04_lights")
    assert sample.main(["--frames", "3", "--fps", "10", "--size", "32x32", "--out", str(tmp_path / "f"),
                        "--gif", str(tmp_path / "a.gif")]) == 0
    assert sorted(p.name for p in (tmp_path / "f").iterdir()) == ["tut04_0000.png", "tut04_0001.png",
                                                                  "tut04_0002.png"]
    assert Image.open(tmp_path / "a.gif").n_frames == 3


def test_tut04_default_output_is_tut04_lights_png(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)
    assert load_sample("tut04_lights").main([]) == 0
    assert _png(tmp_path / "tut04_lights.png").shape == (300, 300, 3)


@pytest.mark.parametrize(
    ("time_ms", "golden"), [(0, "lecture_exercise__t0000"), (800, "lecture_exercise__t0800")]
)
def test_lecture_exercise_matches_real_d3d9(tmp_path: Path, time_ms: int, golden: str) -> None:
    out = tmp_path / "cube.png"
    assert load_sample("lecture_exercise").main(["--time-ms", str(time_ms), "--size", "160x120",
                                                 "--out", str(out)]) == 0
    assert image_difference(_png(out), _png(GOLDEN / f"{golden}.png")) is None


# --- the textured samples: Tutorial 5 and the lecture's cube, textured -------------------------------
# Tolerance: image_difference's (d3d9emu.lab.goldens): at least 99% of pixels within 2/255 and at most 0.2%
# beyond 24/255. Measured: GL within 2/255 everywhere (99.7-100% of pixels exact); the reference backend
# differs by more than 2/255 on at most 0.18% of Tut05's pixels (texel boundaries of the point-sampled
# stand-in texture, where its float64 coordinates fall on the other side of a texel edge from llvmpipe's).
TUT05_GOLDENS = [
    *((False, t, 160, f"tut05__t{t:04d}") for t in (0, 1000, 2500, 6000)),
    *((True, t, 160, f"tut05_tci__t{t:04d}") for t in (0, 1000, 2500, 6000)),
    (False, 0, 300, "tut05_300__t0000"),
    (True, 0, 300, "tut05_300__tci_t0000"),
]


@pytest.mark.parametrize("backend", ["gl", "reference"])
@pytest.mark.parametrize(("tci", "time_ms", "size", "golden"), TUT05_GOLDENS)
def test_tut05_textures_matches_real_d3d9(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, backend: str, tci: bool, time_ms: int, size: int,
    golden: str,
) -> None:
    monkeypatch.chdir(tmp_path)  # the stand-in banana.bmp is written here
    monkeypatch.setenv("D3D9EMU_BACKEND", backend)
    out = tmp_path / "frame.png"
    args = ["--time-ms", str(time_ms), "--size", f"{size}x{size}", "--out", str(out)]
    assert load_sample("tut05_textures").main(["--tci", *args] if tci else args) == 0
    assert image_difference(_png(out), _png(GOLDEN / f"{golden}.png")) is None


def test_tut05_writes_the_stand_in_texture_the_goldens_load(tmp_path: Path,
                                                           monkeypatch: pytest.MonkeyPatch) -> None:
    """The oracle's scenes load tests/golden/textures/tut05_banana.bmp: the very file the sample writes."""
    monkeypatch.chdir(tmp_path)
    assert load_sample("tut05_textures").main(["--size", "16x16"]) == 0
    written = (tmp_path / "banana.bmp").read_bytes()
    assert written == (ROOT / "tests" / "golden" / "textures" / "tut05_banana.bmp").read_bytes()
    image = np.asarray(Image.open(tmp_path / "banana.bmp"))
    assert image.shape == (128, 128, 3)
    # top row, between two stripes (x = 16): yellow (240, 190 + 40 * 16 / 127, 40); on a stripe (x = 0)
    # 0.65 of that; the bottom row brown (150, 80 + 40 * 16 / 127, 20)
    assert image[0, 16].tolist() == [240, 195, 40]
    assert image[0, 0].tolist() == [156, 124, 26]
    assert image[127, 16].tolist() == [150, 85, 20]


def test_tut05_loads_banana_bmp_from_the_parent_folder_as_the_sdk_does(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """InitGeometry tries banana.bmp, then ..\\banana.bmp; a file found there is used and none written."""
    Image.new("RGB", (4, 4), (255, 0, 0)).save(tmp_path / "banana.bmp")
    (tmp_path / "run").mkdir()
    monkeypatch.chdir(tmp_path / "run")
    out = tmp_path / "red.png"
    assert load_sample("tut05_textures").main(["--size", "64x64", "--out", str(out)]) == 0
    assert not (tmp_path / "run" / "banana.bmp").exists()
    frame = _png(out)
    assert tuple(frame[2, 2]) == (0, 0, 255)  # the clear colour
    # every pixel of the cylinder: the red texel times a diffuse grey between 0x80 (top) and 0xff (bottom)
    column = frame[:, 32]
    cylinder = column[(column != (0, 0, 255)).any(axis=1)]
    assert len(cylinder) > 20
    assert (cylinder[:, 1:] == 0).all() and cylinder[:, 0].min() >= 0x80 and cylinder[:, 0].max() >= 0xF0


def test_tut05_tci_branch_generates_coordinates_from_camera_space_positions(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(tmp_path)
    sample = load_sample("tut05_textures")
    sample.preprocess(True)
    assert sample.D3DFVF_CUSTOMVERTEX == sample.D3DFVF_XYZ | sample.D3DFVF_DIFFUSE
    assert sample.sizeof(sample.CUSTOMVERTEX) == 16
    assert sample.InitD3D((32, 32)) == sample.S_OK and sample.InitGeometry() == sample.S_OK
    sample.render_frame(0.0)
    device = sample.g_pd3dDevice
    tci = device.GetTextureStageState(0, sample.D3DTSS_TEXCOORDINDEX)
    assert tci == sample.D3DTSS_TCI_CAMERASPACEPOSITION
    assert device.GetTextureStageState(0, sample.D3DTSS_TEXTURETRANSFORMFLAGS) == sample.D3DTTFF_COUNT2
    matrix = device.GetTransform(sample.D3DTS_TEXTURE0)
    assert (matrix._11, matrix._22, matrix._41, matrix._42) == (0.25, -0.25, 0.5, 0.5)
    sample.Cleanup()


def test_tut05_vertex_buffer_holds_the_sdks_texture_coordinates(tmp_path: Path,
                                                                 monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)
    sample = load_sample("tut05_textures")
    assert sample.InitD3D((16, 16)) == sample.S_OK and sample.InitGeometry() == sample.S_OK
    vertices = sample.g_pVB.Lock(0, 0, sample.D3DLOCK_READONLY)
    assert vertices.dtype.names == ("position", "diffuse", "tex0")
    assert vertices[98].tex0.tolist() == [1.0, 1.0] and vertices[99].tex0.tolist() == [1.0, 0.0]
    assert vertices[2].tex0[0] == np.float32(1 / 49)
    assert (int(vertices[0].diffuse), int(vertices[1].diffuse)) == (0xFFFFFFFF, 0xFF808080)
    sample.g_pVB.Unlock()
    sample.Cleanup()


def test_tut05_writes_frames_a_gif_and_runs_its_message_loop(tmp_path: Path,
                                                            monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)
    sample = load_sample("tut05_textures")
    assert sample.main(["--frames", "2", "--fps", "10", "--size", "32x32", "--out", str(tmp_path / "f"),
                        "--gif", str(tmp_path / "a.gif")]) == 0  # fmt: skip
    assert sorted(p.name for p in (tmp_path / "f").iterdir()) == ["tut05_0000.png", "tut05_0001.png"]
    assert Image.open(tmp_path / "a.gif").n_frames == 2
    assert load_sample("tut05_textures").main(
        ["--window", "--frames", "3", "--gif", str(tmp_path / "w.gif")]
    ) == 0
    assert Image.open(tmp_path / "w.gif").n_frames == 3


@pytest.mark.parametrize("backend", ["gl", "reference"])
@pytest.mark.parametrize(
    ("time_ms", "golden"), [(0, "lecture_textured__t0000"), (800, "lecture_textured__t0800")]
)
def test_lecture_textured_matches_real_d3d9(tmp_path: Path, monkeypatch: pytest.MonkeyPatch, backend: str,
                                            time_ms: int, golden: str) -> None:  # fmt: skip
    monkeypatch.setenv("D3D9EMU_BACKEND", backend)
    out = tmp_path / "crate.png"
    assert load_sample("lecture_textured").main(["--time-ms", str(time_ms), "--size", "160x120",
                                                 "--out", str(out)]) == 0  # fmt: skip
    assert image_difference(_png(out), _png(GOLDEN / f"{golden}.png")) is None


def test_lecture_textured_fills_every_mip_level_through_pitch() -> None:
    from d3d9emu import win32

    sample = load_sample("lecture_textured")
    with win32.simulate():
        sample.Device = sample.d3d.InitD3D(sample.GetModuleHandle(None), 32, 32, True, sample.D3DDEVTYPE_HAL)
        sample.Setup()
        texture = sample.Tex
        assert texture.GetLevelCount() == 7  # 64x64 down to 1x1
        expected = sample.crate_levels(7)
        for level, texels in enumerate(expected):
            rect = texture.LockRect(level, None, sample.D3DLOCK_READONLY)
            assert rect.Pitch >= 4 * texels.shape[1]
            assert np.array_equal(rect.pBits.view(np.uint32)[:, : texels.shape[1]], texels)
            texture.UnlockRect(level)
        # each level the 2x2 box average of the one above: the 1x1 level is the whole texture's mean blue,
        # within the rounding of six halvings (at most 1 per level)
        assert abs((int(expected[6][0, 0]) & 0xFF) - float(np.mean(expected[0] & 0xFF))) <= 3
        sample.Cleanup()
        sample.Device.Release()
