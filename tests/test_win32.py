"""d3d9emu.win32: the message loop on a scripted desktop (headless), and in a real window under X when one
can be opened (DISPLAY, or an Xvfb this test starts; skipped otherwise). Written as a port is written:
``from d3d9emu import *``.
"""
# ruff: noqa: F405

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import textwrap
from collections.abc import Callable, Iterator
from pathlib import Path

import numpy as np
import pytest

from d3d9emu import *  # noqa: F403
from d3d9emu import win32
from d3d9emu.win32 import KeyPress

ROOT = Path(__file__).resolve().parent.parent


class Program:
    """A minimal SDK-style program: a window class, a window, a device sized by the window, and a loop."""

    def __init__(self, handler: Callable[[HWND, int, int, int], int | None] | None = None) -> None:
        self.handler = handler
        self.renders: list[int] = []  # timeGetTime() at each Render
        self.keys: list[tuple[int, int]] = []  # (GetAsyncKeyState(VK_LEFT), GetAsyncKeyState("A")) per Render
        self.messages: list[tuple[int, int]] = []  # (message, wParam) the window procedure got
        self.device: IDirect3DDevice9 | None = None

    def MsgProc(self, hWnd: HWND, msg: int, wParam: int, lParam: int) -> int:
        self.messages.append((msg, wParam))
        if self.handler is not None:
            result = self.handler(hWnd, msg, wParam, lParam)
            if result is not None:
                return result
        if msg == WM_DESTROY:
            if self.device is not None:
                self.device.Release()
            PostQuitMessage(7)
            return 0
        return DefWindowProc(hWnd, msg, wParam, lParam)

    def window(self, width: int = 32, height: int = 24) -> HWND:
        wc = WNDCLASSEX(sizeof(WNDCLASSEX), CS_CLASSDC, self.MsgProc, 0, 0, GetModuleHandle(NULL), NULL, NULL,
                        NULL, NULL, "Test", NULL)  # fmt: skip
        assert RegisterClassEx(wc) != 0
        hWnd = CreateWindow("Test", "Test window", WS_OVERLAPPEDWINDOW, 100, 100, width, height, NULL, NULL,
                            wc.hInstance, NULL)  # fmt: skip
        assert hWnd is not None
        pp = D3DPRESENT_PARAMETERS(Windowed=TRUE, SwapEffect=D3DSWAPEFFECT_DISCARD)
        self.device = Direct3DCreate9(D3D_SDK_VERSION).CreateDevice(
            D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, hWnd, D3DCREATE_SOFTWARE_VERTEXPROCESSING, pp
        )
        ShowWindow(hWnd, SW_SHOWDEFAULT)
        UpdateWindow(hWnd)
        return hWnd

    def Render(self) -> None:
        assert self.device is not None
        t = timeGetTime()
        self.renders.append(t)
        self.keys.append((GetAsyncKeyState(VK_LEFT), GetAsyncKeyState("A")))
        self.device.Clear(0, NULL, D3DCLEAR_TARGET, D3DCOLOR_XRGB(t % 256, 0, 0), 1.0, 0)
        self.device.Present(NULL, NULL, NULL, NULL)

    def peek_loop(self) -> int:
        self.window()
        msg = MSG()
        ZeroMemory(msg, sizeof(msg))
        while msg.message != WM_QUIT:
            if PeekMessage(msg, NULL, 0, 0, PM_REMOVE):
                TranslateMessage(msg)
                DispatchMessage(msg)
            else:
                self.Render()
        return msg.wParam


def test_peek_loop_runs_the_frames_asked_for_on_the_scripted_clock() -> None:
    with win32.simulate(frames=5, fps=60, record=True) as desktop:
        program = Program()
        assert program.peek_loop() == 7  # PostQuitMessage(7) in WM_DESTROY: WM_QUIT's wParam
    # 60 fps: a frame every 16.67 ms; timeGetTime() is whole milliseconds
    assert program.renders == [0, 16, 33, 50, 66]
    assert desktop.frame_count == 5 and len(desktop.frames) == 5
    np.testing.assert_allclose(desktop.frame_times_ms, [0, 1000 / 60, 2000 / 60, 3000 / 60, 4000 / 60])
    # the desktop closed the window as a user would: WM_CLOSE, then DefWindowProc's DestroyWindow
    messages = [m for m, _ in program.messages]
    assert messages[0] == WM_CREATE and messages[-3:] == [WM_CLOSE, WM_DESTROY, WM_NCDESTROY]
    # each recorded frame is the back buffer presented: red = its timeGetTime() % 256
    assert [int(np.asarray(f)[5, 5, 0]) for f in desktop.frames] == [0, 16, 33, 50, 66]
    assert desktop.windows == []


