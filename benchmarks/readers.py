"""The mesh readers' passes of sweep 17, each against the way it was done before, in one run.

    python benchmarks/readers.py [--repeat 3] [--quads 500000] [--depth 800]

Printed for each, best of REPEAT, seconds and old / new:

* ``negative``: an OBJ of QUADS quads with negative (relative) indices, its indices made
  absolute by the jitted pass (:func:`raytrace.geometry.obj_scan.absolute_indices`)
  against the line-by-line rewrite in Python it replaced (kept below, as the tests keep
  it for their oracle); the two texts must be the same bytes;
* ``ply``: a binary PLY of FACES triangles (an icosphere), the check that its face
  records all have the first's vertex count, by one numpy record view
  (:func:`raytrace.geometry.ply_faces.binary_faces_uniform`) against walking them
  (:func:`raytrace.geometry.ply_faces.face_lists`);
* ``gltf``: the world matrix of a mesh under DEPTH nested nodes, multiplied along the
  path (:func:`raytrace.geometry.shapes` reads glTF so) against trimesh's
  ``SceneGraph.get`` (numpy's ``multi_dot``, whose order search is ~n^3);
* ``sphere``: a UV sphere of 1024 segments' faces as arrays
  (:func:`raytrace.geometry.shapes.uv_sphere`) against the loop it replaced (kept below).
"""

from __future__ import annotations

import argparse
import io
import json
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))


def _best(f, repeat):
    best = float("inf")
    for _ in range(repeat):
        t = time.perf_counter()
        out = f()
        best = min(best, time.perf_counter() - t)
    return best, out


def _line_rule(text: bytes) -> bytes:
    """The Python rewrite of negative OBJ indices that the jitted pass replaced."""
    out, n = [], {b"v": 0, b"vt": 0, b"vn": 0}
    for ln in text.split(b"\n"):
        word = ln[: ln.find(b" ")] if b" " in ln else b""
        if word in n:
            n[word] += 1
        elif word == b"f" and b"-" in ln:
            toks = []
            for tok in ln[2:].split():
                parts = tok.split(b"/")
                for k, what in zip(range(len(parts)), (b"v", b"vt", b"vn")):
                    if parts[k].startswith(b"-") and parts[k][1:].isdigit():
                        parts[k] = str(n[what] + 1 + int(parts[k])).encode()
                toks.append(b"/".join(parts))
            ln = b"f " + b" ".join(toks)
        out.append(ln)
    return b"\n".join(out)


def _loop_sphere(n_lon: int, n_lat: int) -> np.ndarray:
    """The faces of a UV sphere as the loop before the arrays made them."""
    idx = lambda i, j: 1 + i * n_lon + (j % n_lon)  # noqa: E731
    south = 1 + (n_lat - 1) * n_lon
    f = []
    for j in range(n_lon):
        f.append((0, idx(0, j), idx(0, j + 1)))
        for i in range(n_lat - 2):
            a, b, c, d = idx(i, j), idx(i + 1, j), idx(i + 1, j + 1), idx(i, j + 1)
            f.append((a, b, c))
            f.append((a, c, d))
        f.append((idx(n_lat - 2, j), south, idx(n_lat - 2, j + 1)))
    return np.asarray(f, np.int64)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--quads", type=int, default=500_000)
    ap.add_argument("--depth", type=int, default=800)
    a = ap.parse_args()
    import base64

    import trimesh

    import raytrace  # noqa: F401  (numba's cache loads as in a render)
    from raytrace.geometry import shapes
    from raytrace.geometry.obj_scan import absolute_indices
    from raytrace.geometry.ply_faces import binary_faces_uniform, face_lists

    rows = []
    side = int(np.ceil(np.sqrt(a.quads + 1)))
    v = "".join(f"v {i % side} {i // side} 0\n" for i in range((side + 1) * (side + 1)))
    f = "f -4 -3 -2 -1\n" * a.quads
    text = ("\n" + v + f).encode()
    absolute_indices(text[:1000])  # (its kernel loaded)
    old, want = _best(lambda: _line_rule(text), a.repeat)
    new, (got, _) = _best(lambda: absolute_indices(text), a.repeat)
    assert got == want, "the two rewrites differ"
    rows.append(("negative", f"{a.quads:,} quads", old, new))

    ico = trimesh.creation.icosphere(subdivisions=8)
    buf = io.BytesIO()
    ico.export(buf, file_type="ply")
    data = buf.getvalue()
    face_lists(data)  # (its kernel loaded)
    old, _ = _best(lambda: face_lists(data), a.repeat)
    new, same = _best(lambda: binary_faces_uniform(data), a.repeat)
    assert same is True
    rows.append(("ply", f"{len(ico.faces):,} faces", old, new))

    chain = [{"children": [k + 1], "translation": [0.01, 0, 0]} for k in range(a.depth)]
    doc = {"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
           "nodes": [*chain, {"mesh": 0}]}  # fmt: skip
    verts = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], "<f4").tobytes()
    uri = "data:application/octet-stream;base64," + base64.b64encode(verts).decode()
    doc["buffers"] = [{"byteLength": len(verts), "uri": uri}]
    doc["bufferViews"] = [{"buffer": 0, "byteLength": len(verts)}]
    doc["accessors"] = [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                         "min": [0, 0, 0], "max": [1, 1, 0]}]  # fmt: skip
    doc["meshes"] = [{"primitives": [{"attributes": {"POSITION": 0}}]}]
    scene = trimesh.load(io.BytesIO(json.dumps(doc).encode()), file_type="gltf")
    node = next(iter(scene.graph.nodes_geometry))

    def trimesh_get():
        scene.graph._cache.clear()
        return scene.graph.get(node)[0]

    old, m0 = _best(trimesh_get, 1)
    new, m1 = _best(lambda: shapes.world_matrix(scene.graph, node), a.repeat)
    assert np.allclose(m0, m1)
    rows.append(("gltf", f"{a.depth} nested nodes", old, new))

    old, f0 = _best(lambda: _loop_sphere(1024, 512), a.repeat)
    new, (_, f1, _) = _best(lambda: shapes.uv_sphere((0, 0, 0), 1.0, 1024, 512), a.repeat)
    assert np.array_equal(f0, f1)
    rows.append(("sphere", "1024 segments", old, new))

    print(f"{'pass':10} {'input':20} {'old s':>9} {'new s':>9} {'old / new':>10}")
    for name, what, old, new in rows:
        print(f"{name:10} {what:20} {old:9.4f} {new:9.4f} {old / new:10.1f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
