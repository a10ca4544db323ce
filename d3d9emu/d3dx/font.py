"""ID3DXFont: text laid out as D3DX's DrawText lays it out, its glyphs rasterised by Pillow's FreeType and
cached in A8R8G8B8 textures (white, coverage in alpha), drawn as sprites through an ID3DXSprite.

The glyphs cannot equal Windows' (GDI's rasteriser and fonts): the face is the system font fontconfig
(fc-match) picks for the face name (Arial: Liberation Sans, its metric twin, where installed; DejaVu Sans
usually otherwise), Pillow's bundled font where there is no fontconfig. What does follow D3DX is measured
on the oracle (tests/oracle/sprite_font_probe.txt): the rectangle DT_CALCRECT returns for each format, the
value DrawText returns, where a line starts for DT_LEFT/CENTER/RIGHT and DT_TOP/VCENTER/BOTTOM, word
breaks, newlines, Count, and the colour: Color modulates the glyph texture, so a fully covered pixel is
Color exactly and a partly covered one blends with alpha coverage x Color's alpha.

Height > 0 is the cell height (one line is Height pixels); Height < 0 the character (em) height, and 0 a
16-pixel cell, as LOGFONT's lfHeight. Width is kept but not applied; MipLevels is kept, the glyph textures
have one level.
"""

from __future__ import annotations

import re
import shutil
import subprocess
from dataclasses import dataclass
from functools import lru_cache
from typing import Any

import numpy as np
from PIL import Image, ImageDraw, ImageFont

from ..arguments import dword, int32, of_type, uint
from ..constants import (
    D3D_OK,
    D3DFMT_A8R8G8B8,
    D3DPOOL_MANAGED,
    D3DXSPRITE_ALPHABLEND,
    D3DXSPRITE_SORT_TEXTURE,
    DT_BOTTOM,
    DT_CALCRECT,
    DT_CENTER,
    DT_NOCLIP,
    DT_RIGHT,
    DT_SINGLELINE,
    DT_VCENTER,
    DT_WORDBREAK,
    FW_SEMIBOLD,
    HRESULT,
    LF_FACESIZE,
    NONANTIALIASED_QUALITY,
)
from ..interface import D3DObject, d3d_method, d3dx_function, fail
from ..structs import D3DXFONT_DESC, RECT
from .math import D3DXVECTOR3
from .sprite import ID3DXSprite

PAGE_SIZE = 256
DEFAULT_CELL = 16  # lfHeight 0: the default cell height of a 96-dpi screen font
FALLBACK_FACE = "DejaVu Sans"


@lru_cache(maxsize=64)
def font_file(face: str, bold: bool, italic: bool) -> str | None:
    """The font file fontconfig picks for ``face`` (None where fc-match is missing or answers nothing)."""
    fc_match = shutil.which("fc-match")
    if fc_match is None:
        return None
    pattern = (face or FALLBACK_FACE) + (":bold" if bold else "") + (":italic" if italic else "")
    found = subprocess.run([fc_match, "-f", "%{file}", pattern], capture_output=True, text=True, check=False)
    return found.stdout.strip() or None


def _face(path: str | None, size: int) -> ImageFont.FreeTypeFont:
    if path is None:
        return ImageFont.load_default(size)  # type: ignore[return-value]
    return ImageFont.truetype(path, size)


@dataclass
class Glyph:
    """A cached glyph: its page and texels there, its offset from the pen and the line top, its advance."""

    page: int
    left: int
    top: int
    width: int
    height: int
    dx: int
    dy: int
    advance: int


