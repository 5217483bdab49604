"""Exceptions that map onto the documented exit codes.

| code | meaning                                                        |
|------|----------------------------------------------------------------|
| 0    | success                                                        |
| 1    | internal error (a bug: please report it)                       |
| 2    | bad input: spec, usage, a missing file or an unknown name      |
| 3    | the result fails a required check (infeasible, out of tolerance)|
"""

EXIT_OK = 0
EXIT_INTERNAL = 1
EXIT_BAD_INPUT = 2
EXIT_CHECK_FAILED = 3


class CamtoolError(Exception):
    """Base class of the errors the CLI reports as one line."""

    exit_code = EXIT_INTERNAL


class BadInput(CamtoolError):
    """The input (spec, option, file) is wrong; the message names the field and the fix."""

    exit_code = EXIT_BAD_INPUT


class CheckFailed(CamtoolError):
    """The computation ran, but the result fails a required check."""

    exit_code = EXIT_CHECK_FAILED


class ArtefactFailed(CamtoolError):
    """A sound design's artefact (its B-rep solid) could not be made: a limit of camtool's
    builder or of the CAD kernel, not of the design (exit 1, with the design's parameters)."""

    exit_code = EXIT_INTERNAL


class NonFiniteInCheck(CamtoolError):
    """A NaN or an infinity reached a required check: a bug (exit 1), because a comparison with
    NaN is false either way and the check would pass or fail for no reason."""

    exit_code = EXIT_INTERNAL


def checked(value: float, what: str, allow_inf: bool = False) -> float:
    """`value` for a required check to compare; raises NonFiniteInCheck for NaN (and for
    infinity unless `allow_inf`, where infinity has a meaning, such as no curvature at all)."""
    import math

    v = float(value)
    if math.isnan(v) or (math.isinf(v) and not allow_inf):
        raise NonFiniteInCheck(f"{what} is {v}: a non-finite value reached a required check")
    return v
