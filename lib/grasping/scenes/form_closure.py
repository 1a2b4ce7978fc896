"""Scenes of Section 12.1.7 (form closure): Figures 12.13 to 12.15, and our own grasps."""

from __future__ import annotations

import numpy as np

from .._validate import as_int
from ._model import Body, Box, Circle, Contact, Polygon, Scene, disk_finger

__all__ = ["example_12_7", "pinwheel_square", "three_finger_triangle", "disk_with_fingers", "cube_seven_fingers"]


def example_12_7(grasp: int = 1) -> Scene:
    """Figure 12.15 / Example 12.7: two fingers inside a hole, each touching two of its edges.

    The hole is the rectangle [0, 2] x [0, 1]; the body around it is [-1.5, 3.5] x [-1, 2].
    Grasp 1 puts one finger in the lower-left corner (0, 0) and the other in the upper-right
    corner (2, 1): its wrenches are the columns of the book's first matrix F. Grasp 2 moves
    the right finger to the lower-right corner (2, 0), giving the book's second F.

    Parameters
    ----------
    grasp : {1, 2}, optional
        Which of the example's two grasps.

    Returns
    -------
    Scene
        One body with a hole, two disk fingers and four frictionless contacts named 1 to 4.

    Raises
    ------
    ValueError
        If ``grasp`` is not 1 or 2.

    Examples
    --------
    Grasp 1: the wrenches (m_z, f_x, f_y) of contacts 1 to 4 are the columns.

    >>> example_12_7(1).wrenches()
    array([[ 0.,  0., -1.,  2.],
           [-1.,  0.,  1.,  0.],
           [ 0., -1.,  0.,  1.]])
    """
    if grasp not in (1, 2):
        raise ValueError(f"grasp must be 1 or 2, got {grasp!r}")
    outer = ((-1.5, -1.0), (3.5, -1.0), (3.5, 2.0), (-1.5, 2.0))
    hole = ((0.0, 0.0), (0.0, 1.0), (2.0, 1.0), (2.0, 0.0))
    right = (2.0, 1.0) if grasp == 1 else (2.0, 0.0)
    right_vertical = (0.0, 1.0) if grasp == 1 else (0.0, -1.0)
    contacts = (
        Contact((0.0, 0.0), (-1.0, 0.0), name="1"),
        Contact((0.0, 0.0), (0.0, -1.0), name="2"),
        Contact(right, (1.0, 0.0), name="3"),
        Contact(right, right_vertical, name="4"),
    )
    r = 0.15
    fingers = (
        disk_finger((0.0, 0.0), (-1.0, -1.0), radius=r, name="left finger"),
        disk_finger(right, (1.0, right_vertical[1]), radius=r, name="right finger"),
    )
    return Scene(
        name=f"example_12_7_grasp{grasp}",
        title=(
            "Two fingers in opposite corners of the hole"
            if grasp == 1
            else "The right finger moved to the lower-right corner"
        ),
        figure="Figure 12.15",
        geometry=(
            "Body: the rectangle [-1.5, 3.5] x [-1, 2] with the hole [0, 2] x [0, 1]. Each finger "
            "is a disk of radius 0.15 wedged in a corner of the hole, touching both edges there. "
            f"Fingers at (0, 0) and {right}."
        ),
        bodies=(Body(Polygon(outer, holes=(hole,)), name="body"),),
        fingers=fingers,
        contacts=contacts,
    )


def pinwheel_square() -> Scene:
    """Our own form-closure grasp: four frictionless fingers on a 2 x 2 square, turned like a pinwheel.

    Returns
    -------
    Scene
        The square [-1, 1] x [-1, 1], four disk fingers and their contacts, named 1 to 4.

    Examples
    --------
    The contact wrenches (m_z, f_x, f_y), one column per finger:

    >>> pinwheel_square().wrenches()
    array([[ 0.5,  0.5, -0.5, -0.5],
           [ 1. , -1. ,  0. ,  0. ],
           [ 0. ,  0. ,  1. , -1. ]])
    """
    contacts = (
        Contact((-1.0, -0.5), (1.0, 0.0), name="1"),
        Contact((1.0, 0.5), (-1.0, 0.0), name="2"),
        Contact((-0.5, -1.0), (0.0, 1.0), name="3"),
        Contact((0.5, 1.0), (0.0, -1.0), name="4"),
    )
    fingers = tuple(disk_finger(c.point, c.normal, radius=0.15, name=f"finger {c.name}") for c in contacts)
    return Scene(
        name="pinwheel_square",
        title="Four fingers on a square, offset like a pinwheel",
        figure="",
        geometry=(
            "The square [-1, 1] x [-1, 1]. Fingers push on the left side at y = -0.5, the right side "
            "at y = 0.5, the bottom at x = -0.5 and the top at x = 0.5, each along the inward normal."
        ),
        bodies=(Body(Polygon(((-1, -1), (1, -1), (1, 1), (-1, 1))), name="square"),),
        fingers=fingers,
        contacts=contacts,
    )


