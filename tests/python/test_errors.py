"""acoga.Error: every error the package raises for bad input is one, and a ValueError; where a
built-in says more (a missing file, a wrong type), the class is that built-in too."""

import ast
import pickle
from pathlib import Path

import numpy as np
import pytest

import acoga
from acoga import ArgumentTypeError, Error, FileFormatError, MissingFileError
from acoga.experiments.campaign import load_campaign, run_key
from acoga.experiments.records import read_jsonl
from acoga.experiments.runlog import RunLog
from acoga.experiments.symmetry import transformed
from acoga.plots import plot_pheromone
from acoga.plots.mapview import map_view
from conftest import MOVINGAI, REPO

PACKAGE = REPO / "python" / "acoga"
MAP04 = REPO / "maps" / "map04.map"
QUICK = dict(ants=4, iterations=3, population=4, generations=2)
BUILTINS = {"ValueError", "TypeError", "FileNotFoundError", "OSError", "IndexError", "LookupError"}
# Modules whose bad-input errors are still built-in ValueErrors and TypeErrors, to become
# acoga.Error when they are next worked on. Every other module raises the package's classes.
NOT_YET: tuple = ()


@pytest.fixture(scope="module")
def grid():
    return acoga.Grid.from_file(MAP04)


@pytest.fixture(scope="module")
def blocked(grid):
    return next(s for s in range(1, grid.size + 1) if not grid.is_free(s))


def test_the_classes_and_their_bases():
    assert issubclass(Error, ValueError)
    assert issubclass(FileFormatError, Error)
    assert issubclass(MissingFileError, Error) and issubclass(MissingFileError, FileNotFoundError)
    assert issubclass(ArgumentTypeError, Error) and issubclass(ArgumentTypeError, TypeError)
    for cls in (Error, FileFormatError, MissingFileError, ArgumentTypeError):
        assert cls.__module__ == "acoga" and getattr(acoga, cls.__name__) is cls and cls.__name__ in acoga.__all__
        assert cls.__doc__ and len(cls.__doc__) > 40
        e = pickle.loads(pickle.dumps(cls("a message")))  # a campaign's workers send errors back
        assert type(e) is cls and str(e) == "a message"
    assert acoga._core.Error is Error and acoga._core.MissingFileError is MissingFileError


def test_a_bad_map_file_is_a_file_format_error_with_its_line(tmp_path):
    bad = tmp_path / "bad.map"
    bad.write_text("type octile\nheight 2\nwidth 2\nmap\n..\n.x\n")
    with pytest.raises(FileFormatError, match=rf"^{bad}:6: unknown map character 'x'") as e:
        acoga.load_map(bad)
    assert type(e.value) is FileFormatError  # raised by the C++ parser
    text = tmp_path / "bad.txt"
    text.write_text("0 0 1\n0 2 0\n")
    with pytest.raises(FileFormatError, match=rf"^{text}:2: value '2' in column 2 is not 0 or 1"):
        acoga.Grid.from_file(text)  # raised by the Python reader
    npy = tmp_path / "bad.npy"
    np.save(npy, np.zeros((2, 2, 2)))
    with pytest.raises(FileFormatError, match="a map needs a 2-D array"):
        acoga.load_map(npy)
    scen = tmp_path / "bad.scen"
    scen.write_text("version 1\n0\tm.map\t4\t4\t0\t0\t9\t0\t1.0\n")
    with pytest.raises(FileFormatError, match=rf"^{scen}:2: x coordinate outside the map width 4"):
        acoga.read_scenarios(scen)
    with pytest.raises(FileFormatError, match="^<string>:2: missing 'width' header line"):
        acoga.Grid.from_movingai("type octile\nheight 1\n")


def test_a_bad_map_server_yaml_is_a_file_format_error_and_a_missing_image_a_missing_file(tmp_path):
    yaml = tmp_path / "m.yaml"
    yaml.write_text("image: m.pgm\nresolution: -1\norigin: [0, 0, 0]\nnegate: 0\n"
                    "occupied_thresh: 0.65\nfree_thresh: 0.2\n")
    with pytest.raises(FileFormatError, match=rf"^{yaml}:2: resolution -1 must be positive"):
        acoga.load_map(yaml)
    yaml.write_text("image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
                    "occupied_thresh: 0.1\nfree_thresh: 0.2\n")
    (tmp_path / "m.pgm").write_bytes(b"P5 1 1 255\n\x00")
    with pytest.raises(FileFormatError, match="free_thresh 0.2 must be below occupied_thresh 0.1"):
        acoga.load_map(yaml)
    (tmp_path / "m.pgm").unlink()
    with pytest.raises(MissingFileError, match="image 'm.pgm' not found"):
        acoga.load_map(yaml)


