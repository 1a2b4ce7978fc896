"""The check engine: run a student's function on cases, report each failure, score the fraction passed."""

from __future__ import annotations

import contextlib
import copy
import io
import warnings
from dataclasses import dataclass, field
from typing import Any, Callable, Sequence

import numpy as np

__all__ = ["Case", "Score", "run_cases", "same_bool", "short"]

#: At most this many failed cases are listed one per line.
_MAX_LINES = 10


@dataclass
class Case:
    """One input to a student's function and the library's answer for it.

    ``given`` describes the input in full (shown for visible cases); ``kind`` describes it
    without its data (the only thing shown for hidden cases).
    """

    args: tuple
    expected: Any
    kind: str = ""
    given: str = ""
    extra: dict = field(default_factory=dict)


class Score(float):
    """Points earned by a check. Its plain-text form is the number, which nbgrader reads as
    partial credit; notebooks show the richer summary."""

    def __new__(cls, earned: float, points: float, passed: int, total: int, label: str):
        self = super().__new__(cls, earned)
        self.points, self.passed, self.total, self.label = points, passed, total, label
        return self

    def __repr__(self) -> str:
        return repr(float(self))

    def _repr_markdown_(self) -> str:
        return f"**{float(self):g} / {self.points:g} points** ({self.label}: {self.passed} of {self.total} cases passed)"


def short(value: Any, limit: int = 120) -> str:
    """A one-line rendering of a value for feedback."""
    if isinstance(value, np.ndarray):
        text = np.array2string(value, separator=", ", precision=4, suppress_small=True, max_line_width=10**6)
    else:
        text = repr(value)
    text = " ".join(text.split())
    return text if len(text) <= limit else text[: limit - 3] + "..."


def same_bool(expected: bool, got: Any) -> tuple[bool, str]:
    """Compare a yes/no answer: the student must return True or False."""
    if not isinstance(got, (bool, np.bool_)):
        return False, f"expected {expected}, got {short(got, 60)} (a {type(got).__name__}; return True or False)"
    return bool(got) == bool(expected), f"expected {bool(expected)}, got {bool(got)}"


def _without_value(why: str, got) -> str:
    """A hidden case's failure line with the returned value replaced by its type.

    A student's function could otherwise return (or raise) a hidden input to read it in the feedback.
    """
    if got is None or isinstance(got, (bool, np.bool_)):
        return why
    text = short(got, 60)
    return why.replace(text, f"a {type(got).__name__}") if text and text in why else why


def _visible_lines(failures, total):
    lines = [f"  case {i} ({kind}): {given}: {why}" for i, kind, given, why in failures[:_MAX_LINES]]
    if len(failures) > _MAX_LINES:
        lines.append(f"  ... and {len(failures) - _MAX_LINES} more failed cases")
    return lines


def _hidden_lines(failures, total):
    """Hidden failures grouped by what went wrong, each with the kinds of case it hit; never the data."""
    by_reason: dict[str, list[str]] = {}
    for _, kind, _, why in failures:
        by_reason.setdefault(why, []).append(kind)
    lines = []
    for why, kinds in by_reason.items():
        counts: dict[str, int] = {}
        for k in kinds:
            counts[k] = counts.get(k, 0) + 1
        listed = "; ".join(f"{k} (x{n})" if n > 1 else k for k, n in counts.items())
        lines.append(f"  {len(kinds)} hidden case(s) {why}: {listed}")
    return lines


@contextlib.contextmanager
def _quiet():
    """Hold back what the student's code prints and warns while the check calls it.

    nbgrader gives no credit to a test cell that writes to stderr, so a warning raised by
    a student's numpy call would otherwise cost every point of the cell.
    """
    out, err = io.StringIO(), io.StringIO()
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            yield out, err, caught


def library_names_used(fn: Callable, package: str = "grasping") -> list[str]:
    """Names of ``package`` (not its grader) that a function's code refers to, one level deep."""
    code = getattr(fn, "__code__", None)
    glb = getattr(fn, "__globals__", None)
    if code is None or glb is None:
        return []
    names, stack = set(), [code]
    while stack:
        c = stack.pop()
        names.update(c.co_names)
        stack.extend(k for k in c.co_consts if hasattr(k, "co_names"))
    used = []
    for name in sorted(names):
        obj = glb.get(name)
        mod = getattr(obj, "__name__", "") if type(obj).__name__ == "module" else getattr(obj, "__module__", "") or ""
        if mod == package or mod.startswith(package + "."):
            used.append(name)
    return used


