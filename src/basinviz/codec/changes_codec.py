"""``changes`` message (docs/FORMAT.md §4, format version 2): exactly one octree change set, lossless.

Encoder: cell ids → octree-coded sets (Morton order; removed cells against the stream's live
cells when it continues, flag ``LIVE``); per added cell its kind, corner labels (cache, parent
prediction, palette), and either *implied* triangles — a binary cell whose triangles equal the
generated table's (only vertex offsets sent), or a transition cell (§3.1.2) sent as its 18
optional samples, rebuilt by ``octree.transition.pattern_topology`` (each cell verified: the
decoder's reconstruction must equal its triangles exactly, else it goes explicit) — or
*explicit* triangles (vertices on the cell's 24 surface lines or free points; labels per
triangle). Domain-boundary patches follow as small triangle soups. Everything is range coded
with adaptive models (§3.3).
"""
from __future__ import annotations

import hashlib
from dataclasses import dataclass

import numpy as np

from ..lattice import FINE, LEVEL_SHIFT, MAX_LEVEL
from ..octree.changes import gather_segments
from .cell_hash import cell_hash_kernel
from .decode_kernel import decode_changes_kernel
from .encode_kernel import encode_changes_kernel
from .encode_parts import ACCOUNT, ACCOUNT_DETAIL
from .errors import ERRORS, CodecError
from .framing import T_CHANGES, frame, get_varint, put_varint
from .kernel_primitives import CACHE_BITS, MISSING
from .transition_kernels import transition_ranks_kernel, transition_verify_kernel
from .models import MAX_PALETTE, MAX_TRANSITION_TRIS, N_PROBS
from .tables_codec import Tables, default_tables
from . import transitions as _tr

FLAG_TABLES = 1
FLAG_LABELS_EXACT = 2  # a lattice point's label repeats exactly: known corners cost nothing
FLAG_POSITIONS_EXACT = 4  # a global segment's vertex repeats exactly: known vertices cost nothing
FLAG_CONTINUE = 8  # models and caches continue from the previous changes message of the stream
FLAG_LIVE = 16  # removed cells are coded against the stream's live cells (needs CONTINUE)


class StreamState:
    """Adaptive probabilities and caches carried from one ``changes`` message to the next.

    One per connection and direction (``ChangesEncoder`` on the server, ``ClientModel`` / the JS
    ``Decoder`` on the client); messages must then be decoded in the order they were encoded.
    """

    def __init__(self):
        self.valid = False
        self.max_level = -1
        self.arrays = None
        self.live = None  # transitions.LiveSet: cells added and not removed by the stream so far

    @staticmethod
    def fresh():
        n = 1 << CACHE_BITS
        return [np.full(N_PROBS, 1024, np.int32), np.full(n, -1, np.int64), np.zeros(n, np.int64),
                np.full(n, -1, np.int64), np.zeros(n, np.int64)]

    def start(self, N: int, cont: bool):
        if cont and self.valid and self.max_level == N:
            return [a.copy() for a in self.arrays]
        return self.fresh()

    def live_for(self, N: int, cont: bool):
        """The live cells a message starts from (empty unless it continues the stream)."""
        if cont and self.valid and self.max_level == N and self.live is not None:
            return self.live
        return _tr.LiveSet()

    def commit(self, arrays, N: int, live=None, removed=None, added=None):
        self.arrays = arrays
        self.max_level = N
        self.valid = True
        if live is not None:
            live.apply(removed, added, N)
            self.live = live

    def invalidate(self):
        self.valid = False
        self.arrays = None
        self.live = None


