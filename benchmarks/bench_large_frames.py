"""Large frames: the tiled whole-frame pass against one pass, and the onnxruntime session options.

    python benchmarks/bench_large_frames.py [--size 4000x3000]

1. Six real faces (scikit-image astronaut, 18-600 px, several on the 1280 px tiles' inner edges)
   pasted on one ``--size`` frame: the default detector with its tiled whole-frame pass (above
   ``MAX_PASS_PIXELS``) and with the limit lifted (one pass). Prints, per run, the seconds and the
   best IoU of each placed face.
2. One 1280x736 CenterFace pass, median of 6 after 2 warm-up runs, each session option
   combination interleaved: memory pattern on/off x thread spinning on/off, 1 and 2 threads.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))

from test_detection import background, paste_face  # noqa: E402

from faceanon import geometry, weights  # noqa: E402
from faceanon.config import DetectionConfig  # noqa: E402
from faceanon.detection import load_detector  # noqa: E402

FACES = [(20, 960, 700), (24, 1900, 960), (40, 2730, 1730), (600, 1500, 2200), (150, 3500, 500), (18, 300, 300)]


def tiled_vs_one_pass(w: int, h: int) -> None:
    frame = background(w, h)
    truths = [paste_face(frame, fh, int(x * w / 4000), int(y * h / 3000)) for fh, x, y in FACES]
    det = load_detector(DetectionConfig())
    limit = det.max_pass_pixels
    print(f"| {w}x{h} | s | faces found | best IoU per placed face |\n|---|---|---|---|")
    for name, lim in (("tiled (default)", limit), ("one pass", 10**12)):
        det.max_pass_pixels = lim
        t = time.perf_counter()
        found = det.detect(frame)
        dt = time.perf_counter() - t
        ious = [float(geometry.iou(b, found.boxes).max()) if len(found) else 0.0 for b in truths]
        print(f"| {name} | {dt:.2f} | {len(found)} | {', '.join(f'{v:.2f}' for v in ious)} |")


def session_options() -> None:
    import onnxruntime as ort

    path = str(weights.resolve("centerface.onnx"))

    def session(pattern: bool, spin: bool, threads: int):
        o = ort.SessionOptions()
        o.log_severity_level = 3
        o.intra_op_num_threads = threads
        o.enable_mem_pattern = pattern
        if not spin:
            o.add_session_config_entry("session.intra_op.allow_spinning", "0")
        return ort.InferenceSession(path, o, providers=["CPUExecutionProvider"])

    runs = {(p, s, t): session(p, s, t) for p in (True, False) for s in (True, False) for t in (1, 2)}
    x = np.random.default_rng(0).random((1, 3, 736, 1280), dtype=np.float32)
    name = next(iter(runs.values())).get_inputs()[0].name
    times: dict = {k: [] for k in runs}
    for _ in range(8):
        for k, sess in runs.items():
            t = time.perf_counter()
            sess.run(None, {name: x})
            times[k].append(time.perf_counter() - t)
    print("\n| memory pattern | spinning | threads | ms per 1280x736 pass (median) |\n|---|---|---|---|")
    for (p, s, t), v in times.items():
        print(f"| {'on' if p else 'off'} | {'on' if s else 'off'} | {t} | {1000 * np.median(v[2:]):.1f} |")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--size", default="4000x3000")
    args = ap.parse_args()
    w, h = (int(v) for v in args.size.split("x"))
    tiled_vs_one_pass(w, h)
    session_options()
    return 0


if __name__ == "__main__":
    sys.exit(main())
