"""camtool against ArcWelder on the speed issue's contour, both as whole processes.

    python bench/arcwelder.py [tolerance_mm ...]      (default 0.002 0.005 0.01 0.02)

The contour: the tool-centre path of r = 50 + 6 sin(phi) + 2 cos(2 phi) (mm) offset outwards by
5 mm, as a closed polyline of chords 0.05 mm long (6946 points). camtool reads it as a spec's
point list (`machining.contour.points`, compensation none) and fits it within the tolerance
(`camtool gcode --json`: its blocks and its measured deviation from the true path). ArcWelder
(the C++ arc welder, where an `ArcWelder` or `arcwelder` program is on PATH or named by the
ARCWELDER variable) gets the same path as G1 moves with `-r` twice the tolerance (its band's
width), `-y` (these moves extrude nothing, and it welds such travel moves only when told) and `-x=5` (five
decimals out, where its default three would round away a quarter of 0.002 mm), and its output is
measured against the same true path here. Times are each process's CPU seconds, medians of 3; without
ArcWelder only camtool's side is printed. Beside them: the CPU of a process that only imports
what `camtool gcode` must (the floor no Python program with these libraries gets under), and of
the job itself in this process (`api.gcode`: reading the spec, the fit, the program, its
verification) without the start-up.
"""

import json
import math
import os
import re
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from camtool.fitting.path import Arc, Line
from camtool.verify.backplot import deviation

STEP_MM, OFFSET_MM = 0.05, 5.0


def tool_path() -> np.ndarray:
    """The closed tool-centre polyline (not repeating its first point), mm."""
    t = np.linspace(0.0, 2.0 * math.pi, 200001)
    r, dr = 50 + 6 * np.sin(t) + 2 * np.cos(2 * t), 6 * np.cos(t) - 4 * np.sin(2 * t)
    P = np.stack([r * np.cos(t), r * np.sin(t)], -1)
    T = np.stack([dr * np.cos(t) - r * np.sin(t), dr * np.sin(t) + r * np.cos(t)], -1)
    T /= np.linalg.norm(T, axis=1)[:, None]
    Q = P + OFFSET_MM * np.stack([T[:, 1], -T[:, 0]], -1)
    S = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(Q, axis=0), axis=1))])
    s = np.linspace(0.0, S[-1], int(S[-1] / STEP_MM) + 1)[:-1]
    return np.stack([np.interp(s, S, Q[:, 0]), np.interp(s, S, Q[:, 1])], -1)


def cpu_run(cmd: list[str]) -> tuple[float, subprocess.CompletedProcess]:
    """Run a command; its children's CPU seconds (user + system) and its result."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    out = subprocess.run(cmd, capture_output=True, text=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime), out


#: What any `camtool gcode` process imports before it reads a spec: the interpreter's floor.
FLOOR = "import numpy, pydantic, scipy.spatial, scipy.optimize, camtool.spec.model"


def floor_cpu() -> float:
    """CPU seconds of a process that imports FLOOR and does nothing else (median of 3), with
    BLAS on one thread as `camtool` runs it."""
    env = {**os.environ, "OPENBLAS_NUM_THREADS": os.environ.get("OPENBLAS_NUM_THREADS", "1")}
    times = []
    for _ in range(3):
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        subprocess.run([sys.executable, "-c", FLOOR], check=True, env=env)
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        times.append((after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime))
    return statistics.median(times)


def job_cpu(spec: Path) -> float:
    """CPU seconds of `api.gcode` on the spec in this process, its imports done (median of 3):
    the job without the interpreter's start-up."""
    from camtool import api

    api.gcode(spec)
    times = []
    for _ in range(3):
        t = time.process_time()
        api.gcode(spec)
        times.append(time.process_time() - t)
    return statistics.median(times)


