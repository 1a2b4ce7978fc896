"""Contact labels and contact modes: is a contact rolling (R), sliding (S; planar Sl, Sr) or breaking (B)?"""

from __future__ import annotations

import numpy as np

from . import tolerances
from ._geometry import point_velocity_rows
from ._validate import as_point_normal, as_points_normals, as_twist_rows, as_vector

__all__ = ["point_velocity", "contact_label", "contact_mode", "assembly_contact_mode", "LABELS"]

#: Every label a feasible contact can carry.
LABELS = ("R", "S", "Sl", "Sr", "B")


def _twist(V, name: str, n: int) -> np.ndarray:
    return as_vector(V, name, sizes=(n,))


def point_velocity(twist, point) -> np.ndarray:
    """Velocity of the body point at ``point`` under a space-frame twist.

    Planar: twist (omega_z, v_x, v_y), point (x, y): velocity (v_x - omega_z y, v_y + omega_z x).
    Spatial: twist (omega, v), point p: velocity v + omega x p.

    Parameters
    ----------
    twist : array_like, shape (3,) or (6,)
        The body's twist in the space frame.
    point : array_like, shape (2,) or (3,)
        The point, planar for a planar twist and spatial for a spatial one.

    Returns
    -------
    ndarray, shape (2,) or (3,)

    Raises
    ------
    ValueError
        If the shapes do not match or a value is not finite.

    Examples
    --------
    >>> point_velocity([1, 0, 0], [2, 0])        # spinning about the origin
    array([0., 2.])
    """
    p = as_vector(point, "point")
    V = _twist(twist, "twist", 3 if p.shape[0] == 2 else 6)
    return point_velocity_rows(p) @ V + 0.0


def _label(rel: np.ndarray, n: np.ndarray, scale: float) -> str | None:
    normal_speed = float(rel @ n)
    tol = tolerances.ZERO * max(scale, 1.0)
    if normal_speed < -tol:
        return None  # penetration: infeasible, never labelled
    if normal_speed > tol:
        return "B"
    tangential = rel - normal_speed * n
    if rel.shape[0] == 2:
        t_left = np.array([-n[1], n[0]])  # left of an observer facing along the inward normal
        slip = float(tangential @ t_left)
        if abs(slip) <= tol:
            return "R"
        return "Sl" if slip > 0 else "Sr"
    return "R" if np.linalg.norm(tangential) <= tol else "S"


def contact_label(twist, point, normal, other_twist=None) -> str | None:
    """The contact label of one contact under a first-order motion.

    Parameters
    ----------
    twist : array_like
        Twist of the body (planar (omega_z, v_x, v_y) or spatial (omega, v)), space frame.
    point : array_like, shape (2,) or (3,)
        Contact point.
    normal : array_like, same shape as ``point``
        Contact normal pointing into the body.
    other_twist : array_like, optional
        Twist of the other body at the contact (default: stationary).

    Returns
    -------
    str or None
        'B' when the contact breaks (the body moves off along the normal), 'R' when the
        contact points move together (rolling or sticking), otherwise sliding: planar 'Sl'
        or 'Sr' (the body slips to the left or right of the constraint, as seen by an
        observer at the contact facing along the inward normal), spatial 'S'. None when the
        twist would push the body into the other body: a penetrating twist is infeasible
        and carries no label.

    Raises
    ------
    ValueError
        On non-finite input, mismatched dimensions or a zero normal.

    Examples
    --------
    A body resting on the ground, normal (0, 1) up into it at the origin:

    >>> contact_label([0, 0, 1], [0, 0], [0, 1])      # lifting off
    'B'
    >>> contact_label([0, -1, 0], [0, 0], [0, 1])     # sliding toward -x: the left of an observer facing up
    'Sl'
    >>> contact_label([1, 0, 0], [0, 0], [0, 1])      # spinning about the contact point
    'R'
    >>> contact_label([0, 0, -1], [0, 0], [0, 1]) is None   # pushing into the ground
    True
    """
    p, n = as_point_normal(point, normal)
    dim = 3 if p.shape[0] == 2 else 6
    V = _twist(twist, "twist", dim)
    rel = point_velocity(V, p)
    scale = float(np.linalg.norm(V)) * (1.0 + float(np.linalg.norm(p)))
    if other_twist is not None:
        W = _twist(other_twist, "other_twist", dim)
        rel = rel - point_velocity(W, p)
        scale += float(np.linalg.norm(W)) * (1.0 + float(np.linalg.norm(p)))
    return _label(rel, n, scale)


