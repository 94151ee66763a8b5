"""KELO + Franka tasks (whole_body_manipulation_thesis §IV) on the model of tasks/kelo_model.py:
`kelo/navigation` (§IV-B), `kelo/manipulation` (§IV-C), `kelo/whole_body` (§IV-D), and their
control-mode variants (`navigation_active4`, `navigation_active8`, `manipulation_velocity`).

Evaluation envs cycle through the task's named `eval_cases` (the thesis's test protocols, Tables
V, VII, IX). Every step keeps the base, end-effector and goal positions and the moved arm joints
(`trace`: the trajectory plots of Figs. 8-10).
"""
from __future__ import annotations

import math

import numpy as np
import torch
from torchrl.data import Categorical, Composite

from tasks import TaskConfigError, plain
from tasks.base import Task, box, default_info, flag, integer, vector
from tasks.kelo_model import (
    ARM_CONTROLS,
    BASE_CONTROLS,
    MOVED_JOINTS,
    Robot,
    to_base_frame,
    wrap_angle,
)

OBS_MODES = ("state",)
# ... and the time since reset (s) with the positions of the moved arm joints 1, 2, 4 (rad): Fig. 9
TRACE_COLUMNS = ("base_x", "base_y", "ee_x", "ee_y", "ee_z", "goal_x", "goal_y", "goal_z",
                 "time", "q1", "q2", "q4")
ARM_ACTIONS = 27            # the manipulation task's discrete actions: 3 joints x (-1 | 0 | 1)
STILL = np.zeros(3)         # a zero base twist, or no arm joint moved
NAVIGATION, MANIPULATION = 0, 1   # the whole-body task's levels, as its `level` input numbers them


