"""`camtool sweep`: one job of a spec over a grid of values of its keys, each point a library call
on the spec with those values set, in local processes or on a Dask cluster.

A point is feasible when its spec is valid, its job passes its required checks, every `--where`
condition holds and the objective is a number; otherwise its reason says why. Points are
evaluated by one pure function of the spec's data and the point's values, so the results are the
same wherever they run, and come back in the grid's order."""

from __future__ import annotations

import copy
import itertools
import math
import operator
import os
import re
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ..errors import BadInput, CheckFailed
from ..jsondoc import flatten

#: The most points a sweep evaluates (each is a whole job).
MAX_POINTS = 10_000
JOBS = ("size", "life", "profile", "gcode", "servo")
_OPS = {"<=": operator.le, ">=": operator.ge, "==": operator.eq, "!=": operator.ne, "<": operator.lt, ">": operator.gt}


@dataclass(frozen=True)
class Axis:
    """One varied key (a dotted path into the spec, `[k]` or `.k` for a list's item) and its values."""

    key: str
    values: tuple[Any, ...]


def _scalar(text: str) -> Any:
    """A value as YAML would read it: a number, true/false, null, or the text."""
    t = text.strip()
    if t.lower() in ("true", "false"):
        return t.lower() == "true"
    if t.lower() in ("null", "none", "~"):
        return None
    try:
        return int(t)
    except ValueError:
        pass
    try:
        return float(t)
    except ValueError:
        return t


def parse_vary(text: str) -> Axis:
    """`KEY=START:STOP:N` (N evenly spaced values, START and STOP included) or `KEY=A,B,...`."""
    key, sep, values = text.partition("=")
    key = key.strip()
    if not sep or not key or not values.strip():
        raise BadInput(f"--vary {text!r}: write KEY=START:STOP:N or KEY=A,B,... (e.g. cam.index_angle_deg=150:240:10)")
    _path(key)
    if ":" in values:
        parts = values.split(":")
        try:
            start, stop, n = float(parts[0]), float(parts[1]), int(parts[2]) if len(parts) == 3 else -1
        except (ValueError, IndexError):
            n = -1
        if len(parts) != 3 or n < 1 or not (math.isfinite(start) and math.isfinite(stop)):
            raise BadInput(f"--vary {text!r}: START:STOP:N takes two finite numbers and a whole count N >= 1")
        if n > MAX_POINTS:
            raise BadInput(f"--vary {key}: {n} values; a sweep evaluates at most {MAX_POINTS} points")
        step = (stop - start) / (n - 1) if n > 1 else 0.0
        grid = [float(f"{start + k * step:.12g}") for k in range(n)]  # the values as one would type them
        whole = all(float(p).is_integer() for p in parts[:2]) and (n == 1 or float(step).is_integer())
        return Axis(key, tuple(int(round(v)) if whole else v for v in grid))
    items = [_scalar(v) for v in values.split(",")]
    if any(v == "" for v in items):
        raise BadInput(f"--vary {text!r}: an empty value in the list")
    return Axis(key, tuple(items))


@dataclass(frozen=True)
class Condition:
    """`KEY OP VALUE` on a point's reported JSON keys (OP one of <= >= == != < >)."""

    key: str
    op: str
    value: Any

    def check(self, figures: dict[str, Any]) -> str | None:
        """None when it holds, else why not."""
        if self.key not in figures:
            return f"{self.key} is not reported"
        got = figures[self.key]
        try:
            ok = _OPS[self.op](got, self.value)
        except TypeError:
            ok = False
        shown = f"{got:.6g}" if isinstance(got, float) else got
        return None if ok else f"{self.key} = {shown} fails {self.key} {self.op} {self.value}"


def parse_where(text: str) -> Condition:
    m = re.fullmatch(r"\s*([A-Za-z_][\w.\[\]]*)\s*(<=|>=|==|!=|<|>)\s*(\S.*?)\s*", text)
    if not m:
        raise BadInput(f"--where {text!r}: write KEY OP VALUE with OP one of <= >= == != < > "
                       "(e.g. max_pressure_angle_deg<=45, undercut==false)")
    return Condition(m.group(1), m.group(2), _scalar(m.group(3)))


