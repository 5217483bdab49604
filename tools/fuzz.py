"""The fuzz campaign: many mutated specs through the CLI, each within a time and memory limit.

    python tools/fuzz.py --cases 5000 [--start 0] [--workers 2] [--timeout 60] [--memory-gb 3]

Cases come from tests/fuzzlib.py (a case is its seed). Each worker process runs cases in-process
through the CLI entry point, with SIGALRM for the time limit and RLIMIT_AS for memory; a worker
that dies is replaced and its case counted as a crash. Prints the exit histogram (0, 2, 3,
others, hang, crash), the distinct failure signatures with their first seeds, and the time.
A failure is reproduced with `--start SEED --cases 1 --show`.
"""

from __future__ import annotations

import argparse
import collections
import multiprocessing as mp
import os
import signal
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))

import fuzzlib  # noqa: E402


class Timeout(BaseException):
    pass


def _alarm(signum, frame):
    raise Timeout()


def worker(seeds, results, timeout_s: int, memory_gb: float) -> None:
    import resource

    limit = int(memory_gb * 2**30)
    resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
    signal.signal(signal.SIGALRM, _alarm)
    work = Path(tempfile.mkdtemp(prefix="camtool-fuzz-"))
    while True:
        seed = seeds.get()
        if seed is None:
            break
        try:
            case = fuzzlib.make_case(seed)
        except Exception as exc:  # the generator's own bug: say so, not a crash of camtool
            results.put((seed, "generator", [f"make_case: {exc.__class__.__name__}: {exc}"], "generator", 0.0))
            continue
        t0 = time.monotonic()
        signal.alarm(timeout_s)
        try:
            outcome = fuzzlib.run_case(case, work / "case")
        except Timeout:
            outcome = fuzzlib.Outcome(None, "", "", [])
        except MemoryError:
            outcome = fuzzlib.Outcome(1, "", "internal error: MemoryError (over the memory limit)", [])
        finally:
            signal.alarm(0)
        results.put((seed, outcome.code, outcome.problems(case), outcome.signature(), time.monotonic() - t0))


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cases", type=int, default=1000)
    ap.add_argument("--start", type=int, default=0)
    ap.add_argument("--workers", type=int, default=os.cpu_count() or 2)
    ap.add_argument("--timeout", type=int, default=60, help="seconds a case may run")
    ap.add_argument("--memory-gb", type=float, default=3.0)
    ap.add_argument("--show", action="store_true", help="print each case's command and outcome")
    a = ap.parse_args()

    ctx = mp.get_context("fork")
    seeds, results = ctx.Queue(), ctx.Queue()
    for s in range(a.start, a.start + a.cases):
        seeds.put(s)
    procs = []

    def spawn():
        p = ctx.Process(target=worker, args=(seeds, results, a.timeout, a.memory_gb), daemon=True)
        p.start()
        procs.append(p)

    for _ in range(a.workers):
        seeds.put(None)
        spawn()
    hist, sigs, slow = collections.Counter(), {}, []
    done, t0 = 0, time.monotonic()
    while done < a.cases:
        try:
            seed, code, problems, sig, dt = results.get(timeout=a.timeout + 30)
        except Exception:
            dead = [p for p in procs if not p.is_alive() and p.exitcode not in (0, None)]
            if not dead:
                if all(not p.is_alive() for p in procs):
                    break
                continue
            for p in dead:  # a worker killed (memory, segfault): its case is lost as a crash
                procs.remove(p)
                hist["crash"] += 1
                sigs.setdefault(f"worker died ({p.exitcode})", []).append(-1)
                done += 1
                seeds.put(None)
                spawn()
            continue
        done += 1
        key = "hang" if code is None else (code if code in (0, 2, 3, "generator") else "other")
        hist[key] += 1
        if problems:
            sigs.setdefault(f"{'/'.join(problems)}: {sig}", []).append(seed)
        slow.append((dt, seed))
        if a.show:
            case = fuzzlib.make_case(seed)
            print(f"seed {seed}: camtool {' '.join(case.argv('s.yaml', 'out'))} -> {code} {problems} {sig}")
    elapsed = time.monotonic() - t0
    print(f"{done} cases in {elapsed:.0f} s on {a.workers} workers (timeout {a.timeout} s, {a.memory_gb:g} GB)")
    print("exit histogram: " + " · ".join(f"{k}: {hist[k]}" for k in (0, 2, 3, "other", "hang", "crash")
                                         + (("generator",) if hist["generator"] else ())))
    slow.sort(reverse=True)
    print("slowest: " + ", ".join(f"seed {s} {dt:.1f} s" for dt, s in slow[:5]))
    print(f"{len(sigs)} distinct failure signatures")
    for sig, where in sorted(sigs.items(), key=lambda kv: -len(kv[1])):
        print(f"  {len(where):5d}  {sig}  (seeds {', '.join(map(str, where[:5]))})")
    return 1 if sigs else 0


if __name__ == "__main__":
    sys.exit(main())
