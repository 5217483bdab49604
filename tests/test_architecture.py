"""The package order of docs/architecture.md, held by import-linter's contracts in
pyproject.toml: a lower layer never imports a higher one; and no two modules import each other,
directly or through others."""

import ast
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import ROOT


def _lint_imports() -> str:
    """import-linter's command: on the PATH, or beside the interpreter where pip put it."""
    exe = shutil.which("lint-imports") or shutil.which("lint-imports", path=str(Path(sys.executable).parent))
    if exe is None:
        pytest.skip("import-linter is not installed (it is in the test extra: pip install -e '.[test]')")
    return exe


def test_layers_hold():
    exe = _lint_imports()
    r = subprocess.run([exe, "--no-cache"], cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-2000:]
    assert "BROKEN" not in r.stdout and r.stdout.count("KEPT") == 2


def test_a_layer_violation_is_caught(tmp_path):
    """The contract is live: a geometry module that imports the NC layer breaks it."""
    exe = _lint_imports()
    copy = tmp_path / "repo"
    shutil.copytree(ROOT / "camtool", copy / "camtool")
    shutil.copy(ROOT / "pyproject.toml", copy / "pyproject.toml")
    (copy / "camtool" / "geometry" / "bad.py").write_text("from ..nc import plate  # noqa: F401\n")
    r = subprocess.run([exe, "--no-cache"], cwd=copy, capture_output=True, text=True, timeout=120,
                       env={"PYTHONPATH": str(copy), "PATH": "/usr/bin:/bin"})
    assert r.returncode != 0 and "camtool.geometry.bad -> camtool.nc.plate" in r.stdout, r.stdout[-2000:] + r.stderr


def import_graph(package: Path) -> dict[str, set[str]]:
    """Module -> the package's modules it imports: every import statement, at the top, inside a
    function or under TYPE_CHECKING (a cycle of types is a cycle of concepts all the same), a
    name imported from a package counted as its module where it is one."""
    modules = {}
    for f in package.rglob("*.py"):
        parts = f.relative_to(package.parent).with_suffix("").parts
        modules[".".join(parts[:-1] if parts[-1] == "__init__" else parts)] = f
    graph: dict[str, set[str]] = {m: set() for m in modules}
    for m, f in modules.items():
        base = m.split(".") if f.name == "__init__.py" else m.split(".")[:-1]
        for node in ast.walk(ast.parse(f.read_text(encoding="utf-8"))):
            if isinstance(node, ast.ImportFrom):
                up = base[: len(base) - node.level + 1] if node.level else []
                target = ".".join(up + ([node.module] if node.module else [])) if node.level else node.module or ""
                for alias in node.names:
                    name = f"{target}.{alias.name}"
                    graph[m].add(name if name in modules else target)
            elif isinstance(node, ast.Import):
                graph[m].update(a.name for a in node.names)
        graph[m] = {t for t in graph[m] if t in modules and t != m}
    return graph


def cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected groups of more than one module (Tarjan's algorithm, iterative)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on: set[str] = set()
    found = []
    for root in sorted(graph):
        if root in index:
            continue
        work = [(root, iter(sorted(graph[root])))]
        index[root] = low[root] = len(index)
        stack.append(root)
        on.add(root)
        while work:
            v, edges = work[-1]
            w = next(edges, None)
            if w is not None:
                if w not in index:
                    index[w] = low[w] = len(index)
                    stack.append(w)
                    on.add(w)
                    work.append((w, iter(sorted(graph[w]))))
                elif w in on:
                    low[v] = min(low[v], index[w])
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[v])
            if low[v] == index[v]:
                group = []
                while True:
                    w = stack.pop()
                    on.discard(w)
                    group.append(w)
                    if w == v:
                        break
                if len(group) > 1:
                    found.append(sorted(group))
    return found


def test_no_two_modules_import_each_other():
    assert cycles(import_graph(ROOT / "camtool")) == []


def test_a_cycle_is_caught(tmp_path):
    """The test is live: two modules that import each other through a third, one of them only
    for its types, are one group."""
    pkg = tmp_path / "pkg"
    (pkg / "sub").mkdir(parents=True)
    (pkg / "__init__.py").write_text("")
    (pkg / "sub" / "__init__.py").write_text("")
    (pkg / "a.py").write_text("from .sub import b\n")
    (pkg / "sub" / "b.py").write_text("def f():\n    from ..c import g\n")
    (pkg / "c.py").write_text("from typing import TYPE_CHECKING\nif TYPE_CHECKING:\n    from .a import x\n")
    (pkg / "d.py").write_text("from . import a\n")
    assert cycles(import_graph(pkg)) == [["pkg.a", "pkg.c", "pkg.sub.b"]]


