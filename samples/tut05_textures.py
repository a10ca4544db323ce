"""Tutorial 5 "Textures" of the DirectX 9 SDK, ported line for line to d3d9emu.

Tutorial 4's cylinder, unlit, with a texture modulated by the vertex colours (white at the bottom, grey at
the top), turning about the x axis. The SDK compiles one of two branches: texture coordinates stored in the
vertex buffer (the default), or, with SHOW_HOW_TO_USE_TCI defined, coordinates generated from the
camera-space position of each vertex through a texture matrix (``--tci`` here). Where the Python differs
from the C++, a comment shows the C++ line.

The SDK's banana.bmp may not be redistributed: on first run the sample writes a stand-in of its own
(``banana.bmp`` in the current folder, a yellow-to-brown peel with soft stripes) and loads it with
D3DXCreateTextureFromFile as the SDK loads its file.

    python samples/tut05_textures.py                      # tut05_textures.png at t = 0 ms
    python samples/tut05_textures.py --tci --time-ms 1500 --out frame.png
    python samples/tut05_textures.py --frames 30 --fps 15 --out frames/
    python samples/tut05_textures.py --gif tut05.gif --frames 60
    python samples/tut05_textures.py --window             # the SDK's window and message loop
    python samples/tut05_textures.py --window --frames 90 --gif tut05.gif   # the loop headless, 90 frames
"""

from __future__ import annotations

import math
import os
import sys

import numpy as np
from PIL import Image

from d3d9emu import *  # noqa: F403  (#include <d3dx9.h>, <windows.h>, <mmsystem.h>)
from d3d9emu import tutorial, win32  # the emulator's desktop: win32.simulate() scripts the clock and the keys

# #define SHOW_HOW_TO_USE_TCI (left undefined in the SDK: --tci defines it; see preprocess below)
SHOW_HOW_TO_USE_TCI = False

# -----------------------------------------------------------------------------
# Global variables
# -----------------------------------------------------------------------------
g_pD3D: LPDIRECT3D9 | None = NULL  # Used to create the D3DDevice
g_pd3dDevice: LPDIRECT3DDEVICE9 | None = NULL  # Our rendering device
g_pVB: LPDIRECT3DVERTEXBUFFER9 | None = NULL  # Buffer to hold vertices
g_pTexture: LPDIRECT3DTEXTURE9 | None = NULL  # Our texture

# A structure for our custom vertex type. We added texture coordinates.
# struct CUSTOMVERTEX { D3DXVECTOR3 position; D3DCOLOR color;
# #ifndef SHOW_HOW_TO_USE_TCI
#     FLOAT tu, tv;
# #endif
# };
CUSTOMVERTEX: np.dtype
# Our custom FVF, which describes our custom vertex structure
D3DFVF_CUSTOMVERTEX: int


def preprocess(show_how_to_use_tci: bool) -> None:
    """What the C preprocessor does with ``#define SHOW_HOW_TO_USE_TCI``: picks the vertex type and FVF of
    one branch (the other #ifdef blocks read SHOW_HOW_TO_USE_TCI where they stand)."""
    global SHOW_HOW_TO_USE_TCI, CUSTOMVERTEX, D3DFVF_CUSTOMVERTEX
    SHOW_HOW_TO_USE_TCI = show_how_to_use_tci
    if SHOW_HOW_TO_USE_TCI:  # #ifdef SHOW_HOW_TO_USE_TCI
        CUSTOMVERTEX = np.dtype([("position", "<f4", (3,)), ("color", "<u4")])
        D3DFVF_CUSTOMVERTEX = D3DFVF_XYZ | D3DFVF_DIFFUSE
    else:
        CUSTOMVERTEX = np.dtype([("position", "<f4", (3,)), ("color", "<u4"), ("tu", "<f4"), ("tv", "<f4")])
        D3DFVF_CUSTOMVERTEX = D3DFVF_XYZ | D3DFVF_DIFFUSE | D3DFVF_TEX1


preprocess(SHOW_HOW_TO_USE_TCI)

# The stand-in for the SDK's banana.bmp: its name, and its size (a power of two, so that D3DX loads it as
# it is, with the whole mip chain below it).
TEXTURE_FILE = "banana.bmp"
TEXTURE_SIZE = 128


def stand_in_texture() -> np.ndarray:
    """The stand-in banana peel, (128, 128, 3) uint8 RGB: yellow at the top shading to brown at the bottom,
    greener to the right, with soft brown stripes running down it every 32 texels (an original pattern)."""
    texels = np.arange(TEXTURE_SIZE, dtype=np.float64)
    down = texels[:, None] / (TEXTURE_SIZE - 1)  # 0 at the top row, 1 at the bottom
    across = texels[None, :] / (TEXTURE_SIZE - 1)
    stripe = (0.5 + 0.5 * np.cos(2 * np.pi * texels[None, :] / 32)) ** 2
    shade = 1.0 - 0.35 * stripe
    red = (240 - 90 * down) * shade
    green = (190 - 110 * down + 40 * across) * shade
    blue = (40 - 20 * down + 0 * across) * shade
    rgb = np.stack(np.broadcast_arrays(red, green, blue), axis=-1)
    return np.clip(np.rint(rgb), 0, 255).astype(np.uint8)


