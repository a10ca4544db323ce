"""The stencil test and its operations on a D24S8 buffer, Clear(D3DCLEAR_STENCIL), two-sided stencil:
hand-computed values on both backends, and the golden scenes stencil_ops and stencil_two_sided against
the oracle (tests/test_golden.py plays them)."""

from __future__ import annotations

import struct

import numpy as np
import pytest
from helpers import make_device

import d3d9emu.constants as d3d
from d3d9emu.errors import D3DError
from d3d9emu.headless import headless_device, to_rgb_array

BACKENDS = ("gl", "reference")
FVF = d3d.D3DFVF_XYZRHW | d3d.D3DFVF_DIFFUSE


def quad(x0: float, y0: float, x1: float, y1: float, color: int, z: float = 0.5, ccw: bool = False) -> bytes:
    """A pretransformed triangle-list quad covering pixels [x0, x1) x [y0, y1), clockwise unless ``ccw``."""
    a, b, c, d_ = (x0 - 0.5, y0 - 0.5), (x1 - 0.5, y0 - 0.5), (x0 - 0.5, y1 - 0.5), (x1 - 0.5, y1 - 0.5)
    order = [a, b, c, c, b, d_]
    if ccw:
        order = [a, c, b, c, d_, b]
    return b"".join(struct.pack("<4fI", x, y, z, 1.0, color) for x, y in order)


