"""basinviz.analysis on systems with known answers: analytic fields (D = 2, closed-form
fractions) and the sierpinski map (boundary dimension 1 + log2 3, fractions 1/2 by symmetry)."""
from __future__ import annotations

import math

import numpy as np
import pytest

import basinviz
from basinviz.analysis import (LeafSet, analyze, basin_entropy, basin_fractions, box_counting_dimension,
                               box_counts, uncertainty_dimension, wada_test)
from basinviz.analysis.dimension import default_eps, exponent_fit, region_box, uncertain_hits, uncertain_pairs
from basinviz.analysis.fit import fit_line
from basinviz.analysis.report import region_bounds
from basinviz.analysis.fractions import fractions_from_labels
from basinviz.octree import Refiner

LOG2_3 = math.log(3) / math.log(2)


@pytest.fixture(scope="module")
def torus():
    spec = basinviz.system("torus")
    return spec, Refiner(spec, max_level=7, curvature=0).run(emit=False)


@pytest.fixture(scope="module")
def plane():
    spec = basinviz.system_from_expressions("label = where(x + 0.3*y + 0.1*z < 0.05, 1, 0)", kind="field",
                                            domain=((-1, -1, -1), (1, 1, 1)), name="plane")
    return spec, Refiner(spec, max_level=7, curvature=0).run(emit=False)


@pytest.fixture(scope="module")
def sierpinski():
    spec = basinviz.system("sierpinski")
    return spec, Refiner(spec, max_level=7, curvature=0).run(emit=False)


def test_fit_line_recovers_a_slope_and_its_interval():
    rng = np.random.default_rng(3)
    x = np.arange(10.0)
    y = 2.5 * x + 1 + rng.normal(0, 0.1, 10)
    f = fit_line(x, y)
    assert f.lo < 2.5 < f.hi and f.hi - f.lo < 0.1
    g = fit_line(x, 2.5 * x + 1 + 3 * np.exp2(-x), extra=np.exp2(-x))  # the finite-size term is fitted
    assert g.slope == pytest.approx(2.5, abs=1e-9) and g.correction == pytest.approx(3.0, abs=1e-9)
    with pytest.raises(ValueError, match="at least 3 points"):
        fit_line([1.0, 2.0], [1.0, 2.0])


def test_fractions_flag_an_octree_value_outside_the_interval():
    labels = np.repeat([0, 1], [300, 700])
    ok = fractions_from_labels({0: 0.3, 1: 0.7}, labels)
    assert ok.flagged() == () and ok.get(0).lo < 0.3 < ok.get(0).hi
    bad = fractions_from_labels({0: 0.4, 1: 0.6}, labels)
    assert bad.flagged() == (0, 1)
    with pytest.raises(ValueError, match="no Monte-Carlo samples"):
        fractions_from_labels({0: 1.0}, np.zeros(0))


@pytest.mark.parametrize("name, exact", [("torus", 2 * math.pi ** 2 * 0.6 * 0.25 ** 2 / 8), ("plane", 0.525)])
def test_fractions_of_analytic_fields(name, exact, torus, plane):
    spec, r = {"torus": torus, "plane": plane}[name]
    fr = basin_fractions(spec, LeafSet.from_refiner(r).volumes, samples=40000, seed=5, catalog=r.catalog)
    b = fr.get(1)
    assert b.lo <= exact <= b.hi  # the closed form is inside the Monte-Carlo interval
    assert b.inside and fr.flagged() == ()  # and so is the octree's lattice volume
    assert abs(b.octree - exact) < 0.005


@pytest.mark.parametrize("name", ["torus", "plane"])
def test_smooth_boundaries_have_dimension_two(name, torus, plane):
    spec, r = {"torus": torus, "plane": plane}[name]
    leaves = LeafSet.from_refiner(r)
    levels, counts = box_counts(leaves)
    assert list(levels) == [3, 4, 5, 6, 7] and (np.diff(np.log2(counts)) > 1.8).all()
    box = box_counting_dimension(leaves)
    unc = uncertainty_dimension(spec, pairs=100000, seed=1)
    assert box.lo <= 2.0 <= box.hi and box.hi - box.lo < 0.1
    assert unc.lo <= 2.0 <= unc.hi and unc.hi - unc.lo < 0.2
    assert box.agrees(unc)


