"""The paper's multimodality study on the 2-D point: next-configuration collision rates of MNP and MPNet, and the
figure of their samples in front of a block."""

from __future__ import annotations

from pathlib import Path

import numpy as np


def next_configuration_collision_rates(mnp, mpnet, robot: str, envs: list[int], states_per_env: int = 50, seed: int = 0) -> dict[str, float]:
    """The paper's next-configuration collision rate: from free states c_t toward goals of non-trivial queries
    in ``envs``, one sample of c_{t+1} from each planner's network; the share whose edge c_t → c_{t+1} collides.

    ``mnp`` and ``mpnet`` are an MnpPlanner and an MPNetPlanner (their sampling options as configured)."""
    from mnp_drake.collision import make_world
    from mnp_drake.pointcloud import sample_surface_points
    from mnp_drake.queries import sample_queries
    from mnp_drake.robot import get_robot
    from mnp_drake.scenes import get_family

    spec = get_robot(robot)
    family = get_family(spec.default_family)
    hits = {"MNP": [], "MPNet": []}
    for env in envs:
        world = make_world(spec, family.make(env))
        cloud = sample_surface_points(world, seed=seed)
        for q in sample_queries(world, states_per_env, seed=np.random.default_rng([seed, env, 3])):
            for label, planner in (("MNP", mnp), ("MPNet", mpnet)):
                nxt = planner.sample_next(cloud, q.start, q.goal, 1)[0]
                hits[label].append(not world.edge_is_free(q.start, nxt))
    return {k: float(np.mean(v)) for k, v in hits.items()}


def blocked_state(world, rng: np.random.Generator, gap: float = 1.5, behind: float = 5.0):
    """A free c_t ``gap`` in front of one face of a block and a free goal ``behind`` past the opposite face,
    the straight line between them through the block (two routes around it), or None."""
    for obstacle in rng.permutation(list(world.scene.obstacles)):
        centre, half = np.array(obstacle.position[:2]), np.array(obstacle.size[:2]) / 2
        for axis in rng.permutation(2):
            for sign in rng.permutation([-1.0, 1.0]):
                e = np.eye(2)[axis] * sign
                start, goal = centre - e * (half[axis] + gap), centre + e * (half[axis] + behind)
                if np.all(np.abs(np.concatenate([start, goal])) < 19.5) and world.are_free(np.stack([start, goal])).all():
                    return start, goal
    return None


def multimodality_figure(mnp, mpnet, path: str | Path, *, env: int | None = None, samples: int = 300, seed: int = 0) -> dict[str, float]:
    """Scatter of next-configuration samples of MNP and MPNet (dropout on) for the 2-D point just in front of a
    block of an unseen simple2d environment (``env``, default: the first unseen one), with its goal behind the
    block, so that the two ways around it are about equally short. Returns the share of colliding steps per
    network."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.patches as mpatches
    import matplotlib.pyplot as plt

    from mnp_drake.collision import make_world
    from mnp_drake.pointcloud import sample_surface_points
    from mnp_drake.scenes import get_family

    family = get_family("simple2d")
    env = family.indices("unseen")[0] if env is None else env
    world = make_world("point2d", family.make(env))
    cloud = sample_surface_points(world, 1400, seed=seed)
    state = blocked_state(world, np.random.default_rng(seed))
    if state is None:
        raise ValueError(f"env: simple2d environment {env} has no block with free space in front of and behind it")
    start, goal = state
    fig, axes = plt.subplots(1, 2, figsize=(10, 5), sharey=True)
    inside = {}
    for ax, (label, planner) in zip(axes, (("MNP (mixture density)", mnp), ("MPNet (MSE, dropout)", mpnet))):
        pts = planner.sample_next(cloud, start, goal, samples)
        blocked = ~world.are_free(pts) | ~world.edges_are_free(np.repeat(start[None], len(pts), axis=0), pts)
        inside[label] = float(blocked.mean())
        for o in world.scene.obstacles:
            ax.add_patch(mpatches.Rectangle((o.position[0] - o.size[0] / 2, o.position[1] - o.size[1] / 2), o.size[0], o.size[1], color="0.6"))
        ax.scatter(pts[~blocked, 0], pts[~blocked, 1], s=6, c="tab:blue", label="free step")
        ax.scatter(pts[blocked, 0], pts[blocked, 1], s=6, c="tab:red", label="colliding step")
        ax.plot(*start, "go", ms=9, label="c_t")
        ax.plot(*goal, "k*", ms=12, label="goal")
        ax.set_title(f"{label}: {100 * inside[label]:.0f}% of steps collide")
        ax.set_xlim(-20, 20)
        ax.set_ylim(-20, 20)
        ax.set_aspect("equal")
        ax.legend(fontsize=7, loc="lower right")
    fig.suptitle(f"Next-configuration samples from c_t toward the goal behind a block ({world.scene.name})")
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)
    return inside
