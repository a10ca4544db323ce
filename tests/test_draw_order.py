"""Draw order and data freshness inside one frame, through the public D3D9 API, on both backends.

Each draw must show the device state and the data it had at its own call, in call order: coplanar
depth ties, blending chains, Lock/Unlock of buffers and textures between draws, *UP data changed after
the call returns, reads, queries, clears and render-target switches in the middle of a frame, and
state changes between draws. A frame is read once, after EndScene (GetRenderTargetData into a
SYSTEMMEM surface), unless the read itself is what a test is about: a read flushes whatever a
deferred draw path holds, so reading early would hide a reordering. The expected pixels are computed
by hand or by the small Python models below; probes sit at least 1.5 pixels from every edge.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Sequence

import numpy as np
import pytest

import d3d9emu as d3d
from d3d9emu.headless import headless_device

BACKENDS = ("gl", "reference")
SIZE = 32
BLACK = 0xFF000000

MakeDevice = Callable[..., d3d.IDirect3DDevice9]
Rect = tuple[int, int, int, int]  # pixels [x0, x1) x [y0, y1)
RGB = tuple[int, int, int]

RHW = np.dtype([("position", "<f4", (4,)), ("diffuse", "<u4")])
RHW_FVF = d3d.D3DFVF_XYZRHW | d3d.D3DFVF_DIFFUSE
RHW_TEX = np.dtype([("position", "<f4", (4,)), ("tex0", "<f4", (2,))])
RHW_TEX_FVF = d3d.D3DFVF_XYZRHW | d3d.D3DFVF_TEX1
XYZ = np.dtype([("position", "<f4", (3,)), ("diffuse", "<u4")])
XYZ_FVF = d3d.D3DFVF_XYZ | d3d.D3DFVF_DIFFUSE
LIT = np.dtype([("position", "<f4", (3,)), ("normal", "<f4", (3,))])
LIT_FVF = d3d.D3DFVF_XYZ | d3d.D3DFVF_NORMAL

# the corners top-left, top-right, bottom-left, bottom-right as two clockwise triangles
CLOCKWISE = (0, 1, 2, 2, 1, 3)
COUNTER_CLOCKWISE = (0, 2, 1, 2, 3, 1)


# --- geometry -----------------------------------------------------------------------------------------------
def screen_corners(rect: Rect) -> list[tuple[float, float]]:
    """The corners of the pixels of ``rect`` in D3D9 screen space, where pixel centres are integers."""
    x0, y0, x1, y1 = rect
    left, top, right, bottom = x0 - 0.5, y0 - 0.5, x1 - 0.5, y1 - 0.5
    return [(left, top), (right, top), (left, bottom), (right, bottom)]


def rhw_quad(rect: Rect, color: int, z: float = 0.5, order: Sequence[int] = CLOCKWISE) -> np.ndarray:
    """A pretransformed triangle-list quad over the pixels of ``rect``."""
    corners = screen_corners(rect)
    quad = np.zeros(len(order), RHW)
    quad["position"] = [(*corners[i], z, 1.0) for i in order]
    quad["diffuse"] = color
    return quad


def rhw_textured_quad(rect: Rect, z: float = 0.5) -> np.ndarray:
    """A pretransformed quad over ``rect`` mapping texture coordinates (0, 0)-(1, 1) onto it."""
    corners = screen_corners(rect)
    uvs = [(0.0, 0.0), (1.0, 0.0), (0.0, 1.0), (1.0, 1.0)]
    quad = np.zeros(6, RHW_TEX)
    quad["position"] = [(*corners[i], z, 1.0) for i in CLOCKWISE]
    quad["tex0"] = [uvs[i] for i in CLOCKWISE]
    return quad


def ndc_corners(rect: Rect, width: int = SIZE, height: int = SIZE) -> list[tuple[float, float]]:
    """The corners of ``rect`` in clip space for identity world, view and projection and a full viewport."""
    return [(2.0 * x / width - 1.0, 1.0 - 2.0 * y / height) for x, y in screen_corners(rect)]


def xyz_quad(rect: Rect, color: int, z: float = 0.5, width: int = SIZE, height: int = SIZE) -> np.ndarray:
    """An untransformed, unlit quad that identity transforms put over ``rect``."""
    corners = ndc_corners(rect, width, height)
    quad = np.zeros(6, XYZ)
    quad["position"] = [(*corners[i], z) for i in CLOCKWISE]
    quad["diffuse"] = color
    return quad


def lit_quad(rect: Rect, z: float = 0.5, width: int = SIZE, height: int = SIZE) -> np.ndarray:
    """An untransformed quad, normals towards the camera (-z), that identity transforms put over ``rect``."""
    corners = ndc_corners(rect, width, height)
    quad = np.zeros(6, LIT)
    quad["position"] = [(*corners[i], z) for i in CLOCKWISE]
    quad["normal"] = (0.0, 0.0, -1.0)
    return quad


def rgb(color: int) -> RGB:
    return (color >> 16) & 0xFF, (color >> 8) & 0xFF, color & 0xFF


def emissive(color: int) -> d3d.D3DMATERIAL9:
    """A material that lights to ``color`` exactly with no lights and no ambient: its emissive colour."""
    material = d3d.D3DMATERIAL9()
    red, green, blue = rgb(color)
    material.Emissive.r, material.Emissive.g, material.Emissive.b = red / 255, green / 255, blue / 255
    material.Diffuse.a = 1.0
    return material


def inside(rect: Rect, x: int, y: int) -> bool:
    return rect[0] <= x < rect[2] and rect[1] <= y < rect[3]


# --- devices and read-back ----------------------------------------------------------------------------------
@pytest.fixture
def devices() -> Iterator[MakeDevice]:
    """Makes devices that are released after the test."""
    made: list[d3d.IDirect3DDevice9] = []

    def make(
        backend: str, width: int = SIZE, height: int = SIZE, clear: int = BLACK, flags: int = 0
    ) -> d3d.IDirect3DDevice9:
        if flags:
            pp = d3d.D3DPRESENT_PARAMETERS(
                Windowed=d3d.TRUE,
                SwapEffect=d3d.D3DSWAPEFFECT_DISCARD,
                BackBufferWidth=width,
                BackBufferHeight=height,
                BackBufferFormat=d3d.D3DFMT_X8R8G8B8,
                EnableAutoDepthStencil=1,
                AutoDepthStencilFormat=d3d.D3DFMT_D24S8,
                Flags=flags,
            )
            device = d3d.Direct3DCreate9(d3d.D3D_SDK_VERSION).CreateDevice(
                d3d.D3DADAPTER_DEFAULT,
                d3d.D3DDEVTYPE_HAL,
                None,
                d3d.D3DCREATE_SOFTWARE_VERTEXPROCESSING,
                pp,
                backend=backend,
            )
        else:
            device = headless_device(width, height, backend)
        made.append(device)
        device.SetRenderState(d3d.D3DRS_LIGHTING, d3d.FALSE)
        device.SetRenderState(d3d.D3DRS_CULLMODE, d3d.D3DCULL_NONE)
        device.Clear(0, None, d3d.D3DCLEAR_TARGET | d3d.D3DCLEAR_ZBUFFER, clear, 1.0, 0)
        device.BeginScene()
        return device

    yield make
    for device in made:
        device.Release()


def read_back(device: d3d.IDirect3DDevice9, target: d3d.IDirect3DSurface9 | None = None) -> np.ndarray:
    """(H, W, 3) int RGB of ``target`` (the render target by default), through GetRenderTargetData."""
    target = device.GetRenderTarget(0) if target is None else target
    desc = target.GetDesc()
    copy = device.CreateOffscreenPlainSurface(desc.Width, desc.Height, desc.Format, d3d.D3DPOOL_SYSTEMMEM)
    assert device.GetRenderTargetData(target, copy) == d3d.D3D_OK
    locked = copy.LockRect(None, d3d.D3DLOCK_READONLY)
    rows = np.asarray(locked.pBits)[:, : 4 * desc.Width].reshape(desc.Height, desc.Width, 4)
    pixels = rows[:, :, [2, 1, 0]].astype(np.int32)
    copy.UnlockRect()
    copy.Release()
    return pixels


def end_frame(device: d3d.IDirect3DDevice9) -> np.ndarray:
    assert device.EndScene() == d3d.D3D_OK
    return read_back(device)


def assert_pixels(image: np.ndarray, expected: dict[tuple[int, int], RGB], tolerance: int = 0) -> None:
    """Every probe (x, y) within ``tolerance`` (of 255) of its expected RGB, all wrong probes reported."""
    wrong = {
        (x, y): (tuple(int(v) for v in image[y, x]), want)
        for (x, y), want in expected.items()
        if np.abs(image[y, x] - np.array(want)).max() > tolerance
    }
    assert wrong == {}, f"(x, y): (got, expected) beyond {tolerance}/255"


def draw_up(device: d3d.IDirect3DDevice9, fvf: int, vertices: np.ndarray) -> None:
    device.SetFVF(fvf)
    assert (
        device.DrawPrimitiveUP(d3d.D3DPT_TRIANGLELIST, len(vertices) // 3, vertices, vertices.dtype.itemsize)
        == d3d.D3D_OK
    )


def select_texture(device: d3d.IDirect3DDevice9) -> None:
    """Stage 0 outputs the texel, point-sampled, no mips."""
    for state, value in (
        (d3d.D3DTSS_COLOROP, d3d.D3DTOP_SELECTARG1),
        (d3d.D3DTSS_COLORARG1, d3d.D3DTA_TEXTURE),
        (d3d.D3DTSS_ALPHAOP, d3d.D3DTOP_SELECTARG1),
        (d3d.D3DTSS_ALPHAARG1, d3d.D3DTA_TEXTURE),
    ):
        device.SetTextureStageState(0, state, value)
    for state, value in (
        (d3d.D3DSAMP_MINFILTER, d3d.D3DTEXF_POINT),
        (d3d.D3DSAMP_MAGFILTER, d3d.D3DTEXF_POINT),
        (d3d.D3DSAMP_MIPFILTER, d3d.D3DTEXF_NONE),
    ):
        device.SetSamplerState(0, state, value)


def texels(locked: d3d.D3DLOCKED_RECT, width: int, height: int) -> np.ndarray:
    """The (height, width, 4) BGRA view of an A8R8G8B8 lock."""
    return np.asarray(locked.pBits)[:height, : 4 * width].reshape(height, width, 4)


def solid_texture(device: d3d.IDirect3DDevice9, color: int, size: int = 4) -> d3d.IDirect3DTexture9:
    texture = device.CreateTexture(size, size, 1, 0, d3d.D3DFMT_A8R8G8B8, d3d.D3DPOOL_MANAGED)
    fill_texture(texture, color, size)
    return texture


def fill_texture(
    texture: d3d.IDirect3DTexture9, color: int, size: int = 4, rect: d3d.RECT | None = None
) -> None:
    locked = texture.LockRect(0, rect, 0)
    width = size if rect is None else rect.right - rect.left
    height = size if rect is None else rect.bottom - rect.top
    texels(locked, width, height)[:] = [color & 0xFF, (color >> 8) & 0xFF, (color >> 16) & 0xFF, color >> 24]
    texture.UnlockRect(0)


# --- 1. coplanar overlapping draws --------------------------------------------------------------------------
COPLANAR: list[tuple[Rect, int]] = [
    ((0, 0, 20, 20), 0xFFFF0000),
    ((12, 0, 32, 20), 0xFF00FF00),
    ((0, 12, 20, 32), 0xFF0000FF),
    ((12, 12, 32, 32), 0xFFFFFF00),
    ((8, 8, 24, 24), 0xFFFF00FF),
    ((16, 4, 28, 28), 0xFF00FFFF),
    ((4, 16, 12, 28), 0xFFFFFFFF),
    ((0, 24, 32, 32), 0xFF808040),
]
# the rectangles' edges are multiples of 4: these probes lie 1.5 or 2.5 pixels from every edge
GRID = [(x, y) for y in range(2, SIZE, 4) for x in range(2, SIZE, 4)]

# World matrices that put a quad built by the matching ``inverse`` on the same plane z = 0.5: they leave z
# untouched (z' = z exactly), so coplanar draws through different transforms tie exactly in depth.
WORLDS: list[tuple[list[float] | np.ndarray, Callable[[np.ndarray], np.ndarray]]] = [
    (d3d.D3DXMatrixIdentity(), lambda p: p),
    (d3d.D3DXMatrixScaling(-1.0, -1.0, 1.0), lambda p: p * np.array([-1.0, -1.0, 1.0], np.float32)),
    (d3d.D3DXMatrixTranslation(0.25, -0.5, 0.0), lambda p: p - np.array([0.25, -0.5, 0.0], np.float32)),
]


def painter(draws: Sequence[tuple[Rect, int]], x: int, y: int, background: int, last_wins: bool) -> RGB:
    """The colour at (x, y) of coplanar draws: the last covering it under LESSEQUAL, the first under LESS."""
    covering = [color for rect, color in draws if inside(rect, x, y)]
    if not covering:
        return rgb(background)
    return rgb(covering[-1] if last_wins else covering[0])


@pytest.mark.parametrize("between", ["nothing", "material", "material_and_world"])
@pytest.mark.parametrize("zfunc", ["LESSEQUAL", "LESS"])
@pytest.mark.parametrize("backend", BACKENDS)
def test_coplanar_draws_tie_by_call_order(
    devices: MakeDevice, backend: str, zfunc: str, between: str
) -> None:
    """Eight overlapping draws of the plane z = 0.5: LESSEQUAL keeps the last drawn, LESS the first.
    "nothing": vertex colours, one FVF, no state change between draws; "material": lit, a SetMaterial
    between draws; "material_and_world": a SetMaterial and a SetTransform(WORLD) of three kinds (identity,
    mirror, translation) between draws. Tolerance: exact (colours are k/255)."""
    device = devices(backend)
    device.SetRenderState(d3d.D3DRS_ZFUNC, getattr(d3d, f"D3DCMP_{zfunc}"))
    if between != "nothing":
        device.SetRenderState(d3d.D3DRS_LIGHTING, d3d.TRUE)
    for index, (rect, color) in enumerate(COPLANAR):
        if between == "nothing":
            draw_up(device, XYZ_FVF, xyz_quad(rect, color))
            continue
        device.SetMaterial(emissive(color))
        quad = lit_quad(rect)
        if between == "material_and_world":
            world, inverse = WORLDS[index % len(WORLDS)]
            device.SetTransform(d3d.D3DTS_WORLD, world)
            quad["position"] = inverse(quad["position"])
        draw_up(device, LIT_FVF, quad)
    image = end_frame(device)
    expected = {(x, y): painter(COPLANAR, x, y, BLACK, zfunc == "LESSEQUAL") for x, y in GRID}
    assert_pixels(image, expected)


@pytest.mark.parametrize("backend", BACKENDS)
def test_fifty_strips_then_coplanar_overlaps(devices: MakeDevice, backend: str) -> None:
    """50 draws of one vertex buffer's quad, each with its own SetMaterial and SetTransform(WORLD) onto its
    own 4-pixel strip of a 200 x 12 target (the issue's workload), then a coplanar LESSEQUAL draw over rows
    4-7 of strips 10-39 (it wins) and a coplanar LESS draw over rows 8-11 of strips 5-44 (it loses).
    Tolerance: exact."""
    width, height, strips = 200, 12, 50
    device = devices(backend, width, height)
    device.SetRenderState(d3d.D3DRS_LIGHTING, d3d.TRUE)
    quad = lit_quad((0, 0, 4, height), width=width, height=height)
    buffer = device.CreateVertexBuffer(quad.nbytes, 0, LIT_FVF, d3d.D3DPOOL_MANAGED)
    buffer.Lock(0, 0, 0)[:] = quad
    buffer.Unlock()
    device.SetFVF(LIT_FVF)
    device.SetStreamSource(0, buffer, 0, LIT.itemsize)

    def strip_color(index: int) -> int:
        return 0xFF000000 | (5 * index) << 16 | (255 - 5 * index) << 8 | (53 * index) % 256

    for index in range(strips):
        device.SetMaterial(emissive(strip_color(index)))
        device.SetTransform(d3d.D3DTS_WORLD, d3d.D3DXMatrixTranslation(index * 8 / width, 0.0, 0.0))
        assert device.DrawPrimitive(d3d.D3DPT_TRIANGLELIST, 0, 2) == d3d.D3D_OK
    device.SetTransform(d3d.D3DTS_WORLD, d3d.D3DXMatrixIdentity())
    device.SetMaterial(emissive(0xFFFFFFFF))
    draw_up(device, LIT_FVF, lit_quad((40, 4, 160, 8), width=width, height=height))
    device.SetRenderState(d3d.D3DRS_ZFUNC, d3d.D3DCMP_LESS)
    device.SetMaterial(emissive(0xFF102030))
    draw_up(device, LIT_FVF, lit_quad((20, 8, 180, 12), width=width, height=height))
    image = end_frame(device)
    expected = {}
    for index in range(strips):
        x = 4 * index + 2
        expected[(x, 2)] = rgb(strip_color(index))
        expected[(x, 6)] = (255, 255, 255) if 10 <= index < 40 else rgb(strip_color(index))
        expected[(x, 10)] = rgb(strip_color(index))
    assert_pixels(image, expected)


# --- 2. blending chains -------------------------------------------------------------------------------------
def blend_factor(blend: int, source: np.ndarray, source_alpha: float, dest: np.ndarray) -> np.ndarray:
    factors = {
        d3d.D3DBLEND_ZERO: np.zeros(3),
        d3d.D3DBLEND_ONE: np.ones(3),
        d3d.D3DBLEND_SRCCOLOR: source,
        d3d.D3DBLEND_SRCALPHA: np.full(3, source_alpha),
        d3d.D3DBLEND_INVSRCALPHA: np.full(3, 1.0 - source_alpha),
        d3d.D3DBLEND_DESTCOLOR: dest,
    }
    return factors[blend]


def blend_8bit(dest: RGB, color: int, source_blend: int, dest_blend: int) -> RGB:
    """D3D9 blending into an 8-bit target: the vertex colour is 8-bit, the sum is clamped to [0, 1] and
    rounded to 8 bits after every draw (the next draw reads the rounded value)."""
    source = np.array(rgb(color)) / 255
    alpha = (color >> 24) / 255
    destination = np.array(dest) / 255
    value = source * blend_factor(source_blend, source, alpha, destination) + destination * blend_factor(
        dest_blend, source, alpha, destination
    )
    red, green, blue = (int(np.floor(v * 255 + 0.5)) for v in np.clip(value, 0.0, 1.0))
    return red, green, blue


ALPHA = (d3d.D3DBLEND_SRCALPHA, d3d.D3DBLEND_INVSRCALPHA)
ADD = (d3d.D3DBLEND_ONE, d3d.D3DBLEND_ONE)
MODULATE = (d3d.D3DBLEND_DESTCOLOR, d3d.D3DBLEND_ZERO)
REPLACE = (d3d.D3DBLEND_ONE, d3d.D3DBLEND_ZERO)
TINT = (d3d.D3DBLEND_ZERO, d3d.D3DBLEND_SRCCOLOR)
BLEND_CHAINS: dict[str, tuple[Rect, list[tuple[int, tuple[int, int]]]]] = {
    "alpha": (
        (0, 0, 16, 16),
        [
            (0x80FF0000, ALPHA),
            (0x4000FF00, ALPHA),
            (0xC00000FF, ALPHA),
            (0x33FFFFFF, ALPHA),
            (0x99FF8000, ALPHA),
            (0x10000000, ALPHA),
            (0xF0204080, ALPHA),
            (0x66C0C0C0, ALPHA),
        ],
    ),
    "additive": (
        (16, 0, 32, 16),
        [
            (0xFF300810, ADD),
            (0xFF402000, ADD),
            (0xFF000105, ADD),
            (0xFF503070, ADD),
            (0xFF20FF01, ADD),
            (0xFF101010, ADD),
        ],
    ),
    "mixed": (
        (0, 16, 16, 32),
        [
            (0xFF4080C0, REPLACE),
            (0x80FF0000, ALPHA),
            (0xFF202020, ADD),
            (0xFFC0FF80, MODULATE),
            (0x4000FFFF, ALPHA),
            (0xFF808080, TINT),
            (0xFF0A1420, ADD),
            (0xB0FFFFFF, ALPHA),
            (0xFFE0E0E0, MODULATE),
            (0x20000000, ALPHA),
        ],
    ),
}
BLEND_BACKGROUND = 0xFF204060


@pytest.mark.parametrize("backend", BACKENDS)
def test_blending_chains_accumulate_in_call_order(devices: MakeDevice, backend: str) -> None:
    """Three chains of 6-10 blended draws over the same pixels, interleaved round-robin in one frame so that
    the blend state changes before every draw: SRCALPHA/INVSRCALPHA, ONE/ONE saturating, and a mix of five
    blend modes. Tolerance: 2/255 against an 8-bit model rounding after each draw (the backends' blending
    rounds on its own; an order error moves a channel by far more)."""
    device = devices(backend, clear=BLEND_BACKGROUND)
    device.SetRenderState(d3d.D3DRS_ALPHABLENDENABLE, d3d.TRUE)
    device.SetRenderState(d3d.D3DRS_ZWRITEENABLE, d3d.FALSE)
    longest = max(len(chain) for _, chain in BLEND_CHAINS.values())
    for step in range(longest):
        for rect, chain in BLEND_CHAINS.values():
            if step < len(chain):
                color, (source_blend, dest_blend) = chain[step]
                device.SetRenderState(d3d.D3DRS_SRCBLEND, source_blend)
                device.SetRenderState(d3d.D3DRS_DESTBLEND, dest_blend)
                draw_up(device, RHW_FVF, rhw_quad(rect, color))
    image = end_frame(device)
    expected = {}
    for rect, chain in BLEND_CHAINS.values():
        value = rgb(BLEND_BACKGROUND)
        for color, (source_blend, dest_blend) in chain:
            value = blend_8bit(value, color, source_blend, dest_blend)
        for x, y in ((rect[0] + 4, rect[1] + 4), (rect[0] + 11, rect[1] + 11)):
            expected[(x, y)] = value
    expected[(24, 24)] = rgb(BLEND_BACKGROUND)
    assert_pixels(image, expected, tolerance=2)


# --- 3. Lock/Unlock and caller memory between draws ---------------------------------------------------------
LEFT, RIGHT = (2, 4, 14, 28), (18, 4, 30, 28)


@pytest.mark.parametrize("backend", BACKENDS)
def test_vertex_buffer_rewritten_between_draws(devices: MakeDevice, backend: str) -> None:
    """A managed vertex buffer drawn, Locked, moved and recoloured, Unlocked and drawn again, then Locked,
    recoloured in place and drawn a third time over the second draw with ONE/ONE: every draw shows the
    vertices of its call. Tolerance: exact."""
    device = devices(backend)
    buffer = device.CreateVertexBuffer(6 * RHW.itemsize, 0, RHW_FVF, d3d.D3DPOOL_MANAGED)
    buffer.Lock(0, 0, 0)[:] = rhw_quad(LEFT, 0xFFFF0000)
    buffer.Unlock()
    device.SetFVF(RHW_FVF)
    device.SetStreamSource(0, buffer, 0, RHW.itemsize)
    device.DrawPrimitive(d3d.D3DPT_TRIANGLELIST, 0, 2)
    buffer.Lock(0, 0, 0)[:] = rhw_quad(RIGHT, 0xFF008000)
    buffer.Unlock()
    device.DrawPrimitive(d3d.D3DPT_TRIANGLELIST, 0, 2)
    locked = buffer.Lock(0, 0, 0)
    locked["diffuse"] = 0xFF0000C0
    buffer.Unlock()
    device.SetRenderState(d3d.D3DRS_ALPHABLENDENABLE, d3d.TRUE)
    device.SetRenderState(d3d.D3DRS_SRCBLEND, d3d.D3DBLEND_ONE)
    device.SetRenderState(d3d.D3DRS_DESTBLEND, d3d.D3DBLEND_ONE)
    device.DrawPrimitive(d3d.D3DPT_TRIANGLELIST, 0, 2)
    image = end_frame(device)
    assert_pixels(image, {(8, 16): (255, 0, 0), (24, 16): (0, 128, 192), (16, 16): (0, 0, 0)})


@pytest.mark.parametrize("backend", BACKENDS)
def test_dynamic_vertex_buffer_discard_and_nooverwrite_between_draws(
    devices: MakeDevice, backend: str
) -> None:
    """The dynamic-buffer idiom: fill with D3DLOCK_DISCARD, draw, append with D3DLOCK_NOOVERWRITE past what
    was drawn, draw from there, then D3DLOCK_DISCARD again and rewrite the start: D3D9 hands out fresh
    memory on DISCARD, so the two earlier draws keep their vertices. Tolerance: exact."""
    device = devices(backend)
    usage = d3d.D3DUSAGE_DYNAMIC | d3d.D3DUSAGE_WRITEONLY
    buffer = device.CreateVertexBuffer(12 * RHW.itemsize, usage, RHW_FVF, d3d.D3DPOOL_DEFAULT)
    buffer.Lock(0, 6 * RHW.itemsize, d3d.D3DLOCK_DISCARD)[:] = rhw_quad((2, 2, 14, 14), 0xFFFF0000)
    buffer.Unlock()
    device.SetFVF(RHW_FVF)
    device.SetStreamSource(0, buffer, 0, RHW.itemsize)
    device.DrawPrimitive(d3d.D3DPT_TRIANGLELIST, 0, 2)
    appended = buffer.Lock(6 * RHW.itemsize, 6 * RHW.itemsize, d3d.D3DLOCK_NOOVERWRITE)
    appended[:] = rhw_quad((18, 2, 30, 14), 0xFF00FF00)
    buffer.Unlock()
    device.DrawPrimitive(d3d.D3DPT_TRIANGLELIST, 6, 2)
    buffer.Lock(0, 6 * RHW.itemsize, d3d.D3DLOCK_DISCARD)[:] = rhw_quad((2, 18, 14, 30), 0xFF0000FF)
    buffer.Unlock()
    device.DrawPrimitive(d3d.D3DPT_TRIANGLELIST, 0, 2)
    image = end_frame(device)
    assert_pixels(
        image, {(8, 8): (255, 0, 0), (24, 8): (0, 255, 0), (8, 24): (0, 0, 255), (24, 24): (0, 0, 0)}
    )


@pytest.mark.parametrize("backend", BACKENDS)
def test_index_buffer_rewritten_between_draws(devices: MakeDevice, backend: str) -> None:
    """Two quads in one vertex buffer; the index buffer names the left one, is drawn, Locked and rewritten to
    name the right one (a Lock of its first 6 bytes, then of the rest), and drawn again. Tolerance: exact."""
    device = devices(backend)
    vertices = np.zeros(8, RHW)
    for offset, (rect, color) in enumerate(((LEFT, 0xFFFF8000), (RIGHT, 0xFF00FFFF))):
        vertices["position"][4 * offset : 4 * offset + 4] = [
            (x, y, 0.5, 1.0) for x, y in screen_corners(rect)
        ]
        vertices["diffuse"][4 * offset : 4 * offset + 4] = color
    buffer = device.CreateVertexBuffer(vertices.nbytes, 0, RHW_FVF, d3d.D3DPOOL_MANAGED)
    buffer.Lock(0, 0, 0)[:] = vertices
    buffer.Unlock()
    indices = device.CreateIndexBuffer(12, 0, d3d.D3DFMT_INDEX16, d3d.D3DPOOL_MANAGED)
    indices.Lock(0, 0, 0)[:] = CLOCKWISE
    indices.Unlock()
    device.SetFVF(RHW_FVF)
    device.SetStreamSource(0, buffer, 0, RHW.itemsize)
    device.SetIndices(indices)
    device.DrawIndexedPrimitive(d3d.D3DPT_TRIANGLELIST, 0, 0, 8, 0, 2)
    indices.Lock(0, 6, 0)[:] = [4, 5, 6]
    indices.Unlock()
    indices.Lock(6, 6, 0)[:] = [6, 5, 7]
    indices.Unlock()
    device.DrawIndexedPrimitive(d3d.D3DPT_TRIANGLELIST, 0, 0, 8, 0, 2)
    image = end_frame(device)
    assert_pixels(
        image,
        {
            (8, 10): (255, 128, 0),
            (8, 22): (255, 128, 0),
            (24, 10): (0, 255, 255),
            (24, 22): (0, 255, 255),
            (16, 16): (0, 0, 0),
        },
    )


@pytest.mark.parametrize("backend", BACKENDS)
def test_texture_locked_between_draws(devices: MakeDevice, backend: str) -> None:
    """A 4x4 texture sampled by a draw, LockRect-ed to green, sampled by a second draw, its left half
    LockRect-ed (a RECT) to blue, sampled by a third: each draw shows the texels of its call (4 pixels per
    texel; probes at texel centres). Tolerance: exact."""
    device = devices(backend)
    select_texture(device)
    texture = solid_texture(device, 0xFFFF0000)
    device.SetTexture(0, texture)
    quads = ((0, 0, 16, 16), (16, 0, 32, 16), (0, 16, 16, 32))
    draw_up(device, RHW_TEX_FVF, rhw_textured_quad(quads[0]))
    fill_texture(texture, 0xFF00FF00)
    draw_up(device, RHW_TEX_FVF, rhw_textured_quad(quads[1]))
    fill_texture(texture, 0xFF0000FF, rect=d3d.RECT(0, 0, 2, 4))
    draw_up(device, RHW_TEX_FVF, rhw_textured_quad(quads[2]))
    image = end_frame(device)
    expected = {}
    for (x0, y0, _, _), (left, right) in zip(
        quads,
        (((255, 0, 0), (255, 0, 0)), ((0, 255, 0), (0, 255, 0)), ((0, 0, 255), (0, 255, 0))),
        strict=True,
    ):
        for ty in range(4):
            for tx in range(4):
                expected[(x0 + 4 * tx + 2, y0 + 4 * ty + 2)] = left if tx < 2 else right
    expected[(24, 24)] = (0, 0, 0)
    assert_pixels(image, expected)


@pytest.mark.parametrize("backend", BACKENDS)
def test_set_texture_between_draws(devices: MakeDevice, backend: str) -> None:
    """Three textures bound in turn (A, B, C, A again) between four draws. Tolerance: exact."""
    device = devices(backend)
    select_texture(device)
    red, green, blue = (solid_texture(device, c) for c in (0xFFFF0000, 0xFF00FF00, 0xFF0000FF))
    quads = ((0, 0, 16, 16), (16, 0, 32, 16), (0, 16, 16, 32), (16, 16, 32, 32))
    for texture, rect in zip((red, green, blue, red), quads, strict=True):
        device.SetTexture(0, texture)
        draw_up(device, RHW_TEX_FVF, rhw_textured_quad(rect))
    image = end_frame(device)
    assert_pixels(
        image, {(8, 8): (255, 0, 0), (24, 8): (0, 255, 0), (8, 24): (0, 0, 255), (24, 24): (255, 0, 0)}
    )


@pytest.mark.parametrize("backend", BACKENDS)
def test_up_data_changed_after_the_call(devices: MakeDevice, backend: str) -> None:
    """D3D9 is done with DrawPrimitiveUP's and DrawIndexedPrimitiveUP's vertices and indices when the call
    returns (their reference pages: the data need not persist after the call): the caller's numpy arrays
    rewritten after each call (moved, recoloured, other indices) do not change what the earlier call drew.
    Tolerance: exact."""
    device = devices(backend)
    vertices = rhw_quad((2, 2, 14, 14), 0xFFFF0000)
    draw_up(device, RHW_FVF, vertices)
    vertices["position"][:, 0] += 16
    vertices["diffuse"] = 0xFF00FF00
    draw_up(device, RHW_FVF, vertices)
    vertices["diffuse"] = 0xFFFFFFFF  # changed after the last call: drawn by nobody
    four = np.zeros(8, RHW)
    four["position"][:4] = [(x, y, 0.5, 1.0) for x, y in screen_corners((2, 18, 14, 30))]
    four["position"][4:] = [(x, y, 0.5, 1.0) for x, y in screen_corners((18, 18, 30, 30))]
    four["diffuse"] = 0xFF0000FF
    index = np.array(CLOCKWISE, np.uint16)
    device.DrawIndexedPrimitiveUP(
        d3d.D3DPT_TRIANGLELIST, 0, 8, 2, index, d3d.D3DFMT_INDEX16, four, RHW.itemsize
    )
    index += 4
    four["diffuse"] = 0xFFFFFF00
    device.DrawIndexedPrimitiveUP(
        d3d.D3DPT_TRIANGLELIST, 0, 8, 2, index, d3d.D3DFMT_INDEX16, four, RHW.itemsize
    )
    index[:] = 0
    four["diffuse"] = 0xFFFFFFFF
    image = end_frame(device)
    assert_pixels(
        image,
        {
            (8, 8): (255, 0, 0),
            (24, 8): (0, 255, 0),
            (8, 24): (0, 0, 255),
            (24, 24): (255, 255, 0),
            (16, 16): (0, 0, 0),
        },
    )


# --- 4. reads, queries, clears and render targets in the middle of a frame ----------------------------------
@pytest.mark.parametrize("backend", BACKENDS)
def test_get_render_target_data_in_the_middle_of_a_frame(devices: MakeDevice, backend: str) -> None:
    """Two draws, GetRenderTargetData (shows them, not what follows), then an additive draw over the first
    and a new one: the end of the frame shows all four. Tolerance: exact."""
    device = devices(backend)
    draw_up(device, RHW_FVF, rhw_quad((2, 2, 14, 14), 0xFF800000))
    draw_up(device, RHW_FVF, rhw_quad((18, 2, 30, 14), 0xFF00FF00))
    middle = read_back(device)
    device.SetRenderState(d3d.D3DRS_ALPHABLENDENABLE, d3d.TRUE)
    device.SetRenderState(d3d.D3DRS_SRCBLEND, d3d.D3DBLEND_ONE)
    device.SetRenderState(d3d.D3DRS_DESTBLEND, d3d.D3DBLEND_ONE)
    draw_up(device, RHW_FVF, rhw_quad((2, 2, 14, 14), 0xFF000080))
    draw_up(device, RHW_FVF, rhw_quad((2, 18, 14, 30), 0xFF0000FF))
    image = end_frame(device)
    assert_pixels(middle, {(8, 8): (128, 0, 0), (24, 8): (0, 255, 0), (8, 24): (0, 0, 0)})
    assert_pixels(image, {(8, 8): (128, 0, 128), (24, 8): (0, 255, 0), (8, 24): (0, 0, 255)})


@pytest.mark.parametrize("backend", BACKENDS)
def test_lockable_back_buffer_locked_between_draws(devices: MakeDevice, backend: str) -> None:
    """A back buffer made with D3DPRESENTFLAG_LOCKABLE_BACKBUFFER: LockRect after a draw reads it, writes blue
    into a rectangle, UnlockRect; an additive draw over part of that rectangle adds to the written pixels.
    Tolerance: exact."""
    device = devices(backend, flags=d3d.D3DPRESENTFLAG_LOCKABLE_BACKBUFFER)
    draw_up(device, RHW_FVF, rhw_quad((2, 2, 14, 14), 0xFFFF0000))
    back_buffer = device.GetBackBuffer(0, 0, d3d.D3DBACKBUFFER_TYPE_MONO)
    locked = back_buffer.LockRect(None, 0)
    pixels = texels(locked, SIZE, SIZE)
    assert tuple(int(v) for v in pixels[8, 8, :3]) == (0, 0, 255)  # BGR of red
    assert tuple(int(v) for v in pixels[24, 24, :3]) == (0, 0, 0)
    pixels[16:32, 16:32] = (255, 0, 0, 255)
    back_buffer.UnlockRect()
    device.SetRenderState(d3d.D3DRS_ALPHABLENDENABLE, d3d.TRUE)
    device.SetRenderState(d3d.D3DRS_SRCBLEND, d3d.D3DBLEND_ONE)
    device.SetRenderState(d3d.D3DRS_DESTBLEND, d3d.D3DBLEND_ONE)
    draw_up(device, RHW_FVF, rhw_quad((20, 20, 32, 32), 0xFF00FF00))
    image = end_frame(device)
    assert_pixels(
        image, {(8, 8): (255, 0, 0), (18, 18): (0, 0, 255), (26, 26): (0, 255, 255), (8, 26): (0, 0, 0)}
    )


@pytest.mark.parametrize("backend", BACKENDS)
def test_occlusion_query_counts_only_the_draws_inside_it(devices: MakeDevice, backend: str) -> None:
    """An occluder (z 0.2) before the query, one 16 x 12 draw (z 0.5) inside it, partly behind the occluder,
    a large draw after it; a second query around that large draw. The first count is read in the middle
    of the frame (GetData with D3DGETDATA_FLUSH before the next draw) and again after EndScene, the second
    after EndScene. Tolerance: exact (pixel counts)."""
    device = devices(backend)
    draw_up(device, RHW_FVF, rhw_quad((0, 0, 8, 32), 0xFF808080, z=0.2))  # occludes columns 0-7
    query = device.CreateQuery(d3d.D3DQUERYTYPE_OCCLUSION)
    query.Issue(d3d.D3DISSUE_BEGIN)
    draw_up(device, RHW_FVF, rhw_quad((4, 4, 20, 16), 0xFFFF0000))  # 16 x 12, 4 x 12 hidden
    query.Issue(d3d.D3DISSUE_END)
    assert query.GetData(None, 4, d3d.D3DGETDATA_FLUSH) == 16 * 12 - 4 * 12
    after = device.CreateQuery(d3d.D3DQUERYTYPE_OCCLUSION)
    after.Issue(d3d.D3DISSUE_BEGIN)
    draw_up(device, RHW_FVF, rhw_quad((0, 0, 32, 32), 0xFF00FF00, z=0.4))  # hidden by the occluder only
    after.Issue(d3d.D3DISSUE_END)
    draw_up(device, RHW_FVF, rhw_quad((24, 24, 32, 32), 0xFF0000FF, z=0.1))  # after both queries
    image = end_frame(device)
    assert query.GetData(None, 4, d3d.D3DGETDATA_FLUSH) == 16 * 12 - 4 * 12
    assert after.GetData(None, 4, d3d.D3DGETDATA_FLUSH) == 32 * 32 - 8 * 32
    assert_pixels(image, {(2, 8): (128, 128, 128), (12, 8): (0, 255, 0), (28, 28): (0, 0, 255)})


@pytest.mark.parametrize("backend", BACKENDS)
def test_clears_between_draws(devices: MakeDevice, backend: str) -> None:
    """A draw, a Clear of a rectangle of the target, a draw over half of the cleared rectangle; then a near
    draw (z 0.2), a Clear of the depth buffer only, and a far draw (z 0.8) over it that passes LESS because
    of that clear; then an additive draw over part of a cleared rectangle. Tolerance: exact."""
    device = devices(backend)
    device.SetRenderState(d3d.D3DRS_ZFUNC, d3d.D3DCMP_LESS)
    draw_up(device, RHW_FVF, rhw_quad((0, 0, 32, 16), 0xFFFF0000))
    device.Clear(1, [d3d.D3DRECT(4, 4, 28, 12)], d3d.D3DCLEAR_TARGET, 0xFF0000FF, 1.0, 0)
    draw_up(device, RHW_FVF, rhw_quad((16, 0, 32, 16), 0xFF00FF00, z=0.4))
    draw_up(device, RHW_FVF, rhw_quad((0, 16, 16, 32), 0xFFFFFFFF, z=0.2))
    device.Clear(0, None, d3d.D3DCLEAR_ZBUFFER, 0, 1.0, 0)
    draw_up(device, RHW_FVF, rhw_quad((0, 16, 8, 32), 0xFFFF00FF, z=0.8))
    device.Clear(1, [d3d.D3DRECT(16, 16, 32, 32)], d3d.D3DCLEAR_TARGET, 0xFF404040, 1.0, 0)
    device.SetRenderState(d3d.D3DRS_ALPHABLENDENABLE, d3d.TRUE)
    device.SetRenderState(d3d.D3DRS_SRCBLEND, d3d.D3DBLEND_ONE)
    device.SetRenderState(d3d.D3DRS_DESTBLEND, d3d.D3DBLEND_ONE)
    draw_up(device, RHW_FVF, rhw_quad((24, 16, 32, 32), 0xFF004000, z=0.1))
    image = end_frame(device)
    assert_pixels(
        image,
        {
            (2, 2): (255, 0, 0),
            (8, 8): (0, 0, 255),
            (20, 8): (0, 255, 0),
            (20, 14): (0, 255, 0),
            (4, 24): (255, 0, 255),
            (12, 24): (255, 255, 255),
            (20, 24): (64, 64, 64),
            (28, 24): (64, 128, 64),
        },
    )


@pytest.mark.parametrize("backend", BACKENDS)
def test_render_to_texture_and_sample_it_in_one_frame(devices: MakeDevice, backend: str) -> None:
    """In one frame: a draw into the back buffer; SetRenderTarget to a 16x16 render-target texture, a clear to
    blue and a green draw over its left half; back to the back buffer, a draw sampling the texture; the
    texture rendered into again (yellow over its top half) and sampled by a second draw. The first sampling
    draw shows the first contents, the second the second. Tolerance: exact (point sampling at texel
    centres)."""
    device = devices(backend)
    device.SetRenderState(d3d.D3DRS_ZENABLE, d3d.D3DZB_FALSE)
    select_texture(device)
    texture = device.CreateTexture(
        16, 16, 1, d3d.D3DUSAGE_RENDERTARGET, d3d.D3DFMT_A8R8G8B8, d3d.D3DPOOL_DEFAULT
    )
    level = texture.GetSurfaceLevel(0)
    back_buffer = device.GetBackBuffer(0, 0, d3d.D3DBACKBUFFER_TYPE_MONO)
    draw_up(device, RHW_FVF, rhw_quad((0, 0, 16, 16), 0xFFFF0000))
    device.SetRenderTarget(0, level)
    device.Clear(0, None, d3d.D3DCLEAR_TARGET, 0xFF0000FF, 1.0, 0)
    draw_up(device, RHW_FVF, rhw_quad((0, 0, 8, 16), 0xFF00FF00))
    device.SetRenderTarget(0, back_buffer)
    device.SetTexture(0, texture)
    draw_up(device, RHW_TEX_FVF, rhw_textured_quad((16, 0, 32, 16)))
    device.SetTexture(0, None)
    device.SetRenderTarget(0, level)
    draw_up(device, RHW_FVF, rhw_quad((0, 0, 16, 8), 0xFFFFFF00))
    device.SetRenderTarget(0, back_buffer)
    device.SetTexture(0, texture)
    draw_up(device, RHW_TEX_FVF, rhw_textured_quad((0, 16, 16, 32)))
    image = end_frame(device)
    green, blue, yellow = (0, 255, 0), (0, 0, 255), (255, 255, 0)
    assert_pixels(
        image,
        {
            (8, 8): (255, 0, 0),
            (20, 4): green,
            (20, 12): green,
            (28, 4): blue,
            (28, 12): blue,  # the first contents
            (4, 20): yellow,
            (12, 20): yellow,
            (4, 28): green,
            (12, 28): blue,  # the second
            (24, 24): (0, 0, 0),
        },
    )
    assert_pixels(read_back(device, level), {(4, 4): yellow, (12, 4): yellow, (4, 12): green, (12, 12): blue})


# --- 5. state changes between draws -------------------------------------------------------------------------
CELLS = [(x, y, x + 16, y + 16) for y in (0, 16) for x in (0, 16, 32)]  # a 48 x 32 target in 16 x 16 cells


def centre(rect: Rect) -> tuple[int, int]:
    return (rect[0] + rect[2]) // 2, (rect[1] + rect[3]) // 2


@pytest.mark.parametrize("backend", BACKENDS)
def test_cull_mode_between_draws(devices: MakeDevice, backend: str) -> None:
    """Six draws, each with its own D3DRS_CULLMODE and winding: CCW culls counter-clockwise triangles, CW
    clockwise ones, NONE neither. Tolerance: exact."""
    device = devices(backend, 48, 32)
    cases = [
        (d3d.D3DCULL_CCW, CLOCKWISE, True),
        (d3d.D3DCULL_CW, CLOCKWISE, False),
        (d3d.D3DCULL_NONE, COUNTER_CLOCKWISE, True),
        (d3d.D3DCULL_CCW, COUNTER_CLOCKWISE, False),
        (d3d.D3DCULL_CW, COUNTER_CLOCKWISE, True),
        (d3d.D3DCULL_NONE, CLOCKWISE, True),
    ]
    for rect, (cull, order, _) in zip(CELLS, cases, strict=True):
        device.SetRenderState(d3d.D3DRS_CULLMODE, cull)
        draw_up(device, RHW_FVF, rhw_quad(rect, 0xFFFFFFFF, order=order))
    image = end_frame(device)
    expected = {
        centre(rect): (255, 255, 255) if visible else (0, 0, 0)
        for rect, (_, _, visible) in zip(CELLS, cases, strict=True)
    }
    assert_pixels(image, expected)


@pytest.mark.parametrize("backend", BACKENDS)
def test_depth_states_between_draws(devices: MakeDevice, backend: str) -> None:
    """A background at z 0.5 over six cells, then in each cell a draw with its own ZFUNC and z; in the last
    cell ZWRITEENABLE FALSE for a near draw lets a farther LESS draw through, then TRUE again. Tolerance:
    exact."""
    device = devices(backend, 48, 32)
    draw_up(device, RHW_FVF, rhw_quad((0, 0, 48, 32), 0xFF404040))
    cases = [
        ("GREATER", 0.25, False),
        ("GREATER", 0.75, True),
        ("LESS", 0.25, True),
        ("NEVER", 0.25, False),
        ("EQUAL", 0.5, True),
    ]
    for rect, (zfunc, z, _) in zip(CELLS, cases, strict=False):
        device.SetRenderState(d3d.D3DRS_ZFUNC, getattr(d3d, f"D3DCMP_{zfunc}"))
        draw_up(device, RHW_FVF, rhw_quad(rect, 0xFF00FF00, z=z))
    last = CELLS[5]
    device.SetRenderState(d3d.D3DRS_ZFUNC, d3d.D3DCMP_LESS)
    device.SetRenderState(d3d.D3DRS_ZWRITEENABLE, d3d.FALSE)
    draw_up(device, RHW_FVF, rhw_quad((last[0], last[1], last[0] + 8, last[3]), 0xFFFF0000, z=0.2))
    device.SetRenderState(d3d.D3DRS_ZWRITEENABLE, d3d.TRUE)
    draw_up(device, RHW_FVF, rhw_quad((last[0] + 8, last[1], last[2], last[3]), 0xFFFF0000, z=0.2))
    draw_up(device, RHW_FVF, rhw_quad(last, 0xFF0000FF, z=0.3))  # passes where z 0.2 was not written
    image = end_frame(device)
    expected = {
        centre(rect): (0, 255, 0) if passes else (64, 64, 64)
        for rect, (_, _, passes) in zip(CELLS, cases, strict=False)
    }
    expected[(last[0] + 4, last[1] + 8)] = (0, 0, 255)
    expected[(last[0] + 12, last[1] + 8)] = (255, 0, 0)
    assert_pixels(image, expected)


@pytest.mark.parametrize("backend", BACKENDS)
def test_alpha_blend_enable_between_draws(devices: MakeDevice, backend: str) -> None:
    """A half-transparent red (alpha 0x80) over a grey clear, blending on, off, on again with other factors,
    off, between draws. Tolerance: 1/255 (0x80 / 255 of a 0x80 background rounds either way)."""
    device = devices(backend, 48, 32, clear=0xFF808080)
    cases = [ALPHA, None, ADD, None, ALPHA, TINT]
    for rect, factors in zip(CELLS, cases, strict=True):
        device.SetRenderState(d3d.D3DRS_ALPHABLENDENABLE, d3d.FALSE if factors is None else d3d.TRUE)
        if factors is not None:
            device.SetRenderState(d3d.D3DRS_SRCBLEND, factors[0])
            device.SetRenderState(d3d.D3DRS_DESTBLEND, factors[1])
        draw_up(device, RHW_FVF, rhw_quad(rect, 0x80FF0000))
    image = end_frame(device)
    expected = {}
    for rect, factors in zip(CELLS, cases, strict=True):
        blend = REPLACE if factors is None else factors
        expected[centre(rect)] = blend_8bit((128, 128, 128), 0x80FF0000, *blend)
    assert_pixels(image, expected, tolerance=1)


@pytest.mark.parametrize("backend", BACKENDS)
def test_fog_colour_and_enable_between_draws(devices: MakeDevice, backend: str) -> None:
    """Linear vertex fog from 0 to 1 on quads at view-space z 0.5 (fog factor 0.5): white quads take half of
    each draw's D3DRS_FOGCOLOR, and a draw with fog off none. Tolerance: 1/255 (half of 255 rounds either
    way)."""
    device = devices(backend, 48, 32)
    device.SetRenderState(d3d.D3DRS_FOGVERTEXMODE, d3d.D3DFOG_LINEAR)
    device.SetRenderState(d3d.D3DRS_FOGSTART, d3d.F2DW(0.0))
    device.SetRenderState(d3d.D3DRS_FOGEND, d3d.F2DW(1.0))
    cases = [0xFFFF0000, 0xFF00FF00, None, 0xFF0000FF, 0xFF000000, 0xFFFFFFFF]
    for rect, fog in zip(CELLS, cases, strict=True):
        device.SetRenderState(d3d.D3DRS_FOGENABLE, d3d.FALSE if fog is None else d3d.TRUE)
        if fog is not None:
            device.SetRenderState(d3d.D3DRS_FOGCOLOR, fog)
        draw_up(device, XYZ_FVF, xyz_quad(rect, 0xFFFFFFFF, width=48, height=32))
    image = end_frame(device)
    expected = {
        centre(rect): (255, 255, 255) if fog is None else tuple((255 + c) / 2 for c in rgb(fog))
        for rect, fog in zip(CELLS, cases, strict=True)
    }
    assert_pixels(image, expected, tolerance=1)


@pytest.mark.parametrize("backend", BACKENDS)
def test_viewport_between_draws(devices: MakeDevice, backend: str) -> None:
    """One full-viewport quad (clip space -1..1, z 0.5) drawn under four viewports: the top-left and
    bottom-right quarters, then the top-right quarter twice, the second time with MaxZ 0.25, so that its
    depth 0.125 passes LESS over the first's 0.5. Tolerance: exact."""
    device = devices(backend)
    device.SetRenderState(d3d.D3DRS_ZFUNC, d3d.D3DCMP_LESS)
    cases = [
        (d3d.D3DVIEWPORT9(0, 0, 16, 16, 0.0, 1.0), 0xFFFF0000),
        (d3d.D3DVIEWPORT9(16, 16, 16, 16, 0.0, 1.0), 0xFF00FF00),
        (d3d.D3DVIEWPORT9(16, 0, 16, 16, 0.0, 1.0), 0xFF0000FF),
        (d3d.D3DVIEWPORT9(16, 0, 16, 16, 0.0, 0.25), 0xFFFFFF00),
    ]
    for viewport, color in cases:
        device.SetViewport(viewport)
        quad = xyz_quad((0, 0, 16, 16), color, width=16, height=16)
        draw_up(device, XYZ_FVF, quad)
    image = end_frame(device)
    assert_pixels(
        image, {(8, 8): (255, 0, 0), (24, 24): (0, 255, 0), (24, 8): (255, 255, 0), (8, 24): (0, 0, 0)}
    )


