"""Tutorial 6 draws what real Direct3D 9 with D3DX drew for the same program and files: the goldens in
tests/oracle/tut06 come from tests/oracle/tut06_capture.c, the SDK's C code loading the very Tiger.x and
tiger.bmp the sample writes with real D3DXLoadMeshFromX and D3DXCreateTextureFromFile
(tests/oracle/capture_tut06.py)."""

from __future__ import annotations

import importlib.util
from pathlib import Path
from types import ModuleType

import numpy as np
import pytest
from PIL import Image

from d3d9emu.lab.goldens import image_difference

ROOT = Path(__file__).resolve().parent.parent
GOLDEN = ROOT / "tests" / "oracle" / "tut06"


def load_sample() -> ModuleType:
    spec = importlib.util.spec_from_file_location("sample_tut06", ROOT / "samples" / "tut06_meshes.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _png(path: Path) -> np.ndarray:
    return np.asarray(Image.open(path).convert("RGB"))


# Tolerance: image_difference's (d3d9emu.lab.goldens): at least 99% of pixels within 2/255 and at most 0.2%
# beyond 24/255. Measured: both backends equal the oracle's frames exactly at 160x160, t = 1000 ms.
FRAMES = [(160, t) for t in (0, 1000, 2500, 6000)] + [(300, 0), (300, 4000)]


@pytest.mark.parametrize("backend", ["gl", "reference"])
@pytest.mark.parametrize(("size", "time_ms"), FRAMES)
def test_tut06_meshes_matches_real_d3d9(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, backend: str, size: int, time_ms: int
) -> None:
    monkeypatch.chdir(tmp_path)  # the stand-in Tiger.x and tiger.bmp are written here
    monkeypatch.setenv("D3D9EMU_BACKEND", backend)
    out = tmp_path / "frame.png"
    args = ["--time-ms", str(time_ms), "--size", f"{size}x{size}", "--out", str(out)]
    assert load_sample().main(args) == 0
    assert image_difference(_png(out), _png(GOLDEN / f"tut06_{size}__t{time_ms:04d}.png")) is None


def test_tut06_writes_its_stand_ins_and_draws_every_subset(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(tmp_path)
    sample = load_sample()
    assert sample.main(["--size", "160x160", "--out", str(tmp_path / "f.png")]) == 0
    assert (tmp_path / "Tiger.x").read_text().startswith("xof 0303txt 0032")
    assert np.asarray(Image.open(tmp_path / "tiger.bmp")).shape == (128, 128, 3)
    assert sample.g_dwNumMaterials == 4
    frame = _png(tmp_path / "f.png")
    # the black eyes' material (diffuse 0.05 grey as ambient under white ambient light: 13/255) shows
    assert ((frame == (13, 13, 13)).all(axis=2)).sum() > 4
    assert tuple(frame[2, 2]) == (0, 0, 255)


def test_tut06_finds_tiger_x_and_its_texture_in_the_parent_folder(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """InitGeometry tries Tiger.x, then ..\\Tiger.x; the texture likewise; nothing is written then."""
    sample = load_sample()
    sample.write_stand_ins(str(tmp_path))
    (tmp_path / "run").mkdir()
    monkeypatch.chdir(tmp_path / "run")
    out = tmp_path / "parent.png"
    assert sample.main(["--size", "160x160", "--time-ms", "1000", "--out", str(out)]) == 0
    assert list((tmp_path / "run").iterdir()) == []
    assert sample.g_pMeshTextures[0] is not None
    assert image_difference(_png(out), _png(GOLDEN / "tut06_160__t1000.png")) is None
