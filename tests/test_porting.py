"""docs/porting.md: each C++ -> Python line of the porting guide, run. Written as a port is written:
``from d3d9emu import *``."""
# ruff: noqa: F405

from __future__ import annotations

import copy
import ctypes
import importlib.util
import re
from pathlib import Path
from types import ModuleType

import numpy as np
import pytest
from PIL import Image

import d3d9emu
import d3d9emu.d3dutil as d3d
from d3d9emu import *  # noqa: F403
from d3d9emu import win32
from d3d9emu.fvf import decode_fvf
from d3d9emu.lab.goldens import image_difference
from d3d9emu.vertex_memory import VertexArray

ROOT = Path(__file__).resolve().parent.parent
GUIDE = ROOT / "docs" / "porting.md"
GOLDEN = ROOT / "tests" / "golden" / "images"
BACKENDS = ["gl", "reference"]

# SDK Tutorial 2 "Vertices": a pretransformed, coloured triangle on a 300x300 back buffer.
CUSTOMVERTEX = np.dtype([("x", "<f4"), ("y", "<f4"), ("z", "<f4"), ("rhw", "<f4"), ("color", "<u4")])
D3DFVF_CUSTOMVERTEX = D3DFVF_XYZRHW | D3DFVF_DIFFUSE
g_Vertices = np.array(
    [(150.0, 50.0, 0.5, 1.0, 0xFFFF0000), (250.0, 250.0, 0.5, 1.0, 0xFF00FF00),
     (50.0, 250.0, 0.5, 1.0, 0xFF00FFFF)],
    dtype=CUSTOMVERTEX,
)


