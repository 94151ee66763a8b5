"""Franka Kitchen (`kitchen/<name>`): gymnasium-robotics' FrankaKitchen-v1 scene and task
conditions, with end-effector control and a wrist camera added here, as PSL used it (§F.3).

- Model: the upstream MJCF, recompiled with a camera on the hand (`wrist`) and two fixed cameras:
  upstream's default render view (`overview`) and its mirror image (`overview_right`), beside
  upstream's own `left_cap`/`right_cap`.
- Control: a 7-d end-effector action, (dx, dy, dz) in world metres and (rx, ry, rz) an axis-angle
  rotation, each at most `pos_step`/`rot_step` per step, then the gripper (-1 open, +1 closed).
  The action moves a persistent end-effector target; damped least-squares IK (one Jacobian per
  control step) turns the pose error into targets for the arm's joint position servos, which
  run for the upstream 40 x 2 ms per step (12.5 Hz). Upstream's own action is joint velocities
  only; PSL found end-effector control essential.
- Tasks: each stage is an element's joints within upstream's BONUS_THRESH (0.3) of its goal.
  Upstream exposes seven elements; the bottom-right and top-right burners, which upstream does
  not, get the same goal as its two burners ([-0.88, -0.01] for knob and flame: every knob has
  the same joint range), and `close microwave` is the microwave at 0. The reward is upstream's:
  the number of stages completed in the step, each counted once per episode, in any order.
"""
from __future__ import annotations

import contextlib
import io

import gymnasium
import mujoco
import numpy as np

# gymnasium-robotics prints a notice about its Adroit envs to stderr at import: not ours to show.
with contextlib.redirect_stderr(io.StringIO()):
    import gymnasium_robotics
from gymnasium_robotics.envs.franka_kitchen.kitchen_env import (
    BONUS_THRESH,
    OBS_ELEMENT_GOALS,
    OBS_ELEMENT_INDICES,
)

from tasks import manipulation
from tasks.manipulation import Scene, built_once, check_task, free_body_poses, make_env, pose

OBS_MODES, info = manipulation.OBS_MODES, manipulation.info   # this family's: the suites' shared
from tasks.psl import plans

gymnasium.register_envs(gymnasium_robotics)

# stage -> (qpos indices, goal): upstream's elements under PSL's names, then the ones added here.
ELEMENTS = {
    "open microwave": (OBS_ELEMENT_INDICES["microwave"], OBS_ELEMENT_GOALS["microwave"]),
    "open slide cabinet": (OBS_ELEMENT_INDICES["slide cabinet"],
                           OBS_ELEMENT_GOALS["slide cabinet"]),
    "turn light switch": (OBS_ELEMENT_INDICES["light switch"], OBS_ELEMENT_GOALS["light switch"]),
    "turn top left burner": (OBS_ELEMENT_INDICES["top burner"], OBS_ELEMENT_GOALS["top burner"]),
    "turn bottom left burner": (OBS_ELEMENT_INDICES["bottom burner"],
                                OBS_ELEMENT_GOALS["bottom burner"]),
    "push kettle": (OBS_ELEMENT_INDICES["kettle"], OBS_ELEMENT_GOALS["kettle"]),
    "open hinge cabinet": (OBS_ELEMENT_INDICES["hinge cabinet"],
                           OBS_ELEMENT_GOALS["hinge cabinet"]),
    "turn bottom right burner": (np.array([9, 10]), OBS_ELEMENT_GOALS["bottom burner"]),
    "turn top right burner": (np.array([13, 14]), OBS_ELEMENT_GOALS["bottom burner"]),
    "close microwave": (OBS_ELEMENT_INDICES["microwave"], np.array([0.0])),
}
# Task -> its stages (ELEMENTS keys) in plan order, from conf/psl/plans/kitchen.yaml: §G's plans
# for the single tasks, the multi-stage ones composed there (the appendix names K-MS-4 without
# defining it: the first four stages of K-MS-5).
TASKS = {name: tuple(f"{operator} {target}" for operator, target in plans.stages("kitchen", name))
         for name in plans.load("kitchen")["tasks"]}
# A stage that undoes another counts only once that one is done (the microwave starts closed).
REQUIRES = {"close microwave": "open microwave"}
CAMERAS = ("wrist", "overview", "overview_right", "left_cap", "right_cap")
ARM = slice(0, 7)


