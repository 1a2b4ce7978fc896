"""Contact kinematics: constraint rows of point contacts, contact models, compound contacts, feasible twist sets."""

from __future__ import annotations

from functools import cached_property
from itertools import combinations
from math import comb
from typing import NamedTuple

import numpy as np

from . import tolerances
from ._contacts import parse_assembly
from ._geometry import point_velocity_rows, tangent_basis
from ._numerics import null_basis, rank, row_and_null_space, solve_lp
from ._validate import (
    as_float_array,
    as_point_normal,
    as_point_rows,
    as_twist_rows,
    as_unit,
    as_unit_rows,
    as_vector,
    as_wrench_matrix,
    choice,
)
from .contact import contact_wrench, contact_wrenches

__all__ = [
    "CONTACT_MODELS",
    "MotionConstraints",
    "FeasibleTwists",
    "roll_slide_constraint",
    "rolling_constraints",
    "contact_constraints",
    "vertex_face_contact",
    "concave_vertex_contacts",
    "line_contact",
    "plane_contact",
    "subspace_basis",
    "feasible_twists",
    "twist_cone",
    "assembly_twists",
]

#: The kinematic point-contact models of Section 12.1.5.
CONTACT_MODELS = ("frictionless", "friction", "soft")

#: Named twist subspaces accepted wherever ``subspace=`` is: the columns span the allowed twists.
_SUBSPACES = {
    ("translation", 3): [[0, 0], [1, 0], [0, 1]],
    ("translation", 6): np.vstack([np.zeros((3, 3)), np.eye(3)]),
    ("plane", 6): np.eye(6)[:, [2, 3, 4]],
    ("plane-translation", 6): np.eye(6)[:, [3, 4]],
}

#: Vertex and ray enumeration visits at most this many constraint subsets.
_MAX_SUBSETS = 200000


# --------------------------------------------------------------------------- one contact


def _composite(rows: np.ndarray) -> np.ndarray:
    """The same constraint written on the stacked twist (V_A, V_B): [X, -X]."""
    return np.concatenate([rows, -rows], axis=-1) + 0.0


def roll_slide_constraint(point, normal, *, composite: bool = False) -> np.ndarray:
    """The wrench F of the impenetrability constraint (12.5), F^T (V_A - V_B) >= 0.

    F = ([p] n, n) is the unit normal wrench of the contact; the contact is active
    (roll-slide, (12.6)) when the inequality holds with equality. For a stationary
    partner the constraint reads F^T V_A >= 0 (12.7).

    Parameters
    ----------
    point : array_like, shape (2,) or (3,)
        Contact point p in the space frame.
    normal : array_like, same shape
        Contact normal into body A (any non-zero length; it is scaled to unit length).
    composite : bool, optional
        Return the row [F^T, -F^T] acting on the stacked twist (V_A, V_B) instead.

    Returns
    -------
    ndarray, shape (3,) or (6,); (6,) or (12,) when ``composite``

    Raises
    ------
    ValueError
        On a non-finite point or normal, a zero normal or mismatched lengths.

    Examples
    --------
    Example 12.2: p = (1, 2, 0), n = (0, 1, 0). The row multiplies
    (omega_A - omega_B, v_A - v_B), giving omega_Az - omega_Bz + v_Ay - v_By >= 0 (12.9).

    >>> roll_slide_constraint([1, 2, 0], [0, 1, 0])
    array([0., 0., 1., 0., 1., 0.])
    >>> roll_slide_constraint([1, 2], [0, 1])           # the planar version: omega_z + v_y >= 0
    array([1., 0., 1.])
    """
    p, n = as_point_normal(point, normal)
    F = contact_wrench(p, n)
    return _composite(F) if composite else F


