from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
SHARED = REPO.parent / "shared"
MOVINGAI = SHARED / "benchmarks" / "movingai"


@pytest.fixture
def repo() -> Path:
    return REPO


@pytest.fixture
def shared() -> Path:
    if not SHARED.exists():
        pytest.fail(f"the shared material is missing: expected {SHARED}")
    return SHARED
