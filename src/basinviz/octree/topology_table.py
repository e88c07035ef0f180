"""The process-wide table of transition-cell topologies (§3.1.2, Fig. 4), flattened for array readers.

A transition cell is triangulated from its normalised sample *pattern* (26 label-rank bytes,
:data:`~basinviz.octree.transition.SAMPLE_G` order) by the constructive build behind
:func:`~basinviz.octree.transition.pattern_topology` (normative). :data:`TABLE` keeps every topology
this process has met in one set of append-only arrays, read by the octree mesher
(:mod:`basinviz.octree.surface`, vectorised gathers) and by the codec's numba kernels (implied
transition cells, docs/FORMAT.md §4.4); :mod:`basinviz.octree.pattern_cache` seeds it from disk and
persists the rows it adds.

Snapshot :class:`Tables` (a pattern's id is its row; ``K`` triangles, ``S`` sub-edges, ``J`` loop
centroids overall):

* ``hdr int64[n,6]``: ntri (``-1``: the pattern has no topology, e.g. corrupt codec input), tri_off,
  nse, se_off, ncent, cent_off;
* ``tri int64[K,6]``: local vertex ids v0 v1 v2, back rank, front rank (``-4`` not defined), kind;
* ``se int64[S]``: sub-edge ids (ascending per pattern); ``se_local uint8[n,60]``: sub-edge id → its
  index in the pattern's list; ``cent int64[J,2]``: nmem, mem_off; ``mem int64``: member vertex ids;
* ``check bool[n]``: centroids that must be kept off other triangles' edges (surface.py);
* ``pats uint8[n,26]``, ``hs int64``: open-addressing pattern → id hash (``-1`` empty, for numba).

Thread safety: :meth:`TopologyTable.ids` grows the table under one lock, writing new rows past
the end of every published array (capacity grows 1.5×; old rows never change), then publishes a
new snapshot whole, and only then the new patterns' ids: an id from ``ids()`` is valid in the
snapshot read after it.
"""
from __future__ import annotations

import threading
from typing import NamedTuple

import numpy as np
from numba import njit

from . import transition as tr
from .pattern_cache import CACHE

NTRI, TRI_OFF, NSE, SE_OFF, NCENT, CENT_OFF = range(6)  #: ``hdr`` columns


class Tables(NamedTuple):
    """One consistent snapshot of the table (see the module docstring)."""

    hdr: np.ndarray
    tri: np.ndarray
    se: np.ndarray
    cent: np.ndarray
    mem: np.ndarray
    pats: np.ndarray
    hs: np.ndarray
    se_local: np.ndarray
    check: np.ndarray


def _empty() -> Tables:
    z = np.zeros
    return Tables(z((0, 6), np.int64), z((0, 6), np.int64), z(0, np.int64), z((0, 2), np.int64), z(0, np.int64),
                  z((0, 26), np.uint8), np.full(64, -1, np.int64), z((0, tr.N_SUB), np.uint8), z(0, bool))


def flatten(items) -> dict:
    """Flat rows (the pattern cache's file layout, int64) of ``[(pattern bytes, Topology or None), …]``;
    ``None`` (no topology) gives an empty row."""
    pats, ntri, tris, back, front, kind, nse, se, ncent, nmem, mem = ([] for _ in range(11))
    for p, t in items:
        pats.append(p)
        if t is None:
            ntri.append(0)
            nse.append(0)
            ncent.append(0)
            continue
        ntri.append(t.tris.shape[0])
        tris.append(t.tris.reshape(-1, 3))
        back.append(t.back)
        front.append(t.front)
        kind.append(t.kind)
        nse.append(t.subedges.size)
        se.append(t.subedges)
        ncent.append(len(t.centroid_of))
        nmem.extend(c.size for c in t.centroid_of)
        mem.extend(t.centroid_of)

    def cat(parts, tail=(), dt=np.int64):
        return np.concatenate(parts).astype(dt, copy=False) if parts else np.zeros((0, *tail), dt)

    n = np.array
    return dict(pats=np.frombuffer(b"".join(pats), np.uint8).reshape(-1, 26), ntri=n(ntri, np.int64),
                tris=cat(tris, (3,)), back=cat(back), front=cat(front), kind=cat(kind, dt=np.uint8),
                nse=n(nse, np.int64), se=cat(se), ncent=n(ncent, np.int64), nmem=n(nmem, np.int64), mem=cat(mem))


def _starts(counts: np.ndarray, base: int) -> np.ndarray:
    counts = np.asarray(counts, np.int64)
    return base + np.cumsum(counts) - counts


