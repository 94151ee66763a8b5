task:
  method: psl
  obs: local_state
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
  name: kettle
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
name: psl_single_stage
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
- task.method: psl
  task.obs: local_state
  algo: sac
  algo.alpha_init: 0.01
- task.method: psl
  task.obs: local_state
  algo: sac
  psl.end_at_last_stage: 'False'
  algo.alpha_init: 0.1
  task: robosuite/lift
- task.method: psl
  task.obs: local_state
  algo: sac
  algo.alpha_init: 0.01
  algo.critic_layer_norm: 'True'
  task: robosuite/lift
- task.method: psl
  task.obs: local_state
  algo: sac
  algo.alpha_init: 0.01
  psl.last_stage_until_success: 'True'
  task: kitchen/top_left_burner
- task.method: psl
  task.obs: local_state
  algo: sac
  algo.alpha_init: 0.01
  psl.last_stage_until_success: 'True'
  task: kitchen/kettle
- task.method: psl
  task.obs: local_state
  algo: sac
  algo.critic_layer_norm: 'True'
  algo.updates_per_step: 4
  task: robosuite/lift
- task.method: psl
  task.obs: local_state
  algo: sac
  algo.alpha_init: 0.01
  algo.critic_layer_norm: 'True'
  psl.end_at_last_stage: 'False'
  task: robosuite/lift
- task.method: psl
  task.obs: local_state
  algo: sac
  algo.alpha_init: 0.01
  algo.critic_layer_norm: 'True'
  psl.end_at_last_stage: 'False'
  task: obstructed/lift
- task.method: psl
  task.obs: local_state
  algo: sac
  algo.alpha_init: 0.01
  algo.critic_layer_norm: 'True'
  psl.end_at_last_stage: 'False'
  task: obstructed/push
- task.method: psl
  task.obs: local_state
  algo: sac
  algo.alpha_init: 0.01
  algo.critic_layer_norm: 'True'
  psl.end_at_last_stage: 'False'
  task: robosuite/door
- algo: sac
table:
- task: robosuite/lift
  algo: sac
  variant: task.method=psl,task.obs=local_state
  label: PSL (SAC, local state)
  metric: success_rate
  comparable: false
  note: 'SAC on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera'
  paper:
    source: psl_appendix
    table: C.2-text
    method: PSL
    task: single-stage (11 tasks)
    metric: asymptotic_success_rate
- task: robosuite/lift
  algo: sac
  label: E2E (SAC, state)
  metric: success_rate
- task: robosuite/lift
  algo: sac
  variant: task.method=psl,task.obs=local_state
  label: PSL (SAC, local state)
  metric: success_rate
  reach: converged
  x: episodes
- task: robosuite/lift
  algo: sac
  variant: task.method=psl,task.obs=local_state
  label: PSL (SAC, local state)
  metric: stages_completed
- task: robosuite/door
  algo: sac
  variant: task.method=psl,task.obs=local_state
  label: PSL (SAC, local state)
  metric: success_rate
  comparable: false
  note: 'SAC on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera'
  paper:
    source: psl_appendix
    table: C.2-text
    method: PSL
    task: single-stage (11 tasks)
    metric: asymptotic_success_rate
- task: robosuite/door
  algo: sac
  label: E2E (SAC, state)
  metric: success_rate
- task: robosuite/door
  algo: sac
  variant: task.method=psl,task.obs=local_state
  label: PSL (SAC, local state)
  metric: success_rate
  reach: converged
  x: episodes
- task: robosuite/door
  algo: sac
  variant: task.method=psl,task.obs=local_state
  label: PSL (SAC, local state)
  metric: stages_completed
- task: metaworld/disassemble
  algo: sac
  variant: task.method=psl,task.obs=local_state
  label: PSL (SAC, local state)
  metric: success_rate
  comparable: false
  note: 'SAC on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera'
  paper:
    source: psl_appendix
    table: C.2-text
    method: PSL
    task: single-stage (11 tasks)
    metric: asymptotic_success_rate
- task: metaworld/disassemble
  algo: sac
  label: E2E (SAC, state)
  metric: success_rate
