"""Checks of what a user asked for, before anything is written.

Bad input (an unknown task/algo/budget, a wrong type, an obs mode the task lacks, an algorithm that
cannot act in the task's spaces) ends with one line naming the valid choices and exit code 2. Every
combination of a sweep is composed and checked first, so a bad sweep starts no run at all.
"""
from __future__ import annotations

import argparse
import errno
import gc
import itertools
import math
import os
import re
from pathlib import Path

from hydra import compose, initialize_config_dir
from hydra.core.override_parser.overrides_parser import OverridesParser
from hydra.errors import HydraException
from omegaconf import DictConfig, OmegaConf
from omegaconf.errors import OmegaConfBaseException

# algos and tasks (torch, torchrl, simulators) are imported where a config is validated, not here:
# post-processing (bench.reference, bench.leaderboard, ...) reads CONF_DIR without them.
CONF_DIR = Path(__file__).resolve().parent.parent / "conf"
GROUPS = ("task", "algo", "budget", "logger", "experiment")
POSITIVE_BUDGET_KEYS = ("total_steps", "eval_every", "eval_episodes", "train_log_every")


class ConfigError(ValueError):
    pass


def check_writable(path: Path, what: str, folder: bool = True) -> None:
    """`path` (a folder, or with folder=False a file, to be made or written over) can be
    created: its nearest existing ancestor is a folder this process can write in. Probed there,
    so that nothing is created before every input is checked."""
    ancestor = Path(path).absolute()
    if not folder and ancestor.is_file():   # a file written over: its folder takes the new one
        ancestor = ancestor.parent
    while not ancestor.exists() and ancestor != ancestor.parent:
        ancestor = ancestor.parent
    try:
        if not ancestor.is_dir():
            raise NotADirectoryError(errno.ENOTDIR, os.strerror(errno.ENOTDIR), str(ancestor))
        probe = ancestor / f".write_probe_{os.getpid()}"
        probe.write_bytes(b"")
        probe.unlink()
    except OSError as error:
        raise ConfigError(f"{what}={path} cannot be used: {error.strerror or error} (writing "
                          f"in {ancestor}); give a writable folder") from None


class ToolParser(argparse.ArgumentParser):
    """argparse for the suite's tools, with bad arguments reported as every bad input is: one
    line and exit 2 (argparse's own prints its whole usage before the error)."""

    def error(self, message: str):
        self.exit(2, f"error: {message}; see --help\n")

    def writable(self, path: Path, what: str, folder: bool = True) -> None:
        """An output argument that cannot be written: one line and exit 2, as bad arguments."""
        try:
            check_writable(path, what, folder)
        except ConfigError as error:
            self.exit(2, f"error: {error}\n")


def compose_config(*overrides: str) -> DictConfig:
    """The run config these overrides make, as `python -m bench.train` would compose it (for
    tools that build a task or an algorithm outside a run)."""
    with initialize_config_dir(str(CONF_DIR), version_base="1.3"):
        return compose("config", overrides=list(overrides))


def options(group: str) -> list[str]:
    root = CONF_DIR / group
    return sorted(str(p.relative_to(root).with_suffix("")) for p in root.rglob("*.yaml"))


def _as_int(value, what: str, minimum: int) -> int:
    if isinstance(value, bool) or not isinstance(value, int):
        raise ConfigError(f"{what} must be an integer >= {minimum}, got {value!r}")
    if value < minimum:
        raise ConfigError(f"{what} must be an integer >= {minimum}, got {value}")
    return value


