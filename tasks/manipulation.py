"""What the manipulation suites share (robosuite, Meta-World, Kitchen, the Obstructed suite): a
`Scene` (the little each suite module implements) as a task (`SceneTask`, on `tasks.base.Task`),
and the suites' one `info`.

Observations (`task.obs`):
- `state`: the suite's own state vector as `observation` (what SAC reads);
- `wrist`, `fixed`, `wrist+fixed`: `pixels`, uint8 RGB stacked on channels (wrist first), frames
  stacked by `task.frame_stack` (what DrQ-v2 reads), and `proprio`, the robot's own state.
With `task.depth` / `task.segmentation`, every fixed camera of the task (`task.fixed_cameras`, the
calibrated views PSL projects into a point cloud) also gives `depth_<camera>` (metres),
`segmentation_<camera>` (body ids: `env.body_names`), `intrinsics_<camera>` and
`camera_pose_<camera>` (see `tasks.render.Cameras`).

Every step carries `success` (latched: the task was solved at some step of the episode, as
robomimic and Meta-World count it), `stage_flags` (each plan stage's condition now, in the
order of the PSL appendix's plans, §G), `stages_done` (stages completed in plan order, latched)
and `object_poses` (position + wxyz quaternion of each of `env.object_names`: movable objects
and targets, for stage checks; part of the policy's vector input only with `task.object_obs`).
"""
from __future__ import annotations

import copy
import functools

import mujoco
import numpy as np
import torch
from torchrl.data import Bounded

from tasks import TaskConfigError, plain, render
from tasks.base import (
    Stacked,
    Task,
    TaskInfo,
    box,
    default_info,
    flag,
    integer,
    mujoco_state,
    set_mujoco_state,
    vector,
)

OBS_MODES = ("state", "wrist", "fixed", "wrist+fixed", "local_state")   # local_state: PSL only
METHODS = ("e2e", "psl")


def built_once(build):
    """`build(...)`'s MuJoCo model, built once per process for each arguments and copied for each
    caller (the rest of what it returns too). A run builds its scene three times (the config
    check, the training env, the evaluation env) and a sweep under one launcher many more, and
    the suites' compile is 0.6-2 s a build (robosuite, the Obstructed suite, Kitchen's MJCF,
    Meta-World's goal set) against ~1 ms for a copy. Each caller gets its own copy: tasks edit
    their models (render profiles, target markers) and robosuite its own."""
    cached = functools.lru_cache(maxsize=32)(build)

    @functools.wraps(build)
    def copied(*args, **kwargs):
        return copy.deepcopy(cached(*args, **kwargs))
    return copied


@built_once
def compile_xml(xml: str) -> mujoco.MjModel:
    return mujoco.MjModel.from_xml_string(xml)


