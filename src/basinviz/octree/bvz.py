"""``.bvz`` saved state: one zip file that reopens to continue refining (see docs/BVZ.md)."""
from __future__ import annotations

import hashlib
import io
import json
import zipfile

import numpy as np

from .. import lattice
from .cache import LabelCache
from .forest import INTERNAL

FORMAT = "basinviz-bvz"
VERSION = 1


class BVZError(ValueError):
    """A ``.bvz`` file that cannot be read (corrupt, truncated, wrong version, inconsistent)."""


def _npy(a) -> bytes:
    b = io.BytesIO()
    np.save(b, np.ascontiguousarray(a), allow_pickle=False)
    return b.getvalue()


def save(refiner, path) -> None:
    """Write the refiner's state (spec and its text form, catalog, settings, classified points, leaves,
    progress)."""
    from ..systems import SystemSpec  # noqa: F401  (spec must be a SystemSpec: to_dict)

    from ..systems.files import system_text

    r = refiner
    if not r.initialized:
        raise ValueError("nothing to save: the refiner has not started (call step() or run())")
    f = r.forest
    ck, cv = f.cache.items()
    pk, pv = r.probes.items()
    ek, ev = r.edge_cache.items()
    qk, _ = r._probed.items()
    live = f.live()
    order = np.argsort(f.cid[live])
    r._sync()
    arrays = {
        "corner_keys": ck, "corner_labels": cv, "probe_keys": pk, "probe_labels": pv,
        "edge_keys": ek, "edge_labels": ev, "probed_cells": qk,
        "leaf_ids": f.cid[live][order], "leaf_emitted": r.emitted[live][order],
        "unit_pass": r.upass, "unit_done": r.udone,
    }
    blobs = {f"{k}.npy": _npy(v) for k, v in arrays.items()}
    header = {
        "format": FORMAT, "version": VERSION,
        "spec": r.spec.to_dict(),
        "system_text": system_text(r.spec),
        "catalog": json.loads(r.catalog.to_json()) if r.catalog is not None else None,
        "settings": r.settings.to_dict(),
        "progress": {"steps": r.steps, "seconds": r.seconds, "counters": r.counters},
        "members": {name: {"sha256": hashlib.sha256(b).hexdigest(), "bytes": len(b)} for name, b in blobs.items()},
    }
    with zipfile.ZipFile(path, "w", compression=zipfile.ZIP_DEFLATED) as z:
        z.writestr("header.json", json.dumps(header, indent=1, sort_keys=True))
        for name, b in blobs.items():
            z.writestr(name, b)


def _open(path):
    try:
        return zipfile.ZipFile(path)
    except FileNotFoundError:
        raise
    except (zipfile.BadZipFile, OSError, EOFError) as e:
        raise BVZError(f"{path}: not a readable .bvz file (truncated or not a zip archive): {e}") from None


def _header(z, path) -> dict:
    try:
        header = json.loads(z.read("header.json"))
    except KeyError:
        raise BVZError(f"{path}: not a .bvz file (no header.json)") from None
    except (zipfile.BadZipFile, OSError, EOFError, ValueError, zlib_error()) as e:
        raise BVZError(f"{path}: corrupt header.json: {e}") from None
    if not isinstance(header, dict) or header.get("format") != FORMAT:
        raise BVZError(f"{path}: not a .bvz file (format field is {header.get('format') if isinstance(header, dict) else None!r})")
    if header.get("version") != VERSION:
        raise BVZError(f"{path}: unsupported .bvz version {header.get('version')!r} (this build reads {VERSION})")
    return header


def _spec(header, path):
    """The saved system: ``spec`` (``SystemSpec.to_dict``), else the ``system_text`` form."""
    from ..systems import SystemSpec
    from ..systems.files import read_system

    try:
        if isinstance(header.get("spec"), dict):
            return SystemSpec.from_dict(header["spec"])
        if isinstance(header.get("system_text"), str):
            return read_system(header["system_text"], where=f"{path}: system_text")
        raise ValueError("no spec")
    except Exception as e:  # noqa: BLE001 - any failure here is a malformed header
        raise BVZError(f"{path}: malformed spec in header: {e}") from None


def load_spec(path):
    """The :class:`~basinviz.systems.SystemSpec` saved in a ``.bvz`` (reads only its header)."""
    with _open(path) as z:
        return _spec(_header(z, path), path)


def load_system_text(path) -> str:
    """The saved system in the text form with header lines (docs/SYSTEMS.md); files written before
    ``system_text`` was stored get it generated from their spec."""
    from ..systems.files import system_text

    with _open(path) as z:
        header = _header(z, path)
    text = header.get("system_text")
    return text if isinstance(text, str) else system_text(_spec(header, path))


