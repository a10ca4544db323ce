"""``device.emu``: the emulator's own extras beyond D3D9, and the one door through which tools see a device.

Users set the teaching views here (lighting terms, per-pixel lighting, pixel explanations). The lab
tools (report, stability, bench, explain) and the tests reach a device's prepared state, its draw
calls and its renderer only through these hooks, never through the device's private attributes.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Iterable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Protocol

import numpy as np

from .ffp.constants import FFConstants, PendingConstants
from .ffp.drawcall import Backend, DrawCall, RasterState, SamplerState, TextureSource
from .ffp.glsl import fragment_shader, vertex_shader
from .ffp.key import ALL_TERMS, LightingTerm, ShaderKey, lighting_terms, term_names
from .ffp.queue import FlushPoint, QueuedBackend
from .state import DeviceState
from .structs import D3DLIGHT9

if TYPE_CHECKING:
    from .lab.explain import Explainer, PixelExplanation, StageExplanation

Rect = tuple[int, int, int, int]


class DeviceObserver(Protocol):
    """Told of every draw that reaches the backend and of every clear, after the backend ran it."""

    def on_draw(self, call: DrawCall) -> None: ...

    def on_clear(self, rects: list[Rect], color: int | None, z: float | None) -> None: ...


@dataclass(frozen=True)
class Prepared:
    """What a draw with the current state would hand the backend, but the vertices."""

    key: ShaderKey
    constants: FFConstants | PendingConstants  # PendingConstants only in the device's own deferred draws
    raster: RasterState
    textures: tuple[TextureSource | None, ...] = ()  # per key stage (DrawCall.textures)
    samplers: tuple[SamplerState | None, ...] = ()  # per key stage (DrawCall.samplers)


class DrawRecorder:
    """Keeps a copy of each draw call (the vertex bytes copied: a later Lock may overwrite them)."""

    def __init__(self) -> None:
        self.calls: list[DrawCall] = []

    def on_draw(self, call: DrawCall) -> None:
        self.calls.append(dataclasses.replace(call, vertices=np.array(call.vertices, copy=True)))

    def on_clear(self, rects: list[Rect], color: int | None, z: float | None) -> None:
        pass


class EmuExtras:
    """The emulator's own extras, beyond D3D9 (``device.emu``).

    Made by the device with the collaborators it exposes: its state (read only here), its backend and
    render target, and its own preparation of a draw.
    """

    def __init__(
        self,
        device: Any,
        state: DeviceState,
        backend: QueuedBackend,
        target: Any,
        has_depth_buffer: bool,
        prepare: Callable[[], Prepared],
        snapshot: Callable[[], tuple[Any, ...]],
    ) -> None:
        self._state, self._backend, self._target = state, backend, target
        self._prepare, self._snapshot = prepare, snapshot
        self.has_depth_buffer = has_depth_buffer
        self.terms: LightingTerm = ALL_TERMS
        self.per_pixel_lighting = False
        self.observers: list[DeviceObserver] = []
        self._explainer: Explainer | None = None
        self._device = device  # the IDirect3DDevice9: the explainer reads its back buffer

    # --- teaching views -------------------------------------------------------------------------
    @property
    def lighting_terms(self) -> set[str]:
        """The lighting terms rendered: any subset of {"ambient", "diffuse", "specular", "emissive"}.

        Setting an unknown name raises ValueError (a typo must not silently drop a term).
        """
        return term_names(self.terms)

    @lighting_terms.setter
    def lighting_terms(self, terms: LightingTerm | Iterable[str]) -> None:
        self.terms = lighting_terms(terms)

    @property
    def record_explanations(self) -> bool:
        """Whether draws and clears are recorded for ``explain_pixel`` (off by default; d3d9emu.lab.explain).

        Switching it on starts a fresh recording; switching it off keeps what was recorded.
        """
        return self._explainer is not None and self._explainer in self.observers

    @record_explanations.setter
    def record_explanations(self, on: bool) -> None:
        if on and not self.record_explanations:
            from .lab.explain import Explainer  # the lab is loaded only by those who ask for it

            self._explainer = Explainer(self._device)
            self.observers.append(self._explainer)
        elif not on and self._explainer in self.observers:
            self.observers.remove(self._explainer)  # type: ignore[arg-type]

    @property
    def explainer(self) -> Explainer | None:
        """The recorder of ``explain_pixel``, once recording was switched on."""
        return self._explainer

    def explain_pixel(self, x: int, y: int) -> PixelExplanation:
        """Why pixel (x, y) has its colour: the primitive last drawn there, its lighting per light, the
        interpolation, fog and the 8-bit colour read back (see d3d9emu.lab.explain)."""
        if self._explainer is None:
            raise ValueError("explain_pixel: nothing was recorded; set device.emu.record_explanations = True")
        return self._explainer.explain(x, y)

    def stage_outputs(self, x: int, y: int) -> tuple[StageExplanation, ...]:
        """The texture cascade at pixel (x, y), for the primitive last drawn there: per active stage its
        D3D9 stage number, colour and alpha ops, each argument with its modifiers and value, the texture
        coordinates, the texels read and the filtered sample, and the result written to CURRENT or TEMP
        (``explain_pixel(x, y).stages``; needs ``record_explanations``). Empty where no stage is active."""
        return self.explain_pixel(x, y).stages

    # --- what renders ---------------------------------------------------------------------------
    @property
    def backend(self) -> str:
        """What renders: e.g. "moderngl EGL: llvmpipe (LLVM 15.0.6, 256 bits)"."""
        return self._backend.description

    @property
    def renderer(self) -> Backend:
        """The backend object itself (GL or reference), for tools that drive it directly; the device's
        recorded draws have run."""
        self.flush()
        return self._backend.inner

    @property
    def render_target(self) -> Any:
        """The backend's render target of the back buffer (a GLTarget or a ReferenceTarget), with the
        device's recorded draws run."""
        self.flush()
        return self._target

    # --- the command queue (ffp/queue.py) -------------------------------------------------------
    def flush(self) -> None:
        """Runs the draws and clears the device has recorded and not yet run."""
        self._backend.queue.flush(FlushPoint.TOOL)

    @property
    def deferred(self) -> bool:
        """Whether draws and clears wait in the command queue until a flush point (True, the default);
        False runs each at its call."""
        return self._backend.queue.deferred

    @deferred.setter
    def deferred(self, on: bool) -> None:
        self.flush()
        self._backend.queue.deferred = bool(on)

    @property
    def draw_rewriter(self) -> Callable[[DrawCall], DrawCall] | None:
        """A function the command queue hands each draw to as it runs it, drawing what it returns (None:
        the draws as recorded); for studies that change what the backend is given, such as the
        benchmark's one shader for everything. Setting it runs the recorded draws first."""
        return self._backend.queue.rewrite

    @draw_rewriter.setter
    def draw_rewriter(self, rewrite: Callable[[DrawCall], DrawCall] | None) -> None:
        self.flush()
        self._backend.queue.rewrite = rewrite

    def queue_info(self) -> dict[str, int]:
        """The command queue: commands recorded now, commands run by flushes, and flushes per flush
        point (the FlushPoint values)."""
        queue = self._backend.queue
        info = {"queued": len(queue.commands), "flushed_commands": queue.flushed_commands}
        info.update({point.value: queue.flushes[point] for point in FlushPoint})
        return info

    def primitive_ids(self) -> np.ndarray:
        """(H, W) int64: the reference backend's id of the primitive that last wrote each pixel, -1 where
        a clear did. Only the reference backend keeps them."""
        self.flush()
        ids = getattr(self._target, "primitive", None)
        if ids is None:
            raise ValueError("primitive_ids: only a device on the reference backend keeps primitive ids")
        return np.array(ids)

    def cache_info(self) -> dict[str, int]:
        """Program cache statistics: programs, hits, misses (and compilations)."""
        return self._backend.cache_info()

    # --- prepared state and generated code ------------------------------------------------------
    def prepared(self) -> Prepared:
        """The key, float64 constants and raster state a draw with the current state and FVF would use."""
        return self._prepare()

    def current_key(self) -> ShaderKey:
        """The shader key a draw with the current FVF would use."""
        return self._prepare().key

    def shader_source(self, saturate_colors: bool = True) -> tuple[str, str]:
        """(vertex GLSL, fragment GLSL) for the current state and FVF.

        ``saturate_colors=False`` leaves the lit vertex colours unsaturated (as summed), for tools that
        look at NaN and overflow before D3D9's clamp.
        """
        key = self.current_key()
        return vertex_shader(key, saturate_colors=saturate_colors), fragment_shader(key)

    def snapshot(self) -> tuple[Any, ...]:
        """Everything a D3D9 call could change on the device (state, bindings, the scene flag), as a value
        that compares equal exactly when nothing changed (NaN fields included)."""
        return self._snapshot()

    def active_lights(self) -> list[tuple[int, D3DLIGHT9]]:
        """(index, light) of the lights that light a vertex now, in slot order (at most 8)."""
        return self._state.active_lights()

    # --- observing draws ------------------------------------------------------------------------
    @contextmanager
    def recorded_draws(self) -> Iterator[list[DrawCall]]:
        """``with device.emu.recorded_draws() as calls:`` collects a copy of every draw call made inside."""
        recorder = DrawRecorder()
        self.observers.append(recorder)
        try:
            yield recorder.calls
        finally:
            self.observers.remove(recorder)