def load_sample(name: str) -> ModuleType:
    spec = importlib.util.spec_from_file_location(f"porting_{name}", ROOT / "samples" / f"{name}.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def device_of(width: int, height: int, backend: str | None = None, errors: str = "raise") -> IDirect3DDevice9:
    d3dpp = D3DPRESENT_PARAMETERS(Windowed=TRUE, SwapEffect=D3DSWAPEFFECT_DISCARD, BackBufferWidth=width,
                                  BackBufferHeight=height)  # fmt: skip
    return Direct3DCreate9(D3D_SDK_VERSION).CreateDevice(
        D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, None, D3DCREATE_SOFTWARE_VERTEXPROCESSING, d3dpp, backend=backend,
        errors=errors,
    )


def rgb(surface: IDirect3DSurface9) -> np.ndarray:
    return surface.to_array()[:, :, :3]


def triangle_colour(x: float, y: float) -> np.ndarray:
    """Tutorial 2's vertex colours interpolated at pixel centre (x, y) (D3D9: centres at integers)."""
    (ax, ay), (bx, by), (cx, cy) = [(float(v["x"]), float(v["y"])) for v in g_Vertices]
    det = (by - cy) * (ax - cx) + (cx - bx) * (ay - cy)
    wa = ((by - cy) * (x - cx) + (cx - bx) * (y - cy)) / det
    wb = ((cy - ay) * (x - cx) + (ax - cx) * (y - cy)) / det
    colours = np.array([[(c >> 16) & 255, (c >> 8) & 255, c & 255] for c in g_Vertices["color"].tolist()],
                       dtype=float)  # fmt: skip
    return wa * colours[0] + wb * colours[1] + (1 - wa - wb) * colours[2]


# --- headers, types and structs -------------------------------------------------------------------
def test_include_brings_d3d_d3dx_and_windows_names() -> None:
    namespace: dict[str, object] = {}
    exec("from d3d9emu import *", namespace)
    for name in ("Direct3DCreate9", "D3DXMATRIXA16", "D3DXCreateBox", "LPDIRECT3DDEVICE9", "CreateWindow",
                 "PeekMessage", "WM_QUIT", "VK_ESCAPE", "timeGetTime", "GetAsyncKeyState", "ZeroMemory",
                 "memcpy", "sizeof", "NULL"):  # fmt: skip
        assert name in namespace, name
    assert "simulate" not in namespace  # the emulator's own extras stay in d3d9emu.win32


def test_pointer_typedefs_are_the_classes() -> None:
    assert (LPDIRECT3D9, PDIRECT3D9, LPDIRECT3DDEVICE9, PDIRECT3DDEVICE9) == (
        IDirect3D9, IDirect3D9, IDirect3DDevice9, IDirect3DDevice9)  # fmt: skip
    assert (LPDIRECT3DVERTEXBUFFER9, LPDIRECT3DINDEXBUFFER9, LPDIRECT3DSURFACE9, LPD3DXMESH) == (
        IDirect3DVertexBuffer9, IDirect3DIndexBuffer9, IDirect3DSurface9, ID3DXMesh)  # fmt: skip
    g_pd3dDevice: LPDIRECT3DDEVICE9 | None = NULL
    assert g_pd3dDevice is None
    g_pd3dDevice = device_of(8, 8)
    assert isinstance(g_pd3dDevice, LPDIRECT3DDEVICE9)
    assert isinstance(g_pd3dDevice.CreateVertexBuffer(60, 0, D3DFVF_CUSTOMVERTEX, D3DPOOL_DEFAULT, NULL),
                      LPDIRECT3DVERTEXBUFFER9)  # fmt: skip
    assert isinstance(D3DXCreateBox(g_pd3dDevice, 1, 1, 1, NULL), LPD3DXMESH)


def test_d3dxmatrixa16_is_a_d3dxmatrix() -> None:
    matWorld = D3DXMATRIXA16()
    assert matWorld == D3DXMATRIX() and "D3DXMATRIXA16" in d3d9emu.d3dx.__all__
    assert D3DXMatrixRotationX(matWorld, 0.5) is matWorld
    assert matWorld._22 == pytest.approx(np.cos(0.5), rel=1e-7) and matWorld._23 == pytest.approx(np.sin(0.5))
    assert isinstance(D3DXMatrixRotationX(0.5), D3DXMATRIXA16) and D3DXMatrixRotationX(0.5) == matWorld


def test_zeromemory_zeroes_a_struct() -> None:
    light = D3DLIGHT9(Type=D3DLIGHT_POINT, Range=10.0)
    light.Diffuse.r = 1.0
    ZeroMemory(light, sizeof(light))
    assert light == D3DLIGHT9() and light.Diffuse.r == 0.0
    with pytest.raises(ValueError, match="104"):
        ZeroMemory(light, 12)  # only the whole struct
    msg = MSG(message=WM_PAINT)
    ZeroMemory(msg, sizeof(msg))
    assert msg == MSG()
    data = np.arange(8, dtype=np.uint8)
    ZeroMemory(data, 3)
    assert data.tolist() == [0, 0, 0, 3, 4, 5, 6, 7]


def test_nested_fields_assign() -> None:
    light = D3DLIGHT9()
    light.Diffuse.r = 1.0
    light.Direction.y = -1.0
    assert (light.Diffuse.r, light.Diffuse.g, light.Direction.y) == (1.0, 0.0, -1.0)


def test_struct_assignment_copies_with_copy() -> None:
    a = D3DLIGHT9(Type=D3DLIGHT_DIRECTIONAL, Range=5.0)
    b = copy.copy(a)  # D3DLIGHT9 b = a;
    b.Range = 7.0
    b.Diffuse.r = 1.0
    assert (a.Range, a.Diffuse.r) == (5.0, 0.0)
    colour = D3DXCOLOR(1.0, 0.0, 0.0, 1.0)
    a.Diffuse = colour  # a struct field takes a copy
    colour.r = 0.5
    assert a.Diffuse.r == 1.0
    device = device_of(8, 8)
    device.SetLight(0, a)  # the device keeps a copy, GetLight returns one
    a.Range = 9.0
    assert device.GetLight(0).Range == 5.0
    got = device.GetLight(0)
    got.Range = 11.0
    assert device.GetLight(0).Range == 5.0


def test_d3dutil_constants_behave_like_c_values() -> None:
    Mtrls = [D3DMATERIAL9(), D3DMATERIAL9()]
    Mtrls[0] = d3d.RED_MTRL
    Mtrls[0].Power = 20.0
    Mtrls[1] = d3d.RED_MTRL
    assert (Mtrls[0].Power, Mtrls[1].Power, d3d.RED_MTRL.Power) == (20.0, 2.0, 2.0)
    assert d3d9emu.d3dutil.RED_MTRL.Power == 2.0
    c = d3d.WHITE
    c.r = 0.0
    assert d3d.WHITE.r == 1.0
    from d3d9emu.d3dutil import YELLOW_MTRL

    YELLOW_MTRL.Diffuse.b = 1.0
    assert d3d.YELLOW_MTRL.Diffuse.b == 0.0
    assert d3d.RED_MTRL is not d3d.RED_MTRL and d3d.RED_MTRL == d3d.RED_MTRL


def test_sizeof_is_cs() -> None:
    # the SDK headers' structs laid out as a 64-bit build lays them out
    assert (sizeof(D3DMATERIAL9), sizeof(D3DLIGHT9()), sizeof(D3DVECTOR), sizeof(D3DCOLORVALUE)) == (
        68, 104, 12, 16)  # fmt: skip
    assert (sizeof(D3DXMATRIX), sizeof(D3DXVECTOR3(1, 2, 3)), sizeof(D3DVIEWPORT9), sizeof(D3DCAPS9)) == (
        64, 12, 24, 304)  # fmt: skip
    assert (sizeof(D3DPRESENT_PARAMETERS), sizeof(MSG()), sizeof(WNDCLASSEX)) == (64, 48, 80)  # HWND: 8 bytes
    assert (sizeof(float), sizeof(int), sizeof(np.float32), sizeof(ctypes.c_uint16)) == (4, 4, 4, 2)
    assert (sizeof(CUSTOMVERTEX), sizeof(g_Vertices), sizeof(b"abc")) == (20, 60, 3)
    with pytest.raises(TypeError, match="numpy array"):
        sizeof([(1.0, 2.0)])


# --- vertices -------------------------------------------------------------------------------------
def test_custom_vertex_is_a_numpy_dtype() -> None:
    assert sizeof(CUSTOMVERTEX) == decode_fvf(D3DFVF_CUSTOMVERTEX).size == 20
    assert D3DFVF_CUSTOMVERTEX == 0x004 | 0x040


@pytest.mark.parametrize("backend", BACKENDS)
def test_tutorial2_memcpy_draws_the_triangle(backend: str) -> None:
    g_pd3dDevice = device_of(300, 300, backend)
    # InitVB()
    g_pVB = g_pd3dDevice.CreateVertexBuffer(3 * sizeof(CUSTOMVERTEX), 0, D3DFVF_CUSTOMVERTEX, D3DPOOL_DEFAULT,
                                            NULL)  # fmt: skip
    pVertices = g_pVB.Lock(0, sizeof(g_Vertices), 0)
    memcpy(pVertices, g_Vertices, sizeof(g_Vertices))
    g_pVB.Unlock()
    # Render()
    g_pd3dDevice.Clear(0, NULL, D3DCLEAR_TARGET, D3DCOLOR_XRGB(0, 0, 255), 1.0, 0)
    if SUCCEEDED(g_pd3dDevice.BeginScene()):
        g_pd3dDevice.SetStreamSource(0, g_pVB, 0, sizeof(CUSTOMVERTEX))
        g_pd3dDevice.SetFVF(D3DFVF_CUSTOMVERTEX)
        g_pd3dDevice.DrawPrimitive(D3DPT_TRIANGLELIST, 0, 1)
        g_pd3dDevice.EndScene()
    assert g_pd3dDevice.Present(NULL, NULL, NULL, NULL) == D3D_OK
    assert g_pVB.Lock(0, 0, 0).tobytes() == g_Vertices.tobytes()
    image = rgb(g_pd3dDevice.GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO))
    # Gouraud-interpolated vertex colours, within 2/255 (8-bit rounding), away from the edges
    for x, y in [(150, 183), (150, 80), (220, 235), (80, 235), (150, 240)]:
        np.testing.assert_allclose(image[y, x], triangle_colour(x, y), atol=2.0, err_msg=f"pixel ({x}, {y})")
    assert image[20, 20].tolist() == [0, 0, 255] and image[240, 260].tolist() == [0, 0, 255]  # the clear