def arm_action(index: int) -> np.ndarray:
    """One of the 27 discrete manipulation actions as (-1 | 0 | 1) for joints 1, 2 and 4."""
    return np.array([index // 9 % 3, index // 3 % 3, index % 3], dtype=float) - 1.0


def _case_reward(cases, previous: float, current: float) -> float:
    """Eqs. (7), (9), (12): the first case that holds pays its reward; otherwise the kernel
    G(d_{t-1}, d_t), the distance closed this step."""
    for holds, reward in cases:
        if holds:
            return float(reward)
    return previous - current


class KeloTask(Task):
    """What the three tasks share: the robot, the evaluation horizon and cases, the trace, resume.
    A subclass places the robot and its goal (`begin`), applies an action (`command`) and scores
    the step (`score`)."""

    uses_table = True

    def __init__(self, cfg: dict, seed: int = 0, evaluation: bool = False):
        self.robot = Robot(cfg, with_table=self.uses_table)   # the action space reads its actuators
        horizon = cfg["eval_max_episode_steps"] if evaluation else cfg["max_episode_steps"]
        cases = list((cfg.get("eval_cases") or {}).values()) if evaluation else []
        super().__init__(cfg, seed, horizon=int(horizon), cases=cases, trace_columns=TRACE_COLUMNS)

    # ------------------------------------------------------------------ what subclasses provide
    def command(self, action) -> None:
        raise NotImplementedError

    def score(self) -> tuple[float, bool, bool]:
        """(reward, success, terminated) after a control step."""
        raise NotImplementedError

    def goal(self) -> np.ndarray:
        """The point the task drives to, in the world frame (3,)."""
        raise NotImplementedError

    def show_goal(self) -> None:
        """Put the target marker where the episode's goal is."""
        self.robot.show_target(self.goal())

    # ------------------------------------------------------------------------- Task contract
    def advance(self, action) -> float:
        self.command(action)
        self.robot.step()
        reward, self.ep.success, self.ep.terminated = self.score()
        return reward

    def status(self) -> tuple[bool, bool]:
        return self.ep.success, self.ep.terminated

    def trace(self) -> np.ndarray:
        xy, _ = self.robot.base_pose()
        return np.concatenate([xy, self.robot.ee(), self.goal(), [self.robot.data.time],
                               self.robot.arm_q()[list(MOVED_JOINTS)]])

    def sim_state(self):
        return self.robot.get_state()

    def restore_sim(self, state) -> None:
        self.robot.set_state(state)
        self.show_goal()   # the marker lives in the model, not in the saved integration state


class NavigationTask(KeloTask):
    """§IV-B: drive the base to a goal `goal_distance` away; obs (d_g/10, theta_g, vx, vy, omega);
    reward eq. (7). Metrics of Table V: peak deviation from the straight line, time, path length."""

    uses_table = False

    def outputs(self):
        return {"observation": vector(5), "peak_deviation": vector(), "time_to_goal": vector(),
                "trajectory_length": vector(), "final_distance": vector()}

    def action_space(self):
        limit = {"passive": 1.0, "active4": 60.0, "active8": 60.0}[self.cfg["base_control"]]
        n = len(self.robot.base_ctrl)
        return box(np.full(n, -limit), np.full(n, limit))

    def begin(self, case):
        ep = self.ep
        if case is None:
            yaw = float(self.rng.uniform(-np.pi, np.pi))
            bearing = float(self.rng.uniform(-np.pi, np.pi))
            ep.start = np.zeros(2)
            ep.goal = self.cfg["goal_distance"] * np.array([np.cos(bearing), np.sin(bearing)])
        else:
            yaw, ep.start, ep.goal = 0.0, np.zeros(2), np.array(case, dtype=float)
        self.robot.reset(ep.start, yaw)
        self.show_goal()
        ep.previous_distance = float(np.linalg.norm(ep.goal - ep.start))
        ep.peak, ep.length, ep.last_xy = 0.0, 0.0, ep.start.copy()

    def goal(self):
        return np.array([*self.ep.goal, 0.0])

    def show_goal(self):
        self.robot.show_target([*self.ep.goal, 0.01])   # a disc on the floor

    def command(self, action):
        self.robot.command_base(action)
        self.robot.command_arm(STILL)

    def score(self):
        rew, ep = self.cfg["reward"], self.ep
        xy, _ = self.robot.base_pose()
        distance = float(np.linalg.norm(ep.goal - xy))
        line, offset = ep.goal - ep.start, xy - ep.start
        deviation = abs(line[0] * offset[1] - line[1] * offset[0]) / np.linalg.norm(line)
        ep.peak = max(ep.peak, deviation)
        ep.length += float(np.linalg.norm(xy - ep.last_xy))
        ep.last_xy = xy
        success = distance <= rew["goal_radius"]
        wander = distance > rew["look_ahead"]
        reward = _case_reward(((success, rew["goal_reward"]), (wander, rew["wander_penalty"])),
                              ep.previous_distance, distance)
        ep.previous_distance = distance
        return reward, success, success or wander

    def observe(self):
        xy, yaw = self.robot.base_pose()
        to_goal = self.ep.goal - xy
        heading = wrap_angle(math.atan2(to_goal[1], to_goal[0]) - yaw)
        obs = np.concatenate([[np.linalg.norm(to_goal) / self.cfg["reward"]["look_ahead"], heading],
                              self.robot.base_twist()])
        return {"observation": obs, "peak_deviation": self.ep.peak,
                "time_to_goal": self.ep.t * self.robot.dt, "trajectory_length": self.ep.length,
                "final_distance": np.linalg.norm(to_goal)}


class _EndEffectorTarget(KeloTask):
    """A target for the end effector: its sampling and eq. (9), shared by the arm-reach and the
    whole-body tasks."""

    def sample_target(self) -> np.ndarray:
        """Radius 0.58-0.68 m from the arm base and bearing +-1.2 rad, for a robot at the origin
        facing +x, at the target plane's height (§IV-C, Fig. 6)."""
        t = self.cfg["target"]
        radius = self.rng.uniform(*t["radius"])
        bearing = self.rng.uniform(-t["bearing"], t["bearing"])
        mount = self.cfg["geometry"]["arm_mount"][0]
        return np.array([mount + radius * np.cos(bearing), radius * np.sin(bearing), t["height"]])

    def ee_distance(self) -> float:
        return float(np.linalg.norm(self.robot.ee() - self.ep.target))

    def goal(self):
        return self.ep.target

    def manipulation_reward(self) -> tuple[float, bool, bool]:
        """Eq. (9): (reward, reached, collided)."""
        rew, ep = self.cfg["reward"], self.ep
        distance = self.ee_distance()
        ep.min_distance = min(ep.min_distance, distance)
        reached = distance < rew["target_radius"]
        collided = self.robot.ee_force() > rew["collision_force"]
        reward = _case_reward(((reached, rew["target_reward"]),
                               (collided, rew["collision_penalty"])),
                              ep.previous_ee_distance, distance)
        ep.previous_ee_distance = distance
        return reward, reached, collided

    def reached(self) -> float:
        """Table VII's success: the end effector came within `success_radius` of the target."""
        return float(self.ep.min_distance <= self.cfg["reward"]["success_radius"])


class ArmReachTask(_EndEffectorTarget):
    """§IV-C (`kelo/manipulation`): move the end effector to a target over the table with joints
    1, 2 and 4; 27 discrete actions (`arm_action`); obs (Q_pos, EE_pos, G_xy); reward eq. (9);
    the base holds still (zero twist). Metrics of Table VII: reached within `success_radius`
    (0.035 m), collision, final error."""

    def outputs(self):
        return {"observation": vector(12), "reached": vector(), "final_error": vector(),
                "collision": flag()}

    def action_space(self):
        return Categorical(ARM_ACTIONS, shape=(), dtype=torch.int64)

    def begin(self, case):
        self.robot.reset(np.zeros(2), 0.0)
        self.ep.target = np.array(case, dtype=float) if case is not None else self.sample_target()
        self.show_goal()
        self.ep.previous_ee_distance = self.ep.min_distance = self.ee_distance()
        self.ep.collision = False

    def command(self, action):
        self.robot.command_base(np.zeros(len(self.robot.base_ctrl)))
        self.robot.command_arm(arm_action(int(action)))

    def score(self):
        reward, reached, self.ep.collision = self.manipulation_reward()
        return reward, reached, reached or self.ep.collision

    def observe(self):
        obs = np.concatenate([self.robot.arm_q(), self.robot.ee(), self.ep.target[:2]])
        return {"observation": obs, "reached": self.reached(), "final_error": self.ee_distance(),
                "collision": self.ep.collision}


class WholeBodyTask(_EndEffectorTarget):
    """§IV-D: the target is usually beyond the arm's reach from where the base starts.

    Observations: `obs_high` (eq. 11: d_g, theta_g, vx, vy, omega, EE_pos, G_xy, world frame),
    `obs_nav` (the navigation observation towards the target), `obs_man` (the manipulation
    observation with EE and target in the base frame, eq. 10), and `observation` (obs_high +
    Q_pos) for a flat policy. `reward_nav` is eq. (12), `reward_man` eq. (9); `reward` (the flat
    policy's) is eq. (9) plus eq. (12)'s collision and wander penalties.

    A flat policy's `action` is the base twist (passive control) and joints 1, 2, 4 in [-1, 1].
    A hierarchical policy commands through the task's levels instead, inputs beside the action:
    `level` (which level commands this step: 0 navigation, 1 manipulation; -1, as reset leaves
    it: none, `action` applies), `action_nav` (a base twist, as kelo/navigation takes it) and
    `action_man` (one of the 27 arm actions, as kelo/manipulation takes it); the level not in
    command holds still. Each step reports the level inputs it applied (TorchRL's way for inputs
    beside the action: they carry on to the next step). Metrics of Table IX: the end effector's
    path length and its final error.
    """

    level_inputs = ("level", "action_nav", "action_man")

    def __init__(self, cfg: dict, seed: int = 0, evaluation: bool = False):
        super().__init__(cfg, seed, evaluation)
        # Declared as inputs too: TorchRL then hands them to each step (also in a VectorTask).
        self.state_spec = Composite({key: self.observation_spec[key] for key in self.level_inputs})

    def outputs(self):
        return {"observation": vector(17), "obs_high": vector(10), "obs_nav": vector(5),
                "obs_man": vector(12), "reward_nav": vector(), "reward_man": vector(),
                "level": integer(), "action_nav": box(-np.ones(3), np.ones(3)),
                "action_man": Categorical(ARM_ACTIONS, shape=(), dtype=torch.int64),
                "reached": vector(), "final_error": vector(), "ee_trajectory_length": vector(),
                "collision": flag()}

    def action_space(self):
        return box(-np.ones(6), np.ones(6))

    def begin(self, case):
        ep, start = self.ep, self.cfg["start"]
        ep.target = self.sample_target()
        if case is None:   # anywhere within `max_distance` of the table edge, facing it roughly
            behind = self.rng.uniform(0.0, start["max_distance"])
            geometry = self.cfg["geometry"]
            front = geometry["table"]["x"] - geometry["chassis_size"][0] - start["clearance"]
            xy = np.array([front - behind, self.rng.uniform(-start["lateral"], start["lateral"])])
            yaw = self.rng.uniform(-start["yaw"], start["yaw"])
        else:              # evaluation: the base `case` metres behind the target, facing it
            xy, yaw = ep.target[:2] - np.array([float(case), 0.0]), 0.0
        self.robot.reset(xy, yaw)
        self.show_goal()
        ep.previous_ee_distance = ep.min_distance = self.ee_distance()
        ep.previous_base_distance = self.base_distance()
        ep.ee_length, ep.last_ee = 0.0, self.robot.ee()
        ep.reward_nav = ep.reward_man = 0.0
        ep.collision = False
        ep.level, ep.action_nav, ep.action_man = -1, np.zeros(3, dtype=np.float32), 0

    def _step(self, tensordict):
        # The level inputs come beside the action; the episode keeps them (they are reported,
        # and saved on resume).
        ep = self.ep
        ep.level = int(tensordict["level"])
        ep.action_nav = tensordict["action_nav"].numpy().copy()
        ep.action_man = int(tensordict["action_man"])
        return super()._step(tensordict)

    def base_distance(self) -> float:
        xy, _ = self.robot.base_pose()
        return float(np.linalg.norm(self.ep.target[:2] - xy))

    def command(self, action):
        level = self.ep.level
        if level == NAVIGATION:
            base, arm = self.ep.action_nav, STILL
        elif level == MANIPULATION:
            base, arm = STILL, arm_action(self.ep.action_man)
        else:
            base, arm = action[:3], action[3:]
        self.robot.command_base(base)
        self.robot.command_arm(arm)

    def score(self):
        rew, ep = self.cfg["reward"], self.ep
        ep.reward_man, reached, ee_collided = self.manipulation_reward()
        base_distance = self.base_distance()
        base_collided = self.robot.body_touches_table()
        wander = base_distance > rew["wander_distance"]
        ep.reward_nav = _case_reward(((base_collided, rew["collision_penalty"]),   # eq. (12)
                                      (wander, rew["wander_penalty"])),
                                     ep.previous_base_distance, base_distance)
        ep.previous_base_distance = base_distance
        ee = self.robot.ee()
        ep.ee_length += float(np.linalg.norm(ee - ep.last_ee))
        ep.last_ee = ee
        penalty = rew["collision_penalty"] if base_collided and not ee_collided else \
            rew["wander_penalty"] if wander else 0.0
        ep.collision = ee_collided or base_collided
        return ep.reward_man + penalty, reached, reached or ep.collision or wander

    def observe(self):
        robot, ep = self.robot, self.ep
        target = ep.target
        xy, yaw = robot.base_pose()
        twist, ee, q = robot.base_twist(), robot.ee(), robot.arm_q()
        to_target = target[:2] - xy
        distance = float(np.linalg.norm(to_target))
        heading = wrap_angle(math.atan2(to_target[1], to_target[0]) - yaw)
        obs_nav = np.concatenate([[distance / self.cfg["reward"]["look_ahead"], heading], twist])
        obs_high = np.concatenate([[distance, heading], twist, ee, target[:2]])
        ee_base = np.concatenate([to_base_frame(ee[:2], xy, yaw), ee[2:]])
        obs_man = np.concatenate([q, ee_base, to_base_frame(target[:2], xy, yaw)])
        return {"observation": np.concatenate([obs_high, q]), "obs_high": obs_high,
                "obs_nav": obs_nav, "obs_man": obs_man, "reward_nav": ep.reward_nav,
                "reward_man": ep.reward_man, "level": ep.level, "action_nav": ep.action_nav,
                "action_man": ep.action_man, "reached": self.reached(),
                "final_error": self.ee_distance(), "ee_trajectory_length": ep.ee_length,
                "collision": ep.collision}


TASKS = {"navigation": NavigationTask, "navigation_active4": NavigationTask,
         "navigation_active8": NavigationTask, "manipulation": ArmReachTask,
         "manipulation_velocity": ArmReachTask, "whole_body": WholeBodyTask}


def check(cfg) -> None:
    cfg = plain(cfg)
    if cfg["name"] not in TASKS:
        raise TaskConfigError(f"unknown kelo task {cfg['name']!r}; valid: {', '.join(TASKS)}")
    for key, valid in (("base_control", BASE_CONTROLS), ("arm_control", ARM_CONTROLS)):
        if cfg[key] not in valid:
            raise TaskConfigError(f"task.{key}={cfg[key]!r} is not one of {', '.join(valid)}")
    if not cfg["name"].startswith("navigation") and cfg["base_control"] != "passive":
        raise TaskConfigError(f"kelo/{cfg['name']} drives the base by twist only: "
                              f"task.base_control must be passive (active wheel control is a "
                              f"navigation setting, Table IV)")


def info(cfg: dict):
    return default_info(cfg, OBS_MODES, cases=tuple(cfg.get("eval_cases") or {}),
                        trace_columns=TRACE_COLUMNS)


def make(cfg, seed: int, evaluation: bool = False):
    cfg = plain(cfg)
    return TASKS[cfg["name"]](cfg, seed=seed, evaluation=evaluation)
