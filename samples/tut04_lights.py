"""Tutorial 4 "Lights" of the DirectX 9 SDK, ported line for line to d3d9emu.

A yellow cylinder turns about the x axis under a white directional light that circles it. Where the
Python differs from the C++, a comment shows the C++ line. ``--window`` runs the SDK's wWinMain, its window
and its message loop (d3d9emu.win32: a real window where a display exists; Escape or closing it quits);
otherwise it renders the frames asked for:

    python samples/tut04_lights.py                      # tut04_lights.png at t = 0 ms
    python samples/tut04_lights.py --time-ms 1500 --out frame.png
    python samples/tut04_lights.py --frames 30 --fps 15 --out frames/
    python samples/tut04_lights.py --gif tut04.gif --frames 60
    python samples/tut04_lights.py --size 640x480
    python samples/tut04_lights.py --window             # the SDK's window and message loop
    python samples/tut04_lights.py --window --frames 90 --gif tut04.gif   # the loop headless, 90 frames
"""

from __future__ import annotations

import math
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


# A structure for our custom vertex type. We added a normal, and omitted the color (which is
# provided by the material).
# struct CUSTOMVERTEX { D3DXVECTOR3 position; D3DXVECTOR3 normal; };
CUSTOMVERTEX = np.dtype([("position", "<f4", (3,)), ("normal", "<f4", (3,))])

# Our custom FVF, which describes our custom vertex structure
D3DFVF_CUSTOMVERTEX = D3DFVF_XYZ | D3DFVF_NORMAL


def InitD3D(hWnd: HWND | tuple[int, int]) -> int:
    """HRESULT InitD3D( HWND hWnd ): initializes Direct3D."""
    global g_pD3D, g_pd3dDevice
    # Create the D3D object.
    g_pD3D = Direct3DCreate9(D3D_SDK_VERSION)
    if g_pD3D is None:
        return E_FAIL

    # Set up the structure used to create the D3DDevice. Since we are now using more complex
    # geometry, we will create a device with a zbuffer.
    d3dpp = D3DPRESENT_PARAMETERS()  # D3DPRESENT_PARAMETERS d3dpp;
    ZeroMemory(d3dpp, sizeof(d3dpp))
    d3dpp.Windowed = TRUE
    d3dpp.SwapEffect = D3DSWAPEFFECT_DISCARD
    d3dpp.BackBufferFormat = D3DFMT_UNKNOWN
    d3dpp.EnableAutoDepthStencil = TRUE
    d3dpp.AutoDepthStencilFormat = D3DFMT_D16

    # Create the D3DDevice
    # if( FAILED( g_pD3D->CreateDevice( ..., &d3dpp, &g_pd3dDevice ) ) ) return E_FAIL;
    g_pd3dDevice = g_pD3D.CreateDevice(
        D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, hWnd, D3DCREATE_SOFTWARE_VERTEXPROCESSING, d3dpp
    )

    # Turn off culling
    g_pd3dDevice.SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE)

    # Turn on the zbuffer
    g_pd3dDevice.SetRenderState(D3DRS_ZENABLE, TRUE)

    return S_OK


def InitGeometry() -> int:
    """HRESULT InitGeometry(): creates the scene geometry."""
    global g_pVB
    # Create the vertex buffer.
    g_pVB = g_pd3dDevice.CreateVertexBuffer(
        50 * 2 * sizeof(CUSTOMVERTEX), 0, D3DFVF_CUSTOMVERTEX, D3DPOOL_DEFAULT, NULL
    )  # ..., D3DPOOL_DEFAULT, &g_pVB, NULL )

    # Fill the vertex buffer. We are algorithmically generating a cylinder here, including the
    # normals, which are used for lighting.
    pVertices = g_pVB.Lock(0, 0, 0)  # g_pVB->Lock( 0, 0, (void**)&pVertices, 0 )
    for i in range(50):
        theta = (2 * D3DX_PI * i) / (50 - 1)
        pVertices[2 * i + 0].position = D3DXVECTOR3(math.sin(theta), -1.0, math.cos(theta))
        pVertices[2 * i + 0].normal = D3DXVECTOR3(math.sin(theta), 0.0, math.cos(theta))
        pVertices[2 * i + 1].position = D3DXVECTOR3(math.sin(theta), 1.0, math.cos(theta))
        pVertices[2 * i + 1].normal = D3DXVECTOR3(math.sin(theta), 0.0, math.cos(theta))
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
    # Set up world matrix
    matWorld = D3DXMATRIXA16()
    D3DXMatrixIdentity(matWorld)
    D3DXMatrixRotationX(matWorld, timeGetTime() / 500.0)
    g_pd3dDevice.SetTransform(D3DTS_WORLD, matWorld)

    # Set up our view matrix. A view matrix can be defined given an eye point, a point to
    # lookat, and a direction for which way is up.
    vEyePt = D3DXVECTOR3(0.0, 3.0, -5.0)
    vLookatPt = D3DXVECTOR3(0.0, 0.0, 0.0)
    vUpVec = D3DXVECTOR3(0.0, 1.0, 0.0)
    matView = D3DXMATRIXA16()
    D3DXMatrixLookAtLH(matView, vEyePt, vLookatPt, vUpVec)
    g_pd3dDevice.SetTransform(D3DTS_VIEW, matView)

    # For the projection matrix, we set up a perspective transform (which transforms geometry
    # from 3D view space to 2D viewport space, with a perspective divide making objects smaller
    # in the distance).
    matProj = D3DXMATRIXA16()
    D3DXMatrixPerspectiveFovLH(matProj, D3DX_PI / 4, 1.0, 1.0, 100.0)
    g_pd3dDevice.SetTransform(D3DTS_PROJECTION, matProj)


