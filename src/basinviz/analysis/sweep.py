"""Parameter sweep of basin fractions with attractor matching (global continuation after
Datseris, Rossi & Wagemakers, "Framework for global stability analysis of dynamical systems",
Chaos 33 (2023) 073151): one octree model per parameter value, attractors matched between
consecutive values by the distance of their representative points."""
from __future__ import annotations

import csv
import json
import time
from dataclasses import dataclass

import numpy as np

from .leafset import LeafSet


@dataclass(frozen=True)
class SweepPoint:
    """One parameter value: fractions by global attractor id (``-1`` diverged, ``-2``
    unresolved keep their labels), the attractors seen, ids new here (``born``), ids of the
    previous value missing here (``vanished``) and ids seen before that come back
    (``returned``), and whether the value came from the store."""

    value: float
    fractions: dict
    attractors: tuple
    born: tuple
    vanished: tuple
    seconds: float
    cached: bool
    returned: tuple = ()

    def to_dict(self) -> dict:
        return {"value": self.value, "fractions": {str(k): v for k, v in self.fractions.items()},
                "attractors": list(self.attractors), "born": list(self.born), "vanished": list(self.vanished),
                "returned": list(self.returned),
                "seconds": self.seconds, "cached": self.cached}


@dataclass(frozen=True)
class Sweep:
    """A sweep of ``param`` at octree level ``level``."""

    system: str
    param: str
    level: int
    points: tuple

    def ids(self) -> list:
        return sorted({k for p in self.points for k in p.fractions})

    def changes(self) -> list:
        """(value, born ids, vanished ids, returned ids) wherever the set of attractors changes."""
        return [(p.value, p.born, p.vanished, p.returned) for p in self.points[1:]
                if p.born or p.vanished or p.returned]

    def to_dict(self) -> dict:
        return {"system": self.system, "param": self.param, "level": self.level,
                "points": [p.to_dict() for p in self.points],
                "changes": [{"value": v, "born": list(b), "vanished": list(d), "returned": list(r)}
                            for v, b, d, r in self.changes()]}

    def to_frame(self):
        """Fractions as a ``pandas.DataFrame``: one row per parameter value (index named after the
        parameter), one column ``basin_<id>`` per matched attractor id (as the CSV; needs pandas)."""
        from ..frames import pandas

        ids = self.ids()
        df = pandas().DataFrame([[p.fractions.get(i, 0.0) for i in ids] for p in self.points],
                                columns=[f"basin_{i}" for i in ids], index=[p.value for p in self.points])
        df.index.name = self.param
        return df

    def write_json(self, path) -> None:
        with open(path, "w") as f:
            json.dump(self.to_dict(), f, indent=1)

    def write_csv(self, path) -> None:
        ids = self.ids()
        with open(path, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow([self.param] + [f"basin_{i}" for i in ids])
            for p in self.points:
                w.writerow([repr(p.value)] + [repr(p.fractions.get(i, 0.0)) for i in ids])

    def plot(self, path) -> None:
        """PNG of fractions against the parameter, a line per global id, changes marked."""
        import matplotlib

        matplotlib.use("Agg")
        from matplotlib import pyplot as plt

        x = [p.value for p in self.points]
        fig, ax = plt.subplots(figsize=(8, 4.5), dpi=100)
        for i in self.ids():
            ax.plot(x, [p.fractions.get(i, 0.0) for p in self.points], marker=".",
                    label={-1: "diverged", -2: "unresolved"}.get(i, f"attractor {i}"))
        for v, born, gone, back in self.changes():
            ax.axvline(v, color="0.6", ls="--", lw=0.8)
            ax.annotate(" ".join([f"+{b}" for b in born + back] + [f"−{g}" for g in gone]), (v, 1.0),
                        xycoords=("data", "axes fraction"), ha="center", va="bottom", fontsize=8)
        ax.set_xlabel(self.param)
        ax.set_ylabel("basin volume fraction")
        ax.set_title(f"{self.system}: basin fractions, octree level {self.level}")
        ax.legend(fontsize=8, loc="best")
        fig.tight_layout()
        fig.savefig(path)
        plt.close(fig)


def parse_range(text: str) -> tuple[str, np.ndarray]:
    """``NAME=START:STOP:COUNT`` → (name, values) with both ends included."""
    name, sep, rng = text.partition("=")
    parts = rng.split(":")
    if not sep or not name.strip() or len(parts) != 3:
        raise ValueError(f"--param expects NAME=START:STOP:COUNT, got {text!r}")
    try:
        a, b, n = float(parts[0]), float(parts[1]), int(parts[2])
    except ValueError:
        raise ValueError(f"--param {name.strip()}: {rng!r} is not START:STOP:COUNT numbers") from None
    if n < 1 or not (np.isfinite(a) and np.isfinite(b)):
        raise ValueError(f"--param {name.strip()}: COUNT must be ≥ 1 and START, STOP finite")
    return name.strip(), np.linspace(a, b, n)


def attractor_distance(p: np.ndarray, q: np.ndarray) -> float:
    """Distance of the centroids of two representative point sets (k×3, m×3): a fixed point
    that the classifier records as a small cell set near a bifurcation (slow convergence)
    still matches itself, which the Hausdorff distance of a spread-out set would not."""
    return float(np.linalg.norm(p.mean(axis=0) - q.mean(axis=0)))


def match(prev: dict, cur: dict, *, threshold: float) -> dict:
    """Greedy matching (smallest distance first, below ``threshold``) of current attractors
    (local label → points) to previous ones (global id → points): local label → global id."""
    pairs = sorted((attractor_distance(p, q), g, l) for g, p in prev.items() for l, q in cur.items())
    out, used = {}, set()
    for d, g, l in pairs:
        if d <= threshold and g not in used and l not in out:
            out[l] = g
            used.add(g)
    return out


def _result_key(spec, level: int, curvature: float) -> str:
    return f"sweep-point:{spec.hash}:L{int(level)}:c{float(curvature)!r}"


def model_result(spec, *, level: int, curvature: float = 0.0, executor=None, dataset=None) -> dict:
    """Refine ``spec`` to ``level`` and return its volume fractions and attractors (local labels);
    with ``dataset`` (a store Dataset) the classified points and catalog are kept there."""
    from ..octree import Refiner

    t0 = time.perf_counter()
    r = Refiner(spec, max_level=level, curvature=curvature, executor=executor).run(emit=False)
    vol = LeafSet.from_refiner(r).volumes
    if dataset is not None:
        keys, labels = r.forest.cache.items()
        dataset.add(keys, labels, max_level=level)
        if r.catalog is not None:
            dataset.save_catalog(r.catalog.to_json())
    atts = [{"label": a.id, "kind": a.kind, "period": a.period, "points": a.points.tolist()}
            for a in (r.catalog.attractors if r.catalog is not None else ())]
    return {"fractions": {str(k): v for k, v in vol.items()}, "attractors": atts,
            "seconds": time.perf_counter() - t0}


def sweep(spec, param: str, values, *, level: int, curvature: float = 0.0, store=None, keep: bool = False,
          threshold: float | None = None, executor=None, progress=None) -> Sweep:
    """Fractions of ``spec`` with ``param`` set to each of ``values`` (one octree per value).
    With ``store`` (a :class:`basinviz.store.Store`) each value's result is saved and a value
    already there is not recomputed; ``keep`` also keeps the classified points (the model) in
    the store. ``threshold``: largest distance of a match (default 5 % of the domain diagonal).
    Attractors are matched against every attractor seen so far (its last position), those of
    the previous value first, so one that the classifier misses at one value keeps its id."""
    values = [float(v) for v in values]
    if not values:
        raise ValueError("a sweep needs at least one parameter value")
    specs = [spec.with_params(**{param: v}) for v in values]  # validates name and range first
    lo, hi = (np.asarray(v, np.float64) for v in spec.domain)
    thr = 0.05 * float(np.linalg.norm(hi - lo)) if threshold is None else float(threshold)
    prev: dict = {}  # global id -> points at the previous value
    seen: dict = {}  # global id -> points where last seen
    next_id = 0
    out = []
    for k, (v, s) in enumerate(zip(values, specs)):
        key = _result_key(s, level, curvature)
        res = store.load_result(key) if store is not None else None
        cached = res is not None
        if res is None:
            ds = store.dataset(s.hash, spec_json=s.to_json()) if (store is not None and keep) else None
            res = model_result(s, level=level, curvature=curvature, executor=executor, dataset=ds)
            if store is not None:
                store.save_result(key, res)
        cur = {int(a["label"]): np.asarray(a["points"], np.float64).reshape(-1, 3) for a in res["attractors"]}
        m = match(prev, cur, threshold=thr)
        rest = {l: q for l, q in cur.items() if l not in m}
        older = {g: p for g, p in seen.items() if g not in prev}
        m.update(match(older, rest, threshold=thr))
        for lab in sorted(cur):
            if lab not in m:
                m[lab] = next_id
                next_id += 1
        born = tuple(sorted(m[l] for l in cur if m[l] not in seen)) if k else ()
        returned = tuple(sorted(m[l] for l in cur if m[l] in seen and m[l] not in prev))
        vanished = tuple(sorted(set(prev) - set(m.values())))
        fr = {}
        for lab, f in res["fractions"].items():
            g = m.get(int(lab), int(lab)) if int(lab) >= 0 else int(lab)
            fr[g] = fr.get(g, 0.0) + float(f)
        atts = tuple({"id": m[a["label"]], "kind": a["kind"], "period": a["period"], "point": a["points"][0]}
                     for a in res["attractors"])
        out.append(SweepPoint(value=v, fractions=fr, attractors=atts, born=born, vanished=vanished,
                              seconds=float(res["seconds"]), cached=cached, returned=returned))
        prev = {m[l]: q for l, q in cur.items()}
        seen.update(prev)
        if progress is not None:
            progress(k + 1, len(values))
    return Sweep(system=spec.name, param=param, level=int(level), points=tuple(out))
