"""The UR10 tasks are the thesis's: DH kinematics, the joint grid, eq. (4-1), reachable targets."""
import numpy as np
import pytest
import torch
from torchrl.envs.utils import check_env_specs

from tasks.ur10 import make
from tasks.ur10_model import dh_forward, grid_world
from tests.conftest import compose_cfg

REACH = compose_cfg("task=ur10/reach").task
PICK = compose_cfg("task=ur10/pick_place").task
HEXAGON = compose_cfg("task=ur10/hexagon").task


def test_mujoco_model_matches_the_dh_table():
    world = grid_world(make(REACH, 0).cfg)
    held = [REACH.held_joints.wrist_2, REACH.held_joints.wrist_3]
    base = np.array([0.0, 0.0, REACH.geometry.base_height])
    for index in np.random.default_rng(0).integers(0, world.n_states, 25):
        q = list(world.angles(index)) + held
        expected = base + dh_forward(q, tool_length=REACH.geometry.tool_length)
        np.testing.assert_allclose(world.ee[index], expected, atol=1e-6)


def test_grid_is_the_thesis_grid():
    env = make(REACH, 0)
    assert env.world.shape == (16, 10, 11, 4)
    assert env.world.n_states == 7040 and env.world.n_actions == 41
    assert env.action_spec.space.n == 41
    # action 16 + 3 sets the shoulder lift (2nd joint) to its 4th grid angle, -0.6 rad
    pose = env.start_index
    nxt, blocked = env.world.move(pose, 16 + 3)
    if not blocked:
        assert env.world.angles(nxt)[1] == pytest.approx(-0.6)
        assert (env.world.angles(nxt)[[0, 2, 3]] == env.world.angles(pose)[[0, 2, 3]]).all()


def test_specs_and_seeded_resets():
    for cfg in (REACH, PICK, HEXAGON):
        check_env_specs(make(cfg, 0))
        a, b = make(cfg, 7).reset(), make(cfg, 7).reset()
        assert torch.equal(a["observation"], b["observation"])
        if cfg.train_targets == "sampled":   # a fixed layout comes from `eval_seed`
            assert not torch.equal(make(cfg, 8).reset()["observation"], a["observation"])


def test_targets_lie_on_the_table_and_are_catchable():
    env = make(REACH, 3)
    for _ in range(10):
        env.reset()
        ball = env.ep.objectives[0]
        assert ball[2] == pytest.approx(REACH.geometry.table.top + REACH.geometry.ball_radius)
        assert env.world.catch_states(ball, REACH.reward.catch_radius).any()


def test_steps_to_set_is_a_shortest_path():
    world = grid_world(make(REACH, 0).cfg)
    goal = np.zeros(world.n_states, dtype=bool)
    free = np.flatnonzero(~world.collides)
    goal[free[100]] = True
    dist = world.steps_to_set(goal)
    assert dist[free[100]] == 0
    # one move from the goal pose is one step away (when that move is not blocked)
    for action in range(world.n_actions):
        nxt, blocked = world.move(free[100], action)
        if not blocked and nxt != free[100]:
            assert dist[nxt] == 1
    # never fewer steps than the number of joints that differ
    for index in free[:200]:
        differ = (world.coords(index) != world.coords(free[100])).sum()
        assert dist[index] >= differ


def _drive_optimally(env, td):
    """Privileged controller: follow the BFS distance field down to the objective."""
    for _ in range(env.horizon):
        target = env.world.catch_states(env.objective(), env.catch_radius)
        dist = env.world.steps_to_set(target)
        action = min(range(env.world.n_actions),
                     key=lambda a: dist[env.world.move(env.ep.pose, a)[0]])
        td["action"] = torch.tensor(action)
        td = env.step(td)
        if td["next", "done"]:
            return td
        td = td["next"].clone()
    return td


@pytest.mark.parametrize("cfg", [REACH, PICK], ids=["reach", "pick_place"])
def test_success_is_reachable_in_the_optimal_number_of_steps(cfg):
    env = make(cfg, 11, evaluation=True)
    for _ in range(3):
        td = _drive_optimally(env, env.reset())
        nxt = td["next"]
        assert nxt["success"].item() and nxt["terminated"].item()
        metric = cfg.metrics[0]
        assert nxt[metric].item() == nxt["optimal_steps"].item() <= env.horizon


def test_the_optimum_through_stages_is_the_old_pick_and_place_formula():
    """`steps_through` against the two-BFS formula it replaced: the best catching pose c
    minimises steps(start -> c) + steps(c -> goal)."""
    env = make(PICK, 0)
    world = env.world
    for _ in range(5):
        env.reset()
        ball, goal = env.ep.objectives
        catch = world.catch_states(ball, env.catch_radius)
        to_goal = world.steps_to_set(world.catch_states(goal, env.catch_radius))
        from_start = world.steps_to_set(np.eye(1, world.n_states, env.ep.pose, dtype=bool)[0])
        assert env.ep.optimal == np.min(np.where(catch, from_start + to_goal, np.inf))


