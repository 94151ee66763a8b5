"""Robosuite tasks as PSL used them (`robosuite/<name>`): Panda, OSC_POSE end-effector control, the
dense `reward_shaping` rewards, 20 Hz control, horizon 500 (robosuite's benchmark setting,
Zhu et al. 2020, §6). Plans (stage order) are the PSL appendix's, §G.1, read from
conf/psl/plans/robosuite.yaml (tasks.psl.plans).

`pick_place_can_bread` and `pick_place_cereal_milk` are the two-object PickPlace subsets PSL
evaluates; upstream 1.5.2 offers one object or all four, so `PickPlaceSubset` clears the other
two from the workspace at each reset, as upstream's own single-object mode does.
"""
from __future__ import annotations

import copy
import logging
from dataclasses import dataclass, field

import numpy as np

# robosuite warns at import (no private macro file, optional packages) and at every make (controller
# parts a single arm lacks); none of it concerns these tasks, and bad input must stay one line.
logging.disable(logging.WARNING)
import robosuite

logging.disable(logging.NOTSET)
logging.getLogger("robosuite_logs").setLevel(logging.ERROR)
from robosuite.controllers import load_composite_controller_config
from robosuite.environments.manipulation.pick_place import PickPlace
from robosuite.models.base import MujocoXML
from robosuite.utils.binding_utils import MjSim

from tasks.manipulation import (  # noqa: F401  (OBS_MODES, info: this family's, shared)
    OBS_MODES,
    Scene,
    check_task,
    clip_unit,
    compile_xml,
    free_body_poses,
    info,
    make_env,
    pose,
)
from tasks.psl import plans

# robosuite compiles the same MJCF for every env of a task (the robot's model alone, then the
# scene: 0.8-1.3 s each), and offers no hook for a compiled model: its two compile calls take
# tasks.manipulation's compile-once copies instead (the XML is the same string, so the model is).
MjSim.from_xml_string = classmethod(lambda cls, xml: cls(compile_xml(xml)))
_get_model = MujocoXML.get_model
MujocoXML.get_model = lambda self, mode="mujoco": (compile_xml(self.get_xml()) if mode == "mujoco"
                                                   else _get_model(self, mode))


class PickPlaceSubset(PickPlace):
    """PickPlace with some of its four objects (each into its own bin); the others are moved out
    of the scene at reset. Reward and success count only the chosen objects."""

    def __init__(self, objects=("can", "bread"), **kwargs):
        self.chosen = tuple(name.lower() for name in objects)
        super().__init__(single_object_mode=0, **kwargs)

    def _chosen_mask(self) -> np.ndarray:
        return np.array([obj.name.lower() in self.chosen for obj in self.objects])

    def _reset_internal(self):
        super()._reset_internal()
        self.clear_objects([obj.name for obj in self.objects
                            if obj.name.lower() not in self.chosen])
        for index, sensors in self.object_id_to_sensors.items():
            for name in sensors:
                self._observables[name].set_enabled(bool(self._chosen_mask()[index]))
                self._observables[name].set_active(bool(self._chosen_mask()[index]))

    def _check_success(self):
        super()._check_success()
        return bool(self.objects_in_bins[self._chosen_mask()].all())

    def reward(self, action=None):
        self._check_success()
        reward = float(np.sum(self.objects_in_bins[self._chosen_mask()]))
        if self.reward_shaping:
            reward += max(self.staged_rewards())
        if self.reward_scale is not None:
            reward *= self.reward_scale / len(self.chosen)
        return reward


# The cameras of robosuite's single-arm scenes (the robot's two, then the arena's); PickPlace's
# bins arena has no sideview.
CAMERAS = ("robot0_eye_in_hand", "robot0_robotview", "frontview", "birdview", "agentview",
           "sideview")
BINS_CAMERAS = tuple(name for name in CAMERAS if name != "sideview")


@dataclass(frozen=True)
class Task:
    env: str                                  # robosuite environment class
    kwargs: dict = field(default_factory=dict)
    cameras: tuple = CAMERAS                  # its scene's
    # The plan, (operator, object) stages of PSL appendix §G, is data: tasks.psl.plans.stages.


