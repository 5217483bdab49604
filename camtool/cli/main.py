"""`camtool`: the command group, lazy command loading and the exit-code contract.

Exit codes: 0 success; 1 internal error; 2 bad input (spec, usage); 3 a required check failed;
130 Ctrl-C, 141 the output's reader went away, 143 SIGTERM.
"""

from __future__ import annotations

import importlib
import os
import signal
import sys
import traceback
from collections.abc import Sequence
from typing import Any

import click

from .. import __version__
from ..errors import EXIT_BAD_INPUT, EXIT_INTERNAL, CamtoolError

EXIT_INTERRUPTED = 130  # Ctrl-C, as shells report SIGINT
EXIT_TERMINATED = 143  # SIGTERM
EXIT_BROKEN_PIPE = 141  # the reader of the output went away (`camtool ... | head`), as shells report SIGPIPE

# name -> (module, function); modules are imported only when the command is listed or run
COMMANDS = {
    "analyze": ("camtool.cli.analyze", "analyze"),
    "batch": ("camtool.cli.batch", "batch"),
    "check": ("camtool.cli.check", "check"),
    "gcode": ("camtool.cli.gcode", "gcode"),
    "laws": ("camtool.cli.laws", "laws"),
    "life": ("camtool.cli.life", "life"),
    "profile": ("camtool.cli.profile", "profile"),
    "schema": ("camtool.cli.schema", "schema"),
    "servo": ("camtool.cli.servo", "servo"),
    "size": ("camtool.cli.size", "size"),
    "sweep": ("camtool.cli.sweep", "sweep"),
}


class CamtoolGroup(click.Group):
    """Loads commands on demand and turns camtool errors into one-line messages."""

    def main(self, args: Sequence[str] | None = None, prog_name: str | None = None,  # type: ignore[override]
             complete_var: str | None = None, standalone_mode: bool = True, **extra: Any) -> int:
        """click's main, with usage errors on one line (exit 2) like every other bad input."""
        try:
            rv = super().main(args, prog_name, complete_var, standalone_mode=False, **extra)
        except click.exceptions.UsageError as exc:
            where = exc.ctx.command_path if exc.ctx is not None else "camtool"
            click.echo(f"{where}: error: {one_line(exc.format_message())} (see '{where} --help')", err=True)
            rv = exc.exit_code
        except click.exceptions.Abort:
            click.echo("camtool: interrupted; nothing was written", err=True)
            rv = EXIT_INTERRUPTED
        except BrokenPipeError:
            rv = _pipe_closed()
        except click.ClickException as exc:
            click.echo(f"camtool: error: {one_line(exc.format_message())}", err=True)
            rv = exc.exit_code
        code = rv if isinstance(rv, int) else 0
        if standalone_mode:
            sys.exit(code)
        return code

    def list_commands(self, ctx: click.Context) -> list[str]:
        return sorted(COMMANDS)

    def get_command(self, ctx: click.Context, name: str) -> click.Command | None:
        if name not in COMMANDS:
            return None
        module, attr = COMMANDS[name]
        return getattr(importlib.import_module(module), attr)

    def invoke(self, ctx: click.Context) -> Any:
        previous = signal.signal(signal.SIGTERM, _terminate) if _main_thread() else None
        from .. import progress

        words = [*getattr(ctx, "_protected_args", []), *ctx.args]  # the subcommand and its words, not yet parsed
        progress.enable(progress.wanted("--json" in words))
        try:
            return super().invoke(ctx)
        except (click.exceptions.Exit, click.exceptions.Abort, click.ClickException):
            raise
        except KeyboardInterrupt:
            click.echo("camtool: interrupted; nothing was written", err=True)
            ctx.exit(EXIT_INTERRUPTED)
        except Terminated:
            click.echo("camtool: terminated; nothing was written", err=True)
            ctx.exit(EXIT_TERMINATED)
        except BrokenPipeError:
            ctx.exit(_pipe_closed())
        except CamtoolError as exc:
            click.echo(f"camtool: error: {one_line(str(exc))}", err=True)
            ctx.exit(exc.exit_code)
        except PermissionError as exc:
            click.echo(f"camtool: error: {exc.filename or 'a file'}: permission denied", err=True)
            ctx.exit(EXIT_BAD_INPUT)
        except Exception as exc:  # a bug: say so in one line, traceback on request
            if os.environ.get("CAMTOOL_DEBUG"):
                traceback.print_exc()
            click.echo(
                f"camtool: internal error: {exc.__class__.__name__}: {one_line(str(exc))} "
                "(please report it; set CAMTOOL_DEBUG=1 for the traceback)",
                err=True,
            )
            ctx.exit(EXIT_INTERNAL)
        finally:
            if previous is not None:
                signal.signal(signal.SIGTERM, previous)


def _pipe_closed() -> int:
    """Standard output or error was closed by its reader: nothing more can be said, so both go to
    the null device (Python would otherwise complain when it flushes them at exit)."""
    for stream in (sys.stdout, sys.stderr):
        try:
            null = os.open(os.devnull, os.O_WRONLY)
            os.dup2(null, stream.fileno())
            os.close(null)
        except (OSError, ValueError):
            pass  # not a real file descriptor (a test runner's buffer)
    return EXIT_BROKEN_PIPE


class Terminated(BaseException):
    """SIGTERM, raised where the program is, so that every temporary file is removed on the way out."""


def _terminate(signum, frame):
    raise Terminated()


def _main_thread() -> bool:
    import threading

    return threading.current_thread() is threading.main_thread()


#: Longest message camtool prints for an error: a huge value in a spec is cut, not echoed whole.
MAX_MESSAGE_CHARS = 500


def one_line(text: str) -> str:
    """An error message on one line, at most MAX_MESSAGE_CHARS long."""
    text = " ".join(str(text).split())
    return text if len(text) <= MAX_MESSAGE_CHARS else text[: MAX_MESSAGE_CHARS - 1] + "…"


@click.group(cls=CamtoolGroup, context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(__version__, "--version", prog_name="camtool")
def cli() -> None:
    """camtool: size, design and program cam-driven precision indexers.

    Every command reads one YAML design spec (see specs/ and `camtool schema`), computes in SI
    and prints a table, or one JSON object with --json.

    \b
    Exit codes: 0 success, 1 internal error, 2 bad input (spec or usage),
                3 the result fails a required check.

    \b
    Example:
      camtool size specs/book-5.12-ex1.yaml
      camtool laws --json
    """


def main(argv: Sequence[str] | None = None) -> None:
    """Console-script entry point. A camtool process runs BLAS on one thread unless
    OPENBLAS_NUM_THREADS says otherwise: its matrices are small (the arc spline pins its own to
    one thread in any case), and the threads OpenBLAS starts with numpy and again with SciPy
    cost some 0.2 s of CPU a command while they wait (docs/performance.md)."""
    if "numpy" not in sys.modules:  # OpenBLAS reads the variable when it loads
        os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
    sys.exit(cli.main(args=argv, prog_name="camtool", standalone_mode=True))


if __name__ == "__main__":  # pragma: no cover
    main()
