// Reading aids of the 3D view: ticked axes along the domain box named after the system's variables, an
// orientation triad in the corner and a scale bar (length at the orbit target's depth).
import * as THREE from 'three';

const TEXT = '#c9d1dc';
const LINE = 0x9aa4b4;

/** About `n` round tick values in [lo, hi] (steps 1, 2, 2.5, 5 × 10^k), as the CLI figure (render.py). */
export function niceTicks(lo, hi, n = 6) {
  const span = hi - lo;
  if (!(span > 0)) return { ticks: [lo], step: 1 };
  const raw = span / Math.max(1, n - 1);
  const mag = 10 ** Math.floor(Math.log10(raw));
  const step = [1, 2, 2.5, 5, 10].map((m) => m * mag).find((s) => s >= raw * (1 - 1e-9)) || raw;
  const ticks = [];
  for (let t = Math.ceil(lo / step - 1e-9) * step; t <= hi + 1e-9 * span; t += step) {
    ticks.push(Math.abs(t) < step * 1e-6 ? 0 : t);
  }
  return { ticks, step };
}

/** A tick value as short text ('0.5', '-10', '2.5e-05'). */
export function fmtTick(v) {
  if (v === 0) return '0';
  return String(+v.toPrecision(4));
}

/** A round length near `units` (1, 2, 5 × 10^k). */
export function niceLength(units) {
  const mag = 10 ** Math.floor(Math.log10(units));
  return [1, 2, 5, 10].map((m) => m * mag).filter((s) => s <= units * 1.0001).pop() || mag;
}

/** A camera-facing text label; `height` is a fraction of the view's height (size independent of depth). */
export function textSprite(text, { height = 0.028, color = TEXT, weight = 400, attenuate = false } = {}) {
  const px = 48;
  const cv = document.createElement('canvas');
  const ctx = cv.getContext('2d');
  const font = `${weight} ${px}px "Inter", "Segoe UI", system-ui, sans-serif`;
  ctx.font = font;
  const w = Math.ceil(ctx.measureText(text).width) + 12, h = Math.ceil(px * 1.3);
  cv.width = w; cv.height = h;
  ctx.font = font;
  ctx.fillStyle = color;
  ctx.textAlign = 'center'; ctx.textBaseline = 'middle';
  ctx.fillText(text, w / 2, h / 2);
  const tex = new THREE.CanvasTexture(cv);
  tex.colorSpace = THREE.SRGBColorSpace;
  tex.minFilter = THREE.LinearFilter;
  const mat = new THREE.SpriteMaterial({ map: tex, depthTest: false, depthWrite: false, transparent: true,
    sizeAttenuation: attenuate });
  const s = new THREE.Sprite(mat);
  // without attenuation a perspective camera draws scale 1 as tall as the view is at distance 1 (fov 40°)
  const k = attenuate ? height : height * 2 * Math.tan((20 * Math.PI) / 180);
  s.scale.set((k * w) / h, k, 1);
  s.renderOrder = 20;
  s.userData.text = text;
  return s;
}

function disposeTree(obj) {
  obj.traverse((o) => {
    if (o.geometry) o.geometry.dispose();
    if (o.material) { if (o.material.map) o.material.map.dispose(); o.material.dispose(); }
  });
}

/** Three ticked axes on edges of the domain box; update(camera) moves each to the edge facing the viewer. */
export class DomainAxes {
  constructor() {
    this.group = new THREE.Group();
    this.axes = [];
    this.names = ['x', 'y', 'z'];
  }

  set(domain, names = ['x', 'y', 'z']) {
    disposeTree(this.group);
    this.group.clear();
    this.axes = [];
    this.names = names;
    const [lo, hi] = domain;
    const diag = Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
    const tick = 0.022 * diag;
    for (let a = 0; a < 3; a++) {
      const [b, c] = [0, 1, 2].filter((k) => k !== a);
      const g = new THREE.Group();
      // local frame: the axis runs along `a` at b = c = 0; ticks and labels point to +b, +c (mirrored by
      // the group's scale to whichever side is outward)
      const dir = new THREE.Vector3(); dir.setComponent(b, Math.SQRT1_2); dir.setComponent(c, Math.SQRT1_2);
      const at = (t, off) => { const p = dir.clone().multiplyScalar(off); p.setComponent(a, t); return p; };
      const seg = [at(lo[a], 0), at(hi[a], 0)];
      const { ticks } = niceTicks(lo[a], hi[a]);
      for (const t of ticks) {
        seg.push(at(t, 0), at(t, tick));
        const s = textSprite(fmtTick(t));
        s.position.copy(at(t, 2.8 * tick));
        g.add(s);
      }
      g.add(new THREE.LineSegments(new THREE.BufferGeometry().setFromPoints(seg),
        new THREE.LineBasicMaterial({ color: LINE })));
      const name = textSprite(names[a] || 'xyz'[a], { height: 0.036, weight: 600 });
      // x, y: beside the middle of the axis; z: above its top end (the side edges are often near the view's border)
      name.position.copy(a === 2 ? at(hi[a] + 2.5 * tick, 0) : at((lo[a] + hi[a]) / 2, 6.0 * tick));
      name.userData.axisName = true;
      g.add(name);
      g.userData = { a, b, c };
      this.group.add(g);
      this.axes.push(g);
    }
    this.domain = domain;
  }

