"""Tutorial 3 "Matrices" of the DirectX 9 SDK, ported line for line to d3d9emu.

Tutorial 2's triangle in 3D: untransformed vertices (D3DFVF_XYZ) in model space, a world matrix turning
them about the y axis once a second (timeGetTime), a view matrix from D3DXMatrixLookAtLH placing the camera
and a projection matrix from D3DXMatrixPerspectiveFovLH; lighting off (the vertices carry their colours)
and culling off (the back of the triangle shows as it turns), drawn on black. Where the Python differs
from the C++, a comment shows the C++ line. ``--window`` runs the SDK's wWinMain, its window and its
message loop (d3d9emu.win32: a real window where a display exists; Escape or closing it quits); otherwise
it renders the frames asked for:

    python samples/tut03_matrices.py                      # tut03_matrices.png at t = 0 ms
    python samples/tut03_matrices.py --time-ms 150 --out frame.png
    python samples/tut03_matrices.py --frames 30 --fps 30 --out frames/
    python samples/tut03_matrices.py --gif tut03.gif --frames 30
    python samples/tut03_matrices.py --size 640x480
    python samples/tut03_matrices.py --window             # the SDK's window and message loop
    python samples/tut03_matrices.py --window --frames 30 --gif tut03.gif   # the loop headless, 30 frames
"""

from __future__ import annotations

import sys

import numpy as np

from d3d9emu import *  # noqa: F403  (#include <d3dx9.h>, <windows.h>, <mmsystem.h>)
from d3d9emu import tutorial, win32  # the emulator's desktop: win32.simulate() scripts the clock and the keys

# -----------------------------------------------------------------------------
# Global variables
# -----------------------------------------------------------------------------
g_pD3D: LPDIRECT3D9 | None = NULL  # Used to create the D3DDevice
g_pd3dDevice: LPDIRECT3DDEVICE9 | None = NULL  # Our rendering device
g_pVB: LPDIRECT3DVERTEXBUFFER9 | None = NULL  # Buffer to hold vertices

# Our vertex type: an untransformed 3D position and a colour.
# struct CUSTOMVERTEX { FLOAT x, y, z; DWORD color; };
CUSTOMVERTEX = np.dtype([("x", "<f4"), ("y", "<f4"), ("z", "<f4"), ("color", "<u4")])

# Our custom FVF, which describes our custom vertex structure
D3DFVF_CUSTOMVERTEX = D3DFVF_XYZ | D3DFVF_DIFFUSE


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

    # Culling off: both faces of the triangle show
    g_pd3dDevice.SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE)

    # D3D lighting off: the vertices bring their own colours
    g_pd3dDevice.SetRenderState(D3DRS_LIGHTING, FALSE)

    return S_OK


def InitGeometry() -> int:
    """HRESULT InitGeometry(): creates the scene geometry."""
    global g_pVB
    # The three vertices of our triangle
    g_Vertices = np.array(
        [
            (-1.0, -1.0, 0.0, 0xFFFF0000),  # x, y, z, color
            (1.0, -1.0, 0.0, 0xFF0000FF),
            (0.0, 1.0, 0.0, 0xFFFFFFFF),
        ],
        dtype=CUSTOMVERTEX,
    )  # CUSTOMVERTEX g_Vertices[] = { ... };

    # Create the vertex buffer.
    # if( FAILED( g_pd3dDevice->CreateVertexBuffer( ..., D3DPOOL_DEFAULT, &g_pVB, NULL ) ) ) return E_FAIL;
    g_pVB = g_pd3dDevice.CreateVertexBuffer(
        3 * sizeof(CUSTOMVERTEX), 0, D3DFVF_CUSTOMVERTEX, D3DPOOL_DEFAULT, NULL
    )

    # Fill the vertex buffer.
    # if( FAILED( g_pVB->Lock( 0, sizeof( g_Vertices ), (void**)&pVertices, 0 ) ) ) return E_FAIL;
    pVertices = g_pVB.Lock(0, sizeof(g_Vertices), 0)
    memcpy(pVertices, g_Vertices, sizeof(g_Vertices))
    g_pVB.Unlock()

    return S_OK


def Cleanup() -> None:
    """VOID Cleanup(): releases all previously initialized objects."""
    if g_pVB is not None:
        g_pVB.Release()

    if g_pd3dDevice is not None:
        g_pd3dDevice.Release()

    if g_pD3D is not None:
        g_pD3D.Release()


