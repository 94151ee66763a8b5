"""The PSL env (task.method=psl): specs, the Sequencing hand-off, stage checks from vision, both
execution modes, failures recorded in the episode, determinism and mid-episode resume, and the
SayCan baseline solving a task end to end through it."""
import mujoco
import numpy as np
import pytest
import torch
from torchrl.envs.utils import check_env_specs

import algos
import tasks
from tests.conftest import compose_cfg, run_cli
from tests.test_psl_plan import endpoint, no_proxy  # noqa: F401  (fixtures: a fake LLM endpoint)

# Each test in a fork of its own: the scenes and renderers a test builds are not freed by
# Python's collector and would pile up in the test process (~0.3 GB per scene).
pytestmark = pytest.mark.forked
PSL = ("task.method=psl", "task.obs=local_state")


def make(task, *overrides, seed=0):
    cfg = compose_cfg(f"task={task}", *PSL, "algo=saycan", *overrides)
    env = tasks.make(cfg.task, seed=seed)
    return env, algos.build(cfg.algo, env.observation_spec, env.action_spec)


def episode(env, policy, limit=200):
    td, steps = env.reset(), []
    for _ in range(limit):
        td = env.step(policy.act(td, explore=False))["next"]
        steps.append(td.clone())   # the next act() writes its action into td
        if td["done"].item():
            break
    return torch.stack(steps)


@pytest.mark.extended
@pytest.mark.parametrize("obs", ["local_state", "wrist"])
def test_specs_hold_in_both_local_observations(obs):
    cfg = compose_cfg("task=robosuite/lift", "task.method=psl", f"task.obs={obs}")
    env = tasks.make(cfg.task, seed=0)
    check_env_specs(env)
    td = env.reset()
    key = "observation" if obs == "local_state" else "pixels"
    assert key in td and td["stage_index"].item() == 0 and td["stages_reached"].item() == 1


def test_sequencing_puts_the_hand_above_the_object_from_vision():
    env, _ = make("robosuite/lift")
    td = env.reset()
    cube = env.scene.data.body("cube_main").xpos
    hand = env.sequencer.ee_position()
    assert np.linalg.norm(hand[:2] - cube[:2]) < 0.03                       # over it, from vision
    assert 0.04 < hand[2] - cube[2] < 0.12                                  # approach_height above
    # local_state carries the estimate relative to the hand; it agrees with the truth within 3 cm
    assert np.linalg.norm(td["object_relative"].numpy() - (cube - hand)) < 0.03


@pytest.mark.extended
@pytest.mark.parametrize("task", ["robosuite/lift", "obstructed/push"])
def test_the_sequencing_views_see_only_labelled_matter_and_plan_straight_when_clear(task):
    # Sites are markers: drawn, robosuite's grip-site cylinder gave pixels with a depth and no
    # label, a phantom obstacle under the hand that blocked every straight path (4-11k checks).
    env, _ = make(task)
    env.reset()
    for view in env.sequencer.snapshot().views:
        seen = (view.depth > 0) & (view.depth < env.sequencer.perception.max_depth)
        assert (view.segmentation[seen] >= 0).all(), view.name
    assert env.last_sequencing["ok"] and env.last_sequencing["checks"] < 500


@pytest.mark.extended
def test_a_door_handle_is_reached_with_the_hand_turned_about_the_vertical():
    # "gripper down" as at home collides with the door panel beside the handle; the handle's
    # grasp_yaws (conf/psl/plans/robosuite.yaml) turn the hand until one pose clears it
    env, _ = make("robosuite/door")
    env.reset()
    assert env.last_sequencing["ok"], env.last_sequencing
    home, hand = env.sequencer.home_rotation, env.scene.data.site_xmat[env.sequencer.ee_site]
    turn = hand.reshape(3, 3) @ home.T   # world frame: a turn about the world's vertical
    assert turn[2, 2] > 0.99
    assert abs(abs(np.degrees(np.arctan2(turn[1, 0], turn[0, 0]))) - 90) < 5
    # the handle, once grasped, is carried in the grasp's orientation, and a resume keeps it
    assert np.allclose(env.sequencer.grasp_rotation @ home.T, turn, atol=0.1)
    state = env.sim_state()
    env.sequencer.grasp_rotation = None
    env.restore_sim(state)
    assert env.sequencer.grasp_rotation is not None
    # without them, no pose clears it: the Sequencing fails and the episode records it
    env, _ = make("robosuite/door")
    env.grounding["door handle"].pop("grasp_yaws")
    env.reset()
    assert not env.last_sequencing["ok"]


