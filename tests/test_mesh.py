"""ID3DXMesh made by D3DXCreateMeshFVF / D3DXCreateMesh against real D3DX: the "special" section of
tests/oracle/mesh_probe.txt (tests/oracle/mesh_probe.c) fills a 2x1 grid of four faces with attributes
1, 0, 1, 0 and records D3DXComputeNormals, GenerateAdjacency, CloneMeshFVF and OptimizeInplace(ATTRSORT)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pytest
from helpers import make_device

from d3d9emu import (
    D3DCLEAR_TARGET,
    D3DCOLOR_XRGB,
    D3DCULL_NONE,
    D3DDECL_END,
    D3DDECLTYPE_D3DCOLOR,
    D3DDECLTYPE_FLOAT2,
    D3DDECLTYPE_FLOAT3,
    D3DDECLUSAGE_COLOR,
    D3DDECLUSAGE_NORMAL,
    D3DDECLUSAGE_POSITION,
    D3DDECLUSAGE_TEXCOORD,
    D3DERR_INVALIDCALL,
    D3DFVF_DIFFUSE,
    D3DFVF_NORMAL,
    D3DFVF_TEX1,
    D3DFVF_XYZ,
    D3DFVF_XYZRHW,
    D3DLOCK_READONLY,
    D3DRS_CULLMODE,
    D3DRS_LIGHTING,
    D3DVERTEXELEMENT9,
    D3DXMESH_32BIT,
    D3DXMESH_MANAGED,
    D3DXMESHOPT_ATTRSORT,
    D3DError,
    D3DXComputeNormals,
    D3DXCreateMesh,
    D3DXCreateMeshFVF,
)

PROBE = Path(__file__).resolve().parent / "oracle" / "mesh_probe.txt"
GRID = np.array([[0, 0, 0], [1, 0, 0.5], [2, 0, 0], [0, 1, 0], [1, 1, 1], [2, 1, 0.25]], np.float32)
GRID_FACES = np.array([0, 3, 1, 1, 3, 4, 1, 4, 2, 2, 4, 5], np.uint16)
GRID_ATTRIBUTES = [1, 0, 1, 0]
FVF = D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_TEX1


def special() -> list[tuple[str, str]]:
    lines = PROBE.read_text().split("file special\n", 1)[1].splitlines()
    return [tuple(line.split(" ", 1)) if " " in line else (line, "") for line in lines]  # type: ignore[misc]


def blocks() -> dict[str, dict[str, str]]:
    """Each dumped mesh of the special section under the check that preceded it."""
    out: dict[str, dict[str, str]] = {}
    current: dict[str, str] = {}
    for key, value in special():
        if key == "special":
            current = {"hr": value.split(" ")[-1]}
            out[value.split(" ")[0]] = current
        else:
            current[key] = value
    return out


BLOCKS = blocks()


def words(array: np.ndarray) -> str:
    return " ".join(f"{int(v):08x}" for v in np.asarray(array).reshape(-1))


def grid_mesh(device: Any, fvf: int = FVF) -> Any:
    mesh = D3DXCreateMeshFVF(4, 6, D3DXMESH_MANAGED, fvf, device)
    vertices = mesh.LockVertexBuffer(0).view(np.uint8).reshape(6, -1)
    stride = mesh.GetNumBytesPerVertex()
    vertices[:] = 0
    vertices[:, :12] = GRID.view(np.uint8).reshape(6, 12)
    if fvf & D3DFVF_TEX1:
        uv = np.c_[GRID[:, 0] / 2, GRID[:, 1]].astype(np.float32)
        vertices[:, stride - 8 :] = uv.view(np.uint8).reshape(6, 8)
    mesh.UnlockVertexBuffer()
    mesh.LockIndexBuffer(0)[:] = GRID_FACES
    mesh.UnlockIndexBuffer()
    mesh.LockAttributeBuffer(0)[:] = GRID_ATTRIBUTES
    mesh.UnlockAttributeBuffer()
    return mesh


def test_a_new_mesh_reads_as_real_d3dx_s(device: Any) -> None:
    mesh = grid_mesh(device)
    want = BLOCKS["fresh"]
    assert words(mesh.vertex_bytes().view(np.uint32)) == want["vertices"]
    assert f"{mesh.GetOptions():08x}" == want["options"] and mesh.GetNumBytesPerVertex() == 32
    assert mesh.GetAttributeTable() == []


def test_compute_normals_weights_by_angle_as_real_d3dx(device: Any) -> None:
    """D3D9: the normals are angle-weighted (oracle: mesh_probe special compute_normals).
    Tolerance: 2 ulps of float32 (the oracle sums in float32, this in float64)."""
    mesh = grid_mesh(device)
    assert D3DXComputeNormals(mesh, None) == 0
    got = mesh.vertex_bytes().view(np.float32).reshape(6, 8)
    want = np.array([int(w, 16) for w in BLOCKS["compute_normals"]["vertices"].split()], np.uint32)
    want = want.view(np.float32).reshape(6, 8)
    assert np.abs(got - want).max() <= 2.5e-7
    assert (got[:, :3] == want[:, :3]).all() and (got[:, 6:] == want[:, 6:]).all()


def test_compute_normals_needs_normals(device: Any) -> None:
    assert BLOCKS["compute_normals_without_normal"]["hr"] == f"{D3DERR_INVALIDCALL:08x}"
    with pytest.raises(D3DError) as caught:
        D3DXComputeNormals(grid_mesh(device, D3DFVF_XYZ))
    assert caught.value.hr == D3DERR_INVALIDCALL


def test_generate_adjacency_as_real_d3dx(device: Any) -> None:
    assert words(grid_mesh(device).GenerateAdjacency(0.0)) == BLOCKS["generate_adjacency"]["adjacency"]


def test_clone_mesh_fvf_copies_shared_components_and_zeroes_the_rest(device: Any) -> None:
    clone = grid_mesh(device).CloneMeshFVF(
        D3DXMESH_MANAGED | D3DXMESH_32BIT, D3DFVF_XYZ | D3DFVF_DIFFUSE, device
    )
    want = BLOCKS["clone_fvf"]
    assert f"{clone.GetFVF():08x}" == want["fvf"] and f"{clone.GetOptions():08x}" == want["options"]
    assert words(clone.vertex_bytes().view(np.uint32)) == want["vertices"]
    assert words(clone.faces()) == want["indices"]
    assert words(clone.attributes()) == want["attributes"]


def test_optimize_inplace_attrsort_sorts_faces_and_builds_the_table(device: Any) -> None:
    mesh = grid_mesh(device)
    mesh.OptimizeInplace(D3DXMESHOPT_ATTRSORT, None, None, None, None)
    want = BLOCKS["optimize_attrsort"]
    assert " ".join(f"{int(v):04x}" for v in mesh.faces().reshape(-1)) == want["indices"]
    table = [
        f"{e.AttribId} {e.FaceStart} {e.FaceCount} {e.VertexStart} {e.VertexCount}"
        for e in mesh.GetAttributeTable()
    ]
    assert table == ["0 0 2 1 5", "1 2 2 0 5"]


def test_an_attribute_lock_that_may_write_drops_the_attribute_table(device: Any) -> None:
    """D3D9: oracle mesh_probe special attribute_table_after_attribute_lock."""
    mesh = grid_mesh(device)
    mesh.OptimizeInplace(D3DXMESHOPT_ATTRSORT)
    mesh.LockAttributeBuffer(D3DLOCK_READONLY)
    assert len(mesh.GetAttributeTable()) == 2
    mesh.LockAttributeBuffer(0)
    mesh.UnlockAttributeBuffer()
    assert mesh.GetAttributeTable() == [] and int(BLOCKS["attribute_table_after_attribute_lock"]["hr"]) == 0


def test_create_mesh_with_a_declaration_that_an_fvf_stands_for(device: Any) -> None:
    declaration = [
        D3DVERTEXELEMENT9(0, 0, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_POSITION, 0),
        D3DVERTEXELEMENT9(0, 12, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_NORMAL, 0),
        D3DVERTEXELEMENT9(0, 24, D3DDECLTYPE_D3DCOLOR, 0, D3DDECLUSAGE_COLOR, 0),
        D3DVERTEXELEMENT9(0, 28, D3DDECLTYPE_FLOAT2, 0, D3DDECLUSAGE_TEXCOORD, 0),
        D3DDECL_END(),
    ]
    mesh = D3DXCreateMesh(2, 4, D3DXMESH_MANAGED, declaration, device)
    want = BLOCKS["create_mesh_decl"]
    assert f"{mesh.GetFVF():08x}" == want["fvf"] and mesh.GetNumBytesPerVertex() == 36
    assert mesh.GetDeclaration() == declaration
    swapped = [declaration[1], declaration[0], *declaration[2:]]
    swapped[0] = D3DVERTEXELEMENT9(0, 0, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_NORMAL, 0)
    # any declaration makes a mesh now: one no FVF stands for has GetFVF 0 (D3DXFVFFromDeclarator fails)
    declared = D3DXCreateMesh(2, 4, D3DXMESH_MANAGED, swapped, device)
    assert declared.GetFVF() == 0 and declared.GetNumBytesPerVertex() == 36
    assert declared.GetDeclaration() == swapped


@pytest.mark.parametrize(
    ("check", "args"),
    [
        ("create_mesh_fvf_zero_faces", (0, 4)),
        ("create_mesh_fvf_zero_vertices", (2, 0)),
    ],
)
def test_create_mesh_fvf_rejects_what_real_d3dx_rejects(
    device: Any, check: str, args: tuple[int, int]
) -> None:
    assert BLOCKS[check]["hr"] == f"{D3DERR_INVALIDCALL:08x}"
    with pytest.raises(D3DError) as caught:
        D3DXCreateMeshFVF(*args, D3DXMESH_MANAGED, D3DFVF_XYZ, device)
    assert caught.value.hr == D3DERR_INVALIDCALL
    with pytest.raises(D3DError):
        D3DXCreateMeshFVF(2, 4, D3DXMESH_MANAGED, D3DFVF_XYZ, None)


@pytest.mark.parametrize("backend", ["gl", "reference"])
@pytest.mark.parametrize("sorted_first", [False, True])
def test_draw_subset_draws_only_the_faces_of_its_attribute(backend: str, sorted_first: bool) -> None:
    """Two screen-space quads (faces 0-1 attribute 1 at the left, faces 2-3 attribute 0 at the right):
    DrawSubset(0) fills only the right one, by scanning or through the attribute table. Exact pixels,
    probed away from edges."""
    device = make_device(32, 16, backend=backend)
    device.SetRenderState(D3DRS_LIGHTING, 0)
    device.SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE)
    mesh = D3DXCreateMeshFVF(4, 8, D3DXMESH_MANAGED, D3DFVF_XYZRHW | D3DFVF_DIFFUSE, device)
    rows = mesh.LockVertexBuffer(0)
    for i, (x0, x1) in enumerate(((0, 16), (16, 32))):
        rows[4 * i : 4 * i + 4].position = [(x0, 0, 0.5), (x1, 0, 0.5), (x1, 16, 0.5), (x0, 16, 0.5)]
        rows[4 * i : 4 * i + 4].rhw = 1.0
        rows[4 * i : 4 * i + 4].diffuse = 0xFF00FF00
    mesh.UnlockVertexBuffer()
    mesh.LockIndexBuffer(0)[:] = [0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7]
    mesh.UnlockIndexBuffer()
    mesh.LockAttributeBuffer(0)[:] = [1, 1, 0, 0]
    mesh.UnlockAttributeBuffer()
    if sorted_first:
        mesh.OptimizeInplace(D3DXMESHOPT_ATTRSORT)
    device.Clear(0, None, D3DCLEAR_TARGET, D3DCOLOR_XRGB(0, 0, 0), 1.0, 0)
    device.BeginScene()
    assert mesh.DrawSubset(0) == 0
    assert mesh.DrawSubset(7) == 0  # no such faces: nothing drawn
    device.EndScene()
    image = np.asarray(device.GetBackBuffer(0, 0, 0).to_image().convert("RGB"))
    assert tuple(image[8, 8]) == (0, 0, 0)
    assert tuple(image[8, 24]) == (0, 255, 0)


def test_draw_subset_sees_attributes_written_through_a_lock() -> None:
    """DrawSubset's cached face runs follow LockAttributeBuffer writes: after moving every face to
    attribute 1, subset 0 draws nothing and subset 1 draws the whole box."""
    from d3d9emu.constants import D3DCLEAR_TARGET, D3DCULL_NONE, D3DRS_CULLMODE, D3DRS_LIGHTING
    from d3d9emu.d3dx import D3DXCreateBox
    from d3d9emu.headless import headless_device

    device = headless_device(32, 32, "reference")
    device.SetRenderState(D3DRS_LIGHTING, 0)
    device.SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE)
    box = D3DXCreateBox(device, 1.0, 1.0, 1.0)

    def drawn(subset: int) -> int:
        device.Clear(0, None, D3DCLEAR_TARGET, 0xFF000000, 1.0, 0)
        device.BeginScene()
        box.DrawSubset(subset)
        device.EndScene()
        return int((device.GetRenderTarget(0).to_array()[:, :, :3] != 0).any(axis=2).sum())

    assert drawn(0) > 0 and drawn(1) == 0
    box.LockAttributeBuffer(0)[:] = 1
    box.UnlockAttributeBuffer()
    assert drawn(0) == 0 and drawn(1) > 0
    device.Release()
