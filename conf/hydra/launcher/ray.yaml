# A Ray cluster (pip install -e '.[ray]'): python -m bench.train -m hydra/launcher=ray ...
defaults:
  - ray
ray:
  init:
    address: null   # null starts a local Ray; set to "auto" on a cluster head node
  remote:
    num_cpus: 2
    num_gpus: 0
