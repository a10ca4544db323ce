"""ID3DXSprite: textured, coloured screen-space (or object-space) quads batched and drawn through the
device's public D3D9 API, as D3DX draws them.

Begin sets the device states D3DX sets (the ID3DXSprite::Begin reference page lists them; the oracle's
values read back inside Begin/End are tests/oracle/sprite_font_probe.txt), the screen-space transforms
(WORLD and VIEW identity, PROJECTION an off-centre orthographic projection shifted by half a pixel so that
texel centres land on pixel centres) and captures the device state End puts back, as D3DX's state block
does. Flush and End draw the batch: SetFVF(D3DFVF_XYZ | D3DFVF_DIFFUSE | D3DFVF_TEX1), SetTexture(0, ...)
and one DrawPrimitiveUP(D3DPT_TRIANGLELIST) per run of sprites that share a texture.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..arguments import dword, matrix, of_type
from ..constants import (
    D3D_OK,
    D3DBLEND_INVSRCALPHA,
    D3DBLEND_SRCALPHA,
    D3DBLENDOP_ADD,
    D3DCMP_GREATER,
    D3DCULL_NONE,
    D3DFILL_SOLID,
    D3DFVF_DIFFUSE,
    D3DFVF_TEX1,
    D3DFVF_XYZ,
    D3DMCS_COLOR1,
    D3DPT_TRIANGLELIST,
    D3DPTFILTERCAPS_MAGFANISOTROPIC,
    D3DPTFILTERCAPS_MINFANISOTROPIC,
    D3DRENDERSTATETYPE,
    D3DRS_ALPHABLENDENABLE,
    D3DRS_ALPHAFUNC,
    D3DRS_ALPHAREF,
    D3DRS_ALPHATESTENABLE,
    D3DRS_BLENDOP,
    D3DRS_CLIPPING,
    D3DRS_CLIPPLANEENABLE,
    D3DRS_COLORWRITEENABLE,
    D3DRS_CULLMODE,
    D3DRS_DESTBLEND,
    D3DRS_DIFFUSEMATERIALSOURCE,
    D3DRS_ENABLEADAPTIVETESSELLATION,
    D3DRS_FILLMODE,
    D3DRS_FOGENABLE,
    D3DRS_INDEXEDVERTEXBLENDENABLE,
    D3DRS_LIGHTING,
    D3DRS_RANGEFOGENABLE,
    D3DRS_SEPARATEALPHABLENDENABLE,
    D3DRS_SHADEMODE,
    D3DRS_SPECULARENABLE,
    D3DRS_SRCBLEND,
    D3DRS_SRGBWRITEENABLE,
    D3DRS_STENCILENABLE,
    D3DRS_VERTEXBLEND,
    D3DRS_WRAP0,
    D3DSAMP_ADDRESSU,
    D3DSAMP_ADDRESSV,
    D3DSAMP_MAGFILTER,
    D3DSAMP_MAXANISOTROPY,
    D3DSAMP_MAXMIPLEVEL,
    D3DSAMP_MINFILTER,
    D3DSAMP_MIPFILTER,
    D3DSAMP_MIPMAPLODBIAS,
    D3DSAMP_SRGBTEXTURE,
    D3DSAMPLERSTATETYPE,
    D3DSHADE_GOURAUD,
    D3DTA_DIFFUSE,
    D3DTA_TEXTURE,
    D3DTADDRESS_CLAMP,
    D3DTEXF_ANISOTROPIC,
    D3DTEXF_LINEAR,
    D3DTEXTURESTAGESTATETYPE,
    D3DTOP_DISABLE,
    D3DTOP_MODULATE,
    D3DTS_PROJECTION,
    D3DTS_VIEW,
    D3DTS_WORLD,
    D3DTSS_ALPHAARG1,
    D3DTSS_ALPHAARG2,
    D3DTSS_ALPHAOP,
    D3DTSS_COLORARG1,
    D3DTSS_COLORARG2,
    D3DTSS_COLOROP,
    D3DTSS_TEXCOORDINDEX,
    D3DTSS_TEXTURETRANSFORMFLAGS,
    D3DTTFF_DISABLE,
    D3DVBF_DISABLE,
    D3DXSPRITE_ALPHABLEND,
    D3DXSPRITE_BILLBOARD,
    D3DXSPRITE_DO_NOT_ADDREF_TEXTURE,
    D3DXSPRITE_DONOTMODIFY_RENDERSTATE,
    D3DXSPRITE_DONOTSAVESTATE,
    D3DXSPRITE_OBJECTSPACE,
    D3DXSPRITE_SORT_DEPTH_BACKTOFRONT,
    D3DXSPRITE_SORT_DEPTH_FRONTTOBACK,
    D3DXSPRITE_SORT_TEXTURE,
    HRESULT,
)
from ..interface import D3DObject, d3d_method, d3dx_function, fail
from ..structs import D3DVECTOR, RECT
from ..textures import IDirect3DTexture9
from .math import D3DXMATRIX, D3DXMatrixOrthoOffCenterLH

SPRITE_VERTEX = np.dtype([("position", "<f4", (3,)), ("diffuse", "<u4"), ("tex0", "<f4", (2,))])
SPRITE_FVF = D3DFVF_XYZ | D3DFVF_DIFFUSE | D3DFVF_TEX1
BEGIN_FLAGS = (
    D3DXSPRITE_DONOTSAVESTATE
    | D3DXSPRITE_DONOTMODIFY_RENDERSTATE
    | D3DXSPRITE_OBJECTSPACE
    | D3DXSPRITE_BILLBOARD
    | D3DXSPRITE_ALPHABLEND
    | D3DXSPRITE_SORT_TEXTURE
    | D3DXSPRITE_SORT_DEPTH_FRONTTOBACK
    | D3DXSPRITE_SORT_DEPTH_BACKTOFRONT
    | D3DXSPRITE_DO_NOT_ADDREF_TEXTURE
)
STAGES = 8
TRANSFORMS = (D3DTS_WORLD, D3DTS_VIEW, D3DTS_PROJECTION)
COLOR_WRITE_ALL = 0xF  # D3DCOLORWRITEENABLE_RED | GREEN | BLUE | ALPHA


class _Saved:
    """The device state End puts back: what a D3DSBT_ALL state block holds of the fixed-function
    pipeline (render states, the eight stages, their samplers and textures, FVF, the three transforms,
    stream 0 and the indices)."""

    def __init__(self, device: Any) -> None:
        self.render = {state: device.GetRenderState(state) for state in D3DRENDERSTATETYPE}
        self.stages = [
            {kind: device.GetTextureStageState(stage, kind) for kind in D3DTEXTURESTAGESTATETYPE}
            for stage in range(STAGES)
        ]
        self.samplers = [
            {kind: device.GetSamplerState(stage, kind) for kind in D3DSAMPLERSTATETYPE}
            for stage in range(STAGES)
        ]
        self.textures = [device.GetTexture(stage) for stage in range(STAGES)]
        self.fvf = device.GetFVF()
        self.transforms = {state: device.GetTransform(state) for state in TRANSFORMS}
        self.stream = device.GetStreamSource(0)
        self.indices = device.GetIndices()

    def restore(self, device: Any) -> None:
        """Sets back each value that differs from what the device holds now."""
        for state, value in self.render.items():
            if device.GetRenderState(state) != value:
                device.SetRenderState(state, value)
        for stage in range(STAGES):
            for kind, value in self.stages[stage].items():
                if device.GetTextureStageState(stage, kind) != value:
                    device.SetTextureStageState(stage, kind, value)
            for kind, value in self.samplers[stage].items():
                if device.GetSamplerState(stage, kind) != value:
                    device.SetSamplerState(stage, kind, value)
            if device.GetTexture(stage) is not self.textures[stage]:
                device.SetTexture(stage, self.textures[stage])
        device.SetFVF(self.fvf)
        for state, value in self.transforms.items():
            device.SetTransform(state, value)
        buffer, offset, stride = self.stream
        device.SetStreamSource(0, buffer, offset, stride)
        device.SetIndices(self.indices)


def _vector(name: str, value: Any) -> tuple[float, float, float]:
    if value is None:
        return (0.0, 0.0, 0.0)
    if isinstance(value, D3DVECTOR):
        return (float(value.x), float(value.y), float(value.z))
    if isinstance(value, (tuple, list, np.ndarray)) and len(value) == 3:
        return (float(value[0]), float(value[1]), float(value[2]))
    raise fail(f"{name} must be a D3DXVECTOR3, got {value!r}")


class ID3DXSprite(D3DObject):
    """A D3DX sprite batch on one device (D3DXCreateSprite).

    Beyond D3DX: none. Not checked on the oracle: BILLBOARD (drawn facing the viewer of
    SetWorldViewLH/RH: the sprite's corners offset along the view's x and y axes around its centre) and
    the depth sorts (stable sorts on the transformed z).
    """

    _released_message = "the sprite was released"

    def __init__(self, device: Any) -> None:
        super().__init__(owner=device)
        self._device = device
        self._transform = np.eye(4)
        self._world = np.eye(4)
        self._view = np.eye(4)
        self._flags = 0
        self._begun = False
        self._saved: _Saved | None = None
        self._batch: list[tuple[Any, np.ndarray, float]] = []

    @d3d_method
    def GetDevice(self) -> Any:
        """HRESULT GetDevice(LPDIRECT3DDEVICE9 *ppDevice)"""
        return self._device

    @d3d_method
    def GetTransform(self) -> D3DXMATRIX:
        """HRESULT GetTransform(D3DXMATRIX *pTransform)"""
        return D3DXMATRIX(self._transform)

    @d3d_method
    def SetTransform(self, pTransform: Any) -> HRESULT:
        """HRESULT SetTransform(const D3DXMATRIX *pTransform)

        The matrix each later Draw applies to its sprite's corners (after pCenter and pPosition)."""
        if pTransform is None:
            raise fail("pTransform is NULL")
        self._transform = matrix("pTransform", pTransform)
        return D3D_OK

    @d3d_method
    def SetWorldViewLH(self, pWorld: Any, pView: Any) -> HRESULT:
        """HRESULT SetWorldViewLH(const D3DXMATRIX *pWorld, const D3DXMATRIX *pView)"""
        return self._set_world_view(pWorld, pView)

    @d3d_method
    def SetWorldViewRH(self, pWorld: Any, pView: Any) -> HRESULT:
        """HRESULT SetWorldViewRH(const D3DXMATRIX *pWorld, const D3DXMATRIX *pView)"""
        return self._set_world_view(pWorld, pView)

    def _set_world_view(self, world: Any, view: Any) -> HRESULT:
        if world is not None:
            self._world = matrix("pWorld", world)
        if view is not None:
            self._view = matrix("pView", view)
        return D3D_OK

    @d3d_method
    def Begin(self, Flags: int) -> HRESULT:
        """HRESULT Begin(DWORD Flags)

        Captures the device state (unless D3DXSPRITE_DONOTSAVESTATE), sets the sprite render, stage and
        sampler states (unless D3DXSPRITE_DONOTMODIFY_RENDERSTATE) and the screen-space transforms
        (unless D3DXSPRITE_OBJECTSPACE)."""
        flags = dword("Flags", Flags)
        if self._begun:
            # D3D9: a second Begin before End is D3DERR_INVALIDCALL (sprite_font_probe begin_twice)
            raise fail("the sprite is already between Begin and End")
        if flags & ~BEGIN_FLAGS:
            raise fail(f"Flags {flags:#x} holds bits that are no D3DXSPRITE flag")
        device = self._device
        device.check_alive()
        self._saved = None if flags & D3DXSPRITE_DONOTSAVESTATE else _Saved(device)
        if not flags & D3DXSPRITE_DONOTMODIFY_RENDERSTATE:
            self._set_states(flags)
        if not flags & D3DXSPRITE_OBJECTSPACE:
            self._set_screen_space()
        self._flags = flags
        self._begun = True
        self._batch = []
        return D3D_OK

    def _set_states(self, flags: int) -> None:
        device = self._device
        caps = device.GetDeviceCaps()
        blend = bool(flags & D3DXSPRITE_ALPHABLEND)
        # D3D9: the ID3DXSprite::Begin page lists these states and values; the oracle reads the same back
        # inside Begin (sprite_font_probe state lines). ALPHATESTENABLE's value is the device's
        # AlphaCmpCaps, as that page says and the oracle shows (0xff). Without D3DXSPRITE_ALPHABLEND
        # Windows draws sprites opaque (the D3DXSPRITE page: ALPHABLEND "enables alpha blending with
        # D3DRS_ALPHATESTENABLE set to TRUE"); the oracle (Wine's d3dx9) blends whatever the flags.
        render = {
            D3DRS_ALPHABLENDENABLE: int(blend),
            D3DRS_ALPHAFUNC: D3DCMP_GREATER,
            D3DRS_ALPHAREF: 0,
            D3DRS_ALPHATESTENABLE: caps.AlphaCmpCaps if blend else 0,
            D3DRS_BLENDOP: D3DBLENDOP_ADD,
            D3DRS_CLIPPING: 1,
            D3DRS_CLIPPLANEENABLE: 0,
            D3DRS_COLORWRITEENABLE: COLOR_WRITE_ALL,
            D3DRS_CULLMODE: D3DCULL_NONE,
            D3DRS_DESTBLEND: D3DBLEND_INVSRCALPHA,
            D3DRS_DIFFUSEMATERIALSOURCE: D3DMCS_COLOR1,
            D3DRS_ENABLEADAPTIVETESSELLATION: 0,
            D3DRS_FILLMODE: D3DFILL_SOLID,
            D3DRS_FOGENABLE: 0,
            D3DRS_INDEXEDVERTEXBLENDENABLE: 0,
            D3DRS_LIGHTING: 0,
            D3DRS_RANGEFOGENABLE: 0,
            D3DRS_SEPARATEALPHABLENDENABLE: 0,
            D3DRS_SHADEMODE: D3DSHADE_GOURAUD,
            D3DRS_SPECULARENABLE: 0,
            D3DRS_SRCBLEND: D3DBLEND_SRCALPHA,
            D3DRS_SRGBWRITEENABLE: 0,
            D3DRS_STENCILENABLE: 0,
            D3DRS_VERTEXBLEND: D3DVBF_DISABLE,
            D3DRS_WRAP0: 0,
        }
        for state, value in render.items():
            device.SetRenderState(state, value)
        stage0 = {
            D3DTSS_COLOROP: D3DTOP_MODULATE,
            D3DTSS_COLORARG1: D3DTA_TEXTURE,
            D3DTSS_COLORARG2: D3DTA_DIFFUSE,
            D3DTSS_ALPHAOP: D3DTOP_MODULATE,
            D3DTSS_ALPHAARG1: D3DTA_TEXTURE,
            D3DTSS_ALPHAARG2: D3DTA_DIFFUSE,
            D3DTSS_TEXCOORDINDEX: 0,
            D3DTSS_TEXTURETRANSFORMFLAGS: D3DTTFF_DISABLE,
        }
        for kind, value in stage0.items():
            device.SetTextureStageState(0, kind, value)
        device.SetTextureStageState(1, D3DTSS_COLOROP, D3DTOP_DISABLE)
        device.SetTextureStageState(1, D3DTSS_ALPHAOP, D3DTOP_DISABLE)
        # D3D9: ANISOTROPIC where the device filters so, with its MaxAnisotropy (the oracle: 3 and 16)
        anisotropic = caps.TextureFilterCaps & D3DPTFILTERCAPS_MINFANISOTROPIC
        min_filter = D3DTEXF_ANISOTROPIC if anisotropic else D3DTEXF_LINEAR
        mag_anisotropic = caps.TextureFilterCaps & D3DPTFILTERCAPS_MAGFANISOTROPIC
        sampler = {
            D3DSAMP_ADDRESSU: D3DTADDRESS_CLAMP,
            D3DSAMP_ADDRESSV: D3DTADDRESS_CLAMP,
            D3DSAMP_MAGFILTER: D3DTEXF_ANISOTROPIC if mag_anisotropic else D3DTEXF_LINEAR,
            D3DSAMP_MINFILTER: min_filter,
            D3DSAMP_MIPFILTER: D3DTEXF_LINEAR,
            D3DSAMP_MIPMAPLODBIAS: 0,
            D3DSAMP_MAXMIPLEVEL: 0,
            D3DSAMP_MAXANISOTROPY: max(1, caps.MaxAnisotropy),
            D3DSAMP_SRGBTEXTURE: 0,
        }
        for kind, value in sampler.items():
            device.SetSamplerState(0, kind, value)

    def _set_screen_space(self) -> None:
        device = self._device
        vp = device.GetViewport()
        identity = np.eye(4)
        device.SetTransform(D3DTS_WORLD, identity)
        device.SetTransform(D3DTS_VIEW, identity)
        # D3D9: the oracle's PROJECTION inside Begin is this off-centre projection of the viewport moved
        # by half a pixel (sprite_font_probe: _11 = 2/W, _41 = -(W + 1)/W), so that a sprite at integer
        # pixels maps each texel centre to a pixel centre
        projection = D3DXMatrixOrthoOffCenterLH(
            vp.X + 0.5, vp.X + vp.Width + 0.5, vp.Y + vp.Height + 0.5, vp.Y + 0.5, vp.MinZ, vp.MaxZ
        )
        device.SetTransform(D3DTS_PROJECTION, projection)

    def _texture_size(self, texture: Any) -> tuple[int, int]:
        desc = texture.GetLevelDesc(0)
        if not hasattr(desc, "Width"):
            raise fail("the texture's GetLevelDesc failed", int(desc))
        return int(desc.Width), int(desc.Height)

    @d3d_method
    def Draw(
        self, pTexture: Any, pSrcRect: Any, pCenter: Any, pPosition: Any, Color: int
    ) -> HRESULT:
        """HRESULT Draw(LPDIRECT3DTEXTURE9 pTexture, const RECT *pSrcRect, const D3DXVECTOR3 *pCenter,
        const D3DXVECTOR3 *pPosition, D3DCOLOR Color)

        Adds the sprite to the batch: the texels of pSrcRect (NULL: the whole texture), one texel per unit,
        with pCenter at pPosition (NULL: the origin), transformed by SetTransform's matrix, each texel
        modulated by Color."""
        if not self._begun:
            raise fail("Draw needs Begin first")  # D3D9: sprite_font_probe draw_outside_begin
        if pTexture is None:
            raise fail("pTexture is NULL")  # D3D9: sprite_font_probe draw_null_texture
        texture = of_type("pTexture", pTexture, IDirect3DTexture9)
        texture.check_alive()
        color = dword("Color", Color)
        width, height = self._texture_size(texture)
        if pSrcRect is None:
            left, top, right, bottom = 0, 0, width, height
        else:
            rect = of_type("pSrcRect", pSrcRect, RECT)
            left, top, right, bottom = rect.left, rect.top, rect.right, rect.bottom
        cx, cy, cz = _vector("pCenter", pCenter)
        px, py, pz = _vector("pPosition", pPosition)
        w, h = right - left, bottom - top
        corners = np.array(
            [[0, 0], [w, 0], [0, h], [w, 0], [w, h], [0, h]], dtype=np.float64
        )
        local = np.empty((6, 4))
        local[:, 0] = corners[:, 0] - cx + px
        local[:, 1] = corners[:, 1] - cy + py
        local[:, 2] = pz - cz
        local[:, 3] = 1.0
        if self._flags & D3DXSPRITE_BILLBOARD:
            positions = self._billboard(local)
        else:
            placed = local @ self._transform
            positions = placed[:, :3] / placed[:, 3:4]
        vertices = np.zeros(6, SPRITE_VERTEX)
        vertices["position"] = positions
        vertices["diffuse"] = color
        vertices["tex0"][:, 0] = (left + corners[:, 0]) / width
        vertices["tex0"][:, 1] = (top + corners[:, 1]) / height
        self._batch.append((texture, vertices, float(positions[:, 2].mean())))
        return D3D_OK

    def _billboard(self, local: np.ndarray) -> np.ndarray:
        """View-space corners of a sprite facing the viewer: its transformed centre moved into view space
        by the world and view of SetWorldViewLH/RH, its corners offset along the view's axes."""
        centre = local.mean(axis=0) @ self._transform
        centre = centre / centre[3]
        eye = centre @ self._world @ self._view
        offsets = (local - local.mean(axis=0))[:, :2]
        return np.column_stack(
            [eye[0] + offsets[:, 0], eye[1] - offsets[:, 1], np.full(len(local), eye[2] / eye[3])]
        )

    @d3d_method
    def Flush(self) -> HRESULT:
        """HRESULT Flush()

        Draws the batch: one DrawPrimitiveUP per run of sprites sharing a texture (sorted by texture
        with D3DXSPRITE_SORT_TEXTURE, by depth with the SORT_DEPTH flags)."""
        if not self._begun:
            raise fail("Flush needs Begin first")  # D3D9: sprite_font_probe flush_outside_begin
        return self._flush()

    def _flush(self) -> HRESULT:
        batch, self._batch = self._batch, []
        if not batch:
            return D3D_OK
        flags = self._flags
        if flags & D3DXSPRITE_SORT_TEXTURE:
            order = {id(texture): i for i, (texture, _, _) in reversed(list(enumerate(batch)))}
            batch.sort(key=lambda item: order[id(item[0])])
        if flags & D3DXSPRITE_SORT_DEPTH_BACKTOFRONT:
            batch.sort(key=lambda item: -item[2])
        elif flags & D3DXSPRITE_SORT_DEPTH_FRONTTOBACK:
            batch.sort(key=lambda item: item[2])
        device = self._device
        if flags & D3DXSPRITE_BILLBOARD:
            device.SetTransform(D3DTS_WORLD, np.eye(4))
            device.SetTransform(D3DTS_VIEW, np.eye(4))
        hr = device.SetFVF(SPRITE_FVF)
        start = 0
        while hr == D3D_OK and start < len(batch):
            texture = batch[start][0]
            end = start
            while end < len(batch) and batch[end][0] is texture:
                end += 1
            vertices = np.concatenate([item[1] for item in batch[start:end]])
            hr = device.SetTexture(0, texture)
            if hr == D3D_OK:
                count = 2 * (end - start)
                hr = device.DrawPrimitiveUP(D3DPT_TRIANGLELIST, count, vertices, SPRITE_VERTEX.itemsize)
            start = end
        return hr

    @d3d_method
    def End(self) -> HRESULT:
        """HRESULT End()

        Draws the batch, then sets back the state Begin captured (unless D3DXSPRITE_DONOTSAVESTATE)."""
        if not self._begun:
            raise fail("End needs Begin first")  # D3D9: sprite_font_probe end_outside_begin
        self._begun = False
        try:
            hr = self._flush()
        finally:
            saved, self._saved = self._saved, None
            if saved is not None:
                saved.restore(self._device)
        return hr

    @d3d_method
    def OnLostDevice(self) -> HRESULT:
        """HRESULT OnLostDevice()

        Drops the batch and ends the sprite without drawing (its state put back)."""
        if self._begun:
            self._begun = False
            self._batch = []
            saved, self._saved = self._saved, None
            if saved is not None:
                saved.restore(self._device)
        return D3D_OK

    @d3d_method
    def OnResetDevice(self) -> HRESULT:
        """HRESULT OnResetDevice()"""
        return D3D_OK

    def Release(self) -> int:
        """ULONG Release()"""
        self._released = True
        self._batch = []
        self._saved = None
        return 0


@d3dx_function
def D3DXCreateSprite(pDevice: Any) -> ID3DXSprite:
    """HRESULT D3DXCreateSprite(LPDIRECT3DDEVICE9 pDevice, LPD3DXSPRITE *ppSprite)"""
    if pDevice is None:
        raise fail("pDevice is NULL")
    if not isinstance(pDevice, D3DObject) or pDevice.interface_name != "IDirect3DDevice9":
        raise fail(f"pDevice must be an IDirect3DDevice9, got {type(pDevice).__name__}")
    pDevice.check_alive()
    return ID3DXSprite(pDevice)
