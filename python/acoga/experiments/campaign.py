"""Campaigns: cases x algorithms x parameter settings x seeds, described in a TOML file.

This module reads and checks the description and says what is left to run; ``campaign_run``
runs it (local threads or a Dask cluster) into an append-only ``runs.jsonl`` (``runlog``).

A run is named by its key (case id, algorithm, setting name, seed); since a run depends only on
what the key names (``plan_many`` guarantees it), the key is all that resume needs to know.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Dict, Iterable, Iterator, List, Mapping, Sequence, Set, Tuple

from .._internal import PathLike, read_toml, shown
from ..errors import Error, FileFormatError
from ..grid import Grid, checked_serial
from ..io.scenarios import read_scenarios
from ..paths import DEFAULT_DIAGONAL_RULE
from ..planners import check_algorithm
from ..planning import ALGORITHMS, PRESETS, ParamValue, resolve_params
from .experiment import CASE_KEYS, Case, case_from_table, file_near, rule_of

RunKey = Tuple[str, str, str, int]  # case id, algorithm, setting name, seed

# The most runs (cases x algorithms x settings x seeds) one campaign may hold. Every run's key is
# held in memory, and a resumed campaign reads every finished record back; past this a hostile or
# mistyped file (seeds = 3000000000) would exhaust memory before anything runs, which fuzzing
# found. Split a larger study into campaigns of their own --out.
MAX_CAMPAIGN_RUNS = 1_000_000
# Settings of one campaign: each is checked against the C++ parameter table when the file is
# loaded (about 20 us each), so 10,000 load in a fraction of a second; a grid beyond it is refused
# before it is expanded.
MAX_CAMPAIGN_SETTINGS = 10_000

TOP_KEYS = {"name", "description", "algorithms", "preset", "seeds", "chunk", "reference", "params", "setting",
            "grid", "case", "scen"}
SCEN_KEYS = {"id", "scen", "map", "rule", "bucket", "first", "count"}


@dataclass(frozen=True)
class Setting:
    """A named parameter setting: a preset and the parameters set over it."""

    name: str
    preset: str
    params: Mapping[str, ParamValue]

    def resolved(self) -> Dict[str, ParamValue]:
        """Every parameter value a run of this setting uses."""
        return resolve_params(self.preset, **self.params)


@dataclass(frozen=True)
class Task:
    """One unit of work: a chunk of seeds of one case, algorithm and setting."""

    case: Case
    algorithm: str
    setting: Setting
    seeds: Tuple[int, ...]
    reference: bool = True  # the campaign's: a reference A* for c* (acoga.plan's reference)


@dataclass(frozen=True)
class Campaign:
    path: Path
    name: str
    description: str
    cases: Tuple[Case, ...]
    algorithms: Tuple[str, ...]
    settings: Tuple[Setting, ...]
    seeds: Tuple[int, ...]
    chunk: int
    grids: Mapping[str, Grid]  # by case id (cases on one map share the object)
    reference: bool = True

    @property
    def runs(self) -> int:
        return len(self.cases) * len(self.algorithms) * len(self.settings) * len(self.seeds)

    def keys(self) -> Iterator[RunKey]:
        for c, a, s, seed in itertools.product(self.cases, self.algorithms, self.settings, self.seeds):
            yield (c.id, a, s.name, seed)

    def order(self) -> Dict[Tuple[str, str, str], int]:
        """(case, setting, algorithm) -> its place in the file: tables follow the TOML's order."""
        combos = itertools.product(self.cases, self.settings, self.algorithms)
        return {(c.id, s.name, a): i for i, (c, s, a) in enumerate(combos)}

    def tasks(self, done: Set[RunKey]) -> List[Task]:
        """The runs not in ``done``, in chunks of ``chunk`` seeds. Chunk-major order: an
        interrupted campaign holds the first seeds of every case, algorithm and setting."""
        by_combo = []
        for c, s, a in itertools.product(self.cases, self.settings, self.algorithms):
            todo = [seed for seed in self.seeds if (c.id, a, s.name, seed) not in done]
            by_combo.append([Task(c, a, s, tuple(todo[i:i + self.chunk]), self.reference)
                             for i in range(0, len(todo), self.chunk)])
        return [t for row in itertools.zip_longest(*by_combo) for t in row if t is not None]


