"""Scene scripts: the token language of the oracle's player, written and played on d3d9emu.

The same script runs on real D3D9 (the oracle's player.exe, ``run_oracle``) and here (``play``),
which is how the golden images under tests/golden/ were captured and are checked. See
``SceneScript`` for writing one.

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
import struct
import subprocess
import tempfile
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field
from pathlib import Path, PurePosixPath
from typing import Any

import numpy as np

from ..errors import D3DError
from ..headless import headless_device


def float_bits(x: float) -> str:
    """A float as the hex DWORD of its float32 bits, the script's notation for vertex data."""
    return f"0x{struct.unpack('<I', struct.pack('<f', float(x)))[0]:x}"


def _num(x: float) -> str:
    return repr(float(np.float32(x)))


@dataclass
class SceneScript:
    """Builds a script command by command; ``text()`` gives the script."""

    width: int
    height: int
    lines: list[str] = field(default_factory=list)

    def __post_init__(self) -> None:
        self.lines.append(f"size {self.width} {self.height}")

    def rs(self, state: int, value: int) -> SceneScript:
        self.lines.append(f"rs {int(state)} 0x{int(value) & 0xFFFFFFFF:x}")
        return self

    def rs_float(self, state: int, value: float) -> SceneScript:
        self.lines.append(f"rs {int(state)} {float_bits(value)}")
        return self

    def mat(
        self,
        diffuse: Sequence[float] = (0, 0, 0, 0),
        ambient: Sequence[float] = (0, 0, 0, 0),
        specular: Sequence[float] = (0, 0, 0, 0),
        emissive: Sequence[float] = (0, 0, 0, 0),
        power: float = 0.0,
    ) -> SceneScript:
        values = [*diffuse, *ambient, *specular, *emissive, power]
        self.lines.append("mat " + " ".join(_num(v) for v in values))
        return self

    def light(
        self,
        index: int,
        light_type: int,
        diffuse: Sequence[float] = (0, 0, 0, 0),
        specular: Sequence[float] = (0, 0, 0, 0),
        ambient: Sequence[float] = (0, 0, 0, 0),
        position: Sequence[float] = (0, 0, 0),
        direction: Sequence[float] = (0, 0, 0),
        range_: float = 0.0,
        falloff: float = 0.0,
        attenuation: Sequence[float] = (0, 0, 0),
        theta: float = 0.0,
        phi: float = 0.0,
    ) -> SceneScript:
        values = [
            *diffuse,
            *specular,
            *ambient,
            *position,
            *direction,
            range_,
            falloff,
            *attenuation,
            theta,
            phi,
        ]
        self.lines.append(f"light {int(index)} {int(light_type)} " + " ".join(_num(v) for v in values))
        return self

    def enable(self, index: int, on: bool = True) -> SceneScript:
        self.lines.append(f"enable {int(index)} {1 if on else 0}")
        return self

    def xform(self, state: int, matrix: Any) -> SceneScript:
        from ..structs import to_matrix_array

        m = to_matrix_array(matrix).reshape(16)
        self.lines.append(f"xform {int(state)} " + " ".join(_num(v) for v in m))
        return self

    def clear(self, color: int, z: float = 1.0) -> SceneScript:
        self.lines.append(f"clear 0x{color & 0xFFFFFFFF:08x} {_num(z)}")
        return self

    def fvf(self, fvf: int) -> SceneScript:
        self.lines.append(f"fvf 0x{int(fvf):x}")
        return self

    @staticmethod
    def _dwords(vertices: np.ndarray, stride_bytes: int) -> tuple[list[str], int]:
        raw = np.ascontiguousarray(vertices).reshape(-1).view(np.uint8)
        if stride_bytes % 4 or raw.nbytes % stride_bytes:
            raise ValueError("vertex data must be whole vertices of a stride that is a multiple of 4 bytes")
        return [f"0x{d:x}" for d in raw.view("<u4")], raw.nbytes // stride_bytes

    def up(self, primitive_type: int, count: int, vertices: np.ndarray, stride_bytes: int) -> SceneScript:
        words, nv = self._dwords(vertices, stride_bytes)
        self.lines.append(f"up {primitive_type} {count} {stride_bytes // 4} {nv} " + " ".join(words))
        return self

    def upi(
        self, primitive_type: int, count: int, indices: Sequence[int], vertices: np.ndarray, stride_bytes: int
    ) -> SceneScript:
        words, nv = self._dwords(vertices, stride_bytes)
        index_text = " ".join(str(int(i)) for i in np.asarray(indices).reshape(-1))
        self.lines.append(
            f"upi {primitive_type} {nv} {count} {len(np.asarray(indices).reshape(-1))} "
            f"{stride_bytes // 4} {index_text} " + " ".join(words)
        )
        return self

    def shape(self, kind: str, *args: float) -> SceneScript:
        self.lines.append(f"shape {kind} " + " ".join(str(a) for a in args))
        return self

    def drawsubset(self, subset: int = 0) -> SceneScript:
        self.lines.append(f"drawsubset {subset}")
        return self

    def dump(self, name: str) -> SceneScript:
        self.lines.append(f"dump Z:\\tmp\\d3d9emu-scenes\\{name}.ppm")
        return self

    def text(self) -> str:
        return "\n".join(self.lines) + "\n"


