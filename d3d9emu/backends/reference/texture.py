"""Texture sampling in float64: addressing, point and bilinear filtering, mip selection, cube maps.

Conventions (D3D9's, which GL shares):

- Texel (i, j) of a w x h level has its centre at u = (i + 0.5) / w, v = (j + 0.5) / h; row 0 is the
  top row (v = 0). POINT takes texel floor(u * w); LINEAR the four texels around u * w - 0.5 with
  bilinear weights.
- Address modes act on integer texel indices (the GL 4.6 formulation, table 8.20): WRAP i mod n,
  MIRROR mirrored with period 2n, CLAMP clamp to [0, n - 1], BORDER reads BORDERCOLOR outside
  [0, n - 1], MIRRORONCE mirrors once about 0 and then clamps. ANISOTROPIC (and the cubic and
  Gaussian filters) filter as LINEAR; NONE as a MAG/MINFILTER as POINT.
- Derivatives come in 2x2 quads, as a GPU takes them: every fragment of the quad whose top-left pixel
  is (x & ~1, y & ~1) uses the coordinates at that pixel's centre, at its right neighbour and at the
  one below it (evaluated from the primitive's plane equations whether covered or not), so
  ddx = c(x0 + 1, y0) - c(x0, y0), ddy = c(x0, y0 + 1) - c(x0, y0) and the LOD is one per quad, as
  llvmpipe computes it. Points and lines have zero derivatives (magnification, the base level).
- The LOD: lambda = log2(rho) + MIPMAPLODBIAS, rho = max(|d(u w_b, v h_b)/dx|, |d(u w_b, v h_b)/dy|)
  (Euclidean lengths, exact log2) with w_b x h_b the base level's size; the base level b is the most
  detailed level sampled, max(SetLOD's lod, MAXMIPLEVEL) within the chain (MAXMIPLEVEL only with a
  MIPFILTER). lambda <= 0 magnifies (MAGFILTER on level b); otherwise MINFILTER on level b (MIPFILTER
  NONE), on level b + round(lambda) (POINT: the nearer level, a tie to the more detailed one), or
  between levels b + floor(lambda) and the next (LINEAR), clamped to the last level. llvmpipe takes
  lambda as half a piecewise-linear log2 of the squared length (up to 0.043 below the exact value)
  and blends levels with 8-bit weights: trilinear results differ by up to 11/255 there.
- Cube maps: the major axis of (r_x, r_y, r_z) picks the face (ties go to x, then y), and the face
  coordinates are GL's table (D3DCUBEMAP_FACES share its order and orientation); each face is
  addressed CLAMP (no filtering across faces). The quad's faces are the top-left pixel's.
- Signed textures (``signed``: V8U8 and kin) read int8 / 127, -128 reading -1; SRGBTEXTURE decodes
  the texels to linear before filtering (the border colour is not decoded).
- Volume textures: slice k of a level of depth d has its centre at w = (k + 0.5) / d; POINT takes
  slice floor(w d), LINEAR the eight texels around (u w_l - 0.5, v h_l - 0.5, w d - 0.5) with trilinear
  weights, ADDRESSW addressing the slices; rho takes the three scaled derivatives, and mip levels are
  chosen and blended as for 2D textures.
"""

from __future__ import annotations

import numpy as np

from ...color import d3dcolor_to_floats
from ...constants import (
    D3DTADDRESS_BORDER,
    D3DTADDRESS_CLAMP,
    D3DTADDRESS_MIRROR,
    D3DTADDRESS_MIRRORONCE,
    D3DTEXF_LINEAR,
    D3DTEXF_NONE,
    D3DTEXF_POINT,
)
from ...ffp.drawcall import SamplerState, TextureSource
from ...ffp.stages import TextureKind

# Texel coordinates beyond this are clipped before floor(), so that int64 cannot overflow (any address
# mode gives the same texel for coordinates this far out as for the clipped one, to within a period).
_FAR = float(1 << 40)


class Levels:
    """The texel arrays of the textures one draw samples, read once per draw (rgba() may copy)."""

    def __init__(self) -> None:
        self._arrays: dict[tuple[int, int, int], np.ndarray] = {}
        self._textures: list[TextureSource] = []  # keeps the ids in the keys alive

    def get(self, texture: TextureSource, face: int, level: int) -> np.ndarray:
        key = (id(texture), face, level)
        found = self._arrays.get(key)
        if found is None:
            found = np.asarray(texture.rgba(face, level))
            self._arrays[key] = found
            self._textures.append(texture)
        return found


