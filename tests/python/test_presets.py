"""The presets: one table in the core (params.hpp) of what each sets and what it is for, which
the docs, `acoga params`, `acoga plan --help` and plan's docstring print; `plain` is the
thesis's planners with only what makes them arrive on real maps."""

import pytest

import acoga
from acoga.cli.main import PRESETS_HEADING, main, presets_help, presets_markdown
from conftest import BENCHMARKS, REPO

# What plain takes from the default over the thesis's values, and the improvement steps it
# leaves off (params.hpp).
ARRIVAL = ("beta", "walk_limit")
STEPS_OFF = {"shortcut": "off", "taut": "off", "taut_window": 0, "relay": 0}


def test_presets_are_the_core_s_table_in_its_order():
    table = acoga.presets()
    assert tuple(p.name for p in table) == acoga.PRESETS == tuple(acoga._core.PRESETS)
    assert all(p.adds and p.purpose for p in table)
    for p in acoga.parameters():
        assert list(p.presets) == list(acoga.PRESETS)
        assert (p.presets["default"], p.presets["thesis"]) == (p.default, p.thesis)


def test_plain_is_the_thesis_with_only_what_makes_the_planners_arrive():
    default, thesis, plain = (acoga.resolve_params(p) for p in ("default", "thesis", "plain"))
    differ = {k for k in plain if plain[k] != thesis[k]}
    assert differ == {*ARRIVAL, "dead_end"}
    assert all(plain[k] == default[k] for k in ARRIVAL) and plain["dead_end"] == "backtrack"
    assert {k: plain[k] for k in STEPS_OFF} == STEPS_OFF


def test_plain_s_records_differ_from_the_default_s():
    grid = acoga.Grid.from_file(REPO / "maps" / "map04.map")
    for algorithm in acoga.ALGORITHMS:
        d, p = (acoga.plan(grid, 1, 100, algorithm, seed=3, diagonal="always", preset=name).to_dict()
                for name in ("default", "plain"))
        assert d["param_relay"] == 256 and p["param_relay"] == 0
        # The runs themselves differ, not only the parameters they record.
        assert d["history"] != p["history"], algorithm


def test_plain_arrives_on_a_ros_map_in_metres():
    m = acoga.load_map(BENCHMARKS / "ros" / "nav2_system_tests" / "map_circular.yaml").inflated(0.2)
    start, goal = m.info.serial_at(-2, -0.5), m.info.serial_at(1.8, 0.6)
    for algorithm in acoga.ALGORITHMS:
        r = acoga.plan(m.grid, start, goal, algorithm, seed=0, diagonal="only_when_no_obstacle", preset="plain")
        assert r.status == "solved" and r.length >= r.optimal_length - 1e-9, algorithm


def test_an_unknown_preset_names_every_known_one():
    with pytest.raises(acoga.Error, match="unknown preset 'fast' \\(known: default, thesis, plain\\)"):
        acoga.resolve_params("fast")


def test_the_docs_and_the_readme_hold_the_table():
    table = presets_markdown()
    assert table.count("\n") == 1 + len(acoga.PRESETS)
    for page in (REPO / "README.md", REPO / "docs" / "parameters.md"):
        assert table in page.read_text(), f"regenerate {page.name}'s preset table with `acoga params --markdown`"


def test_plan_s_docstring_and_help_and_params_say_what_each_preset_sets(capsys):
    for p in acoga.presets():
        assert f"``{p.name}``: {p.adds}" in acoga.plan.__doc__ and p.purpose in acoga.plan_many.__doc__
    with pytest.raises(SystemExit):
        main(["plan", "--help"])
    helptext = capsys.readouterr().out
    assert presets_help().startswith(PRESETS_HEADING) and presets_help() in helptext  # the table, unwrapped
    helptext = "".join(helptext.split())
    assert main(["params"]) == 0
    listing = capsys.readouterr().out
    for p in acoga.presets():
        assert "".join(f"{p.name} {p.adds}; for {p.purpose}".split()) in helptext
        assert f"preset {p.name:8} {p.adds}" in listing
    assert "beta" in listing and "plain 5.0" in listing
