"""The DCGAN generator of the PyTorch DCGAN tutorial architecture, 64x64 output.

Layer indices inside ``self.main`` follow the usual ``nn.Sequential`` layout (ConvT, BN, ReLU, ...),
so a state dict saved from that architecture (``main.0.weight`` ... ``main.12.weight``) loads as is.
``nz`` (latent size) and ``ngf`` (width) are read from the state dict, not assumed.
"""

from __future__ import annotations

import torch
from torch import nn

from faceanon.errors import WeightsError


class DCGANGenerator(nn.Module):
    """z (N, nz, 1, 1) float -> image (N, nc, 64, 64) float in [-1, 1] (tanh)."""

    def __init__(self, nz: int = 100, ngf: int = 64, nc: int = 3) -> None:
        super().__init__()
        self.nz, self.ngf, self.nc = nz, ngf, nc
        widths = [nz, ngf * 8, ngf * 4, ngf * 2, ngf]
        layers: list[nn.Module] = []
        for i in range(4):
            # first block maps 1x1 -> 4x4 (stride 1, no padding); later blocks double the size
            stride, pad = (1, 0) if i == 0 else (2, 1)
            layers += [nn.ConvTranspose2d(widths[i], widths[i + 1], 4, stride, pad, bias=False),
                       nn.BatchNorm2d(widths[i + 1]), nn.ReLU(True)]
        layers += [nn.ConvTranspose2d(ngf, nc, 4, 2, 1, bias=False), nn.Tanh()]
        self.main = nn.Sequential(*layers)

    def forward(self, z: torch.Tensor) -> torch.Tensor:
        if z.dim() == 2:
            z = z[:, :, None, None]
        return self.main(z)


def dims_from_state_dict(state_dict: dict[str, torch.Tensor]) -> dict[str, int]:
    """``{"nz", "ngf", "nc"}`` from the first and last transposed-conv weights."""
    try:
        first = state_dict["main.0.weight"]  # (nz, 8 ngf, 4, 4)
        last = state_dict["main.12.weight"]  # (ngf, nc, 4, 4)
    except KeyError as e:
        raise WeightsError(f"not a DCGAN generator state dict (missing {e.args[0]})") from None
    return {"nz": int(first.shape[0]), "ngf": int(last.shape[0]), "nc": int(last.shape[1])}


def dcgan_from_state_dict(state_dict: dict[str, torch.Tensor]) -> DCGANGenerator:
    """A DCGANGenerator in eval mode (BatchNorm uses its running statistics) with ``state_dict``."""
    net = DCGANGenerator(**dims_from_state_dict(state_dict))
    try:
        net.load_state_dict(state_dict)
    except RuntimeError as e:
        raise WeightsError(f"DCGAN state dict does not fit the architecture: {str(e).splitlines()[0]}") from None
    return net.eval()


def load_dcgan(path) -> DCGANGenerator:
    """Load ``gan_face_generate/weights.tar`` (a torch file with key ``netG_state_dict``)."""
    try:
        blob = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as e:  # truncated / foreign file
        raise WeightsError(f"{path} cannot be read as a torch file: {type(e).__name__}") from None
    state = blob.get("netG_state_dict", blob) if isinstance(blob, dict) else None
    if not isinstance(state, dict):
        raise WeightsError(f"{path} holds no netG_state_dict")
    return dcgan_from_state_dict(state)


def latents(seed: int, indices, nz: int) -> torch.Tensor:
    """(len(indices), nz) standard-normal latents; sample ``i`` depends only on (seed, i).

    Drawing per index (not per batch) makes a sample reproducible whatever the batch size or the
    subset generated.
    """
    import numpy as np

    z = np.stack([np.random.default_rng([int(seed), int(i)]).standard_normal(nz) for i in indices])
    return torch.from_numpy(z.astype(np.float32))
