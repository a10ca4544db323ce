"""The lighting lecture's figures, rendered with d3d9emu: ``d3d9emu gallery`` or samples/lecture_gallery.py.

Wireframe; flat / ambient; flat / ambient + diffuse; Gouraud / ambient + diffuse; Gouraud / ambient +
diffuse + specular; Phong / ambient + diffuse + specular; the grid whose rows vary the ambient, diffuse and
specular coefficient; specular + diffuse + ambient = lit; the three light types. One PNG per figure and a
labelled contact sheet. Flat and Gouraud are D3D9's own shade modes; "Phong" and the per-term images use
the emulator's opt-in views (``device.emu.per_pixel_lighting``, ``device.emu.lighting_terms``).
"""

from __future__ import annotations

import argparse
import os
import sys
from dataclasses import dataclass, field

from PIL import Image, ImageDraw

from .. import d3dutil as d3d
from ..constants import (
    D3DFILL_SOLID,
    D3DFILL_WIREFRAME,
    D3DRS_AMBIENT,
    D3DRS_FILLMODE,
    D3DRS_SHADEMODE,
    D3DRS_SPECULARENABLE,
    D3DSHADE_FLAT,
    D3DSHADE_GOURAUD,
    D3DTS_PROJECTION,
    D3DTS_VIEW,
    D3DTS_WORLD,
)
from ..d3dx import (
    D3DX_PI,
    D3DXCOLOR,
    D3DXVECTOR3,
    D3DXCreateSphere,
    D3DXMatrixLookAtLH,
    D3DXMatrixPerspectiveFovLH,
    D3DXMatrixRotationX,
)
from ..headless import headless_device
from ..progress import progress

ALL_TERMS = {"ambient", "diffuse", "specular", "emissive"}


@dataclass
class Shot:
    """One image of a figure: the shading, the terms shown, the material coefficients and the light."""

    label: str
    shade: int = D3DSHADE_GOURAUD
    fill: int = D3DFILL_SOLID
    per_pixel: bool = False
    terms: set[str] = field(default_factory=lambda: set(ALL_TERMS))
    ka: float = 0.3
    kd: float = 0.8
    ks: float = 0.6
    power: float = 24.0
    light: str = "directional"
    specular: bool = True


@dataclass
class Figure:
    name: str
    title: str
    shots: list[Shot]
    columns: int = 0


def figures() -> list[Figure]:
    """The lecture's figures, in its order."""
    grid = [Shot(f"ka {k}", ka=k, kd=0.0, ks=0.0) for k in (0.2, 0.4, 0.7, 1.0)]
    grid += [Shot(f"kd {k}", ka=0.1, kd=k, ks=0.0) for k in (0.2, 0.4, 0.7, 1.0)]
    grid += [Shot(f"ks {k}", ka=0.1, kd=0.5, ks=k) for k in (0.2, 0.4, 0.7, 1.0)]
    return [
        Figure("wireframe", "Wireframe", [Shot("Wireframe", fill=D3DFILL_WIREFRAME, specular=False)]),
        Figure(
            "flat_ambient",
            "Flat / Ambient",
            [Shot("Flat / Ambient", shade=D3DSHADE_FLAT, terms={"ambient"}, ka=0.8)],
        ),
        Figure(
            "flat_ambient_diffuse",
            "Flat / Amb. + Diff.",
            [Shot("Flat / Amb. + Diff.", shade=D3DSHADE_FLAT, specular=False)],
        ),
        Figure(
            "gouraud_ambient_diffuse",
            "Gouraud / Amb. + Diff.",
            [Shot("Gouraud / Amb. + Diff.", specular=False)],
        ),
        Figure(
            "gouraud_ambient_diffuse_specular",
            "Gouraud / Amb. + Diff. + Spec.",
            [Shot("Gouraud / Amb. + Diff. + Spec.")],
        ),
        Figure(
            "phong_ambient_diffuse_specular",
            "Phong / Amb. + Diff. + Spec.",
            [Shot("Phong / Amb. + Diff. + Spec.", per_pixel=True)],
        ),
        Figure("coefficient_grid", "Rows: ambient, diffuse, specular coefficient", grid, columns=4),
        Figure(
            "terms_sum",
            "Specular + Diffuse + Ambient = Lit",
            [
                Shot("Specular", terms={"specular"}, per_pixel=True),
                Shot("Diffuse", terms={"diffuse"}, per_pixel=True),
                Shot("Ambient", terms={"ambient"}, per_pixel=True),
                Shot("Lit", per_pixel=True),
            ],
            columns=4,
        ),
        Figure(
            "light_types",
            "Directional, point and spot light",
            [
                Shot("Directional", light="directional"),
                Shot("Point", light="point"),
                Shot("Spot", light="spot"),
            ],
            columns=3,
        ),
    ]


