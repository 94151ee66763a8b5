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
  terminate_on_success: false
  metrics:
  - stages_done
  metric_goals:
    success_rate: max
    return_mean: max
    stages_done: max
  final_metric: success_rate
  max_episode_steps: 500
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
    stage_horizon: 50
    control_steps: 2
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
  family: metaworld
  name: assembly
  goal_set_seed: 0
  horizon: 500
  wrist_camera: gripperPOV
  fixed_cameras:
  - corner
  - corner2
  workspace:
  - - -0.6
    - 0.3
    - -0.01
  - - 0.6
    - 1.1
    - 0.6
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
name: psl_tab_c2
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
  stage_horizon: 50
  control_steps: 2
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
  psl.stage_horizon: 50
  task: metaworld/assembly
- task.method: psl
  task.obs: local_state
  algo: sac
  psl.control_steps: 2
  psl.stage_horizon: 50
- task.method: psl
  task.obs: local_state
  algo: sac
  psl.control_steps: 2
  psl.stage_horizon: 50
  psl.end_at_last_stage: 'False'
- task.method: psl
  task.obs: local_state
  algo: sac
  psl.control_steps: 2
  psl.stage_horizon: 50
  psl.end_at_last_stage: 'False'
  algo.reward_scale: 0.1
  task: metaworld/assembly
- task.method: psl
  task.obs: local_state
  algo: sac
  psl.control_steps: 2
  psl.stage_horizon: 50
  budget.total_steps: 60000
  task: metaworld/assembly
- task.method: psl
  task.obs: local_state
  algo: sac
  psl.control_steps: 2
  psl.stage_horizon: 50
  algo.alpha_init: 0.01
  algo.critic_layer_norm: 'True'
  task: metaworld/hammer
- algo: saycan
  task.method: psl
  task.obs: local_state
  plan.prompt: skills
  psl.stage_horizon: 50
  budget.total_steps: 1
  budget.eval_every: 1
  budget.eval_episodes: 50
- algo: sac
table_files:
  psl_c2:
  - C.2
  psl_fig_c3:
  - C.3
table:
- task: metaworld/bin_picking
  algo: sac
  variant: task.method=psl,task.obs=local_state
  label: PSL (SAC, local state)
  metric: success_rate
  comparable: false
  note: 'SAC on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera'
  paper:
    source: psl_appendix
    table: C.2
    method: PSL
    task: MW-BinPick
    metric: success_rate
- task: metaworld/assembly
  algo: sac
  variant: task.method=psl,task.obs=local_state
  label: PSL (SAC, local state)
  metric: success_rate
  comparable: false
  note: 'SAC on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera'
  paper:
    source: psl_appendix
    table: C.2
    method: PSL
    task: MW-Assembly
    metric: success_rate
- task: metaworld/hammer
  algo: sac
  variant: task.method=psl,task.obs=local_state
  label: PSL (SAC, local state)
  metric: success_rate
  comparable: false
  note: 'SAC on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera'
  paper:
    source: psl_appendix
    table: C.2
    method: PSL
    task: MW-Hammer
    metric: success_rate
- task: metaworld/assembly
  algo: sac
  variant: psl.stage_horizon=50,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, 50 steps/stage)
  metric: success_rate
  comparable: false
  note: 'SAC on local state at 20k learner steps, 50 per stage (the paper: 25); the
    paper: DrQ-v2 on the wrist camera'
  paper:
    source: psl_appendix
    table: C.2
    method: PSL
    task: MW-Assembly
    metric: success_rate
- task: metaworld/bin_picking
  algo: sac
  variant: psl.control_steps=2,psl.stage_horizon=50,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, official MW episode)
  metric: success_rate
  comparable: false
  note: 'SAC on local state at 20k learner actions of 2 control steps, 50 per stage
    (the official code''s Meta-World episode); the paper: DrQ-v2 on the wrist camera'
  paper:
    source: psl_appendix
    table: C.2
    method: PSL
    task: MW-BinPick
    metric: success_rate
- task: metaworld/assembly
  algo: sac
  variant: psl.control_steps=2,psl.stage_horizon=50,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, official MW episode)
  metric: success_rate
  comparable: false
  note: 'SAC on local state at 20k learner actions of 2 control steps, 50 per stage
    (the official code''s Meta-World episode); the paper: DrQ-v2 on the wrist camera'
  paper:
    source: psl_appendix
    table: C.2
    method: PSL
    task: MW-Assembly
    metric: success_rate
