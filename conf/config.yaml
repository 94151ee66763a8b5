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

# Plan-Seq-Learn (tasks/psl/; used by a manipulation task with task.method=psl and by algo=saycan).
plan:
  source: cached     # cached: the PSL appendix's plans (§G) | llm: ask plan.llm, cache the answer on disk
  corrupt: null      # null | swap | wrong_object | wrong_operator: a wrong plan on purpose (Fig. C.4)
  llm:
    url: https://api.openai.com/v1   # any OpenAI-compatible chat-completions endpoint
    model: gpt-4                     # PSL used GPT-4 at temperature 0 (§D.1)
    api_key_env: OPENAI_API_KEY      # the key is read from this environment variable, never stored
    timeout_s: 60
    cache_dir: results/plans         # one JSON file per (model, prompt): reruns are offline and identical
seq:
  mode: teleport     # teleport: set the joints to the planned goal (the official fast mode) | plan: follow the path through the controller
  planner: bitstar   # OMPL planner: bitstar (AIT*'s predecessor; the ompl 2.0.1 wheel has no AIT*) | rrtconnect
  max_checks: 20000  # collision checks one planning query may spend (a count, not seconds: deterministic)
  camera_size: 128   # px of the two calibrated views the Sequencing module reads
psl:
  stage_horizon: 25  # learner steps per stage (§D.3.2)
