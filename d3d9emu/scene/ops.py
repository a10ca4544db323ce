"""The scene-script language as one table: each command's token, the call it stands for, how its
arguments are written.

A script is text, one command a line: ``size W H`` first, then commands, each a token and its
arguments. The oracle's player (a C program on real D3D9) reads exactly this layout, so the table
below is its specification too. The writer (``SceneScript``), the recording device (``ScriptDevice``)
and the player (``play``) are all built from ``OPS``.
"""

from __future__ import annotations

import inspect
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from enum import Enum
from pathlib import PurePath
from typing import Any

import numpy as np

from ..constants import (
    D3D_OK,
    D3DCLEAR_TARGET,
    D3DCLEAR_ZBUFFER,
    D3DFMT_A8R8G8B8,
    D3DFMT_INDEX16,
    D3DPOOL_MANAGED,
)
from ..structs import (
    D3DCOLORVALUE,
    D3DLIGHT9,
    D3DLOCKED_RECT,
    D3DMATERIAL9,
    D3DRECT,
    D3DVECTOR,
    D3DVIEWPORT9,
    RECT,
    to_matrix_array,
)

DUMP_FOLDER = "Z:\\tmp\\d3d9emu-scenes\\"


class Target(Enum):
    """What a command calls."""

    DEVICE = "device"  # a method of IDirect3DDevice9
    D3DX = "d3dx"  # a D3DX function taking the device first; the mesh it makes becomes the current one
    MESH = "mesh"  # a method of the current mesh
    PLAYER = "player"  # the player's own command: dump the render target


class Tokens:
    """The tokens of a script, read in order."""

    def __init__(self, text: str) -> None:
        self._it: Iterator[str] = iter(text.split())

    def next(self) -> str:
        return next(self._it)

    def take(self, count: int, convert: Callable[[str], Any]) -> list[Any]:
        return [convert(self.next()) for _ in range(count)]

    def __iter__(self) -> Iterator[str]:
        return self._it

    def __next__(self) -> str:
        return next(self._it)


def number(x: float) -> str:
    """A float as the script writes it: the float32 it becomes, in Python's shortest repr."""
    return repr(float(np.float32(x)))


def integer(token: str) -> int:
    return int(token, 0)


def hexadecimal(token: str) -> int:
    return int(token, 16)


def dump_name(path: str) -> str:
    """The image name of a dump path (``Z:\\tmp\\x\\tri.ppm`` -> ``tri``)."""
    base = path.replace("\\", "/").rsplit("/", 1)[-1]
    return base[:-4] if base.lower().endswith(".ppm") else base


# --- argument kinds ----------------------------------------------------------------------------------
@dataclass(frozen=True)
class Kind:
    """How the values of some parameters are written as tokens, and read back.

    ``write(values, call)`` gives the tokens of ``values`` (one per parameter of the field); ``read(tokens,
    call)`` reads them back. ``call`` holds the call's arguments (when reading: those read so far).
    """

    write: Callable[[tuple[Any, ...], Mapping[str, Any]], list[str]]
    read: Callable[[Tokens, Mapping[str, Any]], tuple[Any, ...]]
    # whether the kind can write these values (a call several commands stand for picks by it: SetTexture
    # of texels is ``tex``, of a file ``texfile``)
    accepts: Callable[[tuple[Any, ...]], bool] = lambda values: True


def scalar(write: Callable[[Any], str], read: Callable[[str], Any]) -> Kind:
    """A kind of one token for one value."""
    return Kind(lambda values, call: [write(values[0])], lambda tokens, call: (read(tokens.next()),))


INT = scalar(lambda v: str(int(v)), integer)
HEX = scalar(lambda v: f"0x{int(v) & 0xFFFFFFFF:x}", hexadecimal)
ARGB = scalar(lambda v: f"0x{int(v) & 0xFFFFFFFF:08x}", hexadecimal)
BOOL = scalar(lambda v: "1" if v else "0", integer)
FLOAT = scalar(number, float)
DECIMAL = scalar(lambda v: repr(float(v)), float)  # full precision, as the D3DX shape commands take it
DUMP = scalar(lambda name: f"{DUMP_FOLDER}{name}.ppm", dump_name)


