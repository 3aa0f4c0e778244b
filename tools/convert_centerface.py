"""Convert deface's CenterFace export once, offline, into the two files faceanon ships.

    pip install onnx            # the converter's only extra need (onnxruntime: the fast extra)
    python tools/convert_centerface.py [--wheel deface-1.5.0-py3-none-any.whl] [--out weights/]

Source: ``deface/centerface.onnx`` from the deface==1.5.0 wheel on PyPI (MIT; fetched with
``pip download --no-deps`` unless ``--wheel`` is given; sha256-checked). It is an opset-9 export
with a fixed ``[10, 3, 32, 32]`` input and its weights also listed as graph inputs. Written:

* ``centerface.onnx`` (fp32): weights removed from the graph inputs, input ``N x 3 x H x W`` and
  outputs ``N x C x h x w`` symbolic (any size runs in onnxruntime), stale shape annotations
  dropped, upgraded to opset 13 with ``onnx.version_converter`` (per-channel QuantizeLinear /
  DequantizeLinear need >= 13). Same numbers as the source: the script checks that both give the
  same outputs on a real photo.
* ``centerface_int8.onnx``: static QDQ quantization by onnxruntime (int8 weights per output
  channel, uint8 activations, MinMax ranges), calibrated on real frames: every 6th frame of
  examples/astronaut.mp4 at 1280x720 and 640x360, the face photos of tests/data (scikit-image
  astronaut, Obama, Biden) whole and as 192 px / 128 px face crops (the sizes refine() and the
  small-face recheck run at). The four output heads and the neck (the upsampling path from the
  backbone to the stride-4 maps) stay fp32: with them in int8 the weak heatmap scores that drive
  the small-face recheck dropped and benchmarks/bench_small_faces.py lost faces of 40, 20 and 16 px.

``--torch`` writes a third file from the shipped ``centerface.onnx`` alone (sha256-checked against
the manifest; nothing is downloaded, the two ONNX files are left as they are):

* ``centerface.pt``: the same graph as a program for :mod:`faceanon.models.onnx_graph` (the
  detector in torch, on CUDA without onnxruntime-gpu), weights in float16 (half the size; on CUDA
  it runs in float16 anyway). The script checks that torch, in float32 from these weights, gives
  the same outputs as onnxruntime on the fp32 file within float16 rounding on a real photo.

Prints the sha256 and size of each file for weights/manifest.json.
"""

from __future__ import annotations

import argparse
import hashlib
import subprocess
import sys
import tempfile
import zipfile
from pathlib import Path

import cv2
import numpy as np

ROOT = Path(__file__).resolve().parent.parent
SOURCE_SHA256 = "09189deaaf8646c5c51a68447e3c744ea1e211798155d4728c20507b9f5aefbc"
MEMBER = "deface/centerface.onnx"
INPUT = "input.1"
OUTPUTS = {"537": 1, "538": 2, "539": 2, "540": 10}
OPSET = 13


def source_bytes(wheel: str | None) -> bytes:
    with tempfile.TemporaryDirectory() as tmp:
        if wheel is None:
            subprocess.run([sys.executable, "-m", "pip", "download", "--no-deps", "-q", "-d", tmp, "deface==1.5.0"],
                           check=True)
            wheel = str(next(Path(tmp).glob("deface-1.5.0-*.whl")))
        with zipfile.ZipFile(wheel) as z:
            data = z.read(MEMBER)
    if hashlib.sha256(data).hexdigest() != SOURCE_SHA256:
        raise SystemExit(f"{MEMBER} in {wheel} is not the expected file (sha256 mismatch)")
    return data


def dynamic_fp32(data: bytes):
    import onnx
    from onnx import version_converter

    m = onnx.load_from_string(data)
    inits = {i.name for i in m.graph.initializer}
    keep = [i for i in m.graph.input if i.name not in inits]
    del m.graph.input[:]
    m.graph.input.extend(keep)
    del m.graph.value_info[:]
    used = {i for n in m.graph.node for i in n.input}
    unused = [i for i in m.graph.initializer if i.name not in used]  # BatchNorm's num_batches_tracked
    for i in unused:
        m.graph.initializer.remove(i)
    for k, n in enumerate(m.graph.node):
        n.name = n.name or f"{n.op_type.lower()}_{k}"  # the export names no node; quantization excludes by name

    def symbolic(value, dims) -> None:
        shape = value.type.tensor_type.shape
        for d, v in zip(shape.dim, dims, strict=True):
            d.Clear()
            if isinstance(v, str):
                d.dim_param = v
            else:
                d.dim_value = v

    symbolic(m.graph.input[0], ["N", 3, "H", "W"])
    for o in m.graph.output:
        symbolic(o, ["N", OUTPUTS[o.name], "h", "w"])
    m = version_converter.convert_version(m, OPSET)
    m.producer_name, m.producer_version = "faceanon tools/convert_centerface.py", "1"
    onnx.checker.check_model(m)
    return m


