"""The design spec: validation, error paths with line numbers, YAML pitfalls."""

import pytest

from camtool.errors import BadInput
from camtool.motion.laws import law_of
from camtool.spec import SpecInvalid, load_spec, validate
from camtool.spec.load import parse_yaml
from conftest import SPECS

GOOD = """\
name: demo
indexer:
  kind: parallel
  stops: 6
  input_angle_deg: 150
  motion: {law: msc, F: 0.3333}
timing: {index_time_s: 0.21, dwell_time_s: 0.29}
load:
  bodies:
    - {shape: disc, mass_kg: 31, diameter_m: 0.5}
    - {shape: point, mass_kg: 1, radius_m: 0.2, count: 6}
life_h: 16000
"""


def problems(text):
    data, node = parse_yaml(text, "t.yaml")
    with pytest.raises(SpecInvalid) as info:
        validate(data, "t.yaml", node)
    return [p.render("t.yaml") for p in info.value.problems]


def test_good_spec():
    data, node = parse_yaml(GOOD, "t.yaml")
    spec = validate(data, "t.yaml", node)
    assert spec.indexer.stops == 6
    assert spec.load.bodies[1].count == 6
    assert law_of(spec.indexer.motion).params == {"F": 0.3333}


@pytest.mark.parametrize("path", sorted(SPECS.glob("*.yaml")), ids=lambda p: p.name)
def test_bundled_specs_valid(path):
    """Every bundled spec loads with its name and every section it writes, and has a job to run."""
    import yaml

    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    spec = load_spec(path)
    assert spec.name == data["name"]
    assert [k for k in data if getattr(spec, k, None) is None] == []
    assert spec.jobs() and set(spec.jobs()) <= set(spec.JOB_SECTIONS)


def test_misspelt_key_names_path_and_suggestion():
    (msg,) = problems(GOOD.replace("mass_kg: 31", "mas_kg: 31", 1).replace("{shape: disc, ", "{shape: disc, mass_kg: 1, "))
    assert msg == "t.yaml:10: load.bodies[0].mas_kg: unknown key; did you mean 'mass_kg'?"


def test_negative_mass():
    (msg,) = problems(GOOD.replace("mass_kg: 1,", "mass_kg: -1,"))
    assert msg == "t.yaml:11: load.bodies[1].mass_kg: must be > 0 kg, got -1"


def test_word_for_number():
    (msg,) = problems(GOOD.replace("stops: 6", "stops: six"))
    assert msg == "t.yaml:4: indexer.stops: must be a whole number, got 'six'"


def test_unknown_top_level_section():
    (msg,) = problems(GOOD + "lfe_h: 3\n")
    assert "lfe_h: unknown key; did you mean 'life_h'?" in msg


def test_every_error_is_reported():
    bad = GOOD.replace("stops: 6", "stops: 0").replace("life_h: 16000", "life_h: -5").replace("diameter_m: 0.5", "diameter_m: x")
    msgs = problems(bad)
    assert len(msgs) == 3
    assert [m.split(": ")[1] for m in msgs] == ["indexer.stops", "load.bodies[0].diameter_m", "life_h"]


def test_index_angle_must_be_below_360():
    (msg,) = problems(GOOD.replace("input_angle_deg: 150", "input_angle_deg: 360"))
    assert "indexer.input_angle_deg: must be < 360" in msg


def test_unknown_body_shape():
    (msg,) = problems(GOOD.replace("shape: disc", "shape: dsc"))
    assert "load.bodies[0]: unknown shape 'dsc'" in msg


def test_body_missing_dimension():
    (msg,) = problems(GOOD.replace(", diameter_m: 0.5", ""))
    assert msg.endswith("load.bodies[0].diameter_m: required; add it")


def test_motion_law_parameter():
    (msg,) = problems(GOOD.replace("F: 0.3333", "G: 0.3"))
    assert "indexer.motion: law 'msc' has no parameter 'G'; it takes F" in msg


