"""The expert's speed with the compiled sphere check and with Drake alone, on each shipped small robot's data
job (not a test): the same environments and seeds, one worker, one collision choice after the other.

    python scripts/expert_speed.py [--robots point2d rigid2d link2 link3 point3d] [--envs 4] [--paths 10]

For each robot, its data config (``training/configs/<robot>_data.yaml``) cut to ``--envs`` environments x
``--paths`` paths, run through ``generate`` with ``collision="spheres"`` and ``collision="drake"``: seconds
for the shard, paths a second, the median expert run and the mean path length (the near-optimality must
match).
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import logging
import tempfile
from pathlib import Path

import numpy as np

from mnp_drake.serialization import load_yaml
from mnp_drake.training.generate import GenerateConfig, generate, shard_path

CONFIGS = Path(__file__).resolve().parents[1] / "training" / "configs"


def run(config: GenerateConfig) -> tuple[float, float, float, int]:
    """(shard seconds, median run seconds, mean path length, paths) of one shard of ``config``."""
    with tempfile.TemporaryDirectory() as out:
        generate(config, Path(out), progress=False)
        shard = np.load(shard_path(Path(out), 0))
        meta = json.loads(str(shard["meta"]))
        return (
            meta["seconds"],
            meta["median_run_seconds"],
            float(shard["length"].mean()),
            len(shard["length"]),
        )


def main() -> None:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--robots", nargs="+", default=["point2d", "rigid2d", "link2", "link3", "point3d"])
    parser.add_argument("--envs", type=int, default=4, help="environments of the job (one shard)")
    parser.add_argument("--paths", type=int, default=10, help="expert paths per environment")
    args = parser.parse_args()
    logging.getLogger("drake").setLevel(logging.WARNING)
    print(
        "| robot | expert | paths | shard s (spheres / Drake) | ratio | paths/s (spheres / Drake) "
        "| median run s (spheres / Drake) | ratio | mean length (spheres / Drake) |"
    )
    print("|---|---|---|---|---|---|---|---|---|")
    for robot in args.robots:
        base = load_yaml(GenerateConfig, CONFIGS / f"{robot}_data.yaml")
        job = dataclasses.replace(
            base,
            env_start=0,
            env_stop=args.envs,
            envs_per_shard=args.envs,
            paths_per_env=args.paths,
            workers=1,
        )
        fast = run(dataclasses.replace(job, collision="spheres"))
        drake = run(dataclasses.replace(job, collision="drake"))
        (fs, fr, fl, n), (ds, dr, dl, _) = fast, drake
        print(
            f"| {robot} | {job.planner} | {n} | {fs:.1f} / {ds:.1f} | {ds / fs:.1f}x | "
            f"{n / fs:.1f} / {n / ds:.1f} | {fr:.3f} / {dr:.3f} | {dr / fr:.1f}x | {fl:.2f} / {dl:.2f} |",
            flush=True,
        )


if __name__ == "__main__":
    main()
