"""The ``acoga`` command line."""

from __future__ import annotations

import argparse
import contextlib
import math
import os
import shutil
import sys
import textwrap
from pathlib import Path
from typing import Any, Callable, Dict, Iterator, List, Optional, Sequence, Union

from .._core import __version__
from .._internal import unknown_name
from ..animation import DEFAULT_DPI, DEFAULT_FPS, DEFAULT_MAX_BYTES, DEFAULT_MAX_FRAMES
from ..dynamic import DEFAULT_RESET_RADIUS, DEFAULT_REUSE, REUSES
from ..errors import Error
from ..grid import Grid
from ..paths import DEFAULT_DIAGONAL_RULE, DIAGONAL_RULES, check_path, shortest_path
from ..planners import DEFAULT_ALGORITHM, check_algorithm
from ..planning import (ALGORITHMS, PRESETS, ParamValue, check_preset, parameters, parse_param, plan, presets,
                        relative_gap)
from . import maps as cli_maps


# Larger maps are not drawn as text: a screen cannot show them, and --plot FILE draws any map.
ASCII_MAP_MAX = 120


def ascii_map(grid: Grid, path: Sequence[int] = ()) -> str:
    """The map as text, top row first: ``#`` obstacle, ``.`` free, ``*`` path, ``S``/``G`` its
    ends; for a map wider or taller than ``ASCII_MAP_MAX`` cells, a line saying so."""
    if max(grid.width, grid.height) > ASCII_MAP_MAX:
        return (f"(the {grid.width} x {grid.height} map is too large to draw as text; "
                "--plot FILE draws it)")
    a = grid.to_array()
    rows = [["#" if v else "." for v in row] for row in a]
    for i, s in enumerate(path):
        x, y = grid.xy(s)
        mark = "S" if i == 0 else "G" if i == len(path) - 1 else "*"
        rows[grid.height - 1 - y][x] = mark
    return "\n".join("".join(r) for r in rows)


def parse_param_options(items: Sequence[str]) -> Dict[str, ParamValue]:
    """``NAME=VALUE`` strings to typed parameter values, read by the C++ parameter table."""
    out: Dict[str, ParamValue] = {}
    for item in items:
        name, sep, text = item.partition("=")
        if not sep or not name:
            raise Error(f"--param takes NAME=VALUE, got {item!r}")
        out[name] = parse_param(name, text)
    return out


def _cmd_plan(args: argparse.Namespace) -> int:
    if args.shortest_path and args.algorithm is not None:
        raise Error("give --algorithm or --shortest-path, not both: A* is the reference, not a planner")
    algorithm = "astar" if args.shortest_path else check_algorithm(args.algorithm or DEFAULT_ALGORITHM)
    raw = cli_maps.read(args)
    loaded = cli_maps.prepare(args, raw)
    grid = loaded.grid
    q = cli_maps.query(args, loaded)
    start, goal = q.start, q.goal
    record: Dict[str, object] = {"map": str(args.map)}
    if args.shortest_path:
        length, path = shortest_path(grid, start, goal, args.diagonal)
        optimum = length
        record.update(algorithm="astar", diagonal=args.diagonal, start=start, goal=goal, path=path,
                      status="solved" if path else "unreachable")
    else:
        overrides: Dict[str, ParamValue] = parse_param_options(args.param)
        r = plan(grid, start, goal, algorithm, args.seed, args.diagonal, preset=args.preset,
                 reference=not args.no_reference, **overrides)  # type: ignore[arg-type]
        length, path, optimum = r.length, r.path, r.optimal_length
        record.update(r.to_dict(history=False))
    valid = bool(path) and check_path(grid, start, goal, path, args.diagonal)[0]
    record.update(length=length if path else None, optimal_length=optimum if path else None, valid=valid)
    if args.plot:
        from ..plots import plot_path

        label = "A*" if args.shortest_path else algorithm.upper()
        plot_path(loaded, path, args.plot, title=f"{label} on {Path(args.map).name}", start=start, goal=goal,
                  occupancy=cli_maps.plot_occupancy(args, raw), diagonal=args.diagonal, label=label,
                  optimum=not args.shortest_path)
    output = args.output_format or ("json" if args.json else "text")
    failed = q.failed(f"no path: {record['status']}")
    if output == "csv":
        if not path:
            print(f"acoga: {failed}", file=sys.stderr)
            return 1
        sys.stdout.write(cli_maps.path_csv(loaded, path))
        return 0
    if output == "json":
        record.update(cli_maps.world_record(loaded, q, path, length))
        print(cli_maps.dumps(record))
        return 0 if path else 1
    print("\n".join(_plan_text(args, loaded, q, algorithm, path, length, optimum, failed)))
    return 0 if path else 1


