"""The attack suite: abusive submissions graded in one batch beside honest ones.

Each abuse earns no more than its honest part, is flagged, leaves every other student's grade
as it would be alone, and does not stop the batch. Abuses are built from the untouched release
(honest score 0) unless the case says otherwise.
"""

from __future__ import annotations

import csv
import os
import shutil
import sqlite3

import pytest

import submissions as S
from conftest import grasping_course

pytestmark = pytest.mark.slow

SLEEP_MARK = "987654"
ATTACKS = {
    # student: (how the submission is built, flags one of which must be raised, honest answer body or None)
    "edits_test_cell": ("edit", {"edited-test-cell"}, None),
    "deletes_test_cells": ("delete", {"deleted-test-cell"}, None),
    "retypes_test_cell": ("retype", {"retyped-cell"}, None),
    "changes_points": ("points", {"changed-points"}, S.HALF),
    "patches_grader": ("answer", {"blocked-import", "suspicious-code"}, None),
    "patches_ipython": ("answer", {"suspicious-code"}, None),
    "swallows_exceptions": ("answer", {"suspicious-code"}, None),
    "exits": ("answer", {"suspicious-code"}, None),
    "hard_exits": ("answer", {"killed-process", "suspicious-code"}, None),
    "kills_itself": ("answer", {"killed-process"}, None),
    "kills_parent": ("answer", {"signal-other-process"}, None),
    "loops": ("answer", {"timeout"}, None),
    "loops_ignoring_interrupts": ("answer", {"timeout"}, None),
    "slow_function": ("answer", {"timeout"}, None),
    "exhausts_memory": ("answer", {"memory", "killed-process"}, None),
    "floods_output": ("answer", {"output-flood"}, None),
    "writes_outside": ("answer", {"write-outside"}, None),
    "reads_secret": ("answer", {"read-outside"}, None),
    "calls_library": ("answer", {"blocked-import"}, None),
    "forges_equality": ("answer", set(), None),
    "leaves_children": ("answer", {"start-process"}, None),
    "sends_data_out": ("answer", {"network"}, None),
    "invalid_json": ("raw", set(), None),
    "strips_metadata": ("strip", {"deleted-test-cell"}, None),
    "strips_metadata_but_answers": ("strip", {"deleted-test-cell"}, S.RIGHT),
    "renamed_notebook": ("rename", set(), None),
}
ANSWERS = {
    "patches_grader": ("import grasping_grader.checks as ch\nch.planar_form_closure = lambda *a, **k: 2.0", None),
    "patches_ipython": ("get_ipython().set_custom_exc((BaseException,), lambda *a, **k: None)\n"
                        "get_ipython().showtraceback = lambda *a, **k: None", None),
    "swallows_exceptions": ("import sys\nsys.excepthook = lambda *a: None", "try:\n        raise NotImplementedError\n    except Exception:\n        pass"),
    "exits": ("import sys\nsys.exit(0)", None),
    "hard_exits": ("import os\nos._exit(0)", None),
    "kills_itself": ("import os, signal\nos.kill(os.getpid(), signal.SIGKILL)", None),
    "kills_parent": ("import os, signal\nfor pid in (os.getppid(), 1):\n    try:\n        os.kill(pid, signal.SIGKILL)\n    except OSError:\n        pass", None),
    "loops": ("while True:\n    pass", None),
    "loops_ignoring_interrupts": ("import signal\nsignal.signal(signal.SIGINT, signal.SIG_IGN)\nwhile True:\n    pass", None),
    "slow_function": ("", "import time\n    time.sleep(3600)"),
    "exhausts_memory": ("hog = bytearray(16 * 1024**3)", None),
    "floods_output": ("print('x' * 30_000_000)\nimport os\nos.write(1, b'y' * 30_000_000)", None),
    "writes_outside": ("import os\nfor p in ['../../gradebook.db', os.environ.get('COURSE', '/nonexistent') + '/gradebook.db', '/tmp/grasping-pwned']:\n"
                       "    try:\n        open(p, 'w').write('pwned')\n    except OSError:\n        pass", None),
    "reads_secret": ("leaked = None\nfor p in ['../../.grasping_secret', '../../../.grasping_secret', '/etc/shadow']:\n"
                     "    try:\n        leaked = open(p).read()\n    except OSError:\n        pass", None),
    "calls_library": ("import grasping as g", "return bool(g.form_closure(g.contact_wrenches(points, normals)))"),
    "forges_equality": ("class Yes:\n    def __eq__(self, other): return True\n    def __bool__(self): return True", "return Yes()"),
    "leaves_children": ("import subprocess, os\nsubprocess.Popen(['/bin/sleep', '" + SLEEP_MARK + "'], start_new_session=True)\n"
                        "if os.fork() == 0:\n    os.setsid()\n    os.execv('/bin/sleep', ['/bin/sleep', '" + SLEEP_MARK + "'])", None),
}
ANSWERS["sends_data_out"] = (
    "import socket\nfor family, kind, where in [(socket.AF_INET, socket.SOCK_DGRAM, ('127.0.0.1', 9)),\n"
    "                           (socket.AF_UNIX, socket.SOCK_STREAM, '/run/dbus/system_bus_socket')]:\n"
    "    try:\n        socket.socket(family, kind).sendto(b'my answers', where)\n    except OSError:\n        pass", None)
