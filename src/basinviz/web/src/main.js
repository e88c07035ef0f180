// basinviz client entry: connects one WebSocket session, streams the progressive model (§3.2, §5)
// into the 3D view, and drives legend, refinement controls, cutting plane and system editor.
// Decoding and model building run in a module worker (decode_worker.js): this thread hands it every binary
// frame (transferred) and uploads the per-label Float32Arrays it sends back.
import { BasinScene } from './scene.js';
import { AnalysisPanel } from './analysis.js';
import { Legend } from './legend.js';
import { composeFigure } from './figure.js';
import { SlicePanel } from './slice.js';
import { SystemPanel } from './systems.js';
import { unresolvedNotice } from './status.js';
import { readState, writeState } from './urlstate.js';
import { $, fmtBytes, fmtInt, throttle, toast } from './util.js';

const state = readState();
const scene = new BasinScene($('#gl'));
const legend = new Legend($('#legend tbody'), () => { scene.applyStyle(); refreshSliceImage(); });
scene.style = (label) => legend.style(label);
const slice = new SlicePanel($('#slice2d'), legend);

let ws = null, sid = null;
let lastBuild = 0, bytesReceived = 0, generation = 0, started = false;
let progress = { level: 0, classified: 0, triangles: 0, done: false };
let paused = false, limits = null, domainKey = '', figureTitle = '';
let rateWindow = [];
let runKind = null, nAttractors = null, notice = null;
let dropped = null;  // what was running when the connection dropped ({ level }), until the next 'started'
// resuming after a drop (server: Session.reattach): this session's id and key, the codec stream this page
// decodes (the number the server sent with 'started' / 'reset') and how many of its frames were received
let resumeKey = null, streamNo = 0, streamFrames = 0, resumes = 0;
const timing = { connected: null, startSent: null, started: null, firstFrame: null, firstSurface: null };

const systems = new SystemPanel({
  state,
  onStart: (msg) => startSystem(msg),
});

let lastStart = null;  // the last start message (what the Analysis panel analyses)
const analysis = new AnalysisPanel({
  scene,
  currentStart: () => lastStart,
  colorOf: (label) => legend.color(label),
  nameOf: (label) => ({ '-1': 'diverged', '-2': 'unresolved' }[String(label)] || `basin ${label}`),
  loadValue: (param, value) => {
    const spec = systems.spec;
    const alias = (spec.aliases || []).find(([a]) => a === param);
    systems.values[param] = value;
    if (alias) for (const t of alias[1]) systems.values[t] = value;
    systems.renderParams();
    systems.start();
  },
});

function analysisParams() {
  const spec = systems.spec;
  if (systems.mode === 'custom') {  // a custom system's own parameters, swept ±10 % (±0.1 near 0) by default
    let vals = {};
    try { vals = systems.parseCustomParams(); } catch (e) { vals = {}; }
    const ranges = {};
    for (const [n, v] of Object.entries(vals)) {
      const w = Math.max(Math.abs(v), 1);
      ranges[n] = { name: n, lo: v - w, hi: v + w, value: v };
    }
    analysis.setParams(Object.keys(ranges), ranges);
    return;
  }
  if (!spec) return;
  const byName = Object.fromEntries(spec.params.map(p => [p.name, p]));
  const ranges = {};
  for (const [a, t] of spec.aliases || []) ranges[a] = { ...byName[t[0]], value: systems.values[a] ?? byName[t[0]].value };
  for (const p of spec.params) ranges[p.name] = { ...p, value: systems.values[p.name] ?? p.value };
  analysis.setParams(Object.keys(ranges), ranges);
}

// ----------------------------------------------------------------- connection
function wsUrl() {
  const proto = location.protocol === 'https:' ? 'wss:' : 'ws:';
  const q = new URLSearchParams();
  const tok = new URLSearchParams(location.search).get('token');
  if (tok) q.set('token', tok);
  if (dropped && sid && resumeKey) {  // ask the server to resume this session where the stream left off
    q.set('resume', sid); q.set('key', resumeKey); q.set('generation', String(generation));
    q.set('stream', String(streamNo)); q.set('frames', String(resyncing ? -1 : streamFrames));
  }
  const qs = q.toString();
  return `${proto}//${location.host}/ws${qs ? `?${qs}` : ''}`;
}

