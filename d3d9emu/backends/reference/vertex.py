"""The vertex stage in float64: decoding, transforms, D3D9 lighting and the per-vertex fog factor.

Each function is usable alone. Arrays are row-major: one row per vertex, positions as row vectors
multiplied on the right by D3D's matrices (v * World * View * Projection).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

import numpy as np

from ...constants import D3DDECLTYPE, D3DLIGHT_DIRECTIONAL, D3DLIGHT_SPOT
from ...ffp.constants import FLT_MAX, FFConstants, LightConstants
from ...ffp.key import LIGHT_GROUPS, BlendIndices, Fog, FogSource, LightingTerm, ShaderKey, Source
from ...fvf import PositionKind, VertexElement, VertexLayout


@dataclass
class VertexData:
    """The components of ``count`` vertices, decoded from their bytes (float64)."""

    positions: np.ndarray  # (N, 4): x, y, z, 1; or x, y, z, rhw for XYZRHW
    normals: np.ndarray | None  # (N, 3), object space
    diffuse: np.ndarray | None  # (N, 4) RGBA in [0, 1]
    specular: np.ndarray | None  # (N, 4) RGBA in [0, 1]
    texcoords: dict[int, np.ndarray] = field(default_factory=dict)  # set -> (N, floats), those asked for
    psize: np.ndarray | None = None  # (N,) D3DFVF_PSIZE
    blend_weights: np.ndarray | None = None  # (N, betas) the betas that are weights
    blend_indices: np.ndarray | None = None  # (N, 4) the last beta's bytes, in memory order
    positions2: np.ndarray | None = None  # (N, 4) x, y, z, 1 of POSITION usage index 1 (tweening)
    normals2: np.ndarray | None = None  # (N, 3) NORMAL usage index 1 (tweening)


@dataclass
class VertexOutput:
    """What the vertex stage hands to clipping and rasterisation, per vertex."""

    clip: np.ndarray  # (N, 4) clip-space x, y, z, w (for XYZRHW: built so that the viewport maps back)
    color0: np.ndarray  # (N, 4) lit (or passed-through) diffuse, clamped
    color1: np.ndarray  # (N, 4) lit (or passed-through) specular, clamped
    fog: np.ndarray | None  # (N,) per-vertex fog factor, unclamped (the pixel stage clamps), or None
    view_positions: np.ndarray | None  # (N, 3), for per-pixel lighting and table fog from w
    normals: np.ndarray | None  # (N, 3) view space, for per-pixel lighting
    vertex_diffuse: np.ndarray  # (N, 4) the unlit vertex colours, for per-pixel lighting
    vertex_specular: np.ndarray  # (N, 4)
    texcoord_sets: dict[int, np.ndarray] = field(default_factory=dict)  # the sets the stages read
    object_normals: np.ndarray | None = None  # (N, 3) as decoded, for generated coordinates
    texcoords: np.ndarray | None = None  # (N, 4 S) the S sampling stages' coordinates (primitives fills it)
    clip_distances: np.ndarray | None = None  # (N, P) to the key's user clip planes, inside where >= 0
    point_sizes: np.ndarray | None = None  # (N,) the points' sizes in pixels, where the key computes them


@dataclass
class LightShare:
    """One light's part in the lighting of N points, as ``light_vertices`` evaluates it."""

    slot: int  # position among the draw's lights: directional ones, then point, then spot
    type: int  # D3DLIGHTTYPE
    distance: np.ndarray | None  # (N,) to the light; None for a directional light
    attenuation: np.ndarray  # (N,) 1 / (a0 + a1 d + a2 d^2), 0 beyond Range; 1 for a directional light
    spot: np.ndarray | None  # (N,) the spot factor, None for other lights
    ambient_light: np.ndarray  # (N, 3) La * attenuation * spot
    n_dot_l: np.ndarray | None = None  # (N,) unclamped; None without a normal
    diffuse_light: np.ndarray | None = None  # (N, 3) Ld * max(N.L, 0) * attenuation * spot
    half: np.ndarray | None = None  # (N, 3); None without specular lighting
    n_dot_h: np.ndarray | None = None  # (N,)
    specular_light: np.ndarray | None = None  # (N, 3) Ls * (N.H)^Power * attenuation * spot, gated
    # The light's terms of colour0 (ambient, diffuse) and colour1 (specular), material colours applied.
    ambient: np.ndarray | None = None
    diffuse: np.ndarray | None = None
    specular: np.ndarray | None = None


@dataclass
class MaterialColors:
    """The (N, 4) material colours of N points: the material's or a vertex colour (D3DMATERIALCOLORSOURCE)."""

    emissive: np.ndarray
    ambient: np.ndarray
    diffuse: np.ndarray
    specular: np.ndarray


