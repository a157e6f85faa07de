"""The planners' registry, as the C++ core declares it (``registry.hpp``): one
:class:`Planner` a planner, in the core's order. Everything in the package that lists or
describes planners (the names, the figures' colours, the animation's phases, the thesis's
four) reads it, so a planner added to the core appears here, and everywhere, by itself."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping, Tuple

from . import _core
from ._internal import as_name, unknown_name
from .errors import Error

#: The kinds of history row, by the value of the history's ``phase`` column: 0 rows of paths
#: (GA generations; a population, or a single path), 1 colony rows (with a pheromone field).
PHASES: Tuple[str, ...] = ("ga", "aca")


@dataclass(frozen=True)
class PlannerPhase:
    """One phase of a planner's run, in the order it runs."""

    #: The kind of its history rows, "ga" (rows of paths) or "aca" (colony rows).
    kind: str
    #: The parameter that bounds its rows (``"iterations"``, ``"generations"``).
    rows: str
    #: For rows of paths, the parameter that sizes them (``"population"``); empty for one path
    #: and for colony rows.
    paths: str


@dataclass(frozen=True)
class Planner:
    """A planner as the registry describes it."""

    #: The name :func:`acoga.plan` and ``--algorithm`` take.
    name: str
    #: What tables and figures call it (``"ACA-GA"``).
    label: str
    #: Whether it is one of the thesis's four planners (``acoga reproduce`` runs those).
    thesis: bool
    #: Whether it keeps a pheromone field (``keep_pheromone=True`` hands it back).
    pheromone: bool
    #: Whether it evolves a population of paths.
    population: bool
    #: Its phases, in the order they run.
    phases: Tuple[PlannerPhase, ...]
    #: The parameters it reads (changing any other leaves its result as it is).
    params: Tuple[str, ...]
    #: Its colour in figures (a Matplotlib colour).
    color: str
    #: What it is, in a line.
    summary: str

    def rows(self, params: Mapping[str, object]) -> int:
        """The most history rows a run with these (resolved) parameters can have."""
        return sum(int(params[ph.rows]) for ph in self.phases)  # type: ignore[call-overload]


def _planner(d: dict) -> Planner:
    phases = tuple(PlannerPhase(PHASES[p["kind"]], p["rows"], p["paths"]) for p in d["phases"])
    return Planner(**{**d, "phases": phases, "params": tuple(d["params"])})


#: Every planner, in the core's order.
PLANNERS: Tuple[Planner, ...] = tuple(_planner(d) for d in _core.algorithm_specs())
#: Every planner's name (what :func:`acoga.plan` takes), in the core's order.
ALGORITHMS: Tuple[str, ...] = tuple(p.name for p in PLANNERS)
#: The thesis's four planners, the ones ``acoga reproduce`` and its conclusions are about.
THESIS_ALGORITHMS: Tuple[str, ...] = tuple(p.name for p in PLANNERS if p.thesis)


#: The planner ``plan``, ``acoga plan`` and ``acoga animate`` run when none is named (acoga-bench's too).
DEFAULT_ALGORITHM = "aca-ga"

# A* is no planner here but the reference every run is measured by: the same answer from the
# Python API and the command line, each naming the call that gives A*'s path.
ASTAR_REFUSED = ("'astar' is not a planner: A* is the reference each run is measured by (its length is "
                 "Result.optimal_length); acoga.shortest_path(grid, start, goal) gives its path, and "
                 "`acoga plan --shortest-path` on the command line")


def check_algorithm(name: object) -> str:
    """A planner's name, checked: ``astar`` and unknown names are an :class:`Error` that says
    what to do instead ("did you mean" for a misspelling)."""
    name = as_name(name, "algorithm")
    if name == "astar":
        raise Error(ASTAR_REFUSED)
    if name not in ALGORITHMS:
        raise Error(unknown_name("algorithm", name, ALGORITHMS))
    return name


def planner(name: str) -> Planner:
    """The registry's entry for a planner.

    Raises
    ------
    Error
        When no planner has that name; the message suggests the closest and lists those that do.
    """
    check_algorithm(name)
    return next(p for p in PLANNERS if p.name == name)