- task: metaworld/hammer
  algo: sac
  variant: psl.control_steps=2,psl.stage_horizon=50,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, official MW episode)
  metric: success_rate
  comparable: false
  note: 'SAC on local state at 20k learner actions of 2 control steps, 50 per stage
    (the official code''s Meta-World episode); the paper: DrQ-v2 on the wrist camera'
  paper:
    source: psl_appendix
    table: C.2
    method: PSL
    task: MW-Hammer
    metric: success_rate
- task: metaworld/bin_picking
  algo: sac
  variant: psl.control_steps=2,psl.end_at_last_stage=False,psl.stage_horizon=50,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, official MW episode, fixed length)
  metric: success_rate
  comparable: false
  note: 'SAC on local state at 20k learner actions of 2 control steps, 50 per stage,
    the last stage run to its horizon (the official code''s fixed-length Meta-World
    episode); the paper: DrQ-v2 on the wrist camera'
  paper:
    source: psl_appendix
    table: C.2
    method: PSL
    task: MW-BinPick
    metric: success_rate
- task: metaworld/assembly
  algo: sac
  variant: psl.control_steps=2,psl.end_at_last_stage=False,psl.stage_horizon=50,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, official MW episode, fixed length)
  metric: success_rate
  comparable: false
  note: 'SAC on local state at 20k learner actions of 2 control steps, 50 per stage,
    the last stage run to its horizon (the official code''s fixed-length Meta-World
    episode); the paper: DrQ-v2 on the wrist camera'
  paper:
    source: psl_appendix
    table: C.2
    method: PSL
    task: MW-Assembly
    metric: success_rate
- task: metaworld/hammer
  algo: sac
  variant: psl.control_steps=2,psl.end_at_last_stage=False,psl.stage_horizon=50,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, official MW episode, fixed length)
  metric: success_rate
  comparable: false
  note: 'SAC on local state at 20k learner actions of 2 control steps, 50 per stage,
    the last stage run to its horizon (the official code''s fixed-length Meta-World
    episode); the paper: DrQ-v2 on the wrist camera'
  paper:
    source: psl_appendix
    table: C.2
    method: PSL
    task: MW-Hammer
    metric: success_rate
- task: metaworld/assembly
  algo: sac
  variant: algo.reward_scale=0.1,psl.control_steps=2,psl.end_at_last_stage=False,psl.stage_horizon=50,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, official MW episode, fixed length, rewards x0.1)
  metric: success_rate
  comparable: false
  note: 'as the fixed-length row, SAC learning from rewards x0.1; the paper: DrQ-v2
    on the wrist camera'
  paper:
    source: psl_appendix
    table: C.2
    method: PSL
    task: MW-Assembly
    metric: success_rate
- task: metaworld/assembly
  algo: sac
  variant: budget.total_steps=60000,psl.control_steps=2,psl.stage_horizon=50,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, official MW episode, 60k)
  metric: success_rate
  comparable: false
  note: 'SAC on local state at 60k learner actions of 2 control steps, 50 per stage
    (the official code''s Meta-World episode); the paper: DrQ-v2 on the wrist camera'
  paper:
    source: psl_appendix
    table: C.2
    method: PSL
    task: MW-Assembly
    metric: success_rate
- task: metaworld/hammer
  algo: sac
  variant: algo.alpha_init=0.01,algo.critic_layer_norm=True,psl.control_steps=2,psl.stage_horizon=50,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, official MW episode, alpha from 0.01, LayerNorm critics)
  metric: success_rate
  comparable: false
  note: 'as the official-episode row, SAC''s temperature from 0.01 and LayerNorm critics;
    the paper: DrQ-v2 on the wrist camera'
  paper:
    source: psl_appendix
    table: C.2
    method: PSL
    task: MW-Hammer
    metric: success_rate
- task: metaworld/bin_picking
  algo: sac
  label: E2E (SAC, state)
  metric: success_rate
  comparable: false
  note: 'SAC on state at 20k steps; the paper: DrQ-v2 on the fixed camera'
  paper:
    source: psl_appendix
    table: C.2
    method: E2E
    task: MW-BinPick
    metric: success_rate
