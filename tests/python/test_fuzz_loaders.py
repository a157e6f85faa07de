"""The Python loaders' fuzz targets (tests/fuzz/fuzz_loaders.py): every kept finding
(tests/data/fuzz/TARGET/) replayed through the target's check, the findings' messages, and a
short, seeded atheris run of every target from the repository's maps and campaign files.
Bounds on how long a load takes are on CPU time, which a loaded machine does not stretch."""

import importlib.util
import re
import subprocess
import sys
import time
from pathlib import Path

import pytest

import acoga
from acoga import load_map, read_scenarios
from acoga.experiments.campaign import MAX_CAMPAIGN_RUNS, load_campaign

from conftest import HANG_SECONDS, REPO

spec = importlib.util.spec_from_file_location("fuzz_loaders", REPO / "tests" / "fuzz" / "fuzz_loaders.py")
fuzz_loaders = importlib.util.module_from_spec(spec)
spec.loader.exec_module(fuzz_loaders)

KEPT = REPO / "tests" / "data" / "fuzz"
kept = sorted((t, p) for t in fuzz_loaders.TARGETS if (KEPT / t).is_dir()
              for p in (KEPT / t).iterdir() if p.name != "README.md")


@pytest.fixture(scope="module")
def workspace():
    return fuzz_loaders.Workspace()


def test_every_target_has_kept_inputs():
    assert {t for t, _ in kept} >= {"ros", "campaign", "npy"}


@pytest.mark.parametrize("target,path", kept, ids=[f"{t}/{p.name}" for t, p in kept])
def test_a_kept_input_keeps_the_promise(workspace, target, path):
    t0 = time.process_time()
    workspace.check(target, path.read_bytes())  # raises Finding if not
    assert time.process_time() - t0 < 10, "a kept input took more CPU time than the fuzzer's timeout"


def test_the_oracle_can_fail(workspace, tmp_path):
    """A loader that broke its promise would be caught: the check refuses a bare TypeError
    and a ValueError that does not name the file."""
    with pytest.raises(fuzz_loaders.Finding, match="TypeError instead of ValueError"):
        fuzz_loaders._expect_error(TypeError("x"), tmp_path / "m.map")
    with pytest.raises(fuzz_loaders.Finding, match="does not start with the file's name"):
        fuzz_loaders._expect_error(ValueError("invalid literal"), tmp_path / "m.map")


# what the findings were, with the message each now gives -------------------------------------


def campaign_file(tmp_path: Path, text: str) -> Path:
    p = tmp_path / "c.toml"
    p.write_text(text + f'[[case]]\nid = "a"\nmap = "{REPO / "maps" / "map01.map"}"\nstart = 1\ngoal = 100\n')
    return p


def test_a_campaign_file_not_in_utf8_names_its_line(tmp_path):
    p = tmp_path / "c.toml"
    p.write_bytes(b'name = "x"\n\ndescription = "caf\x92"\n')
    with pytest.raises(ValueError, match=r"c\.toml:3: not UTF-8 text"):
        load_campaign(p)


@pytest.mark.parametrize("seeds", ["3000000000", "{first = 5, count = 3000000000}"])
def test_a_campaign_of_too_many_seeds_is_refused_before_they_are_listed(tmp_path, seeds):
    t0 = time.process_time()
    with pytest.raises(ValueError, match=f"seeds: 3000000000 seeds is more than the limit of {MAX_CAMPAIGN_RUNS}"):
        load_campaign(campaign_file(tmp_path, f"seeds = {seeds}\n"))
    assert time.process_time() - t0 < 5


def test_a_campaign_of_too_many_runs_is_refused(tmp_path):
    grid = "[grid]\n" + "".join(f"{n} = [{', '.join(str(v / 10) for v in range(1, 11))}]\n"
                                for n in ("alpha", "rho", "q0", "global_rate"))
    # 10^4 settings, each run by every planner for 100 seeds: refused before the grid is expanded
    # (a long fuzz run's find: 10^6 settings were checked one by one, 9 s, before the total was).
    each = 100 * len(acoga.ALGORITHMS)
    with pytest.raises(ValueError, match=rf"c\.toml: grid: 10 x 10 x 10 x 10 settings x {each} runs each \(algorithms x seeds\)"):
        load_campaign(campaign_file(tmp_path, grid))
    huge = "[grid]\n" + "".join(f"{n} = [{', '.join(str(v / 100) for v in range(1, 41))}]\n"
                                for n in ("alpha", "rho", "q0", "global_rate"))
    with pytest.raises(ValueError, match=r"grid: 40 x 40 x 40 x 40 settings is more than the limit of 10000 settings"):
        load_campaign(campaign_file(tmp_path, huge))


@pytest.mark.parametrize("table,key", [("case", "map"), ("scen", "scen"), ("scen", "map")])
def test_a_campaign_file_name_that_is_not_text_names_the_key(tmp_path, table, key):
    p = tmp_path / "c.toml"
    scen = REPO / "maps" / "benchmarks" / "movingai" / "arena.map.scen"
    body = {"case": 'id = "a"\nstart = 1\ngoal = 100\n', "scen": f'scen = "{scen}"\n'}[table]
    body = "\n".join(line for line in body.splitlines() if not line.startswith(f"{key} ="))
    p.write_text(f"[[{table}]]\n{body}\n{key} = 5\n")
    with pytest.raises(ValueError, match=rf"c\.toml: {table} .*\.{key}: expected a file name, got 5"):
        load_campaign(p)