@pytest.mark.extended
def test_teleport_and_plan_modes_end_at_the_same_stage_region():
    ends = {}
    for mode in ("teleport", "plan"):
        env, _ = make("robosuite/lift", f"seq.mode={mode}")
        td = env.reset()
        assert env.last_sequencing["ok"], env.last_sequencing
        ends[mode] = env.sequencer.ee_position()
        assert (td["seq_steps"].item() > 0) == (mode == "plan")
    assert np.linalg.norm(ends["teleport"] - ends["plan"]) < 0.02


def test_saycan_solves_lift_through_the_psl_env_and_the_stage_check_fires():
    # as psl_tab_c2 and psl_saycan_all run it
    env, saycan = make("robosuite/lift", "plan.prompt=skills", "psl.stage_horizon=50")
    steps = episode(env, saycan)
    last = steps[-1]
    # the plan done ends the episode as a truncation: the learner bootstraps (tasks/psl/env.py)
    assert last["success"].item() and last["truncated"].item() and not last["terminated"].item()
    assert last["stages_completed"].item() == 1 and last["seq_failed"].item() == 0
    assert last["learner_steps"].item() == len(steps) <= 50
    assert last["stage_1_done"].item() == 1   # robosuite Lift: a one-stage plan


@pytest.mark.extended
def test_without_rotation_the_learner_moves_the_hand_and_never_turns_it():
    turning, _ = make("robosuite/lift")
    env, saycan = make("robosuite/lift", "psl.rotation=false", "plan.prompt=skills",
                       "psl.stage_horizon=50")
    check_env_specs(env)
    assert turning.action_spec.shape[-1] == 7 and env.action_spec.shape[-1] == 4
    assert len(env.ee_scale) == 3
    env.reset()
    before = env.scene.data.site_xmat[env.sequencer.ee_site].reshape(3, 3).copy()
    start = env.sequencer.ee_position()
    env.advance(np.array([0.0, 0.0, 1.0, -1.0]))   # up, gripper open
    for _ in range(4):
        env.advance(np.array([0.0, 0.0, 1.0, -1.0]))
    after = env.scene.data.site_xmat[env.sequencer.ee_site].reshape(3, 3)
    assert env.sequencer.ee_position()[2] - start[2] > 0.02          # the hand rose ...
    turned = np.degrees(np.arccos(np.clip((np.trace(before.T @ after) - 1) / 2, -1, 1)))
    assert turned < 2.0                                              # ... and kept its orientation
    # the scripted skills lift the cube with position actions alone
    assert episode(env, saycan)[-1]["success"].item()


@pytest.mark.extended
def test_the_far_bin_is_placed_into_from_a_point_moved_toward_the_robot():
    # bin 1's centre is 0.86 m from the Panda's base: no IK solution holds the hand down over it.
    # Its reach_in (conf/psl/plans/robosuite.yaml) places the can 9 cm nearer, inside the bin.
    env, saycan = make("robosuite/pick_place_can", "plan.prompt=skills", "psl.stage_horizon=50")
    last = episode(env, saycan)[-1]
    assert last["success"].item() and last["seq_failed"].item() == 0
    assert last["stages_completed"].item() == 2
    env.grounding["bin 1"].pop("reach_in")
    last = episode(env, saycan)[-1]
    assert last["stage_1_done"].item() == 1 and last["seq_failed"].item() == 1
    assert env.last_sequencing["reason"] == "no collision-free IK solution"
    assert not last["success"].item()


