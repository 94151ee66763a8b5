"""The KELO + Franka model and tasks (whole_body_manipulation_thesis §III-IV) and the hierarchical
learner's accounting (Algorithms 1-2)."""
import mujoco
import numpy as np
import pytest
import torch
from torchrl.envs.utils import check_env_specs

import algos
import tasks
from tasks.kelo_fr3 import MANIPULATION, NAVIGATION, arm_action
from tasks.kelo_model import BASE_CONTROLS, MOVED_JOINTS, build_mjcf, to_base_frame
from tests.conftest import compose_cfg, run_cli


def make(task, *overrides, evaluation=False, seed=0):
    return tasks.make(compose_cfg(f"task=kelo/{task}", *overrides).task, seed=seed,
                      evaluation=evaluation)


@pytest.mark.parametrize("base_control", BASE_CONTROLS)
@pytest.mark.parametrize("arm_control", ["position", "velocity"])
def test_the_model_compiles_in_every_control_mode(base_control, arm_control):
    geometry = compose_cfg("task=kelo/base").task.geometry
    for with_table in (False, True):
        model = mujoco.MjModel.from_xml_string(build_mjcf(geometry, base_control, arm_control,
                                                          with_table))
        assert model.nu == {"passive": 3, "active4": 4, "active8": 8}[base_control] + 7
        assert model.opt.timestep == pytest.approx(0.001)


@pytest.mark.parametrize("task", ["navigation", "navigation_active8", "manipulation", "whole_body"])
def test_specs_and_seeded_resets(task):
    check_env_specs(make(task))
    rollouts = []
    for _ in range(2):
        torch.manual_seed(0)               # random actions come from torch's generator
        rollouts.append(make(task, seed=3).rollout(20))
    assert torch.equal(rollouts[0]["next", "observation"], rollouts[1]["next", "observation"])
    assert not torch.equal(make(task, seed=3).reset()["observation"],
                           make(task, seed=4).reset()["observation"])


@pytest.mark.parametrize("twist", [(1.0, 0.0, 0.0), (0.0, -0.6, 0.0), (0.5, 0.5, 0.0),
                                   (0.0, 0.0, 0.8)])
def test_passive_mode_moves_the_base_at_the_commanded_twist(twist):
    env = make("navigation")
    env.reset()
    robot = env.robot
    robot.reset(np.zeros(2), 0.7)          # not aligned with world axes: the twist is the chassis's
    for _ in range(30):                    # 0.3 s to settle the casters and the servo
        robot.command_base(np.array(twist))
        robot.step()
    measured = np.mean([(robot.command_base(np.array(twist)), robot.step(), robot.base_twist())[2]
                        for _ in range(50)], axis=0)
    np.testing.assert_allclose(measured, twist, atol=0.05)   # within 5 cm/s, 0.05 rad/s


@pytest.mark.parametrize("mode", ["active4", "active8"])
def test_active_mode_wheel_speeds_give_the_expected_direction(mode):
    env = make("navigation", f"task.base_control={mode}")
    env.reset()
    robot = env.robot
    n = len(robot.base_ctrl)
    for speed, sign in ((30.0, 1.0), (-30.0, -1.0)):
        robot.reset(np.zeros(2), 0.0)
        for _ in range(100):               # 1 s, every hub wheel rolling at the same speed
            robot.command_base(np.full(n, speed))
            robot.step()
        vx, vy, omega = robot.base_twist()
        xy, _ = robot.base_pose()
        assert sign * vx > 0.5, (mode, speed, vx)   # wheels of radius 0.05 m: up to 1.5 m/s
        assert abs(vy) < 0.2 * abs(vx) and abs(omega) < 0.2
        assert sign * xy[0] > 0.3


