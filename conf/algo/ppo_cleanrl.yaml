# PPO with CleanRL's settings (cleanrl/ppo_continuous_action.py): orthogonal initialisation, a
# state-independent log-std, an unsquashed Gaussian (the env clips), a clipped value loss at
# 0.25 x MSE, the learning rate annealed to 0 over the run, standardised observations, rewards
# scaled by the discounted return's running std and clipped to +-10, Adam eps 1e-5. 2048 steps per
# batch, 10 epochs of 32 minibatches. What still differs from CleanRL: observations and rewards
# are standardised by statistics updated after each batch (CleanRL's wrappers update every step),
# the observation variance is floored at 1e-4 (CleanRL's eps 1e-8), the value is bootstrapped at
# a time-limit truncation (CleanRL treats it as the episode's end), and minibatches are drawn
# with torch.randperm (CleanRL's with NumPy).
defaults:
  - /algo/ppo@_here_
  - _self_
name: ppo_cleanrl
policy_output: linear
init: orthogonal
log_std: state_independent
clip_value: 0.2
value_coeff: 0.25
anneal_lr_steps: ${budget.total_steps}
obs_norm: true
reward_norm: true
adam_eps: 1.0e-5
