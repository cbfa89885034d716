import logging
from pathlib import Path

import pydrake  # noqa: F401  (sets the "drake" logger level on import; quiet it after)
import pytest

logging.getLogger("drake").setLevel(logging.WARNING)

MBM_ROOT = Path(__file__).resolve().parents[2] / "shared" / "benchmarks" / "motionbenchmaker" / "panda"


@pytest.fixture
def mbm_root() -> Path:
    if not MBM_ROOT.is_dir():
        pytest.skip(f"MotionBenchMaker problems not found beside the checkout ({MBM_ROOT})")
    return MBM_ROOT
