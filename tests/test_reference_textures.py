"""The reference backend's textures: coordinates, addressing, filtering, mip selection, cube maps and the
cascade, against values computed by hand from the D3D9 rules (and, through the device, on both backends).

Unit tests call the reference's functions with stand-in TextureSource objects; tolerances are float64
round-off (1e-12) unless a test says otherwise.
"""

from __future__ import annotations

import struct
from dataclasses import dataclass, field

import numpy as np
import pytest
from helpers import make_device

from d3d9emu import (
    D3DFMT_A8R8G8B8,
    D3DFVF_DIFFUSE,
    D3DFVF_TEX1,
    D3DFVF_XYZRHW,
    D3DPOOL_MANAGED,
    D3DPT_TRIANGLESTRIP,
    D3DRS_LIGHTING,
    D3DSAMP_MAGFILTER,
    D3DSAMP_MINFILTER,
    D3DSAMP_MIPFILTER,
    D3DTA_CURRENT,
    D3DTA_DIFFUSE,
    D3DTA_TEXTURE,
    D3DTEXF_LINEAR,
    D3DTEXF_NONE,
    D3DTEXF_POINT,
    D3DTOP_MODULATE,
    D3DTOP_SELECTARG1,
    D3DTSS_COLORARG1,
    D3DTSS_COLORARG2,
    D3DTSS_COLOROP,
)
from d3d9emu.backends.reference.cascade import StageInputs, operate, run_cascade, stage_samples
from d3d9emu.backends.reference.primitives import ATTRIBUTES, CLIP_COLUMNS, TEXCOORDS, vertex_rows
from d3d9emu.backends.reference.raster import Scissor
from d3d9emu.backends.reference.rasterise import rasterise
from d3d9emu.backends.reference.texcoord import divided, divisor, stage_coordinates
from d3d9emu.backends.reference.texture import (
    Levels,
    address,
    base_level,
    cube_faces,
    face_coordinates,
    filter_level,
    lod,
    sample,
    sample_face,
    texel_floats,
)
from d3d9emu.backends.reference.vertex import VertexOutput
from d3d9emu.constants import (
    D3DTA_ALPHAREPLICATE,
    D3DTA_COMPLEMENT,
    D3DTA_CONSTANT,
    D3DTA_SPECULAR,
    D3DTA_TEMP,
    D3DTA_TFACTOR,
    D3DTADDRESS_BORDER,
    D3DTADDRESS_CLAMP,
    D3DTADDRESS_MIRROR,
    D3DTADDRESS_MIRRORONCE,
    D3DTADDRESS_WRAP,
    D3DTOP_ADD,
    D3DTOP_ADDSIGNED,
    D3DTOP_ADDSIGNED2X,
    D3DTOP_ADDSMOOTH,
    D3DTOP_BLENDCURRENTALPHA,
    D3DTOP_BLENDDIFFUSEALPHA,
    D3DTOP_BLENDFACTORALPHA,
    D3DTOP_BLENDTEXTUREALPHA,
    D3DTOP_BLENDTEXTUREALPHAPM,
    D3DTOP_BUMPENVMAP,
    D3DTOP_BUMPENVMAPLUMINANCE,
    D3DTOP_DOTPRODUCT3,
    D3DTOP_LERP,
    D3DTOP_MODULATE2X,
    D3DTOP_MODULATE4X,
    D3DTOP_MODULATEALPHA_ADDCOLOR,
    D3DTOP_MODULATECOLOR_ADDALPHA,
    D3DTOP_MODULATEINVALPHA_ADDCOLOR,
    D3DTOP_MODULATEINVCOLOR_ADDALPHA,
    D3DTOP_MULTIPLYADD,
    D3DTOP_PREMODULATE,
    D3DTOP_SELECTARG2,
    D3DTOP_SUBTRACT,
)
from d3d9emu.ffp.constants import FFConstants
from d3d9emu.ffp.drawcall import RasterState, SamplerState
from d3d9emu.ffp.key import ShaderKey
from d3d9emu.ffp.stages import NO_ARG, StageKey, TexCoordKey, TexCoordSource, TextureKind
from d3d9emu.headless import to_rgb_array

EPS = 1e-12
BACKENDS = ["gl", "reference"]


@dataclass
class StandIn:
    """A TextureSource over given (h, w, 4) uint8 levels per face."""

    faces: list[list[np.ndarray]]
    kind: int = TextureKind.TEX2D
    lod: int = 0
    version: int = 0
    signed: bool = False
    width: int = field(init=False)
    height: int = field(init=False)
    level_count: int = field(init=False)
    face_count: int = field(init=False)

    def __post_init__(self) -> None:
        self.height, self.width = self.faces[0][0].shape[:2]
        self.level_count = len(self.faces[0])
        self.face_count = len(self.faces)

    def level_version(self, face: int, level: int) -> int:
        return 0

    def rgba(self, face: int, level: int) -> np.ndarray:
        return self.faces[face][level]


def flat_levels(colours: list[tuple[int, int, int, int]], size: int) -> list[np.ndarray]:
    return [np.full((max(size >> i, 1), max(size >> i, 1), 4), c, np.uint8) for i, c in enumerate(colours)]


def constants() -> FFConstants:
    eye = np.eye(4)
    zero = np.zeros(4)
    return FFConstants(
        world_view=eye, world_view_projection=eye, projection=eye, normal_matrix=np.eye(3),
        viewport=np.array([0, 0, 64, 64.0]), depth_range=np.array([0, 1.0]),
        material_diffuse=zero, material_ambient=zero, material_specular=zero, material_emissive=zero,
        material_power=0.0, global_ambient=zero, fog_color=zero, fog_start=0.0, fog_end=1.0,
        fog_density=1.0, alpha_ref=0.0, alpha_func=8,
    )  # fmt: skip


