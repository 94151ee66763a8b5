"""One training run, start to finish: build, (resume,) collect, update, evaluate, record.

The runner knows nothing of simulators or learners beyond the two seams: `tasks.make` gives a
TorchRL env, `algos.build` an `Algorithm` (act / update / state_dict).
"""
from __future__ import annotations

import logging
import math
import random
import signal
import threading
import time
import traceback
from dataclasses import asdict, dataclass
from functools import partial
from pathlib import Path

import numpy as np
import torch
from omegaconf import DictConfig, OmegaConf
from torchrl.envs import SerialEnv
from tqdm import tqdm

import algos
import tasks
from bench.loggers import MetricLogger
from bench.record import TRAJECTORIES, RunRecord, atomic_write, rows_to_csv

logging.getLogger("torchrl").setLevel(logging.WARNING)  # its per-buffer INFO lines drown the bar
EVAL_SEED_OFFSET = 1_000_003  # evaluation episodes never share the training env's random stream
TRACE_EVERY = 5               # steps between two kept positions of a final-evaluation trajectory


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


def seed_everything(seed: int) -> None:
    random.seed(seed)
    np.random.seed(seed)
    torch.manual_seed(seed)


def rng_states() -> dict:
    return {"python": random.getstate(), "numpy": np.random.get_state(), "torch": torch.get_rng_state()}


def restore_rng_states(states: dict) -> None:
    random.setstate(states["python"])
    np.random.set_state(states["numpy"])
    torch.set_rng_state(states["torch"])


def evaluate(env, algo, n_episodes: int, max_steps: int, metric_keys, seed: int,
             traces: list | None = None) -> dict:
    """Mean over `n_episodes` deterministic-policy episodes; task metrics are read at each
    episode's last step. Re-seeding first makes every evaluation see the same episodes. Tasks
    whose evaluation cycles through named cases (`env.case_names`, e.g. the thesis's test goals)
    also get each metric per case, as `<metric>@<case>`. Tasks with a per-step `trace` (positions,
    named by `env.trace_columns`) append one row per step to `traces` when it is given."""
    env.set_seed(seed)
    names = getattr(env, "case_names", None) or []
    episodes = []
    for _ in range(n_episodes):
        with torch.no_grad():
            trajectory = env.rollout(max_steps, policy=lambda td: algo.act(td, explore=False),
                                     break_when_any_done=True)
        last = trajectory[-1]["next"]
        episode = {"return_mean": float(trajectory["next", "reward"].sum()),
                   "ep_len_mean": trajectory.shape[0],
                   # Tasks without a success notion (DMC) report NaN, never a made-up 0.
                   "success_rate": float(last["success"].any()) if "success" in last.keys() else float("nan"),
                   **{key: float(last[key].float().mean()) for key in metric_keys}}
        episode["case"] = int(last["case"]) if "case" in last.keys() else 0
        if traces is not None and "trace" in last.keys():
            path = trajectory["next", "trace"].tolist()
            for step, values in enumerate(path, start=1):
                if step % TRACE_EVERY and step != len(path):
                    continue   # every TRACE_EVERY-th step (and the last), in millimetres: plots, not replays
                traces.append({"episode": len(episodes), "case": names[episode["case"]] if names else "",
                               "step": step, **{k: round(v, 3) for k, v in zip(env.trace_columns, values)}})
        episodes.append(episode)
    keys = ["return_mean", "success_rate", "ep_len_mean", *metric_keys]
    mean = {key: float(np.mean([e[key] for e in episodes])) for key in keys}
    row = {"return_mean": mean.pop("return_mean"),
           "return_std": float(np.std([e["return_mean"] for e in episodes])),
           "success_rate": mean.pop("success_rate"), "ep_len_mean": mean.pop("ep_len_mean"),
           "n_episodes": n_episodes, **mean}
    for index, name in enumerate(names if len(names) > 1 else []):
        of_case = [e for e in episodes if e["case"] == index]
        for key in keys if of_case else []:
            row[f"{key}@{name}"] = float(np.mean([e[key] for e in of_case]))
    return row