def test_time_limit_ends_the_run() -> None:
    with win32.simulate(time_ms=100, fps=50):
        program = Program()
        program.peek_loop()
    assert program.renders == [0, 20, 40, 60, 80]


def test_start_ms_and_sleep_move_the_scripted_clock() -> None:
    with win32.simulate(start_ms=1500) as desktop:
        assert timeGetTime() == 1500 and GetTickCount() == 1500
        Sleep(25)
        assert timeGetTime() == 1525
        desktop.now_ms = 4000.9
        assert timeGetTime() == 4000


def test_a_loop_that_waits_for_the_clock_gets_time_between_frames() -> None:
    """A loop that renders only every 33 ms: each peek that finds nothing and follows no frame lets 1 ms
    pass on the scripted clock (besides one frame period per frame)."""
    with win32.simulate(frames=3):
        program = Program()
        program.window()
        msg, last = MSG(), -1000
        while msg.message != WM_QUIT:
            if PeekMessage(msg, NULL, 0, 0, PM_REMOVE):
                DispatchMessage(msg)
            elif timeGetTime() - last >= 33:
                last = timeGetTime()
                program.Render()
    assert program.renders == [0, 33, 66]


def test_scripted_escape_closes_the_window_through_defwindowproc() -> None:
    # Beyond Win32: DefWindowProc closes a window on Escape (the SDK tutorials leave WM_KEYDOWN to it)
    with win32.simulate(keys=[KeyPress(VK_ESCAPE, at_ms=50)]):
        program = Program()
        program.peek_loop()
    assert program.renders == [0, 16, 33]  # the key arrives when the clock reaches 50 ms
    assert (WM_KEYDOWN, VK_ESCAPE) in program.messages
    assert (WM_CHAR, 0x1B) in program.messages  # TranslateMessage's character
    codes = [m for m, _ in program.messages]
    assert codes.index(WM_KEYDOWN) < codes.index(WM_CLOSE) < codes.index(WM_DESTROY)


def test_a_window_procedure_that_destroys_on_escape_as_the_book_does() -> None:
    def handler(hWnd: HWND, msg: int, wParam: int, lParam: int) -> int | None:
        if msg == WM_KEYDOWN and wParam == VK_ESCAPE:
            DestroyWindow(hWnd)
            return 0
        return None

    with win32.simulate(keys=[KeyPress(VK_ESCAPE, at_ms=20)]):
        program = Program(handler)
        program.peek_loop()
    assert program.renders == [0, 16]
    assert WM_CLOSE not in [m for m, _ in program.messages]


def test_getasynckeystate_follows_scripted_presses() -> None:
    keys = [KeyPress(VK_LEFT, at_ms=20, hold_ms=40), KeyPress("A", at_ms=50)]
    with win32.simulate(frames=6, keys=keys):
        program = Program()
        program.peek_loop()
    assert program.renders == [0, 16, 33, 50, 66, 83]
    left = [bool(state & 0x8000) for state, _ in program.keys]
    a_key = [bool(state & 0x8000) for _, state in program.keys]
    # VK_LEFT down from the first pump at or after 20 ms (33) until the first at or after 60 ms (66)
    assert left == [False, False, True, True, False, False]
    # "A" (C's 'A') held one frame period from 50 ms: the frame at 50 ms sees it down
    assert a_key == [False, False, False, True, False, False]
    # SHORT semantics: negative while down, as `GetAsyncKeyState(VK_LEFT) < 0` tests in C
    assert all(state < 0 for state, _ in program.keys[2:4])
    assert (WM_KEYDOWN, VK_LEFT) in program.messages and (WM_KEYUP, VK_LEFT) in program.messages


def test_getasynckeystate_low_bit_is_pressed_since_last_call() -> None:
    with win32.simulate() as desktop:
        desktop.key_event(VK_SPACE, True)
        desktop.key_event(VK_SPACE, False)
        assert GetAsyncKeyState(VK_SPACE) == 1  # up now, but pressed since the last call
        assert GetAsyncKeyState(VK_SPACE) == 0
        desktop.key_event(VK_SPACE, True)
        assert GetAsyncKeyState(VK_SPACE) == -0x8000 | 1
        assert GetAsyncKeyState(VK_SPACE) == -0x8000
        assert GetAsyncKeyState(VK_SPACE) & 0x8000f  # the textbooks' test (0x8000F, a hex literal)