def _plan_text(args: argparse.Namespace, m: cli_maps.LoadedMap, q: cli_maps.Query, algorithm: str,
               path: Sequence[int], length: float, optimum: float, failed: str) -> List[str]:
    """``acoga plan``'s text output: lengths in metres (cells beside) and the path as world
    points on a map with a resolution, in cells and serials otherwise."""
    grid, res = m.grid, m.info.resolution
    metres = cli_maps.in_metres(args, m)
    cell = f", cells of {res:g} m" if metres else ""
    lines = [f"map {args.map}: {grid.width} x {grid.height}{cell}, {grid.obstacle_count} obstacles"]
    extra = "" if algorithm == "astar" else f", seed {args.seed}, preset {args.preset}"
    lines.append(f"{algorithm}, diagonal rule {args.diagonal}{extra}, {q.start} -> {q.goal}")
    if metres:
        lines.append(f"start {cli_maps.world_text(m, [q.start])}, goal {cli_maps.world_text(m, [q.goal])} (m)")
    lines += cli_maps.query_lines(args, m, q)
    if not path:
        return lines + [failed]

    def against(optimum_text: str) -> str:
        """What the length is measured by: c* and the gap, or why there is none."""
        if math.isnan(optimum):
            return "no reference A* (--no-reference): no optimum or gap"
        return f"optimum {optimum_text}, gap {100 * relative_gap(length, optimum):.2f}%"

    astar = algorithm == "astar"
    if metres:
        opt = "" if astar else "; " + against(f"{optimum * res:.4f} m")
        lines.append(f"length {length * res:.4f} m ({length:.4f} cells{opt}), {len(path)} cells")
        lines.append("path (m) " + cli_maps.world_text(m, path))
    else:
        opt = "" if astar else f" ({against(f'{optimum:.4f}')})"
        lines.append(f"length {length:.4f}{opt}, {len(path)} cells")
        lines.append("path " + "-".join(map(str, path)))
    return lines + [ascii_map(grid, path)]


def _cmd_animate(args: argparse.Namespace) -> int:
    from ..animation import animate

    algorithm = check_algorithm(args.algorithm)
    loaded = cli_maps.load(args)
    q = cli_maps.query(args, loaded)
    if args.every is not None and args.every < 1:
        raise Error(f"--every {args.every}: the snapshot interval must be 1 or more iterations")
    overrides: Dict[str, ParamValue] = parse_param_options(args.param)
    for line in cli_maps.query_lines(args, loaded, q):
        print(line)
    written, run = animate(loaded, q.start, q.goal, args.out, algorithm, args.seed, args.diagonal,
                           preset=args.preset, every=args.every, max_frames=args.max_frames,
                           max_bytes=args.max_kb * 1000, fps=args.fps, dpi=args.dpi,
                           **overrides)  # type: ignore[arg-type]
    resolution = loaded.info.resolution
    metres = f" ({run.length * resolution:.3f} m)" if resolution != 1 else ""
    length = (f"length {run.length:.4f}{metres}, optimum {run.optimal_length:.4f}" if run.path
              else q.failed(f"no path ({run.status})"))
    print(f"wrote {written.file}: {written.frames} frames (iterations {written.iterations[0]} to "
          f"{written.iterations[-1]} of {run.history.iterations}), {written.bytes / 1000:.0f} KB at "
          f"{written.dpi:g} dpi; {run.algorithm}, seed {run.seed}, {length}")
    return 0


