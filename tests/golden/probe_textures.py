"""Runs texture_probe.c on a real Direct3D 9 and writes texture_probe.hr: a development tool.

The probe creates textures and cube textures with bad and borderline arguments, locks their levels,
faces and rectangles, reads level counts, pitches, LOD, priorities and reference counts, and draws 1x1
textures of several formats to see what the cascade reads of them, on the oracle (Wine's d3d9 under a
virtual X server, in the environment of d3d9emu.scene.oracle_env). It prints one ``check value`` line
per check (an HRESULT or a value read back, in hex); a check that crashes the runtime is recorded as
``check crash`` and the probe resumes after it. The tests read the .hr file; they never need Wine.

    python tests/golden/probe_textures.py
"""

from __future__ import annotations

import sys
from pathlib import Path

from probe_validation import run_probe

HERE = Path(__file__).resolve().parent
SOURCE = HERE / "texture_probe.c"
OUTPUT = HERE / "texture_probe.hr"


def main() -> int:
    names = [line.split('"')[1] for line in SOURCE.read_text().splitlines() if 'CHECK("' in line]
    return run_probe(SOURCE, OUTPUT, names, ["-ld3d9"])


if __name__ == "__main__":
    sys.exit(main())
