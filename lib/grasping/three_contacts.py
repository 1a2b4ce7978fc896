"""Theorem 12.8: force closure of a spatial body held by three frictional point contacts, decided in their plane."""

from __future__ import annotations

import numpy as np

from . import tolerances
from ._validate import as_per_item, as_point_rows, as_scalar, as_unit, as_unit_rows
from .closure import ClosureResult, force_closure

__all__ = ["friction_cone_section", "three_contact_force_closure", "ThreeContactResult"]

def _section(n: np.ndarray, mu: float, nu: np.ndarray) -> tuple[str, float, float, np.ndarray | None, float]:
    """(kind, gamma, alpha, axis in the plane or None, planar half-angle or nan) for unit n, unit plane normal nu."""
    alpha = float(np.arctan(mu))
    gamma = float(np.arcsin(min(1.0, abs(float(n @ nu)))))  # angle between the normal and the plane
    along = n - (n @ nu) * nu
    length = float(np.linalg.norm(along))
    axis = along / length if length > tolerances.ZERO else None
    if abs(gamma - alpha) <= tolerances.ZERO:
        return "line", gamma, alpha, axis, 0.0
    if gamma > alpha:
        return "point", gamma, alpha, axis, float("nan")
    # a unit vector u in the plane at angle beta from the axis has u . n = cos(beta) cos(gamma);
    # it lies in the cone iff that is >= cos(alpha), so the sector's half-angle has
    # cos(beta) = cos(alpha) / cos(gamma)
    beta = float(np.arccos(min(1.0, np.cos(alpha) / np.cos(gamma))))
    return "cone", gamma, alpha, axis, beta


def friction_cone_section(normal, mu, plane_normal):
    """How a circular friction cone meets a plane through its apex (Figure 12.24).

    With gamma the angle between the contact normal and the plane and alpha = atan(mu) the
    cone's half-angle, the plane cuts the cone in a planar cone (a sector) when gamma <
    alpha, touches it along a line when gamma = alpha, and meets it only at the apex when
    gamma > alpha. The sector is centred on the normal's projection onto the plane and has
    the half-angle beta with cos(alpha) = cos(gamma) cos(beta): a unit vector in the plane
    at angle beta from that projection makes the angle acos(cos(beta) cos(gamma)) with the normal.

    Parameters
    ----------
    normal : array_like, shape (3,)
        Contact normal (any non-zero length).
    mu : float
        Friction coefficient (>= 0).
    plane_normal : array_like, shape (3,)
        Normal of the plane (any non-zero length); the plane passes through the contact point.

    Returns
    -------
    kind : {'cone', 'line', 'point'}
    half_angle : float
        beta in radians for a 'cone', 0 for a 'line', nan for a 'point'.
    axis : ndarray, shape (3,), or None
        The unit projection of the normal onto the plane (the sector's or the line's
        direction); None when the normal is perpendicular to the plane.

    Raises
    ------
    ValueError
        If a vector is not a finite non-zero 3-vector or ``mu`` < 0.

    Examples
    --------
    A normal tilted 30 degrees out of the plane, mu = 1 (alpha = 45 degrees): a sector of
    half-angle acos(cos 45 / cos 30), about 35.26 degrees.

    >>> n = [np.cos(np.radians(30)), 0, np.sin(np.radians(30))]
    >>> kind, beta, axis = friction_cone_section(n, 1.0, [0, 0, 1])
    >>> kind, round(float(np.degrees(beta)), 2), axis
    ('cone', 35.26, array([1., 0., 0.]))
    >>> friction_cone_section(n, 0.5, [0, 0, 1])[0]      # alpha = 26.6 deg < 30 deg
    'point'
    """
    n = as_unit(normal, "normal", sizes=(3,))
    nu = as_unit(plane_normal, "plane_normal", sizes=(3,))
    mu = as_scalar(mu, "mu", minimum=0.0)
    kind, _, _, axis, beta = _section(n, mu, nu)
    return kind, beta, axis


class ThreeContactResult:
    """The answer of Theorem 12.8 for three frictional contacts: truthy iff force closure.

    Attributes
    ----------
    closed : bool
    reason : str
        Why not, in one sentence ('' when closed).
    sections : tuple of str or None
        Per contact, how its friction cone meets the plane S: 'cone', 'line' or 'point'
        (None when the points are collinear and S is undefined).
    gamma, alpha, beta : ndarray or None
        Per contact: the angle between the normal and S, the friction angle atan(mu), and
        the half-angle of the planar cone in S (nan where the section is not a cone).
    frame : ndarray, shape (3, 3), or None
        Rows e1, e2, nu: orthonormal, e1 and e2 spanning S, nu normal to it.
    origin : ndarray, shape (3,), or None
        The centroid of the contact points, origin of the planar coordinates.
    points_2d, normals_2d, mu_2d : ndarray or None
        The planar problem in S: contact points and sector axes in (e1, e2) coordinates and
        the planar friction coefficients tan(beta) (only when all three sections are cones).
    planar : ClosureResult or None
        The planar force-closure decision in S, when it was needed.

    Examples
    --------
    Figure 12.23's grasp with mu = 0.5: every cone meets the plane S in a planar cone.

    >>> from grasping import scenes
    >>> s = scenes.three_contact_spatial_grasp(mu=0.5)
    >>> r = three_contact_force_closure(s.points, s.normals, s.mu)
    >>> bool(r), r.sections
    (True, ('cone', 'cone', 'cone'))
    """

    __slots__ = ("closed", "reason", "sections", "gamma", "alpha", "beta", "frame", "origin",
                 "points_2d", "normals_2d", "mu_2d", "planar")

    def __init__(self, closed, reason="", **parts):
        self.closed = bool(closed)
        self.reason = reason
        for name in self.__slots__[2:]:
            setattr(self, name, parts.get(name))

    def __bool__(self) -> bool:
        return self.closed

    def __repr__(self) -> str:
        if self.closed:
            return f"ThreeContactResult(closed=True, sections={self.sections})"
        return f"ThreeContactResult(closed=False, sections={self.sections}, reason={self.reason!r})"


