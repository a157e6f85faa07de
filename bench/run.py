#!/usr/bin/env python3
"""Runs a benchmark protocol: ``python3 bench/run.py PROTOCOL [ARGS...]`` from the repository
root (``python3 bench/run.py PROTOCOL --help`` for its tasks and options). Raw results go to
bench/results/PROTOCOL/; bench/docs_numbers.py writes the docs' numbers from them."""

import importlib
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))  # the drivers package beside this file
from drivers import PROTOCOLS  # noqa: E402


def main(argv) -> int:
    if not argv or argv[0] not in PROTOCOLS:
        width = max(map(len, PROTOCOLS))
        print(__doc__ + "\n\nProtocols:\n" + "\n".join(f"  {k:<{width}}  {v}" for k, v in PROTOCOLS.items()),
              file=sys.stderr if argv and argv[0] not in ("-h", "--help") else sys.stdout)
        return 0 if argv and argv[0] in ("-h", "--help") else 2
    return importlib.import_module(f"drivers.{argv[0]}").main(argv[1:]) or 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
