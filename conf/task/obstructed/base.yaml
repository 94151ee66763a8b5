# An Obstructed-suite task (tasks/obstructed.py): task=obstructed/lift|push|assembly. Sawyer with
# OSC_POSE at 20 Hz, dense rewards, on robosuite (MoPA-RL's originals need mujoco-py).
defaults:
  - /task/manipulation/base@_here_
  - _self_
family: obstructed
name: lift
robot: Sawyer
controller: BASIC
reward_shaping: true
control_freq: 20
horizon: 250                 # MoPA-RL's run scripts (SawyerLiftObstacle-v0: max_episode_step 250); push and assembly take the same
wrist_camera: robot0_eye_in_hand
fixed_cameras: [agentview, sideview]
metrics: [stages_done, obstacle_contacts]
metric_goals: {success_rate: max, return_mean: max, stages_done: max, obstacle_contacts: min}
workspace: [[-0.45, -0.65, 0.78], [0.45, 0.65, 1.6]]   # m, world: PSL's point-cloud crop (§D.2)
budgets:                     # agent steps
  smoke: {total_steps: 100, eval_every: 50, eval_episodes: 1, train_log_every: 50}
  cpu: {total_steps: 20000, eval_every: 2500, eval_episodes: 5, train_log_every: 1000}
  paper: {total_steps: 1000000, eval_every: 10000, eval_episodes: 10, train_log_every: 5000}
