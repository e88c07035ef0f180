"""Octree surface: plain + transition cells and domain caps are closed per label, crack-free.

The forests here are built by hand (numpy + the real LabelCache) to the seam of
``basinviz/octree/forest.py``: leaves tile the box, the cache holds exactly the leaves'
corners, neighbours (face/edge/vertex) differ by at most one level.
"""
from __future__ import annotations

import math
from collections import Counter
from dataclasses import dataclass

import numpy as np
import pytest
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st

from basinviz import lattice
from basinviz.labels import OUTSIDE, UNDEFINED
from basinviz.octree.boundary import boundary_faces
from basinviz.octree.cache import LabelCache
from basinviz.octree.surface import BINARY, EMPTY, GENERAL, TRANSITION, mesh_leaves
from basinviz.octree.transition import polygon_connected

CORNERS = np.array([(i & 1, (i >> 1) & 1, (i >> 2) & 1) for i in range(8)], np.int64)


# ---------------------------------------------------------------- minimal forest fixture
@dataclass
class Leaves:
    origin: np.ndarray
    level: np.ndarray
    labels: np.ndarray


class MiniForest:
    """Leaves of a 2:1-balanced forest (roots level 3) and the label cache of their corners."""

    def __init__(self, max_level: int, label_fn):
        self.N = max_level
        self.label_fn = label_fn
        r = 1 << (max_level - 3)
        g = np.arange(8) * r
        o = np.stack(np.meshgrid(g, g, g, indexing="ij"), -1).reshape(-1, 3)
        self.origin = o.astype(np.int64)
        self.level = np.full(o.shape[0], 3, np.int64)
        self.cache = LabelCache()
        self._classify_corners()

    @property
    def size(self):
        return np.left_shift(np.int64(1), self.N - self.level)

    def _corner_points(self, origin, size):
        return origin[:, None, :] + CORNERS[None] * size[:, None, None]

    def _classify_corners(self):
        pts = self._corner_points(self.origin, self.size).reshape(-1, 3)
        keys = np.unique(lattice.point_keys(pts))
        new = keys[~self.cache.contains(keys)]
        if new.size:
            self.cache.put(new, np.asarray(self.label_fn(lattice.keys_to_points(new)), np.int16))

    def subdivide(self, mask):
        mask = np.asarray(mask, bool) & (self.level < self.N)
        if not mask.any():
            return False
        o, lv = self.origin[mask], self.level[mask]
        h = (np.left_shift(np.int64(1), self.N - lv) // 2)
        kids = (o[:, None, :] + CORNERS[None] * h[:, None, None]).reshape(-1, 3)
        self.origin = np.concatenate([self.origin[~mask], kids])
        self.level = np.concatenate([self.level[~mask], np.repeat(lv + 1, 8)])
        self._classify_corners()
        return True

    def balance(self):
        """Subdivide until every leaf's closed neighbourhood holds leaves at most one level finer."""
        n = 1 << self.N
        while True:
            grid = np.zeros((n,) * 3, np.int64)
            s = self.size
            for i in range(self.origin.shape[0]):
                x, y, z = self.origin[i]
                grid[x:x + s[i], y:y + s[i], z:z + s[i]] = self.level[i]
            bad = np.zeros(self.origin.shape[0], bool)
            for i in range(self.origin.shape[0]):
                x, y, z = self.origin[i]
                sl = tuple(slice(max(c - 1, 0), min(c + s[i] + 1, n)) for c in (x, y, z))
                bad[i] = grid[sl].max() > self.level[i] + 1
            if not self.subdivide(bad):
                return

    def corner_labels(self):
        pts = self._corner_points(self.origin, self.size).reshape(-1, 3)
        return self.cache.get(lattice.point_keys(pts)).reshape(-1, 8)

    def leaves(self):
        return Leaves(self.origin.copy(), self.level.copy(), self.corner_labels())

    def nonempty_corners(self):
        lab = self.corner_labels()
        return (lab != lab[:, :1]).any(axis=1)


def surface_refined(N, label_fn, *, rounds, rng, p=1.0):
    f = MiniForest(N, label_fn)
    for _ in range(rounds):
        m = f.nonempty_corners() & (rng.random(f.origin.shape[0]) < p)
        if not f.subdivide(m):
            break
        f.balance()
    return f


# ---------------------------------------------------------------- analytic fields
def sphere_field(N, centre, radius):
    c = np.asarray(centre, float) * (1 << N)
    r = radius * (1 << N)

    def fn(p):
        return (np.linalg.norm(p - c, axis=1) < r).astype(np.int16)
    return fn


def voronoi_field(N, sites, labels=None):
    s = np.asarray(sites, float) * (1 << N)
    lab = np.arange(len(s), dtype=np.int16) if labels is None else np.asarray(labels, np.int16)

    def fn(p):
        d = ((p[:, None, :] - s[None]) ** 2).sum(-1)
        return lab[np.argmin(d, axis=1)]
    return fn


def random_field(seed, k):
    def fn(p):
        h = (lattice.point_keys(p).astype(np.uint64) * np.uint64(0x9E3779B97F4A7C15)) ^ np.uint64(seed * 7919 + 1)
        h ^= h >> np.uint64(29)
        h *= np.uint64(0xBF58476D1CE4E5B9)
        h ^= h >> np.uint64(32)
        return (h % np.uint64(k)).astype(np.int16)
    return fn


# ---------------------------------------------------------------- checks
def full_surface(f, smoothing=0.0):
    lv = f.leaves()
    m = mesh_leaves(lv, cache=f.cache, max_level=f.N, smoothing=smoothing)
    b = boundary_faces(lv, cache=f.cache, max_level=f.N, smoothing=smoothing)
    tri = np.concatenate([m.triangles, b.triangles]).astype(np.int64)
    front = np.concatenate([m.front, b.front])
    back = np.concatenate([m.back, b.back])
    return m, b, tri, front, back


def assert_closed_per_label(tri, front, back):
    labels = sorted(set(back.tolist()) | set(front.tolist()))
    for L in labels:
        if L in (OUTSIDE, UNDEFINED):
            continue
        t = np.concatenate([tri[back == L], tri[front == L][:, ::-1]]).astype(np.int64)
        # directed edges (u, v) as rows of 6 coordinates; each must occur as often as (v, u) (a
        # Marching Cubes fan chord lying in a face can make a pinch: an edge used by 4 triangles,
        # 2 each way — still closed and oriented)
        fwd = np.concatenate([np.concatenate([t[:, i], t[:, (i + 1) % 3]], axis=1) for i in range(3)])
        rev = np.concatenate([fwd[:, 3:], fwd[:, :3]], axis=1)
        ef, nf = np.unique(fwd, axis=0, return_counts=True)
        er, nr = np.unique(rev, axis=0, return_counts=True)
        ok = ef.shape == er.shape and np.array_equal(ef, er) and np.array_equal(nf, nr)
        if not ok:
            cnt = Counter(map(tuple, fwd.tolist()))
            bad = [e for e, n in cnt.items() if cnt.get(e[3:] + e[:3], 0) != n]
            raise AssertionError(f"label {L}: {len(bad)} unmatched directed edges, e.g. {bad[:3]}")


def assert_no_duplicates_or_degenerates(tri):
    tri = np.ascontiguousarray(tri, np.int64)
    key = np.sort(tri.reshape(-1, 3, 3).view([("x", np.int64), ("y", np.int64), ("z", np.int64)]).reshape(-1, 3),
                  axis=1)
    assert len(np.unique(key, axis=0)) == len(key), "duplicate faces"
    cr = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    assert (np.abs(cr).sum(axis=1) > 0).all(), "degenerate faces"


def _pack(p):
    p = np.asarray(p, np.int64) + (1 << 20)
    return (p[..., 0] << 42) | (p[..., 1] << 21) | p[..., 2]


def assert_no_t_junctions(tri):
    """No vertex strictly inside any triangle edge (exact: the integer points on an edge
    u→v are u + k·d/gcd(d), so enumerate them and look them up among the vertices)."""
    tri = np.asarray(tri, np.int64)
    vkeys = np.unique(_pack(tri.reshape(-1, 3)))
    e = np.concatenate([tri[:, [0, 1]], tri[:, [1, 2]], tri[:, [2, 0]]])
    u, d = e[:, 0], e[:, 1] - e[:, 0]
    g = np.gcd(np.gcd(np.abs(d[:, 0]), np.abs(d[:, 1])), np.abs(d[:, 2]))
    step = d // g[:, None]
    reps = np.maximum(g - 1, 0)
    idx = np.repeat(np.arange(len(e)), reps)
    k = np.arange(idx.size) - np.repeat(np.cumsum(reps) - reps, reps) + 1
    pts = u[idx] + step[idx] * k[:, None]
    hit = np.isin(_pack(pts), vkeys)
    assert not hit.any(), f"T-junction: vertex {pts[hit][0]} inside edge {e[idx[hit][0]].tolist()}"


def signed_volume(t):
    return float(np.einsum("ij,ij->i", t[:, 0], np.cross(t[:, 1], t[:, 2])).sum()) / 6.0


def check_all(f, smoothing=0.0, tjunctions=True):
    m, b, tri, front, back = full_surface(f, smoothing)
    assert tri.shape[0] > 0
    assert_closed_per_label(tri, front, back)
    assert_no_duplicates_or_degenerates(tri)
    if tjunctions:
        assert_no_t_junctions(tri)
    # the caps (-4 caps of junctions' not-defined parts included) tile the box surface exactly once
    side = float((1 << f.N) * lattice.FINE)
    cb = b.triangles.astype(np.float64)
    cr = np.cross(cb[:, 1] - cb[:, 0], cb[:, 2] - cb[:, 0])
    outward = np.where(b.tri_face % 2 == 1, 1.0, -1.0) * cr[np.arange(len(cr)), b.tri_face // 2]
    assert (outward > 0).all(), "a cap points into the box"
    for face in range(6):
        area = outward[b.tri_face == face].sum() / 2
        assert abs(area - side * side) < 1e-6 * side * side
    # squares and their triangles agree
    sq = b.tri_rect >= 0
    assert (b.back[sq] == b.rect_label[b.tri_rect[sq]]).all()
    # every label's closed surface encloses positive volume (normals out of the label)
    for L in set(back.tolist()) - {OUTSIDE, UNDEFINED}:
        t = np.concatenate([tri[back == L], tri[front == L][:, ::-1]]).astype(np.float64)
        assert signed_volume(t) > 0, f"label {L} oriented inward"
    return m, b, tri, front, back


# ---------------------------------------------------------------- tests
def test_polygon_rule_matches_face_ambiguity_rule():
    # quad labels ccw; L on one diagonal
    assert polygon_connected([0, 1, 0, 2], 0)  # other diagonal two labels -> connected
    assert polygon_connected([0, 1, 0, 1], 0) and not polygon_connected([0, 1, 0, 1], 1)
    assert polygon_connected([3, 1, 3, 1], 1) and not polygon_connected([3, 1, 3, 1], 3)
    # split border edges: binary polygons decide alike for both labels
    assert polygon_connected([0, 1, 0, 1, 1, 0], 0) and not polygon_connected([0, 1, 0, 1, 1, 0], 1)


def test_uniform_sphere_closed_and_volume():
    N = 5
    f = MiniForest(N, sphere_field(N, (0.5, 0.5, 0.5), 0.3))
    f.subdivide(np.ones(f.origin.shape[0], bool))
    f.subdivide(np.ones(f.origin.shape[0], bool))  # uniform level 5
    m, b, tri, front, back = check_all(f)
    assert not m.transition.any()
    t = np.concatenate([tri[back == 1], tri[front == 1][:, ::-1]]).astype(float) / lattice.FINE
    vol = signed_volume(t) / (1 << N) ** 3
    # midpoint vertices on a 32³ lattice (radius 9.6 cells) give 0.39 % (deterministic); the bound
    # leaves 4× that for a different but valid triangulation, and catches a vertex bias of 1/8 edge
    # (≈ 2 %) that keeps the surface closed
    assert abs(vol - 4 / 3 * math.pi * 0.3 ** 3) < 0.015 * vol, vol
    # the sphere does not touch the box: label 0's caps cover the whole box surface
    assert set(b.back.tolist()) == {0}
    assert b.rect_size.min() == 1 << (N - 3)  # all caps merged up to root squares


def test_adaptive_sphere_has_transition_cells_and_is_closed():
    N = 6
    rng = np.random.default_rng(1)
    f = surface_refined(N, sphere_field(N, (0.45, 0.5, 0.55), 0.33), rounds=3, rng=rng, p=0.6)
    m, b, tri, front, back = check_all(f)
    assert m.transition.sum() > 10
    assert set(np.unique(m.cell_kind).tolist()) >= {EMPTY, BINARY, TRANSITION}


@pytest.mark.parametrize("smoothing", [0.0, 1.0])
def test_voronoi_triple_lines_and_box_cut(smoothing):
    N = 5
    sites = [(0.2, 0.3, 0.4), (0.8, 0.2, 0.6), (0.5, 0.9, 0.3), (0.4, 0.5, 0.95)]
    rng = np.random.default_rng(2)
    f = surface_refined(N, voronoi_field(N, sites), rounds=2, rng=rng, p=0.5)
    m, b, tri, front, back = check_all(f, smoothing)
    assert (m.cell_kind == GENERAL).any()
    assert (front == UNDEFINED).any()  # junctions of the §2.2 dissection
    assert set(b.back.tolist()) == {UNDEFINED, 0, 1, 2, 3}  # every region cut by the box, -4 at triple points


def test_smoothing_moves_vertices_but_keeps_them_on_edges():
    N = 5
    fn = sphere_field(N, (0.5, 0.5, 0.5), 0.31)
    f = MiniForest(N, fn)
    f.subdivide(np.ones(f.origin.shape[0], bool)); f.subdivide(np.ones(f.origin.shape[0], bool))
    a = mesh_leaves(f.leaves(), cache=f.cache, max_level=N, smoothing=0.0)
    s = mesh_leaves(f.leaves(), cache=f.cache, max_level=N, smoothing=1.0)
    assert a.triangles.shape == s.triangles.shape
    moved = (a.triangles != s.triangles).any(axis=(1, 2))
    assert moved.mean() > 0.3
    # still exactly one coordinate off the lattice (vertices slide along their edge)
    off = (s.triangles % lattice.FINE != 0).sum(axis=2)
    assert (off == 1).all()
    # smoothing brings vertices closer to the true sphere on average
    c = np.array([0.5, 0.5, 0.5]) * (1 << N)

    def err(mm):
        v = mm.triangles.reshape(-1, 3) / lattice.FINE
        return np.abs(np.linalg.norm(v - c, axis=1) - 0.31 * (1 << N)).mean()
    assert err(s) < err(a)


@settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.too_slow],
          phases=[Phase.explicit, Phase.reuse, Phase.generate])
