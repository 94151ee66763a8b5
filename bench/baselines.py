"""The simulator-side loops of bench.perf: each simulator's own API, Stable-Baselines3 and the
official DrQ-v2 update.

bench.perf measures ours only through the seams (`tasks.make` and the env contract, `algos.build`
and `Algorithm.act` / `update`). A baseline must bypass exactly that code, so it cannot go
through the seams: it steps MuJoCo, dm_control, gymnasium or a manipulation suite directly, or
trains SB3. This is the one bench module that imports simulators or SB3; bench.perf imports it
lazily, so that the rest of bench never pays for them.

What a baseline may share with ours is the bare simulator of a task (the models in
`tasks.ur10_model`, `tasks.kelo_model`, a manipulation suite's `Scene`: the raw API, never an
env's internals) and the render profile (`tasks.render`: a setting of the scene, which both sides
must draw alike). P2's rows draw the bare scenes' cameras under either profile: what they compare
is the renderer's cost per frame, which no env step isolates.

Every builder returns a callable doing `n` units of work (steps, frames, updates) per call.
"""
from __future__ import annotations

import sys

import numpy as np
import torch
import torch.nn.functional as F

import tasks
from tasks import render


# --- P1: the simulators' own steps -------------------------------------------------------------
def _drawn(sample, n: int) -> list:
    """`n` random actions drawn before the clock starts, as ours are (bench.perf._ours): each
    loop times its simulator's step, not its sampler."""
    return [sample() for _ in range(n)]


def ur10_poses(cfg: dict, steps: int):
    """`steps` random joint poses through the arm model: MuJoCo's forward pass with contacts."""
    from tasks.ur10_model import ArmModel
    arm = ArmModel(cfg["geometry"], tuple(cfg["held_joints"].values()))
    grids = [np.asarray(grid, dtype=np.float64) for grid in cfg["joint_grid"].values()]
    low, high = np.array([g.min() for g in grids]), np.array([g.max() for g in grids])
    rng = np.random.default_rng(0)
    angles = [low + rng.random(len(low)) * (high - low) for _ in range(steps)]

    def run():
        for q in angles:
            arm.pose(q)
    return run


def dmc_steps(cfg: dict, steps: int):
    """dm_control's own env, each action repeated `task.action_repeat` times as ours does; from
    pixels, one frame of the task's camera per agent step (and per reset), under its profile."""
    from dm_control import suite

    from tasks.dmc import TASKS
    from tasks.dmc import camera as dmc_camera
    env = suite.load(*TASKS[cfg["name"]], task_kwargs={"random": 0})
    repeat, size = int(cfg["action_repeat"]), int(cfg["image_size"])
    pixels = cfg["obs"] == "fixed"
    if pixels:
        render.apply_to_model(env.physics.model.ptr, cfg["render"], size)  # before the GL context
    camera = dmc_camera(cfg)
    flags = render.render_flag_overrides(cfg["render"])

    def observe():
        if pixels:
            env.physics.render(size, size, camera_id=camera, render_flag_overrides=flags)

    spec = env.action_spec()
    actions = _drawn(lambda: np.random.uniform(spec.minimum, spec.maximum), steps)
    env.reset()
    observe()

    def run():
        for action in actions:
            for _ in range(repeat):
                last = env.step(action).last()
                if last:
                    break
            observe()
            if last:
                env.reset()
                observe()
    return run


def gym_steps(cfg: dict, steps: int):
    import gymnasium
    env = gymnasium.make(cfg["env_id"])
    env.reset(seed=0)
    env.action_space.seed(0)
    actions = _drawn(env.action_space.sample, steps)

    def run():
        for action in actions:
            _, _, terminated, truncated, _ = env.step(action)
            if terminated or truncated:
                env.reset()
    return run


def kelo_steps(cfg: dict, steps: int):
    """MuJoCo's own stepping of the robot model (an agent step is `control_frequency` physics
    steps of 1 ms), from the robot's home pose."""
    import mujoco

    from tasks.kelo_model import Robot
    # The navigation tasks drive on an empty floor; the others have the table (tasks/kelo_fr3.py).
    robot = Robot(cfg, with_table=not cfg["name"].startswith("navigation"))
    robot.reset(np.zeros(2), 0.0)
    model, data, substeps = robot.model, robot.data, robot.substeps

    def run():
        for _ in range(steps):
            mujoco.mj_step(model, data, nstep=substeps)
    return run


