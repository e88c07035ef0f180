"""Development stand-in engine (used only until the octree + codec pipeline is importable).

Classifies a uniform lattice at increasing levels and emits dual voxel faces between
points of different labels, one "cell" per level. Frames use a trivial uncompressed format
``BVR1`` (see ``web/src/rawframe.js``). Replaced by :class:`RefinerEngine` in production.
"""
from __future__ import annotations

import struct

import numpy as np

from ..lattice import FINE, point_keys
from .engine import EngineStats, StepResult

_PALETTE = ["#e4572e", "#17bebb", "#ffc914", "#76b041", "#a06cd5", "#2e86ab", "#f18f01", "#c73e1d"]


class _Spec:
    def __init__(self, name, params, domain):
        self.name = name
        self.params = params
        self.domain = domain

    def to_json(self):
        import json

        return json.dumps({"name": self.name, "params": self.params, "domain": self.domain})

    def hash(self):
        import hashlib

        return hashlib.sha256(self.to_json().encode()).hexdigest()[:16]


def _game3d(pts, mu, lam, iters=300):
    q = pts.copy()
    for _ in range(iters):
        g = q * (1 - q)
        s = g.sum(axis=1, keepdims=True) - g
        q = (1 - lam) * q + lam * mu * s
        q = np.where(np.abs(q) > 10, 10.0, q)
    return q


class GridEngine:
    def __init__(self, *, params=None, domain=None, max_level=6, known=None, cancel=None, **_):
        p = {"mu": 1.95, "lam": 0.5}
        p.update(params or {})
        self.spec = _Spec("game3d", p, domain or [[-0.5, -0.5, -0.5], [1.8, 1.8, 1.8]])
        self.max_level = min(int(max_level), 7)
        self.level = 2
        self.known = known
        self._stats = EngineStats()
        self._cat: list[np.ndarray] = []
        self._model = None
        self._labels = None

    def prologue(self):
        return []

    def _classify(self, lat, n):
        lo, hi = np.array(self.spec.domain[0]), np.array(self.spec.domain[1])
        N = self.max_level
        keys = point_keys(lat << (N - n))

        def run(miss):
            from ..lattice import keys_to_points

            pts = lo + keys_to_points(miss) / float(1 << N) * (hi - lo) + 1e-7
            q = _game3d(pts, self.spec.params["mu"], self.spec.params["lam"])
            out = np.full(len(q), -1, np.int16)
            ok = np.all(np.abs(q) < 5, axis=1)
            for i in np.nonzero(ok)[0]:
                for j, c in enumerate(self._cat):
                    if np.abs(q[i] - c).max() < 1e-3:
                        out[i] = j
                        break
                else:
                    if len(self._cat) < 16:
                        self._cat.append(q[i].copy())
                        out[i] = len(self._cat) - 1
            self._stats.new_classified += len(miss)
            return out

        if self.known is not None:
            return self.known.classify_through(keys, run)
        return run(keys)

    def step(self, view_dir=None):
        if self.level >= self.max_level:
            self._stats.done = True
            return None
        self.level += 1
        n = self.level
        m = (1 << n) + 1
        g = np.indices((m, m, m)).reshape(3, -1).T.astype(np.int64)
        lab = self._classify(g, n).reshape(m, m, m)
        self._labels = lab
        tris, front, back = _voxel_faces(lab, (1 << (self.max_level - n)) * FINE)
        removed = np.array([self.level - 1], np.int64) if self.level > 3 else np.empty(0, np.int64)
        changes = {"removed": removed, "added": {self.level: (tris, front, back)}}
        self._model = (tris, front, back)
        s = self._stats
        s.level, s.triangles = n, len(tris)
        s.classified = (self.known.keys.size if self.known is not None else m**3)
        vals, cnt = np.unique(lab, return_counts=True)
        s.fractions = {int(v): float(c) / lab.size for v, c in zip(vals, cnt)}
        s.done = self.level >= self.max_level
        return StepResult(changes=changes, level=n, done=s.done)

    def merge(self, changes):
        removed, added = set(), {}
        for c in changes:
            for r in c["removed"].tolist():
                if r in added:
                    del added[r]
                else:
                    removed.add(r)
            added.update(c["added"])
        return {"removed": np.array(sorted(removed), np.int64), "added": added}

    def encode(self, changes):
        parts = [b"BVR1", struct.pack("<II", len(changes["removed"]), len(changes["added"]))]
        parts.append(changes["removed"].astype("<i8").tobytes())
        N = self.max_level
        lo, hi = np.array(self.spec.domain[0]), np.array(self.spec.domain[1])
        for cid, (tris, front, back) in changes["added"].items():
            pos = (lo + tris.reshape(-1, 3) / float(FINE << N) * (hi - lo)).astype("<f4")
            parts += [struct.pack("<qI", cid, len(tris)), pos.tobytes(), front.astype("<i2").tobytes(), back.astype("<i2").tobytes()]
        return [b"".join(parts)]

    def stats(self):
        return self._stats

    def catalog(self):
        return [
            dict(id=i, kind="fixed point", period=1, points=[c.tolist()], color=_PALETTE[i % len(_PALETTE)])
            for i, c in enumerate(self._cat)
        ]

    def preview_slice(self, axis, at, res):
        lab = self._labels
        if lab is None:
            return np.full((res, res), -2, np.int16)
        m = lab.shape[0]
        k = int(round(at * (m - 1)))
        sl = np.take(lab, k, axis=axis)
        idx = np.minimum((np.arange(res) + 0.5) / res * m, m - 1).astype(int)
        return sl[np.ix_(idx, idx)].T.copy()

    def mesh(self):
        import trimesh

        tris, front, back = self._model
        N = self.max_level
        lo, hi = np.array(self.spec.domain[0]), np.array(self.spec.domain[1])
        pos = lo + tris.reshape(-1, 3) / float(FINE << N) * (hi - lo)
        return trimesh.Trimesh(pos, np.arange(len(pos)).reshape(-1, 3), process=False)

    def close(self):
        pass

    def export(self, fmt):
        return self.mesh().export(file_type=fmt)

    def describe(self):
        return {"system": self.spec.name, "params": self.spec.params, "domain": self.spec.domain,
                "hash": self.spec.hash(), "max_level": self.max_level, "kind": "map", "engine": "standin"}

    def domain(self):
        return self.spec.domain

    def orbit(self, point, steps):
        q = np.asarray(point, np.float64)[None]
        out = [q[0].copy()]
        mu, lam = self.spec.params["mu"], self.spec.params["lam"]
        for _ in range(steps):
            q = _game3d(q, mu, lam, iters=1)
            out.append(q[0].copy())
        return np.array(out), -2

    def full_slice_rows(self, axis, at, res, r0, r1):
        from .engines import slice_points

        pts = slice_points(*self.spec.domain, axis, at, res, r0, r1)
        q = _game3d(pts, self.spec.params["mu"], self.spec.params["lam"])
        out = np.full(len(q), -1, np.int16)
        for j, c in enumerate(self._cat):
            out[np.abs(q - c).max(axis=1) < 1e-3] = j
        return out.reshape(r1 - r0, res)


