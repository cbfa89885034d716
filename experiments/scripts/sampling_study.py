"""How should an MNP model sample its candidates? Its shipped sampling, with the other candidate order (ranked or
sampled), with the other mixture weights (equal or learned), with the two rules that choose among a step's
free candidates (``clipped_last``, ``shortest_of``), the learned mixture as it is, and its network-free ablation,
on the same unseen queries with RRT repair (not a test). Where the model has a configuration-space head,
also its shipped sampling with the screen asking only about the candidates (``screen_edge_points`` 0) and without
the screen, and the ablation screened by the head:

    python scripts/sampling_study.py point2d [--envs 10] [--queries 10] [--replanner rrt] [--time-limit 1] [--planner-options]

``MODEL`` is a shipped model name (its ``robots/models.yaml`` entry gives the tuned spreads) or a published
checkpoint. Prints a Markdown table.
"""

from __future__ import annotations

import argparse
import logging
import math

import pydrake  # noqa: F401  (pydrake sets the "drake" logger's level on import; quiet it after)

from mnp_drake.audit import SamplingVariant, compare_sampling
from mnp_drake.learned_planners import NeuralPlannerOptions, Replanner
from mnp_drake.models import load_pretrained, recommended_options, recommended_planner_options


def main() -> None:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("model", help="a shipped model name or a published MNP checkpoint (.pt)")
    parser.add_argument("--envs", type=int, default=10, help="unseen environments (default 10)")
    parser.add_argument("--queries", type=int, default=10, help="queries per environment (default 10)")
    parser.add_argument(
        "--replanner", default="rrt", choices=[r.value for r in Replanner], help="repair (default rrt)"
    )
    parser.add_argument(
        "--time-limit", type=float, default=1.0, help="budget per query in seconds (default 1)"
    )
    parser.add_argument("--seed", type=int, default=0, help="seed (default 0)")
    parser.add_argument(
        "--planner-options",
        action="store_true",
        help="every variant also with the planner options robots/models.yaml recommends for the model "
        "(shortcutting, sampled passes, ...; default: the planner's defaults)",
    )
    args = parser.parse_args()
    logging.getLogger("drake").setLevel(logging.WARNING)
    tuned = recommended_options(args.model, NeuralPlannerOptions())
    u_tuned = recommended_options(args.model, NeuralPlannerOptions(), kind="uninformed")
    order = {True: "ranked", False: "sampled order"}
    base = {
        **(recommended_planner_options(args.model) if args.planner_options else {}),
        "replanner": args.replanner,
        "time_limit": args.time_limit,
    }
    shipped = {
        **base,
        "sigma_scale": tuned.sigma_scale,
        "weight_temperature": tuned.weight_temperature,
        "rank_candidates": tuned.rank_candidates,
    }
    uninformed = {**base, "sigma_scale": u_tuned.sigma_scale, "rank_candidates": u_tuned.rank_candidates}
    u_label = f"Uninformed (sigma_scale {u_tuned.sigma_scale:g}, {order[u_tuned.rank_candidates]})"
    variants = [
        SamplingVariant(
            f"MNP, shipped (sigma_scale {tuned.sigma_scale:g}, weight_temperature {tuned.weight_temperature:g}, "
            f"{order[tuned.rank_candidates]})",
            shipped,
        ),
        SamplingVariant(
            f"MNP, shipped, candidates {order[not tuned.rank_candidates]}",
            {**shipped, "rank_candidates": not tuned.rank_candidates},
        ),
        SamplingVariant(
            "MNP, shipped, learned weights (weight_temperature 1)"
            if math.isinf(tuned.weight_temperature)
            else "MNP, shipped, equal weights (weight_temperature inf)",
            {**shipped, "weight_temperature": 1.0 if math.isinf(tuned.weight_temperature) else math.inf},
        ),
        SamplingVariant(
            "MNP, shipped, candidates beyond the joint limits last (clipped_last)",
            {**shipped, "clipped_last": True},
        ),
        SamplingVariant(
            "MNP, shipped, the shorter of two free candidates (shortest_of 2, clipped_last)",
            {**shipped, "clipped_last": True, "shortest_of": 2},
        ),
        SamplingVariant("MNP, the learned mixture as it is (sigma_scale 1)", {**base, "sigma_scale": 1.0}),
        SamplingVariant(u_label, uninformed, uninformed=True),
    ]
    if load_pretrained(args.model, "mnp").model.cspace is not None:
        variants[1:1] = [
            SamplingVariant(
                "MNP, shipped, the screen asking about the candidates only (screen_edge_points 0)",
                {**shipped, "screen_edge_points": 0},
            ),
            SamplingVariant("MNP, shipped, unscreened", {**shipped, "screen_candidates": False}),
        ]
        variants.append(
            SamplingVariant(
                f"{u_label}, screened by the model's head", uninformed, uninformed=True, screened=True
            )
        )
    results = compare_sampling(args.model, variants, envs=args.envs, queries=args.queries, seed=args.seed)
    print("| sampling | success | edge checks a query | median time | mean length (queries all solved) |")
    print("|---|---|---|---|---|")
    print("\n".join(r.line() for r in results))


if __name__ == "__main__":
    main()
