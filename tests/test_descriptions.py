"""Robot descriptions as ROS users have them: each repair from a small URDF snippet."""

import logging
from pathlib import Path

import numpy as np
import pytest

from mnp_drake.collision import make_world
from mnp_drake.robot import get_robot, robot_from_model, robot_reference

INERTIAL = (
    '<inertial><mass value="1"/>'
    '<inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>'
)


def _link(name: str, geometry: str = '<box size="0.1 0.1 0.3"/>', visual: str = "") -> str:
    return (
        f'<link name="{name}">{INERTIAL}{visual}<collision><origin xyz="0 0 '
        f'0.15"/><geometry>{geometry}</geometry>'
        f"</collision></link>"
    )


def _joint(
    name: str,
    parent: str,
    child: str,
    kind: str = "revolute",
    extra: str = "",
    limit: str = 'lower="-1.5" upper="1.5"',
) -> str:
    return (
        f'<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/><origin xyz="0 '
        "0 "
        '0.3"/>'
        f'<axis xyz="0 1 0"/><limit {limit} velocity="1" effort="5"/>{extra}</joint>'
    )


def _write(path: Path, body: str) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(f'<?xml version="1.0"?>\n<robot name="r">{body}</robot>\n')
    return path


@pytest.fixture(autouse=True)
def _cache(tmp_path, monkeypatch):
    monkeypatch.setenv("MNP_DRAKE_CACHE", str(tmp_path / "cache"))


def _mesh_package(root: Path) -> Path:
    """A ROS package 'my_arm' with one STL mesh (upper-case extension) under meshes/."""
    import trimesh

    (root / "my_arm" / "meshes").mkdir(parents=True)
    (root / "my_arm" / "package.xml").write_text(
        '<?xml version="1.0"?><package format="2"><name>my_arm</name>'
        "<version>1.0.0</version><description>d</description>"
        '<maintainer email="a@b.c">a</maintainer><license>BSD</license></package>'
    )
    trimesh.creation.box(extents=(0.1, 0.1, 0.3)).export(root / "my_arm" / "meshes" / "link.STL")
    return root / "my_arm"


def _mesh_arm(urdf: Path) -> Path:
    mesh = '<mesh filename="package://my_arm/meshes/link.STL"/>'
    return _write(urdf, '<link name="world"/>' + _link("a", mesh) + _joint("j", "world", "a"))


def test_package_uris_resolve_from_the_package_xml_above_the_model(tmp_path):
    package = _mesh_package(tmp_path / "src")
    spec = robot_from_model(_mesh_arm(package / "urdf" / "arm.urdf"))
    assert spec.joint_names == ("j",) and make_world(spec).is_free(np.zeros(1))


def test_package_uris_resolve_from_an_explicit_package_path_and_a_missing_one_names_what_was_searched(
    tmp_path,
):
    package = _mesh_package(tmp_path / "src")
    urdf = _mesh_arm(tmp_path / "elsewhere" / "arm.urdf")
    with pytest.raises(ValueError, match=r"no package 'my_arm'.*--package-path my_arm=FOLDER"):
        robot_from_model(urdf)
    spec = get_robot(robot_reference(urdf, package_paths={"my_arm": str(package)}))
    assert spec.joint_names == ("j",)


def test_an_undefined_material_is_repaired_with_a_notice(tmp_path, caplog):
    visual = '<visual><geometry><box size="0.1 0.1 0.3"/></geometry><material name="black"/></visual>'
    urdf = _write(
        tmp_path / "arm.urdf", '<link name="world"/>' + _link("a", visual=visual) + _joint("j", "world", "a")
    )
    with caplog.at_level(logging.WARNING, logger="mnp_drake.descriptions"):
        spec = robot_from_model(urdf)
    assert spec.model_path != urdf and "'black' is used but never defined" in caplog.text


def test_a_mimic_joint_follows_its_welded_leader_and_a_planned_leader_leaves_it_welded(tmp_path):
    body = (
        '<link name="world"/>'
        + _link("a")
        + _link("f1", '<box size="0.02 0.02 0.05"/>')
        + _link("f2", '<box size="0.02 0.02 0.05"/>')
        + _joint("arm", "world", "a")
        + _joint("finger1", "a", "f1", "prismatic", limit='lower="0" upper="0.04"')
        + _joint(
            "finger2",
            "a",
            "f2",
            "prismatic",
            extra='<mimic joint="finger1" multiplier="-1" offset="0.01"/>',
            limit='lower="-0.04" upper="0.04"',
        )
    )
    urdf = _write(tmp_path / "gripper.urdf", body)
    spec = get_robot(robot_reference(urdf, joints=["arm"], welded_joints={"finger1": 0.03}))
    assert spec.joint_names == ("arm",)
    assert dict(spec.welded_joints) == pytest.approx({"finger1": 0.03, "finger2": -0.02})
    assert make_world(spec).is_free(np.zeros(1))
    planned = robot_from_model(urdf)  # no group: finger1 planned, its follower welded
    assert planned.joint_names == ("arm", "finger1") and "finger2" in dict(planned.welded_joints)
    with pytest.raises(ValueError, match="'finger2' mimics 'finger1'"):
        get_robot(robot_reference(urdf, joints=["arm", "finger2"]))


