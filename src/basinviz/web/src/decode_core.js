// The decoding core shared by the module Web Worker (decode_worker.js) and the in-page decoder (InlineDecoder,
// for pages without a worker file: the one-file figure, the notebook widget). The protocol is the worker's:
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

/** A decoding stream handler: `post(message, transfer)` receives every reply; returns `{handle(message),
 *  counters, triangles()}`. */
export function createDecodeCore(post) {
  let stream = 0, generation = 0, decoder = null, model = null, failed = false, lastSeq = 0, surfaced = false;
  // counters (the worker shows them to tests through its global scope)
  const counters = { streams: 0, frames: 0, changes: 0, dropped: 0, builds: 0, errors: 0, decodeMs: 0, buildMs: 0 };

  function fail(e, seq) {
    failed = true;
    counters.errors++;
    post({ type: 'error', stream, generation, seq, message: e && e.message ? e.message : String(e),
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
      post({ type: 'dropped', stream: m.stream, generation, seq: m.seq });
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
    post({ type: 'applied', stream, generation, seq: m.seq, changes, triangleCount: model.triangleCount, ms,
      building: auto });
    if (auto) { surfaced = true; build(true); }
  }

  function onBuild(m) {
    if (m.stream !== stream || failed || model === null) {
      post({ type: 'model', stream: m.stream, generation, skipped: true });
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
      post({ type: 'model', stream, generation, skipped: true, auto });
      return;
    }
    const ms = performance.now() - t0;
    counters.builds++;
    counters.buildMs += ms;
    post({ type: 'model', stream, generation, seq: lastSeq, triangleCount: model.triangleCount, groups, ms, auto },
      groups.map((g) => g.positions.buffer));
  }

  function handle(m) {
    switch (m && m.type) {
      case 'stream': onStream(m); break;
      case 'frame': onFrame(m); break;
      case 'build': onBuild(m); break;
      default: fail(new Error(`decode worker: unknown message ${JSON.stringify(m && m.type)}`), lastSeq);
    }
  }
  return { handle, counters, triangles: () => (model ? model.triangleCount : 0) };
}

/** The decoding core on the page's own thread behind the Worker interface (postMessage / onmessage): the same
 *  messages, in the same order, each handled in a microtask (the page needs no separate worker script). */
export class InlineDecoder {
  constructor() {
    this.onmessage = null;
    this.onerror = null;
    this.onmessageerror = null;
    this.core = createDecodeCore((msg) => queueMicrotask(() => { if (this.onmessage) this.onmessage({ data: msg }); }));
  }

  postMessage(m) {
    queueMicrotask(() => {
      try {
        this.core.handle(m);
      } catch (e) {  // as an uncaught error in a worker: the page resynchronises
        if (this.onerror) this.onerror({ message: e.message || String(e), filename: 'inline decoder', preventDefault() {} });
      }
    });
  }

  terminate() { this.onmessage = null; }
}
