// Cross-language tests: the JavaScript decoder must reproduce the Python reference decoder's arrays exactly.
// Vectors: $BASINVIZ_CODEC_VECTORS (written by tests/test_codec_js.py) and the committed tests/js/vectors/.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync, readdirSync, existsSync } from 'node:fs';
import { join, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { Decoder, MeshModel, CodecError, crc32, FORMAT_VERSION, SUB_LINE, SUB_M } from '../../src/basinviz/web/src/decoder.js';

const here = dirname(fileURLToPath(import.meta.url));
const dirs = [join(here, 'vectors')];
if (process.env.BASINVIZ_CODEC_VECTORS) dirs.push(process.env.BASINVIZ_CODEC_VECTORS);

function sessions(dir) {
  if (!existsSync(dir)) return {};
  const out = {};
  for (const f of readdirSync(dir).filter((f) => f.endsWith('.msg')).sort()) {
    const name = f.split('.')[0];
    (out[name] ||= []).push(join(dir, f));
  }
  return out;
}

const TYPED = { '<f8': Float64Array, '<f4': Float32Array, '<i4': Int32Array, '<u4': Uint32Array, '<i2': Int16Array, '|u1': Uint8Array, '|i1': Int8Array };

function expected(path) {
  const meta = JSON.parse(readFileSync(path.replace(/\.msg$/, '.expect.json'), 'utf8'));
  const bin = readFileSync(path.replace(/\.msg$/, '.expect.bin'));
  const buf = bin.buffer.slice(bin.byteOffset, bin.byteOffset + bin.byteLength);
  const arrays = {};
  for (const [k, [dt, off, n]] of Object.entries(meta.index)) arrays[k] = new TYPED[dt](buf, off, n);
  return { meta, arrays };
}

function get(msg, key) { return key.split('.').reduce((o, k) => o[k], msg); }

function sameArray(actual, exp, what) {
  assert.equal(actual.length, exp.length, `${what}: length`);
  for (let i = 0; i < exp.length; i++) {
    if (actual[i] !== exp[i]) assert.fail(`${what}[${i}]: got ${actual[i]}, expected ${exp[i]}`);
  }
}

function mutate(bytes, rng) {
  const b = Uint8Array.from(bytes);
  const kind = rng() * 3 | 0;
  if (kind === 0) return b.subarray(0, rng() * b.length | 0); // truncation
  if (kind === 1) { const i = rng() * b.length | 0; b[i] ^= 1 << (rng() * 8 | 0); return b; } // bit flip
  for (let k = 0; k < 4; k++) b[rng() * b.length | 0] = rng() * 256 | 0; // random bytes
  return b;
}

function lcg(seed) { let s = seed >>> 0; return () => { s = (Math.imul(s, 1664525) + 1013904223) >>> 0; return s / 4294967296; }; }

for (const dir of dirs) {
  for (const [name, files] of Object.entries(sessions(dir))) {
    test(`vectors ${name} (${files.length} messages) decode exactly as in Python`, () => {
      const dec = new Decoder();
      const model = new MeshModel();
      // random change sets and the encoder-fallback pair (one change set coded twice) are not a model's history
      const history = !/^(random|fallback)/.test(name);
      for (const f of files) {
        const msg = dec.decode(readFileSync(f), { fine: true });
        const { meta, arrays } = expected(f);
        assert.equal(msg.type, meta.type, f);
        if (meta.type === 'tables') assert.equal(msg.hash, meta.hash);
        if (meta.type === 'catalog') assert.deepEqual(msg.catalog, meta.catalog);
        if (meta.type === 'changes') {
          assert.equal(msg.step, meta.step); assert.equal(msg.level, meta.level); assert.equal(msg.maxLevel, meta.maxLevel);
        }
        for (const [k, a] of Object.entries(arrays)) sameArray(get(msg, k), a, `${f} ${k}`);
        if (meta.type === 'changes' && history) model.apply(msg);
        if (meta.type === 'changes') { // float32 lattice positions are exactly fine / 32
          for (const part of ['triangles', 'patches']) {
            const { positions, fine } = msg[part];
            assert.equal(positions.length, fine.length);
            for (let i = 0; i < fine.length; i++) if (positions[i] !== fine[i] / 32) assert.fail(`${f} ${part}.positions[${i}]`);
          }
        }
      }
      const arr = model.arrays();
      assert.equal(arr.front.length, model.triangleCount);
    });

    test(`vectors ${name}: mutated messages throw CodecError or decode, never hang or crash`, () => {
      const rng = lcg(12345);
      const bytes = files.map((f) => readFileSync(f));
      let threw = 0;
      for (let it = 0; it < 200; it++) {
        const dec = new Decoder();
        dec.decode(bytes[0]); // tables (or first message)
        const i = rng() * bytes.length | 0;
        const m = mutate(bytes[i], rng);
        try { dec.decode(m); } catch (e) {
          if (!(e instanceof CodecError)) throw e;
          threw++;
        }
      }
      assert.ok(threw > 150, `most mutations are detected (${threw}/200)`);
    });

    test(`vectors ${name}: mutated bodies with a valid checksum reach the decoder: only CodecError`, () => {
      const rng = lcg(777);
      const bytes = files.map((f) => readFileSync(f));
      let threw = 0, ok = 0;
      for (let it = 0; it < 300; it++) {
        const dec = new Decoder();
        for (let k = 0; k < bytes.length; k++) { // replay a prefix so streams and tables are in place
          const i = rng() * bytes.length | 0;
          if (k === i || k === bytes.length - 1) {
            const m = mutate(bytes[k], rng);
            if (m.length > 9) { const c = crc32(m, 0, m.length - 4); m[m.length - 4] = c & 255; m[m.length - 3] = (c >>> 8) & 255; m[m.length - 2] = (c >>> 16) & 255; m[m.length - 1] = c >>> 24; }
            try { dec.decode(m); ok++; } catch (e) { if (!(e instanceof CodecError)) throw e; threw++; }
            break;
          }
          dec.decode(bytes[k]);
        }
      }
      assert.equal(threw + ok, 300);
      assert.ok(threw > 0);
    });
  }
}

test('wrong version, bad magic and truncation give clear errors', () => {
  const dec = new Decoder();
  assert.equal(FORMAT_VERSION, 2);
  assert.throws(() => dec.decode(new Uint8Array([0x42, 0x56, 9, 3, 0, 0, 0, 0, 0])), /unsupported format version 9/);
  assert.throws(() => dec.decode(new Uint8Array([0x42, 0x56, 1, 3, 0, 0, 0, 0, 0])), /unsupported format version 1 \(this decoder reads version 2\)/);
  assert.throws(() => dec.decode(new Uint8Array([1, 2, 3, 4])), /bad magic/);
  assert.throws(() => dec.decode(new Uint8Array([0x42, 0x56, 2, 3, 50])), /truncated/);
  assert.throws(() => dec.decode(new Uint8Array([0x42, 0x56, 2, 7, 0, 0, 0, 0, 0])), /unknown message type 7/);
});

function frame(type, body) { // a valid frame around `body` (magic, version 2, type, varint length, CRC-32)
  const len = [];
  let n = body.length;
  do { len.push((n & 127) | (n > 127 ? 128 : 0)); n >>= 7; } while (n > 0);
  const m = new Uint8Array(4 + len.length + body.length + 4);
  m.set([0x42, 0x56, 2, type, ...len]); m.set(body, 4 + len.length);
  const c = crc32(m, 0, m.length - 4);
  m.set([c & 255, (c >>> 8) & 255, (c >>> 16) & 255, c >>> 24], m.length - 4);
  return m;
}

test('changes header: LIVE without CONTINUE, unknown flags, a CONTINUE message without its stream', () => {
  const dec = new Decoder();
  const body = (flags) => Uint8Array.from([4, flags, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]);
  assert.throws(() => dec.decode(frame(3, body(16))), /flag LIVE without CONTINUE/);
  assert.throws(() => dec.decode(frame(3, body(32))), /unknown flags 0x20/);
  assert.throws(() => dec.decode(frame(3, body(8 | 16))), /continues a stream/);
  const m = dec.decode(frame(3, body(0))); // an empty stateless change set decodes
  assert.equal(m.cells.count, 0);
});

test('sub-edge (line, segment) table is FORMAT.md\'s SUBLINE', () => {
  const spec = readFileSync(join(here, '../../docs/FORMAT.md'), 'utf8').match(/`\d+:\d+\/\d`/g).map((x) => x.slice(1, -1));
  assert.equal(spec.length, 60);
  assert.deepEqual(Array.from(SUB_LINE, (l, v) => `${v}:${l}/${SUB_M[v]}`), spec);
});
