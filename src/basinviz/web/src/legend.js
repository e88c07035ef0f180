// The basin legend: one row per label (attractors and special regions), colour, volume fraction,
// visibility and opacity. Smaller basins are opaque and larger ones transparent by default (§6).
// The user's choices go into the URL state at once, so a link or a reload keeps them.
import { patchState } from './urlstate.js';
import { throttle } from './util.js';
import { outsideDomain } from './geometry.js';

// names and help texts of the special regions; their colours, like the basins', come from the server's one
// palette (basinviz/palette.py, in the 'hello' message): the same in the PNG and GLB exports
const SPECIAL = {
  '-1': { name: 'diverged', help: 'orbits that left the admissible box or grew without bound' },
  '-2': { name: 'unresolved', help: 'orbits that reached no known attractor within the iteration budget (max_iter)' },
  '-4': { name: 'not defined (junction)',
    help: 'where three or more basins meet inside one lattice cell, the cell\'s corner labels do not decide which '
      + 'basin owns the part around the junction (Wallisch 2000, §2.2 general cells); that part is drawn as this '
      + 'region. It shrinks as the refinement gets finer; it is not a basin and has no volume fraction.' },
};
const LARGE = 0.15;         // volume fraction above which a basin is transparent by default
const LARGE_OPACITY = 0.28;

export class Legend {
  /** `save(userChoices)`: keeps the user's choices (default: the page URL's state). */
  constructor(tbody, onChange, { save = (o) => patchState({ legend: o }) } = {}) {
    this.tbody = tbody;
    // rows of drawn regions that are not basins (no volume fraction) go below the basins, in the tfoot
    this.tfoot = tbody.parentElement && tbody.parentElement.createTFoot ? tbody.parentElement.createTFoot() : tbody;
    this.onChange = onChange;
    this.attractors = [];
    this.palette = { basins: ['#888888'], special: {} };
    this.fractions = {};
    this.user = {};  // label -> {visible, opacity} set by the user
    this.rows = new Map();
    // labels drawn but neither in the catalog nor in the volume fractions (-4, the not-defined region of
    // junction cells, §2.2): they get a row too, so every surface on the screen can be found and hidden
    this.extra = new Set();
    this.domain = null;  // [lo, hi]: an attractor outside it is named so
    this.renderSoon = false;
    this.saveSoon = throttle(() => save(this.urlState()), 250);
  }

  userChanged() { this.onChange(); this.saveSoon(); }

  reset() { this.attractors = []; this.fractions = {}; this.extra.clear(); this.render(); }

  /** The server's palette `{basins: ['#rrggbb', …], special: {'-1': '#rrggbb', …}}`. */
  setPalette(p) { if (p && p.basins && p.basins.length) { this.palette = p; this.render(); this.onChange(); } }

  setCatalog(atts) { this.attractors = atts; this.render(); this.onChange(); }

  /** The domain box `[lo, hi]`: attractors with every point outside it are named "outside the domain". */
  setDomain(domain) { this.domain = domain; if (this.attractors.length) this.render(); }

  /** Whether every point of attractor `a` lies outside the domain box. */
  outside(a) {
    return !!(this.domain && a.points && a.points.length && a.points.every((p) => outsideDomain(p, this.domain)));
  }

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
    for (const k of this.extra) s.add(k);
    return [...s].sort((a, b) => (a < 0) - (b < 0) || a - b);
  }

  color(label) {
    const a = this.attractors.find(x => x.id === label);
    if (a) return a.color;
    const sp = this.palette.special[String(label)];
    if (sp) return sp;
    const b = this.palette.basins;
    return b[((label % b.length) + b.length) % b.length];
  }

  name(label) {
    const a = this.attractors.find(x => x.id === label);
    if (a) return (a.description || describe(a)) + (this.outside(a) ? ' · outside the domain' : '');
    return (SPECIAL[String(label)] || { name: `label ${label}` }).name;
  }

  defaultOpacity(label) { return (this.fractions[String(label)] || 0) > LARGE ? LARGE_OPACITY : 1; }

  isBasin(label) { return this.attractors.some(a => a.id === label) || String(label) in this.fractions; }

  /** Someone draws `label`: give it a row (on the next tick) if it has none. */
  note(label) {
    if (label === -3 || this.rows.has(label) || this.extra.has(label) || this.isBasin(label)) return;
    this.extra.add(label);
    if (!this.renderSoon) {
      this.renderSoon = true;
      setTimeout(() => { this.renderSoon = false; this.render(); }, 0);
    }
  }

  style(label) {
    this.note(label);
    const u = this.user[label] || {};
    return {
      color: this.color(label),
      opacity: u.opacity ?? this.defaultOpacity(label),
      visible: u.visible ?? true,
    };
  }

  render() {
    this.tbody.innerHTML = '';
    if (this.tfoot !== this.tbody) this.tfoot.innerHTML = '';
    this.rows.clear();
    for (const label of this.labels()) {
      const tr = document.createElement('tr');
      tr.dataset.label = String(label);
      const st = this.style(label);
      tr.innerHTML = `<td><span class="swatch" title="show / hide"></span></td><td class="name"></td><td class="vol"></td>` +
        `<td><input type="range" min="0" max="1" step="0.05" title="opacity"></td>`;
      const sw = tr.querySelector('.swatch');
      sw.style.background = st.color;
      const nm = tr.querySelector('.name');
      nm.textContent = this.name(label);
      const att = this.attractors.find((x) => x.id === label);
      const help = (SPECIAL[String(label)] && SPECIAL[String(label)].help) || (att && this.outside(att)
        ? 'this attractor lies outside the domain box: its basin is drawn, the attractor is shown hollow with a '
          + 'dashed line to the nearest point of the box' : '');
      if (help) { nm.title = help; nm.classList.add('help'); }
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
      (this.isBasin(label) ? this.tbody : this.tfoot).appendChild(tr);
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

  /** The shown labels as figure legend rows: [{label, color, name, fraction}] (basins first). */
  figureRows() {
    const order = (L) => (L >= 0 ? L : 1000 - L);  // basins, then diverged, unresolved, not defined
    return this.labels().filter((L) => this.style(L).visible).sort((a, b) => order(a) - order(b)).map((L) => ({
      label: L, color: this.color(L), name: this.name(L), fraction: this.fractions[String(L)],
    }));
  }

  urlState() {
    const o = {};
    for (const [k, v] of Object.entries(this.user)) o[k] = v;
    return o;
  }

  restore(o) { this.user = { ...o }; }
}

function describe(a) {
  // coordinates that are zero up to round-off (an orbit converging to 0 stops at 1e-266 or so) print as 0
  const pt = (a.points && a.points[0]) || null;
  const scale = pt ? Math.max(1, ...pt.map(v => Math.abs(+v))) : 1;
  const p = pt ? pt.map(v => (Math.abs(+v) < 1e-9 * scale ? '0' : (+v).toPrecision(4))).join(', ') : '';
  if (a.kind === 'fixed point') return `fixed point (${p})`;
  if (a.kind === 'cycle') return `${a.period}-cycle through (${p})`;
  return `${a.kind} near (${p})`;
}
