"""Writes docs/images/animate_aca.gif: ACA at work on the thesis's map04 (10 x 10, two traps)
under the thesis's parameters, the pheromone field building up and the best path settling on
the optimum (14.4853) at iteration 25, one frame an iteration.

    python docs/figures/animation.py [OUT.gif]

The same as `acoga animate maps/map04.map --algorithm aca --diagonal always --preset thesis --seed 2 --param
iterations=40 --param stall=0 --every 1 --max-frames 40 --fps 5 --max-kb 290 --out OUT.gif`. tests/python/test_animate.py runs it
into a temporary directory and holds it under 300 KB.
"""

import sys
from pathlib import Path

import acoga

REPO = Path(__file__).resolve().parents[2]
OUT = REPO / "docs" / "images" / "animate_aca.gif"


def main(out: Path) -> None:
    grid = acoga.Grid.from_file(REPO / "maps" / "map04.map")
    written, run = acoga.animate(grid, 1, 100, out, "aca", 2, "always", preset="thesis", every=1, max_frames=40,
                                 fps=5, max_bytes=290_000, iterations=40, stall=0)
    print(f"wrote {written.file}: {written.frames} frames, {written.bytes / 1000:.0f} KB at {written.dpi:g} dpi; "
          f"length {run.length:.4f} (optimum {run.optimal_length:.4f})")


if __name__ == "__main__":
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else OUT)
