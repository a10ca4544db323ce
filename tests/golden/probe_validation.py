"""Runs validation_probe.c on a real Direct3D 9 and writes validation_probe.hr: a development tool.

The probe makes the bad-input calls of tests/test_validation.py on a real IDirect3DDevice9 (the oracle:
Wine's d3d9 under a virtual X server, in the environment of d3d9emu.scene.oracle_env) and prints one
``check HRESULT`` line per call. A check that crashes the runtime is recorded as ``check crash`` and the
probe resumes after it. The tests read the .hr file; they never need Wine.

    python tests/golden/probe_validation.py
"""

from __future__ import annotations

import subprocess
import sys
import tempfile
from pathlib import Path

from d3d9emu.scene import oracle_env, oracle_player, wine_command

HERE = Path(__file__).resolve().parent
SOURCE = HERE / "validation_probe.c"
OUTPUT = HERE / "validation_probe.hr"


def run_probe(source: Path, output: Path, names: list[str], libraries: list[str]) -> int:
    """Builds ``source`` with mingw, runs it on the oracle from check 0, restarting after each crash, and
    writes one ``check value`` line per check of ``names`` (``check crash`` where the runtime died)."""
    env, wine = oracle_env(oracle_player()), wine_command()
    with tempfile.TemporaryDirectory() as tmp:
        exe = Path(tmp) / source.with_suffix(".exe").name
        build = ["x86_64-w64-mingw32-gcc", "-O1", str(source), "-o", str(exe), *libraries]
        subprocess.run(build, check=True)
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
    output.write_text("\n".join(lines) + "\n")
    print(f"{len(lines)} checks written to {output.name}")
    return 0


def main() -> int:
    names = [line.split('"')[1] for line in SOURCE.read_text().splitlines() if 'CHECK("' in line]
    return run_probe(SOURCE, OUTPUT, names, ["-ld3d9"])


if __name__ == "__main__":
    sys.exit(main())
