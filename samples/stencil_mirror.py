"""A teapot and its reflection in a wall mirror: the stencil buffer keeps the reflection inside the mirror.

A chapter-style sample of the stencil buffer. A lit teapot turns in front of a wall; a square of the wall
is a mirror. Each frame draws the scene as it is, then

1. marks the mirror's visible pixels in the stencil buffer: STENCILENABLE, STENCILFUNC ALWAYS, STENCILREF 1,
   STENCILPASS REPLACE, with colour writes (COLORWRITEENABLE 0) and depth writes off, so that only the
   stencil changes; where the teapot stands in front of the mirror the depth test fails and the stencil
   keeps its 0 (STENCILZFAIL KEEP);
2. clears the depth buffer (the reflection lies behind the wall, whose depths would hide it), and draws the
   teapot again through the mirror's plane, D3DXMatrixReflect, where the stencil equals 1 (STENCILFUNC
   EQUAL, STENCILPASS KEEP). A reflection turns clockwise triangles counter-clockwise, so culling is flipped
   to D3DCULL_CW for it; it is blended with the mirror's colour (SRCBLEND DESTCOLOR, DESTBLEND ZERO), which
   tints it as the glass would.

The device has a D24S8 depth-stencil buffer (d3d::InitD3D asks for it). Written with d3d9emu.d3dutil, the
book-style helper module; where the Python differs from the C++, a comment shows the C++ line.

    python samples/stencil_mirror.py                     # stencil_mirror.png at t = 0 ms
    python samples/stencil_mirror.py --time-ms 1500 --out mirror.png
    python samples/stencil_mirror.py --frames 30 --fps 15 --out frames/
    python samples/stencil_mirror.py --gif mirror.gif --frames 48
    python samples/stencil_mirror.py --window            # WinMain: d3d::InitD3D, d3d::EnterMsgLoop(Display)
"""

from __future__ import annotations

import argparse
import os
import sys

import numpy as np

import d3d9emu.d3dutil as d3d
from d3d9emu import *  # noqa: F403  (#include "d3dUtility.h")
from d3d9emu import win32  # the emulator's desktop: win32.simulate() scripts the clock and the keys

Width = 320
Height = 240

Device: LPDIRECT3DDEVICE9 | None = NULL  # IDirect3DDevice9* Device = 0;
VB: LPDIRECT3DVERTEXBUFFER9 | None = NULL  # the floor, the wall around the mirror, the mirror
Teapot: ID3DXMesh | None = NULL  # ID3DXMesh* Teapot = 0;
Angle = 0.0  # the teapot's turn about y, in radians

# The scene, kept in one place so that the golden scenes can rebuild it for the real D3D9.
SPIN_RADIANS_PER_S = 0.8
TEAPOT_SCALE = 0.5
TEAPOT_POSITION = (0.0, -0.25, -1.6)  # in front of the mirror, resting on the floor
EYE = (-2.2, 1.3, -5.5)
TARGET = (0.2, 0.1, 0.0)
LIGHT_DIRECTION = (0.4, -0.8, 0.6)
CLEAR_COLOR = 0xFF202838

# The mirror lies in the wall's plane z = 0 and faces the camera (-z): D3DXPLANE(a, b, c, d), a x + b y +
# c z + d = 0.
MIRROR_PLANE = (0.0, 0.0, 1.0, 0.0)
MIRROR_RECT = (-1.1, -0.6, 1.1, 1.3)  # x0, y0, x1, y1 on the wall
WALL_RECT = (-3.0, -0.6, 3.0, 2.2)
FLOOR_Y = -0.6
FLOOR_NEAR_Z = -5.0

WallMtrl = d3d.InitMtrl(d3d.WHITE * 0.6, d3d.WHITE * 0.6, d3d.BLACK, d3d.BLACK, 0.0)
FloorMtrl = d3d.InitMtrl(
    D3DXCOLOR(0.35, 0.3, 0.25, 1.0), D3DXCOLOR(0.55, 0.45, 0.35, 1.0), d3d.BLACK, d3d.BLACK, 0.0
)
# The mirror: a pale blue glass; its colour is what the reflection is multiplied by.
MirrorMtrl = d3d.InitMtrl(
    D3DXCOLOR(0.6, 0.7, 0.8, 1.0), D3DXCOLOR(0.7, 0.8, 0.9, 1.0), d3d.BLACK, d3d.BLACK, 0.0
)
TeapotMtrl = d3d.InitMtrl(d3d.YELLOW * 0.4, d3d.YELLOW, d3d.BLACK, d3d.BLACK, 0.0)

