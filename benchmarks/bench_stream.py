"""One clip through ``faceanon.pipeline.run`` per configuration: frames detected at once, threads,
synthesis schedule; fps of the run (model loading excluded) and ms per frame of each stage.

    python benchmarks/bench_stream.py CLIP [--runs blur:1x2,blur:2x1,synth:2x1:t1:e2,...]

A run is ``MODE:WxT[:tN][:eK][:pP]``: W frames detected at once with T detector threads each, N
torch threads (default T), synthesis every K-th frame per tracked face (default the pipeline's),
detector precision P (``DetectionConfig.precision``: auto, bf16, fp32, int8; default auto). Each run
is its own process (torch's thread count is per process), back to back on the same clip. The
crowded clip of ``bench_crowd.py --keep DIR`` (DIR/crowd.mp4) is the one the README quotes.
Stage times are summed per frame over all threads, so detect + refine may exceed 1000 / fps.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import time

DEFAULT_RUNS = ("blur:2x1:pfp32,blur:1x2,blur:2x2,blur:2x1,"
                "synth:2x1:t1:e2:pfp32,synth:2x1:t1:e1,synth:2x1:t1:e2,synth:2x1:t1:e3")


def parse(run: str) -> dict:
    mode, split, *rest = run.split(":")
    workers, threads = (int(v) for v in split.split("x"))
    out = {"mode": mode, "workers": workers, "threads": threads, "torch": threads, "every": None, "precision": "auto"}
    for r in rest:
        if r.startswith("t"):
            out["torch"] = int(r[1:])
        elif r.startswith("e"):
            out["every"] = int(r[1:])
        elif r.startswith("p"):
            out["precision"] = r[1:]
    return out


def worker(clip: str, cfg: dict) -> dict:
    import torch

    torch.set_num_threads(cfg["torch"])
    from faceanon import pipeline
    from faceanon.media import open_sink, open_source

    extra = {} if cfg["every"] is None else {"synth_every": cfg["every"]}
    anon = pipeline.load_anonymizer(cfg["mode"], threads=cfg["workers"] * cfg["threads"],
                                    detect_workers=cfg["workers"], precision=cfg["precision"], **extra)
    torch.set_num_threads(cfg["torch"])  # load_anonymizer sets one worker's share; the run says which
    stages: dict[str, float] = {}
    counted = [0]

    def progress(r) -> None:
        counted[0] += 1
        for k, v in r.timings.items():
            stages[k] = stages.get(k, 0.0) + v

    import tempfile
    from pathlib import Path

    with tempfile.TemporaryDirectory() as tmp:
        src = open_source(clip)
        sink = open_sink(Path(tmp) / "out.mp4", src.info)
        t = time.perf_counter()
        with src, sink:
            n = pipeline.run(src, anon, sink, progress)
        wall = time.perf_counter() - t
    return {"frames": n, "fps": n / wall, **{k: 1000 * v / max(1, counted[0]) for k, v in stages.items()}}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("clip")
    ap.add_argument("--runs", default=DEFAULT_RUNS)
    ap.add_argument("--worker", help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.worker:
        print(json.dumps(worker(args.clip, parse(args.worker))))
        return 0
    print(f"clip: {args.clip}")
    print("| run | fps (run only) | detect ms | refine ms | replace ms | composite ms |\n|---|---|---|---|---|---|")
    for run in args.runs.split(","):
        proc = subprocess.run([sys.executable, __file__, args.clip, "--worker", run], capture_output=True, text=True)
        if proc.returncode:
            print(f"| {run} | failed: {proc.stderr.strip().splitlines()[-1]} | | | | |")
            continue
        r = json.loads(proc.stdout.strip().splitlines()[-1])
        print(f"| {run} | {r['fps']:.2f} | {r.get('detect', 0):.1f} | {r.get('refine', 0):.1f} | "
              f"{r.get('replace', 0):.1f} | {r.get('composite', 0):.1f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
