"""How near-optimal a data job's expert paths are, against long BIT* runs on the same queries (not a test).

    python scripts/expert_quality.py --config training/configs/point2d_data.yaml --queries 30 --reference-time
    5

Prints the length ratio (expert / best of both) and the expert's time per query.
"""

from __future__ import annotations

import argparse

from mnp_drake.serialization import load_yaml
from mnp_drake.training.generate import GenerateConfig
from mnp_drake.training.quality import expert_quality


def main() -> None:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.ArgumentDefaultsHelpFormatter
    )
    parser.add_argument("--config", required=True, help="a data job's YAML (GenerateConfig)")
    parser.add_argument("--queries", type=int, default=30, help="queries to compare")
    parser.add_argument(
        "--reference-time", type=float, default=5.0, help="seconds of each reference BIT* run"
    )
    parser.add_argument("--seed", type=int, default=0, help="seeds the queries and OMPL")
    args = parser.parse_args()
    config = load_yaml(GenerateConfig, args.config)
    print(
        f"{config.robot} / {config.family}: {config.planner}, at most {config.time_limit:g} s, stop "
        f"{config.convergence}"
    )
    print(expert_quality(config, args.queries, args.reference_time, seed=args.seed).summary())


if __name__ == "__main__":
    main()
