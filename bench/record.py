"""The run record: the one format every tool reads (DESIGN.md, "Run record").

    config.yaml   fully resolved config
    eval.csv      one row per evaluation
    train.csv     training scalars
    summary.json  status, final metrics, totals, versions, machine, git commit, error
    checkpoint/   what resume needs

Every file is written whole to a temporary name and renamed over the old one, so a killed run
leaves either the previous version or the new one, never half a file.
"""
from __future__ import annotations

import csv
import io
import json
import os
import platform
import secrets
import subprocess
from pathlib import Path

EVAL_COLUMNS = ("frames", "env_steps", "updates", "episodes", "wall_s", "return_mean", "return_std",
                "success_rate", "ep_len_mean", "n_episodes")
# per-step positions of the final evaluation (and, where a task asks, of the first episode of
# every evaluation), where a task has them
TRAJECTORIES = "trajectories.csv"
RECORD_FILES = ("config.yaml", "eval.csv", "train.csv", "summary.json", TRAJECTORIES)
CHECKPOINT = Path("checkpoint") / "state.pt"


def _create_beside(path: Path) -> tuple[int, Path]:
    """A new, empty temporary file next to `path`, opened for writing. Mode 0666 less the umask,
    which the kernel applies (mkstemp's 0600 would hide records, which are for sharing)."""
    while True:
        tmp = path.parent / f".{path.name}.{secrets.token_hex(4)}"
        try:
            return os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666), tmp
        except FileExistsError:
            continue


def atomic_write(path: Path, data: bytes | str) -> None:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = _create_beside(path)
    try:
        with os.fdopen(fd, "wb") as handle:
            handle.write(data.encode() if isinstance(data, str) else data)
            handle.flush()
            os.fsync(handle.fileno())
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def rows_to_csv(rows: list[dict], leading: tuple[str, ...] = ()) -> str:
    columns = list(leading) + sorted({k for row in rows for k in row} - set(leading))
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=columns, lineterminator="\n")
    writer.writeheader()
    writer.writerows(rows)
    return buffer.getvalue()


def stack_versions() -> dict[str, str]:
    from importlib.metadata import PackageNotFoundError, version
    versions = {"python": platform.python_version()}
    for package in ("torch", "torchrl", "tensordict", "numpy", "mujoco", "hydra-core", "rliable"):
        try:
            versions[package] = version(package)
        except PackageNotFoundError:
            pass
    return versions


# Environment variables that pin the CPU kernels torch, MKL, oneDNN and numpy pick at run time.
# Unpinned, each picks by the processor, and the pick moves a seeded run's last digits: on this
# project's AVX2 EPYC, ATEN_CPU_CAPABILITY=default or MKL_CBWR=COMPATIBLE each moved a seeded KELO
# PPO run's first evaluation return in its 8th digit and its training from the first update.
KERNEL_PINS = ("ATEN_CPU_CAPABILITY", "MKL_CBWR", "ONEDNN_MAX_CPU_ISA", "NPY_DISABLE_CPU_FEATURES")


def machine() -> dict[str, str]:
    """Besides the code, the seed and `threads`, what decides a CPU run's numbers bit for bit: the
    processor and the kernel paths picked on it (a record replays where all of these agree)."""
    import torch
    try:
        cpu = next(line.split(":", 1)[1].strip()
                   for line in Path("/proc/cpuinfo").read_text().splitlines()
                   if line.startswith("model name"))
    except (OSError, StopIteration):   # not Linux, or no model name (e.g. some ARM kernels)
        cpu = platform.processor() or platform.machine()
    return {"cpu": cpu, "torch_cpu_capability": torch.backends.cpu.get_cpu_capability(),
            **{name: os.environ[name] for name in KERNEL_PINS if name in os.environ}}


def git_commit() -> str | None:
    try:
        out = subprocess.run(["git", "rev-parse", "HEAD"], capture_output=True, text=True,
                             timeout=5, check=False, cwd=Path(__file__).resolve().parent)
        return out.stdout.strip() or None
    except (OSError, subprocess.SubprocessError):
        return None


class RunRecord:
    def __init__(self, run_dir: Path):
        self.dir = Path(run_dir)
        self.eval_rows: list[dict] = []
        self.train_rows: list[dict] = []
        self.trace_rows: list[dict] = []
        self.commit = git_commit()  # the code that runs, read at the start, not when it ends

    # ---------------------------------------------------------------------------- reading
    @property
    def summary(self) -> dict | None:
        path = self.dir / "summary.json"
        return json.loads(path.read_text()) if path.exists() else None

    def load_checkpoint(self) -> dict | None:
        import torch  # here, not at the top: the post-processing tools import this module
        path = self.dir / CHECKPOINT
        return torch.load(path, weights_only=False) if path.exists() else None

    # ---------------------------------------------------------------------------- writing
    def write_config(self, config_yaml: str) -> None:
        atomic_write(self.dir / "config.yaml", config_yaml)

    def flush_tables(self) -> None:
        atomic_write(self.dir / "eval.csv", rows_to_csv(self.eval_rows, EVAL_COLUMNS))
        atomic_write(self.dir / "train.csv", rows_to_csv(self.train_rows, ("env_steps", "updates")))

    def save_checkpoint(self, state: dict) -> None:
        # The tables travel inside the checkpoint: a resumed run restores them from the same
        # instant as the learner, so a crash between the two writes cannot duplicate a row.
        import torch
        buffer = io.BytesIO()
        torch.save({**state, "eval_rows": self.eval_rows, "train_rows": self.train_rows,
                    "trace_rows": self.trace_rows}, buffer)
        atomic_write(self.dir / CHECKPOINT, buffer.getvalue())

    def restore_tables(self, checkpoint: dict) -> None:
        self.eval_rows = list(checkpoint["eval_rows"])
        self.train_rows = list(checkpoint["train_rows"])
        self.trace_rows = list(checkpoint.get("trace_rows", []))   # older checkpoints: none

    def write_summary(self, **fields) -> None:
        summary = {**fields, "versions": stack_versions(), "machine": machine(),
                   "git_commit": self.commit}
        atomic_write(self.dir / "summary.json", json.dumps(summary, indent=2, default=float) + "\n")