@pytest.mark.parametrize("read", [acoga.load_map, acoga.Grid.from_file, acoga.detect_format, acoga.read_scenarios])
def test_a_missing_file_is_an_error_and_a_file_not_found_error(tmp_path, read):
    with pytest.raises(MissingFileError, match="no such file: .*nope") as e:
        read(tmp_path / "nope")
    assert isinstance(e.value, FileNotFoundError) and isinstance(e.value, Error)
    with pytest.raises(Error, match="is a folder"):
        read(tmp_path)


def test_the_issue_s_three_errors_are_caught_by_except_acoga_error(tmp_path, grid, blocked):
    bad = tmp_path / "bad.map"
    bad.write_text("type octile\nheight 1\nwidth 1\nmap\n?\n")
    calls = [lambda: acoga.load_map(bad),
             lambda: acoga.plan(grid, 1, 100, "aca", beta=-1),
             lambda: acoga.plan(grid, blocked, 100, "aca")]
    for call in calls:
        try:
            call()
        except acoga.Error as e:
            assert str(e)
        else:
            pytest.fail("no error")


@pytest.mark.parametrize("call, cls, message", [
    (lambda g, b: acoga.plan(g, 1, 100, "aca", betta=1), Error, "unknown parameter 'betta'"),
    (lambda g, b: acoga.plan(g, 1, 100, "aca", rho=2), Error, "parameter 'rho' = 2 is out of range"),
    (lambda g, b: acoga.plan(g, 1, 100, "aca", ants="many"), Error, "parameter 'ants'"),
    (lambda g, b: acoga.resolve_params("fast"), Error, "fast"),
    (lambda g, b: acoga.parse_param("ants", "x"), Error, "parameter 'ants' must be a whole number"),
    (lambda g, b: acoga.plan(g, 1, 100, "pso"), Error, "unknown algorithm 'pso'"),
    (lambda g, b: acoga.plan(g, 1, 100, "aca", diagonal="sometimes"), Error, "sometimes"),
    (lambda g, b: acoga.shortest_path(g, 1, 100, "sometimes"), Error, "sometimes"),
    (lambda g, b: acoga.plan(g, 1, 100, "aca", preset="fast"), Error, "fast"),
    (lambda g, b: acoga.plan(g, b, 100, "aca"), Error, "obstacle"),
    (lambda g, b: acoga.plan_many(g, 1, b, "aca", 2), Error, "obstacle"),
    (lambda g, b: acoga.shortest_path(g, b, 100), Error, "obstacle"),
    (lambda g, b: acoga.plan(g, 0, 100, "aca"), Error, "start 0 is off the map"),
    (lambda g, b: acoga.plan(g, 1, 101, "aca"), Error, "goal 101 is off the map"),
    (lambda g, b: acoga.plan(g, 1, 100, "aca", seed=1.5), ArgumentTypeError, "a seed must be an integer, got float"),
    (lambda g, b: acoga.plan(g, 1, 100, "aca", seed=True), ArgumentTypeError, "a seed must be an integer, got bool"),
    (lambda g, b: acoga.plan(g, 1, 100, "aca", seed=-1), Error, r"seed -1 is outside \[0, 2\*\*64\)"),
    (lambda g, b: acoga.plan_many(g, 1, 100, "aca", ["0"]), ArgumentTypeError, "a seed must be an integer"),
    (lambda g, b: acoga.plan_many(g, 1, 100, "aca", 2.5), ArgumentTypeError, "seeds must be a count"),
    (lambda g, b: acoga.plan_many(g, 1, 100, "aca", 2, workers=0), Error, "workers must be at least 1"),
    (lambda g, b: acoga.plan(g, 1, 100, 7), ArgumentTypeError, "algorithm must be a str, got int"),
    (lambda g, b: acoga.plan(g, 1, 100, "aca", snapshot_every=1.0), ArgumentTypeError, "snapshot_every must be an integer"),
    (lambda g, b: acoga.plan(g, 1, 100, "aca", snapshot_every=2, snapshot_max_bytes=10), Error, "snapshots"),
    (lambda g, b: acoga.check_path(g, 1, 100, [[1, 2]]), Error, "a path is a 1-D sequence"),
    (lambda g, b: g.serial(10, 0), Error, r"cell \(10, 0\) is off the 10 x 10 map"),
    (lambda g, b: g.xy(0), Error, "serial 0 is off the map"),
    (lambda g, b: g.neighbors(1, 3), ArgumentTypeError, "diagonal must be a str"),
    (lambda g, b: acoga.Grid.from_array(np.zeros(3)), Error, "a grid needs a 2-D array"),
    (lambda g, b: acoga.Grid("cells"), ArgumentTypeError, "use Grid.from_array"),
    (lambda g, b: acoga.coarsen(g, 0), Error, "coarsening factor must be a positive integer"),
    (lambda g, b: acoga.inflate(g, -1), Error, "robot radius must be finite and non-negative"),
    (lambda g, b: acoga.load_map(MAP04, unknown="maybe"), Error, "unknown cells are 'obstacle' or 'free'"),
    (lambda g, b: acoga.load_map(MAP04, resolution=0), Error, "resolution must be positive"),
    (lambda g, b: acoga.load_map(MAP04).info.cell_centre(1.0, 2), ArgumentTypeError, "x must be an integer"),
    (lambda g, b: acoga.read_scenarios(MOVINGAI / "arena.map.scen")[0].start_serial(g), Error, "49 x 49"),
])
def test_bad_input_raises_the_package_s_classes(grid, blocked, call, cls, message):
    with pytest.raises(cls, match=message) as e:
        call(grid, blocked)
    assert isinstance(e.value, Error) and isinstance(e.value, ValueError)


