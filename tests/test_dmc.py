"""DMC adapter: state and pixel modes, DrQ-v2's frame stack and action repeat, render profiles."""
import numpy as np
import pytest
import torch
from torchrl.envs.utils import check_env_specs

import tasks
from tasks import TaskConfigError
from tests.conftest import compose_cfg


def dmc(*overrides):
    return compose_cfg("task=dmc/cartpole_swingup", *overrides).task


@pytest.mark.parametrize("obs,key,shape,dtype", [
    ("state", "observation", (5,), torch.float32),
    ("fixed", "pixels", (9, 84, 84), torch.uint8)])   # 3 stacked RGB frames, channels first
def test_modes_have_correct_specs(obs, key, shape, dtype):
    env = tasks.make(dmc(f"task.obs={obs}"), seed=0)
    check_env_specs(env)
    td = env.reset()
    assert td[key].shape == shape and td[key].dtype == dtype


def test_fast_profile_keeps_shape_and_dtype_and_scene():
    frames = {}
    for profile in ("default", "fast"):
        env = tasks.make(dmc("task.obs=fixed", f"task.render={profile}"), seed=0)
        frames[profile] = env.reset()["pixels"]
    assert frames["fast"].shape == frames["default"].shape
    assert frames["fast"].dtype == frames["default"].dtype
    # the scene stays recognisable: the same background and layout, only shading differs
    difference = (frames["fast"].float() - frames["default"].float()).abs().mean()
    assert difference < 20


@pytest.mark.parametrize("profile", ["default", "fast"])
def test_frames_are_the_ones_dm_control_renders(profile):
    """The env draws through one Camera kept for its life; dm_control's physics.render (the path
    of its pixels.Wrapper) builds one a frame: the same frames, step after step."""
    cfg = dmc("task.obs=fixed", f"task.render={profile}", "task.frame_stack=1")
    env = tasks.make(cfg, seed=0)
    physics = env.base_env._env.physics
    own_path = {"height": cfg.image_size, "width": cfg.image_size,
                "camera_id": tasks.dmc.camera(cfg),
                "render_flag_overrides": tasks.render.render_flag_overrides(profile)}
    step = env.reset()
    for _ in range(5):
        assert np.array_equal(step["pixels"].permute(1, 2, 0).numpy(), physics.render(**own_path))
        step = env.rand_step(step)["next"]


def test_action_repeat_sums_rewards_and_counts_steps():
    cfg = dmc()
    env = tasks.make(cfg, seed=3)
    rollout = env.rollout(1000, break_when_any_done=True)
    assert rollout.shape[0] == 1000 // cfg.action_repeat   # DMC episodes are 1000 sim steps
    assert (rollout["next", "reward"] <= cfg.action_repeat + 1e-6).all()


def test_seeded_resets_are_reproducible():
    a, b = (tasks.make(dmc(), seed=5).reset()["observation"] for _ in range(2))
    assert torch.equal(a, b)
    assert not torch.equal(a, tasks.make(dmc(), seed=6).reset()["observation"])


def test_unknown_task_names_the_valid_ones():
    with pytest.raises(TaskConfigError,
                       match="unknown DMC task 'cartpole_nope'; valid: .*cartpole_swingup"):
        tasks.check(compose_cfg("task=dmc/base", "task.name=cartpole_nope").task)


def test_any_suite_task_by_name():
    env = tasks.make(compose_cfg("task=dmc/base", "task.name=hopper_hop").task, seed=0)
    assert np.prod(env.reset()["observation"].shape) == 15


def resume_replays(task_cfg, steps_before: int, steps_after: int) -> bool:
    """Step an env `steps_before` random steps, save it, step on; a fresh env (another seed) given
    the saved state must take exactly the same `steps_after` steps, resets included."""
    env = tasks.make(task_cfg, seed=3)
    torch.manual_seed(0)
    td = env.reset()
    for _ in range(steps_before):
        td["action"] = env.action_spec.rand()
        _, td = env.step_and_maybe_reset(td)
    state, carry = env.get_state(), td.clone()
    actions = [env.action_spec.rand() for _ in range(steps_after)]

    def replay(env, td):
        transitions = []
        for action in actions:
            td["action"] = action
            transition, td = env.step_and_maybe_reset(td)
            transitions.append(transition)
        return torch.stack(transitions)
    saved = replay(env, td)
    resumed = tasks.make(task_cfg, seed=99)
    resumed.set_state(state)
    again = replay(resumed, carry)
    assert saved["next", "done"].any(), "the replayed steps should cross an episode's end"
    return all(torch.equal(saved[key], again[key]) for key in saved.keys(True, True))


@pytest.mark.parametrize("obs", ["state", "fixed"])
def test_resume_mid_episode_replays_the_same_steps(obs):
    # 500 agent steps an episode: the replay crosses the end and the next reset
    assert resume_replays(dmc(f"task.obs={obs}"), steps_before=490, steps_after=20)


def test_has_no_success_notion():
    assert not tasks.info(dmc()).has_success


@pytest.mark.parametrize("steps,repeat", [(500, 2), (30, 2), (40, 1)])
def test_an_episode_lasts_max_episode_steps_in_training_too(steps, repeat):
    """task.max_episode_steps agent steps, then truncated (not terminated); 500 x 2 is the
    suite's own 1000 simulator steps."""
    env = tasks.make(dmc(f"task.max_episode_steps={steps}", f"task.action_repeat={repeat}"),
                     seed=0)
    rollout = env.rollout(steps + 5, break_when_any_done=True)
    assert rollout.shape[0] == steps
    assert rollout["next", "truncated"][-1] and not rollout["next", "terminated"].any()
    assert not rollout["next", "done"][:-1].any()
