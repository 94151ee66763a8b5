"""Bad input: one clear line naming the valid choices, exit code 2, no traceback, no run folder."""
from pathlib import Path

import pytest

from bench.config import options
from bench.reliability import BAD_INPUTS, check_input
from tests.conftest import _run_interpreter, run_cli

CASES = {
    "task=nope": f"unknown task 'nope'; valid: {', '.join(options('task'))}",
    "algo=nope":
        "unknown algo 'nope'; valid: dqn, drqv2, hrl_joint, hrl_pretrained, ppo, ppo_cleanrl, "
        "ppo_linear, psl_chain, qlearning, random, sac, sac_cleanrl, saycan",
    "budget=nope": "unknown budget 'nope'; valid: cpu, paper, smoke",
    "seed=abc": "seed must be an integer >= 0, got 'abc'",
    "seed=1 seed=2": "seed is given twice (1 and 2); give it once",
    # algorithm settings: types and ranges, before anything is written
    "algo.lr=-0.1": "algo.lr must be a number > 0, got -0.1",
    "algo.lr=abc": "algo.lr must be a number > 0, got 'abc'",
    "algo.lr=nan": "algo.lr must be a number > 0, got nan",
    "algo.lr=inf": "algo.lr must be a number > 0, got inf",
    "algo.batch_size=0": "algo.batch_size must be an integer >= 1, got 0",
    "algo.batch_size=-5": "algo.batch_size must be an integer >= 1, got -5",
    "algo.hidden=abc": "algo.hidden must be a list of integers >= 1, got 'abc'",
    "algo.gamma=1.5": "algo.gamma must be a number in (0, 1], got 1.5",
    "algo.gamma=-1": "algo.gamma must be a number in (0, 1], got -1",
    "algo.eps_decay=2": "algo.eps_decay must be a number in (0, 1], got 2",
    "task=dmc/cartpole_balance task.obs=fixed algo=drqv2 task.image_size=0":
        "task.image_size must be an integer >= 16, got 0",
    "algo=hrl_joint task=kelo/whole_body algo.high.lr=0":
        "algo.high.lr must be a number > 0, got 0",
    "algo.lr_typo=1":
        "unknown key algo.lr_typo; valid keys here: batch_size, buffer_size, double_dqn, "
        "eps_decay, eps_init, eps_min, gamma, grad_clip, hidden, learning_starts_batches, lr, "
        "name, target_update, updates_per_step (add a new one with +algo.lr_typo=...)",
    "budget.total_steps=-5": "budget.total_steps must be an integer >= 1, got -5",
    "task.obs=pixels": "task ur10/reach_fixed has no obs mode 'pixels'; valid: state",
    "task.control=joystick":
        "task ur10/reach_fixed has no control 'joystick'; valid: grid, continuous",
    "task=dmc/cartpole_swingup task.obs=wrist":
        "task dmc/cartpole_swingup has no obs mode 'wrist'; valid: state, fixed",
    "task=dmc/cartpole_swingup task.obs=fixed task.camera_id=7":
        "task dmc/cartpole_swingup has no camera 7; valid: 0, 1",
    "task=dmc/cartpole_swingup task.obs=fixed task.depth=true":
        "task dmc/cartpole_swingup has no depth channel: its camera gives RGB only; valid: "
        "task.depth=false",
    "task=dmc/base task.name=cartpole_spin": "unknown DMC task 'cartpole_spin'; valid: "
        + ", ".join(sorted(__import__("tasks.dmc").dmc.TASKS)),
    "algo=dqn num_envs=2":
        "algo=dqn learns from one env; num_envs=2 works with: ppo, ppo_cleanrl, ppo_linear, "
        "random, sac, sac_cleanrl",
    "task=kelo/navigation task.base_control=wheels":
        "task.base_control='wheels' is not one of passive, active4, active8",
    "task=kelo/manipulation task.base_control=active8":
        "kelo/manipulation drives the base by twist only: task.base_control must be passive "
        "(active wheel control is a navigation setting, Table IV)",
    "task=kelo/whole_body algo=hrl_pretrained": "algo.nav_run must be the folder of a run on "
        "kelo/navigation (with config.yaml and a checkpoint); None is not",
    "task=kelo/navigation algo=hrl_joint":
        "algo=hrl_joint cannot run task=kelo/navigation: it needs a task with levels: "
        "per-level observations, rewards and actions (obs_high, obs_nav, obs_man, reward_nav, "
        "reward_man, action_nav, action_man, level missing); valid algos for this task: "
        "ppo, ppo_cleanrl, ppo_linear, random, sac, sac_cleanrl",
    "task=robosuite/base task.name=lift_cube": "unknown robosuite task 'lift_cube'; valid: "
        + ", ".join(__import__("tasks.robosuite").robosuite.TASKS),
    "task=metaworld/base task.name=assembley": "unknown Meta-World task 'assembley'; valid: "
        + ", ".join(__import__("tasks.metaworld").metaworld.TASKS),
    "task=kitchen/base task.name=ms6": "unknown kitchen task 'ms6'; valid: "
        + ", ".join(__import__("tasks.kitchen").kitchen.TASKS),
    "task=obstructed/base task.name=reach":
        "unknown obstructed task 'reach'; valid: lift, push, assembly",
    "task=robosuite/lift task.obs=depth":
        "task robosuite/lift has no obs mode 'depth'; valid: state, wrist, fixed, wrist+fixed, "
        "local_state",
    "task=kitchen/microwave task.obs=fixed task.fixed_cameras=[agentview]":
        "task kitchen/microwave has no camera 'agentview'; valid: wrist, overview, "
        "overview_right, left_cap, right_cap",
    "task=robosuite/pick_place_can task.method=psl task.fixed_cameras=[agentview,sideview]":
        "task robosuite/pick_place_can has no camera 'sideview'; valid: robot0_eye_in_hand, "
        "robot0_robotview, frontview, birdview, agentview",
    "task=metaworld/hammer task.obs=wrist task.wrist_camera=eye":
        "task metaworld/hammer has no camera 'eye'; valid: gripperPOV, corner, corner2, corner3, "
        "corner4, topview, behindGripper",
    "task=robosuite/door task.obs=fixed task.depth=true task.fixed_cameras=[robot0_eye_in_hand]":
        "task robosuite/door: 'robot0_eye_in_hand' is the wrist camera, which moves and gives no "
        "depth/segmentation; valid fixed cameras: robot0_robotview, frontview, birdview, "
        "agentview, sideview",
    "task=obstructed/lift task.segmentation=true":
        "task obstructed/lift: depth and segmentation come with pixels; valid with them: "
        "task.obs=wrist|fixed|wrist+fixed",
    # Plan-Seq-Learn (task.method=psl) and its baseline
    "task=robosuite/lift task.method=psl plan.source=oracle":
        "unknown plan.source 'oracle'; valid: cached, llm",
    "task=robosuite/lift task.method=psl psl.stage_horizon=0":
        "psl.stage_horizon must be an integer >= 1, got 0",
    "task=robosuite/lift task.method=psl seq.mode=fly":
        "unknown seq.mode 'fly'; valid: teleport, plan",
    "task=robosuite/lift task.method=e2e2": "unknown task.method 'e2e2'; valid: e2e, psl",
    "task=robosuite/lift task.obs=local_state":
        ("task robosuite/lift: task.obs=local_state is PSL's local observation; valid with "
         "task.method=e2e: state, wrist, fixed, wrist+fixed"),
    "task=robosuite/lift algo=saycan":
        ("algo=saycan cannot run task=robosuite/lift: it scripts skills over PSL's estimates; "
         "run it with task.method=psl (and plan.prompt=skills); valid algos for this task: "
         "ppo, ppo_cleanrl, ppo_linear, random, sac, sac_cleanrl"),
    "task=gym/base task.env_id=HalfCheetah-v9": "unknown gymnasium env 'HalfCheetah-v9'; valid "
        "MuJoCo ids: " + ", ".join(__import__("tasks.gym").gym.mujoco_env_ids()),
}


