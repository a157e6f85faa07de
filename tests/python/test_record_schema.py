"""A run's record is declared once, in C++ (record.hpp): the compiled RunResult's properties, the
committed _core.pyi and acoga.Result follow from it, and a test here fails when one of them does
not (tools/gen_record.py rewrites the two Python files)."""

import ast
import importlib.util
import inspect
import math
import typing

import numpy as np
import pytest

import acoga
from acoga import _core
from acoga.planning import relative_gap
from conftest import REPO

FIELDS = _core.record_fields()
COLUMNS = _core.history_columns()
PYTHON_TYPES = {"int": int, "float": float, "str": str}


def _generator():
    spec = importlib.util.spec_from_file_location("gen_record", REPO / "tools" / "gen_record.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _stub_properties(cls_name):
    """A class's properties in the committed _core.pyi, name -> return annotation."""
    tree = ast.parse((REPO / "python" / "acoga" / "_core.pyi").read_text())
    cls = next(n for n in tree.body if isinstance(n, ast.ClassDef) and n.name == cls_name)
    return {f.name: ast.unparse(f.returns) for f in cls.body
            if isinstance(f, ast.FunctionDef) and any(ast.unparse(d) == "property" for d in f.decorator_list)}


@pytest.fixture(scope="module")
def run():
    grid = acoga.Grid.from_file(REPO / "maps" / "map03.map")
    return acoga.plan(grid, 1, 100, "ga-aca", seed=3, iterations=6, generations=4)


def test_the_table_names_each_field_once_with_a_type_and_a_doc():
    names = [f["name"] for f in FIELDS]
    assert len(set(names)) == len(names) and names[:2] == ["seed", "diagonal"] and names[-1] == "stopped_by"
    assert all(f["type"] in PYTHON_TYPES and f["doc"].endswith(".") for f in FIELDS)
    assert [c["name"] for c in COLUMNS] == ["best", "iteration_best", "mean", "arrived", "phase", "cpu_seconds"]
    assert acoga.TIMING_COLUMNS == ("cpu_seconds",)


def test_the_committed_python_blocks_are_what_the_table_gives():
    assert _generator().stale(FIELDS) == []


def test_the_check_fails_when_a_field_changes():
    gen = _generator()
    renamed = [{**f, "name": "seed_value"} if f["name"] == "seed" else f for f in FIELDS]
    assert sorted(gen.stale(renamed)) == sorted(gen.TARGETS)
    retyped = [{**f, "type": "float"} if f["name"] == "ants" else f for f in FIELDS]
    assert sorted(gen.stale(retyped)) == sorted(gen.TARGETS)


def test_stub_bindings_and_result_agree_on_every_field(run):
    gen = _generator()
    stub = _stub_properties("RunResult")
    for f in FIELDS:
        name, doc = f["name"], f["doc"]
        assert stub.get(name) == f["type"], name
        binding = inspect.getattr_static(_core.RunResult, name)
        assert isinstance(binding, property) and binding.__doc__ == doc, name
        result = inspect.getattr_static(acoga.Result, name)
        assert isinstance(result, property) and " ".join(inspect.getdoc(result).split()) == doc, name
        # A wrapped field (status, an acoga.Status) is a subclass of the table's type.
        returns = typing.get_type_hints(result.fget)["return"]
        assert returns is getattr(acoga, gen.WRAPPED.get(name, ""), PYTHON_TYPES[f["type"]]), name
        assert issubclass(returns, PYTHON_TYPES[f["type"]]), name
        core_value, value = getattr(run._core, name), getattr(run, name)
        assert type(core_value) is PYTHON_TYPES[f["type"]] and type(value) is returns, name
        assert value == core_value or (math.isnan(value) and math.isnan(core_value)), name


def test_the_record_holds_the_tables_fields_and_the_parameters(run):
    params = [f"param_{p.name}" for p in acoga.parameters()]
    names = [f["name"] for f in FIELDS]
    assert list(run._core.record()) == names[:2] + params + names[2:]
    assert run._core.record()["iterations"] == run.iterations == run.history.iterations == 10


def test_history_columns_are_the_tables(run):
    core = run._core.history()
    assert list(core) == [c["name"] for c in COLUMNS]
    assert [str(a.dtype) for a in core.values()] == [c["dtype"] for c in COLUMNS]
    assert acoga.HISTORY_COLUMNS == ("iteration", *core)
    assert list(run.to_dict()["history"]) == list(core)
    for c in COLUMNS:
        assert c["doc"] in " ".join(inspect.getdoc(acoga.History).split())


@pytest.mark.parametrize("length, optimum, gap", [
    (3.0, 2.0, 0.5), (2.0, 2.0, 0.0), (math.inf, 2.0, math.inf), (math.inf, math.inf, math.inf),
    (2.0, 0.0, math.nan), (2.0, math.inf, math.nan),
])
def test_relative_gap(length, optimum, gap):
    got = relative_gap(length, optimum)
    assert got == gap or (math.isnan(gap) and math.isnan(got))


def test_result_gap_is_relative_gap(run):
    assert run.gap == relative_gap(run.length, run.optimal_length) == (run.length - run.optimal_length) / run.optimal_length


def test_arrival_rate_is_per_row_over_the_rows_walkers():
    # A GA row over the population (20), colony rows over the ants (10).
    assert _core.arrival_rate([10, 5, 10], [0, 1, 1], 20, 10) == pytest.approx((0.5 + 0.5 + 1.0) / 3)
    assert math.isnan(_core.arrival_rate([], [], 20, 10))
    assert math.isnan(_core.arrival_rate([3], [1], 20, 0))
    assert math.isnan(_core.arrival_rate([3, 4], [1], 20, 10))


def test_arrival_share_of_a_record_is_the_cores(run):
    h = run.history
    expected = np.mean([a / (run.params["population"] if ph == 0 else run.ants)
                        for a, ph in zip(h["arrived"], h["phase"])])
    assert acoga.indexes.arrival_share(run.to_dict()) == pytest.approx(expected, rel=1e-12)
