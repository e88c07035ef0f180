// Decoding worker (module Web Worker): owns the codec stream's Decoder and the MeshModel (./decoder.js) off the
// main thread, and builds the per-label draw arrays (./geometry.js) when main asks; the positions go back as
// transferred buffers, so the main thread only uploads ready-made Float32Arrays to three.js (§3.3, §5).
//
// Protocol (every message carries the `stream` it belongs to and that stream's `generation`)
//   main -> worker
//     {type:'stream', stream, generation}   start a fresh codec stream: new Decoder and MeshModel
//                                           (main sends it on 'started' and on 'reset')
//     {type:'frame', stream, seq, buf}      one binary WebSocket frame (ArrayBuffer, transferred)
//     {type:'build', stream}                build the label groups of the model as it is now
//   worker -> main
//     {type:'applied', stream, generation, seq, changes, triangleCount, ms, building}   a frame was decoded and
//         applied in ms milliseconds (building: a 'model' with auto = true follows)
//     {type:'dropped', stream, generation, seq}    a frame of an old or failed stream was not decoded
//     {type:'error', stream, generation, seq, message, codec}   decoding/applying/building failed: the worker
//         drops every frame of this stream until the next 'stream' (main resyncs); codec = CodecError
//     {type:'model', stream, generation, seq, triangleCount, groups:[{label, boundary, positions}], ms, auto}
//         (seq: the last frame applied; positions buffers are transferred) or {type:'model', ..., skipped:true};
//         auto = true: built unasked right after the frame that gave the stream its first triangles (the
//         first surface, and the model after a resync, without waiting for a request)
// Frames are processed strictly in the order they were posted (one event queue, no async work).

import { Decoder, MeshModel, CodecError } from './decoder.js';
import { buildLabelGroups } from './geometry.js';

let stream = 0, generation = 0, decoder = null, model = null, failed = false, lastSeq = 0, surfaced = false;
// counters, readable from a test through the worker's global scope
const counters = { streams: 0, frames: 0, changes: 0, dropped: 0, builds: 0, errors: 0, decodeMs: 0, buildMs: 0 };
self.basinvizWorker = { counters, triangles: () => (model ? model.triangleCount : 0) };

function fail(e, seq) {
  failed = true;
  counters.errors++;
  self.postMessage({ type: 'error', stream, generation, seq, message: e && e.message ? e.message : String(e),
    codec: e instanceof CodecError, stack: e && e.stack ? String(e.stack) : '' });
}

function onStream(m) {
  stream = m.stream; generation = m.generation;
  decoder = new Decoder(); model = new MeshModel(); failed = false; lastSeq = 0; surfaced = false;
  counters.streams++;
}

function onFrame(m) {
  if (m.stream !== stream || failed || decoder === null) {
    counters.dropped++;
    self.postMessage({ type: 'dropped', stream: m.stream, generation, seq: m.seq });
    return;
  }
  const t0 = performance.now();
  let changes = false;
  try {
    const msg = decoder.decode(m.buf);
    if (msg.type === 'changes') { model.apply(msg); changes = true; counters.changes++; }
  } catch (e) {
    fail(e, m.seq);
    return;
  }
  const ms = performance.now() - t0;
  counters.frames++;
  counters.decodeMs += ms;
  lastSeq = m.seq;
  const auto = !surfaced && model.triangleCount > 0;
  self.postMessage({ type: 'applied', stream, generation, seq: m.seq, changes, triangleCount: model.triangleCount, ms,
    building: auto });
  if (auto) { surfaced = true; build(true); }
}

function onBuild(m) {
  if (m.stream !== stream || failed || model === null) {
    self.postMessage({ type: 'model', stream: m.stream, generation, skipped: true });
    return;
  }
  build(false);
}

function build(auto) {
  const t0 = performance.now();
  let groups;
  try {
    groups = buildLabelGroups(model.arrays());
  } catch (e) {
    fail(e, lastSeq);
    self.postMessage({ type: 'model', stream, generation, skipped: true, auto });
    return;
  }
  const ms = performance.now() - t0;
  counters.builds++;
  counters.buildMs += ms;
  self.postMessage({ type: 'model', stream, generation, seq: lastSeq, triangleCount: model.triangleCount, groups, ms, auto },
    groups.map((g) => g.positions.buffer));
}

self.onmessage = (ev) => {
  const m = ev.data;
  switch (m && m.type) {
    case 'stream': onStream(m); break;
    case 'frame': onFrame(m); break;
    case 'build': onBuild(m); break;
    default: fail(new Error(`decode worker: unknown message ${JSON.stringify(m && m.type)}`), lastSeq);
  }
};
