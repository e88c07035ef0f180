"""The classification store: SQLite in WAL mode, keyed by the SystemSpec hash.

Classifications are the expensive part of the pipeline (§3: "the classifications of the
vertices have to be stored for reuse"), so every classified lattice point is kept across
sessions and server restarts.

Layout (one file ``basinviz.sqlite`` in the data directory):

* ``datasets(hash PRIMARY KEY, spec_json, created, catalog_json)`` — one row per
  SystemSpec hash (system, parameters, domain and classifier settings).
* ``results(key PRIMARY KEY, json, created)`` — derived results by key (e.g. one parameter value
  of a sweep, ``basinviz.analysis.sweep``), so a resumed computation skips what is there.
* ``batches(id, dataset, n, keys BLOB, labels BLOB)`` — classified points, appended one
  batch per refinement step: int64 point keys and int16 labels as raw little-endian blobs
  (10 bytes a point). Keys are *normalised to the level-16 lattice* (``p << (16 - N)``), so a
  session at another maximum level reuses them too.
* ``models(dataset, settings, created, state BLOB, frames BLOB, meta_json)`` — finished
  models: the refiner's saved state (a ``.bvz``, docs/BVZ.md) and the wire frames its session
  sent (each ``uint32`` little-endian length + bytes), keyed by the refinement settings, so a
  revisit with the same settings replays the model instead of refining it again.

Every write is one transaction; with ``synchronous=NORMAL`` in WAL mode a ``kill -9`` of
the process loses at most the transaction in flight and the file opens cleanly afterwards
(SQLite's recovery replays the WAL). Readers never block the writer.
"""
from __future__ import annotations

import json
import os
import sqlite3
import threading
import time
from pathlib import Path

import numpy as np

from ..lattice import MAX_LEVEL, keys_to_points, point_keys

_SCHEMA = """
CREATE TABLE IF NOT EXISTS datasets (
    hash TEXT PRIMARY KEY,
    spec_json TEXT NOT NULL,
    created REAL NOT NULL,
    catalog_json TEXT
);
CREATE TABLE IF NOT EXISTS batches (
    id INTEGER PRIMARY KEY AUTOINCREMENT,
    dataset TEXT NOT NULL REFERENCES datasets(hash),
    n INTEGER NOT NULL,
    keys BLOB NOT NULL,
    labels BLOB NOT NULL
);
CREATE INDEX IF NOT EXISTS batches_dataset ON batches(dataset);
CREATE TABLE IF NOT EXISTS results (
    key TEXT PRIMARY KEY,
    json TEXT NOT NULL,
    created REAL NOT NULL
);
CREATE TABLE IF NOT EXISTS models (
    dataset TEXT NOT NULL REFERENCES datasets(hash),
    settings TEXT NOT NULL,
    created REAL NOT NULL,
    state BLOB NOT NULL,
    frames BLOB NOT NULL,
    meta_json TEXT NOT NULL,
    PRIMARY KEY (dataset, settings)
);
"""


def pack_frames(frames) -> bytes:
    """Frames as one blob: each a little-endian ``uint32`` length, then its bytes."""
    out = bytearray()
    for f in frames:
        out += len(f).to_bytes(4, "little") + bytes(f)
    return bytes(out)


def unpack_frames(blob: bytes) -> list[bytes]:
    """The inverse of :func:`pack_frames`; ``ValueError`` on a truncated blob."""
    out, i, n = [], 0, len(blob)
    while i < n:
        if i + 4 > n:
            raise ValueError("truncated frame length")
        k = int.from_bytes(blob[i:i + 4], "little")
        if i + 4 + k > n:
            raise ValueError("truncated frame")
        out.append(bytes(blob[i + 4:i + 4 + k]))
        i += 4 + k
    return out


def default_data_dir() -> Path:
    """``$BASINVIZ_DATA`` or ``./data``."""
    return Path(os.environ.get("BASINVIZ_DATA", "data"))


def normalize_keys(keys: np.ndarray, *, max_level: int) -> np.ndarray:
    """Point keys of the level-``max_level`` lattice → keys of the level-16 lattice."""
    keys = np.asarray(keys, np.int64)
    if max_level == MAX_LEVEL:
        return keys
    return point_keys(keys_to_points(keys) << (MAX_LEVEL - max_level))


def denormalize_keys(keys: np.ndarray, labels: np.ndarray, *, max_level: int):
    """Level-16 keys → keys of the level-``max_level`` lattice, dropping points not on it."""
    keys = np.asarray(keys, np.int64)
    labels = np.asarray(labels, np.int16)
    if max_level == MAX_LEVEL:
        return keys, labels
    shift = MAX_LEVEL - max_level
    pts = keys_to_points(keys)
    on = np.all((pts & ((1 << shift) - 1)) == 0, axis=1)
    return point_keys(pts[on] >> shift), labels[on]


