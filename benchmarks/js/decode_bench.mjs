// JS decoder throughput (issue 5 target: >= 20 M triangles/s), called by benchmarks/bench_codec.py or alone:
//
//   node benchmarks/js/decode_bench.mjs DIR [--rounds 7] [--warmup 3] [--decoder a.js --decoder b.js ...] [--table]
//                                          [--warm-memo]
//
// DIR holds a whole session as m0000.msg, m0001.msg, ... (tables, catalog, changes messages in the order the
// server sent them) and optionally snapshot.bin (the final model as one stateless changes message). Each round
// decodes, per decoder (rounds interleave the decoders so they see the same machine load):
//   session  — every message in order with one fresh Decoder (wall time of the whole loop, performance.now()),
//   snapshot — the snapshot message, with a Decoder that already holds the tables,
//   reference — a loop producing the same output as the snapshot (9 float32 positions + front/back int16 per
//               triangle, freshly allocated like the decoder's arrays): an upper bound for any decoder,
//   floor     — Marching Cubes table expansion of the snapshot's binary cells with NO decoding at all: the
//               cells (origin, size, case, labels) are given as arrays, every vertex is its edge's midpoint,
//               output like the decoder's (non-indexed); what any symbolic format costs before a single bit
//               is read (issue 5: shows whether 20 M triangles/s is in reach on this machine).
// Warm-up rounds are discarded; the medians of the timed rounds are printed as JSON (M triangles/s) and, with
// --table, as a table with ratios measured in the same run.
import { readFileSync, readdirSync, existsSync } from 'node:fs';
import { resolve, join, dirname } from 'node:path';
import { pathToFileURL, fileURLToPath } from 'node:url';

const args = process.argv.slice(2);
const dir = args[0];
if (!dir) { console.error('usage: decode_bench.mjs DIR [--rounds N] [--warmup N] [--decoder PATH]... [--table]'); process.exit(2); }
let rounds = 7, warmup = 3, table = false, warmMemo = false;
const decoders = [];
for (let i = 1; i < args.length; i++) {
  if (args[i] === '--rounds') rounds = Math.max(1, +args[++i]);
  else if (args[i] === '--warmup') warmup = Math.max(0, +args[++i]);
  else if (args[i] === '--decoder') decoders.push(resolve(args[++i]));
  else if (args[i] === '--table') table = true;
  else if (args[i] === '--warm-memo') warmMemo = true;
  else { console.error(`unknown option ${args[i]}`); process.exit(2); }
}
if (!decoders.length) decoders.push(join(dirname(fileURLToPath(import.meta.url)), '../../src/basinviz/web/src/decoder.js'));

const msgs = readdirSync(dir).filter((f) => /^m\d+\.msg$/.test(f)).sort().map((f) => new Uint8Array(readFileSync(join(dir, f))));
const snapPath = join(dir, 'snapshot.bin');
const snap = existsSync(snapPath) ? new Uint8Array(readFileSync(snapPath)) : null;
if (!msgs.length) { console.error(`no m*.msg files in ${dir}`); process.exit(2); }
const tablesMsg = msgs.find((m) => m[3] === 1);

// the transition topology memo (transition.js next to the decoder) is cleared before every timed decode:
// a client starts with an empty memo (pass --warm-memo to keep it across rounds)
const mods = [];
for (const p of decoders) {
  const url = pathToFileURL(p).href, trUrl = new URL('./transition.js', url).href;
  let clear = () => {};
  if (!warmMemo && existsSync(fileURLToPath(trUrl))) { const tr = await import(trUrl); if (tr.clearMemo) clear = tr.clearMemo; }
  mods.push({ path: p, Decoder: (await import(url)).Decoder, clear });
}

const tris = (d) => (d.type === 'changes' ? d.triangles.count + d.patches.front.length : 0);
const cpuMs = (c0) => { const c = process.cpuUsage(c0); return (c.user + c.system) / 1000; };
function timeSession(Decoder) {
  const c0 = process.cpuUsage(), t0 = performance.now();
  const dec = new Decoder();
  let n = 0;
  for (let i = 0; i < msgs.length; i++) n += tris(dec.decode(msgs[i]));
  return { ms: performance.now() - t0, cpu: cpuMs(c0), tris: n };
}
function timeSnapshot(Decoder) {
  const dec = new Decoder();
  if (tablesMsg) dec.decode(tablesMsg);
  const c0 = process.cpuUsage(), t0 = performance.now();
  const d = dec.decode(snap);
  return { ms: performance.now() - t0, cpu: cpuMs(c0), tris: tris(d) };
}
let sink = 0;
function timeReference(T) { // the decoder's minimum output work for T triangles
  const c0 = process.cpuUsage(), t0 = performance.now();
  const pos = new Float32Array(9 * T), front = new Int16Array(T), back = new Int16Array(T);
  let x = 0;
  for (let t = 0; t < T; t++) {
    const b = 9 * t;
    for (let k = 0; k < 9; k++) { pos[b + k] = x * 0.03125; x = (x + 7) & 0xFFFF; }
    front[t] = x & 7; back[t] = (x >> 3) & 7;
  }
  sink += pos[T > 0 ? 9 * T - 1 : 0] + front[T >> 1];
  return { ms: performance.now() - t0, cpu: cpuMs(c0), tris: T };
}

