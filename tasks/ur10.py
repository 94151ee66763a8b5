"""UR10 reach and pick-and-place on the thesis's discrete joint grid (ur10_space_assembly_thesis §4.2).

The arm is a MuJoCo model built here from the thesis's Denavit-Hartenberg table (Tab. 3-1: link
lengths, offsets, masses, centres of mass), on a pedestal beside a table. Four joints move on the
grids of §4.2.1 (16 x 10 x 11 x 4 = 7040 states); an action sets one joint to one of its grid angles
(16 + 10 + 11 + 4 = 41 actions). Moves are executed kinematically (the thesis waited for PyBullet's
position controller to settle; only the settled pose enters the MDP), and a move into a pose where
the arm touches the table or pedestal is blocked, as the URDF's collision did in the thesis.

Every grid pose is evaluated once with MuJoCo (forward kinematics and contacts) when the task is
built, so stepping is a table lookup: the MDP is exactly the grid, and learners are not slowed by
the simulator. `control: continuous` keeps the arm, targets and reward but moves all four joints by
small continuous deltas, with MuJoCo kinematics and contacts at every step.
"""
from __future__ import annotations

import functools
from dataclasses import dataclass

import mujoco
import numpy as np
import torch
from omegaconf import DictConfig, OmegaConf
from tensordict import TensorDict
from torchrl.data import Bounded, Categorical, Composite, Unbounded
from torchrl.envs import EnvBase

# Tab. 3-1: a [m], d [m], alpha [rad], link mass [kg], centre of mass in the link's DH frame [m].
DH_A = (0.0, -0.612, -0.5723, 0.0, 0.0, 0.0)
DH_D = (0.1273, 0.0, 0.0, 0.1639, 0.1157, 0.0922)
DH_ALPHA = (np.pi / 2, 0.0, 0.0, np.pi / 2, -np.pi / 2, 0.0)
LINK_MASS = (7.1, 12.7, 4.27, 2.0, 2.0, 0.365)
LINK_COM = ((0.021, 0.0, 0.027), (0.38, 0.0, 0.158), (0.24, 0.0, 0.068),
            (0.0, 0.007, 0.018), (0.0, 0.007, 0.018), (0.0, 0.0, -0.026))
JOINT_NAMES = ("shoulder_pan", "shoulder_lift", "elbow", "wrist_1", "wrist_2", "wrist_3")
GRID_JOINTS = 4  # shoulder_pan, shoulder_lift, elbow, wrist_1 move; wrist_2 and wrist_3 are held


def dh_transform(theta: float, a: float, d: float, alpha: float) -> np.ndarray:
    """Standard DH: Rz(theta) Tz(d) Tx(a) Rx(alpha)."""
    ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
    return np.array([[ct, -st * ca, st * sa, a * ct],
                     [st, ct * ca, -ct * sa, a * st],
                     [0.0, sa, ca, d],
                     [0.0, 0.0, 0.0, 1.0]])


def dh_forward(q, tool_length: float = 0.0) -> np.ndarray:
    """Tool-tip position in the base frame from the DH chain (independent of the MJCF; used in tests)."""
    pose = np.eye(4)
    for i in range(6):
        pose = pose @ dh_transform(q[i], DH_A[i], DH_D[i], DH_ALPHA[i])
    return (pose @ np.array([0.0, 0.0, tool_length, 1.0]))[:3]


def _quat_x(angle: float) -> str:
    return f"{np.cos(angle / 2):.9f} {np.sin(angle / 2):.9f} 0 0"