- task: metaworld/assembly
  algo: sac
  label: E2E (SAC, state)
  metric: success_rate
  comparable: false
  note: 'SAC on state at 20k steps; the paper: DrQ-v2 on the fixed camera'
  paper:
    source: psl_appendix
    table: C.2
    method: E2E
    task: MW-Assembly
    metric: success_rate
- task: metaworld/hammer
  algo: sac
  label: E2E (SAC, state)
  metric: success_rate
  comparable: false
  note: 'SAC on state at 20k steps; the paper: DrQ-v2 on the fixed camera'
  paper:
    source: psl_appendix
    table: C.2
    method: E2E
    task: MW-Hammer
    metric: success_rate
- task: metaworld/bin_picking
  algo: saycan
  variant:
    plan.prompt: skills
  label: SayCan
  metric: success_rate
  paper:
    source: psl_appendix
    table: C.2
    method: SayCan
    task: MW-BinPick
    metric: success_rate
- task: metaworld/assembly
  algo: saycan
  variant:
    plan.prompt: skills
  label: SayCan
  metric: success_rate
  paper:
    source: psl_appendix
    table: C.2
    method: SayCan
    task: MW-Assembly
    metric: success_rate
- task: metaworld/hammer
  algo: saycan
  variant:
    plan.prompt: skills
  label: SayCan
  metric: success_rate
  paper:
    source: psl_appendix
    table: C.2
    method: SayCan
    task: MW-Hammer
    metric: success_rate
- task: metaworld/bin_picking
  algo: raps
  label: RAPS
  metric: success_rate
  reference_only: 'RAPS is not in this suite: the appendix copies its numbers from
    Dalal et al. 2021 (§E.1)'
  paper:
    source: psl_appendix
    table: C.2
    method: RAPS
    task: MW-BinPick
    metric: success_rate
- task: metaworld/assembly
  algo: raps
  label: RAPS
  metric: success_rate
  reference_only: 'RAPS is not in this suite: the appendix copies its numbers from
    Dalal et al. 2021 (§E.1)'
  paper:
    source: psl_appendix
    table: C.2
    method: RAPS
    task: MW-Assembly
    metric: success_rate
- task: metaworld/hammer
  algo: raps
  label: RAPS
  metric: success_rate
  reference_only: 'RAPS is not in this suite: the appendix copies its numbers from
    Dalal et al. 2021 (§E.1)'
  paper:
    source: psl_appendix
    table: C.2
    method: RAPS
    task: MW-Hammer
    metric: success_rate
- task: metaworld/bin_picking
  algo: tamp
  label: TAMP
  metric: success_rate
  reference_only: 'TAMP is not in this suite: PDDLStream with privileged simulator
    state and a problem file per task (§E.3)'
  paper:
    source: psl_appendix
    table: C.2
    method: TAMP
    task: MW-BinPick
    metric: success_rate
- task: metaworld/assembly
  algo: tamp
  label: TAMP
  metric: success_rate
  reference_only: 'TAMP is not in this suite: PDDLStream with privileged simulator
    state and a problem file per task (§E.3)'
  paper:
    source: psl_appendix
    table: C.2
    method: TAMP
    task: MW-Assembly
    metric: success_rate
- task: metaworld/hammer
  algo: tamp
  label: TAMP
  metric: success_rate
  reference_only: 'TAMP is not in this suite: PDDLStream with privileged simulator
    state and a problem file per task (§E.3)'
  paper:
    source: psl_appendix
    table: C.2
    method: TAMP
    task: MW-Hammer
    metric: success_rate
- task: metaworld/bin_picking
  algo: sac
  variant: task.method=psl,task.obs=local_state
  label: PSL (SAC, local state)
  metric: success_rate
  reach: converged
  x: episodes
  in_table: C.3
- task: metaworld/bin_picking
  algo: sac
  variant: task.method=psl,task.obs=local_state
  label: PSL (SAC, local state)
  metric: success_rate
  reach: converged
  x: env_steps
  in_table: C.3
- task: metaworld/bin_picking
  algo: sac
  label: E2E (SAC, state)
  metric: success_rate
  reach: final
  x: env_steps
  in_table: C.3
- task: metaworld/bin_picking
  algo: sac
  variant: task.method=psl,task.obs=local_state
  label: PSL (SAC, local state)
  metric: stages_completed
  in_table: C.3