def test_ring_geometry():
    (msg,) = problems(GOOD.replace("{shape: disc, mass_kg: 31, diameter_m: 0.5}",
                                    "{shape: ring, mass_kg: 31, outer_diameter_m: 0.5, inner_diameter_m: 0.6}"))
    assert "inner_diameter_m must be smaller than outer_diameter_m" in msg


def test_oscillator_needs_stroke():
    (msg,) = problems(GOOD.replace("kind: parallel", "kind: oscillator"))
    assert "an oscillator needs stroke_deg" in msg


def test_duplicate_key_is_an_error():
    with pytest.raises(BadInput, match=r"t.yaml:5: malformed YAML: duplicate key 'stops' \(first on line 4\)"):
        parse_yaml(GOOD.replace("stops: 6\n", "stops: 6\n  stops: 8\n"), "t.yaml")


def test_malformed_yaml_gives_line():
    with pytest.raises(BadInput, match=r"t.yaml:\d+: malformed YAML"):
        parse_yaml("name: x\nindexer: [1, 2\n", "t.yaml")


def test_empty_and_non_mapping():
    with pytest.raises(SpecInvalid, match="empty spec"):
        validate(None, "t.yaml")
    with pytest.raises(SpecInvalid, match="must be a mapping"):
        validate([1, 2], "t.yaml")


def test_missing_file(tmp_path):
    with pytest.raises(BadInput, match="no such spec file"):
        load_spec(tmp_path / "none.yaml")


def test_require_names_missing_section():
    data, node = parse_yaml(GOOD, "t.yaml")
    spec = validate(data, "t.yaml", node)
    with pytest.raises(BadInput, match=r"cam: missing section; `camtool profile` needs it"):
        spec.require("cam", command="profile")
    indexer, timing = spec.require("indexer", "timing", command="size")
    assert indexer.stops == 6 and timing.index_time_s == 0.21


def test_machining_contour_sources():
    base = "name: m\nmachining:\n  cutter_diameter_mm: 16\n  contour: {%s}\n"
    cam = SPECS.joinpath("parallel-4stop.yaml").read_text().split("\ncam:\n", 1)[1]
    data, _ = parse_yaml(base % "source: cam1" + "cam:\n" + cam, "t")
    assert validate(data).machining.contour.source == "cam1"
    # a plate of the spec's cam needs a parallel cam
    assert "cam1 is a plate of a parallel cam" in problems(base % "source: cam1")[0]
    msgs = problems(base % "source: cam1, points: [[0, 0], [1, 0], [1, 1]]")
    assert "give exactly one of source, points or elements" in msgs[0]
    data, _ = parse_yaml(base % "start: [0, 0], elements: [{to: [1, 0]}, {to: [0, 0], center: [0.5, 0], dir: cw}]", "t")
    elements = validate(data).machining.contour.elements
    assert type(elements[0]).__name__ == "LineTo" and type(elements[1]).__name__ == "ArcTo"


# non-finite numbers (issue 11 item 6) ---------------------------------------------------------

NON_FINITE = [".nan", ".inf", "-.inf", '"nan"', '"inf"', '"-Infinity"', "1e400"]