def _linear_filter(value: int) -> bool:
    # D3D9: ANISOTROPIC, PYRAMIDALQUAD and GAUSSIANQUAD filter at least bilinearly; the reference
    # filters them as LINEAR (the GL backend adds anisotropy, MAXANISOTROPY).
    return value >= D3DTEXF_LINEAR


def texel_floats(texels: np.ndarray, signed: bool, srgb: bool) -> np.ndarray:
    """Fetched texels as float64 RGBA: unorm8 / 255, or snorm8 / 127 (clamped at -1), sRGB decoded;
    float32 texels (formats mixing signed and unsigned channels) are the values themselves."""
    if texels.dtype.kind == "f":
        return texels.astype(np.float64)
    if signed:
        # D3D9: signed formats map -127..127 to -1..1 and -128 to -1 as well.
        return np.maximum(texels.astype(np.float64) / 127.0, -1.0)
    values = texels.astype(np.float64) / 255.0
    if srgb:
        rgb = values[..., :3]
        values[..., :3] = np.where(rgb <= 0.04045, rgb / 12.92, ((rgb + 0.055) / 1.055) ** 2.4)
    return values


def address(index: np.ndarray, size: int, mode: int) -> tuple[np.ndarray, np.ndarray | None]:
    """(texel index within [0, size), mask of indices that read the border colour or None)."""
    if mode == D3DTADDRESS_CLAMP:
        return np.clip(index, 0, size - 1), None
    if mode == D3DTADDRESS_BORDER:
        outside = (index < 0) | (index >= size)
        return np.clip(index, 0, size - 1), outside
    if mode == D3DTADDRESS_MIRROR:
        m = np.mod(index, 2 * size)
        return np.where(m < size, m, 2 * size - 1 - m), None
    if mode == D3DTADDRESS_MIRRORONCE:
        return np.clip(np.where(index < 0, -1 - index, index), 0, size - 1), None
    # D3DTADDRESS_WRAP, and what D3D9 does not define
    return np.mod(index, size), None


def _either(a: np.ndarray | None, b: np.ndarray | None) -> np.ndarray | None:
    if a is None:
        return b
    return a if b is None else a | b


def _fetch(
    texels: np.ndarray,
    ix: np.ndarray,
    iy: np.ndarray,
    modes: tuple[int, ...],
    border: np.ndarray,
    signed: bool,
    srgb: bool,
    iz: np.ndarray | None = None,
) -> np.ndarray:
    """Texels at integer indices (x, y) of a (h, w, 4) level, or (x, y, z) of a (d, h, w, 4) one."""
    if iz is None:
        height, width = texels.shape[:2]
    else:
        height, width = texels.shape[1:3]
    x, outside_x = address(ix, width, modes[0])
    y, outside_y = address(iy, height, modes[1])
    outside = _either(outside_x, outside_y)
    if iz is None:
        values = texel_floats(texels[y, x], signed, srgb)
    else:
        z, outside_z = address(iz, texels.shape[0], modes[2])
        values = texel_floats(texels[z, y, x], signed, srgb)
        outside = _either(outside, outside_z)
    if outside is not None and outside.any():
        values[outside] = border
    return values


def _texel_coordinate(coordinate: np.ndarray, size: int) -> np.ndarray:
    """coordinate * size, finite and within int64 range (+-Inf and NaN as the farthest coordinates)."""
    # D3D9: an infinite coordinate is one beyond every texel of its sign, as a huge finite one is: CLAMP
    # reads the last (+Inf) or the first (-Inf) texel (D3DTEXTUREADDRESS page: CLAMP takes the texel at
    # 1.0 for every coordinate beyond it; stability cases texture_matrix_inf, projected_zero_divisor).
    # D3D9 leaves a NaN undefined; it samples as +Inf, as llvmpipe under the oracle does: texel 0 under
    # WRAP and MIRROR (_FAR is an even multiple of every power-of-two size: stability case texcoord_nan,
    # oracle scene texture_texgen's SPHEREMAP pole), the last texel under CLAMP (texture_matrix_nan).
    scaled = np.where(np.isnan(coordinate), np.inf, coordinate) * size
    return np.clip(scaled, -_FAR, _FAR)


