"""Does an MNP model use the scene? Latent spread, cloud swap and the network-free ablation on unseen
environments, in one run (not a test):

    python scripts/ablation.py runs/point2d_mnp/best.pt --envs 20 --queries 10 [--sigma-scale 1]
    [--weight-temperature inf]
        [--data data/point2d]

With ``--data`` (the dataset the model was trained on) it also measures the held-out NLL with each
environment's own cloud and with another's.
"""

from __future__ import annotations

import argparse
import logging
import math

import pydrake  # noqa: F401  (pydrake sets the "drake" logger's level on import; quiet it after)

from mnp_drake.audit import AuditConfig, audit


def main() -> None:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument(
        "checkpoint", help="an MNP checkpoint (.pt) trained with this version, or a shipped model name"
    )
    parser.add_argument("--envs", type=int, default=20, help="unseen environments (default 20)")
    parser.add_argument("--queries", type=int, default=10, help="queries per environment (default 10)")
    parser.add_argument("--sigma-scale", type=float, default=1.0, help="spread of both samplers (default 1)")
    parser.add_argument(
        "--weight-temperature",
        type=float,
        default=1.0,
        help="MNP's temperature on its mixture weights (default 1: as learned; inf: equal weights)",
    )
    parser.add_argument(
        "--iterations", type=int, default=20, help="N_iter of the online planner (default 20, the paper's)"
    )
    parser.add_argument(
        "--blocked-states",
        type=int,
        default=100,
        help="blocked states for the 2-D point's mixture study (default 100)",
    )
    parser.add_argument("--seed", type=int, default=0, help="seed (default 0)")
    parser.add_argument(
        "--data",
        nargs="+",
        help="the model's dataset folder(s): also the held-out NLL with own and swapped clouds",
    )
    args = parser.parse_args()
    logging.getLogger("drake").setLevel(logging.WARNING)
    config = AuditConfig(
        envs=args.envs,
        queries=args.queries,
        sigma_scale=args.sigma_scale,
        weight_temperature=args.weight_temperature,
        max_iterations=args.iterations,
        blocked_states=args.blocked_states,
        seed=args.seed,
    )
    print("\n".join(audit(args.checkpoint, config).lines()))
    if args.data:
        from mnp_drake.training.dataset import load_datasets
        from mnp_drake.training.train import cloud_swap_nll

        swap = cloud_swap_nll(args.checkpoint, load_datasets(args.data))
        print(
            f"held-out NLL over {swap.tuples} blocked-state tuples of {swap.environments} environments: "
            f"{swap.own:.3f} with their own "
            f"clouds, {swap.swapped:.3f} with another environment's (gap {swap.gap:.3f} nats)"
        )
        if swap.cspace_own is not None:
            p = swap.cspace_base_rate
            entropy = -(p * math.log(p) + (1 - p) * math.log(1 - p)) if 0 < p < 1 else 0.0
            print(
                "configuration-space head, 4096 uniform configurations per held-out environment "
                f"({100 * p:.1f}% in collision; a constant "
                f"guess scores {entropy:.3f}): cross-entropy {swap.cspace_own:.3f} with their own clouds, "
                f"{swap.cspace_swapped:.3f} with another's"
            )


if __name__ == "__main__":
    main()
