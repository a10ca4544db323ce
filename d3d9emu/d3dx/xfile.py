"""The DirectX .x file format: a reader of text and binary files (``xof 0303txt 0032``, ``xof 0303bin
0032``; 64-bit floats too) into the meshes and materials D3DXLoadMeshFromX needs, and a writer of both.

The reader turns either format into one stream of tokens (names, strings, integers, floats, braces,
separators, GUIDs), then reads the data objects of the templates D3DXLoadMeshFromX uses: Frame,
FrameTransformMatrix, Mesh, MeshNormals, MeshTextureCoords, MeshVertexColors, MeshMaterialList, Material,
TextureFilename and references to named objects (``{ name }``); template definitions and every other
object are skipped whole. Everything it cannot read raises :class:`XFileError` with the line (text) or byte
offset (binary) where it stopped: never a Python error from inside the reader.

Facts (each checked on the oracle, real D3DX: tests/oracle/mesh_probe.txt): template names are matched
without regard to case; ``,`` and ``;`` are interchangeable separators, but values must be separated by one
(``0.0 0.0 0.0`` fails); a FLOAT is written with a decimal point (``1;`` for a FLOAT fails); ``//`` and ``#``
start comments; a float has digits before its point and no exponent (``1.`` reads, ``.5`` and ``1.0e0`` do
not); a string is kept as written, backslashes included, and ``""`` is an empty name, not NULL.
"""

from __future__ import annotations

import re
import struct
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..constants import D3DERR_INVALIDCALL, E_FAIL

__all__ = [
    "XFileError",
    "XMaterial",
    "XMesh",
    "parse_xfile",
    "write_xfile",
]

TOKEN_NAME = 1
TOKEN_STRING = 2
TOKEN_INTEGER = 3
TOKEN_GUID = 5
TOKEN_INTEGER_LIST = 6
TOKEN_FLOAT_LIST = 7
TOKEN_OBRACE = 10
TOKEN_CBRACE = 11
TOKEN_OPAREN = 12
TOKEN_CPAREN = 13
TOKEN_OBRACKET = 14
TOKEN_CBRACKET = 15
TOKEN_OANGLE = 16
TOKEN_CANGLE = 17
TOKEN_DOT = 18
TOKEN_COMMA = 19
TOKEN_SEMICOLON = 20
TOKEN_TEMPLATE = 31
# Keyword tokens of binary template definitions (WORD .. ARRAY): skipped with the template.
_KEYWORDS = {
    40: "WORD",
    41: "DWORD",
    42: "FLOAT",
    43: "DOUBLE",
    44: "CHAR",
    45: "UCHAR",
    46: "SWORD",
    47: "SDWORD",
    48: "VOID",
    49: "LPSTR",
    50: "UNICODE",
    51: "CSTRING",
    52: "ARRAY",
}
_PUNCTUATION = {
    TOKEN_OBRACE: "{",
    TOKEN_CBRACE: "}",
    TOKEN_OPAREN: "(",
    TOKEN_CPAREN: ")",
    TOKEN_OBRACKET: "[",
    TOKEN_CBRACKET: "]",
    TOKEN_OANGLE: "<",
    TOKEN_CANGLE: ">",
    TOKEN_DOT: ".",
    TOKEN_COMMA: ",",
    TOKEN_SEMICOLON: ";",
}


DXFILEERR_BADFILEFLOATSIZE = 0x8876035F


class XFileError(ValueError):
    """A .x file D3DX cannot read; ``where`` is ``line N`` or ``byte N``."""

    def __init__(self, where: str, message: str, hr: int = E_FAIL) -> None:
        super().__init__(f"{where}: {message}")
        self.where = where
        self.hr = hr


@dataclass
class XMaterial:
    """A Material data object: faceColor (RGBA), power, specularColor and emissiveColor (RGB)."""

    face_color: tuple[float, float, float, float]
    power: float
    specular: tuple[float, float, float]
    emissive: tuple[float, float, float]
    texture_filename: str | None = None


@dataclass
class XMesh:
    """A Mesh data object with the transform of the frames around it (row vectors: v' = v @ transform)."""

    positions: np.ndarray  # (N, 3) float32
    faces: list[list[int]]
    transform: np.ndarray = field(default_factory=lambda: np.eye(4, dtype=np.float32))
    normals: np.ndarray | None = None  # (M, 3) float32
    face_normals: list[list[int]] | None = None
    texcoords: np.ndarray | None = None  # (N, 2) float32
    colors: np.ndarray | None = None  # (N,) uint32 D3DCOLOR
    material_indices: list[int] | None = None
    materials: list[XMaterial] = field(default_factory=list)