@dataclass(frozen=True)
class DecodedChanges:
    """One decoded change set; same fields and meaning as ``octree.ChangeSet``.

    Added cells come in the message's order (ascending Morton order of their origin at the
    finest level, i.e. octree pre-order); ``triangles int32[T,3,3]`` fine units.
    """

    step: int
    level: int
    max_level: int
    removed: np.ndarray
    ids: np.ndarray
    kind: np.ndarray
    labels: np.ndarray
    offsets: np.ndarray
    triangles: np.ndarray
    front: np.ndarray
    back: np.ndarray
    boundary_ids: np.ndarray
    boundary_offsets: np.ndarray
    boundary_triangles: np.ndarray
    boundary_back: np.ndarray
    boundary_front: np.ndarray
    optional: np.ndarray | None = None  #: int16[C,18] samples of implied transition cells (MISSING elsewhere)
    stats: dict | None = None

    type = "changes"

    @property
    def n_triangles(self) -> int:
        return int(self.triangles.shape[0] + self.boundary_triangles.shape[0])


def _i64(a):
    return np.ascontiguousarray(np.asarray(a), np.int64)


def _split_ids(ids, N):
    ids = _i64(ids)
    lev = ids >> LEVEL_SHIFT
    mor = ids & ((1 << LEVEL_SHIFT) - 1)
    if ids.size and (lev.min() < 0 or lev.max() > N):
        raise CodecError(f"cell id with a level outside 0..{N}")
    if ids.size and (mor >> (3 * lev)).any():
        raise CodecError("cell id with a Morton code outside its level")
    return lev, mor


def _order(lev, mor, N):
    fkey = mor << (3 * (N - lev))
    perm = np.lexsort((lev, fkey))
    return perm, fkey[perm]


