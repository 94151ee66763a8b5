"""KELO omnidirectional base + Franka arm: navigation, manipulation and whole-body manipulation
(whole_body_manipulation_thesis §III-A, §IV; `kelo/navigation`, `kelo/manipulation`, `kelo/whole_body`).

The thesis's simulator (KeloFrankaSim) is closed; this is an open MuJoCo model built here:
- The base: a chassis on four KELO-style caster modules. Each module is a passive pivot (vertical
  hinge, the wheel axle trailing it by `caster_offset`) carrying two hub wheels that turn on their
  own axles, so the platform moves only through wheel-floor friction. `base_control: passive`
  drives the chassis with a twist servo (vx, vy, omega in the chassis frame, AS1) and leaves every
  wheel and pivot free, as "a force is applied on the mobile base ... individual wheels move under
  the effect of the platform force"; `active4` / `active8` drive the hub wheels by velocity servos
  (AS2: one speed per module, both hub wheels; AS3: one per hub wheel) in [-60, 60] rad/s.
- The arm: the Panda's kinematics (Franka's published joint frames; no FR3 model ships offline),
  capsule links, gravity compensated as Franka's controllers do, with the thesis's joint limits
  (Table I) where it gives them and FR3's elsewhere. An end-effector body carries a force sensor.
- Simulation dt 1 ms, each agent step 10 physics steps (control frequency 10), all in config.
"""
from __future__ import annotations

import copy
import math
from types import SimpleNamespace

import mujoco
import numpy as np
import torch
from tensordict import TensorDict
from torchrl.data import Bounded, Categorical, Composite, Unbounded
from torchrl.envs import EnvBase

from tasks import TaskConfigError, plain

OBS_MODES = ("state",)
TASKS = ("navigation", "manipulation", "whole_body")
BASE_CONTROLS = ("passive", "active4", "active8")
ARM_CONTROLS = ("position", "velocity")

# Panda joint frames (parent-frame position, quaternion), link masses and capsule radii.
PANDA_JOINTS = (
    ((0, 0, 0.333), (1, 0, 0, 0)),
    ((0, 0, 0), (1, -1, 0, 0)),
    ((0, -0.316, 0), (1, 1, 0, 0)),
    ((0.0825, 0, 0), (1, 1, 0, 0)),
    ((-0.0825, 0.384, 0), (1, -1, 0, 0)),
    ((0, 0, 0), (1, 1, 0, 0)),
    ((0.088, 0, 0), (1, 1, 0, 0)),
)
PANDA_MASS = (4.97, 0.65, 3.23, 3.59, 1.23, 1.67, 0.74)
FLANGE = 0.107      # link 7 to flange
HAND = 0.1034       # flange to the fingertip centre (the end-effector point)
ARM_LINK_RADIUS = 0.06
# FR3 joint limits (Franka datasheet); the thesis's Table I prints joints 1, 2 and 4 (its "joint 3"
# row is the elbow, joint 4: (-3.0421, -0.1518) is FR3's joint-4 range).
FR3_LIMITS = ((-2.7437, 2.7437), (-1.7837, 1.7837), (-2.9007, 2.9007), (-3.0421, -0.1518),
              (-2.8065, 2.8065), (0.5445, 4.5169), (-3.0159, 3.0159))
MOVED_JOINTS = (0, 1, 3)   # joints 1, 2 and 4 (§IV-C)
HELD_JOINTS = [j for j in range(7) if j not in MOVED_JOINTS]


def _arm_mjcf(geometry: dict, arm_control: str) -> tuple[str, str]:
    """The arm's body chain and its actuators."""
    body, close, actuators = [], [], []
    for i, ((pos, quat), mass) in enumerate(zip(PANDA_JOINTS, PANDA_MASS)):
        child = PANDA_JOINTS[i + 1][0] if i + 1 < len(PANDA_JOINTS) else (0, 0, FLANGE)
        lo, hi = FR3_LIMITS[i]
        body.append(
            f'<body name="link{i + 1}" pos="{pos[0]} {pos[1]} {pos[2]}" quat="{quat[0]} {quat[1]} '
            f'{quat[2]} {quat[3]}" gravcomp="1">'
            f'<joint name="joint{i + 1}" range="{lo} {hi}" damping="{geometry["arm_damping"]}" '
            f'armature="0.1"/>'
            + (f'<geom class="arm" type="capsule" fromto="0 0 0 {child[0]} {child[1]} {child[2]}" '
               f'mass="{mass}"/>' if any(child) else f'<geom class="arm" type="sphere" mass="{mass}"/>'))
        close.append("</body>")
        velocity_joint = arm_control == "velocity" and i in MOVED_JOINTS
        if velocity_joint:
            actuators.append(f'<velocity name="arm{i + 1}" joint="joint{i + 1}" '
                             f'kv="{geometry["arm_kv"]}" forcerange="-87 87"/>')
        else:
            actuators.append(f'<position name="arm{i + 1}" joint="joint{i + 1}" '
                             f'kp="{geometry["arm_kp"]}" kv="{geometry["arm_kp"] / 10}" '
                             f'forcerange="-87 87"/>')
    hand = (f'<body name="hand" pos="0 0 {FLANGE}" gravcomp="1">'
            f'<geom class="arm" type="capsule" fromto="0 0 0 0 0 {HAND - 0.02}" size="0.04" mass="0.73"/>'
            f'<site name="ee" pos="0 0 {HAND}" size="0.01" rgba="1 0 0 1"/></body>')
    column = (f'<geom class="arm" type="capsule" fromto="0 0 {ARM_LINK_RADIUS} 0 0 '
              f'{PANDA_JOINTS[0][0][2] - ARM_LINK_RADIUS}" mass="2.9"/>')   # link 0
    return column + "".join(body) + hand + "".join(close), "".join(actuators)