@pytest.mark.parametrize("algo,reason", [
    ("qlearning",
     "a Q-table needs a discrete state (`state_index`), which the task does not provide"),
    ("dqn", "it needs one discrete action; this task's actions are continuous, shape (4,)"),
    ("drqv2", ("it learns from pixels (`pixels`, frames stacked on channels); use task.obs=fixed "
               "or another pixel mode"))])
def test_algorithm_that_cannot_act_in_the_task(tmp_path, algo, reason):
    run_dir = tmp_path / "run"
    result = run_cli("bench.train", "task=ur10/reach_continuous", f"algo={algo}",
                     f"hydra.run.dir={run_dir}")
    assert result.returncode == 2
    assert result.stderr.strip().splitlines() == [
        (f"error: algo={algo} cannot run task=ur10/reach_continuous: {reason}; "
         "valid algos for this task: ppo, ppo_cleanrl, ppo_linear, random, sac, sac_cleanrl")]
    assert not run_dir.exists()


@pytest.mark.parametrize("override", list(CASES))
def test_bad_input_is_one_line_and_exit_2(tmp_path, override):
    run_dir = tmp_path / "run"
    result = run_cli("bench.train", *override.split(), f"hydra.run.dir={run_dir}")
    assert result.returncode == 2
    lines = result.stderr.strip().splitlines()
    assert lines == [f"error: {CASES[override]}"], result.stderr
    assert "Traceback" not in result.stdout
    assert not run_dir.exists()


