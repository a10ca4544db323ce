"""A particle fountain drawn as point sprites: a few hundred textured, additively blended points.

A chapter-style sample of particle systems. Each particle is one vertex of a D3DPT_POINTLIST; the device
makes each into a square sprite (D3DRS_POINTSPRITEENABLE) covered by the whole texture, a soft round blob
drawn in code with LockRect. D3DRS_POINTSCALEENABLE sizes the sprites by distance, as D3D9 computes it:
the screen size is Vh * POINTSIZE * sqrt(1 / (A + B De + C De^2)) with De the distance from the eye and
Vh the viewport's height; with A = B = 0 and C = 1 the size falls as 1 / De, as a real object's would.
D3DRS_POINTSIZE_MIN keeps far sprites at least 2 pixels wide and POINTSIZE_MAX bounds the near ones.

The particles are additive light (SRCBLEND SRCALPHA, DESTBLEND ONE): their order does not matter, so they
are not sorted, and they test depth against the floor but do not write it (ZWRITEENABLE FALSE), or the
square corners of near sprites would hide the particles behind them.

The fountain is a pure function of time: particle i, drawn once from a seeded generator (srand(Seed) and
d3d::GetRandomFloat, the book's helpers), has a launch velocity, a colour and a phase; at time t its age
is (t + phase) modulo its lifetime, and it lies where a ball thrown from the nozzle at that velocity lies
after that age under gravity, fading as it ages. Written with d3d9emu.d3dutil; where the Python differs
from the C++, a comment shows the C++ line.

    python samples/point_sprites.py                      # point_sprites.png at t = 0 ms
    python samples/point_sprites.py --time-ms 1500 --out fountain.png
    python samples/point_sprites.py --frames 30 --fps 15 --out frames/
    python samples/point_sprites.py --gif fountain.gif --frames 48
    python samples/point_sprites.py --window             # WinMain: d3d::InitD3D, d3d::EnterMsgLoop(Display)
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

Device: LPDIRECT3DDEVICE9 | None = NULL
VB: LPDIRECT3DVERTEXBUFFER9 | None = NULL  # the particles, refilled each frame (D3DLOCK_DISCARD)
FloorVB: LPDIRECT3DVERTEXBUFFER9 | None = NULL
Tex: LPDIRECT3DTEXTURE9 | None = NULL  # the blob
Time = 0.0  # seconds since the start

# The fountain, kept in one place so that the golden scenes can rebuild it for the real D3D9.
Seed = 7
NumParticles = 300
Nozzle = (0.0, 0.0, 0.0)
Gravity = (0.0, -3.0, 0.0)  # units per second squared
MinVelocity, MaxVelocity = (-0.8, 2.6, -0.8), (0.8, 3.4, 0.8)
MinLifetime, MaxLifetime = 1.2, 2.0  # seconds
EYE = (0.0, 1.6, -5.0)
TARGET = (0.0, 0.9, 0.0)
CLEAR_COLOR = 0xFF000010
FLOOR_HALF = 3.0

# Point states: sizes in view-space units, scaled by distance (A, B, C), clamped in pixels.
PointSize = 0.16
PointSizeMin = 2.0
PointSizeMax = 48.0  # set although 64 is the default: Wine does not clamp at the default (see the tests)
PointScaleA, PointScaleB, PointScaleC = 0.0, 0.0, 1.0
BlobSize = 16  # texels

# struct Particle { D3DXVECTOR3 _position; D3DCOLOR _color; static const DWORD FVF; };
Particle = np.dtype([("position", "<f4", (3,)), ("diffuse", "<u4")])
# const DWORD Particle::FVF = D3DFVF_XYZ | D3DFVF_DIFFUSE;
FVF = D3DFVF_XYZ | D3DFVF_DIFFUSE
FloorVertex = Particle  # the floor is a coloured quad of the same layout


class Attribute:
    """struct Attribute: what a particle keeps between frames (here: what it was born with)."""

    def __init__(self) -> None:
        self.velocity = D3DXVECTOR3()
        self.color = D3DXCOLOR()
        self.lifeTime = 0.0
        self.phase = 0.0  # how far into its first life the particle is at t = 0


def MakeParticles(count: int = NumParticles, seed: int = Seed) -> list[Attribute]:
    """Draws every particle's launch velocity, colour, lifetime and phase from the seeded generator."""
    srand(seed)
    particles = []
    for _ in range(count):
        a = Attribute()
        d3d.GetRandomVector(a.velocity, D3DXVECTOR3(*MinVelocity), D3DXVECTOR3(*MaxVelocity))
        # warm water colours: white to pale cyan and blue
        a.color = D3DXCOLOR(d3d.GetRandomFloat(0.3, 0.8), d3d.GetRandomFloat(0.6, 1.0), 1.0, 1.0)
        a.lifeTime = d3d.GetRandomFloat(MinLifetime, MaxLifetime)
        a.phase = d3d.GetRandomFloat(0.0, a.lifeTime)
        particles.append(a)
    return particles


