"""The pictures of docs/barrel.md, docs/roller-gear.md and the README, made by camtool from the
bundled specs:

    python tools/pictures.py

From specs/barrel-6stop.yaml: docs/img/barrel-6stop-pressure.png (camtool profile --plot),
docs/img/barrel-6stop-developed.png (the --dxf drawing, rendered by ezdxf) and
docs/img/barrel-6stop-solid.png (the --stl solid, shaded). From specs/roller-gear-8stop.yaml:
docs/img/roller-gear-8stop-ribs.png (--plot) and docs/img/roller-gear-8stop-solid.png, the cam's
own mesh (--stl) with the turret's rollers where they stand at theta = 0, rendered off screen by
VTK (which camtool[cad] brings).
"""

from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
IMG = ROOT / "docs" / "img"
IMG.mkdir(exist_ok=True)


def barrel() -> None:
    import io

    import ezdxf
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from ezdxf.addons.drawing import matplotlib as dxf_draw
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    from camtool import api

    r = api.profile(ROOT / "specs" / "barrel-6stop.yaml")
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


def roller_gear() -> None:
    import math

    import vtk
    from vtk.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray

    from camtool import api

    r = api.profile(ROOT / "specs" / "roller-gear-8stop.yaml")
    (IMG / "roller-gear-8stop-ribs.png").write_bytes(r.figure("png"))
    g = r.design.geometry
    V, F = r.body.vertices * 1000.0, r.body.faces
    points = vtk.vtkPoints()
    points.SetData(numpy_to_vtk(np.ascontiguousarray(V), deep=True))
    cells = vtk.vtkCellArray()
    cells.SetData(numpy_to_vtkIdTypeArray(np.arange(0, 3 * len(F) + 1, 3, dtype=np.int64), deep=True),
                  numpy_to_vtkIdTypeArray(np.ascontiguousarray(F, dtype=np.int64).ravel(), deep=True))
    mesh = vtk.vtkPolyData()
    mesh.SetPoints(points)
    mesh.SetPolys(cells)
    normals = vtk.vtkPolyDataNormals()
    normals.SetInputData(mesh)
    normals.SetFeatureAngle(30.0)
    renderer = vtk.vtkRenderer()
    renderer.SetBackground(1.0, 1.0, 1.0)

    def actor(source, colour) -> None:
        mapper = vtk.vtkPolyDataMapper()
        mapper.SetInputConnection(source.GetOutputPort())
        a = vtk.vtkActor()
        a.SetMapper(mapper)
        a.GetProperty().SetColor(*colour)
        a.GetProperty().SetSpecular(0.3)
        renderer.AddActor(a)
        return a

    actor(normals, (0.72, 0.74, 0.78))
    lo, hi = g.roller_span_m
    for Gn in range(-1, 6):  # the rollers about the cam at theta = 0 (Eq 3-32)
        tau = float(g.start_angle(Gn))
        if math.cos(tau) < 0.3:
            continue
        roller = vtk.vtkCylinderSource()
        roller.SetRadius(g.roller_radius_m * 1000.0)
        roller.SetHeight((hi - lo) * 1000.0)
        roller.SetResolution(48)
        a = actor(roller, (0.85, 0.45, 0.15))
        mid = (lo + hi) / 2.0 * 1000.0  # the cylinder stands on y; turn it onto the roller axis u2
        a.SetPosition(-mid * math.sin(tau), mid * math.cos(tau) - g.center_distance_m * 1000.0, 0.0)
        a.SetOrientation(0.0, 0.0, math.degrees(tau))
    camera = renderer.GetActiveCamera()
    camera.SetFocalPoint(0.0, -45.0, 0.0)
    camera.SetPosition(110.0, -430.0, 150.0)
    camera.SetViewUp(0.0, 0.0, 1.0)
    renderer.ResetCameraClippingRange()
    window = vtk.vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.AddRenderer(renderer)
    window.SetSize(720, 540)
    window.Render()
    grab = vtk.vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.Update()
    writer = vtk.vtkPNGWriter()
    writer.SetFileName(str(IMG / "roller-gear-8stop-solid.png"))
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()


if __name__ == "__main__":
    barrel()
    roller_gear()
