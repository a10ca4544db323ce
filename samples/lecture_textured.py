"""The lecture's cube, textured: a wooden crate under the exercise's yellow directional and white point light.

The exercise's scene (samples/lecture_exercise.py) with a texture: each face of the cube carries texture
coordinates, stage 0 multiplies the texture by the lit colour (D3DTOP_MODULATE of D3DTA_TEXTURE and
D3DTA_DIFFUSE), and the specular highlight is added after the texture stages, so it stays white. The crate
texture is drawn in code into every mip level with LockRect, row by row through the locked Pitch. Written
with d3d9emu.d3dutil, the lecture's helper module, like the exercise; where the Python differs from the C++,
a comment shows the C++ line.

    python samples/lecture_textured.py                   # lecture_textured.png
    python samples/lecture_textured.py --time-ms 800 --out crate.png
    python samples/lecture_textured.py --gif crate.gif --frames 48
    python samples/lecture_textured.py --window          # WinMain: d3d::InitD3D, d3d::EnterMsgLoop(Display)
"""

from __future__ import annotations

import argparse
import sys

import numpy as np

import d3d9emu.d3dutil as d3d
from d3d9emu import *  # noqa: F403  (#include "d3dUtility.h")
from d3d9emu import win32  # the emulator's desktop: win32.simulate() scripts the clock and the keys

Width = 320
Height = 240

Device: LPDIRECT3DDEVICE9 | None = NULL  # IDirect3DDevice9* Device = 0;
VB: LPDIRECT3DVERTEXBUFFER9 | None = NULL  # IDirect3DVertexBuffer9* VB = 0;
IB: LPDIRECT3DINDEXBUFFER9 | None = NULL  # IDirect3DIndexBuffer9* IB = 0;
Tex: LPDIRECT3DTEXTURE9 | None = NULL  # IDirect3DTexture9* Tex = 0;
Angle = 0.0  # Display's `static float y`: the cube's turn about y, in radians

# The scene, kept in one place so the golden test can rebuild it for the real D3D9: the exercise's.
YELLOW_DIRECTION = (1.0, -1.0, 1.0)
WHITE_POSITION = (-2.0, 2.5, -3.0)
EYE = (3.0, 3.5, -5.0)
SPIN_RADIANS_PER_MS = 0.001
TEXTURE_SIZE = 64

# The crate's material: white, so that the texture gives the colour, with a small, tight highlight (the
# lecture's d3d::WHITE_MTRL, specular 1 and power 2, would wash the whole lit side out to the lights' colour).
# D3DMATERIAL9 CrateMtrl = d3d::InitMtrl(d3d::WHITE, d3d::WHITE, d3d::WHITE * 0.3f, d3d::BLACK, 16.0f);
CrateMtrl = d3d.InitMtrl(d3d.WHITE, d3d.WHITE, d3d.WHITE * 0.3, d3d.BLACK, 16.0)

# struct Vertex { float _x, _y, _z; float _nx, _ny, _nz; float _u, _v; };  (d3d::Vertex of the book)
Vertex = np.dtype([("position", "<f4", (3,)), ("normal", "<f4", (3,)), ("tex0", "<f4", (2,))])
# const DWORD Vertex::FVF = D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_TEX1;
FVF = D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_TEX1

# Each face: its normal and its four corners, clockwise seen from outside; the corners take the texture's
# (u, v) = (0, 1), (0, 0), (1, 0), (1, 1), so that the crate stands upright on every side face.
CUBE_FACES = (
    ((0, 0, -1), ((-1, -1, -1), (-1, 1, -1), (1, 1, -1), (1, -1, -1))),  # front
    ((0, 0, 1), ((1, -1, 1), (1, 1, 1), (-1, 1, 1), (-1, -1, 1))),  # back
    ((0, 1, 0), ((-1, 1, -1), (-1, 1, 1), (1, 1, 1), (1, 1, -1))),  # top
    ((0, -1, 0), ((-1, -1, 1), (-1, -1, -1), (1, -1, -1), (1, -1, 1))),  # bottom
    ((-1, 0, 0), ((-1, -1, 1), (-1, 1, 1), (-1, 1, -1), (-1, -1, -1))),  # left
    ((1, 0, 0), ((1, -1, -1), (1, 1, -1), (1, 1, 1), (1, -1, 1))),  # right
)
FACE_UV = ((0, 1), (0, 0), (1, 0), (1, 1))
CUBE_VERTICES = np.array(
    [(xyz, normal, uv) for normal, corners in CUBE_FACES for xyz, uv in zip(corners, FACE_UV, strict=True)],
    dtype=Vertex,
)
# Two clockwise triangles per face (D3D9 culls counter-clockwise ones by default).
CUBE_INDICES = np.array([[4 * f, 4 * f + 1, 4 * f + 2, 4 * f, 4 * f + 2, 4 * f + 3] for f in range(6)],
                        dtype=np.uint16).reshape(-1)  # fmt: skip


