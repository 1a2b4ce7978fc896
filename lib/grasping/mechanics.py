"""Manipulating one planar body: every contact mode consistent with the dynamics (12.31) or with balance (12.32)."""

from __future__ import annotations

from dataclasses import dataclass
from itertools import product

import numpy as np

from . import tolerances
from ._geometry import point_velocity_rows
from ._numerics import contact_forces, least_force_terms, solve_lp
from ._validate import as_float_array, as_nonempty_list, as_point_rows, as_scalar, as_unit, as_vector, choice
from .closure import force_closure
from .friction import friction_cone_wrenches, label_wrench_cone
from .modes import mode_labels

__all__ = [
    "PLANAR_LABELS",
    "BOX_OUTCOMES",
    "MotionContact",
    "ModeSolution",
    "gravity_wrench",
    "spatial_inertia",
    "dynamic_mode_solutions",
    "quasistatic_mode_solutions",
    "dynamic_grasp_range",
    "balancing_weights",
    "peg_outcome",
    "peg_wedged",
    "rod_contact_forces",
    "rod_balancing_places",
    "pushed_box_outcomes",
]

#: The labels a planar contact that is sticking at this instant may take next.
PLANAR_LABELS = ("R", "Sl", "Sr", "B")


# --- bodies and contacts ------------------------------------------------------------------------

def gravity_wrench(mass, com, g=9.81) -> np.ndarray:
    """The planar wrench (m_z, f_x, f_y) of gravity, acting along -y at the centre of mass.

    Parameters
    ----------
    mass : float
        Mass of the body (> 0).
    com : array_like, shape (2,)
        Centre of mass in the space frame.
    g : float, optional
        Gravitational acceleration (>= 0), default 9.81 m/s^2.

    Returns
    -------
    ndarray, shape (3,)
        (-x_com m g, 0, -m g): moment about the space-frame origin first.

    Raises
    ------
    ValueError
        If ``mass`` <= 0, ``g`` < 0 or ``com`` is not a finite 2-vector.

    Examples
    --------
    >>> gravity_wrench(2.0, [1.5, 3.0], g=10.0)
    array([-30.,   0., -20.])
    """
    m = as_scalar(mass, "mass", positive=True)
    c = as_vector(com, "com", sizes=(2,))
    g = as_scalar(g, "g", minimum=0.0)
    return np.array([-c[0] * m * g, 0.0, -m * g]) + 0.0


def spatial_inertia(mass, inertia, com) -> np.ndarray:
    """The 3 x 3 planar inertia matrix G that maps a space-frame acceleration to a space-frame wrench.

    For a body with twist zero (or translating, omega_z = 0) the acceleration twist
    Vdot = (alpha, a_x, a_y) moves each body point p with acceleration
    (a_x - alpha p_y, a_y + alpha p_x); Newton and Euler about the centre of mass c,
    moved to the space-frame origin, give F = G Vdot with
    G = [[I + m |c|^2, -m c_y, m c_x], [-m c_y, m, 0], [m c_x, 0, m]].
    In the centre-of-mass frame this is diag(I, m, m), the planar form of the book's G.

    Parameters
    ----------
    mass : float
        Mass m (> 0).
    inertia : float
        Scalar moment of inertia I about the centre of mass (> 0).
    com : array_like, shape (2,)
        Centre of mass c in the space frame.

    Returns
    -------
    ndarray, shape (3, 3)

    Raises
    ------
    ValueError
        If ``mass`` or ``inertia`` is not positive or ``com`` is not a finite 2-vector.

    Examples
    --------
    >>> spatial_inertia(1.0, 2.0, [0, 0])
    array([[2., 0., 0.],
           [0., 1., 0.],
           [0., 0., 1.]])
    >>> spatial_inertia(2.0, 1.0, [1, 0]) @ [1, 0, 0]     # spin about the origin: the com accelerates up
    array([3., 0., 2.])
    """
    m = as_scalar(mass, "mass", positive=True)
    inertia = as_scalar(inertia, "inertia", positive=True)
    cx, cy = as_vector(com, "com", sizes=(2,))
    return np.array(
        [[inertia + m * (cx * cx + cy * cy), -m * cy, m * cx], [-m * cy, m, 0.0], [m * cx, 0.0, m]]
    ) + 0.0


