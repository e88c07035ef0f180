"""The top-level Python API (``import basinviz``): classify, slice and compute with an honest status.

Each call returns its result with a ``status`` (:class:`basinviz.classify.Unresolved`: the share
of unresolved points, label −2) and warns with :class:`basinviz.classify.UnresolvedWarning`
when more than 1 % of the classified points are unresolved (issue 15). ``compute`` runs the
adaptive octree (§3) to a level and returns a :class:`ComputeResult`.
"""
from __future__ import annotations

import contextlib
import os

import numpy as np

from .classify.engine import classify as classify_points
from .classify.slices import slice as slice_plane
from .classify.status import unresolved_status, warn_unresolved
from .systems import as_spec

__all__ = ["classify", "slice", "compute", "ComputeResult"]


def _points_progress(progress, description):
    """``(callback, bar context)`` for a ``progress=`` option (basinviz/progress.py)."""
    from .progress import PointsBar, wants_bar

    if callable(progress):
        return progress, contextlib.nullcontext()
    bar = PointsBar(description, enabled=wants_bar(progress))
    return bar, bar


def classify(spec, points, *, progress=None, **options):
    """Labels of start points (§1) of ``spec`` (a SystemSpec or a built-in name):
    :func:`basinviz.classify.classify` plus the unresolved warning.
    ``progress``: ``None`` a rich bar when stderr is a terminal, ``False`` none, or ``progress(done, total)``."""
    spec = as_spec(spec)
    cb, bar = _points_progress(progress, f"{spec.name} classify")
    with bar:
        c = classify_points(spec, points, progress=cb, **options)
    warn_unresolved(c.status)
    return c


def slice(spec, *, axis, at, progress=None, **options):
    """A full-resolution cutting plane (§4): :func:`basinviz.classify.slice` plus the unresolved warning.
    ``progress`` as for :func:`classify`."""
    spec = as_spec(spec)
    cb, bar = _points_progress(progress, f"{spec.name} slice {axis} = {at:g}")
    with bar:
        s = slice_plane(spec, axis=axis, at=at, progress=cb, **options)
    if s.status is not None:
        warn_unresolved(s.status)
    return s


class ComputeResult:
    """An octree computation (§3) of one system: ``refiner`` (:class:`basinviz.octree.Refiner`),
    ``fractions`` (label → volume fraction of the domain; :meth:`fractions_frame` as a pandas
    DataFrame), ``catalog`` (attractors), ``status`` (unresolved share of the classified lattice
    points), :meth:`to_trimesh` / :meth:`to_pyvista`, :meth:`save` (.bvz) and :meth:`load`."""

    def __init__(self, refiner):
        self.refiner = refiner
        self.spec = refiner.spec
        _, labels = refiner.forest.cache.items()
        cat = refiner.catalog
        self.status = unresolved_status(self.spec, labels, n_attractors=len(cat) if cat is not None else None)

    @property
    def catalog(self):
        """The :class:`basinviz.classify.AttractorCatalog` (ids, kinds, points, colours)."""
        return self.refiner.catalog

    @property
    def fractions(self) -> dict[int, float]:
        """Volume fraction per label (attractor ids, −1 diverged, −2 unresolved); sums to 1."""
        return {int(k): float(v) for k, v in sorted(self.refiner.forest.label_volumes().items())}

    @property
    def unresolved(self) -> float:
        """Share of the classified lattice points left unresolved (label −2)."""
        return self.status.fraction

    @property
    def stats(self) -> dict:
        return self.refiner.stats()

    def fractions_frame(self):
        """:attr:`fractions` as a ``pandas.DataFrame`` indexed by label, with the basin's ``name``
        (attractor description or special region), ``kind``, ``fraction`` and ``color`` (needs
        pandas: ``pip install 'basinviz[pandas]'``)."""
        from .frames import fractions_frame

        return fractions_frame(self.fractions, self.catalog)

    def _mesh(self):
        from .octree.export import model_mesh

        return model_mesh(self.refiner)

    def to_trimesh(self):
        """The basin surfaces as a ``trimesh.Trimesh`` in domain coordinates; per-face
        ``front``/``back`` labels and ``kind`` (0 interface, 1 junction, 2 domain boundary) are in
        ``face_attributes`` (docs/ARCHITECTURE.md, "Triangles")."""
        from .mesh.export import to_trimesh

        return to_trimesh(self._mesh())

    mesh = to_trimesh  #: the earlier name of :meth:`to_trimesh`

    def to_pyvista(self, *, by_label: bool = False):
        """The basin surfaces as a ``pyvista.PolyData`` (cell data ``front``, ``back``, ``kind`` and
        ``rgb``, the colour each face shows) or, ``by_label=True``, a ``pyvista.MultiBlock`` of one
        closed, outward-oriented surface per label named after its basin (needs PyVista:
        ``pip install 'basinviz[pyvista]'``)."""
        from .mesh.export import to_pyvista

        return to_pyvista(self._mesh(), catalog=self.catalog, by_label=by_label)

    @classmethod
    def load(cls, path) -> "ComputeResult":
        """A saved computation (.bvz, docs/BVZ.md) as a result, without classifying anything."""
        from .octree import bvz

        return cls(bvz.load(os.fspath(path)))

    def save(self, path) -> str:
        """Write the state as ``.bvz`` (docs/BVZ.md; ``basinviz export``/``slice --preview`` read it)."""
        from .octree import bvz

        path = os.fspath(path)
        if not path.lower().endswith(".bvz"):
            raise ValueError(f"save({path!r}): the file name must end in .bvz")
        bvz.save(self.refiner, path)
        return path

    def __repr__(self):
        fr = ", ".join(f"{k}: {v:.3f}" for k, v in self.fractions.items())
        return f"ComputeResult({self.spec.name}, level {self.refiner.max_level}, fractions {{{fr}}})"


def compute(spec, *, level: int, curvature: float = 20.0, smoothing: float = 0.0, edge_search: int = 0,
            probes: int = 0, threads: int | None = None, executor=None, progress=None) -> ComputeResult:
    """Refine the basin-boundary octree of ``spec`` (a SystemSpec or a built-in name) to ``level`` (§3.4: curvature §3.1.1 in degrees,
    smoothing §2.3, ``edge_search`` bisection steps, ``probes`` missed-parts probes per simple cell).

    ``threads``: numba threads of the local executor (default all); ``executor``: e.g. a
    ``DaskExecutor``; ``progress``: ``None`` a rich bar when stderr is a terminal, ``False`` none,
    or ``progress(refiner)`` called after every step (basinviz/progress.py). Warns
    (:class:`UnresolvedWarning`) when more than 1 % of the classified points are unresolved."""
    from .classify import LocalExecutor
    from .octree import Refiner

    if isinstance(level, bool) or not isinstance(level, (int, np.integer)):
        raise TypeError(f"level must be an integer octree level, got {level!r}")
    spec = as_spec(spec)
    if executor is None and threads is not None:
        executor = LocalExecutor(threads=threads)
    r = Refiner(spec, max_level=int(level), curvature=float(curvature), smoothing=float(smoothing),
                edge_search=int(edge_search), probes=int(probes), executor=executor)
    from .progress import RefinerBar, wants_bar

    if callable(progress):
        r.run(progress=progress, emit=False)
    else:
        with RefinerBar(f"{spec.name} octree", r, enabled=wants_bar(progress)) as bar:
            r.run(progress=bar, emit=False)
    res = ComputeResult(r)
    warn_unresolved(res.status)
    return res