# The settings of every algorithm (and of each level of a hierarchy), checked before a run starts:
# key -> (type, lowest, highest, what is valid). `lowest`/`highest` are (value, inclusive) or
# None; a type ending in "?" also takes null. One table, since the algorithms share names.
_POSITIVE = ("float", (0, False), None, "> 0")
_UNIT = ("float", (0, False), (1, True), "in (0, 1]")
_PROBABILITY = ("float", (0, True), (1, True), "in [0, 1]")
_COUNT = ("int", (1, True), None, ">= 1")
_NATURAL = ("int", (0, True), None, ">= 0")
_NON_NEGATIVE = ("float", (0, True), None, ">= 0")
_OPTIONAL_POSITIVE = ("float?", *_POSITIVE[1:])
_BOOL = ("bool", None, None, "true or false")
ALGO_RULES = {
    "lr": _POSITIVE, "q_lr": _OPTIONAL_POSITIVE, "alpha_lr": _OPTIONAL_POSITIVE,
    "adam_eps": _POSITIVE, "gamma": _UNIT, "tau": _UNIT, "critic_target_tau": _UNIT,
    "target_update": _POSITIVE, "alpha": _UNIT, "alpha_init": _POSITIVE,
    "eps_init": _PROBABILITY, "eps_min": _PROBABILITY, "eps_decay": _UNIT,
    "gae_lambda": _PROBABILITY, "clip_epsilon": _POSITIVE, "entropy_coeff": _NON_NEGATIVE,
    "value_coeff": _NON_NEGATIVE, "max_grad_norm": _POSITIVE,
    "grad_clip": _OPTIONAL_POSITIVE,
    "updates_per_step": _POSITIVE, "stddev_clip": _POSITIVE, "reward_scale": _POSITIVE,
    "reward_clip": _OPTIONAL_POSITIVE, "clip_value": _OPTIONAL_POSITIVE,
    "batch_size": _COUNT, "minibatch_size": _COUNT, "frames_per_batch": _COUNT,
    "buffer_size": _COUNT, "epochs": _COUNT, "nstep": _COUNT, "hidden_dim": _COUNT,
    "feature_dim": _COUNT, "update_every_steps": _COUNT, "policy_frequency": _COUNT,
    "n_low": _COUNT, "anneal_lr_steps": ("int?", *_COUNT[1:]),
    "learning_starts": _NATURAL, "learning_starts_batches": _NATURAL,
    "num_seed_frames": _NATURAL, "num_expl_steps": _NATURAL, "augment_pad": _NATURAL,
    "hidden": ("ints", (1, True), None, "a list of integers >= 1"),
    "double_dqn": _BOOL, "obs_norm": _BOOL, "reward_norm": _BOOL,
}
# The same for the run's own settings, every task's clock, and PSL's modules (top-level `psl`,
# `seq`); a key a config lacks is not checked.
RUN_RULES = {"progress": _BOOL}
TASK_RULES = {"action_repeat": _COUNT, "frame_stack": _COUNT, "horizon": _COUNT,
              "max_episode_steps": _COUNT, "eval_max_episode_steps": _COUNT}
PSL_RULES = {"stage_horizon": _COUNT, "control_steps": _COUNT, "rotation": _BOOL,
             "end_at_last_stage": _BOOL, "last_stage_until_success": _BOOL,
             "lift": _POSITIVE, "cage_margin": _POSITIVE, "cage_points": _COUNT,
             "place_radius": _POSITIVE, "place_height": _POSITIVE, "push_distance": _POSITIVE,
             "slide_distance": _POSITIVE, "turn_angle": _POSITIVE}
SEQ_RULES = {"max_checks": _COUNT, "camera_size": ("int", (16, True), None, ">= 16"),
             "margin": _NON_NEGATIVE, "approach_height": _NON_NEGATIVE,
             "place_height": _NON_NEGATIVE, "standoff": _NON_NEGATIVE, "waypoint_step": _POSITIVE,
             "steps_per_waypoint": _COUNT, "waypoint_tolerance": _POSITIVE}


def _check_value(where: str, value, rule) -> None:
    kind, lowest, highest, valid = rule
    if value is None and kind.endswith("?"):
        return
    if kind == "bool":
        if not isinstance(value, bool):
            raise ConfigError(f"{where} must be {valid}, got {value!r}")
        return
    if kind == "ints":
        if not OmegaConf.is_list(value) and not isinstance(value, list | tuple) or not value \
                or not all(isinstance(v, int) and not isinstance(v, bool) and v >= 1
                           for v in value):
            raise ConfigError(f"{where} must be {valid}, got {value!r}")
        return
    number_types = (int,) if kind.startswith("int") else (int, float)
    ok = isinstance(value, number_types) and not isinstance(value, bool) \
        and math.isfinite(value)   # NaN and inf are never valid settings
    if ok and lowest is not None:
        ok = value >= lowest[0] if lowest[1] else value > lowest[0]
    if ok and highest is not None:
        ok = value <= highest[0] if highest[1] else value < highest[0]
    if not ok:
        what = "an integer" if kind.startswith("int") else "a number"
        raise ConfigError(f"{where} must be {what} {valid}"
                          + (" (or null)" if kind.endswith("?") else "") + f", got {value!r}")


