"""Runs target_probe.c on a real Direct3D 9 and writes target_probe.txt: a development tool.

The probe calls the render-target and surface-copy methods that tests/test_render_targets.py and
tests/test_surface_copies.py check on the oracle (Wine's d3d9 under a virtual X server, in the environment
of d3d9emu.scene.oracle_env) and prints one ``check value`` line per call (an HRESULT or a value read
back, in hex; an image as its D3DCOLORs, comma-separated, row after row). The probe prints a check's
name before making the call, so a call that crashes the runtime leaves its name alone on the last line:
the probe is run again with that check skipped (and recorded as ``check crash``) until it runs to its end.
The tests read the .txt file; they never need Wine.

    python tests/oracle/probe_targets.py
"""

from __future__ import annotations

import subprocess
import sys
import tempfile
from pathlib import Path

from d3d9emu.scene import oracle_env, oracle_player, wine_command

HERE = Path(__file__).resolve().parent
SOURCE = HERE / "target_probe.c"
OUTPUT = HERE / "target_probe.txt"


def main() -> int:
    env, wine = oracle_env(oracle_player()), wine_command()
    with tempfile.TemporaryDirectory() as tmp:
        exe = Path(tmp) / "target_probe.exe"
        subprocess.run(["x86_64-w64-mingw32-gcc", "-O1", str(SOURCE), "-o", str(exe), "-ld3d9"], check=True)
        crashed: list[str] = []
        while True:
            command = ["timeout", "60", wine, str(exe), *crashed]
            run = subprocess.run(command, capture_output=True, text=True, env=env)
            lines = [
                line for line in run.stdout.splitlines() if line.strip() and not line.startswith("setup ")
            ]
            if run.returncode == 0:
                break
            if not lines or len(lines[-1].split()) != 1:
                raise RuntimeError(f"the probe failed outside a check (exit {run.returncode})")
            crashed.append(lines[-1].split()[0])
    OUTPUT.write_text("\n".join(lines) + "\n")
    print(f"{len(lines)} checks written to {OUTPUT.name}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
