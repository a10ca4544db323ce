"""``d3d9emu.animate``: a sequence of frames as an animated GIF or numbered PNGs."""

from __future__ import annotations

import os
from collections.abc import Callable, Sequence
from typing import Any

from .headless import to_rgb_array
from .progress import progress


def animate(
    render_frame: Callable[[float], Any],
    times_ms: Sequence[float],
    path: str,
    fps: float | None = None,
    show_progress: bool = True,
) -> list[str]:
    """Calls ``render_frame(t)`` for each time and writes the frames.

    ``render_frame`` returns what it rendered: a device, a surface, an (H, W, 3|4) array or a PIL image.
    ``path`` ending in .gif gives one animated GIF (frame duration from ``fps`` or the spacing of
    ``times_ms``); otherwise ``path`` is a folder that receives frame_0000.png, frame_0001.png, ...
    Returns the paths written.
    """
    from PIL import Image

    if not times_ms:
        raise ValueError("times_ms is empty")
    frames = [
        Image.fromarray(to_rgb_array(render_frame(float(t))), "RGB")
        for t in progress(times_ms, len(times_ms), "frames", show_progress)
    ]
    if path.lower().endswith(".gif"):
        if fps is not None:
            duration = 1000.0 / fps
        elif len(times_ms) > 1:
            duration = (times_ms[-1] - times_ms[0]) / (len(times_ms) - 1)
        else:
            duration = 100.0
        frames[0].save(
            path, save_all=True, append_images=frames[1:], duration=max(int(round(duration)), 10), loop=0
        )
        return [path]
    os.makedirs(path, exist_ok=True)
    written = []
    for index, frame in enumerate(frames):
        name = os.path.join(path, f"frame_{index:04d}.png")
        frame.save(name)
        written.append(name)
    return written
