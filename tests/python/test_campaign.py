"""Campaigns on one machine: the TOML format and its checks, the records, resuming after an
interruption or a killed writer, and the summary. (The Dask cluster: test_campaign_dask.py.)"""

import csv
import signal
import subprocess
import sys

import pytest

import acoga
from acoga.experiments.campaign import load_campaign, run_key
from acoga.experiments.campaign_run import run_campaign
from acoga.experiments.campaign_summary import write_summary
from acoga.experiments.records import read_jsonl
from acoga.experiments.tables import index_rows
from acoga.experiments.runlog import RunLog

from campaign_util import HANG_SECONDS, MAPS, HeldCampaign, assert_same_runs, by_key, key, lines, write_campaign, written
from conftest import REPO


def acoga_cli(*args, timeout=HANG_SECONDS):
    return subprocess.run([sys.executable, "-m", "acoga", *args], capture_output=True, text=True, timeout=timeout)


def test_the_format_expands_to_cases_settings_and_seeds(tmp_path):
    c = load_campaign(write_campaign(tmp_path, seeds=6, chunk=4))
    assert [x.id for x in c.cases] == ["map02", "map05", "tiny_0", "tiny_1"]
    assert (c.cases[1].start, c.cases[1].goal) == (41, 70)  # [x, y] with y = 0 the bottom row
    # The .scen selection: Moving AI coordinates (y from the top), its rule by default.
    assert [(x.start, x.goal, x.diagonal) for x in c.cases[2:]] == [(1, 100, "only_when_no_obstacle"),
                                                                    (91, 10, "only_when_no_obstacle")]
    assert [s.name for s in c.settings] == ["beta=3", "beta=5"]
    assert c.settings[1].resolved()["beta"] == 5.0 and c.settings[1].resolved()["ants"] == 10
    assert c.seeds == tuple(range(6)) and c.runs == 4 * 4 * 2 * 6
    tasks = c.tasks(set())
    assert sum(len(t.seeds) for t in tasks) == c.runs and max(len(t.seeds) for t in tasks) == 4
    # Chunk-major: every case, setting and algorithm gets its first seeds before any gets more.
    assert {t.seeds for t in tasks[:32]} == {(0, 1, 2, 3)}
    done = {("map02", "aca", "beta=3", s) for s in (0, 2, 3)}
    left = [t for t in c.tasks(done) if (t.case.id, t.algorithm, t.setting.name) == ("map02", "aca", "beta=3")]
    assert [t.seeds for t in left] == [(1, 4, 5)]


def test_settings_seeds_and_scenario_selections(tmp_path):
    p = write_campaign(tmp_path, settings='[[setting]]\nname = "thesis"\npreset = "thesis"\n\n'
                                          '[[setting]]\nname = "q0"\nq0 = 0.9\n')
    text = p.read_text().replace("seeds = 6", "seeds = {first = 100, count = 3}")
    p.write_text(text.replace('id = "tiny"', 'id = "b1"\nbucket = 1'))
    c = load_campaign(p)
    assert [(s.name, s.preset) for s in c.settings] == [("thesis", "thesis"), ("q0", "default")]
    assert c.settings[0].resolved()["beta"] == 0.0 and c.settings[1].resolved()["q0"] == 0.9
    assert c.seeds == (100, 101, 102)
    assert [x.id for x in c.cases] == ["map02", "map05", "b1_1"]  # N: the place in the file