def manipulation_scene(family: str, cfg: dict):
    """The bare simulator of a manipulation task: its suite's `Scene`, reset."""
    module = tasks.family_module(family)
    if family == "metaworld":
        scene = module.MetaWorldScene(cfg)
    elif family == "kitchen":
        scene = module.KitchenScene(cfg)
    else:
        scene_class = module.ObstructedScene if family == "obstructed" else module.RobosuiteScene
        scene = scene_class(cfg, *module.make_args(cfg["name"]))
    scene.reset(0)
    return scene


def manipulation_steps(family: str, cfg: dict, steps: int) -> tuple[str, object]:
    """(the baseline's name, its loop): the suite's own env step with random actions. Kitchen's
    own is upstream FrankaKitchen-v1's joint-velocity step: ours adds the end-effector IK."""
    if family == "kitchen":
        import gymnasium
        import gymnasium_robotics
        gymnasium.register_envs(gymnasium_robotics)   # FrankaKitchen-v1
        env = gymnasium.make("FrankaKitchen-v1", disable_env_checker=True, max_episode_steps=10**9)
        env.reset(seed=0)
        sample, step, name = env.action_space.sample, env.step, "gymnasium-robotics env.step"
    elif family == "metaworld":
        suite_env = manipulation_scene(family, cfg).env

        def step(action):   # Meta-World raises on a step past its 500-step limit: reset there
            if suite_env.step(action)[3]:
                suite_env.reset()
        sample, name = suite_env.action_space.sample, "Meta-World env.step"
    else:
        scene = manipulation_scene(family, cfg)
        low, high = scene.action_low, scene.action_high
        sample, step = (lambda: np.random.uniform(low, high)), scene.env.step
        name = "robosuite env.step"
    actions = _drawn(sample, steps)

    def run():
        for action in actions:
            step(action)
    return name, run


# --- P2: render profiles on the bare scenes ----------------------------------------------------
def dmc_camera_draws(name: str, frames: int, size: int = 84) -> list[dict]:
    """Per camera of a DMC task, {profile: a loop drawing `frames` frames}: one scene per profile,
    since a profile edits the model."""
    from dm_control import suite
    domain, task = name.split("_", 1)
    physics = {}
    for profile in render.PROFILES:
        env = suite.load(domain, task, task_kwargs={"random": 0})
        render.apply_to_model(env.physics.model.ptr, profile, size)  # before the GL context
        env.reset()
        physics[profile] = env.physics

    def draw(profile, camera):
        flags = render.render_flag_overrides(profile)
        return lambda: [physics[profile].render(size, size, camera_id=camera,
                                                render_flag_overrides=flags)
                        for _ in range(frames)]
    return [{profile: draw(profile, camera) for profile in render.PROFILES}
            for camera in range(physics["default"].model.ncam)]


def manipulation_camera_draws(family: str, cfg: dict, cameras, frames: int,
                              size: int = 84) -> dict:
    """{camera: {profile: a loop drawing `frames` frames}} through `tasks.render.Cameras`, the
    renderer of every manipulation task, on the task's bare scene (one per profile)."""
    rigs = {}
    for profile in render.PROFILES:
        scene = manipulation_scene(family, cfg)
        rigs[profile] = render.Cameras(scene.model, scene.data, list(cameras), size, profile)

    def draw(rig, camera):
        return lambda: [rig.rgb(camera) for _ in range(frames)]
    return {camera: {profile: draw(rig, camera) for profile, rig in rigs.items()}
            for camera in cameras}


# --- P3: learners ------------------------------------------------------------------------------
def _sb3(name: str):
    try:
        import stable_baselines3
    except ImportError:
        print(f"P3 {name}: stable-baselines3 not installed (pip install -e '.[bench]'); row "
              "skipped", file=sys.stderr)
        return None
    return stable_baselines3


def _sb3_training(sb3, learning_starts: int):
    from stable_baselines3.common.logger import Logger
    # the logger SB3 makes itself writes nothing at verbose=0 but leaves an empty
    # /tmp/SB3-<time> folder at every learn(): one with no outputs makes none
    sb3.set_logger(Logger(folder=None, output_formats=[]))
    sb3.learn(learning_starts + 1)   # fill its buffer, so the timed part is steady training
    return lambda n: sb3.learn(n, reset_num_timesteps=False)