@dataclass(frozen=True)
class MotionContact:
    """A motion-controlled contact: a finger (or the ground) whose motion is prescribed.

    Attributes
    ----------
    point : tuple of 2 floats
        Contact point in the space frame.
    normal : tuple of 2 floats
        Unit contact normal pointing into the body (stored normalised).
    mu : float
        Friction coefficient (>= 0).
    twist : tuple of 3 floats
        The finger's twist (omega_z, v_x, v_y): used by the quasistatic analysis.
    accel : tuple of 3 floats
        The finger's acceleration twist (alpha_z, a_x, a_y): used by the dynamic analysis,
        where the finger's point p accelerates with (a_x - alpha_z p_y, a_y + alpha_z p_x).
    sliding : {None, 'Sl', 'Sr'}
        Dynamic analysis only: None (default) when the body is sticking to this finger at
        this instant, so the contact may go on to R, Sl, Sr or B; 'Sl' or 'Sr' when the body
        is already slipping that way, so the contact can only keep slipping that way or break.
    name : str
        A name for messages.

    Examples
    --------
    >>> c = MotionContact([0.6, 0], [0, 2], 0.5, twist=(0, -0.01, 0))    # the normal is stored normalised
    >>> c.normal, c.mu
    ((0.0, 1.0), 0.5)
    """

    point: tuple
    normal: tuple
    mu: float = 0.0
    twist: tuple = (0.0, 0.0, 0.0)
    accel: tuple = (0.0, 0.0, 0.0)
    sliding: str | None = None
    name: str = ""

    def __post_init__(self):
        label = f"contact {self.name!r}" if self.name else "contact"
        set_ = object.__setattr__
        set_(self, "point", tuple(as_vector(self.point, f"{label} point", sizes=(2,)).tolist()))
        set_(self, "normal", tuple(as_unit(self.normal, f"{label} normal", sizes=(2,)).tolist()))
        set_(self, "mu", as_scalar(self.mu, f"{label} mu", minimum=0.0))
        set_(self, "twist", tuple(as_vector(self.twist, f"{label} twist", sizes=(3,)).tolist()))
        set_(self, "accel", tuple(as_vector(self.accel, f"{label} accel", sizes=(3,)).tolist()))
        if self.sliding is not None:
            choice(self.sliding, f"{label} sliding", ("Sl", "Sr"))


@dataclass(frozen=True, eq=False)  # array fields: compare attributes, not results
class ModeSolution:
    """One consistent solution of a contact-mode analysis.

    Attributes
    ----------
    mode : str
        The contact mode, labels concatenated in contact order (e.g. 'RSr').
    labels : tuple of str
        The same labels, one per contact.
    k : ndarray
        Nonnegative weights on the generating wrenches of the mode (for each contact in order:
        two for R, one for Sl or Sr, none for B; a frictionless contact has one for R).
        When several fit, these give the least contact forces: the smallest sum over the
        contacts of normal force plus friction magnitude.
    contact : ndarray of int
        The contact each weight belongs to.
    wrench : ndarray, shape (3,)
        The total contact wrench sum k_i F_i, space frame.
    forces : ndarray, shape (j, 2)
        The force each contact applies to the body.
    acceleration : ndarray, shape (3,) or None
        Dynamic analysis: the body's acceleration twist (alpha_z, a_x, a_y).
    twist : ndarray, shape (3,) or None
        Quasistatic analysis: the body's twist (omega_z, v_x, v_y). With all fingers at rest
        only its direction is meaningful.

    Examples
    --------
    Example 12.10's stick: the left finger slides (one edge weight), the right one rolls (two).

    >>> fingers = [MotionContact([0.1, 0], [0, 1], 0.5), MotionContact([0.6, 0], [0, 1], 0.5, twist=(0, -0.01, 0))]
    >>> s = quasistatic_mode_solutions(fingers, mass=0.2, com=[0.5, 0])[0]
    >>> s.mode, s.labels, s.contact.tolist()
    ('SlR', ('Sl', 'R'), [0, 1, 1])
    """

    mode: str
    labels: tuple
    k: np.ndarray
    contact: np.ndarray
    wrench: np.ndarray
    forces: np.ndarray
    acceleration: np.ndarray | None = None
    twist: np.ndarray | None = None


def _check_contacts(contacts) -> list[MotionContact]:
    if isinstance(contacts, MotionContact):
        contacts = [contacts]
    contacts = as_nonempty_list(contacts, "contacts", "MotionContact")
    for i, c in enumerate(contacts):
        if not isinstance(c, MotionContact):
            raise ValueError(f"contacts[{i}] must be a MotionContact, got {type(c).__name__}")
    return contacts


