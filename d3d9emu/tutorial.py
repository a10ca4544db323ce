"""The command line the ported SDK tutorials share (samples/tut0N_*.py): frames at given times, a folder
of PNGs, a GIF, or the SDK's own wWinMain and message loop with --window.

The tutorials keep their own code (InitD3D, Render, wWinMain...) line for line; only what the emulator
adds around them lives here.
"""

from __future__ import annotations

import argparse
import os
from collections.abc import Callable
from typing import Any

from . import win32
from .constants import D3DPOOL_SYSTEMMEM, D3DXIFF_PNG
from .d3dx import D3DXSaveSurfaceToFile


def save_back_buffer(device: Any, path: str) -> None:
    """Saves the back buffer the way a D3D9 program would: GetRenderTargetData into system memory."""
    target = device.GetRenderTarget(0)
    desc = target.GetDesc()
    system = device.CreateOffscreenPlainSurface(desc.Width, desc.Height, desc.Format, D3DPOOL_SYSTEMMEM, None)
    device.GetRenderTargetData(target, system)
    D3DXSaveSurfaceToFile(path, D3DXIFF_PNG, system, None, None)
    system.Release()
    target.Release()


def run_message_loop(winmain: Callable[..., int], frames: int, fps: float, gif: str | None) -> int:
    """The SDK's wWinMain: in a real window (0 frames: until Escape or the window is closed), or for
    ``frames`` frames of a scripted clock at ``fps``, headless, the frames written to ``gif``."""
    instance = win32.GetModuleHandle(win32.NULL)
    if not frames:
        return winmain(instance, win32.NULL, "", win32.SW_SHOWDEFAULT)
    with win32.simulate(frames=frames, fps=fps, record=bool(gif)) as desktop:
        code = winmain(instance, win32.NULL, "", win32.SW_SHOWDEFAULT)
    if gif:
        desktop.frames[0].save(gif, save_all=True, append_images=desktop.frames[1:],
                               duration=int(1000 / fps), loop=0)  # fmt: skip
        print(f"wrote {gif} ({len(desktop.frames)} frames of the message loop)")
    return code


def frame_arguments(description: str, size: str = "300x300") -> argparse.ArgumentParser:
    """The options every tutorial takes (a tutorial may add its own before parsing)."""
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("--time-ms", type=float, default=0.0, help="timeGetTime() of a single frame")
    parser.add_argument("--frames", type=int, default=0, help="render this many frames from --time-ms")
    parser.add_argument("--fps", type=float, default=30.0, help="frames per second of --frames/--gif")
    parser.add_argument("--out", default=None, help="PNG path (one frame) or folder (--frames)")
    parser.add_argument("--gif", default=None, help="write the frames as an animated GIF")
    parser.add_argument("--size", default=size, help=f"back buffer WxH (the SDK's window is {size})")
    parser.add_argument("--backend", default=None, help='"gl" (default) or "reference"')
    parser.add_argument(
        "--window", action="store_true", help="run the SDK's wWinMain and message loop (--frames: headless)"
    )
    return parser


def run_tutorial(
    args: argparse.Namespace,
    winmain: Callable[..., int],
    init: Callable[[tuple[int, int]], bool],
    render_frame: Callable[[float], Any],
    save_frame: Callable[[str], None],
    cleanup: Callable[[], None],
    name: str,
    describe: Callable[[], str],
) -> int:
    """What a tutorial's main does with the parsed options: --window runs ``winmain``; otherwise ``init``
    on a (width, height) "window", the frames rendered and written, ``cleanup``. ``name`` is the sample's
    file stem (tut04_lights): PNGs are named after it; ``describe`` says what the one-frame line prints."""
    width, height = (int(v) for v in args.size.lower().split("x"))
    if args.backend:
        os.environ["D3D9EMU_BACKEND"] = args.backend
    if args.window:
        return run_message_loop(winmain, args.frames, args.fps, args.gif)
    code = 0
    if init((width, height)):
        times = [args.time_ms + 1000.0 * k / args.fps for k in range(max(args.frames, 1))]
        if args.gif or args.frames:
            _write_frames(args, times, render_frame, save_frame, name.split("_", 1)[0])
        else:
            render_frame(times[0])
            path = args.out or f"{name}.png"
            save_frame(path)
            print(f"wrote {path} (t = {times[0]:g} ms, {width}x{height}, {describe()})")
    else:
        code = 1
    cleanup()
    return code


def _write_frames(
    args: argparse.Namespace,
    times: list[float],
    render_frame: Callable[[float], Any],
    save_frame: Callable[[str], None],
    prefix: str,
) -> None:
    frames = []
    if args.out:
        os.makedirs(args.out, exist_ok=True)
    for k, t in enumerate(times):
        surface = render_frame(t)
        if args.out:
            save_frame(os.path.join(args.out, f"{prefix}_{k:04d}.png"))
        if args.gif:
            frames.append(surface.to_image())
    if args.gif:
        duration = int(1000 / args.fps)
        frames[0].save(args.gif, save_all=True, append_images=frames[1:], duration=duration, loop=0)
        print(f"wrote {args.gif} ({len(frames)} frames)")
    if args.out:
        print(f"wrote {len(times)} frames to {args.out}")
