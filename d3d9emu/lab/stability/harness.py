"""Measuring a case: devices and frames, the reference's sensitivity, time per frame, and ``run_case``."""

from __future__ import annotations

import statistics
import time
import warnings
from typing import Any

import numpy as np

from ...backends.gl.probe import GLVertexProbe
from ...constants import D3DCLEAR_TARGET, D3DCLEAR_ZBUFFER
from ...ffp.drawcall import DrawCall
from ...headless import headless_device
from .finite import nonfinite_problems, reference_outputs
from .vocabulary import EDGES, RELATIVE_STEP, SIZE, Case, Draw, Row

CLEAR = 0xFF202040  # the catalogue's background


def make_device(backend: str, size: int = SIZE) -> Any:
    """A headless size x size device of ``backend`` ("gl" or "reference")."""
    return headless_device(size, size, backend)


def frame(device: Any, draw: Draw, x: float, clear: int = CLEAR) -> np.ndarray:
    """Clears, draws one scene with stiff input ``x`` and reads the (H, W, 3) image back."""
    device.Clear(0, None, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, clear, 1.0, 0)
    device.BeginScene()
    draw(device, x)
    device.EndScene()
    return device.GetRenderTarget(0).to_array()[:, :, :3]


def render(backend: str, draw: Draw, x: float, size: int = SIZE) -> tuple[np.ndarray, list[DrawCall]]:
    """The image of ``draw`` at ``x`` on a fresh device of ``backend``, and its draw calls."""
    device = make_device(backend, size)
    try:
        with device.emu.recorded_draws() as calls:
            image = frame(device, draw, x)
        return image, calls
    finally:
        device.Release()


