"""Captures the golden suite from a real Direct3D 9: a development tool, the tests never run it.

Each scene (tests/golden/authoring/, by topic) makes its D3D9 calls on a recording device, which writes
them as a scene script (``tests/golden/scenes/NAME.txt``); the oracle's player plays the script on a
real IDirect3DDevice9 (Wine's d3d9 under a virtual X server, see the oracle's README), and what it
produced is committed next to the script: every dump as ``tests/golden/images/NAME__DUMP.png`` (RGB)
and the player's output (``op HRESULT`` per command) as ``tests/golden/scenes/NAME.hr``.
tests/test_golden.py then plays the same scripts on d3d9emu.

    python tests/golden/make_goldens.py                 # every scene
    python tests/golden/make_goldens.py fog_table tut04 # some of them
    python tests/golden/make_goldens.py --list
    python tests/golden/make_goldens.py --scripts DIR   # only write the scripts, into DIR (no oracle)

The player is run by d3d9emu.scene.run_oracle; its environment (D3D9EMU_ORACLE_PLAYER, WINEPREFIX,
DISPLAY, WINEDEBUG and their defaults) is described there.

Where Windows is known to differ from Wine (the input W of D3DFVF_XYZW) no scene is captured.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from authoring import SCENES
from PIL import Image

from d3d9emu.scene import run_oracle

HERE = Path(__file__).resolve().parent
SCENES_DIR = HERE / "scenes"
IMAGES_DIR = HERE / "images"


def write_script(name: str, folder: Path = SCENES_DIR) -> str:
    """Writes the scene's script to folder/NAME.txt and gives its text."""
    text = SCENES[name].script().text()
    folder.mkdir(parents=True, exist_ok=True)
    (folder / f"{name}.txt").write_text(text)
    return text


def capture(name: str) -> None:
    """Writes the scene's script, plays it on the oracle and stores its images and HRESULTs."""
    text = write_script(name)
    IMAGES_DIR.mkdir(parents=True, exist_ok=True)
    result = run_oracle(text, folder=HERE)  # texture files: relative to tests/golden
    (SCENES_DIR / f"{name}.hr").write_text(result.stdout)
    for old in IMAGES_DIR.glob(f"{name}__*.png"):
        old.unlink()
    for dump, image in result.images.items():
        Image.fromarray(image, "RGB").save(IMAGES_DIR / f"{name}__{dump}.png", optimize=True)
    print(f"{name}: {len(result.calls)} calls, {len(result.images)} images")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("names", nargs="*", help="scenes to capture (default: all)")
    parser.add_argument("--list", action="store_true", help="list the scenes and exit")
    parser.add_argument("--scripts", type=Path, metavar="DIR", help="write only the scripts, into DIR")
    args = parser.parse_args(argv)
    if args.list:
        for name, found in SCENES.items():
            print(f"{name:24} {found.summary}")
        return 0
    unknown = [n for n in args.names if n not in SCENES]
    if unknown:
        parser.error(f"unknown scenes: {', '.join(unknown)} (see --list)")
    for name in args.names or list(SCENES):
        if args.scripts is not None:
            write_script(name, args.scripts)
        else:
            capture(name)
    return 0


if __name__ == "__main__":
    sys.exit(main())
