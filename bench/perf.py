"""python -m bench.perf [--quick] [--out DIR] -> DIR/perf.csv and DIR/perf.md

Each figure is a ratio of two rates measured side by side in this one process, interleaved in
rounds so that a busy machine slows both sides alike:
  P1 adapter overhead: raw simulator API steps/s vs our TorchRL env steps/s, per task family.
  P2 render: frames/s under render=default vs render=fast, 84x84: every camera of five DMC tasks;
     the wrist and the policy's fixed camera of one task per manipulation suite.
  P3 learner: SAC training frames/s, ours vs Stable-Baselines3 (same env, nets, batch, update
     ratio; SB3 from the `bench` extra), and DrQ-v2 updates/s: ours vs the official update's
     fp32 data path (grid_sample shift, float normalisation).
`--quick` is a short version (< 2 min) for smoke tests; its figures are noisy.
"""
from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "egl")

import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
import torch  # noqa: E402
import torch.nn.functional as F  # noqa: E402

from bench.record import atomic_write  # noqa: E402
from bench.reference import PROJECT_ROOT  # noqa: E402

RENDER_TASKS = ("cartpole_swingup", "walker_walk", "cheetah_run", "reacher_easy", "finger_spin")
TARGETS = {"P1": 0.95, "P2": 30.0, "P3": 1.5}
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
def _cfg(*overrides):
    from hydra import compose, initialize_config_dir

    from bench.config import CONF_DIR
    with initialize_config_dir(str(CONF_DIR), version_base="1.3"):
        return compose("config", overrides=list(overrides))


def _ours(env, n: int):
    """n random-action steps through our TorchRL env, resetting where an episode ends."""
    state = {"td": env.reset()}

    def run():
        td = state["td"]
        for _ in range(n):
            td["action"] = env.action_spec.rand()
            _, td = env.step_and_maybe_reset(td)
        state["td"] = td
    return run


def _dm_steps(env, n: int):
    """n uniform-random steps through a dm_env, resetting where an episode ends."""
    spec = env.action_spec()
    env.reset()

    def run():
        for _ in range(n):
            if env.step(np.random.uniform(spec.minimum, spec.maximum)).last():
                env.reset()
    return run


P1_FAMILIES = ("ur10", "dmc", "gym", "kelo", *MANIPULATION_TASKS)