@built_once
def _build_model() -> tuple[mujoco.MjModel, np.ndarray]:
    """Upstream's kitchen MJCF with the two cameras added; and upstream's initial qpos."""
    upstream = gymnasium.make("FrankaKitchen-v1", disable_env_checker=True).unwrapped
    spec = mujoco.MjSpec.from_file(upstream.robot_env.fullpath)
    hand = spec.body("panda0_link7")
    # Beside the hand, 6 cm off the fingers' closing axis, looking down the fingers.
    hand.add_camera(name="wrist", pos=[0.045, -0.045, 0.09], fovy=75.0,
                    quat=_look_quat(forward=[-0.25, 0.25, 1.0], up=[0.707, -0.707, 0.0]))
    # Upstream's default render view (azimuth 70 deg), and its mirror image for a second
    # calibrated view.
    lookat, distance, elevation = np.array([-0.2, 0.5, 2.0]), 2.2, np.deg2rad(-35.0)
    for name, azimuth in (("overview", np.deg2rad(70.0)), ("overview_right", np.deg2rad(110.0))):
        forward = np.array([np.cos(elevation) * np.cos(azimuth),
                            np.cos(elevation) * np.sin(azimuth), np.sin(elevation)])
        spec.worldbody.add_camera(name=name, pos=lookat - distance * forward, fovy=45.0,
                                  quat=_look_quat(forward=forward, up=[0.0, 0.0, 1.0]))
    return spec.compile(), upstream.robot_env.init_qpos.copy()


def _look_quat(forward, up) -> np.ndarray:
    """Orientation of a MuJoCo camera (looking along its -z, image up along +y) in its parent."""
    z = -np.asarray(forward, dtype=float) / np.linalg.norm(forward)
    x = np.cross(up, z)
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    quat = np.empty(4)
    mujoco.mju_mat2Quat(quat, np.column_stack([x, y, z]).reshape(-1))
    return quat


