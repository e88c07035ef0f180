"""Octree forest, label cache, node hash and the §3.1.2 validity rules."""
from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from basinviz import lattice
from basinviz.octree.cache import MISSING, HashTable, LabelCache
from basinviz.octree.forest import Forest
from basinviz.octree.validity import adaptive_valid, face_samples, mc_valid

M = MISSING


def sphere_fn(N, r=0.3, c=(0.51, 0.47, 0.53)):
    def fn(P):
        x = P / float(1 << N) - np.asarray(c)
        return (np.sqrt((x ** 2).sum(1)) < r).astype(np.int16)
    return fn


@given(st.lists(st.integers(0, (1 << 51) - 1), min_size=1, max_size=300, unique=True))
@settings(max_examples=30, deadline=None)
def test_label_cache_matches_dict(keys):
    c = LabelCache(capacity=16)
    keys = np.array(keys, np.int64)
    vals = (keys % 1000 - 500).astype(np.int16)
    half = len(keys) // 2
    assert c.put(keys[:half], vals[:half]) == half
    assert c.put(keys, vals) == len(keys) - half  # re-inserting counts only new keys
    assert len(c) == len(keys)
    assert np.array_equal(c.get(keys), vals)
    other = keys + (1 << 52)
    assert (c.get(other) == M).all()
    k, v = c.items()
    assert np.array_equal(k, np.sort(keys)) and np.array_equal(v, vals[np.argsort(keys)])


def test_label_cache_memory_per_point():
    c = LabelCache()
    k = np.arange(200_000, dtype=np.int64) * 7919
    c.put(k, np.ones(len(k), np.int16))
    assert c.nbytes / len(c) <= 40  # 10 bytes per slot, load 0.3–0.6


def test_forest_tiles_box_and_locates():
    N = 6
    f = Forest(N)
    fn = sphere_fn(N)
    f.init_uniform(3, fn)
    assert len(f) == 512
    b = f.live()[f.kind[f.live()] > 0]
    f.subdivide(b, fn)
    live = f.live()
    size = f.size_of(live)
    assert (size ** 3).sum() == (1 << N) ** 3  # leaves tile the box
    rng = np.random.default_rng(1)
    P = rng.integers(0, 1 << N, (500, 3))
    s = f.locate(P)
    o = f.org[s].astype(np.int64)
    assert ((P >= o) & (P < o + f.size_of(s)[:, None])).all()
    assert (f.locate(np.array([[1 << N, 0, 0], [-1, 0, 0]])) == -2).all()
    # compact labels reproduce the cache
    L = f.leaves()
    corners = L.origin[:, None, :] + lattice.morton_decode(np.arange(8))[None] * (1 << (N - L.level))[:, None, None]
    assert np.array_equal(L.labels, f.cache.get(lattice.point_keys(corners.reshape(-1, 3))).reshape(-1, 8))
    assert np.array_equal(L.id, lattice.cell_ids(L.level, L.origin, max_level=N))
    # the cache holds exactly the corners of current leaves
    ck, _ = f.cache.items()
    assert np.array_equal(np.unique(lattice.point_keys(corners.reshape(-1, 3))), ck)


@given(st.integers(0, 2**32 - 1), st.integers(1, 4))
@settings(max_examples=25, deadline=None)
def test_touching_finds_every_leaf_sharing_a_point_at_most_one_level_finer(seed, rounds):
    """``Forest.touching(max_dlev=1)`` (one probe per face/edge/corner cell) equals the brute-force
    set: live leaves whose closed boxes meet the leaf's, at most one level finer, in an unbalanced
    forest of random subdivisions; and the children's compact labels equal their cached corners."""
    N = 7
    rng = np.random.default_rng(seed)
    f = Forest(N)
    fn = sphere_fn(N, r=0.31)
    f.init_uniform(3, fn)
    for _ in range(rounds):
        live = f.live()
        live = live[f.lev[live] < N]
        pick = rng.choice(live, size=min(len(live), int(rng.integers(1, 60))), replace=False)
        f.subdivide(np.sort(pick), fn)
    live = f.live()
    o = f.org[live].astype(np.int64)
    s = f.size_of(live)
    lv = f.lev[live].astype(np.int64)
    for i in rng.choice(len(live), size=40, replace=False):
        got = f.touching(np.array([live[i]]), max_dlev=1)
        meet = ((o <= o[i] + s[i]) & (o + s[:, None] >= o[i])).all(1)
        want = live[meet & (lv <= lv[i] + 1) & (live != live[i])]
        assert np.array_equal(np.sort(got), np.sort(want))
    L = f.leaves()
    corners = L.origin[:, None, :] + lattice.morton_decode(np.arange(8))[None] * (1 << (N - L.level))[:, None, None]
    assert np.array_equal(L.labels, f.cache.get(lattice.point_keys(corners.reshape(-1, 3))).reshape(-1, 8))


