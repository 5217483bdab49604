"""Reading a spec file: YAML with line numbers, validation, and one-line error messages.

Every problem becomes a `SpecProblem` (file line, field path, message with the fix), e.g.

    spec.yaml:14: load.bodies[1].mass_kg: must be > 0, got -3
"""

from __future__ import annotations

import difflib
import math
import re
import typing
from collections.abc import Iterator, Mapping
from typing import Any
from dataclasses import dataclass
from pathlib import Path

import yaml
from pydantic import BaseModel, ValidationError

from ..errors import BadInput
from .model import QuotedNumber, Registered, Spec, unit_of


@dataclass(frozen=True)
class SpecProblem:
    path: str
    message: str
    line: int | None = None

    def render(self, source: str) -> str:
        where = f"{source}:{self.line}" if self.line else source
        return f"{where}: {self.path}: {self.message}" if self.path else f"{where}: {self.message}"


class SpecInvalid(BadInput):
    """A spec failed validation; `problems` lists every error, the message shows the first."""

    def __init__(self, source: str, problems: list[SpecProblem]):
        self.source = source
        self.problems = problems
        first = problems[0].render(source)
        more = len(problems) - 1
        tail = f" (and {more} more: run `camtool check {source}`)" if more else ""
        super().__init__(first + tail)


# YAML -----------------------------------------------------------------------------------------


#: What a spec (or catalogue) file may be: its size (a contour of the longest point list,
#: MAX_ITEMS points written to 0.0001 mm, is about 3 MB), how deep its nesting goes, how many
#: aliases it may use (each one is expanded where it is used), and the digits of an integer literal.
MAX_FILE_BYTES = 4_000_000
MAX_DEPTH = 40
MAX_ALIASES = 200
MAX_INT_DIGITS = 18


class _UniqueKeyLoader(yaml.SafeLoader):
    """SafeLoader that refuses duplicate keys (a repeated key would silently hide the first) and
    keys that are not plain scalars, and honours merge keys (`<<: *base`), whose keys the
    mapping's own ones override."""


def _construct_mapping(loader: yaml.SafeLoader, node: yaml.MappingNode, deep: bool = False):
    seen: dict = {}
    for key_node, _ in node.value:
        if not isinstance(key_node, yaml.ScalarNode):
            raise yaml.constructor.ConstructorError(
                None, None, "a key must be a plain name, not a list or a mapping", key_node.start_mark
            )
        if key_node.tag == "tag:yaml.org,2002:merge":
            continue
        key = loader.construct_object(key_node, deep=deep)
        if key in seen:
            raise yaml.constructor.ConstructorError(
                None, None, f"duplicate key {key!r} (first on line {seen[key]})", key_node.start_mark
            )
        seen[key] = key_node.start_mark.line + 1
    loader.flatten_mapping(node)  # merged keys first, so the mapping's own keys win
    return loader.construct_mapping(node, deep=deep)


def _construct_int(loader: yaml.SafeLoader, node: yaml.ScalarNode):
    """An integer literal; one of more than MAX_INT_DIGITS digits becomes a float (possibly
    infinite), which the spec's ranges then refuse with the field's name."""
    text = str(node.value).replace("_", "")
    digits = sum(ch.isdigit() for ch in text)
    if digits > MAX_INT_DIGITS and text.lstrip("+-").isdigit():
        return float(text)
    return yaml.constructor.SafeConstructor.construct_yaml_int(loader, node)


def _construct_str(loader: yaml.SafeLoader, node: yaml.ScalarNode):
    """Text; a finite number in quotes ("12") is marked (spec.model.QuotedNumber), so that a
    number field refuses it as text where pydantic would read it as the number."""
    value = yaml.constructor.SafeConstructor.construct_yaml_str(loader, node)
    if node.style in ("'", '"'):
        try:
            if math.isfinite(float(value)):
                return QuotedNumber(value)
        except ValueError:
            pass
    return value


