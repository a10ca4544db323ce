"""Tutorial 6 "Meshes" of the DirectX 9 SDK, ported line for line to d3d9emu.

Loads a mesh and its materials from a .x file with D3DXLoadMeshFromX, creates a texture per material with
D3DXCreateTextureFromFile, and draws it subset by subset (SetMaterial, SetTexture, DrawSubset), turning
about the y axis, lit by the white ambient light alone (each material's Ambient is set to its Diffuse).
Where the Python differs from the C++, a comment shows the C++ line.

The SDK's Tiger.x and tiger.bmp may not be redistributed: on first run the sample writes stand-ins of its
own in the current folder, a low-poly tiger of boxes (Tiger.x: one Mesh in a Frame turned half about y,
with MeshNormals, MeshTextureCoords and a MeshMaterialList of a striped coat, black eyes and nose and a
pink tongue) and its coat (tiger.bmp), and loads them exactly as the SDK loads its files.

    python samples/tut06_meshes.py                      # tut06_meshes.png at t = 0 ms
    python samples/tut06_meshes.py --time-ms 1500 --out frame.png
    python samples/tut06_meshes.py --frames 30 --fps 15 --out frames/
    python samples/tut06_meshes.py --gif tut06.gif --frames 60
    python samples/tut06_meshes.py --window             # the SDK's window and message loop
"""

from __future__ import annotations

import copy
import os
import sys

import numpy as np
from PIL import Image

from d3d9emu import *  # noqa: F403  (#include <d3dx9.h>, <windows.h>, <mmsystem.h>)
from d3d9emu import tutorial, win32  # the emulator's desktop: win32.simulate() scripts the clock and the keys

# -----------------------------------------------------------------------------
# Global variables
# -----------------------------------------------------------------------------
g_pD3D: LPDIRECT3D9 | None = NULL  # Used to create the D3DDevice
g_pd3dDevice: LPDIRECT3DDEVICE9 | None = NULL  # Our rendering device

g_pMesh: ID3DXMesh | None = NULL  # Our mesh object in sysmem
g_pMeshMaterials: list[D3DMATERIAL9] | None = NULL  # Materials for our mesh
g_pMeshTextures: list[IDirect3DTexture9 | None] | None = NULL  # Textures for our mesh
g_dwNumMaterials: int = 0  # Number of mesh materials

# --- the stand-ins for the SDK's Tiger.x and tiger.bmp (not in the SDK) ---------------------------------
MESH_FILE = "Tiger.x"
TEXTURE_FILE = "tiger.bmp"
TEXTURE_SIZE = 128

# The tiger's boxes: (centre, half sizes, material); +z is the head's end, y up, about 1.6 long.
TIGER_BOXES = [
    ((0.0, 0.0, 0.0), (0.35, 0.3, 0.7), 0),  # body
    ((0.0, 0.22, 0.85), (0.28, 0.26, 0.25), 0),  # head
    ((0.0, 0.12, 1.14), (0.13, 0.1, 0.06), 2),  # nose
    ((0.0, 0.0, 1.12), (0.1, 0.04, 0.06), 3),  # tongue
    ((-0.14, 0.3, 1.1), (0.05, 0.05, 0.02), 1),  # left eye
    ((0.14, 0.3, 1.1), (0.05, 0.05, 0.02), 1),  # right eye
    ((-0.2, 0.52, 0.78), (0.07, 0.07, 0.05), 0),  # left ear
    ((0.2, 0.52, 0.78), (0.07, 0.07, 0.05), 0),  # right ear
    ((-0.22, -0.5, 0.5), (0.1, 0.25, 0.1), 0),  # legs
    ((0.22, -0.5, 0.5), (0.1, 0.25, 0.1), 0),
    ((-0.22, -0.5, -0.5), (0.1, 0.25, 0.1), 0),
    ((0.22, -0.5, -0.5), (0.1, 0.25, 0.1), 0),
    ((0.0, 0.2, -0.95), (0.05, 0.05, 0.3), 0),  # tail
]
# faceColor, power, specularColor, emissiveColor, texture of each material (0: the striped coat)
TIGER_MATERIALS = [
    ((1.0, 1.0, 1.0, 1.0), 10.0, (0.2, 0.2, 0.2), (0.0, 0.0, 0.0), TEXTURE_FILE),
    ((0.05, 0.05, 0.05, 1.0), 40.0, (1.0, 1.0, 1.0), (0.0, 0.0, 0.0), None),
    ((0.25, 0.12, 0.1, 1.0), 5.0, (0.0, 0.0, 0.0), (0.1, 0.0, 0.0), None),
    ((0.9, 0.45, 0.5, 1.0), 5.0, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), None),
]
# A box's 6 sides as (normal, 4 corners as signs of the half sizes), each wound clockwise seen from outside.
BOX_SIDES = [
    ((-1, 0, 0), [(-1, -1, -1), (-1, -1, 1), (-1, 1, 1), (-1, 1, -1)]),
    ((1, 0, 0), [(1, -1, 1), (1, -1, -1), (1, 1, -1), (1, 1, 1)]),
    ((0, -1, 0), [(-1, -1, 1), (-1, -1, -1), (1, -1, -1), (1, -1, 1)]),
    ((0, 1, 0), [(-1, 1, -1), (-1, 1, 1), (1, 1, 1), (1, 1, -1)]),
    ((0, 0, -1), [(1, -1, -1), (-1, -1, -1), (-1, 1, -1), (1, 1, -1)]),
    ((0, 0, 1), [(-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)]),
]