def check_settings(node, rules: dict, prefix: str) -> None:
    """Types and ranges of every known setting, here and in each level of a hierarchy (`high`,
    `low`)."""
    for key, rule in rules.items():
        if key in node:
            _check_value(f"{prefix}.{key}" if prefix else key, node[key], rule)
    for level in ("high", "low"):
        if OmegaConf.is_dict(node.get(level)):
            check_settings(node[level], rules, f"{prefix}.{level}")


_spec_cache: dict[str, tuple] = {}


def task_specs(task_cfg) -> tuple:
    """The task's observation and action specs, from an env built once per process for each task
    config (every run's check, and every job of a sweep, asks)."""
    import tasks
    key = OmegaConf.to_yaml(task_cfg)
    if key not in _spec_cache:
        env = tasks.make(task_cfg, seed=0)
        _spec_cache[key] = (env.observation_spec, env.action_spec)
        env.close()
        del env
        gc.collect()   # an env's simulator sits in reference cycles: free it now
    return _spec_cache[key]


def _vectorised(algo: str) -> bool:
    import algos
    return getattr(algos.module(algo), "VECTOR_ENVS", False)


def validate(cfg: DictConfig) -> None:
    """Raise ConfigError (one line) for anything the run could not be started with."""
    import algos
    import tasks
    from bench import pretrained
    try:
        _as_int(cfg.seed, "seed", 0)
        _as_int(cfg.threads, "threads", 1)
        num_envs = _as_int(cfg.num_envs, "num_envs", 1)
        for key in POSITIVE_BUDGET_KEYS:
            _as_int(cfg.budget[key], f"budget.{key}", 1)
        check_settings(cfg, RUN_RULES, "")
        check_settings(cfg.algo, ALGO_RULES, "algo")
        check_settings(cfg.task, TASK_RULES, "task")
        check_settings(cfg.get("psl", {}), PSL_RULES, "psl")
        check_settings(cfg.get("seq", {}), SEQ_RULES, "seq")
        if cfg.task.get("obs", "state") != "state" and "image_size" in cfg.task:
            _as_int(cfg.task.image_size, "task.image_size", 16)   # DrQ-v2's shift needs room
        tasks.check(cfg.task)
        algo_module = algos.module(cfg.algo.name)
        if hasattr(algo_module, "check"):
            algo_module.check(cfg.algo)
        pretrained.check(cfg.algo)
        observation_spec, action_spec = task_specs(cfg.task)
        reason = algos.module(cfg.algo.name).incompatibility(observation_spec, action_spec)
        if not reason:
            pretrained.check(cfg.algo, observation_spec, action_spec)
    except (tasks.TaskConfigError, algos.AlgoConfigError) as error:
        raise ConfigError(str(error)) from None
    except OmegaConfBaseException as error:
        raise ConfigError(str(error).splitlines()[0]) from None
    if num_envs > 1 and not _vectorised(cfg.algo.name):
        raise ConfigError(f"algo={cfg.algo.name} learns from one env; num_envs={num_envs} works "
                          f"with: {', '.join(a for a in sorted(algos.ALGOS) if _vectorised(a))}")
    if reason:
        raise ConfigError(f"algo={cfg.algo.name} cannot run "
                          f"task={cfg.task.family}/{cfg.task.name}: "
                          f"{reason}; valid algos for this task: "
                          + ", ".join(a for a in sorted(algos.ALGOS)
                                      if not algos.module(a).incompatibility(observation_spec,
                                                                             action_spec)))


def _sweep_values(override) -> list[str]:
    if override.is_sweep_override():
        return list(override.sweep_string_iterator())
    return [override.get_value_element_as_str()]