// the floor loop's input: the snapshot's binary cells, decoded once (the work it leaves out is the decoding)
function floorInput(Decoder) {
  if (!snap || !tablesMsg) return null;
  const dec = new Decoder();
  const tb = dec.decode(tablesMsg), d = dec.decode(snap), c = d.cells, N = d.maxLevel;
  let C = 0;
  for (let k = 0; k < c.count; k++) if (c.kind[k] === 1) C++;
  const cells = new Int32Array(7 * C);
  let T = 0, j = 0;
  for (let k = 0; k < c.count; k++) {
    if (c.kind[k] !== 1) continue;
    let A = 32767, B = -32768;
    for (let q = 0; q < 8; q++) { const v = c.labels[8 * k + q]; if (v < A) A = v; if (v > B) B = v; }
    let cs = 0;
    for (let q = 0; q < 8; q++) if (c.labels[8 * k + q] === A) cs |= 1 << q;
    const u = tb.index[cs * 64 + 63];
    const S = 32 << (N - c.level[k]);
    cells.set([32 * c.origin[3 * k], 32 * c.origin[3 * k + 1], 32 * c.origin[3 * k + 2], S, u, B, A], 7 * j++);
    T += tb.offsets[u + 1] - tb.offsets[u];
  }
  // edge midpoints in half-cell units: edge e, axis a = e >> 2, the other axes b < c at (e & 1, e >> 1 & 1)
  const mid = new Int32Array(36);
  for (let e = 0; e < 12; e++) {
    const a = e >> 2, o = [0, 0, 0], oth = [0, 1, 2].filter((x) => x !== a);
    o[a] = 1; o[oth[0]] = 2 * (e & 1); o[oth[1]] = 2 * ((e >> 1) & 1);
    mid.set(o, 3 * e);
  }
  return { cells, C, T, offsets: tb.offsets, edges: tb.edges, mid };
}
function timeFloor(F) {
  const c0 = process.cpuUsage(), t0 = performance.now();
  const { cells, C, T, offsets, edges, mid } = F;
  const pos = new Float32Array(9 * T), front = new Int16Array(T), back = new Int16Array(T);
  let t = 0;
  for (let k = 0; k < C; k++) {
    const r = 7 * k, ox = cells[r], oy = cells[r + 1], oz = cells[r + 2], h = cells[r + 3] >> 1, u = cells[r + 4];
    const e0 = 3 * offsets[u], nt = offsets[u + 1] - offsets[u], B = cells[r + 5], A = cells[r + 6];
    for (let q = 0; q < nt; q++) {
      let o = 9 * t;
      for (let v = 0; v < 3; v++) {
        const e3 = 3 * edges[e0 + 3 * q + v];
        pos[o] = (ox + mid[e3] * h) * 0.03125; pos[o + 1] = (oy + mid[e3 + 1] * h) * 0.03125; pos[o + 2] = (oz + mid[e3 + 2] * h) * 0.03125;
        o += 3;
      }
      front[t] = B; back[t] = A; t++;
    }
  }
  sink += pos[T > 0 ? 9 * T - 1 : 0] + front[T >> 1];
  return { ms: performance.now() - t0, cpu: cpuMs(c0), tris: T };
}
let floorIn = null; // built after the first round: the first (cold JIT) session decode stays the process's first