def build_mjcf(geometry: dict) -> str:
    """MJCF of the UR10 (from DH), pedestal, table, target ball and goal marker.

    Body i carries joint i about its local z; its child sits at Tz(d_i) Tx(a_i) Rx(alpha_i), so the
    chain reproduces the DH product exactly. Links are capsules along each DH offset.
    """
    base_z, table = geometry["base_height"], geometry["table"]
    radius = geometry["link_radius"]
    body_xml, closing = [], []
    for i in range(6):
        name = JOINT_NAMES[i]
        if i == 0:
            pos, quat = "0 0 0", "1 0 0 0"
        else:
            pos = f"{DH_A[i - 1]:.6f} 0 {DH_D[i - 1]:.6f}"
            quat = _quat_x(DH_ALPHA[i - 1])
        # The centre of mass is given in the link's own DH frame, i.e. at the child end of this body.
        com = dh_transform(0.0, DH_A[i], DH_D[i], DH_ALPHA[i]) @ np.array([*LINK_COM[i], 1.0])
        segments = [f'<geom name="{name}_offset" type="capsule" fromto="0 0 0 0 0 {DH_D[i]:.6f}" '
                    f'size="{radius}"/>' if DH_D[i] else "",
                    f'<geom name="{name}_link" type="capsule" fromto="0 0 {DH_D[i]:.6f} '
                    f'{DH_A[i]:.6f} 0 {DH_D[i]:.6f}" size="{radius}"/>' if DH_A[i] else ""]
        body_xml.append(
            f'<body name="{name}_link" pos="{pos}" quat="{quat}">'
            f'<joint name="{name}" axis="0 0 1" range="-6.2832 6.2832"/>'
            f'<inertial pos="{com[0]:.5f} {com[1]:.5f} {com[2]:.5f}" mass="{LINK_MASS[i]}" '
            f'diaginertia="0.01 0.01 0.01"/>' + "".join(segments))
        closing.append("</body>")
    tool = (f'<body name="tool" pos="0 0 {DH_D[5]:.6f}">'
            f'<geom name="tool_magnet" type="cylinder" fromto="0 0 0 0 0 {geometry["tool_length"]}" '
            f'size="0.03" rgba="0.6 0.6 0.6 1"/>'
            f'<site name="ee" pos="0 0 {geometry["tool_length"]}" size="0.01"/></body>')
    (x0, x1), (y0, y1), top = table["x"], table["y"], table["top"]
    ball = geometry["ball_radius"]
    return f"""
<mujoco model="ur10_grid">
  <compiler angle="radian"/>
  <option timestep="0.002"/>
  <default><geom rgba="0.35 0.45 0.6 1" contype="1" conaffinity="1"/></default>
  <worldbody>
    <light pos="0 0 3" dir="0 0 -1"/>
    <geom name="floor" type="plane" size="3 3 0.1" rgba="0.8 0.8 0.8 1" contype="0" conaffinity="0"/>
    <geom name="pedestal" type="cylinder" fromto="0 0 0 0 0 {base_z - 0.06:.4f}" size="0.09"
          rgba="0.3 0.3 0.3 1"/>
    <geom name="table" type="box" pos="{(x0 + x1) / 2} {(y0 + y1) / 2} {top - 0.025}"
          size="{(x1 - x0) / 2} {(y1 - y0) / 2} 0.025" rgba="0.7 0.6 0.45 1"/>
    <body name="base" pos="0 0 {base_z}">
      <geom name="base_mount" type="cylinder" fromto="0 0 -0.06 0 0 0" size="0.075" contype="0"
            conaffinity="0"/>
      {"".join(body_xml)}{tool}{"".join(closing)}
    </body>
    <body name="target_ball" mocap="true" pos="0 0 {top + ball}">
      <geom type="sphere" size="{ball}" rgba="0.9 0.1 0.1 1" contype="0" conaffinity="0"/>
    </body>
    <body name="goal_marker" mocap="true" pos="0 0 {top + ball}">
      <geom type="sphere" size="{ball}" rgba="0.1 0.8 0.1 0.4" contype="0" conaffinity="0"/>
    </body>
  </worldbody>
</mujoco>"""


@dataclass(frozen=True)
class GridWorld:
    """Every grid pose of the arm, evaluated once: tool-tip positions (world frame) and collisions."""
    grids: tuple[np.ndarray, ...]   # grid angles of the 4 moving joints
    shape: tuple[int, ...]          # (16, 10, 11, 4)
    ee: np.ndarray                  # (7040, 3)
    collides: np.ndarray            # (7040,) arm touches table or pedestal

    @property
    def n_states(self) -> int:
        return int(np.prod(self.shape))

    @property
    def n_actions(self) -> int:
        return int(sum(self.shape))

    def coords(self, index: int) -> np.ndarray:
        return np.array(np.unravel_index(index, self.shape))

    def index(self, coords) -> int:
        return int(np.ravel_multi_index(tuple(coords), self.shape))

    def angles(self, index: int) -> np.ndarray:
        return np.array([g[c] for g, c in zip(self.grids, self.coords(index))])

    def move(self, index: int, action: int) -> tuple[int, bool]:
        """Set one joint to one grid angle: (next pose, blocked). A blocked move keeps the pose."""
        joint = int(np.searchsorted(np.cumsum(self.shape), action, side="right"))
        coords = self.coords(index)
        coords[joint] = action - int(np.sum(self.shape[:joint]))
        nxt = self.index(coords)
        return (index, True) if self.collides[nxt] else (nxt, False)

    def catch_states(self, point: np.ndarray, radius: float) -> np.ndarray:
        return (np.linalg.norm(self.ee - point, axis=1) < radius) & ~self.collides

    def steps_to_set(self, goal_mask: np.ndarray) -> np.ndarray:
        """Fewest actions from every pose into goal_mask (BFS over collision-free poses; inf if none).

        One action sets one joint to any of its values, so the poses one step from a set S are those
        that agree with some member of S on all joints but one: an `any` along each grid axis.
        """
        free = ~self.collides.reshape(self.shape)
        frontier = goal_mask.reshape(self.shape) & free
        dist = np.full(self.shape, np.inf)
        dist[frontier] = 0
        step = 0
        while frontier.any():
            step += 1
            reach = np.zeros(self.shape, dtype=bool)
            for axis in range(len(self.shape)):
                reach |= frontier.any(axis=axis, keepdims=True)
            frontier = reach & free & np.isinf(dist)
            dist[frontier] = step
        return dist.reshape(-1)


