"""Centers of rotation (CoRs) of planar twists, CoR regions of twist cones, and their contact-mode cells."""

from __future__ import annotations

from dataclasses import dataclass
from itertools import combinations

import numpy as np

from . import tolerances
from ._geometry import check_window, clip_half_planes, clip_line, cross2
from ._numerics import rank, unit_columns
from ._validate import as_point_rows, as_points_normals, as_vector, as_wrench_matrix
from .contact import contact_wrenches
from .labels import contact_mode

__all__ = [
    "CoR",
    "twist_to_cor",
    "cor_to_twist",
    "twist_from_point_velocities",
    "HalfPlaneRegion",
    "LinearSet",
    "CoRRegion",
    "cor_region",
    "cor_region_of_twists",
    "twist_cone_constraints",
    "cor_contact_mode",
    "ModeCell",
    "cor_mode_cells",
    "arc_directions",
]

_TWO_PI = 2.0 * np.pi
_SIGNS = ("+", "-", "0")


# --- a single CoR ---------------------------------------------------------------------------------

@dataclass(frozen=True)
class CoR:
    """A center of rotation: a finite point with a sign, or a point at infinity (a translation).

    Attributes
    ----------
    point : tuple (x, y) or None
        The fixed point of the motion; None for a translation.
    direction : tuple (dx, dy) or None
        For a translation (``sign == '0'``), the unit direction of motion; otherwise None.
    sign : {'+', '-', '0'}
        '+' counterclockwise (omega_z > 0), '-' clockwise, '0' translation.

    Examples
    --------
    >>> twist_to_cor([2.0, 2.0, -4.0])
    CoR(point=(2.0, 1.0), direction=None, sign='+')
    >>> twist_to_cor([0.0, 3.0, 4.0])                  # a translation: the CoR is at infinity
    CoR(point=None, direction=(0.6, 0.8), sign='0')
    """

    point: tuple | None = None
    direction: tuple | None = None
    sign: str = "+"

    def __post_init__(self):
        if self.sign not in _SIGNS:
            raise ValueError(f"sign must be '+', '-' or '0', got {self.sign!r}")
        if self.sign == "0":
            if self.point is not None or self.direction is None:
                raise ValueError("a translation CoR (sign '0') needs a direction and no point")
            d = as_vector(self.direction, "direction", sizes=(2,))
            norm = float(np.hypot(*d))
            if norm <= tolerances.ZERO:
                raise ValueError(f"direction must be non-zero, got {tuple(d)}")
            object.__setattr__(self, "direction", (float(d[0] / norm), float(d[1] / norm)))
        else:
            if self.point is None or self.direction is not None:
                raise ValueError(f"a rotation CoR (sign {self.sign!r}) needs a point and no direction")
            p = as_vector(self.point, "point", sizes=(2,))
            object.__setattr__(self, "point", (float(p[0]) + 0.0, float(p[1]) + 0.0))

    @property
    def at_infinity(self) -> bool:
        """True for a translation (a CoR at infinity)."""
        return self.sign == "0"


def twist_to_cor(twist) -> CoR:
    """The CoR of a planar twist V = (omega_z, v_x, v_y).

    A rotation (omega_z != 0) has its CoR at (-v_y / omega_z, v_x / omega_z), signed by the
    direction of rotation; a translation (omega_z = 0) has its CoR at infinity, recorded by
    the unit direction of motion (v_x, v_y) / |v|. omega_z counts as zero when
    |omega_z| <= ``tolerances.ZERO`` * |V| (such a CoR would be farther than 1e9 twist lengths).

    Parameters
    ----------
    twist : array_like, shape (3,)

    Returns
    -------
    CoR

    Raises
    ------
    ValueError
        If the twist is not a finite 3-vector, or is zero (the zero twist has no CoR).

    Examples
    --------
    >>> twist_to_cor([2, 2, -4])
    CoR(point=(2.0, 1.0), direction=None, sign='+')
    >>> twist_to_cor([-1, 0, 3]).point
    (3.0, 0.0)
    >>> twist_to_cor([0, 3, 4])
    CoR(point=None, direction=(0.6, 0.8), sign='0')
    """
    V = as_vector(twist, "twist", sizes=(3,))
    scale = float(np.linalg.norm(V))
    if scale <= tolerances.ZERO:
        raise ValueError("twist must be non-zero: the zero twist (no motion) has no CoR")
    w, vx, vy = V
    if abs(w) <= tolerances.ZERO * scale:
        return CoR(direction=(vx, vy), sign="0")
    return CoR(point=(-vy / w, vx / w), sign="+" if w > 0 else "-")


