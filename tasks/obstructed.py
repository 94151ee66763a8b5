"""The Obstructed suite (`obstructed/lift|push|assembly`; Yamada et al. 2021, PSL appendix §F.2),
rebuilt on robosuite's Sawyer (MoPA-RL's originals need mujoco-py): robosuite environments with
their obstacles written here as MJCF, stepped by the same `RobosuiteScene` as robosuite's tasks
(OSC_POSE, 20 Hz). Every step reports `obstacle_contacts`: the steps of the episode in which the
robot (or what it holds) touched an obstacle.

- lift: a can inside a tall wooden bin (walls 0.15 m, the can 0.09 m); success is the can
  lifted clear of the walls with the robot never having touched them.
- push: a block to a goal 15 cm ahead of it, into a channel between two walls 0.15 m high: the
  gripper fits between them; the arm's upper links must be kept clear of them.
- assembly: a table leg already held (fixed in the gripper), into the one empty hole of a table
  top, past the two legs already standing in the other holes and a wall between start and hole.
"""
from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np

# isort: off
from tasks.robosuite import CAMERAS, RobosuiteScene  # first: it imports robosuite quietly
from robosuite.environments.manipulation.manipulation_env import ManipulationEnv
from robosuite.models.arenas import TableArena
from robosuite.models.objects import BoxObject, CylinderObject
from robosuite.models.tasks import ManipulationTask
from robosuite.utils.mjcf_utils import find_elements
from robosuite.utils.observables import Observable, sensor
from robosuite.utils.placement_samplers import UniformRandomSampler
# isort: on

from tasks.manipulation import OBS_MODES, check_task, info, make_env  # noqa: F401  (shared)
from tasks.psl import plans

TABLE_TOP = 0.8   # m: robosuite's table_offset height
# Collision bits: obstacles collide with everything (1) and with the held leg (2); the leg, fixed
# in the gripper, only with obstacles, so that it never fights the fingers holding it.
OBSTACLE_COLLISION = 'contype="3" conaffinity="3"'
LEG_COLLISION = 'contype="2" conaffinity="2"'


def _box(name: str, pos, size, rgba="0.55 0.35 0.2 1") -> str:
    """A fixed box obstacle: collision and visual in one geom, named `obstacle_*` for contacts."""
    return (f'<geom name="obstacle_{name}" type="box" pos="{" ".join(map(str, pos))}" '
            f'size="{" ".join(map(str, size))}" rgba="{rgba}" group="1" {OBSTACLE_COLLISION}/>')


def _cylinder(name: str, pos, radius, half_length, rgba="0.8 0.8 0.8 1") -> str:
    return (f'<geom name="obstacle_{name}" type="cylinder" pos="{" ".join(map(str, pos))}" '
            f'size="{radius} {half_length}" rgba="{rgba}" group="1" {OBSTACLE_COLLISION}/>')