def test_names_the_system_refuses_are_value_errors_naming_them(tmp_path):
    long = tmp_path / ("a" * 300)
    for load in (load_map, read_scenarios):
        with pytest.raises(ValueError, match="cannot open: File name too long"):
            load(long)
    p = tmp_path / "c.toml"
    p.write_text(f'[[case]]\nid = "a"\nmap = "{"a" * 300}"\nstart = 1\ngoal = 100\n')
    with pytest.raises(ValueError, match=r"c\.toml: case 'a'\.map: .*File name too long"):
        load_campaign(p)
    y = tmp_path / "m.yaml"
    y.write_text(f"image: {'a' * 300}\nresolution: 1\norigin: [0, 0, 0]\nnegate: 0\n"
                 "occupied_thresh: 0.65\nfree_thresh: 0.2\n")
    with pytest.raises(ValueError, match=r"m\.yaml:1: image .*File name too long"):
        load_map(y)


def test_an_image_pillow_cannot_parse_is_a_value_error_naming_the_file(tmp_path):
    p = tmp_path / "m.yaml"  # a yaml whose bytes open like a netpbm P4 image: read as an image
    p.write_bytes(b"P4\nge: image.pgm\n")
    with pytest.raises(ValueError, match=r"m\.yaml: cannot read image: ValueError: invalid literal"):
        load_map(p)


def laughs(last: str) -> str:
    """A yaml of 9 levels of 9 aliases: 9**9 leaves if anything spells it out."""
    lines = ["a0: &a0 [x, x, x, x, x, x, x, x, x]"]
    lines += [f"a{i}: &a{i} [{', '.join([f'*a{i - 1}'] * 9)}]" for i in range(1, 9)]
    return "\n".join(lines) + "\n" + last


@pytest.mark.parametrize("last,message", [
    ("origin: *a8\n", r"m\.yaml:\d+: origin \[\[\[\.\.\.\], "),
    ("image: *a8\n", r"m\.yaml:\d+: image \[\["),
    ("? *a7\n: 1\n", r"m\.yaml:\d+: a field name must be plain text"),
])
def test_a_billion_laughs_yaml_is_refused_quickly_with_a_short_message(tmp_path, last, message):
    fields = {"image": "image: m.pgm", "resolution": "resolution: 1", "origin": "origin: [0, 0, 0]", "negate": "negate: 0",
              "occupied_thresh": "occupied_thresh: 0.65", "free_thresh": "free_thresh: 0.2"}
    p = tmp_path / "m.yaml"
    (tmp_path / "m.pgm").write_bytes(b"P5\n1 1\n255\n\xff")
    p.write_text(laughs(last + "".join(v + "\n" for k, v in fields.items() if not last.startswith(k))))
    t0 = time.process_time()
    with pytest.raises(ValueError, match=message) as e:
        load_map(p)
    assert time.process_time() - t0 < 2 and len(str(e.value)) < 1000


# short fuzz runs ------------------------------------------------------------------------------

# Executions a target runs in the suite: a few seconds each on the project's 2-core VM.
# libFuzzer may run a few more than it is told (it stops between batches): at least these.
RUNS = {"ros": 1500, "pgm": 4000, "png": 4000, "npy": 4000, "movingai": 2000, "text": 4000, "scen": 1500,
        "campaign": 4000}


@pytest.mark.parametrize("target", fuzz_loaders.TARGETS)
def test_a_short_fuzz_run_finds_nothing(tmp_path, target):
    seeds = tmp_path / "seeds"
    fuzz_loaders.write_seeds(target, seeds)
    corpus = tmp_path / "corpus"
    corpus.mkdir()
    dirs = [str(corpus), str(seeds)] + ([str(KEPT / target)] if (KEPT / target).is_dir() else [])
    # Seeded and bounded by a count of executions: the same inputs every time. libFuzzer's
    # -timeout is on the wall clock, so here it is a hang guard (60 s for inputs that take well
    # under a second of CPU); what a kept slow input costs is held above, in CPU time.
    artifacts = tmp_path / "artifacts"
    artifacts.mkdir()
    command = [sys.executable, str(REPO / "tests" / "fuzz" / "fuzz_loaders.py"), "run", target, "-seed=1",
               f"-runs={RUNS[target]}", "-timeout=60", "-rss_limit_mb=3072", "-max_len=65536",
               f"-dict={REPO / 'tests' / 'fuzz' / 'loaders.dict'}", f"-artifact_prefix={artifacts}/", *dirs]
    done = subprocess.run(command, capture_output=True, text=True, timeout=HANG_SECONDS)
    findings = [line for line in done.stderr.splitlines() if line.startswith("Finding:")][:1]
    tail = "\n".join(findings + done.stderr.splitlines()[-12:])
    assert done.returncode == 0, f"the fuzzer found an input that breaks the promise:\n{tail}"
    # What libFuzzer writes for a crash, a timeout, memory or a leak (a slow-unit- file is none).
    found = [p.name for p in artifacts.iterdir() if p.name.startswith(("crash-", "timeout-", "oom-", "leak-"))]
    assert not found, f"the fuzzer wrote {found}:\n{tail}"
    ran = re.findall(r"^Done (\d+) runs", done.stderr, re.MULTILINE)
    assert ran and int(ran[-1]) >= RUNS[target], tail