def _applied_total(applied) -> np.ndarray:
    """The sum of the force-controlled wrenches (one 3-vector or rows of them)."""
    if applied is None:
        return np.zeros(3)
    a = as_float_array(applied, "applied")
    if a.ndim == 1:
        a = as_vector(a, "applied", sizes=(3,))[None, :]
    if a.ndim != 2 or a.shape[1] != 3:
        raise ValueError(f"applied must be a planar wrench (m_z, f_x, f_y) or rows of them, got shape {a.shape}")
    return a.sum(axis=0)


def _parse_mode(mode, j: int) -> tuple:
    """'SlRB' -> ('Sl', 'R', 'B') (split by :func:`grasping.modes.mode_labels`); ValueError unless j planar labels."""
    labels = tuple(mode) if isinstance(mode, (tuple, list)) else tuple(mode_labels(mode))
    if len(labels) != j or any(lab not in PLANAR_LABELS for lab in labels):
        raise ValueError(f"mode {mode!r} must give one of R, Sl, Sr, B to each of the {j} contacts")
    return labels


# --- the case analysis ---------------------------------------------------------------------------

def _solve_mode(labels, contacts, refs, G, F_ext, scale, slipping=None):
    """Test one contact mode: one LP for strict consistency, one for the least contact forces.

    Unknowns x = (V, k, s): V the body's twist or acceleration twist, k >= 0 the weights on
    the mode's wrench generators, s in [0, 1] a common margin on the strict inequalities.
    Rows: G V - W k = F_ext (G = 0 for quasistatic balance), then per contact the kinematic
    equalities of its label and the strict inequalities (slip or separation >= s * scale).
    A contact flagged in ``slipping`` already slides, so its slip direction is given by its
    velocity and its tangential acceleration is free.
    """
    slipping = slipping or [False] * len(contacts)
    gens, owner = [], []
    for i, (lab, c) in enumerate(zip(labels, contacts)):
        cone = label_wrench_cone(lab, c.point, c.normal, c.mu)
        gens.append(cone)
        owner += [i] * cone.shape[1]
    W = np.hstack(gens) if gens else np.zeros((3, 0))
    owner = np.array(owner, dtype=int)
    e = W.shape[1]
    nv = 3 + e + 1
    f_scale = max(float(np.abs(F_ext).max()), float(np.abs(G).max()) * scale, 1.0)

    A_eq = [np.concatenate([G, -W, np.zeros((3, 1))], axis=1) / f_scale]
    b_eq = [F_ext / f_scale]
    A_ub, b_ub = [], []
    strict = False
    for lab, c, ref, already in zip(labels, contacts, refs, slipping):
        p, n = np.array(c.point), np.array(c.normal)
        t = np.array([-n[1], n[0]])  # the left of an observer facing along n
        J = point_velocity_rows(p)
        rel = J @ ref  # the finger's point velocity (or acceleration)
        row = np.zeros((2, nv))
        row[:, :3] = J
        if lab == "R":
            A_eq.append(row / scale)
            b_eq.append(rel / scale)
            continue
        if lab in ("Sl", "Sr"):
            A_eq.append((n @ row)[None, :] / scale)
            b_eq.append(np.array([n @ rel]) / scale)
            if already:
                continue
            d = t if lab == "Sl" else -t
        else:
            d = n
        # d . (J V - rel) >= s * scale, written as -d.J V + s * scale <= -d.rel
        ub = -(d @ row)
        ub[-1] = scale
        A_ub.append(ub / scale)
        b_ub.append(-(d @ rel) / scale)
        strict = True

    A_eq = np.vstack(A_eq)
    b_eq = np.concatenate(b_eq)
    A_ub = np.vstack(A_ub) if A_ub else None
    b_ub = np.array(b_ub) if b_ub else None
    bounds = [(None, None)] * 3 + [(0.0, None)] * e + [(0.0, 1.0)]
    c = np.zeros(nv)
    c[-1] = -1.0
    first = solve_lp(c, A_ub, b_ub, A_eq, b_eq, bounds)
    if first.status != 0:
        return None
    margin = float(first.x[-1])
    if strict and margin <= tolerances.ZERO:
        return None
    # Among the consistent solutions report the one with the least contact forces (keeping half
    # the margin, so the strict inequalities still hold).
    normals = np.array([contacts[i].normal for i in owner]).reshape(-1, 2)
    cost_k, rows_k, rows_u = least_force_terms(W[1:].T, normals, owner)
    nu = rows_u.shape[1]
    c2 = np.concatenate([np.zeros(3), cost_k, [0.0], np.ones(nu)])
    pad = np.zeros((A_eq.shape[0], nu))
    ub2 = np.concatenate([np.zeros((rows_k.shape[0], 3)), rows_k, np.zeros((rows_k.shape[0], 1)), rows_u], axis=1)
    A_ub2 = ub2 if A_ub is None else np.vstack([np.concatenate([A_ub, np.zeros((A_ub.shape[0], nu))], axis=1), ub2])
    b_ub2 = np.zeros(ub2.shape[0]) if b_ub is None else np.concatenate([b_ub, np.zeros(ub2.shape[0])])
    bounds[-1] = (0.5 * margin, 1.0) if strict else (0.0, 1.0)
    second = solve_lp(c2, A_ub2, b_ub2, np.concatenate([A_eq, pad], axis=1), b_eq, bounds + [(0.0, None)] * nu)
    x = second.x if second.status == 0 else first.x
    V, k = x[:3] + 0.0, np.clip(x[3:3 + e], 0.0, None) + 0.0
    return V, k, owner, W @ k + 0.0, contact_forces(k, W[1:].T, owner, len(contacts))