@pytest.mark.parametrize("backend", BACKENDS)
def test_lights_between_draws(devices: MakeDevice, backend: str) -> None:
    """A white-diffuse material lit by directional lights shining straight at the quads (N.L = 1): SetLight
    changes light 0's colour between draws, LightEnable swaps lights 0 and 1 and then enables both.
    Tolerance: exact (colour sums of 0 and 1)."""
    device = devices(backend, 48, 32)
    device.SetRenderState(d3d.D3DRS_LIGHTING, d3d.TRUE)
    material = d3d.D3DMATERIAL9()
    material.Diffuse = d3d.D3DCOLORVALUE(1.0, 1.0, 1.0, 1.0)
    device.SetMaterial(material)

    def light(red: float, green: float, blue: float) -> d3d.D3DLIGHT9:
        value = d3d.D3DLIGHT9()
        value.Type = d3d.D3DLIGHT_DIRECTIONAL
        value.Diffuse = d3d.D3DCOLORVALUE(red, green, blue, 1.0)
        value.Direction = d3d.D3DVECTOR(0.0, 0.0, 1.0)
        return value

    steps: list[Callable[[], object]] = [
        lambda: (device.SetLight(0, light(1, 0, 0)), device.LightEnable(0, d3d.TRUE)),
        lambda: device.SetLight(0, light(0, 1, 0)),
        lambda: (
            device.SetLight(1, light(0, 0, 1)),
            device.LightEnable(1, d3d.TRUE),
            device.LightEnable(0, d3d.FALSE),
        ),
        lambda: device.LightEnable(0, d3d.TRUE),
        lambda: (device.LightEnable(0, d3d.FALSE), device.LightEnable(1, d3d.FALSE)),
        lambda: (device.SetLight(1, light(1, 1, 0)), device.LightEnable(1, d3d.TRUE)),
    ]
    for rect, step in zip(CELLS, steps, strict=True):
        step()
        draw_up(device, LIT_FVF, lit_quad(rect, width=48, height=32))
    image = end_frame(device)
    colors = [(255, 0, 0), (0, 255, 0), (0, 0, 255), (0, 255, 255), (0, 0, 0), (255, 255, 0)]
    assert_pixels(image, {centre(rect): color for rect, color in zip(CELLS, colors, strict=True)})


