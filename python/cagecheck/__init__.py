"""cagecheck from Python: exact verification of object closure (caging) by disc robots.

    import cagecheck
    scene = cagecheck.Scene.from_file("data/paper/fig10-twenty-robots.yaml")
    result = cagecheck.verify(scene)
    result.verdict            # Verdict.CAGED
    result.bounds.displacement

Every call runs the library exactly as the CLI does and returns what the CLI's JSON says, typed
(docs/python.md). The library is not thread-safe: calls from several Python threads run one at a
time (safe, not parallel); use processes for parallel work (`cagecheck batch`,
`python3 -m cagecheck.dask`). Calls release the GIL while they run, and Ctrl-C stops a call
cleanly (KeyboardInterrupt; the library's work ends at its next look at the clock).
"""

import math
import numbers
import os

from . import _core
from ._results import CageBounds, JsonResult, RegionResult, Verdict, VerifyResult
from ._scene import Scene, SceneError, _number

__all__ = ["Scene", "SceneError", "Verdict", "VerifyResult", "CageBounds", "JsonResult",
           "RegionResult", "verify", "decentral", "slice", "validate", "margin", "energy",
           "region", "verify_options"]


def _threshold(threshold):
    """The threshold's exact text, checked as the CLI checks --threshold (the same words)."""
    if threshold is None:
        return ""
    if threshold == "inf" or (isinstance(threshold, float) and math.isinf(threshold) and threshold > 0):
        return "inf"
    text = _number(threshold, "threshold")
    sign = _core.exact_sign(text)  # None when it is no finite number
    if sign is None or sign <= 0:
        raise ValueError(f"threshold: expected a positive number or inf, found {threshold!r}")
    return text


def _number_words(v):
    return f"{v:.15g}"