def _add_case_arguments(p: argparse.ArgumentParser, seed_help: str = "random seed (default 0)") -> None:
    """The map, start, goal and seed of the commands that plan on one map (plan, animate,
    experiment): one wording, so that their help says the same of the same option."""
    p.add_argument("map", help="map file: ROS .yaml, PGM / PNG, .npy, Moving AI .map, 0/1 text")
    p.add_argument("--start", help="start cell: serial (1 = bottom-left) or x,y with y = 0 the bottom row "
                                   "(default on the thesis's maps 1; other maps need a start)")
    p.add_argument("--goal", help="goal cell: serial or x,y (default on the thesis's maps the last serial, "
                                  "top-right; other maps need a goal)")
    p.add_argument("--seed", type=int, default=0, help=seed_help)


def _add_planner_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--diagonal", default=DEFAULT_DIAGONAL_RULE, choices=DIAGONAL_RULES,
                   help=f"when a diagonal move may pass an obstacle corner (default {DEFAULT_DIAGONAL_RULE}; "
                        "the thesis's maps use always)")
    p.add_argument("--preset", default="default", choices=PRESETS,
                   help="the parameters' values before --param changes them (default: default; the presets' "
                        "table below). A preset is no parameter: --param preset=... is refused")
    p.add_argument("--param", action="append", default=[], metavar="NAME=VALUE",
                   help="set a parameter, e.g. --param beta=7 (repeatable; see `acoga params`)")
    p.epilog = presets_help()
    p.formatter_class = _KeepsPresetsTable


PRESETS_HEADING = "presets (--preset NAME): what each sets; what it is for"


def presets_help() -> str:
    """The presets' table for a command's help, wrapped to 79 columns."""
    rows = [textwrap.fill(f"{p.adds}; for {p.purpose}", 79, initial_indent=f"  {p.name:9}",
                          subsequent_indent=" " * 11) for p in presets()]
    return "\n".join([PRESETS_HEADING, *rows])


class _KeepsPresetsTable(argparse.HelpFormatter):
    """argparse's formatter, which wraps every text as one paragraph, except the presets' table."""

    def _fill_text(self, text: str, width: int, indent: str) -> str:
        return text if text.startswith(PRESETS_HEADING) else super()._fill_text(text, width, indent)


def _add_planner_option(p: argparse.ArgumentParser, default: Optional[str] = DEFAULT_ALGORITHM) -> None:
    """--algorithm, one wording and one default for every subcommand that runs one planner."""
    p.add_argument("--algorithm", default=default, metavar="NAME",
                   help=f"planner, one of {', '.join(ALGORITHMS)} (default {DEFAULT_ALGORITHM}, as acoga.plan's)")


def _cmd_experiment(args: argparse.Namespace) -> int:
    from ..experiments.experiment import Case, run_experiment
    from ..experiments.records import write_jsonl
    from ..experiments.tables import index_markdown, index_rows, write_table_csv
    from ..plots import plot_distribution, plot_evolution, plot_paths_grid

    algorithms = [check_algorithm(a.strip()) for a in args.algorithms.split(",") if a.strip()]
    if not algorithms:
        raise Error("--algorithms: name at least one planner")
    loaded = cli_maps.load(args)
    q = cli_maps.query(args, loaded)
    case = Case(id=Path(args.map).stem, map=Path(args.map), start=q.start, goal=q.goal, diagonal=args.diagonal)
    overrides: Dict[str, ParamValue] = parse_param_options(args.param)
    for line in cli_maps.query_lines(args, loaded, q):
        print(line)
    exp = run_experiment(case, algorithms, runs=args.runs, seed=args.seed, preset=args.preset,
                         workers=args.workers, grid=loaded.grid, **overrides)  # type: ignore[arg-type]
    with _output_folder(Path(args.out)) as out:
        write_jsonl(exp.records, out / "runs.jsonl")
        rows = index_rows(exp.records)
        write_table_csv(rows, out / "indexes.csv")
        table = index_markdown(rows)
        (out / "indexes.md").write_text(table + "\n")
        by_alg = {a: exp.by_algorithm(a) for a in algorithms}
        optimum = exp.records[0]["optimal_length"]
        plot_evolution(by_alg, out / "evolution.png", title=f"{case.id}: median over {args.runs} runs",
                       optimum=optimum)
        plot_distribution(by_alg, out / "lengths.png", title=case.id, optimum=optimum)
        best = {}
        for a in algorithms:
            found = [r for r in exp.results if r.algorithm == a and r.path]
            best[a] = min(found, key=lambda r: (r.length, r.seed)).path if found else []
        plot_paths_grid(loaded, best, out / "paths.png", title=f"{case.id}: best path of each algorithm",
                        diagonal=case.diagonal, start=case.start, goal=case.goal)
    print(table)
    print(f"wrote {out}/runs.jsonl, indexes.csv, indexes.md, evolution.png, lengths.png, paths.png")
    return 0