@pytest.mark.parametrize("backend", BACKENDS)
def test_view_and_projection_between_draws(devices: MakeDevice, backend: str) -> None:
    """One quad of vertex data (the top-left cell) drawn six times, a SetTransform(VIEW) translating it to
    another cell before each of the first five draws, the sixth also with a SetTransform(PROJECTION) that
    mirrors x. Tolerance: exact."""
    width, height = 48, 32
    device = devices(backend, width, height)
    quad = xyz_quad(CELLS[0], 0xFFFFFFFF, width=width, height=height)
    colors = [0xFFFF0000, 0xFF00FF00, 0xFF0000FF, 0xFFFFFF00, 0xFFFF00FF, 0xFF00FFFF]
    for rect, color in zip(CELLS[:5], colors, strict=False):
        dx, dy = 2.0 * rect[0] / width, -2.0 * rect[1] / height
        device.SetTransform(d3d.D3DTS_VIEW, d3d.D3DXMatrixTranslation(dx, dy, 0.0))
        quad["diffuse"] = color
        draw_up(device, XYZ_FVF, quad)
    # the top-left cell's quad spans x -1..-1/3: the projection's x scale -1 mirrors it onto the last
    # column, and the view's y shift of -1 moves it down a row, onto the bottom-right cell
    device.SetTransform(d3d.D3DTS_VIEW, d3d.D3DXMatrixTranslation(0.0, -1.0, 0.0))
    device.SetTransform(d3d.D3DTS_PROJECTION, d3d.D3DXMatrixScaling(-1.0, 1.0, 1.0))
    quad["diffuse"] = colors[5]
    draw_up(device, XYZ_FVF, quad)
    image = end_frame(device)
    expected = {centre(rect): rgb(color) for rect, color in zip(CELLS, colors, strict=True)}
    assert_pixels(image, expected)