@dataclass
class LightingBreakdown:
    """Filled by ``light_vertices`` when given one: colour0's rgb is the clamped sum of ``emissive``,
    ``global_ambient`` and every light's ``ambient`` and ``diffuse``; colour1's that of the ``specular``
    terms. Terms left out by ``key.lighting_terms`` are zero."""

    lights: list[LightShare] = field(default_factory=list)
    emissive: np.ndarray | None = None  # (N, 3)
    global_ambient: np.ndarray | None = None  # (N, 3) ambient colour * Ga

    def _finish(self, terms: LightingTerm, global_ambient: np.ndarray, colors: MaterialColors) -> None:
        """Applies the material colours to the shares (already in ``lights``)."""
        zero = np.zeros((colors.emissive.shape[0], 3))
        self.emissive = colors.emissive[:, :3] if LightingTerm.EMISSIVE in terms else zero
        ambient_on = LightingTerm.AMBIENT in terms
        self.global_ambient = colors.ambient[:, :3] * global_ambient[None, :3] if ambient_on else zero
        for share in self.lights:
            share.ambient = colors.ambient[:, :3] * share.ambient_light if ambient_on else zero
            share.diffuse = zero
            if share.diffuse_light is not None and LightingTerm.DIFFUSE in terms:
                share.diffuse = colors.diffuse[:, :3] * share.diffuse_light
            share.specular = zero
            if share.specular_light is not None and LightingTerm.SPECULAR in terms:
                share.specular = colors.specular[:, :3] * share.specular_light


_T = D3DDECLTYPE
# D3DDECLTYPE -> (numpy type of each stored value, stored values, divisor of a normalised type)
_PLAIN_TYPES: dict[int, tuple[str, int, float]] = {
    _T.D3DDECLTYPE_FLOAT1: ("<f4", 1, 1.0),
    _T.D3DDECLTYPE_FLOAT2: ("<f4", 2, 1.0),
    _T.D3DDECLTYPE_FLOAT3: ("<f4", 3, 1.0),
    _T.D3DDECLTYPE_FLOAT4: ("<f4", 4, 1.0),
    _T.D3DDECLTYPE_UBYTE4: ("u1", 4, 1.0),
    _T.D3DDECLTYPE_SHORT2: ("<i2", 2, 1.0),
    _T.D3DDECLTYPE_SHORT4: ("<i2", 4, 1.0),
    _T.D3DDECLTYPE_UBYTE4N: ("u1", 4, 255.0),
    _T.D3DDECLTYPE_SHORT2N: ("<i2", 2, 32767.0),
    _T.D3DDECLTYPE_SHORT4N: ("<i2", 4, 32767.0),
    _T.D3DDECLTYPE_USHORT2N: ("<u2", 2, 65535.0),
    _T.D3DDECLTYPE_USHORT4N: ("<u2", 4, 65535.0),
    _T.D3DDECLTYPE_FLOAT16_2: ("<f2", 2, 1.0),
    _T.D3DDECLTYPE_FLOAT16_4: ("<f2", 4, 1.0),
}


def decode_element(rows: np.ndarray, element: VertexElement) -> np.ndarray:
    """(N, 4) float64 values of ``element`` in the (N, bytes) vertex ``rows`` of its stream, expanded as
    D3D9 expands each D3DDECLTYPE: missing y and z read 0, a missing w 1."""
    # D3D9: D3DDECLTYPE reference page (expansions to (x, 0, 0, 1) and the normalisations); D3DCOLOR reads
    # as (R, G, B, A) from its bytes B, G, R, A in every usage, UBYTE4N as its bytes in order (oracle
    # vertex_input_probe color_*, texcoord_d3dcolor, texcoord_ubyte4n).
    count = rows.shape[0]
    raw = np.ascontiguousarray(rows[:, element.offset : element.offset + element.size])
    out = np.zeros((count, 4))
    out[:, 3] = 1.0
    if element.type == _T.D3DDECLTYPE_D3DCOLOR:
        out[:] = raw[:, [2, 1, 0, 3]].astype(np.float64) / 255.0
    elif element.type in (_T.D3DDECLTYPE_UDEC3, _T.D3DDECLTYPE_DEC3N):
        word = raw.view("<u4").reshape(count).astype(np.int64)
        fields = np.stack([(word >> shift) & 0x3FF for shift in (0, 10, 20)], axis=1)
        if element.type == _T.D3DDECLTYPE_DEC3N:
            signed = np.where(fields >= 512, fields - 1024, fields)
            out[:, :3] = np.maximum(signed / 511.0, -1.0)
        else:
            out[:, :3] = fields
    else:
        dtype, n, divisor = _PLAIN_TYPES[element.type]
        values = raw.view(dtype).reshape(count, n).astype(np.float64)
        # D3D9: a signed normalised value of -32768 reads -1, as -32767 does (the D3DDECLTYPE page)
        out[:, :n] = np.maximum(values / divisor, -1.0) if divisor != 1.0 else values
    return out


