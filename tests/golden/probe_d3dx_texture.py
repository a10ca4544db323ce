"""Runs d3dx_texture_probe.c on a real Direct3D 9 with D3DX and writes d3dx_texture_probe.hr, plus the files
D3DXSaveTextureToFile wrote, under tests/data/textures/oracle_saved: a development tool.

The probe loads the image files of tests/data/textures (written by make_textures.py) with the D3DX texture
functions on the oracle (Wine's d3d9 and d3dx9 under a virtual X server, in the environment of
d3d9emu.scene.oracle_env) and records each call's HRESULT, the D3DXIMAGE_INFO and every level's bytes. The
tests read the .hr file; they never need Wine.

    python tests/golden/probe_d3dx_texture.py
"""

from __future__ import annotations

import shutil
import subprocess
import sys
import tempfile
from pathlib import Path, PureWindowsPath

from d3d9emu.scene import oracle_env, oracle_player, wine_command

HERE = Path(__file__).resolve().parent
SOURCE = HERE / "d3dx_texture_probe.c"
OUTPUT = HERE / "d3dx_texture_probe.hr"
DATA = HERE.parent / "data" / "textures"
SAVED = DATA / "oracle_saved"


def windows_path(path: Path) -> str:
    return str(PureWindowsPath("Z:\\", *path.resolve().parts[1:]))


def main() -> int:
    env, wine = oracle_env(oracle_player()), wine_command()
    with tempfile.TemporaryDirectory() as tmp:
        exe = Path(tmp) / "d3dx_texture_probe.exe"
        subprocess.run(
            ["x86_64-w64-mingw32-gcc", "-O1", str(SOURCE), "-o", str(exe), "-ld3d9", "-ld3dx9"], check=True
        )
        saved = Path(tmp) / "saved"
        saved.mkdir()
        run = subprocess.run(
            ["timeout", "120", wine, str(exe), windows_path(DATA), windows_path(saved)],
            capture_output=True,
            text=True,
            env=env,
            check=True,
        )
        lines = [line for line in run.stdout.splitlines() if line.strip() and not line.startswith("setup ")]
        OUTPUT.write_text("\n".join(lines) + "\n")
        shutil.rmtree(SAVED, ignore_errors=True)
        shutil.copytree(saved, SAVED)
    print(f"{sum(line.startswith('case ') for line in lines)} cases written to {OUTPUT.name}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
