"""Tutorial 1 "CreateDevice" of the DirectX 9 SDK, ported line for line to d3d9emu.

The smallest Direct3D program: create the Direct3D object and a device for the window, then, each time the
window is painted, clear the back buffer to blue and present it; nothing is drawn. Where the Python
differs from the C++, a comment shows the C++ line. ``--window`` runs the SDK's wWinMain, its window and
its message loop (d3d9emu.win32: a real window where a display exists; Escape or closing it quits); this
tutorial's loop waits in GetMessage and renders only on WM_PAINT, so a headless run presents one frame.
Otherwise it renders the frames asked for:

    python samples/tut01_create_device.py                  # tut01_create_device.png
    python samples/tut01_create_device.py --size 640x480 --out frame.png
    python samples/tut01_create_device.py --frames 3 --out frames/
    python samples/tut01_create_device.py --window         # the SDK's window and message loop
"""

from __future__ import annotations

import argparse
import os
import sys

from d3d9emu import *  # noqa: F403  (#include <d3d9.h>, <windows.h>)
from d3d9emu import win32  # the emulator's desktop: win32.simulate() scripts the clock and the keys

# -----------------------------------------------------------------------------
# Global variables
# -----------------------------------------------------------------------------
g_pD3D: LPDIRECT3D9 | None = NULL  # Used to create the D3DDevice
g_pd3dDevice: LPDIRECT3DDEVICE9 | None = NULL  # Our rendering device


def InitD3D(hWnd: HWND | tuple[int, int]) -> int:
    """HRESULT InitD3D( HWND hWnd ): initializes Direct3D."""
    global g_pD3D, g_pd3dDevice
    # The D3D object, which creates the device.
    g_pD3D = Direct3DCreate9(D3D_SDK_VERSION)
    if g_pD3D is None:  # if( NULL == ( g_pD3D = Direct3DCreate9( D3D_SDK_VERSION ) ) )
        return E_FAIL

    # The parameters of the device, all zero but three: a windowed device, the DISCARD swap effect (the
    # cheapest way to present the back buffer) and a back buffer in the desktop's format (UNKNOWN).
    d3dpp = D3DPRESENT_PARAMETERS()  # D3DPRESENT_PARAMETERS d3dpp;
    ZeroMemory(d3dpp, sizeof(d3dpp))
    d3dpp.Windowed = TRUE
    d3dpp.SwapEffect = D3DSWAPEFFECT_DISCARD
    d3dpp.BackBufferFormat = D3DFMT_UNKNOWN

    # The device: the default adapter (one per graphics card), the HAL (the hardware device, not a
    # software one) and software vertex processing, which every card has (hardware vertex processing,
    # where a card offers it, would be faster).
    # if( FAILED( g_pD3D->CreateDevice( ..., &d3dpp, &g_pd3dDevice ) ) ) return E_FAIL;
    g_pd3dDevice = g_pD3D.CreateDevice(
        D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, hWnd, D3DCREATE_SOFTWARE_VERTEXPROCESSING, d3dpp
    )

    # A program would set the device's states here; this one needs none

    return S_OK


def Cleanup() -> None:
    """VOID Cleanup(): releases all previously initialized objects."""
    if g_pd3dDevice is not None:
        g_pd3dDevice.Release()

    if g_pD3D is not None:
        g_pD3D.Release()


def Render() -> None:
    """VOID Render(): draws the scene."""
    if g_pd3dDevice is None:  # if( NULL == g_pd3dDevice )
        return

    # Clear the backbuffer to a blue color
    g_pd3dDevice.Clear(0, None, D3DCLEAR_TARGET, D3DCOLOR_XRGB(0, 0, 255), 1.0, 0)

    # Begin the scene
    if SUCCEEDED(g_pd3dDevice.BeginScene()):
        # Rendering of scene objects can happen here

        # End the scene
        g_pd3dDevice.EndScene()

    # Present the backbuffer contents to the display
    g_pd3dDevice.Present(None, None, None, None)


def MsgProc(hWnd: HWND, msg: int, wParam: int, lParam: int) -> int:
    """LRESULT WINAPI MsgProc( HWND hWnd, UINT msg, WPARAM wParam, LPARAM lParam ): the window's message
    handler."""
    if msg == WM_DESTROY:  # switch( msg ) { case WM_DESTROY:
        Cleanup()
        PostQuitMessage(0)
        return 0

    if msg == WM_PAINT:  # case WM_PAINT:
        Render()
        ValidateRect(hWnd, NULL)
        return 0

    return DefWindowProc(hWnd, msg, wParam, lParam)