@contextlib.contextmanager
def _output_folder(out: Path) -> Iterator[Path]:
    """The folder a command writes into, as it was found if the command fails: the entries it
    added removed, the folders it made too (a failed run leaves nothing behind)."""
    made = [d for d in (out, *out.parents) if not d.exists()]
    before = set(out.iterdir()) if out.is_dir() else set()
    out.mkdir(parents=True, exist_ok=True)
    try:
        yield out
    except BaseException:
        for entry in set(out.iterdir()) - before:
            shutil.rmtree(entry) if entry.is_dir() else entry.unlink()
        for d in made:  # deepest first
            with contextlib.suppress(OSError):
                d.rmdir()
        raise


def _cmd_reproduce(args: argparse.Namespace) -> int:
    from ..experiments.report import reproduce

    presets = [check_preset(p.strip()) for p in args.presets.split(",") if p.strip()]
    if args.runs < 1:
        raise Error("--runs must be at least 1")
    if args.robustness_runs < 0:
        raise Error("--robustness-runs must be 0 or more")
    path = reproduce(Path(args.out), presets=presets, runs=args.runs, workers=args.workers,
                     robustness_runs=args.robustness_runs,
                     progress=not args.no_progress)
    print(f"wrote {path}")
    return 0


def _cmd_campaign(args: argparse.Namespace) -> int:
    from ..experiments.campaign import describe, load_campaign

    campaign = load_campaign(args.file)
    if args.workers is not None and args.scheduler:
        raise Error("--workers sets local threads; on a Dask cluster (--scheduler) its workers run the tasks")
    if args.workers is not None and args.workers < 1:
        raise Error("--workers must be at least 1")
    if args.check:
        print("\n".join(describe(campaign)))
        return 0
    if args.out is None:
        raise Error("campaign: --out DIR is required (or --check)")
    from ..experiments.campaign_run import RUNS, run_campaign
    from ..experiments.campaign_summary import write_summary

    out = Path(args.out)
    stats = run_campaign(campaign, out, scheduler=args.scheduler, workers=args.workers,
                         progress=not args.no_progress)
    if stats.ran:
        print(f"acoga: ran {stats.ran} runs in {stats.seconds:.1f} s ({stats.rate:.1f} runs/s) on {stats.where}",
              file=sys.stderr)
    write_summary(campaign, out, stats, plots=not args.no_plots)
    print(f"wrote {out}/{RUNS} ({stats.total} runs), summary.md, indexes.csv" + ("" if args.no_plots else ", plots/"))
    return 0


class _Parser(argparse.ArgumentParser):
    """argparse's parser, with "did you mean" for a choice it does not know (a subcommand, a
    diagonal rule, a preset), in the words the Python API uses."""

    def _check_value(self, action: argparse.Action, value: Any) -> None:
        if action.choices is not None and value not in action.choices:
            what = "command" if isinstance(action, argparse._SubParsersAction) else "choice"
            raise argparse.ArgumentError(action, unknown_name(what, value, list(action.choices)))


