"""Explaining a pixel: which primitive last wrote it, and how the fixed-function equations gave its colour.

``device.emu.record_explanations = True`` makes the device hand every draw and clear to an
``Explainer`` as well as to its backend. The explainer keeps a copy of each draw and renders it again
with the reference backend into an owner target of the device's size; that target's per-pixel
primitive id, written after the depth test like the real render, names the draw and the primitive
that last wrote each pixel. ``device.emu.explain_pixel(x, y)`` then evaluates that primitive once
more at the pixel centre with the reference backend's own steps (``assemble``: the vertex stage and
primitive assembly; ``rasterise``: clipping, snapping, culling, the fill mode, coverage and
perspective-correct interpolation; ``shade``) and returns a ``PixelExplanation``.

Choices made here:

- A pixel that no recorded primitive covers (it shows a clear colour, or what was drawn before
  recording began) raises ValueError. So does a pixel outside the target.
- Draw sequence numbers count the draws that reached the backend since recording was switched on,
  from 0 (a draw of nothing, such as PrimitiveCount 0, is not counted).
- The barycentric weights are those of the primitive's own vertices (before clipping), in the
  order the rasteriser takes them: the first is the vertex flat shading takes.
- With alpha blending or a colour write mask the written pixel mixes the fragment with what lay
  beneath; ``computed`` is then the fragment's colour and a note says so.
- Recording switched on after drawing starts from a depth buffer of 1.0 (the device's own where the
  reference backend renders it); switch it on before the frame's Clear for exact owners.
"""

from __future__ import annotations

import bisect
import copy
import dataclasses
import math
from dataclasses import dataclass, is_dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from ..backends.reference import (
    COLOR0,
    COLOR1,
    NORMAL,
    VERTEX_DIFFUSE,
    VERTEX_SPECULAR,
    VIEW_POSITION,
    LightingBreakdown,
    LightShare,
    Primitives,
    ReferenceBackend,
    ReferenceTarget,
    Scissor,
    assemble,
    fog_factor,
    light_vertices,
    rasterise,
    shade,
    to_unorm8,
    unfogged_color,
    viewport_depth,
)
from ..backends.reference.cascade import StageInputs, StageOutput, argument, run_cascade
from ..backends.reference.pixel import alpha_passes, quad_columns
from ..backends.reference.primitives import TEXCOORDS, texture_columns
from ..backends.reference.texcoord import divided
from ..backends.reference.texture import (
    Levels,
    address,
    base_level,
    cube_faces,
    face_coordinates,
    lod,
    texel_floats,
)
from ..color import d3dcolor_to_floats
from ..constants import (
    D3DBACKBUFFER_TYPE_MONO,
    D3DCMPFUNC,
    D3DFMT_X8R8G8B8,
    D3DLIGHTTYPE,
    D3DPRIMITIVETYPE,
    D3DPT_LINELIST,
    D3DPT_LINESTRIP,
    D3DPT_POINTLIST,
    D3DPT_TRIANGLEFAN,
    D3DPT_TRIANGLELIST,
    D3DPT_TRIANGLESTRIP,
    D3DTA,
    D3DTA_ALPHAREPLICATE,
    D3DTA_COMPLEMENT,
    D3DTA_CONSTANT,
    D3DTA_CURRENT,
    D3DTA_DIFFUSE,
    D3DTA_SELECTMASK,
    D3DTA_SPECULAR,
    D3DTA_TEMP,
    D3DTA_TEXTURE,
    D3DTA_TFACTOR,
    D3DTADDRESS_CLAMP,
    D3DTEXF_LINEAR,
    D3DTEXF_NONE,
    D3DTEXF_POINT,
    D3DTEXTUREOP,
    D3DTOP_BUMPENVMAP,
    D3DTOP_BUMPENVMAPLUMINANCE,
    D3DTOP_DOTPRODUCT3,
)
from ..ffp.constants import FFConstants
from ..ffp.drawcall import DrawCall, SamplerState, TextureSource
from ..ffp.key import LIGHT_GROUPS, ShaderKey
from ..ffp.stages import NO_ARG, StageKey, TextureKind

if TYPE_CHECKING:
    from ..device import IDirect3DDevice9

LIGHT_TYPES = {kind.value: kind.name.removeprefix("D3DLIGHT_").lower() for kind in D3DLIGHTTYPE}
PRIMITIVE_TYPES = {kind.value: kind.name for kind in D3DPRIMITIVETYPE}
PRIMITIVE_NAMES = {
    D3DPT_POINTLIST: "point",
    D3DPT_LINELIST: "line",
    D3DPT_LINESTRIP: "line",
    D3DPT_TRIANGLELIST: "triangle",
    D3DPT_TRIANGLESTRIP: "triangle",
    D3DPT_TRIANGLEFAN: "triangle",
}
# More draws than this are pruned of those no pixel belongs to any more, so memory stays bounded.
PRUNE_AT = 512

RGB = tuple[float, float, float]
RGBA = tuple[float, float, float, float]


def _rgb(values: np.ndarray) -> RGB:
    return float(values[0]), float(values[1]), float(values[2])


def _rgba(values: np.ndarray) -> RGBA:
    return float(values[0]), float(values[1]), float(values[2]), float(values[3])


@dataclass(frozen=True)
class LightContribution:
    """One light's share in the lighting of one vertex (or, with per-pixel lighting, of the pixel)."""

    light: int  # the D3D9 light index (SetLight, LightEnable)
    type: str  # "directional", "point" or "spot"
    n_dot_l: float | None  # unclamped; None without a normal
    distance: float | None  # None for a directional light
    attenuation: float  # 1 / (a0 + a1 d + a2 d^2), 0 beyond Range; 1 for a directional light
    spot: float | None  # the spot factor; None for other lights
    half: tuple[float, float, float] | None  # the half vector H, view space; None without specular
    n_dot_h: float | None
    ambient: RGB  # this light's terms of colour0 ...
    diffuse: RGB
    specular: RGB  # ... and of colour1, material colours applied


