"""The pictures of docs/barrel.md, made from specs/barrel-6stop.yaml:

    python tools/barrel_pictures.py

docs/img/barrel-6stop-pressure.png (camtool profile --plot), docs/img/barrel-6stop-developed.png
(the --dxf drawing, rendered by ezdxf) and docs/img/barrel-6stop-solid.png (the --stl solid, shaded).
"""

from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
IMG = ROOT / "docs" / "img"


def main() -> None:
    import io

    import ezdxf
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from ezdxf.addons.drawing import matplotlib as dxf_draw
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    from camtool import api

    r = api.profile(ROOT / "specs" / "barrel-6stop.yaml")
    IMG.mkdir(exist_ok=True)
    (IMG / "barrel-6stop-pressure.png").write_bytes(r.figure("png"))
    doc = ezdxf.read(io.StringIO(r.dxf.decode("utf-8")))
    dxf_draw.qsave(doc.modelspace(), str(IMG / "barrel-6stop-developed.png"), bg="#FFFFFF", dpi=60)
    V, F = r.body.vertices * 1000.0, r.body.faces
    tri = V[F]
    n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    light = np.array([0.3, -0.5, 0.8]) / np.linalg.norm([0.3, -0.5, 0.8])
    fig = plt.figure(figsize=(7, 5))
    ax = fig.add_subplot(111, projection="3d")
    ax.add_collection3d(Poly3DCollection(tri, facecolors=plt.cm.gray(0.2 + 0.8 * np.clip(n @ light, 0, 1)),
                                         edgecolor="none"))
    for set_lim in (ax.set_xlim, ax.set_ylim, ax.set_zlim):
        set_lim(-95, 95)
    ax.set_box_aspect((1, 1, 1))
    ax.view_init(35, -60)
    ax.set_title("specs/barrel-6stop.yaml: the solid (mm)")
    fig.savefig(IMG / "barrel-6stop-solid.png", dpi=60)


if __name__ == "__main__":
    main()
