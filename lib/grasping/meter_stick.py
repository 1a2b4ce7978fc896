"""The quasistatic meter-stick trick (Example 12.10, Exercise 12.29), simulated exactly from switch to switch."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import tolerances
from ._validate import as_int, as_scalar

__all__ = ["MeterStickResult", "simulate_meter_stick", "meter_stick_loads"]

#: The stick's velocity in each mode, in units of the right finger's speed (negative: to the left).
_STICK_VELOCITY = {"SlR": -1.0, "RSr": 0.0, "SlSr": -0.5}


def meter_stick_loads(x_left, x_right, x_com):
    """The fractions of the stick's weight carried by the left and the right finger.

    Moment balance about each finger: N_left / (m g) = (x_right - x_com) / (x_right - x_left)
    and N_right / (m g) = (x_com - x_left) / (x_right - x_left). Friction forces are
    horizontal and opposite, so they do not change these.

    Parameters
    ----------
    x_left, x_right, x_com : float or array_like
        Finger and centre-of-mass positions, x_left < x_right.

    Returns
    -------
    (n_left, n_right) : floats or ndarrays

    Examples
    --------
    Example 12.10's start: fingers at 10 and 60 cm, com at 50 cm.

    >>> meter_stick_loads(10.0, 60.0, 50.0)
    (0.2, 0.8)
    """
    xl, xr, xc = (np.asarray(v, dtype=float) for v in (x_left, x_right, x_com))
    span = xr - xl
    left, right = (xr - xc) / span, (xc - xl) / span
    if left.ndim == 0:
        return float(left), float(right)
    return left, right


@dataclass(frozen=True, eq=False)  # array fields: compare attributes, not results
class MeterStickResult:
    """A quasistatic meter-stick run: the motion is piecewise linear between the recorded events.

    Attributes
    ----------
    t : ndarray, shape (n + 1,)
        Event times: t[0] = 0, then each mode switch, and last the end of the run (the fingers
        touch, the stick falls, or ``max_switches`` is reached).
    x_right, x_com : ndarray, shape (n + 1,)
        Right-finger and centre-of-mass positions at those times. Between two events both move
        at constant velocity, so straight lines through these points are the exact motion.
    modes : ndarray of str, shape (n,)
        modes[i] is the contact mode on the open interval (t[i], t[i + 1]): 'SlR' (the stick
        slips left over the left finger and moves with the right one), 'RSr' (the stick stays
        with the left finger and slips right over the right one) or 'SlSr' (it slips over
        both); the left finger's label comes first.
    fell : bool
        True when the run ended because the centre of mass reached a finger while moving
        relative to it, with the fingers still apart. Quasistatically the stick is then
        balanced on one finger with no margin, and any inertia tips it off; only possible
        with mu_k = 0.
    x_left : float
        The fixed left finger.
    speed, mu_s, mu_k : float
        The inputs.
    truncated : bool
        True when the run stopped after ``max_switches`` switches before the fingers met
        (stick-slip with mu_k close to mu_s switches ever faster as the fingers close in).

    Examples
    --------
    >>> r = simulate_meter_stick(10.0, 60.0, 50.0, 1.0, 0.5, 0.5)     # Example 12.10
    >>> r.modes.tolist(), r.x_com.tolist(), r.fell
    (['SlR', 'SlSr'], [50.0, 20.0, 10.0], False)
    """

    t: np.ndarray
    x_right: np.ndarray
    x_com: np.ndarray
    modes: np.ndarray
    fell: bool
    x_left: float
    speed: float
    mu_s: float
    mu_k: float
    truncated: bool = False

    @property
    def t_end(self) -> float:
        return float(self.t[-1])

    def x_com_at(self, times) -> np.ndarray:
        """The centre of mass at the given times (0 <= t <= t_end), exact between events."""
        return np.interp(self._times(times), self.t, self.x_com)

    def x_right_at(self, times) -> np.ndarray:
        """The right finger at the given times."""
        return np.interp(self._times(times), self.t, self.x_right)

    def mode_at(self, times) -> np.ndarray:
        """The mode at the given times (at an event time, the mode that starts there)."""
        tt = self._times(times)
        idx = np.clip(np.searchsorted(self.t, tt, side="right") - 1, 0, len(self.modes) - 1)
        return self.modes[idx]

    def _times(self, times) -> np.ndarray:
        tt = np.asarray(times, dtype=float)
        if not np.all(np.isfinite(tt)) or np.any(tt < self.t[0]) or np.any(tt > self.t[-1]):
            raise ValueError(f"times must lie in [0, {self.t[-1]:g}], got {times!r}")
        return tt


def simulate_meter_stick(x_left, x_right, x_com, speed, mu_s, mu_k, *, max_switches=100_000, touch_gap=None):
    """Simulate the quasistatic meter-stick trick exactly (Exercise 12.29).

    The stick lies on two fingers at the same height; the left finger stays at ``x_left``
    and the right one moves left at constant ``speed``. With the stick's distances
    a = x_com - x_left and b = x_right - x_com, the loads are N_left ~ b and N_right ~ a
    (:func:`meter_stick_loads`). Since the fingers close in, the stick slips on at least one
    finger; a slipping contact carries the kinetic friction mu_k N, a sticking one holds at
    most mu_s N, and the two horizontal friction forces must cancel. Hence:

    - At the start the contact with the smaller load (the smaller static grip) slips first:
      SlR if the com is nearer the right finger, RSr if nearer the left, SlSr if centred.
    - SlR (the stick rides on the right finger, a shrinks) lasts while mu_k b <= mu_s a;
      RSr (the stick rests on the left finger, b shrinks) while mu_k a <= mu_s b.
    - When the sticking finger lets go: with mu_s = mu_k the com has reached the middle and
      both fingers slip (SlSr, the com stays centred until the fingers meet under it); with
      mu_s > mu_k the other finger grips and the modes alternate SlR, RSr, SlR, ... (stick
      slip), the com staying within a band about the middle that shrinks geometrically.

    Every phase is a straight-line motion, so the run is computed event by event with no
    time step.

    Parameters
    ----------
    x_left, x_right, x_com : float
        Initial positions, x_left < x_com < x_right (the stick must start supported).
    speed : float
        The right finger's speed toward the left finger (> 0).
    mu_s, mu_k : float
        Static and kinetic friction coefficients of both fingers, mu_s >= mu_k >= 0, mu_s > 0
        (with no static friction at all nothing decides how the stick moves).
    max_switches : int, optional
        Stop after this many mode switches (sets ``truncated``), default 100000.
    touch_gap : float, optional
        The fingers count as touching once closer than this; default
        ``tolerances.ZERO * (x_right - x_left)``.

    Returns
    -------
    MeterStickResult

    Raises
    ------
    ValueError
        If a position or coefficient is not finite, speed <= 0, mu_s < mu_k, a coefficient is
        negative or mu_s = 0, the fingers are in the wrong order, or the com does not start
        strictly between them.

    Examples
    --------
    Example 12.10 with mu_s = mu_k: the stick rides on the right finger until its com is
    centred at 20 cm, then slips on both until the fingers meet under it at 10 cm.

    >>> r = simulate_meter_stick(10.0, 60.0, 50.0, 1.0, 0.5, 0.5)
    >>> r.modes.tolist(), r.t.tolist(), r.x_com.tolist(), r.fell
    (['SlR', 'SlSr'], [0.0, 30.0, 50.0], [50.0, 20.0, 10.0], False)

    With mu_s = 0.6 > mu_k = 0.5 the right finger lets go when a = (5/6) b:

    >>> r = simulate_meter_stick(10.0, 60.0, 50.0, 1.0, 0.6, 0.5)
    >>> r.modes[:3].tolist(), round(float(r.x_com[1]), 9)
    (['SlR', 'RSr', 'SlR'], 18.333333333)
    """
    xl = as_scalar(x_left, "x_left")
    xr = as_scalar(x_right, "x_right")
    xc = as_scalar(x_com, "x_com")
    v = as_scalar(speed, "speed", positive=True)
    mu_s = as_scalar(mu_s, "mu_s", minimum=0.0)
    mu_k = as_scalar(mu_k, "mu_k", minimum=0.0)
    if mu_s < mu_k:
        raise ValueError(f"mu_s must be >= mu_k (static friction is at least kinetic), got {mu_s:g} < {mu_k:g}")
    if mu_s == 0:
        raise ValueError("mu_s must be > 0: with no friction at all the stick's quasistatic motion is undetermined")
    if not xl < xr:
        raise ValueError(f"x_left must be less than x_right, got x_left={xl:g}, x_right={xr:g}")
    if not xl < xc < xr:
        raise ValueError(f"x_com must lie strictly between the fingers ({xl:g}, {xr:g}), got {xc:g}")
    max_switches = as_int(max_switches, "max_switches", minimum=1)
    gap_end = tolerances.ZERO * (xr - xl) if touch_gap is None else as_scalar(touch_gap, "touch_gap", minimum=0.0)

    r = mu_k / mu_s
    a, b = xc - xl, xr - xc
    if a > b:
        mode = "SlR"
    elif a < b:
        mode = "RSr"
    else:
        mode = "SlSr"
    t, x = 0.0, xr
    ts, xrs, xcs, modes = [t], [x], [xc], []
    fell = truncated = False
    switches = 0
    while True:
        if mode == "SlSr" or (mode == "SlR" and r == 1.0 and a <= b) or (mode == "RSr" and r == 1.0 and b <= a):
            mode = "SlSr"
            dist = a + b  # the com stays centred: a and b shrink together until the fingers meet
            a_new = b_new = 0.0
        elif mode == "SlR":
            a_new, b_new = (b if r == 1.0 else r * b), b
            dist = a - a_new
        else:
            a_new, b_new = a, (a if r == 1.0 else r * a)
            dist = b - b_new
        t += dist / v
        a, b = a_new, b_new
        x = xl + a + b
        ts.append(t)
        xrs.append(x)
        xcs.append(xl + a)
        modes.append(mode)
        if a + b <= gap_end:
            break
        if a == 0.0 or b == 0.0:
            fell = True  # only mu_k = 0: the com arrives over a finger while still sliding
            break
        switches += 1
        if switches >= max_switches:
            truncated = True
            break
        if r == 1.0:
            mode = "SlSr"
        else:
            mode = "RSr" if mode == "SlR" else "SlR"
    return MeterStickResult(
        t=np.array(ts), x_right=np.array(xrs), x_com=np.array(xcs), modes=np.array(modes, dtype="<U4"),
        fell=fell, x_left=xl, speed=v, mu_s=mu_s, mu_k=mu_k, truncated=truncated,
    )
