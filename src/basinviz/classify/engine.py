"""``classify(spec, points)``: labels of start points by long-time behaviour (§1, §3).

Order of work (what makes ids canonical and labels independent of batching, threads,
processes): (1) the catalog is seeded on a fixed Halton sample of the domain and
canonically renumbered; (2) the request is split into batches that the executor runs with
the catalog known at that time; (3) points a batch left unresolved are continued and, if
still unknown, analysed centrally in point-index order (``detect.analyse``), which may
append attractors to the catalog.
"""
from __future__ import annotations

import threading
from dataclasses import dataclass

import numpy as np

from . import _spec
from .catalog import AttractorCatalog
from .detect import analyse, halton
from .kernels import I_NATTR, kernel_module, module_source, thread_count
from .status import Unresolved, unresolved_status

DEFAULT_BATCH = 1 << 18
SERIAL_BELOW = 512  # requests this small run with one thread


@dataclass
class Classification:
    """Result of :func:`classify`: ``labels`` int16[N] and the (possibly extended) catalog."""

    labels: np.ndarray
    catalog: AttractorCatalog
    iterations: int = 0  # samples computed by the kernels (for benchmarks)
    status: Unresolved | None = None  #: unresolved share (label -2) with a warning text above 1 % (status.py)

    @property
    def unresolved(self) -> float:
        """Share of the points left unresolved (label -2)."""
        return float(np.mean(self.labels == -2)) if self.labels.size else 0.0


_prepared: dict[str, "Prepared"] = {}


def prepare(spec) -> "Prepared":
    """The :class:`Prepared` of ``spec`` (memoised by spec hash: small calls stay cheap)."""
    h = _spec.spec_hash(spec)
    prep = _prepared.get(h)
    if prep is None:
        if len(_prepared) > 64:
            _prepared.clear()
        prep = _prepared[h] = Prepared(spec)
    return prep


class Prepared:
    """Compiled kernel module, parameter vector and resolved settings of one spec."""

    def __init__(self, spec):
        self.spec = spec
        self.settings = _spec.settings(spec)
        self.p = _spec.param_vector(spec)
        self.mod = kernel_module(spec)
        self.source = module_source(spec)
        self.hash = _spec.spec_hash(spec)

    def run(self, catalog, pts, *, starts=None, tries=None, max_iter=None, threads=None):
        """Run the blocked kernel; returns (labels, states, iterations, tries)."""
        n = pts.shape[0]
        pts = np.ascontiguousarray(pts, np.float64)
        starts = pts if starts is None else np.ascontiguousarray(starts, np.float64)
        tries = np.zeros(n, np.int64) if tries is None else np.ascontiguousarray(tries, np.int64)
        labels = np.empty(n, np.int16)
        state = np.empty((n, 3))  # written for unresolved (-2) points only
        iters = np.empty(n, np.int64)
        tries_out = np.empty(n, np.int64)
        st = self.settings
        if n:
            grid, epts, eper, erad2, n_attr, ecoff, ecells = catalog.kernel_arrays()
            iset = st.iset(max_iter)
            iset[I_NATTR] = n_attr
            args = (pts, starts, tries, self.p, iset, st.fset(), grid, epts, eper, erad2, ecoff, ecells,
                    catalog.exclusive_entries(), catalog.trap_radii2(), labels, state, iters, tries_out)
            # small requests on one thread: waking the pool costs more than they do
            with thread_count(1 if n <= SERIAL_BELOW else threads):
                self.mod.run_points(*args)
        return labels, state, iters, tries_out

    def empty_catalog(self) -> AttractorCatalog:
        st = self.settings
        return AttractorCatalog(spec_hash=self.hash, grid_lo=st.grid_lo, grid_hi=st.grid_hi, grid_res=st.grid_res)


def resolve(prep: Prepared, catalog: AttractorCatalog, starts, labels, state, tries, *, threads=None,
            check=None) -> int:
    """Settle the points of one batch left at -2: continue them with the current catalog,
    then analyse the rest one by one in index order (may append attractors). Returns the
    number of extra kernel samples. ``check()``, if given, runs before each analysed point
    (a budget or cancel check that raises)."""
    U = np.flatnonzero(labels == -2)
    if U.size == 0:
        return 0
    work = 0
    if len(catalog) or catalog.saddles:  # more budget with what is known (nothing known: analyse now)
        l2, s2, it2, t2 = prep.run(catalog, state[U], starts=starts[U], tries=tries[U], threads=threads)
        work += int(it2.sum())
        labels[U], state[U], tries[U] = l2, s2, t2
    else:
        l2 = labels[U]
    ver = catalog.version
    st = prep.settings
    mod = prep.mod
    for i in U[l2 == -2]:
        if check is not None:
            check()
        sl = slice(i, i + 1)
        if catalog.version != ver:  # something new is known: try the kernel again first
            l, s, it, t = prep.run(catalog, state[sl], starts=starts[sl], tries=tries[sl], threads=1)
            work += int(it.sum())
            labels[i], state[i], tries[i] = l[0], s[0], t[0]
            if l[0] != -2:
                continue
        while True:
            verdict, info = analyse(mod, state[i], prep.p, st, catalog)
            work += st.record
            if verdict == "diverged":
                labels[i] = -1
            elif verdict == "known":
                labels[i] = info[0]
                if info[1] is not None:
                    catalog.extend_set(info[0], info[1])
            elif verdict == "new":
                labels[i] = catalog.add(*info).id
            elif verdict == "saddle":
                catalog.add_saddle(*info)
                if tries[i] < st.max_tries:
                    tries[i] += 1
                    x0 = np.array(mod._perturb(starts[i, 0], starts[i, 1], starts[i, 2], tries[i], st.delta))
                    l, s, it, t = prep.run(catalog, x0[None], starts=starts[sl], tries=tries[sl], threads=1)
                    work += int(it.sum())
                    labels[i], state[i], tries[i] = l[0], s[0], t[0]
                    if l[0] == -2:
                        continue
                else:
                    labels[i] = -2
            else:
                labels[i] = -2
            break
    return work


