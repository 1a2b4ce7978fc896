"""Scenes of Sections 12.1.2-12.1.3 (contact kinematics): Figures 12.3, 12.4 and 12.5."""

from __future__ import annotations

import numpy as np

from ._model import Body, Circle, Contact, Finger, Polygon, Scene, triangle_finger

__all__ = ["all_scenes", "example_12_2", "example_12_3", "example_12_4"]

_S = float(np.sqrt(3) / 2)


def example_12_2() -> Scene:
    """Figure 12.3 / Example 12.2: body B touches body A at p = (1, 2, 0) with normal n = (0, 1, 0) into A.

    Drawn in the z = 0 plane: A (body 1) is a disk resting on the flat top of B (body 2).
    ``extras`` holds the spatial point and normal and the planar wrench (m_z, f_x, f_y) = (1, 0, 1).

    Returns
    -------
    Scene
        Two bodies, A (1) and B (2), and the one contact p, whose normal points into A.

    Examples
    --------
    >>> s = example_12_2()
    >>> s.points.tolist(), s.normals.tolist(), s.wrenches()[:, 0].tolist()
    ([[1.0, 2.0]], [[0.0, 1.0]], [1.0, 0.0, 1.0])
    """
    contact = Contact((1.0, 2.0), (0.0, 1.0), name="p", body=1, other=2)
    return Scene(
        name="example_12_2",
        title="One contact between bodies A and B",
        figure="Figure 12.3",
        geometry=(
            "Body A is the disk of radius 1 centred at (1, 3); body B is the box [-0.5, 2.5] x [1, 2]. "
            "They touch at p = (1, 2) (spatially (1, 2, 0)); the normal n = (0, 1) points up into A. "
            "In the planar view B is stationary and A moves in the z = 0 plane."
        ),
        bodies=(
            Body(Circle((1.0, 3.0), 1.0), name="A"),
            Body(Polygon(((-0.5, 1.0), (2.5, 1.0), (2.5, 2.0), (-0.5, 2.0))), name="B"),
        ),
        contacts=(contact,),
        extras={"point_3d": (1.0, 2.0, 0.0), "normal_3d": (0.0, 1.0, 0.0), "wrench_planar": (1.0, 0.0, 1.0)},
    )


def _clean(v) -> tuple:
    """A point as a tuple of floats, with round-off zeros made exact (no -0.0 or 1e-17)."""
    v = np.asarray(v, dtype=float)
    return tuple(float(x) + 0.0 for x in np.where(np.abs(v) < 1e-12, 0.0, v))


def _hexagon():
    return ((1.0, 0.0), (0.5, _S), (-0.5, _S), (-1.0, 0.0), (-0.5, -_S), (0.5, -_S))


# contact i sits at the midpoint of the edge whose outward normal is at angle phi_i
_FINGERS = ((150.0, "upper-left finger"), (30.0, "upper-right finger"), (270.0, "lower finger"))
_V3 = (0.0, 1.0, -1.0)  # planar twist of the moving lower finger: right and down, away from the hexagon


def example_12_3(panel: str = "c", *, moving: bool = True) -> Scene:
    """Figure 12.4 / Example 12.3: a translating hexagon touched by one, two or three fingers.

    Parameters
    ----------
    panel : {'a', 'b', 'c'}
        (a) the upper-left finger alone; (b) with the upper-right finger; (c) with the lower
        finger too, which moves with V_3 = (0, 1, -1) (planar (omega_z, v_x, v_y)).
    moving : bool, optional
        Panel (c) only: set False to hold the lower finger still (the caption's last
        sentence: then only RRR is feasible).

    Returns
    -------
    Scene
        One hexagon and one, two or three contacts (named 1, 2, 3) with their fingers.

    Raises
    ------
    ValueError
        If ``panel`` is not 'a', 'b' or 'c'.

    Notes
    -----
    The hexagon may only translate: ``extras['subspace'] == 'translation'``.
    ``extras['other_twists']`` gives the partner's planar twist at each contact.

    Examples
    --------
    Panel (c): the inward normals of the three contacts, and the lower finger's twist.

    >>> s = example_12_3("c")
    >>> np.round(s.normals, 4).tolist(), s.extras["other_twists"][2]
    ([[0.866, -0.5], [-0.866, -0.5], [0.0, 1.0]], (0.0, 1.0, -1.0))
    """
    if panel not in ("a", "b", "c"):
        raise ValueError(f"panel must be 'a', 'b' or 'c', got {panel!r}")
    count = {"a": 1, "b": 2, "c": 3}[panel]
    contacts, fingers, others = [], [], []
    for i, (phi, label) in enumerate(_FINGERS[:count]):
        out = np.array([np.cos(np.radians(phi)), np.sin(np.radians(phi))])
        p, n = _clean(_S * out), _clean(-out)
        contacts.append(Contact(p, n, name=str(i + 1)))
        finger = triangle_finger(p, n, size=0.45, name=label)
        twist = (0.0, 0.0, 0.0)
        if i == 2 and moving:
            twist = _V3
            finger = Finger(finger.shape, name=label, velocity=_V3)
        fingers.append(finger)
        others.append(twist)
    third = (
        "The lower finger, on the bottom edge at (0, -0.866) with normal (0, 1), "
        + ("moves with V_3 = (0, 1, -1): right and down, away from the hexagon. "
           "Feasible translations form the triangle with vertices (0, 0), (-0.577, -1), (0.577, -1); "
           "V_3 = (1, -1) lies outside it, beyond the upper-right finger's constraint, so the lower "
           "finger cannot roll. "
           if moving else "is stationary, which leaves only the zero twist. ")
        if count == 3 else ""
    )
    return Scene(
        name=f"example_12_3{panel}" + ("" if moving or count < 3 else "_stationary"),
        title={"a": "One stationary finger", "b": "Two stationary fingers",
               "c": "Three fingers, one moving" if moving else "Three stationary fingers"}[panel],
        figure="Figure 12.4",
        geometry=(
            "A regular hexagon of circumradius 1 centred at the origin, with flat top and bottom "
            "(vertices at 0, 60, ..., 300 degrees); it may only translate, V = (0, v_x, v_y). "
            "Each finger touches the midpoint of an edge (distance sqrt(3)/2 from the centre) and "
            "pushes along its inward normal. The upper-left finger (contact 1) is on the edge facing "
            "150 degrees, normal (0.866, -0.5); the upper-right finger (contact 2) on the edge facing "
            "30 degrees, normal (-0.866, -0.5). Together they leave the 60-degree cone of downward "
            "translations between the directions at 240 and 300 degrees. " + third
        ),
        bodies=(Body(Polygon(_hexagon()), name="hexagon"),),
        fingers=tuple(fingers),
        contacts=tuple(contacts),
        extras={"subspace": "translation", "other_twists": tuple(others)},
    )