def dump_name(path: str) -> str:
    """The image name of a dump path (``Z:\\tmp\\x\\tri.ppm`` -> ``tri``)."""
    base = path.replace("\\", "/").rsplit("/", 1)[-1]
    return base[:-4] if base.lower().endswith(".ppm") else base


@dataclass
class PlayResult:
    """What a script produced: one ``(op, HRESULT)`` per command and the dumped images (H, W, 3)."""

    calls: list[tuple[str, int]]
    images: dict[str, np.ndarray]
    device: Any


class _Tokens:
    def __init__(self, text: str) -> None:
        self._it: Iterator[str] = iter(text.split())

    def next(self) -> str:
        return next(self._it)

    def f(self) -> float:
        return float(self.next())

    def d(self) -> int:
        return int(self.next(), 0)

    def x(self) -> int:
        token = self.next()
        return int(token, 16)

    def color(self) -> Any:
        from ..structs import D3DCOLORVALUE

        return D3DCOLORVALUE(self.f(), self.f(), self.f(), self.f())

    def vector(self) -> Any:
        from ..structs import D3DVECTOR

        return D3DVECTOR(self.f(), self.f(), self.f())

    def __iter__(self) -> Iterator[str]:
        return self._it


def play(text: str, backend: str | None = None) -> PlayResult:
    """Plays a scene script on d3d9emu exactly as the oracle's player does on real D3D9."""
    from .. import d3dx
    from ..structs import D3DLIGHT9, D3DMATERIAL9

    tokens = _Tokens(text)
    if tokens.next() != "size":
        raise ValueError("a scene script starts with: size W H")
    width, height = tokens.d(), tokens.d()
    device = headless_device(width, height, backend, errors="return")
    calls: list[tuple[str, int]] = [("size", 0)]
    images: dict[str, np.ndarray] = {}
    mesh: Any = None
    device.BeginScene()
    for op in tokens:
        hr: Any
        if op == "rs":
            state, value = tokens.d(), tokens.x()
            hr = device.SetRenderState(state, value)
        elif op == "mat":
            material = D3DMATERIAL9(
                Diffuse=tokens.color(),
                Ambient=tokens.color(),
                Specular=tokens.color(),
                Emissive=tokens.color(),
                Power=tokens.f(),
            )
            hr = device.SetMaterial(material)
        elif op == "light":
            index, light = tokens.d(), D3DLIGHT9()
            light.Type = tokens.d()
            light.Diffuse, light.Specular, light.Ambient = tokens.color(), tokens.color(), tokens.color()
            light.Position, light.Direction = tokens.vector(), tokens.vector()
            light.Range, light.Falloff = tokens.f(), tokens.f()
            light.Attenuation0, light.Attenuation1, light.Attenuation2 = tokens.f(), tokens.f(), tokens.f()
            light.Theta, light.Phi = tokens.f(), tokens.f()
            hr = device.SetLight(index, light)
        elif op == "enable":
            index, on = tokens.d(), tokens.d()
            hr = device.LightEnable(index, on)
        elif op == "xform":
            state = tokens.d()
            values = [tokens.f() for _ in range(16)]
            hr = device.SetTransform(state, values)
        elif op == "clear":
            color, z = tokens.x(), tokens.f()
            hr = device.Clear(0, None, 3, color, z, 0)
        elif op == "fvf":
            hr = device.SetFVF(tokens.x())
        elif op == "up":
            pt, count, stride, nv = tokens.d(), tokens.d(), tokens.d(), tokens.d()
            data = np.array([tokens.x() for _ in range(stride * nv)], dtype="<u4")
            hr = device.DrawPrimitiveUP(pt, count, data, 4 * stride)
        elif op == "upi":
            pt, nv, count, ni, stride = tokens.d(), tokens.d(), tokens.d(), tokens.d(), tokens.d()
            indices = np.array([tokens.d() for _ in range(ni)], dtype="<u2")
            data = np.array([tokens.x() for _ in range(stride * nv)], dtype="<u4")
            hr = device.DrawIndexedPrimitiveUP(pt, 0, nv, count, indices, 101, data, 4 * stride)
        elif op == "shape":
            kind = tokens.next()
            if mesh is not None:
                mesh.Release()
                mesh = None
            try:
                if kind == "box":
                    mesh = d3dx.D3DXCreateBox(device, tokens.f(), tokens.f(), tokens.f())
                elif kind == "sphere":
                    mesh = d3dx.D3DXCreateSphere(device, tokens.f(), tokens.d(), tokens.d())
                elif kind == "cylinder":
                    mesh = d3dx.D3DXCreateCylinder(
                        device, tokens.f(), tokens.f(), tokens.f(), tokens.d(), tokens.d()
                    )
                elif kind == "torus":
                    mesh = d3dx.D3DXCreateTorus(device, tokens.f(), tokens.f(), tokens.d(), tokens.d())
                elif kind == "teapot":
                    mesh = d3dx.D3DXCreateTeapot(device)
                else:
                    raise ValueError(f"unknown shape {kind}")
                hr = 0
            except D3DError as error:
                hr = error.hr
        elif op == "drawsubset":
            subset = tokens.d()
            hr = mesh.DrawSubset(subset) if mesh is not None else 0x80004005
        elif op == "dump":
            path = tokens.next()
            device.EndScene()
            rgba = device.GetRenderTarget(0).to_array()
            images[dump_name(path)] = rgba[:, :, :3].copy()
            device.BeginScene()
            hr = 0
        else:
            raise ValueError(f"unknown scene op {op!r}")
        calls.append((op, int(hr) & 0xFFFFFFFF))
    device.EndScene()
    return PlayResult(calls, images, device)


def parse_calls(text: str) -> list[tuple[str, int]]:
    """The oracle player's output lines ``op hhhhhhhh`` as (op, HRESULT) pairs."""
    calls = []
    for line in text.splitlines():
        parts = line.split()
        if len(parts) == 2:
            calls.append((parts[0], int(parts[1], 16)))
    return calls


# --- the oracle: the same script on a real D3D9 (Wine's d3d9) ------------------------------------------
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
        return [(op, hr) for op, hr in self.calls if hr & 0x80000000]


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


def run_oracle(text: str, timeout: float = 120, check: bool = True) -> OracleResult:
    """Plays a scene script on the real D3D9 (the oracle's player under Wine).

    The script must have one command a line, as SceneScript writes it. The dumps go to a temporary
    folder whatever their paths say (``SceneScript.dump``'s ``Z:\\tmp\\d3d9emu-scenes\\NAME.ppm`` or
    any other) and come back as ``images[NAME]``. With ``check`` (the default) an OracleError is
    raised unless the player ran every command and exited with 0; without it a crash (how wined3d
    answers some calls Windows rejects) comes back as a nonzero ``returncode`` with the calls and
    images made before it. A run past ``timeout`` seconds raises OracleError either way.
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
