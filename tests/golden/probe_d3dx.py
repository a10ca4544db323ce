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

import sys
from pathlib import Path

from probe_validation import run_probe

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
    return run_probe(SOURCE, OUTPUT, check_names(), ["-ld3d9", "-ld3dx9"])


if __name__ == "__main__":
    sys.exit(main())
