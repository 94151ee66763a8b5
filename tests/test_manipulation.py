"""The manipulation suites are real tasks: they build in every obs mode, success is reachable by a
scripted or privileged controller and not by a random policy, cameras are calibrated, resets are
seeded, and an episode resumes mid-way."""
import numpy as np
import pytest
import torch
from metaworld.policies import ENV_POLICY_MAP
from torchrl.envs.utils import check_env_specs

import tasks
from bench.config import options
from tasks.render import descends
from tests.conftest import compose_cfg

# Each test in a fork of its own: the scenes and renderers a test builds are not freed by
# Python's collector and would pile up in the test process (~0.3 GB per scene).
pytestmark = pytest.mark.forked
FAMILIES = ("robosuite", "metaworld", "kitchen", "obstructed")
TASKS = [t for t in options("task") if t.split("/")[0] in FAMILIES and not t.endswith("/base")]


def make(task: str, *overrides, seed: int = 0):
    return tasks.make(compose_cfg(f"task={task}", *overrides).task, seed=seed)


def act(env, td, action) -> "TensorDict":  # noqa: F821
    td["action"] = torch.as_tensor(action, dtype=torch.float32)
    return env.step(td)["next"]


def test_every_family_has_its_tasks():
    names = {t.split("/")[1] for t in TASKS if t.startswith("robosuite/")}
    assert {"pick_place_can_bread", "pick_place_cereal_milk", "nut_assembly_round", "door"} <= names
    assert {f"kitchen/ms{n}" for n in (3, 4, 5, 7, 10)} <= set(TASKS)
    assert {"obstructed/lift", "obstructed/push", "obstructed/assembly"} <= set(TASKS)


@pytest.mark.extended
@pytest.mark.parametrize("task", TASKS)
def test_builds_in_state_and_pixel_modes_and_steps(task):
    state = make(task)
    check_env_specs(state)
    rollout = state.rollout(5)
    assert rollout["next", "observation"].dtype == torch.float32
    assert rollout["next", "stage_flags"].shape == (5, len(state.stage_names))
    pixels = make(task, "task.obs=wrist+fixed")
    check_env_specs(pixels)
    rollout = pixels.rollout(3)
    # frame stack x cameras x RGB
    assert rollout["next", "pixels"].shape == (3, 3 * 2 * 3, 84, 84)
    assert rollout["next", "pixels"].dtype == torch.uint8
    assert rollout["next", "pixels"].float().std() > 5   # an image, not a blank buffer
    assert "proprio" in rollout["next"]


def test_object_poses_join_the_policy_input_only_when_asked():
    plain = make("robosuite/pick_place_can")
    asked = make("robosuite/pick_place_can", "task.object_obs=true")
    extra = 7 * len(plain.object_names)
    width = plain.observation_spec["observation"].shape[-1]
    assert asked.observation_spec["observation"].shape[-1] == width + extra
    td = asked.reset()
    assert torch.allclose(td["observation"][-extra:], td["object_poses"].reshape(-1))


@pytest.mark.extended
@pytest.mark.parametrize("task", TASKS)
def test_a_random_policy_does_not_succeed(task):
    env = make(task)
    env.set_seed(1)
    rollout = env.rollout(10_000, break_when_any_done=True)   # one whole episode
    assert rollout.shape[0] == min(env.horizon, 10_000)
    assert not rollout["next", "success"].any()


# ------------------------------------------------------------------------ success is reachable
def _eef(env):
    scene = env.scene
    if env.cfg["name"] == "assembly":   # the held leg's tip is what has to go somewhere
        return scene.env._object_pose()[:3].copy()
    return scene.data.site_xpos[scene.env.robots[0].eef_site_id["right"]].copy()


def _drive(env, waypoints):
    """Proportional end-effector moves through (target(env) or None: hold, gripper, steps)."""
    td = env.reset()
    for target, gripper, steps in waypoints:
        hold = _eef(env)
        for _ in range(steps):
            goal = hold if target is None else np.asarray(target(env))
            action = np.zeros(env.action_spec.shape)
            # OSC: 5 cm per unit action
            action[:3] = np.clip((goal - _eef(env)) / 0.05 * 0.8, -1, 1)
            action[-1] = gripper
            td = act(env, td, action)
    return td