@pytest.mark.extended
def test_control_steps_repeat_a_learner_action_and_the_stage_counts_learner_actions():
    moved = {}
    for steps in (1, 2):
        env, _ = make("metaworld/assembly", f"psl.control_steps={steps}", "psl.stage_horizon=6")
        td = env.reset()
        start = env.sequencer.ee_position()
        up = torch.tensor([0.0, 0.0, 1.0, -1.0])
        for _ in range(3):
            td = env.step(td.set("action", up))["next"]
        moved[steps] = env.sequencer.ee_position()[2] - start[2]
        assert td["stage_steps"].item() == 3 and td["learner_steps"].item() == 3
        for _ in range(3):
            td = env.step(td.set("action", up))["next"]
        assert td["truncated"].item() and td["learner_steps"].item() == 6   # 6 learner actions
        env.reset()
        calls = []

        def step_paying_one(action, calls=calls, scene_step=env.scene.step):
            calls.append(scene_step(action))
            return 1.0

        env.scene.step = step_paying_one
        reward = env.step(td.set("action", up))["next", "reward"].item()
        assert len(calls) == steps and reward == steps   # each control step's reward, summed
    assert moved[2] > 1.6 * moved[1]   # twice the control steps: further (the mocap lags)


@pytest.mark.extended
def test_saycan_solves_two_stage_assembly_carrying_the_wrench_by_its_handle():
    """Meta-World's wrench hangs from its parent's free joint: a teleport must carry it. It is
    grasped by its handle (grasp_part) and placed as a whole, ring over the peg; both stages'
    checks fire and the task's own success holds."""
    env, saycan = make("metaworld/assembly", "psl.stage_horizon=50")
    assert env.sequencer.aim(env.plan[0]).endswith("(grasp)")
    steps = episode(env, saycan)
    last = steps[-1]
    assert last["stage_1_done"].item() == 1 and last["stage_2_done"].item() == 1
    assert last["success"].item() and last["seq_failed"].item() == 0


def test_a_place_target_may_hold_to_its_own_height():
    """Meta-World's blue bin: the cube placed is the cube at rest within 1 cm (z) of the bin's
    estimated centre; psl.place_height's 4 cm would end the episode while it is still carried."""
    env, _ = make("metaworld/bin_picking")
    place = env.plan[1]
    assert place.operator == "place" and env.grounding[place.object]["place_height"] == 0.01
    held = env.plan[0].object

    class Seen:   # estimated positions only: the place check reads nothing else
        def __init__(self, height):
            self.at = {place.object: np.array([0.1, 0.7, 0.035]),
                       held: np.array([0.1, 0.7, 0.035 + height])}

        def position(self, label):
            return self.at.get(label)
    assert env.monitor.holds(place, {}, Seen(0.005), held, gripper=1.0)
    assert not env.monitor.holds(place, {}, Seen(0.02), held, gripper=1.0)
    assert env.cfg["psl"]["place_height"] > 0.02   # the default would have held at 2 cm


def test_a_push_along_a_slide_ends_at_the_suites_own_distance():
    # MW-Hammer's nail slides into its block: the mean of its points moves less than the nail
    # (5 cm of it at ~7 cm of travel, where the stage used to end the episode); Meta-World's
    # success is 9 cm, and the stage check follows the nail's rear face to it
    env, _ = make("metaworld/hammer")
    env.reset()
    stage, scene = env.plan[1], env.scene
    assert stage.operator == "push"
    start = env.monitor.begin(stage, env.sequencer.snapshot())
    nail = scene.model.joint("NailSlideJoint").qposadr[0]

    def pushed(travel):
        scene.data.qpos[nail] = travel
        mujoco.mj_forward(scene.model, scene.data)
        return env.monitor.holds(stage, start, env.sequencer.snapshot(), "red hammer", 1.0)

    assert not pushed(0.0) and not pushed(0.08)
    assert pushed(0.095)


def _metaworld_wrench_off_its_peg(scene) -> bool:
    # Meta-World disassemble's own success test (upstream: obs[6] > _target_pos[2]), read
    # without a step: the scene's flags come from the last step's info
    return bool(scene.sawyer._get_obs()[6] > scene.sawyer._target_pos[2])


