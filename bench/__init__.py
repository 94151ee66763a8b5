"""The runner, its configs and records, and what is made from them (tables, leaderboard, plots)."""
# tasks sets MUJOCO_GL (headless EGL) on import; it must come before torchrl, which every bench
# module imports and which imports mujoco: a backend is chosen once, at mujoco's first import.
import tasks  # noqa: F401
