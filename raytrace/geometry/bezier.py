"""Bézier patches: crack-free tessellation of patch sets, the ``.bpt`` patch-table reader
and the shipped Utah teapot (package data ``raytrace/geometry/data/teapot.bpt``).

See ``docs/surfaces.md`` for the tessellation and how patches sharing an edge share its
vertices.
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path

import numpy as np

from raytrace.geometry import curves
from raytrace.geometry.tensor import TensorSurface, derivative_bound_lines
from raytrace.geometry.tessellation import (
    MAX_ROUNDS,
    SNAP,
    Mesh,
    check_grid_size,
    check_tolerance,
    grid_mesh,
    refine_step,
    scale_of,
    weld,
)

__all__ = ["TEAPOT_BPT", "bezier_patches", "load_bpt", "teapot_patches"]

#: The Utah teapot shipped with the package (classic 32-patch, 306-vertex table), as an
#: :mod:`importlib.resources` file (it has ``read_text``; a plain path when installed).
TEAPOT_BPT = resources.files("raytrace.geometry") / "data" / "teapot.bpt"


class _LineClasses:
    """Union–find with parity over the patches' ``u``/``v`` line sets.

    Variable ``2p`` is patch ``p``'s set of ``u`` lines, ``2p + 1`` its ``v`` lines.  Two
    variables joined with parity 1 are mirror images (``s -> 1 - s``); a class that would
    need both parities is made symmetric.
    """

    def __init__(self, n: int) -> None:
        self.parent = list(range(n))
        self.parity = [0] * n
        self.conflict = [False] * n

    def find(self, x: int) -> tuple[int, int]:
        p = 0
        path = []
        while self.parent[x] != x:
            path.append(x)
            p ^= self.parity[x]
            x = self.parent[x]
        root, acc = x, p
        for y in path:  # path compression
            nxt = acc ^ self.parity[y]
            self.parent[y], self.parity[y] = root, acc
            acc = nxt
        return root, p

    def union(self, a: int, b: int, parity: int) -> None:
        ra, pa = self.find(a)
        rb, pb = self.find(b)
        if ra == rb:
            if pa ^ pb != parity:
                self.conflict[ra] = True
            return
        self.parent[rb], self.parity[rb] = ra, pa ^ pb ^ parity
        self.conflict[ra] = self.conflict[ra] or self.conflict[rb]

    def unify(self, lines: list[np.ndarray]) -> list[np.ndarray]:
        """Give every variable of a class the union of the class's lines (in its own sense)."""
        members: dict[int, list[tuple[int, int]]] = {}
        for x in range(len(lines)):
            r, p = self.find(x)
            members.setdefault(r, []).append((x, p))
        out = list(lines)
        for r, group in members.items():
            if len(group) == 1 and not self.conflict[r]:
                continue
            merged = np.concatenate([_mirror(lines[x], p) for x, p in group])
            if self.conflict[r]:
                merged = np.concatenate([merged, 1.0 - merged])
            merged = _unique_lines(merged)
            for x, p in group:
                out[x] = _mirror(merged, p)
        return out


def _mirror(lines: np.ndarray, parity: int) -> np.ndarray:
    return (1.0 - lines[::-1]) if parity else lines


def _unique_lines(values: np.ndarray) -> np.ndarray:
    v = np.sort(values)
    keep = np.concatenate([[True], np.diff(v) > 1e-12])
    v = v[keep]
    v[0], v[-1] = 0.0, 1.0
    return v


def _shared_edge_classes(patches: np.ndarray, scale: float) -> _LineClasses:
    """Line classes joining the ``u``/``v`` line sets of patches whose edges have the same
    control points (in the same or the opposite direction; collapsed edges join nothing)."""
    classes = _LineClasses(2 * patches.shape[0])
    seen: dict[tuple, list[tuple[int, bool]]] = {}
    for p, P in enumerate(patches):
        edges = ((P[:, 0], 2 * p), (P[:, -1], 2 * p), (P[0, :], 2 * p + 1), (P[-1, :], 2 * p + 1))
        for edge, var in edges:
            q = np.round(edge / (SNAP * scale)).astype(np.int64)
            if np.all(q == q[0]):
                continue  # collapsed edge (pole): no neighbour to match
            fwd, rev = tuple(q.ravel()), tuple(q[::-1].ravel())
            canon = min(fwd, rev)
            seen.setdefault(canon, []).append((var, canon != fwd))
    for entries in seen.values():
        v0, f0 = entries[0]
        for v1, f1 in entries[1:]:
            classes.union(v0, v1, int(f0 != f1))
    return classes