- task: metaworld/bin_picking
  algo: sac
  variant: task.method=psl,task.obs=local_state
  label: PSL (SAC, local state)
  metric: stage_1_done
  in_table: C.3
- task: metaworld/assembly
  algo: sac
  variant: task.method=psl,task.obs=local_state
  label: PSL (SAC, local state)
  metric: success_rate
  reach: converged
  x: episodes
  in_table: C.3
- task: metaworld/assembly
  algo: sac
  variant: task.method=psl,task.obs=local_state
  label: PSL (SAC, local state)
  metric: success_rate
  reach: converged
  x: env_steps
  in_table: C.3
- task: metaworld/assembly
  algo: sac
  label: E2E (SAC, state)
  metric: success_rate
  reach: final
  x: env_steps
  in_table: C.3
- task: metaworld/assembly
  algo: sac
  variant: task.method=psl,task.obs=local_state
  label: PSL (SAC, local state)
  metric: stages_completed
  in_table: C.3
- task: metaworld/assembly
  algo: sac
  variant: task.method=psl,task.obs=local_state
  label: PSL (SAC, local state)
  metric: stage_1_done
  in_table: C.3
- task: metaworld/hammer
  algo: sac
  variant: task.method=psl,task.obs=local_state
  label: PSL (SAC, local state)
  metric: success_rate
  reach: converged
  x: episodes
  in_table: C.3
- task: metaworld/hammer
  algo: sac
  variant: task.method=psl,task.obs=local_state
  label: PSL (SAC, local state)
  metric: success_rate
  reach: converged
  x: env_steps
  in_table: C.3
- task: metaworld/hammer
  algo: sac
  label: E2E (SAC, state)
  metric: success_rate
  reach: final
  x: env_steps
  in_table: C.3
- task: metaworld/hammer
  algo: sac
  variant: task.method=psl,task.obs=local_state
  label: PSL (SAC, local state)
  metric: stages_completed
  in_table: C.3
- task: metaworld/hammer
  algo: sac
  variant: task.method=psl,task.obs=local_state
  label: PSL (SAC, local state)
  metric: stage_1_done
  in_table: C.3
- task: metaworld/assembly
  algo: sac
  variant: psl.stage_horizon=50,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, 50 steps/stage)
  metric: success_rate
  reach: converged
  x: episodes
  in_table: C.3
- task: metaworld/assembly
  algo: sac
  variant: psl.stage_horizon=50,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, 50 steps/stage)
  metric: stage_1_done
  in_table: C.3
- task: metaworld/bin_picking
  algo: sac
  variant: psl.control_steps=2,psl.stage_horizon=50,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, official MW episode)
  metric: success_rate
  reach: converged
  x: episodes
  in_table: C.3
- task: metaworld/bin_picking
  algo: sac
  variant: psl.control_steps=2,psl.stage_horizon=50,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, official MW episode)
  metric: success_rate
  reach: converged
  x: env_steps
  in_table: C.3
- task: metaworld/bin_picking
  algo: sac
  variant: psl.control_steps=2,psl.stage_horizon=50,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, official MW episode)
  metric: stage_1_done
  in_table: C.3
- task: metaworld/assembly
  algo: sac
  variant: psl.control_steps=2,psl.stage_horizon=50,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, official MW episode)
  metric: success_rate
  reach: converged
  x: episodes
  in_table: C.3
- task: metaworld/assembly
  algo: sac
  variant: psl.control_steps=2,psl.stage_horizon=50,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, official MW episode)
  metric: success_rate
  reach: converged
  x: env_steps
  in_table: C.3
- task: metaworld/assembly
  algo: sac
  variant: psl.control_steps=2,psl.stage_horizon=50,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, official MW episode)
  metric: stage_1_done
  in_table: C.3
- task: metaworld/hammer
  algo: sac
  variant: psl.control_steps=2,psl.stage_horizon=50,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, official MW episode)
  metric: success_rate
  reach: converged
  x: episodes
  in_table: C.3
- task: metaworld/hammer
  algo: sac
  variant: psl.control_steps=2,psl.stage_horizon=50,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, official MW episode)
  metric: success_rate
  reach: converged
  x: env_steps
  in_table: C.3
