"""Scenes of the chapter's planar grasps: Figures 12.14, 12.16, 12.17, 12.22 and 12.29 to 12.34."""

from __future__ import annotations

import numpy as np
from scipy.spatial import ConvexHull

from .._validate import as_per_item, as_scalar, choice
from ._model import Body, Circle, Contact, Finger, Polygon, Scene, disk_finger, triangle_finger

__all__ = [
    "all_scenes",
    "first_order_grasps",
    "grasp_abc",
    "l_shape_two_contacts",
    "square_five_contacts",
    "square_three_contacts",
    "disk_three_contacts",
    "triangle_five_fingers",
    "triangle_two_fingers",
    "two_form_closure_grasps",
    "wrench_polygons",
]

_S = float(np.sqrt(3.0) / 2.0)


def _clean(v) -> tuple:
    """A point or vector as a tuple of floats, rounded so that exact values stay exact."""
    return tuple(float(x) + 0.0 for x in np.round(np.asarray(v, dtype=float), 12))


def _unit(v) -> tuple:
    v = np.asarray(v, dtype=float)
    return _clean(v / np.linalg.norm(v))


def _polar(radius: float, degrees: float) -> np.ndarray:
    a = np.radians(degrees)
    return radius * np.array([np.cos(a), np.sin(a)])


def _pad(point, normal, *, width: float = 0.5, depth: float = 0.15, name: str = "") -> Finger:
    """A flat fingertip: a rectangle whose face passes through ``point``, pushing along ``normal``."""
    p = np.asarray(point, dtype=float)
    n = np.asarray(normal, dtype=float)
    n = n / np.linalg.norm(n)
    t = np.array([-n[1], n[0]])
    h = width / 2
    verts = (p + h * t, p + h * t - depth * n, p - h * t - depth * n, p - h * t)  # counterclockwise
    return Finger(Polygon(tuple(_clean(v) for v in verts)), name=name)


def _arc(center, radius: float, start_deg: float, stop_deg: float, count: int) -> list:
    return [_clean(_polar(radius, a) + np.asarray(center, dtype=float))
            for a in np.linspace(start_deg, stop_deg, count)]


def _hull(points) -> tuple:
    """The convex hull of some points, counterclockwise, as a vertex tuple."""
    P = np.asarray(points, dtype=float)
    return tuple(_clean(P[i]) for i in ConvexHull(P).vertices)


def _rounded_tip_finger(point, normal, *, tip_radius: float, length: float = 0.5,
                        half_width: float = 0.15, name: str = "") -> Finger:
    """A tapered fingertip whose rounded tip (radius ``tip_radius``) touches ``point``."""
    p = np.asarray(point, dtype=float)
    n = np.asarray(normal, dtype=float)
    n = n / np.linalg.norm(n)
    t = np.array([-n[1], n[0]])
    centre = p - tip_radius * n
    heading = np.degrees(np.arctan2(n[1], n[0]))
    tip = _arc(centre, tip_radius, heading - 90, heading + 90, 13)
    back = [p - length * n + half_width * t, p - length * n - half_width * t]
    return Finger(Polygon(_hull(tip + back)), name=name)


def _inward(a, b) -> tuple:
    """Unit inward normal of the edge a -> b of a counterclockwise polygon."""
    d = np.asarray(b, dtype=float) - np.asarray(a, dtype=float)
    return _unit((-d[1], d[0]))


def _on_edge(a, b, s: float) -> tuple:
    a = np.asarray(a, dtype=float)
    return _clean(a + s * (np.asarray(b, dtype=float) - a))


def _tip_fingers(contacts, size: float = 0.35) -> tuple:
    return tuple(triangle_finger(c.point, c.normal, size=size, name=f"finger {c.name}") for c in contacts)


def _disk_fingers(contacts, radius: float = 0.1) -> tuple:
    return tuple(disk_finger(c.point, c.normal, radius=radius, name=f"finger {c.name}") for c in contacts)


# --- Figure 12.14 ------------------------------------------------------------------------------

