"""OpenVINO on the CPU: one compiled network, callable from any thread, numpy in and out.

Why: on this project's CPUs (AMX / AVX512-BF16) OpenVINO's bf16 kernels run our networks ~2-2.5x
faster than the alternatives: CenterFace at 1280x720 in 64 ms against onnxruntime fp32's 141 on
one thread (``benchmarks/bench_detector.py --threads 1``), and a synthesized face (G, donor parts,
G^s, blending) in 22.5 / 21.2 ms against torch bf16 autocast's 52.0 / 40.4 on one / two threads
(``benchmarks/bench_natural.py --speed``). A CPU without bf16 kernels (AVX2 only) gets fp32
compiles: a drawn face then takes 110 ms against torch fp32's 181 and torch's emulated bf16
autocast's 983 (one thread; G^s alone 99 ms, G 28), so nothing autocasts on such a CPU.

A network comes from an ONNX file (:meth:`OpenVinoModel.from_onnx`), from OpenVINO IR
(:meth:`OpenVinoModel.from_ir`, e.g. what :func:`save_ir` wrote of a :func:`trace`) or from a torch
module (:meth:`OpenVinoModel.from_torch`: traced once; the result is cached on disk under
``$FACEANON_CACHE/openvino``, keyed by a hash of the module's weights and the input shapes, so a
second start-up reads it back in ~0.3 s instead of tracing for ~4 s). A compiled model runs one
request at a time, so each calling thread compiles its own (two detecting threads sharing one
took turns: 68 against 35 ms per 1280x736 frame, a scratch timing); threads are not pinned to
cores, as torch and ffmpeg run beside.
"""

from __future__ import annotations

import functools
import hashlib
import importlib.util
import math
import os
import threading
import warnings
from pathlib import Path

import numpy as np

from faceanon.errors import DeviceError, WeightsError

# OpenVINO's model conversion reports usage to Google Analytics from a forked process unless told
# not to. A privacy tool sends nothing about its runs, and a fork of this multithreaded process
# (detector, torch and ffmpeg threads) deadlocked in the child (seen: 100+ children stuck in
# OpenVINO destructors, and a later subprocess spawn hung). Set before openvino is imported.
os.environ["OPENVINO_TELEMETRY_OPTOUT"] = "1"

PRECISIONS = ("bf16", "fp32")
STATIC_MIN_PIXELS = 512 * 512
"""A single image (batch 1) this large gets a compile for its exact shape (a whole frame)."""
STATIC_MAX = 4
"""Static compiles per thread, at most (each holds its own activations; never dropped)."""
CACHE_KEEP = 8
"""Traced networks kept in the cache (the most recently used; each shipped G^s is ~12 MB)."""


def available() -> bool:
    """Whether OpenVINO is installed (the ``fast`` extra)."""
    return importlib.util.find_spec("openvino") is not None


@functools.cache
def bf16_supported() -> bool:
    """Whether OpenVINO is installed and its CPU plugin has bf16 kernels on this CPU (asked once)."""
    if not available() or _x86_without_bf16():
        return False
    import openvino as ov

    return "BF16" in ov.Core().get_property("CPU", "OPTIMIZATION_CAPABILITIES")


def _x86_without_bf16(cpuinfo: str = "/proc/cpuinfo") -> bool:
    """Whether the CPU flags (Linux, x86) list neither AVX512-BF16 nor AMX-BF16, without which
    OpenVINO has no bf16 kernels: then importing OpenVINO just to ask (~0.2 s of every start-up,
    a blur run included) is skipped. False where the flags cannot be read: OpenVINO is asked."""
    flags = _cpu_flags(cpuinfo)
    return flags is not None and not ({"avx512_bf16", "amx_bf16"} & flags)


INT8_FLAGS = frozenset({"avx512_vnni", "avx_vnni", "amx_int8"})
"""CPU flags of int8 dot-product instructions, which OpenVINO's int8 kernels run on."""


@functools.cache
def int8_fast(cpuinfo: str = "/proc/cpuinfo") -> bool:
    """Whether OpenVINO is installed and the CPU (Linux, x86) has int8 dot-product instructions
    (:data:`INT8_FLAGS`): there the int8 G and G^s run ~1.6x faster than bf16 (a 2-core AMD EPYC
    with AVX512-VNNI and -BF16, no AMX: G^s 33.2 -> 21.1 ms, G 8.4 -> 5.0 ms, one thread). False
    where the flags cannot be read."""
    flags = _cpu_flags(cpuinfo)
    return available() and bool(flags and INT8_FLAGS & flags)


