"""The two learning parts of Algorithm 1 as plain functions returning named losses.

Each ``*_losses`` function computes the named, already-weighted terms of one objective (a dict
``{"adv_G": tensor, "cyc_G": tensor, ...}``); :func:`algorithm1_step` sums each dict, backpropagates
and steps that objective's optimizer. Step 2 of Algorithm 1 (segmentation part, eqs. 8-10) updates
G and F, then D_X and D_Y, "with G^s" (G^s and D^s take part in L_G but are not updated); step 3
(synthesis part, eqs. 17-18) updates G^s, then every D^s_X,k, "with G and F" (not updated).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import torch
import torch.nn.functional as F
from torch import nn

from faceanon.training import losses as L
from faceanon.training.config import TrainConfig
from faceanon.training.data import Batch
from faceanon.types import N_PARTS

NET_NAMES = ("G", "F", "D_X", "D_Y", "G_s", "D_s")


@dataclass
class Networks:
    """G, F (ResNet generators), D_X, D_Y (PatchGANs), G_s (SPADE G^s), D_s (multiscale D^s_X,1..M)
    and psi (ψ, VGG16 features, frozen)."""

    G: nn.Module
    F: nn.Module
    D_X: nn.Module
    D_Y: nn.Module
    G_s: nn.Module
    D_s: nn.Module
    psi: nn.Module

    def trainable(self, *names: str) -> None:
        """Let only the named networks accumulate parameter gradients (the others still pass
        gradients through to their inputs)."""
        for n in NET_NAMES:
            getattr(self, n).requires_grad_(n in names)


@dataclass
class Optimizers:
    """Adam per objective: seg_G (G + F), seg_D (D_X + D_Y), syn_G (G^s), syn_D (D^s)."""

    seg_G: torch.optim.Optimizer
    seg_D: torch.optim.Optimizer
    syn_G: torch.optim.Optimizer
    syn_D: torch.optim.Optimizer


def make_optimizers(nets: Networks, cfg: TrainConfig) -> Optimizers:
    adam = torch.optim.Adam
    return Optimizers(
        seg_G=adam([*nets.G.parameters(), *nets.F.parameters()], lr=cfg.lr_seg, betas=tuple(cfg.betas_seg)),
        seg_D=adam([*nets.D_X.parameters(), *nets.D_Y.parameters()], lr=cfg.lr_seg, betas=tuple(cfg.betas_seg)),
        syn_G=adam(nets.G_s.parameters(), lr=cfg.lr_gs, betas=tuple(cfg.betas_syn)),
        syn_D=adam(nets.D_s.parameters(), lr=cfg.lr_ds, betas=tuple(cfg.betas_syn)),
    )


class ImagePool:
    """CycleGAN's history of generated images for D_X / D_Y: once full, each query returns, per
    image, the new one or (probability 1/2) a stored older one, which the new one replaces.
    ``size`` 0 passes images through. Randomness from the given generator (resumable)."""

    def __init__(self, size: int, gen: torch.Generator) -> None:
        self.size, self.gen, self.images = size, gen, []

    def query(self, images: torch.Tensor) -> torch.Tensor:
        if self.size == 0:
            return images
        out = []
        for img in images.detach():
            img = img.unsqueeze(0)
            if len(self.images) < self.size:
                self.images.append(img.clone())
                out.append(img)
            elif float(torch.rand(1, generator=self.gen)) < 0.5:
                j = int(torch.randint(len(self.images), (1,), generator=self.gen))
                out.append(self.images[j].clone())
                self.images[j] = img.clone()
            else:
                out.append(img)
        return torch.cat(out, 0)

    def state_dict(self) -> dict[str, Any]:
        return {"images": torch.cat(self.images, 0).cpu() if self.images else torch.zeros(0)}

    def load_state_dict(self, state: dict[str, Any], device: str | torch.device = "cpu") -> None:
        imgs = state["images"]
        self.images = [imgs[i: i + 1].to(device) for i in range(len(imgs))] if imgs.numel() else []


def straight_through_one_hot(probs: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """(one-hot of argmax in the forward pass, gradient of ``probs`` in the backward pass; labels).

    G^s is trained and used on one-hot maps; inside L_G the map must still carry G's gradient."""
    labels = probs.argmax(1)
    hard = F.one_hot(labels, N_PARTS).permute(0, 3, 1, 2).to(probs.dtype)
    return hard + probs - probs.detach(), labels