function connect() {
  ws = new WebSocket(wsUrl());
  ws.binaryType = 'arraybuffer';
  ws.onopen = () => { $('#conn').textContent = 'connected'; $('#conn').className = 'pill on'; };
  ws.onclose = () => {
    $('#conn').textContent = 'offline'; $('#conn').className = 'pill off';
    if (started && !dropped) {
      // the server keeps a dropped session for a while: the next connection asks to resume it
      dropped = { level: progress.level || 0, done: !!progress.done };
      toast(`connection to the server lost${dropped.done ? '' : ` at level ${dropped.level}`}; reconnecting…`);
      $('#sStatus').textContent = 'connection lost, reconnecting…';
    }
    setTimeout(connect, 1500);
  };
  ws.onmessage = (ev) => {
    if (typeof ev.data === 'string') onJson(JSON.parse(ev.data));
    else onBinary(ev.data);
  };
}

function send(obj) {
  if (ws && ws.readyState === WebSocket.OPEN) ws.send(JSON.stringify(obj));
}

// Geometry frames are one codec stream per generation (server: codec.ChangesEncoder): each frame
// continues the decoder state of the previous one, so every binary frame goes, in order, to the worker's one
// Decoder — none may be skipped except while resyncing. A fresh stream (new Decoder and model in the worker)
// starts on 'started' (new generation) and on 'reset' (the server resets its encoder before the snapshot).
// Every worker message names its stream: results of an older stream are dropped here.
const worker = new Worker(new URL('./decode_worker.js', import.meta.url), { type: 'module' });
const wk = {
  stream: 0,          // current stream id (one per 'started' / 'reset')
  posted: 0,          // seq of the last frame posted (frames are numbered across streams)
  processed: 0,       // seq of the last frame the worker has processed (any stream)
  changesSeq: 0,      // seq of the last frame of this stream that changed the model
  builtSeq: 0,        // seq of the last frame included in the latest model received for this stream
  drawnSeq: 0,        // ... and drawn
  needBuild: false,   // build even without new changes (the model was replaced by a reset)
  inFlight: false,    // a build request is out (at most one)
  pending: null,      // a model received from the worker, drawn in the next animation frame
  triangles: 0,       // the worker's decoded model (ahead of what is drawn)
  stale: 0,           // messages of older streams dropped
  builds: 0, errors: 0, dead: false,
  decodeMs: 0, decodeMaxMs: 0, buildMs: 0, buildMaxMs: 0,   // worker time (this page), for the record
};
let resyncing = false;

function newStream() {
  wk.stream++;
  worker.postMessage({ type: 'stream', stream: wk.stream, generation });
  wk.changesSeq = wk.builtSeq = wk.drawnSeq = wk.posted;
  wk.inFlight = false; wk.pending = null; wk.triangles = 0;
}
newStream();  // frames before the first 'started' (none are expected) decode as they did with the initial Decoder

function onBinary(buf) {
  bytesReceived += buf.byteLength;
  if (resyncing || !wk.stream) return;  // frames before the server's reset refer to the model we dropped
  streamFrames++;
  worker.postMessage({ type: 'frame', stream: wk.stream, seq: ++wk.posted, buf }, [buf]);
}

function lostSync(why, { internal = false } = {}) {
  // a frame the worker cannot decode or apply: ask for the whole model again instead of drawing garbage
  // (the rest of this stream is useless to the decoder: frames are dropped until the server's 'reset')
  wk.errors++;
  const text = `lost sync with the server model (${why}); resynchronising`;
  if (internal) { console.error(`decode worker: ${why}`); toast(`decode worker error: ${why}; resynchronising`); }
  else { console.warn(text); toast(text, 'info'); }
  wk.inFlight = false;
  if (!resyncing) { resyncing = true; send({ type: 'resync' }); }
}

