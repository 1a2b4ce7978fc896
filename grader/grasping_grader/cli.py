"""grasping-course: the instructor's command: release, assemble, collect, grade, feedback, export."""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

from . import course as c


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="grasping-course",
        description="Release the course's notebooks and grade a class with nbgrader's gradebook.",
    )
    p.add_argument("--course-dir", type=Path, default=None,
                   help="the course directory (holding nbgrader_config.py); default: found from here upward")
    sub = p.add_subparsers(dest="command", required=True)

    r = sub.add_parser("release", help="regenerate notebooks/ from solutions/ (nbgrader generate_assignment)")
    r.add_argument("assignments", nargs="*", help="assignment ids (default: all in solutions/)")

    a = sub.add_parser("assemble", help="make an assignment solutions/NAME/ from section and exercise notebooks")
    a.add_argument("name")
    a.add_argument("notebooks", nargs="+", help="notebook ids, e.g. 12_1_7_form_closure ex12_25_planar_form_closure")
    a.add_argument("--force", action="store_true", help="replace solutions/NAME if it exists")

    co = sub.add_parser("collect", help="copy submissions into submitted/ from a folder, a zip, or nbgrader's exchange")
    co.add_argument("source", help="folder or .zip of <student>/<assignment>/*.ipynb, or with --exchange an assignment id")
    co.add_argument("--exchange", action="store_true", help="collect the assignment SOURCE from nbgrader's exchange")

    g = sub.add_parser("grade", help="grade submissions in parallel, each in its own sandbox")
    g.add_argument("source", nargs="?", help="folder or .zip to collect first (default: what is in submitted/)")
    g.add_argument("--assignment", action="append", default=None, help="grade only this assignment (repeatable)")
    g.add_argument("--workers", type=int, default=0, help="worker processes (default: one per core)")
    g.add_argument("--scheduler", default=None, help="a Dask scheduler address to grade on instead, e.g. tcp://host:8786")
    g.add_argument("--cell-timeout", type=float, default=None, help="seconds a cell may run (default: nbgrader's Execute.timeout)")
    g.add_argument("--call-timeout", type=float, default=20.0, help="seconds one call of a student's function may take")
    g.add_argument("--memory", type=int, default=2048, help="memory limit of a submission's process, MiB")
    g.add_argument("--force", action="store_true", help="regrade submissions graded before with the same files")
    g.add_argument("--csv", type=Path, default=Path("grades.csv"), help="where to write the grades (default grades.csv)")

    f = sub.add_parser("feedback", help="HTML feedback per student (nbgrader generate_feedback)")
    f.add_argument("assignments", nargs="*", help="assignment ids (default: every graded one)")

    e = sub.add_parser("export", help="write the gradebook's grades to a CSV (nbgrader export)")
    e.add_argument("--csv", type=Path, default=Path("grades.csv"))
    return p


def _cell_timeout(course: Path) -> float:
    """nbgrader's Execute.timeout from the course config, so both graders stop cells alike."""
    from traitlets.config.loader import PyFileConfigLoader

    try:
        cfg = PyFileConfigLoader(c.CONFIG, path=str(course)).load_config()
        return float(cfg.Execute.timeout) if "timeout" in cfg.get("Execute", {}) else 30.0
    except Exception:
        return 30.0


def _isolation_line() -> str:
    """What this machine's kernel lets the sandboxes enforce (Landlock, seccomp), in one line."""
    from .sandbox import landlock, seccomp

    abi = landlock.abi_version()
    parts = [("files", abi >= 1), ("network", abi >= 4), ("signals to other processes", abi >= 6),
             ("no sockets (seccomp)", seccomp.supported())]
    kept = [name for name, ok in parts if ok]
    lost = [name for name, ok in parts if not ok]
    line = f"sandboxes: Landlock ABI {abi}; enforced: {', '.join(kept) or 'nothing'}"
    if lost:
        line += f"; NOT enforced on this kernel: {', '.join(lost)} (time, memory and output limits still hold)"
    return line


def _grade(course: Path, args) -> int:
    from . import batch

    start = time.monotonic()
    if args.source:
        src = Path(args.source)
        found = c.collect_zip(course, src) if src.suffix == ".zip" else c.collect(course, src)
        for line in found.problems:
            print("warning:", line)
        assignments = sorted(found.submissions)
    else:
        assignments = [a for a in c.source_assignments(course) if c.submitted_students(course, a)]
    if args.assignment:
        assignments = [a for a in assignments if a in args.assignment]
    if not assignments:
        where = args.source or (course / "submitted")
        raise c.CourseError(f"no submissions found in {where} (expected <student>/<assignment>/*.ipynb)")
    settings = batch.Settings(
        workers=args.workers, scheduler=args.scheduler, force=args.force,
        limits={"cell_timeout": args.cell_timeout or _cell_timeout(course), "call_timeout": args.call_timeout,
                "memory": args.memory * 1024**2},
    )
    print(_isolation_line())
    outcomes = []
    for assignment in assignments:
        c.ensure_in_gradebook(course, assignment)
        students = c.submitted_students(course, assignment)
        print(f"grading {assignment}: {len(students)} submission(s)")
        outcomes += batch.run(course, batch.plan(course, assignment, students, settings), settings)
    csv_path = c.export(course, args.csv)
    report = csv_path.with_suffix(".flags.json")
    report.write_text(json.dumps(batch.tamper_report(outcomes), indent=1, sort_keys=True))
    print(batch.summary(outcomes, time.monotonic() - start))
    print(f"grades written to {csv_path}; flags and messages to {report}")
    return 2 if any(o.error for o in outcomes) else 0


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    try:
        course = args.course_dir.resolve() if args.course_dir else c.find_course_dir()
        if args.command == "release":
            done = c.release(course, args.assignments)
            print(f"released {len(done)} assignment(s) into {course / 'notebooks'}")
        elif args.command == "assemble":
            dest = c.assemble(course, args.name, args.notebooks, force=args.force)
            print(f"assembled {dest}; next: grasping-course release {args.name}")
        elif args.command == "collect":
            if args.exchange:
                found = c.collect_exchange(course, args.source)
            else:
                src = Path(args.source)
                found = c.collect_zip(course, src) if src.suffix == ".zip" else c.collect(course, src)
            for line in found.problems:
                print("warning:", line)
            for a, students in sorted(found.submissions.items()):
                print(f"collected {a}: {len(students)} submission(s)")
        elif args.command == "grade":
            return _grade(course, args)
        elif args.command == "feedback":
            chosen = args.assignments or [a for a in c.source_assignments(course) if (course / "autograded").is_dir()
                                          and any((course / "autograded").glob(f"*/{a}"))]
            made = c.feedback(course, chosen)
            print(f"wrote {len(made)} feedback file(s) under {course / 'feedback'}")
        elif args.command == "export":
            print(f"grades written to {c.export(course, args.csv)}")
    except c.CourseError as exc:
        print(f"grasping-course: {exc}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
