"""Concurrent sessions mesh in different threads: the process-wide transition-topology tables
(``octree.surface._PatternTables``) must give every thread valid, correct rows while they grow."""
from __future__ import annotations

import threading

import numpy as np

from basinviz.octree import surface
from basinviz.octree import transition as tr



def _real_patterns(n: int) -> list[bytes]:
    """Transition patterns of a real Game3D session (level 6, curvature 20°)."""
    from basinviz import systems
    from basinviz.octree.refine import Refiner

    Refiner(systems.system("game3d"), max_level=6, curvature=20).run()
    return list(surface._TABLES.index)[:n]


def test_pattern_tables_grow_safely_from_many_threads():
    pats = _real_patterns(1200)
    assert len(pats) >= 600
    tab = surface._PatternTables()
    errors = []
    start = threading.Barrier(6)

    def work(seed):
        rng = np.random.default_rng(seed)
        start.wait()
        try:
            for _ in range(60):
                batch = [pats[i] for i in rng.integers(0, len(pats), 25)]
                ids = tab.ids(batch)
                # read right after ids(): the rows of every returned id must already be there
                for p, i in zip(batch, ids.tolist()):
                    t = tr.pattern_topology(p)
                    a = int(tab.tri_off[i])
                    assert int(tab.ntri[i]) == t.tris.shape[0]
                    assert np.array_equal(tab.tri_flat[a:a + t.tris.shape[0]], t.tris.reshape(-1, 3))
                    s = int(tab.se_off[i])
                    assert np.array_equal(tab.se_flat[s:s + int(tab.nse[i])], t.subedges)
        except Exception as e:  # noqa: BLE001 — reported below with the thread's seed
            errors.append((seed, repr(e)))

    ts = [threading.Thread(target=work, args=(k,)) for k in range(6)]
    [t.start() for t in ts]
    [t.join() for t in ts]
    assert not errors, errors[:3]
    assert len(tab.index) == len(set(tab.index.values()))  # one id per pattern, no gaps or doubles
    assert sorted(tab.index.values()) == list(range(len(tab.index)))
