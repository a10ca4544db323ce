"""The bench's PyOpenGL peer draws the bench's geometry (or says why it is skipped), and the scaling and
peer rows reach the tables. Times are reported, never asserted."""

from __future__ import annotations

import importlib.util
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from d3d9emu import D3DX_PI, D3DXVECTOR3, D3DXMatrixLookAtLH, D3DXMatrixPerspectiveFovLH
from d3d9emu.lab import bench, pyopengl_peer

ROOT = Path(__file__).resolve().parents[1]


def run_peer(*args: str, code: str | None = None) -> str:
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    command = [sys.executable, "-c", code] if code else [sys.executable, "-m", "d3d9emu.lab.pyopengl_peer"]
    out = subprocess.run([*command, *args], capture_output=True, text=True, env=env, cwd=ROOT, timeout=300)
    assert out.returncode == 0, out.stderr[-2000:]
    return out.stdout


def covered_iou(a: np.ndarray, b: np.ndarray) -> float:
    """Intersection over union of the pixels that are not the black clear colour."""
    a, b = a.any(axis=2), b.any(axis=2)
    return float((a & b).sum() / (a | b).sum())


def test_view_and_projection_are_bench_c_s_in_gl_form() -> None:
    view, projection = pyopengl_peer.d3d_view_projection(160, 120)
    eye, at, up = D3DXVECTOR3(0, 3, -5), D3DXVECTOR3(0, 0, 0), D3DXVECTOR3(0, 1, 0)
    d3d_view = np.array(D3DXMatrixLookAtLH(eye, at, up).m)
    d3d_projection = np.array(D3DXMatrixPerspectiveFovLH(D3DX_PI / 4, 160 / 120, 1, 100).m)
    assert np.allclose(view, d3d_view, atol=1e-6)  # float32 against D3DX's float32
    # Columns x, y and w unchanged; GL's z = 2 z - w, so near (z = 0) maps to -1 and far (z = w) to +1.
    assert np.allclose(projection[:, [0, 1, 3]], d3d_projection[:, [0, 1, 3]], atol=1e-6)
    assert np.allclose(projection[:, 2], 2 * d3d_projection[:, 2] - d3d_projection[:, 3], atol=1e-5)


def test_parse_pyopengl_reads_each_variant_and_the_skip() -> None:
    line = (
        "scene=draws variant={} size=64x64 frames=2 draws=10 ms_per_frame=2.0000 median_ms_per_frame={} "
        "min_ms_per_frame=1.0000 triangles_per_frame=120 covered=0.5000 platform=osmesa gl=4.5_(Compat)"
    )
    runs = bench.parse_pyopengl(line.format("lists", "1.5") + "\n" + line.format("raw", "0.5"))
    assert runs["raw"]["median_ms_per_frame"] == 0.5 and runs["lists"]["median_ms_per_frame"] == 1.5
    assert runs["raw"]["triangles_per_frame"] == 120.0 and runs["raw"]["gl"] == "4.5_(Compat)"
    with pytest.raises(bench.PeerSkipped, match="PyOpenGL is not installed"):
        bench.parse_pyopengl("skipped=PyOpenGL_is_not_installed\n")
    second = bench.parse_pyopengl(line.format("lists", "2.5") + "\n" + line.format("raw", "0.7"))
    third = bench.parse_pyopengl(line.format("lists", "0.5") + "\n" + line.format("raw", "0.6"))
    summary = bench.summarize_pyopengl([runs, second, third])
    assert summary["variants_ms_per_frame"] == {"lists": 1.5, "raw": 0.6}  # medians over the runs
    assert summary["fastest"] == "raw" and summary["ms_per_frame"] == 0.6 and summary["gl"] == "4.5 (Compat)"
    peer = bench.GLPeer(enabled=False)
    assert peer("draws", 64, 64, 1, 1) is None and peer.skipped == "not asked for"


def test_the_peer_says_it_is_skipped_without_pyopengl() -> None:
    block = (
        "import importlib.abc, sys\n"
        "class Blocked(importlib.abc.MetaPathFinder):\n"
        "    def find_spec(self, name, path, target=None):\n"
        "        if name.split('.')[0] == 'OpenGL':\n"
        "            raise ImportError(name)\n"
        "sys.meta_path.insert(0, Blocked())\n"
        "from d3d9emu.lab.pyopengl_peer import main\n"
        "sys.exit(main(sys.argv[1:]))\n"
    )
    assert run_peer("tut04", "32", "32", "1", code=block).strip() == "skipped=PyOpenGL_is_not_installed"
    text = bench.pyopengl_table({"pyopengl": {"skipped": "PyOpenGL is not installed"}})
    assert text == ["", "PyOpenGL peer skipped: PyOpenGL is not installed."]


