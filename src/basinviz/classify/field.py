"""Kind ``'field'``: analytic label fields (used by octree/mesh tests) — evaluate, no dynamics."""
from __future__ import annotations


import numpy as np

from . import _spec
from .catalog import AttractorCatalog
from .kernels import thread_count

_TEMPLATE = '''

from numba import njit as _njit, prange as _prange


@_njit(cache=True, parallel=True, nogil=True, error_model='numpy')
def eval_field(pts, p, out):
    for i in _prange(pts.shape[0]):
        v = field(pts[i, 0], pts[i, 1], pts[i, 2], p)
        if v < -2 or v > 32767:
            v = -2
        out[i] = v
'''

def field_module(spec):
    """The compiled field module for ``spec`` (kept in ``systems.load_module``'s bounded LRU)."""
    from .. import systems

    return systems.load_module(systems.field_source(spec) + _TEMPLATE, tag="field")


def classify_field(spec, pts, *, catalog=None, threads=None, progress=None):
    """Labels of an analytic field; the catalog only lists the labels present (no attractors)."""
    from .engine import Classification

    mod = field_module(spec)
    out = np.empty(pts.shape[0], np.int16)
    if progress:
        progress(0, pts.shape[0])
    with thread_count(threads):
        mod.eval_field(pts, _spec.param_vector(spec), out)
    lo, hi = _spec.domain(spec)
    if catalog is None:
        catalog = AttractorCatalog(spec_hash=_spec.spec_hash(spec), grid_lo=lo, grid_hi=hi, grid_res=1,
                                   seeded=True, labels_present=[])
    present = set(catalog.labels_present or []) | {int(v) for v in np.unique(out) if v >= 0}
    catalog.labels_present = sorted(present)
    if progress:
        progress(pts.shape[0], pts.shape[0])
    return Classification(labels=out, catalog=catalog, iterations=0)