def test_lock_takes_the_programs_vertex_type() -> None:
    vb = device_of(8, 8).CreateVertexBuffer(60, 0, D3DFVF_CUSTOMVERTEX, D3DPOOL_DEFAULT, NULL)
    pVertices = vb.Lock(0, 0, 0)
    assert isinstance(pVertices, VertexArray)
    pVertices[:] = g_Vertices  # fields x, y, z, rhw, color: copied as bytes
    assert pVertices.tobytes() == g_Vertices.tobytes()
    assert pVertices[1].position.tolist() == [250.0, 250.0, 0.5] and pVertices[2].diffuse == 0xFF00FFFF

    class C(ctypes.Structure):
        _fields_ = [("x", ctypes.c_float), ("y", ctypes.c_float), ("z", ctypes.c_float),
                    ("rhw", ctypes.c_float), ("color", ctypes.c_uint32)]  # fmt: skip

    pVertices[:] = (C * 3)(C(1, 2, 3, 1, 7), C(4, 5, 6, 1, 8), C(7, 8, 9, 1, 9))
    assert pVertices.position.tolist() == [[1, 2, 3], [4, 5, 6], [7, 8, 9]]
    assert pVertices.diffuse.tolist() == [7, 8, 9]
    pVertices[1:] = g_Vertices[:2].tobytes()
    pVertices[0] = g_Vertices[2]  # one vertex of the program's type
    assert vb.Lock(0, 0, 0).tobytes() == g_Vertices[[2, 0, 1]].tobytes()
    with pytest.raises(ValueError, match="whole number of 20-byte vertices"):
        pVertices[:] = b"\x00" * 30
    other = np.zeros(3, dtype=[("x", "<f8"), ("y", "<f8"), ("z", "<f8")])  # 24 bytes a vertex: not memcpy
    with pytest.raises(TypeError, match="24 bytes into vertices of 20 bytes"):
        pVertices[:] = other


