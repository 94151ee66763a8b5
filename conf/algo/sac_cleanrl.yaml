# SAC with CleanRL's settings (cleanrl/sac_continuous_action.py): the SB3 defaults of sac.yaml
# but for a Q and temperature learning rate of 1e-3, the actor and temperature stepped twice every
# second Q step, and the actor's log-std squashed into [-5, 2]. What still differs from CleanRL:
# the target entropy and alpha come from TorchRL's SACLoss (the same -|A|, log-alpha 0), and the
# warm-up counts transitions over all envs.
defaults:
  - /algo/sac@_here_
  - _self_
name: sac_cleanrl
q_lr: 1.0e-3
alpha_lr: 1.0e-3
policy_frequency: 2
log_std_bounds: [-5.0, 2.0]
