// Caps of the clipped basins: where the cutting plane cuts a basin's closed surface, the cut face is drawn in
// the basin's colour, so the plane stays visible with opaque basins. Stencil capping (as three.js's
// webgl_clipping_stencil example; Foley et al. 1990, §15.10 on capping by parity): the clipped surface's back
// faces increment and its front faces decrement the stencil, and a quad on the plane is drawn where it is
// non-zero — inside the basin. This relies on each label's faces forming a closed, outward-oriented surface,
// domain-boundary faces included (docs/ARCHITECTURE.md "Triangles"). One label after the other, each quad
// resetting the stencil it used.
import * as THREE from 'three';

function stencilMaterial(side, op, plane) {
  return new THREE.MeshBasicMaterial({
    side, clippingPlanes: [plane], depthWrite: false, depthTest: false, colorWrite: false,
    stencilWrite: true, stencilFunc: THREE.AlwaysStencilFunc, stencilFail: op, stencilZFail: op, stencilZPass: op,
  });
}

export class ClipCaps {
  /** `world`: the group in lattice coordinates holding the surfaces; `scene`: domain coordinates. */
  constructor(world, scene, plane) {
    this.plane = plane;
    this.stencils = new THREE.Group();
    world.add(this.stencils);
    this.quads = new THREE.Group();
    scene.add(this.quads);
    this.back = stencilMaterial(THREE.BackSide, THREE.IncrementWrapStencilOp, plane);
    this.front = stencilMaterial(THREE.FrontSide, THREE.DecrementWrapStencilOp, plane);
    this.byLabel = new Map();  // label -> {quad, stencils: [Mesh]}
  }

  /** Rebuild for the surfaces `meshes` (Map of THREE.Mesh with userData {label, boundary}), the legend's
   *  `style(label)`, and the plane at `pos` along `axis` of `domain`; `on` = clipping enabled. */
  update({ meshes, style, on, domain, axis, pos }) {
    for (const e of this.byLabel.values()) { e.quad.geometry.dispose(); e.quad.material.dispose(); }
    this.byLabel.clear();
    this.stencils.clear();
    this.quads.clear();
    if (!on || axis === undefined) return;
    const labels = new Map();
    for (const m of meshes.values()) {
      const L = m.userData.label;
      if (!labels.has(L)) labels.set(L, []);
      labels.get(L).push(m.geometry);
    }
    const quadGeo = planeQuad(domain, axis, pos);
    let k = 0;
    for (const [L, geos] of [...labels].sort((a, b) => a[0] - b[0])) {
      if (L < -2) continue;  // -3 outside, -4 not-defined faces: not closed regions of their own
      const st = style(L);
      if (!st.visible || st.opacity <= 0.001) continue;
      const order = 1 + 0.001 * k++;    // after the opaque surfaces (0), before the transparent ones (2)
      const stencils = [];
      for (const g of geos) {
        for (const mat of [this.back, this.front]) {
          const s = new THREE.Mesh(g, mat);
          s.renderOrder = order;
          s.frustumCulled = false;
          this.stencils.add(s);
          stencils.push(s);
        }
      }
      const opaque = st.opacity >= 0.999;
      // the quad goes into the opaque render list (so the per-label order holds) and blends by itself
      const mat = new THREE.MeshLambertMaterial({
        color: st.color, opacity: st.opacity, side: THREE.DoubleSide, depthWrite: opaque,
        blending: opaque ? THREE.NormalBlending : THREE.CustomBlending,
        blendSrc: THREE.SrcAlphaFactor, blendDst: THREE.OneMinusSrcAlphaFactor,
        stencilWrite: true, stencilRef: 0, stencilFunc: THREE.NotEqualStencilFunc,
        stencilFail: THREE.ReplaceStencilOp, stencilZFail: THREE.ReplaceStencilOp, stencilZPass: THREE.ReplaceStencilOp,
      });
      const quad = new THREE.Mesh(quadGeo.clone(), mat);
      quad.renderOrder = order + 0.0005;
      quad.userData = { label: L, cap: true };
      this.quads.add(quad);
      this.byLabel.set(L, { quad, stencils });
    }
    quadGeo.dispose();
  }

  /** Labels that have a cap quad now. */
  labels() { return [...this.byLabel.keys()]; }
}

/** A quad covering the domain's cross-section at `pos` along `axis` (domain coordinates). */
export function planeQuad(domain, axis, pos) {
  const [lo, hi] = domain;
  const u = [0, 1, 2].filter((a) => a !== axis);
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
  g.computeVertexNormals();
  return g;
}