@dataclass(frozen=True)
class VertexLighting:
    """The lighting of one vertex: the terms that sum (then clamp) to its colour0 and colour1."""

    vertex: int  # the vertex index within the draw; -1 for the pixel itself (per-pixel lighting)
    lit: bool  # False: lighting off or pretransformed vertices; the colours are the vertex's own
    emissive: RGB
    global_ambient: RGB  # ambient colour * D3DRS_AMBIENT
    lights: tuple[LightContribution, ...]
    color0: RGBA  # after clamping, as rasterised
    color1: RGBA

    def unclamped(self) -> tuple[RGB, RGB]:
        """(colour0 rgb, colour1 rgb) summed from the terms, before clamping."""
        c0 = np.array(self.emissive) + np.array(self.global_ambient)
        c1 = np.zeros(3)
        for light in self.lights:
            c0 += np.array(light.ambient) + np.array(light.diffuse)
            c1 += np.array(light.specular)
        return _rgb(c0), _rgb(c1)


@dataclass(frozen=True)
class StageArgument:
    """One argument a texture stage's op reads: its D3DTSS_ slot, its D3DTA_ source and its value."""

    slot: str  # "D3DTSS_COLORARG1", "D3DTSS_ALPHAARG0", ...
    source: str  # "D3DTA_TEXTURE", "D3DTA_CURRENT | D3DTA_COMPLEMENT", ...
    value: RGBA  # with the modifiers applied, before the op


@dataclass(frozen=True)
class TexelRead:
    """One texel a stage's sample read, with its filter weight."""

    level: int  # the mip level
    face: int  # D3DCUBEMAP_FACES for a cube map, 0 for a 2D texture
    x: int  # the texel column after the address mode
    y: int  # the texel row
    border: bool  # outside the level under D3DTADDRESS_BORDER: the value is BORDERCOLOR
    weight: float  # its share in the filtered value (bilinear and mip weights multiplied)
    value: RGBA  # as it reads: unorm / 255 (signed / 127), sRGB decoded under SRGBTEXTURE


@dataclass(frozen=True)
class StageExplanation:
    """One stage of the texture cascade at the pixel (``key.stages``, canonical: see d3d9emu.ffp.stages)."""

    stage: int  # the D3D9 stage number
    color_op: str  # D3DTOP_ name
    color_args: tuple[StageArgument, ...]  # the arguments the colour op reads (ARG0 first where read)
    alpha_op: str
    alpha_args: tuple[StageArgument, ...]
    texture: str | None  # "TEX2D", "CUBE" or "VOLUME"; None where the stage samples nothing
    texcoords: RGBA | None  # (s, t, r, q) interpolated at the pixel (after the texture matrix)
    coordinates: RGBA | None  # as sampled: after PROJECTED's divide and a BUMPENVMAP offset
    lod: float | None  # lambda (log2 of the texel:pixel ratio plus MIPMAPLODBIAS); -inf magnified
    texels: tuple[TexelRead, ...]  # the texels the filter read (2D and cube maps)
    sample: RGBA | None  # the filtered value (times BUMPENVMAPLUMINANCE's scale where it applies)
    result: RGBA  # colour op on rgb and alpha op on alpha, each saturated
    target: str  # "D3DTA_CURRENT" or "D3DTA_TEMP" (D3DTSS_RESULTARG)
    current: RGBA  # the registers after the stage
    temp: RGBA


@dataclass(frozen=True)
class AlphaTest:
    """The alpha test of the fragment: its 8-bit alpha against D3DRS_ALPHAREF under D3DRS_ALPHAFUNC."""

    func: str  # D3DCMP_ name
    alpha: int
    ref: int
    passes: bool


@dataclass(frozen=True)
class PixelExplanation:
    """Why pixel (x, y) has its colour: the primitive last drawn there and every step to the 8 bits."""

    x: int
    y: int
    draw: int  # the draw's sequence number since recording began
    primitive: int  # the primitive (triangle, line or point) within the draw
    primitive_type: int  # D3DPRIMITIVETYPE
    fill: int  # D3DFILLMODE
    vertices: tuple[int, ...]  # vertex indices within the draw, the flat-shading one first
    weights: tuple[float, ...]  # perspective-correct barycentrics of ``vertices``, as colours interpolate
    screen_weights: tuple[float, ...]  # screen-space (linear) barycentrics, as depth interpolates
    depth: float  # after the viewport's MinZ..MaxZ, before the 24-bit quantisation
    w: float  # clip-space w at the pixel
    flat: bool
    per_pixel: bool
    vertex_lighting: tuple[VertexLighting, ...]  # one per vertex of ``vertices``
    pixel_lighting: VertexLighting | None  # per-pixel lighting: the terms evaluated at the pixel
    color0: RGBA  # interpolated (or per-pixel lit) colour0, as shaded
    color1: RGBA  # interpolated colour1 (added only with SPECULARENABLE)
    before_fog: RGBA  # colour0 (+ colour1 rgb) before fog
    fog: float | None  # fog factor (1 unfogged), None without fog
    fog_source: str
    fog_color: RGB
    computed: RGBA  # the float64 colour the reference equations give, clamped to [0, 1]
    computed8: tuple[int, int, int, int]  # ``computed`` rounded as an 8-bit target stores it
    reference_color: tuple[int, int, int, int]  # what the reference replay wrote at the pixel
    color: tuple[int, int, int, int]  # RGBA read back from the device's render target
    difference: RGBA  # color - computed * 255, per channel
    notes: tuple[str, ...]
    stages: tuple[StageExplanation, ...] = ()  # the texture cascade, empty when no stage is active
    after_stages: RGBA | None = None  # CURRENT after the last stage (None without stages)
    specular_added: RGB | None = None  # colour1 rgb added after the stages (SPECULARENABLE), else None
    alpha_test: AlphaTest | None = None  # None when D3DRS_ALPHATESTENABLE is FALSE

    def __str__(self) -> str:
        return "\n".join(_table(self))


