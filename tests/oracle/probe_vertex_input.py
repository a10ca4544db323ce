"""Runs vertex_input_probe.c on a real Direct3D 9 and writes vertex_input_probe.hr: a development tool.

The probe calls the IDirect3DDevice9 methods that tests/test_vertex_declarations.py,
tests/test_streams.py and tests/test_process_vertices.py check on the oracle (Wine's d3d9 under a
virtual X server, in the environment of d3d9emu.scene.oracle_env) and prints one ``check value`` line
per call (an HRESULT, a value read back or a pixel, in hex). The probe prints a check's name before
making the call, so a call that crashes the runtime leaves its name alone on the last line: the probe is
run again with that check skipped (and recorded as ``check crash``) until it runs to its end. The tests
read the .hr file; they never need Wine.

    python tests/oracle/probe_vertex_input.py
"""

from __future__ import annotations

import sys
from pathlib import Path

from skipping_probe import run_skipping_probe

HERE = Path(__file__).resolve().parent
SOURCE = HERE / "vertex_input_probe.c"
OUTPUT = HERE / "vertex_input_probe.hr"


def main() -> int:
    return run_skipping_probe(SOURCE, OUTPUT, ("setup ", "done "))


if __name__ == "__main__":
    sys.exit(main())
