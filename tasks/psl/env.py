"""The PSL env (`task.method=psl`): a manipulation task with Plan-Seq-Learn's Plan and Sequencing
modules in front of the learner (the appendix's Algorithm 2).

On reset, and each time a stage ends, the Sequencing module moves the robot to the next stage's
region, from vision only: the two calibrated RGB-D views -> segmented point clouds -> the target's
estimated position -> an end-effector pose for the stage's operator -> IK -> a joint-space path
around the scene's points (OMPL) -> execution (`seq.mode=plan`: through the suite's own
controller; `teleport`: joints set to the path's end, the official code's fast mode). The learner
then acts for at most `psl.stage_horizon` steps or until the stage's termination condition
holds (§D.3.1), computed from the same estimated poses; the episode ends after the last stage,
when a stage runs out of steps, or when the Sequencing module fails (`seq_failed`). Reward and
success stay the task's own; `stage_flags`/`stages_done` stay the simulator's, beside PSL's own
`stages_completed` from vision.

Observations: `task.obs=wrist` (the paper's: wrist RGB + proprio) or `task.obs=local_state`
(`observation` = proprio, the estimated stage object and target relative to the end effector,
and the stage's operator, one-hot: what a CPU learner reads).
"""
from __future__ import annotations

import mujoco
import numpy as np

from tasks import TaskConfigError
from tasks.base import box, integer, vector
from tasks.manipulation import Scene, SceneTask
from tasks.psl import plan as plan_module
from tasks.psl import plans as plan_data
from tasks.psl.sequencing import Sequencer, Snapshot
from tasks.render import descends

OPERATORS = plan_module.OPERATORS
# Episode metrics PSL adds to the task's own (summed over the episode, read at its last step).
METRICS = ("stages_reached", "stages_completed", "seq_failed", "seq_steps", "learner_steps",
           "seq_contacts")


def stage_metrics(plan_length: int) -> tuple[str, ...]:
    """Per-stage success, one 0/1 per stage of the plan (`stage_2_done`: the episode got past its
    second stage): averaged over evaluation episodes, each stage's success rate."""
    return tuple(f"stage_{k}_done" for k in range(1, plan_length + 1))