def encode_changes(change_set, *, max_level: int | None = None, tables: Tables | None = None,
                   implied: bool = True, state: StreamState | None = None, return_stats: bool = False):
    """Encode one change set (an ``octree.ChangeSet`` or any object with its fields) → bytes.

    ``max_level``: N of the lattice (default ``change_set.max_level``). ``tables``: the MC tables
    the client received (default: the generated ones). ``implied=False`` sends every cell's
    triangles explicitly (a valid, larger encoding). ``state``: a :class:`StreamState` carried
    across the messages of one connection (smaller messages: the adaptive models and caches
    continue); the decoder must then see every message in order (``ClientModel`` does).
    """
    cs = change_set
    N = int(max_level if max_level is not None else getattr(cs, "max_level"))
    if not 0 <= N <= MAX_LEVEL:
        raise CodecError(f"max_level must be in 0..{MAX_LEVEL}, got {N}")
    step = int(getattr(cs, "step", 0) or 0)
    level = int(getattr(cs, "level", 0) or 0)
    removed = _i64(cs.removed)
    ids = _i64(cs.ids)
    C = ids.shape[0]
    kind = np.ascontiguousarray(cs.kind, np.uint8)
    labels = np.ascontiguousarray(cs.labels, np.int16).reshape(C, 8)
    offsets = _i64(cs.offsets)
    tris = np.ascontiguousarray(cs.triangles, np.int32).reshape(-1, 3, 3)
    front = np.ascontiguousarray(cs.front, np.int16)
    back = np.ascontiguousarray(cs.back, np.int16)
    T = tris.shape[0]
    if offsets.shape != (C + 1,) or offsets[0] != 0 or offsets[-1] != T or (np.diff(offsets) < 0).any():
        raise CodecError("change set: offsets do not match the triangles")
    if kind.shape != (C,) or front.shape != (T,) or back.shape != (T,):
        raise CodecError("change set: per-cell / per-triangle arrays disagree in length")
    if (kind > 3).any():
        raise CodecError("change set: cell kind must be 0..3")
    dom = FINE << N
    if T and (tris.min() < 0 or tris.max() > dom):
        raise CodecError("change set: a triangle vertex lies outside the domain lattice")
    b_ids = _i64(getattr(cs, "boundary_ids", np.zeros(0, np.int64)))
    b_off = _i64(getattr(cs, "boundary_offsets", np.zeros(1, np.int64)))
    b_tris = np.ascontiguousarray(getattr(cs, "boundary_triangles", np.zeros((0, 3, 3), np.int32)),
                                  np.int32).reshape(-1, 3, 3)
    b_back = np.ascontiguousarray(getattr(cs, "boundary_back", np.zeros(0, np.int16)), np.int16)
    b_front = getattr(cs, "boundary_front", None)
    b_front = (np.full(b_back.shape, -3, np.int16) if b_front is None
               else np.ascontiguousarray(b_front, np.int16))
    P = b_ids.shape[0]
    BT = b_tris.shape[0]
    if b_off.shape != (P + 1,) or b_off[0] != 0 or b_off[-1] != BT or (np.diff(b_off) < 0).any():
        raise CodecError("change set: boundary offsets do not match the boundary triangles")
    if b_back.shape != (BT,) or b_front.shape != (BT,):
        raise CodecError("change set: boundary labels disagree with the boundary triangles")
    if BT and (b_tris.min() < 0 or b_tris.max() > dom):
        raise CodecError("change set: a boundary vertex lies outside the domain lattice")
    # ids
    r_lev, r_mor = _split_ids(removed, N)
    r_perm, r_key = _order(r_lev, r_mor, N)
    a_lev, a_mor = _split_ids(ids, N)
    a_perm, a_key = _order(a_lev, a_mor, N)
    face = b_ids & 7
    root = b_ids >> 3
    pl, pm = _split_ids(root, N)
    if P and face.max() > 5:
        raise CodecError("change set: boundary patch id with a face > 5")
    p_perm = np.argsort(b_ids, kind="stable")
    if P > 1 and (np.diff(b_ids[p_perm]) == 0).any():
        raise CodecError("change set: duplicate boundary patch id")
    opt = getattr(cs, "optional", None)
    opt_labels = np.zeros(0, np.int16)
    if opt is not None and C:
        o = np.asarray(opt, np.int16).reshape(C, 18)[kind == 3]
        opt_labels = o[o != MISSING]  # optional samples of transition cells may be sent (implied cells)
    palette = np.unique(np.concatenate([labels.ravel(), front, back, b_back, b_front, opt_labels]).astype(np.int16))
    if palette.shape[0] > MAX_PALETTE:
        raise CodecError(f"more than {MAX_PALETTE} distinct labels in one change set")
    tb = tables if tables is not None else (default_tables() if implied else None)
    use_tables = bool(implied and tb is not None)
    tc = tb.tri_count if use_tables else np.zeros(1, np.uint8)
    te = tb.tri_edges if use_tables else np.zeros((1, 1, 3), np.int8)
    tr_arrays, tr_cand, tarr = _transition_prepass(cs, N, ids, kind, labels, offsets, tris, front, back, use_tables)
    cont = bool(state is not None and state.valid and state.max_level == N)
    live = state.live_for(N, cont) if state is not None else _tr.LiveSet()
    flags = ((FLAG_TABLES if use_tables else 0) | FLAG_LABELS_EXACT | FLAG_POSITIONS_EXACT
             | (FLAG_CONTINUE if cont else 0) | (FLAG_LIVE if (cont and removed.size) else 0))
    cap = 256 + 8 * C + 16 * T + 16 * BT + 8 * removed.shape[0] + 4 * P + 4 * palette.shape[0]
    z = np.zeros(0, np.int64)
    for _ in range(12):
        buf = np.zeros(cap, np.uint8)
        arrs = state.start(N, cont) if state is not None else StreamState.fresh()
        err, st, stats = encode_changes_kernel(
            buf, N, r_lev[r_perm], r_key, a_lev[a_perm], a_key, a_mor[a_perm], a_perm, kind, labels, offsets,
            tris, front, back, palette, use_tables, tc, te,
            z, z, z, pl[p_perm], pm[p_perm], face[p_perm], p_perm, b_off, b_tris, b_front, b_back, flags,
            *tr_arrays, tarr.hdr, tarr.se, live.keys, live.vals, *arrs)
        if err == 101:
            cap *= 4
        elif err == 106:
            flags &= ~FLAG_POSITIONS_EXACT
        elif err == 107:
            flags &= ~FLAG_LABELS_EXACT
        elif err == 109:
            flags &= ~FLAG_LIVE
        else:
            break
    if err:
        raise CodecError(f"cannot encode change set: {ERRORS.get(int(err), err)}")
    head = bytearray()
    head.append(N)
    head.append(flags)
    if use_tables:
        head += tb.hash_prefix
    for v in (step, level, removed.shape[0], C, T, P, BT, palette.shape[0]):
        put_varint(head, int(v))
    out = frame(T_CHANGES, bytes(head) + buf[: st[4]].tobytes())
    if state is not None:
        state.commit(arrs, N, live, removed, ids)
    if return_stats:
        n_tr = int((kind == 3).sum())
        return out, {"flags": flags, "implied_cells": int(stats[0]), "explicit_cells": int(stats[1]),
                     "implied_transition_cells": int(stats[3]), "transition_cells": n_tr,
                     "transition_candidates": tr_cand, "transition_fallbacks": tr_cand - int(stats[3]),
                     "free_vertices": int(stats[2]), "centroid_vertices": int(stats[7]), "bytes_palette": int(stats[4]),
                     "bytes_trees": int(stats[5] - stats[4]), "bytes_cells": int(stats[6] - stats[5]),
                     "bytes_patches": int(st[4] - stats[6]),
                     "parts_bytes": _parts(stats),  # sums to the message's coded bytes
                     "parts_detail": {name: stats[i] / 8000.0 for i, name in ACCOUNT_DETAIL.items()}}
    return out


