"""The oracle: a scene script played on a real D3D9 (Wine's d3d9 under a virtual X server).

``run_oracle`` needs the oracle set up by the shared oracle's setup.sh (Wine, a virtual X server
and player.exe); it is a development tool, the tests never run it. Environment:

    D3D9EMU_ORACLE_PLAYER  the player, default player.exe in the oracle's folder: ORACLE_DIR, or
                           d3d9-oracle in the temporary directory (what the oracle's setup.sh uses)
    WINEPREFIX             default: the folder "prefix" beside the player
    DISPLAY                default :77 (the oracle's X server)
    WINEDEBUG              default -all
    WINEDLLOVERRIDES       default winedbg.exe=d (a crash ends the player instead of hanging it)
"""

from __future__ import annotations

import os
import shutil
import subprocess
import tempfile
from dataclasses import dataclass
from pathlib import Path, PurePosixPath

import numpy as np

from ..constants import FAILED
from .ops import dump_name


def parse_calls(text: str) -> list[tuple[str, int]]:
    """The oracle player's output lines ``op hhhhhhhh`` as (op, HRESULT) pairs."""
    calls = []
    for line in text.splitlines():
        parts = line.split()
        if len(parts) == 2:
            calls.append((parts[0], int(parts[1], 16)))
    return calls


ORACLE_PLAYER_VAR = "D3D9EMU_ORACLE_PLAYER"


def oracle_dir() -> Path:
    """Where the shared oracle's setup.sh installs player.exe and bench.exe (its ORACLE_DIR default)."""
    return Path(os.environ.get("ORACLE_DIR") or os.path.join(tempfile.gettempdir(), "d3d9-oracle"))


DEFAULT_ORACLE_PLAYER = str(oracle_dir() / "player.exe")


class OracleError(RuntimeError):
    """The oracle could not be run, or the player failed on a script."""


def oracle_player() -> Path:
    """The player's path: $D3D9EMU_ORACLE_PLAYER, else the setup.sh default."""
    return Path(os.environ.get(ORACLE_PLAYER_VAR, DEFAULT_ORACLE_PLAYER))


def oracle_env(player: Path | None = None) -> dict[str, str]:
    """The environment to run Wine programs of the oracle in: WINEPREFIX (default: "prefix" beside
    the player), DISPLAY (default :77), WINEDEBUG (default -all) and WINEDLLOVERRIDES (default
    winedbg.exe=d: a crashing program exits at once instead of hanging in Wine's debugger) unless
    already set."""
    player = oracle_player() if player is None else player
    env = dict(os.environ)
    env.setdefault("WINEPREFIX", str(player.parent / "prefix"))
    env.setdefault("DISPLAY", ":77")
    env.setdefault("WINEDEBUG", "-all")
    env.setdefault("WINEDLLOVERRIDES", "winedbg.exe=d")
    return env


def wine_command() -> str:
    """The ``wine`` executable; OracleError if it is not on PATH."""
    wine = shutil.which("wine")
    if wine is None:
        raise OracleError("wine is not on PATH: the oracle needs the shared oracle's setup.sh")
    return wine


def wine_path(path: str | os.PathLike[str]) -> str:
    """A Unix path as Wine's Z: drive (the Unix root) sees it: ``/tmp/a.ppm`` -> ``Z:\\tmp\\a.ppm``."""
    posix = PurePosixPath(os.path.abspath(os.fspath(path)))
    return "Z:" + str(posix).replace("/", "\\")


def read_ppm(path: str | os.PathLike[str]) -> np.ndarray:
    """A binary (P6, maxval 255) PPM as (H, W, 3) uint8; comments in the header are allowed."""
    data = Path(path).read_bytes()
    fields: list[bytes] = []
    pos = 0
    while len(fields) < 4:  # P6, width, height, maxval
        while data[pos : pos + 1].isspace():
            pos += 1
        if data[pos : pos + 1] == b"#":
            pos = data.index(b"\n", pos) + 1
            continue
        end = pos
        while end < len(data) and not data[end : end + 1].isspace():
            end += 1
        if end == pos:
            raise ValueError(f"{path}: the PPM header ends early")
        fields.append(data[pos:end])
        pos = end
    if fields[0] != b"P6" or fields[3] != b"255":
        raise ValueError(f"{path}: not an 8-bit binary (P6) PPM")
    width, height = int(fields[1]), int(fields[2])
    pixels = data[pos + 1 : pos + 1 + width * height * 3]  # one whitespace byte ends the header
    if len(pixels) != width * height * 3:
        raise ValueError(
            f"{path}: {len(pixels)} bytes of pixels, {width}x{height} needs {3 * width * height}"
        )
    return np.frombuffer(pixels, dtype=np.uint8).reshape(height, width, 3).copy()


