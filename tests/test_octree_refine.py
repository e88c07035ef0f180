"""Adaptive progressive refinement (§3, §3.2, §3.4) on analytic label fields and Game3D."""
from __future__ import annotations

import numpy as np
import pytest
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st

from basinviz import lattice
from basinviz.octree import Model, Refiner
from basinviz.systems import system


def closed_per_label(tri, front, back):
    """Per label ≥ -2: faces with back=L plus flipped faces with front=L pair every directed edge."""
    tri = np.asarray(tri, np.int64)
    if len(tri) == 0:
        return True
    verts, inv = np.unique(tri.reshape(-1, 3), axis=0, return_inverse=True)
    ids = inv.reshape(-1, 3)
    V = len(verts)
    for L in np.unique(np.concatenate([front, back])):
        if L < -2:
            continue
        f = np.concatenate([ids[back == L], ids[front == L][:, ::-1]])
        e = np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]])
        fw = np.sort(e[:, 0] * V + e[:, 1])
        bw = np.sort(e[:, 1] * V + e[:, 0])
        if not np.array_equal(fw, bw):
            return False
    return True


def no_duplicate_faces(tri):
    tri = np.asarray(tri, np.int64)
    if len(tri) == 0:
        return True
    _, inv = np.unique(tri.reshape(-1, 3), axis=0, return_inverse=True)
    ids = np.sort(inv.reshape(-1, 3), axis=1)
    return len(np.unique(ids, axis=0)) == len(ids)


def record_classifications(r):
    """Wrap the refiner's classifier; returns the list of lattice keys per call."""
    calls = []
    orig = r._classify_domain
    lo, hi = (np.asarray(x, float) for x in r.spec.domain)

    def wrapped(X):
        P = (np.asarray(X) - lo) / (hi - lo) * (1 << r.max_level)
        Pi = np.rint(P).astype(np.int64)
        assert np.allclose(P, Pi, atol=1e-6), "classified a point off the lattice"
        calls.append(lattice.point_keys(Pi))
        return orig(X)

    r._classify_domain = wrapped
    return calls


fields = st.one_of(
    st.builds(lambda ra, rb, sep: system("spheres", ra=ra, rb=rb, sep=sep),
              st.floats(0.3, 0.6), st.floats(0.2, 0.5), st.floats(0.4, 1.2)),
    st.builds(lambda R, r: system("torus", R=R, r=r), st.floats(0.35, 0.65), st.floats(0.15, 0.3)),
    st.just(system("voronoi")),
)


@given(spec=fields, smoothing=st.sampled_from([0.0, 0.5]), units=st.sampled_from([16, 64]))
@settings(max_examples=3, deadline=None, suppress_health_check=[HealthCheck.too_slow],
          phases=[Phase.explicit, Phase.reuse, Phase.generate])
def test_every_intermediate_model_is_closed_and_replays(spec, smoothing, units):
    r = Refiner(spec, max_level=5, smoothing=smoothing)
    calls = record_classifications(r)
    model = Model()
    n = 0
    while not r.done:
        cs = r.step(units=units)
        model.apply(cs)
        tri, fr, bk, _ = model.soup()
        assert closed_per_label(tri, fr, bk), f"model after step {cs.step} not closed per label"
        assert no_duplicate_faces(tri)
        n += 1
        assert n < 500
    keys = np.concatenate(calls)
    assert len(np.unique(keys)) == len(keys), "a lattice point was classified twice"
    assert r.stats()["classified_points"] == len(keys)
    # replaying all change sets gives exactly the model re-triangulated from scratch
    a = model.soup()
    b = r.current_model().soup()
    for x, y in zip(a, b):
        assert np.array_equal(x, y)
    # forest invariant 1: the corner cache holds exactly the corners of the current leaves
    L = r.forest.leaves()
    corners = L.origin[:, None, :] + lattice.morton_decode(np.arange(8))[None] * (1 << (5 - L.level))[:, None, None]
    assert np.array_equal(np.unique(lattice.point_keys(corners.reshape(-1, 3))), r.forest.cache.items()[0])