def test_lock_takes_flat_tuples() -> None:
    vb = device_of(8, 8).CreateVertexBuffer(60, 0, D3DFVF_CUSTOMVERTEX, D3DPOOL_DEFAULT, NULL)
    pVertices = vb.Lock(0, 0, 0)
    pVertices[0] = (150.0, 50.0, 0.5, 1.0, 0xFFFF0000)
    pVertices[1:] = [(250.0, 250.0, 0.5, 1.0, 0xFF00FF00), (50.0, 250.0, 0.5, 1.0, 0xFF00FFFF)]
    assert pVertices.tobytes() == g_Vertices.tobytes()
    pVertices[2] = ((1.0, 2.0, 3.0), 1.0, 5)  # the library's own nesting works too
    assert pVertices[2].position.tolist() == [1.0, 2.0, 3.0] and pVertices[2].diffuse == 5


def test_lock_fields_are_the_librarys() -> None:
    expected = {
        D3DFVF_XYZ: [("position", "<f4", (3,))],
        D3DFVF_XYZRHW: [("position", "<f4", (3,)), ("rhw", "<f4", ())],
        D3DFVF_XYZW: [("position", "<f4", (4,))],
        D3DFVF_XYZB3: [("position", "<f4", (3,)), ("blend", "<f4", (3,))],
        D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_PSIZE | D3DFVF_DIFFUSE | D3DFVF_SPECULAR: [
            ("position", "<f4", (3,)), ("normal", "<f4", (3,)), ("psize", "<f4", ()), ("diffuse", "<u4", ()),
            ("specular", "<u4", ())],
        D3DFVF_XYZ | D3DFVF_TEX2 | D3DFVF_TEXCOORDSIZE3(1): [
            ("position", "<f4", (3,)), ("tex0", "<f4", (2,)), ("tex1", "<f4", (3,))],
    }  # fmt: skip
    guide = GUIDE.read_text(encoding="utf-8")
    for fvf, fields in expected.items():
        dtype = decode_fvf(fvf).numpy_dtype()
        found = [(n, dtype[n].base.str, dtype[n].shape) for n in dtype.names or ()]
        assert found == fields, hex(fvf)
        for name, _, _ in fields:
            assert f"`{name}`" in guide or name.startswith("tex"), name
    vb = device_of(8, 8).CreateVertexBuffer(48, 0, D3DFVF_XYZ | D3DFVF_NORMAL, D3DPOOL_DEFAULT, NULL)
    pVertices = vb.Lock(0, 0, 0)
    pVertices[1].position = D3DXVECTOR3(1.0, 2.0, 3.0)
    pVertices[1].normal = D3DXVECTOR3(0.0, 1.0, 0.0)
    assert pVertices.view(np.float32).tolist()[6:] == [1.0, 2.0, 3.0, 0.0, 1.0, 0.0]