def expand(counts: np.ndarray):
    """(owner, local index) of every item of a ragged layout with ``counts`` items per owner."""
    counts = np.asarray(counts, np.int64)
    own = np.repeat(np.arange(counts.size), counts)
    return own, np.arange(own.size) - _starts(counts, 0)[own]


@njit(cache=True)
def pattern_hash(pat, mask):
    h = np.uint64(0xCBF29CE484222325)
    for j in range(26):
        h = (h ^ np.uint64(pat[j])) * np.uint64(0x100000001B3)
    return np.int64(h >> np.uint64(11)) & mask


@njit(cache=True)
def pattern_find(hs, pats, pat):
    """Id of pattern ``pat`` (uint8[26]) in a snapshot's ``hs``/``pats``, or -1."""
    mask = hs.shape[0] - 1
    s = pattern_hash(pat, mask)
    while hs[s] != -1:
        u = hs[s]
        same = True
        for j in range(26):
            if pats[u, j] != pat[j]:
                same = False
                break
        if same:
            return u
        s = (s + 1) & mask
    return -1


@njit(cache=True)
def _insert(hs, pats, u0, u1):
    mask = hs.shape[0] - 1
    for u in range(u0, u1):
        s = pattern_hash(pats[u], mask)
        while hs[s] != -1:
            s = (s + 1) & mask
        hs[s] = u