@pytest.mark.parametrize("value", NON_FINITE)
@pytest.mark.parametrize(
    "spec,old,command,field",
    [
        ("book-5.12-ex1.yaml", "force_N: 70", "size", "load.external_dwell.force_N"),
        ("rotary-table-life.yaml", "cam_radius_mm: 40", "life", "life.contact.cam_radius_mm"),
        ("book-11.1-barrel-cam.yaml", "groove_tolerance_mm: [0.020, 0.053]", "gcode",
         "machining.barrel.groove_tolerance_mm[0]"),
        ("parallel-4stop.yaml", "center_distance_mm: 100", "profile", "cam.center_distance_mm"),
    ],
)
def test_non_finite_numbers_are_bad_input(runner, cli, tmp_path, spec, old, command, field, value):
    """A NaN or an infinity in any field is refused, naming the field: it would make a required
    check pass or fail for the wrong reason (a NaN Hertz pressure 'exceeds' the allowable, a NaN
    torque drops out of max(), a NaN tolerance lets any groove through)."""
    text = (SPECS / spec).read_text()
    assert old in text
    key = old.split(":")[0]
    new = f"{key}: [{value}, 0.053]" if old.endswith("]") else f"{key}: {value}"
    path = tmp_path / "s.yaml"
    path.write_text(text.replace(old, new))
    for args in ([command, str(path)], ["check", str(path)]):
        r = runner.invoke(cli, args)
        assert r.exit_code == 2, (args, r.output)
        assert f"{field}: must be a finite number" in r.output


def test_checked_refuses_non_finite():
    from camtool.errors import NonFiniteInCheck, checked

    assert checked(2.5, "x") == 2.5 and checked(float("inf"), "x", allow_inf=True) == float("inf")
    for bad in (float("nan"), float("inf"), float("-inf")):
        with pytest.raises(NonFiniteInCheck, match="x is"):
            checked(bad, "x")
    with pytest.raises(NonFiniteInCheck):
        checked(float("nan"), "x", allow_inf=True)


@pytest.mark.parametrize(
    "old,new,where",
    [
        ("catalogue: cf3", "catalog: cf3", "catalog: renamed catalogue"),
        ("  input_angle_deg: 150", "  index_angle_deg: 150", "indexer.index_angle_deg: renamed input_angle_deg"),
    ],
)
def test_old_keys_are_read_under_their_new_names_with_a_warning(runner, cli, tmp_path, old, new, where):
    """A key of an earlier spec, renamed in its own section, is read under its new name with a
    warning naming it at its line, so that a spec that worked last month still works (issue
    'products'); `check --strict` refuses it; `check --fix` rewrites that key alone, to the
    character."""
    import json

    text = (SPECS / "book-5.12-ex1.yaml").read_text()
    assert old in text
    spec = tmp_path / "s.yaml"
    spec.write_text(text.replace(old, new))
    line = 1 + text.split(old)[0].count("\n")
    r = runner.invoke(cli, ["size", str(spec), "--json"])
    assert r.exit_code == 0, r.output
    warning = json.loads(r.output)["warnings"][0]
    assert warning.startswith(f"{spec}:{line}: {where}") and "check --fix" in warning
    assert json.loads(r.output)["selection"] == json.loads(runner.invoke(cli, ["size", str(SPECS / "book-5.12-ex1.yaml"), "--json"]).output)["selection"]
    assert runner.invoke(cli, ["check", str(spec)]).exit_code == 0
    strict = runner.invoke(cli, ["check", "--strict", str(spec)])
    assert strict.exit_code == 2 and f"s.yaml:{line}: {where}" in strict.output
    fixed = runner.invoke(cli, ["check", "--fix", str(spec)])
    assert fixed.exit_code == 0 and "fixed" in fixed.output
    after = spec.read_text().splitlines()
    assert after == [ln.replace(new.strip(), old.strip()) if i == line - 1 else ln
                     for i, ln in enumerate(text.replace(old, new).splitlines())]
    assert not load_spec(spec).deprecations


def test_a_key_under_both_its_names_is_refused(runner, cli, tmp_path):
    text = (SPECS / "book-5.12-ex1.yaml").read_text().replace("catalogue: cf3", "catalogue: cf3\ncatalog: cf3")
    spec = tmp_path / "s.yaml"
    spec.write_text(text)
    r = runner.invoke(cli, ["size", str(spec)])
    assert r.exit_code == 2 and "catalog: the former name of catalogue, which is given too" in r.output