def _colors(values: Sequence[D3DCOLORVALUE]) -> list[str]:
    return [number(v) for c in values for v in (c.r, c.g, c.b, c.a)]


def _vectors(values: Sequence[D3DVECTOR]) -> list[str]:
    return [number(v) for c in values for v in (c.x, c.y, c.z)]


def _read_color(tokens: Tokens) -> D3DCOLORVALUE:
    return D3DCOLORVALUE(*tokens.take(4, float))


def _read_vector(tokens: Tokens) -> D3DVECTOR:
    return D3DVECTOR(*tokens.take(3, float))


def _write_material(values: tuple[Any, ...], call: Mapping[str, Any]) -> list[str]:
    m = values[0]
    return [*_colors([m.Diffuse, m.Ambient, m.Specular, m.Emissive]), number(m.Power)]


def _read_material(tokens: Tokens, call: Mapping[str, Any]) -> tuple[Any, ...]:
    colors = [_read_color(tokens) for _ in range(4)]
    return (D3DMATERIAL9(*colors, Power=float(tokens.next())),)


_LIGHT_SCALARS = ("Range", "Falloff", "Attenuation0", "Attenuation1", "Attenuation2", "Theta", "Phi")


def _write_light(values: tuple[Any, ...], call: Mapping[str, Any]) -> list[str]:
    light = values[0]
    return [
        str(int(light.Type)),
        *_colors([light.Diffuse, light.Specular, light.Ambient]),
        *_vectors([light.Position, light.Direction]),
        *(number(getattr(light, name)) for name in _LIGHT_SCALARS),
    ]


def _read_light(tokens: Tokens, call: Mapping[str, Any]) -> tuple[Any, ...]:
    light = D3DLIGHT9(Type=integer(tokens.next()))
    light.Diffuse, light.Specular, light.Ambient = (_read_color(tokens) for _ in range(3))
    light.Position, light.Direction = _read_vector(tokens), _read_vector(tokens)
    for name in _LIGHT_SCALARS:
        setattr(light, name, float(tokens.next()))
    return (light,)


MATERIAL = Kind(_write_material, _read_material)
LIGHT = Kind(_write_light, _read_light)
MATRIX = Kind(
    lambda values, call: [number(v) for v in to_matrix_array(values[0]).reshape(16)],
    lambda tokens, call: (tokens.take(16, float),),
)


def vertex_words(vertices: Any, stride: int) -> tuple[list[str], int]:
    """The vertex data as the script's hex DWORDs, and how many vertices of ``stride`` bytes it holds."""
    raw = np.ascontiguousarray(vertices).reshape(-1).view(np.uint8)
    if stride % 4 or raw.nbytes % stride:
        raise ValueError("vertex data must be whole vertices of a stride that is a multiple of 4 bytes")
    return [f"0x{d:x}" for d in raw.view("<u4")], raw.nbytes // stride


def _read_words(tokens: Tokens, count: int) -> np.ndarray:
    return np.array(tokens.take(count, hexadecimal), dtype="<u4")


