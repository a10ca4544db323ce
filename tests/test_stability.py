"""The stability catalogue (d3d9emu.lab.stability) as tests, on the GL and the float64 reference backend.

Every case renders on both backends and must: agree within its tolerance (or its documented divergence),
leave no NaN or Inf in the uniforms, the reference's vertex outputs or the GL vertex stage's outputs
(transform feedback), nor a NaN in the lit colours before saturation; show the result D3D9 defines
where it defines one; keep the clean draw after a NaN/Inf one intact; and, at large coordinates, match
the scene at the origin. The cases whose result real D3D9 defines, and the NaN/Inf ones, were captured
from the oracle (tests/golden/scenes/stability_defined.txt, stability_nonfinite.txt).
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from d3d9emu.backends.gl.probe import GLVertexProbe
from d3d9emu.backends.reference.clip import clip_lines, clip_points, clip_triangles
from d3d9emu.backends.reference.vertex import fog_from_distance, safe_normalize_rows, saturate
from d3d9emu.ffp.key import Fog, FogSource, ShaderKey
from d3d9emu.lab import stability
from d3d9emu.lab.common import GENERATED_BEGIN, GENERATED_END
from d3d9emu.lab.goldens import image_difference
from d3d9emu.scene import play

CASES = stability.catalogue()
BY_NAME = {case.name: case for case in CASES}
GOLDEN_IMAGES = Path(__file__).parent / "golden" / "images"
GOLDEN = [(scene, case) for scene, cases in stability.golden_cases().items() for case in cases]


@pytest.fixture(scope="module")
def probe() -> Iterator[GLVertexProbe]:
    device = stability.make_device("gl", 8)
    try:
        yield GLVertexProbe(device.emu.renderer)
    finally:
        device.Release()


# Cases that fail now, with the backend whose code gives the wrong image (the catalogue states what
# D3D9 defines; the fix belongs to that backend's texture sampling).
KNOWN_FAILURES: dict[str, str] = {}
CATALOGUE_PARAMS = [
    pytest.param(case, marks=pytest.mark.xfail(reason=KNOWN_FAILURES[case.name], strict=True))
    if case.name in KNOWN_FAILURES
    else case
    for case in CASES
]


@pytest.mark.parametrize("case", CATALOGUE_PARAMS, ids=[case.name for case in CASES])
def test_catalogue_case(case: stability.Case, probe: GLVertexProbe) -> None:
    row = stability.run_case(case, quick=True, probe=probe, timed=False)
    assert row.passed, f"{case.name}: " + "; ".join(row.problems)


def _oracle_image(scene: str, case: stability.Case) -> np.ndarray:
    return np.asarray(Image.open(GOLDEN_IMAGES / f"{scene}__{case.name}.png").convert("RGB"))


@pytest.mark.filterwarnings("ignore::RuntimeWarning")
@pytest.mark.parametrize("backend", ["gl", "reference"])
@pytest.mark.parametrize(("scene", "case"), GOLDEN, ids=[case.name for _, case in GOLDEN])
def test_catalogue_case_matches_real_d3d9(scene: str, case: stability.Case, backend: str) -> None:
    image, _ = stability.render(backend, case.draw, case.value)
    problem = image_difference(image, _oracle_image(scene, case))
    assert problem is None, f"{case.name} on {backend}: {problem}"


@pytest.mark.filterwarnings("ignore::RuntimeWarning")
def test_the_golden_scripts_draw_what_the_catalogue_draws() -> None:
    cases = [BY_NAME["range_equals_d"], BY_NAME["nan_normal"], BY_NAME["xyzrhw_rhw_0"]]
    result = play(stability.scene_script(cases).text(), backend="reference")
    try:
        for case in cases:
            image, _ = stability.render("reference", case.draw, case.value)
            assert np.array_equal(result.images[case.name], image), case.name
    finally:
        result.device.Release()


def test_nan_colour_saturates_to_zero() -> None:
    # D3D9: a NaN colour saturates to 0 (oracle scene stability_nonfinite, dump nan_normal).
    values = np.array([np.nan, -np.inf, -1.0, 0.25, 2.0, np.inf])
    assert saturate(values).tolist() == [0.0, 0.0, 0.0, 0.25, 1.0, 1.0]


@pytest.mark.filterwarnings("ignore::RuntimeWarning")
@pytest.mark.parametrize("backend", ["gl", "reference"])
def test_nan_normal_darkens_only_its_vertex(backend: str) -> None:
    """The vertex with the NaN normal is black and its six triangles blend from it (as on the oracle)."""
    case = BY_NAME["nan_normal"]
    image, _ = stability.render(backend, case.draw, case.value)
    assert image_difference(image, _oracle_image("stability_nonfinite", case)) is None
    clean, _ = stability.render("reference", case.clean, case.value)  # type: ignore[arg-type]
    assert stability.image_diff(image[:, 25:], clean[:, 25:]).max() <= 1


def test_primitive_with_nan_or_inf_position_is_dropped() -> None:
    # D3D9: a primitive with a NaN or Inf position is dropped, the others drawn (oracle scene
    # stability_nonfinite, dumps nan_vertex_position and inf_vertex_position).
    good = np.array([[-0.5, -0.5, 0.5, 1.0], [0.0, 0.5, 0.5, 1.0], [0.5, -0.5, 0.5, 1.0]])
    nan, inf = good.copy(), good.copy()
    nan[1, 0] = np.nan
    inf[2, 3] = np.inf
    clipped = clip_triangles(np.stack([good, nan, inf]))
    assert clipped.parent.tolist() == [0]
    assert np.isfinite(clipped.vertices).all()
    _, kept = clip_lines(np.stack([good[:2], nan[:2], inf[1:]]))
    assert kept.tolist() == [0]
    assert clip_points(np.stack([good[0], nan[1], inf[2]])).tolist() == [0]


@pytest.mark.filterwarnings("ignore::RuntimeWarning")
@pytest.mark.parametrize("backend", ["gl", "reference"])
@pytest.mark.parametrize("name", ["nan_vertex_position", "inf_vertex_position", "nan_world_matrix"])
def test_nan_or_inf_positions_leave_later_draws_intact(name: str, backend: str) -> None:
    case = BY_NAME[name]
    image, _ = stability.render(backend, case.draw, case.value)
    clean, _ = stability.render("reference", case.clean, case.value)  # type: ignore[arg-type]
    mask = stability.right_half(*image.shape[:2])
    assert stability.image_diff(image, clean)[mask].max() <= 1


def test_nan_fog_factor_saturates_to_zero() -> None:
    # D3D9: a NaN fog factor (FOGDENSITY NaN) saturates to 0, all fog (oracle scene stability_nonfinite,
    # dump nan_fog_density).
    key = ShaderKey(fog_source=FogSource.VERTEX_DEPTH, fog_mode=Fog.EXP)
    image, calls = stability.render("reference", BY_NAME["nan_fog_density"].draw, math.nan)
    constants = calls[0].constants
    assert math.isnan(constants.fog_density)
    assert fog_from_distance(key, constants, np.array([0.5, 3.0])).tolist() == [0.0, 0.0]


def test_zero_nan_and_inf_vectors_normalise_to_zero() -> None:
    rows = np.array([[0.0, 0.0, 0.0], [np.nan, 0.0, 1.0], [np.inf, 0.0, 0.0], [1e-20, 0.0, 1e-20]])
    result = safe_normalize_rows(rows)
    assert result[:3].tolist() == [[0.0, 0.0, 0.0]] * 3
    assert np.allclose(result[3], [math.sqrt(0.5), 0.0, math.sqrt(0.5)])


@pytest.mark.parametrize("name", ["normal_length_1e-20_normalized", "normal_length_1e+20_normalized"])
def test_normalizenormals_normalises_tiny_and_huge_normals_on_gl(name: str) -> None:
    """GL's normalize() scales first, so 1e-20 and 1e20 normals light like unit ones (float64 does)."""
    case = BY_NAME[name]
    unit = stability.render("reference", case.draw, 1.0)[0]
    for backend in ("gl", "reference"):
        image, _ = stability.render(backend, case.draw, case.value)
        assert stability.image_diff(image, unit).max() <= 1, backend