@pytest.mark.parametrize("backend", BACKENDS)
def test_drawprimitiveup_takes_a_buffer(backend: str) -> None:
    device = device_of(300, 300, backend)
    device.Clear(0, NULL, D3DCLEAR_TARGET, D3DCOLOR_XRGB(0, 0, 255), 1.0, 0)
    device.BeginScene()
    device.SetFVF(D3DFVF_CUSTOMVERTEX)
    device.DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, g_Vertices.tobytes(), sizeof(CUSTOMVERTEX))
    device.EndScene()
    image = rgb(device.GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO))
    np.testing.assert_allclose(image[183, 150], triangle_colour(150, 183), atol=2.0)  # 8-bit rounding


# --- calls ----------------------------------------------------------------------------------------
def test_out_parameters_become_return_values() -> None:
    g_pd3dDevice = device_of(8, 8)
    light = D3DLIGHT9(Type=D3DLIGHT_DIRECTIONAL, Direction=D3DVECTOR(0.0, 0.0, 1.0))
    g_pd3dDevice.SetLight(0, light)
    light = g_pd3dDevice.GetLight(0)
    assert light.Type == D3DLIGHT_DIRECTIONAL and light.Direction.z == 1.0


def test_failed_hr_with_errors_return() -> None:
    device = device_of(8, 8, errors="return")
    hr = device.SetRenderState(D3DRS_LIGHTING, TRUE)
    assert SUCCEEDED(hr) and hr == D3D_OK
    hr = device.Clear(1, NULL, D3DCLEAR_TARGET, 0, 1.0, 0)  # Count 1 but pRects NULL
    assert FAILED(hr) and hr == D3DERR_INVALIDCALL
    with pytest.raises(D3DError) as raised:
        device_of(8, 8).Clear(1, NULL, D3DCLEAR_TARGET, 0, 1.0, 0)
    assert raised.value.hr == D3DERR_INVALIDCALL


def test_hresult_methods_return_d3d_ok() -> None:
    device = device_of(8, 8)
    assert SUCCEEDED(device.BeginScene()) and device.EndScene() == D3D_OK


def test_d3dx_arithmetic() -> None:
    a, b = D3DXVECTOR3(1.0, 2.0, 3.0), D3DXVECTOR3(0.5, 0.25, 1.0)
    d = a - b * 2.0
    assert (d.x, d.y, d.z) == (0.0, 1.5, 1.0)
    color = D3DXCOLOR(1.0, 0.5, 0.0, 1.0)
    ambient = color * 0.4
    assert (ambient.r, ambient.g, ambient.a) == pytest.approx((0.4, 0.2, 0.4), rel=1e-7)  # FLOAT rounding


def test_d3dx_fills_its_output() -> None:
    matWorld = D3DXMATRIXA16()
    assert D3DXMatrixRotationX(matWorld, 0.25) is matWorld and matWorld == D3DXMatrixRotationX(0.25)
    light = D3DLIGHT9()
    vecDir = D3DXVECTOR3(3.0, 0.0, 4.0)
    D3DXVec3Normalize(light.Direction, vecDir)
    direction = (light.Direction.x, light.Direction.y, light.Direction.z)
    assert direction == pytest.approx((0.6, 0.0, 0.8), rel=1e-7)  # FLOAT rounding