def build_mjcf(geometry: dict, base_control: str, arm_control: str, with_table: bool) -> str:
    """The MJCF of the robot on a floor (and, for manipulation, the table in front of it)."""
    g = geometry
    half_x, half_y, half_z = g["chassis_size"]
    wheel_r = z_wheel = g["wheel_radius"]   # wheel centres sit one radius above the floor
    z_chassis = z_wheel + g["wheel_to_chassis"] + half_z
    modules, actuators = [], []
    for m, (sx, sy) in enumerate(((1, 1), (1, -1), (-1, 1), (-1, -1))):
        wheels = []
        for w, side in enumerate((1, -1)):
            name = f"wheel{m}_{w}"
            wheels.append(
                f'<body name="{name}" pos="{-g["caster_offset"]} {side * g["hub_spacing"] / 2} 0">'
                f'<joint name="{name}" axis="0 1 0" damping="0.01"/>'
                f'<geom class="wheel" type="sphere" size="{wheel_r}" mass="0.5"/></body>')
            if base_control == "active8":
                actuators.append(f'<velocity name="{name}" joint="{name}" kv="{g["wheel_kv"]}" '
                                 f'ctrlrange="-60 60" forcerange="-{g["wheel_torque"]} {g["wheel_torque"]}"/>')
        if base_control == "active4":
            # One speed for both hub wheels of a module (AS2): a fixed tendon couples them.
            actuators.append(f'<velocity name="module{m}" tendon="module{m}" kv="{g["wheel_kv"]}" '
                             f'ctrlrange="-60 60" forcerange="-{2 * g["wheel_torque"]} {2 * g["wheel_torque"]}"/>')
        modules.append(
            f'<body name="pivot{m}" pos="{sx * g["module_x"]} {sy * g["module_y"]} {z_wheel - z_chassis}">'
            f'<joint name="pivot{m}" axis="0 0 1" damping="{g["pivot_damping"]}"/>'
            f'<geom type="cylinder" size="0.03 0.02" pos="0 0 0.04" mass="1.0" contype="0" conaffinity="0"/>'
            + "".join(wheels) + "</body>")
    tendons = "".join(
        f'<fixed name="module{m}"><joint joint="wheel{m}_0" coef="0.5"/><joint joint="wheel{m}_1" coef="0.5"/></fixed>'
        for m in range(4)) if base_control == "active4" else ""
    if base_control == "passive":
        # A twist servo on the chassis frame: force (torque) proportional to the velocity error.
        for name, gear, kv, limit in (("vx", "1 0 0 0 0 0", g["twist_kv"], g["twist_force"]),
                                      ("vy", "0 1 0 0 0 0", g["twist_kv"], g["twist_force"]),
                                      ("omega", "0 0 0 0 0 1", g["twist_kv_yaw"], g["twist_torque"])):
            actuators.append(f'<velocity name="{name}" site="base" gear="{gear}" kv="{kv}" '
                             f'ctrlrange="-1 1" forcerange="-{limit} {limit}"/>')
    arm_body, arm_actuators = _arm_mjcf(g, arm_control)
    t = g["table"]
    # A solid workbench: the base cannot pass under it, so driving into it is a collision (eq. 12).
    table = (f'<body name="table" pos="{t["x"] + t["depth"] / 2} 0 {t["height"] / 2}">'
             f'<geom name="table" class="table" type="box" size="{t["depth"] / 2} {t["width"] / 2} '
             f'{t["height"] / 2}"/></body>') if with_table else ""
    ax, az = g["arm_mount"]
    return f"""
<mujoco model="kelo_fr3">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="{g['timestep']}" integrator="implicitfast"/>
  <default>
    <!-- contype/conaffinity bits: 1 world and chassis, 2 arm, 4 wheels. The arm touches the table,
         floor and chassis but not itself; wheels touch the floor and table. -->
    <default class="arm"><geom size="{ARM_LINK_RADIUS}" contype="2" conaffinity="0" rgba="0.9 0.9 0.9 1"/></default>
    <default class="wheel"><geom contype="4" conaffinity="0" friction="1 0.005 0.0001" rgba="0.2 0.2 0.2 1"/></default>
    <default class="table"><geom contype="1" conaffinity="3" rgba="0.6 0.45 0.3 1"/></default>
  </default>
  <worldbody>
    <light pos="0 0 4" dir="0 0 -1"/>
    <geom name="floor" type="plane" size="30 30 0.1" contype="1" conaffinity="5" rgba="0.8 0.8 0.8 1"/>
    <body name="chassis" pos="0 0 {z_chassis}">
      <freejoint name="base"/>
      <site name="base" pos="0 0 0" size="0.01"/>
      <geom name="chassis" type="box" size="{half_x} {half_y} {half_z}" mass="{g['chassis_mass']}"
            contype="1" conaffinity="2" rgba="0.3 0.3 0.35 1"/>
      {''.join(modules)}
      <body name="arm_base" pos="{ax} 0 {half_z + az}">{arm_body}</body>
    </body>
    {table}
    <site name="target" pos="0 0 -1" size="0.015" rgba="0 1 0 0.6"/>
  </worldbody>
  <tendon>{tendons}</tendon>
  <actuator>{''.join(actuators)}{arm_actuators}</actuator>
  <sensor><force name="ee_force" site="ee"/></sensor>
</mujoco>"""


