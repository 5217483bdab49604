"""Barrel groove programs measured against the exact flanks (verify.barrel_cut): the time of one
program's measurement, against the issue's bound of 2 s.

    python bench/barrel_flanks.py

For the book's X-A program (specs/book-11.1-barrel-cam.yaml) and the exact X-Y-A program of
specs/barrel-6stop-groove.yaml it times `measure` and its two parts: the flank points (both
flanks of the main groove, those the other rollers' sweeps take away left out: every roller
carried through the turn) and the least distance from each to the cutter's axes along the
program. The baseline, in the same process, is the whole gcode job (making, writing and reading
back the program, with rs274 where it is installed). Medians of 3 runs.
"""

import time
from pathlib import Path

import numpy as np
from timing import median_time

from camtool import api
from camtool.geometry.barrel_design import barrel_geometry
from camtool.spec.load import load_spec
from camtool.verify import barrel_cut as bc

SPECS = Path(__file__).resolve().parent.parent / "specs"


def _every_pose(points: np.ndarray, Q: np.ndarray, d: np.ndarray) -> np.ndarray:
    out = np.empty(len(points))
    for i in range(0, len(points), bc.CHUNK):
        w = points[i:i + bc.CHUNK, None, :] - Q[None]
        along = np.einsum("pkj,kj->pk", w, d)
        out[i:i + bc.CHUNK] = np.sqrt(np.maximum((np.einsum("pkj,pkj->pk", w, w) - along**2).min(axis=1), 0.0))
    return out


def main() -> None:
    for name, exact in (("book-11.1-barrel-cam.yaml", False), ("barrel-6stop-groove.yaml", True)):
        spec = load_spec(SPECS / name)
        g = barrel_geometry(spec.cam)
        job = median_time(lambda: api.gcode(SPECS / name), 3)
        r = api.gcode(SPECS / name)
        rows = r.job.exact if exact else r.job.table.rows
        cam = [x for x in rows if x["section"] == "cam"]
        frame = bc.program_frame(g, 2, cam, "a_deg" if exact else "table_deg", radial=not exact)
        path = np.array([(x["x_mm"], x["y_axis_mm"] if exact else 0.0, x["a_deg"] if exact else x["table_deg"])
                         for x in rows])
        R_f = spec.machining.cutter_diameter_mm / 2.0
        whole = median_time(lambda: bc.measure(g, 2, frame, path, R_f), 3)
        targets = median_time(lambda: bc.flank_targets(g, 2), 3)
        poses = bc.densify(path, g.outer_radius_m * 1000.0)
        Q, d = frame.poses(poses[:, 0], poses[:, 1], poses[:, 2])
        P, _ = bc.flank_targets(g, 2)
        cut = median_time(lambda: bc.least_distances(P, Q, d), 3)
        Qr, dr = bc.roller_axes(g)
        within = median_time(lambda: bc.least_distances(P, Qr, dr), 3)
        every = median_time(lambda: _every_pose(P, Qr, dr), 3)
        assert np.allclose(bc.least_distances(P, Qr, dr), _every_pose(P, Qr, dr), atol=1e-12)
        print(f"{name} ({'X-Y-A' if exact else 'X-A'}): measure {whole:.2f} s (bound 2 s; {whole / job:.0%} of the "
              f"whole job's {job:.2f} s): the flank points {targets:.2f} s, {len(P)} points against {len(Q)} poses "
              f"{cut:.2f} s")
        print(f"  the flank points against the rollers' {len(Qr)} axes: within the reach {within:.2f} s, every pose "
              f"{every:.2f} s: {every / within:.1f}x")


if __name__ == "__main__":
    t = time.perf_counter()
    main()
    print(f"total {time.perf_counter() - t:.1f} s")