def cor_to_twist(cor: CoR) -> np.ndarray:
    """A twist with the given CoR: |omega_z| = 1 for a rotation, |v| = 1 for a translation.

    Parameters
    ----------
    cor : CoR

    Returns
    -------
    ndarray, shape (3,)
        (+-1, +-y, -+x) for a CoR at (x, y) with sign +-; (0, d_x, d_y) for a translation.

    Examples
    --------
    >>> cor_to_twist(CoR((2, 1), sign='+'))
    array([ 1.,  1., -2.])
    >>> cor_to_twist(CoR((2, 1), sign='-'))
    array([-1., -1.,  2.])
    >>> cor_to_twist(CoR(direction=(0, 2), sign='0'))
    array([0., 0., 1.])
    """
    if not isinstance(cor, CoR):
        raise ValueError(f"cor must be a CoR, got {type(cor).__name__}")
    if cor.sign == "0":
        return np.array([0.0, *cor.direction]) + 0.0
    s = 1.0 if cor.sign == "+" else -1.0
    x, y = cor.point
    return s * np.array([1.0, y, -x]) + 0.0


def twist_from_point_velocities(points, velocities) -> np.ndarray:
    """The planar twist of a rigid body from the velocities of two of its points (Figure 12.7).

    The CoR lies where the lines through the points, normal to their velocities, meet.

    Parameters
    ----------
    points : array_like, shape (2, 2)
        Two distinct points of the body.
    velocities : array_like, shape (2, 2)
        Their velocities; rigidity requires (v_2 - v_1) . (p_2 - p_1) = 0.

    Returns
    -------
    ndarray, shape (3,)
        The twist (omega_z, v_x, v_y) in the space frame.

    Raises
    ------
    ValueError
        If the points coincide or the velocities are not those of a rigid body.

    Examples
    --------
    A body spinning counterclockwise at 1 rad/s about (1, 1):

    >>> V = twist_from_point_velocities([[2, 1], [1, 3]], [[0, 1], [-2, 0]])
    >>> V, twist_to_cor(V).point
    (array([ 1.,  1., -1.]), (1.0, 1.0))
    """
    P = as_point_rows(points, "points", dims=(2,))
    W = as_point_rows(velocities, "velocities", dims=(2,))
    if P.shape != (2, 2) or W.shape != (2, 2):
        raise ValueError(f"points and velocities must each hold two 2-vectors, got {P.shape} and {W.shape}")
    r = P[1] - P[0]
    dv = W[1] - W[0]
    rr = float(r @ r)
    if rr <= tolerances.ZERO:
        raise ValueError("points must be two distinct points")
    scale = max(1.0, float(np.abs(W).max())) * (1.0 + np.sqrt(rr))
    if abs(float(dv @ r)) > tolerances.ZERO * scale * np.sqrt(rr):
        raise ValueError(
            "velocities are not those of a rigid body: (v_2 - v_1) . (p_2 - p_1) must be 0, "
            f"got {float(dv @ r):.6g}"
        )
    w = float(dv @ np.array([-r[1], r[0]])) / rr
    v = W[0] - w * np.array([-P[0, 1], P[0, 0]])
    return np.array([w, v[0], v[1]]) + 0.0


# --- arcs of directions ---------------------------------------------------------------------------

def _unit_angles(angles) -> np.ndarray:
    a = np.asarray(angles, dtype=float)
    return np.stack([np.cos(a), np.sin(a)], axis=-1)


def _feasible_arcs(G: np.ndarray) -> tuple:
    """The directions d (as arcs of angles) with g . d >= 0 for every unit row g of G.

    Each row keeps a closed half-circle; their intersection is empty, one arc (possibly a
    single direction), two opposite directions, or (no rows) the full circle. Arcs are
    (start, end) in radians, counterclockwise, start in [0, 2 pi), end >= start.
    """
    if G.shape[0] == 0:
        return ((0.0, _TWO_PI),)
    phi = np.arctan2(G[:, 1], G[:, 0])
    cand = np.sort(np.concatenate([phi + np.pi / 2, phi - np.pi / 2]) % _TWO_PI)
    keep = np.concatenate([[True], np.diff(cand) > tolerances.ZERO])
    cand = cand[keep]
    if cand.size > 1 and cand[-1] - cand[0] > _TWO_PI - tolerances.ZERO:
        cand = cand[:-1]
    nxt = np.roll(cand, -1)
    nxt[-1] += _TWO_PI
    mids = 0.5 * (cand + nxt)
    tol = -tolerances.ZERO
    ok_pt = np.all(G @ _unit_angles(cand).T >= tol, axis=0)
    ok_gap = np.all(G @ _unit_angles(mids).T >= tol, axis=0)
    K = cand.size
    # atoms in circular order: point 0, gap 0, point 1, gap 1, ...
    ok = np.empty(2 * K, dtype=bool)
    ok[0::2], ok[1::2] = ok_pt, ok_gap
    if ok.all():
        return ((0.0, _TWO_PI),)
    starts = np.empty(2 * K)
    ends = np.empty(2 * K)
    starts[0::2], ends[0::2] = cand, cand
    starts[1::2], ends[1::2] = cand, nxt
    first = int(np.flatnonzero(~ok)[0])
    order = [(first + 1 + i) % (2 * K) for i in range(2 * K)]
    arcs, run = [], None
    for idx in order:
        wrap = _TWO_PI if idx < order[0] and order[0] != 0 else 0.0
        if ok[idx]:
            s, e = starts[idx] + wrap, ends[idx] + wrap
            run = [s, e] if run is None else [run[0], e]
        elif run is not None:
            arcs.append(run)
            run = None
    if run is not None:
        arcs.append(run)
    out = []
    for s, e in arcs:
        shift = np.floor(s / _TWO_PI) * _TWO_PI
        out.append((float(s - shift), float(e - shift)))
    return tuple(sorted(out))