def run_key(record: Mapping[str, Any]) -> RunKey:
    return (record["case"], record["algorithm"], record["setting"], int(record["seed"]))


class _Where:
    """Error messages that name the file and the key.

    Every one is a FileFormatError, even for a map or scenario file the campaign names that does
    not exist: the campaign file is what is wrong, and loading one never raises a
    FileNotFoundError (tests/fuzz/fuzz_loaders.py holds the loader to that)."""

    def __init__(self, path: Path) -> None:
        self.path = path

    def error(self, where: str, message: str) -> FileFormatError:
        return FileFormatError(f"{self.path}: {where}: {message}" if where else f"{self.path}: {message}")


def load_campaign(path: PathLike) -> Campaign:
    """Read and check a campaign file: every map, start, goal, algorithm and parameter value is
    checked here, before anything runs. Errors name the file and the key."""
    p = Path(path)
    doc = read_toml(p)
    w = _Where(p)
    _no_unknown(w, "", doc, TOP_KEYS)
    preset = doc.get("preset", "default")
    if preset not in PRESETS:
        raise w.error("preset", f"unknown preset {preset!r} (known: {', '.join(PRESETS)})")
    algorithms = _algorithms(w, doc.get("algorithms", list(ALGORITHMS)))
    seeds = _seeds(w, doc.get("seeds", 100))
    # Every setting runs at least once a seed and algorithm (on the first case): a grid that
    # would pass the limit so is refused before it is expanded and checked setting by setting.
    settings = _settings(w, doc, preset, runs_each=len(algorithms) * len(seeds))
    cases, grids = _cases(w, doc)
    chunk = doc.get("chunk", 10)
    if isinstance(chunk, bool) or not isinstance(chunk, int) or chunk < 1:
        raise w.error("chunk", f"expected a whole number of seeds per task, at least 1, got {chunk!r}")
    reference = doc.get("reference", True)
    if not isinstance(reference, bool):
        raise w.error("reference", f"expected true (a reference A* for c*, the default) or false, got {reference!r}")
    runs = len(cases) * len(algorithms) * len(settings) * len(seeds)
    if runs > MAX_CAMPAIGN_RUNS:
        raise w.error("", f"{len(cases)} cases x {len(algorithms)} algorithms x {len(settings)} settings x "
                          f"{len(seeds)} seeds = {runs} runs, more than the limit of {MAX_CAMPAIGN_RUNS} a campaign")
    return Campaign(path=p, name=str(doc.get("name", p.stem)), description=str(doc.get("description", "")),
                    cases=tuple(cases), algorithms=tuple(algorithms), settings=tuple(settings),
                    seeds=seeds, chunk=chunk, grids=grids, reference=reference)


def _no_unknown(w: _Where, where: str, table: Mapping[str, Any], known: Set[str]) -> None:
    unknown = sorted(set(table) - known)
    if unknown:
        raise w.error(where, f"unknown key {unknown[0]!r} (known: {', '.join(sorted(known))})")


def _tables(w: _Where, doc: Mapping[str, Any], name: str) -> List[Dict[str, Any]]:
    """The ``[[name]]`` tables of the file."""
    tables = doc.get(name, [])
    if not isinstance(tables, list) or not all(isinstance(t, dict) for t in tables):
        raise w.error(name, f"expected [[{name}]] tables")
    return tables


def _algorithms(w: _Where, value: Any) -> List[str]:
    if isinstance(value, str):
        value = [value]
    if not isinstance(value, list) or not value:
        raise w.error("algorithms", f"expected a list of algorithms, got {value!r}")
    for a in value:
        try:
            check_algorithm(a)
        except Error as e:
            raise w.error("algorithms", str(e)) from None
    if len(set(value)) != len(value):
        raise w.error("algorithms", "an algorithm is listed twice")
    return list(value)


