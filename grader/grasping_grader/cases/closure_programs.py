"""Cases for the closure programs of Exercises 12.26-12.28: spatial form closure, planar and
spatial force closure. The book's (and our) grasps, and random grasps far from the boundary."""

from __future__ import annotations

import numpy as np
from scipy.spatial import ConvexHull

import grasping as g
from grasping import scenes

from ..checking import Case, short
from ._draw import balanced
from .form_closure import _clear_case, _contacts_on, _polygon_name, _random_polygon


def _given(points, normals, mu=None) -> str:
    text = f"points={short(np.asarray(points), 200)}, normals={short(np.asarray(normals), 200)}"
    return text if mu is None else f"{text}, mu={mu:g}"


# --- Exercise 12.26: spatial first-order form closure -------------------------------------------

def _spatial_case(points, normals, kind):
    points, normals = np.asarray(points, float), np.asarray(normals, float)
    expected = bool(g.form_closure(g.contact_wrenches(points, normals)))
    return Case((points, normals), expected, kind=kind, given=_given(points, normals))


def spatial_form_book() -> list[Case]:
    cube = scenes.cube_seven_fingers()
    sphere_dirs = np.array([[1, 1, 1], [1, -1, 1], [-1, 1, 1], [-1, -1, 1], [1, 1, -1], [1, -1, -1], [-1, 1, -1],
                            [-1, -1, -1]], float) / np.sqrt(3)
    return [
        _spatial_case(cube.points, cube.normals, "seven fingers on a cube"),
        _spatial_case(cube.points[:6], cube.normals[:6], "six of those fingers (Theorem 12.6)"),
        _spatial_case(sphere_dirs, -sphere_dirs, "a sphere touched by eight fingers"),
        _spatial_case(np.vstack([cube.points, [[0.5, -0.5, -1.0]]]), np.vstack([cube.normals, [[0, 0, 1.0]]]),
                      "eight fingers on a cube"),
        _spatial_case(cube.points[[0, 2, 3, 4, 5, 6, 6]], cube.normals[[0, 2, 3, 4, 5, 6, 6]],
                      "seven fingers, one of them twice, none on the front face"),
    ]


def _random_polyhedron(rng):
    dirs = rng.normal(size=(int(rng.integers(6, 13)), 3))
    verts = dirs / np.linalg.norm(dirs, axis=1, keepdims=True) * rng.uniform(0.7, 1.3)
    hull = ConvexHull(verts)
    return verts, hull


def _contacts_on_polyhedron(rng, verts, hull, count):
    faces = rng.integers(0, len(hull.simplices), count)
    w = rng.dirichlet([2.0, 2.0, 2.0], count)
    points = np.einsum("ij,ijk->ik", w, verts[hull.simplices[faces]])
    normals = -hull.equations[faces, :3]
    return points, normals


def spatial_form_hidden(rng: np.random.Generator, count: int = 20) -> list[Case]:
    """Random grasps of random convex polyhedra, half in form closure; none near the boundary."""

    def draw(rng, want_true, want_false):
        verts, hull = _random_polyhedron(rng)
        k = int(rng.integers(5, 11))
        P, N = _contacts_on_polyhedron(rng, verts, hull, k)
        F = g.contact_wrenches(P, N)
        return _clear_case(F, f"{k} contacts on a {len(hull.simplices)}-faced polyhedron",
                           lambda kind: _spatial_case(P, N, kind), want_true, want_false, too_few=k < 7)

    return balanced(rng, count, draw, what="spatial grasps")


# --- Exercise 12.27: planar force closure ----------------------------------------------------------

def _planar_force_case(points, normals, mu, kind):
    points, normals = np.asarray(points, float), np.asarray(normals, float)
    expected = bool(g.force_closure(points, normals, mu))
    return Case((points, normals, float(mu)), expected, kind=kind, given=_given(points, normals, mu))


