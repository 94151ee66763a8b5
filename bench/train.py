"""python -m bench.train [overrides]: one run, or a sweep with -m. See conf/config.yaml."""
from __future__ import annotations

import fcntl
import math
import os
import signal
import sys
from pathlib import Path

import hydra
from hydra.core.global_hydra import GlobalHydra
from hydra.core.hydra_config import HydraConfig
from hydra.types import RunMode
from omegaconf import DictConfig, OmegaConf

from bench.config import CONF_DIR, ConfigError, check_writable, validate_command_line
from bench.runner import train
from tasks.render import RenderError


def variant_folder(override_dirname: str) -> str:
    """The `variant` resolver of conf/config.yaml's run folders: "algo.lr=0.0001,budget=smoke"
    -> "algo.lr=0.0001,budget=smoke/"; nothing for a plain run."""
    return f"{override_dirname}/" if override_dirname else ""


def setup() -> None:
    """What bench.train needs before Hydra composes its config. Hydra hands the registered
    resolvers on to launcher workers (joblib, submitit, ray) with its own state."""
    OmegaConf.register_new_resolver("variant", variant_folder, replace=True)


def summary_line(summary: dict, run_dir: Path) -> str:
    final = summary.get("final_metrics", {})
    name = summary.get("final_metric")
    shown = [f"{name}={final[name]:.3g}"] if name in final else []
    rate = final.get("success_rate")
    if rate is not None and not math.isnan(rate):  # NaN: the task has no success notion
        shown.append(f"success_rate={rate:.2f}")
    head = f"{summary['status']}: {summary['task']} {summary['algo']} seed={summary['seed']}"
    tail = (f"env_steps={summary.get('env_steps', 0)} wall={summary.get('wall_s', 0):.0f}s "
            f"-> {run_dir}")
    if summary["status"] in ("failed", "diverged"):
        return f"{head}: {summary['error']} ({tail})"
    return " ".join([head + ":", *shown, f"({tail})"])


def config_changes(old: DictConfig, new: DictConfig, prefix: str = "") -> list[str]:
    """Dotted keys whose values differ between two resolved configs."""
    keys = set(old) | set(new)
    changed = []
    for key in sorted(keys):
        a, b = old.get(key), new.get(key)
        if isinstance(a, DictConfig) and isinstance(b, DictConfig):
            changed += config_changes(a, b, f"{prefix}{key}.")
        elif a != b:
            changed.append(f"{prefix}{key}")
    return changed


_ABSENT = object()


def added_at_default(old: DictConfig, new: DictConfig, keys: list[str]) -> list[str]:
    """Of the changed `keys`, those the saved run's config lacks and this run has at the value
    the config files give them under this run's other overrides (its experiment's left out): an
    option added to the code after the run started, at its default, which by this project's rule
    keeps the behaviour from before the option existed. Set on the command line or by the
    experiment, such a key stays a change."""
    absent = [key for key in keys if OmegaConf.select(old, key, default=_ABSENT) is _ABSENT]
    if not absent or not GlobalHydra.instance().is_initialized():
        return []
    choices = HydraConfig.get().runtime.choices
    groups = {group: choices[group] for group in ("task", "algo", "budget", "logger")
              if choices.get(group)}

    def names(override: str, key: str) -> bool:   # the override sets key, a parent or a child
        name = override.lstrip("+~").partition("=")[0]
        return name == key or name.startswith(key + ".") or key.startswith(name + ".")
    others = [override for override in HydraConfig.get().overrides.task
              if override.lstrip("+~").partition("=")[0] not in (*groups, "experiment")
              and not any(names(override, key) for key in absent)]
    defaults = hydra.compose(config_name="config", overrides=[
        *(f"{group}={choice}" for group, choice in groups.items()), *others])

    def value(cfg, key):
        found = OmegaConf.select(cfg, key, throw_on_resolution_failure=False)
        return OmegaConf.to_container(found, resolve=True) if OmegaConf.is_config(found) else found
    return [key for key in absent if value(defaults, key) == value(new, key)]


# Settings of the machine (threads, progress) or of how results are reported and scheduled
# (table, table_files, sweeps), not of the run: a run may resume with others.
RESOURCE_KEYS = ("progress", "threads", "table", "table_files", "sweeps")


def hold_run_folder(run_dir: Path):
    """An OS lock on the run folder for the run's life: a second process started on the same
    folder is refused. The kernel drops the lock when its holder dies, so a killed run's folder
    resumes. Returns the open lock file (keep it), or None when another live process holds it."""
    run_dir.mkdir(parents=True, exist_ok=True)
    lock = open(run_dir / ".lock", "a+")  # noqa: SIM115 - held open until the process ends
    try:
        fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        lock.close()
        return None
    lock.truncate(0)
    lock.write(str(os.getpid()))
    lock.flush()
    return lock


@hydra.main(version_base="1.3", config_path=str(CONF_DIR), config_name="config")
def main(cfg: DictConfig) -> None:
    run_dir = Path(HydraConfig.get().runtime.output_dir)
    multirun = HydraConfig.get().mode == RunMode.MULTIRUN
    lock = hold_run_folder(run_dir)
    if lock is None:
        holder = (run_dir / ".lock").read_text().strip() or "?"
        print(f"error: {run_dir} is in use by another run (pid {holder}); wait for it to end "
              "or give another folder", file=sys.stderr)
        if multirun:
            return   # the sweep goes on with its other jobs
        sys.exit(2)
    saved = run_dir / "config.yaml"
    if saved.exists():  # resuming: the folder must hold this very run, not another config's
        old = OmegaConf.load(saved)
        new = OmegaConf.create(OmegaConf.to_container(cfg, resolve=True))
        changed = [k for k in config_changes(old, new) if k.split(".")[0] not in RESOURCE_KEYS]
        added = added_at_default(old, new, changed)
        changed = [key for key in changed if key not in added]
        if added and not changed:
            print(f"note: {run_dir} was started before {', '.join(added)} existed; resuming "
                  "at their defaults", file=sys.stderr)
        if changed:
            print(f"error: {run_dir} holds a run with a different config ({', '.join(changed)}); "
                  "pick another name=... or remove that folder", file=sys.stderr)
            sys.exit(2)
    summary = train(cfg, run_dir, variant=HydraConfig.get().job.override_dirname)
    lock.close()
    print(summary_line(summary, run_dir), flush=True)
    if summary["status"] in ("failed", "diverged") and not multirun:
        sys.exit(1)  # a sweep goes on past a failed run; a single run reports it in its exit code
    if summary["status"] == "interrupted" and not multirun:
        # checkpointed and resumable, but not done: a scheduler must not read it as success
        sys.exit(128 + signal.Signals[summary.get("signal") or "SIGTERM"].value)


def check_output_folders(argv: list[str]) -> None:
    """The run or sweep folder named on the command line must be creatable and writable before
    Hydra starts (it would raise from deep inside its launcher)."""
    for arg in argv:
        key, _, value = arg.partition("=")
        if key in ("hydra.run.dir", "hydra.sweep.dir") and value:
            check_writable(Path(value), key)


def cli() -> None:
    setup()
    try:
        validate_command_line(sys.argv[1:])
        check_output_folders(sys.argv[1:])
    except ConfigError as error:
        print(f"error: {error}", file=sys.stderr)
        sys.exit(2)
    except RenderError as error:   # building the task to check it: this machine's GL, not input
        print(f"error: {error}", file=sys.stderr)
        sys.exit(1)
    main()


if __name__ == "__main__":
    cli()
