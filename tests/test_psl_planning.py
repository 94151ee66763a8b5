"""PSL visual motion planning (tasks/psl/planning.py), on robosuite's Panda from the Lift task."""
import numpy as np
import pytest

import tasks
from tasks.psl.planning import (
    ArmKinematics,
    PointCloudCollision,
    densify,
    plan_path,
    solve_ik,
    validity_checker,
)
from tests.conftest import compose_cfg

JOINTS = [f"robot0_joint{i}" for i in range(1, 8)]
EE_SITE = "gripper0_right_grip_site"


@pytest.fixture(scope="module")
def scene():
    return tasks.make(compose_cfg("task=robosuite/lift").task, seed=0).scene


@pytest.fixture(scope="module")
def kin(scene):
    return ArmKinematics(scene.model, JOINTS, EE_SITE, data=scene.data)


def box_points(centre, axes, half, spacing=0.005):
    """Dense points filling a box: `axes` (3, 3) rows are its unit axes, `half` its half-sizes."""
    grids = [np.arange(-h, h + 1e-9, spacing) for h in half]
    local = np.stack(np.meshgrid(*grids, indexing="ij"), -1).reshape(-1, 3)
    return np.asarray(centre) + local @ np.asarray(axes)


@pytest.fixture(scope="module")
def wall(kin, scene):
    """Two configurations (base joint +-0.6 rad from the start pose) and a 0.3 x 0.02 x 0.3 m wall
    of points across the middle of the EE's straight line between them."""
    kin.sync(scene.data)
    q0 = kin.arm_qpos(scene.data)
    q_a, q_b = q0.copy(), q0.copy()
    q_a[0] += 0.6
    q_b[0] -= 0.6
    p_a, p_b = kin.fk(q_a)[0], kin.fk(q_b)[0]
    normal = (p_b - p_a) * [1, 1, 0]
    normal /= np.linalg.norm(normal)
    axes = np.array([np.cross([0, 0, 1], normal), normal, [0, 0, 1]])
    cloud = PointCloudCollision(box_points((p_a + p_b) / 2, axes, [0.15, 0.01, 0.15]))
    return q_a, q_b, cloud


def test_fk_matches_simulator(kin, scene):
    kin.sync(scene.data)
    before = scene.data.qpos.copy()
    pos, rot = kin.fk(kin.arm_qpos(scene.data))
    np.testing.assert_allclose(pos, scene.data.site_xpos[kin.site], atol=1e-9)
    np.testing.assert_allclose(rot.ravel(), scene.data.site_xmat[kin.site], atol=1e-9)
    kin.fk(kin.lower)
    np.testing.assert_array_equal(scene.data.qpos, before)   # the simulation's data is untouched


def test_ik_reaches_random_targets(kin, scene):
    kin.sync(scene.data)
    q_start = kin.arm_qpos(scene.data)
    base = scene.data.xpos[scene.model.body("robot0_base").id]
    rng = np.random.default_rng(0)
    solved = 0
    while solved < 10:
        target = kin.fk(rng.uniform(kin.lower, kin.upper))[0]
        if target[0] < base[0] + 0.2 or target[2] < base[2] - 0.05:   # in front, above the table
            continue
        q = solve_ik(kin, target, q_start=q_start, rng=np.random.default_rng(solved))
        assert q is not None
        assert np.all(q >= kin.lower) and np.all(q <= kin.upper)
        assert np.linalg.norm(kin.fk(q)[0] - target) < 5e-3
        solved += 1


def test_ik_with_orientation_and_validity(kin, scene, wall):
    q_a, _, cloud = wall
    pos, rot = kin.fk(q_a)
    ok = validity_checker(kin, cloud)
    q = solve_ik(kin, pos, rot, q_start=q_a + 0.3, rng=np.random.default_rng(0), valid=ok)
    got_pos, got_rot = kin.fk(q)
    assert np.linalg.norm(got_pos - pos) < 5e-3
    assert np.arccos(np.clip((np.trace(got_rot.T @ rot) - 1) / 2, -1, 1)) < 0.05
    assert ok(q)
    # Nothing is valid: IK gives up rather than return a colliding solution.
    never = solve_ik(kin, pos, q_start=q_a, rng=np.random.default_rng(0), restarts=2,
                     valid=lambda q: False)
    assert never is None


def test_spheres_cover_collision_geoms(kin, scene):
    assert 50 <= kin.num_spheres <= 150
    rng = np.random.default_rng(1)
    for _ in range(5):
        centres, radii = kin.spheres(rng.uniform(kin.lower, kin.upper))
        for g in kin.geoms:
            own = kin.sphere_geom == g
            gap = np.linalg.norm(centres[own] - kin.data.geom_xpos[g], axis=1) - radii[own]
            assert gap.min() < 0, scene.model.geom(g).name
    # The hand and fingers are part of the robot.
    assert kin.sphere_mask("gripper0_").sum() > 0


