"""Codec benchmark (§3.3, §5): wire bytes of a whole progressive Game3D session, lossless.

    .venv/bin/python benchmarks/bench_codec.py [--level 8] [--smoothing 0] [--repeat 5]

Runs ``octree.Refiner`` on the default Game3D system to ``--level`` (smooth order), encodes every
change set in order (plus the tables and catalog messages), decodes them in Python and in node
(the browser decoder), and compares — in the same run, on the final model — with raw float32 +
uint32, zstd of raw, Draco at 11 and 14 quantisation bits (lossy, no labels), meshoptimizer +
zstd (lossless uint16 positions; triangles sorted by label pair, labels delta-coded), and the seed's 35 bits/triangle + 51 bits/cell.
The machine is shared: throughputs are medians of ``--repeat`` runs, CPU time where noted.
"""
from __future__ import annotations

import argparse
import json
import shutil
import statistics
import subprocess
import tempfile
import time
import zlib
from pathlib import Path

import numpy as np

from basinviz import codec, systems
from basinviz.octree.changes import ChangeSet, Model
from basinviz.octree.refine import Refiner
from timing import median_time

ROOT = Path(__file__).resolve().parents[1]

JS_BENCH = ROOT / "benchmarks" / "js" / "decode_bench.mjs"  # the JS decoder's harness (see its header)


def js_decode_bench(node, messages, snapshot_msg, *, rounds=7, warmup=3):
    """Run the JS decoder harness on the session's messages (in order) and the snapshot message."""
    with tempfile.TemporaryDirectory() as tmp:
        for i, m in enumerate(messages):
            Path(tmp, f"m{i:04d}.msg").write_bytes(m)
        Path(tmp, "snapshot.bin").write_bytes(snapshot_msg)
        p = subprocess.run([node, str(JS_BENCH), tmp, "--rounds", str(rounds), "--warmup", str(warmup)],
                           capture_output=True, text=True, timeout=1800)
    if p.returncode != 0:
        return {"js_error": p.stderr[-500:]}
    j = json.loads(p.stdout)
    d = j["decoders"][0]
    return {"js_session_Mtri_s": d["session_Mtri_s"], "js_session_Mtri_s_cpu": d["session_Mtri_s_cpu"],
            "js_snapshot_Mtri_s": d["snapshot_Mtri_s"], "js_snapshot_Mtri_s_cpu": d["snapshot_Mtri_s_cpu"],
            "js_first_session_Mtri_s": d["first_session_Mtri_s"],  # first decode in a fresh process (cold JIT)
            "js_reference_loop_Mtri_s": j["reference_Mtri_s"],
            # MC table expansion of the snapshot's binary cells with no decoding at all (decode_bench.mjs)
            "js_floor_no_decoding_Mtri_s": j.get("floor_Mtri_s"),
            "js_snapshot_vs_reference": d["snapshot_Mtri_s"] / j["reference_Mtri_s"]}


def snapshot(model, *, max_level, step=0) -> ChangeSet:
    """The final model as one change set (what a client joining late receives); with the cells'
    optional samples when the model has them for every cell (transition cells then go implied)."""
    ids = np.array(sorted(model.cells), np.int64)
    kind, labels, tris, fr, bk, off = [], [], [], [], [], [0]
    for cid in ids.tolist():
        k, lab, t, f, b = model.cells[cid]
        kind.append(k)
        labels.append(lab)
        tris.append(t)
        fr.append(f)
        bk.append(b)
        off.append(off[-1] + len(t))
    pids = np.array(sorted(model.patches), np.int64)
    pt, pb, po = [], [], [0]
    for pid in pids.tolist():
        t, b = model.patches[pid]
        pt.append(t)
        pb.append(b)
        po.append(po[-1] + len(t))
    opt = getattr(model, "optional", {})
    optional = (np.array([opt[c] for c in ids.tolist()], np.int16).reshape(-1, 18)
                if all(c in opt for c in ids.tolist()) else None)
    return ChangeSet(step=step, level=max_level, unit=-1, max_level=max_level, removed=np.zeros(0, np.int64),
                     ids=ids, kind=np.array(kind, np.uint8), labels=np.array(labels, np.int16).reshape(-1, 8),
                     offsets=np.array(off, np.int64), triangles=np.concatenate(tris).astype(np.int32),
                     front=np.concatenate(fr).astype(np.int16), back=np.concatenate(bk).astype(np.int16),
                     boundary_ids=pids, boundary_offsets=np.array(po, np.int64),
                     boundary_triangles=np.concatenate(pt).astype(np.int32), boundary_back=np.concatenate(pb),
                     optional=optional)