@dataclass
class _Token:
    kind: str  # "name", "string", "int", "float", "guid", or the punctuation itself ("{", ";", ...)
    value: Any
    where: str


_TEXT_TOKEN = re.compile(
    r"""(?P<space>[ \t\r\n]+)|(?P<comment>(//|\#)[^\n]*)|(?P<guid><[0-9A-Fa-f-]+>)|"""
    r"""(?P<string>"[^"]*")|(?P<float>[+-]?\d+\.\d*)|(?P<int>[+-]?\d+)|"""
    r"""(?P<name>[A-Za-z_][A-Za-z0-9_.\-]*)|(?P<punct>[{}()\[\]<>,;.])"""
)


def _text_tokens(text: str) -> list[_Token]:
    tokens: list[_Token] = []
    line, pos = 1, 0
    while pos < len(text):
        match = _TEXT_TOKEN.match(text, pos)
        if match is None:
            raise XFileError(f"line {line}", f"unexpected character {text[pos]!r}")
        kind, value = match.lastgroup, match.group()
        where = f"line {line}"
        if kind == "guid":
            tokens.append(_Token("guid", value[1:-1], where))
        elif kind == "string":
            tokens.append(_Token("string", value[1:-1], where))
        elif kind == "float":
            tokens.append(_Token("float", float(value), where))
        elif kind == "int":
            tokens.append(_Token("int", int(value), where))
        elif kind == "name":
            tokens.append(_Token("name", value, where))
        elif kind == "punct":
            tokens.append(_Token(value, value, where))
        line += value.count("\n")
        pos = match.end()
    tokens.append(_Token("end", None, f"line {line}"))
    return tokens


def _binary_tokens(data: bytes, float_size: int) -> list[_Token]:
    tokens: list[_Token] = []
    pos = 16
    float_format = "<d" if float_size == 64 else "<f"
    float_bytes = 8 if float_size == 64 else 4

    def take(count: int) -> bytes:
        nonlocal pos
        if pos + count > len(data):
            raise XFileError(f"byte {pos}", "the file ends inside a token")
        chunk = data[pos : pos + count]
        pos += count
        return chunk

    def dword() -> int:
        return int(struct.unpack("<I", take(4))[0])

    while pos < len(data):
        where = f"byte {pos}"
        if pos + 2 > len(data):
            raise XFileError(where, "the file ends inside a token")
        token = int(struct.unpack("<H", take(2))[0])
        if token == TOKEN_NAME:
            tokens.append(_Token("name", take(dword()).decode("latin-1"), where))
        elif token == TOKEN_STRING:
            tokens.append(_Token("string", take(dword()).decode("latin-1"), where))
            end = int(struct.unpack("<H", take(2))[0])
            if end not in (TOKEN_COMMA, TOKEN_SEMICOLON):
                raise XFileError(where, "a string must end with a comma or semicolon token")
            tokens.append(_Token(_PUNCTUATION[end], None, where))
        elif token == TOKEN_INTEGER:
            tokens.append(_Token("int", dword(), where))
        elif token == TOKEN_GUID:
            tokens.append(_Token("guid", take(16).hex(), where))
        elif token == TOKEN_INTEGER_LIST:
            for _ in range(dword()):
                tokens.append(_Token("int", dword(), where))
                tokens.append(_Token(",", None, where))
        elif token == TOKEN_FLOAT_LIST:
            for _ in range(dword()):
                tokens.append(
                    _Token("float", float(struct.unpack(float_format, take(float_bytes))[0]), where)
                )
                tokens.append(_Token(",", None, where))
        elif token in _PUNCTUATION:
            tokens.append(_Token(_PUNCTUATION[token], None, where))
        elif token == TOKEN_TEMPLATE:
            tokens.append(_Token("name", "template", where))
        elif token in _KEYWORDS:
            tokens.append(_Token("name", _KEYWORDS[token], where))
        else:
            raise XFileError(where, f"unknown binary token {token}")
    tokens.append(_Token("end", None, f"byte {pos}"))
    return tokens


