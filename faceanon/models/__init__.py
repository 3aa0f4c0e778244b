"""The paper's networks (nn.Module only: no file I/O, no devices, no config objects).

``build(arch, **arch_args)`` builds one from the explicit :data:`ARCHS` table; a checkpoint records
``arch`` and ``arch_args`` so ``faceanon.weights.load_generator`` can rebuild it. Contracts (S in {64, 128, 256};
labels = ``faceanon.types.PART_LABELS``, L = 11):

* G  ``resnet_generator`` (in 3, out L, out_activation "none"): photo (N, 3, S, S) in [-1, 1] →
  part-map logits (N, L, S, S).
* F  ``resnet_generator`` (in L, out 3, "tanh"): part map (N, L, S, S) probabilities → photo.
* D_X, D_Y ``patchgan``: (N, C, S, S) → (N, 1, h, w) raw patch scores.
* G^s ``spade_generator``: one-hot part map (N, L, S, S) (+ z (N, z_dim)) → photo (N, 3, S, S) tanh.
* G^s ``context_spade_generator`` (the default weights): part map + the crop with its face zeroed +
  the face mask (+ a style z) → photo; see :mod:`faceanon.models.context`.
* E ``style_encoder``: the real face → (mu, logvar) of its style z (training the context G^s only).
* D^s_X,k ``multiscale_discriminator``: image → M lists of per-layer features.
* ψ ``vgg16_features``: image → 5 VGG16 feature maps.
"""

from __future__ import annotations

from typing import Any

from torch import nn

from faceanon.errors import ConfigError
from faceanon.models.context import ContextSPADEGenerator, StyleEncoder, StyleSampler
from faceanon.models.cyclegan import PatchGAN, ResnetGenerator
from faceanon.models.spade import MultiscaleDiscriminator, SPADEGenerator, remove_spectral_norm
from faceanon.models.vgg import VGG16Features

ARCHS: dict[str, type[nn.Module]] = {
    "resnet_generator": ResnetGenerator,
    "patchgan": PatchGAN,
    "spade_generator": SPADEGenerator,
    "context_spade_generator": ContextSPADEGenerator,
    "style_encoder": StyleEncoder,
    "multiscale_discriminator": MultiscaleDiscriminator,
    "vgg16_features": VGG16Features,
}

__all__ = ["ARCHS", "build", "remove_spectral_norm", "ResnetGenerator", "PatchGAN",
           "SPADEGenerator", "ContextSPADEGenerator", "StyleEncoder", "StyleSampler", "MultiscaleDiscriminator",
           "VGG16Features"]


def build(arch: str, **arch_args: Any) -> nn.Module:
    """Build network ``arch`` (a key of :data:`ARCHS`) with random init. Raises ConfigError for an
    unknown arch or arguments it does not take."""
    cls = ARCHS.get(arch)
    if cls is None:
        raise ConfigError(f"unknown network arch {arch!r} (known: {', '.join(ARCHS)})")
    try:
        return cls(**arch_args)
    except (TypeError, ValueError) as e:
        raise ConfigError(f"cannot build {arch} with {arch_args}: {e}") from None