def arc_directions(arcs, samples: int = 0) -> np.ndarray:
    """Unit directions along arcs of angles: the endpoints of each arc, or ``samples`` per arc.

    Parameters
    ----------
    arcs : sequence of (start, end)
        Angles in radians, counterclockwise (as in ``CoRRegion.translations``).
    samples : int, optional
        0 (default): both endpoints of every arc (one row for a single direction);
        otherwise that many evenly spaced directions per arc, endpoints included.

    Returns
    -------
    ndarray, shape (k, 2)

    Examples
    --------
    >>> np.round(arc_directions([(0.0, np.pi / 2)]), 12)
    array([[1., 0.],
           [0., 1.]])
    """
    rows = []
    for s, e in arcs:
        if samples:
            rows.extend(_unit_angles(np.linspace(s, e, int(samples))))
        elif e - s <= tolerances.ZERO:
            rows.append(_unit_angles(s))
        else:
            rows.extend(_unit_angles([s, e]))
    return np.array(rows, dtype=float).reshape(-1, 2) + 0.0


# --- half-plane regions ---------------------------------------------------------------------------

def _affine_dim(P: np.ndarray, scale: float) -> int:
    if P.shape[0] == 0:
        return -1
    if P.shape[0] == 1:
        return 0
    s = np.linalg.svd(P - P.mean(axis=0), compute_uv=False)
    return int(np.count_nonzero(s > tolerances.ZERO * max(1.0, scale)))


def _geometry(A: np.ndarray, b: np.ndarray, infeasible: bool):
    """Exact description of {q : A q <= b} (unit rows).

    Returns (empty, vertices, base points, recession arcs, dim, point): the region is the
    convex hull of its base points plus its recession directions (base points are the
    vertices, or for regions without corners the points of their boundary lines nearest
    the origin); the point lies in the relative interior.
    """
    none = np.zeros((0, 2))
    if infeasible:
        return True, none, none, (), -1, None
    m = A.shape[0]
    if m == 0:
        return False, none, np.zeros((1, 2)), ((0.0, _TWO_PI),), 2, np.zeros(2)
    I, J = np.triu_indices(m, 1)
    det = cross2(A[I], A[J]) if I.size else np.zeros(0)
    independent = np.abs(det) > tolerances.RANK
    if independent.any():
        I, J, det = I[independent], J[independent], det[independent]
        qx = (b[I] * A[J, 1] - b[J] * A[I, 1]) / det
        qy = (A[I, 0] * b[J] - A[J, 0] * b[I]) / det
        Q = np.stack([qx, qy], axis=1)
        slack = Q @ A.T - b
        size = 1.0 + np.hypot(qx, qy)
        ok = np.all(slack <= tolerances.ZERO * size[:, None], axis=1)
        if not ok.any():
            return True, none, none, (), -1, None
        Q, size = Q[ok], size[ok]
        order = np.lexsort((Q[:, 1], Q[:, 0]))
        Q, size = Q[order], size[order]
        verts = [Q[0]]
        for q, s in zip(Q[1:], size[1:]):
            if np.all(np.hypot(*(np.array(verts) - q).T) > tolerances.ZERO * s):
                verts.append(q)
        V = np.array(verts)
        if V.shape[0] > 2:  # counterclockwise around their centroid
            c = V.mean(axis=0)
            V = V[np.argsort(np.arctan2(V[:, 1] - c[1], V[:, 0] - c[0]))]
        rec = _feasible_arcs(-A)
        # dimension and a relative-interior point from vertices and recession directions
        dirs = arc_directions(rec)
        mids = [_unit_angles(0.5 * (s + e)) for s, e in rec if e - s > tolerances.ZERO]
        if mids:
            dirs = np.vstack([dirs, np.array(mids)])
        pts = np.vstack([V] + [V + d for d in dirs]) if dirs.size else V
        dim = _affine_dim(pts, 1.0 + float(np.abs(V).max()))
        return False, V, V, rec, dim, pts.mean(axis=0)
    # every row is parallel to A[0]: a strip, half-plane or line {lo <= a . q <= hi}
    a = A[0]
    s = A @ a
    hi = float(np.min(b[s > 0] / s[s > 0])) if np.any(s > 0) else np.inf
    lo = float(np.max(b[s < 0] / s[s < 0])) if np.any(s < 0) else -np.inf
    finite = [x for x in (lo, hi) if np.isfinite(x)]
    scale = 1.0 + max(abs(x) for x in finite)
    if lo > hi + tolerances.ZERO * scale:
        return True, none, none, (), -1, None
    base = np.array([x * a for x in finite]) + 0.0
    if len(finite) == 2:
        ang = float(np.arctan2(a[0], -a[1]) % _TWO_PI)  # the direction (-a_y, a_x) of the lines
        rec = tuple(sorted(((ang, ang), ((ang + np.pi) % _TWO_PI,) * 2)))
        dim = 2 if hi - lo > tolerances.ZERO * scale else 1
        if dim == 1:
            base = base[:1]
        return False, none, base, rec, dim, 0.5 * (lo + hi) * a
    rec = _feasible_arcs((-a if np.isfinite(hi) else a)[None, :])
    tau = hi - 1.0 if np.isfinite(hi) else lo + 1.0
    return False, none, base, rec, 2, tau * a


