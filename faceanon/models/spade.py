"""The synthesis part's networks (paper §III-D "Details", SPADE reference shapes in DESIGN.md).

* :class:`SPADEGenerator` — G^s: one-hot part map (N, L, S, S) (+ optional noise z) → photo in
  [-1, 1].
* :class:`MultiscaleDiscriminator` — D^s_X,1..M: M NLayer discriminators on the image at M scales
  (average-pool 3 s2 between scales); each returns its per-layer features for the feature-matching
  loss.

The paper applies spectral norm "to all the layers in both generator and discriminator"; here that
is every Conv2d and Linear of both (the SPADE reference leaves the SPADE modulation convs and the
discriminator's first/last convs without it). ``spectral_norm=False`` builds the same graph with plain
layers: :func:`remove_spectral_norm` folds a trained network into it for inference.
"""

from __future__ import annotations

import math

import torch
import torch.nn.functional as F
from torch import nn
from torch.nn.utils import parametrize
from torch.nn.utils.parametrizations import spectral_norm as _spectral_norm


def _sn(layer: nn.Module, enabled: bool) -> nn.Module:
    return _spectral_norm(layer) if enabled else layer


class SPADE(nn.Module):
    """Spatially-adaptive normalization: ``IN(x) · (1 + γ(m)) + β(m)``.

    x: (N, C, h, w) float. seg: (N, L, H, W) part map, resized to (h, w) nearest. IN is parameter-free
    instance norm (the paper's batch size is 1, where batch norm is degenerate).
    """

    def __init__(self, channels: int, label_channels: int, hidden: int = 128, sn: bool = True) -> None:
        super().__init__()
        self.norm = nn.InstanceNorm2d(channels, affine=False)
        self.shared = nn.Sequential(_sn(nn.Conv2d(label_channels, hidden, 3, padding=1), sn), nn.ReLU())
        self.gamma = _sn(nn.Conv2d(hidden, channels, 3, padding=1), sn)
        self.beta = _sn(nn.Conv2d(hidden, channels, 3, padding=1), sn)

    def forward(self, x: torch.Tensor, seg: torch.Tensor) -> torch.Tensor:
        seg = F.interpolate(seg, size=x.shape[2:], mode="nearest")
        a = self.shared(seg)
        return self.norm(x) * (1 + self.gamma(a)) + self.beta(a)


class SPADEResBlock(nn.Module):
    """SPADE residual block: 2× [SPADE·LReLU0.2·Conv3] (fin → min(fin, fout) → fout) plus a shortcut,
    learned (SPADE·Conv1, no bias) when fin ≠ fout."""

    def __init__(self, fin: int, fout: int, label_channels: int, hidden: int = 128, sn: bool = True) -> None:
        super().__init__()
        fmid = min(fin, fout)
        self.learned_shortcut = fin != fout
        self.norm_0 = SPADE(fin, label_channels, hidden, sn)
        self.conv_0 = _sn(nn.Conv2d(fin, fmid, 3, padding=1), sn)
        self.norm_1 = SPADE(fmid, label_channels, hidden, sn)
        self.conv_1 = _sn(nn.Conv2d(fmid, fout, 3, padding=1), sn)
        if self.learned_shortcut:
            self.norm_s = SPADE(fin, label_channels, hidden, sn)
            self.conv_s = _sn(nn.Conv2d(fin, fout, 1, bias=False), sn)

    def forward(self, x: torch.Tensor, seg: torch.Tensor) -> torch.Tensor:
        x_s = self.conv_s(self.norm_s(x, seg)) if self.learned_shortcut else x
        dx = self.conv_0(F.leaky_relu(self.norm_0(x, seg), 0.2))
        dx = self.conv_1(F.leaky_relu(self.norm_1(dx, seg), 0.2))
        return x_s + dx


