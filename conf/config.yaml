# python -m bench.train [task=<family>/<name>] [algo=<name>] [budget=smoke|cpu|paper] [seed=N]
# With no overrides: the demo job (UR10 reach, DQN, budget=cpu).
defaults:
  - task: ur10/reach
  - algo: dqn
  - budget: cpu
  - logger: csv
  - _self_
  - experiment: null   # after _self_, so that an experiment's values win over the ones below
  - override hydra/job_logging: console
  - override hydra/hydra_logging: none

name: demo        # the experiment a run belongs to; experiment configs set it
seed: 0
threads: 1        # torch threads per run; 1 keeps CPU runs deterministic and parallel jobs fair
num_envs: 1       # envs stepped as one batch for collection (TorchRL SerialEnv); ppo, sac, random
progress: true    # tqdm bar on training

# One folder per run, named by what was run, so that rerunning a command resumes its run. Overrides
# other than task/algo/seed (e.g. algo.lr=1e-4, budget=smoke) name a variant folder of their own.
hydra:
  run:
    dir: results/runs/${name}/${task.family}/${task.name}/${algo.name}/${variant:${hydra:job.override_dirname}}seed_${seed}
  sweep:
    dir: results/runs/${name}
    subdir: ${task.family}/${task.name}/${algo.name}/${variant:${hydra:job.override_dirname}}seed_${seed}
  output_subdir: null   # the run record (config.yaml) already holds the resolved config
  job:
    chdir: false
    config:
      override_dirname:
        exclude_keys: [task, algo, seed, experiment, name, progress, threads, logger, algo.nav_run, algo.man_run,
                       hydra.run.dir, hydra.sweep.dir, hydra/launcher, hydra.launcher.n_jobs]