class KitchenScene(Scene):
    def __init__(self, cfg: dict):
        self.model, self.init_qpos = _build_model()
        self.data = mujoco.MjData(self.model)
        self.stages = TASKS[cfg["name"]]
        self.stage_names, self.wrist_camera, self.cameras = self.stages, "wrist", CAMERAS
        self.action_low, self.action_high = -np.ones(7), np.ones(7)
        self.pos_step, self.rot_step = float(cfg["pos_step"]), float(cfg["rot_step"])
        self.frame_skip, self.damping = int(cfg["frame_skip"]), float(cfg["ik_damping"])
        self.ee_site = self.model.site("end_effector").id
        self.arm_joints = tuple(self.model.joint(j).name for j in range(7))
        self.ctrl_low, self.ctrl_high = self.model.actuator_ctrlrange.T
        self.completed: set[str] = set()
        sites = ("microhandle_site", "slide_site", "light_site", "knob1_site", "knob2_site",
                 "knob3_site", "knob4_site", "hinge_site1", "hinge_site2", "kettle_site")
        # What the stages act on.
        self.handle_sites = {name: self.model.site(name).id for name in sites}

    def reset(self, seed: int) -> None:   # upstream's start is fixed: `seed` has nothing to draw
        mujoco.mj_resetData(self.model, self.data)
        self.data.qpos[:] = self.init_qpos
        mujoco.mj_forward(self.model, self.data)
        self.completed = set()
        self.target_pos, self.target_quat = self._ee_pose()

    def _ee_pose(self) -> tuple[np.ndarray, np.ndarray]:
        quat = np.empty(4)
        mujoco.mju_mat2Quat(quat, self.data.site_xmat[self.ee_site])
        return self.data.site_xpos[self.ee_site].copy(), quat

    def _arm_targets(self, delta: np.ndarray) -> np.ndarray:
        """Joint targets that move the end effector by `delta` (6,): damped least squares, solved
        again without the joints it would push past their limits (upstream starts joint 2 at
        one)."""
        jacp, jacr = np.zeros((3, self.model.nv)), np.zeros((3, self.model.nv))
        mujoco.mj_jacSite(self.model, self.data, jacp, jacr, self.ee_site)
        jacobian, q = np.vstack([jacp, jacr])[:, ARM], self.data.qpos[ARM]
        low, high = self.model.jnt_range[ARM].T
        for _ in range(2):
            damped = jacobian @ jacobian.T + self.damping ** 2 * np.eye(6)
            dq = jacobian.T @ np.linalg.solve(damped, delta)
            blocked = ((q + dq < low) & (dq < 0)) | ((q + dq > high) & (dq > 0))
            if not blocked.any():
                break
            jacobian = jacobian * ~blocked
        return np.clip(q + dq, low, high)

    def _move_target(self, action) -> np.ndarray:
        """Move the end-effector target by the action; return the pose error (6,) to close. The
        target persists across steps, so servo lag and gravity sag are made up for, not kept."""
        position, quat = self._ee_pose()
        # No wind-up when blocked: the target stays within two steps of the hand.
        wanted = self.target_pos + action[:3] * self.pos_step
        self.target_pos = position + np.clip(wanted - position, -2 * self.pos_step,
                                             2 * self.pos_step)
        turn = np.empty(4)
        mujoco.mju_axisAngle2Quat(turn, action[3:6] / max(np.linalg.norm(action[3:6]), 1e-9),
                                  np.linalg.norm(action[3:6]) * self.rot_step)
        mujoco.mju_mulQuat(self.target_quat, turn, self.target_quat)
        rotation_error = np.empty(3)
        mujoco.mju_subQuat(rotation_error, self.target_quat, quat)   # in the end effector's frame
        return np.concatenate([self.target_pos - position,
                               self.data.site_xmat[self.ee_site].reshape(3, 3) @ rotation_error])

    def step(self, action) -> float:
        delta = self._move_target(action)
        fingers = 0.04 * (1.0 - action[6]) / 2.0   # -1 open (4 cm per finger), +1 closed
        ctrl = np.concatenate([self._arm_targets(delta), [fingers, fingers]])
        self.data.ctrl[:] = np.clip(ctrl, self.ctrl_low, self.ctrl_high)
        mujoco.mj_step(self.model, self.data, nstep=self.frame_skip)
        # Poses after mj_step are those of its last substep's start: bring them to the state the
        # next action and the cameras see (and a resumed episode starts from).
        mujoco.mj_forward(self.model, self.data)
        done_now = [s for s in self.stages if s not in self.completed and self._holds(s)
                    and REQUIRES.get(s, s) in self.completed | {s}]
        self.completed.update(done_now)
        return float(len(done_now))

    def _holds(self, stage: str) -> bool:
        indices, goal = ELEMENTS[stage]
        return bool(np.linalg.norm(self.data.qpos[indices] - goal) < BONUS_THRESH)

    def state(self) -> np.ndarray:   # upstream's 59-d observation, without its injected noise
        qpos, qvel = self.data.qpos, self.data.qvel
        return np.concatenate([qpos[:9], qvel[:9], qpos[9:], qvel[9:]])

    def proprio(self) -> np.ndarray:
        return np.concatenate([self.data.qpos[:9], self.data.qvel[:9],
                               self.data.site_xpos[self.ee_site]])

    def stage_flags(self) -> list[bool]:
        return [self._holds(stage) for stage in self.stages]

    def success(self) -> bool:
        return len(self.completed) == len(self.stages)

    def objects(self) -> dict[str, np.ndarray]:
        return {**free_body_poses(self.model, self.data),
                **{name: pose(self.data.site_xpos[site])
                   for name, site in self.handle_sites.items()}}

    def arm_action(self, position_error, rotation_error, gripper) -> np.ndarray:
        return np.concatenate([np.clip(position_error / self.pos_step, -1, 1),
                               np.clip(rotation_error / self.rot_step, -1, 1), [gripper]])

    def controller_lead(self) -> np.ndarray:
        return self.target_pos - self.data.site_xpos[self.ee_site]

    def after_teleport(self) -> None:
        self.data.ctrl[ARM] = self.data.qpos[ARM]   # the position servos hold the new pose
        self.target_pos, self.target_quat = self._ee_pose()

    def extra_state(self) -> dict:
        return {"completed": sorted(self.completed), "ctrl": self.data.ctrl.copy(),
                "target": (self.target_pos.copy(), self.target_quat.copy())}

    def set_extra_state(self, state: dict) -> None:
        self.completed = set(state["completed"])
        self.data.ctrl[:] = state["ctrl"]
        self.target_pos, self.target_quat = state["target"]


def check(cfg) -> None:
    check_task(cfg, "kitchen", "kitchen", TASKS, CAMERAS)


def make(cfg, seed: int, evaluation: bool = False):
    return make_env(KitchenScene, cfg, seed, evaluation)
