"""Run and summarise a small campaign.

Writes a campaign file (TOML: cases x algorithms x parameter settings x seeds; the format is in
docs/campaigns.md, and bench/campaigns/smoke.toml is a fuller example), runs it with the
``acoga campaign`` command, and prints the summary it writes. Run it again with the same
``--out`` and it resumes: finished runs are read back, not redone.

    python examples/small_campaign.py --out /tmp/campaign

``--quick``: 2 seeds, a tiny colony (5 ants, 5 iterations) and no plots, for tests.
Writes OUT/small.toml and, from the campaign, OUT/run/runs.jsonl, summary.md, indexes.csv
(and OUT/run/plots/).
"""

from __future__ import annotations

import argparse
import subprocess
import sys
from pathlib import Path

MAPS = Path(__file__).resolve().parents[1] / "maps"

CAMPAIGN = """\
name = "small"
description = "Two thesis maps and two Moving AI scenarios, two values of beta."
preset = "default"
seeds = {seeds}
chunk = 2

[params]
{params}

[grid]
beta = [3, 5]

[[case]]
id = "map01"
map = "{maps}/map01.map"
start = 1
goal = 100
rule = "always"

[[case]]
id = "map04"
map = "{maps}/map04.map"
start = [0, 0]
goal = [9, 9]
rule = "always"

[[scen]]
id = "random32"
scen = "{maps}/benchmarks/movingai/random-32-32-10-random-1.scen"
first = 0
count = 2
"""


def main(argv: list[str] | None = None) -> None:
    p = argparse.ArgumentParser(description="Write, run and summarise a small campaign.")
    p.add_argument("--out", type=Path, default=Path("campaign"), help="output directory")
    p.add_argument("--quick", action="store_true", help="2 seeds, tiny planner settings, no plots")
    args = p.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)

    toml = args.out / "small.toml"
    toml.write_text(CAMPAIGN.format(seeds=2 if args.quick else 10, maps=MAPS.as_posix(),
                                    params="ants = 5\niterations = 5" if args.quick else ""))
    acoga = [sys.executable, "-m", "acoga", "campaign", str(toml)]
    # --check says what the file holds and runs nothing: cheap, and it catches a typo first.
    subprocess.run(acoga + ["--check"], check=True)
    run = args.out / "run"
    subprocess.run(acoga + ["--out", str(run), "--no-progress"] + (["--no-plots"] if args.quick else []),
                   check=True)
    print((run / "summary.md").read_text())


if __name__ == "__main__":
    main()