def test_d3dx_shapes_return_the_mesh() -> None:
    Box = D3DXCreateBox(device_of(8, 8), 2.0, 2.0, 2.0, None)
    assert isinstance(Box, ID3DXMesh) and (Box.GetNumFaces(), Box.GetNumVertices()) == (12, 24)


def test_float_render_states_take_f2dw() -> None:
    device = device_of(8, 8)
    device.SetRenderState(D3DRS_FOGSTART, F2DW(0.5))
    assert device.GetRenderState(D3DRS_FOGSTART) == 0x3F000000 and DW2F(0x3F000000) == 0.5


def test_release_and_context_manager() -> None:
    device = device_of(8, 8)
    vb = device.CreateVertexBuffer(60, 0, D3DFVF_CUSTOMVERTEX, D3DPOOL_DEFAULT, NULL)
    vb.Release()  # SAFE_RELEASE(g_pVB)
    assert vb.is_released
    with device_of(8, 8) as scoped:
        scoped.Clear(0, NULL, D3DCLEAR_TARGET, 0, 1.0, 0)
    assert scoped.is_released


# --- the window and the message loop --------------------------------------------------------------
def test_tut04_winmain_draws_real_d3d9s_frames() -> None:
    tut04 = load_sample("tut04_lights")
    with win32.simulate(frames=3, fps=60, record=True) as desktop:
        assert tut04.wWinMain(GetModuleHandle(NULL), NULL, "", SW_SHOWDEFAULT) == 0
    assert desktop.frame_count == 3 and desktop.windows == []
    assert tut04.g_pd3dDevice.is_released  # MsgProc's WM_DESTROY ran Cleanup()
    frames = [np.asarray(frame.convert("RGB")) for frame in desktop.frames]
    # frame 0 (timeGetTime() 0) against real D3D9's Tutorial 4 at the SDK's 300x300; image_difference's
    # tolerance: 99% of pixels within 2/255, at most 0.2% beyond 24/255
    golden = np.asarray(Image.open(GOLDEN / "tut04_300__t0000.png").convert("RGB"))
    assert image_difference(frames[0], golden) is None
    # the next frames are the frame mode's at timeGetTime() 16 and 33 ms, exactly
    frame_mode = load_sample("tut04_lights")
    assert frame_mode.InitD3D((300, 300)) == S_OK and frame_mode.InitGeometry() == S_OK
    for time_ms, frame in zip((16, 33), frames[1:], strict=True):
        assert np.array_equal(rgb(frame_mode.render_frame(time_ms)), frame), time_ms
    assert not np.array_equal(frames[0], frames[2])  # the cylinder turned
    frame_mode.Cleanup()


def test_tut04_window_mode_from_the_command_line(tmp_path: Path) -> None:
    gif = tmp_path / "loop.gif"
    args = ["--window", "--frames", "4", "--fps", "20", "--gif", str(gif)]
    assert load_sample("tut04_lights").main(args) == 0
    with Image.open(gif) as image:
        assert (image.n_frames, image.size) == (4, (300, 300))


def test_timegettime_reads_the_desktops_clock() -> None:
    with win32.simulate(start_ms=1500):
        matWorld = D3DXMATRIXA16()
        D3DXMatrixRotationX(matWorld, timeGetTime() / 500.0)
    assert matWorld == D3DXMatrixRotationX(3.0)


def test_messagebox_writes_to_stderr(capsys: pytest.CaptureFixture[str]) -> None:
    assert MessageBox(0, "InitD3D() - FAILED", 0, 0) == IDOK
    assert capsys.readouterr().err == "Error: InitD3D() - FAILED\n"