class StageMonitor:
    """§D.3.1's stage termination conditions, from the estimated poses only."""

    def __init__(self, sequencer: Sequencer, grounding: dict, cfg: dict):
        self.sequencer, self.grounding, self.psl = sequencer, grounding, cfg["psl"]
        model, kinematics = sequencer.scene.model, sequencer.kinematics
        wrist = model.jnt_bodyid[model.joint(sequencer.scene.arm_joints[-1]).id]
        below_wrist = [b for b in range(model.nbody) if b != wrist and descends(model, b, wrist)]
        self.gripper_spheres = np.isin(model.geom_bodyid[kinematics.sphere_geom], below_wrist)

    def begin(self, stage, seen: Snapshot) -> dict:
        """What a stage's check compares against: the object's pose when the stage began (and,
        for a push along a slide, where its rear face stood)."""
        position = seen.position(stage.object)
        start = {"start": None if position is None else position.tolist()}
        if stage.operator == "push" and self._slide_axis(stage) is not None:
            start["rear"] = self._rear(stage, seen)
        if self._by_principal_axis(stage):
            direction = self._principal_axis(stage, seen)
            start["axis"] = None if direction is None else direction.tolist()
        return start

    def holds(self, stage, start: dict, seen: Snapshot, held: str | None, gripper: float) -> bool:
        psl = self.psl
        operator = stage.operator
        if operator == "grasp":
            now = seen.position(stage.object)
            if now is None or start["start"] is None:
                return False
            risen = now[2] - start["start"][2] > self._threshold(stage, "lift")
            return bool(risen and gripper > 0 and self._caged(seen.points(stage.object)))
        if operator == "place":
            target, moved = self.sequencer.place_point(stage, seen), seen.position(held)
            if target is None or moved is None:
                return False
            offset = moved - target
            return bool(np.linalg.norm(offset[:2]) < float(psl["place_radius"])
                        and abs(offset[2]) < self._threshold(stage, "place_height"))
        now = seen.position(stage.object)
        if now is None or start["start"] is None:
            return False
        start_position = np.asarray(start["start"])
        if operator == "push":
            distance = self._threshold(stage, "push_distance")
            if "rear" in start:   # pushed along a slide, into something that hides its front
                rear = self._rear(stage, seen)
                return bool(rear is not None and start["rear"] is not None
                            and rear - start["rear"] > distance)
            moved = (now - start_position)[:2]
            forward = self.grounding[stage.object].get("push_direction")
            if forward is not None:   # §D.3.1: "moved by X distance forward from the start pose"
                return bool(moved @ forward / np.linalg.norm(forward) > distance)
            return bool(np.linalg.norm(moved) > distance)
        if self._by_principal_axis(stage):
            return self._turned(stage, start, seen)
        return self._articulated(stage, start_position, now)

    def _threshold(self, stage, key: str) -> float:
        """`psl.<key>`, or the stage object's own value where its plan data sets one: §D.3.1
        takes each threshold from the suite's success condition, and a last stage that ends
        before that condition holds ends its episode as a failure (Kitchen's microwave counts
        as open at 0.45 rad, not at psl.turn_angle's 0.3)."""
        return float(self.grounding[stage.object].get(key, self.psl[key]))

    def _joint(self, stage) -> int | None:
        """The id of the joint the stage's object moves on, if its data names one: the joint's
        place in the scene is the articulation's prior; its state is never read."""
        joint_name = self.grounding[stage.object].get("joint")
        return None if joint_name is None else self.sequencer.scene.model.joint(joint_name).id

    def _slide_axis(self, stage) -> np.ndarray | None:
        """The axis of the slide the stage's object moves along, if it moves on one."""
        joint, model = self._joint(stage), self.sequencer.scene.model
        if joint is None or model.jnt_type[joint] != mujoco.mjtJoint.mjJNT_SLIDE:
            return None
        return self.sequencer.scene.data.xaxis[joint].copy()

    def _rear(self, stage, seen: Snapshot) -> float | None:
        """Where the object's rear face stands along its slide (pushed towards +axis): the low
        tail of its points' projections. The points' mean would move less than the object: what
        slides into the block leaves the views (Meta-World's nail: the mean moved 0.05-0.06 m
        while the nail went 0.07-0.08 m; the rear face within 2 mm)."""
        points = seen.points(stage.object)
        if not len(points):
            return None
        return float(np.percentile(points @ self._slide_axis(stage), 2))

    def _by_principal_axis(self, stage) -> bool:
        return stage.operator == "turn" and self.grounding[stage.object].get("turn_by") == "axis"

    def _principal_axis(self, stage, seen: Snapshot) -> np.ndarray | None:
        """§D.3.1's turned condition: the principal axis of the part's points across its joint's
        axis (a knob's bar, whose centre, on the axis, does not move as it turns)."""
        points = seen.points(stage.object)
        if len(points) < 3:
            return None
        axis = self.sequencer.scene.data.xaxis[self._joint(stage)]
        across = points - np.outer(points @ axis, axis)
        return np.linalg.eigh(np.cov(across.T))[1][:, -1]

    def _turned(self, stage, start: dict, seen: Snapshot) -> bool:
        now = self._principal_axis(stage, seen)
        if now is None or start.get("axis") is None:
            return False
        angle = np.arccos(min(1.0, abs(float(now @ np.asarray(start["axis"])))))   # an axis: mod pi
        return bool(angle > self._threshold(stage, "turn_angle"))

    def _caged(self, points: np.ndarray) -> bool:
        """The gripper holds the object: enough of its points lie against the gripper's collision
        spheres (the hand and fingers, below the arm's last joint)."""
        kinematics = self.sequencer.kinematics
        kinematics.sync(self.sequencer.scene.data)
        centres, radii = kinematics.spheres(mask=self.gripper_spheres)
        distance = np.linalg.norm(points[:, None, :] - centres[None], axis=-1) - radii[None]
        touching = int((distance.min(axis=1) < float(self.psl["cage_margin"])).sum())
        return touching >= int(self.psl["cage_points"])

    def _articulated(self, stage, start, now) -> bool:
        """open / close / turn: how far the part moved about (hinge) or along (slide) its joint,
        whose place in the scene is the articulation's prior; never the joint's state."""
        joint = self._joint(stage)
        if joint is None:
            return bool(np.linalg.norm(now - start) > self._threshold(stage, "push_distance"))
        model, data = self.sequencer.scene.model, self.sequencer.scene.data
        anchor, axis = data.xanchor[joint], data.xaxis[joint]
        if model.jnt_type[joint] == mujoco.mjtJoint.mjJNT_SLIDE:
            moved = abs(float(np.dot(now - start, axis)))
            return moved > self._threshold(stage, "slide_distance")
        before, after = start - anchor, now - anchor
        before, after = before - np.dot(before, axis) * axis, after - np.dot(after, axis) * axis
        if min(np.linalg.norm(before), np.linalg.norm(after)) < 1e-3:
            return False
        cosine = np.dot(before, after) / np.linalg.norm(before) / np.linalg.norm(after)
        angle = np.arccos(np.clip(cosine, -1, 1))
        return bool(angle > self._threshold(stage, "turn_angle"))