def decode_changes_body(body: memoryview, tables: Tables | None, state: StreamState | None = None) -> DecodedChanges:
    try:
        return _decode_changes_body(body, tables, state)
    except CodecError:
        if state is not None:
            state.invalidate()  # a failed message leaves no usable stream state
        raise


def _decode_changes_body(body, tables, state):
    n = len(body)
    if n < 2:
        raise CodecError("truncated changes message")
    N = body[0]
    flags = body[1]
    if N > MAX_LEVEL:
        raise CodecError(f"changes: max_level {N} > {MAX_LEVEL}")
    if flags & ~(FLAG_TABLES | FLAG_LABELS_EXACT | FLAG_POSITIONS_EXACT | FLAG_CONTINUE | FLAG_LIVE):
        raise CodecError(f"changes: unknown flags {flags:#x}")
    if flags & FLAG_LIVE and not flags & FLAG_CONTINUE:
        raise CodecError("changes: flag LIVE without CONTINUE")
    pos = 2
    cont = bool(flags & FLAG_CONTINUE)
    if cont and (state is None or not state.valid or state.max_level != N):
        raise CodecError("changes message continues a stream: decode every message of the connection in order "
                         "with one state (ClientModel, or decode(..., state=StreamState()))")
    use_tables = bool(flags & FLAG_TABLES)
    if use_tables:
        if pos + 4 > n:
            raise CodecError("truncated changes message (tables hash)")
        hp = bytes(body[pos:pos + 4])
        pos += 4
        if tables is None:
            tables = default_tables()
        if tables.hash_prefix != hp:
            raise CodecError(f"changes message needs MC tables {hp.hex()}…, decoder has {tables.hash[:8]}…"
                             " (send the tables message first)")
    vals = []
    for what in ("step", "level", "removed count", "cell count", "triangle count", "patch count",
                 "patch triangle count", "palette size"):
        v, pos = get_varint(body, pos, n, what)
        vals.append(v)
    step, level, R, C, T, P, BT, NP = vals
    rc_len = n - pos
    budget = 400 * (rc_len + 8)  # every adaptive decision costs > 1/45 bit; see FORMAT.md §4.0
    mt = max(MAX_TRANSITION_TRIS, int(tables.tri_count.max())) if use_tables else 0
    if (R > budget or C > budget or P > budget or NP > MAX_PALETTE or T > mt * C + 100 * (rc_len + 8)
            or BT > 100 * (rc_len + 8)):
        raise CodecError(f"corrupt changes message: counts ({R}, {C}, {T}, {P}, {BT}) impossible for "
                         f"{rc_len} coded bytes")
    arr = np.frombuffer(body, np.uint8)
    i64 = lambda k: np.zeros(k, np.int64)  # noqa: E731
    r_lev, r_mor, a_lev, a_mor = i64(R), i64(R), i64(C), i64(C)
    kind = np.zeros(C, np.uint8)
    labels = np.zeros((C, 8), np.int16)
    offsets = i64(C + 1)
    tris = np.zeros((T, 3, 3), np.int32)
    front = np.zeros(T, np.int16)
    back = np.zeros(T, np.int16)
    pa_lev, pa_mor, pa_face = i64(P), i64(P), i64(P)
    p_off = i64(P + 1)
    p_tris = np.zeros((BT, 3, 3), np.int32)
    p_front = np.zeros(BT, np.int16)
    p_back = np.zeros(BT, np.int16)
    palette = np.zeros(NP, np.int16)
    tc = tables.tri_count if use_tables else np.zeros(1, np.uint8)
    te = tables.tri_edges if use_tables else np.zeros((1, 1, 3), np.int8)
    z = i64(0)
    optional = np.full((C, 18), MISSING, np.int16)
    rs = i64(8)
    need = np.zeros(26, np.uint8)
    arrs = state.start(N, cont) if state is not None else StreamState.fresh()
    live = state.live_for(N, cont) if state is not None else _tr.LiveSet()
    while True:
        ta = _tr.TABLES.arrays  # one consistent snapshot of the topology table
        err = decode_changes_kernel(arr, pos, N, R, C, T, 0, P, BT, NP, flags, tc, te,
                                    r_lev, r_mor, a_lev, a_mor, kind, labels, offsets, tris, front, back,
                                    z, z, z, pa_lev, pa_mor, pa_face, p_off, p_tris, p_front, p_back, palette,
                                    optional, ta.hdr, ta.tri, ta.se, ta.cent, ta.mem, ta.pats, ta.hs, rs, need,
                                    live.keys, live.vals, *arrs)
        if err != -7:
            break
        _tr.topology_id(need.tobytes())  # a pattern seen for the first time: build its topology, resume
    if err:
        if state is not None:
            state.invalidate()
        raise CodecError(f"corrupt changes message: {ERRORS.get(int(err), err)}")
    removed = (r_lev << LEVEL_SHIFT) | r_mor
    ids = (a_lev << LEVEL_SHIFT) | a_mor
    if state is not None:
        state.commit(arrs, N, live, removed, ids)
    b_ids = (((pa_lev << LEVEL_SHIFT) | pa_mor) << 3) | pa_face
    return DecodedChanges(step=step, level=level, max_level=N, removed=removed, ids=ids, kind=kind,
                          labels=labels, offsets=offsets, triangles=tris, front=front, back=back,
                          boundary_ids=b_ids, boundary_offsets=p_off, boundary_triangles=p_tris,
                          boundary_back=p_back, boundary_front=p_front, optional=optional)