def filter_level(
    texels: np.ndarray,
    u: np.ndarray,
    v: np.ndarray,
    linear: bool,
    modes: tuple[int, ...],
    border: np.ndarray,
    signed: bool = False,
    srgb: bool = False,
) -> np.ndarray:
    """(F, 4) samples of one (h, w, 4) level at (F,) coordinates u, v: POINT or bilinear."""
    height, width = texels.shape[:2]
    x = _texel_coordinate(u, width)
    y = _texel_coordinate(v, height)
    if not linear:
        ix = np.floor(x).astype(np.int64)
        iy = np.floor(y).astype(np.int64)
        return _fetch(texels, ix, iy, modes, border, signed, srgb)
    # D3D9: texel centres at (i + 0.5) / size, so bilinear filtering weighs the texels around u * w - 0.5.
    x = x - 0.5
    y = y - 0.5
    x0 = np.floor(x)
    y0 = np.floor(y)
    fx = (x - x0)[:, None]
    fy = (y - y0)[:, None]
    ix = x0.astype(np.int64)
    iy = y0.astype(np.int64)
    top = (1.0 - fx) * _fetch(texels, ix, iy, modes, border, signed, srgb) + fx * _fetch(
        texels, ix + 1, iy, modes, border, signed, srgb
    )
    bottom = (1.0 - fx) * _fetch(texels, ix, iy + 1, modes, border, signed, srgb) + fx * _fetch(
        texels, ix + 1, iy + 1, modes, border, signed, srgb
    )
    return (1.0 - fy) * top + fy * bottom


def filter_volume_level(
    texels: np.ndarray,
    u: np.ndarray,
    v: np.ndarray,
    w: np.ndarray,
    linear: bool,
    modes: tuple[int, ...],
    border: np.ndarray,
    signed: bool = False,
    srgb: bool = False,
) -> np.ndarray:
    """(F, 4) samples of one (d, h, w, 4) volume level at (F,) coordinates u, v, w: POINT or trilinear."""
    depth, height, width = texels.shape[:3]
    x = _texel_coordinate(u, width)
    y = _texel_coordinate(v, height)
    z = _texel_coordinate(w, depth)
    if not linear:
        ix, iy, iz = (np.floor(c).astype(np.int64) for c in (x, y, z))
        return _fetch(texels, ix, iy, modes, border, signed, srgb, iz)
    x0, y0, z0 = np.floor(x - 0.5), np.floor(y - 0.5), np.floor(z - 0.5)
    fx, fy, fz = ((c - 0.5 - c0)[:, None] for c, c0 in ((x, x0), (y, y0), (z, z0)))
    ix, iy, iz = (c0.astype(np.int64) for c0 in (x0, y0, z0))
    out = np.zeros((u.shape[0], 4))
    for dz, wz in ((0, 1.0 - fz), (1, fz)):
        for dy, wy in ((0, 1.0 - fy), (1, fy)):
            for dx, wx in ((0, 1.0 - fx), (1, fx)):
                out += wx * wy * wz * _fetch(texels, ix + dx, iy + dy, modes, border, signed, srgb, iz + dz)
    return out


def base_level(texture: TextureSource, sampler: SamplerState) -> int:
    """The most detailed level sampled: SetLOD's lod or MAXMIPLEVEL, whichever is less detailed;
    without a MIPFILTER, SetLOD's lod alone."""
    # D3D9: MAXMIPLEVEL limits mipmapping only: with MIPFILTER NONE the top level (after SetLOD) is
    # sampled whatever MAXMIPLEVEL says (oracle scene texture_mips, dump none_maxmiplevel_2).
    max_mip_level = sampler.max_mip_level if sampler.mip_filter != D3DTEXF_NONE else 0
    return int(min(max(texture.lod, max_mip_level, 0), texture.level_count - 1))