#: A number in scientific notation that YAML 1.2 reads as a float and PyYAML's YAML 1.1 as text
#: (1e-9 without a point, 1.5e3 without the exponent's sign), which would then reach a number
#: field as the string "1e-9".
_EXPONENT_FLOAT = re.compile(r"^[-+]?(?:[0-9][0-9_]*(?:\.[0-9_]*)?|\.[0-9_]+)[eE][-+]?[0-9]+$")


def _rules(loader: type[yaml.SafeLoader] | type[yaml.CSafeLoader]) -> None:
    """The constructors and resolvers of a spec's loader: a plain 1e-9 is a number (YAML 1.2),
    so that quoted text in a number field can be refused as text (spec.model.NotANumber)."""
    loader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)
    loader.add_constructor("tag:yaml.org,2002:int", _construct_int)
    loader.add_implicit_resolver("tag:yaml.org,2002:float", _EXPONENT_FLOAT, list("-+.0123456789"))
    loader.add_constructor("tag:yaml.org,2002:str", _construct_str)


_rules(_UniqueKeyLoader)

#: The loader that reads specs: the same rules over libyaml's parser where PyYAML has it (some
#: ten times as fast), else over the pure-Python one.
Loader: type[yaml.SafeLoader] | type[yaml.CSafeLoader] = _UniqueKeyLoader
if getattr(yaml, "__with_libyaml__", False):
    class _FastUniqueKeyLoader(yaml.CSafeLoader):
        """_UniqueKeyLoader's rules over libyaml's parser."""

    _rules(_FastUniqueKeyLoader)
    Loader = _FastUniqueKeyLoader


def _line(event) -> int | str:
    """1-based line of a YAML event, or '?' where the parser gives none."""
    return event.start_mark.line + 1 if event.start_mark is not None else "?"


def _plainly_shallow(text: str) -> bool:
    """Whether the text cannot nest deeper than MAX_DEPTH nor hold more than MAX_ALIASES aliases,
    by bounds read off the characters: a block collection nests one indent deeper than its
    parent (depth <= the deepest indent + 1, beside the flow brackets), a flow collection opens
    a bracket, and an alias is written with '*'."""
    import numpy as np

    if text.count("*") > MAX_ALIASES:
        return False
    indent = max((len(line) - len(line.lstrip(" -?")) for line in text.splitlines()), default=0)
    codes = np.frombuffer(text.encode("utf-8"), dtype=np.uint8)
    steps = np.zeros(len(codes), dtype=np.int32)
    steps[(codes == ord("[")) | (codes == ord("{"))] = 1
    steps[(codes == ord("]")) | (codes == ord("}"))] = -1
    flow = int(np.cumsum(steps).max(initial=0))
    return indent + 1 + flow <= MAX_DEPTH


def _check_shape(text: str, source: str) -> None:
    """Refuse, before composing, a document nested deeper than MAX_DEPTH or with more than
    MAX_ALIASES aliases (an alias bomb): the event stream is read without recursion, unless
    the characters alone show it cannot be (`_plainly_shallow`)."""
    if _plainly_shallow(text):
        return
    depth = aliases = 0
    for event in yaml.parse(text, Loader=Loader):
        if isinstance(event, (yaml.MappingStartEvent, yaml.SequenceStartEvent)):
            depth += 1
            if depth > MAX_DEPTH:
                raise BadInput(f"{source}:{_line(event)}: nested more than {MAX_DEPTH} levels deep; "
                               "a spec needs a few")
        elif isinstance(event, (yaml.MappingEndEvent, yaml.SequenceEndEvent)):
            depth -= 1
        elif isinstance(event, yaml.AliasEvent):
            aliases += 1
            if aliases > MAX_ALIASES:
                raise BadInput(f"{source}:{_line(event)}: more than {MAX_ALIASES} aliases (*name); "
                               "write the values out")