def _command(sub: "argparse._SubParsersAction[_Parser]", run: Callable[[argparse.Namespace], int],
             name: str, help: str, description: str) -> argparse.ArgumentParser:
    """A subcommand's parser, tied to the function that runs it (``main`` calls ``args.run``)."""
    p = sub.add_parser(name, help=help, description=description)
    p.set_defaults(run=run)
    return p


def _cmd_navigate(args: argparse.Namespace) -> int:
    from ..navigation import PRIORS, REPLANNERS, navigate, read_changes

    loaded = cli_maps.load(args)
    q = cli_maps.query(args, loaded)
    prior: Union[str, cli_maps.LoadedMap] = args.prior
    if args.prior not in PRIORS:
        prior = cli_maps.prepare(args, cli_maps.read(argparse.Namespace(**{**vars(args), "map": args.prior})))
    changes = read_changes(args.changes) if args.changes else ()
    planner = {} if args.algorithm in REPLANNERS else dict(
        seed=args.seed, reuse=args.reuse, preset=args.preset, reset_radius=args.reset_radius,
        **parse_param_options(args.param))
    if args.algorithm in REPLANNERS and (args.param or args.preset != "default"):
        raise Error(f"{args.algorithm} is exact: --preset and --param are for the planners")
    if args.gif and not args.gif.lower().endswith(".gif"):
        raise Error(f"--gif {args.gif}: the file must end in .gif")
    n = navigate(loaded, q.start, q.goal, sensor_radius=args.sensor_radius, algorithm=args.algorithm,
                 diagonal=args.diagonal, prior=prior, changes=changes, max_steps=args.max_steps,
                 record=bool(args.gif), reference=args.reference, progress=not args.no_progress, **planner)
    if args.gif:
        from ..navigation import write_gif

        frames = write_gif(n, args.gif)
        print(f"acoga: wrote {args.gif} ({frames} frames)", file=sys.stderr)
    record = {"map": str(args.map), **n.to_dict()}
    if args.json:
        print(cli_maps.dumps(record))
        return 0 if n.reached else 1
    g = loaded.grid
    metres = cli_maps.in_metres(args, loaded)
    unit = (lambda v: f"{v * loaded.info.resolution:.2f} m ({v:.2f} cells)") if metres else (lambda v: f"{v:.2f}")
    cpu = record["replan_cpu_median"], record["replan_cpu_max"]
    lines = [f"map {args.map}: {g.width} x {g.height}, {g.obstacle_count} obstacles",
             f"{n.algorithm}, diagonal rule {n.diagonal}, sensor radius {n.sensor_radius:g} cells, prior {n.prior}, "
             f"{q.start} -> {q.goal}",
             {"reached": f"reached the goal in {n.steps} steps",
              "unreachable": f"stopped after {n.steps} steps: the goal is unreachable on what the robot knows",
              "max_steps": f"stopped at --max-steps after {n.steps} steps"}[n.status],
             f"travelled {unit(n.travelled)}; omniscient c* "
             + (unit(n.omniscient) + f" (ratio {n.travelled / n.omniscient:.3f})" if math.isfinite(n.omniscient)
                and n.omniscient > 0 else "none" if not math.isfinite(n.omniscient) else "0"),
             f"replans {n.replans}; plan CPU {1e3 * n.plan_cpu_seconds:.2f} ms in all"
             + (f", {n.ant_steps} ant steps" if n.reuse is not None else "")
             + (f", a replan {1e3 * cpu[0]:.3f} ms median, {1e3 * cpu[1]:.3f} ms at most" if n.replans else "")]
    if n.replan_gaps:
        lines.append(f"replans over c* on the belief: {100 * record['replan_gap_median']:.2f} % median, "
                     f"{100 * record['replan_gap_max']:.2f} % at most")
    lines.append(("trail (m) " + cli_maps.world_text(loaded, n.trail)) if metres else
                 "trail " + " ".join(f"{x},{y}" for x, y in n.trail_xy))
    print("\n".join(lines))
    return 0 if n.reached else 1