def test_adaptive_model_matches_uniform_mesh():
    from scipy.spatial import cKDTree

    from basinviz.classify import classify
    from basinviz.mesh import extract

    N = 6
    spec = system("spheres")
    r = Refiner(spec, max_level=N).run()
    tri, fr, bk, kind = r.current_model().soup()
    lo, hi = (np.asarray(x, float) for x in spec.domain)
    n = 1 << N
    ax = np.arange(n + 1)
    P = np.stack(np.meshgrid(ax, ax, ax, indexing="ij"), -1).reshape(-1, 3)
    vol = classify(spec, lattice.lattice_to_domain(P, lo, hi, max_level=N)).labels.reshape(n + 1, n + 1, n + 1)
    um = extract(vol, lo=lo, hi=hi)
    surf = kind != 2  # compare the basin surfaces; caps are quadtree-merged on the octree side
    a_pts = lattice.lattice_to_domain(tri[surf].reshape(-1, 3) / lattice.FINE, lo, hi, max_level=N)
    a_cent = lattice.lattice_to_domain(tri[surf].mean(axis=1) / lattice.FINE, lo, hi, max_level=N)
    u_tri = um.vertices[um.faces[um.kind != 2]]
    u_pts = np.concatenate([u_tri.reshape(-1, 3), u_tri.mean(axis=1)])
    h = float((hi - lo)[0]) / n
    d1 = cKDTree(u_pts).query(np.concatenate([a_pts, a_cent]))[0]
    d2 = cKDTree(np.concatenate([a_pts, a_cent])).query(u_pts)[0]
    assert np.quantile(d1, 0.99) <= h and np.quantile(d2, 0.99) <= h
    inter = kind == 0
    pairs_a = {(int(min(f, b)), int(max(f, b))) for f, b in zip(fr[inter], bk[inter]) if f > -3 and b > -3}
    ui = um.kind == 0
    pairs_u = {(int(min(f, b)), int(max(f, b))) for f, b in zip(um.front[ui], um.back[ui]) if f > -3 and b > -3}
    assert pairs_a == pairs_u
    # adaptivity pays: far fewer classifications than the full grid
    assert r.stats()["classified_points"] < 0.5 * (n + 1) ** 3


def test_selective_order_follows_view_direction():
    spec = system("spheres")
    means = {}
    for d in ((1.0, 0.0, 0.0), (-1.0, 0.0, 0.0)):
        r = Refiner(spec, max_level=5)
        r.step()
        for _ in range(12):
            open_before = ~r.udone.copy()
            order = r.unit_order(d)
            cs = r.step(view_dir=d)
            u = r.history[-1][0]
            # every unit nearer than the refined one was finished (or had nothing to refine)
            nearer = order[: int(np.flatnonzero(order == u)[0])]
            assert not cs.is_empty()
            assert (r.udone[nearer] | ~open_before[nearer]).all()
        f = r.forest
        live = f.live()
        fine = live[f.lev[live] == 5]
        means[d[0]] = f.org[fine, 0].mean()
    assert means[1.0] < means[-1.0]  # looking along +x refines the low-x side first


def test_smooth_order_finishes_levels_in_order():
    r = Refiner(system("torus"), max_level=5)
    r.step()
    levels = []
    while not r.done:
        cs = r.step(units=16)
        if not cs.is_empty():
            levels.append(cs.level)
    assert levels == sorted(levels)  # all units to level l before any goes to l+1
    assert set(levels) == {3, 4}


def test_general_leaves_refined_and_kinds_reported():
    r = Refiner(system("voronoi"), max_level=5).run()
    st_ = r.stats()
    share = st_["kind_share"]
    assert abs(sum(share.values()) - 1) < 1e-9
    f = r.forest
    live = f.live()
    # general leaves only at the finest level (they are always subdivided, §3.4)
    assert (f.lev[live][f.kind[live] == 2] == 5).all() and (f.kind[live] == 2).any()
    assert st_["memory_bytes"] / st_["classified_points"] < 200