def wrap_angle(angle):
    return (angle + np.pi) % (2 * np.pi) - np.pi


def to_base_frame(point_xy, base_xy, yaw):
    """Eq. (10): a world xy point in the base frame."""
    c, s = math.cos(yaw), math.sin(yaw)
    dx, dy = point_xy[0] - base_xy[0], point_xy[1] - base_xy[1]
    return np.array([c * dx + s * dy, -s * dx + c * dy])


class Robot:
    """The simulated robot: reset to a pose, apply base and arm commands, step, read state."""

    def __init__(self, cfg: dict, with_table: bool):
        self.geometry = g = cfg["geometry"]
        self.base_control, self.arm_control = cfg["base_control"], cfg["arm_control"]
        xml = build_mjcf(g, self.base_control, self.arm_control, with_table)
        self.model = mujoco.MjModel.from_xml_string(xml)  # own copy: the target marker moves
        self.data = mujoco.MjData(self.model)
        self.substeps = int(cfg["control_frequency"])
        self.dt = self.substeps * self.model.opt.timestep          # one agent step, seconds
        m = self.model
        self.arm_qpos = np.array([m.jnt_qposadr[m.joint(f"joint{i + 1}").id] for i in range(7)])
        self.arm_dof = np.array([m.jnt_dofadr[m.joint(f"joint{i + 1}").id] for i in range(7)])
        self.arm_ctrl = np.array([m.actuator(f"arm{i + 1}").id for i in range(7)])
        names = {"passive": ("vx", "vy", "omega"), "active4": tuple(f"module{k}" for k in range(4)),
                 "active8": tuple(f"wheel{k}_{w}" for k in range(4) for w in (0, 1))}
        self.base_ctrl = np.array([m.actuator(n).id for n in names[self.base_control]])
        self.ee_site, self.target_site = m.site("ee").id, m.site("target").id
        self.force_adr = m.sensor_adr[m.sensor("ee_force").id]
        self.chassis = m.body("chassis").id
        self.chassis_geom = m.geom("chassis").id
        hand = m.body("hand").id
        self.is_table = (m.geom_bodyid == m.body("table").id) if with_table else np.zeros(m.ngeom, bool)
        self.is_body = (m.body_rootid[m.geom_bodyid] == self.chassis) & (m.geom_bodyid != hand)
        self.q0 = np.array(cfg["arm_q0"], dtype=float)
        lo, hi = np.array(FR3_LIMITS).T
        selected = cfg["arm_selected_range"]
        for j, key in zip(MOVED_JOINTS, ("joint1", "joint2", "joint4")):
            lo[j], hi[j] = selected[key]
        self.arm_low, self.arm_high = lo, hi
        self._home = self._settle(int(cfg["settle_steps"]))

    def _settle(self, steps: int) -> np.ndarray:
        """Drop the robot onto its wheels once, at yaw 0 with the arm at Q0; resets reuse the
        settled state moved rigidly in the plane (the floor is flat)."""
        d = self.data
        mujoco.mj_resetData(self.model, d)
        d.qpos[self.arm_qpos] = self.q0
        self.arm_target = self.q0.copy()
        self._write_arm_ctrl(np.zeros(3))
        mujoco.mj_step(self.model, d, nstep=steps)
        d.qvel[:] = 0.0
        home = d.qpos.copy()
        home[0:2] = 0.0
        yaw = self._yaw(home[3:7])
        home[3:7] = self._yaw_quat(-yaw, home[3:7])
        return home

    @staticmethod
    def _yaw(quat) -> float:
        w, x, y, z = quat
        return math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))

    @staticmethod
    def _yaw_quat(yaw: float, quat) -> np.ndarray:
        out = np.empty(4)
        mujoco.mju_mulQuat(out, np.array([math.cos(yaw / 2), 0, 0, math.sin(yaw / 2)]), np.asarray(quat))
        return out

    def reset(self, base_xy, base_yaw: float) -> None:
        d = self.data
        mujoco.mj_resetData(self.model, d)
        d.qpos[:] = self._home
        d.qpos[0:2] = base_xy
        d.qpos[3:7] = self._yaw_quat(base_yaw, self._home[3:7])
        self.arm_target = self.q0.copy()
        d.ctrl[:] = 0.0
        self._write_arm_ctrl(np.zeros(3))
        mujoco.mj_forward(self.model, d)

    # ------------------------------------------------------------------------------ commands
    def command_base(self, action) -> None:
        self.data.ctrl[self.base_ctrl] = action

    def command_arm(self, action) -> None:
        """`action` in [-1, 1]^3 for joints 1, 2, 4: a target displacement of `position_step` rad
        (position control) or a velocity of `velocity` rad/s (velocity control)."""
        self._write_arm_ctrl(np.clip(np.asarray(action, dtype=float), -1.0, 1.0))

    def _write_arm_ctrl(self, action) -> None:
        g, d = self.geometry, self.data
        moved = list(MOVED_JOINTS)
        if self.arm_control == "position":
            self.arm_target[moved] += action * g["position_step"]
            self.arm_target = np.clip(self.arm_target, self.arm_low, self.arm_high)
            d.ctrl[self.arm_ctrl] = self.arm_target
            return
        q = d.qpos[self.arm_qpos[moved]]
        velocity = action * g["joint_velocity"]
        # Never drive a joint out of its selected range (Table I).
        velocity[(q >= self.arm_high[moved]) & (velocity > 0)] = 0.0
        velocity[(q <= self.arm_low[moved]) & (velocity < 0)] = 0.0
        d.ctrl[self.arm_ctrl[HELD_JOINTS]] = self.arm_target[HELD_JOINTS]
        d.ctrl[self.arm_ctrl[moved]] = velocity

    def step(self) -> None:
        mujoco.mj_step(self.model, self.data, nstep=self.substeps)

    # ---------------------------------------------------------------------------------- state
    def base_pose(self) -> tuple[np.ndarray, float]:
        return self.data.qpos[0:2].copy(), self._yaw(self.data.qpos[3:7])

    def base_twist(self) -> np.ndarray:
        """(vx, vy, omega) in the chassis frame (free joint: world linear, local angular velocity)."""
        _, yaw = self.base_pose()
        v_world = self.data.qvel[0:2]
        c, s = math.cos(yaw), math.sin(yaw)
        return np.array([c * v_world[0] + s * v_world[1], -s * v_world[0] + c * v_world[1],
                         self.data.qvel[5]])

    def arm_q(self) -> np.ndarray:
        return self.data.qpos[self.arm_qpos].copy()

    def ee(self) -> np.ndarray:
        return self.data.site_xpos[self.ee_site].copy()

    def ee_force(self) -> float:
        return float(np.linalg.norm(self.data.sensordata[self.force_adr:self.force_adr + 3]))

    def body_touches_table(self) -> bool:
        """A contact between the table and any part of the robot but the hand (whose contacts
        the end-effector force sensor reports)."""
        contacts = self.data.contact
        first, second = contacts.geom1, contacts.geom2
        return bool(np.any((self.is_table[first] & self.is_body[second]) |
                           (self.is_table[second] & self.is_body[first])))

    def show_target(self, xyz) -> None:
        self.model.site_pos[self.target_site] = xyz

    def get_state(self) -> dict:
        spec = mujoco.mjtState.mjSTATE_INTEGRATION
        state = np.empty(mujoco.mj_stateSize(self.model, spec))
        mujoco.mj_getState(self.model, self.data, state, spec)
        return {"mj": state, "arm_target": self.arm_target.copy()}

    def set_state(self, state: dict) -> None:
        mujoco.mj_setState(self.model, self.data, state["mj"], mujoco.mjtState.mjSTATE_INTEGRATION)
        self.arm_target = state["arm_target"].copy()
        mujoco.mj_forward(self.model, self.data)