def p1_rows(steps: int, rounds: int, families=P1_FAMILIES) -> list[Row]:
    import tasks
    rows = []
    if "ur10" in families:
        rows.append(_ur10_row(tasks, steps, rounds))
    if "dmc" in families:
        rows += [_dmc_row(tasks, obs, n, rounds) for obs, n in (("state", steps), ("fixed", steps // 4))]
    if "gym" in families:
        rows.append(_gym_row(tasks, steps, rounds))
    if "kelo" in families:
        rows += [_kelo_row(tasks, task, steps, rounds) for task in ("navigation", "manipulation", "whole_body")]
    rows += [_manipulation_row(tasks, family, max(steps // 10, 20), rounds)
             for family in MANIPULATION_TASKS if family in families]
    return rows


def _ur10_row(tasks, steps, rounds) -> Row:
    """Each step sets the joints and runs MuJoCo's forward pass with contacts (ArmModel.pose)."""
    ur10 = tasks.make(_cfg("task=ur10/reach_continuous").task, seed=0)
    rng = np.random.default_rng(0)
    angles = [ur10.q_low + rng.random(4) * (ur10.q_high - ur10.q_low) for _ in range(steps)]

    def ur10_raw():
        for q in angles:
            ur10.arm.pose(q)
    return adapter_row("ur10", "ur10/reach_continuous", "state", "mujoco mj_forward",
                       ur10_raw, _ours(ur10, steps), steps, rounds)


def _dmc_row(tasks, obs, n, rounds) -> Row:
    """dm_control's own env (with the same action repeat) vs ours, from state or from pixels (one
    84x84 frame per agent step, under the task's render profile)."""
    from dm_control import suite
    from dm_control.suite.wrappers import pixels

    from tasks import render
    from tasks.dmc import ActionRepeat
    cfg = _cfg("task=dmc/cartpole_swingup", f"task.obs={obs}").task
    raw = ActionRepeat(suite.load("cartpole", "swingup", task_kwargs={"random": 0}), int(cfg.action_repeat))
    if obs == "fixed":
        render.apply_to_model(raw.physics.model.ptr, cfg.render, int(cfg.image_size))
        raw = pixels.Wrapper(raw, pixels_only=True, render_kwargs={
            "height": cfg.image_size, "width": cfg.image_size, "camera_id": 0,
            "render_flag_overrides": render.render_flag_overrides(cfg.render)})
    return adapter_row("dmc", "dmc/cartpole_swingup", obs, "dm_control env.step",
                       _dm_steps(raw, n), _ours(tasks.make(cfg, seed=0), n), n, rounds)


def _gym_row(tasks, steps, rounds) -> Row:
    import gymnasium
    cfg = _cfg("task=gym/half_cheetah").task
    gym_env = gymnasium.make(cfg.env_id)
    gym_env.reset(seed=0)

    def gym_raw():
        for _ in range(steps):
            _, _, terminated, truncated, _ = gym_env.step(gym_env.action_space.sample())
            if terminated or truncated:
                gym_env.reset()
    return adapter_row("gym", "gym/half_cheetah", "state", "gymnasium env.step",
                       gym_raw, _ours(tasks.make(cfg, seed=0), steps), steps, rounds)


def _kelo_row(tasks, task, steps, rounds) -> Row:
    """MuJoCo's own stepping of the same model (an agent step is 10 physics steps of 1 ms) vs our
    env with its observations, rewards and metrics."""
    import mujoco
    env = tasks.make(_cfg(f"task=kelo/{task}").task, seed=0)
    env.reset()
    model, data = env.robot.model, mujoco.MjData(env.robot.model)
    data.qpos[:], data.ctrl[:] = env.robot.data.qpos, env.robot.data.ctrl

    def kelo_raw():
        for _ in range(steps):
            mujoco.mj_step(model, data, nstep=env.robot.substeps)
    return adapter_row("kelo", f"kelo/{task}", "state", "mujoco mj_step x10",
                       kelo_raw, _ours(env, steps), steps, rounds)


def _manipulation_row(tasks, family, steps, rounds) -> Row:
    """The suite's own step (a second instance of the same task, random actions) vs our env from
    state. Kitchen's own step is upstream FrankaKitchen-v1's joint-velocity step: ours adds the
    end-effector IK."""
    import gymnasium
    task = MANIPULATION_TASKS[family]
    cfg = _cfg(f"task={task}").task
    ours = tasks.make(cfg, seed=0)
    if family == "kitchen":
        raw_env = gymnasium.make("FrankaKitchen-v1", disable_env_checker=True, max_episode_steps=10**9)
        raw_env.reset(seed=0)
        step, name = lambda: raw_env.step(raw_env.action_space.sample()), "gymnasium-robotics env.step"
    elif family == "metaworld":
        raw = type(ours.scene)(tasks.plain(cfg))
        raw.reset(0)

        def step():   # Meta-World raises on a step past its 500-step limit: reset there
            if raw.env.step(raw.env.action_space.sample())[3]:
                raw.env.reset()
        name = "Meta-World env.step"
    else:
        raw = type(ours.scene)(tasks.plain(cfg), *tasks.family_module(family).make_args(cfg["name"]))
        raw.reset(0)
        low, high = raw.action_low, raw.action_high
        step, name = lambda: raw.env.step(np.random.uniform(low, high)), "robosuite env.step"

    def raw_steps():
        for _ in range(steps):
            step()
    return adapter_row(family, task, "state", name, raw_steps, _ours(ours, steps), steps, rounds)


def adapter_row(family, task, item, baseline_name, baseline, ours, work, rounds) -> Row:
    baseline_rate, ours_rate = side_by_side(baseline, ours, work, rounds)
    return Row("P1", family, task, item, baseline_name, baseline_rate, "reprobench TorchRL env",
               ours_rate, "steps/s")


# --- P2: render profiles -------------------------------------------------------------------
def p2_rows(frames: int, rounds: int, task_names) -> list[Row]:
    from dm_control import suite

    from tasks import render
    rows = []
    for name in task_names:
        domain, task = name.split("_", 1)
        physics = {}
        for profile in render.PROFILES:
            env = suite.load(domain, task, task_kwargs={"random": 0})
            render.apply_to_model(env.physics.model.ptr, profile, 84)  # before the GL context
            env.reset()
            physics[profile] = env.physics
        for camera in range(physics["default"].model.ncam):
            def draw(profile, camera=camera):
                flags = render.render_flag_overrides(profile)
                return lambda: [physics[profile].render(84, 84, camera_id=camera,
                                                        render_flag_overrides=flags)
                                for _ in range(frames)]
            default_rate, fast_rate = side_by_side(draw("default"), draw("fast"), frames, rounds)
            rows.append(Row("P2", "dmc", f"dmc/{name}", f"camera {camera}", "render=default",
                            default_rate, "render=fast", fast_rate, "frames/s"))
    return rows


def manipulation_p2_rows(frames: int, rounds: int) -> list[Row]:
    import tasks
    from tasks import render
    rows = []
    for family, task in MANIPULATION_TASKS.items():
        cfg = _cfg(f"task={task}").task
        cameras = [cfg.wrist_camera, cfg.fixed_cameras[0]]
        rigs = {}
        for profile in render.PROFILES:   # one scene per profile: the profile edits the model
            env = tasks.make(cfg, seed=0)
            env.reset()
            rigs[profile] = render.Cameras(env.scene.model, env.scene.data, cameras, 84, profile)
        for camera in cameras:
            def draw(profile, camera=camera):
                return lambda: [rigs[profile].rgb(camera) for _ in range(frames)]
            default_rate, fast_rate = side_by_side(draw("default"), draw("fast"), frames, rounds)
            rows.append(Row("P2", family, task, f"{'wrist' if camera == cfg.wrist_camera else 'fixed'} {camera}",
                            "render=default", default_rate, "render=fast", fast_rate, "frames/s",
                            MANIPULATION_P2_TARGET))
    return rows


# --- P3: learners --------------------------------------------------------------------------
def p3_sac_row(steps: int, learning_starts: int) -> Row | None:
    """Training frames/s of ours and SB3's SAC on HalfCheetah-v5 past learning_starts (1 update
    per step, batch 256, 256x256 nets for actor and critics)."""
    try:
        import stable_baselines3
    except ImportError:
        print("P3 SAC: stable-baselines3 not installed (pip install -e '.[bench]'); row skipped",
              file=sys.stderr)
        return None
    import gymnasium

    import algos
    import tasks
    torch.manual_seed(0)
    sb3 = stable_baselines3.SAC("MlpPolicy", gymnasium.make("HalfCheetah-v5"), batch_size=256,
                                learning_starts=learning_starts, train_freq=1, gradient_steps=1,
                                policy_kwargs={"net_arch": [256, 256]}, seed=0, device="cpu",
                                verbose=0)
    sb3.learn(learning_starts + 1)   # fill its buffer, so the timed part is steady training

    cfg = _cfg("task=gym/half_cheetah", "algo=sac", f"algo.learning_starts={learning_starts}")
    env = tasks.make(cfg.task, seed=0)
    agent = algos.build(cfg.algo, env.observation_spec, env.action_spec)
    state = {"td": env.reset()}

    def ours_train(n):
        td = state["td"]
        for _ in range(n):
            td = agent.act(td, explore=True)
            transition, td = env.step_and_maybe_reset(td)
            agent.update(transition.unsqueeze(0))
        state["td"] = td
    ours_train(learning_starts + 1)

    def sb3_train():
        sb3.learn(steps, reset_num_timesteps=False)
    sb3_rate, ours_rate = side_by_side(sb3_train, lambda: ours_train(steps), steps, rounds=2)
    return Row("P3", "gym", "gym/half_cheetah", "sac training", f"stable-baselines3 "
               f"{stable_baselines3.__version__}", sb3_rate, "reprobench sac", ours_rate, "frames/s")


def official_drqv2_shift(x: torch.Tensor, pad: int) -> torch.Tensor:
    """The official RandomShiftsAug (float pad + grid_sample), the data path our update replaces."""
    n, _, h, w = x.size()
    x = F.pad(x, (pad,) * 4, mode="replicate")
    eps = 1.0 / (h + 2 * pad)
    arange = torch.linspace(-1.0 + eps, 1.0 - eps, h + 2 * pad)[:h]
    arange = arange.unsqueeze(0).repeat(h, 1).unsqueeze(2)
    base_grid = torch.cat([arange, arange.transpose(1, 0)], dim=2).unsqueeze(0).repeat(n, 1, 1, 1)
    shift = torch.randint(0, 2 * pad + 1, size=(n, 1, 1, 2)).float() * 2.0 / (h + 2 * pad)
    return F.grid_sample(x, base_grid + shift, padding_mode="zeros", align_corners=False)


def p3_drqv2_row(updates: int, rounds: int) -> Row:
    from omegaconf import OmegaConf
    from torchrl.data import Bounded, Composite, Unbounded

    from algos import drqv2
    from bench.config import CONF_DIR
    cfg = OmegaConf.load(CONF_DIR / "algo" / "drqv2.yaml")
    cfg.frame_stack, cfg.action_repeat = 3, 2
    obs_spec = Composite(pixels=Unbounded((9, 84, 84), dtype=torch.uint8))
    batch = 256
    obs = torch.randint(0, 256, (batch, 9, 84, 84), dtype=torch.uint8)
    action, reward, discount = torch.rand(batch, 1) * 2 - 1, torch.rand(batch, 1), torch.ones(batch, 1)
    with tempfile.TemporaryDirectory() as scratch:
        ours = drqv2.DrQV2(cfg, obs_spec, Bounded(-1.0, 1.0, (1,)), Path(scratch) / "ours")
        cfg.precision = "fp32"
        official = drqv2.DrQV2(cfg, obs_spec, Bounded(-1.0, 1.0, (1,)), Path(scratch) / "official")

        def official_update():
            # fp32, float frames through grid_sample, then the networks (which fold the /255-0.5
            # normalisation: negligible next to the convolutions, so this slightly favours it)
            for _ in range(updates):
                o = official_drqv2_shift(obs.float(), 4)
                n = official_drqv2_shift(obs.float(), 4)
                official.update_networks(o, action, reward, discount, n)

        def ours_update():
            for _ in range(updates):
                ours.update_networks(obs, action, reward, discount, obs)
        ours_update()  # warm-up (oneDNN primitive caches)
        official_rate, ours_rate = side_by_side(official_update, ours_update, updates, rounds)
    device = "cpu" if not torch.cuda.is_available() else torch.cuda.get_device_name()
    return Row("P3", "dmc", "drqv2 update", f"batch 256, 84x84x9, {torch.get_num_threads()} "
               f"threads, {device}", "official data path fp32", official_rate, "reprobench bf16",
               ours_rate, "updates/s")


# --- report --------------------------------------------------------------------------------
def to_frame(rows: list[Row]) -> pd.DataFrame:
    frame = pd.DataFrame([{**row.__dict__, "ratio": row.ratio} for row in rows])
    frame["target"] = frame.target.fillna(frame.check.map(TARGETS))
    frame["met"] = frame.ratio >= frame.target
    frame["ratio"] = frame.ratio.round(4)
    return frame


def to_markdown(frame: pd.DataFrame, quick: bool) -> str:
    lines = ["# bench.perf" + (" (--quick: short, noisy)" if quick else ""), "",
             f"Machine: {os.cpu_count()} CPUs, torch {torch.__version__}, "
             f"{torch.get_num_threads()} threads. Rates are the best of interleaved rounds; the "
             "ratio is ours / baseline.", "",
             "| check | task | item | baseline | rate | ours | rate | unit | ratio | target | met |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in frame.itertuples():
        lines.append(f"| {r.check} | {r.task} | {r.item} | {r.baseline} | {r.baseline_rate:.4g} | "
                     f"{r.ours} | {r.ours_rate:.4g} | {r.unit} | {r.ratio:.2f} | >= {r.target:g} | "
                     f"{'yes' if r.met else 'no'} |")
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="a short run (< 2 min), noisy figures")
    parser.add_argument("--out", type=Path, default=PROJECT_ROOT / "results")
    parser.add_argument("--threads", type=int, default=os.cpu_count())
    parser.add_argument("--p1-family", choices=P1_FAMILIES,
                        help="measure only this family's P1 rows and replace them in OUT/perf.csv")
    parser.add_argument("--manipulation", action="store_true",
                        help="measure only the manipulation suites' P1 and P2 rows and replace them in OUT/perf.csv")
    args = parser.parse_args(argv)
    torch.set_num_threads(args.threads)
    if args.p1_family:
        rows, sac = p1_rows(steps=200 if args.quick else 2000, rounds=2 if args.quick else 5,
                            families=(args.p1_family,)), None
    elif args.manipulation:
        rows, sac = (p1_rows(steps=200 if args.quick else 2000, rounds=2 if args.quick else 5,
                             families=tuple(MANIPULATION_TASKS))
                     + manipulation_p2_rows(frames=5 if args.quick else 50, rounds=2 if args.quick else 3)), None
    elif args.quick:
        rows = (p1_rows(steps=200, rounds=2, families=("ur10", "dmc", "gym", "kelo", "robosuite"))
                + p2_rows(frames=10, rounds=2, task_names=RENDER_TASKS[:1]) + [p3_drqv2_row(updates=1, rounds=1)])
        sac = p3_sac_row(steps=50, learning_starts=300)
    else:
        rows = (p1_rows(steps=2000, rounds=5) + p2_rows(frames=100, rounds=3, task_names=RENDER_TASKS)
                + manipulation_p2_rows(frames=50, rounds=3) + [p3_drqv2_row(updates=5, rounds=3)])
        sac = p3_sac_row(steps=1000, learning_starts=1000)
    rows += [sac] if sac else []
    frame = to_frame(rows)
    if (args.p1_family or args.manipulation) and (args.out / "perf.csv").exists():
        kept = pd.read_csv(args.out / "perf.csv")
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
