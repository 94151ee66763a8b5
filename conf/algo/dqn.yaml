# DQN as the UR10 thesis used it (§4.4): replay, target network, Adam, MSE.
name: dqn
hidden: [256, 256]           # the thesis does not print its Keras layer sizes
lr: 1.0e-3                   # Keras Adam default, which the thesis's Keras agent used
gamma: 0.95
batch_size: 256              # §4.4.8
learning_starts_batches: 8   # replay starts at 8 x batch transitions (§4.4.8)
buffer_size: 100000
updates_per_step: 1.0        # gradient steps per collected frame
target_update: 0.005         # >= 1: hard copy every N updates; < 1: Polyak tau
double_dqn: false
grad_clip: 10.0
eps_init: 1.0
eps_decay: 0.97              # per episode (§3.5.3: a constant decay factor)
eps_min: 0.02
