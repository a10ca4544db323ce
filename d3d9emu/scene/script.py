"""Writing scene scripts: ``SceneScript`` holds the text, ``ScriptDevice`` records IDirect3DDevice9 calls
into it, ``script_d3dx`` the D3DX shape calls; all of them write through the table of ``ops``."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..constants import D3D_OK, D3DCLEAR_TARGET, D3DCLEAR_ZBUFFER, D3DFMT_INDEX16, F2DW
from .kit import make_light, make_material
from .ops import (
    OP_BY_METHOD,
    OP_BY_TOKEN,
    TEXELS_FORMAT,
    TEXELS_POOL,
    TEXELS_USAGE,
    FileTexture,
    Op,
    Target,
    TexelTexture,
    vertex_words,
)

TARGET_AND_ZBUFFER = D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER


@dataclass
class SceneScript:
    """Builds a script command by command; ``text()`` gives the script.

    Write it through ``device`` (IDirect3DDevice9 methods, see ``ScriptDevice``) or with the shorthands
    below, which make the same calls.
    """

    width: int
    height: int
    lines: list[str] = field(default_factory=list)

    def __post_init__(self) -> None:
        self.lines.append(f"size {self.width} {self.height}")

    @property
    def device(self) -> ScriptDevice:
        return ScriptDevice(self)

    def record(self, op: Op | str, *args: Any, **kwargs: Any) -> SceneScript:
        """Writes the command of ``op`` (an Op or its token) for a call with these arguments."""
        op = OP_BY_TOKEN[op] if isinstance(op, str) else op
        self.lines.append(op.write(*args, **kwargs))
        return self

    def text(self) -> str:
        return "\n".join(self.lines) + "\n"

    # --- shorthands for the calls -------------------------------------------------------------------
    def rs(self, state: int, value: int) -> SceneScript:
        return self.record("rs", state, value)

    def rs_float(self, state: int, value: float) -> SceneScript:
        return self.record("rs", state, F2DW(value))

    def mat(self, *values: Any, **fields: Any) -> SceneScript:
        """SetMaterial of ``make_material`` (diffuse, ambient, specular, emissive, power)."""
        return self.record("mat", make_material(*values, **fields))

    def light(self, index: int, light_type: int, **fields: Any) -> SceneScript:
        """SetLight of ``make_light(light_type, **fields)``."""
        return self.record("light", index, make_light(light_type, **fields))

    def enable(self, index: int, on: bool = True) -> SceneScript:
        return self.record("enable", index, on)

    def xform(self, state: int, matrix: Any) -> SceneScript:
        return self.record("xform", state, matrix)

    def clear(self, color: int, z: float = 1.0) -> SceneScript:
        return self.record("clear", 0, None, TARGET_AND_ZBUFFER, color, z, 0)

    def fvf(self, fvf: int) -> SceneScript:
        return self.record("fvf", fvf)

    def up(self, primitive_type: int, count: int, vertices: np.ndarray, stride_bytes: int) -> SceneScript:
        return self.record("up", primitive_type, count, vertices, stride_bytes)

    def upi(
        self, primitive_type: int, count: int, indices: Sequence[int], vertices: np.ndarray, stride_bytes: int
    ) -> SceneScript:
        _, vertex_count = vertex_words(vertices, stride_bytes)
        return self.record(
            "upi", primitive_type, 0, vertex_count, count, indices, D3DFMT_INDEX16, vertices, stride_bytes
        )

    def shape(self, kind: str, *args: float) -> SceneScript:
        return self.record(f"shape {kind}", *args)

    def drawsubset(self, subset: int = 0) -> SceneScript:
        return self.record("drawsubset", subset)

    def dump(self, name: str) -> SceneScript:
        return self.record("dump", name)


def _pick(ops: tuple[Op, ...], args: tuple[Any, ...], kwargs: dict[str, Any]) -> Op:
    """The first command that can write the call; ValueError saying why the first cannot if none can."""
    for op in ops:
        if op.mismatch(op.signature.bind(*args, **kwargs).arguments) is None:
            return op
    return ops[0]  # its write raises the ValueError


def _recorder(script: SceneScript, ops: tuple[Op, ...], result: Callable[[], Any]) -> Callable[..., Any]:
    def call(*args: Any, **kwargs: Any) -> Any:
        script.record(_pick(ops, args, kwargs), *args, **kwargs)
        return result()

    call.__name__ = ops[0].method
    return call


def _lookup(name: str, *targets: Target) -> tuple[Op, ...]:
    for target in targets:
        ops = OP_BY_METHOD.get((target, name))
        if ops is not None:
            return ops
    raise AttributeError(f"the scene language has no {name} (see d3d9emu.scene.ops.OPS)")


class ScriptDevice:
    """An IDirect3DDevice9 that writes each call as a script command instead of drawing.

    It has the methods of the scene language (``OPS``: SetRenderState, SetMaterial, SetLight,
    LightEnable, SetTransform, Clear, SetViewport, SetScissorRect, SetClipPlane, SetFVF, DrawPrimitiveUP,
    DrawIndexedPrimitiveUP, SetTexture, SetTextureStageState, SetSamplerState), each returning D3D_OK, and
    the player's ``dump(name)``. CreateTexture gives a texture whose levels are filled through LockRect;
    SetTexture of it writes its texels as they are then (``tex``), of a ``script_d3dx``
    D3DXCreateTextureFromFile texture its path (``texfile``), of None ``notex``. Arguments the script
    cannot carry (an index format other than D3DFMT_INDEX16, a texture format other than A8R8G8B8)
    raise ValueError.
    """

    def __init__(self, script: SceneScript) -> None:
        self.script = script

    def CreateTexture(
        self, Width: int, Height: int, Levels: int, Usage: int, Format: int, Pool: int,
        pSharedHandle: Any = None,
    ) -> TexelTexture:
        """HRESULT CreateTexture(UINT Width, UINT Height, UINT Levels, DWORD Usage, D3DFORMAT Format,
        D3DPOOL Pool, IDirect3DTexture9 **ppTexture, HANDLE *pSharedHandle)

        The script's ``tex`` creates A8R8G8B8 MANAGED textures of usage 0: other arguments raise ValueError.
        """
        given = {"Usage": Usage, "Format": Format, "Pool": Pool, "pSharedHandle": pSharedHandle}
        wanted = {"Usage": TEXELS_USAGE, "Format": TEXELS_FORMAT, "Pool": TEXELS_POOL, "pSharedHandle": None}
        for name, value in wanted.items():
            if given[name] != value:
                raise ValueError(f"the scene player's tex calls CreateTexture with {name} {value!r} only")
        return TexelTexture(Width, Height, Levels)

    def __getattr__(self, name: str) -> Callable[..., Any]:
        if name.startswith("__"):
            raise AttributeError(name)
        return _recorder(self.script, _lookup(name, Target.DEVICE, Target.PLAYER), lambda: D3D_OK)


class ScriptMesh:
    """The ID3DXMesh of a recorded D3DXCreate* call: DrawSubset is written as a command."""

    def __init__(self, script: SceneScript) -> None:
        self.script = script

    def __getattr__(self, name: str) -> Callable[..., Any]:
        if name.startswith("__"):
            raise AttributeError(name)
        return _recorder(self.script, _lookup(name, Target.MESH), lambda: D3D_OK)

    def Release(self) -> int:
        # the player releases a mesh when the next shape replaces it
        return 0


class ScriptD3DX:
    """The D3DX functions of the scene language, for a ScriptDevice: ``D3DXCreateBox(device, 1, 2, 3)``
    writes ``shape box 1.0 2.0 3.0`` and returns a ScriptMesh; ``D3DXCreateTextureFromFile(device, path)``
    gives the texture that SetTexture writes as ``texfile STAGE PATH``."""

    @staticmethod
    def D3DXCreateTextureFromFile(device: ScriptDevice, pSrcFile: str) -> FileTexture:
        """HRESULT D3DXCreateTextureFromFile(LPDIRECT3DDEVICE9 pDevice, LPCTSTR pSrcFile,
        LPDIRECT3DTEXTURE9 *ppTexture)

        ``pSrcFile``: a Windows path, absolute (``Z:\\...``) or relative to the folder the scene is played in.
        """
        return FileTexture(str(pSrcFile))

    def __getattr__(self, name: str) -> Callable[..., Any]:
        ops = _lookup(name, Target.D3DX)

        def create(device: ScriptDevice, *args: Any, **kwargs: Any) -> ScriptMesh:
            device.script.record(_pick(ops, args, kwargs), *args, **kwargs)
            return ScriptMesh(device.script)

        return create


script_d3dx = ScriptD3DX()
