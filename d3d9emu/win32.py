"""Win32 for ports: windows, the message loop, timeGetTime, GetAsyncKeyState, the WM_* and VK_* codes, and the
C runtime's ZeroMemory, memcpy and sizeof, so that a DirectX SDK tutorial's WinMain ports line for line.

Windows live on a *desktop* (one per ``simulate()`` block, or the process's own):

- ``with win32.simulate(frames=30, fps=30, keys=[KeyPress(VK_LEFT, at_ms=100, hold_ms=500)]) as desktop:``
  runs the program's message loop headless on a scripted clock: ``timeGetTime()`` moves one frame period
  per frame, key presses arrive at their times (WM_KEYDOWN / WM_KEYUP and GetAsyncKeyState), and after the
  frames or the time asked for the desktop closes the window as a user would (WM_CLOSE), so the program's
  own WM_DESTROY code runs. ``record=True`` keeps each presented frame in ``desktop.frames``.
- Outside ``simulate()``: a real clock, and where a display exists each frame shows in a real window
  (tkinter with Pillow's ImageTk); without a display the loop runs headless for ``DEFAULT_HEADLESS_FRAMES``.

Beyond Win32: a frame is the device's drawing between two calls of the message loop (Present has no hook
the emulator could watch, so the loop shows the back buffer when it next asks for a message); a window's
client area is its whole CreateWindow size (the back buffer takes it); DefWindowProc closes the window on
Escape; destroying the last window posts WM_QUIT if the program did not.
"""

import contextlib
import ctypes
import os
import sys
import time
import warnings
import weakref
from collections import deque
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from typing import Any, ClassVar

import numpy as np

from .constants import D3DBACKBUFFER_TYPE_MONO
from .device import IDirect3DDevice9, devices_created
from .errors import D3DError
from .structs import RECT, Struct, d3dstruct

NULL = None  # the C NULL of pointer and handle arguments: PeekMessage(msg, NULL, 0, 0, PM_REMOVE)
DEFAULT_HEADLESS_FRAMES = 60  # frames a loop runs outside simulate() where no window can be shown
DEFAULT_WINDOW_SIZE = (640, 480)  # CreateWindow's CW_USEDEFAULT size here (Windows picks by the screen)


# --- winuser.h numbers ---------------------------------------------------------------------------
# window messages
WM_NULL = 0x0000
WM_CREATE = 0x0001
WM_DESTROY = 0x0002
WM_MOVE = 0x0003
WM_SIZE = 0x0005
WM_ACTIVATE = 0x0006
WM_SETFOCUS = 0x0007
WM_KILLFOCUS = 0x0008
WM_PAINT = 0x000F
WM_CLOSE = 0x0010
WM_QUIT = 0x0012
WM_ERASEBKGND = 0x0014
WM_SHOWWINDOW = 0x0018
WM_NCCREATE = 0x0081
WM_NCDESTROY = 0x0082
WM_KEYDOWN = 0x0100
WM_KEYUP = 0x0101
WM_CHAR = 0x0102
WM_SYSKEYDOWN = 0x0104
WM_SYSKEYUP = 0x0105
WM_TIMER = 0x0113
WM_MOUSEMOVE = 0x0200
WM_LBUTTONDOWN = 0x0201
WM_LBUTTONUP = 0x0202
WM_RBUTTONDOWN = 0x0204
WM_RBUTTONUP = 0x0205
WM_MOUSEWHEEL = 0x020A
WM_USER = 0x0400
WM_KEYFIRST = 0x0100
WM_KEYLAST = 0x0109
WM_MOUSEFIRST = 0x0200
WM_MOUSELAST = 0x020E
# virtual keys; a letter or digit is its character code in C: 'A' is 0x41 (GetAsyncKeyState("A") here)
VK_LBUTTON = 0x01
VK_RBUTTON = 0x02
VK_CANCEL = 0x03
VK_MBUTTON = 0x04
VK_BACK = 0x08
VK_TAB = 0x09
VK_CLEAR = 0x0C
VK_RETURN = 0x0D
VK_SHIFT = 0x10
VK_CONTROL = 0x11
VK_MENU = 0x12
VK_PAUSE = 0x13
VK_CAPITAL = 0x14
VK_ESCAPE = 0x1B
VK_SPACE = 0x20
VK_PRIOR = 0x21
VK_NEXT = 0x22
VK_END = 0x23
VK_HOME = 0x24
VK_LEFT = 0x25
VK_UP = 0x26
VK_RIGHT = 0x27
VK_DOWN = 0x28
VK_SELECT = 0x29
VK_PRINT = 0x2A
VK_EXECUTE = 0x2B
VK_SNAPSHOT = 0x2C
VK_INSERT = 0x2D
VK_DELETE = 0x2E
VK_HELP = 0x2F
VK_LWIN = 0x5B
VK_RWIN = 0x5C
VK_APPS = 0x5D
VK_NUMPAD0 = 0x60
VK_NUMPAD1 = 0x61
VK_NUMPAD2 = 0x62
VK_NUMPAD3 = 0x63
VK_NUMPAD4 = 0x64
VK_NUMPAD5 = 0x65
VK_NUMPAD6 = 0x66
VK_NUMPAD7 = 0x67
VK_NUMPAD8 = 0x68
VK_NUMPAD9 = 0x69
VK_MULTIPLY = 0x6A
VK_ADD = 0x6B
VK_SEPARATOR = 0x6C
VK_SUBTRACT = 0x6D
VK_DECIMAL = 0x6E
VK_DIVIDE = 0x6F
VK_F1 = 0x70
VK_F2 = 0x71
VK_F3 = 0x72
VK_F4 = 0x73
VK_F5 = 0x74
VK_F6 = 0x75
VK_F7 = 0x76
VK_F8 = 0x77
VK_F9 = 0x78
VK_F10 = 0x79
VK_F11 = 0x7A
VK_F12 = 0x7B
VK_F13 = 0x7C
VK_F14 = 0x7D
VK_F15 = 0x7E
VK_F16 = 0x7F
VK_F17 = 0x80
VK_F18 = 0x81
VK_F19 = 0x82
VK_F20 = 0x83
VK_F21 = 0x84
VK_F22 = 0x85
VK_F23 = 0x86
VK_F24 = 0x87
VK_NUMLOCK = 0x90
VK_SCROLL = 0x91
VK_LSHIFT = 0xA0
VK_RSHIFT = 0xA1
VK_LCONTROL = 0xA2
VK_RCONTROL = 0xA3
VK_LMENU = 0xA4
VK_RMENU = 0xA5
VK_OEM_PLUS = 0xBB
VK_OEM_COMMA = 0xBC
VK_OEM_MINUS = 0xBD
VK_OEM_PERIOD = 0xBE
# class and window styles, ShowWindow, PeekMessage, resources, message boxes
CS_VREDRAW = 0x0001
CS_HREDRAW = 0x0002
CS_DBLCLKS = 0x0008
CS_OWNDC = 0x0020
CS_CLASSDC = 0x0040
WS_OVERLAPPED = 0x00000000
WS_POPUP = 0x80000000
WS_CHILD = 0x40000000
WS_VISIBLE = 0x10000000
WS_CAPTION = 0x00C00000
WS_SYSMENU = 0x00080000
WS_THICKFRAME = 0x00040000
WS_MINIMIZEBOX = 0x00020000
WS_MAXIMIZEBOX = 0x00010000
WS_OVERLAPPEDWINDOW = 0x00CF0000
WS_POPUPWINDOW = 0x80880000
WS_EX_TOPMOST = 0x00000008
SW_HIDE = 0
SW_SHOWNORMAL = 1
SW_NORMAL = 1
SW_SHOWMINIMIZED = 2
SW_SHOWMAXIMIZED = 3
SW_MAXIMIZE = 3
SW_SHOWNOACTIVATE = 4
SW_SHOW = 5
SW_MINIMIZE = 6
SW_SHOWDEFAULT = 10
PM_NOREMOVE = 0x0000
PM_REMOVE = 0x0001
PM_NOYIELD = 0x0002
IDC_ARROW = 32512
IDI_APPLICATION = 32512
WHITE_BRUSH = 0
LTGRAY_BRUSH = 1
GRAY_BRUSH = 2
DKGRAY_BRUSH = 3
BLACK_BRUSH = 4
MB_OK = 0x0000
MB_ICONERROR = 0x0010
MB_ICONEXCLAMATION = 0x0030
MB_ICONINFORMATION = 0x0040
IDOK = 1
CW_USEDEFAULT = -0x80000000  # ((int)0x80000000)

