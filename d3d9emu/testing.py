"""d3d9emu's pytest plugin: fixtures for headless render tests and image comparison against goldens.

Registered through the ``pytest11`` entry point, so installing d3d9emu is enough:

    def test_red_cube(d3d9_device):
        ...draw...
        assert_image_matches(d3d9_device, "goldens/red_cube.png")

``@pytest.mark.d3d9(width=..., height=..., backend=...)`` sizes the device (default 64x64, GL backend).
``pytest --d3d9-update-goldens`` writes or rewrites the goldens instead of comparing, and
``--d3d9-artifacts DIR`` (default ``.d3d9-artifacts/``) is where a failing comparison leaves its actual,
expected and diff images.
"""

from __future__ import annotations

import re
import warnings
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from PIL import Image

from .constants import D3D_SDK_VERSION
from .device import Direct3DCreate9
from .headless import headless_device, to_rgb_array


class GoldenUpdated(UserWarning):
    """``--d3d9-update-goldens`` wrote a golden image (reported in pytest's warnings summary)."""


@dataclass
class _Settings:
    update_goldens: bool = False
    artifacts: Path = Path(".d3d9-artifacts")
    current_test: str = "outside-a-test"


_settings = _Settings()
_updated: list[str] = []
_outer_runs: list[tuple[bool, Path, list[str]]] = []


def pytest_addoption(parser: pytest.Parser) -> None:
    group = parser.getgroup("d3d9emu", "d3d9emu headless render tests")
    group.addoption(
        "--d3d9-update-goldens",
        action="store_true",
        default=False,
        help="write or rewrite golden images instead of comparing against them",
    )
    group.addoption(
        "--d3d9-artifacts",
        default=".d3d9-artifacts",
        metavar="DIR",
        help="where failing image comparisons write actual/expected/diff PNGs",
    )


def pytest_configure(config: pytest.Config) -> None:
    config.addinivalue_line(
        "markers", "d3d9(width=64, height=64, backend=None): size and backend of d3d9_device"
    )
    _settings.update_goldens = bool(config.getoption("--d3d9-update-goldens"))
    _settings.artifacts = Path(str(config.getoption("--d3d9-artifacts")))
    # a pytest run inside a pytest run (pytester) keeps its own list, restored at unconfigure
    _outer_runs.append((_settings.update_goldens, _settings.artifacts, list(_updated)))
    _updated.clear()


def pytest_unconfigure(config: pytest.Config) -> None:
    if _outer_runs:
        _settings.update_goldens, _settings.artifacts, updated = _outer_runs.pop()
        _updated[:] = updated


def pytest_runtest_setup(item: pytest.Item) -> None:
    _settings.current_test = item.nodeid


def pytest_terminal_summary(terminalreporter: Any) -> None:
    if _updated:
        terminalreporter.section("d3d9emu goldens written")
        for line in _updated:
            terminalreporter.write_line(line)


@pytest.fixture
def d3d9() -> Iterator[Any]:
    """An IDirect3D9 (``Direct3DCreate9(D3D_SDK_VERSION)``)."""
    d3d = Direct3DCreate9(D3D_SDK_VERSION)
    yield d3d
    d3d.Release()


@pytest.fixture
def d3d9_device(request: pytest.FixtureRequest) -> Iterator[Any]:
    """A fresh device: X8R8G8B8 back buffer with a D24S8 depth buffer, sized by ``@pytest.mark.d3d9``."""
    marker = request.node.get_closest_marker("d3d9")
    options = dict(marker.kwargs) if marker is not None else {}
    device = headless_device(
        int(options.get("width", 64)),
        int(options.get("height", 64)),
        backend=options.get("backend"),
        errors=options.get("errors", "raise"),
    )
    yield device
    device.Release()


@dataclass
class ImageComparison:
    """How two images differ: per-pixel worst channel difference and the summary figures."""

    difference: np.ndarray  # (H, W) int: the largest channel difference per pixel
    max_diff: int

    @property
    def differing_fraction(self) -> float:
        return float(np.mean(self.difference > self.max_diff))

    def worst(self, count: int = 5) -> list[tuple[int, int, int]]:
        flat = np.argsort(self.difference, axis=None)[::-1][:count]
        ys, xs = np.unravel_index(flat, self.difference.shape)
        return [
            (int(x), int(y), int(self.difference[y, x]))
            for x, y in zip(xs, ys, strict=True)
            if self.difference[y, x] > 0
        ]


