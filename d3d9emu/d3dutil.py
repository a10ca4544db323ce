"""The lecture's helper module: the textbook's d3dUtility (``namespace d3d``), so ``import d3d9emu.d3dutil as
d3d`` reads like the C++: InitD3D, EnterMsgLoop, Release / Delete, the colours and materials, the lights, and
the small helpers of the book's later chapters.

Values are the lecture's where it gives them (InitDirectionalLight: Ambient = colour * 0.4, Specular = colour
* 0.6); where it is silent, the book's d3dUtility.cpp, marked "book" in a comment.

C copies a ``const`` struct when it is assigned; Python binds a name to the same object. So the colours and
materials are made afresh on every access: ``Mtrls[i] = d3d.RED_MTRL; Mtrls[i].Power = 20`` changes only
``Mtrls[i]``, as in C, never ``d3d.RED_MTRL``.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING, Any

import numpy as np

from .constants import (
    D3D_SDK_VERSION,
    D3DADAPTER_DEFAULT,
    D3DCOLOR_XRGB,
    D3DCREATE_HARDWARE_VERTEXPROCESSING,
    D3DCREATE_SOFTWARE_VERTEXPROCESSING,
    D3DDEVCAPS_HWTRANSFORMANDLIGHT,
    D3DFMT_A8R8G8B8,
    D3DFMT_D16,
    D3DFMT_D24S8,
    D3DLIGHT_DIRECTIONAL,
    D3DLIGHT_POINT,
    D3DLIGHT_SPOT,
    D3DMULTISAMPLE_NONE,
    D3DPRESENT_INTERVAL_IMMEDIATE,
    D3DPRESENT_RATE_DEFAULT,
    D3DSWAPEFFECT_DISCARD,
    F2DW,
)
from .d3dx.math import D3DXCOLOR, D3DXVECTOR3
from .device import Direct3DCreate9, IDirect3DDevice9
from .errors import D3DError
from .structs import D3DLIGHT9, D3DMATERIAL9, D3DPRESENT_PARAMETERS, D3DVECTOR
from .win32 import (
    CS_HREDRAW,
    CS_VREDRAW,
    IDC_ARROW,
    IDI_APPLICATION,
    MSG,
    PM_REMOVE,
    SW_SHOW,
    VK_ESCAPE,
    WHITE_BRUSH,
    WM_DESTROY,
    WM_KEYDOWN,
    WM_QUIT,
    WNDCLASS,
    WS_EX_TOPMOST,
    CreateWindow,
    DefWindowProc,
    DestroyWindow,
    DispatchMessage,
    GetStockObject,
    LoadCursor,
    LoadIcon,
    MessageBox,
    PeekMessage,
    PostQuitMessage,
    RegisterClass,
    ShowWindow,
    TranslateMessage,
    UpdateWindow,
    rand,
    timeGetTime,
)

__all__ = [
    "WHITE", "BLACK", "RED", "GREEN", "BLUE", "YELLOW", "CYAN", "MAGENTA",
    "WHITE_MTRL", "RED_MTRL", "GREEN_MTRL", "BLUE_MTRL", "YELLOW_MTRL", "BLACK_MTRL",
    "InitD3D", "EnterMsgLoop", "WndProc", "Release", "Delete",
    "InitDirectionalLight", "InitPointLight", "InitSpotLight", "InitMtrl",
    "BoundingBox", "BoundingSphere", "INFINITY", "EPSILON", "GetRandomFloat", "GetRandomVector", "FtoDw",
    "Lerp",
]  # fmt: skip

# --- colours and materials: a fresh object on each access (module __getattr__) ---------------------------
# const D3DXCOLOR WHITE( D3DCOLOR_XRGB(255, 255, 255) ); ... as the book defines them
_COLOURS = {
    "WHITE": (255, 255, 255), "BLACK": (0, 0, 0), "RED": (255, 0, 0), "GREEN": (0, 255, 0),
    "BLUE": (0, 0, 255), "YELLOW": (255, 255, 0), "CYAN": (0, 255, 255), "MAGENTA": (255, 0, 255),
}  # fmt: skip
# book: each material reflects its colour as ambient, diffuse and specular, emits black, power 2.
# BLACK_MTRL is not in every edition of the book; it is made the same way.
_MATERIALS = {
    "WHITE_MTRL": "WHITE", "RED_MTRL": "RED", "GREEN_MTRL": "GREEN", "BLUE_MTRL": "BLUE",
    "YELLOW_MTRL": "YELLOW", "BLACK_MTRL": "BLACK",
}  # fmt: skip
_MATERIAL_POWER = 2.0

if TYPE_CHECKING:
    WHITE: D3DXCOLOR
    BLACK: D3DXCOLOR
    RED: D3DXCOLOR
    GREEN: D3DXCOLOR
    BLUE: D3DXCOLOR
    YELLOW: D3DXCOLOR
    CYAN: D3DXCOLOR
    MAGENTA: D3DXCOLOR
    WHITE_MTRL: D3DMATERIAL9
    RED_MTRL: D3DMATERIAL9
    GREEN_MTRL: D3DMATERIAL9
    BLUE_MTRL: D3DMATERIAL9
    YELLOW_MTRL: D3DMATERIAL9
    BLACK_MTRL: D3DMATERIAL9


def _colour(name: str) -> D3DXCOLOR:
    return D3DXCOLOR(D3DCOLOR_XRGB(*_COLOURS[name]))


def __getattr__(name: str) -> Any:
    if name in _COLOURS:
        return _colour(name)
    if name in _MATERIALS:
        c = _colour(_MATERIALS[name])
        return InitMtrl(c, c, c, _colour("BLACK"), _MATERIAL_POWER)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted({*globals(), *_COLOURS, *_MATERIALS})


# --- lights and materials ---------------------------------------------------------------------------------
# The lecture: ambient 0.4 and specular 0.6 of the colour. book: point and spot lights reach 1000 units,
# unattenuated (Attenuation0 1), Falloff 1; a spot light's Theta 0.5 and Phi 0.7 radians.
_REACH = {"Range": 1000.0, "Falloff": 1.0, "Attenuation0": 1.0, "Attenuation1": 0.0, "Attenuation2": 0.0}


def _light(light_type: int, color: D3DXCOLOR, **placement: Any) -> D3DLIGHT9:
    return D3DLIGHT9(Type=light_type, Ambient=color * 0.4, Diffuse=color, Specular=color * 0.6, **placement)


def InitDirectionalLight(direction: D3DVECTOR, color: D3DXCOLOR) -> D3DLIGHT9:
    """D3DLIGHT9 InitDirectionalLight(D3DXVECTOR3* direction, D3DXCOLOR* color)"""
    return _light(D3DLIGHT_DIRECTIONAL, color, Direction=D3DXVECTOR3(direction))


def InitPointLight(position: D3DVECTOR, color: D3DXCOLOR) -> D3DLIGHT9:
    """D3DLIGHT9 InitPointLight(D3DXVECTOR3* position, D3DXCOLOR* color)"""
    return _light(D3DLIGHT_POINT, color, Position=D3DXVECTOR3(position), **_REACH)


def InitSpotLight(position: D3DVECTOR, direction: D3DVECTOR, color: D3DXCOLOR) -> D3DLIGHT9:
    """D3DLIGHT9 InitSpotLight(D3DXVECTOR3* position, D3DXVECTOR3* direction, D3DXCOLOR* color)"""
    placement = {"Position": D3DXVECTOR3(position), "Direction": D3DXVECTOR3(direction)}
    return _light(D3DLIGHT_SPOT, color, **placement, **_REACH, Theta=0.5, Phi=0.7)


def InitMtrl(a: D3DXCOLOR, d: D3DXCOLOR, s: D3DXCOLOR, e: D3DXCOLOR, p: float) -> D3DMATERIAL9:
    """D3DMATERIAL9 InitMtrl(D3DXCOLOR a, D3DXCOLOR d, D3DXCOLOR s, D3DXCOLOR e, float p)"""
    return D3DMATERIAL9(Diffuse=d, Ambient=a, Specular=s, Emissive=e, Power=p)


# --- the window, the device and the message loop ----------------------------------------------------------
def WndProc(hwnd: Any, msg: int, wParam: int, lParam: int) -> int:
    """LRESULT CALLBACK d3d::WndProc(HWND, UINT, WPARAM, LPARAM): each of the book's samples defines it (quit
    when the window is destroyed, destroy it on Escape); a program replaces it with ``d3d.WndProc = ...``
    before InitD3D, which registers whichever is here when a message arrives."""
    if msg == WM_DESTROY:
        PostQuitMessage(0)
    elif msg == WM_KEYDOWN and wParam == VK_ESCAPE:
        DestroyWindow(hwnd)
    return DefWindowProc(hwnd, msg, wParam, lParam)


def _window_procedure(hwnd: Any, msg: int, wParam: int, lParam: int) -> int:
    return WndProc(hwnd, msg, wParam, lParam)


def InitD3D(
    hInstance: Any, width: int, height: int, windowed: bool, deviceType: int
) -> IDirect3DDevice9 | None:
    """bool d3d::InitD3D(HINSTANCE hInstance, int width, int height, bool windowed, D3DDEVTYPE deviceType,
    IDirect3DDevice9** device): the device, or None after a message box (the C ``false``).

    book: registers the window class "Direct3D9App" and shows a window of ``width`` x ``height``; takes
    hardware vertex processing where the caps offer it; an A8R8G8B8 back buffer, a D24S8 depth buffer (D16 if
    that fails), presentation interval IMMEDIATE.
    """
    wc = WNDCLASS()
    wc.style = CS_HREDRAW | CS_VREDRAW
    wc.lpfnWndProc = _window_procedure
    wc.cbClsExtra = 0
    wc.cbWndExtra = 0
    wc.hInstance = hInstance
    wc.hIcon = LoadIcon(0, IDI_APPLICATION)
    wc.hCursor = LoadCursor(0, IDC_ARROW)
    wc.hbrBackground = GetStockObject(WHITE_BRUSH)
    wc.lpszMenuName = 0
    wc.lpszClassName = "Direct3D9App"
    if not RegisterClass(wc):
        MessageBox(0, "RegisterClass() - FAILED", 0, 0)
        return None
    hwnd = CreateWindow(
        "Direct3D9App", "Direct3D9App", WS_EX_TOPMOST, 0, 0, width, height, 0, 0, hInstance, 0
    )
    if not hwnd:
        MessageBox(0, "CreateWindow() - FAILED", 0, 0)
        return None
    ShowWindow(hwnd, SW_SHOW)
    UpdateWindow(hwnd)

    d3d9 = Direct3DCreate9(D3D_SDK_VERSION)
    caps = d3d9.GetDeviceCaps(D3DADAPTER_DEFAULT, deviceType)
    hardware = caps.DevCaps & D3DDEVCAPS_HWTRANSFORMANDLIGHT
    vp = D3DCREATE_HARDWARE_VERTEXPROCESSING if hardware else D3DCREATE_SOFTWARE_VERTEXPROCESSING
    d3dpp = D3DPRESENT_PARAMETERS()
    d3dpp.BackBufferWidth = width
    d3dpp.BackBufferHeight = height
    d3dpp.BackBufferFormat = D3DFMT_A8R8G8B8
    d3dpp.BackBufferCount = 1
    d3dpp.MultiSampleType = D3DMULTISAMPLE_NONE
    d3dpp.MultiSampleQuality = 0
    d3dpp.SwapEffect = D3DSWAPEFFECT_DISCARD
    d3dpp.hDeviceWindow = hwnd
    d3dpp.Windowed = int(bool(windowed))
    d3dpp.EnableAutoDepthStencil = 1
    d3dpp.AutoDepthStencilFormat = D3DFMT_D24S8
    d3dpp.Flags = 0
    d3dpp.FullScreen_RefreshRateInHz = D3DPRESENT_RATE_DEFAULT
    d3dpp.PresentationInterval = D3DPRESENT_INTERVAL_IMMEDIATE
    device = None
    for depth_format in (D3DFMT_D24S8, D3DFMT_D16):
        d3dpp.AutoDepthStencilFormat = depth_format
        try:
            device = d3d9.CreateDevice(D3DADAPTER_DEFAULT, deviceType, hwnd, vp, d3dpp)
            break
        except D3DError:
            continue
    d3d9.Release()
    if device is None:
        MessageBox(0, "CreateDevice() - FAILED", 0, 0)
    return device


def EnterMsgLoop(ptr_display: Callable[[float], Any]) -> int:
    """int d3d::EnterMsgLoop(bool (*ptr_display)(float timeDelta)): PeekMessage's loop; between messages
    calls ``ptr_display`` with the seconds since its last call; returns WM_QUIT's wParam.

    The book keeps the last time in a ``static``; here it starts afresh on each call.
    """
    msg = MSG()
    lastTime = float(timeGetTime())
    while msg.message != WM_QUIT:
        if PeekMessage(msg, 0, 0, 0, PM_REMOVE):
            TranslateMessage(msg)
            DispatchMessage(msg)
        else:
            currTime = float(timeGetTime())
            timeDelta = (currTime - lastTime) * 0.001
            ptr_display(timeDelta)
            lastTime = currTime
    return msg.wParam


def Release(t: Any) -> None:
    """template<class T> void Release(T t): ``t.Release()`` unless ``t`` is NULL (None). C also sets its copy
    of the pointer to 0, which the caller never sees; set your own variable to None if it is used again."""
    if t is not None:
        t.Release()


def Delete(t: Any) -> None:
    """template<class T> void Delete(T t): C's ``delete``. Python frees an object when nothing refers to it,
    so there is nothing to do."""


# --- the later chapters' helpers (book) ------------------------------------------------------------------
INFINITY = float(np.finfo(np.float32).max)  # book: FLT_MAX
EPSILON = 0.001


class BoundingBox:
    """struct BoundingBox: ``_min`` starts at +INFINITY and ``_max`` at -INFINITY on every axis."""

    def __init__(self) -> None:
        self._min = D3DXVECTOR3(INFINITY, INFINITY, INFINITY)
        self._max = D3DXVECTOR3(-INFINITY, -INFINITY, -INFINITY)

    def isPointInside(self, p: D3DVECTOR) -> bool:
        """bool isPointInside(D3DXVECTOR3& p): inside or on the box."""
        lo, hi = self._min, self._max
        return lo.x <= p.x <= hi.x and lo.y <= p.y <= hi.y and lo.z <= p.z <= hi.z


class BoundingSphere:
    """struct BoundingSphere: ``_center`` and ``_radius`` (0)."""

    def __init__(self) -> None:
        self._center = D3DXVECTOR3()
        self._radius = 0.0


def GetRandomFloat(lowBound: float, highBound: float) -> float:
    """float GetRandomFloat(float lowBound, float highBound): book: lowBound when the bounds are not in order,
    else ``(rand() % 10000) * 0.0001f`` scaled into [lowBound, highBound], in FLOATs; rand() draws Visual
    C++'s sequence, so the numbers are those the book's program draws on Windows."""
    if lowBound >= highBound:
        return float(lowBound)
    f = np.float32(rand() % 10000) * np.float32(0.0001)
    return float(f * (np.float32(highBound) - np.float32(lowBound)) + np.float32(lowBound))


def GetRandomVector(out: D3DVECTOR, min: D3DVECTOR, max: D3DVECTOR) -> D3DVECTOR:
    """void GetRandomVector(D3DXVECTOR3* out, D3DXVECTOR3* min, D3DXVECTOR3* max): fills and returns
    ``out``."""
    out.x = GetRandomFloat(min.x, max.x)
    out.y = GetRandomFloat(min.y, max.y)
    out.z = GetRandomFloat(min.z, max.z)
    return out


def FtoDw(f: float) -> int:
    """DWORD FtoDw(float f): the float's bits, for SetRenderState (as F2DW)."""
    return F2DW(f)


def Lerp(a: float, b: float, t: float) -> float:
    """float Lerp(float a, float b, float t): book: a - a t + b t."""
    return a - (a * t) + (b * t)
