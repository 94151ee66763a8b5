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