class _StopFlag:
    """SIGTERM / SIGINT ask the loop to stop at the next batch boundary, where state is whole."""

    def __init__(self):
        self.requested = False

    def __enter__(self):
        # Signal handlers can only be set from the main thread (a threaded launcher runs jobs
        # elsewhere; there the default handlers stay, and the last checkpoint is the resume point).
        self._previous = {}
        if threading.current_thread() is threading.main_thread():
            self._previous = {sig: signal.signal(sig, self._handle)
                              for sig in (signal.SIGTERM, signal.SIGINT)}
        return self

    def _handle(self, signum, frame):
        self.requested = True

    def __exit__(self, *exc):
        for sig, handler in self._previous.items():
            signal.signal(sig, handler)


def _count_episodes(c: Counters, transition, num_envs: int, logger, env_steps: int) -> None:
    """Per-env running return and length; an ended episode is logged and counted."""
    rewards = transition["next", "reward"].reshape(num_envs, -1).sum(-1).tolist()
    dones = transition["next", "done"].reshape(num_envs, -1).any(-1).tolist()
    if num_envs == 1:
        c.episode_return += rewards[0]
        c.episode_length += 1
        if dones[0]:
            logger.log("train", {"episode_return": c.episode_return,
                                 "episode_length": c.episode_length}, env_steps)
            c.episodes += 1
            c.episode_return, c.episode_length = 0.0, 0
        return
    for i, (reward, done) in enumerate(zip(rewards, dones)):
        c.episode_return[i] += reward
        c.episode_length[i] += 1
        if done:
            logger.log("train", {"episode_return": c.episode_return[i],
                                 "episode_length": c.episode_length[i]}, env_steps)
            c.episodes += 1
            c.episode_return[i], c.episode_length[i] = 0.0, 0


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
    try:
        return _train(cfg, record, counters, identity)
    except Exception as error:  # noqa: BLE001 - a failed run is recorded, the sweep goes on
        status = "diverged" if isinstance(error, Diverged) else "failed"
        record.flush_tables()
        summary = dict(status=status, **identity, error=f"{type(error).__name__}: {error}",
                       traceback=traceback.format_exc(), env_steps=counters.env_steps,
                       wall_s=counters.wall_s, final_metrics={})
        record.write_summary(**summary)
        return summary


def make_training_env(task_cfg, seed: int, num_envs: int):
    """One env, or `num_envs` copies stepped as a batch (TorchRL SerialEnv, seeds seed..seed+n-1)
    for vectorised collection; the evaluation env is always a single one."""
    if num_envs == 1:
        return tasks.make(task_cfg, seed=seed)
    return SerialEnv(num_envs, [partial(tasks.make, task_cfg, seed=seed + i) for i in range(num_envs)])


