# SLURM through submitit (pip install -e '.[slurm]'): python -m bench.train -m hydra/launcher=slurm ...
defaults:
  - submitit_slurm
timeout_min: 720
cpus_per_task: 4
gpus_per_node: 1
mem_gb: 32
partition: null
array_parallelism: 64