@dataclass(frozen=True, eq=False)
class HalfPlaneRegion:
    """A convex, possibly unbounded, possibly empty planar region {q : A q <= b}.

    Attributes
    ----------
    sign : str
        Which label the region carries ('+' or '-').
    A : ndarray, shape (m, 2)
        Unit outward normals of the bounding half-planes (exact description with ``b``).
    b : ndarray, shape (m,)
        Offsets: the region is every q with A q <= b.
    empty : bool
        True when no point satisfies every inequality.
    vertices : ndarray, shape (k, 2)
        Corners of the region (counterclockwise); none for strips, half-planes and lines.
    base_points : ndarray, shape (k, 2)
        Points whose convex hull, plus the recession directions, is the region: the corners,
        or for a region without corners the points of its boundary lines nearest the origin.
    recession : tuple of (start, end)
        Arcs of directions (radians) in which the region runs off to infinity; () if bounded.
    dim : int
        -1 empty, 0 a point, 1 a segment, ray or line, 2 an area.
    point : ndarray, shape (2,) or None
        A point in the relative interior of the region (None when empty).
    window : tuple (xmin, xmax, ymin, ymax)
        The box the ``polygon`` was clipped to.
    polygon : ndarray, shape (k, 2)
        The region clipped to ``window``: k >= 3 counterclockwise vertices of an area, 2 for a
        segment, 1 for a point, 0 when nothing of the region is inside the window.
    """

    sign: str
    A: np.ndarray
    b: np.ndarray
    empty: bool
    vertices: np.ndarray
    base_points: np.ndarray
    recession: tuple
    dim: int
    point: np.ndarray | None
    window: tuple
    polygon: np.ndarray

    @property
    def bounded(self) -> bool:
        """True for an empty or bounded region."""
        return not self.recession

    def contains(self, point) -> bool:
        """Whether ``point`` lies in the region (boundary included, within the library tolerance)."""
        q = as_vector(point, "point", sizes=(2,))
        if self.empty:
            return False
        slack = self.A @ q - self.b
        return bool(np.all(slack <= tolerances.ZERO * (1.0 + float(np.hypot(*q)))))

    def clip(self, window) -> np.ndarray:
        """The region clipped to another window (see ``polygon``)."""
        if self.empty:
            return np.zeros((0, 2))
        return clip_half_planes(self.A, self.b, check_window(window))


@dataclass(frozen=True)
class LinearSet:
    """The points where every wrench line passes: nothing, one point, one line, or the whole plane.

    Attributes
    ----------
    kind : {'empty', 'point', 'line', 'plane'}
    point : ndarray, shape (2,) or None
        The point, or a point of the line.
    direction : ndarray, shape (2,) or None
        Unit direction of the line.
    """

    kind: str
    point: np.ndarray | None = None
    direction: np.ndarray | None = None

    def contains(self, point) -> bool:
        """Whether ``point`` belongs to the set (within the library tolerance)."""
        q = as_vector(point, "point", sizes=(2,))
        tol = tolerances.ZERO * (1.0 + float(np.hypot(*q)))
        if self.kind == "plane":
            return True
        if self.kind == "empty":
            return False
        r = q - self.point
        if self.kind == "point":
            return bool(np.hypot(*r) <= tol)
        return bool(abs(float(cross2(self.direction, r))) <= tol)

    def clip(self, window) -> np.ndarray:
        """The set inside a window: (2, 2) segment ends for a line, (1, 2) for a point, (4, 2) box for the plane."""
        x0, x1, y0, y1 = check_window(window)
        if self.kind == "empty":
            return np.zeros((0, 2))
        if self.kind == "plane":
            return np.array([(x0, y0), (x1, y0), (x1, y1), (x0, y1)], dtype=float)
        if self.kind == "point":
            px, py = self.point
            inside = x0 <= px <= x1 and y0 <= py <= y1
            return self.point[None, :].copy() if inside else np.zeros((0, 2))
        return clip_line(self.point, self.direction, -np.inf, np.inf, (x0, x1, y0, y1))


def _linear_set(A: np.ndarray, b: np.ndarray, moments_ok: bool) -> LinearSet:
    """The points on every line a_k . q = b_k."""
    if not moments_ok:
        return LinearSet("empty")
    m = A.shape[0]
    if m == 0:
        return LinearSet("plane")
    det = np.abs(cross2(A[:, None, :], A[None, :, :]))
    q, *_ = np.linalg.lstsq(A, b, rcond=None)
    tol = tolerances.ZERO * (1.0 + float(np.hypot(*q)))
    if not np.all(np.abs(A @ q - b) <= tol):
        return LinearSet("empty")
    if det.max() > tolerances.RANK:
        return LinearSet("point", point=q + 0.0)
    a = A[0]
    return LinearSet("line", point=(float(a @ q) * a) + 0.0, direction=np.array([-a[1], a[0]]) + 0.0)


