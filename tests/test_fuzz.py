"""The fuzz suite (issue 12 section 8): mutated bundled specs through the CLI entry point,
in-process, with a bounded number of examples. The property: exit 0, 2 or 3, never 1 and
never a traceback; no file left after a non-zero exit; every number in the JSON finite; and
no case runs past its time limit. tools/fuzz.py runs the same cases by the thousand."""

import signal
from contextlib import contextmanager

import pytest

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import fuzzlib

#: Seconds one case may take here (a valid spec's slowest command is well under it).
CASE_TIMEOUT_S = 60


class _Hang(Exception):
    pass


@contextmanager
def time_limit(seconds: int):
    def stop(signum, frame):
        raise _Hang(f"the case ran past {seconds} s")

    previous = signal.signal(signal.SIGALRM, stop)
    signal.alarm(seconds)
    try:
        yield
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, previous)


@settings(max_examples=60, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@pytest.mark.slow
@given(st.integers(min_value=0, max_value=2**31 - 1))
def test_mutated_specs_keep_the_contract(tmp_path, seed):
    case = fuzzlib.make_case(seed)
    with time_limit(CASE_TIMEOUT_S):
        outcome = fuzzlib.run_case(case, tmp_path / "case")
    assert outcome.problems(case) == [], (seed, case.argv("s.yaml", "out"), outcome.signature())


@pytest.mark.slow
def test_the_cases_reach_every_command_and_both_outcomes(tmp_path):
    """The mutations are not all rejected at once: across a few dozen seeds every command runs,
    and some cases pass validation (exit 0 or 3) while others are bad input (exit 2)."""
    commands, codes = set(), set()
    for seed in range(40):
        case = fuzzlib.make_case(seed)
        commands.add(case.command)
        with time_limit(CASE_TIMEOUT_S):
            codes.add(fuzzlib.run_case(case, tmp_path / "case").code)
    assert commands == {"size", "life", "profile", "gcode", "check"}
    assert 2 in codes and codes & {0, 3}


#: Seeds that once broke the contract, kept as regression cases: a law parameter named "name"
#: (959), a groove wall that crosses itself and a geometry library's exception (309, 2186), an
#: index angle of 3 deg with no flank in contact (9647, 11073), an infeasible design's infinite
#: radius printed through its JSON null (300243, 303754).
FOUND = [309, 959, 1086, 2186, 2869, 9647, 11073, 300243, 303754]


@pytest.mark.slow
@pytest.mark.parametrize("seed", FOUND)
def test_seeds_that_once_failed(tmp_path, seed):
    case = fuzzlib.make_case(seed)
    with time_limit(CASE_TIMEOUT_S):
        outcome = fuzzlib.run_case(case, tmp_path / "case")
    assert outcome.problems(case) == [], (seed, outcome.signature())
