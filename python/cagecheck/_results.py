"""Typed results: the CLI's JSON reports read into Python values (docs/python.md)."""

import enum
import json
from dataclasses import dataclass
from fractions import Fraction
from typing import Optional, Tuple

import numpy


class Verdict(enum.Enum):
    """verify's answer (docs/cli.md, "Exit codes"); `.value` is the CLI's word."""

    CAGED = "caged"
    ESCAPES = "escapes"
    INVALID = "invalid"
    UNDECIDED = "undecided"
    IMMOBILIZED = "immobilized"
    CLOSED_AT_SAMPLES = "closed-at-samples"
    OPEN_AT_SAMPLES = "open-at-samples"

    @property
    def proves_closure(self):
        """caged or immobilized: proven for every orientation."""
        return self in (Verdict.CAGED, Verdict.IMMOBILIZED)


@dataclass(frozen=True)
class CageBounds:
    """What a cage allows (docs/cli.md, `verify`): each pair brackets the truth."""

    displacement: Tuple[float, float]  # (lower, upper): how far the reference point can move
    full_turn: bool  # the outer bound: every orientation may be reachable
    orientations: Tuple[float, float]  # outer bound, radians about the file's pose
    reached: Optional[dict]  # proven reachable: {"full_turn", "min", "max"}, when tightened
    gap: Optional[float]  # the larger relative gap of the two pairs, when tightened
    note: str  # what ended the tightening, when the gap is above the tolerance asked


class VerifyResult:
    """One verify run: `.verdict`, `.witness` (numpy array of (x, y, theta) rows, or None),
    `.bounds` (CageBounds, or None), `.reason`, `.arcs`, `.symmetry`, `.seconds`, `.to_json()` (the CLI's JSON,
    character for character), `.witness_exact()` (the poses as fractions). A notebook shows it as
    the picture `cagecheck render` draws (with the escape path when there is one)."""

    def __init__(self, verified):
        self._verified = verified
        self._json = verified.to_json()
        self._doc = json.loads(self._json)

    @property
    def verdict(self):
        return Verdict(self._doc["verdict"])

    @property
    def reason(self):
        return self._doc.get("reason", "")

    @property
    def arcs(self):
        return self._doc["arcs"]

    @property
    def symmetry(self):
        """2 or 4 when the object is symmetric under a half or quarter turn about its reference
        point and the arcs covered only that turn (docs/theory.md, "Symmetric objects"); else 1."""
        return self._doc["symmetry"]

    @property
    def seconds(self):
        return self._doc["seconds"]

    @property
    def witness(self):
        poses = self._doc.get("witness")
        return None if poses is None else numpy.array(poses, dtype=float)

    def witness_exact(self):
        """The witness's poses as (Fraction x, Fraction y, theta float), or None."""
        poses = self._verified.exact_poses()
        if not poses:
            return None
        return [(Fraction(x), Fraction(y), theta) for x, y, theta in poses]

    def witness_json(self):
        """The witness in the witness-file format (exact; `cagecheck validate` reads it), or None."""
        text = self._verified.witness_json()
        return text or None

    @property
    def bounds(self):
        if "max_displacement" not in self._doc:
            return None
        o = self._doc["orientations"]
        d = self._doc["max_displacement"]
        return CageBounds((d["lower"], d["upper"]), o["full_turn"], (o["min"], o["max"]),
                          o.get("reached"), self._doc.get("bounds_gap"),
                          self._doc.get("bounds_note", ""))

    def to_json(self):
        return self._json

    def text(self):
        """The CLI's text report (without its `scene` line)."""
        return self._verified.text()

    def _repr_svg_(self):
        return self._verified.svg()

    def __repr__(self):
        return f"<cagecheck.VerifyResult {self.verdict.value}, {self.arcs} arcs, {self.seconds:.3g} s>"


class JsonResult:
    """A report the CLI prints as JSON (decentral, slice, margin, energy): `.to_json()` is the
    CLI's text, `.data` the parsed dictionary, and its keys are attributes too."""

    def __init__(self, text, svg=None):
        self._json = text
        self.data = json.loads(text)
        self._svg = svg

    def __getattr__(self, key):
        try:
            return self.__dict__["data"][key]
        except KeyError:
            raise AttributeError(key) from None

    def to_json(self):
        return self._json

    def _repr_svg_(self):
        return self._svg

    def __repr__(self):
        keys = ", ".join(list(self.data)[:6])
        return f"<cagecheck result: {keys}, ...>"


class RegionResult:
    """Robot K's certified caging region (`cagecheck region --json`, docs/python.md): `.robot`,
    `.box` and `.default_box` as (x0, y0, x1, y1), `.resolution`, `.cells`, `.areas` (a dict of
    the four classes' areas), `.polygons(kind)` (the class's merged cells: a list of polygons,
    each a list of numpy arrays of (x, y) rows, the outer ring first, then its holes), `.without`
    (the Verdict of the scene without the robot, which every placement beyond the default box
    gets), `.undecided_width`, `.verifies`, `.seconds`, `.to_json()`. A notebook shows it as the
    picture `region --svg` draws."""

    KINDS = ("caged", "escapes", "overlaps", "undecided")

    def __init__(self, text, svg):
        self._json = text
        self._doc = json.loads(text)["region"]
        self._svg = svg

    robot = property(lambda self: self._doc["robot"])
    box = property(lambda self: tuple(self._doc["box"]))
    default_box = property(lambda self: tuple(self._doc["default_box"]))
    resolution = property(lambda self: self._doc["resolution"])
    cells = property(lambda self: self._doc["cells"])
    areas = property(lambda self: dict(self._doc["area"]))
    without = property(lambda self: Verdict(self._doc["without"]))
    undecided_width = property(lambda self: self._doc["undecided_width"])
    verifies = property(lambda self: self._doc["verifies"])
    seconds = property(lambda self: self._doc["seconds"])
    note = property(lambda self: self._doc.get("note", ""))

    def polygons(self, kind):
        if kind not in self.KINDS:
            raise ValueError(f"kind: expected one of {', '.join(self.KINDS)}, found {kind!r}")
        return [[numpy.array(ring, dtype=float).reshape(-1, 2) for ring in polygon]
                for polygon in self._doc[kind]]

    @property
    def decentral(self):
        """With decentral=True: the decentralized test's map (`closed_area`,
        `false_closure_area`, `missed_closure_area`, `preconditions_met`, ...), its polygons in
        `decentral_polygons`; None otherwise."""
        d = self._doc.get("decentral")
        return None if d is None else {k: v for k, v in d.items()
                                       if k not in ("closed", "false_closure", "missed_closure")}

    def decentral_polygons(self, which):
        """"closed", "false_closure" or "missed_closure": merged cells as in `polygons`."""
        d = self._doc.get("decentral")
        if d is None:
            raise ValueError("the region was computed without decentral=True")
        if which not in ("closed", "false_closure", "missed_closure"):
            raise ValueError(f"which: expected closed, false_closure or missed_closure, found {which!r}")
        return [[numpy.array(ring, dtype=float).reshape(-1, 2) for ring in polygon]
                for polygon in d[which]]

    def to_json(self):
        return self._json

    def _repr_svg_(self):
        return self._svg

    def __repr__(self):
        areas = ", ".join(f"{k} {v:.4g}" for k, v in self.areas.items())
        return f"<cagecheck.RegionResult robots[{self.robot}]: {areas}>"
