"""Long point lists read beside YAML's composer (spec.runs): the same data as YAML reads, the
same lines in the messages, and YAML's own reading wherever a run is not a whole list."""

from __future__ import annotations

import math

import numpy as np
import pytest
import yaml

from camtool.spec import runs
from camtool.spec.load import load_spec, parse_yaml


def pairs(n: int, indent: str = "      ", rng=None, style: str = "decimal") -> str:
    rng = rng or np.random.default_rng(0)
    out = []
    for i in range(n):
        x, y = rng.uniform(-500, 500, 2)
        if style == "int":
            out.append(f"{indent}- [{int(x)}, {int(y)}]")
        else:
            out.append(f"{indent}- [{x:.4f}, {y:.3f}]")
    return "\n".join(out)


CASES = {
    "a whole list": "a: 1\nlist:\n{run}\nb: [1, 2]\n",
    "a whole list, integers": "list:\n{run_int}\n",
    "followed by another item": "list:\n{run}\n      - [1, 2, 3]\nb: 2\n",
    "after another item": "list:\n      - x\n{run}\n",
    "two lists": "one:\n{run}\ntwo:\n{run}\n",
    "inside a literal block": "text: |\n{run}\nb: 1\n",
    "a list under a list": "outer:\n  -\n{run}\n  - 7\n",
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_the_data_are_yamls(case):
    n = runs.RUN_MIN + 17
    text = CASES[case].format(run=pairs(n), run_int=pairs(n, style="int"))
    data, node = parse_yaml(text, "t.yaml")
    assert data == yaml.safe_load(text)


def test_only_runs_of_plain_pairs_are_taken_and_lines_are_kept():
    """A line YAML reads otherwise (an octal 012, a third number, a comment) ends a run; the text
    handed to YAML keeps every line in its place."""
    body = pairs(runs.RUN_MIN + 1500).splitlines()
    body[700] = "      - [012, 3.5]"  # YAML 1.1: octal, 10
    text = "list:\n" + "\n".join(body) + "\nend: 1\n"
    reduced, found = runs.take_runs(text)
    assert reduced.count("\n") == text.count("\n") and reduced.splitlines()[-1] == "end: 1"
    assert [r.first_line for r in found] == [702]  # before the octal line 700 points, too few; after it, a run
    data, _ = parse_yaml(text, "t.yaml")
    assert data == yaml.safe_load(text) and data["list"][700] == [10, 3.5]


def test_a_bad_point_of_a_long_list_is_named_with_its_line(tmp_path):
    """cam-free spec: a 20000-point contour whose point 12345 lies outside the coordinate range:
    the message names machining.contour.points[12345] and its own line."""
    pts = [[50 * math.cos(t), 50 * math.sin(t)] for t in np.linspace(0, 2 * math.pi, 20000, endpoint=False)]
    pts[12345][0] = 20000.0
    head = ("name: long contour\nmachining:\n  dialect: fanuc\n  cutter_diameter_mm: 10\n  compensation: none\n"
            "  fit: lines\n  contour:\n    points:\n")
    lines = [f"      - [{x:.4f}, {y:.4f}]" for x, y in pts]
    path = tmp_path / "long.yaml"
    path.write_text(head + "\n".join(lines) + "\n")
    with pytest.raises(Exception) as err:
        load_spec(path)
    line = head.count("\n") + 12345 + 1
    assert f"long.yaml:{line}: machining.contour.points[12345]" in str(err.value)