def _compose(text: str, source: str) -> tuple[Any, yaml.Node | None]:
    """(data, node tree) of YAML text, its shape checked first."""
    _check_shape(text, source)
    loader = Loader(text)
    try:
        node = loader.get_single_node()
        return (loader.construct_document(node) if node is not None else None), node
    finally:
        loader.dispose()


def parse_yaml(text: str, source: str) -> tuple[Any, yaml.Node | None]:
    """Parse YAML text into (data, node tree): the events once (`_check_shape`), then the tree
    once, from which the data are constructed (the tree keeps the lines for the messages); long
    point lists are read beside YAML (spec.runs). Malformed YAML raises BadInput with the line."""
    if len(text) > MAX_FILE_BYTES:
        raise BadInput(f"{source}: {len(text)} characters; a spec or catalogue holds at most {MAX_FILE_BYTES}")
    from .runs import put_back, take_runs

    try:
        reduced, runs = take_runs(text)
        data, node = _compose(reduced, source)
        if runs and not put_back(data, node, runs):
            data, node = _compose(text, source)  # a run inside a longer list: all of it YAML's
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line = f":{mark.line + 1}" if mark else ""
        problem = exc.problem or exc.context or "malformed YAML"
        raise BadInput(f"{source}{line}: malformed YAML: {problem}; fix the syntax") from None
    except yaml.YAMLError as exc:  # other YAML errors carry no mark
        raise BadInput(f"{source}: malformed YAML: {str(exc)[:200]}") from None
    except RecursionError:  # a very long chain of merges or aliases
        raise BadInput(f"{source}: nested too deeply to read; flatten the document") from None
    return data, node


def read_text_file(path: Path, what: str) -> str:
    """The text of a spec or catalogue file, at most MAX_FILE_BYTES, UTF-8; BadInput otherwise."""
    try:
        if not path.is_file():
            if path.is_symlink() and not path.exists():
                raise BadInput(f"{path}: a symbolic link that leads nowhere (or in a loop); give the {what} file itself")
            raise BadInput(f"{path}: no such {what} file" if not path.exists() else f"{path}: not a regular file")
        size = path.stat().st_size
        if size > MAX_FILE_BYTES:
            raise BadInput(f"{path}: {size} bytes; a {what} file holds at most {MAX_FILE_BYTES}")
        with open(path, "rb") as fh:
            raw = fh.read(MAX_FILE_BYTES + 1)
        if b"\0" in raw:
            raise BadInput(f"{path}: a binary file, not a YAML {what}")
        return raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise BadInput(f"{path}: not UTF-8 text (byte {exc.start}); save the {what} as UTF-8 YAML") from None
    except OSError as exc:
        raise BadInput(f"{str(path)[:200]}: cannot read the {what} ({exc.strerror or exc.__class__.__name__})") from None


def _line_of(node, path: tuple) -> int | None:
    """1-based line of the deepest node of the YAML tree that `path` reaches."""
    line = None
    for step in path:
        if node is None:
            break
        line = node.start_mark.line + 1
        if isinstance(node, yaml.MappingNode):
            nxt = None
            for k, v in node.value:
                if k.value == step:
                    line = k.start_mark.line + 1
                    nxt = v
                    break
            node = nxt
        elif isinstance(node, yaml.SequenceNode) and isinstance(step, int) and hasattr(node, "run_first_line"):
            return node.run_first_line + step + 1  # a point of a long run (spec.runs): one a line
        elif isinstance(node, yaml.SequenceNode) and isinstance(step, int) and step < len(node.value):
            node = node.value[step]
        else:
            node = None
    if node is not None:
        line = node.start_mark.line + 1
    return line


# Renamed keys ---------------------------------------------------------------------------------

#: Keys that earlier specs used, by the path of their section ("*" matches any list item):
#: the new key and why. An old key is bad input that names the new one.
#: Old keys: {(the path of the sections holding it, '*' for each list item, the key): (its new
#: name, why)}.
Renames = Mapping[tuple[tuple[str, ...], str], tuple[str, str]]