def _parts(stats) -> dict:
    """Bytes per part of the message (information accounting of the encoder, FORMAT.md §4 order)."""
    out = {name: stats[i] / 8000.0 for i, name in ACCOUNT.items()}
    out["transition_vertices"] -= out["transition_samples"]  # the kernel counts the whole geometry
    return out


def _transition_prepass(cs, N, ids, kind, labels, offsets, tris, front, back, use_tables):
    """Which transition cells the decoder can rebuild from their samples (FORMAT.md 4.4), and the
    sub-edge offsets / centroid corrections to send for them. Returns (kernel arrays, candidates)."""
    C = ids.shape[0]
    opt = getattr(cs, "optional", None)
    cells = np.flatnonzero(kind == 3) if (use_tables and opt is not None) else np.zeros(0, np.int64)
    ok_c = np.zeros(C, np.int8)
    tid_c = np.full(C, -1, np.int64)
    t_off = np.zeros(C + 1, np.int64)
    c_off = np.zeros(C + 1, np.int64)
    if cells.size == 0:
        optional = np.full((C, 18), MISSING, np.int16)
        return ((ok_c, tid_c, optional, t_off, np.zeros(0, np.int64), c_off, np.zeros((0, 3), np.int64)), 0,
                _tr.TABLES.arrays)
    optional = np.ascontiguousarray(opt, np.int16).reshape(C, 18)
    Ct = cells.size
    ranks = np.zeros((Ct, 26), np.uint8)
    dls = np.zeros((Ct, 26), np.int64)
    pok = np.zeros(Ct, np.int8)
    transition_ranks_kernel(labels, optional, cells, ranks, dls, pok)
    rows = ranks.view(np.dtype((np.void, 26))).ravel()
    uniq, inv = np.unique(rows, return_inverse=True)
    uid = _tr.TABLES.ids([u.tobytes() for u in uniq])
    tarr = _tr.TABLES.arrays  # a snapshot holding every id above (the table only grows)
    tid = np.where(pok == 1, uid[inv.ravel()], -1)
    hdr = tarr.hdr
    h = hdr[np.maximum(tid, 0)]
    good = (tid >= 0) & (h[:, 0] >= 0) & (h[:, 0] <= MAX_TRANSITION_TRIS)  # topologies an implied cell can use
    nse = np.where(good, h[:, 2], 0)
    ncent = np.where(good, h[:, 4], 0)
    cnt_t = np.zeros(C, np.int64)
    cnt_c = np.zeros(C, np.int64)
    cnt_t[cells] = nse
    cnt_c[cells] = ncent
    np.cumsum(cnt_t, out=t_off[1:])
    np.cumsum(cnt_c, out=c_off[1:])
    t_out = np.zeros(int(t_off[-1]), np.int64)
    c_out = np.zeros((int(c_off[-1]), 3), np.int64)
    lev, mor = _split_ids(ids, N)
    vok = np.zeros(Ct, np.int8)
    transition_verify_kernel(N, cells, tid, dls, lev, mor, offsets, tris, front, back, hdr, tarr.tri,
                             tarr.se, tarr.cent, tarr.mem, t_off, t_out, c_off, c_out, vok)
    ok_c[cells] = vok
    tid_c[cells] = tid
    return (ok_c, tid_c, optional, t_off, t_out, c_off, c_out), int(Ct), tarr