@dataclass
class OracleResult:
    """What the player did with a script: one ``(op, HRESULT)`` per command it ran, the dumped
    images (H, W, 3) by dump name, its output and its exit status."""

    calls: list[tuple[str, int]]
    images: dict[str, np.ndarray]
    stdout: str
    stderr: str = ""
    returncode: int = 0

    @property
    def failed(self) -> list[tuple[str, int]]:
        """The commands that returned a failure HRESULT."""
        return [(op, hr) for op, hr in self.calls if FAILED(hr)]


def _redirect_dumps(text: str, folder: Path) -> tuple[str, dict[str, Path]]:
    """The script with every ``dump PATH`` writing to folder/NAME.ppm instead, and those files by name."""
    lines: list[str] = []
    files: dict[str, Path] = {}
    sources: dict[str, str] = {}
    for line in text.splitlines():
        tokens = line.split()
        if "dump" in tokens[1:]:
            raise ValueError(f"a dump must be a line of its own (as SceneScript writes it): {line[:80]!r}")
        if tokens[:1] == ["dump"]:
            if len(tokens) != 2:
                raise ValueError(f"a dump takes one path: {line!r}")
            name = dump_name(tokens[1])
            if sources.setdefault(name, tokens[1]) != tokens[1]:
                raise ValueError(f"two dump paths give the image name {name!r}: {sources[name]}, {tokens[1]}")
            files[name] = folder / f"{name}.ppm"
            line = f"dump {wine_path(files[name])}"
        lines.append(line)
    return "\n".join(lines) + "\n", files


def run_oracle(
    text: str, timeout: float = 120, check: bool = True, folder: str | os.PathLike[str] | None = None
) -> OracleResult:
    """Plays a scene script on the real D3D9 (the oracle's player under Wine).

    The script must have one command a line, as SceneScript writes it. The dumps go to a temporary
    folder whatever their paths say (``SceneScript.dump``'s ``Z:\\tmp\\d3d9emu-scenes\\NAME.ppm`` or
    any other) and come back as ``images[NAME]``. With ``check`` (the default) an OracleError is
    raised unless the player ran every command and exited with 0; without it a crash (how wined3d
    answers some calls Windows rejects) comes back as a nonzero ``returncode`` with the calls and
    images made before it. A run past ``timeout`` seconds raises OracleError either way. The player runs
    in ``folder`` (default: the current directory): relative ``texfile`` paths are read from there.
    """
    player = oracle_player()
    wine = wine_command()
    if not player.is_file():
        raise OracleError(
            f"no oracle player at {player}: set {ORACLE_PLAYER_VAR} or run the oracle's setup.sh"
        )
    commands = sum(1 for line in text.splitlines() if line.strip())
    with tempfile.TemporaryDirectory(prefix="d3d9emu-oracle-") as tmp:
        script, files = _redirect_dumps(text, Path(tmp))
        try:
            proc = subprocess.run(
                [wine, str(player)],
                input=script,
                capture_output=True,
                text=True,
                env=oracle_env(player),
                timeout=timeout,
                cwd=folder,
            )
        except subprocess.TimeoutExpired as exc:
            out = exc.stdout.decode(errors="replace") if isinstance(exc.stdout, bytes) else exc.stdout or ""
            raise OracleError(
                f"the player ran past {timeout} s after {len(parse_calls(out))} of {commands} commands"
            ) from exc
        calls = parse_calls(proc.stdout)
        if check and (proc.returncode != 0 or len(calls) != commands):
            raise OracleError(
                f"the player exited with {proc.returncode} after {len(calls)} of {commands} commands\n"
                f"{proc.stderr[-2000:]}"
            )
        images: dict[str, np.ndarray] = {}
        for name, path in files.items():
            if path.exists():
                images[name] = read_ppm(path)
            elif check:
                raise OracleError(f"the player wrote no image for dump {name!r}")
    return OracleResult(calls, images, proc.stdout, proc.stderr, proc.returncode)