class _Reader:
    """Reads data objects from the token stream."""

    def __init__(self, tokens: list[_Token]) -> None:
        self.tokens = tokens
        self.pos = 0
        self.named_materials: dict[str, XMaterial] = {}

    def peek(self) -> _Token:
        return self.tokens[self.pos]

    def next(self) -> _Token:
        token = self.tokens[self.pos]
        if token.kind == "end":
            raise XFileError(token.where, "the file ends inside a data object")
        self.pos += 1
        return token

    def expect(self, kind: str) -> _Token:
        token = self.next()
        if token.kind != kind:
            raise XFileError(token.where, f"expected {kind!r}, found {self._show(token)}")
        return token

    @staticmethod
    def _show(token: _Token) -> str:
        return "the end of the file" if token.kind == "end" else f"{token.kind} {token.value!r}"

    def separators(self, required: bool) -> None:
        token = self.peek()
        if required and token.kind not in (",", ";"):
            raise XFileError(token.where, f"expected ',' or ';' after a value, found {self._show(token)}")
        while self.peek().kind in (",", ";"):
            self.pos += 1

    def integer(self) -> int:
        token = self.next()
        if token.kind != "int":
            raise XFileError(token.where, f"expected an integer, found {self._show(token)}")
        self.separators(required=True)
        return int(token.value) & 0xFFFFFFFF

    def real(self) -> float:
        token = self.next()
        # D3D9: a FLOAT written without a decimal point ("1;") fails to load (oracle: mesh_probe
        # int_positions); binary FLOAT_LIST values are floats already.
        if token.kind != "float":
            raise XFileError(
                token.where, f"expected a FLOAT (with a decimal point), found {self._show(token)}"
            )
        self.separators(required=True)
        return float(np.float32(token.value))  # D3DX keeps every FLOAT as a 32-bit float

    def string(self) -> str:
        token = self.next()
        if token.kind != "string":
            raise XFileError(token.where, f"expected a string, found {self._show(token)}")
        self.separators(required=True)
        return str(token.value)

    def reals(self, count: int) -> list[float]:
        return [self.real() for _ in range(count)]

    def open_object(self) -> tuple[str, str | None]:
        """Reads ``Identifier [name] [<guid>] {`` and returns (identifier, name)."""
        ident = self.expect("name")
        name = None
        if self.peek().kind == "name":
            name = str(self.next().value)
        if self.peek().kind == "guid":
            self.pos += 1
        self.expect("{")
        if self.peek().kind == "guid":
            self.pos += 1
        return str(ident.value), name

    def skip_object_body(self) -> None:
        """Skips to the ``}`` closing an object whose ``{`` was read."""
        depth = 1
        while depth:
            token = self.next()
            if token.kind == "{":
                depth += 1
            elif token.kind == "}":
                depth -= 1

    def close(self) -> None:
        self.separators(required=False)
        self.expect("}")

    # --- objects -------------------------------------------------------------------------------------

    def material_body(self) -> XMaterial:
        face = tuple(self.reals(4))
        self.separators(required=False)
        power = self.real()
        specular = tuple(self.reals(3))
        self.separators(required=False)
        emissive = tuple(self.reals(3))
        self.separators(required=False)
        material = XMaterial(face, power, specular, emissive)  # type: ignore[arg-type]
        while self.peek().kind != "}":
            ident, _ = self.open_object()
            if ident.lower() == "texturefilename":
                material.texture_filename = self.string()
                self.close()
            else:
                self.skip_object_body()
        self.expect("}")
        return material

    def reference(self) -> str:
        """Reads ``{ name [<guid>] }`` after its ``{``."""
        token = self.next()
        if token.kind == "guid":
            name = ""
        elif token.kind == "name":
            name = str(token.value)
            if self.peek().kind == "guid":
                self.pos += 1
        else:
            raise XFileError(
                token.where, f"expected a reference to a named object, found {self._show(token)}"
            )
        self.expect("}")
        return name

    def face_list(self, count_vertices: int | None, what: str) -> list[list[int]]:
        count = self.integer()
        faces = []
        for _ in range(count):
            where = self.peek().where
            n = self.integer()
            indices = [self.integer() for _ in range(n)]
            if n < 3:
                raise XFileError(where, f"a {what} face has {n} indices (3 or more needed)")
            if count_vertices is not None and max(indices) >= count_vertices:
                raise XFileError(
                    where, f"a {what} face index {max(indices)} is past the {count_vertices} entries"
                )
            faces.append(indices)
        self.separators(required=False)
        return faces

    def mesh_body(self, transform: np.ndarray) -> XMesh:
        where = self.peek().where
        count = self.integer()
        positions = np.array([self.reals(3) for _ in range(count)], dtype=np.float32).reshape(-1, 3)
        self.separators(required=False)
        faces = self.face_list(count, "Mesh")
        if not faces:
            # D3D9: a mesh of no faces is D3DERR_INVALIDCALL (oracle: mesh_probe zero_faces).
            raise XFileError(where, "the mesh has no faces", D3DERR_INVALIDCALL)
        mesh = XMesh(positions, faces, transform)
        while self.peek().kind != "}":
            if self.peek().kind == "{":
                self.pos += 1
                self.reference()
                continue
            ident, _ = self.open_object()
            kind = ident.lower()
            if kind == "meshnormals":
                n = self.integer()
                mesh.normals = np.array([self.reals(3) for _ in range(n)], dtype=np.float32).reshape(-1, 3)
                self.separators(required=False)
                at = self.peek().where
                mesh.face_normals = self.face_list(n, "MeshNormals")
                if [len(f) for f in mesh.face_normals] != [len(f) for f in faces]:
                    raise XFileError(at, "MeshNormals' faces do not match the mesh's faces")
                self.close()
            elif kind == "meshtexturecoords":
                at = self.peek().where
                n = self.integer()
                if n != count:
                    raise XFileError(at, f"{n} texture coordinates for {count} vertices")
                mesh.texcoords = np.array([self.reals(2) for _ in range(n)], dtype=np.float32).reshape(-1, 2)
                self.close()
            elif kind == "meshvertexcolors":
                n = self.integer()
                colors = np.zeros(count, dtype=np.uint32)
                for _ in range(n):
                    at = self.peek().where
                    index = self.integer()
                    rgba = self.reals(4)
                    self.separators(required=False)
                    if index >= count:
                        raise XFileError(at, f"vertex colour index {index} is past the {count} vertices")
                    colors[index] = _d3dcolor(rgba)
                mesh.colors = colors
                self.close()
            elif kind == "meshmateriallist":
                self.material_list(mesh)
            else:
                self.skip_object_body()
        self.expect("}")
        return mesh

    def material_list(self, mesh: XMesh) -> None:
        count = self.integer()
        at = self.peek().where
        n = self.integer()
        indices = [self.integer() for _ in range(n)]
        self.separators(required=False)
        # D3D9: fewer face indexes than faces fails to load (oracle: mesh_probe v_ml1).
        if n != len(mesh.faces):
            raise XFileError(at, f"MeshMaterialList has {n} face indexes for {len(mesh.faces)} faces")
        materials: list[XMaterial] = []
        while self.peek().kind != "}":
            token = self.peek()
            if token.kind == "{":
                self.pos += 1
                name = self.reference()
                if name.lower() not in self.named_materials:
                    raise XFileError(token.where, f"no Material named {name!r}")
                materials.append(self.named_materials[name.lower()])
                continue
            ident, name = self.open_object()
            if ident.lower() == "material":
                material = self.material_body()
                materials.append(material)
                if name:
                    self.named_materials[name.lower()] = material
            else:
                self.skip_object_body()
        self.expect("}")
        if len(materials) != count:
            raise XFileError(at, f"MeshMaterialList names {count} materials and holds {len(materials)}")
        if indices and max(indices) >= count:
            raise XFileError(at, f"material index {max(indices)} is past the {count} materials")
        mesh.material_indices = indices
        mesh.materials = materials

    def objects(self, transform: np.ndarray, meshes: list[XMesh], inside_frame: bool) -> None:
        """Reads objects up to the end of the file or the ``}`` of the frame being read."""
        frame_transform = transform
        while True:
            token = self.peek()
            if token.kind == "end":
                if inside_frame:
                    raise XFileError(token.where, "the file ends inside a Frame")
                return
            if token.kind == "}" and inside_frame:
                self.pos += 1
                return
            if token.kind == "name" and str(token.value) == "template":
                self.pos += 1
                self.expect("name")
                self.expect("{")
                self.skip_object_body()
                continue
            if token.kind == "{":
                self.pos += 1
                self.reference()
                continue
            ident, name = self.open_object()
            kind = ident.lower()
            if kind == "mesh":
                meshes.append(self.mesh_body(frame_transform))
            elif kind == "frame":
                self.objects(frame_transform, meshes, inside_frame=True)
            elif kind == "frametransformmatrix" and inside_frame:
                local = np.array(self.reals(16), dtype=np.float32).reshape(4, 4)
                self.close()
                # D3D9: a frame's meshes are moved by its FrameTransformMatrix times its parents' (row
                # vectors); a second matrix in a frame multiplies in for the meshes after it (Wine's
                # d3dx9 test D3DXLoadMeshTest framed_xfile, passing on Windows: "frame transforms
                # accumulate"). Wine multiplies parent before child (oracle: mesh_probe frames.x).
                frame_transform = (local.astype(np.float64) @ frame_transform.astype(np.float64)).astype(
                    np.float32
                )
            elif kind == "material":
                material = self.material_body()
                if name:
                    self.named_materials[name.lower()] = material
            else:
                self.skip_object_body()


