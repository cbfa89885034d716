"""Give shipped models published before the network-free ablation existed their ``uninformed`` entry in
robots/models.yaml (a small converged-expert dataset of the family's seen environments, the sampler fitted to
it, its spread tuned by the rule sigma_scale is tuned by). Not a test.

    python scripts/calibrate_uninformed.py --models rigid2d link2 --data DATA_DIR
"""

from __future__ import annotations

import argparse
import logging
from pathlib import Path

import pydrake  # noqa: F401  (pydrake sets the "drake" logger's level on import; quiet it after)

from mnp_drake.training.publish import calibrate_uninformed


def main() -> None:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--models", nargs="+", required=True, help="shipped model names (robots/models.yaml)")
    parser.add_argument(
        "--robots-dir",
        type=Path,
        default=Path(__file__).resolve().parents[1] / "robots",
        help="the robots/ folder to update",
    )
    parser.add_argument("--data", type=Path, required=True, help="folder for the small calibration datasets")
    parser.add_argument(
        "--envs", type=int, default=20, help="seen environments of the calibration data (default 20)"
    )
    parser.add_argument("--paths", type=int, default=10, help="expert paths per environment (default 10)")
    args = parser.parse_args()
    logging.getLogger("drake").setLevel(logging.WARNING)
    for name in args.models:
        print(
            name,
            calibrate_uninformed(name, args.robots_dir, args.data, envs=args.envs, paths_per_env=args.paths),
            flush=True,
        )


if __name__ == "__main__":
    main()