def wWinMain(hInst: int, hPrevInstance: int | None, lpCmdLine: str, nShowCmd: int) -> int:
    """INT WINAPI wWinMain( HINSTANCE hInst, HINSTANCE, LPWSTR, INT ): the application's entry point."""
    UNREFERENCED_PARAMETER(hInst)

    # Register the window class
    wc = WNDCLASSEX(
        sizeof(WNDCLASSEX), CS_CLASSDC, MsgProc, 0, 0, GetModuleHandle(NULL), NULL, NULL, NULL, NULL,
        "D3D Tutorial", NULL
    )  # WNDCLASSEX wc = { ... };
    RegisterClassEx(wc)

    # Create the application's window
    hWnd = CreateWindow(
        "D3D Tutorial", "D3D Tutorial 01: CreateDevice", WS_OVERLAPPEDWINDOW, 100, 100, 300, 300, NULL,
        NULL, wc.hInstance, NULL
    )

    # Initialize Direct3D
    if SUCCEEDED(InitD3D(hWnd)):
        # Show the window
        ShowWindow(hWnd, SW_SHOWDEFAULT)
        UpdateWindow(hWnd)

        # Enter the message loop
        msg = MSG()  # MSG msg;
        while GetMessage(msg, NULL, 0, 0):
            TranslateMessage(msg)
            DispatchMessage(msg)

    UnregisterClass("D3D Tutorial", wc.hInstance)
    return 0


def render_frame(time_ms: float) -> IDirect3DSurface9:
    """Renders the frame at timeGetTime() == ``time_ms`` (the same at every time: this tutorial only
    clears) and returns the back buffer (instead of a window showing it)."""
    with win32.simulate(start_ms=time_ms):
        Render()
    return g_pd3dDevice.GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO)


def save_frame(path: str) -> None:
    """Saves the back buffer the way a D3D9 program would: GetRenderTargetData into system memory."""
    pp_surface = g_pd3dDevice.GetRenderTarget(0)
    desc = pp_surface.GetDesc()
    system = g_pd3dDevice.CreateOffscreenPlainSurface(
        desc.Width, desc.Height, desc.Format, D3DPOOL_SYSTEMMEM, None
    )
    g_pd3dDevice.GetRenderTargetData(pp_surface, system)
    D3DXSaveSurfaceToFile(path, D3DXIFF_PNG, system, None, None)
    system.Release()
    pp_surface.Release()


def run_window(frames: int, fps: float, gif: str | None) -> int:
    """The SDK's wWinMain: in a real window (0 frames: until Escape or the window is closed), or headless
    on a scripted clock at ``fps`` for at most ``frames`` frames (this loop paints once), the frames
    written to ``gif``."""
    hInstance = GetModuleHandle(NULL)
    if not frames:
        return wWinMain(hInstance, NULL, "", SW_SHOWDEFAULT)
    with win32.simulate(frames=frames, fps=fps, record=bool(gif)) as desktop:
        code = wWinMain(hInstance, NULL, "", SW_SHOWDEFAULT)
    if gif:
        desktop.frames[0].save(gif, save_all=True, append_images=desktop.frames[1:],
                               duration=int(1000 / fps), loop=0)  # fmt: skip
        print(f"wrote {gif} ({len(desktop.frames)} frames of the message loop)")
    return code


def main(argv: list[str] | None = None) -> int:
    """Renders the asked frames, or with --window runs the SDK's wWinMain."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--time-ms", type=float, default=0.0, help="timeGetTime() of a single frame")
    parser.add_argument("--frames", type=int, default=0, help="render this many frames from --time-ms")
    parser.add_argument("--fps", type=float, default=30.0, help="frames per second of --frames/--gif")
    parser.add_argument("--out", default=None, help="PNG path (one frame) or folder (--frames)")
    parser.add_argument("--gif", default=None, help="write the frames as an animated GIF")
    parser.add_argument("--size", default="300x300", help="back buffer WxH (the SDK's window is 300x300)")
    parser.add_argument("--backend", default=None, help='"gl" (default) or "reference"')
    parser.add_argument(
        "--window", action="store_true", help="run the SDK's wWinMain and message loop (--frames: headless)"
    )
    args = parser.parse_args(argv)
    width, height = (int(v) for v in args.size.lower().split("x"))
    if args.backend:
        os.environ["D3D9EMU_BACKEND"] = args.backend
    if args.window:
        return run_window(args.frames, args.fps, args.gif)

    # CreateWindow( "D3D Tutorial", "D3D Tutorial 01: CreateDevice", ..., 100, 100, 300, 300, ...)
    hWnd = (width, height)
    code = 0
    if SUCCEEDED(InitD3D(hWnd)):
        times = [args.time_ms + 1000.0 * k / args.fps for k in range(max(args.frames, 1))]
        if args.gif or args.frames:
            frames = []
            if args.out:
                os.makedirs(args.out, exist_ok=True)
            for k, t in enumerate(times):
                surface = render_frame(t)
                if args.out:
                    save_frame(os.path.join(args.out, f"tut01_{k:04d}.png"))
                if args.gif:
                    frames.append(surface.to_image())
            if args.gif:
                frames[0].save(
                    args.gif, save_all=True, append_images=frames[1:], duration=int(1000 / args.fps), loop=0
                )
                print(f"wrote {args.gif} ({len(frames)} frames)")
            if args.out:
                print(f"wrote {len(times)} frames to {args.out}")
        else:
            render_frame(times[0])
            path = args.out or "tut01_create_device.png"
            save_frame(path)
            print(f"wrote {path} (t = {times[0]:g} ms, {width}x{height}, {g_pd3dDevice.emu.backend})")
    else:
        code = 1
    Cleanup()
    return code


if __name__ == "__main__":
    sys.exit(main())
