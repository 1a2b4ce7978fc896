"""Checks of the simulation and assembly programs: Exercises 12.29-12.31 (the meter-stick trick,
an assembly standing in gravity, an assembly riding a moving base)."""

from __future__ import annotations

from collections.abc import Mapping
from functools import partial

import numpy as np

from ..cases import programs as _programs
from ..checking import Score, book_or_hidden, same_bool
from ..context import GradingContext

__all__ = ["meter_stick_simulation", "assembly_stability", "trajectory_stability"]

#: Exercise 12.29's tolerances, as fractions: of the initial gap between the fingers (x_com,
#: x_right) and of the exact run's duration (final time). Their reasons are in the docstring.
STICK_COM_TOL, STICK_RIGHT_TOL, STICK_TIME_TOL = 0.02, 1e-6, 0.02
#: The number of equally spaced times at which x_com is compared.
STICK_TIMES = 20


def _run(label, fn, book, hidden, check_id, points, cases, context, compare, hidden_compare=None):
    return book_or_hidden(label, fn, book, hidden, check_id, points=points, cases=cases, context=context,
                          compare=compare, hidden_compare=hidden_compare)


# --- Exercise 12.29 -------------------------------------------------------------------------------

def _array(got, key):
    try:
        a = np.asarray(got[key], dtype=float)
    except (TypeError, ValueError):
        return None
    return a if a.ndim == 1 else None


def same_stick_run(expected, got, *, detail: bool = True) -> tuple[bool, str]:
    """Compare a student's meter-stick run with the exact one (a MeterStickResult).

    ``detail`` False gives messages that carry no number of the case (for hidden cases).
    """
    if not isinstance(got, Mapping):
        return False, f"returned a {type(got).__name__}, not a dict with keys 't', 'x_right', 'x_com', 'fell'"
    missing = [k for k in ("t", "x_right", "x_com", "fell") if k not in got]
    if missing:
        return False, f"the dict has no {', '.join(repr(k) for k in missing)}"
    arrays = {k: _array(got, k) for k in ("t", "x_right", "x_com")}
    bad = [k for k, a in arrays.items() if a is None]
    if bad:
        return False, f"{', '.join(repr(k) for k in bad)} must be 1-D arrays of numbers"
    t, x_right, x_com = arrays["t"], arrays["x_right"], arrays["x_com"]
    if not (t.size == x_right.size == x_com.size >= 2):
        return False, "'t', 'x_right' and 'x_com' must have the same length, at least 2"
    if not all(np.all(np.isfinite(a)) for a in arrays.values()):
        return False, "'t', 'x_right' or 'x_com' holds NaN or infinity"
    fell = got["fell"]
    if not isinstance(fell, (bool, np.bool_)):
        return False, f"'fell' must be True or False, got a {type(fell).__name__}"
    t_end = expected.t_end
    gap = float(expected.x_right[0] - expected.x_left)
    if abs(t[0]) > 1e-9 * t_end or np.any(np.diff(t) <= 0):
        return False, "'t' must start at 0 and increase strictly"
    if bool(fell) != expected.fell:
        return False, f"'fell' is {bool(fell)}, but the stick {'falls' if expected.fell else 'does not fall'}"
    if abs(t[-1] - t_end) > STICK_TIME_TOL * t_end:
        if detail:
            return False, f"the run ends at t = {t[-1]:.6g}, the exact run at {t_end:.6g} (tolerance 2%)"
        return False, "ended more than 2% of the run's duration away from the exact end"
    drift = np.abs(x_right - (expected.x_right[0] - expected.speed * t))
    if drift.max() > STICK_RIGHT_TOL * gap:
        if detail:
            i = int(np.argmax(drift))
            return False, (f"x_right[{i}] = {x_right[i]:.6g} at t = {t[i]:.6g}, but the right finger is at "
                           f"{expected.x_right[0] - expected.speed * t[i]:.6g} then (x_right0 - speed t)")
        return False, "'x_right' is not x_right0 - speed t at the times in 't'"
    times = t_end * np.arange(STICK_TIMES) / STICK_TIMES
    mine, exact = np.interp(times, t, x_com), expected.x_com_at(times)
    off = np.abs(mine - exact) > STICK_COM_TOL * gap
    if off.any():
        if detail:
            i = int(np.argmax(off))
            return False, (f"x_com is off at {int(off.sum())} of {STICK_TIMES} check times; first at "
                           f"t = {times[i]:.6g}: {mine[i]:.6g}, exact {exact[i]:.6g} "
                           f"(tolerance {STICK_COM_TOL * gap:.4g} = 2% of the gap)")
        return False, "gave x_com more than 2% of the initial gap away from the exact motion"
    return True, "ok"