def _path(key: str) -> list[str | int]:
    """The steps of a dotted key: names, and list indices written [k] or .k."""
    steps: list[str | int] = []
    for part in key.split("."):
        if part.isdigit():
            steps.append(int(part))
            continue
        m = re.fullmatch(r"([A-Za-z_]\w*)((?:\[\d+\])*)", part)
        if not m:
            raise BadInput(f"--vary {key}: not a spec key path (e.g. cam.roller_pitch_radius_mm, load.bodies[0].mass_kg)")
        steps.append(m.group(1))
        steps.extend(int(i) for i in re.findall(r"\d+", m.group(2)))
    return steps


def set_key(data: dict[str, Any], key: str, value: Any) -> None:
    """Set the dotted `key` of the spec's data to `value`, making the mappings on the way."""
    steps = _path(key)
    node: Any = data
    for step, nxt in zip(steps[:-1], steps[1:]):
        if isinstance(step, int):
            if not isinstance(node, list) or step >= len(node):
                raise BadInput(f"--vary {key}: the spec has no item {step} there")
            node = node[step]
            continue
        if not isinstance(node, dict):
            raise BadInput(f"--vary {key}: {step} is inside a value, not a section")
        if node.get(step) is None:
            if isinstance(nxt, int):
                raise BadInput(f"--vary {key}: the spec has no list {step}")
            node[step] = {}
        node = node[step]
    last = steps[-1]
    if isinstance(last, int):
        if not isinstance(node, list) or last >= len(node):
            raise BadInput(f"--vary {key}: the spec has no item {last} there")
    elif not isinstance(node, dict):
        raise BadInput(f"--vary {key}: {last} is inside a value, not a section")
    node[last] = value


def evaluate(data: dict[str, Any], base_dir: str, job: str, point: dict[str, Any]) -> dict[str, Any]:
    """One point: the job on the spec's data with the point's values set. Returns the reported
    keys (`figures`), the job's failures, and the error that stopped it (bad input, no program)."""
    from .gcode import gcode
    from .jobs import life, profile, size
    from .servo import servo

    spec = copy.deepcopy(data)
    try:
        for key, value in point.items():
            set_key(spec, key, value)
        if job == "profile":  # the design's checks and simulation; no solid for a barrel or roller-gear cam
            result: Any = profile(spec, base_dir=base_dir, solid=False)
        elif job == "gcode":
            result = gcode(spec, base_dir=base_dir)
        elif job == "servo":
            result = servo(spec, base_dir=base_dir)
        else:
            result = (size if job == "size" else life)(spec, base_dir=base_dir)
    except (BadInput, CheckFailed) as exc:
        return {"figures": {}, "failures": [], "error": str(exc)}
    except Exception as exc:  # a bug at this point: its reason, and the sweep goes on
        return {"figures": {}, "failures": [], "error": f"internal error: {exc.__class__.__name__}: {exc}"}
    return {"figures": flatten(result.to_dict()), "failures": list(result.failures), "error": None}


@dataclass
class Point:
    values: dict[str, Any]  # the varied keys' values
    feasible: bool
    reason: str  # why not (empty when feasible)
    objective: float | None
    figures: dict[str, Any] = field(default_factory=dict)