def test_old_barrel_key_is_read_as_the_new_one(runner, cli, tmp_path):
    text = (SPECS / "book-11.1-barrel-cam.yaml").read_text().replace("  barrel:\n", "  cylinder:\n")
    spec = tmp_path / "s.yaml"
    spec.write_text(text)
    r = runner.invoke(cli, ["gcode", str(spec), "-o", str(tmp_path / "p.bk")])
    assert r.exit_code == 0 and "machining.cylinder: renamed barrel" in r.output, r.output


def test_cam_and_machining_branch_by_kind():
    """cam is a union on kind (parallel, barrel, roller_gear); machining is a plate job
    or a barrel cam's groove, each with only its own fields."""
    from camtool.spec.model import BarrelCam, BarrelMachining, ParallelCam, PlateMachining

    assert isinstance(load_spec(SPECS / "parallel-4stop.yaml").cam, ParallelCam)
    assert isinstance(load_spec(SPECS / "book-11.2-example1.yaml").machining, PlateMachining)
    assert isinstance(load_spec(SPECS / "book-11.1-barrel-cam.yaml").machining, BarrelMachining)
    assert isinstance(load_spec(SPECS / "barrel-6stop.yaml").cam, BarrelCam)
    s = validate({"name": "r", "cam": {"kind": "roller_gear", "stops": 8, "index_angle_deg": 120, "center_distance_mm": 130,
                                       "roller_pitch_radius_mm": 65, "roller_radius_mm": 12, "roller_length_mm": 14}})
    assert not hasattr(s.cam, "effective_radius_mm") and not hasattr(s.cam, "cam_rotation")
    with pytest.raises(BadInput, match=r"cam\.rollers_per_index: unknown key"):
        barrel = load_spec(SPECS / "barrel-6stop.yaml").cam.model_dump()
        validate({"name": "b", "cam": {**barrel, "rollers_per_index": 2}})
    with pytest.raises(BadInput, match=r"machining\.fit: unknown key"):
        data = load_spec(SPECS / "book-11.1-barrel-cam.yaml").model_dump(exclude_none=True)
        data["machining"]["fit"] = "biarc"
        validate(data)


def test_every_field_is_documented_with_its_unit():
    """`camtool schema` documents every field of every section: a description, and the unit the
    field's name carries."""
    from camtool.spec.model import Spec, unit_of

    schema = Spec.model_json_schema()
    sections = [schema, *schema["$defs"].values()]
    undocumented = [(s.get("title"), n) for s in sections for n, p in s.get("properties", {}).items()
                    if not p.get("description")]
    assert undocumented == []
    no_unit = [(s.get("title"), n) for s in sections for n, p in s.get("properties", {}).items()
               if unit_of(n) and unit_of(n).strip() not in p["description"]]
    assert no_unit == []


def test_an_implausible_value_warns_naming_its_field_and_strict_refuses_it(tmp_path):
    """A 40 m disc is valid (the model's ranges bound the numerics) but no indexer's load: size and
    check warn naming the field and the likely slip; --strict makes it bad input (issue 'products')."""
    from click.testing import CliRunner

    from camtool import api
    from camtool.cli.main import cli
    from camtool.errors import BadInput

    path = tmp_path / "big.yaml"
    path.write_text((SPECS / "book-5.12-ex1.yaml").read_text().replace("diameter_m: 0.5}", "diameter_m: 40}"))
    r = api.size(path)
    assert r.warnings[0].startswith("load.bodies[0].diameter_m = 40 m is over 10 m") and "mm written as m" in r.warnings[0]
    assert r.to_dict()["warnings"][0] == r.warnings[0]
    with pytest.raises(BadInput, match=r"load.bodies\[0\].diameter_m = 40 m"):
        api.size(path, strict=True)
    ok = CliRunner().invoke(cli, ["check", str(path)])
    assert ok.exit_code == 0 and "warning:" in ok.output and "diameter_m = 40 m" in ok.output
    strict = CliRunner().invoke(cli, ["check", "--strict", str(path)])
    assert strict.exit_code == 2 and "diameter_m = 40 m" in strict.output
    # the bundled specs are all plausible
    assert "implausible" not in CliRunner().invoke(cli, ["check", str(SPECS)]).output