def write_stand_in_texture(path: str) -> None:
    """Writes the stand-in texture as a 24-bit BMP file."""
    Image.fromarray(stand_in_texture(), "RGB").save(path, format="BMP")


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

    # Turn off D3D lighting
    g_pd3dDevice.SetRenderState(D3DRS_LIGHTING, FALSE)

    # Turn on the zbuffer
    g_pd3dDevice.SetRenderState(D3DRS_ZENABLE, TRUE)

    return S_OK


def InitGeometry() -> int:
    """HRESULT InitGeometry(): creates the texture and the vertex buffer."""
    global g_pVB, g_pTexture
    # Not in the SDK: it ships banana.bmp beside the program; this port draws its own on first run.
    if not os.path.exists(TEXTURE_FILE) and not os.path.exists(os.path.join("..", TEXTURE_FILE)):
        write_stand_in_texture(TEXTURE_FILE)

    # Use D3DX to create a texture from a file based image
    # if( FAILED( D3DXCreateTextureFromFile( g_pd3dDevice, L"banana.bmp", &g_pTexture ) ) )
    try:
        g_pTexture = D3DXCreateTextureFromFile(g_pd3dDevice, TEXTURE_FILE)
    except D3DError:
        # If texture is not in current folder, try parent folder
        try:
            g_pTexture = D3DXCreateTextureFromFile(g_pd3dDevice, os.path.join("..", TEXTURE_FILE))
        except D3DError:
            MessageBox(NULL, "Could not find banana.bmp", "Textures.exe", MB_OK)
            return E_FAIL

    # Create the vertex buffer.
    g_pVB = g_pd3dDevice.CreateVertexBuffer(
        50 * 2 * sizeof(CUSTOMVERTEX), 0, D3DFVF_CUSTOMVERTEX, D3DPOOL_DEFAULT, NULL
    )  # ..., D3DPOOL_DEFAULT, &g_pVB, NULL )

    # Fill the vertex buffer. We are setting the tu and tv texture coordinates, which range from 0.0
    # to 1.0. Lock's record array names the fields after the FVF: color is `diffuse`, (tu, tv) `tex0`.
    pVertices = g_pVB.Lock(0, 0, 0)  # g_pVB->Lock( 0, 0, (void**)&pVertices, 0 )
    for i in range(50):
        theta = (2 * D3DX_PI * i) / (50 - 1)

        pVertices[2 * i + 0].position = D3DXVECTOR3(math.sin(theta), -1.0, math.cos(theta))
        pVertices[2 * i + 0].diffuse = 0xFFFFFFFF  # pVertices[2*i+0].color = 0xffffffff;
        if not SHOW_HOW_TO_USE_TCI:  # #ifndef SHOW_HOW_TO_USE_TCI
            pVertices[2 * i + 0].tex0 = (i / (50 - 1), 1.0)  # .tu = ((FLOAT)i)/(50-1); .tv = 1.0f;

        pVertices[2 * i + 1].position = D3DXVECTOR3(math.sin(theta), 1.0, math.cos(theta))
        pVertices[2 * i + 1].diffuse = 0xFF808080  # pVertices[2*i+1].color = 0xff808080;
        if not SHOW_HOW_TO_USE_TCI:  # #ifndef SHOW_HOW_TO_USE_TCI
            pVertices[2 * i + 1].tex0 = (i / (50 - 1), 0.0)  # .tu = ((FLOAT)i)/(50-1); .tv = 0.0f;
    g_pVB.Unlock()

    return S_OK


def Cleanup() -> None:
    """VOID Cleanup(): releases all previously initialized objects."""
    if g_pTexture is not None:
        g_pTexture.Release()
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
    D3DXMatrixRotationX(matWorld, timeGetTime() / 1000.0)
    g_pd3dDevice.SetTransform(D3DTS_WORLD, matWorld)

    # Set up our view matrix. A view matrix can be defined given an eye point, a point to
    # lookat, and a direction for which way is up. Here, we set the eye five units back along
    # the z-axis and up three units, look at the origin, and define "up" to be in the y-direction.
    vEyePt = D3DXVECTOR3(0.0, 3.0, -5.0)
    vLookatPt = D3DXVECTOR3(0.0, 0.0, 0.0)
    vUpVec = D3DXVECTOR3(0.0, 1.0, 0.0)
    matView = D3DXMATRIXA16()
    D3DXMatrixLookAtLH(matView, vEyePt, vLookatPt, vUpVec)
    g_pd3dDevice.SetTransform(D3DTS_VIEW, matView)

    # For the projection matrix, we set up a perspective transform (which transforms geometry
    # from 3D view space to 2D viewport space, with a perspective divide making objects smaller
    # in the distance). To build a perpsective transform, we need the field of view (1/4 pi is
    # common), the aspect ratio, and the near and far clipping planes.
    matProj = D3DXMATRIXA16()
    D3DXMatrixPerspectiveFovLH(matProj, D3DX_PI / 4, 1.0, 1.0, 100.0)
    g_pd3dDevice.SetTransform(D3DTS_PROJECTION, matProj)


