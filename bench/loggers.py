"""Optional mirrors of the run record to experiment trackers (TorchRL's loggers).

The run record's CSVs are always written; `logger=csv` adds nothing, `logger=wandb` or
`logger=tensorboard` also streams every scalar there.
"""
from __future__ import annotations

from pathlib import Path


class MetricLogger:
    def __init__(self, cfg, run_dir: Path, identity: dict):
        self.backend = None
        if cfg.name == "csv":
            return
        from torchrl.record.loggers import get_logger
        name = f"{identity['task']}-{identity['algo']}-seed{identity['seed']}".replace("/", "_")
        kwargs = {"project": cfg.project, "config": identity, "mode": cfg.mode} \
            if cfg.name == "wandb" else {}
        self.backend = get_logger(cfg.name, logger_name=str(run_dir / cfg.name),
                                  experiment_name=name, **kwargs)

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