_CONSTANTS = [
    "WM_NULL", "WM_CREATE", "WM_DESTROY", "WM_MOVE", "WM_SIZE", "WM_ACTIVATE", "WM_SETFOCUS",
    "WM_KILLFOCUS", "WM_PAINT", "WM_CLOSE", "WM_QUIT", "WM_ERASEBKGND", "WM_SHOWWINDOW", "WM_NCCREATE",
    "WM_NCDESTROY", "WM_KEYDOWN", "WM_KEYUP", "WM_CHAR", "WM_SYSKEYDOWN", "WM_SYSKEYUP", "WM_TIMER",
    "WM_MOUSEMOVE", "WM_LBUTTONDOWN", "WM_LBUTTONUP", "WM_RBUTTONDOWN", "WM_RBUTTONUP", "WM_MOUSEWHEEL",
    "WM_USER", "WM_KEYFIRST", "WM_KEYLAST", "WM_MOUSEFIRST", "WM_MOUSELAST", "VK_LBUTTON", "VK_RBUTTON",
    "VK_CANCEL", "VK_MBUTTON", "VK_BACK", "VK_TAB", "VK_CLEAR", "VK_RETURN", "VK_SHIFT", "VK_CONTROL",
    "VK_MENU", "VK_PAUSE", "VK_CAPITAL", "VK_ESCAPE", "VK_SPACE", "VK_PRIOR", "VK_NEXT", "VK_END",
    "VK_HOME", "VK_LEFT", "VK_UP", "VK_RIGHT", "VK_DOWN", "VK_SELECT", "VK_PRINT", "VK_EXECUTE",
    "VK_SNAPSHOT", "VK_INSERT", "VK_DELETE", "VK_HELP", "VK_LWIN", "VK_RWIN", "VK_APPS", "VK_NUMPAD0",
    "VK_NUMPAD1", "VK_NUMPAD2", "VK_NUMPAD3", "VK_NUMPAD4", "VK_NUMPAD5", "VK_NUMPAD6", "VK_NUMPAD7",
    "VK_NUMPAD8", "VK_NUMPAD9", "VK_MULTIPLY", "VK_ADD", "VK_SEPARATOR", "VK_SUBTRACT", "VK_DECIMAL",
    "VK_DIVIDE", "VK_F1", "VK_F2", "VK_F3", "VK_F4", "VK_F5", "VK_F6", "VK_F7", "VK_F8", "VK_F9", "VK_F10",
    "VK_F11", "VK_F12", "VK_F13", "VK_F14", "VK_F15", "VK_F16", "VK_F17", "VK_F18", "VK_F19", "VK_F20",
    "VK_F21", "VK_F22", "VK_F23", "VK_F24", "VK_NUMLOCK", "VK_SCROLL", "VK_LSHIFT", "VK_RSHIFT",
    "VK_LCONTROL", "VK_RCONTROL", "VK_LMENU", "VK_RMENU", "VK_OEM_PLUS", "VK_OEM_COMMA", "VK_OEM_MINUS",
    "VK_OEM_PERIOD", "CS_VREDRAW", "CS_HREDRAW", "CS_DBLCLKS", "CS_OWNDC", "CS_CLASSDC", "WS_OVERLAPPED",
    "WS_POPUP", "WS_CHILD", "WS_VISIBLE", "WS_CAPTION", "WS_SYSMENU", "WS_THICKFRAME", "WS_MINIMIZEBOX",
    "WS_MAXIMIZEBOX", "WS_OVERLAPPEDWINDOW", "WS_POPUPWINDOW", "WS_EX_TOPMOST", "SW_HIDE", "SW_SHOWNORMAL",
    "SW_NORMAL", "SW_SHOWMINIMIZED", "SW_SHOWMAXIMIZED", "SW_MAXIMIZE", "SW_SHOWNOACTIVATE", "SW_SHOW",
    "SW_MINIMIZE", "SW_SHOWDEFAULT", "PM_NOREMOVE", "PM_REMOVE", "PM_NOYIELD", "IDC_ARROW",
    "IDI_APPLICATION", "WHITE_BRUSH", "LTGRAY_BRUSH", "GRAY_BRUSH", "DKGRAY_BRUSH", "BLACK_BRUSH", "MB_OK",
    "MB_ICONERROR", "MB_ICONEXCLAMATION", "MB_ICONINFORMATION", "IDOK", "CW_USEDEFAULT",
]


# --- structures ------------------------------------------------------------------------------------
@d3dstruct
class POINT(Struct):
    x: int = 0
    y: int = 0


@d3dstruct
class MSG(Struct):
    """MSG: ``msg = MSG()`` is ``MSG msg; ZeroMemory(&msg, sizeof(msg));``; PeekMessage and GetMessage
    fill it."""

    c_types: ClassVar[dict[str, Any]] = {"wParam": ctypes.c_uint64, "lParam": ctypes.c_int64}
    hwnd: Any = None
    message: int = 0
    wParam: int = 0
    lParam: int = 0
    time: int = 0
    pt: POINT = field(default_factory=POINT)


@d3dstruct
class WNDCLASSEX(Struct):
    """WNDCLASSEX, positional as the SDK's initialiser: ``WNDCLASSEX(sizeof(WNDCLASSEX), CS_CLASSDC, MsgProc,
    0, 0, GetModuleHandle(NULL), NULL, NULL, NULL, NULL, "D3D Tutorial", NULL)``."""

    cbSize: int = 0
    style: int = 0
    lpfnWndProc: Any = None
    cbClsExtra: int = 0
    cbWndExtra: int = 0
    hInstance: Any = None
    hIcon: Any = None
    hCursor: Any = None
    hbrBackground: Any = None
    lpszMenuName: Any = None
    lpszClassName: Any = None
    hIconSm: Any = None


