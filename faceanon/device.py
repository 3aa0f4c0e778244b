"""Picking the torch device from the user's ``--device`` (one rule for the pipeline and training),
how many CPU cores this process may use, and whether they compute bf16 natively."""

from __future__ import annotations

import functools
import os
import sys

from faceanon.errors import DeviceError


def available_cores() -> int:
    """CPU cores this process may run on (its affinity mask, e.g. a container's share)."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except (AttributeError, OSError):
        return max(1, os.cpu_count() or 1)


@functools.cache
def cpu_bf16() -> bool:
    """Whether this CPU computes bf16 natively (AVX512-BF16 or AMX), as torch sees it. Elsewhere
    (AVX2 only, e.g. the 2-core AMD EPYC of README "Speed") torch emulates bf16 autocast: a
    synthesized face took 983 ms there against 181 ms in plain fp32 (one thread)."""
    import torch

    cpu = getattr(torch, "cpu", None)
    checks = ("_is_avx512_bf16_supported", "_is_amx_tile_supported")
    return any(bool(getattr(cpu, name, lambda: False)()) for name in checks)


GPU_NODES = ("/dev/nvidiactl", "/dev/nvidia0", "/proc/driver/nvidia", "/dev/dxg", "/dev/kfd")
"""Device nodes of a GPU driver on Linux (NVIDIA; WSL2's CUDA; ROCm): without any, torch.cuda
cannot be available."""


def resolve_device(device: str = "auto") -> str:
    """"auto" -> "cuda" when available else "cpu"; "cuda" without CUDA or an unknown name -> DeviceError.

    On Linux with no GPU driver (:data:`GPU_NODES`) "auto" is "cpu" without importing torch: the
    default mode runs its networks in OpenVINO, and torch alone is ~185 MB of RSS (with it,
    ``load_anonymizer("auto")`` took 2.04-2.25 s against 0.76-0.84 s)."""
    if device == "cpu" or (device == "auto" and sys.platform.startswith("linux")
                           and not any(map(os.path.exists, GPU_NODES))):
        return "cpu"
    import torch

    if device == "auto":
        return "cuda" if torch.cuda.is_available() else "cpu"
    if device.startswith("cuda") and not torch.cuda.is_available():
        raise DeviceError("--device cuda was asked for but no CUDA device is available (use --device cpu)")
    if device != "cpu" and not device.startswith("cuda"):
        raise DeviceError(f"unknown device '{device}' (use auto, cpu or cuda)")
    return device
