"""How often does a data config's expert itself go round both sides of the multimodality study's blocked states?
Each state planned several times by the expert (not a test; see mnp_drake.multimodality.expert_sides):

    python scripts/expert_sides.py training/configs/point2d_rrtconnect_data.yaml [--states 200] [--runs 10]
"""

from __future__ import annotations

import argparse
import logging

import numpy as np

from mnp_drake.multimodality import expert_sides, study_worlds
from mnp_drake.ompl_planners import seed_ompl
from mnp_drake.scenes import get_family
from mnp_drake.serialization import load_yaml
from mnp_drake.training.generate import GenerateConfig


def main() -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument(
        "config", help="a 2-D point GenerateConfig YAML (training/configs/point2d*_data.yaml): its expert"
    )
    parser.add_argument(
        "--envs", type=int, default=100, help="the study's unseen environments (default 100, as the study)"
    )
    parser.add_argument(
        "--states",
        type=int,
        default=200,
        help="the study's first blocked states (default 200, the multimodality CLI's count until it took 1000)",
    )
    parser.add_argument("--runs", type=int, default=10, help="expert runs a state (default 10)")
    parser.add_argument("--seed", type=int, default=0, help="the study's seed, and OMPL's")
    args = parser.parse_args()
    logging.basicConfig(level=logging.WARNING)
    config = load_yaml(GenerateConfig, args.config)
    if config.robot != "point2d":
        parser.error(f"config: the study is on the 2-D point; {args.config} is for {config.robot}")
    seed_ompl(args.seed)
    envs = list(get_family(config.family).indices("unseen"))[: args.envs]
    worlds, _ = study_worlds("point2d", envs, args.seed)
    shares = expert_sides(config.expert(), worlds, args.states, args.runs, args.seed)
    print(
        f"{config.planner}, {args.runs} runs in each of {args.states} blocked states: both sides in {100 * np.mean(shares > 0):.1f} % of them, "
        f"the fewer side at least a fifth of the runs in {100 * np.mean(shares >= 0.2):.1f} %; unsolved {int(np.isnan(shares).sum())}"
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
