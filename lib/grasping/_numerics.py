"""Shared numerics: the library's HiGHS linear program, ranks, null spaces, unit columns, least contact forces."""

from __future__ import annotations

import numpy as np
from scipy.optimize import linprog

from . import tolerances

__all__ = [
    "solve_lp",
    "rank",
    "row_and_null_space",
    "null_basis",
    "unit_columns",
    "least_force_terms",
    "contact_forces",
    "format_vector",
    "bisect_switch",
]


def solve_lp(c, A_ub=None, b_ub=None, A_eq=None, b_eq=None, bounds=None, *, check: bool = False):
    """scipy's ``linprog`` with HiGHS and the library's feasibility tolerance; the scipy result.

    Missing ``bounds`` mean linprog's default x >= 0. With ``check`` a result that is neither
    solved (status 0) nor infeasible (status 2) raises RuntimeError instead of being returned.
    """
    res = linprog(
        c, A_ub=A_ub, b_ub=b_ub, A_eq=A_eq, b_eq=b_eq, bounds=bounds, method="highs",
        options={"primal_feasibility_tolerance": tolerances.LP_FEASIBILITY},
    )
    if check and res.status not in (0, 2):
        raise RuntimeError(f"the linear program failed: {res.message}")
    return res


def _rank_of(s: np.ndarray) -> int:
    """Singular values above the rank tolerance (relative to the largest, at least 1)."""
    if s.size == 0:
        return 0
    return int(np.count_nonzero(s > tolerances.RANK * max(1.0, float(s[0]))))


def rank(M: np.ndarray) -> int:
    """The numerical rank of M (0 for an empty matrix)."""
    if M.size == 0:
        return 0
    return _rank_of(np.linalg.svd(M, compute_uv=False))


def row_and_null_space(M: np.ndarray, width: int) -> tuple[np.ndarray, np.ndarray]:
    """Orthonormal columns spanning the row space and the null space of M (M has ``width`` columns)."""
    if M.shape[0] == 0:
        return np.zeros((width, 0)), np.eye(width)
    _, s, Vt = np.linalg.svd(M)
    r = _rank_of(s)
    return Vt[:r].T.copy(), Vt[r:].T.copy()


def null_basis(M: np.ndarray, width: int) -> np.ndarray:
    """Orthonormal columns spanning the null space of M (M has ``width`` columns)."""
    return row_and_null_space(M, width)[1]


def unit_columns(F: np.ndarray) -> np.ndarray:
    """The non-zero columns of F scaled to unit length (zero columns dropped)."""
    norms = np.linalg.norm(F, axis=0)
    keep = norms > tolerances.ZERO
    return F[:, keep] / norms[keep]


def least_force_terms(edge_forces, normals, owner):
    """Linear-program pieces for the least contact forces: minimise sum_c (N_c + |T_c|).

    ``edge_forces`` are the generators' forces (rows), ``normals`` each generator's contact
    normal, ``owner`` its contact. N_c and T_c are the normal and tangential parts of contact
    c's force; |T_c| becomes one auxiliary variable u_c >= +-T_c per contact with two generators.
    Returns the cost on the weights k, and the rows (over k, and over u) of T_c - u_c <= 0 and
    -T_c - u_c <= 0.
    """
    edge_forces = np.asarray(edge_forces, dtype=float).reshape(-1, 2)
    normals = np.asarray(normals, dtype=float).reshape(-1, 2)
    normal_part = np.einsum("ij,ij->i", edge_forces, normals)
    tangent_part = edge_forces[:, 1] * normals[:, 0] - edge_forces[:, 0] * normals[:, 1]
    cost = normal_part.copy()
    pairs = [c for c in dict.fromkeys(owner.tolist()) if np.count_nonzero(owner == c) > 1]
    single = np.array([np.count_nonzero(owner == c) == 1 for c in owner.tolist()], dtype=bool)
    cost[single] += np.abs(tangent_part[single])
    rows_k = np.zeros((2 * len(pairs), owner.size))
    rows_u = np.zeros((2 * len(pairs), len(pairs)))
    for q, c in enumerate(pairs):
        sel = owner == c
        rows_k[2 * q, sel] = tangent_part[sel]
        rows_k[2 * q + 1, sel] = -tangent_part[sel]
        rows_u[2 * q:2 * q + 2, q] = -1.0
    return cost, rows_k, rows_u


def contact_forces(k: np.ndarray, edge_forces: np.ndarray, owner: np.ndarray, count: int) -> np.ndarray:
    """The force at each of ``count`` contacts: sum of k_e times edge force e over the edges it owns."""
    forces = np.zeros((count, 2))
    for col, c in enumerate(owner):
        forces[c] += k[col] * edge_forces[col]
    return forces + 0.0


def format_vector(v) -> str:
    """A vector for a result's reason text: '(1, -0.5, 0)', three significant digits, round-off shown as 0."""
    return "(" + ", ".join(f"{x:.3g}" for x in np.where(np.abs(v) < 5e-10, 0.0, v)) + ")"


def bisect_switch(holds, lo: float, hi: float, width: float) -> tuple[float, float]:
    """Narrow [lo, hi] around where a yes/no property switches, to at most ``width``.

    ``holds`` is taken as false at ``lo`` and true at ``hi`` (not evaluated there); the
    returned bracket keeps that: false at its low end, true at its high end.
    """
    while hi - lo > width:
        mid = 0.5 * (lo + hi)
        if holds(mid):
            hi = mid
        else:
            lo = mid
    return lo, hi