@pytest.mark.parametrize("backend", BACKENDS)
def test_two_scenes_in_one_frame(devices: MakeDevice, backend: str) -> None:
    """Draws in a scene, EndScene, a second BeginScene whose additive draws add to the first scene's pixels,
    one region cleared between the scenes. Tolerance: exact."""
    device = devices(backend)
    draw_up(device, RHW_FVF, rhw_quad((0, 0, 32, 16), 0xFF400000))
    assert device.EndScene() == d3d.D3D_OK
    device.Clear(1, [d3d.D3DRECT(16, 0, 32, 16)], d3d.D3DCLEAR_TARGET, 0xFF000040, 1.0, 0)
    assert device.BeginScene() == d3d.D3D_OK
    device.SetRenderState(d3d.D3DRS_ALPHABLENDENABLE, d3d.TRUE)
    device.SetRenderState(d3d.D3DRS_SRCBLEND, d3d.D3DBLEND_ONE)
    device.SetRenderState(d3d.D3DRS_DESTBLEND, d3d.D3DBLEND_ONE)
    draw_up(device, RHW_FVF, rhw_quad((0, 0, 32, 32), 0xFF004000))
    image = end_frame(device)
    assert_pixels(image, {(8, 8): (64, 64, 0), (24, 8): (0, 64, 64), (16, 24): (0, 64, 0)})


