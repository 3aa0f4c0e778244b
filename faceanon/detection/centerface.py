"""CenterFace (the ONNX export shipped by deface, MIT) behind the :class:`Detector` protocol.

Model I/O (facts of the export): input ``input.1`` float32 NCHW **RGB** in 0..255 (no mean/std),
height and width multiples of 32. Four outputs at stride 4, each (1, C, H/4, W/4):

- ``537`` heatmap (C=1): face-centre score in [0, 1];
- ``538`` scale (C=2): log(box height / 4), log(box width / 4);
- ``539`` offset (C=2): sub-cell centre offset (y, x) in cells;
- ``540`` landmarks (C=10): for point j, channel 2j is y and 2j+1 is x, as a fraction of the box
  height / width from the box's top-left corner.

Three backends run the same file: ``cv2.dnn`` (no extra dependency), onnxruntime (faster, see
``benchmarks/bench_detector.py``) and OpenVINO (bf16 on CPUs with AMX / AVX512-BF16: a 1280x720
frame in 64 against onnxruntime fp32's 141 ms, ``benchmarks/bench_detector.py --threads 1``); a
fourth, torch, runs the same network from ``centerface.pt`` (:class:`TorchNet`: the GPU path). All are
built from a file path that the caller has verified
(``faceanon.weights.resolve``); constructing a backend reads the file but never picks a device on its
own (the factory passes one).
"""

from __future__ import annotations

from pathlib import Path
from typing import Protocol

import cv2
import numpy as np

from faceanon import geometry
from faceanon.errors import DeviceError, WeightsError
from faceanon.types import Detections, Frame, check_frame

INPUT_NAME = "input.1"
OUTPUT_NAMES = ("537", "538", "539", "540")
STRIDE = 4
ALIGN = 32


class CenterFaceNet(Protocol):
    """A runnable CenterFace network: ``run(batch) -> (heatmap, scale, offset, landmarks)``.

    ``batch`` is (N, H, W, 3) uint8 RGB with H, W multiples of 32 (:func:`to_batch`); each backend
    turns it into the file's float NCHW input its own way. Outputs as described in the module
    docstring. ``name`` says which backend/provider runs it (for logs and benchmarks).
    """

    name: str

    def run(self, batch: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]: ...


