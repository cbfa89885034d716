"""Kinematic motion bounds of a robot, from its MultibodyPlant: how far any point of a body's collision
geometry can move per unit of each joint. Certified edge checks (:mod:`mnp_drake.certified`) walk segments by
them, and a user's robot (:func:`mnp_drake.robot.robot_from_model`) gets its edge step from them."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from pydrake.geometry import Box, Capsule, Convex, Cylinder, Ellipsoid, HalfSpace, Mesh, Sphere
from pydrake.multibody.plant import MultibodyPlant
from pydrake.multibody.tree import ModelInstanceIndex, PrismaticJoint, RevoluteJoint, WeldJoint


def shape_radius(shape) -> float:
    """Largest distance from the shape's own frame origin to a point of the shape (m)."""
    if isinstance(shape, Sphere):
        return shape.radius()
    if isinstance(shape, Box):
        return 0.5 * float(np.linalg.norm([shape.width(), shape.depth(), shape.height()]))
    if isinstance(shape, Cylinder):
        return float(np.hypot(shape.radius(), 0.5 * shape.length()))
    if isinstance(shape, Capsule):
        return shape.radius() + 0.5 * shape.length()
    if isinstance(shape, Ellipsoid):
        return max(shape.a(), shape.b(), shape.c())
    if isinstance(shape, (Convex, Mesh)):
        hull = shape.GetConvexHull()
        return float(max(np.linalg.norm(hull.vertex(i)) for i in range(hull.num_vertices())))
    if isinstance(shape, HalfSpace):
        return np.inf
    raise ValueError(f"shape: no motion bound for a {type(shape).__name__}")


@dataclass(frozen=True)
class MotionBounds:
    """Per-body speed bounds of a robot.

    Attributes:
        bodies: the robot bodies with collision geometry, as BodyIndex values, shape (B,).
        rates: L, shape (B, d): an upper bound on the speed (m per unit of q_i, i.e. m/rad or m/m) of any
            point of body b's collision geometry when joint i moves, whatever the configuration.
        ancestors: (B, d) bool: whether joint i lies between the world and body b (only those move it).
    """

    bodies: np.ndarray
    rates: np.ndarray
    ancestors: np.ndarray

    def pair_rates(self, a: int, b: int) -> np.ndarray:
        """(d,) speed bound of the distance between bodies ``a`` and ``b`` (rows of ``bodies``): joints that
        move both move them rigidly together and cannot change their distance."""
        only_one = self.ancestors[a] ^ self.ancestors[b]
        return np.where(only_one, self.rates[a] + self.rates[b], 0.0)


def motion_bounds(
    plant: MultibodyPlant,
    scene_graph_inspector,
    instance: ModelInstanceIndex,
    lower: np.ndarray,
    upper: np.ndarray,
) -> MotionBounds:
    """The speed bounds of every body of ``instance`` that has collision geometry, from the plant's kinematic
    tree: for a revolute joint i and a body b below it, L_bi = the longest chain of fixed offsets from the
    joint's axis to b's frame (plus the travel of any prismatic joint in between, from its limits) plus the
    radius of b's geometry; for a prismatic joint, L_bi = 1. The plant must be finalized and its positions
    must be exactly the robot's joints, in configuration order."""
    joints = []
    for idx in plant.GetJointIndices(instance):
        joint = plant.get_joint(idx)
        if joint.num_positions() == 1:
            joints.append(joint)
    if len(joints) != plant.num_positions():
        raise ValueError(
            f"plant: certified checks need one-dof joints for every position; got {len(joints)} joints for "
            f"{plant.num_positions()} positions"
        )
    by_child = {int(j.child_body().index()): j for j in joints}
    welded_parent = {}
    for idx in plant.GetJointIndices(instance):
        joint = plant.get_joint(idx)
        if joint.num_positions() == 0:
            welded_parent[int(joint.child_body().index())] = joint
    d = plant.num_positions()
    bodies, rates, ancestors = [], [], []
    for bidx in plant.GetBodyIndices(instance):
        body = plant.get_body(bidx)
        geometries = plant.GetCollisionGeometriesForBody(body)
        if not geometries:
            continue
        radius = 0.0
        for gid in geometries:
            X_BG = scene_graph_inspector.GetPoseInFrame(gid)
            radius = max(
                radius,
                float(np.linalg.norm(X_BG.translation())) + shape_radius(scene_graph_inspector.GetShape(gid)),
            )
        L, anc = np.zeros(d), np.zeros(d, dtype=bool)
        # walk up from the body: reach = the longest distance from the current joint's axis point to b's
        # points
        reach = radius
        current = body
        while True:
            joint = by_child.get(int(current.index())) or welded_parent.get(int(current.index()))
            if joint is None:
                break
            X_CM = joint.frame_on_child().GetFixedPoseInBodyFrame()
            reach += float(
                np.linalg.norm(X_CM.translation())
            )  # the joint's frame on the child, to the child's origin
            if isinstance(joint, WeldJoint):
                reach += float(np.linalg.norm(joint.X_FM().translation()))
            if joint.num_positions() == 1:
                i = joint.position_start()
                anc[i] = True
                if isinstance(joint, PrismaticJoint):
                    L[i] = 1.0
                    reach += max(abs(float(lower[i])), abs(float(upper[i])))
                elif isinstance(joint, RevoluteJoint):
                    L[i] = reach
                else:
                    raise ValueError(
                        f"plant: joint {joint.name()} is a {type(joint).__name__}; certified checks support "
                        "revolute and prismatic joints"
                    )
            X_PF = joint.frame_on_parent().GetFixedPoseInBodyFrame()
            reach += float(np.linalg.norm(X_PF.translation()))
            current = joint.parent_body()
        bodies.append(int(bidx))
        rates.append(L)
        ancestors.append(anc)
    return MotionBounds(
        np.asarray(bodies, dtype=int),
        np.asarray(rates).reshape(-1, d),
        np.asarray(ancestors, dtype=bool).reshape(-1, d),
    )