@pytest.mark.extended
@pytest.mark.parametrize("task, joint, axis, sign", [
    ("kitchen/microwave", "microwave", 0, -1), ("kitchen/light_switch", "light_switch", 0, -1),
    ("kitchen/kettle", "kettle", 1, 1), ("kitchen/top_left_burner", "knob_Joint_4", 0, -1),
    ("obstructed/lift", "can_joint0", 2, 1), ("metaworld/disassemble", 0, 2, 1),
    ("robosuite/lift", "cube_joint0", 2, 1)])
def test_a_single_stage_ends_only_once_its_suites_success_holds(task, joint, axis, sign):
    """Move the stage's part (a hinge, or a free body along one axis) a step at a time: where
    the check from vision first holds, the suite's own success holds too. With psl.turn_angle,
    psl.push_distance and psl.lift as the defaults, the check held first (at 0.3 rad, 5 cm,
    2 cm) and ended the episode as a failure. The burner knob turns by its bar's principal
    axis: the angle of its points' mean never held."""
    env, _ = make(task)
    env.reset()
    stage, scene = env.plan[-1], env.scene
    env.monitor._caged = lambda points: True   # a grasp check's other half: the hand holds it
    start = env.monitor.begin(stage, env.sequencer.snapshot())
    free = [j for j in range(scene.model.njnt) if scene.model.jnt_type[j] == 0]
    joint_id = free[joint] if isinstance(joint, int) else scene.model.joint(joint).id
    address = scene.model.jnt_qposadr[joint_id] + axis
    rest = scene.data.qpos[address]
    suite_success = (_metaworld_wrench_off_its_peg if task.startswith("metaworld")
                     else lambda scene: scene.stage_flags()[-1])
    for travel in np.arange(0.01, 1.0, 0.01):
        scene.data.qpos[address] = rest + sign * travel
        mujoco.mj_forward(scene.model, scene.data)
        if env.monitor.holds(stage, start, env.sequencer.snapshot(), None, gripper=1.0):
            break
    else:
        pytest.fail("the stage check never held")
    assert suite_success(scene), f"the check held at {travel:.2f} before the suite's success"


@pytest.mark.extended
def test_a_push_counts_only_forward_where_the_plan_data_says_which_way():
    """The kettle's goal lies ahead of it (+y): pushed 0.2 m sideways it is no nearer, and the
    check must not end the stage there (it did, as any 16 cm in xy)."""
    env, _ = make("kitchen/kettle")
    env.reset()
    stage, scene = env.plan[-1], env.scene
    start = env.monitor.begin(stage, env.sequencer.snapshot())
    address = scene.model.jnt_qposadr[scene.model.joint("kettle").id]
    rest = scene.data.qpos[address:address + 2].copy()
    for offset, expected in (((0.2, 0.0), False), ((-0.2, 0.0), False), ((0.0, 0.25), True)):
        scene.data.qpos[address:address + 2] = rest + offset
        mujoco.mj_forward(scene.model, scene.data)
        held = env.monitor.holds(stage, start, env.sequencer.snapshot(), None, gripper=1.0)
        assert held is expected and scene.stage_flags()[-1] is expected, offset


@pytest.mark.extended
def test_the_table_leg_is_placed_in_the_empty_hole_only_once_it_is_in():
    """OS-Assembly: the hole is seen by its floor. Lower the held leg's tip down the hole's axis
    a few mm at a time: where the place check first holds, the suite's success holds too (the
    tip 2 cm below the plate's top); with the tip still over the plate, it does not."""
    from tasks.psl.planning import solve_ik
    env, _ = make("obstructed/assembly")
    env.reset()
    assert env.last_sequencing["ok"], env.last_sequencing["reason"]   # over the hole, past the wall
    stage, scene, seq = env.plan[-1], env.scene, env.sequencer
    model, data = scene.model, scene.data
    start = env.monitor.begin(stage, seq.snapshot())
    hole, tip = model.site("hole").id, model.site("leg_tip").id
    rotation = data.site_xmat[model.site(scene.ee_site).id].reshape(3, 3).copy()
    hang = data.site_xpos[tip] - seq.ee_position()
    for depth in np.arange(0.10, 0.0, -0.005):   # the tip's height over the hole's floor
        seq.kinematics.sync(data)
        q = solve_ik(seq.kinematics, data.site_xpos[hole] + [0.0, 0.0, depth] - hang, rotation,
                     q_start=seq.arm_q())
        assert q is not None, depth
        scene.teleport(q)
        if env.monitor.holds(stage, start, seq.snapshot(), "table leg", gripper=1.0):
            break
    else:
        pytest.fail("the place check never held")
    assert depth < 0.04 - 0.02 and scene.stage_flags()[-1], f"held with the tip {depth:.3f} up"