def _raises_of_builtins(path: Path) -> list:
    """The ``raise X(...)`` statements of a module whose X is one of BUILTINS."""
    return [f"{path.relative_to(PACKAGE)}:{node.lineno}: raise {node.exc.func.id}"
            for node in ast.walk(ast.parse(path.read_text(), str(path)))
            if isinstance(node, ast.Raise) and isinstance(node.exc, ast.Call)
            and isinstance(node.exc.func, ast.Name) and node.exc.func.id in BUILTINS]


def test_the_package_raises_its_own_classes_not_built_in_ones():
    modules = sorted(PACKAGE.rglob("*.py"))
    assert len(modules) > 30
    done = [p for p in modules if not str(p.relative_to(PACKAGE)).startswith(NOT_YET)]
    assert [r for p in done for r in _raises_of_builtins(p)] == []
    # The list of modules still to convert must not outlive their conversion.
    for prefix in NOT_YET:
        assert any(_raises_of_builtins(p) for p in modules if str(p.relative_to(PACKAGE)).startswith(prefix)), prefix


def _bad_files(tmp_path: Path) -> dict:
    """One bad file of each kind the experiments read: a case file without a goal, run records
    with a broken second line, a campaign naming a map that is not there."""
    cases = tmp_path / "cases.toml"
    cases.write_text(f'[[case]]\nid = "a"\nmap = "{MAP04}"\nstart = 1\n')
    runs = tmp_path / "runs.jsonl"
    runs.write_text('{"case": "a", "algorithm": "aca", "setting": "s", "seed": 0}\n{"case"\n')
    campaign = tmp_path / "c.toml"
    campaign.write_text('seeds = 2\n[[case]]\nid = "a"\nmap = "nope.map"\nstart = 1\ngoal = 2\n')
    return {"cases": cases, "runs": runs, "campaign": campaign}


def _run_log(path: Path) -> None:
    RunLog(path, run_key).close()


def _result_without_snapshots(grid) -> acoga.Result:
    return acoga.plan(grid, 1, 100, "aca", seed=0, **QUICK)


@pytest.mark.parametrize("call, cls, message", [
    (lambda f, g: acoga.load_cases(f["cases"]), FileFormatError, r"cases\.toml: case 1: has no 'goal'"),
    (lambda f, g: acoga.load_cases(f["cases"].parent / "none.toml"), MissingFileError, "no such file"),
    (lambda f, g: read_jsonl(f["runs"]),
     FileFormatError, r"runs\.jsonl:2: not a JSON record"),
    (lambda f, g: _run_log(f["runs"]), FileFormatError, r"runs\.jsonl:2: not a JSON record"),
    # The campaign file is what is wrong: loading one never raises a FileNotFoundError.
    (lambda f, g: load_campaign(f["campaign"]),
     FileFormatError, r"c\.toml: case 'a'\.map: no such file"),
    (lambda f, g: acoga.run_experiment(acoga.load_cases()[0], ["aca"], runs=0), Error, "runs must be at least 1"),
    (lambda f, g: acoga.indexes.summarize([]), Error, "no runs to summarize"),
    (lambda f, g: acoga.indexes.convergence_iteration(np.ones(3), tol=-1), Error, "convergence needs tol >= 0"),
    (lambda f, g: transformed(g, "spin"),
     Error, "unknown symmetry 'spin'"),
    (lambda f, g: acoga.planner("pso"), Error, "unknown algorithm 'pso'"),
    (lambda f, g: plot_pheromone(g, np.ones((3, 8))), Error, "has shape"),
    (lambda f, g: map_view("m"), ArgumentTypeError, "Grid or a LoadedMap"),
    (lambda f, g: acoga.write_animation(_result_without_snapshots(g), g, f["runs"].parent / "no" / "a.gif"),
     MissingFileError, "the directory .* does not exist"),
    (lambda f, g: acoga.write_animation(_result_without_snapshots(g), g, f["runs"].parent / "a.png"),
     Error, "written as .gif or .mp4"),
    (lambda f, g: acoga.write_animation(_result_without_snapshots(g), g, f["runs"].parent / "a.gif"),
     Error, "no snapshots to animate"),
])
def test_experiments_plots_and_animations_raise_the_package_s_classes(tmp_path, grid, call, cls, message):
    with pytest.raises(cls, match=message) as e:
        call(_bad_files(tmp_path), grid)
    assert isinstance(e.value, Error)
    assert isinstance(e.value, FileNotFoundError) == (cls is MissingFileError)
