"""bench/run.py dynamic: its queries on both kinds of map (a Moving AI map's middle bucket, a ROS
map's committed queries), and a run that replaces only the drives it makes, keeping the map's
other records, or with --skip-recorded leaves out what is on record."""

import importlib
import json
import sys
from types import SimpleNamespace

import acoga

from conftest import REPO

sys.path.insert(0, str(REPO / "bench"))  # the drivers package, as bench/run.py finds it
dynamic = importlib.import_module("drivers.dynamic")
common = importlib.import_module("drivers.common")


def test_the_queries_of_a_moving_ai_map_and_of_a_ros_map():
    berlin = dynamic.queries("Berlin_0_256", 3)
    scen = common.scenarios("maps/benchmarks/movingai/Berlin_0_256.map.scen")
    middle = max(s.bucket for s in scen) // 2
    m = acoga.load_map(str(dynamic.map_file("Berlin_0_256")))
    assert [q[0] for q in berlin] == [i for i, s in enumerate(scen) if s.bucket == middle][:3]
    assert all(q[3] == middle and (q[1], q[2]) == scen[q[0]].serials(m) for q in berlin)
    willow = dynamic.queries("willow-full", 4)
    committed = json.loads(dynamic.ROS_QUERIES.read_text())["queries"]["willow-full"][:4]
    assert willow == [(i, q["start"], q["goal"], None) for i, q in enumerate(committed)]
    grid = acoga.load_map(str(dynamic.map_file("willow-full"))).grid
    assert all(grid.is_free(s) and grid.is_free(g) for _, s, g, _ in willow)


def test_a_run_replaces_only_the_drives_it_makes(tmp_path, monkeypatch):
    def rec(scenario, family, algorithm="astar", note="old"):
        return {"map": "Berlin_0_256", "scenario": scenario, "family": family, "algorithm": algorithm,
                "reuse": None, "note": note}

    monkeypatch.setattr(dynamic, "RESULTS", tmp_path)
    old = [rec(0, "stale_prior"), rec(1, "stale_prior"), rec(0, "unknown_terrain")]
    common.write_jsonl_gz(tmp_path / "Berlin_0_256.jsonl.gz", old)
    made = []

    def drive(name, query, family, only=()):
        made.append((query[0], family))
        return [rec(query[0], family, note="new")]

    class Pool:  # the tasks in this process, in order
        def __init__(self, max_workers):
            pass

        def __enter__(self):
            return self

        def __exit__(self, *exc):
            return False

        def submit(self, fn, *args):
            return SimpleNamespace(result=lambda out=fn(*args): out)

    monkeypatch.setattr(dynamic, "drive_scenario", drive)
    monkeypatch.setattr(dynamic, "ProcessPoolExecutor", Pool)
    monkeypatch.setattr(dynamic, "queries", lambda name, n: [(i, 1, 2, 0) for i in range(n)])
    args = SimpleNamespace(maps="Berlin_0_256", families="stale_prior", replanners="", scenarios=3, jobs=1,
                           skip_recorded=True)
    dynamic.task_run(args)
    assert made == [(2, "stale_prior")]  # scenarios 0 and 1 of the family are on record
    after = common.read_jsonl_gz(tmp_path / "Berlin_0_256.jsonl.gz")
    assert sorted((r["scenario"], r["family"], r["note"]) for r in after) == [
        (0, "stale_prior", "old"), (0, "unknown_terrain", "old"), (1, "stale_prior", "old"), (2, "stale_prior", "new")]
    made.clear()
    dynamic.task_run(SimpleNamespace(**{**vars(args), "skip_recorded": False, "scenarios": 1}))
    assert made == [(0, "stale_prior")]
    after = common.read_jsonl_gz(tmp_path / "Berlin_0_256.jsonl.gz")
    assert sorted((r["scenario"], r["family"], r["note"]) for r in after) == [
        (0, "stale_prior", "new"), (0, "unknown_terrain", "old"), (1, "stale_prior", "old"), (2, "stale_prior", "new")]
