task:
  obs: state
  image_size: 84
  render: fast
  depth: false
  segmentation: false
  object_obs: false
  frame_stack: 3
  action_repeat: 1
  terminate_on_success: false
  metrics:
  - stages_done
  metric_goals:
    success_rate: max
    return_mean: max
    stages_done: max
  final_metric: success_rate
  max_episode_steps: 500
  family: robosuite
  name: lift
  robot: Panda
  controller: BASIC
  reward_shaping: true
  control_freq: 20
  horizon: 500
  wrist_camera: robot0_eye_in_hand
  fixed_cameras:
  - agentview
  - sideview
  budgets:
    smoke:
      total_steps: 100
      eval_every: 50
      eval_episodes: 1
      train_log_every: 50
    cpu:
      total_steps: 20000
      eval_every: 2500
      eval_episodes: 5
      train_log_every: 1000
    paper:
      total_steps: 1000000
      eval_every: 10000
      eval_episodes: 10
      train_log_every: 5000
algo:
  name: sac
  hidden:
  - 256
  - 256
  lr: 0.0003
  gamma: 0.99
  tau: 0.005
  batch_size: 256
  buffer_size: 1000000
  learning_starts: 5000
  updates_per_step: 1.0
  alpha_init: 1.0
budget:
  name: cpu
  total_steps: 30000
  eval_every: 2500
  eval_episodes: 5
  train_log_every: 1000
logger:
  name: csv
name: psl_e2e_state_cpu
seed: 2
threads: 1
num_envs: 1
progress: false
table:
- task: robosuite/lift
  algo: sac
  metric: success_rate
- task: metaworld/assembly
  algo: sac
  metric: success_rate
- task: kitchen/microwave
  algo: sac
  metric: success_rate
- task: robosuite/lift
  algo: sac
  metric: return_mean
- task: metaworld/assembly
  algo: sac
  metric: return_mean
- task: kitchen/microwave
  algo: sac
  metric: return_mean