# --- addressing -------------------------------------------------------------------------------------------
@pytest.mark.parametrize(
    ("mode", "expected"),
    [
        (D3DTADDRESS_WRAP, [1, 2, 3, 0, 1, 2, 3, 0, 1, 2]),
        (D3DTADDRESS_MIRROR, [2, 1, 0, 0, 1, 2, 3, 3, 2, 1]),
        (D3DTADDRESS_CLAMP, [0, 0, 0, 0, 1, 2, 3, 3, 3, 3]),
        (D3DTADDRESS_MIRRORONCE, [2, 1, 0, 0, 1, 2, 3, 3, 3, 3]),
    ],
)
def test_address_modes_on_texel_indices(mode: int, expected: list[int]) -> None:
    """Indices -3 .. 6 of a 4-texel row: WRAP mod 4, MIRROR period 8, CLAMP, MIRRORONCE mirrored once at 0."""
    index, border = address(np.arange(-3, 7), 4, mode)
    assert index.tolist() == expected
    assert border is None


def test_border_reads_bordercolor_outside_the_texture() -> None:
    texels = np.zeros((2, 2, 4), np.uint8)
    texels[..., 0] = 255
    texels[..., 3] = 255
    border = np.array([0.0, 0.0, 1.0, 0.5])
    modes = (D3DTADDRESS_BORDER, D3DTADDRESS_BORDER)
    u = np.array([0.25, -0.25, 1.25, 0.75])
    v = np.array([0.75, 0.25, 0.25, 1.5])
    out = filter_level(texels, u, v, False, modes, border)
    assert np.abs(out - [[1, 0, 0, 1], border, border, border]).max() < EPS


# --- filtering --------------------------------------------------------------------------------------------
def test_point_takes_the_texel_under_the_coordinate_with_d3d9_texel_centres() -> None:
    """Texel i covers [i / w, (i + 1) / w): 4x1 texels of red 0, 85, 170, 255."""
    texels = np.zeros((1, 4, 4), np.uint8)
    texels[0, :, 0] = [0, 85, 170, 255]
    u = np.array([0.0, 0.2499, 0.25, 0.625, 0.999])
    out = filter_level(texels, u, np.full(5, 0.5), False, (D3DTADDRESS_CLAMP,) * 2, np.zeros(4))
    assert (out[:, 0] * 255).round().tolist() == [0, 0, 85, 170, 255]


def test_bilinear_weights_by_hand() -> None:
    """2x2 texels red 0/255 (top), 100/200 (bottom). At (u, v) = (0.5, 0.5) all four weigh 1/4: 138.75.
    At u = 0.375, v = 0.25: x = 0.375 * 2 - 0.5 = 0.25, y = 0: 0.75 * 0 + 0.25 * 255 = 63.75."""
    texels = np.zeros((2, 2, 4), np.uint8)
    texels[:, :, 0] = [[0, 255], [100, 200]]
    modes = (D3DTADDRESS_CLAMP,) * 2
    out = filter_level(texels, np.array([0.5, 0.375]), np.array([0.5, 0.25]), True, modes, np.zeros(4))
    assert abs(out[0, 0] * 255 - 138.75) < 1e-9
    assert abs(out[1, 0] * 255 - 63.75) < 1e-9


def test_bilinear_wraps_across_the_edge() -> None:
    """WRAP at u = 0: x = -0.5 blends texel 3 and texel 0 equally."""
    texels = np.zeros((1, 4, 4), np.uint8)
    texels[0, :, 0] = [0, 85, 170, 255]
    out = filter_level(texels, np.array([0.0]), np.array([0.5]), True, (D3DTADDRESS_WRAP,) * 2, np.zeros(4))
    assert abs(out[0, 0] * 255 - 127.5) < 1e-9


def test_signed_texels_divide_by_127_and_minus_128_reads_minus_1() -> None:
    texels = np.array([-128, -127, -64, 0, 127], np.int8)
    assert np.abs(texel_floats(texels, True, False) - [-1, -1, -64 / 127, 0, 1]).max() < EPS


def test_srgb_texels_decode_before_filtering() -> None:
    values = texel_floats(np.array([[0, 10, 128, 255]], np.uint8), False, True)
    assert abs(values[0, 1] - (10 / 255) / 12.92) < EPS
    assert abs(values[0, 2] - ((128 / 255 + 0.055) / 1.055) ** 2.4) < EPS
    assert values[0, 3] == 1.0  # alpha is not decoded


# --- mip selection ----------------------------------------------------------------------------------------
def quad_of(u: float, v: float, step: float, count: int = 1) -> np.ndarray:
    """(count, 3, 2) quad coordinates: top-left (u, v), right (u + step, v), below (u, v + step)."""
    return np.tile(np.array([[u, v], [u + step, v], [u, v + step]]), (count, 1, 1))


def test_lod_is_log2_of_texels_per_pixel() -> None:
    """A 32-texel texture, 1/16 of u per pixel: 2 texels a pixel, lambda 1 (+ bias); none: -inf."""
    assert abs(lod(quad_of(0.1, 0.1, 1 / 16), 32, 32, 0.0, 1)[0] - 1.0) < EPS
    assert abs(lod(quad_of(0.1, 0.1, 1 / 16), 32, 32, 0.5, 1)[0] - 1.5) < EPS
    assert lod(None, 32, 32, 0.0, 1)[0] == -np.inf


LEVEL_COLOURS = [(255, 0, 0, 255), (0, 255, 0, 255), (0, 0, 255, 255), (255, 255, 0, 255)]


