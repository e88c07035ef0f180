"""Concurrent sessions mesh in different threads: the process-wide transition-topology table
(``octree.topology_table.TopologyTable``) must give every thread valid, correct rows while it grows."""
from __future__ import annotations

import threading

import numpy as np

from basinviz.octree import topology_table as tt
from basinviz.octree import transition as tr


def _real_patterns(n: int) -> list[bytes]:
    """Transition patterns of a real Game3D session (level 6, curvature 20°)."""
    from basinviz import systems
    from basinviz.octree.refine import Refiner

    Refiner(systems.system("game3d"), max_level=6, curvature=20).run()
    return list(tt.TABLE.index)[:n]


def test_pattern_table_grows_safely_from_many_threads():
    pats = _real_patterns(1200)
    assert len(pats) >= 600
    tab = tt.TopologyTable()  # empty: every thread adds patterns
    errors = []
    start = threading.Barrier(6)

    def work(seed):
        rng = np.random.default_rng(seed)
        start.wait()
        try:
            for _ in range(60):
                batch = [pats[i] for i in rng.integers(0, len(pats), 25)]
                ids = tab.ids(batch, strict=True)
                a = tab.arrays  # read right after ids(): the rows of every returned id must be there
                for p, i in zip(batch, ids.tolist()):
                    t = tr.pattern_topology(p)
                    nt, t0, nse, s0 = (int(x) for x in a.hdr[i, :4])
                    assert nt == t.tris.shape[0]
                    assert np.array_equal(a.tri[t0:t0 + nt, :3], t.tris.reshape(-1, 3))
                    assert np.array_equal(a.se[s0:s0 + nse], t.subedges)
                    assert tt.pattern_find(a.hs, a.pats, np.frombuffer(p, np.uint8)) == i
        except Exception as e:  # noqa: BLE001 — reported below with the thread's seed
            errors.append((seed, repr(e)))

    ts = [threading.Thread(target=work, args=(k,)) for k in range(6)]
    [t.start() for t in ts]
    [t.join() for t in ts]
    assert not errors, errors[:3]
    assert len(tab.index) == len(set(tab.index.values()))  # one id per pattern, no gaps or doubles
    assert sorted(tab.index.values()) == list(range(len(tab.index)))
    assert tab.arrays.hdr.shape[0] == len(tab.index)
