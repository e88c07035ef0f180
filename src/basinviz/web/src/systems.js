// System panel: built-in picker with validated parameters and domain, and the custom-system editor
// (the expression language of docs/SYSTEMS.md; the server checks it and errors are shown inline).
import { $ } from './util.js';

const SAMPLE = `# a map with up to eight stable fixed points near (±1, ±1, ±1)
x' = x + h*(x - x**3 - a*y)
y' = y + h*(y - y**3 - a*z)
z' = z + h*(z - z**3 - a*x)`;
const SAMPLE_PARAMS = 'h = 0.3, a = 0.2';
/** Classifier settings of the form (docs/CLASSIFY.md): input id, name, integer?; empty = the system's default. */
export const CLASSIFIER = [['#inMaxIter', 'max_iter', true], ['#inCheckEvery', 'check_every', true],
  ['#inTol', 'tol', false], ['#inDt', 'dt', false]];
const DEFAULT_CUSTOM_DOMAIN = [[-1.5, -1.5, -1.5], [1.5, 1.5, 1.5]];

export class SystemPanel {
  constructor({ state, onStart }) {
    this.state = state;
    this.onStart = onStart;
    this.systems = [];
    this.values = {};
    this.mode = state.mode || 'builtin';
    this.pendingStart = false;
    $('#customEq').value = state.custom?.eq ?? SAMPLE;
    $('#customParams').value = state.custom?.params ?? SAMPLE_PARAMS;
    $('#customKind').value = state.custom?.kind ?? 'map';
    this.customDomain = state.customDomain || null;
    for (const [id, name] of CLASSIFIER) {
      const inp = $(id);
      if (state.classifier?.[name] !== undefined) inp.value = String(state.classifier[name]);
      inp.addEventListener('input', () => this.validate());
    }
    $('#tabBuiltin').addEventListener('click', () => this.setMode('builtin'));
    $('#tabCustom').addEventListener('click', () => this.setMode('custom'));
    $('#btnStart').addEventListener('click', () => this.start());
    $('#sysSelect').addEventListener('change', () => { this.values = {}; this.domain = null; this.renderParams(); this.start(); });
    $('#customEq').addEventListener('input', () => { $('#customErr').hidden = true; $('#customEq').classList.remove('bad'); });
    this.ready = fetch('/api/systems' + location.search).then(r => r.json()).then(d => {
      this.systems = d.systems;
      const sel = $('#sysSelect');
      for (const s of this.systems) {
        const o = document.createElement('option');
        o.value = s.name; o.textContent = `${s.name} (${s.kind})`;
        sel.appendChild(o);
      }
      sel.value = state.system && this.systems.some(s => s.name === state.system) ? state.system : 'game3d';
      this.values = { ...(state.params || {}) };
      this.domain = state.domain || null;
      this.renderParams();
      this.setMode(this.mode);
    });
  }

  get spec() { return this.systems.find(s => s.name === $('#sysSelect').value); }

  setMode(mode) {
    this.mode = mode;
    $('#tabBuiltin').classList.toggle('active', mode === 'builtin');
    $('#tabCustom').classList.toggle('active', mode === 'custom');
    $('#builtinPane').hidden = mode !== 'builtin';
    $('#customPane').hidden = mode !== 'custom';
    if (mode === 'custom') this.renderDomain(this.customDomain || DEFAULT_CUSTOM_DOMAIN);
    else if (mode === 'builtin' && this.spec) this.renderDomain(this.domain || this.spec.domain);
  }