def meter_stick_simulation(fn, *, points: float, cases: str = "book", context: GradingContext | None = None) -> Score:
    """Check ``fn(x_left, x_right, x_com, speed, mu_s, mu_k) -> dict``, a quasistatic meter-stick
    simulation (Exercise 12.29).

    The left finger stays at ``x_left``; the right finger starts at ``x_right`` and moves left at
    ``speed``; the stick's centre of mass starts at ``x_com`` (strictly between them); mu_s >= mu_k
    at both fingers. The function returns a dict with

    * ``"t"``: 1-D array of times, starting at 0 and strictly increasing, ending when the fingers
      are within 1% of the initial gap of each other or when the stick falls;
    * ``"x_right"``, ``"x_com"``: arrays of the same length, the right finger and the centre of
      mass at those times (straight lines between samples are taken as the motion);
    * ``"fell"``: True iff the centre of mass reached a finger before the fingers met.

    Compared with the exact event-driven run of :func:`grasping.simulate_meter_stick`:
    ``fell`` must agree; the last time within 2% of the exact end; ``x_right`` equal to
    x_right0 - speed t within 1e-6 of the initial gap (it is prescribed, so only rounding may
    differ); ``x_com``, linearly interpolated, within 2% of the initial gap at 20 equally spaced
    times from 0 to 0.95 of the exact end. A fixed-step simulation with 2000 steps over the
    fingers' closing time stays within 0.5% of the gap on these cases: its error comes from
    switching modes up to one step late, and stays within a step or two of motion (with equal
    coefficients) or within the stick-slip band about the middle, whose width is 2.6% of the
    current gap at the closest ratio used (mu_s = 1.03 mu_k) and only reached once the gap has shrunk.

    Parameters
    ----------
    fn : callable
    points : float
        Points of the test cell.
    cases : {'book', 'hidden'}
        Example 12.10 in the exercise's three regimes plus two runs of ours, or 12 random runs
        for this student (3 with mu_s = mu_k, 3 with mu_s 3-15% above mu_k, 4 with mu_s 1.7 to 4
        times mu_k, 2 with mu_k = 0), none starting with the centre of mass within 8% of the
        gap from the middle or 10% from a finger.
    context : GradingContext, optional
    """
    return _run("meter-stick simulation", fn, _programs.meter_stick_book, _programs.meter_stick_hidden,
                "meter_stick_simulation", points, cases, context, same_stick_run,
                partial(same_stick_run, detail=False))


# --- Exercise 12.30 -------------------------------------------------------------------------------

def assembly_stability(fn, *, points: float, cases: str = "book", context: GradingContext | None = None) -> Score:
    """Check ``fn(bodies, contacts) -> bool``: can a planar assembly stand in gravity (Exercise 12.30)?

    ``bodies`` is a list of ``(mass, (x, y))``, bodies numbered from 1 in list order;
    ``contacts`` a list of ``(i, j, (x, y), (nx, ny), mu)``: a point contact between body i and
    body j (j = 0: the stationary ground) at (x, y), its unit normal pointing into body i, its
    friction coefficient mu >= 0. Gravity is 9.81 along -y. The answer is True iff every contact
    sticking, some forces inside the friction cones balance every body (the force on body j is
    the opposite of that on body i), as :func:`grasping.assembly_stands` decides.

    Parameters
    ----------
    fn : callable
    points : float
    cases : {'book', 'hidden'}
        Example 12.11's arch (mu = 0.6 stands, 0.1 falls), Exercise 12.24's leaning plank and a
        block; or 12 random assemblies for this student, half standing: arches, planks leaning
        on boxes or walls with friction at least 20% away from the least that stands, and
        stacks of boxes at least 10% of each support width from tipping either way.
    context : GradingContext, optional
    """
    return _run("assembly stability", fn, _programs.assembly_book, _programs.assembly_hidden,
                "assembly_stability", points, cases, context, same_bool)


# --- Exercise 12.31 -------------------------------------------------------------------------------

def trajectory_stability(fn, *, points: float, cases: str = "book", context: GradingContext | None = None) -> Score:
    """Check ``fn(bodies, contacts, trajectory, T) -> bool``: can an assembly ride a moving base
    with every contact sticking (Exercise 12.31)?

    ``bodies`` is a list of ``(mass, (x, y), inertia)``: mass, centre of mass in the base frame
    {b} and scalar moment of inertia about the centre of mass; ``contacts`` as in Exercise 12.30
    but in {b}, with j = 0 the base. ``trajectory`` is ``(cx, cy, ctheta)``, three lists of
    polynomial coefficients in increasing powers of t (x(t) = cx[0] + cx[1] t + cx[2] t^2 + ...):
    the position of {b}'s origin and its angle in the space frame, over 0 <= t <= ``T``. Gravity
    is 9.81 along the space frame's -y. The answer is True iff at every time the contacts can
    supply, inside their friction cones, what each body needs to move rigidly with the base, as
    :func:`grasping.trajectory_stands` decides at 101 equally spaced times (ends included).

    Parameters
    ----------
    fn : callable
    points : float
    cases : {'book', 'hidden'}
        Example 12.9's block on accelerating fingers, a box on an accelerating base and on a
        tilting tray; or 10 random riders (a box, two stacked boxes, a box against a lip) on
        random cubic base motions for this student, half of them holding. A holding case
        still holds with all inertial loads 20% larger or smaller; a failing one first fails
        between 10% and 90% of T and keeps failing for at least 5% of T, so any check at 101 or
        more equally spaced times sees it.
    context : GradingContext, optional
    """
    return _run("trajectory stability", fn, _programs.trajectory_book, _programs.trajectory_hidden,
                "trajectory_stability", points, cases, context, same_bool)