def _enumerate(contacts, labels_per_contact, modes, refs, G, F_ext, scale, kind, slipping=None):
    j = len(contacts)
    if modes is None:
        candidates = list(product(*labels_per_contact))
    else:
        if isinstance(modes, str):
            modes = [modes]
        candidates = [_parse_mode(m, j) for m in modes]
    out = []
    for labels in candidates:
        if any(lab not in allowed for lab, allowed in zip(labels, labels_per_contact)):
            continue  # e.g. R at a contact that is already slipping
        sol = _solve_mode(labels, contacts, refs, G, F_ext, scale, slipping)
        if sol is None:
            continue
        V, k, owner, wrench, forces = sol
        out.append(
            ModeSolution(
                mode="".join(labels), labels=tuple(labels), k=k, contact=owner, wrench=wrench, forces=forces,
                acceleration=V if kind == "dynamic" else None, twist=V if kind == "quasistatic" else None,
            )
        )
    return out


def dynamic_mode_solutions(contacts, *, mass, inertia, com, applied=None, g=9.81, modes=None):
    """Every contact mode consistent with the rigid-body dynamics (12.31) of a planar body.

    The case analysis of Section 12.3: for each contact mode, look for weights k >= 0 on the
    wrench cones of the mode's labels (:func:`grasping.friction.label_wrench_cone`) and a body
    acceleration Vdot meeting the mode's kinematic constraints, such that
    F_ext + sum k_i F_i = G Vdot. At the contact with a finger of acceleration Vdot_f, the
    relative acceleration a = J_p (Vdot - Vdot_f) of the touching points must be: zero for R;
    zero along the normal and strictly to the left (Sl) or right (Sr) of the constraint for
    sliding; strictly away from the finger for B.

    Assumptions. The body and every finger share one twist at this instant (the fingers are
    carrying the body, so contacts are sticking unless a contact's ``sliding`` says otherwise),
    and that twist does not rotate (omega_z = 0: at rest or translating). Then the
    velocity-product term [ad_V]^T G V of (12.31) vanishes, the body points accelerate with
    J_p Vdot (no centripetal part), and G is the constant :func:`spatial_inertia`. For a
    contact already sliding we assume a vertex on a flat face, so no curvature terms enter.

    Parameters
    ----------
    contacts : sequence of MotionContact
        The motion-controlled contacts; their ``accel`` and ``sliding`` are used.
    mass, inertia : float
        Mass and scalar inertia about the centre of mass (both > 0).
    com : array_like, shape (2,)
        Centre of mass.
    applied : array_like, shape (3,) or (q, 3), optional
        Force-controlled wrenches acting on the body (summed), space frame.
    g : float, optional
        Gravity along -y (>= 0; 0 switches it off). Default 9.81.
    modes : str or sequence of str, optional
        Only test these modes (e.g. 'RR'); default every mode.

    Returns
    -------
    list of ModeSolution
        One per consistent mode, in the order R, Sl, Sr, B at each contact (first contact
        slowest). Empty when the problem is inconsistent; more than one when it is ambiguous.
        A mode the contacts' state rules out (R or the other slip at a sliding contact) is
        never reported.

    Raises
    ------
    ValueError
        On invalid bodies, contacts, wrenches or mode strings.

    Notes
    -----
    Each mode costs up to two small linear programs, and there are 4^j modes for j sticking
    contacts. The strict inequalities share one margin, maximised first; a mode counts only
    if that margin exceeds ``tolerances.ZERO`` times the problem's acceleration scale, so a
    slip or separation of zero (the boundary with R) is never reported as S or B.

    Examples
    --------
    Example 12.9: the block cannot stay on stationary fingers (RR is inconsistent), but it
    can when the fingers accelerate to the left at 2 g.

    >>> body = dict(mass=1.0, inertia=13 / 3, com=[0, 0], g=9.81)
    >>> still = [MotionContact([-3, -1], [0, 1], 1.0), MotionContact([1, 1], [-1, 0], 0.0)]
    >>> dynamic_mode_solutions(still, modes="RR", **body)
    []
    >>> left = [MotionContact(c.point, c.normal, c.mu, accel=(0, -2 * 9.81, 0)) for c in still]
    >>> [s.mode for s in dynamic_mode_solutions(left, modes="RR", **body)]
    ['RR']
    """
    contacts = _check_contacts(contacts)
    G = spatial_inertia(mass, inertia, com)
    F_ext = gravity_wrench(mass, com, g) + _applied_total(applied)
    refs = [np.array(c.accel) for c in contacts]
    labels = [PLANAR_LABELS if c.sliding is None else (c.sliding, "B") for c in contacts]
    reach = max(1.0, max(float(np.linalg.norm(c.point)) for c in contacts))
    scale = max(
        float(np.linalg.norm(F_ext[1:])) / float(mass),
        max(float(np.linalg.norm(point_velocity_rows(np.array(c.point)) @ r)) for c, r in zip(contacts, refs)),
        float(abs(F_ext[0])) / (float(mass) * reach),
    )
    scale = scale if scale > tolerances.ZERO else 1.0
    slipping = [c.sliding is not None for c in contacts]
    return _enumerate(contacts, labels, modes, refs, G, F_ext, scale, "dynamic", slipping)