@d3dstruct
class WNDCLASS(Struct):
    style: int = 0
    lpfnWndProc: Any = None
    cbClsExtra: int = 0
    cbWndExtra: int = 0
    hInstance: Any = None
    hIcon: Any = None
    hCursor: Any = None
    hbrBackground: Any = None
    lpszMenuName: Any = None
    lpszClassName: Any = None


class HWND(tuple):
    """A window handle. As a tuple it is the client size (width, height), which CreateDevice takes for a
    back buffer of width or height 0, as D3D9 takes the window's client area; it compares by identity."""

    handle: int
    class_name: str
    title: str
    style: int
    x: int
    y: int
    wndproc: Callable[..., Any]
    visible: bool
    invalid: bool
    destroyed: bool

    def __new__(cls, width: int, height: int) -> "HWND":
        return super().__new__(cls, (width, height))

    @property
    def width(self) -> int:
        return int(self[0])

    @property
    def height(self) -> int:
        return int(self[1])

    def __eq__(self, other: object) -> bool:
        return self is other

    def __ne__(self, other: object) -> bool:
        return self is not other

    def __hash__(self) -> int:
        return id(self)

    def __repr__(self) -> str:
        return f"HWND(0x{self.handle:08X}, {self.title!r}, {self.width}x{self.height})"


@dataclass(frozen=True)
class KeyPress:
    """A scripted key press: ``vk`` (a VK_* code, or a letter or digit as in C: ``"W"``) goes down at
    ``at_ms`` and up ``hold_ms`` later (one frame period when None)."""

    vk: int | str
    at_ms: float
    hold_ms: float | None = None


@dataclass
class _Posted:
    hwnd: Any
    message: int
    wParam: int = 0
    lParam: int = 0
    time: int = 0


class _FrameWatch:
    """A device observer: notes that the device drew or cleared since the message loop last looked."""

    def __init__(self, device: IDirect3DDevice9, window: HWND | None) -> None:
        self.device = weakref.ref(device)
        self.window = window
        self.dirty = False

    def on_draw(self, call: Any) -> None:
        self.dirty = True

    def on_clear(self, rects: Any, color: Any, z: Any) -> None:
        self.dirty = True


