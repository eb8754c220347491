"""The Python package against the CLI and against hand-checked answers (docs/python.md).

Run by ctest (python_package) with PYTHONPATH at the build tree's python/ folder and the CLI's
path in CAGECHECK_CLI; Debian's /usr/bin/python3, whose pytest and numpy these are.
"""

import json
import os
import signal
import subprocess
import threading
import time
from fractions import Fraction
from pathlib import Path

import numpy
import pytest

import cagecheck

DATA = Path(__file__).resolve().parents[2] / "data"
CLI = os.environ.get("CAGECHECK_CLI", "cagecheck")


def untimed(doc):
    doc = dict(doc)
    doc.pop("seconds", None)
    return doc


def cli_json(*args):
    out = subprocess.run([CLI, *args, "--json"], capture_output=True, text=True)
    return json.loads(out.stdout)


def test_verify_matches_the_cli():
    path = DATA / "examples" / "bar-rotation-bounded.yaml"
    result = cagecheck.verify(cagecheck.Scene.from_file(path))
    assert result.verdict == cagecheck.Verdict.CAGED
    assert result.verdict.proves_closure
    assert result.symmetry == 2  # the bar is symmetric under a half turn
    assert untimed(json.loads(result.to_json())) == untimed(cli_json("verify", str(path)))
    b = result.bounds
    assert b.displacement[0] <= b.displacement[1]
    assert not b.full_turn and b.reached is not None
    assert b.orientations[0] <= b.reached["min"] <= b.reached["max"] <= b.orientations[1]
    assert b.gap <= 0.05


def test_one_verify_on_two_processes_reports_what_one_does():
    for name in ("paper/fig10-twenty-robots.yaml", "regression/keyhole-plate.yaml"):
        path = DATA / name
        one = cagecheck.verify(path, jobs=1)
        two = cagecheck.verify(path, jobs=2)
        assert untimed(json.loads(two.to_json())) == untimed(json.loads(one.to_json()))
    ring = DATA / "examples" / "square-ring-of-four.yaml"
    two_margin = cagecheck.margin(ring, jobs=2).data
    assert untimed(two_margin) == untimed(cagecheck.margin(ring, jobs=1).data)
    with pytest.raises(TypeError, match="jobs: expected a whole number, got float"):
        cagecheck.verify(path, jobs=1.5)


def test_an_escape_carries_a_witness_the_validator_accepts():
    scene = cagecheck.Scene.from_file(DATA / "examples" / "square-two-robots.yaml")
    result = cagecheck.verify(scene)
    assert result.verdict == cagecheck.Verdict.ESCAPES
    w = result.witness
    assert isinstance(w, numpy.ndarray) and w.shape[1] == 3 and w.shape[0] >= 2
    exact = result.witness_exact()
    assert isinstance(exact[0][0], Fraction) and len(exact) == w.shape[0]
    assert cagecheck.validate(scene, result) == (True, "")
    # The same path with its last pose moved onto a robot's centre is refused.
    doc = json.loads(result.witness_json())
    doc["poses"][-1]["x"], doc["poses"][-1]["y"] = "11/5", "0"
    valid, problem = cagecheck.validate(scene, json.dumps(doc))
    assert valid is False and problem


def test_a_scene_from_python_numbers_is_the_file_scene():
    # data/examples/square-ring-of-four.yaml, from Fractions, ints, floats and a numpy array.
    path = DATA / "examples" / "square-ring-of-four.yaml"
    robots = numpy.array([[2.5, 0.0, 1.0], [0.0, 2.5, 1.0], [-2.5, 0.0, 1.0], [0.0, -2.5, 1.0]])
    built = cagecheck.Scene(object=[(Fraction(-1), -1), (1, -1.0), (1, 1), (-1, 1)], robots=robots,
                            name="square in a ring of four")
    assert built.robot_count == 4
    assert built.robots.shape == (4, 3) and built.robots[0, 2] == 1.0
    assert built.outline.shape == (4, 2) and list(built.reference) == [0.0, 0.0]
    assert built.holes == [] and built.obstacles == []
    mine = json.loads(cagecheck.verify(built).to_json())
    theirs = json.loads(cagecheck.verify(path).to_json())
    assert untimed(mine) == untimed(theirs)
    # 0.1 is read as 1/10, exactly, as in a file; a Fraction as itself.
    tenth = cagecheck.Scene(object=[(0, 0), (1, 0), (0, 1)], robots=[(0.1, 2, Fraction(1, 3))])
    assert "center: [0.1, 2]" in tenth.to_yaml() and 'radius: "1/3"' in tenth.to_yaml()