def first_order_grasps(part: str = "a") -> Scene:
    """Figure 12.14: six planar grasps that a first-order analysis sorts into three groups.

    (a) Four fingers on a quadrilateral: first-order form closure. (b) and (c) Three fingers
    on an equilateral triangle whose contact normals all pass through its centre: to first
    order both triangles may spin about the centre (they have the very same wrench matrix
    F); to second order (b), fingertips pressing on flat edges, cannot, and (c), flat pads
    touching the corners, can. (d), (e) and (f) Two fingers pressing on the top and bottom
    of a body along the vertical line x = 0: to first order every rotation about a centre
    on that line is allowed (the same F in all three); curvature decides the rest (see
    each scene's ``geometry``).

    Parameters
    ----------
    part : {'a', 'b', 'c', 'd', 'e', 'f'}

    Returns
    -------
    Scene

    Raises
    ------
    ValueError
        If ``part`` is not one of the six letters.

    Examples
    --------
    >>> import grasping as g
    >>> bool(g.form_closure(first_order_grasps("a").wrenches()))
    True
    >>> F = first_order_grasps("b").wrenches()
    >>> bool(g.form_closure(F)), np.allclose(F.T @ [1, 0, 0], 0)   # spinning about the centre
    (False, True)
    >>> np.array_equal(F, first_order_grasps("c").wrenches())
    True
    """
    choice(part, "part", ("a", "b", "c", "d", "e", "f"))
    if part == "a":
        verts = ((0.0, 0.0), (3.0, 0.0), (2.0, 2.0), (0.0, 2.0))
        contacts = (
            Contact((0.5, 0.0), (0.0, 1.0), name="1"),
            Contact((2.5, 0.0), (0.0, 1.0), name="2"),
            Contact((0.0, 0.5), (1.0, 0.0), name="3"),
            Contact(_on_edge(verts[1], verts[2], 0.5), _inward(verts[1], verts[2]), name="4"),
        )
        return Scene(
            name="figure_12_14a",
            title="Four fingers immobilise a quadrilateral",
            figure="Figure 12.14(a)",
            geometry=(
                "The quadrilateral (0, 0), (3, 0), (2, 2), (0, 2). Fingers 1 and 2 push up on the "
                "bottom at x = 0.5 and x = 2.5, finger 3 pushes right on the left side at y = 0.5, "
                "finger 4 pushes on the midpoint (2.5, 1) of the slanted side along its inward "
                "normal (-2, -1)/sqrt(5)."
            ),
            bodies=(Body(Polygon(verts), name="body"),),
            fingers=_tip_fingers(contacts),
            contacts=contacts,
        )
    if part in ("b", "c"):
        # Both triangles are centred at the origin and touched along the same three lines
        # through the centre (at 150, 270 and 30 degrees), so their F matrices are equal.
        angles = (150.0, 270.0, 30.0)
        points = [_polar(0.5 if part == "b" else 1.0, a) for a in angles]
        contacts = tuple(
            Contact(_clean(p), _unit(-p), name=str(i + 1)) for i, p in enumerate(points)
        )
        if part == "b":
            verts = tuple(_clean(_polar(1.0, a)) for a in (90.0, 210.0, 330.0))
            fingers = _tip_fingers(contacts, size=0.3)
            title = "Fingertips on the edges of a triangle"
            geometry = (
                "The equilateral triangle with vertices on the unit circle at 90, 210 and 330 "
                "degrees (side sqrt(3), centre at the origin). Three pointed fingertips touch the "
                "midpoints of its edges, at distance 0.5 from the centre, pushing toward the centre. "
                "Spinning about the centre would drive each flat edge into a fingertip, so to "
                "second order the triangle is held."
            )
        else:
            verts = tuple(_clean(_polar(1.0, a)) for a in angles)
            fingers = tuple(_pad(c.point, c.normal, width=0.6, name=f"finger {c.name}") for c in contacts)
            title = "Flat pads on the corners of a triangle"
            geometry = (
                "The equilateral triangle with vertices on the unit circle at 150, 270 and 30 degrees "
                "(the triangle of (b) turned upside down and doubled). Three flat pads touch its "
                "corners, each pushing toward the centre, so the contact normals lie on the same three "
                "lines as in (b). Spinning about the centre moves each corner away from its pad: "
                "the triangle can turn."
            )
        return Scene(
            name=f"figure_12_14{part}",
            title=title,
            figure=f"Figure 12.14({part})",
            geometry=geometry,
            bodies=(Body(Polygon(verts), name="triangle"),),
            fingers=fingers,
            contacts=contacts,
        )
    contacts = (
        Contact((0.0, 1.0), (0.0, -1.0), name="1"),
        Contact((0.0, -1.0), (0.0, 1.0), name="2"),
    )
    if part == "d":
        rho = 0.05
        caps = _arc((0.0, 1.0 - rho), rho, 0, 180, 13) + _arc((0.0, -1.0 + rho), rho, 180, 360, 13)
        body = Polygon(_hull(caps + [(0.6, 0.0), (-0.6, 0.0)]))
        fingers = tuple(
            _rounded_tip_finger(c.point, c.normal, tip_radius=rho, name=f"finger {c.name}") for c in contacts
        )
        return Scene(
            name="figure_12_14d",
            title="Two sharp fingertips on two sharp corners",
            figure="Figure 12.14(d)",
            geometry=(
                "A diamond with corners (0, +-1) and (+-0.6, 0) whose top and bottom corners are "
                "rounded to radius 0.05; two tapered fingers with tips of radius 0.05 touch them at "
                "(0, 1) and (0, -1), pushing vertically. For two convex curves in contact a rotation "
                "is blocked only about centres lying between their centres of curvature, here "
                "within 0.05 of a contact point, so the body can turn about every other centre on "
                "the line x = 0 (about all of them in the limit of sharp corners)."
            ),
            bodies=(Body(body, name="diamond"),),
            fingers=fingers,
            contacts=contacts,
            extras={"curvature_radius": rho, "finger_tip_radius": rho},
        )
    if part == "e":
        body = Polygon(((0.0, -1.0), (0.6, 0.0), (0.0, 1.0), (-0.6, 0.0)))
        fingers = tuple(_pad(c.point, c.normal, width=1.6, depth=0.25, name=f"finger {c.name}") for c in contacts)
        return Scene(
            name="figure_12_14e",
            title="Two flat pads on the corners of a rhombus",
            figure="Figure 12.14(e)",
            geometry=(
                "The rhombus (0, -1), (0.6, 0), (0, 1), (-0.6, 0) squeezed between two flat pads, "
                "the faces y = 1 and y = -1, touching its top and bottom corners. A corner turning "
                "about (0, c) rises when c > 1 at the top or falls when c < -1 at the bottom, "
                "pushing into a pad; so only the centres with -1 <= c <= 1 (and sideways "
                "translation) are possible."
            ),
            bodies=(Body(body, name="rhombus"),),
            fingers=fingers,
            contacts=contacts,
        )
    # part f: concave dimples hold round fingertips of smaller radius
    rho, r_f, top = 0.3, 0.15, 1.2
    rim = float(np.degrees(np.arcsin((1.0 + rho - top) / rho)))  # where the dimple meets the face
    top_arc = _arc((0.0, 1.0 + rho), rho, -rim, -180 + rim, 25)
    bottom_arc = _arc((0.0, -1.0 - rho), rho, 180 - rim, rim, 25)
    verts = tuple([(-0.8, -top)] + bottom_arc + [(0.8, -top), (0.8, top)] + top_arc + [(-0.8, top)])
    fingers = tuple(disk_finger(c.point, c.normal, radius=r_f, name=f"finger {c.name}") for c in contacts)
    return Scene(
        name="figure_12_14f",
        title="Round fingertips seated in dimples",
        figure="Figure 12.14(f)",
        geometry=(
            "The block [-0.8, 0.8] x [-1.2, 1.2] with a circular dimple of radius 0.3 in its top and "
            "bottom faces (centres (0, 1.3) and (0, -1.3), deepest points (0, 1) and (0, -1)); in "
            "each sits a round fingertip of radius 0.15 pushing vertically. A fingertip stays "
            "clear of its dimple only when the body turns about a centre between the two centres "
            "of curvature: 1.15 <= c <= 1.3 at the top, -1.3 <= c <= -1.15 at the bottom. No "
            "centre satisfies both, and sliding sideways climbs the dimple walls: no motion."
        ),
        bodies=(Body(Polygon(verts), name="block"),),
        fingers=fingers,
        contacts=contacts,
        extras={"dimples": (((0.0, 1.0 + rho), rho), ((0.0, -1.0 - rho), rho)), "finger_radius": r_f},
    )