def _format(values: tuple[float, ...] | None, width: int = 8, digits: int = 4) -> str:
    if values is None:
        return "-".rjust(width)
    return "".join(f"{v:{width}.{digits}f}" for v in values)


def _scalar(value: float | None, digits: int = 4) -> str:
    return "-" if value is None else f"{value:.{digits}f}"


def _lighting_rows(lighting: VertexLighting, title: str) -> list[str]:
    head = f"  {title:<44}{'r':>8}{'g':>8}{'b':>8}{'a':>8}"
    if not lighting.lit:
        return [
            head,
            "    lighting off: the colours are the vertex's own",
            f"    {'colour0':<42}{_format(lighting.color0)}",
            f"    {'colour1':<42}{_format(lighting.color1)}",
        ]
    lines = [
        head,
        f"    {'emissive':<42}{_format(lighting.emissive)}",
        f"    {'global ambient':<42}{_format(lighting.global_ambient)}",
    ]
    for light in lighting.lights:
        name = f"light {light.light} ({light.type})"
        lines.append(f"    {name + '  ambient':<42}{_format(light.ambient)}")
        lines.append(f"    {'':<{len(name)}}  {'diffuse':<{40 - len(name)}}{_format(light.diffuse)}")
        lines.append(f"    {'':<{len(name)}}  {'specular':<{40 - len(name)}}{_format(light.specular)}")
        half = "-" if light.half is None else "(" + ", ".join(f"{h:.3f}" for h in light.half) + ")"
        lines.append(
            f"      N.L {_scalar(light.n_dot_l)}  distance {_scalar(light.distance)}  "
            f"attenuation {_scalar(light.attenuation)}  spot {_scalar(light.spot)}  "
            f"H {half}  N.H {_scalar(light.n_dot_h)}"
        )
    sum0, sum1 = lighting.unclamped()
    lines += [
        f"    {'sum -> colour0 (before clamping)':<42}{_format(sum0)}",
        f"    {'sum -> colour1 (before clamping)':<42}{_format(sum1)}",
        f"    {'colour0 (clamped)':<42}{_format(lighting.color0)}",
        f"    {'colour1 (clamped)':<42}{_format(lighting.color1)}",
    ]
    return lines


def _stage_rows(e: PixelExplanation) -> list[str]:
    """The texture stages as rows of the table (none without an active stage)."""
    if not e.stages:
        return []
    lines = ["  texture stages (CURRENT starts as colour0, TEMP as 0; the cascade as its key holds it)"]
    for s in e.stages:
        lines.append(f"    stage {s.stage}: colour {s.color_op}, alpha {s.alpha_op} -> {s.target}")
        if s.texture is not None:
            lines.append(
                f"      {'texture ' + s.texture + ': coordinates (s t r q)':<44}{_format(s.texcoords)}"
            )
            lines.append(f"      {'  as sampled, lod ' + _scalar(s.lod):<44}{_format(s.coordinates)}")
            for t in s.texels:
                where = f"level {t.level}" + (f" face {t.face}" if s.texture == "CUBE" else "")
                texel = "border" if t.border else f"({t.x}, {t.y})"
                lines.append(
                    f"      {f'  texel {texel} {where}, weight {t.weight:.4f}':<44}{_format(t.value)}"
                )
            lines.append(f"      {'  sample (filtered)':<44}{_format(s.sample)}")
        for a in s.color_args + s.alpha_args:
            lines.append(f"      {a.slot.removeprefix('D3DTSS_') + ' ' + a.source:<44}{_format(a.value)}")
        lines.append(f"      {'result -> ' + s.target:<44}{_format(s.result)}")
    assert e.after_stages is not None
    lines.append(f"  {'after the stages (CURRENT)':<46}{_format(e.after_stages)}")
    if e.specular_added is not None:
        lines.append(f"  {'+ colour1 rgb (SPECULARENABLE)':<46}{_format(e.specular_added)}")
    return lines


def _table(e: PixelExplanation) -> list[str]:
    kind = PRIMITIVE_NAMES.get(e.primitive_type, "primitive")
    lines = [
        f"Pixel ({e.x}, {e.y}): draw {e.draw}, {kind} {e.primitive} of a "
        f"{PRIMITIVE_TYPES.get(e.primitive_type, str(e.primitive_type))}",
        f"  vertices {', '.join(str(v) for v in e.vertices)} (the first is the flat-shading vertex)",
        f"  weights  perspective{_format(e.weights)}   screen{_format(e.screen_weights)}",
        f"  depth {e.depth:.6f}  w {e.w:.4f}  shading {'flat' if e.flat else 'Gouraud'}"
        + ("  per-pixel lighting" if e.per_pixel else ""),
        "Vertex lighting",
    ]
    for lighting in e.vertex_lighting:
        lines += _lighting_rows(lighting, f"vertex {lighting.vertex}")
    if e.pixel_lighting is not None:
        lines += ["Per-pixel lighting", *_lighting_rows(e.pixel_lighting, "at the pixel")]
    fog = "off" if e.fog is None else f"{e.fog:.4f} ({e.fog_source})"
    difference = "".join(f"{v:+8.3f}" for v in e.difference)
    how = "lit at the pixel" if e.per_pixel else "first vertex's" if e.flat else "interpolated"
    lines += [
        f"{'At the pixel':<48}{'r':>8}{'g':>8}{'b':>8}{'a':>8}",
        f"  {'colour0 (' + how + ')':<46}{_format(e.color0)}",
        f"  {'colour1 (' + how + ')':<46}{_format(e.color1)}",
        *_stage_rows(e),
        f"  {'before fog':<46}{_format(e.before_fog)}",
        f"  fog factor {fog}, fog colour {_format(e.fog_color, 7, 3)}",
        f"  {'computed (float64)':<46}{_format(e.computed)}",
        f"  {'computed x 255':<46}{_format(tuple(v * 255.0 for v in e.computed), 8, 2)}",
        f"  {'reference replay (8-bit)':<46}{''.join(f'{v:8d}' for v in e.reference_color)}",
        f"  {'color: read back (8-bit)':<46}{''.join(f'{v:8d}' for v in e.color)}",
        f"  {'difference (read back - computed x 255)':<46}{difference}",
    ]
    if e.alpha_test is not None:
        t = e.alpha_test
        verdict = "passes" if t.passes else "fails"
        lines.append(f"  alpha test: alpha {t.alpha} {t.func} ALPHAREF {t.ref}: {verdict}")
    lines += [f"  note: {note}" for note in e.notes]
    return lines