@dataclass
class SweepResult:
    axes: list[Axis]
    job: str
    objective: str | None
    maximize: bool
    points: list[Point]  # in the grid's order (the last axis fastest)
    ran_on: str  # "local processes (N)", "Dask LocalCluster (N workers)" or the scheduler's address

    def ranked(self) -> list[Point]:
        """Feasible points best first, then the infeasible ones in the grid's order."""
        good = [p for p in self.points if p.feasible]
        if self.objective is not None:
            sign = -1.0 if self.maximize else 1.0  # a feasible point has its objective
            good.sort(key=lambda p: sign * (p.objective if p.objective is not None else math.inf))
        return good + [p for p in self.points if not p.feasible]

    def figure(self, fmt: str = "png") -> bytes:
        """The feasibility map over the two varied keys, coloured by the objective (needs
        matplotlib); BadInput unless exactly two keys vary, both numeric."""
        from ..plots.sweep import feasibility_map

        if len(self.axes) != 2:
            raise BadInput(f"--plot: the map is over two varied keys; this sweep varies {len(self.axes)}")
        for a in self.axes:
            if not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in a.values):
                raise BadInput(f"--plot: {a.key} takes values that are not numbers; the map needs two numeric keys")
        kx, ky = (a.key for a in self.axes)
        label = None if self.objective is None else f"{self.objective} ({'max' if self.maximize else 'min'})"
        return feasibility_map([p.values[kx] for p in self.points], [p.values[ky] for p in self.points],
                               [p.objective for p in self.points], [p.feasible for p in self.points], kx, ky,
                               label, fmt)

    def columns(self) -> list[str]:
        """The reported keys of the points, in first-seen order."""
        return list(dict.fromkeys(k for p in self.points for k in p.figures))


def _verdict(raw: dict[str, Any], objective: str | None, where: Sequence[Condition]) -> tuple[bool, str, float | None]:
    if raw["error"]:
        return False, raw["error"], None
    if raw["failures"]:
        return False, "; ".join(raw["failures"]), None
    reasons = [r for r in (c.check(raw["figures"]) for c in where) if r]
    value = None
    if objective is not None:
        got = raw["figures"].get(objective)
        if isinstance(got, (int, float)) and not isinstance(got, bool) and math.isfinite(got):
            value = float(got)
        else:
            reasons.append(f"objective {objective} is {'not reported' if objective not in raw['figures'] else got}")
    return not reasons, "; ".join(reasons), value


#: A sweep point's task: (the spec's data, its folder, the job, the point's values), `evaluate`'s arguments.
_Task = tuple[dict[str, Any], str, str, dict[str, Any]]


def _run_local(tasks: list[_Task], workers: int) -> list[dict[str, Any]]:
    from concurrent.futures import ProcessPoolExecutor

    from .batch import worker_context

    if workers == 1:
        return [evaluate(*t) for t in tasks]
    with ProcessPoolExecutor(max_workers=workers, mp_context=worker_context()) as pool:
        return list(pool.map(evaluate, *zip(*tasks)))


def _run_dask(tasks: list[_Task], scheduler: str) -> tuple[list[dict[str, Any]], str]:
    try:
        from distributed import Client, LocalCluster
    except ImportError:
        raise BadInput("--scheduler: Dask is not installed; pip install 'camtool[dask]'") from None
    if scheduler.startswith("local:"):
        n = scheduler.split(":", 1)[1]
        if not n.isdigit() or not 1 <= int(n) <= 256:
            raise BadInput(f"--scheduler {scheduler}: local:N takes a worker count from 1 to 256")
        # distributed's calls carry no annotations
        cluster = LocalCluster(n_workers=int(n), threads_per_worker=1, processes=True,  # type: ignore[no-untyped-call]
                               dashboard_address=None)
        with cluster, Client(cluster) as client:  # type: ignore[no-untyped-call]
            found = client.gather(client.map(evaluate, *zip(*tasks), pure=False))
            return found, f"Dask LocalCluster ({n} workers)"
    try:
        client = Client(scheduler, timeout="10s")  # type: ignore[no-untyped-call]
    except (OSError, TimeoutError, ValueError) as exc:
        raise BadInput(f"--scheduler {scheduler}: no Dask scheduler there ({exc})") from None
    with client:
        found = client.gather(client.map(evaluate, *zip(*tasks), pure=False))  # type: ignore[no-untyped-call]
        return found, f"Dask scheduler {scheduler}"


