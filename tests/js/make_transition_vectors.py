"""Write the cross-language vectors for the JavaScript transition-cell port (src/basinviz/web/src/transition.js).

Each vector is a normalised transition pattern (26 label ranks in ``transition.SAMPLE_G`` order, 255 =
absent) together with Python's :func:`basinviz.octree.transition.pattern_topology` of it (or the fact that
Python rejects it). ``tests/js/transition.test.mjs`` checks the JS port reproduces every one exactly.

Sources (deduplicated in this order, each vector tagged with the first source that produced it):

* ``game3d-L7-c20``, ``game3d-L7-c0``: every pattern a real Game3D level-7 session produces
  (``octree.topology_table.TABLE.index`` after ``Refiner(game3d, max_level=7, curvature=...).run()``;
  curvature 0 refines uniformly, so it has no transition cells); plus ``game3d-L8-c20`` (the
  patterns new at level 8), ``voronoi-L6-c20``, ``spheres-L6-c20``, ``torus-L7-c20`` (other
  geometry; real sessions only produce 2-label transition cells, so ≥ 3 labels come from the
  random sources);
* ``random-iid``: forest-valid presence (a face centre implies its 4 edge midpoints), 1–5 labels drawn
  independently per sample;
* ``random-voronoi``: forest-valid presence, labels of 1–5 random sites nearest to each (jittered)
  sample — smooth, realistic partitions with junctions;
* ``random-any``: presence without the forest rule (Python may reject some: then JS must too).

Files: ``<out>.json`` (constants, sources, counts, sha256 of the data) and ``<out>.bin.gz`` (gzip, mtime 0):
``b"BVTP"``, u32 version, u32 count, then per vector: u8 source, 26 pattern bytes, u8 status (0 ok, 1
Python raised); if ok: u16 triangle count t, u8[3t] vertex ids, i8[t] back, i8[t] front, u8[t] kind,
u8 n + u8[n] sub-edges, u8 c + per centroid (u8 m + u8[m] vertex ids). Little-endian.

Usage: ``python tests/js/make_transition_vectors.py [--out tests/js/vectors/transition_patterns]
[--seed 5] [--random 3000] [--no-sessions]``.
"""
from __future__ import annotations

import argparse
import gzip
import hashlib
import json
import struct
import sys
from pathlib import Path

import numpy as np

from basinviz.mesh import tables as T
from basinviz.octree import half_grid, transition as tr

MAGIC = b"BVTP"
VERSION = 1
HERE = Path(__file__).resolve().parent
DEFAULT_OUT = HERE / "vectors" / "transition_patterns"