class ObstructedEnv(ManipulationEnv):
    """A Sawyer at a table, one task object, fixed obstacles. Subclasses give the object, the
    obstacles' MJCF, the object's start range, the reward and the success test."""

    table_full_size = (0.8, 0.8, 0.05)
    object_x_range = (-0.02, 0.02)
    object_y_range = (-0.02, 0.02)

    def __init__(self, robots, reward_shaping=True, use_object_obs=True, **kwargs):
        self.reward_shaping, self.use_object_obs = reward_shaping, use_object_obs
        self.table_offset = np.array([0.0, 0.0, TABLE_TOP])
        self.placement_initializer = None
        self.contact_steps = 0
        super().__init__(robots=robots, gripper_types="default", **kwargs)

    # --------------------------------------------------------------------- what subclasses give
    def _make_object(self):
        raise NotImplementedError

    def obstacle_mjcf(self) -> list[str]:
        raise NotImplementedError

    def reward(self, action=None) -> float:
        raise NotImplementedError

    def _check_success(self) -> bool:
        raise NotImplementedError

    # ------------------------------------------------------------------------------- the model
    def _load_model(self):
        super()._load_model()
        robot = self.robots[0]
        base = robot.robot_model.base_xpos_offset["table"](self.table_full_size[0])
        robot.robot_model.set_base_xpos(base)
        arena = TableArena(table_full_size=self.table_full_size, table_offset=self.table_offset)
        arena.set_origin([0, 0, 0])
        obstacles = ET.fromstring(f'<body name="obstacles" pos="0 0 {TABLE_TOP}">'
                                  f'{"".join(self.obstacle_mjcf())}</body>')
        arena.worldbody.append(obstacles)
        self.object = self._make_object()
        self._attach_to_hand(robot)
        objects = [self.object] if self.object is not None else []
        if objects:
            self.placement_initializer = UniformRandomSampler(
                name="ObjectSampler", mujoco_objects=objects, x_range=self.object_x_range,
                y_range=self.object_y_range, rotation=None, ensure_object_boundary_in_range=False,
                ensure_valid_placement=False, reference_pos=self.table_offset, z_offset=0.002,
                rng=self.rng)
        self.model = ManipulationTask(mujoco_arena=arena, mujoco_robots=[robot.robot_model],
                                      mujoco_objects=objects)

    def _attach_to_hand(self, robot) -> None:
        """A body to fix in the gripper (assembly's table leg); none by default."""

    def _setup_references(self):
        super()._setup_references()
        model = self.sim.model
        self.object_body_id = (model.body_name2id(self.object.root_body)
                               if self.object is not None else None)
        names = [model.geom_id2name(i) or "" for i in range(model.ngeom)]
        self.obstacle_geoms = {i for i, name in enumerate(names) if name.startswith("obstacle_")}
        robot_prefixes = ("robot0_", "gripper0_", "leg")
        self.robot_geoms = {i for i, name in enumerate(names) if name.startswith(robot_prefixes)
                            or model.body_id2name(model.geom_bodyid[i]).startswith(robot_prefixes)}

    def _setup_observables(self):
        observables = super()._setup_observables()

        @sensor(modality="object")
        def object_pose(obs_cache):
            return self._object_pose()

        @sensor(modality="object")
        def gripper_to_object(obs_cache):
            return self._object_pose()[:3] - self._eef_position()

        for fn in (object_pose, gripper_to_object):
            observables[fn.__name__] = Observable(name=fn.__name__, sensor=fn,
                                                  sampling_rate=self.control_freq)
        return observables

    def _object_pose(self) -> np.ndarray:
        body = self.object_body_id
        return np.concatenate([self.sim.data.body_xpos[body], self.sim.data.body_xquat[body]])

    def _reset_internal(self):
        super()._reset_internal()
        self.contact_steps = 0
        if self.placement_initializer is not None:
            for position, quat, obj in self.placement_initializer.sample().values():
                self.sim.data.set_joint_qpos(obj.joints[0], np.concatenate([position, quat]))

    def _post_action(self, action):
        reward, done, step_info = super()._post_action(action)
        self.contact_steps += int(self.touching_obstacle())
        return reward, done, step_info

    def touching_obstacle(self) -> bool:
        contacts = self.sim.data.contact[: self.sim.data.ncon]
        return any({c.geom1, c.geom2} & self.obstacle_geoms
                   and {c.geom1, c.geom2} & self.robot_geoms for c in contacts)

    def _eef_position(self) -> np.ndarray:
        return self.sim.data.site_xpos[self.robots[0].eef_site_id["right"]]

    def _gripper_distance(self, point) -> float:
        return float(np.linalg.norm(self._eef_position() - point))