# struct Vertex { float _x, _y, _z; float _nx, _ny, _nz; };
Vertex = np.dtype([("position", "<f4", (3,)), ("normal", "<f4", (3,))])
# const DWORD Vertex::FVF = D3DFVF_XYZ | D3DFVF_NORMAL;
FVF = D3DFVF_XYZ | D3DFVF_NORMAL


def quad(x0: float, y0: float, x1: float, y1: float, z: float = 0.0) -> list[tuple[float, float, float]]:
    """Two clockwise triangles (seen from -z) of the wall-plane rectangle (x0, y0)-(x1, y1) at depth z."""
    a, b, c, d = (x0, y0, z), (x0, y1, z), (x1, y1, z), (x1, y0, z)
    return [a, b, c, a, c, d]


def scene_vertices() -> tuple[np.ndarray, dict[str, tuple[int, int]]]:
    """The floor, the four pieces of wall around the mirror and the mirror, as triangle lists, and each
    part's (first vertex, triangle count)."""
    mx0, my0, mx1, my1 = MIRROR_RECT
    wx0, wy0, wx1, wy1 = WALL_RECT
    floor = [(wx0, FLOOR_Y, FLOOR_NEAR_Z), (wx0, FLOOR_Y, 0.0), (wx1, FLOOR_Y, 0.0),
             (wx0, FLOOR_Y, FLOOR_NEAR_Z), (wx1, FLOOR_Y, 0.0), (wx1, FLOOR_Y, FLOOR_NEAR_Z)]  # fmt: skip
    wall = quad(wx0, wy0, mx0, wy1) + quad(mx1, wy0, wx1, wy1) + quad(mx0, my1, mx1, wy1)
    if my0 > wy0:
        wall += quad(mx0, wy0, mx1, my0)
    mirror = quad(mx0, my0, mx1, my1)
    parts = {}
    rows: list[tuple[tuple[float, float, float], tuple[float, float, float]]] = []
    for name, corners, normal in (("floor", floor, (0.0, 1.0, 0.0)), ("wall", wall, (0.0, 0.0, -1.0)),
                                  ("mirror", mirror, (0.0, 0.0, -1.0))):  # fmt: skip
        parts[name] = (len(rows), len(corners) // 3)
        rows += [(xyz, normal) for xyz in corners]
    return np.array(rows, dtype=Vertex), parts


SCENE_VERTICES, PARTS = scene_vertices()


def TeapotWorld(angle: float) -> D3DXMATRIX:
    """The teapot's world matrix: scaled, turned by ``angle`` about y, moved to TEAPOT_POSITION."""
    S = D3DXMATRIX()
    D3DXMatrixScaling(S, TEAPOT_SCALE, TEAPOT_SCALE, TEAPOT_SCALE)
    R = D3DXMATRIX()
    D3DXMatrixRotationY(R, angle)
    T = D3DXMATRIX()
    D3DXMatrixTranslation(T, *TEAPOT_POSITION)
    return S * R * T  # D3DXMATRIX W = S * R * T;


def ReflectedWorld(angle: float) -> D3DXMATRIX:
    """The reflection's world matrix: the teapot's, then the reflection through the mirror's plane."""
    plane = D3DXPLANE(*MIRROR_PLANE)  # D3DXPLANE plane(0.0f, 0.0f, 1.0f, 0.0f);
    R = D3DXMATRIX()
    D3DXMatrixReflect(R, plane)  # D3DXMatrixReflect(&R, &plane);
    return TeapotWorld(angle) * R


def Setup() -> bool:
    """bool Setup(): creates the teapot and the room's vertex buffer, the light and the camera."""
    global VB, Teapot
    Teapot = D3DXCreateTeapot(Device)  # D3DXCreateTeapot(Device, &Teapot, 0);

    count = len(SCENE_VERTICES)
    VB = Device.CreateVertexBuffer(count * sizeof(Vertex), 0, FVF, D3DPOOL_MANAGED, NULL)
    v = VB.Lock(0, 0, 0)  # Vertex* v = 0; VB->Lock(0, 0, (void**)&v, 0);
    v[:] = SCENE_VERTICES
    VB.Unlock()

    dir = D3DXVECTOR3(*LIGHT_DIRECTION)
    light = d3d.InitDirectionalLight(dir, d3d.WHITE)  # d3d::InitDirectionalLight(&dir, &d3d::WHITE);
    Device.SetLight(0, light)
    Device.LightEnable(0, TRUE)
    Device.SetRenderState(D3DRS_NORMALIZENORMALS, TRUE)  # the teapot is scaled: renormalise its normals

    position = D3DXVECTOR3(*EYE)
    target = D3DXVECTOR3(*TARGET)
    up = D3DXVECTOR3(0.0, 1.0, 0.0)
    V = D3DXMATRIX()
    D3DXMatrixLookAtLH(V, position, target, up)
    Device.SetTransform(D3DTS_VIEW, V)

    proj = D3DXMATRIX()
    D3DXMatrixPerspectiveFovLH(proj, D3DX_PI * 0.25, Width / Height, 1.0, 100.0)
    Device.SetTransform(D3DTS_PROJECTION, proj)
    return True


def Cleanup() -> None:
    """void Cleanup()"""
    d3d.Release(VB)
    d3d.Release(Teapot)


def RenderScene() -> None:
    """Draws the floor, the wall, the mirror and the teapot as they are."""
    I = D3DXMATRIX()
    D3DXMatrixIdentity(I)
    Device.SetTransform(D3DTS_WORLD, I)
    Device.SetStreamSource(0, VB, 0, sizeof(Vertex))
    Device.SetFVF(FVF)
    for name, material in (("floor", FloorMtrl), ("wall", WallMtrl), ("mirror", MirrorMtrl)):
        first, triangles = PARTS[name]
        Device.SetMaterial(material)
        Device.DrawPrimitive(D3DPT_TRIANGLELIST, first, triangles)

    Device.SetTransform(D3DTS_WORLD, TeapotWorld(Angle))
    Device.SetMaterial(TeapotMtrl)
    Teapot.DrawSubset(0)


def RenderMirror() -> None:
    """Marks the mirror's visible pixels in the stencil buffer, then draws the teapot's reflection there."""
    # Pass 1: the mirror into the stencil buffer only.
    Device.SetRenderState(D3DRS_STENCILENABLE, TRUE)
    Device.SetRenderState(D3DRS_STENCILFUNC, D3DCMP_ALWAYS)
    Device.SetRenderState(D3DRS_STENCILREF, 0x1)
    Device.SetRenderState(D3DRS_STENCILMASK, 0xFFFFFFFF)
    Device.SetRenderState(D3DRS_STENCILWRITEMASK, 0xFFFFFFFF)
    Device.SetRenderState(D3DRS_STENCILZFAIL, D3DSTENCILOP_KEEP)  # hidden by the teapot: stays 0
    Device.SetRenderState(D3DRS_STENCILFAIL, D3DSTENCILOP_KEEP)
    Device.SetRenderState(D3DRS_STENCILPASS, D3DSTENCILOP_REPLACE)
    Device.SetRenderState(D3DRS_COLORWRITEENABLE, 0)  # the back buffer keeps the mirror drawn already
    Device.SetRenderState(D3DRS_ZWRITEENABLE, FALSE)

    I = D3DXMATRIX()
    D3DXMatrixIdentity(I)
    Device.SetTransform(D3DTS_WORLD, I)
    Device.SetStreamSource(0, VB, 0, sizeof(Vertex))
    Device.SetFVF(FVF)
    first, triangles = PARTS["mirror"]
    Device.DrawPrimitive(D3DPT_TRIANGLELIST, first, triangles)

    # Pass 2: the reflection where the stencil is 1, over a cleared depth buffer.
    Device.SetRenderState(D3DRS_ZWRITEENABLE, TRUE)
    Device.SetRenderState(D3DRS_COLORWRITEENABLE, COLORWRITE_ALL)
    Device.SetRenderState(D3DRS_STENCILFUNC, D3DCMP_EQUAL)
    Device.SetRenderState(D3DRS_STENCILPASS, D3DSTENCILOP_KEEP)
    Device.Clear(0, NULL, D3DCLEAR_ZBUFFER, 0, 1.0, 0)

    Device.SetRenderState(D3DRS_ALPHABLENDENABLE, TRUE)
    Device.SetRenderState(D3DRS_SRCBLEND, D3DBLEND_DESTCOLOR)  # reflection x mirror
    Device.SetRenderState(D3DRS_DESTBLEND, D3DBLEND_ZERO)
    Device.SetRenderState(D3DRS_CULLMODE, D3DCULL_CW)  # the reflection's triangles wind the other way

    Device.SetTransform(D3DTS_WORLD, ReflectedWorld(Angle))
    Device.SetMaterial(TeapotMtrl)
    Teapot.DrawSubset(0)

    Device.SetRenderState(D3DRS_ALPHABLENDENABLE, FALSE)
    Device.SetRenderState(D3DRS_STENCILENABLE, FALSE)
    Device.SetRenderState(D3DRS_CULLMODE, D3DCULL_CCW)


# D3DCOLORWRITEENABLE_RED | GREEN | BLUE | ALPHA: D3DRS_COLORWRITEENABLE's default
COLORWRITE_ALL = (
    D3DCOLORWRITEENABLE_RED | D3DCOLORWRITEENABLE_GREEN | D3DCOLORWRITEENABLE_BLUE | D3DCOLORWRITEENABLE_ALPHA
)


def Display(timeDelta: float) -> bool:
    """bool Display(float timeDelta): turns the teapot by the time since the last frame, draws the scene and
    then its reflection."""
    global Angle
    if Device:
        Angle += timeDelta * SPIN_RADIANS_PER_S
        Device.Clear(0, NULL, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER | D3DCLEAR_STENCIL, CLEAR_COLOR, 1.0, 0)
        Device.BeginScene()
        RenderScene()
        RenderMirror()
        Device.EndScene()
        Device.Present(NULL, NULL, NULL, NULL)
    return True


def WinMain(hinstance: int, prevInstance: int | None, cmdLine: str, showCmd: int) -> int:
    """int WINAPI WinMain(HINSTANCE hinstance, HINSTANCE prevInstance, PSTR cmdLine, int showCmd)"""
    global Device
    Device = d3d.InitD3D(hinstance, Width, Height, True, D3DDEVTYPE_HAL)
    if not Device:
        MessageBox(0, "InitD3D() - FAILED", 0, 0)
        return 0
    if not Setup():
        MessageBox(0, "Setup() - FAILED", 0, 0)
        return 0
    d3d.EnterMsgLoop(Display)
    Cleanup()
    Device.Release()
    return 0


def run_window(frames: int, fps: float, gif: str | None) -> int:
    """The book's WinMain: in a real window (0 frames: until Escape or the window is closed), or for
    ``frames`` frames of a scripted clock at ``fps``, headless, the frames written to ``gif``."""
    if not frames:
        return WinMain(GetModuleHandle(NULL), NULL, "", SW_SHOWDEFAULT)
    with win32.simulate(frames=frames, fps=fps, record=bool(gif)) as desktop:
        code = WinMain(GetModuleHandle(NULL), NULL, "", SW_SHOWDEFAULT)
    if gif:
        desktop.frames[0].save(gif, save_all=True, append_images=desktop.frames[1:],
                               duration=int(1000 / fps), loop=0)  # fmt: skip
        print(f"wrote {gif} ({len(desktop.frames)} frames of the message loop)")
    return code


def main(argv: list[str] | None = None) -> int:
    """Renders the asked frames headless, or with --window runs the book's WinMain."""
    global Device, Width, Height, Angle
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--time-ms", type=float, default=0.0, help="the time of the (first) frame")
    parser.add_argument("--frames", type=int, default=0, help="render this many frames from --time-ms")
    parser.add_argument("--fps", type=float, default=24.0, help="frames per second of --frames/--gif")
    parser.add_argument("--out", default=None, help="PNG path (one frame) or folder (--frames)")
    parser.add_argument("--gif", default=None, help="write the frames as an animated GIF")
    parser.add_argument("--size", default=f"{Width}x{Height}", help="back buffer WxH")
    parser.add_argument("--backend", default=None, help='"gl" (default) or "reference"')
    parser.add_argument("--window", action="store_true", help="run the book's WinMain (--frames: headless)")
    args = parser.parse_args(argv)
    Width, Height = (int(v) for v in args.size.lower().split("x"))
    Angle = 0.0
    if args.backend:
        os.environ["D3D9EMU_BACKEND"] = args.backend
    if args.window:
        return run_window(args.frames, args.fps, args.gif)
    with win32.simulate():  # d3d::InitD3D makes a window: here a headless one, the frames drawn directly
        Device = d3d.InitD3D(GetModuleHandle(NULL), Width, Height, True, D3DDEVTYPE_HAL)
        if not Device or not Setup():
            return 1
        count = max(args.frames, 1)
        frames = []
        if args.frames and args.out:
            os.makedirs(args.out, exist_ok=True)
        for k in range(count):
            Display(args.time_ms / 1000.0 if k == 0 else 1.0 / args.fps)
            back = Device.GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO)
            if args.gif:
                frames.append(back.to_image())
            if args.frames and args.out:
                D3DXSaveSurfaceToFile(os.path.join(args.out, f"mirror_{k:04d}.png"), D3DXIFF_PNG, back, None,
                                      None)  # fmt: skip
            elif not args.gif or args.out:
                path = args.out or "stencil_mirror.png"
                D3DXSaveSurfaceToFile(path, D3DXIFF_PNG, back, None, None)
                print(f"wrote {path} (t = {args.time_ms:g} ms, {Width}x{Height}, {Device.emu.backend})")
        if args.gif:
            frames[0].save(
                args.gif, save_all=True, append_images=frames[1:], duration=int(1000 / args.fps), loop=0
            )
            print(f"wrote {args.gif} ({len(frames)} frames)")
        if args.frames and args.out:
            print(f"wrote {count} frames to {args.out}")
        Cleanup()
        Device.Release()
    return 0


if __name__ == "__main__":
    sys.exit(main())