@pytest.mark.skipif(importlib.util.find_spec("OpenGL") is None, reason="PyOpenGL is not installed")
def test_the_pyopengl_peer_draws_the_bench_geometry(tmp_path: Path) -> None:
    dump = str(tmp_path / "draws_{variant}.png")
    out = run_peer("draws", "160", "120", "2", "100", "--dump", dump)
    if out.startswith("skipped="):
        pytest.skip(out.strip())
    runs = bench.parse_pyopengl(out)
    assert set(runs) == set(pyopengl_peer.VARIANTS)
    pictures = [np.asarray(Image.open(dump.format(variant=v)).convert("RGB")) for v in pyopengl_peer.VARIANTS]
    for variant, picture in zip(pyopengl_peer.VARIANTS, pictures, strict=True):
        assert runs[variant]["triangles_per_frame"] == 100 * 12  # D3DXCreateBox: 12 triangles a box
        assert (picture == pictures[0]).all(), variant  # three ways of writing the same GL frame
    # The emulator's frame of the same index (3 warm-up + 2 timed frames, then the dumped one). The
    # materials have no ambient, so faces no light reaches stay black on both sides, and GL's spot light
    # has no falloff between its cones: which faces are lit differs a little. GL also samples pixel
    # centres half a pixel from D3D9's, and a box is a few pixels wide at 160x120. So: the covered
    # pixels overlap by more than 75% (0.81 measured), and 90% of the pixels lie within 8/255.
    scene = bench.Scene(160, 120)
    scene.draws(5, 100)
    emulator = bench.read_back_rgb(scene)
    assert 0.02 < runs["raw"]["covered"] < 0.05
    assert covered_iou(emulator, pictures[0]) > 0.75
    assert bench.picture_agreement(emulator, pictures[0]) > 0.9

    tut04 = str(tmp_path / "tut04.png")
    runs = bench.parse_pyopengl(run_peer("tut04", "64", "64", "2", "--variant", "raw", "--dump", tut04))
    assert set(runs) == {"raw"} and runs["raw"]["triangles_per_frame"] == 98
    scene = bench.Scene(64, 64)
    scene.tut04(5)
    picture = np.asarray(Image.open(tut04).convert("RGB"))
    assert covered_iou(bench.read_back_rgb(scene), picture) > 0.9
    # Away from the edges, one directional light and the yellow material light both alike.
    centre = (slice(24, 40), slice(24, 40))
    assert np.abs(bench.read_back_rgb(scene)[centre].astype(int) - picture[centre]).max() <= 8


def test_scaling_rows_run_and_reach_the_table() -> None:
    off = bench.GLPeer(enabled=False)
    draws = bench.draw_scaling((1, 3), 1, off, with_native=False)
    pixels = bench.pixel_scaling((32, 48), 2, 1, off, with_native=False)
    reference = bench.reference_scaling((16,))
    assert [row["draws"] for row in draws] == [1, 3] and [row["size"] for row in pixels] == [32, 48]
    assert all(row["native_ms_per_frame"] is None and row["ratio"] is None for row in draws + pixels)
    assert pixels[0]["emulator_ns_per_pixel"] == pytest.approx(
        1e6 * pixels[0]["emulator_ms_per_frame"] / 1024
    )
    assert reference[0]["ns_per_pixel"] == pytest.approx(1e6 * reference[0]["ms_per_frame"] / 256)
    gl = {
        "ms_per_frame": 2.0,
        "best_ms_per_frame": 1.0,
        "fastest": "raw",
        "variants_ms_per_frame": {"arrays": 4.0, "lists": 3.0, "raw": 2.0},
    }
    row = bench.scaling_row(bench.Sides(8.0, 4.0, gl, 6.0, 3.0))
    assert row["ratio"] == 2.0 and row["pyopengl_ratio"] == 4.0 and row["pyopengl_variant"] == "raw"
    assert row["best_ratio"] == 2.0 and row["pyopengl_best_ratio"] == 6.0
    fields = bench.pyopengl_fields(8.0, {**gl, "triangles_per_frame": 1200, "covered": 0.25}, 100)
    assert (
        fields["pyopengl_us_per_draw"] == 20.0 and fields["pyopengl_variants_us_per_draw"]["arrays"] == 40.0
    )
    results = {
        "scaling_draws": [*draws, {"draws": 1000, **row}],
        "scaling_pixels": pixels,
        "reference_scaling": reference,
        "draws_100": {"emulator_us_per_draw": 80.0, "native_us_per_draw": None, "ratio": None, **fields},
        "tut04": {},
        "pyopengl": {"skipped": None, "platform": "osmesa"},
    }
    text = "\n".join(bench.scaling_tables(results) + bench.pyopengl_table(results))
    assert "| 1000 | 8 | 4 | 2 | 2 (raw) | 4 | 2 / 6 | 8 | 4 |" in text
    assert "| 48x48 |" in text and "| 16x16 |" in text
    assert "| 100 draws/frame, us/draw | 40 | 30 | 20 | 1200 | 0.25 |" in text
