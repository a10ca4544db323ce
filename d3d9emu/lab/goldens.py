"""Checking a scene script against what real Direct3D 9 produced for it (tests/golden/).

A golden scene is NAME.txt (the script), NAME.hr (real D3D9's HRESULT per call) and, per dump,
images/NAME__DUMP.png. The tolerance is the core issue's: at least 99% of pixels within 2/255 on every
channel and at most 0.2% of pixels off by more than 24/255 (triangle edges).
"""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
from PIL import Image

from ..device import EmulatorWarning
from ..scene import parse_calls, play

CLOSE_LEVEL, CLOSE_SHARE = 2, 0.99
FAR_LEVEL, FAR_SHARE = 24, 0.002


def image_difference(actual: np.ndarray, expected: np.ndarray) -> str | None:
    """None if ``actual`` matches ``expected`` within the tolerance, else how it differs (worst pixels)."""
    if actual.shape != expected.shape:
        return f"image is {actual.shape}, expected {expected.shape}"
    diff = np.abs(actual.astype(np.int16) - expected.astype(np.int16)).max(axis=2)
    close_share = float((diff <= CLOSE_LEVEL).mean())
    far_share = float((diff > FAR_LEVEL).mean())
    if close_share >= CLOSE_SHARE and far_share <= FAR_SHARE:
        return None
    worst = []
    for flat in np.argsort(diff, axis=None)[::-1][:8]:
        y, x = divmod(int(flat), diff.shape[1])
        if diff[y, x] == 0:
            break
        worst.append(
            f"(x={x}, y={y}) got {tuple(actual[y, x].tolist())} expected {tuple(expected[y, x].tolist())}"
        )
    return (
        f"{(1 - close_share) * 100:.2f}% of {diff.size} pixels differ by more than {CLOSE_LEVEL} (at most "
        f"{(1 - CLOSE_SHARE) * 100:.1f}% allowed), {far_share * 100:.2f}% by more than {FAR_LEVEL} (at most "
        f"{FAR_SHARE * 100:.1f}% allowed); worst: " + "; ".join(worst)
    )


def call_problems(script: str, calls: list[tuple[str, int]], expected: list[tuple[str, int]]) -> list[str]:
    """Every command whose HRESULT differs from real D3D9's, and a difference in how many were played."""
    lines = [line for line in script.splitlines() if line.strip()]
    problems = [
        f"line {i + 1} `{lines[i][:60]}`: HRESULT {got[1]:08x}, real D3D9 {want[1]:08x}"
        for i, (got, want) in enumerate(zip(calls, expected, strict=False))
        if got != want
    ]
    if len(calls) != len(expected):
        problems.append(f"{len(calls)} calls played, real D3D9 played {len(expected)}")
    return problems


def image_problems(images: Path, name: str, dumped: dict[str, np.ndarray]) -> list[str]:
    """Every golden image of scene ``name`` the scene did not dump, and every dump unlike its golden image."""
    problems = []
    for path in sorted(images.glob(f"{name}__*.png")):
        if path.stem.split("__", 1)[1] not in dumped:
            problems.append(f"the scene dumped no image {path.stem.split('__', 1)[1]!r}")
    for dump, actual in dumped.items():
        path = images / f"{name}__{dump}.png"
        if not path.exists():
            problems.append(f"no golden image {path.name}")
            continue
        difference = image_difference(actual, np.asarray(Image.open(path).convert("RGB")))
        if difference:
            problems.append(f"{dump}: {difference}")
    return problems


def check_scene(scenes: Path, name: str, backend: str | None = None) -> list[str]:
    """The ways scene ``name`` under ``scenes`` differs from real D3D9 (empty when it matches)."""
    script = (scenes / f"{name}.txt").read_text(encoding="utf-8")
    expected_calls = parse_calls((scenes / f"{name}.hr").read_text(encoding="utf-8"))
    with warnings.catch_warnings():
        # the validation scenes set undefined states on purpose; their HRESULTs are what is checked
        warnings.simplefilter("ignore", EmulatorWarning)
        result = play(script, backend=backend)
    try:
        return call_problems(script, result.calls, expected_calls) + image_problems(
            scenes.parent / "images", name, result.images
        )
    finally:
        result.device.Release()