class _Page:
    """One glyph texture and its shelves."""

    def __init__(self, device: Any, size: int) -> None:
        made = device.CreateTexture(size, size, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, None)
        if not isinstance(made, D3DObject):
            raise fail("CreateTexture of a glyph texture failed", int(made))
        self.texture = made
        self.size = size
        self.texels = np.zeros((size, size), np.uint32)
        self.x = self.y = self.shelf = 0
        self.dirty = False

    def place(self, width: int, height: int) -> tuple[int, int] | None:
        """Where a ``width`` x ``height`` glyph goes (one texel of padding), None when the page is full."""
        if self.x + width + 1 > self.size:
            self.x, self.y, self.shelf = 0, self.y + self.shelf, 0
        if self.y + height + 1 > self.size or width + 1 > self.size:
            return None
        spot = (self.x, self.y)
        self.x += width + 1
        self.shelf = max(self.shelf, height + 1)
        return spot

    def upload(self) -> None:
        locked = self.texture.LockRect(0, None, 0)
        if not hasattr(locked, "pBits"):
            raise fail("LockRect of a glyph texture failed", int(locked))
        try:
            locked.pBits.view("<u4")[: self.size, : self.size] = self.texels
        finally:
            self.texture.UnlockRect(0)
        self.dirty = False


