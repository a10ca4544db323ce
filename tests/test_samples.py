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
