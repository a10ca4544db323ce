"""Building blocks of test scenes, for the golden scenes, the stability catalogue and the lab tools.

D3D9 values from plain tuples (``make_material``, ``make_light``) and back (``rgba_tuple``,
``xyz_tuple``); an n x n grid of vertices and normals that tilt like a dome; vertex data packed in FVF
order, and an indexed triangle-list draw of it. Drawing goes through the device's D3D9 methods, so a
recording device (``ScriptDevice``) writes the same draw as a script command.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from ..constants import (
    D3DFMT_INDEX16,
    D3DFVF_DIFFUSE,
    D3DFVF_NORMAL,
    D3DFVF_SPECULAR,
    D3DFVF_TEXCOUNT_SHIFT,
    D3DFVF_TEXTUREFORMAT1,
    D3DFVF_TEXTUREFORMAT2,
    D3DFVF_TEXTUREFORMAT3,
    D3DFVF_TEXTUREFORMAT4,
    D3DFVF_XYZ,
    D3DFVF_XYZRHW,
    D3DPT_TRIANGLELIST,
)
from ..structs import D3DCOLORVALUE, D3DLIGHT9, D3DMATERIAL9, D3DVECTOR

ZERO4 = (0.0, 0.0, 0.0, 0.0)
ZERO3 = (0.0, 0.0, 0.0)


# --- D3D9 values ------------------------------------------------------------------------------------
def make_material(
    diffuse: Sequence[float] = ZERO4,
    ambient: Sequence[float] = ZERO4,
    specular: Sequence[float] = ZERO4,
    emissive: Sequence[float] = ZERO4,
    power: float = 0.0,
) -> D3DMATERIAL9:
    """A D3DMATERIAL9 of (r, g, b, a) colours; what is not given is 0, as in a zeroed struct."""
    return D3DMATERIAL9(
        Diffuse=D3DCOLORVALUE(*diffuse),
        Ambient=D3DCOLORVALUE(*ambient),
        Specular=D3DCOLORVALUE(*specular),
        Emissive=D3DCOLORVALUE(*emissive),
        Power=power,
    )


def make_light(
    light_type: int,
    diffuse: Sequence[float] = ZERO4,
    specular: Sequence[float] = ZERO4,
    ambient: Sequence[float] = ZERO4,
    position: Sequence[float] = ZERO3,
    direction: Sequence[float] = ZERO3,
    range_: float = 0.0,
    falloff: float = 0.0,
    attenuation: Sequence[float] = ZERO3,
    theta: float = 0.0,
    phi: float = 0.0,
) -> D3DLIGHT9:
    """A D3DLIGHT9 of (r, g, b, a) colours and (x, y, z) vectors; what is not given is 0."""
    return D3DLIGHT9(
        Type=light_type,
        Diffuse=D3DCOLORVALUE(*diffuse),
        Specular=D3DCOLORVALUE(*specular),
        Ambient=D3DCOLORVALUE(*ambient),
        Position=D3DVECTOR(*position),
        Direction=D3DVECTOR(*direction),
        Range=range_,
        Falloff=falloff,
        Attenuation0=attenuation[0],
        Attenuation1=attenuation[1],
        Attenuation2=attenuation[2],
        Theta=theta,
        Phi=phi,
    )


def rgba_tuple(c: Any) -> tuple[float, float, float, float]:
    """The (r, g, b, a) of a D3DCOLORVALUE or D3DXCOLOR."""
    return (c.r, c.g, c.b, c.a)


def xyz_tuple(v: Any) -> tuple[float, float, float]:
    """The (x, y, z) of a D3DVECTOR or D3DXVECTOR3."""
    return (v.x, v.y, v.z)


# --- geometry -----------------------------------------------------------------------------------------
def grid(
    n: int, x0: float = -1.0, x1: float = 1.0, y0: float = -1.0, y1: float = 1.0
) -> tuple[np.ndarray, np.ndarray]:
    """An n x n quad grid in the xy plane: ((n+1)^2, 2) points and the triangle-list indices (uint16).

    Triangles wind clockwise on screen under an identity projection (D3D9's front faces).
    """
    xs = np.linspace(x0, x1, n + 1)
    ys = np.linspace(y0, y1, n + 1)
    points = np.array([(x, y) for y in ys for x in xs])
    indices = []
    for j in range(n):
        for i in range(n):
            a = j * (n + 1) + i
            indices += [a, a + n + 1, a + 1, a + 1, a + n + 1, a + n + 2]
    return points, np.array(indices, dtype=np.uint16)


def dome_normals(points: np.ndarray, k: float = 0.8, length: float = 1.0) -> np.ndarray:
    """Normals tilting outwards from the grid's centre, facing the viewer (-z), of the given length."""
    n = np.column_stack([points[:, 0] * k, points[:, 1] * k, -np.ones(len(points))])
    return length * n / np.linalg.norm(n, axis=1, keepdims=True)


def flat_normals(count: int) -> np.ndarray:
    """``count`` normals (0, 0, -1), facing the viewer."""
    return np.tile([0.0, 0.0, -1.0], (count, 1))


# --- vertex data and draws ----------------------------------------------------------------------------
def texcoord_size_bits(sizes: Sequence[int]) -> int:
    """The FVF bits of texture coordinate sets of these sizes (1 to 4 floats): D3DFVF_TEXn and
    D3DFVF_TEXCOORDSIZEm of each set."""
    format_of = {1: D3DFVF_TEXTUREFORMAT1, 2: D3DFVF_TEXTUREFORMAT2, 3: D3DFVF_TEXTUREFORMAT3,
                 4: D3DFVF_TEXTUREFORMAT4}
    bits = len(sizes) << D3DFVF_TEXCOUNT_SHIFT
    for index, size in enumerate(sizes):
        bits |= format_of[size] << (index * 2 + 16)
    return bits


def pack_vertices(positions: Any, normals: Any = None, diffuse: Any = None, specular: Any = None,
                  rhw: bool = False, texcoords: Sequence[Any] = ()) -> tuple[np.ndarray, int, int]:
    """(the vertices as DWORDs, their FVF, the stride in bytes), in FVF order.

    Positions are (x, y, z), or with ``rhw`` (x, y, z, rhw) (an RHW of 1 is added to three columns);
    normals (x, y, z); diffuse and specular D3DCOLORs; ``texcoords`` one (count, size) array of floats per
    texture coordinate set (size 1 to 4).
    """
    pos = np.asarray(positions, dtype=np.float32).reshape(len(positions), -1)
    columns = [pos.view(np.uint32)]
    fvf = D3DFVF_XYZRHW if rhw else D3DFVF_XYZ
    if rhw and pos.shape[1] == 3:
        columns.append(np.ones((len(pos), 1), np.float32).view(np.uint32))
    if normals is not None:
        fvf |= D3DFVF_NORMAL
        columns.append(np.asarray(normals, dtype=np.float32).reshape(-1, 3).view(np.uint32))
    for bit, colours in ((D3DFVF_DIFFUSE, diffuse), (D3DFVF_SPECULAR, specular)):
        if colours is not None:
            fvf |= bit
            columns.append(np.asarray(colours, dtype=np.uint32).reshape(-1, 1))
    sets = [np.asarray(t, dtype=np.float32).reshape(len(pos), -1) for t in texcoords]
    fvf |= texcoord_size_bits([t.shape[1] for t in sets])
    columns += [t.view(np.uint32) for t in sets]
    words = np.ascontiguousarray(np.concatenate(columns, axis=1))
    return words, int(fvf), 4 * words.shape[1]


def draw_indexed(device: Any, words: np.ndarray, fvf: int, stride: int, indices: Any) -> None:
    """SetFVF and DrawIndexedPrimitiveUP of a triangle list (16-bit indices from vertex 0)."""
    indices = np.ascontiguousarray(np.asarray(indices, dtype=np.uint16))
    device.SetFVF(fvf)
    device.DrawIndexedPrimitiveUP(
        D3DPT_TRIANGLELIST, 0, len(words), len(indices) // 3, indices, D3DFMT_INDEX16, words, stride
    )


def draw_triangles(device: Any, positions: Any, indices: Any, normals: Any = None, diffuse: Any = None,
                   specular: Any = None, rhw: bool = False) -> None:
    """An indexed triangle list of the vertices ``pack_vertices`` makes of these columns."""
    draw_indexed(device, *pack_vertices(positions, normals, diffuse, specular, rhw), indices)
