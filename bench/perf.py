"""python -m bench.perf [--quick] [--out DIR] -> DIR/perf.csv and DIR/perf.md

Each figure is a ratio of two rates measured side by side in this one process, interleaved in
rounds so that a busy machine slows both sides alike:
  P1 adapter overhead: raw simulator API steps/s vs our TorchRL env steps/s, per task family.
  P2 render: frames/s under render=default vs render=fast, 84x84: every camera of five DMC tasks;
     the wrist and the policy's fixed camera of one task per manipulation suite.
  P3 learner: SAC and PPO training frames/s on HalfCheetah, DQN's on ur10/reach, ours
     vs Stable-Baselines3 (same env, nets, batch, update ratio; SB3 from the `bench` extra), and
     DrQ-v2 updates/s: ours vs the official update (fp32, grid_sample shift, float normalisation).
  P4 memory: peak resident set of a process whose DrQ-v2 agent holds PSL's 750k-transition pixel
     replay (written, then sampled by updates), against a 4 GiB limit: an absolute, not a race.
Ours is measured only through the seams: `tasks.make` and the env contract, `algos.build` and
`Algorithm.act` / `update`. The other side of each ratio (simulators, SB3, the official DrQ-v2
update, P2's bare scenes) is bench/baselines.py, imported only when a check runs.
`--quick` is a short version (< 2 min) for smoke tests; its figures are noisy.
"""
from __future__ import annotations

import os
import platform
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

import pandas as pd
import torch

from bench.config import ToolParser, compose_config
from bench.record import atomic_write
from bench.reference import PROJECT_ROOT

RENDER_TASKS = ("cartpole_swingup", "walker_walk", "cheetah_run", "reacher_easy", "finger_spin")
TARGETS = {"P1": 0.9, "P2": 30.0, "P3": 3.0}
DRQV2_TARGET = 1.5   # ours vs the official update on the same batch
PPO_TARGET = 2.0
# One task per manipulation suite for P1 and P2; their P2 target is the manipulation issue's
# (wrist camera >= 10x default frames/s under render=fast).
MANIPULATION_TASKS = {"robosuite": "robosuite/lift", "metaworld": "metaworld/assembly",
                      "kitchen": "kitchen/microwave", "obstructed": "obstructed/lift"}
MANIPULATION_P2_TARGET = 10.0


@dataclass
class Row:
    check: str
    family: str
    task: str
    item: str
    baseline: str
    baseline_rate: float
    ours: str
    ours_rate: float
    unit: str
    target: float | None = None   # None: the check's own (TARGETS)
    at_most: bool = False         # met when the ratio is <= target (a limit), not >=

    @property
    def ratio(self) -> float:
        return self.ours_rate / self.baseline_rate


def side_by_side(baseline, ours, work: int, rounds: int) -> tuple[float, float]:
    """Rates (work units per second) of two callables, each timed over `rounds` interleaved
    calls of `work` units; the best round of each, as timeit does, discounts other load."""
    best = [float("inf"), float("inf")]
    for _ in range(rounds):
        for i, fn in enumerate((baseline, ours)):
            start = time.perf_counter()
            fn()
            best[i] = min(best[i], time.perf_counter() - start)
    return work / best[0], work / best[1]


# --- P1: adapter overhead ------------------------------------------------------------------
def _task(task: str, *overrides) -> dict:
    import tasks
    return tasks.plain(compose_config(f"task={task}", *overrides).task)


def _ours(env, n: int):
    """n random-action steps through our TorchRL env, resetting where an episode ends. The
    actions are drawn before the clock starts, as the baselines' are: `env.action_spec.rand()`
    takes ~40 us a draw (a third of HalfCheetah's whole gymnasium step), and a training loop's
    actions come from its policy."""
    actions = [env.action_spec.rand() for _ in range(n)]
    state = {"td": env.reset()}

    def run():
        td = state["td"]
        for action in actions:
            td["action"] = action
            _, td = env.step_and_maybe_reset(td)
        state["td"] = td
    return run