@pytest.mark.parametrize("backend", BACKENDS)
def test_texture_factor_and_state_blocks_between_draws(devices: MakeDevice, backend: str) -> None:
    """Stage 0 selects D3DRS_TEXTUREFACTOR; it changes between draws by SetRenderState and by applying
    recorded state blocks (one of which also switches the stage to the vertex colour). Tolerance: exact."""
    device = devices(backend, 48, 32)
    device.SetTextureStageState(0, d3d.D3DTSS_COLOROP, d3d.D3DTOP_SELECTARG1)
    device.SetTextureStageState(0, d3d.D3DTSS_COLORARG1, d3d.D3DTA_TFACTOR)
    device.BeginStateBlock()
    device.SetRenderState(d3d.D3DRS_TEXTUREFACTOR, 0xFF00FF00)
    green = device.EndStateBlock()
    device.BeginStateBlock()
    device.SetRenderState(d3d.D3DRS_TEXTUREFACTOR, 0xFF0000FF)
    device.SetTextureStageState(0, d3d.D3DTSS_COLORARG1, d3d.D3DTA_DIFFUSE)
    diffuse = device.EndStateBlock()
    steps: list[Callable[[], object]] = [
        lambda: device.SetRenderState(d3d.D3DRS_TEXTUREFACTOR, 0xFFFF0000),
        green.Apply,
        lambda: device.SetRenderState(d3d.D3DRS_TEXTUREFACTOR, 0xFFFFFF00),
        diffuse.Apply,
        lambda: device.SetTextureStageState(0, d3d.D3DTSS_COLORARG1, d3d.D3DTA_TFACTOR),  # blue, from diffuse
        green.Apply,
    ]
    for rect, step in zip(CELLS, steps, strict=True):
        step()
        draw_up(device, RHW_FVF, rhw_quad(rect, 0xFF808080))
    image = end_frame(device)
    colors = [(255, 0, 0), (0, 255, 0), (255, 255, 0), (128, 128, 128), (0, 0, 255), (0, 255, 0)]
    assert_pixels(image, {centre(rect): color for rect, color in zip(CELLS, colors, strict=True)})


