"""Answers of Exercise 12.15: a 4 x 4 square held by five frictionless contacts (Figure 12.30).

Also holds the two scans the other exercise modules share: :func:`scan_intervals` (where along
a line a yes/no property holds) and :func:`first_true` (the threshold of a property that,
once true, stays true).
"""

from __future__ import annotations

import numpy as np

import grasping as g
from grasping import scenes, tolerances
from grasping._numerics import bisect_switch

from ._base import Question

_ID = "ex12_15_square_five_contacts"

#: The sides of the square [0, 4] x [0, 4]: a point at parameter t in (0, 4) and the inward normal.
SIDES = {
    "bottom": (lambda t: (t, 0.0), (0.0, 1.0)),
    "right": (lambda t: (4.0, t), (-1.0, 0.0)),
    "top": (lambda t: (t, 4.0), (0.0, -1.0)),
    "left": (lambda t: (0.0, t), (1.0, 0.0)),
}


def first_true(holds, lo: float, hi: float) -> float:
    """The threshold t* in [lo, hi] of a property false below it and true above it, by bisection.

    ``holds(lo)`` must be false and ``holds(hi)`` true; the bracket is narrowed to
    ``tolerances.ZERO`` times its width (the property's own value at t* is not decided).
    """
    if holds(lo) or not holds(hi):
        raise ValueError(f"the property must be false at {lo:g} and true at {hi:g}")
    lo, hi = bisect_switch(holds, lo, hi, tolerances.ZERO * (hi - lo))
    return 0.5 * (lo + hi)


def scan_intervals(holds, lo: float, hi: float, samples: int = 80) -> list:
    """The intervals of (lo, hi) on which ``holds`` is true: a grid scan, then bisection at each change.

    The grid takes the midpoints of ``samples`` equal cells (never lo or hi themselves, so an
    open domain is fine); an interval reaching the first or last midpoint runs to lo or hi.
    Intervals narrower than a cell can be missed, which the exercises' answers never are.
    """
    t = lo + (hi - lo) * (np.arange(samples) + 0.5) / samples
    ok = [bool(holds(x)) for x in t]
    out, start = [], None
    for i, flag in enumerate(ok):
        if flag and start is None:
            start = lo if i == 0 else first_true(holds, t[i - 1], t[i])
        if start is not None and (i == samples - 1 or not ok[i + 1]):
            end = hi if i == samples - 1 else first_true(lambda x: not holds(x), t[i], t[i + 1])
            out.append((float(start), float(end)))
            start = None
    return out


def _closure() -> bool:
    s = scenes.square_five_contacts()
    return bool(g.force_closure(s.points, s.normals, s.mu))


def _free_region():
    return g.cor_region(scenes.square_five_contacts().wrenches())


def _free_cor_ends() -> np.ndarray:
    region = _free_region()
    if region.plus.empty == region.minus.empty or region.translations:
        raise RuntimeError("expected CoRs of one sign only")  # the exercise's scene never gets here
    piece = region.plus if not region.plus.empty else region.minus
    if piece.dim != 1:
        raise RuntimeError("expected a segment of CoRs")
    ends = np.asarray(piece.vertices, dtype=float)
    return ends[np.lexsort((ends[:, 0], ends[:, 1]))]  # lower end first


def _free_cor_sign() -> str:
    region = _free_region()
    return "+" if not region.plus.empty else "-"


def _sixth_contact_interval(side: str) -> tuple:
    s = scenes.square_five_contacts()
    at, normal = SIDES[side]

    def closes(t):
        P = np.vstack([s.points, at(t)])
        N = np.vstack([s.normals, normal])
        return bool(g.force_closure(P, N, 0.0))

    found = scan_intervals(closes, 0.0, 4.0)
    if len(found) != 1:
        raise RuntimeError(f"expected one interval on the {side} side, found {found}")
    return found[0]


_HINT_SIDE = ("the sixth contact must stop every motion still allowed; test a point of the side against "
              "the rotations at the two ends of the segment of free CoRs")

QUESTIONS: dict[str, Question] = {
    f"{_ID}.closure": Question(
        "bool", _closure,
        "frictionless contacts are in force closure exactly when they are in form closure: look for a "
        "twist V with F^T V >= 0",
    ),
    f"{_ID}.free_cor_ends": Question(
        "vector", _free_cor_ends,
        "contacts 1 and 5 push against each other along one line, so every free CoR lies on it; the other "
        "three contacts cut that line down to a segment",
        tolerance=1e-6,
    ),
    f"{_ID}.free_cor_sign": Question(
        "str", _free_cor_sign,
        "turn the square a little about a point of the segment and see which contacts it would push into",
    ),
    **{
        f"{_ID}.sixth_{side}": Question("interval", lambda side=side: _sixth_contact_interval(side), _HINT_SIDE,
                                        tolerance=1e-4)
        for side in SIDES
    },
}
