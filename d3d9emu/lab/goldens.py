"""Checking a scene script against what real Direct3D 9 produced for it (tests/golden/).

A golden scene is NAME.txt (the script), NAME.hr (real D3D9's HRESULT per call) and, per dump,
images/NAME__DUMP.png. The core tolerance: at least 99% of pixels within 2/255 on every channel and at
most 0.2% of pixels off by more than 24/255 (triangle edges). Scenes named in tolerances.json beside the
scripts' folder (the texture scenes) use theirs, per backend and per dump; the dumps it lists as known
differences (d3d9emu follows Windows or the documentation where the oracle does not) are checked only
when asked for.
"""

from __future__ import annotations

import json
import warnings
from dataclasses import dataclass
from functools import lru_cache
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


@dataclass(frozen=True)
class Tolerance:
    """At most ``share`` of a dump's pixels may differ by more than ``level``/255 on a channel, none by
    more than ``far``/255."""

    level: int = 1
    share: float = 0.0
    far: int = 255

    def problem(self, actual: np.ndarray, expected: np.ndarray) -> str | None:
        if actual.shape != expected.shape:
            return f"image is {actual.shape}, expected {expected.shape}"
        diff = np.abs(actual.astype(np.int16) - expected.astype(np.int16)).max(axis=2)
        share = float((diff > self.level).mean())
        if share <= self.share and int(diff.max()) <= self.far:
            return None
        y, x = np.unravel_index(int(np.argmax(diff)), diff.shape)
        return (
            f"{share * 100:.2f}% of pixels off by more than {self.level}/255, worst {int(diff.max())}/255 at "
            f"(x={x}, y={y}): got {tuple(actual[y, x].tolist())}, real D3D9 {tuple(expected[y, x].tolist())}"
        )


@dataclass(frozen=True)
class Tolerances:
    """tolerances.json: per scene and backend, per (scene, dump, backend), and the known differences."""

    scenes: dict[str, dict[str, Tolerance]]
    dumps: dict[tuple[str, str, str], Tolerance]
    known: dict[tuple[str, str], str]

    def of(self, scene: str, dump: str, backend: str) -> Tolerance | None:
        """The tolerance of a dump; None for a scene that uses the core tolerance."""
        if scene not in self.scenes:
            return None
        return self.dumps.get((scene, dump, backend), self.scenes[scene][backend])


@lru_cache(maxsize=4)
def tolerances(golden: Path) -> Tolerances:
    path = golden / "tolerances.json"
    if not path.exists():
        return Tolerances({}, {}, {})
    data = json.loads(path.read_text(encoding="utf-8"))
    return Tolerances(
        {scene: {b: Tolerance(*t) for b, t in by.items()} for scene, by in data["scenes"].items()},
        {tuple(key.split("/")): Tolerance(*entry["tolerance"]) for key, entry in data["dumps"].items()},  # type: ignore[misc]
        {tuple(key.split("/")): why for key, why in data["known_differences"].items()},  # type: ignore[misc]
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


def image_problems(
    golden: Path, name: str, dumped: dict[str, np.ndarray], backend: str, known: bool = False
) -> list[str]:
    """Every golden image of scene ``name`` the scene did not dump, and every dump unlike its golden image:
    the known differences only (``known``), or all but them."""
    table = tolerances(golden)
    problems = []
    for path in sorted((golden / "images").glob(f"{name}__*.png")):
        dump = path.stem.split("__", 1)[1]
        if ((name, dump) in table.known) != known:
            continue
        if dump not in dumped:
            problems.append(f"the scene dumped no image {dump!r}")
            continue
        expected = np.asarray(Image.open(path).convert("RGB"))
        tolerance = table.of(name, dump, backend)
        if tolerance is None:
            difference = image_difference(dumped[dump], expected)
        else:
            difference = tolerance.problem(dumped[dump], expected)
        if difference:
            problems.append(f"{dump}: {difference}")
    if not known:
        problems += [
            f"no golden image {name}__{dump}.png"
            for dump in dumped
            if not (golden / "images" / f"{name}__{dump}.png").exists()
        ]
    return problems


def known_differences(golden: Path) -> dict[tuple[str, str], str]:
    """(scene, dump) -> why d3d9emu and the oracle disagree there."""
    return tolerances(golden).known


def check_scene(scenes: Path, name: str, backend: str | None = None, known: bool = False) -> list[str]:
    """The ways scene ``name`` under ``scenes`` differs from real D3D9 (empty when it matches); with
    ``known`` only its known differences are compared (and not its HRESULTs)."""
    golden = scenes.parent
    script = (scenes / f"{name}.txt").read_text(encoding="utf-8")
    expected_calls = parse_calls((scenes / f"{name}.hr").read_text(encoding="utf-8"))
    with warnings.catch_warnings():
        # the validation scenes set undefined states on purpose; their HRESULTs are what is checked
        warnings.simplefilter("ignore", EmulatorWarning)
        # texfile paths are relative to the golden folder, where the oracle's player ran
        result = play(script, backend=backend, folder=golden)
    try:
        kind = "reference" if result.device.emu.backend.startswith("reference") else "gl"
        problems = [] if known else call_problems(script, result.calls, expected_calls)
        return problems + image_problems(golden, name, result.images, kind, known)
    finally:
        result.device.Release()