  renderParams() {
    const spec = this.spec;
    const box = $('#paramBox');
    box.innerHTML = '';
    if (!spec) return;
    $('#sysDoc').textContent = spec.doc || '';
    const aliasOf = {};
    for (const [a, targets] of spec.aliases || []) for (const t of targets) aliasOf[t] = a;
    const byName = Object.fromEntries(spec.params.map(p => [p.name, p]));
    const mk = (name, p, parent) => {
      const row = document.createElement('div');
      row.className = 'param';
      row.innerHTML = `<span>${name}<small></small></span><input type="number" step="any">`;
      row.querySelector('small').textContent = `${p.doc ? p.doc.replace(/ \(set all with .*\)/, '') + ' · ' : ''}[${p.lo}, ${p.hi}]`;
      const inp = row.querySelector('input');
      inp.dataset.name = name;
      inp.min = p.lo; inp.max = p.hi;
      inp.value = String(this.values[name] ?? p.value ?? p.default);
      inp.addEventListener('input', () => this.validate());
      inp.addEventListener('change', () => {
        if (!this.validate()) return;
        this.values[name] = +inp.value;
        if (p.targets) for (const t of p.targets) { this.values[t] = +inp.value; const ti = box.querySelector(`input[data-name="${t}"]`); if (ti) ti.value = inp.value; }
        this.start();
      });
      parent.appendChild(row);
    };
    for (const [a, targets] of spec.aliases || []) {
      const p0 = byName[targets[0]];
      mk(a, { ...p0, doc: `all of ${targets.join(', ')}`, targets, value: this.values[a] ?? p0.value }, box);
    }
    let indiv = box;
    if ((spec.aliases || []).length) {
      indiv = document.createElement('details');
      indiv.innerHTML = '<summary class="doc">individual parameters</summary>';
      box.appendChild(indiv);
    }
    for (const p of spec.params) mk(p.name, p, aliasOf[p.name] ? indiv : box);
    if (this.mode === 'builtin') this.renderDomain(this.domain || spec.domain);
  }

  /** Names of the state variables of the system being edited (q1, q2, q3 for Game3D; x, y, z for custom). */
  variableNames() {
    return (this.mode === 'builtin' && this.spec?.variables) || ['x', 'y', 'z'];
  }

  renderDomain(domain) {
    const g = $('#domainInputs');
    g.innerHTML = '<span></span><span>lo</span><span>hi</span>';
    const names = this.variableNames();
    for (let a = 0; a < 3; a++) {
      const lab = document.createElement('span'); lab.textContent = names[a]; g.appendChild(lab);
      for (let s = 0; s < 2; s++) {
        const inp = document.createElement('input');
        inp.type = 'number'; inp.step = 'any'; inp.value = String(domain[s][a]);
        inp.dataset.axis = String(a); inp.dataset.side = String(s);
        inp.addEventListener('input', () => this.validate());
        g.appendChild(inp);
      }
    }
  }

  readDomain() {
    const d = [[0, 0, 0], [0, 0, 0]];
    for (const inp of $('#domainInputs').querySelectorAll('input')) d[+inp.dataset.side][+inp.dataset.axis] = +inp.value;
    return d;
  }

  /** Mark invalid inputs; return whether everything is valid. */
  validate() {
    let ok = true;
    const msgs = [];
    if (this.mode === 'builtin') {
      for (const inp of $('#paramBox').querySelectorAll('input')) {
        const v = inp.value.trim() === '' ? NaN : +inp.value;
        const bad = !Number.isFinite(v) || v < +inp.min || v > +inp.max;
        inp.classList.toggle('bad', bad);
        if (bad) { ok = false; msgs.push(`${inp.dataset.name} must be a number in [${inp.min}, ${inp.max}]`); }
      }
    }
    const inputs = [...$('#domainInputs').querySelectorAll('input')];
    for (let a = 0; a < 3; a++) {
      const lo = inputs.find(i => i.dataset.axis === String(a) && i.dataset.side === '0');
      const hi = inputs.find(i => i.dataset.axis === String(a) && i.dataset.side === '1');
      if (!lo || !hi) continue;
      const bad = !(Number.isFinite(+lo.value) && Number.isFinite(+hi.value) && lo.value !== '' && hi.value !== '' && +lo.value < +hi.value);
      lo.classList.toggle('bad', bad); hi.classList.toggle('bad', bad);
      if (bad) { ok = false; msgs.push(`domain: lo < hi needed on ${this.variableNames()[a]}`); }
    }
    for (const [id, name, integer] of CLASSIFIER) {
      const inp = $(id), t = inp.value.trim(), v = +t;
      const bad = t !== '' && !(Number.isFinite(v) && v > 0 && (!integer || Number.isInteger(v)));
      inp.classList.toggle('bad', bad);
      if (bad) { ok = false; msgs.push(`classifier setting ${name} must be a positive ${integer ? 'integer' : 'number'}`); }
    }
    this.showStartError(msgs.join('\n'));
    $('#btnStart').disabled = !ok;
    return ok;
  }