def _object(env):
    return env.scene.objects()[env.object_names[0]][:3]


SCRIPTS = {   # grasp with +1, open with -1
    "robosuite/lift": [(lambda e: _object(e) + [0, 0, 0.08], -1, 40),
                       (lambda e: _object(e), -1, 30),
                       (None, 1, 15), (lambda e: _object(e) + [0, 0, 0.2], 1, 30)],
    "obstructed/lift": [(lambda e: [*_eef(e)[:2], 1.05], -1, 20),
                        (lambda e: [*_object(e)[:2], 1.05], -1, 40),
                        (lambda e: [*_object(e)[:2], 0.95], -1, 30), (lambda e: _object(e), -1, 30),
                        (None, 1, 15), (lambda e: [*_object(e)[:2], 1.12], 1, 60)],
    "obstructed/push": [(lambda e: _object(e) + [-0.06, 0, 0.12], 1, 40),
                        (lambda e: _object(e) + [-0.06, 0, 0], 1, 40),
                        (lambda e: [0.06, 0, _object(e)[2]], 1, 80)],
    "obstructed/assembly": [(lambda e: [0.0, 0.05, 1.05], 1, 40),
                            (lambda e: [0.08, -0.08, 1.05], 1, 40),
                            (lambda e: [0.08, -0.08, 0.80], 1, 40)],
}


@pytest.mark.extended
@pytest.mark.parametrize("task", sorted(SCRIPTS))
def test_a_waypoint_script_succeeds(task):
    env = make(task)
    td = _drive(env, SCRIPTS[task])
    assert td["success"].item() and td["stages_done"].item() == len(env.stage_names)
    if task == "obstructed/lift":
        assert td["obstacle_contacts"].item() == 0   # success there requires never touching the bin


@pytest.mark.extended
@pytest.mark.parametrize("task", ["assembly", "disassemble", "hammer", "bin_picking",
                                  "button_press_topdown"])
def test_metaworld_expert_policy_succeeds(task):
    env = make("metaworld/base", f"task.name={task}")
    policy = ENV_POLICY_MAP[f"{task.replace('_', '-')}-v3"]()
    td, stages = env.reset(), []
    for _ in range(env.horizon):
        td = act(env, td, np.clip(policy.get_action(td["observation"].double().numpy()), -1, 1))
        stages.append(td["stages_done"].item())
        if td["success"].item():
            break
    assert td["success"].item()
    # stages complete in plan order
    assert stages[-1] == len(env.stage_names) and stages == sorted(stages)


def _place(env, obj_name: str, position) -> None:
    scene = env.scene
    joint = next(j for j in range(scene.model.njnt)
                 if scene.model.body(scene.model.jnt_bodyid[j]).name == obj_name)
    address = scene.model.jnt_qposadr[joint]
    scene.data.qpos[address:address + 7] = [*position, 1, 0, 0, 0]
    scene.data.qvel[scene.model.jnt_dofadr[joint]:scene.model.jnt_dofadr[joint] + 6] = 0


ROBOSUITE_STAGED = ["pick_place_can", "pick_place_milk", "pick_place_cereal", "pick_place_bread",
                    "pick_place_can_bread", "pick_place_cereal_milk", "nut_assembly",
                    "nut_assembly_round", "nut_assembly_square"]


