"""faceanon live: frame-read -> frame-served latency, sustained fps and memory over a run.

For each mode (blur, and synth when generator weights are installed) this plays a 720p clip at
its own frame rate (looped) through ``LiveSession`` on 127.0.0.1, reads ``/stream.mjpg`` with a
real HTTP client in the same process and measures, per received frame, ``recv time -
X-Frame-Read-Time`` (the moment the reader took the frame from the source). Baseline in the same
run: ``Anonymizer.process`` on the same frames back to back, no server (offline fps).
RSS of this process (+ its ffmpeg children) is sampled every ``--rss-every`` s.

    .venv/bin/python benchmarks/bench_live.py --duration 60
    .venv/bin/python benchmarks/bench_live.py --duration 600 --modes blur   # the 10-minute run
"""

from __future__ import annotations

import argparse
import http.client
import os
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

import cv2
import numpy as np


def make_clip(path: Path, width: int, height: int, fps: int, seconds: float) -> Path:
    """A 720p scene: the astronaut (a real face) panning slowly over a textured background."""
    import imageio_ffmpeg
    from skimage import data

    face = data.astronaut()
    scale = height * 0.8 / face.shape[0]
    face = cv2.resize(face, None, fx=scale, fy=scale, interpolation=cv2.INTER_AREA)
    rng = np.random.default_rng(0)
    bg = cv2.resize(rng.integers(40, 200, (height // 8, width // 8, 3), np.uint8), (width, height))
    n = int(fps * seconds)
    cmd = [imageio_ffmpeg.get_ffmpeg_exe(), "-v", "error", "-y", "-f", "rawvideo", "-pix_fmt", "rgb24",
           "-s", f"{width}x{height}", "-r", str(fps), "-i", "-", "-c:v", "libx264", "-preset", "veryfast",
           "-crf", "20", "-pix_fmt", "yuv420p", str(path)]
    proc = subprocess.Popen(cmd, stdin=subprocess.PIPE)
    fh, fw = face.shape[:2]
    for i in range(n):
        frame = bg.copy()
        x = int((width - fw) * (0.5 + 0.4 * np.sin(2 * np.pi * i / n)))
        y = (height - fh) // 2
        frame[y : y + fh, x : x + fw] = face
        proc.stdin.write(frame.tobytes())
    proc.stdin.close()
    if proc.wait(120) != 0:
        raise SystemExit("ffmpeg failed to make the benchmark clip")
    return path


def rss_mb(pid: int | None = None) -> float:
    """Resident set size in MiB of ``pid`` (default: this process) plus its direct children."""
    pid = pid or os.getpid()
    total = _rss_kb(pid)
    for p in Path("/proc").iterdir():
        if p.name.isdigit():
            try:
                if int((p / "stat").read_text().rsplit(")", 1)[1].split()[1]) == pid:
                    total += _rss_kb(int(p.name))
            except (OSError, ValueError, IndexError):
                continue
    return total / 1024


def _rss_kb(pid: int) -> int:
    try:
        for line in Path(f"/proc/{pid}/status").read_text().splitlines():
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    except OSError:
        pass
    return 0


class StreamClient(threading.Thread):
    """Reads /stream.mjpg; records (recv_wall - read_wall) for every frame."""

    def __init__(self, port: int):
        super().__init__(daemon=True, name="bench-client")
        self.port = port
        self.latencies: list[float] = []
        self.pipeline_ms: list[float] = []
        self.received = 0
        self.stop = threading.Event()
        self.t_first = None
        self.t_last = None

    def run(self) -> None:
        conn = http.client.HTTPConnection("127.0.0.1", self.port, timeout=30)
        conn.request("GET", "/stream.mjpg")
        resp = conn.getresponse()  # keep it referenced: it owns the socket ("Connection: close")
        fp = resp.fp
        try:
            while not self.stop.is_set():
                line = fp.readline()
                if not line:
                    return
                if not line.startswith(b"--"):
                    continue
                headers = {}
                while (line := fp.readline().strip()):
                    k, v = line.decode().split(":", 1)
                    headers[k.lower()] = v.strip()
                fp.read(int(headers["content-length"]))
                now = time.time()
                self.latencies.append(now - float(headers["x-frame-read-time"]))
                self.pipeline_ms.append(float(headers["x-frame-pipeline-ms"]))
                self.received += 1
                self.t_first = self.t_first or time.monotonic()
                self.t_last = time.monotonic()
        except OSError:
            return
        finally:
            resp.close()
            conn.close()


def offline_fps(anonymizer, clip: Path, n: int) -> tuple[float, float]:
    from faceanon.media import open_source

    frames = []
    with open_source(str(clip)) as src:
        for f in src:
            frames.append(f)
            if len(frames) >= n:
                break
    anonymizer.reset()
    anonymizer.process(frames[0])  # warm-up
    t = time.perf_counter()
    for f in frames:
        anonymizer.process(f)
    dt = time.perf_counter() - t
    anonymizer.reset()
    return len(frames) / dt, 1000 * dt / len(frames)


def bench_mode(mode: str, clip: Path, duration: float, rss_every: float, device: str, baseline_n: int,
               **anon_kw) -> dict:
    from faceanon.live import LiveSession
    from faceanon.pipeline import load_anonymizer

    anonymizer = load_anonymizer(mode, device=device, **anon_kw)
    off_fps, off_ms = offline_fps(anonymizer, clip, baseline_n)
    rss = []
    session = LiveSession(str(clip), anonymizer, port=0, loop=True)
    session.start()
    client = StreamClient(session.port)
    client.start()
    t0 = time.monotonic()
    try:
        while (elapsed := time.monotonic() - t0) < duration:
            time.sleep(min(rss_every, max(0.0, duration - elapsed)))
            rss.append((round(time.monotonic() - t0), rss_mb()))
            print(f"  [{mode}] t={rss[-1][0]:>5}s served={client.received:>6} rss={rss[-1][1]:.0f} MiB",
                  file=sys.stderr, flush=True)
    finally:
        src = session.reader.stats()
        client.stop.set()
        session.stop()
        client.join(10)
    lats = sorted(client.latencies[5:] or client.latencies)  # skip start-up
    pipe = client.pipeline_ms[5:] or client.pipeline_ms
    serve = [1000 * lat - p for lat, p in zip(client.latencies[5:] or client.latencies, pipe)]
    span = (client.t_last - client.t_first) if client.received > 1 else float("nan")
    served_fps = (client.received - 1) / span if client.received > 1 else 0.0
    return {
        "mode": mode,
        "duration_s": duration,
        "served": client.received,
        "served_fps": served_fps,
        "offline_fps": off_fps,
        "offline_ms": off_ms,
        "read_fps": src["frames_read"] / duration,
        "skipped": src["frames_dropped"],
        "lat_p50": 1000 * statistics.median(lats) if lats else float("nan"),
        "lat_p95": 1000 * lats[int(0.95 * (len(lats) - 1))] if lats else float("nan"),
        "lat_max": 1000 * lats[-1] if lats else float("nan"),
        "pipe_ms": statistics.median(pipe) if pipe else float("nan"),
        "serve_ms": statistics.median(serve) if serve else float("nan"),
        "rss_first": rss[0][1] if rss else float("nan"),
        "rss_last": rss[-1][1] if rss else float("nan"),
        "rss_max": max(r[1] for r in rss) if rss else float("nan"),
        "rss_series": rss,
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--duration", type=float, default=60.0, help="seconds of live serving per mode")
    ap.add_argument("--modes", default="blur,synth", help="comma list; synth is skipped without weights")
    ap.add_argument("--size", default="1280x720")
    ap.add_argument("--fps", type=int, default=30, help="frame rate of the generated clip")
    ap.add_argument("--clip", type=Path, default=None, help="use this clip instead of generating one")
    ap.add_argument("--rss-every", type=float, default=10.0)
    ap.add_argument("--device", default="cpu")
    ap.add_argument("--baseline-frames", type=int, default=20)
    ap.add_argument("--tile", default="auto", choices=("auto", "on", "off"))
    ap.add_argument("--detect-size", type=int, default=None)
    args = ap.parse_args()

    from faceanon import synthesis

    width, height = (int(v) for v in args.size.lower().split("x"))
    with tempfile.TemporaryDirectory(prefix="bench_live_") as tmp:
        clip = args.clip or make_clip(Path(tmp) / "clip.mp4", width, height, args.fps, 10)
        rows = []
        for mode in [m.strip() for m in args.modes.split(",") if m.strip()]:
            if mode == "synth" and not synthesis.generators_installed():
                print("synth: skipped (no generator weights installed in weights/)", file=sys.stderr)
                continue
            rows.append(bench_mode(mode, clip, args.duration, args.rss_every, args.device, args.baseline_frames,
                                   tile=args.tile, detect_size=args.detect_size))

    print(f"\nfaceanon live, {width}x{height} @ {args.fps} fps source, {os.cpu_count()} CPUs, "
          f"device={args.device}, tile={args.tile}, detect_size={args.detect_size}, {args.duration:.0f} s per mode, "
          f"load average at end {os.getloadavg()[0]:.1f}")
    head = ("mode", "served", "fps", "offline fps", "ratio", "lat p50 ms", "p95", "max", "read->anon p50",
            "anon->recv p50", "skipped", "RSS MiB first/last/max")
    print(" | ".join(head))
    for r in rows:
        ratio = r["served_fps"] / r["offline_fps"] if r["offline_fps"] else float("nan")
        print(" | ".join([
            r["mode"], str(r["served"]), f"{r['served_fps']:.2f}", f"{r['offline_fps']:.2f}", f"{ratio:.2f}",
            f"{r['lat_p50']:.0f}", f"{r['lat_p95']:.0f}", f"{r['lat_max']:.0f}", f"{r['pipe_ms']:.0f}",
            f"{r['serve_ms']:.1f}",
            str(r["skipped"]), f"{r['rss_first']:.0f}/{r['rss_last']:.0f}/{r['rss_max']:.0f}",
        ]))
    print("\nfps = frames received by the HTTP client per second; offline fps = Anonymizer.process back to back "
          "(same frames, no server); lat = client receive time - reader take time "
          "(read->anon: until anonymized + JPEG-encoded; anon->recv: from there to the client); skipped = source "
          "frames replaced by newer ones before the worker took them (latest-frame policy).")
    for r in rows:
        print(f"RSS series [{r['mode']}] (s, MiB): " + ", ".join(f"{t}:{m:.0f}" for t, m in r["rss_series"]))


if __name__ == "__main__":
    main()