  /** The classifier settings typed in (only those set; the server applies them to the system's spec). */
  classifierSettings() {
    const out = {};
    for (const [id, name] of CLASSIFIER) { const t = $(id).value.trim(); if (t !== '') out[name] = +t; }
    return out;
  }

  parseCustomParams() {
    const text = $('#customParams').value.trim();
    const out = {};
    if (!text) return out;
    for (const part of text.split(/[,;\n]+/)) {
      if (!part.trim()) continue;
      const m = part.match(/^\s*([A-Za-z_][A-Za-z0-9_]*)\s*=\s*([-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?)\s*$/);
      if (!m) throw new Error(`parameters: cannot read "${part.trim()}" (expected name = number)`);
      out[m[1]] = +m[2];
    }
    return out;
  }

  start() {
    if (!this.systems.length) return;
    if (!this.validate()) return;
    const domain = this.readDomain();
    let msg;
    if (this.mode === 'custom') {
      let params;
      try { params = this.parseCustomParams(); $('#customParams').classList.remove('bad'); } catch (e) {
        $('#customParams').classList.add('bad'); this.showStartError(e.message); return;
      }
      msg = { type: 'start', custom: { kind: $('#customKind').value, equations: $('#customEq').value, params, domain } };
      this.customDomain = domain;
    } else {
      const spec = this.spec;
      const params = {};
      for (const inp of $('#paramBox').querySelectorAll('input')) {
        const n = inp.dataset.name;
        if (this.values[n] !== undefined) params[n] = this.values[n];
      }
      // explicit per-firm values win over aliases on the server, so send aliases only when set
      const sd = JSON.stringify(spec.domain), dd = JSON.stringify(domain);
      msg = { type: 'start', system: spec.name, params, ...(sd !== dd ? { domain } : {}) };
      this.domain = sd !== dd ? domain : null;
    }
    msg.settings = this.classifierSettings();
    this.pendingStart = true;
    $('#customErr').hidden = true;
    this.onStart(msg);
  }

  started(m) {
    this.pendingStart = false;
    this.showStartError('');
    $('#customEq').classList.remove('bad');
    $('#customErr').hidden = true;
  }

  showStartError(text) {
    const el = $('#startErr');
    el.textContent = text || '';
    el.hidden = !text;
  }

  /** An ExpressionError from the server: message, line, col (1-based) -> inline marker. */
  showExprError(m) {
    this.pendingStart = false;
    const ta = $('#customEq');
    ta.classList.add('bad');
    const box = $('#customErr');
    box.innerHTML = '';
    const lines = ta.value.split('\n');
    if (m.line) {
      const src = lines[m.line - 1] ?? '';
      const pre = document.createElement('div');
      pre.className = 'src';
      pre.textContent = `${String(m.line).padStart(3)} | ${src}`;
      box.appendChild(pre);
      if (m.col) {
        const caret = document.createElement('div');
        caret.className = 'caret';
        caret.textContent = `${' '.repeat(6 + m.col - 1)}^`;
        box.appendChild(caret);
      }
      // put the cursor at the error
      let off = 0;
      for (let i = 0; i < m.line - 1; i++) off += lines[i].length + 1;
      off += Math.max(0, (m.col || 1) - 1);
      ta.setSelectionRange(off, off + 1);
    }
    const msg = document.createElement('div');
    msg.className = 'msg';
    msg.textContent = `${m.line ? `line ${m.line}${m.col ? `, col ${m.col}` : ''}: ` : ''}${m.detail || m.message}`;
    box.appendChild(msg);
    box.hidden = false;
  }

  urlState() {
    return {
      mode: this.mode, system: $('#sysSelect').value, params: this.values, domain: this.domain,
      custom: this.mode === 'custom' ? { eq: $('#customEq').value, params: $('#customParams').value, kind: $('#customKind').value } : undefined,
      customDomain: this.mode === 'custom' ? this.readDomain() : undefined,
      classifier: this.classifierSettings(),
    };
  }
}
