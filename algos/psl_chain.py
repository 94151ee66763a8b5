"""Chaining pre-trained policies through PSL's Sequencing module (appendix §C, Table C.1).

On a multi-stage task (`task.method=psl`), the Sequencing module takes the robot to each stage's
region as in training, and there the policy of a finished PSL run on that stage's single-stage task
acts until the stage's termination condition holds; nothing is trained (the record is one
evaluation). `algo.stages` lists one run folder per stage of the plan, in the plan's order (e.g.
K-MS-3: the kettle, light-switch and burner runs).

A chained policy must see what it was trained on: each run's policy inputs (`observation`,
`pixels`) must have the spec this task gives them, and it must be a PSL run, whose observations
are local to the stage. Whether its inputs stay in distribution (a wrist view does, a fixed view of
a kitchen that earlier stages changed does not) is what Table C.1 measures.
"""
from __future__ import annotations

from algos import AlgoConfigError, Algorithm

PRETRAINED = {"stages": None}   # any task: each stage's run is its own single-stage task's
POLICY_INPUTS = ("observation", "pixels")


def _inputs(spec) -> dict:
    present = set(spec.keys())
    return {key: (tuple(spec[key].shape), spec[key].dtype) for key in POLICY_INPUTS
            if key in present}


class Chain(Algorithm):
    learns = False

    def __init__(self, cfg, observation_spec, pretrained: dict):
        runs = [pretrained[f"stages.{i}"] for i in range(len(pretrained))]
        plan_length = sum(1 for key in list(observation_spec.keys())
                          if str(key).startswith("stage_") and str(key).endswith("_done"))
        if not runs or len(runs) != plan_length:
            raise AlgoConfigError(f"algo.stages must list one finished PSL run per stage of this "
                                  f"task's plan ({plan_length}); it lists {len(runs)}")
        wanted = _inputs(observation_spec)
        for i, build in enumerate(runs):
            if build.config.task.get("method") != "psl":
                raise AlgoConfigError(f"algo.stages[{i}]={build.run} is not a PSL run "
                                      f"(task.method={build.config.task.get('method')}); valid: "
                                      f"a run with task.method=psl")
            trained = _inputs(build.observation_spec)
            if trained != wanted:
                raise AlgoConfigError(
                    f"algo.stages[{i}]={build.run} was trained on inputs {_show(trained)}, and "
                    f"this task gives {_show(wanted)}: a chained policy must see what it was "
                    f"trained on (the same task.obs, task.image_size and suite)")
        self.policies = [build() for build in runs]
        self.frames_per_batch = int(cfg["frames_per_batch"])

    def act(self, td, explore: bool):
        # the stage the PSL env is in; past the last one (the episode is ending) the last policy
        stage = min(int(td["stage_index"]), len(self.policies) - 1)
        return self.policies[stage].act(td, explore=False)


def _show(inputs: dict) -> str:
    return ", ".join(f"{key} {list(shape)} {str(dtype).replace('torch.', '')}"
                     for key, (shape, dtype) in inputs.items()) or "none"


def incompatibility(observation_spec, action_spec) -> str | None:
    if "stage_index" not in set(observation_spec.keys()):
        return "it chains PSL stages: run it with task.method=psl"
    return None


def build(cfg, observation_spec, action_spec, workdir=None, pretrained=None):
    return Chain(cfg, observation_spec, pretrained or {})
