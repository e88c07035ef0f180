"""Classifications are reused across sessions and server restarts, and survive kill -9 (store + server)."""
from __future__ import annotations

import signal

from basinviz.store import Store

from conftest import ServerProcess
from test_server_protocol import Client


def _run(server, level, **kw):
    c = Client(server)
    try:
        c.start(level=level, **kw)
        done = c.run_to_done(timeout=400)
        return done, c.model.n_triangles
    finally:
        c.close()


def test_reuse_across_sessions_restarts_and_kill_9(tmp_path):
    data = tmp_path / "data"
    data.mkdir()
    srv = ServerProcess(data)
    try:
        first, tri1 = _run(srv, 5)
        assert first["new_classified"] > 1000 and first["reused"] == 0
        # a second session on the same system and parameters costs (almost) no classification
        again, tri2 = _run(srv, 5)
        assert again["reused"] >= first["classified"] * 0.95
        assert again["new_classified"] <= 0.05 * first["new_classified"]
        assert tri2 == tri1  # same labels, same model
        # another maximum level shares the lattice points that coincide (store keys are level-16)
        coarse, _ = _run(srv, 4)
        assert coarse["new_classified"] <= 0.05 * coarse["classified"]
        # a level-6 session is killed (-9) while it refines
        c = Client(srv)
        c.start(level=6, params={"lam": 0.45})
        c.next("progress", pred=lambda m: m["new_classified"] > 2000, timeout=300)
        srv.stop(signal.SIGKILL)
    finally:
        srv.stop()
    store = Store(data)  # opens cleanly after the kill
    counts = {d["spec"]["values"][3][1] if d["spec"].get("values") else None: d["points"] for d in store.datasets()}
    assert counts.get(0.45, 0) > 2000  # what was committed before the kill is there
    store.close()
    srv2 = ServerProcess(data)
    try:
        after, tri3 = _run(srv2, 5)
        assert after["new_classified"] <= 0.05 * first["new_classified"] and tri3 == tri1
        resumed, _ = _run(srv2, 6, params={"lam": 0.45})
        assert resumed["reused"] > 2000
        assert resumed["new_classified"] < resumed["classified"]
    finally:
        srv2.stop()
