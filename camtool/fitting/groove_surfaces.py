"""A right-angle cam's grooves as B-spline surfaces (book 3.3.4, 3.3.6): the faces a CAD kernel
builds the cam's solid from (drawing.step).

Each thread's groove is a tube (geometry.barrel_body, geometry.roller_gear_body): per index,
four faces over (T, across) fitted through the exact section (`GrooveModel.section`) at the same
instants T, so that they share their edges: the bottom, the pressing flank R8 (Eq 3-21 over
(T, l3), Eq 3-33 over (T, r2)), the top and the releasing flank. In the dwell that follows, the roller stands still on the turret while the cam
turns, so the groove there is the index's last section turned about the cam axis: a surface of
revolution, exact, that the kernel makes from the index faces' last edges. The flanks are fitted
within a tolerance checked against the exact flank between every pair of samples (where an
interpolant strays most), the instants T doubled until they are.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..geometry.indexing import PRESSING, RELEASING
from ..geometry.solid_mesh import GrooveModel, chord_steps
from .bspline_surface import BSplineSurface, interpolate_surface

#: The flanks are fitted within the solid's tolerance (cam.mesh_tolerance_mm) over this.
FLANK_FIT_SHARE = 10
#: Instants T of an index the first fit tries, and the most it may take.
FIRST_SAMPLES, MOST_SAMPLES = 32, 1024


@dataclass(frozen=True)
class IndexFaces:
    """One groove's index: the bottom, pressing flank, top and releasing flank over T in [0, 1]
    (u = T; v = the rim angle, along, the rim angle, -along: `Section.parameters`)."""

    Gn: int
    faces: tuple[BSplineSurface, BSplineSurface, BSplineSurface, BSplineSurface]
    flank_deviation_m: float  # the largest distance between a fitted flank and the exact one


@dataclass(frozen=True)
class GrooveSurfaces:
    """Every thread's chain of indexes (`GrooveModel.chains`), each followed by its dwell
    of `dwell_angle_rad` about the cam axis (x)."""

    chains: list[list[IndexFaces]]
    dwell_angle_rad: float
    tolerance_m: float

    @property
    def flank_deviation_m(self) -> float:
        return max(f.flank_deviation_m for chain in self.chains for f in chain)


def index_faces(m: GrooveModel, Gn: int, tolerance_m: float, rim_steps: int) -> IndexFaces:
    """Groove Gn's four index faces, with the flanks within `tolerance_m` of the exact ones where
    they lie on the cam (beyond it the boolean takes them away)."""
    tau_0 = m.start_angle(Gn)
    n, k = FIRST_SAMPLES, m.flank_samples
    while True:
        T = np.linspace(0.0, 1.0, n + 1)
        sec = m.section(T, tau_0, rim_steps, k)
        faces = tuple(interpolate_surface(run, T, v) for run, v in zip(sec.runs, sec.parameters))
        # between every two samples in T and across the flank, the fitted flank against the exact one
        Tm, am = (T[:-1] + T[1:])[:, None] / 2.0, (sec.along[:-1] + sec.along[1:])[None, :] / 2.0
        deviation = 0.0
        for face, v, flank in ((faces[1], am, PRESSING), (faces[3], -am, RELEASING)):
            exact = m.flank_points(Tm, am, tau_0, flank)
            off = np.linalg.norm(face(Tm, v) - exact, axis=-1)
            deviation = max(deviation, float(np.max(off, where=m.on_cam(exact), initial=0.0)))
        if deviation <= tolerance_m:
            return IndexFaces(Gn=Gn, faces=faces, flank_deviation_m=deviation)  # type: ignore[arg-type]
        if 2 * n > MOST_SAMPLES:
            raise ValueError(f"the flanks of groove {Gn} cannot be fitted within {tolerance_m * 1000:g} mm by "
                             f"{MOST_SAMPLES} B-spline spans (off by {deviation * 1000:.3g} mm): the flank folds over")
        n, k = 2 * n, 2 * k - 1


def groove_surfaces(m: GrooveModel, tolerance_m: float) -> GrooveSurfaces:
    """The groove of every thread as B-spline index faces, the flanks within `tolerance_m`."""
    rim_steps = chord_steps(m.roller_radius_m, np.pi, tolerance_m)
    chains = [[index_faces(m, Gn, tolerance_m, rim_steps) for Gn in chain] for chain in m.chains]
    return GrooveSurfaces(chains=chains, dwell_angle_rad=2.0 * np.pi - m.index_angle_rad, tolerance_m=tolerance_m)
