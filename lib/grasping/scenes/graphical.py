"""Scenes of the planar graphical methods: CoRs (Figures 12.7, 12.9-12.13) and wrenches (12.20, 12.21)."""

from __future__ import annotations

import numpy as np

from ._model import Body, Contact, Polygon, Scene, disk_finger, triangle_finger

__all__ = [
    "figure_12_7",
    "figure_12_9",
    "figure_12_10",
    "figure_12_11",
    "example_12_5",
    "figure_12_13",
    "figure_12_20",
    "figure_12_21",
]

_S2 = np.sqrt(0.5)


def _cor_twist(point, sign: str) -> tuple:
    """The twist of a CoR with |omega| = 1 (kept here so that scenes stay plain data)."""
    s = 1.0 if sign == "+" else -1.0
    x, y = point
    return (s, s * y + 0.0, -s * x + 0.0)


def figure_12_7() -> Scene:
    """Figure 12.7: the velocities of two points of a body fix its CoR, here a '+' CoR.

    ``extras``: ``twist`` (the body's twist), ``points`` and ``velocities`` (two body points
    and their velocities), ``cor`` (the CoR point and sign).

    Returns
    -------
    Scene
        One body and no contacts; the motion is in ``extras``.

    Examples
    --------
    A unit-rate '+' rotation about (-1, 2.5), as the twist (omega_z, v_x, v_y), and the
    velocities of the two marked points:

    >>> s = figure_12_7()
    >>> s.extras["twist"], s.extras["velocities"]
    ((1.0, 2.5, 1.0), ((2.0, 1.5), (1.5, 3.0)))
    """
    cor, w = (-1.0, 2.5), 1.0
    points = ((0.5, 0.5), (2.0, 1.0))
    velocities = tuple((-w * (p[1] - cor[1]), w * (p[0] - cor[0])) for p in points)
    return Scene(
        name="figure_12_7",
        title="The CoR from the velocities of two points",
        figure="Figure 12.7",
        geometry=(
            "Body: the rectangle [0, 2.5] x [0, 1.5] turning counterclockwise at 1 rad/s about (-1, 2.5). "
            "The points (0.5, 0.5) and (2, 1) then move with velocities (2, 1.5) and (1.5, 3); the lines "
            "through them normal to their velocities meet at the CoR."
        ),
        bodies=(Body(Polygon(((0.0, 0.0), (2.5, 0.0), (2.5, 1.5), (0.0, 1.5))), name="body"),),
        extras={"twist": _cor_twist(cor, "+"), "points": points, "velocities": velocities,
                "cor": (cor, "+")},
    )


def figure_12_9() -> Scene:
    """Figure 12.9: a twist cone whose CoRs form a '+' and a '-' region that meet at infinity.

    ``extras``: ``twists`` (3 x 3 generators as columns) and ``cors`` ((point, sign) of each).

    Returns
    -------
    Scene
        No bodies and no contacts; only the cone's generators in ``extras``.

    Examples
    --------
    The generating twists (omega_z, v_x, v_y) are the columns:

    >>> figure_12_9().extras["twists"]
    array([[ 1. ,  1. , -1. ],
           [ 0. ,  0. , -1.5],
           [ 0. , -2. ,  1. ]])
    """
    cors = (((0.0, 0.0), "+"), ((2.0, 0.0), "+"), ((1.0, 1.5), "-"))
    return Scene(
        name="figure_12_9",
        title="A twist cone drawn as CoRs",
        figure="Figure 12.9",
        geometry=(
            "The cone pos({V1, V2, V3}) of nonnegative combinations of three unit-rate twists: "
            "counterclockwise about (0, 0) and (2, 0), clockwise about (1, 1.5). Its '+' CoRs lie "
            "below the segment from (0, 0) to (2, 0), its '-' CoRs above (1, 1.5), and the two "
            "regions join through the translations at infinity."
        ),
        extras={"twists": np.array([_cor_twist(p, s) for p, s in cors]).T, "cors": cors},
    )


_FIG_12_10 = {
    "a": ((((0.0, 0.0), "+"), ((2.0, 1.0), "+")),
          "two '+' CoRs at (0, 0) and (2, 1): their combinations are the segment between them"),
    "b": ((((0.0, 0.0), "+"), ((2.0, 1.0), "-")),
          "a '+' CoR at (0, 0) and a '-' CoR at (2, 1): the rest of their line, through infinity"),
    "c": ((((0.0, 0.0), "+"), ((2.0, 0.0), "+"), ((0.5, 1.5), "+")),
          "three '+' CoRs at (0, 0), (2, 0) and (0.5, 1.5): the triangle they span"),
    "d": ((((0.0, 0.0), "+"), ((2.0, 0.0), "+"), ((0.5, 1.5), "-")),
          "two '+' CoRs at (0, 0) and (2, 0) and a '-' CoR at (0.5, 1.5)"),
}