def test_docs_and_code_cite_nothing_outside_the_repository():
    """The book is cited by section, equation and table; a user of the package has none of the
    guides it was developed from, so no file names them (this test excepted)."""
    outside = ("../shared", "seed line", "units-and-errata", "golden-values", "book-map")
    files = [ROOT / "README.md", *(ROOT / "docs").glob("*.md"), *(ROOT / "specs").glob("*.yaml"),
             *(ROOT / "camtool").rglob("*.py"), *(ROOT / "camtool").rglob("*.yaml"), *(ROOT / "tests").glob("*.py"),
             *(ROOT / "bench").glob("*.py"), *(ROOT / "tools").glob("*")]
    found = [f"{f.relative_to(ROOT)}: {word}" for f in files if f.name != "test_architecture.py"
             for word in outside if word in f.read_text(encoding="utf-8")]
    assert found == []


@pytest.mark.slow
def test_types_check():
    """mypy passes on the package with the configuration in pyproject.toml."""
    pytest.importorskip("mypy", reason="mypy is not installed (it is in the test extra: pip install -e '.[test]')")
    r = subprocess.run([sys.executable, "-m", "mypy", "--no-incremental"], cwd=ROOT, capture_output=True, text=True,
                       timeout=600)
    assert r.returncode == 0, r.stdout[-4000:] + r.stderr[-2000:]


def _unannotated(source: str, name: str) -> list[str]:
    """Public functions and methods of a module's source with a parameter or the return left
    unannotated (self and cls apart; __init__ returns None)."""
    import ast

    found = []

    def visit(node: ast.AST, prefix: str, in_class: bool) -> None:
        for n in ast.iter_child_nodes(node):
            if isinstance(n, ast.ClassDef) and not n.name.startswith("_"):
                visit(n, f"{prefix}{n.name}.", True)
            elif isinstance(n, (ast.FunctionDef, ast.AsyncFunctionDef)):
                if n.name.startswith("_") and n.name not in ("__init__", "__call__"):
                    continue
                a = n.args
                params = [*a.posonlyargs, *a.args, *a.kwonlyargs, *filter(None, (a.vararg, a.kwarg))]
                if in_class and params and params[0].arg in ("self", "cls"):
                    params = params[1:]
                missing = [p.arg for p in params if p.annotation is None]
                if n.returns is None and n.name != "__init__":
                    missing.append("return")
                if missing:
                    found.append(f"{name}:{n.lineno} {prefix}{n.name}: {', '.join(missing)}")

    visit(ast.parse(source), "", False)
    return found


def test_every_public_function_is_annotated():
    found = [f for path in sorted((ROOT / "camtool").rglob("*.py"))
             for f in _unannotated(path.read_text(encoding="utf-8"), str(path.relative_to(ROOT)))]
    assert found == []


def test_the_annotation_check_finds_a_gap():
    src = "def f(x: int, y):\n    pass\n\nclass C:\n    def g(self) -> int:\n        return 1\n    def h(self, z: int):\n        pass\n"
    assert _unannotated(src, "m") == ["m:1 f: y, return", "m:7 C.h: return"]


#: The names a kind goes by (the registered cam and machining kinds, the indexer's oscillator and
#: the kinds the next issues add), and the spec models of the built-in kinds' sections.
KIND_NAMES = ("parallel", "barrel", "roller_gear", "plate", "oscillator", "disc", "pick_and_place")
KIND_MODELS = ("ParallelCam", "BarrelCam", "RollerGearCam", "PlateMachining", "BarrelMachining",
               "RollerGearMachining", "ParallelProfileResult", "BarrelProfileResult", "RollerGearProfileResult",
               "PlateJob", "BarrelJob", "RollerGearJob")


def kind_tests(package: Path) -> list[str]:
    """Lines outside camtool/kinds/ that ask which kind a section is: a comparison of a `kind` (or
    a union tag) with a kind's name, or an isinstance on a kind's own classes (the spec models
    may name their partners in spec/model.py, where each section's rules are)."""
    import re

    names = "|".join(KIND_NAMES)
    compare = re.compile(rf"(kind|union_tag)\b.*(==|!=|\bin\b).*['\"]({names})['\"]|['\"]({names})['\"]\s*(==|!=|in)\s*\S*(kind|union_tag)")
    models = re.compile(rf"isinstance\([^)]*\b({'|'.join(KIND_MODELS)})\b")
    found = []
    for f in sorted(package.rglob("*.py")):
        rel = f.relative_to(package.parent).as_posix()
        if rel.startswith("camtool/kinds/"):
            continue
        for n, line in enumerate(f.read_text(encoding="utf-8").splitlines(), 1):
            if compare.search(line) or (models.search(line) and rel != "camtool/spec/model.py"):
                found.append(f"{rel}:{n}: {line.strip()}")
    return found


def test_no_module_outside_the_kinds_asks_which_kind_it_has():
    found = kind_tests(ROOT / "camtool")
    assert not found, "\n".join(found)


def test_a_kind_test_is_caught(tmp_path):
    pkg = tmp_path / "camtool"
    (pkg / "api").mkdir(parents=True)
    (pkg / "api" / "jobs.py").write_text('if cam.kind == "barrel":\n    pass\nok = isinstance(r, BarrelJob)\n')
    (pkg / "kinds").mkdir()
    (pkg / "kinds" / "barrel.py").write_text('if cam.kind == "barrel":\n    pass\n')
    assert [line.split(":")[1] for line in kind_tests(pkg)] == ["1", "3"]
