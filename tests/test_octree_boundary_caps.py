"""Homogeneous domain-boundary squares (§4): the numba kernel against a plain reference."""
from __future__ import annotations

import numpy as np
from hypothesis import given, settings, strategies as st

from basinviz import lattice
from basinviz.mesh import tables as T
from basinviz.octree import boundary as B
from basinviz.octree.cache import LabelCache

FINE = lattice.FINE


def _between(a, b, cache):
    """Cached points strictly between lattice points a and b, ordered a → b (midpoint recursion)."""
    d = b - a
    if np.abs(d).max() < 2:
        return []
    m = a + d // 2
    if cache.get(lattice.point_keys(m[None]))[0] == cache.MISSING:
        return []
    return _between(a, m, cache) + [m] + _between(m, b, cache)


def reference(origin, size, face, cache):
    """Perimeter (corners + cached points, ccw from outside) fanned from the centre, or 2 triangles."""
    out = []
    for o, s in zip(origin, size):
        cs = [o + T.CORNER_OFFSETS[int(c)] * s for c in T.FACE_CORNERS[face]]
        poly = []
        for k in range(4):
            poly.append(cs[k] * FINE)
            poly += [p * FINE for p in _between(cs[k], cs[(k + 1) % 4], cache)]
        if len(poly) == 4:
            out += [(poly[0], poly[1], poly[2]), (poly[0], poly[2], poly[3])]
        else:
            c = sum(p * FINE for p in cs) // 4
            out += [(c, poly[i], poly[(i + 1) % len(poly)]) for i in range(len(poly))]
    return np.array(out, np.int64).reshape(-1, 3, 3)


@st.composite
def squares(draw):
    """A few squares on one box face with perimeter points cached as a 2:1 octree would have them
    (a cached point inside a side implies the midpoint of each dyadic segment around it)."""
    N = 8
    face = draw(st.integers(0, 5))
    a = face // 2
    b, c = [x for x in range(3) if x != a]
    cache = LabelCache()
    origin, size = [], []
    for _ in range(draw(st.integers(1, 4))):
        k = draw(st.integers(0, 5))
        s = 1 << k
        o = np.zeros(3, np.int64)
        o[b] = draw(st.integers(0, (1 << N) // s - 1)) * s
        o[c] = draw(st.integers(0, (1 << N) // s - 1)) * s
        o[a] = 0 if face % 2 == 0 else (1 << N) - s  # the cell's origin; its square is on the box face
        origin.append(o)
        size.append(s)
        corners = [o + T.CORNER_OFFSETS[int(q)] * s for q in T.FACE_CORNERS[face]]
        pts = list(corners)
        for e in range(4):  # random dyadic subdivision of each side
            stack = [(corners[e], corners[(e + 1) % 4])]
            while stack:
                p, q = stack.pop()
                if np.abs(q - p).max() >= 2 and draw(st.booleans()):
                    m = p + (q - p) // 2
                    pts.append(m)
                    stack += [(p, m), (m, q)]
        P = np.array(pts, np.int64)
        cache.put(lattice.point_keys(P), np.zeros(len(P), np.int16))
    return np.array(origin, np.int64), np.array(size, np.int64), face, cache


@settings(max_examples=200, deadline=None)
@given(squares())
def test_square_caps_match_the_reference(sq):
    origin, size, face, cache = sq
    got, rect = B._square_caps(origin, size, B._FACE_CORNER_OFFSETS[face], cache.keys_arr, cache.vals_arr)
    want = reference(origin, size, face, cache)
    assert np.array_equal(got, want)
    assert rect.shape == (len(got),) and (np.diff(rect) >= 0).all() and set(rect.tolist()) == set(range(len(size)))
    # every triangle lies in the box face and faces out of the box
    a, side = face // 2, face % 2
    assert (got[:, :, a] == (0 if side == 0 else (1 << 8) * FINE)).all()
    n = np.cross(got[:, 1] - got[:, 0], got[:, 2] - got[:, 0])
    assert (np.sign(n[:, a]) == (1 if side else -1)).all()


def test_caps_batched_per_face_equal_one_call_per_patch():
    """The refiner builds the patches of one box face in one call and splits them by root; a custom
    cap builder is called once per patch. Passing the default builder explicitly takes the second
    path: both must give every patch the same triangles in the same order."""
    import numpy as np

    from basinviz.octree.boundary import boundary_patch
    from basinviz.octree.refine import Refiner
    from basinviz.systems import system

    calls = []

    def one(leaves, **kw):
        calls.append(kw["face"])
        return boundary_patch(leaves, **kw)

    a = Refiner(system("newton3d"), max_level=5, curvature=20.0).run(emit=False)
    b = Refiner(system("newton3d"), max_level=5, curvature=20.0, boundary=one).run(emit=False)
    pids = a._patches_of_roots(np.arange(512, dtype=np.int64))
    calls.clear()
    ia, oa, ta, ba = a._build_patches(pids)
    ib, ob, tb, bb = b._build_patches(pids)
    assert len(calls) == len(pids) == 6 * 64
    assert np.array_equal(ia, ib) and np.array_equal(oa, ob)
    assert np.array_equal(ta, tb) and np.array_equal(ba, bb)
