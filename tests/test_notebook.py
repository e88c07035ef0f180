"""The notebook widget (basinviz/widget.py): the example notebook executed headless (nbclient, a real ipykernel),
and the widget's Python face in this process."""
from __future__ import annotations

import json
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
TOUR = ROOT / "examples" / "game3d_tour.ipynb"


def run_notebook(path, tmp_path):
    import nbformat
    from nbclient import NotebookClient

    nb = nbformat.read(path, as_version=4)
    NotebookClient(nb, timeout=900, kernel_name="python3", resources={"metadata": {"path": str(tmp_path)}}).execute()
    return nb


def test_the_game3d_tour_notebook_runs_and_its_widget_holds_the_refined_model(tmp_path):
    nb = run_notebook(TOUR, tmp_path)
    outs = [o for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", [])]
    assert not [o for o in outs if o.get("output_type") == "error"]
    views = [o for o in outs if "application/vnd.jupyter.widget-view+json" in o.get("data", {})]
    assert len(views) == 1  # the widget is displayed (a view of its model)
    line = next(ln for o in outs if o.get("output_type") == "stream" for ln in o["text"].splitlines() if ln.startswith("STATE "))
    st = json.loads(line[len("STATE "):])
    assert st["done"] and st["level"] == st["max_level"] == 6
    assert st["triangles"] == st["model_triangles"] > 1000  # the stream's count is the model's
    assert st["attractors"] == 4  # Game3D's four fixed points
    fr = {int(k): v for k, v in st["fractions"].items()}
    assert set(fr) == {-1, 0, 1, 2, 3} and abs(sum(fr.values()) - 1) < 1e-9
    assert fr[0] == pytest.approx(fr[1], rel=0.05) == pytest.approx(fr[3], rel=0.05)  # the map's symmetry
    # the view state set in the notebook, read back from the widget's traitlets
    assert st["camera"] == [3.2, -2.6, 2.4, 0.65, 0.65, 0.65]
    assert st["visible"] == [0, 1, 2, 3] and st["slice"] == {"axis": 2, "at": 0.5, "on": True, "clip": False}


def test_show_sends_a_decodable_stream_and_answers_the_view(tmp_path):
    """In-process: what the widget sends to a new view decodes (Python reference decoder) to the model's
    triangles; previews and bad requests are answered."""
    import base64

    import numpy as np

    import basinviz
    from basinviz.codec import ClientModel

    w = basinviz.show("game3d", max_level=4, curvature=20)
    assert w.wait(timeout=300) and w.done and w.error == ""
    sent = []
    w.send = lambda content, buffers=None: sent.append((content, buffers))
    w._handle_custom_msg({"type": "view_ready"}, [])
    kinds = [c["msg"]["type"] if c["kind"] == "json" else "frame" for c, _ in sent]
    assert kinds[:3] == ["hello", "started", "catalog"] and kinds[-1] == "progress" and kinds.count("frame") >= 2
    cm = ClientModel()
    for c, b in sent:
        if c["kind"] == "frame":
            cm.feed(b[0])
    n = len(cm.arrays()[1])  # (triangles, front, back, kind)
    assert n == w.triangles == len(w.model.soup()[0])
    sent.clear()
    w._handle_custom_msg({"type": "slice_preview", "axis": 2, "at": 0.5, "res": 32}, [])
    (c, _), = sent
    lab = np.frombuffer(base64.b64decode(c["msg"]["labels"]), "<i2")
    assert c["msg"]["type"] == "slice" and lab.size == 32 * 32 and set(np.unique(lab)) <= {-1, 0, 1, 2, 3}
    # the full slice: eight strips of rows, the last complete; it agrees with the octree preview nearly everywhere
    sent.clear()
    w._handle_custom_msg({"type": "slice_full", "axis": 2, "at": 0.5, "res": 32}, [])
    t0 = time.time()
    while not (sent and sent[-1][0]["msg"].get("complete")):
        assert time.time() - t0 < 120, sent[-1:] if sent else "no full slice"
        time.sleep(0.05)
    msgs = [c["msg"] for c, _ in sent]
    assert [m["rows"] for m in msgs] == [[r, r + 4] for r in range(0, 32, 4)] and not any(m["preview"] for m in msgs)
    full = np.frombuffer(base64.b64decode(msgs[-1]["labels"]), "<i2").reshape(32, 32)
    assert set(np.unique(full)) <= {-1, 0, 1, 2, 3} and (full == lab.reshape(32, 32)).mean() > 0.85
    assert np.array_equal(w.full_slice(2, 0.5, 32), full)  # the Python face: the same plane
    with pytest.raises(ValueError, match="res 1"):
        w.full_slice(2, 0.5, 1)
    sent.clear()
    w._handle_custom_msg({"type": "slice_preview", "axis": 5, "at": 0.5, "res": 32}, [])
    assert sent[0][0]["msg"]["type"] == "error" and "axis 5" in sent[0][0]["msg"]["message"]
    with pytest.raises(ValueError, match="max_level"):
        basinviz.show("game3d", max_level=20)
    with pytest.raises(TypeError, match="system name"):
        basinviz.show(42)


def test_show_opens_a_saved_bvz(tmp_path):
    import basinviz

    r = basinviz.compute(basinviz.system("game3d"), level=4, curvature=20)
    p = tmp_path / "g4.bvz"
    r.save(p)
    w = basinviz.show(str(p))
    assert w.wait(timeout=120) and w.done and w.max_level == 4
    assert w.fractions == pytest.approx({int(k): v for k, v in r.fractions.items()})


def test_the_widget_reports_progress_and_how_it_ended(tmp_path, monkeypatch):
    """The progress the view's progress line shows: 'progress' messages with level, work and triangles while it
    refines; a model the triangle budget stops is 'stopped' = 'budget' and never done; widget.stop() says 'user'
    and takes no step it does not send (every refiner step is one change frame on the comm)."""
    import basinviz
    from basinviz.widget import BasinWidget

    sent = {}
    monkeypatch.setattr(BasinWidget, "send", lambda self, content, buffers=None: sent.setdefault(id(self), []).append(content))
    w = basinviz.show("lorenz", max_level=6, curvature=20, triangle_budget=40_000)
    assert w.wait(timeout=600) and w.error == ""
    assert not w.done and w.stopped == "budget" and 0 < w.triangles <= 40_000 and 0 < w.work < 1
    prog = [c["msg"] for c in sent[id(w)] if c["kind"] == "json" and c["msg"]["type"] == "progress"]
    assert len(prog) >= 2 and all(not p["done"] for p in prog)
    assert [p["work"] for p in prog] == sorted(p["work"] for p in prog)  # the bar never goes back
    assert prog[-1]["stopped"] == "budget" and prog[-1]["budget"] == 40_000 and prog[-1]["next_level"] > 0
    assert not prog[0]["stopped"]  # while refining: no reason yet
    assert sum(c["kind"] == "frame" for c in sent[id(w)]) == w._engine.refiner.steps
    with pytest.raises(ValueError, match="triangle_budget"):
        basinviz.show("game3d", max_level=4, triangle_budget=0)

    v = basinviz.show("game3d", max_level=7, curvature=20)
    v.stop()
    assert v.wait(timeout=300)
    assert not v.done and v.stopped == "user"
    assert sum(c["kind"] == "frame" for c in sent.get(id(v), [])) == v._engine.refiner.steps
    last = [c["msg"] for c in sent[id(v)] if c["kind"] == "json" and c["msg"]["type"] == "progress"][-1]
    assert last["stopped"] == "user" and not last["done"]


def test_a_budget_stopped_widget_refines_on_where_the_view_turns(monkeypatch):
    """As the web app's session (server/session.py): a widget the triangle budget stopped refines on when the view
    turns — a 'view' message from the page, or ``camera`` set from Python — in the budget's view order (only units
    of the half facing the new view), within the budget, every step sent; the same view again takes no step, and
    after ``stop()`` no turn refines."""
    import numpy as np

    import basinviz
    from basinviz import lattice
    from basinviz.widget import BasinWidget

    sent = []
    monkeypatch.setattr(BasinWidget, "send", lambda self, content, buffers=None: sent.append(content))
    budget = 40_000
    w = basinviz.show("lorenz", max_level=6, curvature=20, triangle_budget=budget)
    assert w.wait(timeout=600) and w.error == "" and w.stopped == "budget" and not w.done
    r = w._engine.refiner
    lo, hi = (np.asarray(x, np.float64) for x in r.spec.domain)
    ijk = lattice.morton_decode(np.arange(r.upass.shape[0], dtype=np.int64)) + 0.5
    centres = lo + ijk / (1 << r.settings.unit_level) * (hi - lo)  # of the progressive units

    def turn(how, d):
        """Turn the view along d; the units refined meanwhile, and the progress messages sent."""
        p0, n0 = r.upass.copy(), len(sent)
        how(d)
        assert w.wait(timeout=600) and w.error == ""
        changed = np.flatnonzero(r.upass != p0)
        prog = [c["msg"] for c in sent[n0:] if c["kind"] == "json" and c["msg"]["type"] == "progress"]
        return changed, prog

    frames = lambda: sum(c["kind"] == "frame" for c in sent)  # noqa: E731
    s0, t0 = r.steps, w.triangles
    # the view the budget planned for (no view yet: looking along -z): nothing more fits, no step
    changed, prog = turn(lambda d: w._handle_custom_msg({"type": "view", "dir": d}, []), [0.0, 0.0, -1.0])
    assert r.steps == s0 and changed.size == 0 and w.stopped == "budget" and prog[-1]["stopped"] == "budget"
    # the page turns the view to look along -x: the half x < 0 refines on, as far as the budget allows
    d = np.array([-1.0, 0.0, 0.0])
    changed, prog = turn(lambda d: w._handle_custom_msg({"type": "view", "dir": d.tolist()}, []), d)
    assert r.steps > s0 and t0 < w.triangles <= budget and not w.done and w.stopped in ("budget", "view")
    assert changed.size and (centres[changed] @ d < (lo + hi) / 2 @ d).all()  # only the half facing the viewer
    assert any(p["stopped"] == "" for p in prog) and prog[-1]["stopped"] == w.stopped  # refining, then stopped
    assert frames() == r.steps and w.triangles == len(w.model.soup()[0])  # every step sent; the count is the model's
    # the same view again: no step
    s1 = r.steps
    changed, _ = turn(lambda d: w._handle_custom_msg({"type": "view", "dir": d.tolist()}, []), d)
    assert r.steps == s1 and changed.size == 0
    # the camera set from Python turns the view too (looking along +y from below)
    d = np.array([0.0, 1.0, 0.0])
    changed, prog = turn(lambda d: setattr(w, "camera", [0.0, -100.0, 20.0, 0.0, 0.0, 20.0]), d)
    assert r.steps > s1 and w.triangles <= budget and changed.size and (centres[changed] @ d < (lo + hi) / 2 @ d).all()
    assert frames() == r.steps
    # stop(): the thread ends, and a turn no longer refines
    w.stop()
    w._thread.join(timeout=60)
    assert not w._thread.is_alive()
    s2 = r.steps
    w._handle_custom_msg({"type": "view", "dir": [1.0, 0.0, 0.0]}, [])
    time.sleep(0.5)
    assert w.wait(timeout=1) and r.steps == s2


def test_the_widget_front_end_is_installed_where_vs_code_loads_it():
    """Not a VS Code test (VS Code cannot run here; README says so): the one thing its Jupyter extension needs
    beyond the comm protocol JupyterLab uses — for a local kernel it loads a widget's front-end module from the
    kernel environment's ``share/jupyter/nbextensions/<module>/index.js``. The widget's module is anywidget's, and
    the installed file defines the model and view the widget names."""
    import sys

    from basinviz.widget import BasinWidget

    w = BasinWidget.class_traits()
    module = w["_model_module"].default_value
    assert module == w["_view_module"].default_value == "anywidget"
    index = Path(sys.prefix) / "share" / "jupyter" / "nbextensions" / module / "index.js"
    assert index.is_file(), f"{index} missing: the anywidget front end VS Code loads for a local kernel"
    text = index.read_text(encoding="utf-8")
    for name in (w["_model_name"].default_value, w["_view_name"].default_value):
        assert f"class {name} " in text, name


def test_long_calls_draw_a_live_progress_bar_in_a_notebook(tmp_path):
    """``basinviz.compute`` in a Jupyter kernel: by default a live rich bar in the cell's output
    (an ipywidgets Output view, updated while it refines), none with ``progress=False``."""
    import nbformat

    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_code_cell("import basinviz\nr = basinviz.compute('game3d', level=5)\n"
                                          "print('TRIS', len(r.mesh().faces))"),
                nbformat.v4.new_code_cell("r2 = basinviz.compute('game3d', level=5, progress=False)\n"
                                          "print('TRIS', len(r2.mesh().faces))")]
    path = tmp_path / "bar.ipynb"
    nbformat.write(nb, path)
    nb = run_notebook(path, tmp_path)
    with_bar, without = ([o for o in c.get("outputs", [])] for c in nb.cells)
    for outs in (with_bar, without):
        assert not [o for o in outs if o.get("output_type") == "error"]
        tris = [ln for o in outs if o.get("output_type") == "stream" for ln in o["text"].splitlines() if ln.startswith("TRIS")]
        assert tris and int(tris[0].split()[1]) > 1000
    widget = "application/vnd.jupyter.widget-view+json"
    assert [o for o in with_bar if widget in o.get("data", {})], with_bar  # the bar's output widget
    assert not [o for o in without if widget in o.get("data", {})]
    assert not [o for o in with_bar if o.get("output_type") == "stream" and "\x1b[" in o["text"]]  # no terminal codes