def test_getmessage_loop_paints_then_ends_when_nothing_can_happen() -> None:
    """SDK Tutorial 1's shape: GetMessage, rendering on WM_PAINT and ValidateRect."""

    def handler(hWnd: HWND, msg: int, wParam: int, lParam: int) -> int | None:
        if msg == WM_PAINT:
            program.Render()
            ValidateRect(hWnd, NULL)
            return 0
        return None

    with win32.simulate() as desktop:
        program = Program(handler)
        program.window()
        msg = MSG()
        while GetMessage(msg, NULL, 0, 0):
            TranslateMessage(msg)
            DispatchMessage(msg)
    assert program.renders == [0]  # UpdateWindow's WM_PAINT; nothing invalidated the window again
    assert msg.message == WM_QUIT and msg.wParam == 7
    assert desktop.frame_count == 1


def test_getmessage_waits_for_scripted_keys() -> None:
    with win32.simulate(keys=[KeyPress(VK_RETURN, at_ms=500)]):
        program = Program()
        hWnd = program.window()  # UpdateWindow painted it
        InvalidateRect(hWnd, NULL, TRUE)
        msg = MSG()
        assert GetMessage(msg, NULL, 0, 0) == 1
        # Win32: WM_PAINT comes when no other message waits, until the window is validated (DefWindowProc)
        assert msg.message == WM_PAINT and msg.hwnd is hWnd and msg.time == 0
        DispatchMessage(msg)
        assert GetMessage(msg, NULL, 0, 0) == 1  # waits: the scripted clock moves to the key press
        assert (msg.message, msg.wParam, msg.time) == (WM_KEYDOWN, VK_RETURN, 500)
        assert timeGetTime() == 500


def test_wm_quit_comes_after_posted_messages() -> None:
    with win32.simulate():
        program = Program()
        hWnd = program.window()
        msg = MSG()
        while PeekMessage(msg, NULL, 0, 0, PM_REMOVE) and msg.message == WM_PAINT:
            DispatchMessage(msg)
        PostQuitMessage(3)
        PostMessage(hWnd, WM_USER + 1, 11, 12)
        PostMessage(NULL, WM_USER + 2, 21, 22)  # a thread message: no window
        # PM_NOREMOVE leaves it in the queue
        assert PeekMessage(msg, NULL, 0, 0, PM_NOREMOVE) and msg.message == WM_USER + 1
        got = []
        while PeekMessage(msg, NULL, 0, 0, PM_REMOVE):
            got.append((msg.message, msg.wParam, msg.lParam, msg.hwnd is hWnd))
        assert got == [(WM_USER + 1, 11, 12, True), (WM_USER + 2, 21, 22, False), (WM_QUIT, 3, 0, False)]


def test_message_filters() -> None:
    with win32.simulate():
        program = Program()
        hWnd = program.window()
        msg = MSG()
        ValidateRect(hWnd, NULL)
        PostMessage(hWnd, WM_USER, 0, 0)
        PostMessage(hWnd, WM_KEYDOWN, VK_UP, 1)
        PostQuitMessage(0)
        assert PeekMessage(msg, NULL, WM_KEYFIRST, WM_KEYLAST, PM_REMOVE) and msg.message == WM_KEYDOWN
        # a window filter never gets WM_QUIT, which belongs to no window (GetMessage reference page)
        assert PeekMessage(msg, hWnd, 0, 0, PM_REMOVE) and msg.message == WM_USER
        assert not PeekMessage(msg, hWnd, 0, 0, PM_REMOVE)
        assert PeekMessage(msg, -1, 0, 0, PM_REMOVE) and msg.message == WM_QUIT


def test_a_loop_that_never_sees_wm_quit_fails_instead_of_hanging() -> None:
    def handler(hWnd: HWND, msg: int, wParam: int, lParam: int) -> int | None:
        if msg == WM_DESTROY:
            PostQuitMessage(0)
            return 0
        return None

    with win32.simulate(frames=2):
        program = Program(handler)
        hWnd = program.window()
        msg = MSG()
        with pytest.raises(RuntimeError, match="did not end"):
            while msg.message != WM_QUIT:
                if PeekMessage(msg, hWnd, 0, 0, PM_REMOVE):  # the classic bug: a window filter
                    DispatchMessage(msg)
                else:
                    program.Render()


