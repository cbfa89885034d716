"""Expert-data throughput: paths per second of `generate` with 1 and 2 workers, through the process pool and
through a local Ray instance, on the same job (not a test).

    python scripts/generate_throughput.py [--config training/configs/traps2d_data.yaml] [--envs 40]
"""

from __future__ import annotations

import argparse
import dataclasses
import tempfile
import time
from pathlib import Path

import ray

from mnp_drake.serialization import load_yaml
from mnp_drake.training.generate import GenerateConfig, generate


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--config", default="training/configs/traps2d_data.yaml")
    parser.add_argument("--envs", type=int, default=40, help="environments of the job")
    parser.add_argument(
        "--envs-per-shard", type=int, default=10, help="environments of a shard (one process)"
    )
    args = parser.parse_args()
    base = load_yaml(GenerateConfig, args.config)
    job = dataclasses.replace(base, env_start=0, env_stop=args.envs, envs_per_shard=args.envs_per_shard)
    paths = args.envs * job.paths_per_env
    print(f"{job.robot} / {job.family}, {args.envs} environments x {job.paths_per_env} paths, {job.planner}")
    print("| engine | workers | seconds | paths/s | paths/s per worker |")
    print("|---|---|---|---|---|")
    for engine in ("processes", "ray"):
        for workers in (1, 2):
            with tempfile.TemporaryDirectory() as out:
                if engine == "ray":
                    ray.init(num_cpus=workers, include_dashboard=False, log_to_driver=False)
                start = time.perf_counter()
                config = dataclasses.replace(job, workers=workers)
                generate(config, Path(out), ray_address="auto" if engine == "ray" else None, progress=False)
                seconds = time.perf_counter() - start
                if engine == "ray":
                    ray.shutdown()
            rate = paths / seconds
            print(f"| {engine} | {workers} | {seconds:.1f} | {rate:.1f} | {rate / workers:.1f} |", flush=True)


if __name__ == "__main__":
    main()