class OpenCVNet:
    """CenterFace through ``cv2.dnn.readNetFromONNX`` (CPU; accepts any input size as exported)."""

    def __init__(self, path: Path, *, threads: int | None = None) -> None:
        try:
            self._net = cv2.dnn.readNetFromONNX(str(path))
        except cv2.error as e:
            raise WeightsError(f"OpenCV cannot read the detector {path}: {str(e).strip().splitlines()[-1]}") from None
        if threads is not None:
            cv2.setNumThreads(threads)
        self.name = "opencv"

    def run(self, batch: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        self._net.setInput(as_blob(batch), INPUT_NAME)
        outs = self._net.forward(list(OUTPUT_NAMES))
        return tuple(np.asarray(o) for o in outs)  # type: ignore[return-value]


class OrtNet:
    """CenterFace through onnxruntime (the shipped files have symbolic input height and width, see
    tools/convert_centerface.py; fp32 or the int8 QDQ file, whichever ``path`` is).

    ``device``: "cpu" asks for CPUExecutionProvider only (onnxruntime >= 1.32 would otherwise try
    the Azure provider first); "cuda" puts CUDAExecutionProvider first and raises
    :class:`DeviceError` when the installed onnxruntime has no CUDA provider.
    """

    def __init__(self, path: Path, *, device: str = "cpu", threads: int | None = None) -> None:
        import onnxruntime as ort

        available = ort.get_available_providers()
        if device == "cuda":
            if "CUDAExecutionProvider" not in available:
                raise DeviceError("the installed onnxruntime has no CUDA provider (install onnxruntime-gpu)")
            providers = ["CUDAExecutionProvider", "CPUExecutionProvider"]
        elif device == "cpu":
            providers = ["CPUExecutionProvider"]
        else:
            raise DeviceError(f"unknown detector device {device!r} (cpu or cuda)")
        opts = ort.SessionOptions()
        opts.log_severity_level = 3  # the export's benign warnings are not the user's business
        # No pre-planned memory pattern: with it a 1080p pass peaked ~290 MB higher, and the
        # sizes change all the time (frames, refine and recheck crops). Idle threads sleep instead
        # of spinning: they would otherwise hold the cores while torch (G, G^s) runs next in the
        # same process (2-thread synthesis 95 -> 65 ms per face). Both together: a 1280x736 pass
        # 2-4 % slower (benchmarks/bench_large_frames.py).
        opts.enable_mem_pattern = False
        opts.add_session_config_entry("session.intra_op.allow_spinning", "0")
        if threads is not None:
            opts.intra_op_num_threads = threads
        try:
            self._sess = ort.InferenceSession(str(path), opts, providers=providers)
        except Exception as e:  # onnxruntime raises its own Fail/InvalidGraph types
            raise WeightsError(f"onnxruntime cannot load the detector {path}: {type(e).__name__}: {e}") from None
        self.providers = self._sess.get_providers()
        self.name = "onnxruntime:" + self.providers[0].replace("ExecutionProvider", "").lower()

    def run(self, batch: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        return tuple(self._sess.run(list(OUTPUT_NAMES), {INPUT_NAME: as_blob(batch)}))  # type: ignore[return-value]


class OpenVinoNet:
    """CenterFace through OpenVINO's CPU plugin (:class:`faceanon.inference.OpenVinoModel`),
    ``precision`` "bf16" (AMX / AVX512-BF16 kernels) or "fp32". Each detecting thread runs its own
    compiled copy (2 concurrent 1280x736 passes: 68 ms per frame sharing one, 35 ms with one per
    thread; a scratch timing). Input height and width are dynamic, as in the file. The compiled
    network takes the uint8 NHWC batch itself (OpenVINO converts it inside, fused with the first
    layer): 1280x736 passes 61-62 against 66 ms with the float blob made in numpy, 28-30.5 against
    25.4-26.7 passes/s two at a time, the same outputs (a scratch timing, 1 thread each); the
    whole blur run on the crowded 720p clip took ~3 % less CPU time (34.5 against 35.6 s, 300 frames)."""

    def __init__(self, path: Path, *, precision: str = "bf16", threads: int | None = None) -> None:
        from faceanon.inference import OpenVinoModel

        self._model = OpenVinoModel.from_onnx(path, precision=precision, threads=threads, image_input=True)
        self.name = self._model.name

    def run(self, batch: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        out = self._model.run({INPUT_NAME: batch})
        return tuple(out[name] for name in OUTPUT_NAMES)  # type: ignore[return-value]


class TorchNet:
    """CenterFace in torch, from ``weights/centerface.pt`` (the same network as ``centerface.onnx``,
    written by ``tools/convert_centerface.py --torch`` as a graph program with float16 weights, run
    by :class:`faceanon.models.onnx_graph.OnnxGraph`): the detector on CUDA without onnxruntime-gpu.

    ``device``: "cuda" or "cpu". ``dtype``: "float16" (the default on CUDA: the weights' own
    precision, channels_last) or "float32" (the default on the CPU, where torch's float16
    convolutions are slow). The uint8 batch goes to the device as it is and is converted there.
    """

    def __init__(self, path: Path, *, device: str = "cuda", dtype: str | None = None,
                 threads: int | None = None) -> None:
        import torch

        from faceanon.models.onnx_graph import OnnxGraph

        if device == "cuda" and not torch.cuda.is_available():
            raise DeviceError("the detector's torch backend was asked for CUDA, but no CUDA device is available")
        if device not in ("cuda", "cpu"):
            raise DeviceError(f"unknown detector device {device!r} (cpu or cuda)")
        dtype = dtype or ("float16" if device == "cuda" else "float32")
        if dtype not in ("float16", "float32"):
            raise DeviceError(f"the detector's torch backend runs float16 or float32, not {dtype!r}")
        try:
            program = torch.load(path, map_location="cpu", weights_only=True)
            net = OnnxGraph(program)
        except WeightsError:
            raise
        except Exception as e:  # a truncated or foreign file: pickle / zip errors of many kinds
            raise WeightsError(f"cannot read the detector {path}: {type(e).__name__}: {e}") from None
        if threads is not None and device == "cpu":
            torch.set_num_threads(threads)
        self._torch = torch
        self._dtype = getattr(torch, dtype)
        self._device = torch.device(device)
        self._net = net.eval().to(self._device, self._dtype)
        if device == "cuda":
            self._net = self._net.to(memory_format=torch.channels_last)
        self.name = f"torch:{device}:{dtype}"

    def run(self, batch: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        torch = self._torch
        with torch.inference_mode():
            x = torch.from_numpy(np.ascontiguousarray(batch)).to(self._device)
            # NHWC uint8 -> NCHW float: a permuted view, which is channels_last memory already
            x = x.permute(0, 3, 1, 2).to(self._dtype)
            outs = self._net(x)
            return tuple(o.float().cpu().numpy() for o in outs)  # type: ignore[return-value]


def decode(
    heatmap: np.ndarray, scale: np.ndarray, offset: np.ndarray, landmarks: np.ndarray, threshold: float,
    index: int = 0,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Network outputs of batch item ``index`` -> (boxes (N,4), scores (N,), landmarks (N,5,2)), input px.

    Every heatmap cell above ``threshold`` gives one candidate box (no NMS here); boxes are not
    clipped. Vectorized over cells.
    """
    i = index
    hm = heatmap[i, 0]
    ys, xs = np.nonzero(hm > threshold)
    scores = hm[ys, xs].astype(np.float32)
    h = np.exp(scale[i, 0, ys, xs]) * STRIDE
    w = np.exp(scale[i, 1, ys, xs]) * STRIDE
    cy = (ys + offset[i, 0, ys, xs] + 0.5) * STRIDE
    cx = (xs + offset[i, 1, ys, xs] + 0.5) * STRIDE
    x1, y1 = cx - w / 2, cy - h / 2
    boxes = np.stack([x1, y1, x1 + w, y1 + h], axis=1).astype(np.float32)
    lm = landmarks[i][:, ys, xs].reshape(5, 2, -1)  # (point, (y, x), N)
    lms = np.stack([lm[:, 1] * w + x1, lm[:, 0] * h + y1], axis=-1)  # (point, N, 2)
    return boxes, scores, np.ascontiguousarray(lms.transpose(1, 0, 2), dtype=np.float32)


def to_batch(images: list[np.ndarray]) -> np.ndarray:
    """Same-size (H, W, 3) uint8 RGB images -> (N, H', W', 3) uint8, H', W' the next multiples of 32.

    The padding (bottom and right) is black; it shifts no coordinate, unlike a resize to the
    aligned size, which would stretch the face.
    """
    h, w = images[0].shape[:2]
    hp, wp = -(-h // ALIGN) * ALIGN, -(-w // ALIGN) * ALIGN
    if len(images) == 1 and (hp, wp) == (h, w):
        return np.ascontiguousarray(images[0])[None]
    batch = np.zeros((len(images), hp, wp, 3), np.uint8)
    for i, image in enumerate(images):
        batch[i, :h, :w] = image
    return batch


def as_blob(batch: np.ndarray) -> np.ndarray:
    """(N, H, W, 3) uint8 -> the file's input: (N, 3, H, W) float32 RGB 0..255."""
    return np.ascontiguousarray(batch.transpose(0, 3, 1, 2), dtype=np.float32)


def resize(image: np.ndarray, width: int, height: int) -> np.ndarray:
    """Resize with area averaging when shrinking (no aliasing of small faces), bilinear otherwise."""
    if (width, height) == (image.shape[1], image.shape[0]):
        return image
    shrink = width * height < image.shape[0] * image.shape[1]
    return cv2.resize(image, (width, height), interpolation=cv2.INTER_AREA if shrink else cv2.INTER_LINEAR)


def empty() -> Detections:
    """No faces, with an empty landmark array (so concatenation keeps landmarks)."""
    return Detections(np.zeros((0, 4), np.float32), np.zeros((0,), np.float32), np.zeros((0, 5, 2), np.float32))


class CenterFaceDetector:
    """CenterFace on one frame: ``detect(frame) -> Detections`` in frame pixels.

    ``net``: a ready :class:`CenterFaceNet` (``OpenCVNet``, ``OrtNet``, ``OpenVinoNet``, ``TorchNet``).
    ``threshold``: minimum heatmap score (checked once, by :class:`~faceanon.config.DetectionConfig`). ``nms_iou``: IoU
    above which candidate boxes of one face are merged.
    ``input_max``: when set, frames whose longer side exceeds it are downscaled to it before the
    network runs (boxes are mapped back); None runs at native resolution. Boxes are clipped to the
    frame.
    """

    def __init__(self, net: CenterFaceNet, *, threshold: float = 0.5, nms_iou: float = 0.4,
                 input_max: int | None = None) -> None:
        if input_max is not None and input_max < ALIGN:
            raise ValueError(f"input_max must be >= {ALIGN}, got {input_max}")
        self.net = net
        self.threshold = float(threshold)
        self.nms_iou = float(nms_iou)
        self.input_max = input_max

    @property
    def name(self) -> str:
        return f"centerface[{self.net.name}]"

    def detect(self, frame: Frame) -> Detections:
        return self.detect_batch([frame])[0]

    def detect_batch(self, frames: list[Frame]) -> list[Detections]:
        """:meth:`detect` for several frames of one size in one network run (crops, tiles)."""
        if not frames:
            return []
        for f in frames:
            check_frame(f)
        fh, fw = frames[0].shape[:2]
        if any(f.shape[:2] != (fh, fw) for f in frames):
            raise ValueError("detect_batch needs frames of one size")
        s = 1.0
        if self.input_max is not None and max(fh, fw) > self.input_max:
            s = self.input_max / max(fh, fw)
        iw, ih = max(1, round(fw * s)), max(1, round(fh * s))
        outs = self.net.run(to_batch([resize(f, iw, ih) for f in frames]))
        return [self._finish(outs, i, fw / iw, fh / ih, fw, fh) for i in range(len(frames))]

    def _finish(self, outs, index: int, sx: float, sy: float, fw: int, fh: int) -> Detections:
        boxes, scores, lms = decode(*outs, threshold=self.threshold, index=index)
        if len(boxes) == 0:
            return empty()
        keep = geometry.nms(boxes, scores, self.nms_iou)
        boxes, scores, lms = boxes[keep], scores[keep], lms[keep]
        boxes = geometry.clip(boxes * np.array([sx, sy, sx, sy], np.float32), fw, fh)
        lms = lms * np.array([sx, sy], np.float32)
        ok = (boxes[:, 2] > boxes[:, 0]) & (boxes[:, 3] > boxes[:, 1])
        return Detections(boxes[ok], scores[ok], lms[ok])
