// The basin viewer, independent of the transport (§3.2, §5): fed the messages a session sends — JSON control
// messages (`onJson`) and binary codec frames (`onBinary`), whether they come over the web app's WebSocket, from
// a one-file figure's stored frames or over a notebook widget's comm — it decodes the stream (a decoder with the
// decode worker's protocol, decode_core.js), draws the model (scene.js), and drives the legend, the view options
// and the cutting plane. What it asks of the sender (slice previews, orbits, the view direction) goes to `send`.
//
// Markup: the elements of viewer_markup.js (or the web app's index.html), looked up by id inside `root`.
import { BasinScene } from './scene.js';
import { InlineDecoder } from './decode_core.js';
import { Legend } from './legend.js';
import { composeFigure } from './figure.js';
import { SlicePanel } from './slice.js';
import { throttle } from './util.js';

/** Trigger a download of `href` (a URL or data: URL) as `name`. */
export function download(href, name) {
  const a = document.createElement('a');
  a.href = href; a.download = name;
  document.body.appendChild(a); a.click(); a.remove();
}

export class Viewer {
  /** root: element holding the markup; send(msg): requests to the model's source; makeDecoder(): an object with
   *  the Worker interface (default: the in-page decoder); toast(text, kind); state: the initial view state
   *  (viewState()'s shape); onViewChange({camera}): a view option or (camera: true, often) the camera changed; hooks: {started(m), progress(m), catalog(m), drawn()} called after the viewer handled the message;
   *  ack: send {type:'ack', generation, stream, frames} after each frame the decoder applied (the server's flow
   *  control, docs/PROTOCOL.md: with it, refinement waits for a page whose decoder falls behind). */
  constructor({ root = document, send = () => {}, makeDecoder = () => new InlineDecoder(), toast = () => {}, state = {},
    onViewChange = () => {}, hooks = {}, saveLegend = null, ack = false } = {}) {
    this.root = root;
    this.$ = (sel) => root.querySelector(sel);
    this.send = send;
    this.toast = toast;
    this.hooks = hooks;
    this.onViewChange = onViewChange;
    this.state = state;
    const $ = this.$;
    this.scene = new BasinScene($('#gl'));
    const legendOpts = saveLegend ? { save: saveLegend } : undefined;
    this.legend = new Legend($('#legend tbody'), () => { this.scene.applyStyle(); this.refreshSliceImage(); }, legendOpts);
    this.scene.style = (label) => this.legend.style(label);
    this.slice = new SlicePanel($('#slice2d'), this.legend, { root });
    this.title = '';
    this.generation = 0;
    this.started = false;
    this.bytesReceived = 0;
    this.progress = { level: 0, classified: 0, triangles: 0, done: false };
    this.domainKey = '';
    this.lastBuild = 0;
    this.resyncing = false;
    // the codec stream this page decodes (the number sent with 'started' / 'reset') and how many of its frames
    // arrived: a page that lost its connection asks the server to resume from there (server: Session.reattach)
    this.streamNo = 0;
    this.streamFrames = 0;
    // flow control (server/flow.py): frames of this stream the decoder applied, acknowledged when `ack`
    this.ack = ack;
    this.streamBase = 0;    // wk.posted when this stream began (frame seqs are numbered across streams)
    this.streamApplied = 0;
    this.acksSent = 0;
    this.timing = { firstFrame: null, firstSurface: null };
    this.worker = makeDecoder();
    this.wk = {
      stream: 0,          // current stream id (one per 'started' / 'reset')
      posted: 0,          // seq of the last frame posted (frames are numbered across streams)
      processed: 0,       // seq of the last frame the decoder has processed (any stream)
      changesSeq: 0,      // seq of the last frame of this stream that changed the model
      builtSeq: 0,        // seq of the last frame included in the latest model received for this stream
      drawnSeq: 0,        // ... and drawn
      needBuild: false,   // build even without new changes (the model was replaced by a reset)
      inFlight: false,    // a build request is out (at most one)
      pending: null,      // a model received from the decoder, drawn in the next animation frame
      triangles: 0,       // the decoder's model (ahead of what is drawn)
      stale: 0,           // messages of older streams dropped
      builds: 0, errors: 0, dead: false,
      decodeMs: 0, decodeMaxMs: 0, buildMs: 0, buildMaxMs: 0,   // decoder time (this page), for the record
    };
    this.wireDecoder();
    this.newStream();  // frames before the first 'started' decode as they did with the initial Decoder
    this.wireControls();
    if (state.legend) this.legend.restore(state.legend);
    this.requestPreview = throttle(() => {
      if (!this.started) return;
      this.send({ type: 'slice_preview', axis: +$('#sliceAxis').value, at: +$('#inSlice').value, res: 256 });
    }, 80);
    this.alive = true;
    const loop = (now) => { if (!this.alive) return; this.frame(now); requestAnimationFrame(loop); };
    requestAnimationFrame(loop);
  }