PARTICLES = MakeParticles()


def ParticleVertices(t: float, particles: list[Attribute] = PARTICLES) -> np.ndarray:
    """The particles at ``t`` seconds, as Particle vertices: positions of a throw under gravity, colours
    fading to black and transparent with age."""
    out = np.zeros(len(particles), dtype=Particle)
    g = np.array(Gravity, dtype=np.float64)
    for i, a in enumerate(particles):
        age = (t + a.phase) % a.lifeTime
        v = np.array([a.velocity.x, a.velocity.y, a.velocity.z], dtype=np.float64)
        out[i]["position"] = np.array(Nozzle) + v * age + 0.5 * g * age * age
        fade = 1.0 - age / a.lifeTime
        c = a.color * fade  # D3DXCOLOR c = _color * fade: alpha fades too
        out[i]["diffuse"] = int(c)  # (DWORD)c: D3DXCOLOR's conversion, each channel rounded
    return out


def BlobTexels(size: int = BlobSize) -> np.ndarray:
    """The sprite's texels as D3DCOLORs, (size, size) uint32: white, alpha falling smoothly from 1 at the
    centre to 0 at the inscribed circle's edge (an original pattern)."""
    centre = (size - 1) / 2.0
    y, x = np.mgrid[0:size, 0:size].astype(np.float64)
    r = np.hypot(x - centre, y - centre) / (size / 2.0)
    alpha = np.clip(1.0 - r * r, 0.0, 1.0) ** 2
    a = np.rint(alpha * 255).astype(np.uint32)
    return (a << 24) | 0x00FFFFFF


def FillBlob(texture: IDirect3DTexture9) -> None:
    """Draws the blob into level 0: LockRect, then one row of DWORD texels every Pitch bytes."""
    texels = BlobTexels(BlobSize)
    rect = texture.LockRect(0, NULL, 0)  # D3DLOCKED_RECT rect; texture->LockRect(0, &rect, 0, 0);
    rows = rect.pBits.view(np.uint32)  # DWORD* row = (DWORD*)((BYTE*)rect.pBits + y * rect.Pitch);
    for y in range(BlobSize):
        rows[y, :BlobSize] = texels[y]
    texture.UnlockRect(0)


def FloorVertices() -> np.ndarray:
    """Two clockwise triangles of the floor at y = 0, darker at the back."""
    h = FLOOR_HALF
    near, far = 0xFF304050, 0xFF101820
    rows = [((-h, 0.0, -h), near), ((-h, 0.0, h), far), ((h, 0.0, h), far),
            ((-h, 0.0, -h), near), ((h, 0.0, h), far), ((h, 0.0, -h), near)]  # fmt: skip
    return np.array(rows, dtype=FloorVertex)


def SetPointStates() -> None:
    """The point-sprite render states of the particles."""
    Device.SetRenderState(D3DRS_POINTSPRITEENABLE, TRUE)
    Device.SetRenderState(D3DRS_POINTSCALEENABLE, TRUE)
    Device.SetRenderState(D3DRS_POINTSIZE, d3d.FtoDw(PointSize))
    Device.SetRenderState(D3DRS_POINTSIZE_MIN, d3d.FtoDw(PointSizeMin))
    Device.SetRenderState(D3DRS_POINTSIZE_MAX, d3d.FtoDw(PointSizeMax))
    Device.SetRenderState(D3DRS_POINTSCALE_A, d3d.FtoDw(PointScaleA))
    Device.SetRenderState(D3DRS_POINTSCALE_B, d3d.FtoDw(PointScaleB))
    Device.SetRenderState(D3DRS_POINTSCALE_C, d3d.FtoDw(PointScaleC))


