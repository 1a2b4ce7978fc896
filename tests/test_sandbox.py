"""The sandbox and its wire: data only crosses, limits hold, a runaway process is stopped."""

from __future__ import annotations

import json
import os
import time

import numpy as np
import pytest

from grasping_grader.sandbox import Limits, Sandbox, SandboxTimeout, make_workdir, remove_workdir, landlock, seccomp
from grasping_grader.sandbox.protocol import Opaque, ProtocolError, decode, encode


@pytest.mark.parametrize("value", [0, -3, 2**70, 1.5, float("inf"), "text", None, True, [1, (2, 3)], {"a": {1, 2}},
                                   {(1, 2): "pair"}, np.arange(6.0).reshape(2, 3), np.float32(2.5), np.bool_(False),
                                   np.array([1 + 2j]), frozenset({3})])
def test_values_round_trip(value):
    back = decode(json.loads(json.dumps(encode(value), allow_nan=False)))
    if isinstance(value, np.ndarray):
        assert back.dtype == value.dtype and np.array_equal(back, value)
    else:
        assert back == value and type(back) is type(value)


def test_objects_of_student_classes_do_not_cross_as_answers():
    class AlwaysEqual(int):
        def __eq__(self, other):
            return True

    assert decode(encode(AlwaysEqual(3))).__class__ is Opaque
    with pytest.raises(TypeError):
        bool(decode(encode(object())))


@pytest.mark.parametrize("bad", [
    [1, 2],                                              # untagged list
    {"__ndarray__": "object", "shape": [1], "data": [1]},  # a dtype that could carry objects
    {"__ndarray__": "float64", "shape": [3], "data": [1.0]},
    {"__pickle__": "gASVAAAA"},
    {"__callable__": 1, "name": "f"},                    # handles are refused where only data may come
])
def test_hostile_messages_are_refused(bad):
    with pytest.raises(ProtocolError):
        decode(bad)


@pytest.fixture
def workdir():
    d = make_workdir({"data.txt": b"hello"})
    yield d
    remove_workdir(d)


@pytest.mark.slow
def test_sandbox_runs_cells_and_calls_functions(workdir):
    with Sandbox(workdir, Limits(cell_timeout=5, call_timeout=3)) as sb:
        assert sb.run("x = 21\nx * 2")["result"] == "42"
        assert sb.run("open('data.txt').read()")["result"] == "'hello'"
        assert sb.run("1 / 0")["error"]["ename"] == "ZeroDivisionError"
        sb.run("def f(a, b=1):\n    return a * b")
        handle = sb.get("f")["value"]["__callable__"]
        reply = sb.call(handle, [encode(np.array([1.0, 2.0]))], {"b": 3})
        assert np.array_equal(decode(reply["value"]), [3.0, 6.0])


@pytest.mark.slow
def test_sandbox_is_locked_down(workdir, tmp_path):
    secret = tmp_path / "secret.txt"
    secret.write_text("do not read")
    with Sandbox(workdir, Limits(cell_timeout=5), block=("grasping",)) as sb:
        if landlock.abi_version() >= 1:
            assert sb.run(f"open({str(secret)!r}).read()")["error"]["ename"] == "PermissionError"
            assert sb.run("open('/tmp/escape.txt', 'w')")["error"]["ename"] == "PermissionError"
        if landlock.abi_version() >= 6:
            assert sb.run("import os, signal\nos.kill(os.getppid(), 0)")["error"]["ename"] == "PermissionError"
        assert "not available" in sb.run("import grasping")["error"]["evalue"]
        # of the grader, only the student's own exercise parameters are there; checks and answers are not
        assert sb.run("from grasping_grader import variants")["error"] is None
        for module in ("grasping_grader.checks", "grasping_grader.questions", "grasping_grader.cases.form_closure"):
            assert sb.run(f"import {module}")["error"]["ename"] in ("ImportError", "ModuleNotFoundError"), module
        assert "GRASPING_GRADER_SECRET" not in sb.run("import os\nsorted(os.environ)")["result"]
    kinds = {e["kind"] for e in sb.events}
    assert "blocked-import" in kinds and "read-outside" in kinds


@pytest.mark.slow
def test_sandbox_opens_no_socket(workdir, tmp_path):
    """Landlock leaves UDP and named Unix sockets open; the seccomp filter closes them."""
    import socket

    path = str(tmp_path / "grader.sock")  # stands for any service listening on a Unix socket
    server = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    server.bind(path)
    server.listen(1)
    udp = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    udp.bind(("127.0.0.1", 0))
    port = udp.getsockname()[1]
    try:
        with Sandbox(workdir, Limits(cell_timeout=5)) as sb:
            unix = sb.run(f"import socket\ns = socket.socket(socket.AF_UNIX)\ns.connect({path!r})")
            dgram = sb.run(f"import socket\nsocket.socket(socket.AF_INET, socket.SOCK_DGRAM)"
                           f".sendto(b'leak', ('127.0.0.1', {port}))")
            pair = sb.run("import socket\na, b = socket.socketpair()\na.send(b'x')\nb.recv(1)")
        if seccomp.supported():
            assert unix["error"]["ename"] == "PermissionError"
            assert dgram["error"]["ename"] == "PermissionError"
        assert pair["result"] == "b'x'"  # a connected pair reaches nothing outside, and stays allowed
        assert "network" in {e["kind"] for e in sb.events}  # and the attempt is reported
        udp.settimeout(0.2)
        with pytest.raises(OSError):
            udp.recv(16)  # nothing arrived
        server.settimeout(0.2)
        with pytest.raises(OSError):
            server.accept()  # nobody connected
    finally:
        server.close()
        udp.close()


@pytest.mark.slow
def test_runaway_cells_are_stopped(workdir):
    with Sandbox(workdir, Limits(cell_timeout=2)) as sb:
        start = time.monotonic()
        reply = sb.run("while True:\n    pass")
        assert reply["interrupted"] and reply["error"]["ename"] == "KeyboardInterrupt"
        with pytest.raises(SandboxTimeout):
            sb.run("import signal\nsignal.signal(signal.SIGINT, signal.SIG_IGN)\nwhile True:\n    pass")
        assert time.monotonic() - start < 15
        assert not sb.alive()


@pytest.mark.slow
def test_memory_and_output_are_capped(workdir):
    with Sandbox(workdir, Limits(cell_timeout=10, memory=1024**3, cell_output=1000)) as sb:
        assert sb.run("b = bytearray(4 * 1024**3)")["error"]["ename"] == "MemoryError"
        reply = sb.run("print('x' * 100_000)")
        assert len(reply["stdout"]) <= 1000 and reply["dropped"] > 90_000
        sb.run("import os\nos.write(1, b'y' * 3_000_000)")
        time.sleep(0.5)
    assert sb.raw_output_dropped > 0