# --- the CoR region of a twist cone ---------------------------------------------------------------

def _split_columns(F: np.ndarray):
    """Unit half-plane rows from the columns of F: (A, b, forces, moments of the pure moments)."""
    F = unit_columns(F)
    fnorm = np.hypot(F[1], F[2])
    force = fnorm > tolerances.ZERO
    Ff = F[:, force] / fnorm[force]
    # '+' constraint m + f_x y - f_y x >= 0, written as a . q <= b
    A = np.stack([Ff[2], -Ff[1]], axis=1)
    b = Ff[0].copy()
    return A, b, Ff[1:].T.copy(), F[0, ~force]


def _region(sign: str, A, b, geometry, window) -> HalfPlaneRegion:
    empty, V, base, rec, dim, point = geometry
    poly = np.zeros((0, 2)) if empty else clip_half_planes(A, b, window)
    return HalfPlaneRegion(sign, A, b, empty, V, base, rec, dim, point, window, poly)


def _default_window(F: np.ndarray, extra=()) -> tuple:
    """A box around the interesting points: the base points of the lines, vertices, given points."""
    pts = [np.asarray(p, dtype=float).reshape(-1, 2) for p in extra if p is not None and np.size(p)]
    A, b, _, _ = _split_columns(F)
    if A.shape[0]:
        pts.append(A * b[:, None])  # the point of each line nearest the origin
    P = np.vstack(pts) if pts else np.zeros((1, 2))
    P = P[np.all(np.abs(P) < 1e6, axis=1)]
    if P.shape[0] == 0:
        P = np.zeros((1, 2))
    lo, hi = P.min(axis=0), P.max(axis=0)
    c = 0.5 * (lo + hi)
    half = max(1.0, 0.5 * float((hi - lo).max())) * 1.5 + 0.5
    return (float(c[0] - half), float(c[0] + half), float(c[1] - half), float(c[1] + half))


def _sign_regions(F: np.ndarray, window, extra=()):
    """'+' and '-' regions, the both-sign set and the arcs of directions for the columns of F.

    The '+' region is {q : F_i^T (1, q_y, -q_x) >= 0 for all i}, the '-' region the same with
    <= 0, and the arcs hold the directions d with f_i . d >= 0 for all i.
    """
    A, b, forces, pure = _split_columns(F)
    tol = tolerances.ZERO
    plus_bad = bool(np.any(pure < -tol))
    minus_bad = bool(np.any(pure > tol))
    gplus = _geometry(A, b, plus_bad)
    gminus = _geometry(-A + 0.0, -b + 0.0, minus_bad)
    if window is None:
        window = _default_window(F, (gplus[1], gminus[1], *extra))
    else:
        window = check_window(window)
    plus = _region("+", A, b, gplus, window)
    minus = _region("-", -A + 0.0, -b + 0.0, gminus, window)
    both = _linear_set(A, b, not (plus_bad or minus_bad))
    arcs = _feasible_arcs(forces)
    return plus, minus, both, arcs, window


@dataclass(frozen=True, eq=False)
class CoRRegion:
    """The CoRs of the twist cone {V : F^T V >= 0}, for a body against stationary contacts.

    Attributes
    ----------
    F : ndarray, shape (3, j)
        The constraint wrenches (contact normal wrenches) as columns.
    plus : HalfPlaneRegion
        Feasible '+' CoRs: {(x, y) : F_i^T (1, y, -x) >= 0 for all i}.
    minus : HalfPlaneRegion
        Feasible '-' CoRs: {(x, y) : F_i^T (1, y, -x) <= 0 for all i}.
    both : LinearSet
        The '±' CoRs, feasible with either sign: points on every contact normal line.
    translations : tuple of (start, end)
        The arcs of feasible translation directions d (f_i . d >= 0 for all i), angles in
        radians: the CoRs at infinity ("the ring at infinity").
    window : tuple (xmin, xmax, ymin, ymax)
        The box the polygons ``plus.polygon`` and ``minus.polygon`` were clipped to.

    Examples
    --------
    Example 12.5: the '+' CoR (0, 0.5) is feasible, the '-' CoR there is not.

    >>> F = contact_wrenches([(0, 0), (2, 0), (1.25, 1.75)], [(0, 1), (0, 1), (-np.sqrt(0.5), -np.sqrt(0.5))])
    >>> R = cor_region(F)
    >>> R.contains(CoR((0.0, 0.5), None, "+")), R.contains(CoR((0.0, 0.5), None, "-"))
    (True, False)
    """

    F: np.ndarray
    plus: HalfPlaneRegion
    minus: HalfPlaneRegion
    both: LinearSet
    translations: tuple
    window: tuple

    @property
    def empty(self) -> bool:
        """True when no motion is feasible at all (first-order form closure)."""
        return self.plus.empty and self.minus.empty and not self.translations

    def contains(self, cor: CoR) -> bool:
        """Whether the motion with this CoR satisfies every constraint F_i^T V >= 0."""
        V = cor_to_twist(cor)
        return _twist_feasible(self.F, V)