class ArmModel:
    """The MuJoCo scene: set the four moving joints, read the tool tip, test arm-table contact."""

    def __init__(self, geometry: dict, held: tuple):
        self.xml = build_mjcf(geometry)
        self.model = mujoco.MjModel.from_xml_string(self.xml)
        self.data = mujoco.MjData(self.model)
        self.held = list(held)
        self.ee_site = self.model.site("ee").id
        self.arm_geoms = {self.model.geom(f"{n}_{part}").id for n in JOINT_NAMES
                          for part in ("link", "offset") if _has_geom(self.model, f"{n}_{part}")}
        self.arm_geoms.add(self.model.geom("tool_magnet").id)
        self.obstacles = {self.model.geom("table").id, self.model.geom("pedestal").id}

    def pose(self, angles) -> tuple[np.ndarray, bool]:
        """Tool-tip position and whether the arm touches the table or pedestal at these angles."""
        self.data.qpos[:] = list(angles) + self.held
        mujoco.mj_forward(self.model, self.data)
        touches = any({c.geom1, c.geom2} & self.arm_geoms and {c.geom1, c.geom2} & self.obstacles
                      for c in self.data.contact[: self.data.ncon])
        return self.data.site_xpos[self.ee_site].copy(), touches


@functools.lru_cache(maxsize=8)
def _grid_world(grid_key: tuple, held: tuple, geometry_key: tuple) -> GridWorld:
    arm = ArmModel(_unfreeze(geometry_key), held)
    grids = tuple(np.asarray(g, dtype=np.float64) for g in grid_key)
    shape = tuple(len(g) for g in grids)
    ee = np.empty((int(np.prod(shape)), 3))
    collides = np.zeros(len(ee), dtype=bool)
    for index, coords in enumerate(np.ndindex(*shape)):
        ee[index], collides[index] = arm.pose([g[c] for g, c in zip(grids, coords)])
    return GridWorld(grids, shape, ee, collides)


def _has_geom(model, name: str) -> bool:
    return mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, name) >= 0


def _freeze(value):
    if isinstance(value, dict):
        return tuple(sorted((k, _freeze(v)) for k, v in value.items()))
    if isinstance(value, (list, tuple)):
        return ("__seq__",) + tuple(_freeze(v) for v in value)
    return value


def _unfreeze(value):
    if isinstance(value, tuple) and value and value[0] == "__seq__":
        return [_unfreeze(v) for v in value[1:]]
    if isinstance(value, tuple):
        return {k: _unfreeze(v) for k, v in value}
    return value


def grid_world(cfg) -> GridWorld:
    return _grid_world(tuple(tuple(g) for g in cfg["joint_grid"].values()),
                       tuple(cfg["held_joints"].values()), _freeze(dict(cfg["geometry"])))


