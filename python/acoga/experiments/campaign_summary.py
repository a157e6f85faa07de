"""A campaign's summary, computed from ``DIR/runs.jsonl`` alone with the experiments' code:
``DIR/indexes.csv`` (the thesis's indexes per case, setting and algorithm), ``DIR/summary.md``
and, per case and setting, the evolution and length plots in ``DIR/plots/``."""

from __future__ import annotations

import math
import re
import statistics
from pathlib import Path
from typing import Any, Dict, List, Mapping, Optional, Sequence, Tuple

from ..errors import Error
from .campaign import Campaign, describe, sort_records
from .campaign_run import RUNS, RunStats
from .machine import machine_info
from .records import read_jsonl
from .tables import group_records, index_markdown, index_rows, markdown_table, write_table_csv

BY = ("preset", "case", "setting", "algorithm")


def write_summary(campaign: Campaign, out: Path, stats: Optional[RunStats] = None, plots: bool = True) -> Path:
    """Write the summary of the runs in ``out``; returns the path of ``summary.md``."""
    records = sort_records(campaign, read_jsonl(out / RUNS))
    if not records:
        raise Error(f"{out / RUNS} holds no runs")
    rows = index_rows(records, by=BY)
    write_table_csv(rows, out / "indexes.csv")
    figures = _plots(campaign, records, out) if plots else []
    m = machine_info()
    lines = [f"# Campaign `{campaign.name}`", ""]
    if campaign.description:
        lines += [campaign.description, ""]
    lines += ["```", *describe(campaign), "```", "",
              f"- Runs in `{RUNS}`: {len(records)} of {campaign.runs}.",
              f"- Machine of this summary: {m['cpu']}, {m['cores']} cores, {m['system']}; acoga {m['acoga']}."]
    if stats is not None and stats.ran:
        lines.append(f"- Last call: {stats.ran} runs in {stats.seconds:.1f} s ({stats.rate:.1f} runs/s) on {stats.where}.")
    lines += ["", "## Across cases", "", _across_cases(rows), "",
              "## Indexes per case (`indexes.csv`)", "", index_markdown(rows), ""]
    if figures:
        lines += ["## Plots", ""]
        lines += [f"![{caption}]({name})" for name, caption in figures]
        lines.append("")
    path = out / "summary.md"
    path.write_text("\n".join(lines))
    return path


def _across_cases(rows: Sequence[Mapping[str, Any]]) -> str:
    """Per setting and algorithm, the mean over cases of the success rate and of E_O, E_R."""
    groups: Dict[Tuple[str, str], List[Mapping[str, Any]]] = {}
    for r in rows:
        groups.setdefault((r["setting"], r["algorithm"]), []).append(r)

    def mean(values: List[float]) -> float:
        finite = [v for v in values if v is not None and math.isfinite(v)]
        return statistics.mean(finite) if finite else math.nan

    body = [[s, a.upper(), len(g), sum(r["runs"] for r in g), mean([r["success_rate"] for r in g]),
             mean([r["best_pct"] for r in g]), mean([r["robustness_pct"] for r in g])]
            for (s, a), g in groups.items()]
    return markdown_table(["setting", "algorithm", "cases", "runs", "mean at c* %", "mean E_O %", "mean E_R %"],
                          body)


def _safe(name: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.=-]+", "_", name)


def _plots(campaign: Campaign, records: Sequence[Mapping[str, Any]], out: Path) -> List[Tuple[str, str]]:
    from .. import plots

    (out / "plots").mkdir(exist_ok=True)
    figures = []
    for (case, setting), recs in group_records(records, by=("case", "setting")).items():
        by_alg = {a: rs for (a,), rs in group_records(recs, by=("algorithm",)).items()}
        optimum = recs[0]["optimal_length"]
        stem = f"plots/{_safe(case)}__{_safe(setting)}"
        label = f"{case}, setting {setting}"
        plots.plot_evolution(by_alg, out / f"{stem}_evolution.png", optimum=optimum,
                             title=f"{label}: median over {len(recs) // len(by_alg)} runs, quartile bands")
        plots.plot_distribution(by_alg, out / f"{stem}_lengths.png", title=label, optimum=optimum)
        figures += [(f"{stem}_evolution.png", f"{label}: best and mean length against iteration"),
                    (f"{stem}_lengths.png", f"{label}: best length of each run")]
    return figures