def _d3dcolor(rgba: list[float]) -> int:
    channels = [min(max(c, 0.0), 1.0) for c in rgba]
    r, g, b, a = (int(c * 255.0 + 0.5) for c in channels)
    return (a << 24) | (r << 16) | (g << 8) | b


def parse_xfile(data: bytes) -> list[XMesh]:
    """The meshes of a .x file, in file order, each with the frames' transform; raises XFileError."""
    if len(data) < 16 or data[:4] != b"xof ":
        raise XFileError("byte 0", "not a .x file (it must start with 'xof ')")
    version, fmt, float_size = data[4:8], data[8:12], data[12:16]
    if not version.isdigit():
        raise XFileError("byte 4", f"bad version {version!r}")
    if float_size not in (b"0032", b"0064"):
        # D3D9: Wine's D3DX returns its .x reader's DXFILEERR_BADFILEFLOATSIZE (0x8876035F) here (oracle:
        # mesh_probe bad_header); what Windows returns is not known.
        raise XFileError(
            "byte 12", f"bad float size {float_size!r} (0032 or 0064)", DXFILEERR_BADFILEFLOATSIZE
        )
    if fmt == b"txt ":
        tokens = _text_tokens(data[16:].decode("latin-1"))
    elif fmt == b"bin ":
        tokens = _binary_tokens(data, 64 if float_size == b"0064" else 32)
    else:
        raise XFileError("byte 8", f"unsupported format {fmt!r} (txt or bin; compressed files are not read)")
    reader = _Reader(tokens)
    meshes: list[XMesh] = []
    try:
        reader.objects(np.eye(4, dtype=np.float32), meshes, inside_frame=False)
    except IndexError:
        raise XFileError(reader.tokens[-1].where, "the file ends inside a data object") from None
    if not meshes:
        raise XFileError(reader.tokens[-1].where, "the file holds no Mesh")
    return meshes