def _range(name, value, low, high, low_included=True):
    """`value` as a number checked as the CLI checks the option (the same words): from `low` to
    `high`, or above `low` when not `low_included` (a time limit of 0 would answer at once)."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name}: expected a number, got {type(value).__name__}")
    words = (f"from {_number_words(low)} to {_number_words(high)}" if low_included else
             f"more than {_number_words(low)} and at most {_number_words(high)}")
    v = float(value)
    inside = (low <= v if low_included else low < v) and v <= high  # False for nan
    if not inside:
        raise ValueError(f"{name}: must be {words}, found {value!r}")
    return value


def verify_options(mode="certified", threshold=None, slices=360, initial_arcs=16,
                   max_arcs=16384, time_limit=60.0, disc_vertices=32, max_disc_vertices=256,
                   bounds_tolerance=0.05, jobs=1):
    """verify's options, with the CLI's names (underscores for dashes), ranges and defaults."""
    if mode not in ("certified", "sampled"):
        raise ValueError(f"mode must be 'certified' or 'sampled', got {mode!r}")
    a = _core.VerifyArgs()
    a.mode = mode
    a.threshold = _threshold(threshold)
    a.slices = int(_range("slices", slices, 2, 100000))
    a.initial_arcs = int(_range("initial_arcs", initial_arcs, 4, 1 << 20))
    a.max_arcs = int(_range("max_arcs", max_arcs, 4, 1 << 22))
    a.time_limit = float(_range("time_limit", time_limit, 0.0, 1e7, low_included=False))
    a.disc_vertices = int(_range("disc_vertices", disc_vertices, 8, 1 << 16))
    a.max_disc_vertices = int(_range("max_disc_vertices", max_disc_vertices, 8, 1 << 16))
    a.bounds_tolerance = float(_range("bounds_tolerance", bounds_tolerance, 0.0, 1.0))
    a.jobs = _jobs(jobs)
    return a


def _jobs(jobs):
    # The processes of one verify (the CLI's --jobs): a whole number from 1 to 256.
    if isinstance(jobs, bool) or not isinstance(jobs, numbers.Integral):
        raise TypeError(f"jobs: expected a whole number, got {type(jobs).__name__}")
    return int(_range("jobs", jobs, 1, 256))


def _scene_object(scene):
    if isinstance(scene, Scene):
        return scene
    if isinstance(scene, (str, os.PathLike)):
        return Scene.from_file(scene)
    raise TypeError(f"scene: expected a Scene or a scene file's path, got {type(scene).__name__}")


def _scene(scene, command):
    """The polygonal scene for `command`, which takes polygons only."""
    return _scene_object(scene)._polygons(command)


def _text_or_file(value, what):
    """A JSON document given as text, or read from a path (str or os.PathLike)."""
    if isinstance(value, os.PathLike) or (isinstance(value, str) and not value.lstrip().startswith("{")):
        with open(value) as f:
            return f.read(), str(value)
    if isinstance(value, str):
        return value, f"<{what} text>"
    raise TypeError(f"{what}: expected text, a path or a VerifyResult, got {type(value).__name__}")


def verify(scene, flatten_tolerance=None, **options):
    """Is the object caged? `scene`: a Scene or a scene file's path; options as verify_options.
    A curved outline is decided through inner and outer polygons within `flatten_tolerance`
    (default: the scene's, else a thousandth of the object's size). Returns a VerifyResult."""
    s = _scene_object(scene)
    if s._curved is not None:
        tolerance = "" if flatten_tolerance is None else _number(flatten_tolerance, "flatten_tolerance")
        if tolerance and (_core.exact_sign(tolerance) or 0) <= 0:
            raise ValueError(f"flatten_tolerance: expected a positive number, found {flatten_tolerance!r}")
        return VerifyResult(_core.verify_curved(s._curved, verify_options(**options), tolerance))
    return VerifyResult(_core.verify(s._scene, verify_options(**options)))


class IncrementalVerifier:
    """verify() for many scenes of one object (a sweep, a bisection, a trajectory): each call
    starts from the arcs of the last cage this verifier proved for the same object and reference
    point, which a scene near it needs again (docs/theory.md, "Starting from earlier arcs"), and
    first tries the last escapes it found, followed again and validated for the new scene
    (docs/theory.md, "Earlier escapes"). The verdicts' proofs are a fresh verify's; arc counts,
    witnesses and seconds may differ. `verify(scene, **options)` takes verify's options;
    `verifies`, `started_from_earlier_arcs` and `earlier_escapes_reused` count the calls."""

    def __init__(self):
        self._verifier = _core.IncrementalVerifier()

    def verify(self, scene, **options):
        """As cagecheck.verify, started from the last cage's arcs. Returns a VerifyResult."""
        return VerifyResult(self._verifier.verify(_scene(scene, "IncrementalVerifier.verify"),
                                                  verify_options(**options)))

    @property
    def verifies(self):
        """How many verifies ran."""
        return self._verifier.verifies

    @property
    def started_from_earlier_arcs(self):
        """How many of them started from an earlier cage's arcs."""
        return self._verifier.started_from_earlier_arcs

    @property
    def earlier_escapes_reused(self):
        """How many of them an earlier escape answered, followed again (no slices)."""
        return self._verifier.earlier_escapes_reused


def decentral(scene, variant="sampled", dtheta=1.0):
    """The paper's decentralized neighbour-pair test (`cagecheck decentral --json`)."""
    if variant not in ("sampled", "min-width"):
        raise ValueError(f"variant must be 'sampled' or 'min-width', got {variant!r}")
    return JsonResult(_core.decentral(_scene(scene, "decentral"), variant, float(_range("dtheta", dtheta, 0.01, 90.0))))


def slice(scene, theta=0.0, angle_tolerance=1e-9):
    """The exact slice at `theta` degrees (`cagecheck slice --json`); shown as `render` draws it."""
    theta = _range("theta", theta, -1e300, 1e300)  # finite: the slice is at theta mod 360
    angle_tolerance = _range("angle_tolerance", angle_tolerance, 1e-15, 0.1)
    text, svg = _core.slice(_scene(scene, "slice"), float(theta), float(angle_tolerance))
    return JsonResult(text, svg)


