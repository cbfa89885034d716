"""The compiled sphere check beside Drake's checker, in one run on one thread (not a test); then certified
edges on the spheres beside Drake's certified walk and both fixed-step checks.

    python scripts/fast_collision_speed.py [--configs 20000] [--edges 300] [--out
    docs/results/fast_collision.md]

For each shipped robot in environment 0 of its family (and the Panda in ``panda_mbm`` and among 10, 100 and
1000 small random boxes): microseconds per configuration in one batch call of random configurations, and per
planner-like edge (free start, 2-15 % of the joint-limit diagonal long) at the robot's edge step, for
``collision="drake"`` and ``collision="spheres"`` (the sphere model, plus Drake on what it cannot decide),
their ratio, the share of configurations Drake was asked about, and how many answers differ (there must be
none). Then one configuration or edge a call (what OMPL's callbacks ask), microseconds a call from Python.
"""

from __future__ import annotations

import argparse
import logging
import time
from pathlib import Path

import numpy as np

from mnp_drake.certified import planner_like_edges
from mnp_drake.collision import make_world
from mnp_drake.robot import available_robots, get_robot
from mnp_drake.scenes import Scene, box_obstacle, make_scene


def clutter(n: int, rng: np.random.Generator) -> Scene:
    """``n`` random 4 cm cubes in the Panda's reach (but not on its base)."""
    boxes = []
    while len(boxes) < n:
        p = rng.uniform([-0.8, -0.8, 0.0], [0.8, 0.8, 1.2])
        if np.linalg.norm(p[:2]) > 0.2:
            boxes.append(
                box_obstacle(f"box{len(boxes)}", tuple(p), (0.04, 0.04, 0.04), float(rng.uniform(0, np.pi)))
            )
    return Scene(tuple(boxes))


def timed(fn):
    start = time.perf_counter()
    out = fn()
    return out, time.perf_counter() - start


def row(label: str, spec, scene, n_configs: int, n_edges: int) -> str:
    drake = make_world(spec, scene, parallelism=1, collision="drake")
    fast = make_world(spec, scene, parallelism=1)
    checker = fast.sphere_checker()
    rng = np.random.default_rng(0)
    qs = spec.sample_uniform(rng, n_configs)
    fast.are_free(qs[:10])  # compile (cached on disk after the first run)
    fast.configurations_checked = fast.drake_configurations = 0
    expected, t_drake = timed(lambda: drake.are_free(qs))
    got, t_fast = timed(lambda: fast.are_free(qs))
    config_share = fast.drake_configurations / fast.configurations_checked
    starts, ends = planner_like_edges(drake, n_edges, rng, oversample=20)
    fast.configurations_checked = fast.drake_configurations = 0
    edges_expected, te_drake = timed(lambda: drake.edges_are_free(starts, ends))
    edges_got, te_fast = timed(lambda: fast.edges_are_free(starts, ends))
    edge_share = fast.drake_configurations / max(fast.configurations_checked, 1)
    spheres = sum(r[2] for r in checker.table.rows)
    n = len(qs)
    m = len(starts)
    return (
        f"| {label} | {spheres} | {1e6 * t_drake / n:.1f} | {1e6 * t_fast / n:.2f} | {t_drake / t_fast:.1f}x "
        "| "
        f"{config_share:.3f} | {1e6 * te_drake / m:,.0f} | {1e6 * te_fast / m:,.0f} | "
        f"{te_drake / te_fast:.1f}x | "
        f"{edge_share:.3f} | {int(np.sum(got != expected)) + int(np.sum(edges_got != edges_expected))} |"
    )


def one_query_row(label: str, spec, scene, n_configs: int, n_edges: int) -> str:
    """One configuration or edge a call (``is_free``, ``edge_is_free``), as OMPL's callbacks and the
    online planner's single checks ask: microseconds a call from Python, Drake against spheres."""
    drake = make_world(spec, scene, parallelism=1, collision="drake")
    fast = make_world(spec, scene, parallelism=1)
    rng = np.random.default_rng(2)
    qs = spec.sample_uniform(rng, n_configs)
    starts, ends = planner_like_edges(drake, n_edges, rng, oversample=20)
    fast.is_free(qs[0]), fast.edge_is_free(starts[0], ends[0])
    us = {}
    for name, world in (("drake", drake), ("spheres", fast)):
        _, t = timed(lambda w=world: [w.is_free(q) for q in qs])
        _, te = timed(lambda w=world: [w.edge_is_free(a, b) for a, b in zip(starts, ends)])
        us[name] = (1e6 * t / len(qs), 1e6 * te / len(starts))
    (dc, de), (fc, fe) = us["drake"], us["spheres"]
    return f"| {label} | {dc:.1f} | {fc:.2f} | {dc / fc:.1f}x | {de:,.0f} | {fe:,.1f} | {de / fe:.1f}x |"


