// 3D view: renderer, orbit controls, per-basin surfaces under the rendering rule, glyphs, orbit, slice plane.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { buildLabelGroups } from './geometry.js';

export class BasinScene {
  constructor(canvas) {
    this.canvas = canvas;
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    this.renderer.setClearColor(0x0e1116, 1);
    this.renderer.localClippingEnabled = true;
    this.scene = new THREE.Scene();
    this.camera = new THREE.PerspectiveCamera(40, 1, 0.01, 1000);
    this.camera.up.set(0, 0, 1);          // z up, as in the papers' figures
    this.camera.position.set(2.2, -2.6, 1.6);
    this.controls = new OrbitControls(this.camera, canvas);
    this.controls.enableDamping = true;
    this.controls.dampingFactor = 0.12;
    const hemi = new THREE.HemisphereLight(0xdde6ff, 0x303040, 1.1);
    hemi.position.set(0, 0, 1);
    this.scene.add(hemi);
    this.key = new THREE.DirectionalLight(0xffffff, 1.6);
    this.key.position.set(0.6, 1.2, 1.5);
    this.camera.add(this.key);
    this.scene.add(this.camera);
    this.world = new THREE.Group();       // lattice coordinates -> domain coordinates
    this.scene.add(this.world);
    this.surfaces = new THREE.Group();
    this.world.add(this.surfaces);
    this.glyphs = new THREE.Group();
    this.scene.add(this.glyphs);
    this.orbitGroup = new THREE.Group();
    this.scene.add(this.orbitGroup);
    this.highlight = new THREE.Group();   // Analysis panel: cells where three or more basins meet
    this.scene.add(this.highlight);
    this.box = null;
    this.meshes = new Map();              // key `${label}:${boundary}` -> THREE.Mesh
    this.style = () => ({ color: '#888', opacity: 1, visible: true });
    this.boundaryMode = 'on';
    this.clipPlane = new THREE.Plane(new THREE.Vector3(0, 0, -1), 0);
    this.clipOn = false;
    this.slicePlane = null;
    this.domain = [[-1, -1, -1], [1, 1, 1]];
    this.maxLevel = 8;
    this.triangles = 0;
    // render on demand: the scene's own setters and camera moves invalidate; code that changes scene objects
    // directly calls invalidate(). A frame is drawn at least every `idleRenderMs` anyway.
    this.needsRender = true;
    this.lastRender = -Infinity;
    this.idleRenderMs = 500;
    this.controls.addEventListener('change', () => { this.needsRender = true; });
    this.onResize();
    window.addEventListener('resize', () => this.onResize());
    new ResizeObserver(() => this.onResize()).observe(canvas.parentElement);
  }

  onResize() {
    const el = this.canvas.parentElement;
    const w = Math.max(1, el.clientWidth), h = Math.max(1, el.clientHeight);
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.needsRender = true;
  }

  /** The next frame() redraws (for changes made to scene objects outside this class's setters). */
  invalidate() { this.needsRender = true; }