def test_createdevice_takes_the_window_client_size_for_a_zero_back_buffer() -> None:
    with win32.simulate():
        program = Program()
        hWnd = program.window(40, 30)
        assert program.device is not None
        desc = program.device.GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO).GetDesc()
        assert (desc.Width, desc.Height) == (40, 30)
        rect = RECT()
        GetClientRect(hWnd, rect)
        assert (rect.left, rect.top, rect.right, rect.bottom) == (0, 0, 40, 30)
        assert hWnd == hWnd and hWnd != win32.HWND(40, 30)  # handles compare by identity


def test_registerclassex_checks_cbsize_and_duplicates() -> None:
    with win32.simulate():
        wc = WNDCLASSEX(sizeof(WNDCLASSEX) - 1, 0, DefWindowProc, 0, 0, NULL, NULL, NULL, NULL, NULL, "C",
                        NULL)  # fmt: skip
        assert RegisterClassEx(wc) == 0
        wc.cbSize = sizeof(WNDCLASSEX)
        assert RegisterClassEx(wc) != 0
        assert RegisterClassEx(wc) == 0  # the class exists
        assert CreateWindow("Unknown", "", 0, 0, 0, 8, 8) is None
        assert UnregisterClass("C", NULL) == 1
    with win32.simulate():
        assert RegisterClassEx(wc) != 0  # each simulate() is a fresh desktop


def test_wm_create_returning_minus_one_fails_createwindow() -> None:
    def proc(hWnd: HWND, msg: int, wParam: int, lParam: int) -> int:
        return -1 if msg == WM_CREATE else DefWindowProc(hWnd, msg, wParam, lParam)

    with win32.simulate() as desktop:
        RegisterClass(WNDCLASS(lpfnWndProc=proc, lpszClassName="Refuses"))
        assert CreateWindow("Refuses", "", WS_OVERLAPPEDWINDOW, 0, 0, 8, 8) is None
        assert desktop.windows == []


def test_win32_struct_sizes_are_those_of_a_64_bit_build() -> None:
    sizes = (sizeof(MSG), sizeof(WNDCLASSEX), sizeof(WNDCLASS), sizeof(POINT), sizeof(RECT))
    assert sizes == (48, 80, 72, 8, 16)


def test_vk_and_wm_codes_are_winuser_h_values() -> None:
    assert (VK_ESCAPE, VK_SPACE, VK_LEFT, VK_UP, VK_RIGHT, VK_DOWN, VK_F1, VK_F12) == (
        0x1B, 0x20, 0x25, 0x26, 0x27, 0x28, 0x70, 0x7B)  # fmt: skip
    assert (VK_SHIFT, VK_CONTROL, VK_MENU, VK_RETURN, VK_NUMPAD0, VK_ADD) == (
        0x10, 0x11, 0x12, 0x0D, 0x60, 0x6B)  # fmt: skip
    assert (WM_DESTROY, WM_PAINT, WM_CLOSE, WM_QUIT, WM_KEYDOWN, WM_KEYUP, WM_CHAR) == (
        0x02, 0x0F, 0x10, 0x12, 0x100, 0x101, 0x102)  # fmt: skip
    assert (CS_CLASSDC, WS_OVERLAPPEDWINDOW, SW_SHOWDEFAULT, PM_REMOVE) == (0x40, 0x00CF0000, 10, 1)
    assert win32.tk_virtual_key("Escape") == VK_ESCAPE and win32.tk_virtual_key("a") == ord("A")
    assert win32.tk_virtual_key("F5") == VK_F5 and win32.tk_virtual_key("Left") == VK_LEFT


def test_without_a_display_the_process_desktop_runs_headless() -> None:
    code = textwrap.dedent(
        """
        import warnings
        from d3d9emu import *
        from d3d9emu import win32
        seen = []
        def proc(h, m, w, l):
            if m == WM_DESTROY:
                PostQuitMessage(0)
            return DefWindowProc(h, m, w, l)
        RegisterClass(WNDCLASS(lpfnWndProc=proc, lpszClassName="W"))
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            hWnd = CreateWindow("W", "", WS_OVERLAPPEDWINDOW, 0, 0, 16, 16)
        dev = Direct3DCreate9(D3D_SDK_VERSION).CreateDevice(0, D3DDEVTYPE_HAL, hWnd,
            D3DCREATE_SOFTWARE_VERTEXPROCESSING, D3DPRESENT_PARAMETERS(Windowed=1, SwapEffect=1))
        msg = MSG()
        while msg.message != WM_QUIT:
            if PeekMessage(msg, NULL, 0, 0, PM_REMOVE):
                DispatchMessage(msg)
            else:
                dev.Clear(0, None, D3DCLEAR_TARGET, 0, 1.0, 0)
                seen.append(timeGetTime())
        print(len(seen), win32.desktop().frame_count, "no display" in str(caught[0].message))
        """
    )
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, env=env,
                            timeout=120)  # fmt: skip
    assert result.returncode == 0, result.stderr
    assert result.stdout.split() == [str(win32.DEFAULT_HEADLESS_FRAMES)] * 2 + ["True"]