- task: metaworld/disassemble
  algo: sac
  variant: task.method=psl,task.obs=local_state
  label: PSL (SAC, local state)
  metric: success_rate
  reach: converged
  x: episodes
- task: metaworld/disassemble
  algo: sac
  variant: task.method=psl,task.obs=local_state
  label: PSL (SAC, local state)
  metric: stages_completed
- task: kitchen/microwave
  algo: sac
  variant: task.method=psl,task.obs=local_state
  label: PSL (SAC, local state)
  metric: success_rate
  comparable: false
  note: 'SAC on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera'
  paper:
    source: psl_appendix
    table: C.2-text
    method: PSL
    task: single-stage (11 tasks)
    metric: asymptotic_success_rate
- task: kitchen/microwave
  algo: sac
  label: E2E (SAC, state)
  metric: success_rate
- task: kitchen/microwave
  algo: sac
  variant: task.method=psl,task.obs=local_state
  label: PSL (SAC, local state)
  metric: success_rate
  reach: converged
  x: episodes
- task: kitchen/microwave
  algo: sac
  variant: task.method=psl,task.obs=local_state
  label: PSL (SAC, local state)
  metric: stages_completed
- task: kitchen/slide_cabinet
  algo: sac
  variant: task.method=psl,task.obs=local_state
  label: PSL (SAC, local state)
  metric: success_rate
  comparable: false
  note: 'SAC on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera'
  paper:
    source: psl_appendix
    table: C.2-text
    method: PSL
    task: single-stage (11 tasks)
    metric: asymptotic_success_rate
- task: kitchen/slide_cabinet
  algo: sac
  label: E2E (SAC, state)
  metric: success_rate
- task: kitchen/slide_cabinet
  algo: sac
  variant: task.method=psl,task.obs=local_state
  label: PSL (SAC, local state)
  metric: success_rate
  reach: converged
  x: episodes
- task: kitchen/slide_cabinet
  algo: sac
  variant: task.method=psl,task.obs=local_state
  label: PSL (SAC, local state)
  metric: stages_completed
- task: kitchen/light_switch
  algo: sac
  variant: task.method=psl,task.obs=local_state
  label: PSL (SAC, local state)
  metric: success_rate
  comparable: false
  note: 'SAC on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera'
  paper:
    source: psl_appendix
    table: C.2-text
    method: PSL
    task: single-stage (11 tasks)
    metric: asymptotic_success_rate
- task: kitchen/light_switch
  algo: sac
  label: E2E (SAC, state)
  metric: success_rate
- task: kitchen/light_switch
  algo: sac
  variant: task.method=psl,task.obs=local_state
  label: PSL (SAC, local state)
  metric: success_rate
  reach: converged
  x: episodes
- task: kitchen/light_switch
  algo: sac
  variant: task.method=psl,task.obs=local_state
  label: PSL (SAC, local state)
  metric: stages_completed
- task: kitchen/top_left_burner
  algo: sac
  variant: task.method=psl,task.obs=local_state
  label: PSL (SAC, local state)
  metric: success_rate
  comparable: false
  note: 'SAC on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera'
  paper:
    source: psl_appendix
    table: C.2-text
    method: PSL
    task: single-stage (11 tasks)
    metric: asymptotic_success_rate
- task: kitchen/top_left_burner
  algo: sac
  label: E2E (SAC, state)
  metric: success_rate
- task: kitchen/top_left_burner
  algo: sac
  variant: task.method=psl,task.obs=local_state
  label: PSL (SAC, local state)
  metric: success_rate
  reach: converged
  x: episodes
- task: kitchen/top_left_burner
  algo: sac
  variant: task.method=psl,task.obs=local_state
  label: PSL (SAC, local state)
  metric: stages_completed
- task: kitchen/kettle
  algo: sac
  variant: task.method=psl,task.obs=local_state
  label: PSL (SAC, local state)
  metric: success_rate
  comparable: false
  note: 'SAC on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera'
  paper:
    source: psl_appendix
    table: C.2-text
    method: PSL
    task: single-stage (11 tasks)
    metric: asymptotic_success_rate
- task: kitchen/kettle
  algo: sac
  label: E2E (SAC, state)
  metric: success_rate
