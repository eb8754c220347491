"""Scenes: read from a file or YAML text, or built from Python numbers.

A scene built in Python is written as scene-format text (docs/scene-format.md) and read by the
same reader as a file, so every check and every error message is the file's: numbers are exact
(an int exactly, a fractions.Fraction exactly, a float as the shortest decimal that reads back
as it, 0.1 as 1/10, as in a file), and a mistake raises SceneError naming the element at fault.
"""

import json
import numbers
import os
from fractions import Fraction

import numpy

from . import _core

SceneError = _core.SceneError
SceneError.__module__ = "cagecheck"


def _number(x, where):
    """The scene-format text of one number (exact)."""
    if isinstance(x, bool):
        raise TypeError(f"{where}: expected a number, got a bool")
    if isinstance(x, str):
        return x
    if isinstance(x, numbers.Integral):
        return str(int(x))
    if isinstance(x, (Fraction, numbers.Rational)):
        return f"{x.numerator}/{x.denominator}"
    if isinstance(x, numbers.Real):
        return repr(float(x))
    raise TypeError(f"{where}: expected a number, got {type(x).__name__}")


def _values(p, where, what):
    try:
        return list(p)
    except TypeError:
        raise TypeError(f"{where}: expected {what}, got {type(p).__name__}") from None


def _point(p, where):
    values = _values(p, where, "a point (x, y)")
    if len(values) != 2:
        raise ValueError(f"{where}: expected a point (x, y), got {len(values)} numbers")
    return "[" + ", ".join(json.dumps(_number(v, where)) for v in values) + "]"


def _rows(array, where, columns, what):
    """A numpy array's rows, refusing one of another shape as numpy does (ValueError)."""
    if isinstance(array, numpy.ndarray) and (array.ndim != 2 or array.shape[1] != columns):
        raise ValueError(f"{where}: expected an array of {what} rows, of shape (n, {columns}); "
                         f"got shape {array.shape}")
    return _values(array, where, f"a sequence of {what}")


def _ring(vertices, where):
    return "[" + ", ".join(_point(p, f"{where}[{i}]") for i, p in enumerate(vertices)) + "]"


def _svg_text(drawing):
    """SVG text and a name for messages: `drawing` is the text itself, or a path to it."""
    if isinstance(drawing, str) and drawing.lstrip().startswith("<"):
        return drawing, "<svg text>"
    if isinstance(drawing, (str, os.PathLike)):
        with open(drawing, encoding="utf-8") as f:
            return f.read(), os.fspath(drawing)
    raise TypeError(f"drawing: expected SVG text or a path, got {type(drawing).__name__}")


def _robot(r, where):
    if isinstance(r, dict):
        # Every key as given: the reader says what is missing or unknown, in the file's words.
        items = []
        for key, value in r.items():
            if key == "center":
                items.append(f"center: {_point(value, where + '.center')}")
            elif key == "radius":
                items.append(f"radius: {json.dumps(_number(value, where + '.radius'))}")
            else:
                items.append(f"{json.dumps(str(key))}: {json.dumps(str(value))}")
        return "  - {" + ", ".join(items) + "}"
    values = _values(r, where, "(x, y, radius) or {'center': (x, y), 'radius': r}")
    if len(values) != 3:
        raise ValueError(f"{where}: expected (x, y, radius) or {{'center': (x, y), 'radius': r}}, "
                         f"got {len(values)} numbers")
    return (f"  - {{center: {_point(values[:2], where + '.center')}, "
            f"radius: {json.dumps(_number(values[2], where + '.radius'))}}}")


def _outline(shape, where):
    """`path: "..."` for SVG path data (a str), else `vertices: [...]`."""
    if isinstance(shape, str):
        return f"path: {json.dumps(shape)}"
    return f"vertices: {_ring(shape, where + '.vertices')}"