  /** Stop drawing and free the GPU resources (a notebook view that goes away). */
  dispose() {
    this.alive = false;
    this.scene.clearModel();
    this.scene.renderer.dispose();
    if (this.worker.terminate) this.worker.terminate();
  }

  // ------------------------------------------------------------- the codec stream
  // Geometry frames are one codec stream per generation (server: codec.ChangesEncoder): each frame continues the
  // decoder state of the previous one, so every binary frame goes, in order, to the decoder's one Decoder — none
  // may be skipped except while resyncing. A fresh stream (new Decoder and model) starts on 'started' (new
  // generation) and on 'reset' (the source resets its encoder before the snapshot). Every decoder message names
  // its stream: results of an older stream are dropped here.
  newStream() {
    const wk = this.wk;
    wk.stream++;
    this.worker.postMessage({ type: 'stream', stream: wk.stream, generation: this.generation });
    wk.changesSeq = wk.builtSeq = wk.drawnSeq = wk.posted;
    wk.inFlight = false; wk.pending = null; wk.triangles = 0;
    this.streamBase = wk.posted; this.streamApplied = 0;
  }

  onBinary(buf) {
    this.bytesReceived += buf.byteLength;
    if (this.resyncing || !this.wk.stream) return;  // frames before the source's reset refer to the dropped model
    this.streamFrames++;
    this.worker.postMessage({ type: 'frame', stream: this.wk.stream, seq: ++this.wk.posted, buf }, [buf]);
  }

  lostSync(why, { internal = false } = {}) {
    // a frame the decoder cannot decode or apply: ask for the whole model again instead of drawing garbage
    // (the rest of this stream is useless to the decoder: frames are dropped until the source's 'reset')
    this.wk.errors++;
    const text = `lost sync with the server model (${why}); resynchronising`;
    if (internal) { console.error(`decode worker: ${why}`); this.toast(`decode worker error: ${why}; resynchronising`); }
    else { console.warn(text); this.toast(text, 'info'); }
    this.wk.inFlight = false;
    if (!this.resyncing) { this.resyncing = true; this.send({ type: 'resync' }); }
  }

