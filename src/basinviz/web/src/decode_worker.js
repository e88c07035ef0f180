// Decoding worker (module Web Worker): owns the codec stream's Decoder and the MeshModel (./decoder.js) off the
// main thread, and builds the per-label draw arrays (./geometry.js) when main asks; the positions go back as
// transferred buffers, so the main thread only uploads ready-made Float32Arrays to three.js (§3.3, §5).
// The protocol and the code are ./decode_core.js's (shared with the in-page decoder).
import { createDecodeCore } from './decode_core.js';

const core = createDecodeCore((msg, transfer) => self.postMessage(msg, transfer || []));
// counters, readable from a test through the worker's global scope
self.basinvizWorker = { counters: core.counters, triangles: core.triangles };
self.onmessage = (ev) => core.handle(ev.data);