def _train(cfg, record: RunRecord, c: Counters, identity: dict) -> dict:
    torch.set_num_threads(int(cfg.threads))
    seed_everything(int(cfg.seed))
    budget, task_cfg, num_envs = cfg.budget, cfg.task, int(cfg.num_envs)
    env = make_training_env(task_cfg, int(cfg.seed), num_envs)
    if num_envs > 1:
        c.episode_return, c.episode_length = [0.0] * num_envs, [0] * num_envs
    eval_env = tasks.make(task_cfg, seed=int(cfg.seed) + EVAL_SEED_OFFSET, evaluation=True)
    algo = algos.build(cfg.algo, eval_env.observation_spec, eval_env.action_spec, workdir=record.dir)
    logger = MetricLogger(cfg.logger, record.dir, identity)
    metric_keys = list(task_cfg.metrics)
    if task_cfg.get("method") == "psl":
        metric_keys += list(task_cfg.psl.metrics)
    action_repeat = int(task_cfg.get("action_repeat", 1))
    run_eval = partial(evaluate, eval_env, algo, int(budget.eval_episodes),
                       int(task_cfg.get("eval_max_episode_steps", task_cfg.max_episode_steps)), metric_keys,
                       int(cfg.seed) + EVAL_SEED_OFFSET)

    def log_eval():
        final = c.env_steps >= int(budget.total_steps)
        traces = [] if final else None   # the final policy's paths, for trajectory plots
        row = {"frames": c.env_steps * action_repeat, "env_steps": c.env_steps, "updates": c.updates,
               "episodes": c.episodes, "wall_s": round(c.wall_s, 3), **run_eval(traces=traces)}
        if traces:
            atomic_write(record.dir / TRAJECTORIES, rows_to_csv(traces, leading=tuple(traces[0])))
        record.eval_rows.append(row)
        logger.log("eval", row, c.env_steps)
        c.next_eval += int(budget.eval_every)
        record.flush_tables()

    def checkpoint(carry):
        env_state = env.get_state() if hasattr(env, "get_state") else None
        record.save_checkpoint({"counters": asdict(c), "algo": algo.state_dict(), "env": env_state,
                                "carry": carry, "rng": rng_states()})

    state = record.load_checkpoint()
    if state is not None:  # resume exactly where the checkpoint left off
        record.restore_tables(state)
        c.__dict__.update(state["counters"])
        algo.load_state_dict(state["algo"])
        if state["env"] is not None:
            env.set_state(state["env"])
        td = state["carry"]
        restore_rng_states(state["rng"])
    else:
        td = env.reset()
        log_eval()  # the untrained policy is the first point of every curve
        checkpoint(td)

    total = int(budget.total_steps)
    started = time.perf_counter() - c.wall_s
    with _StopFlag() as stop, tqdm(total=total, initial=c.env_steps, unit="step", dynamic_ncols=True,
                                   disable=not cfg.progress, desc=identity["task"]) as bar:
        while algo.learns and c.env_steps < total and not stop.requested:
            frames = []
            steps = min(math.ceil(algo.frames_per_batch / num_envs),
                        math.ceil((total - c.env_steps) / num_envs))
            for _ in range(steps):
                td = algo.act(td, explore=True)
                transition, td = env.step_and_maybe_reset(td)
                frames.append(transition)
                _count_episodes(c, transition, num_envs, logger, c.env_steps)
            batch = torch.stack(frames, dim=-1)  # [num_envs,] time: time is the last batch dim
            metrics = algo.update(batch)
            if not all(math.isfinite(v) for v in metrics.values()):
                raise Diverged(f"non-finite training scalars at step {c.env_steps}: {metrics}")
            c.env_steps += len(frames) * num_envs
            c.updates = algo.updates
            c.wall_s = time.perf_counter() - started
            bar.update(len(frames) * num_envs)
            if c.env_steps >= c.next_train_log:
                row = {"env_steps": c.env_steps, "updates": c.updates, "episodes": c.episodes,
                       "fps": round(c.env_steps / max(c.wall_s, 1e-9), 1), **metrics}
                record.train_rows.append(row)
                logger.log("train", row, c.env_steps)
                c.next_train_log += int(budget.train_log_every)
            if c.env_steps >= c.next_eval or c.env_steps >= total:
                log_eval()
                checkpoint(td)
    c.wall_s = time.perf_counter() - started
    if stop.requested:
        checkpoint(td)
        status = "interrupted"
    else:
        status = "completed"
    final = record.eval_rows[-1] if record.eval_rows else {}
    summary = dict(status=status, **identity, final_metric=task_cfg.final_metric,
                   final_metrics={k: v for k, v in final.items() if k not in ("wall_s",)},
                   metric_goals=OmegaConf.to_container(task_cfg.metric_goals),
                   env_steps=c.env_steps, frames=c.env_steps * action_repeat, episodes=c.episodes,
                   updates=c.updates, wall_s=round(c.wall_s, 3))
    record.flush_tables()
    record.write_summary(**summary)
    logger.close()
    return summary
