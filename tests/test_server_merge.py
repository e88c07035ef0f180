"""RefinerEngine.merge (vectorised) equals the straightforward per-cell reference on random
sequences of change sets: re-added / removed / re-removed ids, duplicate ids, optional samples
present or missing, boundary patches overwritten."""
from __future__ import annotations

import numpy as np
from hypothesis import given, settings, strategies as st

from basinviz.octree.changes import ChangeSet
from basinviz.server.refiner_engine import RefinerEngine


def reference_merge(changes: list):
    """The per-cell dict implementation merge had before it was vectorised (kept as the oracle)."""
    if len(changes) == 1:
        return changes[0]
    removed: list[int] = []
    removed_set: set[int] = set()
    added: dict[int, tuple] = {}
    patches: dict[int, tuple] = {}
    for cs in changes:
        for cid in cs.removed.tolist():
            if cid in added:
                del added[cid]
            elif cid not in removed_set:
                removed_set.add(cid)
                removed.append(cid)
        o = cs.offsets
        opt = getattr(cs, "optional", None)
        for k, cid in enumerate(cs.ids.tolist()):
            added[cid] = (cs.kind[k], cs.labels[k], cs.triangles[o[k]:o[k + 1]], cs.front[o[k]:o[k + 1]],
                          cs.back[o[k]:o[k + 1]], None if opt is None else opt[k])
        bo = cs.boundary_offsets
        for k, pid in enumerate(cs.boundary_ids.tolist()):
            patches[pid] = (cs.boundary_triangles[bo[k]:bo[k + 1]], cs.boundary_back[bo[k]:bo[k + 1]])
    ids = np.array(sorted(added), np.int64)
    vals = [added[i] for i in ids.tolist()]
    offs = np.zeros(len(ids) + 1, np.int64)
    offs[1:] = np.cumsum([len(v[2]) for v in vals]) if vals else []
    pids = np.array(sorted(patches), np.int64)
    pv = [patches[i] for i in pids.tolist()]
    boffs = np.zeros(len(pids) + 1, np.int64)
    boffs[1:] = np.cumsum([len(v[0]) for v in pv]) if pv else []
    last = changes[-1]

    def cat(arrs, shape, dtype):
        return np.ascontiguousarray(np.concatenate(arrs), dtype) if arrs else np.zeros(shape, dtype)

    return ChangeSet(
        step=last.step, level=last.level, unit=last.unit, max_level=last.max_level,
        removed=np.array(removed, np.int64), ids=ids,
        kind=np.array([v[0] for v in vals], np.uint8), labels=cat([v[1][None] for v in vals], (0, 8), np.int16),
        offsets=offs, triangles=cat([v[2] for v in vals], (0, 3, 3), np.int32),
        front=cat([v[3] for v in vals], (0,), np.int16), back=cat([v[4] for v in vals], (0,), np.int16),
        boundary_ids=pids, boundary_offsets=boffs, boundary_triangles=cat([v[0] for v in pv], (0, 3, 3), np.int32),
        boundary_back=cat([v[1] for v in pv], (0,), np.int16),
        optional=(None if any(v[5] is None for v in vals)
                  else cat([v[5][None] for v in vals], (0, 18), np.int16)))


def random_changeset(rng: np.random.Generator, step: int, *, pool: int, with_opt: bool) -> ChangeSet:
    nrem, nadd, npat = (int(x) for x in rng.integers(0, 7, 3))
    ids = rng.integers(0, pool, nadd).astype(np.int64)  # duplicates possible
    nt = rng.integers(0, 4, nadd)
    offs = np.zeros(nadd + 1, np.int64)
    np.cumsum(nt, out=offs[1:])
    T = int(offs[-1])
    pid = rng.integers(0, 5, npat).astype(np.int64)
    nb = rng.integers(0, 3, npat)
    boffs = np.zeros(npat + 1, np.int64)
    np.cumsum(nb, out=boffs[1:])
    B = int(boffs[-1])
    return ChangeSet(
        step=step, level=int(rng.integers(0, 9)), unit=int(rng.integers(0, 8)), max_level=8,
        removed=rng.integers(0, pool, nrem).astype(np.int64), ids=ids,
        kind=rng.integers(0, 3, nadd).astype(np.uint8), labels=rng.integers(-4, 6, (nadd, 8)).astype(np.int16),
        offsets=offs, triangles=rng.integers(0, 1000, (T, 3, 3)).astype(np.int32),
        front=rng.integers(-4, 6, T).astype(np.int16), back=rng.integers(-4, 6, T).astype(np.int16),
        boundary_ids=pid, boundary_offsets=boffs, boundary_triangles=rng.integers(0, 1000, (B, 3, 3)).astype(np.int32),
        boundary_back=rng.integers(-4, 6, B).astype(np.int16),
        optional=rng.integers(-4, 6, (nadd, 18)).astype(np.int16) if with_opt else None)


FIELDS = ("removed", "ids", "kind", "labels", "offsets", "triangles", "front", "back", "boundary_ids",
          "boundary_offsets", "boundary_triangles", "boundary_back")


def assert_same(a: ChangeSet, b: ChangeSet):
    assert (a.step, a.level, a.unit, a.max_level) == (b.step, b.level, b.unit, b.max_level)
    for f in FIELDS:
        x, y = getattr(a, f), getattr(b, f)
        assert x.dtype == y.dtype and x.shape == y.shape, f
        np.testing.assert_array_equal(x, y, err_msg=f)
    assert (a.optional is None) == (b.optional is None)
    if a.optional is not None:
        assert a.optional.dtype == b.optional.dtype
        np.testing.assert_array_equal(a.optional, b.optional)


@settings(max_examples=300, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), n=st.integers(1, 6), pool=st.integers(1, 12),
       opt=st.lists(st.booleans(), min_size=6, max_size=6))
def test_merge_equals_reference(seed, n, pool, opt):
    rng = np.random.default_rng(seed)
    changes = [random_changeset(rng, s, pool=pool, with_opt=opt[s]) for s in range(n)]
    assert_same(RefinerEngine.merge(None, changes), reference_merge(changes))


def test_merge_remove_readd_sequence():
    """A cell removed, re-added, removed again and re-added: removed once, the last addition wins;
    a cell added then removed within the span is neither removed nor added."""
    mk = lambda rem, ids, tri: ChangeSet(
        step=0, level=1, unit=0, max_level=8, removed=np.array(rem, np.int64), ids=np.array(ids, np.int64),
        kind=np.zeros(len(ids), np.uint8), labels=np.full((len(ids), 8), tri, np.int16),
        offsets=np.arange(len(ids) + 1, dtype=np.int64), triangles=np.full((len(ids), 3, 3), tri, np.int32),
        front=np.full(len(ids), tri, np.int16), back=np.zeros(len(ids), np.int16),
        optional=np.zeros((len(ids), 18), np.int16))
    changes = [mk([7], [7, 9], 1), mk([7, 9], [7], 2), mk([3], [3], 3), mk([3], [], 0)]
    m = RefinerEngine.merge(None, changes)
    np.testing.assert_array_equal(m.removed, [7, 3])
    np.testing.assert_array_equal(m.ids, [7])
    assert int(m.triangles[0, 0, 0]) == 2
    assert_same(m, reference_merge(changes))