# --- the desktop -----------------------------------------------------------------------------------
class Desktop:
    """The windows, the message queue, the clock and the keyboard of one run (see the module docstring).

    ``frames`` / ``time_ms``: end the run (close the windows) after that many frames or that much time;
    ``fps``: the scripted clock's frames per second; ``start_ms``: timeGetTime() of the first frame;
    ``keys``: KeyPress events; ``display``: True shows windows (RuntimeError without a display), False never,
    None where a display exists; ``record``: keep every presented frame (PIL images) in ``frames``;
    ``scripted``: False for the real clock.
    """

    IDLE_PEEKS_LIMIT = 100_000  # peeks without a frame before the run is ended (a loop that never draws)
    PUMPS_AFTER_END_LIMIT = 1000  # loop calls after the run is over before it is called stuck

    def __init__(
        self,
        *,
        frames: int | None = None,
        time_ms: float | None = None,
        fps: float = 60.0,
        start_ms: float = 0.0,
        keys: Iterable[KeyPress] = (),
        display: bool | None = False,
        record: bool = False,
        scripted: bool = True,
    ) -> None:
        if frames is not None and frames < 1:
            raise ValueError(f"frames must be at least 1, not {frames}")
        if fps <= 0:
            raise ValueError(f"fps must be positive, not {fps}")
        self.frame_limit, self.time_limit_ms = frames, time_ms
        self.frame_ms = 1000.0 / fps
        self.scripted, self.record, self.display = scripted, record, display
        self.start_ms = float(start_ms)
        self._now = float(start_ms)
        self._t0 = time.monotonic()
        self.frames: list[Any] = []  # PIL images of the presented frames (record=True)
        self.frame_times_ms: list[float] = []  # the clock at each frame
        self.frame_count = 0
        self.shown = 0  # frames shown in a real window
        self._events: list[tuple[float, int, bool]] = []
        for key in keys:
            self.press(key.vk, key.at_ms, key.hold_ms)
        self._queue: deque[_Posted] = deque()
        self._quit: int | None = None
        self._classes: dict[str, Any] = {}
        self._windows: list[HWND] = []
        self._next_handle = 0x00010010
        self._down: set[int] = set()
        self._pressed: set[int] = set()  # went down since the last GetAsyncKeyState of the key
        self._watches: list[_FrameWatch] = []
        self._created: list[IDirect3DDevice9] | None = None
        self._stack = contextlib.ExitStack()
        self._screen: _Screen | None = None
        self._ending = 0  # 1: WM_CLOSE posted to end the run; 2: windows destroyed
        self._idle_peeks = 0
        self._pumps_over = 0

    # --- clock and keyboard ------------------------------------------------------------------------
    @property
    def now_ms(self) -> float:
        """The clock timeGetTime() reads, in milliseconds; settable on a scripted desktop."""
        return self._now if self.scripted else self.start_ms + 1000.0 * (time.monotonic() - self._t0)

    @now_ms.setter
    def now_ms(self, value: float) -> None:
        if not self.scripted:
            raise ValueError("the real clock cannot be set")
        self._now = float(value)

    def _ticks(self) -> int:
        return int(self.now_ms) & 0xFFFFFFFF

    def press(self, vk: int | str, at_ms: float, hold_ms: float | None = None) -> None:
        """Script a key press: down at ``at_ms``, up ``hold_ms`` later (one frame period when None)."""
        code = virtual_key(vk)
        up = round(at_ms + (self.frame_ms if hold_ms is None else hold_ms), 6)
        self._events += [(float(at_ms), code, True), (float(up), code, False)]
        self._events.sort(key=lambda event: event[0])

    def key_event(self, vk: int, down: bool, window: HWND | None = None) -> None:
        """A key goes down or up now: the key state changes and the window gets WM_KEYDOWN / WM_KEYUP."""
        target = window if window is not None else self._focus()
        if down:
            repeat = vk in self._down
            self._down.add(vk)
            self._pressed.add(vk)
            lparam = 0x40000001 if repeat else 0x00000001
        else:
            self._down.discard(vk)
            lparam = 0xC0000001
        if target is not None and vk not in (VK_LBUTTON, VK_RBUTTON):
            self.post(target, WM_KEYDOWN if down else WM_KEYUP, vk, lparam)

    def key_state(self, vk: int) -> int:
        """GetAsyncKeyState's SHORT: the top bit (0x8000, negative) while down, bit 0 if pressed since the
        last call."""
        state = (-0x8000 if vk in self._down else 0) | (1 if vk in self._pressed else 0)
        self._pressed.discard(vk)
        return state

    # --- windows -----------------------------------------------------------------------------------
    def register_class(self, wc: Any) -> int:
        name = wc.lpszClassName
        if not isinstance(name, str) or not name or name in self._classes or not callable(wc.lpfnWndProc):
            return 0
        self._classes[name] = wc
        return 0xC000 + len(self._classes)

    def unregister_class(self, name: str) -> bool:
        if name not in self._classes or any(w.class_name == name for w in self._windows):
            return False
        del self._classes[name]
        return True

    def create_window(
        self, class_name: str, title: str, style: int, x: int, y: int, width: int, height: int
    ) -> HWND | None:
        wc = self._classes.get(str(class_name))
        if wc is None:
            return None
        self._resolve_display()
        if width == CW_USEDEFAULT or height == CW_USEDEFAULT:
            width, height = DEFAULT_WINDOW_SIZE
        hwnd = HWND(int(width), int(height))
        hwnd.handle = self._next_handle
        self._next_handle += 0x10
        hwnd.class_name, hwnd.title, hwnd.style = str(class_name), str(title or ""), int(style)
        hwnd.x, hwnd.y = int(x), int(y)
        hwnd.wndproc = wc.lpfnWndProc
        hwnd.visible = hwnd.invalid = hwnd.destroyed = False
        self._windows.append(hwnd)
        self._watch_devices()
        if self.send(hwnd, WM_CREATE, 0, 0) == -1:
            self.destroy_window(hwnd)
            return None
        if style & WS_VISIBLE:
            self.show_window(hwnd, SW_SHOW)
        return hwnd

    def show_window(self, hwnd: HWND, command: int) -> bool:
        was = self._live(hwnd).visible
        hwnd.visible = command != SW_HIDE
        hwnd.invalid = hwnd.invalid or hwnd.visible
        if self._screen is not None and hwnd.visible:
            self._screen.show_window(hwnd, self)
        elif self._screen is not None:
            self._screen.hide(hwnd)
        return was

    def destroy_window(self, hwnd: HWND) -> bool:
        if hwnd.destroyed or hwnd not in self._windows:
            return False
        hwnd.visible = False
        if self._screen is not None:
            self._screen.close(hwnd)
        self.send(hwnd, WM_DESTROY, 0, 0)
        self.send(hwnd, WM_NCDESTROY, 0, 0)
        hwnd.destroyed = True
        self._windows.remove(hwnd)
        self._queue = deque(m for m in self._queue if m.hwnd is not hwnd)
        if not self._windows:
            self._stop_watching()
            if self._quit is None:
                self._quit = 0  # beyond Win32: a loop whose last window is gone ends
        return True

    @property
    def windows(self) -> list[HWND]:
        """The windows not yet destroyed."""
        return list(self._windows)

    # --- messages ----------------------------------------------------------------------------------
    def post(self, hwnd: HWND | None, message: int, wparam: int = 0, lparam: int = 0) -> bool:
        if hwnd is not None and (hwnd.destroyed or hwnd not in self._windows):
            return False
        self._queue.append(_Posted(hwnd, int(message), int(wparam), int(lparam), self._ticks()))
        return True

    def post_quit(self, code: int) -> None:
        self._quit = int(code)

    def send(self, hwnd: HWND, message: int, wparam: int = 0, lparam: int = 0) -> int:
        if hwnd.destroyed:
            return 0
        result = hwnd.wndproc(hwnd, message, wparam, lparam)
        return 0 if result is None else int(result)

    def peek(self, msg: MSG, hwnd: Any, low: int, high: int, remove: int) -> bool:
        self._pump()
        found = self._next(hwnd, low, high, bool(remove & PM_REMOVE))
        if found is None:
            self._idle()
            return False
        _fill(msg, found)
        return True

    def get(self, msg: MSG, hwnd: Any, low: int, high: int) -> int:
        while True:
            self._pump()
            found = self._next(hwnd, low, high, True)
            if found is not None:
                _fill(msg, found)
                return 0 if found.message == WM_QUIT else 1
            self._wait()

    def translate(self, msg: MSG) -> bool:
        char = _character(msg.wParam, VK_SHIFT in self._down) if msg.message == WM_KEYDOWN else None
        if char is None or msg.hwnd is None:
            return False
        self._queue.appendleft(_Posted(msg.hwnd, WM_CHAR, char, msg.lParam, msg.time))
        return True

    def dispatch(self, msg: MSG) -> int:
        hwnd = msg.hwnd
        if not isinstance(hwnd, HWND) or hwnd.destroyed:
            return 0
        return self.send(hwnd, msg.message, msg.wParam, msg.lParam)

    # --- the loop's work between messages -----------------------------------------------------------
    def _pump(self) -> None:
        self._watch_devices()
        self._take_frame()
        if self._screen is not None:
            self._screen.update()
        while self._events and self._events[0][0] <= self.now_ms:
            _, vk, down = self._events.pop(0)
            self.key_event(vk, down)
        self._check_limits()

    def _take_frame(self) -> None:
        drawn = [w for w in self._watches if w.dirty]
        if not drawn:
            return
        for watch in drawn:
            watch.dirty = False
        self.frame_count += 1
        self._idle_peeks = 0
        self.frame_times_ms.append(self.now_ms)
        for watch in drawn[:1]:
            device, window = watch.device(), watch.window
            on_screen = self._screen is not None and window is not None and window.visible
            if device is None or not (self.record or on_screen):
                continue
            image = _back_buffer_image(device)
            if image is not None and self.record:
                self.frames.append(image)
            if image is not None and on_screen and self._screen is not None and window is not None:
                self._screen.show_frame(window, image)
                self.shown += 1
        if self.scripted:
            self._now = round(self._now + self.frame_ms, 6)  # no drift: three 60 fps frames make 50 ms

    def _check_limits(self) -> None:
        over = (self.frame_limit is not None and self.frame_count >= self.frame_limit) or (
            self.time_limit_ms is not None and self.now_ms - self.start_ms >= self.time_limit_ms
        )
        if over:
            self._pumps_over += 1
            if self._pumps_over > self.PUMPS_AFTER_END_LIMIT:
                raise RuntimeError(
                    f"the message loop did not end {self.PUMPS_AFTER_END_LIMIT} messages after its run was "
                    "over: does it wait for WM_QUIT with a window filter (WM_QUIT has no window), or ignore "
                    "WM_DESTROY without PostQuitMessage?"
                )
            self.end_run()

    def end_run(self) -> None:
        """Close the windows as a user would (WM_CLOSE); once that was handled and windows remain, destroy
        them; with no window left, post WM_QUIT."""
        if self._quit is not None or any(m.message == WM_CLOSE for m in self._queue):
            return
        if not self._windows:
            self._quit = 0
        elif self._ending == 0:
            self._ending = 1
            for hwnd in list(self._windows):
                self.post(hwnd, WM_CLOSE)
        else:
            self._ending = 2
            for hwnd in list(self._windows):
                self.destroy_window(hwnd)

    def _idle(self) -> None:
        self._idle_peeks += 1
        if self._idle_peeks > 1 and self.scripted:
            self._now = round(self._now + 1.0, 6)  # a peek after no frame lets a millisecond pass
        if self._idle_peeks > self.IDLE_PEEKS_LIMIT:
            warnings.warn("the message loop drew nothing for 100000 peeks: ending the run", RuntimeWarning,
                          stacklevel=3)  # fmt: skip
            self.end_run()
            self._idle_peeks = 0

    def _wait(self) -> None:
        """GetMessage found nothing: wait for the screen, the next scripted event or the end of the run."""
        if self._screen is not None and not self.scripted:
            time.sleep(0.005)
            return
        upcoming = [at for at, _, _ in self._events]
        if self.time_limit_ms is not None:
            upcoming.append(self.start_ms + self.time_limit_ms)
        if upcoming and self.scripted:
            self._now = max(self._now, min(upcoming))
        elif upcoming and min(upcoming) > self.now_ms:
            time.sleep(min(0.005, (min(upcoming) - self.now_ms) / 1000.0))
        else:
            self.end_run()  # nothing more can happen

    def _next(self, hwnd: Any, low: int, high: int, remove: bool) -> _Posted | None:
        if not isinstance(hwnd, HWND) and hwnd is not None and hwnd == 0:
            hwnd = None  # the C NULL written as 0: PeekMessage(&msg, 0, 0, 0, PM_REMOVE)

        def wanted(m: _Posted) -> bool:
            if hwnd is not None and not (m.hwnd is None if hwnd == -1 else m.hwnd is hwnd):
                return False
            return (low == 0 and high == 0) or low <= m.message <= high

        for m in self._queue:
            if wanted(m):
                if remove:
                    self._queue.remove(m)
                return m
        # Win32: WM_QUIT comes after the posted messages, whatever the range filter, to a loop asking for
        # any window (NULL) or for thread messages (-1), never to a window filter (GetMessage and PeekMessage
        # reference pages); WM_PAINT only when nothing else is there.
        if self._quit is not None and (hwnd is None or hwnd == -1):
            quit_message = _Posted(None, WM_QUIT, self._quit, 0, self._ticks())
            if remove:
                self._quit = None
            return quit_message
        for window in self._windows:
            if window.visible and window.invalid and wanted(_Posted(window, WM_PAINT)):
                return _Posted(window, WM_PAINT, 0, 0, self._ticks())
        return None

    def _focus(self) -> HWND | None:
        visible = [w for w in self._windows if w.visible]
        return (visible or self._windows or [None])[-1]

    def _live(self, hwnd: Any) -> HWND:
        if not isinstance(hwnd, HWND) or hwnd.destroyed:
            raise ValueError(f"{hwnd!r} is not a window")
        return hwnd

    # --- devices and the screen ---------------------------------------------------------------------
    def _watch_devices(self) -> None:
        """Watch the devices created since the last look, each showing in the newest window (devices are
        looked for only while a window exists)."""
        if self._created is None:
            if not self._windows:
                return
            self._created = self._stack.enter_context(devices_created())
        for device in self._created:
            watch = _FrameWatch(device, self._windows[-1] if self._windows else None)
            device.emu.observers.append(watch)
            self._watches.append(watch)
        self._created.clear()
        self._watches = [w for w in self._watches if (d := w.device()) is not None and not d.is_released]

    def _stop_watching(self, adopt: bool = True) -> None:
        if adopt:
            self._watch_devices()  # devices made since the last look still show their last frames
        self._stack.close()
        self._stack = contextlib.ExitStack()
        self._created = None

    def _resolve_display(self) -> None:
        if self.display is None:
            self.display = display_available()
            if not self.display and not self.scripted and self.frame_limit is None:
                self.frame_limit = DEFAULT_HEADLESS_FRAMES
                warnings.warn(
                    f"no display: the message loop runs headless for {DEFAULT_HEADLESS_FRAMES} frames "
                    "(d3d9emu.win32.simulate sets the frames, the clock and the keys)",
                    RuntimeWarning,
                    stacklevel=_outside_package(),
                )
        if self.display and self._screen is None:
            if not display_available():
                raise RuntimeError("no display to show a window on (DISPLAY unset, or tkinter cannot open)")
            self._screen = _Screen()

    def close(self) -> None:
        """End this desktop: its windows go without messages, its devices are no longer watched."""
        for hwnd in list(self._windows):
            hwnd.destroyed = True
            if self._screen is not None:
                self._screen.close(hwnd)
        self._windows.clear()
        for watch in self._watches:
            device = watch.device()
            if device is not None and watch in device.emu.observers:
                device.emu.observers.remove(watch)  # type: ignore[arg-type]
        self._watches.clear()
        self._stop_watching(adopt=False)

    def tk_window(self, hwnd: HWND) -> Any:
        """The Tk toplevel showing ``hwnd`` (None when it is not on a screen), for tests and tools."""
        return None if self._screen is None else self._screen.toplevel(hwnd)

    def __enter__(self) -> "Desktop":
        if self.display:
            self._resolve_display()  # fail here, not at CreateWindow, where there is no display
        _desktops.append(self)
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
        if self in _desktops:
            _desktops.remove(self)


