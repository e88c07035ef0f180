// The 2D cutting-plane panel (§4): label image from the octree preview or the full slice;
// clicking a pixel asks for the orbit of that point.
export class SlicePanel {
  constructor(canvas, legend, { root = document } = {}) {
    this.canvas = canvas;
    this.root = root;  // where the axis labels (#sliceU, …) are looked up
    this.ctx = canvas.getContext('2d');
    this.legend = legend;
    this.last = null;
    this.visible = false;
    this.onPick = null;
    canvas.addEventListener('click', (e) => {
      if (!this.last || !this.onPick) return;
      const r = canvas.getBoundingClientRect();
      const s = (e.clientX - r.left) / r.width, t = 1 - (e.clientY - r.top) / r.height;
      const { axis, at, domain } = this.last;
      const [lo, hi] = domain;
      const u = [0, 1, 2].filter(a => a !== axis);
      const p = [0, 0, 0];
      p[axis] = lo[axis] + at * (hi[axis] - lo[axis]);
      p[u[0]] = lo[u[0]] + s * (hi[u[0]] - lo[u[0]]);
      p[u[1]] = lo[u[1]] + t * (hi[u[1]] - lo[u[1]]);
      this.onPick(p);
    });
    this.clear();
  }

  /** The shown image is a full slice (not a preview) of this plane. */
  isFullAt(axis, at) { return !!this.last && !this.last.preview && this.last.axis === axis && this.last.at === at; }

  /** No slice yet: a panel-coloured placeholder saying how to get one (not a black square). */
  clear({ waiting = false } = {}) {
    this.last = null;
    const { width: w, height: h } = this.canvas, c = this.ctx;
    c.fillStyle = '#222833';
    c.fillRect(0, 0, w, h);
    c.fillStyle = '#8d98a8';
    c.font = `${Math.round(w / 17)}px system-ui, sans-serif`;
    c.textAlign = 'center'; c.textBaseline = 'middle';
    const lines = waiting ? ['computing the preview…'] : ['tick “show” for the plane’s', 'preview from the octree,', 'or compute a full slice'];
    lines.forEach((t, i) => c.fillText(t, w / 2, h / 2 + (i - (lines.length - 1) / 2) * w / 12));
  }

  /** Name the panel's axes after the system's variables (u: first in-plane axis, v: second) with their ranges. */
  setFrame({ names, domain, axis }) {
    const [lo, hi] = domain;
    const [u, v] = [0, 1, 2].filter((a) => a !== axis);
    const fmt = (x) => String(+x.toPrecision(4));
    const el = (id) => this.root.querySelector(`#${id}`);
    el('sliceU').textContent = `${names[u]} →`;
    el('sliceULo').textContent = fmt(lo[u]);
    el('sliceUHi').textContent = fmt(hi[u]);
    el('sliceV').textContent = `${fmt(lo[v])}   ${names[v]} →   ${fmt(hi[v])}`;
  }

  /** m: {axis, at, res, labels (base64 int16 or an Int16Array, rows = second in-plane axis, row 0 at the bottom),
   *  domain, preview} */
  show(m) {
    let labels = m.labels;
    if (typeof labels === 'string') {
      const raw = atob(labels);
      const bytes = new Uint8Array(raw.length);
      for (let i = 0; i < raw.length; i++) bytes[i] = raw.charCodeAt(i);
      labels = new Int16Array(bytes.buffer);
    }
    this.last = { ...m, labels };
    this.redraw();
  }

  redraw() {
    const m = this.last;
    if (!m) return;
    const n = m.res;
    if (this.canvas.width !== n) { this.canvas.width = n; this.canvas.height = n; }
    const img = this.ctx.createImageData(n, n);
    const lut = new Map();
    const rgb = (label) => {
      let c = lut.get(label);
      if (!c) {
        const st = this.legend.style(label);
        const h = st.color.replace('#', '');
        c = [parseInt(h.slice(0, 2), 16), parseInt(h.slice(2, 4), 16), parseInt(h.slice(4, 6), 16), st.visible ? 255 : 40];
        lut.set(label, c);
      }
      return c;
    };
    for (let j = 0; j < n; j++) {
      const y = n - 1 - j;
      for (let i = 0; i < n; i++) {
        const c = rgb(m.labels[j * n + i]);
        const o = 4 * (y * n + i);
        img.data[o] = c[0]; img.data[o + 1] = c[1]; img.data[o + 2] = c[2]; img.data[o + 3] = c[3];
      }
    }
    this.ctx.putImageData(img, 0, 0);
  }
}
