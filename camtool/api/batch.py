"""`camtool batch`: every spec found in some files and folders run through its jobs (its `run`
list, or every job its sections allow), each spec in a worker process of its own, its outputs
under fixed names in a folder of its own, and one record per spec and job for the summary and
the JUnit report.

A spec that fails never stops the others: bad input (exit 2), a failed check (exit 3), an
internal error (exit 1), a worker that dies or outlives the timeout are that spec's records. The
outputs of a job are written only when it passes, all of its files together."""

from __future__ import annotations

import multiprocessing
import os
import signal
import time
from collections import Counter
from collections.abc import Callable, Iterator, Sequence
from dataclasses import asdict, dataclass, field
from multiprocessing.connection import wait
from pathlib import Path
from typing import Any

from ..errors import BadInput, CheckFailed, EXIT_BAD_INPUT, EXIT_CHECK_FAILED, EXIT_INTERNAL
from ..jsondoc import flatten
from .source import Source, open_spec

SPEC_SUFFIXES = (".yaml", ".yml")
#: A job's outputs: its document, and the artefacts of a spec's kind (file name -> maker).
PROGRAM_NAMES = {"fanuc": "program.ngc", "bk211": "program.bk"}


@dataclass
class JobRecord:
    """One job of one spec: its verdict, what it said and made, and how long it took."""

    spec: str  # the spec file as given
    folder: str  # its output folder's name under --out
    job: str  # size | life | profile | gcode, or "spec" when the spec could not be read or run
    status: str  # passed | failed (exit 3) | error (exit 2 or 1, a crash, a timeout)
    exit_code: int
    seconds: float
    failures: list[str] = field(default_factory=list)
    message: str | None = None  # an error's one-line message
    warnings: list[str] = field(default_factory=list)
    figures: dict[str, Any] = field(default_factory=dict)  # the document's numbers and flags (jsondoc.flatten)
    outputs: list[str] = field(default_factory=list)  # files written, relative to --out

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


def find_specs(paths: Sequence[str | os.PathLike[str]]) -> list[Path]:
    """The spec files of `paths`: a file as it is, a folder's *.yaml and *.yml files at any depth,
    in sorted order, each once. BadInput for a path that does not exist or when none is found."""
    found: list[Path] = []
    for p in map(Path, paths):
        if p.is_dir():
            found.extend(sorted(q for q in p.rglob("*") if q.suffix in SPEC_SUFFIXES and q.is_file()))
        elif p.exists():
            found.append(p)
        else:
            raise BadInput(f"{p}: no such file or folder")
    unique = list({q.resolve(): q for q in found}.values())
    if not unique:
        raise BadInput(f"{', '.join(map(str, paths))}: no *.yaml spec files found")
    return unique


def folder_names(specs: Sequence[Path]) -> list[str]:
    """Each spec's output folder: its file's stem, or where two specs share a stem, its path from
    the folder all specs share, joined with '__' (a/x.yaml and b/x.yaml: a__x and b__x)."""
    resolved = [p.resolve() for p in specs]
    stems = Counter(p.stem for p in resolved)
    root = Path(os.path.commonpath([p.parent for p in resolved]))
    names = []
    for p in resolved:
        names.append(p.stem if stems[p.stem] == 1 else "__".join(p.relative_to(root).with_suffix("").parts))
    taken: Counter[str] = Counter()
    out = []
    for n in names:  # a name made by joining may still meet a stem: number the later ones
        taken[n] += 1
        out.append(n if taken[n] == 1 else f"{n}-{taken[n]}")
    return out


def worker_context() -> Any:
    """The multiprocessing context of camtool's workers: fork where there is one (a worker starts
    with camtool imported, in milliseconds), else spawn."""
    return multiprocessing.get_context("fork" if "fork" in multiprocessing.get_all_start_methods() else "spawn")


def _artefacts(job: str, src: Source, step: bool) -> tuple[Any, Callable[[], dict[str, bytes | str]]]:
    """Run one job through the library: its result, and what makes the files it writes, by their
    fixed names (made only when the job passes: a drawing need not exist for a failed design)."""
    from ..jsondoc import dumps
    from .gcode import gcode
    from .jobs import life, profile, size
    from .servo import servo
    from ..kinds import registry

    spec = src.spec
    files: Callable[[], dict[str, bytes | str]] = dict
    if job == "size":
        r: Any = size(spec, base_dir=src.base_dir)
    elif job == "life":
        r = life(spec, base_dir=src.base_dir)
    elif job == "profile":
        made = registry.of_cam(spec.cam).profile_result if spec.cam is not None else None
        r = profile(spec, base_dir=src.base_dir, solid=True, step=step and made is not None and "step" in made.MAKES)
        files = r.batch_files
    elif job == "servo":
        r = servo(spec, base_dir=src.base_dir)
    else:
        machining = spec.machining
        tables = machining is not None and registry.of_machining(machining).node_table
        r = gcode(spec, node_table=tables, base_dir=src.base_dir)
        program = {PROGRAM_NAMES.get(getattr(machining, "dialect", "fanuc"), "program.ngc"): r.program}
        files = lambda: {**program, **({"nodes.csv": r.node_table_csv} if r.node_table_csv else {})}  # noqa: E731
    return r, lambda: {f"{job}.json": dumps(r.to_dict()), **files()}


