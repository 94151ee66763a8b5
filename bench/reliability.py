"""python -m bench.reliability inputs|kills [--out DIR] [--trials N] [--seed S]

Two of the suite's promises, checked the way a user meets them, through the command line in fresh
interpreters, with what was seen written to <out>/reliability_<check>.csv and a table to
<out>/reliability.md (default results/):

  inputs  bad input, of every kind a user can give (config values, override syntax, output paths,
          other tools' arguments, damaged records): each is one line, exit 2, and nothing
          written; a damaged record is skipped by the readers with one warning line, and the
          rest is still read.
  kills   SIGKILL at random moments after learning has started, in DQN, SAC, PPO and DrQ-v2 runs,
          each run resumed by the same command: its eval.csv and train.csv must equal an
          uninterrupted run's (wall-clock columns aside).
"""
from __future__ import annotations

import json
import os
import random
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

from bench.config import ToolParser
from bench.record import atomic_write, rows_to_csv

ROOT = Path(__file__).resolve().parent.parent


@dataclass(frozen=True)
class BadInput:
    kind: str
    module: str
    args: tuple[str, ...]
    # `error`: exit 2, one line, nothing written. `record:<damage>`: a reader given a records
    # tree with that damage in one record warns once for each damaged file it reads, and still
    # writes its output from the rest.
    expect: str = "error"
    env: tuple[tuple[str, str], ...] = ()


def _train(*args: str, kind: str = "config value") -> BadInput:
    # at the smoke budget: an input the checks miss costs seconds, not the default budget's run
    return BadInput(kind, "bench.train", ("hydra.run.dir={scratch}/run", "budget=smoke", *args))