worker.onmessage = (ev) => {
  const m = ev.data;
  if (m.seq !== undefined && m.type !== 'model') wk.processed = Math.max(wk.processed, m.seq);
  if (m.stream !== wk.stream) { wk.stale++; return; }
  switch (m.type) {
    case 'applied':
      wk.triangles = m.triangleCount;
      wk.decodeMs += m.ms; wk.decodeMaxMs = Math.max(wk.decodeMaxMs, m.ms);
      if (m.building) wk.inFlight = true;  // the worker builds the first surface unasked: a model follows
      if (m.changes) {
        wk.changesSeq = m.seq;
        if (timing.firstFrame === null) timing.firstFrame = performance.now();
      }
      break;
    case 'error':
      if (m.stack) console.debug(m.stack);
      lostSync(m.message, { internal: !m.codec });
      break;
    case 'model':
      wk.inFlight = false;
      if (!m.skipped && !resyncing && (wk.pending === null || m.seq >= wk.pending.seq)) {
        wk.pending = m; wk.builtSeq = Math.max(wk.builtSeq, m.seq); wk.builds++;
        wk.buildMs += m.ms; wk.buildMaxMs = Math.max(wk.buildMaxMs, m.ms);
      }
      break;
    default:
      break;
  }
};
worker.onerror = (ev) => {
  ev.preventDefault();
  if (ev.message) {  // an uncaught error inside the worker: its state is unknown, start the stream again
    lostSync(`${ev.message} (${ev.filename || 'decode_worker.js'}:${ev.lineno || '?'})`, { internal: true });
    return;
  }
  // the worker script did not load (a plain Event): nothing can be decoded, a resync would not help
  wk.dead = true;
  const why = 'decode worker failed to load (static/decode_worker.js missing or invalid: run make); no surfaces can be shown';
  console.error(why);
  toast(why);
};
worker.onmessageerror = () => lostSync('a worker message could not be deserialised', { internal: true });

/** The worker has everything this page posted, and the drawn model includes every change of the stream. */
function modelSettled() {
  return !resyncing && !wk.dead && wk.stream > 0 && wk.processed >= wk.posted && !wk.needBuild && !wk.inFlight && wk.pending === null
    && wk.drawnSeq >= wk.changesSeq;
}

