"""Optional mirrors of the run record to experiment trackers (TorchRL's loggers).

The run record's CSVs are always written; `logger=csv` adds nothing, `logger=wandb` or
`logger=tensorboard` also streams every scalar there, into the run folder.
"""
from __future__ import annotations

import secrets
from pathlib import Path

from bench.record import atomic_write


def _wandb_run_id(folder: Path) -> str:
    """One W&B run per run folder: a resumed run goes on logging into the run it started."""
    path = folder / "run_id"
    if not path.exists():
        atomic_write(path, secrets.token_hex(8))
    return path.read_text().strip()


class MetricLogger:
    def __init__(self, cfg, run_dir: Path, identity: dict):
        self.backend = None
        if cfg.name == "csv":
            return
        from torchrl.record.loggers import get_logger
        folder = run_dir / cfg.name
        name = f"{identity['task']}-{identity['algo']}-seed{identity['seed']}".replace("/", "_")
        # get_logger hands W&B only what comes in `wandb_kwargs`
        kwargs = {"wandb_kwargs": {"project": cfg.project, "config": identity, "mode": cfg.mode,
                                   "id": _wandb_run_id(folder), "log_env_packages": False}} \
            if cfg.name == "wandb" else {}
        self.backend = get_logger(cfg.name, logger_name=str(folder), experiment_name=name,
                                  **kwargs)

    def log(self, prefix: str, scalars: dict, step: int) -> None:
        if self.backend is None:
            return
        for key, value in scalars.items():
            if isinstance(value, (int, float)):
                self.backend.log_scalar(f"{prefix}/{key}", float(value), step=step)

    def close(self) -> None:
        finish = getattr(getattr(self.backend, "experiment", None), "finish", None)
        if callable(finish):
            finish()
