"""The .x files the mesh tests load, written here (no redistributable .x file is used): each is loaded by
real D3DX in mesh_probe.c (tests/oracle/capture_mesh.py) and by d3d9emu in tests/test_xfile.py."""

from __future__ import annotations

HEADER = "xof 0303txt 0032\n"

TEMPLATES = """template Vector {
 <3d82ab5e-62da-11cf-ab39-0020af71e433>
 FLOAT x;
 FLOAT y;
 FLOAT z;
}

template MeshFace {
 <3d82ab5f-62da-11cf-ab39-0020af71e433>
 DWORD nFaceVertexIndices;
 array DWORD faceVertexIndices[nFaceVertexIndices];
}

template Mesh {
 <3d82ab44-62da-11cf-ab39-0020af71e433>
 DWORD nVertices;
 array Vector vertices[nVertices];
 DWORD nFaces;
 array MeshFace faces[nFaces];
 [...]
}
"""

# One quad and one triangle, no normals, no materials: positions and faces only.
PLAIN = (
    HEADER
    + TEMPLATES
    + """
Mesh plain {
 5;
 0.0; 0.0; 0.0;,
 1.0; 0.0; 0.0;,
 1.0; 1.0; 0.0;,
 0.0; 1.0; 0.0;,
 2.0; 0.5; 0.5;;
 2;
 4;0,3,2,1;,
 3;1,2,4;;
}
"""
)

# A pentagon (fan triangulation), normals with their own indices (a vertex with two normals), texture
# coordinates, two materials (one textured), per-face material indices, comments of both kinds.
FULL = (
    HEADER
    + """// a comment
# another comment
Mesh full {
 6;
 0.0; 0.0; 0.0;,
 1.0; 0.0; 0.0;,
 1.5; 1.0; 0.0;,
 0.5; 1.5; 0.0;,
 -0.5; 1.0; 0.0;,
 0.5; 0.5; -1.0;;
 3;
 5;0,4,3,2,1;,
 3;0,1,5;,
 3;1,2,5;;
 MeshNormals {
  3;
  0.0; 0.0; -1.0;,
  0.0; -0.7071068; -0.7071068;,
  0.7071068; 0.0; -0.7071068;;
  3;
  5;0,0,0,0,0;,
  3;1,1,1;,
  3;2,2,2;;
 }
 MeshTextureCoords {
  6;
  0.0; 1.0;,
  1.0; 1.0;,
  1.0; 0.0;,
  0.5; 0.0;,
  0.0; 0.25;,
  0.5; 0.5;;
 }
 MeshMaterialList {
  2;
  3;
  1,
  0,
  1;
  Material red {
   1.0; 0.0; 0.0; 1.0;;
   20.0;
   0.5; 0.5; 0.5;;
   0.1; 0.0; 0.0;;
  }
  Material {
   0.25; 0.5; 0.75; 0.5;;
   8.0;
   1.0; 1.0; 1.0;;
   0.0; 0.0; 0.0;;
   TextureFilename {
    "stripes.bmp";
   }
  }
 }
}
"""
)

# Two meshes in frames: the outer frame translates and scales, the inner frame rotates 90 degrees about y;
# the second mesh has normals (transformed with the frames) and a material referenced by name.
FRAMES = (
    HEADER
    + """Material shared {
 0.0; 1.0; 0.0; 1.0;;
 5.0;
 0.0; 0.0; 0.0;;
 0.0; 0.0; 0.0;;
}
Frame outer {
 FrameTransformMatrix {
  2.0, 0.0, 0.0, 0.0,
  0.0, 2.0, 0.0, 0.0,
  0.0, 0.0, 2.0, 0.0,
  1.0, 2.0, 3.0, 1.0;;
 }
 Mesh first {
  3;
  0.0; 0.0; 0.0;,
  1.0; 0.0; 0.0;,
  0.0; 1.0; 0.0;;
  1;
  3;0,2,1;;
  MeshNormals {
   1;
   0.0; 0.0; -1.0;;
   1;
   3;0,0,0;;
  }
  MeshMaterialList {
   1;
   1;
   0;;
   Material {
    1.0; 1.0; 0.0; 1.0;;
    1.0;
    0.0; 0.0; 0.0;;
    0.0; 0.0; 0.0;;
   }
  }
 }
 Frame inner {
  FrameTransformMatrix {
   0.0, 0.0, -1.0, 0.0,
   0.0, 1.0, 0.0, 0.0,
   1.0, 0.0, 0.0, 0.0,
   0.0, 0.0, 0.0, 1.0;;
  }
  Mesh second {
   4;
   0.0; 0.0; 0.0;,
   1.0; 0.0; 0.0;,
   1.0; 1.0; 0.0;,
   0.0; 1.0; 0.0;;
   1;
   4;0,3,2,1;;
   MeshNormals {
    1;
    0.0; 0.0; -1.0;;
    1;
    4;0,0,0,0;;
   }
   MeshMaterialList {
    1;
    1;
    0;;
    { shared }
   }
  }
 }
}
"""
)