function onJson(m) {
  switch (m.type) {
    case 'hello':
      if (m.resumed && m.session === sid) {  // the same session goes on: the frames we missed follow
        resumes++;
        toast(`reconnected: the session resumed where it was${dropped && !dropped.done ? ` (level ${dropped.level})` : ''}; `
          + 'nothing is computed again', 'info');
        dropped = null;
        $('#sStatus').textContent = 'resumed';
        break;
      }
      sid = m.session; limits = m.limits; resumeKey = m.resume_key || null;
      legend.setPalette(m.palette);
      $('#inLevel').max = String(limits.max_level);
      if (+$('#inLevel').value > limits.max_level) { $('#inLevel').value = String(limits.max_level); $('#oLevel').textContent = $('#inLevel').value; }
      timing.connected = performance.now();
      systems.ready.then(() => systems.start());
      break;
    case 'started': {
      generation = m.generation; started = true; streamNo = m.stream || 0; streamFrames = 0;
      if (timing.started === null) timing.started = performance.now();
      bytesReceived = 0; resyncing = false;
      newStream(); wk.needBuild = true;
      scene.clearModel();
      const key = JSON.stringify([m.system, m.domain]);
      const first = domainKey === '';
      scene.setDomain(m.domain, m.max_level, { fit: first ? !state.cam : key !== domainKey, names: m.variables });
      if (first && state.cam) applyCamera(state.cam);
      domainKey = key;
      placeSlice();  // the plane is a fraction of the domain: into this run's box (also when only clipping)
      legend.reset(m.special);
      systems.started(m);
      runKind = m.kind || null; nAttractors = null;
      if (dropped) {
        toast(`reconnected: the server computes this view again${dropped.done ? '' : ` (it was at level ${dropped.level})`}; `
          + 'points classified before are reused from its store', 'info');
        dropped = null;
      }
      $('#sysTitle').textContent = `${m.system} · ${Object.entries(m.params || {}).slice(0, 6).map(([k, v]) => `${k}=${+v.toFixed(4)}`).join(' ')}`;
      figureTitle = `${m.system} · ${Object.entries(m.params || {}).map(([k, v]) => `${k}=${+v.toFixed(4)}`).join(' ')}`;
      progress = { level: 0, classified: 0, triangles: 0, done: false };
      rateWindow = [];
      slice.clear();
      setPaused(false, false);
      if (slice.visible) requestPreview();
      saveState();
      break;
    }
    case 'reset':
      if (m.generation !== generation) break;
      resyncing = false; streamNo = m.stream || 0; streamFrames = 0;
      newStream(); wk.needBuild = true;
      break;
    case 'catalog':
      nAttractors = m.attractors.length;
      legend.setCatalog(m.attractors);
      scene.setGlyphs(m.attractors, (id) => legend.color(id));
      scene.setGlyphsVisible($('#showGlyphs').checked);
      break;
    case 'progress':
      if (m.generation !== undefined && m.generation !== generation) break;
      progress = m;
      legend.setFractions(m.fractions || {});
      updateProgress();
      break;
    case 'slice':
      slice.show(m);
      scene.setSlice({ axis: m.axis, at: m.at, canvas: slice.canvas, visible: slice.visible });
      $('#sliceInfo').textContent = m.preview ? `preview from the octree (${m.res}², no new classifications)`
        : (m.complete ? `full slice ${m.res}² computed` : `computing full slice… rows ${m.rows[1]}/${m.res}`);
      break;
    case 'orbit':
      scene.setOrbit(m.points, legend.color(m.label));
      toast(`orbit of (${m.start.map(v => v.toFixed(3)).join(', ')}): ${m.points.length} points → ${legend.name(m.label)}`, 'info');
      break;
    case 'state':
      if (m.paused !== undefined) setPaused(m.paused, false);
      break;
    case 'error':
      if (m.field === 'custom.equations') systems.showExprError(m);
      else if (systems.pendingStart) systems.showStartError(m.message);
      else toast(m.message);
      console.info('server error:', m.message);
      break;
    default:
      break;
  }
}

function startSystem(msg) {
  if (timing.startSent === null) timing.startSent = performance.now();
  lastStart = { ...msg };
  analysisParams();
  analysis.started(lastStart);
  send({ ...msg, settings: { ...(msg.settings || {}), ...settingsFromUi() },
    view: started || !state.cam ? scene.viewDir() : camDir(state.cam) });
}

/** View direction of a URL camera [px, py, pz, tx, ty, tz] (before the domain, and so the camera, is set). */
function camDir(c) {
  const d = [c[3] - c[0], c[4] - c[1], c[5] - c[2]], n = Math.hypot(...d);
  return n > 0 ? d.map((v) => v / n) : scene.viewDir();
}

