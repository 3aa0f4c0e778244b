"""CenterFace speed per backend and resolution: ms/frame of ``CenterFaceDetector.detect`` (resize,
network, decode, NMS) on a real photo (scikit-image astronaut) resized to each resolution.

The backends (cv2.dnn fp32, onnxruntime fp32, onnxruntime on the int8 file, OpenVINO fp32 and
bf16 when installed) run interleaved in the same process, so machine load affects them alike; the
ratio columns are opencv ms / onnxruntime fp32 ms, onnxruntime fp32 ms / int8 ms and onnxruntime
fp32 ms / OpenVINO bf16 ms (> 1: the second is faster). The median of ``--repeat`` runs after one
warm-up is reported.

    .venv/bin/python benchmarks/bench_detector.py [--repeat 5] [--threads 2]
"""

from __future__ import annotations

import argparse
import statistics
import time

import cv2
import numpy as np

from faceanon import inference, weights
from faceanon.detection import CenterFaceDetector, OpenCVNet, OrtNet, onnxruntime_available
from faceanon.detection.centerface import OpenVinoNet

RESOLUTIONS = ((640, 360), (1280, 720), (1920, 1080))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--threads", type=int, default=2)
    args = ap.parse_args()
    import skimage.data

    path = weights.resolve("centerface.onnx")
    nets = {"opencv": OpenCVNet(path, threads=args.threads)}
    if onnxruntime_available():
        import onnxruntime

        nets[f"onnxruntime {onnxruntime.__version__}"] = OrtNet(path, device="cpu", threads=args.threads)
        nets["onnxruntime int8"] = OrtNet(weights.resolve("centerface_int8.onnx"), device="cpu", threads=args.threads)
    if inference.available():
        nets["openvino fp32"] = OpenVinoNet(path, precision="fp32", threads=args.threads)
        if inference.bf16_supported():
            nets["openvino bf16"] = OpenVinoNet(path, precision="bf16", threads=args.threads)
    dets = {k: CenterFaceDetector(n, threshold=0.5) for k, n in nets.items()}
    photo = skimage.data.astronaut()
    print(f"cv2 {cv2.__version__}, {args.threads} threads, median of {args.repeat}")
    names = list(dets)
    cols = " | ".join(f"{n} ms/frame" for n in names)
    print(f"| resolution | {cols} | opencv/ort | ort fp32/int8 | ort/ov bf16 |")
    print("|" + "---|" * (len(names) + 4))
    for w, h in RESOLUTIONS:
        frame = np.ascontiguousarray(cv2.resize(photo, (w, h)))
        times: dict[str, list[float]] = {n: [] for n in names}
        for d in dets.values():
            d.detect(frame)  # warm-up (first run of a new input size allocates)
        for _ in range(args.repeat):
            for n, d in dets.items():
                t0 = time.perf_counter()
                d.detect(frame)
                times[n].append(1000 * (time.perf_counter() - t0))
        med = {n: statistics.median(v) for n, v in times.items()}
        pairs = ((names[0], names[1] if len(names) > 1 else None), (names[1] if len(names) > 1 else None,
                 names[2] if len(names) > 2 else None), (names[1] if len(names) > 1 else None, "openvino bf16"))
        ratios = [f"{med[a] / med[b]:.2f}" if a in med and b in med else "n/a" for a, b in pairs]
        print(f"| {w}x{h} | " + " | ".join(f"{med[n]:.0f}" for n in names) + f" | {' | '.join(ratios)} |")


if __name__ == "__main__":
    main()
