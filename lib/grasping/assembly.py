"""Planar assemblies in gravity: can they stand (Example 12.11, Exercise 12.30), or ride a moving base (12.31)?"""

from __future__ import annotations

import numbers
from dataclasses import dataclass

import numpy as np

from . import tolerances
from ._numerics import contact_forces, least_force_terms, solve_lp
from ._validate import as_float_array, as_int, as_nonempty_list, as_per_item, as_scalar, as_unit, as_vector
from .friction import friction_cone_wrenches

__all__ = ["AssemblyResult", "TrajectoryResult", "assembly_stands", "trajectory_stands", "assembly_wrenches"]

_NO_BALANCE = "no contact forces inside the friction cones balance every body"


# --- input ----------------------------------------------------------------------------------------

def _check_bodies(bodies):
    items = as_nonempty_list(bodies, "bodies", "(mass, (x, y))")
    masses, coms = [], []
    for b, item in enumerate(items, start=1):
        try:
            mass, com = item
        except (TypeError, ValueError):
            raise ValueError(f"body {b} must be (mass, (x, y)), got {item!r}") from None
        masses.append(as_scalar(mass, f"body {b} mass", positive=True))
        coms.append(as_vector(com, f"body {b} centre of mass", sizes=(2,)))
    return np.array(masses), np.array(coms)


def _is_index(v) -> bool:
    return isinstance(v, (numbers.Integral, np.integer)) and not isinstance(v, bool)


def _check_contacts(contacts, m: int):
    try:
        items = list(contacts)
    except TypeError:
        raise ValueError(
            f"contacts must be a list of (i, j, (x, y), normal, mu), got {type(contacts).__name__}"
        ) from None
    out = []
    for c, item in enumerate(items):
        try:
            i, j, point, normal, mu = item
        except (TypeError, ValueError):
            raise ValueError(f"contacts[{c}] must be (i, j, (x, y), normal_into_i, mu), got {item!r}") from None
        if not _is_index(i) or not 1 <= i <= m:
            raise ValueError(f"contacts[{c}] body i must be an integer from 1 to {m}, got {i!r}")
        if not _is_index(j) or not 0 <= j <= m:
            raise ValueError(f"contacts[{c}] body j must be an integer from 0 (the ground) to {m}, got {j!r}")
        if i == j:
            raise ValueError(f"contacts[{c}] joins body {i} to itself: i and j must differ")
        p = as_vector(point, f"contacts[{c}] point", sizes=(2,))
        n = as_unit(normal, f"contacts[{c}] normal", sizes=(2,))
        mu = as_scalar(mu, f"contacts[{c}] mu", minimum=0.0)
        out.append((int(i), int(j), p, n, mu))
    return out


def assembly_wrenches(bodies, contacts):
    """The matrix A of the assembly's balance equations A k + F_ext = 0, and what its columns are.

    Column e is one friction-cone edge of one contact between bodies i and j: its unit
    wrench F_e (space frame, about the origin) enters the three rows of body i with a plus
    sign and those of body j with a minus sign (the equal and opposite reaction); the
    ground (j = 0) has no rows.

    Parameters
    ----------
    bodies : sequence of (mass, (x, y))
        Bodies 1..m: mass (> 0) and centre of mass.
    contacts : sequence of (i, j, (x, y), normal_into_i, mu)
        Contacts between body i and body j (0 = the stationary ground), the normal pointing
        into body i, friction coefficient mu >= 0.

    Returns
    -------
    A : ndarray, shape (3 m, e)
    edges : ndarray, shape (e, 2)
        The unit force on body i along each edge (two per frictional contact, one when mu = 0,
        in the order of :func:`grasping.friction.friction_cone_edges`).
    contact : ndarray of int, shape (e,)
        The contact (index into ``contacts``) of each edge.

    Raises
    ------
    ValueError
        On malformed bodies or contacts (see :func:`assembly_stands`).

    Examples
    --------
    One block on frictionless ground at x = 0 and x = 2:

    >>> A, edges, contact = assembly_wrenches([(1.0, (1, 0.5))], [(1, 0, (0, 0), (0, 1), 0), (1, 0, (2, 0), (0, 1), 0)])
    >>> A
    array([[0., 2.],
           [0., 0.],
           [1., 1.]])
    """
    masses, coms = _check_bodies(bodies)
    checked = _check_contacts(contacts, len(masses))
    return _matrix(len(masses), checked)