def rolling_constraints(point, *, composite: bool = False) -> np.ndarray:
    """The matrix R of the rolling constraint (12.8): R (V_A - V_B) = 0.

    R V is the velocity of the body point at ``point`` under the twist V, so the contact
    rolls (or sticks) exactly when both bodies give the contact point the same velocity.
    Planar: R = [[-p_y, 1, 0], [p_x, 0, 1]] on (omega_z, v_x, v_y). Spatial:
    R = [-[p], I] on (omega, v).

    Parameters
    ----------
    point : array_like, shape (2,) or (3,)
        Contact point (the same for both bodies at the instant of contact).
    composite : bool, optional
        Return [R, -R], acting on the stacked twist (V_A, V_B).

    Returns
    -------
    ndarray, shape (2, 3) or (3, 6); (2, 6) or (3, 12) when ``composite``

    Raises
    ------
    ValueError
        If ``point`` is not a finite 2- or 3-vector.

    Examples
    --------
    Example 12.2, p = (1, 2, 0): the rows of (12.10), (12.11), (12.12), e.g. the first is
    v_x - 2 omega_z (for A minus B).

    >>> rolling_constraints([1, 2, 0])
    array([[ 0.,  0., -2.,  1.,  0.,  0.],
           [ 0.,  0.,  1.,  0.,  1.,  0.],
           [ 2., -1.,  0.,  0.,  0.,  1.]])
    >>> rolling_constraints([1, 2])                    # planar: v_x - 2 omega_z = 0, v_y + omega_z = 0
    array([[-2.,  1.,  0.],
           [ 1.,  0.,  1.]])
    """
    p = as_vector(point, "point")
    R = point_velocity_rows(p)
    return _composite(R) if composite else R


class MotionConstraints(NamedTuple):
    """Constraints of a kinematic contact model on the relative twist V_A - V_B.

    ``A_ineq @ (V_A - V_B) >= 0`` row by row, and ``A_eq @ (V_A - V_B) = 0``.

    Examples
    --------
    A frictionless planar contact at (1, 2) with normal (0, 1): one inequality, no equality.

    >>> m = contact_constraints([1, 2], [0, 1])
    >>> m.A_ineq.tolist(), m.A_eq.shape
    ([[1.0, 0.0, 1.0]], (0, 3))
    """

    A_ineq: np.ndarray
    A_eq: np.ndarray


def contact_constraints(point, normal, model: str = "frictionless", *,
                        composite: bool = False) -> MotionConstraints:
    """The motion constraints of one point contact under a kinematic contact model (12.1.5).

    * ``'frictionless'``: only impenetrability, F^T (V_A - V_B) >= 0; no equalities.
    * ``'friction'`` (point contact with friction): in addition the rolling equalities
      (12.8): the contact points share one velocity (3 rows spatial, 2 planar). They fix the
      normal component too, so the inequality is then met with equality.
    * ``'soft'`` (soft finger): in addition no relative spin about the normal,
      n^T (omega_A - omega_B) = 0. A planar body cannot spin about an in-plane normal, so
      for planar contacts ``'soft'`` equals ``'friction'``.

    Parameters
    ----------
    point, normal : array_like, shape (2,) or (3,)
        Contact point and normal into body A.
    model : {'frictionless', 'friction', 'soft'}, optional
    composite : bool, optional
        Write the rows on the stacked twist (V_A, V_B) instead of on V_A - V_B.

    Returns
    -------
    MotionConstraints
        ``(A_ineq, A_eq)``: A_ineq has one row; A_eq has 0, 2-3 or 4 rows.

    Raises
    ------
    ValueError
        On bad point or normal, or an unknown model.

    Examples
    --------
    A contact at p = (2, 1, 0) with the normal along +x (moment first: F = ([p] n, n)):

    >>> c = contact_constraints([2, 1, 0], [1, 0, 0], "frictionless")
    >>> c.A_ineq, c.A_eq.shape                     # -omega_z + v_x >= 0
    (array([[ 0.,  0., -1.,  1.,  0.,  0.]]), (0, 6))
    >>> contact_constraints([2, 1, 0], [1, 0, 0], "friction").A_eq.shape   # the contact point stays put
    (3, 6)
    >>> contact_constraints([2, 1, 0], [1, 0, 0], "soft").A_eq[-1]          # and no spin about the normal
    array([1., 0., 0., 0., 0., 0.])
    """
    p, n = as_point_normal(point, normal)
    choice(model, "model", CONTACT_MODELS)
    F = contact_wrench(p, n)[None, :]
    width = F.shape[1]
    if model == "frictionless":
        A_eq = np.zeros((0, width))
    else:
        A_eq = point_velocity_rows(p)
        if model == "soft" and p.shape[0] == 3:
            A_eq = np.vstack([A_eq, np.concatenate([n, np.zeros(3)])])
    if composite:
        return MotionConstraints(_composite(F), _composite(A_eq))
    return MotionConstraints(F + 0.0, A_eq + 0.0)


