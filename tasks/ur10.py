"""UR10 reach, pick-and-place and the hexagon assembly on the thesis's joint grid
(ur10_space_assembly_thesis §4.2, §4.6).

The arm and its grid are `tasks.ur10_model`. An action sets one of the four moving joints to one
of its grid angles (16 + 10 + 11 + 4 = 41 actions). Moves are executed kinematically (the thesis
waited for PyBullet's position controller to settle; only the settled pose enters the MDP), and a
move into a pose where the arm touches the table or pedestal is blocked, as the URDF's collision
did in the thesis. Every grid pose is evaluated when the task is built, so stepping is a table
lookup: the MDP is exactly the grid, and learners are not slowed by the simulator.
`control: continuous` keeps the arm, targets and reward but moves all four joints by small
continuous deltas, with MuJoCo kinematics and contacts at every step.

An episode is a sequence of objectives, one a stage: the ball (reach), the ball then its goal
(pick-and-place), or six balls each picked then placed at a hexagon's vertex (`hexagon`, §4.6.2's
Fig. 4-17: a stage per pick and per place, twelve in all).

Held-out evaluation (and training under `train_targets: eval_set`) cycles through a fixed target
list: the `Task` base's evaluation cases, left unnamed (`TaskInfo.cases` stays empty), so the
records keep no per-target metrics.
"""
from __future__ import annotations

import numpy as np
import torch
from torchrl.data import Bounded, Categorical

from tasks import TaskConfigError, plain
from tasks.base import Task, box, default_info, flag, vector
from tasks.ur10_model import ArmModel, TargetSampler, grid_world, hexagon_edges, hexagon_goals

OBS_MODES = ("state",)
TRAIN_TARGETS = ("sampled", "eval_set")
# the trace (Figs. 4-12, 4-17): the tool tip, the current objective and the stage
TRACE_COLUMNS = ("ee_x", "ee_y", "ee_z", "goal_x", "goal_y", "stage")