def _matrix(m, checked):
    if not checked:
        return np.zeros((3 * m, 0)), np.zeros((0, 2)), np.zeros(0, dtype=int)
    F, owner = friction_cone_wrenches([c[2] for c in checked], [c[3] for c in checked], [c[4] for c in checked])
    A = np.zeros((3 * m, F.shape[1]))
    for col, c in enumerate(owner):
        i, j = checked[c][:2]
        A[3 * (i - 1):3 * i, col] += F[:, col]
        if j:
            A[3 * (j - 1):3 * j, col] -= F[:, col]
    return A + 0.0, F[1:].T + 0.0, owner


def _edge_normals(checked, owner):
    return np.array([checked[c][3] for c in owner]).reshape(-1, 2)


def _gravity(masses, coms, g):
    return np.concatenate([[-c[0] * mi * g, 0.0, -mi * g] for mi, c in zip(masses, coms)])


# --- standing -----------------------------------------------------------------------------------

@dataclass(frozen=True, eq=False)  # array fields: compare attributes, not results
class AssemblyResult:
    """Whether an assembly can stand, with the forces that hold it or a motion that breaks it.

    Truthy iff the assembly can stand.

    Attributes
    ----------
    stands : bool
    forces : ndarray, shape (n, 2), or None
        When it stands: the force on body i at each contact (body j feels the opposite).
        Of all balancing forces these are the least: the smallest sum over the contacts of
        normal force plus friction magnitude.
    k : ndarray, shape (e,), or None
        The friction-cone edge weights behind ``forces``.
    edges, contact : ndarray
        The unit edge forces and their contacts (as from :func:`assembly_wrenches`).
    twists : ndarray, shape (m, 3), or None
        When it cannot stand: one virtual twist per body (space frame, largest entry 1) on
        which gravity does positive work while every friction-cone edge does nonnegative work
        on the relative twist of its two bodies. This is the Farkas certificate that no
        forces in the cones balance gravity: the contacts cannot stop this motion.
    reason : str
        '' when it stands, else one sentence.

    Examples
    --------
    A block standing on two ground contacts: the forces found hold it up.

    >>> ground = [(1, 0, (0, 0), (0, 1), 0.5), (1, 0, (2, 0), (0, 1), 0.5)]
    >>> r = assembly_stands([(1.0, (0.5, 1.0))], ground, g=10.0)
    >>> r.stands, np.round(r.forces, 9).tolist()
    (True, [[0.0, 7.5], [0.0, 2.5]])
    """

    stands: bool
    forces: np.ndarray | None
    k: np.ndarray | None
    edges: np.ndarray
    contact: np.ndarray
    twists: np.ndarray | None = None
    reason: str = ""

    def __bool__(self) -> bool:
        return self.stands


def _solve(A, b_ext, edges, normals, owner, n_contacts, m, certificate=True):
    """Find k >= 0 with A k + b_ext = 0; else a Farkas twist y with A^T y >= 0, b_ext . y > 0."""
    e = A.shape[1]
    scale = max(float(np.abs(b_ext).max()), 1.0)
    if e and not certificate:
        # Only the yes/no answer is wanted (Exercise 12.31 samples many times): plain feasibility.
        res = solve_lp(np.zeros(e), A_eq=A / scale, b_eq=-b_ext / scale, bounds=[(0.0, None)] * e)
        return AssemblyResult(res.status == 0, None, None, edges, owner)
    if e:
        # Of all balancing forces take the least: minimise the sum of normal forces plus friction magnitudes.
        cost_k, rows_k, rows_u = least_force_terms(edges, normals, owner)
        nu = rows_u.shape[1]
        res = solve_lp(np.concatenate([cost_k, np.ones(nu)]), A_ub=np.hstack([rows_k, rows_u]) if nu else None,
                       b_ub=np.zeros(2 * nu) if nu else None, A_eq=np.hstack([A, np.zeros((A.shape[0], nu))]) / scale,
                       b_eq=-b_ext / scale, bounds=[(0.0, None)] * (e + nu))
        ok = res.status == 0
    else:
        ok = bool(np.all(np.abs(b_ext) <= tolerances.ZERO * scale))
    if ok:
        k = np.clip(res.x[:e], 0.0, None) + 0.0 if e else np.zeros(0)
        return AssemblyResult(True, contact_forces(k, edges, owner, n_contacts), k, edges, owner)
    if not certificate:
        return AssemblyResult(False, None, None, edges, owner, None, _NO_BALANCE)
    # Farkas: maximise the external power b_ext . y with A^T y >= 0 and |y| <= 1.
    res = solve_lp(-b_ext / scale, A_ub=-A.T if e else None, b_ub=np.zeros(e) if e else None,
                   bounds=[(-1.0, 1.0)] * (3 * m))
    twists = None
    if res.status == 0 and -res.fun > tolerances.ZERO:
        y = res.x / np.abs(res.x).max()
        twists = y.reshape(m, 3) + 0.0
    moving = [] if twists is None else [b + 1 for b in range(m) if np.abs(twists[b]).max() > tolerances.ZERO]
    reason = _NO_BALANCE
    if moving:
        reason += f"; bodies {', '.join(map(str, moving))} can move as in .twists"
    return AssemblyResult(False, None, None, edges, owner, twists, reason)