def stream_rows(data: np.ndarray, stride: int, count: int, width: int) -> np.ndarray:
    """(count, width) bytes of the ``count`` vertices lying every ``stride`` bytes of ``data`` (bytes beyond
    its end read as zero)."""
    raw = np.asarray(data, dtype=np.uint8).reshape(-1)
    needed = (count - 1) * stride + width if count else 0
    if raw.size < needed:
        raw = np.concatenate([raw, np.zeros(needed - raw.size, dtype=np.uint8)])
    if count == 0 or width == 0:
        return np.zeros((count, width), dtype=np.uint8)
    return np.lib.stride_tricks.as_strided(raw, (count, width), (stride, 1), writeable=False)


def decode_vertices(
    layout: VertexLayout,
    data: np.ndarray,
    stride: int,
    count: int,
    sets: tuple[int, ...] = (),
    streams: Mapping[int, tuple[np.ndarray, int]] | None = None,
) -> VertexData:
    """Positions, normals and colours of ``count`` vertices of ``layout`` from raw bytes, and the
    texture coordinate ``sets`` named that the layout has. ``data`` and ``stride`` are stream 0's,
    ``streams`` the (bytes, stride) of the other streams the layout's elements read."""
    rows_of: dict[int, np.ndarray] = {}
    for stream in layout.streams:
        if stream == 0:
            source, step = data, stride
        elif streams is not None and stream in streams:
            source, step = streams[stream]
        else:
            source, step = np.zeros(0, np.uint8), 0
        rows_of[stream] = stream_rows(source, step, count, layout.extent(stream))

    def value(name: str) -> np.ndarray | None:
        element = layout.element(name)
        return None if element is None else decode_element(rows_of[element.stream], element)

    positions = np.zeros((count, 4), dtype=np.float64)
    positions[:, 3] = 1.0
    position = value("position")
    if position is not None and layout.position_kind is PositionKind.XYZRHW:
        positions[:] = position
    elif position is not None:
        # D3D9: the W of an XYZW position is ignored, the input is taken as (x, y, z, 1) (Windows drivers,
        # the oracle README's known Wine difference).
        positions[:, :3] = position[:, :3]
    normals = value("normal")
    positions2, normals2 = value("position2"), value("normal2")
    if positions2 is not None:
        positions2[:, 3] = 1.0
    texcoords: dict[int, np.ndarray] = {}
    for i in sets:
        coords = value(f"tex{i}")
        if coords is not None:
            texcoords[i] = coords[:, : layout.texcoords[i][1]]
    psize, weights = value("psize"), value("blend")
    indices = layout.element("blend_indices")
    return VertexData(
        positions=positions,
        normals=None if normals is None else normals[:, :3],
        diffuse=value("diffuse"),
        specular=value("specular"),
        texcoords=texcoords,
        psize=None if psize is None else psize[:, 0],
        blend_weights=None if weights is None else weights[:, : layout.element("blend").components],
        # the bytes of the last beta in memory order (the key says how they map to indices)
        blend_indices=None
        if indices is None
        else np.ascontiguousarray(rows_of[indices.stream][:, indices.offset : indices.offset + 4]).astype(
            np.int64
        ),
        positions2=positions2,
        normals2=None if normals2 is None else normals2[:, :3],
    )


def tweened(key: ShaderKey, constants: FFConstants, decoded: VertexData) -> VertexData:
    """``decoded`` with its position (and normal) blended with the second ones as D3DVBF_TWEENING blends
    them (where the key says)."""
    # D3D9: POSITION = POSITION1 (1 - TWEENFACTOR) + POSITION2 TWEENFACTOR, the same for normals, before
    # the transforms, lighting and clipping ("Vertex Tweening" page)
    t = constants.tween_factor
    positions, normals = decoded.positions, decoded.normals
    if key.tweening and decoded.positions2 is not None:
        positions = decoded.positions * (1.0 - t) + decoded.positions2 * t
        positions[:, 3] = 1.0
    if key.tween_normals and normals is not None and decoded.normals2 is not None:
        normals = normals * (1.0 - t) + decoded.normals2 * t
    return dataclasses.replace(decoded, positions=positions, normals=normals)


# D3DCOLOR indices: colour component i is memory byte 2, 1, 0, 3
_INDEX_BYTES = {BlendIndices.UBYTE4: [0, 1, 2, 3], BlendIndices.D3DCOLOR: [2, 1, 0, 3]}