def validate(scene, witness, threshold=None):
    """Checks an escape path exactly: `witness` is a VerifyResult, witness-file text, or a path
    to a witness file. Returns (valid, problem)."""
    source = "<witness>"
    if isinstance(witness, VerifyResult):
        witness = witness.witness_json()
        if witness is None:
            raise ValueError("validate: the result has no witness")
    else:
        witness, source = _text_or_file(witness, "witness")
    valid, problem = _core.validate(_scene_object(scene)._scene, witness, source, _threshold(threshold))
    return valid, problem


def _search_options(tolerance, time_limit, budget, jobs):
    # margin's and energy's options, checked as the CLI checks them.
    return (float(_range("tolerance", tolerance, 0.0, 1.0)),
            float(_range("time_limit", time_limit, 0.0, 1e7, low_included=False)),
            float(_range("budget", budget, 0.0, 1e7, low_included=False)), _jobs(jobs))


def margin(scene, tolerance=0.05, time_limit=20.0, budget=600.0, jobs=1):
    """The robustness margin (`cagecheck margin --json`): a certified bracket."""
    return JsonResult(_core.margin(_scene(scene, "margin"),
                                   *_search_options(tolerance, time_limit, budget, jobs)))


def energy(scene, gravity=(0, -1), tolerance=0.05, time_limit=20.0, budget=600.0, jobs=1):
    """The escape energy under `gravity` (`cagecheck energy --json`): a certified bracket."""
    gx, gy = (_range("gravity", g, -1e300, 1e300) for g in gravity)
    return JsonResult(_core.energy(_scene(scene, "energy"), _number(gx, "gravity"), _number(gy, "gravity"),
                                   *_search_options(tolerance, time_limit, budget, jobs)))


def region_args(robot, box=None, resolution=None, time_limit=20.0, max_arcs=4096, budget=600.0,
                decentral=False, variant="sampled", dtheta=1.0):
    """region's options, with the CLI's names, ranges and defaults (for the cluster's runner)."""
    if isinstance(robot, bool) or not isinstance(robot, numbers.Integral) or robot < 0:
        raise TypeError(f"robot: expected a robot's index, got {robot!r}")
    if variant not in ("sampled", "min-width"):
        raise ValueError(f"variant: expected sampled or min-width, found {variant!r}")
    a = _core.RegionArgs()
    a.robot = int(robot)
    if box is not None:
        values = list(box)
        if len(values) != 4:
            raise ValueError(f"box: expected (x0, y0, x1, y1), got {len(values)} numbers")
        a.box = ",".join(_number(v, "box") for v in values)
    a.resolution = "" if resolution is None else _number(resolution, "resolution")
    a.time_limit = float(_range("time_limit", time_limit, 0.0, 1e7, low_included=False))
    a.max_arcs = int(_range("max_arcs", max_arcs, 4, 1 << 22))
    a.budget = float(_range("budget", budget, 0.0, 1e7, low_included=False))
    a.decentral = bool(decentral)
    a.variant = variant
    a.dtheta = float(_range("dtheta", dtheta, 0.01, 90.0))
    return a


def region(scene, robot, **options):
    """Robot `robot`'s certified caging region, the others fixed (`cagecheck region --json`):
    a RegionResult. Options (region_args): `box` (x0, y0, x1, y1) (default: the square beyond
    which every placement answers as the scene without the robot), `resolution` the smallest
    cells' side (default: 1% of the object's diameter), numbers exact as in a scene;
    `time_limit`, `max_arcs` per verify, `budget` for the whole region; `decentral`: also the
    paper's decentralized test on the same map (`--decentral`, its `variant` and `dtheta`)."""
    text, svg = _core.region(_scene(scene, "region"), region_args(robot, **options))
    return RegionResult(text, svg)