def _vector(n: int):
    return Unbounded(shape=(n,), dtype=torch.float32)


def _flag():
    return Categorical(2, shape=(1,), dtype=torch.bool)


def _scalar():
    return Unbounded(shape=(1,), dtype=torch.float32)


class KeloEnv(EnvBase):
    """What the three tasks share: the robot, the episode clock, the evaluation cases, the done
    flags, resume. A subclass samples its episodes, applies an action and scores the result.

    Evaluation envs cycle through the task's fixed `eval_cases` (the thesis's test protocols,
    Tables V, VII, IX); every per-episode metric is also reported per case (`<metric>@<case>`).
    """

    uses_table = True
    metrics: tuple[str, ...] = ()
    # Per-step positions kept from the final evaluation (trajectories.csv, Figs. 8 and 10).
    trace_columns = ("base_x", "base_y", "ee_x", "ee_y", "ee_z", "goal_x", "goal_y", "goal_z")

    def __init__(self, cfg: dict, seed: int = 0, evaluation: bool = False):
        super().__init__(batch_size=torch.Size([]))
        self.cfg, self.evaluation = cfg, evaluation
        self.robot = Robot(cfg, with_table=self.uses_table)
        self.max_steps = int(cfg["eval_max_episode_steps"] if evaluation else cfg["max_episode_steps"])
        self.cases = list((cfg.get("eval_cases") or {}).items()) if evaluation else []
        self.ep = SimpleNamespace()
        self.observation_spec = Composite(
            success=_flag(), collision=_flag(), case=Categorical(max(len(self.cases), 1), shape=(1,), dtype=torch.int64),
            episode_step=Unbounded(shape=(1,), dtype=torch.int64), trace=_vector(len(self.trace_columns)),
            **{key: _scalar() for key in self.metrics}, **self._observation_specs())
        self.action_spec = self._action_spec()
        self.reward_spec = _scalar()
        self.done_spec = Composite(done=_flag(), terminated=_flag(), truncated=_flag())
        self._set_seed(seed)

    # ------------------------------------------------------------------ what subclasses provide
    def _observation_specs(self) -> dict:
        raise NotImplementedError

    def _action_spec(self):
        raise NotImplementedError

    def _start_episode(self, case) -> None:
        """Place the robot and the goal; `case` is an evaluation case's value or None (sample)."""
        raise NotImplementedError

    def _apply(self, action) -> None:
        raise NotImplementedError

    def _score(self) -> tuple[float, bool, bool, bool]:
        """(reward, success, collision, terminated) after a step."""
        raise NotImplementedError

    def _observation(self) -> dict:
        raise NotImplementedError

    def _goal(self) -> np.ndarray:
        """The point the task drives to, in the world frame (3,)."""
        raise NotImplementedError

    # ----------------------------------------------------------------------------- TorchRL API
    def _set_seed(self, seed):
        self.rng = np.random.default_rng(seed)
        self._cursor = 0   # re-seeding an evaluation env replays the same cases
        return seed

    def _reset(self, tensordict=None, **kwargs):
        # The episode's state lives in a plain namespace: an attribute write on the env (an
        # nn.Module) costs ~20 us, a third of a step's overhead when made per step.
        self.ep = SimpleNamespace(case_index=self._cursor % len(self.cases) if self.cases else 0,
                                  t=0, success=False, collision=False)
        self._cursor += 1
        self._start_episode(self.cases[self.ep.case_index][1] if self.cases else None)
        return self._tensordict(reward=None, terminated=False)

    def _step(self, tensordict):
        self._apply(tensordict["action"].numpy())
        self.robot.step()
        self.ep.t += 1
        reward, self.ep.success, self.ep.collision, terminated = self._score()
        return self._tensordict(reward=reward, terminated=terminated)

    def _tensordict(self, reward, terminated: bool) -> TensorDict:
        ep = self.ep
        truncated = not terminated and ep.t >= self.max_steps
        values = self._observation()
        xy, _ = self.robot.base_pose()
        values["trace"] = np.concatenate([xy, self.robot.ee(), self._goal()])
        if reward is not None:
            values["reward"] = reward
        # One float buffer, one bool and one int tensor, split into per-key views: a tensor per
        # key would cost more than the rest of the step's bookkeeping.
        arrays = [np.asarray(value, dtype=np.float32).reshape(-1) for value in values.values()]
        floats = torch.from_numpy(np.concatenate(arrays)).split([a.size for a in arrays])
        flags = torch.tensor([ep.success, ep.collision, terminated or truncated, terminated, truncated]).split(1)
        counters = torch.tensor([ep.case_index, ep.t]).split(1)
        return TensorDict({**dict(zip(values, floats)),
                           **dict(zip(("success", "collision", "done", "terminated", "truncated"), flags)),
                           "case": counters[0], "episode_step": counters[1]}, batch_size=[])

    @property
    def case_names(self) -> list[str]:
        return [name for name, _ in self.cases]

    # --------------------------------------------------------------------------------- resume
    def get_state(self) -> dict:
        return {"rng": self.rng.bit_generator.state, "cursor": self._cursor, "robot": self.robot.get_state(),
                "episode": copy.deepcopy(vars(self.ep))}

    def set_state(self, state: dict) -> None:
        self.rng.bit_generator.state = state["rng"]
        self._cursor = state["cursor"]
        self.ep = SimpleNamespace(**copy.deepcopy(state["episode"]))
        self.robot.set_state(state["robot"])
        self._restored()

    def _restored(self) -> None:
        """Re-derive what depends on restored fields (the target marker)."""