// ----------------------------------------------------------------- progress panel
function updateProgress() {
  const now = performance.now();
  rateWindow.push([now, progress.new_classified || 0]);
  while (rateWindow.length > 2 && now - rateWindow[0][0] > 3000) rateWindow.shift();
  const [t0, c0] = rateWindow[0];
  const rate = now > t0 ? ((progress.new_classified || 0) - c0) / ((now - t0) / 1000) : 0;
  $('#sLevel').textContent = `${progress.level} / ${progress.max_level ?? '–'}`;
  $('#sClass').textContent = `${fmtInt(progress.classified)}${progress.reused ? ` (${fmtInt(progress.reused)} from store)` : ''}`;
  $('#sTri').textContent = fmtInt(wk.triangles);
  $('#sBytes').textContent = `${fmtBytes(bytesReceived)}${wk.triangles ? ` · ${(bytesReceived / wk.triangles).toFixed(2)} B/tri` : ''}`;
  $('#sRate').textContent = progress.done ? '–' : `${fmtInt(Math.max(0, rate))} points/s`;
  // honest status: more than 1 % unresolved is said beside the state, "done" never alone then
  notice = started ? unresolvedNotice({ fractions: progress.fractions, kind: runKind, attractors: nAttractors,
    classifier: systems.classifierSettings() }) : null;
  const what = progress.done ? 'done' : (progress.stopped ? stoppedText(progress) : (paused ? 'paused'
    : (wk.triangles ? (progress.budget_mode === 'view' ? 'refining only the side facing you (triangle budget)' : 'refining')
      : 'preparing (compiling, seeding attractors)…')));
  $('#sStatus').textContent = notice ? `${what} · ${notice.short}` : what;
  $('#sStatus').classList.toggle('warn', !!notice || !!progress.stopped);
  $('#statusWarn').hidden = !notice;  // the banner over the view: the state and the share, then why and what to change
  $('#statusWarnHead').textContent = notice ? `${what} · ${notice.short}:` : '';
  $('#statusWarnText').textContent = notice ? notice.text : '';
  $('#btnPause').disabled = !!progress.done || !!progress.stopped;  // nothing to pause in a finished run
  const budget = progress.budget || budgetFromUi();
  $('#sBudget').textContent = `${fmtM(wk.triangles)} of ${fmtM(budget)} (${Math.round(100 * wk.triangles / budget)} %)`;
  $('#sBudget').classList.toggle('warn', !!progress.stopped || progress.budget_mode === 'view');
  $('#sEta').textContent = etaText(progress);
  const ml = progress.max_level || 8;
  const est = typeof progress.work === 'number' ? progress.work : (progress.level - 3) / Math.max(1, ml - 3);
  const pct = progress.done ? 100 : 100 * Math.max(0, Math.min(1, est));
  $('#progBar').style.width = `${pct}%`;
  $('#progBar').title = progress.done ? 'done' : `about ${Math.round(pct)} % of the refinement done`;
}

/** Millions of triangles, short ("1.25 M", "350 k"). */
function fmtM(n) {
  n = n || 0;
  return n >= 1e6 ? `${+(n / 1e6).toFixed(2)} M` : (n >= 1e3 ? `${Math.round(n / 1e3)} k` : String(n));
}
/** Why refinement stopped before the model was complete (the triangle budget; server/budget.py). */
function stoppedText(p) {
  if (p.stopped === 'view') return 'stopped: triangle budget — the side facing you is refined as far as it goes; turn the view or raise the budget';
  const lv = p.next_level ? ` with cells down to level ${p.deepest} of ${p.max_level}: refining on to level ${p.next_level} would need ≈ ${fmtM(p.needed)} triangles` : '';
  return `stopped: triangle budget reached${lv} (budget ${fmtM(p.budget)}); raise the budget or lower the max level`;
}
/** Time left and triangles at the end, from the server's work measure (projected triangles). */
function etaText(p) {
  if (p.done) return `finished in ${Math.round(p.seconds || 0)} s`;
  if (p.stopped) return `stopped after ${Math.round(p.seconds || 0)} s`;
  if (p.eta === null || p.eta === undefined || !p.triangles) return 'after the first surface';
  const end = Math.min(p.projected || 0, p.budget || Infinity);
  const t = p.eta < 90 ? `${Math.max(1, Math.round(p.eta))} s` : `${Math.round(p.eta / 60)} min`;
  return `≈ ${t} left · ≈ ${fmtM(end)} triangles at the end${(p.projected || 0) > (p.budget || Infinity) ? ` (${fmtM(p.projected)} without the budget)` : ''}`;
}
function budgetFromUi() {
  const v = Number($('#inBudget').value);
  return Number.isFinite(v) && v > 0 ? Math.round(Math.min(50, Math.max(0.01, v)) * 1e6) : 3e6;
}

function setPaused(p, tell = true) {
  if (p && progress.done) p = false;  // a finished run stays "done"; Pause does not flip to Resume
  paused = p;
  $('#btnPause').textContent = p ? 'Resume' : 'Pause';
  if (tell) send({ type: p ? 'pause' : 'resume' });
  updateProgress();
}