def run_cases(
    label: str,
    fn: Callable,
    cases: Sequence[Case],
    *,
    points: float,
    hidden: bool,
    compare: Callable[[Any, Any], tuple[bool, str]],
    forbid: str | None = None,
) -> Score:
    """Call ``fn`` on every case, print one line per failed case and a summary; return the score.

    The score is ``points`` times the fraction of cases passed, rounded to 4 decimals.
    Visible failures show the input, the expected answer and the answer given; hidden ones
    show only the case's kind. ``forbid`` names a package the answer may not use: a visible
    check warns when the function refers to it (the grader's sandbox refuses to import it).
    """
    if not callable(fn):
        print(f"{label}: expected a function, got {short(fn, 60)}; 0 of {len(cases)} cases can run")
        return Score(0.0, points, 0, len(cases), label)
    if forbid and not hidden:
        used = library_names_used(fn, forbid)
        if used:
            print(f"  warning: {getattr(fn, '__name__', 'your function')} uses {forbid} ({', '.join(used)}); "
                  f"when graded your code runs without {forbid}, so these cases would fail")
    failures = []  # (case number, kind, given, why)
    passed = 0
    with _quiet() as (out, err, caught):
        for i, case in enumerate(cases, 1):
            try:
                got = fn(*copy.deepcopy(case.args))
            except (Exception, SystemExit) as exc:  # the student's error is feedback, not a crash
                name = getattr(exc, "remote_type", type(exc).__name__)
                # a hidden case never echoes the message: it could carry the case's data out
                ok, why = False, f"raised {name}" if hidden else f"raised {name}: {short(str(exc), 80)}"
            else:
                try:
                    ok, why = compare(case.expected, got)
                except Exception as exc:  # an answer of a shape no comparison can read
                    ok, why = False, f"returned a {type(got).__name__}, which cannot be compared: {short(str(exc), 60)}"
                if hidden and not ok:
                    why = _without_value(why, got)
            if ok:
                passed += 1
            else:
                failures.append((i, case.kind, case.given, why))
    total = len(cases)
    earned = round(points * passed / total, 4) if total else 0.0
    print(f"{label}: {passed} of {total} cases passed, {earned:g} of {points:g} points")
    for line in (_hidden_lines if hidden else _visible_lines)(failures, total):
        print(line)
    noise = [f"{w.category.__name__}: {w.message}" for w in caught]
    if err.getvalue().strip():
        noise.append(err.getvalue().strip().splitlines()[-1])
    if noise:
        print(f"  note: your code wrote {len(noise)} warning(s) or error line(s), first: {short(noise[0], 100)}")
    return Score(earned, points, passed, total, label)


def cases_arg(cases: str) -> str:
    """``cases`` checked: 'book' or 'hidden'."""
    if cases not in ("book", "hidden"):
        raise ValueError(f"cases must be 'book' or 'hidden', got {cases!r}")
    return cases


def book_or_hidden(label: str, fn: Callable, book: Callable, hidden: Callable, check_id: str, *, points: float,
                   cases: str, context, compare: Callable, hidden_compare: Callable | None = None) -> Score:
    """The book's cases (visible, full feedback) or this student's hidden cases (kinds only).

    ``book()`` gives the visible cases; ``hidden(rng)`` draws the hidden ones from the student's
    generator for ``check_id`` (see :meth:`grasping_grader.context.GradingContext.rng`). A function
    that uses the library is warned about on the visible cases, where students run the check.
    """
    from .context import current_context

    if cases_arg(cases) == "book":
        return run_cases(f"{label}, book cases", fn, book(), points=points, hidden=False, compare=compare,
                         forbid="grasping")
    ctx = context or current_context()
    if ctx.secret is None:
        print("(no grading secret here: these hidden cases use a development seed)")
    return run_cases(f"{label}, hidden cases", fn, hidden(ctx.rng(check_id)), points=points, hidden=True,
                     compare=hidden_compare or compare)