class _Reduced:
    """A change set with some cells / boundary patches left out (duck-typed: the fields
    ``encode_changes`` reads). ``rem_keep``/``add_keep``/``patch_keep``: boolean masks."""

    def __init__(self, cs, rem_keep=None, add_keep=None, patch_keep=None):
        for k in ("step", "level", "max_level"):
            setattr(self, k, getattr(cs, k, None))
        self.removed = np.asarray(cs.removed, np.int64)
        if rem_keep is not None:
            self.removed = self.removed[rem_keep]
        self.ids, self.kind, self.labels = np.asarray(cs.ids, np.int64), np.asarray(cs.kind), np.asarray(cs.labels)
        self.offsets, self.triangles = np.asarray(cs.offsets, np.int64), np.asarray(cs.triangles).reshape(-1, 3, 3)
        self.front, self.back = np.asarray(cs.front), np.asarray(cs.back)
        self.optional = getattr(cs, "optional", None)
        if add_keep is not None:
            self.offsets, rows = _kept_segments(self.offsets, add_keep)
            self.ids, self.kind, self.labels = self.ids[add_keep], self.kind[add_keep], self.labels[add_keep]
            self.triangles, self.front, self.back = self.triangles[rows], self.front[rows], self.back[rows]
            if self.optional is not None:
                self.optional = np.asarray(self.optional)[add_keep]
        self.boundary_ids = np.asarray(getattr(cs, "boundary_ids", np.zeros(0, np.int64)), np.int64)
        self.boundary_offsets = np.asarray(getattr(cs, "boundary_offsets", np.zeros(1, np.int64)), np.int64)
        self.boundary_triangles = np.asarray(getattr(cs, "boundary_triangles", np.zeros((0, 3, 3), np.int32)))
        self.boundary_back = np.asarray(getattr(cs, "boundary_back", np.zeros(0, np.int16)))
        bf = getattr(cs, "boundary_front", None)
        self.boundary_front = None if bf is None else np.asarray(bf)
        if patch_keep is not None:
            self.boundary_offsets, rows = _kept_segments(self.boundary_offsets, patch_keep)
            self.boundary_ids = self.boundary_ids[patch_keep]
            self.boundary_triangles = self.boundary_triangles.reshape(-1, 3, 3)[rows]
            self.boundary_back = self.boundary_back[rows]
            if self.boundary_front is not None:
                self.boundary_front = self.boundary_front[rows]