const median = (a) => { const s = [...a].sort((x, y) => x - y); const n = s.length; return n % 2 ? s[(n - 1) / 2] : (s[n / 2 - 1] + s[n / 2]) / 2; };
const res = mods.map(() => ({ session: [], snapshot: [], sessionCpu: [], snapshotCpu: [], first: null }));
const ref = [], refCpu = [], flo = [], floCpu = [];
let sessionTris = 0, snapTris = 0;
for (let r = 0; r < warmup + rounds; r++) {
  for (let k = 0; k < mods.length; k++) {
    mods[k].clear();
    const s = timeSession(mods[k].Decoder);
    sessionTris = s.tris;
    if (r >= warmup) { res[k].session.push(s.ms); res[k].sessionCpu.push(s.cpu); }
    if (r === 0) res[k].first = s.ms; // the very first decode of the session: cold JIT, as in a fresh page
    if (snap) {
      mods[k].clear();
      const q = timeSnapshot(mods[k].Decoder);
      snapTris = q.tris;
      if (r >= warmup) { res[k].snapshot.push(q.ms); res[k].snapshotCpu.push(q.cpu); }
    }
  }
  const q = timeReference(snapTris || sessionTris);
  if (r >= warmup) { ref.push(q.ms); refCpu.push(q.cpu); }
  if (r === 0) floorIn = floorInput(mods[0].Decoder);
  if (floorIn) { const f = timeFloor(floorIn); if (r >= warmup) { flo.push(f.ms); floCpu.push(f.cpu); } }
}
const mtps = (n, ms) => n / ms / 1000;
const out = {
  messages: msgs.length, session_triangles: sessionTris, snapshot_triangles: snapTris, rounds, warmup,
  reference_Mtri_s: mtps(snapTris || sessionTris, median(ref)), reference_ms: median(ref),
  reference_Mtri_s_cpu: mtps(snapTris || sessionTris, median(refCpu)),
  floor_triangles: floorIn ? floorIn.T : null, floor_cells: floorIn ? floorIn.C : null,
  floor_Mtri_s: floorIn ? mtps(floorIn.T, median(flo)) : null, floor_Mtri_s_cpu: floorIn ? mtps(floorIn.T, median(floCpu)) : null,
  decoders: mods.map((m, k) => ({
    path: m.path,
    session_ms: median(res[k].session), session_Mtri_s: mtps(sessionTris, median(res[k].session)),
    snapshot_ms: snap ? median(res[k].snapshot) : null, snapshot_Mtri_s: snap ? mtps(snapTris, median(res[k].snapshot)) : null,
    session_Mtri_s_cpu: mtps(sessionTris, median(res[k].sessionCpu)),
    first_session_Mtri_s: mtps(sessionTris, res[k].first),
    snapshot_Mtri_s_cpu: snap ? mtps(snapTris, median(res[k].snapshotCpu)) : null,
  })),
  sink,
};
if (table) {
  console.log(`${msgs.length} messages, session ${sessionTris} triangles, snapshot ${snapTris}; median of ${rounds} rounds after ${warmup} warm-up`);
  console.log('M triangles/s, wall (performance.now) and CPU (process.cpuUsage) time of the whole loop');
  console.log(`${'decoder'.padEnd(44)} ${'session'.padStart(8)} ${'cpu'.padStart(6)} ${'snapshot'.padStart(9)} ${'cpu'.padStart(6)} ${'snap/ref'.padStart(9)} ${'vs first'.padStart(9)}`);
  const d0 = out.decoders[0], f = (x) => (x ?? NaN).toFixed(2);
  for (const d of out.decoders) {
    console.log(`${d.path.slice(-44).padEnd(44)} ${f(d.session_Mtri_s).padStart(8)} ${f(d.session_Mtri_s_cpu).padStart(6)} ${f(d.snapshot_Mtri_s).padStart(9)} ` +
      `${f(d.snapshot_Mtri_s_cpu).padStart(6)} ${((d.snapshot_Mtri_s ?? NaN) / out.reference_Mtri_s).toFixed(3).padStart(9)} ${(d0.session_ms / d.session_ms).toFixed(2).padStart(8)}x`);
  }
  for (const d of out.decoders) console.log(`first (cold JIT) session decode, ${d.path.slice(-30)}: ${f(d.first_session_Mtri_s)} M triangles/s`);
  console.log(`${'reference loop (same output as the snapshot)'.padEnd(44)} ${''.padStart(8)} ${''.padStart(6)} ${f(out.reference_Mtri_s).padStart(9)} ${f(out.reference_Mtri_s_cpu).padStart(6)}`);
  if (floorIn) console.log(`${'floor: MC expansion, no decoding'.padEnd(44)} ${''.padStart(8)} ${''.padStart(6)} ${f(out.floor_Mtri_s).padStart(9)} ${f(out.floor_Mtri_s_cpu).padStart(6)}` +
    `   (${floorIn.C} binary cells, ${floorIn.T} triangles of the snapshot)`);
} else console.log(JSON.stringify(out));
