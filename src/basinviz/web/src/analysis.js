// The Analysis panel (docs/ANALYSIS.md): one model's measures from POST /api/analysis — basin fractions with
// their Monte-Carlo error bars, boundary dimension per estimator and pair (over the domain or a region, checked
// here and by the server), basin entropy overall and per pair, Wada verdicts, and a
// toggle highlighting the general cells (three or more basins meet) in the 3D view — and a sweep view
// (POST /api/sweep): fractions against a parameter, a click on a value loads its model, Play steps through them.
import { $ } from './util.js';

const SVGNS = 'http://www.w3.org/2000/svg';
// sweep ids are global (matched across values), not the current model's labels: colours of their own
const SWEEP_COLORS = ['#f0b429', '#3cb44b', '#4da3ff', '#e6194b', '#b57bff', '#46f0f0', '#f58231', '#bcf60c'];
const sweepColor = (id) => (id === -1 ? '#8b949e' : id === -2 ? '#555555' : SWEEP_COLORS[id % SWEEP_COLORS.length]);

function svgEl(tag, attrs, parent) {
  const e = document.createElementNS(SVGNS, tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
  if (parent) parent.appendChild(e);
  return e;
}

function fmt(v, d = 3) { return Number(v).toFixed(d); }
/** A pair (or triple) key "a,b" of the report as shown: "−1 | 0" (a real minus, a bar between: "-1–0" reads as a range). */
const pairName = (key) => key === 'all' ? 'all' : key.split(',').map(v => v.replace('-', '−')).join(' | ');

async function post(url, body) {
  const r = await fetch(url + location.search, { method: 'POST', headers: { 'content-type': 'application/json' },
    body: JSON.stringify(body) });
  const d = await r.json().catch(() => ({}));
  if (!r.ok) throw new Error(typeof d.detail === 'string' ? d.detail : JSON.stringify(d.detail || d));
  return d;
}

function regionError(message, fields) { return Object.assign(new Error(message), { fields }); }

/** A region corner typed as "x, y, z" (commas and/or spaces) → three finite numbers, or an Error naming the
 * problem (its `fields`: the corner fields at fault, 'lo' / 'hi'). */
export function parseCorner(text, which) {
  const parts = String(text).trim().split(/[\s,;]+/).filter(t => t !== '');
  const v = parts.map(Number);
  if (parts.length !== 3 || v.some(x => !Number.isFinite(x))) {
    return regionError(`region: the ${which} corner needs three numbers x, y, z (got "${String(text).trim()}")`,
      [which === 'lower' ? 'lo' : 'hi']);
  }
  return v;
}

/** The region of the two corner fields: [[x0, y0, z0], [x1, y1, z1]], or an Error naming the problem (a lower
 * corner not below the upper one on some axis, a corner outside `domain` when given). */
export function parseRegion(loText, hiText, domain = null, names = ['x', 'y', 'z']) {
  const lo = parseCorner(loText, 'lower'), hi = parseCorner(hiText, 'upper');
  if (lo instanceof Error) return lo;
  if (hi instanceof Error) return hi;
  for (let a = 0; a < 3; a++) {
    if (!(lo[a] < hi[a])) {
      return regionError(`region: the lower corner must be below the upper one on ${names[a]} (${lo[a]} ≥ ${hi[a]})`, ['lo', 'hi']);
    }
    if (domain && (lo[a] < domain[0][a] || hi[a] > domain[1][a])) {
      return regionError(`region: ${names[a]} from ${lo[a]} to ${hi[a]} is not inside the domain ` +
        `[${domain[0][a]}, ${domain[1][a]}]`, [lo[a] < domain[0][a] ? 'lo' : 'hi']);
    }
  }
  return [lo, hi];
}

export class AnalysisPanel {
  /** `currentStart()` → the last start message (system, params, domain) or null; `colorOf(label)`;
   * `loadValue(param, value)` restarts the session at a parameter value. */
  constructor({ scene, currentStart, colorOf, nameOf, loadValue, paramNames, currentDomain = () => null,
    variableNames = () => ['x', 'y', 'z'] }) {
    Object.assign(this, { scene, currentStart, colorOf, nameOf, loadValue, paramNames, currentDomain, variableNames });
    this.report = null;
    this.sweep = null;
    this.playTimer = null;
    $('#btnAnalyze').addEventListener('click', () => this.analyze());
    $('#anHighlight').addEventListener('change', () => this.applyHighlight(JSON.stringify(this.currentStart()) === this.reportStart));
    $('#btnSweep').addEventListener('click', () => this.runSweep());
    $('#btnPlay').addEventListener('click', () => this.togglePlay());
    $('#anRegionOn').addEventListener('change', () => this.toggleRegion());
    for (const id of ['#anRegionLo', '#anRegionHi']) $(id).addEventListener('input', () => $(id).classList.remove('bad'));
  }

  /** Show the region's corner fields; empty ones start as the current domain's corners. */
  toggleRegion() {
    const on = $('#anRegionOn').checked;
    $('#anRegionRow').hidden = !on;
    const d = this.currentDomain();
    if (on && d) {
      if (!$('#anRegionLo').value.trim()) $('#anRegionLo').value = d[0].join(', ');
      if (!$('#anRegionHi').value.trim()) $('#anRegionHi').value = d[1].join(', ');
    }
  }

  /** The request's options (level, min_level, box_level, region), or an Error naming the bad field. */
  options() {
    const body = { level: +$('#anLevel').value };
    if ($('#anMinLevel').value !== '') body.min_level = +$('#anMinLevel').value;
    if ($('#anBoxLevel').value !== '') body.box_level = +$('#anBoxLevel').value;
    for (const id of ['#anRegionLo', '#anRegionHi']) $(id).classList.remove('bad');
    if ($('#anRegionOn').checked) {
      const r = parseRegion($('#anRegionLo').value, $('#anRegionHi').value, this.currentDomain(), this.variableNames());
      if (r instanceof Error) {
        for (const f of r.fields) $(f === 'lo' ? '#anRegionLo' : '#anRegionHi').classList.add('bad');
        return r;
      }
      body.region = r;
    }
    return body;
  }

  /** Refill the sweep parameter list (aliases first) for the current system. */
  setParams(names, values) {
    const sel = $('#swParam');
    const keep = sel.value;
    sel.innerHTML = '';
    for (const n of names) {
      const o = document.createElement('option');
      o.value = n; o.textContent = n;
      sel.appendChild(o);
    }
    if (names.includes(keep)) sel.value = keep;
    this.paramRanges = values;
    this.fillRange();
    sel.onchange = () => this.fillRange();
  }

  fillRange() {
    const r = (this.paramRanges || {})[$('#swParam').value];
    if (!r) return;
    const w = (r.hi - r.lo) / 20, v = r.value;
    $('#swLo').value = String(+Math.max(r.lo, v - w).toPrecision(4));
    $('#swHi').value = String(+Math.min(r.hi, v + w).toPrecision(4));
  }

  status(text, bad = false) {
    const el = $('#anStatus');
    el.textContent = text;
    el.classList.toggle('err', bad);
  }

  async analyze() {
    const start = this.currentStart();
    if (!start) { this.status('start a system first', true); return; }
    const opts = this.options();
    if (opts instanceof Error) { this.status(opts.message, true); return; }  // the last report stays shown
    this.status('analysing …');
    $('#btnAnalyze').disabled = true;
    try {
      this.report = await post('/api/analysis', { start, ...opts });
      this.reportStart = JSON.stringify(start);
      this.render();
      this.status(`${this.report.system}, octree level ${this.report.max_level}` +
        (this.report.notes.length ? ` — ${this.report.notes.join('; ')}` : ''));
    } catch (e) {
      this.status(`analysis failed: ${e.message}`, true);
    } finally {
      $('#btnAnalyze').disabled = false;
    }
  }

  render() {
    const d = this.report;
    $('#anResult').hidden = false;
    this.renderFractions(d.fractions);
    const fl = d.fractions.flagged;
    $('#anFlagNote').textContent = fl.length ? `${fl.map(l => this.nameOf(l)).join(', ')} outside the Monte-Carlo ` +
      `interval (!); with ${d.fractions.basins.length} basins at 95 % each, a flag by chance alone has probability ` +
      `${Math.round(100 * d.fractions.chance_flag)} %` : '';
    const tb = $('#anDims tbody');
    tb.innerHTML = '';
    const box = d.dimension['box counting'] || {}, unc = d.dimension['uncertainty exponent'] || {};
    for (const key of Object.keys({ ...box, ...unc })) {
      const tr = document.createElement('tr');
      tr.dataset.pair = key;
      const cell = (e) => e ? `${fmt(e.value, 2)} [${fmt(e.interval[0], 2)}, ${fmt(e.interval[1], 2)}]` : '–';
      for (const t of [pairName(key), cell(box[key]), cell(unc[key])]) {
        const td = document.createElement('td'); td.textContent = t; tr.appendChild(td);
      }
      tb.appendChild(tr);
    }
    $('#anRegionInfo').textContent = d.region ?
      `in ${d.region.map(c => `(${c.map(v => +v.toPrecision(4)).join(', ')})`).join(' – ')}` : '';
    const e = d.entropy;
    $('#anEntropy').textContent = `boxes of level ${e.box_level}: S_b = ${fmt(e.S_b)} ± ${fmt(e.S_b_err)}, ` +
      `S_bb = ${fmt(e.S_bb)} ± ${fmt(e.S_bb_err)} ` + (e.fractal_by_ln2 ? '> ln 2: fractal boundary' : '≤ ln 2: test not passed');
    const eb = $('#anEntPairs tbody');
    eb.innerHTML = '';
    for (const [key, p] of Object.entries(e.pairs || {})) {
      const tr = document.createElement('tr');
      tr.dataset.pair = key;
      tr.dataset.fractal = String(p.fractal_by_ln2);
      const test = !p.boundary_boxes ? '–' : p.fractal_by_ln2 ? '> ln 2: fractal' : 'not passed';
      const sbb = p.boundary_boxes ? `${fmt(p.S_bb)} ± ${fmt(p.S_bb_err)}` : '–';
      for (const t of [pairName(key), String(p.boundary_boxes), sbb, test]) {
        const td = document.createElement('td'); td.textContent = t; tr.appendChild(td);
      }
      eb.appendChild(tr);
    }
    const wl = $('#anWada');
    wl.innerHTML = '';
    if (!d.wada.length) wl.textContent = 'fewer than three basins';
    for (const w of d.wada) {
      const li = document.createElement('li');
      li.dataset.verdict = w.verdict;
      li.textContent = `${pairName(w.triple.join(','))}: ${w.verdict} (W₁ ${fmt(w.W['1'], 2)}, W₂ ${fmt(w.W['2'], 2)}, ` +
        `W₄ ${fmt(w.W['4'], 2)}; ${w.meeting_cells} cells where all meet)`;
      wl.appendChild(li);
    }
    $('#anGeneral').textContent = `${d.general_cells.length} general cells`;
    this.applyHighlight();
  }

  /** Bars of the octree fraction with the Monte-Carlo interval as an error bar, one row per basin. */
  renderFractions(fr) {
    const svg = $('#anFractions');
    svg.innerHTML = '';
    const rowH = 18, W = 256, x0 = 70, wbar = W - x0 - 50;
    const max = Math.max(...fr.basins.map(b => Math.max(b.octree, b.interval[1])), 1e-9);
    svg.setAttribute('height', String(fr.basins.length * rowH + 4));
    fr.basins.forEach((b, i) => {
      const y = 2 + i * rowH;
      const g = svgEl('g', { 'data-label': b.label, class: b.inside ? 'inside' : 'flagged' }, svg);
      svgEl('text', { x: 2, y: y + 12, 'font-size': 10, fill: '#c9d1d9' }, g).textContent = this.nameOf(b.label);
      svgEl('rect', { x: x0, y: y + 3, width: Math.max(1, wbar * b.octree / max), height: rowH - 8,
        fill: this.colorOf(b.label), class: 'bar' }, g);
      const [lo, hi] = b.interval, yc = y + rowH / 2;
      svgEl('line', { x1: x0 + wbar * lo / max, x2: x0 + wbar * hi / max, y1: yc, y2: yc, stroke: '#fff',
        'stroke-width': 1.5, class: 'errbar' }, g);
      for (const v of [lo, hi]) svgEl('line', { x1: x0 + wbar * v / max, x2: x0 + wbar * v / max, y1: yc - 4, y2: yc + 4,
        stroke: '#fff', 'stroke-width': 1.5 }, g);
      svgEl('text', { x: W - 4, y: y + 12, 'font-size': 9, fill: b.inside ? '#8b949e' : '#ff7b72', 'text-anchor': 'end' }, g)
        .textContent = `${fmt(b.octree)}${b.inside ? '' : ' !'}`;
    });
  }

  /** A new start: the highlight shows the analysed model's general cells only while that model is shown. */
  started(start) {
    if (this.report) this.applyHighlight(JSON.stringify(start) === this.reportStart);
  }

  applyHighlight(current = true) {
    const on = $('#anHighlight').checked && this.report && current;
    this.scene.setHighlight(on ? this.report.general_cells : null);
  }

  async runSweep() {
    const start = this.currentStart();
    if (!start) { this.status('start a system first', true); return; }
    const body = { start, param: $('#swParam').value, lo: +$('#swLo').value, hi: +$('#swHi').value,
      count: +$('#swCount').value, level: +$('#swLevel').value };
    this.status(`sweeping ${body.param} over [${body.lo}, ${body.hi}] …`);
    $('#btnSweep').disabled = true;
    try {
      this.sweep = await post('/api/sweep', body);
      this.plotSweep();
      const ch = this.sweep.changes.map(c => `${fmt(c.value, 4)}: ${[...c.born.map(b => '+' + b), ...c.returned.map(b => '+' + b),
        ...c.vanished.map(b => '−' + b)].join(' ')}`);
      this.status(`sweep of ${this.sweep.points.length} values` + (ch.length ? `; attractors change at ${ch.join('; ')}` : ''));
    } catch (e) {
      this.status(`sweep failed: ${e.message}`, true);
    } finally {
      $('#btnSweep').disabled = false;
    }
  }

  /** Fractions against the parameter: a polyline per global id; every value is a clickable column. */
  plotSweep() {
    const sw = this.sweep, svg = $('#swPlot');
    svg.innerHTML = '';
    const W = 256, H = 150, l = 28, r = 6, t = 6, b = 18;
    const xs = sw.points.map(p => p.value);
    const xmin = Math.min(...xs), xmax = Math.max(...xs), span = xmax - xmin || 1;
    const X = (v) => l + (W - l - r) * (v - xmin) / span, Y = (f) => t + (H - t - b) * (1 - f);
    svgEl('line', { x1: l, x2: W - r, y1: H - b, y2: H - b, stroke: '#8b949e' }, svg);
    svgEl('line', { x1: l, x2: l, y1: t, y2: H - b, stroke: '#8b949e' }, svg);
    for (const f of [0, 0.5, 1]) svgEl('text', { x: l - 3, y: Y(f) + 3, 'font-size': 9, fill: '#8b949e', 'text-anchor': 'end' }, svg).textContent = String(f);
    svgEl('text', { x: l, y: H - 4, 'font-size': 9, fill: '#8b949e' }, svg).textContent = fmt(xmin, 3);
    svgEl('text', { x: W - r, y: H - 4, 'font-size': 9, fill: '#8b949e', 'text-anchor': 'end' }, svg).textContent = `${sw.param} ${fmt(xmax, 3)}`;
    for (const c of sw.changes) svgEl('line', { x1: X(c.value), x2: X(c.value), y1: t, y2: H - b, stroke: '#6e7681', 'stroke-dasharray': '3 2', class: 'change' }, svg);
    const ids = [...new Set(sw.points.flatMap(p => Object.keys(p.fractions)))].sort((a, b) => a - b);
    for (const id of ids) {
      const pts = sw.points.map(p => `${X(p.value)},${Y(p.fractions[id] || 0)}`).join(' ');
      svgEl('polyline', { points: pts, fill: 'none', stroke: sweepColor(+id), 'stroke-width': 1.5, 'data-id': id, class: 'series' }, svg);
    }
    sw.points.forEach((p, i) => {
      const w = (W - l - r) / Math.max(1, sw.points.length - 1);
      const hit = svgEl('rect', { x: X(p.value) - w / 2, y: t, width: w, height: H - t - b, fill: 'transparent',
        class: 'value', 'data-index': i, 'data-value': p.value }, svg);
      hit.addEventListener('click', () => this.select(i));
    });
    const kinds = {};
    for (const p of sw.points) for (const a of p.attractors) kinds[a.id] = `${a.kind} (${a.point.map(v => v.toFixed(3)).join(', ')})`;
    const key = $('#swKey');
    key.innerHTML = '';
    for (const id of ids) {
      const li = document.createElement('li');
      li.style.color = sweepColor(+id);
      li.textContent = `${id === '-1' ? 'diverged' : id === '-2' ? 'unresolved' : `attractor ${id}`}${kinds[id] ? ': ' + kinds[id] : ''}`;
      key.appendChild(li);
    }
    this.cursor = svgEl('line', { x1: -10, x2: -10, y1: t, y2: H - b, stroke: '#fff', class: 'cursor' }, svg);
    this.X = X;
  }

  /** Load the model of sweep value `i` (restarts the session at that parameter value). */
  select(i) {
    const p = this.sweep.points[i];
    this.selected = i;
    this.cursor.setAttribute('x1', String(this.X(p.value)));
    this.cursor.setAttribute('x2', String(this.X(p.value)));
    $('#swInfo').textContent = `${this.sweep.param} = ${fmt(p.value, 4)}: ` +
      Object.entries(p.fractions).map(([k, v]) => `${this.nameOf(+k)} ${fmt(v)}`).join(', ');
    this.loadValue(this.sweep.param, p.value);
  }

  togglePlay() {
    if (this.playTimer) { clearInterval(this.playTimer); this.playTimer = null; $('#btnPlay').textContent = 'Play'; return; }
    if (!this.sweep) return;
    $('#btnPlay').textContent = 'Stop';
    let i = this.selected === undefined ? -1 : this.selected;
    const step = () => { i = (i + 1) % this.sweep.points.length; this.select(i); };
    step();
    this.playTimer = setInterval(step, +$('#swDelay').value * 1000);
  }
}