TASKS = {
    "lift": Task("Lift"),
    "door": Task("Door"),
    "pick_place_can": Task("PickPlaceCan", cameras=BINS_CAMERAS),
    "pick_place_milk": Task("PickPlaceMilk", cameras=BINS_CAMERAS),
    "pick_place_cereal": Task("PickPlaceCereal", cameras=BINS_CAMERAS),
    "pick_place_bread": Task("PickPlaceBread", cameras=BINS_CAMERAS),
    "pick_place_can_bread": Task("PickPlaceSubset", {"objects": ("can", "bread")}, BINS_CAMERAS),
    "pick_place_cereal_milk": Task("PickPlaceSubset", {"objects": ("cereal", "milk")},
                                   BINS_CAMERAS),
    # The silver nut is robosuite's RoundNut, the gold one its SquareNut.
    "nut_assembly": Task("NutAssembly"),
    "nut_assembly_round": Task("NutAssemblyRound"),
    "nut_assembly_square": Task("NutAssemblySquare"),
}


class RobosuiteScene(Scene):
    """A robosuite environment stepped by its own controller. Also the base of the Obstructed
    suite's tasks (tasks/obstructed.py), which are robosuite environments written here."""

    def __init__(self, cfg: dict, env: str, plan, kwargs: dict):
        controller = load_composite_controller_config(controller=cfg["controller"],
                                                      robot=cfg["robot"])
        self.env = robosuite.make(
            env, robots=cfg["robot"], controller_configs=controller,
            reward_shaping=cfg["reward_shaping"], control_freq=cfg["control_freq"],
            horizon=cfg["horizon"], ignore_done=True,
            # A hard reset rebuilds the model, which the renderer holds; the soft one re-samples
            # the same placements without that.
            hard_reset=False, has_renderer=False, has_offscreen_renderer=False,
            use_camera_obs=False, use_object_obs=True,
            seed=0, **kwargs)   # seeded: the first reset (in make) sets references too
        self.model, self.data = self.env.sim.model._model, self.env.sim.data._data
        low, high = self.env.action_spec
        self.action_low, self.action_high = low.astype(np.float64), high.astype(np.float64)
        self.plan = tuple(plan)
        self.stage_names = tuple(f"{operator} {target}" for operator, target in plan)
        names = [self.model.camera(i).name for i in range(self.model.ncam)]
        self.wrist_camera = next(name for name in names if name.endswith("eye_in_hand"))
        self.cameras = (self.wrist_camera, *[name for name in names if name != self.wrist_camera])
        self._obs = None
        self._objects = {obj.name.lower(): obj for obj in self.env.model.mujoco_objects}
        robot = self.env.robots[0]
        self.arm_joints = tuple(robot.robot_joints)
        self.ee_site = robot.gripper["right"].important_sites["grip_site"]
        controller = robot.part_controllers["right"]
        # OSC_POSE reads deltas in the robot base's frame, scaled by output_max at |action| = 1.
        self._osc_scale = np.asarray(controller.output_max, dtype=float)
        self._base_rotation = controller.origin_ori

    def reset(self, seed: int) -> None:
        # robosuite draws placements and joint noise from env.rng, which its samplers hold:
        # reseed it in place.
        self.env.rng.bit_generator.state = np.random.default_rng(seed).bit_generator.state
        self._obs = self.env.reset()

    def step(self, action) -> float:
        _, reward, _, _ = self.env.step(action)
        # robosuite observes the state at its last substep's start; observe the state reached, as
        # a resumed episode (which starts from a forward pass) does.
        self.env.sim.forward()
        self._obs = self.env._get_observations(force_update=True)
        return float(reward)

    def state(self) -> np.ndarray:   # robosuite's GymWrapper default keys
        return np.concatenate([self._obs["robot0_proprio-state"], self._obs["object-state"]])

    def proprio(self) -> np.ndarray:
        return self._obs["robot0_proprio-state"]

    def success(self) -> bool:
        return bool(self.env._check_success())

    def stage_flags(self) -> list[bool]:
        if len(self.plan) == 1:   # a one-stage plan ends when the task does
            return [self.success()]
        self.env._check_success()   # refreshes objects_in_bins / objects_on_pegs
        flags = []
        for operator, target in self.plan:
            if operator == "grasp":
                geoms = self._objects[target].contact_geoms
                flags.append(bool(self.env._check_grasp(self.env.robots[0].gripper, geoms)))
            else:
                flags.append(bool(self._placed()[self._index(target)]))
        return flags

    def _placed(self) -> np.ndarray:
        env = self.env
        return env.objects_in_bins if hasattr(env, "objects_in_bins") else env.objects_on_pegs

    def _index(self, target: str) -> int:
        objects = self.env.objects if hasattr(self.env, "objects_in_bins") else self.env.nuts
        return [obj.name.lower() for obj in objects].index(target)

    def objects(self) -> dict[str, np.ndarray]:
        poses = free_body_poses(self.model, self.data)
        env = self.env
        if hasattr(env, "target_bin_placements"):
            poses.update({f"bin_{obj.name.lower()}": pose(env.target_bin_placements[i])
                          for i, obj in enumerate(env.objects)})
        if hasattr(env, "peg1_body_id"):
            poses.update({f"peg_{nut.name.lower()}": pose(self.data.xpos[peg])
                          for nut, peg in zip(env.nuts, (env.peg1_body_id, env.peg2_body_id))})
        if hasattr(env, "door"):
            handle = self.model.site(env.door.important_sites["handle"]).id
            poses["door_handle"] = pose(self.data.site_xpos[handle])
            poses["door_hinge"] = pose([self.data.qpos[env.hinge_qpos_addr], 0, 0])  # angle, rad
        return poses

    def arm_action(self, position_error, rotation_error, gripper) -> np.ndarray:
        to_base = self._base_rotation.T
        delta = np.concatenate([to_base @ position_error, to_base @ rotation_error])
        return np.append(clip_unit(delta / self._osc_scale), gripper)

    def after_teleport(self) -> None:
        for robot in self.env.robots:
            for controller in robot.part_controllers.values():
                controller.update(force=True)
                controller.reset_goal()
        self._obs = self.env._get_observations(force_update=True)

    def extra_state(self) -> dict:
        # A gripper's command ramps over steps.
        grippers = [gripper.current_action.copy() for gripper in self._grippers()]
        # Controllers keep their reset-time references (OSC's nullspace target is the initial
        # joints).
        controllers = [{k: copy.deepcopy(v) for k, v in vars(controller).items()
                        if isinstance(v, (np.ndarray, bool))} for controller in self._controllers()]
        # Reset moves target markers by editing the model (body_pos): the model's poses are state.
        return {"rng": self.env.rng.bit_generator.state, "timestep": self.env.timestep,
                "cur_time": self.env.cur_time, "body_pos": self.model.body_pos.copy(),
                "body_quat": self.model.body_quat.copy(), "grippers": grippers,
                "controllers": controllers}

    def set_extra_state(self, state: dict) -> None:
        self.env.rng.bit_generator.state = state["rng"]
        self.env.timestep, self.env.cur_time = state["timestep"], state["cur_time"]
        self.model.body_pos[:], self.model.body_quat[:] = state["body_pos"], state["body_quat"]
        for gripper, command in zip(self._grippers(), state["grippers"]):
            gripper.current_action = command
        for controller, fields in zip(self._controllers(), state["controllers"]):
            vars(controller).update(fields)
        self.env.sim.forward()
        self._obs = self.env._get_observations(force_update=True)

    def _grippers(self) -> list:
        return [gripper for robot in self.env.robots for gripper in robot.gripper.values()]

    def _controllers(self) -> list:
        return [controller for robot in self.env.robots
                for controller in robot.part_controllers.values()]


def check(cfg) -> None:
    task = TASKS.get(cfg["name"])
    check_task(cfg, "robosuite", "robosuite", TASKS, task.cameras if task else CAMERAS)


def make_args(name: str) -> tuple:
    """RobosuiteScene's arguments after the config: environment class, plan, its kwargs."""
    task = TASKS[name]
    return task.env, plans.stages("robosuite", name), task.kwargs


def make(cfg, seed: int, evaluation: bool = False):
    return make_env(lambda cfg: RobosuiteScene(cfg, *make_args(cfg["name"])), cfg, seed, evaluation)