def sb3_sac(env_id: str, learning_starts: int):
    """(SB3's version, train(n)) for SB3's SAC with the settings ours runs under in P3 (1 update
    per step, batch 256, 256x256 nets), its buffer filled past `learning_starts`; None without
    SB3 (the `bench` extra)."""
    stable_baselines3 = _sb3("SAC")
    if stable_baselines3 is None:
        return None
    import gymnasium
    sb3 = stable_baselines3.SAC("MlpPolicy", gymnasium.make(env_id), batch_size=256,
                                learning_starts=learning_starts, train_freq=1, gradient_steps=1,
                                policy_kwargs={"net_arch": [256, 256]}, seed=0, device="cpu",
                                verbose=0)
    return stable_baselines3.__version__, _sb3_training(sb3, learning_starts)


def sb3_ppo(env_id: str, cfg):
    """(SB3's version, train(n)) for SB3's PPO with our PPO's settings `cfg`."""
    stable_baselines3 = _sb3("PPO")
    if stable_baselines3 is None:
        return None
    import gymnasium
    sb3 = stable_baselines3.PPO(
        "MlpPolicy", gymnasium.make(env_id), learning_rate=float(cfg.lr),
        n_steps=int(cfg.frames_per_batch), batch_size=int(cfg.minibatch_size),
        n_epochs=int(cfg.epochs), gamma=float(cfg.gamma), gae_lambda=float(cfg.gae_lambda),
        clip_range=float(cfg.clip_epsilon), ent_coef=float(cfg.entropy_coeff),
        vf_coef=float(cfg.value_coeff), max_grad_norm=float(cfg.max_grad_norm),
        policy_kwargs={"net_arch": list(cfg.hidden),
                       "activation_fn": getattr(torch.nn, cfg.activation)},
        seed=0, device="cpu", verbose=0)
    return stable_baselines3.__version__, _sb3_training(sb3, 0)


def gymnasium_view(env):
    """A TorchRL env with one flat observation and one discrete action, as a gymnasium.Env: how
    SB3 trains on exactly our task."""
    import gymnasium

    class View(gymnasium.Env):
        observation_space = gymnasium.spaces.Box(
            -np.inf, np.inf, env.observation_spec["observation"].shape, np.float32)
        action_space = gymnasium.spaces.Discrete(int(env.action_spec.space.n))

        def reset(self, *, seed=None, options=None):
            self.td = env.reset()
            return self.td["observation"].numpy(), {}

        def step(self, action):
            self.td["action"] = torch.as_tensor(int(action))
            out = env.step(self.td)["next"]
            self.td = out
            return (out["observation"].numpy(), float(out["reward"]), bool(out["terminated"]),
                    bool(out["truncated"]), {})
    return View()


def sb3_dqn(env, cfg, learning_starts: int):
    """(SB3's version, train(n)) for SB3's DQN on `env` (ours, through `gymnasium_view`) with our
    DQN's settings `cfg`: network, batch, replay, learning starts, Polyak target, gradient clip,
    one update per step."""
    stable_baselines3 = _sb3("DQN")
    if stable_baselines3 is None:
        return None
    sb3 = stable_baselines3.DQN(
        "MlpPolicy", gymnasium_view(env), learning_rate=float(cfg.lr),
        buffer_size=int(cfg.buffer_size), learning_starts=learning_starts,
        batch_size=int(cfg.batch_size), tau=float(cfg.target_update), gamma=float(cfg.gamma),
        train_freq=1, gradient_steps=1, target_update_interval=1,
        max_grad_norm=float(cfg.grad_clip), policy_kwargs={"net_arch": list(cfg.hidden)},
        seed=0, device="cpu", verbose=0)
    return stable_baselines3.__version__, _sb3_training(sb3, learning_starts)


def official_random_shift(x: torch.Tensor, pad: int) -> torch.Tensor:
    """The official RandomShiftsAug: float replicate-pad, then grid_sample at integer shifts."""
    n, _, h, _ = x.size()   # square frames, as the official code assumes
    x = F.pad(x, (pad,) * 4, mode="replicate")
    eps = 1.0 / (h + 2 * pad)
    arange = torch.linspace(-1.0 + eps, 1.0 - eps, h + 2 * pad, device=x.device)[:h]
    arange = arange.unsqueeze(0).repeat(h, 1).unsqueeze(2)
    base_grid = torch.cat([arange, arange.transpose(1, 0)], dim=2).unsqueeze(0).repeat(n, 1, 1, 1)
    shift = torch.randint(0, 2 * pad + 1, size=(n, 1, 1, 2), device=x.device).float()
    return F.grid_sample(x, base_grid + shift * 2.0 / (h + 2 * pad), padding_mode="zeros",
                         align_corners=False)