def _twist_feasible(F: np.ndarray, V: np.ndarray) -> bool:
    U = unit_columns(F)
    return bool(np.all(U.T @ (V / np.linalg.norm(V)) >= -tolerances.ZERO))


def cor_region(F, window=None) -> CoRRegion:
    """The CoR region of the twists allowed by stationary contacts: {V : F_i^T V >= 0}.

    A '+' CoR at (x, y) is the twist (1, y, -x) (up to a positive scale), so it is feasible
    when F_i^T (1, y, -x) >= 0 for every constraint wrench F_i = (m_i, f_xi, f_yi), that is
    when every contact normal line passes counterclockwise about (x, y) or through it: the
    point lies to the left of (or on) every inward normal. A '-' CoR is the twist
    -(1, y, -x): it needs every F_i^T (1, y, -x) <= 0. A translation (0, d) needs n_i . d >= 0.
    Each region is convex and described exactly by half-planes; the polygons are clipped to
    ``window`` for drawing.

    Parameters
    ----------
    F : array_like, shape (3, j)
        Planar constraint wrenches as columns, e.g. ``contact_wrenches(points, normals)``.
    window : (xmin, xmax, ymin, ymax), optional
        The box to clip the polygons to; by default a box around the contact normal lines'
        nearest points to the origin and the regions' vertices.

    Returns
    -------
    CoRRegion

    Raises
    ------
    ValueError
        If ``F`` is not a finite 3 x j matrix or ``window`` is not a valid box.

    Examples
    --------
    Figure 12.11: one stationary contact at the origin with inward normal (0, 1). '+' CoRs lie
    to the left of the normal (x <= 0), '-' CoRs to the right, '±' on it; every translation
    with a nonnegative upward component is allowed.

    >>> from grasping.contact import contact_wrenches
    >>> r = cor_region(contact_wrenches([[0, 0]], [[0, 1]]), window=(-1, 1, -1, 1))
    >>> r.plus.polygon
    array([[-1., -1.],
           [ 0., -1.],
           [ 0.,  1.],
           [-1.,  1.]])
    >>> r.both.kind, r.both.direction
    ('line', array([0., 1.]))
    >>> np.degrees(r.translations)
    array([[  0., 180.]])
    """
    F = as_wrench_matrix(F)
    if F.shape[0] != 3:
        raise ValueError(f"F must hold planar wrenches (3 rows), got shape {F.shape}")
    plus, minus, both, arcs, window = _sign_regions(F, window)
    return CoRRegion(F + 0.0, plus, minus, both, arcs, window)


def twist_cone_constraints(twists) -> np.ndarray:
    """Constraint vectors G with pos(twists) = {V : G^T V >= 0} (the dual cone's generators).

    Parameters
    ----------
    twists : array_like, shape (3, k)
        Generators of a planar twist cone, as columns.

    Returns
    -------
    G : ndarray, shape (3, m)
        Unit columns; empty (m = 0) when the twists positively span all of R^3.

    Examples
    --------
    The cone of counterclockwise rotations about points of the segment from (0, 0) to (1, 0)
    (twists (1, 0, 0) and (1, 0, -1)) is cut out by four planes:

    >>> G = twist_cone_constraints([[1, 1], [0, 0], [0, -1]])
    >>> G.shape, bool(np.all(G.T @ [2, 0, -1] >= 0)), bool(np.all(G.T @ [1, 0, 1] >= 0))
    ((3, 4), True, False)
    """
    T = as_wrench_matrix(twists, "twists")
    if T.shape[0] != 3:
        raise ValueError(f"twists must be planar (3 rows), got shape {T.shape}")
    U = unit_columns(T)
    tol = tolerances.ZERO
    if U.shape[1] == 0:
        E = np.eye(3)
        return np.hstack([E, -E])
    r = rank(U)
    if r == 3:
        cand = [np.cross(U[:, i], U[:, j]) for i, j in combinations(range(U.shape[1]), 2)]
        cand = np.array(cand).reshape(-1, 3)
        cand = cand[np.linalg.norm(cand, axis=1) > tolerances.RANK]
        cand /= np.linalg.norm(cand, axis=1, keepdims=True)
        cand = np.vstack([cand, -cand])
        keep = np.all(cand @ U >= -tol, axis=1)
        return _unique_rows(cand[keep]).T.copy()
    # a lower-dimensional cone: equality constraints for the plane or line it spans
    _, _, vt = np.linalg.svd(U.T)
    basis, normal = vt[:r], vt[r:]
    G = [normal, -normal]
    W = U.T @ basis.T  # generators in coordinates of their span
    if r == 2:
        rot = np.stack([-W[:, 1], W[:, 0]], axis=1)
        cand = np.vstack([rot, -rot])
        cand /= np.linalg.norm(cand, axis=1, keepdims=True)
        keep = np.all(cand @ W.T >= -tol, axis=1)
        G.append(cand[keep] @ basis)
    elif np.all(W[:, 0] > 0) or np.all(W[:, 0] < 0):  # rank 1: a ray, unless both senses occur
        G.append(np.sign(W[0, 0]) * basis)
    return _unique_rows(np.vstack(G)).T.copy()


