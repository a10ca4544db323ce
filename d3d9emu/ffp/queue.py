"""The command queue between a device and its backend.

A device's draws and clears are recorded here and run, in the order they were made, when something
needs their result: a *flush point*. A backend receives a whole flush at once (``execute``), so it can
make its context current once and share work between consecutive draws; what it draws is what the same
calls made one by one draw.

The flush points, each counted in ``CommandQueue.flushes``:

- ``FlushPoint.BACKEND``: any backend call but a draw or a clear: reading or writing pixels
  (GetRenderTargetData, LockRect of a render target, ColorFill, StretchRect, Present, GetFrontBufferData),
  counting samples (occlusion queries), creating, binding or releasing what a queued command may use;
- ``FlushPoint.PRESENT``: Present (the frame is submitted, as D3D9 submits its command buffer);
- ``FlushPoint.LOCK``: a Lock, LockRect or LockBox, before the CPU may write memory a queued draw reads;
- ``FlushPoint.TOOL``: a tool asks for the backend or its render target (``device.emu``), or ``emu.flush()``;
- ``FlushPoint.FULL``: the queue holds ``MAX_QUEUED`` commands;
- ``FlushPoint.IMMEDIATE``: after each command while ``deferred`` is False (a backend that does not set
  ``defers_commands``, the reference backend, runs each command at its call).

What a backend can tell at the call (``admit``: a context this process may not use) is raised there; an
error it raises while running a flush (a shader that fails to compile) is raised at the call that
flushed, and the queue is empty afterwards.
"""

from __future__ import annotations

import enum
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from .constants import PendingConstants, complete_pending
from .drawcall import Backend, DrawCall

MAX_QUEUED = 4096
"""Commands recorded before the queue runs them anyway (the memory of vertex copies stays bounded)."""


class FlushPoint(enum.Enum):
    """Why a flush ran (the module's docstring says when each one does)."""

    BACKEND = "backend"
    PRESENT = "present"
    LOCK = "lock"
    TOOL = "tool"
    FULL = "full"
    IMMEDIATE = "immediate"


@dataclass(frozen=True)
class ClearCommand:
    """A Clear as ``Backend.clear`` takes it."""

    rects: list[tuple[int, int, int, int]]
    color: int | None
    z: float | None
    stencil: int | None
    srgb: bool


Command = tuple[Any, DrawCall | ClearCommand]
"""(the backend's render target, what to do there)."""


def execute_in_order(backend: Backend, commands: list[Command]) -> None:
    """Runs ``commands`` one by one through ``backend.draw`` and ``backend.clear``."""
    for target, command in commands:
        if isinstance(command, DrawCall):
            backend.draw(target, command)
        else:
            backend.clear(target, command.rects, command.color, command.z, command.stencil, command.srgb)


class CommandQueue:
    """One device's recorded commands, and the backend they run on."""

    def __init__(self, backend: Backend) -> None:
        self.backend = backend
        self.commands: list[Command] = []
        self.deferred = bool(getattr(backend, "defers_commands", False))
        self.flushes: Counter[FlushPoint] = Counter()
        self.flushed_commands = 0
        # a tool's replacement of each draw as it is run (the benchmark's one-shader-for-everything study)
        self.rewrite: Callable[[DrawCall], DrawCall] | None = None
        execute = getattr(backend, "execute", None)
        self._execute: Callable[[list[Command]], None] = (
            execute if execute is not None else lambda commands: execute_in_order(backend, commands)
        )

    def draw(self, target: Any, call: DrawCall) -> None:
        self._record((target, call))

    def clear(self, target: Any, command: ClearCommand) -> None:
        self._record((target, command))

    def _record(self, command: Command) -> None:
        commands = self.commands
        commands.append(command)
        if not self.deferred:
            self.flush(FlushPoint.IMMEDIATE)
        elif len(commands) >= MAX_QUEUED:
            self.flush(FlushPoint.FULL)

    def flush(self, point: FlushPoint) -> None:
        """Runs every recorded command, in order (nothing when none is recorded)."""
        if not self.commands:
            return
        commands, self.commands = self.commands, []
        self.flushes[point] += 1
        self.flushed_commands += len(commands)
        complete_constants(commands)
        rewrite = self.rewrite
        if rewrite is not None:
            commands = [(target, rewrite(c) if isinstance(c, DrawCall) else c) for target, c in commands]
        self._execute(commands)


def complete_constants(commands: list[Command]) -> None:
    """Computes the constants of the draws recorded with PendingConstants, all in one batch."""
    waiting = [
        command
        for _, command in commands
        if isinstance(command, DrawCall) and isinstance(command.constants, PendingConstants)
    ]
    if waiting:
        completed = complete_pending([call.constants for call in waiting])  # type: ignore[misc]
        for call, constants in zip(waiting, completed, strict=True):
            call.constants = constants


class QueuedBackend:
    """The backend as a device sees it: draws and clears go into the queue; any other call runs the
    queue first (``FlushPoint.BACKEND``), then the backend's method."""

    def __init__(self, backend: Backend) -> None:
        self.queue = CommandQueue(backend)
        self.inner = backend
        self.description = backend.description
        # what the backend checks at the call of a command it will run later (optional)
        self._admit: Callable[[], None] = getattr(backend, "admit", lambda: None)

    def draw(self, target: Any, call: DrawCall) -> None:
        self._admit()
        self.queue.draw(target, call)

    def clear(
        self,
        target: Any,
        rects: list[tuple[int, int, int, int]],
        color: int | None,
        z: float | None,
        stencil: int | None = None,
        srgb: bool = False,
    ) -> None:
        self._admit()
        self.queue.clear(target, ClearCommand(rects, color, z, stencil, srgb))

    def __getattr__(self, name: str) -> Any:
        found = getattr(self.inner, name)  # AttributeError for a hook this backend lacks
        if not callable(found):
            return found
        queue = self.queue

        def flushed_first(*args: Any, **kwargs: Any) -> Any:
            queue.flush(FlushPoint.BACKEND)
            return found(*args, **kwargs)

        return flushed_first