def _kept_segments(offsets: np.ndarray, keep: np.ndarray):
    """(offsets, rows) of the segments (cells' or patches' triangles) that ``keep`` selects."""
    return gather_segments(offsets[:-1][keep], np.diff(offsets)[keep])


def _patch_digests(cs) -> list:
    bo = np.asarray(getattr(cs, "boundary_offsets", np.zeros(1, np.int64)), np.int64)
    tri = np.ascontiguousarray(getattr(cs, "boundary_triangles", np.zeros((0, 3, 3), np.int32)), np.int32)
    back = np.ascontiguousarray(getattr(cs, "boundary_back", np.zeros(0, np.int16)), np.int16)
    bf = getattr(cs, "boundary_front", None)
    front = None if bf is None else np.ascontiguousarray(bf, np.int16)
    out = []
    for k in range(bo.shape[0] - 1):
        a, b = int(bo[k]), int(bo[k + 1])
        h = hashlib.blake2b(tri[a:b].tobytes(), digest_size=16)
        h.update(back[a:b].tobytes())
        if front is not None:
            h.update(front[a:b].tobytes())
        out.append(h.digest())
    return out


class ChangesEncoder:
    """Encoder side of one connection: ``encode(change_set) -> bytes`` with models and caches
    continuing across messages (flag ``CONTINUE``). Every message must reach the client, in order.

    ``skip_unchanged`` (default): what the client already holds identically is not sent again —
    a cell that the change set removes and re-adds with the same kind, corner labels and
    triangles (the refiner re-meshes every neighbour of a refined cell; more than half of them
    come out unchanged) is left out of both lists, and a boundary patch equal to the version the
    stream last sent is left out. The client's model is the same as with every change sent
    (128-bit content digests of what was sent; no format change).
    """

    def __init__(self, *, max_level: int | None = None, tables: Tables | None = None, implied: bool = True,
                 skip_unchanged: bool = True):
        self.max_level = max_level
        self.tables = tables
        self.implied = implied
        self.skip_unchanged = skip_unchanged
        self.state = StreamState()
        self._sent: dict = {}  # patch id -> digest of the version the client holds
        self._cells = _HeldCells()  # cell id -> 128-bit digest of the version the client holds

    def encode(self, change_set, *, return_stats: bool = False):
        cs = change_set
        pids = np.asarray(getattr(cs, "boundary_ids", np.zeros(0, np.int64)), np.int64)
        p_dig = c_dig = None
        rem_keep = add_keep = patch_keep = None
        n_cells_skipped = 0
        if self.skip_unchanged:
            if pids.size:
                p_dig = _patch_digests(cs)
                patch_keep = np.array([self._sent.get(int(p)) != d for p, d in zip(pids.tolist(), p_dig)], bool)
            ids = np.asarray(cs.ids, np.int64)
            rem = np.asarray(cs.removed, np.int64)
            c_dig = _cell_digests(cs)
            if ids.size and rem.size:
                again = np.isin(ids, rem)
                if again.any():
                    same = np.zeros(ids.size, bool)
                    same[again] = self._cells.holds(ids[again], c_dig[again])
                    if same.any():
                        n_cells_skipped = int(same.sum())
                        add_keep = ~same
                        rem_keep = ~np.isin(rem, ids[same])
        if rem_keep is not None or (patch_keep is not None and not patch_keep.all()):
            cs = _Reduced(cs, rem_keep, add_keep, patch_keep)
        out = encode_changes(cs, max_level=self.max_level, tables=self.tables, implied=self.implied,
                             state=self.state, return_stats=return_stats)
        if p_dig is not None:
            for p, d in zip(pids.tolist(), p_dig):
                self._sent[int(p)] = d
        if c_dig is not None:
            self._cells.drop(np.asarray(cs.removed, np.int64))
            self._cells.hold(np.asarray(cs.ids, np.int64), c_dig if add_keep is None else c_dig[add_keep])
        if return_stats:
            out[1]["patches_skipped_unchanged"] = int(pids.size - np.asarray(cs.boundary_ids).size)
            out[1]["cells_skipped_unchanged"] = n_cells_skipped
        return out

    def reset(self) -> None:
        """Start a fresh stream (e.g. after a client resync): the next message does not continue."""
        self.state = StreamState()
        self._sent = {}
        self._cells = _HeldCells()