def _cpu_flags(cpuinfo: str) -> set[str] | None:
    """The CPU's flags from ``cpuinfo`` (Linux, x86), or None where there are none to read."""
    try:
        with open(cpuinfo, encoding="ascii", errors="replace") as f:
            line = next((line for line in f if line.startswith("flags")), "")
    except OSError:
        return None
    return set(line.split(":", 1)[-1].split()) if line else None


class OpenVinoModel:
    """A network compiled for the CPU in ``precision`` ("bf16" or "fp32") with ``threads`` threads
    per calling thread (None: OpenVINO's choice). ``model(*arrays) -> list of float32 arrays``, in
    the network's output order; ``model.run(dict)`` takes inputs by name.
    """

    def __init__(self, model, *, precision: str = "bf16", threads: int | None = None, name: str = "") -> None:
        import openvino as ov

        if precision not in PRECISIONS:
            raise DeviceError(f"OpenVINO runs networks in bf16 or fp32, not {precision!r}")
        if precision == "bf16" and not bf16_supported():
            raise DeviceError("this CPU has no bf16 kernels for OpenVINO; use fp32")
        self._ov = ov
        self._core = ov.Core()
        self._model = model
        self._input_names = [i.get_any_name() for i in model.inputs]
        self._config = {"INFERENCE_PRECISION_HINT": "bf16" if precision == "bf16" else "f32",
                        "PERFORMANCE_HINT": "LATENCY", "ENABLE_CPU_PINNING": False}
        if threads is not None:
            self._config["INFERENCE_NUM_THREADS"] = int(threads)
        self._local = threading.local()
        self.precision = precision
        self.name = name or f"openvino:{precision}"
        self._request()  # compile now: a bad network fails at load time, not on the first frame
        # ... and run once here, in the constructing thread: OpenVINO's Python binding initializes
        # a static table on the first tensor access, and two threads making that first access at
        # once deadlocked (the C++ static's guard against the GIL; seen once, two detecting
        # threads on the crowded clip). Free dimensions get 1 (batch) or 32 (sizes).
        zeros = [np.zeros([d.get_length() if d.is_static else (1 if j == 0 else 32)
                           for j, d in enumerate(i.get_partial_shape())], i.get_element_type().to_dtype())
                 for i in model.inputs]
        request = self._request(tuple(z.shape for z in zeros))
        request.infer(zeros)
        for o in request.model_outputs:
            request.get_tensor(o).data.copy()

    @classmethod
    def from_onnx(cls, path: Path, *, image_input: bool = False, **kwargs) -> OpenVinoModel:
        """Read an ONNX file. ``image_input``: its (only) input, float32 NCHW, takes (N, H, W, C)
        uint8 images instead; the conversion runs inside the compiled network."""
        import openvino as ov

        model = _read(path)
        if image_input:
            from openvino.preprocess import PrePostProcessor

            ppp = PrePostProcessor(model)
            ppp.input().tensor().set_element_type(ov.Type.u8).set_layout(ov.Layout("NHWC"))
            ppp.input().model().set_layout(ov.Layout("NCHW"))
            ppp.input().preprocess().convert_element_type(ov.Type.f32)
            model = ppp.build()
        return cls(model, **kwargs)

    @classmethod
    def from_ir(cls, path: Path, **kwargs) -> OpenVinoModel:
        """Read OpenVINO IR (``path`` the .xml, its weights the .bin beside it), e.g. one
        :func:`save_ir` wrote; a file OpenVINO cannot read is a WeightsError."""
        return cls(_read(path), **kwargs)

    @classmethod
    def from_torch(cls, module, example_inputs: tuple, *, cache: Path | None = None, **kwargs) -> OpenVinoModel:
        """Trace ``module`` (:func:`trace`). The traced network is cached as OpenVINO IR in ``cache``
        (default ``$FACEANON_CACHE/openvino``), keyed by a hash of the module's weights and the
        input shapes; a cache that cannot be read or written is skipped, never an error."""
        import openvino as ov

        from faceanon.registry import cache_dir

        shapes = [tuple(t.shape[1:]) for t in example_inputs]
        path = Path(cache or cache_dir() / "openvino") / f"{_fingerprint(module, shapes)}.xml"
        model = None
        if path.is_file():
            try:
                model = ov.Core().read_model(str(path))
                path.touch()  # most recently used: kept by _prune
            except Exception:  # a damaged cache entry: trace again below and overwrite it
                model = None
        if model is None:
            model = trace(module, example_inputs)
            try:
                save_ir(model, path)
                _prune(path.parent)
            except OSError:
                pass
        return cls(model, **kwargs)

    def _request(self, shapes: tuple | None = None):
        """This thread's infer request for inputs of ``shapes``: a compile for exactly that shape
        when it is one whole image (batch 1, at least ``STATIC_MIN_PIXELS``; the first
        ``STATIC_MAX`` such shapes), else the dynamic-shape compile. Video repeats its frame size:
        on the crowded 720p clip a whole-frame CenterFace pass took 65 ms static against 76
        dynamic, one thread (a scratch timing, not kept). Since the dynamic request then only ever
        runs crops, it never holds a whole frame's activations beside the static one (compiling
        the frame shape only after 8 frames peaked at 740 / 1041 MB against 486 / 782 at 1080p,
        benchmarks/bench_memory.py). Batches of crops stay dynamic: compiled static, they were
        slower in the same scratch timing (24 against 12 ms of rechecks per frame)."""
        local = self._local
        if not hasattr(local, "dynamic"):
            local.dynamic = self._core.compile_model(self._model, "CPU", self._config).create_infer_request()
            local.static = {}
        if shapes is None:
            return local.dynamic
        request = local.static.get(shapes)
        if request is not None:
            return request
        first = shapes[0]
        # pixels of a (1, C, H, W) float or (1, H, W, C) image input: C is the smallest of the three
        whole_image = len(first) == 4 and first[0] == 1 and math.prod(first[1:]) // min(first[1:]) >= STATIC_MIN_PIXELS
        if not whole_image or len(local.static) >= STATIC_MAX:
            return local.dynamic
        model = self._model.clone()
        model.reshape({model.inputs[i]: self._ov.PartialShape(list(s)) for i, s in enumerate(shapes)})
        request = local.static[shapes] = self._core.compile_model(model, "CPU", self._config).create_infer_request()
        return request

    def run(self, inputs: dict) -> dict[str, np.ndarray]:
        """Inputs by name -> {output name: array} (copies: the request reuses its buffers)."""
        request = self._request(tuple(tuple(inputs[n].shape) for n in self._input_names))
        request.infer(inputs)
        return {o.get_any_name(): request.get_tensor(o).data.copy() for o in request.model_outputs}

    def __call__(self, *arrays: np.ndarray) -> list[np.ndarray]:
        arrays = [np.ascontiguousarray(a, dtype=np.float32) for a in arrays]
        request = self._request(tuple(a.shape for a in arrays))
        request.infer(arrays)
        return [request.get_tensor(o).data.copy() for o in request.model_outputs]