def _unique_rows(R: np.ndarray) -> np.ndarray:
    out = []
    for r in R:
        if all(np.linalg.norm(r - s) > 1e3 * tolerances.ZERO for s in out):
            out.append(r)
    return np.array(out, dtype=float).reshape(-1, 3)


def cor_region_of_twists(twists, window=None) -> CoRRegion:
    """The CoR region of the twist cone pos(twists) of nonnegative combinations (Figure 12.10).

    Parameters
    ----------
    twists : array_like, shape (3, k)
        Generating twists as columns (``cor_to_twist`` turns CoRs into twists).
    window : (xmin, xmax, ymin, ymax), optional
        Box for the clipped polygons.

    Returns
    -------
    CoRRegion
        Its ``F`` holds the constraint vectors of :func:`twist_cone_constraints`.

    Examples
    --------
    Figure 12.10(a): two '+' CoRs at (0, 0) and (2, 0) combine into the segment between them.

    >>> V = np.column_stack([cor_to_twist(CoR((0, 0))), cor_to_twist(CoR((2, 0)))])
    >>> r = cor_region_of_twists(V, window=(-3, 3, -3, 3))
    >>> r.plus.polygon + 0.0, r.minus.empty, r.translations
    (array([[0., 0.],
           [2., 0.]]), True, ())
    """
    G = twist_cone_constraints(twists)
    return cor_region(G, window=window)


# --- contact modes of CoRs ------------------------------------------------------------------------

def cor_contact_mode(cor: CoR, points, normals) -> str | None:
    """The contact mode of the motion with this CoR against stationary contacts.

    Parameters
    ----------
    cor : CoR
    points, normals : array_like, shape (j, 2)
        Contact points and inward normals.

    Returns
    -------
    str or None
        The labels of the contacts in order (see ``grasping.labels.contact_mode``); None when
        the motion penetrates a contact.

    Examples
    --------
    Figure 12.11: a contact at the origin, normal (0, 1). A '+' CoR left of the normal breaks
    the contact; on the normal above the contact, '+' slides right and '-' slides left.

    >>> cor_contact_mode(CoR((-1, 1), sign='+'), [[0, 0]], [[0, 1]])
    'B'
    >>> cor_contact_mode(CoR((0, 1), sign='+'), [[0, 0]], [[0, 1]])
    'Sr'
    >>> cor_contact_mode(CoR((0, 1), sign='-'), [[0, 0]], [[0, 1]])
    'Sl'
    >>> cor_contact_mode(CoR((1, 1), sign='+'), [[0, 0]], [[0, 1]]) is None
    True
    """
    P, N = as_points_normals(points, normals, dims=(2,))
    return contact_mode(cor_to_twist(cor), P, N)


@dataclass(frozen=True, eq=False)
class ModeCell:
    """A piece of the feasible CoR region on which the contact mode is constant.

    Attributes
    ----------
    sign : {'+', '-', '0'}
        Rotation sense; '0' for translations and for the zero twist.
    kind : {'area', 'edge', 'vertex', 'arc', 'direction', 'zero'}
        An open 2-D piece, an open piece of a contact normal line, a point, an open arc of
        translation directions, one translation direction, or the zero twist.
    mode : str
        The contact mode, e.g. 'SrBSr'.
    cor : CoR or None
        A CoR inside the cell (None for the zero twist).
    geometry : ndarray
        Window-clipped geometry: polygon (k, 2) for an area, (2, 2) segment ends for an edge,
        (1, 2) for a vertex (each (0, 2) when outside the window); angles (start, end) for an
        arc and (angle, angle) for a direction; empty for the zero twist.

    Examples
    --------
    Example 12.5: the cells that are single points, with their contact modes.

    >>> P, N = [(0, 0), (2, 0), (1.25, 1.75)], [(0, 1), (0, 1), (-np.sqrt(0.5), -np.sqrt(0.5))]
    >>> sorted((c.sign, c.mode) for c in cor_mode_cells(P, N) if c.kind == "vertex")
    [('+', 'RBB'), ('+', 'SrBSr'), ('-', 'BSlSr')]
    """

    sign: str
    kind: str
    mode: str
    cor: CoR | None
    geometry: np.ndarray


def _distinct_lines(P: np.ndarray, N: np.ndarray):
    """Group contacts by their normal line: list of (point, unit direction, contact indices)."""
    lines = []
    for i, (p, n) in enumerate(zip(P, N)):
        for line in lines:
            p0, u, members = line
            scale = 1.0 + float(np.hypot(*p)) + float(np.hypot(*p0))
            parallel = abs(float(cross2(u, n))) <= tolerances.RANK
            if parallel and abs(float(cross2(u, p - p0))) <= tolerances.ZERO * scale:
                members.append(i)
                break
        else:
            lines.append((p, n, [i]))
    return lines


