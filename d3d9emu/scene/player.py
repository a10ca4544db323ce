"""Playing a scene script on d3d9emu, command by command, as the oracle's player does on real D3D9."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from .. import d3dx
from ..constants import D3D_OK, E_FAIL
from ..errors import D3DError
from ..headless import headless_device
from .ops import (
    TEXELS_FORMAT,
    TEXELS_POOL,
    TEXELS_USAGE,
    FileTexture,
    Op,
    Target,
    TexelTexture,
    Tokens,
    integer,
    local_path,
    next_op,
)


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
    folder: Path = Path(".")  # where relative texture file paths are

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
        method = getattr(self.device, op.method, None)
        if method is None:
            raise NotImplementedError(f"scene op {op.token!r}: d3d9emu's device has no {op.method} yet")
        made: list[Any] = []
        try:
            for i, value in enumerate(args):
                if isinstance(value, TexelTexture):
                    args[i] = self.create_texture(value)
                    made.append(args[i])
                elif isinstance(value, FileTexture):
                    path = local_path(value.path, self.folder)
                    try:
                        loaded = d3dx.D3DXCreateTextureFromFile(self.device, path)
                    except D3DError as error:
                        return error.hr
                    if isinstance(loaded, int):  # the HRESULT of an errors="return" device
                        return loaded
                    args[i] = loaded
                    made.append(loaded)
            return method(*args)
        finally:
            # as the oracle's player does: the device holds the texture SetTexture was given
            for texture in made:
                texture.Release()

    def create_texture(self, texels: TexelTexture) -> Any:
        """CreateTexture of the texels' size and levels (A8R8G8B8, MANAGED), each level filled by LockRect."""
        texture = self.device.CreateTexture(
            texels.width, texels.height, len(texels.levels), TEXELS_USAGE, TEXELS_FORMAT, TEXELS_POOL, None
        )
        if isinstance(texture, int):
            # the oracle's player stops there too (exit status 9)
            raise RuntimeError(f"tex: CreateTexture failed with {texture & 0xFFFFFFFF:08x}")
        for index, level in enumerate(texels.levels):
            locked = texture.LockRect(index, None, 0)
            rows = np.asarray(locked.pBits).reshape(level.shape[0], -1)
            rows[:, : 4 * level.shape[1]] = level.astype("<u4").view(np.uint8).reshape(level.shape[0], -1)
            texture.UnlockRect(index)
        return texture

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


def play(text: str, backend: str | None = None, folder: str | Path = ".") -> PlayResult:
    """Plays a scene script on d3d9emu exactly as the oracle's player does on real D3D9.

    ``texfile`` paths: ``Z:\\...`` is Wine's drive of the Unix root, a relative path is under ``folder``
    (the oracle's player reads it relative to its current directory). A command whose device method
    d3d9emu lacks raises NotImplementedError naming it.
    """
    tokens = Tokens(text)
    width, height = read_size(tokens)
    player = Player(headless_device(width, height, backend, errors="return"), folder=Path(folder))
    calls: list[tuple[str, int]] = [("size", D3D_OK)]
    player.device.BeginScene()
    while (op := next_op(tokens)) is not None:
        calls.append((op.command, player.run(op, op.read(tokens))))
    player.device.EndScene()
    return PlayResult(calls, player.images, player.device)
