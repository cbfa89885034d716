"""Which MotionBenchMaker start and goal states our Panda model finds in collision (not a test).

    python scripts/mbm_validity.py PATH/TO/motionbenchmaker/panda
"""

from __future__ import annotations

import argparse
import logging
from pathlib import Path

import pydrake  # noqa: F401

from mnp_drake.collision import make_world
from mnp_drake.problems import load_motionbenchmaker
from mnp_drake.robot import get_robot


def colliding_pairs(world, q) -> list[str]:
    """Names of the body pairs in collision at q (obstacles are named by their geometry)."""
    plant, checker = world.plant, world.checker
    checker.UpdatePositions(q, 0)
    sg = world.diagram.scene_graph()
    query = sg.get_query_output_port().Eval(sg.GetMyContextFromRoot(checker.model_context(0).model_context()))
    inspector = query.inspector()
    out = set()
    for p in query.ComputeSignedDistancePairwiseClosestPoints(0.0):
        if p.distance >= 0:
            continue
        a, b = (plant.GetBodyFromFrameId(inspector.GetFrameId(g)) for g in (p.id_A, p.id_B))
        if checker.IsCollisionFilteredBetween(a, b):
            continue
        name = lambda body, g: body.name() if checker.IsPartOfRobot(body) else inspector.GetName(g).split("::")[-1]
        out.add(f"{name(a, p.id_A)}–{name(b, p.id_B)}")
    return sorted(out)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("root", type=Path, help="folder holding the MotionBenchMaker Panda sets")
    args = parser.parse_args()
    logging.getLogger("drake").setLevel(logging.WARNING)
    total = invalid = 0
    rows = []
    for set_dir in sorted(p for p in args.root.iterdir() if p.is_dir()):
        problems = load_motionbenchmaker(set_dir)
        bad = 0
        for problem in problems.problems:
            world = make_world(get_robot("panda"), problem.scene)
            for which, q in (("start", problem.queries[0].start), ("goal", problem.queries[0].goal)):
                total += 1
                if not world.is_free(q):
                    bad += 1
                    rows.append(f"  {problem.name} {which}: {', '.join(colliding_pairs(world, q))}")
        invalid += bad
        print(f"{set_dir.name}: {2 * len(problems.problems) - bad} of {2 * len(problems.problems)} states free")
    print(f"all sets: {total - invalid} of {total} states free ({100 * (total - invalid) / total:.1f}%)")
    print("\n".join(rows))


if __name__ == "__main__":
    main()