_desktops: list[Desktop] = []
_process_desktop: list[Desktop] = []


def simulate(
    frames: int | None = None,
    time_ms: float | None = None,
    *,
    fps: float = 60.0,
    start_ms: float = 0.0,
    keys: Iterable[KeyPress] = (),
    display: bool | None = False,
    record: bool = False,
) -> Desktop:
    """A scripted desktop for a ``with`` block: headless unless ``display`` (see Desktop)."""
    return Desktop(frames=frames, time_ms=time_ms, fps=fps, start_ms=start_ms, keys=keys, display=display,
                   record=record)  # fmt: skip


def desktop() -> Desktop:
    """The desktop Win32 calls act on: the innermost ``simulate()`` block's, else the process's own (a real
    clock; windows on screen where a display exists)."""
    if _desktops:
        return _desktops[-1]
    if not _process_desktop:
        _process_desktop.append(Desktop(display=None, scripted=False))
    return _process_desktop[0]


# --- the screen: tkinter ---------------------------------------------------------------------------
_tk: list[Any] = []  # the process's one Tk root, made on first need


def _tk_root() -> Any:
    if not _tk:
        import tkinter  # standard library, but not on every Python: loaded only for a real window

        root = tkinter.Tk()
        root.withdraw()
        _tk.append(root)
    return _tk[0]


def display_available() -> bool:
    """Whether a real window can be opened here (a display, tkinter and Pillow's ImageTk)."""
    if sys.platform not in ("win32", "darwin") and not (
        os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")
    ):
        return False
    try:
        _tk_root()
        from PIL import ImageTk  # noqa: F401
    except Exception:  # no tkinter, no Tk display connection, Pillow without Tk support
        return False
    return True


_TK_KEYS = {
    "Escape": VK_ESCAPE, "Return": VK_RETURN, "KP_Enter": VK_RETURN, "space": VK_SPACE, "BackSpace": VK_BACK,
    "Tab": VK_TAB, "Left": VK_LEFT, "Right": VK_RIGHT, "Up": VK_UP, "Down": VK_DOWN, "Prior": VK_PRIOR,
    "Next": VK_NEXT, "Home": VK_HOME, "End": VK_END, "Insert": VK_INSERT, "Delete": VK_DELETE,
    "Shift_L": VK_SHIFT, "Shift_R": VK_SHIFT, "Control_L": VK_CONTROL, "Control_R": VK_CONTROL,
    "Alt_L": VK_MENU, "Alt_R": VK_MENU, "plus": VK_ADD, "minus": VK_SUBTRACT, "KP_Add": VK_ADD,
    "KP_Subtract": VK_SUBTRACT,
}  # fmt: skip