# --- writing -------------------------------------------------------------------------------------------


def _fmt(value: float) -> str:
    text = f"{float(np.float32(value)):.9g}"
    if "." not in text and "e" not in text and "n" not in text:
        text += ".0"
    elif "e" in text and "." not in text:
        mantissa, exponent = text.split("e")
        text = f"{mantissa}.0e{exponent}"
    return text


def _text_mesh(mesh: XMesh) -> str:
    out = ["Mesh {", f" {len(mesh.positions)};"]
    rows = [f" {_fmt(x)}; {_fmt(y)}; {_fmt(z)};" for x, y, z in mesh.positions]
    out.append(",\n".join(rows) + ";")
    out.append(f" {len(mesh.faces)};")
    out.append(",\n".join(f" {len(f)};{','.join(str(i) for i in f)};" for f in mesh.faces) + ";")
    if mesh.normals is not None and mesh.face_normals is not None:
        out += [" MeshNormals {", f"  {len(mesh.normals)};"]
        out.append(",\n".join(f"  {_fmt(x)}; {_fmt(y)}; {_fmt(z)};" for x, y, z in mesh.normals) + ";")
        out.append(f"  {len(mesh.face_normals)};")
        out.append(",\n".join(f"  {len(f)};{','.join(str(i) for i in f)};" for f in mesh.face_normals) + ";")
        out.append(" }")
    if mesh.texcoords is not None:
        out += [" MeshTextureCoords {", f"  {len(mesh.texcoords)};"]
        out.append(",\n".join(f"  {_fmt(u)}; {_fmt(v)};" for u, v in mesh.texcoords) + ";")
        out.append(" }")
    if mesh.colors is not None:
        out += [" MeshVertexColors {", f"  {len(mesh.colors)};"]
        rows = []
        for i, c in enumerate(int(c) for c in mesh.colors):
            rgba = [((c >> 16) & 255) / 255, ((c >> 8) & 255) / 255, (c & 255) / 255, (c >> 24) / 255]
            rows.append(f"  {i}; {'; '.join(_fmt(x) for x in rgba)};;")
        out.append(",\n".join(rows) + ";")
        out.append(" }")
    if mesh.materials:
        indices = mesh.material_indices or [0] * len(mesh.faces)
        out += [" MeshMaterialList {", f"  {len(mesh.materials)};", f"  {len(indices)};"]
        out.append(",\n".join(f"  {i}" for i in indices) + ";;")
        for m in mesh.materials:
            out += [
                "  Material {",
                f"   {'; '.join(_fmt(c) for c in m.face_color)};;",
                f"   {_fmt(m.power)};",
                f"   {'; '.join(_fmt(c) for c in m.specular)};;",
                f"   {'; '.join(_fmt(c) for c in m.emissive)};;",
            ]
            if m.texture_filename is not None:
                out += ["   TextureFilename {", f'    "{m.texture_filename}";', "   }"]
            out.append("  }")
        out.append(" }")
    out.append("}")
    return "\n".join(out) + "\n"