def _voxel_faces(lab, h):
    """Dual faces between differing neighbours; normal into ``front`` (= higher-index side)."""
    m = lab.shape[0]
    tris, fronts, backs = [], [], []
    for ax in range(3):
        a = np.take(lab, np.arange(m - 1), axis=ax)
        b = np.take(lab, np.arange(1, m), axis=ax)
        idx = np.argwhere(a != b)
        _emit(tris, fronts, backs, idx, ax, a[tuple(idx.T)], b[tuple(idx.T)], h, m, 1)
        for side, sl in ((0, 0), (1, m - 1)):
            face = np.take(lab, sl, axis=ax)
            ii = np.argwhere(np.ones_like(face, bool))
            full = np.insert(ii, ax, sl, axis=1)
            labs = face[tuple(ii.T)]
            out = np.full(len(labs), -3, np.int16)
            if side == 0:
                _emit(tris, fronts, backs, full, ax, out, labs, h, m, 0, shift=-0.5)
            else:
                _emit(tris, fronts, backs, full, ax, labs, out, h, m, 1, shift=0.5)
    if not tris:
        return np.zeros((0, 3, 3), np.int64), np.zeros(0, np.int16), np.zeros(0, np.int16)
    return np.concatenate(tris), np.concatenate(fronts).astype(np.int16), np.concatenate(backs).astype(np.int16)


def _emit(tris, fronts, backs, idx, ax, back, front, h, m, _pos, shift=0.5):
    """Quad at idx + shift along ax, normal +ax (into ``front``), clipped to the box."""
    if len(idx) == 0:
        return
    u, v = [a for a in range(3) if a != ax]
    c = idx.astype(np.float64)
    c[:, ax] += shift
    corners = []
    for du, dv in ((-0.5, -0.5), (0.5, -0.5), (0.5, 0.5), (-0.5, 0.5)):
        p = c.copy()
        p[:, u] += du
        p[:, v] += dv
        corners.append(np.clip(p, 0, m - 1))
    corners = [np.rint(p * h).astype(np.int64) for p in corners]
    # right-hand normal of (p0,p1,p2) is +u x +v = ±ax; fix sign so it is +ax
    sign = 1 if (u, v, ax) in ((0, 1, 2), (1, 2, 0), (2, 0, 1)) else -1
    q = corners if sign > 0 else corners[::-1]
    t1 = np.stack([q[0], q[1], q[2]], axis=1)
    t2 = np.stack([q[0], q[2], q[3]], axis=1)
    tris += [t1, t2]
    fronts += [front, front]
    backs += [back, back]
