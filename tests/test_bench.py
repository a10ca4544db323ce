"""The benchmark's workloads run (their times are reported, not asserted) and state churn compiles nothing."""

from __future__ import annotations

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
