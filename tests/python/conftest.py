from pathlib import Path

import pytest
from hypothesis import HealthCheck, settings

# Every property test sees the same examples on every run and no clock: examples from a hash of
# the test (derandomize, which also means no example database), no deadline, and not the health
# check that times input generation. A test's own @settings inherit this; one that lists its
# suppressed health checks lists too_slow too.
settings.register_profile("acoga", derandomize=True, deadline=None, suppress_health_check=[HealthCheck.too_slow])
settings.load_profile("acoga")

REPO = Path(__file__).resolve().parents[2]
# A safety net against a hang only, for the tests' subprocesses and waits: an hour, far beyond
# what any of them takes on a loaded machine (a short fuzz run, under 30 s of CPU, was still
# running after 10 minutes on a 2-core VM shared with other sessions' builds), so reaching it
# means something hangs, never that it is slow.
HANG_SECONDS = 3600
BENCHMARKS = REPO / "maps" / "benchmarks"
MOVINGAI = BENCHMARKS / "movingai"


@pytest.fixture
def repo() -> Path:
    return REPO