def tk_virtual_key(keysym: str) -> int | None:
    """The VK code of a Tk key name (None for keys without one here)."""
    if keysym in _TK_KEYS:
        return _TK_KEYS[keysym]
    if len(keysym) == 1 and keysym.isascii() and keysym.isalnum():
        return ord(keysym.upper())
    if keysym.startswith("F") and keysym[1:].isdigit() and 1 <= int(keysym[1:]) <= 24:
        return VK_F1 + int(keysym[1:]) - 1
    return None


class _Screen:
    """Real windows: a Tk toplevel per shown window, each presented frame drawn as a PhotoImage."""

    def __init__(self) -> None:
        import tkinter

        from PIL import ImageTk

        self._tkinter, self._imagetk = tkinter, ImageTk
        self.root = _tk_root()
        self._tops: dict[HWND, Any] = {}

    def show_window(self, hwnd: HWND, desktop: Desktop) -> None:
        if hwnd in self._tops:
            self._tops[hwnd].deiconify()
            return
        top = self._tkinter.Toplevel(self.root)
        top.title(hwnd.title)
        place = "" if CW_USEDEFAULT in (hwnd.x, hwnd.y) else f"+{max(hwnd.x, 0)}+{max(hwnd.y, 0)}"
        top.geometry(f"{hwnd.width}x{hwnd.height}{place}")
        top.resizable(False, False)
        label = self._tkinter.Label(top, bd=0, highlightthickness=0, background="black")
        label.pack(fill="both", expand=True)
        top.label = label
        top.protocol("WM_DELETE_WINDOW", lambda: desktop.post(hwnd, WM_CLOSE))

        def key(event: Any, down: bool) -> None:
            vk = tk_virtual_key(event.keysym)
            if vk is not None:
                desktop.key_event(vk, down, hwnd)

        def mouse(message: int, button: int | None, down: bool) -> Callable[[Any], None]:
            def handler(event: Any) -> None:
                if button is not None:
                    desktop.key_event(button, down, hwnd)
                desktop.post(hwnd, message, 0, (int(event.y) & 0xFFFF) << 16 | (int(event.x) & 0xFFFF))

            return handler

        top.bind("<KeyPress>", lambda event: key(event, True))
        top.bind("<KeyRelease>", lambda event: key(event, False))
        top.bind("<Motion>", mouse(WM_MOUSEMOVE, None, False))
        top.bind("<ButtonPress-1>", mouse(WM_LBUTTONDOWN, VK_LBUTTON, True))
        top.bind("<ButtonRelease-1>", mouse(WM_LBUTTONUP, VK_LBUTTON, False))
        top.bind("<ButtonPress-3>", mouse(WM_RBUTTONDOWN, VK_RBUTTON, True))
        top.bind("<ButtonRelease-3>", mouse(WM_RBUTTONUP, VK_RBUTTON, False))
        top.focus_force()
        self._tops[hwnd] = top
        self.update()

    def show_frame(self, hwnd: HWND, image: Any) -> None:
        top = self._tops.get(hwnd)
        if top is None:
            return
        photo = self._imagetk.PhotoImage(image.convert("RGB"), master=top)
        top.label.configure(image=photo)
        top.label.image = photo  # Tk keeps no reference of its own
        self.update()

    def toplevel(self, hwnd: HWND) -> Any:
        return self._tops.get(hwnd)

    def title(self, hwnd: HWND) -> None:
        if hwnd in self._tops:
            self._tops[hwnd].title(hwnd.title)

    def hide(self, hwnd: HWND) -> None:
        if hwnd in self._tops:
            self._tops[hwnd].withdraw()

    def close(self, hwnd: HWND) -> None:
        top = self._tops.pop(hwnd, None)
        if top is not None:
            top.destroy()
            self.update()

    def update(self) -> None:
        with contextlib.suppress(self._tkinter.TclError):
            self.root.update()


def _outside_package() -> int:
    """The warnings stacklevel of the first caller outside d3d9emu (a port's CreateWindow line)."""
    level, frame = 1, sys._getframe(1)
    while frame.f_back is not None and frame.f_globals.get("__name__", "").startswith("d3d9emu"):
        level, frame = level + 1, frame.f_back
    return level


def _back_buffer_image(device: IDirect3DDevice9) -> Any:
    try:
        surface = device.GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO)
        image = surface.to_image()
        surface.Release()
        return image
    except D3DError:
        return None


def _fill(msg: MSG, posted: _Posted) -> None:
    if not isinstance(msg, MSG):
        raise TypeError(f"lpMsg must be a MSG, got {type(msg).__name__}")
    msg.hwnd, msg.message, msg.wParam, msg.lParam, msg.time = (
        posted.hwnd, int(posted.message), posted.wParam, posted.lParam, posted.time & 0xFFFFFFFF)  # fmt: skip


def _character(vk: int, shift: bool) -> int | None:
    """The WM_CHAR code TranslateMessage makes of a key (None for keys that type nothing)."""
    if 0x41 <= vk <= 0x5A:
        return vk if shift else vk + 0x20
    if 0x30 <= vk <= 0x39 or vk in (0x08, 0x09, 0x0D, 0x1B, 0x20):
        return vk
    return None


def virtual_key(vk: int | str) -> int:
    """A VK code; a one-character string is its code as C's character literal: "W" is 0x57, "1" is 0x31."""
    if isinstance(vk, str):
        if len(vk) != 1:
            raise ValueError(f"a key is a VK_* code or one character, not {vk!r}")
        return ord(vk.upper())
    return int(vk)


# --- winuser.h, mmsystem.h functions --------------------------------------------------------------
def RegisterClassEx(lpwcx: WNDCLASSEX) -> int:
    """ATOM RegisterClassEx(const WNDCLASSEX *lpwcx): 0 when cbSize is not sizeof(WNDCLASSEX), the class
    exists or there is no window procedure."""
    if not isinstance(lpwcx, WNDCLASSEX) or lpwcx.cbSize != sizeof(WNDCLASSEX):
        return 0
    return desktop().register_class(lpwcx)


def RegisterClass(lpWndClass: WNDCLASS) -> int:
    """ATOM RegisterClass(const WNDCLASS *lpWndClass)"""
    return desktop().register_class(lpWndClass) if isinstance(lpWndClass, WNDCLASS) else 0


def UnregisterClass(lpClassName: str, hInstance: Any) -> int:
    """BOOL UnregisterClass(LPCTSTR lpClassName, HINSTANCE hInstance)"""
    return int(desktop().unregister_class(str(lpClassName)))


def CreateWindowEx(
    dwExStyle: int,
    lpClassName: str,
    lpWindowName: str,
    dwStyle: int,
    x: int,
    y: int,
    nWidth: int,
    nHeight: int,
    hWndParent: Any = None,
    hMenu: Any = None,
    hInstance: Any = None,
    lpParam: Any = None,
) -> HWND | None:
    """HWND CreateWindowEx(...): NULL (None) when the class is not registered or WM_CREATE returns -1."""
    return desktop().create_window(lpClassName, lpWindowName, int(dwStyle), x, y, nWidth, nHeight)