class ID3DXFont(D3DObject):
    """A D3DX font on one device (D3DXCreateFont, D3DXCreateFontIndirect)."""

    _released_message = "the font was released"

    def __init__(self, device: Any, desc: D3DXFONT_DESC) -> None:
        super().__init__(owner=device)
        self._device = device
        self._desc = desc
        bold, italic = desc.Weight >= FW_SEMIBOLD, bool(desc.Italic)
        path = font_file(desc.FaceName, bold, italic)
        if desc.Height < 0:
            size = -desc.Height
            self._face = _face(path, size)
            ascent, descent = self._face.getmetrics()
            self._line = ascent + descent
        else:
            cell = desc.Height or DEFAULT_CELL
            size = cell
            self._face = _face(path, size)
            while size > 1 and sum(self._face.getmetrics()) > cell:
                size -= 1
                self._face = _face(path, size)
            ascent, descent = self._face.getmetrics()
            self._line = cell
        self._baseline = self._line - descent
        self._ascent = ascent
        self._mono = desc.Quality == NONANTIALIASED_QUALITY
        self._glyphs: dict[str, Glyph] = {}
        self._pages: list[_Page] = []
        self._sprite: ID3DXSprite | None = None

    # --- glyphs -------------------------------------------------------------------------------------
    def _rasterise(self, char: str) -> tuple[np.ndarray, int, int, int]:
        """The coverage (0..255) of ``char``, its offset from the pen and the line top, its advance."""
        face = self._face
        advance = int(round(face.getlength(char)))
        x0, y0, x1, y1 = face.getbbox(char)
        if x1 <= x0 or y1 <= y0:
            return np.zeros((0, 0), np.uint8), 0, 0, advance
        image = Image.new("L", (x1 - x0, y1 - y0), 0)
        draw = ImageDraw.Draw(image)
        if self._mono:
            draw.fontmode = "1"
        draw.text((-x0, -y0), char, font=face, fill=255)
        top = self._baseline - self._ascent + y0
        return np.asarray(image), x0, top, advance

    def _ensure(self, text: str) -> None:
        """Rasterises and caches the glyphs of ``text`` not cached yet, then uploads the pages changed."""
        for char in dict.fromkeys(text):
            if char in self._glyphs or char in "\r\n":
                continue
            coverage, dx, dy, advance = self._rasterise(char)
            height, width = coverage.shape
            page_index, spot = 0, None
            if width and height:
                for index, page in enumerate(self._pages):
                    spot = page.place(width, height)
                    if spot is not None:
                        page_index = index
                        break
                if spot is None:
                    size = max(PAGE_SIZE, 1 << max(width, height).bit_length())
                    self._pages.append(_Page(self._device, size))
                    page_index = len(self._pages) - 1
                    spot = self._pages[page_index].place(width, height)
                assert spot is not None
                page = self._pages[page_index]
                x, y = spot
                page.texels[y : y + height, x : x + width] = (coverage.astype(np.uint32) << 24) | 0xFFFFFF
                page.dirty = True
            x, y = spot or (0, 0)
            self._glyphs[char] = Glyph(page_index, x, y, width, height, dx, dy, advance)
        for page in self._pages:
            if page.dirty:
                page.upload()

    # --- layout -------------------------------------------------------------------------------------
    def _width(self, text: str) -> int:
        return sum(self._glyphs[char].advance for char in text if char not in "\r\n")

    def _lines(self, text: str, fmt: int, width: int) -> list[str]:
        if fmt & DT_SINGLELINE:
            # D3D9: a single line draws newlines as nothing (sprite_font_probe calcrect_singleline_newline)
            return [text.replace("\r", "").replace("\n", "")]
        lines: list[str] = []
        for hard in text.replace("\r\n", "\n").split("\n"):
            if not fmt & DT_WORDBREAK:
                lines.append(hard)
                continue
            # D3D9: DT_WORDBREAK breaks between words only; a word wider than the rectangle keeps its own
            # line and widens the DT_CALCRECT rectangle (sprite_font_probe calcrect_wrap)
            line = ""
            for token in re.findall(r"\S+|\s+", hard):
                if line and not token.isspace() and self._width((line + token).rstrip()) > width:
                    lines.append(line.rstrip())
                    line = ""
                if line or not token.isspace():
                    line += token
            lines.append(line.rstrip())
        return lines

    def _layout(
        self, text: str, fmt: int, rect: tuple[int, int, int, int]
    ) -> tuple[list[tuple[str, int, int]], tuple[int, int, int, int], int]:
        """Each line with its pen position, the DT_CALCRECT rectangle, and DrawText's value."""
        left, top, right, bottom = rect
        self._ensure(text)
        lines = self._lines(text, fmt, right - left)
        widths = [self._width(line) for line in lines]
        block_width, block_height = max(widths), self._line * len(lines)
        # D3D9: DT_VCENTER and DT_BOTTOM place the whole block, single line or not, and DrawText then
        # returns the offset from the rectangle's top to the text's bottom (sprite_font_probe
        # calcrect_vcenter 32, calcrect_bottom 48, calcrect_vcenter_multiline 40); otherwise the height
        if fmt & DT_BOTTOM:
            y = bottom - block_height
        elif fmt & DT_VCENTER:
            y = top + (bottom - top - block_height) // 2
        else:
            y = top
        placed = []
        for index, (line, width) in enumerate(zip(lines, widths, strict=True)):
            placed.append((line, self._x(fmt, left, right, width), y + index * self._line))
        block_left = self._x(fmt, left, right, block_width)
        calc = (block_left, y, block_left + block_width, y + block_height)
        value = y - top + block_height if fmt & (DT_VCENTER | DT_BOTTOM) else block_height
        return placed, calc, value

    @staticmethod
    def _x(fmt: int, left: int, right: int, width: int) -> int:
        # D3D9: DT_CENTER rounds the left edge down (sprite_font_probe calcrect_center: 19 in 4..60 for 25)
        if fmt & DT_CENTER:
            return left + (right - left - width) // 2
        if fmt & DT_RIGHT:
            return right - width
        return left

    # --- D3D methods --------------------------------------------------------------------------------
    @d3d_method
    def GetDevice(self) -> Any:
        """HRESULT GetDevice(LPDIRECT3DDEVICE9 *ppDevice)"""
        return self._device

    @d3d_method
    def GetDesc(self) -> D3DXFONT_DESC:
        """HRESULT GetDesc(D3DXFONT_DESC *pDesc)

        The description as given (D3D9: the oracle reports Height 16, Weight 400, MipLevels 1, FaceName
        "Arial" as created, and zeros for a font created with zeros: sprite_font_probe desc, desc_zero)."""
        return D3DXFONT_DESC(**{name: getattr(self._desc, name) for name in D3DXFONT_DESC.field_names})

    GetDescA = GetDesc
    GetDescW = GetDesc

    @d3d_method
    def PreloadCharacters(self, First: int, Last: int) -> HRESULT:
        """HRESULT PreloadCharacters(UINT First, UINT Last)"""
        first, last = uint("First", First), uint("Last", Last)
        if first <= last:
            self._ensure("".join(chr(code) for code in range(first, min(last, 0x10FFFF) + 1)))
        return D3D_OK

    @d3d_method
    def PreloadGlyphs(self, First: int, Last: int) -> HRESULT:
        """HRESULT PreloadGlyphs(UINT First, UINT Last)

        Glyph indices are those of the Windows font, which is not the one here: the characters First
        to Last are cached instead."""
        return self.PreloadCharacters(First, Last)

    @d3d_method
    def PreloadText(self, pString: str, Count: int) -> HRESULT:
        """HRESULT PreloadText(LPCTSTR pString, INT Count)"""
        if pString is None:
            raise fail("pString is NULL")
        self._ensure(_counted(pString, int32("Count", Count)))
        return D3D_OK

    PreloadTextA = PreloadText
    PreloadTextW = PreloadText

    @d3d_method
    def DrawText(self, pSprite: Any, pString: str, Count: int, pRect: Any, Format: int, Color: int) -> int:
        """INT DrawText(LPD3DXSPRITE pSprite, LPCTSTR pString, INT Count, LPRECT pRect, DWORD Format,
        D3DCOLOR Color)

        Draws the text (through pSprite, between its Begin and End, or through the font's own sprite,
        begun with D3DXSPRITE_ALPHABLEND | D3DXSPRITE_SORT_TEXTURE and ended here) and returns its height;
        with DT_CALCRECT draws nothing and sets pRect to the text's rectangle."""
        fmt, color = dword("Format", Format), dword("Color", Color)
        if pString is None:
            return 0
        text = _counted(pString, int32("Count", Count))
        if pSprite is not None:
            of_type("pSprite", pSprite, ID3DXSprite)
        if pRect is None:
            rect, fmt = (0, 0, 0, 0), fmt | DT_NOCLIP
        else:
            given = of_type("pRect", pRect, RECT)
            rect = (given.left, given.top, given.right, given.bottom)
        if not text:
            return 0  # D3D9: an empty string or Count 0 returns 0, pRect unchanged (calcrect_empty, _count0)
        placed, calc, value = self._layout(text, fmt, rect)
        if fmt & DT_CALCRECT:
            if pRect is not None:
                pRect.left, pRect.top, pRect.right, pRect.bottom = calc
            return value
        sprite = pSprite if pSprite is not None else self._own_sprite()
        if pSprite is None:
            hr = sprite.Begin(D3DXSPRITE_ALPHABLEND | D3DXSPRITE_SORT_TEXTURE)
            if hr != D3D_OK:
                return 0
        try:
            clip = None if fmt & DT_NOCLIP else rect
            for line, x, y in placed:
                self._draw_line(sprite, line, x, y, clip, color)
        finally:
            if pSprite is None:
                sprite.End()
        return value

    DrawTextA = DrawText
    DrawTextW = DrawText

    def _own_sprite(self) -> ID3DXSprite:
        if self._sprite is None:
            self._sprite = ID3DXSprite(self._device)
        return self._sprite

    def _draw_line(
        self, sprite: Any, line: str, x: int, y: int, clip: tuple[int, int, int, int] | None, color: int
    ) -> None:
        pen = x
        for char in line:
            glyph = self._glyphs[char]
            if glyph.width:
                left, top = pen + glyph.dx, y + glyph.dy
                src = [glyph.left, glyph.top, glyph.left + glyph.width, glyph.top + glyph.height]
                if clip is not None:
                    # clipped to the rectangle texel by texel: the glyph sits on whole pixels
                    cut_left, cut_top = max(0, clip[0] - left), max(0, clip[1] - top)
                    src[0] += cut_left
                    src[1] += cut_top
                    src[2] -= max(0, left + glyph.width - clip[2])
                    src[3] -= max(0, top + glyph.height - clip[3])
                    left, top = left + cut_left, top + cut_top
                if src[2] > src[0] and src[3] > src[1]:
                    page = self._pages[glyph.page].texture
                    position = D3DXVECTOR3(float(left), float(top), 0.0)
                    sprite.Draw(page, RECT(*src), None, position, color)
            pen += glyph.advance

    @d3d_method
    def OnLostDevice(self) -> HRESULT:
        """HRESULT OnLostDevice()"""
        if self._sprite is not None:
            self._sprite.OnLostDevice()
        return D3D_OK

    @d3d_method
    def OnResetDevice(self) -> HRESULT:
        """HRESULT OnResetDevice()"""
        return D3D_OK

    def Release(self) -> int:
        """ULONG Release()"""
        if not self._released:
            self._released = True
            for page in self._pages:
                page.texture.Release()
            self._pages = []
            self._glyphs = {}
            if self._sprite is not None:
                self._sprite.Release()
        return 0


