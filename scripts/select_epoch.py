"""Score every kept epoch of a 2-D point run by the multimodality study on its held-out environments and name
the one to ship (see mnp_drake.training.select).

    python scripts/select_epoch.py runs/point2d_finetune_keep --data data/point2d
"""

from __future__ import annotations

import argparse
import logging

from mnp_drake.training.dataset import load_datasets
from mnp_drake.training.select import choose_epoch, score_epochs


def main() -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("run", help="a training run folder with epoch_NNN.pt files (keep_epochs: true)")
    parser.add_argument(
        "--data",
        required=True,
        nargs="+",
        help="the dataset folder(s) the run was trained on (several: merged, as train merges them)",
    )
    parser.add_argument(
        "--mpnet-model",
        default="point2d",
        help="the MPNet the collision ratio is taken against (default: the shipped one, trained on "
        "data/point2d_rrtconnect; "
        "for a run on other data pass an MPNet trained on it, as the paper compares the two)",
    )
    parser.add_argument(
        "--states", type=int, default=50, help="states per held-out environment for the collision rates"
    )
    parser.add_argument(
        "--blocked-states", type=int, default=200, help="blocked states for the two-sided share"
    )
    parser.add_argument(
        "--max-ratio", type=float, default=0.6, help="the collision ratio an epoch must keep to be chosen"
    )
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    logging.basicConfig(level=logging.WARNING)
    scores = score_epochs(
        args.run,
        load_datasets(args.data),
        args.mpnet_model,
        states_per_env=args.states,
        blocked_states=args.blocked_states,
        seed=args.seed,
    )
    chosen = choose_epoch(scores, args.max_ratio)
    print("| epoch | held-out NLL | collision ratio | two-sided | heavy components |")
    print("|---|---|---|---|---|")
    for s in scores:
        nll = "-" if s.validation_nll is None else f"{s.validation_nll:.3f}"
        mark = " (chosen)" if s is chosen else ""
        print(f"| {s.epoch}{mark} | {nll} | {s.ratio:.2f} | {100 * s.two_sided:.0f} % | {s.heavy:.2f} |")
    rule = (
        f"the most two-sided blocked states at a collision ratio at most {args.max_ratio}"
        if chosen.ratio <= args.max_ratio
        else f"no epoch within a collision ratio of {args.max_ratio}: the lowest ratio"
    )
    print(f"chosen: {chosen.path} ({rule})")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
