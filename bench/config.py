"""Checks of what a user asked for, before anything is written.

Bad input (an unknown task/algo/budget, a wrong type, an obs mode the task lacks, an algorithm that
cannot act in the task's spaces) ends with one line naming the valid choices and exit code 2. Every
combination of a sweep is composed and checked first, so a bad sweep starts no run at all.
"""
from __future__ import annotations

import gc
import itertools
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


def options(group: str) -> list[str]:
    root = CONF_DIR / group
    return sorted(str(p.relative_to(root).with_suffix("")) for p in root.rglob("*.yaml"))


def _as_int(value, what: str, minimum: int) -> int:
    if isinstance(value, bool) or not isinstance(value, int):
        raise ConfigError(f"{what} must be an integer >= {minimum}, got {value!r}")
    if value < minimum:
        raise ConfigError(f"{what} must be an integer >= {minimum}, got {value}")
    return value


_spec_cache: dict[str, tuple] = {}


def _task_specs(task_cfg):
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
        tasks.check(cfg.task)
        algo_module = algos.module(cfg.algo.name)
        if hasattr(algo_module, "check"):
            algo_module.check(cfg.algo)
        pretrained.check(cfg.algo)
        observation_spec, action_spec = _task_specs(cfg.task)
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
        base = [f"{k}={v[0]}" for k, v in axes.items()]
        try:
            first = compose("config", overrides=base, return_hydra_config=True)
        except (HydraException, OmegaConfBaseException) as error:
            message = str(error).splitlines()[0]
            for plugin, extra in (("submitit", "slurm"), ("ray", "ray")):
                if f"hydra/launcher/{plugin}" in message:
                    message += f" (install it with: pip install -e '.[{extra}]')"
            raise ConfigError(message) from None
        for key, value in (first.hydra.sweeper.get("params") or {}).items():
            if key not in axes:  # the experiment's own sweep, unless the command line overrides it
                axes[key] = _sweep_values(parser.parse_override(f"{key}={value}"))
        for combo in itertools.product(*axes.values()):
            cfg = compose("config", overrides=[f"{k}={v}" for k, v in zip(axes, combo)])
            validate(cfg)
