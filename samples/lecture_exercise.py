"""The lighting lecture's exercise: a red cube lit by a yellow directional light and a white point light.

Written with d3d9emu.d3dutil, the lecture's helper module, so it reads like the C++ of the course
(``d3d::InitDirectionalLight``, ``d3d::RED_MTRL``, ``d3d::InitD3D``, ``d3d::EnterMsgLoop``). Where the Python
differs from the C++, a comment shows the C++ line. ``--window`` runs the book's WinMain (a real window where
a display exists; Escape or closing it quits).

    python samples/lecture_exercise.py                   # lecture_exercise.png
    python samples/lecture_exercise.py --time-ms 800 --out cube.png
    python samples/lecture_exercise.py --gif cube.gif --frames 48
    python samples/lecture_exercise.py --window          # WinMain: d3d::InitD3D, d3d::EnterMsgLoop(Display)
    python samples/lecture_exercise.py --window --frames 48 --gif cube.gif   # the loop headless
"""

from __future__ import annotations

import argparse
import sys

import d3d9emu.d3dutil as d3d
from d3d9emu import *  # noqa: F403  (#include "d3dUtility.h")
from d3d9emu import win32  # the emulator's desktop: win32.simulate() scripts the clock and the keys

Width = 320
Height = 240

Device: LPDIRECT3DDEVICE9 | None = NULL  # IDirect3DDevice9* Device = 0;
Box: LPD3DXMESH | None = NULL  # ID3DXMesh* Box = 0;
Angle = 0.0  # Display's `static float y`: the cube's turn about y, in radians

# The scene, kept in one place so the golden test can rebuild it for the real D3D9.
BOX_SIZE = 2.0
YELLOW_DIRECTION = (1.0, -1.0, 1.0)
WHITE_POSITION = (-2.0, 2.5, -3.0)
EYE = (3.0, 3.5, -5.0)
SPIN_RADIANS_PER_MS = 0.001


def Setup() -> bool:
    """bool Setup(): creates the cube, the lights and the camera."""
    global Box
    # D3DXCreateBox(Device, 2.0f, 2.0f, 2.0f, &Box, 0);
    Box = D3DXCreateBox(Device, BOX_SIZE, BOX_SIZE, BOX_SIZE, None)

    # A yellow directional light and a white point light.
    dir = D3DXVECTOR3(*YELLOW_DIRECTION)
    c = d3d.YELLOW
    dirLight = d3d.InitDirectionalLight(dir, c)  # d3d::InitDirectionalLight(&dir, &c);

    pos = D3DXVECTOR3(*WHITE_POSITION)
    w = d3d.WHITE
    pointLight = d3d.InitPointLight(pos, w)  # d3d::InitPointLight(&pos, &w);

    Device.SetLight(0, dirLight)  # Device->SetLight(0, &dirLight);
    Device.LightEnable(0, TRUE)
    Device.SetLight(1, pointLight)
    Device.LightEnable(1, TRUE)

    Device.SetRenderState(D3DRS_NORMALIZENORMALS, TRUE)
    Device.SetRenderState(D3DRS_SPECULARENABLE, TRUE)

    # The camera.
    position = D3DXVECTOR3(*EYE)
    target = D3DXVECTOR3(0.0, 0.0, 0.0)
    up = D3DXVECTOR3(0.0, 1.0, 0.0)
    V = D3DXMATRIX()
    D3DXMatrixLookAtLH(V, position, target, up)  # D3DXMatrixLookAtLH(&V, &position, &target, &up);
    Device.SetTransform(D3DTS_VIEW, V)

    proj = D3DXMATRIX()
    D3DXMatrixPerspectiveFovLH(proj, D3DX_PI * 0.25, Width / Height, 1.0, 1000.0)
    Device.SetTransform(D3DTS_PROJECTION, proj)
    return True


def Cleanup() -> None:
    """void Cleanup()"""
    d3d.Release(Box)  # d3d::Release<ID3DXMesh*>(Box);


def Display(timeDelta: float) -> bool:
    """bool Display(float timeDelta): turns the cube about y by the time since the last frame and draws it."""
    global Angle
    if Device:
        Angle += timeDelta * 1000.0 * SPIN_RADIANS_PER_MS
        world = D3DXMATRIX()
        D3DXMatrixRotationY(world, Angle)
        Device.SetTransform(D3DTS_WORLD, world)

        Device.Clear(0, NULL, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xFF000000, 1.0, 0)
        Device.BeginScene()
        Device.SetMaterial(d3d.RED_MTRL)  # Device->SetMaterial(&d3d::RED_MTRL);
        Box.DrawSubset(0)
        Device.EndScene()
        Device.Present(NULL, NULL, NULL, NULL)
    return True


def WinMain(hinstance: int, prevInstance: int | None, cmdLine: str, showCmd: int) -> int:
    """int WINAPI WinMain(HINSTANCE hinstance, HINSTANCE prevInstance, PSTR cmdLine, int showCmd)"""
    global Device
    # if(!d3d::InitD3D(hinstance, Width, Height, true, D3DDEVTYPE_HAL, &Device))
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


def main(argv: list[str] | None = None) -> int:
    global Device, Width, Height, Angle
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--time-ms", type=float, default=0.0)
    parser.add_argument("--frames", type=int, default=0)
    parser.add_argument("--fps", type=float, default=24.0)
    parser.add_argument("--out", default="lecture_exercise.png")
    parser.add_argument("--gif", default=None)
    parser.add_argument("--size", default=f"{Width}x{Height}")
    parser.add_argument("--window", action="store_true", help="run the book's WinMain (--frames: headless)")
    args = parser.parse_args(argv)
    Width, Height = (int(v) for v in args.size.lower().split("x"))
    Angle = 0.0
    if args.window:
        return run_window(args.frames, args.fps, args.gif)
    with win32.simulate():  # d3d::InitD3D makes a window: here a headless one, the frames drawn directly
        Device = d3d.InitD3D(GetModuleHandle(NULL), Width, Height, True, D3DDEVTYPE_HAL)
        Setup()
        if args.gif:
            frames = []
            for k in range(max(args.frames, 1)):
                Display(args.time_ms / 1000.0 if k == 0 else 1.0 / args.fps)
                frames.append(Device.GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO).to_image())
            frames[0].save(
                args.gif, save_all=True, append_images=frames[1:], duration=int(1000 / args.fps), loop=0
            )
            print(f"wrote {args.gif} ({len(frames)} frames)")
        else:
            Display(args.time_ms / 1000.0)
            D3DXSaveSurfaceToFile(
                args.out, D3DXIFF_PNG, Device.GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO), None, None
            )
            print(f"wrote {args.out} ({Width}x{Height}, {Device.emu.backend})")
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


if __name__ == "__main__":
    sys.exit(main())
