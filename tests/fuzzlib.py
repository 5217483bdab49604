"""Mutated specs and command lines for the fuzz suite (tests/test_fuzz.py) and the long campaign
(tools/fuzz.py). A case is made from a seed alone, so any failure is reproduced by its seed.

A case is a bundled spec, parsed, mutated (keys deleted, values replaced by wrong types, extreme
and non-finite numbers, long or unicode strings, deep nesting), written back as YAML, sometimes
with a trick at the text level (deep flow nesting, complex keys, a huge integer literal,
anchors and merges, an alias bomb, a duplicate key, a cut, stray bytes), and a command line that
fits the spec, with random output options.
"""

from __future__ import annotations

import copy
import json
import math
import random
from dataclasses import dataclass
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
SPECS = ROOT / "specs"

# bundled spec -> the commands that read it
BASES = {
    "book-5.12-ex1.yaml": ["size", "check"],
    "book-5.12-ex2.yaml": ["size"],
    "book-5.12-ex4.yaml": ["size"],
    "book-5.12-ex6.yaml": ["size"],
    "rotary-table-life.yaml": ["life", "size", "check"],
    "parallel-4stop.yaml": ["profile", "check"],
    "parallel-4stop-plate1.yaml": ["gcode", "profile"],
    "book-11.2-example1.yaml": ["gcode", "check"],
    "book-11.1-barrel-cam.yaml": ["gcode", "check"],
    "barrel-6stop.yaml": ["profile", "check"],
    "feed-drive.yaml": ["servo", "check"],
}

WEIRD_VALUES = [
    0, -1, -0.0, 1e-300, 1e300, 1.7e308, -1.7e308, 10**400, 10**30, 2**63, 0.5, 1, 2, 3, 7, 100, 1e6,
    math.nan, math.inf, -math.inf, "nan", "inf", "-Infinity", True, False, None, "", "x" * 100_000,
    "üñí©ødé 凸轮 \u202e", "cam)\nG00 Z-50\n(", [], {}, [1, 2], {"a": 1}, "1/0", "1/6", "0x10", "1e-9",
    [[[[[[[[[[1]]]]]]]]]], 1e-15, 58251873, 6.7e6, 100000000, 0.00001,
]


@dataclass
class Case:
    seed: int
    base: str
    command: str
    text: bytes  # the spec file
    args: list[str]  # after the command and the spec path; {out} stands for the output folder

    def argv(self, spec_path: str, out_dir: str) -> list[str]:
        return [self.command, spec_path, *(a.replace("{out}", out_dir) for a in self.args)]


def _paths(node, prefix=()):
    """Every (path, value) of a parsed YAML tree."""
    yield prefix, node
    if isinstance(node, dict):
        for k, v in node.items():
            yield from _paths(v, prefix + (k,))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from _paths(v, prefix + (i,))


def _set(root, path, value):
    node = root
    for step in path[:-1]:
        node = node[step]
    node[path[-1]] = value


def _delete(root, path):
    node = root
    for step in path[:-1]:
        node = node[step]
    del node[path[-1]]


def mutate(data, rng: random.Random):
    """A few random edits of a parsed spec."""
    data = copy.deepcopy(data)
    for _ in range(rng.choice([1, 1, 1, 2, 3])):
        paths = [p for p, _ in _paths(data) if p]
        if not paths:
            break
        path = rng.choice(paths)
        op = rng.random()
        try:
            node = dict(_paths(data))[path]
            if isinstance(node, (int, float)) and not isinstance(node, bool) and op < 0.35:
                # a plausible design nearby, or a wild one: the numerics get exercised
                factor = rng.choice([0.5, 0.8, 0.9, 1.1, 1.25, 2.0, 3.0] * 3 + [-1, 0, 10, 1000, 1e-6, 1e9])
                if isinstance(node, int) and factor == int(factor):
                    _set(data, path, node * int(factor))
                elif abs(node) < 1e300:  # a 400-digit integer has no float product
                    _set(data, path, node * factor)
            elif op < 0.45:
                _delete(data, path)
            elif op < 0.8:
                _set(data, path, copy.deepcopy(rng.choice(WEIRD_VALUES)))
            elif op < 0.92:
                parent = dict(_paths(data))[path[:-1]]
                if isinstance(parent, dict):
                    parent[rng.choice(["mas_kg", "x", "kind", "name", "units", ""])] = rng.choice(WEIRD_VALUES)
                elif isinstance(parent, list) and parent:
                    parent.extend(copy.deepcopy(parent[:1]) * rng.choice([1, 5]))
            else:
                _set(data, path, {"nested": [{"deeper": rng.choice(WEIRD_VALUES)}]})
        except (KeyError, IndexError, TypeError):
            pass
    return data