def mip_sample(step: float, lod_level: int = 0, rounded: bool = True, **states: float) -> np.ndarray:
    texture = StandIn([flat_levels(LEVEL_COLOURS, 32)], lod=lod_level)
    sampler = SamplerState(min_filter=D3DTEXF_POINT, mag_filter=D3DTEXF_POINT, **states)  # type: ignore[arg-type]
    u = np.array([0.3])
    out = sample_face(texture, sampler, Levels(), 0, u, u, quad_of(0.3, 0.3, step), (1, 1))
    return np.round(out[0] * 255) if rounded else out[0] * 255


def test_mip_selection_on_a_known_texel_to_pixel_ratio() -> None:
    """32 texels over 32 / 2^1.3 pixels: lambda 1.3. POINT mip: level 1 (green); LINEAR: 0.7 green + 0.3
    blue; NONE: level 0; MAXMIPLEVEL 2 with POINT: level 2; SetLOD 3: level 3 (yellow) for all."""
    step = 2**1.3 / 32
    assert mip_sample(step, mip_filter=D3DTEXF_POINT).tolist() == [0, 255, 0, 255]
    linear = mip_sample(step, rounded=False, mip_filter=D3DTEXF_LINEAR)
    assert np.abs(linear - [0, 0.7 * 255, 0.3 * 255, 255]).max() < 1e-9
    assert mip_sample(step, mip_filter=D3DTEXF_NONE).tolist() == [255, 0, 0, 255]
    assert mip_sample(step, mip_filter=D3DTEXF_POINT, max_mip_level=2).tolist() == [0, 0, 255, 255]
    assert mip_sample(step, lod_level=3, mip_filter=D3DTEXF_LINEAR).tolist() == [255, 255, 0, 255]


def test_mip_point_rounds_to_the_nearer_level_and_bias_moves_it() -> None:
    """lambda 1.6 picks level 2; lambda 1.4 picks 1; bias -0.5 on 1.6 gives 1.1: level 1."""
    assert mip_sample(2**1.6 / 32, mip_filter=D3DTEXF_POINT).tolist() == [0, 0, 255, 255]
    assert mip_sample(2**1.4 / 32, mip_filter=D3DTEXF_POINT).tolist() == [0, 255, 0, 255]
    assert mip_sample(2**1.6 / 32, mip_filter=D3DTEXF_POINT, mip_lod_bias=-0.5).tolist() == [0, 255, 0, 255]


def test_beyond_the_chain_the_last_level_is_sampled() -> None:
    assert mip_sample(2**9 / 32, mip_filter=D3DTEXF_LINEAR).tolist() == [255, 255, 0, 255]


def test_d3d9_maxmiplevel_is_ignored_without_a_mip_filter() -> None:
    """D3D9 (oracle scene texture_mips, dump none_maxmiplevel_2): MIPFILTER NONE samples the top level."""
    texture = StandIn([flat_levels(LEVEL_COLOURS, 32)])
    assert base_level(texture, SamplerState(mip_filter=D3DTEXF_NONE, max_mip_level=2)) == 0
    assert base_level(texture, SamplerState(mip_filter=D3DTEXF_POINT, max_mip_level=2)) == 2
    assert base_level(texture, SamplerState(mip_filter=D3DTEXF_POINT, max_mip_level=9)) == 3


def test_magnification_uses_the_mag_filter_on_the_base_level() -> None:
    """Half a texel a pixel (lambda -1): MAGFILTER LINEAR blends, MINFILTER POINT does not matter."""
    texels = np.zeros((1, 2, 4), np.uint8)
    texels[0, :, 0] = [0, 255]
    texture = StandIn([[texels]])
    sampler = SamplerState(mag_filter=D3DTEXF_LINEAR, min_filter=D3DTEXF_POINT)
    quad = np.tile(np.array([[0.5, 0.5], [0.75, 0.5], [0.5, 0.75]]), (1, 1, 1))
    out = sample_face(texture, sampler, Levels(), 0, np.array([0.5]), np.array([0.5]), quad, (3, 3))
    assert abs(out[0, 0] - 0.5) < EPS


# --- cube maps --------------------------------------------------------------------------------------------
@pytest.mark.parametrize(
    ("direction", "face", "st"),
    [
        ((1.0, 0.5, -0.5), 0, (0.75, 0.25)),  # +X: s = -rz, t = -ry
        ((-1.0, 0.5, -0.5), 1, (0.25, 0.25)),  # -X: s = +rz, t = -ry
        ((0.5, 1.0, -0.5), 2, (0.75, 0.25)),  # +Y: s = +rx, t = +rz
        ((0.5, -1.0, -0.5), 3, (0.75, 0.75)),  # -Y: s = +rx, t = -rz
        ((0.5, -0.5, 1.0), 4, (0.75, 0.75)),  # +Z: s = +rx, t = -ry
        ((0.5, -0.5, -1.0), 5, (0.25, 0.75)),  # -Z: s = -rx, t = -ry
        ((2.0, 1.0, 0.0), 0, (0.5, 0.25)),  # scale does not matter
    ],
)
def test_cube_face_selection_and_face_coordinates(
    direction: tuple[float, float, float], face: int, st: tuple[float, float]
) -> None:
    r = np.array([direction])
    faces = cube_faces(r)
    assert faces.tolist() == [face]
    assert np.abs(face_coordinates(r, faces)[0] - st).max() < EPS


def test_cube_sample_reads_the_face_of_the_major_axis() -> None:
    faces = [[np.full((2, 2, 4), (40 * f, 0, 0, 255), np.uint8)] for f in range(6)]
    texture = StandIn(faces, kind=TextureKind.CUBE)
    coords = np.array([[0, 0, -3, 1], [0, 2, 1, 1], [-1, 0.2, 0.3, 1.0]])
    out = sample(texture, SamplerState(), TextureKind.CUBE, coords, None, Levels())
    assert (out[:, 0] * 255).round().tolist() == [200, 80, 40]


