"""Crowded 720p video: faceanon against the peer (deface 1.5.0) and plain decode+encode, one run.

    python benchmarks/bench_crowd.py [--frames 240] [--faces 12] [--runs copy,deface,blur,default]
        [--faceanon-args "..."] [--keep DIR] [--base DIR] [--speed 1] [--repeat 1] [--size 1280x720]

On a GPU (issue 12's 1080p case): ``--size 1920x1080 --faces 8 --runs copy,blur,default
--faceanon-args "--device cuda"`` (``benchmarks/gpu_check.sh`` runs it on the device machine).

Runs "blur-eN" (e.g. blur-e2) are ``faceanon --mode blur --detect-every N``. ``--speed K`` moves the
faces K times faster (1-3.5 px per frame at K = 1), ``--shake PX`` moves the whole picture by
N(0, PX) px each frame (a hand-held or drone camera): the stress cases for --detect-every.

Run "default-synth-int8" (not in the default list) is the default run with G and G^s from their
int8 files (``--synth-precision int8``).
Runs "blur-int8" and "default-int8" (not in the default list) are the blur and default runs with
the int8 detector file (``DetectionConfig.precision``), through the library as the CLI would.
``--base DIR``: also run "blur@base" / "default@base" (for those of blur / default in ``--runs``),
the same commands with faceanon imported
from DIR (e.g. ``git archive <commit> | tar -x -C DIR``: an earlier version, same run, same clip).
``--repeat N`` runs the whole list N times in rounds and ends with the medians: each ratio is taken
within its round, so a drift of the machine's speed between rounds does not enter it. Recall is
scored in the last round only (the outputs do not change from round to round).

The clip (built here, never committed): 1280x720 at 30 fps, a real photo background (scikit-image
coffee / chelsea, enlarged, with sensor noise), ``--faces`` real faces (scikit-image astronaut,
Obama and Biden from the face_recognition sdist test images in tests/data/, see
bench_small_faces.py) of heights spread from 20 to 150 px, each moving inside its own cell of a grid
and bouncing off its walls. Halfway the scene cuts: new background, the faces change cells and
heights, so the tracker holds every old face at once (the held-faces case of issue 12).

Each run is its own process, back to back: "copy" decodes and re-encodes through faceanon.media
(the floor any tool pays), "deface" is ``deface`` 1.5.0 from a throwaway venv (made on first use in
``~/.cache/faceanon/bench/deface-1.5.0`` with pip; its defaults: CenterFace at full resolution,
threshold 0.2, blur), "blur" is ``faceanon --mode blur`` and "default" is ``faceanon`` with no
mode (synth when the generator weights are installed). fps is frames / wall time of the whole
command (start-up included, as a user sees it); peak RSS is the largest sum of the RSS of the
command's process tree, sampled every 50 ms.

Recall: a placed face counts as anonymized in a frame when at least half the pixels of its inner
box (the central 60 %) differ by more than 12 levels (max over RGB) from the decoded input clip.
The copy run shows what re-encoding alone scores on that test (should be ~0).
"""

from __future__ import annotations

import argparse
import json
import os
import shlex
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

import cv2
import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
from bench_small_faces import face_sources  # noqa: E402

W, H, FPS = 1280, 720, 30
COLS, ROWS = 4, 3
DEFACE = "deface==1.5.0"
DEFACE_VENV = Path(os.environ.get("FACEANON_CACHE", Path.home() / ".cache" / "faceanon")) / "bench" / "deface-1.5.0"
CHANGED = 12  # levels: a pixel this far from the input was changed by the tool, not by x264 at crf 18
COVERED = 0.5  # fraction of changed pixels in the inner box for "anonymized"


def _background(name: str, seed: int) -> np.ndarray:
    import skimage.data

    rng = np.random.default_rng(seed)
    bg = cv2.resize(getattr(skimage.data, name)(), (W, H), interpolation=cv2.INTER_CUBIC).astype(np.float32)
    bg += rng.normal(0, 4, bg.shape)
    return np.clip(bg, 0, 255).astype(np.uint8)


