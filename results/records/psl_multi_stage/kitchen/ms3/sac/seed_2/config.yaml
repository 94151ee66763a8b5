task:
  method: e2e
  obs: state
  image_size: 84
  render: fast
  depth: false
  segmentation: false
  object_obs: false
  frame_stack: 3
  action_repeat: 1
  terminate_on_success: true
  metrics:
  - stages_done
  metric_goals:
    success_rate: max
    return_mean: max
    stages_done: max
  final_metric: success_rate
  max_episode_steps: 280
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
    last_stage_until_success: false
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
  family: kitchen
  name: ms3
  horizon: 280
  frame_skip: 40
  pos_step: 0.03
  rot_step: 0.1
  ik_damping: 0.05
  wrist_camera: wrist
  fixed_cameras:
  - overview
  - overview_right
  workspace:
  - - -1.2
    - -0.3
    - 1.5
  - - 0.8
    - 1.2
    - 3.0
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
  reward_scale: 1.0
  critic_layer_norm: false
  q_lr: null
  alpha_lr: null
  policy_frequency: 1
  log_std_bounds: null
budget:
  name: cpu
  total_steps: 20000
  eval_every: 2500
  eval_episodes: 10
  train_log_every: 1000
logger:
  name: csv
name: psl_multi_stage
seed: 2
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
  last_stage_until_success: false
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
shortfalls_below: 0.9
sweeps:
- task.method: psl
  task.obs: local_state
  algo: sac
- algo: sac
table:
- task: robosuite/nut_assembly_round
  algo: sac
  variant:
    task.method: psl
  label: PSL (SAC, local state)
  metric: success_rate
  comparable: false
  note: 'SAC on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera'
  paper:
    source: psl_project_page
    table: main
    method: PSL
    task: RS-NutRound
    metric: success_rate
- task: robosuite/nut_assembly_round
  algo: sac
  label: E2E (SAC, state)
  metric: success_rate
- task: robosuite/nut_assembly_round
  algo: sac
  variant:
    task.method: psl
  label: PSL (SAC, local state)
  metric: success_rate
  reach: converged
  x: episodes
- task: robosuite/nut_assembly_round
  algo: sac
  variant:
    task.method: psl
  label: PSL (SAC, local state)
  metric: stages_completed
- task: robosuite/nut_assembly_square
  algo: sac
  variant:
    task.method: psl
  label: PSL (SAC, local state)
  metric: success_rate
  comparable: false
  note: 'SAC on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera'
  paper:
    source: psl_project_page
    table: main
    method: PSL
    task: RS-NutSquare
    metric: success_rate
- task: robosuite/nut_assembly_square
  algo: sac
  label: E2E (SAC, state)
  metric: success_rate
- task: robosuite/nut_assembly_square
  algo: sac
  variant:
    task.method: psl
  label: PSL (SAC, local state)
  metric: success_rate
  reach: converged
  x: episodes
- task: robosuite/nut_assembly_square
  algo: sac
  variant:
    task.method: psl
  label: PSL (SAC, local state)
  metric: stages_completed
- task: robosuite/nut_assembly
  algo: sac
  variant:
    task.method: psl
  label: PSL (SAC, local state)
  metric: success_rate
  comparable: false
  note: 'SAC on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera'
  paper:
    source: psl_project_page
    table: main
    method: PSL
    task: RS-NutAssembly
    metric: success_rate
- task: robosuite/nut_assembly
  algo: sac
  label: E2E (SAC, state)
  metric: success_rate
- task: robosuite/nut_assembly
  algo: sac
  variant:
    task.method: psl
  label: PSL (SAC, local state)
  metric: success_rate
  reach: converged
  x: episodes
- task: robosuite/nut_assembly
  algo: sac
  variant:
    task.method: psl
  label: PSL (SAC, local state)
  metric: stages_completed
- task: robosuite/pick_place_can_bread
  algo: sac
  variant:
    task.method: psl
  label: PSL (SAC, local state)
  metric: success_rate
  comparable: false
  note: 'SAC on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera'
  paper:
    source: psl_project_page
    table: main
    method: PSL
    task: RS-CanBread
    metric: success_rate
- task: robosuite/pick_place_can_bread
  algo: sac
  label: E2E (SAC, state)
  metric: success_rate
- task: robosuite/pick_place_can_bread
  algo: sac
  variant:
    task.method: psl
  label: PSL (SAC, local state)
  metric: success_rate
  reach: converged
  x: episodes
- task: robosuite/pick_place_can_bread
  algo: sac
  variant:
    task.method: psl
  label: PSL (SAC, local state)
  metric: stages_completed
- task: robosuite/pick_place_cereal_milk
  algo: sac
  variant:
    task.method: psl
  label: PSL (SAC, local state)
  metric: success_rate
  comparable: false
  note: 'SAC on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera'
  paper:
    source: psl_project_page
    table: main
    method: PSL
    task: RS-CerealMilk
    metric: success_rate
- task: robosuite/pick_place_cereal_milk
  algo: sac
  label: E2E (SAC, state)
  metric: success_rate
- task: robosuite/pick_place_cereal_milk
  algo: sac
  variant:
    task.method: psl
  label: PSL (SAC, local state)
  metric: success_rate
  reach: converged
  x: episodes
- task: robosuite/pick_place_cereal_milk
  algo: sac
  variant:
    task.method: psl
  label: PSL (SAC, local state)
  metric: stages_completed
- task: kitchen/ms3
  algo: sac
  variant:
    task.method: psl
  label: PSL (SAC, local state)
  metric: success_rate
  comparable: false
  note: 'SAC on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera'
  paper:
    source: psl_project_page
    table: main
    method: PSL
    task: K-MS-3
    metric: success_rate
- task: kitchen/ms3
  algo: sac
  label: E2E (SAC, state)
  metric: success_rate
- task: kitchen/ms3
  algo: sac
  variant:
    task.method: psl
  label: PSL (SAC, local state)
  metric: success_rate
  reach: converged
  x: episodes
- task: kitchen/ms3
  algo: sac
  variant:
    task.method: psl
  label: PSL (SAC, local state)
  metric: stages_completed
- task: kitchen/ms4
  algo: sac
  variant:
    task.method: psl
  label: PSL (SAC, local state)
  metric: success_rate
  comparable: false
  note: 'SAC on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera'
  paper:
    source: psl_project_page
    table: main
    method: PSL
    task: K-MS-4
    metric: success_rate
- task: kitchen/ms4
  algo: sac
  label: E2E (SAC, state)
  metric: success_rate
- task: kitchen/ms4
  algo: sac
  variant:
    task.method: psl
  label: PSL (SAC, local state)
  metric: success_rate
  reach: converged
  x: episodes
- task: kitchen/ms4
  algo: sac
  variant:
    task.method: psl
  label: PSL (SAC, local state)
  metric: stages_completed
- task: kitchen/ms5
  algo: sac
  variant:
    task.method: psl
  label: PSL (SAC, local state)
  metric: success_rate
  comparable: false
  note: 'SAC on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera'
  paper:
    source: psl_project_page
    table: main
    method: PSL
    task: K-MS-5
    metric: success_rate
- task: kitchen/ms5
  algo: sac
  label: E2E (SAC, state)
  metric: success_rate
- task: kitchen/ms5
  algo: sac
  variant:
    task.method: psl
  label: PSL (SAC, local state)
  metric: success_rate
  reach: converged
  x: episodes
- task: kitchen/ms5
  algo: sac
  variant:
    task.method: psl
  label: PSL (SAC, local state)
  metric: stages_completed
