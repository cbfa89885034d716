"""Which MotionBenchMaker start and goal states our Panda model finds in collision (not a test).

python scripts/mbm_validity.py PATH/TO/motionbenchmaker/panda
"""

from __future__ import annotations

import argparse
import logging
from pathlib import Path

import pydrake  # noqa: F401

from mnp_drake.collision import describe_pairs, make_world
from mnp_drake.problems import load_motionbenchmaker
from mnp_drake.robot import get_robot


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("root", type=Path, help="folder holding the MotionBenchMaker Panda sets")
    logging.getLogger("drake").setLevel(logging.WARNING)
    parser.add_argument(
        "--padding", type=float, default=None, help="environment padding (m); default: the Panda spec's"
    )
    args = parser.parse_args()
    padding = get_robot("panda").env_collision_padding if args.padding is None else args.padding
    total = invalid = 0
    rows = []
    for set_dir in sorted(p for p in args.root.iterdir() if p.is_dir()):
        problems = load_motionbenchmaker(set_dir)
        bad = 0
        for problem in problems.problems:
            world = make_world(problems.robot_spec(), problem.scene, env_collision_padding=padding)
            for which, q in (("start", problem.queries[0].start), ("goal", problem.queries[0].goal)):
                total += 1
                if not world.is_free(q):
                    bad += 1
                    rows.append(
                        f"  {problem.name} {which}: {describe_pairs(world.colliding_pairs(q, padding))}"
                    )
        invalid += bad
        print(
            f"{set_dir.name}: {2 * len(problems.problems) - bad} of {2 * len(problems.problems)} states free"
        )
    print(
        f"all sets: {total - invalid} of {total} states free ({100 * (total - invalid) / total:.1f}%) "
        f"with the checker's {1e3 * padding:g} mm padding; the pairs closer than it:"
    )
    print("\n".join(rows))


if __name__ == "__main__":
    main()