  wireDecoder() {
    const wk = this.wk, worker = this.worker;
    worker.onmessage = (ev) => {
      const m = ev.data;
      if (m.seq !== undefined && m.type !== 'model') wk.processed = Math.max(wk.processed, m.seq);
      if (m.stream !== wk.stream) { wk.stale++; return; }
      switch (m.type) {
        case 'applied':
          this.streamApplied = m.seq - this.streamBase;
          if (this.ack && !this.resyncing) {
            this.acksSent++;
            this.send({ type: 'ack', generation: this.generation, stream: this.streamNo, frames: this.streamApplied });
          }
          wk.triangles = m.triangleCount;
          wk.decodeMs += m.ms; wk.decodeMaxMs = Math.max(wk.decodeMaxMs, m.ms);
          if (m.building) wk.inFlight = true;  // the decoder builds the first surface unasked: a model follows
          if (m.changes) {
            wk.changesSeq = m.seq;
            if (this.timing.firstFrame === null) this.timing.firstFrame = performance.now();
          }
          break;
        case 'error':
          if (m.stack) console.debug(m.stack);
          this.lostSync(m.message, { internal: !m.codec });
          break;
        case 'model':
          wk.inFlight = false;
          if (!m.skipped && !this.resyncing && (wk.pending === null || m.seq >= wk.pending.seq)) {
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
      if (ev.message) {  // an uncaught error inside the decoder: its state is unknown, start the stream again
        this.lostSync(`${ev.message} (${ev.filename || 'decode_worker.js'}:${ev.lineno || '?'})`, { internal: true });
        return;
      }
      // the worker script did not load (a plain Event): nothing can be decoded, a resync would not help
      wk.dead = true;
      const why = 'decode worker failed to load (static/decode_worker.js missing or invalid: run make); no surfaces can be shown';
      console.error(why);
      this.toast(why);
    };
    worker.onmessageerror = () => this.lostSync('a worker message could not be deserialised', { internal: true });
  }

  /** The decoder has everything posted, and the drawn model includes every change of the stream. */
  modelSettled() {
    const wk = this.wk;
    return !this.resyncing && !wk.dead && wk.stream > 0 && wk.processed >= wk.posted && !wk.needBuild && !wk.inFlight
      && wk.pending === null && wk.drawnSeq >= wk.changesSeq;
  }

  // ------------------------------------------------------------- control messages
  onJson(m) {
    const $ = this.$, h = this.hooks;
    switch (m.type) {
      case 'hello':
        this.legend.setPalette(m.palette);
        break;
      case 'started': {
        this.generation = m.generation; this.started = true; this.streamNo = m.stream || 0; this.streamFrames = 0;
        this.bytesReceived = 0; this.resyncing = false;
        this.newStream(); this.wk.needBuild = true;
        this.scene.clearModel();
        const key = JSON.stringify([m.system, m.domain]);
        const first = this.domainKey === '';
        const cam = this.state.cam;
        this.scene.setDomain(m.domain, m.max_level, { fit: first ? !cam : key !== this.domainKey, names: m.variables });
        this.legend.setDomain(m.domain);
        if (first && cam) this.applyCamera(cam);
        this.domainKey = key;
        this.placeSlice();  // the plane is a fraction of the domain: into this run's box (also when only clipping)
        this.legend.reset(m.special);
        this.title = `${m.system} · ${Object.entries(m.params || {}).map(([k, v]) => `${k}=${+(+v).toFixed(4)}`).join(' ')}`;
        this.progress = { level: 0, classified: 0, triangles: 0, done: false };
        this.slice.clear();
        if (this.slice.visible) this.requestPreview();
        if (h.started) h.started(m);
        break;
      }
      case 'reset':
        if (m.generation !== this.generation) break;
        this.resyncing = false; this.streamNo = m.stream || 0; this.streamFrames = 0;
        this.newStream(); this.wk.needBuild = true;
        break;
      case 'catalog':
        this.legend.setCatalog(m.attractors);
        this.scene.setGlyphs(m.attractors, (id) => this.legend.color(id));
        this.scene.setGlyphsVisible($('#showGlyphs').checked);
        if (h.catalog) h.catalog(m);
        break;
      case 'progress':
        if (m.generation !== undefined && m.generation !== this.generation) break;
        this.progress = m;
        this.legend.setFractions(m.fractions || {});
        if (h.progress) h.progress(m);
        break;
      case 'slice':
        this.slice.show(m);
        this.scene.setSlice({ axis: m.axis, at: m.at, canvas: this.slice.canvas, visible: this.slice.visible });
        $('#sliceInfo').textContent = m.preview ? `preview from the octree (${m.res}², no new classifications)`
          : (m.complete ? `full slice ${m.res}² computed` : `computing full slice… rows ${m.rows[1]}/${m.res}`);
        break;
      case 'orbit':
        this.scene.setOrbit(m.points, this.legend.color(m.label));
        this.toast(`orbit of (${m.start.map(v => v.toFixed(3)).join(', ')}): ${m.points.length} points → ${this.legend.name(m.label)}`, 'info');
        break;
      default:
        break;
    }
  }

  // ------------------------------------------------------------- view controls
  refreshSliceImage() {
    this.slice.redraw();
    const l = this.slice.last;
    if (l) this.scene.setSlice({ axis: l.axis, at: l.at, canvas: this.slice.canvas, visible: this.slice.visible });
  }

  sliceCoord() {
    const $ = this.$, a = +$('#sliceAxis').value, [lo, hi] = this.scene.domain;
    return lo[a] + (+$('#inSlice').value) * (hi[a] - lo[a]);
  }

  /** The cutting / clip plane and its readout (a domain coordinate) from the controls. */
  placeSlice() {
    const $ = this.$, scene = this.scene;
    $('#oSlice').textContent = this.sliceCoord().toFixed(4);
    const axis = +$('#sliceAxis').value, names = scene.names || ['x', 'y', 'z'], [lo, hi] = scene.domain;
    [...$('#sliceAxis').options].forEach((o, k) => { o.textContent = names[k]; });
    $('#sliceName').textContent = names[axis];
    $('#sliceRange').textContent = `in [${+lo[axis].toPrecision(4)}, ${+hi[axis].toPrecision(4)}]`;
    const box = $('#numSlice');
    if (document.activeElement !== box) { box.value = String(+this.sliceCoord().toPrecision(6)); box.classList.remove('bad'); }
    this.slice.setFrame({ names, domain: scene.domain, axis });
    scene.setSlice({ axis, at: +$('#inSlice').value, canvas: this.slice.canvas, visible: this.slice.visible });
  }

  sliceChanged() {
    const $ = this.$;
    this.placeSlice();
    // a full slice of this very plane stays (ticking 'show' or 'clip' does not replace it by a preview)
    if (!this.slice.isFullAt(+$('#sliceAxis').value, +$('#inSlice').value)) {
      if (this.slice.visible && !this.slice.last) this.slice.clear({ waiting: true });
      this.requestPreview();
    }
    this.onViewChange();
  }

  /** Set the cutting plane: {axis 0-2, at (fraction of the domain), on, clip, caps} (fields left out stay). */
  setSliceState({ axis, at, on, clip, caps } = {}) {
    const $ = this.$;
    if (axis !== undefined) $('#sliceAxis').value = String(axis);
    if (at !== undefined) $('#inSlice').value = String(at);
    if (on !== undefined) { $('#sliceOn').checked = !!on; this.slice.visible = !!on; }
    if (clip !== undefined) { $('#clipOn').checked = !!clip; this.scene.setClip(!!clip); }
    if (caps !== undefined) { $('#capsOn').checked = !!caps; this.scene.setCaps(!!caps); }
    this.sliceChanged();
  }

  wireControls() {
    const $ = this.$, scene = this.scene, state = this.state;
    /** The number box: an exact position (domain coordinate); outside the domain it is refused and says so. */
    $('#numSlice').addEventListener('change', () => {
      const box = $('#numSlice'), a = +$('#sliceAxis').value, [lo, hi] = scene.domain, v = Number(box.value);
      const name = (scene.names || ['x', 'y', 'z'])[a];
      if (box.value.trim() === '' || !Number.isFinite(v) || v < lo[a] || v > hi[a]) {
        box.classList.add('bad');
        this.toast(`${name} = ${box.value || '(empty)'} is outside the domain [${lo[a]}, ${hi[a]}]; the plane stays at ${+this.sliceCoord().toPrecision(6)}`);
        return;
      }
      box.classList.remove('bad');
      $('#inSlice').value = String((v - lo[a]) / (hi[a] - lo[a]));
      this.sliceChanged();
      box.blur();
    });
    if (state.slice) {
      $('#sliceAxis').value = String(state.slice.axis); $('#inSlice').value = String(state.slice.at);
      $('#sliceOn').checked = !!state.slice.on; $('#clipOn').checked = !!state.slice.clip;
      if (state.slice.caps !== undefined) $('#capsOn').checked = !!state.slice.caps;
      if (state.slice.res && $('#sliceRes')) $('#sliceRes').value = String(state.slice.res);
    }
    if (state.glyphs !== undefined) $('#showGlyphs').checked = !!state.glyphs;
    this.slice.visible = $('#sliceOn').checked;
    scene.setClip($('#clipOn').checked);
    scene.setCaps($('#capsOn').checked);
    $('#inSlice').addEventListener('input', () => this.sliceChanged());
    $('#sliceAxis').addEventListener('change', () => this.sliceChanged());
    $('#sliceOn').addEventListener('change', () => { this.slice.visible = $('#sliceOn').checked; this.sliceChanged(); });
    $('#clipOn').addEventListener('change', () => { scene.setClip($('#clipOn').checked); this.sliceChanged(); });
    $('#capsOn').addEventListener('change', () => { scene.setCaps($('#capsOn').checked); this.onViewChange(); });
    $('#btnSlicePng').addEventListener('click', () => download(this.slice.canvas.toDataURL('image/png'), 'basinviz-slice.png'));
    this.slice.onPick = (p) => this.send({ type: 'pick', point: p, steps: 600 });

    $('#boundaryMode').value = state.boundary || 'on';
    scene.setBoundaryMode($('#boundaryMode').value);
    $('#boundaryMode').addEventListener('change', () => { scene.setBoundaryMode($('#boundaryMode').value); this.onViewChange(); });
    if (state.axes !== undefined) $('#showAxes').checked = !!state.axes;
    scene.setAxesVisible($('#showAxes').checked);
    $('#showGlyphs').addEventListener('change', () => { scene.setGlyphsVisible($('#showGlyphs').checked); this.onViewChange(); });
    $('#showAxes').addEventListener('change', () => { scene.setAxesVisible($('#showAxes').checked); this.onViewChange(); });
    $('#btnShot').addEventListener('click', () => { scene.render(); download(scene.canvas.toDataURL('image/png'), 'basinviz.png'); });
    $('#btnFigure').addEventListener('click', () => {
      const [width, height] = $('#figSize').value.split('x').map(Number);
      download(this.figurePng(width, height).toDataURL('image/png'), 'basinviz-figure.png');
    });

    // click (not drag) on a surface -> orbit of that point
    let down = null;
    scene.canvas.addEventListener('pointerdown', (e) => { down = [e.clientX, e.clientY]; });
    scene.canvas.addEventListener('pointerup', (e) => {
      if (!down || Math.hypot(e.clientX - down[0], e.clientY - down[1]) > 4 || e.button !== 0) return;
      const p = scene.pick(e.clientX, e.clientY);
      if (p) this.send({ type: 'pick', point: p, steps: 600 });
    });
    // camera -> selective refinement follows the view (§3.2)
    const sendView = throttle(() => this.send({ type: 'view', dir: scene.viewDir() }), 250);
    scene.controls.addEventListener('change', () => { sendView(); this.onViewChange({ camera: true }); });
  }

  /** The figure PNG canvas (figure.js) at width × height. */
  figurePng(width, height) {
    return composeFigure({ width, height, title: this.title, rows: this.legend.figureRows(),
      renderView: (w, h) => this.scene.renderImage(w, h) });
  }

  applyCamera(c) {
    const scene = this.scene;
    scene.camera.position.set(c[0], c[1], c[2]);
    scene.controls.target.set(c[3], c[4], c[5]);
    scene.controls.update();
    scene.invalidate();
  }

  camera() {
    const p = this.scene.camera.position, t = this.scene.controls.target;
    return [p.x, p.y, p.z, t.x, t.y, t.z].map(v => +v.toFixed(4));
  }

  /** The view state: {cam, slice: {axis, at, on, clip, caps, res}, boundary, glyphs, axes, legend}. */
  viewState() {
    const $ = this.$;
    return {
      cam: this.camera(),
      slice: { axis: +$('#sliceAxis').value, at: +$('#inSlice').value, on: $('#sliceOn').checked ? 1 : 0,
        clip: $('#clipOn').checked ? 1 : 0, caps: $('#capsOn').checked ? 1 : 0, ...($('#sliceRes') ? { res: +$('#sliceRes').value } : {}) },
      boundary: $('#boundaryMode').value,
      glyphs: $('#showGlyphs').checked ? 1 : 0,
      axes: $('#showAxes').checked ? 1 : 0,
      legend: this.legend.urlState(),
    };
  }

  /** Labels shown (the legend's visible rows). */
  visibleLabels() { return this.legend.labels().filter((L) => this.legend.style(L).visible); }

  /** Show exactly `labels` (others hidden); opacities stay. */
  setVisibleLabels(labels) {
    const want = new Set(labels.map(Number));
    for (const L of this.legend.labels()) {
      const u = (this.legend.user[L] ||= {});
      u.visible = want.has(L);
      this.legend.updateRow(L);
    }
    this.legend.onChange();
  }

  stats() {
    return { triangles: this.wk.triangles, bytesReceived: this.bytesReceived, level: this.progress.level || 0,
      classified: this.progress.classified || 0, done: !!this.progress.done && this.modelSettled(),
      generation: this.generation, drawn: this.scene.triangles };
  }

  // ------------------------------------------------------------- render loop
  frame(now) {
    // ask the decoder for the model's label groups (at most one build in flight, none while a model waits to be
    // drawn, throttled as the model grows)
    const wk = this.wk;
    const dirty = wk.needBuild || wk.changesSeq > wk.builtSeq;
    if (dirty && !wk.inFlight && wk.pending === null && !this.resyncing && now - this.lastBuild > Math.min(600, 60 + wk.triangles / 4000)) {
      this.lastBuild = now; wk.inFlight = true; wk.needBuild = false;
      this.worker.postMessage({ type: 'build', stream: wk.stream });
    }
    const m = wk.pending;
    // a model is drawn when the scene takes one (a slow rasteriser's frames are spaced: scene.takesModel); the
    // first surface and a model after a reset at once
    if (m && (this.scene.triangles === 0 || this.scene.takesModel(now))) {
      wk.pending = null;
      this.scene.setModel(m);
      wk.drawnSeq = m.seq;
      if (this.timing.firstSurface === null && this.scene.triangles > 0) this.timing.firstSurface = performance.now();
      if (this.hooks.drawn) this.hooks.drawn();
    }
    this.scene.frame(now);
  }
}