_seeded: dict[str, str] = {}  # spec hash -> catalog JSON (seeded once per process)
_seed_failed: dict[str, str] = {}  # spec hash -> why its catalog cannot be built (never retried)
_seed_locks: dict[str, threading.Lock] = {}  # one per spec hash: single-flight seeding
_locks_lock = threading.Lock()  # guards _seed_locks only, never held while seeding

MAX_SEED_ENTRIES = 48  #: more attractors + saddles than this on the seeding sample: nothing to separate
SEED_SECONDS = 300.0  #: default time budget of seeding one catalog


class SeedingError(ValueError):
    """The attractor catalog of a system cannot be built (degenerate system, budget exceeded)."""


class SeedingCancelled(RuntimeError):
    """Seeding was given up because its caller's cancel event was set."""


def _seed_lock(h: str) -> threading.Lock:
    with _locks_lock:
        lock = _seed_locks.get(h)
        if lock is None:
            lock = _seed_locks[h] = threading.Lock()
        return lock


def _seed_cache_path(prep: Prepared):
    """Disk cache file of the seeded catalog (env ``BASINVIZ_NO_CATALOG_CACHE=1`` disables).

    Keyed by the spec hash and the source of the kernel and of the discovery code, so a
    change to either never reuses a stale catalog."""
    import hashlib
    import os
    from pathlib import Path

    if os.environ.get("BASINVIZ_NO_CATALOG_CACHE"):
        return None
    from .. import systems
    from . import catalog as _cat, detect as _det

    h = hashlib.sha256()
    for part in (prep.hash, prep.source, Path(_det.__file__).read_text(), Path(_cat.__file__).read_text(),
                 Path(__file__).read_text()):
        h.update(part.encode())
    d = Path(systems.cache_dir()) / "catalogs"
    try:
        d.mkdir(parents=True, exist_ok=True)
    except OSError:
        return None
    return d / f"{h.hexdigest()[:32]}.json"


def seeded_catalog(prep: Prepared, *, threads=None, cancel=None, seconds: float | None = None) -> AttractorCatalog:
    """A fresh copy of the canonical catalog of ``prep.spec`` (seeded once per process,
    and cached on disk next to the compiled kernels).

    Single flight per system: concurrent callers for the same spec wait for one seeding (others
    are never blocked); ``cancel`` (a ``threading.Event``) stops waiting or seeding with
    :class:`SeedingCancelled`; a system whose catalog cannot be built within ``seconds`` or
    :data:`MAX_SEED_ENTRIES` raises :class:`SeedingError`, remembered for the process."""
    import os

    h = prep.hash
    text = _seeded.get(h)
    if text is not None:
        return AttractorCatalog.from_json(text)
    lock = _seed_lock(h)
    while not lock.acquire(timeout=0.05):
        if cancel is not None and cancel.is_set():
            raise SeedingCancelled("seeding cancelled")
    try:
        if h in _seed_failed:
            raise SeedingError(_seed_failed[h])
        text = _seeded.get(h)
        if text is None:
            path = _seed_cache_path(prep)
            if path is not None and path.exists():
                try:
                    text = path.read_text()
                    AttractorCatalog.from_json(text)
                except (OSError, ValueError):
                    text = None
            if text is None:
                cat = prep.empty_catalog()
                try:
                    seed_into(prep, cat, threads=threads, cancel=cancel, seconds=seconds)
                except SeedingError as e:
                    _seed_failed[h] = str(e)
                    raise
                text = cat.to_json()
                if path is not None:
                    try:
                        tmp = path.with_suffix(f".{os.getpid()}.tmp")
                        tmp.write_text(text)
                        os.replace(tmp, path)
                    except OSError:
                        pass
            _seeded[h] = text
    finally:
        lock.release()
    return AttractorCatalog.from_json(text)


SEED_BATCH = 64


