"""Cross-language test vectors: messages plus the arrays the Python decoder gives for them.

``write_vectors(directory, sessions)`` writes, per session ``name`` (a list of messages, tables
first), ``name.NNN.msg`` (the message) and ``name.NNN.expect.bin`` / ``.expect.json`` (decoded
arrays, little-endian, and an index ``{field: [dtype, byte offset, count]}``) that
``tests/js/decoder.test.mjs`` compares with the JavaScript decoder's output.
"""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from .changes_codec import DecodedChanges, StreamState
from .client import decode
from .tables_codec import Tables


def expected_arrays(msg, tables=None, state=None) -> dict:
    d = decode(msg, tables=tables, state=state)
    if isinstance(d, Tables):
        return {"type": "tables", "arrays": {"index": d.index.astype("<i2"), "offsets": d.offsets.astype("<i4"),
                                             "edges": d.edges.astype("u1")}, "hash": d.hash, "decoded": d}
    if isinstance(d, dict):
        return {"type": "catalog", "catalog": d, "arrays": {}, "decoded": d}
    assert isinstance(d, DecodedChanges)
    from ..lattice import cell_from_ids

    _, org = cell_from_ids(d.ids, max_level=d.max_level)
    arrays = {
        "removed": d.removed.astype("<f8"), "cells.ids": d.ids.astype("<f8"), "cells.kind": d.kind.astype("u1"),
        "cells.level": (d.ids >> 48).astype("u1"), "cells.origin": org.astype("<i4").ravel(),
        "cells.labels": d.labels.astype("<i2").ravel(), "cells.triStart": d.offsets.astype("<u4"),
        "triangles.fine": d.triangles.astype("<i4").ravel(),
        "triangles.front": d.front.astype("<i2"), "triangles.back": d.back.astype("<i2"),
        "patches.ids": d.boundary_ids.astype("<f8"), "patches.triStart": d.boundary_offsets.astype("<u4"),
        "patches.fine": d.boundary_triangles.astype("<i4").ravel(),
        "patches.front": d.boundary_front.astype("<i2"), "patches.back": d.boundary_back.astype("<i2"),
    }
    return {"type": "changes", "arrays": arrays, "step": d.step, "level": d.level, "maxLevel": d.max_level,
            "decoded": d}


def write_vectors(directory, sessions: dict) -> list[Path]:
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    written = []
    tables_done = set()
    for name, messages in sessions.items():
        tables = None
        state = StreamState()
        for i, msg in enumerate(messages):
            path = directory / f"{name}.{i:03d}.msg"
            path.write_bytes(msg)
            e = expected_arrays(msg, tables, state)
            if e["type"] == "tables":
                tables = e["decoded"]
                if e["hash"] in tables_done:  # arrays of identical tables are checked once
                    e["arrays"] = {}
                tables_done.add(e["hash"])
            index, blob, off = {}, bytearray(), 0
            for k, a in e["arrays"].items():
                b = np.ascontiguousarray(a).tobytes()
                index[k] = [a.dtype.str, off, int(a.size)]
                blob += b
                off += len(b)
                pad = (-off) % 8
                blob += b"\0" * pad
                off += pad
            meta = {k: v for k, v in e.items() if k not in ("arrays", "decoded")}
            meta["index"] = index
            (directory / f"{name}.{i:03d}.expect.json").write_text(json.dumps(meta))
            (directory / f"{name}.{i:03d}.expect.bin").write_bytes(bytes(blob))
            written.append(path)
    return written