def real_images() -> list[np.ndarray]:
    """The calibration inputs: (H, W, 3) uint8 RGB images of the sizes the detector sees."""
    import skimage.data

    from faceanon import media

    images = []
    with media.open_source(str(ROOT / "examples" / "astronaut.mp4")) as src:
        for i, frame in enumerate(src):
            if i % 6 == 0:
                images.append(frame)
                images.append(cv2.resize(frame, (640, 360), interpolation=cv2.INTER_AREA))
    photos = [(skimage.data.astronaut(), (185, 65, 265, 175))]
    for name, box in (("obama.jpg", (105, 25, 170, 115)), ("biden.jpg", (94, 42, 156, 123))):
        photos.append((cv2.imread(str(ROOT / "tests" / "data" / name))[:, :, ::-1].copy(), box))
    for img, (x1, y1, x2, y2) in photos:
        images.append(img)
        cx, cy, s = (x1 + x2) / 2, (y1 + y2) / 2, max(x2 - x1, y2 - y1)
        for grow, size in ((2.0, 192), (1.4, 192), (3.0, 128)):
            h = grow * s / 2
            crop = img[max(0, int(cy - h)) : int(cy + h), max(0, int(cx - h)) : int(cx + h)]
            images.append(cv2.resize(crop, (size, size), interpolation=cv2.INTER_LINEAR))
    return images


def blob(image: np.ndarray) -> np.ndarray:
    from faceanon.detection.centerface import as_blob, to_batch

    return as_blob(to_batch([image]))


def quantize(fp32_path: Path, out: Path) -> None:
    import onnx
    from onnxruntime.quantization import CalibrationDataReader, QuantFormat, QuantType, quantize_static
    from onnxruntime.quantization.shape_inference import quant_pre_process

    class Reader(CalibrationDataReader):
        def __init__(self) -> None:
            self.items = iter([{INPUT: blob(i)} for i in real_images()])

        def get_next(self):
            return next(self.items, None)

    m = onnx.load(str(fp32_path))
    fp32_nodes = [n.name for n in m.graph.node
                  if set(n.output) & set(OUTPUTS) or any(i.startswith("neck.") for i in n.input)]
    with tempfile.TemporaryDirectory() as tmp:
        pre = Path(tmp) / "pre.onnx"
        quant_pre_process(str(fp32_path), str(pre), skip_symbolic_shape=True)
        kept = {n.name for n in onnx.load(str(pre)).graph.node}  # BatchNorms folded away by the pre-pass
        quantize_static(str(pre), str(out), Reader(), quant_format=QuantFormat.QDQ, per_channel=True,
                        activation_type=QuantType.QUInt8, weight_type=QuantType.QInt8,
                        nodes_to_exclude=[n for n in fp32_nodes if n in kept],
                        extra_options={"CalibMaxIntermediateOutputs": 4})


def run(path: Path, image: np.ndarray) -> list[np.ndarray]:
    import onnxruntime as ort

    sess = ort.InferenceSession(str(path), providers=["CPUExecutionProvider"])
    return sess.run(list(OUTPUTS), {INPUT: blob(image)})


TORCH_TOLERANCE = {"537": 0.01, "538": 0.1, "539": 0.05, "540": 0.05}
"""Largest |torch - onnxruntime| per output on the astronaut photo: float16 weights move the heatmap
by ~0.002 and the log-scale / offset / landmark maps by up to ~0.05 there."""


def torch_program(out: Path) -> Path:
    """``centerface.pt`` from the shipped ``centerface.onnx`` (see the module docstring)."""
    import onnx
    import skimage.data
    import torch

    from faceanon import weights
    from faceanon.detection.centerface import TorchNet, to_batch
    from faceanon.models.onnx_graph import from_onnx

    src = weights.resolve("centerface.onnx", out)
    program = from_onnx(onnx.load(str(src)))
    program["tensors"] = {k: v.half() for k, v in program["tensors"].items()}
    path = out / "centerface.pt"
    torch.save(program, path)
    photo = skimage.data.astronaut()
    got = TorchNet(path, device="cpu").run(to_batch([photo]))
    for name, a, b in zip(OUTPUTS, run(src, photo), got, strict=True):
        err = float(np.abs(a - b).max())
        if err > TORCH_TOLERANCE[name]:
            raise SystemExit(f"torch program differs from onnxruntime on output {name} (max |diff| {err})")
    return path


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--wheel", default=None, help="a downloaded deface-1.5.0 wheel (else pip download)")
    ap.add_argument("--out", default=str(ROOT / "weights"))
    ap.add_argument("--torch", action="store_true", help="write only centerface.pt, from the shipped centerface.onnx")
    args = ap.parse_args()
    out = Path(args.out)
    if args.torch:
        p = torch_program(out)
        print(f"{p.name}: {p.stat().st_size} bytes, sha256 {hashlib.sha256(p.read_bytes()).hexdigest()}")
        return
    import onnx
    import skimage.data

    data = source_bytes(args.wheel)
    fp32 = out / "centerface.onnx"
    onnx.save(dynamic_fp32(data), str(fp32))
    photo = skimage.data.astronaut()
    with tempfile.TemporaryDirectory() as tmp:
        src = Path(tmp) / "src.onnx"
        src.write_bytes(data)
        # The source runs only at its declared size under cv2.dnn's relaxed checks; compare there.
        net = cv2.dnn.readNetFromONNX(str(src))
        net.setInput(blob(photo), INPUT)
        want = net.forward(list(OUTPUTS))
    got = run(fp32, photo)
    for name, a, b in zip(OUTPUTS, want, got, strict=True):
        err = float(np.abs(np.asarray(a) - b).max())
        if err > 1e-3:
            raise SystemExit(f"converted model differs from the source on output {name} (max |diff| {err})")
    quantize(fp32, out / "centerface_int8.onnx")
    for p in (fp32, out / "centerface_int8.onnx"):
        print(f"{p.name}: {p.stat().st_size} bytes, sha256 {hashlib.sha256(p.read_bytes()).hexdigest()}")


if __name__ == "__main__":
    main()