# --- Figure 12.16 ------------------------------------------------------------------------------

def two_form_closure_grasps(side: str = "left") -> Scene:
    """Figure 12.16: two form-closure grasps of the same rectangle; the left one is better.

    Both grasps put one finger on each side of the 3 x 2 rectangle, offset like a pinwheel.
    In the left grasp the fingers sit far from the centre, so equal finger forces give
    larger moments about it; with f_max = 1 the left grasp resists pure moments between
    -2.4 and 1.6, the right one only between -0.6 and 0.4, and its grasp metric
    (:func:`grasping.grasp_quality` about the centre) is larger.

    Parameters
    ----------
    side : {'left', 'right'}

    Returns
    -------
    Scene

    Raises
    ------
    ValueError
        If ``side`` is not 'left' or 'right'.

    Examples
    --------
    >>> import grasping as g
    >>> left = two_form_closure_grasps("left").wrenches()
    >>> right = two_form_closure_grasps("right").wrenches()
    >>> bool(g.form_closure(left)), bool(g.form_closure(right))
    (True, True)
    >>> g.grasp_quality(left) > g.grasp_quality(right)
    True
    """
    choice(side, "side", ("left", "right"))
    a, b = (0.8, 1.2) if side == "left" else (0.2, 0.3)
    contacts = (
        Contact((-1.5, -a), (1.0, 0.0), name="1"),
        Contact((1.5, a), (-1.0, 0.0), name="2"),
        Contact((-b, -1.0), (0.0, 1.0), name="3"),
        Contact((b, 1.0), (0.0, -1.0), name="4"),
    )
    return Scene(
        name=f"figure_12_16_{side}",
        title="Fingers spread far from the centre" if side == "left" else "Fingers bunched near the centre",
        figure="Figure 12.16",
        geometry=(
            "The rectangle [-1.5, 1.5] x [-1, 1], centre at the origin. Finger 1 pushes right on the "
            f"left side at y = {-a}, finger 2 left on the right side at y = {a}, finger 3 up on the "
            f"bottom at x = {-b}, finger 4 down on the top at x = {b}. Moments about the centre: "
            f"+{a} from fingers 1 and 2, -{b} from fingers 3 and 4. Compare with "
            "grasp_quality(F, origin=(0, 0)) and equal force limits."
        ),
        bodies=(Body(Polygon(((-1.5, -1.0), (1.5, -1.0), (1.5, 1.0), (-1.5, 1.0))), name="rectangle"),),
        fingers=_disk_fingers(contacts, radius=0.12),
        contacts=contacts,
        extras={"origin": (0.0, 0.0), "moment_range": (-2 * b, 2 * a)},
    )


