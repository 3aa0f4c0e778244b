"""G^s with context: part map + what Algorithm 2 keeps of the crop → a new face.

The paper's G^s draws the whole crop from the part map alone and Algorithm 2 then throws away
everything outside the face (f_D · B⁻¹ keeps the original background). This variant is given that
kept background as input, so the face it draws is lit, coloured, posed and blurred like its
surroundings and meets them without a seam:

    forward(seg, context, mask, z=None)
      seg      (N, L, S, S) one-hot part map (the face's outline, a donor's eyes/brows/nose/mouth)
      context  (N, 3, S, S) the crop in [-1, 1] with the face region zeroed (x · (1 − mask))
      mask     (N, 1, S, S) 1 where the face is replaced (the face hull ∪ the detected box's oval)
      z        (N, z_dim) the new face's style when ``z_dim`` > 0 (None: zeros); in training from
               :class:`StyleEncoder` of the real face, at run time drawn by :class:`StyleSampler`
      → (N, 3, S, S) in [-1, 1] (tanh); callers composite ``mask · out + (1 − mask) · x``.

Shape: a U-Net. Encoder Conv3 (nf) then 4× [Conv4 s2 · IN · LReLU] (nf → 2 → 4 → 8 → 8·nf, S/16);
decoder at each scale: SPADE residual block (modulated by cat(seg, mask)), ×2 nearest upsampling,
1×1 fusion with the encoder's skip; full resolution ends in Conv3 · LReLU · Conv3 · tanh. No face
pixel of the original is visible to it: the face region of ``context`` is zero. With ``z_dim`` > 0 a
linear map of z is added to the features at S/16 and after every fusion (zero-initialized, so a
G^s trained without z continues from exactly what it drew).

:class:`StyleEncoder` E is SPADE's multimodal encoder, for training only: the real face (x · mask)
→ (mu, logvar) of z, so that reconstruction can ask for the face's own details while a KL term keeps
z near N(0, I). Run time draws z from the distribution E's z had over the training faces
(``z_mean``, ``z_std``, fitted at export) through :class:`StyleSampler`: a new person per track.
"""

from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import nn

from faceanon.models.spade import SPADEResBlock, _sn


class ContextSPADEGenerator(nn.Module):
    takes_context = True  # the Synthesizer passes (seg, context, mask)

    def __init__(self, size: int = 128, label_channels: int = 11, nf: int = 32, z_dim: int = 0,
                 spade_hidden: int = 32, spectral_norm: bool = False) -> None:
        super().__init__()
        if size % 16:
            raise ValueError(f"ContextSPADEGenerator needs size % 16 == 0, got {size}")
        sn = spectral_norm
        self.size, self.label_channels, self.z_dim = size, label_channels, z_dim
        cond = label_channels + 1
        widths = (nf, 2 * nf, 4 * nf, 8 * nf, 8 * nf)  # S, S/2, S/4, S/8, S/16
        self.stem = nn.Sequential(_sn(nn.Conv2d(3 + 1 + label_channels, widths[0], 3, padding=1), sn),
                                  nn.LeakyReLU(0.2))
        self.down = nn.ModuleList(
            nn.Sequential(_sn(nn.Conv2d(a, b, 4, stride=2, padding=1), sn), nn.InstanceNorm2d(b),
                          nn.LeakyReLU(0.2))
            for a, b in zip(widths[:-1], widths[1:]))
        self.z_fc = _sn(nn.Linear(z_dim, widths[-1]), sn) if z_dim > 0 else None
        # z at each decoder scale too (after the fusion): style reaches the fine detail
        self.z_up = nn.ModuleList(nn.Linear(z_dim, w) for w in widths[-2::-1]) if z_dim > 0 else None
        for fc in ([self.z_fc, *self.z_up] if z_dim > 0 else []):
            nn.init.zeros_(getattr(fc, "weight_orig", fc.weight))
            nn.init.zeros_(fc.bias)
        if z_dim > 0:  # the distribution of E's z over the training faces (fitted at export)
            self.register_buffer("z_mean", torch.zeros(z_dim))
            self.register_buffer("z_std", torch.ones(z_dim))
        # decoder: a SPADE block at S/16, S/8, S/4, S/2; fusion after each upsampling
        self.blocks = nn.ModuleList(SPADEResBlock(w, w, cond, spade_hidden, sn) for w in widths[:0:-1])
        self.fuse = nn.ModuleList(_sn(nn.Conv2d(a + b, b, 1), sn) for a, b in zip(widths[:0:-1], widths[-2::-1]))
        self.out = nn.Sequential(_sn(nn.Conv2d(widths[0], widths[0], 3, padding=1), sn), nn.LeakyReLU(0.2),
                                 _sn(nn.Conv2d(widths[0], 3, 3, padding=1), sn))

    def forward(self, seg: torch.Tensor, context: torch.Tensor, mask: torch.Tensor,
                z: torch.Tensor | None = None) -> torch.Tensor:
        want = (self.label_channels, self.size, self.size)
        if seg.dim() != 4 or tuple(seg.shape[1:]) != want:
            raise ValueError(f"expected seg (N, {', '.join(map(str, want))}), got {tuple(seg.shape)}")
        cond = torch.cat([seg, mask], 1)
        skips = [self.stem(torch.cat([context, mask, seg], 1))]
        for down in self.down:
            skips.append(down(skips[-1]))
        x = skips.pop()
        use_z = self.z_fc is not None and z is not None
        if use_z:
            x = x + self.z_fc(z)[:, :, None, None]
        for i, (block, fuse) in enumerate(zip(self.blocks, self.fuse)):
            x = block(x, cond)
            x = F.interpolate(x, scale_factor=2, mode="nearest")
            x = F.leaky_relu(fuse(torch.cat([x, skips.pop()], 1)), 0.2)
            if use_z:
                x = x + self.z_up[i](z)[:, :, None, None]
        return torch.tanh(self.out(x))


