"""`camtool schema`: the JSON Schema of the design spec, for editor completion and validation."""

from __future__ import annotations

import click

from .options import emit_json


@click.command()
def schema() -> None:
    """Print the JSON Schema of the design spec on stdout.

    Point your editor's YAML language server at it to get completion and validation,
    e.g. with a first line `# yaml-language-server: $schema=camtool-spec.schema.json`.

    \b
    Example:
      camtool schema > camtool-spec.schema.json
    """
    from .. import __version__
    from ..api import spec_schema

    doc = {
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "$comment": f"camtool {__version__} design spec",
        **spec_schema(),
    }
    emit_json(doc)