@pytest.mark.parametrize("edit, message", [
    (("seeds = 6", "seed = 6"), r"small.toml: unknown key 'seed'"),
    (("beta = [3, 5]", "betta = [3, 5]"), r"small.toml: grid \(betta=3\): unknown parameter 'betta'"),
    (("beta = [3, 5]", "rho = [2]"), r"grid \(rho=2\): parameter 'rho' = 2 is out of range \[0, 1\]"),
    # Refused before the settings are expanded (a fuzzer's find: 90,000 of them, then a quadratic
    # search for the twice-named one took 20 s; tests/data/fuzz/campaign/).
    (("beta = [3, 5]", "beta = [3, 5, 3]"), r"small.toml: grid.beta: 3 given twice"),
    (('"ga", "aca"', '"pso", "aca"'), r"algorithms: unknown algorithm 'pso'"),
    (("start = 1\n", "start = 16\n"), r"case 'map02'.start: cell 16 is an obstacle"),
    (("start = 1\n", "start = 101\n"), r"case 'map02'.start: serial 101 is off the map"),
    (("start = [0, 4]", "start = [0, 14]"), r"case 'map05'.start: cell \(0, 14\) is off the 10 x 10 map"),
    (("map05.map", "map55.map"), r"case 'map05'.map: no such file"),
    (('rule = "always"', 'rule = "sometimes"'), r"case 'map02'.rule: unknown rule 'sometimes'"),
    (("tiny.map.scen", "none.scen"), r"scen 1.scen: no such file"),
    (('id = "tiny"', 'id = "tiny"\nbucket = 7'), r"scen 1: selects no scenario"),
    (("chunk = 2", "chunk = 0"), r"chunk: expected a whole number of seeds per task, at least 1"),
    (("seeds = 6", "seeds = 0"), r"seeds: no seeds"),
    (("seeds = 6", "seeds = [1, 1]"), r"seeds: a seed is listed twice"),
    (('id = "map05"', 'id = "map02"'), r"two cases have the id 'map02'"),
    (("[grid]", "[[setting]]\nname = 'a'\n[grid]"), r"give \[\[setting\]\] tables or a \[grid\], not both"),
    (("goal = 100\n", ""), r"case 'map02': has no 'goal'"),
])
def test_bad_campaign_files_are_named_with_the_key(tmp_path, edit, message):
    p = write_campaign(tmp_path)
    assert edit[0] in p.read_text()
    p.write_text(p.read_text().replace(edit[0], edit[1], 1))
    with pytest.raises(ValueError, match=message):
        load_campaign(p)


def test_records_are_self_describing_and_the_same_as_plan(tmp_path):
    c = load_campaign(write_campaign(tmp_path / "c", seeds=3))
    stats = run_campaign(c, tmp_path / "out", workers=2, progress=False)
    assert (stats.total, stats.done_before, stats.ran) == (c.runs, 0, c.runs)
    recs = read_jsonl(tmp_path / "out" / "runs.jsonl")
    assert len(by_key(recs)) == c.runs
    r = next(r for r in recs if key(r) == ("map05", "aca-ga", "beta=5", 2))
    assert (r["campaign"], r["start"], r["goal"], r["diagonal"], r["preset"]) == ("small", 41, 70, "always", "default")
    # A stall limit (the default's 10) may end the run before its 15 iterations.
    assert r["param_beta"] == 5.0 and r["param_iterations"] == 15 and len(r["history"]["best"]) == r["iterations"] <= 15
    p = acoga.plan(acoga.Grid.from_file(MAPS / "map05.map"), 41, 70, "aca-ga", seed=2, diagonal="always",
                   ants=10, iterations=15, population=10, generations=4, beta=5)
    assert (r["length"], r["path"], r["found_iteration"]) == (p.length, p.path, p.found_iteration)
    # Run again: nothing to do, nothing written.
    again = run_campaign(c, tmp_path / "out", workers=2, progress=False)
    assert (again.done_before, again.ran) == (c.runs, 0)
    assert len(lines(tmp_path / "out" / "runs.jsonl")) == c.runs