def figure_12_10(part: str = "a") -> Scene:
    """Figure 12.10 (a)-(d): CoR regions of nonnegative combinations of two or three twists.

    ``extras``: ``twists`` (3 x k generators as columns) and ``cors`` ((point, sign) of each).

    Parameters
    ----------
    part : {'a', 'b', 'c', 'd'}, optional
        The panel: (a) and (b) combine two twists, (c) and (d) three.

    Returns
    -------
    Scene
        No bodies and no contacts; only the generators in ``extras``.

    Raises
    ------
    ValueError
        If ``part`` is not one of 'a', 'b', 'c', 'd'.

    Examples
    --------
    Panel (b): a '+' CoR at (0, 0) and a '-' CoR at (2, 1), as unit-rate twist columns.

    >>> s = figure_12_10("b")
    >>> s.extras["cors"]
    (((0.0, 0.0), '+'), ((2.0, 1.0), '-'))
    >>> s.extras["twists"]
    array([[ 1., -1.],
           [ 0., -1.],
           [ 0.,  2.]])
    """
    if part not in _FIG_12_10:
        raise ValueError(f"part must be one of 'a', 'b', 'c', 'd', got {part!r}")
    cors, words = _FIG_12_10[part]
    return Scene(
        name=f"figure_12_10{part}",
        title=f"Figure 12.10({part}): positive combinations of CoRs",
        figure=f"Figure 12.10({part})",
        geometry=f"Unit-rate twists with {words}.",
        extras={"twists": np.array([_cor_twist(p, s) for p, s in cors]).T, "cors": cors},
    )


def figure_12_11() -> Scene:
    """Figure 12.11: a stationary triangular finger under a movable body; three labelled CoRs.

    ``extras``: ``cors``: three (point, sign) pairs: left of the normal, and on the normal
    above the contact with either sign.

    Returns
    -------
    Scene
        One body, one finger and its contact at the origin.

    Examples
    --------
    >>> s = figure_12_11()
    >>> s.points.tolist(), s.normals.tolist(), s.wrenches()[:, 0].tolist()
    ([[0.0, 0.0]], [[0.0, 1.0]], [0.0, 0.0, 1.0])
    """
    contact = Contact((0.0, 0.0), (0.0, 1.0), name="1")
    return Scene(
        name="figure_12_11",
        title="CoRs allowed by one stationary contact",
        figure="Figure 12.11",
        geometry=(
            "Body: the rectangle [-1.5, 1.5] x [0, 1] resting with its bottom edge on the tip of a "
            "stationary triangular finger at the origin; inward normal (0, 1). Sample CoRs: '+' at "
            "(-1, 1), '+' at (0, 1) and '-' at (0, 1)."
        ),
        bodies=(Body(Polygon(((-1.5, 0.0), (1.5, 0.0), (1.5, 1.0), (-1.5, 1.0))), name="body"),),
        fingers=(triangle_finger((0.0, 0.0), (0.0, 1.0), size=0.5, name="finger"),),
        contacts=(contact,),
        extras={"cors": (((-1.0, 1.0), "+"), ((0.0, 1.0), "+"), ((0.0, 1.0), "-"))},
    )


# The body of Example 12.5 / Figures 12.12 and 12.13: a convex hexagon standing on the table.
_HEXAGON = ((0.0, 0.0), (2.0, 0.0), (2.0, 1.0), (1.0, 2.0), (0.0, 2.0), (-0.5, 0.25))
_TABLE = (Contact((0.0, 0.0), (0.0, 1.0), name="1"), Contact((2.0, 0.0), (0.0, 1.0), name="2"))
_FINGER = Contact((1.25, 1.75), (-_S2, -_S2), name="3")
_GEOMETRY_12_5 = (
    "Body: the convex hexagon (0, 0), (2, 0), (2, 1), (1, 2), (0, 2), (-0.5, 0.25) standing on the "
    "table y = 0, touching it at the corners (0, 0) (contact 1) and (2, 0) (contact 2), normals (0, 1). "
    "A stationary finger touches the slanted edge x + y = 3 at (1.25, 1.75) (contact 3), normal "
    "(-1, -1)/sqrt(2). Feasible '+' CoRs: x <= 0 and y <= x + 0.5 (a wedge opening to the left and "
    "down, corner (0, 0.5)); '-' CoRs: x >= 2 and y >= x + 0.5 (corner (2, 2.5)); translations: "
    "directions from 135 to 180 degrees. The '+' corner (0, 0.5) has mode SrBSr."
)