def _trick(text: str, rng: random.Random) -> bytes:
    """Text-level tricks on the YAML."""
    lines = text.splitlines()
    k = rng.randrange(len(lines) + 1) if lines else 0
    choice = rng.randrange(10)
    if choice == 0:
        n = rng.choice([50, 600, 3000])
        lines.insert(k, "deep: " + "[" * n + "]" * n)
    elif choice == 1:
        lines.insert(k, rng.choice(["? [a, b]\n: 1", "{x: 1}: 2", "? {a: 1}\n: 3"]))
    elif choice == 2:
        lines = [ln.replace(": 6", ": " + "9" * rng.choice([30, 400, 5000]), 1) for ln in lines]
    elif choice == 3:
        lines.insert(0, "base: &b {mass_kg: 5, shape: disc, diameter_m: 0.5}")
        lines.append("extra: {<<: *b, mass_kg: 7}")
    elif choice == 4:
        bomb = ['a: &a ["x", "x", "x", "x", "x", "x", "x", "x", "x"]']
        for i, name in enumerate("bcdefgh"):
            prev = "abcdefgh"[i]
            bomb.append(f"{name}: &{name} [*{prev}, *{prev}, *{prev}, *{prev}, *{prev}, *{prev}, *{prev}, *{prev}]")
        lines = bomb + lines
    elif choice == 5 and lines:
        lines.append(lines[0])  # a duplicate top-level key
    elif choice == 6:
        cut = rng.randrange(len(text) + 1)
        return text[:cut].encode("utf-8", "replace")
    elif choice == 7:
        data = "\n".join(lines).encode("utf-8")
        i = rng.randrange(len(data) + 1)
        return data[:i] + rng.choice([b"\x00", b"\xff\xfe", b"\t", b"\x1b[2J", b"\r"]) + data[i:]
    elif choice == 8:
        lines.insert(k, "\t" + (lines[k] if k < len(lines) else "x: 1"))
    else:
        lines.insert(k, "%YAML 1.1" if rng.random() < 0.5 else "--- !!python/object:os.system ls")
    return "\n".join(lines).encode("utf-8", "replace")


def _options(command: str, rng: random.Random) -> list[str]:
    out = []
    if rng.random() < 0.5:
        out.append("--json")
    if command == "profile":
        for opt, name in (("--dxf", "c.dxf"), ("--csv", "c.csv"), ("--plot", "c.png")):
            if rng.random() < 0.3:
                out += [opt, rng.choice(["{out}/" + name, "{out}/" + name, "{out}/same.out", "-", "{out}"])]
        if rng.random() < 0.2:
            out.append("--allow-infeasible")
        if rng.random() < 0.15:
            out += ["--pdf", rng.choice(["{out}/c.pdf", "{out}/same.out", "-"])]
        if rng.random() < 0.15:
            out.append("--dxf-points")
    elif command == "servo":
        if rng.random() < 0.3:
            out += ["--plot", rng.choice(["{out}/s.png", "{out}/s.svg", "-", "{out}/same.out", "{out}/s.txt"])]
    elif command == "gcode":
        if rng.random() < 0.5:
            out += ["-o", rng.choice(["{out}/p.nc", "{out}/p.nc", "-", "{out}/same.out"])]
        if rng.random() < 0.2:
            out += ["--table", rng.choice(["{out}/t.csv", "{out}/same.out"])]
        if rng.random() < 0.2:
            out += ["--dialect", rng.choice(["fanuc", "bk211"])]
        if rng.random() < 0.15:
            out += ["--integer-units", rng.choice(["0.001", "-0.001", "0", "1e-9", "nan", "inf", "0.01"])]
        if rng.random() < 0.15:
            out += ["--arc-format", "r"]
    if rng.random() < 0.2:
        out.append("--force")
    return out


def make_case(seed: int) -> Case:
    """The case of `seed`: always the same."""
    rng = random.Random(seed)
    base = rng.choice(sorted(BASES))
    command = rng.choice(BASES[base])
    text = (SPECS / base).read_text(encoding="utf-8")
    data = yaml.safe_load(text)
    if rng.random() < 0.85:
        text = yaml.safe_dump(mutate(data, rng), allow_unicode=True, sort_keys=False, width=10**9)
    raw = _trick(text, rng) if rng.random() < 0.25 else text.encode("utf-8")
    return Case(seed, base, command, raw, _options(command, rng))


def json_numbers_finite(text: str) -> bool:
    """Whether a JSON document has only finite numbers (NaN and Infinity are not JSON)."""
    def refuse(name):
        raise ValueError(name)

    try:
        json.loads(text, parse_constant=refuse)
    except ValueError:
        return False
    return True


@dataclass
class Outcome:
    code: int | None  # None: it did not finish in time
    stdout: str
    stderr: str
    left: list[str]  # files in the output folder after the run

    def problems(self, case: Case) -> list[str]:
        """What breaks the contract: an exit other than 0, 2 or 3, a traceback, a file left behind
        by a failing run, a non-finite number in the JSON."""
        out = []
        if self.code is None:
            out.append("hang")
            return out
        if self.code not in (0, 2, 3):
            out.append(f"exit {self.code}")
        if "Traceback" in self.stdout + self.stderr:
            out.append("traceback")
        if self.code != 0 and self.left:
            out.append("left " + ", ".join(sorted(self.left)))
        if "--json" in case.args and self.code in (0, 3) and self.stdout.lstrip().startswith("{"):
            if not json_numbers_finite(self.stdout):
                out.append("non-finite JSON")
        return out

    def signature(self) -> str:
        """A short name for the failure, to count distinct ones."""
        text = (self.stderr or self.stdout).strip().splitlines()
        last = text[-1] if text else ""
        if "internal error:" in last:
            return last.split("internal error:", 1)[1].split("(please report", 1)[0].strip()[:120]
        return last[:120]


def run_case(case: Case, workdir: Path) -> Outcome:
    """Run a case in-process through the CLI entry point, in `workdir` (emptied first)."""
    import shutil

    from click.testing import CliRunner

    from camtool.cli.main import cli

    if workdir.exists():
        shutil.rmtree(workdir)
    out = workdir / "out"
    out.mkdir(parents=True)
    spec = workdir / "s.yaml"
    spec.write_bytes(case.text)
    result = CliRunner().invoke(cli, case.argv(str(spec), str(out)), catch_exceptions=True)
    stderr = result.stderr if result.stderr_bytes is not None else ""
    if result.exception is not None and not isinstance(result.exception, SystemExit):
        import traceback

        stderr += "Traceback: " + "".join(traceback.format_exception_only(type(result.exception), result.exception))
    return Outcome(result.exit_code, result.stdout, stderr, [p.name for p in out.iterdir()])