# --- d3dutil ----------------------------------------------------------------------------------------
def test_lecture_winmain_draws_real_d3d9s_frame(tmp_path: Path) -> None:
    lecture = load_sample("lecture_exercise")
    lecture.Width, lecture.Height = 160, 120
    deltas: list[float] = []
    display = lecture.Display

    def Display(timeDelta: float) -> bool:
        deltas.append(timeDelta)
        return display(timeDelta)

    lecture.Display = Display
    with win32.simulate(frames=2, record=True) as desktop:
        assert lecture.WinMain(GetModuleHandle(NULL), NULL, "", SW_SHOWDEFAULT) == 0
    assert deltas == [0.0, pytest.approx(0.016)]  # seconds between frames: timeGetTime() 0, then 16
    assert lecture.Device.is_released and lecture.Box.is_released
    frames = [np.asarray(frame.convert("RGB")) for frame in desktop.frames]
    golden = np.asarray(Image.open(GOLDEN / "lecture_exercise__t0000.png").convert("RGB"))
    assert image_difference(frames[0], golden) is None  # 99% within 2/255, at most 0.2% beyond 24/255
    out = tmp_path / "t16.png"
    args = ["--time-ms", "16", "--size", "160x120", "--out", str(out)]
    assert load_sample("lecture_exercise").main(args) == 0
    assert np.array_equal(np.asarray(Image.open(out).convert("RGB")), frames[1])


def test_d3dutil_initd3d_makes_the_books_device(capsys: pytest.CaptureFixture[str]) -> None:
    with win32.simulate() as desktop:
        Device = d3d.InitD3D(GetModuleHandle(NULL), 64, 48, True, D3DDEVTYPE_HAL)
        assert Device
        desc = Device.GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO).GetDesc()
        assert (desc.Width, desc.Height, desc.Format) == (64, 48, D3DFMT_A8R8G8B8)
        assert Device.emu.has_depth_buffer
        (hwnd,) = desktop.windows
        assert (hwnd.class_name, hwnd.title, hwnd.width, hwnd.height, hwnd.visible) == (
            "Direct3D9App", "Direct3D9App", 64, 48, True)  # fmt: skip
        # the class is registered once per program: a second InitD3D fails as the book's does
        assert d3d.InitD3D(GetModuleHandle(NULL), 64, 48, True, D3DDEVTYPE_HAL) is None
        assert "RegisterClass() - FAILED" in capsys.readouterr().err
        Device.Release()


def test_d3dutil_release_and_delete() -> None:
    Box = D3DXCreateBox(device_of(8, 8), 1.0, 1.0, 1.0, None)
    d3d.Release(Box)
    assert Box.is_released
    d3d.Release(None)  # NULL is skipped
    kept = [1, 2]
    d3d.Delete(kept)
    assert kept == [1, 2]


def test_d3dutil_lights_have_the_lectures_values() -> None:
    c = D3DXCOLOR(1.0, 0.5, 0.25, 1.0)
    light = d3d.InitDirectionalLight(D3DXVECTOR3(1.0, -1.0, 1.0), c)
    f32 = pytest.approx  # the products are FLOATs: rel 1e-7
    assert light.Type == D3DLIGHT_DIRECTIONAL and (light.Direction.x, light.Direction.y) == (1.0, -1.0)
    assert (light.Ambient.r, light.Ambient.g, light.Ambient.b) == f32((0.4, 0.2, 0.1), rel=1e-7)
    assert (light.Diffuse.r, light.Diffuse.g, light.Diffuse.b) == (1.0, 0.5, 0.25)
    assert (light.Specular.r, light.Specular.g, light.Specular.b) == f32((0.6, 0.3, 0.15), rel=1e-7)
    point = d3d.InitPointLight(D3DXVECTOR3(0.0, 2.0, 0.0), c)
    assert (point.Type, point.Position.y, point.Range, point.Falloff) == (D3DLIGHT_POINT, 2.0, 1000.0, 1.0)
    assert (point.Attenuation0, point.Attenuation1, point.Attenuation2) == (1.0, 0.0, 0.0)
    spot = d3d.InitSpotLight(D3DXVECTOR3(0.0, 2.0, 0.0), D3DXVECTOR3(0.0, -1.0, 0.0), c)
    assert (spot.Type, spot.Theta, spot.Phi, spot.Direction.y, spot.Range) == (
        D3DLIGHT_SPOT, 0.5, 0.7, -1.0, 1000.0)  # fmt: skip
    assert spot.Ambient == light.Ambient and spot.Specular == light.Specular


