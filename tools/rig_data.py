"""Write the synthetic test-rig file bundled for `camtool analyze` (specs/rig/parallel-4stop-rig.csv).

    python tools/rig_data.py [OUT.csv]

The indexer is specs/parallel-4stop.yaml: 4 stops, an index over 180 deg of the cam, the modified
sine law. The rig (book chapter 9) turns the input 12 times (3 output turns) and reads both angles
every 0.5 deg of the input, the input zero 30 deg before an index starts. The output column is in
degrees, minutes and seconds as the rig displays them, the input in decimal degrees.

Injected errors, in arc-seconds on the output:
- station errors +6, -4, +2, -5 for stations 0..3 (a periodic systematic error, repeated every
  output turn): Abbe's criterion finds it;
- a drift of +0.5 per index (6 over the run, a warming rig): Malikov's criterion finds it;
- during each index, an error of 40 sin(2 pi T) (a lag of the law's shape);
- random noise, normal with sigma 1.5, seed 2026;
- one gross error: +45 on line 1212 (a dwell row of station 2, after the second index), which
  Grubbs' criterion rejects.
"""

import math
import sys

import numpy as np

from camtool.motion.laws import get_law

STATION_ERRORS_ARCSEC = (6.0, -4.0, 2.0, -5.0)
DRIFT_ARCSEC_PER_INDEX = 0.5
INDEX_LAG_ARCSEC = 40.0
NOISE_ARCSEC = 1.5
OUTLIER_LINE, OUTLIER_ARCSEC = 1212, 45.0
PHASE_DEG = 30.0  # the input angle where the first index starts
STEP_DEG = 0.5
TURNS = 12
STOPS, INDEX_ANGLE_DEG = 4, 180.0


def dms(deg: float) -> str:
    sign = "-" if deg < 0 else ""
    a = abs(deg)
    d = int(a)
    m = int((a - d) * 60.0)
    s = (a - d - m / 60.0) * 3600.0
    if s >= 59.995:
        s, m = 0.0, m + 1
    if m >= 60:
        m, d = 0, d + 1
    return f"{sign}{d}°{m:02d}'{s:05.2f}\""


def rows() -> list[tuple[float, float]]:
    law = get_law("modified_sine")
    rng = np.random.default_rng(2026)
    inp = np.arange(0.0, 360.0 * TURNS, STEP_DEG)
    u = inp - PHASE_DEG
    k = np.floor(u / 360.0)
    phi = u - 360.0 * k
    T = np.clip(phi / INDEX_ANGLE_DEG, 0.0, 1.0)
    tau = 360.0 / STOPS
    out = tau * (k + law(T).S)  # the rig's zero on station 0, the dwell before the first index
    station = np.mod(np.rint(out / tau).astype(int), STOPS)
    index = k + 1  # indexes done
    err = (np.array(STATION_ERRORS_ARCSEC)[station] + DRIFT_ARCSEC_PER_INDEX * index
           + np.where(phi < INDEX_ANGLE_DEG, INDEX_LAG_ARCSEC * np.sin(2.0 * math.pi * T), 0.0)
           + rng.normal(0.0, NOISE_ARCSEC, len(inp)))
    err[OUTLIER_LINE - 3] += OUTLIER_ARCSEC  # data starts on line 3 (a comment, then the header)
    return list(zip(inp, out + err / 3600.0))


def main(path: str = "specs/rig/parallel-4stop-rig.csv") -> None:
    lines = ["# synthetic rig data for specs/parallel-4stop.yaml; made by tools/rig_data.py (its docstring lists the "
             "injected errors)", "input_deg,output_deg"]
    lines += [f"{i:.1f},{dms(o)}" for i, o in rows()]
    with open(path, "w", encoding="utf-8") as fh:
        fh.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main(*sys.argv[1:])