def draw(dev, data: bytes) -> None:  # noqa: ANN001
    dev.SetFVF(FVF)
    dev.DrawPrimitiveUP(d3d.D3DPT_TRIANGLELIST, len(data) // 20 // 3, data, 20)


def pixel(dev, x: int, y: int) -> tuple[int, ...]:  # noqa: ANN001
    return tuple(int(v) for v in to_rgb_array(dev)[y, x])


def setup(backend: str):  # noqa: ANN201
    dev = make_device(32, 32, backend=backend)
    dev.SetRenderState(d3d.D3DRS_LIGHTING, 0)
    dev.SetRenderState(d3d.D3DRS_CULLMODE, d3d.D3DCULL_NONE)
    dev.BeginScene()
    dev.Clear(0, None, d3d.D3DCLEAR_TARGET | d3d.D3DCLEAR_ZBUFFER | d3d.D3DCLEAR_STENCIL, 0xFF000000, 1.0, 0)
    return dev


def count_stencil(dev, ref: int, func: int = d3d.D3DCMP_EQUAL, x: int = 4, y: int = 4) -> bool:  # noqa: ANN001
    """Whether the stencil at pixel (x, y) compares ``func`` to ``ref`` (drawn as a white pixel)."""
    rs = dev.SetRenderState
    rs(d3d.D3DRS_STENCILENABLE, 1)
    rs(d3d.D3DRS_STENCILFUNC, func)
    rs(d3d.D3DRS_STENCILREF, ref)
    rs(d3d.D3DRS_STENCILMASK, 0xFF)
    for op in (d3d.D3DRS_STENCILFAIL, d3d.D3DRS_STENCILZFAIL, d3d.D3DRS_STENCILPASS):
        rs(op, d3d.D3DSTENCILOP_KEEP)
    rs(d3d.D3DRS_ZFUNC, d3d.D3DCMP_ALWAYS)
    dev.Clear(0, None, d3d.D3DCLEAR_TARGET, 0xFF000000, 1.0, 0)
    draw(dev, quad(x, y, x + 1, y + 1, 0xFFFFFFFF))
    return pixel(dev, x, y) == (255, 255, 255)


def stencil_value(dev, x: int = 4, y: int = 4) -> int:  # noqa: ANN001
    """The stencil at (x, y), found by EQUAL tests (a binary search over LESSEQUAL)."""
    low, high = 0, 255
    while low < high:
        middle = (low + high) // 2
        # (ref & mask) <= stencil: ref <= value
        if count_stencil(dev, middle + 1, d3d.D3DCMP_LESSEQUAL, x, y):
            low = middle + 1
        else:
            high = middle
    return low


@pytest.mark.parametrize("backend", BACKENDS)
def test_clear_stencil_sets_the_value_the_stencil_test_reads(backend: str) -> None:
    dev = setup(backend)
    dev.Clear(0, None, d3d.D3DCLEAR_STENCIL, 0, 1.0, 0x5A)
    assert stencil_value(dev) == 0x5A
    # D3D9: the stencil clear value is masked to the buffer's 8 bits (300 & 0xFF = 44)
    dev.Clear(0, None, d3d.D3DCLEAR_STENCIL, 0, 1.0, 300)
    assert stencil_value(dev) == 44
    dev.Clear(1, [(0, 0, 8, 8)], d3d.D3DCLEAR_STENCIL, 0, 1.0, 7)
    assert stencil_value(dev, 4, 4) == 7
    assert stencil_value(dev, 12, 12) == 44


# op, value before, ref, write mask -> value after
OPS = [
    (d3d.D3DSTENCILOP_KEEP, 10, 3, 0xFF, 10),
    (d3d.D3DSTENCILOP_ZERO, 10, 3, 0xFF, 0),
    (d3d.D3DSTENCILOP_REPLACE, 10, 3, 0xFF, 3),
    (d3d.D3DSTENCILOP_INCRSAT, 10, 3, 0xFF, 11),
    (d3d.D3DSTENCILOP_INCRSAT, 255, 3, 0xFF, 255),
    (d3d.D3DSTENCILOP_DECRSAT, 10, 3, 0xFF, 9),
    (d3d.D3DSTENCILOP_DECRSAT, 0, 3, 0xFF, 0),
    (d3d.D3DSTENCILOP_INVERT, 0x0F, 3, 0xFF, 0xF0),
    (d3d.D3DSTENCILOP_INCR, 255, 3, 0xFF, 0),
    (d3d.D3DSTENCILOP_DECR, 0, 3, 0xFF, 255),
    (d3d.D3DSTENCILOP_REPLACE, 0xF0, 0x0F, 0x3C, 0xCC),  # (0xF0 & ~0x3C) | (0x0F & 0x3C)
]


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize(("op", "before", "ref", "write_mask", "after"), OPS)
def test_stencil_pass_op(backend: str, op: int, before: int, ref: int, write_mask: int, after: int) -> None:
    dev = setup(backend)
    dev.Clear(0, None, d3d.D3DCLEAR_STENCIL, 0, 1.0, before)
    rs = dev.SetRenderState
    rs(d3d.D3DRS_STENCILENABLE, 1)
    rs(d3d.D3DRS_STENCILFUNC, d3d.D3DCMP_ALWAYS)
    rs(d3d.D3DRS_STENCILREF, ref)
    rs(d3d.D3DRS_STENCILWRITEMASK, write_mask)
    rs(d3d.D3DRS_STENCILPASS, op)
    draw(dev, quad(2, 2, 10, 10, 0xFFFF0000))
    rs(d3d.D3DRS_STENCILWRITEMASK, 0xFF)
    assert stencil_value(dev) == after


@pytest.mark.parametrize("backend", BACKENDS)
def test_stencil_fail_and_zfail_ops_and_what_is_drawn(backend: str) -> None:
    dev = setup(backend)
    rs = dev.SetRenderState
    dev.Clear(0, None, d3d.D3DCLEAR_STENCIL, 0, 1.0, 5)
    draw(dev, quad(0, 0, 32, 16, 0xFF0000FF, z=0.2))  # depth 0.2 in the top half
    rs(d3d.D3DRS_STENCILENABLE, 1)
    rs(d3d.D3DRS_STENCILFUNC, d3d.D3DCMP_LESS)  # (ref & mask) < (stencil & mask)
    rs(d3d.D3DRS_STENCILREF, 4)
    rs(d3d.D3DRS_STENCILFAIL, d3d.D3DSTENCILOP_ZERO)
    rs(d3d.D3DRS_STENCILZFAIL, d3d.D3DSTENCILOP_INCRSAT)
    rs(d3d.D3DRS_STENCILPASS, d3d.D3DSTENCILOP_REPLACE)
    draw(dev, quad(0, 0, 16, 32, 0xFF00FF00, z=0.5))  # left half: z fails on top, passes below
    assert pixel(dev, 4, 4) == (0, 0, 255)  # depth failed
    assert pixel(dev, 4, 24) == (0, 255, 0)  # both passed
    rs(d3d.D3DRS_STENCILREF, 9)  # 9 < 5 fails everywhere
    draw(dev, quad(16, 0, 32, 32, 0xFFFF0000, z=0.5))  # right half: stencil fails
    assert pixel(dev, 24, 24) == (0, 0, 0)
    assert stencil_value(dev, 4, 4) == 6  # ZFAIL: INCRSAT
    assert stencil_value(dev, 4, 24) == 4  # PASS: REPLACE with ref 4
    assert stencil_value(dev, 24, 24) == 0  # FAIL: ZERO
    assert stencil_value(dev, 24, 4) == 0


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize(
    ("func", "stencil", "passes"),
    [
        (d3d.D3DCMP_NEVER, 3, False), (d3d.D3DCMP_LESS, 4, True), (d3d.D3DCMP_LESS, 3, False),
        (d3d.D3DCMP_EQUAL, 3, True), (d3d.D3DCMP_LESSEQUAL, 3, True), (d3d.D3DCMP_GREATER, 2, True),
        (d3d.D3DCMP_GREATER, 3, False), (d3d.D3DCMP_NOTEQUAL, 3, False), (d3d.D3DCMP_GREATEREQUAL, 3, True),
        (d3d.D3DCMP_ALWAYS, 0, True),
    ],
)
def test_stencil_func_compares_ref_to_the_buffer(backend: str, func: int, stencil: int, passes: bool) -> None:
    # D3D9: the test is (ref & mask) FUNC (stencil & mask), ref 3 here
    dev = setup(backend)
    dev.Clear(0, None, d3d.D3DCLEAR_STENCIL, 0, 1.0, stencil)
    assert count_stencil(dev, 3, func) is passes


@pytest.mark.parametrize("backend", BACKENDS)
def test_stencil_mask_masks_ref_and_buffer(backend: str) -> None:
    dev = setup(backend)
    dev.Clear(0, None, d3d.D3DCLEAR_STENCIL, 0, 1.0, 0x35)
    dev.SetRenderState(d3d.D3DRS_STENCILENABLE, 1)
    dev.SetRenderState(d3d.D3DRS_STENCILFUNC, d3d.D3DCMP_EQUAL)
    dev.SetRenderState(d3d.D3DRS_STENCILREF, 0xF5)
    dev.SetRenderState(d3d.D3DRS_STENCILMASK, 0x0F)
    draw(dev, quad(2, 2, 6, 6, 0xFFFFFFFF))
    assert pixel(dev, 3, 3) == (255, 255, 255)
    dev.SetRenderState(d3d.D3DRS_STENCILMASK, 0xFF)
    draw(dev, quad(8, 8, 12, 12, 0xFFFFFFFF))
    assert pixel(dev, 9, 9) == (0, 0, 0)


@pytest.mark.parametrize("backend", BACKENDS)
def test_two_sided_stencil_ccw_states_apply_to_counter_clockwise_triangles(backend: str) -> None:
    dev = setup(backend)
    rs = dev.SetRenderState
    rs(d3d.D3DRS_STENCILENABLE, 1)
    rs(d3d.D3DRS_STENCILFUNC, d3d.D3DCMP_ALWAYS)
    rs(d3d.D3DRS_STENCILPASS, d3d.D3DSTENCILOP_INCR)
    rs(d3d.D3DRS_CCW_STENCILFUNC, d3d.D3DCMP_ALWAYS)
    rs(d3d.D3DRS_CCW_STENCILPASS, d3d.D3DSTENCILOP_DECR)
    rs(d3d.D3DRS_TWOSIDEDSTENCILMODE, 1)
    draw(dev, quad(0, 0, 16, 16, 0xFFFF0000))  # clockwise: front, INCR
    draw(dev, quad(16, 0, 32, 16, 0xFFFF0000, ccw=True))  # counter-clockwise: CCW_STENCILPASS DECR
    rs(d3d.D3DRS_TWOSIDEDSTENCILMODE, 0)
    draw(dev, quad(0, 16, 16, 32, 0xFFFF0000, ccw=True))  # one-sided: the front states for both
    assert stencil_value(dev, 4, 4) == 1
    assert stencil_value(dev, 20, 4) == 255
    assert stencil_value(dev, 4, 20) == 1


@pytest.mark.parametrize("backend", BACKENDS)
def test_stencil_without_a_stencil_buffer_passes(backend: str) -> None:
    dev = headless_device(16, 16, backend, depth_format=d3d.D3DFMT_D24X8)
    dev.SetRenderState(d3d.D3DRS_LIGHTING, 0)
    dev.BeginScene()
    dev.SetRenderState(d3d.D3DRS_STENCILENABLE, 1)
    dev.SetRenderState(d3d.D3DRS_STENCILFUNC, d3d.D3DCMP_NEVER)
    draw(dev, quad(2, 2, 8, 8, 0xFFFFFFFF))
    assert pixel(dev, 4, 4) == (255, 255, 255)


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("fmt", [d3d.D3DFMT_D16, d3d.D3DFMT_D24X8])
def test_clear_stencil_without_stencil_bits_is_invalidcall(backend: str, fmt: int) -> None:
    # D3D9: the Clear reference page (Windows); Wine returns D3D_OK (tests/oracle/pixelops_probe.hr)
    dev = headless_device(16, 16, backend, depth_format=fmt)
    with pytest.raises(D3DError) as raised:
        dev.Clear(0, None, d3d.D3DCLEAR_STENCIL, 0, 1.0, 0)
    assert raised.value.hr == d3d.D3DERR_INVALIDCALL
    assert dev.Clear(0, None, d3d.D3DCLEAR_ZBUFFER, 0, 1.0, 0) == d3d.D3D_OK


def test_the_two_backends_agree_on_a_stencil_scene() -> None:
    images = []
    for backend in BACKENDS:
        dev = setup(backend)
        rs = dev.SetRenderState
        rs(d3d.D3DRS_STENCILENABLE, 1)
        rs(d3d.D3DRS_STENCILFUNC, d3d.D3DCMP_ALWAYS)
        rs(d3d.D3DRS_STENCILPASS, d3d.D3DSTENCILOP_INCR)
        for i in range(4):
            draw(dev, quad(2 + 3 * i, 2 + 2 * i, 20 + 3 * i, 24 - i, 0x40102030))
        rs(d3d.D3DRS_STENCILFUNC, d3d.D3DCMP_LESSEQUAL)
        for ref in range(1, 5):
            rs(d3d.D3DRS_STENCILREF, ref)
            rs(d3d.D3DRS_STENCILPASS, d3d.D3DSTENCILOP_KEEP)
            draw(dev, quad(0, 0, 32, 32, 0xFF000000 | (ref * 60) << 8))
        images.append(to_rgb_array(dev))
    # Tolerance: exact (integer stencil arithmetic, flat colours)
    assert np.array_equal(images[0], images[1])