def lod(
    quad: np.ndarray | None, width: int, height: int, bias: float, count: int, depth: int = 0
) -> np.ndarray:
    """(F,) lambda of fragments whose (F, 3, 2) quad coordinates (top-left, right, below) are given,
    on a base level ``width`` x ``height`` (x ``depth``: (F, 3, 3) coordinates of a volume);
    -inf where the derivatives are zero or unknown."""
    if quad is None:
        return np.full(count, -np.inf)
    scale = np.array([width, height, depth][: 3 if depth else 2], dtype=np.float64)
    with np.errstate(invalid="ignore", over="ignore"):
        dx = (quad[:, 1] - quad[:, 0]) * scale
        dy = (quad[:, 2] - quad[:, 0]) * scale
        if depth:
            rho = np.maximum(np.linalg.norm(dx, axis=1), np.linalg.norm(dy, axis=1))
        else:
            rho = np.maximum(np.hypot(dx[:, 0], dx[:, 1]), np.hypot(dy[:, 0], dy[:, 1]))
    rho = np.where(np.isfinite(rho), rho, 0.0)
    with np.errstate(divide="ignore"):
        return np.log2(rho) + bias


def sample_face(
    texture: TextureSource,
    sampler: SamplerState,
    levels: Levels,
    face: int,
    u: np.ndarray,
    v: np.ndarray,
    quad: np.ndarray | None,
    modes: tuple[int, ...],
    w: np.ndarray | None = None,
) -> np.ndarray:
    """(F, 4) samples of one face (0 for a 2D texture) at (F,) u, v (and w, a volume's third coordinate),
    with mip selection from ``quad``."""
    signed = bool(getattr(texture, "signed", False))
    srgb = sampler.srgb and not signed
    border = np.array(d3dcolor_to_floats(sampler.border_color), dtype=np.float64)
    b = base_level(texture, sampler)
    last = texture.level_count - 1
    base = levels.get(texture, face, b)
    if w is None:
        lam = lod(quad, base.shape[1], base.shape[0], sampler.mip_lod_bias, u.shape[0])
    else:
        lam = lod(quad, base.shape[2], base.shape[1], sampler.mip_lod_bias, u.shape[0], depth=base.shape[0])
    out = np.empty((u.shape[0], 4))

    def level_samples(level: int, where: np.ndarray, linear: bool) -> np.ndarray:
        texels = levels.get(texture, face, level)
        if w is not None:
            uvw = (u[where], v[where], w[where])
            return filter_volume_level(texels, *uvw, linear, modes, border, signed, srgb)
        return filter_level(texels, u[where], v[where], linear, modes, border, signed, srgb)

    magnified = ~(lam > 0.0)  # NaN: magnified
    if magnified.any():
        out[magnified] = level_samples(b, magnified, _linear_filter(sampler.mag_filter))
    minified = ~magnified
    if not minified.any():
        return out
    linear = _linear_filter(sampler.min_filter)
    mip = sampler.mip_filter
    if mip == D3DTEXF_NONE or last == b:
        out[minified] = level_samples(b, minified, linear)
        return out
    lam_min = np.minimum(lam, float(last - b + 1))  # beyond the chain every level clamps to the last
    if mip == D3DTEXF_POINT or not _linear_filter(mip):
        # GL's nearest mip level: b while lambda <= 1/2, else b + ceil(lambda + 1/2) - 1.
        chosen = np.where(lam_min <= 0.5, b, b + np.ceil(lam_min + 0.5) - 1).astype(np.int64)
        chosen = np.minimum(chosen, last)
        for level in np.unique(chosen[minified]):
            where = minified & (chosen == level)
            out[where] = level_samples(int(level), where, linear)
        return out
    first = np.minimum(b + np.floor(lam_min), last).astype(np.int64)
    fraction = lam_min - np.floor(lam_min)
    for level in np.unique(first[minified]):
        where = minified & (first == level)
        near = level_samples(int(level), where, linear)
        if level >= last:
            out[where] = near
            continue
        far = level_samples(int(level) + 1, where, linear)
        f = fraction[where][:, None]
        out[where] = (1.0 - f) * near + f * far
    return out


def cube_faces(r: np.ndarray) -> np.ndarray:
    """(F,) D3DCUBEMAP_FACES of (F, 3) directions: the major axis and its sign (ties: x, then y)."""
    ax, ay, az = np.abs(r[:, 0]), np.abs(r[:, 1]), np.abs(r[:, 2])
    x_major = (ax >= ay) & (ax >= az)
    y_major = ~x_major & (ay >= az)
    face = np.where(x_major, np.where(r[:, 0] >= 0, 0, 1), np.where(y_major, np.where(r[:, 1] >= 0, 2, 3), 0))
    z_face = np.where(r[:, 2] >= 0, 4, 5)
    return np.where(x_major | y_major, face, z_face)