@dataclass
class _Recorded:
    sequence: int
    call: DrawCall
    first_id: int  # the reference backend's id of the draw's first primitive
    lights: tuple[int, ...]  # D3D9 light indices in the order of the constants' lights


@dataclass
class _Fragment:
    attributes: np.ndarray  # (ATTRIBUTES,) the interpolated attributes
    weights: np.ndarray  # (k,) perspective-correct weights of the primitive's own vertices
    z: float  # z / w
    w: float
    quad: np.ndarray | None  # (3, 4 S) texture columns at the quad's top-left, right and lower pixel


@dataclass(frozen=True)
class TextureCopy:
    """A TextureSource holding the texels a texture had when a draw was recorded, so that a later
    LockRect of the texture does not change what the replay samples."""

    kind: int
    width: int
    height: int
    level_count: int
    face_count: int
    version: int
    lod: int
    signed: bool
    texels: dict[tuple[int, int], np.ndarray]  # (face, level) -> (h, w, 4) as ``rgba`` gave them

    @staticmethod
    def of(texture: TextureSource) -> TextureCopy:
        texels = {
            (face, level): np.array(texture.rgba(face, level))
            for face in range(texture.face_count)
            for level in range(texture.level_count)
        }
        return TextureCopy(
            texture.kind,
            texture.width,
            texture.height,
            texture.level_count,
            texture.face_count,
            texture.version,
            texture.lod,
            bool(getattr(texture, "signed", False)),
            texels,
        )

    def level_version(self, face: int, level: int) -> int:
        return self.version

    def rgba(self, face: int, level: int) -> np.ndarray:
        return self.texels[(face, level)]