def validate_command_line(argv: list[str]) -> None:
    """Compose and validate every run the command line (and its experiment's sweep) would start."""
    if any(a.startswith("-") and a not in ("-m", "--multirun") for a in argv):
        return  # --help, --cfg, --info, ...: Hydra's own business
    parser = OverridesParser.create()
    try:
        overrides = parser.parse_overrides([a for a in argv if not a.startswith("-")])
    except HydraException as error:
        raise ConfigError(str(error).splitlines()[0]) from None
    axes: dict[str, list[str]] = {}
    for override in overrides:
        key = override.get_key_element()
        values = _sweep_values(override)
        if key in axes:   # Hydra would silently keep the last one
            raise ConfigError(f"{key} is given twice ({','.join(axes[key])} and "
                              f"{','.join(values)}); give it once")
        if key in GROUPS:
            for value in values:
                if value not in options(key) and not (key == "experiment" and value == "null"):
                    raise ConfigError(f"unknown {key} {value!r}; valid: {', '.join(options(key))}")
        axes[key] = values
    with initialize_config_dir(str(CONF_DIR), version_base="1.3"):
        # The experiment's own sweep (e.g. its tasks) first, unless the command line overrides
        # it: a key like task.method=psl only exists once the swept task is chosen. Only an
        # experiment sets a sweep (conf/experiment/); without one, nothing is composed for it
        # (a compose is ~0.25 s, and every run pays this check).
        if "experiment" in axes:
            groups = [f"{k}={v[0]}" for k, v in axes.items() if k in GROUPS]
            sweep = _compose_explained(groups).hydra.sweeper.get("params") or {}
            for key, value in sweep.items():
                if key not in axes:
                    axes[key] = _sweep_values(parser.parse_override(f"{key}={value}"))
        first = _compose_explained([f"{k}={v[0]}" for k, v in axes.items()])
        for number, combo in enumerate(itertools.product(*axes.values())):
            # the first run is the one composed above (its hydra node is not checked)
            validate(first if number == 0 else
                     compose("config", overrides=[f"{k}={v}" for k, v in zip(axes, combo)]))


def _compose_explained(overrides: list[str]) -> DictConfig:
    """compose(), with Hydra's error turned into one line that names what is valid."""
    try:
        return compose("config", overrides=overrides, return_hydra_config=True)
    except (HydraException, OmegaConfBaseException) as error:
        full = str(error)
        message = full.splitlines()[0]
        missing = re.search(r"Could not find '(.+)/([^/']+)'", message)
        options_of = re.search(r"Available options in '[^']+':\n((?:\t.*\n?)+)", full)
        if missing and options_of:   # an unknown option of a group, e.g. hydra/launcher=nope
            valid = [line.strip() for line in options_of.group(1).splitlines()]
            message = (f"unknown {missing.group(1)} '{missing.group(2)}'; "
                       f"valid: {', '.join(valid)}")
        top = re.match(r"Could not override '(\w+)'", message)
        if top:   # an unknown top-level key
            known = compose("config", overrides=[o for o in overrides
                                                 if not o.startswith(f"{top.group(1)}=")])
            message = (f"unknown key {top.group(1)}; valid keys here: {', '.join(sorted(known))} "
                       f"(add a new one with +{top.group(1)}=...)")
        unknown = re.match(r"Could not override '((\w+)\.[\w.]+)'", message)
        if unknown and unknown.group(2) in ("algo", "task", "budget"):
            key, group = unknown.groups()
            rest = [o for o in overrides if not o.startswith(f"{key}=")]
            known = compose("config", overrides=rest)[group]
            parent = OmegaConf.select(known, key.split(".", 1)[1].rpartition(".")[0]) \
                if "." in key.split(".", 1)[1] else known
            valid = sorted(parent) if OmegaConf.is_dict(parent) else []
            message = (f"unknown key {key}; valid keys here: {', '.join(valid)} "
                       f"(add a new one with +{key}=...)")
        for plugin, extra in (("submitit", "slurm"), ("ray", "ray")):
            if f"hydra/launcher/{plugin}" in message:
                message += f" (install it with: pip install -e '.[{extra}]')"
        raise ConfigError(message) from None
