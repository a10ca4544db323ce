"""The stability catalogue's golden scenes: the cases d3d9emu.lab.stability draws, as it draws them."""

from __future__ import annotations

from d3d9emu.lab.stability import SIZE, draw_cases, golden_cases
from d3d9emu.scene import ScriptDevice

from .registry import scene


@scene(SIZE, SIZE)
def stability_defined(dev: ScriptDevice) -> None:
    """Stability catalogue cases D3D9 defines: d == Range, Theta == Phi, Power 0, fog edges, rhw 0."""
    draw_cases(dev, golden_cases()["stability_defined"])


@scene(SIZE, SIZE)
def stability_nonfinite(dev: ScriptDevice) -> None:
    """Stability catalogue cases with NaN and Inf in matrices, vertices, lights, material and fog."""
    draw_cases(dev, golden_cases()["stability_nonfinite"])