def blended(
    key: ShaderKey, constants: FFConstants, decoded: VertexData
) -> tuple[np.ndarray, np.ndarray | None]:
    """(N, 4) view-space positions and (N, 3) view-space normals (None without) of vertex blending."""
    # D3D9: sum_i w_i (P W_i V), the last weight 1 - the sum of the others; normals by the inverse-
    # transpose of each W_i V (D3D9 "Geometry Blending", "Indexed Vertex Blending"; oracle probe of
    # 1WEIGHTS, 2WEIGHTS and 3WEIGHTS)
    count = decoded.positions.shape[0]
    weights = np.zeros((count, key.blend_matrices))
    given = decoded.blend_weights if decoded.blend_weights is not None else np.zeros((count, 0))
    weights[:, : key.blend_weights] = given[:, : key.blend_weights]
    weights[:, key.blend_weights :] = 0.0
    weights[:, key.blend_matrices - 1] = 1.0 - weights[:, : key.blend_matrices - 1].sum(axis=1)
    if key.blend_indices and decoded.blend_indices is not None:
        order = _INDEX_BYTES[BlendIndices(key.blend_indices)]
        indices = decoded.blend_indices[:, order][:, : key.blend_matrices]
    else:
        indices = np.broadcast_to(np.arange(key.blend_matrices), (count, key.blend_matrices))
    view = np.einsum("nk,nj,nkji->ni", weights, decoded.positions, constants.blend_world_view[indices])
    normals = None
    if key.has_normal and decoded.normals is not None:
        matrices = constants.blend_normal_matrices[indices]
        normals = np.einsum("nk,nj,nkji->ni", weights, decoded.normals, matrices)
    return view, normals


def point_sizes(key: ShaderKey, constants: FFConstants, decoded: VertexData,
                view_pos: np.ndarray | None) -> np.ndarray | None:
    """(N,) point sizes in pixels where the key computes them (PSIZE, POINTSCALEENABLE), else None."""
    if not key.writes_point_size:
        return None
    count = decoded.positions.shape[0]
    given = decoded.psize if key.point_size_input else None
    size = given if given is not None else np.full(count, constants.point_size)
    if key.point_scale and view_pos is not None:
        # D3D9: S = Vh * Si * sqrt(1 / (A + B De + C De^2)), De the eye distance in view space
        # ("Point Sprites" page; oracle scene points, dumps scale_*)
        a, b, c = constants.point_scale
        distance = np.sqrt(np.einsum("ij,ij->i", view_pos, view_pos))
        with np.errstate(divide="ignore", invalid="ignore"):
            size = constants.viewport[3] * size * np.sqrt(1.0 / (a + b * distance + c * distance * distance))
    # D3D9: S = max(Pmin, min(Pmax, S)) ("Point Sprites" page)
    return np.maximum(constants.point_size_min, np.minimum(constants.point_size_max, size))


def safe_normalize_rows(v: np.ndarray) -> np.ndarray:
    """Each row divided by its length; a zero row, or one with NaN or Inf, becomes zero (no NaN)."""
    with np.errstate(invalid="ignore", over="ignore"):
        length = np.sqrt(np.einsum("...i,...i->...", v, v))
        usable = (length > 0) & np.isfinite(length)
        scale = np.divide(1.0, length, out=np.zeros_like(length), where=usable)
        return np.where(usable[..., None], v * scale[..., None], 0.0)


def saturate(values: np.ndarray) -> np.ndarray:
    """Colours or fog factors clamped to [0, 1], NaN to 0."""
    # D3D9: a NaN colour saturates to 0: a NaN normal darkens its vertex and the triangles blend from
    # it (oracle scene stability_nonfinite, dump nan_normal); the GL backend's saturate() does the same.
    return np.where(np.isnan(values), 0.0, np.clip(values, 0.0, 1.0))


def _unclamped(values: np.ndarray) -> np.ndarray:
    return values


Clamp = Callable[[np.ndarray], np.ndarray]


def finite32(values: np.ndarray) -> np.ndarray:
    """Values kept within the float32 range, as the GLSL's finite() keeps each light term."""
    return np.clip(values, -FLT_MAX, FLT_MAX)


def view_positions(constants: FFConstants, positions: np.ndarray) -> np.ndarray:
    """(N, 3) view-space positions of (N, 4) object-space ones, divided by their w."""
    v = positions @ constants.world_view
    w = np.where(v[:, 3] != 0.0, v[:, 3], 1.0)
    return v[:, :3] / w[:, None]


def view_normals(key: ShaderKey, constants: FFConstants, normals: np.ndarray) -> np.ndarray:
    """(N, 3) object-space normals to view space by the inverse-transpose, normalised if the key says."""
    # D3D9: normals go by the inverse-transpose of World*View (un-inverted when singular, see
    # ffp.constants.normal_matrix) and are used unnormalised unless NORMALIZENORMALS (D3DRS_NORMALIZENORMALS).
    n = normals @ constants.normal_matrix
    return safe_normalize_rows(n) if key.normalize_normals else n


