"""Training throughput on 1 and 2 processes (torchrun, DistributedDataParallel on gloo): samples per second
and the loss curve of each, on the same data, config and seed (not a test).

    python scripts/train_throughput.py --data data/traps2d --config training/configs/traps2d_mnp.yaml \
        --epochs 2
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
from pathlib import Path

from mnp_drake.checkpoint import load_checkpoint


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", required=True)
    parser.add_argument("--config", required=True)
    parser.add_argument("--epochs", type=int, default=2)
    args = parser.parse_args()
    print("| processes | samples/s (mean over epochs) | train loss by epoch | held-out loss by epoch |")
    print("|---|---|---|---|")
    for n in (1, 2):
        with tempfile.TemporaryDirectory() as out:
            command = [sys.executable, "-m", "torch.distributed.run", "--standalone", f"--nproc-per-node={n}"]
            command += ["-m", "mnp_drake.cli", "train", "--data", args.data, "--config", args.config]
            subprocess.run(
                [*command, "--epochs", str(args.epochs), "--out", out], check=True, capture_output=True
            )
            history = load_checkpoint(Path(out) / "last.pt").data["history"]
        rate = sum(h["samples_per_second"] for h in history) / len(history)
        train = ", ".join(f"{h['train']:.4f}" for h in history)
        held_out = ", ".join(f"{h['validation']:.4f}" for h in history)
        print(f"| {n} | {rate:,.0f} | {train} | {held_out} |", flush=True)


if __name__ == "__main__":
    main()