def _seed_budget(prep: Prepared, cat: AttractorCatalog, n_seen, *, cancel, deadline):
    """The ``check()`` of one seeding: cancel, time and attractor-count budgets."""
    import time

    analysed = [0]

    def check(point: bool = True):
        analysed[0] += point
        if cancel is not None and cancel.is_set():
            raise SeedingCancelled("seeding cancelled")
        found = len(cat) + len(cat.saddles)  # saddles: fixed points / cycles that do not attract
        if found > MAX_SEED_ENTRIES:
            points = all(a.kind == "fixed point" for a in cat.attractors) and all(len(p) == 1 for p, _ in cat.saddles)
            why = ("every point is a fixed point: no attractors to separate"
                   if points and found >= 0.9 * analysed[0] else "too many attractors to separate")
            raise SeedingError(f"{prep.spec.name}: more than {MAX_SEED_ENTRIES} attractors and saddles among "
                               f"the first {analysed[0]} seeding points analysed — {why}")
        if deadline is not None and time.monotonic() > deadline:
            raise SeedingError(f"{prep.spec.name}: the attractor catalog could not be built within its time "
                               f"budget ({len(cat)} attractors after {n_seen()} seeding points)")
    return check


def seed_into(prep: Prepared, cat: AttractorCatalog, *, threads=None, cancel=None, seconds: float | None = None) -> None:
    """Discover attractors on the fixed seeding sample (Halton points of the domain, in
    sub-batches of ``SEED_BATCH`` so later ones profit from earlier discoveries) and number
    them canonically. Budgets (:class:`SeedingError`): ``seconds`` (default
    :data:`SEED_SECONDS`) and :data:`MAX_SEED_ENTRIES`; ``cancel`` → :class:`SeedingCancelled`."""
    import time

    lo, hi = _spec.domain(prep.spec)
    pts = halton(prep.settings.seed_points, lo, hi)
    seen = [0]
    deadline = time.monotonic() + (SEED_SECONDS if seconds is None else seconds)
    check = _seed_budget(prep, cat, lambda: seen[0], cancel=cancel, deadline=deadline)
    for s in range(0, len(pts), SEED_BATCH):
        check(False)
        sub = pts[s:s + SEED_BATCH]
        seen[0] = s + len(sub)
        labels, state, _, tries = prep.run(cat, sub, threads=threads)
        resolve(prep, cat, sub, labels, state, tries, threads=threads, check=check)
    check(False)
    cat.canonicalize()


def check_points(points) -> np.ndarray:
    try:
        pts = np.asarray(points, np.float64)
    except (TypeError, ValueError) as e:
        raise ValueError(f"points must be a numeric (N, 3) array: {e}") from None
    if pts.ndim != 2 or pts.shape[1] != 3:
        raise ValueError(f"points must have shape (N, 3), got {pts.shape}")
    return np.ascontiguousarray(pts)


def classify(spec, points, *, catalog=None, threads=None, executor=None, batch_size=None,
             progress=None) -> Classification:
    """Label each start point by the attractor its orbit settles on (§1: the expensive
    classification function). ``labels``: canonical attractor id, -1 diverged, -2 unresolved.

    ``catalog``: reuse (and extend) a catalog from an earlier call for the same spec;
    ``threads``: numba threads (default all); ``executor``: ``LocalExecutor`` (default) or
    ``DaskExecutor``; ``batch_size``: points per batch; ``progress(done, total)``: callback.
    """
    pts = check_points(points)
    if spec.kind == "field":
        from .field import classify_field

        return classify_field(spec, pts, catalog=catalog, threads=threads, progress=progress)
    prep = prepare(spec)
    if catalog is None:
        catalog = seeded_catalog(prep, threads=threads)
    else:
        if catalog.spec_hash != prep.hash:
            raise ValueError("catalog belongs to a different system/parameters (spec hash mismatch)")
        if not catalog.seeded:
            if len(catalog):
                raise ValueError("catalog is not seeded; pass None to start a canonical catalog")
            seed_into(prep, catalog, threads=threads)
    from .executors import LocalExecutor

    executor = executor or LocalExecutor(threads=threads)
    n = pts.shape[0]
    bs = int(batch_size or DEFAULT_BATCH)
    if bs < 1:
        raise ValueError("batch_size must be positive")
    bounds = [(s, min(n, s + bs)) for s in range(0, n, bs)]
    labels = np.empty(n, np.int16)
    work = 0
    done = 0
    if progress:
        progress(0, n)
    for (s, e), (lab, state, iters, tries) in zip(bounds, executor.map(prep, catalog, pts, bounds)):
        work += int(iters.sum())
        work += resolve(prep, catalog, pts[s:e], lab, state, tries, threads=threads)
        labels[s:e] = lab
        done += e - s
        if progress:
            progress(done, n)
    return Classification(labels=labels, catalog=catalog, iterations=work,
                          status=unresolved_status(spec, labels, n_attractors=len(catalog)))
