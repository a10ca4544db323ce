"""The GL vertex stage of a draw run alone, with transform feedback: its float outputs.

For the tools that check what the vertex stage computes (the stability catalogue, the property tests):
the clip position, the two colours and the fog factor of every vertex, as float32 GL computed them,
before the rasteriser interpolates and rounds them to 8 bits.
"""

from __future__ import annotations

from typing import Any

import moderngl
import numpy as np

from ...ffp.drawcall import DrawCall
from ...ffp.glsl import vertex_stage
from ...ffp.key import FogSource, ShaderKey
from .backend import GLBackend, bind_vertex_attributes

VERTEX_INPUTS = ("in_position", "in_normal", "in_diffuse", "in_specular")
# the captured outputs, their floats per vertex, and the names the results take
OUTPUT_WIDTHS = {"gl_Position": 4, "color0": 4, "color1": 4, "fog_factor": 1}
RESULT_NAMES = {"gl_Position": "clip", "fog_factor": "fog"}
VERTEX_FOG = (FogSource.SPECULAR_ALPHA, FogSource.VERTEX_DEPTH, FogSource.VERTEX_RANGE)


class CaptureProgram:
    """A vertex stage linked for transform feedback of its outputs."""

    def __init__(self, ctx: moderngl.Context, key: ShaderKey, saturated: bool) -> None:
        self.varyings = ["gl_Position", "color0", "color1"]
        if key.fog_source in VERTEX_FOG:
            self.varyings.append("fog_factor")
        # unsaturated: the lit colours as summed, before saturate() would turn a NaN into 0
        self.stage = vertex_stage(key, saturate_colors=saturated)
        self.program = ctx.program(vertex_shader=self.stage.text, varyings=self.varyings)
        self.attributes = {
            name: self.program[name].location  # type: ignore[union-attr]
            for name in VERTEX_INPUTS
            if name in self.program
        }
        self.floats = sum(OUTPUT_WIDTHS[v] for v in self.varyings)

    def upload(self, call: DrawCall) -> None:
        for uniform in self.stage.uniforms:
            if uniform.name in self.program:  # optimised away by the GLSL compiler otherwise
                self.program[uniform.name].write(uniform.data(call.constants))  # type: ignore[union-attr]

    def results(self, values: np.ndarray) -> dict[str, np.ndarray]:
        """The (N, floats) captured values by output: clip, color0, color1 and fog (float64)."""
        result, column = {}, 0
        for name in self.varyings:
            width = OUTPUT_WIDTHS[name]
            result[RESULT_NAMES.get(name, name)] = values[:, column : column + width].astype(np.float64)
            column += width
        return result


class GLVertexProbe:
    """Runs the GL vertex stage of recorded draws with transform feedback and returns its float outputs."""

    def __init__(self, backend: GLBackend) -> None:
        self.backend = backend
        self.ctx = backend.ctx
        self.programs: dict[tuple[ShaderKey, bool], CaptureProgram] = {}

    def program(self, key: ShaderKey, saturated: bool) -> CaptureProgram:
        cached = self.programs.get((key, saturated))
        if cached is None:
            with self.backend.gl:
                cached = self.programs[(key, saturated)] = CaptureProgram(self.ctx, key, saturated)
        return cached

    def outputs(self, call: DrawCall, saturated: bool = True) -> dict[str, np.ndarray]:
        """clip (N, 4), color0 and color1 (N, 4) and, with vertex fog, fog (N, 1) of the draw's vertices.

        ``saturated=False``: the colours before the vertex stage's final clamp.
        """
        with self.backend.gl:  # the backend's context, current on this thread, its lock held
            capture = self.program(call.key, saturated)
            capture.upload(call)
            count = call.vertex_count
            vertices = self.ctx.buffer(_vertex_bytes(call))
            out = self.ctx.buffer(reserve=max(count, 1) * capture.floats * 4)
            vao = self.ctx.vertex_array(capture.program, [])
            try:
                bind_vertex_attributes(vao, capture.attributes, call.layout, vertices, 0, call.stride)
                self._transform(vao, out, count)
                values = np.frombuffer(out.read(), dtype=np.float32).reshape(max(count, 1), capture.floats)
            finally:
                vao.release()
                vertices.release()
                out.release()
        return capture.results(values[:count])

    def _transform(self, vao: moderngl.VertexArray, out: moderngl.Buffer, count: int) -> None:
        # transform feedback draws no pixels, but a framebuffer must be bound: the backend's scratch one
        previous: Any = self.ctx.fbo
        self.backend.scratch_framebuffer().use()
        try:
            vao.transform(out, mode=moderngl.POINTS, vertices=count)
        finally:
            if previous is not None:
                previous.use()

def _vertex_bytes(call: DrawCall) -> bytes:
    """The draw's vertex data, zero-padded to whole vertices (never an empty buffer)."""
    size = call.vertex_count * call.stride
    data = np.zeros(max(size, 4), dtype=np.uint8)
    raw = np.asarray(call.vertices, dtype=np.uint8).reshape(-1)[:size]
    data[: raw.size] = raw
    return data.tobytes()