def test_hexagon_assembly_places_six_balls_one_by_one():
    env = make(HEXAGON, 3, evaluation=True)
    assert env.stages == 12 and env.action_spec.space.n == 41
    # every goal is where the grid can release a ball, and a catch radius off the true vertex
    # at most by the configured placement's 4.4 cm (conf/task/ur10/hexagon.yaml)
    for goal in env.hexagon:
        assert env.world.catch_states(goal, env.catch_radius).any()
    snap = np.linalg.norm(env.hexagon - env.vertices, axis=1)
    assert snap.max() == pytest.approx(0.0436, abs=5e-4)
    td = env.reset()
    balls = env.ep.objectives[0::2]
    assert np.min(np.linalg.norm(balls[:, None] - env.hexagon[None], axis=-1)) >= 0.08
    placed = []
    for _ in range(env.horizon):   # the per-stage BFS controller, watching each release
        before = env.ep.stage
        target = env.world.catch_states(env.objective(), env.catch_radius)
        dist = env.world.steps_to_set(target)
        td["action"] = torch.tensor(min(range(env.world.n_actions),
                                        key=lambda a: dist[env.world.move(env.ep.pose, a)[0]]))
        td = env.step(td)
        nxt = td["next"]
        if env.ep.stage > before and before % 2:
            placed.append(nxt["balls_placed"].item())
        if nxt["done"]:
            break
        td = nxt.clone()
    assert placed == [1.0, 2.0, 3.0, 4.0, 5.0, 6.0]
    assert nxt["success"].item() and nxt["stages_done"].item() == 12
    steps = nxt["steps_to_complete"].item()
    assert env.ep.optimal <= steps < env.horizon
    assert nxt["steps_per_ball"].item() == pytest.approx(steps / 6)
    assert abs(nxt["shape_error"].item() - snap.max()) < env.catch_radius
    # the assembly's state index tells the twelve stages apart for a Q-table
    assert env.observation_spec["state_index"].space.n == 12 * env.world.n_states


def test_random_policy_does_not_succeed():
    env = make(REACH, 5)
    rollout = env.rollout(2000, break_when_any_done=False)
    successes = rollout["next", "success"].sum().item()
    episodes = rollout["next", "done"].sum().item()
    assert successes / max(episodes, 1) < 0.2


def test_reward_follows_eq_4_1():
    env = make(REACH, 0)
    env.reset()
    catch = np.flatnonzero(env.world.catch_states(env.ep.objectives[0], env.catch_radius))[0]
    env.ep.last_distance = 0.3
    env.ep.pose = catch
    d = env.distance()
    reach, far = REACH.reward.reach_reward, REACH.reward.far_penalty
    assert env.reward_at(d) == pytest.approx(reach + (0.3 - d) / 0.02 * 0.1 - 0.1)
    assert env.reward_at(1.5) == pytest.approx((0.3 - 1.5) / 0.02 * 0.1 - 0.1 + far)
    env.shaping = "inverse_distance"
    assert env.reward_at(0.25) == pytest.approx(4.0)
    assert env.reward_at(1.5) == far
    env.shaping = "step_penalty"
    assert env.reward_at(0.25) == -1.0


def test_blocked_move_keeps_the_pose_and_reports_collision():
    env = make(REACH, 0)
    world = env.world
    env.reset()
    for pose in np.flatnonzero(~world.collides):
        for action in range(world.n_actions):
            _, blocked = world.move(pose, action)
            if blocked:
                td = env.reset()
                env.ep.pose = pose
                td["action"] = torch.tensor(action)
                out = env.step(td)["next"]
                assert out["collision"].item() and out["state_index"].item() == pose
                return
    pytest.fail("no blocked move on the grid: the table is not in the model")


CONTINUOUS = compose_cfg("task=ur10/reach_continuous").task


def test_continuous_control_moves_by_bounded_deltas_and_refuses_contact():
    env = make(CONTINUOUS, 0)
    check_env_specs(env)
    td = env.reset()
    q0 = env.ep.q.copy()
    td["action"] = torch.tensor([1.0, -1.0, 0.5, 0.0])
    out = env.step(td)["next"]
    if not out["collision"].item():
        np.testing.assert_allclose(env.ep.q - q0, np.clip(q0 + [0.1, -0.1, 0.05, 0.0], env.q_low,
                                                          env.q_high) - q0, atol=1e-9)
        held = [CONTINUOUS.held_joints.wrist_2, CONTINUOUS.held_joints.wrist_3]
        expected = np.array([0, 0, CONTINUOUS.geometry.base_height]) + \
            dh_forward(list(env.ep.q) + held, tool_length=CONTINUOUS.geometry.tool_length)
        np.testing.assert_allclose(env.ep.ee, expected, atol=1e-6)
    # drive the shoulder down into the table: the move that would touch it is refused
    refused = False
    for _ in range(60):
        td = out.clone()
        td["action"] = torch.tensor([0.0, 1.0, 1.0, 0.0])
        out = env.step(td)["next"]
        refused |= out["collision"].item()
        assert not env.arm.pose(env.ep.q)[1]   # the arm never rests in contact
    assert refused


