"""Input checks shared by every public function: each raises ValueError naming the argument."""

from __future__ import annotations

import numbers

import numpy as np

from . import tolerances

__all__ = [
    "as_float_array",
    "as_vector",
    "as_unit",
    "as_point_rows",
    "as_unit_rows",
    "as_nonempty_list",
    "as_point_normal",
    "as_points_normals",
    "as_twist_rows",
    "as_wrench_matrix",
    "as_scalar",
    "as_int",
    "as_per_item",
    "choice",
]


def _show(x) -> str:
    """A short rendering of a bad value for an error message."""
    try:
        a = np.asarray(x, dtype=float)
        if a.size <= 12:
            return np.array2string(a, separator=", ", precision=6, suppress_small=True)
    except (TypeError, ValueError):
        pass
    text = repr(x)
    return text if len(text) <= 80 else text[:77] + "..."


def as_float_array(x, name: str) -> np.ndarray:
    """``x`` as a float array, or ValueError if it is not numeric or holds NaN/inf."""
    if isinstance(x, (str, bytes)):
        raise ValueError(f"{name} must be numeric, got the string {x!r}")
    try:
        a = np.asarray(x, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be numeric, got {_show(x)}") from None
    if a.dtype == object:
        raise ValueError(f"{name} must be numeric, got {_show(x)}")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name} must be finite (no NaN or inf), got {_show(x)}")
    return a


def as_vector(x, name: str, sizes=(2, 3)) -> np.ndarray:
    """A 1-D float vector whose length is one of ``sizes``."""
    a = as_float_array(x, name)
    if a.ndim != 1 or a.shape[0] not in sizes:
        want = " or ".join(str(s) for s in sizes)
        raise ValueError(f"{name} must be a vector of length {want}, got shape {a.shape}: {_show(x)}")
    return a


def as_unit(x, name: str, sizes=(2, 3)) -> np.ndarray:
    """A non-zero vector, scaled to unit length."""
    a = as_vector(x, name, sizes)
    norm = float(np.linalg.norm(a))
    if norm <= tolerances.ZERO:
        raise ValueError(f"{name} must be non-zero, got {_show(x)}")
    return a / norm


def as_point_rows(x, name: str, dims=(2, 3), allow_empty: bool = False) -> np.ndarray:
    """A (k, d) float array of k points (or vectors) of dimension d in ``dims``."""
    a = as_float_array(x, name)
    if a.ndim == 1 and a.size in dims and not allow_empty:
        a = a[None, :]
    if a.ndim != 2 or a.shape[1] not in dims:
        if a.size == 0 and allow_empty:
            return np.zeros((0, dims[0]))
        want = " or ".join(str(d) for d in dims)
        raise ValueError(f"{name} must be a list of {want}-vectors (shape (k, {dims[0]})), got shape {a.shape}")
    if a.shape[0] == 0 and not allow_empty:
        raise ValueError(f"{name} must hold at least one vector, got none")
    return a


def as_nonempty_list(x, name: str, what: str) -> list:
    """``x`` as a list with at least one item; ``what`` says what an item is, for the message."""
    try:
        items = list(x)
    except TypeError:
        raise ValueError(f"{name} must be a list of {what}, got {type(x).__name__}") from None
    if not items:
        raise ValueError(f"{name} must hold at least one {what}, got none")
    return items


def as_unit_rows(x, name: str, dims=(2, 3), allow_empty: bool = False) -> np.ndarray:
    """Rows of non-zero vectors scaled to unit length; names the first zero row."""
    a = as_point_rows(x, name, dims, allow_empty)
    norms = np.linalg.norm(a, axis=1)
    bad = np.flatnonzero(norms <= tolerances.ZERO)
    if bad.size:
        i = int(bad[0])
        raise ValueError(f"{name}[{i}] must be non-zero, got {_show(a[i])}")
    return a / norms[:, None]