def CreateWindow(
    lpClassName: str,
    lpWindowName: str,
    dwStyle: int,
    x: int,
    y: int,
    nWidth: int,
    nHeight: int,
    hWndParent: Any = None,
    hMenu: Any = None,
    hInstance: Any = None,
    lpParam: Any = None,
) -> HWND | None:
    """HWND CreateWindow(LPCTSTR lpClassName, LPCTSTR lpWindowName, DWORD dwStyle, int x, int y, int nWidth,
    int nHeight, HWND hWndParent, HMENU hMenu, HINSTANCE hInstance, LPVOID lpParam)"""
    return CreateWindowEx(0, lpClassName, lpWindowName, dwStyle, x, y, nWidth, nHeight, hWndParent, hMenu,
                          hInstance, lpParam)  # fmt: skip


def DestroyWindow(hWnd: HWND) -> int:
    """BOOL DestroyWindow(HWND hWnd): sends WM_DESTROY, then WM_NCDESTROY."""
    return int(desktop().destroy_window(hWnd))


def ShowWindow(hWnd: HWND, nCmdShow: int) -> int:
    """BOOL ShowWindow(HWND hWnd, int nCmdShow): whether the window was visible before."""
    return int(desktop().show_window(hWnd, int(nCmdShow)))


def UpdateWindow(hWnd: HWND) -> int:
    """BOOL UpdateWindow(HWND hWnd): sends WM_PAINT now if the window is visible and needs painting."""
    d = desktop()
    d._watch_devices()
    if d._live(hWnd).visible and hWnd.invalid:
        d.send(hWnd, WM_PAINT, 0, 0)
    return 1


def InvalidateRect(hWnd: HWND, lpRect: Any = None, bErase: int = 1) -> int:
    """BOOL InvalidateRect(HWND hWnd, const RECT *lpRect, BOOL bErase): the whole window needs painting."""
    desktop()._live(hWnd).invalid = True
    return 1


def ValidateRect(hWnd: HWND, lpRect: Any = None) -> int:
    """BOOL ValidateRect(HWND hWnd, const RECT *lpRect): the window is painted (no WM_PAINT until invalid)."""
    desktop()._live(hWnd).invalid = False
    return 1


def GetClientRect(hWnd: HWND, lpRect: RECT) -> int:
    """BOOL GetClientRect(HWND hWnd, LPRECT lpRect): (0, 0, width, height)."""
    window = desktop()._live(hWnd)
    lpRect.left, lpRect.top, lpRect.right, lpRect.bottom = 0, 0, window.width, window.height
    return 1


def SetWindowText(hWnd: HWND, lpString: str) -> int:
    """BOOL SetWindowText(HWND hWnd, LPCTSTR lpString)"""
    d = desktop()
    d._live(hWnd).title = str(lpString)
    if d._screen is not None:
        d._screen.title(hWnd)
    return 1


def PeekMessage(lpMsg: MSG, hWnd: Any, wMsgFilterMin: int, wMsgFilterMax: int, wRemoveMsg: int) -> int:
    """BOOL PeekMessage(LPMSG lpMsg, HWND hWnd, UINT wMsgFilterMin, UINT wMsgFilterMax, UINT wRemoveMsg):
    fills ``lpMsg`` and returns TRUE, or FALSE when no message waits (the loop then renders)."""
    return int(desktop().peek(lpMsg, hWnd, int(wMsgFilterMin), int(wMsgFilterMax), int(wRemoveMsg)))


def GetMessage(lpMsg: MSG, hWnd: Any, wMsgFilterMin: int, wMsgFilterMax: int) -> int:
    """BOOL GetMessage(LPMSG lpMsg, HWND hWnd, UINT wMsgFilterMin, UINT wMsgFilterMax): waits for a message;
    0 for WM_QUIT."""
    return desktop().get(lpMsg, hWnd, int(wMsgFilterMin), int(wMsgFilterMax))


def TranslateMessage(lpMsg: MSG) -> int:
    """BOOL TranslateMessage(const MSG *lpMsg): posts WM_CHAR for a WM_KEYDOWN of a key that types."""
    return int(desktop().translate(lpMsg))


def DispatchMessage(lpMsg: MSG) -> int:
    """LRESULT DispatchMessage(const MSG *lpMsg): calls the window's procedure."""
    return desktop().dispatch(lpMsg)


def SendMessage(hWnd: HWND, Msg: int, wParam: int = 0, lParam: int = 0) -> int:
    """LRESULT SendMessage(HWND hWnd, UINT Msg, WPARAM wParam, LPARAM lParam)"""
    return desktop().send(hWnd, int(Msg), int(wParam), int(lParam))


def PostMessage(hWnd: HWND | None, Msg: int, wParam: int = 0, lParam: int = 0) -> int:
    """BOOL PostMessage(HWND hWnd, UINT Msg, WPARAM wParam, LPARAM lParam)"""
    return int(desktop().post(hWnd, int(Msg), int(wParam), int(lParam)))


def PostQuitMessage(nExitCode: int) -> None:
    """void PostQuitMessage(int nExitCode): the loop gets WM_QUIT (wParam nExitCode) once the queue is
    empty."""
    desktop().post_quit(nExitCode)


def DefWindowProc(hWnd: HWND, Msg: int, wParam: int, lParam: int) -> int:
    """LRESULT DefWindowProc(HWND hWnd, UINT Msg, WPARAM wParam, LPARAM lParam): WM_CLOSE destroys the
    window, WM_PAINT validates it; beyond Win32, WM_KEYDOWN of VK_ESCAPE closes it (posts WM_CLOSE)."""
    if Msg == WM_CLOSE:
        DestroyWindow(hWnd)
    elif Msg == WM_PAINT:
        ValidateRect(hWnd, None)
    elif Msg == WM_KEYDOWN and wParam == VK_ESCAPE:
        PostMessage(hWnd, WM_CLOSE, 0, 0)
    return 0


def GetModuleHandle(lpModuleName: Any = None) -> int:
    """HMODULE GetModuleHandle(LPCTSTR lpModuleName): the program's instance handle."""
    return 0x00400000


def LoadCursor(hInstance: Any, lpCursorName: Any) -> int:
    """HCURSOR LoadCursor(HINSTANCE hInstance, LPCTSTR lpCursorName)"""
    return 0x00010003


def LoadIcon(hInstance: Any, lpIconName: Any) -> int:
    """HICON LoadIcon(HINSTANCE hInstance, LPCTSTR lpIconName)"""
    return 0x00010005


def GetStockObject(i: int) -> int:
    """HGDIOBJ GetStockObject(int i)"""
    return 0x01900010 + int(i)


def MessageBox(hWnd: Any, lpText: str, lpCaption: str | None = None, uType: int = 0) -> int:
    """int MessageBox(HWND hWnd, LPCTSTR lpText, LPCTSTR lpCaption, UINT uType): written to stderr; IDOK."""
    print(f"{lpCaption or 'Error'}: {lpText}", file=sys.stderr)
    return IDOK


def timeGetTime() -> int:
    """DWORD timeGetTime(): milliseconds on the desktop's clock (scripted in simulate())."""
    return int(desktop().now_ms) & 0xFFFFFFFF


def GetTickCount() -> int:
    """DWORD GetTickCount(): as timeGetTime()."""
    return timeGetTime()


def Sleep(dwMilliseconds: int) -> None:
    """void Sleep(DWORD dwMilliseconds): the scripted clock moves on; the real one is waited for."""
    d = desktop()
    if d.scripted:
        d.now_ms += dwMilliseconds
    else:
        time.sleep(dwMilliseconds / 1000.0)