# --------------------------------------------------------------------------- compound contacts


def vertex_face_contact(point, normal):
    """A vertex touching a face (Figure 12.6(a)): one point contact, normal = the face's normal.

    Returned in the same form as the other compound contacts, so that callers can stack them.

    Parameters
    ----------
    point, normal : array_like, shape (2,) or (3,)
        The vertex and the face normal, pointing into the body being analysed.

    Returns
    -------
    points, normals : ndarray, shape (1, d)

    Raises
    ------
    ValueError
        On a non-finite point or normal, a zero normal or mismatched lengths.

    Examples
    --------
    >>> vertex_face_contact([1, 0], [0, 2])
    (array([[1., 0.]]), array([[0., 1.]]))
    """
    p, n = as_point_normal(point, normal)
    return p[None, :] + 0.0, n[None, :] + 0.0


def concave_vertex_contacts(vertex, face_normals):
    """A convex vertex seated in a concave vertex (Figure 12.6(b)): one contact per adjacent face.

    To first order the seat constrains like point contacts at the vertex, one for each face
    meeting at the concave vertex, each with that face's normal.

    Parameters
    ----------
    vertex : array_like, shape (2,) or (3,)
        The common vertex.
    face_normals : array_like, shape (k, d), k >= 2
        Normals of the faces adjacent to the concave vertex, each pointing into the body
        being analysed. No two may point the same way.

    Returns
    -------
    points, normals : ndarray, shape (k, d)
        ``points`` repeats the vertex; ``normals`` are the unit face normals.

    Raises
    ------
    ValueError
        On fewer than two normals, a zero or repeated normal, or mismatched dimensions.

    Examples
    --------
    Example 12.7's left finger sits in the lower-left corner of the hole; the hole's edges
    push on the finger along +x and +y:

    >>> concave_vertex_contacts([0, 0], [[1, 0], [0, 1]])
    (array([[0., 0.],
           [0., 0.]]), array([[1., 0.],
           [0., 1.]]))
    """
    v = as_vector(vertex, "vertex")
    N = as_unit_rows(face_normals, "face_normals")
    if N.shape[1] != v.shape[0]:
        raise ValueError(f"face_normals must be {v.shape[0]}-vectors like vertex, got {N.shape[1]}-vectors")
    if N.shape[0] < 2:
        raise ValueError(
            f"face_normals must hold at least two normals (a concave vertex joins two faces), got {N.shape[0]}"
        )
    for a, b in combinations(range(N.shape[0]), 2):
        if np.linalg.norm(N[a] - N[b]) <= tolerances.RANK:
            raise ValueError(f"face_normals[{a}] and face_normals[{b}] point the same way; give each face once")
    return np.repeat(v[None, :], N.shape[0], axis=0) + 0.0, N + 0.0


def line_contact(start, end, normal):
    """A line contact (Figure 12.6(c)): equivalent to point contacts at the two ends of the line.

    Parameters
    ----------
    start, end : array_like, shape (2,) or (3,)
        End points of the contact segment (distinct).
    normal : array_like, same shape
        The common contact normal into the body; it must be perpendicular to the segment.

    Returns
    -------
    points : ndarray, shape (2, d)
    normals : ndarray, shape (2, d)

    Raises
    ------
    ValueError
        On coincident ends, a normal not perpendicular to the line, or bad input.

    Examples
    --------
    A box edge [0, 2] lying on the floor, normal up into the box:

    >>> line_contact([0, 0], [2, 0], [0, 1])
    (array([[0., 0.],
           [2., 0.]]), array([[0., 1.],
           [0., 1.]]))
    """
    a = as_vector(start, "start")
    b = as_vector(end, "end")
    n = as_unit(normal, "normal")
    if not (a.shape == b.shape == n.shape):
        raise ValueError(
            f"start, end and normal must have the same length, got {a.shape[0]}, {b.shape[0]}, {n.shape[0]}"
        )
    d = b - a
    length = float(np.linalg.norm(d))
    if length <= tolerances.ZERO * max(1.0, float(np.linalg.norm(a))):
        raise ValueError("start and end must be distinct points of the contact line")
    if abs(float(d @ n)) / length > tolerances.ZERO:
        raise ValueError("normal must be perpendicular to the contact line from start to end")
    return np.vstack([a, b]) + 0.0, np.vstack([n, n]) + 0.0