class Store:
    """One SQLite database in ``data_dir``; thread-safe (one connection per thread)."""

    FILENAME = "basinviz.sqlite"

    def __init__(self, data_dir: str | os.PathLike | None = None):
        self.data_dir = Path(data_dir) if data_dir is not None else default_data_dir()
        self.data_dir.mkdir(parents=True, exist_ok=True)
        self.path = self.data_dir / self.FILENAME
        self._local = threading.local()
        self._lock = threading.Lock()  # serialises writers inside this process
        con = self._con()
        con.executescript(_SCHEMA)
        con.commit()
        check = con.execute("PRAGMA quick_check").fetchone()[0]
        if check != "ok":
            raise RuntimeError(f"store {self.path} is damaged: {check}")

    def _con(self) -> sqlite3.Connection:
        con = getattr(self._local, "con", None)
        if con is None:
            con = sqlite3.connect(self.path, timeout=30.0, check_same_thread=False)
            con.execute("PRAGMA journal_mode=WAL")
            con.execute("PRAGMA synchronous=NORMAL")
            self._local.con = con
        return con

    def close(self) -> None:
        con = getattr(self._local, "con", None)
        if con is not None:
            con.close()
            self._local.con = None

    def dataset(self, key: str, *, spec_json: str = "{}") -> "Dataset":
        """The dataset for SystemSpec hash ``key`` (created on first use)."""
        with self._lock:
            con = self._con()
            with con:
                con.execute(
                    "INSERT OR IGNORE INTO datasets(hash, spec_json, created) VALUES (?,?,?)",
                    (key, spec_json, time.time()),
                )
        return Dataset(self, key)

    def save_result(self, key: str, value: dict) -> None:
        """Keep a JSON-serialisable result under ``key`` (replacing an older one)."""
        text = json.dumps(value)
        with self._lock:
            con = self._con()
            with con:
                con.execute("INSERT OR REPLACE INTO results(key, json, created) VALUES (?,?,?)",
                            (str(key), text, time.time()))

    def load_result(self, key: str) -> dict | None:
        """The result saved under ``key``, or None."""
        row = self._con().execute("SELECT json FROM results WHERE key = ?", (str(key),)).fetchone()
        return json.loads(row[0]) if row else None

    def datasets(self) -> list[dict]:
        rows = self._con().execute(
            "SELECT d.hash, d.spec_json, d.created, COALESCE(SUM(b.n), 0) FROM datasets d "
            "LEFT JOIN batches b ON b.dataset = d.hash GROUP BY d.hash ORDER BY d.created"
        ).fetchall()
        return [dict(hash=h, spec=json.loads(s), created=c, points=int(n)) for h, s, c, n in rows]


class Dataset:
    """Classified points and the attractor catalog of one SystemSpec hash."""

    def __init__(self, store: Store, key: str):
        self.store = store
        self.key = key

    def add(self, keys: np.ndarray, labels: np.ndarray, *, max_level: int = MAX_LEVEL) -> int:
        """Append one batch (one transaction). Keys are of the level-``max_level`` lattice."""
        keys = normalize_keys(np.ascontiguousarray(keys, np.int64), max_level=max_level)
        labels = np.ascontiguousarray(labels, np.int16)
        if keys.shape != labels.shape:
            raise ValueError(f"keys {keys.shape} and labels {labels.shape} differ in shape")
        if keys.size == 0:
            return 0
        with self.store._lock:
            con = self.store._con()
            with con:
                con.execute(
                    "INSERT INTO batches(dataset, n, keys, labels) VALUES (?,?,?,?)",
                    (self.key, int(keys.size), keys.astype("<i8").tobytes(), labels.astype("<i2").tobytes()),
                )
        return int(keys.size)

    def load(self, *, max_level: int = MAX_LEVEL) -> tuple[np.ndarray, np.ndarray]:
        """All stored points on the level-``max_level`` lattice: unique keys (sorted), labels."""
        rows = self.store._con().execute(
            "SELECT keys, labels FROM batches WHERE dataset = ? ORDER BY id", (self.key,)
        ).fetchall()
        if not rows:
            return np.empty(0, np.int64), np.empty(0, np.int16)
        keys = np.concatenate([np.frombuffer(k, "<i8") for k, _ in rows]).astype(np.int64)
        labels = np.concatenate([np.frombuffer(v, "<i2") for _, v in rows]).astype(np.int16)
        # later batches win (a re-classification with a grown catalog is the newer truth)
        keys_r, idx = np.unique(keys[::-1], return_index=True)
        labels = labels[::-1][idx]
        return denormalize_keys(keys_r, labels, max_level=max_level)

    def count(self) -> int:
        row = self.store._con().execute(
            "SELECT COALESCE(SUM(n), 0) FROM batches WHERE dataset = ?", (self.key,)
        ).fetchone()
        return int(row[0])

    def save_catalog(self, catalog_json: str) -> None:
        with self.store._lock:
            con = self.store._con()
            with con:
                con.execute("UPDATE datasets SET catalog_json = ? WHERE hash = ?", (catalog_json, self.key))

    def save_model(self, settings: str, *, state: bytes, frames: list[bytes], meta: dict) -> None:
        """Keep a model (finished, or stopped by a budget) for ``settings`` (a canonical JSON string); replaces an older one."""
        with self.store._lock:
            con = self.store._con()
            with con:
                con.execute("INSERT OR REPLACE INTO models(dataset, settings, created, state, frames, meta_json) "
                            "VALUES (?,?,?,?,?,?)", (self.key, settings, time.time(), state, pack_frames(frames),
                                                     json.dumps(meta)))

    def load_model(self, settings: str) -> tuple[bytes, list[bytes], dict] | None:
        """(state, frames, meta) of the model kept for ``settings``, or None (also for a damaged row)."""
        row = self.store._con().execute("SELECT state, frames, meta_json FROM models WHERE dataset = ? AND "
                                        "settings = ?", (self.key, settings)).fetchone()
        if row is None:
            return None
        try:
            return bytes(row[0]), unpack_frames(row[1]), json.loads(row[2])
        except ValueError:
            return None

    def load_catalog(self) -> str | None:
        row = self.store._con().execute(
            "SELECT catalog_json FROM datasets WHERE hash = ?", (self.key,)
        ).fetchone()
        return row[0] if row else None