def run_job(job: str, src: Source, out: Path, folder: str, force: bool = False, step: bool = False) -> JobRecord:
    """One job of one spec, its files written under out/folder when it passes."""
    from ..atomic import Outputs

    start = time.perf_counter()

    def record(status: str, code: int, **kw: Any) -> JobRecord:
        return JobRecord(src.label, folder, job, status, code, time.perf_counter() - start, **kw)

    try:
        r, files = _artefacts(job, src, step)
    except BadInput as exc:
        return record("error", EXIT_BAD_INPUT, message=str(exc))
    except CheckFailed as exc:
        return record("failed", EXIT_CHECK_FAILED, failures=[str(exc)])
    except Exception as exc:  # a bug: the record says so, the batch goes on
        return record("error", EXIT_INTERNAL, message=f"internal error: {exc.__class__.__name__}: {exc}")
    figures, warnings = flatten(r.to_dict()), list(r.warnings)
    if r.failures:
        return record("failed", EXIT_CHECK_FAILED, failures=list(r.failures), warnings=warnings, figures=figures)
    try:
        made = files()
    except Exception as exc:  # a bug in making an artefact of a passed design: said, the verdict kept
        return record("error", EXIT_INTERNAL, message=f"the {job} passed, but its files cannot be made: internal "
                      f"error: {exc.__class__.__name__}: {exc}", warnings=warnings, figures=figures)
    where = out / folder
    try:
        where.mkdir(parents=True, exist_ok=True)
        Outputs(force, **{name: str(where / name) for name in made}).write(made)
    except (BadInput, OSError) as exc:
        return record("error", EXIT_BAD_INPUT, message=str(exc), warnings=warnings, figures=figures)
    return record("passed", 0, warnings=warnings, figures=figures, outputs=[f"{folder}/{n}" for n in made])


def iter_spec(path: Path, out: Path, folder: str, force: bool = False, step: bool = False) -> Iterator[JobRecord]:
    """Every job of one spec, in order, each record as its job ends; one error record if the spec
    cannot be read or has no job."""
    start = time.perf_counter()
    try:
        src = open_spec(path)
    except BadInput as exc:
        yield JobRecord(str(path), folder, "spec", "error", EXIT_BAD_INPUT, time.perf_counter() - start,
                        message=str(exc))
        return
    jobs = src.spec.jobs()
    if not jobs:
        yield JobRecord(str(path), folder, "spec", "error", EXIT_BAD_INPUT, time.perf_counter() - start,
                        message=f"{path}: no job to run: add indexer, timing and load (size), life, cam "
                                "(profile) or machining (gcode), or a run list")
    for job in jobs:
        yield run_job(job, src, out, folder, force, step)


def run_spec(path: Path, out: Path, folder: str, force: bool = False, step: bool = False) -> list[JobRecord]:
    """`iter_spec` in this process, as a list."""
    return list(iter_spec(path, out, folder, force, step))