# --- Figure 12.17 ------------------------------------------------------------------------------

def wrench_polygons(part: str = "a") -> Scene:
    """Figure 12.17: three wrenches in a two-dimensional wrench space and their inscribed ball.

    A data-only scene (no bodies, no contacts): ``extras['wrenches']`` holds three unit
    2-vectors w_i, and CF = {sum f_i w_i : 0 <= f_i <= 1} is the polygon of the figure.
    The radius d of the largest origin-centred disk inside CF, derived by hand from CF's
    support function h(u) = sum_i max(0, u . w_i) over the edge normals u, is stored in
    ``extras['inscribed_radius']``: sqrt(2)/2 for (a), sqrt(3)/2 for (b), where the three
    wrenches are spread evenly.

    Parameters
    ----------
    part : {'a', 'b'}

    Returns
    -------
    Scene

    Raises
    ------
    ValueError
        If ``part`` is not 'a' or 'b'.

    Examples
    --------
    >>> s = wrench_polygons("b")
    >>> np.round(s.extras["wrenches"], 3)
    array([[ 0.   ,  1.   ],
           [-0.866, -0.5  ],
           [ 0.866, -0.5  ]])
    >>> round(s.extras["inscribed_radius"], 4)
    0.866
    """
    choice(part, "part", ("a", "b"))
    if part == "a":
        w = np.array([[0.0, 1.0], [-1.0, 0.0], [np.sqrt(0.5), -np.sqrt(0.5)]])
        d = float(np.sqrt(0.5))
        words = "(0, 1), (-1, 0) and (1, -1)/sqrt(2): the first two only 90 degrees apart"
    else:
        w = np.array([_polar(1.0, a) for a in (90.0, 210.0, 330.0)])
        d = float(np.sqrt(3.0) / 2.0)
        words = "unit vectors at 90, 210 and 330 degrees, evenly spread"
    w = np.round(w, 15) + 0.0
    return Scene(
        name=f"figure_12_17{part}",
        title="Three wrenches and the ball inside their polygon" if part == "a"
        else "Evenly spread wrenches: a larger inscribed ball",
        figure=f"Figure 12.17({part})",
        geometry=(
            f"A two-dimensional wrench space with three unit wrenches {words}. Each may be scaled "
            f"by 0 to 1; the largest origin-centred disk inside the polygon of their sums has "
            f"radius {d:.4f}."
        ),
        extras={"wrenches": w, "f_max": 1.0, "inscribed_radius": d},
    )


# --- Figure 12.22 ------------------------------------------------------------------------------