def _number(value: float) -> str:
    return f"{value:.6f}"


def stand_in_mesh() -> str:
    """The stand-in Tiger.x as text: one Mesh of boxes sharing their 8 corners per box (MeshNormals gives
    each side its own normal, so D3DX splits the corners), texture coordinates projected from the side
    (u along z, v down y), inside a Frame turned half about y (the head faces -z, towards the camera)."""
    positions, uvs, faces, normals, face_normals, materials = [], [], [], [], [], []
    for (cx, cy, cz), (hx, hy, hz), material in TIGER_BOXES:
        base = len(positions)
        corners = [(sx, sy, sz) for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]
        for sx, sy, sz in corners:
            x, y, z = cx + sx * hx, cy + sy * hy, cz + sz * hz
            positions.append((x, y, z))
            uvs.append((0.5 + 0.6 * z + 0.3 * x, 0.5 - 0.8 * y))
        for normal, quad in BOX_SIDES:
            faces.append([base + corners.index(corner) for corner in quad])
            face_normals.append([len(normals)] * 4)
            normals.append(normal)
            materials.append(material)
    out = [
        "xof 0303txt 0032",
        "",
        "Frame Tiger {",
        " FrameTransformMatrix {",
        "  -1.000000, 0.000000, 0.000000, 0.000000,",
        "  0.000000, 1.000000, 0.000000, 0.000000,",
        "  0.000000, 0.000000, -1.000000, 0.000000,",
        "  0.000000, 0.000000, 0.000000, 1.000000;;",
        " }",
        " Mesh tiger {",
        f"  {len(positions)};",
    ]
    out.append(",\n".join(f"  {_number(x)}; {_number(y)}; {_number(z)};" for x, y, z in positions) + ";")
    out.append(f"  {len(faces)};")
    out.append(",\n".join(f"  4;{','.join(map(str, f))};" for f in faces) + ";")
    out += ["  MeshNormals {", f"   {len(normals)};"]
    out.append(",\n".join(f"   {_number(x)}; {_number(y)}; {_number(z)};" for x, y, z in normals) + ";")
    out.append(f"   {len(face_normals)};")
    out.append(",\n".join(f"   4;{','.join(map(str, f))};" for f in face_normals) + ";")
    out += ["  }", "  MeshTextureCoords {", f"   {len(uvs)};"]
    out.append(",\n".join(f"   {_number(u)}; {_number(v)};" for u, v in uvs) + ";")
    out += ["  }", "  MeshMaterialList {", f"   {len(TIGER_MATERIALS)};", f"   {len(materials)};"]
    out.append(",\n".join(f"   {m}" for m in materials) + ";;")
    for face, power, specular, emissive, texture in TIGER_MATERIALS:
        out += [
            "   Material {",
            f"    {'; '.join(map(_number, face))};;",
            f"    {_number(power)};",
            f"    {'; '.join(map(_number, specular))};;",
            f"    {'; '.join(map(_number, emissive))};;",
        ]
        if texture:
            out += ["    TextureFilename {", f'     "{texture}";', "    }"]
        out.append("   }")
    out += ["  }", " }", "}", ""]
    return "\n".join(out)