def _seeds(w: _Where, value: Any) -> Tuple[int, ...]:
    """``seeds = 100`` (0..99), ``seeds = {first = 100, count = 50}`` or a list of seeds."""
    if isinstance(value, dict):
        _no_unknown(w, "seeds", value, {"first", "count"})
        first, count = value.get("first", 0), value.get("count")
        if not all(isinstance(v, int) and not isinstance(v, bool) for v in (first, count)):
            raise w.error("seeds", "expected {first = N, count = M} with whole numbers")
        seeds = list(range(first, first + _seed_count(w, count)))
    elif isinstance(value, int) and not isinstance(value, bool):
        seeds = list(range(_seed_count(w, value)))
    elif isinstance(value, list) and all(isinstance(v, int) and not isinstance(v, bool) for v in value):
        seeds = list(value)
    else:
        raise w.error("seeds", f"expected a count, {{first, count}} or a list of seeds, got {value!r}")
    if not seeds:
        raise w.error("seeds", "no seeds")
    if len(set(seeds)) != len(seeds):
        raise w.error("seeds", "a seed is listed twice")
    if not all(0 <= s < 2**64 for s in seeds):
        raise w.error("seeds", "seeds must lie in [0, 2**64)")
    return tuple(seeds)


def _seed_count(w: _Where, count: Any) -> int:
    if count > MAX_CAMPAIGN_RUNS:  # before the list of them is made
        raise w.error("seeds", f"{count} seeds is more than the limit of {MAX_CAMPAIGN_RUNS} runs a campaign")
    return count


def _checked_setting(w: _Where, where: str, name: str, preset: str, params: Dict[str, Any]) -> Setting:
    if preset not in PRESETS:
        raise w.error(where, f"unknown preset {preset!r} (known: {', '.join(PRESETS)})")
    s = Setting(name, preset, params)
    try:
        s.resolved()  # the C++ parameter table names an unknown parameter or a value out of range
    except (ValueError, TypeError) as e:
        raise w.error(where, str(e)) from None
    return s


def _settings(w: _Where, doc: Mapping[str, Any], preset: str, runs_each: int = 1) -> List[Setting]:
    """``[[setting]]`` tables (a name, an optional preset, parameters) or a ``[grid]`` of
    parameter lists, expanded; ``[params]`` applies under every setting."""
    common = doc.get("params", {})
    if not isinstance(common, dict):
        raise w.error("params", "expected a table of parameters")
    if "setting" in doc and "grid" in doc:
        raise w.error("", "give [[setting]] tables or a [grid], not both")
    settings: List[Setting] = []
    if "grid" in doc:
        grid = doc["grid"]
        if not isinstance(grid, dict) or not grid:
            raise w.error("grid", "expected a table of parameter = [values]")
        names = list(grid)
        values = [v if isinstance(v, list) else [v] for v in grid.values()]
        for n, v in zip(names, values):
            if not v:
                raise w.error(f"grid.{n}", "no values")
            seen_values: Set[str] = set()
            for x in v:  # a value given twice would name every setting with it twice
                if str(x) in seen_values:
                    raise w.error(f"grid.{n}", f"{shown(x)} given twice")
                seen_values.add(str(x))
        count = math.prod(len(v) for v in values)
        if count > MAX_CAMPAIGN_SETTINGS:  # before they are expanded
            raise w.error("grid", f"{' x '.join(str(len(v)) for v in values)} settings is more than the limit "
                                  f"of {MAX_CAMPAIGN_SETTINGS} settings a campaign")
        if count * runs_each > MAX_CAMPAIGN_RUNS:
            raise w.error("grid", f"{' x '.join(str(len(v)) for v in values)} settings x {runs_each} runs each "
                                  f"(algorithms x seeds) is more than the limit of {MAX_CAMPAIGN_RUNS} runs a campaign")
        for combo in itertools.product(*values):
            name = ",".join(f"{n}={v}" for n, v in zip(names, combo))
            settings.append(_checked_setting(w, f"grid ({name})", name, preset, {**common, **dict(zip(names, combo))}))
    elif "setting" in doc:
        tables = _tables(w, doc, "setting")
        if len(tables) > MAX_CAMPAIGN_SETTINGS:
            raise w.error("setting", f"{len(tables)} settings is more than the limit of {MAX_CAMPAIGN_SETTINGS}")
        for i, t in enumerate(tables, 1):
            label = t.get("name")
            if not isinstance(label, str) or not label:
                raise w.error(f"setting {i}", "needs a name")
            params = {k: v for k, v in t.items() if k not in ("name", "preset")}
            settings.append(_checked_setting(w, f"setting {label!r}", label, str(t.get("preset", preset)),
                                             {**common, **params}))
    else:
        settings.append(_checked_setting(w, "params", "default", preset, dict(common)))
    seen: Set[str] = set()
    for s in settings:  # one pass: a grid may hold up to MAX_CAMPAIGN_RUNS settings
        if s.name in seen:
            raise w.error("setting", f"two settings are named {s.name!r}")
        seen.add(s.name)
    return settings