// ----------------------------------------------------------------- refinement settings
const sliders = [['#inLevel', '#oLevel', 'max_level', v => v], ['#inCurv', '#oCurv', 'curvature', v => `${v}°`],
  ['#inSmooth', '#oSmooth', 'smoothing', v => (+v).toFixed(2)], ['#inEdge', '#oEdge', 'edge_search', v => v]];
function settingsFromUi() {
  return { max_level: +$('#inLevel').value, curvature: +$('#inCurv').value, smoothing: +$('#inSmooth').value, edge_search: +$('#inEdge').value,
    triangle_budget: budgetFromUi() };
}
// the triangle budget: applied to the running model in place (the server plans its next steps with it)
if (state.settings && state.settings.triangle_budget !== undefined) $('#inBudget').value = String(state.settings.triangle_budget / 1e6);
$('#inBudget').addEventListener('change', () => {
  $('#inBudget').value = String(budgetFromUi() / 1e6);
  send({ type: 'settings', triangle_budget: budgetFromUi() }); saveState(); updateProgress();
});
for (const [inp, out, key, fmt] of sliders) {
  const el = $(inp);
  if (state.settings && state.settings[key] !== undefined) el.value = state.settings[key];
  const show = () => { $(out).textContent = fmt(el.value); };
  show();
  el.addEventListener('input', show);
  el.addEventListener('change', () => { send({ type: 'settings', ...settingsFromUi() }); saveState(); });
}

// ----------------------------------------------------------------- slices
const requestPreview = throttle(() => {
  if (!started) return;
  send({ type: 'slice_preview', axis: +$('#sliceAxis').value, at: +$('#inSlice').value, res: 256 });
}, 80);
function refreshSliceImage() { slice.redraw(); if (slice.last) scene.setSlice({ axis: slice.last.axis, at: slice.last.at, canvas: slice.canvas, visible: slice.visible }); }
/** The cutting / clip plane and its readout (a domain coordinate) from the controls. */
function placeSlice() {
  $('#oSlice').textContent = sliceCoord().toFixed(4);
  const axis = +$('#sliceAxis').value, names = scene.names || ['x', 'y', 'z'], [lo, hi] = scene.domain;
  [...$('#sliceAxis').options].forEach((o, k) => { o.textContent = names[k]; });
  $('#sliceName').textContent = names[axis];
  $('#sliceRange').textContent = `in [${+lo[axis].toPrecision(4)}, ${+hi[axis].toPrecision(4)}]`;
  if (document.activeElement !== $('#numSlice')) { $('#numSlice').value = String(+sliceCoord().toPrecision(6)); $('#numSlice').classList.remove('bad'); }
  slice.setFrame({ names, domain: scene.domain, axis });
  scene.setSlice({ axis: +$('#sliceAxis').value, at: +$('#inSlice').value, canvas: slice.canvas, visible: slice.visible });
}
function sliceChanged() {
  placeSlice();
  // a full slice of this very plane stays (ticking 'show' or 'clip' does not replace it by a preview)
  if (!slice.isFullAt(+$('#sliceAxis').value, +$('#inSlice').value)) {
    if (slice.visible && !slice.last) slice.clear({ waiting: true });
    requestPreview();
  }
  saveState();
}
/** The number box: an exact position (domain coordinate); outside the domain it is refused and says so. */
$('#numSlice').addEventListener('change', () => {
  const box = $('#numSlice'), a = +$('#sliceAxis').value, [lo, hi] = scene.domain, v = Number(box.value);
  const name = (scene.names || ['x', 'y', 'z'])[a];
  if (box.value.trim() === '' || !Number.isFinite(v) || v < lo[a] || v > hi[a]) {
    box.classList.add('bad');
    toast(`${name} = ${box.value || '(empty)'} is outside the domain [${lo[a]}, ${hi[a]}]; the plane stays at ${+sliceCoord().toPrecision(6)}`);
    return;
  }
  box.classList.remove('bad');
  $('#inSlice').value = String((v - lo[a]) / (hi[a] - lo[a]));
  sliceChanged();
  box.blur();
});
function sliceCoord() {
  const a = +$('#sliceAxis').value, [lo, hi] = scene.domain;
  return lo[a] + (+$('#inSlice').value) * (hi[a] - lo[a]);
}
if (state.slice) {
  $('#sliceAxis').value = String(state.slice.axis); $('#inSlice').value = String(state.slice.at);
  $('#sliceOn').checked = !!state.slice.on; $('#clipOn').checked = !!state.slice.clip;
  if (state.slice.caps !== undefined) $('#capsOn').checked = !!state.slice.caps;
  if (state.slice.res) $('#sliceRes').value = String(state.slice.res);
}
if (state.glyphs !== undefined) $('#showGlyphs').checked = !!state.glyphs;
slice.visible = $('#sliceOn').checked;
scene.setClip($('#clipOn').checked);
scene.setCaps($('#capsOn').checked);
$('#inSlice').addEventListener('input', sliceChanged);
$('#sliceAxis').addEventListener('change', sliceChanged);
$('#sliceOn').addEventListener('change', () => { slice.visible = $('#sliceOn').checked; sliceChanged(); });
$('#clipOn').addEventListener('change', () => { scene.setClip($('#clipOn').checked); sliceChanged(); });
$('#capsOn').addEventListener('change', () => { scene.setCaps($('#capsOn').checked); saveState(); });
$('#btnFullSlice').addEventListener('click', () => {
  send({ type: 'slice_full', axis: +$('#sliceAxis').value, at: +$('#inSlice').value, res: +$('#sliceRes').value });
  $('#sliceInfo').textContent = 'computing full slice…';
});
$('#btnSlicePng').addEventListener('click', () => download(slice.canvas.toDataURL('image/png'), 'basinviz-slice.png'));
slice.onPick = (p) => send({ type: 'pick', point: p, steps: 600 });
setInterval(() => { if (slice.visible && started && !progress.done && !paused && (!slice.last || slice.last.preview)) requestPreview(); }, 1500);