def example_12_4() -> Scene:
    """Figure 12.5 / Example 12.4: three stationary contacts given by their lines of force.

    The book prints F1 = (0, 1, -2), F2 = (-1, 0, 1), F3 = (1, 0, 1) "written (m_z, f_x, f_y)",
    but its three inequalities (v_y - 2 omega_z >= 0, -v_x + omega_z >= 0, v_x + omega_z >= 0)
    and the truncation of Figure 12.5 at v_y = 2 fit only the reading (f_x, f_y, m_z). In our
    (m_z, f_x, f_y) order the wrenches are F1 = (-2, 0, 1), F2 = (1, -1, 0), F3 = (1, 1, 0),
    and the contacts below lie on those lines of force. ``extras['book_wrenches']`` keeps
    the printed triples.

    Returns
    -------
    Scene
        Three contacts and no body; ``extras`` also holds each ``lines_of_force`` as a
        (point, direction) pair and where the drawing is truncated.

    Examples
    --------
    The wrenches (m_z, f_x, f_y) F1, F2, F3 are the columns:

    >>> example_12_4().wrenches()
    array([[-2.,  1.,  1.],
           [ 0., -1.,  1.],
           [ 1.,  0.,  0.]])
    """
    contacts = (
        Contact((-2.0, -1.5), (0.0, 1.0), name="1"),
        Contact((1.5, 1.0), (-1.0, 0.0), name="2"),
        Contact((-2.5, -1.0), (1.0, 0.0), name="3"),
    )
    return Scene(
        name="example_12_4",
        title="Three lines of force and their twist cone",
        figure="Figure 12.5",
        geometry=(
            "Three stationary frictionless contacts; the body is not drawn (any body with these "
            "contacts, e.g. the square [-2.5, 1.5] x [-1.5, 1.5], has the same feasible twists). "
            "Contact 1 pushes up along the line x = -2 (at (-2, -1.5)); contact 2 pushes in -x along "
            "y = 1 (at (1.5, 1)); contact 3 pushes in +x along y = -1 (at (-2.5, -1)). Their wrenches "
            "(m_z, f_x, f_y) are (-2, 0, 1), (1, -1, 0), (1, 1, 0): the book's triples read as "
            "(f_x, f_y, m_z). The twist cone is drawn truncated at v_y = 2."
        ),
        contacts=contacts,
        extras={
            "book_wrenches": ((0.0, 1.0, -2.0), (-1.0, 0.0, 1.0), (1.0, 0.0, 1.0)),
            "lines_of_force": (((-2.0, 0.0), (0.0, 1.0)), ((0.0, 1.0), (-1.0, 0.0)), ((0.0, -1.0), (1.0, 0.0))),
            "truncate": ("v_y", 2.0),
        },
    )


def all_scenes() -> tuple:
    """Every scene of this module, each variant once: for galleries and tests.

    Returns
    -------
    tuple of Scene

    Examples
    --------
    >>> [s.name for s in all_scenes()]
    ['example_12_2', 'example_12_3a', 'example_12_3b', 'example_12_3c', 'example_12_3c_stationary', 'example_12_4']
    """
    return (
        example_12_2(),
        example_12_3("a"),
        example_12_3("b"),
        example_12_3("c"),
        example_12_3("c", moving=False),
        example_12_4(),
    )
