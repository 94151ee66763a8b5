# UR10 reach with continuous joint control: the same arm, targets and reward as ur10/reach, but an
# action moves all four joints by up to max_joint_step rad (for SAC / PPO; no Q-table applies).
defaults:
  - /task/ur10/reach@_here_
  - _self_
name: reach_continuous
control: continuous
max_episode_steps: 100
metrics: [steps_to_target]
metric_goals: {steps_to_target: min, success_rate: max, return_mean: max}