def SetupLights() -> None:
    """VOID SetupLights(): sets up the lights and materials for the scene."""
    # Set up a material. The material here just has the diffuse and ambient colors set to
    # yellow. Note that only one material can be used at a time.
    mtrl = D3DMATERIAL9()  # D3DMATERIAL9 mtrl;
    ZeroMemory(mtrl, sizeof(D3DMATERIAL9))
    mtrl.Diffuse.r = mtrl.Ambient.r = 1.0
    mtrl.Diffuse.g = mtrl.Ambient.g = 1.0
    mtrl.Diffuse.b = mtrl.Ambient.b = 0.0
    mtrl.Diffuse.a = mtrl.Ambient.a = 1.0
    g_pd3dDevice.SetMaterial(mtrl)

    # Set up a white, directional light, with an oscillating direction. Note that many lights
    # may be active at a time (but each one slows down the rendering of our scene). However,
    # here we are just using one. Also, we need to set the D3DRS_LIGHTING renderstate to enable
    # lighting
    light = D3DLIGHT9()  # D3DLIGHT9 light;
    ZeroMemory(light, sizeof(D3DLIGHT9))
    light.Type = D3DLIGHT_DIRECTIONAL
    light.Diffuse.r = 1.0
    light.Diffuse.g = 1.0
    light.Diffuse.b = 1.0
    vecDir = D3DXVECTOR3(math.cos(timeGetTime() / 350.0), 1.0, math.sin(timeGetTime() / 350.0))
    D3DXVec3Normalize(
        light.Direction, vecDir
    )  # D3DXVec3Normalize( (D3DXVECTOR3*)&light.Direction, &vecDir );
    light.Range = 1000.0
    g_pd3dDevice.SetLight(0, light)
    g_pd3dDevice.LightEnable(0, TRUE)
    g_pd3dDevice.SetRenderState(D3DRS_LIGHTING, TRUE)

    # Finally, turn on some ambient light.
    g_pd3dDevice.SetRenderState(D3DRS_AMBIENT, 0x00202020)


def Render() -> None:
    """VOID Render(): draws the scene."""
    # Clear the backbuffer and the zbuffer
    g_pd3dDevice.Clear(0, None, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, D3DCOLOR_XRGB(0, 0, 255), 1.0, 0)

    # Begin the scene
    if SUCCEEDED(g_pd3dDevice.BeginScene()):
        # Setup the lights and materials
        SetupLights()

        # Setup the world, view, and projection matrices
        SetupMatrices()

        # Render the vertex buffer contents
        g_pd3dDevice.SetStreamSource(0, g_pVB, 0, sizeof(CUSTOMVERTEX))
        g_pd3dDevice.SetFVF(D3DFVF_CUSTOMVERTEX)
        g_pd3dDevice.DrawPrimitive(D3DPT_TRIANGLESTRIP, 0, 2 * 50 - 2)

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
        "D3D Tutorial", "D3D Tutorial 04: Lights", WS_OVERLAPPEDWINDOW, 100, 100, 300, 300, NULL, NULL,
        wc.hInstance, NULL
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

    # CreateWindow( "D3D Tutorial", "D3D Tutorial 04: Lights", WS_OVERLAPPEDWINDOW, 100, 100, 300, 300, ...)
    return tutorial.run_tutorial(
        args,
        wWinMain,
        lambda hWnd: SUCCEEDED(InitD3D(hWnd)) and SUCCEEDED(InitGeometry()),
        render_frame,
        save_frame,
        Cleanup,
        "tut04_lights",
        lambda: g_pd3dDevice.emu.backend,
    )


if __name__ == "__main__":
    sys.exit(main())
