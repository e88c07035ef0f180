"""SQLite (WAL) persistence of datasets, attractor catalogs and classified lattice points.

Public face: :class:`Store` (one file ``basinviz.sqlite`` in a data directory) and
:class:`Dataset` (one SystemSpec hash). See :mod:`basinviz.store.sqlite`.
"""
from .sqlite import Dataset, Store, default_data_dir, normalize_keys, denormalize_keys

__all__ = ["Store", "Dataset", "default_data_dir", "normalize_keys", "denormalize_keys"]
