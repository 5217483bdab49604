"""STL files of solids (binary, millimetres), written with trimesh."""

from __future__ import annotations

import numpy as np


def stl_bytes(vertices_m: np.ndarray, faces: np.ndarray, name: str = "camtool") -> bytes:
    """A triangle mesh [m; a closed one with outward normals, or surfaces wound as their normals
    face] as the bytes of a binary STL file in mm (STL has no unit; CAD reads it in mm by
    convention)."""
    import trimesh

    mesh = trimesh.Trimesh(vertices=np.asarray(vertices_m, dtype=float) * 1000.0, faces=np.asarray(faces),
                           process=False)
    mesh.metadata["name"] = name
    data = mesh.export(file_type="stl")
    assert isinstance(data, bytes)  # trimesh writes binary STL as bytes
    return data
