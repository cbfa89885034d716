"""Every robot of ``robots/corpus.yaml`` tried as a new user would (`mnp-drake check-robot`), one table row
each (not a test).

    python scripts/robot_corpus.py [--names ur5 panda] [--html-dir DIR] [--out docs/results/robot_corpus.md]
"""

from __future__ import annotations

import argparse
import importlib.metadata
import importlib.resources
import logging
import time
from pathlib import Path

import yaml

from mnp_drake.robot import get_robot, robot_reference
from mnp_drake.robot_check import check_robot


def main() -> None:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--names", nargs="+", help="only these entries")
    parser.add_argument("--html-dir", type=Path, help="write each robot's replay here")
    parser.add_argument("--out", type=Path, help="also write the table to this markdown file")
    args = parser.parse_args()
    logging.basicConfig(level=logging.WARNING, format="  %(name)s: %(message)s")
    logging.getLogger("drake").setLevel(logging.ERROR)
    corpus = yaml.safe_load((importlib.resources.files("mnp_drake.robots") / "corpus.yaml").read_text())
    root = Path(importlib.metadata.distribution(corpus["package"]).locate_file(corpus["folder"]))
    lines = [
        "| robot (vendor) | joints | collision meshes | leaf spheres | RRT-Connect | network-free | "
        "trajectory | "
        "tracking error | torque / limit | collision-free | load and check |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    print("\n".join(lines), flush=True)
    for entry in corpus["robots"]:
        if args.names and entry["name"] not in args.names:
            continue
        facts = {
            k: v
            for k, v in entry.items()
            if k in ("base_frame", "joints", "welded_joints", "auto_collision_filters")
        }
        if "srdf" in entry:
            facts["srdf"] = root / entry["srdf"]
        start = time.perf_counter()
        try:
            spec = get_robot(robot_reference(root / entry["model"], **facts))
            html = None if args.html_dir is None else args.html_dir / f"{entry['name']}.html"
            row = check_robot(spec, seed=0, html=html).row()
            row = row.replace(f"| {spec.name} |", f"| {entry['name']} ({entry['vendor']}) |", 1)
        except Exception as exc:  # the table records every failure, whatever raised it
            error = f"{type(exc).__name__}: {str(exc).splitlines()[0][:120]}"
            row = f"| {entry['name']} ({entry['vendor']}) | {error} ||||||||||"
        line = f"{row} {time.perf_counter() - start:.1f} s |"
        print(line, flush=True)
        lines.append(line)
    if args.out is not None:
        args.out.write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