class SPADEGenerator(nn.Module):
    """G^s: part map → photo.

    forward(seg, z=None): seg (N, label_channels, S, S) float one-hot (or probabilities) over
    PART_LABELS; z (N, z_dim) float noise or None (= zeros, the deterministic "mean" face; ignored
    when z_dim is 0). Returns (N, 3, S, S) float in [-1, 1] (tanh).

    Shape (SPADE "normal"): seg downsampled to S / 2**n_up → Conv3 to 16·nf (+ Linear(z)) → head
    block, [×2] → 2 middle blocks, then up blocks 16→8→4→2→1·nf each after a ×2 nearest upsampling →
    LReLU·Conv3·tanh. ``n_up=5`` is the reference (S/32 start); ``n_up=4`` drops the upsampling
    between head and middle blocks so a 64² model starts at 4×4 rather than 2×2. Default: 5 for
    S ≥ 128, else 4.
    """

    def __init__(self, size: int = 256, label_channels: int = 11, nf: int = 64, z_dim: int = 0,
                 n_up: int | None = None, spade_hidden: int = 128, spectral_norm: bool = True) -> None:
        super().__init__()
        if n_up is None:
            n_up = 5 if size >= 128 else 4
        if n_up not in (4, 5) or size % (2 ** n_up):
            raise ValueError(f"SPADEGenerator needs n_up in (4, 5) and size % 2**n_up == 0, got {size}, {n_up}")
        sn = spectral_norm
        self.size, self.label_channels, self.z_dim, self.n_up = size, label_channels, z_dim, n_up
        self.start = size // 2 ** n_up
        self.fc = _sn(nn.Conv2d(label_channels, 16 * nf, 3, padding=1), sn)
        self.z_fc = _sn(nn.Linear(z_dim, 16 * nf * self.start ** 2), sn) if z_dim > 0 else None
        self.head_0 = SPADEResBlock(16 * nf, 16 * nf, label_channels, spade_hidden, sn)
        self.middle_0 = SPADEResBlock(16 * nf, 16 * nf, label_channels, spade_hidden, sn)
        self.middle_1 = SPADEResBlock(16 * nf, 16 * nf, label_channels, spade_hidden, sn)
        widths = ((16, 8), (8, 4), (4, 2), (2, 1))
        self.ups = nn.ModuleList(SPADEResBlock(a * nf, b * nf, label_channels, spade_hidden, sn) for a, b in widths)
        self.conv_img = _sn(nn.Conv2d(nf, 3, 3, padding=1), sn)

    def forward(self, seg: torch.Tensor, z: torch.Tensor | None = None) -> torch.Tensor:
        want = (self.label_channels, self.size, self.size)
        if seg.dim() != 4 or tuple(seg.shape[1:]) != want:
            raise ValueError(f"expected seg (N, {', '.join(map(str, want))}), got {tuple(seg.shape)}")
        x = self.fc(F.interpolate(seg, size=(self.start, self.start), mode="nearest"))
        if self.z_fc is not None:
            if z is None:
                z = seg.new_zeros(seg.shape[0], self.z_dim)
            x = x + self.z_fc(z).view_as(x)
        x = self.head_0(x, seg)
        if self.n_up == 5:
            x = F.interpolate(x, scale_factor=2, mode="nearest")
        x = self.middle_1(self.middle_0(x, seg), seg)
        for block in self.ups:
            x = block(F.interpolate(x, scale_factor=2, mode="nearest"), seg)
        return torch.tanh(self.conv_img(F.leaky_relu(x, 0.2)))


class NLayerDiscriminator(nn.Module):
    """One D^s_X,k: k4 pad 2 convs (ndf, 2ndf, ... ≤ 512; stride 2 except the last two), IN on the
    middle layers, LReLU 0.2, a 1-channel output. forward(x) returns the list of every layer's output
    (the last is the patch score map), which feature matching (eq. 19) compares."""

    def __init__(self, in_channels: int = 3, ndf: int = 64, n_layers: int = 4, sn: bool = True) -> None:
        super().__init__()
        pad = math.ceil((4 - 1) / 2)
        blocks = [nn.Sequential(_sn(nn.Conv2d(in_channels, ndf, 4, stride=2, padding=pad), sn), nn.LeakyReLU(0.2))]
        nf = ndf
        for n in range(1, n_layers):
            prev, nf = nf, min(nf * 2, 512)
            stride = 1 if n == n_layers - 1 else 2
            blocks.append(nn.Sequential(_sn(nn.Conv2d(prev, nf, 4, stride=stride, padding=pad, bias=False), sn),
                                        nn.InstanceNorm2d(nf), nn.LeakyReLU(0.2)))
        blocks.append(nn.Sequential(_sn(nn.Conv2d(nf, 1, 4, stride=1, padding=pad), sn)))
        self.blocks = nn.ModuleList(blocks)

    def forward(self, x: torch.Tensor) -> list[torch.Tensor]:
        feats = []
        for block in self.blocks:
            x = block(x)
            feats.append(x)
        return feats


class MultiscaleDiscriminator(nn.Module):
    """D^s_X,1..M. forward(x): x (N, in_channels, S, S) → list (length num_D, scale 1 = full size
    first) of per-layer feature lists; ``out[k][-1]`` is D^s_X,k's (N, 1, h, w) raw score map."""

    def __init__(self, in_channels: int = 3, ndf: int = 64, n_layers: int = 4, num_D: int = 3,
                 spectral_norm: bool = True) -> None:
        super().__init__()
        self.discriminators = nn.ModuleList(
            NLayerDiscriminator(in_channels, ndf, n_layers, spectral_norm) for _ in range(num_D)
        )

    def forward(self, x: torch.Tensor) -> list[list[torch.Tensor]]:
        out = []
        for k, d in enumerate(self.discriminators):
            if k:
                x = F.avg_pool2d(x, 3, stride=2, padding=1, count_include_pad=False)
            out.append(d(x))
        return out


def remove_spectral_norm(module: nn.Module) -> nn.Module:
    """Fold every spectral-norm parametrization into a plain weight, in place, and return ``module``
    in eval mode. The result has the state-dict keys of the same network built with
    ``spectral_norm=False`` and computes what the parametrized network computes in eval mode."""
    module.eval()
    for m in list(module.modules()):
        if parametrize.is_parametrized(m, "weight"):
            parametrize.remove_parametrizations(m, "weight", leave_parametrized=True)
    return module
