# UR10 reach on the thesis's joint grid (ur10_space_assembly_thesis §4.2, Tab. 4-5).
family: ur10
name: reach
stages: 1                    # 1 = reach the ball; 2 = pick-and-place (see pick_place.yaml)
goal_separation: 0.25        # pick-and-place only
obs: state                   # supported: state (joint angles + tool tip + target; plus state_index)
control: grid                # grid: the thesis's 41 set-one-joint actions; continuous: joint deltas in [-1, 1]^4
max_joint_step: 0.1          # continuous control only: rad per step at |action| = 1
train_targets: sampled       # sampled: a new reachable target each episode; eval_set: train on the held-out set
max_episode_steps: 50        # the thesis's untrained-robot plots (Fig. 4-8, 4-13) top out near 50 steps
n_eval_targets: 20           # the fixed held-out target set ...
eval_seed: 12345             # ... drawn from its own seed, never from the training seed
joint_grid:                  # §4.2.1, verbatim [rad]
  shoulder_pan: [1.8, 1.56, 1.32, 1.08, 0.84, 0.6, 0.36, 0.12, -0.12, -0.36, -0.6, -0.84, -1.08, -1.32, -1.56, -1.8]
  shoulder_lift: [-0.3, -0.4, -0.5, -0.6, -0.7, -0.8, -0.9, -1.1, -1.2, -1.3]
  elbow: [0.8, 0.935, 1.07, 1.205, 1.34, 1.475, 1.61, 1.745, 1.88, 2.015, 2.15]
  wrist_1: [-0.5, -1.0, -1.5, -2.0]
held_joints:                 # not moved in the thesis; wrist_2 = -pi/2 points the magnet mostly down
  wrist_2: -1.5708
  wrist_3: 0.0
start_pose: [-0.36, -0.9, 2.15, -1.0]  # arm tucked over the table near the base: the grid pose
                                       # closest to the farthest reachable target
geometry:
  base_height: 0.95          # UR10 base on a pedestal, 0.15 m above the table top
  link_radius: 0.045
  tool_length: 0.05          # magnetic end effector beyond the flange
  ball_radius: 0.02
  table: {x: [-1.4, -0.12], y: [-1.3, 1.3], top: 0.80}
target_region: [[-1.3, -0.25], [-1.2, 1.2]]   # where balls are placed (inside the table top)
reward:                      # eq. (4-1)
  # The catch radius: the thesis's magnetic end effector catches within 20 mm (§4.2.1, §4.3.2,
  # where an episode ends at 20 mm). Eq. (4-1) prints 0.8 m, which would count nearly every pose
  # of this 1.3 m arm as "reached"; we take 20 mm, the radius the experiments used.
  catch_radius: 0.02
  far_distance: 1.0          # "-1 if distance > 1 m"
  reach_reward: 10.0
  place_reward: 20.0
  far_penalty: -1.0
  # The "else" branch. Eq. (4-1) prints 1/distance (shaping: inverse_distance). Taken literally it
  # pays up to 50 per step just outside the 20 mm radius, more than reaching (10), so a discounting
  # learner is paid to hover; Algorithm 4 shows the thesis's DQN stored -1 for every step that did
  # not finish (shaping: step_penalty). `progress` pays the distance closed (in catch radii, x0.1)
  # minus 0.1 per step: dense like 1/d, but it never pays to hover.
  shaping: progress
# trajectories.csv: the tool tip's path in the first episode of every evaluation (Fig. 4-12: the
# tip's path as training goes on), and in every episode of the final one
trace_evaluations: all
trace_step: 1                # every step: a trained reach is 3 or 4 actions
metrics: [steps_to_target, optimal_steps]   # eval.csv columns, read at each episode's last step
metric_goals: {steps_to_target: min, optimal_steps: min, success_rate: max, return_mean: max}
final_metric: steps_to_target
# Env steps. The thesis counts episodes (Q-learning 1000, DQN 100-200 on reach, 500 on pick-and-place);
# `paper` is their upper bound at the 50-step cap (1000 x 50). Every algorithm gets the same steps.
budgets:
  smoke: {total_steps: 300, eval_every: 150, eval_episodes: 3, train_log_every: 100}
  cpu: {total_steps: 30000, eval_every: 1500, eval_episodes: 20, train_log_every: 250}
  paper: {total_steps: 50000, eval_every: 1000, eval_episodes: 20, train_log_every: 250}
