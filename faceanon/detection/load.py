"""The one factory that turns a :class:`~faceanon.config.DetectionConfig` into a ready detector."""

from __future__ import annotations

import importlib.util
import warnings
from pathlib import Path

from faceanon import device as devices
from faceanon import inference, weights
from faceanon.config import DetectionConfig
from faceanon.detection.base import Detector
from faceanon.detection.centerface import CenterFaceDetector, OpenCVNet, OpenVinoNet, OrtNet, TorchNet
from faceanon.detection.tiled import TiledDetector
from faceanon.errors import ConfigError, DeviceError

WEIGHTS = {"fp32": "centerface.onnx", "int8": "centerface_int8.onnx", "torch": "centerface.pt"}
BACKENDS = ("auto", "opencv", "onnxruntime", "openvino", "torch")
CANDIDATE_THRESHOLD = 0.02
"""Whole-frame candidates this weak are still rechecked on upscaled crops (``TiledDetector``): at
1080p 17 of 18 20-px faces score >= 0.02 (15 of 18 >= 0.05), with ~30 background candidates per frame
(1 at 0.05); at most ``TiledDetector.recheck_max`` of them are rechecked. (With the int8 file,
0.01 and 64 rechecks were needed to keep fp32's recall at 16-20 px, at the cost of up to 64 more
crops per frame: see README "Speed".)"""

# "auto" picks onnxruntime when installed: benchmarks/bench_detector.py, 2 busy cores, onnxruntime
# 1.32 vs cv2 5.1 dnn (both fp32): onnxruntime 1.3-1.4x faster at 640x360, 1280x720 and 1920x1080.


def onnxruntime_available() -> bool:
    return importlib.util.find_spec("onnxruntime") is not None


def _cuda_provider() -> bool:
    if not onnxruntime_available():
        return False
    import onnxruntime as ort

    return "CUDAExecutionProvider" in ort.get_available_providers()


def resolve_precision(precision: str, backend: str = "auto", cuda: bool = False) -> str:
    """``DetectionConfig.precision`` "auto" -> "bf16" where OpenVINO can run it (backend "auto" or
    "openvino", no CUDA detector, a CPU with bf16 kernels), else "fp32"; other values unchanged."""
    if precision != "auto":
        return precision
    if backend in ("auto", "openvino") and not cuda and inference.bf16_supported():
        return "bf16"
    return "fp32"


def _openvino(path: Path, precision: str, threads: int | None, named: bool) -> OpenVinoNet | None:
    """The OpenVINO network, or None (with a warning) when it cannot be compiled and the precision
    was only "auto"'s choice; a precision asked for by name raises instead."""
    try:
        return OpenVinoNet(path, precision=precision, threads=threads)
    except Exception as e:
        if named:
            raise
        warnings.warn(f"OpenVINO could not compile the detector ({type(e).__name__}: {e}); running it in fp32",
                      RuntimeWarning, stacklevel=3)
        return None


