"""The detector in torch (the CUDA path without onnxruntime-gpu): the ONNX-graph interpreter on a
tiny random network, the shipped ``weights/centerface.pt`` against onnxruntime on real photos and
a small face, the factory's choice of backend, and bad files.

Real photos: scikit-image astronaut (public domain) and tests/data/obama.jpg / biden.jpg (see
test_detection.py). The CUDA test at the end skips without a CUDA device.
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import cv2
import numpy as np
import pytest
import torch
from torch import nn

from faceanon import geometry, weights
from faceanon.config import DetectionConfig
from faceanon.detection import CenterFaceDetector, load_detector, onnxruntime_available
from faceanon.detection import load as detection_load
from faceanon.detection.centerface import OrtNet, TorchNet
from faceanon.errors import ConfigError, DeviceError, WeightsError
from faceanon.models.onnx_graph import FORMAT, OnnxGraph

skimage_data = pytest.importorskip("skimage.data")

DATA = Path(__file__).parent / "data"
PHOTOS = (("astronaut", (185, 65, 265, 175)), ("obama.jpg", (105, 25, 170, 115)), ("biden.jpg", (94, 42, 156, 123)))


def photo(name: str) -> np.ndarray:
    if name == "astronaut":
        return skimage_data.astronaut()
    return np.ascontiguousarray(cv2.imread(str(DATA / name))[:, :, ::-1])


# --- the interpreter on a tiny random network ---------------------------------------------------------


class Tiny(nn.Module):
    """Conv (stride 2, grouped) -> BN -> ReLU -> ConvTranspose, + a 1x1 skip, -> two heads."""

    def __init__(self) -> None:
        super().__init__()
        self.c1 = nn.Conv2d(3, 8, 3, stride=2, padding=1)
        self.dw = nn.Conv2d(8, 8, 3, padding=1, groups=8)
        self.bn = nn.BatchNorm2d(8).eval()
        self.up = nn.ConvTranspose2d(8, 4, 2, stride=2, bias=False)
        self.skip = nn.Conv2d(3, 4, 1)
        with torch.no_grad():
            self.bn.running_mean.uniform_(-1, 1)
            self.bn.running_var.uniform_(0.5, 2)
            self.bn.weight.uniform_(0.5, 1.5)
            self.bn.bias.uniform_(-0.5, 0.5)

    def forward(self, x):
        y = self.up(torch.relu(self.bn(self.dw(torch.relu(self.c1(x))))))
        y = y + self.skip(x)
        return y, torch.sigmoid(y)


def tiny_program(m: Tiny) -> dict:
    """The program an ONNX export of Tiny would convert to (written out by hand)."""
    conv = {"dilations": [1, 1], "kernel_shape": [3, 3], "pads": [1, 1, 1, 1]}
    t = {k: v.detach().clone() for k, v in m.state_dict().items() if "num_batches" not in k}
    nodes = [
        {"op": "Conv", "inputs": ["x", "c1.weight", "c1.bias"], "outputs": ["a"],
         "attrs": {**conv, "group": 1, "strides": [2, 2]}},
        {"op": "Relu", "inputs": ["a"], "outputs": ["b"], "attrs": {}},
        {"op": "Conv", "inputs": ["b", "dw.weight", "dw.bias"], "outputs": ["c"],
         "attrs": {**conv, "group": 8, "strides": [1, 1]}},
        {"op": "BatchNormalization", "inputs": ["c", "bn.weight", "bn.bias", "bn.running_mean", "bn.running_var"],
         "outputs": ["d"], "attrs": {"epsilon": 1e-5}},
        {"op": "Relu", "inputs": ["d"], "outputs": ["e"], "attrs": {}},
        {"op": "ConvTranspose", "inputs": ["e", "up.weight"], "outputs": ["f"],
         "attrs": {"kernel_shape": [2, 2], "strides": [2, 2], "pads": [0, 0, 0, 0], "group": 1}},
        {"op": "Conv", "inputs": ["x", "skip.weight", "skip.bias"], "outputs": ["g"],
         "attrs": {"kernel_shape": [1, 1], "strides": [1, 1], "pads": [0, 0, 0, 0], "group": 1}},
        {"op": "Add", "inputs": ["f", "g"], "outputs": ["y"], "attrs": {}},
        {"op": "Sigmoid", "inputs": ["y"], "outputs": ["h"], "attrs": {}},
    ]
    return {"format": FORMAT, "inputs": ["x"], "outputs": ["y", "h"], "nodes": nodes, "tensors": t}


def test_interpreter_runs_a_tiny_random_network_as_torch_does():
    torch.manual_seed(0)
    m = Tiny()
    x = torch.rand(2, 3, 32, 48) * 255
    with torch.no_grad():
        want = m(x)
        got = OnnxGraph(tiny_program(m)).eval()(x)
        assert len(got) == 2
        for a, b in zip(got, want):
            torch.testing.assert_close(a, b, rtol=1e-5, atol=1e-4)
        # the buffers cast with the module, and the graph then runs in that dtype
        low = OnnxGraph(tiny_program(m)).to(torch.bfloat16)
        y = low(x.to(torch.bfloat16))[0]
    assert y.dtype == torch.bfloat16
    torch.testing.assert_close(y.float(), want[0], rtol=0.05, atol=0.05 * float(want[0].abs().max()))


@pytest.mark.parametrize("breakage, match", [
    (lambda p: p["nodes"].__setitem__(1, {**p["nodes"][1], "op": "LeakyRelu"}), "unsupported op LeakyRelu"),
    (lambda p: p["nodes"][2]["inputs"].__setitem__(0, "nowhere"), "undefined 'nowhere'"),
    (lambda p: p["nodes"][0]["attrs"].__setitem__("pads", [1, 1, 0, 0]), "asymmetric padding"),
    (lambda p: p.__setitem__("outputs", ["zz"]), "output 'zz'"),
    (lambda p: p.__setitem__("format", "something-else/2"), "not a faceanon-onnx-graph"),
])
def test_interpreter_refuses_what_it_cannot_run_when_built(breakage, match):
    p = tiny_program(Tiny())
    breakage(p)
    with pytest.raises(WeightsError, match=match):
        OnnxGraph(p)


# --- the shipped centerface.pt --------------------------------------------------------------------


@pytest.fixture(scope="module")
def torch_net():
    return TorchNet(weights.resolve("centerface.pt"), device="cpu")


@pytest.mark.weights
@pytest.mark.skipif(not onnxruntime_available(), reason="onnxruntime (the reference) is not installed")
def test_torch_centerface_finds_what_onnxruntime_finds_on_real_photos(torch_net):
    ort_det = CenterFaceDetector(OrtNet(weights.resolve("centerface.onnx"), device="cpu"), threshold=0.5)
    det = CenterFaceDetector(torch_net, threshold=0.5)
    for name, face in PHOTOS:
        image = photo(name)
        want, got = ort_det.detect(image), det.detect(image)
        assert len(got) == len(want) == 1, (name, got, want)
        assert float(geometry.iou(face, got.boxes).max()) > 0.5
        assert float(geometry.iou(want.boxes[0], got.boxes).max()) > 0.97, name  # the same box, ~1 px
        assert abs(float(got.scores[0]) - float(want.scores[0])) < 0.01
        np.testing.assert_allclose(got.landmarks[0], want.landmarks[0], atol=1.5)


@pytest.mark.weights
def test_torch_detector_finds_a_small_face_through_the_recheck():
    """A 24 px face on a 1280x720 frame: whole-frame candidates and the upscaled recheck, in torch."""
    frame = np.ascontiguousarray(cv2.resize(skimage_data.coffee(), (1280, 720), interpolation=cv2.INTER_AREA))
    src, (x1, y1, x2, y2) = skimage_data.astronaut(), PHOTOS[0][1]
    k = 24 / (y2 - y1)
    patch = cv2.resize(src[y1 - 40 : y2 + 30, x1 - 40 : x2 + 40], None, fx=k, fy=k, interpolation=cv2.INTER_AREA)
    frame[400 : 400 + patch.shape[0], 700 : 700 + patch.shape[1]] = patch
    face = np.array([700 + 40 * k, 400 + 40 * k, 700 + (x2 - x1 + 40) * k, 400 + (y2 - y1 + 40) * k])
    det = load_detector(DetectionConfig(), backend="torch", device="cpu")
    assert "torch:cpu" in det.inner.name
    found = det.detect(frame)
    assert len(found) >= 1 and float(geometry.iou(face, found.boxes).max()) > 0.4


# --- the factory -------------------------------------------------------------------------------------


@pytest.mark.weights
def test_factory_runs_the_torch_detector_on_a_gpu_when_onnxruntime_has_no_cuda(monkeypatch):
    """With a GPU (faked here) and no CUDA provider, backend "auto" on "cuda" / "auto" takes torch
    on CUDA; "cpu" never does; an explicit torch backend on "cuda" without CUDA is a DeviceError."""
    made = []

    class Recording(TorchNet):
        def __init__(self, path, *, device="cuda", dtype=None, threads=None):
            made.append(device)
            super().__init__(path, device="cpu", threads=threads)

    monkeypatch.setattr(detection_load, "TorchNet", Recording)
    monkeypatch.setattr(detection_load, "_cuda_provider", lambda: False)
    monkeypatch.setattr(detection_load.devices, "resolve_device", lambda d: "cuda")
    for device in ("cuda", "auto"):
        load_detector(DetectionConfig(), device=device)
    assert made == ["cuda", "cuda"]
    cpu = load_detector(DetectionConfig(), device="cpu")
    assert "torch" not in cpu.inner.name and made == ["cuda", "cuda"]
    monkeypatch.setattr(detection_load.devices, "resolve_device", lambda d: "cpu")
    assert "torch" not in load_detector(DetectionConfig(), device="auto").inner.name  # no GPU: the CPU path
    with pytest.raises(DeviceError, match="no CUDA device"):
        load_detector(DetectionConfig(), backend="torch", device="cuda")
    with pytest.raises(ConfigError, match="int8"):
        load_detector(DetectionConfig(precision="int8"), backend="torch", device="cpu")


def test_torch_net_refuses_cuda_without_it_and_unknown_dtypes():
    path = weights.weights_dir() / "centerface.pt"
    if not torch.cuda.is_available():
        with pytest.raises(DeviceError, match="no CUDA device"):
            TorchNet(path, device="cuda")
    with pytest.raises(DeviceError, match="float16 or float32"):
        TorchNet(path, device="cpu", dtype="int8")


def test_a_damaged_or_foreign_torch_detector_file_is_a_weights_error(tmp_path, monkeypatch):
    src = weights.weights_dir()
    manifest = json.loads((src / "manifest.json").read_text())
    data = bytearray((src / "centerface.pt").read_bytes())
    data[len(data) // 2] ^= 0xFF
    (tmp_path / "centerface.pt").write_bytes(bytes(data))
    shutil.copy(src / "manifest.json", tmp_path / "manifest.json")
    monkeypatch.setenv("FACEANON_WEIGHTS", str(tmp_path))
    with pytest.raises(WeightsError, match="sha256"):
        load_detector(DetectionConfig(), backend="torch", device="cpu")
    # a file whose sha256 the manifest vouches for, but that is no program: one clear error too
    torch.save({"format": "something-else/1"}, tmp_path / "centerface.pt")
    import hashlib

    blob = (tmp_path / "centerface.pt").read_bytes()
    manifest["files"]["centerface.pt"].update(sha256=hashlib.sha256(blob).hexdigest(), bytes=len(blob))
    (tmp_path / "manifest.json").write_text(json.dumps(manifest))
    with pytest.raises(WeightsError, match="not a faceanon-onnx-graph"):
        load_detector(DetectionConfig(), backend="torch", device="cpu")
    (tmp_path / "centerface.pt").write_bytes(b"not a zip at all")
    blob = (tmp_path / "centerface.pt").read_bytes()
    manifest["files"]["centerface.pt"].update(sha256=hashlib.sha256(blob).hexdigest(), bytes=len(blob))
    (tmp_path / "manifest.json").write_text(json.dumps(manifest))
    with pytest.raises(WeightsError, match="cannot read the detector"):
        load_detector(DetectionConfig(), backend="torch", device="cpu")


@pytest.mark.weights
def test_the_converter_reproduces_the_shipped_file(tmp_path):
    pytest.importorskip("onnx")  # the converter's one extra need; not installed by the project
    import subprocess
    import sys

    shutil.copy(weights.weights_dir() / "centerface.onnx", tmp_path)
    shutil.copy(weights.weights_dir() / "manifest.json", tmp_path)
    root = Path(__file__).resolve().parents[1]
    subprocess.run([sys.executable, str(root / "tools" / "convert_centerface.py"), "--torch", "--out", str(tmp_path)],
                   check=True, capture_output=True)
    assert (tmp_path / "centerface.pt").read_bytes() == (weights.weights_dir() / "centerface.pt").read_bytes()


# --- on a GPU ---------------------------------------------------------------------------------------


@pytest.mark.gpu
@pytest.mark.weights
def test_torch_detector_on_cuda_finds_what_the_cpu_finds():
    if not torch.cuda.is_available():
        pytest.skip("no CUDA device")
    gpu = CenterFaceDetector(TorchNet(weights.resolve("centerface.pt"), device="cuda"), threshold=0.5)
    cpu = CenterFaceDetector(TorchNet(weights.resolve("centerface.pt"), device="cpu"), threshold=0.5)
    assert gpu.name == "centerface[torch:cuda:float16]"
    for name, _face in PHOTOS:
        want, got = cpu.detect(photo(name)), gpu.detect(photo(name))
        assert len(got) == len(want) == 1
        assert float(geometry.iou(want.boxes[0], got.boxes).max()) > 0.95
        assert abs(float(got.scores[0]) - float(want.scores[0])) < 0.02


@pytest.mark.weights
def test_the_pipeline_runs_the_torch_detector_and_covers_the_face():
    from faceanon.pipeline import load_anonymizer

    anon = load_anonymizer("blur", backend="torch", device="cpu", tracking=False)
    ref = load_anonymizer("blur", backend="opencv", device="cpu", tracking=False)
    assert "torch:cpu" in anon.detector.name
    image = skimage_data.astronaut()
    res, want = anon.process(image), ref.process(image)
    assert len(res.faces) == 1 and res.fallbacks == 0
    x1, y1, x2, y2 = PHOTOS[0][1]
    changed = np.abs(res.frame.astype(int) - image.astype(int)).max(axis=2)[y1:y2, x1:x2] > 12
    assert changed.mean() > 0.8  # blurred (flat skin stays within a few levels of itself)
    # the same box as the reference backend, so the same blur, to within a pixel of box
    assert np.abs(res.frame.astype(int) - want.frame.astype(int)).mean() < 0.5


@pytest.mark.gpu
@pytest.mark.weights
def test_the_default_mode_runs_on_cuda_end_to_end():
    if not torch.cuda.is_available():
        pytest.skip("no CUDA device")
    from faceanon.pipeline import load_anonymizer

    anon = load_anonymizer("auto", device="cuda", tracking=False)
    assert "cuda" in anon.detector.name
    for name, (x1, y1, x2, y2) in PHOTOS:
        image = photo(name)
        res = anon.process(image)
        assert len(res.faces) == 1 and res.fallbacks == 0, name  # synthesized on the GPU, not blurred
        changed = np.abs(res.frame.astype(int) - image.astype(int)).max(axis=2)[y1:y2, x1:x2] > 12
        assert changed.mean() > 0.5, name