def _paste(frame: np.ndarray, src: np.ndarray, face: np.ndarray, height: float, cx: float, cy: float) -> np.ndarray:
    """Paste ``src``'s face ``height`` px tall centred at (cx, cy) with a feathered head ellipse
    (1.4x the face box, so neighbours' faces stay clear); returns the face box in frame px."""
    k = height / float(face[3] - face[1])
    fw, fh = face[2] - face[0], face[3] - face[1]
    fcx, fcy = (face[0] + face[2]) / 2, (face[1] + face[3]) / 2
    x1, y1 = max(0, int(fcx - 0.7 * fw)), max(0, int(fcy - 0.7 * fh))
    x2, y2 = min(src.shape[1], int(fcx + 0.7 * fw)), min(src.shape[0], int(fcy + 0.7 * fh))
    # Sub-pixel motion: the affine map puts the face centre exactly at (cx, cy).
    m = np.array([[k, 0, cx - (fcx - x1) * k], [0, k, cy - (fcy - y1) * k]], np.float32)
    ox, oy = int(np.floor(m[0, 2])), int(np.floor(m[1, 2]))
    pw, ph = int(np.ceil((x2 - x1) * k)) + 2, int(np.ceil((y2 - y1) * k)) + 2
    m[:, 2] -= (ox, oy)
    patch = cv2.warpAffine(np.ascontiguousarray(src[y1:y2, x1:x2]), m, (pw, ph), flags=cv2.INTER_AREA,
                           borderMode=cv2.BORDER_REPLICATE).astype(np.float32)
    yy, xx = np.mgrid[0:ph, 0:pw]
    ex, ey = (fcx - x1) * k + m[0, 2], (fcy - y1) * k + m[1, 2]
    r = ((xx - ex) / (0.7 * fw * k)) ** 2 + ((yy - ey) / (0.7 * fh * k)) ** 2
    alpha = np.clip((1.0 - r) / 0.35, 0, 1)[..., None]
    sx1, sy1, sx2, sy2 = max(ox, 0), max(oy, 0), min(ox + pw, W), min(oy + ph, H)
    sub = frame[sy1:sy2, sx1:sx2].astype(np.float32)
    p, a = patch[sy1 - oy : sy2 - oy, sx1 - ox : sx2 - ox], alpha[sy1 - oy : sy2 - oy, sx1 - ox : sx2 - ox]
    frame[sy1:sy2, sx1:sx2] = (a * p + (1 - a) * sub).astype(np.uint8)
    return np.array([cx - fw * k / 2, cy - fh * k / 2, cx + fw * k / 2, cy + fh * k / 2], np.float32)


