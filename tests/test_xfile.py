"""D3DXLoadMeshFromX and D3DXSaveMeshToX against real D3DX: every .x file of tests/oracle/xfiles.py was
loaded by the oracle's D3DXLoadMeshFromX (tests/oracle/capture_mesh.py); the vertex, index, attribute and
adjacency buffers and the materials it made are in tests/oracle/mesh_probe.txt, compared here bit for bit."""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from d3d9emu import (
    D3DERR_INVALIDCALL,
    D3DXERR_INVALIDDATA,
    D3DXF_FILEFORMAT_BINARY,
    D3DXF_FILEFORMAT_TEXT,
    D3DXMESH_MANAGED,
    D3DXMESH_SYSTEMMEM,
    E_FAIL,
    D3DError,
    D3DXLoadMeshFromX,
    D3DXLoadMeshFromXInMemory,
    D3DXSaveMeshToX,
)
from d3d9emu.d3dx import xfile

ORACLE = Path(__file__).resolve().parent / "oracle"
sys.path.insert(0, str(ORACLE))
import xfiles  # noqa: E402

# Files where Wine's D3DX is wrong, so not compared bit for bit (see the tests named after them):
# frames.x: Wine multiplies a parent frame's matrix before its child's and moves normals as points.
WINE_DIFFERS = {"frames"}


def probe_sections() -> dict[str, dict[str, Any]]:
    """The probe's output, one dict per file: key -> the rest of its line (materials: a list)."""
    sections: dict[str, dict[str, Any]] = {}
    current: dict[str, Any] = {}
    for line in (ORACLE / "mesh_probe.txt").read_text().splitlines():
        key, _, rest = line.partition(" ")
        if key == "file":
            current = {"materials": []}
            sections[rest.removesuffix(".x")] = current
        elif key == "material":
            current["materials"].append(rest)
        elif key == "special":
            name, _, value = rest.partition(" ")
            current[f"special {name}"] = value
        else:
            current[key] = rest
    return sections


SECTIONS = probe_sections()


def file_bytes(name: str, tmp_path: Path) -> bytes:
    texts = {**xfiles.TEXT_FILES, **xfiles.MALFORMED}
    if name in texts:
        return texts[name].encode()
    if name.startswith("bin_"):
        return xfiles.binary_files()[name]
    return xfiles.saved_files(str(tmp_path))[name]


def hexwords(array: np.ndarray, width: int) -> str:
    return " ".join(f"{int(v):0{width}x}" for v in array.reshape(-1))


def material_line(index: int, material: Any) -> str:
    m = material.MatD3D
    words = [str(index)]
    for name, c in (
        ("diffuse", m.Diffuse),
        ("ambient", m.Ambient),
        ("specular", m.Specular),
        ("emissive", m.Emissive),
    ):
        words += [name, hexwords(np.array([c.r, c.g, c.b, c.a], np.float32).view(np.uint32), 8)]
    words += ["power", hexwords(np.array([m.Power], np.float32).view(np.uint32), 8)]
    name = "(null)" if material.pTextureFilename is None else material.pTextureFilename
    return " ".join(words) + f" texture {name}"


LOADED = [n for n, s in SECTIONS.items() if n not in ("special", "missing") and s["load_hr"] == "00000000"]
REFUSED = [n for n, s in SECTIONS.items() if n not in ("special", "missing") and s["load_hr"] != "00000000"]


@pytest.mark.parametrize("name", LOADED)
def test_load_mesh_from_x_makes_what_real_d3dx_makes(device: Any, tmp_path: Path, name: str) -> None:
    want = SECTIONS[name]
    data = file_bytes(name, tmp_path)
    mesh, adjacency, materials, count = D3DXLoadMeshFromXInMemory(data, len(data), D3DXMESH_MANAGED, device)
    assert f"{mesh.GetFVF():08x}" == want["fvf"]
    assert mesh.GetNumBytesPerVertex() == int(want["bytes_per_vertex"])
    assert (mesh.GetNumVertices(), mesh.GetNumFaces()) == (int(want["num_vertices"]), int(want["num_faces"]))
    assert f"{mesh.GetOptions():08x}" == want["options"]
    declaration = [
        f"{e.Stream},{e.Offset},{e.Type},{e.Method},{e.Usage},{e.UsageIndex}"
        for e in mesh.GetDeclaration()[:-1]
    ]
    assert " ".join(declaration) == want["declaration"]
    assert hexwords(mesh.faces().astype(np.uint16), 4) == want["indices"]
    assert hexwords(mesh.attributes(), 8) == want["attributes"]
    assert len(mesh.GetAttributeTable()) == int(want["attribute_table"])
    assert count == int(want["num_materials"])
    assert [material_line(i, m) for i, m in enumerate(materials)] == want["materials"]
    if name not in WINE_DIFFERS:
        assert hexwords(mesh.vertex_bytes().view(np.uint32), 8) == want["vertices"]
        assert hexwords(adjacency, 8) == want["adjacency"]
    mesh.Release()


