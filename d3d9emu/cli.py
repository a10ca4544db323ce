"""The ``d3d9emu`` console script: info, shader, gallery, report, bench."""

from __future__ import annotations

import argparse
import importlib.metadata
import importlib.util
import os
import runpy
import sys
from pathlib import Path

from .backends import create_backend
from .device import devices_created
from .lab.goldens import check_scene, known_differences
from .scene import play


def _version(package: str) -> str:
    try:
        return importlib.metadata.version(package)
    except importlib.metadata.PackageNotFoundError:
        return "not installed"


def info(args: argparse.Namespace) -> int:
    """Backend, GL renderer and version, package versions, and whether the oracle goldens pass."""
    backend = create_backend(args.backend)
    print(f"backend: {backend.description}")
    gl = getattr(backend, "ctx", None)
    if gl is not None:
        print(f"GL_VERSION: {gl.info['GL_VERSION']}")
        print(f"GL_RENDERER: {gl.info['GL_RENDERER']}")
    for package in ("d3d9emu", "numpy", "moderngl", "glcontext", "pillow"):
        print(f"{package}: {_version(package)}")
    scenes = Path(__file__).resolve().parent.parent / "tests" / "golden" / "scenes"
    if not scenes.is_dir():
        print("goldens: not found (they live in the repository's tests/golden/)")
        return 0
    failures = []
    names = sorted(p.stem for p in scenes.glob("*.txt"))
    for name in names:
        problems = check_scene(scenes, name, args.backend)
        if problems:
            failures.append(f"{name}: {problems[0]}")
    print(f"goldens: {len(names) - len(failures)} of {len(names)} real-D3D9 scenes pass")
    known = known_differences(scenes.parent)
    if known:
        print(f"  not compared: {len(known)} dumps known to differ from the oracle (see tolerances.json)")
    for line in failures:
        print(f"  {line}")
    return 1 if failures else 0


def shader(args: argparse.Namespace) -> int:
    """Prints the GLSL for the state at the end of a scene script, or after running a sample."""
    target = Path(args.source)
    if target.suffix == ".txt":
        result = play(target.read_text(encoding="utf-8"), backend=args.backend)
        device = result.device
    else:
        with devices_created() as created:
            argv = sys.argv
            sys.argv = (
                [str(target), "--out", os.devnull]
                if args.sample_args is None
                else [str(target), *args.sample_args]
            )
            try:
                runpy.run_path(str(target), run_name="__main__")
            except SystemExit:
                pass
            finally:
                sys.argv = argv
        if not created:
            print(f"{target} created no device", file=sys.stderr)
            return 1
        device = created[-1]  # released by the sample's Cleanup: its emulator extras still answer
    vs, fs = device.emu.shader_source()
    print("// ---- vertex shader ----")
    print(vs)
    print("// ---- fragment shader ----")
    print(fs)
    return 0


def _run_module(module: str, rest: list[str]) -> int:
    if importlib.util.find_spec(module) is None:
        print(f"{module} is not available in this installation", file=sys.stderr)
        return 1
    entry = importlib.import_module(module)
    return int(entry.main(rest) or 0)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="d3d9emu", description="Direct3D 9 fixed-function emulator")
    sub = parser.add_subparsers(dest="command", required=True)
    p = sub.add_parser("info", help="backend, GL renderer, package versions, golden check")
    p.add_argument("--backend", default=None)
    p = sub.add_parser("shader", help="print the generated GLSL for a scene script or a sample")
    p.add_argument("source", help="a scene script (.txt) or a sample (.py)")
    p.add_argument("--backend", default=None)
    p.add_argument("--sample-args", nargs=argparse.REMAINDER, default=None)
    for name, help_text in (
        ("gallery", "render the lecture's figures"),
        ("report", "error against run time"),
        ("bench", "speed against a native D3D9 program"),
    ):
        sub.add_parser(name, help=help_text, add_help=False)
    # gallery, report and bench take their own options: pass everything after the command through
    args, rest = parser.parse_known_args(argv)
    args.rest = rest
    if args.command == "info":
        return info(args)
    if args.command == "shader":
        return shader(args)
    module = {"gallery": "d3d9emu.lab.gallery", "report": "d3d9emu.lab.report", "bench": "d3d9emu.lab.bench"}[
        args.command
    ]
    return _run_module(module, args.rest)


if __name__ == "__main__":
    sys.exit(main())
