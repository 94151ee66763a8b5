# Hierarchical RL, all levels from scratch (whole_body_manipulation_thesis Algorithm 2).
# Each level is PPO with the thesis's networks (Table II: 2 x 64, Adam, batch 4000, gamma 0.99).
defaults:
  - /algo/ppo@high
  - /algo/ppo@low
  - _self_
name: hrl_joint
n_low: 20                    # agent steps an option runs (or until the episode ends)
reward_weights: {nav: 0.3, man: 0.7}   # the high level's share of each low level's reward
frames_per_batch: 4000       # env steps between updates of all levels (Table II batch)
high: {minibatch_size: 500}  # 8 minibatches per 4000-step batch (the thesis does not give it)
low: {minibatch_size: 500}