class PSLEnv(SceneTask):
    """A manipulation task's scene behind the Plan and Sequencing modules; the learner acts only
    inside each stage's region, `psl.control_steps` control steps per learner action."""

    def __init__(self, scene: Scene, cfg: dict, seed: int = 0):
        family, name = cfg["family"], cfg["name"]
        self.plan = make_plan(cfg)
        self.grounding = plan_data.load(family)["tasks"][name]["objects"]
        self.local_state = cfg["obs"] == "local_state"
        self.stage_horizon = int(cfg["psl"]["stage_horizon"])
        self.end_at_last_stage = bool(cfg["psl"].get("end_at_last_stage", True))
        self.until_success = bool(cfg["psl"].get("last_stage_until_success", False))
        # The learner's action: the suite's own ([position, rotation, gripper] on robosuite and
        # Kitchen, as the official code's OSC pose), or with psl.rotation=false position and
        # gripper only, a zero rotation command: the hand keeps the orientation it has (the
        # Sequencing module's, unless contact turns it). Meta-World's action has no rotation.
        turns = cfg["psl"]["rotation"] or len(scene.action_low) <= 4
        self.action_dims = np.arange(len(scene.action_low)) if turns else np.array([0, 1, 2, -1])
        # Control steps per learner action: §D.3.2's action repeat 1 by default; the official
        # Meta-World runs use 2. Repeated here, not by task.action_repeat, so that a stage's
        # horizon, its checks and `learner_steps` stay counted in learner actions.
        self.control_steps = int(cfg["psl"]["control_steps"])
        # metres (rad) per unit of action over one learner action's control steps
        self.ee_scale = end_effector_scale(scene)[:None if turns else 3] * self.control_steps
        super().__init__(scene, cfg, seed=seed, action_repeat=1)
        self.sequencer = Sequencer(scene, cfg, self.grounding)
        self.monitor = StageMonitor(self.sequencer, self.grounding, cfg)

    def close(self, *, raise_if_closed: bool = True):
        self.sequencer.cameras.close()
        super().close(raise_if_closed=raise_if_closed)

    # --------------------------------------------------------------------------- the episode
    def outputs(self) -> dict:
        specs = super().outputs()
        specs.update({name: vector() for name in (*METRICS, *stage_metrics(len(self.plan)))})
        specs.update(stage_index=integer(), stage_operator=integer(), stage_steps=integer(),
                     object_relative=vector(3), target_relative=vector(3),
                     ee_scale=vector(len(self.ee_scale)), controller_lead=vector(3))
        if self.local_state:
            specs["observation"] = vector(len(self.scene.proprio()) + 3 + 3 + len(OPERATORS))
        return specs

    def begin(self, case) -> None:
        super().begin(case)
        sequencer = self.sequencer
        if sequencer.home_rotation is None:
            hand = self.scene.data.site_xmat[sequencer.ee_site]
            sequencer.home_rotation = hand.reshape(3, 3).copy()
        vars(self.ep).update(stage=0, stage_t=0, start={}, held=None, gripper=-1.0, ended=False,
                             stages_reached=0, stages_completed=0, seq_failed=0, seq_steps=0,
                             seq_contacts=0, estimates={})
        self._enter_stage()

    def _enter_stage(self) -> None:
        """Run the Sequencing module to the current stage's region (or end the episode)."""
        ep, stage = self.ep, self.plan[self.ep.stage]
        outcome = self.sequencer.go_to(stage, ep.held, self.rng)
        ep.seq_steps += outcome["steps"]
        ep.seq_contacts += outcome["contacts"]
        if outcome["steps"]:
            self.track_stages()
        self.last_sequencing = outcome
        seen = self.sequencer.snapshot()
        self._estimate(seen)
        if not outcome["ok"]:   # recorded in the episode, never raised: the episode ends here
            ep.seq_failed, ep.ended = 1, True
            return
        ep.stages_reached += 1
        ep.stage_t = 0
        ep.start = self.monitor.begin(stage, seen)

    def action_space(self):
        dims = self.action_dims
        return box(self.scene.action_low[dims], self.scene.action_high[dims])

    def advance(self, action: np.ndarray) -> float:
        full = np.zeros(len(self.scene.action_low))   # a dimension left out holds still
        full[self.action_dims] = action
        action = self.clip(full)
        self.ep.gripper = float(action[-1])
        self.ep.stage_t += 1
        reward = self.scene.step(action)
        for _ in range(self.control_steps - 1):   # success is latched at every control step
            self.track_stages()
            reward += self.scene.step(action)
        return reward

    def status(self) -> tuple[bool, bool]:
        """The stage's termination condition, from vision; the next stage's Sequencing when it
        holds. Never terminal: the episode ends after the last stage, but the task goes on (a
        lifted cube keeps earning the task's reward), so the learner bootstraps from where it
        stands, as the official code does by ending every episode with a truncation. A terminal
        there would value finishing at 0, below hovering by the object on a dense reward."""
        ep = self.ep
        self.track_stages()
        seen = self.sequencer.snapshot()
        stage = self.plan[min(ep.stage, len(self.plan) - 1)]
        finished = ep.stage == len(self.plan)   # acting on past the last stage (below)
        holds = not (ep.ended or finished) and \
            self.monitor.holds(stage, ep.start, seen, ep.held, ep.gripper)
        # What the stage checks said this step, beside the simulator's own flag (bench.psl_checks).
        simulator = bool(ep.flags[ep.stage]) if ep.stage < len(ep.flags) else None
        self.stage_check = {"stage": ep.stage, "vision": holds, "simulator": simulator}
        if ep.ended:
            pass   # the Sequencing module failed on the way to this stage
        elif holds:
            ep.stages_completed += 1
            ep.held = stage.object if stage.operator == "grasp" else None
            ep.stage += 1
            if ep.stage == len(self.plan):
                # The official code's episodes have a fixed length (Meta-World: 100 actions; the
                # learner acts on after the last stage): with psl.end_at_last_stage=false the
                # last stage runs to its horizon, and a success earns its reward while it lasts
                # (ended here, its one step is all the critic sees of it). On MW-Assembly it did
                # not help SAC at 20k actions: 0.0 on 3 seeds (ended here: 0.0 and 0.1 on 2).
                ep.ended = self.end_at_last_stage and (ep.success or not self.until_success)
            else:
                self._enter_stage()   # perceives again, from where the robot now stands
                seen = None
        elif finished and self.end_at_last_stage and ep.success:
            # The last stage held before the task's own success (robosuite counts an object in
            # its bin once the hand has left it): psl.last_stage_until_success kept the episode
            # going for it, and it ends now.
            ep.ended = True
        elif ep.stage_t >= self.stage_horizon:
            ep.ended = True
        if seen is not None:
            self._estimate(seen)
        return ep.success, False

    def truncated(self) -> bool:
        # Ended by the last stage done, a stage out of steps or a Sequencing failure, never by
        # the horizon: PSL's episode is its stages. A failure on the way to the first stage ends
        # the episode at the learner's first step (a reset is never done).
        return self.ep.ended and self.ep.t > 0

    def _estimate(self, seen: Snapshot) -> None:
        """The stage object's and target's estimated positions relative to the end effector."""
        ep = self.ep
        stage = self.plan[min(ep.stage, len(self.plan) - 1)]
        ee = self.sequencer.ee_position()
        focus = ep.held if stage.operator == "place" and ep.held else self.sequencer.aim(stage)
        where = seen.position(focus)
        target = self.sequencer.place_point(stage, seen) if stage.operator == "place" else None
        ep.estimates = {"object": np.zeros(3) if where is None else where - ee,
                        "target": np.zeros(3) if target is None else target - ee,
                        "operator": OPERATORS.index(stage.operator)}

    def observe(self) -> dict:
        ep, estimates = self.ep, self.ep.estimates
        values = super().observe()
        values.update({name: float(ep.t if name == "learner_steps" else getattr(ep, name))
                       for name in METRICS})
        values.update({name: float(ep.stages_completed >= k)
                       for k, name in enumerate(stage_metrics(len(self.plan)), start=1)})
        values.update(stage_index=ep.stage, stage_operator=estimates["operator"],
                      stage_steps=ep.stage_t, object_relative=estimates["object"],
                      target_relative=estimates["target"], ee_scale=self.ee_scale,
                      controller_lead=self.scene.controller_lead())
        if self.local_state:
            operator = np.eye(len(OPERATORS))[estimates["operator"]]
            values["observation"] = np.concatenate([self.scene.proprio(), estimates["object"],
                                                    estimates["target"], operator])
        return values

    # ---------------------------------------------------------------------------------- resume
    def sim_state(self) -> dict:
        # The orientation IK keeps ("gripper down") is the first reset's: a resumed env has none.
        return {"scene": super().sim_state(), "home_rotation": self.sequencer.home_rotation,
                "grasp_rotation": self.sequencer.grasp_rotation}

    def restore_sim(self, state: dict) -> None:
        super().restore_sim(state["scene"])
        self.sequencer.home_rotation = state["home_rotation"]
        self.sequencer.grasp_rotation = state.get("grasp_rotation", state["home_rotation"])