def pretransformed_clip(constants: FFConstants, positions: np.ndarray) -> np.ndarray:
    """Clip coordinates whose viewport mapping gives back the XYZRHW screen position."""
    x0, y0, width, height = constants.viewport
    rhw = positions[:, 3]
    # D3D9: an RHW of 0 is taken as 1 (wined3d, DXVK and Gallium Nine all guard it the same way).
    w = np.where(rhw != 0.0, 1.0 / np.where(rhw != 0.0, rhw, 1.0), 1.0)
    clip = np.empty_like(positions)
    clip[:, 0] = ((positions[:, 0] - x0) * 2.0 / width - 1.0) * w
    clip[:, 1] = (1.0 - (positions[:, 1] - y0) * 2.0 / height) * w
    clip[:, 2] = positions[:, 2] * w
    clip[:, 3] = w
    return clip


def _material_color(
    source: Source, material: np.ndarray, diffuse: np.ndarray, specular: np.ndarray
) -> np.ndarray:
    if source is Source.COLOR1:
        return diffuse
    if source is Source.COLOR2:
        return specular
    return np.broadcast_to(material, diffuse.shape)


def material_colors(
    key: ShaderKey, constants: FFConstants, diffuse: np.ndarray, specular: np.ndarray
) -> MaterialColors:
    """The material colours of points with the (N, 4) vertex colours ``diffuse`` and ``specular``."""
    return MaterialColors(
        emissive=_material_color(key.emissive_source, constants.material_emissive, diffuse, specular),
        ambient=_material_color(key.ambient_source, constants.material_ambient, diffuse, specular),
        diffuse=_material_color(key.diffuse_source, constants.material_diffuse, diffuse, specular),
        specular=_material_color(key.specular_source, constants.material_specular, diffuse, specular),
    )


def lights_in_order(constants: FFConstants) -> list[LightConstants]:
    """The draw's lights by group in the order of ffp.key.LIGHT_GROUPS; a light's slot is its place here."""
    return [light for group, _ in LIGHT_GROUPS for light in getattr(constants, group)]


def eye_directions(key: ShaderKey, view_positions: np.ndarray) -> np.ndarray:
    """(N, 3) unit vectors from the points towards the eye, for the specular half vector."""
    if key.local_viewer:
        return -safe_normalize_rows(view_positions)
    # D3D9: without LOCALVIEWER the eye direction is (0, 0, -1) in view space (Wine's Windows-verified
    # test_specular_lighting; the MS page's (0, 0, 1) is a sign typo).
    return np.broadcast_to(np.array([0.0, 0.0, -1.0]), view_positions.shape)


def light_directions(
    light: LightConstants, view_positions: np.ndarray
) -> tuple[np.ndarray, np.ndarray | None]:
    """(N, 3) unit vectors from the points towards ``light``, and their (N,) distances (None when
    the light is directional)."""
    if light.type == D3DLIGHT_DIRECTIONAL:
        return np.broadcast_to(light.direction_to_light, view_positions.shape), None
    vector = light.position[None, :] - view_positions
    return safe_normalize_rows(vector), np.sqrt(np.einsum("ij,ij->i", vector, vector))


def _pow(base: np.ndarray, exponent: float) -> np.ndarray:
    """base ** exponent, NaN for a NaN exponent even where the base is 1 (GLSL's pow is exp2(y log2 x))."""
    return np.power(base, exponent) if not np.isnan(exponent) else np.full_like(base, np.nan)


def _attenuation(light: LightConstants, distance: np.ndarray) -> np.ndarray:
    a0, a1, a2 = light.attenuation
    denominator = a0 + a1 * distance + a2 * distance * distance
    with np.errstate(divide="ignore"):
        # D3D9: 1 / 0 is kept finite (DXVK min(att, FLT_MAX)); Windows never produces inf or NaN here.
        att = np.minimum(1.0 / denominator, FLT_MAX)
    # D3D9: a light reaches what lies within Range, d == Range included (wined3d `d <= range`; Wine's
    # point_range test "fails with a manhattan distance", so d is Euclidean).
    return np.where(distance <= light.range, att, 0.0)


def _spot_factor(light: LightConstants, to_light: np.ndarray) -> np.ndarray:
    rho = -np.einsum("ij,j->i", to_light, light.spot_direction)
    inner, outer = light.cos_half_theta, light.cos_half_phi
    span = inner - outer
    ramp = np.divide(rho - outer, span, out=np.ones_like(rho), where=span != 0.0)
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        powered = np.minimum(_pow(np.clip(ramp, 0.0, None), light.falloff), FLT_MAX)
    # D3D9: 1 inside cos(Theta/2), else 0 at or outside cos(Phi/2), else the Falloff power of the linear
    # ramp between (D3D9 "Attenuation and Spotlight Factor"). The inner test comes first, so a Theta
    # wider than Phi lights its whole inner cone (oracle scene light_spot, dump theta_gt_phi).
    return np.where(rho > inner, 1.0, np.where(rho <= outer, 0.0, powered))