def spheres_boundary_area(ra, rin, rb, sep, **_):
    """Area of every label interface of the spheres field (closed form): sphere A (its cap inside
    B is the 1|3 interface), the nested sphere, and sphere B without its cap inside A (A wins)."""
    x_b = sep - (sep ** 2 + ra ** 2 - rb ** 2) / (2 * sep)  # from B's centre to the plane of the circle
    return 4 * math.pi * (ra ** 2 + rin ** 2 + rb ** 2) - 2 * math.pi * rb * (rb - x_b)


def test_uncertain_fraction_of_the_spheres_is_the_closed_form_at_each_eps():
    """f(ε) = area · ε / (2 · volume) for pairs at distance ε around a smooth surface (x uniform in
    the domain, direction uniform). Drawing x from the domain shrunk by ε (the earlier sampler)
    gives 1.10× at ε = 2^-6: 5 standard errors at this many pairs."""
    from scipy.stats import binomtest

    spec = basinviz.system("spheres")
    area = spheres_boundary_area(**dict(spec.values))
    eps = np.exp2([-6.0, -7.0, -8.0])
    n = 200000
    labels, _ = uncertain_pairs(spec, eps, pairs=n, seed=11)
    for e, (la, lb), h in zip(eps, labels, uncertain_hits(labels)):
        want = area * (e * 2.0) / (2 * 8.0)  # domain edge 2, volume 8
        assert binomtest(int(h), n, want).pvalue > 1e-3, (e, h / n, want)
        assert la.shape == lb.shape == (n,)


@pytest.mark.parametrize("seed", range(5))
def test_spheres_uncertainty_interval_holds_two_for_every_pair(seed):
    """The first five seeds at 100 000 pairs: D = 2 inside the interval overall and for every pair
    with enough uncertain pairs (0|1, 0|3, 1|2). The shrunk-box sampler missed it at seeds 0, 1, 4."""
    spec = basinviz.system("spheres")
    eps = default_eps()
    labels, _ = uncertain_pairs(spec, eps, pairs=100000, seed=seed)
    for pair in (None, (0, 1), (0, 3), (1, 2)):
        d = exponent_fit(eps, uncertain_hits(labels, pair), 100000, pair=pair)
        assert d.lo <= 2.0 <= d.hi, (pair, d.value, d.lo, d.hi)
        if pair is None:
            assert d.hi - d.lo < 0.15


def test_exponent_fit_drops_the_largest_eps_where_f_bends():
    """Synthetic binomial counts: a pure power law keeps every ε; f = 2ε(1 + 12ε) bends at large ε,
    the finite-size test drops ε there and the rest is nearer D = 2 than the straight line over all
    ε (bend_level=0), whose interval excludes it. (The test has the power of the data: a bend
    below the noise is not seen, so the remaining bias is of the order of the interval.)"""
    eps = default_eps()
    rng = np.random.default_rng(0)
    n = 10 ** 6
    straight = exponent_fit(eps, rng.binomial(n, 2 * eps), n)
    assert len(straight.scales) == 8 and straight.lo <= 2.0 <= straight.hi
    hits = rng.binomial(n, 2 * eps * (1 + 12 * eps))
    bent = exponent_fit(eps, hits, n)
    every = exponent_fit(eps, hits, n, bend_level=0.0)
    assert len(every.scales) == 8 and every.hi < 2.0
    assert max(bent.scales) < eps.max() and abs(bent.value - 2.0) < abs(every.value - 2.0)
    with pytest.raises(ValueError, match="too few uncertain pairs"):
        exponent_fit(eps, np.array([9, 7, 4, 3, 2, 1, 0, 0]), n)


@pytest.mark.parametrize("name", ["torus", "sierpinski"])
@pytest.mark.parametrize("seed", range(5))
def test_uncertainty_interval_holds_the_exact_dimension(name, seed):
    """The first five seeds at 100 000 pairs: the interval holds D = 2 (torus) and 1 + log2 3
    (sierpinski). Before the f ≤ 5 % scaling range the sierpinski intervals (2^-6 … 2^-13) missed
    2.585 at four of them (D = 2.596 … 2.609, 0.008–0.02 above)."""
    spec = basinviz.system(name)
    want = 2.0 if name == "torus" else 1 + LOG2_3
    d = uncertainty_dimension(spec, pairs=100000, seed=seed)
    assert d.lo <= want <= d.hi, (d.value, d.lo, d.hi, d.scales)
    assert d.hi - d.lo < (0.2 if name == "torus" else 0.05)


