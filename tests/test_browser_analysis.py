"""The Analysis panel in a real browser against a real server: fractions with error bars, dimension,
entropy, Wada verdicts, the general-cell highlight (pixels), the sweep plot, loading a value, Play, errors."""
from __future__ import annotations

import numpy as np
import pytest

import conftest
from test_browser import stats, wait_for
from test_browser_features import _hsv, gl_image, open_done

pytestmark = pytest.mark.browser


@pytest.fixture
def page(browser, server, bundle):
    with conftest.browser_page(browser, width=1240, height=900) as pg:
        yield pg


def magenta(img) -> int:
    """Pixels of the highlight colour (#ff2bd6, hue ≈ 313°)."""
    h, s, v = _hsv(img)
    return int(((np.abs(h - 313) < 12) & (s > 0.5) & (v > 0.5)).sum())


def test_analysis_panel_reports_measures_and_highlights_general_cells(page, server, tmp_path):
    open_done(page, server, system="game3d")
    page.select_option("#anLevel", "6")
    page.click("#btnAnalyze")
    page.wait_for_selector("#anResult:not([hidden])", timeout=240_000)
    # fractions: one bar per basin (4 attractors + diverged), each with an error bar
    bars = page.evaluate("""[...document.querySelectorAll('#anFractions g')].map(g => ({
        label: +g.dataset.label, w: +g.querySelector('rect.bar').getAttribute('width'),
        x0: +g.querySelector('rect.bar').getAttribute('x'),
        lo: +g.querySelector('line.errbar').getAttribute('x1'), hi: +g.querySelector('line.errbar').getAttribute('x2'),
        inside: g.classList.contains('inside')}))""")
    assert sorted(b["label"] for b in bars) == [-1, 0, 1, 2, 3]
    for b in bars:
        assert b["hi"] > b["lo"]
        if b["inside"]:  # the octree value (bar end) lies inside its Monte-Carlo interval
            assert b["lo"] - 0.5 <= b["x0"] + b["w"] <= b["hi"] + 0.5
    # boundary dimension: the overall row with both estimators and their intervals
    row = page.locator('#anDims tr[data-pair="all"] td').all_inner_texts()
    assert row[0] == "all" and all("[" in c for c in row[1:])
    d_box = float(row[1].split()[0])
    assert 1.5 < d_box < 2.6
    assert "S_bb" in page.inner_text("#anEntropy")
    # boundary basin entropy per pair: a row per pair of the five basins, S_bb with its error, the ln 2 test
    ent = page.evaluate("""[...document.querySelectorAll('#anEntPairs tbody tr')].map(tr => ({pair: tr.dataset.pair,
        cells: [...tr.querySelectorAll('td')].map(td => td.textContent), fractal: tr.dataset.fractal}))""")
    assert sorted(r["pair"] for r in ent) == sorted(f"{a},{b}" for a in (-1, 0, 1, 2, 3) for b in (-1, 0, 1, 2, 3)
                                                   if a < b)
    boxes = {r["pair"]: int(r["cells"][1]) for r in ent}
    # at level 6 divergence borders the Nash basin (2) only; the off-diagonal basins border each other and 2
    assert {k for k, v in boxes.items() if v > 0} >= {"-1,2", "0,1", "0,2", "1,3"} and boxes["-1,0"] == 0
    for r in ent:
        assert ("±" in r["cells"][2]) == (boxes[r["pair"]] > 0)
        assert r["cells"][3] == ("–" if boxes[r["pair"]] == 0 else "> ln 2: fractal" if r["fractal"] == "true"
                                 else "not passed")
    assert page.locator('#anEntPairs tr[data-pair="-1,2"] td').first.inner_text() == "−1 | 2"
    whole = float(page.inner_text("#anEntropy").split("S_bb = ")[1].split()[0])
    s_bb = {r["pair"]: float(r["cells"][2].split()[0]) for r in ent if boxes[r["pair"]]}
    assert max(s_bb.values()) >= whole  # the pairs' boxes are the boundary boxes split by pair
    # the flag note names the flagged basins and the chance of a flag by chance alone
    flagged = page.evaluate("[...document.querySelectorAll('#anFractions g.flagged')].map(g => +g.dataset.label)")
    note = page.inner_text("#anFlagNote")
    assert (("by chance alone has probability 23 %" in note) if flagged else note == "")
    verdicts = page.evaluate("[...document.querySelectorAll('#anWada li')].map(li => li.dataset.verdict)")
    assert len(verdicts) == 10 and set(verdicts) <= {"wada", "partial", "not wada"}
    # the highlight draws the general cells on top of the surfaces
    before = magenta(gl_image(page))
    page.check("#anHighlight")
    after = magenta(gl_image(page))
    assert after > before + 30, (before, after)
    page.uncheck("#anHighlight")
    assert magenta(gl_image(page)) <= before + 5
    page.locator("#analysisPanel").screenshot(path=str(tmp_path / "analysis.png"))


