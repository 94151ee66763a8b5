"""One training run, start to finish: build, (resume,) collect, update, evaluate, record.

The runner knows nothing of simulators or learners beyond the two seams: `tasks.make` gives a
TorchRL env and `tasks.info` its `TaskInfo` (tasks/base.py), `algos.build` an `Algorithm`
(algos/__init__.py).
"""
from __future__ import annotations

import logging
import math
import random
import signal
import sys
import threading
import time
import traceback
from dataclasses import asdict, dataclass
from functools import partial
from pathlib import Path

import numpy as np
import torch
from omegaconf import DictConfig, OmegaConf
from tqdm import tqdm

import algos
import tasks
from bench import pretrained
from bench.loggers import MetricLogger
from bench.record import TRAJECTORIES, RunRecord, atomic_write, rows_to_csv

EVAL_SEED_OFFSET = 1_000_003  # evaluation episodes never share the training env's random stream


class Diverged(RuntimeError):
    """A learner produced a non-finite loss or value."""


@dataclass
class Counters:
    env_steps: int = 0
    updates: int = 0
    episodes: int = 0
    wall_s: float = 0.0
    next_eval: int = 0
    next_train_log: int = 0
    episode_return: float | list = 0.0   # per env when num_envs > 1
    episode_length: int | list = 0
    ended_return: float = 0.0            # summed returns of the episodes ended since the last
    ended_episodes: int = 0              # train.csv row: its `episode_return` is their mean


def seed_everything(seed: int) -> None:
    random.seed(seed)
    np.random.seed(seed)
    torch.manual_seed(seed)


def rng_states() -> dict:
    return {"python": random.getstate(), "numpy": np.random.get_state(),
            "torch": torch.get_rng_state()}


def restore_rng_states(states: dict) -> None:
    random.setstate(states["python"])
    np.random.set_state(states["numpy"])
    torch.set_rng_state(states["torch"])


def evaluate(env, info, algo, n_episodes: int, seed: int, traces: list | None = None) -> dict:
    """Mean over `n_episodes` deterministic-policy episodes; the task's metrics (`info.metrics`)
    are read at each episode's last step. Re-seeding first makes every evaluation see the same
    episodes. Metrics named in `info.arrival_metrics` average over the episodes that arrived only
    (`info.arrived_if` is 1; NaN when none did). Tasks whose evaluation cycles through named
    cases (`info.cases`, e.g. the thesis's test goals) also get each metric per case, as
    `<metric>@<case>`. Tasks with a per-step `trace` (`info.trace_columns`) append one row per
    kept step to `traces` if given."""
    env.set_seed(seed)
    names, metric_keys = info.cases, info.metrics
    episodes = []
    for _ in range(n_episodes):
        with torch.no_grad():
            trajectory = env.rollout(info.eval_max_steps,
                                     policy=lambda td: algo.act(td, explore=False),
                                     break_when_any_done=True)
        last = trajectory[-1]["next"]
        episode = {"return_mean": float(trajectory["next", "reward"].sum()),
                   "ep_len_mean": trajectory.shape[0],
                   # Tasks without a success notion (DMC) report NaN, never a made-up 0.
                   "success_rate": (float(last["success"].any()) if info.has_success
                                    else float("nan")),
                   **{key: float(last[key].float().mean()) for key in metric_keys},
                   "case": int(last["case"]) if names else 0}
        if traces is not None and info.trace_columns:
            path = trajectory["next", "trace"].tolist()
            for step, values in enumerate(path, start=1):
                if step % info.trace_step and step != len(path):
                    continue   # every trace_step-th step (and the last): plots, not replays
                traces.append({"episode": len(episodes),
                               "case": names[episode["case"]] if names else "",
                               "step": step,
                               **{k: round(v, 3) for k, v in zip(info.trace_columns, values)}})
        episodes.append(episode)
    keys = ["return_mean", "success_rate", "ep_len_mean", *metric_keys]

    def average(of_episodes, key):
        if key in info.arrival_metrics:  # over the episodes that arrived; none arrived: no value
            of_episodes = [e for e in of_episodes if e[info.arrived_if] == 1.0]
        return float(np.mean([e[key] for e in of_episodes])) if of_episodes else float("nan")

    mean = {key: average(episodes, key) for key in keys}
    row = {"return_mean": mean.pop("return_mean"),
           "return_std": float(np.std([e["return_mean"] for e in episodes])),
           "success_rate": mean.pop("success_rate"), "ep_len_mean": mean.pop("ep_len_mean"),
           "n_episodes": n_episodes, **mean}
    for index, name in enumerate(names if len(names) > 1 else []):
        of_case = [e for e in episodes if e["case"] == index]
        for key in keys if of_case else []:
            row[f"{key}@{name}"] = average(of_case, key)
    return row


