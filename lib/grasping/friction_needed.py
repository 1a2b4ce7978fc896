"""The least friction coefficient that puts given contacts in force closure (Section 12.2.3.2)."""

from __future__ import annotations

from itertools import combinations

import numpy as np

from . import tolerances
from ._numerics import bisect_switch
from ._validate import as_int, as_points_normals, as_scalar
from .closure import force_closure, form_closure
from .contact import contact_wrenches

__all__ = ["min_friction_for_force_closure", "line_of_sight_friction"]

#: Bisection on the friction angle (spatial contacts) stops when the bracket is this narrow, in radians.
_ANGLE_BISECTION = 1e-12


def _planar_transitions(P: np.ndarray, N: np.ndarray) -> np.ndarray:
    """Every mu > 0 at which three of the (unnormalised) friction-cone edge wrenches are dependent.

    The edges n +- mu t are linear in mu, so the edge wrenches are A_k + mu B_k and the
    determinant of any three is a cubic in mu. Whether a set of vectors positively spans
    R^3 depends only on the signs of these determinants, so force closure can switch
    only at their roots.
    """
    T = np.column_stack([-N[:, 1], N[:, 0]])  # t: the normal turned counterclockwise
    a = contact_wrenches(P, N)
    b = contact_wrenches(P, T)  # wrench of the unit tangent t at p
    A = np.repeat(a, 2, axis=1)
    B = np.repeat(b, 2, axis=1) * np.tile([1.0, -1.0], P.shape[0])
    idx = np.array(list(combinations(range(A.shape[1]), 3)), dtype=np.intp).reshape(-1, 3)

    def det(X, Y, Z):  # batched det[X Y Z] of 3-vectors stored as columns
        return np.einsum("ij,ij->j", X, np.cross(Y.T, Z.T).T)

    a1, a2, a3 = (A[:, idx[:, k]] for k in range(3))
    b1, b2, b3 = (B[:, idx[:, k]] for k in range(3))
    coeffs = np.stack(
        [
            det(b1, b2, b3),
            det(b1, b2, a3) + det(b1, a2, b3) + det(a1, b2, b3),
            det(b1, a2, a3) + det(a1, b2, a3) + det(a1, a2, b3),
            det(a1, a2, a3),
        ],
        axis=1,
    )  # highest power first, as numpy.roots wants
    roots = []
    for c in coeffs:
        scale = np.abs(c).max()
        if scale == 0.0:
            continue  # identically dependent (for example both edges of one contact and a third at the same point)
        c = np.where(np.abs(c) <= tolerances.RANK * scale, 0.0, c / scale)
        # a vanishing leading coefficient is a root at mu = inf; np.roots drops leading zeros
        r = np.roots(c)
        real = r[np.abs(r.imag) <= tolerances.ZERO * np.maximum(1.0, np.abs(r))].real
        roots.extend(real[real > 0])
    return np.unique(np.asarray(roots, dtype=float))


def _planar_min_friction(P: np.ndarray, N: np.ndarray) -> float:
    candidates = _planar_transitions(P, N)
    # closure is constant on each open interval between candidates and grows with mu, so
    # binary-search for the first interval (0, c_0), (c_0, c_1), ..., (c_last, inf) that is closed
    edges = np.concatenate([[0.0], candidates])
    probes = np.concatenate([(edges[:-1] + edges[1:]) / 2, [2.0 * edges[-1] + 1.0]])

    def closed(i: int) -> bool:
        return bool(force_closure(P, N, float(probes[i])))

    if not closed(len(probes) - 1):
        return float("inf")
    lo, hi = -1, len(probes) - 1  # closed(hi) holds; closed(lo) is taken as false
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if closed(mid):
            hi = mid
        else:
            lo = mid
    return float(edges[hi])


def _spatial_min_friction(P, N, facets: int, inscribed: bool, mu_max: float) -> float:
    def closed(angle: float) -> bool:
        return bool(force_closure(P, N, float(np.tan(angle)), facets=facets, inscribed=inscribed))

    hi = float(np.arctan(mu_max))
    if not closed(hi):
        return float("inf")
    # bisection on the friction angle keeps the bracket finite however large mu gets
    _, hi = bisect_switch(closed, 0.0, hi, _ANGLE_BISECTION)
    return float(np.tan(hi))