class Scene:
    """One task of a suite: its simulator, stepped in control steps. Subclasses set the fields in
    `__init__` and implement the methods; `model`/`data` are the MuJoCo structures rendered."""

    model: mujoco.MjModel
    data: mujoco.MjData
    action_low: np.ndarray
    action_high: np.ndarray
    stage_names: tuple[str, ...]          # "<operator> <object>", in plan order
    cameras: tuple[str, ...]              # every camera the task offers, wrist camera first
    wrist_camera: str
    metric_names: tuple[str, ...] = ()    # per-episode task metrics beside success (e.g. contacts)

    def reset(self, seed: int) -> None:
        raise NotImplementedError

    def step(self, action: np.ndarray) -> float:
        """Apply one control step; returns its reward."""
        raise NotImplementedError

    def state(self) -> np.ndarray:
        raise NotImplementedError

    def proprio(self) -> np.ndarray:
        raise NotImplementedError

    def stage_flags(self) -> list[bool]:
        raise NotImplementedError

    def success(self) -> bool:
        raise NotImplementedError

    def objects(self) -> dict[str, np.ndarray]:
        """Privileged poses (7,) of the task's objects and targets."""
        raise NotImplementedError

    def metrics(self) -> dict[str, float]:
        return {}

    # Resume: the physics plus whatever the suite keeps outside it (its random stream, step count).
    def extra_state(self) -> dict:
        return {}

    def set_extra_state(self, state: dict) -> None:
        pass

    # The robot, for PSL's Sequencing module (tasks/psl): the arm joints the motion planner moves,
    # the end-effector site its IK targets, and how the suite's own controller is commanded.
    arm_joints: tuple[str, ...] = ()
    ee_site: str = ""

    def arm_action(self, position_error: np.ndarray, rotation_error: np.ndarray,
                   gripper: float) -> np.ndarray:
        """The action that moves the end effector by `position_error` (m, world) and
        `rotation_error` (axis-angle, rad, world) as far as one step allows, gripper -1 open /
        +1 closed."""
        raise NotImplementedError

    def controller_lead(self) -> np.ndarray:
        """Where the suite's controller is already taking the end effector, relative to it (m,
        world): the mocap or target that a hand trails; zero for a controller that starts from
        the current pose each step (robosuite's OSC)."""
        return np.zeros(3)

    def teleport(self, q: np.ndarray, carried: tuple[str, ...] = ()) -> None:
        """Set the arm to joints `q` (PSL's fast Sequencing mode); the bodies in `carried` (a
        grasped object) keep their pose relative to the hand, each moved by the free joint it
        hangs from: its own, or an ancestor's (Meta-World's wrench, hammer and cube are geoms of
        a child of the body that has the joint)."""
        model, data = self.model, self.data
        site = model.site(self.ee_site).id
        hand = _frame(data.site_xpos[site], data.site_xmat[site])
        held = {}
        for name in carried:
            body = free_root(model, model.body(name).id)
            if body is not None:
                held[body] = np.linalg.inv(hand) @ _frame(data.xpos[body], data.xmat[body])
        for name, value in zip(self.arm_joints, q):
            joint = model.joint(name)
            data.qpos[joint.qposadr[0]] = value
            data.qvel[joint.dofadr[0]] = 0.0
        mujoco.mj_kinematics(model, data)
        hand = _frame(data.site_xpos[site], data.site_xmat[site])
        for body, relative in held.items():
            pose = hand @ relative
            joint = model.body_jntadr[body]
            address, dof = model.jnt_qposadr[joint], model.jnt_dofadr[joint]
            quaternion = np.empty(4)
            mujoco.mju_mat2Quat(quaternion, pose[:3, :3].reshape(-1))
            data.qpos[address:address + 7] = np.concatenate([pose[:3, 3], quaternion])
            data.qvel[dof:dof + 6] = 0.0
        mujoco.mj_forward(model, data)
        self.after_teleport()

    def after_teleport(self) -> None:
        """Bring the suite's controller to the new arm pose (its targets, mocap, ...)."""

    # The task that holds the scene copies what these return and give (tasks.base.Task).
    def get_state(self) -> dict:
        return {"physics": mujoco_state(self.model, self.data), "extra": self.extra_state()}

    def set_state(self, state: dict) -> None:
        set_mujoco_state(self.model, self.data, state["physics"])
        self.set_extra_state(state["extra"])


def free_root(model: mujoco.MjModel, body: int) -> int | None:
    """The body whose free joint moves `body` (itself or its nearest ancestor with a joint);
    None where that joint is not free or there is none (welded to the world)."""
    while body > 0 and not model.body_jntnum[body]:
        body = model.body_parentid[body]
    if body > 0 and model.jnt_type[model.body_jntadr[body]] == mujoco.mjtJoint.mjJNT_FREE:
        return body
    return None


def _frame(position, rotation) -> np.ndarray:
    frame = np.eye(4)
    frame[:3, :3], frame[:3, 3] = np.asarray(rotation).reshape(3, 3), position
    return frame


def clip_unit(values) -> np.ndarray:
    return np.clip(values, -1.0, 1.0)


def free_body_poses(model: mujoco.MjModel, data: mujoco.MjData) -> dict[str, np.ndarray]:
    """Pose of every body on a free joint: the movable objects of a scene."""
    bodies = {model.jnt_bodyid[j] for j in range(model.njnt)
              if model.jnt_type[j] == mujoco.mjtJoint.mjJNT_FREE}
    return {model.body(b).name: np.concatenate([data.xpos[b], data.xquat[b]])
            for b in sorted(bodies)}


def pose(position, quaternion=(1.0, 0.0, 0.0, 0.0)) -> np.ndarray:
    return np.concatenate([np.asarray(position, dtype=float), np.asarray(quaternion, dtype=float)])


def policy_cameras(cfg: dict) -> list[str]:
    """The cameras whose RGB the policy sees, wrist first (none for `state` and `local_state`)."""
    mode = cfg["obs"]
    return ([cfg["wrist_camera"]] * ("wrist" in mode)
            + [cfg["fixed_cameras"][0]] * ("fixed" in mode))


