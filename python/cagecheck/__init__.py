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

import json
import math

from . import _core
from ._results import CageBounds, JsonResult, Verdict, VerifyResult
from ._scene import Scene, SceneError, _number

__all__ = ["Scene", "SceneError", "Verdict", "VerifyResult", "CageBounds", "JsonResult",
           "verify", "decentral", "slice", "validate", "margin", "energy", "verify_options"]


def _threshold(threshold):
    if threshold is None:
        return ""
    if threshold == "inf" or (isinstance(threshold, float) and math.isinf(threshold)):
        return "inf"
    return _number(threshold, "threshold")


def _range(name, value, low, high):
    if not (low <= value <= high):
        raise ValueError(f"{name} must be in [{low}, {high}], got {value}")
    return value


def verify_options(mode="certified", threshold=None, slices=360, initial_arcs=16,
                   max_arcs=16384, time_limit=60.0, disc_vertices=32, max_disc_vertices=256,
                   bounds_tolerance=0.05):
    """verify's options, with the CLI's names (underscores for dashes), ranges and defaults."""
    if mode not in ("certified", "sampled"):
        raise ValueError(f"mode must be 'certified' or 'sampled', got {mode!r}")
    a = _core.VerifyArgs()
    a.mode = mode
    a.threshold = _threshold(threshold)
    a.slices = _range("slices", int(slices), 2, 100000)
    a.initial_arcs = _range("initial_arcs", int(initial_arcs), 4, 1 << 20)
    a.max_arcs = _range("max_arcs", int(max_arcs), 4, 1 << 22)
    a.time_limit = _range("time_limit", float(time_limit), 0.0, 1e7)
    a.disc_vertices = _range("disc_vertices", int(disc_vertices), 8, 1 << 16)
    a.max_disc_vertices = _range("max_disc_vertices", int(max_disc_vertices), 8, 1 << 16)
    a.bounds_tolerance = _range("bounds_tolerance", float(bounds_tolerance), 0.0, 1.0)
    return a


def _scene(scene):
    if isinstance(scene, Scene):
        return scene._scene
    return Scene.from_file(scene)._scene


def verify(scene, **options):
    """Is the object caged? `scene`: a Scene or a scene file's path; options as verify_options.
    Returns a VerifyResult."""
    return VerifyResult(_core.verify(_scene(scene), verify_options(**options)))


def decentral(scene, variant="sampled", dtheta=1.0):
    """The paper's decentralized neighbour-pair test (`cagecheck decentral --json`)."""
    if variant not in ("sampled", "min-width"):
        raise ValueError(f"variant must be 'sampled' or 'min-width', got {variant!r}")
    return JsonResult(_core.decentral(_scene(scene), variant, _range("dtheta", float(dtheta), 0.01, 90.0)))


def slice(scene, theta=0.0, angle_tolerance=1e-9):
    """The exact slice at `theta` degrees (`cagecheck slice --json`); shown as `render` draws it."""
    text, svg = _core.slice(_scene(scene), float(theta), float(angle_tolerance))
    return JsonResult(text, svg)


def validate(scene, witness, threshold=None):
    """Checks an escape path exactly: `witness` is a VerifyResult, witness-file text, or a path
    to a witness file. Returns (valid, problem)."""
    if isinstance(witness, VerifyResult):
        witness = witness.witness_json()
        if witness is None:
            raise ValueError("validate: the result has no witness")
    elif not witness.lstrip().startswith("{"):
        with open(witness) as f:
            witness = f.read()
    valid, problem = _core.validate(_scene(scene), witness, _threshold(threshold))
    return valid, problem


def margin(scene, tolerance=0.05, time_limit=20.0, budget=600.0):
    """The robustness margin (`cagecheck margin --json`): a certified bracket."""
    return JsonResult(_core.margin(_scene(scene), float(tolerance), float(time_limit), float(budget)))


def energy(scene, gravity=(0, -1), tolerance=0.05, time_limit=20.0, budget=600.0):
    """The escape energy under `gravity` (`cagecheck energy --json`): a certified bracket."""
    gx, gy = gravity
    return JsonResult(_core.energy(_scene(scene), _number(gx, "gravity"), _number(gy, "gravity"),
                                   float(tolerance), float(time_limit), float(budget)))