def SetupMatrices() -> None:
    """VOID SetupMatrices(): sets up the world, view, and projection transform matrices."""
    # The world matrix turns the triangle about the y axis.
    matWorld = D3DXMATRIXA16()

    # One whole turn (2 pi radians) every 1000 ms. The time is taken modulo that period before it becomes
    # an angle, so that a large tick count loses no precision as a float.
    iTime = timeGetTime() % 1000  # UINT iTime = timeGetTime() % 1000;
    fAngle = iTime * (2.0 * D3DX_PI) / 1000.0  # FLOAT fAngle = ...;
    D3DXMatrixRotationY(matWorld, fAngle)
    g_pd3dDevice.SetTransform(D3DTS_WORLD, matWorld)

    # The view matrix, from an eye point, a point to look at and which way is up: the eye 5 units back
    # along z and 3 up, looking at the origin, y up.
    vEyePt = D3DXVECTOR3(0.0, 3.0, -5.0)
    vLookatPt = D3DXVECTOR3(0.0, 0.0, 0.0)
    vUpVec = D3DXVECTOR3(0.0, 1.0, 0.0)
    matView = D3DXMATRIXA16()
    D3DXMatrixLookAtLH(matView, vEyePt, vLookatPt, vUpVec)
    g_pd3dDevice.SetTransform(D3DTS_VIEW, matView)

    # The projection matrix: a perspective transform from view space to the viewport, far things
    # smaller. It takes the field of view (a quarter of pi is usual), the aspect ratio and the near and
    # far planes beyond which nothing is drawn.
    matProj = D3DXMATRIXA16()
    D3DXMatrixPerspectiveFovLH(matProj, D3DX_PI / 4, 1.0, 1.0, 100.0)
    g_pd3dDevice.SetTransform(D3DTS_PROJECTION, matProj)


def Render() -> None:
    """VOID Render(): draws the scene."""
    # Clear the backbuffer to a black color
    g_pd3dDevice.Clear(0, None, D3DCLEAR_TARGET, D3DCOLOR_XRGB(0, 0, 0), 1.0, 0)

    # Begin the scene
    if SUCCEEDED(g_pd3dDevice.BeginScene()):
        # Setup the world, view, and projection matrices
        SetupMatrices()

        # Render the vertex buffer contents
        g_pd3dDevice.SetStreamSource(0, g_pVB, 0, sizeof(CUSTOMVERTEX))
        g_pd3dDevice.SetFVF(D3DFVF_CUSTOMVERTEX)
        g_pd3dDevice.DrawPrimitive(D3DPT_TRIANGLESTRIP, 0, 1)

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
        "D3D Tutorial", "D3D Tutorial 03: Matrices", WS_OVERLAPPEDWINDOW, 100, 100, 300, 300, NULL,
        NULL, wc.hInstance, NULL
    )

    # Initialize Direct3D
    if SUCCEEDED(InitD3D(hWnd)):
        # Create the geometry
        if SUCCEEDED(InitGeometry()):
            # Show the window
            ShowWindow(hWnd, SW_SHOWDEFAULT)
            UpdateWindow(hWnd)

            # Enter the message loop
            msg = MSG()
            ZeroMemory(msg, sizeof(msg))
            while msg.message != WM_QUIT:
                if PeekMessage(msg, NULL, 0, 0, PM_REMOVE):
                    TranslateMessage(msg)
                    DispatchMessage(msg)
                else:
                    Render()

    UnregisterClass("D3D Tutorial", wc.hInstance)
    return 0


def render_frame(time_ms: float) -> IDirect3DSurface9:
    """Renders the frame at timeGetTime() == ``time_ms`` and returns the back buffer (instead of a window
    showing it)."""
    with win32.simulate(start_ms=time_ms):
        Render()
    return g_pd3dDevice.GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO)


def save_frame(path: str) -> None:
    """Saves the back buffer the way a D3D9 program would: GetRenderTargetData into system memory."""
    tutorial.save_back_buffer(g_pd3dDevice, path)


def run_window(frames: int, fps: float, gif: str | None) -> int:
    """The SDK's wWinMain: in a real window (0 frames: until Escape or the window is closed), or for
    ``frames`` frames of a scripted clock at ``fps``, headless, the frames written to ``gif``."""
    return tutorial.run_message_loop(wWinMain, frames, fps, gif)


def main(argv: list[str] | None = None) -> int:
    """Renders the asked frames, or with --window runs the SDK's wWinMain."""
    args = tutorial.frame_arguments(__doc__.splitlines()[0]).parse_args(argv)

    # CreateWindow( "D3D Tutorial", "D3D Tutorial 03: Matrices", ..., 100, 100, 300, 300, ...)
    return tutorial.run_tutorial(
        args,
        wWinMain,
        lambda hWnd: SUCCEEDED(InitD3D(hWnd)) and SUCCEEDED(InitGeometry()),
        render_frame,
        save_frame,
        Cleanup,
        "tut03_matrices",
        lambda: g_pd3dDevice.emu.backend,
    )


if __name__ == "__main__":
    sys.exit(main())