def test_pressing_on_the_table_is_a_collision_with_the_penalty():
    env = make("manipulation")
    threshold = env.cfg["reward"]["collision_force"]
    td = env.reset()
    down = 9 * 1 + 3 * 2 + 2          # joint 1 still, joints 2 and 4 opening: the hand goes down
    forces = []
    for _ in range(700):
        td["action"] = torch.tensor(down)
        td = env.step(td)["next"]
        forces.append(env.robot.ee_force())
        if td["done"]:
            break
    assert bool(td["collision"]) and bool(td["terminated"])
    assert float(td["reward"]) == env.cfg["reward"]["collision_penalty"] == -100.0
    assert forces[-1] > threshold
    assert max(forces[:20]) < threshold / 2      # moving in free space reads far below it
    assert env.robot.ee()[2] < env.cfg["geometry"]["table"]["height"] + 0.05


def _place_base(env, xy, yaw=0.0):
    env.robot.reset(np.asarray(xy, dtype=float), yaw)
    mujoco.mj_forward(env.robot.model, env.robot.data)


def test_navigation_reward_is_eq_7():
    env = make("navigation")
    env.reset()
    env.ep.goal, env.ep.start = np.array([3.0, 0.0]), np.zeros(2)
    for xy, previous, expected, done in (([1.0, 0.0], 2.5, 0.5, False),      # G(d_t-1, d_t)
                                         ([0.5, 0.0], 2.0, -0.5, False),
                                         ([2.99, 0.0], 0.5, 20.0, True),     # within 0.02 m
                                         ([-7.5, 0.0], 10.4, -20.0, True)):  # beyond d_LA = 10 m
        _place_base(env, xy)
        env.ep.previous_distance = previous
        reward, success, terminated = env.score()
        assert reward == pytest.approx(expected, abs=1e-6)
        assert terminated == done and success == (expected == 20.0)


def test_manipulation_reward_is_eq_9():
    env = make("manipulation")
    env.reset()
    ee = env.robot.ee()
    for offset, previous, expected, done in ((0.2, 0.25, 0.05, False),
                                             (0.3, 0.25, -0.05, False),
                                             (0.005, 0.1, 100.0, True)):      # within 0.01 m
        env.ep.target = ee + np.array([0.0, offset, 0.0])
        env.ep.previous_ee_distance = env.ep.min_distance = previous
        reward, _, terminated = env.score()
        assert reward == pytest.approx(expected, abs=1e-6)
        assert terminated == done and not env.ep.collision


def test_whole_body_navigation_reward_is_eq_12_and_observations_are_in_the_base_frame():
    env = make("whole_body")
    env.reset()
    target = env.ep.target.copy()
    reward_cfg = env.cfg["reward"]
    _place_base(env, target[:2] - [2.0, 0.0])
    env.ep.previous_base_distance = 2.5
    env.ep.previous_ee_distance = env.ee_distance()
    env.score()
    assert env.ep.reward_nav == pytest.approx(0.5, abs=1e-6)
    _place_base(env, target[:2] - [reward_cfg["wander_distance"] + 0.5, 0.0])
    *_, terminated = env.score()
    assert env.ep.reward_nav == reward_cfg["wander_penalty"] and terminated
    # The chassis against the table edge: eq. (12)'s collision.
    edge = env.cfg["geometry"]["table"]["x"]
    _place_base(env, [edge - env.cfg["geometry"]["chassis_size"][0] + 0.01, 1.0])
    for _ in range(3):
        env.robot.command_base(np.array([0.5, 0.0, 0.0]))
        env.robot.command_arm(np.zeros(3))
        env.robot.step()
    _, _, terminated = env.score()
    assert env.ep.reward_nav == reward_cfg["collision_penalty"] and env.ep.collision and terminated
    # Eq. (10): target and end effector in the base frame.
    _place_base(env, [-1.0, 0.5], yaw=np.pi / 2)
    obs = env.observe()
    np.testing.assert_allclose(obs["obs_man"][-2:],
                               to_base_frame(target[:2], [-1.0, 0.5], np.pi / 2), atol=1e-6)
    np.testing.assert_allclose(to_base_frame([-1.0, 1.5], [-1.0, 0.5], np.pi / 2), [1.0, 0.0],
                               atol=1e-12)


