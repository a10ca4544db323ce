"""Runs sprite_font_probe.c on the oracle (a real Direct3D 9 with D3DX) and writes what it printed to
sprite_font_probe.txt and its images to sprite_font/*.png: a development tool. The tests read those files;
they never need Wine.

    python tests/oracle/capture_sprite_font.py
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
SOURCE = HERE / "sprite_font_probe.c"
OUTPUT = HERE / "sprite_font_probe.txt"
IMAGES = HERE / "sprite_font"


def main() -> int:
    env, wine = oracle_env(oracle_player()), wine_command()
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp)
        exe = out / "sprite_font_probe.exe"
        libraries = ["-ld3d9", "-ld3dx9", "-lgdi32"]
        build = ["x86_64-w64-mingw32-gcc", "-O1", str(SOURCE), "-o", str(exe), *libraries]
        subprocess.run(build, check=True)
        run = subprocess.run(
            ["timeout", "120", wine, str(exe), wine_path(out)],
            capture_output=True,
            text=True,
            env=env,
            check=True,
        )
        OUTPUT.write_text(run.stdout)
        IMAGES.mkdir(exist_ok=True)
        dumps = [line.split()[1] for line in run.stdout.splitlines() if line.startswith("dump ")]
        for name in dumps:
            Image.fromarray(read_ppm(out / f"{name}.ppm")).save(IMAGES / f"{name}.png")
    print(f"{len(dumps)} images written to {IMAGES}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