def triangle_two_fingers(mu: float = 0.25) -> Scene:
    """Figure 12.22: two frictional fingers on the upper edges of an equilateral triangle.

    The fingers touch the midpoints of the two upper edges and see each other along a
    horizontal line that makes 30 degrees with both normals, so the grasp is in force
    closure exactly when mu > tan 30 deg (about 0.577): (a) mu = 0.25 is not, (b) mu = 1 is.

    Parameters
    ----------
    mu : float, optional
        Friction coefficient at both fingers (>= 0), default 0.25 as in part (a).

    Returns
    -------
    Scene

    Raises
    ------
    ValueError
        If ``mu`` is negative or not a finite number.

    Examples
    --------
    >>> import grasping as g
    >>> s = triangle_two_fingers(1.0)
    >>> bool(g.force_closure(s.points, s.normals, s.mu))
    True
    """
    mu = as_scalar(mu, "mu", minimum=0.0)
    verts = ((-0.5, 0.0), (0.5, 0.0), (0.0, _S))
    contacts = (
        Contact(_on_edge(verts[2], verts[0], 0.5), _inward(verts[2], verts[0]), mu=mu, name="1"),
        Contact(_on_edge(verts[1], verts[2], 0.5), _inward(verts[1], verts[2]), mu=mu, name="2"),
    )
    return Scene(
        name={0.25: "figure_12_22a", 1.0: "figure_12_22b"}.get(mu, f"figure_12_22_mu{mu:g}"),
        title=f"Two fingers squeeze a triangle, mu = {mu:g}",
        figure="Figure 12.22(a)" if mu == 0.25 else ("Figure 12.22(b)" if mu == 1.0 else "Figure 12.22"),
        geometry=(
            "The equilateral triangle (-0.5, 0), (0.5, 0), (0, sqrt(3)/2) with side 1. Finger 1 "
            "touches the midpoint (-0.25, sqrt(3)/4) of the left edge, finger 2 the midpoint "
            "(0.25, sqrt(3)/4) of the right edge, each pushing along the inward normal "
            "(+-sqrt(3)/2, -1/2); the segment between them is horizontal, 30 degrees from both "
            f"normals. Friction coefficient {mu:g} at both."
        ),
        bodies=(Body(Polygon(verts), name="triangle"),),
        fingers=_disk_fingers(contacts, radius=0.06),
        contacts=contacts,
    )


# --- Figure 12.29 ------------------------------------------------------------------------------

_C225, _S225 = float(np.cos(np.radians(22.5))), float(np.sin(np.radians(22.5)))


def triangle_five_fingers(fingers=None, mu=0.0) -> Scene:
    """Figure 12.29: a right triangle held in first-order form closure by five fingers.

    The triangle (0, 0), (2, 0), (0, 2) has its hypotenuse at 45 degrees from the vertical.
    Fingers 1 and 2 push up on the bottom, finger 3 right on the left side, finger 4 on the
    hypotenuse, and finger 5 is a flat pad pressing on the top corner along the corner's
    bisector, 22.5 degrees from the vertical. With a friction angle of 22.5 degrees at
    finger 5 (Exercise 12.13) its cone edges run exactly along the two sides meeting there.
    Exercises 12.5 to 12.14 remove fingers: pass ``fingers`` to keep only some.

    Parameters
    ----------
    fingers : iterable of int, optional
        The fingers (numbered 1 to 5) to keep, in the order given; default all five.
    mu : float or sequence of 5 floats, optional
        Friction coefficients of fingers 1 to 5 (>= 0), default frictionless.

    Returns
    -------
    Scene

    Raises
    ------
    ValueError
        If a finger number is not 1 to 5 or repeats, or ``mu`` is negative or of the wrong length.

    Examples
    --------
    >>> import grasping as g
    >>> bool(g.form_closure(triangle_five_fingers().wrenches()))
    True
    >>> bool(g.form_closure(triangle_five_fingers((1, 2, 3, 5)).wrenches()))
    False
    """
    mus = as_per_item(mu, "mu", 5, minimum=0.0)
    keep = (1, 2, 3, 4, 5) if fingers is None else tuple(fingers)
    if not keep or any(isinstance(k, bool) or k not in (1, 2, 3, 4, 5) for k in keep) or len(set(keep)) != len(keep):
        raise ValueError(f"fingers must be distinct finger numbers from 1 to 5, got {fingers!r}")
    verts = ((0.0, 0.0), (2.0, 0.0), (0.0, 2.0))
    every = {
        1: ((0.5, 0.0), (0.0, 1.0)),
        2: ((1.5, 0.0), (0.0, 1.0)),
        3: ((0.0, 0.5), (1.0, 0.0)),
        4: ((1.25, 0.75), _inward(verts[1], verts[2])),
        5: ((0.0, 2.0), (_S225, -_C225)),
    }
    contacts = tuple(Contact(every[k][0], every[k][1], mu=float(mus[k - 1]), name=str(k)) for k in keep)
    shapes = tuple(
        _pad(c.point, c.normal, width=0.5, name="finger 5") if c.name == "5"
        else triangle_finger(c.point, c.normal, size=0.3, name=f"finger {c.name}")
        for c in contacts
    )
    label = "all five fingers" if fingers is None else "fingers " + ", ".join(map(str, keep))
    return Scene(
        name="figure_12_29" if fingers is None else "figure_12_29_" + "".join(map(str, keep)),
        title=f"A right triangle held by {label}",
        figure="Figure 12.29",
        geometry=(
            "The right isosceles triangle (0, 0), (2, 0), (0, 2): legs along the axes, hypotenuse "
            "at 45 degrees from the vertical. Fingers 1 and 2 push up at (0.5, 0) and (1.5, 0); "
            "finger 3 pushes right at (0, 0.5); finger 4 pushes on the hypotenuse at (1.25, 0.75) "
            "along (-1, -1)/sqrt(2); finger 5 is a flat pad on the top corner (0, 2) pushing along "
            "the corner's bisector (sin 22.5, -cos 22.5), 22.5 degrees from the vertical. "
            f"Kept: {label}; friction " + ", ".join(f"{m:g}" for m in mus[[k - 1 for k in keep]]) + "."
        ),
        bodies=(Body(Polygon(verts), name="triangle"),),
        fingers=shapes,
        contacts=contacts,
    )