# Vertex colours and a material list with a single index for all faces (D3DX repeats the last one).
COLORS = (
    HEADER
    + """Mesh colours {
 4;
 0.0; 0.0; 0.0;,
 1.0; 0.0; 0.0;,
 1.0; 1.0; 0.0;,
 0.0; 1.0; 0.0;;
 2;
 3;0,3,2;,
 3;0,2,1;;
 MeshVertexColors {
  4;
  0; 1.0; 0.0; 0.0; 1.0;,
  1; 0.0; 1.0; 0.0; 1.0;,
  2; 0.0; 0.0; 1.0; 0.5;,
  3; 1.0; 1.0; 1.0; 0.0;;
 }
 MeshMaterialList {
  2;
  1;
  1;;
  Material {
   0.5; 0.5; 0.5; 1.0;;
   0.0;
   0.0; 0.0; 0.0;;
   0.0; 0.0; 0.0;;
  }
  Material {
   1.0; 1.0; 1.0; 1.0;;
   0.0;
   0.0; 0.0; 0.0;;
   0.0; 0.0; 0.0;;
  }
 }
}
"""
)

MALFORMED = {
    "bad_header": "xof 0303txt 0033\nMesh { 0;; 0;; }\n",
    "truncated": HEADER + "Mesh m {\n 3;\n 0.0; 0.0; 0.0;,\n 1.0; 0.0;",
    "face_index_out_of_range": HEADER + "Mesh m {\n 3;\n 0;0;0;,\n 1;0;0;,\n 0;1;0;;\n 1;\n 3;0,1,7;;\n}\n",
    "unbalanced_brace": HEADER + "Mesh m {\n 3;\n 0;0;0;,\n 1;0;0;,\n 0;1;0;;\n 1;\n 3;0,1,2;;\n",
    "no_mesh": HEADER + "Frame f {\n}\n",
    "letters_in_numbers": HEADER + "Mesh m {\n 3;\n 0;0;0;,\n 1;zero;0;,\n 0;1;0;;\n 1;\n 3;0,1,2;;\n}\n",
}

TEXT_FILES = {"plain": PLAIN, "full": FULL, "frames": FRAMES, "colors": COLORS}

# A strip of three quads whose middle vertices take normals 0, 1, then 0 again: the third corner reuses
# the vertex, the second gets a copy.
DUP_REUSE = (
    HEADER
    + """Mesh strip {
 4;
 0.0; 0.0; 0.0;,
 1.0; 0.0; 0.0;,
 1.0; 1.0; 0.0;,
 0.0; 1.0; 0.0;;
 3;
 3;0,3,2;,
 3;0,2,1;,
 3;2,1,0;;
 MeshNormals {
  2;
  0.0; 0.0; -1.0;,
  0.0; 0.0; 1.0;;
  3;
  3;0,0,0;,
  3;1,1,1;,
  3;0,0,0;;
 }
}
"""
)

_QUAD = """Mesh q {
 4;
 0.0; 0.0; 0.0;,
 1.0; 0.0; 0.0;,
 1.0; 1.0; 0.0;,
 0.0; 1.0; 0.0;;
 2;
 3;0,3,2;,
 3;0,2,1;;
"""

# Separators, case, line ends and number forms that real D3DX reads or refuses.
VARIANTS = {
    "wrong_separators": HEADER + _QUAD.replace("0.0; 0.0;,", "0.0, 0.0;;") + "}\n",
    "lowercase_mesh": HEADER + _QUAD.replace("Mesh q", "mesh q") + "}\n",
    "crlf": (HEADER + _QUAD + "}\n").replace("\n", "\r\n"),
    "float_exponent": HEADER + _QUAD.replace("1.0; 1.0; 0.0", "1.0e0; 10.0E-1; 0.0") + "}\n",
    "float_leading_dot": HEADER + _QUAD.replace("1.0; 1.0; 0.0", ".5; 1.0; 0.0") + "}\n",
    "float_trailing_dot": HEADER + _QUAD.replace("1.0; 1.0; 0.0", "1.; 1.0; 0.0") + "}\n",
    "float_negative_zero": HEADER + _QUAD.replace("1.0; 1.0; 0.0", "1.0; 1.0; -0.0") + "}\n",
    "vertex_colors": HEADER
    + _QUAD
    + """ MeshVertexColors {
  4;
  0; 1.0; 0.0; 0.0; 1.0;;
  1; 0.0; 1.0; 0.0; 1.0;;
  2; 0.0; 0.0; 1.0; 0.5;;
  3; 1.0; 1.0; 1.0; 0.0;;
 }
}
""",
    "texture_names": HEADER
    + _QUAD
    + """ MeshMaterialList {
  2;
  2;
  1,0;;
  Material {
   1.0; 1.0; 1.0; 1.0;;
   0.0;
   0.0; 0.0; 0.0;;
   0.0; 0.0; 0.0;;
   TextureFilename { "dir\\\\sub\\\\t.bmp"; }
  }
  Material {
   1.0; 1.0; 1.0; 1.0;;
   0.0;
   0.0; 0.0; 0.0;;
   0.0; 0.0; 0.0;;
   TextureFilename { ""; }
  }
 }
}
""",
    "dup_reuse": DUP_REUSE,
}