@pytest.mark.parametrize("name", REFUSED)
def test_load_mesh_from_x_refuses_what_real_d3dx_refuses(device: Any, tmp_path: Path, name: str) -> None:
    data = file_bytes(name, tmp_path)
    with pytest.raises(D3DError) as caught:
        D3DXLoadMeshFromXInMemory(data, len(data), D3DXMESH_MANAGED, device)
    assert f"{caught.value.hr & 0xFFFFFFFF:08x}" == SECTIONS[name]["load_hr"]
    assert "D3DXLoadMeshFromXInMemory" in str(caught.value)


def test_a_malformed_file_names_its_line(device: Any) -> None:
    data = xfiles.PLAIN.replace(" 1.0; 1.0; 0.0;,", " 1.0; one; 0.0;,").encode()
    line = xfiles.PLAIN.splitlines().index(" 1.0; 1.0; 0.0;,") + 1
    with pytest.raises(D3DError) as caught:
        D3DXLoadMeshFromXInMemory(data, len(data), D3DXMESH_MANAGED, device)
    assert caught.value.hr == E_FAIL
    assert f"line {line}:" in str(caught.value) and "'one'" in str(caught.value)


def test_a_truncated_binary_file_names_its_byte(device: Any) -> None:
    data = xfiles.binary_files()["bin_full"][:-7]
    with pytest.raises(D3DError) as caught:
        D3DXLoadMeshFromXInMemory(data, len(data), D3DXMESH_MANAGED, device)
    assert caught.value.hr == E_FAIL and "byte " in str(caught.value)


def test_every_prefix_of_a_file_fails_cleanly(device: Any) -> None:
    """No cut of a text or binary file makes a Python error escape from the reader."""
    for data in (xfiles.FULL.encode(), xfiles.binary_files()["bin_full"]):
        for cut in range(0, len(data) - 1, 7):
            with pytest.raises(D3DError):
                D3DXLoadMeshFromXInMemory(data[:cut], max(cut, 1), D3DXMESH_MANAGED, device)


def test_missing_file_is_d3dxerr_invaliddata(device: Any, tmp_path: Path) -> None:
    """D3D9: a file that does not exist gives D3DXERR_INVALIDDATA (oracle: mesh_probe missing.x)."""
    assert SECTIONS["missing"]["load_hr"] == f"{D3DXERR_INVALIDDATA:08x}"
    with pytest.raises(D3DError) as caught:
        D3DXLoadMeshFromX(str(tmp_path / "missing.x"), D3DXMESH_MANAGED, device)
    assert caught.value.hr == D3DXERR_INVALIDDATA


def test_load_from_memory_rejects_null_and_empty(device: Any) -> None:
    """D3D9: NULL memory or SizeOfMemory 0 is D3DERR_INVALIDCALL (Wine's d3dx9 test D3DXLoadMeshTest)."""
    data = xfiles.PLAIN.encode()
    for memory, size in ((None, len(data)), (data, 0)):
        with pytest.raises(D3DError) as caught:
            D3DXLoadMeshFromXInMemory(memory, size, D3DXMESH_MANAGED, device)
        assert caught.value.hr == D3DERR_INVALIDCALL
    with pytest.raises(D3DError) as caught:
        D3DXLoadMeshFromXInMemory(data, len(data), D3DXMESH_MANAGED, None)
    assert caught.value.hr == D3DERR_INVALIDCALL