# --- Figure 12.30 ------------------------------------------------------------------------------

def square_five_contacts(add_sixth: bool = False) -> Scene:
    """Figure 12.30 / Exercise 12.15: a 4 x 4 square and five frictionless contacts, not in closure.

    Contact 5 (down at x = 1 on the top) and contact 1 (up at x = 1 on the bottom) push
    against each other along the line x = 1, so every feasible motion has its centre of
    rotation on that line; the others leave exactly the counterclockwise rotations about
    (1, c) with 1 <= c <= 3. A sixth
    frictionless contact gives force closure iff it blocks both end rotations, about (1, 1)
    and (1, 3): on the bottom with x < 1, on the top with x > 1, on the right side with
    y < 1 or on the left side with y > 3. ``add_sixth=True`` adds one such contact, down on
    the top at (3, 4).

    Parameters
    ----------
    add_sixth : bool, optional
        Add the sixth contact at (3, 4), pushing down.

    Returns
    -------
    Scene

    Examples
    --------
    >>> [c.name for c in square_five_contacts(add_sixth=True).contacts]
    ['1', '2', '3', '4', '5', '6']
    """
    contacts = [
        Contact((1.0, 0.0), (0.0, 1.0), name="1"),
        Contact((3.0, 0.0), (0.0, 1.0), name="2"),
        Contact((0.0, 1.0), (1.0, 0.0), name="3"),
        Contact((4.0, 3.0), (-1.0, 0.0), name="4"),
        Contact((1.0, 4.0), (0.0, -1.0), name="5"),
    ]
    if add_sixth:
        contacts.append(Contact((3.0, 4.0), (0.0, -1.0), name="6"))
    contacts = tuple(contacts)
    return Scene(
        name="figure_12_30" + ("_sixth" if add_sixth else ""),
        title="Five frictionless contacts on a square" + (", and a sixth" if add_sixth else ""),
        figure="Figure 12.30",
        geometry=(
            "The square [0, 4] x [0, 4]. Frictionless contacts push up on the bottom at x = 1 and "
            "x = 3, right on the left side at y = 1, left on the right side at y = 3 and down on "
            "the top at x = 1"
            + ("; a sixth pushes down on the top at (3, 4)." if add_sixth else ".")
        ),
        bodies=(Body(Polygon(((0.0, 0.0), (4.0, 0.0), (4.0, 4.0), (0.0, 4.0))), name="square"),),
        fingers=_tip_fingers(contacts, size=0.5),
        contacts=contacts,
    )


# --- Figure 12.31 ------------------------------------------------------------------------------

def disk_three_contacts() -> Scene:
    """Figure 12.31 / Exercise 12.16: a disk touched by three frictionless contacts.

    The unit disk, touched at 90, 225 and 315 degrees, each contact pushing toward the centre.

    Returns
    -------
    Scene

    Examples
    --------
    >>> disk_three_contacts().points.shape
    (3, 2)
    """
    angles = (90.0, 225.0, 315.0)
    contacts = tuple(
        Contact(_clean(_polar(1.0, a)), _clean(-_polar(1.0, a)), name=str(i + 1)) for i, a in enumerate(angles)
    )
    return Scene(
        name="figure_12_31",
        title="A disk and three frictionless contacts",
        figure="Figure 12.31",
        geometry=(
            "The unit disk centred at the origin, touched at 90, 225 and 315 degrees (top, lower "
            "left, lower right), each contact pushing toward the centre."
        ),
        bodies=(Body(Circle((0.0, 0.0), 1.0), name="disk"),),
        fingers=_tip_fingers(contacts, size=0.35),
        contacts=contacts,
    )


# --- Figure 12.32 ------------------------------------------------------------------------------