def run_sweep(spec: str | os.PathLike[str], axes: Sequence[Axis], *, job: str | None = None,
              objective: str | None = None, maximize: bool = False, where: Sequence[Condition] = (),
              workers: int | None = None, scheduler: str | None = None) -> SweepResult:
    """Evaluate `job` (default: profile when the spec has a cam, else size) at every point of the
    grid of `axes`, in `workers` local processes (default: the CPU count) or on the Dask
    `scheduler` ("local:N" starts a local cluster of N workers)."""
    from ..spec.load import parse_yaml, read_text_file, validate

    path = Path(spec)
    data, node = parse_yaml(read_text_file(path, "spec"), str(path))
    base = validate(data, str(path), node)  # the spec as given must be valid
    if not axes:
        raise BadInput("--vary: give at least one key to vary")
    keys = [a.key for a in axes]
    if len(set(keys)) != len(keys):
        raise BadInput(f"--vary: a key is given twice ({', '.join(k for k in keys if keys.count(k) > 1)})")
    job = job or ("profile" if base.cam is not None else "size")
    if job not in JOBS:
        raise BadInput(f"--job {job}: one of {', '.join(JOBS)}")
    base.require(*base.JOB_SECTIONS[job], command=job)
    count = math.prod(len(a.values) for a in axes)
    if count > MAX_POINTS:
        raise BadInput(f"--vary: {count} points; a sweep evaluates at most {MAX_POINTS}")
    for a in axes:  # a key the spec cannot have is bad input, not an infeasible point
        probe = copy.deepcopy(data)
        set_key(probe, a.key, a.values[0])
        try:
            validate(probe, f"--vary {a.key}")
        except BadInput as exc:
            if "unknown key" in str(exc):
                raise BadInput(str(exc)) from None
    points = [dict(zip(keys, combo)) for combo in itertools.product(*(a.values for a in axes))]
    tasks = [(data, str(path.parent), job, p) for p in points]
    if scheduler:
        raw, ran_on = _run_dask(tasks, scheduler)
    else:
        n = max(1, workers or os.cpu_count() or 1)
        raw, ran_on = _run_local(tasks, n), f"local processes ({n})"
    out = []
    for p, r in zip(points, raw):
        ok, reason, value = _verdict(r, objective, where)
        out.append(Point(p, ok, reason, value, r["figures"]))
    return SweepResult(list(axes), job, objective, maximize, out, ran_on)


def sweep(spec: str | os.PathLike[str], vary: Sequence[str | Axis], *, where: Sequence[str | Condition] = (),
          job: str | None = None, objective: str | None = None, maximize: bool = False,
          workers: int | None = None, scheduler: str | None = None) -> SweepResult:
    """`camtool sweep`: `job` over the grid of the keys in `vary` ("KEY=START:STOP:N" or
    "KEY=A,B,..." as the command takes them, or `Axis`es), the points ranked by `objective`
    among those that pass and meet `where` ("KEY<=V" or `Condition`s); `run_sweep`."""
    axes = [parse_vary(v) if isinstance(v, str) else v for v in vary]
    conditions = [parse_where(w) if isinstance(w, str) else w for w in where]
    return run_sweep(spec, axes, job=job, objective=objective, maximize=maximize, where=conditions, workers=workers,
                     scheduler=scheduler)


def csv_text(result: SweepResult) -> str:
    """Every point: one column per varied key, one per reported key, then objective, feasible
    (the job's verdict and every --where) and reason; the job's own `feasible` is in that one."""
    import csv
    import io

    cols = [c for c in result.columns() if c != "feasible"]  # the job's own verdict is in the point's
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow([a.key for a in result.axes] + cols + ["objective", "feasible", "reason"])
    for p in result.points:
        w.writerow([p.values[a.key] for a in result.axes] + [p.figures.get(c, "") for c in cols]
                   + ["" if p.objective is None else p.objective, str(p.feasible).lower(), p.reason])
    return buf.getvalue()


def to_dict(result: SweepResult) -> dict[str, Any]:
    return {"job": result.job, "objective": result.objective, "maximize": result.maximize, "ran_on": result.ran_on,
            "vary": {a.key: list(a.values) for a in result.axes},
            "points": len(result.points), "feasible": sum(p.feasible for p in result.points),
            "ranked": [{"values": p.values, "feasible": p.feasible, "objective": p.objective, "reason": p.reason,
                        "figures": p.figures} for p in result.ranked()]}