def test_forest_rejects_bad_levels():
    with pytest.raises(ValueError, match="max_level"):
        Forest(2)
    with pytest.raises(ValueError, match="max_level"):
        Forest(17)
    f = Forest(3)
    f.init_uniform(3, sphere_fn(3))
    with pytest.raises(ValueError, match="max_level"):
        f.subdivide(np.array([0]), sphere_fn(3))


def _face(corners, mids=None, centre=None):
    """3×3 grid: corners (00, 20, 02, 22), mids (10, 12, 01, 21) or None, centre or None."""
    F = np.full((3, 3), M, np.int16)
    F[0, 0], F[2, 0], F[0, 2], F[2, 2] = corners
    if mids is not None:
        F[1, 0], F[1, 2], F[0, 1], F[2, 1] = mids
    if centre is not None:
        F[1, 1] = centre
    return F


def _cube(faces_override):
    g = np.stack([_face((0, 0, 0, 0))] * 6)
    for f, F in faces_override.items():
        g[f] = F
    return g


def test_plain_mc_faces_are_mc_valid():
    # a corner-only face with one intersected border edge, and an ambiguous corner-only face
    assert mc_valid(_cube({0: _face((0, 1, 0, 1))}))
    assert mc_valid(_cube({0: _face((0, 1, 1, 0))}))
    assert not adaptive_valid(_cube({0: _face((0, 1, 1, 0))}))  # 4 border intersections


def test_inner_edge_intersection_breaks_mc_validity_but_can_be_adaptive():
    bump = _face((0, 0, 0, 0), mids=(0, 0, 0, 0), centre=1)  # a bump of label 1 at the face centre
    assert not mc_valid(_cube({0: bump}))
    assert adaptive_valid(_cube({0: bump}))  # every sub face has 2 intersections


def test_border_edge_with_two_intersections_is_invalid():
    F = _face((0, 0, 0, 0), mids=(1, 0, 0, 0))  # midpoint of edge (00–20) differs from both ends
    assert not mc_valid(_cube({0: F}))
    assert not adaptive_valid(_cube({0: F}))


def test_sub_face_with_four_intersections_is_not_adaptive_valid():
    F = _face((0, 0, 0, 0), mids=(1, 0, 1, 0), centre=0)  # sub face (0,0): 0,1,0,1 around
    assert not adaptive_valid(_cube({0: F}))


def test_at_most_four_intersected_faces():
    cut = _face((0, 1, 0, 1), mids=(0, 0, 0, 1), centre=0)
    # a single edge midpoint shift on four faces is fine, five faces are not
    four = _cube({f: _face((0, 0, 0, 0), mids=(0, 0, 0, 0), centre=1) for f in range(4)})
    five = _cube({f: _face((0, 0, 0, 0), mids=(0, 0, 0, 0), centre=1) for f in range(5)})
    assert adaptive_valid(four) and not adaptive_valid(five)
    assert adaptive_valid(_cube({0: cut}))


def test_face_samples_reads_cache_in_documented_order():
    N = 4
    f = Forest(N)
    fn = sphere_fn(N, r=0.2)
    f.init_uniform(3, fn)
    f.subdivide(np.array([0]), fn)  # leaf at the origin corner refined: its neighbours see midpoints
    L = f.leaves(f.locate(np.array([[2, 0, 0]])))  # level-3 leaf beside it in +x
    S = face_samples(L, f.cache, N)[0]
    # its face 0 (x low) touches the refined cell: all 9 samples present; face 1 only corners
    assert (S[0] != M).all()
    assert (S[1][1, :] == M).all() and S[1][0, 0] != M


def test_label_volumes_equal_corner_shares_of_every_leaf():
    """The one-pass kernel gives each label the volume share of the explicit expansion: every
    leaf's volume split equally among its 8 corner labels (simple, binary and general leaves)."""
    N = 6

    def three(P):  # three labels: general leaves where they meet
        x = P / float(1 << N)
        return np.where(x[:, 0] < 0.37, 0, np.where(x[:, 1] < 0.61, 1, 2)).astype(np.int16) - (
            np.sqrt(((x - 0.52) ** 2).sum(1)) < 0.2).astype(np.int16) * 3
    f = Forest(N)
    f.init_uniform(3, three)
    for _ in range(3):
        live = f.live()
        f.subdivide(live[(f.kind[live] > 0) & (f.lev[live] < N)], three)
    live = f.live()
    assert set(np.unique(f.kind[live]).tolist()) == {0, 1, 2}
    lab = f.labels_of(live)
    vol = np.repeat(f.size_of(live).astype(np.float64) ** 3 / 8.0, 8)
    expect = {int(v): float(vol[lab.ravel() == v].sum() / vol.sum()) for v in np.unique(lab)}
    got = f.label_volumes()
    assert set(got) == set(expect) and {-3, -2, -1, 0, 1, 2} >= set(got)
    assert all(abs(got[k] - expect[k]) < 1e-12 for k in expect)
    assert abs(sum(got.values()) - 1.0) < 1e-12
