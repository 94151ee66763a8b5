# A robosuite task (tasks/robosuite.py): task=robosuite/<name>, names in tasks.robosuite.TASKS.
# Panda with OSC_POSE (robosuite's BASIC composite controller), dense rewards, 20 Hz: as PSL used it.
defaults:
  - /task/manipulation/base@_here_
  - _self_
family: robosuite
name: lift
robot: Panda
controller: BASIC            # robosuite's default composite controller: OSC_POSE on the arm
reward_shaping: true         # PSL: "the reward function defined by the environment" (dense), §D.3.2
control_freq: 20
horizon: 500                 # robosuite's benchmark horizon (Zhu et al. 2020, robosuite v1.0 benchmarks)
wrist_camera: robot0_eye_in_hand
fixed_cameras: [agentview, sideview]   # the first is the policy's fixed view; all are calibrated
workspace: [[-0.45, -0.65, 0.78], [0.45, 0.65, 1.6]]   # m, world: PSL's point-cloud crop (§D.2)
budgets:                     # agent steps
  smoke: {total_steps: 100, eval_every: 50, eval_episodes: 1, train_log_every: 50}
  cpu: {total_steps: 20000, eval_every: 2500, eval_episodes: 5, train_log_every: 1000}
  paper: {total_steps: 1000000, eval_every: 10000, eval_episodes: 10, train_log_every: 5000}