class Explainer:
    """Records the draws of one device and explains its pixels (``device.emu``'s recorder).

    Draws and clears are queued as they happen and replayed into the owner target when an explanation
    (or the owner target) is asked for, so recording costs a copy of each draw and frames that are
    never explained cost no rasterisation. A clear of the whole target's colour and depth drops the
    queue and every recorded draw, since nothing drawn before it can own a pixel.
    """

    def __init__(self, device: IDirect3DDevice9) -> None:
        self._device = device
        self._backend = ReferenceBackend()
        target = device.emu.render_target
        self._target = ReferenceTarget.create(target.width, target.height)
        if isinstance(target, ReferenceTarget):
            self._target.color[:] = target.color
            self._target.depth[:] = target.depth
        self._draws: list[_Recorded] = []  # replayed into the owner target, in draw order
        self._first_ids: list[int] = []
        self._pending: list[_Recorded | tuple[list[tuple[int, int, int, int]], int | None, float | None]] = []
        self._sequence = 0
        # id -> (the texture, its copy): the texture is kept so that its id is not reused meanwhile
        self._texture_copies: dict[int, tuple[TextureSource, TextureCopy]] = {}

    @property
    def owner(self) -> ReferenceTarget:
        """The owner target: its ``primitive`` array holds the reference id of each pixel's primitive."""
        self._replay()
        return self._target

    @property
    def draws_recorded(self) -> int:
        """How many draws were recorded since recording began."""
        return self._sequence

    @property
    def draws_kept(self) -> int:
        """How many recorded draws are kept as possible owners (a full clear, or pruning, drops the
        draws no pixel belongs to any more)."""
        self._replay()
        return len(self._draws)

    def on_draw(self, call: DrawCall) -> None:
        """Keeps a copy of ``call`` (its bytes, constants and the D3D9 indices of its lights)."""
        lights: tuple[int, ...] = ()
        if call.key.lighting:
            active = self._device.emu.active_lights()
            lights = tuple(i for _, kind in LIGHT_GROUPS for i, light in active if light.Type == kind)
        # The fields with defaults name the buffers drawn from, for the GL backend's upload caches: the
        # copy keeps none of them alive.
        hints = {
            f.name: f.default
            for f in dataclasses.fields(call)
            if f.default is not dataclasses.MISSING and f.name not in ("textures", "samplers", "streams")
        }
        kept = dataclasses.replace(
            call,
            constants=_copied(call.constants),
            vertices=np.array(call.vertices[: call.vertex_count * call.stride], dtype=np.uint8),
            streams=tuple(
                dataclasses.replace(
                    s, vertices=np.array(s.vertices[: call.vertex_count * s.stride], dtype=np.uint8),
                    source=None, source_offset=0, source_version=0,
                )
                for s in call.streams
            ),
            indices=None if call.indices is None else np.array(call.indices),
            textures=tuple(None if t is None else self._texture_copy(t) for t in call.textures),
            **hints,
        )
        self._pending.append(_Recorded(self._sequence, kept, -1, lights))
        self._sequence += 1
        if len(self._pending) > PRUNE_AT:
            self._replay()

    def _texture_copy(self, texture: TextureSource) -> TextureSource:
        """The texels of ``texture`` as they are now (one copy per version of each texture)."""
        if texture.kind not in (TextureKind.TEX2D, TextureKind.CUBE):
            return texture  # the reference samples no other kind: nothing of it to keep
        found = self._texture_copies.get(id(texture))
        if found is not None and found[0] is texture and found[1].version == texture.version:
            if found[1].lod == texture.lod:
                return found[1]
        copied = TextureCopy.of(texture)
        self._texture_copies[id(texture)] = (texture, copied)
        return copied

    def on_clear(self, rects: list[tuple[int, int, int, int]], color: int | None, z: float | None) -> None:
        """Clears the owner target like the device's; a colour clear leaves its pixels without owner."""
        width, height = self._target.width, self._target.height
        whole = any(x1 <= 0 and y1 <= 0 and x2 >= width and y2 >= height for x1, y1, x2, y2 in rects)
        if whole and color is not None and (z is not None or not self._device.emu.has_depth_buffer):
            self._draws, self._first_ids, self._pending = [], [], []
        self._pending.append((rects, color, z))

    def _replay(self) -> None:
        pending, self._pending = self._pending, []
        for op in pending:
            if isinstance(op, _Recorded):
                op.first_id = self._backend.next_primitive_id
                self._backend.draw(self._target, op.call)
                self._draws.append(op)
                self._first_ids.append(op.first_id)
            else:
                self._backend.clear(self._target, *op)
        if len(self._draws) > PRUNE_AT:
            self._prune()

    def _prune(self) -> None:
        """Drops the draws that own no pixel any more."""
        owned = np.unique(self._target.primitive)
        owned = owned[owned >= 0]
        kept = []
        for index, record in enumerate(self._draws):
            last = index + 1 == len(self._draws)
            end = self._backend.next_primitive_id if last else self._first_ids[index + 1]
            lo = np.searchsorted(owned, record.first_id)
            if lo < owned.size and owned[lo] < end:
                kept.append(record)
        self._draws = kept
        self._first_ids = [record.first_id for record in kept]

    def _owner(self, x: int, y: int) -> tuple[_Recorded, int]:
        self._replay()
        target = self._target
        if not (0 <= x < target.width and 0 <= y < target.height):
            raise ValueError(
                f"explain_pixel: ({x}, {y}) lies outside the {target.width}x{target.height} target"
            )
        owner = int(target.primitive[y, x])
        if owner < 0:
            raise ValueError(
                f"explain_pixel: no recorded primitive covers pixel ({x}, {y}); it shows a clear colour "
                "(or what was drawn before device.emu.record_explanations was switched on)"
            )
        record = self._draws[bisect.bisect_right(self._first_ids, owner) - 1]
        return record, owner - record.first_id

    def explain(self, x: int, y: int) -> PixelExplanation:
        """The explanation of pixel (x, y) (column, row from the top); see ``PixelExplanation``."""
        x, y = int(x), int(y)
        record, primitive = self._owner(x, y)
        call = record.call
        key, constants, raster = call.key, call.constants, call.raster
        primitives = assemble(call)
        assert primitives is not None  # the draw wrote a pixel
        corners = primitives.indices[primitive]
        vertices = primitives.vertices[primitive]
        fragment = _fragment(call, vertices, x, y)
        linear = fragment.weights * vertices[:, 3]
        screen_weights = linear / linear.sum()

        depth = viewport_depth(raster, np.array([fragment.z]))
        w = np.array([fragment.w])
        row = fragment.attributes[None]
        inputs = None
        if key.stages:
            quad = None if fragment.quad is None else fragment.quad[None]
            inputs = StageInputs(call.textures, call.samplers, quad, Levels())
        shaded = shade(key, constants, row, depth, w, inputs)[0]
        color = np.clip(shaded, 0.0, 1.0)
        fog = fog_factor(key, constants, row, depth, w)
        pixel_lighting = None
        if key.per_pixel:
            pixel_lighting = _pixel_lighting(call, record.lights, row)
            color0, color1 = np.array(pixel_lighting.color0), np.array(pixel_lighting.color1)
        else:
            color0, color1 = row[0, COLOR0], row[0, COLOR1]
        stages: tuple[StageExplanation, ...] = ()
        after_stages = None
        if key.stages:
            stages, after = _stages(call, row, fragment.quad, color0, color1)
            after_stages = _rgba(after)

        read, target_format = self._read_back(x, y)
        reference = self._target.color[y, x]
        rounded = to_unorm8(color)
        return PixelExplanation(
            x=x,
            y=y,
            draw=record.sequence,
            primitive=primitive,
            primitive_type=call.primitive_type,
            fill=raster.fill,
            vertices=tuple(int(v) for v in corners),
            weights=tuple(float(v) for v in fragment.weights),
            screen_weights=tuple(float(v) for v in screen_weights),
            depth=float(depth[0]),
            w=fragment.w,
            flat=key.flat,
            per_pixel=key.per_pixel,
            vertex_lighting=tuple(_vertex_lighting(call, record.lights, primitives, corners)),
            pixel_lighting=pixel_lighting,
            color0=_rgba(color0),
            color1=_rgba(color1),
            before_fog=_rgba(unfogged_color(key, constants, row, inputs)[0]),
            fog=None if fog is None else float(fog[0]),
            fog_source=key.fog_source.name.lower(),
            fog_color=_rgb(constants.fog_color),
            computed=_rgba(color),
            computed8=(int(rounded[0]), int(rounded[1]), int(rounded[2]), int(rounded[3])),
            reference_color=(int(reference[0]), int(reference[1]), int(reference[2]), int(reference[3])),
            color=read,
            difference=_rgba(np.array(read, dtype=np.float64) - color * 255.0),
            notes=_notes(call, target_format),
            stages=stages,
            after_stages=after_stages,
            specular_added=_rgb(color1) if key.specular else None,
            alpha_test=_alpha_test(constants, shaded) if key.alpha_test else None,
        )

    def _read_back(self, x: int, y: int) -> tuple[tuple[int, int, int, int], int]:
        """(RGBA of pixel (x, y) read back from the device's back buffer, the back buffer's D3DFORMAT)."""
        back_buffer = self._device.GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO)
        back_buffer.Release()  # GetBackBuffer added a reference; the device keeps its own
        pixel = back_buffer.to_array()[y, x]
        return (int(pixel[0]), int(pixel[1]), int(pixel[2]), int(pixel[3])), back_buffer.GetDesc().Format


