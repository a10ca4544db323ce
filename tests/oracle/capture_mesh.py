"""Runs mesh_probe.c on a real Direct3D 9 with D3DX and writes mesh_probe.txt: a development tool.

The probe loads each .x file of xfiles.py (text, binary, malformed, and full.x as d3d9emu's
D3DXSaveMeshToX writes it) with D3DXLoadMeshFromX on the oracle (Wine's d3d9 and d3dx9 under a virtual X
server, in the environment of d3d9emu.scene.oracle_env) and prints what D3DX made of it, then its
D3DXCreateMesh*, D3DXComputeNormals, CloneMeshFVF and OptimizeInplace checks. tests/test_xfile.py and
tests/test_mesh.py read the output; they never need Wine.

    python tests/oracle/capture_mesh.py
"""

from __future__ import annotations

import subprocess
import sys
import tempfile
from pathlib import Path

import xfiles

from d3d9emu.scene import oracle_env, oracle_player, wine_command
from d3d9emu.scene.oracle import wine_path

HERE = Path(__file__).resolve().parent
SOURCE = HERE / "mesh_probe.c"
OUTPUT = HERE / "mesh_probe.txt"


def main() -> int:
    env, wine = oracle_env(oracle_player()), wine_command()
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        exe = folder / "mesh_probe.exe"
        subprocess.run(
            ["x86_64-w64-mingw32-gcc", "-O1", str(SOURCE), "-o", str(exe), "-ld3d9", "-ld3dx9"], check=True
        )
        files: dict[str, bytes] = {
            n: t.encode() for n, t in {**xfiles.TEXT_FILES, **xfiles.MALFORMED}.items()
        }
        files.update(xfiles.binary_files())
        files.update(xfiles.saved_files(tmp))
        for name, data in files.items():
            (folder / f"{name}.x").write_bytes(data)
        args = [wine_path(folder / f"{name}.x") for name in files]
        args += [wine_path(folder / "missing.x"), "special"]
        run = subprocess.run(
            ["timeout", "120", wine, str(exe), *args], capture_output=True, text=True, env=env
        )
        if run.returncode != 0:
            print(run.stdout[-2000:], run.stderr[-2000:])
            return 1
    OUTPUT.write_text(run.stdout)
    print(f"{run.stdout.count('file ')} sections written to {OUTPUT.name}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