def end_effector_scale(scene: Scene) -> np.ndarray:
    """Metres (rad) per unit of each end-effector action dimension: how a scripted policy
    (algo=saycan) turns a displacement into this suite's action, without knowing the suite."""
    unit, zero = np.eye(3) * 1e-3, np.zeros(3)
    position = [1e-3 / max(abs(scene.arm_action(e, zero, 0.0)[i]), 1e-12)
                for i, e in enumerate(unit)]
    rotation = [1e-3 / max(abs(scene.arm_action(zero, e, 0.0)[3 + i]), 1e-12)
                for i, e in enumerate(unit) if len(scene.action_low) > 4]
    return np.array(position + rotation)


def make_plan(cfg: dict) -> list:
    """The task's plan: §G's stages (PSL) or a §E.4 skill plan (SayCan), as (object, operator)
    stages. The plan's seed is fixed, not the run's: every episode and seed follows one plan."""
    stages = cfg["plan"]["prompt"] == "stages"
    make = plan_module.make_plan if stages else plan_module.make_skill_plan
    return make(cfg["plan"], cfg["family"], cfg["name"], seed=0)


def check(cfg: dict) -> None:
    """What `task.method=psl` needs, checked before anything is written."""
    for key in ("stage_horizon", "control_steps"):
        count = cfg["psl"][key]
        if isinstance(count, bool) or not isinstance(count, int) or count < 1:
            raise TaskConfigError(f"psl.{key} must be an integer >= 1, got {count!r}")
    if not isinstance(cfg["psl"]["rotation"], bool):
        raise TaskConfigError(f"psl.rotation must be true or false, got "
                              f"{cfg['psl']['rotation']!r}")
    if int(cfg.get("action_repeat", 1)) != 1:
        raise TaskConfigError(f"task.method=psl repeats a learner action psl.control_steps times, "
                              f"got task.action_repeat={cfg['action_repeat']}; valid: 1")
    if cfg["seq"]["mode"] not in ("teleport", "plan"):
        raise TaskConfigError(f"unknown seq.mode {cfg['seq']['mode']!r}; valid: teleport, plan")
    if cfg["plan"]["prompt"] not in ("stages", "skills"):
        raise TaskConfigError(f"unknown plan.prompt {cfg['plan']['prompt']!r}; "
                              f"valid: stages, skills")
    plan_module.check(cfg["plan"])
    stages = make_plan(cfg)
    objects = plan_data.load(cfg["family"])["tasks"][cfg["name"]]["objects"]
    for stage in stages:
        if stage.object not in objects:
            raise TaskConfigError(f"the plan names {stage.object!r}, which task "
                                  f"{cfg['family']}/{cfg['name']} does not have; "
                                  f"valid: {', '.join(objects)}")