class TargetSampler:
    """Ball positions on the table top that some collision-free grid pose can catch."""

    def __init__(self, world: GridWorld, cfg):
        self.world, self.radius = world, float(cfg["reward"]["catch_radius"])
        geometry = cfg["geometry"]
        self.region = np.array(cfg["target_region"], dtype=np.float64)  # [[x0, x1], [y0, y1]]
        self.height = float(geometry["table"]["top"]) + float(geometry["ball_radius"])

    def sample(self, rng: np.random.Generator, n: int, min_separation_from=None, separation=0.0):
        # Rejection sampling: candidates are uniform on the region; only catchable ones are kept.
        free_ee = self.world.ee[~self.world.collides]
        found = []
        while len(found) < n:
            xy = rng.uniform(self.region[:, 0], self.region[:, 1], size=(64, 2))
            points = np.column_stack([xy, np.full(len(xy), self.height)])
            nearest = np.min(np.linalg.norm(points[:, None] - free_ee[None], axis=-1), axis=1)
            for point in points[nearest < self.radius]:
                if min_separation_from is not None and \
                        np.linalg.norm(point - min_separation_from[len(found)]) < separation:
                    continue
                found.append(point)
                if len(found) == n:
                    break
        return np.array(found)


class UR10Env(EnvBase):
    """TorchRL env: reach (`stages=1`) or pick-and-place (`stages=2`) with the UR10.

    Observation: the 4 moving joint angles, tool-tip position, the current objective (ball, or goal
    once the ball is attached) and its offset from the tool tip, and for pick-and-place the
    attached flag and the goal. Subclasses say how an action moves the arm.
    """

    def __init__(self, cfg, seed: int = 0, eval_targets: bool = False):
        super().__init__(batch_size=torch.Size([]))
        self.cfg = cfg
        self.world = grid_world(cfg)  # targets are those the thesis's grid can catch
        self.sampler = TargetSampler(self.world, cfg)
        self.stages = int(cfg["stages"])
        self.max_steps = int(cfg["max_episode_steps"])
        rew = cfg["reward"]
        self.catch_radius, self.far = float(rew["catch_radius"]), float(rew["far_distance"])
        self.stage_rewards = (float(rew["reach_reward"]), float(rew["place_reward"]))
        self.far_penalty, self.shaping = float(rew["far_penalty"]), str(rew["shaping"])
        self.start_index = self.world.index(
            [int(np.argmin(np.abs(g - a))) for g, a in zip(self.world.grids, cfg["start_pose"])])
        if self.world.collides[self.start_index]:
            raise ValueError(f"start_pose {list(cfg['start_pose'])} collides with the table")
        # Held-out evaluation: a fixed target list drawn from its own seed, cycled in order. With
        # `train_targets: eval_set` training cycles through the same list (the thesis's protocol:
        # one fixed target, learned and tested); `sampled` draws a fresh target every episode.
        if cfg["train_targets"] not in ("sampled", "eval_set"):
            raise ValueError(f"train_targets must be sampled or eval_set, not {cfg['train_targets']!r}")
        fixed = eval_targets or cfg["train_targets"] == "eval_set"
        self.eval_set = self._draw_episodes(np.random.default_rng(int(cfg["eval_seed"])),
                                            int(cfg["n_eval_targets"])) if fixed else None
        self._eval_cursor = 0
        self._make_specs()
        self._set_seed(seed)

    # ------------------------------------------------------------- what subclasses provide
    def _arm_specs(self) -> dict:
        return {}

    def _arm_observation(self) -> dict:
        return {}

    def _arm_reset(self) -> None:
        raise NotImplementedError

    def _arm_move(self, action) -> bool:
        """Apply the action; True if it was blocked by the table or pedestal."""
        raise NotImplementedError

    def _ee(self) -> np.ndarray:
        raise NotImplementedError

    def _angles(self) -> np.ndarray:
        raise NotImplementedError

    # ----------------------------------------------------------------------------------- specs
    def _make_specs(self):
        obs_dim = 4 + 3 + 3 + 3 + (4 if self.stages == 2 else 0)
        self.observation_spec = Composite(
            observation=Unbounded(shape=(obs_dim,), dtype=torch.float32),
            success=Categorical(2, shape=(1,), dtype=torch.bool),
            collision=Categorical(2, shape=(1,), dtype=torch.bool),
            ee_distance=Unbounded(shape=(1,), dtype=torch.float32),
            stages_done=Bounded(0, self.stages, shape=(1,), dtype=torch.int64),
            **{self.metric_names[0]: Unbounded(shape=(1,), dtype=torch.float32)},
            **self._arm_specs(),
        )
        self.reward_spec = Unbounded(shape=(1,), dtype=torch.float32)
        self.done_spec = Composite(
            done=Categorical(2, shape=(1,), dtype=torch.bool),
            terminated=Categorical(2, shape=(1,), dtype=torch.bool),
            truncated=Categorical(2, shape=(1,), dtype=torch.bool),
        )

    @property
    def metric_names(self) -> tuple[str, ...]:
        """Per-step keys whose value at an episode's last step is the episode's metric."""
        return ("steps_to_target" if self.stages == 1 else "steps_to_complete",)

    # ------------------------------------------------------------------------------ dynamics
    def _draw_episodes(self, rng, n):
        balls = self.sampler.sample(rng, n)
        if self.stages == 1:
            return [(b, None) for b in balls]
        goals = self.sampler.sample(rng, n, min_separation_from=balls,
                                    separation=float(self.cfg["goal_separation"]))
        return list(zip(balls, goals))

    def _set_seed(self, seed):
        self.rng = np.random.default_rng(seed)
        self._eval_cursor = 0   # re-seeding an evaluation env replays the same held-out list
        return seed

    def _objective(self):
        return self.ball if self.stage == 0 or self.stages == 1 else self.goal

    def _reset(self, tensordict=None, **kwargs):
        if self.eval_set is not None:
            self.ball, self.goal = self.eval_set[self._eval_cursor % len(self.eval_set)]
            self._eval_cursor += 1
        else:
            self.ball, self.goal = self._draw_episodes(self.rng, 1)[0]
        self.stage, self.t = 0, 0
        self._arm_reset()
        self.last_distance = self._distance()
        return self._observe(reward=None, collision=False)

    def _distance(self) -> float:
        return float(np.linalg.norm(self._ee() - self._objective()))

    def _step(self, tensordict):
        collision = self._arm_move(tensordict["action"])
        self.t += 1
        distance = self._distance()
        reward = self._reward(distance)
        self.last_distance = self._distance()  # to the next objective once a stage is done
        return self._observe(reward=reward, collision=collision)

    def _reward(self, distance: float) -> float:
        """Eq. (4-1): a stage reward inside the catch radius, a penalty beyond `far_distance`, else
        the shaping term chosen in the config (see conf/task/ur10/reach.yaml for why)."""
        # `progress` pays the distance closed (in catch radii, x0.1) on every step, the catching one
        # included, so that over a stage it sums to the start distance whatever the path: the
        # shaping then never prefers a longer path, and the 0.1 step cost prefers the shortest.
        progress = (self.last_distance - distance) / self.catch_radius * 0.1 - 0.1 \
            if self.shaping == "progress" else 0.0
        if distance < self.catch_radius:
            reward = self.stage_rewards[self.stage] + progress
            self.stage += 1                      # attach the ball / release it at the goal
            return reward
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

    def _observe(self, reward, collision):
        ee, objective = self._ee(), self._objective()
        parts = [self._angles(), ee, objective, objective - ee]
        if self.stages == 2:
            parts += [[float(self.stage > 0)], self.goal]
        success = self.stage >= self.stages
        truncated = (not success) and self.t >= self.max_steps
        # The metric: actions used, or the cap when the episode ran out (the thesis's Fig. 4-13).
        steps = float(self.t) if success or not truncated else float(self.max_steps)
        out = TensorDict({
            "observation": torch.as_tensor(np.concatenate(parts), dtype=torch.float32),
            "success": torch.tensor([success]),
            "collision": torch.tensor([bool(collision)]),
            "ee_distance": torch.tensor([self._distance() if not success else 0.0],
                                        dtype=torch.float32),
            "stages_done": torch.tensor([min(self.stage, self.stages)], dtype=torch.int64),
            self.metric_names[0]: torch.tensor([steps], dtype=torch.float32),
            "done": torch.tensor([success or truncated]),
            "terminated": torch.tensor([success]),
            "truncated": torch.tensor([truncated]),
            **self._arm_observation(),
        }, batch_size=[])
        if reward is not None:
            out["reward"] = torch.tensor([reward], dtype=torch.float32)
        return out

    # ---------------------------------------------------------------------- resume support
    _STATE = ("stage", "t", "ball", "goal", "last_distance")
    _ARM_STATE: tuple[str, ...] = ()

    def get_state(self) -> dict:
        return {"rng": self.rng.bit_generator.state, "eval_cursor": self._eval_cursor,
                **{key: getattr(self, key) for key in self._STATE + self._ARM_STATE}}

    def set_state(self, state: dict) -> None:
        self.rng.bit_generator.state = state["rng"]
        self._eval_cursor = state["eval_cursor"]
        for key in self._STATE + self._ARM_STATE:
            setattr(self, key, state[key])