def quasistatic_mode_solutions(contacts, *, mass, com, applied=None, g=9.81, modes=None):
    """Every contact mode consistent with quasistatic force balance (12.32) of a planar body.

    Inertia is neglected: for each mode we look for weights k >= 0 on the wrench cones of the
    mode's labels with F_ext + sum k_i F_i = 0, and a body twist V meeting the mode's
    kinematic constraints relative to each finger's twist V_f: the touching points move
    together for R; along the constraint, strictly left (Sl) or right (Sr), for sliding;
    strictly apart for B.

    Parameters
    ----------
    contacts : sequence of MotionContact
        The motion-controlled contacts; their ``twist`` is used (``accel`` and ``sliding``
        are ignored).
    mass : float
        Mass (> 0), for the gravity wrench.
    com : array_like, shape (2,)
        Centre of mass.
    applied : array_like, shape (3,) or (q, 3), optional
        Force-controlled wrenches on the body (summed).
    g : float, optional
        Gravity along -y (>= 0). Default 9.81.
    modes : str or sequence of str, optional
        Only test these modes; default every mode.

    Returns
    -------
    list of ModeSolution
        With ``.twist`` set. When every finger is at rest the twist is found only up to a
        positive scale (this one has its strict margins at most 1).

    Raises
    ------
    ValueError
        On invalid input.

    Examples
    --------
    Example 12.10: a meter stick on two fingers, com at 50 cm, the left finger at 10 cm
    still and the right one at 60 cm moving left. Only SlR balances gravity.

    >>> fingers = [MotionContact([0.1, 0], [0, 1], 0.5), MotionContact([0.6, 0], [0, 1], 0.5, twist=(0, -0.01, 0))]
    >>> [s.mode for s in quasistatic_mode_solutions(fingers, mass=0.2, com=[0.5, 0])]
    ['SlR']
    """
    contacts = _check_contacts(contacts)
    F_ext = gravity_wrench(mass, com, g) + _applied_total(applied)
    refs = [np.array(c.twist) for c in contacts]
    speeds = [float(np.linalg.norm(point_velocity_rows(np.array(c.point)) @ r)) for c, r in zip(contacts, refs)]
    scale = max(speeds)
    scale = scale if scale > tolerances.ZERO else 1.0
    labels = [PLANAR_LABELS] * len(contacts)
    return _enumerate(contacts, labels, modes, refs, np.zeros((3, 3)), F_ext, scale, "quasistatic")


