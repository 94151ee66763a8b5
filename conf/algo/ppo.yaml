# PPO (Schulman et al. 2017), CleanRL's MuJoCo defaults; the whole-body thesis (Table II) uses
# 2 x 64 MLPs, batch 4000 and gamma 0.99.
name: ppo
hidden: [64, 64]
activation: Tanh
policy_output: tanh          # tanh: squashed into the action bounds; linear: unsquashed Gaussian
lr: 3.0e-4
gamma: 0.99
gae_lambda: 0.95
clip_epsilon: 0.2
entropy_coeff: 0.0
value_coeff: 0.5
frames_per_batch: 2048       # frames collected per update
epochs: 10
minibatch_size: 64
max_grad_norm: 0.5
compile: false               # torch.compile the loss and the draw, Adam fused (algos.compiled): faster, not eager's bits
obs_norm: false              # standardise observations by running statistics (see algos/ppo.py)
reward_clip: null            # learn from rewards clipped to [-c, c] (see algos/ppo.py)
# CleanRL's variant sets these (conf/algo/ppo_cleanrl.yaml); the values here change nothing
init: default                # default (PyTorch's) | orthogonal (gains sqrt 2, 0.01, 1)
log_std: state_dependent     # state_dependent (a head output) | state_independent (a parameter)
clip_value: null             # clip the value prediction's change to +-c in its loss
anneal_lr_steps: null        # env steps over which lr falls linearly to 0
reward_norm: false           # rewards over the running std of the discounted return, clip 10
adam_eps: 1.0e-8
