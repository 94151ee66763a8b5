# A Meta-World v3 task (tasks/metaworld.py): task=metaworld/base task.name=<any v3 task, e.g.
# button_press_topdown>, or a named config beside this file. MT1: one task, 50 goals.
defaults:
  - /task/manipulation/base@_here_
  - _self_
family: metaworld
name: assembly
goal_set_seed: 0              # fixes MT1's 50 training goals, shared by every run and its evaluation
horizon: 500                 # Meta-World's max_path_length (stepping past it raises)
wrist_camera: gripperPOV
fixed_cameras: [corner, corner2]   # the first is the policy's fixed view; all are calibrated
workspace: [[-0.6, 0.3, -0.01], [0.6, 1.1, 0.6]]   # m, world: PSL's point-cloud crop (§D.2)
budgets:                     # agent steps
  smoke: {total_steps: 100, eval_every: 50, eval_episodes: 1, train_log_every: 50}
  cpu: {total_steps: 20000, eval_every: 2500, eval_episodes: 5, train_log_every: 1000}
  paper: {total_steps: 1000000, eval_every: 10000, eval_episodes: 10, train_log_every: 5000}
