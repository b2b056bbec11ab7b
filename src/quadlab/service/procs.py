"""Process hygiene: a child process dies with its parent (Linux ``PR_SET_PDEATHSIG``).

After ``kill -9`` of ``quadlab serve`` no worker may keep serving or keep the port (issue 7).
"""
from __future__ import annotations

import ctypes
import os
import signal
import sys

PR_SET_PDEATHSIG = 1


def die_with_parent(sig: int = signal.SIGKILL) -> bool:
    """Ask the kernel to send ``sig`` to this process when the thread that started it ends.

    Returns False where the call does not exist (not Linux). If the parent is already gone (the
    process was re-parented before the call), exits at once.
    """
    if not sys.platform.startswith("linux"):  # pragma: no cover
        return False
    parent = os.getppid()
    libc = ctypes.CDLL(None, use_errno=True)
    if libc.prctl(PR_SET_PDEATHSIG, int(sig), 0, 0, 0) != 0:  # pragma: no cover
        return False
    if os.getppid() != parent:
        os._exit(1)
    return True
