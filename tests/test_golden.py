"""The golden suite: scenes captured on a real Direct3D 9 (tests/golden/make_goldens.py), replayed here.

For every scene script the HRESULT of every call must equal the real D3D9's, and every dumped image
must match the captured one within the issue's tolerance. No Wine is needed.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from d3d9emu.lab.goldens import check_scene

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