# --- coordinates ------------------------------------------------------------------------------------------
def tc(**values: object) -> TexCoordKey:
    fields: dict[str, object] = dict(
        source=TexCoordSource.PASSTHRU, index=0, components=2, count=0, transform=False, projected=False
    )
    fields.update(values)
    return TexCoordKey(**fields)  # type: ignore[arg-type]


def coords_of(texcoord: TexCoordKey, values: np.ndarray, matrix: np.ndarray | None = None) -> np.ndarray:
    c = constants()
    if matrix is not None:
        c.texture_matrices[0] = matrix
    stage = StageKey(0, D3DTOP_SELECTARG1, (NO_ARG, D3DTA_TEXTURE, NO_ARG), D3DTOP_SELECTARG1,
                     (NO_ARG, D3DTA_DIFFUSE, NO_ARG), texture=TextureKind.TEX2D,
                     texcoord=texcoord)  # fmt: skip
    key = ShaderKey(stages=(stage,))
    view = np.array([[1.0, 2.0, 4.0]])
    normals = np.array([[0.0, 0.0, -2.0]])
    out = stage_coordinates(key, c, {0: values}, view, normals, 1)
    assert out is not None
    return out[0]


def test_a_two_float_set_reaches_the_matrix_as_u_v_1_0() -> None:
    """D3D9: (u, v) reads (u, v, 1, 0) before D3DTS_TEXTUREn, so the third row translates a 2D coordinate."""
    matrix = np.eye(4)
    matrix[2, :2] = [0.25, 0.5]  # the third row
    matrix[3, :2] = [100.0, 100.0]  # the fourth row, which a 2D coordinate does not reach
    out = coords_of(tc(count=2, transform=True), np.array([[0.1, 0.2]]), matrix)
    assert np.abs(out - [0.35, 0.7, 0, 0]).max() < EPS


def test_untransformed_sets_expand_as_declarations_do() -> None:
    assert np.abs(coords_of(tc(components=2), np.array([[0.1, 0.2]])) - [0.1, 0.2, 0, 1]).max() < EPS
    assert np.abs(coords_of(tc(components=0), np.zeros((1, 0))) - [0, 0, 0, 1]).max() < EPS


def test_d3d9_count1_ignores_the_matrix() -> None:
    """D3D9 (Windows on Nvidia in visual.c texture_transform_flags_test): COUNT1 on a 2D texture draws as
    DISABLE."""
    out = coords_of(tc(count=1, transform=True), np.array([[0.1, 0.2]]), np.zeros((4, 4)))
    assert np.abs(out - [0.1, 0.2, 0, 1]).max() < EPS


def test_countn_keeps_n_components() -> None:
    matrix = np.arange(16.0).reshape(4, 4)
    out = coords_of(tc(components=4, count=3, transform=True), np.array([[1.0, 0, 0, 1]]), matrix)
    assert np.abs(out - [12, 14, 16, 0]).max() < EPS  # rows 0 + 3 of the matrix, the fourth dropped


def test_generated_coordinates_in_view_space() -> None:
    """CAMERASPACEPOSITION: the view position; CAMERASPACENORMAL: the normal (unnormalised here);
    REFLECTIONVECTOR with the eye at the origin: R = 2 (N.E) N - E, N = (0, 0, -1), E = -P / |P|."""
    position = coords_of(tc(source=TexCoordSource.CAMERASPACEPOSITION, components=3), np.zeros((1, 0)))
    assert np.abs(position - [1, 2, 4, 1]).max() < EPS
    normal = coords_of(tc(source=TexCoordSource.CAMERASPACENORMAL, components=3), np.zeros((1, 0)))
    assert np.abs(normal - [0, 0, -2, 1]).max() < EPS
    source = TexCoordSource.CAMERASPACEREFLECTIONVECTOR
    reflection = coords_of(tc(source=source, components=3), np.zeros((1, 0)))
    e = -np.array([1.0, 2.0, 4.0]) / np.sqrt(21.0)
    n = np.array([0.0, 0.0, -1.0])
    assert np.abs(reflection[:3] - (2 * np.dot(n, e) * n - e)).max() < EPS



def sphere_of(normal: list[float], view: list[float]) -> np.ndarray:
    stage = StageKey(0, D3DTOP_SELECTARG1, (NO_ARG, D3DTA_TEXTURE, NO_ARG), D3DTOP_SELECTARG1,
                     (NO_ARG, D3DTA_DIFFUSE, NO_ARG), texture=TextureKind.TEX2D,
                     texcoord=tc(source=TexCoordSource.SPHEREMAP, components=3))  # fmt: skip
    key = ShaderKey(stages=(stage,))
    out = stage_coordinates(key, constants(), {}, np.array([view]), np.array([normal]), 1)
    assert out is not None
    return out[0]


def test_d3d9_spheremap_is_r_over_2_r_plus_z_plus_half() -> None:
    """D3D9 (oracle texture_texgen spheremap): u = Rx / m + 1/2, v = Ry / m + 1/2, m = 2 |R + (0, 0, 1)|,
    R the view-space reflection vector. A normal (0.6, 0, -0.8) seen from the origin, E = (0, 0, -1):
    R = 2 (N.E) N - E = (0.96, 0, -0.28), m = 2 sqrt(0.96^2 + 0.72^2) = 2.4, u = 0.4 + 0.5."""
    out = sphere_of([0.6, 0.0, -0.8], [0.0, 0.0, 5.0])
    assert np.abs(out[:2] - [0.9, 0.5]).max() < EPS
    up = sphere_of([0.0, 0.6, -0.8], [0.0, 0.0, 5.0])
    assert np.abs(up[:2] - [0.5, 0.9]).max() < EPS  # v grows with Ry (no flip)