def check_task(cfg, family: str, suite: str, names, cameras) -> None:
    """The task exists in its suite (`names`), the obs mode's cameras exist, and depth and
    segmentation are asked of cameras that have them."""
    cfg = plain(cfg)
    if cfg["name"] not in names:
        raise TaskConfigError(f"unknown {suite} task {cfg['name']!r}; valid: {', '.join(names)}")
    name = f"{family}/{cfg['name']}"
    if cfg["render"] not in render.PROFILES:
        raise TaskConfigError(f"unknown render profile {cfg['render']!r}; "
                              f"valid: {', '.join(render.PROFILES)}")
    for camera in [cfg["wrist_camera"], *cfg["fixed_cameras"]]:
        if camera not in cameras:
            raise TaskConfigError(f"task {name} has no camera {camera!r}; "
                                  f"valid: {', '.join(cameras)}")
    if not cfg["fixed_cameras"]:
        raise TaskConfigError(f"task {name}: task.fixed_cameras is empty; "
                              f"valid: a list of {', '.join(cameras[1:])}")
    if cfg["wrist_camera"] in cfg["fixed_cameras"]:
        raise TaskConfigError(f"task {name}: {cfg['wrist_camera']!r} is the wrist camera, which "
                              f"moves and gives no depth/segmentation; valid fixed cameras: "
                              f"{', '.join(cameras[1:])}")
    method = cfg.get("method", "e2e")
    if method not in METHODS:
        raise TaskConfigError(f"unknown task.method {method!r}; valid: {', '.join(METHODS)}")
    if cfg["obs"] == "local_state" and method != "psl":
        raise TaskConfigError(f"task {name}: task.obs=local_state is PSL's local observation; "
                              f"valid with task.method=e2e: state, wrist, fixed, wrist+fixed")
    if method == "psl":
        from tasks.psl.env import check as check_psl
        check_psl(cfg)
    if (cfg.get("depth") or cfg.get("segmentation")) and cfg["obs"] == "state":
        raise TaskConfigError(f"task {name}: depth and segmentation come with pixels; valid with "
                              f"them: task.obs=wrist|fixed|wrist+fixed")


def info(cfg: dict) -> TaskInfo:
    """Every suite's `info`: its config's metrics, PSL's episode metrics and per-stage success
    after them under `task.method=psl`, and the obs modes the method builds."""
    psl = cfg.get("method", "e2e") == "psl"
    metrics = tuple(cfg.get("metrics") or ())
    if psl:
        from tasks.psl.env import make_plan, stage_metrics
        metrics += tuple(cfg["psl"]["metrics"]) + stage_metrics(len(make_plan(cfg)))
    modes = OBS_MODES if psl else tuple(mode for mode in OBS_MODES if mode != "local_state")
    return default_info(cfg, modes, metrics=metrics)


