"""Weighted least squares of a scaling law with a Student-t confidence interval on the slope."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class LineFit:
    """``y ≈ slope·x + intercept (+ correction·extra)``; ``[lo, hi]`` the slope's interval at
    ``confidence``; ``residuals`` y − fit at each point; ``correction`` the coefficient of the
    extra regressor and ``correction_stderr`` its standard error."""

    slope: float
    intercept: float
    lo: float
    hi: float
    stderr: float
    residuals: tuple
    confidence: float
    correction: float | None = None
    correction_stderr: float | None = None

    def to_dict(self) -> dict:
        return {"slope": self.slope, "intercept": self.intercept, "interval": [self.lo, self.hi],
                "stderr": self.stderr, "residuals": list(self.residuals), "confidence": self.confidence,
                "correction": self.correction, "correction_stderr": self.correction_stderr}


def fit_line(x, y, *, extra=None, weights=None, confidence: float = 0.95) -> LineFit:
    """Least squares of ``y`` on ``x`` and a constant (plus the regressor ``extra``: a
    finite-size correction term such as ε), with the slope's t interval on ``n − k`` degrees of
    freedom (k fitted coefficients). ``weights`` are 1/variance of each y: the residual
    variance is then never taken below the known one (scale factor ≥ 1)."""
    from scipy.stats import t as student_t

    x = np.asarray(x, np.float64)
    y = np.asarray(y, np.float64)
    if x.shape != y.shape or x.ndim != 1:
        raise ValueError("x and y must be 1-D arrays of one length")
    cols = [x, np.ones_like(x)] + ([] if extra is None else [np.asarray(extra, np.float64)])
    X = np.stack(cols, 1)
    n, k = X.shape
    if n < k + 1:
        raise ValueError(f"a fit of {k} coefficients with an interval needs at least {k + 1} points, got {n}")
    if np.unique(x).size < 2:
        raise ValueError("a line fit needs at least two distinct x values")
    w = np.ones(n) if weights is None else np.asarray(weights, np.float64)
    sw = np.sqrt(w)
    coef, *_ = np.linalg.lstsq(X * sw[:, None], y * sw, rcond=None)
    res = y - X @ coef
    s2 = float(np.sum(w * res ** 2) / (n - k))
    if weights is not None:
        s2 = max(s2, 1.0)
    cov = s2 * np.linalg.pinv((X * w[:, None]).T @ X)
    se = float(np.sqrt(max(cov[0, 0], 0.0)))
    q = float(student_t.ppf(0.5 + confidence / 2, n - k))
    slope = float(coef[0])
    return LineFit(slope=slope, intercept=float(coef[1]), lo=slope - q * se, hi=slope + q * se, stderr=se,
                   residuals=tuple(float(r) for r in res), confidence=float(confidence),
                   correction=float(coef[2]) if k > 2 else None,
                   correction_stderr=float(np.sqrt(max(cov[2, 2], 0.0))) if k > 2 else None)
