"""Plain-data description of a scene: bodies, fingers and contacts, as the chapter's figures show them."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Union

import numpy as np

from ..contact import contact_wrenches

__all__ = ["Polygon", "Circle", "Box", "Body", "Finger", "Contact", "Scene", "triangle_finger", "disk_finger"]

Point = tuple  # (x, y) or (x, y, z)


@dataclass(frozen=True)
class Polygon:
    """A polygon by its vertices (counterclockwise), optionally with holes (each a vertex list)."""

    vertices: tuple
    holes: tuple = ()


@dataclass(frozen=True)
class Circle:
    center: Point
    radius: float


@dataclass(frozen=True)
class Box:
    """An axis-aligned box of a spatial scene, by its centre and its three side lengths."""

    center: Point
    size: Point


Shape = Union[Polygon, Circle, Box, tuple]  # a spatial body may be a tuple of Boxes


@dataclass(frozen=True)
class Body:
    """A rigid body of the scene. Bodies are numbered from 1 in scene order; 0 is the ground."""

    shape: Shape
    name: str = ""
    mass: float | None = None
    com: Point | None = None


@dataclass(frozen=True)
class Finger:
    """A stationary or moving obstacle touching a body (drawn, never simulated)."""

    shape: Shape
    name: str = ""
    velocity: Point | None = None  # planar twist of a moving finger, (omega_z, v_x, v_y)


@dataclass(frozen=True)
class Contact:
    """A point contact: its point, its normal pointing into ``body``, and its friction coefficient.

    ``other`` is the body on the other side (0: the ground or a finger).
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


def triangle_finger(point, normal, size: float = 0.35, name: str = "") -> Finger:
    """A triangular fingertip whose tip touches ``point`` and pushes along ``normal``."""
    p = np.asarray(point, dtype=float)
    n = np.asarray(normal, dtype=float)
    n = n / np.linalg.norm(n)
    t = np.array([-n[1], n[0]])
    back = p - size * n
    verts = (tuple(p), tuple(back + 0.45 * size * t), tuple(back - 0.45 * size * t))
    return Finger(Polygon(verts), name=name)


def disk_finger(point, normal, radius: float = 0.12, name: str = "") -> Finger:
    """A round fingertip of the given radius touching ``point`` and pushing along ``normal``."""
    p = np.asarray(point, dtype=float)
    n = np.asarray(normal, dtype=float)
    n = n / np.linalg.norm(n)
    return Finger(Circle(tuple(p - radius * n), radius), name=name)
