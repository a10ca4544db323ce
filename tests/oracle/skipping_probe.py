"""The run loop the C probes of this folder share: a development tool (it needs the oracle's Wine).

A probe prints a check's name before making the call, and ``check value`` once it returns; a call that
crashes the runtime leaves its name alone on the last line. The probe is run again with the names of the
checks that crashed as arguments (it skips them and prints ``check crash``) until it runs to its end.
"""

from __future__ import annotations

import subprocess
import tempfile
from pathlib import Path

from d3d9emu.scene import oracle_env, oracle_player, wine_command


def run_skipping_probe(source: Path, output: Path, skipped_prefixes: tuple[str, ...] = ("setup ",)) -> int:
    """Builds ``source`` with mingw against d3d9, runs it on the oracle until it ends, writes its check
    lines (less those starting with ``skipped_prefixes``) to ``output``."""
    env, wine = oracle_env(oracle_player()), wine_command()
    with tempfile.TemporaryDirectory() as tmp:
        exe = Path(tmp) / source.with_suffix(".exe").name
        subprocess.run(["x86_64-w64-mingw32-gcc", "-O1", str(source), "-o", str(exe), "-ld3d9"], check=True)
        crashed: list[str] = []
        while True:
            run = subprocess.run(["timeout", "60", wine, str(exe), *crashed], capture_output=True, text=True,
                                 env=env)  # fmt: skip
            lines = [
                line
                for line in run.stdout.splitlines()
                if line.strip() and not line.startswith(skipped_prefixes)
            ]
            if run.returncode == 0:
                break
            if not lines or len(lines[-1].split()) != 1:
                raise RuntimeError(f"the probe failed outside a check (exit {run.returncode})")
            crashed.append(lines[-1].split()[0])
    output.write_text("\n".join(lines) + "\n")
    print(f"{len(lines)} checks written to {output.name}")
    return 0
