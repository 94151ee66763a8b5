"""SAC's CleanRL options (algos/sac.py, conf/algo/sac_cleanrl.yaml)."""
import torch
from tensordict import TensorDict
from torchrl.data import Bounded, Composite, Unbounded

import algos
from algos.sac import BoundedLogStd
from tests.conftest import compose_cfg


def _sac(algo, *overrides):
    cfg = compose_cfg("task=ur10/reach_continuous", f"algo={algo}", "algo.learning_starts=8",
                      "algo.batch_size=8", *overrides)
    spec = Composite(observation=Unbounded(shape=(3,)))
    return algos.build(cfg.algo, spec, Bounded(-1.0, 1.0, shape=(2,)))


def _batch(n=1):
    done = torch.zeros(n, 1, dtype=torch.bool)
    return TensorDict({"observation": torch.randn(n, 3), "action": torch.rand(n, 2) * 2 - 1,
                       "next": TensorDict({"observation": torch.randn(n, 3),
                                           "reward": torch.randn(n, 1), "done": done,
                                           "terminated": done.clone()}, [n])}, [n])


def test_the_log_std_head_is_squashed_into_its_bounds():
    loc, scale = BoundedLogStd(-5.0, 2.0)(torch.tensor([[0.3, -1e4, 0.0, 1e4]]))
    torch.testing.assert_close(loc, torch.tensor([[0.3, -1e4]]))
    torch.testing.assert_close(scale.log(), torch.tensor([[-1.5, 2.0]]))   # tanh(0)=0: mid-range
    assert _sac("sac_cleanrl").actor.module[0].module[-1].__class__ is BoundedLogStd


def _steps(optimizer) -> int:
    return int(next(iter(optimizer.state.values()))["step"]) if optimizer.state else 0


def test_the_actor_and_temperature_step_twice_every_second_q_step():
    sac = _sac("sac_cleanrl")
    assert sac.optimizers["qvalue"].param_groups[0]["lr"] == 1e-3
    assert sac.optimizers["alpha"].param_groups[0]["lr"] == 1e-3
    assert sac.optimizers["actor"].param_groups[0]["lr"] == 3e-4
    sac.update(_batch(7))                      # the warm-up: no update before 8 transitions
    for _ in range(5):                         # then one update per transition
        sac.update(_batch())
    q, actor, alpha = (_steps(sac.optimizers[k]) for k in ("qvalue", "actor", "alpha"))
    assert sac.updates == q == 5
    assert actor == alpha == 6                 # 2 each at updates 0, 2 and 4


def test_sb3_settings_step_every_network_once_per_update():
    sac = _sac("sac")
    sac.update(_batch(7))
    for _ in range(3):
        sac.update(_batch())
    assert {_steps(o) for o in sac.optimizers.values()} == {3}
