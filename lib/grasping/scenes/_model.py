"""Plain-data description of a scene: bodies, fingers and contacts, as the chapter's figures show them."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Union

import numpy as np

from .._validate import as_scalar, as_unit, as_vector
from ..contact import contact_wrenches

__all__ = ["Polygon", "Circle", "Box", "Body", "Finger", "Contact", "Scene", "triangle_finger", "disk_finger"]

Point = tuple  # (x, y) or (x, y, z)


@dataclass(frozen=True)
class Polygon:
    """A polygon by its vertices (counterclockwise), optionally with holes (each a vertex list).

    Attributes
    ----------
    vertices : tuple of (x, y)
        The outer boundary, counterclockwise.
    holes : tuple of vertex tuples, optional
        Holes cut out of the polygon, each given by its own vertices.

    Examples
    --------
    >>> square = Polygon(((0, 0), (1, 0), (1, 1), (0, 1)))
    >>> len(square.vertices), square.holes
    (4, ())
    """

    vertices: tuple
    holes: tuple = ()


@dataclass(frozen=True)
class Circle:
    """A disk of a planar scene, by its centre (x, y) and its radius.

    Attributes
    ----------
    center : tuple (x, y)
    radius : float

    Examples
    --------
    >>> Circle((1.0, 3.0), 1.0)
    Circle(center=(1.0, 3.0), radius=1.0)
    """

    center: Point
    radius: float


@dataclass(frozen=True)
class Box:
    """An axis-aligned box of a spatial scene, by its centre and its three side lengths.

    Attributes
    ----------
    center : tuple (x, y, z)
    size : tuple (x, y, z)
        The side lengths along the three axes.

    Examples
    --------
    >>> Box((0.0, 0.0, 0.0), (2.0, 2.0, 2.0)).size
    (2.0, 2.0, 2.0)
    """

    center: Point
    size: Point


Shape = Union[Polygon, Circle, Box, tuple]  # a spatial body may be a tuple of Boxes


@dataclass(frozen=True)
class Body:
    """A rigid body of the scene. Bodies are numbered from 1 in scene order; 0 is the ground.

    Attributes
    ----------
    shape : Polygon, Circle, Box or tuple of Box
        What is drawn; a spatial body may be several boxes.
    name : str, optional
    mass : float or None, optional
        Needed only by scenes with gravity.
    com : tuple or None, optional
        The centre of mass, (x, y) or (x, y, z).

    Examples
    --------
    >>> b = Body(Circle((0.0, 0.0), 1.0), name="disk")
    >>> b.name, b.mass, b.com
    ('disk', None, None)
    """

    shape: Shape
    name: str = ""
    mass: float | None = None
    com: Point | None = None


@dataclass(frozen=True)
class Finger:
    """A stationary or moving obstacle touching a body (drawn, never simulated).

    Attributes
    ----------
    shape : Polygon, Circle, Box or tuple of Box
    name : str, optional
    velocity : tuple or None, optional
        The planar twist (omega_z, v_x, v_y) of a moving finger; None if it stands still.

    Examples
    --------
    >>> f = Finger(Circle((0.0, -0.12), 0.12), name="finger", velocity=(0.0, 1.0, -1.0))
    >>> f.velocity
    (0.0, 1.0, -1.0)
    """

    shape: Shape
    name: str = ""
    velocity: Point | None = None  # planar twist of a moving finger, (omega_z, v_x, v_y)


@dataclass(frozen=True)
class Contact:
    """A point contact: its point, its normal pointing into ``body``, and its friction coefficient.

    ``other`` is the body on the other side (0: the ground or a finger).

    Attributes
    ----------
    point : tuple (x, y) or (x, y, z)
    normal : tuple, same length
        The contact normal, pointing into ``body`` (not necessarily of unit length).
    mu : float, optional
        Friction coefficient; 0 for a frictionless contact.
    name : str, optional
    body, other : int, optional
        The body the normal points into (numbered from 1) and the one on the other side.

    Examples
    --------
    A contact pushing up on body 1 at (1, 2), frictionless, from the ground:

    >>> c = Contact((1.0, 2.0), (0.0, 1.0))
    >>> c.mu, c.body, c.other
    (0.0, 1, 0)
    """

    point: Point
    normal: Point
    mu: float = 0.0
    name: str = ""
    body: int = 1
    other: int = 0


@dataclass(frozen=True)
class Scene:
    """The geometry behind one figure: everything a notebook draws and the library computes on.

    ``geometry`` states in words the dimensions we chose so that the scene matches the
    figure's caption; notebooks print it beside the drawing, exercise statements too, so it
    gives dimensions only, never what an exercise asks to find (that goes in docstrings).

    Attributes
    ----------
    name, title, figure, geometry : str
        An identifier, a caption, the figure it stands for ('' if none) and the dimensions in words.
    bodies, fingers, contacts : tuple
        Of :class:`Body`, :class:`Finger` and :class:`Contact`.
    extras : dict
        Whatever else a figure needs (twists, CoRs, wrenches, ...).

    ``points``, ``normals`` and ``mu`` stack the contacts' data as arrays, one row (or
    entry) per contact; :meth:`wrenches` gives their normal wrenches as columns.

    Examples
    --------
    One frictionless contact pushing up at (1, 2): its wrench (m_z, f_x, f_y) is (1, 0, 1).

    >>> s = Scene("one", "One contact", "", "", contacts=(Contact((1.0, 2.0), (0.0, 1.0)),))
    >>> s.points.tolist(), s.wrenches()[:, 0].tolist()
    ([[1.0, 2.0]], [1.0, 0.0, 1.0])
    """

    name: str
    title: str
    figure: str
    geometry: str
    bodies: tuple = ()
    fingers: tuple = ()
    contacts: tuple = ()
    extras: dict = field(default_factory=dict)

    @property
    def points(self) -> np.ndarray:
        return np.array([c.point for c in self.contacts], dtype=float)

    @property
    def normals(self) -> np.ndarray:
        return np.array([c.normal for c in self.contacts], dtype=float)

    @property
    def mu(self) -> np.ndarray:
        return np.array([c.mu for c in self.contacts], dtype=float)

    def wrenches(self) -> np.ndarray:
        """The matrix F of the contacts' normal wrenches, one column per contact."""
        return contact_wrenches(self.points, self.normals)