- task: kitchen/kettle
  algo: sac
  variant: task.method=psl,task.obs=local_state
  label: PSL (SAC, local state)
  metric: success_rate
  reach: converged
  x: episodes
- task: kitchen/kettle
  algo: sac
  variant: task.method=psl,task.obs=local_state
  label: PSL (SAC, local state)
  metric: stages_completed
- task: obstructed/lift
  algo: sac
  variant: task.method=psl,task.obs=local_state
  label: PSL (SAC, local state)
  metric: success_rate
  comparable: false
  note: 'SAC on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera'
  paper:
    source: psl_appendix
    table: C.2-text
    method: PSL
    task: single-stage (11 tasks)
    metric: asymptotic_success_rate
- task: obstructed/lift
  algo: sac
  label: E2E (SAC, state)
  metric: success_rate
- task: obstructed/lift
  algo: sac
  variant: task.method=psl,task.obs=local_state
  label: PSL (SAC, local state)
  metric: success_rate
  reach: converged
  x: episodes
- task: obstructed/lift
  algo: sac
  variant: task.method=psl,task.obs=local_state
  label: PSL (SAC, local state)
  metric: stages_completed
- task: obstructed/push
  algo: sac
  variant: task.method=psl,task.obs=local_state
  label: PSL (SAC, local state)
  metric: success_rate
  comparable: false
  note: 'SAC on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera'
  paper:
    source: psl_appendix
    table: C.2-text
    method: PSL
    task: single-stage (11 tasks)
    metric: asymptotic_success_rate
- task: obstructed/push
  algo: sac
  label: E2E (SAC, state)
  metric: success_rate
- task: obstructed/push
  algo: sac
  variant: task.method=psl,task.obs=local_state
  label: PSL (SAC, local state)
  metric: success_rate
  reach: converged
  x: episodes
- task: obstructed/push
  algo: sac
  variant: task.method=psl,task.obs=local_state
  label: PSL (SAC, local state)
  metric: stages_completed
- task: obstructed/assembly
  algo: sac
  variant: task.method=psl,task.obs=local_state
  label: PSL (SAC, local state)
  metric: success_rate
  comparable: false
  note: 'SAC on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera'
  paper:
    source: psl_appendix
    table: C.2-text
    method: PSL
    task: single-stage (11 tasks)
    metric: asymptotic_success_rate
- task: obstructed/assembly
  algo: sac
  label: E2E (SAC, state)
  metric: success_rate
- task: obstructed/assembly
  algo: sac
  variant: task.method=psl,task.obs=local_state
  label: PSL (SAC, local state)
  metric: success_rate
  reach: converged
  x: episodes
- task: obstructed/assembly
  algo: sac
  variant: task.method=psl,task.obs=local_state
  label: PSL (SAC, local state)
  metric: stages_completed
- task: robosuite/lift
  algo: sac
  variant: algo.alpha_init=0.01,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, alpha from 0.01)
  metric: success_rate
  comparable: false
  note: 'SAC (temperature from 0.01) on local state at 20k learner steps; the paper:
    DrQ-v2 on the wrist camera'
  paper:
    source: psl_appendix
    table: C.2-text
    method: PSL
    task: single-stage (11 tasks)
    metric: asymptotic_success_rate
- task: robosuite/lift
  algo: sac
  variant: algo.alpha_init=0.01,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, alpha from 0.01)
  metric: success_rate
  reach: converged
  x: episodes
- task: robosuite/door
  algo: sac
  variant: algo.alpha_init=0.01,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, alpha from 0.01)
  metric: success_rate
  comparable: false
  note: 'SAC (temperature from 0.01) on local state at 20k learner steps; the paper:
    DrQ-v2 on the wrist camera'
  paper:
    source: psl_appendix
    table: C.2-text
    method: PSL
    task: single-stage (11 tasks)
    metric: asymptotic_success_rate
- task: robosuite/door
  algo: sac
  variant: algo.alpha_init=0.01,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, alpha from 0.01)
  metric: success_rate
  reach: converged
  x: episodes
- task: metaworld/disassemble
  algo: sac
  variant: algo.alpha_init=0.01,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, alpha from 0.01)
  metric: success_rate
  comparable: false
  note: 'SAC (temperature from 0.01) on local state at 20k learner steps; the paper:
    DrQ-v2 on the wrist camera'
  paper:
    source: psl_appendix
    table: C.2-text
    method: PSL
    task: single-stage (11 tasks)
    metric: asymptotic_success_rate