def example_12_5() -> Scene:
    """Example 12.5 / Figure 12.12: a body on a table, pressed by a stationary finger.

    Its feasible CoRs form one convex region that wraps around infinity; the '+' CoR at
    (0, 0.5), on the normals of contacts 1 and 3, has contact mode SrBSr.

    Returns
    -------
    Scene
        One body, the finger and three contacts: 1 and 2 on the table, 3 the finger;
        ``extras['table']`` is the table's segment and ``extras['sr_b_sr']`` that CoR.

    Examples
    --------
    The wrenches (m_z, f_x, f_y) of contacts 1, 2 and 3 as columns:

    >>> np.round(example_12_5().wrenches(), 4)
    array([[ 0.    ,  2.    ,  0.3536],
           [ 0.    ,  0.    , -0.7071],
           [ 1.    ,  1.    , -0.7071]])
    """
    return Scene(
        name="example_12_5",
        title="A body on a table touched by a stationary finger",
        figure="Figure 12.12",
        geometry=_GEOMETRY_12_5,
        bodies=(Body(Polygon(_HEXAGON), name="body"),),
        fingers=(triangle_finger(_FINGER.point, _FINGER.normal, size=0.45, name="finger"),),
        contacts=_TABLE + (_FINGER,),
        extras={"table": ((-1.5, 0.0), (3.5, 0.0)), "sr_b_sr": ((0.0, 0.5), "+")},
    )


def figure_12_13(part: str = "left") -> Scene:
    """Figure 12.13: the body of Example 12.5 with a fourth contact, first limiting it, then closing it.

    'left': the three contacts of Example 12.5. 'middle': a fourth finger, a flat face pressing
    the body's corner (-0.5, 0.25) with normal (1, 0), leaves only a small triangle of '+' CoRs.
    'right': the same finger tilted so its normal is (cos 30 deg, sin 30 deg): no motion is left
    (form closure).

    Parameters
    ----------
    part : {'left', 'middle', 'right'}, optional
        The panel of the figure.

    Returns
    -------
    Scene
        The body of Example 12.5 with three contacts ('left') or four ('middle', 'right').

    Raises
    ------
    ValueError
        If ``part`` is not 'left', 'middle' or 'right'.

    Examples
    --------
    >>> s = figure_12_13("right")
    >>> len(s.contacts), s.points[3].tolist(), np.round(s.normals[3], 4).tolist()
    (4, [-0.5, 0.25], [0.866, 0.5])
    """
    parts = ("left", "middle", "right")
    if part not in parts:
        raise ValueError(f"part must be one of {', '.join(map(repr, parts))}, got {part!r}")
    contacts = _TABLE + (_FINGER,)
    fingers = [triangle_finger(_FINGER.point, _FINGER.normal, size=0.45, name="finger 3")]
    extra = ""
    if part != "left":
        a = 0.0 if part == "middle" else np.pi / 6
        n = (float(np.cos(a)), float(np.sin(a)))
        contacts = contacts + (Contact((-0.5, 0.25), n, name="4"),)
        fingers.append(disk_finger((-0.5, 0.25), n, radius=0.15, name="finger 4"))
        extra = (
            " Contact 4: a finger pressing the corner (-0.5, 0.25) with its flat face, normal "
            + ("(1, 0): the feasible CoRs shrink to the '+' triangle (0, 0.5), (0, 0.25), (-0.25, 0.25)."
               if part == "middle" else "(cos 30 deg, sin 30 deg): no twist is feasible (form closure).")
        )
    return Scene(
        name=f"figure_12_13_{part}",
        title={"left": "Three contacts", "middle": "A fourth contact", "right": "Form closure"}[part],
        figure=f"Figure 12.13 ({part})",
        geometry=_GEOMETRY_12_5 + extra,
        bodies=(Body(Polygon(_HEXAGON), name="body"),),
        fingers=tuple(fingers),
        contacts=contacts,
        extras={"table": ((-1.5, 0.0), (3.5, 0.0))},
    )


