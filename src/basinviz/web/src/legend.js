// The basin legend: one row per label (attractors and special regions), colour, volume fraction,
// visibility and opacity. Smaller basins are opaque and larger ones transparent by default (§6).
// The user's choices go into the URL state at once, so a link or a reload keeps them.
import { patchState } from './urlstate.js';
import { throttle } from './util.js';

const SPECIAL = {
  '-1': { name: 'diverged', color: '#8f9bb3' },
  '-2': { name: 'unresolved', color: '#f2f2f2' },
  '-4': { name: 'not defined (junction)', color: '#6d6d6d' },
};
const LARGE = 0.15;         // volume fraction above which a basin is transparent by default
const LARGE_OPACITY = 0.28;

export class Legend {
  constructor(tbody, onChange) {
    this.tbody = tbody;
    this.onChange = onChange;
    this.attractors = [];
    this.fractions = {};
    this.user = {};  // label -> {visible, opacity} set by the user
    this.rows = new Map();
    this.saveSoon = throttle(() => patchState({ legend: this.urlState() }), 250);
  }

  userChanged() { this.onChange(); this.saveSoon(); }

  reset() { this.attractors = []; this.fractions = {}; this.render(); }

  setCatalog(atts) { this.attractors = atts; this.render(); this.onChange(); }

  setFractions(fr) {
    const changedClass = Object.keys(fr).some(k => ((fr[k] > LARGE) !== ((this.fractions[k] || 0) > LARGE)));
    const newLabel = Object.keys(fr).some(k => !(k in this.fractions));
    this.fractions = fr;
    if (newLabel) this.render(); else this.updateFractions();
    if (changedClass || newLabel) this.onChange();
  }

  labels() {
    const s = new Set(this.attractors.map(a => a.id));
    for (const k of Object.keys(this.fractions)) if (+k !== -3) s.add(+k);
    return [...s].sort((a, b) => (a < 0) - (b < 0) || a - b);
  }

  color(label) {
    const a = this.attractors.find(x => x.id === label);
    if (a) return a.color;
    return (SPECIAL[String(label)] || { color: '#aaaaaa' }).color;
  }

  name(label) {
    const a = this.attractors.find(x => x.id === label);
    if (a) return a.description || describe(a);
    return (SPECIAL[String(label)] || { name: `label ${label}` }).name;
  }

  defaultOpacity(label) { return (this.fractions[String(label)] || 0) > LARGE ? LARGE_OPACITY : 1; }

  style(label) {
    const u = this.user[label] || {};
    return {
      color: this.color(label),
      opacity: u.opacity ?? this.defaultOpacity(label),
      visible: u.visible ?? true,
    };
  }

  render() {
    this.tbody.innerHTML = '';
    this.rows.clear();
    for (const label of this.labels()) {
      const tr = document.createElement('tr');
      tr.dataset.label = String(label);
      const st = this.style(label);
      tr.innerHTML = `<td><span class="swatch" title="show / hide"></span></td><td class="name"></td><td class="vol"></td>` +
        `<td><input type="range" min="0" max="1" step="0.05" title="opacity"></td>`;
      const sw = tr.querySelector('.swatch');
      sw.style.background = st.color;
      tr.querySelector('.name').textContent = this.name(label);
      const op = tr.querySelector('input');
      op.value = String(st.opacity);
      sw.addEventListener('click', () => {
        const u = (this.user[label] ||= {});
        u.visible = !(u.visible ?? true);
        this.updateRow(label);
        this.userChanged();
      });
      op.addEventListener('input', () => {
        (this.user[label] ||= {}).opacity = +op.value;
        this.userChanged();
      });
      this.tbody.appendChild(tr);
      this.rows.set(label, tr);
      this.updateRow(label);
    }
    this.updateFractions();
  }

  updateRow(label) {
    const tr = this.rows.get(label);
    if (!tr) return;
    const st = this.style(label);
    tr.classList.toggle('hidden', !st.visible);
    tr.querySelector('.swatch').classList.toggle('hidden', !st.visible);
    tr.querySelector('input').value = String(st.opacity);
  }

  updateFractions() {
    for (const [label, tr] of this.rows) {
      const f = this.fractions[String(label)];
      tr.querySelector('.vol').textContent = f === undefined ? '–' : `${(100 * f).toFixed(f < 0.01 ? 2 : 1)} %`;
      if (!(this.user[label] && this.user[label].opacity !== undefined)) tr.querySelector('input').value = String(this.defaultOpacity(label));
    }
  }

  urlState() {
    const o = {};
    for (const [k, v] of Object.entries(this.user)) o[k] = v;
    return o;
  }

  restore(o) { this.user = { ...o }; }
}

function describe(a) {
  const p = (a.points && a.points[0]) ? a.points[0].map(v => (+v).toPrecision(4)).join(', ') : '';
  if (a.kind === 'fixed point') return `fixed point (${p})`;
  if (a.kind === 'cycle') return `${a.period}-cycle through (${p})`;
  return `${a.kind} near (${p})`;
}
