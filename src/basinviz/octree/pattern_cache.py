"""Persistent memo of transition-cell topologies (§3.1.2, Fig. 4) across processes.

:func:`basinviz.octree.transition.pattern_topology` builds a transition cell's topology in
Python (0.2–0.5 ms per pattern; a level-8 Game3D session meets ~9 000 distinct patterns). This
module keeps every topology built so far in one ``.npz`` file next to the kernel cache
(``BASINVIZ_CACHE``, default ``~/.cache/basinviz/kernels``; ``BASINVIZ_PATTERN_CACHE`` overrides
the directory, ``off`` disables the disk cache), named after — and checked against — the sha256
of the sources that define the topologies (``octree/transition.py``, ``mesh/construct.py``,
``mesh/tables.py``): a code change starts a new file.

The file is read lazily once per process, straight into the process-wide topology table
(:mod:`basinviz.octree.topology_table`, whose columns are derived from these rows with numpy: no
per-pattern work), and the table's rows are what is saved. New topologies are saved by a daemon
thread once none has appeared for :data:`IDLE_SECONDS` (servers end by a signal, which skips
``atexit``) or :data:`SAVE_EVERY` have accumulated, and at exit, merged with whatever another
process saved meanwhile (under an ``flock`` where available), written to a temporary file and
moved in place with ``os.replace``: readers never see a partial file. A file that is unreadable,
truncated, of another format or source, or whose content digest or table shapes disagree is
ignored with a warning; its topologies are rebuilt as needed and the next save replaces it with
everything this process holds.
"""
from __future__ import annotations

import atexit
import contextlib
import hashlib
import os
import tempfile
import threading
import time
import warnings
from pathlib import Path

import numpy as np

FORMAT = 1
SAVE_EVERY = 2048  #: save after this many new patterns (and at exit)
IDLE_SECONDS = 2.0  #: save once no new pattern has appeared for this long (a session ended)
MAX_PATTERNS = 2_000_000  #: stop growing the file beyond this
_SOURCES = ("octree/transition.py", "octree/half_grid.py", "mesh/construct.py", "mesh/tables.py")
_PKG = Path(__file__).resolve().parent.parent
#: payload arrays (name, dtype, trailing shape) in file order
_FIELDS = (("pats", np.uint8, (26,)), ("ntri", np.int32, ()), ("tris", np.int16, (3,)), ("back", np.int16, ()),
           ("front", np.int16, ()), ("kind", np.uint8, ()), ("nse", np.int32, ()), ("se", np.uint8, ()),
           ("ncent", np.int32, ()), ("nmem", np.int32, ()), ("mem", np.int16, ()))


class PatternCacheError(ValueError):
    """A pattern cache file that must not be used (the message names why)."""


def source_key() -> str:
    """sha256 (hex) of the sources that define the topologies, and of this file's format."""
    h = hashlib.sha256(f"basinviz-patterns-{FORMAT}".encode())
    for rel in _SOURCES:
        h.update(rel.encode())
        h.update((_PKG / rel).read_bytes())
    return h.hexdigest()


def cache_file() -> Path | None:
    """The cache file for the current sources, or None when the disk cache is off."""
    env = os.environ.get("BASINVIZ_PATTERN_CACHE")
    if env is not None and env.strip().lower() in ("", "0", "off", "no", "false"):
        return None
    if env:
        d = Path(env).expanduser()
        d.mkdir(parents=True, exist_ok=True)
    else:
        from ..systems.codegen import cache_dir  # the kernel cache's location and override

        d = cache_dir()
    return d / f"patterns-{source_key()[:20]}.npz"


def _empty() -> dict:
    return {name: np.zeros((0, *tail), dt) for name, dt, tail in _FIELDS}


def _digest(arrs: dict, key: str) -> np.ndarray:
    h = hashlib.sha256(key.encode())
    for name, _, _ in _FIELDS:
        a = np.ascontiguousarray(arrs[name])
        h.update(name.encode())
        h.update(np.array(a.shape, np.int64).tobytes())
        h.update(a.tobytes())
    return np.frombuffer(h.digest(), np.uint8).copy()