def planar_force_book() -> list[Case]:
    cases = []
    for mu in (0.25, 1.0):
        s = scenes.triangle_two_fingers(mu)
        cases.append(_planar_force_case(s.points, s.normals, mu, f"Figure 12.22, two fingers on a triangle, mu={mu:g}"))
    for mu in (1.0, 0.2):
        s = scenes.l_shape_two_contacts(mu=mu)
        cases.append(_planar_force_case(s.points, s.normals, mu, f"Figure 12.32, the L-shaped body, mu={mu:g}"))
    pinch_p, pinch_n = [[-1.0, 0.0], [1.0, 0.0]], [[1.0, 0.0], [-1.0, 0.0]]
    cases.append(_planar_force_case(pinch_p, pinch_n, 0.1, "two fingers pinching along one line, mu=0.1"))
    cases.append(_planar_force_case(pinch_p, pinch_n, 0.0, "the same pinch without friction"))
    return cases


def planar_force_hidden(rng: np.random.Generator, count: int = 20) -> list[Case]:
    """Random frictional grasps of polygons; mu at least 20% away from the least mu that closes them."""

    def draw(rng, want_true, want_false):
        poly = _random_polygon(rng)
        k = int(rng.integers(2, 5))
        P, N = _contacts_on(poly, k, rng)
        mu = float(rng.uniform(0.05, 1.2))
        need = g.min_friction_for_force_closure(P, N)
        name = f"{k} contacts on a {_polygon_name(len(poly))}"
        if np.isfinite(need) and mu >= 1.2 * need:
            return _planar_force_case(P, N, mu, f"{name}, in force closure")
        if not np.isfinite(need) or mu <= 0.8 * need:
            return _planar_force_case(P, N, mu, f"{name}, not in force closure")
        return None

    return balanced(rng, count, draw, what="planar force-closure grasps")


# --- Exercise 12.28: spatial force closure with four-sided inscribed pyramids -------------------

def _spatial_force_case(points, normals, mu, kind):
    points, normals = np.asarray(points, float), np.asarray(normals, float)
    expected = bool(g.force_closure(points, normals, mu, facets=4, inscribed=True))
    return Case((points, normals, float(mu)), expected, kind=kind, given=_given(points, normals, mu))


def _pyramid_independent(points, normals, mu) -> bool | None:
    """The answer every inscribed four-sided pyramid gives, whatever way it is turned; None if they differ.

    Any such pyramid holds the round cone of mu cos 45 deg and lies inside the cone of mu, so
    closure with the smaller cone means closure, and no closure with the larger means none.
    """
    if g.force_closure(points, normals, 0.95 * mu * np.cos(np.pi / 4), facets=32, inscribed=True):
        return True
    if not g.force_closure(points, normals, 1.05 * mu, facets=32, inscribed=False):
        return False
    return None


def spatial_force_book() -> list[Case]:
    """Cases whose answer no turn of the four-sided pyramids about the normals can change."""
    cases = []
    for tilt in (10.0, 40.0):
        s = scenes.three_contact_spatial_grasp(mu=0.8, tilt=tilt)
        cases.append(_spatial_force_case(s.points, s.normals, 0.8, f"Figure 12.23, three contacts with mu=0.8, normals {tilt:g} deg out of their plane"))
    cases.append(_spatial_force_case([[-1.0, 0, 0], [1.0, 0, 0]], [[1.0, 0, 0], [-1.0, 0, 0]], 1.0,
                                     "two fingers pinching a body, mu=1 (it can spin about their line)"))
    cube = scenes.cube_seven_fingers()
    cases.append(_spatial_force_case(cube.points, cube.normals, 0.0, "seven frictionless fingers on a cube"))
    return cases


def spatial_force_hidden(rng: np.random.Generator, count: int = 16) -> list[Case]:
    """Random three- and four-contact grasps of polyhedra whose answer no pyramid orientation changes."""

    def draw(rng, want_true, want_false):
        verts, hull = _random_polyhedron(rng)
        k = int(rng.integers(3, 5))
        P, N = _contacts_on_polyhedron(rng, verts, hull, k)
        mu = float(rng.uniform(0.2, 1.2))
        answer = _pyramid_independent(P, N, mu)
        if answer is None:
            return None
        return _spatial_force_case(P, N, mu, f"{k} contacts on a polyhedron, {'in' if answer else 'not in'} force closure")

    return balanced(rng, count, draw, tries=5000, what="spatial force-closure grasps")