class UR10Task(Task):
    """Reach (`stages=1`), pick-and-place (`stages=2`) or the hexagon assembly (`hexagon:` set,
    `stages=12`) with the UR10.

    Observation: the 4 moving joint angles, tool-tip position, the current objective (ball, or goal
    once the ball is attached) and its offset from the tool tip; with a place stage, the attached
    flag and the current ball's goal; for the assembly, the fraction of balls placed. Subclasses
    say how an action moves the arm (`place_arm`, `move_arm`, `tool_tip`, `joint_angles`) and what
    else they report.
    """

    def __init__(self, cfg: dict, seed: int = 0, evaluation: bool = False):
        self.world = grid_world(cfg)  # targets are those the thesis's grid can catch
        self.sampler = TargetSampler(self.world, cfg)
        self.stages = int(cfg["stages"])
        self.metric = "steps_to_target" if self.stages == 1 else "steps_to_complete"
        self.assembly = bool(cfg.get("hexagon"))
        if self.assembly:   # where the parts belong, and where the arm is to release them
            self.vertices, self.hexagon = self.assembly_goals(cfg)
            self.ball_separation = float(cfg["hexagon"]["ball_separation"])
        self.goal_separation = float(cfg["goal_separation"])
        rew = cfg["reward"]
        self.catch_radius, self.far = float(rew["catch_radius"]), float(rew["far_distance"])
        self.stage_rewards = (float(rew["reach_reward"]), float(rew["place_reward"]))
        self.far_penalty, self.shaping = float(rew["far_penalty"]), str(rew["shaping"])
        self.start_index = self.world.index(
            [int(np.argmin(np.abs(g - a))) for g, a in zip(self.world.grids, cfg["start_pose"])])
        if self.world.collides[self.start_index]:
            raise ValueError(f"start_pose {list(cfg['start_pose'])} collides with the table")
        # Held-out evaluation: a fixed target list drawn from its own seed. With `train_targets:
        # eval_set` training cycles through the same list (the thesis's protocol: one fixed target,
        # learned and tested); `sampled` draws a fresh target every episode.
        held_out = None
        if evaluation or cfg["train_targets"] == "eval_set":
            held_out = self.draw_targets(np.random.default_rng(int(cfg["eval_seed"])),
                                         int(cfg["n_eval_targets"]))
        super().__init__(cfg, seed, horizon=int(cfg["max_episode_steps"]), cases=held_out,
                         trace_columns=TRACE_COLUMNS)

    # ------------------------------------------------------------- what subclasses provide
    n_joints = 4                      # joints in the observation
    orientation_dim = 0               # observation entries from `orientation_parts`
    placed_metric = "balls_placed"

    def assembly_goals(self, cfg) -> tuple[np.ndarray, np.ndarray]:
        """The assembly's true part positions and the release points the arm aims at: the
        hexagon's vertices, and the nearest points the grid can release a ball at."""
        return hexagon_goals(self.sampler, cfg["geometry"]["table"], cfg["hexagon"])

    def orientation_parts(self) -> list:
        """Observation parts on the tool's orientation (none: the grid holds the wrist)."""
        return []

    def aligned(self) -> bool:
        """Whether the tool may attach or release here, beyond being within the catch radius."""
        return True

    def alignment_reward(self) -> float:
        return 0.0

    def place_arm(self) -> None:
        """Put the arm in its start pose (in `self.ep`)."""
        raise NotImplementedError

    def move_arm(self, action) -> bool:
        """Apply the action; True if it was blocked by the table or pedestal."""
        raise NotImplementedError

    def tool_tip(self) -> np.ndarray:
        raise NotImplementedError

    def joint_angles(self) -> np.ndarray:
        raise NotImplementedError

    # ------------------------------------------------------------------------------- outputs
    def outputs(self) -> dict:
        obs_dim = (self.n_joints + 3 + 3 + 3 + (4 if self.stages > 1 else 0)
                   + (1 if self.assembly else 0) + self.orientation_dim)
        assembly = {self.placed_metric: vector(), "steps_per_ball": vector(),
                    "shape_error": vector()} if self.assembly else {}
        return {"observation": vector(obs_dim), "collision": flag(), "ee_distance": vector(),
                "stages_done": Bounded(0, self.stages, shape=(1,), dtype=torch.int64),
                self.metric: vector(), **assembly}

    def observe(self) -> dict:
        ep = self.ep
        ee, objective = self.tool_tip(), self.objective()
        parts = [self.joint_angles(), ee, objective, objective - ee]
        ball = min(ep.stage // 2, self.stages // 2 - 1)   # the ball being picked or placed
        if self.stages > 1:
            parts += [[float(ep.stage > 2 * ball)], ep.objectives[2 * ball + 1]]
        if self.assembly:
            parts += [[len(ep.placed) / 6]]
        parts += self.orientation_parts()
        # The metric: actions used, or the cap when the episode ran out (the thesis's Fig. 4-13).
        values = {"observation": np.concatenate(parts), "collision": ep.collision,
                  "ee_distance": 0.0 if ep.success else self.distance(),
                  "stages_done": min(ep.stage, self.stages),
                  self.metric: float(min(ep.t, self.horizon))}
        if self.assembly:
            placed = len(ep.placed)
            # steps per ball: the actions up to the last release over the balls released (the
            # cap when none was); shape error: how far the released balls lie from the true
            # vertices, the largest (0 until one is placed)
            values.update({self.placed_metric: float(placed),
                           "steps_per_ball": ep.last_place_t / placed if placed else
                           float(self.horizon),
                           "shape_error": max((float(np.linalg.norm(p - v)) for p, v in
                                               zip(ep.placed, self.vertices)), default=0.0)})
        return values

    def trace(self) -> np.ndarray:
        return np.array([*self.tool_tip(), *self.objective()[:2], self.ep.stage])

    # ------------------------------------------------------------------------------ dynamics
    def draw_targets(self, rng: np.random.Generator, n: int) -> list:
        """`n` episodes' objectives, one row a stage: the ball; the ball and its goal; or six
        balls, each followed by its hexagon goal."""
        if self.assembly:
            return [np.stack([p for ball, goal in zip(self.sampler.sample(
                rng, 6, separation=self.ball_separation, apart_from=self.hexagon), self.hexagon)
                for p in (ball, goal)]) for _ in range(n)]
        balls = self.sampler.sample(rng, n)
        if self.stages == 1:
            return [ball[None] for ball in balls]
        goals = self.sampler.sample(rng, n, min_separation_from=balls,
                                    separation=self.goal_separation)
        return [np.stack(pair) for pair in zip(balls, goals)]

    def objective(self) -> np.ndarray:
        return self.ep.objectives[min(self.ep.stage, self.stages - 1)]

    def distance(self) -> float:
        return float(np.linalg.norm(self.tool_tip() - self.objective()))

    def begin(self, targets) -> None:
        ep = self.ep
        ep.objectives = targets if targets is not None else self.draw_targets(self.rng, 1)[0]
        ep.stage, ep.collision = 0, False
        ep.placed, ep.last_place_t = [], 0   # released balls' positions (the tool tip), when
        self.place_arm()
        ep.last_distance = self.distance()

    def advance(self, action) -> float:
        ep = self.ep
        ep.collision = self.move_arm(action)
        distance = self.distance()
        completes = distance < self.catch_radius and self.aligned()
        reward = self.reward_at(distance, completes) + self.alignment_reward()
        if completes:
            self.finish_stage()
        ep.last_distance = self.distance()     # to the next objective once a stage is done
        return reward

    def finish_stage(self) -> None:
        """Attach the ball, or release it at its goal: it stays where the magnet was."""
        ep = self.ep
        if ep.stage % 2:
            ep.placed.append(self.tool_tip().copy())
            ep.last_place_t = ep.t + 1
        ep.stage += 1

    def status(self) -> tuple[bool, bool]:
        done = self.ep.stage >= self.stages
        return done, done

    def reward_at(self, distance: float, completes: bool | None = None) -> float:
        """Eq. (4-1) for a step that ends `distance` from the objective: a stage reward on the step
        that completes the stage (inside the catch radius; for a bar, also at its heading: one
        that hovers there misaligned is paid nothing more), a penalty beyond `far_distance`, else
        the shaping term chosen in the config (see conf/task/ur10/reach.yaml for why)."""
        # `progress` pays the distance closed (in catch radii, x0.1) on every step, the catching one
        # included, so that over a stage it sums to the start distance whatever the path: the
        # shaping then never prefers a longer path, and the 0.1 step cost prefers the shortest.
        progress = (self.ep.last_distance - distance) / self.catch_radius * 0.1 - 0.1 \
            if self.shaping == "progress" else 0.0
        if distance < self.catch_radius if completes is None else completes:
            return self.stage_rewards[self.ep.stage % 2] + progress
        far = self.far_penalty if distance > self.far else 0.0
        if self.shaping == "inverse_distance":   # eq. (4-1) as printed
            return far if far else 1.0 / distance
        if self.shaping == "step_penalty":       # Algorithm 4: -1 for every unfinished step
            return -1.0
        if self.shaping == "progress":
            # The far penalty is added to the shaping rather than replacing it: replacing it would
            # pay for leaving the 1 m ball and coming back.
            return progress + far
        raise ValueError(f"unknown reward shaping {self.shaping!r}")


class UR10GridTask(UR10Task):
    """The thesis's MDP: an action sets one joint to one of its grid angles (41 actions).

    `state_index` carries the discrete pose (and, for pick-and-place, whether the ball is attached)
    for tabular learners; `optimal_steps` is the fewest actions that complete the episode.
    """

    def action_space(self):
        return Categorical(self.world.n_actions, shape=(), dtype=torch.int64)

    def outputs(self) -> dict:
        return {**super().outputs(),
                "state_index": Categorical(self.world.n_states * self.stages, shape=(),
                                           dtype=torch.int64),
                "optimal_steps": vector()}

    def observe(self) -> dict:
        attached = min(self.ep.stage, self.stages - 1)
        return {**super().observe(), "state_index": self.ep.pose + self.world.n_states * attached,
                "optimal_steps": self.ep.optimal}

    def place_arm(self) -> None:
        self.ep.pose = self.start_index
        self.ep.optimal = self.optimal_steps()

    def move_arm(self, action) -> bool:
        self.ep.pose, blocked = self.world.move(self.ep.pose, int(action))
        return blocked

    def tool_tip(self) -> np.ndarray:
        return self.world.ee[self.ep.pose]

    def joint_angles(self) -> np.ndarray:
        return self.world.angles(self.ep.pose)

    def optimal_steps(self) -> float:
        return self.world.steps_through(self.ep.pose, [
            self.world.catch_states(point, self.catch_radius) for point in self.ep.objectives])


class UR10ContinuousTask(UR10Task):
    """The same arm, targets and reward under continuous control, for SAC/PPO-style learners.

    An action in [-1, 1]^4 moves the four joints by up to `max_joint_step` rad each, within the
    grid's joint ranges; a move into contact with the table or pedestal is refused. Forward
    kinematics and contacts come from MuJoCo at every step.
    """

    def __init__(self, cfg: dict, seed: int = 0, evaluation: bool = False):
        self.arm = ArmModel(cfg["geometry"], tuple(cfg["held_joints"].values()))
        grids = [np.asarray(g, dtype=np.float64) for g in cfg["joint_grid"].values()]
        self.q_low = np.array([g.min() for g in grids])
        self.q_high = np.array([g.max() for g in grids])
        self.max_joint_step = float(cfg["max_joint_step"])
        super().__init__(cfg, seed, evaluation)

    def action_space(self):
        return box(-np.ones(4), np.ones(4))

    def place_arm(self) -> None:
        self.ep.q = self.world.angles(self.start_index).astype(np.float64)
        self.ep.ee, _ = self.arm.pose(self.ep.q)

    def move_arm(self, action) -> bool:
        step = np.clip(np.asarray(action, dtype=np.float64), -1.0, 1.0) * self.max_joint_step
        q = np.clip(self.ep.q + step, self.q_low, self.q_high)
        ee, touches = self.arm.pose(q)
        if not touches:
            self.ep.q, self.ep.ee = q, ee
        return touches

    def tool_tip(self) -> np.ndarray:
        return self.ep.ee

    def joint_angles(self) -> np.ndarray:
        return self.ep.q


def heading_gap(a: float, b: float) -> float:
    """|a - b| for the headings of a symmetric bar (modulo pi), in [0, pi/2]."""
    return float(abs((a - b + np.pi / 2) % np.pi - np.pi / 2))


class UR10BarsTask(UR10ContinuousTask):
    """`ur10/hexagon_bars`, beyond the thesis (§4.6.2: "the bars couldn't be added because the
    orientation has to be taken into account"): six bars lie on the table at random headings;
    each is picked up by its middle and laid along one edge of the hexagon, its middle on the
    edge's midpoint. All six joints move (the wrist joints free). A pick or a place needs the tool
    tip within the catch radius, the magnet facing down within `tilt_tolerance_deg`, and the bar's
    heading within `yaw_tolerance_deg` of the target's (modulo 180 degrees: a bar is symmetric).
    A picked bar keeps the heading offset it was picked with, relative to the tool. The goals are
    the true midpoints: continuous joints reach them, the grid's ball goals were only nearby.
    Shaping adds the heading error closed, in tolerances x 0.1, to the distance progress."""
    n_joints = 6
    orientation_dim = 5   # the bar's heading and the target's (as sin/cos of twice the angle),
    placed_metric = "bars_placed"   # and how far the magnet faces down

    def __init__(self, cfg: dict, seed: int = 0, evaluation: bool = False):
        bars = cfg["bars"]
        self.yaw_tolerance = np.deg2rad(float(bars["yaw_tolerance_deg"]))
        self.min_down = np.cos(np.deg2rad(float(bars["tilt_tolerance_deg"])))
        wrists = np.array(list(bars["wrist_range"].values()), dtype=np.float64)  # 1, 2, 3
        self.held = np.array(list(cfg["held_joints"].values()), dtype=np.float64)
        super().__init__(cfg, seed, evaluation)   # the grid (for the start pose) holds them
        self.arm = ArmModel(cfg["geometry"], held=())
        # wrist 1 beyond the grid's four angles: the magnet can then face down over the table
        self.q_low = np.concatenate([self.q_low[:3], wrists[:, 0]])
        self.q_high = np.concatenate([self.q_high[:3], wrists[:, 1]])

    def assembly_goals(self, cfg):
        middles, self.edge_headings = hexagon_edges(cfg["hexagon"], self.sampler.height)
        return middles, middles

    def action_space(self):
        return box(-np.ones(6), np.ones(6))

    # ------------------------------------------------------------------ targets and headings
    def draw_targets(self, rng: np.random.Generator, n: int) -> list:
        """Each stage's position and heading: a bar where it lies, then its edge."""
        layouts = super().draw_targets(rng, n)
        return [np.column_stack([positions, np.ravel(np.column_stack(
            [rng.uniform(0.0, np.pi, 6), self.edge_headings]))]) for positions in layouts]

    def begin(self, targets) -> None:
        targets = targets if targets is not None else self.draw_targets(self.rng, 1)[0]
        self.ep.headings, self.ep.offset = targets[:, 3], 0.0
        super().begin(targets[:, :3])
        self.ep.last_heading_gap = self.heading_gap()

    def place_arm(self) -> None:
        self.ep.q = np.concatenate([self.world.angles(self.start_index), self.held])
        self.ep.ee, _ = self.arm.pose(self.ep.q)
        self.ep.axes = self.arm.tool_axes()

    def move_arm(self, action) -> bool:
        blocked = super().move_arm(action)
        if blocked:   # a refused move left the model at the refused pose: back to the kept one
            self.arm.pose(self.ep.q)
        self.ep.axes = self.arm.tool_axes()
        return blocked

    def tool_heading(self) -> float:
        x_axis = self.ep.axes[:, 0]
        return float(np.arctan2(x_axis[1], x_axis[0]))

    def bar_heading(self) -> float:
        """The heading the bar has (carried) or would have (picked now)."""
        return self.tool_heading() + (self.ep.offset if self.ep.stage % 2 else 0.0)

    def heading_gap(self) -> float:
        target = self.ep.headings[min(self.ep.stage, self.stages - 1)]
        return heading_gap(self.bar_heading(), target)

    # ------------------------------------------------------------------ the orientation hooks
    def orientation_parts(self) -> list:
        bar, target = self.bar_heading(), self.ep.headings[min(self.ep.stage, self.stages - 1)]
        return [[np.sin(2 * bar), np.cos(2 * bar), np.sin(2 * target), np.cos(2 * target),
                 -self.ep.axes[2, 2]]]

    def aligned(self) -> bool:
        return -self.ep.axes[2, 2] >= self.min_down and self.heading_gap() < self.yaw_tolerance

    def alignment_reward(self) -> float:
        gap = self.heading_gap()
        reward = (self.ep.last_heading_gap - gap) / self.yaw_tolerance * 0.1
        self.ep.last_heading_gap = gap
        return reward

    def finish_stage(self) -> None:
        ep = self.ep
        if ep.stage % 2 == 0:   # picked: the bar's heading relative to the tool's
            ep.offset = ep.headings[ep.stage] - self.tool_heading()
        super().finish_stage()
        ep.last_heading_gap = self.heading_gap()


CONTROLS = {"grid": UR10GridTask, "continuous": UR10ContinuousTask}


def check(cfg) -> None:
    if cfg["control"] not in CONTROLS:
        raise TaskConfigError(f"task ur10/{cfg['name']} has no control {cfg['control']!r}; "
                              f"valid: {', '.join(CONTROLS)}")
    if cfg["train_targets"] not in TRAIN_TARGETS:
        raise TaskConfigError(f"task ur10/{cfg['name']} has no train_targets "
                              f"{cfg['train_targets']!r}; valid: {', '.join(TRAIN_TARGETS)}")
    if cfg.get("hexagon") and int(cfg["stages"]) != 12:
        raise TaskConfigError(f"task ur10/{cfg['name']}: a hexagon assembly has 12 stages (a "
                              f"pick and a place for each of six balls), not {cfg['stages']}")
    if cfg.get("bars") and (cfg["control"] != "continuous" or not cfg.get("hexagon")):
        raise TaskConfigError(f"task ur10/{cfg['name']}: bars need `control: continuous` (the "
                              "wrist joints move) and a `hexagon:` to lay them on")
    if not cfg.get("hexagon") and int(cfg["stages"]) not in (1, 2):
        raise TaskConfigError(f"task ur10/{cfg['name']} has stages {cfg['stages']}; valid: 1 "
                              "(reach), 2 (pick-and-place), 12 with `hexagon:` (the assembly)")


def info(cfg: dict):
    return default_info(cfg, OBS_MODES, trace_columns=TRACE_COLUMNS)


def make(cfg, seed: int, evaluation: bool = False) -> UR10Task:
    cfg = plain(cfg)
    task = UR10BarsTask if cfg.get("bars") else CONTROLS[cfg["control"]]
    return task(cfg, seed=seed, evaluation=evaluation)
