"""PSL's Sequencing module (appendix §D.2): from the two calibrated RGB-D views to the robot at
the next stage's region. Perceive (segmented point clouds, `tasks.psl.perception`), choose the
end-effector target for the stage's operator, solve IK, plan a joint-space path around the scene's
points (`tasks.psl.planning`, OMPL), and execute it: `seq.mode=teleport` sets the joints to the
path's end (the official code's fast mode), `seq.mode=plan` tracks the path's waypoints with the
suite's own end-effector controller, counting its steps and any contact with the scene.
"""
from __future__ import annotations

import copy
import itertools
import time

import mujoco
import numpy as np
from scipy.spatial import cKDTree

from tasks import TaskConfigError, render
from tasks.manipulation import Scene
from tasks.psl import plan as plan_module
from tasks.psl.perception import ScenePerception, SimulatorSegmenter, View
from tasks.psl.planning import ArmKinematics, PointCloudCollision, densify, plan_path, solve_ik

UNDRAWN_GROUP = 4


def robot_bodies(model: mujoco.MjModel, arm_joints) -> list[int]:
    """Every body of the robot's kinematic tree (the root body under the world that holds the
    arm)."""
    root = model.jnt_bodyid[model.joint(arm_joints[0]).id]
    while model.body_parentid[root] != 0:
        root = model.body_parentid[root]

    def under(body):
        while body not in (root, 0):
            body = model.body_parentid[body]
        return body == root
    return [b for b in range(model.nbody) if under(b)]


def grasp_label(label: str) -> str:
    """The segmenter's label for the part of an object a grasp aims at (`grasp_part`)."""
    return f"{label} (grasp)"


def object_geoms(model: mujoco.MjModel, grounding: dict, key: str = "part") -> list[int]:
    """The geoms a label's pixels come from: every geom of its bodies, or with `part: {site,
    radius}` only those of its bodies within `radius` of the site, both taken in the body's own
    frame (the model's geometry, not the scene's state): a handle that is a geom of its door.
    `key="grasp_part"`: the part a grasp aims at, where the object is grasped by one part and
    placed as a whole (Meta-World's wrench: by its handle, its ring over the peg)."""
    bodies = [model.body(name).id for name in grounding["bodies"]]
    geoms = [g for g in range(model.ngeom) if model.geom_bodyid[g] in bodies]
    part = grounding.get(key)
    if part:
        site = model.site(part["site"])
        geoms = [g for g in geoms if model.geom_bodyid[g] == site.bodyid[0]
                 and np.linalg.norm(model.geom_pos[g] - site.pos) <= float(part["radius"])]
        if not geoms:
            raise TaskConfigError(f"no geom of {grounding['bodies']} within {part['radius']} m "
                                  f"of site {part['site']}")
    return geoms


class Snapshot:
    """One moment's two views and what was estimated from them, each object at most once."""

    def __init__(self, perception: ScenePerception, views: list[View]):
        self.perception, self.views, self._points = perception, views, {}

    def points(self, label: str) -> np.ndarray:
        if label not in self._points:
            self._points[label] = self.perception.object_points(self.views, label)
        return self._points[label]

    def position(self, label: str | None) -> np.ndarray | None:
        if label is None:
            return None
        points = self.points(label)
        return points.mean(axis=0) if len(points) else None