def _copied(value: Any) -> Any:
    """A copy of draw constants deep enough that later changes to the device's own cannot reach it:
    arrays copied, lists (of lights) and the dataclasses in them copied alike."""
    if isinstance(value, np.ndarray):
        return value.copy()
    if isinstance(value, list):
        return [_copied(v) for v in value]
    if not hasattr(value, "__dict__"):
        return copy.deepcopy(value)  # a dataclass with slots: no faster way that stays general
    fields = dict(vars(value))
    for name, field in fields.items():
        if isinstance(field, np.ndarray):
            fields[name] = field.copy()
        elif isinstance(field, list) or (is_dataclass(field) and not isinstance(field, type)):
            fields[name] = _copied(field)
    clone = object.__new__(type(value))
    vars(clone).update(fields)
    return clone


def _notes(call: DrawCall, target_format: int) -> tuple[str, ...]:
    """What else shaped the pixel beyond the fragment's colour."""
    raster, key = call.raster, call.key
    notes = []
    if raster.blend:
        notes.append("alpha blending is on: the pixel mixes this fragment with what lay beneath it")
    if raster.color_write != 0xF:
        notes.append(f"COLORWRITEENABLE 0x{raster.color_write:X} keeps some channels from beneath")
    if target_format == D3DFMT_X8R8G8B8:
        notes.append("the target is X8R8G8B8: it keeps no alpha, which reads back as 255")
    if key.lighting and not key.specular:
        notes.append("SPECULARENABLE is FALSE: colour1 is not added")
    return tuple(notes)


def _unlit(vertex: int, color0: np.ndarray, color1: np.ndarray) -> VertexLighting:
    zero = (0.0, 0.0, 0.0)
    return VertexLighting(vertex, False, zero, zero, (), _rgba(color0), _rgba(color1))


def _vertex_lighting(
    call: DrawCall, light_indices: tuple[int, ...], primitives: Primitives, corners: np.ndarray
) -> list[VertexLighting]:
    """The lighting of the primitive's vertices, as its vertex stage computed it."""
    out = primitives.output
    if not call.key.lighting or out.view_positions is None or out.normals is None:
        return [_unlit(int(v), out.color0[v], out.color1[v]) for v in corners]
    inputs = (out.view_positions, out.normals, out.vertex_diffuse, out.vertex_specular)
    return _lighting(call, light_indices, corners, *(values[corners] for values in inputs))


def _pixel_lighting(call: DrawCall, light_indices: tuple[int, ...], row: np.ndarray) -> VertexLighting:
    """Per-pixel lighting: the terms evaluated at the pixel from its (1, ATTRIBUTES) interpolated row."""
    inputs = (VIEW_POSITION, NORMAL, VERTEX_DIFFUSE, VERTEX_SPECULAR)
    return _lighting(call, light_indices, np.array([-1]), *(row[:, columns] for columns in inputs))[0]


def _lighting(
    call: DrawCall,
    light_indices: tuple[int, ...],
    vertices: np.ndarray,
    positions: np.ndarray,
    normals: np.ndarray,
    diffuse: np.ndarray,
    specular: np.ndarray,
) -> list[VertexLighting]:
    """The reference's lighting of the given points with its per-light breakdown, one per point."""
    breakdown = LightingBreakdown()
    color0, color1 = light_vertices(
        call.key, call.constants, positions, normals, diffuse, specular, breakdown=breakdown
    )
    assert breakdown.emissive is not None and breakdown.global_ambient is not None
    return [
        VertexLighting(
            vertex=int(vertex),
            lit=True,
            emissive=_rgb(breakdown.emissive[i]),
            global_ambient=_rgb(breakdown.global_ambient[i]),
            lights=tuple(_contribution(share, i, light_indices) for share in breakdown.lights),
            color0=_rgba(color0[i]),
            color1=_rgba(color1[i]),
        )
        for i, vertex in enumerate(vertices)
    ]


def _contribution(share: LightShare, i: int, light_indices: tuple[int, ...]) -> LightContribution:
    """Point ``i``'s part of one light's share."""
    assert share.ambient is not None and share.diffuse is not None and share.specular is not None
    return LightContribution(
        light=light_indices[share.slot],
        type=LIGHT_TYPES.get(share.type, str(share.type)),
        n_dot_l=None if share.n_dot_l is None else float(share.n_dot_l[i]),
        distance=None if share.distance is None else float(share.distance[i]),
        attenuation=float(share.attenuation[i]),
        spot=None if share.spot is None else float(share.spot[i]),
        half=None if share.half is None else _rgb(share.half[i]),
        n_dot_h=None if share.n_dot_h is None else float(share.n_dot_h[i]),
        ambient=_rgb(share.ambient[i]),
        diffuse=_rgb(share.diffuse[i]),
        specular=_rgb(share.specular[i]),
    )


def _fragment(call: DrawCall, vertices: np.ndarray, x: int, y: int) -> _Fragment:
    """The fragment the primitive of (k, C) ``vertices`` gives pixel (x, y): the reference rasteriser's
    last one there, as the last one drawn is the one written."""
    found = None
    scissor = Scissor(x, y, x + 1, y + 1)
    quad = quad_columns(call.key)
    for batch in rasterise(vertices[None], call.raster, scissor, with_weights=True, quad_columns=quad):
        if batch.x.size:
            found = batch
    if found is None and vertices.shape[0] == 2 and call.raster.last_pixel:
        # LASTPIXEL: the pixel a line's diamond-exit rule leaves out is its end vertex drawn as a point
        ends = vertices[None, 1:]
        for batch in rasterise(ends, call.raster, scissor, with_weights=True, quad_columns=quad):
            if batch.x.size and batch.weights is not None:
                batch.weights = np.concatenate([np.zeros_like(batch.weights), batch.weights], axis=1)
                found = batch
    if found is None or found.weights is None:
        raise RuntimeError(
            f"explain_pixel: the recorded primitive owning pixel ({x}, {y}) gives it no fragment when "
            "evaluated again; the explanation and the reference rasteriser disagree"
        )
    quad_values = None if found.quad is None else found.quad[-1]
    return _Fragment(
        found.attributes[-1], found.weights[-1], float(found.z[-1]), float(found.w[-1]), quad_values
    )


