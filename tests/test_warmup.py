"""`basinviz warmup` / the server's background warm-up: after it a session compiles nothing."""
from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from pathlib import Path

from basinviz.warmup import STAGES

ROOT = Path(__file__).resolve().parent.parent


CHECK = r"""
import json, sys, tempfile
from numba.core.dispatcher import Dispatcher
from basinviz.warmup import STAGES, warm
from basinviz.server.refiner_engine import RefinerEngine
from basinviz.store import Store
from basinviz.systems import system

def compiled():  # every basinviz numba kernel with the signatures it holds (compiled or loaded from cache)
    out = {}
    for name, mod in list(sys.modules.items()):
        if not name.startswith("basinviz"):
            continue
        for k, v in list(vars(mod).items()):
            if isinstance(v, Dispatcher):
                out[f"{v.py_func.__module__}.{v.py_func.__qualname__}"] = sorted(map(str, v.signatures))
    return out

seen = []
times = warm(max_level=4, progress=lambda stage, done, total: seen.append([stage, done, total]))
before = compiled()
# a session like the server's (other parameters, other view, one level deeper): every kernel is ready
eng = RefinerEngine(system("game3d", lam=0.47), store=Store(tempfile.mkdtemp()),
                    settings=dict(max_level=5, curvature=20.0, smoothing=0.0, edge_search=0))
res = []
while (r := eng.step((-0.2, 0.9, 0.1))) is not None:
    res.append(r)
    eng.encode(r.changes)
    if r.done:
        break
eng.encode(eng.merge([r.changes for r in res]))
eng.preview_slice(0, 0.3, 32)
after = compiled()
new = sorted(k for k, sig in after.items() if sig != before.get(k, []) and sig)
print(json.dumps({"times": times, "seen": seen, "ready": sum(1 for s in before.values() if s), "new": new,
                  "done": bool(res and res[-1].done)}))
"""


def test_after_warmup_a_session_compiles_nothing():
    # in a fresh process: the warm-up compiles (or loads) kernels, the session after it none
    out = subprocess.run([sys.executable, "-c", CHECK], capture_output=True, text=True, timeout=600, cwd=ROOT)
    assert out.returncode == 0, out.stderr[-2000:]
    j = json.loads(out.stdout.strip().splitlines()[-1])
    assert [k for k, _ in j["times"]] == list(STAGES) and all(v >= 0 for _, v in j["times"])
    assert j["seen"][0] == [STAGES[0], 0, len(STAGES)] and j["seen"][-1] == ["done", len(STAGES), len(STAGES)]
    assert j["ready"] > 20  # the warm-up is what brought the kernels in
    assert j["done"]
    assert j["new"] == [], f"compiled or loaded after the warm-up: {j['new']}"


def test_cli_warmup_and_server_background_warmup(tmp_path):
    env = dict(os.environ, PYTHONUNBUFFERED="1")
    out = subprocess.run([str(Path(sys.executable).parent / "basinviz"), "warmup", "--level", "4", "--json"], env=env,
                         capture_output=True, text=True, timeout=600, cwd=ROOT)
    assert out.returncode == 0, out.stderr
    j = json.loads(out.stdout)
    assert set(j["stages"]) == set(STAGES) and j["seconds"] >= sum(j["stages"].values()) * 0.99
    # the server warms up in the background and says so; --no-warmup (used by the other tests) does not
    from conftest import free_port

    port = free_port()
    log = tmp_path / "server.log"
    with open(log, "w") as fh:
        proc = subprocess.Popen([sys.executable, "-m", "basinviz.server", "--port", str(port), "--data-dir",
                                 str(tmp_path / "data")], stdout=fh, stderr=subprocess.STDOUT, env=env)
    try:
        t0 = time.time()
        while "session kernels ready" not in log.read_text() and time.time() - t0 < 300:
            assert proc.poll() is None, log.read_text()
            time.sleep(0.2)
        assert "session kernels ready" in log.read_text(), log.read_text()
    finally:
        proc.terminate()
        proc.wait(timeout=30)
