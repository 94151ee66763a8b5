# A DeepMind Control task: task=dmc/base task.name=<domain>_<task> (any suite task), or one of the
# named configs beside this file. Pixels follow DrQ-v2 (Yarats et al. 2021).
family: dmc
name: cartpole_swingup
obs: state                 # state | fixed (pixels from the DrQ-v2 camera)
render: fast               # fast | default (tasks/render.py); train and evaluate under one profile
image_size: 84
camera_id: null            # null: DrQ-v2's choice (2 for quadruped, else 0)
depth: false               # DMC cameras give RGB only (depth/segmentation: manipulation suites)
segmentation: false
frame_stack: 3
action_repeat: 2
max_episode_steps: 500     # agent steps per episode, training and evaluation (the suite's 1000
                           # simulator steps / action_repeat)
metrics: []
metric_goals: {return_mean: max}
final_metric: return_mean
# DrQ-v2's official per-task presets (its cfgs/task/*.yaml) sit in the named configs beside this
# file as `drqv2: {stddev_schedule, nstep, batch_size}`. Any other task gets the defaults
# (easy: linear(1.0,0.1,100000), nstep 3, batch 256); the official medium tasks (acrobot_swingup,
# cartpole_swingup_sparse, cheetah_run, finger_turn_*, hopper_hop, quadruped_*, reach_duplo,
# reacher_*, walker_run) need task.drqv2.stddev_schedule="linear(1.0,0.1,500000)", and the
# walker tasks task.drqv2.nstep=1 task.drqv2.batch_size=512.
budgets:                   # env (agent) steps; frames = steps x action_repeat
  smoke: {total_steps: 200, eval_every: 100, eval_episodes: 1, train_log_every: 100}
  cpu: {total_steps: 50000, eval_every: 5000, eval_episodes: 5, train_log_every: 1000}
  paper: {total_steps: 500000, eval_every: 5000, eval_episodes: 10, train_log_every: 1000}