def _read(path: Path):
    """The OpenVINO model in ``path`` (ONNX, or IR's .xml); WeightsError when OpenVINO cannot read it."""
    import openvino as ov

    try:
        return ov.Core().read_model(str(path))
    except Exception as e:  # OpenVINO raises its own RuntimeError subclasses
        raise WeightsError(f"OpenVINO cannot read {path}: {type(e).__name__}: {e}") from None


def trace(module, example_inputs: tuple):
    """An OpenVINO model of torch ``module`` (eval mode, float32) traced on ``example_inputs`` (torch
    tensors); their first dimension, the batch, stays free."""
    import openvino as ov
    import torch

    with torch.no_grad(), warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the tracer's notes on our shape checks are not the user's business
        model = ov.convert_model(module.float().eval(), example_input=tuple(example_inputs))
    model.reshape({model.inputs[i]: ov.PartialShape([-1, *t.shape[1:]]) for i, t in enumerate(example_inputs)})
    return model


def save_ir(model, path: Path) -> None:
    """Write ``model`` as IR at ``path`` (.xml, and its .bin beside it), fp32 weights, through a
    temporary name per process and thread (folder workers write at once). OSError when it cannot."""
    import openvino as ov

    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(f".{os.getpid()}-{threading.get_ident()}.tmp.xml")
    ov.save_model(model, str(tmp), compress_to_fp16=False)
    tmp.with_suffix(".bin").replace(path.with_suffix(".bin"))
    tmp.replace(path)


def _fingerprint(module, shapes) -> str:
    """sha256 of the module's architecture (its repr), weights and input shapes, and the OpenVINO version."""
    import openvino as ov

    h = hashlib.sha256(f"{type(module).__module__}|{module!r}|{shapes}|{ov.__version__}".encode())
    for name, tensor in module.state_dict().items():
        h.update(name.encode())
        h.update(tensor.detach().float().contiguous().cpu().numpy().tobytes())
    return h.hexdigest()[:32]


def _prune(folder: Path, keep: int = CACHE_KEEP) -> None:
    """Delete all but the ``keep`` most recently used cache entries (.xml + .bin) in ``folder``."""
    entries = sorted((p for p in folder.glob("*.xml") if not p.name.endswith(".tmp.xml")),
                     key=lambda p: p.stat().st_mtime, reverse=True)
    for old in entries[keep:]:
        old.unlink(missing_ok=True)
        old.with_suffix(".bin").unlink(missing_ok=True)
