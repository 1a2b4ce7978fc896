"""Landlock (Linux >= 5.13): let a process read only listed paths, write only its scratch folder,
open no TCP connection and signal no process outside itself.

The PyPI package ``landlock`` covers file-system rules only; the grader also needs the network
rules (ABI 4) and signal scoping (ABI 6), so this binds the three system calls directly.
Every restriction is applied only as far as the running kernel supports it, and ``apply``
reports what was enforced.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import os
from dataclasses import dataclass

_SYS_CREATE_RULESET, _SYS_ADD_RULE, _SYS_RESTRICT_SELF = 444, 445, 446  # the same on every architecture
_CREATE_RULESET_VERSION = 1
_RULE_PATH_BENEATH = 1
_PR_SET_NO_NEW_PRIVS = 38

_FS = {  # access right -> first ABI that knows it
    "execute": (1 << 0, 1), "write_file": (1 << 1, 1), "read_file": (1 << 2, 1), "read_dir": (1 << 3, 1),
    "remove_dir": (1 << 4, 1), "remove_file": (1 << 5, 1), "make_char": (1 << 6, 1), "make_dir": (1 << 7, 1),
    "make_reg": (1 << 8, 1), "make_sock": (1 << 9, 1), "make_fifo": (1 << 10, 1), "make_block": (1 << 11, 1),
    "make_sym": (1 << 12, 1), "refer": (1 << 13, 2), "truncate": (1 << 14, 3), "ioctl_dev": (1 << 15, 5),
}
_FILE_ONLY = ("execute", "write_file", "read_file", "truncate", "ioctl_dev")
_NET_BIND_TCP, _NET_CONNECT_TCP = 1 << 0, 1 << 1
_SCOPE_ABSTRACT_UNIX, _SCOPE_SIGNAL = 1 << 0, 1 << 1


class _RulesetAttr(ctypes.Structure):
    _fields_ = [("handled_access_fs", ctypes.c_uint64), ("handled_access_net", ctypes.c_uint64),
                ("scoped", ctypes.c_uint64)]


class _PathBeneathAttr(ctypes.Structure):
    _pack_ = 1
    _fields_ = [("allowed_access", ctypes.c_uint64), ("parent_fd", ctypes.c_int32)]


def _libc():
    return ctypes.CDLL(ctypes.util.find_library("c") or None, use_errno=True)


def abi_version() -> int:
    """The Landlock ABI of the running kernel, 0 when Landlock is unavailable."""
    try:
        libc = _libc()
        libc.syscall.restype = ctypes.c_long
        v = libc.syscall(_SYS_CREATE_RULESET, None, ctypes.c_size_t(0), ctypes.c_uint32(_CREATE_RULESET_VERSION))
    except (OSError, AttributeError):
        return 0
    return max(int(v), 0)


def _mask(abi: int, names) -> int:
    return sum(bit for name, (bit, since) in _FS.items() if name in names and since <= abi)


@dataclass
class Enforced:
    """What ``apply`` managed to enforce on this kernel."""

    abi: int
    files: bool
    network: bool
    signals: bool
    sockets: bool = False  # set by the seccomp filter, which closes what Landlock leaves open

    def missing(self) -> list[str]:
        return [what for what, ok in (("file access", self.files), ("network", self.network),
                                       ("signals to other processes", self.signals),
                                       ("other sockets (UDP, Unix)", self.sockets)) if not ok]


def apply(read_paths, write_paths) -> Enforced:
    """Restrict this process (and every child it makes) for good.

    Parameters
    ----------
    read_paths : iterable of str
        Files and directories (with everything beneath) that may be read and executed.
    write_paths : iterable of str
        Directories beneath which anything may be created, written and removed.
    """
    abi = abi_version()
    if abi < 1:
        return Enforced(0, False, False, False)
    libc = _libc()
    libc.syscall.restype = ctypes.c_long
    handled_fs = _mask(abi, _FS)
    attr = _RulesetAttr(handled_fs, _NET_BIND_TCP | _NET_CONNECT_TCP if abi >= 4 else 0,
                        _SCOPE_ABSTRACT_UNIX | _SCOPE_SIGNAL if abi >= 6 else 0)
    size = 8 if abi < 4 else (16 if abi < 6 else 24)
    fd = libc.syscall(_SYS_CREATE_RULESET, ctypes.byref(attr), ctypes.c_size_t(size), ctypes.c_uint32(0))
    if fd < 0:
        raise OSError(ctypes.get_errno(), "landlock_create_ruleset failed")
    try:
        read_dir = _mask(abi, ("execute", "read_file", "read_dir"))
        read_file = _mask(abi, ("execute", "read_file"))
        write_dir = handled_fs
        write_file = _mask(abi, _FILE_ONLY)
        for paths, dir_rights, file_rights in ((read_paths, read_dir, read_file), (write_paths, write_dir, write_file)):
            for path in paths:
                try:
                    pfd = os.open(path, os.O_PATH | os.O_CLOEXEC)
                except OSError:
                    continue  # a path this machine does not have
                try:
                    rights = dir_rights if os.path.isdir(path) else file_rights
                    rule = _PathBeneathAttr(rights, pfd)
                    if libc.syscall(_SYS_ADD_RULE, ctypes.c_int(fd), ctypes.c_int(_RULE_PATH_BENEATH),
                                    ctypes.byref(rule), ctypes.c_uint32(0)) < 0:
                        raise OSError(ctypes.get_errno(), f"landlock_add_rule failed for {path}")
                finally:
                    os.close(pfd)
        if libc.prctl(_PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0) != 0:
            raise OSError(ctypes.get_errno(), "prctl(PR_SET_NO_NEW_PRIVS) failed")
        if libc.syscall(_SYS_RESTRICT_SELF, ctypes.c_int(fd), ctypes.c_uint32(0)) < 0:
            raise OSError(ctypes.get_errno(), "landlock_restrict_self failed")
    finally:
        os.close(fd)
    return Enforced(abi, True, abi >= 4, abi >= 6)