class ObstructedLift(ObstructedEnv):
    """A can in a tall bin (walls 0.15 m high around a 0.3 m square, the can 0.09 m tall): reach
    over the walls, grasp, lift clear without touching them."""

    wall_height = 0.15

    def _make_object(self):
        return CylinderObject(name="can", size=[0.02, 0.045], rgba=[0.8, 0.1, 0.1, 1],
                              friction=[1.0, 0.005, 0.0001], density=300)

    def obstacle_mjcf(self):
        half, h, t = 0.15, self.wall_height / 2, 0.01
        return [_box("wall_front", (half, 0, h), (t, half + t, h)),
                _box("wall_back", (-half, 0, h), (t, half + t, h)),
                _box("wall_left", (0, half, h), (half, t, h)),
                _box("wall_right", (0, -half, h), (half, t, h))]

    def _lifted_clear(self) -> bool:
        can_bottom = self.sim.data.body_xpos[self.object_body_id][2] - 0.045
        return can_bottom > TABLE_TOP + self.wall_height + 0.01

    def reward(self, action=None):   # robosuite Lift's shaping, to the wall tops
        if self._check_success():
            return 2.25
        if not self.reward_shaping:
            return 0.0
        reach = 1 - np.tanh(10.0 * self._gripper_distance(self._object_pose()[:3]))
        grasped = self._check_grasp(gripper=self.robots[0].gripper, object_geoms=self.object)
        height = self.sim.data.body_xpos[self.object_body_id][2] - TABLE_TOP - 0.045
        lift = 0.25 + np.clip(height / self.wall_height, 0, 1) if grasped else 0.0
        return float(reach + lift)

    def _check_success(self):
        return self._lifted_clear() and self.contact_steps == 0


class ObstructedPush(ObstructedEnv):
    """A block pushed 15 cm, into a channel between two walls 0.15 m high and 20 cm apart, to a
    goal inside it: the gripper fits between the walls, the arm's upper links must stay above."""

    object_x_range = (-0.08, -0.06)

    def _make_object(self):
        return BoxObject(name="block", size=[0.02, 0.02, 0.02], rgba=[0.1, 0.6, 0.1, 1],
                         density=200)

    def obstacle_mjcf(self):
        return [_box("wall_left", (0.1, 0.12, 0.075), (0.12, 0.02, 0.075)),
                _box("wall_right", (0.1, -0.12, 0.075), (0.12, 0.02, 0.075)),
                ('<site name="push_goal" pos="0.08 0 0.001" size="0.03 0.001" type="cylinder" '
                 'rgba="0 0.8 0 0.4"/>')]

    def goal(self) -> np.ndarray:
        site = self.sim.model.site_name2id("push_goal")
        return self.sim.data.site_xpos[site]

    def _block_to_goal(self) -> float:
        return float(np.linalg.norm(self._object_pose()[:2] - self.goal()[:2]))

    def reward(self, action=None):
        if self._check_success():
            return 2.0
        if not self.reward_shaping:
            return 0.0
        # Reach a point behind the block (on the side away from the goal), then push it.
        block = self._object_pose()[:3]
        behind = block - np.array([0.04, 0.0, 0.0])
        reach = 1 - np.tanh(10.0 * self._gripper_distance(behind))
        push = 1 - np.tanh(10.0 * self._block_to_goal())
        return float(0.5 * reach + push)

    def _check_success(self):
        return self._block_to_goal() < 0.03