def test_exponent_fit_scaling_range_covers_the_sierpinski_dimension():
    """Binomial draws from the sierpinski set's f(ε) = C ε^α (1 − ε^0.585) (α = 2 − log2 3; the
    (2/3)^k of the dividing lines; it fits 3 M exact pairs per ε to 0.3 %) at ε = 2^-6 … 2^-19,
    100 000 pairs: with the f ≤ 5 % scaling range the 95 % interval holds 1 + log2 3 in at least
    90 % of 200 runs; fitting every ε (f_max = 1, the old range) it does in under half — the drift
    of the local slope (D = 2.63 at 2^-6) is below what the finite-size test can see."""
    eps = np.exp2(-np.arange(6.0, 20.0))
    alpha = 2.0 - LOG2_3
    f = 1.3876 * eps ** alpha * (1.0 - eps ** math.log2(1.5))
    rng = np.random.default_rng(4)
    n, runs = 100000, 200
    draws = rng.binomial(n, f, size=(runs, eps.size))
    want = 1 + LOG2_3

    def covered(**kw):
        ds = [exponent_fit(eps, h, n, **kw) for h in draws]
        return np.mean([d.lo <= want <= d.hi for d in ds]), ds

    ok, ds = covered()
    assert ok >= 0.90 and all(max(d.counts) <= 0.05 for d in ds)
    old, _ = covered(f_max=1.0)
    assert old < 0.5


def test_box_counting_in_a_region_equals_a_model_of_that_region(torus):
    """Counting only inside the octant [0, 1]³ of a level-7 model gives, level for level, the counts
    of a level-6 model refined over the octant alone (the same lattice); rounding and bad regions."""
    spec, r = torus
    leaves = LeafSet.from_refiner(r)
    octant = ((0.0, 0.0, 0.0), (1.0, 1.0, 1.0))
    lv, cnt = box_counts(leaves, region=octant)
    part = Refiner(spec.with_domain(*octant), max_level=6, curvature=0).run(emit=False)
    lv2, cnt2 = box_counts(LeafSet.from_refiner(part), min_level=2)
    assert list(lv) == [3, 4, 5, 6, 7] and list(lv2) == [2, 3, 4, 5, 6] and list(cnt) == list(cnt2)
    assert (cnt < box_counts(leaves)[1]).all()  # fewer boxes than the whole domain's
    d = box_counting_dimension(leaves, region=octant)
    assert d.lo <= 2.0 <= d.hi and d.hi - d.lo < 0.1
    # a region rounds inward to whole level-3 boxes (edge 1/4 in this domain)
    a, b = region_box(leaves, ((0.1, -0.3, 0.0), (0.9, 1.0, 0.26)), 3)
    assert a.tolist() == [80, 48, 64] and b.tolist() == [112, 128, 80]
    assert region_bounds(leaves, ((0.1, -0.3, 0.0), (0.9, 1.0, 0.26)), 3) == ((0.25, -0.25, 0.0), (0.75, 1.0, 0.25))
    for bad, msg in ((((0, 0, 0), (2, 1, 1)), "not inside the domain"), (((0, 0, 0), (1, -1, 1)), "must exceed"),
                     (((0.0, 0.0, 0.0), (0.2, 0.2, 0.2)), "no whole box of level 3"), ((1, 2, 3), "two corners")):
        with pytest.raises(ValueError, match=msg):
            box_counts(leaves, region=bad)


def test_box_counting_in_a_region_needs_curvature_0_only_there():
    """A curvature-20 torus leaves flat parts of its boundary at level 5, so the whole domain cannot be
    counted to level 6; in a corner box where every boundary leaf reached level 6 the counts go to
    6 and equal those of a curvature-0 model in the same box."""
    spec = basinviz.system("torus")
    adaptive = LeafSet.from_refiner(Refiner(spec, max_level=6, curvature=20).run(emit=False))
    full = LeafSet.from_refiner(Refiner(spec, max_level=6, curvature=0).run(emit=False))
    assert box_counts(adaptive)[0].max() == 5
    with pytest.raises(ValueError, match="at least 4 levels"):
        box_counting_dimension(adaptive)
    corner = ((-1.0, -1.0, -0.5), (-0.5, -0.5, 0.0))
    lv, cnt = box_counts(adaptive, region=corner, min_level=2)
    assert list(lv) == [2, 3, 4, 5, 6]
    assert list(cnt) == list(box_counts(full, region=corner, min_level=2)[1])
    d = box_counting_dimension(adaptive, region=corner, min_level=2)
    assert d.lo <= 2.0 <= d.hi