- task: metaworld/disassemble
  algo: sac
  variant: algo.alpha_init=0.01,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, alpha from 0.01)
  metric: success_rate
  reach: converged
  x: episodes
- task: kitchen/microwave
  algo: sac
  variant: algo.alpha_init=0.01,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, alpha from 0.01)
  metric: success_rate
  comparable: false
  note: 'SAC (temperature from 0.01) on local state at 20k learner steps; the paper:
    DrQ-v2 on the wrist camera'
  paper:
    source: psl_appendix
    table: C.2-text
    method: PSL
    task: single-stage (11 tasks)
    metric: asymptotic_success_rate
- task: kitchen/microwave
  algo: sac
  variant: algo.alpha_init=0.01,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, alpha from 0.01)
  metric: success_rate
  reach: converged
  x: episodes
- task: kitchen/slide_cabinet
  algo: sac
  variant: algo.alpha_init=0.01,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, alpha from 0.01)
  metric: success_rate
  comparable: false
  note: 'SAC (temperature from 0.01) on local state at 20k learner steps; the paper:
    DrQ-v2 on the wrist camera'
  paper:
    source: psl_appendix
    table: C.2-text
    method: PSL
    task: single-stage (11 tasks)
    metric: asymptotic_success_rate
- task: kitchen/slide_cabinet
  algo: sac
  variant: algo.alpha_init=0.01,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, alpha from 0.01)
  metric: success_rate
  reach: converged
  x: episodes
- task: kitchen/light_switch
  algo: sac
  variant: algo.alpha_init=0.01,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, alpha from 0.01)
  metric: success_rate
  comparable: false
  note: 'SAC (temperature from 0.01) on local state at 20k learner steps; the paper:
    DrQ-v2 on the wrist camera'
  paper:
    source: psl_appendix
    table: C.2-text
    method: PSL
    task: single-stage (11 tasks)
    metric: asymptotic_success_rate
- task: kitchen/light_switch
  algo: sac
  variant: algo.alpha_init=0.01,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, alpha from 0.01)
  metric: success_rate
  reach: converged
  x: episodes
- task: kitchen/top_left_burner
  algo: sac
  variant: algo.alpha_init=0.01,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, alpha from 0.01)
  metric: success_rate
  comparable: false
  note: 'SAC (temperature from 0.01) on local state at 20k learner steps; the paper:
    DrQ-v2 on the wrist camera'
  paper:
    source: psl_appendix
    table: C.2-text
    method: PSL
    task: single-stage (11 tasks)
    metric: asymptotic_success_rate
- task: kitchen/top_left_burner
  algo: sac
  variant: algo.alpha_init=0.01,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, alpha from 0.01)
  metric: success_rate
  reach: converged
  x: episodes
- task: kitchen/kettle
  algo: sac
  variant: algo.alpha_init=0.01,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, alpha from 0.01)
  metric: success_rate
  comparable: false
  note: 'SAC (temperature from 0.01) on local state at 20k learner steps; the paper:
    DrQ-v2 on the wrist camera'
  paper:
    source: psl_appendix
    table: C.2-text
    method: PSL
    task: single-stage (11 tasks)
    metric: asymptotic_success_rate
- task: kitchen/kettle
  algo: sac
  variant: algo.alpha_init=0.01,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, alpha from 0.01)
  metric: success_rate
  reach: converged
  x: episodes
- task: obstructed/lift
  algo: sac
  variant: algo.alpha_init=0.01,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, alpha from 0.01)
  metric: success_rate
  comparable: false
  note: 'SAC (temperature from 0.01) on local state at 20k learner steps; the paper:
    DrQ-v2 on the wrist camera'
  paper:
    source: psl_appendix
    table: C.2-text
    method: PSL
    task: single-stage (11 tasks)
    metric: asymptotic_success_rate
- task: obstructed/lift
  algo: sac
  variant: algo.alpha_init=0.01,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, alpha from 0.01)
  metric: success_rate
  reach: converged
  x: episodes