class UR10GridEnv(UR10Env):
    """The thesis's MDP: an action sets one joint to one of its grid angles (41 actions).

    `state_index` carries the discrete pose (and, for pick-and-place, whether the ball is attached)
    for tabular learners; `optimal_steps` is the fewest actions that complete the episode.
    """

    _ARM_STATE = ("pose", "optimal")

    @property
    def metric_names(self) -> tuple[str, ...]:
        return super().metric_names + ("optimal_steps",)

    def _arm_specs(self):
        self.action_spec = Categorical(self.world.n_actions, shape=(), dtype=torch.int64)
        return {"state_index": Categorical(self.world.n_states * self.stages, shape=(),
                                           dtype=torch.int64),
                "optimal_steps": Unbounded(shape=(1,), dtype=torch.float32)}

    def _arm_observation(self):
        attached = min(self.stage, self.stages - 1)
        return {"state_index": torch.tensor(self.pose + self.world.n_states * attached,
                                            dtype=torch.int64),
                "optimal_steps": torch.tensor([self.optimal], dtype=torch.float32)}

    def _arm_reset(self):
        self.pose = self.start_index
        self.optimal = self._optimal_steps()

    def _arm_move(self, action) -> bool:
        self.pose, blocked = self.world.move(self.pose, int(action))
        return blocked

    def _ee(self):
        return self.world.ee[self.pose]

    def _angles(self):
        return self.world.angles(self.pose)

    def _optimal_steps(self) -> float:
        to_ball = self.world.steps_to_set(self.world.catch_states(self.ball, self.catch_radius))
        if self.stages == 1:
            return float(to_ball[self.pose])
        # Pick then place: the best catching pose c minimises steps(start -> c) + steps(c -> goal).
        to_goal = self.world.steps_to_set(self.world.catch_states(self.goal, self.catch_radius))
        catch = self.world.catch_states(self.ball, self.catch_radius)
        from_start = self.world.steps_to_set(np.eye(1, self.world.n_states, self.pose, dtype=bool)[0])
        return float(np.min(np.where(catch, from_start + to_goal, np.inf)))