# --- a real window --------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def x_display() -> Iterator[str]:
    """DISPLAY if one is set, else an Xvfb of our own on a free display number; skipped without either."""
    probe = [sys.executable, "-c", "from d3d9emu import win32; assert win32.display_available()"]
    if os.environ.get("DISPLAY"):
        if subprocess.run(probe, capture_output=True, timeout=60).returncode == 0:
            yield os.environ["DISPLAY"]
            return
        pytest.skip("DISPLAY is set but no window can be opened on it")
    xvfb = shutil.which("Xvfb")
    if xvfb is None:
        pytest.skip("no display and no Xvfb")
    read, write = os.pipe()
    command = [xvfb, "-displayfd", str(write), "-screen", "0", "640x480x24", "-nolisten", "tcp"]
    quiet = {"stdout": subprocess.DEVNULL, "stderr": subprocess.DEVNULL}
    server = subprocess.Popen(command, pass_fds=(write,), **quiet)
    os.close(write)
    try:
        with os.fdopen(read) as pipe:
            number = pipe.readline().strip()
        if not number:
            pytest.skip("Xvfb did not start")
        display = f":{number}"
        env = {**os.environ, "DISPLAY": display}
        if subprocess.run(probe, capture_output=True, timeout=60, env=env).returncode:
            pytest.skip(f"no window can be opened on the Xvfb at {display}")
        yield display
    finally:
        server.terminate()
        server.wait(timeout=30)


WINDOW_RUN = """
import importlib.util, sys
import numpy as np
from PIL import ImageGrab
from d3d9emu import win32
from d3d9emu.win32 import KeyPress, VK_ESCAPE

spec = importlib.util.spec_from_file_location("tut04", sys.argv[1])
tut04 = importlib.util.module_from_spec(spec)
spec.loader.exec_module(tut04)
how = sys.argv[2]
render, grabs = tut04.Render, []

def Render():
    desktop = win32.desktop()
    if desktop.frame_count == 3 and not grabs:
        # frame 3 is on screen: the window's pixels against the back buffer presented
        hwnd = desktop.windows[0]
        top = desktop.tk_window(hwnd)
        x, y = top.winfo_rootx(), top.winfo_rooty()
        grabs.append(np.asarray(ImageGrab.grab(bbox=(x, y, x + 300, y + 300), xdisplay=None).convert("RGB")))
        if how == "escape":
            top.event_generate("<KeyPress>", keysym="Escape")
        elif how == "close":
            top.tk.call(top.protocol("WM_DELETE_WINDOW"))
    render()

tut04.Render = Render
with win32.simulate(frames=None if how != "frames" else 5, display=True, record=True) as desktop:
    code = tut04.wWinMain(win32.GetModuleHandle(None), None, "", 10)
diff = int(np.abs(grabs[0].astype(int) - np.asarray(desktop.frames[2].convert("RGB")).astype(int)).max())
print(code, desktop.frame_count, desktop.shown, diff, len(desktop.windows))
"""


@pytest.mark.parametrize(("how", "frames"), [("frames", 5), ("escape", 4), ("close", 4)])
def test_real_window_shows_each_frame_and_quits(x_display: str, how: str, frames: int) -> None:
    """Under X: each presented frame is in the window, pixel for pixel; Escape or the close button quits."""
    env = {**os.environ, "DISPLAY": x_display}
    result = subprocess.run([sys.executable, "-c", WINDOW_RUN, str(ROOT / "samples/tut04_lights.py"), how],
                            capture_output=True, text=True, cwd=ROOT, env=env, timeout=120)  # fmt: skip
    assert result.returncode == 0, result.stderr
    code, count, shown, diff, windows = (int(v) for v in result.stdout.split())
    # frames: the limit; escape / close at the 4th Render: that frame is drawn, then the loop quits
    assert (code, count, shown, windows) == (0, frames, frames, 0)
    assert diff == 0  # the window shows the back buffer exactly