def test_scene_errors_are_located_like_the_cli():
    with pytest.raises(cagecheck.SceneError) as e:
        cagecheck.Scene.from_file(DATA / "invalid" / "missing-key.yaml")
    cli = subprocess.run([CLI, "check", str(DATA / "invalid" / "missing-key.yaml")],
                         capture_output=True, text=True)
    assert str(e.value) in cli.stderr
    with pytest.raises(cagecheck.SceneError, match=r"robots\[0\]\.radius"):
        cagecheck.Scene(object=[(0, 0), (1, 0), (0, 1)], robots=[(3, 3, -1)])
    with pytest.raises(cagecheck.SceneError, match=r"^<yaml>:2:\d+: object\.vertices: "):
        cagecheck.Scene.from_yaml("object:\n  vertices: [[0, 0], [1, 0]]\nrobots: []\n")
    assert issubclass(cagecheck.SceneError, ValueError)
    with pytest.raises(ValueError, match="bounds_tolerance"):
        cagecheck.verify(DATA / "examples" / "square-two-robots.yaml", bounds_tolerance=2)


def test_the_other_calls_match_the_cli():
    path = str(DATA / "examples" / "square-ring-of-four.yaml")
    scene = cagecheck.Scene.from_file(path)
    d = cagecheck.decentral(scene)
    assert untimed(d.data) == untimed(cli_json("decentral", path))
    s = cagecheck.slice(scene, theta=30)
    assert untimed(s.data) == untimed(cli_json("slice", path, "--theta", "30"))
    assert "<svg" in s._repr_svg_()
    m = cagecheck.margin(scene)
    assert m.data["verdict"] == "caged"
    e = cagecheck.energy(cagecheck.Scene.from_file(DATA / "examples" / "square-in-a-well.yaml"),
                         gravity=(0, -1))
    assert "lower" in json.dumps(e.data)


def test_notebook_pictures():
    scene = cagecheck.Scene.from_file(DATA / "examples" / "square-two-robots.yaml")
    assert "<svg" in scene._repr_svg_()
    result = cagecheck.verify(scene)
    svg = result._repr_svg_()
    assert "<svg" in svg and "escapes" in svg


