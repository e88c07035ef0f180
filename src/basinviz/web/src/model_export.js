// GLB and PLY of the drawn model, made in the page (three.js exporters) for pages with no server to ask (the
// one-file figure): one mesh per label group in domain coordinates, named after its basin, label and system in
// the glTF extras (as the server's GLB, mesh/export.py); the PLY carries each basin's colour per vertex.
import * as THREE from 'three';
import { GLTFExporter } from 'three/examples/jsm/exporters/GLTFExporter.js';
import { PLYExporter } from 'three/examples/jsm/exporters/PLYExporter.js';

/** [{label, boundary, geometry (domain coordinates), color}] of every label group of `scene` (a BasinScene). */
function domainGroups(scene, colorOf) {
  const out = [];
  for (const m of scene.meshes.values()) {
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', m.geometry.getAttribute('position').clone());
    g.applyMatrix4(scene.world.matrix);
    out.push({ label: m.userData.label, boundary: !!m.userData.boundary, geometry: g, color: colorOf(m.userData.label) });
  }
  return out;
}

/** The model as glTF binary (ArrayBuffer). `meta`: scene extras ({system, params, attractors, …}). */
export async function modelGlb(scene, { colorOf, nameOf, meta = {} }) {
  const root = new THREE.Group();
  root.name = meta.system || 'basinviz';
  root.userData = meta;
  for (const g of domainGroups(scene, colorOf)) {
    const mesh = new THREE.Mesh(g.geometry, new THREE.MeshStandardMaterial({ color: g.color, roughness: 0.65 }));
    mesh.name = `${nameOf(g.label)}${g.boundary ? ' (domain boundary)' : ''}`;
    mesh.userData = { label: g.label, boundary: g.boundary, name: nameOf(g.label) };
    root.add(mesh);
  }
  return new GLTFExporter().parseAsync(root, { binary: true });
}

/** The model as binary PLY (ArrayBuffer), the basins' colours per vertex. */
export function modelPly(scene, { colorOf }) {
  const groups = domainGroups(scene, colorOf);
  const n = groups.reduce((s, g) => s + g.geometry.getAttribute('position').count, 0);
  const pos = new Float32Array(3 * n), col = new Float32Array(3 * n);
  let k = 0;
  const c = new THREE.Color();
  for (const g of groups) {
    const p = g.geometry.getAttribute('position');
    pos.set(p.array, 3 * k);
    c.set(g.color);  // into three's working (linear) space: the exporter writes the palette's sRGB bytes back
    for (let i = 0; i < p.count; i++) { col[3 * (k + i)] = c.r; col[3 * (k + i) + 1] = c.g; col[3 * (k + i) + 2] = c.b; }
    k += p.count;
  }
  const geo = new THREE.BufferGeometry();
  geo.setAttribute('position', new THREE.BufferAttribute(pos, 3));
  geo.setAttribute('color', new THREE.BufferAttribute(col, 3));
  return new Promise((resolve) => new PLYExporter().parse(new THREE.Mesh(geo), resolve, { binary: true, littleEndian: true }));
}