@pytest.mark.parametrize("old, new, message", [
    ("stops: 6 ", "stops: true ", "indexer.stops: must be a whole number, got true"),
    ("index_time_s: 0.21", "index_time_s: false", "timing.index_time_s: must be a number, got false"),
    ("mass_kg: 31,", 'mass_kg: "31",', "load.bodies[0].mass_kg: must be a number, got the text '31'"),
    ("life_h: 16000", "life_h: '16000'", "life_h: must be a number, got the text '16000'"),
])
def test_numbers_are_numbers_as_written(tmp_path, old, new, message):
    """A boolean or a quoted number in a number field is refused, naming the field (pydantic
    would read true as 1 and "31" as 31 unseen; issue 'products'); a fraction field still takes
    "1/6", and a plain 1e-3 (text to YAML 1.1) is a number."""
    from click.testing import CliRunner

    from camtool.cli.main import cli

    text = (SPECS / "book-5.12-ex1.yaml").read_text()
    assert old in text
    path = tmp_path / "s.yaml"
    path.write_text(text.replace(old, new))
    r = CliRunner().invoke(cli, ["check", str(path)])
    assert r.exit_code == 2 and message in r.output and len(r.output.strip().splitlines()) == 1, r.output
    path.write_text(text.replace("ratio: 1 ", "ratio: 1/6 ").replace("index_time_s: 0.21", "index_time_s: 21e-2"))
    assert load_spec(path).timing.index_time_s == pytest.approx(0.21) and load_spec(path).load.ratio == pytest.approx(1 / 6)


def test_a_mapping_as_pyyaml_gives_it_keeps_its_exponent_numbers():
    """Through the library a mapping from yaml.safe_load (YAML 1.1: 21e-2 is the text "21e-2")
    is read as before: only a number quoted in a spec file is refused."""
    import yaml

    from camtool.spec.load import validate

    data = yaml.safe_load((SPECS / "book-5.12-ex1.yaml").read_text().replace("index_time_s: 0.21", "index_time_s: 21e-2"))
    assert isinstance(data["timing"]["index_time_s"], str)
    assert validate(data, "spec").timing.index_time_s == pytest.approx(0.21)


def _shown(path) -> str:
    """A path as camtool's messages name it: load.bodies[0].mass_kg."""
    out = ""
    for p in path:
        out += f"[{p}]" if isinstance(p, int) else (f".{p}" if out else p)
    return out


def test_every_number_field_of_every_bundled_spec_refuses_a_boolean_and_a_quoted_number(tmp_path):
    """The rule behind the issue's fuzz finding (8 booleans and quoted numbers passed through
    check), over every number of every bundled spec, in lists and choices too: written as true,
    as false and as the number in quotes, the file is refused (BadInput) naming that field. (A
    fraction field still takes the text of a fraction, "1/6": test_numbers_are_numbers_as_written.)"""
    import yaml

    from fuzzlib import _paths, _set

    from camtool.errors import BadInput

    checked = 0
    for spec in sorted(SPECS.glob("*.yaml")):
        data = yaml.safe_load(spec.read_text())
        numbers = [(path, v) for path, v in _paths(data) if isinstance(v, (int, float)) and not isinstance(v, bool)]
        for path, original in numbers:
            for value, written in ((True, "true"), (False, "false"), (str(original), repr(str(original)))):
                _set(data, path, value)
                target = tmp_path / spec.name
                target.write_text(yaml.safe_dump(data, sort_keys=False))
                with pytest.raises(BadInput) as caught:
                    load_spec(target)
                assert _shown(path) in str(caught.value), (spec.name, path, written, str(caught.value))
                checked += 1
            _set(data, path, original)
    assert checked > 500