def scene_yaml(object, robots=(), obstacles=(), threshold=None, reference=None, holes=None,
               center_of_mass=None, name=None, flatten_tolerance=None):
    """The scene-format text of a scene given as Python values (see Scene)."""
    if isinstance(object, dict):
        outline = object["path"] if "path" in object else object["vertices"]
        holes = object.get("holes", holes)
        reference = object.get("reference", reference)
        center_of_mass = object.get("center_of_mass", center_of_mass)
    else:
        outline = object
    lines = []
    if name is not None:
        lines.append(f"name: {json.dumps(str(name))}")
    if flatten_tolerance is not None:
        lines.append(f"flatten_tolerance: {json.dumps(_number(flatten_tolerance, 'flatten_tolerance'))}")
    lines += ["object:", "  " + _outline(outline, "object")]
    if holes is not None:
        rings = ", ".join(_ring(h, f"object.holes[{i}]") for i, h in enumerate(holes))
        lines.append(f"  holes: [{rings}]")
    if reference is not None:
        lines.append(f"  reference: {_point(reference, 'object.reference')}")
    if center_of_mass is not None:
        lines.append(f"  center_of_mass: {_point(center_of_mass, 'object.center_of_mass')}")
    lines += robot_lines(robots)
    obstacles = list(obstacles)
    if obstacles:
        lines.append("obstacles:")
        for i, o in enumerate(obstacles):
            shape = (o["path"] if "path" in o else o["vertices"]) if isinstance(o, dict) else o
            lines.append("  - " + _outline(shape, f"obstacles[{i}]"))
    if threshold is not None:
        text = "inf" if threshold == "inf" or threshold == float("inf") else _number(threshold, "threshold")
        lines.append(f"threshold: {json.dumps(text)}")
    return "\n".join(lines) + "\n"


def robot_lines(robots):
    """The `robots:` lines of a scene file for robots given as Python values."""
    robots = _rows(robots, "robots", 3, "(x, y, radius)")
    return ["robots:" + ("" if robots else " []")] + [_robot(r, f"robots[{i}]")
                                                      for i, r in enumerate(robots)]


def _with_robots(text, robots):
    """Scene text written with `robots: []` (an imported mask), with these robots instead."""
    if not len(robots):
        return text
    lines = text.split("\n")
    at = lines.index("robots: []")
    return "\n".join(lines[:at] + robot_lines(robots) + lines[at + 1:])


