"""Regenerate the meshes the demo scenes use (committed beside this script).

    python scenes/meshes/make_meshes.py

Generated rather than downloaded: the machines that build this project reach no network
but the package registries.
"""

from pathlib import Path

import numpy as np
import trimesh

HERE = Path(__file__).resolve().parent


def torus(major=1.0, minor=0.4, n_major=48, n_minor=24) -> trimesh.Trimesh:
    """A torus around the y axis, as an indexed mesh with shared vertices."""
    u = np.linspace(0, 2 * np.pi, n_major, endpoint=False)
    v = np.linspace(0, 2 * np.pi, n_minor, endpoint=False)
    uu, vv = np.meshgrid(u, v, indexing="ij")
    x = (major + minor * np.cos(vv)) * np.cos(uu)
    z = (major + minor * np.cos(vv)) * np.sin(uu)
    y = minor * np.sin(vv)
    verts = np.stack([x, y, z], axis=-1).reshape(-1, 3)
    faces = []
    for i in range(n_major):
        for j in range(n_minor):
            a = i * n_minor + j
            b = ((i + 1) % n_major) * n_minor + j
            c = ((i + 1) % n_major) * n_minor + (j + 1) % n_minor
            d = i * n_minor + (j + 1) % n_minor
            faces += [[a, d, c], [a, c, b]]
    mesh = trimesh.Trimesh(verts, np.array(faces), process=False)
    if mesh.volume < 0:
        mesh.invert()
    return mesh


if __name__ == "__main__":
    torus().export(HERE / "torus.ply", encoding="binary")
    trimesh.creation.icosphere(subdivisions=2).export(HERE / "icosphere.obj")
    print("wrote", HERE / "torus.ply", HERE / "icosphere.obj")