Targets = tuple[list[list[torch.Tensor]], list[torch.Tensor]]


@torch.no_grad()
def synthesis_targets(nets: Networks, batch: Batch, cfg: TrainConfig) -> Targets:
    """The constant sides of eqs. (16) and (13): D^s features of ξ_j(x~) (masks from x~'s own
    labels) and ψ(x). Neither depends on G or G^s, and D^s changes only in the last update of the
    step, so one Algorithm-1 step computes them once for both learning parts."""
    return nets.D_s(L.xi_stack(batch.x_t, batch.y_t_idx, cfg.s_xi_indices)), nets.psi(batch.x)


def synthesis_generator_terms(nets: Networks, y_hat: torch.Tensor, y_hat_idx: torch.Tensor, batch: Batch,
                              z: torch.Tensor | None, cfg: TrainConfig, margins: tuple[float, ...],
                              targets: Targets | None = None) -> tuple[dict[str, torch.Tensor], torch.Tensor]:
    """G^s's own loss L_{G^s} (eq. 11) with the paper's modified terms: the generator half of the
    per-component adversarial loss (eq. 14, over S_ξ, masks from ŷ), feature matching against x~
    (eq. 16, masks from x~'s labels) and the VGG loss with margins ε (eq. 13, against x).

    Returns ({"adv", "fm", "vgg"} weighted by 1, lambda_fm, lambda_vgg; the fake G^s(ŷ)).
    ``targets`` = :func:`synthesis_targets` (computed here when None).
    """
    s_xi = cfg.s_xi_indices
    fake = nets.G_s(y_hat, z)
    d_fake = nets.D_s(L.xi_stack(fake, y_hat_idx, s_xi))
    d_tilde, feats_x = targets if targets is not None else synthesis_targets(nets, batch, cfg)
    terms = {
        "adv": L.adv_s_g_loss(d_fake, cfg.gan_mode_syn),
        "fm": cfg.lambda_fm * L.feature_matching_loss(d_tilde, d_fake),
        "vgg": cfg.lambda_vgg * L.vgg_margin_loss(nets.psi(fake), feats_x, margins, cfg.vgg_layer_weights),
    }
    return terms, fake


def segmentation_generator_losses(nets: Networks, batch: Batch, cfg: TrainConfig, margins: tuple[float, ...],
                                  z: torch.Tensor | None, targets: Targets | None = None
                                  ) -> tuple[dict[str, torch.Tensor], dict[str, torch.Tensor]]:
    """L_G (eq. 8) + L_F (eq. 9's L_F = L_adv,F + λ_cyc L_cyc,F), the terms G and F minimize.

    G(x) is taken as softmax probabilities (D_Y, F, L_dist see them); L_{G^s} is evaluated on the
    straight-through one-hot of G(x) so G^s sees what it sees in the pipeline while G gets the
    gradient. F reads G(x) low-passed by ``cyc_blur`` (0 = as the paper). ``lambda_s == 0`` drops
    the L_{G^s} term and skips computing it (a cheap ablation).
    Returns (named weighted terms, {"fake_x": F(y), "fake_y": G(x)} detached for D).
    """
    logits = nets.G(batch.x_in)
    p = logits.softmax(1)
    fake_x = nets.F(batch.y)
    y_rec = nets.G(fake_x).softmax(1)
    out = {
        "adv_G": L.gan_g_loss(nets.D_Y(p), cfg.gan_mode_seg),
        "cyc_G": cfg.lambda_cyc * L.cycle_loss_G(batch.x_in, nets.F(L.low_pass(p, cfg.cyc_blur))),
    }
    if cfg.lambda_s:
        y_st, y_hat_idx = straight_through_one_hot(p)
        s_terms, _ = synthesis_generator_terms(nets, y_st, y_hat_idx, batch, z, cfg, margins, targets)
        out.update({k_out: cfg.lambda_s * s_terms[k] for k_out, k in (("s_adv", "adv"), ("s_fm", "fm"),
                                                                      ("s_vgg", "vgg"))})
    out.update({
        "dist": cfg.lambda_dist * L.dist_loss(p, batch.y),
        "adv_F": L.gan_g_loss(nets.D_X(fake_x), cfg.gan_mode_seg),
        "cyc_F": cfg.lambda_cyc * L.cycle_loss_F(batch.y, y_rec),
    })
    if cfg.dist_loss == "l1+ce":
        out["ce"] = cfg.lambda_dist * L.cross_entropy_loss(logits, batch.y_idx)
    return out, {"fake_x": fake_x.detach(), "fake_y": p.detach()}


