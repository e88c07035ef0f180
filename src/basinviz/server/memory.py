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


class _MallInfo2(ctypes.Structure):  # glibc >= 2.33 struct mallinfo2 (malloc.h)
    _fields_ = [(n, ctypes.c_size_t) for n in
                ("arena", "ordblks", "smblks", "hblks", "hblkhd", "usmblks", "fsmblks", "uordblks", "fordblks",
                 "keepcost")]


def _pymalloc_stats() -> dict:
    """pymalloc's arenas (1 MiB each on 3.10+) and the bytes of live blocks, from ``sys._debugmallocstats``."""
    import sys
    import tempfile

    out: dict = {}
    try:
        with tempfile.TemporaryFile("w+") as f:
            fd = os.dup(2)
            os.dup2(f.fileno(), 2)  # it prints to C stderr
            try:
                sys._debugmallocstats()
            finally:
                os.dup2(fd, 2)
                os.close(fd)
            f.seek(0)
            text = f.read()
    except (OSError, AttributeError):
        return out
    for line in text.splitlines():
        if line.startswith("# arenas allocated current"):
            out["py_arenas"] = int(line.split("=")[-1].replace(",", ""))
        elif line.startswith("# bytes in allocated blocks"):
            out["py_live_mb"] = round(int(line.split("=")[-1].replace(",", "")) / 2 ** 20, 1)
    return out


def breakdown() -> dict:
    """Where the server's memory is (MB; ``/api/health?memory=1``, benchmarks/bench_server_load.py):
    glibc malloc's live and free bytes in its arenas and its mmapped blocks, pymalloc's arenas and
    live blocks, the process-wide transition-topology table and memo caches."""
    from ..octree.boundary import template_cache
    from ..octree.topology_table import TABLE
    from ..octree.transition import memo_size

    mb = 2 ** 20
    out: dict = {"rss_mb": round(rss_bytes() / mb, 1)}
    global _libc
    try:
        if _libc is None:
            _libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6")
        fn = _libc.mallinfo2
        fn.restype = _MallInfo2
        m = fn()
        out.update(malloc_live_mb=round(m.uordblks / mb, 1), malloc_free_mb=round(m.fordblks / mb, 1),
                   malloc_mmap_mb=round(m.hblkhd / mb, 1))
    except (OSError, AttributeError):
        pass
    out.update(_pymalloc_stats())
    out.update(topology_rows=int(TABLE.arrays.hdr.shape[0]), topology_mb=round(TABLE.nbytes / mb, 1),
               cap_templates=template_cache(), topology_memo=memo_size())
    return out


def drop_caches() -> None:
    """Drop the process-wide memo caches sessions fill (rebuilt on demand, cheap against a session):
    the server calls it when its last session has closed, before ``trim()``, so the objects they
    hold do not pin heap pages and pymalloc arenas freed around them."""
    from ..mesh.junctions import face_interfaces
    from ..octree.boundary import template_cache
    from ..octree.transition import memo_size

    template_cache(clear=True)
    memo_size(clear=True)
    face_interfaces.cache_clear()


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
