"""Each loss term's arithmetic on hand-made tensors (paper eqs. 1-17)."""

from __future__ import annotations

import math

import pytest
import torch

from faceanon.training import losses as L


def _t(*v):
    return torch.tensor(v, dtype=torch.float32)


def test_gan_losses_by_mode():
    ln2 = math.log(2)
    zero = torch.zeros(4)
    # log (eq. 1): D(real)=D(fake)=sigmoid(0)=1/2 -> -log 1/2 - log(1 - 1/2) = 2 ln 2
    assert L.gan_d_loss(zero, zero, "log").item() == pytest.approx(2 * ln2)
    # eq. 2, saturating: log(1 - 1/2) = -ln 2; non-saturating: -log 1/2 = ln 2
    assert L.gan_g_loss(zero, "log").item() == pytest.approx(-ln2)
    assert L.gan_g_loss(zero, "log_ns").item() == pytest.approx(ln2)
    # a confident, correct D has (almost) no loss; G then has log(1 - D) -> log(small) very negative
    assert L.gan_d_loss(_t(20.0), _t(-20.0), "log").item() < 1e-8
    assert L.gan_g_loss(_t(-20.0), "log").item() == pytest.approx(-math.log1p(math.exp(-20)), abs=1e-9)
    # LSGAN
    assert L.gan_d_loss(torch.ones(3), torch.zeros(3), "lsgan").item() == 0
    assert L.gan_d_loss(torch.zeros(3), torch.ones(3), "lsgan").item() == pytest.approx(1.0)
    assert L.gan_g_loss(_t(0.0, 2.0), "lsgan").item() == pytest.approx(1.0)
    # hinge
    assert L.gan_d_loss(_t(2.0), _t(-3.0), "hinge").item() == 0
    assert L.gan_d_loss(_t(0.5), _t(0.0), "hinge").item() == pytest.approx(0.5 + 1.0)
    assert L.gan_g_loss(_t(3.0, 1.0), "hinge").item() == pytest.approx(-2.0)
    with pytest.raises(ValueError):
        L.gan_g_loss(zero, "wgan")


def test_gan_losses_average_over_discriminators():
    # 1/M sum_k: two discriminators with LSGAN generator losses 1 and 0 -> 0.5
    assert L.gan_g_loss([torch.zeros(2, 1, 3, 3), torch.ones(2, 1, 2, 2)], "lsgan").item() == pytest.approx(0.5)


def test_l1_cycle_and_dist_terms():
    x = torch.zeros(1, 3, 2, 2)
    x_rec = torch.full((1, 3, 2, 2), 0.5)
    assert L.cycle_loss_G(x, x_rec).item() == pytest.approx(0.5)  # eq. 4, mean |F(G(x)) - x|
    y = torch.zeros(1, 2, 1, 2)
    y[0, 0] = 1
    probs = torch.tensor([[[[0.75, 1.0]], [[0.25, 0.0]]]])
    assert L.cycle_loss_F(y, probs).item() == pytest.approx(0.125)  # eq. 5
    assert L.dist_loss(probs, y).item() == pytest.approx(0.125)  # ||G(x) - y||_1 of eq. 8


def test_cycle_loss_Gs_treats_G_of_x_as_constant():
    a = torch.rand(1, 11, 4, 4, requires_grad=True)
    b = torch.rand(1, 11, 4, 4, requires_grad=True)
    L.cycle_loss_Gs(a, b).backward()
    assert a.grad is not None and a.grad.abs().sum() > 0
    assert b.grad is None


def test_xi_keeps_only_label_i():
    labels = torch.arange(11).repeat_interleave(2).view(1, 2, 11)  # every label, 2 pixels each
    images = torch.rand(1, 3, 2, 11) + 0.5  # no zero pixel anywhere
    for i in range(11):
        out = L.xi(images, labels, i)
        keep = (labels == i).unsqueeze(1).expand_as(images)
        assert torch.equal(out[keep], images[keep])
        assert torch.count_nonzero(out[~keep]) == 0
        assert torch.count_nonzero(out) == keep.sum()


def test_xi_stack_is_component_major():
    labels = torch.tensor([[[1, 2], [2, 3]]]).repeat(2, 1, 1)
    images = torch.ones(2, 3, 2, 2)
    stacked = L.xi_stack(images, labels, (2, 3))
    assert stacked.shape == (4, 3, 2, 2)
    assert stacked[0, 0].tolist() == [[0, 1], [1, 0]] and stacked[1, 0].tolist() == [[0, 1], [1, 0]]
    assert stacked[2, 0].tolist() == [[0, 0], [0, 1]]


def _feats(*values, n=1):
    return [torch.full((n, 2, 2, 2), float(v)) for v in values]