def plane_contact(area, normal):
    """A plane contact (Figure 12.6(d)): point contacts at the corners of the contact area's convex hull.

    Parameters
    ----------
    area : array_like, shape (k, 3)
        Points of the contact area (for example the vertices of a face, or samples of it);
        they must lie in one plane perpendicular to ``normal``.
    normal : array_like, shape (3,)
        The contact normal into the body.

    Returns
    -------
    points : ndarray, shape (c, 3)
        The hull's corners, counterclockwise seen from the tip of ``normal`` (scipy's
        ConvexHull). A collinear area gives its two end points (a line contact), a
        single point gives itself.
    normals : ndarray, shape (c, 3)

    Raises
    ------
    ValueError
        If the points are not 3-D, not coplanar or not perpendicular to the normal.

    Examples
    --------
    A box resting on the floor: the footprint [0, 2] x [0, 1] given by six boundary points
    becomes its four corners.

    >>> pts, nrm = plane_contact([[0, 0, 0], [1, 0, 0], [2, 0, 0], [2, 1, 0], [1, 1, 0], [0, 1, 0]], [0, 0, 1])
    >>> pts
    array([[0., 0., 0.],
           [2., 0., 0.],
           [2., 1., 0.],
           [0., 1., 0.]])
    """
    from scipy.spatial import ConvexHull

    P = as_point_rows(area, "area", dims=(3,))
    n = as_unit(normal, "normal", sizes=(3,))
    centre = P.mean(axis=0)
    rel = P - centre
    extent = max(1.0, float(np.abs(P).max()))
    if np.abs(rel @ n).max() > tolerances.ZERO * extent:
        raise ValueError("area must lie in one plane perpendicular to normal")
    t1, t2 = tangent_basis(n)
    uv = np.column_stack([rel @ t1, rel @ t2])
    s = np.linalg.svd(uv, compute_uv=False)
    if s[0] <= tolerances.ZERO * extent:
        keep = [0]
    elif s[1] <= tolerances.RANK * s[0]:
        # collinear: the two extreme points along the line
        axis = np.linalg.svd(uv)[2][0]
        along = uv @ axis
        keep = [int(np.argmin(along)), int(np.argmax(along))]
    else:
        keep = list(ConvexHull(uv).vertices)
    pts = P[keep]
    return pts + 0.0, np.repeat(n[None, :], len(keep), axis=0) + 0.0


# --------------------------------------------------------------------------- feasible twist sets


