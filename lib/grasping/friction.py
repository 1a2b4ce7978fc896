"""Coulomb friction cones: their edges as forces and as wrenches (planar exact, spatial pyramids)."""

from __future__ import annotations

import numpy as np

from ._geometry import tangent_basis
from ._validate import as_int, as_per_item, as_point_rows, as_points_normals, as_scalar, as_unit

__all__ = ["friction_angle", "friction_cone_edges", "friction_cone_wrenches", "label_wrench_cone"]


def friction_angle(mu) -> float:
    """The friction angle alpha = atan(mu), the half-angle of the friction cone, in radians.

    Parameters
    ----------
    mu : float
        Friction coefficient (>= 0).

    Returns
    -------
    float

    Raises
    ------
    ValueError
        If ``mu`` is negative or not a finite number.

    Examples
    --------
    >>> round(float(np.degrees(friction_angle(1.0))), 6)
    45.0
    """
    return float(np.arctan(as_scalar(mu, "mu", minimum=0.0)))


def _edges(n: np.ndarray, mu: float, facets: int, inscribed: bool) -> np.ndarray:
    """Rows: unit edge directions of the (approximated) friction cone about unit normal n."""
    if mu == 0.0:
        return n[None, :]
    if n.shape[0] == 2:
        t = np.array([-n[1], n[0]])  # n turned counterclockwise by 90 degrees
        e = np.array([n + mu * t, n - mu * t])
    else:
        t1, t2 = tangent_basis(n)
        radius = mu if inscribed else mu / np.cos(np.pi / facets)
        theta = 2 * np.pi * np.arange(facets) / facets
        c, s = np.cos(theta), np.sin(theta)
        c[np.abs(c) < 1e-15] = 0.0  # exact zeros keep axis-aligned pyramids exact
        s[np.abs(s) < 1e-15] = 0.0
        e = n[None, :] + radius * (c[:, None] * t1 + s[:, None] * t2)
    return e / np.linalg.norm(e, axis=1, keepdims=True) + 0.0


def _edge_wrenches(p: np.ndarray, edges: np.ndarray) -> np.ndarray:
    """Columns ([p] f, f) for the edge forces f (rows of ``edges``) acting at the point p."""
    if p.shape[0] == 2:
        return np.vstack([p[0] * edges[:, 1] - p[1] * edges[:, 0], edges.T])
    return np.vstack([np.cross(p, edges).T, edges.T])


def friction_cone_edges(n, mu, *, facets: int = 4, inscribed: bool = True) -> np.ndarray:
    """Unit force directions along the edges of a Coulomb friction cone.

    Planar cones are exact: two edges at +-alpha from the normal, the first turned
    counterclockwise (n + mu t with t the normal turned 90 degrees counterclockwise).
    Spatial cones are approximated by a pyramid with ``facets`` edges, inscribed (edges
    on the cone: underestimates friction) or circumscribed (faces tangent to the cone:
    overestimates it). With mu = 0 the cone is the normal alone.

    Parameters
    ----------
    n : array_like, shape (2,) or (3,)
        Contact normal into the body.
    mu : float
        Friction coefficient, >= 0.
    facets : int, optional
        Number of pyramid edges for spatial cones (>= 3). Ignored for planar cones.
    inscribed : bool, optional
        Inscribed (default) or circumscribed pyramid.

    Returns
    -------
    ndarray, shape (edges, 2) or (edges, 3)
        One unit edge direction per row.

    Examples
    --------
    The inscribed four-sided pyramid of Figure 12.18(c) for a normal along z:

    >>> np.round(friction_cone_edges([0, 0, 1], 0.5) * np.sqrt(1.25), 6)
    array([[ 0.5,  0. ,  1. ],
           [ 0. ,  0.5,  1. ],
           [-0.5,  0. ,  1. ],
           [ 0. , -0.5,  1. ]])
    """
    n = as_unit(n, "n")
    mu = as_scalar(mu, "mu", minimum=0.0)
    return _edges(n, mu, as_int(facets, "facets", minimum=3), bool(inscribed))


