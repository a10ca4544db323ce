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

import sys
from pathlib import Path

from skipping_probe import run_skipping_probe

HERE = Path(__file__).resolve().parent
SOURCE = HERE / "target_probe.c"
OUTPUT = HERE / "target_probe.txt"


def main() -> int:
    return run_skipping_probe(SOURCE, OUTPUT)


if __name__ == "__main__":
    sys.exit(main())