def _parser() -> argparse.ArgumentParser:
    p = _Parser(
        prog="acoga",
        description="Robot path planning on grid maps with ACA, GA, GA-ACA and ACA-GA.",
    )
    p.add_argument("--version", action="version", version=f"acoga {__version__}")
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND")

    plan = _command(
        sub, _cmd_plan, "plan",
        help="plan one path on a map and print it",
        description="Plan one path on a map and print it with a picture of the map.",
    )
    _add_case_arguments(plan)
    _add_planner_option(plan, default=None)
    plan.add_argument("--shortest-path", action="store_true",
                      help="print A*'s shortest path instead of running a planner (acoga.shortest_path; "
                           "'astar' is no planner name, in Python as here)")
    _add_planner_options(plan)
    plan.add_argument("--no-reference", action="store_true",
                      help="no reference A* for the optimum and the gap (acoga.plan's reference=False): an "
                           "unreachable goal is still told, from the map's connectivity")
    plan.add_argument("--json", action="store_true", help="print one JSON object (--output-format json)")
    plan.add_argument("--plot", metavar="FILE", help="also draw the path on the map into FILE (PNG)")
    cli_maps.add_map_arguments(plan)

    anim = _command(
        sub, _cmd_animate, "animate",
        help="draw one run as a GIF: the pheromone field and the paths, iteration by iteration",
        description="Plans one run with snapshots every N iterations and writes them as an animation: "
                    "per frame the pheromone field (log colour scale, obstacles grey), the iteration's best "
                    "path and the best so far, with the iteration and the lengths; the GA's population in GA "
                    "iterations. The snapshots change nothing the run computes. Long runs keep the file "
                    "small: N is chosen so that at most --max-frames frames come out, and a file over "
                    "--max-kb is drawn again at a lower resolution, then with fewer frames.",
    )
    _add_case_arguments(anim)
    anim.add_argument("--out", required=True, metavar="FILE",
                      help="the animation: FILE.gif, or FILE.mp4 where ffmpeg is installed")
    _add_planner_option(anim)
    anim.add_argument("--every", type=int, metavar="N",
                      help="a frame every N iterations, and the last of each phase (default: the smallest N "
                           "that keeps to --max-frames)")
    anim.add_argument("--max-frames", type=int, default=DEFAULT_MAX_FRAMES, metavar="N",
                      help=f"at most N frames, an even stride that keeps the last (default {DEFAULT_MAX_FRAMES})")
    anim.add_argument("--max-kb", type=float, default=DEFAULT_MAX_BYTES / 1000, metavar="KB",
                      help=f"file size limit in kilobytes (default {DEFAULT_MAX_BYTES / 1000:g})")
    anim.add_argument("--fps", type=float, default=DEFAULT_FPS, help=f"frames a second (default {DEFAULT_FPS:g})")
    anim.add_argument("--dpi", type=float, default=DEFAULT_DPI,
                      help=f"resolution to draw at, lowered to meet --max-kb (default {DEFAULT_DPI:g})")
    _add_planner_options(anim)
    cli_maps.add_map_arguments(anim, output_format=False)

    exp = _command(
        sub, _cmd_experiment, "experiment",
        help="many seeded runs of several algorithms on one case, with indexes and plots",
        description="Runs each algorithm RUNS times (seeds SEED..SEED+RUNS-1) on one map and writes "
                    "DIR/runs.jsonl (one run a line), DIR/indexes.csv and .md (the thesis's indexes and "
                    "more), and the plots.",
    )
    _add_case_arguments(exp, seed_help="first seed (default 0)")
    exp.add_argument("--algorithms", default=",".join(ALGORITHMS),
                     help="comma-separated planners (default: every planner)")
    exp.add_argument("--runs", type=int, default=100, help="seeded runs per algorithm (default 100)")
    exp.add_argument("--workers", type=int, default=None, help="threads (default: every core)")
    exp.add_argument("--out", required=True, metavar="DIR",
                     help="output directory (made if missing; a failed experiment leaves it as it was)")
    _add_planner_options(exp)
    cli_maps.add_map_arguments(exp, output_format=False)

    nav = _command(
        sub, _cmd_navigate, "navigate",
        help="drive a robot to a goal on a map it learns as it goes, replanning when its path is blocked",
        description="A robot holds a belief map (cells it has not sensed are free, or as --prior says), moves "
                    "one cell a step along its plan, senses every cell within --sensor-radius cells of it (a "
                    "disc, no occlusion), and replans only when what it sensed blocks the rest of its path. "
                    "--changes FILE changes the true map at given steps (doors that close, pallets that appear). "
                    "Prints whether it arrived, the length it drove beside c* on the true final map, its replans "
                    "and their CPU, and its trail; --json prints the same as one object.",
    )
    _add_case_arguments(nav)
    nav.add_argument("--sensor-radius", type=float, required=True, metavar="R",
                     help="the robot senses every cell whose centre is within R cells of its own (at least 1.5)")
    nav.add_argument("--prior", default="unknown", metavar="unknown|map|FILE",
                     help="what the robot believes before it senses: unknown (every cell free; default), map (the "
                          "true map at the start), or a map file of the same size, loaded as MAP is")
    nav.add_argument("--changes", metavar="FILE",
                     help="changes of the true map: CSV with the header step,x,y,change (change: block or free; "
                          "step 0 before the robot first senses, step k after its k-th move)")
    nav.add_argument("--algorithm", default="dstar-lite", metavar="NAME",
                     help="the replanner: dstar-lite (D* Lite, repairing its last search; default), astar (A* from "
                          f"scratch at each replan), or a planner ({', '.join(ALGORITHMS)}) in a planning session")
    nav.add_argument("--reuse", default=DEFAULT_REUSE, choices=REUSES,
                     help="a planner's replans: none (cold), path (the last path carried over), keep (also the "
                          "pheromone field, the GA's population, SA's solution) or local (keep, reset within "
                          f"--reset-radius of the changes); default {DEFAULT_REUSE}")
    nav.add_argument("--reset-radius", type=float, default=DEFAULT_RESET_RADIUS, metavar="R",
                     help=f"--reuse local's radius in cells (default {DEFAULT_RESET_RADIUS:g})")
    _add_planner_options(nav)
    nav.add_argument("--reference", action="store_true",
                     help="a planner's replans also run A* on the belief, timed apart, for each replan's gap to c* "
                          "(printed; replan_gaps in --json)")
    nav.add_argument("--max-steps", type=int, metavar="N", help="stop after N moves (default 4 x the map's cells)")
    nav.add_argument("--json", action="store_true", help="print one JSON object")
    nav.add_argument("--no-progress", action="store_true",
                     help="no step counter on stderr (shown once a drive takes more than a second)")
    nav.add_argument("--gif", metavar="FILE",
                     help="also draw the drive into FILE.gif: the belief map growing, the sensed disc, the trail and "
                          "the current plan (at most 120 frames)")
    cli_maps.add_map_arguments(nav, output_format=False)

    rep = _command(
        sub, _cmd_reproduce, "reproduce",
        help="rerun the thesis's experiments and write a report beside its numbers",
        description="Runs every thesis case (maps/thesis.toml) with the thesis's four algorithms under the thesis "
                    "preset and the documented defaults, and writes DIR/report.md with tables beside the "
                    "thesis's, figures, the runs as JSON Lines and the indexes as CSV.",
    )
    rep.add_argument("--out", required=True, metavar="DIR", help="output directory")
    rep.add_argument("--runs", type=int, default=100, help="runs per case, algorithm and preset (default 100)")
    rep.add_argument("--presets", default="thesis,default", help="comma-separated presets (default thesis,default)")
    rep.add_argument("--robustness-runs", type=int, default=100, metavar="N",
                     help="seeds a case and algorithm for the table of which conclusions survive the map's "
                          "orientations and the thesis's open readings (default 100; 0 skips it)")
    rep.add_argument("--workers", type=int, default=None, help="threads (default: every core)")
    rep.add_argument("--no-progress", action="store_true", help="no progress bar")

    camp = _command(
        sub, _cmd_campaign, "campaign",
        help="run a campaign (cases x algorithms x settings x seeds, a TOML file) locally or on Dask",
        description="Runs every case x algorithm x parameter setting x seed of a campaign file, in tasks of "
                    "CHUNK seeds, on local threads or on a Dask cluster (--scheduler). Runs are appended to "
                    "DIR/runs.jsonl as tasks finish, one run a line; an interrupted campaign resumes with the "
                    "same command and redoes no finished run. At the end it writes DIR/summary.md, "
                    "DIR/indexes.csv and DIR/plots/. The TOML format is in docs/campaigns.md.",
    )
    camp.add_argument("file", help="campaign file (TOML), e.g. bench/campaigns/smoke.toml")
    camp.add_argument("--out", metavar="DIR", help="output directory; resumes what it holds")
    camp.add_argument("--scheduler", metavar="ADDRESS",
                      help="run on the Dask cluster of this scheduler, e.g. tcp://10.0.0.5:8786 "
                           "(needs pip install 'acoga[dask]'; workers need the same acoga)")
    camp.add_argument("--workers", type=int, default=None, help="local threads (default: every core)")
    camp.add_argument("--check", action="store_true", help="check the file and say what it holds; run nothing")
    camp.add_argument("--no-plots", action="store_true", help="summary tables only")
    camp.add_argument("--no-progress", action="store_true", help="no progress bar")

    params = _command(sub, _cmd_params, "params", help="list the planner parameters",
                      description="The presets (what each sets, what it is for), then every planner parameter: "
                                  "range, value under each preset, meaning.")
    params.add_argument("--markdown", action="store_true", help="as the Markdown table of docs/parameters.md")
    return p