def test_d3d9_spheremap_facing_the_eye_is_not_a_number() -> None:
    """D3D9 (oracle texture_texgen spheremap): R = (0, 0, -1) makes m = 0; the coordinate is NaN and the
    oracle samples texel (0, 0) there (the black disc round the sphere's pole)."""
    out = sphere_of([0.0, 0.0, -1.0], [0.0, 0.0, 5.0])
    assert np.isnan(out[:2]).all()


def test_d3d9_reflection_vector_ignores_localviewer() -> None:
    """D3D9 (oracle texture_texgen reflectionvector and reflectionvector_nonlocal draw alike): the eye
    vector is the local one, -P / |P|, with and without D3DRS_LOCALVIEWER."""
    texcoord = tc(source=TexCoordSource.CAMERASPACEREFLECTIONVECTOR, components=3)
    stage = StageKey(0, D3DTOP_SELECTARG1, (NO_ARG, D3DTA_TEXTURE, NO_ARG), D3DTOP_SELECTARG1,
                     (NO_ARG, D3DTA_DIFFUSE, NO_ARG), texture=TextureKind.TEX2D,
                     texcoord=texcoord)  # fmt: skip
    outs = []
    for local in (True, False):
        for lighting in (True, False):
            key = ShaderKey(lighting=lighting, local_viewer=local, stages=(stage,))
            out = stage_coordinates(key, constants(), {}, np.array([[1.0, 2.0, 4.0]]),
                                    np.array([[0.0, 0.0, -1.0]]), 1)  # fmt: skip
            assert out is not None
            outs.append(out[0])
    e = -np.array([1.0, 2.0, 4.0]) / np.sqrt(21.0)
    n = np.array([0.0, 0.0, -1.0])
    for out in outs:
        assert np.abs(out[:3] - (2 * np.dot(n, e) * n - e)).max() < EPS


def test_d3d9_projected_sets_are_padded_as_unprojected_ones() -> None:
    """D3D9 (Windows in visual.c texture_transform_flags_test: COUNT3 | PROJECTED over a FLOAT2 set with the
    identity draws unprojected, so its third component is the padded 1): a two-float set reads (u, v, 1, 0)
    under PROJECTED too (Wine, the oracle, reads (u, v, 0, 1) there: texture_transform tcN_countM_projected
    are known differences)."""
    out = coords_of(tc(count=3, transform=True, projected=True), np.array([[0.1, 0.2]]), np.eye(4))
    assert np.abs(out - [0.1, 0.2, 1.0, 0.0]).max() < EPS
    assert np.abs(divided(tc(count=3, projected=True), out[None])[0, :2] - [0.1, 0.2]).max() < EPS


def test_d3d9_count2_projected_divides_by_the_second_component() -> None:
    """D3D9 (D3DTEXTURETRANSFORMFLAGS page: PROJECTED divides by the last of the COUNTn components):
    COUNT2 | PROJECTED divides by v (Wine, the oracle, divides by the fourth: tc4_count2_projected)."""
    assert divisor(tc(count=2, projected=True, components=4)) == 1

@pytest.mark.parametrize(
    ("texcoord", "index"),
    [
        (tc(count=3, projected=True), 2),
        (tc(count=4, projected=True, components=4), 3),
        (tc(count=0, projected=True, components=3), 2),  # PROJECTED alone: the set's last float
        (tc(count=1, projected=True), None),
        (tc(count=3), None),
    ],
)
def test_projected_divides_by_the_nth_component(texcoord: TexCoordKey, index: int | None) -> None:
    assert divisor(texcoord) == index


def test_projected_divide_is_per_pixel_after_interpolation() -> None:
    """Halfway between (0, 0, 1, 1) and (4, 4, 4, 4) under COUNT3 | PROJECTED: (2, 2, 2.5) / 2.5."""
    mid = (np.array([0, 0, 1, 1.0]) + np.array([4, 4, 4, 4.0])) / 2
    out = divided(tc(count=3, projected=True), mid[None])
    assert np.abs(out[0, :2] - [0.8, 0.8]).max() < EPS


# --- derivatives ------------------------------------------------------------------------------------------
def test_quad_derivatives_from_the_plane_equations() -> None:
    """A screen-aligned triangle with u = x / 16 and v = y / 8 (w = 1): every fragment's quad holds its
    quad's top-left value and the values one pixel right and one pixel down, covered or not."""
    raster = RasterState(0, 3, False, False, 4, 15, False, 2, 1, 1, 2, 1, 1, 0, (0, 0, 16, 16), (0.0, 1.0))
    rows = np.zeros((1, 3, CLIP_COLUMNS + ATTRIBUTES + 4))
    # clip coordinates of screen points (0, 0), (16, 0), (0, 16) on a 16x16 viewport, w = 1
    for k, (sx, sy) in enumerate(((0.0, 0.0), (16.0, 0.0), (0.0, 16.0))):
        rows[0, k, :4] = [sx / 8 - 1, 1 - sy / 8, 0.5, 1.0]
        rows[0, k, CLIP_COLUMNS + TEXCOORDS : CLIP_COLUMNS + TEXCOORDS + 2] = [sx / 16, sy / 8]
    columns = TEXCOORDS + np.arange(4)
    batches = list(rasterise(rows, raster, Scissor(0, 0, 16, 16), columns, quad_columns=columns))
    frag = batches[0]
    assert frag.quad is not None and frag.x.size > 50
    x0, y0 = frag.x & ~1, frag.y & ~1
    assert np.abs(frag.quad[:, 0, 0] - x0 / 16).max() < 1e-12
    assert np.abs(frag.quad[:, 1, 0] - frag.quad[:, 0, 0] - 1 / 16).max() < 1e-12
    assert np.abs(frag.quad[:, 2, 1] - frag.quad[:, 0, 1] - 1 / 8).max() < 1e-12
    assert np.abs(frag.quad[:, 0, 1] - y0 / 8).max() < 1e-12


