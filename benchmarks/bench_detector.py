"""CenterFace speed per backend and resolution: ms/frame of ``CenterFaceDetector.detect`` (resize,
network, decode, NMS) on a real photo (scikit-image astronaut) resized to each resolution.

The backends (cv2.dnn fp32, onnxruntime fp32 and onnxruntime on the int8 file) run interleaved in
the same process, so machine load affects them alike; the ratio columns are opencv ms / onnxruntime
fp32 ms and onnxruntime fp32 ms / int8 ms (> 1: the second is faster). The median of ``--repeat`` runs
after one warm-up is reported.

    .venv/bin/python benchmarks/bench_detector.py [--repeat 5] [--threads 2]
"""

from __future__ import annotations

import argparse
import statistics
import time

import cv2
import numpy as np

from faceanon import weights
from faceanon.detection import CenterFaceDetector, OpenCVNet, OrtNet, onnxruntime_available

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
    dets = {k: CenterFaceDetector(n, threshold=0.5) for k, n in nets.items()}
    photo = skimage.data.astronaut()
    print(f"cv2 {cv2.__version__}, {args.threads} threads, median of {args.repeat}")
    names = list(dets)
    print("| resolution | " + " | ".join(f"{n} ms/frame" for n in names) + " | opencv/ort | ort fp32/int8 |")
    print("|" + "---|" * (len(names) + 3))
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
        ratios = [f"{med[names[i]] / med[names[i + 1]]:.2f}" if len(names) > i + 1 else "n/a" for i in (0, 1)]
        print(f"| {w}x{h} | " + " | ".join(f"{med[n]:.0f}" for n in names) + f" | {' | '.join(ratios)} |")


if __name__ == "__main__":
    main()
