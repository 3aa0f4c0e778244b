"""Picking the torch device from the user's ``--device`` (one rule for the pipeline and training)."""

from __future__ import annotations

from faceanon.errors import DeviceError


def resolve_device(device: str = "auto") -> str:
    """"auto" -> "cuda" when available else "cpu"; "cuda" without CUDA or an unknown name -> DeviceError."""
    import torch

    if device == "auto":
        return "cuda" if torch.cuda.is_available() else "cpu"
    if device.startswith("cuda") and not torch.cuda.is_available():
        raise DeviceError("--device cuda was asked for but no CUDA device is available (use --device cpu)")
    if device != "cpu" and not device.startswith("cuda"):
        raise DeviceError(f"unknown device '{device}' (use auto, cpu or cuda)")
    return device