def load_detector(config: DetectionConfig, backend: str = "auto", device: str = "cpu",
                  threads: int | None = None, weights_dir: Path | None = None) -> Detector:
    """Build the configured face detector (CenterFace from ``weights/``, sha256-checked:
    ``centerface.onnx``, or with onnxruntime on the CPU and ``config.precision == "int8"`` the int8
    file for the whole-frame pass and the fp32 one for the small crops).

    ``backend``: "opencv" (cv2.dnn, CPU, no extra dependency), "onnxruntime" (needs the ``fast``
    extra), "openvino" (``fast`` extra; CPU only, bf16 or fp32) or "auto": OpenVINO when the
    precision resolves to bf16 (:func:`resolve_precision`), else onnxruntime when installed, else
    opencv.
    "torch" (``weights/centerface.pt``, the same network run by torch: float16 on CUDA, float32 on
    the CPU).
    ``device``: "cpu", "cuda" or "auto". With "cuda"/"auto" and backend "auto" the detector runs on
    the GPU when there is one: through onnxruntime's CUDA provider when the installed onnxruntime
    has it (onnxruntime-gpu), else in torch (the backend "torch"), which any CUDA build of torch
    runs. "cuda" with an explicit ``backend="onnxruntime"`` and no CUDA provider raises
    :class:`DeviceError`; ``backend="torch"`` with "cuda" and no CUDA device too. Without a GPU,
    "auto" runs on the CPU (``detector.name`` says where it runs). ``threads``: CPU
    threads for the backend (None = its default). ``weights_dir``: the weights folder (default
    ``faceanon.weights.weights_dir()``).

    Returns a :class:`TiledDetector` (detect-size, small-face recheck and tiles per ``config``) or,
    with ``config.tile == "off"``, a plain :class:`CenterFaceDetector`.
    Raises :class:`~faceanon.errors.WeightsError` for a missing or corrupt weight file,
    :class:`~faceanon.errors.ConfigError` for an unknown or unavailable backend.
    """
    if backend not in BACKENDS:
        raise ConfigError(f"unknown detector backend {backend!r} (choose from {', '.join(BACKENDS)})")
    if device not in ("cpu", "cuda", "auto"):
        raise DeviceError(f"unknown device {device!r} (cpu, cuda or auto)")
    if backend == "onnxruntime" and not onnxruntime_available():
        raise ConfigError("detector backend onnxruntime is not installed (pip install 'faceanon[fast]')")
    want_cuda = device in ("cuda", "auto") and _cuda_provider()
    if backend == "onnxruntime" and device == "cuda" and not want_cuda:
        raise DeviceError("--device cuda: the installed onnxruntime has no CUDA provider (install onnxruntime-gpu)")
    if backend == "torch" or (backend == "auto" and device != "cpu" and not want_cuda):
        gpu = device != "cpu" and devices.resolve_device("auto") == "cuda"
        if backend == "torch" and device == "cuda" and not gpu:
            raise DeviceError("--device cuda was asked for but no CUDA device is available (use --device cpu)")
        if backend == "torch" and config.precision not in ("auto", "fp32"):
            raise ConfigError(f"detector precision {config.precision} runs on the CPU backends, not torch")
        if gpu:  # like the CUDA provider, the torch path runs the float network (int8 / bf16 are CPU speed-ups)
            return _wrap(TorchNet(weights.resolve(WEIGHTS["torch"], weights_dir), device="cuda"), config)
        if backend == "torch":
            return _wrap(TorchNet(weights.resolve(WEIGHTS["torch"], weights_dir), device="cpu", threads=threads),
                         config)
    if backend == "openvino" and not inference.available():
        raise ConfigError("detector backend openvino is not installed (pip install 'faceanon[fast]')")
    precision = resolve_precision(config.precision, backend, want_cuda)
    if precision == "bf16" and backend not in ("auto", "openvino"):
        raise ConfigError(f"detector precision bf16 runs on the openvino backend, not {backend}")
    if precision == "bf16" and not inference.available():
        raise ConfigError("detector precision bf16 needs OpenVINO (pip install 'faceanon[fast]')")
    if precision == "int8" and backend == "openvino":
        raise ConfigError("the int8 detector file runs on the onnxruntime backend, not openvino")
    if backend == "auto":
        if precision == "bf16":
            backend = "openvino"
        else:
            backend = "onnxruntime" if onnxruntime_available() else "opencv"
    fine = None
    if backend == "openvino":
        net = _openvino(weights.resolve(WEIGHTS["fp32"], weights_dir), precision, threads,
                        named=config.precision != "auto")
        if net is None:  # bf16 was only this CPU's speed-up: the same file in fp32 finds the same faces
            backend = "onnxruntime" if onnxruntime_available() else "opencv"
    if backend == "onnxruntime":
        ort_device = "cuda" if want_cuda else "cpu"
        net = OrtNet(weights.resolve(WEIGHTS["fp32"], weights_dir), device=ort_device, threads=threads)
        # int8 QDQ is a CPU (VNNI/AMX) speed-up for the whole-frame pass; the CUDA provider runs
        # the float file, and so do the small crops (see TiledDetector's ``fine``).
        if precision == "int8" and not want_cuda:
            fine = net
            net = OrtNet(weights.resolve(WEIGHTS["int8"], weights_dir), device=ort_device, threads=threads)
    elif backend == "opencv":
        net = OpenCVNet(weights.resolve(WEIGHTS["fp32"], weights_dir), threads=threads)

    return _wrap(net, config, fine)


def _wrap(net, config: DetectionConfig, fine=None) -> Detector:
    """The network as the configured detector: plain, or with the small-face recheck and tiles."""
    if config.tile == "off":
        return CenterFaceDetector(net, threshold=config.threshold, nms_iou=config.nms_iou,
                                  input_max=config.detect_size)
    candidates = min(config.threshold, CANDIDATE_THRESHOLD)
    inner = CenterFaceDetector(net, threshold=candidates, nms_iou=config.nms_iou)
    if fine is not None:
        fine = CenterFaceDetector(fine, threshold=candidates, nms_iou=config.nms_iou)
    return TiledDetector(inner, threshold=config.threshold, nms_iou=config.nms_iou,
                         detect_size=config.detect_size, tiles=config.tile == "on", tile_size=config.tile_size,
                         tile_overlap=config.tile_overlap, fine=fine)