def assembly_stands(bodies, contacts, *, g=9.81) -> AssemblyResult:
    """Can an assembly of planar bodies stand in gravity? One linear program for all bodies.

    Every contact is sticking (label R), so it can transmit any force in its friction cone:
    a nonnegative combination k of the cone's two edges (one when mu = 0). Each body must be
    in force and moment balance (three equations per body) under gravity and its contact
    forces, and the force between bodies i and j acts on j equal and opposite. The
    assembly can stand iff some k >= 0 solves all 3 m equations (Example 12.11's system).

    Parameters
    ----------
    bodies : sequence of (mass, (x, y))
        Bodies numbered from 1: mass (> 0) and centre of mass.
    contacts : sequence of (i, j, (x, y), normal_into_i, mu)
        Contact between bodies i (1..m) and j (0 = the stationary ground, else 1..m, j != i)
        at point (x, y), with the normal pointing into body i (any non-zero length) and
        friction coefficient mu >= 0.
    g : float, optional
        Gravity along -y (>= 0), default 9.81 m/s^2.

    Returns
    -------
    AssemblyResult
        Truthy iff the assembly can stand; ``forces`` and ``k`` when it does, ``twists``
        (a collapse certificate) when it does not.

    Raises
    ------
    ValueError
        If a mass is not positive, a position is not finite, a body index is out of range or
        i == j, a normal is zero, a mu is negative, or an entry is malformed.

    Examples
    --------
    A block on the ground (contacts at x = 0 and x = 2) stands when its com is above the
    base and falls when it is not:

    >>> ground = [(1, 0, (0, 0), (0, 1), 0.5), (1, 0, (2, 0), (0, 1), 0.5)]
    >>> r = assembly_stands([(1.0, (0.5, 1.0))], ground, g=10.0)
    >>> bool(r), np.round(r.forces, 9).tolist()
    (True, [[0.0, 7.5], [0.0, 2.5]])
    >>> bool(assembly_stands([(1.0, (2.5, 1.0))], ground))
    False
    """
    masses, coms = _check_bodies(bodies)
    checked = _check_contacts(contacts, len(masses))
    g = as_scalar(g, "g", minimum=0.0)
    A, edges, owner = _matrix(len(masses), checked)
    return _solve(A, _gravity(masses, coms, g), edges, _edge_normals(checked, owner), owner, len(checked), len(masses))


# --- riding a moving base (Exercise 12.31) ---------------------------------------------------------

def _polynomial(p, name):
    """A numpy Polynomial from a Polynomial or from coefficients in increasing powers of t."""
    if isinstance(p, np.polynomial.Polynomial):
        coef = as_float_array(p.coef, name)
    else:
        coef = as_float_array(p, name)
        if coef.ndim == 0:
            coef = coef[None]
        if coef.ndim != 1 or coef.size == 0:
            raise ValueError(f"{name} must be coefficients c0, c1, ... of c0 + c1 t + ..., got shape {coef.shape}")
    return np.polynomial.Polynomial(coef)


@dataclass(frozen=True, eq=False)  # array fields: compare attributes, not results
class TrajectoryResult:
    """Whether an assembly can ride a moving base with every contact sticking.

    Truthy iff it can at every sampled time.

    Attributes
    ----------
    ok : bool
    first_failure : float or None
        The first sampled time at which no sticking contact forces satisfy the dynamics.
    times : ndarray
        The sampled times.
    holds : ndarray of bool
        For each sampled time, whether the assembly holds there.

    Examples
    --------
    >>> box = [(1.0, (0.0, 0.5))]
    >>> feet = [(1, 0, (-0.5, 0), (0, 1), 0.5), (1, 0, (0.5, 0), (0, 1), 0.5)]
    >>> r = trajectory_stands(box, feet, [1 / 6], ([0, 0, 0, 1 / 3], [0], [0]), (2.4, 2.5), samples=101)
    >>> r.ok, round(r.first_failure, 3), int(r.holds.sum()) < len(r.times)
    (False, 2.453, True)
    """

    ok: bool
    first_failure: float | None
    times: np.ndarray
    holds: np.ndarray

    def __bool__(self) -> bool:
        return self.ok


