"""Meta-World v3 tasks (`metaworld/<name>`, any of the 50, e.g. metaworld/assembly ->
assembly-v3): MT1, single task with a goal re-sampled from its 50 training goals each episode,
Sawyer with end-effector position control (3-d + gripper, orientation fixed), the default dense
rewards, 500 steps (Meta-World's max_path_length), as PSL used them (appendix §F.1).

Plans for the four PSL tasks are the appendix's (§G.2), read from conf/psl/plans/metaworld.yaml
(tasks.psl.plans); any other task is one stage, its success.
"""
from __future__ import annotations

import copy
import numbers

import gymnasium
import metaworld  # registers Meta-World/MT1
import mujoco
import numpy as np
from metaworld.env_dict import ALL_V3_ENVIRONMENTS

from tasks import manipulation
from tasks.manipulation import Scene, check_task, free_body_poses, make_env, pose

OBS_MODES, info = manipulation.OBS_MODES, manipulation.info   # this family's: the suites' shared
from tasks.psl import plans

# MT1's goal set is 50 resets of a freshly compiled env (~2 s) each time an env is made; the
# registered entry point looks the class up by name, so it gets the set built once per process
# (copied: the same goals, seeded by `goal_set_seed`, with the global numpy state left as is).
metaworld.MT1 = manipulation.built_once(metaworld.MT1)

TASKS = sorted(name.removesuffix("-v3").replace("-", "_") for name in ALL_V3_ENVIRONMENTS)
CAMERAS = ("gripperPOV", "corner", "corner2", "corner3", "corner4", "topview", "behindGripper")


def env_name(task: str) -> str:
    return f"{task.replace('_', '-')}-v3"


class MetaWorldScene(Scene):
    def __init__(self, cfg: dict):
        # `seed` here fixes MT1's set of 50 goals (the benchmark); episodes draw from it by the
        # run's seed.
        self.env = gymnasium.make("Meta-World/MT1", env_name=env_name(cfg["name"]),
                                  seed=int(cfg["goal_set_seed"]), disable_env_checker=True)
        self.sawyer = self.env.unwrapped
        self.model, self.data = self.sawyer.model, self.sawyer.data
        self.action_low = self.env.action_space.low.astype(np.float64)
        self.action_high = self.env.action_space.high.astype(np.float64)
        # (operator, object); a grasp stage is Meta-World's own `grasp_success`
        self.plan = plans.stages("metaworld", cfg["name"]) or (("solve", cfg["name"]),)
        self.stage_names = tuple(f"{operator} {target}" for operator, target in self.plan)
        self.wrist_camera, self.cameras = "gripperPOV", CAMERAS
        self.arm_joints, self.ee_site = tuple(f"right_j{i}" for i in range(7)), "endEffector"
        self._obs, self._info = None, {}

    def reset(self, seed: int) -> None:
        # The task (goal) is drawn from the env's generator before reset(seed=) reseeds it: seed
        # both.
        self.sawyer.np_random = np.random.default_rng(seed)
        self._obs, _ = self.env.reset(seed=seed)
        self._info = {}

    def step(self, action) -> float:
        self._obs, reward, _, _, self._info = self.env.step(action)
        return float(reward)

    def state(self) -> np.ndarray:
        return self._obs

    def proprio(self) -> np.ndarray:   # hand position and gripper opening
        return self._obs[:4]

    def success(self) -> bool:
        return bool(self._info.get("success", 0.0) > 0)   # a Python float upstream

    def stage_flags(self) -> list[bool]:
        if len(self.plan) == 1:
            return [self.success()]
        return [bool(self._info.get("grasp_success", False)), self.success()]

    def objects(self) -> dict[str, np.ndarray]:
        return {**free_body_poses(self.model, self.data), "goal": pose(self.sawyer._target_pos)}

    def arm_action(self, position_error, rotation_error, gripper) -> np.ndarray:
        # The hand's orientation is fixed by its mocap weld: only position and grip are commanded.
        return np.append(np.clip(position_error / self.sawyer.action_scale, -1, 1), gripper)

    def controller_lead(self) -> np.ndarray:
        return self.data.mocap_pos[0] - self.data.body("hand").xpos

    def after_teleport(self) -> None:
        # The mocap body drags the hand: put it where the hand now is, or the weld pulls it back.
        self.data.mocap_pos[0] = self.data.body("hand").xpos
        mujoco.mj_forward(self.model, self.data)
        self._obs = self.sawyer._get_obs()

    def extra_state(self) -> dict:
        # Meta-World keeps its episode (goal, initial object poses, step count, last obs) in plain
        # attributes.
        plain = {k: copy.deepcopy(v) for k, v in vars(self.sawyer).items()
                 if isinstance(v, (np.ndarray, numbers.Number)) and not k.startswith("__")}
        return {"attributes": plain, "rng": self.sawyer.np_random.bit_generator.state,
                "elapsed": self.env.get_wrapper_attr("_elapsed_steps"), "obs": self._obs,
                "info": self._info}

    def set_extra_state(self, state: dict) -> None:
        for key, value in state["attributes"].items():
            setattr(self.sawyer, key, value)
        self.sawyer.np_random.bit_generator.state = state["rng"]
        self.env.set_wrapper_attr("_elapsed_steps", state["elapsed"])
        self._obs, self._info = state["obs"], state["info"]


def check(cfg) -> None:
    check_task(cfg, "metaworld", "Meta-World", TASKS, CAMERAS)


def make(cfg, seed: int, evaluation: bool = False):
    return make_env(MetaWorldScene, cfg, seed, evaluation)
