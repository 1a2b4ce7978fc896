"""A seccomp filter: no new sockets of any kind inside a sandbox.

Landlock (see ``landlock``) stops TCP connections and scopes abstract Unix sockets, but a process
could still send UDP datagrams, or connect to a Unix socket that has a name in the file system
(connecting needs no write access). Grading needs no socket at all: the sandbox talks to the
grader over pipes it inherited. So this filter makes ``socket(2)`` fail with ``EACCES`` for every
address family, and refuses ``io_uring_setup(2)`` (io_uring can open sockets without calling
``socket``) and every system call made through a foreign ABI (32-bit ``int 0x80`` or x32 on
x86-64, which would otherwise reach ``socketcall``). ``socketpair(2)`` stays allowed: a connected
pair reaches nothing outside the process.

The filter is a classic BPF program handed to ``prctl(PR_SET_SECCOMP)``; like Landlock it holds
for the process and every child it makes, and cannot be lifted.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import errno
import platform

_PR_SET_NO_NEW_PRIVS, _PR_SET_SECCOMP, _SECCOMP_MODE_FILTER = 38, 22, 2
_RET_ALLOW, _RET_ERRNO = 0x7FFF0000, 0x00050000
_LD_W_ABS, _JEQ_K, _JGE_K, _RET_K = 0x20, 0x15, 0x35, 0x06
_X32_BIT = 0x40000000

# machine -> (audit arch, socket, io_uring_setup)
_ARCH = {
    "x86_64": (0xC000003E, 41, 425),
    "aarch64": (0xC00000B7, 198, 425),
}


class _SockFilter(ctypes.Structure):
    _fields_ = [("code", ctypes.c_uint16), ("jt", ctypes.c_uint8), ("jf", ctypes.c_uint8), ("k", ctypes.c_uint32)]


class _SockFprog(ctypes.Structure):
    _fields_ = [("len", ctypes.c_uint16), ("filter", ctypes.POINTER(_SockFilter))]


def supported() -> bool:
    """Whether this machine's architecture has a filter here."""
    return platform.machine() in _ARCH


def program(machine: str | None = None) -> list[tuple[int, int, int, int]]:
    """The filter as (code, jt, jf, k) instructions, for the given (default: this) machine."""
    arch, nr_socket, nr_uring = _ARCH[machine or platform.machine()]
    deny = _RET_ERRNO | errno.EACCES
    prog = [
        (_LD_W_ABS, 0, 0, 4),               # A = seccomp_data.arch
        (_JEQ_K, 1, 0, arch),               # native ABI: go on
        (_RET_K, 0, 0, deny),               # a foreign ABI: refused
        (_LD_W_ABS, 0, 0, 0),               # A = seccomp_data.nr
        (_JGE_K, 3, 0, _X32_BIT),           # x32 system calls: refused
        (_JEQ_K, 2, 0, nr_socket),
        (_JEQ_K, 1, 0, nr_uring),
        (_RET_K, 0, 0, _RET_ALLOW),
        (_RET_K, 0, 0, deny),
    ]
    return prog


def apply() -> bool:
    """Install the filter on this process for good; False when this machine has none."""
    if not supported():
        return False
    prog = program()
    filters = (_SockFilter * len(prog))(*[_SockFilter(*ins) for ins in prog])
    fprog = _SockFprog(len(prog), filters)
    libc = ctypes.CDLL(ctypes.util.find_library("c") or None, use_errno=True)
    libc.prctl.argtypes = [ctypes.c_int, ctypes.c_ulong, ctypes.c_void_p, ctypes.c_ulong, ctypes.c_ulong]
    if libc.prctl(_PR_SET_NO_NEW_PRIVS, 1, None, 0, 0) != 0:
        raise OSError(ctypes.get_errno(), "prctl(PR_SET_NO_NEW_PRIVS) failed")
    if libc.prctl(_PR_SET_SECCOMP, _SECCOMP_MODE_FILTER, ctypes.cast(ctypes.pointer(fprog), ctypes.c_void_p), 0, 0) != 0:
        raise OSError(ctypes.get_errno(), "prctl(PR_SET_SECCOMP) failed")
    return True