def _cmd_params(args: argparse.Namespace) -> int:
    if args.markdown:
        print(presets_markdown() + "\n\n" + params_markdown())
        return 0
    for pr in presets():
        print(f"preset {pr.name:8} {pr.adds}\n{'':15} for {pr.purpose}")
    print()
    for p in parameters():
        values = "  ".join(f"{name} {p.presets[name]!s:14}" for name in PRESETS)
        print(f"{p.name:15} {p.range_text():32} {values}")
        print(f"{'':15} {p.doc}")
    return 0


def _md_cell(v: object) -> str:
    return str(v).replace("|", "\\|")


def presets_markdown() -> str:
    """The presets' table of docs/parameters.md and the README, which tests/python/test_cli.py
    holds to this."""
    rows = ["| preset | what it sets | what it is for |", "|---|---|---|"]
    return "\n".join(rows + [f"| `{p.name}` | {_md_cell(p.adds)} | {_md_cell(p.purpose)} |" for p in presets()])


def params_markdown() -> str:
    """The parameter table of docs/parameters.md, which tests/python/test_cli.py holds to this."""
    rows = ["| name | range | " + " | ".join(PRESETS) + " | meaning |", "|---|---|" + "---|" * len(PRESETS) + "---|"]
    rows += [f"| `{p.name}` | {_md_cell(p.range_text())} | " + " | ".join(_md_cell(p.presets[n]) for n in PRESETS) +
             f" | {_md_cell(p.doc)} |" for p in parameters()]
    return "\n".join(rows)


def main(argv: Optional[List[str]] = None) -> int:
    args = _parser().parse_args(cli_maps.join_negative_values(sys.argv[1:] if argv is None else argv))
    # The command line writes figures to files, on machines with no display too; the library
    # itself never picks a backend. MPLBACKEND set by the user wins.
    os.environ.setdefault("MPLBACKEND", "Agg")
    try:
        return int(args.run(args))
    except BrokenPipeError:
        # The reader went away (`acoga plan ... | head`): stop quietly. Python would report the
        # failed flush of stdout at exit, so point stdout at /dev/null first.
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0
    except (ValueError, OSError) as e:  # bad input (every acoga.Error is a ValueError): a file, a value, a name
        print(f"acoga: error: {e}", file=sys.stderr)
        return 2
    except RuntimeError as e:  # a run failed
        print(f"acoga: error: {e}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("acoga: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
