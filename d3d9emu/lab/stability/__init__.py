"""The stability catalogue: stiff and extreme inputs rendered on the GL and the float64 reference backend.

Each ``Case`` sets up a device and draws with one *stiff input* (the value a term is most sensitive to:
a specular power, a distance to a light, a cone angle, a fog distance, a depth separation). For every
case ``run_case`` measures

- the GL backend's error against the reference (max per-channel difference in 1/255, and the share of
  pixels within 1/255),
- the reference's own sensitivity: how much its float64 output (vertex colours and fog, and the image)
  changes when the stiff input changes by a relative 1e-6 either way; a large value means the case is
  ill-conditioned in itself and no float32 renderer can be expected to agree closely,
- the time per frame of each backend,
- that nothing is NaN or Inf where the inputs are finite: in the uniforms the GL backend uploads, in the
  reference's vertex outputs and in the GL vertex stage's outputs (captured by transform feedback),
- pass or fail against the case's tolerance, and, where real D3D9 defines the result, that result.

``python -m d3d9emu.lab.stability`` prints the table and writes docs/stability.md.

The modules: ``vocabulary`` (Case, Tolerance, Row), ``harness`` (frames, sensitivity, timing,
``run_case``), ``finite`` (float outputs and NaN/Inf checks), ``scenes`` (the draws by topic),
``catalogue`` (the cases as data), ``script`` (the cases as a scene script for the oracle), ``report``
(the table, the page and the command line).
"""

from ...backends.gl.probe import GLVertexProbe
from .catalogue import catalogue, golden_cases
from .finite import (
    constants_finite,
    finite_input_vertices,
    float32_range_vertices,
    nonfinite_problems,
    reference_outputs,
    uniform_problems,
)
from .harness import frame, image_diff, make_device, render, run_case, sensitivity
from .report import main, run_catalogue, table, write_markdown
from .scenes.common import left_half, pixel, right_half
from .scenes.geometry import DEPTH_FAR, DEPTH_NEAR, depth_at_row
from .script import draw_cases, scene_script
from .vocabulary import EDGES, ROUNDING, SIZE, STEEP, STEP, Case, Row, Tolerance

__all__ = [
    "DEPTH_FAR",
    "DEPTH_NEAR",
    "EDGES",
    "ROUNDING",
    "SIZE",
    "STEEP",
    "STEP",
    "Case",
    "GLVertexProbe",
    "Row",
    "Tolerance",
    "catalogue",
    "constants_finite",
    "depth_at_row",
    "draw_cases",
    "finite_input_vertices",
    "float32_range_vertices",
    "frame",
    "golden_cases",
    "image_diff",
    "left_half",
    "main",
    "make_device",
    "nonfinite_problems",
    "pixel",
    "reference_outputs",
    "right_half",
    "render",
    "run_case",
    "run_catalogue",
    "scene_script",
    "sensitivity",
    "table",
    "uniform_problems",
    "write_markdown",
]