@dataclass
class _Surface:
    """What every light's terms need of the N points lit."""

    positions: np.ndarray  # (N, 3) view space
    normals: np.ndarray  # (N, 3) view space, normalised when the key says
    to_eye: np.ndarray  # (N, 3)
    has_normal: bool
    lit_specular: bool  # SPECULARENABLE with a normal


def _specular_light(
    light: LightConstants, power: float, n_dot_l: np.ndarray, n_dot_h: np.ndarray, att: np.ndarray
) -> np.ndarray:
    """(N, 3) Ls * (N.H)^Power * attenuation * spot where the highlight is lit, else 0."""
    # D3D9: specular only where N.L > 0 and N.H > 0, N.H unclamped above; Power 0 gives 1 inside
    # that gate (Wine's test_specular_lighting point_side case and Power 0 table).
    gate = (n_dot_l > 0.0) & (n_dot_h > 0.0)
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        powered = _pow(np.where(gate, n_dot_h, 1.0), power)
    # the GL path keeps the power finite in float32 (N.H > 1 with unnormalised normals); so here
    powered = np.minimum(powered, FLT_MAX)
    highlight = np.minimum(np.where(gate, powered * att, 0.0), FLT_MAX)
    return finite32(light.specular[None, :3] * highlight[:, None])


def _light_share(constants: FFConstants, light: LightConstants, slot: int, surface: _Surface) -> LightShare:
    """One light's terms at the points: ambient always, diffuse with a normal, specular when lit."""
    to_light, distance = light_directions(light, surface.positions)
    attenuation = np.ones(to_light.shape[0]) if distance is None else _attenuation(light, distance)
    spot = _spot_factor(light, to_light) if light.type == D3DLIGHT_SPOT else None
    att = attenuation if spot is None else np.minimum(attenuation * spot, FLT_MAX)
    # D3D9: the light's ambient is attenuated and cut by the cone like its other colours
    # (D3D9 "Ambient Lighting": Ca*[Ga + sum(Atten_i*Spot_i*La_i)]).
    ambient_light = finite32(light.ambient[None, :3] * att[:, None])
    share = LightShare(slot, light.type, distance, attenuation, spot, ambient_light)
    if not surface.has_normal:
        return share  # D3D9: without a normal N.L is 0 in every lighting term
    share.n_dot_l = np.einsum("ij,ij->i", surface.normals, to_light)
    share.diffuse_light = finite32(
        light.diffuse[None, :3] * (np.clip(share.n_dot_l, 0.0, 1.0) * att)[:, None]
    )
    if surface.lit_specular:
        share.half = safe_normalize_rows(to_light + surface.to_eye)
        share.n_dot_h = np.einsum("ij,ij->i", surface.normals, share.half)
        share.specular_light = _specular_light(
            light, constants.material_power, share.n_dot_l, share.n_dot_h, att
        )
    return share


def _summed(terms: list[np.ndarray | None], n_points: int) -> np.ndarray:
    """(N, 3): the lights' terms added in slot order; a light without the term adds nothing."""
    total = np.zeros((n_points, 3))
    for term in terms:
        if term is not None:
            total += term
    return total


def _color0(
    key: ShaderKey, constants: FFConstants, colors: MaterialColors, shares: list[LightShare], clamp: Clamp
) -> np.ndarray:
    """Emissive + ambient * (Ga + the lights' ambient) + diffuse * the lights' diffuse, then clamped."""
    n_points = colors.diffuse.shape[0]
    ambient_sum = _summed([share.ambient_light for share in shares], n_points)
    diffuse_sum = _summed([share.diffuse_light for share in shares], n_points)
    terms = key.lighting_terms
    lit = np.zeros((n_points, 3))
    if LightingTerm.EMISSIVE in terms:
        lit += colors.emissive[:, :3]
    if LightingTerm.AMBIENT in terms:
        lit += finite32(colors.ambient[:, :3] * (constants.global_ambient[None, :3] + finite32(ambient_sum)))
    if LightingTerm.DIFFUSE in terms:
        lit += finite32(colors.diffuse[:, :3] * finite32(diffuse_sum))
    # D3D9: colours are clamped once, after all lights are summed (negative lights subtract); the alpha
    # is the diffuse colour's (D3D9 "Diffuse Lighting", "Light Properties").
    return clamp(np.concatenate([lit, colors.diffuse[:, 3:4]], axis=1))