class UR10ContinuousEnv(UR10Env):
    """The same arm, targets and reward under continuous control, for SAC/PPO-style learners.

    An action in [-1, 1]^4 moves the four joints by up to `max_joint_step` rad each, within the
    grid's joint ranges; a move into contact with the table or pedestal is refused. Forward
    kinematics and contacts come from MuJoCo at every step.
    """

    _ARM_STATE = ("q",)

    def __init__(self, cfg, seed: int = 0, eval_targets: bool = False):
        self.arm = ArmModel(cfg["geometry"], tuple(cfg["held_joints"].values()))
        grids = [np.asarray(g, dtype=np.float64) for g in cfg["joint_grid"].values()]
        self.q_low = np.array([g.min() for g in grids])
        self.q_high = np.array([g.max() for g in grids])
        self.max_joint_step = float(cfg["max_joint_step"])
        super().__init__(cfg, seed, eval_targets)

    def _arm_specs(self):
        self.action_spec = Bounded(-1.0, 1.0, shape=(4,), dtype=torch.float32)
        return {}

    def _arm_reset(self):
        self.q = self.world.angles(self.start_index).astype(np.float64)
        self.ee_now, _ = self.arm.pose(self.q)

    def _arm_move(self, action) -> bool:
        step = np.clip(np.asarray(action, dtype=np.float64), -1.0, 1.0) * self.max_joint_step
        q = np.clip(self.q + step, self.q_low, self.q_high)
        ee, touches = self.arm.pose(q)
        if not touches:
            self.q, self.ee_now = q, ee
        return touches

    def _ee(self):
        return self.ee_now

    def _angles(self):
        return self.q

    def set_state(self, state: dict) -> None:
        super().set_state(state)
        self.ee_now, _ = self.arm.pose(self.q)


OBS_MODES = ("state",)
CONTROLS = {"grid": UR10GridEnv, "continuous": UR10ContinuousEnv}


def check(cfg) -> None:
    from tasks import TaskConfigError
    if cfg["control"] not in CONTROLS:
        raise TaskConfigError(f"task ur10/{cfg['name']} has no control {cfg['control']!r}; "
                              f"valid: {', '.join(CONTROLS)}")


def make(cfg, seed: int, evaluation: bool = False) -> UR10Env:
    if isinstance(cfg, DictConfig):
        cfg = OmegaConf.to_container(cfg, resolve=True)
    return CONTROLS[cfg["control"]](cfg, seed=seed, eval_targets=evaluation)