SPEC_RENAMES: Renames = {
    ((), "catalog"): ("catalogue", "one spelling"),
    (("indexer",), "index_angle_deg"): (
        "input_angle_deg", "beta, the input angle of one index, apart from cam.index_angle_deg, theta_h"),
    (("machining",), "cylinder"): ("barrel", "the book's name of the family"),
    # the groove of 11.1 is the cam's: its geometry moved to the cam section (kind: barrel)
    (("machining", "barrel"), "lift_mm"): ("cam.roller_pitch_radius_mm", "the lift is the cam's, 2 R_r sin(180/n)"),
    (("machining", "barrel"), "lift_angle_deg"): ("cam.index_angle_deg", "phi0 is theta_h, the cam angle of one index"),
    (("machining", "barrel"), "motion"): ("cam.motion", "the cam's motion law"),
    (("machining", "barrel"), "rollers"): ("cam.stops", "z, the turret's stations"),
    (("machining", "barrel"), "roller_pitch_radius_mm"): ("cam.roller_pitch_radius_mm", "R0 of the turret"),
    (("machining", "barrel"), "cam_diameter_mm"): ("cam.outer_radius_mm", "half the cam's diameter"),
    (("machining", "barrel"), "groove_width_mm"): ("cam.roller_radius_mm", "the groove is as wide as the roller"),
    (("machining", "barrel"), "groove_depth_mm"): ("cam.groove_depth_mm", "the cam's groove"),
}
CATALOGUE_RENAMES: Renames = {
    (("configurations", "*"), "index_angles_deg"): ("input_angles_deg", "beta, as indexer.input_angle_deg"),
}


def migrate(data: Any, node: yaml.Node | None, renames: Renames) -> tuple[Any, list[SpecProblem], list[SpecProblem]]:
    """(the data with each key of `renames` renamed in its own section read under its new name,
    the deprecations that say so, the problems: a key moved to another section, which a rename
    cannot carry, or a key given under both names). The data is copied where it changes."""
    import copy

    pure = {k: v for k, v in renames.items() if "." not in v[0]}
    deprecated = renamed_keys(data, node, pure)
    problems = renamed_keys(data, node, {k: v for k, v in renames.items() if k not in pure})
    if not deprecated:
        return data, [], problems
    data = copy.deepcopy(data)
    notes = []
    for (where, old), (new, why) in pure.items():
        for section, path in _sections(data, (), where):
            if not (isinstance(section, dict) and old in section):
                continue
            at = (*path, old)
            line = _line_of(node, at) if node is not None else None
            if new in section:
                problems.append(SpecProblem(_format_path(at), f"the former name of {new}, which is given too; keep one",
                                            line))
                continue
            items = list(section.items())
            section.clear()
            section.update((new if k == old else k, v) for k, v in items)
            notes.append(SpecProblem(_format_path(at), f"renamed {new} ({why}); read as {new} (camtool check --fix "
                                     "rewrites the file)", line))
    return data, sorted(notes, key=lambda p: p.line or 0), sorted(problems, key=lambda p: p.line or 0)


def _sections(value: Any, path: tuple, pattern: tuple[str, ...]) -> Iterator[tuple[Any, tuple]]:
    """The sections of `value` at `pattern` ('*' for each list item), with their paths."""
    if not pattern:
        yield value, path
        return
    head, rest = pattern[0], pattern[1:]
    if head == "*" and isinstance(value, list):
        for i, item in enumerate(value):
            yield from _sections(item, (*path, i), rest)
    elif isinstance(value, dict) and head in value:
        yield from _sections(value[head], (*path, head), rest)