- task: metaworld/hammer
  algo: sac
  variant: psl.control_steps=2,psl.stage_horizon=50,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, official MW episode)
  metric: stage_1_done
  in_table: C.3
- task: metaworld/assembly
  algo: sac
  variant: budget.total_steps=60000,psl.control_steps=2,psl.stage_horizon=50,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, official MW episode, 60k)
  metric: success_rate
  reach: converged
  x: episodes
  in_table: C.3
- task: metaworld/assembly
  algo: sac
  variant: budget.total_steps=60000,psl.control_steps=2,psl.stage_horizon=50,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, official MW episode, 60k)
  metric: stage_1_done
  in_table: C.3
- task: metaworld/bin_picking
  algo: sac
  variant: psl.control_steps=2,psl.end_at_last_stage=False,psl.stage_horizon=50,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, official MW episode, fixed length)
  metric: success_rate
  reach: converged
  x: episodes
  in_table: C.3
- task: metaworld/bin_picking
  algo: sac
  variant: psl.control_steps=2,psl.end_at_last_stage=False,psl.stage_horizon=50,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, official MW episode, fixed length)
  metric: success_rate
  reach: converged
  x: env_steps
  in_table: C.3
- task: metaworld/bin_picking
  algo: sac
  variant: psl.control_steps=2,psl.end_at_last_stage=False,psl.stage_horizon=50,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, official MW episode, fixed length)
  metric: stage_1_done
  in_table: C.3
- task: metaworld/assembly
  algo: sac
  variant: psl.control_steps=2,psl.end_at_last_stage=False,psl.stage_horizon=50,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, official MW episode, fixed length)
  metric: success_rate
  reach: converged
  x: episodes
  in_table: C.3
- task: metaworld/assembly
  algo: sac
  variant: psl.control_steps=2,psl.end_at_last_stage=False,psl.stage_horizon=50,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, official MW episode, fixed length)
  metric: success_rate
  reach: converged
  x: env_steps
  in_table: C.3
- task: metaworld/assembly
  algo: sac
  variant: psl.control_steps=2,psl.end_at_last_stage=False,psl.stage_horizon=50,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, official MW episode, fixed length)
  metric: stage_1_done
  in_table: C.3
- task: metaworld/hammer
  algo: sac
  variant: psl.control_steps=2,psl.end_at_last_stage=False,psl.stage_horizon=50,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, official MW episode, fixed length)
  metric: success_rate
  reach: converged
  x: episodes
  in_table: C.3
- task: metaworld/hammer
  algo: sac
  variant: psl.control_steps=2,psl.end_at_last_stage=False,psl.stage_horizon=50,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, official MW episode, fixed length)
  metric: success_rate
  reach: converged
  x: env_steps
  in_table: C.3
- task: metaworld/hammer
  algo: sac
  variant: psl.control_steps=2,psl.end_at_last_stage=False,psl.stage_horizon=50,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, official MW episode, fixed length)
  metric: stage_1_done
  in_table: C.3
- task: metaworld/assembly
  algo: sac
  variant: algo.reward_scale=0.1,psl.control_steps=2,psl.end_at_last_stage=False,psl.stage_horizon=50,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, official MW episode, fixed length, rewards x0.1)
  metric: stage_1_done
  in_table: C.3
- task: metaworld/hammer
  algo: sac
  variant: algo.alpha_init=0.01,algo.critic_layer_norm=True,psl.control_steps=2,psl.stage_horizon=50,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, official MW episode, alpha from 0.01, LayerNorm critics)
  metric: success_rate
  reach: converged
  x: episodes
  in_table: C.3
- task: metaworld/hammer
  algo: sac
  variant: algo.alpha_init=0.01,algo.critic_layer_norm=True,psl.control_steps=2,psl.stage_horizon=50,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, official MW episode, alpha from 0.01, LayerNorm critics)
  metric: success_rate
  reach: converged
  x: env_steps
  in_table: C.3
- task: metaworld/hammer
  algo: sac
  variant: algo.alpha_init=0.01,algo.critic_layer_norm=True,psl.control_steps=2,psl.stage_horizon=50,task.method=psl,task.obs=local_state
  label: PSL (SAC, local state, official MW episode, alpha from 0.01, LayerNorm critics)
  metric: stage_1_done
  in_table: C.3