@pytest.mark.extended
@pytest.mark.parametrize("task", ROBOSUITE_STAGED + ["door"])
def test_robosuite_success_configuration_flips_the_flags(task):
    """Set the state a solved task is in (each object in its bin / on its peg, the door open):
    success and every place stage flip; one object alone does not solve a two-object task."""
    env = make(f"robosuite/{task}")
    td = env.reset()
    assert not td["success"].item()
    scene, poses = env.scene, env.scene.objects()
    if task == "door":
        scene.data.qpos[scene.env.hinge_qpos_addr] = 0.5
    else:
        targets = [t for op, t in scene.plan if op == "place"]
        for i, target in enumerate(targets):
            goal = poses[f"bin_{target}" if "pick" in task else f"peg_{target}"][:3]
            _place(env, next(n for n in env.object_names if n.lower() == f"{target}_main"),
                   goal + [0, 0, 0.05 if "pick" in task else 0.0])
            if i == 0 and len(targets) > 1:   # half done is not done
                td = act(env, td, np.zeros(env.action_spec.shape))
                assert not td["success"].item()
    for _ in range(10):   # let the objects settle
        td = act(env, td, np.zeros(env.action_spec.shape))
    assert td["success"].item()
    flags = dict(zip(env.stage_names, td["stage_flags"].tolist()))
    assert all(flag for stage, flag in flags.items() if stage.startswith("place"))


@pytest.mark.extended
@pytest.mark.parametrize("task", ["microwave", "slide_cabinet", "light_switch", "top_left_burner",
                                  "kettle", "ms3", "ms4", "ms5", "ms7", "ms10"])
def test_kitchen_stages_complete_in_order_from_their_joint_goals(task):
    """Put each stage's element at its goal, one stage per step, in plan order: the stage count
    rises by one each time (upstream's reward pays each once) and the last one is success."""
    from tasks.kitchen import ELEMENTS
    env = make(f"kitchen/{task}")
    td = env.reset()
    assert td["stages_done"].item() == 0 and not td["success"].item()
    for done, stage in enumerate(env.stage_names, start=1):
        indices, goal = ELEMENTS[stage]
        env.scene.data.qpos[indices] = goal
        env.scene.data.qvel[9:] = 0
        td = act(env, td, np.zeros(7))
        assert td["stages_done"].item() == done, stage
        assert td["reward"].item() == 1.0
    # upstream terminates once all tasks are done
    assert td["success"].item() and td["done"].item()


def test_kitchen_end_effector_control_moves_the_hand_where_asked():
    env = make("kitchen/microwave")
    td = env.reset()
    start = env.scene.data.site_xpos[env.scene.ee_site].copy()
    for _ in range(10):
        td = act(env, td, [0, 0, -1, 0, 0, 0, -1])   # down at full speed
    moved = env.scene.data.site_xpos[env.scene.ee_site] - start
    assert moved[2] < -0.2 and np.abs(moved[:2]).max() < 0.03   # 10 x 3 cm down, little drift


# ------------------------------------------------------------------------------ cameras, seeds
@pytest.mark.extended
@pytest.mark.parametrize("task,camera", [("robosuite/lift", "agentview"),
                                         ("metaworld/assembly", "corner"),
                                         ("kitchen/kettle", "overview_right")])
def test_depth_intrinsics_and_pose_project_an_object_to_its_pixel(task, camera):
    """An object's world position, projected with the env's K and camera pose, lands on a pixel
    whose metric depth matches and whose segmentation is that object's body: depth, calibration,
    segmentation and image orientation agree."""
    env = make(task, "task.obs=fixed", f"task.fixed_cameras=[{camera}]", "task.depth=true",
               "task.segmentation=true", "task.image_size=128")
    td = env.reset()
    name = next(n for n in env.object_names if n in env.body_names)   # a movable body
    body = env.body_names.index(name)
    position = env.scene.data.xpos[body]
    world_to_camera = np.linalg.inv(td[f"camera_pose_{camera}"].double().numpy())
    in_camera = world_to_camera[:3, :3] @ position + world_to_camera[:3, 3]
    u, v, _ = td[f"intrinsics_{camera}"].double().numpy() @ (in_camera / in_camera[2])
    u, v = round(u), round(v)
    parts = [b for b in range(len(env.body_names)) if descends(env.scene.model, b, body)]
    window = td[f"segmentation_{camera}"][0, v - 2:v + 3, u - 2:u + 3]
    on_object = torch.isin(window, torch.tensor(parts))
    assert on_object.any(), (f"{name} not at its projected pixel ({u}, {v}): "
                             f"{window.unique().tolist()}")
    window_depth = td[f"depth_{camera}"][0, v - 2:v + 3, u - 2:u + 3]
    depth = window_depth[on_object].double().min().item()   # the front face
    # within the object's size of its origin
    assert in_camera[2] - 0.2 < depth <= in_camera[2] + 0.01