class Scene:
    """An object, disc robots and obstacles at the object's current pose (docs/scene-format.md).

    Scene(object=[(x, y), ...], robots=[(x, y, r), ...], obstacles=[[(x, y), ...], ...],
    threshold=d, reference=(x, y), holes=[[(x, y), ...]], name=...) from Python numbers,
    fractions.Fraction (exact) or numpy arrays (rows of points, of robots); an object or
    obstacle may be SVG path data instead (object="M 1 0 A 1 1 0 0 1 -1 0 ... Z"), a curved
    outline that verify decides through inner and outer polygons (flatten_tolerance=...). Or
    Scene.from_file, Scene.from_yaml, Scene.from_svg (a drawing), Scene.from_mask (a numpy mask).
    A notebook shows it as the picture `cagecheck render` draws (curves as their outer polygons).
    """

    def __init__(self, object=None, robots=(), obstacles=(), threshold=None, reference=None,
                 holes=None, center_of_mass=None, name=None, flatten_tolerance=None, *,
                 _core_scene=None):
        if _core_scene is not None:
            self._set(_core_scene)
            return
        if object is None:
            raise TypeError("Scene: give object=[(x, y), ...] (or use Scene.from_file)")
        text = scene_yaml(object, robots, obstacles, threshold, reference, holes, center_of_mass,
                          name, flatten_tolerance)
        self._set(_core.parse_curved_scene(text, "<python scene>"))

    def _set(self, curved):
        # A polygonal scene is read as a curved one without curves: the same reader either way.
        self._curved = curved if curved.has_curves else None
        self._scene = curved.scene

    @classmethod
    def from_file(cls, path):
        """Reads a scene file (YAML or JSON); SceneError names file, line, column and element."""
        return cls(_core_scene=_core.load_curved_scene_file(str(path)))

    @classmethod
    def from_yaml(cls, text, source="<yaml>"):
        """Reads scene-format text; SceneError names `source`, line, column and element."""
        return cls(_core_scene=_core.parse_curved_scene(text, source))

    @classmethod
    def from_svg(cls, drawing, units=None, scale=1, y_down=False):
        """A scene from an SVG drawing, as `cagecheck import` reads it (docs/cli.md, "import"):
        the object is the filled shape with id 'object' (else the largest), <circle> elements are
        robots, <circle id="reference"> the reference point, other filled shapes obstacles.
        `drawing`: SVG text, or a path to a file. `units`: 'm', 'cm', 'mm' or 'in' through the
        root's width and viewBox; `scale`: scene units per drawing unit (exact). SceneError names
        the element, its line and column."""
        text, source = _svg_text(drawing)
        yaml = _core.svg_drawing_yaml(text, _number(scale, "scale"), units or "", bool(y_down),
                                      source)
        return cls.from_yaml(yaml, source)

    @classmethod
    def from_mask(cls, mask, pixel_size, robots=(), name=None):
        """A scene whose object is the union of a mask's pixels, exactly: `mask` a 2-D array
        (numpy or nested lists) whose true (nonzero) entries are the object's, row 0 at the top;
        `pixel_size` a pixel's width in scene units (exact). Pixel (row r, column c) is the square
        [c s, (c+1) s] x [-(r+1) s, -r s]; flatten_tolerance is two pixels. ValueError names a
        pixel where the mask is not one piece."""
        array = numpy.asarray(mask)
        if array.ndim != 2:
            raise ValueError(f"mask: expected a 2-D array, got shape {array.shape}")
        rows = [bytes(row) for row in (array != 0).astype(numpy.uint8)]
        text = _with_robots(_core.mask_yaml(rows, _number(pixel_size, "pixel_size")), robots)
        if name is not None:
            text = f"name: {json.dumps(str(name))}\n" + text
        return cls.from_yaml(text, "<mask>")

    @property
    def curved(self):
        """Whether the object or an obstacle has a curved outline (SVG path data)."""
        return self._curved is not None

    @property
    def name(self):
        return self._scene.name

    @property
    def robot_count(self):
        return self._scene.robot_count

    # For drawing (matplotlib and the like): doubles, never what a verdict is computed from.
    @property
    def outline(self):
        """The object's outer boundary at its pose: a numpy array of (x, y) rows."""
        return numpy.array(self._scene.outline, dtype=float)

    @property
    def holes(self):
        return [numpy.array(h, dtype=float) for h in self._scene.holes]

    @property
    def robots(self):
        """The robots: a numpy array of (x, y, radius) rows."""
        return numpy.array(self._scene.robots, dtype=float).reshape(-1, 3)

    @property
    def obstacles(self):
        return [numpy.array(o, dtype=float) for o in self._scene.obstacles]

    @property
    def reference(self):
        """The reference point (x, y): the object turns about it."""
        return numpy.array(self._scene.reference, dtype=float)

    def region(self, robot, **options):
        """Robot `robot`'s certified caging region, the others fixed: cagecheck.region(self,
        robot, **options)."""
        from . import region
        return region(self, robot, **options)

    def _polygons(self, command):
        """The polygonal scene, for a command that takes polygons only."""
        if self._curved is not None:
            raise ValueError(f"{command}: this command takes polygons only; curved outlines "
                             "are decided by verify and validate")
        return self._scene

    def to_yaml(self):
        """The scene as scene-format text (exact numbers)."""
        return self._scene.to_yaml()

    def _repr_svg_(self):
        return self._scene.svg()

    def __repr__(self):
        label = f" {self.name!r}" if self.name else ""
        return f"<cagecheck.Scene{label}: {self.robot_count} robots>"