SAC, PPO = (("algo=sac", "task=ur10/reach_continuous"), ("algo=ppo", "task=ur10/reach_continuous"))
DMC_PIXELS = ("task=dmc/cartpole_balance", "task.obs=fixed", "algo=drqv2")
PSL_LIFT = ("task=robosuite/lift", "task.method=psl")
BAD_INPUTS = [
    # config values: types and ranges, for the runner, each algorithm, task and budget
    _train("budget.eval_every=0"),
    _train("budget.eval_episodes=0"),
    _train("budget.eval_every=abc"),
    _train("budget.total_steps=abc"),
    _train("budget.train_log_every=-1"),
    _train("threads=0"),
    _train("num_envs=0"),
    _train("seed=-1"),
    _train("seed=1.5"),
    _train("progress=maybe"),
    _train(*SAC, "algo.tau=0"),
    _train(*SAC, "algo.tau=1.5"),
    _train(*SAC, "algo.batch_size=1.5"),
    _train(*SAC, "algo.alpha_init=-1"),
    _train(*PPO, "algo.epochs=0"),
    _train(*PPO, "algo.clip_epsilon=-0.2"),
    _train(*PPO, "algo.frames_per_batch=0"),
    _train(*PPO, "algo.gae_lambda=2"),
    _train("algo=hrl_joint", "task=kelo/whole_body", "algo.low.obs_norm=3"),
    _train("algo=dqn", "algo.target_update=0"),
    _train("algo=dqn", "algo.hidden=[64,0]"),
    _train("algo=dqn", "algo.hidden=[]"),
    _train("algo=dqn", "algo.eps_init=-1"),
    _train("algo=qlearning", "algo.alpha=0"),
    _train(*DMC_PIXELS, "algo.buffer_size=0"),
    _train(*DMC_PIXELS, "algo.nstep=0"),
    _train(*DMC_PIXELS, "algo.stddev_schedule=sideways"),
    _train(*DMC_PIXELS, "task.frame_stack=0"),
    _train("algo=sac", "task=dmc/cartpole_balance", "task.action_repeat=0"),
    _train("algo=sac", "task=kelo/navigation", "task.max_episode_steps=-1"),
    _train("algo=sac", "task=robosuite/lift", "task.horizon=0"),
    _train(*PSL_LIFT, "psl.stage_horizon=abc"),
    _train(*PSL_LIFT, "plan.corrupt=upside_down"),
    _train(*PSL_LIFT, "seq.camera_size=3"),
    # override syntax and config groups
    _train("algo.lr=(", kind="override"),
    _train("task=", kind="override"),
    _train("foo=bar", kind="override"),
    _train("+algo.lr=1", kind="override"),
    _train("algo.lr=1e-3", "algo.lr=1e-4", kind="override"),
    _train("logger=nope", kind="override"),
    _train("experiment=nope", kind="override"),
    BadInput("override", "bench.train", ("-m", "hydra.sweep.dir={scratch}/sweep",
                                         "hydra/launcher=nope", "seed=0,1")),
    BadInput("environment", "bench.train", ("hydra.run.dir={scratch}/run", "budget=smoke"),
             env=(("MUJOCO_GL", "foo"),)),
    # output and input paths
    BadInput("path", "bench.train", ("hydra.run.dir=/proc/reprobench/run",)),
    BadInput("path", "bench.train", ("hydra.run.dir={file}/run",)),
    BadInput("path", "bench.train", ("-m", "hydra.sweep.dir={file}/sweep", "seed=0,1")),
    _train("task=kelo/whole_body", "algo=hrl_pretrained", "algo.nav_run={scratch}/none",
           "algo.man_run={scratch}/none", kind="path"),
    _train("task=kitchen/ms3", "algo=psl_chain", "task.method=psl", "task.obs=local_state",
           "algo.stages=[{scratch}/a,{scratch}/b,{scratch}/c]", kind="path"),
    # the other tools
    BadInput("tool", "bench.leaderboard", ("--records", "{scratch}/none",
                                           "--out", "{scratch}/lb.csv")),
    BadInput("tool", "bench.leaderboard", ("--records", "{file}", "--out", "{scratch}/lb.csv")),
    BadInput("tool", "bench.leaderboard", ("--records", "{records}", "--out", "{file}/lb.csv")),
    BadInput("tool", "bench.plots", ("--records", "{scratch}/none", "--out", "{scratch}/plots")),
    BadInput("tool", "bench.plots", ("--records", "{records}", "--out", "{file}/plots")),
    BadInput("tool", "bench.reproduce", ("experiment=nope", "--root", "{scratch}/root")),
    BadInput("tool", "bench.reproduce", ("--root", "{scratch}/root")),
    BadInput("tool", "bench.reproduce", ("experiment=ur10_tab4_5", "seed=abc",
                                         "--root", "{scratch}/root")),
    BadInput("tool", "bench.perf", ("--nope",)),
    BadInput("tool", "bench.replay_rss", ("--transitions", "-5", "--dir", "{scratch}/rss")),
    BadInput("tool", "bench.psl_checks", ("--tasks", "nope", "--out", "{scratch}/checks")),
    # damaged records: skipped with one warning each, the rest still read
    *[BadInput("record", reader, ("--records", "{records}", "--out", "{scratch}/out"),
               expect=f"record:{damage}")
      for damage in ("truncated summary.json", "summary.json a list", "empty eval.csv",
                     "binary train.csv", "eval.csv without its columns", "config.yaml garbage")
      for reader in ("bench.leaderboard", "bench.plots")],
]

# the record files each reader reads (the leaderboard takes final metrics from summary.json)
READS = {"bench.leaderboard": {"summary.json"},
         "bench.plots": {"summary.json", "eval.csv", "train.csv"}}   # train.csv: Fig. 7d's levels