def _case_reward(cases, previous: float, current: float) -> float:
    """Eqs. (7), (9), (12): the first case that holds pays its reward; otherwise the kernel
    G(d_{t-1}, d_t), the distance closed this step."""
    for holds, reward in cases:
        if holds:
            return float(reward)
    return previous - current


class NavigationEnv(KeloEnv):
    """§IV-B: drive the base to a goal `goal_distance` away; obs (d_g/10, theta_g, vx, vy, omega);
    reward eq. (7). Metrics of Table V: peak deviation from the straight line, time, path length."""

    uses_table = False
    metrics = ("peak_deviation", "time_to_goal", "trajectory_length", "final_distance")

    def _observation_specs(self):
        return {"observation": _vector(5)}

    def _action_spec(self):
        limit = {"passive": 1.0, "active4": 60.0, "active8": 60.0}[self.cfg["base_control"]]
        n = len(self.robot.base_ctrl)
        return Bounded(-limit, limit, shape=(n,), dtype=torch.float32)

    def _start_episode(self, case):
        if case is None:
            yaw = float(self.rng.uniform(-np.pi, np.pi))
            bearing = float(self.rng.uniform(-np.pi, np.pi))
            self.ep.start = np.zeros(2)
            self.ep.goal = self.cfg["goal_distance"] * np.array([np.cos(bearing), np.sin(bearing)])
        else:
            yaw, self.ep.start, self.ep.goal = 0.0, np.zeros(2), np.array(case, dtype=float)
        self.robot.reset(self.ep.start, yaw)
        self.robot.show_target([*self.ep.goal, 0.01])
        self.ep.previous_distance = float(np.linalg.norm(self.ep.goal - self.ep.start))
        self.ep.peak, self.ep.length, self.ep.last_xy = 0.0, 0.0, self.ep.start.copy()

    def _restored(self):
        self.robot.show_target([*self.ep.goal, 0.01])

    def _goal(self):
        return np.array([*self.ep.goal, 0.0])

    def _apply(self, action):
        self.robot.command_base(action)
        self.robot.command_arm(np.zeros(3))

    def _score(self):
        rew = self.cfg["reward"]
        xy, _ = self.robot.base_pose()
        distance = float(np.linalg.norm(self.ep.goal - xy))
        line = self.ep.goal - self.ep.start
        offset = xy - self.ep.start
        self.ep.peak = max(self.ep.peak, abs(line[0] * offset[1] - line[1] * offset[0]) / np.linalg.norm(line))
        self.ep.length += float(np.linalg.norm(xy - self.ep.last_xy))
        self.ep.last_xy = xy
        success = distance <= rew["goal_radius"]
        wander = distance > rew["look_ahead"]
        reward = _case_reward(((success, rew["goal_reward"]), (wander, rew["wander_penalty"])),
                              self.ep.previous_distance, distance)
        self.ep.previous_distance = distance
        return reward, success, False, success or wander

    def _observation(self):
        xy, yaw = self.robot.base_pose()
        to_goal = self.ep.goal - xy
        heading = wrap_angle(math.atan2(to_goal[1], to_goal[0]) - yaw)
        obs = np.concatenate([[np.linalg.norm(to_goal) / self.cfg["reward"]["look_ahead"], heading],
                              self.robot.base_twist()])
        return {"observation": obs, "peak_deviation": self.ep.peak, "time_to_goal": self.ep.t * self.robot.dt,
                "trajectory_length": self.ep.length, "final_distance": np.linalg.norm(to_goal)}


