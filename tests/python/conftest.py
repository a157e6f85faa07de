from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
BENCHMARKS = REPO / "maps" / "benchmarks"
MOVINGAI = BENCHMARKS / "movingai"


@pytest.fixture
def repo() -> Path:
    return REPO