def _counted(text: Any, count: int) -> str:
    if not isinstance(text, str):
        raise fail(f"pString must be a string, got {type(text).__name__}")
    return text if count < 0 else text[:count]


def _new_font(pDevice: Any, desc: D3DXFONT_DESC) -> ID3DXFont:
    if pDevice is None:
        raise fail("pDevice is NULL")
    if not isinstance(pDevice, D3DObject) or pDevice.interface_name != "IDirect3DDevice9":
        raise fail(f"pDevice must be an IDirect3DDevice9, got {type(pDevice).__name__}")
    pDevice.check_alive()
    if not isinstance(desc.FaceName, str):
        raise fail(f"FaceName must be a string, got {type(desc.FaceName).__name__}")
    if len(desc.FaceName) >= LF_FACESIZE:
        raise fail(f"FaceName {desc.FaceName!r} is longer than LF_FACESIZE - 1 characters")
    return ID3DXFont(pDevice, desc)


@d3dx_function
def D3DXCreateFont(
    pDevice: Any,
    Height: int,
    Width: int,
    Weight: int,
    MipLevels: int,
    Italic: int,
    CharSet: int,
    OutputPrecision: int,
    Quality: int,
    PitchAndFamily: int,
    pFacename: str,
) -> ID3DXFont:
    """HRESULT D3DXCreateFont(LPDIRECT3DDEVICE9 pDevice, INT Height, UINT Width, UINT Weight, UINT MipLevels,
    BOOL Italic, DWORD CharSet, DWORD OutputPrecision, DWORD Quality, DWORD PitchAndFamily,
    LPCTSTR pFacename, LPD3DXFONT *ppFont)"""
    if pFacename is None:
        raise fail("pFacename is NULL")
    desc = D3DXFONT_DESC(
        Height=int32("Height", Height),
        Width=uint("Width", Width),
        Weight=uint("Weight", Weight),
        MipLevels=uint("MipLevels", MipLevels),
        Italic=int32("Italic", Italic),
        CharSet=dword("CharSet", CharSet),
        OutputPrecision=dword("OutputPrecision", OutputPrecision),
        Quality=dword("Quality", Quality),
        PitchAndFamily=dword("PitchAndFamily", PitchAndFamily),
        FaceName=pFacename,
    )
    return _new_font(pDevice, desc)


D3DXCreateFontA = D3DXCreateFont
D3DXCreateFontW = D3DXCreateFont


@d3dx_function
def D3DXCreateFontIndirect(pDevice: Any, pDesc: D3DXFONT_DESC) -> ID3DXFont:
    """HRESULT D3DXCreateFontIndirect(LPDIRECT3DDEVICE9 pDevice, const D3DXFONT_DESC *pDesc,
    LPD3DXFONT *ppFont)"""
    if pDesc is None:
        raise fail("pDesc is NULL")
    given = of_type("pDesc", pDesc, D3DXFONT_DESC)
    desc = D3DXFONT_DESC(**{name: getattr(given, name) for name in D3DXFONT_DESC.field_names})
    return _new_font(pDevice, desc)