def renamed_keys(data: Any, node: yaml.Node | None, renames: Renames) -> list[SpecProblem]:
    """A problem for each old key of `renames` in the parsed document `data`: renamed in its
    section, or moved to another one (a new name with a dot is a path from the top)."""
    out = []
    for (where, old), (new, why) in renames.items():
        for section, path in _sections(data, (), where):
            if isinstance(section, dict) and old in section:
                at = (*path, old)
                text = f"renamed {new} ({why}); write {new}" if "." not in new else f"now {new} ({why}); give it there"
                out.append(SpecProblem(_format_path(at), text, _line_of(node, at) if node is not None else None))
    return sorted(out, key=lambda p: p.line or 0)


# Validation errors ----------------------------------------------------------------------------


def _models_in(annotation) -> list[type[BaseModel]]:
    """The pydantic model classes an annotation can hold (through Optional, list, Union...)."""
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return [annotation]
    args = typing.get_args(annotation)
    registered = [a for a in args if isinstance(a, Registered)]
    if registered:  # a field of the kinds' sections (spec.model.Registered): the sections, not their base
        return [m for r in registered for m in r.models()]
    out = []
    for arg in args:
        out.extend(_models_in(arg))
    return out


def _walk(loc: tuple, root: type[BaseModel] = Spec) -> tuple[tuple, list[type[BaseModel]]]:
    """Split a pydantic error location into the data path (union tags removed) and the model
    candidates at its end, so that unknown keys can be matched against the valid ones."""
    candidates: list[type[BaseModel]] = [root]
    data_path = []
    for i, step in enumerate(loc):
        if isinstance(step, int):
            data_path.append(step)
            continue
        tagged = [m for m in candidates if m.__name__ == step or _tag_of(m) == step]
        if len(candidates) > 1 and tagged:  # a union's tag, even where a member has a field of that name
            candidates = tagged
            continue
        owners = [m for m in candidates if step in m.model_fields]
        if owners:
            data_path.append(step)
            if i < len(loc) - 1:
                candidates = _models_in(owners[0].model_fields[step].annotation)
        elif tagged:  # a union tag (body shape, element kind) or a class name: not part of the data
            candidates = tagged
        elif i == len(loc) - 1:
            data_path.append(step)
    return tuple(data_path), candidates


def _tag_of(model: type[BaseModel]) -> str | None:
    """The tag a union member is chosen by: its `union_tag`, or the Literal of its `shape` or
    `kind` field."""
    tag = getattr(model, "union_tag", None)
    if isinstance(tag, str):
        return tag
    for name in ("shape", "kind"):
        f = model.model_fields.get(name)
        args = typing.get_args(f.annotation) if f is not None else ()
        if len(args) == 1 and isinstance(args[0], str):
            return args[0]
    return None


def _format_path(path: tuple) -> str:
    out = ""
    for step in path:
        out += f"[{step}]" if isinstance(step, int) else (f".{step}" if out else str(step))
    return out


#: Longest piece of a wrong value that a message quotes.
MAX_SHOWN_CHARS = 60


def _non_finite_text(value) -> bool:
    """A string that reads as a non-finite float ("nan", "-inf", "1e400")."""
    try:
        return isinstance(value, str) and not math.isfinite(float(value))
    except ValueError:
        return False