def dynamic_grasp_range(points, normals, mu, direction=(1.0, 0.0), *, mass, inertia, com, applied=None, g=9.81):
    """The finger accelerations a (along ``direction``) for which a dynamic grasp (all R) is consistent.

    The fingers translate together with acceleration a * d. With every contact sticking the
    body must share that acceleration, so (12.31) reads sum k_i F_i = G (0, a d) - F_ext with
    k >= 0 on all friction-cone edges. Two linear programs find the least and the largest a.

    Parameters
    ----------
    points, normals : array_like, shape (j, 2)
        Contact points and normals into the body.
    mu : float or array_like of j floats
        Friction coefficients.
    direction : array_like, shape (2,), optional
        Direction d of the finger acceleration (normalised), default +x.
    mass, inertia, com, applied, g
        As in :func:`dynamic_mode_solutions`.

    Returns
    -------
    (a_min, a_max) : tuple of float, or None
        The closed interval of consistent a (ends may be -inf or inf); None if no a works.

    Raises
    ------
    ValueError
        On invalid input.

    Examples
    --------
    Example 12.9: the dynamic grasp holds for -5 g <= a_x <= -g.

    >>> lo, hi = dynamic_grasp_range([[-3, -1], [1, 1]], [[0, 1], [-1, 0]], [1, 0], mass=1, inertia=13 / 3, com=[0, 0])
    >>> round(lo / 9.81, 9), round(hi / 9.81, 9)
    (-5.0, -1.0)
    """
    F, _ = friction_cone_wrenches(as_point_rows(points, "points", dims=(2,)), normals, mu)
    d = as_unit(direction, "direction", sizes=(2,))
    G = spatial_inertia(mass, inertia, com)
    F_ext = gravity_wrench(mass, com, g) + _applied_total(applied)
    column = G @ np.array([0.0, d[0], d[1]])
    e = F.shape[1]
    A_eq = np.concatenate([column[:, None], -F], axis=1)
    bounds = [(None, None)] + [(0.0, None)] * e
    ends = []
    for sign in (1.0, -1.0):
        c = np.zeros(1 + e)
        c[0] = sign
        res = solve_lp(c, A_eq=A_eq, b_eq=F_ext, bounds=bounds)
        if res.status == 2:
            return None
        ends.append(-sign * np.inf if res.status == 3 else float(res.x[0]))
    return ends[0], ends[1]


# --- quasistatic balance with all contacts sticking -----------------------------------------------

def balancing_weights(F, F_ext) -> np.ndarray | None:
    """Weights k >= 0 with F k + F_ext = 0: can the wrench cone pos(F) balance F_ext? (12.32)

    Parameters
    ----------
    F : array_like, shape (3, e)
        Generating wrenches as columns (for example friction-cone edges).
    F_ext : array_like, shape (3,)
        The wrench to balance.

    Returns
    -------
    ndarray of e weights (the balancing weights of least sum), or None if F_ext cannot be balanced.

    Raises
    ------
    ValueError
        If the shapes do not match or the values are not finite.

    Examples
    --------
    A block resting on two frictionless supports at x = -1 and x = 1, com at x = 0.5:

    >>> balancing_weights([[-1, 1], [0, 0], [1, 1]], [-0.5, 0, -1])
    array([0.25, 0.75])
    """
    F = as_float_array(F, "F")
    if F.ndim == 1:
        F = F[:, None]
    if F.ndim != 2 or F.shape[0] != 3:
        raise ValueError(f"F must have 3 rows (planar wrenches as columns), got shape {F.shape}")
    w = as_vector(F_ext, "F_ext", sizes=(3,))
    e = F.shape[1]
    if e == 0:
        return np.zeros(0) if np.all(np.abs(w) <= tolerances.ZERO) else None
    res = solve_lp(np.ones(e), A_eq=F, b_eq=-w, bounds=[(0.0, None)] * e)
    return np.clip(res.x, 0.0, None) + 0.0 if res.status == 0 else None


