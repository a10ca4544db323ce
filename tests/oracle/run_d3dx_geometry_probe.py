"""Runs d3dx_geometry_probe.c on the oracle's D3DX 9 and writes d3dx_geometry_probe.txt: a development tool.

The probe feeds seeded inputs to D3DX's geometry functions (Wine's d3dx9 under a virtual X server, in the
environment of d3d9emu.scene.oracle_env) and prints each call's inputs and outputs as float bits. The
tests read the .txt file; they never need Wine.

    python tests/oracle/run_d3dx_geometry_probe.py
"""

from __future__ import annotations

import subprocess
import sys
import tempfile
from pathlib import Path

from d3d9emu.scene import oracle_env, oracle_player, wine_command

HERE = Path(__file__).resolve().parent
SOURCE = HERE / "d3dx_geometry_probe.c"
OUTPUT = HERE / "d3dx_geometry_probe.txt"


def main() -> int:
    env, wine = oracle_env(oracle_player()), wine_command()
    with tempfile.TemporaryDirectory() as tmp:
        exe = Path(tmp) / "d3dx_geometry_probe.exe"
        build = ["x86_64-w64-mingw32-gcc", "-O1", str(SOURCE), "-o", str(exe), "-ld3d9", "-ld3dx9"]
        subprocess.run(build, check=True)
        run = subprocess.run(
            ["timeout", "120", wine, str(exe)], capture_output=True, text=True, env=env, check=True
        )
    OUTPUT.write_text(run.stdout)
    print(f"{len(run.stdout.splitlines())} calls written to {OUTPUT.name}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