def _joint_ik(robot, target):
    """Joints 1, 2, 4 that put the end effector on `target` (damped least squares on a copy)."""
    data = mujoco.MjData(robot.model)
    data.qpos[:] = robot.data.qpos
    q, moved = data.qpos[robot.arm_qpos].copy(), list(MOVED_JOINTS)
    for _ in range(200):
        data.qpos[robot.arm_qpos] = q
        mujoco.mj_kinematics(robot.model, data)
        mujoco.mj_comPos(robot.model, data)
        jac = np.zeros((3, robot.model.nv))
        mujoco.mj_jacSite(robot.model, data, jac, None, robot.ee_site)
        error = target - data.site_xpos[robot.ee_site]
        q[moved] += 0.5 * np.linalg.lstsq(jac[:, robot.arm_dof[moved]], error, rcond=None)[0]
        q = np.clip(q, robot.arm_low, robot.arm_high)
    return q[moved]


@pytest.mark.parametrize("task", ["manipulation", "manipulation_velocity"])
def test_a_scripted_arm_reaches_every_target_and_a_random_one_does_not(task):
    env = make(task, evaluation=True)
    reached = 0
    for _ in range(5):
        td = env.reset()
        goal = _joint_ik(env.robot, env.ep.target)
        while not td["done"]:
            error = goal - env.robot.arm_q()[list(MOVED_JOINTS)]
            digits = np.where(np.abs(error) > 0.003, np.sign(error), 0).astype(int) + 1
            td["action"] = torch.tensor(9 * digits[0] + 3 * digits[1] + digits[2])
            td = env.step(td)["next"]
        reached += bool(td["success"])
        assert not bool(td["collision"])
    assert reached == 5
    torch.manual_seed(0)
    random = make(task, evaluation=True).rollout(1000, break_when_any_done=False)
    assert not random["next", "success"].any()


def test_the_27_arm_actions_are_every_still_or_unit_move_of_joints_1_2_4():
    assert {tuple(arm_action(i)) for i in range(27)} == {(a, b, c) for a in (-1, 0, 1)
                                                        for b in (-1, 0, 1) for c in (-1, 0, 1)}


def test_whole_body_levels_command_one_half_and_hold_the_other_still():
    env = make("whole_body")
    td = env.reset()
    assert int(td["level"]) == -1          # no level yet: a flat policy's action applies
    robot = env.robot
    twist, up = torch.tensor([0.4, -0.2, 0.1]), 9 * 2 + 3 * 1 + 1   # joint 1 turning
    for level, expected_base, expected_arm in ((NAVIGATION, twist.numpy(), np.zeros(3)),
                                               (MANIPULATION, np.zeros(3), arm_action(up))):
        held = robot.arm_target.copy()
        td["level"], td["action_nav"], td["action_man"] = torch.tensor([level]), twist, \
            torch.tensor(up)
        td["action"] = torch.ones(6)       # a flat action, ignored while a level commands
        td = env.step(td)["next"]
        assert int(td["level"]) == level   # the inputs carry on to the next step
        np.testing.assert_allclose(robot.data.ctrl[robot.base_ctrl], expected_base, atol=1e-6)
        moved = robot.arm_target[list(MOVED_JOINTS)] - held[list(MOVED_JOINTS)]
        np.testing.assert_allclose(moved, expected_arm * env.cfg["geometry"]["position_step"])