def test_light_terms_stay_finite_in_float32(probe: GLVertexProbe) -> None:
    """+-1e35 lights a thousandth from a vertex overflow float32; before saturation nothing is NaN."""
    case = BY_NAME["light_colours_plus_minus_1e35"]
    _, calls = stability.render("gl", case.draw, case.value)
    unsaturated = probe.outputs(calls[0], saturated=False)
    assert not np.isnan(unsaturated["color0"]).any()
    assert not np.isnan(unsaturated["color1"]).any()


def test_ill_conditioned_cases_show_a_large_sensitivity() -> None:
    for name in ("range_equals_d", "fog_vertex_start_eq_end", "world_singular"):
        case = BY_NAME[name]
        sensitivity, _ = stability.sensitivity(case.draw, case.value)
        assert sensitivity >= 100, name
    well = BY_NAME["specular_power_128"]
    assert stability.sensitivity(well.draw, well.value)[0] < 0.01


def test_depth_does_not_fight_nearer_than_z_5() -> None:
    """Near 1e-4, far 1e6: 1% apart is 16.6/z D24 steps; no fighting where that exceeds 3."""
    case = BY_NAME["depth_near_1e-4_receding"]
    for backend in ("gl", "reference"):
        image, _ = stability.render(backend, case.draw, case.value)
        assert case.d3d9 is not None and case.d3d9(image) is None, backend
    assert stability.depth_at_row(stability.SIZE) == pytest.approx(stability.DEPTH_NEAR)