def _rule(w: _Where, where: str, table: Mapping[str, Any], default: str) -> str:
    return rule_of(table, default, f"{w.path}: {where}")


def _near(w: _Where, where: str, base: Path, name: Any) -> Path:
    return file_near(base, name, f"{w.path}: {where}")


def _grid(w: _Where, where: str, path: Path, cache: Dict[Path, Grid]) -> Grid:
    try:
        key = path.resolve()
        if key not in cache:
            cache[key] = Grid.from_file(path)
    except FileNotFoundError:
        raise w.error(f"{where}.map", f"no such file: {path}") from None
    except (ValueError, OSError) as e:  # OSError: resolve() meeting a name the system refuses
        message = str(e) if str(e).startswith(str(path)) else f"{path}: {e}"
        raise w.error(f"{where}.map", message) from None
    return cache[key]


def _cell(w: _Where, where: str, grid: Grid, value: Any) -> int:
    """A serial, or [x, y] with y = 0 the bottom row; on the map and free."""
    try:
        if isinstance(value, list) and len(value) == 2:
            serial = grid.serial(*value)
        elif isinstance(value, int) and not isinstance(value, bool):
            serial = checked_serial(value, grid.size)
        else:
            raise Error(f"expected a serial or [x, y], got {value!r}")
    except (ValueError, TypeError) as e:
        raise w.error(where, str(e)) from None
    if not grid.is_free(serial):
        raise w.error(where, f"cell {serial} is an obstacle")
    return serial


def _cases(w: _Where, doc: Mapping[str, Any]) -> Tuple[List[Case], Dict[str, Grid]]:
    base = w.path.parent
    cache: Dict[Path, Grid] = {}
    cases: List[Case] = []
    grids: Dict[str, Grid] = {}
    for i, t in enumerate(_tables(w, doc, "case"), 1):
        where = f"case {t.get('id', i)!r}" if "id" in t else f"case {i}"

        def cell(map_path: Path, key: str, value: Any, where: str = where) -> int:
            return _cell(w, f"{where}.{key}", _grid(w, where, map_path, cache), value)

        case = case_from_table(t, base, f"{w.path}: {where}", CASE_KEYS, DEFAULT_DIAGONAL_RULE, cell)
        cases.append(case)
        grids[case.id] = _grid(w, where, case.map, cache)
    for i, t in enumerate(_tables(w, doc, "scen"), 1):
        for case, grid in _scen_cases(w, f"scen {i}", t, base, cache):
            cases.append(case)
            grids[case.id] = grid
    if not cases:
        raise w.error("", "no cases: give [[case]] or [[scen]] tables")
    ids = [c.id for c in cases]
    if len(set(ids)) != len(ids):
        raise w.error("case", f"two cases have the id {next(i for i in ids if ids.count(i) > 1)!r}")
    return cases, grids