def test_untextured_rows_have_no_texture_columns() -> None:
    out = VertexOutput(np.zeros((2, 4)), np.zeros((2, 4)), np.zeros((2, 4)), None, None, None,
                       np.zeros((2, 4)), np.zeros((2, 4)))  # fmt: skip
    assert vertex_rows(out).shape == (2, CLIP_COLUMNS + ATTRIBUTES)


# --- the cascade ------------------------------------------------------------------------------------------
A1 = np.array([[0.8, 0.4, 0.2, 0.6]])
A2 = np.array([[0.5, 0.25, 1.0, 0.3]])
A0 = np.array([[0.25, 0.5, 0.75, 0.1]])
DIFFUSE = np.array([[0.1, 0.2, 0.3, 0.4]])
TEXTURE = np.array([[0.9, 0.8, 0.7, 0.2]])
CURRENT = np.array([[0.3, 0.3, 0.3, 0.7]])
TFACTOR = np.array([0.0, 0.0, 0.0, 0.9])


@pytest.mark.parametrize(
    ("op", "expected"),
    [
        (D3DTOP_SELECTARG1, A1),
        (D3DTOP_SELECTARG2, A2),
        (D3DTOP_MODULATE, [[0.4, 0.1, 0.2, 0.18]]),
        (D3DTOP_MODULATE2X, [[0.8, 0.2, 0.4, 0.36]]),
        (D3DTOP_MODULATE4X, [[1.6, 0.4, 0.8, 0.72]]),
        (D3DTOP_ADD, [[1.3, 0.65, 1.2, 0.9]]),
        (D3DTOP_ADDSIGNED, [[0.8, 0.15, 0.7, 0.4]]),
        (D3DTOP_ADDSIGNED2X, [[1.6, 0.3, 1.4, 0.8]]),
        (D3DTOP_SUBTRACT, [[0.3, 0.15, -0.8, 0.3]]),
        (D3DTOP_ADDSMOOTH, [[0.9, 0.55, 1.0, 0.72]]),  # a1 + a2 - a1 a2
        (D3DTOP_BLENDDIFFUSEALPHA, [[0.62, 0.31, 0.68, 0.42]]),  # Da = 0.4
        (D3DTOP_BLENDTEXTUREALPHA, [[0.56, 0.28, 0.84, 0.36]]),  # Ta = 0.2
        (D3DTOP_BLENDFACTORALPHA, [[0.77, 0.385, 0.28, 0.57]]),  # TFACTOR alpha 0.9
        (D3DTOP_BLENDTEXTUREALPHAPM, [[1.2, 0.6, 1.0, 0.84]]),  # a1 + a2 (1 - Ta)
        (D3DTOP_BLENDCURRENTALPHA, [[0.71, 0.355, 0.44, 0.51]]),  # current alpha 0.7
        (D3DTOP_MODULATEALPHA_ADDCOLOR, [[1.1, 0.55, 0.8, 0.78]]),  # a1 + a1.a a2
        (D3DTOP_MODULATECOLOR_ADDALPHA, [[1.0, 0.7, 0.8, 0.78]]),  # a1 a2 + a1.a
        (D3DTOP_MODULATEINVALPHA_ADDCOLOR, [[1.0, 0.5, 0.6, 0.72]]),  # (1 - a1.a) a2 + a1
        (D3DTOP_MODULATEINVCOLOR_ADDALPHA, [[0.7, 0.75, 1.4, 0.72]]),  # (1 - a1) a2 + a1.a
        (D3DTOP_MULTIPLYADD, [[0.65, 0.6, 0.95, 0.28]]),  # a0 + a1 a2
        (D3DTOP_LERP, [[0.575, 0.325, 0.4, 0.33]]),  # a0 a1 + (1 - a0) a2
        # 4 ((0.3)(0) + (-0.1)(-0.25) + (-0.3)(0.5)) = -0.5, replicated
        (D3DTOP_DOTPRODUCT3, [[-0.5, -0.5, -0.5, -0.5]]),
        (D3DTOP_BUMPENVMAP, CURRENT),
        (D3DTOP_BUMPENVMAPLUMINANCE, CURRENT),
        (D3DTOP_PREMODULATE, A1 * TEXTURE),
    ],
)
def test_every_texture_op_by_hand(op: int, expected: list[list[float]]) -> None:
    """The D3DTEXTUREOP page's equations, unsaturated (the cascade saturates each stage's result)."""
    got = operate(op, (A0, A1, A2), DIFFUSE, TEXTURE, CURRENT, TFACTOR, TEXTURE)
    assert np.abs(got - np.asarray(expected)).max() < 1e-12


def stage(color_op: int, color_args: tuple[int, int, int], alpha_op: int = D3DTOP_SELECTARG1,
          alpha_args: tuple[int, int, int] = (NO_ARG, D3DTA_CURRENT, NO_ARG), number: int = 0,
          temp: bool = False) -> StageKey:  # fmt: skip
    return StageKey(number, color_op, color_args, alpha_op, alpha_args, result_temp=temp)


def cascade(*stages: StageKey, diffuse: np.ndarray = DIFFUSE) -> np.ndarray:
    c = constants()
    c.texture_factor = np.array([0.2, 0.4, 0.6, 0.8])
    c.stage_constants[1] = [0.5, 0.5, 0.5, 0.5]
    spec = np.array([[0.05, 0.1, 0.15, 0.9]])
    return run_cascade(ShaderKey(stages=stages), c, diffuse, spec, None, StageInputs())[0]