def GetAsyncKeyState(vKey: int | str) -> int:
    """SHORT GetAsyncKeyState(int vKey): negative (0x8000 set) while the key is down; bit 0 when it was
    pressed since the last call. ``GetAsyncKeyState(VK_UP) & 0x8000`` and ``GetAsyncKeyState('W')`` port."""
    return desktop().key_state(virtual_key(vKey))


def GetKeyState(nVirtKey: int | str) -> int:
    """SHORT GetKeyState(int nVirtKey): negative while the key is down."""
    return -0x8000 if virtual_key(nVirtKey) in desktop()._down else 0


def UNREFERENCED_PARAMETER(P: Any) -> None:
    """The macro that silences a compiler warning: nothing to do."""


def LOWORD(value: int) -> int:
    return int(value) & 0xFFFF


def HIWORD(value: int) -> int:
    return (int(value) >> 16) & 0xFFFF


# --- the C runtime: sizeof, ZeroMemory, memcpy, rand ------------------------------------------------
RAND_MAX = 0x7FFF
_rand_state = [1]  # srand(1) until the program seeds it


def srand(seed: int) -> None:
    """void srand(unsigned int seed)"""
    _rand_state[0] = int(seed) & 0xFFFFFFFF


def rand() -> int:
    """int rand(): Visual C++'s sequence (seed * 214013 + 2531011, bits 16..30), so a program's random
    numbers are those it draws on Windows."""
    _rand_state[0] = (_rand_state[0] * 214013 + 2531011) & 0xFFFFFFFF
    return (_rand_state[0] >> 16) & RAND_MAX


_C_MIRRORS: dict[type, type] = {}


def _c_mirror(cls: type[Struct]) -> type:
    """A ctypes structure with the C layout of a struct: its float fields FLOAT, its integer fields 32-bit
    (DWORD, UINT, enums), nested structs inline, other fields (pointers, handles) 64-bit; ``c_types``
    names the fields of another C type (WPARAM)."""
    mirror = _C_MIRRORS.get(cls)
    if mirror is None:
        wide = getattr(cls, "c_types", {})
        fields: list[tuple[str, Any]] = []
        for name in cls.field_names:
            if name in wide:
                ctype = wide[name]
            elif name in cls.struct_fields:
                ctype = _c_mirror(cls.struct_fields[name])
            elif name in cls.float_fields:
                ctype = ctypes.c_float
            elif name in cls.int_fields:
                ctype = ctypes.c_uint32
            else:
                ctype = ctypes.c_uint64
            fields.append((name, ctype))
        mirror = type(f"C_{cls.__name__}", (ctypes.Structure,), {"_fields_": fields})
        _C_MIRRORS[cls] = mirror
    return mirror


def sizeof(x: Any) -> int:
    """C's sizeof, in bytes, as a 64-bit Windows build has it: of a struct or its type (D3DLIGHT9 104,
    D3DMATERIAL9 68, D3DXMATRIX 64, MSG 48, WNDCLASSEX 80), a numpy array (all its bytes), a numpy dtype
    or scalar type (one element: ``sizeof(CUSTOMVERTEX)``), a ctypes type or object, a bytes-like object;
    ``float`` and ``int`` are C's (4)."""
    if x is float or x is int:
        return 4
    if isinstance(x, np.ndarray):
        return int(x.nbytes)
    if isinstance(x, np.dtype):
        return int(x.itemsize)
    if isinstance(x, type) and issubclass(x, np.generic):
        return int(np.dtype(x).itemsize)
    if isinstance(x, np.generic):
        return int(x.nbytes)
    struct = x if isinstance(x, type) else type(x)
    if issubclass(struct, Struct):
        return ctypes.sizeof(_c_mirror(struct))
    with contextlib.suppress(TypeError):
        return ctypes.sizeof(x)  # a ctypes type or object
    if not isinstance(x, str):
        with contextlib.suppress(TypeError):
            return memoryview(x).nbytes
    raise TypeError(
        f"sizeof: a {type(x).__name__} has no C size (make the data a numpy array of your vertex dtype)"
    )


def _memory(obj: Any, what: str, writable: bool) -> np.ndarray:
    """The bytes of ``obj`` as a flat uint8 array over its memory (not a copy)."""
    if isinstance(obj, np.ndarray):
        if not obj.flags.c_contiguous:
            raise ValueError(f"{what} is not contiguous memory")
        data = np.asarray(obj).reshape(-1).view(np.uint8)
    else:
        try:
            data = np.frombuffer(memoryview(obj).cast("B"), dtype=np.uint8)
        except TypeError:
            raise TypeError(f"{what} is not memory (a numpy array, ctypes object or bytes-like)") from None
    if writable and not data.flags.writeable:
        raise TypeError(f"{what} is read-only")
    return data


def memcpy(dest: Any, src: Any, count: int) -> Any:
    """void *memcpy(void *dest, const void *src, size_t count): copies ``count`` bytes, whatever the types
    (a locked vertex buffer, numpy arrays of any dtype, ctypes objects, bytes); returns ``dest``."""
    target, source = _memory(dest, "dest", True), _memory(src, "src", False)
    count = int(count)
    if not 0 <= count <= min(target.size, source.size):
        raise ValueError(f"memcpy of {count} bytes: dest holds {target.size}, src {source.size}")
    target[:count] = source[:count]
    return dest


def ZeroMemory(Destination: Any, Length: int) -> None:
    """void ZeroMemory(PVOID Destination, SIZE_T Length): a struct gets every field zero (Length must be its
    sizeof), memory gets its first Length bytes zero."""
    if isinstance(Destination, Struct):
        if int(Length) != sizeof(Destination):
            raise ValueError(
                f"ZeroMemory of {Length} bytes on a {type(Destination).__name__} of {sizeof(Destination)}"
            )
        Destination.__dict__.update(type(Destination)().__dict__)
        return
    data = _memory(Destination, "Destination", True)
    if not 0 <= int(Length) <= data.size:
        raise ValueError(f"ZeroMemory of {Length} bytes on memory of {data.size}")
    data[: int(Length)] = 0


__all__ = [
    *_CONSTANTS,
    "NULL",
    "HWND", "MSG", "POINT", "WNDCLASS", "WNDCLASSEX",
    "CreateWindow", "CreateWindowEx", "DefWindowProc", "DestroyWindow", "DispatchMessage", "GetAsyncKeyState",
    "GetClientRect", "GetKeyState", "GetMessage", "GetModuleHandle", "GetStockObject", "GetTickCount",
    "HIWORD", "InvalidateRect", "LOWORD", "LoadCursor", "LoadIcon", "MessageBox", "PeekMessage",
    "PostMessage", "PostQuitMessage", "RegisterClass", "RegisterClassEx", "SendMessage", "SetWindowText",
    "ShowWindow", "Sleep", "TranslateMessage", "UNREFERENCED_PARAMETER", "UnregisterClass", "UpdateWindow",
    "ValidateRect", "ZeroMemory", "memcpy", "sizeof", "timeGetTime", "RAND_MAX", "rand", "srand",
]  # fmt: skip
