"""SAC (algos/sac.py): its loss against TorchRL's SACLoss, and its options (CleanRL's, the
critic's LayerNorm)."""
import pytest
import torch
from tensordict import TensorDict
from torchrl.data import Bounded, Composite, Unbounded

import algos
from algos import TanhGaussian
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
    assert _sac("sac_cleanrl").policy_net[-1].__class__ is BoundedLogStd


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


def _sacloss_beside(sac):
    """TorchRL's SACLoss around `sac`'s own networks and parameters, as algos/sac.py used it."""
    from tensordict.nn import InteractionType, TensorDictModule
    from torchrl.modules import ProbabilisticActor, TanhNormal, ValueOperator
    from torchrl.objectives import SACLoss
    spec = sac.action_spec
    actor = ProbabilisticActor(
        TensorDictModule(sac.policy_net, in_keys=["observation"], out_keys=["loc", "scale"]),
        in_keys=["loc", "scale"], spec=spec, distribution_class=TanhNormal,
        distribution_kwargs={"low": spec.space.low, "high": spec.space.high},
        default_interaction_type=InteractionType.RANDOM)
    loss = SACLoss(actor, ValueOperator(sac.q_net, in_keys=["observation", "action"]),
                   num_qvalue_nets=2, loss_function="l2", alpha_init=1.0, target_entropy="auto",
                   action_spec=spec)
    loss.make_value_estimator(gamma=sac.gamma)
    with torch.no_grad():
        online = loss.qvalue_network_params.flatten_keys(".")
        target = loss.target_qvalue_network_params.flatten_keys(".")
        for name, param in sac.q_params.items():
            online["module." + name].data.copy_(param)
            target["module." + name].data.copy_(sac.q_target[name])
        loss.log_alpha.copy_(sac.log_alpha)
    return loss


@pytest.mark.parametrize("critic", ["plain", "layer_norm"])
def test_the_loss_is_torchrls_sacloss_to_the_last_bit(critic):
    """The SAC loss written out on tensors gives SACLoss's values and gradients exactly (the
    committed SAC records were made with SACLoss), on bounds that are (-1, 1) and that are not;
    with `critic_layer_norm`, SACLoss's Q-networks are TorchRL's MLP with a LayerNorm before
    each hidden ReLU."""
    for low in (-1.0, -2.0):
        sac = _sac("sac", f"algo.critic_layer_norm={critic == 'layer_norm'}")
        assert any(isinstance(m, torch.nn.LayerNorm) for m in sac.q_net) == \
            (critic == "layer_norm")
        sac.action_spec = Bounded(low, 1.0, shape=(2,))
        sac.tanh = TanhGaussian(sac.action_spec)
        with torch.no_grad():   # targets apart from the online twins, as after some updates
            for target in sac.q_target.values():
                target.add_(0.01 * torch.randn_like(target))
        sacloss, batch = _sacloss_beside(sac), _batch(16)
        torch.manual_seed(3)
        ours = sac.losses(batch.clone())
        torch.manual_seed(3)
        theirs = sacloss(batch.clone())
        for key in ("loss_actor", "loss_qvalue", "loss_alpha", "alpha", "entropy"):
            assert torch.equal(ours[key], theirs[key]), key
        sum(ours[k] for k in ("loss_actor", "loss_qvalue", "loss_alpha")).backward()
        theirs_grads = torch.autograd.grad(
            theirs["loss_actor"] + theirs["loss_qvalue"] + theirs["loss_alpha"],
            [*sacloss.actor_network_params.values(True, True),
             *sacloss.qvalue_network_params.values(True, True), sacloss.log_alpha])
        ours_grads = [*(p.grad for p in sac.policy_net.parameters()),
                      *(p.grad for p in sac.q_params.values()), sac.log_alpha.grad]
        assert len(ours_grads) == len(theirs_grads)
        for mine, reference in zip(ours_grads, theirs_grads):
            assert torch.equal(mine, reference)


def test_a_deterministic_action_is_the_squashed_mean():
    sac = _sac("sac")
    obs = torch.randn(5, 3)
    loc, _ = sac.policy_net(obs)
    action = sac.act(TensorDict({"observation": obs}, [5]), explore=False)["action"]
    torch.testing.assert_close(action, torch.tanh(loc).detach(), atol=1e-6, rtol=0)
