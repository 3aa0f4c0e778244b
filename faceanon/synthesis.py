"""G^s ∘ G on face crops: crop -> (part map, new face). Batched and device-aware.

G (segmentation generator) maps a photo to part-map logits over ``PART_LABELS``; the arg-max map
is one-hot encoded and G^s (synthesis generator) renders a new face from it (paper Fig. 3). The
crop's identity never reaches G^s except through the part map, which carries shape and layout only.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from faceanon import weights
from faceanon.errors import DeviceError, WeightsError
from faceanon.types import N_PARTS

G_FILE = "G.pt"
G_S_FILE = "G_s.pt"


def resolve_device(device: str = "auto") -> str:
    """"auto" -> "cuda" when available else "cpu"; "cuda" without CUDA -> DeviceError."""
    import torch

    if device == "auto":
        return "cuda" if torch.cuda.is_available() else "cpu"
    if device.startswith("cuda") and not torch.cuda.is_available():
        raise DeviceError("--device cuda was asked for but no CUDA device is available (use --device cpu)")
    if device != "cpu" and not device.startswith("cuda"):
        raise DeviceError(f"unknown device '{device}' (use auto, cpu or cuda)")
    return device


def generators_installed(directory: Path | None = None) -> bool:
    """Whether G and G^s weight files are listed in the manifest and present."""
    return weights.has(G_FILE, directory) and weights.has(G_S_FILE, directory)


class Synthesizer:
    """Wraps ready G and G^s modules (eval mode, float32, on ``device``).

    ``input_size`` is S: crops must be (N, S, S, 3) uint8 RGB. ``seed`` fixes the noise z G^s draws
    (when it takes any), so a run is reproducible; with ``keys`` (the tracker's ids) each face's z
    depends only on (seed, key), so a tracked face keeps one new identity from frame to frame.
    ``smooth_parts`` applies a 3x3 majority vote to G's part map before G^s.
    """

    def __init__(self, G, G_s, *, input_size: int, device: str = "cpu", seed: int = 0, smooth_parts: bool = False):
        import torch

        self.G = G.to(device).eval()
        self.G_s = G_s.to(device).eval()
        self.input_size = int(input_size)
        self.device = device
        self.z_dim = int(getattr(G_s, "z_dim", 0) or 0)
        self.smooth_parts = smooth_parts
        self.seed = int(seed)
        self._gen = torch.Generator(device="cpu").manual_seed(self.seed)

    def __call__(self, crops: np.ndarray, keys=None) -> tuple[np.ndarray, np.ndarray]:
        """(N, S, S, 3) uint8 crops -> ((N, S, S, 3) uint8 new faces, (N, S, S) uint8 part maps).

        ``keys``: N ints (track ids) that fix each face's noise z; None draws z from the running
        generator."""
        import torch

        crops = np.asarray(crops)
        n, s = crops.shape[0], self.input_size
        if crops.shape[1:] != (s, s, 3) or crops.dtype != np.uint8:
            raise ValueError(f"expected (N, {s}, {s}, 3) uint8 crops, got {crops.shape} {crops.dtype}")
        if n == 0:
            return np.zeros((0, s, s, 3), np.uint8), np.zeros((0, s, s), np.uint8)
        with torch.inference_mode():
            x = torch.from_numpy(crops).to(self.device).permute(0, 3, 1, 2).float() / 127.5 - 1.0
            labels = self.G(x).argmax(1)
            onehot = torch.nn.functional.one_hot(labels, N_PARTS).permute(0, 3, 1, 2).float()
            if self.smooth_parts:
                # 3x3 majority vote against the isolated pixels (a dotted pattern) in G's maps.
                # Off by default: with the shipped weights it raised identity distance but cut the
                # share of results dlib's HOG still finds as faces from 5/5 to 2/5 (weights/README.md).
                pooled = torch.nn.functional.avg_pool2d(onehot, 3, stride=1, padding=1, count_include_pad=False)
                labels = pooled.argmax(1)
                onehot = torch.nn.functional.one_hot(labels, N_PARTS).permute(0, 3, 1, 2).float()
            if self.z_dim:
                z = self._noise(n, keys).to(self.device)
                fake = self.G_s(onehot, z=z)
            else:
                fake = self.G_s(onehot)
            faces = ((fake.clamp(-1, 1) + 1) * 127.5).round().byte().permute(0, 2, 3, 1).cpu().numpy()
        return faces, labels.byte().cpu().numpy()

    def _noise(self, n: int, keys):
        """(n, z_dim) float32 CPU noise: from the running generator, or one fixed z per key."""
        import torch

        if keys is None:
            return torch.randn(n, self.z_dim, generator=self._gen)
        keys = [int(k) for k in keys]
        if len(keys) != n:
            raise ValueError(f"expected {n} keys, got {len(keys)}")
        g = torch.Generator(device="cpu")
        return torch.stack([torch.randn(self.z_dim, generator=g.manual_seed(self.seed * 1_000_003 + k))
                            for k in keys])


def load_synthesizer(directory: Path | None = None, *, device: str = "cpu", seed: int = 0) -> Synthesizer:
    """Build the Synthesizer from ``weights/G.pt`` and ``weights/G_s.pt`` (sha256-verified)."""
    from faceanon.models import load_generator

    if not generators_installed(directory):
        raise WeightsError(
            "no generator weights are installed (weights/G.pt and weights/G_s.pt); "
            "use --mode blur, or train them with `faceanon train` and `faceanon export`"
        )
    g_blob = weights.load_named(G_FILE, directory)
    s_blob = weights.load_named(G_S_FILE, directory)
    size = int(g_blob.get("meta", {}).get("input_size", 0))
    if size <= 0 or size != int(s_blob.get("meta", {}).get("input_size", size)):
        raise WeightsError("G.pt and G_s.pt disagree on (or lack) meta.input_size")
    try:
        G, G_s = load_generator(g_blob), load_generator(s_blob)
    except (KeyError, RuntimeError, TypeError, ValueError) as e:
        raise WeightsError(f"generator weights do not fit their architecture: {e}") from None
    return Synthesizer(G, G_s, input_size=size, device=device, seed=seed)