def test_a_teleport_carries_a_body_by_its_ancestors_free_joint():
    from tasks.manipulation import _frame, free_root
    env, _ = make("metaworld/assembly")
    env.reset()
    scene = env.scene
    model, data = scene.model, scene.data
    wrench, root = model.body("asmbly_peg").id, model.body("RoundNut").id
    assert free_root(model, wrench) == root
    assert free_root(model, model.body("peg").id) is None   # welded to the world

    def relative():
        site = model.site(scene.ee_site).id
        hand = _frame(data.site_xpos[site], data.site_xmat[site])
        return np.linalg.inv(hand) @ _frame(data.xpos[wrench], data.xmat[wrench])
    before, q = relative(), env.sequencer.arm_q()
    start = data.xpos[wrench].copy()
    scene.teleport(q + 0.2, carried=("asmbly_peg",))
    assert np.linalg.norm(data.xpos[wrench] - start) > 0.05   # it moved with the hand
    np.testing.assert_allclose(relative(), before, atol=1e-6)


def test_a_start_past_a_soft_joint_stop_is_planned_from_inside_the_limits(monkeypatch):
    """A learned grasp leaves Meta-World's Sawyer a few mrad past a soft stop. The planner starts
    at the nearest joints inside the limits, so it is there that the points the arm touches are
    dropped: dropped where it stood past the stop, they made the planner's start collide."""
    from tasks.psl import sequencing
    env, _ = make("metaworld/assembly")
    env.reset()
    seq = env.sequencer
    kin, model, data = seq.kinematics, env.scene.model, env.scene.data
    data.qpos[kin.qpos_adr[1]] = kin.upper[1] + 0.05
    mujoco.mj_forward(model, data)
    inside = kin.inside(seq.arm_q())
    assert not np.array_equal(inside, seq.arm_q())
    kin.sync(data)
    # matter touching the arm where the planner starts, and only there (as the wrench's handle
    # and the table under the fingers are after a grasp)
    touched = kin.spheres(inside)[0]
    scene_points = seq.perception.scene_points
    monkeypatch.setattr(seq.perception, "scene_points", lambda views, exclude=(): np.vstack(
        [scene_points(views, exclude=exclude), touched]))
    starts, plan_path = [], sequencing.plan_path

    def spy(kin, valid, q_start, q_goal, **kwargs):
        starts.append((np.array(q_start), valid(q_start)))
        return plan_path(kin, valid, q_start, q_goal, **kwargs)
    monkeypatch.setattr(sequencing, "plan_path", spy)
    out = seq.go_to(env.plan[0], held=None, rng=np.random.default_rng(0))
    (start, start_valid), = starts
    np.testing.assert_array_equal(start, inside)
    assert start_valid and out["ok"], out["reason"]


def test_a_sequencing_failure_ends_the_episode_and_is_recorded():
    # no target pose to try: no IK solution
    env, saycan = make("robosuite/lift", "seq.back_off=[]")
    td = env.reset()
    assert not td["done"].item()
    assert "IK" in env.last_sequencing["reason"]
    td = env.step(saycan.act(td, explore=False))["next"]
    assert td["done"].item() and td["truncated"].item() and not td["terminated"].item()
    assert td["seq_failed"].item() == 1 and td["stages_reached"].item() == 0


def test_a_stage_out_of_steps_ends_the_episode_and_is_recorded():
    env, _ = make("metaworld/assembly")
    td, horizon = env.reset(), env.stage_horizon
    still = torch.zeros(env.action_spec.shape)   # the hand never closes on the handle
    for step in range(1, horizon + 1):
        td = env.step(td.set("action", still))["next"]
        assert td["done"].item() == (step == horizon)
    assert td["truncated"].item() and not td["terminated"].item()
    assert td["learner_steps"].item() == horizon and td["stages_reached"].item() == 1
    assert td["stages_completed"].item() == 0 and td["seq_failed"].item() == 0
    assert td["stage_1_done"].item() == 0 and td["stage_2_done"].item() == 0