def trajectory_stands(bodies, contacts, inertias, trajectory, t_span, *, g=9.81, samples=1001) -> TrajectoryResult:
    """Exercise 12.31: can the assembly follow a moving base with every contact sticking?

    Bodies and contacts are given in the frame {b} of the base; j = 0 is now the base, which
    moves with position (x(t), y(t)) and angle theta(t) in the space frame. If every contact
    sticks, each body moves rigidly with {b}; in {b}-coordinates its centre of mass r then
    accelerates with a = R^T (x'', y'') + theta'' (-r_y, r_x) - theta'^2 r, and its
    dynamics ask the contacts to supply m (a - R^T (0, -g)) and the moment I theta'' about
    the centre of mass. At each sampled time one linear program (as in
    :func:`assembly_stands`, with these wrenches in place of gravity) decides whether sticking
    forces inside the friction cones exist.

    Parameters
    ----------
    bodies, contacts
        As in :func:`assembly_stands`, coordinates in the base frame {b}.
    inertias : float or sequence of float
        Each body's scalar moment of inertia about its centre of mass (>= 0).
    trajectory : (x, y, theta)
        Three polynomials in t: each a ``numpy.polynomial.Polynomial`` or its coefficients in
        increasing powers (c0, c1, c2, ... for c0 + c1 t + c2 t^2 + ...).
    t_span : (t0, t1)
        The time interval, t0 <= t1.
    g : float, optional
        Gravity along the space frame's -y (>= 0), default 9.81.
    samples : int, optional
        Number of equally spaced times checked, ends included (>= 2; default 1001).

    Returns
    -------
    TrajectoryResult
        Truthy iff the assembly holds at every sampled time; ``first_failure`` otherwise.

    Raises
    ------
    ValueError
        On invalid bodies, contacts, inertias, polynomials or times.

    Examples
    --------
    A 1 x 1 box (corners on the base at x = -0.5, 0.5) with mu = 0.5 on a base whose
    acceleration grows as x'' = 2 t: it starts to slide when 2 t = mu g, at t = 2.4525.

    >>> box = [(1.0, (0.0, 0.5))]
    >>> feet = [(1, 0, (-0.5, 0), (0, 1), 0.5), (1, 0, (0.5, 0), (0, 1), 0.5)]
    >>> r = trajectory_stands(box, feet, [1 / 6], ([0, 0, 0, 1 / 3], [0], [0]), (2.4, 2.5), samples=101)
    >>> bool(r), round(r.first_failure, 3)
    (False, 2.453)
    """
    masses, coms = _check_bodies(bodies)
    m = len(masses)
    checked = _check_contacts(contacts, m)
    inertia = as_per_item(inertias, "inertias", m, minimum=0.0)
    try:
        px, py, pth = trajectory
    except (TypeError, ValueError):
        raise ValueError("trajectory must be three polynomials (x(t), y(t), theta(t))") from None
    px, py, pth = _polynomial(px, "trajectory x"), _polynomial(py, "trajectory y"), _polynomial(pth, "trajectory theta")
    span = as_float_array(t_span, "t_span")
    if span.shape != (2,) or span[0] > span[1]:
        raise ValueError(f"t_span must be (t0, t1) with t0 <= t1, got {t_span!r}")
    samples = as_int(samples, "samples", minimum=2)
    g = as_scalar(g, "g", minimum=0.0)

    A, edges, owner = _matrix(m, checked)
    normals = _edge_normals(checked, owner)
    times = np.linspace(span[0], span[1], int(samples))
    ax, ay = px.deriv(2)(times), py.deriv(2)(times)
    th, om, al = pth(times), pth.deriv(1)(times), pth.deriv(2)(times)
    holds = np.zeros(times.size, dtype=bool)
    for n, t in enumerate(times):
        c, s = np.cos(th[n]), np.sin(th[n])
        RT = np.array([[c, s], [-s, c]])
        base_acc = RT @ np.array([ax[n], ay[n]])
        grav = RT @ np.array([0.0, -g])
        wrench = np.zeros(3 * m)
        for b in range(m):
            r = coms[b]
            acc = base_acc + al[n] * np.array([-r[1], r[0]]) - om[n] ** 2 * r
            f = masses[b] * (grav - acc)
            wrench[3 * b:3 * b + 3] = (r[0] * f[1] - r[1] * f[0] - inertia[b] * al[n], f[0], f[1])
        holds[n] = _solve(A, wrench, edges, normals, owner, len(checked), m, certificate=False).stands
    bad = np.flatnonzero(~holds)
    return TrajectoryResult(bool(holds.all()), float(times[bad[0]]) if bad.size else None, times, holds)
