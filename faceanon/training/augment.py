"""Photometric augmentation of G's input for training on synthetic faces.

At run time G sees real faces from real cameras, not clean DCGAN samples, so its training input
``x_in`` (never the targets x, x~ that G^s learns to draw) should be degraded the way real crops
are: colour / brightness / contrast / saturation jitter, Gaussian blur, sensor noise and JPEG
artefacts. (The paper's several-resolutions augmentation is :func:`faceanon.training.data.degrade`.)

Every random draw comes from the ``torch.Generator`` passed in, so a sampler that owns a generator
stays exactly resumable. Hook for a training sampler, after its resolution step::

    x_in = augment.photometric(x_in, generator, augment.AugmentConfig())
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np
import torch
import torch.nn.functional as F


@dataclass(frozen=True)
class AugmentConfig:
    """Probabilities and ranges. Values are for photos in [-1, 1]."""

    p_color: float = 0.8
    brightness: float = 0.25  # additive, fraction of the range
    contrast: float = 0.3  # multiplicative around the image mean: 1 +- contrast
    saturation: float = 0.4  # 1 +- saturation
    hue_shift: float = 0.05  # per-channel gain jitter (a cheap white-balance / hue change)
    p_blur: float = 0.3
    blur_sigma: tuple[float, float] = (0.3, 1.2)  # pixels at S = 64 (scaled with S)
    p_noise: float = 0.3
    noise_std: tuple[float, float] = (0.01, 0.06)
    p_jpeg: float = 0.4
    jpeg_quality: tuple[int, int] = (25, 90)


def _u(gen: torch.Generator, lo: float, hi: float) -> float:
    return lo + (hi - lo) * float(torch.rand(1, generator=gen))


def _gauss_kernel(sigma: float) -> torch.Tensor:
    r = max(1, int(np.ceil(2.5 * sigma)))
    t = torch.arange(-r, r + 1, dtype=torch.float32)
    k = torch.exp(-0.5 * (t / sigma) ** 2)
    return k / k.sum()


def blur(x: torch.Tensor, sigma: float) -> torch.Tensor:
    """Separable Gaussian blur of (N, C, H, W) with reflect padding."""
    k = _gauss_kernel(sigma).to(x)
    c = x.shape[1]
    r = len(k) // 2
    y = F.pad(x, (r, r, 0, 0), mode="reflect")
    y = F.conv2d(y, k.view(1, 1, 1, -1).expand(c, 1, 1, -1), groups=c)
    y = F.pad(y, (0, 0, r, r), mode="reflect")
    return F.conv2d(y, k.view(1, 1, -1, 1).expand(c, 1, -1, 1), groups=c)


def jpeg(x: torch.Tensor, quality: int) -> torch.Tensor:
    """Round-trip one (3, H, W) image in [-1, 1] through JPEG at ``quality``."""
    img = ((x.detach().cpu().permute(1, 2, 0).numpy() + 1.0) * 127.5).round().clip(0, 255).astype(np.uint8)
    ok, buf = cv2.imencode(".jpg", img, [cv2.IMWRITE_JPEG_QUALITY, int(quality)])
    if not ok:
        return x
    dec = cv2.imdecode(buf, cv2.IMREAD_UNCHANGED)
    return torch.from_numpy(dec).permute(2, 0, 1).to(x) / 127.5 - 1.0


def photometric(x: torch.Tensor, gen: torch.Generator, cfg: AugmentConfig | None = None) -> torch.Tensor:
    """Augmented copy of ``x`` (N, 3, S, S) float in [-1, 1]; each image gets its own draws.

    Channel order is irrelevant (RGB assumed for the saturation grey). Output is clamped to [-1, 1].
    """
    cfg = cfg or AugmentConfig()
    out = []
    s = x.shape[-1]
    for img in x:
        img = img.clone()
        if float(torch.rand(1, generator=gen)) < cfg.p_color:
            v = (img + 1.0) / 2.0  # [0, 1]
            grey = (0.299 * v[0] + 0.587 * v[1] + 0.114 * v[2])[None]
            v = grey + (v - grey) * _u(gen, 1 - cfg.saturation, 1 + cfg.saturation)
            mean = v.mean()
            v = mean + (v - mean) * _u(gen, 1 - cfg.contrast, 1 + cfg.contrast)
            gains = torch.tensor([_u(gen, 1 - cfg.hue_shift, 1 + cfg.hue_shift) for _ in range(3)]).to(v)
            v = v * gains[:, None, None] + _u(gen, -cfg.brightness, cfg.brightness)
            img = v.clamp(0, 1) * 2.0 - 1.0
        if float(torch.rand(1, generator=gen)) < cfg.p_blur:
            img = blur(img[None], _u(gen, *cfg.blur_sigma) * s / 64.0)[0]
        if float(torch.rand(1, generator=gen)) < cfg.p_noise:
            std = _u(gen, *cfg.noise_std) * 2.0
            img = img + std * torch.randn(img.shape, generator=gen).to(img)
        if float(torch.rand(1, generator=gen)) < cfg.p_jpeg:
            lo, hi = cfg.jpeg_quality
            img = jpeg(img.clamp(-1, 1), int(round(_u(gen, lo, hi))))
        out.append(img.clamp(-1, 1))
    return torch.stack(out)
