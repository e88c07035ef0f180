"""The SQLite store: round trips, level normalisation, reuse across sessions/restarts, kill -9 safety."""
from __future__ import annotations

import json
import os
import signal
import sqlite3
import subprocess
import sys
import textwrap
import time

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from basinviz.lattice import point_keys
from basinviz.store import Store, denormalize_keys, normalize_keys


def _pts(rng, n, N):
    return rng.integers(0, (1 << N) + 1, size=(n, 3))


def test_round_trip_and_latest_wins(tmp_path):
    s = Store(tmp_path)
    ds = s.dataset("abc", spec_json='{"name": "t"}')
    rng = np.random.default_rng(1)
    k = np.unique(point_keys(_pts(rng, 500, 8)))
    lab = rng.integers(-2, 5, size=k.size).astype(np.int16)
    assert ds.add(k[:300], lab[:300], max_level=8) == 300
    assert ds.add(k[300:], lab[300:], max_level=8) == k.size - 300
    ds.add(k[:10], np.full(10, 7, np.int16), max_level=8)  # a later batch overrides
    keys, labels = ds.load(max_level=8)
    assert np.array_equal(keys, k)
    want = lab.copy()
    want[:10] = 7
    assert np.array_equal(labels, want)
    assert ds.count() == k.size + 10
    assert s.datasets()[0]["hash"] == "abc" and s.datasets()[0]["points"] == k.size + 10
    assert s.dataset("other").load()[0].size == 0  # datasets are separate
    ds.save_catalog('{"attractors": []}')
    assert json.loads(Store(tmp_path).dataset("abc").load_catalog()) == {"attractors": []}
    assert s.path.exists() and sqlite3.connect(s.path).execute("PRAGMA journal_mode").fetchone()[0] == "wal"


def test_shape_mismatch_is_an_error(tmp_path):
    ds = Store(tmp_path).dataset("x")
    with pytest.raises(ValueError, match="shape"):
        ds.add(np.zeros(3, np.int64), np.zeros(2, np.int16))


@settings(max_examples=30, deadline=None)
@given(N=st.integers(3, 16), M=st.integers(3, 16), seed=st.integers(0, 2**31))
def test_keys_are_shared_between_lattice_depths(N, M, seed):
    """A point of the level-N lattice is found again from a level-M session iff it lies on it."""
    rng = np.random.default_rng(seed)
    p = _pts(rng, 50, N)
    k16 = normalize_keys(point_keys(p), max_level=N)
    lab = rng.integers(0, 4, size=50).astype(np.int16)
    km, lm = denormalize_keys(k16, lab, max_level=M)
    scale = 2.0 ** (M - N)
    q = p * scale
    on = np.all(q == np.round(q), axis=1)
    assert km.size == on.sum()
    assert set(km.tolist()) == set(point_keys(np.round(q[on]).astype(np.int64)).tolist())


def test_corrupt_store_is_reported(tmp_path):
    (tmp_path / Store.FILENAME).write_bytes(b"this is not a database" * 100)
    with pytest.raises(Exception, match="(?i)not a database|damaged|malformed"):
        Store(tmp_path)


WRITER = textwrap.dedent("""
    import sys, numpy as np
    from basinviz.store import Store
    ds = Store(sys.argv[1]).dataset("kill", spec_json="{}")
    i = 0
    while True:
        k = np.arange(i * 1000, (i + 1) * 1000, dtype=np.int64)
        ds.add(k, (k % 7).astype(np.int16))
        print(i, flush=True)
        i += 1
""")


def test_kill_9_loses_nothing_committed(tmp_path):
    proc = subprocess.Popen([sys.executable, "-c", WRITER, str(tmp_path)], stdout=subprocess.PIPE, text=True)
    committed = -1
    t0 = time.time()
    while committed < 30 and time.time() - t0 < 60:
        committed = int(proc.stdout.readline())
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    s = Store(tmp_path)  # opens cleanly (quick_check inside)
    keys, labels = s.dataset("kill").load()
    n = keys.size // 1000
    assert n >= committed + 1  # every batch reported as committed is there
    assert np.array_equal(keys, np.arange(n * 1000)) and np.array_equal(labels, (keys % 7).astype(np.int16))
    assert sqlite3.connect(s.path).execute("PRAGMA integrity_check").fetchone()[0] == "ok"