def _message(err: Mapping[str, Any], candidates: list[type[BaseModel]]) -> str:
    kind = err["type"]
    ctx = err.get("ctx") or {}
    got = err.get("input")
    shown = repr(got) if not isinstance(got, (dict, list)) else type(got).__name__
    if len(shown) > MAX_SHOWN_CHARS:
        shown = shown[: MAX_SHOWN_CHARS - 1] + "…"
    bounds = {"greater_than": ">", "greater_than_equal": ">=", "less_than": "<", "less_than_equal": "<="}
    if kind in bounds:
        limit = next(iter(ctx.values()))
        field = next((step for step in reversed(err["loc"]) if isinstance(step, str)), "")
        return f"must be {bounds[kind]} {limit:g}{unit_of(field)}, got {shown}"
    if kind == "finite_number" or (kind == "float_parsing" and _non_finite_text(got)):
        return f"must be a finite number, got {shown}"
    if kind in ("float_parsing", "float_type"):
        return f"must be a number, got {shown}"
    if kind in ("int_parsing", "int_type", "int_from_float"):
        return f"must be a whole number, got {shown}"
    if kind == "missing":
        return "required; add it"
    if kind == "extra_forbidden":
        key = err["loc"][-1]
        valid = sorted({f for m in candidates for f in m.model_fields})
        close = difflib.get_close_matches(str(key), valid, n=1, cutoff=0.6)
        hint = f"did you mean {close[0]!r}?" if close else f"valid keys: {', '.join(valid)}"
        return f"unknown key; {hint}"
    if kind == "literal_error":
        return f"must be one of {ctx.get('expected')}, got {shown}"
    if kind in ("union_tag_invalid", "union_tag_not_found"):
        # a field discriminator is named as 'shape'; a function one as _cam_kind(): say "kind"
        key = str(ctx.get("discriminator", "tag")).strip("'")
        key = "kind" if key.endswith("()") else key
        if kind == "union_tag_not_found":
            return f"missing {key}; add it"
        return f"unknown {key} {ctx.get('tag')!r}; use one of {ctx.get('expected_tags')}"
    if kind in ("model_type", "dict_type", "model_attributes_type"):
        return f"must be a mapping of keys to values, got {shown}"
    if kind in ("list_type", "tuple_type"):
        return f"must be a list, got {shown}"
    if kind == "string_type":
        return f"must be text, got {shown}"
    if kind == "value_error":
        return str(ctx.get("error", err["msg"]))
    if kind in ("too_short", "too_long"):
        return err["msg"][0].lower() + err["msg"][1:]
    return err["msg"][0].lower() + err["msg"][1:]


def problems_from(exc: ValidationError, node: yaml.Node | None, root: type[BaseModel] = Spec) -> list[SpecProblem]:
    """One problem per validation error of a document validated against `root`."""
    out = []
    for err in exc.errors():
        path, candidates = _walk(tuple(err["loc"]), root)
        msg = _message(err, candidates)
        # a section's cross-field rule that blames one of its fields ("roller_radius_mm: ..."):
        # the field goes into the path, so that the line and the path point at it
        head, sep, rest = msg.partition(": ")
        if sep and err["type"] == "value_error" and any(head in m.model_fields for m in candidates):
            path, msg = (*path, head), rest
        out.append(SpecProblem(_format_path(path), msg, _line_of(node, path) if node is not None else None))
    return sorted(out, key=lambda p: p.line or 0)


# Entry points ---------------------------------------------------------------------------------


def validate(data: Any, source: str = "spec", node: yaml.Node | None = None, strict: bool = False) -> Spec:
    """Validate parsed YAML data into a Spec, or raise SpecInvalid listing every problem. A key
    renamed in its own section is read under its new name with a warning (`Spec.deprecations`;
    with `strict` a problem); a key moved to another section is a problem."""
    if data is None:
        raise SpecInvalid(source, [SpecProblem("", "empty spec; start with `name: ...` (see specs/)")])
    if not isinstance(data, dict):
        raise SpecInvalid(source, [SpecProblem("", "a spec must be a mapping of sections (name:, indexer:, ...)")])
    data, deprecated, old = migrate(data, node, SPEC_RENAMES)
    if old or (strict and deprecated):
        raise SpecInvalid(source, sorted(old + (deprecated if strict else []), key=lambda p: p.line or 0))
    try:
        spec = Spec.model_validate(data)
    except ValidationError as exc:
        raise SpecInvalid(source, problems_from(exc, node)) from None
    spec._deprecations = [p.render(source) for p in deprecated]
    return spec


def load_spec(path: str | Path, strict: bool = False) -> Spec:
    """Read and validate a spec file (`validate`). All failures raise BadInput (exit 2)."""
    path = Path(path)
    text = read_text_file(path, "spec")
    data, node = parse_yaml(text, str(path))
    return validate(data, str(path), node, strict)
