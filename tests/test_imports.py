"""Post-processing (leaderboard, plots, tables) reads run records only: importing its modules must
not load the learning stack or any simulator, which cost tens of seconds and much memory."""
import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

POST_PROCESSING = ("bench.leaderboard", "bench.plots", "bench.reproduce")
HEAVY = ("torch", "torchrl", "tensordict", "mujoco", "dm_control", "gymnasium", "robosuite",
         "metaworld")


def test_post_processing_imports_no_learning_stack_or_simulator():
    # A fresh interpreter: in this one, other tests may have imported torch already.
    probe = (f"import json, sys\nimport {', '.join(POST_PROCESSING)}\n"
             f"print(json.dumps(sorted(set(sys.modules) & set({list(HEAVY)!r}))))")
    result = subprocess.run([sys.executable, "-c", probe], cwd=ROOT, capture_output=True,
                            text=True, timeout=120, check=False)
    assert result.returncode == 0, result.stderr
    assert json.loads(result.stdout.splitlines()[-1]) == []