def certified_row(label: str, spec, scene, n_edges: int) -> str:
    """Certified edges (spheres, Drake behind them) against Drake's certified walk and both fixed-step checks,
    on the same planner-like edges; and the edges called free that collide at a tenth of the step,
    unpadded."""
    worlds = {
        (edge, collision): make_world(spec, scene, parallelism=1, edge_check=edge, collision=collision)
        for edge in ("certified", "fixed_step")
        for collision in ("spheres", "drake")
    }
    fine = make_world(
        spec,
        scene,
        edge_step_size=spec.edge_step_size / 10,
        env_collision_padding=0.0,
        self_collision_padding=0.0,
        collision="drake",
    )
    rng = np.random.default_rng(1)
    starts, ends = planner_like_edges(worlds["fixed_step", "drake"], n_edges, rng, oversample=20)
    times, answers = {}, {}
    for key, world in worlds.items():
        world.edges_are_free(starts[:2], ends[:2])
        answers[key], times[key] = timed(lambda w=world: w.edges_are_free(starts, ends))
    proven = np.mean(worlds["certified", "spheres"].sphere_checker().certify_edges(starts, ends, 2e-5) == 0)
    wrong = int(np.sum(answers["certified", "spheres"] & ~fine.edges_are_free(starts, ends)))
    us = {k: 1e6 * t / len(starts) for k, t in times.items()}
    return (
        f"| {label} | {len(starts)} | {us['certified', 'spheres']:,.0f} | {us['certified', 'drake']:,.0f} | "
        f"{us['fixed_step', 'spheres']:,.0f} | {us['fixed_step', 'drake']:,.0f} | {proven:.2f} | "
        f"{answers['certified', 'spheres'].mean():.2f} / {answers['certified', 'drake'].mean():.2f} | "
        f"{wrong} "
        "|"
    )


def table(header: str, cases: list, make_row) -> str:
    """One Markdown table: ``header``, its separator and ``make_row(label, spec, scene)`` for each case, each
    line printed as it is made."""
    lines = [header, "|" + "---|" * (header.count("|") - 1)]
    print("\n" + "\n".join(lines), flush=True)
    for case in cases:
        lines.append(make_row(*case))
        print(lines[-1], flush=True)
    return "\n".join(lines)


def main() -> None:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--configs", type=int, default=20000)
    parser.add_argument("--edges", type=int, default=300)
    parser.add_argument("--out", type=Path, default=None, help="also write the table to this markdown file")
    args = parser.parse_args()
    logging.getLogger("drake").setLevel(logging.WARNING)
    robots = [get_robot(name) for name in available_robots()]
    cases = [(f"{r.name} / {r.default_family} 0", r, make_scene(r.default_family, 0)) for r in robots]
    panda = get_robot("panda")
    cases.append(("panda / panda_mbm 0", panda, make_scene("panda_mbm", 0)))
    robots_and_mbm = cases[:]
    for n in (10, 100, 1000):
        cases.append((f"panda / {n} random 4 cm boxes", panda, clutter(n, np.random.default_rng(n))))
    big = args.configs // 4  # the Panda's configurations in a batch
    one, one_panda = args.configs // 10, args.configs // 40  # configurations one a call
    tables = [
        table(
            "| robot / scene | leaf spheres | Drake us/config | spheres us/config | ratio | Drake share | "
            "Drake us/edge | spheres us/edge | ratio | Drake share | answers that differ |",
            cases,
            lambda label, spec, scene: row(
                label, spec, scene, args.configs if spec.name != "panda" else big, args.edges
            ),
        ),
        table(
            "| robot / scene | edges | certified, spheres us/edge | certified, Drake us/edge | fixed step, "
            "spheres | fixed step, Drake | proven by the spheres alone | free (spheres / Drake certified) | "
            "free but colliding finely |",
            robots_and_mbm,
            lambda label, spec, scene: certified_row(label, spec, scene, args.edges),
        ),
        table(
            "| robot / scene | Drake us/call, one configuration | spheres | ratio | Drake us/call, one "
            "edge | spheres | ratio |",
            robots_and_mbm,
            lambda label, spec, scene: one_query_row(
                label, spec, scene, one if spec.name != "panda" else one_panda, args.edges
            ),
        ),
    ]
    if args.out is not None:
        args.out.write_text("\n\n".join(tables) + "\n")


if __name__ == "__main__":
    main()