def test_threads_take_turns_and_agree():
    path = DATA / "examples" / "bar-rotation-bounded.yaml"
    scene = cagecheck.Scene.from_file(path)
    results = []
    threads = [threading.Thread(target=lambda: results.append(cagecheck.verify(scene)))
               for _ in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert [r.verdict for r in results] == [cagecheck.Verdict.CAGED] * 4
    assert len({json.dumps(untimed(json.loads(r.to_json()))) for r in results}) == 1


def test_ctrl_c_stops_a_call_cleanly():
    # A hexagon in a ring of four robots shrunk to 4.5% of its margin: over a second to prove.
    hexagon = [(1, 0), (0.5, 0.866025), (-0.5, 0.866025), (-1, 0), (-0.5, -0.866025),
               (0.5, -0.866025)]
    centres = [(1.684794, 0.08431), (-0.08431, 1.684794), (-1.684794, -0.08431),
               (0.08431, -1.684794)]
    near = cagecheck.Scene(object=hexagon,
                           robots=[(x, y, Fraction(5591509, 16777216)) for x, y in centres])
    timer = threading.Timer(0.2, lambda: os.kill(os.getpid(), signal.SIGINT))
    started = time.monotonic()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        cagecheck.verify(near, time_limit=60, bounds_tolerance=0)
    # Not a timing test: unstopped, the call would run to its 60 s limit (a tolerance of 0 keeps
    # refining); stopped, it ends within milliseconds of the signal (0.1 s here).
    stopped = time.monotonic() - started
    assert stopped < 30, f"ended {stopped:.2f} s after the call began (interrupt at 0.2 s)"
    # The library is usable again at once.
    ring = cagecheck.Scene(object=hexagon, robots=[(x, y, Fraction(1, 2)) for x, y in centres])
    assert cagecheck.verify(ring, bounds_tolerance=1).verdict == cagecheck.Verdict.CAGED


# Issue 36, item 13: every entry point checks what the CLI checks, with the same words, raising
# what a numpy user expects, located.

SQUARE = DATA / "examples" / "square-four-robots.yaml"


@pytest.mark.parametrize("threshold", [-1, 0, float("nan"), float("-inf"), "-2"])
def test_a_threshold_that_is_not_positive_is_refused_before_any_work(threshold):
    with pytest.raises(ValueError, match="threshold: expected a positive number or inf, found"):
        cagecheck.verify(SQUARE, threshold=threshold)
    # The CLI refuses the same (exit 64).
    if threshold in (-1, 0):
        r = subprocess.run([CLI, "verify", str(SQUARE), "--threshold", str(threshold)],
                           capture_output=True, text=True)
        assert r.returncode == 64 and "expected a positive number or inf" in r.stderr


@pytest.mark.parametrize("call, option, value, words", [
    ("margin", "tolerance", -1, "tolerance: must be from 0 to 1, found -1"),
    ("margin", "time_limit", -1, "time_limit: must be more than 0 and at most 10000000, found -1"),
    ("margin", "budget", float("nan"), "budget: must be more than 0 and at most 10000000, found nan"),
    ("energy", "tolerance", 2, "tolerance: must be from 0 to 1, found 2"),
    ("energy", "time_limit", 0, "time_limit: must be more than 0"),
    ("verify", "time_limit", 0, "time_limit: must be more than 0 and at most 10000000, found 0"),
    ("verify", "max_arcs", 2, "max_arcs: must be from 4 to 4194304, found 2"),
    ("verify", "jobs", 0, "jobs: must be from 1 to 256, found 0"),
    ("margin", "jobs", 300, "jobs: must be from 1 to 256, found 300"),
])
def test_options_out_of_range_raise_with_the_clis_words(call, option, value, words):
    with pytest.raises(ValueError) as e:
        getattr(cagecheck, call)(SQUARE, **{option: value})
    assert words in str(e.value)


def test_wrong_types_and_shapes_raise_type_and_value_errors_that_say_where():
    with pytest.raises(TypeError, match="scene: expected a Scene or a scene file's path, got int"):
        cagecheck.verify(42)
    triangle = [(0, 0), (1, 0), (0, 1)]
    with pytest.raises(ValueError, match=r"robots: .*shape \(n, 3\); got shape \(4, 2\)"):
        cagecheck.Scene(object=triangle, robots=numpy.zeros((4, 2)))
    with pytest.raises(ValueError, match=r"got shape \(3,\)"):
        cagecheck.Scene(object=triangle, robots=numpy.zeros(3))
    with pytest.raises(ValueError, match=r"robots\[1\]: expected \(x, y, radius\)"):
        cagecheck.Scene(object=triangle, robots=[(5, 0, 1), (6, 0)])
    with pytest.raises(cagecheck.SceneError, match=r"robots\[0\]: missing required key 'radius'"):
        cagecheck.Scene(object=triangle, robots=[{"center": (5, 5)}])
    with pytest.raises(TypeError, match="verify_options|unexpected keyword"):
        cagecheck.verify(SQUARE, time_limt=3)


def test_validate_locates_bad_witness_json_and_takes_paths(tmp_path):
    with pytest.raises(cagecheck.SceneError, match=r"<witness text>:1:[0-9]+: not valid JSON"):
        cagecheck.validate(SQUARE, "{not json")
    with pytest.raises(cagecheck.SceneError, match="this is a scene file, not a witness"):
        cagecheck.validate(SQUARE, SQUARE)  # a pathlib.Path, of the wrong kind of file
    two = DATA / "examples" / "square-two-robots.yaml"
    result = cagecheck.verify(two)
    witness = tmp_path / "w.json"
    witness.write_text(result.witness_json())
    assert cagecheck.validate(two, witness) == (True, "")


def test_slice_takes_any_finite_angle_as_the_cli_does():
    # Taken modulo a turn (it once raised "rotation_near: ..." where the CLI answered).
    far = cagecheck.slice(SQUARE, theta=1e30)
    assert -180 <= far.theta["requested_degrees"] <= 180
    turns = cagecheck.slice(SQUARE, theta=7230.5)
    cli = cli_json("slice", str(SQUARE), "--theta", "7230.5")
    assert turns.theta == cli["theta"]
    with pytest.raises(ValueError, match="theta: must be from"):
        cagecheck.slice(SQUARE, theta=float("inf"))


def test_region_matches_the_cli_and_draws_itself():
    ring = DATA / "examples" / "square-ring-of-four.yaml"
    scene = cagecheck.Scene.from_file(ring)
    r = scene.region(0, box=(Fraction(3, 2), -1, Fraction(7, 2), 1), resolution="1/8",
                     max_arcs=512, time_limit=600)
    cli = cli_json("region", str(ring), "--robot", "0", "--box", "3/2,-1,7/2,1",
                   "--resolution", "1/8", "--max-arcs", "512", "--time-limit", "600")["region"]
    assert r.areas == cli["area"] and r.cells == cli["cells"]
    assert r.without == cagecheck.Verdict.ESCAPES
    assert r.box == (1.5, -1.0, 3.5, 1.0) and r.resolution == 0.125
    caged = r.polygons("caged")
    assert caged and all(ring_.shape[1] == 2 for polygon in caged for ring_ in polygon)
    assert "region-caged" in r._repr_svg_()
    with pytest.raises(ValueError, match=r"no robots\[9\]"):
        cagecheck.region(scene, 9)
    with pytest.raises(ValueError, match="x0 < x1 and y0 < y1"):
        cagecheck.region(scene, 0, box=(1, 1, 1, 2))
    with pytest.raises(ValueError, match="kind: expected one of"):
        r.polygons("cagey")
    assert r.decentral is None
    mapped = scene.region(0, box=(Fraction(3, 2), -1, Fraction(7, 2), 1), resolution="1/4",
                          max_arcs=512, decentral=True)
    assert mapped.decentral["closed_area"] > 0 and mapped.decentral["false_closure_area"] == 0
    assert mapped.decentral_polygons("closed")


# Issue 38, item 2: verifies of one object started from the last cage's arcs.
def test_incremental_verifier_starts_from_the_last_cage_and_proves_the_same():
    hexagon = [(1, 0), (Fraction(1, 2), Fraction(866025, 1000000)),
               (-Fraction(1, 2), Fraction(866025, 1000000)), (-1, 0),
               (-Fraction(1, 2), -Fraction(866025, 1000000)),
               (Fraction(1, 2), -Fraction(866025, 1000000))]
    centres = [(1.684794, 0.08431), (-0.08431, 1.684794), (-1.684794, -0.08431),
               (0.08431, -1.684794)]
    verifier = cagecheck.IncrementalVerifier()
    verdicts = []
    for radius in (Fraction(1, 2), Fraction(45, 100), Fraction(40, 100)):
        scene = cagecheck.Scene(object=hexagon, robots=[(x, y, radius) for x, y in centres])
        started = verifier.verify(scene, bounds_tolerance=1, max_arcs=1024)
        fresh = cagecheck.verify(scene, bounds_tolerance=1, max_arcs=1024)
        assert started.verdict == fresh.verdict
        verdicts.append(started.verdict)
    assert verdicts[0] == cagecheck.Verdict.CAGED
    assert verifier.verifies == 3
    assert verifier.started_from_earlier_arcs == 2
    assert verifier.earlier_escapes_reused == 0  # three cages: no escape to reuse
    # Smaller robots let it out; smaller still, the same escape (followed again) does, with no
    # slices: the verifier's answer, passed by the witness validator.
    for radius, reused in ((Fraction(30, 100), 0), (Fraction(25, 100), 1)):
        smaller = cagecheck.Scene(object=hexagon,
                                  robots=[(x, y, radius) for x, y in centres])
        r = verifier.verify(smaller, bounds_tolerance=1, max_arcs=1024)
        assert r.verdict == cagecheck.Verdict.ESCAPES
        assert verifier.earlier_escapes_reused == reused
    with pytest.raises(ValueError):
        verifier.verify(scene, max_arcs=2)  # verify's own checks, with its words