class _StopFlag:
    """SIGTERM / SIGINT ask the loop to stop at the next batch boundary, where state is whole."""

    def __init__(self):
        self.requested, self.signal = False, None

    def __enter__(self):
        # Signal handlers can only be set from the main thread (a threaded launcher runs jobs
        # elsewhere; there the default handlers stay, and the last checkpoint is the resume point).
        self._previous = {}
        if threading.current_thread() is threading.main_thread():
            self._previous = {sig: signal.signal(sig, self._handle)
                              for sig in (signal.SIGTERM, signal.SIGINT)}
        return self

    def _handle(self, signum, frame):
        self.requested, self.signal = True, signal.Signals(signum).name

    def __exit__(self, *exc):
        for sig, handler in self._previous.items():
            signal.signal(sig, handler)


def _count_episodes(counters: Counters, transition, num_envs: int, logger, env_steps: int) -> None:
    """Per-env running return and length; an ended episode is logged and counted."""
    rewards = transition["next", "reward"].reshape(num_envs, -1).sum(-1).tolist()
    dones = transition["next", "done"].reshape(num_envs, -1).any(-1).tolist()

    def ended(episode_return: float, episode_length: int) -> None:
        logger.log("train", {"episode_return": episode_return,
                             "episode_length": episode_length}, env_steps)
        counters.episodes += 1
        counters.ended_return += episode_return
        counters.ended_episodes += 1

    if num_envs == 1:
        counters.episode_return += rewards[0]
        counters.episode_length += 1
        if dones[0]:
            ended(counters.episode_return, counters.episode_length)
            counters.episode_return, counters.episode_length = 0.0, 0
        return
    for i, (reward, done) in enumerate(zip(rewards, dones)):
        counters.episode_return[i] += reward
        counters.episode_length[i] += 1
        if done:
            ended(counters.episode_return[i], counters.episode_length[i])
            counters.episode_return[i], counters.episode_length[i] = 0.0, 0


def train(cfg: DictConfig, run_dir: Path, variant: str = "") -> dict:
    """Run (or resume) one job into `run_dir`; returns its summary. Never raises for a failed run:
    the failure is recorded in summary.json with its error."""
    record = RunRecord(run_dir)
    previous = record.summary
    if previous and previous.get("status") == "completed":
        return previous
    identity = {"task": f"{cfg.task.family}/{cfg.task.name}", "algo": cfg.algo.name,
                "seed": int(cfg.seed), "budget": cfg.budget.name, "experiment": cfg.name,
                "variant": variant}
    record.write_config(OmegaConf.to_yaml(cfg, resolve=True))
    counters = Counters()
    # The envs a run builds, closed when it ends however it ends: a pixel env's renderers are
    # freed only by close() (tasks.render keeps them for exit otherwise), and a sweep under the
    # basic launcher runs job after job in one process (PSL scenes: ~0.7 GB a run, kept).
    opened = []
    try:
        return _train(cfg, record, counters, identity, opened)
    except Exception as error:  # noqa: BLE001 - a failed run is recorded, the sweep goes on
        status = "diverged" if isinstance(error, Diverged) else "failed"
        record.flush_tables()
        summary = dict(status=status, **identity, error=f"{type(error).__name__}: {error}",
                       traceback=traceback.format_exc(), env_steps=counters.env_steps,
                       wall_s=counters.wall_s, final_metrics={})
        record.write_summary(**summary)
        return summary
    finally:
        for env in opened:
            try:
                env.close()
            except Exception as error:  # noqa: BLE001 - the run's record is written already
                print(f"warning: closing the env failed ({error})", file=sys.stderr)


