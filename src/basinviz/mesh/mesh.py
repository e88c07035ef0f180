"""The :class:`Mesh` container: shared vertices, labelled oriented faces (ARCHITECTURE.md)."""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

KIND_INTERFACE = 0
KIND_JUNCTION = 1
KIND_BOUNDARY = 2


@dataclass
class Mesh:
    """Indexed triangle mesh of basin surfaces.

    ``vertices float32[V,3]`` domain coordinates, ``fine int64[V,3]`` exact fine-unit positions
    (``lattice * 32``; vertices are welded by them), ``faces int32[F,3]``, ``front/back
    int16[F]`` (right-hand normal points into ``front``), ``kind uint8[F]`` (0 interface,
    1 junction with a -4 side, 2 domain boundary). ``stats`` holds timings and counters.
    """

    vertices: np.ndarray
    fine: np.ndarray
    faces: np.ndarray
    front: np.ndarray
    back: np.ndarray
    kind: np.ndarray
    stats: dict = field(default_factory=dict)

    @property
    def n_faces(self) -> int:
        return int(self.faces.shape[0])

    @property
    def n_vertices(self) -> int:
        return int(self.vertices.shape[0])

    def labels(self) -> np.ndarray:
        """Sorted distinct labels named by any face (special labels included)."""
        return np.unique(np.concatenate([self.front, self.back]))

    def faces_of_label(self, label: int, oriented_out: bool = True) -> np.ndarray:
        """Faces naming ``label`` (int32[k,3]); with ``oriented_out`` the faces with
        ``front == label`` are flipped so every normal points out of the label's region."""
        b = self.faces[self.back == label]
        f = self.faces[(self.front == label) & (self.back != label)]
        if oriented_out:
            f = f[:, ::-1]
        return np.ascontiguousarray(np.concatenate([b, f]).astype(np.int32))

    def boundary_edges_of(self, label: int) -> np.ndarray:
        """Directed edges of ``label``'s outward surface not matched by their reverse (with
        multiplicity); empty for a closed, consistently oriented surface."""
        f = self.faces_of_label(label).astype(np.int64)
        if f.size == 0:
            return np.zeros((0, 2), np.int64)
        e = np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]])
        n = max(int(self.n_vertices), 1)
        key = e[:, 0] * n + e[:, 1]
        rkey = e[:, 1] * n + e[:, 0]
        k, c = np.unique(key, return_counts=True)
        rk, rc = np.unique(rkey, return_counts=True)
        # count of each directed edge minus count of its reverse
        allk = np.union1d(k, rk)
        ck = np.zeros(allk.size, np.int64)
        ck[np.searchsorted(allk, k)] += c
        ck[np.searchsorted(allk, rk)] -= rc
        bad = allk[ck > 0]
        return np.stack([bad // n, bad % n], axis=1)

    def is_closed_for(self, label: int) -> bool:
        """Every directed edge of the label's outward-oriented faces is matched by its reverse."""
        return self.boundary_edges_of(label).shape[0] == 0

    def euler_characteristic(self, label: int | None = None) -> int:
        """V − E + F of the whole mesh or of one label's surface (vertices used by its faces)."""
        f = self.faces if label is None else self.faces_of_label(label)
        if f.size == 0:
            return 0
        f = f.astype(np.int64)
        v = np.unique(f).size
        e = np.sort(np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]]), axis=1)
        ne = np.unique(e[:, 0] * (int(f.max()) + 1) + e[:, 1]).size
        return int(v - ne + f.shape[0])

    def normals(self) -> np.ndarray:
        """Unit right-hand face normals (float64[F,3]) in domain coordinates."""
        v = self.vertices.astype(np.float64)
        n = np.cross(v[self.faces[:, 1]] - v[self.faces[:, 0]], v[self.faces[:, 2]] - v[self.faces[:, 0]])
        ln = np.linalg.norm(n, axis=1)
        return n / np.where(ln > 0, ln, 1.0)[:, None]

    def centroids(self) -> np.ndarray:
        return self.vertices.astype(np.float64)[self.faces].mean(axis=1)