def compare_images(actual: np.ndarray, expected: np.ndarray, max_diff: int = 2) -> ImageComparison:
    """Per-pixel comparison of two (H, W, 3) uint8 images of the same size."""
    if actual.shape != expected.shape:
        raise AssertionError(
            f"image size {actual.shape[1]}x{actual.shape[0]} differs from the golden's "
            f"{expected.shape[1]}x{expected.shape[0]}"
        )
    difference = np.abs(actual.astype(np.int16) - expected.astype(np.int16)).max(axis=2)
    return ImageComparison(difference.astype(np.int32), max_diff)


def _artifact_stem() -> Path:
    name = re.sub(r"[^A-Za-z0-9_.-]+", "_", _settings.current_test).strip("_")
    return _settings.artifacts / name


def _heat_map(difference: np.ndarray) -> Image.Image:
    scaled = np.clip(difference * 8, 0, 255).astype(np.uint8)
    heat = np.zeros(difference.shape + (3,), np.uint8)
    heat[:, :, 0] = scaled
    heat[:, :, 1] = np.where(difference > 0, 255 - scaled, 0)
    return Image.fromarray(heat, "RGB")


@dataclass
class Grade:
    """A readable verdict on an image against a reference image."""

    passed: bool
    within_share: float
    max_diff: int
    max_fraction: float
    worst: list[tuple[int, int, int]]
    golden: str

    def __str__(self) -> str:
        verdict = "PASS" if self.passed else "FAIL"
        text = (
            f"{verdict}: {self.within_share:.2%} of pixels are within {self.max_diff}/255 of {self.golden} "
            f"(at least {1 - self.max_fraction:.2%} needed)"
        )
        if self.worst:
            text += "; largest differences at " + ", ".join(f"({x}, {y}) by {d}" for x, y, d in self.worst)
        return text


def grade_image(actual: Any, golden: str | Path, max_diff: int = 2, max_fraction: float = 0.01) -> Grade:
    """Grades ``actual`` against the reference image ``golden`` (for teachers: print the result)."""
    expected = np.asarray(Image.open(golden).convert("RGB"))
    comparison = compare_images(to_rgb_array(actual), expected, max_diff)
    fraction = comparison.differing_fraction
    return Grade(
        fraction <= max_fraction, 1.0 - fraction, max_diff, max_fraction, comparison.worst(3), str(golden)
    )


def assert_image_matches(
    actual: Any, golden: str | Path, max_diff: int = 2, max_fraction: float = 0.01
) -> None:
    """Asserts that at most ``max_fraction`` of the pixels differ from ``golden`` (a PNG) by more than
    ``max_diff`` (out of 255) in any channel. With ``--d3d9-update-goldens`` the golden is written instead."""
    rgb = to_rgb_array(actual)
    path = Path(golden)
    if _settings.update_goldens:
        path.parent.mkdir(parents=True, exist_ok=True)
        existed = path.exists()
        Image.fromarray(rgb, "RGB").save(path)
        line = f"{'rewrote' if existed else 'wrote'} {path} for {_settings.current_test}"
        _updated.append(line)
        warnings.warn(line, GoldenUpdated, stacklevel=2)
        return
    if not path.exists():
        raise AssertionError(f"golden {path} does not exist; run pytest --d3d9-update-goldens to write it")
    expected = np.asarray(Image.open(path).convert("RGB"))
    comparison = compare_images(rgb, expected, max_diff)
    fraction = comparison.differing_fraction
    if fraction <= max_fraction:
        return
    stem = _artifact_stem()
    stem.parent.mkdir(parents=True, exist_ok=True)
    files = {kind: stem.with_name(f"{stem.name}.{kind}.png") for kind in ("actual", "expected", "diff")}
    Image.fromarray(rgb, "RGB").save(files["actual"])
    Image.fromarray(expected, "RGB").save(files["expected"])
    _heat_map(comparison.difference).save(files["diff"])
    worst = ", ".join(
        f"({x}, {y}): actual {tuple(map(int, rgb[y, x]))} expected {tuple(map(int, expected[y, x]))}"
        for x, y, _ in comparison.worst()
    )
    raise AssertionError(
        f"{fraction:.2%} of pixels differ from {path} by more than {max_diff}/255 "
        f"(allowed {max_fraction:.2%}); "
        f"worst pixels: {worst}\nwrote {files['actual']}, {files['expected']} and {files['diff']}"
    )