def subspace_basis(subspace, space: str) -> np.ndarray:
    """The basis matrix S of a twist subspace: allowed twists are V = S x.

    Parameters
    ----------
    subspace : str or array_like, shape (n, k)
        A name, or a matrix whose k linearly independent columns span the allowed twists.
        Names: ``'translation'`` (omega = 0; planar (0, v_x, v_y), spatial (0, 0, 0, v)),
        ``'plane'`` (spatial only: motion in the z = 0 plane, (0, 0, omega_z, v_x, v_y, 0))
        and ``'plane-translation'`` (spatial only: (0, 0, 0, v_x, v_y, 0)).
    space : {'planar', 'spatial'}
        Twist space: n = 3 or 6.

    Returns
    -------
    ndarray, shape (n, k)

    Raises
    ------
    ValueError
        On an unknown name, a matrix of the wrong height or rank-deficient columns.

    Examples
    --------
    Example 12.3's hexagon may only translate in the plane:

    >>> subspace_basis("plane-translation", "spatial").T
    array([[0., 0., 0., 1., 0., 0.],
           [0., 0., 0., 0., 1., 0.]])
    """
    choice(space, "space", ("planar", "spatial"))
    n = 3 if space == "planar" else 6
    if isinstance(subspace, str):
        key = (subspace, n)
        if key not in _SUBSPACES:
            names = sorted({k[0] for k in _SUBSPACES if k[1] == n})
            raise ValueError(
                f"subspace must be one of {', '.join(map(repr, names))} for {space} twists, got {subspace!r}"
            )
        return np.array(_SUBSPACES[key], dtype=float)
    S = as_float_array(subspace, "subspace")
    if S.ndim == 1:
        S = S[:, None]
    if S.ndim != 2 or S.shape[0] != n or S.shape[1] < 1:
        raise ValueError(
            f"subspace must be a matrix with {n} rows ({space} twists) and at least one column, got shape {S.shape}"
        )
    if rank(S) < S.shape[1]:
        raise ValueError("subspace columns must be linearly independent")
    return S + 0.0


def _space_of(n: int) -> str:
    return "planar" if n == 3 else "spatial"


