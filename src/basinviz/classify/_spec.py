"""Reading what the classifier needs from a ``systems.SystemSpec`` (one place to adapt)."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import kernels as K


def _get(obj, *names, default=None):
    for n in names:
        if obj is not None and hasattr(obj, n):
            v = getattr(obj, n)
            if v is not None:
                return v
    return default


def param_vector(spec) -> np.ndarray:
    """Parameter values, float64[P] in ``spec.param_names`` order."""
    f = getattr(spec, "param_array", None) or getattr(spec, "param_vector", None)
    if callable(f):
        return np.ascontiguousarray(f(), np.float64)
    vals = _get(spec, "param_values", "values")
    if vals is None:
        params = spec.params
        names = list(spec.param_names)
        if isinstance(params, dict):
            vals = [params[n] for n in names]
        else:  # sequence of Param objects with .name/.value
            by = {p.name: _get(p, "value", "default") for p in params}
            vals = [by[n] for n in names]
    if isinstance(vals, dict):
        vals = [vals[n] for n in spec.param_names]
    return np.ascontiguousarray(np.asarray(vals, np.float64).reshape(-1))


def domain(spec) -> tuple[np.ndarray, np.ndarray]:
    """Domain box ``(lo float64[3], hi float64[3])``."""
    d = spec.domain
    lo = _get(d, "lo")
    hi = _get(d, "hi")
    if lo is None:
        lo, hi = d[0], d[1]
    return np.asarray(lo, np.float64).reshape(3), np.asarray(hi, np.float64).reshape(3)


def spec_hash(spec) -> str:
    h = getattr(spec, "hash", None)
    if callable(h):
        return str(h())
    if h is not None:
        return str(h)
    return str(_get(spec, "content_hash", "digest", default=""))


def _box(v):
    if v is None:
        return None
    lo = _get(v, "lo")
    hi = _get(v, "hi")
    if lo is None:
        lo, hi = v[0], v[1]
    return np.asarray(lo, np.float64).reshape(3), np.asarray(hi, np.float64).reshape(3)


@dataclass(frozen=True)
class Settings:
    """Classifier settings resolved to plain values (see ``systems.ClassifierSettings``)."""

    kind: str
    max_iter: int
    check_every: int
    confirm: int
    diverge_norm: float
    box_lo: np.ndarray
    box_hi: np.ndarray
    dt: float
    sample_steps: int
    tol: float
    max_period: int
    grid_lo: np.ndarray
    grid_hi: np.ndarray
    grid_res: tuple
    seed_points: int
    record: int
    max_tries: int
    delta: float
    chunk: int = 256
    sub_every: int = 0  #: samples between early-trap checks (divides check_every; 0: check_every)

    def iset(self, max_iter=None) -> np.ndarray:
        v = np.zeros(K.N_ISET, np.int64)
        v[K.I_MAX_ITER] = self.max_iter if max_iter is None else max_iter
        v[K.I_CHECK] = self.check_every
        v[K.I_CONFIRM] = self.confirm
        v[K.I_NSUB] = self.sample_steps
        v[K.I_TRIES] = self.max_tries
        v[K.I_CHUNK] = self.chunk
        v[K.I_SUB] = self.sub_every or self.check_every
        v[K.I_HOLD] = 1
        return v

    def fset(self) -> np.ndarray:
        v = np.zeros(K.N_FSET, np.float64)
        v[K.F_DT] = self.dt
        v[K.F_DIV2] = self.diverge_norm ** 2
        v[K.F_BLO:K.F_BLO + 3] = self.box_lo
        v[K.F_BHI:K.F_BHI + 3] = self.box_hi
        v[K.F_GLO:K.F_GLO + 3] = self.grid_lo
        v[K.F_GINV:K.F_GINV + 3] = np.asarray(self.grid_res, np.float64) / (self.grid_hi - self.grid_lo)
        v[K.F_DELTA] = self.delta
        return v


#: flows: RK4 steps at least worth one early-trap check (the check costs about one lockstep step)
TRAP_STEPS = 32


def sub_every(kind: str, check_every: int, sample_steps: int) -> int:
    """Samples between the kernel's early-trap checks: for flows the largest divisor of
    ``check_every`` with at most ``max(1, TRAP_STEPS // sample_steps)`` samples (Lorenz84: 1 sample
    = 0.2 time units, Lorenz / Thomas: 2); maps check only every ``check_every`` (unchanged)."""
    if kind != "flow":
        return check_every
    cap = max(1, TRAP_STEPS // max(1, sample_steps))
    return max(d for d in range(1, check_every + 1) if check_every % d == 0 and d <= cap)


def settings(spec) -> Settings:
    s = spec.settings
    lo, hi = domain(spec)
    ext = float(np.max(hi - lo))
    box = _box(_get(s, "box", "admissible", "admissible_box"))
    if box is None and _get(s, "box_lo") is not None:
        box = (np.asarray(s.box_lo, np.float64), np.asarray(s.box_hi, np.float64))
    if box is None:
        box = (np.full(3, -np.inf), np.full(3, np.inf))
    gbox = _box(_get(s, "grid_box"))
    if gbox is None:
        c, r = (lo + hi) / 2, (hi - lo)
        gbox = (c - r, c + r)
    res = _get(s, "grid_res", default=128)
    kind = spec.kind
    max_period = int(_get(s, "max_period", default=16))
    check_every = int(_get(s, "check_every", default=16))
    sample_steps = int(_get(s, "sample_steps", default=1)) if kind == "flow" else 1
    return Settings(
        kind=kind,
        max_iter=int(_get(s, "max_iter", default=2000)),
        check_every=check_every,
        confirm=int(_get(s, "confirm", default=3)),
        diverge_norm=float(_get(s, "diverge_norm", default=1e6)),
        box_lo=box[0], box_hi=box[1],
        dt=float(_get(s, "dt", default=0.01)),
        sample_steps=sample_steps,
        tol=float(_get(s, "tol", default=1e-8)),
        max_period=max_period if kind == "map" else 1,
        grid_lo=gbox[0], grid_hi=gbox[1],
        grid_res=tuple(int(r) for r in np.broadcast_to(np.asarray(res, np.int64), (3,))),
        seed_points=int(_get(s, "seed_points", default=2048)),
        record=int(_get(s, "record", default=4096)),
        max_tries=int(_get(s, "max_tries", default=3)),
        delta=float(_get(s, "perturbation", default=1e-6)) * ext,
        sub_every=sub_every(kind, check_every, sample_steps),
    )


def spec_to_json(spec) -> str:
    f = getattr(spec, "to_json", None)
    if callable(f):
        return f()
    import pickle, base64  # fallback only for stand-ins without JSON support
    return "pickle:" + base64.b64encode(pickle.dumps(spec)).decode()


def spec_from_json(text: str):
    if text.startswith("pickle:"):
        import pickle, base64
        return pickle.loads(base64.b64decode(text[7:]))
    from .. import systems

    f = getattr(systems.SystemSpec, "from_json", None)
    return f(text)
