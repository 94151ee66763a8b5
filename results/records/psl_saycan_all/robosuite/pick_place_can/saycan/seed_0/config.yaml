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
    prompt: skills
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
    control_steps: 1
    rotation: true
    end_at_last_stage: true
    last_stage_until_success: true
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
  family: robosuite
  name: pick_place_can
  robot: Panda
  controller: BASIC
  reward_shaping: true
  control_freq: 20
  horizon: 500
  wrist_camera: robot0_eye_in_hand
  fixed_cameras:
  - agentview
  - birdview
  workspace:
  - - -0.45
    - -0.65
    - 0.78
  - - 0.45
    - 0.65
    - 1.6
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
  name: saycan
  frames_per_batch: 64
  gain: 0.6
  reach_tolerance: 0.01
  grasp_depth: 0.01
  approach_steps: 12
  grip_steps: 8
  lift_speed: 0.05
  place_clearance: 0.02
  push_speed: 0.03
  turn_speed: 0.3
budget:
  name: cpu
  total_steps: 1
  eval_every: 1
  eval_episodes: 10
  train_log_every: 1000
logger:
  name: csv
name: psl_saycan_all
seed: 0
threads: 1
num_envs: 1
progress: false
plan:
  source: cached
  prompt: skills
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
  control_steps: 1
  rotation: true
  end_at_last_stage: true
  last_stage_until_success: true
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
- task: metaworld/assembly
  algo: saycan
  metric: success_rate
  paper:
    source: psl_appendix
    table: C.2
    method: SayCan
    task: MW-Assembly
    metric: success_rate
- task: metaworld/bin_picking
  algo: saycan
  metric: success_rate
  paper:
    source: psl_appendix
    table: C.2
    method: SayCan
    task: MW-BinPick
    metric: success_rate
- task: metaworld/hammer
  algo: saycan
  metric: success_rate
  paper:
    source: psl_appendix
    table: C.2
    method: SayCan
    task: MW-Hammer
    metric: success_rate
- task: robosuite/door
  algo: saycan
  metric: success_rate
- task: robosuite/lift
  algo: saycan
  metric: success_rate
- task: robosuite/nut_assembly
  algo: saycan
  metric: success_rate
- task: robosuite/nut_assembly_round
  algo: saycan
  metric: success_rate
- task: robosuite/nut_assembly_square
  algo: saycan
  metric: success_rate
- task: robosuite/pick_place_bread
  algo: saycan
  metric: success_rate
- task: robosuite/pick_place_can
  algo: saycan
  metric: success_rate
- task: robosuite/pick_place_can_bread
  algo: saycan
  metric: success_rate
- task: robosuite/pick_place_cereal
  algo: saycan
  metric: success_rate
- task: robosuite/pick_place_cereal_milk
  algo: saycan
  metric: success_rate
- task: robosuite/pick_place_milk
  algo: saycan
  metric: success_rate
- task: metaworld/disassemble
  algo: saycan
  metric: success_rate
- task: kitchen/kettle
  algo: saycan
  metric: success_rate
- task: kitchen/light_switch
  algo: saycan
  metric: success_rate
- task: kitchen/microwave
  algo: saycan
  metric: success_rate
- task: kitchen/ms10
  algo: saycan
  metric: success_rate
- task: kitchen/ms3
  algo: saycan
  metric: success_rate
- task: kitchen/ms4
  algo: saycan
  metric: success_rate
- task: kitchen/ms5
  algo: saycan
  metric: success_rate
- task: kitchen/ms7
  algo: saycan
  metric: success_rate
- task: kitchen/slide_cabinet
  algo: saycan
  metric: success_rate
- task: kitchen/top_left_burner
  algo: saycan
  metric: success_rate
- task: obstructed/assembly
  algo: saycan
  metric: success_rate
- task: obstructed/lift
  algo: saycan
  metric: success_rate
- task: obstructed/push
  algo: saycan
  metric: success_rate
- task: robosuite/door
  algo: saycan
  metric: stages_completed
- task: robosuite/lift
  algo: saycan
  metric: stages_completed
- task: robosuite/nut_assembly
  algo: saycan
  metric: stages_completed
- task: robosuite/nut_assembly_round
  algo: saycan
  metric: stages_completed
- task: robosuite/nut_assembly_square
  algo: saycan
  metric: stages_completed
- task: robosuite/pick_place_bread
  algo: saycan
  metric: stages_completed
- task: robosuite/pick_place_can
  algo: saycan
  metric: stages_completed
- task: robosuite/pick_place_can_bread
  algo: saycan
  metric: stages_completed
- task: robosuite/pick_place_cereal
  algo: saycan
  metric: stages_completed
- task: robosuite/pick_place_cereal_milk
  algo: saycan
  metric: stages_completed
- task: robosuite/pick_place_milk
  algo: saycan
  metric: stages_completed
- task: metaworld/assembly
  algo: saycan
  metric: stages_completed
- task: metaworld/bin_picking
  algo: saycan
  metric: stages_completed
- task: metaworld/disassemble
  algo: saycan
  metric: stages_completed
- task: metaworld/hammer
  algo: saycan
  metric: stages_completed
- task: kitchen/kettle
  algo: saycan
  metric: stages_completed
- task: kitchen/light_switch
  algo: saycan
  metric: stages_completed
- task: kitchen/microwave
  algo: saycan
  metric: stages_completed
- task: kitchen/ms10
  algo: saycan
  metric: stages_completed
- task: kitchen/ms3
  algo: saycan
  metric: stages_completed
- task: kitchen/ms4
  algo: saycan
  metric: stages_completed
- task: kitchen/ms5
  algo: saycan
  metric: stages_completed
- task: kitchen/ms7
  algo: saycan
  metric: stages_completed
- task: kitchen/slide_cabinet
  algo: saycan
  metric: stages_completed
- task: kitchen/top_left_burner
  algo: saycan
  metric: stages_completed
- task: obstructed/assembly
  algo: saycan
  metric: stages_completed
- task: obstructed/lift
  algo: saycan
  metric: stages_completed
- task: obstructed/push
  algo: saycan
  metric: stages_completed
