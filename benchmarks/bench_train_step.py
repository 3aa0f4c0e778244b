"""Training-step and inference cost of the paper's networks, per resolution S and width preset.

Table 1 (``train``): seconds and peak memory per Algorithm-1 step (all four updates) at each S and
width preset, batch ``--batch``, on the CPU (and on CUDA when present, ``--device cuda``). Each
configuration runs in its own subprocess so its peak RSS (CPU) / max allocated (CUDA) is its own;
"base MB" is the process after building everything, "peak MB" the maximum during the steps. ψ is
the real VGG16 when it is in the cache (else the tiny one, marked). Ratio: vs the first row.

Table 2 (``infer``): ms per face of the pipeline's G^s∘G (G logits → arg-max one-hot → G^s; G^s
with spectral norm folded, as ``faceanon export`` writes it) at each width preset, batch 1 and 4,
at ``--threads`` CPU threads. Ratio: vs the first row. The pipeline budget the data engineer
works to is ~60 ms/face on 2 CPU cores.

Presets (G/F ngf, n_blocks; G^s nf, spade_hidden; D ndf, D^s ndf_s):
  xs: 8, 3; 8, 16    s: 16, 6; 16, 32    m: 32, 6; 32, 64    l: 64, 9; 64, 128 (paper / SPADE sizes)

    .venv/bin/python benchmarks/bench_train_step.py [--what train,infer] [--sizes 64,128]
        [--presets xs,s,m] [--steps 3] [--batch 1] [--threads 1] [--device cpu]

Numbers depend on machine load (the header prints the load average); compare rows of one run.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import time

PRESETS = {
    "xs": dict(ngf=8, n_blocks=3, nf=8, spade_hidden=16, ndf=16, ndf_s=16),
    "s": dict(ngf=16, n_blocks=6, nf=16, spade_hidden=32, ndf=32, ndf_s=32),
    "m": dict(ngf=32, n_blocks=6, nf=32, spade_hidden=64, ndf=64, ndf_s=64),
    "l": dict(ngf=64, n_blocks=9, nf=64, spade_hidden=128, ndf=64, ndf_s=64),
}


def _peak_rss_mb() -> float:
    import resource

    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def _rss_mb() -> float:
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2**20


def child_train(size: int, preset: str, steps: int, batch: int, threads: int, device: str) -> dict:
    """Run in a subprocess: build a Trainer on a synthetic dataset, time ``steps`` steps."""
    import tempfile
    from pathlib import Path

    import cv2
    import numpy as np
    import torch

    torch.set_num_threads(threads)
    from faceanon import registry
    from faceanon.training.config import TrainConfig
    from faceanon.training.data import PartsDataset
    from faceanon.training.loop import Trainer
    from faceanon.types import PART_LABELS

    tmp = Path(tempfile.mkdtemp(prefix="bench_train_"))
    (tmp / "images").mkdir()
    (tmp / "parts").mkdir()
    rng = np.random.default_rng(0)
    for i in range(8):
        cv2.imwrite(str(tmp / "images" / f"{i}.png"), rng.integers(0, 255, (size, size, 3), dtype=np.uint8))
        cv2.imwrite(str(tmp / "parts" / f"{i}.png"), rng.integers(0, 11, (size, size), dtype=np.uint8))
    (tmp / "meta.jsonl").write_text("".join(json.dumps({"id": str(i)}) + "\n" for i in range(8)))
    (tmp / "dataset.json").write_text(json.dumps({"format": "faceanon.parts/1", "size": size, "n": 8,
                                                  "labels": list(PART_LABELS), "source": "bench noise"}))
    real = registry.is_cached("vgg16")
    cfg = TrainConfig(size=size, batch_size=batch, vgg="vgg16" if real else "tiny", vgg_margins=(0.1,) * 5,
                      **PRESETS[preset])
    tr = Trainer(cfg, PartsDataset(tmp), device)
    tr.train_step()  # warm-up
    if device.startswith("cuda"):
        torch.cuda.synchronize()
        torch.cuda.reset_peak_memory_stats()
    base = _rss_mb()
    times = []
    for _ in range(steps):
        t0 = time.perf_counter()
        tr.train_step()
        if device.startswith("cuda"):
            torch.cuda.synchronize()
        times.append(time.perf_counter() - t0)
    peak = torch.cuda.max_memory_allocated() / 2**20 if device.startswith("cuda") else _peak_rss_mb()
    n_params = {k: sum(p.numel() for p in getattr(tr.nets, k).parameters()) for k in ("G", "G_s", "D_s")}
    return {"s_per_step": statistics.median(times), "base_mb": base, "peak_mb": peak, "vgg": cfg.vgg,
            "params": n_params}


def bench_infer(sizes: list[int], presets: list[str], threads: int, repeat: int) -> None:
    import torch

    torch.set_num_threads(threads)
    from faceanon.models import build, remove_spectral_norm
    from faceanon.training.config import TrainConfig
    from faceanon.types import N_PARTS

    print(f"\n## G^s∘G inference, CPU, {threads} thread(s), median of {repeat}")
    print("| S | preset | params G / G^s | batch | ms/face | ratio |")
    print("|---|---|---|---|---|---|")
    base = None
    for size in sizes:
        for preset in presets:
            cfg = TrainConfig(size=size, vgg="tiny", **PRESETS[preset])
            (ga, gargs), (sa, sargs) = cfg.arch_args()["G"], cfg.arch_args()["G_s"]
            G = build(ga, **gargs).eval()
            G_s = remove_spectral_norm(build(sa, **sargs))
            counts = (sum(p.numel() for p in G.parameters()), sum(p.numel() for p in G_s.parameters()))
            for batch in (1, 4):
                x = torch.rand(batch, 3, size, size) * 2 - 1
                z = torch.randn(batch, cfg.z_dim)
                times = []
                with torch.inference_mode():
                    for r in range(repeat + 1):
                        t0 = time.perf_counter()
                        labels = G(x).argmax(1)
                        onehot = torch.nn.functional.one_hot(labels, N_PARTS).permute(0, 3, 1, 2).float()
                        G_s(onehot, z)
                        if r:
                            times.append((time.perf_counter() - t0) * 1000 / batch)
                ms = statistics.median(times)
                base = base or ms
                print(f"| {size} | {preset} | {counts[0] / 1e6:.2f}M / {counts[1] / 1e6:.2f}M | {batch} | "
                      f"{ms:.1f} | {ms / base:.2f} |", flush=True)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--what", default="train,infer")
    ap.add_argument("--sizes", default="64,128")
    ap.add_argument("--presets", default="xs,s,m")
    ap.add_argument("--infer-presets", default="xs,s,m,l")
    ap.add_argument("--steps", type=int, default=3)
    ap.add_argument("--batch", type=int, default=1)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--repeat", type=int, default=10)
    ap.add_argument("--device", default="cpu")
    ap.add_argument("--child", help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.child:
        size, preset = args.child.split(":")
        print(json.dumps(child_train(int(size), preset, args.steps, args.batch, args.threads, args.device)))
        return
    import torch

    print(f"# bench_train_step: torch {torch.__version__}, {os.cpu_count()} CPUs, load average "
          f"{' '.join(f'{v:.1f}' for v in os.getloadavg())}, device {args.device}")
    sizes = [int(s) for s in args.sizes.split(",")]
    what = args.what.split(",")
    if "train" in what:
        print(f"\n## Algorithm-1 step (4 updates), batch {args.batch}, {args.threads} thread(s), "
              f"median of {args.steps} after 1 warm-up")
        print("| S | preset | params G / G^s / D^s | ψ | s/step | ratio | base MB | peak MB |")
        print("|---|---|---|---|---|---|---|---|")
        base = None
        for size in sizes:
            for preset in args.presets.split(","):
                cmd = [sys.executable, __file__, "--child", f"{size}:{preset}", "--steps", str(args.steps),
                       "--batch", str(args.batch), "--threads", str(args.threads), "--device", args.device]
                proc = subprocess.run(cmd, capture_output=True, text=True)
                if proc.returncode != 0:
                    print(f"| {size} | {preset} | failed: {proc.stderr.strip().splitlines()[-1:]} |||||")
                    continue
                r = json.loads(proc.stdout.strip().splitlines()[-1])
                base = base or r["s_per_step"]
                p = r["params"]
                print(f"| {size} | {preset} | {p['G'] / 1e6:.2f}M / {p['G_s'] / 1e6:.2f}M / {p['D_s'] / 1e6:.2f}M | "
                      f"{r['vgg']} | {r['s_per_step']:.2f} | {r['s_per_step'] / base:.2f} | {r['base_mb']:.0f} | "
                      f"{r['peak_mb']:.0f} |", flush=True)
    if "infer" in what:
        bench_infer(sizes, args.infer_presets.split(","), args.threads, args.repeat)


if __name__ == "__main__":
    main()
