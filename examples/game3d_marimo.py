import marimo

__generated_with = "0.26.1"
app = marimo.App(width="medium")


@app.cell(hide_code=True)
def _(mo):
    mo.md(r"""
    # Game3D in marimo

    The basins of the Game3D map (the seed paper's example), refined progressively by a thread in this
    kernel and drawn by the web client's viewer: `basinviz.show` returns an anywidget, which marimo shows
    through `mo.ui.anywidget`. Drag to rotate; the legend hides basins and sets their opacity; the cutting
    plane shows the octree preview, "Compute full slice" the exact plane.

    `pip install 'basinviz[marimo]'`, then `marimo edit game3d_marimo.py` (or `marimo run`).
    """)
    return


@app.cell
def _():
    import json

    import marimo as mo

    import basinviz

    return basinviz, json, mo


@app.cell
def _(basinviz, mo):
    # `w` is the widget (the Python face), `view` its marimo element: cells that read `view` run again when the
    # view changes (camera, shown basins, plane); cells that read `w` do not
    w = basinviz.show("game3d", max_level=6, curvature=20)
    view = mo.ui.anywidget(w)
    view
    return view, w


@app.cell
def _(mo, w):
    w.wait(timeout=600)  # the refinement runs in the background; this waits until it is done
    mo.md(f"done: **{w.done}** · level {w.level} / {w.max_level} · {w.triangles:,} triangles · "
          f"{len(w.catalog.attractors)} attractors")
    return


@app.cell
def _(mo, w):
    mo.md("\n".join(["| label | volume fraction |", "| --- | --- |",
                     *(f"| {k} | {v:.4f} |" for k, v in sorted(w.fractions.items()))]))
    return


@app.cell
def _(mo, view):
    # reactive: runs again whenever the view changes (drag the view and watch this line)
    mo.md(f"the view's camera (position, target): {[round(v, 2) for v in view.value.get('camera') or []]}")
    return


@app.cell
def _(w):
    # the view state from Python: camera (position, target), the shown basins (diverged hidden), the plane
    view_state = {"camera": [3.2, -2.6, 2.4, 0.65, 0.65, 0.65], "visible": [0, 1, 2, 3],
                  "slice": {"axis": 2, "at": 0.5, "on": True}}
    w.camera, w.visible, w.slice = view_state["camera"], view_state["visible"], view_state["slice"]
    return (view_state,)


@app.cell
def _(json, view_state, w):
    # what the widget holds (the tests read this line)
    assert view_state["camera"] == w.camera
    print("STATE " + json.dumps({
        "done": w.done, "level": w.level, "max_level": w.max_level, "triangles": w.triangles,
        "model_triangles": len(w.model.soup()[0]), "attractors": len(w.catalog.attractors), "error": w.error,
        "fractions": {str(k): v for k, v in w.fractions.items()},
        "camera": w.camera, "visible": w.visible, "slice": w.slice}))
    return


if __name__ == "__main__":
    app.run()
