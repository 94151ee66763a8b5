# A Franka Kitchen task (tasks/kitchen.py) with end-effector control: task=kitchen/<name>, names
# in tasks.kitchen.TASKS (single stages and PSL's multi-stage ms3 ... ms10, appendix §F.3).
defaults:
  - /task/manipulation/base@_here_
  - _self_
family: kitchen
name: microwave
horizon: 280                 # FrankaKitchen-v1's max_episode_steps (D4RL's kitchen, Fu et al. 2020)
terminate_on_success: true   # upstream's terminate_on_tasks_completed
frame_skip: 40               # upstream: 40 x 2 ms per control step
pos_step: 0.03               # m per step at |action| = 1 (0.375 m/s at 12.5 Hz)
rot_step: 0.1                # rad per step at |action| = 1
ik_damping: 0.05             # damped least squares
wrist_camera: wrist
fixed_cameras: [overview, overview_right]   # the first is the policy's fixed view; all are calibrated
workspace: [[-1.2, -0.3, 1.5], [0.8, 1.2, 3.0]]   # m, world: PSL's point-cloud crop (§D.2)
budgets:                     # agent steps
  smoke: {total_steps: 100, eval_every: 50, eval_episodes: 1, train_log_every: 50}
  cpu: {total_steps: 20000, eval_every: 2500, eval_episodes: 5, train_log_every: 1000}
  paper: {total_steps: 1000000, eval_every: 10000, eval_episodes: 10, train_log_every: 5000}