class SceneTask(Task):
    """A `Scene` as a task: what each step reports (stage bookkeeping, object poses, the policy's
    vector or pixels, the calibrated cameras), the action bounds and the control step; the base
    keeps the clock, the horizon, action repeat and resume."""

    def __init__(self, scene: Scene, cfg: dict, seed: int = 0, action_repeat: int | None = None):
        self.scene = scene
        self.terminate_on_success = bool(cfg["terminate_on_success"])
        self.object_obs = bool(cfg.get("object_obs"))
        self.pixel_cameras = policy_cameras(cfg)
        calibrated = cfg.get("depth") or cfg.get("segmentation")
        self.calibrated = list(cfg["fixed_cameras"]) if calibrated else []
        self.cameras = None
        if self.pixel_cameras or self.calibrated:
            self.cameras = render.Cameras(scene.model, scene.data,
                                          sorted({*self.pixel_cameras, *self.calibrated}),
                                          int(cfg["image_size"]), cfg["render"],
                                          depth=bool(cfg.get("depth")),
                                          segmentation=bool(cfg.get("segmentation")))
        self.body_names = [scene.model.body(b).name for b in range(scene.model.nbody)]
        scene.reset(0)   # what the outputs' sizes come from: the objects, the state vector
        self.object_names = list(scene.objects())
        repeat = cfg["action_repeat"] if action_repeat is None else action_repeat
        super().__init__(cfg, seed, horizon=cfg["horizon"], action_repeat=repeat)

    @property
    def stage_names(self) -> tuple[str, ...]:
        return self.scene.stage_names

    def _vector(self, values: np.ndarray, objects: dict) -> np.ndarray:
        """The policy's vector input; with `task.object_obs`, the privileged poses appended."""
        if not self.object_obs:
            return values
        return np.concatenate([values, *objects.values()])

    # ------------------------------------------------------------------------ tasks.base.Task
    def outputs(self) -> dict:
        scene, size = self.scene, int(self.cfg["image_size"])
        objects = scene.objects()
        specs = dict(stage_flags=flag(len(scene.stage_names)), stages_done=integer(),
                     object_poses=vector((len(self.object_names), 7)),
                     **{name: vector() for name in scene.metric_names})
        if self.pixel_cameras:
            specs["pixels"] = Bounded(0, 255, shape=(3 * len(self.pixel_cameras), size, size),
                                      dtype=torch.uint8)
            specs["proprio"] = vector(self._vector(scene.proprio(), objects).shape)
        else:
            specs["observation"] = vector(self._vector(scene.state(), objects).shape)
        for camera in self.calibrated:
            specs[f"intrinsics_{camera}"] = vector((3, 3))
            specs[f"camera_pose_{camera}"] = vector((4, 4))
            if self.cfg.get("depth"):
                specs[f"depth_{camera}"] = vector((1, size, size))
            if self.cfg.get("segmentation"):
                specs[f"segmentation_{camera}"] = integer((1, size, size))
        return specs

    def action_space(self):
        return box(self.scene.action_low, self.scene.action_high)

    def begin(self, case) -> None:
        self.scene.reset(int(self.rng.integers(2**31)))
        self.ep.stages_done, self.ep.flags = 0, self.scene.stage_flags()

    def clip(self, action: np.ndarray) -> np.ndarray:
        return np.clip(action.astype(np.float64), self.scene.action_low, self.scene.action_high)

    def advance(self, action: np.ndarray) -> float:
        return self.scene.step(self.clip(action))

    def status(self) -> tuple[bool, bool]:
        self.track_stages()
        return self.ep.success, self.terminate_on_success and self.ep.success

    def track_stages(self) -> None:
        """After a control step: the stage flags now, the stages done, success (latched)."""
        ep = self.ep
        # Kept for the step's observation: robosuite's contact checks cost.
        ep.flags = flags = self.scene.stage_flags()
        # A stage counts once its condition holds after the stages before it are done.
        while ep.stages_done < len(flags) and flags[ep.stages_done]:
            ep.stages_done += 1
        ep.success = ep.success or self.scene.success()

    def observe(self) -> dict:
        scene, ep, cameras = self.scene, self.ep, self.cameras
        objects = scene.objects()
        values = {"stage_flags": ep.flags, "stages_done": ep.stages_done,
                  "object_poses": np.stack(list(objects.values())), **scene.metrics()}
        if self.pixel_cameras:
            values["pixels"] = np.concatenate([cameras.rgb(c) for c in self.pixel_cameras])
            values["proprio"] = self._vector(scene.proprio(), objects)
        else:
            values["observation"] = self._vector(scene.state(), objects)
        for camera in self.calibrated:
            values[f"intrinsics_{camera}"] = cameras.intrinsics(camera)
            values[f"camera_pose_{camera}"] = cameras.pose(camera)
            if self.cfg.get("depth"):
                values[f"depth_{camera}"] = cameras.depth(camera)
            if self.cfg.get("segmentation"):
                values[f"segmentation_{camera}"] = cameras.segmentation(camera)
        return values

    def sim_state(self) -> dict:
        return self.scene.get_state()

    def restore_sim(self, state: dict) -> None:
        self.scene.set_state(state)

    def close(self, *, raise_if_closed: bool = True):
        if self.cameras is not None:   # renderers hold GL contexts and a model each: free them now
            self.cameras.close()
        super().close(raise_if_closed=raise_if_closed)


def make_env(build_scene, cfg, seed: int, evaluation: bool = False):
    """The env of a suite's task: `build_scene(cfg)` gives its Scene. Evaluation episodes differ
    by their seed only."""
    cfg = plain(cfg)
    kind = SceneTask
    if cfg.get("method") == "psl":
        from tasks.psl.env import PSLEnv as kind
    env = kind(build_scene(cfg), cfg, seed=seed)
    if not env.pixel_cameras:
        return env
    return Stacked(env, int(cfg["frame_stack"]))