@pytest.mark.parametrize("backend", BACKENDS)
def test_stream_sources_between_draws(devices: MakeDevice, backend: str) -> None:
    """Two vertex buffers bound in turn by SetStreamSource, the second also at an offset of one quad, and a
    DrawPrimitive's StartVertex: each draw reads the buffer and range bound at its call. Tolerance:
    exact."""
    device = devices(backend, 48, 32)
    first = device.CreateVertexBuffer(12 * RHW.itemsize, 0, RHW_FVF, d3d.D3DPOOL_MANAGED)
    first.Lock(0, 0, 0)[:] = np.concatenate([rhw_quad(CELLS[0], 0xFFFF0000), rhw_quad(CELLS[1], 0xFF00FF00)])
    first.Unlock()
    second = device.CreateVertexBuffer(12 * RHW.itemsize, 0, RHW_FVF, d3d.D3DPOOL_MANAGED)
    second.Lock(0, 0, 0)[:] = np.concatenate([rhw_quad(CELLS[2], 0xFF0000FF), rhw_quad(CELLS[3], 0xFFFFFF00)])
    second.Unlock()
    device.SetFVF(RHW_FVF)
    for buffer, offset, start in (
        (first, 0, 0),
        (second, 0, 0),
        (first, 0, 6),
        (second, 6 * RHW.itemsize, 0),
    ):
        device.SetStreamSource(0, buffer, offset, RHW.itemsize)
        device.DrawPrimitive(d3d.D3DPT_TRIANGLELIST, start, 2)
    image = end_frame(device)
    colors = [(255, 0, 0), (0, 255, 0), (0, 0, 255), (255, 255, 0), (0, 0, 0), (0, 0, 0)]
    assert_pixels(image, {centre(rect): color for rect, color in zip(CELLS, colors, strict=True)})