def bezier_patches(patches, tolerance: float = 1e-3) -> Mesh:
    """Tessellate Bézier patches (bicubic: ``(p, 4, 4, 3)``) into one triangle mesh.

    Parameters
    ----------
    patches : (p, a, b, 3) array_like
        ``patches[q, i, j]`` is control point ``P_ij`` of patch ``q``, ``i`` along ``u``
        (degree ``a - 1``) and ``j`` along ``v`` (degree ``b - 1``); a single ``(a, b, 3)``
        patch is accepted.  Normals are ``dP/du x dP/dv``.
    tolerance : float
        Largest distance (world units) between the surface and the triangles.

    Returns
    -------
    vertices (n, 3) float64, faces (m, 3) int64, normals (n, 3) float64
        Patches sharing an edge share its vertices' positions (no cracks).
    """
    P = np.asarray(patches, dtype=np.float64)
    if P.ndim == 3:
        P = P[None]
    if P.ndim != 4 or P.shape[-1] != 3 or P.shape[1] < 2 or P.shape[2] < 2 or P.shape[0] == 0:
        raise ValueError(f"patches must be (p, a, b, 3) with a, b >= 2, got shape {P.shape}")
    if not np.all(np.isfinite(P)):
        raise ValueError("patch control points must be finite")
    scale = scale_of(P)
    tol = check_tolerance(tolerance, scale)
    ku, kv = P.shape[1], P.shape[2]
    tu, tv = curves.open_uniform_knots(ku, ku), curves.open_uniform_knots(kv, kv)
    surfaces = [TensorSurface(p, ku, kv, tu, tv) for p in P]

    lines: list[np.ndarray] = []
    for s in surfaces:
        lines.extend(derivative_bound_lines(s, tol))
    classes = _shared_edge_classes(P, scale)
    lines = classes.unify(lines)
    passed: list[tuple[np.ndarray, np.ndarray] | None] = [None] * len(surfaces)
    for _ in range(MAX_ROUNDS):
        refined = False
        sizes = [lines[2 * q].size * lines[2 * q + 1].size for q in range(len(surfaces))]
        total = sum(sizes)
        for q, s in enumerate(surfaces):
            cur = (lines[2 * q], lines[2 * q + 1])
            done = passed[q]
            if done is not None and all(np.array_equal(x, y) for x, y in zip(done, cur)):
                continue
            check_grid_size(*cur, others=total - sizes[q])
            u_new, v_new, ok = refine_step(s, cur[0], cur[1], tol)
            if ok:
                passed[q] = cur
            else:
                lines[2 * q], lines[2 * q + 1] = u_new, v_new
                refined = True
        lines = classes.unify(lines)
        if not refined and all(
            d is not None
            and np.array_equal(d[0], lines[2 * q])
            and np.array_equal(d[1], lines[2 * q + 1])
            for q, d in enumerate(passed)
        ):
            break
    else:
        raise RuntimeError("Bézier patch tessellation did not converge")
    meshes = [
        m
        for q, s in enumerate(surfaces)
        for m in grid_mesh(s, lines[2 * q], lines[2 * q + 1], scale)
    ]
    return weld(meshes, scale)


#: the highest degree along u or v a patch file's patches may have
BPT_MAX_DEGREE = 20