# --- the texture cascade --------------------------------------------------------------------------
OP_NAMES = {op.value: op.name for op in D3DTEXTUREOP}
SOURCE_NAMES = {
    source.value: name for name, source in D3DTA.__members__.items() if source.value < D3DTA_SELECTMASK
}
CMP_NAMES = {func.value: func.name for func in D3DCMPFUNC}
_BUMP_OPS = (D3DTOP_BUMPENVMAP, D3DTOP_BUMPENVMAPLUMINANCE)


def source_name(arg: int) -> str:
    """A D3DTA_ argument with its modifiers, as D3D9 spells it: "D3DTA_TEXTURE | D3DTA_COMPLEMENT"."""
    selector = arg & D3DTA_SELECTMASK
    # D3D9 defines selectors 0..6; the reference reads the others as DIFFUSE
    parts = [SOURCE_NAMES.get(selector, f"0x{selector:X} (read as D3DTA_DIFFUSE)")]
    if arg & D3DTA_COMPLEMENT:
        parts.append("D3DTA_COMPLEMENT")
    if arg & D3DTA_ALPHAREPLICATE:
        parts.append("D3DTA_ALPHAREPLICATE")
    return " | ".join(parts)


def _arguments(
    which: str, args: tuple[int, int, int], registers: dict[int, np.ndarray]
) -> tuple[StageArgument, ...]:
    out = []
    for index, arg in enumerate(args):
        if arg == NO_ARG:
            continue
        value = argument(arg, registers)
        assert value is not None
        out.append(StageArgument(f"D3DTSS_{which}ARG{index}", source_name(arg), _rgba(value[0])))
    return tuple(out)


def _stages(
    call: DrawCall, row: np.ndarray, quad: np.ndarray | None, color0: np.ndarray, color1: np.ndarray
) -> tuple[tuple[StageExplanation, ...], np.ndarray]:
    """Each active stage at the pixel of (1, A + 4 S) ``row``, and CURRENT after the last: the
    reference's cascade (run_cascade) run once more, its registers and arguments read per stage."""
    key, constants = call.key, call.constants
    diffuse, specular = np.array(color0, dtype=np.float64)[None], np.array(color1, dtype=np.float64)[None]
    coords = row[:, TEXCOORDS:] if texture_columns(key) else None
    levels = Levels()
    inputs = StageInputs(call.textures, call.samplers, None if quad is None else quad[None], levels)
    outputs: list[StageOutput] = []
    after = run_cascade(key, constants, diffuse, specular, coords, inputs, outputs)
    current, temp = diffuse, np.zeros((1, 4))
    no_texture = np.array([[0.0, 0.0, 0.0, 1.0]])
    explained = []
    column = 0
    previous: tuple[StageKey, np.ndarray | None] | None = None
    for i, (stage, out) in enumerate(zip(key.stages, outputs, strict=True)):
        registers = _registers(
            key, constants, stage, diffuse, specular, current, temp, out.sample, no_texture
        )
        sampling: tuple[str | None, RGBA | None, RGBA | None, float | None, tuple[TexelRead, ...]]
        sampling = (None, None, None, None, ())
        if stage.texcoord is not None and coords is not None:
            columns = slice(4 * column, 4 * column + 4)
            column += 1
            offset = None
            if previous is not None and previous[0].stage == stage.stage - 1 and previous[1] is not None:
                if previous[0].color_op in _BUMP_OPS:
                    offset = previous[1][0, :2] @ constants.bump_env_matrices[previous[0].stage]
            texture = call.textures[i] if i < len(call.textures) else None
            sampler = (call.samplers[i] if i < len(call.samplers) else None) or SamplerState()
            here = divided(stage.texcoord, coords[:, columns])[0]
            stage_quad = None if quad is None else divided(stage.texcoord, quad[:, columns])
            lam, texels, used = None, (), here
            if texture is not None and stage.texture in (TextureKind.TEX2D, TextureKind.CUBE):
                lam, texels, used = _texel_reads(
                    texture, sampler, stage.texture, here, stage_quad, offset, levels
                )
            sampling = (stage.texture.name, _rgba(coords[0, columns]), _rgba(used), lam, texels)
        dot3 = stage.color_op == D3DTOP_DOTPRODUCT3
        kind, texcoords, used_coords, lam, texels = sampling
        explained.append(
            StageExplanation(
                stage=stage.stage,
                color_op=OP_NAMES.get(stage.color_op, str(stage.color_op)),
                color_args=_arguments("COLOR", stage.color_args, registers),
                # D3D9: DOTPRODUCT3 replicates its dot product into alpha (the D3DTEXTUREOP page)
                alpha_op="D3DTOP_DOTPRODUCT3 (the colour op's result)"
                if dot3
                else OP_NAMES.get(stage.alpha_op, str(stage.alpha_op)),
                alpha_args=() if dot3 else _arguments("ALPHA", stage.alpha_args, registers),
                texture=kind,
                texcoords=texcoords,
                coordinates=used_coords,
                lod=lam,
                texels=texels,
                sample=None if out.sample is None else _rgba(out.sample[0]),
                result=_rgba((out.temp if stage.result_temp else out.current)[0]),
                target="D3DTA_TEMP" if stage.result_temp else "D3DTA_CURRENT",
                current=_rgba(out.current[0]),
                temp=_rgba(out.temp[0]),
            )
        )
        current, temp = out.current, out.temp
        previous = (stage, out.sample)
    return tuple(explained), after[0]