def _color1(
    key: ShaderKey, colors: MaterialColors, shares: list[LightShare], lit_specular: bool, clamp: Clamp
) -> np.ndarray:
    """Specular * the lights' specular, then clamped; zero without specular lighting."""
    n_points = colors.specular.shape[0]
    if not lit_specular:
        # D3D9: lit vertices without specular lighting (SPECULARENABLE FALSE, or no normal or light) add
        # no specular colour (oracle scene no_normal, dump no_lights_specular).
        return np.zeros((n_points, 4))
    specular_sum = _summed([share.specular_light for share in shares], n_points)
    scale = specular_sum if LightingTerm.SPECULAR in key.lighting_terms else np.zeros_like(specular_sum)
    return clamp(np.concatenate([colors.specular[:, :3] * finite32(scale), colors.specular[:, 3:4]], axis=1))


def light_vertices(
    key: ShaderKey,
    constants: FFConstants,
    view_positions: np.ndarray,
    normals: np.ndarray,
    diffuse: np.ndarray,
    specular: np.ndarray,
    breakdown: LightingBreakdown | None = None,
    saturate_outputs: bool = True,
) -> tuple[np.ndarray, np.ndarray]:
    """D3D9 fixed-function lighting of N points in float64.

    ``view_positions`` (N, 3) and ``normals`` (N, 3) are in view space (normals as transformed; they
    are normalised here when ``key.normalize_normals``), ``diffuse`` and ``specular`` (N, 4) the vertex
    colours RGBA (white and zero where the vertex has none). Returns ``color0`` and ``color1``, (N, 4)
    each, clamped to [0, 1]. ``key.lighting`` must be true. A ``breakdown`` given is filled with each
    light's share (d3d9emu.lab.explain shows it). ``saturate_outputs=False`` (for tools) skips the clamp.
    """
    clamp = saturate if saturate_outputs else _unclamped
    surface = _Surface(
        positions=view_positions,
        normals=safe_normalize_rows(normals) if key.normalize_normals else normals,
        to_eye=eye_directions(key, view_positions),
        has_normal=key.has_normal,
        lit_specular=key.specular and key.has_normal,
    )
    lights = lights_in_order(constants)
    shares = [_light_share(constants, light, slot, surface) for slot, light in enumerate(lights)]
    colors = material_colors(key, constants, diffuse, specular)
    color0 = _color0(key, constants, colors, shares, clamp)
    color1 = _color1(key, colors, shares, surface.lit_specular, clamp)
    if breakdown is not None:
        breakdown.lights.extend(shares)
        breakdown._finish(key.lighting_terms, constants.global_ambient, colors)
    return color0, color1


def fog_from_distance(
    key: ShaderKey, constants: FFConstants, distance: np.ndarray, saturate_outputs: bool = True
) -> np.ndarray:
    """The fog factor (1 unfogged, 0 fogged) of ``key.fog_mode`` at ``distance``, clamped to [0, 1]."""
    if key.fog_mode is Fog.LINEAR:
        span = constants.fog_end - constants.fog_start
        # The FOGSTART == FOGEND rule below is the reference's own copy, independent of the GLSL on purpose.
        if span != 0.0:
            factor = (constants.fog_end - distance) / span
        elif key.fog_source in (FogSource.VERTEX_DEPTH, FogSource.VERTEX_RANGE):
            # D3D9: vertex fog with FOGSTART == FOGEND fogs everything (oracle scene fog_start_equals_end,
            # dump vertex; wined3d's get_fog_start_end comment says the same).
            factor = np.zeros_like(distance)
        else:
            # D3D9: table fog with FOGSTART == FOGEND fogs what lies at or beyond start and nothing
            # nearer (oracle scene fog_start_equals_end, dump table).
            factor = np.where(distance < constants.fog_start, 1.0, 0.0)
    else:
        with np.errstate(over="ignore", invalid="ignore"):  # density 1e30: exp(-inf) = 0, as in float32
            exponent = constants.fog_density * distance
            factor = np.exp(-exponent) if key.fog_mode is Fog.EXP else np.exp(-(exponent**2))
    return saturate(factor) if saturate_outputs else factor