class _HeldCells:
    """Cell id → 128-bit digest of the version the client holds (numpy hash table + digest rows;
    a dropped cell keeps its row, marked not held)."""

    def __init__(self):
        from ..octree.cache import HashTable

        self.index = HashTable(np.int64, -1)
        self.dig = np.zeros((1024, 2), np.uint64)
        self.held = np.zeros(1024, bool)
        self.n = 0

    def holds(self, ids, dig) -> np.ndarray:
        """Whether the client holds each cell with exactly this digest."""
        k = self.index.get(ids)
        ok = k >= 0
        kk = np.where(ok, k, 0)
        return ok & self.held[kk] & (self.dig[kk] == dig).all(axis=1)

    def drop(self, ids) -> None:
        k = self.index.get(ids)
        self.held[k[k >= 0]] = False

    def hold(self, ids, dig) -> None:
        if ids.size == 0:
            return
        k = self.index.get(ids)
        new = np.flatnonzero(k < 0)
        if new.size:
            uid, first = np.unique(ids[new], return_index=True)
            rows = self.n + np.arange(uid.size)
            self.n += uid.size
            if self.n > self.held.size:
                cap = max(self.n, 2 * self.held.size)
                self.dig = np.concatenate([self.dig, np.zeros((cap - self.dig.shape[0], 2), np.uint64)])
                self.held = np.concatenate([self.held, np.zeros(cap - self.held.size, bool)])
            self.index.put(uid, rows)
            k = self.index.get(ids)
        self.dig[k] = dig  # a repeated id: its last row wins, as a dict's last assignment
        self.held[k] = True


def _cell_digests(cs) -> np.ndarray:
    """128-bit content digest (two independent 64-bit hashes) per added cell: kind, labels, triangles
    (``uint64[n, 2]``)."""
    ids = np.asarray(cs.ids, np.int64)
    h = np.zeros((ids.size, 2), np.uint64)
    if ids.size == 0:
        return h
    cell_hash_kernel(np.ascontiguousarray(cs.kind, np.uint8), np.ascontiguousarray(cs.labels, np.int16).reshape(-1, 8),
                      np.ascontiguousarray(cs.offsets, np.int64),
                      np.ascontiguousarray(cs.triangles, np.int32).reshape(-1, 9),
                      np.ascontiguousarray(cs.front, np.int16), np.ascontiguousarray(cs.back, np.int16), h)
    return h