def Render() -> None:
    """VOID Render(): draws the scene."""
    # Clear the backbuffer and the zbuffer
    g_pd3dDevice.Clear(0, None, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, D3DCOLOR_XRGB(0, 0, 255), 1.0, 0)

    # Begin the scene
    if SUCCEEDED(g_pd3dDevice.BeginScene()):
        # Setup the world, view, and projection matrices
        SetupMatrices()

        # Setup our texture. Using textures introduces the texture stage states, which govern
        # how textures get blended together (in the case of multiple textures) and lighting
        # information. In this case, we are modulating (blending) our texture with the diffuse
        # color of the vertices.
        g_pd3dDevice.SetTexture(0, g_pTexture)
        g_pd3dDevice.SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_MODULATE)
        g_pd3dDevice.SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TEXTURE)
        g_pd3dDevice.SetTextureStageState(0, D3DTSS_COLORARG2, D3DTA_DIFFUSE)
        g_pd3dDevice.SetTextureStageState(0, D3DTSS_ALPHAOP, D3DTOP_DISABLE)

        if SHOW_HOW_TO_USE_TCI:  # #ifdef SHOW_HOW_TO_USE_TCI
            # Note: to use D3D texture coordinate generation, use the stage state
            # D3DTSS_TEXCOORDINDEX, as shown below. In this example, we are using the position of
            # the vertex in camera space to generate texture coordinates. The tex coord index
            # (TCI) parameters are passed into a texture transform, which is a 4x4 matrix which
            # transforms the x,y,z TCI coordinates into tu, tv texture coordinates.

            # In this example, the texture matrix is setup to transform the texture from (-1,+1)
            # position coordinates to (0,1) texture coordinate space:
            #    tu =  0.5*x + 0.5
            #    tv = -0.5*y + 0.5
            mat = D3DXMATRIXA16()  # D3DXMATRIXA16 mat;
            mat._11 = 0.25; mat._12 = 0.00; mat._13 = 0.00; mat._14 = 0.00  # noqa: E702
            mat._21 = 0.00; mat._22 = -0.25; mat._23 = 0.00; mat._24 = 0.00  # noqa: E702
            mat._31 = 0.00; mat._32 = 0.00; mat._33 = 1.00; mat._34 = 0.00  # noqa: E702
            mat._41 = 0.50; mat._42 = 0.50; mat._43 = 0.00; mat._44 = 1.00  # noqa: E702

            g_pd3dDevice.SetTransform(D3DTS_TEXTURE0, mat)
            g_pd3dDevice.SetTextureStageState(0, D3DTSS_TEXTURETRANSFORMFLAGS, D3DTTFF_COUNT2)
            g_pd3dDevice.SetTextureStageState(0, D3DTSS_TEXCOORDINDEX, D3DTSS_TCI_CAMERASPACEPOSITION)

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
        "D3D Tutorial", "D3D Tutorial 05: Textures", WS_OVERLAPPEDWINDOW, 100, 100, 300, 300, NULL, NULL,
        wc.hInstance, NULL
    )

    # Initialize Direct3D
    if SUCCEEDED(InitD3D(hWnd)):
        # Create the scene geometry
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
    parser = tutorial.frame_arguments(__doc__.splitlines()[0])
    parser.add_argument(
        "--tci", action="store_true", help="#define SHOW_HOW_TO_USE_TCI (generated coordinates)"
    )
    args = parser.parse_args(argv)
    preprocess(args.tci)

    # CreateWindow( "D3D Tutorial", "D3D Tutorial 05: Textures", WS_OVERLAPPEDWINDOW, 100, 100, 300, 300, ...)
    return tutorial.run_tutorial(
        args,
        wWinMain,
        lambda hWnd: SUCCEEDED(InitD3D(hWnd)) and SUCCEEDED(InitGeometry()),
        render_frame,
        save_frame,
        Cleanup,
        "tut05_textures",
        lambda: ("SHOW_HOW_TO_USE_TCI" if SHOW_HOW_TO_USE_TCI else "texture coordinates in the vertices")
        + f", {g_pd3dDevice.emu.backend}",
    )


if __name__ == "__main__":
    sys.exit(main())