@pytest.mark.parametrize("backend", BACKENDS)
def test_colour_write_and_alpha_test_between_draws(devices: MakeDevice, backend: str) -> None:
    """White draws over a grey clear, each under its own pixel state: colour write masks of red only, of
    green and blue, of nothing; an alpha test (GREATER 0x80) that a 0x40 alpha fails and a 0xC0 alpha
    passes, then the test off again. Tolerance: exact."""
    device = devices(backend, 48, 32, clear=0xFF404040)
    masks = (
        d3d.D3DCOLORWRITEENABLE_RED,
        d3d.D3DCOLORWRITEENABLE_GREEN | d3d.D3DCOLORWRITEENABLE_BLUE,
        0,
    )
    for rect, mask in zip(CELLS[:3], masks, strict=True):
        device.SetRenderState(d3d.D3DRS_COLORWRITEENABLE, mask)
        draw_up(device, RHW_FVF, rhw_quad(rect, 0xFFFFFFFF))
    device.SetRenderState(d3d.D3DRS_COLORWRITEENABLE, 0xF)
    device.SetRenderState(d3d.D3DRS_ALPHATESTENABLE, d3d.TRUE)
    device.SetRenderState(d3d.D3DRS_ALPHAFUNC, d3d.D3DCMP_GREATER)
    device.SetRenderState(d3d.D3DRS_ALPHAREF, 0x80)
    draw_up(device, RHW_FVF, rhw_quad(CELLS[3], 0x40FFFFFF))
    draw_up(device, RHW_FVF, rhw_quad(CELLS[4], 0xC0FFFFFF))
    device.SetRenderState(d3d.D3DRS_ALPHATESTENABLE, d3d.FALSE)
    draw_up(device, RHW_FVF, rhw_quad(CELLS[5], 0x40FF00FF))
    image = end_frame(device)
    colors = [(255, 64, 64), (64, 255, 255), (64, 64, 64), (64, 64, 64), (255, 255, 255), (255, 0, 255)]
    assert_pixels(image, {centre(rect): color for rect, color in zip(CELLS, colors, strict=True)})
