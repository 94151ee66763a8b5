"""The KELO + Franka simulator (whole_body_manipulation_thesis §III-A): an open MuJoCo model and
the robot it simulates; the tasks on it are tasks/kelo_fr3.py.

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

import math

import mujoco
import numpy as np

from tasks.base import mujoco_state, set_mujoco_state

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
               f'mass="{mass}"/>' if any(child)
               else f'<geom class="arm" type="sphere" mass="{mass}"/>'))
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
            f'<geom class="arm" type="capsule" fromto="0 0 0 0 0 {HAND - 0.02}" size="0.04" '
            f'mass="0.73"/>'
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
                                 f'ctrlrange="-60 60" forcerange="-{g["wheel_torque"]} '
                                 f'{g["wheel_torque"]}"/>')
        if base_control == "active4":
            # One speed for both hub wheels of a module (AS2): a fixed tendon couples them.
            actuators.append(f'<velocity name="module{m}" tendon="module{m}" kv="{g["wheel_kv"]}" '
                             f'ctrlrange="-60 60" forcerange="-{2 * g["wheel_torque"]} '
                             f'{2 * g["wheel_torque"]}"/>')
        modules.append(
            f'<body name="pivot{m}" '
            f'pos="{sx * g["module_x"]} {sy * g["module_y"]} {z_wheel - z_chassis}">'
            f'<joint name="pivot{m}" axis="0 0 1" damping="{g["pivot_damping"]}"/>'
            f'<geom type="cylinder" size="0.03 0.02" pos="0 0 0.04" mass="1.0" contype="0" '
            f'conaffinity="0"/>'
            + "".join(wheels) + "</body>")
    tendons = "".join(
        f'<fixed name="module{m}"><joint joint="wheel{m}_0" coef="0.5"/>'
        f'<joint joint="wheel{m}_1" coef="0.5"/></fixed>'
        for m in range(4)) if base_control == "active4" else ""
    if base_control == "passive":
        # A twist servo on the chassis frame: force (torque) proportional to the velocity error.
        twists = (("vx", "1 0 0 0 0 0", g["twist_kv"], g["twist_force"]),
                  ("vy", "0 1 0 0 0 0", g["twist_kv"], g["twist_force"]),
                  ("omega", "0 0 0 0 0 1", g["twist_kv_yaw"], g["twist_torque"]))
        for name, gear, kv, limit in twists:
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
    <default class="arm">
      <geom size="{ARM_LINK_RADIUS}" contype="2" conaffinity="0" rgba="0.9 0.9 0.9 1"/>
    </default>
    <default class="wheel">
      <geom contype="4" conaffinity="0" friction="1 0.005 0.0001" rgba="0.2 0.2 0.2 1"/>
    </default>
    <default class="table"><geom contype="1" conaffinity="3" rgba="0.6 0.45 0.3 1"/></default>
  </default>
  <worldbody>
    <light pos="0 0 4" dir="0 0 -1"/>
    <geom name="floor" type="plane" size="30 30 0.1" contype="1" conaffinity="5"
          rgba="0.8 0.8 0.8 1"/>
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
        self.is_table = (m.geom_bodyid == m.body("table").id) if with_table \
            else np.zeros(m.ngeom, bool)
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
        turn = np.array([math.cos(yaw / 2), 0, 0, math.sin(yaw / 2)])
        mujoco.mju_mulQuat(out, turn, np.asarray(quat))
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
        """(vx, vy, omega) in the chassis frame (free joint: world linear, local angular
        velocity)."""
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
        return {"mj": mujoco_state(self.model, self.data), "arm_target": self.arm_target.copy()}

    def set_state(self, state: dict) -> None:
        self.arm_target = state["arm_target"].copy()
        set_mujoco_state(self.model, self.data, state["mj"])