def test_bad_value_in_a_sweep_starts_no_run(tmp_path):
    result = run_cli("bench.train", "-m", "seed=0,x", "budget=smoke",
                     f"hydra.sweep.dir={tmp_path / 's'}")
    assert result.returncode == 2
    assert result.stderr.strip() == "error: seed must be an integer >= 0, got 'x'"
    assert not (tmp_path / "s").exists()


def test_a_folder_holding_another_config_is_not_resumed(tmp_path):
    run_dir = tmp_path / "run"
    assert run_cli("bench.train", "budget=smoke", "progress=false",
                   f"hydra.run.dir={run_dir}").returncode == 0
    before = (run_dir / "eval.csv").read_text()
    result = run_cli("bench.train", "budget=smoke", "algo.lr=0.5", f"hydra.run.dir={run_dir}")
    assert result.returncode == 2
    assert "holds a run with a different config (algo.lr)" in result.stderr
    assert (run_dir / "eval.csv").read_text() == before


def test_a_run_saved_before_an_option_existed_resumes_at_its_default_only(tmp_path):
    from omegaconf import OmegaConf
    run_dir = tmp_path / "run"
    command = ("bench.train", "budget=smoke", "progress=false", f"hydra.run.dir={run_dir}")
    assert run_cli(*command).returncode == 0
    before = (run_dir / "eval.csv").read_text()
    saved = OmegaConf.load(run_dir / "config.yaml")
    del saved.algo["lr"]   # as if algo.lr had been added to the code after this run started
    (run_dir / "config.yaml").write_text(OmegaConf.to_yaml(saved))
    result = run_cli(*command)
    assert result.returncode == 0, result.stderr
    assert f"note: {run_dir} was started before algo.lr existed" in result.stderr
    assert (run_dir / "eval.csv").read_text() == before
    (run_dir / "config.yaml").write_text(OmegaConf.to_yaml(saved))
    result = run_cli(*command, "algo.lr=0.5")   # not its default: another run
    assert result.returncode == 2
    assert "holds a run with a different config (algo.lr)" in result.stderr