def Setup() -> bool:
    """bool Setup(): the blob texture, the particles' and the floor's vertex buffers, the camera."""
    global VB, FloorVB, Tex
    Tex = Device.CreateTexture(BlobSize, BlobSize, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, NULL)
    FillBlob(Tex)

    VB = Device.CreateVertexBuffer(
        NumParticles * sizeof(Particle), D3DUSAGE_DYNAMIC | D3DUSAGE_POINTS | D3DUSAGE_WRITEONLY, FVF,
        D3DPOOL_DEFAULT, NULL,
    )
    floor = FloorVertices()
    FloorVB = Device.CreateVertexBuffer(len(floor) * sizeof(FloorVertex), 0, FVF, D3DPOOL_MANAGED, NULL)
    v = FloorVB.Lock(0, 0, 0)
    v[:] = floor
    FloorVB.Unlock()

    Device.SetRenderState(D3DRS_LIGHTING, FALSE)  # the vertices carry their colours
    Device.SetSamplerState(0, D3DSAMP_MAGFILTER, D3DTEXF_LINEAR)
    Device.SetSamplerState(0, D3DSAMP_MINFILTER, D3DTEXF_LINEAR)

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
    d3d.Release(FloorVB)
    d3d.Release(Tex)


def RenderParticles() -> None:
    """Refills the particle buffer for Time and draws it as blended point sprites."""
    v = VB.Lock(0, 0, D3DLOCK_DISCARD)  # Particle* v = 0; VB->Lock(0, 0, (void**)&v, D3DLOCK_DISCARD);
    v[:] = ParticleVertices(Time)
    VB.Unlock()

    SetPointStates()
    Device.SetRenderState(D3DRS_ZWRITEENABLE, FALSE)
    Device.SetRenderState(D3DRS_ALPHABLENDENABLE, TRUE)
    Device.SetRenderState(D3DRS_SRCBLEND, D3DBLEND_SRCALPHA)
    Device.SetRenderState(D3DRS_DESTBLEND, D3DBLEND_ONE)
    # texture x vertex colour, for the colour and for the alpha
    Device.SetTexture(0, Tex)
    Device.SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_MODULATE)
    Device.SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TEXTURE)
    Device.SetTextureStageState(0, D3DTSS_COLORARG2, D3DTA_DIFFUSE)
    Device.SetTextureStageState(0, D3DTSS_ALPHAOP, D3DTOP_MODULATE)
    Device.SetTextureStageState(0, D3DTSS_ALPHAARG1, D3DTA_TEXTURE)
    Device.SetTextureStageState(0, D3DTSS_ALPHAARG2, D3DTA_DIFFUSE)

    Device.SetStreamSource(0, VB, 0, sizeof(Particle))
    Device.SetFVF(FVF)
    Device.DrawPrimitive(D3DPT_POINTLIST, 0, NumParticles)

    Device.SetRenderState(D3DRS_POINTSPRITEENABLE, FALSE)
    Device.SetRenderState(D3DRS_POINTSCALEENABLE, FALSE)
    Device.SetRenderState(D3DRS_ZWRITEENABLE, TRUE)
    Device.SetRenderState(D3DRS_ALPHABLENDENABLE, FALSE)


def Display(timeDelta: float) -> bool:
    """bool Display(float timeDelta): advances the clock, draws the floor, then the particles."""
    global Time
    if Device:
        Time += timeDelta
        Device.Clear(0, NULL, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, CLEAR_COLOR, 1.0, 0)
        Device.BeginScene()
        I = D3DXMATRIX()
        D3DXMatrixIdentity(I)
        Device.SetTransform(D3DTS_WORLD, I)
        Device.SetTexture(0, NULL)
        Device.SetStreamSource(0, FloorVB, 0, sizeof(FloorVertex))
        Device.SetFVF(FVF)
        Device.DrawPrimitive(D3DPT_TRIANGLELIST, 0, 2)
        RenderParticles()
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
    global Device, Width, Height, Time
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
    Time = 0.0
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
                D3DXSaveSurfaceToFile(os.path.join(args.out, f"sprites_{k:04d}.png"), D3DXIFF_PNG, back,
                                      None, None)  # fmt: skip
            elif not args.gif or args.out:
                path = args.out or "point_sprites.png"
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
