"""What the lab's reports share: the machine they ran on, numbers in a table, and a generated part
inside a hand-written document."""

from __future__ import annotations

import math
import os
import platform
from pathlib import Path
from typing import Any

import numpy as np

GENERATED_BEGIN = "<!-- generated: begin (the tool rewrites what lies between these lines) -->"
GENERATED_END = "<!-- generated: end -->"


def machine() -> dict[str, Any]:
    """The machine a report ran on: CPU cores, system, Python and numpy versions."""
    return {
        "cpu_cores": os.cpu_count(),
        "system": f"{platform.system()} {platform.machine()}",
        "python": platform.python_version(),
        "numpy": np.__version__,
    }


def machine_text(info: dict[str, Any] | None = None) -> str:
    """``machine()`` as one line: ``Linux x86_64, 16 CPUs, Python 3.11.7, numpy 2.1.0``."""
    m = machine() if info is None else info
    return f"{m['system']}, {m['cpu_cores']} CPUs, Python {m['python']}, numpy {m['numpy']}"


def format_number(value: Any, digits: int = 3, scientific_beyond: tuple[float, float] | None = None) -> str:
    """A table cell: None as n/a, a float to ``digits`` significant digits, anything else as str.

    With ``scientific_beyond=(small, large)`` a float below ``small`` or at least ``large`` in magnitude
    is written as 1.2e+05 (0 stays 0).
    """
    if value is None:
        return "n/a"
    if not isinstance(value, float):
        return str(value)
    if scientific_beyond is not None and value != 0 and math.isfinite(value):
        small, large = scientific_beyond
        if abs(value) >= large or abs(value) < small:
            return f"{value:.1e}"
    if value == 0 and scientific_beyond is not None:
        return "0"
    return f"{value:.{digits}g}"


def write_generated(path: Path, generated: str, template: str) -> None:
    """Writes ``generated`` between the markers of the document at ``path`` (or, where it has none, of
    ``template``), keeping the hand-written text around them."""
    text = path.read_text(encoding="utf-8") if path.exists() else ""
    if GENERATED_BEGIN not in text or GENERATED_END not in text:
        text = template
    if GENERATED_BEGIN not in text or GENERATED_END not in text:
        text = f"{text.rstrip()}\n\n{GENERATED_BEGIN}\n{GENERATED_END}\n".lstrip()
    head, rest = text.split(GENERATED_BEGIN, 1)
    _, tail = rest.split(GENERATED_END, 1)
    path.write_text(f"{head}{GENERATED_BEGIN}\n{generated.strip()}\n{GENERATED_END}{tail}", encoding="utf-8")
