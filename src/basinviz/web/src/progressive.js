// A picture drawn in pieces, for a software rasteriser (gpu.js): there a frame of a million triangles takes the
// page's main thread for seconds (its commit waits for the raster), and input waits behind it (issue 15: "the
// client never becomes unresponsive"). The picture is drawn into an offscreen target over several animation
// frames, in the order three.js would draw it at once (scene.js passSteps: opaque surfaces, the box, caps and
// plane, transparent surfaces, then glyphs and axes), surfaces a slice of triangles per frame sized by the
// measured raster rate to about SLICE_MS; the complete picture is then copied to the canvas. The canvas shows
// the previous complete picture until then: never a half-drawn one.
import * as THREE from 'three';

const SLICE_MS = 50;        // a slice's raster budget (ms of the rasteriser's time)
const FIRST_SLICE = 150000; // triangles in a slice before the rate is measured
const MIN_SLICE = 20000;

export class ProgressiveDraw {
  constructor(renderer) {
    this.renderer = renderer;
    this.target = new THREE.WebGLRenderTarget(1, 1, { type: THREE.HalfFloatType, depthBuffer: true, stencilBuffer: true });
    this.copyScene = new THREE.Scene();
    this.copyCamera = new THREE.OrthographicCamera(-1, 1, 1, -1, 0, 1);
    // drawn into as into the canvas: three.js (r187 WebGLRenderer: setProgram, getUnlitUniformColorSpace) writes
    // a target's own colour space and tone mapping only for an "XR" target, so this one is marked so, with the
    // canvas's sRGB; colours are then encoded and blended exactly as on the canvas (half floats: no hardware
    // sRGB conversion), and copied texel for texel
    this.target.texture.colorSpace = THREE.SRGBColorSpace;
    this.target.isXRRenderTarget = true;
    this.copyScene.add(new THREE.Mesh(new THREE.PlaneGeometry(2, 2), new THREE.ShaderMaterial({
      uniforms: { map: { value: this.target.texture } }, depthTest: false, depthWrite: false,
      vertexShader: 'varying vec2 vUv; void main() { vUv = uv; gl_Position = vec4(position.xy, 0.0, 1.0); }',
      fragmentShader: 'uniform sampler2D map; varying vec2 vUv; void main() { gl_FragColor = texture2D(map, vUv); }',
    })));
    this.pass = null;       // {steps, step, mesh, tri, frames, t0}
    this.trisPerMs = 0;     // the rasteriser's measured rate (0: not yet)
    this.slice = null;      // the slice the fence waits for: {tris}
    this.fence = null;      // WebGL2 sync object after the last slice
    this.fenceAt = 0;
    this.lastPass = { slices: 0, ms: 0, busyMs: 0 };  // the last complete pass (tests, the record)
    this.maxSlice = Infinity;  // at most this many triangles a slice (tests make small models slice)
    this.passes = 0;           // complete passes
  }

  get active() { return this.pass !== null; }

  sliceTris() {
    const t = this.trisPerMs > 0 ? Math.max(MIN_SLICE, Math.round(this.trisPerMs * SLICE_MS)) : FIRST_SLICE;
    return Math.min(t, this.maxSlice);
  }

  /** Whether `tris` surface triangles take more than one slice (else the frame is drawn at once). */
  wants(tris) { return tris > 1.5 * this.sliceTris(); }

  /** Whether the rasteriser has finished the last slice (a fence: the page's frames do not wait for work on an
   *  offscreen target, so without one slices would queue up and the copy to the canvas wait for them all); its
   *  time gives the rate. */
  ready(now) {
    if (this.fence === null) return true;
    const gl = this.renderer.getContext();
    if (gl.getSyncParameter(this.fence, gl.SYNC_STATUS) !== gl.SIGNALED) return false;
    gl.deleteSync(this.fence);
    this.fence = null;
    const ms = Math.max(1, now - this.fenceAt);
    if (this.slice && this.slice.tris > 0) {
      const rate = this.slice.tris / ms;
      this.trisPerMs = this.trisPerMs > 0 ? 0.5 * this.trisPerMs + 0.5 * rate : rate;
    }
    this.busyMs += ms;
    this.slice = null;
    return true;
  }

  /** Every step is drawn (finish() once ready()). */
  get drawn() { return this.pass !== null && this.pass.step >= this.pass.steps.length; }

  /** Start a pass at the drawing buffer's size over `steps`, drawn in order: `{meshes}` surface meshes in slices
   *  of triangles, `{objects}` other scene objects at once (what the scene's showOnly() makes of them). */
  start(steps, now) {
    const size = this.renderer.getDrawingBufferSize(new THREE.Vector2());
    if (this.target.width !== size.x || this.target.height !== size.y) this.target.setSize(size.x, size.y);
    this.pass = { steps, step: 0, mesh: 0, tri: 0, frames: 0, t0: now };
    this.busyMs = 0;
  }

  cancel() { this.pass = null; }

  /** One frame of the pass with `scene` / `camera` (once ready()); `only(what|null)` shows just what a step
   *  draws (null: everything again). Draws about a slice's worth of triangles, then sets a fence. */
  step(scene, camera, only) {
    const p = this.pass, r = this.renderer, auto = r.autoClear;
    r.setRenderTarget(this.target);
    if (p.frames === 0) r.clear(true, true, true);
    r.autoClear = false;
    let budget = this.sliceTris(), drawn = 0;
    while (budget > 0 && p.step < p.steps.length) {
      const st = p.steps[p.step];
      if (st.objects) {
        only({ objects: st.objects });
        r.render(scene, camera);
        only(null);
        p.step++;
        continue;
      }
      const ranges = [];
      while (budget > 0 && p.mesh < st.meshes.length) {
        const m = st.meshes[p.mesh], n = m.geometry.getAttribute('position').count / 3;
        const take = Math.min(budget, n - p.tri);
        ranges.push([m, p.tri, take]);
        p.tri += take; budget -= take; drawn += take;
        if (p.tri >= n) { p.mesh++; p.tri = 0; }
      }
      if (ranges.length) {
        only({ meshes: ranges.map(([m]) => m) });
        for (const [m, start, count] of ranges) m.geometry.setDrawRange(3 * start, 3 * count);
        r.render(scene, camera);
        for (const [m] of ranges) m.geometry.setDrawRange(0, Infinity);
        only(null);
      }
      if (p.mesh >= st.meshes.length) { p.step++; p.mesh = 0; p.tri = 0; }
    }
    r.autoClear = auto;
    r.setRenderTarget(null);
    p.frames++;
    const gl = r.getContext();
    this.fence = gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0);
    gl.flush();
    this.fenceAt = performance.now();
    this.slice = { tris: drawn };
  }

  /** The complete picture onto the canvas (the pass ends). */
  finish(now) {
    const r = this.renderer, auto = r.autoClear;
    r.autoClear = true;
    r.render(this.copyScene, this.copyCamera);
    r.autoClear = auto;
    this.lastPass = { slices: this.pass.frames, ms: now - this.pass.t0, busyMs: this.busyMs };
    this.pass = null;
    this.passes++;
  }

  dispose() { this.target.dispose(); }
}