def vertex_fog(
    key: ShaderKey,
    constants: FFConstants,
    view_pos: np.ndarray | None,
    vertex_specular: np.ndarray,
    saturate_outputs: bool = True,
) -> np.ndarray | None:
    """(N,) per-vertex fog factors, or None when fog is off or evaluated per pixel (table fog).

    ``vertex_specular`` is the (N, 4) specular colour of the vertex data (zero where it has none). The
    factors of vertex fog are not clamped, whatever ``saturate_outputs`` says: the pixel stage clamps
    them after interpolation.
    """
    source = key.fog_source
    if source is FogSource.SPECULAR_ALPHA:
        # D3D9: with both fog modes NONE (or pretransformed vertices) the fog factor is the alpha of the
        # vertex's own specular colour, 0 without one, whatever lighting computes (D3D9 "Light
        # Properties"; oracle scene fog_specular_alpha, dump lit_material_specular_alpha).
        alpha = vertex_specular[:, 3]
        return saturate(alpha) if saturate_outputs else alpha
    if source is FogSource.VERTEX_DEPTH and view_pos is not None:
        distance = np.abs(view_pos[:, 2])
    elif source is FogSource.VERTEX_RANGE and view_pos is not None:
        distance = np.sqrt(np.einsum("ij,ij->i", view_pos, view_pos))
    else:
        return None
    # D3D9: the runtime evaluates vertex fog per vertex (EXP and EXP2 too) and hands the factor on
    # unclamped; the driver clamps it per pixel after interpolation (Windows driver documentation,
    # "Clamping fog intensity per pixel"; visual.c test_fog_interpolation: EXP vertex fog halfway
    # between factors 1 and exp(-5) is their mean). Linear fog across FOGSTART or FOGEND therefore
    # keeps its slope up to the crossing. The factor is kept within the float32 range (so 0 * huge is
    # 0 when interpolated, as in the GLSL); a NaN stays NaN and fogs fully per pixel.
    factor = fog_from_distance(key, constants, distance, saturate_outputs=False)
    return np.where(np.isnan(factor), factor, finite32(factor))


def process_vertices(
    key: ShaderKey,
    constants: FFConstants,
    layout: VertexLayout,
    data: np.ndarray,
    stride: int,
    count: int,
    saturate_outputs: bool = True,
    streams: Mapping[int, tuple[np.ndarray, int]] | None = None,
) -> VertexOutput:
    """Runs the whole vertex stage on the first ``count`` vertices of ``data`` (stream 0's bytes, with
    ``streams`` the (bytes, stride) of the other streams a declared layout reads).

    ``saturate_outputs=False`` (for tools, never for drawing) leaves colours and fog factors unclamped.
    """
    sets = tuple(sorted({s.texcoord.index for s in key.stages if s.texcoord is not None}))
    decoded = decode_vertices(layout, data, stride, count, sets, streams)
    if key.tweening or key.tween_normals:
        decoded = tweened(key, constants, decoded)
    vertex_diffuse = decoded.diffuse if decoded.diffuse is not None else np.ones((count, 4))
    vertex_specular = decoded.specular if decoded.specular is not None else np.zeros((count, 4))
    if not key.has_specular:
        vertex_specular = np.zeros((count, 4))
    view_pos: np.ndarray | None = None
    normals: np.ndarray | None = None
    blended_normals: np.ndarray | None = None
    clip_distances: np.ndarray | None = None
    if key.transformed:
        clip = pretransformed_clip(constants, decoded.positions)
    elif key.blend_matrices:
        view4, blended_normals = blended(key, constants, decoded)
        clip = view4 @ constants.projection
        w = np.where(view4[:, 3] != 0.0, view4[:, 3], 1.0)
        view_pos = view4[:, :3] / w[:, None]
    else:
        # D3D9: row vectors, v * World * View * Projection, composed in float64 (D3D9 "Transforms").
        clip = decoded.positions @ constants.world_view_projection
        view4 = decoded.positions @ constants.world_view
        view_pos = view_positions(constants, decoded.positions)
    if key.clip_planes:
        # D3D9: a vertex is inside a user clip plane where (x, y, z, w) . plane >= 0 (SetClipPlane page)
        clip_distances = view4 @ constants.clip_planes.T
    if key.lighting:
        assert view_pos is not None
        if blended_normals is not None:
            normals = safe_normalize_rows(blended_normals) if key.normalize_normals else blended_normals
        elif key.has_normal and decoded.normals is not None:
            normals = view_normals(key, constants, decoded.normals)
        else:
            normals = np.zeros((count, 3))
        color0, color1 = light_vertices(
            key, constants, view_pos, normals, vertex_diffuse, vertex_specular, None, saturate_outputs
        )
    else:
        color0, color1 = vertex_diffuse, vertex_specular
    return VertexOutput(
        clip=clip,
        color0=color0,
        color1=color1,
        fog=vertex_fog(key, constants, view_pos, vertex_specular, saturate_outputs),
        view_positions=view_pos,
        normals=normals,
        vertex_diffuse=vertex_diffuse,
        vertex_specular=vertex_specular,
        texcoord_sets=decoded.texcoords,
        object_normals=decoded.normals,
        clip_distances=clip_distances,
        point_sizes=point_sizes(key, constants, decoded, view_pos),
    )
