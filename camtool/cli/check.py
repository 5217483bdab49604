"""`camtool check`: validate design specs and list every problem with its field path."""

from __future__ import annotations

from typing import Any

import click

from .options import emit_json, json_option


def _spec_files(paths: tuple[str, ...]) -> list:
    from pathlib import Path

    files = []
    for p in map(Path, paths):
        files.extend(sorted(p.glob("*.yaml")) + sorted(p.glob("*.yml")) if p.is_dir() else [p])
    return files


@click.command()
@click.argument("specs", nargs=-1, required=True, type=click.Path(path_type=str))
@click.option("--strict", is_flag=True, help="A value beyond what an indexer plausibly has (a 40 m body, a "
              "5000 r/min input) or a renamed key makes the spec invalid instead of a warning.")
@click.option("--fix", is_flag=True, help="Rewrite each SPEC file with its renamed keys under their new names, "
              "keeping its comments and layout.")
@json_option
def check(specs: tuple[str, ...], strict: bool, fix: bool, as_json: bool) -> None:
    """Validate one or more SPEC files (or folders of *.yaml): the schema, and every rule that
    size, life, profile and gcode enforce as bad input (catalogue, timing, cam geometry,
    contour, machining plan), without their heavy work.

    Every error is listed with its file line and field path, for example
    `spec.yaml:14: load.bodies[1].mass_kg: must be > 0, got -3`. A value that is valid but
    implausible for an indexer (a diameter over 10 m, a mass over 100 t, an input over
    3000 r/min), and a key of an earlier spec read under its new name, are warnings naming the
    field (errors with --strict); --fix rewrites the renamed keys in the file.
    Exits 2 if any spec is invalid.

    \b
    Example:
      camtool check specs/book-5.12-ex1.yaml
      camtool check specs/
    """
    from pathlib import Path

    from ..api.preflight import preflight
    from ..errors import BadInput
    from ..spec import SpecInvalid, load_spec
    from ..spec.fix import fix_renamed
    from ..spec.plausible import implausible

    results = []
    for path in _spec_files(specs):
        entry: dict[str, Any] = {"spec": str(path), "valid": True, "name": None, "sections": [], "problems": [],
                                 "warnings": []}
        try:
            if fix:
                entry["fixed"] = fix_renamed(path)
            spec = load_spec(path, strict=strict)
            entry["name"] = spec.name
            entry["sections"] = [k for k, v in spec if v is not None and k != "name"]
            found = preflight(spec, Path(path).parent)
            entry["warnings"] = spec.deprecations + [f"{path}: {w}" for w in implausible(spec)]
            if strict:
                found, entry["warnings"] = found + [w.split(": ", 1)[1] for w in entry["warnings"]], []  # implausible only
            if found:
                entry["valid"] = False
                entry["problems"] = [
                    {"line": None, "path": "", "message": msg,
                     "text": msg if msg.startswith(str(path)) else f"{path}: {msg}"}
                    for msg in found
                ]
        except SpecInvalid as exc:
            entry["valid"] = False
            entry["problems"] = [
                {"line": p.line, "path": p.path, "message": p.message, "text": p.render(str(path))}
                for p in exc.problems
            ]
        except BadInput as exc:
            entry["valid"] = False
            entry["problems"] = [{"line": None, "path": "", "message": str(exc), "text": str(exc)}]
        results.append(entry)
    if not results:
        raise BadInput(f"{', '.join(specs)}: no *.yaml spec files found")

    if as_json:
        emit_json({"valid": all(r["valid"] for r in results), "specs": results})
    else:
        for r in results:
            for f in r.get("fixed", []):
                click.echo(f"fixed {r['spec']}: {f}", err=True)
            for w in r["warnings"]:
                click.echo(f"warning: {w}", err=True)
            if r["valid"]:
                click.echo(f"ok  {r['spec']}  ({r['name']}: {', '.join(r['sections']) or 'no sections'})")
            else:
                for p in r["problems"]:
                    click.echo(p["text"], err=True)
    if not all(r["valid"] for r in results):
        raise click.exceptions.Exit(2)