def test_a_continuous_joint_is_planned_over_a_stated_range(tmp_path):
    urdf = _write(
        tmp_path / "spin.urdf",
        '<link name="world"/>' + _link("a") + _joint("spin", "world", "a", "continuous", limit=""),
    )
    spec = robot_from_model(urdf)
    assert spec.lower == pytest.approx((-np.pi,)) and spec.upper == pytest.approx((np.pi,))
    narrow = robot_from_model(urdf, {"continuous_range": 1.0})
    assert narrow.upper == pytest.approx((1.0,))


def test_joints_outside_the_planning_group_are_welded_and_an_srdf_group_names_them(tmp_path):
    body = (
        '<link name="world"/>'
        + _link("a")
        + _link("b")
        + _link("c")
        + _joint("j1", "world", "a")
        + _joint("j2", "a", "b")
        + _joint("j3", "b", "c")
    )
    urdf = _write(tmp_path / "arm.urdf", body)
    srdf = tmp_path / "arm.srdf"
    srdf.write_text(
        '<robot name="r"><group name="first_two"><chain base_link="world" tip_link="b"/></group></robot>'
    )
    spec = get_robot(robot_reference(urdf, srdf=srdf, group="first_two", welded_joints={"j3": 0.5}))
    assert spec.joint_names == ("j1", "j2") and dict(spec.welded_joints) == {"j3": 0.5}
    with pytest.raises(ValueError, match="no group 'arm'"):
        get_robot(robot_reference(urdf, srdf=srdf, group="arm"))
    with pytest.raises(ValueError, match="no revolute, prismatic or continuous joint 'j9'"):
        get_robot(robot_reference(urdf, joints=["j9"]))


def test_a_xacro_file_is_expanded_with_its_arguments(tmp_path):
    xacro = tmp_path / "arm.urdf.xacro"
    xacro.write_text(f"""<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:arg name="length" default="0.3"/>
  <link name="world"/>
  <link name="a">{INERTIAL}<collision><geometry><box size="0.1 0.1 $(arg length)"/></geometry>
    </collision></link>
  <joint name="j" type="revolute"><parent link="world"/><child link="a"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" velocity="1" effort="5"/></joint>
</robot>""")
    spec = get_robot(robot_reference(xacro, xacro_args={"length": "0.6"}))
    assert spec.joint_names == ("j",)
    assert "0.6" in Path(spec.model_path).read_text()


def test_a_link_without_collision_geometry_can_collide_with_its_visual_geometry(tmp_path):
    visual = '<visual><geometry><box size="0.1 0.1 0.3"/></geometry></visual>'
    urdf = _write(
        tmp_path / "arm.urdf",
        f'<link name="world"/><link name="a">{INERTIAL}{visual}</link>' + _joint("j", "world", "a"),
    )
    with pytest.raises(ValueError, match="no collision geometry"):
        robot_from_model(urdf)
    assert robot_from_model(urdf, {"collision_from_visual": True}).joint_names == ("j",)


def _overlapping_arm(urdf: Path) -> Path:
    """A chain whose sphere ``c`` always overlaps link ``a`` (their meshes meet at a's top, two joints apart),
    and whose rod ``d`` hits ``a`` only when the three upper joints fold it down."""
    no_offset = '<origin xyz="0 0 0"/>'
    body = (
        '<link name="world"/>'
        + _link("a")
        + f'<link name="b">{INERTIAL}</link>'
        + f'<link name="c">{INERTIAL}<collision><geometry><sphere radius="0.1"/></geometry>'
        "</collision></link>" + f'<link name="d">{INERTIAL}<collision><origin xyz="0 0 0.35"/>'
        '<geometry><box size="0.05 0.05 0.5"/></geometry></collision></link>'
        + _joint("j1", "world", "a").replace('<origin xyz="0 0 0.3"/>', no_offset)
        + _joint("j2", "a", "b")
        + _joint("j3", "b", "c").replace('<origin xyz="0 0 0.3"/>', no_offset)
        + _joint("j4", "c", "d").replace('<origin xyz="0 0 0.3"/>', no_offset)
    )
    return _write(urdf, body)


def test_auto_collision_filters_leave_the_always_colliding_pair_unchecked_and_keep_the_sometimes_one(
    tmp_path,
):
    urdf = _overlapping_arm(tmp_path / "arm.urdf")
    plain = make_world(get_robot(str(urdf)), collision="drake")
    assert not plain.is_free(np.zeros(4))  # a and c overlap wherever the arm is
    spec = get_robot(robot_reference(urdf, auto_collision_filters=True))
    assert ("a", "c") in spec.collision_filters
    assert not any("d" in pair for pair in spec.collision_filters)
    world = make_world(spec, collision="drake")
    assert world.is_free(np.zeros(4))
    folded = np.array([0.0, 1.5, 1.5, 0.14])  # the rod points down into a
    assert not world.is_free(folded)
    assert {frozenset(p[:2]) for p in world.colliding_pairs(folded)} == {frozenset(("a", "d"))}