def stand_in_texture() -> np.ndarray:
    """The stand-in coat, (128, 128, 3) uint8 RGB: orange, paler towards the bottom, with dark wavy stripes
    every 16 texels across u (an original pattern)."""
    texels = np.arange(TEXTURE_SIZE, dtype=np.float64)
    down = texels[:, None] / (TEXTURE_SIZE - 1)
    across = texels[None, :]
    wave = across + 4.0 * np.sin(2 * np.pi * texels[:, None] / 40)
    stripe = ((wave % 16) < 4).astype(np.float64)
    red = (235 + 15 * down) * (1 - 0.85 * stripe)
    green = (120 + 70 * down) * (1 - 0.85 * stripe)
    blue = (30 + 90 * down**2) * (1 - 0.85 * stripe)
    rgb = np.stack(np.broadcast_arrays(red, green, blue), axis=-1)
    return np.clip(np.rint(rgb), 0, 255).astype(np.uint8)


def write_stand_ins(folder: str = ".") -> None:
    """Writes Tiger.x and tiger.bmp into ``folder``."""
    with open(os.path.join(folder, MESH_FILE), "w", newline="\n") as handle:
        handle.write(stand_in_mesh())
    Image.fromarray(stand_in_texture(), "RGB").save(os.path.join(folder, TEXTURE_FILE), format="BMP")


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

    # Turn on the zbuffer
    g_pd3dDevice.SetRenderState(D3DRS_ZENABLE, TRUE)

    # Turn on ambient lighting
    g_pd3dDevice.SetRenderState(D3DRS_AMBIENT, 0xFFFFFFFF)

    return S_OK


def InitGeometry() -> int:
    """HRESULT InitGeometry(): loads the mesh and builds the material and texture arrays."""
    global g_pMesh, g_pMeshMaterials, g_pMeshTextures, g_dwNumMaterials
    # Not in the SDK: it ships Tiger.x and tiger.bmp beside the program; this port writes its own.
    if not os.path.exists(MESH_FILE) and not os.path.exists(os.path.join("..", MESH_FILE)):
        write_stand_ins()

    # Load the mesh from the specified file
    # if( FAILED( D3DXLoadMeshFromX( L"Tiger.x", D3DXMESH_SYSTEMMEM, g_pd3dDevice, NULL,
    #                                &pD3DXMtrlBuffer, NULL, &g_dwNumMaterials, &g_pMesh ) ) )
    try:
        g_pMesh, _, pD3DXMtrlBuffer, g_dwNumMaterials = D3DXLoadMeshFromX(
            MESH_FILE, D3DXMESH_SYSTEMMEM, g_pd3dDevice
        )
    except D3DError:
        # If model is not in current folder, try parent folder
        try:
            g_pMesh, _, pD3DXMtrlBuffer, g_dwNumMaterials = D3DXLoadMeshFromX(
                "..\\" + MESH_FILE if os.name == "nt" else os.path.join("..", MESH_FILE),
                D3DXMESH_SYSTEMMEM,
                g_pd3dDevice,
            )  # L"..\\Tiger.x"
        except D3DError:
            MessageBox(NULL, "Could not find tiger.x", "Meshes.exe", MB_OK)
            return E_FAIL

    # We need to extract the material properties and texture names from the pD3DXMtrlBuffer
    d3dxMaterials = pD3DXMtrlBuffer  # ( D3DXMATERIAL* )pD3DXMtrlBuffer->GetBufferPointer();
    g_pMeshMaterials = [D3DMATERIAL9() for _ in range(g_dwNumMaterials)]  # new D3DMATERIAL9[...]
    g_pMeshTextures = [NULL] * g_dwNumMaterials  # new LPDIRECT3DTEXTURE9[g_dwNumMaterials]

    for i in range(g_dwNumMaterials):
        # Copy the material
        g_pMeshMaterials[i] = copy.copy(d3dxMaterials[i].MatD3D)  # a struct assignment copies

        # Set the ambient color for the material (D3DX does not do this)
        g_pMeshMaterials[i].Ambient = g_pMeshMaterials[i].Diffuse

        g_pMeshTextures[i] = NULL
        # if( d3dxMaterials[i].pTextureFilename != NULL && lstrlenA( d3dxMaterials[i].pTextureFilename ) > 0 )
        if d3dxMaterials[i].pTextureFilename is not None and len(d3dxMaterials[i].pTextureFilename) > 0:
            # Create the texture
            try:
                g_pMeshTextures[i] = D3DXCreateTextureFromFile(
                    g_pd3dDevice, d3dxMaterials[i].pTextureFilename
                )
            except D3DError:
                # If texture is not in current folder, try parent folder
                strPrefix = "..\\" if os.name == "nt" else "../"  # const CHAR* strPrefix = "..\\";
                strTexture = strPrefix + d3dxMaterials[i].pTextureFilename  # strcpy_s, strcat_s
                # If texture is still not found, display an error
                try:
                    g_pMeshTextures[i] = D3DXCreateTextureFromFile(g_pd3dDevice, strTexture)
                except D3DError:
                    MessageBox(NULL, "Could not find texture map", "Meshes.exe", MB_OK)

    # Done with the material buffer
    # pD3DXMtrlBuffer->Release();

    return S_OK