@given(seed=st.integers(0, 10_000), k=st.integers(2, 4), rounds=st.integers(1, 2),
       p=st.floats(0.2, 1.0), smoothing=st.sampled_from([0.0, 0.5, 1.0]))
def test_random_refinements_random_labels_closed(seed, k, rounds, p, smoothing):
    N = 5
    rng = np.random.default_rng(seed)
    f = MiniForest(N, random_field(seed, k))
    # random subdivisions of a 2×2×2-root corner region, then 2:1 balance
    for _ in range(rounds):
        near = (f.origin < (1 << (N - 2))).all(axis=1)
        f.subdivide(near & (rng.random(f.origin.shape[0]) < p))
        f.balance()
    check_all(f, smoothing)


def test_random_forests_exercise_every_face_sampling():
    """The generator produces transition leaves with split edges but no face centre (finer edge
    neighbours only) and with 3×3 faces, plain leaves and general leaves."""
    from basinviz.octree.surface import leaf_samples
    N = 5
    f = MiniForest(N, random_field(11, 3))
    rng = np.random.default_rng(11)
    near = (f.origin < (1 << (N - 2))).all(axis=1)
    f.subdivide(near & (rng.random(f.origin.shape[0]) < 0.5))
    f.balance()
    lv = f.leaves()
    s = leaf_samples(lv.origin, lv.level, lv.labels, cache=f.cache, max_level=N)
    opt = s[:, 8:] != f.cache.MISSING
    from basinviz.octree import transition as tr
    centre_cols = [i for i, g in enumerate(tr.OPTIONAL_G) if (tr.GRID[g] == 1).sum() == 2]
    mid_cols = [i for i in range(18) if i not in centre_cols]
    edge_only = opt[:, mid_cols].any(1) & ~opt[:, centre_cols].any(1)
    with_centre = opt[:, centre_cols].any(1)
    assert edge_only.sum() > 5 and with_centre.sum() > 5
    m, b, tri, front, back = check_all(f)
    assert (m.cell_kind == TRANSITION).sum() > 10 and (m.cell_kind == GENERAL).sum() > 10