def _binary_mesh(mesh: XMesh) -> bytes:
    parts: list[bytes] = []

    def word(token: int) -> None:
        parts.append(struct.pack("<H", token))

    def name(text: str) -> None:
        word(TOKEN_NAME)
        raw = text.encode("latin-1")
        parts.append(struct.pack("<I", len(raw)) + raw)

    def ints(values: list[int]) -> None:
        word(TOKEN_INTEGER_LIST)
        parts.append(struct.pack(f"<I{len(values)}I", len(values), *values))

    def floats(values: Any) -> None:
        flat = [float(v) for v in np.asarray(values, dtype=np.float32).reshape(-1)]
        word(TOKEN_FLOAT_LIST)
        parts.append(struct.pack(f"<I{len(flat)}f", len(flat), *flat))

    def face_ints(faces: list[list[int]]) -> list[int]:
        flat = [len(faces)]
        for f in faces:
            flat += [len(f), *f]
        return flat

    name("Mesh")
    word(TOKEN_OBRACE)
    ints([len(mesh.positions)])
    floats(mesh.positions)
    ints(face_ints(mesh.faces))
    if mesh.normals is not None and mesh.face_normals is not None:
        name("MeshNormals")
        word(TOKEN_OBRACE)
        ints([len(mesh.normals)])
        floats(mesh.normals)
        ints(face_ints(mesh.face_normals))
        word(TOKEN_CBRACE)
    if mesh.texcoords is not None:
        name("MeshTextureCoords")
        word(TOKEN_OBRACE)
        ints([len(mesh.texcoords)])
        floats(mesh.texcoords)
        word(TOKEN_CBRACE)
    if mesh.colors is not None:
        name("MeshVertexColors")
        word(TOKEN_OBRACE)
        ints([len(mesh.colors)])
        for i, c in enumerate(int(c) for c in mesh.colors):
            ints([i])
            floats([((c >> 16) & 255) / 255, ((c >> 8) & 255) / 255, (c & 255) / 255, (c >> 24) / 255])
        word(TOKEN_CBRACE)
    if mesh.materials:
        indices = mesh.material_indices or [0] * len(mesh.faces)
        name("MeshMaterialList")
        word(TOKEN_OBRACE)
        ints([len(mesh.materials), len(indices), *indices])
        for m in mesh.materials:
            name("Material")
            word(TOKEN_OBRACE)
            floats([*m.face_color, m.power, *m.specular, *m.emissive])
            if m.texture_filename is not None:
                name("TextureFilename")
                word(TOKEN_OBRACE)
                raw = m.texture_filename.encode("latin-1")
                word(TOKEN_STRING)
                parts.append(struct.pack("<I", len(raw)) + raw)
                word(TOKEN_SEMICOLON)
                word(TOKEN_CBRACE)
            word(TOKEN_CBRACE)
        word(TOKEN_CBRACE)
    word(TOKEN_CBRACE)
    return b"".join(parts)


def write_xfile(meshes: list[XMesh], binary: bool = False) -> bytes:
    """A .x file holding ``meshes`` (their transforms are not written: give them in the positions)."""
    if binary:
        return b"xof 0303bin 0032" + b"".join(_binary_mesh(m) for m in meshes)
    return ("xof 0303txt 0032\n" + "".join(_text_mesh(m) for m in meshes)).encode("latin-1")
