"""Runs texture_scenes.c on a real Direct3D 9 and writes its images: a development tool.

The program draws the texture scenes the oracle's scene player cannot express (cube textures, V8U8 and
X8L8V8U8 bump textures, the ANISOTROPIC filter, TEMP and D3DTSS_CONSTANT, textures changed and rewritten
between draws) on the oracle (Wine's d3d9 under a virtual X server, in the environment of
d3d9emu.scene.oracle_env) and dumps each as a PPM. This script builds it with mingw, runs it, and writes
every image as images/texture_scenes/NAME.png and the program's ``name HRESULT`` lines as
images/texture_scenes/calls.hr. tests/test_texture_scenes.py reads them; it never needs Wine.

    python tests/golden/capture_texture_scenes.py
"""

from __future__ import annotations

import subprocess
import sys
import tempfile
from pathlib import Path

from PIL import Image

from d3d9emu.scene import oracle_env, oracle_player, wine_command
from d3d9emu.scene.oracle import read_ppm, wine_path

HERE = Path(__file__).resolve().parent
SOURCE = HERE / "texture_scenes.c"
IMAGES = HERE / "images" / "texture_scenes"


def main() -> int:
    env, wine = oracle_env(oracle_player()), wine_command()
    with tempfile.TemporaryDirectory() as tmp:
        exe = Path(tmp) / "texture_scenes.exe"
        build = ["x86_64-w64-mingw32-gcc", "-O1", str(SOURCE), "-o", str(exe), "-ld3d9", "-ld3dx9"]
        subprocess.run(build, check=True)
        out = Path(tmp) / "out"
        out.mkdir()
        run = subprocess.run(["timeout", "120", wine, str(exe), wine_path(out)], capture_output=True,
                             text=True, env=env)
        if run.returncode != 0:
            print(run.stdout, run.stderr, sep="\n")
            raise SystemExit(f"texture_scenes exited with {run.returncode}")
        IMAGES.mkdir(parents=True, exist_ok=True)
        calls, dumps = [], []
        for line in run.stdout.splitlines():
            if line.startswith("dump "):
                dumps.append(line.split()[1])
            elif line.strip():
                calls.append(line.strip())
        for name in dumps:
            Image.fromarray(read_ppm(out / f"{name}.ppm")).save(IMAGES / f"{name}.png")
        (IMAGES / "calls.hr").write_text("\n".join(calls) + "\n")
    print(f"{len(dumps)} images and {len(calls)} calls written to {IMAGES}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
