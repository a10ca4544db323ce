"""The golden suite: scenes captured on a real Direct3D 9 (tests/golden/make_goldens.py), replayed here.

For every scene script the HRESULT of every call must equal the real D3D9's, and every dumped image
must match the captured one within the issue's tolerance (the texture scenes: within their own, below).
No Wine is needed.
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
from d3d9emu.lab.goldens import check_scene, known_differences, tolerances
from d3d9emu.scene import SceneScript, script_d3dx
from d3d9emu.scene.ops import TexelTexture, Tokens, next_op

GOLDEN = Path(__file__).parent / "golden"
SCENE_FILES = sorted((GOLDEN / "scenes").glob("*.txt"))
BACKENDS = ["gl", "reference"]


# Tolerances of the texture scenes, per backend and per dump, and the dumps where d3d9emu and the oracle
# knowingly disagree (each with why): tests/golden/tolerances.json, read by d3d9emu.lab.goldens.
TOLERANCES = tolerances(GOLDEN)
KNOWN_DIFFERENCES = known_differences(GOLDEN)
CORE_SCENES = [p for p in SCENE_FILES if p.stem not in TOLERANCES.scenes]
TEXTURE_SCENES = [p for p in SCENE_FILES if p.stem in TOLERANCES.scenes]


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("scene", TEXTURE_SCENES, ids=[p.stem for p in TEXTURE_SCENES])
def test_texture_golden(scene: Path, backend: str) -> None:
    # Tolerance: tolerances.json's for the dump, else the scene's for the backend; HRESULTs exact.
    problems = check_scene(scene.parent, scene.stem, backend)
    assert not problems, f"{scene.stem} differs from real D3D9:\n" + "\n".join(problems)


KNOWN_SCENES = sorted({GOLDEN / "scenes" / f"{name}.txt" for name, _ in KNOWN_DIFFERENCES})


@pytest.mark.xfail(strict=False, reason="KNOWN_DIFFERENCES: d3d9emu and the oracle disagree (each says why)")
@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("scene", KNOWN_SCENES, ids=[p.stem for p in KNOWN_SCENES])
def test_texture_golden_known_differences(scene: Path, backend: str) -> None:
    problems = check_scene(scene.parent, scene.stem, backend, known=True)
    assert not problems, f"{scene.stem} differs from real D3D9:\n" + "\n".join(problems)


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("scene", CORE_SCENES, ids=[p.stem for p in CORE_SCENES])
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
    with pytest.raises(ValueError, match="Format"):
        device.CreateTexture(4, 4, 1, 0, 22, 1, None)  # X8R8G8B8: tex creates A8R8G8B8 only
    with pytest.raises(ValueError, match="pTexture"):
        device.SetTexture(0, "a texture of no kind the script knows")
    with pytest.raises(ValueError, match="pRect"):
        device.CreateTexture(4, 4, 1, 0, 21, 1, None).LockRect(0, (0, 0, 2, 2), 0)
    with pytest.raises(AttributeError):
        device.SetStreamSource(0, None, 0, 0)


def test_the_recording_device_writes_texture_calls_as_the_player_reads_them() -> None:
    script = SceneScript(8, 8)
    device = script.device
    texture = device.CreateTexture(4, 2, 0, 0, 21, 1, None)  # A8R8G8B8, MANAGED; Levels 0: the chain
    assert texture.GetLevelCount() == 3
    locked = texture.LockRect(1, None, 0)
    assert locked.Pitch == 8
    locked.pBits[0, :4] = [0x10, 0x20, 0x30, 0x40]  # B, G, R, A of texel (0, 0) of level 1
    texture.UnlockRect(1)
    device.SetTexture(2, texture)
    device.SetTexture(3, script_d3dx.D3DXCreateTextureFromFile(device, "textures\\a.dds"))
    device.SetTexture(2, None)
    device.SetTextureStageState(1, 1, 4)
    device.SetSamplerState(0, 5, 2)
    device.Clear(0, None, 1, 0xFF102030, 0.5, 7)
    device.Clear(2, [(0, 0, 2, 2), (4, 4, 6, 8)], 3, 0xFF000000, 1.0, 0)
    assert script.lines[1:] == [
        "tex 2 4 2 3 0x0 0x0 0x0 0x0 0x0 0x0 0x0 0x0 0x40302010 0x0 0x0",
        "texfile 3 textures\\a.dds",
        "notex 2",
        "tss 1 1 0x4",
        "ss 0 5 0x2",
        "clearx 0x1 0xff102030 0.5 7",
        "clearr 2 0 0 2 2 4 4 6 8 0x3 0xff000000 1.0 0",
    ]
    tokens = Tokens(script.lines[1])
    op = next_op(tokens)
    assert op is not None
    stage, read = op.read(tokens)
    assert stage == 2 and isinstance(read, TexelTexture)
    assert [level.shape for level in read.levels] == [(2, 4), (1, 2), (1, 1)]
    assert int(read.levels[1][0, 0]) == 0x40302010