BARS = compose_cfg("task=ur10/hexagon_bars").task


def test_bar_headings_are_modulo_half_a_turn():
    from tasks.ur10 import heading_gap
    assert heading_gap(0.0, np.pi) == pytest.approx(0.0, abs=1e-12)
    assert heading_gap(0.0, np.pi / 2) == pytest.approx(np.pi / 2)
    assert heading_gap(np.deg2rad(170), np.deg2rad(10)) == pytest.approx(np.deg2rad(20))


def test_hexagon_edges_are_the_sides_midpoints_and_directions():
    from tasks.ur10_model import hexagon_edges
    layout = dict(BARS.hexagon)
    middles, headings = hexagon_edges(layout, 0.82)
    center = np.asarray(layout["center"])
    np.testing.assert_allclose(np.linalg.norm(middles[:, :2] - center, axis=1),
                               layout["circumradius"] * np.cos(np.pi / 6))
    radial = np.arctan2(*(middles[:, :2] - center).T[::-1])
    np.testing.assert_allclose(np.cos(headings - radial), 0.0, atol=1e-12)   # along the side


def _pose_over(env, point, heading):
    """Joint angles that put the tip at `point` with the magnet down and the tool at `heading`
    (least squares from a few starts; the test's own inverse kinematics)."""
    from scipy.optimize import least_squares
    rng = np.random.default_rng(0)
    for _ in range(40):
        def residual(q):
            ee, _ = env.arm.pose(q)
            axes = env.arm.tool_axes()
            turn = np.arctan2(axes[1, 0], axes[0, 0]) - heading
            return np.concatenate([(ee - point) / 0.01, [5 * (1 + axes[2, 2]),
                                   np.arctan2(np.sin(turn), np.cos(turn))]])
        q = least_squares(residual, rng.uniform(env.q_low, env.q_high),
                          bounds=(env.q_low, env.q_high)).x
        ee, touches = env.arm.pose(q)
        if not touches and np.linalg.norm(ee - point) < 0.5 * env.catch_radius and \
                -env.arm.tool_axes()[2, 2] > 0.95:
            return q
    raise AssertionError(f"no pose found over {point}")


def test_a_bar_is_picked_only_at_its_heading_and_keeps_its_offset():
    env = make(BARS, 1, evaluation=True)
    assert env.action_spec.shape == (6,) and env.n_joints == 6
    td = env.reset()
    bar, heading = env.ep.objectives[0], env.ep.headings[0]
    q_cross = _pose_over(env, bar, heading + np.pi / 2)   # right place, bar across the tool
    q_along = _pose_over(env, bar, heading + np.pi)       # a bar is symmetric: same heading
    for q, picked in ((q_cross, False), (q_along, True)):
        env.ep.q = q
        td["action"] = torch.zeros(6)   # stay: the pose is judged after the (null) move
        nxt = env.step(td)["next"]
        assert nxt["stages_done"].item() == int(picked)
    assert env.ep.stage == 1
    assert np.cos(env.ep.offset) == pytest.approx(-1.0, abs=0.02)   # picked half a turn round
    # carried, the bar's heading is the tool's plus the offset it was picked with
    assert env.bar_heading() == pytest.approx(env.tool_heading() + env.ep.offset)


def test_hovering_misaligned_over_a_bar_earns_no_stage_reward():
    """The stage reward comes once, with the stage: SAC found that hovering within the catch
    radius at the wrong heading paid the pick's +10 on every step (return 5583, no bar picked)."""
    env = make(BARS, 1, evaluation=True)
    td = env.reset()
    bar, heading = env.ep.objectives[0], env.ep.headings[0]
    env.ep.q = _pose_over(env, bar, heading + np.pi / 2)
    env.ep.ee, _ = env.arm.pose(env.ep.q)
    env.ep.axes = env.arm.tool_axes()
    env.ep.last_distance, env.ep.last_heading_gap = env.distance(), env.heading_gap()
    rewards = []
    for _ in range(3):
        td["action"] = torch.zeros(6)
        td = env.step(td)["next"].clone()
        rewards.append(td["reward"].item())
    assert env.ep.stage == 0 and max(rewards) < 0.0   # the step cost, nothing else
