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
