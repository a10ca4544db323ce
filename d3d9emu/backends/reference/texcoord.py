"""Texture coordinates in the vertex stage: each sampling stage's four components, read or generated,
padded and transformed as D3D9 does; the per-pixel projective divide is ``divided``.

Every sampling stage (a ``StageKey`` with a ``texcoord``) hands four columns (s, t, r, q) to
interpolation, in the order of ``key.stages``. Rules followed here:

- A PASSTHRU set with n < 4 floats is read, for the texture matrix, as the n floats, then 1, then 0s:
  (u, 1, 0, 0), (u, v, 1, 0), (u, v, w, 1) (so a 2D coordinate is translated by the matrix's third
  row, as D3D9 programs expect). Without the matrix the set reaches the rasteriser as D3DDECLTYPE
  expands it: (u, 0, 0, 1), (u, v, 0, 1), (u, v, w, 1). A set the vertex lacks reads (0, 0, 0, 1).
- Generated coordinates are view-space 3-vectors with a fourth component 1.
- COUNTn (n >= 2) keeps the first n components of the matrix's output (the others read 0);
  COUNT1 leaves the coordinates untransformed, as DISABLE does (Windows on Nvidia in visual.c
  texture_transform_flags_test; ATI takes it as COUNT2). PROJECTED divides, per pixel, by the n-th
  component (``divisor``); with COUNT DISABLE (pretransformed vertices, or no matrix) by the last
  float of the set; a two-float set under COUNT3 divides by its padded 1.
"""

from __future__ import annotations

import numpy as np

from ...ffp.constants import FFConstants, normal_matrix
from ...ffp.key import ShaderKey
from ...ffp.stages import StageKey, TexCoordKey, TexCoordSource
from .vertex import safe_normalize_rows


def sampling_stages(key: ShaderKey) -> list[StageKey]:
    """The stages of ``key`` that sample a texture (those with coordinates), in key order."""
    return [stage for stage in key.stages if stage.texcoord is not None]


def divisor(tc: TexCoordKey) -> int | None:
    """The component (0-based) PROJECTED divides by, or None when the coordinates are not divided."""
    if not tc.projected:
        return None
    if tc.count >= 2:
        return tc.count - 1
    if tc.count == 0 and tc.components >= 2:
        return tc.components - 1
    return None  # COUNT1 (or a 1-float set): dividing u by itself is no projection


def _padded(values: np.ndarray, components: int, for_matrix: bool) -> np.ndarray:
    """(N, 4) coordinates from (N, components) floats, padded as D3D9 pads them."""
    count = values.shape[0]
    out = np.zeros((count, 4))
    if components == 0:
        out[:, 3] = 1.0
        return out
    out[:, :components] = values[:, :components]
    if components < 4:
        if for_matrix:
            # D3D9: the first missing component is 1 and the rest 0 before the texture matrix, so a
            # two-float set (u, v) reads (u, v, 1, 0) and its translation is the third row.
            out[:, components] = 1.0
        else:
            # D3D9: an unmultiplied set expands as D3DDECLTYPE_FLOATn does: missing y, z read 0, w 1.
            out[:, 3] = 1.0
    return out


def _generated(
    key: ShaderKey,
    constants: FFConstants,
    source: TexCoordSource,
    view_pos: np.ndarray,
    object_normals: np.ndarray | None,
) -> np.ndarray:
    """(N, 3) view-space coordinates of a D3DTSS_TCI_ generation mode."""
    if source is TexCoordSource.CAMERASPACEPOSITION:
        return view_pos
    if object_normals is None:
        normals = np.zeros_like(view_pos)
    else:
        normals = object_normals @ normal_matrix(constants.world_view)
    if source is TexCoordSource.CAMERASPACENORMAL:
        # D3D9: the vertex normal in camera space, normalised only under NORMALIZENORMALS.
        return safe_normalize_rows(normals) if key.normalize_normals else normals
    unit = safe_normalize_rows(normals)
    # D3D9: R = 2 (N.E) N - E, E the unit vector from the vertex towards the eye at the view-space origin
    # (D3DTSS_TCI_CAMERASPACEREFLECTIONVECTOR), whatever D3DRS_LOCALVIEWER says: the oracle draws
    # texture_texgen reflectionvector and reflectionvector_nonlocal alike.
    to_eye = -safe_normalize_rows(view_pos)
    n_dot_e = np.einsum("ij,ij->i", unit, to_eye)
    reflection = 2.0 * n_dot_e[:, None] * unit - to_eye
    if source is TexCoordSource.CAMERASPACEREFLECTIONVECTOR:
        return reflection
    # D3D9: SPHEREMAP is u = Rx / m + 1/2, v = Ry / m + 1/2 with m = 2 |R + (0, 0, 1)|, R the view-space
    # reflection vector above (oracle scene texture_texgen spheremap; the same formula as GL's sphere map
    # written unchanged in D3D's left-handed view space, so a surface facing the eye, R = (0, 0, -1), is
    # its singular point). There m is 0 and u, v are NaN: the oracle samples such a triangle as texel
    # (0, 0) (the black disc around the D3DXCreateSphere pole), as sample() does with non-finite values.
    m = 2.0 * np.sqrt(reflection[:, 0] ** 2 + reflection[:, 1] ** 2 + (reflection[:, 2] + 1.0) ** 2)
    sphere = np.zeros_like(reflection)
    with np.errstate(divide="ignore", invalid="ignore"):
        sphere[:, 0] = reflection[:, 0] / m + 0.5
        sphere[:, 1] = reflection[:, 1] / m + 0.5
    return sphere


def stage_coordinates(
    key: ShaderKey,
    constants: FFConstants,
    sets: dict[int, np.ndarray],
    view_pos: np.ndarray | None,
    object_normals: np.ndarray | None,
    count: int,
) -> np.ndarray | None:
    """(N, 4 * S) coordinates of the S sampling stages of ``key`` for N vertices; None when S is 0.

    ``sets`` maps a vertex coordinate set to its (N, floats) values; ``view_pos`` is None for
    pretransformed vertices (no generation then); ``object_normals`` the FVF's normals or None.
    """
    stages = sampling_stages(key)
    if not stages:
        return None
    out = np.zeros((count, 4 * len(stages)))
    for i, stage in enumerate(stages):
        tc = stage.texcoord
        assert tc is not None
        # D3D9: COUNT1 with a 2D texture ignores the matrix on Nvidia (Windows in visual.c
        # texture_transform_flags_test, which accepts that and ATI's COUNT2).
        transform = tc.transform and tc.count >= 2
        if tc.source is TexCoordSource.PASSTHRU or view_pos is None:
            values = sets.get(tc.index)
            components = tc.components if values is not None else 0
            coords = _padded(values if values is not None else np.zeros((count, 0)), components, transform)
        else:
            generated = _generated(key, constants, tc.source, view_pos, object_normals)
            coords = np.concatenate([generated, np.ones((count, 1))], axis=1)
        if transform:
            # D3D9: row vectors, coords * D3DTS_TEXTUREn, then COUNTn components are kept.
            coords = coords @ constants.texture_matrices[stage.stage]
            coords[:, tc.count :] = 0.0
        out[:, 4 * i : 4 * i + 4] = coords
    return out


def divided(tc: TexCoordKey, coords: np.ndarray) -> np.ndarray:
    """(..., 4) interpolated coordinates after PROJECTED's per-pixel divide (a 0 divisor gives inf)."""
    index = divisor(tc)
    if index is None:
        return coords
    with np.errstate(divide="ignore", invalid="ignore"):
        return coords / coords[..., index : index + 1]