def test_modifiers_complement_and_alphareplicate() -> None:
    """COMPLEMENT: 1 - x; ALPHAREPLICATE: x.aaaa; both: (1 - a) replicated (they commute)."""
    out = cascade(stage(D3DTOP_SELECTARG1, (NO_ARG, D3DTA_DIFFUSE | D3DTA_COMPLEMENT, NO_ARG)))
    assert np.abs(out - [0.9, 0.8, 0.7, 0.4]).max() < EPS
    out = cascade(stage(D3DTOP_SELECTARG1, (NO_ARG, D3DTA_DIFFUSE | D3DTA_ALPHAREPLICATE, NO_ARG)))
    assert np.abs(out - [0.4, 0.4, 0.4, 0.4]).max() < EPS
    both = D3DTA_DIFFUSE | D3DTA_ALPHAREPLICATE | D3DTA_COMPLEMENT
    assert np.abs(cascade(stage(D3DTOP_SELECTARG1, (NO_ARG, both, NO_ARG)))[:3] - 0.6).max() < EPS


def test_arguments_tfactor_specular_constant() -> None:
    out = cascade(stage(D3DTOP_SELECTARG1, (NO_ARG, D3DTA_TFACTOR, NO_ARG)))
    assert np.abs(out - [0.2, 0.4, 0.6, 0.4]).max() < EPS
    out = cascade(stage(D3DTOP_SELECTARG1, (NO_ARG, D3DTA_SPECULAR, NO_ARG)))
    assert np.abs(out[:3] - [0.05, 0.1, 0.15]).max() < EPS
    out = cascade(stage(D3DTOP_ADD, (NO_ARG, D3DTA_CONSTANT, D3DTA_DIFFUSE), number=1))
    assert np.abs(out[:3] - [0.6, 0.7, 0.8]).max() < EPS


def test_each_stage_saturates_and_temp_starts_at_zero() -> None:
    """MODULATE4X of TFACTOR (0.2, 0.4, 0.6) by itself: 0.16, 0.64, 1.44 -> 1; then SUBTRACT 0.5 (stage 1's
    CONSTANT) reads the saturated 1: 0.5, not 0.94, and -0.34 -> 0. TEMP read before written is 0."""
    first = stage(D3DTOP_MODULATE4X, (NO_ARG, D3DTA_TFACTOR, D3DTA_TFACTOR))
    second = stage(D3DTOP_SUBTRACT, (NO_ARG, D3DTA_CURRENT, D3DTA_CONSTANT), number=1)
    assert np.abs(cascade(first, second)[:3] - [0.0, 0.14, 0.5]).max() < 1e-12
    reads_temp = (NO_ARG, D3DTA_TEMP, NO_ARG)
    temp = stage(D3DTOP_SELECTARG1, reads_temp, D3DTOP_SELECTARG1, reads_temp)
    assert np.abs(cascade(temp)).max() < EPS


def test_resultarg_temp_leaves_current() -> None:
    """Stage 0 writes TFACTOR to TEMP (CURRENT stays diffuse); stage 1 adds TEMP and CURRENT."""
    first = stage(D3DTOP_SELECTARG1, (NO_ARG, D3DTA_TFACTOR, NO_ARG), D3DTOP_SELECTARG1,
                  (NO_ARG, D3DTA_TFACTOR, NO_ARG), temp=True)  # fmt: skip
    second = stage(D3DTOP_ADD, (NO_ARG, D3DTA_CURRENT, D3DTA_TEMP), number=1)
    assert np.abs(cascade(first, second) - [0.3, 0.6, 0.9, 0.4]).max() < 1e-12


def test_dotproduct3_writes_alpha_too() -> None:
    """D3D9 (D3DTEXTUREOP page; visual.c dp3_alpha_test): the colour op's dot product goes to alpha."""
    diffuse = np.array([[1.0, 1.0, 1.0, 0.1]])
    out = cascade(stage(D3DTOP_DOTPRODUCT3, (NO_ARG, D3DTA_DIFFUSE, D3DTA_TFACTOR)), diffuse=diffuse)
    # 4 (0.5 (-0.3) + 0.5 (-0.1) + 0.5 (0.1)) = -0.6 -> 0
    assert np.abs(out).max() < EPS
    diffuse = np.array([[1.0, 1.0, 1.0, 0.1]])
    out = cascade(stage(D3DTOP_DOTPRODUCT3, (NO_ARG, D3DTA_DIFFUSE, D3DTA_DIFFUSE)), diffuse=diffuse)
    assert np.abs(out - 1.0).max() < EPS  # 4 * 3 * 0.25 = 3 -> 1, alpha too


def test_bump_env_map_moves_the_next_stage_coordinates() -> None:
    """(du, dv) = (0.5, -0.25) from a signed 1x1 texture, BUMPENVMAT [[0.5, 0], [0, 1]]: the next stage's
    u moves by 0.25 and v by -0.25; LUMINANCE scales its rgb by b * LSCALE + LOFFSET = 0.5 * 1 + 0.25."""
    bump = StandIn([[np.array([[[64, -32, 64, 127]]], np.int8)]], signed=True)
    row = np.zeros((1, 4, 4), np.uint8)
    row[0, :, 0] = [0, 85, 170, 255]
    colour = StandIn([[row]])
    c = constants()
    c.bump_env_matrices[0] = [[0.5, 0.0], [0.0, 1.0]]
    c.bump_env_lscale[0] = 1.0
    c.bump_env_loffset[0] = 0.25
    tc0 = tc()
    for op, scale in ((D3DTOP_BUMPENVMAP, 1.0), (D3DTOP_BUMPENVMAPLUMINANCE, 64 / 127 + 0.25)):
        stages = (
            StageKey(0, op, (NO_ARG,) * 3, D3DTOP_SELECTARG1, (NO_ARG, D3DTA_DIFFUSE, NO_ARG),
                     texture=TextureKind.TEX2D, texcoord=tc0),
            StageKey(1, D3DTOP_SELECTARG1, (NO_ARG, D3DTA_TEXTURE, NO_ARG), D3DTOP_SELECTARG1,
                     (NO_ARG, D3DTA_DIFFUSE, NO_ARG), texture=TextureKind.TEX2D, texcoord=tc0),
        )  # fmt: skip
        coords = np.array([[0.3, 0.5, 0, 1, 0.1, 0.5, 0, 1]])
        inputs = StageInputs((bump, colour), (SamplerState(), SamplerState()))
        samples = stage_samples(ShaderKey(stages=stages), c, coords, inputs)
        # u = 0.1 + 0.5 * 64/127 = 0.352: texel 1 (85)
        assert samples[1] is not None
        assert abs(samples[1][0, 0] - 85 / 255 * scale) < 1e-12


