"""``python -m d3d9emu.lab.stability``: runs the catalogue, prints its table and rewrites the generated
part of docs/stability.md (the prose around it is hand-written and kept)."""

from __future__ import annotations

import argparse
from collections.abc import Sequence
from pathlib import Path

from ...backends.gl.probe import GLVertexProbe
from ..common import format_number, machine_text, write_generated
from .catalogue import catalogue
from .harness import make_device, run_case
from .vocabulary import ROUNDING, SIZE, Row

DOC = Path(__file__).resolve().parents[3] / "docs" / "stability.md"
DESCRIPTION = "The stability catalogue: stiff and extreme inputs on the GL and the float64 reference backend."


def run_catalogue(quick: bool = False, names: Sequence[str] | None = None) -> list[Row]:
    """Measures every case (or those named); ``quick`` times fewer frames."""
    cases = [c for c in catalogue() if not names or c.name in names]
    device = make_device("gl", 8)
    try:
        probe = GLVertexProbe(device.emu.renderer)
        return [run_case(case, quick, probe) for case in cases]
    finally:
        device.Release()


def fmt(value: float) -> str:
    return format_number(value, scientific_beyond=(1e-2, 1e4))


def table(rows: Sequence[Row]) -> list[str]:
    """The table as Markdown lines."""
    lines = [
        "| case | stiff input | value | GL max err (1/255) | GL within 1/255 "
        "| ref sensitivity (1/255 per 1e-6) "
        "| ref pixels moved | GL ms | ref ms | finite | D3D9 | tolerance | result |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        c = r.case
        d3d9 = "" if r.d3d9_ok is None else ("yes" if r.d3d9_ok else "NO")
        sens = fmt(r.sensitivity) if c.perturb else "n/a"
        moved = f"{r.sensitivity_pixels:.1%}" if c.perturb else "n/a"
        lines.append(
            f"| {c.name} | {c.stiff} | {fmt(c.value)} | {r.gl_max} | {r.gl_within:.1%} | {sens} | {moved} "
            f"| {r.gl_ms:.2f} | {r.reference_ms:.1f} | {'yes' if r.finite else 'NO'} | {d3d9} "
            f"| {c.tolerance.text()} | {'pass' if r.passed else 'FAIL'} |"
        )
    return lines


def renderer() -> str:
    device = make_device("gl", 8)
    try:
        return str(device.emu.backend)
    finally:
        device.Release()


def ill_conditioned(rows: Sequence[Row]) -> list[Row]:
    """Rows whose reference output moves by 1/255 or more for a relative 1e-6 change of the stiff input."""
    return [r for r in rows if r.case.perturb and r.sensitivity >= 1.0]


def _ill_conditioned_section(rows: Sequence[Row]) -> list[str]:
    lines = [
        "## The ill-conditioned cases",
        "",
        "Sensitivity of 1/255 or more for a relative 1e-6 change of the stiff input:",
        "",
    ]
    for r in ill_conditioned(rows):
        why = r.case.divergence or "a discontinuity of D3D9's rule at this input"
        moved = f"{fmt(r.sensitivity)}/255, {r.sensitivity_pixels:.1%} of pixels"
        lines.append(f"- `{r.case.name}` ({moved}): {why}")
    return lines


def _tolerances_section(rows: Sequence[Row]) -> list[str]:
    lines = ["## Tolerances, divergences and what D3D9 defines", ""]
    for r in rows:
        c = r.case
        notes = [n for n in (c.divergence, c.d3d9_rule) if n]
        if notes or r.problems or c.tolerance is not ROUNDING:
            notes += [*r.problems, f"tolerance: {c.tolerance.why}"]
            lines.append(f"- `{c.name}`: " + "; ".join(notes))
    return [*lines, f"- every other case: {ROUNDING.why}"]


def generated_markdown(rows: Sequence[Row], quick: bool) -> str:
    """The generated part of docs/stability.md: the run's machine, the table and the notes per case."""
    text = [
        f"- Machine: {machine_text()}",
        f"- GL renderer: {renderer()}",
        f"- Images {SIZE}x{SIZE}; time per frame is the median of {'2' if quick else '5'} frames "
        "(clear, draw, read-back), the first frame (shader compilation) not counted.",
        f"- {sum(r.passed for r in rows)} of {len(rows)} cases pass.",
        "",
        *table(rows),
        "",
        *_ill_conditioned_section(rows),
        "",
        *_tolerances_section(rows),
    ]
    return "\n".join(text)


def write_markdown(rows: Sequence[Row], path: Path, quick: bool) -> None:
    """Rewrites the generated part of the page at ``path`` (a new page takes docs/stability.md's prose)."""
    template = DOC.read_text(encoding="utf-8") if DOC.exists() else "# Numerical stability\n"
    write_generated(path, generated_markdown(rows, quick), template)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m d3d9emu.lab.stability", description=DESCRIPTION)
    parser.add_argument("names", nargs="*", help="cases to run (default: all)")
    parser.add_argument("--quick", action="store_true", help="time fewer frames")
    parser.add_argument("--list", action="store_true", help="list the cases and exit")
    parser.add_argument(
        "--markdown",
        type=Path,
        default=None,
        help="where to write the table (default docs/stability.md when run on all cases)",
    )
    args = parser.parse_args(argv)
    if args.list:
        for case in catalogue():
            print(f"{case.name:34} {case.group:12} {case.stiff}")
        return 0
    known = {c.name for c in catalogue()}
    unknown = [n for n in args.names if n not in known]
    if unknown:
        parser.error(f"unknown cases: {', '.join(unknown)} (see --list)")
    rows = run_catalogue(args.quick, args.names or None)
    for line in table(rows):
        print(line)
    failed = [r for r in rows if not r.passed]
    for r in failed:
        print(f"FAIL {r.case.name}: " + "; ".join(r.problems))
    target = args.markdown if args.markdown is not None or args.names else DOC
    if target is not None:
        write_markdown(rows, target, args.quick)
        print(f"wrote {target}")
    return 1 if failed else 0