def arm_action(index: int) -> np.ndarray:
    """One of the 27 discrete manipulation actions as (-1 | 0 | 1) for joints 1, 2 and 4."""
    return np.array([index // 9 % 3, index // 3 % 3, index % 3], dtype=float) - 1.0


class _ArmTarget:
    """Target sampling and eq. (9), shared by manipulation and whole-body manipulation."""

    def _sample_target(self) -> np.ndarray:
        """Radius 0.58-0.68 m from the arm base and bearing +-1.2 rad, for a robot at the origin
        facing +x, at the target plane's height (§IV-C, Fig. 6)."""
        t = self.cfg["target"]
        radius = self.rng.uniform(*t["radius"])
        bearing = self.rng.uniform(-t["bearing"], t["bearing"])
        mount = self.cfg["geometry"]["arm_mount"][0]
        return np.array([mount + radius * np.cos(bearing), radius * np.sin(bearing), t["height"]])

    def _ee_distance(self) -> float:
        return float(np.linalg.norm(self.robot.ee() - self.ep.target))

    def _goal(self):
        return self.ep.target

    def _manipulation_reward(self) -> tuple[float, bool, bool]:
        """Eq. (9): (reward, reached, collided)."""
        rew = self.cfg["reward"]
        distance = self._ee_distance()
        self.ep.min_distance = min(self.ep.min_distance, distance)
        reached, collided = distance < rew["target_radius"], self.robot.ee_force() > rew["collision_force"]
        reward = _case_reward(((reached, rew["target_reward"]), (collided, rew["collision_penalty"])),
                              self.ep.previous_ee_distance, distance)
        self.ep.previous_ee_distance = distance
        return reward, reached, collided


class ManipulationEnv(_ArmTarget, KeloEnv):
    """§IV-C: move the end effector to a target over the table with joints 1, 2 and 4; 27 discrete
    actions; obs (Q_pos, EE_pos, G_xy); reward eq. (9); the base holds still (zero twist).
    Metrics of Table VII: reached within `success_radius` (0.035 m), collision, final error."""

    metrics = ("reached", "final_error")

    def _observation_specs(self):
        return {"observation": _vector(12)}

    def _action_spec(self):
        return Categorical(27, shape=(), dtype=torch.int64)

    def _start_episode(self, case):
        self.robot.reset(np.zeros(2), 0.0)
        self.ep.target = np.array(case, dtype=float) if case is not None else self._sample_target()
        self.robot.show_target(self.ep.target)
        self.ep.previous_ee_distance = self.ep.min_distance = self._ee_distance()

    def _restored(self):
        self.robot.show_target(self.ep.target)

    def _apply(self, action):
        self.robot.command_base(np.zeros(len(self.robot.base_ctrl)))
        self.robot.command_arm(arm_action(int(action)))

    def _score(self):
        reward, reached, collided = self._manipulation_reward()
        return reward, reached, collided, reached or collided

    def _observation(self):
        return {"observation": np.concatenate([self.robot.arm_q(), self.robot.ee(), self.ep.target[:2]]),
                "reached": float(self.ep.min_distance <= self.cfg["reward"]["success_radius"]),
                "final_error": self._ee_distance()}


class WholeBodyEnv(_ArmTarget, KeloEnv):
    """§IV-D: the target is usually beyond the arm's reach from where the base starts.

    Keys: `obs_high` (eq. 11: d_g, theta_g, vx, vy, omega, EE_pos, G_xy, world frame), `obs_nav`
    (the navigation observation towards the target), `obs_man` (the manipulation observation with
    EE and target in the base frame, eq. 10), and `observation` (obs_high + Q_pos) for a flat
    policy. `reward_nav` is eq. (12), `reward_man` eq. (9); `reward` (the flat policy's) is eq. (9)
    plus eq. (12)'s collision and wander penalties. The action is one flat vector: the base twist
    (passive control) and joints 1, 2, 4 in [-1, 1]; a hierarchical policy fills one half of it.
    Metrics of Table IX: the end effector's path length and its final error.
    """

    metrics = ("reached", "final_error", "ee_trajectory_length")

    def _observation_specs(self):
        return {"observation": _vector(17), "obs_high": _vector(10), "obs_nav": _vector(5),
                "obs_man": _vector(12), "reward_nav": _scalar(), "reward_man": _scalar()}

    def _action_spec(self):
        return Bounded(-1.0, 1.0, shape=(6,), dtype=torch.float32)

    def _start_episode(self, case):
        start = self.cfg["start"]
        self.ep.target = self._sample_target()
        if case is None:   # anywhere within `max_distance` of the table edge, facing it roughly
            behind = self.rng.uniform(0.0, start["max_distance"])
            front = self.cfg["geometry"]["table"]["x"] - self.cfg["geometry"]["chassis_size"][0] - start["clearance"]
            xy = np.array([front - behind, self.rng.uniform(-start["lateral"], start["lateral"])])
            yaw = self.rng.uniform(-start["yaw"], start["yaw"])
        else:              # evaluation: the base `case` metres behind the target, facing it
            xy, yaw = self.ep.target[:2] - np.array([float(case), 0.0]), 0.0
        self.robot.reset(xy, yaw)
        self.robot.show_target(self.ep.target)
        self.ep.previous_ee_distance = self.ep.min_distance = self._ee_distance()
        self.ep.previous_base_distance = self._base_distance()
        self.ep.ee_length, self.ep.last_ee = 0.0, self.robot.ee()
        self.ep.reward_nav = self.ep.reward_man = 0.0

    def _restored(self):
        self.robot.show_target(self.ep.target)

    def _base_distance(self) -> float:
        xy, _ = self.robot.base_pose()
        return float(np.linalg.norm(self.ep.target[:2] - xy))

    def _apply(self, action):
        self.robot.command_base(action[:3])
        self.robot.command_arm(action[3:])

    def _score(self):
        rew = self.cfg["reward"]
        self.ep.reward_man, reached, ee_collided = self._manipulation_reward()
        base_distance = self._base_distance()
        base_collided = self.robot.body_touches_table()
        wander = base_distance > rew["wander_distance"]
        self.ep.reward_nav = _case_reward(((base_collided, rew["collision_penalty"]),   # eq. (12)
                                        (wander, rew["wander_penalty"])),
                                       self.ep.previous_base_distance, base_distance)
        self.ep.previous_base_distance = base_distance
        ee = self.robot.ee()
        self.ep.ee_length += float(np.linalg.norm(ee - self.ep.last_ee))
        self.ep.last_ee = ee
        penalty = rew["collision_penalty"] if base_collided and not ee_collided else \
            rew["wander_penalty"] if wander else 0.0
        collided = ee_collided or base_collided
        return self.ep.reward_man + penalty, reached, collided, reached or collided or wander

    def _observation(self):
        robot, target = self.robot, self.ep.target
        xy, yaw = robot.base_pose()
        twist, ee, q = robot.base_twist(), robot.ee(), robot.arm_q()
        to_target = target[:2] - xy
        distance = float(np.linalg.norm(to_target))
        heading = wrap_angle(math.atan2(to_target[1], to_target[0]) - yaw)
        obs_nav = np.concatenate([[distance / self.cfg["reward"]["look_ahead"], heading], twist])
        obs_high = np.concatenate([[distance, heading], twist, ee, target[:2]])
        ee_base = np.concatenate([to_base_frame(ee[:2], xy, yaw), ee[2:]])
        obs_man = np.concatenate([q, ee_base, to_base_frame(target[:2], xy, yaw)])
        return {"observation": np.concatenate([obs_high, q]), "obs_high": obs_high, "obs_nav": obs_nav,
                "obs_man": obs_man, "reward_nav": self.ep.reward_nav, "reward_man": self.ep.reward_man,
                "reached": float(self.ep.min_distance <= self.cfg["reward"]["success_radius"]),
                "final_error": self._ee_distance(), "ee_trajectory_length": self.ep.ee_length}


ENVS = {"navigation": NavigationEnv, "navigation_active4": NavigationEnv, "navigation_active8": NavigationEnv,
        "manipulation": ManipulationEnv, "manipulation_velocity": ManipulationEnv, "whole_body": WholeBodyEnv}


def check(cfg) -> None:
    cfg = plain(cfg)
    if cfg["name"] not in ENVS:
        raise TaskConfigError(f"unknown kelo task {cfg['name']!r}; valid: {', '.join(ENVS)}")
    if cfg["base_control"] not in BASE_CONTROLS:
        raise TaskConfigError(f"task.base_control={cfg['base_control']!r} is not one of "
                              f"{', '.join(BASE_CONTROLS)}")
    if cfg["arm_control"] not in ARM_CONTROLS:
        raise TaskConfigError(f"task.arm_control={cfg['arm_control']!r} is not one of {', '.join(ARM_CONTROLS)}")
    if not cfg["name"].startswith("navigation") and cfg["base_control"] != "passive":
        raise TaskConfigError(f"kelo/{cfg['name']} drives the base by twist only: task.base_control "
                              f"must be passive (active wheel control is a navigation setting, Table IV)")


def make(cfg, seed: int, evaluation: bool = False):
    cfg = plain(cfg)
    return ENVS[cfg["name"]](cfg, seed=seed, evaluation=evaluation)
