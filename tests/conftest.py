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


@pytest.fixture(scope="session")
def tiny_data(tmp_path_factory):
    """make(robot) -> a small expert dataset folder for ``robot`` (made once per session)."""
    from mnp_drake.robot import get_robot
    from mnp_drake.training.generate import GenerateConfig, generate

    made = {}

    def make(robot: str, envs: int = 3, paths: int = 3):
        key = (robot, envs, paths)
        if key not in made:
            config = GenerateConfig(
                robot=robot,
                family=get_robot(robot).default_family,
                env_start=0,
                env_stop=envs,
                paths_per_env=paths,
                time_limit=0.1,
                runs=2,
                max_ratio=100.0,
                envs_per_shard=envs,
                workers=1,
                seed=3,
            )
            made[key] = generate(config, tmp_path_factory.mktemp(f"data_{robot}"), progress=False)
        return made[key]

    return make


@pytest.fixture(scope="session")
def tiny_checkpoint(tiny_data, tmp_path_factory):
    """make(robot, kind) -> best.pt of a tiny model trained briefly on tiny_data(robot)."""
    from mnp_drake.training.dataset import load_dataset
    from mnp_drake.training.train import TrainConfig, train

    made = {}

    def make(robot: str, kind: str = "mnp"):
        if (robot, kind) not in made:
            config = TrainConfig(
                kind=kind,
                preset="tiny",
                epochs=4,
                envs_per_batch=2,
                tuples_per_env=32,
                learning_rate=3e-3,
                validation_fraction=0.34,
            )
            made[(robot, kind)] = train(
                config,
                load_dataset(tiny_data(robot)),
                tmp_path_factory.mktemp(f"run_{robot}_{kind}"),
                progress=False,
            )
        return made[(robot, kind)]

    return make
