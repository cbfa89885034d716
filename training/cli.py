"""Training subcommands of ``mnp-drake``: generate, validate, train, export (registered as a plugin).

As in :mod:`mnp_drake.cli`, each command imports what it uses inside its function, for start-up time.
"""

from __future__ import annotations

import argparse
import os

from mnp_drake.cli import (
    add_robot_arguments,
    command,
    family_argument,
    positive_float,
    positive_int,
    robot_from_arguments,
)


def _generate_args(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--config", help="a GenerateConfig YAML (training/configs/*_data.yaml); flags below override it"
    )
    p.add_argument("--out", required=True, help="dataset folder (created; an existing one is resumed)")
    add_robot_arguments(p, default="the config's")
    p.add_argument("--family", help="scene family: a built-in name or a family file (.yaml)")
    p.add_argument("--env-start", type=int, help="first environment index")
    p.add_argument("--env-stop", type=positive_int, help="environment index to stop before")
    p.add_argument("--paths-per-env", type=positive_int, help="expert paths per environment")
    p.add_argument("--planner", choices=["bitstar", "rrtstar"], help="the expert (OMPL)")
    p.add_argument("--time-limit", type=positive_float, help="seconds per planner run at most")
    p.add_argument("--seed", type=int, help="seeds queries, clouds and OMPL")
    p.add_argument("--workers", type=positive_int, help="parallel processes")
    p.add_argument(
        "--collision",
        choices=["spheres", "drake"],
        help="which check answers the expert's queries (default: spheres)",
    )
    p.add_argument(
        "--ray-address", help="run the shards on a Ray cluster (e.g. 'auto' or 'ray://host:10001')"
    )


_FLAG_FIELDS = (
    "env_start",
    "env_stop",
    "paths_per_env",
    "planner",
    "time_limit",
    "seed",
    "workers",
    "collision",
)


@command("generate", "make (or resume) an expert-path dataset with OMPL", _generate_args)
def _generate(args: argparse.Namespace) -> int:
    from mnp_drake.serialization import from_dict, load_yaml, to_dict
    from mnp_drake.training.generate import GenerateConfig, generate

    base = to_dict(load_yaml(GenerateConfig, args.config)) if args.config else {}
    base.update({k: getattr(args, k) for k in _FLAG_FIELDS if getattr(args, k) is not None})
    robot = robot_from_arguments(args)
    if robot is not None:
        base["robot"] = robot
    if args.family is not None:
        base["family"] = family_argument(args.family)
    config = from_dict(GenerateConfig, base, "generate config")
    out = generate(config, args.out, ray_address=args.ray_address)
    print(f"dataset in {out}")
    return 0


def _validate_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("dataset", help="dataset folder")


@command("validate", "re-check that every stored expert path is collision-free", _validate_args)
def _validate(args: argparse.Namespace) -> int:
    from mnp_drake.training.dataset import validate_dataset

    report = validate_dataset(args.dataset)
    print(f"{report.paths} paths, {len(report.infeasible)} infeasible")
    for env, j in report.infeasible:
        print(f"  environment {env}, path {j}")
    return 0 if report.ok else 1


def _train_args(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--data",
        required=True,
        nargs="+",
        help="dataset folder made by `mnp-drake generate` (several: their paths merged)",
    )
    p.add_argument(
        "--config",
        help="a TrainConfig YAML (training/configs/*_mnp.yaml, *_mpnet.yaml); flags below override it",
    )
    p.add_argument("--out", required=True, help="run folder (an existing one is resumed)")
    p.add_argument("--kind", choices=["mnp", "mpnet"], help="MNP (mixture density, NLL) or MPNet (MSE)")
    p.add_argument("--preset", choices=["paper", "small", "tiny"], help="network size")
    p.add_argument("--epochs", type=positive_int, help="training epochs")
    p.add_argument(
        "--seed", type=int, help="seeds initialisation and batches (and the split, unless --split-seed)"
    )
    p.add_argument(
        "--split-seed",
        type=int,
        help="seeds the split into training and held-out environments (default: --seed)",
    )
    p.add_argument(
        "--init-from",
        help="start from this model's weights (a checkpoint or a shipped model's name): a fine-tuning stage",
    )


@command("train", "train an MNP (NLL) or MPNet (MSE) model on an expert dataset", _train_args)
def _train(args: argparse.Namespace) -> int:
    from mnp_drake.serialization import from_dict, load_yaml, to_dict
    from mnp_drake.training.dataset import load_datasets
    from mnp_drake.training.train import TrainConfig, train

    base = to_dict(load_yaml(TrainConfig, args.config)) if args.config else {}
    base.update(
        {
            k: getattr(args, k)
            for k in ("kind", "preset", "epochs", "seed", "split_seed", "init_from")
            if getattr(args, k) is not None
        }
    )
    config = from_dict(TrainConfig, base, "train config")
    best = train(config, load_datasets(args.data), args.out)
    if int(os.environ.get("RANK", "0")) == 0:  # under torchrun, the process that wrote the run folder
        print(f"best checkpoint: {best}")
    return 0


def _export_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("checkpoint", help="a .pt checkpoint")
    p.add_argument(
        "--out", required=True, help="the .pt2 file to write (torch.export.load(path).module() runs it)"
    )


@command(
    "export",
    "export a checkpoint's model with torch.export (a .pt2 program that runs without mnp_drake)",
    _export_args,
)
def _export(args: argparse.Namespace) -> int:
    from mnp_drake.training.train import export_program

    print(f"wrote {export_program(args.checkpoint, args.out)}")
    return 0


def _publish_args(p: argparse.ArgumentParser) -> None:
    source = p.add_mutually_exclusive_group(required=True)
    source.add_argument("--run", help="MNP run folder (its best.pt is shipped)")
    source.add_argument(
        "--refresh",
        action="store_true",
        help="publish the shipped model --name again from the checkpoints it ships "
        "(no run folder): re-tune its sampling and re-measure its card under its planner fields in "
        "robots/models.yaml",
    )
    p.add_argument(
        "--checkpoint",
        default="best.pt",
        help="ship this file of the run folder instead of best.pt (an epoch_NNN.pt "
        "chosen by scripts/select_epoch.py)",
    )
    p.add_argument("--mpnet-run", help="MPNet run folder to ship beside it")
    p.add_argument(
        "--name",
        required=True,
        help="model name in robots/models.yaml (e.g. point2d, panda_mbm); for your own robot, "
        "the card's name (the model stays in the run folder and records its tuned sampling)",
    )
    p.add_argument(
        "--robots-dir",
        help="shipped robots: the robots/ folder to write into (default and only choice for a shipped robot: "
        "the installed package's, whose models the card measures)",
    )
    p.add_argument("--eval-envs", type=int, default=10, help="unseen environments for the model card")
    p.add_argument(
        "--tune-envs",
        type=int,
        default=5,
        help="seen environments the sampling (spread, weights, order) is tuned on",
    )
    p.add_argument(
        "--queries",
        type=positive_int,
        default=10,
        help="queries per environment, for tuning and for the card",
    )
    p.add_argument(
        "--success-tolerance",
        type=float,
        help="MNP(Origin) success (a fraction) the tuner may give up for fewer edge checks (default: 0.01, a "
        "point)",
    )
    p.add_argument(
        "--length-tolerance",
        type=float,
        help="path length (a fraction of the shortest) the tuner may give up for fewer edge checks (default: "
        "0.10)",
    )
    p.add_argument(
        "--tune-with-repair",
        action="store_true",
        help="score the samplings with the model's repair (MNP(RRT), or its models.yaml replanner) instead "
        "of "
        "MNP(Origin)",
    )
    p.add_argument(
        "--keep-sampling",
        action="store_true",
        help="a shipped model: keep the sampling robots/models.yaml gives it and "
        "its ablation (the card still shows every sampling's score, and what the rule would choose)",
    )
    p.add_argument(
        "--cost",
        choices=["edge_checks", "configurations"],
        help="what the tuner minimizes: edge checks, or the configurations Drake checks along them (default: "
        "edge_checks)",
    )


@command(
    "publish",
    "tune a trained model's sampling (spread, weights, candidate order), evaluate it against its ablation, "
    "write its card (and ship it into robots/ for a shipped robot)",
    _publish_args,
)
def _publish(args: argparse.Namespace) -> int:
    from pathlib import Path

    from mnp_drake.models import installed_robots_dir
    from mnp_drake.training.publish import PublishOptions, publish, refresh

    options = PublishOptions(
        eval_envs=args.eval_envs,
        tune_envs=args.tune_envs,
        queries=args.queries,
        **{
            k: v
            for k in ("success_tolerance", "length_tolerance", "cost")
            if (v := getattr(args, k)) is not None
        },
        tune_with_repair=args.tune_with_repair,
    )
    if args.refresh:
        if args.mpnet_run or args.robots_dir or args.checkpoint != "best.pt":
            raise ValueError(
                "--mpnet-run, --robots-dir, --checkpoint: --refresh republishes what robots/ ships; leave "
                "them out"
            )
        card = refresh(args.name, options, keep_sampling=args.keep_sampling)
    else:
        robots_dir = Path(args.robots_dir) if args.robots_dir else installed_robots_dir()
        card = publish(
            Path(args.run),
            args.name,
            robots_dir,
            mpnet_run=Path(args.mpnet_run) if args.mpnet_run else None,
            options=options,
            checkpoint=args.checkpoint,
            keep_sampling=args.keep_sampling,
        )
    print(card.read_text())
    return 0