# --- through the device, both backends --------------------------------------------------------------------
def textured_device(backend: str, texels: np.ndarray, levels: int = 1):  # type: ignore[no-untyped-def]
    device = make_device(32, 32, backend=backend)
    device.SetRenderState(D3DRS_LIGHTING, 0)
    height, width = texels.shape[:2]
    texture = device.CreateTexture(width, height, levels, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, None)
    for level in range(levels):
        locked = texture.LockRect(level, None, 0)
        size = (max(height >> level, 1), max(width >> level, 1), 4)
        data = texels if level == 0 else np.zeros(size, np.uint8)
        if level:
            data[...] = (0, 255 * (level % 2), 255 * (level // 2), 255)  # B, G, R, A
        rows = data.shape[0]
        locked.pBits[:rows, : data.shape[1] * 4] = data.reshape(rows, -1)
        texture.UnlockRect(level)
    device.SetTexture(0, texture)
    return device, texture


def draw_rhw_quad(device, x0: float, y0: float, x1: float, y1: float, diffuse: int = 0xFFFFFFFF) -> None:  # type: ignore[no-untyped-def]
    rows = [(x0, y0, 0, 0), (x1, y0, 1, 0), (x0, y1, 0, 1), (x1, y1, 1, 1)]
    data = b"".join(struct.pack("<4fI2f", x - 0.5, y - 0.5, 0.5, 1.0, diffuse, u, v) for x, y, u, v in rows)
    device.SetFVF(D3DFVF_XYZRHW | D3DFVF_DIFFUSE | D3DFVF_TEX1)
    device.DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, data, 28)


def read_rgb(device) -> np.ndarray:  # type: ignore[no-untyped-def]
    return to_rgb_array(device).astype(int)


@pytest.mark.parametrize("backend", BACKENDS)
def test_point_sampled_magnified_texels_through_the_device(backend: str) -> None:
    """A 4x4 texture on a 16x16 quad, POINT: each texel covers 4x4 pixels; MODULATE with a grey diffuse
    halves it. Exact (to the 8-bit rounding: 1/255)."""
    rng = np.random.default_rng(5)
    texels = rng.integers(0, 256, (4, 4, 4), dtype=np.uint8)  # B, G, R, A in memory
    device, texture = textured_device(backend, texels)
    for state, value in ((D3DSAMP_MAGFILTER, D3DTEXF_POINT), (D3DSAMP_MINFILTER, D3DTEXF_POINT)):
        device.SetSamplerState(0, state, value)
    device.SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_MODULATE)
    device.SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TEXTURE)
    device.SetTextureStageState(0, D3DTSS_COLORARG2, D3DTA_DIFFUSE)
    device.Clear(0, None, 1, 0xFF000000, 1.0, 0)
    device.BeginScene()
    draw_rhw_quad(device, 0, 0, 16, 16, 0xFF808080)
    device.EndScene()
    image = read_rgb(device)
    expected = np.repeat(np.repeat(texels[..., [2, 1, 0]].astype(float), 4, axis=0), 4, axis=1) * (128 / 255)
    assert np.abs(image[:16, :16] - expected).max() <= 1
    texture.Release()
    device.Release()


@pytest.mark.parametrize("backend", BACKENDS)
def test_mip_level_from_the_texel_to_pixel_ratio_through_the_device(backend: str) -> None:
    """A 32x32 texture on an 8x8 quad: 4 texels a pixel, lambda 2: MIPFILTER POINT reads level 2 (red in
    this chain: level k is (R, G) = (k // 2, k % 2)). Exact."""
    device, texture = textured_device(backend, np.full((32, 32, 4), 255, np.uint8), levels=4)
    device.SetSamplerState(0, D3DSAMP_MIPFILTER, D3DTEXF_POINT)
    device.SetSamplerState(0, D3DSAMP_MINFILTER, D3DTEXF_POINT)
    device.SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1)
    device.SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TEXTURE)
    device.Clear(0, None, 1, 0xFF000000, 1.0, 0)
    device.BeginScene()
    draw_rhw_quad(device, 0, 0, 8, 8)
    draw_rhw_quad(device, 16, 16, 32, 32)  # 2 texels a pixel: level 1 (green)
    device.EndScene()
    image = read_rgb(device)
    assert (image[1:7, 1:7] == [255, 0, 0]).all()
    assert (image[17:31, 17:31] == [0, 255, 0]).all()
    texture.Release()
    device.Release()


def test_d3d9_sampler_coordinates_are_float32() -> None:
    """D3D9 (oracle scene texture_transform, dump tc2_count0): u = 0.4999999944 (halfway between the
    float32 values 0.05f and 0.95f) is 0.5f to the sampler: texel 2 of 4, not texel 1."""
    row = np.zeros((1, 4, 4), np.uint8)
    row[0, :, 0] = [0, 85, 170, 255]
    coords = np.array([[0.49999999441206455, 0.5, 0.0, 1.0]])
    out = sample(StandIn([[row]]), SamplerState(), TextureKind.TEX2D, coords, None, Levels())
    assert round(out[0, 0] * 255) == 170