@pytest.mark.parametrize("end_at_last_stage", [True, False])
def test_the_last_stage_ends_the_episode_or_runs_to_its_horizon(end_at_last_stage):
    # false: the official code's fixed-length episode, the learner acting on past the last stage
    env, _ = make("robosuite/lift", f"psl.end_at_last_stage={str(end_at_last_stage).lower()}")
    env.monitor.holds = lambda *args: True   # the grasp's check holds at the first action
    td, still = env.reset(), torch.zeros(env.action_spec.shape)
    last = 1 if end_at_last_stage else env.stage_horizon
    for step in range(1, last + 1):
        td = env.step(td.set("action", still))["next"]
        assert td["done"].item() == (step == last)
        assert td["stages_completed"].item() == 1 and td["stage_1_done"].item() == 1
    assert td["truncated"].item() and not td["terminated"].item()
    assert td["learner_steps"].item() == last


def test_the_last_stage_may_end_the_episode_only_with_the_tasks_own_success():
    # psl.last_stage_until_success: the last check held, the episode goes on until the task's
    # success (robosuite's bins count an object once the hand has left it), or the horizon
    env, _ = make("robosuite/lift", "psl.last_stage_until_success=true")
    env.monitor.holds = lambda *args: True   # the grasp's check holds at the first action
    td, still = env.reset(), torch.zeros(env.action_spec.shape)
    step, solved_at = 0, 4
    env.scene.success = lambda: step >= solved_at
    for step in range(1, solved_at + 1):
        td = env.step(td.set("action", still))["next"]
        assert td["done"].item() == (step == solved_at)
        assert td["stages_completed"].item() == 1 and td["success"].item() == (step == solved_at)
    assert td["truncated"].item() and td["learner_steps"].item() == solved_at
    env.scene.success = lambda: False        # never solved: the stage's horizon ends it
    td = env.reset()
    for step in range(1, env.stage_horizon + 1):
        td = env.step(td.set("action", still))["next"]
        assert td["done"].item() == (step == env.stage_horizon)


@pytest.mark.extended
def test_a_planning_failure_never_crashes_a_run(tmp_path):
    run = tmp_path / "run"
    result = run_cli("bench.train", "task=robosuite/lift", *PSL, "algo=saycan", "seq.back_off=[]",
                     "budget=smoke", "budget.eval_episodes=1", "progress=false",
                     f"hydra.run.dir={run}")
    assert result.returncode == 0, result.stderr
    row = (run / "eval.csv").read_text().splitlines()
    values = dict(zip(row[0].split(","), row[-1].split(",")))
    assert float(values["seq_failed"]) == 1.0 and float(values["success_rate"]) == 0.0
    assert float(values["stage_1_done"]) == 0.0   # per-stage success, one column per stage


@pytest.mark.slow
def test_same_seed_same_episode_and_resume_mid_episode_replays():
    env, saycan = make("robosuite/lift")
    first = episode(env, saycan)
    again, saycan2 = make("robosuite/lift")
    assert torch.equal(first["observation"], episode(again, saycan2)["observation"])
    # Resume: save after 5 learner steps, run on; restore into a fresh env: the same steps follow.
    env, saycan = make("robosuite/lift")
    td = env.reset()
    for _ in range(5):
        td = env.step(saycan.act(td, explore=False))["next"]
    state, phase = env.get_state(), dict(saycan.phase)
    rest = [env.step(saycan.act(td, explore=False))["next"]]
    fresh, scripted = make("robosuite/lift")
    fresh.set_state(state)
    # the orientation IK keeps is the saved env's first reset's, not unset
    assert np.array_equal(fresh.sequencer.home_rotation, env.sequencer.home_rotation)
    scripted.phase = phase
    replay = fresh.step(scripted.act(td, explore=False))["next"]
    assert torch.equal(rest[0]["observation"], replay["observation"])


