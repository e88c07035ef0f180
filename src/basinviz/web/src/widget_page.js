// The notebook widget's page part (anywidget ESM; esbuild entry → web/static/widget_bundle.js, basinviz/widget.py):
// mounts the viewer (viewer.js) in a shadow root of the output cell, fed the messages the kernel's refiner sends
// over the widget's comm — {kind:'json', msg} and {kind:'frame'} with the binary change frame as the buffer —
// decoding on the page's thread (no worker file). Slice previews, orbits and the view direction go back to the
// kernel; the view state (camera, shown labels, cutting plane) is synced with the widget's traitlets both ways.
// A progress line under the top bar says what the kernel's refiner is doing (status.js progressLine): level, triangles, the
// share of the work done as a bar, and how it ended (done, stopped by the triangle budget or by widget.stop(),
// failed) — never "done" for a model that stopped short.
import { Viewer, download } from './viewer.js';
import { viewerMarkup, rootToast } from './viewer_markup.js';
import { modelGlb, modelPly } from './model_export.js';
import { fmtInt, throttle } from './util.js';
import { progressLine } from './status.js';

const same = (a, b) => a.length === b.length && a.every((v, i) => Math.abs(v - b[i]) < 1e-4);

function render({ model, el }) {
  const host = document.createElement('div');
  host.className = 'basinviz-widget';
  host.style.height = `${model.get('height')}px`;
  el.appendChild(host);
  const root = host.attachShadow({ mode: 'open' });
  // the stylesheet in the shadow root: the page's rules scoped to this view
  const css = model.get('_viewer_css').replace(':root', ':host').replace('html, body {', '.bv {').replace(/\bbody \{/, '.bv {');
  root.innerHTML = `<style>${css}\n:host { display: block; }\n.bv { display: flex; flex-direction: column; height: 100%; }</style>`
    + `<div class="bv">${viewerMarkup({ title: '', fullSlice: true, hint: 'drag: rotate · right-drag: pan · wheel: zoom · click a surface: orbit' })}</div>`;
  // the progress line, between the top bar and the view
  const prog = document.createElement('div');
  prog.id = 'wProgress';
  prog.className = 'refining';
  prog.innerHTML = '<div class="wbar" role="progressbar" aria-valuemin="0" aria-valuemax="100"><div></div></div><span class="wtext">waiting for the kernel…</span>';
  root.querySelector('#topbar').after(prog);
  let lastProgress = null;
  const showProgress = () => {
    if (!lastProgress && !model.get('error')) return;
    const p = progressLine(lastProgress || {}, { error: model.get('error'), attractors: viewer.legend.attractors.length });
    prog.className = p.state;
    prog.querySelector('.wtext').textContent = p.text;
    prog.querySelector('.wbar > div').style.width = `${(100 * p.share).toFixed(1)}%`;
    prog.querySelector('.wbar').setAttribute('aria-valuenow', String(Math.round(100 * p.share)));
  };
  model.on('change:error', showProgress);
  const toast = rootToast(root);
  let applying = false;  // a traitlet change from Python being applied: not echoed back
  // The view pushes its state to the traitlets only once it shows the model (drawn, legend with fractions) and
  // has applied what Python set meanwhile: a kernel busy in a cell answers this view late, and an early push
  // (the camera fit, an empty legend) would overwrite the notebook's settings.
  let ready = false, drawnOnce = false, fractionsOnce = false;
  const push = throttle(() => {
    if (applying || !ready) return;
    const st = viewer.viewState();
    model.set('camera', viewer.camera());
    model.set('visible', viewer.visibleLabels());
    model.set('slice', { axis: st.slice.axis, at: st.slice.at, on: !!st.slice.on, clip: !!st.slice.clip });
    model.save_changes();
  }, 300);
  const c0 = model.get('camera');
  const viewer = new Viewer({
    root, toast, state: c0 && c0.length === 6 ? { cam: c0 } : {}, send: (m) => model.send(m), saveLegend: () => push(), onViewChange: () => push(),
    hooks: {
      started: (m) => { root.querySelector('#sysTitle').textContent = viewer.title; },
      drawn: () => {
        root.querySelector('#sTri').textContent = `${fmtInt(viewer.scene.triangles)} triangles`;
        model.set('drawn', viewer.scene.triangles); model.save_changes();
        drawnOnce = true; becomeReady();
      },
      progress: (m) => {
        lastProgress = m; showProgress();
        if (m.fractions && Object.keys(m.fractions).length) { fractionsOnce = true; becomeReady(); }
      },
    },
  });
  model.on('msg:custom', (msg, buffers) => {
    if (msg.kind === 'frame') {
      if (!viewer.started) return;  // the middle of a stream this view joined late: its own starts with 'started'
      const b = buffers[0];  // a DataView (or ArrayBuffer) over the comm message's buffer
      const buf = b instanceof ArrayBuffer ? b : b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength);
      viewer.onBinary(buf);
    } else if (msg.kind === 'json') {
      if (msg.msg.type === 'error') toast(msg.msg.message);
      else viewer.onJson(msg.msg);
    }
  });
  const apply = (fn) => { applying = true; try { fn(); } finally { applying = false; } };
  function becomeReady() {
    if (ready || !drawnOnce || !fractionsOnce) return;
    const c = model.get('camera'), v = model.get('visible'), s = model.get('slice');
    apply(() => {
      if (c.length === 6) viewer.applyCamera(c);
      if (v.length) viewer.setVisibleLabels(v);
      if (s && Object.keys(s).length) viewer.setSliceState(s);
    });
    ready = true;
    push();
  }
  model.on('change:camera', () => {
    const c = model.get('camera');
    if (c.length === 6 && !same(c, viewer.camera())) apply(() => viewer.applyCamera(c));
  });
  model.on('change:visible', () => {
    const want = model.get('visible');
    const have = viewer.visibleLabels();
    if (want.length !== have.length || want.some((L) => !have.includes(L))) apply(() => viewer.setVisibleLabels(want));
  });
  model.on('change:slice', () => {
    const s = model.get('slice') || {};
    apply(() => viewer.setSliceState(s));
  });
  const base = () => (viewer.title.split(' ')[0] || 'basinviz').replace(/[^\w.-]+/g, '_');
  const opts = () => ({ colorOf: (l) => viewer.legend.color(l), nameOf: (l) => viewer.legend.name(l), meta: { title: viewer.title } });
  const save = (buf, name, type) => {
    const url = URL.createObjectURL(new Blob([buf], { type }));
    download(url, name);
    setTimeout(() => URL.revokeObjectURL(url), 10000);
  };
  root.querySelector('#btnFullSlice').addEventListener('click', () => {
    const q = (s) => root.querySelector(s);
    model.send({ type: 'slice_full', axis: +q('#sliceAxis').value, at: +q('#inSlice').value, res: +q('#sliceRes').value });
    q('#sliceInfo').textContent = 'computing full slice…';
  });
  root.querySelector('#btnGlb').addEventListener('click', async () => save(await modelGlb(viewer.scene, opts()), `${base()}.glb`, 'model/gltf-binary'));
  root.querySelector('#btnPly').addEventListener('click', async () => save(await modelPly(viewer.scene, opts()), `${base()}.ply`, 'application/octet-stream'));
  // a cutting plane set from Python before this view existed
  const s0 = model.get('slice');
  if (s0 && Object.keys(s0).length) viewer.setSliceState(s0);
  host.basinviz = viewer;  // automation hook (tests): the viewer of this output
  model.send({ type: 'view_ready' });
  return () => viewer.dispose();
}

export default { render };