P1_FAMILIES = ("ur10", "dmc", "gym", "kelo", *MANIPULATION_TASKS)
KELO_TASKS = ("navigation", "manipulation", "whole_body")


def p1_rows(steps: int, rounds: int, families=P1_FAMILIES) -> list[Row]:
    from bench import baselines
    rows = []
    if "ur10" in families:   # each step sets the joints and runs the forward pass with contacts
        cfg = _task("ur10/reach_continuous")
        rows.append(adapter_row("ur10", cfg, "state", "mujoco mj_forward",
                                baselines.ur10_poses(cfg, steps), steps, rounds))
    if "dmc" in families:    # from state, and from pixels: one 84x84 frame per agent step
        for obs, n in (("state", steps), ("fixed", steps // 4)):
            cfg = _task("dmc/cartpole_swingup", f"task.obs={obs}")
            rows.append(adapter_row("dmc", cfg, obs, "dm_control env.step",
                                    baselines.dmc_steps(cfg, n), n, rounds))
    if "gym" in families:
        cfg = _task("gym/half_cheetah")
        rows.append(adapter_row("gym", cfg, "state", "gymnasium env.step",
                                baselines.gym_steps(cfg, steps), steps, rounds))
    if "kelo" in families:   # ours adds observations, rewards and metrics to the physics
        for task in KELO_TASKS:
            cfg = _task(f"kelo/{task}")
            rows.append(adapter_row("kelo", cfg, "state", "mujoco mj_step x10",
                                    baselines.kelo_steps(cfg, steps), steps, rounds))
    for family in (f for f in MANIPULATION_TASKS if f in families):
        # the suite's own step on a second instance of the task, from state
        n, cfg = max(steps // 10, 20), _task(MANIPULATION_TASKS[family])
        name, raw = baselines.manipulation_steps(family, cfg, n)
        rows.append(adapter_row(family, cfg, "state", name, raw, n, rounds))
    return rows


def adapter_row(family, cfg: dict, item, baseline_name, baseline, work, rounds) -> Row:
    """The baseline's loop against ours: `work` random-action steps of the task's env."""
    import tasks
    ours = _ours(tasks.make(cfg, seed=0), work)
    baseline_rate, ours_rate = side_by_side(baseline, ours, work, rounds)
    return Row("P1", family, f"{cfg['family']}/{cfg['name']}", item, baseline_name,
               baseline_rate, "reprobench TorchRL env", ours_rate, "steps/s")


# --- P2: render profiles -------------------------------------------------------------------
def p2_rows(frames: int, rounds: int, task_names) -> list[Row]:
    from bench import baselines
    return [profile_row("dmc", f"dmc/{name}", f"camera {camera}", draw, frames, rounds)
            for name in task_names
            for camera, draw in enumerate(baselines.dmc_camera_draws(name, frames))]


def manipulation_p2_rows(frames: int, rounds: int) -> list[Row]:
    from bench import baselines
    rows = []
    for family, task in MANIPULATION_TASKS.items():
        cfg = _task(task)
        wrist, fixed = cfg["wrist_camera"], cfg["fixed_cameras"][0]
        draws = baselines.manipulation_camera_draws(family, cfg, [wrist, fixed], frames)
        rows += [profile_row(family, task, f"{'wrist' if camera == wrist else 'fixed'} {camera}",
                             draw, frames, rounds, MANIPULATION_P2_TARGET)
                 for camera, draw in draws.items()]
    return rows


def profile_row(family, task, item, draw: dict, frames, rounds, target=None) -> Row:
    """One camera's frames/s under render=default (the baseline) and render=fast (ours)."""
    default_rate, fast_rate = side_by_side(draw["default"], draw["fast"], frames, rounds)
    return Row("P2", family, task, item, "render=default", default_rate, "render=fast", fast_rate,
               "frames/s", target)


# --- P3: learners --------------------------------------------------------------------------
def _ours_training(agent, env):
    """train(n): n env steps of what the runner does: act, step, and `update` on every
    `frames_per_batch` transitions (one for SAC and DQN, a rollout for PPO)."""
    state = {"td": env.reset(), "transitions": []}

    def train(n):
        td, transitions = state["td"], state["transitions"]
        for _ in range(n):
            td = agent.act(td, explore=True)
            transition, td = env.step_and_maybe_reset(td)
            transitions.append(transition)
            if len(transitions) == agent.frames_per_batch:
                agent.update(torch.stack(transitions, dim=-1))
                transitions.clear()
        state["td"] = td
    return train


def p3_learner_row(task: str, algo: str, steps: int, sb3_builder, overrides=(), warmup=0,
                   target=None, variant="") -> Row | None:
    """Training frames/s of ours and of SB3 (`sb3_builder(cfg)`: its version and train(n), or
    None without SB3) over `steps` env steps, both `warmup` steps in; `variant` names what the
    overrides change on our side."""
    import algos
    import tasks
    cfg = compose_config(f"task={task}", f"algo={algo}", *overrides)
    torch.manual_seed(0)
    sb3 = sb3_builder(cfg)
    if sb3 is None:
        return None
    sb3_version, sb3_train = sb3
    env = tasks.make(cfg.task, seed=0)
    ours_train = _ours_training(algos.build(cfg.algo, env.observation_spec, env.action_spec), env)
    ours_train(warmup)
    sb3_rate, ours_rate = side_by_side(lambda: sb3_train(steps), lambda: ours_train(steps), steps,
                                       rounds=2)
    suffix = f" ({variant})" if variant else ""
    return Row("P3", cfg.task.family, task, f"{algo} training{suffix}",
               f"stable-baselines3 {sb3_version}", sb3_rate, f"reprobench {algo}{suffix}",
               ours_rate, "frames/s", target)


def p3_sac_row(steps: int, learning_starts: int) -> Row | None:
    """SAC on HalfCheetah-v5 past learning_starts (1 update per step, batch 256, 256x256 nets
    for actor and critics)."""
    from bench import baselines
    return p3_learner_row("gym/half_cheetah", "sac", steps,
                          lambda cfg: baselines.sb3_sac(cfg.task.env_id, learning_starts),
                          [f"algo.learning_starts={learning_starts}"], warmup=learning_starts + 1)


def p3_dqn_row(steps: int, learning_starts_batches: int = 8) -> Row | None:
    """DQN on ur10/reach (SB3 on another instance of the same env through a gymnasium view of
    it), past learning starts: our DQN's network, batch, replay, target, one update per step."""
    import tasks
    from bench import baselines
    starts = learning_starts_batches * int(compose_config("algo=dqn").algo.batch_size)
    return p3_learner_row(
        "ur10/reach", "dqn", steps,
        lambda cfg: baselines.sb3_dqn(tasks.make(cfg.task, seed=1), cfg.algo, starts),
        [f"algo.learning_starts_batches={learning_starts_batches}"], warmup=starts + 1)


def p3_ppo_row(steps: int, compile_update: bool = False) -> Row | None:
    """PPO on HalfCheetah-v5 over whole rollouts, our PPO's settings (2048 frames per rollout,
    10 epochs of minibatch 64, 2 x 64 tanh MLPs, GAE 0.95) on both sides; `compile_update`: ours
    with algo.compile=true, one rollout in (compiled by then)."""
    from bench import baselines
    overrides, warmup = (["algo.compile=true"], 2048) if compile_update else ([], 0)
    return p3_learner_row("gym/half_cheetah", "ppo", steps,
                          lambda cfg: baselines.sb3_ppo(cfg.task.env_id, cfg.algo), overrides,
                          warmup=warmup, target=PPO_TARGET,
                          variant="compile" if compile_update else "")


def _learner_rows() -> list[Row | None]:
    """The P3 training rows at their full lengths: SAC, DQN and PPO (eager and compiled) beside
    SB3's."""
    return [p3_sac_row(steps=1000, learning_starts=1000), p3_dqn_row(steps=2000),
            p3_ppo_row(steps=2 * 2048), p3_ppo_row(steps=2 * 2048, compile_update=True)]


def p3_drqv2_row(updates: int, rounds: int) -> Row:
    """Updates/s at batch 256 on 84x84x9 frames of dmc/cartpole_swingup: ours through
    `Algorithm.update` (one runner batch: store its transitions, sample the frame replay, update)
    vs the official update on one batch held in memory (no replay: it favours the official)."""
    import algos
    import tasks
    from bench import baselines
    batch_size = 256
    # 100-step episodes: the replay samples completed ones only (the official loader), and the
    # rollout below completes two
    cfg = compose_config("task=dmc/cartpole_swingup", "task.obs=fixed", "algo=drqv2",
                         f"algo.batch_size={batch_size}", "algo.num_seed_frames=0",
                         "algo.buffer_size=10000", "task.max_episode_steps=100")
    env = tasks.make(cfg.task, seed=0)
    transitions = env.rollout(batch_size + 16, break_when_any_done=False)   # random actions
    with tempfile.TemporaryDirectory() as scratch:
        agent = algos.build(cfg.algo, env.observation_spec, env.action_spec, workdir=scratch)
        agent.update(transitions)   # fills the replay; its update warms up oneDNN's caches
        step = agent.frames_per_batch
        cursor = {"at": 0}

        def ours_update():
            for _ in range(updates):
                at = cursor["at"] = (cursor["at"] + step) % (len(transitions) - step)
                agent.update(transitions[at:at + step])

        device = getattr(agent, "device", torch.device("cpu"))
        first = transitions[:batch_size]
        batch = (first["pixels"], first["action"], first["next", "reward"],
                 torch.ones(batch_size, 1), first["next", "pixels"])
        official = baselines.official_drqv2_update(batch, env.action_spec.shape[-1], device)
        before = agent.updates
        official_rate, ours_rate = side_by_side(lambda: official(updates), ours_update, updates,
                                                rounds)
        if agent.updates - before < updates * rounds:   # a rate of calls that learnt nothing
            raise RuntimeError(f"the DrQ-v2 row timed {agent.updates - before} updates where "
                               f"{updates * rounds} were called")
    where = "cpu" if device.type == "cpu" else torch.cuda.get_device_name(device)
    return Row("P3", "dmc", "drqv2 update", f"batch {batch_size}, 84x84x9, "
               f"{torch.get_num_threads()} threads, {where}", "official data path fp32",
               official_rate, f"reprobench {agent.resolved['precision']}", ours_rate,
               "updates/s", DRQV2_TARGET)


# --- P4: replay memory --------------------------------------------------------------------
REPLAY_RSS_LIMIT_GIB = 4.0


def _resident_gib(field: str) -> float:
    """VmRSS (now) or VmHWM (the peak so far) of this process, GiB."""
    for line in Path("/proc/self/status").read_text().splitlines():
        if line.startswith(field + ":"):
            return int(line.split()[1]) / 2 ** 20
    raise RuntimeError(f"/proc/self/status has no {field}")


def _fill_replay(transitions: int, episode_steps: int, updates: int, directory: str, out) -> None:
    """In a fresh process: a DrQ-v2 agent with a `transitions` buffer, fed that many 84x84
    transitions through `Algorithm.update` in runner-sized batches, its first `updates` updates
    coming only once the buffer is full; puts (RSS before the agent, peak RSS, seconds) on `out`."""
    import algos
    import tasks
    torch.set_num_threads(1)
    algos.retain_freed_memory()   # as a training run does: its peak RSS is the one to bound
    chunk = 250
    seed_frames = max(0, transitions - (updates - 1) * chunk)
    cfg = compose_config("task=dmc/cartpole_swingup", "task.obs=fixed", "task.action_repeat=1",
                         f"task.max_episode_steps={episode_steps}", "algo=drqv2",
                         f"algo.buffer_size={transitions}", f"algo.num_seed_frames={seed_frames}")
    env = tasks.make(cfg.task, seed=0)
    batch = env.rollout(chunk, break_when_any_done=False)   # its episodes end every episode_steps
    before = _resident_gib("VmRSS")
    agent = algos.build(cfg.algo, env.observation_spec, env.action_spec, workdir=directory)
    start = time.perf_counter()
    for _ in range(transitions // chunk):
        agent.update(batch)
    if agent.updates != updates:
        raise RuntimeError(f"the replay row ran {agent.updates} updates, not {updates}")
    out.put((before, _resident_gib("VmHWM"), time.perf_counter() - start))


def replay_memory_row(transitions: int, updates: int, directory: str | None = None) -> Row:
    """PSL's Learning module keeps 750k transitions of 84x84 RGB (§D.3.2): 16 GB of frames. They
    live on disk (algos/drqv2.py); this measures what stays resident in a fresh process (spawned,
    so the peak is the agent's alone) while the buffer fills and updates sample it."""
    import multiprocessing
    context = multiprocessing.get_context("spawn")
    with tempfile.TemporaryDirectory(dir=directory) as scratch:
        out = context.Queue()
        child = context.Process(target=_fill_replay, args=(transitions, 25, updates, scratch, out))
        child.start()
        child.join()
        if child.exitcode != 0:
            raise RuntimeError(f"the replay-memory process exited with {child.exitcode}")
        before, peak, seconds = out.get()
    print(f"P4: {transitions} transitions stored and {updates} updates in {seconds:.0f} s; "
          f"RSS {before:.2f} GiB before the agent, peak {peak:.2f} GiB")
    return Row("P4", "psl", "drqv2 replay", f"{transitions} transitions of 3x84x84, "
               f"25-step episodes, {updates} updates", f"limit {REPLAY_RSS_LIMIT_GIB:g} GiB",
               REPLAY_RSS_LIMIT_GIB, "peak RSS, whole process", peak, "GiB", 1.0, at_most=True)


# --- report --------------------------------------------------------------------------------
def cpu_model() -> str:
    """The CPU's name as the kernel reports it (rates depend on it as much as on the code)."""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown CPU"


def cpu_capability() -> str:
    """The vector ISA torch dispatches to here (AVX2, AVX512), and whether oneDNN has native
    bf16 kernels: without them, DrQ-v2's bf16 update is emulated and several times slower."""
    import algos
    bf16 = "native bf16" if algos.native_bf16(torch.device("cpu")) else "no native bf16"
    return f"{torch.backends.cpu.get_cpu_capability()}, {bf16}"


def to_frame(rows: list[Row]) -> pd.DataFrame:
    frame = pd.DataFrame([{**row.__dict__, "ratio": row.ratio} for row in rows])
    frame["target"] = frame.target.fillna(frame.check.map(TARGETS))
    frame["met"] = (frame.ratio <= frame.target).where(frame.at_most, frame.ratio >= frame.target)
    frame["ratio"] = frame.ratio.round(4)
    return frame


MARKDOWN_COLUMNS = ("check", "task", "item", "baseline", "rate", "ours", "rate", "unit", "ratio",
                    "target", "met")


def to_markdown(frame: pd.DataFrame, quick: bool) -> str:
    lines = ["# bench.perf" + (" (--quick: short, noisy)" if quick else ""), "",
             (f"Machine: {os.cpu_count()} CPUs ({cpu_model()}, {cpu_capability()}), "
              f"torch {torch.__version__}, "
              f"{torch.get_num_threads()} threads. Rates are the best of interleaved rounds; the "
              "ratio is ours / baseline."), "",
             "| " + " | ".join(MARKDOWN_COLUMNS) + " |", "|---" * len(MARKDOWN_COLUMNS) + "|"]
    for r in frame.itertuples():
        lines.append(f"| {r.check} | {r.task} | {r.item} | {r.baseline} | {r.baseline_rate:.4g} | "
                     f"{r.ours} | {r.ours_rate:.4g} | {r.unit} | {r.ratio:.2f} | "
                     f"{'<=' if r.at_most else '>='} {r.target:g} | "
                     f"{'yes' if r.met else 'no'} |")
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    parser = ToolParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="a short run (< 2 min), noisy figures")
    parser.add_argument("--out", type=Path, default=PROJECT_ROOT / "results")
    parser.add_argument("--threads", type=int, default=os.cpu_count())
    parser.add_argument("--p1-family", choices=P1_FAMILIES,
                        help="measure only this family's P1 rows and replace them in OUT/perf.csv")
    parser.add_argument("--manipulation", action="store_true",
                        help="measure only the manipulation suites' P1 and P2 rows and replace "
                             "them in OUT/perf.csv")
    parser.add_argument("--learners", action="store_true",
                        help="measure only the P3 learner rows (DrQ-v2's update beside the "
                             "official one; SAC, DQN, PPO beside SB3) and replace them in "
                             "OUT/perf.csv")
    parser.add_argument("--replay", action="store_true",
                        help="measure only the P4 replay-memory row (750k transitions: ~16 GB "
                             "written under --replay-dir) and replace it in OUT/perf.csv")
    parser.add_argument("--replay-dir", default=None,
                        help="where P4 writes its frames (default: the system's temp folder)")
    args = parser.parse_args(argv)
    torch.set_num_threads(args.threads)
    import algos
    algos.retain_freed_memory()   # as a training run does (bench.runner), for both sides
    p1_steps, p1_rounds = (200, 2) if args.quick else (2000, 5)
    if args.p1_family:
        rows, learners = p1_rows(p1_steps, p1_rounds, families=(args.p1_family,)), []
    elif args.manipulation:
        frames, rounds = (5, 2) if args.quick else (50, 3)
        rows = (p1_rows(p1_steps, p1_rounds, families=tuple(MANIPULATION_TASKS))
                + manipulation_p2_rows(frames, rounds))
        learners = []
    elif args.learners:
        rows, learners = [p3_drqv2_row(updates=5, rounds=3)], _learner_rows()
    elif args.replay:
        rows, learners = [replay_memory_row(750_000, 3, args.replay_dir)], []
    elif args.quick:
        rows = (p1_rows(p1_steps, p1_rounds, families=("ur10", "dmc", "gym", "kelo", "robosuite"))
                + p2_rows(frames=10, rounds=2, task_names=RENDER_TASKS[:1])
                + [p3_drqv2_row(updates=1, rounds=1), replay_memory_row(5000, 1, args.replay_dir)])
        # no PPO: a rollout is 2048 steps, too long for --quick
        learners = [p3_sac_row(steps=50, learning_starts=300),
                    p3_dqn_row(steps=50, learning_starts_batches=1)]
    else:
        rows = (p1_rows(p1_steps, p1_rounds)
                + p2_rows(frames=100, rounds=3, task_names=RENDER_TASKS)
                + manipulation_p2_rows(frames=50, rounds=3) + [p3_drqv2_row(updates=5, rounds=3)]
                + [replay_memory_row(750_000, 3, args.replay_dir)])
        learners = _learner_rows()
    rows += [row for row in learners if row]
    frame = to_frame(rows)
    if (args.p1_family or args.manipulation or args.learners or args.replay) \
            and (args.out / "perf.csv").exists():
        kept = pd.read_csv(args.out / "perf.csv")
        if "at_most" not in kept:   # a table from before P4
            kept["at_most"] = False
        if args.learners or args.replay:
            kept = kept[kept.check != ("P3" if args.learners else "P4")]
        else:
            replaced = {args.p1_family} if args.p1_family else set(MANIPULATION_TASKS)
            checks = ("P1",) if args.p1_family else ("P1", "P2")
            kept = kept[~(kept.check.isin(checks) & kept.family.isin(replaced))]
        frame = pd.concat([kept, frame], ignore_index=True)
    args.out.mkdir(parents=True, exist_ok=True)
    atomic_write(args.out / "perf.csv", frame.to_csv(index=False))
    atomic_write(args.out / "perf.md", to_markdown(frame, args.quick))
    print(to_markdown(frame, args.quick))
    print(f"wrote {args.out / 'perf.csv'} and {args.out / 'perf.md'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