def contact_mode(twist, points, normals, other_twists=None) -> str | None:
    """The contact mode: the labels of all contacts concatenated in contact order.

    Parameters
    ----------
    twist : array_like
        Twist of the body.
    points, normals : array_like, shape (j, 2) or (j, 3)
        Contact points and normals into the body.
    other_twists : array_like, shape (j, 3) or (j, 6), optional
        Twist of the other body at each contact (default: all stationary).

    Returns
    -------
    str or None
        For example 'SlR'; None when the twist penetrates at any contact.

    Examples
    --------
    Example 12.10's meter stick on two fingers, normals up, the stick moving left with the
    right finger while slipping over the left one:

    >>> contact_mode([0, -1, 0], [[0, 0], [1, 0]], [[0, 1], [0, 1]], [[0, 0, 0], [0, -1, 0]])
    'SlR'
    """
    P, N = as_points_normals(points, normals)
    j, d = P.shape
    others = [None] * j
    if other_twists is not None:
        W = as_twist_rows(other_twists, "other_twists", j, 3 if d == 2 else 6)
        others = list(W)
    labels = []
    for p, n, w in zip(P, N, others):
        lab = contact_label(twist, p, n, w)
        if lab is None:
            return None
        labels.append(lab)
    return "".join(labels)


def assembly_contact_mode(twists, contacts, *, split_sliding: bool = False) -> str | None:
    """The contact mode of an assembly of bodies moving with given twists.

    Parameters
    ----------
    twists : sequence of m twists
        Twist of each body, bodies numbered from 1 (planar 3-vectors or spatial 6-vectors).
    contacts : sequence of (i, j, point, normal) or (i, j, point, normal, twist_j)
        Contact between body i and body j (j = 0: the ground, or a partner moving with the
        optional fifth entry's twist), the normal pointing into body i.
    split_sliding : bool, optional
        Keep planar 'Sl'/'Sr' apart (default: both written 'S', as in the chapter's
        assembly modes).

    Returns
    -------
    str or None
        The labels of the contacts concatenated in order; None when any contact penetrates.

    Examples
    --------
    Two blocks stacked on the ground, the upper one sliding right over the lower:

    >>> stack = [(1, 0, (0, 0), (0, 1)), (2, 1, (0, 1), (0, 1))]
    >>> assembly_contact_mode([(0, 0, 0), (0, 1, 0)], stack)
    'RS'
    >>> assembly_contact_mode([(0, 0, 0), (0, 1, 0)], stack, split_sliding=True)
    'RSr'
    """
    try:
        V = [np.asarray(t, dtype=float) for t in twists]
        items = list(contacts)
    except (TypeError, ValueError):
        raise ValueError("twists must be a list of twists and contacts a list of (i, j, point, normal) tuples") from None
    labels = []
    for k, c in enumerate(items):
        if not isinstance(c, (tuple, list)) or len(c) not in (4, 5):
            raise ValueError(f"contacts[{k}] must be (i, j, point, normal) or (i, j, point, normal, twist_j), got {c!r}")
        i, j = c[0], c[1]
        if isinstance(i, bool) or not isinstance(i, (int, np.integer)) or not 1 <= i <= len(V):
            raise ValueError(f"contacts[{k}]: body i must be an integer in 1..{len(V)}, got {i!r}")
        if isinstance(j, bool) or not isinstance(j, (int, np.integer)) or not 0 <= j <= len(V) or j == i:
            raise ValueError(f"contacts[{k}]: body j must be an integer in 0..{len(V)} other than i, got {j!r}")
        other = c[4] if len(c) == 5 and c[4] is not None else (None if j == 0 else V[j - 1])
        lab = contact_label(V[i - 1], c[2], c[3], other)
        if lab is None:
            return None
        labels.append(lab if split_sliding else lab.replace("Sl", "S").replace("Sr", "S"))
    return "".join(labels)