def validate(arrs: dict) -> None:
    """Shapes, counts and value ranges of flat arrays (PatternCacheError naming the problem)."""
    from . import transition as tr

    for name, dt, tail in _FIELDS:
        a = arrs[name]
        if a.dtype != dt or a.shape[1:] != tail:
            raise PatternCacheError(f"array {name!r} has dtype {a.dtype} shape {a.shape}")
    n = arrs["pats"].shape[0]
    for cnt, flat in (("ntri", "tris"), ("nse", "se"), ("ncent", "nmem"), ("nmem", "mem")):
        c = arrs[cnt]
        if (cnt != "nmem" and c.shape != (n,)) or (c < 0).any():
            raise PatternCacheError(f"array {cnt!r} does not count {n} patterns")
        if int(c.sum(dtype=np.int64)) != arrs[flat].shape[0]:
            raise PatternCacheError(f"array {cnt!r} disagrees with the length of {flat!r}")
    if arrs["kind"].shape[0] != arrs["tris"].shape[0] or arrs["back"].shape[0] != arrs["tris"].shape[0] \
            or arrs["front"].shape[0] != arrs["tris"].shape[0]:
        raise PatternCacheError("triangle arrays disagree in length")
    tri_cent = np.repeat(arrs["ncent"], arrs["ntri"]).astype(np.int64)
    t = arrs["tris"].astype(np.int64)
    if (t < 0).any() or (t >= tr.CENT_V + tri_cent[:, None]).any():
        raise PatternCacheError("triangle vertex ids out of range")
    if (arrs["se"] >= tr.N_SUB).any() or (arrs["mem"] < 0).any() or (arrs["mem"] >= tr.CENT_V).any() \
            or (arrs["kind"] > 1).any():
        raise PatternCacheError("sub-edge, centroid member or kind values out of range")
    if np.unique(arrs["pats"].view(np.dtype((np.void, 26))).ravel()).shape[0] != n:
        raise PatternCacheError("duplicate patterns")


def read(path: Path, key: str) -> dict:
    """Validated flat arrays of a cache file (PatternCacheError when it must be ignored)."""
    try:
        with np.load(path, allow_pickle=False) as z:
            files = set(z.files)
            need = {"format", "key", "digest"} | {n for n, _, _ in _FIELDS}
            if not need <= files:
                raise PatternCacheError(f"missing arrays {sorted(need - files)}")
            fmt, fkey, dig = z["format"], z["key"], z["digest"]
            if fmt.shape != () or int(fmt) != FORMAT:
                raise PatternCacheError(f"format {fmt} is not {FORMAT}")
            if fkey.dtype != np.uint8 or fkey.tobytes().decode("ascii", "replace") != key:
                raise PatternCacheError("written by other sources")
            arrs = {n: z[n] for n, _, _ in _FIELDS}
    except PatternCacheError:
        raise
    except Exception as e:  # noqa: BLE001 — truncated zip, bad header, CRC error, …
        raise PatternCacheError(f"unreadable ({type(e).__name__}: {e})") from None
    if dig.dtype != np.uint8 or not np.array_equal(dig, _digest(arrs, key)):
        raise PatternCacheError("content digest mismatch")
    validate(arrs)
    return arrs