def three_finger_triangle() -> Scene:
    """Three frictionless fingers, one on each side of a triangle: never form closure (Theorem 12.6).

    Returns
    -------
    Scene
        The triangle (0, 0), (3, 0), (1, 2), three disk fingers and their contacts, named 1 to 3.

    Examples
    --------
    The contact points and their unit inward normals:

    >>> s = three_finger_triangle()
    >>> np.round(s.points, 4).tolist()
    [[1.2, 0.0], [2.0, 1.0], [0.4, 0.8]]
    >>> (np.round(s.normals, 4) + 0.0).tolist()
    [[0.0, 1.0], [-0.7071, -0.7071], [0.8944, -0.4472]]
    """
    verts = np.array([(0.0, 0.0), (3.0, 0.0), (1.0, 2.0)])
    contacts = []
    for k, s in enumerate((0.4, 0.5, 0.6)):
        a, b = verts[k], verts[(k + 1) % 3]
        p = a + s * (b - a)
        d = b - a
        n = np.array([-d[1], d[0]]) / np.linalg.norm(d)  # inward for a counterclockwise polygon
        contacts.append(Contact(tuple(np.round(p, 12)), tuple(np.round(n, 12)), name=str(k + 1)))
    fingers = tuple(disk_finger(c.point, c.normal, radius=0.12, name=f"finger {c.name}") for c in contacts)
    return Scene(
        name="three_finger_triangle",
        title="Three fingers on a triangle",
        figure="",
        geometry=(
            "The triangle with vertices (0, 0), (3, 0), (1, 2); one finger on each side, at 40%, 50% "
            "and 60% of the way along it (counterclockwise), pushing along the inward normal."
        ),
        bodies=(Body(Polygon(tuple(map(tuple, verts))), name="triangle"),),
        fingers=fingers,
        contacts=tuple(contacts),
    )


def disk_with_fingers(count: int = 5) -> Scene:
    """An exceptional body: a disk touched by ``count`` frictionless fingers; it can always spin.

    Parameters
    ----------
    count : int, optional
        The number of fingers (>= 1), spaced evenly around the unit disk; the first sits
        at the angle 90/count degrees.

    Returns
    -------
    Scene
        The unit disk, ``count`` disk fingers and their contacts, named 1 to ``count``.

    Raises
    ------
    ValueError
        If ``count`` is not a positive integer.

    Examples
    --------
    Every normal points at the centre, so every moment m_z (the first row) is zero:

    >>> s = disk_with_fingers(3)
    >>> (np.round(s.points, 4) + 0.0).tolist()
    [[0.866, 0.5], [-0.866, 0.5], [0.0, -1.0]]
    >>> (np.round(s.wrenches()[0], 4) + 0.0).tolist()
    [0.0, 0.0, 0.0]
    """
    count = as_int(count, "count", minimum=1)
    angles = 2 * np.pi * (np.arange(count) + 0.25) / count
    contacts = tuple(
        Contact(
            (float(np.cos(a)), float(np.sin(a))), (float(-np.cos(a)), float(-np.sin(a))), name=str(i + 1)
        )
        for i, a in enumerate(angles)
    )
    fingers = tuple(disk_finger(c.point, c.normal, radius=0.12, name=f"finger {c.name}") for c in contacts)
    return Scene(
        name=f"disk_{count}_fingers",
        title=f"A disk held by {count} fingers",
        figure="",
        geometry=f"The unit disk; {count} fingers evenly spaced around it, each pushing toward the centre.",
        bodies=(Body(Circle((0.0, 0.0), 1.0), name="disk"),),
        fingers=fingers,
        contacts=contacts,
    )


def cube_seven_fingers() -> Scene:
    """Our own spatial form-closure grasp: seven frictionless fingers on a 2 x 2 x 2 cube (Theorem 12.6's minimum).

    Returns
    -------
    Scene
        Spatial: the cube as one :class:`Box` and seven contacts named 1 to 7 (the fingers are not drawn).

    Examples
    --------
    Contact 1 pushes up on the bottom face; its spatial wrench is (m, f) = (p x n, n):

    >>> s = cube_seven_fingers()
    >>> s.points[0].tolist(), s.normals[0].tolist(), s.wrenches()[:, 0].tolist()
    ([-0.5, 0.5, -1.0], [0.0, 0.0, 1.0], [0.5, 0.5, 0.0, 0.0, 0.0, 1.0])
    """
    points = [(-0.5, 0.5, -1.0), (0.5, -1.0, 0.5), (-0.5, -0.5, 1.0), (-1.0, 0.5, -0.5), (1.0, -0.5, 0.5),
              (0.5, 0.5, 1.0), (-0.5, 1.0, -0.5)]
    normals = [(0.0, 0.0, 1.0), (0.0, 1.0, 0.0), (0.0, 0.0, -1.0), (1.0, 0.0, 0.0), (-1.0, 0.0, 0.0),
               (0.0, 0.0, -1.0), (0.0, -1.0, 0.0)]
    return Scene(
        name="cube_seven_fingers",
        title="Seven fingers on a cube",
        figure="",
        geometry=(
            "The cube [-1, 1]^3. Seven frictionless fingers press on its faces at the points "
            + ", ".join(str(p) for p in points)
            + ", each along the inward normal of its face: two on the top face, one on the bottom, one on "
            "each of the four sides."
        ),
        bodies=(Body(Box((0.0, 0.0, 0.0), (2.0, 2.0, 2.0)), name="cube"),),
        contacts=tuple(Contact(p, n, name=str(i + 1)) for i, (p, n) in enumerate(zip(points, normals))),
    )