class TopologyTable:
    """Every transition topology met so far (see the module docstring). ``cache``: a
    :class:`~basinviz.octree.pattern_cache.PatternCache` attached to this table (the process-wide
    :data:`TABLE` has :data:`~basinviz.octree.pattern_cache.CACHE`): its file seeds the table on
    first use and it saves the rows built here; without one the table starts empty, in memory."""

    def __init__(self, *, cache=None):
        self.index: dict = {}  #: pattern bytes -> id (published after the rows)
        self.arrays: Tables = _empty()  #: the current snapshot, replaced whole
        self._lock = threading.Lock()
        self._disk = cache
        self._seeded = cache is None
        if cache is not None:
            cache.attach(self)
        self.dirty = 0  #: rows built here since the last save
        self._bufs: dict = {}  # field -> buffer the snapshot's arrays are leading views of

    def __getattr__(self, name):  # snapshot fields as attributes (hdr, tri, …); one field per read
        if name in Tables._fields:
            return getattr(self.arrays, name)
        raise AttributeError(name)

    @property
    def nbytes(self) -> int:
        """Bytes the table holds: its row buffers (with their spare capacity) and hash."""
        return sum(b.nbytes for b in self._bufs.values()) + int(self.arrays.hs.nbytes)

    def ids(self, patterns, *, strict: bool = False) -> np.ndarray:
        """Ids of the given pattern byte strings, adding the new ones. ``strict``: a pattern without
        a topology raises the build's error (the mesher); otherwise its row has ``ntri = -1`` (codec)."""
        index = self.index
        if any(p not in index for p in patterns):
            with self._lock:
                self._seed()
                new = [p for p in dict.fromkeys(patterns) if p not in index]
                if new:
                    self._extend(new)
            if new and self._disk is not None:
                self._disk.touch()  # outside the lock (the saver takes it to export the rows)
        out = np.array([index[p] for p in patterns], np.int64)
        if strict and out.size:
            bad = np.flatnonzero(self.arrays.hdr[out, NTRI] < 0)
            if bad.size:
                p = patterns[int(bad[0])]
                tr.build_topology(np.frombuffer(p, np.uint8))  # raises the build's own error
                raise ValueError(f"transition pattern {bytes(p).hex()} has no topology")
        return out

    def _seed(self):
        """Under the lock: the disk cache's rows first (once)."""
        if self._seeded:
            return
        self._seeded = True
        rows = self._disk.load_rows()
        if rows is not None and rows["pats"].shape[0]:
            self._append(rows, np.zeros(rows["pats"].shape[0], bool))

    def _extend(self, patterns):
        pending = self._disk.new if self._disk is not None else {}  # built by direct pattern_topology calls
        items, bad = [], []
        for p in patterns:
            topo = pending.get(p)
            if topo is None:
                try:
                    topo = tr.build_topology(np.frombuffer(p, np.uint8))
                except Exception:  # noqa: BLE001 — not a valid pattern (corrupt codec input)
                    topo = None
            items.append((p, topo))
            bad.append(topo is None)
        bad = np.array(bad, bool)
        self._append(flatten(items), bad)
        self.dirty += int((~bad).sum())

    def _append(self, f: dict, bad: np.ndarray):
        """Append flat rows ``f`` (``bad``: rows without a topology) and publish them."""
        o = self.arrays
        n0, m = o.hdr.shape[0], f["pats"].shape[0]
        hdr = np.column_stack([np.where(bad, -1, f["ntri"]), _starts(f["ntri"], o.tri.shape[0]), f["nse"],
                               _starts(f["nse"], o.se.shape[0]), f["ncent"], _starts(f["ncent"], o.cent.shape[0])])
        tri = np.column_stack([f["tris"], f["back"], f["front"], f["kind"]])
        cent = np.column_stack([f["nmem"], _starts(f["nmem"], o.mem.shape[0])])
        loc = np.zeros((m, tr.N_SUB), np.uint8)  # sub-edge id -> index in its pattern's list
        own, k = expand(f["nse"])
        loc[own, f["se"]] = k
        no_cent = np.bincount(expand(f["ntri"])[0], (f["tris"] < tr.CENT_V).all(axis=1), minlength=m) > 0
        check = (f["ncent"] >= 2) | ((f["ncent"] == 1) & no_cent)
        new = dict(hdr=hdr, tri=tri, se=f["se"], cent=cent, mem=f["mem"], pats=f["pats"], se_local=loc, check=check)
        views = {k: self._grow(k, getattr(o, k), v) for k, v in new.items()}
        n = n0 + m
        if 2 * n > o.hs.shape[0]:
            size = o.hs.shape[0]
            while 2 * n > size:
                size *= 4
            hs = np.full(size, -1, np.int64)
            _insert(hs, views["pats"], 0, n)
        else:
            hs = o.hs.copy()  # never mutate a table a reader may hold
            _insert(hs, views["pats"], n0, n)
        self.arrays = Tables(hs=hs, **views)
        pb = f["pats"].tobytes()
        for i in range(m):  # publish last: the snapshot already holds these rows
            self.index[pb[26 * i:26 * i + 26]] = n0 + i

    def _grow(self, name: str, old: np.ndarray, rows: np.ndarray) -> np.ndarray:
        """``old`` + ``rows`` as a view of a buffer with spare capacity (1/8 more when full: a
        table seeded with ~65 k rows from the disk cache grows by a few hundred rows a session, and
        1.5× would keep ~12 MB of it unused for good): the rows are written past every published
        view, so no reader sees them change."""
        buf = self._bufs.get(name)
        n, k = old.shape[0], rows.shape[0]
        if buf is None or n + k > buf.shape[0]:
            grown = np.empty((max(n + n // 8, n + k, 256), *old.shape[1:]), old.dtype)
            grown[:n] = old
            self._bufs[name] = buf = grown
        buf[n:n + k] = rows
        return buf[:n + k]

    def rows(self) -> tuple[dict, int]:
        """(flat rows of every pattern that has a topology, in the file layout; rows built since the
        last save), taken under the lock; :meth:`saved` with that count after writing them."""
        with self._lock:
            a, dirty = self.arrays, self.dirty
        ok = a.hdr[:, NTRI] >= 0
        h = a.hdr[ok]
        t = a.tri[np.repeat(ok, np.maximum(a.hdr[:, NTRI], 0))]
        cm = np.repeat(ok, a.hdr[:, NCENT])
        return dict(pats=a.pats[ok], ntri=h[:, NTRI], tris=t[:, :3], back=t[:, 3], front=t[:, 4], kind=t[:, 5],
                    nse=h[:, NSE], se=a.se[np.repeat(ok, a.hdr[:, NSE])], ncent=h[:, NCENT], nmem=a.cent[cm, 0],
                    mem=a.mem[np.repeat(cm, a.cent[:, 0])]), dirty

    def saved(self, n: int) -> None:
        with self._lock:
            self.dirty = max(0, self.dirty - n)

    def topology(self, pattern: bytes):
        """The :class:`~basinviz.octree.transition.Topology` of a row (for ``pattern_topology``), or None."""
        if not self._seeded:
            with self._lock:
                self._seed()
        u = self.index.get(pattern)
        if u is None:
            return None
        a = self.arrays
        nt, t0, nse, s0, nc, c0 = (int(x) for x in a.hdr[u])
        if nt < 0:
            return None
        t = a.tri[t0:t0 + nt]
        return tr.Topology(tris=t[:, :3].copy(), back=t[:, 3].copy(), front=t[:, 4].copy(), kind=t[:, 5].astype(np.uint8),
                           centroid_of=tuple(a.mem[m0:m0 + k].copy() for k, m0 in a.cent[c0:c0 + nc].tolist()),
                           subedges=a.se[s0:s0 + nse].copy())


#: the process-wide table (mesher and codec), persisted by the pattern cache
TABLE = TopologyTable(cache=CACHE)