class FeasibleTwists:
    """The set of twists a body's contacts allow: V = {V = S x : A V >= b}, a polytope.

    Row i of ``A`` is the contact wrench F_i^T and b_i = F_i^T V_j(i), the normal speed
    of the other body at contact i (Section 12.1.3). With stationary partners b = 0 and
    the set is a polyhedral convex cone rooted at the origin. ``S`` (``basis``) restricts
    the twists to a subspace (the identity when unrestricted); ``x`` are the coordinates
    in it.

    Everything is computed on first use: emptiness and dimension by linear programs,
    vertices and extreme rays by visiting the subsets of constraints that can meet in a
    vertex or an edge.

    Attributes
    ----------
    A : ndarray, shape (m, n)
    b : ndarray, shape (m,)
    basis : ndarray, shape (n, k)

    Examples
    --------
    One stationary frictionless finger under a planar body (normal up at the origin):
    the body may lift, rotate and slide, a half-space with a two-dimensional lineality.

    >>> T = feasible_twists([[0, 0]], [[0, 1]])
    >>> T.kind, T.dim, T.rays, T.lineality.shape[0]
    ('cone', 3, array([[0., 0., 1.]]), 2)
    >>> T.contains([0, 0, -1]), T.contains([1, 5, 0])
    (False, True)
    """

    def __init__(self, A, b, basis):
        self.A = np.asarray(A, dtype=float)
        self.b = np.asarray(b, dtype=float)
        self.basis = np.asarray(basis, dtype=float)

    # ---- reduced, normalised rows
    @cached_property
    def _rows(self):
        Ar = self.A @ self.basis
        norms = np.linalg.norm(Ar, axis=1)
        nz = norms > tolerances.ZERO
        return Ar[nz] / norms[nz, None], self.b[nz] / norms[nz], self.b[~nz]

    @property
    def _scale(self) -> float:
        An, bn, _ = self._rows
        return max(1.0, float(np.abs(bn).max()) if bn.size else 1.0)

    @cached_property
    def _analysis(self):
        """(feasible, implicit-equality mask over nonzero rows, relative-interior x)."""
        An, bn, const = self._rows
        k = self.basis.shape[1]
        tol = tolerances.ZERO * self._scale
        if const.size and const.max() > tol:  # a row 0 >= b_i with b_i > 0
            return False, np.zeros(bn.size, bool), None
        m = bn.size
        if m == 0:
            return True, np.zeros(0, bool), np.zeros(k)
        cand = np.ones(m, bool)
        points = []
        while cand.any():
            ci = np.flatnonzero(cand)
            oi = np.flatnonzero(~cand)
            t = ci.size
            # maximise the total slack of the candidate rows, each slack capped at 1
            A_ub = np.vstack([
                np.hstack([-An[ci], np.eye(t)]),
                np.hstack([-An[oi], np.zeros((oi.size, t))]),
            ])
            b_ub = np.concatenate([-bn[ci], -bn[oi]])
            res = solve_lp(np.r_[np.zeros(k), -np.ones(t)], A_ub, b_ub, bounds=[(None, None)] * k + [(0.0, 1.0)] * t,
                           check=True)
            if res.status == 2:
                return False, np.zeros(m, bool), None
            x = res.x[:k]
            slack = An @ x - bn
            strict = slack > tol
            points.append(x)
            newly = cand & strict
            if not newly.any():
                break
            cand &= ~strict
        implicit = cand
        x = np.mean(points, axis=0)
        if implicit.any():  # land exactly on the implicit equalities
            E, e = An[implicit], bn[implicit]
            x0 = np.linalg.lstsq(E, e, rcond=None)[0]
            N = null_basis(E, k)
            x = x0 + N @ (N.T @ (x - x0))
        return True, implicit, x

    # ---- public summary
    @property
    def n(self) -> int:
        """Dimension of the twist space (3 planar, 6 spatial, 3m or 6m for assemblies)."""
        return self.A.shape[1]

    @property
    def empty(self) -> bool:
        """True when no twist satisfies the constraints."""
        return not self._analysis[0]

    @property
    def homogeneous(self) -> bool:
        """True when every b_i = 0: all constraint hyperplanes pass through the origin."""
        return bool(np.all(np.abs(self.b) <= tolerances.ZERO))

    @property
    def kind(self) -> str:
        """'empty', 'cone' (homogeneous constraints: a cone rooted at the origin) or 'polytope'."""
        if self.empty:
            return "empty"
        return "cone" if self.homogeneous else "polytope"

    @property
    def dim(self) -> int:
        """Dimension of the set (-1 when empty): k minus the rank of the rows that hold with equality throughout."""
        feasible, implicit, _ = self._analysis
        if not feasible:
            return -1
        An = self._rows[0]
        return self.basis.shape[1] - rank(An[implicit])

    @property
    def point(self) -> np.ndarray | None:
        """A twist in the relative interior of the set (None when empty)."""
        x = self._analysis[2]
        return None if x is None else self.basis @ x + 0.0

    def coordinates(self, V) -> np.ndarray:
        """The coordinates x of a twist V = S x of the subspace (least squares)."""
        V = as_vector(V, "V", sizes=(self.n,))
        return np.linalg.lstsq(self.basis, V, rcond=None)[0] + 0.0

    def contains(self, V) -> bool:
        """True when the twist V lies in the subspace and satisfies every constraint."""
        V = as_vector(V, "V", sizes=(self.n,))
        x = np.linalg.lstsq(self.basis, V, rcond=None)[0]
        scale = max(1.0, float(np.linalg.norm(V)))
        if np.linalg.norm(self.basis @ x - V) > tolerances.ZERO * scale:
            return False
        norms = np.maximum(np.linalg.norm(self.A, axis=1), tolerances.ZERO)
        margin = (self.A @ V - self.b) / norms  # signed distance to each constraint hyperplane
        return bool(np.all(margin >= -tolerances.ZERO * max(scale, self._scale)))

    # ---- vertices, extreme rays, lineality
    @cached_property
    def _vrep(self):
        k = self.basis.shape[1]
        if self.empty:
            return np.zeros((0, k)), np.zeros((0, k)), np.zeros((k, 0))
        An, bn, _ = self._rows
        Q, L = row_and_null_space(An, k)  # row space (pointed part) and lineality space
        r = Q.shape[1]
        M = An @ Q
        m = M.shape[0]
        if comb(m, r) + (comb(m, r - 1) if r else 0) > _MAX_SUBSETS:
            raise ValueError(f"too many constraint subsets to enumerate ({m} constraints in dimension {r})")
        tol = tolerances.ZERO * self._scale
        verts = [np.zeros(0)] if r == 0 else []  # no pointed part: the set is its lineality space
        for I in combinations(range(m), r) if r else ():
            sub = M[list(I)]
            sv = np.linalg.svd(sub, compute_uv=False)
            if sv[-1] <= tolerances.RANK:
                continue
            y = np.linalg.solve(sub, bn[list(I)])
            if np.all(M @ y - bn >= -tol * max(1.0, float(np.abs(y).max()))):
                if not any(np.linalg.norm(y - w) <= tol * max(1.0, float(np.linalg.norm(y))) for w in verts):
                    verts.append(y)
        rays = []
        if r >= 1:
            for J in combinations(range(m), r - 1):
                if r == 1:
                    u = np.ones(1)
                else:
                    sub = M[list(J)]
                    _, sv, Wt = np.linalg.svd(sub)
                    if sv[-1] <= tolerances.RANK:
                        continue
                    u = Wt[-1]
                for cand in (u, -u):
                    new = not any(np.linalg.norm(cand - w) <= tolerances.RANK for w in rays)
                    if new and np.all(M @ cand >= -tolerances.ZERO):
                        rays.append(cand)
        X = np.array([Q @ y for y in verts]).reshape(-1, k)
        D = np.array([Q @ u for u in rays]).reshape(-1, k)
        return X, D, L

    @property
    def vertices(self) -> np.ndarray:
        """The vertices as rows, in full twist coordinates (for a cone: the apex 0)."""
        return self._vrep[0] @ self.basis.T + 0.0

    @property
    def rays(self) -> np.ndarray:
        """The extreme rays of the recession cone as unit rows, in full twist coordinates."""
        D = self._vrep[1] @ self.basis.T
        if D.shape[0]:
            D = D / np.linalg.norm(D, axis=1, keepdims=True)
        return D + 0.0

    @property
    def lineality(self) -> np.ndarray:
        """Orthonormal rows spanning the lineality space: twists V with A V = 0 (free both ways)."""
        L = self.basis @ self._vrep[2]
        if L.shape[1] == 0:
            return np.zeros((0, self.n))
        U, s, _ = np.linalg.svd(L, full_matrices=False)
        return U[:, s > tolerances.RANK].T + 0.0

    @property
    def bounded(self) -> bool:
        """True when the set is bounded (no extreme rays and no lineality); the empty set counts as bounded."""
        return self.empty or (self._vrep[1].shape[0] == 0 and self._vrep[2].shape[1] == 0)

    def __repr__(self) -> str:
        return f"FeasibleTwists(kind={self.kind!r}, dim={self.dim}, constraints={self.A.shape[0]}, n={self.n})"


