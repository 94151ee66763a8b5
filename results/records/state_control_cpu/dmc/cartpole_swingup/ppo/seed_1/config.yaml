task:
  family: dmc
  name: cartpole_swingup
  obs: state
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
  drqv2:
    stddev_schedule: linear(1.0,0.1,100000)
algo:
  name: ppo
  hidden:
  - 64
  - 64
  activation: Tanh
  policy_output: tanh
  lr: 0.0003
  gamma: 0.99
  gae_lambda: 0.95
  clip_epsilon: 0.2
  entropy_coeff: 0.0
  value_coeff: 0.5
  frames_per_batch: 2048
  epochs: 10
  minibatch_size: 64
  max_grad_norm: 0.5
  obs_norm: false
  reward_clip: null
  init: default
  log_std: state_dependent
  clip_value: null
  anneal_lr_steps: null
  reward_norm: false
  adam_eps: 1.0e-08
budget:
  name: cpu
  total_steps: 50000
  eval_every: 5000
  eval_episodes: 5
  train_log_every: 1000
logger:
  name: csv
name: state_control_cpu
seed: 1
threads: 1
num_envs: 1
progress: false
plan:
  source: cached
  prompt: stages
  corrupt: null
  llm:
    url: https://api.openai.com/v1
    model: gpt-4
    api_key_env: OPENAI_API_KEY
    timeout_s: 60
    cache_dir: results/plans
seq:
  mode: teleport
  planner: bitstar
  max_checks: 20000
  camera_size: 128
  margin: 0.01
  approach_height: 0.08
  place_height: 0.08
  standoff: 0.08
  back_off:
  - 1.0
  - 1.5
  - 2.0
  waypoint_step: 0.1
  steps_per_waypoint: 10
  waypoint_tolerance: 0.01
psl:
  stage_horizon: 25
  control_steps: 1
  rotation: true
  end_at_last_stage: true
  lift: 0.02
  cage_margin: 0.01
  cage_points: 5
  place_radius: 0.05
  place_height: 0.04
  push_distance: 0.05
  slide_distance: 0.1
  turn_angle: 0.3
  metrics:
  - stages_reached
  - stages_completed
  - seq_failed
  - seq_steps
  - learner_steps
  - seq_contacts
table:
- task: dmc/cartpole_swingup
  algo: sac
  metric: return_mean
  paper:
    source: curl_2020
    table: '1'
    method: State SAC
    task: cartpole_swingup
    metric: return_mean
- task: dmc/cartpole_swingup
  algo: ppo
  metric: return_mean
- task: gym/half_cheetah
  algo: sac
  metric: return_mean
- task: gym/half_cheetah
  algo: ppo
  metric: return_mean
