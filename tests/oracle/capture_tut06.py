"""Runs tut06_capture.c (the SDK's Tutorial 6 in C) on a real Direct3D 9 with D3DX and writes its frames as
tests/oracle/tut06/tut06_SIZE__tTIME.png: a development tool.

It first runs samples/tut06_meshes.py's stand-in writer in a temporary folder (Tiger.x and tiger.bmp), then
the C program there, so that real D3DX loads the very files the sample writes. tests/test_tut06.py reads
the images; it never needs Wine.

    python tests/oracle/capture_tut06.py
"""

from __future__ import annotations

import importlib.util
import subprocess
import sys
import tempfile
from pathlib import Path

from PIL import Image

from d3d9emu.scene import oracle_env, oracle_player, wine_command
from d3d9emu.scene.oracle import read_ppm, wine_path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent.parent
SOURCE = HERE / "tut06_capture.c"
IMAGES = HERE / "tut06"
FRAMES = [(160, t) for t in (0, 1000, 2500, 6000)] + [(300, 0), (300, 4000)]


def main() -> int:
    spec = importlib.util.spec_from_file_location("tut06", ROOT / "samples" / "tut06_meshes.py")
    assert spec is not None and spec.loader is not None
    sample = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(sample)
    env, wine = oracle_env(oracle_player()), wine_command()
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        sample.write_stand_ins(tmp)
        exe = folder / "tut06_capture.exe"
        subprocess.run(
            ["x86_64-w64-mingw32-gcc", "-O1", str(SOURCE), "-o", str(exe), "-ld3d9", "-ld3dx9"], check=True
        )
        args = [f"{size}:{time}" for size, time in FRAMES]
        run = subprocess.run(
            ["timeout", "120", wine, str(exe), wine_path(folder), *args],
            capture_output=True,
            text=True,
            env=env,
            cwd=tmp,
        )
        print(run.stdout)
        if run.returncode != 0:
            print(run.stderr[-2000:])
            return 1
        IMAGES.mkdir(exist_ok=True)
        for size, time in FRAMES:
            name = f"tut06_{size}__t{time:04d}"
            Image.fromarray(read_ppm(folder / f"{name}.ppm")).save(IMAGES / f"{name}.png")
    print(f"{len(FRAMES)} frames written to {IMAGES}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
