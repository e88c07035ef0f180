// basinviz client entry: connects one WebSocket session and feeds what it sends to the viewer (viewer.js: the
// progressive model (§3.2, §5) in the 3D view, legend, view options, cutting plane); drives the system editor,
// refinement controls, progress panel, Analysis panel and the URL state.
// Decoding and model building run in a module worker (decode_worker.js): the viewer hands it every binary
// frame (transferred) and uploads the per-label Float32Arrays it sends back.
import { AnalysisPanel } from './analysis.js';
import { SystemPanel } from './systems.js';
import { Viewer, download } from './viewer.js';
import { unresolvedNotice } from './status.js';
import { readState, writeState } from './urlstate.js';
import { $, fmtBytes, fmtInt, throttle, toast } from './util.js';

const state = readState();
let ws = null, sid = null;
let progress = { level: 0, classified: 0, triangles: 0, done: false };
let paused = false, limits = null;
let rateWindow = [];
let runKind = null, nAttractors = null, notice = null;
let dropped = null;  // what was running when the connection dropped ({ level }), until the next 'started'
// resuming after a drop (server: Session.reattach): this session's key and the resumes so far (the codec stream
// position a resume asks for is the viewer's streamNo / streamFrames)
let resumeKey = null, resumes = 0;
const timing = { connected: null, startSent: null, started: null };

const viewer = new Viewer({
  send: (m) => send(m),
  makeDecoder: () => new Worker(new URL('./decode_worker.js', import.meta.url), { type: 'module' }),
  toast,
  state,
  onViewChange: ({ camera = false } = {}) => (camera ? saveStateSoon() : saveState()),
  ack: true,  // flow control: the server refines only as far ahead of this page's decoder as its window allows
  hooks: { started: onStarted, progress: onProgress, catalog: (m) => { nAttractors = m.attractors.length; },
    drawn: () => updateProgress() },
});
const { scene, legend, slice, wk } = viewer;

const systems = new SystemPanel({
  state,
  onStart: (msg) => startSystem(msg),
});

let lastStart = null;  // the last start message (what the Analysis panel analyses)
const analysis = new AnalysisPanel({
  scene,
  currentStart: () => lastStart,
  currentDomain: () => (lastStart && (lastStart.domain || (lastStart.custom && lastStart.custom.domain))) ||
    (systems.spec && systems.mode !== 'custom' ? systems.spec.domain : null),
  variableNames: () => systems.variableNames(),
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
    q.set('resume', sid); q.set('key', resumeKey); q.set('generation', String(viewer.generation));
    q.set('stream', String(viewer.streamNo)); q.set('frames', String(viewer.resyncing ? -1 : viewer.streamFrames));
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
    if (viewer.started && !dropped) {
      // the server keeps a dropped session for a while: the next connection asks to resume it
      dropped = { level: progress.level || 0, done: !!progress.done };
      toast(`connection to the server lost${dropped.done ? '' : ` at level ${dropped.level}`}; reconnecting…`);
      $('#sStatus').textContent = 'connection lost, reconnecting…';
    }
    setTimeout(connect, 1500);
  };
  ws.onmessage = (ev) => {
    if (typeof ev.data === 'string') onJson(JSON.parse(ev.data));
    else viewer.onBinary(ev.data);
  };
}

function send(obj) {
  if (ws && ws.readyState === WebSocket.OPEN) ws.send(JSON.stringify(obj));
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
      $('#inLevel').max = String(limits.max_level);
      if (+$('#inLevel').value > limits.max_level) { $('#inLevel').value = String(limits.max_level); $('#oLevel').textContent = $('#inLevel').value; }
      timing.connected = performance.now();
      viewer.onJson(m);
      systems.ready.then(() => systems.start());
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
      viewer.onJson(m);  // started, reset, catalog, progress, slice, orbit
      break;
  }
}

/** After the viewer took a 'started' (new stream, domain, legend): this page's panels. */
function onStarted(m) {
  if (timing.started === null) timing.started = performance.now();
  systems.started(m);
  runKind = m.kind || null; nAttractors = null;
  if (dropped) {
    toast(`reconnected: the server computes this view again${dropped.done ? '' : ` (it was at level ${dropped.level})`}; `
      + 'points classified before are reused from its store', 'info');
    dropped = null;
  }
  $('#sysTitle').textContent = `${m.system} · ${Object.entries(m.params || {}).slice(0, 6).map(([k, v]) => `${k}=${+v.toFixed(4)}`).join(' ')}`;
  progress = { level: 0, classified: 0, triangles: 0, done: false };
  rateWindow = [];
  setPaused(false, false);
  saveState();
}

