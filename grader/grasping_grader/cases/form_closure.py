"""Cases for planar first-order form closure: the book's grasps and random grasps on polygons."""

from __future__ import annotations

import numpy as np
from scipy.optimize import linprog

import grasping as g
from grasping import scenes

from ..checking import Case, short
from ._draw import balanced


def _polygon_name(count: int) -> str:
    return {3: "triangle", 4: "quadrilateral"}.get(count, f"{count}-gon")


def _case(points, normals, kind: str) -> Case:
    points = np.asarray(points, dtype=float)
    normals = np.asarray(normals, dtype=float)
    expected = bool(g.form_closure(g.contact_wrenches(points, normals)))
    given = f"points={short(points, 200)}, normals={short(normals, 200)}"
    return Case((points, normals), expected, kind=kind, given=given)


def book_cases() -> list[Case]:
    """Example 12.7's two grasps, Theorem 12.6's three contacts, an exceptional disk, our pinwheel."""
    chosen = [
        (scenes.example_12_7(1), "Example 12.7, fingers in opposite corners of the hole"),
        (scenes.example_12_7(2), "Example 12.7, right finger moved to the lower-right corner"),
        (scenes.three_finger_triangle(), "three fingers on a triangle"),
        (scenes.disk_with_fingers(5), "a disk touched by five fingers"),
        (scenes.pinwheel_square(), "four fingers on a square, pinwheel"),
    ]
    return [_case(s.points, s.normals, kind) for s, kind in chosen]


def _random_polygon(rng: np.random.Generator) -> np.ndarray:
    """A convex polygon with 3 to 7 vertices, counterclockwise, of size about 1."""
    count = int(rng.integers(3, 8))
    angles = np.sort(rng.uniform(0, 2 * np.pi, count))
    while np.max(np.diff(np.concatenate([angles, [angles[0] + 2 * np.pi]]))) > 0.9 * np.pi:
        angles = np.sort(rng.uniform(0, 2 * np.pi, count))
    radius = rng.uniform(0.7, 1.3)
    return radius * np.column_stack([np.cos(angles), np.sin(angles)]) + rng.uniform(-0.5, 0.5, 2)


def _contacts_on(poly: np.ndarray, count: int, rng: np.random.Generator):
    edges = rng.integers(0, len(poly), count)
    a, b = poly[edges], poly[(edges + 1) % len(poly)]
    s = rng.uniform(0.1, 0.9, count)[:, None]
    points = a + s * (b - a)
    d = b - a
    normals = np.column_stack([-d[:, 1], d[:, 0]])
    return points, normals / np.linalg.norm(normals, axis=1, keepdims=True)


def _free_motion_margin(F: np.ndarray) -> float:
    """max t such that some twist with |V|_inf <= 1 has F_i^T V >= t at every wrench (planar or spatial)."""
    n, j = F.shape
    U = F / np.linalg.norm(F, axis=0)
    res = linprog(
        c=np.r_[np.zeros(n), -1.0],
        A_ub=np.hstack([-U.T, np.ones((j, 1))]),
        b_ub=np.zeros(j),
        bounds=[(-1, 1)] * n + [(None, 1)],
        method="highs",
    )
    return float(-res.fun) if res.status == 0 else 0.0


def _clear_case(F, shape: str, make, want_true: bool, want_false: bool, *, too_few: bool):
    """``make(kind)`` for a grasp kept away from the closure boundary, if its kind is still wanted.

    Closed grasps must have a grasp metric of at least 0.02; open ones a free motion with a
    margin of at least 0.05, unless they have too few contacts to close at all. Otherwise None.
    """
    if g.form_closure(F):
        return make(f"{shape}, in form closure") if want_true and g.grasp_quality(F) >= 0.02 else None
    if want_false and (too_few or _free_motion_margin(F) >= 0.05):
        return make(f"{shape}, not in form closure")
    return None


def hidden_cases(rng: np.random.Generator, count: int = 20) -> list[Case]:
    """Random grasps, half in form closure and half not, none within rounding of the boundary.

    Closed grasps have grasp quality >= 0.02 (unit wrenches); open ones either have fewer than
    four contacts, all normals through one point, or a free twist that breaks every contact
    with margin >= 0.05. Only the kind of each case is ever reported.
    """

    def draw(rng, want_true, want_false):
        poly = _random_polygon(rng)
        if rng.uniform() < 0.15:
            if not want_false:
                return None
            # every normal through one point: the body can spin about it
            center = rng.uniform(-0.3, 0.3, 2)
            k = int(rng.integers(4, 7))
            angles = rng.uniform(0, 2 * np.pi, k)
            rad = rng.uniform(0.8, 1.2, k)
            pts = center + rad[:, None] * np.column_stack([np.cos(angles), np.sin(angles)])
            return _case(pts, (center - pts) / rad[:, None], f"{k} contacts whose normals meet at one point, not in form closure")
        k = int(rng.integers(3, 7))
        pts, nrm = _contacts_on(poly, k, rng)
        F = g.contact_wrenches(pts, nrm)
        return _clear_case(F, f"{k} contacts on a {_polygon_name(len(poly))}", lambda kind: _case(pts, nrm, kind),
                           want_true, want_false, too_few=k < 4)

    return balanced(rng, count, draw, what="random grasps")