def test_analyze_in_a_region_measures_both_dimensions_there(torus):
    spec, r = torus
    rep = analyze(r, samples=5000, pairs=60000, region=((0.0, 0.0, 0.0), (1.0, 1.0, 1.0)), seed=3)
    assert rep.region == ((0.0, 0.0, 0.0), (1.0, 1.0, 1.0)) and rep.to_dict()["region"] == [[0, 0, 0], [1, 1, 1]]
    box, unc = rep.dimension("box counting"), rep.dimension("uncertainty exponent")
    assert box.counts == tuple(box_counts(LeafSet.from_refiner(r), region=rep.region)[1])
    assert box.lo <= 2.0 <= box.hi and unc.lo <= 2.0 <= unc.hi and box.agrees(unc)


def test_sierpinski_dimension_both_estimators(sierpinski):
    spec, r = sierpinski
    want = 1 + LOG2_3
    box = box_counting_dimension(LeafSet.from_refiner(r))
    unc = uncertainty_dimension(spec, pairs=100000, seed=1, catalog=r.catalog)
    assert abs(box.value - want) < 0.05 and abs(unc.value - want) < 0.05
    assert box.lo <= want <= box.hi and unc.lo <= want <= unc.hi  # both intervals hold the exact value
    assert box.agrees(unc)
    assert max(unc.counts) <= 0.05 and min(unc.scales) < default_eps().min()  # its scaling range: finer ε added
    smooth = box_counting_dimension(LeafSet.from_refiner(r), pair=(0, 1))
    assert smooth.value == box.value  # two basins: the pair is the whole boundary


def test_sierpinski_fractions_are_one_half_and_the_lattice_bias_is_flagged(sierpinski):
    spec, r = sierpinski
    fr = basin_fractions(spec, LeafSet.from_refiner(r).volumes, samples=40000, seed=2, catalog=r.catalog)
    for b in fr.basins:
        assert b.lo <= 0.5 <= b.hi
    # corner samples of a fractal boundary on a lattice offset from its dyadic squares are biased:
    # the check catches that the octree volume is off
    assert fr.flagged() == (0, 1)


def test_entropy_ln2_test(torus, sierpinski):
    smooth = basin_entropy(LeafSet.from_refiner(torus[1]))
    assert 0 < smooth.s_b < smooth.s_bb < math.log(2) and not smooth.fractal
    assert smooth.boundary_boxes == box_counts(LeafSet.from_refiner(torus[1]))[1][1]  # level-4 boundary boxes
    frac = basin_entropy(LeafSet.from_refiner(sierpinski[1]), box_level=4)
    assert frac.s_bb > smooth.s_bb
    with pytest.raises(ValueError, match="box_level"):
        basin_entropy(LeafSet.from_refiner(torus[1]), box_level=9)


def test_entropy_of_a_box_split_in_half_is_ln2():
    # one level-3 box made of eight level-4 leaves: four of label 0, four of label 1
    o = np.array([(i & 1, (i >> 1) & 1, (i >> 2) & 1) for i in range(8)], np.int64)
    lab = np.repeat(np.where(o[:, 0] == 0, 0, 1).astype(np.int16)[:, None], 8, axis=1)
    leaves = LeafSet(origin=o, level=np.full(8, 4), kind=np.zeros(8, np.uint8), labels=lab, max_level=4,
                     domain=((0, 0, 0), (1, 1, 1)), volumes={0: 0.5, 1: 0.5})
    # the leaves are simple, so no box is mixed at their own level; a mixed leaf makes it so
    lab2 = lab.copy()
    lab2[0, 1] = 1
    kind = np.zeros(8, np.uint8)
    kind[0] = 1
    e = basin_entropy(LeafSet(origin=o, level=np.full(8, 4), kind=kind, labels=lab2, max_level=4,
                              domain=leaves.domain, volumes=leaves.volumes), box_level=3)
    p = np.array([31, 33]) / 64  # corner shares in the one level-3 box
    assert e.boundary_boxes == 1 and e.s_bb == pytest.approx(-(p * np.log(p)).sum())


