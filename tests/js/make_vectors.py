"""Regenerate the committed cross-language vectors in tests/js/vectors/ (small on purpose).

    .venv/bin/python tests/js/make_vectors.py

The same writer (basinviz.codec.vectors) is used by tests/test_codec_js.py for larger,
freshly generated vectors in a temporary directory.
"""
from __future__ import annotations

import shutil
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))  # tests/ for the random change-set generator

from basinviz import codec, systems  # noqa: E402
from basinviz.codec.vectors import write_vectors  # noqa: E402
from basinviz.octree.refine import Refiner  # noqa: E402


def build_sessions(level: int = 4) -> dict:
    from test_codec import random_change_set

    tables = codec.encode_tables()
    out = {}
    r = Refiner(systems.system("spheres"), max_level=level, smoothing=1.0, curvature=20.0)
    css = []
    r.run(on_change=css.append)
    out["spheres"] = [tables, codec.encode_catalog(r.catalog)] + [codec.encode_changes(cs) for cs in css]
    r = Refiner(systems.system("torus"), max_level=level, smoothing=0.5)
    enc = codec.ChangesEncoder()
    msgs = [tables]
    while not r.done:  # the server's schedule, one continuing stream (flag CONTINUE)
        p = int(r.upass[~r.udone].min()) if r.initialized and (~r.udone).any() else 3
        msgs.append(enc.encode(r.step(None, units=max(1, 64 >> max(0, p - 4)))))
    out["torusStream"] = msgs
    out["random"] = [tables] + [codec.encode_changes(random_change_set(s), implied=bool(s % 2)) for s in range(6)]
    # format v2: implied transition cells, removed cells against the live cells (flag LIVE), and
    # transition cells the encoder had to send explicitly (reordered triangles, no samples)
    import dataclasses

    import numpy as np
    from test_codec import _reordered, session

    r, css = session("game3d", stream=True, max_level=level + 1, curvature=20.0)
    enc = codec.ChangesEncoder()
    out["game3dC20Stream"] = [tables, codec.encode_catalog(r.catalog)] + [enc.encode(cs) for cs in css]
    cs = min((c for c in css if (c.kind == 3).sum() >= 10), key=lambda c: len(c.ids))  # small on purpose
    tr = np.flatnonzero((cs.kind == 3) & (np.diff(cs.offsets) >= 3))
    bad = _reordered(cs, [int(k) for k in tr[::3]])
    _, st = codec.encode_changes(bad, return_stats=True)
    assert st["transition_fallbacks"] > 0 and st["implied_transition_cells"] > 0, st
    out["fallback"] = [tables, codec.encode_changes(bad), codec.encode_changes(dataclasses.replace(cs, optional=None))]
    return out


if __name__ == "__main__":
    import tempfile

    d = HERE / "vectors"
    with tempfile.TemporaryDirectory() as tmp:  # replace the committed vectors only on success
        sessions = build_sessions(3 if "--tiny" in sys.argv else 4)
        files = write_vectors(Path(tmp) / "v", sessions)
        d.mkdir(exist_ok=True)
        for old in d.iterdir():  # only this script's files: other vectors (transition_patterns.*) stay
            if old.name.split(".")[0] in sessions:
                old.unlink()
        for f in (Path(tmp) / "v").iterdir():
            shutil.copy2(f, d / f.name)
    print(len(files), "messages,", sum(p.stat().st_size for p in d.iterdir()), "bytes in", d)