class StyleSampler(nn.Module):
    """G^s at run time: forward(seg, context, mask, eps) draws with z = z_mean + z_std · eps, where
    eps ~ N(0, I) and (z_mean, z_std) is the distribution of E's z over the training faces (mean and
    spread of mu, plus E's own σ): a new person whose style lies where the training styles lie. One
    eps per track keeps one person through a video."""

    def __init__(self, G_s: ContextSPADEGenerator) -> None:
        super().__init__()
        if not G_s.z_dim:
            raise ValueError("StyleSampler needs a G^s with a style z")
        self.G_s = G_s
        self.takes_context, self.z_dim = True, G_s.z_dim

    def forward(self, seg: torch.Tensor, context: torch.Tensor, mask: torch.Tensor,
                eps: torch.Tensor) -> torch.Tensor:
        return self.G_s(seg, context, mask, self.G_s.z_mean + self.G_s.z_std * eps)


class StyleEncoder(nn.Module):
    """E: the face region of a photo → (mu, logvar) of its style z, (N, z_dim) each.

    Input cat(x · mask, mask) (N, 4, S, S); [Conv3 s2 · IN · LReLU] down to 4 × 4 (at most 5 of
    them: nf → 2 → 4 → 4 → 4·nf at S = 128), flattened, two linear heads (as SPADE's encoder: after
    instance norm a global average would keep almost nothing of the face, and E collapsed with it).
    Used only to train G^s (SPADE's VAE mode)."""

    def __init__(self, size: int = 128, z_dim: int = 64, nf: int = 32) -> None:
        super().__init__()
        if z_dim < 1:
            raise ValueError(f"StyleEncoder needs z_dim >= 1, got {z_dim}")
        self.size, self.z_dim = size, z_dim
        n_down = min(5, max(1, size.bit_length() - 3))  # 128 → 5, 64 → 4, 32 → 3: 4 × 4 at the end
        widths = (4, nf, 2 * nf, 4 * nf, 4 * nf, 4 * nf)[:n_down + 1]
        self.body = nn.Sequential(*(m for a, b in zip(widths[:-1], widths[1:]) for m in (
            nn.Conv2d(a, b, 3, stride=2, padding=1), nn.InstanceNorm2d(b), nn.LeakyReLU(0.2))))
        self.grid = size >> n_down
        self.mu = nn.Linear(widths[-1] * self.grid ** 2, z_dim)
        self.logvar = nn.Linear(widths[-1] * self.grid ** 2, z_dim)
        # start nearly deterministic (σ ≈ 0.05): at σ = 1 the noise swamps the little E knows at
        # first and G^s learns to ignore z
        nn.init.constant_(self.logvar.bias, -6.0)

    def forward(self, face: torch.Tensor, mask: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        h = self.body(torch.cat([face * mask, mask], 1)).flatten(1)
        return self.mu(h), self.logvar(h)