def test_vgg_margin_zero_below_epsilon_linear_above():
    eps = (0.5,)
    ref = _feats(0.0)
    for d in (0.0, 0.2, 0.5):
        fake = [f.clone().requires_grad_(True) for f in _feats(d)]
        loss = L.vgg_margin_loss(fake, ref, eps)
        assert loss.item() == 0
        loss.backward()
        assert fake[0].grad.abs().sum() == 0  # no pull towards x inside the margin
    values = []
    for d in (0.75, 1.0, 2.0):
        values.append(L.vgg_margin_loss(_feats(d), ref, eps).item())
    assert values == pytest.approx([0.25, 0.5, 1.5])  # d - eps, slope 1
    # eps = 0 is eq. 7 (no margin): the plain mean distance per layer, summed over layers
    assert L.vgg_margin_loss(_feats(1.0, 3.0), _feats(0.0, 0.0), (0.0, 0.0)).item() == pytest.approx(4.0)


def test_vgg_margin_is_per_layer_and_per_sample():
    # two layers with their own epsilon
    loss = L.vgg_margin_loss(_feats(1.0, 1.0), _feats(0.0, 0.0), (0.5, 2.0))
    assert loss.item() == pytest.approx(0.5)
    # two samples: one inside the margin, one 1.0 beyond it -> batch mean 0.5
    fake = [torch.cat([torch.full((1, 2, 2, 2), 0.1), torch.full((1, 2, 2, 2), 1.5)])]
    assert L.vgg_margin_loss(fake, [torch.zeros(2, 2, 2, 2)], (0.5,)).item() == pytest.approx(0.5)
    # layer weights scale each layer's hinge
    loss = L.vgg_margin_loss(_feats(1.0, 1.0), _feats(0.0, 0.0), (0.0, 0.0), weights=(0.5, 2.0))
    assert loss.item() == pytest.approx(2.5)


def test_vgg_distances_normalize_by_chw():
    a = [torch.zeros(1, 4, 3, 3)]
    b = [torch.zeros(1, 4, 3, 3)]
    b[0][0, 0, 0, 0] = 36.0  # one element of C*H*W = 36
    assert L.vgg_distances(a, b).tolist() == [[1.0]]


def test_feature_matching_skips_score_map_and_averages_scales():
    # two discriminators, each: two feature layers + score map
    target = [[torch.zeros(2, 1, 2, 2), torch.zeros(2, 1, 1, 1), torch.zeros(2, 1, 1, 1)]] * 2
    fake = [
        [torch.ones(2, 1, 2, 2), torch.full((2, 1, 1, 1), 2.0), torch.full((2, 1, 1, 1), 100.0)],
        [torch.zeros(2, 1, 2, 2), torch.zeros(2, 1, 1, 1), torch.full((2, 1, 1, 1), 100.0)],
    ]
    # D_1: 1/N_1 ||1|| + 1/N_2 ||2|| = 3; D_2: 0; 1/M sum = 1.5 (score maps ignored)
    assert L.feature_matching_loss(target, fake).item() == pytest.approx(1.5)


def test_feature_matching_gradient_only_to_the_fake():
    t = [[torch.rand(1, 2, 2, 2, requires_grad=True), torch.rand(1, 1, 1, 1)]]
    f = [[torch.rand(1, 2, 2, 2, requires_grad=True), torch.rand(1, 1, 1, 1)]]
    L.feature_matching_loss(t, f).backward()
    assert t[0][0].grad is None and f[0][0].grad is not None


def test_per_component_adversarial_uses_final_scores():
    d_fake = [[torch.full((6, 4, 2, 2), 9.0), torch.zeros(6, 1, 2, 2)],
              [torch.zeros(6, 4, 1, 1), torch.ones(6, 1, 1, 1)]]
    # LSGAN generator half of eq. 14 over M=2: ((0-1)^2 + (1-1)^2) / 2
    assert L.adv_s_g_loss(d_fake, "lsgan").item() == pytest.approx(0.5)
    d_real = [[torch.zeros(6, 4, 2, 2), torch.full((6, 1, 2, 2), 2.0)]]
    d_fk = [[torch.zeros(6, 4, 2, 2), torch.full((6, 1, 2, 2), -2.0)]]
    assert L.adv_s_d_loss(d_real, d_fk, "hinge").item() == 0


def test_low_pass_keeps_smooth_maps_and_removes_a_dot_pattern():
    flat = torch.rand(2, 3, 1, 1).expand(2, 3, 16, 16).contiguous()
    assert torch.allclose(L.low_pass(flat, 1.0), flat, atol=1e-6)  # constants (and sums) survive
    assert L.low_pass(flat, 0.0) is flat  # σ 0: the paper, untouched
    dots = torch.zeros(1, 1, 16, 16)
    dots[..., ::2, ::2] = 1.0  # the period-2 label dots CycleGAN's G hides a photo in
    out = L.low_pass(dots, 1.0)
    assert out.shape == dots.shape
    assert float(out.std()) < 0.05 * float(dots.std())
    assert abs(float(out.mean()) - 0.25) < 1e-3