def test_corrupt_plan_is_used_and_recorded():
    cfg = compose_cfg("task=metaworld/hammer", *PSL, "plan.corrupt=swap")
    env = tasks.make(cfg.task, seed=0)
    # §G: grasp the hammer, push the nail
    assert [s.operator for s in env.plan] == ["push", "grasp"]
    # the run's config.yaml holds it (the record's resolved config)
    assert cfg.plan.corrupt == "swap"


def test_an_llm_plan_naming_only_absent_objects_is_one_line_exit_2(
        endpoint, tmp_path, monkeypatch):  # noqa: F811
    server, _ = endpoint
    server.reply_text[0] = '[("purple elephant", "grasp")]'
    url = f"http://127.0.0.1:{server.server_address[1]}/v1"
    result = run_cli("bench.train", "task=robosuite/lift", *PSL, "plan.source=llm",
                     f"plan.llm.url={url}", "plan.llm.api_key_env=TEST_PLAN_KEY",
                     f"plan.llm.cache_dir={tmp_path / 'plans'}",
                     f"hydra.run.dir={tmp_path / 'run'}")
    assert result.returncode == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and "purple elephant" in lines[0] and "Traceback" not in result.stderr
    assert not (tmp_path / "run").exists()


def test_a_part_of_a_body_is_its_geoms_near_the_part_site():
    """The microwave's handle is geoms of the door's body: `part` keeps the ones around its site."""
    from tasks.psl.plans import load
    from tasks.psl.sequencing import object_geoms
    env = tasks.make(compose_cfg("task=kitchen/microwave").task, seed=0)
    model = env.scene.model
    handle = load("kitchen")["tasks"]["microwave"]["objects"]["microwave door handle"]
    door = object_geoms(model, {"bodies": handle["bodies"]})
    part = object_geoms(model, handle)
    assert set(part) < set(door) and part
    site = env.scene.data.site_xpos[model.site(handle["part"]["site"]).id]
    assert all(np.linalg.norm(env.scene.data.geom_xpos[g] - site) < 0.15 for g in part)


@pytest.mark.extended
@pytest.mark.slow
def test_chaining_pretrained_policies_and_refusing_one_that_sees_other_inputs(tmp_path):
    """Table C.1's runner: PSL policies of finished runs act in the stages of a longer plan, and a
    policy trained on other inputs (or not under PSL, or too few of them) is one line, exit 2."""
    def train(name, *overrides):
        return run_cli("bench.train", "budget=smoke", "progress=false",
                       f"hydra.run.dir={tmp_path / name}", *overrides)
    short = ["budget.total_steps=20", "budget.eval_every=20"]   # finished runs are all it needs
    assert train("kettle", "task=kitchen/kettle", *PSL, "algo=sac", *short).returncode == 0
    assert train("pixels", "task=kitchen/kettle", "task.method=psl", "task.obs=wrist",
                 "task.image_size=32", "algo=drqv2", *short).returncode == 0
    assert train("e2e", "task=kitchen/kettle", "task.horizon=20", "budget.total_steps=20",
                 "algo=sac").returncode == 0
    kettle = tmp_path / "kettle"
    chained = train("chain", "task=kitchen/ms3", *PSL, "algo=psl_chain",
                    f"algo.stages=[{kettle},{kettle},{kettle}]", "budget.eval_episodes=2")
    assert chained.returncode == 0, chained.stderr[-2000:]
    rows = (tmp_path / "chain" / "eval.csv").read_text().splitlines()
    assert len(rows) == 2 and "stage_3_done" in rows[0]   # one evaluation, three stages

    for stages, says in ((f"[{tmp_path / 'pixels'},{kettle},{kettle}]", "was trained on inputs"),
                         (f"[{tmp_path / 'e2e'},{kettle},{kettle}]", "is not a PSL run"),
                         (f"[{kettle}]", "one finished PSL run per stage")):
        refused = train("refused", "task=kitchen/ms3", *PSL, "algo=psl_chain",
                        f"algo.stages={stages}")
        assert refused.returncode == 2 and says in refused.stderr, refused.stderr[-2000:]
        assert len(refused.stderr.strip().splitlines()) == 1, refused.stderr
        assert not (tmp_path / "refused").exists()