def min_friction_for_force_closure(points, normals, *, facets: int = 4, inscribed: bool = True,
                                   mu_max: float = 1e6) -> float:
    """The least friction coefficient mu, common to all contacts, that gives force closure.

    Force closure only gets easier as mu grows (every friction cone contains the smaller
    ones), so the contacts are in force closure for every mu above a threshold mu* and
    for none below it; this function returns mu*. At mu* itself the grasp is not yet in
    force closure (closure holds on an open set), except when mu* = 0 because the
    frictionless contacts are already in form closure. It returns 0 also when every
    positive mu, however small, suffices (two fingers pushing at each other along one
    line), and inf when no mu does (for instance a single contact).

    Planar contacts are solved exactly. With mu the edge directions n +- mu t are linear
    in mu, so the determinant of any three edge wrenches is a cubic in mu; closure can
    change only where one of these cubics vanishes (three edge wrenches become dependent:
    an edge wrench crosses a facet of the wrench cone). The function finds all those roots
    and tests one mu between each pair with :func:`grasping.force_closure`.

    Spatial contacts use :func:`grasping.force_closure` with the friction cones replaced
    by pyramids of ``facets`` edges (inscribed by default, so the answer never promises
    more than the real cones give; circumscribed pyramids give a lower bound), and
    bisection on the friction angle to about 1e-12 rad. The result is then the
    threshold for those pyramids, not for the round cones. Spatial contacts still not in
    force closure at ``mu_max`` are reported as inf.

    Parameters
    ----------
    points, normals : array_like, shape (j, 2) or (j, 3)
        Contact points and contact normals into the body.
    facets : int, optional
        Edges of each spatial friction pyramid (>= 3, default 4). Ignored for planar contacts.
    inscribed : bool, optional
        Inscribed (default) or circumscribed pyramids, spatial contacts only.
    mu_max : float, optional
        The largest mu tried for spatial contacts (> 0, default 1e6).

    Returns
    -------
    float
        mu* >= 0, or inf.

    Raises
    ------
    ValueError
        If points and normals are not matching finite 2- or 3-vectors, a normal is zero,
        ``facets`` is not an integer >= 3 or ``mu_max`` is not positive.

    Examples
    --------
    Figure 12.22: two fingers on the upper edges of an equilateral triangle see each other
    at 30 degrees from both normals, so they need mu > tan 30 deg.

    >>> s = np.sqrt(3) / 2
    >>> mu = min_friction_for_force_closure([[-0.25, s / 2], [0.25, s / 2]], [[s, -0.5], [-s, -0.5]])
    >>> round(mu, 6), round(float(np.tan(np.radians(30))), 6)
    (0.57735, 0.57735)

    Example 12.7's first grasp is in form closure already; one contact never suffices:

    >>> min_friction_for_force_closure([[0, 0], [0, 0], [2, 1], [2, 1]], [[-1, 0], [0, -1], [1, 0], [0, 1]])
    0.0
    >>> min_friction_for_force_closure([[0, 0]], [[0, 1]])
    inf
    """
    P, N = as_points_normals(points, normals)
    facets = as_int(facets, "facets", minimum=3)
    mu_max = as_scalar(mu_max, "mu_max", positive=True)
    if form_closure(contact_wrenches(P, N)):
        return 0.0
    if P.shape[1] == 2:
        return _planar_min_friction(P, N)
    return _spatial_min_friction(P, N, facets, bool(inscribed), mu_max)


def line_of_sight_friction(points, normals) -> float:
    """The friction two planar contacts need for the line joining them to lie inside both cones.

    Two frictional contacts are in force closure exactly when they can cancel each other:
    equal and opposite forces along the line through the two points, each strictly inside
    its friction cone (Section 12.2.3.1). The forces either point from each contact
    toward the other (fingers squeezing, "seeing" each other) or away from it (fingers
    spreading, as inside a hole). If the line makes the angles theta_1, theta_2 with the
    normals, one orientation needs mu > max(tan theta_1, tan theta_2); the function returns
    the smaller need of the two orientations, or inf when in both some angle is 90 degrees
    or more.

    Parameters
    ----------
    points, normals : array_like, shape (2, 2)
        The two contact points (distinct) and their normals into the body.

    Returns
    -------
    float
        The least max(tan theta_1, tan theta_2) over the two orientations, or inf.

    Raises
    ------
    ValueError
        If there are not exactly two planar contacts, the points coincide or a normal is zero.

    Examples
    --------
    Two fingers squeezing a square from opposite sides push along the line joining them;
    tilt one normal by 30 degrees and they need tan 30 deg:

    >>> line_of_sight_friction([[-1, 0], [1, 0]], [[1, 0], [-1, 0]])
    0.0
    >>> c, s = np.cos(np.radians(30)), np.sin(np.radians(30))
    >>> round(line_of_sight_friction([[-1, 0], [1, 0]], [[c, s], [-1, 0]]), 6)
    0.57735
    """
    P, N = as_points_normals(points, normals)
    if P.shape != (2, 2):
        raise ValueError(f"points must hold exactly two planar contacts, got shape {P.shape}")
    d = P[1] - P[0]
    length = float(np.linalg.norm(d))
    if length == 0.0:
        raise ValueError("points must be two distinct contact points, got the same point twice")
    d /= length

    def need(n, sight):  # tan of the angle between n and sight, inf at 90 degrees or more
        cos_t = float(n @ sight)
        sin_t = abs(float(n[0] * sight[1] - n[1] * sight[0]))
        return sin_t / cos_t if cos_t > 0.0 else float("inf")

    squeeze = max(need(N[0], d), need(N[1], -d))
    spread = max(need(N[0], -d), need(N[1], d))
    return min(squeeze, spread)
