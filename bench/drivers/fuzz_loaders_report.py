"""The runs of bench/fuzz_loaders.sh so far, from their logs (build/fuzz-py/TARGET-DATE.log), as
the markdown table of bench/README.md: per run the seconds, executions, atheris's coverage
(cov: edges of the instrumented Python, ft: features) and corpus at the end, and whether it
stopped on a finding; then the totals per target.

    python3 bench/run.py fuzz_loaders_report [build/fuzz-py]
"""

import argparse
import re
from collections import defaultdict
from pathlib import Path
from typing import List, Optional


def main(argv: Optional[List[str]] = None) -> None:
    ap = argparse.ArgumentParser(prog="bench/run.py fuzz_loaders_report", description=__doc__.split("\n\n")[0])
    ap.add_argument("folder", type=Path, nargs="?", default=Path("build/fuzz-py"))
    folder = ap.parse_args(argv).folder
    rows, totals = [], defaultdict(lambda: [0, 0, 0])
    for log in sorted(folder.glob("*-20*.log"), key=lambda p: p.name.split("-", 1)[1]):
        text = log.read_text(errors="replace")
        target = log.name.split("-")[0]
        done = re.search(r"Done (\d+) runs in (\d+) second", text)
        status = [line for line in text.splitlines() if re.match(r"#\d+\s", line)]
        last = status[-1] if status else ""
        cov = re.search(r"cov: (\d+) ft: (\d+) corp: (\d+)/(\S+)", last)
        execs = int(re.search(r"stat::number_of_executed_units: (\d+)", text).group(1)) if "stat::number_of" in text else 0
        finding = re.search(r"Finding: ([^\n]{0,90})", text)
        if not finding and "ERROR: libFuzzer: timeout" in text:
            finding = re.search(r"(timeout after \d+ seconds)", text)
        seconds = int(done.group(2)) if done else None
        rate = re.search(r"stat::average_exec_per_sec:\s+(\d+)", text)
        if seconds is None and rate and int(rate.group(1)) > 0:  # stopped by a finding: its time from its rate
            seconds = round(execs / int(rate.group(1)))
        rows.append((log.name, target, seconds, execs, cov.groups() if cov else ("?",) * 4,
                     finding.group(1) if finding else "none"))
        t = totals[target]
        t[0] += seconds or 0
        t[1] += execs
        t[2] += bool(finding)
    print("| log | seconds | executions | cov / ft at the end | corpus | finding |\n|---|---|---|---|---|---|")
    for name, target, seconds, execs, (cov, ft, corp, size), finding in rows:
        shown = "stopped on it" if seconds is None else f"{seconds} (stopped)" if finding != "none" else seconds
        print(f"| `{name}` | {shown} | {execs:,} | {cov} / {ft} | {corp} inputs, {size} | {finding} |")
    print("\n| target | seconds in all | executions | runs stopped by a finding |\n|---|---|---|---|")
    for target, (seconds, execs, findings) in sorted(totals.items()):
        print(f"| {target} | {seconds} | {execs:,} | {findings} |")