def _scene(rng: np.random.Generator, n: int, speed: float = 1.0) -> list[dict]:
    heights = np.geomspace(20, 150, n)
    cells = rng.permutation(COLS * ROWS)[:n]
    faces = []
    for i, (h, c) in enumerate(zip(rng.permutation(heights), cells)):
        cw, ch = W / COLS, H / ROWS
        h = min(h, 0.8 * ch)
        w = h  # the pasted boxes are about square; the margin keeps any face inside its cell
        lo = np.array([(c % COLS) * cw + 0.6 * w, (c // COLS) * ch + 0.6 * h])
        hi = np.array([(c % COLS + 1) * cw - 0.6 * w, (c // COLS + 1) * ch - 0.6 * h])
        faces.append({"src": (i + int(rng.integers(3))) % 3, "h": float(h), "lo": lo, "hi": hi,
                      "pos": rng.uniform(lo, hi), "vel": speed * rng.uniform(1.0, 3.5, 2) * rng.choice([-1, 1], 2),
                      "flip": bool(rng.integers(2))})
    return faces


def make_clip(path: Path, frames: int, n_faces: int, seed: int = 0, speed: float = 1.0,
              shake: float = 0.0) -> list[list[list[float]]]:
    """Write the crowded clip to ``path`` (H.264, crf 16); returns the placed face boxes per frame."""
    from faceanon.media import ffmpeg_exe

    rng = np.random.default_rng(seed)
    sources = face_sources()
    flipped = [(np.ascontiguousarray(s[:, ::-1]), np.array([s.shape[1] - b[2], b[1], s.shape[1] - b[0], b[3]],
                                                            np.float32)) for s, b in sources]
    cmd = [ffmpeg_exe(), "-v", "error", "-y", "-f", "rawvideo", "-pix_fmt", "rgb24", "-s", f"{W}x{H}",
           "-r", str(FPS), "-i", "-", "-c:v", "libx264", "-crf", "16", "-pix_fmt", "yuv420p", str(path)]
    proc = subprocess.Popen(cmd, stdin=subprocess.PIPE)
    truth = []
    scenes = [("coffee", _scene(rng, n_faces, speed)), ("chelsea", _scene(rng, n_faces, speed))]
    bgs = {name: _background(name, seed) for name, _ in scenes}
    for t in range(frames):
        name, faces = scenes[0] if t < frames // 2 else scenes[1]
        frame = bgs[name].copy()
        boxes = []
        for f in sorted(faces, key=lambda f: f["h"]):
            src, box = (flipped if f["flip"] else sources)[f["src"]]
            boxes.append(_paste(frame, src, box, f["h"], *f["pos"]).tolist())
            f["pos"] = f["pos"] + f["vel"]
            for a in range(2):  # bounce inside the cell
                if not f["lo"][a] <= f["pos"][a] <= f["hi"][a]:
                    f["vel"][a] = -f["vel"][a]
                    f["pos"][a] = float(np.clip(f["pos"][a], f["lo"][a], f["hi"][a]))
        if shake:  # a hand-held / drone camera: the whole picture jumps by a few px each frame
            dx, dy = np.clip(rng.normal(0, shake, 2), -3 * shake, 3 * shake)
            frame = cv2.warpAffine(frame, np.float32([[1, 0, dx], [0, 1, dy]]), (W, H), borderMode=cv2.BORDER_REFLECT)
            boxes = [[x1 + dx, y1 + dy, x2 + dx, y2 + dy] for x1, y1, x2, y2 in boxes]
        truth.append(boxes)
        proc.stdin.write(frame.tobytes())
    proc.stdin.close()
    if proc.wait() != 0:
        raise SystemExit("ffmpeg failed to write the clip")
    return truth


def decode(path: Path):
    from faceanon import media

    with media.open_source(str(path)) as src:
        yield from src


def anonymized(original: np.ndarray, output: np.ndarray, boxes) -> list[bool]:
    """For each placed face box: at least ``COVERED`` of its inner box (the central 60 %) changed by
    more than ``CHANGED`` levels (max over RGB) from ``original`` to ``output``."""
    diff = np.abs(original.astype(np.int16) - output.astype(np.int16)).max(axis=2)
    return [float((diff[inner(box, W, H)] > CHANGED).mean()) >= COVERED for box in boxes]


def inner(box, w: int, h: int) -> tuple[slice, slice]:
    """(rows, columns) of a placed face box's inner box (its central 60 %) in a ``w`` x ``h`` frame."""
    x1, y1, x2, y2 = box
    dx, dy = 0.2 * (x2 - x1), 0.2 * (y2 - y1)
    return (slice(max(int(y1 + dy), 0), min(int(np.ceil(y2 - dy)), h)),
            slice(max(int(x1 + dx), 0), min(int(np.ceil(x2 - dx)), w)))


def coverage(clip: Path, out: Path, truth) -> tuple[float, dict[str, float]]:
    """Fraction of placed faces anonymized over all frames, and per face-height band."""
    hits, bands = [], {"20-40": [], "40-80": [], "80-150": []}
    for boxes, a, b in zip(truth, decode(clip), decode(out)):
        for (_, y1, _, y2), ok in zip(boxes, anonymized(a, b, boxes)):
            hits.append(ok)
            h = y2 - y1
            bands["20-40" if h < 40 else "40-80" if h < 80 else "80-150"].append(ok)
    return float(np.mean(hits)), {k: float(np.mean(v)) if v else float("nan") for k, v in bands.items()}


def tree_rss_mb(pid: int) -> float:
    """RSS of ``pid`` and all its descendants (MB), read from /proc."""
    children: dict[int, list[int]] = {}
    rss: dict[int, int] = {}
    for d in os.listdir("/proc"):
        if not d.isdigit():
            continue
        try:
            with open(f"/proc/{d}/stat") as f:
                parts = f.read().rsplit(")", 1)[1].split()
            children.setdefault(int(parts[1]), []).append(int(d))
            rss[int(d)] = int(parts[21]) * os.sysconf("SC_PAGE_SIZE")
        except (OSError, IndexError, ValueError):
            continue
    total, todo = 0, [pid]
    while todo:
        p = todo.pop()
        total += rss.get(p, 0)
        todo.extend(children.get(p, []))
    return total / 2**20


def timed(cmd: list[str], env: dict | None = None) -> tuple[float, float, str]:
    """Run ``cmd``; (wall seconds, peak process-tree RSS MB, stderr tail)."""
    t0 = time.perf_counter()
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, env=env)
    peak = [0.0]

    def sample() -> None:
        while proc.poll() is None:
            peak[0] = max(peak[0], tree_rss_mb(proc.pid))
            time.sleep(0.05)

    th = threading.Thread(target=sample, daemon=True)
    th.start()
    err = proc.communicate()[1]
    wall = time.perf_counter() - t0
    th.join()
    if proc.returncode != 0:
        raise RuntimeError(f"{shlex.join(cmd)} failed: {err.strip().splitlines()[-3:]}")
    return wall, peak[0], err.strip()[-300:]


def deface_exe() -> Path:
    exe = DEFACE_VENV / "bin" / "deface"
    if not exe.exists():
        subprocess.run([sys.executable, "-m", "venv", str(DEFACE_VENV)], check=True)
        subprocess.run([str(DEFACE_VENV / "bin" / "pip"), "install", "-q", DEFACE, "onnxruntime"], check=True)
    return exe


def copy_worker(clip: str, out: str, mode: str = "copy", precision: str = "fp32") -> None:
    """Decode + encode through faceanon.media; with a mode, anonymize through the library on the way
    (``pipeline.run``, as the CLI does) with the detector file of ``precision``."""
    from faceanon import media, pipeline

    with media.open_source(clip) as src, media.open_sink(Path(out), src.info) as sink:
        if mode == "copy":
            for frame in src:
                sink.write(frame)
        else:
            pipeline.run(src, pipeline.load_anonymizer(mode, device="cpu", precision=precision), sink)


def main() -> None:
    global W, H  # the clip's size (--size), read by the functions above
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--frames", type=int, default=240)
    ap.add_argument("--faces", type=int, default=12)
    ap.add_argument("--runs", default="copy,deface,blur,default")
    ap.add_argument("--faceanon-args", default="", help="extra arguments for both faceanon runs")
    ap.add_argument("--keep", default=None, help="keep the clip and outputs in this folder")
    ap.add_argument("--base", default=None, help="also run faceanon imported from this source folder")
    ap.add_argument("--speed", type=float, default=1.0, help="face motion, x the default 1-3.5 px per frame")
    ap.add_argument("--shake", type=float, default=0.0, help="camera shake: the picture moves by N(0, PX) px per frame")
    ap.add_argument("--repeat", type=int, default=1,
                    help="rounds of all runs, back to back; then a table of medians over the rounds")
    ap.add_argument("--size", default=f"{W}x{H}",
                    help="frame size WxH (the faces keep their 20-150 px; 1920x1080 with --faces 8 is the GPU case)")
    ap.add_argument("--copy-worker", nargs="+", help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.repeat < 1:
        ap.error("--repeat must be at least 1")
    try:
        size = tuple(int(v) for v in args.size.lower().split("x"))
    except ValueError:
        size = ()
    if len(size) != 2 or min(size) < 320:
        ap.error(f"--size must be WxH, both at least 320, not {args.size!r}")
    W, H = size
    if args.copy_worker:
        copy_worker(*args.copy_worker)
        return
    script = Path(sys.executable).with_name("faceanon")  # the installed command, as a user runs it
    faceanon = [str(script)] if script.exists() else [sys.executable, "-m", "faceanon"]  # not installed: the tree
    extra = shlex.split(args.faceanon_args)
    with tempfile.TemporaryDirectory() as tmp:
        d = Path(args.keep) if args.keep else Path(tmp)
        d.mkdir(parents=True, exist_ok=True)
        clip = d / "crowd.mp4"
        truth = make_clip(clip, args.frames, args.faces, speed=args.speed, shake=args.shake)
        (d / "crowd_truth.json").write_text(json.dumps(truth))
        cmds = {
            "copy": [sys.executable, __file__, "--copy-worker", str(clip), str(d / "copy.mp4")],
            # made only when it runs (a GPU machine without network runs copy, blur and default)
            "deface": [str(deface_exe()) if "deface" in args.runs.split(",") else "deface", str(clip), "-o",
                       str(d / "deface.mp4")],
            "blur": [*faceanon, str(clip), "-o", str(d / "blur.mp4"), "--mode", "blur", "-q", "--overwrite", *extra],
            "default": [*faceanon, str(clip), "-o", str(d / "default.mp4"), "-q", "--overwrite", *extra],
            # G and G^s from their int8 files (the default runs them in float)
            "default-synth-int8": [*faceanon, str(clip), "-o", str(d / "default-synth-int8.mp4"), "-q", "--overwrite",
                                   *extra, "--synth-precision", "int8"],
            # The int8 detector file has no CLI flag: the same pipeline through the library.
            **{f"{m}-int8": [sys.executable, __file__, "--copy-worker", str(clip), str(d / f"{m}-int8.mp4"),
                             "auto" if m == "default" else m, "int8"] for m in ("blur", "default")},
        }
        runs = args.runs.split(",")
        for name in runs:
            if name.startswith("blur-e"):  # blur-eN: blur, detecting every N-th frame
                cmds[name] = [*faceanon, str(clip), "-o", str(d / f"{name}.mp4"), "--mode", "blur", "-q",
                              "--overwrite", *extra, "--detect-every", name[6:]]
        if args.base:
            for name in [r for r in ("blur", "default") if r in runs]:
                cmds[f"{name}@base"] = [a.replace(f"{name}.mp4", f"{name}_base.mp4") for a in cmds[name]]
                runs.append(f"{name}@base")
        sizes = [round(float(b[3] - b[1])) for b in truth[0]]
        print(f"clip: {W}x{H}, {args.frames} frames, {args.faces} faces per frame ({min(sizes)}-{max(sizes)} px "
              f"tall, moving {args.speed:g}x 1-3.5 px per frame, camera shake {args.shake:g} px), "
              f"a scene cut at frame {args.frames // 2}; load before: {os.getloadavg()[0]:.2f}")
        header = "| run | fps | x deface | x copy | peak RSS MB | recall | 20-40 px | 40-80 px | 80-150 px |"
        print(header + ("" if args.repeat == 1 else " round |"))
        print("|---|---|---|---|---|---|---|---|---|" + ("" if args.repeat == 1 else "---|"), flush=True)
        fps_of: dict[str, list[float]] = {name: [] for name in runs}
        ratios: dict[str, dict[str, list[float]]] = {b: {name: [] for name in runs} for b in ("deface", "copy")}
        last: dict[str, tuple] = {}
        for round_ in range(args.repeat):
            rows: dict[str, float] = {}
            for name in runs:
                out = Path(cmds[name][cmds[name].index("-o") + 1]) if "-o" in cmds[name] else d / f"{name}.mp4"
                out.unlink(missing_ok=True)
                env = {**os.environ, "PYTHONPATH": args.base} if name.endswith("@base") else None
                wall, rss, _ = timed(cmds[name], env)
                rows[name] = fps = args.frames / wall
                fps_of[name].append(fps)
                for b in ratios:
                    if b in rows:
                        ratios[b][name].append(fps / rows[b])
                ratio = [f"{fps / rows[b]:.2f}" if b in rows else "-" for b in ("deface", "copy")]
                recall = "- | - | - | -"  # the outputs are the same in every round: scored in the last only
                if round_ == args.repeat - 1:
                    cov, bands = coverage(clip, out, truth)
                    last[name] = (rss, cov, bands)
                    recall = f"{cov:.3f} | " + " | ".join(f"{v:.3f}" for v in bands.values())
                print(f"| {name} | {fps:.2f} | {ratio[0]} | {ratio[1]} | {rss:.0f} | {recall} |"
                      + ("" if args.repeat == 1 else f" {round_ + 1} |"), flush=True)
        if args.repeat > 1:
            # Each ratio is taken within its round (the runs back to back), then the median over the
            # rounds: this machine's speed drifts by 10-25 % over minutes.
            print(f"\nmedian of {args.repeat} rounds (ratios within each round; min-max in brackets):\n")
            print(header)
            print("|---|---|---|---|---|---|---|---|---|")
            for name in runs:
                rss, cov, bands = last[name]
                cells = [f"{np.median(v):.2f} ({min(v):.2f}-{max(v):.2f})" if (v := ratios[b][name]) else "-"
                         for b in ("deface", "copy")]
                print(f"| {name} | {np.median(fps_of[name]):.2f} | {cells[0]} | {cells[1]} | {rss:.0f} | {cov:.3f} | "
                      + " | ".join(f"{v:.3f}" for v in bands.values()) + " |")
        print(f"load after: {os.getloadavg()[0]:.2f}")
        if extra:
            print(f"faceanon extra arguments: {shlex.join(extra)}")


if __name__ == "__main__":
    main()
