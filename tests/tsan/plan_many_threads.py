"""Python threads through the extension, for the ThreadSanitizer build of acoga._core
(tests/run_all.sh runs it with libtsan preloaded; any report fails it). plan_many on several
C++ threads for every algorithm, and Python threads calling plan and plan_many at once on one
shared Grid with the GIL released: every result must equal the one-thread run of its seed.

    python plan_many_threads.py            # the exercise
    python plan_many_threads.py --canary   # a deliberate race: must be reported
"""

import sys
import threading
from pathlib import Path

import acoga

REPO = Path(__file__).resolve().parents[2]
QUICK = dict(diagonal="always", ants=8, iterations=10, population=8, generations=3)


def key(r):
    return (r.status, r.path, r.length, r.found_iteration, r.ant_steps, r.history["best"].tolist())


def main() -> int:
    if "--canary" in sys.argv:
        import tsan_canary

        return 0 if tsan_canary.race() > 0 else 1
    print(f"acoga from {acoga.__file__}")
    grid = acoga.Grid.from_file(REPO / "maps" / "map04.map")
    want = {a: [key(r) for r in acoga.plan_many(grid, 1, 100, a, seeds=6, workers=1, **QUICK)]
            for a in acoga.ALGORITHMS}
    for a in acoga.ALGORITHMS:
        for workers in (2, 4):
            got = [key(r) for r in acoga.plan_many(grid, 1, 100, a, seeds=6, workers=workers, **QUICK)]
            assert got == want[a], f"{a}: plan_many on {workers} threads differs from one thread"
    got = {}

    def call(i: int) -> None:
        a = acoga.ALGORITHMS[i % len(acoga.ALGORITHMS)]
        if i % 2:
            got[i] = (a, [key(r) for r in acoga.plan_many(grid, 1, 100, a, seeds=6, workers=2, **QUICK)])
        else:
            got[i] = (a, [key(acoga.plan(grid, 1, 100, a, seed=s, **QUICK)) for s in range(6)])

    threads = [threading.Thread(target=call, args=(i,)) for i in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert len(got) == 4 and all(runs == want[a] for a, runs in got.values()), "a threaded call differs"
    print("plan and plan_many from 4 Python threads on one grid: every run equals its one-thread run")
    # A fresh grid's move tables and connectivity labels, built by whichever thread asks first
    # while the others wait on the grid's cache: four threads, every rule, no reference.
    fresh = acoga.Grid.from_file(REPO / "maps" / "map04.map")
    told = {}

    def reach(i: int) -> None:
        rule = acoga.DIAGONAL_RULES[i % len(acoga.DIAGONAL_RULES)]
        told[i] = [r.status for r in acoga.plan_many(fresh, 1, 100, "aca", seeds=4, workers=2, diagonal=rule,
                                                      reference=False, ants=4, iterations=3)]
    threads = [threading.Thread(target=reach, args=(i,)) for i in range(8)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    reachable = {rule: acoga.shortest_path(grid, 1, 100, rule)[1] != [] for rule in acoga.DIAGONAL_RULES}
    for i, statuses in told.items():
        rule = acoga.DIAGONAL_RULES[i % len(acoga.DIAGONAL_RULES)]
        assert all((s != "unreachable") == reachable[rule] for s in statuses), (rule, statuses)
    assert len(told) == 8
    print("a fresh grid's labels from 8 Python threads at once: each rule's reachability as A* says")
    return 0


if __name__ == "__main__":
    sys.exit(main())