def segmentation_discriminator_losses(nets: Networks, batch: Batch, fake_x: torch.Tensor, fake_y: torch.Tensor,
                                      cfg: TrainConfig) -> dict[str, torch.Tensor]:
    """max over D_X, D_Y of eq. (9) (as losses to minimize): D_Y real y vs fake G(x), D_X real x vs
    fake F(y) (fakes from the image pools, detached)."""
    return {
        "D_Y": L.gan_d_loss(nets.D_Y(batch.y), nets.D_Y(fake_y), cfg.gan_mode_seg),
        "D_X": L.gan_d_loss(nets.D_X(batch.x), nets.D_X(fake_x), cfg.gan_mode_seg),
    }


def synthesis_generator_losses(nets: Networks, batch: Batch, cfg: TrainConfig, margins: tuple[float, ...],
                               z: torch.Tensor | None, targets: Targets | None = None,
                               use_gt: torch.Tensor | None = None
                               ) -> tuple[dict[str, torch.Tensor], dict[str, torch.Tensor]]:
    """L_syn (eq. 17) as G^s minimizes it: per-component adversarial (14), feature matching vs x~
    (16), VGG with margins (13) and the cycle term L_cyc,G^s = ‖G(G^s(G(x))) − G(x)‖₁, with ŷ the
    one-hot arg-max of G(x) (G fixed). ``use_gt`` (N,) bool (``syn_gt_prob``, not in the paper)
    feeds those samples' ground-truth y instead of G(x), the cycle target becoming y.
    Returns (terms, {"fake": G^s(ŷ), "y_hat_idx"} detached)."""
    with torch.no_grad():
        p_x = nets.G(batch.x_in).softmax(1)
        y_hat_idx = p_x.argmax(1)
        if use_gt is not None:
            y_hat_idx = torch.where(use_gt.view(-1, 1, 1), batch.y_idx, y_hat_idx)
            p_x = torch.where(use_gt.view(-1, 1, 1, 1), batch.y, p_x)
        y_hat = F.one_hot(y_hat_idx, N_PARTS).permute(0, 3, 1, 2).to(p_x.dtype)
    terms, fake = synthesis_generator_terms(nets, y_hat, y_hat_idx, batch, z, cfg, margins, targets)
    terms["cyc"] = cfg.lambda_cyc_s * L.cycle_loss_Gs(nets.G(fake).softmax(1), p_x)
    return terms, {"fake": fake.detach(), "y_hat_idx": y_hat_idx}


def synthesis_discriminator_losses(nets: Networks, batch: Batch, fake: torch.Tensor, y_hat_idx: torch.Tensor,
                                   cfg: TrainConfig) -> dict[str, torch.Tensor]:
    """max over D^s_X,k (all k) of eq. (14): real ξ_i(x) (masks from y) vs fake ξ_i(G^s(ŷ))."""
    s_xi = cfg.s_xi_indices
    d_real = nets.D_s(L.xi_stack(batch.x, batch.y_idx, s_xi))
    d_fake = nets.D_s(L.xi_stack(fake.detach(), y_hat_idx, s_xi))
    return {"D_s": L.adv_s_d_loss(d_real, d_fake, cfg.gan_mode_syn)}


def _descend(terms: dict[str, torch.Tensor], opt: torch.optim.Optimizer, prefix: str) -> dict[str, float]:
    """Sum the named terms (the objective), backpropagate, step ``opt``; the terms as floats."""
    opt.zero_grad(set_to_none=True)
    total = sum(terms.values())
    total.backward()
    opt.step()
    opt.zero_grad(set_to_none=True)  # free the gradients until this objective's next update
    logs = {f"{prefix}/{k}": float(v.detach()) for k, v in terms.items()}
    logs[f"{prefix}/total"] = float(total.detach())
    return logs