def official_drqv2_update(batch: tuple, action_dim: int, device, *, feature_dim: int = 50,
                          hidden_dim: int = 1024, lr: float = 1e-4, tau: float = 0.01,
                          pad: int = 4, stddev: float = 0.2, stddev_clip: float = 0.3):
    """A loop of `n` updates of the official DrQ-v2 agent (facebookresearch/drqv2, drqv2.py) on
    `batch` = (obs uint8, action, reward, discount, next_obs), in fp32: frames shifted as floats
    through grid_sample, normalised as obs / 255 - 0.5, then its encoder, actor and twin critic."""
    nn = torch.nn
    obs, action, reward, discount, next_obs = batch
    obs, next_obs = obs.to(device), next_obs.to(device)   # uint8 frames
    action, reward, discount = (x.to(device, torch.float32) for x in (action, reward, discount))
    channels, size = obs.shape[1], obs.shape[-1]
    convs = [nn.Conv2d(channels, 32, 3, stride=2)] + [nn.Conv2d(32, 32, 3) for _ in range(3)]
    encoder = nn.Sequential(*[layer for conv in convs for layer in (conv, nn.ReLU())]).to(device)
    repr_dim = 32 * ((size - 3) // 2 + 1 - 6) ** 2

    def trunk():
        return nn.Sequential(nn.Linear(repr_dim, feature_dim), nn.LayerNorm(feature_dim), nn.Tanh())

    def mlp(inputs, outputs):
        return nn.Sequential(nn.Linear(inputs, hidden_dim), nn.ReLU(),
                             nn.Linear(hidden_dim, hidden_dim), nn.ReLU(),
                             nn.Linear(hidden_dim, outputs))

    def critic_net():
        return nn.ModuleDict({"trunk": trunk(), "q1": mlp(feature_dim + action_dim, 1),
                              "q2": mlp(feature_dim + action_dim, 1)}).to(device)
    actor = nn.ModuleDict({"trunk": trunk(), "policy": mlp(feature_dim, action_dim)}).to(device)
    critic, critic_target = critic_net(), critic_net()
    critic_target.load_state_dict(critic.state_dict())
    optimizers = [torch.optim.Adam(net.parameters(), lr=lr) for net in (encoder, actor, critic)]
    encoder_opt, actor_opt, critic_opt = optimizers

    def encode(frames):
        return encoder(official_random_shift(frames.float(), pad) / 255.0 - 0.5).flatten(1)

    def policy(features):   # the official TruncatedNormal's sample(clip)
        mu = torch.tanh(actor["policy"](actor["trunk"](features)))
        noise = (torch.randn_like(mu) * stddev).clamp(-stddev_clip, stddev_clip)
        return (mu + noise).clamp(-1.0, 1.0)

    def q_values(net, features, actions):
        h = torch.cat([net["trunk"](features), actions], dim=-1)
        return net["q1"](h), net["q2"](h)

    def update():
        features = encode(obs)
        with torch.no_grad():
            next_features = encode(next_obs)
            target_q = reward + discount * torch.min(
                *q_values(critic_target, next_features, policy(next_features)))
        q1, q2 = q_values(critic, features, action)
        critic_loss = F.mse_loss(q1, target_q) + F.mse_loss(q2, target_q)
        encoder_opt.zero_grad(set_to_none=True)
        critic_opt.zero_grad(set_to_none=True)
        critic_loss.backward()
        critic_opt.step()
        encoder_opt.step()
        detached = features.detach()
        actor_loss = -torch.min(*q_values(critic, detached, policy(detached))).mean()
        actor_opt.zero_grad(set_to_none=True)
        actor_loss.backward()
        actor_opt.step()
        with torch.no_grad():
            for param, target in zip(critic.parameters(), critic_target.parameters()):
                target.data.lerp_(param.data, tau)

    return lambda n: [update() for _ in range(n)]
