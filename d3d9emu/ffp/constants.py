"""Constants prepared once on the CPU in float64, shared by the GL and the reference backends.

Lights are moved into view space here, spot cones turned into cosines, colours decoded and the
matrices composed, so that both backends start from the same numbers and differ only in equations.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .. import constants as d3d
from ..state import DeviceState, Feeds, decode_color
from ..structs import D3DCOLORVALUE, D3DLIGHT9, D3DMATERIAL9
from .key import LIGHT_GROUPS, ShaderKey

MAX_POINT_SIZE = 255.0
"""D3DCAPS9.MaxPointSize of the emulated device: the largest point GL draws (llvmpipe: 255); ffp.drawcall
clamps with it too."""

FLT_MAX = float(np.finfo(np.float32).max)


def _rgba(c: D3DCOLORVALUE) -> np.ndarray:
    return np.array([c.r, c.g, c.b, c.a], dtype=np.float64)


def safe_normalize(v: np.ndarray) -> np.ndarray:
    """``v / |v|``, and 0 for a zero (or non-finite-length) vector instead of NaN."""
    length = float(np.sqrt(np.dot(v, v)))
    if length == 0.0 or not np.isfinite(length):
        return np.zeros_like(v)
    return v / length


def normal_matrix(world_view: np.ndarray) -> np.ndarray:
    """The 3x3 that takes object-space normals (row vectors) to view space: inverse-transpose of WV."""
    return normal_matrices(world_view[None])[0]


def _cofactor_factors() -> np.ndarray:
    """Where, in a row-major 3x3, the four factors of each cofactor lie: cofactor (r, c) is
    u[r+1][c+1] u[r+2][c+2] - u[r+1][c+2] u[r+2][c+1], indices modulo 3."""
    plus_one, plus_two = (1, 2, 0), (2, 0, 1)
    pairs = ((plus_one, plus_one), (plus_two, plus_two), (plus_one, plus_two), (plus_two, plus_one))
    return np.array(
        [[3 * rows[r] + columns[c] for r in range(3) for c in range(3)] for rows, columns in pairs]
    )


_COFACTOR_FACTORS = _cofactor_factors()


def normal_matrices(world_views: np.ndarray) -> np.ndarray:
    """``normal_matrix`` of each of (N, 4, 4) world*view matrices, as (N, 3, 3)."""
    count = len(world_views)
    upper = world_views[:, :3, :3]
    flat = upper.reshape(count, 9)
    # the inverse-transpose is the cofactor matrix over the determinant
    factors = flat[:, _COFACTOR_FACTORS]
    with np.errstate(all="ignore"):
        cofactors = factors[:, 0] * factors[:, 1] - factors[:, 2] * factors[:, 3]
        terms = flat[:, :3] * cofactors[:, :3]
        det = terms[:, 0] + terms[:, 1] + terms[:, 2]
        result = (cofactors / det[:, None]).reshape(count, 3, 3)
    # D3D9: a singular world*view is used un-inverted for normals (Wine's tests of Windows;
    # wined3d and Gallium Nine do the same).
    singular = (det == 0.0) | ~np.isfinite(det)
    if singular.any():
        result[singular] = upper[singular]
    non_affine = world_views[:, :3, 3].any(axis=1) | (world_views[:, 3, 3] != 1.0)
    if non_affine.any():
        for index in np.flatnonzero(non_affine):
            result[index] = _non_affine_normal_matrix(world_views[index])
    return result


def _non_affine_normal_matrix(world_view: np.ndarray) -> np.ndarray:
    # D3D9: a non-affine world*view transforms normals by the upper 3x3 of the inverse-transpose of
    # the whole 4x4 (visual.c lighting_test, "Lit quad with non-affine matrix": Windows draws black,
    # the normal's view-space xyz is 0); for an affine matrix that is the 3x3's inverse-transpose.
    det4 = float(np.linalg.det(world_view))
    if det4 != 0.0 and np.isfinite(det4):
        with np.errstate(all="ignore"):
            inverse = np.linalg.inv(world_view)
        if np.isfinite(inverse).all():
            return np.ascontiguousarray(inverse[:3, :3].T)
    return world_view[:3, :3].copy()


@dataclass
class LightConstants:
    """One light in view space, ready for the equations."""

    type: int
    diffuse: np.ndarray
    specular: np.ndarray
    ambient: np.ndarray
    position: np.ndarray  # view space (point, spot)
    direction_to_light: np.ndarray  # view space, unit (directional): -normalize(Direction)
    spot_direction: np.ndarray  # view space, unit (spot)
    range: float
    attenuation: np.ndarray  # (a0, a1, a2)
    falloff: float
    cos_half_theta: float
    cos_half_phi: float


@dataclass
class FFConstants:
    """All uniform data of a draw, in float64."""

    world_view: np.ndarray
    world_view_projection: np.ndarray
    projection: np.ndarray
    normal_matrix: np.ndarray
    viewport: np.ndarray  # X, Y, Width, Height
    depth_range: np.ndarray  # MinZ, MaxZ
    material_diffuse: np.ndarray
    material_ambient: np.ndarray
    material_specular: np.ndarray
    material_emissive: np.ndarray
    material_power: float
    global_ambient: np.ndarray
    fog_color: np.ndarray
    fog_start: float
    fog_end: float
    fog_density: float
    alpha_ref: float
    alpha_func: int
    # the texture part: TFACTOR, and per stage 0..7 D3DTSS_CONSTANT, the bump-mapping matrix, its
    # luminance scale and offset, and the D3DTS_TEXTUREn matrix
    texture_factor: np.ndarray = field(default_factory=lambda: np.ones(4))
    stage_constants: np.ndarray = field(default_factory=lambda: np.zeros((8, 4)))
    bump_env_matrices: np.ndarray = field(default_factory=lambda: np.zeros((8, 2, 2)))
    bump_env_lscale: np.ndarray = field(default_factory=lambda: np.zeros(8))
    bump_env_loffset: np.ndarray = field(default_factory=lambda: np.zeros(8))
    texture_matrices: np.ndarray = field(default_factory=lambda: np.broadcast_to(np.eye(4), (8, 4, 4)).copy())
    directional: list[LightConstants] = field(default_factory=list)
    point: list[LightConstants] = field(default_factory=list)
    spot: list[LightConstants] = field(default_factory=list)
    # user clip planes in view space, the key's enabled ones in plane order (a point is inside where
    # (x, y, z, w) . plane >= 0)
    clip_planes: np.ndarray = field(default_factory=lambda: np.zeros((0, 4)))
    # vertex blending: world*view and its normal matrix per blended matrix (per index 0..255 when
    # indexed)
    blend_world_view: np.ndarray = field(default_factory=lambda: np.zeros((0, 4, 4)))
    blend_normal_matrices: np.ndarray = field(default_factory=lambda: np.zeros((0, 3, 3)))
    # points: D3DRS_POINTSIZE, the clamp [POINTSIZE_MIN, min(POINTSIZE_MAX, MaxPointSize)], POINTSCALE_A/B/C
    point_size: float = 1.0
    point_size_min: float = 1.0
    point_size_max: float = 64.0
    point_scale: np.ndarray = field(default_factory=lambda: np.array([1.0, 0.0, 0.0]))
    tween_factor: float = 0.0  # D3DRS_TWEENFACTOR: D3DVBF_TWEENING's weight of the second position
    # The part objects these fields came from, in PARTS order (ConstantsCache): while a part is the
    # same object its fields are unchanged, which lets a backend skip them. Empty: unknown.
    parts: tuple[object, ...] = ()
    # Computed with other draws (``complete_pending``): the stacked arrays of the transform and material
    # fields, of which this draw's are row ``batch_index`` (a backend may pack them all at once).
    batch: ConstantsBatch | None = None
    batch_index: int = 0


PARTS = ("transforms", "viewport", "material", "rs", "lights", "textures")
PART_FIELDS = {
    "transforms": (
        "world_view",
        "world_view_projection",
        "projection",
        "normal_matrix",
        "clip_planes",
        "blend_world_view",
        "blend_normal_matrices",
    ),
    "viewport": ("viewport", "depth_range"),
    "material": (
        "material_diffuse",
        "material_ambient",
        "material_specular",
        "material_emissive",
        "material_power",
    ),
    "rs": (
        "global_ambient",
        "fog_color",
        "fog_start",
        "fog_end",
        "fog_density",
        "alpha_ref",
        "alpha_func",
        "point_size",
        "point_size_min",
        "point_size_max",
        "point_scale",
        "tween_factor",
    ),
    "lights": ("directional", "point", "spot"),
    "textures": (
        "texture_factor",
        "stage_constants",
        "bump_env_matrices",
        "bump_env_lscale",
        "bump_env_loffset",
        "texture_matrices",
    ),
}
PART_OF_FIELD = {name: index for index, part in enumerate(PARTS) for name in PART_FIELDS[part]}
BATCHED_PARTS = frozenset((PARTS.index("transforms"), PARTS.index("material")))
"""The parts ``complete_pending`` computes for many draws at once (ConstantsBatch.arrays)."""


def light_constants(light: D3DLIGHT9, view: np.ndarray) -> LightConstants:
    """A D3DLIGHT9 (world space) in view space, with its cone as cosines."""
    position = np.array([light.Position.x, light.Position.y, light.Position.z, 1.0]) @ view
    direction = safe_normalize(
        np.array([light.Direction.x, light.Direction.y, light.Direction.z]) @ view[:3, :3]
    )
    return LightConstants(
        type=light.Type,
        diffuse=_rgba(light.Diffuse),
        specular=_rgba(light.Specular),
        ambient=_rgba(light.Ambient),
        position=position[:3] / position[3] if position[3] != 0.0 else position[:3],
        direction_to_light=-direction,
        spot_direction=direction,
        range=float(light.Range),
        attenuation=np.array([light.Attenuation0, light.Attenuation1, light.Attenuation2], dtype=np.float64),
        falloff=float(light.Falloff),
        cos_half_theta=float(np.cos(light.Theta / 2.0)),
        cos_half_phi=float(np.cos(light.Phi / 2.0)),
    )


BLEND_MATRIX_INDICES = 256
"""D3DTS_WORLDMATRIX(0..255): the matrices indexed vertex blending picks from."""


def view_space_planes(planes: np.ndarray, view: np.ndarray) -> np.ndarray:
    """(P, 4) world-space planes as view-space ones: p_world . n == p_view . (V^-1 n)."""
    with np.errstate(all="ignore"):
        try:
            inverse = np.linalg.inv(view)
        except np.linalg.LinAlgError:
            inverse = np.linalg.pinv(view)
    return (inverse @ planes.T).T


def _transform_arrays(
    worlds: np.ndarray, views: np.ndarray, projections: np.ndarray, has_normal: bool
) -> dict[str, np.ndarray]:
    """The transform fields of N draws from their (N, 4, 4) world, view and projection matrices."""
    world_views = np.matmul(worlds, views)
    return {
        "world_view": world_views,
        "world_view_projection": np.matmul(world_views, projections),
        "projection": projections,
        "normal_matrix": (normal_matrices(world_views) if has_normal
                          else np.broadcast_to(np.eye(3), (len(worlds), 3, 3))),
    }


def _transform_part(state: DeviceState, key: ShaderKey) -> dict[str, Any]:
    view = state.transform(d3d.D3DTS_VIEW)
    projection = state.transform(d3d.D3DTS_PROJECTION)
    arrays = _transform_arrays(state.transform(d3d.D3DTS_WORLD)[None], view[None], projection[None],
                               key.has_normal)
    part: dict[str, Any] = {name: values[0] for name, values in arrays.items()}
    if key.clip_planes:
        enabled = [i for i in range(len(state.clip_planes)) if key.clip_planes >> i & 1]
        planes = np.array([state.clip_planes[i] for i in enabled], dtype=np.float64)
        # D3D9: the fixed-function pipeline's clip planes are in world space, applied with the view
        # matrix of the draw, not of the SetClipPlane (SetClipPlane page; oracle scene clip_planes,
        # dumps view, projection, world and set_under_other_view)
        part["clip_planes"] = view_space_planes(planes, view)
    if key.blend_matrices:
        count = BLEND_MATRIX_INDICES if key.blend_indices else key.blend_matrices
        matrices = np.array([state.transform(d3d.D3DTS_WORLD + i) @ view for i in range(count)])
        part["blend_world_view"] = matrices
        part["blend_normal_matrices"] = (
            np.array([normal_matrix(m) for m in matrices]) if key.has_normal else np.zeros((count, 3, 3))
        )
    return part


def _viewport_part(state: DeviceState) -> dict[str, Any]:
    vp = state.viewport
    return {
        "viewport": np.array([vp.X, vp.Y, vp.Width, vp.Height], dtype=np.float64),
        "depth_range": np.array([vp.MinZ, vp.MaxZ], dtype=np.float64),
    }


def _material_part(state: DeviceState) -> dict[str, Any]:
    return _material_arrays(np.array([_material_values(state.material)], dtype=np.float64), 0)


def _material_values(material: D3DMATERIAL9) -> list[float]:
    """Diffuse, Ambient, Specular, Emissive (RGBA each), then Power."""
    values = [v for c in (material.Diffuse, material.Ambient, material.Specular, material.Emissive)
              for v in (c.r, c.g, c.b, c.a)]
    values.append(material.Power)
    return values


def _material_arrays_stacked(rows: np.ndarray) -> dict[str, np.ndarray]:
    """The material fields of N draws, stacked, from (N, 17) ``_material_values`` rows."""
    return {
        "material_diffuse": rows[:, 0:4],
        "material_ambient": rows[:, 4:8],
        "material_specular": rows[:, 8:12],
        "material_emissive": rows[:, 12:16],
        "material_power": rows[:, 16],
    }


def _material_arrays(rows: np.ndarray, index: int) -> dict[str, Any]:
    """Material fields of row ``index`` of (N, 17) ``_material_values`` rows."""
    fields: dict[str, Any] = {name: values[index] for name, values in _material_arrays_stacked(rows).items()}
    fields["material_power"] = float(fields["material_power"])
    return fields


def _render_state_part(state: DeviceState) -> dict[str, Any]:
    rs = state.render_states
    return {
        "global_ambient": np.array(decode_color(rs[d3d.D3DRS_AMBIENT]), dtype=np.float64),
        "fog_color": np.array(decode_color(rs[d3d.D3DRS_FOGCOLOR]), dtype=np.float64),
        "fog_start": state.rs_float(d3d.D3DRS_FOGSTART),
        "fog_end": state.rs_float(d3d.D3DRS_FOGEND),
        "fog_density": state.rs_float(d3d.D3DRS_FOGDENSITY),
        "alpha_ref": (rs[d3d.D3DRS_ALPHAREF] & 0xFF) / 255.0,
        "alpha_func": rs[d3d.D3DRS_ALPHAFUNC],
        "point_size": state.rs_float(d3d.D3DRS_POINTSIZE),
        "point_size_min": state.rs_float(d3d.D3DRS_POINTSIZE_MIN),
        # D3D9: the largest size is the smaller of D3DRS_POINTSIZE_MAX and D3DCAPS9.MaxPointSize
        # ("Point Sprites" page)
        "point_size_max": min(state.rs_float(d3d.D3DRS_POINTSIZE_MAX), MAX_POINT_SIZE),
        "point_scale": np.array(
            [state.rs_float(d3d.D3DRS_POINTSCALE_A), state.rs_float(d3d.D3DRS_POINTSCALE_B),
             state.rs_float(d3d.D3DRS_POINTSCALE_C)]
        ),
        "tween_factor": state.rs_float(d3d.D3DRS_TWEENFACTOR),
    }


def _light_part(state: DeviceState, lighting: bool) -> dict[str, Any]:
    by_type: dict[int, list[LightConstants]] = {light_type: [] for _, light_type in LIGHT_GROUPS}
    if lighting:
        view = state.transform(d3d.D3DTS_VIEW)
        for _, light in state.active_lights():
            by_type[light.Type].append(light_constants(light, view))
    return {group: by_type[light_type] for group, light_type in LIGHT_GROUPS}


def _texture_part(state: DeviceState) -> dict[str, Any]:
    stages = range(8)
    tss = state.texture_stage_states
    return {
        "texture_factor": np.array(
            decode_color(state.render_states[d3d.D3DRS_TEXTUREFACTOR]), dtype=np.float64
        ),
        "stage_constants": np.array(
            [decode_color(tss[i][d3d.D3DTSS_CONSTANT]) for i in stages], dtype=np.float64
        ),
        "bump_env_matrices": np.array(
            [
                [
                    [
                        state.tss_float(i, d3d.D3DTSS_BUMPENVMAT00),
                        state.tss_float(i, d3d.D3DTSS_BUMPENVMAT01),
                    ],
                    [
                        state.tss_float(i, d3d.D3DTSS_BUMPENVMAT10),
                        state.tss_float(i, d3d.D3DTSS_BUMPENVMAT11),
                    ],
                ]
                for i in stages
            ],
            dtype=np.float64,
        ),
        "bump_env_lscale": np.array([state.tss_float(i, d3d.D3DTSS_BUMPENVLSCALE) for i in stages]),
        "bump_env_loffset": np.array([state.tss_float(i, d3d.D3DTSS_BUMPENVLOFFSET) for i in stages]),
        "texture_matrices": np.array(
            [state.transform(d3d.D3DTS_TEXTURE0 + i) for i in stages], dtype=np.float64
        ),
    }


class ConstantsCache:
    """Prepares constants incrementally: a part is recomputed only when the state it reads changed.

    Unchanged parts keep their objects, so a backend can skip re-packing uniforms by identity.
    """

    def __init__(self) -> None:
        self._parts: dict[str, tuple[tuple[Any, ...], dict[str, Any]]] = {}
        self._last_others: tuple[dict[str, Any], ...] = ({}, {}, {}, {})
        self._others_stamp: tuple[Any, ...] = ()

    def _part(self, name: str, stamp: tuple[Any, ...], make: Any) -> dict[str, Any]:
        cached = self._parts.get(name)
        if cached is None or cached[0] != stamp:
            # D3D9 accepts NaN and Inf in matrices and lights; they propagate to guarded shader inputs
            with np.errstate(invalid="ignore", over="ignore"):
                cached = (stamp, make())
            self._parts[name] = cached
        return cached[1]

    def prepare(self, state: DeviceState, key: ShaderKey) -> FFConstants:
        v = state.versions
        transforms = self._part(
            "transforms",
            (v[Feeds.TRANSFORMS], key.has_normal, key.clip_planes, key.blend_matrices, key.blend_indices),
            lambda: _transform_part(state, key),
        )
        material = self._part("material", (v[Feeds.MATERIAL],), lambda: _material_part(state))
        viewport, render_states, lights, textures = self._others(state, key)
        return FFConstants(
            **transforms,
            **viewport,
            **material,
            **render_states,
            **lights,
            **textures,
            parts=(transforms, viewport, material, render_states, lights, textures),
        )

    def pending(self, state: DeviceState, key: ShaderKey) -> PendingConstants:
        """What ``prepare`` needs, for a key without clip planes or vertex blending, with the transforms
        and the material left to ``complete_pending``."""
        return PendingConstants(
            state.transform(d3d.D3DTS_WORLD),
            state.transform(d3d.D3DTS_VIEW),
            state.transform(d3d.D3DTS_PROJECTION),
            state.material,
            key.has_normal,
            self._others(state, key),
        )

    def _others(self, state: DeviceState, key: ShaderKey) -> tuple[dict[str, Any], ...]:
        """The viewport, render-state, lights and textures parts."""
        v = state.versions
        stamp = (v[Feeds.VIEWPORT], v[Feeds.RENDER_STATE_CONSTANTS], v[Feeds.LIGHTS], key.lighting,
                 v[Feeds.TEXTURE_CONSTANTS])
        if stamp == self._others_stamp:
            return self._last_others
        self._others_stamp = stamp
        viewport = self._part("viewport", (v[Feeds.VIEWPORT],), lambda: _viewport_part(state))
        render_states = self._part(
            "rs", (v[Feeds.RENDER_STATE_CONSTANTS],), lambda: _render_state_part(state)
        )
        lights = self._part(
            "lights", (v[Feeds.LIGHTS], key.lighting), lambda: _light_part(state, key.lighting)
        )
        textures = self._part("textures", (v[Feeds.TEXTURE_CONSTANTS],), lambda: _texture_part(state))
        others = self._last_others
        if (others[0] is not viewport or others[1] is not render_states or others[2] is not lights
                or others[3] is not textures):
            # the same tuple while the parts are the same: complete_pending merges each tuple's fields once
            others = self._last_others = (viewport, render_states, lights, textures)
        return others


def prepare_constants(state: DeviceState, key: ShaderKey) -> FFConstants:
    """Everything the equations of ``key`` read, computed from ``state`` in float64."""
    return ConstantsCache().prepare(state, key)


@dataclass(slots=True)  # not frozen: a frozen dataclass's __init__ costs a draw about a microsecond
class PendingConstants:
    """A draw's constants before they are computed: its world, view and projection matrices and its
    material as the call found them (objects the device replaces and never changes), and the other
    parts, prepared. ``complete_pending`` computes many at once."""

    world: np.ndarray
    view: np.ndarray
    projection: np.ndarray
    material: D3DMATERIAL9
    has_normal: bool
    others: tuple[dict[str, Any], ...]  # the viewport, render-state, lights and textures parts


@dataclass
class ConstantsBatch:
    """The transform and material fields of the draws of one ``complete_pending``, stacked by field."""

    arrays: dict[str, np.ndarray]
    packed: dict[str, list[bytes]] = field(default_factory=dict)  # a backend's bytes per draw, by name


def complete_pending(pending: list[PendingConstants]) -> list[FFConstants]:
    """The constants of each pending draw: the equations of ``ConstantsCache.prepare`` over all the
    draws at once (the same functions, on stacked arrays: the same bits as draw by draw)."""
    worlds = np.array([p.world for p in pending])
    views = np.array([p.view for p in pending])
    projections = np.array([p.projection for p in pending])
    with np.errstate(invalid="ignore", over="ignore"):
        transforms = _transform_arrays(worlds, views, projections, True)
    normals_off = np.eye(3)
    without_normals = [index for index, p in enumerate(pending) if not p.has_normal]
    transforms["normal_matrix"][without_normals] = normals_off
    materials = _material_arrays_stacked(
        np.array([_material_values(p.material) for p in pending], dtype=np.float64)
    )
    batch = ConstantsBatch({**transforms, **materials})
    # each draw's fields as views made in one go (indexing N times costs more)
    transform_rows = {name: list(values) for name, values in transforms.items()}
    material_rows = {name: list(values) for name, values in materials.items()}
    material_rows["material_power"] = materials["material_power"].tolist()
    completed: list[FFConstants] = []
    transforms_part: dict[str, Any] = {}
    material_part: dict[str, Any] = {}
    merged_others: dict[int, dict[str, Any]] = {}  # the four other parts' fields, by id of their tuple
    previous: PendingConstants | None = None
    for index, draw in enumerate(pending):
        if (previous is not None and draw.world is previous.world and draw.view is previous.view
                and draw.projection is previous.projection and draw.material is previous.material
                and draw.has_normal == previous.has_normal and draw.others is previous.others):
            completed.append(completed[-1])  # nothing changed since the previous draw: its constants
            continue
        if (previous is None or draw.world is not previous.world or draw.view is not previous.view
                or draw.projection is not previous.projection or draw.has_normal != previous.has_normal):
            transforms_part = {name: values[index] for name, values in transform_rows.items()}
            if not draw.has_normal:
                transforms_part["normal_matrix"] = normals_off
        if previous is None or draw.material is not previous.material:
            material_part = {name: values[index] for name, values in material_rows.items()}
        previous = draw
        others = merged_others.get(id(draw.others))
        if others is None:
            others = merged_others[id(draw.others)] = {
                **{name: value for part in draw.others for name, value in part.items()},
                "clip_planes": _NO_PLANES,
                "blend_world_view": _NO_BLENDING,
                "blend_normal_matrices": _NO_BLENDED_NORMALS,
                "batch": batch,
            }
        viewport, render_states, lights, textures = draw.others
        fields = others.copy()
        fields.update(transforms_part)
        fields.update(material_part)
        fields["parts"] = (transforms_part, viewport, material_part, render_states, lights, textures)
        fields["batch_index"] = index
        constants = FFConstants.__new__(FFConstants)
        constants.__dict__ = fields
        completed.append(constants)
    return completed


_NO_PLANES = np.zeros((0, 4))
_NO_BLENDING = np.zeros((0, 4, 4))
_NO_BLENDED_NORMALS = np.zeros((0, 3, 3))
