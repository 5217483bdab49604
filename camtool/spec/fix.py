"""`camtool check --fix`: a spec file rewritten to the current names of its renamed keys (those
spec.load reads with a deprecation warning). Each old key is replaced where it stands in the
text, at the line and column the YAML parser found it, so that the file's comments, order and
layout are kept to the character. Keys moved to another section are left for the engineer: their
values change meaning on the way (a lift becomes a pitch radius)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml

from .load import SPEC_RENAMES, migrate, parse_yaml, read_text_file


def _key_node(node: Any, path: tuple) -> yaml.ScalarNode | None:
    """The key node at `path` (mapping keys and list indices) of a composed document."""
    key = None
    for step in path:
        if isinstance(node, yaml.MappingNode) and isinstance(step, str):
            found = next(((k, v) for k, v in node.value if isinstance(k, yaml.ScalarNode) and k.value == step), None)
            if found is None:
                return None
            key, node = found
        elif isinstance(node, yaml.SequenceNode) and isinstance(step, int) and step < len(node.value):
            key, node = None, node.value[step]
        else:
            return None
    return key


def fix_renamed(path: str | Path) -> list[str]:
    """Rewrite the spec file at `path` with each key renamed in its own section under its new
    name, atomically; the renames made, as `old -> new`. A key given under both names is left
    (the spec then says so)."""
    from ..atomic import write_text

    text = read_text_file(Path(path), "spec")
    data, node = parse_yaml(text, str(path))
    _, deprecated, _ = migrate(data, node, SPEC_RENAMES)
    lines = text.splitlines(keepends=True)
    done = []
    renames = {old: new for (_, old), (new, _) in SPEC_RENAMES.items() if "." not in new}
    for p in sorted(deprecated, key=lambda q: q.line or 0, reverse=True):
        steps = tuple(int(s) if s.isdigit() else s for s in p.path.replace("[", ".").replace("]", "").split("."))
        key = _key_node(node, steps)
        old = str(steps[-1])
        if key is None or old not in renames:
            continue
        row, col = key.start_mark.line, key.start_mark.column
        line = lines[row]
        if line[col:col + len(old)] != old:  # a quoted key: left as it is
            continue
        lines[row] = line[:col] + renames[old] + line[col + len(old):]
        done.append(f"{p.path} -> {renames[old]}")
    if done:
        write_text(path, "".join(lines), force=True, option="--fix")
    return sorted(done)