# Per face: (index of sc, sign of sc, index of tc, sign of tc, index of the major axis), GL's table.
_FACE_AXES = (
    (2, -1.0, 1, -1.0, 0),  # +X: sc = -rz, tc = -ry
    (2, 1.0, 1, -1.0, 0),  # -X: sc = +rz, tc = -ry
    (0, 1.0, 2, 1.0, 1),  # +Y: sc = +rx, tc = +rz
    (0, 1.0, 2, -1.0, 1),  # -Y: sc = +rx, tc = -rz
    (0, 1.0, 1, -1.0, 2),  # +Z: sc = +rx, tc = -ry
    (0, -1.0, 1, -1.0, 2),  # -Z: sc = -rx, tc = -ry
)


def face_coordinates(r: np.ndarray, face: np.ndarray) -> np.ndarray:
    """(..., 2) face coordinates (s, t) of (..., 3) directions on the given faces (broadcast)."""
    table = np.array(_FACE_AXES)
    rows = table[face]
    sc_i, sc_s, tc_i, tc_s, ma_i = (rows[..., k] for k in range(5))
    pick = np.take_along_axis
    sc = sc_s * pick(r, sc_i.astype(np.int64)[..., None], axis=-1)[..., 0]
    tc = tc_s * pick(r, tc_i.astype(np.int64)[..., None], axis=-1)[..., 0]
    ma = np.abs(pick(r, ma_i.astype(np.int64)[..., None], axis=-1)[..., 0])
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.stack([0.5 * (sc / ma + 1.0), 0.5 * (tc / ma + 1.0)], axis=-1)


def sample(
    texture: TextureSource,
    sampler: SamplerState,
    kind: TextureKind,
    coords: np.ndarray,
    quad: np.ndarray | None,
    levels: Levels,
    offset: np.ndarray | None = None,
) -> np.ndarray:
    """(F, 4) samples of ``texture`` at (F, 4) coordinates (already divided when projected).

    ``quad`` (F, 3, 4) holds the coordinates at the fragment's quad's top-left pixel, its right and
    its lower neighbour (None: zero derivatives); ``offset`` (F, 2) a BUMPENVMAP perturbation added to
    u and v (the LOD is the unperturbed coordinates').
    """
    count = coords.shape[0]
    # D3D9 hardware hands the sampler float32 coordinates: a coordinate within float32 round-off of a
    # texel boundary falls where its float32 value does (oracle scene texture_transform: u = 0.4999999944
    # from float32 vertex data reads texel 2 of 4, as 0.5f does).
    with np.errstate(over="ignore"):
        coords = coords.astype(np.float32).astype(np.float64)
    if kind is TextureKind.TEX2D:
        u, v = coords[:, 0], coords[:, 1]
        if offset is not None:
            u, v = u + offset[:, 0], v + offset[:, 1]
        modes = (sampler.address_u, sampler.address_v)
        return sample_face(texture, sampler, levels, 0, u, v, None if quad is None else quad[:, :, :2], modes)
    if kind is TextureKind.CUBE:
        direction = coords[:, :3]
        faces = cube_faces(direction)
        st = face_coordinates(direction, faces)
        quad_st = None
        if quad is not None:
            quad_faces = cube_faces(quad[:, 0, :3])
            quad_st = face_coordinates(quad[:, :, :3], np.repeat(quad_faces[:, None], 3, axis=1))
        out = np.empty((count, 4))
        clamp = (D3DTADDRESS_CLAMP, D3DTADDRESS_CLAMP)
        for face in np.unique(faces):
            where = faces == face
            out[where] = sample_face(
                texture,
                sampler,
                levels,
                int(face),
                st[where, 0],
                st[where, 1],
                None if quad_st is None else quad_st[where],
                clamp,
            )
        return out
    if kind is TextureKind.VOLUME:
        modes_uvw = (sampler.address_u, sampler.address_v, sampler.address_w)
        quad_uvw = None if quad is None else quad[:, :, :3]
        return sample_face(
            texture, sampler, levels, 0, coords[:, 0], coords[:, 1], quad_uvw, modes_uvw, w=coords[:, 2]
        )
    out = np.zeros((count, 4))
    out[:, 3] = 1.0
    return out