def indexed(tris_fine):
    """Triangle soup (fine units) → unique vertices + uint32 faces."""
    v = tris_fine.reshape(-1, 3)
    uniq, inv = np.unique(v, axis=0, return_inverse=True)
    return uniq, inv.reshape(-1, 3).astype(np.uint32)


def others(tris, front, back, n_cells, max_level, *, decode_speed=None):
    """Bytes of the final model in other representations; with ``decode_speed`` (a dict) also the
    native (C++) decode throughput of Draco and meshoptimizer, M triangles/s, median of 7."""
    import zstandard

    out = {}
    T = tris.shape[0]
    verts, faces = indexed(tris)
    dom = float(32 << max_level)
    vf = (verts / dom).astype(np.float32)
    lab = np.stack([front, back], 1).astype(np.int16)
    raw = vf.tobytes() + faces.tobytes()
    out["raw float32 + uint32 (no labels)"] = len(raw)
    out["raw float32 + uint32 + int16 labels"] = len(raw) + lab.nbytes
    z = zstandard.ZstdCompressor(level=19)
    out["zstd-19 of raw + labels"] = len(z.compress(raw + lab.tobytes()))
    try:
        import DracoPy

        for q in (11, 14):
            blob = DracoPy.encode(vf, faces, quantization_bits=q, compression_level=10)
            out[f"Draco {q} bits (lossy, no labels)"] = len(blob)
            if decode_speed is not None:
                decode_speed[f"Draco {q} bits, native decoder"] = T / median_time(lambda: DracoPy.decode(blob)) / 1e6
    except Exception as e:  # noqa: BLE001
        out["Draco"] = f"unavailable: {e}"
    try:
        import meshoptimizer as mo

        # fair to meshoptimizer: triangles sorted by their (front, back) label pair, the vertex cache
        # optimised within each label run (runs stay contiguous), labels delta-coded along the sorted
        # order (mostly zeros) before zstd — the layout a user of meshoptimizer would choose
        order = np.lexsort((lab[:, 1], lab[:, 0]))
        lab_s, faces_s = lab[order], faces[order]
        run_start = np.flatnonzero(np.r_[True, np.any(lab_s[1:] != lab_s[:-1], axis=1)])
        idx = faces_s.ravel().copy()
        for a_, b_ in zip(run_start, np.r_[run_start[1:], len(faces_s)]):
            part = idx[3 * a_:3 * b_].copy()
            mo.optimize_vertex_cache(part, part, len(part), len(verts))
            idx[3 * a_:3 * b_] = part
        vq = np.zeros((len(verts), 4), np.uint16)  # lossless: fine units fit 16 bits up to level 11
        vq[:, :3] = verts
        dst = np.zeros_like(vq)
        nv = mo.optimize_vertex_fetch(dst, idx, vq, len(idx), len(verts), 8)
        enc = mo.encode_vertex_buffer(dst[:nv], nv, 8) + mo.encode_index_buffer(idx, len(idx), nv)
        lab_delta = np.diff(lab_s.astype(np.int32), axis=0, prepend=0).astype(np.int16)
        out["meshoptimizer + zstd (lossless, labels sorted + delta-coded)"] = (
            len(z.compress(enc)) + len(z.compress(lab_delta.tobytes())))
        # as before issue 16, for comparison: cache order over all triangles, raw int16 label pairs
        idx0 = faces.ravel().copy()
        mo.optimize_vertex_cache(idx0, idx0, len(idx0), len(verts))
        dst0 = np.zeros_like(vq)
        nv0 = mo.optimize_vertex_fetch(dst0, idx0, vq, len(idx0), len(verts), 8)
        enc0 = mo.encode_vertex_buffer(dst0[:nv0], nv0, 8) + mo.encode_index_buffer(idx0, len(idx0), nv0)
        out["meshoptimizer + zstd (unsorted, raw int16 labels)"] = len(z.compress(enc0)) + len(z.compress(lab.tobytes()))
        if decode_speed is not None:
            ev, ei = mo.encode_vertex_buffer(dst[:nv], nv, 8), mo.encode_index_buffer(idx, len(idx), nv)
            decode_speed["meshoptimizer, native decoder (before zstd)"] = T / median_time(
                lambda: (mo.decode_vertex_buffer(nv, 8, ev), mo.decode_index_buffer(len(idx), 4, ei))) / 1e6
    except Exception as e:  # noqa: BLE001
        out["meshoptimizer"] = f"unavailable: {e}"
    out["seed: 35 bits/triangle + 51 bits/cell"] = int((35 * T + 51 * n_cells) / 8)
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--level", type=int, default=8)
    ap.add_argument("--smoothing", type=float, default=0.0)
    ap.add_argument("--curvature", type=float, default=0.0)
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--json", type=Path, default=None, help="also write the numbers here")
    a = ap.parse_args(argv)

    def run(schedule):
        t0 = time.perf_counter()
        r = Refiner(systems.system("game3d"), max_level=a.level, smoothing=a.smoothing, curvature=a.curvature)
        css = []
        if schedule == "pass":  # one change set per pass level (all units at once)
            r.run(on_change=css.append)
        else:  # the server's schedule (server/refiner_engine.py RefinerEngine.step, its constants)
            from basinviz.server import refiner_engine as E

            while not r.done:
                open_ = ~r.udone
                n = int(open_.sum()) if r.initialized else int(r.upass.shape[0])
                p = int(r.upass[open_].max()) if r.initialized and n else E.ROOT_PASS
                units = max(1, -(-n // (E.STEPS_PER_PASS if p >= E.SPLIT_FROM else 1)))
                css.append(r.step(None, units=units, order=E.ORDER))
        return r, css, time.perf_counter() - t0

    r1, css1, _ = run("pass")
    n1 = r1.current_model().n_triangles
    pass_bytes = len(codec.encode_tables()) + len(codec.encode_catalog(r1.catalog)) + sum(
        len(codec.encode_changes(cs)) for cs in css1)
    del css1
    r, css, t_ref = run("server")
    final = Model()  # the client's model (replayed change sets: keeps the cells' optional samples)
    for cs in css:
        final.apply(cs)
    n_final = final.n_triangles
    assert n_final == r.current_model().n_triangles
    print(f"Game3D session to level {a.level}, server schedule: {len(css)} change sets, {n_final} final triangles, "
          f"refinement {t_ref:.1f} s (smoothing {a.smoothing}, curvature {a.curvature})")
    print(f"(one change set per pass: {pass_bytes} bytes, {pass_bytes / n1:.3f} B per final triangle)")

    codec.encode_changes(css[0])  # JIT warm-up (numba cache)
    codec.decode(codec.encode_changes(css[0]))
    tables_msg = codec.encode_tables()
    catalog_msg = codec.encode_catalog(r.catalog)
    msgs, rows, enc_t, dec_t = [], [], [], []
    stream = codec.ChangesEncoder()
    stream_msgs, stream_parts, stream_counts = [], {}, {}
    for cs in css:  # what the server sends: one continuing stream
        m, st = stream.encode(cs, return_stats=True)
        stream_msgs.append(m)
        for k, v in {**st["parts_bytes"], **st["parts_detail"]}.items():
            stream_parts[k] = stream_parts.get(k, 0.0) + v
        for k in ("transition_cells", "implied_transition_cells", "transition_fallbacks"):
            stream_counts[k] = stream_counts.get(k, 0) + st[k]
        stream_counts["live_messages"] = stream_counts.get("live_messages", 0) + bool(st["flags"] & 16)
    client = codec.ClientModel()
    client.feed(tables_msg)
    t = time.process_time()
    for m in stream_msgs:
        client.feed(m)
    t_stream_dec = time.process_time() - t
    assert client.n_triangles == n_final
    for cs in css:
        te = []
        for _ in range(max(1, a.repeat // 2)):
            t = time.process_time()
            m, st = codec.encode_changes(cs, return_stats=True)
            te.append(time.process_time() - t)
        td = []
        for _ in range(max(1, a.repeat // 2)):
            t = time.process_time()
            codec.decode(m)
            td.append(time.process_time() - t)
        enc_t.append(statistics.median(te))
        dec_t.append(statistics.median(td))
        msgs.append(m)
        added = len(cs.triangles) + len(cs.boundary_triangles)
        rows.append((cs.step, cs.level, len(cs.removed), len(cs.ids), added, len(m), len(m) / max(added, 1), st))
    print("\nper message:")
    print(f"{'step':>4} {'lvl':>3} {'removed':>8} {'added':>8} {'+tris':>8} {'bytes':>8} {'B/+tri':>7} "
          f"{'trees':>7} {'cells':>7} {'patch':>6} {'implied':>8} {'explicit':>8}")
    show = set(range(min(6, len(rows)))) | set(range(0, len(rows), max(1, len(rows) // 12))) | {len(rows) - 1}
    for i_, (s, lv, R, C, T, nb, bpt, st) in enumerate(rows):
        if i_ not in show:
            continue
        print(f"{s:>4} {lv:>3} {R:>8} {C:>8} {T:>8} {nb:>8} {bpt:>7.3f} {st['bytes_trees']:>7} "
              f"{st['bytes_cells']:>7} {st['bytes_patches']:>6} {st['implied_cells']:>8} {st['explicit_cells']:>8}")
    changes_bytes = sum(len(m) for m in msgs)
    total = changes_bytes + len(tables_msg) + len(catalog_msg)
    sent_tris = sum(r_[4] for r_ in rows)
    snap_cs = snapshot(final, max_level=a.level)
    snap, snap_st = codec.encode_changes(snap_cs, return_stats=True)
    d = codec.decode(snap)
    assert d.n_triangles == n_final
    t_snap_dec = median_time(lambda: codec.decode(snap), n=max(3, a.repeat))
    stream_total = sum(len(m) for m in stream_msgs) + len(tables_msg) + len(catalog_msg)
    res = {
        "one_change_set_per_pass_B_per_final_tri": pass_bytes / n1,
        "stream_session_bytes": stream_total, "stream_session_B_per_final_tri": stream_total / n_final,
        "stream_py_decode_Mtri_s": sum(r_[4] for r_ in rows) / t_stream_dec / 1e6,
        "level": a.level, "final_triangles": n_final, "change_sets": len(css), "triangles_sent": sent_tris,
        "tables_bytes": len(tables_msg), "catalog_bytes": len(catalog_msg), "changes_bytes": changes_bytes,
        "session_bytes": total, "session_B_per_final_tri": total / n_final,
        "session_B_per_final_tri_without_tables": changes_bytes / n_final,
        "snapshot_bytes": len(snap), "snapshot_B_per_tri": len(snap) / n_final,
        "snapshot_py_decode_Mtri_s": n_final / t_snap_dec / 1e6,
        "py_encode_Mtri_s": sent_tris / sum(enc_t) / 1e6, "py_decode_Mtri_s": sent_tris / sum(dec_t) / 1e6,
        **{f"stream_{k}": v for k, v in stream_counts.items()},
        "snapshot_transition_fallbacks": snap_st["transition_fallbacks"],
        "snapshot_implied_transition_cells": snap_st["implied_transition_cells"],
    }
    # entropy coding leaves nothing for a general-purpose compressor (permessage-deflate etc.)
    blob = b"".join(msgs)
    res["deflate_of_messages_ratio"] = len(zlib.compress(blob, 9)) / len(blob)
    try:
        import brotli
        import zstandard

        res["brotli_of_messages_ratio"] = len(brotli.compress(blob, quality=11)) / len(blob)
        res["zstd_of_messages_ratio"] = len(zstandard.ZstdCompressor(level=19).compress(blob)) / len(blob)
    except ImportError:
        pass
    # JavaScript decoder under node: whole stream session and the snapshot, wall time over the whole loop,
    # median of the timed rounds, and a reference loop writing the same output (benchmarks/js/decode_bench.mjs)
    node = shutil.which("node")
    if node:
        res.update(js_decode_bench(node, [tables_msg, catalog_msg] + stream_msgs, snap, rounds=max(5, a.repeat)))
    print("\nwhere the bytes go (information accounting of the encoder; bytes, share):")
    snap_parts = {**snap_st["parts_bytes"], **snap_st["parts_detail"]}
    tot_s, tot_n = sum(stream_parts[k] for k in snap_st["parts_bytes"]), sum(snap_st["parts_bytes"].values())
    print(f"  {'part':<30} {'stream':>10} {'share':>6} {'snapshot':>10} {'share':>6}")
    for k, v in stream_parts.items():
        w = snap_parts[k]
        name = k if k in snap_st["parts_bytes"] else "  of which " + k
        print(f"  {name:<30} {v:>10.0f} {v / tot_s:>6.1%} {w:>10.0f} {w / tot_n:>6.1%}")
    res["stream_parts_bytes"] = {k: float(v) for k, v in stream_parts.items()}
    res["snapshot_parts_bytes"] = {k: float(v) for k, v in snap_parts.items()}
    print("\nsession:")
    for k, v in res.items():
        print(f"  {k:<42} {v:.4g}" if isinstance(v, float) else f"  {k:<42} {v}")
    tris = np.asarray(snap_cs.triangles)
    native = {}
    cmp = others(np.concatenate([tris, snap_cs.boundary_triangles]),
                 np.concatenate([snap_cs.front, np.full(len(snap_cs.boundary_back), -3, np.int16)]),
                 np.concatenate([snap_cs.back, snap_cs.boundary_back]), len(snap_cs.ids), a.level,
                 decode_speed=native)
    cmp = {"basinviz codec snapshot (lossless, labels)": len(snap),
           "basinviz codec whole session, stream (server)": stream_total,
           "basinviz codec whole session, stateless messages": total,
           "basinviz codec whole session, one change set per pass": pass_bytes, **cmp}
    print(f"\nfinal model, {n_final} triangles (bytes, bytes/triangle, ratio to the codec snapshot):")
    for k, v in cmp.items():
        if isinstance(v, int):
            print(f"  {k:<48} {v:>10} {v / n_final:>8.3f} {v / len(snap):>8.2f}x")
        else:
            print(f"  {k:<48} {v}")
    res["compare"] = cmp
    # decode speed of the final model, same run (issue 5 target: JS >= 20 M triangles/s)
    speed = {"basinviz JS decoder, snapshot (node)": res.get("js_snapshot_Mtri_s"),
             "basinviz JS decoder, whole session (node)": res.get("js_session_Mtri_s"),
             "basinviz Python decoder, snapshot": res.get("snapshot_py_decode_Mtri_s"),
             **native,
             "JS floor: MC table expansion, no decoding": res.get("js_floor_no_decoding_Mtri_s"),
             "JS reference loop: write the output only": res.get("js_reference_loop_Mtri_s")}
    base = speed["basinviz JS decoder, snapshot (node)"]
    print("\ndecode throughput (M triangles/s, ratio to the JS decoder on the snapshot):")
    for k, v in speed.items():
        if isinstance(v, float):
            print(f"  {k:<48} {v:>8.2f} {v / base if base else float('nan'):>8.2f}x")
    res["decode_speed_Mtri_s"] = speed
    if a.json:
        a.json.write_text(json.dumps(res, indent=1))
    return res


if __name__ == "__main__":
    main()