class ObstructedAssembly(ObstructedEnv):
    """A table top (0.3 m square plate, 4 cm thick) with three legs standing at three corners;
    the held leg goes into the hole at the fourth, behind a wall."""

    hole = np.array([0.08, -0.08])   # the empty hole, table frame
    hole_half = 0.022                # square hole, m
    plate_top = 0.04

    def _make_object(self):
        return None   # the leg is part of the hand (see _attach_to_hand)

    def _attach_to_hand(self, robot) -> None:
        eef = find_elements(root=robot.robot_model.worldbody, tags="body",
                            attribs={"name": robot.gripper["right"].naming_prefix + "eef"},
                            return_first=True)
        leg = ET.fromstring('<body name="leg" pos="0 0 0.06">'
                            '<geom name="leg_geom" type="cylinder" size="0.015 0.06" '
                            f'rgba="0.9 0.75 0.5 1" group="1" density="100" {LEG_COLLISION}/>'
                            '<site name="leg_tip" pos="0 0 0.06" size="0.005" rgba="1 0 0 1"/>'
                            '</body>')
        eef.append(leg)

    def obstacle_mjcf(self):
        x, y, h, s, hw = *self.hole, self.plate_top / 2, 0.15, self.hole_half
        plate = [  # the plate around the empty hole, as four boxes
            _box("plate_a", (0, (y - hw - s) / 2 + 0, h), (s, (y - hw + s) / 2, h)),
            _box("plate_b", (0, (y + hw + s) / 2, h), (s, (s - y - hw) / 2, h)),
            _box("plate_c", ((x - hw - s) / 2, y, h), ((x - hw + s) / 2, hw, h)),
            _box("plate_d", ((x + hw + s) / 2, y, h), ((s - x - hw) / 2, hw, h))]
        legs = [_cylinder(f"leg_{i}", (px, py, self.plate_top + 0.06), 0.015, 0.06)
                for i, (px, py) in enumerate([(-0.08, -0.08), (-0.08, 0.08), (0.08, 0.08)])]
        wall = [_box("wall", (0.0, -0.08, self.plate_top + 0.09), (0.01, 0.06, 0.09))]
        # What a camera sees down the hole: its floor, a dark patch on the table (drawn, never
        # touched), so that "the empty hole" has pixels of its own for PSL's segmenter (the hole
        # itself is the gap between the four plate boxes), and its centre a site.
        floor = [(f'<geom name="hole_floor" type="box" pos="{x} {y} 0.0005" '
                  f'size="{hw} {hw} 0.0005" rgba="0.1 0.07 0.04 1" group="1" contype="0" '
                  'conaffinity="0"/>'),
                 f'<site name="hole" pos="{x} {y} 0.0005" size="0.002" rgba="0 0 0 0"/>']
        return plate + legs + wall + floor

    def _object_pose(self) -> np.ndarray:   # the held leg's tip
        site = self.sim.model.site_name2id("leg_tip")
        return np.concatenate([self.sim.data.site_xpos[site], [1.0, 0.0, 0.0, 0.0]])

    def _tip_to_hole(self) -> np.ndarray:
        target = np.array([*self.hole, TABLE_TOP + self.plate_top - 0.02])
        return self._object_pose()[:3] - target

    def reward(self, action=None):
        if self._check_success():
            return 2.0
        if not self.reward_shaping:
            return 0.0
        offset = self._tip_to_hole()
        across = 1 - np.tanh(10.0 * np.linalg.norm(offset[:2]))
        down = 1 - np.tanh(10.0 * abs(offset[2]))
        return float(across + 0.5 * down)

    def _check_success(self):
        offset = self._tip_to_hole()
        return bool(np.linalg.norm(offset[:2]) < 0.01 and offset[2] < 0.0)


# Environment class per task; plans (PSL appendix §G.4) are data: conf/psl/plans/obstructed.yaml.
TASKS = {"lift": "ObstructedLift", "push": "ObstructedPush", "assembly": "ObstructedAssembly"}


class ObstructedScene(RobosuiteScene):
    metric_names = ("obstacle_contacts",)

    def metrics(self) -> dict[str, float]:
        return {"obstacle_contacts": float(self.env.contact_steps)}

    def objects(self) -> dict[str, np.ndarray]:
        poses = super().objects()
        poses["task_object"] = self.env._object_pose()
        if isinstance(self.env, ObstructedPush):
            poses["push_goal"] = np.concatenate([self.env.goal(), [1.0, 0.0, 0.0, 0.0]])
        if isinstance(self.env, ObstructedAssembly):
            poses["empty_hole"] = np.array([*self.env.hole, TABLE_TOP + self.env.plate_top,
                                            1.0, 0.0, 0.0, 0.0])
        return poses

    def extra_state(self) -> dict:
        return {**super().extra_state(), "contact_steps": self.env.contact_steps}

    def set_extra_state(self, state: dict) -> None:
        self.env.contact_steps = state["contact_steps"]
        super().set_extra_state(state)


def check(cfg) -> None:
    check_task(cfg, "obstructed", "obstructed", TASKS, CAMERAS)


def make_args(name: str) -> tuple:
    return TASKS[name], plans.stages("obstructed", name), {}


def make(cfg, seed: int, evaluation: bool = False):
    return make_env(lambda cfg: ObstructedScene(cfg, *make_args(cfg["name"])), cfg, seed,
                    evaluation)