def test_every_transition_configuration_of_one_face_side():
    """All 2^9 binary labelings of a coarse leaf's 3×3 face samples (finer neighbour beyond)."""
    N = 5
    s = 1 << (N - 3)
    for bits in range(512):
        def fn(p, bits=bits):
            # points on the plane x = s inside root (1,0,0)'s low face get the pattern
            out = np.zeros(len(p), np.int16)
            on = (p[:, 0] == s) & (p[:, 1] <= s) & (p[:, 2] <= s)
            i = (p[on, 1] * 2 // s) + 3 * (p[on, 2] * 2 // s)
            out[on] = (bits >> i) & 1
            return out
        f = MiniForest(N, fn)
        f.subdivide((f.origin == 0).all(axis=1))  # refine root (0,0,0): its +x face is 3×3 for root (1,0,0)
        m, b, tri, front, back = full_surface(f)
        # label 1 exists exactly when a bit is set: then there is an interior surface (the caps are
        # always there), and the coarse leaf
        # (root (1,0,0)) meshes its face pattern as a transition cell
        assert (m.triangles.shape[0] > 0) == (bits != 0), bits
        if bits == 0:
            continue
        assert set(m.back.tolist()) | set(m.front.tolist()) == {0, 1}, bits
        lv = f.leaves()
        coarse = np.flatnonzero((lv.origin == [s, 0, 0]).all(axis=1) & (lv.level == 3))
        assert coarse.size == 1 and m.transition[coarse[0]], bits
        assert_closed_per_label(tri, front, back)
        assert_no_duplicates_or_degenerates(tri)
        # T-junctions on label 1's surface: the only part the pattern changes (the rest is the all-0
        # forest's surface); keeps the 512 cases cheap
        assert_no_t_junctions(tri[(front == 1) | (back == 1)])


def _patches(f, roots=None):
    """{(root origin, face): set of cap triangles} via boundary_patch per (root, box face)."""
    from basinviz.octree.boundary import boundary_patch
    lv = f.leaves()
    r = 1 << (f.N - 3)
    root_of = lv.origin // r
    out = {}
    keys = {tuple(x) for x in root_of.tolist()} if roots is None else roots
    for ro in keys:
        sel = (root_of == ro).all(axis=1)
        sub = Leaves(lv.origin[sel], lv.level[sel], lv.labels[sel])
        for face in range(6):
            a, side = face // 2, face % 2
            if ro[a] != (7 if side else 0):
                continue
            bp = boundary_patch(sub, face=face, cache=f.cache, max_level=f.N)
            out[(ro, face)] = {(tuple(map(tuple, t)), int(b)) for t, b in zip(bp.triangles.tolist(), bp.back.tolist())}
    return out


def test_boundary_patches_are_local():
    """Re-emitting only the patches whose leaves changed or whose leaves' samples changed (the
    leaves re-meshed beside a refinement) reproduces the full recomputation."""
    from basinviz.octree.surface import leaf_samples
    N = 5
    fn = voronoi_field(N, [(0.1, 0.2, 0.3), (0.6, 0.1, 0.5), (0.3, 0.7, 0.2)])
    f = MiniForest(N, fn)
    before = _patches(f)
    old = f.leaves()
    old_s = leaf_samples(old.origin, old.level, old.labels, cache=f.cache, max_level=N)
    old_map = {(tuple(o), int(l)): s.tobytes() for o, l, s in zip(old.origin.tolist(), old.level.tolist(), old_s)}
    rng = np.random.default_rng(7)
    f.subdivide(f.nonempty_corners() & (rng.random(f.origin.shape[0]) < 0.3))
    f.balance()
    new = f.leaves()
    new_s = leaf_samples(new.origin, new.level, new.labels, cache=f.cache, max_level=N)
    r = 1 << (N - 3)
    touched = {tuple((o // r).tolist()) for o, l, s in zip(new.origin, new.level.tolist(), new_s)
               if old_map.get((tuple(o.tolist()), l)) != s.tobytes()}
    assert 0 < len(touched) < 512
    after = dict(before)
    after.update(_patches(f, touched))
    full = _patches(f)
    assert after.keys() == full.keys()
    assert all(after[k] == full[k] for k in full)