def test_frames_multiply_child_before_parent_and_normals_take_the_inverse_transpose(device: Any) -> None:
    """frames.x's second mesh sits in frame inner (a quarter turn about y) inside frame outer (scale 2,
    then move by (1, 2, 3)): a vertex v lands at v @ inner @ outer, as D3D's row vectors compose (Wine
    computes v @ outer @ inner, oracle: mesh_probe frames.x). Normals go through the inverse transpose."""
    data = xfiles.FRAMES.encode()
    mesh, _, materials, count = D3DXLoadMeshFromXInMemory(data, len(data), D3DXMESH_MANAGED, device)
    rows = mesh.vertex_bytes().view(np.float32).reshape(-1, 6)
    # the first mesh: outer only
    assert rows[:3, :3].tolist() == [[1, 2, 3], [3, 2, 3], [1, 4, 3]]
    assert rows[0, 3:].tolist() == [0, 0, -0.5]
    # the second: (1, 0, 0) @ inner = (0, 0, -1); @ outer = (1, 2, 1)
    assert rows[3:, :3].tolist() == [[1, 2, 3], [1, 2, 1], [1, 4, 1], [1, 4, 3]]
    assert rows[3, 3:].tolist() == [0.5, 0, 0]
    assert count == 2 and materials[1].MatD3D.Diffuse.g == 1.0


def test_the_sdk_flags_give_a_system_memory_mesh(device: Any) -> None:
    data = xfiles.FULL.encode()
    mesh, *_ = D3DXLoadMeshFromXInMemory(data, len(data), D3DXMESH_SYSTEMMEM, device)
    assert mesh.GetOptions() == D3DXMESH_SYSTEMMEM


@pytest.mark.parametrize("fmt", [D3DXF_FILEFORMAT_TEXT, D3DXF_FILEFORMAT_BINARY])
def test_save_mesh_to_x_round_trips(device: Any, tmp_path: Path, fmt: int) -> None:
    """A saved mesh loads back (here and, tests above, in real D3DX: saved_text, saved_binary) with the
    same vertices, faces, attributes and materials."""
    data = xfiles.FULL.encode()
    mesh, adjacency, materials, count = D3DXLoadMeshFromXInMemory(data, len(data), D3DXMESH_MANAGED, device)
    path = tmp_path / "saved.x"
    assert D3DXSaveMeshToX(str(path), mesh, adjacency, materials, None, count, fmt) == 0
    assert path.read_bytes().startswith(
        b"xof 0303txt 0032" if fmt == D3DXF_FILEFORMAT_TEXT else b"xof 0303bin"
    )
    again, adjacency2, materials2, count2 = D3DXLoadMeshFromX(str(path), D3DXMESH_MANAGED, device)
    assert (again.vertex_bytes() == mesh.vertex_bytes()).all()
    assert (again.faces() == mesh.faces()).all() and (again.attributes() == mesh.attributes()).all()
    assert (adjacency2 == adjacency).all()
    assert count2 == count and materials2 == materials


def test_parser_reads_templates_references_and_unknown_objects() -> None:
    text = (
        xfiles.HEADER
        + xfiles.TEMPLATES
        + """
Material named { 1.0; 0.0; 0.0; 1.0;; 2.0; 0.0; 0.0; 0.0;; 0.0; 0.0; 0.0;; }
Header { 1; 0; 1; }
Mesh { 3; 0.0; 0.0; 0.0;, 1.0; 0.0; 0.0;, 0.0; 1.0; 0.0;; 1; 3; 0, 1, 2;;
  VertexDuplicationIndices { 3; 3; 0, 1, 2; }
  MeshMaterialList { 1; 1; 0;; { named } }
}
"""
    )
    (mesh,) = xfile.parse_xfile(text.encode())
    assert mesh.faces == [[0, 1, 2]] and mesh.materials[0].power == 2.0


def test_binary_and_text_files_read_alike() -> None:
    for name in ("full", "dup_reuse", "vertex_colors"):
        text = xfile.parse_xfile(xfiles.TEXT_FILES[name].encode())
        binary = xfile.parse_xfile(xfiles.binary_files()[f"bin_{name}"])
        assert [m.faces for m in text] == [m.faces for m in binary]
        assert all((a.positions == b.positions).all() for a, b in zip(text, binary, strict=True))