def camtool_side(path: np.ndarray, tol: float, folder: Path) -> tuple[int, float, float, float]:
    spec = folder / f"wavy-{tol:g}.yaml"
    lines = "\n".join(f"      - [{x:.5f}, {y:.5f}]" for x, y in path)
    spec.write_text(f"name: wavy tool path\nmachining:\n  dialect: fanuc\n  cutter_diameter_mm: 10\n"
                    f"  tolerance_mm: {tol}\n  compensation: none\n  contour:\n    points:\n{lines}\n")
    times, doc = [], None
    for _ in range(3):
        cpu, out = cpu_run([sys.executable, "-m", "camtool", "gcode", str(spec), "--json"])
        times.append(cpu)
        doc = json.loads(out.stdout)
    assert doc is not None
    return doc["arcs"] + doc["lines"], doc["max_deviation_mm"], statistics.median(times), job_cpu(spec)


def _welded_elements(text: str) -> list:
    """The moves of ArcWelder's output as lines and arcs (G90, XY, I/J from the start)."""
    pos, out = None, []
    for line in text.splitlines():
        words = dict(re.findall(r"([GXYIJ])([-+]?[0-9.]+)", line.split(";")[0].upper()))
        if "G" not in words or int(float(words["G"])) not in (0, 1, 2, 3):
            continue
        end = (float(words.get("X", pos[0] if pos else 0.0)), float(words.get("Y", pos[1] if pos else 0.0)))
        g = int(float(words["G"]))
        if pos is not None and g == 1:
            out.append(Line(pos, end))
        elif pos is not None and g in (2, 3):
            centre = (pos[0] + float(words.get("I", 0.0)), pos[1] + float(words.get("J", 0.0)))
            out.append(Arc(pos, end, centre, g == 3))
        pos = end
    return out


def arcwelder_side(exe: str, path: np.ndarray, tol: float, folder: Path) -> tuple[int, float, float]:
    src, dst = folder / "in.gcode", folder / "out.gcode"
    closed = np.vstack([path, path[:1]])
    src.write_text("G90\nG0 X%.5f Y%.5f\n" % tuple(closed[0]) + "".join(f"G1 X{x:.5f} Y{y:.5f} F1000\n"
                                                                        for x, y in closed[1:]))
    times = []
    for _ in range(3):
        cpu, out = cpu_run([exe, str(src), str(dst), f"-r={2.0 * tol}", "-y", "-x=5", "-p=NONE"])
        times.append(cpu)
    elements = _welded_elements(dst.read_text())
    dev = deviation(elements, path, max(tol / 4, 1e-4))
    return len(elements), dev, statistics.median(times)


def main() -> None:
    tolerances = [float(a) for a in sys.argv[1:]] or [0.002, 0.005, 0.01, 0.02]
    path = tool_path()
    exe = os.environ.get("ARCWELDER") or shutil.which("ArcWelder") or shutil.which("arcwelder")
    print(f"tool path of {len(path)} points at {STEP_MM} mm; ArcWelder: {exe or 'not installed, camtool alone'}")
    print(f"a process that imports numpy, pydantic, scipy.spatial, scipy.optimize and the spec model: "
          f"{floor_cpu():.2f} CPU s")
    print(f"{'tolerance':>10} | camtool: blocks / deviation / CPU s / job in-process s"
          + (" | ArcWelder: moves / deviation / CPU s | time ratios: process, job" if exe else ""))
    with tempfile.TemporaryDirectory() as tmp:
        for tol in tolerances:
            n, dev, cpu, job = camtool_side(path, tol, Path(tmp))
            row = f"{tol:>10g} | {n:4d} / {dev:.5f} / {cpu:.2f} / {job:.2f}"
            if exe:
                m, d2, c2 = arcwelder_side(exe, path, tol, Path(tmp))
                row += f" | {m:4d} / {d2:.5f} / {c2:.3f} | {cpu / c2:5.1f}x {job / c2:5.1f}x"
            print(row)


if __name__ == "__main__":
    main()