def l_shape_two_contacts(height: float = 1.5, mu=(1.0, 1.0)) -> Scene:
    """Figure 12.32 / Exercise 12.17: an L-shaped body held by two frictional contacts.

    Contact 1 pushes right on the outer left side at the given height. Contact 2 is a
    pointed finger in the inner corner (1, 1) of the L: a convex vertex in a concave one,
    which Section 12.1.5 treats as two point contacts, '2a' on the foot's top face and '2b'
    on the upright's inner face, sharing contact 2's friction coefficient.

    Parameters
    ----------
    height : float, optional
        Height of contact 1 on the left side, 0 < height < 3 (Exercise 12.17(c)'s x), default 1.5.
    mu : pair of floats, optional
        Friction coefficients of contacts 1 and 2 (>= 0), default (1, 1).

    Returns
    -------
    Scene

    Raises
    ------
    ValueError
        If ``height`` is outside (0, 3) or a friction coefficient is negative.

    Examples
    --------
    >>> import grasping as g
    >>> s = l_shape_two_contacts(1.5, mu=(1, 1))
    >>> bool(g.force_closure(s.points, s.normals, s.mu))
    True
    >>> s = l_shape_two_contacts(1.5, mu=(1, 0))
    >>> bool(g.force_closure(s.points, s.normals, s.mu))
    False
    """
    height = as_scalar(height, "height")
    if not 0.0 < height < 3.0:
        raise ValueError(f"height must lie strictly between 0 and 3 (on the left side), got {height:g}")
    mu1, mu2 = (float(m) for m in as_per_item(mu, "mu", 2, minimum=0.0))
    verts = ((0.0, 0.0), (3.0, 0.0), (3.0, 1.0), (1.0, 1.0), (1.0, 3.0), (0.0, 3.0))
    contacts = (
        Contact((0.0, height), (1.0, 0.0), mu=mu1, name="1"),
        Contact((1.0, 1.0), (0.0, -1.0), mu=mu2, name="2a"),
        Contact((1.0, 1.0), (-1.0, 0.0), mu=mu2, name="2b"),
    )
    fingers = (
        triangle_finger((0.0, height), (1.0, 0.0), size=0.4, name="finger 1"),
        triangle_finger((1.0, 1.0), (-1.0, -1.0), size=0.6, name="finger 2"),
    )
    return Scene(
        name="figure_12_32",
        title="An L-shaped body and two frictional contacts",
        figure="Figure 12.32",
        geometry=(
            "The L with corners (0, 0), (3, 0), (3, 1), (1, 1), (1, 3), (0, 3): a 3 x 1 foot and a "
            f"1 x 3 upright. Contact 1 pushes right on the left side at (0, {height:g}), mu = {mu1:g}. "
            "Contact 2 is a pointed finger wedged in the inner corner (1, 1), touching the foot "
            f"(normal (0, -1)) and the upright (normal (-1, 0)), mu = {mu2:g}."
        ),
        bodies=(Body(Polygon(verts), name="L"),),
        fingers=fingers,
        contacts=contacts,
    )


# --- Figure 12.33 ------------------------------------------------------------------------------

def square_three_contacts(mu: float = 0.5, c: float = 0.25, h: float = 0.5) -> Scene:
    """Figure 12.33 / Exercise 12.18: a unit square, one frictional and two frictionless contacts.

    f2 pushes right on the left side at height h, f3 down on the top at distance c from the
    left, and f1 (friction mu) up on the bottom at distance c from the right.

    Parameters
    ----------
    mu : float, optional
        Friction coefficient of f1 (>= 0), default 0.5.
    c, h : float, optional
        The figure's two lengths, each strictly between 0 and 1 (defaults 1/4 and 1/2).

    Returns
    -------
    Scene

    Raises
    ------
    ValueError
        If ``mu`` is negative or ``c`` or ``h`` is outside (0, 1).

    Examples
    --------
    >>> square_three_contacts(0.5).mu.tolist()
    [0.5, 0.0, 0.0]
    """
    mu = as_scalar(mu, "mu", minimum=0.0)
    for value, name in ((c, "c"), (h, "h")):
        v = as_scalar(value, name)
        if not 0.0 < v < 1.0:
            raise ValueError(f"{name} must lie strictly between 0 and 1, got {v:g}")
    c, h = float(c), float(h)
    contacts = (
        Contact((1.0 - c, 0.0), (0.0, 1.0), mu=mu, name="f1"),
        Contact((0.0, h), (1.0, 0.0), name="f2"),
        Contact((c, 1.0), (0.0, -1.0), name="f3"),
    )
    return Scene(
        name="figure_12_33",
        title="A square held by three contacts, one with friction",
        figure="Figure 12.33",
        geometry=(
            f"The unit square [0, 1] x [0, 1] with c = {c:g}, h = {h:g}. f1 pushes up on the bottom at "
            f"(1 - c, 0) = ({1 - c:g}, 0) with friction {mu:g}; f2 (frictionless) pushes right on the "
            f"left side at (0, h) = (0, {h:g}); f3 (frictionless) pushes down on the top at (c, 1) = "
            f"({c:g}, 1)."
        ),
        bodies=(Body(Polygon(((0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0))), name="square"),),
        fingers=_tip_fingers(contacts, size=0.2),
        contacts=contacts,
    )