def figure_12_20() -> Scene:
    """Figure 12.20: the wrench (2.5, -1, 2) as an arrow, and the sum of two wrenches.

    ``extras``: ``wrench`` (the book's wrench) and ``other`` (a second wrench to add to it).

    Returns
    -------
    Scene
        No bodies and no contacts; the two wrenches (m_z, f_x, f_y) are in ``extras``.

    Examples
    --------
    >>> s = figure_12_20()
    >>> s.extras["wrench"], s.extras["other"]
    ((2.5, -1.0, 2.0), (-1.0, 1.0, 0.5))
    """
    return Scene(
        name="figure_12_20",
        title="A planar wrench as an arrow",
        figure="Figure 12.20",
        geometry=(
            "The wrench F = (m_z, f_x, f_y) = (2.5, -1, 2): its arrow starts at (1, 0.5) and ends at "
            "(0, 2.5). A second wrench (-1, 1, 0.5), with arrow from (-0.4, 0.8) to (0.6, 1.3), is "
            "added to it by sliding both arrows to where their lines cross."
        ),
        extras={"wrench": (2.5, -1.0, 2.0), "other": (-1.0, 1.0, 0.5)},
    )


def figure_12_21(part: str = "c") -> Scene:
    """Figure 12.21: moment labels of one, two, three and four lines of force on a slab.

    (a) the first edge of a friction cone at the origin (mu = 0.5); (b) both edges; (c) plus a
    frictionless finger pressing down at (-1, 1): a single triangle of '+' labels remains;
    (d) plus a frictionless contact pushing up at (-2, 0), passing clockwise around that
    triangle: nothing stays consistently labelled and the wrenches span all of R^3.

    ``extras``: ``wrenches`` (3 x k, the lines of force as columns).

    Parameters
    ----------
    part : {'a', 'b', 'c', 'd'}, optional
        How many lines of force: one, two, three or four ('d' is the fourth-wrench case).

    Returns
    -------
    Scene
        The slab, the contacts in use with their fingers, and the wrenches in ``extras``.

    Raises
    ------
    ValueError
        If ``part`` is not one of 'a', 'b', 'c', 'd'.

    Examples
    --------
    Panel (c): the two friction-cone edges at the origin and the finger's wrench, as
    columns (m_z, f_x, f_y):

    >>> np.round(figure_12_21("c").extras["wrenches"], 4)
    array([[ 0.    ,  0.    ,  1.    ],
           [-0.4472,  0.4472,  0.    ],
           [ 0.8944,  0.8944, -1.    ]])
    """
    parts = ("a", "b", "c", "d")
    if part not in parts:
        raise ValueError(f"part must be one of 'a', 'b', 'c', 'd', got {part!r}")
    from ..friction import friction_cone_wrenches

    all_contacts = (
        Contact((0.0, 0.0), (0.0, 1.0), mu=0.5, name="1"),
        Contact((-1.0, 1.0), (0.0, -1.0), name="2"),
        Contact((-2.0, 0.0), (0.0, 1.0), name="3"),
    )
    used = {"a": 1, "b": 1, "c": 2, "d": 3}[part]
    contacts = all_contacts[:used]
    F, _ = friction_cone_wrenches([c.point for c in contacts], [c.normal for c in contacts],
                                  [c.mu for c in contacts])
    if part == "a":
        F = F[:, :1]
    return Scene(
        name=f"figure_12_21{part}",
        title=f"Figure 12.21({part}): moment labels",
        figure=f"Figure 12.21({part})" if part != "d" else "Figure 12.21 (a fourth wrench)",
        geometry=(
            "Body: the slab [-2.5, 0.5] x [0, 1]. Contact 1 at (0, 0), normal (0, 1), mu = 0.5: edges "
            "along (-0.5, 1) and (0.5, 1) through the origin. Contact 2: frictionless, at (-1, 1), "
            "normal (0, -1). Contact 3: frictionless, at (-2, 0), normal (0, 1). With three lines "
            "the '+' labels fill the triangle (0, 0), (-1, 2), (-1, -2)."
        ),
        bodies=(Body(Polygon(((-2.5, 0.0), (0.5, 0.0), (0.5, 1.0), (-2.5, 1.0))), name="slab"),),
        fingers=tuple(disk_finger(c.point, c.normal, radius=0.12, name=f"finger {c.name}") for c in contacts),
        contacts=contacts,
        extras={"wrenches": F},
    )