function onProgress(m) {
  progress = m;
  updateProgress();
}

function startSystem(msg) {
  if (timing.startSent === null) timing.startSent = performance.now();
  lastStart = { ...msg };
  analysisParams();
  analysis.started(lastStart);
  send({ ...msg, settings: { ...(msg.settings || {}), ...settingsFromUi() },
    view: viewer.started || !state.cam ? scene.viewDir() : camDir(state.cam) });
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
  const bytesReceived = viewer.bytesReceived;
  $('#sBytes').textContent = `${fmtBytes(bytesReceived)}${wk.triangles ? ` · ${(bytesReceived / wk.triangles).toFixed(2)} B/tri` : ''}`;
  $('#sRate').textContent = progress.done ? '–' : `${fmtInt(Math.max(0, rate))} points/s`;
  // honest status: more than 1 % unresolved is said beside the state, "done" never alone then
  notice = viewer.started ? unresolvedNotice({ fractions: progress.fractions, kind: runKind, attractors: nAttractors,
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

// ----------------------------------------------------------------- slices (the viewer holds the plane and its preview)
$('#btnFullSlice').addEventListener('click', () => {
  send({ type: 'slice_full', axis: +$('#sliceAxis').value, at: +$('#inSlice').value, res: +$('#sliceRes').value });
  $('#sliceInfo').textContent = 'computing full slice…';
});
$('#sliceRes').addEventListener('change', saveState);
setInterval(() => {
  if (slice.visible && viewer.started && !progress.done && !paused && (!slice.last || slice.last.preview)) viewer.requestPreview();
}, 1500);

// ----------------------------------------------------------------- actions
$('#btnPause').addEventListener('click', () => setPaused(!paused));
$('#btnGlb').addEventListener('click', () => sid && download(`/api/session/${sid}/model.glb`, 'basinviz.glb'));
$('#btnPly').addEventListener('click', () => sid && download(`/api/session/${sid}/model.ply`, 'basinviz.ply'));
$('#btnSaveFigure').addEventListener('click', async () => {
  // the server builds the one-file figure (basinviz/figure.py) from this session's model and the view here
  if (!sid || !viewer.started) { toast('nothing to save yet: start a system first'); return; }
  const btn = $('#btnSaveFigure');
  btn.disabled = true;
  try {
    const r = await fetch(`/api/session/${sid}/figure.html`, { method: 'POST', headers: { 'content-type': 'application/json' },
      body: JSON.stringify({ view: viewer.viewState() }) });
    if (!r.ok) throw new Error(((await r.json().catch(() => ({}))).detail) || `HTTP ${r.status}`);
    const url = URL.createObjectURL(await r.blob());
    download(url, `${(lastStart && (lastStart.system || (lastStart.custom && lastStart.custom.name))) || 'basinviz'}-figure.html`);
    setTimeout(() => URL.revokeObjectURL(url), 10000);
    toast('figure saved: one HTML file, opens without a server', 'info');
  } catch (e) {
    toast(`could not save the figure: ${e.message}`);
  } finally {
    btn.disabled = false;
  }
});
$('#btnLink').addEventListener('click', async () => {
  saveState();
  try { await navigator.clipboard.writeText(location.href); toast('link copied', 'info'); } catch { toast(location.href, 'info'); }
});

// ----------------------------------------------------------------- URL state
function saveState() {
  writeState({
    ...systems.urlState(),
    settings: settingsFromUi(),
    ...viewer.viewState(),
  });
}
const saveStateSoon = throttle(saveState, 500);

// ----------------------------------------------------------------- automation hook
window.basinviz = {
  stats: () => ({ ...viewer.stats(), stopped: progress.stopped || '',
    ended: (!!progress.done || !!progress.stopped) && viewer.modelSettled(), budget: progress.budget || 0,
    budgetMode: progress.budget_mode || '', eta: progress.eta ?? null, newClassified: progress.new_classified || 0,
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
  resume: () => ({ resumes, streamNo: viewer.streamNo, streamFrames: viewer.streamFrames }),
  /** Flow control: frames of the stream the decoder applied (and acknowledged), acks sent. */
  flow: () => ({ streamNo: viewer.streamNo, streamFrames: viewer.streamFrames, applied: viewer.streamApplied,
    acks: viewer.acksSent }),
  /** The unresolved-share notice shown beside the status, or null. */
  notice: () => notice,
  timing: () => {
    const t = { ...timing, ...viewer.timing };
    return { ...t, firstSurfaceMs: t.firstSurface && t.connected ? t.firstSurface - t.connected : null };
  },
  scene,
  viewer,
  analysis,
  send,
};

connect();