class Sequencer:
    """The Sequencing module (§D.2) over one scene: perceive, choose the stage's end-effector
    target, solve IK, plan in joint space against the scene's point cloud, execute."""

    def __init__(self, scene: Scene, cfg: dict, grounding: dict[str, dict]):
        seq, model = cfg["seq"], scene.model
        self.scene, self.seq, self.grounding = scene, seq, grounding
        self.cameras_names = list(cfg["fixed_cameras"][:2])   # §D.2: two calibrated views
        self.robot_body_ids = robot_bodies(model, scene.arm_joints)
        self.view_model = _robot_drawn_by_collision_geometry(model, self.robot_body_ids)
        self.view_data = mujoco.MjData(self.view_model)
        self.cameras = render.Cameras(self.view_model, self.view_data, self.cameras_names,
                                      int(seq["camera_size"]), cfg["render"], depth=True,
                                      segmentation=True)
        # The segmenter works on geoms, so that a label can be part of a body (a door's handle).
        geoms = [f"geom {g}" for g in range(model.ngeom)]
        on_robot = np.flatnonzero(np.isin(model.geom_bodyid, self.robot_body_ids))
        labels = {label: [geoms[g] for g in object_geoms(model, g)]
                  for label, g in grounding.items()}
        labels.update({grasp_label(label): [geoms[g] for g in object_geoms(model, g, "grasp_part")]
                       for label, g in grounding.items() if "grasp_part" in g})
        segmenter = SimulatorSegmenter(geoms, labels, robot_bodies=[geoms[g] for g in on_robot])
        low, high = cfg["workspace"]
        self.perception = ScenePerception(segmenter, np.asarray(low, float),
                                          np.asarray(high, float))
        self.ee_site = model.site(scene.ee_site).id
        self.kinematics = ArmKinematics(model, list(scene.arm_joints),
                                        model.site(self.ee_site).name)
        # The end effector's orientation at the first reset: "gripper down"; and the one the last
        # grasp was approached with, which a held object is carried in.
        self.home_rotation = self.grasp_rotation = None
        robot = np.zeros(model.nbody, bool)
        robot[self.robot_body_ids] = True
        self._robot_geom = robot[model.geom_bodyid]

    # ------------------------------------------------------------------------------- perceive
    def snapshot(self) -> Snapshot:
        """The two views now: the scene's state copied onto the viewing model, then rendered."""
        model, data, view = self.scene.model, self.scene.data, self.view_data
        view.qpos[:], view.mocap_pos[:] = data.qpos, data.mocap_pos
        view.mocap_quat[:] = data.mocap_quat
        # Some suites move fixed bodies at reset (robosuite's target markers): the model's poses
        # too.
        self.view_model.body_pos[:], self.view_model.body_quat[:] = model.body_pos, model.body_quat
        mujoco.mj_kinematics(self.view_model, view)
        mujoco.mj_camlight(self.view_model, view)
        views = []
        for name in self.cameras_names:
            depth, segmentation = self.cameras.depth_and_segmentation(name, per="geom")
            views.append(View(name=name, depth=depth[0], segmentation=segmentation[0],
                              K=self.cameras.intrinsics(name), pose=self.cameras.pose(name)))
        return Snapshot(self.perception, views)

    def arm_q(self) -> np.ndarray:
        model, data = self.scene.model, self.scene.data
        return np.array([data.qpos[model.joint(j).qposadr[0]] for j in self.scene.arm_joints])

    def ee_position(self) -> np.ndarray:
        return self.scene.data.site_xpos[self.ee_site].copy()

    # ----------------------------------------------------------------------------- the target
    def aim(self, stage: plan_module.Stage) -> str:
        """The label a stage aims at: a grasp at its object's grasp part, if it has one."""
        if stage.operator == "grasp" and "grasp_part" in self.grounding[stage.object]:
            return grasp_label(stage.object)
        return stage.object

    def toward_robot(self, where: np.ndarray) -> np.ndarray:
        """The unit vector in xy from `where` toward the robot's base."""
        base = self.scene.data.xpos[self.robot_body_ids[0]]
        toward = (base - where) * [1.0, 1.0, 0.0]
        return toward / max(np.linalg.norm(toward), 1e-9)

    def place_point(self, stage: plan_module.Stage, seen: Snapshot) -> np.ndarray | None:
        """Where a place stage puts the held object: its target's estimated centre, moved
        `reach_in` m toward the robot where the plan data says so (a target region at the edge of
        the arm's gripper-down reach)."""
        where = seen.position(stage.object)
        reach_in = float(self.grounding[stage.object].get("reach_in", 0.0))
        if where is None or not reach_in:
            return where
        return where + reach_in * self.toward_robot(where)

    def target_position(self, stage: plan_module.Stage, seen: Snapshot, held: str | None,
                        back_off: float = 1.0) -> np.ndarray | None:
        """Where the end effector goes for a stage: above the object to grasp, above the target
        region with the held object hanging over it, or beside the handle/knob to act on;
        `back_off` scales the distance kept from the object (when the first pose collides)."""
        where = (self.place_point(stage, seen) if stage.operator == "place"
                 else seen.position(self.aim(stage)))
        if where is None:
            return None
        seq, grounding = self.seq, self.grounding[stage.object]
        if stage.operator == "grasp":   # an object's own height over it, if its data has one
            height = grounding.get("approach_height", seq["approach_height"])
            return where + [0.0, 0.0, back_off * float(height)]
        if stage.operator == "place":   # likewise a target's
            hanging = np.zeros(3)
            if held is not None:
                carried = seen.position(held)
                if carried is not None:
                    hanging = self.ee_position() - carried
            height = grounding.get("approach_height", seq["place_height"])
            return where + [0.0, 0.0, back_off * float(height)] + hanging
        # push / open / close / turn: stand off from the part, on the robot's side of it.
        return where + back_off * seq["standoff"] * self.toward_robot(where)

    # ------------------------------------------------------------------------------- the move
    def go_to(self, stage: plan_module.Stage, held: str | None, rng: np.random.Generator) -> dict:
        """Move the robot to the stage's region. Returns what happened: ok, reason, steps taken
        through the controller, collision checks, and the time of each phase."""
        times, out = {}, {"ok": False, "reason": "", "steps": 0, "checks": 0, "contacts": 0}
        clock = time.perf_counter()
        seen = self.snapshot()
        carried = [held] if held else []
        scene_points = self.perception.scene_points(seen.views, exclude=tuple(carried))
        self.kinematics.sync(self.scene.data)
        self.kinematics.detach()
        if held:
            held_points = seen.points(held)
            if len(held_points):
                self.kinematics.attach(held_points)
        times["perception_s"] = time.perf_counter() - clock
        out["times"] = times
        if seen.position(stage.object) is None:
            out["reason"] = f"{stage.object!r} not seen"
            return out
        # Everything below starts where the planner will: past a soft joint stop, the points the
        # arm touches there, not those it touched a few mrad away, must be dropped for it to leave.
        q_start = self.kinematics.inside(self.arm_q())
        margin = self.seq["margin"]
        checker = PointCloudCollision(_untouched(scene_points, self.kinematics, q_start, margin),
                                      margin=margin)

        def valid(q):
            centres, radii = self.kinematics.spheres(q)
            return not checker.collides(centres, radii)

        clock = time.perf_counter()
        q_goal = None
        # The hand's orientation, "gripper down", then turned about the vertical by each of the
        # object's `grasp_yaws` (deg), if its data has them: Panda's 20 cm-wide hand fits beside
        # robosuite's door panel only turned. A held object is carried as it was grasped.
        if held:
            rotations = [self.grasp_rotation]
        else:
            yaws = [0.0, *self.grounding[stage.object].get("grasp_yaws", ())]
            rotations = [_about_vertical(yaw) @ self.home_rotation for yaw in yaws]
        # Each orientation at every back-off, nearest first; farther if that one collides.
        for rotation, back_off in itertools.product(rotations, self.seq["back_off"]):
            target = self.target_position(stage, seen, held, back_off)
            q_goal = solve_ik(self.kinematics, target, rotation, q_start, rng, valid=valid)
            if q_goal is not None:
                break
        times["ik_s"] = time.perf_counter() - clock
        if q_goal is None:
            out["reason"] = "no collision-free IK solution"
            return out
        if stage.operator == "grasp":
            self.grasp_rotation = rotation
        clock = time.perf_counter()
        result = plan_path(self.kinematics, valid, q_start, q_goal,
                           max_checks=int(self.seq["max_checks"]), planner=self.seq["planner"],
                           seed=int(rng.integers(2**31)))
        times["planning_s"] = time.perf_counter() - clock
        out["checks"], out["plan_status"] = result.checks, result.status
        if result.path is None:
            out["reason"] = f"motion planning {result.status}"
            return out
        clock = time.perf_counter()
        bodies = [b for label in carried for b in self.grounding[label]["bodies"]]
        if self.seq["mode"] == "teleport":
            self.scene.teleport(q_goal, carried=tuple(bodies))
        else:
            out["steps"], out["contacts"] = self._follow(result.path, gripper=1.0 if held else -1.0,
                                                         carried=bodies)
        times["execution_s"] = time.perf_counter() - clock
        out["ok"] = True
        return out

    def _follow(self, path, gripper: float, carried) -> tuple[int, int]:
        """Track the path's waypoints with the suite's end-effector controller; count the steps
        and those in which the robot touched anything but itself and what it holds."""
        seq, steps, contacts = self.seq, 0, 0
        allowed = {self.scene.model.body(name).id for name in carried}
        for q in densify(path, float(seq["waypoint_step"])):
            goal, goal_rotation = self.kinematics.fk(q)
            for _ in range(int(seq["steps_per_waypoint"])):
                data = self.scene.data
                error = goal - data.site_xpos[self.ee_site]
                if np.linalg.norm(error) < float(seq["waypoint_tolerance"]):
                    break
                hand = data.site_xmat[self.ee_site].reshape(3, 3)
                rotation = _rotation_error(goal_rotation, hand)
                self.scene.step(self.scene.arm_action(error, rotation, gripper))
                steps += 1
                contacts += self._touching(allowed)
        return steps, contacts

    def _touching(self, allowed: set[int]) -> bool:
        data, model = self.scene.data, self.scene.model
        for contact in data.contact[:data.ncon]:
            robot1, robot2 = self._robot_geom[contact.geom1], self._robot_geom[contact.geom2]
            if robot1 == robot2:
                continue
            other = contact.geom2 if robot1 else contact.geom1
            if model.geom_bodyid[other] not in allowed:
                return True
        return False


