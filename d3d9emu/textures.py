"""Textures: IDirect3DTexture9 and IDirect3DCubeTexture9 over CPU memory in D3D9's texel layouts.

Each level of each face is a ``(rows, pitch)`` uint8 array laid out as LockRect hands it out (rows of
texels; rows of 4x4 blocks for DXT). A texture is also the ``TextureSource`` a backend samples: ``rgba``
decodes a level once per level version (UnlockRect of that level moves it), so a draw that binds an
unchanged texture decodes and uploads nothing.

What real D3D9 accepts and returns was measured with tests/golden/texture_probe.c on the oracle (its
results: tests/golden/texture_probe.hr); where Wine's own tests record Windows differently, Windows is
followed and the comment says so.
"""

from __future__ import annotations

from typing import Any, ClassVar, Protocol

import numpy as np

from . import texformats
from .arguments import dword, of_type, uint
from .constants import (
    D3D_OK,
    D3DERR_NOTAVAILABLE,
    D3DERR_OUTOFVIDEOMEMORY,
    D3DFMT_A8R8G8B8,
    D3DFMT_X8R8G8B8,
    D3DLOCK_NO_DIRTY_UPDATE,
    D3DLOCK_READONLY,
    D3DPOOL_DEFAULT,
    D3DPOOL_MANAGED,
    D3DPOOL_SCRATCH,
    D3DPOOL_SYSTEMMEM,
    D3DRTYPE_CUBETEXTURE,
    D3DRTYPE_SURFACE,
    D3DRTYPE_TEXTURE,
    D3DRTYPE_VOLUME,
    D3DRTYPE_VOLUMETEXTURE,
    D3DTEXF_ANISOTROPIC,
    D3DTEXF_LINEAR,
    D3DTEXF_NONE,
    D3DTEXF_POINT,
    D3DUSAGE_AUTOGENMIPMAP,
    D3DUSAGE_DEPTHSTENCIL,
    D3DUSAGE_DYNAMIC,
    D3DUSAGE_RENDERTARGET,
    D3DUSAGE_WRITEONLY,
    HRESULT,
)
from .ffp.stages import TextureKind
from .interface import D3DObject, fail
from .resources import BackendSeam, IDirect3DSurface9, Resource, d3d_method
from .structs import (
    D3DBOX,
    D3DLOCKED_BOX,
    D3DLOCKED_RECT,
    D3DSURFACE_DESC,
    D3DVOLUME_DESC,
    RECT,
    emulator_caps,
)

POOLS = (D3DPOOL_DEFAULT, D3DPOOL_MANAGED, D3DPOOL_SYSTEMMEM, D3DPOOL_SCRATCH)
RENDER_TARGET_FORMATS = (D3DFMT_A8R8G8B8, D3DFMT_X8R8G8B8)
"""The formats of render targets and render-target textures the backends draw into (8-bit BGRA)."""
CUBE_FACES = 6
MAX_TEXTURE_BYTES = 1 << 30
"""The most memory one texture may take (all faces and levels): beyond it, D3DERR_OUTOFVIDEOMEMORY."""

ADDRESSABLE_BYTES = 0xFFFFFFFF
_CAPS = emulator_caps()


class TextureSeam(Protocol):
    """What a texture may ask of the backend behind its device (optional: ``forget_texture``)."""

    def forget_texture(self, texture: Any) -> None:
        """Frees what the backend keeps for a released texture."""


class _Level:
    """One level of one face: its memory, its version and lock, its decoded texels."""

    __slots__ = ("width", "height", "depth", "memory", "version", "locked", "lock_flags", "decoded",
                 "decoded_at", "stale")

    def __init__(self, fmt: int, width: int, height: int, stored: bool, depth: int = 0) -> None:
        self.width = width
        self.height = height
        self.depth = depth  # 0: a 2D level, (rows, pitch); else a volume level, (depth, rows, pitch)
        rows, pitch = texformats.level_rows(fmt, height), texformats.pitch(fmt, width)
        shape: tuple[int, ...] = (depth, rows, pitch) if depth else (rows, pitch)
        self.memory: np.ndarray | None = np.zeros(shape, dtype=np.uint8) if stored else None
        self.version = 0
        self.locked = False
        self.lock_flags = 0
        self.decoded: np.ndarray | None = None
        self.decoded_at = -1
        self.stale = False  # a render-target level drawn into: its memory is read back before use


def _rect(pRect: Any, width: int, height: int) -> tuple[int, int, int, int]:
    """(left, top, right, bottom) of a lock or dirty rectangle, checked against the level."""
    rect = of_type("pRect", pRect, RECT)
    left, top, right, bottom = rect.left, rect.top, rect.right, rect.bottom
    # D3D9: Windows 7 rejects empty, inverted and outside rectangles (Wine's surface.c
    # test_lockrect_invalid records Windows 7's D3DERR_INVALIDCALL; Windows XP and the oracle accept them)
    if not (0 <= left < right <= width and 0 <= top < bottom <= height):
        raise fail(f"pRect ({left}, {top}, {right}, {bottom}) is not inside the {width}x{height} level")
    return left, top, right, bottom


