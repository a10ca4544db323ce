"""Textures (placeholder of the contract until the textures work lands: A8R8G8B8 2D textures only)."""

from __future__ import annotations

from typing import Any

import numpy as np

from .constants import D3D_OK, D3DFMT_A8R8G8B8, D3DRTYPE_CUBETEXTURE, D3DRTYPE_TEXTURE, HRESULT
from .interface import d3d_method, fail
from .resources import BackendSeam, Resource
from .structs import D3DLOCKED_RECT


class IDirect3DBaseTexture9(Resource):
    kind = 1
    face_count = 1
    signed = False

    def __init__(self, device: Any, seam: BackendSeam, width: int, height: int, levels: int, fmt: int) -> None:
        super().__init__(device, seam)
        self.width, self.height, self.level_count, self.format = width, height, levels, fmt
        self.lod = 0
        self.version = 0
        self._versions = [[0] * levels for _ in range(self.face_count)]
        self._memory = [
            [np.zeros((max(height >> i, 1), 4 * max(width >> i, 1)), np.uint8) for i in range(levels)]
            for _ in range(self.face_count)
        ]
        self._locks: set[tuple[int, int]] = set()

    @property
    def locked(self) -> bool:
        return bool(self._locks)

    def level_version(self, face: int, level: int) -> int:
        return self._versions[face][level]

    def rgba(self, face: int, level: int) -> np.ndarray:
        memory = self._memory[face][level]
        return memory.reshape(memory.shape[0], -1, 4)[:, :, [2, 1, 0, 3]].copy()

    @d3d_method
    def GetLevelCount(self) -> int:
        """DWORD GetLevelCount()"""
        return self.level_count


class IDirect3DTexture9(IDirect3DBaseTexture9):
    @d3d_method
    def GetType(self) -> int:
        """D3DRESOURCETYPE GetType()"""
        return D3DRTYPE_TEXTURE

    @d3d_method
    def LockRect(self, Level: int, pRect: Any = None, Flags: int = 0) -> D3DLOCKED_RECT:
        """HRESULT LockRect(UINT Level, D3DLOCKED_RECT *pLockedRect, const RECT *pRect, DWORD Flags)"""
        if not 0 <= Level < self.level_count:
            raise fail(f"Level {Level} does not exist")
        self._locks.add((0, Level))
        memory = self._memory[0][Level]
        return D3DLOCKED_RECT(Pitch=memory.shape[1], pBits=memory)

    @d3d_method
    def UnlockRect(self, Level: int) -> HRESULT:
        """HRESULT UnlockRect(UINT Level)"""
        self._locks.discard((0, Level))
        self._versions[0][Level] += 1
        self.version += 1
        return D3D_OK


class IDirect3DCubeTexture9(IDirect3DBaseTexture9):
    kind = 2
    face_count = 6

    @d3d_method
    def GetType(self) -> int:
        """D3DRESOURCETYPE GetType()"""
        return D3DRTYPE_CUBETEXTURE


def create_texture(
    device: Any, seam: BackendSeam, width: int, height: int, levels: int, usage: int, fmt: int, pool: int
) -> IDirect3DTexture9:
    if fmt != D3DFMT_A8R8G8B8 or not width or not height:
        raise fail("placeholder: only A8R8G8B8 textures")
    full = max(width, height).bit_length()
    return IDirect3DTexture9(device, seam, width, height, levels or full, fmt)


def create_cube_texture(
    device: Any, seam: BackendSeam, edge: int, levels: int, usage: int, fmt: int, pool: int
) -> IDirect3DCubeTexture9:
    if fmt != D3DFMT_A8R8G8B8 or not edge:
        raise fail("placeholder: only A8R8G8B8 textures")
    return IDirect3DCubeTexture9(device, seam, edge, edge, levels or edge.bit_length(), fmt)