def test_main_prints_and_writes_the_table(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    target = tmp_path / "stability.md"
    assert stability.main(["--quick", "--markdown", str(target), "specular_power_0", "nan_normal"]) == 0
    out = capsys.readouterr().out
    assert "| specular_power_0 |" in out and "| nan_normal |" in out
    text = target.read_text()
    assert "GL renderer" in text and "## Depth precision" in text


def test_main_rewrites_only_the_generated_part(tmp_path: Path) -> None:
    target = tmp_path / "page.md"
    target.write_text(f"# By hand\n\nbefore\n\n{GENERATED_BEGIN}\nan old table\n{GENERATED_END}\n\nafter\n")
    assert stability.main(["--quick", "--markdown", str(target), "specular_power_0"]) == 0
    text = target.read_text()
    assert text.startswith(f"# By hand\n\nbefore\n\n{GENERATED_BEGIN}\n")
    assert text.endswith(f"\n{GENERATED_END}\n\nafter\n")
    assert "an old table" not in text and "| specular_power_0 |" in text and "GL renderer" in text


def test_main_lists_the_cases(capsys: pytest.CaptureFixture[str]) -> None:
    assert stability.main(["--list"]) == 0
    assert len(capsys.readouterr().out.splitlines()) == len(CASES)


def test_main_rejects_unknown_cases() -> None:
    with pytest.raises(SystemExit):
        stability.main(["no_such_case"])


def test_texture_cases_join_the_catalogue_but_not_its_golden_scenes() -> None:
    textures = [case for case in CASES if case.group == "textures"]
    assert len(textures) == 24
    golden = {case.name for _, case in GOLDEN}
    assert not golden & {case.name for case in textures}
    assert all(case.d3d9 is None or case.d3d9_rule for case in textures)


@pytest.mark.filterwarnings("ignore::RuntimeWarning")
@pytest.mark.parametrize("backend", ["gl", "reference"])
def test_wide_texture_shows_its_texels_in_order(backend: str) -> None:
    """16384 texels wide (MaxTextureWidth): magnified POINT, pixel column c shows texel 8000 + c."""
    case = BY_NAME["texture_16384x1"]
    image, _ = stability.render(backend, case.draw, case.value)
    assert case.d3d9 is not None and case.d3d9(image) is None
    assert image[24, 0].tolist() == [8000 & 0xFF, (8000 >> 6) & 0xFC, 0x40]