def feasible_twists(points, normals, other_twists=None, *, subspace=None) -> FeasibleTwists:
    """The feasible twist set V = {V : F_i^T (V - V_j(i)) >= 0 for all contacts i} of one body.

    Parameters
    ----------
    points, normals : array_like, shape (j, 2) or (j, 3)
        Contact points and normals into the body.
    other_twists : array_like, shape (j, 3) or (j, 6), optional
        Twist of the other body at each contact (default: all stationary, giving a cone).
    subspace : str or array_like, optional
        Restrict the body's twist to a subspace (see :func:`subspace_basis`), e.g.
        ``'translation'``.

    Returns
    -------
    FeasibleTwists
        With ``kind`` ('empty', 'cone' or 'polytope'), ``dim``, ``vertices``, ``rays``,
        ``lineality``, ``contains(V)`` and ``point`` (an interior twist).

    Raises
    ------
    ValueError
        On bad points, normals, other twists or subspace.

    Examples
    --------
    Example 12.3(c) in our geometry (scenes.kinematics.example_12_3): two stationary
    fingers and one retreating with V_3 = (0, 1, -1) close a triangle of translations.

    >>> s = np.sqrt(3) / 2
    >>> P = [[-0.75, s / 2], [0.75, s / 2], [0, -s]]
    >>> N = [[s, -0.5], [-s, -0.5], [0, 1]]
    >>> W = [[0, 0, 0], [0, 0, 0], [0, 1, -1]]
    >>> T = feasible_twists(P, N, W, subspace="translation")
    >>> T.kind, T.dim, T.bounded
    ('polytope', 2, True)
    >>> np.round(T.vertices, 4)
    array([[ 0.    ,  0.    ,  0.    ],
           [ 0.    , -0.5774, -1.    ],
           [ 0.    ,  0.5774, -1.    ]])
    """
    F = contact_wrenches(points, normals)
    n, j = F.shape
    S = np.eye(n) if subspace is None else subspace_basis(subspace, _space_of(n))
    if other_twists is None:
        b = np.zeros(j)
    else:
        W = as_twist_rows(other_twists, "other_twists", j, n)
        b = np.einsum("ij,ji->i", W, F)
    return FeasibleTwists(F.T, b + 0.0, S)