def test_sweep_plot_click_loads_a_value_and_play_steps(page, server):
    open_done(page, server, system="game3d")
    page.select_option("#swParam", "mu")
    page.select_option("#swLevel", "4")
    page.fill("#swLo", "1.9")
    page.fill("#swHi", "2.05")
    page.fill("#swCount", "4")
    page.click("#btnSweep")
    page.wait_for_selector("#swPlot polyline.series", timeout=240_000)
    ids = page.evaluate("[...document.querySelectorAll('#swPlot polyline.series')].map(p => +p.dataset.id)")
    assert -1 in ids and len(ids) >= 4  # diverged + the Nash point + off-diagonal attractors
    assert page.locator("#swKey li").count() == len(ids)  # a key line per series
    assert page.locator("#swPlot line.change").count() >= 1  # the set of attractors changes in the range
    assert "attractors change at" in page.inner_text("#anStatus")
    gen = stats(page)["generation"]
    page.locator('#swPlot rect.value[data-index="3"]').click()
    wait_for(page, lambda s: s["generation"] > gen and s["done"], timeout=120, what="the model at mu = 2.05")
    assert page.locator('#paramBox input[data-name="mu"]').input_value() == "2.05"
    assert page.inner_text("#swInfo").startswith("mu = 2.05")
    # Play steps through the values, restarting the session each time
    page.select_option("#swDelay", "2")
    gen = stats(page)["generation"]
    page.click("#btnPlay")
    wait_for(page, lambda s: s["generation"] >= gen + 2, timeout=60, what="two played values")
    page.click("#btnPlay")
    assert page.inner_text("#btnPlay") == "Play"


def test_sweep_bad_input_names_the_problem(page, server):
    open_done(page, server, system="game3d")
    page.select_option("#swParam", "mu")
    page.fill("#swLo", "1.9")
    page.fill("#swHi", "9")  # outside mu's range [0, 4]
    page.fill("#swCount", "2")
    page.click("#btnSweep")
    page.wait_for_function("document.querySelector('#anStatus').textContent.includes('failed')", timeout=60_000)
    assert "outside its range" in page.inner_text("#anStatus")


def _dims_row(page):
    return page.locator('#anDims tr[data-pair="all"] td').all_inner_texts()


def test_analysis_region_control_and_its_errors(page, server, tmp_path):
    """Box counting in a region from the panel: the corners start as the domain's, the report gives the region
    rounded to whole boxes and fewer boxes than the whole domain; bad corners are named (on the page, or by the
    server for a region with no whole box) and the last report stays shown."""
    open_done(page, server, system="torus")
    page.select_option("#anLevel", "6")
    page.click("#btnAnalyze")
    page.wait_for_selector("#anResult:not([hidden])", timeout=240_000)
    assert page.inner_text("#anRegionInfo") == ""
    whole = _dims_row(page)
    assert page.locator("#anRegionRow").is_hidden()
    page.check("#anRegionOn")
    assert page.input_value("#anRegionLo") == "-1, -1, -1" and page.input_value("#anRegionHi") == "1, 1, 1"
    page.fill("#anRegionLo", "0.1 -0.3 0")
    page.fill("#anRegionHi", "0.9, 1, 0.26")
    page.select_option("#anMinLevel", "3")
    page.select_option("#anBoxLevel", "4")
    page.click("#btnAnalyze")
    page.wait_for_function("document.querySelector('#anRegionInfo').textContent !== ''", timeout=240_000)
    assert page.inner_text("#anRegionInfo") == "in (0.25, -0.25, 0) – (0.75, 1, 0.25)"  # whole level-3 boxes
    assert page.inner_text("#anEntropy").startswith("boxes of level 4:")
    region = _dims_row(page)
    assert region[0] == "all" and all("[" in c for c in region[1:]) and region != whole

    def fails(lo, hi, message, bad):
        page.fill("#anRegionLo", lo)
        page.fill("#anRegionHi", hi)
        page.click("#btnAnalyze")
        page.wait_for_function("document.querySelector('#anStatus').classList.contains('err')", timeout=120_000)
        assert message in page.inner_text("#anStatus"), page.inner_text("#anStatus")
        assert page.evaluate("['#anRegionLo', '#anRegionHi'].filter(id => document.querySelector(id)"
                             ".classList.contains('bad'))") == bad
        assert _dims_row(page) == region and not page.locator("#anResult").is_hidden()  # nothing lost

    page.locator("#analysisPanel").screenshot(path=str(tmp_path / "region.png"))
    fails("0, 0", "1, 1, 1", "the lower corner needs three numbers", ["#anRegionLo"])
    fails("0, 0, 0", "1, 1, nope", "the upper corner needs three numbers", ["#anRegionHi"])
    fails("0, 0, 0", "1, -1, 1", "lower corner must be below the upper one on y", ["#anRegionLo", "#anRegionHi"])
    fails("0, 0, 0", "2, 1, 1", "x from 0 to 2 is not inside the domain [-1, 1]", ["#anRegionHi"])
    # the page cannot know the rounding: the server names it (before refining)
    fails("0, 0, 0", "0.2, 0.2, 0.2", "no whole box of level 3", [])
    page.select_option("#anMinLevel", "4")
    fails("0, 0, 0", "1, 1, 1", "min_level 4: box counting needs at least 4 levels", [])