def load_bpt(path, max_patches: int = 100_000) -> np.ndarray:
    """Read Bézier patches from a text file; returns ``(p, a, b, 3)`` in the ``[u][v]`` layout.

    ``path`` is a file name, a :class:`~pathlib.Path` or an :mod:`importlib.resources` file
    (anything with ``read_text``, like :data:`TEAPOT_BPT`).

    Two layouts are understood (``#`` starts a comment; commas and blanks separate numbers):

    * the classic Utah-teapot *vertex + patch table* (Newell's data): the number of patches,
      one line of 16 1-based vertex indices per patch, the number of vertices, then one
      ``x, y, z`` line per vertex;
    * the *BPT* layout: the number of patches, then per patch a line ``du dv`` (degrees) and
      ``(du + 1) (dv + 1)`` lines ``x y z``.

    In both, a patch's points are listed with ``u`` varying fastest (RenderMan order: rows of
    constant ``v``); they are returned transposed to this module's ``P[i = u][j = v]``, for
    which ``dP/du x dP/dv`` points out of the classic teapot.

    A ValueError names the line where the file is not one of these (counts, at most
    ``max_patches`` patches, degrees from 1 to BPT_MAX_DEGREE, vertex numbers, numbers
    that are not, data past the last patch); the caller names the file.
    """
    source = path if hasattr(path, "read_text") else Path(path)
    rows = []  # (line number, tokens) of the lines with data
    for no, raw in enumerate(source.read_text().splitlines(), 1):
        toks = raw.split("#", 1)[0].replace(",", " ").split()
        if toks:
            rows.append((no, toks))
    if not rows:
        raise ValueError("no data")
    at = 0

    def take(what: str, n: int, conv):
        """The next data line's n numbers (conv each), or a ValueError naming the line."""
        nonlocal at
        if at >= len(rows):
            raise ValueError(f"the file ends at line {rows[-1][0]}; expected {what}")
        no, toks = rows[at]
        got = " ".join(toks)
        got = got if len(got) <= 60 else got[:57] + "..."
        try:
            if len(toks) != n:
                raise ValueError
            vals = [conv(x) for x in toks]
        except ValueError:
            raise ValueError(f"line {no}: expected {what}, got {got!r}") from None
        at += 1
        return no, vals

    def count(what: str, lo: int, hi: int) -> int:
        no, (k,) = take(what, 1, int)
        if not lo <= k <= hi:
            raise ValueError(f"line {no}: expected {what} from {lo} to {hi}, got {k}")
        return k

    n_patches = count("the number of patches", 1, max_patches)
    if at < len(rows) and len(rows[at][1]) == 16:  # vertex + patch table
        idx = np.array(
            [take("16 vertex numbers (a patch)", 16, int)[1] for _ in range(n_patches)], np.int64
        )
        n_vert = count("the number of vertices", 1, 16 * max_patches)
        verts = np.array([take("a vertex x y z", 3, float)[1] for _ in range(n_vert)])
        bad = np.flatnonzero((idx < 1) | (idx > n_vert))
        if bad.size:
            q, k = divmod(int(bad[0]), 16)
            raise ValueError(
                f"line {rows[1 + q][0]}: vertex number {idx[q, k]} of patch {q + 1}: expected "
                f"1 to {n_vert} (the vertices listed)"
            )
        patches = verts[idx - 1].reshape(n_patches, 4, 4, 3)  # [patch, v, u]
    else:  # BPT: "du dv" then the points
        patches_list = []
        for q in range(n_patches):
            no, (du, dv) = take(f"the degrees du dv of patch {q + 1}", 2, int)
            if not (1 <= du <= BPT_MAX_DEGREE and 1 <= dv <= BPT_MAX_DEGREE):
                raise ValueError(
                    f"line {no}: expected degrees du dv from 1 to {BPT_MAX_DEGREE}, got {du} {dv}"
                )
            if patches_list and (dv + 1, du + 1) != patches_list[0].shape[:2]:
                d0 = patches_list[0].shape
                raise ValueError(
                    f"line {no}: patch {q + 1} has degrees {du} {dv}, patch 1 {d0[1] - 1} "
                    f"{d0[0] - 1}: the patches of one file must share their degrees"
                )
            pts = [take(f"a point x y z of patch {q + 1}", 3, float)[1]
                   for _ in range((du + 1) * (dv + 1))]  # fmt: skip
            patches_list.append(np.array(pts).reshape(dv + 1, du + 1, 3))
        patches = np.stack(patches_list)
    if at < len(rows):
        raise ValueError(
            f"line {rows[at][0]}: more data after the last of the {n_patches} patches that "
            "the first line announces"
        )
    return np.ascontiguousarray(patches.transpose(0, 2, 1, 3))


def teapot_patches() -> np.ndarray:
    """The shipped Utah teapot, ``(32, 4, 4, 3)`` (z up, standing on ``z = 0``), read from
    the package data file :data:`TEAPOT_BPT`."""
    return load_bpt(TEAPOT_BPT)