def _read(path):
    z = _open(path)
    with z:
        header = _header(z, path)
        arrays = {}
        for name, meta in header.get("members", {}).items():
            try:
                b = z.read(name)
            except KeyError:
                raise BVZError(f"{path}: member {name} is missing") from None
            except (zipfile.BadZipFile, OSError, EOFError, zlib_error()) as e:
                raise BVZError(f"{path}: member {name} is corrupt: {e}") from None
            if hashlib.sha256(b).hexdigest() != meta.get("sha256"):
                raise BVZError(f"{path}: member {name} is corrupt (checksum mismatch)")
            arrays[name[:-4]] = np.load(io.BytesIO(b), allow_pickle=False)
    return header, arrays


def zlib_error():
    import zlib

    return zlib.error


def load(path, *, executor=None, mesher=None, boundary=None):
    """Reopen a ``.bvz`` as a :class:`~basinviz.octree.Refiner` that continues where it stopped."""
    from ..classify import AttractorCatalog
    from .refine import Refiner

    header, A = _read(path)
    need = ["corner_keys", "corner_labels", "leaf_ids", "unit_pass", "unit_done"]
    missing = [n for n in need if n not in A]
    if missing:
        raise BVZError(f"{path}: missing arrays {missing}")
    spec = _spec(header, path)
    try:
        catalog = AttractorCatalog.from_json(header["catalog"]) if header.get("catalog") else None
        st = dict(header["settings"])
    except Exception as e:  # noqa: BLE001 - any failure here is a malformed header
        raise BVZError(f"{path}: malformed catalog/settings in header: {e}") from None
    r = Refiner(spec, max_level=st["max_level"], start_level=st["start_level"], curvature=st["curvature"],
                smoothing=st["smoothing"], edge_search=st["edge_search"], probes=st["probes"],
                unit_level=st["unit_level"], executor=executor, catalog=catalog, mesher=mesher, boundary=boundary)
    N = r.max_level
    f = r.forest
    ids = np.asarray(A["leaf_ids"], np.int64)
    lev, org = lattice.cell_from_ids(ids, max_level=N)
    if ids.size == 0 or (lev < 3).any() or (lev > N).any() or ((org < 0) | (org >= (1 << N))).any():
        raise BVZError(f"{path}: leaf cell ids out of range for max_level {N}")
    if int(((np.int64(1) << (N - lev)) ** 3).sum()) != (1 << N) ** 3:
        raise BVZError(f"{path}: the leaves do not tile the domain")
    ck, cv = A["corner_keys"], A["corner_labels"]
    if ck.shape != cv.shape:
        raise BVZError(f"{path}: corner keys and labels differ in length")
    f.cache = LabelCache.from_items(ck, cv.astype(np.int16))
    r.probes = LabelCache.from_items(A.get("probe_keys", np.zeros(0, np.int64)), A.get("probe_labels", np.zeros(0, np.int16)))
    r.edge_cache = LabelCache.from_items(A.get("edge_keys", np.zeros(0, np.int64)), A.get("edge_labels", np.zeros(0, np.int16)))
    q = A.get("probed_cells", np.zeros(0, np.int64))
    if len(q):
        r._probed.put(q, np.int8(1))
    m = len(ids)
    f._grow(m)
    f.n = m
    try:
        f._place(np.arange(m), org, lev)
    except RuntimeError:
        raise BVZError(f"{path}: a leaf corner has no stored classification") from None
    # ancestors are internal nodes
    for L in range(3, N):
        sel = lev > L
        if not sel.any():
            continue
        o = (org[sel] >> (N - L)) << (N - L)
        anc = np.unique(lattice.cell_ids(np.full(len(o), L), o, max_level=N))
        f.nodes.put(anc, INTERNAL)
    up, ud = A["unit_pass"], A["unit_done"]
    if up.shape != r.upass.shape or ud.shape != r.udone.shape:
        raise BVZError(f"{path}: progress arrays do not match unit_level {st['unit_level']}")
    r.upass[:] = up
    r.udone[:] = ud
    r.initialized = True
    prog = header.get("progress", {})
    r.steps = int(prog.get("steps", 0))
    r.seconds = float(prog.get("seconds", 0.0))
    r.counters.update({k: int(v) for k, v in prog.get("counters", {}).items() if k in r.counters})
    r._sync()
    em = A.get("leaf_emitted")
    if em is not None:  # which leaves the saving refiner's stream holds (a kept model replays that stream)
        if em.shape != ids.shape:
            raise BVZError(f"{path}: leaf_emitted has {em.size} entries for {ids.size} leaves")
        r.emitted[:m] = em.astype(bool)
    return r
