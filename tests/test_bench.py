"""The benchmark's workloads run (their times are reported, not asserted) and state churn compiles nothing."""

from __future__ import annotations

import numpy as np

from d3d9emu.lab import bench


def test_state_churn_compiles_nothing_after_warm_up() -> None:
    churn = bench.state_churn(16)
    assert churn["compilations_after_warmup"] == 0
    assert churn["us_per_draw_with_key_change"] > 0 and churn["us_per_draw_same_key"] > 0


def test_workloads_run_and_the_table_names_them() -> None:
    results = {
        "backend": "test",
        "tut04": {"emulator_ms_per_frame": bench.median_ms(bench.Scene(64, 48).tut04, 2),
                  "native_ms_per_frame": None, "ratio": None},
        "draws_10": {"emulator_us_per_draw": 1.0, "native_us_per_draw": None, "ratio": None},
        "first_frame_s": 0.1,
        "state_churn": bench.state_churn(4),
        "big_mesh": bench.big_mesh(2000),
        "reference_megapixels_per_s": bench.reference_megapixels(32),
        "leaving_out": bench.leaving_out(1, 2000),
    }
    assert results["big_mesh"]["triangles"] >= 1800
    text = bench.table(results)
    assert "tut04 640x480, ms/frame" in text and "one shader for everything / specialised" in text
    assert results["leaving_out"]["tut04_everything_ms"] > 0


def test_textured_workloads_run_and_produce_rows() -> None:
    results = bench.textured(True, with_native=False, sizes=(2, 20, 1))
    assert results["tut05"]["emulator_ms_per_frame"] > 0
    assert results["tut05"]["native_ms_per_frame"] is None and results["tut05"]["ratio"] is None
    costs = results["texture_draw_costs"]
    assert costs["draws_per_frame"] == 20 and costs["native"] is None
    emu = costs["emulator"]
    assert emu["bind_us_per_change"] == emu["every_draw_us_per_draw"] - emu["one_texture_us_per_draw"]
    assert set(results["textured_draws_20"]["frame_ms"]) == {"empty", *bench.BOX_VARIANTS}
    text = "\n".join(bench.textured_table({"backend": "test", **results}))
    assert "| tut05 640x480, ms/frame |" in text
    assert "| 20 textured box draws/frame (SetTexture every 10), ms/frame |" in text
    assert "| tut05 640x480, fastest frame, ms |" in text
    assert "| texture bind (every draw - one texture), us/draw (fastest frames) |" in text
    assert results["tut05"]["emulator_best_ms_per_frame"] <= results["tut05"]["emulator_ms_per_frame"]


def test_textured_scene_texels_are_bench_c_s() -> None:
    # bench.c's texel(k, x, y) at a few texels, worked by hand: r = x*255/63 + 64k, g = y*255/63,
    # b = (x^y)*4 + 32k, each & 0xff, in 64x64 steps.
    texels = bench.texels(64, 1)
    assert texels[0, 0] == 0xFF400020
    assert texels[2, 3] == 0xFF4C0824  # r = 12 + 64, g = 8, b = 4 + 32
    assert texels[63, 63] == 0xFF3FFF20  # r = (255 + 64) & 255, g = 255, b = 0 + 32
    assert bench.texels(256, 0)[8, 4] == bench.texels(64, 0)[2, 1]
    scene = bench.TexturedScene(16, 16)
    locked = scene.textures[1].LockRect(0, None, 0)
    assert (locked.pBits.view("<u4")[:, :64] == texels).all()
    scene.textures[1].UnlockRect(0)


def test_textured_box_and_tut05_cylinder_geometry() -> None:
    vertices, indices = bench.textured_box()
    assert vertices.shape == (24, 8) and indices.max() == 23
    assert (abs(vertices[:, :3]) == np.float32(0.05)).all()  # every corner of a 0.1 box, float32 as bench.c's
    assert (abs(vertices[:, 3:6]).sum(axis=1) == 1).all()
    assert set(vertices[:, 6:].ravel()) == {0.0, 1.0}
    cylinder = bench.tut05_cylinder()
    assert cylinder.shape == (100, 6)
    assert (cylinder.view("<u4")[:, 3] == 0xFFFFFFFF).all()
    assert cylinder[98, 4] == 1.0 and cylinder[0, 5] == 1.0 and cylinder[1, 5] == 0.0