def test_incompatible_algorithm_is_rejected():
    from torchrl.data import Bounded, Categorical, Composite, Unbounded

    import algos
    obs = Composite(observation=Unbounded(shape=(3,)))
    continuous = Bounded(-1, 1, shape=(2,))
    assert "state_index" in algos.module("qlearning").incompatibility(obs, continuous)
    assert "one discrete action" in algos.module("dqn").incompatibility(obs, continuous)
    assert algos.module("random").incompatibility(obs, continuous) is None
    assert algos.module("sac").incompatibility(obs, continuous) is None
    assert "continuous" in algos.module("sac").incompatibility(obs, Categorical(4))
    assert algos.module("ppo").incompatibility(obs, Categorical(4)) is None


@pytest.mark.parametrize("where", ["under_a_file", "a_file", "under_proc"])
def test_an_unusable_run_folder_is_one_line_and_exit_2(tmp_path, where):
    blocker = tmp_path / "a_file"
    blocker.write_text("")
    folder = {"under_a_file": blocker / "run", "a_file": blocker,
              "under_proc": Path("/proc/reprobench_run")}[where]
    result = run_cli("bench.train", "budget=smoke", f"hydra.run.dir={folder}")
    assert result.returncode == 2 and "Traceback" not in result.stdout + result.stderr
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(f"error: hydra.run.dir={folder} cannot be used")


def test_a_renderer_that_cannot_open_names_the_gl_backend_and_what_to_try(monkeypatch):
    import mujoco

    from tasks import render

    def no_context(*args, **kwargs):
        raise RuntimeError("gladLoadGL error\nmore detail")

    monkeypatch.setattr(render.mujoco, "Renderer", no_context)
    render.check_gl.cache_clear()   # an earlier test in this process may have probed GL
    monkeypatch.setenv("MUJOCO_GL", "egl")
    model = mujoco.MjModel.from_xml_string(
        "<mujoco><worldbody><camera name='c'/><geom size='.1'/></worldbody></mujoco>")
    with pytest.raises(render.RenderError) as raised:
        render.Cameras(model, mujoco.MjData(model), ["c"], 32, "fast")
    message = str(raised.value)
    assert "\n" not in message and "MUJOCO_GL=egl (gladLoadGL error)" in message
    assert "MUJOCO_GL=osmesa" in message and "resume" in message


def test_a_renderer_that_cannot_open_before_a_run_is_one_line(monkeypatch, tmp_path):
    # checking a pixel task builds it, and with it its renderer: before anything is written
    from tasks import render

    def no_context(*args, **kwargs):
        raise RuntimeError("gladLoadGL error")

    monkeypatch.setattr(render.mujoco, "Renderer", no_context)   # run_cli forks this process
    render.check_gl.cache_clear()
    result = run_cli("bench.train", "task=obstructed/push", "task.obs=wrist+fixed",
                     "task.image_size=48", "algo=drqv2", "budget=smoke",
                     f"hydra.run.dir={tmp_path / 'run'}")
    assert result.returncode == 1, result.stderr
    assert len(result.stderr.strip().splitlines()) == 1 and "MUJOCO_GL" in result.stderr
    assert not (tmp_path / "run").exists()


# bench.reliability's list of bad inputs (measured through fresh interpreters by
# `python -m bench.reliability inputs`), here through forks of the test process
def _forked(module, args, cwd, env):
    if env:   # an environment variable read when the suite is first imported: a new interpreter
        return _run_interpreter(module, args, 600, cwd)
    return run_cli(module, *args)


@pytest.fixture(scope="module")
def good_records(tmp_path_factory):
    from bench.reliability import good_records
    folder = tmp_path_factory.mktemp("good_records")
    good_records(folder, run=lambda module, args, cwd: run_cli(module, *args))
    return folder


@pytest.mark.extended
@pytest.mark.parametrize("case", BAD_INPUTS, ids=lambda c: " ".join((*c.args, c.expect))[:90])
def test_every_bad_input_of_the_reliability_list_is_handled_cleanly(tmp_path, good_records,
                                                                     case, monkeypatch):
    for key, value in case.env:
        monkeypatch.setenv(key, value)
    row = check_input(case, tmp_path / "case", good_records, run=_forked)
    assert row["clean"], row
