"""The golden suite: scenes captured on a real Direct3D 9 (tests/golden/make_goldens.py), replayed here.

For every scene script the HRESULT of every call must equal the real D3D9's, and every dumped image
must match the captured one within the issue's tolerance. No Wine is needed.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from d3d9emu.constants import (
    D3DCLEAR_TARGET,
    D3DCLEAR_ZBUFFER,
    D3DFMT_INDEX16,
    D3DFMT_INDEX32,
    D3DPT_TRIANGLELIST,
)
from d3d9emu.lab.goldens import check_scene
from d3d9emu.scene import SceneScript
from d3d9emu.scene.ops import Tokens, next_op

GOLDEN = Path(__file__).parent / "golden"
SCENE_FILES = sorted((GOLDEN / "scenes").glob("*.txt"))
BACKENDS = ["gl", "reference"]


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("scene", SCENE_FILES, ids=[p.stem for p in SCENE_FILES])
def test_golden(scene: Path, backend: str) -> None:
    # The tolerance (d3d9emu/lab/goldens.py): HRESULTs exact; at least 99% of pixels within 2/255 on every
    # channel and at most 0.2% off by more than 24/255 (triangle edges that land a sample differently).
    problems = check_scene(scene.parent, scene.stem, backend)
    assert not problems, f"{scene.stem} differs from real D3D9:\n" + "\n".join(problems)


@pytest.mark.parametrize("scene", SCENE_FILES, ids=[p.stem for p in SCENE_FILES])
def test_the_table_of_operations_writes_what_it_reads(scene: Path) -> None:
    # The writer and the player are built from one table: every command of the scripts the oracle
    # played reads back into the call it stands for, and that call writes the same command again.
    for line in scene.read_text(encoding="utf-8").splitlines()[1:]:
        tokens = Tokens(line)
        op = next_op(tokens)
        assert op is not None
        assert op.write(*op.read(tokens)) == line
        assert next_op(tokens) is None, line


def test_the_recording_device_refuses_calls_the_script_cannot_carry() -> None:
    device = SceneScript(8, 8).device
    with pytest.raises(ValueError, match="pRects"):
        device.Clear(0, [(0, 0, 4, 4)], D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0, 1.0, 0)
    words = np.zeros((3, 4), np.uint32)
    with pytest.raises(ValueError, match="IndexDataFormat"):
        device.DrawIndexedPrimitiveUP(D3DPT_TRIANGLELIST, 0, 3, 1, [0, 1, 2], D3DFMT_INDEX32, words, 16)
    with pytest.raises(ValueError, match="NumVertices"):
        device.DrawIndexedPrimitiveUP(D3DPT_TRIANGLELIST, 0, 4, 1, [0, 1, 2], D3DFMT_INDEX16, words, 16)
    with pytest.raises(AttributeError):
        device.SetTexture(0, None)
