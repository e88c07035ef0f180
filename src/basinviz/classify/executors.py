"""Where batches run: ``LocalExecutor`` (numba threads here) or ``DaskExecutor`` (a cluster).

An executor only runs the blocked kernel on batches of points with the catalog known at
submission; everything that changes the catalog (discovery) happens centrally in
``engine.resolve``, in point-index order, so every executor gives the same labels.
"""
from __future__ import annotations

import numpy as np


class LocalExecutor:
    """Run batches one after another in this process with ``threads`` numba threads."""

    def __init__(self, *, threads: int | None = None):
        self.threads = threads

    def map(self, prep, catalog, pts, bounds):
        for s, e in bounds:  # lazily: each batch sees discoveries of the previous ones
            yield prep.run(catalog, pts[s:e], threads=self.threads)


def _dask_task(spec_json: str, catalog_json: str, pts: np.ndarray, threads):
    """Worker side: rebuild spec and catalog, compile (disk-cached) and run the kernel."""
    from . import _spec
    from .catalog import AttractorCatalog
    from .engine import prepare

    spec = _spec.spec_from_json(spec_json)
    prep = prepare(spec)
    cat = AttractorCatalog.from_json(catalog_json)
    return prep.run(cat, pts, threads=threads)


class DaskExecutor:
    """Run batches on a Dask ``distributed`` cluster (extra ``cluster``).

    ``DaskExecutor(address)`` connects to ``tcp://host:port``; ``DaskExecutor(client=c)``
    reuses a client. Workers receive the spec JSON, the catalog JSON and the points.
    """

    def __init__(self, address: str | None = None, *, client=None, threads_per_task: int | None = None):
        try:
            import distributed  # noqa: F401  (lazy: the extra is optional)
        except ImportError:  # pragma: no cover - depends on installation
            raise RuntimeError("the Dask executor needs the 'cluster' extra: pip install basinviz[cluster]") from None
        if client is None:
            if address is None:
                raise ValueError("DaskExecutor needs a scheduler address or a client")
            from distributed import Client

            try:
                client = Client(address, timeout="10s")
            except OSError as e:
                raise RuntimeError(f"cannot reach Dask scheduler {address}: {e}") from None
            self._own = True
        else:
            self._own = False
        self.client = client
        self.threads = threads_per_task

    def map(self, prep, catalog, pts, bounds):
        from . import _spec

        spec_json = _spec.spec_to_json(prep.spec)
        cat_json = catalog.to_json()
        futs = [self.client.submit(_dask_task, spec_json, cat_json, pts[s:e], self.threads, pure=False)
                for s, e in bounds]
        for f in futs:
            yield f.result()

    def close(self):
        if self._own:
            self.client.close()