# the 6 faces' centres and their 4 border-edge midpoints (as transition._face_polygons forms them)
_FACE_CENTRE, _FACE_MIDS = [], []
for _f in range(6):
    _cs = [int(tr.CORNER_G[c]) for c in T.FACE_CORNERS[_f]]
    _FACE_MIDS.append([half_grid.grid_index((tr.GRID[_cs[k]] + tr.GRID[_cs[(k + 1) % 4]]) // 2) for k in range(4)])
    _FACE_CENTRE.append(half_grid.grid_index(sum(tr.GRID[c] for c in _cs) // 4))
_SAMPLE_OF_G = half_grid.SAMPLE_OF_G
_EDGE_MID_S = sorted({_SAMPLE_OF_G[m] for ms in _FACE_MIDS for m in ms})  # 12 sample indices
_FACE_S = [_SAMPLE_OF_G[c] for c in _FACE_CENTRE]
_FACE_MID_S = [[_SAMPLE_OF_G[m] for m in ms] for ms in _FACE_MIDS]
assert len(_EDGE_MID_S) == 12 and len(set(_FACE_S)) == 6


def constants() -> dict:
    """The tables the JS module generates itself, from Python (the test checks they agree)."""
    ints = lambda a: np.asarray(a).astype(int).ravel().tolist()
    return {
        "CORNER_OFFSETS": ints(T.CORNER_OFFSETS), "EDGE_CORNERS": ints(T.EDGE_CORNERS),
        "EDGE_AXIS": ints(T.EDGE_AXIS), "FACE_CORNERS": ints(T.FACE_CORNERS),
        "GRID": ints(tr.GRID), "CORNER_G": ints(tr.CORNER_G), "OPTIONAL_G": ints(tr.OPTIONAL_G),
        "SAMPLE_G": ints(tr.SAMPLE_G), "SAMPLE_HALF": ints(tr.SAMPLE_HALF),
        "SUB_START": ints(tr.SUB_START), "SUB_END": ints(tr.SUB_END), "SUB_AXIS": ints(tr.SUB_AXIS),
        "SUB_LEN": ints(tr.SUB_LEN), "N_SUB": int(tr.N_SUB), "GRID_V": int(tr.GRID_V),
        "CENT_V": int(tr.CENT_V), "ABSENT": int(tr.ABSENT), "UNDEFINED": int(tr.UNDEFINED),
    }


def normalise(labels: np.ndarray, present: np.ndarray) -> bytes:
    """Dense ranks of the present samples' labels (as octree.surface.label_ranks), 255 where absent."""
    out = np.full(26, tr.ABSENT, np.uint8)
    distinct = sorted(set(labels[present].tolist()))
    rank = {v: k for k, v in enumerate(distinct)}
    for i in np.flatnonzero(present):
        out[i] = rank[int(labels[i])]
    return out.tobytes()


def random_presence(rng: np.random.Generator, *, forest: bool = True) -> np.ndarray:
    """Presence mask over the 26 samples: corners always; at least one optional sample; with
    ``forest``, a present face centre implies its 4 border-edge midpoints (forest.py invariant 2)."""
    while True:
        present = np.zeros(26, bool)
        present[:8] = True
        pe, pf = rng.uniform(0, 1, 2)
        for s in _EDGE_MID_S:
            present[s] = rng.uniform() < pe
        for f, s in enumerate(_FACE_S):
            if rng.uniform() < pf:
                present[s] = True
                if forest:
                    present[_FACE_MID_S[f]] = True
        if present[8:].any():
            return present


def _n_labels(rng) -> int:
    return int(rng.choice([1, 2, 3, 4, 5], p=[0.05, 0.35, 0.3, 0.2, 0.1]))


def random_iid(rng) -> bytes:
    present = random_presence(rng)
    return normalise(rng.integers(0, _n_labels(rng), 26), present)


def random_voronoi(rng) -> bytes:
    present = random_presence(rng)
    n = _n_labels(rng)
    sites = rng.uniform(-0.5, 2.5, (n, 3))
    pts = tr.SAMPLE_HALF + rng.normal(0, 0.05, (26, 3))
    lab = np.argmin(((pts[:, None, :] - sites[None]) ** 2).sum(-1), axis=1)
    return normalise(lab, present)


def random_any(rng) -> bytes:
    present = random_presence(rng, forest=False)
    return normalise(rng.integers(0, _n_labels(rng), 26), present)


RANDOM_SOURCES = {"random-iid": random_iid, "random-voronoi": random_voronoi, "random-any": random_any}


def session_patterns(name: str, level: int, curvature: float) -> list[bytes]:
    """Every transition pattern a real session produces (the octree's pattern table keys)."""
    from basinviz import systems
    from basinviz.octree import topology_table as tt
    from basinviz.octree.refine import Refiner

    # the pattern table is process-wide: give this run a fresh one so it lists all its patterns
    saved, tt.TABLE = tt.TABLE, tt.TopologyTable()
    try:
        Refiner(systems.system(name), max_level=level, curvature=curvature).run()
        return list(tt.TABLE.index)
    finally:
        tt.TABLE = saved


def encode_record(source: int, pattern: bytes) -> bytes:
    """One vector: Python's topology of ``pattern`` (or status 1 when Python raises)."""
    assert len(pattern) == 26
    head = struct.pack("<B", source) + pattern
    try:
        topo = tr.pattern_topology(pattern)
    except (ValueError, KeyError, AssertionError):
        return head + b"\x01"
    t = topo.tris.shape[0]
    assert t < 65536 and (topo.tris.size == 0 or (0 <= topo.tris.min() and topo.tris.max() < 256))
    assert all(-128 <= x < 128 for x in (*topo.back.tolist(), *topo.front.tolist()))
    out = [head, b"\x00", struct.pack("<H", t), topo.tris.astype(np.uint8).tobytes(),
           topo.back.astype(np.int8).tobytes(), topo.front.astype(np.int8).tobytes(),
           topo.kind.astype(np.uint8).tobytes(), struct.pack("<B", topo.subedges.size),
           topo.subedges.astype(np.uint8).tobytes(), struct.pack("<B", len(topo.centroid_of))]
    for c in topo.centroid_of:
        out.append(struct.pack("<B", c.size) + c.astype(np.uint8).tobytes())
    return b"".join(out)


def write(out: Path, tagged: list[tuple[str, bytes]], extra: dict | None = None, *, sources=()) -> dict:
    """Write ``out.json`` + ``out.bin.gz`` for ``(source, pattern)`` pairs (first source of a
    duplicate pattern wins; ``sources`` lists source names first, also those without patterns);
    returns the metadata."""
    names: list[str] = list(sources)
    counts: dict = {n: 0 for n in names}
    errors: dict = {n: 0 for n in names}
    seen: set = set()
    recs = []
    for name, p in tagged:
        if name not in names:
            names.append(name)
            counts[name] = 0
            errors[name] = 0
        if p in seen:
            continue
        seen.add(p)
        r = encode_record(names.index(name), p)
        counts[name] += 1
        errors[name] += r[27] == 1
        recs.append(r)
    data = MAGIC + struct.pack("<II", VERSION, len(recs)) + b"".join(recs)
    out.parent.mkdir(parents=True, exist_ok=True)
    gz = gzip.compress(data, compresslevel=9, mtime=0)
    Path(str(out) + ".bin.gz").write_bytes(gz)
    meta = {
        "format": "BVTP", "version": VERSION, "count": len(recs), "sources": names,
        "per_source": counts, "python_errors": errors, "sha256": hashlib.sha256(data).hexdigest(),
        "constants": constants(), **(extra or {}),
    }
    Path(str(out) + ".json").write_text(json.dumps(meta, indent=1) + "\n")
    return meta


def random_tagged(seed: int, n: int) -> list[tuple[str, bytes]]:
    """``n`` random patterns per generator: 40% iid, 40% voronoi, 20% without the forest rule."""
    rng = np.random.default_rng(seed)
    plan = [("random-iid", int(0.4 * n)), ("random-voronoi", int(0.4 * n)), ("random-any", n - 2 * int(0.4 * n))]
    return [(name, RANDOM_SOURCES[name](rng)) for name, k in plan for _ in range(k)]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=DEFAULT_OUT, help="output path without extension")
    ap.add_argument("--seed", type=int, default=5)
    ap.add_argument("--random", type=int, default=3000, help="number of random patterns")
    ap.add_argument("--no-sessions", action="store_true", help="random patterns only (fast)")
    a = ap.parse_args(argv)
    tagged: list[tuple[str, bytes]] = []
    sessions = [] if a.no_sessions else [("game3d", 7, 20.0), ("game3d", 7, 0.0), ("game3d", 8, 20.0),
                                         ("voronoi", 6, 20.0), ("spheres", 6, 20.0), ("torus", 7, 20.0)]
    produced = {}  # patterns per session before deduplication (curvature 0 refines uniformly: none)
    for name, level, curv in sessions:
        ps = session_patterns(name, level, curv)
        src = f"{name}-L{level}-c{curv:g}"
        produced[src] = len(ps)
        print(f"{src}: {len(ps)} patterns", file=sys.stderr)
        tagged += [(src, p) for p in ps]
    tagged += random_tagged(a.seed, a.random)
    meta = write(a.out, tagged, {"seed": a.seed, "session_patterns": produced}, sources=list(produced))
    print(json.dumps({k: meta[k] for k in ("count", "per_source", "python_errors")}), file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