def three_contact_force_closure(points, normals, mu) -> ThreeContactResult:
    """Decide force closure of three frictional point contacts on a spatial body (Theorem 12.8).

    Collinear contacts never give force closure: nothing resists a moment about their
    line. Otherwise the points span a plane S, and the body is in force closure if and only
    if every circular friction cone meets S in a planar cone (not just a line or the apex)
    and these planar cones put S in planar force closure. Each planar cone is centred on
    the projection of the contact normal onto S with half-angle beta, cos(alpha) =
    cos(gamma) cos(beta) (see :func:`friction_cone_section`); the planar problem is decided
    exactly by :func:`grasping.force_closure` with mu_i = tan(beta_i). Unlike the general
    spatial test, no pyramid approximates the round cones.

    Parameters
    ----------
    points : array_like, shape (3, 3)
        The three contact points.
    normals : array_like, shape (3, 3)
        Contact normals into the body (non-zero).
    mu : float or array_like of 3 floats
        Friction coefficients (>= 0).

    Returns
    -------
    ThreeContactResult
        Truthy iff force closure, with the per-contact ``sections`` ('cone', 'line' or
        'point'), the angles, the planar problem and a ``reason``.

    Raises
    ------
    ValueError
        If there are not three finite 3-D points and non-zero normals, or a mu is negative.

    Examples
    --------
    Three fingers 120 degrees apart around a ball's equator, pushing toward its centre:
    the normals lie in S (gamma = 0), each sector keeps the friction angle, and the
    planar grasp is closed for any mu > 0.

    >>> a = 2 * np.pi * np.arange(3) / 3
    >>> P = np.column_stack([np.cos(a), np.sin(a), np.zeros(3)])
    >>> r = three_contact_force_closure(P, -P, 0.3)
    >>> bool(r), r.sections
    (True, ('cone', 'cone', 'cone'))

    Tilt every normal 20 degrees out of S: with mu = 0.3 (alpha = 16.7 deg) each cone meets S
    only at its apex, and no friction force can resist a push across the plane.

    >>> t = np.radians(20)
    >>> r = three_contact_force_closure(P, -np.cos(t) * P + [0, 0, np.sin(t)], 0.3)
    >>> bool(r), r.sections
    (False, ('point', 'point', 'point'))
    """
    P = as_point_rows(points, "points", dims=(3,))
    N = as_unit_rows(normals, "normals", dims=(3,))
    if P.shape != (3, 3) or N.shape != (3, 3):
        raise ValueError(f"points and normals must each hold three 3-vectors, got shapes {P.shape} and {N.shape}")
    mus = as_per_item(mu, "mu", 3, minimum=0.0)
    u, w = P[1] - P[0], P[2] - P[0]
    cross = np.cross(u, w)
    scale = max(float(np.linalg.norm(u) * np.linalg.norm(w)), float(np.linalg.norm(P[2] - P[1])) ** 2)
    if scale == 0.0 or float(np.linalg.norm(cross)) <= tolerances.RANK * scale:
        return ThreeContactResult(
            False, "the contact points are collinear: no contact force resists a moment about their line"
        )
    nu = cross / np.linalg.norm(cross)
    e1 = u / np.linalg.norm(u)
    e2 = np.cross(nu, e1)
    frame = np.vstack([e1, e2, nu])
    origin = P.mean(axis=0)
    parts = [_section(N[i], float(mus[i]), nu) for i in range(3)]
    sections = tuple(p[0] for p in parts)
    info = dict(
        sections=sections,
        gamma=np.array([p[1] for p in parts]),
        alpha=np.array([p[2] for p in parts]),
        beta=np.array([p[4] if p[0] == "cone" else np.nan for p in parts]),
        frame=frame,
        origin=origin,
    )
    flat = [i for i, s in enumerate(sections) if s != "cone"]
    if flat:
        i = flat[0]
        how = "touches S along a line" if sections[i] == "line" else "meets S only at its apex"
        return ThreeContactResult(
            False,
            f"the friction cone of contact {i} {how} (normal at {np.degrees(parts[i][1]):.3g} deg to S, "
            f"friction angle {np.degrees(parts[i][2]):.3g} deg): no moment about the line through "
            "the other two contacts can be resisted in one of the two senses",
            **info,
        )
    q = (P - origin) @ frame[:2].T
    m = np.array([p[3] for p in parts]) @ frame[:2].T
    mu_2d = np.tan(info["beta"])
    planar: ClosureResult = force_closure(q, m, mu_2d)
    reason = "" if planar else f"the planar grasp in S is not in force closure: {planar.reason}"
    return ThreeContactResult(bool(planar), reason, points_2d=q, normals_2d=m, mu_2d=mu_2d, planar=planar, **info)
