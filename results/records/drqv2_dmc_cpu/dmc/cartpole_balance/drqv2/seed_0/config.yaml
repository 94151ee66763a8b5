task:
  family: dmc
  name: cartpole_balance
  obs: fixed
  render: fast
  image_size: 84
  camera_id: null
  depth: false
  segmentation: false
  frame_stack: 3
  action_repeat: 2
  max_episode_steps: 500
  metrics: []
  metric_goals:
    return_mean: max
  final_metric: return_mean
  budgets:
    smoke:
      total_steps: 200
      eval_every: 100
      eval_episodes: 1
      train_log_every: 100
    cpu:
      total_steps: 50000
      eval_every: 5000
      eval_episodes: 5
      train_log_every: 1000
    paper:
      total_steps: 500000
      eval_every: 5000
      eval_episodes: 10
      train_log_every: 1000
algo:
  name: drqv2
  lr: 0.0001
  feature_dim: 50
  hidden_dim: 1024
  batch_size: 256
  nstep: 3
  gamma: 0.99
  critic_target_tau: 0.01
  update_every_steps: 2
  num_seed_frames: 4000
  num_expl_steps: 2000
  stddev_clip: 0.3
  stddev_schedule: linear(1.0,0.1,100000)
  buffer_size: 1000000
  augment_pad: 4
  frame_stack: 3
  action_repeat: 2
  precision: bf16
  device: auto
  replay_dir: .
budget:
  name: cpu
  total_steps: 20000
  eval_every: 2500
  eval_episodes: 10
  train_log_every: 1000
logger:
  name: csv
name: drqv2_dmc_cpu
seed: 0
threads: 1
num_envs: 1
progress: false
table:
- task: dmc/cartpole_balance
  algo: drqv2
  metric: return_mean
  frame: 20000
  paper:
    source: drqv2_curves
    task: cartpole_balance
    frame: 20000
- task: dmc/cartpole_balance
  algo: drqv2
  metric: return_mean
  frame: 40000
  paper:
    source: drqv2_curves
    task: cartpole_balance
    frame: 40000
