"""Runs pixelops_probe.c on a real Direct3D 9 and writes pixelops_probe.hr: a development tool.

The probe makes the stencil-clear, scissor-rectangle and occlusion-query calls tests/test_pixel_ops.py
checks on the oracle (Wine's d3d9 under a virtual X server, in the environment of
d3d9emu.scene.oracle_env) and prints one ``check value`` line per call (an HRESULT or a value read back,
in hex). The tests read the .hr file; they never need Wine.

    python tests/oracle/probe_pixelops.py
"""

from __future__ import annotations

import subprocess
import sys
import tempfile
from pathlib import Path

from d3d9emu.scene import oracle_env, oracle_player, wine_command

HERE = Path(__file__).resolve().parent
SOURCE = HERE / "pixelops_probe.c"
OUTPUT = HERE / "pixelops_probe.hr"


def main() -> int:
    env, wine = oracle_env(oracle_player()), wine_command()
    with tempfile.TemporaryDirectory() as tmp:
        exe = Path(tmp) / "pixelops_probe.exe"
        subprocess.run(["x86_64-w64-mingw32-gcc", "-O1", str(SOURCE), "-o", str(exe), "-ld3d9"], check=True)
        run = subprocess.run(["timeout", "120", wine, str(exe)], capture_output=True, text=True, env=env,
                             check=True)
    OUTPUT.write_text(run.stdout)
    print(f"{len(run.stdout.splitlines())} checks written to {OUTPUT.name}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