def test_attach_moves_with_the_hand(kin, scene):
    kin.sync(scene.data)
    q = kin.arm_qpos(scene.data)
    pos, _ = kin.fk(q)
    cube = box_points(pos, np.eye(3), [0.02, 0.02, 0.02])
    count = kin.num_spheres
    kin.attach(cube, q)
    try:
        assert kin.num_spheres == count + 8          # the cube's hull: its 8 corners
        rot = kin.fk(q)[1]
        corners = box_points(pos, np.eye(3), [0.02, 0.02, 0.02], spacing=0.04)
        moved = q.copy()
        moved[0] += 0.5
        centres, radii = kin.spheres(moved)
        new_pos, new_rot = kin.fk(moved)
        held = centres[count:]
        # Rigidly carried: the same corners, in the EE frame, as when grasped.
        expected = new_pos + ((corners - pos) @ rot) @ new_rot.T
        assert np.abs(held[:, None] - expected[None]).max(-1).min(1).max() < 1e-9
        assert np.all(radii[count:] == 0.01)
    finally:
        kin.detach()
    assert kin.num_spheres == count


def test_grasp_check_gripper_vs_object(kin, scene):
    """§D.3.1: the object's points against the gripper's spheres alone."""
    kin.sync(scene.data)
    q = kin.arm_qpos(scene.data)
    gripper = kin.sphere_mask("gripper0_")
    pos, _ = kin.fk(q)
    between_fingers = PointCloudCollision(box_points(pos, np.eye(3), [0.025, 0.025, 0.025]))
    far = PointCloudCollision(box_points(pos + [0.3, 0, 0], np.eye(3), [0.025, 0.025, 0.025]))
    assert between_fingers.collides(*kin.spheres(q, mask=gripper))
    assert not far.collides(*kin.spheres(q, mask=gripper))


def test_point_cloud_collision():
    cloud = PointCloudCollision(np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]]), margin=0.01)
    assert cloud.collides(np.array([[0.0, 0.0, 0.1]]), np.array([0.095]))
    assert not cloud.collides(np.array([[0.0, 0.0, 0.1], [0.5, 0.0, 0.0]]), np.array([0.08, 0.3]))
    assert cloud.min_distance(np.array([[0.0, 0.0, 0.1]]), np.array([0.05])) == pytest.approx(0.05)
    assert not PointCloudCollision(np.zeros((0, 3))).collides(np.zeros((1, 3)), np.ones(1))


def test_plan_avoids_wall(kin, scene, wall):
    q_a, q_b, cloud = wall
    kin.sync(scene.data)
    ok = validity_checker(kin, cloud)
    assert ok(q_a) and ok(q_b)
    assert not all(ok(q) for q in densify([q_a, q_b], 0.01))   # the straight line goes through it
    result = plan_path(kin, ok, q_a, q_b, seed=0)
    print(f"\nwall: {result.status}, {result.checks} checks, {result.seconds:.2f} s, "
          f"{len(result.path or [])} waypoints")
    assert result.status == "exact"
    np.testing.assert_array_equal(result.path[0], q_a)
    np.testing.assert_array_equal(result.path[-1], q_b)
    assert all(ok(q) for q in densify(result.path, 0.01))
    # Same seed, same path (planning stops on a count of checks, not on time).
    again = plan_path(kin, ok, q_a, q_b, seed=0)
    assert again.checks == result.checks
    assert all(np.array_equal(a, b) for a, b in zip(again.path, result.path, strict=True))


def test_plan_straight_line_and_invalid_ends(kin, scene, wall):
    q_a, q_b, cloud = wall
    kin.sync(scene.data)
    free = plan_path(kin, lambda q: True, q_a, q_b)
    assert free.status == "exact" and len(free.path) == 2
    ok = validity_checker(kin, cloud)
    hand = PointCloudCollision(box_points(kin.fk(q_a)[0], np.eye(3), [0.03, 0.03, 0.03]))
    assert plan_path(kin, validity_checker(kin, hand), q_a, q_b).status == "start_invalid"
    assert plan_path(kin, validity_checker(kin, hand), q_b, q_a).status == "goal_invalid"
    assert plan_path(kin, ok, q_a, q_b, max_checks=300).status == "failed"
    with pytest.raises(ValueError, match="bitstar, rrtconnect"):
        plan_path(kin, ok, q_a, q_b, planner="aitstar")


def test_plan_from_a_start_just_past_a_joint_limit(kin, scene, wall):
    """MuJoCo's soft limits let a joint pushed to its stop sit a little past it: OMPL refuses
    such a start, so the path begins at the nearest state inside the bounds."""
    q_a, q_b, cloud = wall
    kin.sync(scene.data)
    def ok(q):   # as the Sequencing module checks a state: collisions only, where the robot is
        return not cloud.collides(*kin.spheres(q))
    past = q_a.copy()
    past[6] = kin.upper[6] + 1e-3   # the last wrist joint: the hand turns, the wall stays put
    assert ok(past) and not all(ok(q) for q in densify([past, q_b], 0.01))
    result = plan_path(kin, ok, past, q_b, seed=0)
    assert result.status == "exact"
    np.testing.assert_array_equal(result.path[0], kin.inside(past))
    assert result.path[0][6] == kin.upper[6]
    assert all(ok(q) for q in densify(result.path, 0.01))


def test_densify():
    path = [np.zeros(2), np.array([0.1, -0.05]), np.array([0.1, -0.05])]
    dense = densify(path, 0.03)
    steps = np.abs(np.diff(dense, axis=0)).max(1)
    assert steps.max() <= 0.03 + 1e-12
    np.testing.assert_array_equal(dense[0], path[0])
    np.testing.assert_array_equal(dense[-1], path[-1])
    assert len(dense) == 1 + 4 + 1