def test_curvature_threshold_saves_classifications():
    spec = system("spheres")
    a = Refiner(spec, max_level=5).run().stats()["classified_points"]
    rb = Refiner(spec, max_level=5, curvature=20.0).run()
    b = rb.stats()["classified_points"]
    assert b < a
    tri, fr, bk, _ = rb.current_model().soup()
    assert closed_per_label(tri, fr, bk)


def test_probes_find_a_missed_ball():
    # a tiny ball far from other surfaces: corners of the level-3 grid miss it
    spec = system("spheres", ra=0.07, rb=0.05, sep=1.2, rin=0.0)
    plain = Refiner(spec, max_level=6).run()
    probed = Refiner(spec, max_level=6, probes=24).run()
    tri, fr, bk, _ = probed.current_model().soup()
    assert closed_per_label(tri, fr, bk)
    found = set(np.unique(np.concatenate([fr, bk])).tolist())
    assert probed.stats()["probe_hits"] > 0
    _, pf, pb, _ = plain.current_model().soup()
    missed = set(np.unique(np.concatenate([pf, pb])).tolist())
    assert found >= {1, 3} and not missed >= {1, 3}


def test_bad_settings_are_rejected():
    spec = system("torus")
    with pytest.raises(ValueError, match="max_level"):
        Refiner(spec, max_level=20)
    with pytest.raises(ValueError, match="curvature"):
        Refiner(spec, max_level=5, curvature=-1)
    r = Refiner(spec, max_level=5)
    r.step()
    with pytest.raises(ValueError, match="view_dir"):
        r.step(view_dir=(0, 0, 0))


def test_game3d_level6_closed_with_all_five_regions():
    r = Refiner(system("game3d"), max_level=6).run()
    tri, fr, bk, _ = r.current_model().soup()
    assert closed_per_label(tri, fr, bk)
    labels = set(np.unique(np.concatenate([fr, bk])).tolist()) - {-3, -4}
    assert labels == {-1, 0, 1, 2, 3}
    assert r.stats()["classified_points"] < 0.3 * 65 ** 3


def test_full_changeset_after_batch_run_and_mid_session():
    spec = system("torus")
    r = Refiner(spec, max_level=5)
    r.run(until_level=4, emit=False)  # batch: no change sets
    m = Model()
    m.apply(r.full_changeset())
    assert all(np.array_equal(x, y) for x, y in zip(m.soup(), r.current_model().soup()))
    # continue progressively on the same client model, then resend everything mid-session
    for _ in range(3):
        m.apply(r.step(units=8))
    m.apply(r.full_changeset())  # removes what was emitted, adds the whole model
    while not r.done:
        m.apply(r.step(units=64))
    tri, fr, bk, _ = m.soup()
    assert closed_per_label(tri, fr, bk)
    assert all(np.array_equal(x, y) for x, y in zip(m.soup(), r.current_model().soup()))


def test_refinement_test_equals_the_full_curvature_estimate():
    """The early-exit test the refiner uses (``_curved``) decides exactly as the full §3.1.1
    estimate compared with the threshold, at several thresholds and in chunks (the normal memo
    is kept across calls)."""
    import dataclasses

    r = Refiner(system("torus"), max_level=5, curvature=20.0).run()
    f = r.forest
    live = f.live()
    b = live[f.kind[live] == 1]
    full = np.concatenate([r.curvature_of(c) for c in np.array_split(b, 3)])
    assert np.isfinite(full).any() and (full < 20).any() and (full >= 20).any()
    for thr in (2.0, 20.0, 45.0):
        r.settings = dataclasses.replace(r.settings, curvature=thr)
        got = np.concatenate([r._curved(c) for c in np.array_split(b, 4)])
        assert np.array_equal(got, full >= thr), thr