def write(path: Path, arrs: dict, key: str) -> None:
    """Write flat arrays atomically (temporary file in the same directory, then ``os.replace``)."""
    path = Path(path)
    fd, tmp = tempfile.mkstemp(prefix=path.name + ".", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as fh:
            np.savez(fh, format=np.array(FORMAT, np.int64), key=np.frombuffer(key.encode(), np.uint8),
                     digest=_digest(arrs, key), **arrs)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise


@contextlib.contextmanager
def _file_lock(path: Path):
    """Exclusive lock on ``path.lock`` (no-op where ``fcntl`` is missing): one merger at a time."""
    try:
        import fcntl
    except ImportError:  # pragma: no cover — not POSIX
        yield
        return
    with open(str(path) + ".lock", "a+b") as fh:
        fcntl.flock(fh.fileno(), fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(fh.fileno(), fcntl.LOCK_UN)


class PatternCache:
    """The disk side of the topology memo. With a table attached (:meth:`attach`, the process-wide
    :data:`~basinviz.octree.topology_table.TABLE`) the file seeds that table and the table's rows are
    saved; the cache itself then keeps no rows. Standalone, it serves :meth:`get` from the file."""

    def __init__(self, path=None, *, save_every: int = SAVE_EVERY, idle_seconds: float | None = IDLE_SECONDS):
        self._path_arg = path
        self.save_every = save_every
        self.idle_seconds = idle_seconds
        self._last_add = 0.0
        self._saver = None
        self._lock = threading.RLock()
        self._resolved = False
        self._loaded = False
        self.path: Path | None = None
        self.key = ""
        self.table = None  #: the TopologyTable seeded from and saved to this file (or None)
        #: (index pattern -> row, flat arrays, offsets): one tuple, replaced whole, so a reader in
        #: another thread never pairs a row number with another version's arrays (standalone only)
        self._snap = ({}, _empty(), None)
        self.new: dict = {}  # pattern -> Topology built outside the table, not yet saved
        self.load_seconds = 0.0
        self._atexit = False

    def attach(self, table) -> None:
        """Seed ``table`` from the file (``table.ids`` calls :meth:`load_rows`) and save its rows."""
        self.table = table

    # ------------------------------------------------------------------ load
    def _resolve(self):
        if self._resolved:
            return
        with self._lock:
            if self._resolved:
                return
            try:
                self.path = Path(self._path_arg) if self._path_arg is not None else cache_file()
                self.key = source_key()
            except OSError as e:
                warnings.warn(f"pattern cache disabled: {e}", RuntimeWarning, stacklevel=4)
                self.path = None
            self._resolved = True

    def load_rows(self) -> dict | None:
        """Validated flat rows of the file, or None (no file, cache off, or unusable: warned)."""
        t0 = time.perf_counter()
        self._resolve()
        arrs = None
        if self.path is not None and self.path.exists():
            try:
                arrs = read(self.path, self.key)
            except PatternCacheError as e:
                warnings.warn(f"ignoring pattern cache {self.path}: {e} (its topologies are rebuilt and the file "
                              "replaced at the next save)", RuntimeWarning, stacklevel=3)
        self.load_seconds = time.perf_counter() - t0
        return arrs

    def load(self) -> "PatternCache":
        """Load the file now (else on first use); returns self."""
        self._ensure()
        return self

    def _ensure(self):
        """The file's rows as this cache's own snapshot (standalone only: else the table holds them)."""
        with self._lock:
            if not self._loaded:
                arrs = self.load_rows() if self.table is None else None
                if arrs is not None:
                    self._set(arrs)
                self._loaded = True

    def _set(self, arrs: dict):
        p = arrs["pats"].tobytes()
        index = {p[i:i + 26]: k for k, i in enumerate(range(0, len(p), 26))}
        offs = {}
        for cnt in ("ntri", "nse", "ncent", "nmem"):
            o = np.zeros(arrs[cnt].shape[0] + 1, np.int64)
            np.cumsum(arrs[cnt], out=o[1:])
            offs[cnt] = o
        self._snap = (index, arrs, offs)

    index = property(lambda self: self._snap[0])
    arrs = property(lambda self: self._snap[1])

    def get(self, pattern: bytes):
        """The cached Topology of ``pattern`` (rebuilt from its rows), or None."""
        topo = self.new.get(pattern)
        if topo is not None:
            return topo
        if self.table is not None:
            return self.table.topology(pattern)
        self._ensure()
        index, a, o = self._snap
        k = index.get(pattern)
        if k is None:
            return None
        from .transition import Topology

        t0, t1 = o["ntri"][k], o["ntri"][k + 1]
        s0, s1 = o["nse"][k], o["nse"][k + 1]
        c0, c1 = o["ncent"][k], o["ncent"][k + 1]
        mo, nm = o["nmem"], a["nmem"]
        return Topology(
            tris=a["tris"][t0:t1].astype(np.int64), back=a["back"][t0:t1].astype(np.int64),
            front=a["front"][t0:t1].astype(np.int64), kind=a["kind"][t0:t1].copy(),
            centroid_of=tuple(a["mem"][mo[j]:mo[j] + nm[j]].astype(np.int64) for j in range(c0, c1)),
            subedges=a["se"][s0:s1].astype(np.int64))

    # ------------------------------------------------------------------ save
    def add(self, pattern: bytes, topo) -> None:
        """Record a topology built outside the table (saved every ``save_every`` and at exit)."""
        self._resolve()
        if self.path is None or len(pattern) != 26:
            return
        with self._lock:
            if len(self.new) < MAX_PATTERNS:
                self.new[pattern] = topo
        self.touch()

    def _unsaved(self) -> int:
        return len(self.new) + (self.table.dirty if self.table is not None else 0)

    def touch(self) -> None:
        """New topologies exist (here or in the table): schedule a save (idle saver, every
        ``save_every``, at exit)."""
        self._resolve()
        if self.path is None:
            return
        with self._lock:
            self._last_add = time.monotonic()
            if not self._atexit:
                atexit.register(self._save_at_exit)
                self._atexit = True
            if self.idle_seconds is not None and self._saver is None:
                self._saver = threading.Thread(target=self._save_when_idle, name="pattern-cache-saver", daemon=True)
                self._saver.start()
            # with a saver thread the big saves happen there too, not in the (refining) caller
            due = self._saver is None and self._unsaved() >= self.save_every
        if due:
            self.save()

    def _save_when_idle(self):
        while True:
            time.sleep(self.idle_seconds)
            with self._lock:
                if not self._unsaved():
                    self._saver = None
                    return
                idle = time.monotonic() - self._last_add >= self.idle_seconds or self._unsaved() >= self.save_every
            if idle and not self._save_at_exit():
                with self._lock:
                    self.path, self._saver = None, None  # e.g. a read-only cache dir: stop trying
                return

    def _save_at_exit(self) -> bool:
        try:
            self.save()
            return True
        except Exception as e:  # noqa: BLE001 — never fail an exit (or a session) over a cache
            warnings.warn(f"could not save pattern cache: {e}", RuntimeWarning)
            return False

    def save(self) -> int:
        """Merge the new topologies (and the attached table's rows) into the file, with whatever
        another process added; returns the number of patterns in the file afterwards (0 when the
        cache is off or nothing is new)."""
        self._resolve()
        if self.path is None or not self._unsaved():
            return 0
        # the table's rows first, outside this lock (the table takes this lock while seeding)
        rows, dirty = self.table.rows() if self.table is not None else (None, 0)
        with self._lock:
            if self.path is None or not (self.new or dirty):
                return 0
            from .topology_table import flatten

            ours = _union(_cast(rows) if rows is not None else self.arrs, _cast(flatten(self.new.items())))
            with _file_lock(self.path):
                disk = None
                if self.path.exists():
                    try:
                        disk = read(self.path, self.key)
                    except PatternCacheError as e:
                        warnings.warn(f"replacing pattern cache {self.path}: {e}", RuntimeWarning)
                merged = _union(disk if disk is not None else _empty(), ours)
                if merged["pats"].shape[0] > MAX_PATTERNS:  # stop growing the file
                    merged = _rows(merged, np.arange(merged["pats"].shape[0]) < MAX_PATTERNS)
                write(self.path, merged, self.key)
            if self.table is None and self._loaded:
                self._set(merged)
            self.new = {}
        if self.table is not None:
            self.table.saved(dirty)
        return merged["pats"].shape[0]


def _cast(arrs: dict) -> dict:
    """Flat rows in the file's dtypes."""
    return {name: np.ascontiguousarray(arrs[name], dt).reshape(-1, *tail) for name, dt, tail in _FIELDS}


def _rows(arrs: dict, keep: np.ndarray) -> dict:
    """The patterns ``keep`` (bool mask) of flat arrays, still flat."""
    out = {"pats": arrs["pats"][keep]}
    per = {"ntri": ("tris", "back", "front", "kind"), "nse": ("se",)}
    for cnt, flats in per.items():
        out[cnt] = arrs[cnt][keep]
        m = np.repeat(keep, arrs[cnt])
        for f in flats:
            out[f] = arrs[f][m]
    out["ncent"] = arrs["ncent"][keep]
    cm = np.repeat(keep, arrs["ncent"])
    out["nmem"] = arrs["nmem"][cm]
    out["mem"] = arrs["mem"][np.repeat(cm, arrs["nmem"])]
    return out


def _union(a: dict, b: dict) -> dict:
    """``a`` followed by the patterns of ``b`` that ``a`` lacks."""
    if b["pats"].shape[0] == 0:
        return a
    pa = a["pats"].tobytes()
    have = {pa[i:i + 26] for i in range(0, len(pa), 26)}
    pb = b["pats"].tobytes()
    keep = np.array([pb[i:i + 26] not in have for i in range(0, len(pb), 26)], bool)
    if not keep.any():
        return a
    b = _rows(b, keep)
    return {name: np.concatenate([a[name], b[name]]) for name, _, _ in _FIELDS}


#: the process-wide cache under ``transition.pattern_topology``
CACHE = PatternCache()


def save_pattern_cache() -> int:
    """Save the topologies built so far in this process (e.g. after a session); see :class:`PatternCache`."""
    return CACHE.save()