def friction_cone_wrenches(points, normals, mu, *, facets: int = 4, inscribed: bool = True):
    """The wrenches along the friction-cone edges of several contacts.

    Parameters
    ----------
    points, normals : array_like, shape (j, 2) or (j, 3)
        Contact points and normals into the body.
    mu : float or array_like of j floats
        Friction coefficient of each contact (>= 0).
    facets, inscribed
        As in :func:`friction_cone_edges`.

    Returns
    -------
    F : ndarray, shape (3, e) or (6, e)
        Edge wrenches as columns, contact by contact, in the order of
        :func:`friction_cone_edges`.
    contact : ndarray of int, shape (e,)
        The index of the contact each column belongs to.

    Examples
    --------
    Example 12.9: the lower finger at (-3, -1) with mu = 1 and normal (0, 1), the upper
    finger at (1, 1), frictionless, with normal (-1, 0).

    >>> F, contact = friction_cone_wrenches([[-3, -1], [1, 1]], [[0, 1], [-1, 0]], [1, 0])
    >>> np.round(F * [[np.sqrt(2)], [np.sqrt(2)], [np.sqrt(2)]], 6)[:, :2]
    array([[-4., -2.],
           [-1.,  1.],
           [ 1.,  1.]])
    >>> contact
    array([0, 0, 1])
    """
    P, N = as_points_normals(points, normals)
    mus = as_per_item(mu, "mu", P.shape[0], minimum=0.0)
    facets = as_int(facets, "facets", minimum=3)
    blocks = [_edge_wrenches(p, _edges(n, float(m), facets, bool(inscribed))) for p, n, m in zip(P, N, mus)]
    owner = np.concatenate([np.full(B.shape[1], i, dtype=int) for i, B in enumerate(blocks)])
    return np.hstack(blocks) + 0.0, owner


def label_wrench_cone(label: str, point, normal, mu) -> np.ndarray:
    """The wrenches a planar contact can transmit while it carries a given contact label.

    Duality of Section 12.2.4: a breaking contact (B) transmits nothing; a sticking or
    rolling one (R) anything in its friction cone (two edges, two wrench freedoms); a
    sliding one only the cone edge that opposes the slip (one freedom). 'Sl' (the body
    slips to the left of the constraint, seen facing along the inward normal) gets the
    edge n - mu t, 'Sr' the edge n + mu t, with t the normal turned counterclockwise.

    Parameters
    ----------
    label : {'R', 'Sl', 'Sr', 'B'}
    point, normal : array_like, shape (2,)
        Contact point and normal into the body.
    mu : float
        Friction coefficient (>= 0).

    Returns
    -------
    ndarray, shape (3, e)
        The generating wrenches as columns (e = 2, 1 or 0); the transmissible wrenches are
        their nonnegative combinations.

    Examples
    --------
    The left finger of the meter stick (Example 12.10), normal up, mu = 0.5: when the stick
    slips to the left over it, friction pushes the stick to the right.

    >>> np.round(label_wrench_cone("Sl", [0, 0], [0, 1], 0.5) * np.sqrt(1.25), 6)
    array([[0. ],
           [0.5],
           [1. ]])
    """
    if label not in ("R", "Sl", "Sr", "B"):
        raise ValueError(f"label must be one of 'R', 'Sl', 'Sr', 'B' for a planar contact, got {label!r}")
    p = as_point_rows(point, "point", dims=(2,))[0]
    n = as_unit(normal, "normal", sizes=(2,))
    mu = as_scalar(mu, "mu", minimum=0.0)
    if label == "B":
        return np.zeros((3, 0))
    edges = _edges(n, mu, 4, True)
    if label != "R" and mu > 0:
        edges = edges[1:] if label == "Sl" else edges[:1]
    return _edge_wrenches(p, edges) + 0.0