def as_point_normal(point, normal) -> tuple[np.ndarray, np.ndarray]:
    """A contact point and its unit normal, of one length (2 or 3)."""
    p = as_vector(point, "point")
    n = as_unit(normal, "normal")
    if p.shape != n.shape:
        raise ValueError(f"point and normal must have the same length, got {p.shape[0]} and {n.shape[0]}")
    return p, n


def as_points_normals(points, normals, dims=(2, 3)) -> tuple[np.ndarray, np.ndarray]:
    """Contact points (rows) and their unit normals (rows), of one shape (j, d) with d in ``dims``."""
    P = as_point_rows(points, "points", dims)
    N = as_unit_rows(normals, "normals", dims)
    if P.shape != N.shape:
        raise ValueError(f"points and normals must have the same shape, got {P.shape} and {N.shape}")
    return P, N


def as_twist_rows(x, name: str, count: int, n: int) -> np.ndarray:
    """``count`` twists of length n (3 planar, 6 spatial) as rows: one per contact."""
    W = as_point_rows(x, name, dims=(n,))
    if W.shape[0] != count:
        raise ValueError(f"{name} must have one twist per contact ({count}), got {W.shape[0]}")
    return W


def as_wrench_matrix(F, name: str = "F") -> np.ndarray:
    """An n x j matrix of j wrenches as columns, n = 3 (planar) or 6 (spatial)."""
    a = as_float_array(F, name)
    if a.ndim == 1 and a.shape[0] in (3, 6):
        a = a[:, None]
    if a.ndim != 2 or a.shape[0] not in (3, 6):
        hint = ""
        if a.ndim == 2 and a.shape[1] in (3, 6):
            hint = f"; columns are wrenches, so perhaps you meant the transpose ({name}.T)"
        raise ValueError(
            f"{name} must have 3 rows (planar wrenches) or 6 rows (spatial wrenches), "
            f"one column per wrench; got shape {a.shape}{hint}"
        )
    return a


def as_scalar(x, name: str, minimum: float | None = None, positive: bool = False) -> float:
    """A finite real number, optionally >= ``minimum`` or > 0."""
    if isinstance(x, bool) or not isinstance(x, (numbers.Real, np.floating, np.integer)):
        if not (isinstance(x, np.ndarray) and x.ndim == 0):
            raise ValueError(f"{name} must be a real number, got {_show(x)}")
    v = float(x)
    if not np.isfinite(v):
        raise ValueError(f"{name} must be finite, got {v}")
    if minimum is not None and v < minimum:
        raise ValueError(f"{name} must be >= {minimum:g}, got {v:g}")
    if positive and v <= 0:
        raise ValueError(f"{name} must be > 0, got {v:g}")
    return v


def as_int(x, name: str, minimum: int | None = None) -> int:
    """An integer (not a bool), optionally >= ``minimum``."""
    if isinstance(x, bool) or not isinstance(x, numbers.Integral) or (minimum is not None and x < minimum):
        want = "a positive integer" if minimum == 1 else ("an integer" if minimum is None else f"an integer >= {minimum}")
        raise ValueError(f"{name} must be {want}, got {x!r}")
    return int(x)


def as_per_item(x, name: str, count: int, minimum: float | None = None) -> np.ndarray:
    """A scalar broadcast to ``count`` items, or a sequence of exactly ``count`` numbers."""
    a = as_float_array(x, name)
    if a.ndim == 0:
        a = np.full(count, float(a))
    elif a.shape != (count,):
        raise ValueError(f"{name} must be one number or {count} numbers (one per contact), got shape {a.shape}")
    if minimum is not None and np.any(a < minimum):
        i = int(np.flatnonzero(a < minimum)[0])
        raise ValueError(f"{name} must be >= {minimum:g}, got {a[i]:g} at index {i}")
    return a


def choice(x, name: str, options) -> str:
    """One of a fixed set of option strings."""
    if x not in options:
        raise ValueError(f"{name} must be one of {', '.join(repr(o) for o in options)}; got {x!r}")
    return x
