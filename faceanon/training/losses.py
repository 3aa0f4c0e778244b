"""The paper's losses (§III-B, §III-C), one function per term, each citing its equation.

Equation numbers follow the paper's order: (1) adversarial loss, (2) its generator half, (3)-(5)
cycle consistency, (6) multi-scale feature matching, (7) VGG perceptual loss, (8) L_G, (9) L_seg,
(10) the segmentation min-max, (11) L_{G^s}, (12) its redefined adversarial term, (13) VGG loss
with margins, (14) per-component adversarial loss, (15)/(16) per-component feature matching (against
x~ in (16)), (17) L_syn, (18) the synthesis min-max.

Conventions: images are (N, 3, H, W) float in [-1, 1]; part maps (N, L, H, W) float
(probabilities or one-hot) and label maps (N, H, W) int64 in 0..L-1. Discriminator outputs are raw
scores (no sigmoid). Every function returns a scalar tensor to *minimize*; ``E[·]`` is a mean over
the batch (and over patch positions for patch discriminators).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import torch
import torch.nn.functional as F

Scores = torch.Tensor | Sequence[torch.Tensor]


def _as_list(scores: Scores) -> list[torch.Tensor]:
    return [scores] if isinstance(scores, torch.Tensor) else list(scores)


def gan_d_loss(real: Scores, fake: Scores, mode: str) -> torch.Tensor:
    """The discriminator's side of eq. (1) (and of (14) per component), negated for minimization,
    averaged over the discriminators in a list (the 1/M Σ_k of (14)).

    * "log", "log_ns": −E[log D(real)] − E[log(1 − D(fake))], D = sigmoid(score) — eq. (1) exactly.
    * "lsgan": E[(D(real) − 1)²] + E[D(fake)²] (CycleGAN; half of it, as CycleGAN backpropagates 0.5·).
    * "hinge": E[max(0, 1 − D(real))] + E[max(0, 1 + D(fake))] (SPADE).
    """
    real_l, fake_l = _as_list(real), _as_list(fake)
    total = 0.0
    for r, f in zip(real_l, fake_l, strict=True):
        if mode in ("log", "log_ns"):
            total = total + F.softplus(-r).mean() + F.softplus(f).mean()
        elif mode == "lsgan":
            total = total + 0.5 * (((r - 1) ** 2).mean() + (f**2).mean())
        elif mode == "hinge":
            total = total + F.relu(1 - r).mean() + F.relu(1 + f).mean()
        else:
            raise ValueError(f"unknown GAN mode {mode!r}")
    return total / len(real_l)


def gan_g_loss(fake: Scores, mode: str) -> torch.Tensor:
    """The generator's adversarial term, eq. (2) L_adv,G = E[log(1 − D(G(x)))] (and (12), and the
    generator half of (14)), averaged over a list of discriminators.

    * "log": E[log(1 − sigmoid(s))] = −E[softplus(s)] — eq. (2) exactly (saturating).
    * "log_ns": E[−log sigmoid(s)] (the usual non-saturating form of the same game).
    * "lsgan": E[(D(G(x)) − 1)²].  * "hinge": −E[D(G(x))].
    """
    fake_l = _as_list(fake)
    total = 0.0
    for f in fake_l:
        if mode == "log":
            total = total - F.softplus(f).mean()
        elif mode == "log_ns":
            total = total + F.softplus(-f).mean()
        elif mode == "lsgan":
            total = total + ((f - 1) ** 2).mean()
        elif mode == "hinge":
            total = total - f.mean()
        else:
            raise ValueError(f"unknown GAN mode {mode!r}")
    return total / len(fake_l)


def l1(a: torch.Tensor, b: torch.Tensor) -> torch.Tensor:
    """E[‖a − b‖₁] as the mean absolute difference per element (the normalization CycleGAN uses)."""
    return (a - b).abs().mean()


def cycle_loss_G(x: torch.Tensor, x_rec: torch.Tensor) -> torch.Tensor:
    """Eq. (4): L_cyc,G(F) = E_x[‖F(G(x)) − x‖₁]; ``x_rec`` = F(G(x))."""
    return l1(x_rec, x)


def low_pass(maps: torch.Tensor, sigma: float) -> torch.Tensor:
    """Per-channel Gaussian blur (σ in pixels, reflect padding) of (N, C, H, W) maps; σ 0 = none.

    Used on G(x) before F in L_cyc,G (``cyc_blur``): a high-frequency label pattern then carries
    almost nothing F can decode, so G gains nothing by hiding the photo in one."""
    if sigma <= 0:
        return maps
    r = max(1, math.ceil(3 * sigma))
    t = torch.arange(-r, r + 1, dtype=maps.dtype, device=maps.device)
    k = torch.exp(-0.5 * (t / sigma) ** 2)
    k = k / k.sum()
    c = maps.shape[1]
    out = F.pad(maps, (r, r, r, r), mode="reflect")
    out = F.conv2d(out, k.view(1, 1, 1, -1).expand(c, 1, 1, -1), groups=c)
    return F.conv2d(out, k.view(1, 1, -1, 1).expand(c, 1, -1, 1), groups=c)


def cycle_loss_F(y: torch.Tensor, y_rec: torch.Tensor) -> torch.Tensor:
    """Eq. (5): L_cyc,F(G) = E_y[‖G(F(y)) − y‖₁]; ``y_rec`` = softmax(G(F(y))), y one-hot."""
    return l1(y_rec, y)


def dist_loss(y_prob: torch.Tensor, y: torch.Tensor) -> torch.Tensor:
    """L_dist(G) of eq. (8): E_x[‖G(x) − y‖₁], G(x) as softmax probabilities, y one-hot."""
    return l1(y_prob, y)


def cycle_loss_Gs(seg_of_fake: torch.Tensor, seg_of_x: torch.Tensor) -> torch.Tensor:
    """L_cyc,G^s(G) of eq. (17): E_x[‖G(G^s(G(x))) − G(x)‖₁] on softmax probabilities;
    ``seg_of_fake`` = softmax(G(G^s(ŷ))), ``seg_of_x`` = softmax(G(x)) (a constant target)."""
    return l1(seg_of_fake, seg_of_x.detach())


def xi(images: torch.Tensor, labels: torch.Tensor, i: int) -> torch.Tensor:
    """ξ_i of eq. (14): keep the pixels whose label is ``i``, set every other pixel to zero.

    images (N, C, H, W); labels (N, H, W) int64 → (N, C, H, W). Zero is mid-grey in [-1, 1].
    """
    return images * (labels == i).unsqueeze(1).to(images.dtype)


def xi_stack(images: torch.Tensor, labels: torch.Tensor, s_xi: Sequence[int]) -> torch.Tensor:
    """[ξ_i(images) for i in S_ξ] stacked component-major into (|S_ξ|·N, C, H, W), so a mean over
    the stacked batch is the (1/|S_ξ|) Σ_{i∈S_ξ} E[·] of eqs. (14)-(16)."""
    return torch.cat([xi(images, labels, i) for i in s_xi], dim=0)


def _final_scores(d_out: list[list[torch.Tensor]]) -> list[torch.Tensor]:
    return [feats[-1] for feats in d_out]


def adv_s_g_loss(d_fake: list[list[torch.Tensor]], mode: str) -> torch.Tensor:
    """Generator half of eq. (14): Σ_k (1/M) E_y[Σ_{i∈S_ξ} (1/|S_ξ|) log(1 − D^s_X,k(ξ_i(G^s(ŷ))))].

    ``d_fake`` = D^s(xi_stack(G^s(ŷ), argmax ŷ, S_ξ)), the multiscale output (M lists of features).
    """
    return gan_g_loss(_final_scores(d_fake), mode)


def adv_s_d_loss(d_real: list[list[torch.Tensor]], d_fake: list[list[torch.Tensor]], mode: str) -> torch.Tensor:
    """Discriminator side of eq. (14) (both lines), with ``d_real`` = D^s(xi_stack(x, y, S_ξ)) and
    ``d_fake`` = D^s(xi_stack(G^s(ŷ), ŷ, S_ξ)) (fakes detached)."""
    return gan_d_loss(_final_scores(d_real), _final_scores(d_fake), mode)


def feature_matching_loss(d_target: list[list[torch.Tensor]], d_fake: list[list[torch.Tensor]]) -> torch.Tensor:
    """Eq. (16): Σ_k (1/M) E_(y,x,x~)[Σ_{i=1..T} (1/N_i) Σ_{j∈S_ξ} (1/|S_ξ|)
    ‖D^s,i_X,k(ξ_j(x~)) − D^s,i_X,k(ξ_j(G^s(ŷ)))‖₁].

    ``d_target`` = D^s(xi_stack(x~, y~, S_ξ)) (constant: detached here), ``d_fake`` =
    D^s(xi_stack(G^s(ŷ), ŷ, S_ξ)). The T feature layers are every layer but the final score map.
    With ``d_target`` from x instead of x~ this is eq. (15).
    """
    total = 0.0
    for feats_t, feats_f in zip(d_target, d_fake, strict=True):
        for t, f in zip(feats_t[:-1], feats_f[:-1], strict=True):
            total = total + l1(f, t.detach())
    return total / len(d_target)


def vgg_distances(feats_a: Sequence[torch.Tensor], feats_b: Sequence[torch.Tensor]) -> torch.Tensor:
    """Per-sample d_i = ‖ψ_i(a) − ψ_i(b)‖₁ / (C_i H_i W_i) for every layer i of S_I: (N, |S_I|)."""
    return torch.stack([(a - b).abs().flatten(1).mean(1) for a, b in zip(feats_a, feats_b, strict=True)], dim=1)


def vgg_margin_loss(feats_fake: Sequence[torch.Tensor], feats_x: Sequence[torch.Tensor], margins: Sequence[float],
                    weights: Sequence[float] | None = None) -> torch.Tensor:
    """Eq. (13): L_VGG(ψ, x, G^s(y), S_I) = Σ_{i∈S_I} max(0, ‖ψ_i(G^s(y)) − ψ_i(x)‖₁ / (C_i H_i W_i) − ε_i),
    the hinge taken per sample, then E over the batch. ``feats_x`` is treated as a constant.
    ``margins`` = (ε_1..ε_|S_I|); all-zero margins give eq. (7). ``weights`` optionally scale each
    layer's term (the paper has none: default 1).
    """
    d = vgg_distances(feats_fake, [f.detach() for f in feats_x])
    eps = torch.as_tensor(list(margins), dtype=d.dtype, device=d.device)
    w = torch.ones_like(eps) if weights is None else torch.as_tensor(list(weights), dtype=d.dtype, device=d.device)
    return (F.relu(d - eps) * w).sum(1).mean()


def cross_entropy_loss(logits: torch.Tensor, labels: torch.Tensor) -> torch.Tensor:
    """Pixel-wise cross-entropy of G(x) against the label map (not in the paper: optional
    ``dist_loss="l1+ce"`` addition to L_dist)."""
    return F.cross_entropy(logits, labels)