def _scen_cases(w: _Where, where: str, t: Mapping[str, Any], base: Path,
                cache: Dict[Path, Grid]) -> Iterator[Tuple[Case, Grid]]:
    """A selection of a Moving AI ``.scen`` file: the scenarios of ``bucket`` (all when not
    given), then ``count`` of them from the ``first`` (0-based, within the selection). Case ids
    are ``ID_N`` with N the scenario's 0-based place in the file, whatever the selection."""
    _no_unknown(w, where, t, SCEN_KEYS)
    if "scen" not in t:
        raise w.error(where, "has no 'scen'")
    scen_path = _near(w, f"{where}.scen", base, t["scen"])
    try:
        scenarios = read_scenarios(scen_path)
    except FileNotFoundError:
        raise w.error(f"{where}.scen", f"no such file: {scen_path}") from None
    except ValueError as e:
        raise w.error(f"{where}.scen", str(e)) from None
    numbered = list(enumerate(scenarios))
    if "bucket" in t:
        numbered = [(n, s) for n, s in numbered if s.bucket == t["bucket"]]
    first, count = t.get("first", 0), t.get("count", len(numbered))
    for k, v in (("first", first), ("count", count)):
        if isinstance(v, bool) or not isinstance(v, int) or v < 0:
            raise w.error(f"{where}.{k}", f"expected a whole number >= 0, got {v!r}")
    numbered = numbered[first:first + count]
    if not numbered:
        raise w.error(where, f"selects no scenario of {scen_path}")
    prefix = str(t.get("id", scen_path.name.split(".")[0]))
    rule = _rule(w, where, t, "only_when_no_obstacle")  # Moving AI's optima forbid corner cutting
    for n, s in numbered:
        map_path = _near(w, f"{where}.map", base, t["map"]) if "map" in t else scen_path.parent / Path(s.map).name
        grid = _grid(w, where, map_path, cache)
        if (grid.width, grid.height) != (s.map_width, s.map_height):
            raise w.error(where, f"scenario {n} is for a {s.map_width} x {s.map_height} map, "
                                 f"{map_path} is {grid.width} x {grid.height}")
        sid = f"{prefix}_{n}"
        try:
            start, goal = s.start_serial(grid), s.goal_serial(grid)
        except ValueError as e:
            raise w.error(f"{where} scenario {n}", str(e)) from None
        for what, serial in (("start", start), ("goal", goal)):
            if not grid.is_free(serial):
                raise w.error(f"{where} scenario {n}", f"{what} cell {serial} is an obstacle")
        yield Case(id=sid, map=map_path, start=start, goal=goal, diagonal=rule,
                   description=f"{scen_path.name} line {s.line} (bucket {s.bucket}, optimum {s.optimal_length:g})"), grid


def check_records(campaign: Campaign, records: Iterable[Mapping[str, Any]], where: str) -> None:
    """Finished runs (from ``where``) must be runs of this campaign: the same case, rule, preset
    and parameter values under their key. A campaign whose file changed under the same names
    would otherwise mix two experiments in one record."""
    cases = {c.id: c for c in campaign.cases}
    settings = {s.name: (s.preset, s.resolved()) for s in campaign.settings}
    keys = set(campaign.keys())
    for r in records:
        key = run_key(r)
        if key not in keys:
            raise Error(f"{where} holds run {_key_text(key)}, which this campaign does not have; "
                        "use another --out for a different campaign")
        case, (preset, params) = cases[key[0]], settings[key[2]]
        expected: Dict[str, Any] = {"start": case.start, "goal": case.goal, "diagonal": case.diagonal,
                                    "preset": preset, **{f"param_{k}": v for k, v in params.items()}}
        for k, v in expected.items():
            if r.get(k) != v:  # 5 == 5.0: TOML's int for a float parameter is the same value
                raise Error(f"{where}: run {_key_text(key)} has {k} = {r.get(k)!r}, the campaign now "
                            f"gives {v!r}; use another --out for a different campaign")


def _key_text(key: RunKey) -> str:
    return f"(case {key[0]!r}, {key[1]}, setting {key[2]!r}, seed {key[3]})"


def describe(campaign: Campaign) -> List[str]:
    """What the campaign holds, a line per part (for --check and the summary)."""
    lines = [f"campaign {campaign.name!r} ({campaign.path}): {campaign.runs} runs"]
    lines.append(f"  cases ({len(campaign.cases)}): " + ", ".join(c.id for c in campaign.cases[:12])
                 + (", ..." if len(campaign.cases) > 12 else ""))
    lines.append(f"  algorithms: {', '.join(campaign.algorithms)}")
    for s in campaign.settings:
        over = ", ".join(f"{k}={v}" for k, v in s.params.items())
        lines.append(f"  setting {s.name!r}: preset {s.preset}" + (f", {over}" if over else ""))
    seeds = campaign.seeds
    contiguous = list(seeds) == list(range(seeds[0], seeds[0] + len(seeds)))
    lines.append(f"  seeds: {len(seeds)} (" + (f"{seeds[0]}..{seeds[-1]}" if contiguous else "listed")
                 + f"), {campaign.chunk} per task")
    return lines


def sort_records(campaign: Campaign, records: Sequence[Mapping[str, Any]]) -> List[Mapping[str, Any]]:
    """Records in the campaign's order (case, setting, algorithm as in the file; then seed):
    the file holds them in the order they finished."""
    order = campaign.order()
    return sorted(records, key=lambda r: (order.get((r["case"], r["setting"], r["algorithm"]), -1), r["seed"]))