  /** Set the domain box and lattice depth; fits the camera on first use. */
  setDomain(domain, maxLevel, { fit = false } = {}) {
    this.domain = domain;
    this.maxLevel = maxLevel;
    const [lo, hi] = domain;
    const s = 1 / (1 << maxLevel);
    this.world.matrixAutoUpdate = false;
    this.world.matrix.makeScale((hi[0] - lo[0]) * s, (hi[1] - lo[1]) * s, (hi[2] - lo[2]) * s);
    this.world.matrix.setPosition(lo[0], lo[1], lo[2]);
    this.world.matrixWorldNeedsUpdate = true;
    this.needsRender = true;
    if (this.box) this.scene.remove(this.box);
    const g = new THREE.BoxGeometry(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
    this.box = new THREE.LineSegments(new THREE.EdgesGeometry(g), new THREE.LineBasicMaterial({ color: 0x56607a }));
    this.box.position.set((lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2);
    this.scene.add(this.box);
    this.center = new THREE.Vector3((lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2);
    this.diag = Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
    if (fit) this.fit();
  }

  fit() {
    const d = this.diag;
    this.controls.target.copy(this.center);
    this.camera.position.copy(this.center).add(new THREE.Vector3(0.95, -1.25, 0.75).normalize().multiplyScalar(d * 1.45));
    this.camera.near = d / 200; this.camera.far = d * 50;
    this.camera.updateProjectionMatrix();
    this.controls.update();
  }

  /** Replace the surfaces (positions in lattice units) by prebuilt label groups — `{groups: [{label, boundary,
   *  positions}], triangleCount}` as the decode worker posts them — or build them from model arrays
   *  (`{positions, front, back, boundary}`, geometry.buildLabelGroups). Meshes are kept per label key; the
   *  old geometry is disposed. The positions arrays are used as they are (not copied). */
  setModel(model) {
    const groups = model.groups ? model.groups : buildLabelGroups(model);
    this.triangles = model.groups ? model.triangleCount : model.front.length;
    const seen = new Set();
    for (const g of groups) {
      const key = `${g.label}:${g.boundary ? 1 : 0}`;
      seen.add(key);
      let m = this.meshes.get(key);
      if (!m) {
        const mat = new THREE.MeshStandardMaterial({ flatShading: true, side: THREE.FrontSide, roughness: 0.65, metalness: 0.0 });
        m = new THREE.Mesh(new THREE.BufferGeometry(), mat);
        m.userData = { label: g.label, boundary: g.boundary };
        m.frustumCulled = false;
        this.meshes.set(key, m);
        this.surfaces.add(m);
      }
      const geo = new THREE.BufferGeometry();
      geo.setAttribute('position', new THREE.BufferAttribute(g.positions, 3));
      m.geometry.dispose();
      m.geometry = geo;
    }
    for (const [key, m] of this.meshes) {
      if (!seen.has(key)) { this.surfaces.remove(m); m.geometry.dispose(); m.material.dispose(); this.meshes.delete(key); }
    }
    this.applyStyle();
  }

  clearModel() {
    for (const m of this.meshes.values()) { this.surfaces.remove(m); m.geometry.dispose(); m.material.dispose(); }
    this.meshes.clear();
    this.triangles = 0;
    this.needsRender = true;
    this.setOrbit(null);
  }

  /** Colours, opacity and visibility from the legend (`style(label)`), boundary mode and clipping. */
  applyStyle() {
    this.needsRender = true;
    for (const m of this.meshes.values()) {
      const { label, boundary } = m.userData;
      const st = this.style(label);
      let opacity = st.opacity;
      let visible = st.visible && opacity > 0.001;
      if (boundary) {
        if (this.boundaryMode === 'off') visible = false;
        else if (this.boundaryMode === 'transparent') opacity *= 0.3;  // dims whatever the basin's opacity
      }
      const mat = m.material;
      mat.color.set(st.color);
      mat.opacity = opacity;
      mat.transparent = opacity < 0.999;
      mat.depthWrite = !mat.transparent;
      mat.clippingPlanes = this.clipOn ? [this.clipPlane] : null;
      mat.needsUpdate = true;
      m.visible = visible;
      m.renderOrder = mat.transparent ? 2 : 0;
    }
    if (this.slicePlane) this.slicePlane.material.needsUpdate = true;
  }

  setBoundaryMode(mode) { this.boundaryMode = mode; this.applyStyle(); }

  /** Attractors as glyphs: spheres for fixed points, rings of spheres joined by lines for cycles. */
  setGlyphs(attractors, colorOf) {
    this.needsRender = true;
    this.glyphs.clear();
    const r = (this.diag || 1) * 0.011;
    const sphere = new THREE.SphereGeometry(r, 18, 12);
    for (const a of attractors) {
      const col = new THREE.Color(colorOf(a.id));
      // glyphs stay visible through the (often opaque) basin that surrounds each attractor
      const mat = new THREE.MeshBasicMaterial({ color: col, depthTest: false, transparent: true });
      const pts = a.points.slice(0, 64);
      for (const p of pts) {
        const s = new THREE.Mesh(sphere, mat);
        s.position.set(p[0], p[1], p[2]);
        s.renderOrder = 11;
        const ring = new THREE.Mesh(new THREE.SphereGeometry(r * 1.5, 18, 12),
          new THREE.MeshBasicMaterial({ color: 0xffffff, side: THREE.BackSide, depthTest: false, transparent: true }));
        ring.renderOrder = 10;
        s.add(ring);
        this.glyphs.add(s);
      }
      if (pts.length > 1) {
        const g = new THREE.BufferGeometry().setFromPoints(pts.map(p => new THREE.Vector3(...p)));
        const line = a.kind === 'cycle' ? new THREE.LineLoop(g, new THREE.LineBasicMaterial({ color: col, depthTest: false, transparent: true }))
          : new THREE.Points(g, new THREE.PointsMaterial({ color: col, size: r, depthTest: false, transparent: true }));
        line.renderOrder = 11;
        this.glyphs.add(line);
      }
    }
  }

  /** Mark domain points (`[[x, y, z], …]`, e.g. general-cell centres) on top of the surfaces; null clears. */
  setHighlight(points) {
    this.needsRender = true;
    this.highlight.clear();
    if (!points || points.length === 0) return;
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute(points.flat(), 3));
    const m = new THREE.PointsMaterial({ color: 0xff2bd6, size: (this.diag || 1) * 0.012, depthTest: false, transparent: true });
    const pts = new THREE.Points(g, m);
    pts.renderOrder = 12;
    this.highlight.add(pts);
  }

  setGlyphsVisible(visible) {
    this.glyphs.visible = visible;
    this.needsRender = true;
  }

  setOrbit(points, color = '#ffffff') {
    this.needsRender = true;
    this.orbitGroup.clear();
    if (!points || points.length === 0) return;
    const v = points.map(p => new THREE.Vector3(p[0], p[1], p[2]));
    const g = new THREE.BufferGeometry().setFromPoints(v);
    this.orbitGroup.add(new THREE.Line(g, new THREE.LineBasicMaterial({ color: 0xffffff, transparent: true, opacity: 0.85 })));
    this.orbitGroup.add(new THREE.Points(g, new THREE.PointsMaterial({ color, size: (this.diag || 1) * 0.006 })));
    const start = new THREE.Mesh(new THREE.SphereGeometry((this.diag || 1) * 0.008, 12, 8), new THREE.MeshBasicMaterial({ color: 0xffffff }));
    start.position.copy(v[0]);
    this.orbitGroup.add(start);
  }

  /** The cutting plane: a textured quad at `at` (fraction) along `axis`; `canvas` holds the image. */
  setSlice({ axis, at, canvas, visible }) {
    const [lo, hi] = this.domain;
    const u = [0, 1, 2].filter(a => a !== axis);
    const pos = lo[axis] + at * (hi[axis] - lo[axis]);
    // clipping keeps the half-space on the viewer's side of the plane (normal toward -axis keeps < pos)
    const n = new THREE.Vector3(); n.setComponent(axis, -1);
    this.clipPlane.set(n, pos);
    if (!this.slicePlane) {
      const tex = new THREE.CanvasTexture(canvas);
      tex.magFilter = THREE.NearestFilter; tex.minFilter = THREE.LinearFilter;
      tex.colorSpace = THREE.SRGBColorSpace;
      const mat = new THREE.MeshBasicMaterial({ map: tex, side: THREE.DoubleSide, transparent: true, opacity: 0.92 });
      this.slicePlane = new THREE.Mesh(new THREE.PlaneGeometry(1, 1), mat);
      this.slicePlane.renderOrder = 1;
      this.scene.add(this.slicePlane);
    }
    const p = this.slicePlane;
    p.material.map.image = canvas;
    p.material.map.needsUpdate = true;
    p.visible = !!visible;
    // build the quad directly in domain coordinates: texture u -> first in-plane axis, v -> second
    const corners = [[0, 0], [1, 0], [0, 1], [1, 1]].map(([s, t]) => {
      const q = [0, 0, 0];
      q[axis] = pos;
      q[u[0]] = lo[u[0]] + s * (hi[u[0]] - lo[u[0]]);
      q[u[1]] = lo[u[1]] + t * (hi[u[1]] - lo[u[1]]);
      return q;
    });
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(new Float32Array(corners.flat()), 3));
    g.setAttribute('uv', new THREE.BufferAttribute(new Float32Array([0, 0, 1, 0, 0, 1, 1, 1]), 2));
    g.setIndex([0, 1, 2, 2, 1, 3]);
    p.geometry.dispose();
    p.geometry = g;
    this.applyStyle();
  }

  setClip(on) { this.clipOn = on; this.applyStyle(); }

  /** Domain point under a canvas pixel on a visible surface, or null. */
  pick(clientX, clientY) {
    const r = this.canvas.getBoundingClientRect();
    const ndc = new THREE.Vector2(((clientX - r.left) / r.width) * 2 - 1, -((clientY - r.top) / r.height) * 2 + 1);
    const ray = new THREE.Raycaster();
    ray.setFromCamera(ndc, this.camera);
    const targets = [...this.meshes.values()].filter(m => m.visible && m.material.opacity > 0.5);
    const hits = ray.intersectObjects(targets, false);
    for (const h of hits) {
      if (this.clipOn && this.clipPlane.distanceToPoint(h.point) < 0) continue;
      return [h.point.x, h.point.y, h.point.z];
    }
    return null;
  }

  viewDir() {
    const d = new THREE.Vector3();
    this.camera.getWorldDirection(d);
    return [d.x, d.y, d.z];
  }

  render() {
    this.controls.update();
    this.draw(performance.now());
  }

  draw(now) {
    this.renderer.render(this.scene, this.camera);
    this.needsRender = false;
    this.lastRender = now;
  }

  /** One animation frame: render if something changed (or the camera still moves under damping), or if the
   *  last render is older than `idleRenderMs`. Returns whether it rendered. An idle view costs no GPU work. */
  frame(now = performance.now()) {
    if (this.controls.update()) this.needsRender = true;
    if (!this.needsRender && now - this.lastRender < this.idleRenderMs) return false;
    this.draw(now);  // not render(): a second controls.update() would double the damping step
    return true;
  }
}
