"""Runs d3dx_probe.c on a real Direct3D 9 with D3DX and writes d3dx_probe.hr: a development tool.

The probe calls the D3DX shape constructors with bad arguments, reads back what ID3DXMesh::DrawSubset
leaves set on the device, and checks D3DXSaveSurfaceToFile's arguments, on the oracle (Wine's d3d9 and
d3dx9 under a virtual X server, in the environment of d3d9emu.scene.oracle_env). It prints one
``check value`` line per check (an HRESULT or a value read back, in hex); a check that crashes the runtime
is recorded as ``check crash`` and the probe resumes after it. The tests read the .hr file; they never
need Wine.

    python tests/golden/probe_d3dx.py
"""

from __future__ import annotations

import subprocess
import sys
import tempfile
from pathlib import Path

from d3d9emu.scene import oracle_env, oracle_player, wine_command

HERE = Path(__file__).resolve().parent
SOURCE = HERE / "d3dx_probe.c"
OUTPUT = HERE / "d3dx_probe.hr"


def check_names() -> list[str]:
    """The probe's checks in the order it runs them (the AFTER macro's six per prefix expanded)."""
    names: list[str] = []
    after = ["fvf", "declaration_set", "stream_is_mesh", "stream_offset", "stream_stride", "indices_are_mesh"]
    for line in SOURCE.read_text().splitlines():
        stripped = line.strip()
        if stripped.startswith('CHECK("'):
            names.append(stripped.split('"')[1])
        elif stripped.startswith('AFTER("'):
            prefix = stripped.split('"')[1]
            names += [f"{prefix}_{suffix}" for suffix in after]
    return names


def main() -> int:
    env, wine = oracle_env(oracle_player()), wine_command()
    names = check_names()
    with tempfile.TemporaryDirectory() as tmp:
        exe = Path(tmp) / "d3dx_probe.exe"
        subprocess.run(
            ["x86_64-w64-mingw32-gcc", "-O1", str(SOURCE), "-o", str(exe), "-ld3d9", "-ld3dx9"], check=True
        )
        lines: list[str] = []
        first = 0
        while first < len(names):
            run = subprocess.run(
                ["timeout", "60", wine, str(exe), str(first)], capture_output=True, text=True, env=env
            )
            done = [
                line for line in run.stdout.splitlines() if line.strip() and not line.startswith("setup ")
            ]
            lines += done
            first += len(done)
            if run.returncode == 0:
                break
            lines.append(f"{names[first]} crash")
            first += 1
    OUTPUT.write_text("\n".join(lines) + "\n")
    print(f"{len(lines)} checks written to {OUTPUT.name}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
