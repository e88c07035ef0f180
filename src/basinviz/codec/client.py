"""Client-side state: apply decoded change sets, give the current triangle arrays (§5)."""
from __future__ import annotations

import numpy as np

from .errors import CodecError
from .framing import T_CATALOG, T_CHANGES, T_TABLES, unframe
from .catalog_codec import decode_catalog_body
from .changes_codec import DecodedChanges, StreamState, decode_changes_body
from .tables_codec import Tables, decode_tables_body


def decode(message, *, tables: Tables | None = None, state: StreamState | None = None):
    """Decode one message → :class:`Tables`, a catalog ``dict``, or :class:`DecodedChanges`.

    ``tables``: the tables a ``changes`` message refers to (default: the generated ones).
    ``state``: the connection's :class:`StreamState` (needed for messages that continue a stream).
    Raises :class:`CodecError` on truncated, corrupt or wrong-version input.
    """
    mtype, body = unframe(message)
    if mtype == T_TABLES:
        return decode_tables_body(body)
    if mtype == T_CATALOG:
        return decode_catalog_body(body)
    return decode_changes_body(body, tables, state)


class ClientModel:
    """What the browser holds: the tables, the catalog and the current cells and patches.

    ``feed(message)`` decodes and applies one message; ``arrays()`` gives
    ``(triangles int32[T,3,3] fine units, front int16[T], back int16[T], kind uint8[T])`` with
    cells in id order then boundary patches in id order (kind 0 cell, 2 boundary), the same
    order as ``octree.changes.Model.soup``.
    """

    def __init__(self):
        self.tables: Tables | None = None
        self.catalog: dict | None = None
        self.cells: dict[int, tuple] = {}
        self.patches: dict[int, tuple] = {}
        self.state = StreamState()
        self.bytes_received = 0
        self.messages = 0

    def feed(self, message):
        m = decode(message, tables=self.tables, state=self.state)
        self.bytes_received += len(message)
        self.messages += 1
        if isinstance(m, Tables):
            self.tables = m
        elif isinstance(m, dict):
            self.catalog = m
        else:
            self.apply(m)
        return m

    def apply(self, d: DecodedChanges) -> None:
        for cid in d.removed.tolist():
            if cid not in self.cells:
                raise CodecError(f"change set {d.step} removes unknown cell id {cid}")
        for cid in d.removed.tolist():
            del self.cells[cid]
        o = d.offsets
        for k, cid in enumerate(d.ids.tolist()):
            if cid in self.cells:
                raise CodecError(f"change set {d.step} adds cell id {cid} that is already present")
            a, b = int(o[k]), int(o[k + 1])
            self.cells[cid] = (int(d.kind[k]), d.labels[k].copy(), d.triangles[a:b], d.front[a:b], d.back[a:b])
        bo = d.boundary_offsets
        for k, pid in enumerate(d.boundary_ids.tolist()):
            a, b = int(bo[k]), int(bo[k + 1])
            if a == b:
                self.patches.pop(pid, None)
            else:
                self.patches[pid] = (d.boundary_triangles[a:b], d.boundary_front[a:b], d.boundary_back[a:b])

    @property
    def n_triangles(self) -> int:
        return sum(len(v[2]) for v in self.cells.values()) + sum(len(v[0]) for v in self.patches.values())

    def arrays(self):
        tris, fr, bk, kd = [np.zeros((0, 3, 3), np.int32)], [np.zeros(0, np.int16)], [np.zeros(0, np.int16)], \
            [np.zeros(0, np.uint8)]
        for cid in sorted(self.cells):
            _, _, t, f, b = self.cells[cid]
            tris.append(t); fr.append(f); bk.append(b); kd.append(np.zeros(len(t), np.uint8))  # noqa: E702
        for pid in sorted(self.patches):
            t, f, b = self.patches[pid]
            tris.append(t); fr.append(f); bk.append(b); kd.append(np.full(len(t), 2, np.uint8))  # noqa: E702
        return np.concatenate(tris), np.concatenate(fr), np.concatenate(bk), np.concatenate(kd)
