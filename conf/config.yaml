# python -m bench.train [task=<family>/<name>] [algo=<name>] [budget=smoke|cpu|paper] [seed=N]
# With no overrides: the demo job, the UR10 thesis's own protocol for Tab. 4-5 (DQN reaching one
# fixed target, budget=cpu); `task=ur10/reach` is the held-out variant (a new target per episode).
defaults:
  - task: ur10/reach_fixed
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
        exclude_keys: [task, algo, seed, experiment, name, progress, threads, logger, algo.nav_run, algo.man_run, algo.stages,
                       hydra.run.dir, hydra.sweep.dir, hydra/launcher, hydra.launcher.n_jobs]

# Plan-Seq-Learn (tasks/psl/; used by a manipulation task with task.method=psl and by algo=saycan).
plan:
  source: cached     # cached: the PSL appendix's plans (§G) | llm: ask plan.llm, cache the answer on disk
  prompt: stages     # stages: §G's prompt, (object, stage termination) pairs (PSL) | skills: §E.4's skill library (SayCan)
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
  margin: 0.01       # m of clearance the robot keeps from the scene's points
  approach_height: 0.08   # m above a grasp target's estimated centre
  place_height: 0.08      # m the held object hangs above a place target's estimated centre
  standoff: 0.08          # m from a push/open/turn part, on the robot's side
  back_off: [1.0, 1.5, 2.0]   # those distances scaled by each in turn until a collision-free IK solution exists
  waypoint_step: 0.1      # rad between two waypoints the controller tracks (seq.mode=plan)
  steps_per_waypoint: 10
  waypoint_tolerance: 0.01   # m
psl:
  stage_horizon: 25  # learner steps per stage (§D.3.2)
  control_steps: 1   # the suite's control steps per learner action: §D.3.2's action repeat 1; the
                     # official code's Meta-World runs use 2 (and 100 learner steps an episode)
  rotation: true     # the learner's action turns the hand (the suite's own action, as the official
                     # code's OSC pose); false: position and gripper, the Sequencing's orientation held
  end_at_last_stage: true  # the episode ends when the last stage's check holds; false: the learner
                     # acts on in the last stage to its horizon (the official code's fixed-length episodes)
  last_stage_until_success: false  # true: ... ends there once the task's own success holds, else
                     # the stage runs on (robosuite's bins count an object once the hand has left it)
  # Stage termination from the estimated poses (§D.3.1); thresholds as the suites' own checks use them.
  lift: 0.02           # grasp: the object rose this much (m) since the stage began ...
  cage_margin: 0.01    # ... at least cage_points of its points lie within this (m) of the gripper's
  cage_points: 5       #     collision spheres, and the gripper is commanded closed
  place_radius: 0.05   # place: the held object within this (m, xy) of the target's centre ...
  place_height: 0.04   # ... and this (m, z): half the height the Sequencing module hangs it at
  push_distance: 0.05  # push: moved this far (m, xy), unless the object's plan data sets its own
  slide_distance: 0.1  # open/close a slide: moved this far (m) along it
  turn_angle: 0.3      # open/close/turn a hinge: turned this far (rad)
  metrics: [stages_reached, stages_completed, seq_failed, seq_steps, learner_steps, seq_contacts]