MALFORMED.update(
    {
        "no_separators": HEADER + "Mesh c {\n 4\n 0.0 0.0 0.0\n 1.0 0.0 0.0\n 1.0 1.0 0.0\n 0.0 1.0 0.0\n 2\n"
        " 3 0 3 2\n 3 0 2 1\n}\n",
        "integer_positions": HEADER + _QUAD.replace("1.0;", "1;") + "}\n",
        "fewer_faces_than_counted": HEADER + _QUAD.replace(" 2;\n 3;0,3,2", " 3;\n 3;0,3,2") + "}\n",
        "face_index_past_vertices": HEADER + _QUAD.replace("3;0,2,1;;", "3;0,2,9;;") + "}\n",
        "two_index_face": HEADER + _QUAD.replace("3;0,2,1;;", "2;0,2;;") + "}\n",
        "zero_faces": HEADER
        + "Mesh c {\n 3;\n 0.0; 0.0; 0.0;,\n 1.0; 0.0; 0.0;,\n 1.0; 1.0; 0.0;;\n 0;;\n}\n",
        "material_list_short": HEADER
        + _QUAD
        + """ MeshMaterialList {
  1;
  1;
  0;;
  Material {
   0.5; 0.5; 0.5; 1.0;;
   0.0;
   0.0; 0.0; 0.0;;
   0.0; 0.0; 0.0;;
  }
 }
}
""",
        "empty": HEADER,
    }
)

TEXT_FILES.update(VARIANTS)


def binary_files() -> dict[str, bytes]:
    """Binary .x files (``xof 0303bin 0032``) of some text files, written by d3d9emu's writer."""
    from d3d9emu.d3dx import xfile

    names = ("plain", "full", "dup_reuse", "vertex_colors")
    return {
        f"bin_{n}": xfile.write_xfile(xfile.parse_xfile(TEXT_FILES[n].encode()), binary=True) for n in names
    }


def saved_files(folder: str) -> dict[str, bytes]:
    """full.x loaded by d3d9emu and written back by its D3DXSaveMeshToX, as text and as binary."""
    import os

    from d3d9emu import (
        D3D_SDK_VERSION,
        D3DCREATE_SOFTWARE_VERTEXPROCESSING,
        D3DDEVTYPE_HAL,
        D3DPRESENT_PARAMETERS,
        D3DSWAPEFFECT_DISCARD,
        D3DXF_FILEFORMAT_BINARY,
        D3DXF_FILEFORMAT_TEXT,
        D3DXMESH_MANAGED,
        D3DXLoadMeshFromXInMemory,
        D3DXSaveMeshToX,
        Direct3DCreate9,
    )

    pp = D3DPRESENT_PARAMETERS(Windowed=1, SwapEffect=D3DSWAPEFFECT_DISCARD)
    device = Direct3DCreate9(D3D_SDK_VERSION).CreateDevice(
        0, D3DDEVTYPE_HAL, (16, 16), D3DCREATE_SOFTWARE_VERTEXPROCESSING, pp
    )
    data = FULL.encode()
    mesh, adjacency, materials, count = D3DXLoadMeshFromXInMemory(data, len(data), D3DXMESH_MANAGED, device)
    out = {}
    for name, fmt in (("saved_text", D3DXF_FILEFORMAT_TEXT), ("saved_binary", D3DXF_FILEFORMAT_BINARY)):
        path = os.path.join(folder, f"{name}.x")
        D3DXSaveMeshToX(path, mesh, adjacency, materials, None, count, fmt)
        with open(path, "rb") as handle:
            out[name] = handle.read()
    mesh.Release()
    device.Release()
    return out