def cor_mode_cells(points, normals, window=None, *, include_zero: bool = True) -> tuple:
    """Split the feasible CoRs of a body against stationary contacts into cells of constant mode.

    The feasible '+' (and '-') CoRs form a convex region bounded by contact normal lines. Its
    interior is one cell (every contact breaks); each contact normal line meets it in a segment,
    ray or line, cut at the contact point (where the sliding direction flips) into edge cells;
    line crossings and contact points are vertex cells. Translations give an arc cell and its
    end directions; the zero twist (every contact rolling) is the last cell.

    Parameters
    ----------
    points, normals : array_like, shape (j, 2)
        Contact points and inward normals of the stationary contacts.
    window : (xmin, xmax, ymin, ymax), optional
        Box the cell geometry is clipped to; cells outside it are still listed, with empty
        geometry.
    include_zero : bool, optional
        Append the zero-twist cell (default True).

    Returns
    -------
    tuple of ModeCell

    Examples
    --------
    One contact at the origin with normal (0, 1) (Figure 12.11):

    >>> cells = cor_mode_cells([[0, 0]], [[0, 1]], window=(-1, 1, -1, 1))
    >>> sorted({(c.sign, c.kind, c.mode) for c in cells})[:4]
    [('+', 'area', 'B'), ('+', 'edge', 'Sl'), ('+', 'edge', 'Sr'), ('+', 'vertex', 'R')]
    >>> [(c.kind, c.mode) for c in cells if c.sign == '0']    # translations: up, +x, -x; then none
    [('arc', 'B'), ('direction', 'Sr'), ('direction', 'Sl'), ('zero', 'R')]
    """
    P, N = as_points_normals(points, normals, dims=(2,))
    F = contact_wrenches(P, N)
    plus, minus, both, arcs, window = _sign_regions(F, window, extra=(P,))
    region = CoRRegion(F, plus, minus, both, arcs, window)
    lines = _distinct_lines(P, N)
    cells = []

    def mode_of(cor):
        return contact_mode(cor_to_twist(cor), P, N)

    def add(sign, kind, cor, geometry):
        mode = mode_of(cor)
        if mode is not None:  # a cell whose probe penetrates is a numerical sliver: skip it
            cells.append(ModeCell(sign, kind, mode, cor, geometry))

    for R in (region.plus, region.minus):
        if R.empty:
            continue
        s = R.sign
        if R.dim == 2:
            rep = R.polygon.mean(axis=0) if R.polygon.shape[0] >= 3 else R.point
            add(s, "area", CoR(tuple(rep), sign=s), R.polygon)
        verts = []
        for li, (p0, u, members) in enumerate(lines):
            # the line {p0 + t u} inside the region: lo <= t <= hi
            au = R.A @ u
            slack = R.b - R.A @ p0
            tol = tolerances.ZERO * (1.0 + float(np.hypot(*p0)))
            if np.any((np.abs(au) <= tolerances.ZERO) & (slack < -tol)):
                continue
            pos, neg = au > tolerances.ZERO, au < -tolerances.ZERO
            hi = float(np.min(slack[pos] / au[pos])) if pos.any() else np.inf
            lo = float(np.max(slack[neg] / au[neg])) if neg.any() else -np.inf
            if lo > hi + tol:
                continue
            breaks = [float((P[i] - p0) @ u) for i in members]
            for lj, (q0, w, _) in enumerate(lines):
                d = float(cross2(u, w))
                if lj != li and abs(d) > tolerances.RANK:
                    breaks.append(float(cross2(q0 - p0, w)) / d)
            ends = [t for t in (lo, hi) if np.isfinite(t)]
            cuts = sorted({round(t, 12) for t in breaks + ends if lo - tol <= t <= hi + tol})
            verts.extend(p0 + t * u for t in cuts)
            if hi - lo <= tol:
                continue
            knots = [lo] + [t for t in cuts if lo + tol < t < hi - tol] + [hi]
            for a, c in zip(knots[:-1], knots[1:]):
                if np.isfinite(a) and np.isfinite(c):
                    t = 0.5 * (a + c)
                elif np.isfinite(a):
                    t = a + 1.0
                elif np.isfinite(c):
                    t = c - 1.0
                else:
                    t = 0.0
                geometry = clip_line(p0, u, a, c, window)
                add(s, "edge", CoR(tuple(p0 + t * u), sign=s), geometry)
        seen = []
        for q in verts:
            if R.contains(q) and all(np.hypot(*(q - v)) > 1e3 * tolerances.ZERO * (1 + np.hypot(*q)) for v in seen):
                seen.append(q)
                x0, x1, y0, y1 = window
                inside = x0 <= q[0] <= x1 and y0 <= q[1] <= y1
                add(s, "vertex", CoR(tuple(q), sign=s), q[None, :] if inside else np.zeros((0, 2)))
    for start, end in region.translations:
        if end - start > tolerances.ZERO:
            mid = 0.5 * (start + end)
            add("0", "arc", CoR(direction=tuple(_unit_angles(mid)), sign="0"), np.array([start, end]))
            for ang in (start, end):
                add("0", "direction", CoR(direction=tuple(_unit_angles(ang)), sign="0"), np.array([ang, ang]))
        else:
            add("0", "direction", CoR(direction=tuple(_unit_angles(start)), sign="0"), np.array([start, start]))
    if include_zero:
        cells.append(ModeCell("0", "zero", contact_mode(np.zeros(3), P, N), None, np.zeros(0)))
    return tuple(cells)