def _robot_drawn_by_collision_geometry(model: mujoco.MjModel, robot: list[int]) -> mujoco.MjModel:
    """A copy of the model for the Sequencing views in which the robot is drawn by its collision
    geometry instead of its visual meshes. Its pixels are only masked out of the cloud, so what
    matters of it is what it hides; on a CPU rasterizer the robot's meshes are most of a frame's
    cost (robosuite's Panda: 168k of the scene's 182k faces)."""
    view = copy.deepcopy(model)
    on_robot = np.isin(view.geom_bodyid, robot)
    collides = (view.geom_contype != 0) | (view.geom_conaffinity != 0)
    view.geom_group[on_robot & ~collides] = UNDRAWN_GROUP
    view.geom_group[on_robot & collides] = 0
    view.geom_rgba[on_robot & collides, 3] = 1.0
    return view


def _about_vertical(degrees: float) -> np.ndarray:
    angle = np.deg2rad(degrees)
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _untouched(points: np.ndarray, kinematics, q, margin: float) -> np.ndarray:
    """The scene's points minus those the robot already touches where it stands (the surface
    under the gripper, the object in its hand): the planner must be able to leave."""
    if not len(points):
        return points
    centres, radii = kinematics.spheres(q)
    tree = cKDTree(points)
    touching = set()
    for centre, radius in zip(centres, radii):
        touching.update(tree.query_ball_point(centre, radius + margin))
    keep = np.ones(len(points), bool)
    keep[list(touching)] = False
    return points[keep]


def _rotation_error(goal: np.ndarray, current: np.ndarray) -> np.ndarray:
    """Axis-angle (world) that turns `current` into `goal`."""
    quat_goal, quat_now, error = np.empty(4), np.empty(4), np.empty(3)
    mujoco.mju_mat2Quat(quat_goal, goal.reshape(-1))
    mujoco.mju_mat2Quat(quat_now, current.reshape(-1))
    mujoco.mju_subQuat(error, quat_goal, quat_now)   # in the current frame
    return current @ error
