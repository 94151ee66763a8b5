"""Plan-Seq-Learn (tasks/psl/): the Plan module (plan.py, its LLM client llm.py), Sequencing
(perception.py, planning.py, sequencing.py), the per-suite plans and scenes (plans.py) and the
PSL env (env.py)."""
from tasks import TaskConfigError


class PlanError(TaskConfigError):
    """A plan that cannot be made or used; a TaskConfigError so the CLI prints one line, exit 2."""


def one_line(text) -> str:
    return " ".join(str(text).split())
