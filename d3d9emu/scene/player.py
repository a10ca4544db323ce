"""Playing a scene script on d3d9emu, command by command, as the oracle's player does on real D3D9."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .. import d3dx
from ..constants import D3D_OK, E_FAIL
from ..errors import D3DError
from ..headless import headless_device
from .ops import Op, Target, Tokens, integer, next_op


@dataclass
class PlayResult:
    """What a script produced: one ``(op, HRESULT)`` per command and the dumped images (H, W, 3)."""

    calls: list[tuple[str, int]]
    images: dict[str, np.ndarray]
    device: Any


@dataclass
class Player:
    """Runs commands on a device: device methods, D3DX shapes and their DrawSubset, dumps."""

    device: Any
    mesh: Any = None
    images: dict[str, np.ndarray] = field(default_factory=dict)

    def run(self, op: Op, args: list[Any]) -> int:
        """The command's HRESULT."""
        handlers = {
            Target.DEVICE: self.call_device,
            Target.D3DX: self.create_mesh,
            Target.MESH: self.call_mesh,
            Target.PLAYER: self.call_player,
        }
        return int(handlers[op.target](op, args)) & 0xFFFFFFFF

    def call_device(self, op: Op, args: list[Any]) -> Any:
        return getattr(self.device, op.method)(*args)

    def create_mesh(self, op: Op, args: list[Any]) -> int:
        if self.mesh is not None:
            self.mesh.Release()
            self.mesh = None
        try:
            self.mesh = getattr(d3dx, op.method)(self.device, *args)
        except D3DError as error:
            return error.hr
        return D3D_OK

    def call_mesh(self, op: Op, args: list[Any]) -> Any:
        return E_FAIL if self.mesh is None else getattr(self.mesh, op.method)(*args)

    def call_player(self, op: Op, args: list[Any]) -> int:
        if op.method != "dump":
            raise ValueError(f"the player has no command {op.method}")
        return self.dump(*args)

    def dump(self, name: str) -> int:
        """Keeps the render target's image as ``images[name]``, between scenes as the player does."""
        self.device.EndScene()
        self.images[name] = self.device.GetRenderTarget(0).to_array()[:, :, :3].copy()
        self.device.BeginScene()
        return D3D_OK


def read_size(tokens: Tokens) -> tuple[int, int]:
    if tokens.next() != "size":
        raise ValueError("a scene script starts with: size W H")
    return integer(tokens.next()), integer(tokens.next())


def play(text: str, backend: str | None = None) -> PlayResult:
    """Plays a scene script on d3d9emu exactly as the oracle's player does on real D3D9."""
    tokens = Tokens(text)
    width, height = read_size(tokens)
    player = Player(headless_device(width, height, backend, errors="return"))
    calls: list[tuple[str, int]] = [("size", D3D_OK)]
    player.device.BeginScene()
    while (op := next_op(tokens)) is not None:
        calls.append((op.command, player.run(op, op.read(tokens))))
    player.device.EndScene()
    return PlayResult(calls, player.images, player.device)