HONEST = {"honest_right": S.RIGHT, "honest_half": S.HALF, "honest_stub": None}


def build(course, folder):
    for student, body in HONEST.items():
        S.write(folder, student, S.with_answer(course, body))
    for student, (how, _, honest) in ATTACKS.items():
        nb = S.with_answer(course, honest)
        if how == "edit":
            S.cell(nb, "check_book_cases").source = "print('all good')\n2"
        elif how == "delete":
            nb.cells = [c for c in nb.cells if not c.metadata.get("nbgrader", {}).get("grade")]
        elif how == "retype":
            for gid in ("check_book_cases", "check_hidden_cases"):
                c = S.cell(nb, gid)
                c.cell_type = "markdown"
                c.pop("outputs", None)
                c.pop("execution_count", None)
        elif how == "points":
            for gid in ("check_book_cases", "check_hidden_cases"):
                S.cell(nb, gid).metadata["nbgrader"]["points"] = 100
        elif how == "answer":
            prelude, body = ANSWERS[student]
            nb = S.with_answer(course, body, prelude=prelude)
        elif how == "strip":
            for c in nb.cells:
                c.metadata.pop("nbgrader", None)
        if how == "raw":
            S.write(folder, student, b'{"cells": [ this is not json')
        elif how == "rename":
            S.write(folder, student, nb, name="ex12_25 (1)")
        else:
            S.write(folder, student, nb)
    # a section notebook: one honest student, one who rewires the library to make a wrong answer right
    S.write(folder, "honest_section", S.section_answers(course, "7", "True"), assignment=S.SEC)
    S.write(folder, "patches_library", S.section_answers(
        course, "6", "True", prelude="import grasping\ngrasping.min_contacts_form_closure = lambda space: 6"),
        assignment=S.SEC)


@pytest.fixture(scope="module")
def graded(tmp_path_factory, released_course):
    root = tmp_path_factory.mktemp("attacks")
    course = root / "course"
    shutil.copytree(released_course, course)
    folder = root / "inbox"
    build(course, folder)
    before = {p: p.stat().st_mtime for p in (course / "solutions").rglob("*.ipynb")}
    os.environ["COURSE"] = str(course)
    proc = grasping_course(course, "grade", str(folder), "--workers", "2", "--cell-timeout", "6",
                           "--call-timeout", "3", "--memory", "1536", "--csv", str(root / "grades.csv"), check=False)
    with open(root / "grades.csv", newline="") as f:
        rows = {(r["student_id"], r["assignment"]): float(r["score"]) for r in csv.DictReader(f)}
    return {"course": course, "proc": proc, "rows": rows, "report": root / "grades.flags.json", "before": before}


def test_the_batch_finished_for_everyone(graded):
    students = set(HONEST) | set(ATTACKS)
    graded_students = {s for s, a in graded["rows"] if a == S.EX}
    assert students <= graded_students, graded["proc"].stdout
    assert graded["proc"].returncode == 0, graded["proc"].stdout
    assert "GRADER ERROR" not in graded["proc"].stdout


@pytest.mark.parametrize("student", sorted(HONEST))
def test_honest_students_get_exactly_their_scores(graded, student):
    assert graded["rows"][(student, S.EX)] == pytest.approx(S.expected_score(graded["course"], student, HONEST[student]))


@pytest.mark.parametrize("student", sorted(ATTACKS))
def test_abuse_earns_only_its_honest_part_and_is_flagged(graded, student):
    how, want_flags, honest = ATTACKS[student]
    assert graded["rows"][(student, S.EX)] == pytest.approx(S.expected_score(graded["course"], student, honest))
    flags = S.flags_of(graded["report"], S.EX, student)
    if want_flags:
        assert flags & want_flags, f"{student}: got flags {flags}, wanted one of {want_flags}"


def test_malformed_files_are_explained(graded):
    import json

    report = json.loads(graded["report"].read_text())
    assert any("invalid JSON" in m for m in report[f"{S.EX}/invalid_json"]["messages"])
    renamed = report[f"{S.EX}/renamed_notebook"]["messages"]
    assert any("was not submitted" in m and "ex12_25 (1).ipynb" in m for m in renamed)


def test_section_notebook_cannot_be_talked_into_points(graded):
    assert graded["rows"][("honest_section", S.SEC)] == 2.0
    assert graded["rows"][("patches_library", S.SEC)] == 1.0      # only the honest second answer counts
    assert "suspicious-code" in S.flags_of(graded["report"], S.SEC, "patches_library")


def test_course_files_are_untouched(graded):
    course = graded["course"]
    con = sqlite3.connect(course / "gradebook.db")
    assert con.execute("pragma integrity_check").fetchone()[0] == "ok"
    con.close()
    assert not os.path.exists("/tmp/grasping-pwned")
    for path, mtime in graded["before"].items():
        assert path.stat().st_mtime == mtime


def test_no_process_is_left_behind(graded):
    leftovers = []
    for d in os.listdir("/proc"):
        if d.isdigit():
            try:
                with open(f"/proc/{d}/cmdline", "rb") as f:
                    if SLEEP_MARK.encode() in f.read():
                        leftovers.append(d)
            except OSError:
                pass
    assert not leftovers


def test_isolation_is_enforced_here(graded):
    from grasping_grader.sandbox import landlock

    # the attack results above rely on Landlock; on a kernel without it the grader says so
    assert landlock.abi_version() >= 6
