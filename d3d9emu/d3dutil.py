"""The lecture's helper module (``d3dUtility.h``'s namespace d3d), so ``import d3d9emu.d3dutil as d3d``
reads like the C++: colours, materials and InitDirectionalLight / InitPointLight / InitSpotLight."""

from __future__ import annotations

from typing import Any

from .constants import D3DCOLOR_XRGB, D3DLIGHT_DIRECTIONAL, D3DLIGHT_POINT, D3DLIGHT_SPOT
from .d3dx.math import D3DXCOLOR, D3DXVECTOR3
from .structs import D3DLIGHT9, D3DMATERIAL9, D3DVECTOR

WHITE = D3DXCOLOR(D3DCOLOR_XRGB(255, 255, 255))
BLACK = D3DXCOLOR(D3DCOLOR_XRGB(0, 0, 0))
RED = D3DXCOLOR(D3DCOLOR_XRGB(255, 0, 0))
GREEN = D3DXCOLOR(D3DCOLOR_XRGB(0, 255, 0))
BLUE = D3DXCOLOR(D3DCOLOR_XRGB(0, 0, 255))
YELLOW = D3DXCOLOR(D3DCOLOR_XRGB(255, 255, 0))
CYAN = D3DXCOLOR(D3DCOLOR_XRGB(0, 255, 255))
MAGENTA = D3DXCOLOR(D3DCOLOR_XRGB(255, 0, 255))


# d3dUtility.cpp's lights: ambient 0.4 and specular 0.6 of the colour; point and spot lights reach
# 1000 units, unattenuated.
_REACH = {"Range": 1000.0, "Falloff": 1.0, "Attenuation0": 1.0, "Attenuation1": 0.0, "Attenuation2": 0.0}


def _light(light_type: int, color: D3DXCOLOR, **placement: Any) -> D3DLIGHT9:
    return D3DLIGHT9(Type=light_type, Ambient=color * 0.4, Diffuse=color, Specular=color * 0.6, **placement)


def InitDirectionalLight(direction: D3DVECTOR, color: D3DXCOLOR) -> D3DLIGHT9:
    """D3DLIGHT9 InitDirectionalLight(D3DXVECTOR3* direction, D3DXCOLOR* color)"""
    return _light(D3DLIGHT_DIRECTIONAL, color, Direction=D3DXVECTOR3(direction))


def InitPointLight(position: D3DVECTOR, color: D3DXCOLOR) -> D3DLIGHT9:
    """D3DLIGHT9 InitPointLight(D3DXVECTOR3* position, D3DXCOLOR* color)"""
    return _light(D3DLIGHT_POINT, color, Position=D3DXVECTOR3(position), **_REACH)


def InitSpotLight(position: D3DVECTOR, direction: D3DVECTOR, color: D3DXCOLOR) -> D3DLIGHT9:
    """D3DLIGHT9 InitSpotLight(D3DXVECTOR3* position, D3DXVECTOR3* direction, D3DXCOLOR* color)"""
    placement = {"Position": D3DXVECTOR3(position), "Direction": D3DXVECTOR3(direction)}
    return _light(D3DLIGHT_SPOT, color, **placement, **_REACH, Theta=0.5, Phi=0.7)


def InitMtrl(a: D3DXCOLOR, d: D3DXCOLOR, s: D3DXCOLOR, e: D3DXCOLOR, p: float) -> D3DMATERIAL9:
    """D3DMATERIAL9 InitMtrl(D3DXCOLOR a, D3DXCOLOR d, D3DXCOLOR s, D3DXCOLOR e, float p)"""
    return D3DMATERIAL9(Diffuse=d, Ambient=a, Specular=s, Emissive=e, Power=p)


WHITE_MTRL = InitMtrl(WHITE, WHITE, WHITE, BLACK, 2.0)
RED_MTRL = InitMtrl(RED, RED, RED, BLACK, 2.0)
GREEN_MTRL = InitMtrl(GREEN, GREEN, GREEN, BLACK, 2.0)
BLUE_MTRL = InitMtrl(BLUE, BLUE, BLUE, BLACK, 2.0)
YELLOW_MTRL = InitMtrl(YELLOW, YELLOW, YELLOW, BLACK, 2.0)
