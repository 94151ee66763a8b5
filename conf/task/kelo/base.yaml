# KELO + Franka (whole_body_manipulation_thesis §III-A, §IV). The named tasks beside this file set
# `name` and what differs; every parameter of §IV is here as config.
family: kelo
name: navigation
obs: state
base_control: passive        # passive: twist (vx, vy, omega) in [-1, 1] (AS1); active4 / active8:
                             # 4 module / 8 hub-wheel speeds in [-60, 60] rad/s (AS2 / AS3)
arm_control: position        # position: joint-target steps; velocity: joint velocities (§IV-C)
control_frequency: 10        # physics steps per agent step (T_ctrl)
settle_steps: 500            # physics steps to drop the robot onto its wheels, once per env
arm_q0: [0.0, 0.0, 0.0, -2.0, 0.0, 2.0, 0.785]   # Q0: arm raised over the base (Fig. 4 shows no values)
arm_selected_range:          # Table I, "selected range" (rad)
  joint1: [-1.30, 1.30]
  joint2: [0.0, 1.60]
  joint4: [-2.80, -0.16]
geometry:
  timestep: 0.001            # simulation dt, 1 ms (§IV-A)
  chassis_size: [0.3, 0.25, 0.1]    # half extents (m)
  chassis_mass: 50.0
  wheel_to_chassis: 0.05     # wheel centre to chassis bottom (m)
  wheel_radius: 0.05
  module_x: 0.22             # caster pivots at (+-module_x, +-module_y) from the chassis centre
  module_y: 0.17
  caster_offset: 0.02        # wheel axle trailing the pivot axis (m): what makes a caster self-align
  hub_spacing: 0.07          # between the two hub wheels of a module (m)
  pivot_damping: 0.05
  wheel_kv: 5.0              # hub-wheel velocity servo gain (N m per rad/s), active modes
  wheel_torque: 10.0         # hub-wheel torque limit (N m)
  twist_kv: 3000.0           # passive mode: chassis twist servo (N per m/s; N m per rad/s below)
  twist_kv_yaw: 300.0
  twist_force: 3000.0
  twist_torque: 300.0
  arm_mount: [0.2, 0.0]      # arm base on the chassis top: x from the centre, z above the top (m)
  arm_kp: 4500.0             # arm joint position servos (N m / rad); torque limit 87 N m (Franka)
  arm_kv: 200.0              # velocity-control servos of joints 1, 2, 4 (N m per rad/s)
  arm_damping: 1.0
  position_step: 0.005       # rad per agent step at |action| = 1 in position control (see manipulation.yaml)
  joint_velocity: 0.5        # rad/s at |action| = 1 in velocity control (§IV-C)
  table: {x: 0.36, depth: 0.9, width: 1.6, height: 0.40}   # near edge, size and top height (m)
metrics: []
metric_goals: {return_mean: max}
final_metric: return_mean
