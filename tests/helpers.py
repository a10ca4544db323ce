"""Helpers shared by the tests."""

from __future__ import annotations

from typing import Any

from d3d9emu import (
    D3DFMT_D24S8,
    D3DMATERIAL9,
    D3DRS_AMBIENTMATERIALSOURCE,
    D3DRS_DIFFUSEMATERIALSOURCE,
    D3DRS_EMISSIVEMATERIALSOURCE,
    D3DRS_SPECULARMATERIALSOURCE,
    IDirect3DDevice9,
)
from d3d9emu.headless import headless_device


def make_device(width: int = 64, height: int = 64, errors: str = "raise", backend: str | None = None,
                depth: bool = True) -> IDirect3DDevice9:
    return headless_device(width, height, backend, errors, depth_format=D3DFMT_D24S8 if depth else None)


def random_material_sources(device: IDirect3DDevice9, rng: Any) -> D3DMATERIAL9:
    """Sets the four material sources at random (material, colour 1 or 2) and returns a material of random
    colours (emissive scaled by 0.3); the caller sets its Power and passes it to SetMaterial."""
    for state in (
        D3DRS_DIFFUSEMATERIALSOURCE,
        D3DRS_AMBIENTMATERIALSOURCE,
        D3DRS_SPECULARMATERIALSOURCE,
        D3DRS_EMISSIVEMATERIALSOURCE,
    ):
        device.SetRenderState(state, int(rng.integers(0, 3)))
    material = D3DMATERIAL9()
    for name in ("Diffuse", "Ambient", "Specular", "Emissive"):
        color = getattr(material, name)
        color.r, color.g, color.b, color.a = rng.uniform(0.0, 1.0, 4) * (0.3 if name == "Emissive" else 1.0)
    return material