- task: obstructed/push
  algo: sac
  variant: algo.alpha_init=0.01,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, alpha from 0.01)
  metric: success_rate
  comparable: false
  note: 'SAC (temperature from 0.01) on local state at 20k learner steps; the paper:
    DrQ-v2 on the wrist camera'
  paper:
    source: psl_appendix
    table: C.2-text
    method: PSL
    task: single-stage (11 tasks)
    metric: asymptotic_success_rate
- task: obstructed/push
  algo: sac
  variant: algo.alpha_init=0.01,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, alpha from 0.01)
  metric: success_rate
  reach: converged
  x: episodes
- task: obstructed/assembly
  algo: sac
  variant: algo.alpha_init=0.01,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, alpha from 0.01)
  metric: success_rate
  comparable: false
  note: 'SAC (temperature from 0.01) on local state at 20k learner steps; the paper:
    DrQ-v2 on the wrist camera'
  paper:
    source: psl_appendix
    table: C.2-text
    method: PSL
    task: single-stage (11 tasks)
    metric: asymptotic_success_rate
- task: obstructed/assembly
  algo: sac
  variant: algo.alpha_init=0.01,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, alpha from 0.01)
  metric: success_rate
  reach: converged
  x: episodes
- task: robosuite/lift
  algo: sac
  variant: algo.alpha_init=0.1,psl.end_at_last_stage=False,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, last stage to its horizon, alpha from 0.1)
  metric: success_rate
  comparable: false
  note: 'SAC on local state at 20k learner steps, the last stage run to its 25 steps;
    the paper: DrQ-v2 on the wrist camera'
  paper:
    source: psl_appendix
    table: C.2-text
    method: PSL
    task: single-stage (11 tasks)
    metric: asymptotic_success_rate
- task: robosuite/lift
  algo: sac
  variant: algo.alpha_init=0.1,psl.end_at_last_stage=False,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, last stage to its horizon, alpha from 0.1)
  metric: success_rate
  reach: converged
  x: episodes
- task: robosuite/lift
  algo: sac
  variant: algo.alpha_init=0.01,algo.critic_layer_norm=True,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, alpha from 0.01, LayerNorm critics)
  metric: success_rate
  comparable: false
  note: 'SAC (temperature from 0.01, LayerNorm critics) on local state at 20k learner
    steps; the paper: DrQ-v2 on the wrist camera'
  paper:
    source: psl_appendix
    table: C.2-text
    method: PSL
    task: single-stage (11 tasks)
    metric: asymptotic_success_rate
- task: robosuite/lift
  algo: sac
  variant: algo.alpha_init=0.01,algo.critic_layer_norm=True,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, alpha from 0.01, LayerNorm critics)
  metric: success_rate
  reach: converged
  x: episodes
- task: kitchen/top_left_burner
  algo: sac
  variant: algo.alpha_init=0.01,psl.last_stage_until_success=True,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, alpha from 0.01, last stage until the task's success)
  metric: success_rate
  comparable: false
  note: 'SAC (temperature from 0.01) on local state at 20k learner steps, the last
    stage run on until the task''s own success; the paper: DrQ-v2 on the wrist camera'
  paper:
    source: psl_appendix
    table: C.2-text
    method: PSL
    task: single-stage (11 tasks)
    metric: asymptotic_success_rate
- task: kitchen/top_left_burner
  algo: sac
  variant: algo.alpha_init=0.01,psl.last_stage_until_success=True,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, alpha from 0.01, last stage until the task's success)
  metric: success_rate
  reach: converged
  x: episodes
- task: kitchen/kettle
  algo: sac
  variant: algo.alpha_init=0.01,psl.last_stage_until_success=True,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, alpha from 0.01, last stage until the task's success)
  metric: success_rate
  comparable: false
  note: 'SAC (temperature from 0.01) on local state at 20k learner steps, the last
    stage run on until the task''s own success; the paper: DrQ-v2 on the wrist camera'
  paper:
    source: psl_appendix
    table: C.2-text
    method: PSL
    task: single-stage (11 tasks)
    metric: asymptotic_success_rate
- task: kitchen/kettle
  algo: sac
  variant: algo.alpha_init=0.01,psl.last_stage_until_success=True,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, alpha from 0.01, last stage until the task's success)
  metric: success_rate
  reach: converged
  x: episodes
