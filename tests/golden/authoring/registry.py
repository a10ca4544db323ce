"""The golden scenes by name: each a size and a function that makes its D3D9 calls on a recording device."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from d3d9emu.scene import SceneScript, ScriptDevice

Author = Callable[[ScriptDevice], None]


@dataclass(frozen=True)
class Scene:
    """A golden scene: ``author(device)`` makes its calls on a ScriptDevice of ``width`` x ``height``."""

    name: str
    width: int
    height: int
    author: Author

    @property
    def summary(self) -> str:
        return (self.author.__doc__ or "").strip().splitlines()[0]

    def script(self) -> SceneScript:
        """The scene script its calls make."""
        script = SceneScript(self.width, self.height)
        self.author(script.device)
        return script


SCENES: dict[str, Scene] = {}


def scene(width: int, height: int) -> Callable[[Author], Author]:
    """Registers a scene function under its name, drawn on a ``width`` x ``height`` device."""

    def register(author: Author) -> Author:
        SCENES[author.__name__] = Scene(author.__name__, width, height, author)
        return author

    return register
