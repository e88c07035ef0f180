// 3D view: renderer, orbit controls, per-basin surfaces under the rendering rule, glyphs, orbit, slice plane.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { buildLabelGroups, nearestInDomain, outsideDomain } from './geometry.js';
import { DomainAxes, Triad, scaleBar } from './axes.js';
import { ClipCaps, planeQuad } from './caps.js';
import { glMode } from './gpu.js';
import { ProgressiveDraw } from './progressive.js';

const IDLE_DUTY = 20;  // an idle view (nothing changed) redraws at most every IDLE_DUTY × t ms (t: a frame's cost)
// a new model (refinement goes on) is drawn at most every MODEL_DUTY × t ms: on a software rasteriser a frame of
// a million triangles takes the page's main thread for t (its commit waits for the raster), and input waits
// behind it; spaced so, at most 1 / MODEL_DUTY of the time goes to drawing models
const MODEL_DUTY = 10;
// ... and on a software rasteriser, where a big frame is drawn in slices (progressive.js: the page keeps
// answering between them), at most every PASS_DUTY × the rasteriser's time for the last picture
const PASS_DUTY = 2;

export class BasinScene {
  /** `gl`: {software} — drawing on a software rasteriser (gpu.js glMode(): detected, or `?gl=` in the URL):
   *  no multisampling, pixel ratio 1, the drawing buffer not preserved (its copy at every commit waits for the
   *  raster); a GPU gets antialiasing and up to 2 device pixels per CSS pixel. */
  constructor(canvas, { gl = glMode() } = {}) {
    this.canvas = canvas;
    this.software = !!gl.software;
    this.gpuName = gl.renderer || '';
    const soft = this.software;
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: !soft, preserveDrawingBuffer: !soft, stencil: true });
    this.renderer.setPixelRatio(soft ? 1 : Math.min(window.devicePixelRatio || 1, 2));
    this.progressive = soft ? new ProgressiveDraw(this.renderer) : null;  // big frames in slices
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
    this.axes = new DomainAxes();          // ticks and variable names on the box edges facing the viewer
    this.scene.add(this.axes.group);
    this.triad = new Triad();
    this.triad.set(['x', 'y', 'z']);
    this.showAxes = true;
    this.scaleEl = document.createElement('div');
    this.scaleEl.id = 'scalebar';
    this.scaleEl.title = 'length at the depth of the orbit target (the view centre)';
    this.scaleEl.innerHTML = '<div class="bar"></div><span></span>';
    canvas.parentElement.appendChild(this.scaleEl);
    this.meshes = new Map();              // key `${label}:${boundary}` -> THREE.Mesh
    this.style = () => ({ color: '#888', opacity: 1, visible: true });
    this.boundaryMode = 'on';
    this.clipPlane = new THREE.Plane(new THREE.Vector3(0, 0, -1), 0);
    this.clipOn = false;
    this.caps = new ClipCaps(this.world, this.scene, this.clipPlane);  // the clipped basins' cut faces
    this.capsOn = true;
    this.slicePlane = null;
    this.domain = [[-1, -1, -1], [1, 1, 1]];
    this.maxLevel = 8;
    this.triangles = 0;
    // render on demand: the scene's own setters and camera moves invalidate; code that changes scene objects
    // directly calls invalidate(). A frame is drawn at least every `idleRenderMs` anyway.
    this.needsRender = true;
    this.lastRender = -Infinity;
    this.idleRenderMs = 500;
    // a render that takes long (millions of triangles, a software GPU) must not take the main thread when
    // nothing changed: idle redraws are spaced by IDLE_DUTY × the last frame's cost, new models by MODEL_DUTY ×.
    // drawMs: the last render's submit time; frameMs: the last drawn frame's cost, from the draw to the next
    // animation frame (a software rasteriser's work shows there, not in the submit)
    this.drawMs = 0;
    this.frameMs = 0;
    this.drawnAt = null;   // start of the last draw, until the next animation frame measured its cost
    this.frames = 0;       // complete pictures drawn (tests: an idle view draws next to none)
    this.costMs = 0;       // what the last complete picture cost: frameMs, or a progressive pass's raster time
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

  /** Set the domain box, lattice depth and variable names (axis labels); fits the camera on first use. */
  setDomain(domain, maxLevel, { fit = false, names = ['x', 'y', 'z'] } = {}) {
    this.names = names;
    this.axes.set(domain, names);
    this.triad.set(names);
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
    if (this.glyphArgs) this.setGlyphs(...this.glyphArgs);  // which glyphs are outside depends on the box
    if (fit) this.fit();
  }

  fit() {
    const d = this.diag;
    // the box's bounding sphere (radius d/2) and its axis labels fill about 80 % of the narrower side
    const dist = (0.62 * d) / (Math.tan((this.camera.fov * Math.PI) / 360) * Math.min(1, this.camera.aspect));
    this.controls.target.copy(this.center);
    this.camera.position.copy(this.center).add(new THREE.Vector3(0.95, -1.25, 0.75).normalize().multiplyScalar(dist));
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

  /** Sum of every drawn vertex coordinate (weighted by position in its array): changes when vertices move
   *  (tests: smoothing changes the drawn surface). */
  positionsDigest() {
    let d = 0;
    for (const m of this.meshes.values()) {
      const a = m.geometry.getAttribute('position');
      if (!a) continue;
      for (let i = 0; i < a.array.length; i += 1) d += a.array[i] * ((i % 7) + 1);
    }
    return d;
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
    for (const m of this.glyphMaterials || []) {
      m.clippingPlanes = this.clipOn ? [this.clipPlane] : null;
      m.needsUpdate = true;
    }
    if (this.slicePlane) this.slicePlane.material.needsUpdate = true;
    this.caps.update({ meshes: this.meshes, style: this.style, on: this.clipOn && this.capsOn, domain: this.domain,
      axis: this.sliceAxis, pos: this.slicePos });
  }

  setBoundaryMode(mode) { this.boundaryMode = mode; this.applyStyle(); }

  /** Attractors as glyphs (§5): a sphere with a white rim per fixed point or cycle point, cycles joined by a
   *  line loop, chaotic sets as a light cloud of small points. Glyphs are depth-tested and clipped like the
   *  surfaces; where a surface hides one, a faint ghost of it shows through, so none is lost. A point outside
   *  the domain box (an attractor the box leaves out, e.g. Sierpinski's at z = ±0.8) is drawn hollow (a
   *  three great circles, no filled sphere or rim) with a dashed leader to the nearest point of the box, so it cannot be read as a
   *  point inside; its legend row says so (Legend.name). */
  setGlyphs(attractors, colorOf) {
    this.needsRender = true;
    this.glyphArgs = [attractors, colorOf];  // drawn again when the domain changes (inside / outside)
    for (const m of this.glyphMaterials || []) m.dispose();
    this.glyphs.traverse((o) => { if (o.geometry) o.geometry.dispose(); });
    this.glyphs.clear();
    this.glyphMaterials = [];
    const r = (this.diag || 1) * 0.011;
    const sphere = new THREE.SphereGeometry(r, 18, 12), rim = new THREE.SphereGeometry(r * 1.5, 18, 12);
    // an outside point: three great circles (a hollow cage), no filled sphere
    const ring = (i, j) => new THREE.BufferGeometry().setFromPoints(Array.from({ length: 32 }, (_, k) => {
      const v = [0, 0, 0], t = (2 * Math.PI * k) / 32;
      v[i] = 1.7 * r * Math.cos(t); v[j] = 1.7 * r * Math.sin(t);
      return new THREE.Vector3(...v);
    }));
    const cage = [ring(0, 1), ring(0, 2), ring(1, 2)];
    // each glyph twice: as it is where nothing is in front of it, and as a ghost where a surface is
    const passes = [{ depthFunc: THREE.LessEqualDepth, opacity: 1, order: 11 },
      { depthFunc: THREE.GreaterDepth, opacity: 0.22, order: 12 }];
    const mat = (Kind, opts, pass) => {
      const m = new Kind({ ...opts, depthFunc: pass.depthFunc, depthWrite: false, transparent: true,
        opacity: pass.opacity * (opts.opacity ?? 1) });
      m.userData.baseOpacity = m.opacity;
      this.glyphMaterials.push(m);
      return m;
    };
    for (const a of attractors) {
      const col = new THREE.Color(colorOf(a.id));
      const pts = a.points.slice(0, 64);
      if (a.kind !== 'fixed point' && a.kind !== 'cycle') {
        // a chaotic set: many points, each small and light, so the surfaces around stay readable
        const g = new THREE.BufferGeometry().setFromPoints(pts.map((p) => new THREE.Vector3(...p)));
        for (const pass of passes) {
          const cloud = new THREE.Points(g, mat(THREE.PointsMaterial, { color: col, size: r * 0.45, opacity: 0.85 }, pass));
          cloud.renderOrder = pass.order;
          cloud.userData = { attractor: a.id, kind: a.kind, ghost: pass.opacity < 1 };
          this.glyphs.add(cloud);
        }
        continue;
      }
      for (const pass of passes) {
        const smat = mat(THREE.MeshBasicMaterial, { color: col }, pass);
        const rmat = mat(THREE.MeshBasicMaterial, { color: 0xffffff, side: THREE.BackSide }, pass);
        const omat = mat(THREE.LineBasicMaterial, { color: col }, pass);
        const lmat = mat(THREE.LineDashedMaterial, { color: col, dashSize: r, gapSize: r * 0.8, opacity: 0.8 }, pass);
        for (const p of pts) {
          if (outsideDomain(p, this.domain)) {
            const s = new THREE.Group();
            for (const c of cage) s.add(new THREE.LineLoop(c, omat));
            s.position.set(p[0], p[1], p[2]);
            s.renderOrder = pass.order + 0.5;
            s.userData = { attractor: a.id, kind: a.kind, ghost: pass.opacity < 1, outside: true };
            this.glyphs.add(s);
            const g = new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(...p),
              new THREE.Vector3(...nearestInDomain(p, this.domain))]);
            const lead = new THREE.Line(g, lmat);
            lead.computeLineDistances();
            lead.renderOrder = pass.order;
            lead.userData = { attractor: a.id, kind: a.kind, ghost: pass.opacity < 1, outside: true, leader: true };
            this.glyphs.add(lead);
            continue;
          }
          const s = new THREE.Mesh(sphere, smat);
          s.position.set(p[0], p[1], p[2]);
          s.renderOrder = pass.order + 0.5;
          s.userData = { attractor: a.id, kind: a.kind, ghost: pass.opacity < 1 };
          const ring = new THREE.Mesh(rim, rmat);
          ring.renderOrder = pass.order;
          s.add(ring);
          this.glyphs.add(s);
        }
        if (pts.length > 1) {
          const g = new THREE.BufferGeometry().setFromPoints(pts.map((p) => new THREE.Vector3(...p)));
          const loop = new THREE.LineLoop(g, mat(THREE.LineBasicMaterial, { color: col }, pass));
          loop.renderOrder = pass.order;
          loop.userData = { attractor: a.id, kind: a.kind, ghost: pass.opacity < 1 };
          this.glyphs.add(loop);
        }
      }
    }
    this.applyStyle();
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
    const pos = lo[axis] + at * (hi[axis] - lo[axis]);
    // clipping keeps the half-space on the viewer's side of the plane (normal toward -axis keeps < pos)
    const n = new THREE.Vector3(); n.setComponent(axis, -1);
    this.clipPlane.set(n, pos);
    this.sliceAxis = axis; this.slicePos = pos;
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
    // the quad in domain coordinates: texture u -> first in-plane axis, v -> second
    const g = planeQuad(this.domain, axis, pos);
    p.geometry.dispose();
    p.geometry = g;
    this.applyStyle();
  }

  setClip(on) { this.clipOn = on; this.applyStyle(); }

  /** Caps of the clipped basins on or off (they show only while clipping). */
  setCaps(on) { this.capsOn = on; this.applyStyle(); }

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

  /** Show or hide the ticked axes, the triad and the scale bar. */
  setAxesVisible(on) {
    this.showAxes = on;
    this.axes.group.visible = on;
    this.scaleEl.style.display = on ? '' : 'none';
    this.needsRender = true;
  }

  /** The scale bar for the current camera: {length (domain units), px (CSS pixels)}. */
  scale() { return scaleBar(this.camera, this.controls.target, this.renderer.getSize(new THREE.Vector2()).y); }

  /** The view rendered at `width` × `height` pixels into a new canvas (for figures; the page's canvas is
   *  restored after), and the scale bar at that size. */
  renderImage(width, height) {
    const r = this.renderer, size = r.getSize(new THREE.Vector2()), ratio = r.getPixelRatio(), aspect = this.camera.aspect;
    r.setPixelRatio(1);
    r.setSize(width, height, false);
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
    this.draw(performance.now(), { triadPx: Math.round(0.2 * Math.min(width, height)) });
    const canvas = document.createElement('canvas');
    canvas.width = width; canvas.height = height;
    canvas.getContext('2d').drawImage(this.canvas, 0, 0);
    const scale = scaleBar(this.camera, this.controls.target, height);
    r.setPixelRatio(ratio);
    r.setSize(size.x, size.y, false);
    this.camera.aspect = aspect;
    this.camera.updateProjectionMatrix();
    this.draw(performance.now());
    return { canvas, scale };
  }

  draw(now, { triadPx = null } = {}) {
    this.axes.update(this.camera);
    this.renderer.render(this.scene, this.camera);
    this.overlay({ triadPx });
    this.needsRender = false;
    this.lastRender = now;
  }

  /** The triad (corner viewport of the canvas) and the scale bar, after the picture. */
  overlay({ triadPx = null } = {}) {
    if (!this.showAxes) return;
    const sz = this.renderer.getSize(new THREE.Vector2());
    this.triad.render(this.renderer, this.camera, this.controls.target, triadPx ?? Math.round(Math.min(120, 0.22 * Math.min(sz.x, sz.y))));
    const { length, px } = this.scale();
    this.scaleEl.firstChild.style.width = `${px.toFixed(1)}px`;
    this.scaleEl.lastChild.textContent = String(+length.toPrecision(3));
  }

  /** Whether a new model may be drawn now (viewer.js holds it back otherwise): MODEL_DUTY × the last frame's
   *  cost since the last draw (PASS_DUTY × after a progressive pass, none while one is under way), so refinement
   *  on a slow rasteriser leaves the page most of its time. */
  takesModel(now = performance.now()) {
    this.measure(now);
    const prog = this.progressive;
    if (prog && prog.active) return false;
    return now - this.lastRender >= (prog && prog.lastPass.slices ? PASS_DUTY : MODEL_DUTY) * this.costMs;
  }

  /** In the first animation frame after a draw: what that frame cost (frameMs). */
  measure(now) {
    if (this.drawnAt === null) return;
    this.frameMs = Math.max(this.drawMs, now - this.drawnAt);
    this.drawnAt = null;
    this.costMs = this.frameMs;
  }

  /** A progressive pass's steps (progressive.js), in three.js's own drawing order: opaque surfaces; the other
   *  objects drawn before transparent surfaces (box, orbit, caps, the plane); transparent surfaces; glyphs,
   *  highlight and axes (render orders above 2). And the surfaces' triangles. */
  passSteps() {
    const surf = [...this.meshes.values()].filter((m) => m.visible);
    const over = [this.glyphs, this.highlight, this.axes.group];
    const base = this.scene.children.filter((o) => !o.isLight && o !== this.camera && !over.includes(o));
    const steps = [{ meshes: surf.filter((m) => !m.material.transparent) }, { objects: base },
      { meshes: surf.filter((m) => m.material.transparent) }, { objects: over }];
    return { steps, tris: surf.reduce((n, m) => n + m.geometry.getAttribute('position').count / 3, 0) };
  }

  /** What one step of a progressive pass draws (the lights always): `{meshes}` those surface meshes only, or
   *  `{objects}` those top-level scene objects (`this.world`: the caps' stencil meshes, no surface); null
   *  restores every object's own visibility. */
  showOnly(what) {
    if (!what) {
      for (const [o, v] of this.hidden) o.visible = v;
      this.hidden = null;
      return;
    }
    this.hidden = [];
    for (const o of [...this.scene.children, ...this.world.children, ...this.surfaces.children]) this.hidden.push([o, o.visible]);
    const objects = new Set(what.objects || []), meshes = new Set(what.meshes || []);
    for (const o of this.scene.children) {
      if (o !== this.world && o !== this.camera && !o.isLight) o.visible &&= objects.has(o);
    }
    this.caps.stencils.visible &&= objects.has(this.world);
    for (const o of this.surfaces.children) o.visible &&= meshes.has(o);
  }

  /** One animation frame: render if something changed (or the camera still moves under damping), or if the
   *  last render is older than `idleRenderMs`. Returns whether it drew. An idle view costs no GPU work. On a
   *  software rasteriser a picture of more triangles than a slice is drawn over several frames (progressive.js);
   *  a change meanwhile starts it again. */
  frame(now = performance.now()) {
    this.measure(now);
    if (this.controls.update()) this.needsRender = true;
    const prog = this.progressive;
    // an idle redraw (nothing changed) waits longer after a slow picture; a needed one is never held back
    const idle = now - this.lastRender >= Math.max(this.idleRenderMs, IDLE_DUTY * this.costMs);
    if (this.needsRender || (idle && !(prog && prog.active))) {
      const pass = prog ? this.passSteps() : null;
      if (prog && prog.wants(pass.tris)) {
        prog.start(pass.steps, now);
        this.needsRender = false;
      } else {
        if (prog) { prog.cancel(); prog.lastPass = { slices: 0, ms: 0, busyMs: 0 }; }
        const t0 = performance.now();
        this.draw(now);  // not render(): a second controls.update() would double the damping step
        this.drawMs = performance.now() - t0;
        this.drawnAt = t0;
        this.frames++;
        return true;
      }
    }
    if (!prog || !prog.active) return false;
    if (!prog.ready(now)) return false;  // the rasteriser is still on the last slice
    if (!prog.drawn) {
      this.axes.update(this.camera);
      prog.step(this.scene, this.camera, (what) => this.showOnly(what));
      return true;
    }
    prog.finish(now);
    this.overlay();
    this.lastRender = now;
    this.costMs = prog.lastPass.busyMs;
    this.frames++;
    return true;
  }
}