- task: robosuite/lift
  algo: sac
  variant: algo.critic_layer_norm=True,algo.updates_per_step=4,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, LayerNorm critics, 4 updates a step)
  metric: success_rate
  comparable: false
  note: 'SAC (LayerNorm critics, 4 updates a learner step) on local state at 20k learner
    steps; the paper: DrQ-v2 on the wrist camera'
  paper:
    source: psl_appendix
    table: C.2-text
    method: PSL
    task: single-stage (11 tasks)
    metric: asymptotic_success_rate
- task: robosuite/lift
  algo: sac
  variant: algo.critic_layer_norm=True,algo.updates_per_step=4,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, LayerNorm critics, 4 updates a step)
  metric: success_rate
  reach: converged
  x: episodes
- task: robosuite/lift
  algo: sac
  variant: algo.alpha_init=0.01,algo.critic_layer_norm=True,psl.end_at_last_stage=False,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, alpha from 0.01, LayerNorm critics, last stage to
    its horizon)
  metric: success_rate
  comparable: false
  note: 'SAC (temperature from 0.01, LayerNorm critics, the last stage run to its
    horizon) on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera'
  paper:
    source: psl_appendix
    table: C.2-text
    method: PSL
    task: single-stage (11 tasks)
    metric: asymptotic_success_rate
- task: robosuite/lift
  algo: sac
  variant: algo.alpha_init=0.01,algo.critic_layer_norm=True,psl.end_at_last_stage=False,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, alpha from 0.01, LayerNorm critics, last stage to
    its horizon)
  metric: success_rate
  reach: converged
  x: episodes
- task: obstructed/lift
  algo: sac
  variant: algo.alpha_init=0.01,algo.critic_layer_norm=True,psl.end_at_last_stage=False,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, alpha from 0.01, LayerNorm critics, last stage to
    its horizon)
  metric: success_rate
  comparable: false
  note: 'SAC (temperature from 0.01, LayerNorm critics, the last stage run to its
    horizon) on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera'
  paper:
    source: psl_appendix
    table: C.2-text
    method: PSL
    task: single-stage (11 tasks)
    metric: asymptotic_success_rate
- task: obstructed/lift
  algo: sac
  variant: algo.alpha_init=0.01,algo.critic_layer_norm=True,psl.end_at_last_stage=False,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, alpha from 0.01, LayerNorm critics, last stage to
    its horizon)
  metric: success_rate
  reach: converged
  x: episodes
- task: obstructed/push
  algo: sac
  variant: algo.alpha_init=0.01,algo.critic_layer_norm=True,psl.end_at_last_stage=False,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, alpha from 0.01, LayerNorm critics, last stage to
    its horizon)
  metric: success_rate
  comparable: false
  note: 'SAC (temperature from 0.01, LayerNorm critics, the last stage run to its
    horizon) on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera'
  paper:
    source: psl_appendix
    table: C.2-text
    method: PSL
    task: single-stage (11 tasks)
    metric: asymptotic_success_rate
- task: obstructed/push
  algo: sac
  variant: algo.alpha_init=0.01,algo.critic_layer_norm=True,psl.end_at_last_stage=False,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, alpha from 0.01, LayerNorm critics, last stage to
    its horizon)
  metric: success_rate
  reach: converged
  x: episodes
- task: robosuite/door
  algo: sac
  variant: algo.alpha_init=0.01,algo.critic_layer_norm=True,psl.end_at_last_stage=False,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, alpha from 0.01, LayerNorm critics, last stage to
    its horizon)
  metric: success_rate
  comparable: false
  note: 'SAC (temperature from 0.01, LayerNorm critics, the last stage run to its
    horizon) on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera'
  paper:
    source: psl_appendix
    table: C.2-text
    method: PSL
    task: single-stage (11 tasks)
    metric: asymptotic_success_rate
- task: robosuite/door
  algo: sac
  variant: algo.alpha_init=0.01,algo.critic_layer_norm=True,psl.end_at_last_stage=False,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, alpha from 0.01, LayerNorm critics, last stage to
    its horizon)
  metric: success_rate
  reach: converged
  x: episodes