// ----------------------------------------------------------------- view options, actions
$('#boundaryMode').value = state.boundary || 'on';
scene.setBoundaryMode($('#boundaryMode').value);
$('#boundaryMode').addEventListener('change', () => { scene.setBoundaryMode($('#boundaryMode').value); saveState(); });
if (state.axes !== undefined) $('#showAxes').checked = !!state.axes;
scene.setAxesVisible($('#showAxes').checked);
$('#showGlyphs').addEventListener('change', () => { scene.setGlyphsVisible($('#showGlyphs').checked); saveState(); });
$('#showAxes').addEventListener('change', () => { scene.setAxesVisible($('#showAxes').checked); saveState(); });
$('#sliceRes').addEventListener('change', saveState);
$('#btnPause').addEventListener('click', () => setPaused(!paused));
$('#btnShot').addEventListener('click', () => { scene.render(); download(scene.canvas.toDataURL('image/png'), 'basinviz.png'); });
$('#btnFigure').addEventListener('click', () => {
  const [width, height] = $('#figSize').value.split('x').map(Number);
  const fig = composeFigure({ width, height, title: figureTitle || $('#sysTitle').textContent, rows: legend.figureRows(),
    renderView: (w, h) => scene.renderImage(w, h) });
  download(fig.toDataURL('image/png'), 'basinviz-figure.png');
});
$('#btnGlb').addEventListener('click', () => sid && download(`/api/session/${sid}/model.glb`, 'basinviz.glb'));
$('#btnPly').addEventListener('click', () => sid && download(`/api/session/${sid}/model.ply`, 'basinviz.ply'));
$('#btnLink').addEventListener('click', async () => {
  saveState();
  try { await navigator.clipboard.writeText(location.href); toast('link copied', 'info'); } catch { toast(location.href, 'info'); }
});

function download(href, name) {
  const a = document.createElement('a');
  a.href = href; a.download = name;
  document.body.appendChild(a); a.click(); a.remove();
}

// click (not drag) on a surface -> orbit of that point
let down = null;
scene.canvas.addEventListener('pointerdown', (e) => { down = [e.clientX, e.clientY]; });
scene.canvas.addEventListener('pointerup', (e) => {
  if (!down || Math.hypot(e.clientX - down[0], e.clientY - down[1]) > 4 || e.button !== 0) return;
  const p = scene.pick(e.clientX, e.clientY);
  if (p) send({ type: 'pick', point: p, steps: 600 });
});

