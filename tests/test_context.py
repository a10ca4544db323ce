"""The headless context: EGL by default, OSMesa when forced, both drawing what real D3D9 draws."""

from __future__ import annotations

import ctypes.util
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
SCRIPT = """
import numpy as np
from PIL import Image
import d3d9emu.scene as scene
from d3d9emu.lab.goldens import image_difference
result = scene.play(open({scene!r}).read())
print(result.device.emu.backend)
golden = np.asarray(Image.open({golden!r}).convert("RGB"))
print(image_difference(result.images["t0000"], golden))
"""


@pytest.mark.parametrize("kind", ["egl", "osmesa"])
def test_forced_context_kind_renders_tut04_like_real_d3d9(kind: str) -> None:
    if kind == "osmesa" and ctypes.util.find_library("OSMesa") is None:
        pytest.skip("libOSMesa is not installed (Debian: libosmesa6)")
    code = SCRIPT.format(scene=str(ROOT / "tests/golden/scenes/tut04_300.txt"),
                         golden=str(ROOT / "tests/golden/images/tut04_300__t0000.png"))
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True,
                         env={"D3D9EMU_BACKEND": kind, "PATH": "/usr/bin:/bin"})
    backend, difference = out.stdout.strip().splitlines()[-2:]
    assert backend.startswith(f"moderngl {kind.upper()}: ")
    assert difference == "None"