def twist_cone(F, *, subspace=None) -> FeasibleTwists:
    """The cone of twists {V : F^T V >= 0} allowed by stationary contacts with wrenches F.

    Parameters
    ----------
    F : array_like, shape (n, j)
        Contact wrenches as columns (n = 3 planar, 6 spatial); they need not be unit.
    subspace : str or array_like, optional
        As in :func:`feasible_twists`.

    Returns
    -------
    FeasibleTwists

    Raises
    ------
    ValueError
        If ``F`` is not a finite matrix with 3 or 6 rows, or ``subspace`` is bad.

    Examples
    --------
    Example 12.4 (read as we explain in ``scenes.kinematics.example_12_4``):
    F1 = (-2, 0, 1), F2 = (1, -1, 0), F3 = (1, 1, 0) give v_y - 2 omega_z >= 0,
    -v_x + omega_z >= 0 and v_x + omega_z >= 0: a pointed cone with three edges.

    >>> C = twist_cone(np.array([[-2, 0, 1], [1, -1, 0], [1, 1, 0]]).T)
    >>> C.kind, C.dim, len(C.rays), C.lineality.shape[0]
    ('cone', 3, 3, 0)
    >>> np.round(2 * C.rays / C.rays[:, 2:], 6)     # the edges where they cross v_y = 2
    array([[ 1.,  1.,  2.],
           [ 1., -1.,  2.],
           [ 0.,  0.,  2.]])
    """
    F = as_wrench_matrix(F)
    n = F.shape[0]
    S = np.eye(n) if subspace is None else subspace_basis(subspace, _space_of(n))
    return FeasibleTwists(F.T + 0.0, np.zeros(F.shape[1]), S)


# --------------------------------------------------------------------------- assemblies


def assembly_twists(num_bodies, contacts) -> FeasibleTwists:
    """The feasible composite twists (V_1, ..., V_m) of an assembly of bodies in contact (12.13).

    Each contact (i, j, p, n) between body i and body j, with n pointing into body i,
    requires F^T (V_i - V_j) >= 0, F = ([p] n, n). Body 0 is the stationary ground; a fifth
    entry gives instead the twist of a motion-controlled partner (j = 0 only).

    Parameters
    ----------
    num_bodies : int
        Number m of movable bodies, numbered 1..m.
    contacts : sequence of tuples
        ``(i, j, point, normal)`` or ``(i, j, point, normal, twist_j)``.

    Returns
    -------
    FeasibleTwists
        On the composite twist space of dimension 3m (planar) or 6m (spatial).

    Raises
    ------
    ValueError
        On body numbers out of range, a body touching itself, mixed planar and spatial
        contacts, a partner twist for j >= 1, or bad points and normals.

    Examples
    --------
    Two unit squares stacked on the ground: the lower one's bottom corners touch the
    ground, the upper one's bottom corners rest on the lower one's top.

    >>> contacts = [(1, 0, (0, 0), (0, 1)), (1, 0, (1, 0), (0, 1)),
    ...             (2, 1, (0, 1), (0, 1)), (2, 1, (1, 1), (0, 1))]
    >>> T = assembly_twists(2, contacts)
    >>> T.kind, T.dim, T.n
    ('cone', 6, 6)
    """
    d, P, N, Gs, ws = parse_assembly(num_bodies, contacts)
    A = np.array([contact_wrench(p, n) @ G for p, n, G in zip(P, N, Gs)])
    b = np.array([contact_wrench(p, n) @ w for p, n, w in zip(P, N, ws)])
    return FeasibleTwists(A + 0.0, b + 0.0, np.eye(A.shape[1]))