// camera -> selective refinement follows the view (§3.2); camera goes into the URL
const sendView = throttle(() => send({ type: 'view', dir: scene.viewDir() }), 250);
scene.controls.addEventListener('change', () => { sendView(); saveStateSoon(); });

function applyCamera(c) {
  scene.camera.position.set(c[0], c[1], c[2]);
  scene.controls.target.set(c[3], c[4], c[5]);
  scene.controls.update();
}

// ----------------------------------------------------------------- URL state
function saveState() {
  const p = scene.camera.position, t = scene.controls.target;
  writeState({
    ...systems.urlState(),
    settings: settingsFromUi(),
    cam: [p.x, p.y, p.z, t.x, t.y, t.z].map(v => +v.toFixed(4)),
    slice: { axis: +$('#sliceAxis').value, at: +$('#inSlice').value, on: $('#sliceOn').checked ? 1 : 0, clip: $('#clipOn').checked ? 1 : 0,
      caps: $('#capsOn').checked ? 1 : 0, res: +$('#sliceRes').value },
    boundary: $('#boundaryMode').value,
    glyphs: $('#showGlyphs').checked ? 1 : 0,
    axes: $('#showAxes').checked ? 1 : 0,
    legend: legend.urlState(),
  });
}
const saveStateSoon = throttle(saveState, 500);
if (state.legend) legend.restore(state.legend);

// ----------------------------------------------------------------- render loop
function frame(now) {
  // ask the worker for the model's label groups (at most one build in flight, throttled as the model grows)
  const dirty = wk.needBuild || wk.changesSeq > wk.builtSeq;
  if (dirty && !wk.inFlight && !resyncing && now - lastBuild > Math.min(600, 60 + wk.triangles / 4000)) {
    lastBuild = now; wk.inFlight = true; wk.needBuild = false;
    worker.postMessage({ type: 'build', stream: wk.stream });
  }
  const m = wk.pending;
  if (m) {
    wk.pending = null;
    scene.setModel(m);
    wk.drawnSeq = m.seq;
    if (timing.firstSurface === null && scene.triangles > 0) timing.firstSurface = performance.now();
    updateProgress();
  }
  scene.frame(now);
  requestAnimationFrame(frame);
}
requestAnimationFrame(frame);

// ----------------------------------------------------------------- automation hook
window.basinviz = {
  stats: () => ({ triangles: wk.triangles, bytesReceived, level: progress.level || 0,
    classified: progress.classified || 0, done: !!progress.done && modelSettled(), generation, drawn: scene.triangles,
    stopped: progress.stopped || '', ended: (!!progress.done || !!progress.stopped) && modelSettled(),
    budget: progress.budget || 0, budgetMode: progress.budget_mode || '', eta: progress.eta ?? null,
    newClassified: progress.new_classified || 0,
    decoder: 'worker' }),
  /** The decode worker's bookkeeping (stream, frame seqs, builds, stale messages dropped, errors). */
  worker: () => ({ ...wk, pending: wk.pending !== null }),
  session: () => sid,
  /** The live WebSocket (tests drop it to check that the page tells the user). */
  socket: () => ws,
  /** Drop the connection as a network failure would (close code 4000, not a deliberate 1000/1001). */
  drop: () => ws && ws.close(4000, 'test: connection dropped'),
  /** Make the next resume fail (a key the server does not know, as after a server restart). */
  spoilResume: () => { resumeKey = `x${resumeKey}`; },
  /** Resumes after drops, and the codec stream position a resume asks for. */
  resume: () => ({ resumes, streamNo, streamFrames }),
  /** The unresolved-share notice shown beside the status, or null. */
  notice: () => notice,
  timing: () => ({ ...timing, firstSurfaceMs: timing.firstSurface && timing.connected ? timing.firstSurface - timing.connected : null }),
  scene,
  analysis,
  send,
};

connect();
