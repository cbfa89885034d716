"""Expert paths per second and training samples per second, read from finished jobs (not a test).

Each dataset shard records the seconds its worker process spent planning, and each training run records its
samples per second for every epoch, so the numbers are those of the jobs that made the shipped models:

    python scripts/pipeline_speed.py --data data/link2 --runs runs/link2_mnp runs/link2_mpnet [--data ... --runs ...]

A run is a training folder (its ``last.pt``: every epoch) or a checkpoint file such as a shipped model
(``robots/link2/mnp_simple2d.pt``: the epochs up to the best one, which is what it records).

Pass --data and --runs once per robot, in the same order; a --data with several folders (the jobs a model trained
on together, e.g. data/panda_cubes data/panda_cubes_seed1) counts them together. Paths per second are per worker
process (one core); a job with W workers makes about W times as many.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

from mnp_drake.checkpoint import load_checkpoint
from mnp_drake.training.generate import GenerateConfig, load_config, shard_path


def dataset_speed(folder: Path) -> dict:
    config = load_config(folder)
    paths, seconds, dropped = 0, 0.0, 0
    for k in range(len(config.shard_ranges())):
        with np.load(shard_path(folder, k)) as z:
            meta = json.loads(str(z["meta"]))
            paths += len(z["path_env"])
        seconds += meta["seconds"]
        dropped += meta["dropped_queries"]
    return {
        "robot": config.robot,
        "family": config.family,
        "paths": paths,
        "dropped": dropped,
        "seconds": seconds,
        "planner": _expert(config),
    }


def _expert(config: GenerateConfig) -> str:
    """How the expert planned: a fixed budget per run, or stopped on convergence within one."""
    budget = (
        f"converged, at most {config.time_limit:g} s"
        if config.convergence
        else f"{config.time_limit:g} s x {config.runs}"
    )
    return f"{config.planner}, {budget}" + (", contracted first" if config.contract_first else "")


def run_speed(run: Path) -> dict:
    data = load_checkpoint(run / "last.pt" if run.is_dir() else run).data
    history = data["history"]
    return {
        "kind": data["train_config"]["kind"],
        "epochs": len(history),
        "minutes": sum(h["seconds"] for h in history) / 60,
        "samples_per_second": float(np.median([h["samples_per_second"] for h in history])),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--data", nargs="+", action="append", required=True, help="dataset folder")
    parser.add_argument(
        "--runs",
        nargs="+",
        action="append",
        required=True,
        help="training run folders or checkpoint files for it",
    )
    args = parser.parse_args()
    if len(args.data) != len(args.runs):
        parser.error("give --runs once for every --data")
    print(
        "| robot / family | expert planner | paths | dropped queries | paths/s per worker | generation, core-hours | training | epochs | train minutes | samples/s |"
    )
    print("|---|---|---|---|---|---|---|---|---|---|")
    for data, runs in zip(args.data, args.runs):
        parts = [dataset_speed(Path(folder)) for folder in data]
        d = {**parts[0], **{key: sum(part[key] for part in parts) for key in ("paths", "dropped", "seconds")}}
        for run in runs:
            r = run_speed(Path(run))
            print(
                f"| {d['robot']} / {d['family']} | {d['planner']} | {d['paths']} | {d['dropped']} | "
                f"{d['paths'] / d['seconds']:.2f} | {d['seconds'] / 3600:.1f} | {r['kind']} | {r['epochs']} | {r['minutes']:.1f} | {r['samples_per_second']:,.0f} |"
            )


if __name__ == "__main__":
    main()