def box_filter(rgba: np.ndarray, point: bool = False) -> np.ndarray:
    """The next mip level of (h, w, 4) texels: the mean of each 2x2 box (rounded), or its top-left
    texel when ``point``; a dimension of 1 stays 1."""
    height, width = rgba.shape[:2]
    out_h, out_w = max(1, height // 2), max(1, width // 2)
    ys = np.minimum(np.arange(out_h) * 2, height - 1)
    xs = np.minimum(np.arange(out_w) * 2, width - 1)
    if point:
        return np.ascontiguousarray(rgba[ys][:, xs])
    ys1, xs1 = np.minimum(ys + 1, height - 1), np.minimum(xs + 1, width - 1)
    wide = rgba.astype(np.int32)
    total = wide[ys][:, xs] + wide[ys][:, xs1] + wide[ys1][:, xs] + wide[ys1][:, xs1]
    return np.floor_divide(total + 2, 4).astype(rgba.dtype)


class IDirect3DBaseTexture9(Resource):
    """What 2D and cube textures share: levels, LOD, priority, mip generation, and the TextureSource
    attributes a backend reads (``kind``, ``width``, ``height``, ``level_count``, ``face_count``,
    ``version``, ``lod``, ``signed``, ``level_version``, ``rgba``).

    ``level_count`` is the number of levels a backend may sample: the whole chain for an
    AUTOGENMIPMAP texture, whose GetLevelCount is 1.
    """

    _resource_type: ClassVar[int] = D3DRTYPE_TEXTURE
    kind: int = TextureKind.TEX2D
    depth: int = 1

    def __init__(
        self,
        device: Any,
        seam: BackendSeam,
        width: int,
        height: int,
        levels: int,
        usage: int,
        fmt: int,
        pool: int,
        faces: int,
        depth: int = 0,
    ) -> None:
        super().__init__(device, seam)
        self.width = width
        self.height = height
        if depth:
            self.depth = depth
        self.format = fmt
        self.usage = usage
        self.pool = pool
        self.face_count = faces
        self.autogen = bool(usage & D3DUSAGE_AUTOGENMIPMAP)
        self.signed = texformats.texel_format(fmt).signed
        self.level_count = texformats.chain_length(width, height) if self.autogen else levels
        self._api_levels = 1 if self.autogen else levels
        # an AUTOGENMIPMAP texture keeps memory for level 0 only; its sublevels are generated texels
        self._levels = [
            [
                _Level(
                    fmt,
                    *texformats.level_size(width, height, level),
                    stored=level < self._api_levels,
                    depth=max(1, depth >> level) if depth else 0,
                )
                for level in range(self.level_count)
            ]
            for _ in range(faces)
        ]
        self._surfaces: dict[tuple[int, int], TextureLevelSurface] = {}
        self._locks = 0
        self._lod = 0
        self._priority = 0
        self._filter = D3DTEXF_LINEAR if self.autogen else D3DTEXF_NONE
        self.version = 0

    # --- the TextureSource protocol ---------------------------------------------------------------
    @property
    def lod(self) -> int:
        """SetLOD's most detailed level (0 unless a managed texture's SetLOD moved it)."""
        return self._lod

    @property
    def backend_seam(self) -> BackendSeam:
        """What the texture (and its level surfaces) may ask of the backend."""
        return self._seam

    @property
    def locked(self) -> bool:
        """Whether any level of any face is locked."""
        return self._locks > 0

    def level_version(self, face: int, level: int) -> int:
        """Moves when the texels of ``level`` of ``face`` change (an AUTOGENMIPMAP sublevel: level 0's)."""
        if level >= self._api_levels:
            return self._levels[face][0].version
        return self._levels[face][level].version

    def rgba(self, face: int, level: int) -> np.ndarray:
        """The level's texels, (height, width, 4) R, G, B, A ((depth, height, width, 4) for a volume
        texture): uint8, int8 when ``signed``. Decoded once
        per level version; the array is shared, so callers must not write into it."""
        record = self._levels[face][level]
        version = self.level_version(face, level)
        if record.decoded_at != version or record.decoded is None:
            self._read_back(face, level)
            if record.memory is not None and record.depth:
                size = record.width, record.height
                record.decoded = np.stack(
                    [texformats.decode(self.format, one, *size) for one in record.memory]
                )
            elif record.memory is not None:
                record.decoded = texformats.decode(self.format, record.memory, record.width, record.height)
            else:
                record.decoded = box_filter(self.rgba(face, level - 1), point=self._filter == D3DTEXF_POINT)
            record.decoded.flags.writeable = False
            record.decoded_at = version
        return record.decoded

    # --- render targets ----------------------------------------------------------------------------
    def _read_back(self, face: int, level: int) -> None:
        """Brings a render-target level's memory up to what was drawn into its colour buffer."""
        record = self._levels[face][level]
        if record.stale:
            surface = self._surfaces[(face, level)]
            assert record.memory is not None
            self._seam.read_target_bgra(surface.render_target, record.memory)
            record.stale = False

    def level_memory(self, face: int, level: int) -> np.ndarray:
        """Beyond D3D9: the memory of a level as LockRect lays it out, current (read only)."""
        self._read_back(face, level)
        memory = self._levels[face][level].memory
        assert memory is not None
        return memory

    def write_level(self, face: int, level: int, x: int, y: int, rows: np.ndarray) -> None:
        """Beyond D3D9: writes ``rows`` (bytes in the level's layout) at texel (x, y) of a level: through
        the backend's colour buffer of a render-target level that has one, else into its memory."""
        surface = self._surfaces.get((face, level))
        if surface is not None and surface.render_target is not None:
            surface.write_bgra(x, y, rows)
            return
        self._seam.before_cpu_write()
        memory = self._levels[face][level].memory
        assert memory is not None
        size = texformats.texel_format(self.format).size
        if memory.ndim == 3:  # a volume level: (slices, rows, pitch) at slice 0
            memory[: rows.shape[0], y : y + rows.shape[1], x * size : x * size + rows.shape[2]] = rows
        else:
            memory[y : y + rows.shape[0], x * size : x * size + rows.shape[1]] = rows
        self._bump(face, level)

    def rendered(self, face: int, level: int) -> None:
        """Beyond D3D9: the colour buffer of a render-target level was drawn or written into."""
        self._bump(face, level)
        self._levels[face][level].stale = True
        note = getattr(self._seam, "texture_rendered", None)
        if note is not None:
            note(self, face, level)

    # --- shared checks ----------------------------------------------------------------------------
    def _level_index(self, Level: Any) -> int:
        level = uint("Level", Level)
        if level >= self._api_levels:
            raise fail(f"Level {level} does not exist: the texture has {self._api_levels} level(s)")
        return level

    def _face_index(self, FaceType: Any) -> int:
        face = uint("FaceType", FaceType)
        if face >= self.face_count:
            raise fail(f"FaceType {face} is not a D3DCUBEMAP_FACES value (0 .. 5)")
        return face

    def _bump(self, face: int, level: int) -> None:
        # recorded draws sample what the level held before this change
        self._seam.before_cpu_write()
        self._levels[face][level].version += 1
        self.version += 1

    def _desc(self, level: int) -> D3DSURFACE_DESC:
        record = self._levels[0][level]
        return D3DSURFACE_DESC(
            Format=self.format,
            Type=D3DRTYPE_SURFACE,
            Usage=self.usage,
            Pool=self.pool,
            MultiSampleType=0,
            MultiSampleQuality=0,
            Width=record.width,
            Height=record.height,
        )

    def _lock(self, face: int, level: int, pRect: Any, Flags: Any) -> D3DLOCKED_RECT:
        """LockRect of ``level`` of ``face`` (level and face already checked)."""
        flags = dword("Flags", Flags)
        self._seam.before_cpu_write()
        record = self._levels[face][level]
        # D3D9: a DEFAULT-pool texture locks only when DYNAMIC; render targets never (texture_probe
        # default_lock, rendertarget_lock, dynamic_lock)
        if self.pool == D3DPOOL_DEFAULT and not self.usage & D3DUSAGE_DYNAMIC:
            raise fail("a D3DPOOL_DEFAULT texture is lockable only with D3DUSAGE_DYNAMIC")
        if record.locked:
            # D3D9: texture_probe lock_level_0_again, texture_lock_while_surface_locked
            raise fail(f"level {level} is already locked")
        memory = record.memory
        assert memory is not None
        view = memory
        if pRect is not None:
            left, top, right, bottom = _rect(pRect, record.width, record.height)
            fmt = texformats.texel_format(self.format)
            if fmt.block:
                block = texformats.BLOCK
                aligned = left % block == 0 and top % block == 0
                aligned &= right % block == 0 or right == record.width
                aligned &= bottom % block == 0 or bottom == record.height
                # D3D9: a rectangle through DXT blocks locks in the managed, system-memory and scratch
                # pools (whole blocks: texture_probe dxt1_rect_misaligned_managed) and fails in the
                # default pool (dxt1_rect_misaligned_dynamic; Wine's surface.c test_surface_lockrect_blocks)
                if not aligned and self.pool == D3DPOOL_DEFAULT:
                    raise fail(f"pRect ({left}, {top}, {right}, {bottom}) cuts DXT blocks")
                top, left = top // block, left // block
                bottom, right = -(-bottom // block), -(-right // block)
            view = memory[top:bottom, left * fmt.size : right * fmt.size]
        record.locked = True
        record.lock_flags = flags
        self._locks += 1
        return D3DLOCKED_RECT(Pitch=memory.shape[1], pBits=view)

    def _unlock(self, face: int, level: int) -> HRESULT:
        record = self._levels[face][level]
        if not record.locked:
            # D3D9: an unlock of an unlocked level is D3D_OK for a 2D texture (texture_probe
            # unlock_not_locked; Wine's d3d9 returns it for 2D texture levels only, as Windows does) and
            # D3DERR_INVALIDCALL for a cube face (cube_unlock_face_5_again) and for plain surfaces (Wine's
            # surface.c test_surface_double_unlock, Windows)
            # a volume level is treated as a cube face (INVALIDCALL): assumed, not probed on the oracle
            if self._resource_type == D3DRTYPE_TEXTURE:
                return D3D_OK
            raise fail(f"level {level} of face {face} is not locked")
        record.locked = False
        self._locks -= 1
        # D3D9: READONLY and NO_DIRTY_UPDATE locks leave the texture clean (D3DLOCK page): what the GPU
        # samples changes at the next dirtying lock or AddDirtyRect
        if record.lock_flags & (D3DLOCK_READONLY | D3DLOCK_NO_DIRTY_UPDATE):
            return D3D_OK
        if self.pool != D3DPOOL_MANAGED:
            self._bump(face, level)
        elif level == 0:
            # D3D9: a managed texture records dirty regions on level 0 only, and its upload carries the
            # sublevels with it (IDirect3DTexture9::LockRect page); a lock of a sublevel alone reaches no
            # draw until level 0 is dirtied (oracle: texture_scenes frame3_level1_rect,
            # rewritten_between_draws)
            for each in range(self._api_levels):
                self._bump(face, each)
        return D3D_OK

    def _add_dirty(self, face: int, pRect: Any) -> HRESULT:
        if pRect is not None:
            # D3D9: texture_probe add_dirty_rect_outside: D3DERR_INVALIDCALL
            _rect(pRect, self.width, self.height)
        for level in range(self._api_levels):
            self._bump(face, level)
        return D3D_OK

    def _surface(self, face: int, level: int) -> TextureLevelSurface:
        # D3D9: every GetSurfaceLevel of a level returns the same surface (texture_probe
        # surface_same_object)
        surface = self._surfaces.get((face, level))
        if surface is None:
            surface = TextureLevelSurface(self, face, level)
            self._surfaces[(face, level)] = surface
        self.AddRef()
        return surface

    def _destroy(self) -> None:
        for surface in self._surfaces.values():
            surface._released = True
            if not surface.bindings:
                surface.free_buffers()
        forget = getattr(self._seam, "forget_texture", None)
        if forget is not None:
            forget(self)

    # --- IDirect3DResource9 / IDirect3DBaseTexture9 -------------------------------------------------
    @d3d_method
    def GetType(self) -> int:
        """D3DRESOURCETYPE GetType()"""
        return self._resource_type

    @d3d_method
    def GetLevelCount(self) -> int:
        """DWORD GetLevelCount()

        D3D9: 1 for an AUTOGENMIPMAP texture (texture_probe autogen_managed_levels_0)."""
        return self._api_levels

    @d3d_method
    def SetLOD(self, LODNew: int) -> int:
        """DWORD SetLOD(DWORD LODNew)

        Returns the previous LOD. D3D9: only managed textures keep one, clamped to the last level
        (texture_probe set_lod_100_returns, lod_after_100); other pools return 0 and keep 0
        (default_set_lod_returns, systemmem_lod_after)."""
        lod = dword("LODNew", LODNew)
        if self.pool != D3DPOOL_MANAGED:
            return 0
        previous, self._lod = self._lod, min(lod, self.level_count - 1)
        return previous

    @d3d_method
    def GetLOD(self) -> int:
        """DWORD GetLOD()"""
        return self._lod

    @d3d_method
    def SetPriority(self, PriorityNew: int) -> int:
        """DWORD SetPriority(DWORD PriorityNew)

        Returns the previous priority. D3D9: only managed resources keep one (texture_probe
        set_priority_5_returns, default_priority_after)."""
        priority = dword("PriorityNew", PriorityNew)
        if self.pool != D3DPOOL_MANAGED:
            return 0
        previous, self._priority = self._priority, priority
        return previous

    @d3d_method
    def GetPriority(self) -> int:
        """DWORD GetPriority()"""
        return self._priority

    @d3d_method
    def PreLoad(self) -> None:
        """void PreLoad()"""

    @d3d_method
    def SetAutoGenFilterType(self, FilterType: int) -> HRESULT:
        """HRESULT SetAutoGenFilterType(D3DTEXTUREFILTERTYPE FilterType)

        POINT takes each 2x2 box's first texel, LINEAR and ANISOTROPIC average the box. D3D9: NONE is
        D3DERR_INVALIDCALL (texture_probe autogen_set_filter_none); a texture without AUTOGENMIPMAP
        accepts the call and keeps NONE (set_autogen_filter_point_plain, autogen_filter_initial)."""
        filter_type = dword("FilterType", FilterType)
        if filter_type not in (D3DTEXF_POINT, D3DTEXF_LINEAR, D3DTEXF_ANISOTROPIC):
            raise fail(f"FilterType {filter_type} is not D3DTEXF_POINT, LINEAR or ANISOTROPIC")
        if self.autogen and filter_type != self._filter:
            self._filter = filter_type
            for face in range(self.face_count):
                self._bump(face, 0)
        return D3D_OK

    @d3d_method
    def GetAutoGenFilterType(self) -> int:
        """D3DTEXTUREFILTERTYPE GetAutoGenFilterType()"""
        return self._filter

    @d3d_method
    def GenerateMipSubLevels(self) -> None:
        """void GenerateMipSubLevels()

        The sublevels of an AUTOGENMIPMAP texture follow level 0 by themselves (regenerated when they
        are next sampled); this generates them now. Other textures: nothing."""
        if self.autogen:
            for face in range(self.face_count):
                for level in range(1, self.level_count):
                    self.rgba(face, level)

    # --- beyond D3D9 ------------------------------------------------------------------------------
    def describe(self) -> str:
        """A line for the lab: format, size, levels, pool."""
        name = texformats.texel_format(self.format).name
        size = f"{self.width}x{self.height}"
        return f"{self._interface} {name} {size}, {self._api_levels} level(s), pool {self.pool}"


class IDirect3DTexture9(IDirect3DBaseTexture9):
    """A 2D texture with a mip chain; LockRect hands out a level's memory in its format's layout."""

    def __init__(
        self,
        device: Any,
        seam: BackendSeam,
        width: int,
        height: int,
        levels: int,
        usage: int,
        fmt: int,
        pool: int,
    ) -> None:
        super().__init__(device, seam, width, height, levels, usage, fmt, pool, faces=1)

    @d3d_method
    def GetLevelDesc(self, Level: int) -> D3DSURFACE_DESC:
        """HRESULT GetLevelDesc(UINT Level, D3DSURFACE_DESC *pDesc)"""
        return self._desc(self._level_index(Level))

    @d3d_method
    def GetSurfaceLevel(self, Level: int) -> IDirect3DSurface9:
        """HRESULT GetSurfaceLevel(UINT Level, IDirect3DSurface9 **ppSurfaceLevel)

        The surface shares the texture's reference count, as in D3D9 (texture_probe refs_with_surface)."""
        return self._surface(0, self._level_index(Level))

    @d3d_method
    def LockRect(self, Level: int, pRect: RECT | None = None, Flags: int = 0) -> D3DLOCKED_RECT:
        """HRESULT LockRect(UINT Level, D3DLOCKED_RECT *pLockedRect, const RECT *pRect, DWORD Flags)

        pBits is a writable (rows, Pitch) uint8 view of the level (of the rectangle for pRect; for DXT,
        rows of 4x4 blocks, the rectangle widened to whole blocks)."""
        return self._lock(0, self._level_index(Level), pRect, Flags)

    @d3d_method
    def UnlockRect(self, Level: int) -> HRESULT:
        """HRESULT UnlockRect(UINT Level)"""
        return self._unlock(0, self._level_index(Level))

    @d3d_method
    def AddDirtyRect(self, pDirtyRect: RECT | None = None) -> HRESULT:
        """HRESULT AddDirtyRect(const RECT *pDirtyRect)"""
        return self._add_dirty(0, pDirtyRect)


class IDirect3DCubeTexture9(IDirect3DBaseTexture9):
    """A cube texture: six square faces (D3DCUBEMAP_FACES order), each with the same mip chain."""

    _resource_type: ClassVar[int] = D3DRTYPE_CUBETEXTURE
    kind: int = TextureKind.CUBE

    def __init__(
        self, device: Any, seam: BackendSeam, edge: int, levels: int, usage: int, fmt: int, pool: int
    ) -> None:
        super().__init__(device, seam, edge, edge, levels, usage, fmt, pool, faces=CUBE_FACES)

    @d3d_method
    def GetLevelDesc(self, Level: int) -> D3DSURFACE_DESC:
        """HRESULT GetLevelDesc(UINT Level, D3DSURFACE_DESC *pDesc)"""
        return self._desc(self._level_index(Level))

    @d3d_method
    def GetCubeMapSurface(self, FaceType: int, Level: int) -> IDirect3DSurface9:
        """HRESULT GetCubeMapSurface(D3DCUBEMAP_FACES FaceType, UINT Level,
        IDirect3DSurface9 **ppCubeMapSurface)"""
        return self._surface(self._face_index(FaceType), self._level_index(Level))

    @d3d_method
    def LockRect(
        self, FaceType: int, Level: int, pRect: RECT | None = None, Flags: int = 0
    ) -> D3DLOCKED_RECT:
        """HRESULT LockRect(D3DCUBEMAP_FACES FaceType, UINT Level, D3DLOCKED_RECT *pLockedRect,
        const RECT *pRect, DWORD Flags)

        D3D9: a level beyond the chain is D3DERR_INVALIDCALL, as GetLevelDesc and GetCubeMapSurface
        return for it (texture_probe cube_desc_level_4; the oracle's LockRect then locks another face's
        level, cube_lock_level_4)."""
        return self._lock(self._face_index(FaceType), self._level_index(Level), pRect, Flags)

    @d3d_method
    def UnlockRect(self, FaceType: int, Level: int) -> HRESULT:
        """HRESULT UnlockRect(D3DCUBEMAP_FACES FaceType, UINT Level)"""
        return self._unlock(self._face_index(FaceType), self._level_index(Level))

    @d3d_method
    def AddDirtyRect(self, FaceType: int, pDirtyRect: RECT | None = None) -> HRESULT:
        """HRESULT AddDirtyRect(D3DCUBEMAP_FACES FaceType, const RECT *pDirtyRect)"""
        return self._add_dirty(self._face_index(FaceType), pDirtyRect)


class _PartOfTexture(D3DObject):
    """A level surface or volume: its references are its texture's, which GetContainer hands out."""

    container: Any

    def AddRef(self) -> int:
        """ULONG AddRef()"""
        return self.container.AddRef()

    def Release(self) -> int:
        """ULONG Release()"""
        return self.container.Release()

    @d3d_method
    def GetContainer(self) -> Any:
        """HRESULT GetContainer(REFIID riid, void **ppContainer)"""
        self.container.AddRef()
        return self.container


class TextureLevelSurface(_PartOfTexture, IDirect3DSurface9):
    """A texture level seen as an IDirect3DSurface9 (GetSurfaceLevel, GetCubeMapSurface): its LockRect
    locks the level, and its references are the texture's."""

    def __init__(self, container: IDirect3DBaseTexture9, face: int, level: int) -> None:
        record = container._levels[face][level]
        super().__init__(
            container.GetDevice(),
            container.backend_seam,
            1,
            1,
            container.format,
            container.pool,
            usage=container.usage,
        )
        self.width, self.height = record.width, record.height
        self.memory = record.memory
        self.pitch = 0 if record.memory is None else record.memory.shape[1]
        self.container = container
        self.face = face
        self.level = level
        if container.usage & D3DUSAGE_RENDERTARGET:
            # render-to-texture: the backend draws into the texture this level's texels are sampled from
            make = container.backend_seam.texture_color_buffer  # type: ignore[attr-defined]
            self.render_target = make(container, face, level, record.width, record.height)

    def bgrx_pixels(self, out: np.ndarray | None = None) -> np.ndarray:
        """Beyond D3D9: the level's memory, current (read back after a draw into it)."""
        memory = self.container.level_memory(self.face, self.level)
        if out is not None:
            out[:] = memory
            return out
        return memory

    def write_bgra(self, x: int, y: int, bgra: np.ndarray) -> None:
        if self.render_target is None:
            self.container.write_level(self.face, self.level, x, y, bgra)
            return
        self._seam.write_target_bgra(self.render_target, x, y, bgra)
        self.written()

    def written(self) -> None:
        if self.render_target is not None:
            self.container.rendered(self.face, self.level)

    @d3d_method
    def LockRect(self, pRect: RECT | None = None, Flags: int = 0) -> D3DLOCKED_RECT:
        """HRESULT LockRect(D3DLOCKED_RECT *pLockedRect, const RECT *pRect, DWORD Flags)"""
        return self.container._lock(self.face, self.level, pRect, Flags)

    @d3d_method
    def UnlockRect(self) -> HRESULT:
        """HRESULT UnlockRect()"""
        return self.container._unlock(self.face, self.level)

    def to_array(self) -> np.ndarray:
        """The level's texels as (Height, Width, 4) RGBA (int8 for the signed formats)."""
        return np.array(self.container.rgba(self.face, self.level))


class IDirect3DVolumeTexture9(IDirect3DBaseTexture9):
    """A volume texture: ``depth`` slices of width x height texels, each level halving all three sizes.

    A level's memory is (depth, rows, pitch): LockBox hands it out with RowPitch = pitch and SlicePitch =
    rows * pitch; ``rgba`` decodes it slice by slice into (depth, height, width, 4)."""

    _resource_type: ClassVar[int] = D3DRTYPE_VOLUMETEXTURE
    kind: int = TextureKind.VOLUME

    def __init__(
        self,
        device: Any,
        seam: BackendSeam,
        width: int,
        height: int,
        depth: int,
        levels: int,
        usage: int,
        fmt: int,
        pool: int,
    ) -> None:
        super().__init__(device, seam, width, height, levels, usage, fmt, pool, faces=1, depth=depth)
        self._volumes: dict[int, IDirect3DVolume9] = {}

    def volume_desc(self, level: int) -> D3DVOLUME_DESC:
        """Beyond D3D9: GetLevelDesc of a checked level."""
        record = self._levels[0][level]
        return D3DVOLUME_DESC(
            Format=self.format,
            Type=D3DRTYPE_VOLUME,
            Usage=self.usage,
            Pool=self.pool,
            Width=record.width,
            Height=record.height,
            Depth=record.depth,
        )

    def lock_box(self, level: int, pBox: Any, Flags: Any) -> D3DLOCKED_BOX:
        """Beyond D3D9: LockBox of a checked level."""
        flags = dword("Flags", Flags)
        self._seam.before_cpu_write()
        record = self._levels[0][level]
        # as for 2D textures (texture_probe default_lock), a DEFAULT-pool volume locks only when DYNAMIC:
        # assumed for volumes, not probed
        if self.pool == D3DPOOL_DEFAULT and not self.usage & D3DUSAGE_DYNAMIC:
            raise fail("a D3DPOOL_DEFAULT texture is lockable only with D3DUSAGE_DYNAMIC")
        if record.locked:
            raise fail(f"level {level} is already locked")
        memory = record.memory
        assert memory is not None
        view = memory
        if pBox is not None:
            left, top, right, bottom, front, back = _box(pBox, record.width, record.height, record.depth)
            size = texformats.texel_format(self.format).size
            view = memory[front:back, top:bottom, left * size : right * size]
        record.locked = True
        record.lock_flags = flags
        self._locks += 1
        rows, pitch = memory.shape[1:]
        return D3DLOCKED_BOX(RowPitch=pitch, SlicePitch=rows * pitch, pBits=view)

    def _volume(self, level: int) -> IDirect3DVolume9:
        # every GetVolumeLevel of a level returns the same object, as GetSurfaceLevel does
        volume = self._volumes.get(level)
        if volume is None:
            volume = IDirect3DVolume9(self, level)
            self._volumes[level] = volume
        self.AddRef()
        return volume

    @d3d_method
    def GetLevelDesc(self, Level: int) -> D3DVOLUME_DESC:
        """HRESULT GetLevelDesc(UINT Level, D3DVOLUME_DESC *pDesc)"""
        return self.volume_desc(self._level_index(Level))

    @d3d_method
    def GetVolumeLevel(self, Level: int) -> IDirect3DVolume9:
        """HRESULT GetVolumeLevel(UINT Level, IDirect3DVolume9 **ppVolumeLevel)

        The volume shares the texture's reference count, as a texture's level surfaces do."""
        return self._volume(self._level_index(Level))

    @d3d_method
    def LockBox(self, Level: int, pBox: D3DBOX | None = None, Flags: int = 0) -> D3DLOCKED_BOX:
        """HRESULT LockBox(UINT Level, D3DLOCKED_BOX *pLockedVolume, const D3DBOX *pBox, DWORD Flags)

        pBits is a writable (depth, rows, RowPitch) uint8 view of the level (of the box for pBox)."""
        return self.lock_box(self._level_index(Level), pBox, Flags)

    @d3d_method
    def UnlockBox(self, Level: int) -> HRESULT:
        """HRESULT UnlockBox(UINT Level)"""
        return self._unlock(0, self._level_index(Level))

    @d3d_method
    def AddDirtyBox(self, pDirtyBox: D3DBOX | None = None) -> HRESULT:
        """HRESULT AddDirtyBox(const D3DBOX *pDirtyBox)"""
        if pDirtyBox is not None:
            _box(pDirtyBox, self.width, self.height, self.depth)
        for level in range(self._api_levels):
            self._bump(0, level)
        return D3D_OK

    def describe(self) -> str:
        """A line for the lab: format, size, levels, pool."""
        name = texformats.texel_format(self.format).name
        size = f"{self.width}x{self.height}x{self.depth}"
        return f"{self._interface} {name} {size}, {self._api_levels} level(s), pool {self.pool}"


class IDirect3DVolume9(_PartOfTexture, Resource):
    """One level of a volume texture (GetVolumeLevel): its LockBox locks the level, and its references are
    the texture's."""

    def __init__(self, container: IDirect3DVolumeTexture9, level: int) -> None:
        super().__init__(container.GetDevice(), container.backend_seam)
        self.container = container
        self.level = level

    @d3d_method
    def GetDesc(self) -> D3DVOLUME_DESC:
        """HRESULT GetDesc(D3DVOLUME_DESC *pDesc)"""
        return self.container.volume_desc(self.level)

    @d3d_method
    def LockBox(self, pBox: D3DBOX | None = None, Flags: int = 0) -> D3DLOCKED_BOX:
        """HRESULT LockBox(D3DLOCKED_BOX *pLockedVolume, const D3DBOX *pBox, DWORD Flags)"""
        return self.container.lock_box(self.level, pBox, Flags)

    @d3d_method
    def UnlockBox(self) -> HRESULT:
        """HRESULT UnlockBox()"""
        return self.container._unlock(0, self.level)

    def to_array(self) -> np.ndarray:
        """The level's texels as (Depth, Height, Width, 4) RGBA (int8 for the signed formats)."""
        return np.array(self.container.rgba(0, self.level))


def _box(pBox: Any, width: int, height: int, depth: int) -> tuple[int, int, int, int, int, int]:
    """(left, top, right, bottom, front, back) of a lock or dirty box, checked against the level."""
    box = of_type("pBox", pBox, D3DBOX)
    left, top, right, bottom, front, back = box.Left, box.Top, box.Right, box.Bottom, box.Front, box.Back
    # an empty, inverted or outside box is D3DERR_INVALIDCALL, as Windows 7 answers for LockRect's
    # rectangles (_rect): assumed for boxes, not probed
    if not (0 <= left < right <= width and 0 <= top < bottom <= height and 0 <= front < back <= depth):
        raise fail(f"pBox ({left}, {top}, {front})-({right}, {bottom}, {back}) is not inside the "
                   f"{width}x{height}x{depth} level")
    return left, top, right, bottom, front, back


# --- creation ---------------------------------------------------------------------------------------
def _check_pool_and_usage(usage: int, fmt: int, pool: int) -> None:
    if pool not in POOLS:
        # D3D9: no D3DPOOL has this value; the oracle accepts it (texture_probe pool_7), d3d9emu rejects
        # it as it does for buffers (test_validation test_undefined_pool_is_rejected)
        raise fail(f"Pool {pool} is not a D3DPOOL (DEFAULT 0, MANAGED 1, SYSTEMMEM 2, SCRATCH 3)")
    if fmt not in texformats.FORMATS:
        # D3D9: texture_probe fmt_unknown, fmt_0x12345, fmt_r8g8b8, fmt_p8, fmt_vertexdata:
        # D3DERR_INVALIDCALL. The oracle also takes D3DFMT_INDEX16 and depth formats, which no texture
        # stage can sample as colour: rejected too.
        raise fail(f"Format {fmt} is not a texture format d3d9emu samples")
    if usage & D3DUSAGE_RENDERTARGET:
        # D3D9: render-target textures exist only in the default pool (usage_rendertarget_managed) and
        # never DYNAMIC (usage_dynamic_rendertarget) or compressed (usage_rendertarget_dxt1)
        if pool != D3DPOOL_DEFAULT or usage & D3DUSAGE_DYNAMIC or texformats.FORMATS[fmt].block:
            raise fail(
                f"Usage {usage:#x}: D3DUSAGE_RENDERTARGET needs D3DPOOL_DEFAULT, an uncompressed format "
                "and no DYNAMIC"
            )
        if fmt not in RENDER_TARGET_FORMATS:
            # D3D9: the oracle makes R5G6B5 and A16B16G16R16F render-target textures too (target_probe
            # ctex_rt_r5g6b5, ctex_rt_a16b16g16r16f); the backends render 8-bit BGRA only
            raise fail(
                f"Format {fmt}: render-target textures are emulated in D3DFMT_A8R8G8B8 and X8R8G8B8 only",
                D3DERR_NOTAVAILABLE,
            )
        if usage & D3DUSAGE_AUTOGENMIPMAP:
            # D3D9: the oracle takes the pair (target_probe ctex_rt_autogen); the sublevels would have to be
            # generated from the GPU's level 0 after every draw
            raise fail("D3DUSAGE_RENDERTARGET with AUTOGENMIPMAP is not emulated", D3DERR_NOTAVAILABLE)
    if usage & D3DUSAGE_DEPTHSTENCIL:
        # D3D9: texture_probe usage_depthstencil_a8r8g8b8: D3DERR_INVALIDCALL
        raise fail("D3DUSAGE_DEPTHSTENCIL needs a depth format, which d3d9emu textures do not have")
    if usage & D3DUSAGE_WRITEONLY:
        # D3D9: texture_probe usage_writeonly: D3DERR_INVALIDCALL (a buffer usage)
        raise fail("D3DUSAGE_WRITEONLY is a buffer usage")
    if usage & D3DUSAGE_DYNAMIC and pool not in (D3DPOOL_DEFAULT, D3DPOOL_SYSTEMMEM):
        # D3D9: texture_probe usage_dynamic_managed, usage_dynamic_scratch
        raise fail("D3DUSAGE_DYNAMIC needs D3DPOOL_DEFAULT or D3DPOOL_SYSTEMMEM")
    if usage & D3DUSAGE_AUTOGENMIPMAP and pool == D3DPOOL_SYSTEMMEM:
        # D3D9: texture_probe autogen_systemmem
        raise fail("D3DUSAGE_AUTOGENMIPMAP is not available in D3DPOOL_SYSTEMMEM")


def _levels_and_size(width: int, height: int, Levels: Any, usage: int, fmt: int, pool: int) -> int:
    """The level count a texture of these arguments gets, or the failure."""
    levels = uint("Levels", Levels)
    if width == 0 or height == 0:
        # D3D9: texture_probe tex_width_0, cube_edge_0
        raise fail(f"the size {width}x{height} is empty")
    chain = texformats.chain_length(width, height)
    if texformats.level_bytes(fmt, width, height) > ADDRESSABLE_BYTES:
        # D3D9: a level no 32-bit size can hold is D3DERR_INVALIDCALL before the caps are read
        # (validation_probe tex_create_huge: 65536x65536; tex_create_16385 gets D3DERR_NOTAVAILABLE)
        raise fail(f"the size {width}x{height} takes more than 4 GiB")
    limit_w, limit_h = _CAPS.MaxTextureWidth, _CAPS.MaxTextureHeight
    # D3D9: beyond D3DCAPS9.MaxTextureWidth/Height is D3DERR_NOTAVAILABLE in the pools a device samples;
    # scratch and system-memory textures may be larger (texture_probe tex_width_max_plus_1,
    # tex_width_max_plus_1_scratch)
    if pool in (D3DPOOL_DEFAULT, D3DPOOL_MANAGED) and (width > limit_w or height > limit_h):
        raise fail(f"the size {width}x{height} exceeds D3DCAPS9's {limit_w}x{limit_h}", D3DERR_NOTAVAILABLE)
    if texformats.FORMATS[fmt].block and (width % texformats.BLOCK or height % texformats.BLOCK):
        # D3D9: DXT textures are whole 4x4 blocks at level 0, in every pool, 1x1 and 2x2 included
        # (texture_probe dxt1_5x5_*, dxt1_1x1_managed); their smaller sublevels exist (dxt1_16x16_pitch_4)
        raise fail(f"a {texformats.FORMATS[fmt].name} texture of {width}x{height} is not whole 4x4 blocks")
    if usage & D3DUSAGE_AUTOGENMIPMAP:
        # D3D9: Levels 0 or 1 (texture_probe autogen_managed_levels_1, autogen_managed_levels_2)
        if levels > 1:
            raise fail(f"Levels {levels} with D3DUSAGE_AUTOGENMIPMAP: must be 0 or 1")
        levels = chain
    elif levels == 0:
        levels = chain
    elif levels > chain:
        # D3D9: the D3D9 reference pages allow at most the chain down to 1x1; the oracle accepts more
        # and reports them (texture_probe tex_64x64_levels_8), levels that have no defined size
        raise fail(f"Levels {levels} exceeds the {chain} levels of a {width}x{height} mip chain")
    total = sum(
        texformats.level_bytes(fmt, *texformats.level_size(width, height, level)) for level in range(levels)
    )
    if total > MAX_TEXTURE_BYTES:
        raise fail(
            f"the texture would take {total} bytes (at most {MAX_TEXTURE_BYTES})", D3DERR_OUTOFVIDEOMEMORY
        )
    return levels


def create_texture(
    device: Any, seam: BackendSeam, width: Any, height: Any, levels: Any, usage: Any, fmt: Any, pool: Any
) -> IDirect3DTexture9:
    """What IDirect3DDevice9::CreateTexture(Width, Height, Levels, Usage, Format, Pool) creates, checked
    as D3D9 checks it (``fail`` for invalid arguments)."""
    w, h = uint("Width", width), uint("Height", height)
    usage_bits, format_value, pool_value = dword("Usage", usage), dword("Format", fmt), dword("Pool", pool)
    _check_pool_and_usage(usage_bits, format_value, pool_value)
    count = _levels_and_size(w, h, levels, usage_bits, format_value, pool_value)
    if usage_bits & D3DUSAGE_AUTOGENMIPMAP:
        count = 1
    return IDirect3DTexture9(device, seam, w, h, count, usage_bits, format_value, pool_value)


def create_cube_texture(
    device: Any, seam: BackendSeam, edge_length: Any, levels: Any, usage: Any, fmt: Any, pool: Any
) -> IDirect3DCubeTexture9:
    """What IDirect3DDevice9::CreateCubeTexture(EdgeLength, Levels, Usage, Format, Pool) creates, checked
    as D3D9 checks it (``fail`` for invalid arguments)."""
    edge = uint("EdgeLength", edge_length)
    usage_bits, format_value, pool_value = dword("Usage", usage), dword("Format", fmt), dword("Pool", pool)
    _check_pool_and_usage(usage_bits, format_value, pool_value)
    count = _levels_and_size(edge, edge, levels, usage_bits, format_value, pool_value)
    if usage_bits & D3DUSAGE_AUTOGENMIPMAP:
        count = 1
    return IDirect3DCubeTexture9(device, seam, edge, count, usage_bits, format_value, pool_value)


def create_volume_texture(
    device: Any,
    seam: BackendSeam,
    width: Any,
    height: Any,
    depth: Any,
    levels: Any,
    usage: Any,
    fmt: Any,
    pool: Any,
) -> IDirect3DVolumeTexture9:
    """What IDirect3DDevice9::CreateVolumeTexture(Width, Height, Depth, Levels, Usage, Format, Pool)
    creates, checked as D3D9 checks it (``fail`` for invalid arguments)."""
    w, h, d = uint("Width", width), uint("Height", height), uint("Depth", depth)
    usage_bits, format_value, pool_value = dword("Usage", usage), dword("Format", fmt), dword("Pool", pool)
    if usage_bits & (D3DUSAGE_RENDERTARGET | D3DUSAGE_AUTOGENMIPMAP):
        # volume textures are never render targets (D3D9 has no way to bind a volume as one); AUTOGENMIPMAP
        # is refused as well: assumed, not probed on the oracle
        raise fail(f"Usage {usage_bits:#x}: volume textures take no D3DUSAGE_RENDERTARGET or AUTOGENMIPMAP")
    _check_pool_and_usage(usage_bits, format_value, pool_value)
    if texformats.FORMATS[format_value].block:
        # D3D9: DXTn volume textures exist where CheckDeviceFormat (D3DRTYPE_VOLUMETEXTURE) offers them;
        # d3d9emu decodes DXT blocks of 2D levels only and answers as a device without that format
        raise fail(f"Format {format_value}: compressed volume textures are not emulated", D3DERR_NOTAVAILABLE)
    if w == 0 or h == 0 or d == 0:
        raise fail(f"the size {w}x{h}x{d} is empty")
    extent = _CAPS.MaxVolumeExtent
    # D3D9: beyond D3DCAPS9.MaxVolumeExtent is D3DERR_NOTAVAILABLE in the pools a device samples, as
    # beyond MaxTextureWidth is for 2D textures (texture_probe tex_width_max_plus_1; assumed for volumes)
    if pool_value in (D3DPOOL_DEFAULT, D3DPOOL_MANAGED) and max(w, h, d) > extent:
        raise fail(f"the size {w}x{h}x{d} exceeds D3DCAPS9's MaxVolumeExtent {extent}", D3DERR_NOTAVAILABLE)
    chain = texformats.chain_length(max(w, h), d)
    count = uint("Levels", levels)
    if count == 0:
        count = chain
    elif count > chain:
        raise fail(f"Levels {count} exceeds the {chain} levels of a {w}x{h}x{d} mip chain")
    total = sum(
        texformats.level_bytes(format_value, *texformats.level_size(w, h, level)) * max(1, d >> level)
        for level in range(count)
    )
    if total > MAX_TEXTURE_BYTES:
        raise fail(
            f"the texture would take {total} bytes (at most {MAX_TEXTURE_BYTES})", D3DERR_OUTOFVIDEOMEMORY
        )
    return IDirect3DVolumeTexture9(device, seam, w, h, d, count, usage_bits, format_value, pool_value)