def peg_outcome(F_applied, points, normals, mu) -> str:
    """Example 12.12: does a force-controlled peg jam, or does insertion proceed?

    The peg jams when the contacts with the hole, all sticking, can balance the applied
    wrench: -F_applied lies in the composite wrench cone. Otherwise no contact forces can hold
    the peg still and it keeps moving (into the hole for a wrench that pushes it in).

    Parameters
    ----------
    F_applied : array_like, shape (3,)
        The wrench the controller applies (add gravity here if it matters).
    points, normals : array_like, shape (j, 2)
        Contact points and normals into the peg.
    mu : float or array_like of j floats
        Friction coefficients.

    Returns
    -------
    {'jam', 'proceeds'}

    Raises
    ------
    ValueError
        On invalid input.

    Examples
    --------
    The peg of ``scenes.manipulation.peg_in_hole``: contact 1 at the hole's corner (0, 0)
    with normal (0.96, 0.28), contact 2 at (4/3, -1) against the right wall, normal (-1, 0).
    Pushing straight down through x = 0.4 cannot be balanced; pushing down through x = -0.3
    can.

    >>> P, N = [[0, 0], [4 / 3, -1]], [[0.96, 0.28], [-1, 0]]
    >>> peg_outcome([-0.4, 0, -1], P, N, 0.5), peg_outcome([0.3, 0, -1], P, N, 0.5)
    ('proceeds', 'jam')
    """
    F, _ = friction_cone_wrenches(as_point_rows(points, "points", dims=(2,)), normals, mu)
    return "jam" if balancing_weights(F, F_applied) is not None else "proceeds"


def peg_wedged(points, normals, mu):
    """Example 12.12: is the peg wedged, its contact friction cones seeing each other's base?

    That is force closure of the two frictional contacts; the result is the
    :class:`grasping.closure.ClosureResult` of :func:`grasping.closure.force_closure`.

    Parameters
    ----------
    points, normals : array_like, shape (2, 2)
        The two contact points and their normals into the peg.
    mu : float or sequence of 2 floats
        Friction coefficients (>= 0).

    Returns
    -------
    ClosureResult

    Raises
    ------
    ValueError
        On invalid points, normals or coefficients.

    Examples
    --------
    For the peg above the line between the contacts makes 53.13 and 36.87 degrees with the
    two normals, so wedging needs mu > tan(53.13 deg) = 4/3.

    >>> P, N = [[0, 0], [4 / 3, -1]], [[0.96, 0.28], [-1, 0]]
    >>> bool(peg_wedged(P, N, 1.3)), bool(peg_wedged(P, N, 1.4))
    (False, True)
    """
    return force_closure(as_point_rows(points, "points", dims=(2,)), normals, mu)


# --- Exercise 12.22: a rod on one frictional support and one frictionless contact ------------------

def _rod_setup(x, side, support_x, mu, com_x, mass, g):
    x = as_scalar(x, "x")
    choice(side, "side", ("top", "bottom"))
    s = as_scalar(support_x, "support_x")
    mu = as_scalar(mu, "mu", minimum=0.0)
    cx = as_scalar(com_x, "com_x")
    second = [0.0, 1.0 if side == "bottom" else -1.0]
    F, _ = friction_cone_wrenches([[s, 0.0], [x, 0.0]], [[0.0, 1.0], second], [mu, 0.0])
    return F, gravity_wrench(mass, [cx, 0.0], g)


def rod_contact_forces(x, side, *, support_x, mu, com_x=0.0, mass=1.0, g=9.81):
    """Exercise 12.22: the forces that hold a thin rod on its support plus one frictionless contact.

    The rod lies along the x-axis (zero thickness). It rests on a stationary frictional
    support at (support_x, 0), normal +y; the extra frictionless contact touches it at (x, 0)
    from below (normal +y) or from above (normal -y). Gravity acts at (com_x, 0).

    Parameters
    ----------
    x : float
        Where the second contact touches the rod.
    side : {'bottom', 'top'}
        Which face of the rod it touches.
    support_x, mu : float
        Position and friction coefficient of the support.
    com_x, mass, g : float, optional
        Centre of mass, mass and gravity.

    Returns
    -------
    (f_support, f_second) : two ndarrays of shape (2,), or None
        The forces on the rod from the support and from the second contact, or None when no
        such forces balance gravity.

    Raises
    ------
    ValueError
        On invalid input.

    Examples
    --------
    Support 1 m right of the com; a finger pressing down from above at x = 2 doubles the
    support's load: N_1 = 2 m g, N_2 = m g.

    >>> f1, f2 = rod_contact_forces(2.0, "top", support_x=1.0, mu=0.5, g=10.0)
    >>> np.round(f1, 9), np.round(f2, 9)
    (array([ 0., 20.]), array([  0., -10.]))
    """
    F, w = _rod_setup(x, side, support_x, mu, com_x, mass, g)
    k = balancing_weights(F, w)
    if k is None:
        return None
    f = F[1:] * k
    return f[:, :-1].sum(axis=1) + 0.0, f[:, -1] + 0.0


