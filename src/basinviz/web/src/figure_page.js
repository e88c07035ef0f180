// The one-file figure's client (esbuild entry → web/static/figure_bundle.js, embedded by basinviz/figure.py):
// reads the stored session from the page (<script id="bv-data" type="application/json">) and feeds it to the
// viewer — the same 'hello', 'started', 'catalog' and 'progress' messages and the same binary change frames a
// live session sends — decoding on the page's own thread (no worker file). The requests a live source would answer
// are answered here: slice previews from the stored leaves and labels (octree_preview.js); GLB / PLY are made in
// the page (model_export.js). No server, no network: it opens from a file:// URL.
import { Viewer, download } from './viewer.js';
import { viewerMarkup, rootToast } from './viewer_markup.js';
import { OctreePreview, b64bytes, inflate } from './octree_preview.js';
import { modelGlb, modelPly } from './model_export.js';
import { fmtInt } from './util.js';

// what a file with no server cannot do, said where the plane's controls are
const FIGURE_NOTE = 'This figure holds the model and its stored labels: the plane shows the octree preview '
  + '(no new classifications). Full slices and orbits need the system\'s classifier: basinviz.show("model.bvz") '
  + 'in a notebook, "basinviz slice model.bvz --axis … --at …", or the web app (basinviz serve) with the same system.';

function start() {
  const el = document.getElementById('bv-data');
  const data = JSON.parse(el.textContent);
  document.body.insertAdjacentHTML('beforeend', viewerMarkup({ title: data.title || '', note: FIGURE_NOTE }));
  const toast = rootToast(document);
  const started = data.messages.find((m) => m.type === 'started');
  let octree = null, building = null;  // built on the first preview request (a level-8 model: a second or more)
  const previewReady = () => {
    if (!building) {
      building = (async () => {
        const [levels, samples] = await Promise.all([inflate(b64bytes(data.preview.levels)), inflate(b64bytes(data.preview.samples))]);
        octree = new OctreePreview({ levels, samples, maxLevel: started.max_level, domain: started.domain });
        return octree;
      })();
      building.catch((e) => { console.error(`preview data: ${e.message}`); toast(`the stored preview data cannot be read: ${e.message}`); });
    }
    return building;
  };

  const send = (m) => {
    if (m.type === 'slice_preview') {
      previewReady().then((o) => {
        const labels = o.slice(m.axis, m.at, m.res);
        viewer.onJson({ type: 'slice', axis: m.axis, at: m.at, res: m.res, preview: true, domain: started.domain, labels });
      }, () => {});
    } else if (m.type === 'pick') {
      toast('orbits need a live session (basinviz serve, or basinviz.show in a notebook); this figure holds the model only', 'info');
    } else if (m.type === 'resync') {
      toast('the stored model cannot be decoded (the file is damaged)');
    }
  };
  const viewer = new Viewer({ root: document, send, toast, state: data.view || {}, saveLegend: () => {},
    hooks: { drawn: () => { document.getElementById('sTri').textContent = `${fmtInt(viewer.scene.triangles)} triangles`; } } });
  for (const m of data.messages) {
    if (m.type === 'frames') for (const f of m.frames) viewer.onBinary(b64bytes(f).buffer);
    else viewer.onJson(m);
  }
  viewer.title = data.title || viewer.title;

  const meta = { system: started.system, params: started.params, attractors: (data.messages.find((m) => m.type === 'catalog') || {}).attractors };
  const opts = { colorOf: (l) => viewer.legend.color(l), nameOf: (l) => viewer.legend.name(l), meta };
  const save = (buf, name, type) => {
    const url = URL.createObjectURL(new Blob([buf], { type }));
    download(url, name);
    setTimeout(() => URL.revokeObjectURL(url), 10000);
  };
  const base = (started.system || 'basinviz').replace(/[^\w.-]+/g, '_');
  document.getElementById('btnGlb').addEventListener('click', async () => save(await modelGlb(viewer.scene, opts), `${base}.glb`, 'model/gltf-binary'));
  document.getElementById('btnPly').addEventListener('click', async () => save(await modelPly(viewer.scene, opts), `${base}.ply`, 'application/octet-stream'));

  // automation hook (tests), as the web app's window.basinviz
  window.basinviz = {
    stats: () => ({ ...viewer.stats(), decoder: 'inline' }),
    viewer,
    scene: viewer.scene,
    preview: () => previewReady(),
    previewSlice: (axis, at, res) => Array.from(octree.slice(axis, at, res)),
    glb: () => modelGlb(viewer.scene, opts),
    ply: () => modelPly(viewer.scene, opts),
  };
}

start();
