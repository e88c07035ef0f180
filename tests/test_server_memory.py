"""Memory returned after sessions (issue 14, docs/SECURITY.md "Memory returned"): the process-wide memo
caches sessions fill are dropped once the last session has closed, and ``/api/health?memory=1`` says
where the memory is. In-process app (``tests/test_server_flow.py``'s uvicorn thread)."""
from __future__ import annotations

import json
import time

import httpx
from websockets.sync.client import connect

from basinviz.octree.boundary import MIXED_TEMPLATES, template_cache
from basinviz.server import create_app
from test_server_flow import serving


def test_memo_caches_are_dropped_when_the_last_session_closes(tmp_path):
    app = create_app(data_dir=tmp_path)
    with serving(app) as port:
        base = f"http://127.0.0.1:{port}"
        with connect(f"ws://127.0.0.1:{port}/ws", max_size=None, open_timeout=20) as ws:
            ws.recv(timeout=30)
            # an analytic field whose cells meet on the box faces in threes (mixed cap faces)
            ws.send(json.dumps({"type": "start", "system": "voronoi", "settings": {"max_level": 6}}))
            t0 = time.time()
            while True:
                m = ws.recv(timeout=300)
                if isinstance(m, str) and (d := json.loads(m))["type"] == "progress" and d["done"]:
                    break
                assert time.time() - t0 < 300
            during = httpx.get(base + "/api/health", params={"memory": "true"}, timeout=30).json()["memory"]
        # the session filled the caches (domain caps of mixed leaf faces: templates) …
        assert 0 < during["cap_templates"] <= MIXED_TEMPLATES
        assert during["topology_rows"] > 0 and during["topology_mb"] > 0
        assert during["malloc_live_mb"] > 0 and during["py_arenas"] > 0
        t0 = time.time()
        while (h := httpx.get(base + "/api/health", params={"memory": "true"}, timeout=30).json())["closing"] \
                or h["sessions"]:
            assert time.time() - t0 < 60, h
            time.sleep(0.1)
        # … and they are gone once it has closed (the topology table, shared with the codec, stays)
        assert h["memory"]["cap_templates"] == 0 == template_cache() and h["memory"]["topology_memo"] == 0
        assert h["memory"]["topology_rows"] == during["topology_rows"]
        assert "memory" not in httpx.get(base + "/api/health", timeout=30).json()  # computed on request only


def test_a_session_is_closing_until_its_kept_models_save_has_ended(tmp_path, monkeypatch):
    """A slow save of the kept model holds the whole engine: the session counts as closing (and the
    benchmark's settled RSS waits) until the save is done and the engine freed, not just KEEP_WAIT."""
    import gc
    import weakref

    from basinviz.octree import bvz
    from basinviz.server import session as session_mod

    save = bvz.save

    def slow_save(*a, **kw):
        time.sleep(4.0)
        return save(*a, **kw)
    monkeypatch.setattr(bvz, "save", slow_save)
    monkeypatch.setattr(session_mod, "KEEP_WAIT", 0.3)
    app = create_app(data_dir=tmp_path)
    with serving(app) as port:
        base = f"http://127.0.0.1:{port}"
        with connect(f"ws://127.0.0.1:{port}/ws", max_size=None, open_timeout=20) as ws:
            ws.recv(timeout=30)
            ws.send(json.dumps({"type": "start", "system": "game3d", "params": {"lam": 0.44},
                                "settings": {"max_level": 5}}))
            while True:
                m = ws.recv(timeout=300)
                if isinstance(m, str) and (d := json.loads(m))["type"] == "progress" and d["done"]:
                    break
            engine = weakref.ref(next(iter(app.state.sessions.values())).engine)
        t0 = time.time()
        while httpx.get(base + "/api/health", timeout=30).json()["sessions"]:
            assert time.time() - t0 < 10
            time.sleep(0.05)
        closing = []
        while True:
            h = httpx.get(base + "/api/health", timeout=30).json()
            if not h["closing"]:
                break
            closing.append(time.time() - t0)
            assert time.time() - t0 < 60, h
            time.sleep(0.1)
        gc.collect()
        assert engine() is None, "closing ended while the kept model's save still held the engine"
        assert closing and closing[-1] > 2.0  # closing for the save's length, well past KEEP_WAIT