def Cleanup() -> None:
    """VOID Cleanup(): releases all previously initialized objects."""
    if g_pMeshMaterials is not None:
        pass  # delete[] g_pMeshMaterials;

    if g_pMeshTextures:
        for texture in g_pMeshTextures:
            if texture is not None:
                texture.Release()
    if g_pMesh is not None:
        g_pMesh.Release()
    if g_pd3dDevice is not None:
        g_pd3dDevice.Release()
    if g_pD3D is not None:
        g_pD3D.Release()


def SetupMatrices() -> None:
    """VOID SetupMatrices(): sets up the world, view, and projection transform matrices."""
    # Set up world matrix
    matWorld = D3DXMATRIXA16()
    D3DXMatrixRotationY(matWorld, timeGetTime() / 1000.0)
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

        # Meshes are divided into subsets, one for each material. Render them in a loop
        for i in range(g_dwNumMaterials):
            # Set the material and texture for this subset
            g_pd3dDevice.SetMaterial(g_pMeshMaterials[i])
            g_pd3dDevice.SetTexture(0, g_pMeshTextures[i])

            # Draw the mesh subset
            g_pMesh.DrawSubset(i)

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
        sizeof(WNDCLASSEX),
        CS_CLASSDC,
        MsgProc,
        0,
        0,
        GetModuleHandle(NULL),
        NULL,
        NULL,
        NULL,
        NULL,
        "D3D Tutorial",
        NULL,
    )  # WNDCLASSEX wc = { ... };
    RegisterClassEx(wc)

    # Create the application's window
    hWnd = CreateWindow(
        "D3D Tutorial",
        "D3D Tutorial 06: Meshes",
        WS_OVERLAPPEDWINDOW,
        100,
        100,
        300,
        300,
        NULL,
        NULL,
        wc.hInstance,
        NULL,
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
    args = tutorial.frame_arguments(__doc__.splitlines()[0]).parse_args(argv)

    # CreateWindow( "D3D Tutorial", "D3D Tutorial 06: Meshes", WS_OVERLAPPEDWINDOW, 100, 100, 300, 300, ...)
    return tutorial.run_tutorial(
        args,
        wWinMain,
        lambda hWnd: SUCCEEDED(InitD3D(hWnd)) and SUCCEEDED(InitGeometry()),
        render_frame,
        save_frame,
        Cleanup,
        "tut06_meshes",
        lambda: g_pd3dDevice.emu.backend,
    )


if __name__ == "__main__":
    sys.exit(main())
