"""The catalogue's cases as one scene script, for the oracle (tests/golden/scenes/stability_*.txt)."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from ... import constants as d3d9
from ...scene import SceneScript, ScriptDevice
from ...state import MAX_ACTIVE_LIGHTS, RENDER_STATES
from .harness import CLEAR
from .vocabulary import SIZE, Case

# The states the catalogue's scenes set: back to their defaults before each case of a script, so that
# every dump starts from a fresh device's state, as ``frame`` does.
CATALOGUE_STATES = (
    d3d9.D3DRS_CULLMODE,
    d3d9.D3DRS_ZFUNC,
    d3d9.D3DRS_FOGENABLE,
    d3d9.D3DRS_SPECULARENABLE,
    d3d9.D3DRS_FOGCOLOR,
    d3d9.D3DRS_FOGTABLEMODE,
    d3d9.D3DRS_FOGSTART,
    d3d9.D3DRS_FOGEND,
    d3d9.D3DRS_FOGDENSITY,
    d3d9.D3DRS_LIGHTING,
    d3d9.D3DRS_AMBIENT,
    d3d9.D3DRS_FOGVERTEXMODE,
    d3d9.D3DRS_LOCALVIEWER,
    d3d9.D3DRS_NORMALIZENORMALS,
)


def reset(device: Any) -> None:
    """Identity matrices, the catalogue's states at their defaults, every light the cases use off."""
    for state in (d3d9.D3DTS_WORLD, d3d9.D3DTS_VIEW, d3d9.D3DTS_PROJECTION):
        device.SetTransform(state, np.eye(4))
    for state in CATALOGUE_STATES:
        device.SetRenderState(state, RENDER_STATES[state].default)
    for index in range(MAX_ACTIVE_LIGHTS):
        device.LightEnable(index, d3d9.FALSE)


def draw_cases(device: ScriptDevice, cases: Sequence[Case], clear: int = CLEAR) -> None:
    """Draws each case at its value on a fresh state and dumps it under the case's name."""
    for case in cases:
        reset(device)
        device.Clear(0, None, d3d9.D3DCLEAR_TARGET | d3d9.D3DCLEAR_ZBUFFER, clear, 1.0, 0)
        case.draw(device, case.value)
        device.dump(case.name)


def scene_script(cases: Sequence[Case], clear: int = CLEAR) -> SceneScript:
    """One scene script that draws each case at its value and dumps it under the case's name."""
    script = SceneScript(SIZE, SIZE)
    draw_cases(script.device, cases, clear)
    return script
