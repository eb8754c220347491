"""Curved outlines from Python (docs/python.md, "Curved outlines"): path data in Scene(...),
drawings through Scene.from_svg and masks through Scene.from_mask, against the CLI's import and
verify and against hand-checked answers.

Run by ctest (python_package) as test_cagecheck.py is.
"""

import json
import os
import subprocess
from pathlib import Path

import numpy
import pytest

import cagecheck

DATA = Path(__file__).resolve().parents[2] / "data"
CLI = os.environ.get("CAGECHECK_CLI", "cagecheck")

SIX = [(1.9, 0, 0.5), (0.95, 1.6454, 0.5), (-0.95, 1.6454, 0.5), (-1.9, 0, 0.5),
       (-0.95, -1.6454, 0.5), (0.95, -1.6454, 0.5)]
DISC = "M 1 0 A 1 1 0 0 1 -1 0 A 1 1 0 0 1 1 0 Z"


def annulus(n=60, outer=22, inner=6):
    y, x = numpy.mgrid[0:n, 0:n]
    d2 = (x - n // 2) ** 2 + (y - n // 2) ** 2
    return (d2 <= outer ** 2) & ~(d2 <= inner ** 2)


def test_a_disc_drawn_with_arcs_is_caged_by_six_robots_and_escapes_a_wide_ring():
    caged = cagecheck.verify(cagecheck.Scene(object=DISC, robots=SIX))
    assert caged.verdict == cagecheck.Verdict.CAGED
    wide = [(2.7, 0, 0.3), (1.35, 2.3383, 0.3), (-1.35, 2.3383, 0.3), (-2.7, 0, 0.3),
            (-1.35, -2.3383, 0.3), (1.35, -2.3383, 0.3)]
    escapes = cagecheck.verify(cagecheck.Scene(object={"path": DISC, "reference": (0, 0)},
                                               robots=wide))
    assert escapes.verdict == cagecheck.Verdict.ESCAPES


def test_from_svg_reads_what_the_cli_imports(tmp_path):
    drawing = DATA / "drawings" / "lens-among-robots.svg"
    scene = cagecheck.Scene.from_svg(drawing, units="mm")
    assert scene.curved
    assert scene.name == "Lens among robots"
    assert len(scene.robots) == 6
    assert tuple(scene.reference) == (40.0, -40.0)
    out = subprocess.run([CLI, "import", str(drawing), "--units", "mm"], capture_output=True,
                         text=True, check=True)
    assert cagecheck.Scene.from_yaml(out.stdout).reference.tolist() == [40.0, -40.0]
    result = cagecheck.verify(scene)
    assert result.verdict == cagecheck.Verdict.CAGED
    written = tmp_path / "lens.yaml"
    written.write_text(out.stdout)
    cli = subprocess.run([CLI, "verify", str(written), "--json"], capture_output=True, text=True)
    assert json.loads(cli.stdout)["verdict"] == "caged"


def test_from_svg_names_the_element_it_cannot_read():
    with pytest.raises(cagecheck.SceneError, match=r"<svg text>:2:1: text: text is not read"):
        cagecheck.Scene.from_svg('<svg xmlns="http://www.w3.org/2000/svg">\n<text>A</text></svg>')


def test_from_mask_is_the_union_of_the_pixels_and_verifies():
    scene = cagecheck.Scene.from_mask(annulus(), 0.1, robots=[(3.05, -3.05, 0.5)], name="ring")
    assert scene.curved and scene.name == "ring"
    assert cagecheck.verify(scene).verdict == cagecheck.Verdict.CAGED
    # Without the robot in its hole the ring escapes.
    free = cagecheck.Scene.from_mask(annulus(), 0.1)
    assert cagecheck.verify(free).verdict == cagecheck.Verdict.ESCAPES


def test_a_mask_that_is_not_one_piece_is_refused_with_the_pixel():
    with pytest.raises(ValueError, match=r"pixel \(row 1, column 1\): pixels meet only at a corner"):
        cagecheck.Scene.from_mask(numpy.eye(4, dtype=bool), 1)
    with pytest.raises(ValueError, match="expected a 2-D array"):
        cagecheck.Scene.from_mask(numpy.ones(4), 1)


def test_commands_that_take_polygons_refuse_curves_as_the_cli_does():
    scene = cagecheck.Scene(object=DISC, robots=SIX)
    with pytest.raises(ValueError, match="margin: this command takes polygons only"):
        cagecheck.margin(scene)
    with pytest.raises(ValueError, match="flatten_tolerance: expected a positive number"):
        cagecheck.verify(scene, flatten_tolerance=0)