def image_diff(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Per-pixel max channel difference in 1/255."""
    return np.abs(a.astype(np.int16) - b.astype(np.int16)).max(axis=2)


# --- sensitivity ----------------------------------------------------------------------------------------
def _moved(x: float, sign: float) -> float:
    return x * (1.0 + sign * RELATIVE_STEP) if x != 0.0 else sign * RELATIVE_STEP


def _float_change(before: list[dict[str, np.ndarray]], calls: list[DrawCall]) -> float:
    """The largest change (1/255) of a colour or fog factor between outputs and those of the calls."""
    worst = 0.0
    for outputs, call in zip(before, calls, strict=False):
        after = reference_outputs(call)
        for name in ("color0", "color1", "fog"):
            if name in outputs and name in after and outputs[name].shape == after[name].shape:
                a, b = outputs[name], after[name]
                finite = np.isfinite(a) & np.isfinite(b)
                if finite.any():
                    worst = max(worst, 255.0 * float(np.abs(a - b)[finite].max()))
    return worst


def sensitivity(draw: Draw, x: float, size: int = SIZE) -> tuple[float, float]:
    """(max float output change in 1/255, share of pixels changed) of the reference for x -> x(1 +- 1e-6).

    The float output is the vertex stage's colours and fog factor; an input of 0 moves by +-1e-6.
    """
    base_image, base_calls = render("reference", draw, x, size)
    base = [reference_outputs(c) for c in base_calls]
    worst, pixels = 0.0, 0.0
    for sign in (1.0, -1.0):
        image, calls = render("reference", draw, _moved(x, sign), size)
        diff = image_diff(image, base_image)
        pixels = max(pixels, float((diff > 0).mean()))
        moved_levels = float(diff.max(initial=0))
        if moved_levels > 1:  # a single level is a pixel sitting on an 8-bit rounding tie
            worst = max(worst, moved_levels)
        worst = max(worst, _float_change(base, calls))
    return worst, pixels


def time_frames(
    backend: str, draw: Draw, x: float, repeats: int, size: int = SIZE
) -> tuple[float, np.ndarray]:
    """(median ms per frame, the last image; 0 ms for no repeat); the first frame (shader compilation) is
    not timed."""
    device = make_device(backend, size)
    try:
        image = frame(device, draw, x)
        times = []
        for _ in range(repeats):
            start = time.perf_counter()
            image = frame(device, draw, x)
            times.append(time.perf_counter() - start)
        return (1000.0 * statistics.median(times) if times else 0.0), image
    finally:
        device.Release()


# --- the checks of one case -----------------------------------------------------------------------------
def _check_tolerance(row: Row, gl_image: np.ndarray, ref_image: np.ndarray) -> None:
    diff = image_diff(gl_image, ref_image)
    row.gl_max = int(diff.max(initial=0))
    row.gl_within = float((diff <= 1).mean())
    row.within_tolerance = row.case.tolerance.holds(diff)
    if not row.within_tolerance:
        row.problems.append(f"GL differs from the reference beyond {row.case.tolerance.text()}")


def _check_batched(row: Row, gl_image: np.ndarray, batched_image: np.ndarray) -> None:
    worst = int(image_diff(gl_image, batched_image).max(initial=0))
    if worst:
        row.problems.append(f"GL's batched draw differs from its draw prepared at the call by {worst}/255")


def _check_d3d9(row: Row, images: dict[str, np.ndarray]) -> None:
    check = row.case.d3d9
    if check is None:
        return
    verdicts = {name: check(image) for name, image in images.items()}
    row.d3d9_ok = all(v is None for v in verdicts.values())
    row.problems += [f"{name}: not D3D9's result: {v}" for name, v in verdicts.items() if v]


def _check_clean_draw(row: Row, images: dict[str, np.ndarray]) -> None:
    case = row.case
    if case.clean is None:
        return
    clean, _ = render("reference", case.clean, case.value)
    mask = case.clean_mask(*clean.shape[:2]) if case.clean_mask else np.ones(clean.shape[:2], bool)
    for name, image in images.items():
        worst = int(image_diff(image, clean)[mask].max(initial=0))
        if worst > 1:
            row.problems.append(f"{name}: the clean draw changed by {worst}/255 next to the NaN/Inf one")


def _check_same_as_origin(row: Row, images: dict[str, np.ndarray]) -> None:
    case = row.case
    if case.same_as is None:
        return
    for name, image in images.items():
        origin, _ = render(name, case.same_as, case.value)
        d = image_diff(image, origin)
        if not EDGES.holds(d):
            row.problems.append(
                f"{name}: differs from the scene at the origin (max {int(d.max())}/255, "
                f"{(d > 1).mean():.1%} of pixels beyond 1)"
            )


def run_case(case: Case, quick: bool = False, probe: GLVertexProbe | None = None, timed: bool = True) -> Row:
    """Renders ``case`` on both backends and measures it: GL against the reference within the tolerance,
    the reference's sensitivity, the time per frame (unless ``timed`` is False), GL's batched constants
    drawing what its constants prepared at the call draw (tolerance 0), no NaN or Inf from
    finite inputs, D3D9's result where it defines one, the clean draw beside a NaN/Inf one intact, and a
    scene far from the origin like the same scene at it."""
    row = Row(case)
    repeats = 2 if quick else 5
    with warnings.catch_warnings():
        # NaN and Inf inputs make numpy warn in the reference; what they produce is checked below
        warnings.simplefilter("ignore", RuntimeWarning)
        gl_image, gl_calls = render("gl", case.draw, case.value)
        ref_image, ref_calls = render("reference", case.draw, case.value)
        # unrecorded GL frames take the command queue's batched constants (recorded ones are prepared at
        # the call, for the observer): the two must draw the same pixels
        row.gl_ms, batched_image = time_frames("gl", case.draw, case.value, repeats if timed else 0)
        if timed:
            row.reference_ms, _ = time_frames("reference", case.draw, case.value, max(1, repeats // 2))
    _check_tolerance(row, gl_image, ref_image)
    _check_batched(row, gl_image, batched_image)
    if case.perturb:
        row.sensitivity, row.sensitivity_pixels = sensitivity(case.draw, case.value)
    problems = nonfinite_problems(ref_calls, None) + nonfinite_problems(gl_calls, probe)
    row.finite = not problems
    row.problems += problems
    images = {"gl": gl_image, "reference": ref_image}
    _check_d3d9(row, images)
    _check_clean_draw(row, images)
    _check_same_as_origin(row, images)
    return row