def crate_texels(size: int = TEXTURE_SIZE) -> np.ndarray:
    """The crate's most detailed level, (size, size, 3) uint8 RGB: planks with dark seams inside a frame,
    and a diagonal brace from the bottom left to the top right (an original pattern)."""
    y, x = np.mgrid[0:size, 0:size].astype(np.float64) / (size - 1)
    grain = 0.9 + 0.1 * np.sin(2 * np.pi * (7 * x + 2 * np.sin(2 * np.pi * 3 * y)))
    wood = np.stack([200 * grain, 140 * grain, 70 * grain], axis=-1)
    frame = (np.minimum(np.minimum(x, 1 - x), np.minimum(y, 1 - y)) < 0.11)
    brace = np.abs(x + y - 1) < 0.09
    seam = (np.abs((y * 4) - np.rint(y * 4)) < 0.04) & ~frame & ~brace
    wood[frame | brace] *= 0.78
    wood[seam] *= 0.45
    return np.clip(np.rint(wood), 0, 255).astype(np.uint8)


def next_level(texels: np.ndarray) -> np.ndarray:
    """The level below: each texel the mean of the 2 x 2 above it (a box filter, as D3DX's default)."""
    wide = texels.astype(np.uint16)
    if wide.shape[0] == 1:  # a level one texel high: the texel stands for both rows
        wide = wide.repeat(2, axis=0)
    if wide.shape[1] == 1:
        wide = wide.repeat(2, axis=1)
    h, w = wide.shape[0] // 2, wide.shape[1] // 2
    return ((wide.reshape(h, 2, w, 2, 3).sum(axis=(1, 3)) + 2) // 4).astype(np.uint8)


def crate_levels(count: int) -> list[np.ndarray]:
    """The crate's first ``count`` mip levels as D3DCOLORs, (h, w) uint32 each, level 0 first."""
    levels, texels = [], crate_texels()
    for _ in range(count):
        r, g, b = (texels[..., c].astype(np.uint32) for c in range(3))
        levels.append(0xFF000000 | (r << 16) | (g << 8) | b)  # D3DCOLOR_XRGB(r, g, b)
        texels = next_level(texels)
    return levels


def FillTexture(texture: IDirect3DTexture9) -> None:
    """Draws the crate into every level: LockRect(level), then one row of DWORD texels every Pitch bytes."""
    for level, texels in enumerate(crate_levels(texture.GetLevelCount())):
        rect = texture.LockRect(level, NULL, 0)  # D3DLOCKED_RECT rect; texture->LockRect(level, &rect, 0, 0);
        height, width = texels.shape
        rows = rect.pBits.view(np.uint32)  # DWORD* row = (DWORD*)((BYTE*)rect.pBits + y * rect.Pitch);
        for y in range(height):
            rows[y, :width] = texels[y]  # for (x...) row[x] = ...;
        texture.UnlockRect(level)


def Setup() -> bool:
    """bool Setup(): creates the cube, its texture, the lights and the camera."""
    global VB, IB, Tex
    # The cube: 24 vertices (four per face, each with the face's normal) and 36 indices.
    VB = Device.CreateVertexBuffer(24 * sizeof(Vertex), D3DUSAGE_WRITEONLY, FVF, D3DPOOL_MANAGED, NULL)
    v = VB.Lock(0, 0, 0)  # Vertex* v; VB->Lock(0, 0, (void**)&v, 0);
    v[:] = CUBE_VERTICES
    VB.Unlock()
    IB = Device.CreateIndexBuffer(
        36 * 2, D3DUSAGE_WRITEONLY, D3DFMT_INDEX16, D3DPOOL_MANAGED, NULL
    )  # Device->CreateIndexBuffer(36 * sizeof(WORD), ..., &IB, 0);
    i = IB.Lock(0, 0, 0)  # WORD* i = 0; IB->Lock(0, 0, (void**)&i, 0);
    i[:] = CUBE_INDICES
    IB.Unlock()

    # The texture: a whole mip chain (Levels 0), filled level by level.
    Tex = Device.CreateTexture(TEXTURE_SIZE, TEXTURE_SIZE, 0, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, NULL)
    FillTexture(Tex)
    Device.SetTexture(0, Tex)
    # Stage 0: texture times the lit colour (the defaults say so too; written out as the lecture does).
    Device.SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_MODULATE)
    Device.SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TEXTURE)
    Device.SetTextureStageState(0, D3DTSS_COLORARG2, D3DTA_DIFFUSE)
    Device.SetSamplerState(0, D3DSAMP_MAGFILTER, D3DTEXF_LINEAR)
    Device.SetSamplerState(0, D3DSAMP_MINFILTER, D3DTEXF_LINEAR)
    Device.SetSamplerState(0, D3DSAMP_MIPFILTER, D3DTEXF_POINT)

    # The exercise's lights: a yellow directional light and a white point light.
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
    d3d.Release(VB)  # d3d::Release<IDirect3DVertexBuffer9*>(VB);
    d3d.Release(IB)
    d3d.Release(Tex)  # d3d::Release<IDirect3DTexture9*>(Tex);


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
        Device.SetMaterial(CrateMtrl)  # Device->SetMaterial(&CrateMtrl);
        Device.SetStreamSource(0, VB, 0, sizeof(Vertex))
        Device.SetIndices(IB)
        Device.SetFVF(FVF)
        Device.DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, 0, 24, 0, 12)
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
    parser.add_argument("--out", default="lecture_textured.png")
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