def rod_balancing_places(xs, side, *, support_x, mu, com_x=0.0, mass=1.0, g=9.81) -> np.ndarray:
    """Exercise 12.22: at which of the points ``xs`` can the second contact balance the rod?

    Parameters
    ----------
    xs : array_like of float
        Candidate positions along the rod.
    side, support_x, mu, com_x, mass, g
        As in :func:`rod_contact_forces`.

    Returns
    -------
    ndarray of bool, one per candidate.

    Examples
    --------
    >>> rod_balancing_places([-1.0, 0.5], "bottom", support_x=1, mu=0.3).tolist()
    [True, False]
    """
    xs = as_float_array(xs, "xs").ravel()
    return np.array(
        [rod_contact_forces(x, side, support_x=support_x, mu=mu, com_x=com_x, mass=mass, g=g) is not None for x in xs],
        dtype=bool,
    )


# --- Exercise 12.23: a frictionless finger pushing a box over a frictional table -------------------

#: Names of the pushed box's motions (Exercise 12.23) by the labels of its two table corners.
BOX_OUTCOMES = {("Sr", "Sr"): "slide", ("B", "R"): "tip", ("B", "Sr"): "slide and tip"}


def pushed_box_input(width, height, push_height, mu) -> tuple[float, float, float, float]:
    """The pushed box's sizes, finger height and table friction, checked (Exercise 12.23)."""
    w = as_scalar(width, "width", positive=True)
    h = as_scalar(height, "height", positive=True)
    yp = as_scalar(push_height, "push_height", positive=True)
    if yp > h:
        raise ValueError(f"push_height must be at most height ({h:g}), got {yp:g}")
    return w, h, yp, as_scalar(mu, "mu", minimum=0.0)


def pushed_box_outcomes(width, height, push_height, mu, *, mass=1.0, g=9.81, speed=1.0) -> dict:
    """Exercise 12.23: which of slide / tip / slide-and-tip is quasistatically consistent?

    The box [0, width] x [0, height] (centre of mass in its middle) stands on a table with
    friction coefficient ``mu`` at its two lower corners. A frictionless finger touches its
    left side at height ``push_height`` and moves right at ``speed``. Contacts in order: the
    finger, the left corner, the right corner. Every contact mode is tested with
    :func:`quasistatic_mode_solutions`; each consistent one is named by the labels at the
    corners: (Sr, Sr) 'slide' flat to the right, (B, R) 'tip' about the right corner,
    (B, Sr) 'slide and tip'.

    Parameters
    ----------
    width, height : float
        Box size (> 0).
    push_height : float
        Height of the finger contact, 0 < push_height <= height.
    mu : float
        Table friction coefficient (>= 0).
    mass, g, speed : float, optional
        Mass, gravity and the finger's speed (> 0).

    Returns
    -------
    dict
        Outcome name -> ModeSolution, for each consistent mode (a consistent mode outside the
        three named ones would appear under its mode string).

    Raises
    ------
    ValueError
        On invalid sizes or coefficients.

    Examples
    --------
    >>> sorted(pushed_box_outcomes(1.0, 2.0, 1.5, 0.2))
    ['slide']
    """
    w, h, yp, mu = pushed_box_input(width, height, push_height, mu)
    v = as_scalar(speed, "speed", positive=True)
    contacts = [
        MotionContact((0.0, yp), (1.0, 0.0), 0.0, twist=(0.0, v, 0.0), name="finger"),
        MotionContact((0.0, 0.0), (0.0, 1.0), mu, name="left corner"),
        MotionContact((w, 0.0), (0.0, 1.0), mu, name="right corner"),
    ]
    out = {}
    for sol in quasistatic_mode_solutions(contacts, mass=mass, com=(w / 2, h / 2), g=g):
        name = BOX_OUTCOMES.get(sol.labels[1:], sol.mode)
        out[sol.mode if name in out else name] = sol
    return out