def _worker(path: Path, out: Path, folder: str, force: bool, step: bool, conn: Any) -> None:
    """A worker process: each record sent as its job ends, then None."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # the batch stops its workers itself on Ctrl-C
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    for record in iter_spec(path, out, folder, force, step):
        conn.send(record.to_dict())
    conn.send(None)
    conn.close()


@dataclass
class BatchResult:
    records: list[JobRecord]
    interrupted: bool = False  # Ctrl-C: the records are those of the jobs that ended

    @property
    def exit_code(self) -> int:
        """0 if every job passed; 2 if a spec could not be read; else 3."""
        if any(r.job == "spec" and r.exit_code == EXIT_BAD_INPUT for r in self.records):
            return EXIT_BAD_INPUT
        return 0 if all(r.status == "passed" for r in self.records) else EXIT_CHECK_FAILED


@dataclass
class _Running:
    process: Any
    conn: Any
    path: Path
    folder: str
    started: float
    records: list[JobRecord] = field(default_factory=list)  # of the jobs that ended
    complete: bool = False  # the worker said it was done


def run_batch(specs: Sequence[Path], out: str | os.PathLike[str], *, workers: int | None = None,
              timeout: float | None = None, force: bool = False, step: bool = False,
              on_spec: Callable[[list[JobRecord]], None] | None = None) -> BatchResult:
    """Run every spec in a worker process, at most `workers` at once (default: the CPU count),
    each killed after `timeout` seconds. `on_spec` hears each spec's records as it finishes. On
    Ctrl-C the workers are stopped and the result holds what finished (`interrupted`)."""
    from ..atomic import remove_stale_temps

    out = Path(out)
    workers = max(1, workers or os.cpu_count() or 1)
    ctx = worker_context()
    pending = list(zip(specs, folder_names(specs)))
    running: list[_Running] = []
    done: list[JobRecord] = []

    def finish(run: _Running, records: list[JobRecord]) -> None:
        running.remove(run)
        run.conn.close()
        if (out / run.folder).is_dir():  # a killed worker's temporary files
            remove_stale_temps(out / run.folder)
        done.extend(records)
        if on_spec is not None:
            on_spec(records)

    def stopped(run: _Running, message: str) -> list[JobRecord]:
        """The records of a spec whose worker was stopped or died: its jobs that ended, and an
        error for the rest."""
        return [*run.records, JobRecord(str(run.path), run.folder, "spec", "error", EXIT_INTERNAL,
                                        time.monotonic() - run.started, message=message)]

    def receive(run: _Running) -> None:
        try:
            while not run.complete and run.conn.poll():
                message = run.conn.recv()
                if message is None:
                    run.complete = True
                else:
                    run.records.append(JobRecord(**message))
        except (EOFError, OSError):
            pass  # the worker is gone; its sentinel says so

    try:
        while pending or running:
            while pending and len(running) < workers:
                path, folder = pending.pop(0)
                conn, send = ctx.Pipe(duplex=False)
                p = ctx.Process(target=_worker, args=(path, out, folder, force, step, send), daemon=True)
                p.start()
                send.close()
                running.append(_Running(p, conn, path, folder, time.monotonic()))
            wait([r.conn for r in running if not r.complete] + [r.process.sentinel for r in running], timeout=0.1)
            for run in list(running):
                receive(run)
                if not run.process.is_alive():
                    run.process.join()
                    receive(run)
                    finish(run, run.records if run.complete else
                           stopped(run, f"{run.path}: the worker died (exit {run.process.exitcode})"))
                elif timeout is not None and time.monotonic() - run.started > timeout:
                    run.process.kill()
                    run.process.join()
                    finish(run, stopped(run, f"{run.path}: timed out after {timeout:g} s (--timeout)"))
    except KeyboardInterrupt:
        for run in running:
            run.process.kill()
        for run in list(running):
            run.process.join()
            receive(run)
            finish(run, run.records)  # the jobs that ended
        return BatchResult(_in_order(done, specs), interrupted=True)
    return BatchResult(_in_order(done, specs))


def batch(paths: Sequence[str | os.PathLike[str]], out: str | os.PathLike[str], *, workers: int | None = None,
          timeout: float | None = None, force: bool = False, step: bool = False,
          on_spec: Callable[[list[JobRecord]], None] | None = None) -> BatchResult:
    """`camtool batch`: every spec found in `paths` (files, and folders searched at any depth) run
    through its jobs (`run_batch`), the outputs under `out`/<spec>/."""
    return run_batch(find_specs(paths), out, workers=workers, timeout=timeout, force=force, step=step,
                     on_spec=on_spec)


def _in_order(records: list[JobRecord], specs: Sequence[Path]) -> list[JobRecord]:
    """The records in the order of the specs (the workers finish in any order), each spec's jobs
    in their order."""
    rank = {str(p): k for k, p in enumerate(specs)}
    return sorted(records, key=lambda r: rank.get(r.spec, len(rank)))


def summary(result: BatchResult) -> dict[str, Any]:
    """The `--json` summary: the counts and one record per spec and job."""
    counts = Counter(r.status for r in result.records)
    return {"passed": counts["passed"], "failed": counts["failed"], "errors": counts["error"],
            "specs": len({r.spec for r in result.records}), "interrupted": result.interrupted,
            "exit_code": result.exit_code, "records": [r.to_dict() for r in result.records]}


def junit_xml(result: BatchResult) -> bytes:
    """The JUnit report: one test suite, one test case per spec and job (class name: the output
    folder, name: the job). A failed check (exit 3) is a failure with its reasons; bad input, an
    internal error, a crash or a timeout is an error with its message."""
    from junitparser import Error, Failure, JUnitXml, TestCase, TestSuite

    suite = TestSuite("camtool batch")
    for r in result.records:
        case = TestCase(r.job, classname=r.folder, time=round(r.seconds, 3))
        if r.status == "failed":
            case.result = [Failure("; ".join(r.failures), "exit 3")]
        elif r.status == "error":
            case.result = [Error(r.message or "error", f"exit {r.exit_code}")]
        case.system_out = f"spec: {r.spec}" + "".join(f"\nwrote {o}" for o in r.outputs)
        suite.add_testcase(case)
    suite.update_statistics()  # type: ignore[no-untyped-call]  # junitparser has no annotations
    xml = JUnitXml("camtool")
    xml.add_testsuite(suite)
    xml.update_statistics()  # type: ignore[no-untyped-call]
    text: bytes = xml.tostring()  # type: ignore[no-untyped-call]
    return b'<?xml version="1.0" encoding="UTF-8"?>\n' + text + b"\n"
