# Local parallel sweeps on this machine's cores: python -m bench.train -m hydra/launcher=local ...
defaults:
  - joblib
n_jobs: 2
