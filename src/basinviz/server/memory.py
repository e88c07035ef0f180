"""Memory accounting of sessions: resident set size, change-set sizes, returning freed memory.

glibc keeps freed heap pages of long-lived processes (and raises its mmap threshold after the
first large frees), so a server's RSS stays at its peak after sessions end; ``trim()`` runs a
garbage collection and ``malloc_trim(0)`` to give the pages back (a no-op elsewhere).
"""
from __future__ import annotations

import ctypes
import ctypes.util
import dataclasses
import gc
import os

import numpy as np

_libc = None


def rss_bytes(pid: int | None = None) -> int:
    """Resident set size of a process (this one by default) from ``/proc``; 0 where unavailable."""
    try:
        with open(f"/proc/{pid or 'self'}/statm") as fh:
            return int(fh.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")
    except (OSError, ValueError, IndexError):
        return 0


def trim() -> None:
    """Collect garbage and return free heap memory to the system (glibc ``malloc_trim``)."""
    global _libc
    gc.collect()
    try:
        if _libc is None:
            _libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6")
        _libc.malloc_trim(0)
    except (OSError, AttributeError):
        pass


def arrays_nbytes(obj, *, depth: int = 4) -> int:
    """Bytes of the numpy arrays (owning their data) and byte strings reachable from ``obj`` through
    attributes, lists, tuples and dict values, ``depth`` levels deep (e.g. a codec stream's state)."""
    seen: set[int] = set()

    def walk(o, d):
        if id(o) in seen or d < 0:
            return 0
        seen.add(id(o))
        if isinstance(o, np.ndarray):
            return o.nbytes if o.base is None else 0
        if isinstance(o, (bytes, bytearray)):
            return len(o)
        if isinstance(o, (list, tuple)):
            return sum(walk(v, d - 1) for v in o)
        if isinstance(o, dict):
            return sum(walk(v, d - 1) for v in o.values())
        attrs = getattr(o, "__dict__", None)
        if attrs is not None and not isinstance(o, type):
            return sum(walk(v, d - 1) for v in attrs.values())
        return 0
    return walk(obj, depth)


M_MMAP_THRESHOLD, M_ARENA_MAX = -3, -8  # glibc mallopt parameters (malloc.h)
MMAP_THRESHOLD = 1 << 20  #: allocations of at least this many bytes get their own mapping (freed at once)
ARENAS = 2  #: malloc arenas shared by the server's threads


def tune_malloc(*, mmap_threshold: int = MMAP_THRESHOLD, arenas: int = ARENAS) -> dict:
    """Make a long-lived server give freed memory back (glibc only; call before threads start).

    glibc raises its mmap threshold up to 32 MB after the first large frees, so a session's numpy
    arrays end up in heap arenas — one per thread, up to 8 per core — where ``malloc_trim`` cannot
    return what live small blocks pin. A fixed threshold keeps arrays of ``mmap_threshold`` bytes
    and more in their own mappings (returned on free), and ``arenas`` bounds the arenas. A setting
    given in the environment (``MALLOC_MMAP_THRESHOLD_``, ``MALLOC_ARENA_MAX``) is left alone.
    Returns what was set."""
    global _libc
    done: dict = {}
    try:
        if _libc is None:
            _libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6")
        mallopt = _libc.mallopt
    except (OSError, AttributeError):
        return done
    for env, param, value in (("MALLOC_MMAP_THRESHOLD_", M_MMAP_THRESHOLD, mmap_threshold),
                              ("MALLOC_ARENA_MAX", M_ARENA_MAX, arenas)):
        if env not in os.environ and value and mallopt(param, int(value)) == 1:
            done[env] = int(value)
    return done


def changes_nbytes(cs) -> int:
    """Bytes held by the numpy arrays of a change set (any dataclass of arrays)."""
    if cs is None or not dataclasses.is_dataclass(cs):
        return 0
    return sum(v.nbytes for f in dataclasses.fields(cs) if isinstance(v := getattr(cs, f.name), np.ndarray))


def session_nbytes(engine, pending) -> int:
    """Memory a session holds that grows with its work: the engine's (``RefinerEngine.nbytes``:
    octree, known labels, the stream's encoded frames; other engines: their refiner's ``nbytes``)
    and the change sets not yet sent (``pending``: ``(seq, change set)`` pairs)."""
    held = getattr(engine, "nbytes", None)
    if held is None:
        held = getattr(getattr(engine, "refiner", None), "nbytes", 0)
    return int(held or 0) + sum(changes_nbytes(c) for _, c in list(pending))
