"""SayCan-style baseline (PSL appendix §E.4): the Plan and Sequencing modules of PSL with scripted
primitives in place of a learner. Run it on the PSL env with the skill-library prompt:
`task.method=psl task.obs=local_state plan.prompt=skills algo=saycan`.

Each stage's primitive reads only what PSL's env estimates from vision: the stage object's (or the
held object's) and the target's positions relative to the end effector, the stage's operator and
its step count, the metres (radians) per unit of each end-effector action (`ee_scale`) and where
the suite's controller is already heading (`controller_lead`), so one script serves every suite.
The primitives follow §E.4: a top grasp lowers the hand onto the object and closes; a place
lowers the held object onto the target and releases; push, open/close and turn are the hand-made
interaction skills the library names (push through, pull back, rotate). The affordance of every
skill is 1, as SayCan sets it for motion-planned skills.
"""
from __future__ import annotations

import numpy as np
import torch

from algos import Algorithm

OPERATORS = ("grasp", "place", "push", "open", "close", "turn")
OPEN, CLOSED = -1.0, 1.0


class SayCan(Algorithm):
    learns = False

    def __init__(self, cfg, action_spec):
        self.cfg, self.action_dim = cfg, action_spec.shape[-1]
        self.frames_per_batch = int(cfg["frames_per_batch"])
        self.phase = {}   # the running stage's phase: scripted skills are small state machines

    def act(self, td, explore: bool):
        operator = OPERATORS[int(td["stage_operator"])]
        step = int(td["stage_steps"])
        if step == 0:
            self.phase = {"name": "approach", "since": 0,
                          "start": td["object_relative"].numpy().copy()}
        move, turn, grip = getattr(self, f"_{operator}")(td["object_relative"].numpy(),
                                                           td["target_relative"].numpy(), step)
        scale = td["ee_scale"].numpy()
        action = np.zeros(self.action_dim)
        # A proportional step toward the goal, from where the controller already heads: a target
        # the hand trails (Meta-World's mocap, Kitchen's) is set `gain` of the way to the goal
        # from the hand, never further, so it cannot run away while the hand is blocked (fingers
        # on a bin's floor) and drag the hand off the object once it is free. `move` = 0 holds
        # still. Robosuite's OSC starts from the current pose each step: its lead is 0.
        lead = td["controller_lead"].numpy()
        action[:3] = (self.cfg["gain"] * move - lead) / scale[:3]
        if len(scale) > 3:
            action[3:6] = turn / scale[3:6]
        action[-1] = grip
        td["action"] = torch.as_tensor(np.clip(action, -1.0, 1.0), dtype=torch.float32)
        return td

    def _grip(self, step: int, gripper: float):
        """Hold still while the hand closes (or opens) for `grip_steps`, then lift."""
        if step - self.phase["since"] >= self.cfg["grip_steps"]:
            self._next("lift", step)
        return np.zeros(3), np.zeros(3), gripper

    def _next(self, name: str, step: int) -> None:
        self.phase.update(name=name, since=step)

    # ----------------------------------------------------------------------------- primitives
    def _grasp(self, obj, target, step):
        """Top grasp: lower the open hand onto the object's centre, close, lift."""
        cfg, phase = self.cfg, self.phase
        # The estimate is the mean of the visible (upper) surface: close a little below it.
        goal = obj - [0.0, 0.0, cfg["grasp_depth"]]
        if phase["name"] == "approach":
            reached = np.linalg.norm(goal) < cfg["reach_tolerance"]
            if reached or step - phase["since"] >= cfg["approach_steps"]:
                self._next("close", step)
            return goal, np.zeros(3), OPEN
        if phase["name"] == "close":
            return self._grip(step, CLOSED)
        return np.array([0.0, 0.0, cfg["lift_speed"]]), np.zeros(3), CLOSED

    def _place(self, held, target, step):
        """Carry the held object over the target, lower it until it is at the target, release,
        lift."""
        cfg, phase = self.cfg, self.phase
        offset = target - held
        if phase["name"] == "approach":
            over = np.linalg.norm(offset[:2]) < cfg["reach_tolerance"]
            if over or step - phase["since"] >= cfg["approach_steps"]:
                self._next("lower", step)
            return np.array([offset[0], offset[1], max(offset[2], 0.0)]), np.zeros(3), CLOSED
        if phase["name"] == "lower":
            down = offset[2] > -cfg["place_clearance"]
            if down or step - phase["since"] >= cfg["approach_steps"]:
                self._next("release", step)
            lower = np.array([offset[0], offset[1], offset[2] + cfg["place_clearance"]])
            return lower, np.zeros(3), CLOSED
        if phase["name"] == "release":
            return self._grip(step, OPEN)
        return np.array([0.0, 0.0, cfg["lift_speed"]]), np.zeros(3), OPEN

    def _push(self, obj, target, step):
        """Close the hand, move onto the part, then on through it along the approach direction."""
        direction = self.phase["start"] * [1.0, 1.0, 0.0]
        direction /= max(np.linalg.norm(direction), 1e-9)
        if self.phase["name"] == "approach":
            reached = np.linalg.norm(obj) < self.cfg["reach_tolerance"] * 2
            if reached or step - self.phase["since"] >= self.cfg["approach_steps"]:
                self._next("through", step)
            return obj, np.zeros(3), CLOSED
        return self.cfg["push_speed"] * direction, np.zeros(3), CLOSED

    def _open(self, obj, target, step):
        """Grasp the handle, then pull it back toward where the hand came from."""
        if self.phase["name"] in ("approach", "close"):
            return self._grasp(obj, target, step)
        direction = -self.phase["start"] * [1.0, 1.0, 0.0]
        direction /= max(np.linalg.norm(direction), 1e-9)
        return self.cfg["push_speed"] * direction, np.zeros(3), CLOSED

    def _close(self, obj, target, step):
        return self._push(obj, target, step)

    def _turn(self, obj, target, step):
        """Grasp the knob, then rotate the hand about the vertical (counter-clockwise)."""
        if self.phase["name"] in ("approach", "close"):
            return self._grasp(obj, target, step)
        return np.zeros(3), np.array([0.0, 0.0, self.cfg["turn_speed"]]), CLOSED

    def update(self, batch):
        return {}   # nothing to learn: the baseline's skills are hand-made


def incompatibility(observation_spec, action_spec):
    needed = {"stage_operator", "stage_steps", "object_relative", "target_relative", "ee_scale",
              "controller_lead"}
    if not needed <= set(observation_spec.keys()):
        return ("it scripts skills over PSL's estimates; run it with task.method=psl "
                "(and plan.prompt=skills)")
    return None


def build(cfg, observation_spec, action_spec, workdir=None):
    return SayCan(cfg, action_spec)
