"""The CPU work between the networks: per-stage ms per frame with the real networks, and with
networks that cost nothing, on a crowded clip (default 1920x1080, 8 faces: issue 12's GPU case).

    python benchmarks/bench_glue.py [--size 1920x1080] [--faces 8] [--frames 20] [--mode synth]
        [--base DIR] [--repeat 2] [--threads 2]

"free" networks: every OpenVINO call (detector, G, G^s, the picker's recogniser) returns the
outputs that a network with those input names gave the first time it saw inputs of those shapes
(in a warm-up pass over the same clip), copied, so the frame goes through the
whole pipeline (detection and its rechecks, refine, tracking, G's maps, donor parts, the picker,
blending, grain) with the same number of faces but no network time. What is left is the glue, and
the frame rate it allows is the most any accelerator can give this code on this CPU core: the
networks on a GPU take ~nothing next to it. One frame at a time through ``Anonymizer.process``
(the library's path, one thread; ``pipeline.run`` overlaps detection with the rest, so a video
run is faster than the sum). Needs the OpenVINO engine (the ``fast`` extra, a CPU with bf16 or
fp32 OpenVINO) so that every network goes through ``faceanon.inference.OpenVinoModel``.

``--profile N``: after the table, the N faceanon functions with the most cumulative time in one
more free-network pass (cProfile), the places to cut next.

``--base DIR``: the same with faceanon imported from DIR (``git worktree add DIR <commit>``), rows
interleaved (the order swapped every other round), ``--repeat`` rounds; the table gives each row's
median. With real networks this machine's drift (~10-25 %) is larger than most glue changes: the
"free" rows are the ones that show them.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
STAGES = ("detect", "refine", "replace", "composite")


def free_networks() -> None:
    """Make every OpenVINO network return its first outputs for each input shape (see the docstring)."""
    from faceanon import inference

    memo: dict = {}
    real_run, real_call = inference.OpenVinoModel.run, inference.OpenVinoModel.__call__

    def run(self, inputs):
        key = ("run", tuple(self._input_names), tuple(tuple(v.shape) for v in inputs.values()))
        if key not in memo:
            memo[key] = real_run(self, inputs)
        return {n: a.copy() for n, a in memo[key].items()}

    def call(self, *arrays):
        key = ("call", tuple(self._input_names), tuple(a.shape for a in arrays))
        if key not in memo:
            memo[key] = real_call(self, *arrays)
        return [a.copy() for a in memo[key]]

    inference.OpenVinoModel.run, inference.OpenVinoModel.__call__ = run, call


def worker(clip: str, mode: str, networks: str, threads: int, profile: int = 0) -> dict:
    from faceanon import media
    from faceanon.pipeline import load_anonymizer

    if networks == "free":
        free_networks()
    with media.open_source(clip) as src:
        frames = list(src)
    # first pass: warm-up, and with free networks it fills the memo; then a fresh anonymizer (new tracks)
    warm = load_anonymizer(mode, device="cpu", threads=threads)
    for f in frames:
        warm.process(f)
    anon = load_anonymizer(mode, device="cpu", threads=threads)
    total, faces = dict.fromkeys(STAGES, 0.0), 0
    if profile:
        import cProfile

        profiler = cProfile.Profile()
        profiler.enable()
    t0 = time.perf_counter()
    for f in frames:
        r = anon.process(f)
        faces += len(r.faces)
        for k in STAGES:
            total[k] += r.timings.get(k, 0.0)
    wall = time.perf_counter() - t0
    n = len(frames)
    if profile:
        import io
        import pstats

        profiler.disable()
        text = io.StringIO()
        pstats.Stats(profiler, stream=text).sort_stats("cumulative").print_stats("faceanon", profile)
        print(text.getvalue(), file=sys.stderr)
    return {"faces": faces / n, "wall_ms": 1000 * wall / n, **{k: 1000 * v / n for k, v in total.items()},
            "engine": getattr(anon.synthesizer, "engine", "-"), "detector": anon.detector.name}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--size", default="1920x1080")
    ap.add_argument("--faces", type=int, default=8)
    ap.add_argument("--frames", type=int, default=20)
    ap.add_argument("--mode", default="synth", help="synth, blur, mosaic or solid")
    ap.add_argument("--base", default=None, help="also run faceanon imported from this source folder")
    ap.add_argument("--repeat", type=int, default=2)
    ap.add_argument("--threads", type=int, default=2, help="CPU threads of the real networks")
    ap.add_argument("--profile", type=int, default=0, help="then the N faceanon functions with the most time")
    ap.add_argument("--worker", nargs=5, help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.worker:
        clip, mode, networks, threads, profile = args.worker
        print(json.dumps(worker(clip, mode, networks, int(threads), int(profile))))
        return
    import bench_crowd

    bench_crowd.W, bench_crowd.H = (int(v) for v in args.size.lower().split("x"))
    trees = [("now", None)] + ([("base", args.base)] if args.base else [])
    rows: dict[tuple[str, str], list[dict]] = {}
    with tempfile.TemporaryDirectory() as tmp:
        clip = Path(tmp) / "crowd.mp4"
        bench_crowd.make_clip(clip, args.frames, args.faces)
        for r in range(args.repeat):
            for networks in ("real", "free"):
                for tree, path in trees[:: 1 if r % 2 == 0 else -1]:  # every other round the other order
                    env = {**os.environ, "PYTHONPATH": path} if path else None
                    rows.setdefault((tree, networks), []).append(_run(clip, args, networks, env))
        profile = _run(clip, args, "free", None, args.profile)["profile"] if args.profile else ""
    first = next(iter(rows.values()))[0]
    print(f"clip: {args.size}, {args.frames} frames, {args.faces} faces placed ({first['faces']:.1f} found per frame), "
          f"mode {args.mode}, {first['detector']}, G/G^s engine {first['engine']}; medians of {args.repeat} rounds")
    print("| tree | networks | " + " | ".join(f"{s} ms" for s in STAGES) + " | wall ms per frame | fps |")
    print("|---|---|" + "---|" * (len(STAGES) + 2))
    for (tree, networks), runs in rows.items():
        med = {k: statistics.median(r[k] for r in runs) for k in (*STAGES, "wall_ms")}
        cells = " | ".join(f"{med[s]:.1f}" for s in STAGES)
        print(f"| {tree} | {networks} | {cells} | {med['wall_ms']:.1f} | {1000 / med['wall_ms']:.1f} |")
    if profile:
        print(f"\nfree networks, this tree, one pass under cProfile (its overhead included):\n{profile}")


def _run(clip: Path, args, networks: str, env: dict | None, profile: int = 0) -> dict:
    """One worker process: its row (and with ``profile`` its cProfile text as "profile")."""
    out = subprocess.run([sys.executable, __file__, "--worker", str(clip), args.mode, networks, str(args.threads),
                          str(profile)], capture_output=True, text=True, env=env)
    if out.returncode != 0:
        raise SystemExit(f"{networks} networks failed: {out.stderr.strip().splitlines()[-1:]}")
    row = json.loads(out.stdout.strip().splitlines()[-1])
    if profile:
        text = out.stderr
        row["profile"] = text[text.find("ncalls"):].strip() if "ncalls" in text else text.strip()
    return row


if __name__ == "__main__":
    main()
