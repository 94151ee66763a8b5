# SAC (Haarnoja et al. 2018); defaults of Stable-Baselines3 / CleanRL for MuJoCo control.
name: sac
hidden: [256, 256]
lr: 3.0e-4
gamma: 0.99
tau: 0.005
batch_size: 256
buffer_size: 1000000
learning_starts: 5000        # uniform random actions before learning (CleanRL: 5e3)
updates_per_step: 1.0
alpha_init: 1.0
reward_scale: 1.0            # rewards are learnt from multiplied by this (returns are recorded unscaled)
critic_layer_norm: false     # LayerNorm (no affine) before each hidden ReLU of the Q-networks (DroQ, RLPD)
# CleanRL's variant sets these (conf/algo/sac_cleanrl.yaml); null / 1: as SB3
q_lr: null                   # Q-networks' learning rate (null: lr)
alpha_lr: null               # temperature's learning rate (null: lr)
policy_frequency: 1          # actor and temperature steps per Q step, delayed (CleanRL: 2)
log_std_bounds: null         # [low, high]: tanh-squashed log-std head (null: TorchRL's softplus)