@dataclass
class StepState:
    """What one Algorithm-1 iteration passes between its four updates."""

    batch: Batch
    targets: Targets
    z_seg: torch.Tensor | None = None
    z_syn: torch.Tensor | None = None
    use_gt: torch.Tensor | None = None
    fakes: dict[str, torch.Tensor] | None = None
    synth: dict[str, torch.Tensor] | None = None


def update_seg_generators(nets: Networks, opts: Optimizers, st: StepState, cfg: TrainConfig,
                          margins: tuple[float, ...]) -> dict[str, float]:
    """Algorithm 1 step 2, first half: minimize L_G + L_F over G and F (G^s, D^s, D_X, D_Y fixed)."""
    nets.trainable("G", "F")
    terms, st.fakes = segmentation_generator_losses(nets, st.batch, cfg, margins, st.z_seg, st.targets)
    return _descend(terms, opts.seg_G, "seg_G")


def update_seg_discriminators(nets: Networks, opts: Optimizers, st: StepState, cfg: TrainConfig,
                              pools: dict[str, ImagePool]) -> dict[str, float]:
    """Algorithm 1 step 2, second half: maximize eq. (9) over D_X and D_Y."""
    if st.fakes is None:
        raise RuntimeError("update_seg_generators must run first in a step")
    nets.trainable("D_X", "D_Y")
    terms = segmentation_discriminator_losses(nets, st.batch, pools["x"].query(st.fakes["fake_x"]),
                                              pools["y"].query(st.fakes["fake_y"]), cfg)
    return _descend(terms, opts.seg_D, "seg_D")


def update_syn_generator(nets: Networks, opts: Optimizers, st: StepState, cfg: TrainConfig,
                         margins: tuple[float, ...]) -> dict[str, float]:
    """Algorithm 1 step 3, first half: minimize L_syn over G^s (G, F, D^s fixed)."""
    nets.trainable("G_s")
    terms, st.synth = synthesis_generator_losses(nets, st.batch, cfg, margins, st.z_syn, st.targets, st.use_gt)
    return _descend(terms, opts.syn_G, "syn_G")


def update_syn_discriminators(nets: Networks, opts: Optimizers, st: StepState, cfg: TrainConfig) -> dict[str, float]:
    """Algorithm 1 step 3, second half: maximize eq. (14) over every D^s_X,k."""
    if st.synth is None:
        raise RuntimeError("update_syn_generator must run first in a step")
    nets.trainable("D_s")
    terms = synthesis_discriminator_losses(nets, st.batch, st.synth["fake"], st.synth["y_hat_idx"], cfg)
    return _descend(terms, opts.syn_D, "syn_D")


def begin_step(nets: Networks, batch: Batch, cfg: TrainConfig, z_seg: torch.Tensor | None = None,
               z_syn: torch.Tensor | None = None, use_gt: torch.Tensor | None = None) -> StepState:
    """Algorithm 1 step 1 done (the batch is selected): compute the step's constant targets."""
    nets.trainable()
    return StepState(batch=batch, targets=synthesis_targets(nets, batch, cfg), z_seg=z_seg, z_syn=z_syn,
                     use_gt=use_gt)


def algorithm1_step(nets: Networks, opts: Optimizers, batch: Batch, cfg: TrainConfig, margins: tuple[float, ...],
                    pools: dict[str, ImagePool], z_seg: torch.Tensor | None,
                    z_syn: torch.Tensor | None, use_gt: torch.Tensor | None = None) -> dict[str, float]:
    """One iteration of Algorithm 1 on a selected (x, y, x~) batch: 2) update G, F, then D_X, D_Y
    (with G^s); 3) update G^s, then D^s_X,k (with G and F). Returns every named term as a float,
    prefixed by its objective (``seg_G/``, ``seg_D/``, ``syn_G/``, ``syn_D/``), plus each total."""
    st = begin_step(nets, batch, cfg, z_seg, z_syn, use_gt)
    logs = update_seg_generators(nets, opts, st, cfg, margins)
    logs |= update_seg_discriminators(nets, opts, st, cfg, pools)
    logs |= update_syn_generator(nets, opts, st, cfg, margins)
    logs |= update_syn_discriminators(nets, opts, st, cfg)
    nets.trainable()
    return logs
