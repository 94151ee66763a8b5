# Also stream every scalar to Weights & Biases (pip install -e '.[wandb]').
name: wandb
project: reprobench
mode: online   # offline: log locally, `wandb sync` later