def test_d3dutil_colours_and_materials() -> None:
    colours = {"WHITE": (1, 1, 1), "BLACK": (0, 0, 0), "RED": (1, 0, 0), "GREEN": (0, 1, 0),
               "BLUE": (0, 0, 1), "YELLOW": (1, 1, 0), "CYAN": (0, 1, 1), "MAGENTA": (1, 0, 1)}  # fmt: skip
    for name, (r, g, b) in colours.items():
        assert getattr(d3d, name) == D3DXCOLOR(r, g, b, 1.0), name
        if name in ("WHITE", "RED", "GREEN", "BLUE", "YELLOW", "BLACK"):
            m = getattr(d3d, f"{name}_MTRL")
            assert (m.Ambient, m.Diffuse, m.Specular) == (D3DXCOLOR(r, g, b, 1.0),) * 3, name
            assert m.Emissive == d3d.BLACK and m.Power == 2.0, name
    m = d3d.InitMtrl(d3d.RED, d3d.GREEN, d3d.BLUE, d3d.YELLOW, 8.0)
    assert (m.Ambient, m.Diffuse, m.Specular, m.Emissive, m.Power) == (
        d3d.RED, d3d.GREEN, d3d.BLUE, d3d.YELLOW, 8.0)  # fmt: skip
    assert "BLACK_MTRL" in dir(d3d) and "BLACK_MTRL" in d3d.__all__


def test_d3dutil_book_helpers() -> None:
    srand(1)
    # Visual C++'s rand() after srand(1) gives 41, 18467, 6334: GetRandomFloat takes them % 10000 * 0.0001
    values = [d3d.GetRandomFloat(0.0, 1.0) for _ in range(3)]
    assert values == [float(np.float32(k) * np.float32(0.0001)) for k in (41, 8467, 6334)]
    assert d3d.GetRandomFloat(2.0, 2.0) == 2.0 and rand() == 26500  # the fourth: nothing was drawn
    srand(1)
    v = d3d.GetRandomVector(D3DXVECTOR3(), D3DXVECTOR3(0, 0, 0), D3DXVECTOR3(10, 10, 10))
    assert (v.x, v.y, v.z) == pytest.approx((0.041, 8.467, 6.334), rel=1e-6)  # FLOATs
    assert d3d.Lerp(2.0, 4.0, 0.25) == 2.5 and d3d.FtoDw(1.0) == 0x3F800000 and d3d.EPSILON == 0.001
    box = d3d.BoundingBox()
    assert not box.isPointInside(D3DXVECTOR3(0, 0, 0))  # min +FLT_MAX, max -FLT_MAX: empty
    # the book's field names: _min, _max, _center, _radius
    assert vars(box)["_min"].x == d3d.INFINITY == float(np.finfo(np.float32).max) == -vars(box)["_max"].y
    vars(box).update(_min=D3DXVECTOR3(-1, -1, -1), _max=D3DXVECTOR3(1, 1, 1))
    assert box.isPointInside(D3DXVECTOR3(1, 0, -1)) and not box.isPointInside(D3DXVECTOR3(0, 1.5, 0))
    sphere = d3d.BoundingSphere()
    assert vars(sphere) == {"_center": D3DXVECTOR3(), "_radius": 0.0}


# --- the guide itself -------------------------------------------------------------------------------
def _guide_rows() -> list[str]:
    guide = GUIDE.read_text(encoding="utf-8")
    tables = [block for block in guide.split("\n\n") if block.startswith("| C++ | Python | test |")]
    return [line for block in tables for line in block.splitlines()[2:]]


def test_every_row_of_the_guide_names_a_test_that_exists() -> None:
    rows = _guide_rows()
    assert len(rows) >= 40
    for row in rows:
        cells = [c.strip() for c in re.split(r"(?<!\\)\|", row)[1:-1]]
        assert len(cells) == 3, row
        match = re.fullmatch(r"`(?:(test_\w+)\.py::)?(test_\w+)`", cells[2])
        assert match, f"no test named in: {row}"
        module_name, test = match.group(1) or "test_porting", match.group(2)
        source = (ROOT / "tests" / f"{module_name}.py").read_text(encoding="utf-8")
        assert f"def {test}(" in source, f"{module_name}.py has no {test}"
