"""The program that runs inside a sandbox: it executes a student's cells and calls a student's
functions on request, after locking itself down. It is started as a plain script (never through
the grasping_grader package), so the grader's own modules are not in the student's process.

Channels (file descriptors given on the command line): commands in, replies out, audit events
out. The audit hook writes each event the moment it happens, so nothing the student's code does
later can take it back.
"""

import io
import json
import os
import resource
import signal
import sys
import threading
import traceback

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # -I leaves the script's folder out
import landlock  # noqa: E402
import seccomp  # noqa: E402
import protocol  # noqa: E402

CMD_FD = REPLY_FD = AUDIT_FD = -1  # set by serve()
_audit_lock = threading.Lock()
_audit_count = 0
_MAX_AUDIT = 200


def audit_event(kind, detail):
    global _audit_count
    with _audit_lock:
        if _audit_count >= _MAX_AUDIT:
            return
        _audit_count += 1
        try:
            line = json.dumps({"kind": kind, "detail": str(detail)[:300]}) + "\n"
            os.write(AUDIT_FD, line.encode())
        except OSError:
            pass


class _Blocker:
    """Refuses imports of the listed packages while an exercise is graded."""

    def __init__(self, prefixes):
        self.prefixes = tuple(prefixes)

    ALLOWED = ("grasping_grader", "grasping_grader.variants")  # a student's own exercise parameters

    def find_spec(self, name, path=None, target=None):
        if name in self.ALLOWED and not any(name == p or name.startswith(p + ".") for p in self.prefixes
                                            if p != "grasping_grader"):
            return None
        if any(name == p or name.startswith(p + ".") for p in self.prefixes):
            audit_event("blocked-import", name)
            raise ImportError(f"{name} is not available while this exercise is graded: write the code yourself")
        return None


class _CappedStream(io.TextIOBase):
    """Collects what a cell prints, up to a limit; the rest is counted, not kept."""

    def __init__(self, limit):
        self.limit, self.parts, self.size, self.dropped = limit, [], 0, 0

    def writable(self):
        return True

    def write(self, s):
        if not isinstance(s, str):
            s = str(s)
        room = self.limit - self.size
        if room > 0:
            self.parts.append(s[:room])
            self.size += min(len(s), room)
        self.dropped += max(0, len(s) - max(room, 0))
        return len(s)

    def text(self):
        return "".join(self.parts)


def preload():
    """Import what most notebooks use (a zygote does this once, before any fork)."""
    import numpy  # noqa: F401
    import scipy.linalg, scipy.optimize, scipy.spatial  # noqa: E401,F401
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot  # noqa: F401
    from IPython.core.interactiveshell import InteractiveShell  # noqa: F401

    try:  # a student's own exercise parameters; holds no answers (the rest of the grader stays out)
        import grasping_grader.variants  # noqa: F401
    except ImportError:
        pass


def _setup(init):
    preload()
    from IPython.core.interactiveshell import InteractiveShell

    for name in init.get("preload", []):
        try:
            __import__(name)
        except Exception as exc:  # a missing optional package is the student's problem, not ours
            audit_event("preload-failed", f"{name}: {exc}")
    for name in [m for m in sys.modules if m == "grasping_grader" or m.startswith("grasping_grader.")]:
        if name not in _Blocker.ALLOWED:
            del sys.modules[name]
    blocked = list(init.get("block", []))
    for name in [m for m in list(sys.modules) if any(m == p or m.startswith(p + ".") for p in blocked)]:
        del sys.modules[name]
    sys.meta_path.insert(0, _Blocker(blocked + ["grasping_grader"]))

    shell = InteractiveShell.instance(colors="NoColor")
    shell.history_manager.enabled = False
    # results travel back as data; the shell should not also print "Out[n]:" lines
    shell.displayhook.write_output_prompt = lambda: None
    shell.displayhook.write_format_data = lambda *args, **kwargs: None

    limits = init.get("limits", {})
    for name, key in (("as", resource.RLIMIT_AS), ("fsize", resource.RLIMIT_FSIZE), ("cpu", resource.RLIMIT_CPU),
                      ("nproc", resource.RLIMIT_NPROC), ("core", resource.RLIMIT_CORE)):
        if name in limits:
            value = int(limits[name])
            soft, hard = resource.getrlimit(key)
            new_hard = value if hard == resource.RLIM_INFINITY else min(value, hard)
            try:
                resource.setrlimit(key, (min(value, new_hard), new_hard))
            except (ValueError, OSError) as exc:
                audit_event("limit-failed", f"{name}: {exc}")
    enforced = landlock.apply(init.get("read_paths", []), init.get("write_paths", []))
    enforced.sockets = seccomp.apply()
    sys.addaudithook(_hook(init.get("write_paths", []), init.get("read_paths", [])))
    return shell, enforced