class Renderer:
    """A device with a sphere, a camera and the lecture's helper lights."""

    def __init__(self, size: int, backend: str | None = None, slices: int = 24, stacks: int = 12) -> None:
        self.device = headless_device(size, size, backend)
        self.sphere = D3DXCreateSphere(self.device, 1.0, slices, stacks, None)
        dev = self.device
        # D3DXCreateSphere's poles lie on z: stand the sphere up so the facets show as in the lecture.
        dev.SetTransform(D3DTS_WORLD, D3DXMatrixRotationX(D3DX_PI / 2))
        dev.SetTransform(
            D3DTS_VIEW,
            D3DXMatrixLookAtLH(D3DXVECTOR3(0, 0, -3.2), D3DXVECTOR3(0, 0, 0), D3DXVECTOR3(0, 1, 0)),
        )
        dev.SetTransform(D3DTS_PROJECTION, D3DXMatrixPerspectiveFovLH(D3DX_PI / 4, 1.0, 1.0, 10.0))

    def render(self, shot: Shot) -> Image.Image:
        dev = self.device
        white = d3d.WHITE
        if shot.light == "point":
            light = d3d.InitPointLight(D3DXVECTOR3(-1.2, 1.4, -1.6), white)
            light.Attenuation0, light.Attenuation1 = 0.2, 0.25
        elif shot.light == "spot":
            light = d3d.InitSpotLight(D3DXVECTOR3(-1.5, 1.5, -2.5), D3DXVECTOR3(1.5, -1.5, 2.5), white)
            light.Theta, light.Phi, light.Falloff = 0.35, 0.6, 1.0
        else:
            light = d3d.InitDirectionalLight(D3DXVECTOR3(1.0, -1.0, 1.0), white)
        light.Ambient = white
        dev.SetLight(0, light)
        dev.LightEnable(0, 1)
        red = d3d.RED
        dev.SetMaterial(d3d.InitMtrl(red * shot.ka, red * shot.kd, white * shot.ks, d3d.BLACK, shot.power))
        dev.SetRenderState(D3DRS_AMBIENT, int(D3DXCOLOR(0.25, 0.25, 0.25, 1.0)))
        dev.SetRenderState(D3DRS_SHADEMODE, shot.shade)
        dev.SetRenderState(D3DRS_FILLMODE, shot.fill)
        dev.SetRenderState(D3DRS_SPECULARENABLE, int(shot.specular))
        dev.emu.per_pixel_lighting = shot.per_pixel
        dev.emu.lighting_terms = set(shot.terms)
        dev.Clear(0, None, 3, 0xFF000000, 1.0, 0)
        dev.BeginScene()
        self.sphere.DrawSubset(0)
        dev.EndScene()
        return dev.GetRenderTarget(0).to_image()


def contact_sheet(figures_and_images: list[tuple[Figure, list[Image.Image]]], size: int) -> Image.Image:
    """All figures on one labelled sheet: a title per figure, a label under each image."""
    pad, label_h, title_h, columns = 8, 16, 20, 4
    rows: list[tuple[str | None, list[tuple[str, Image.Image]]]] = []
    singles = [(f.shots[0].label, images[0]) for f, images in figures_and_images if len(f.shots) == 1]
    for start in range(0, len(singles), columns):
        rows.append((None, singles[start : start + columns]))
    for figure, images in figures_and_images:
        if len(figure.shots) > 1:
            per_row = figure.columns or len(images)
            labelled = [(shot.label, image) for shot, image in zip(figure.shots, images, strict=True)]
            for start in range(0, len(labelled), per_row):
                rows.append((figure.title if start == 0 else None, labelled[start : start + per_row]))
    width = pad + columns * (size + pad)
    height = pad + sum((title_h if title is not None else 0) + size + label_h + pad for title, _ in rows)
    sheet = Image.new("RGB", (width, height), (40, 40, 48))
    draw = ImageDraw.Draw(sheet)
    y = pad
    for title, cells in rows:
        if title is not None:
            draw.text((pad, y + 4), title, fill=(255, 255, 255))
            y += title_h
        for index, (label, image) in enumerate(cells):
            x = pad + index * (size + pad)
            sheet.paste(image, (x, y))
            draw.text((x + 2, y + size + 2), label, fill=(220, 220, 220))
        y += size + label_h + pad
    return sheet


def render_gallery(
    out: str, size: int = 160, backend: str | None = None, show_progress: bool = True
) -> list[str]:
    """Writes every figure and the contact sheet under ``out``; returns the paths."""
    os.makedirs(out, exist_ok=True)
    renderer = Renderer(size, backend)
    done: list[tuple[Figure, list[Image.Image]]] = []
    written = []
    for figure in progress(figures(), label="figures", enabled=show_progress):
        images = [renderer.render(shot) for shot in figure.shots]
        done.append((figure, images))
        if len(images) == 1:
            picture = images[0]
        else:
            picture = contact_sheet([(figure, images)], size)
        path = os.path.join(out, f"{figure.name}.png")
        picture.save(path)
        written.append(path)
    sheet_path = os.path.join(out, "lecture_gallery.png")
    contact_sheet(done, size).save(sheet_path)
    written.append(sheet_path)
    return written


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="d3d9emu gallery", description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="gallery", help="folder for the PNGs (default gallery/)")
    parser.add_argument("--size", type=int, default=160, help="pixels per image side")
    parser.add_argument("--backend", default=None)
    args = parser.parse_args(argv)
    paths = render_gallery(args.out, args.size, args.backend)
    print(f"wrote {len(paths)} images to {args.out} (contact sheet: {paths[-1]})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