def _train(cfg, record: RunRecord, counters: Counters, identity: dict, opened: list) -> dict:
    torch.set_num_threads(int(cfg.threads))
    algos.retain_freed_memory()
    logging.getLogger("torchrl").setLevel(logging.WARNING)  # per-buffer INFO lines drown the bar
    seed_everything(int(cfg.seed))
    budget, num_envs, seed = cfg.budget, int(cfg.num_envs), int(cfg.seed)
    info = tasks.info(cfg.task)
    env = tasks.make(cfg.task, seed=seed, num_envs=num_envs)
    opened.append(env)
    if num_envs > 1:
        counters.episode_return, counters.episode_length = [0.0] * num_envs, [0] * num_envs
    eval_env = tasks.make(cfg.task, seed=seed + EVAL_SEED_OFFSET, evaluation=True)
    opened.append(eval_env)
    algo = algos.build(cfg.algo, eval_env.observation_spec, eval_env.action_spec,
                       workdir=record.dir, pretrained=pretrained.load(cfg.algo))
    logger = MetricLogger(cfg.logger, record.dir, identity)
    run_eval = partial(evaluate, eval_env, info, algo, int(budget.eval_episodes),
                       seed + EVAL_SEED_OFFSET)
    total = int(budget.total_steps)

    def log_eval():
        final = counters.env_steps >= total
        # the final policy's paths, for trajectory plots; every evaluation's first one where the
        # task asks (the UR10 thesis's Fig. 4-12: the tip's path as training goes on)
        traces = [] if final or info.trace_every_eval else None
        row = {"frames": counters.env_steps * info.action_repeat, "env_steps": counters.env_steps,
               "updates": counters.updates, "episodes": counters.episodes,
               "wall_s": round(counters.wall_s, 3), **run_eval(traces=traces)}
        if traces and info.trace_every_eval:
            record.trace_rows += [{"env_steps": counters.env_steps,
                                   "train_episodes": counters.episodes, **t}
                                  for t in traces if final or t["episode"] == 0]
        elif traces:
            record.trace_rows = traces
        if traces:
            atomic_write(record.dir / TRAJECTORIES,
                         rows_to_csv(record.trace_rows, leading=tuple(record.trace_rows[0])))
        record.eval_rows.append(row)
        logger.log("eval", row, counters.env_steps)
        counters.next_eval += int(budget.eval_every)
        record.flush_tables()

    def checkpoint(carry):
        record.save_checkpoint({"counters": asdict(counters), "algo": algo.state_dict(),
                                "env": env.get_state(), "carry": carry, "rng": rng_states()})

    state = record.load_checkpoint()
    if state is not None:  # resume exactly where the checkpoint left off
        record.restore_tables(state)
        counters.__dict__.update(state["counters"])
        algo.load_state_dict(state["algo"])
        env.set_state(state["env"])
        td = state["carry"]
        restore_rng_states(state["rng"])
    else:
        td = env.reset()
        log_eval()  # the untrained policy is the first point of every curve
        checkpoint(td)

    started = time.perf_counter() - counters.wall_s
    with _StopFlag() as stop, tqdm(total=total, initial=counters.env_steps, unit="step",
                                   dynamic_ncols=True, disable=not cfg.progress,
                                   desc=identity["task"]) as bar:
        while algo.learns and counters.env_steps < total and not stop.requested:
            # `frames_per_batch` transitions between two updates, over all envs of a batch.
            transitions = []
            steps = min(math.ceil(algo.frames_per_batch / num_envs),
                        math.ceil((total - counters.env_steps) / num_envs))
            for _ in range(steps):
                td = algo.act(td, explore=True)
                transition, td = env.step_and_maybe_reset(td)
                transitions.append(transition)
                _count_episodes(counters, transition, num_envs, logger, counters.env_steps)
            # [num_envs,] time: time is the last batch dim (one transition: no stack to pay for)
            batch = (transitions[0].unsqueeze(-1) if len(transitions) == 1
                     else torch.stack(transitions, dim=-1))
            metrics = algo.update(batch)
            if not all(math.isfinite(v) for v in metrics.values()):
                raise Diverged(f"non-finite training scalars at step {counters.env_steps}: "
                               f"{metrics}")
            counters.env_steps += len(transitions) * num_envs
            counters.updates = algo.updates
            counters.wall_s = time.perf_counter() - started
            bar.update(len(transitions) * num_envs)
            if counters.env_steps >= counters.next_train_log:
                # the training return a paper's "average return" is (its protocol, not ours)
                episode_return = (counters.ended_return / counters.ended_episodes
                                  if counters.ended_episodes else float("nan"))
                counters.ended_return, counters.ended_episodes = 0.0, 0
                row = {"env_steps": counters.env_steps, "updates": counters.updates,
                       "episodes": counters.episodes, "episode_return": episode_return,
                       "fps": round(counters.env_steps / max(counters.wall_s, 1e-9), 1), **metrics}
                record.train_rows.append(row)
                logger.log("train", row, counters.env_steps)
                counters.next_train_log += int(budget.train_log_every)
            if counters.env_steps >= counters.next_eval or counters.env_steps >= total:
                log_eval()
                checkpoint(td)
    counters.wall_s = time.perf_counter() - started
    interrupted_by = {}
    if stop.requested:
        checkpoint(td)
        status, interrupted_by = "interrupted", {"signal": stop.signal}
    else:
        status = "completed"
    final = record.eval_rows[-1] if record.eval_rows else {}
    summary = dict(status=status, **identity, final_metric=info.final_metric,
                   final_metrics={k: v for k, v in final.items() if k not in ("wall_s",)},
                   metric_goals=dict(info.metric_goals),
                   arrival_metrics=list(info.arrival_metrics), arrived_if=info.arrived_if,
                   env_steps=counters.env_steps,
                   frames=counters.env_steps * info.action_repeat, episodes=counters.episodes,
                   updates=counters.updates, wall_s=round(counters.wall_s, 3), **interrupted_by,
                   **({"resolved": dict(algo.resolved)} if algo.resolved else {}))
    record.flush_tables()
    record.write_summary(**summary)
    logger.close()
    return summary