def test_a_partial_last_line_is_dropped_and_its_runs_rerun(tmp_path, capsys):
    c = load_campaign(write_campaign(tmp_path / "c", seeds=3))
    out = tmp_path / "out"
    run_campaign(c, out, workers=2, progress=False)
    full = lines(out / "runs.jsonl")
    text = (out / "runs.jsonl").read_text().splitlines(keepends=True)
    # A killed writer: 10 whole lines lost with their chunk, the 11th from the end cut mid-way.
    (out / "runs.jsonl").write_text("".join(text[:-11]) + text[-11][:len(text[-11]) // 2])
    stats = run_campaign(c, out, workers=2, progress=False)
    assert (stats.done_before, stats.ran) == (c.runs - 11, 11)
    assert "dropped a partial last line" in capsys.readouterr().err
    assert_same_runs(lines(out / "runs.jsonl"), full)


def test_the_log_writes_a_run_once_and_only_one_process_writes(tmp_path):
    records = [{"case": "a", "algorithm": "aca", "setting": "s", "seed": i} for i in range(3)]
    with RunLog(tmp_path / "runs.jsonl", run_key) as log:
        assert log.append(records) == records
        assert log.append(records[1:]) == []  # a chunk delivered twice: nothing written again
        with pytest.raises(ValueError, match="is being written by another acoga process"):
            RunLog(tmp_path / "runs.jsonl", run_key)
    assert lines(tmp_path / "runs.jsonl") == records
    with RunLog(tmp_path / "runs.jsonl", run_key) as log:  # the lock went with the first
        assert log.records == records and log.dropped_tail == 0


def test_a_file_of_another_campaign_is_not_mixed_in(tmp_path):
    c = load_campaign(write_campaign(tmp_path / "c", seeds=2))
    out = tmp_path / "out"
    run_campaign(c, out, workers=2, progress=False)
    changed = load_campaign(write_campaign(tmp_path / "d", seeds=2, params="ants = 11\niterations = 15\n"))
    with pytest.raises(ValueError, match=r"has param_ants = 10, the campaign now gives 11; use another --out"):
        run_campaign(changed, out, progress=False)
    fewer = load_campaign(write_campaign(tmp_path / "e", seeds=1))
    with pytest.raises(ValueError, match=r"which this campaign does not have"):
        run_campaign(fewer, out, progress=False)
    path = out / "runs.jsonl"
    first = path.read_text().splitlines(keepends=True)[0]
    path.write_text(path.read_text() + first)
    with pytest.raises(ValueError, match=rf"runs.jsonl:{c.runs + 1}: the run of line 1 again"):
        run_campaign(c, out, progress=False)


def test_interrupted_and_killed_campaigns_resume_exactly_once(tmp_path):
    """SIGINT (Ctrl-C) and then SIGKILL stop `acoga campaign` mid-way; the same command then
    completes it: every run once, each the same as in an uninterrupted run. Each signal goes to
    a campaign held by the test hook with 30 more runs in the file, so it is mid-way however
    fast or slow the machine."""
    toml = write_campaign(tmp_path / "c", seeds=12, chunk=2)
    c = load_campaign(toml)
    reference = tmp_path / "reference"
    run_campaign(c, reference, workers=2, progress=False)
    out = tmp_path / "out"
    command = [sys.executable, "-m", "acoga", "campaign", str(toml), "--out", str(out), "--workers", "1",
               "--no-plots", "--no-progress"]

    seen = 0
    for sig in (signal.SIGINT, signal.SIGKILL):
        with HeldCampaign(command, after=seen + 30) as held:
            assert seen + 30 <= held.runs < c.runs
            status, err = held.stop(sig)
        if sig == signal.SIGINT:
            assert status == 130 and "the same command resumes" in err, err
        else:
            assert status == -signal.SIGKILL
        now = written(out / "runs.jsonl")
        assert now == held.runs, "runs were written after the campaign was held"
        seen = now
    done = acoga_cli(*command[3:])
    assert done.returncode == 0, done.stderr
    assert f"{c.runs} runs, {seen} done" in done.stderr, done.stderr
    assert_same_runs(lines(out / "runs.jsonl"), lines(reference / "runs.jsonl"))


def test_cli_runs_a_campaign_and_writes_the_summary(tmp_path):
    toml = write_campaign(tmp_path / "c", seeds=3)
    out = tmp_path / "out"
    r = acoga_cli("campaign", str(toml), "--out", str(out), "--no-progress")
    assert r.returncode == 0, r.stderr
    assert "runs/s" in r.stderr and "wrote" in r.stdout
    recs = read_jsonl(out / "runs.jsonl")
    rows = index_rows(sorted(recs, key=key), by=("preset", "case", "setting", "algorithm"))
    with open(out / "indexes.csv", newline="") as f:
        reader = csv.DictReader(f)
        header, body = reader.fieldnames, list(reader)
    assert header[:4] == ["preset", "case", "setting", "algorithm"] and len(body) == len(rows) == 4 * 2 * 4
    row = next(b for b in body if (b["case"], b["setting"], b["algorithm"]) == ("map05", "beta=5", "ga"))
    want = next(x for x in rows if (x["case"], x["setting"], x["algorithm"]) == ("map05", "beta=5", "ga"))
    assert float(row["robustness_pct"]) == pytest.approx(want["robustness_pct"])
    summary = (out / "summary.md").read_text()
    assert "| map05 | beta=5 | GA | 3 |" in summary and "## Across cases" in summary
    pictures = [s.split("](")[1].rstrip(")") for s in summary.splitlines() if s.startswith("![")]
    assert len(pictures) == 4 * 2 * 2 and all((out / p).read_bytes()[:4] == b"\x89PNG" for p in pictures)
    # Rewriting the summary from the file alone gives the same tables.
    before = (out / "indexes.csv").read_text()
    write_summary(load_campaign(toml), out, plots=False)
    assert (out / "indexes.csv").read_text() == before


@pytest.mark.parametrize("args, message", [
    (["campaign", "none.toml", "--out", "/tmp/x"], "no such file: none.toml"),
    (["campaign", "{toml}"], "--out DIR is required"),
    (["campaign", "{toml}", "--out", "/tmp/x", "--workers", "0"], "--workers must be at least 1"),
    (["campaign", "{toml}", "--out", "/tmp/x", "--workers", "2", "--scheduler", "tcp://127.0.0.1:1"],
     "--workers sets local threads"),
    (["campaign", "{bad}", "--out", "/tmp/x"], "bad.toml: grid (betta=3): unknown parameter 'betta'"),
])
def test_cli_bad_input_is_one_line_with_exit_2(tmp_path, args, message):
    toml = write_campaign(tmp_path)
    bad = tmp_path / "bad.toml"
    bad.write_text(toml.read_text().replace("beta = [3, 5]", "betta = [3]"))
    r = acoga_cli(*[a.format(toml=toml, bad=bad) for a in args])
    assert r.returncode == 2 and r.stderr.count("\n") == 1 and r.stderr.startswith("acoga: error: "), r.stderr
    assert message in r.stderr


def test_cli_help_and_check(tmp_path):
    r = acoga_cli("campaign", "--help")
    assert r.returncode == 0 and "--scheduler ADDRESS" in r.stdout and "resumes" in r.stdout
    r = acoga_cli("campaign", str(write_campaign(tmp_path)), "--check")
    assert r.returncode == 0 and "192 runs" in r.stdout and "setting 'beta=5'" in r.stdout
    assert not (tmp_path / "runs.jsonl").exists()


def test_a_single_machine_needs_no_dask(tmp_path):
    toml = write_campaign(tmp_path / "c", seeds=1)
    code = ("import sys; from pathlib import Path; from acoga.experiments.campaign import load_campaign; "
            "from acoga.experiments.campaign_run import run_campaign; "
            f"run_campaign(load_campaign({str(toml)!r}), Path({str(tmp_path / 'out')!r}), progress=False); "
            "assert not {'dask', 'distributed'} & set(sys.modules), 'dask imported'")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=HANG_SECONDS)
    assert r.returncode == 0, r.stderr


def test_without_the_dask_extra_a_scheduler_is_a_clear_error(tmp_path):
    toml = write_campaign(tmp_path / "c", seeds=1)
    code = ("import sys; sys.modules['distributed'] = None; from acoga.cli import main; "  # as if not installed
            f"sys.exit(main(['campaign', {str(toml)!r}, '--out', {str(tmp_path / 'out')!r}, "
            "'--scheduler', 'tcp://127.0.0.1:1', '--no-progress']))")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=HANG_SECONDS)
    assert r.returncode == 2 and "acoga: error: --scheduler needs dask.distributed: pip install 'acoga[dask]'" in r.stderr


def test_the_smoke_campaign_is_valid():
    c = load_campaign(REPO / "bench" / "campaigns" / "smoke.toml")
    assert c.algorithms == tuple(acoga.ALGORITHMS) and len(c.cases) >= 3 and len(c.settings) >= 2
    assert any(x.id.startswith("random32_") for x in c.cases)  # a .scen selection
