"""Full-resolution cutting planes (§4): classify an N×M grid of an axis-aligned plane."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import _spec
from .catalog import AttractorCatalog

AXES = ("x", "y", "z")


@dataclass
class SliceResult:
    """``labels[i, j]`` is the label of the point ``(u[j], v[i])`` of the plane ``axis = at``;
    (u, v) are the two remaining axes in x, y, z order."""

    labels: np.ndarray
    u: np.ndarray
    v: np.ndarray
    axis: str
    at: float
    catalog: AttractorCatalog
    variables: tuple = AXES  # the system's names of x, y, z (for axis titles)
    status: object = None  #: ``status.Unresolved`` of the plane's labels (None for previews)

    @property
    def axes_uv(self) -> tuple[str, str]:
        return tuple(a for a in AXES if a != self.axis)

    @property
    def names_uv(self) -> tuple[str, str]:
        """The system's names of the u and v axes."""
        a = AXES.index(self.axis)
        return tuple(n for k, n in enumerate(self.variables) if k != a)

    @property
    def name_axis(self) -> str:
        return self.variables[AXES.index(self.axis)]

    def fractions(self) -> dict[int, float]:
        vals, cnt = np.unique(self.labels, return_counts=True)
        return {int(v): float(c) / self.labels.size for v, c in zip(vals, cnt)}


def plane_points(*, axis: str, at: float, u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """(M*N, 3) points of the plane in row-major [i, j] order."""
    a = AXES.index(axis)
    ua, va = [k for k in range(3) if k != a]
    pts = np.empty((v.size, u.size, 3))
    pts[:, :, a] = at
    pts[:, :, ua] = u[None, :]
    pts[:, :, va] = v[:, None]
    return pts.reshape(-1, 3)


def plane_grid(*, axis, at, res, res_v=None, extent=None, lo, hi, inside=False):
    """Validated grid of the plane ``axis = at`` (§4): ``(a, at, u, v, points)`` with ``a`` the axis
    index, ``u`` (``res``) and ``v`` (``res_v``) the coordinates on the two other axes, both ends
    included, ``extent = (u0, u1, v0, v1)`` defaulting to the domain ``[lo, hi]``, and ``points``
    ``(res_v * res, 3)`` in row-major ``[i, j]`` order. ``axis`` is ``"x"/"y"/"z"`` or 0–2; with
    ``inside`` the plane must cut the domain. Raises ``ValueError`` naming the bad argument."""
    if isinstance(axis, (int, np.integer)) and not isinstance(axis, bool) and 0 <= int(axis) < 3:
        axis = AXES[int(axis)]
    if axis not in AXES:
        raise ValueError(f"axis must be one of x, y, z, got {axis!r}")
    res = int(res)
    res_v = res if res_v is None else int(res_v)
    if res < 2 or res_v < 2:
        raise ValueError("slice resolution must be at least 2 in each direction")
    a = AXES.index(axis)
    ua, va = [k for k in range(3) if k != a]
    if extent is None:
        extent = (lo[ua], hi[ua], lo[va], hi[va])
    extent = tuple(float(e) for e in extent)
    if len(extent) != 4 or not all(np.isfinite(extent)) or extent[0] >= extent[1] or extent[2] >= extent[3]:
        raise ValueError(f"extent must be finite U0 < U1, V0 < V1, got {extent}")
    at = float(at)
    if not np.isfinite(at):
        raise ValueError("slice position must be finite")
    if inside and not (lo[a] <= at <= hi[a]):
        raise ValueError(f"slice position {axis}={at} is outside the domain [{lo[a]}, {hi[a]}]")
    u = np.linspace(extent[0], extent[1], res)
    v = np.linspace(extent[2], extent[3], res_v)
    return a, at, u, v, plane_points(axis=axis, at=at, u=u, v=v)


def slice(spec, *, axis, at, extent=None, res, res_v=None, catalog=None, threads=None, executor=None,
          progress=None) -> SliceResult:
    """Classify the plane ``axis = at`` on a ``res × res_v`` grid, both range ends included.

    ``extent = (u0, u1, v0, v1)`` defaults to the domain's extent on the two other axes.
    """
    from .engine import classify

    if axis not in AXES:
        raise ValueError(f"axis must be one of x, y, z, got {axis!r}")
    lo, hi = _spec.domain(spec)
    _, at, u, v, pts = plane_grid(axis=axis, at=at, res=res, res_v=res_v, extent=extent, lo=lo, hi=hi)
    c = classify(spec, pts, catalog=catalog, threads=threads, executor=executor, progress=progress)
    return SliceResult(labels=c.labels.reshape(len(v), len(u)), u=u, v=v, axis=axis, at=at, catalog=c.catalog,
                       variables=tuple(getattr(spec, "variables", AXES)), status=c.status)


__all__ = ["slice", "SliceResult", "plane_points", "plane_grid"]
