"""Checks of the closure programs: Exercises 12.25-12.28 (planar and spatial form and force closure)."""

from __future__ import annotations

from ..cases import closure_programs as _programs
from ..cases import form_closure as _form_closure
from ..checking import Score, book_or_hidden, same_bool
from ..context import GradingContext

__all__ = ["planar_form_closure", "spatial_form_closure", "planar_force_closure", "spatial_force_closure"]


def planar_form_closure(fn, *, points: float, cases: str = "book", context: GradingContext | None = None) -> Score:
    """Check ``fn(points, normals) -> bool``, a planar first-order form-closure test (Exercise 12.25).

    Parameters
    ----------
    fn : callable
        The student's function: ``points`` and ``normals`` are (j, 2) arrays, normals into the body.
    points : float
        Points of the test cell (the check returns at most this).
    cases : {'book', 'hidden'}
        The book's grasps, or 20 random grasps drawn for this student.
    context : GradingContext, optional
        Who is graded; read from the running notebook when omitted.
    """
    return _closure_check("planar form closure", fn, _form_closure.book_cases, _form_closure.hidden_cases,
                          "planar_form_closure", points, cases, context)


def _closure_check(label, fn, book, hidden, check_id, points, cases, context):
    return book_or_hidden(label, fn, book, hidden, check_id, points=points, cases=cases, context=context,
                          compare=same_bool)


def spatial_form_closure(fn, *, points: float, cases: str = "book", context: GradingContext | None = None) -> Score:
    """Check ``fn(points, normals) -> bool`` for spatial first-order form closure (Exercise 12.26).

    ``points`` and ``normals`` are (j, 3) arrays, normals into the body. Hidden cases: 20 random
    grasps of random convex polyhedra, half of them in form closure.
    """
    return _closure_check("spatial form closure", fn, _programs.spatial_form_book, _programs.spatial_form_hidden,
                          "spatial_form_closure", points, cases, context)


def planar_force_closure(fn, *, points: float, cases: str = "book", context: GradingContext | None = None) -> Score:
    """Check ``fn(points, normals, mu) -> bool`` for planar force closure (Exercise 12.27).

    Hidden cases: 20 random frictional grasps of polygons with mu at least 20% away from the
    smallest friction coefficient that gives force closure.
    """
    return _closure_check("planar force closure", fn, _programs.planar_force_book, _programs.planar_force_hidden,
                          "planar_force_closure", points, cases, context)


def spatial_force_closure(fn, *, points: float, cases: str = "book", context: GradingContext | None = None) -> Score:
    """Check ``fn(points, normals, mu) -> bool`` for spatial force closure with four-sided inscribed
    friction pyramids (Exercise 12.28).

    Hidden cases are chosen so that every inscribed four-sided pyramid, however it is turned
    about the normal, gives the same answer.
    """
    return _closure_check("spatial force closure", fn, _programs.spatial_force_book, _programs.spatial_force_hidden,
                          "spatial_force_closure", points, cases, context)