def _registers(
    key: ShaderKey,
    constants: FFConstants,
    stage: StageKey,
    diffuse: np.ndarray,
    specular: np.ndarray,
    current: np.ndarray,
    temp: np.ndarray,
    sample: np.ndarray | None,
    no_texture: np.ndarray,
) -> dict[int, np.ndarray]:
    """What each D3DTA_ source reads at this stage (as run_cascade reads them)."""
    return {
        D3DTA_DIFFUSE: diffuse,
        D3DTA_CURRENT: current,
        D3DTA_TEXTURE: sample if sample is not None else no_texture,
        D3DTA_TFACTOR: np.asarray(constants.texture_factor, dtype=np.float64)[None],
        D3DTA_SPECULAR: specular,
        D3DTA_TEMP: temp,
        D3DTA_CONSTANT: np.asarray(constants.stage_constants[stage.stage], dtype=np.float64)[None],
    }


def _mip_levels(lam: float, base: int, last: int, sampler: SamplerState) -> list[tuple[int, float, bool]]:
    """(level, weight, bilinear) of the levels a sample at lambda ``lam`` reads (the reference's
    selection: see d3d9emu.backends.reference.texture)."""
    if not lam > 0.0:  # magnified (NaN too)
        return [(base, 1.0, sampler.mag_filter >= D3DTEXF_LINEAR)]
    linear = sampler.min_filter >= D3DTEXF_LINEAR
    mip = sampler.mip_filter
    if mip == D3DTEXF_NONE or last == base:
        return [(base, 1.0, linear)]
    lam = min(lam, float(last - base + 1))
    if mip == D3DTEXF_POINT or mip < D3DTEXF_LINEAR:
        chosen = base if lam <= 0.5 else base + math.ceil(lam + 0.5) - 1
        return [(min(chosen, last), 1.0, linear)]
    first = min(base + math.floor(lam), last)
    fraction = lam - math.floor(lam)
    if first >= last:
        return [(first, 1.0, linear)]
    return [(first, 1.0 - fraction, linear), (first + 1, fraction, linear)]


# Texel coordinates are clipped to this before floor(), as the reference's sampler clips them.
FAR_TEXELS = float(1 << 40)


def _level_reads(
    texels: np.ndarray,
    where: tuple[int, int],
    uv: tuple[float, float],
    linear: bool,
    modes: tuple[int, int],
    weight: float,
    border: np.ndarray,
    signed: bool,
    srgb: bool,
) -> list[TexelRead]:
    height, width = texels.shape[:2]
    level, face = where
    x, y = (
        min(max((c if math.isfinite(c) else 0.0) * n, -FAR_TEXELS), FAR_TEXELS)
        for c, n in zip(uv, (width, height), strict=True)
    )
    if linear:
        x, y = x - 0.5, y - 0.5
        x0, y0 = math.floor(x), math.floor(y)
        fx, fy = x - x0, y - y0
        corners = [
            (x0, y0, (1.0 - fx) * (1.0 - fy)),
            (x0 + 1, y0, fx * (1.0 - fy)),
            (x0, y0 + 1, (1.0 - fx) * fy),
            (x0 + 1, y0 + 1, fx * fy),
        ]
    else:
        corners = [(math.floor(x), math.floor(y), 1.0)]
    reads = []
    for ix, iy, share in corners:
        if share * weight == 0.0:
            continue
        ax, outside_x = address(np.array([ix]), width, modes[0])
        ay, outside_y = address(np.array([iy]), height, modes[1])
        outside = bool((outside_x is not None and outside_x[0]) or (outside_y is not None and outside_y[0]))
        value = border if outside else texel_floats(texels[ay[0], ax[0]], signed, srgb)
        reads.append(TexelRead(level, face, int(ax[0]), int(ay[0]), outside, share * weight, _rgba(value)))
    return reads


def _texel_reads(
    texture: TextureSource,
    sampler: SamplerState,
    kind: TextureKind,
    coords: np.ndarray,
    quad: np.ndarray | None,
    offset: np.ndarray | None,
    levels: Levels,
) -> tuple[float, tuple[TexelRead, ...], np.ndarray]:
    """(lambda, the texels read with their weights, the coordinates as sampled) of one sample."""
    used = np.array(coords, dtype=np.float64)
    if kind is TextureKind.TEX2D:
        if offset is not None:
            used[:2] += offset
        face, (u, v) = 0, (float(used[0]), float(used[1]))
        quad_uv = None if quad is None else quad[:, :2]
        modes = (sampler.address_u, sampler.address_v)
    else:
        face = int(cube_faces(used[None, :3])[0])
        st = face_coordinates(used[None, :3], np.array([face]))[0]
        u, v = float(st[0]), float(st[1])
        quad_uv = None
        if quad is not None:
            quad_face = int(cube_faces(quad[:1, :3])[0])
            quad_uv = face_coordinates(quad[:, :3], np.full(3, quad_face))
        modes = (D3DTADDRESS_CLAMP, D3DTADDRESS_CLAMP)
    signed = bool(getattr(texture, "signed", False))
    srgb = sampler.srgb and not signed
    border = np.array(d3dcolor_to_floats(sampler.border_color), dtype=np.float64)
    base = base_level(texture, sampler)
    top = levels.get(texture, face, base)
    quads = None if quad_uv is None else quad_uv[None]
    lam = float(lod(quads, top.shape[1], top.shape[0], sampler.mip_lod_bias, 1)[0])
    reads: list[TexelRead] = []
    for level, weight, linear in _mip_levels(lam, base, texture.level_count - 1, sampler):
        texels = levels.get(texture, face, level)
        reads += _level_reads(texels, (level, face), (u, v), linear, modes, weight, border, signed, srgb)
    return lam, tuple(reads), used


def _alpha_test(constants: FFConstants, color: np.ndarray) -> AlphaTest:
    alpha = int(np.floor(np.clip(color[3], 0.0, 1.0) * 255.0 + 0.5))
    passes = bool(alpha_passes(constants, color[None])[0])
    func = CMP_NAMES.get(constants.alpha_func, str(constants.alpha_func))
    return AlphaTest(func, alpha, round(constants.alpha_ref * 255.0), passes)
