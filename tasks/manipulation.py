"""What the manipulation suites share (robosuite, Meta-World, Kitchen, the Obstructed suite): one
TorchRL env over a `Scene`, the little each suite module implements.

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
from types import SimpleNamespace

import mujoco
import numpy as np
import torch
from tensordict import TensorDict
from torchrl.data import Bounded, Composite, Unbounded
from torchrl.envs import CatFrames, EnvBase, TransformedEnv

from tasks import TaskConfigError, plain, render

OBS_MODES = ("state", "wrist", "fixed", "wrist+fixed", "local_state")   # local_state: PSL only
METHODS = ("e2e", "psl")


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

    def arm_action(self, position_error: np.ndarray, rotation_error: np.ndarray, gripper: float) -> np.ndarray:
        """The action that moves the end effector by `position_error` (m, world) and
        `rotation_error` (axis-angle, rad, world) as far as one step allows, gripper -1 open / +1 closed."""
        raise NotImplementedError

    def controller_lead(self) -> np.ndarray:
        """Where the suite's controller is already taking the end effector, relative to it (m,
        world): the mocap or target that a hand trails; zero for a controller that starts from
        the current pose each step (robosuite's OSC)."""
        return np.zeros(3)

    def teleport(self, q: np.ndarray, carried: tuple[str, ...] = ()) -> None:
        """Set the arm to joints `q` (PSL's fast Sequencing mode); the free bodies in `carried`
        (a grasped object) keep their pose relative to the hand."""
        model, data = self.model, self.data
        site = model.site(self.ee_site).id
        hand = _frame(data.site_xpos[site], data.site_xmat[site])
        held = {}
        for name in carried:
            body = model.body(name).id
            if model.body_jntnum[body] and model.jnt_type[model.body_jntadr[body]] == mujoco.mjtJoint.mjJNT_FREE:
                held[body] = np.linalg.inv(hand) @ _frame(data.xpos[body], data.xmat[body])
        for name, value in zip(self.arm_joints, q):
            joint = model.joint(name)
            data.qpos[joint.qposadr[0]] = value
            data.qvel[joint.dofadr[0]] = 0.0
        mujoco.mj_kinematics(model, data)
        hand = _frame(data.site_xpos[site], data.site_xmat[site])
        for body, relative in held.items():
            pose = hand @ relative
            address, dof = model.jnt_qposadr[model.body_jntadr[body]], model.jnt_dofadr[model.body_jntadr[body]]
            quaternion = np.empty(4)
            mujoco.mju_mat2Quat(quaternion, pose[:3, :3].reshape(-1))
            data.qpos[address:address + 7] = np.concatenate([pose[:3, 3], quaternion])
            data.qvel[dof:dof + 6] = 0.0
        mujoco.mj_forward(model, data)
        self.after_teleport()

    def after_teleport(self) -> None:
        """Bring the suite's controller to the new arm pose (its targets, mocap, ...)."""

    def get_state(self) -> dict:
        kind = mujoco.mjtState.mjSTATE_INTEGRATION
        physics = np.empty(mujoco.mj_stateSize(self.model, kind))
        mujoco.mj_getState(self.model, self.data, physics, kind)
        return {"physics": physics, "extra": copy.deepcopy(self.extra_state())}

    def set_state(self, state: dict) -> None:
        mujoco.mj_setState(self.model, self.data, state["physics"], mujoco.mjtState.mjSTATE_INTEGRATION)
        mujoco.mj_forward(self.model, self.data)
        self.set_extra_state(copy.deepcopy(state["extra"]))


def _frame(position, rotation) -> np.ndarray:
    frame = np.eye(4)
    frame[:3, :3], frame[:3, 3] = np.asarray(rotation).reshape(3, 3), position
    return frame


def clip_unit(values) -> np.ndarray:
    return np.clip(values, -1.0, 1.0)


def free_body_poses(model: mujoco.MjModel, data: mujoco.MjData) -> dict[str, np.ndarray]:
    """Pose of every body on a free joint: the movable objects of a scene."""
    bodies = {model.jnt_bodyid[j] for j in range(model.njnt) if model.jnt_type[j] == mujoco.mjtJoint.mjJNT_FREE}
    return {model.body(b).name: np.concatenate([data.xpos[b], data.xquat[b]]) for b in sorted(bodies)}


def pose(position, quaternion=(1.0, 0.0, 0.0, 0.0)) -> np.ndarray:
    return np.concatenate([np.asarray(position, dtype=float), np.asarray(quaternion, dtype=float)])


def policy_cameras(cfg: dict) -> list[str]:
    """The cameras whose RGB the policy sees, wrist first."""
    mode = cfg["obs"]
    return [cfg["wrist_camera"]] * ("wrist" in mode) + [cfg["fixed_cameras"][0]] * ("fixed" in mode)


def check_task(cfg, family: str, suite: str, names, cameras) -> None:
    """The task exists in its suite (`names`), the obs mode's cameras exist, and depth and
    segmentation are asked of cameras that have them."""
    cfg = plain(cfg)
    if cfg["name"] not in names:
        raise TaskConfigError(f"unknown {suite} task {cfg['name']!r}; valid: {', '.join(names)}")
    name = f"{family}/{cfg['name']}"
    if cfg["render"] not in render.PROFILES:
        raise TaskConfigError(f"unknown render profile {cfg['render']!r}; valid: {', '.join(render.PROFILES)}")
    wanted = [cfg["wrist_camera"], *cfg["fixed_cameras"]]
    for camera in wanted:
        if camera not in cameras:
            raise TaskConfigError(f"task {name} has no camera {camera!r}; valid: {', '.join(cameras)}")
    if not cfg["fixed_cameras"]:
        raise TaskConfigError(f"task {name}: task.fixed_cameras is empty; valid: a list of {', '.join(cameras[1:])}")
    if cfg["wrist_camera"] in cfg["fixed_cameras"]:
        raise TaskConfigError(f"task {name}: {cfg['wrist_camera']!r} is the wrist camera, which moves and "
                              f"gives no depth/segmentation; valid fixed cameras: {', '.join(cameras[1:])}")
    method = cfg.get("method", "e2e")
    if method not in METHODS:
        raise TaskConfigError(f"unknown task.method {method!r}; valid: {', '.join(METHODS)}")
    if cfg["obs"] == "local_state" and method != "psl":
        raise TaskConfigError(f"task {name}: task.obs=local_state is PSL's local observation; valid with "
                              f"task.method=e2e: state, wrist, fixed, wrist+fixed")
    if method == "psl":
        from tasks.psl.env import check as check_psl
        check_psl(cfg)
    if (cfg.get("depth") or cfg.get("segmentation")) and cfg["obs"] == "state":
        raise TaskConfigError(f"task {name}: depth and segmentation come with pixels; valid with them: "
                              f"task.obs=wrist|fixed|wrist+fixed")


class ManipulationEnv(EnvBase):
    """A `Scene` as a TorchRL env: specs, action repeat, the horizon, stage bookkeeping, cameras."""

    def __init__(self, scene: Scene, cfg: dict, seed: int = 0, evaluation: bool = False):
        super().__init__(batch_size=torch.Size([]))
        self.scene, self.cfg = scene, cfg
        self.horizon, self.action_repeat = int(cfg["horizon"]), int(cfg["action_repeat"])
        self.terminate_on_success = bool(cfg["terminate_on_success"])
        self.pixel_cameras = policy_cameras(cfg)
        self.calibrated = list(cfg["fixed_cameras"]) if (cfg.get("depth") or cfg.get("segmentation")) else []
        self.cameras = None
        if self.pixel_cameras or self.calibrated:
            self.cameras = render.Cameras(scene.model, scene.data, sorted({*self.pixel_cameras, *self.calibrated}),
                                          int(cfg["image_size"]), cfg["render"], depth=bool(cfg.get("depth")),
                                          segmentation=bool(cfg.get("segmentation")))
        self.body_names = [scene.model.body(b).name for b in range(scene.model.nbody)]
        scene.reset(0)
        self.object_names = list(scene.objects())
        self.ep = SimpleNamespace(t=0, success=False, stages_done=0, flags=scene.stage_flags())
        n_stages, size = len(scene.stage_names), int(cfg["image_size"])
        specs = dict(success=_flag(), stage_flags=_flag(n_stages),
                     stages_done=Unbounded(shape=(1,), dtype=torch.int64),
                     object_poses=Unbounded(shape=(len(self.object_names), 7), dtype=torch.float32),
                     **{name: Unbounded(shape=(1,), dtype=torch.float32) for name in scene.metric_names})
        self.object_obs = bool(cfg.get("object_obs"))
        if self.pixel_cameras:
            specs["pixels"] = Bounded(0, 255, shape=(3 * len(self.pixel_cameras), size, size), dtype=torch.uint8)
            specs["proprio"] = Unbounded(shape=self._vector(scene.proprio(), scene.objects()).shape,
                                         dtype=torch.float32)
        else:
            specs["observation"] = Unbounded(shape=self._vector(scene.state(), scene.objects()).shape,
                                             dtype=torch.float32)
        for camera in self.calibrated:
            specs[f"intrinsics_{camera}"] = Unbounded(shape=(3, 3), dtype=torch.float32)
            specs[f"camera_pose_{camera}"] = Unbounded(shape=(4, 4), dtype=torch.float32)
            if cfg.get("depth"):
                specs[f"depth_{camera}"] = Unbounded(shape=(1, size, size), dtype=torch.float32)
            if cfg.get("segmentation"):
                specs[f"segmentation_{camera}"] = Unbounded(shape=(1, size, size), dtype=torch.int64)
        self.observation_spec = Composite(**specs)
        self.action_spec = Bounded(torch.as_tensor(scene.action_low, dtype=torch.float32),
                                   torch.as_tensor(scene.action_high, dtype=torch.float32),
                                   shape=scene.action_low.shape, dtype=torch.float32)
        self.reward_spec = Unbounded(shape=(1,), dtype=torch.float32)
        self.done_spec = Composite(done=_flag(), terminated=_flag(), truncated=_flag())
        self._set_seed(seed)

    def _vector(self, values: np.ndarray, objects: dict) -> np.ndarray:
        """The policy's vector input; with `task.object_obs`, the privileged poses appended."""
        if not self.object_obs:
            return values
        return np.concatenate([values, *objects.values()])

    @property
    def stage_names(self) -> tuple[str, ...]:
        return self.scene.stage_names

    def _set_seed(self, seed):
        self.rng = np.random.default_rng(seed)
        return seed

    def _reset(self, tensordict=None, **kwargs):
        self.scene.reset(int(self.rng.integers(2**31)))
        self.ep = SimpleNamespace(t=0, success=False, stages_done=0, flags=self.scene.stage_flags())
        return self._observe(reward=None, terminated=False)

    def _step(self, tensordict):
        action = np.clip(tensordict["action"].numpy().astype(np.float64), self.scene.action_low, self.scene.action_high)
        reward = 0.0
        for _ in range(self.action_repeat):
            reward += self.scene.step(action)
            self.ep.t += 1
            self._update_progress()
            if self.ep.t >= self.horizon or (self.terminate_on_success and self.ep.success):
                break
        return self._observe(reward=reward, terminated=self.terminate_on_success and self.ep.success)

    def _update_progress(self) -> None:
        # The step's stage flags, kept for its observation: robosuite's cost contact checks.
        self.ep.flags = flags = self.scene.stage_flags()
        # A stage counts once its condition holds after the stages before it are done.
        while self.ep.stages_done < len(flags) and flags[self.ep.stages_done]:
            self.ep.stages_done += 1
        self.ep.success = self.ep.success or self.scene.success()

    def _observe(self, reward, terminated: bool) -> TensorDict:
        scene, ep = self.scene, self.ep
        truncated = not terminated and ep.t >= self.horizon
        objects = scene.objects()
        out = {"success": torch.tensor([ep.success]), "stage_flags": torch.tensor(ep.flags, dtype=torch.bool),
               "stages_done": torch.tensor([ep.stages_done]),
               "object_poses": torch.as_tensor(np.stack(list(objects.values())), dtype=torch.float32),
               "done": torch.tensor([terminated or truncated]), "terminated": torch.tensor([terminated]),
               "truncated": torch.tensor([truncated])}
        out.update({name: torch.tensor([value], dtype=torch.float32) for name, value in scene.metrics().items()})
        if reward is not None:
            out["reward"] = torch.tensor([reward], dtype=torch.float32)
        if self.pixel_cameras:
            out["pixels"] = torch.from_numpy(np.concatenate([self.cameras.rgb(c) for c in self.pixel_cameras]))
            out["proprio"] = torch.as_tensor(self._vector(scene.proprio(), objects), dtype=torch.float32)
        else:
            out["observation"] = torch.as_tensor(self._vector(scene.state(), objects), dtype=torch.float32)
        for camera in self.calibrated:
            out[f"intrinsics_{camera}"] = torch.from_numpy(self.cameras.intrinsics(camera))
            out[f"camera_pose_{camera}"] = torch.from_numpy(self.cameras.pose(camera))
            if self.cfg.get("depth"):
                out[f"depth_{camera}"] = torch.from_numpy(self.cameras.depth(camera))
            if self.cfg.get("segmentation"):
                out[f"segmentation_{camera}"] = torch.from_numpy(self.cameras.segmentation(camera))
        return TensorDict(out, batch_size=[])

    def close(self, *, raise_if_closed: bool = True):
        if self.cameras is not None:   # renderers hold GL contexts and a model each: free them now
            self.cameras.close()
        super().close(raise_if_closed=raise_if_closed)

    def get_state(self) -> dict:
        return {"rng": self.rng.bit_generator.state, "episode": dict(vars(self.ep)), "scene": self.scene.get_state()}

    def set_state(self, state: dict) -> None:
        self.rng.bit_generator.state = state["rng"]
        self.ep = SimpleNamespace(**state["episode"])
        self.scene.set_state(state["scene"])


class StackedEnv(TransformedEnv):
    """The env with its frame stack, resumable mid-episode: the stack is saved with the scene."""

    def get_state(self) -> dict:
        return {"env": self.base_env.get_state(),
                "transform": {k: v.clone() for k, v in self.transform.state_dict().items()}}

    def set_state(self, state: dict) -> None:
        self.reset()  # sizes the frame-stack buffer; everything reset touched is overwritten below
        self.base_env.set_state(state["env"])
        self.transform.load_state_dict(state["transform"])

    def __getattr__(self, name):   # stage_names, object_names, body_names, scene, cameras
        try:
            return super().__getattr__(name)
        except AttributeError:
            return getattr(self.base_env, name)


def make_env(build_scene, cfg, seed: int, evaluation: bool = False):
    """The env of a suite's task: `build_scene(cfg)` gives its Scene."""
    cfg = plain(cfg)
    kind = ManipulationEnv
    if cfg.get("method") == "psl":
        from tasks.psl.env import PSLEnv as kind
    env = kind(build_scene(cfg), cfg, seed=seed, evaluation=evaluation)
    if not env.pixel_cameras:
        return env
    return StackedEnv(env, CatFrames(N=int(cfg["frame_stack"]), dim=-3, in_keys=["pixels"]))


def _flag(n: int = 1):
    return Unbounded(shape=(n,), dtype=torch.bool)