DAMAGE = {  # what each damaged-record case does to one copy of a good record
    "truncated summary.json": ("summary.json", lambda b: b[: len(b) // 2]),
    "summary.json a list": ("summary.json", lambda b: b"[1, 2]\n"),
    "empty eval.csv": ("eval.csv", lambda b: b""),
    "binary train.csv": ("train.csv", lambda b: bytes(range(256)) * 4),
    "eval.csv without its columns": ("eval.csv", lambda b: b"a,b\n1,2\n"),
    "config.yaml garbage": ("config.yaml", lambda b: b"{{{: ]\n"),
}


def _python(module: str, args, cwd: Path, timeout: int = 600,
            env: tuple = ()) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONPATH": str(ROOT), "HYDRA_FULL_ERROR": "0", **dict(env)}
    return subprocess.run([sys.executable, "-m", module, *args], cwd=cwd, env=env,
                          capture_output=True, text=True, timeout=timeout, check=False)


def _tree(folder: Path) -> set[str]:
    return {str(p.relative_to(folder)) for p in folder.rglob("*")}


def good_records(folder: Path, run=_python) -> None:
    """Two records of one config, as a sweep leaves them: a smoke run, copied."""
    run_dir = folder / "ur10" / "reach_fixed" / "dqn" / "seed_0"
    result = run("bench.train", ["budget=smoke", "algo=dqn", "progress=false",
                                 f"hydra.run.dir={run_dir}"], cwd=folder)
    if result.returncode != 0:
        raise RuntimeError(f"the smoke run for the record cases failed: {result.stderr[-500:]}")
    shutil.rmtree(run_dir / "checkpoint")
    (run_dir / ".lock").unlink()
    copy = run_dir.with_name("seed_1")
    shutil.copytree(run_dir, copy)
    summary = json.loads((copy / "summary.json").read_text())
    (copy / "summary.json").write_text(json.dumps({**summary, "seed": 1}))


def check_input(case: BadInput, scratch: Path, records: Path, run=_python) -> dict:
    """Run one case in an empty folder; what it printed, its exit code and what it wrote.
    `run(module, args, cwd, env)` runs a tool as `python -m module` does (the tests pass a
    quicker one)."""
    scratch.mkdir(parents=True)
    blocker = scratch / "a_file"
    blocker.write_text("")
    if "{records}" in " ".join(case.args):
        shutil.copytree(records, scratch / "records")
    damaged = None
    if case.expect.startswith("record:"):
        name, corrupt = DAMAGE[case.expect.split(":", 1)[1]]
        (damaged,) = [p for p in (scratch / "records").rglob(name) if "seed_1" in str(p)]
        damaged.write_bytes(corrupt(damaged.read_bytes()))
    args = [a.format(scratch=scratch, file=blocker, records=scratch / "records")
            for a in case.args]
    before = _tree(scratch)
    result = run(case.module, args, cwd=scratch, env=case.env)
    written = sorted(_tree(scratch) - before)
    lines = result.stderr.strip().splitlines()
    traceback = "Traceback" in result.stderr + result.stdout
    if damaged is None:
        clean = result.returncode == 2 and len(lines) == 1 and lines[0].startswith("error: ") \
            and not traceback and not written
        message = lines[0] if len(lines) == 1 else " | ".join(lines[-3:])
    else:
        warnings = [line for line in lines if line.startswith("warning: skipped")]
        expected = int(damaged.name in READS[case.module])
        clean = (result.returncode == 0 and not traceback and bool(written)
                 and len(warnings) == expected and all(str(damaged) in w for w in warnings)
                 and "records read" in result.stdout)
        message = warnings[0] if warnings else \
            f"(no warning: {case.module} does not read {damaged.name})" if not expected else \
            " | ".join(lines[-3:])
    shown = " ".join(f"{k}={v}" for k, v in case.env) + f" python -m {case.module} "
    return {"kind": case.kind, "command": (shown + " ".join(case.args)).strip(),
            "expect": case.expect, "exit": result.returncode, "lines": len(lines),
            "traceback": traceback, "written": len(written) if damaged is None else "-",
            "clean": clean, "message": message.replace(str(scratch), "<tmp>")}


def run_inputs(work: Path) -> list[dict]:
    records = work / "good_records"
    records.mkdir()
    good_records(records)
    rows = []
    for index, case in enumerate(BAD_INPUTS):
        rows.append(check_input(case, work / f"case_{index}", records))
        print(f"[{index + 1}/{len(BAD_INPUTS)}] {'clean' if rows[-1]['clean'] else 'NOT CLEAN'}:"
              f" {rows[-1]['command']}\n    {rows[-1]['message']}", flush=True)
    return rows


# ------------------------------------------------------------------------------------- kills
# Runs that learn for most of their length (learning starts early, evaluations every 1/4), long
# enough for a kill to land anywhere in learning; the kill/resume tests use the same settings.
KILL_RUNS = {
    "dqn": ["task=ur10/reach", "algo=dqn", "budget.total_steps=1200", "budget.eval_every=300",
            "algo.learning_starts_batches=1"],
    "sac": ["task=ur10/reach_continuous", "algo=sac", "budget.total_steps=800",
            "budget.eval_every=200", "algo.learning_starts=256", "algo.batch_size=64"],
    "ppo": ["task=ur10/reach_continuous", "algo=ppo", "budget.total_steps=1200",
            "budget.eval_every=300", "algo.frames_per_batch=125", "algo.epochs=2"],
    # pixels, the on-disk frame replay sampling completed episodes (DMC's are 500 steps)
    "drqv2": ["task=dmc/cartpole_balance", "task.obs=fixed", "task.image_size=32",
              "algo=drqv2", "budget.total_steps=1200",
              "budget.eval_every=300", "budget.eval_episodes=1", "algo.num_seed_frames=200",
              "algo.num_expl_steps=50", "algo.batch_size=32", "algo.hidden_dim=64",
              "algo.buffer_size=5000"],
}
CLOCK_COLUMNS = {"eval.csv": ["wall_s"], "train.csv": ["fps"]}


def with_values(overrides: list[str], values: dict) -> list[str]:
    """`overrides` with the values of the keys in `values` replaced (a KILL_RUNS entry resized:
    here 4x longer, in the test suite shorter)."""
    return [f"{key}={values[key]}" if (key := o.split("=")[0]) in values else o for o in overrides]


def _command(algo: str, run: Path, longer: int) -> list[str]:
    """The kill run's command, `longer` times its length (and its evaluation interval), so
    that learning outlasts the interpreter's start by a margin a random kill can land in."""
    lengths = {key: int(value) * longer for key, value in (o.split("=") for o in KILL_RUNS[algo])
               if key in ("budget.total_steps", "budget.eval_every")}
    overrides = with_values(KILL_RUNS[algo], lengths)
    return [sys.executable, "-m", "bench.train", *overrides, "budget=smoke",
            "progress=false", f"hydra.run.dir={run}"]


def _wait(process, until) -> float:
    """Seconds until `until()` holds (or the process ends)."""
    start = time.monotonic()
    while process.poll() is None and not until():
        time.sleep(0.02)
    return time.monotonic() - start


def _learning_started(run: Path) -> bool:
    """The checkpoint (written at every evaluation) already holds updates."""
    path = run / "train.csv"
    if not path.exists():
        return False
    lines = path.read_text().splitlines()
    return len(lines) > 1 and any(int(float(line.split(",")[1])) > 0 for line in lines[1:])


def _without_clocks(run: Path) -> dict[str, str]:
    import pandas as pd
    return {name: pd.read_csv(run / name).drop(columns=drop).to_csv(index=False)
            for name, drop in CLOCK_COLUMNS.items()}


def run_kills(work: Path, trials: int, seed: int, longer: int) -> list[dict]:
    import torch
    draw = random.Random(seed)
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    rows = []
    for algo in KILL_RUNS:
        whole = work / algo / "whole"
        process = subprocess.Popen(_command(algo, whole, longer), cwd=ROOT, env=env,
                                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        _wait(process, lambda run=whole: _learning_started(run))
        # learning, from its first update to the run's end (its summary written)
        window = _wait(process, lambda run=whole: (run / "summary.json").exists())
        if process.wait() != 0:
            raise RuntimeError(f"the uninterrupted {algo} run failed")
        reference = _without_clocks(whole)
        total = json.loads((whole / "summary.json").read_text())["env_steps"]
        for trial in range(trials):
            run = work / algo / f"killed_{trial}"
            process = subprocess.Popen(_command(algo, run, longer), cwd=ROOT, env=env,
                                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            _wait(process, lambda run=run: _learning_started(run))
            delay = draw.uniform(0.0, 0.9 * window)   # anywhere in learning
            time.sleep(delay)
            killed = process.poll() is None
            if killed:
                process.send_signal(signal.SIGKILL)
            process.wait()
            state = torch.load(run / "checkpoint" / "state.pt", weights_only=False)
            resumed = subprocess.run(_command(algo, run, longer), cwd=ROOT, env=env,
                                     capture_output=True, text=True, check=False)
            same = _without_clocks(run) if resumed.returncode == 0 else {}
            rows.append({"algo": algo, "trial": trial, "killed": killed,
                         "seconds_into_learning": round(delay, 2),
                         "learning_window_s": round(window, 2), "total_env_steps": total,
                         "resumed_from_env_steps": state["counters"]["env_steps"],
                         "resumed_from_updates": state["counters"]["updates"],
                         "resume_exit": resumed.returncode,
                         "eval_csv_equal": same.get("eval.csv") == reference["eval.csv"],
                         "train_csv_equal": same.get("train.csv") == reference["train.csv"]})
            print(json.dumps(rows[-1]), flush=True)
    return rows


# ------------------------------------------------------------------------------------ report
def _markdown(rows: list[dict]) -> str:
    columns = list(rows[0])
    lines = ["| " + " | ".join(columns) + " |", "|" + "---|" * len(columns)]
    for row in rows:
        cells = [str(row[c]).replace("|", "\\|") for c in columns]
        lines.append("| " + " | ".join(f"`{c}`" if columns[i] == "command" else c
                                       for i, c in enumerate(cells)) + " |")
    return "\n".join(lines)


def write_report(out: Path, check: str, rows: list[dict], command: str) -> None:
    atomic_write(out / f"reliability_{check}.csv", rows_to_csv(rows, leading=tuple(rows[0])))
    sections = {}
    report = out / "reliability.md"
    if report.exists():   # one section per check, each replaced by its own rerun
        for block in report.read_text().split("\n## ")[1:]:
            sections[block.split("\n", 1)[0].split()[0]] = "## " + block.rstrip() + "\n"
    if check == "inputs":
        clean = sum(r["clean"] for r in rows)
        head = f"{clean} of {len(rows)} bad inputs handled cleanly."
    else:
        mid = [r for r in rows if r["killed"]
               and r["resumed_from_env_steps"] < r["total_env_steps"]]
        good = [r for r in mid if r["eval_csv_equal"] and r["train_csv_equal"]]
        identical = sum(r["eval_csv_equal"] and r["train_csv_equal"] for r in rows)
        head = (f"{sum(r['killed'] for r in rows)} SIGKILLs during learning, {len(mid)} of them "
                f"before the run's last checkpoint; {len(good)} of those resumed to an eval.csv "
                f"and train.csv identical to the uninterrupted run's (clock columns aside). "
                f"All {len(rows)}: {identical} identical.")
    sections[check] = f"## {check}\n\n`{command}`\n\n{head}\n\n{_markdown(rows)}\n"
    atomic_write(report, "# Reliability checks (`python -m bench.reliability`)\n\n"
                 + "\n".join(sections[k] for k in sorted(sections)))


def main(argv=None) -> int:
    parser = ToolParser(description=__doc__.splitlines()[0])
    parser.add_argument("check", choices=["inputs", "kills"])
    parser.add_argument("--out", type=Path, default=ROOT / "results")
    parser.add_argument("--trials", type=int, default=3, help="kills per algorithm")
    parser.add_argument("--seed", type=int, default=0, help="draws the kill times")
    parser.add_argument("--longer", type=int, default=4,
                        help="kill runs this many times the kill/resume tests' length")
    args = parser.parse_args(argv)
    if args.trials < 1 or args.longer < 1:
        parser.error(f"--trials and --longer must be >= 1, got {args.trials}, {args.longer}")
    with tempfile.TemporaryDirectory(prefix="reliability_") as work:
        rows = run_inputs(Path(work)) if args.check == "inputs" else \
            run_kills(Path(work), args.trials, args.seed, args.longer)
    shown = " ".join(argv if argv is not None else sys.argv[1:])
    write_report(args.out, args.check, rows, f"python -m bench.reliability {shown}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