@pytest.mark.extended
@pytest.mark.parametrize("task,camera,markers", [("robosuite/lift", "agentview", False),
                                                 ("metaworld/assembly", "corner", True)])
def test_depth_and_segmentation_see_matter_while_rgb_keeps_the_markers(task, camera, markers):
    """Sites are markers: RGB draws them (Meta-World's goal markers are policy input), depth and
    segmentation do not, so every pixel nearer than the far plane belongs to a geom."""
    env = make(task, "task.obs=fixed", f"task.fixed_cameras=[{camera}]", "task.depth=true",
               "task.segmentation=true", "task.image_size=128")
    td = env.reset()
    depth, labels = td[f"depth_{camera}"][0].numpy(), td[f"segmentation_{camera}"][0].numpy()
    seen = depth < 0.99 * depth.max()
    assert seen.mean() > 0.5 and (labels[seen] >= 0).all()
    cameras = env.cameras
    drawn = cameras.rgb(camera)
    cameras._options[camera].sitegroup[:] = 0
    assert np.array_equal(drawn, cameras.rgb(camera)) != markers   # Meta-World's are in the image


def test_fast_profile_wrist_image_matches_with_the_arm_drawn():
    """`fast` skips the links behind a wrist camera; from the start pose it sees no difference."""
    env = make("robosuite/lift", "task.obs=wrist")
    cameras = env.cameras
    fast = cameras.rgb("robot0_eye_in_hand")
    cameras._options["robot0_eye_in_hand"].geomgroup[cameras.HIDDEN_GROUP] = 1
    assert np.array_equal(fast, cameras.rgb("robot0_eye_in_hand"))


@pytest.mark.extended
@pytest.mark.parametrize("task", ["robosuite/pick_place_can", "metaworld/assembly",
                                  "obstructed/push"])
def test_seeded_resets_repeat_and_seeds_differ(task):
    first, second, other = make(task, seed=4), make(task, seed=4), make(task, seed=5)
    a, b, c = (env.reset()["observation"] for env in (first, second, other))
    assert torch.equal(a, b) and not torch.equal(a, c)


@pytest.mark.parametrize("task", ["robosuite/pick_place_can_bread", "metaworld/hammer",
                                  "kitchen/ms3", "obstructed/lift"])
def test_resume_mid_episode_replays_the_same_steps(task):
    env = make(task, "task.obs=wrist", seed=2)
    generator = torch.Generator().manual_seed(0)
    actions = [torch.rand(env.action_spec.shape, generator=generator) * 2 - 1 for _ in range(12)]
    td = env.reset()
    for action in actions[:6]:
        td = act(env, td, action)
    state, carry = env.get_state(), td.clone()
    after = [act(env, td, action) for action in actions[6:]]
    resumed = make(task, "task.obs=wrist", seed=99)
    resumed.set_state(state)
    td = carry
    for action, expected in zip(actions[6:], after):
        td = act(resumed, td, action)
        assert torch.equal(td["pixels"], expected["pixels"])
        assert torch.equal(td["reward"], expected["reward"])
        assert torch.equal(td["proprio"], expected["proprio"])


def test_info_declares_each_methods_metrics_and_obs_modes():
    e2e = tasks.info(compose_cfg("task=obstructed/push").task)
    psl = tasks.info(compose_cfg("task=obstructed/push", "task.method=psl").task)
    assert e2e.metrics == ("stages_done", "obstacle_contacts")
    assert psl.metrics[:2] == e2e.metrics and "seq_failed" in psl.metrics   # PSL's after the task's
    assert "local_state" in psl.obs_modes and "local_state" not in e2e.obs_modes
