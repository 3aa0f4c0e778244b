"""The segmentation part's networks (paper §III-D "Details", CycleGAN reference shapes in DESIGN.md).

* :class:`ResnetGenerator` — G (photo → part-map logits) and F (part map → photo). The Johnson et
  al. transformer network as CycleGAN uses it: ReflPad3·Conv7·IN·ReLU, two stride-2 downsamplings,
  ``n_blocks`` residual blocks at 4·ngf, two stride-2 transposed-conv upsamplings, ReflPad3·Conv7.
* :class:`PatchGAN` — D_X and D_Y, the 70×70 PatchGAN (k4: C64 s2 · C128 s2 · C256 s2 · C512 s1 · C1).
"""

from __future__ import annotations

import torch
from torch import nn

OUT_ACTIVATIONS = ("none", "tanh")


class ResnetBlock(nn.Module):
    """x + [ReflPad1·Conv3·IN·ReLU·ReflPad1·Conv3·IN](x), channel count unchanged."""

    def __init__(self, channels: int) -> None:
        super().__init__()
        self.body = nn.Sequential(
            nn.ReflectionPad2d(1), nn.Conv2d(channels, channels, 3), nn.InstanceNorm2d(channels), nn.ReLU(True),
            nn.ReflectionPad2d(1), nn.Conv2d(channels, channels, 3), nn.InstanceNorm2d(channels),
        )

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return x + self.body(x)


class ResnetGenerator(nn.Module):
    """CycleGAN ResNet generator.

    Input (N, in_channels, S, S) float; output (N, out_channels, S, S) float: raw logits when
    ``out_activation="none"`` (G: photo in [-1, 1] → part-map logits over PART_LABELS) or in [-1, 1]
    when ``"tanh"`` (F: part-map probabilities → photo). S must be a multiple of 4.
    """

    def __init__(self, in_channels: int = 3, out_channels: int = 11, ngf: int = 64, n_blocks: int = 9,
                 out_activation: str = "none") -> None:
        super().__init__()
        if out_activation not in OUT_ACTIVATIONS:
            raise ValueError(f"out_activation must be one of {OUT_ACTIVATIONS}, got {out_activation!r}")
        self.in_channels, self.out_channels = in_channels, out_channels
        layers: list[nn.Module] = [nn.ReflectionPad2d(3), nn.Conv2d(in_channels, ngf, 7), nn.InstanceNorm2d(ngf),
                                   nn.ReLU(True)]
        for mult in (1, 2):
            layers += [nn.Conv2d(ngf * mult, ngf * mult * 2, 3, stride=2, padding=1),
                       nn.InstanceNorm2d(ngf * mult * 2), nn.ReLU(True)]
        layers += [ResnetBlock(ngf * 4) for _ in range(n_blocks)]
        for mult in (4, 2):
            layers += [nn.ConvTranspose2d(ngf * mult, ngf * mult // 2, 3, stride=2, padding=1, output_padding=1),
                       nn.InstanceNorm2d(ngf * mult // 2), nn.ReLU(True)]
        layers += [nn.ReflectionPad2d(3), nn.Conv2d(ngf, out_channels, 7)]
        if out_activation == "tanh":
            layers.append(nn.Tanh())
        self.model = nn.Sequential(*layers)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        if x.dim() != 4 or x.shape[1] != self.in_channels or x.shape[2] % 4 or x.shape[3] % 4:
            raise ValueError(f"expected (N, {self.in_channels}, S, S) with S % 4 == 0, got {tuple(x.shape)}")
        return self.model(x)


class PatchGAN(nn.Module):
    """70×70 PatchGAN discriminator (``n_layers=3``).

    Input (N, in_channels, S, S) float; output (N, 1, h, w) raw scores, one per overlapping patch
    (h = w = S/8 − 2 for S ≥ 32). No sigmoid: the loss applies it (or not, for LSGAN / hinge).
    """

    def __init__(self, in_channels: int = 3, ndf: int = 64, n_layers: int = 3) -> None:
        super().__init__()
        layers: list[nn.Module] = [nn.Conv2d(in_channels, ndf, 4, stride=2, padding=1), nn.LeakyReLU(0.2, True)]
        mult = 1
        for n in range(1, n_layers + 1):
            prev, mult = mult, min(2 ** n, 8)
            stride = 2 if n < n_layers else 1
            layers += [nn.Conv2d(ndf * prev, ndf * mult, 4, stride=stride, padding=1),
                       nn.InstanceNorm2d(ndf * mult), nn.LeakyReLU(0.2, True)]
        layers.append(nn.Conv2d(ndf * mult, 1, 4, stride=1, padding=1))
        self.model = nn.Sequential(*layers)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.model(x)