# --- Figure 12.34 ------------------------------------------------------------------------------

def grasp_abc(part: str = "a", *, beta: float = 45.0) -> Scene:
    """Figure 12.34 / Exercise 12.19: two planar grasps with contacts A, B and C.

    (a) A 2 x 1 rectangle: A pushes up on the bottom at (0.5, 0) and B left on the right
    side at (2, 0.75), both with mu = 1; C pushes down on the top at (1, 1), frictionless.

    (b) The triangle (-1, 0), (1, 0), (0, 2): frictionless A and B push on the midpoints of
    its slanted sides; C pushes up on the bottom at (0.5, 0) with a friction cone of
    half-angle beta.

    Parameters
    ----------
    part : {'a', 'b'}
    beta : float, optional
        Half-angle of C's friction cone in degrees, 0 <= beta < 90, for part (b) (default 45).

    Returns
    -------
    Scene

    Raises
    ------
    ValueError
        If ``part`` is not 'a' or 'b', or ``beta`` is outside [0, 90).

    Examples
    --------
    >>> [c.name for c in grasp_abc("b").contacts], round(float(grasp_abc("b", beta=45).mu[2]), 12)
    (['A', 'B', 'C'], 1.0)
    """
    choice(part, "part", ("a", "b"))
    beta = as_scalar(beta, "beta", minimum=0.0)
    if beta >= 90.0:
        raise ValueError(f"beta must be below 90 degrees, got {beta:g}")
    if part == "a":
        contacts = (
            Contact((0.5, 0.0), (0.0, 1.0), mu=1.0, name="A"),
            Contact((2.0, 0.75), (-1.0, 0.0), mu=1.0, name="B"),
            Contact((1.0, 1.0), (0.0, -1.0), mu=0.0, name="C"),
        )
        return Scene(
            name="figure_12_34a",
            title="Contacts A and B with friction, C without",
            figure="Figure 12.34(a)",
            geometry=(
                "The rectangle [0, 2] x [0, 1]. A pushes up on the bottom at (0.5, 0) and B pushes "
                "left on the right side at (2, 0.75), both with mu = 1; C pushes down on the top at "
                "(1, 1), frictionless."
            ),
            bodies=(Body(Polygon(((0.0, 0.0), (2.0, 0.0), (2.0, 1.0), (0.0, 1.0))), name="rectangle"),),
            fingers=_tip_fingers(contacts, size=0.3),
            contacts=contacts,
        )
    verts = ((-1.0, 0.0), (1.0, 0.0), (0.0, 2.0))
    mu_c = float(np.tan(np.radians(beta)))
    contacts = (
        Contact((-0.5, 1.0), _inward(verts[2], verts[0]), name="A"),
        Contact((0.5, 1.0), _inward(verts[1], verts[2]), name="B"),
        Contact((0.5, 0.0), (0.0, 1.0), mu=mu_c, name="C"),
    )
    return Scene(
        name="figure_12_34b",
        title=f"A and B frictionless, C with a {beta:g}-degree cone",
        figure="Figure 12.34(b)",
        geometry=(
            "The triangle (-1, 0), (1, 0), (0, 2). A and B, frictionless, push on the midpoints "
            "(-0.5, 1) and (0.5, 1) of the slanted sides along (2, -1)/sqrt(5) and (-2, -1)/sqrt(5); "
            f"their lines meet at (0, 0.75). C pushes up on the bottom at (0.5, 0) with half-angle "
            f"beta = {beta:g} degrees (mu = tan beta)."
        ),
        bodies=(Body(Polygon(verts), name="triangle"),),
        fingers=_tip_fingers(contacts, size=0.3),
        contacts=contacts,
    )


def all_scenes() -> tuple:
    """Every scene of this module, each variant once: for galleries and tests.

    Returns
    -------
    tuple of Scene

    Examples
    --------
    >>> len(all_scenes()) > 10
    True
    """
    return (
        *(first_order_grasps(p) for p in "abcdef"),
        two_form_closure_grasps("left"),
        two_form_closure_grasps("right"),
        wrench_polygons("a"),
        wrench_polygons("b"),
        triangle_two_fingers(0.25),
        triangle_two_fingers(1.0),
        triangle_five_fingers(),
        square_five_contacts(),
        square_five_contacts(add_sixth=True),
        disk_three_contacts(),
        l_shape_two_contacts(),
        square_three_contacts(),
        grasp_abc("a"),
        grasp_abc("b"),
    )