def _write_stream(values: tuple[Any, ...], call: Mapping[str, Any]) -> list[str]:
    vertices, stride = values
    words, count = vertex_words(vertices, stride)
    return [str(stride // 4), str(count), *words]


def _read_stream(tokens: Tokens, call: Mapping[str, Any]) -> tuple[Any, ...]:
    stride, count = integer(tokens.next()), integer(tokens.next())
    return _read_words(tokens, stride * count), 4 * stride


def _write_indexed_stream(values: tuple[Any, ...], call: Mapping[str, Any]) -> list[str]:
    indices, vertices, stride = values
    words, count = vertex_words(vertices, stride)
    if count != call["NumVertices"]:
        raise ValueError(f"NumVertices is {call['NumVertices']}, the vertex data holds {count} vertices")
    flat = np.asarray(indices).reshape(-1)
    return [str(len(flat)), str(stride // 4), *(str(int(i)) for i in flat), *words]


def _read_indexed_stream(tokens: Tokens, call: Mapping[str, Any]) -> tuple[Any, ...]:
    count, stride = integer(tokens.next()), integer(tokens.next())
    indices = np.array(tokens.take(count, integer), dtype="<u2")
    return indices, _read_words(tokens, stride * call["NumVertices"]), 4 * stride


# up: stride in DWORDs, vertex count, the DWORDs
STREAM = Kind(_write_stream, _read_stream)
# upi (after the vertex count and primitive count): index count, stride in DWORDs, indices, DWORDs
INDEXED_STREAM = Kind(_write_indexed_stream, _read_indexed_stream)


# --- textures -----------------------------------------------------------------------------------------
class TexelTexture:
    """An A8R8G8B8 texture whose texels the script carries (``tex``): one (h, w) uint32 array per level.

    It is what ``ScriptDevice.CreateTexture`` gives, so a scene fills it as a program fills a texture:
    LockRect of a level gives a D3DLOCKED_RECT whose pBits is a writable uint8 (h, Pitch) view.
    """

    def __init__(self, width: int, height: int, levels: int) -> None:
        if width < 1 or height < 1:
            raise ValueError(f"a texture of {width}x{height} texels")
        chain = max(int(width), int(height)).bit_length()
        count = chain if levels == 0 else int(levels)
        if not 1 <= count <= chain:
            raise ValueError(f"a {width}x{height} texture has 1 to {chain} levels, not {levels}")
        self.levels: list[np.ndarray] = [
            np.zeros((max(height >> i, 1), max(width >> i, 1)), dtype="<u4") for i in range(count)
        ]

    @classmethod
    def of(cls, levels: Sequence[Any]) -> TexelTexture:
        """The texture of these levels (each (h, w) D3DCOLORs, level 0 first)."""
        first = np.asarray(levels[0])
        texture = cls(first.shape[1], first.shape[0], len(levels))
        for mine, given in zip(texture.levels, levels, strict=True):
            mine[...] = np.asarray(given, dtype=np.uint64).astype("<u4")
        return texture

    @property
    def width(self) -> int:
        return self.levels[0].shape[1]

    @property
    def height(self) -> int:
        return self.levels[0].shape[0]

    def GetLevelCount(self) -> int:
        """DWORD GetLevelCount()"""
        return len(self.levels)

    def LockRect(self, Level: int, pRect: Any = None, Flags: int = 0) -> D3DLOCKED_RECT:
        """HRESULT LockRect(UINT Level, D3DLOCKED_RECT *pLockedRect, const RECT *pRect, DWORD Flags)"""
        if pRect is not None:
            raise ValueError("the scene script carries whole levels: LockRect with pRect NULL only")
        level = self.levels[Level]
        return D3DLOCKED_RECT(Pitch=4 * level.shape[1], pBits=level.view(np.uint8))

    def UnlockRect(self, Level: int) -> int:
        """HRESULT UnlockRect(UINT Level)"""
        self.levels[Level]  # noqa: B018 - an IndexError for a level that does not exist
        return D3D_OK

    def Release(self) -> int:
        return 0


@dataclass(frozen=True)
class FileTexture:
    """A texture D3DXCreateTextureFromFile makes of an image file (``texfile``): its Windows path, absolute
    (``Z:\\...``, Wine's drive of the Unix root) or relative to the folder the scene is played in."""

    path: str

    def __post_init__(self) -> None:
        if not self.path or any(c.isspace() for c in self.path):
            raise ValueError(f"a texture file path without whitespace, not {self.path!r}")

    def Release(self) -> int:
        return 0


def local_path(path: str, folder: Any = ".") -> str:
    """The local path of a script's Windows path: ``Z:\\a\\b`` is /a/b, a relative one is under
    ``folder``."""
    posix = path.replace("\\", "/")
    if posix[:2].upper() == "Z:":
        return posix[2:] or "/"
    return str(PurePath(folder) / posix)


def _write_texels(values: tuple[Any, ...], call: Mapping[str, Any]) -> list[str]:
    texture = values[0]
    words = [f"0x{int(d):x}" for level in texture.levels for d in level.reshape(-1)]
    return [str(texture.width), str(texture.height), str(len(texture.levels)), *words]


def _read_texels(tokens: Tokens, call: Mapping[str, Any]) -> tuple[Any, ...]:
    width, height, count = (integer(tokens.next()) for _ in range(3))
    texture = TexelTexture(width, height, count)
    for level in texture.levels:
        level[...] = _read_words(tokens, level.size).reshape(level.shape)
    return (texture,)


TEXELS = Kind(_write_texels, _read_texels, lambda values: isinstance(values[0], TexelTexture))
TEXTURE_FILE = Kind(
    lambda values, call: [values[0].path],
    lambda tokens, call: (FileTexture(tokens.next()),),
    lambda values: isinstance(values[0], FileTexture),
)


# --- viewports, planes, rectangles --------------------------------------------------------------------
def _write_viewport(values: tuple[Any, ...], call: Mapping[str, Any]) -> list[str]:
    vp = values[0]
    return [*(str(int(v)) for v in (vp.X, vp.Y, vp.Width, vp.Height)), number(vp.MinZ), number(vp.MaxZ)]


def _read_viewport(tokens: Tokens, call: Mapping[str, Any]) -> tuple[Any, ...]:
    x, y, w, h = tokens.take(4, integer)
    return (D3DVIEWPORT9(X=x, Y=y, Width=w, Height=h, MinZ=float(tokens.next()), MaxZ=float(tokens.next())),)


def _rect_values(rect: Any) -> tuple[int, int, int, int]:
    if isinstance(rect, RECT):
        return rect.left, rect.top, rect.right, rect.bottom
    if isinstance(rect, D3DRECT):
        return rect.x1, rect.y1, rect.x2, rect.y2
    a, b, c, d = (int(v) for v in rect)
    return a, b, c, d


def _write_rects(values: tuple[Any, ...], call: Mapping[str, Any]) -> list[str]:
    count, rects = values
    items = [rects] if isinstance(rects, D3DRECT) else list(rects)
    if len(items) != count:
        raise ValueError(f"the script carries Count rectangles: Count is {count}, pRects holds {len(items)}")
    return [str(int(count)), *(str(v) for rect in items for v in _rect_values(rect))]


def _read_rects(tokens: Tokens, call: Mapping[str, Any]) -> tuple[Any, ...]:
    count = integer(tokens.next())
    return count, [D3DRECT(*tokens.take(4, integer)) for _ in range(count)]


VIEWPORT = Kind(_write_viewport, _read_viewport)
PLANE = Kind(
    lambda values, call: [number(v) for v in values[0]], lambda tokens, call: (tokens.take(4, float),)
)
SCISSOR_RECT = Kind(
    lambda values, call: [str(v) for v in _rect_values(values[0])],
    lambda tokens, call: (RECT(*tokens.take(4, integer)),),
)
# clearr: how many rectangles, then each as x1 y1 x2 y2
RECTS = Kind(_write_rects, _read_rects, lambda values: values[1] is not None)


# --- the table ---------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Field:
    """Parameters of the call that the script writes together, in the order of the tokens."""

    params: tuple[str, ...]
    kind: Kind


def arg(names: str, kind: Kind) -> Field:
    """One field of the parameters named (space-separated)."""
    return Field(tuple(names.split()), kind)


def decimals(names: str) -> tuple[Field, ...]:
    return tuple(arg(name, DECIMAL) for name in names.split())


def integers(names: str) -> tuple[Field, ...]:
    return tuple(arg(name, INT) for name in names.split())


@dataclass(frozen=True)
class Op:
    """One command: its token, the call it stands for, how it writes the call's arguments."""

    token: str
    target: Target
    method: str
    fields: tuple[Field, ...] = ()
    # parameters the script does not carry: the one value the player passes, and the recorder accepts
    fixed: Mapping[str, Any] = field(default_factory=dict)
    # every parameter in the call's order (default: those of the fields and the fixed ones, in order)
    order: tuple[str, ...] = ()

    @property
    def command(self) -> str:
        """The command's first word, as the player's output names it (``shape`` for ``shape box``)."""
        return self.token.split()[0]

    @property
    def params(self) -> tuple[str, ...]:
        return self.order or tuple(p for f in self.fields for p in f.params)

    @property
    def signature(self) -> inspect.Signature:
        kind = inspect.Parameter.POSITIONAL_OR_KEYWORD
        return inspect.Signature([inspect.Parameter(p, kind) for p in self.params])

    def mismatch(self, call: Mapping[str, Any]) -> str | None:
        """Why this command cannot stand for the call (bound arguments), None when it can."""
        for name, value in self.fixed.items():
            given = call[name]
            same = given is None if value is None else given is not None and given == value
            if not same:
                return f"the scene player's {self.token} calls {self.method} with {name} {value!r} only"
        for f in self.fields:
            if not f.kind.accepts(tuple(call[p] for p in f.params)):
                return f"the scene player's {self.token} takes no {', '.join(f.params)} of that kind"
        return None

    def write(self, *args: Any, **kwargs: Any) -> str:
        """The command's line for a call with these arguments."""
        call = self.signature.bind(*args, **kwargs).arguments
        problem = self.mismatch(call)
        if problem:
            raise ValueError(problem)
        tokens = [self.token]
        for f in self.fields:
            tokens += f.kind.write(tuple(call[p] for p in f.params), call)
        return " ".join(tokens)

    def read(self, tokens: Tokens) -> list[Any]:
        """The call's arguments, read from the tokens after the command's token."""
        call: dict[str, Any] = dict(self.fixed)
        for f in self.fields:
            call.update(zip(f.params, f.kind.read(tokens, call), strict=True))
        return [call[p] for p in self.params]


_CLEAR_FIXED = {"Count": 0, "pRects": None, "Flags": D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, "Stencil": 0}
_CLEAR_ORDER = ("Count", "pRects", "Flags", "Color", "Z", "Stencil")
_CLEAR_REST = (arg("Flags", HEX), arg("Color", ARGB), arg("Z", FLOAT), arg("Stencil", INT))

OPS: tuple[Op, ...] = (
    Op("rs", Target.DEVICE, "SetRenderState", (arg("State", INT), arg("Value", HEX))),
    Op("mat", Target.DEVICE, "SetMaterial", (arg("pMaterial", MATERIAL),)),
    Op("light", Target.DEVICE, "SetLight", (arg("Index", INT), arg("pLight", LIGHT))),
    Op("enable", Target.DEVICE, "LightEnable", (arg("Index", INT), arg("Enable", BOOL))),
    Op("xform", Target.DEVICE, "SetTransform", (arg("State", INT), arg("pMatrix", MATRIX))),
    Op(
        "clear",
        Target.DEVICE,
        "Clear",
        (arg("Color", ARGB), arg("Z", FLOAT)),
        _CLEAR_FIXED,
        _CLEAR_ORDER,
    ),
    Op("clearx", Target.DEVICE, "Clear", _CLEAR_REST, {"Count": 0, "pRects": None}, _CLEAR_ORDER),
    Op("clearr", Target.DEVICE, "Clear", (arg("Count pRects", RECTS), *_CLEAR_REST), order=_CLEAR_ORDER),
    Op("viewport", Target.DEVICE, "SetViewport", (arg("pViewport", VIEWPORT),)),
    Op("scissor", Target.DEVICE, "SetScissorRect", (arg("pRect", SCISSOR_RECT),)),
    Op("clipplane", Target.DEVICE, "SetClipPlane", (arg("Index", INT), arg("pPlane", PLANE))),
    Op("fvf", Target.DEVICE, "SetFVF", (arg("FVF", HEX),)),
    Op(
        "up",
        Target.DEVICE,
        "DrawPrimitiveUP",
        (
            arg("PrimitiveType", INT),
            arg("PrimitiveCount", INT),
            arg("pVertexStreamZeroData VertexStreamZeroStride", STREAM),
        ),
    ),
    Op(
        "upi",
        Target.DEVICE,
        "DrawIndexedPrimitiveUP",
        (
            arg("PrimitiveType", INT),
            arg("NumVertices", INT),
            arg("PrimitiveCount", INT),
            arg("pIndexData pVertexStreamZeroData VertexStreamZeroStride", INDEXED_STREAM),
        ),
        {"MinVertexIndex": 0, "IndexDataFormat": D3DFMT_INDEX16},
        (
            "PrimitiveType",
            "MinVertexIndex",
            "NumVertices",
            "PrimitiveCount",
            "pIndexData",
            "IndexDataFormat",
            "pVertexStreamZeroData",
            "VertexStreamZeroStride",
        ),
    ),
    # CreateTexture(W, H, LEVELS, 0, A8R8G8B8, MANAGED), LockRect and UnlockRect of each level, SetTexture
    Op("tex", Target.DEVICE, "SetTexture", (arg("Stage", INT), arg("pTexture", TEXELS))),
    # D3DXCreateTextureFromFileA(PATH), SetTexture
    Op("texfile", Target.DEVICE, "SetTexture", (arg("Stage", INT), arg("pTexture", TEXTURE_FILE))),
    Op("notex", Target.DEVICE, "SetTexture", (arg("Stage", INT),), {"pTexture": None}, ("Stage", "pTexture")),
    Op(
        "tss",
        Target.DEVICE,
        "SetTextureStageState",
        (arg("Stage", INT), arg("Type", INT), arg("Value", HEX)),
    ),
    Op("ss", Target.DEVICE, "SetSamplerState", (arg("Sampler", INT), arg("Type", INT), arg("Value", HEX))),
    Op("shape box", Target.D3DX, "D3DXCreateBox", decimals("Width Height Depth")),
    Op("shape sphere", Target.D3DX, "D3DXCreateSphere", (*decimals("Radius"), *integers("Slices Stacks"))),
    Op(
        "shape cylinder",
        Target.D3DX,
        "D3DXCreateCylinder",
        (*decimals("Radius1 Radius2 Length"), *integers("Slices Stacks")),
    ),
    Op(
        "shape torus",
        Target.D3DX,
        "D3DXCreateTorus",
        (*decimals("InnerRadius OuterRadius"), *integers("Sides Rings")),
    ),
    Op("shape teapot", Target.D3DX, "D3DXCreateTeapot"),
    Op("drawsubset", Target.MESH, "DrawSubset", (arg("AttribId", INT),)),
    Op("dump", Target.PLAYER, "dump", (arg("name", DUMP),)),
)

OP_BY_TOKEN: dict[str, Op] = {op.token: op for op in OPS}
# the commands that stand for each call, in the table's order (the first that can write a call does)
OP_BY_METHOD: dict[tuple[Target, str], tuple[Op, ...]] = {}
for _op in OPS:
    OP_BY_METHOD[(_op.target, _op.method)] = (*OP_BY_METHOD.get((_op.target, _op.method), ()), _op)
del _op
# the texture format, usage and pool of the textures ``tex`` creates
TEXELS_FORMAT, TEXELS_USAGE, TEXELS_POOL = D3DFMT_A8R8G8B8, 0, D3DPOOL_MANAGED
# tokens that take a second word to name the command ("shape box")
PREFIXES = frozenset(op.command for op in OPS if " " in op.token)


def next_op(tokens: Tokens) -> Op | None:
    """The command whose token comes next, None at the end of the script."""
    word = next(tokens, None)
    if word is None:
        return None
    if word in PREFIXES:
        word = f"{word} {tokens.next()}"
    op = OP_BY_TOKEN.get(word)
    if op is None:
        raise ValueError(f"unknown scene op {word!r}")
    return op