def _fingertip(point, normal, length, length_name: str):
    """A fingertip's contact point, unit pushing direction and (positive) size, checked."""
    return (as_vector(point, "point", sizes=(2,)), as_unit(normal, "normal", sizes=(2,)),
            as_scalar(length, length_name, positive=True))


def triangle_finger(point, normal, size: float = 0.35, name: str = "") -> Finger:
    """A triangular fingertip whose tip touches ``point`` and pushes along ``normal``.

    Parameters
    ----------
    point : array_like, shape (2,)
        Where the tip touches the body.
    normal : array_like, shape (2,)
        The direction the finger pushes in (into the body); any non-zero length.
    size : float, optional
        The distance from the tip to the finger's back edge.
    name : str, optional

    Returns
    -------
    Finger
        A stationary finger whose shape is a triangle with its first vertex at ``point``.

    Raises
    ------
    ValueError
        If ``point`` or ``normal`` is not a finite 2-vector, ``normal`` is zero or ``size``
        is not positive.

    Examples
    --------
    >>> f = triangle_finger((0.0, 0.0), (0.0, 1.0), size=0.5)
    >>> [tuple(map(float, v)) for v in f.shape.vertices]
    [(0.0, 0.0), (-0.225, -0.5), (0.225, -0.5)]
    """
    p, n, size = _fingertip(point, normal, size, "size")
    t = np.array([-n[1], n[0]])
    back = p - size * n
    verts = (tuple(p), tuple(back + 0.45 * size * t), tuple(back - 0.45 * size * t))
    return Finger(Polygon(verts), name=name)


def disk_finger(point, normal, radius: float = 0.12, name: str = "") -> Finger:
    """A round fingertip of the given radius touching ``point`` and pushing along ``normal``.

    Parameters
    ----------
    point : array_like, shape (2,)
        Where the fingertip touches the body.
    normal : array_like, shape (2,)
        The direction the finger pushes in (into the body); any non-zero length.
    radius : float, optional
        The fingertip's radius; its centre lies ``radius`` behind ``point``.
    name : str, optional

    Returns
    -------
    Finger
        A stationary finger whose shape is a :class:`Circle`.

    Raises
    ------
    ValueError
        If ``point`` or ``normal`` is not a finite 2-vector, ``normal`` is zero or ``radius``
        is not positive.

    Examples
    --------
    >>> f = disk_finger((0.0, 0.0), (0.0, 1.0), radius=0.12)
    >>> [float(x) for x in f.shape.center], f.shape.radius
    ([0.0, -0.12], 0.12)
    """
    p, n, radius = _fingertip(point, normal, radius, "radius")
    return Finger(Circle(tuple(map(float, p - radius * n)), radius), name=name)