def test_hierarchy_runs_options_for_n_low_steps_and_pays_the_high_level_its_share():
    cfg = compose_cfg("task=kelo/whole_body", "algo=hrl_joint", "task.max_episode_steps=50")
    env = tasks.make(cfg.task, seed=0)
    algo = algos.build(cfg.algo, env.observation_spec, env.action_spec)
    assert algo.n_low == 20 and algo.weights == (0.3, 0.7)
    td, frames = env.reset(), []
    for _ in range(65):                    # an episode of 50 steps (truncated), then 15 more
        td = algo.act(td, explore=True)
        transition, td = env.step_and_maybe_reset(td)
        frames.append(transition)
    batch = torch.stack(frames)
    decisions = batch["hrl_decision"].reshape(-1).nonzero().reshape(-1).tolist()
    assert decisions == [0, 20, 40, 50]    # every 20 steps, and afresh when the episode restarts
    option = batch["level"].reshape(-1)   # the level each step commanded
    for start, end in ((0, 20), (20, 40), (40, 50), (50, 65)):
        assert (option[start:end] == option[start]).all()
    assert (batch["next", "level"].reshape(-1) == option).all()   # and the task applied it
    # The high level's transitions: one per finished option, rewards weighted 0.3 / 0.7.
    weight = torch.where(option == 0, 0.3, 0.7)
    per_step = torch.where(option == 0, batch["next", "reward_nav"].reshape(-1),
                           batch["next", "reward_man"].reshape(-1)) * weight
    high = algo._option_transitions(batch)
    assert high.shape[0] == 3              # the option begun at step 50 is still running
    for k, (start, end) in enumerate(((0, 20), (20, 40), (40, 50))):
        assert float(high["next", "reward"][k]) == pytest.approx(float(per_step[start:end].sum()),
                                                                 abs=1e-5)
        torch.testing.assert_close(high["observation"][k], batch["obs_high"][start])
    assert high["next", "done"].reshape(-1).tolist() == [False, False, True]
    torch.testing.assert_close(high["next", "observation"][0], batch["obs_high"][20])
    assert algo._open_option is not None   # carried into the next update
    # Table VIII's per-level returns: the one episode that ended (steps 0-49), each level over
    # the steps it acted; the running episode's sums carry into the next batch.
    nav = torch.where(option == 0, batch["next", "reward_nav"].reshape(-1), 0.0)
    man = torch.where(option == 1, batch["next", "reward_man"].reshape(-1), 0.0)
    metrics = algo.update(batch)
    assert metrics["high_return"] == pytest.approx(float(per_step[:50].sum()), abs=1e-4)
    assert metrics["nav_return"] == pytest.approx(float(nav[:50].sum()), abs=1e-4)
    assert metrics["man_return"] == pytest.approx(float(man[:50].sum()), abs=1e-4)
    assert algo._episode_sums[1] == pytest.approx(float(nav[50:].sum()), abs=1e-4)
    assert all(np.isfinite(list(metrics.values())))


# smoke runs with short episodes: the pipeline, not the learning (whole-body evaluations are 2000
# steps otherwise)
SHORT = ("task.max_episode_steps=100", "task.eval_max_episode_steps=100")


def test_pretrained_hierarchy_runs_over_finished_low_level_runs(tmp_path):
    for task in ("navigation", "manipulation"):
        done = run_cli("bench.train", f"task=kelo/{task}", "algo=ppo", "budget=smoke", *SHORT,
                       "progress=false", f"hydra.run.dir={tmp_path / task}")
        assert done.returncode == 0, done.stderr[-2000:]
    run = tmp_path / "whole_body"
    result = run_cli("bench.train", "task=kelo/whole_body", "algo=hrl_pretrained", "budget=smoke",
                     *SHORT, "progress=false", f"algo.nav_run={tmp_path / 'navigation'}",
                     f"algo.man_run={tmp_path / 'manipulation'}", f"hydra.run.dir={run}")
    assert result.returncode == 0, result.stderr[-2000:]
    assert '"status": "completed"' in (run / "summary.json").read_text()
    assert (run / "trajectories.csv").exists()
    # The frozen low levels are the finished runs' policies, unchanged by the high level's training.
    trained = torch.load(run / "checkpoint" / "state.pt", weights_only=False)["algo"]
    source = torch.load(tmp_path / "navigation" / "checkpoint" / "state.pt",
                        weights_only=False)["algo"]
    for key, value in source["loss"].items():
        torch.testing.assert_close(trained["nav"]["loss"][key], value)
