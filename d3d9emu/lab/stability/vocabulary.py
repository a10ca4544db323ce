"""The catalogue's vocabulary: a Case (one stiff input and how to draw it), its Tolerance, and the Row
that ``run_case`` measures for it."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

FLT_MAX = float(np.finfo(np.float32).max)
SIZE = 48  # the catalogue's images are SIZE x SIZE
RELATIVE_STEP = 1e-6  # the relative change of the stiff input that sensitivity measures

Draw = Callable[[Any, float], None]
Check = Callable[[np.ndarray], str | None]


@dataclass(frozen=True)
class Tolerance:
    """GL against the reference: ``share`` of the pixels within ``level``/255, none beyond ``max_level``."""

    level: int
    share: float
    max_level: int
    why: str

    def holds(self, diff: np.ndarray) -> bool:
        return bool((diff <= self.level).mean() >= self.share and diff.max(initial=0) <= self.max_level)

    def text(self) -> str:
        return f"{self.share:.0%} <= {self.level}, max {self.max_level}"


ROUNDING = Tolerance(
    1,
    0.99,
    2,
    "well-conditioned: float32 against float64 moves a colour by far less than 1/255, so only 8-bit "
    "rounding ties differ (by 1)",
)
EDGES = Tolerance(
    1,
    0.98,
    255,
    "well-conditioned colours; triangle edges of extreme geometry may land a pixel centre differently "
    "(float32 clip coordinates against float64), up to 2% of the pixels",
)
STEEP = Tolerance(
    1,
    0.9,
    255,
    "ill-conditioned: float32 rounding of N.H, rho or d (relative 6e-8) moves the output by the "
    "sensitivity times 0.06; only the vertices where that exceeds 1/255 may differ",
)
STEP = Tolerance(
    1,
    0.9,
    255,
    "a discontinuity (a gate, a range or cone edge) lies exactly on vertices: float32 and float64 may "
    "fall on opposite sides there, which changes the triangles around those vertices",
)


@dataclass(frozen=True)
class Case:
    """One extreme input: ``draw(device, x)`` sets up the state and draws, ``x`` being the stiff input."""

    name: str
    group: str
    stiff: str
    value: float
    draw: Draw
    tolerance: Tolerance = ROUNDING
    perturb: bool = True
    # What real D3D9 defines for this input: a check of the image (None when it holds), and the rule.
    d3d9: Check | None = None
    d3d9_rule: str = ""
    # Why GL may differ from the reference beyond rounding here (documented divergence).
    divergence: str = ""
    # NaN/Inf cases: the clean draw that must come out unchanged, and the mask of pixels it owns.
    clean: Draw | None = None
    clean_mask: Callable[[int, int], np.ndarray] | None = None
    # Large-coordinate cases: the same scene at the origin, which the image must match.
    same_as: Draw | None = None
    nonfinite_inputs: bool = False
    # False where only part of the image is defined (the rest is decided by rounding): no golden image.
    golden: bool = True


@dataclass
class Row:
    """What ``run_case`` measured for one case."""

    case: Case
    gl_max: int = 0
    gl_within: float = 1.0
    sensitivity: float = 0.0  # max change of the reference's float output (1/255) for a relative 1e-6
    sensitivity_pixels: float = 0.0  # share of pixels whose 8-bit value changed
    gl_ms: float = 0.0
    reference_ms: float = 0.0
    finite: bool = True
    within_tolerance: bool = True
    d3d9_ok: bool | None = None
    problems: list[str] = field(default_factory=list)

    @property
    def passed(self) -> bool:
        return not self.problems
