"""The lighting lecture's figures: one PNG per figure and a labelled contact sheet.

    python samples/lecture_gallery.py --out gallery/      (the same as: d3d9emu gallery --out gallery/)

The figures are defined in d3d9emu/lab/gallery.py: a red sphere from D3DXCreateSphere under the lecture's
helper lights (d3d9emu.d3dutil), drawn with D3D9's flat and Gouraud shade modes, and with the emulator's
per-pixel (Phong) and per-term views for the figures D3D9 itself cannot draw.
"""

import sys

from d3d9emu.lab.gallery import main

if __name__ == "__main__":
    sys.exit(main())
