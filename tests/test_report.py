"""``python -m d3d9emu.lab.report --quick``: it runs, writes its files, its numbers agree with other tests.

What is asserted, and why:

- GL against the reference (table 1): on every scene at least 97% of the drawn pixels are within 1/255
  in all three channels, and at least 99% of the pixels away from triangle edges where a scene has 50 or
  more of them. Away from edges is the measure of test_reference's random scenes (99.5% asserted there,
  on larger interiors); at --quick sizes a dense mesh has hardly any interior, and edge pixels may
  legitimately differ where llvmpipe's and the reference's coverage of a shared edge disagree, hence the
  looser overall bound.
- Shading methods (table 2): flat shading's error is above Gouraud's at every tessellation of the sphere
  (a constant colour per triangle against a linear one), Gouraud's error falls at every step of
  tessellation on both shapes, and per-pixel lighting is no worse than Gouraud (the same geometry, the
  lighting evaluated where it is seen).
- The two backends give the same table-2 errors to within 0.1/255, as table 1 says they agree.
"""

from __future__ import annotations

import csv
import importlib.util
import json
import sys
from pathlib import Path
from typing import Any

import pytest

from d3d9emu.lab import report


@pytest.fixture(scope="module")
def quick(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, dict[str, Any]]:
    out = tmp_path_factory.mktemp("report")
    assert report.main(["--quick", "--out", str(out)]) == 0
    return out, json.loads((out / "report.json").read_text(encoding="utf-8"))


def test_files_written(quick: tuple[Path, dict[str, Any]]) -> None:
    out, results = quick
    for name in ("report.md", "table1.csv", "table2.csv", "slopes.csv", "report.json"):
        assert (out / name).stat().st_size > 0, name
    if importlib.util.find_spec("matplotlib") is not None:
        assert (out / "accuracy.png").stat().st_size > 1000
    text = (out / "report.md").read_text(encoding="utf-8")
    assert results["gl_renderer"] in text and "Table 1" in text and "Table 2" in text
    with (out / "table2.csv").open(encoding="utf-8") as rows:
        assert len(list(csv.DictReader(rows))) == len(results["table2"])
    assert results["quick"] and results["seconds"] < 60


def test_gl_agrees_with_reference_on_table1_scenes(quick: tuple[Path, dict[str, Any]]) -> None:
    _, results = quick
    names = {row["scene"] for row in results["table1"]}
    assert {"tut04_t0", "lecture_t0", "fog_table", "lights_8", "dense_mesh"} <= names
    for row in results["table1"]:
        assert row["pixels"] > 500, row["scene"]
        assert row["within_1"] >= 0.97, f"{row['scene']}: {row['within_1']:.2%} of drawn pixels within 1/255"
        if row["interior_pixels"] >= 50:
            assert row["within_1_interior"] >= 0.99, (
                f"{row['scene']}: {row['within_1_interior']:.2%} of interior pixels within 1/255"
            )
        assert row["gl_ms"] > 0 and row["reference_ms"] > 0


def _errors(results: dict[str, Any], shape: str, light: str, backend: str, method: str) -> list[float]:
    rows = [r for r in results["table2"]
            if (r["object"], r["light"], r["backend"], r["method"]) == (shape, light, backend, method)]
    rows.sort(key=lambda r: r["triangles"])
    return [r["mean_abs"] for r in rows]


def test_shading_methods_order_and_convergence(quick: tuple[Path, dict[str, Any]]) -> None:
    _, results = quick
    lights = sorted({r["light"] for r in results["table2"]})
    assert lights == ["directional", "point", "spot"]
    for backend in report.BACKENDS:
        for light in lights:
            flat = _errors(results, "sphere", light, backend, "flat")
            gouraud = _errors(results, "sphere", light, backend, "gouraud")
            assert len(flat) >= 3 and all(f > g for f, g in zip(flat, gouraud, strict=True)), (backend, light)
            for shape in ("sphere", "torus"):
                gouraud = _errors(results, shape, light, backend, "gouraud")
                per_pixel = _errors(results, shape, light, backend, "per-pixel")
                falling = all(a > b for a, b in zip(gouraud, gouraud[1:], strict=False))
                assert falling, (shape, light, backend, gouraud)
                assert all(p <= g + 0.05 for p, g in zip(per_pixel, gouraud, strict=True)), (shape, light)
    for s in results["slopes"]:
        if s["method"] == "gouraud":
            assert s["slope_mean_abs"] < -0.3, s


def test_backends_give_the_same_shading_errors(quick: tuple[Path, dict[str, Any]]) -> None:
    _, results = quick
    by = {(r["object"], r["light"], r["tessellation"], r["method"], r["backend"]): r["mean_abs"]
          for r in results["table2"]}
    for (shape, light, level, method, backend), error in by.items():
        if backend == "gl":
            reference = by[(shape, light, level, method, "reference")]
            assert abs(error - reference) < 0.1, (shape, light, level, method, error, reference)


def test_plot_is_skipped_without_matplotlib(quick: tuple[Path, dict[str, Any]], tmp_path: Path,
                                            monkeypatch: pytest.MonkeyPatch,
                                            capsys: pytest.CaptureFixture[str]) -> None:
    _, results = quick
    monkeypatch.setitem(sys.modules, "matplotlib", None)  # makes `import matplotlib` raise ImportError
    written = report.write(results, tmp_path)
    assert not (tmp_path / "accuracy.png").exists() and (tmp_path / "report.md") in written
    assert "matplotlib" in capsys.readouterr().out
