"""End-to-end speed and memory of `faceanon` on a clip, beside plain decode+encode of the same clip.

    python benchmarks/bench_pipeline.py [--clip examples/astronaut.mp4] [--modes blur,synth] [--device cpu]

Each configuration runs in its own subprocess (so peak RSS is its own): "copy" decodes and
re-encodes with the same encoder settings and no anonymization (the floor any tool pays); the
modes run the full Algorithm 2 pipeline. Prints one table: fps, ratio to copy, peak RSS of the
Python process and of its ffmpeg children, and seconds per frame in each stage.
"""

from __future__ import annotations

import argparse
import json
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
STAGES = ("decode", "detect", "refine", "replace", "composite", "encode")


def worker(clip: str, mode: str, device: str = "cpu") -> dict:
    from faceanon import media

    anonymizer = None
    if mode != "copy":
        from faceanon.pipeline import load_anonymizer

        anonymizer = load_anonymizer(mode, device=device)
    stage = dict.fromkeys(STAGES, 0.0)
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "out.mp4"
        t_start = time.perf_counter()
        with media.open_source(clip) as src:
            # What the CLI does: frames keep their own timestamps where the source has them.
            timeline = getattr(src, "timeline", None)
            sink = media.open_sink(out, src.info, audio_from=clip,
                                   **({} if timeline is None else {"timeline": timeline}))
            with sink:
                frames = iter(src)
                n = 0
                while True:
                    t = time.perf_counter()
                    frame = next(frames, None)
                    stage["decode"] += time.perf_counter() - t
                    if frame is None:
                        break
                    if anonymizer is not None:
                        result = anonymizer.process(frame)
                        for k, v in result.timings.items():
                            stage[k] += v
                        frame = result.frame
                    t = time.perf_counter()
                    sink.write(frame)
                    stage["encode"] += time.perf_counter() - t
                    n += 1
                t = time.perf_counter()
            stage["encode"] += time.perf_counter() - t  # close: flush the encoder
        wall = time.perf_counter() - t_start
    return {
        "mode": mode,
        "frames": n,
        "wall_s": wall,
        "fps": n / wall,
        "rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024,
        "ffmpeg_rss_mb": resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024,
        "ms_per_frame": {k: 1000 * v / max(n, 1) for k, v in stage.items()},
    }


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--clip", default=str(ROOT / "examples" / "astronaut.mp4"))
    ap.add_argument("--modes", default="blur")
    ap.add_argument("--device", default="cpu", help="where the networks run: cpu, cuda or auto")
    ap.add_argument("--worker", help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.worker:
        print(json.dumps(worker(args.clip, args.worker, args.device)))
        return
    rows = []
    for mode in ["copy", *args.modes.split(",")]:
        cmd = [sys.executable, __file__, "--clip", args.clip, "--device", args.device, "--worker", mode]
        proc = subprocess.run(cmd, capture_output=True, text=True)
        if proc.returncode != 0:
            print(f"{mode}: failed: {proc.stderr.strip().splitlines()[-1:]}", file=sys.stderr)
            continue
        rows.append(json.loads(proc.stdout.strip().splitlines()[-1]))
    base = rows[0]["fps"] if rows and rows[0]["mode"] == "copy" else None
    from faceanon import media

    info = media.open_source(args.clip).info
    print(f"clip: {args.clip} ({info.width}x{info.height}, {info.n_frames} frames), device {args.device}")
    head = ["mode", "fps", "x copy", "RSS MB", "ffmpeg MB"] + [f"{s} ms" for s in STAGES]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for r in rows:
        ratio = f"{r['fps'] / base:.2f}" if base else "-"
        cells = [r["mode"], f"{r['fps']:.1f}", ratio, f"{r['rss_mb']:.0f}", f"{r['ffmpeg_rss_mb']:.0f}"]
        cells += [f"{r['ms_per_frame'][s]:.1f}" for s in STAGES]
        print("| " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