def test_entropy_per_pair_on_the_spheres_and_on_interleaved_slabs():
    """Per basin pair: the boxes of the a|b boundary are those holding a leaf with both labels, the
    boxes of the pair's box counts; the nested sphere's 1|2 interface is smooth and meets no third
    basin (S_bb(1, 2) < ln 2); 0 and 2, 2 and 3 never meet; on slabs of period 3 cells
    every box of the 0|1 boundary holds basin 2 too, so S_bb(0, 1) ≈ ln 3 passes the ln 2 test
    (a two-basin entropy renormalised to the pair could not exceed ln 2)."""
    spec = basinviz.system("spheres")
    leaves = LeafSet.from_refiner(Refiner(spec, max_level=6, curvature=0).run(emit=False))
    e = basin_entropy(leaves, box_level=3)
    assert {p.pair for p in e.pairs} == {(a, b) for a in range(4) for b in range(a + 1, 4)}
    p12 = e.pair(2, 1)
    assert p12.pair == (1, 2) and p12.boundary_boxes > 0
    assert 0 < p12.s_bb < math.log(2) and not p12.fractal and p12.s_b < e.s_b
    for a, b in ((0, 2), (2, 3)):  # never touch (a level-3 box may hold 0, 1 and 2: not a 0|2 boundary)
        assert e.pair(a, b).boundary_boxes == 0 and e.pair(a, b).s_bb == 0.0
    for p in e.pairs:  # the boxes box counting counts at level 3
        lv, cnt = box_counts(leaves, p.pair)
        assert p.boundary_boxes == (cnt[list(lv).index(3)] if len(lv) else 0)
    for p in e.pairs:  # every pair's boxes are boundary boxes
        assert p.boundary_boxes <= e.boundary_boxes and p.s_b <= e.s_b + 1e-12
    d = e.to_dict()["pairs"]["1,2"]
    assert d["pair"] == [1, 2] and d["boundary_boxes"] == p12.boundary_boxes
    slabs = basinviz.system_from_expressions("label = mod(floor(x * 64 + 0.5), 3)", kind="field",
                                             domain=((0, 0, 0), (1, 1, 1)), name="slabs")
    s = basin_entropy(LeafSet.from_refiner(Refiner(slabs, max_level=6, curvature=0).run(emit=False)), box_level=3)
    for p in s.pairs:
        assert p.boundary_boxes == 8 ** 3 and abs(p.s_bb - math.log(3)) < 0.01 and p.fractal
    with pytest.raises(ValueError, match="two different labels"):
        basin_entropy(leaves, box_level=3, pairs=[(1, 1)])


def test_wada_voronoi_triple_lines_are_not_wada():
    spec = basinviz.system("voronoi")
    r = Refiner(spec, max_level=6, curvature=0).run(emit=False)
    res = {w.triple: w for w in wada_test(LeafSet.from_refiner(r))}
    assert len(res) == 10  # five cells, every triple
    for w in res.values():
        assert w.verdict != "wada"
        assert w.shares[1] <= w.shares[2] <= w.shares[4] < 0.5
    assert any(w.meeting_cells > 0 for w in res.values())  # triple lines exist


def test_wada_on_an_interleaved_field_is_wada():
    # three basins in thin slabs of period 3 cells: every boundary cell sees all three within 2 cells
    spec = basinviz.system_from_expressions("label = mod(floor(x * 64 + 0.5), 3)", kind="field",
                                            domain=((0, 0, 0), (1, 1, 1)), name="slabs")
    r = Refiner(spec, max_level=6, curvature=0).run(emit=False)
    (w,) = wada_test(LeafSet.from_refiner(r))
    assert w.triple == (0, 1, 2) and w.shares[2] == 1.0 and w.verdict == "wada"


def test_analyze_report_on_spheres():
    spec = basinviz.system("spheres")
    r = Refiner(spec, max_level=6, curvature=0).run(emit=False)
    rep = analyze(r, samples=20000, pairs=40000)
    d = rep.to_dict()
    assert {b["label"] for b in d["fractions"]["basins"]} == {0, 1, 2, 3}
    v = dict(spec.values)
    a, b, dd = v["ra"], v["rb"], v["sep"]
    lens = math.pi * (a + b - dd) ** 2 * (dd ** 2 + 2 * dd * b - 3 * b ** 2 + 2 * dd * a + 6 * a * b - 3 * a ** 2) / (12 * dd)
    ball = lambda r: 4 / 3 * math.pi * r ** 3  # noqa: E731
    exact = {2: ball(v["rin"]) / 8, 1: (ball(a) - ball(v["rin"])) / 8, 3: (ball(b) - lens) / 8}
    exact[0] = 1 - sum(exact.values())
    for f in d["fractions"]["basins"]:  # the closed-form volumes inside every Monte-Carlo interval
        assert f["interval"][0] <= exact[f["label"]] <= f["interval"][1], f
        assert abs(f["octree"] - exact[f["label"]]) < 0.004
    assert d["fractions"]["flagged"] == []  # and so is every octree volume
    assert set(d["dimension"]) == {"box counting", "uncertainty exponent"}
    for est in d["dimension"].values():
        lo, hi = est["all"]["interval"]
        assert lo < est["all"]["value"] < hi
        for key, e in est.items():  # every measure holds the exact D = 2, overall and per pair
            assert e["interval"][0] <= 2.0 <= e["interval"][1], key
    assert "0,1" in d["dimension"]["box counting"]
    assert d["wada"] and all(w["verdict"] != "wada" for w in d["wada"])
    assert not d["entropy"]["fractal_by_ln2"]
    big = sorted(f["label"] for f in d["fractions"]["basins"])  # the report's pairs: those of the dimensions
    assert sorted(d["entropy"]["pairs"]) == sorted(f"{a},{b}" for a in big for b in big if a < b)