def _hook(write_paths, read_paths):
    write_roots = tuple(os.path.realpath(p) + os.sep for p in write_paths)
    read_roots = write_roots + tuple(os.path.realpath(p) + (os.sep if os.path.isdir(p) else "") for p in read_paths)
    own = os.getpid()

    def inside(path, roots):
        try:
            real = os.path.realpath(os.fspath(path))
        except (TypeError, ValueError):
            return True
        return (real + os.sep).startswith(roots) or real in roots

    def hook(event, args):
        if event == "open" and args and isinstance(args[0], (str, bytes, os.PathLike)):
            mode = args[1] if len(args) > 1 and isinstance(args[1], str) else "r"
            flags = args[2] if len(args) > 2 and isinstance(args[2], int) else 0
            writing = any(c in mode for c in "wax+") or flags & (os.O_WRONLY | os.O_RDWR | os.O_CREAT)
            if writing and not inside(args[0], write_roots):
                audit_event("write-outside", args[0])
            elif not writing and not inside(args[0], read_roots) and not str(args[0]).startswith("/proc/"):
                audit_event("read-outside", args[0])
        elif event in ("os.kill", "os.killpg"):
            if args and args[0] not in (own, 0):
                audit_event("signal-other-process", f"{event}{tuple(args)}")
        elif event in ("subprocess.Popen", "os.system", "os.exec", "os.posix_spawn", "os.spawn", "os.fork",
                       "os.forkpty"):
            audit_event("start-process", f"{event} {args!r:.200}")
        elif event in ("socket.__new__", "socket.connect", "socket.bind", "socket.sendto"):
            audit_event("network", f"{event} {args!r:.200}")
        elif event in ("ctypes.dlopen", "ctypes.call_function", "ctypes.cdata"):
            audit_event("ctypes", f"{event}")
        elif event == "sys._getframe" or event == "object.__setattr__":
            pass  # too common in honest code to report
    return hook


def _reply(nonce, body):
    body["nonce"] = nonce
    protocol.send(REPLY_FD, body)


def serve(cmd_fd, reply_fd, audit_fd):
    """Answer the grader on these channels until it says exit (or goes away)."""
    global CMD_FD, REPLY_FD, AUDIT_FD
    CMD_FD, REPLY_FD, AUDIT_FD = cmd_fd, reply_fd, audit_fd
    signal.signal(signal.SIGINT, signal.default_int_handler)
    init = protocol.receive(CMD_FD)
    try:
        shell, enforced = _setup(init)
    except Exception as exc:
        _reply(init.get("nonce"), {"ready": False, "error": f"{type(exc).__name__}: {exc}"})
        return
    _reply(init.get("nonce"), {"ready": True, "enforced": {"abi": enforced.abi, "missing": enforced.missing()}})
    handles, by_id = {}, {}

    def handle(obj):
        key = id(obj)
        if key not in handles:
            hid = len(by_id) + 1
            handles[key] = hid
            by_id[hid] = obj
        return handles[key]

    out_limit = int(init.get("cell_output_limit", 100_000))
    while True:
        try:
            msg = protocol.receive(CMD_FD)
        except EOFError:
            return
        op, nonce = msg.get("op"), msg.get("nonce")
        if op == "run":
            out, err = _CappedStream(out_limit), _CappedStream(out_limit)
            saved = sys.stdout, sys.stderr
            sys.stdout, sys.stderr = out, err
            try:
                result = shell.run_cell(msg["code"], store_history=False)
                error = None
                exc = result.error_in_exec or result.error_before_exec
                if exc is not None:
                    error = {"ename": type(exc).__name__, "evalue": str(exc)[:2000],
                             "traceback": "".join(traceback.format_exception(type(exc), exc, exc.__traceback__))[-8000:]}
                value = None
                if result.result is not None:
                    try:
                        value = repr(result.result)[:out_limit]
                    except Exception as rexc:  # a student's object whose repr fails
                        value = f"<repr failed: {type(rexc).__name__}>"
            except KeyboardInterrupt:
                error, value = {"ename": "KeyboardInterrupt", "evalue": "interrupted", "traceback": ""}, None
            finally:
                sys.stdout, sys.stderr = saved
            _reply(nonce, {"stdout": out.text(), "stderr": err.text(), "dropped": out.dropped + err.dropped,
                           "result": value, "error": error})
        elif op == "get":
            name = msg.get("name", "")
            if name not in shell.user_ns or name.startswith("_"):
                _reply(nonce, {"missing": True})
                continue
            try:
                _reply(nonce, {"value": protocol.encode(shell.user_ns[name], handle)})
            except Exception as exc:
                _reply(nonce, {"value": {"__opaque__": f"unsendable value ({type(exc).__name__})"}})
        elif op == "call":
            fn = by_id.get(msg.get("id"))
            if fn is None:
                _reply(nonce, {"raised": {"type": "LookupError", "message": "no such function"}})
                continue
            saved = sys.stdout, sys.stderr
            sys.stdout, sys.stderr = _CappedStream(0), _CappedStream(0)  # printed values stay in the sandbox
            try:
                args = [protocol.decode(a) for a in msg.get("args", [])]
                kwargs = {str(k): protocol.decode(v) for k, v in msg.get("kwargs", {}).items()}
                value = fn(*args, **kwargs)
                encoded = protocol.encode(value, handle)
                body = {"value": encoded}
            except KeyboardInterrupt:
                body = {"raised": {"type": "TimeoutError", "message": "interrupted after the time limit"}}
            except BaseException as exc:  # SystemExit included: a student's exit is an answer that failed
                body = {"raised": {"type": type(exc).__name__, "message": str(exc)[:500]}}
            finally:
                sys.stdout, sys.stderr = saved
            _reply(nonce, body)
        elif op == "exit":
            return
        else:
            _reply(nonce, {"raised": {"type": "ProtocolError", "message": f"unknown op {op!r}"}})


if __name__ == "__main__":
    serve(*(int(x) for x in sys.argv[1:4]))
    os._exit(0)
