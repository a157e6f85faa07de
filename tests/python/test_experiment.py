import json

import pytest

import acoga
from acoga.experiments.experiment import Case, load_cases, run_experiment
from acoga.experiments.records import read_jsonl, write_jsonl
from acoga.experiments.tables import index_rows
from acoga.experiments.indexes import summarize

QUICK = dict(ants=10, iterations=12, population=10, generations=4, stall=0)  # every iteration runs


@pytest.fixture(scope="module")
def case(request):
    from conftest import REPO

    return Case(id="map02", map=REPO / "maps" / "map02.map", start=1, goal=100, diagonal="always")


def test_records_carry_the_case_parameters_and_history(case):
    exp = run_experiment(case, ["aca", "ga-aca"], runs=4, seed=5, progress=False, **QUICK)
    assert len(exp.records) == 8 and exp.algorithms() == ["aca", "ga-aca"]
    r = exp.records[0]
    assert (r["case"], r["algorithm"], r["seed"], r["diagonal"], r["preset"]) == ("map02", "aca", 5, "always", "default")
    assert r["param_ants"] == 10 and r["param_beta"] == 5.0
    assert len(r["history"]["best"]) == r["iterations"] == 12
    assert len(exp.by_algorithm("ga-aca")[0]["history"]["mean"]) == 16
    # The same run as plan() gives for that seed.
    p = acoga.plan(case.grid(), 1, 100, "aca", seed=6, diagonal="always", **QUICK)
    assert exp.records[1]["length"] == p.length and exp.records[1]["path"] == p.path


def test_jsonl_round_trip_gives_the_same_indexes(case, tmp_path):
    exp = run_experiment(case, ["aca-ga"], runs=5, progress=False, **QUICK)
    path = tmp_path / "runs.jsonl"
    write_jsonl(exp.records, path)
    back = read_jsonl(path)
    assert back == json.loads(json.dumps(exp.records))
    assert index_rows(back) == index_rows(exp.records)
    assert summarize(back)["best_length"] == min(r["length"] for r in exp.records)


def test_bad_inputs(tmp_path, case):
    bad = tmp_path / "bad.jsonl"
    bad.write_text('{"a": 1}\n{oops\n')
    with pytest.raises(ValueError, match=r"bad.jsonl:2: not a JSON record"):
        read_jsonl(bad)
    with pytest.raises(FileNotFoundError):
        load_cases(tmp_path / "none.toml")
    t = tmp_path / "cases.toml"
    t.write_text("[[case]]\nid = 'x'\nmap = 'x.map'\nstart = 1\n")
    with pytest.raises(ValueError, match="has no 'goal'"):
        load_cases(t)
    t.write_text("[[case]\n")
    with pytest.raises(ValueError, match="cases.toml"):
        load_cases(t)
    with pytest.raises(ValueError, match="unknown parameter"):
        run_experiment(case, ["aca"], runs=2, progress=False, betta=1)
    with pytest.raises(ValueError, match="runs must be at least 1"):
        run_experiment(case, ["aca"], runs=0, progress=False)


def test_thesis_cases_ship_with_the_package():
    cases = load_cases()
    assert [c.id for c in cases] == ["map01", "map02", "map03", "map04", "map05_6_96", "map05_41_70"]
    assert all(c.diagonal == "always" and c.map.exists() for c in cases)