  /** Put each axis on a box edge next to the viewer: the in-plane coordinates on the camera's side
   *  (x and y axes) or one each side (z axis: a silhouette edge), below the box seen from above. */
  update(camera) {
    if (!this.domain) return;
    const [lo, hi] = this.domain;
    const p = camera.position;
    const mid = (k) => (lo[k] + hi[k]) / 2;
    const near = (k) => (p.getComponent(k) < mid(k) ? -1 : 1);
    // the z axis goes on the left one of the two vertical silhouette edges (one coordinate near, one far)
    const screenX = (sx, sy) => new THREE.Vector3(sx > 0 ? hi[0] : lo[0], sy > 0 ? hi[1] : lo[1], mid(2)).project(camera).x;
    const zEdge = screenX(near(0), -near(1)) < screenX(-near(0), near(1)) ? [near(0), -near(1)] : [-near(0), near(1)];
    for (const g of this.axes) {
      const { a, b, c } = g.userData;
      // x, y axes: b is the other horizontal axis (viewer's side), c = z (the far side: below seen from above)
      const [sb, sc] = a === 2 ? zEdge : [near(b), -near(c)];
      const pos = new THREE.Vector3();
      pos.setComponent(b, sb > 0 ? hi[b] : lo[b]);
      pos.setComponent(c, sc > 0 ? hi[c] : lo[c]);
      g.position.copy(pos);
      const sc3 = new THREE.Vector3(1, 1, 1); sc3.setComponent(b, sb); sc3.setComponent(c, sc);
      g.scale.copy(sc3);
    }
  }

  /** Texts of the tick labels and axis names (for tests and the export legend). */
  labels() {
    const out = [];
    this.group.traverse((o) => { if (o.isSprite) out.push({ text: o.userData.text, name: !!o.userData.axisName }); });
    return out;
  }
}

/** The orientation triad: three named arrows turned with the main camera, drawn in a corner viewport. */
export class Triad {
  constructor() {
    this.scene = new THREE.Scene();
    this.camera = new THREE.OrthographicCamera(-1.65, 1.65, 1.65, -1.65, 0.1, 20);
    this.names = null;
  }

  set(names) {
    if (this.names && names.join() === this.names.join()) return;
    disposeTree(this.scene);
    this.scene.clear();
    this.names = [...names];
    for (let a = 0; a < 3; a++) {
      const d = new THREE.Vector3(); d.setComponent(a, 1);
      this.scene.add(new THREE.ArrowHelper(d, new THREE.Vector3(), 1, 0xd7dde6, 0.28, 0.14));
      const s = textSprite(names[a], { height: 0.5, weight: 600, attenuate: true });
      s.position.copy(d.clone().multiplyScalar(1.38));
      this.scene.add(s);
    }
  }

  /** Draw into the lower-left square of side `size` CSS pixels, oriented as `camera` looks at `target`. */
  render(renderer, camera, target, size) {
    this.camera.position.copy(camera.position).sub(target).normalize().multiplyScalar(5);
    this.camera.up.copy(camera.up);
    this.camera.lookAt(0, 0, 0);
    const full = renderer.getSize(new THREE.Vector2());
    const auto = renderer.autoClear;
    renderer.autoClear = false;
    renderer.setScissorTest(true);
    renderer.setScissor(0, 0, size, size);
    renderer.setViewport(0, 0, size, size);
    renderer.clearDepth();
    renderer.render(this.scene, this.camera);
    renderer.setScissorTest(false);
    renderer.setViewport(0, 0, full.x, full.y);
    renderer.autoClear = auto;
  }
}

/** A scale bar for a perspective camera: a round length and its width in pixels at the target's depth. */
export function scaleBar(camera, target, heightPx, wantPx = 110) {
  const dist = camera.position.distanceTo(target);
  const unitsPerPx = (2 * dist * Math.tan((camera.fov * Math.PI) / 360)) / Math.max(1, heightPx);
  const length = niceLength(unitsPerPx * wantPx);
  return { length, px: length / unitsPerPx };
}