@pytest.mark.slow
@pytest.mark.parametrize("name", ["game3d", "newton3d"])
def test_game3d_and_newton3d_every_measure_with_intervals_and_agreeing_dimensions(name):
    r = Refiner(basinviz.system(name), max_level=6, curvature=0).run(emit=False)
    rep = analyze(r, samples=20000, pairs=20000)
    box, unc = rep.dimension("box counting"), rep.dimension("uncertainty exponent")
    assert box.lo < box.value < box.hi and unc.lo < unc.value < unc.hi
    assert box.agrees(unc)  # the two estimators agree within their intervals
    assert 1.8 < unc.value < 2.9
    for b in rep.fractions.basins:
        assert b.lo <= b.mc <= b.hi
    assert len(rep.fractions.basins) == {"game3d": 5, "newton3d": 8}[name]
    assert rep.entropy.boundary_boxes > 0 and rep.entropy.s_bb_err > 0
    assert rep.wada and all(w.verdict in ("wada", "partial", "not wada") for w in rep.wada)
    if name == "newton3d":  # Newton basins: some triples see all three basins around every boundary cell
        assert any(w.verdict == "wada" for w in rep.wada)
    else:  # Game3D at the defaults: no triple is Wada
        assert all(w.verdict != "wada" for w in rep.wada)


def test_fraction_flags_by_chance_alone():
    """The chance that some exact octree fraction is flagged: 1 − 0.95^k for k basins."""
    labels = np.repeat([0, 1, 2, 3, 4], 200)
    fr = fractions_from_labels({k: 0.2 for k in range(5)}, labels)
    assert fr.chance_flag == pytest.approx(1 - 0.95 ** 5) and fr.to_dict()["chance_flag"] == fr.chance_flag


def test_game3d_level6_basin_flag_is_sampling_noise_not_a_lattice_bias():
    """At level 6 basin 1 (an off-diagonal fixed point) is flagged with 20 000 Monte-Carlo points. Not
    a bias of the corner-shared leaf volumes: the three off-diagonal basins, images of one another
    under the cyclic permutation of (q1, q2, q3) — which maps the cubic domain and its lattice onto
    themselves — have one octree fraction; levels 6 and 7 agree to 3e-4; 200 000 points (intervals
    3× narrower) hold every octree fraction, and the three basins' 20 000-point counts are
    consistent with one fraction (chi-square)."""
    from scipy.stats import chi2

    spec = basinviz.system("game3d")
    r6 = Refiner(spec, max_level=6, curvature=0).run(emit=False)
    v6 = LeafSet.from_refiner(r6).volumes
    v7 = LeafSet.from_refiner(Refiner(spec, max_level=7, curvature=0).run(emit=False)).volumes
    off = [a.id for a in r6.catalog.attractors if abs(a.points[0][0] - a.points[0][1]) > 0.1
           or abs(a.points[0][1] - a.points[0][2]) > 0.1]
    assert len(off) == 3
    assert max(v6[k] for k in off) - min(v6[k] for k in off) < 1e-12
    assert all(abs(v6[k] - v7[k]) < 3e-4 for k in v6)
    small = basin_fractions(spec, v6, samples=20000, seed=0, catalog=r6.catalog)
    assert small.flagged()  # the flag of the report (seed 0)
    hits = np.array([small.get(k).hits for k in off])
    expect = v6[off[0]] * small.samples
    assert chi2.sf(float((((hits - expect) ** 2) / expect).sum()), 3) > 0.01
    big = basin_fractions(spec, v6, samples=200000, seed=0, catalog=r6.catalog)
    assert big.flagged() == ()
