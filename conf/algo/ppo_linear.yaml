# PPO with an unsquashed Gaussian policy head (the whole-body thesis's "PPO-linear", Table IV):
# actions outside the bounds are clipped by the env.
defaults:
  - /algo/ppo@_here_
  - _self_
name: ppo_linear
policy_output: linear
