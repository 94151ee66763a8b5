import gc
import os
import subprocess
import sys
from pathlib import Path

import pytest
from hydra import compose, initialize_config_dir

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from bench.config import CONF_DIR


def run_cli(module: str, *args, timeout=600, cwd=ROOT) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONPATH": str(ROOT), "HYDRA_FULL_ERROR": "0"}
    return subprocess.run([sys.executable, "-m", module, *args], cwd=cwd, env=env,
                          capture_output=True, text=True, timeout=timeout, check=False)


def compose_cfg(*overrides):
    with initialize_config_dir(str(CONF_DIR), version_base="1.3"):
        return compose("config", overrides=list(overrides))


@pytest.fixture
def cli():
    return run_cli


@pytest.fixture(autouse=True)
def free_simulators():
    """Envs hold their simulators and renderers in reference cycles, which Python's collector
    frees only when Python objects pile up: collect after each test, so memory stays flat."""
    yield
    gc.collect()
