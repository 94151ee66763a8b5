# Tabular Q-learning, thesis Algorithm 1 (§3.7.2, §4.3).
name: qlearning
alpha: 0.5                   # §3.7.2
gamma: 0.95
eps_init: 1.0
eps_decay: 0.995             # per episode; reaches ~0.007 after the thesis's 1000 episodes
eps_min: 0.01
