"""faceanon live: a real server on 127.0.0.1 (port 0), read with real HTTP clients and, when Debian's
chromium + chromedriver and selenium are installed, a real headless Chromium.

Every wait here has a deadline (socket timeouts, bounded polling loops, subprocess timeouts), so a
hang fails the test instead of stalling the suite.
"""

from __future__ import annotations

import contextlib
import http.client
import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import threading
import time
import urllib.error
import urllib.request
from pathlib import Path

import cv2
import numpy as np
import pytest

from faceanon.config import CompositeConfig, RefineConfig
from faceanon.live import AnonymizedFrame, Backoff, FrameStore, LiveSession, is_live_spec, parse_address
from faceanon.live.server import BOUNDARY, is_loopback
from faceanon.pipeline import Anonymizer
from faceanon.types import Detections, StreamInfo

skimage_data = pytest.importorskip("skimage.data")

ASTRO_FACE = (175, 70, 275, 180)  # the astronaut's face in skimage.data.astronaut() (512 x 512)
CLIP_SIZE = 320


# -- helpers ---------------------------------------------------------------------------------
def astronaut(size: int = CLIP_SIZE) -> np.ndarray:
    return cv2.resize(skimage_data.astronaut(), (size, size), interpolation=cv2.INTER_AREA)


def scaled_box(size: int, box=ASTRO_FACE) -> tuple[int, int, int, int]:
    s = size / 512
    return tuple(int(round(v * s)) for v in box)


class BoxDetector:
    """Stand-in detector: always reports the astronaut's face (scaled to the frame)."""

    def detect(self, frame):
        s = frame.shape[1] / 512
        return Detections(np.array([ASTRO_FACE], np.float32) * s, np.array([0.99], np.float32))


def blur_anonymizer(mode: str = "blur") -> Anonymizer:
    return Anonymizer(BoxDetector(), composite=CompositeConfig(mode=mode), refine=RefineConfig(max_rounds=0))


class FrameList:
    """A FrameSource stand-in: yields ``frames`` (cycled ``repeat`` times), then ends or raises."""

    def __init__(self, frames, *, fps=30.0, repeat=1, fail_with=None, kind="camera"):
        self.frames = list(frames)
        self.repeat = repeat
        self.fail_with = fail_with
        h, w = self.frames[0].shape[:2]
        self.info = StreamInfo(width=w, height=h, fps=fps, kind=kind)
        self.closed = threading.Event()

    def __iter__(self):
        for _ in range(self.repeat):
            for f in self.frames:
                if self.closed.is_set():
                    return
                yield f
        if self.fail_with is not None:
            raise self.fail_with

    def close(self):
        self.closed.set()


class LiveFrames:
    """A camera stand-in: delivers ``frames`` (cycled) forever at ``fps`` until closed."""

    def __init__(self, frames, fps=30.0):
        self.frames, self.fps = list(frames), fps
        h, w = self.frames[0].shape[:2]
        self.info = StreamInfo(width=w, height=h, fps=fps, kind="camera")
        self.closed = threading.Event()

    def __iter__(self):
        i = 0
        while not self.closed.wait(1 / self.fps):
            yield self.frames[i % len(self.frames)]
            i += 1

    def close(self):
        self.closed.set()


def endless(frames, fps=30.0):
    """Opener (spec -> source) for a live source delivering ``frames`` forever at ``fps``."""
    return lambda spec: LiveFrames(frames, fps)


@contextlib.contextmanager
def running(session: LiveSession, stop_within: float = 10.0):
    session.start()
    try:
        yield session
    finally:
        t = time.monotonic()
        session.stop()
        assert time.monotonic() - t < stop_within, "shutdown took too long"


def get(url: str, headers: dict | None = None, timeout: float = 5.0) -> tuple[int, dict, bytes]:
    req = urllib.request.Request(url, headers=headers or {})
    try:
        with urllib.request.urlopen(req, timeout=timeout) as r:
            return r.status, dict(r.headers), r.read()
    except urllib.error.HTTPError as e:
        return e.code, dict(e.headers), e.read()


def get_json(url: str, timeout: float = 5.0) -> dict:
    status, _, body = get(url, timeout=timeout)
    assert status == 200, (status, body[:200])
    return json.loads(body)


def wait_until(predicate, timeout: float, interval: float = 0.05, what: str = "condition"):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        value = predicate()
        if value:
            return value
        time.sleep(interval)
    raise AssertionError(f"timed out after {timeout} s waiting for {what}")


class MjpegClient:
    """A real HTTP client of /stream.mjpg (http.client), parsing multipart/x-mixed-replace."""

    def __init__(self, port: int, path: str = "/stream.mjpg", timeout: float = 5.0, rcvbuf: int | None = None):
        self.conn = http.client.HTTPConnection("127.0.0.1", port, timeout=timeout)
        if rcvbuf is not None:
            self.conn.sock = socket.create_connection(("127.0.0.1", port), timeout=timeout)
            self.conn.sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, rcvbuf)
        self.conn.request("GET", path)
        self.resp = self.conn.getresponse()
        self.status = self.resp.status
        self.content_type = self.resp.getheader("Content-Type", "")

    def next_part(self) -> tuple[dict, bytes]:
        fp = self.resp.fp
        line = fp.readline()
        while line in (b"\r\n", b"\n"):
            line = fp.readline()
        if not line:
            raise EOFError("stream ended")
        assert line.strip() == f"--{BOUNDARY}".encode(), line
        headers = {}
        while True:
            line = fp.readline().strip()
            if not line:
                break
            k, v = line.decode().split(":", 1)
            headers[k.strip().lower()] = v.strip()
        body = fp.read(int(headers["content-length"]))
        return headers, body

    def frames(self, n: int) -> list[tuple[dict, np.ndarray]]:
        out = []
        for _ in range(n):
            headers, body = self.next_part()
            img = cv2.imdecode(np.frombuffer(body, np.uint8), cv2.IMREAD_COLOR)
            assert img is not None, "a part that is not a JPEG"
            out.append((headers, cv2.cvtColor(img, cv2.COLOR_BGR2RGB)))
        return out

    def close(self):
        self.resp.close()  # the response owns the socket once the server said "Connection: close"
        self.conn.close()


def hf_energy(img: np.ndarray) -> float:
    """Mean |Laplacian| of the grey image: high-frequency detail (a blurred face has little)."""
    grey = cv2.cvtColor(img, cv2.COLOR_RGB2GRAY).astype(np.float32)
    return float(np.abs(cv2.Laplacian(grey, cv2.CV_32F)).mean())


def assert_face_anonymized(served: np.ndarray, original: np.ndarray):
    x1, y1, x2, y2 = scaled_box(served.shape[1], (190, 90, 260, 165))  # inside the face
    face_s, face_o = served[y1:y2, x1:x2], original[y1:y2, x1:x2]
    assert hf_energy(face_s) < 0.35 * hf_energy(face_o), (hf_energy(face_s), hf_energy(face_o))
    assert np.abs(face_s.astype(int) - face_o.astype(int)).mean() > 4
    # background far from the face (flag on the left, shuttle on the right) is kept
    s = served.shape[1] / 512
    for bx1, by1, bx2, by2 in [(0, 260, 90, 500), (360, 40, 470, 260)]:
        sl = np.s_[int(by1 * s) : int(by2 * s), int(bx1 * s) : int(bx2 * s)]
        diff = np.abs(served[sl].astype(int) - original[sl].astype(int)).mean()
        assert diff < 8, f"background changed: mean abs diff {diff:.1f}"


def make_clip(path: Path, frame: np.ndarray, n: int = 20, fps: int = 10) -> Path:
    """A tiny near-lossless H.264 clip of ``n`` copies of ``frame`` made with imageio-ffmpeg's ffmpeg."""
    import imageio_ffmpeg

    h, w = frame.shape[:2]
    cmd = [imageio_ffmpeg.get_ffmpeg_exe(), "-v", "error", "-y", "-f", "rawvideo", "-pix_fmt", "rgb24",
           "-s", f"{w}x{h}", "-r", str(fps), "-i", "-", "-c:v", "libx264", "-crf", "10", "-pix_fmt", "yuv420p",
           str(path)]
    subprocess.run(cmd, input=np.ascontiguousarray(frame).tobytes() * n, check=True, timeout=60)
    return path


@pytest.fixture(scope="module")
def clip(tmp_path_factory) -> Path:
    return make_clip(tmp_path_factory.mktemp("live") / "astronaut.mp4", astronaut())


def own_threads() -> list[str]:
    return [t.name for t in threading.enumerate() if t.name.startswith("faceanon-live")]


# -- pure parts ------------------------------------------------------------------------------
def test_parse_address_defaults_to_loopback():
    assert parse_address("8081") == ("127.0.0.1", 8081)
    assert parse_address(":8082") == ("127.0.0.1", 8082)
    assert parse_address("0.0.0.0:9000") == ("0.0.0.0", 9000)
    assert parse_address("[::1]:9001") == ("::1", 9001)
    assert parse_address("localhost") == ("localhost", 8080)
    with pytest.raises(Exception, match="bad port"):
        parse_address("host:http")
    assert is_loopback("127.0.0.1") and is_loopback("::1") and not is_loopback("0.0.0.0")


def test_live_specs():
    assert all(is_live_spec(s) for s in ["cam:0", "/dev/video0", "rtsp://drone/s", "http://x/s.mjpg", "-"])
    assert not any(is_live_spec(s) for s in ["clip.mp4", "dir/clip.mkv"])


def test_backoff_grows_exponentially_to_a_cap():
    b = Backoff(initial=0.5, factor=2, maximum=5)
    assert [b.delay(i) for i in range(1, 7)] == [0.5, 1, 2, 4, 5, 5]


# -- privacy by construction -----------------------------------------------------------------
def test_anonymized_frame_cannot_be_made_from_a_raw_frame():
    raw = astronaut(64)
    with pytest.raises(TypeError):
        AnonymizedFrame.from_result(raw, seq=1, t_read=0, t_read_wall=0)

    class LookAlike:  # has every attribute of a FrameResult, but did not come out of Anonymizer
        frame, faces, regions, held, timings = raw, Detections.empty(), np.zeros((0, 4)), 0, {}

    with pytest.raises(TypeError):
        AnonymizedFrame.from_result(LookAlike(), seq=1, t_read=0, t_read_wall=0)
    store = FrameStore()
    with pytest.raises(TypeError):
        store.publish(raw)
    with pytest.raises(TypeError):
        store.publish(LookAlike())
    good = AnonymizedFrame.from_result(blur_anonymizer().process(raw), seq=1, t_read=0, t_read_wall=0)
    store.publish(good)
    assert store.latest() is good
    assert not good.pixels.flags.writeable
    with pytest.raises(AttributeError):
        good.jpeg = b"raw"


def test_only_the_worker_builds_anonymized_frames():
    """AnonymizedFrame is a plain frozen dataclass: the promise rests on it being built only by
    from_result (in frames.py) and from_result being called only by the worker."""
    import faceanon

    builders, callers = set(), set()
    for path in Path(faceanon.__file__).parent.rglob("*.py"):
        src = path.read_text()
        if "AnonymizedFrame(" in src or "__new__" in src or (path.name == "frames.py" and src.count("cls(") != 1):
            builders.add(path.name)
        if ".from_result(" in src:
            callers.add(path.name)
    assert not builders and callers == {"worker.py"}


def test_http_layer_has_no_access_to_raw_frames():
    """The server module must not know the reader (where raw frames live)."""
    import faceanon.live.server as server

    src = Path(server.__file__).read_text()
    assert "reader" not in src.lower() and "RawFrame" not in src
    assert "LatestFrameReader" not in vars(server)


class FailingAnonymizer:
    """Wraps a real Anonymizer; ``process`` raises on the calls ``fail(i)`` selects."""

    mode = "blur"

    def __init__(self, fail):
        self.inner = blur_anonymizer("solid")
        self.fail = fail
        self.calls = 0

    def process(self, frame):
        self.calls += 1
        if self.fail(self.calls):
            raise RuntimeError("detector exploded")
        return self.inner.process(frame)


def test_failing_anonymizer_serves_nothing_never_the_raw_frame():
    frame = astronaut()
    anon = FailingAnonymizer(lambda i: True)
    with running(LiveSession("cam:0", anon, port=0, open_source=endless([frame]))) as s:
        wait_until(lambda: anon.calls >= 3, 5, what="anonymizer calls")
        status, _, _ = get(s.url + "frame.jpg")
        assert status == 503
        client = MjpegClient(s.port, timeout=1.0)
        with pytest.raises((TimeoutError, socket.timeout)):
            client.next_part()
        client.close()
        stats = get_json(s.url + "stats")
        assert stats["anonymizer"]["errors"] >= 3 and stats["anonymizer"]["frames"] == 0
        assert "detector exploded" in stats["anonymizer"]["last_error"]


def test_frames_that_fail_are_dropped_and_the_rest_are_anonymized():
    frame = astronaut()
    anon = FailingAnonymizer(lambda i: i % 2 == 0)
    x1, y1, x2, y2 = scaled_box(CLIP_SIZE)
    with running(LiveSession("cam:0", anon, port=0, open_source=endless([frame]))) as s:
        client = MjpegClient(s.port)
        for _, img in client.frames(6):
            # solid mode: the face is one flat colour in every frame served
            assert img[y1 + 10 : y2 - 10, x1 + 10 : x2 - 10].std(axis=(0, 1)).max() < 6
        client.close()
        assert get_json(s.url + "stats")["anonymizer"]["errors"] >= 2


# -- the stream, end to end ------------------------------------------------------------------
def test_stream_of_a_file_is_anonymized_and_background_kept(clip):
    from faceanon.pipeline import load_anonymizer

    original = astronaut()
    anon = load_anonymizer("blur", device="cpu")
    with running(LiveSession(str(clip), anon, port=0, loop=True)) as s:
        client = MjpegClient(s.port, timeout=10)
        assert client.status == 200 and client.content_type.startswith("multipart/x-mixed-replace")
        frames = client.frames(4)
        client.close()
        seqs = [int(h["x-frame-seq"]) for h, _ in frames]
        assert seqs == sorted(seqs) and len(set(seqs)) == 4
        for headers, img in frames:
            assert img.shape == original.shape
            assert int(headers["x-frame-faces"]) >= 1
            assert_face_anonymized(img, original)
        stats = get_json(s.url + "stats")
        assert stats["status"] == "live" and stats["mode"] == "blur" and stats["faces"] >= 1
        assert stats["source"]["width"] == CLIP_SIZE and stats["latency_ms"] > 0
        kp = get_json(s.url + "keypoints")
        assert kp["width"] == CLIP_SIZE and len(kp["points"]) > 20
        status, headers, body = get(s.url)
        assert status == 200 and b"ground station" in body and headers["Content-Type"].startswith("text/html")
        assert get(s.url + "nope")[0] == 404
    assert not own_threads()


def test_file_is_played_at_its_own_frame_rate(clip):
    # 20 frames at 10 fps: about 2 s of playing, not as fast as it decodes
    with running(LiveSession(str(clip), blur_anonymizer(), port=0)) as s:
        t0 = time.monotonic()
        assert s.wait_finished(10), "the clip did not end"
        took = time.monotonic() - t0
        st = s.stats()
        assert st["status"] == "ended" and st["source"]["frames_read"] == 20
        assert 1.5 < took < 6, took
        assert get_json(s.url + "health")["ok"]


def test_token_is_required_when_set():
    token = "s3cret-t0ken"
    with running(LiveSession("cam:0", blur_anonymizer(), port=0, token=token,
                             open_source=endless([astronaut(64)]))) as s:
        for path in ["", "stats", "stream.mjpg", "frame.jpg", "keypoints"]:
            assert get(s.url + path, timeout=3)[0] == 401, path
            assert get(s.url + path + "?token=wrong", timeout=3)[0] == 401, path
        assert get(s.url + "stats?token=" + token)[0] == 200
        assert get(s.url + "stats", headers={"Authorization": f"Bearer {token}"})[0] == 200
        assert get(s.url + "stats", headers={"X-Faceanon-Token": token})[0] == 200
        wait_until(lambda: get(s.url + "frame.jpg?token=" + token)[0] == 200, 5, what="first frame")
        health = get(s.url + "health")
        assert health[0] == 200 and set(json.loads(health[2])) == {"ok", "status"}


def test_loopback_without_token_refuses_foreign_host_headers():
    with running(LiveSession("cam:0", blur_anonymizer(), port=0, open_source=endless([astronaut(64)]))) as s:
        assert s.server.host == "127.0.0.1"
        assert get(s.url + "stats")[0] == 200
        assert get(s.url + "stats", headers={"Host": f"localhost:{s.port}"})[0] == 200
        assert get(s.url + "stats", headers={"Host": f"evil.example:{s.port}"})[0] == 403
        assert get(s.url + "stream.mjpg", headers={"Host": "evil.example"})[0] == 403


def test_slow_client_does_not_stall_a_fast_one():
    # Noise frames don't compress: each part is ~200 KB, so a client that stops reading fills the
    # socket buffers within a few frames and its handler blocks (in its own thread only).
    rng = np.random.default_rng(0)
    frames = [rng.integers(0, 256, (360, 480, 3), np.uint8) for _ in range(3)]
    with running(LiveSession("cam:0", blur_anonymizer(), port=0, open_source=endless(frames, fps=30))) as s:
        slow = MjpegClient(s.port, rcvbuf=4096)
        slow.next_part()
        stop = threading.Event()

        def read_slowly():  # one frame every 0.5 s, in its own thread
            with contextlib.suppress(Exception):
                while not stop.wait(0.5):
                    slow.next_part()

        slow_thread = threading.Thread(target=read_slowly, daemon=True)
        slow_thread.start()
        fast = MjpegClient(s.port)
        t0 = time.monotonic()
        published0 = s.store.published
        got = 0
        while time.monotonic() - t0 < 2.5:
            fast.next_part()
            got += 1
        published = s.store.published - published0
        assert published >= 15, f"worker too slow for this test ({published} frames)"
        assert got >= 0.8 * published, (got, published)
        clients = {c["id"]: c for c in get_json(s.url + "stats")["clients"]}
        assert len(clients) == 2
        slow_c, fast_c = sorted(clients.values(), key=lambda c: c["id"])
        assert slow_c["skipped"] > fast_c["skipped"]
        assert slow_c["sent"] < fast_c["sent"]
        stop.set()
        slow_thread.join(10)
        slow.close()
        fast.close()
        wait_until(lambda: len(get_json(s.url + "stats")["clients"]) == 0, 5, what="clients to leave")


def test_source_loss_reconnects_with_backoff_and_shows_status():
    frame = astronaut(96)
    allow = threading.Event()
    opens = []

    def opener(spec):
        opens.append(time.monotonic())
        if len(opens) == 1:  # the first camera delivers 5 frames, then is unplugged
            return FrameList([frame] * 5, fail_with=OSError("camera unplugged"))
        if not allow.is_set():
            raise OSError("no such device")
        return endless([frame])(spec)

    backoff = Backoff(initial=0.05, factor=2, maximum=0.2)
    with running(LiveSession("cam:0", blur_anonymizer(), port=0, open_source=opener, backoff=backoff)) as s:
        st = wait_until(lambda: (x := get_json(s.url + "stats"))["source"]["retries"] >= 4 and x, 5,
                        what="retries")
        assert st["status"] == "reconnecting"
        assert "no such device" in st["source"]["message"] or "unplugged" in st["source"]["message"]
        wait_until(lambda: len(opens) >= 4, 5, what="4 opens")
        gaps = np.diff(opens[1:4])  # 0.1 s then 0.2 s
        assert gaps[1] > gaps[0] * 1.3, gaps  # backing off
        seq_before = s.store.latest().seq
        allow.set()
        st = wait_until(lambda: (x := get_json(s.url + "stats"))["status"] == "live" and x, 5, what="live again")
        assert st["source"]["reconnects"] == 1 and st["source"]["losses"] == 1
        wait_until(lambda: s.store.latest().seq > seq_before, 5, what="frames after reconnect")


def test_url_source_lost_and_back_with_real_ffmpeg():
    """An http:// MJPEG source (another live server, read by the media layer's ffmpeg) goes away and
    comes back on the same port: the reader reports the loss, backs off, and reconnects."""
    frame = astronaut(160)
    up = LiveSession("cam:0", blur_anonymizer(), port=0, open_source=endless([frame], fps=15)).start()
    port = up.port
    backoff = Backoff(initial=0.2, factor=2, maximum=0.5)
    down = LiveSession(f"http://127.0.0.1:{port}/stream.mjpg", blur_anonymizer(), port=0, backoff=backoff)
    up2 = None
    try:
        with running(down) as s:
            wait_until(lambda: s.store.latest() is not None, 20, what="frames through the URL")
            assert s.stats()["status"] == "live" and s.stats()["source"]["kind"] == "stream"
            up.stop()
            st = wait_until(lambda: (x := get_json(s.url + "stats"))["status"] == "reconnecting" and x, 20,
                            what="reconnecting")
            assert st["source"]["losses"] == 1 and st["source"]["message"]
            wait_until(lambda: s.reader.retries >= 2, 20, what="a failed retry")
            up2 = LiveSession("cam:0", blur_anonymizer(), port=port, open_source=endless([frame], fps=15)).start()
            seq = s.store.latest().seq
            wait_until(lambda: s.stats()["status"] == "live" and s.store.latest().seq > seq, 20,
                       what="live again")
            assert s.stats()["source"]["reconnects"] == 1
    finally:
        up.stop()
        if up2 is not None:
            up2.stop()


def test_clean_shutdown_with_clients_connected():
    s = LiveSession("cam:0", blur_anonymizer(), port=0, open_source=endless([astronaut(96)]))
    s.start()
    clients = [MjpegClient(s.port) for _ in range(3)]
    for c in clients:
        c.next_part()
    idle = http.client.HTTPConnection("127.0.0.1", s.port, timeout=5)  # an idle keep-alive connection
    idle.request("GET", "/stats")
    idle.getresponse().read()
    t = time.monotonic()
    s.stop()
    assert time.monotonic() - t < 5
    assert not own_threads(), own_threads()
    for c in clients:
        with pytest.raises((EOFError, OSError, AssertionError, ValueError, http.client.HTTPException)):
            for _ in range(100):
                c.next_part()
        c.close()
    with pytest.raises(OSError):
        socket.create_connection(("127.0.0.1", s.port), timeout=1).close()
    s.stop()  # twice is fine


def test_recording_holds_the_anonymized_stream(tmp_path):
    out = tmp_path / "rec.mp4"
    original = astronaut()
    with running(LiveSession("cam:0", blur_anonymizer(), port=0, record=str(out),
                             open_source=endless([original], fps=10))) as s:
        wait_until(lambda: s.recorder.frames_written >= 10, 10, what="recorded frames")
    assert s.recorder.state == "finalized", s.recorder.stats()
    from faceanon.media import open_source

    with open_source(str(out)) as src:
        frames = list(src)
    assert len(frames) >= 10
    assert_face_anonymized(frames[len(frames) // 2], original)


# -- the CLI ---------------------------------------------------------------------------------
def test_cli_serves_then_ctrl_c_shuts_down_and_reaps_ffmpeg(clip, tmp_path):
    rec = tmp_path / "out.mp4"
    cmd = [*FACEANON, "live", str(clip), "--serve", "127.0.0.1:0", "--mode", "blur",
           "--device", "cpu", "--loop", "--token", "tok", "--record", str(rec)]
    proc = subprocess.Popen(cmd, stderr=subprocess.PIPE, text=True, env={**os.environ, "PYTHONUNBUFFERED": "1"})
    try:
        url = None
        deadline = time.monotonic() + 60
        lines = []
        while url is None and time.monotonic() < deadline:
            line = proc.stderr.readline()
            if not line:
                break
            lines.append(line)
            if "http://" in line:
                url = line.split("-> ", 1)[1].split()[0]
        assert url, "".join(lines)
        assert "=tok" not in "".join(lines)  # the token never goes to stderr (logs, scrollback)
        base = url.split("?")[0]
        assert get(base + "stats")[0] == 401
        wait_until(lambda: get_json(base + "stats?token=tok")["anonymizer"]["frames"] >= 3, 30, what="frames")
        children = _ffmpeg_children(proc.pid)
        assert children, "expected an ffmpeg child decoding the clip"
        proc.send_signal(signal.SIGINT)
        _, err = proc.communicate(timeout=30)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait(10)
    assert proc.returncode == 130, err
    assert "recorded" in err and "Traceback" not in err, err
    assert rec.exists() and rec.stat().st_size > 0
    for pid in children:
        assert not Path(f"/proc/{pid}").exists() or "zombie" in Path(f"/proc/{pid}/status").read_text().lower()


def test_cli_bad_source_is_one_line_error(tmp_path):
    cmd = [*FACEANON, "live", str(tmp_path / "missing.mp4"), "--serve", "127.0.0.1:0",
           "--mode", "blur", "--device", "cpu"]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=60)
    assert r.returncode != 0
    assert r.stderr.strip().startswith("faceanon: error:") and "Traceback" not in r.stderr, r.stderr


FACEANON = [sys.executable, "-c", "from faceanon.cli import main; main(prog_name='faceanon')"]


def _ffmpeg_children(pid: int) -> list[int]:
    out = []
    for p in Path("/proc").iterdir():
        if not p.name.isdigit():
            continue
        try:
            stat = (p / "stat").read_text()
            cmdline = (p / "cmdline").read_bytes()
        except OSError:
            continue
        ppid = int(stat.rsplit(")", 1)[1].split()[1])
        if ppid == pid and b"ffmpeg" in cmdline:
            out.append(int(p.name))
    return out


# -- the page in a real browser --------------------------------------------------------------
CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
CHROMEDRIVER = shutil.which("chromedriver")


def _browser():
    if not CHROMIUM or not CHROMEDRIVER:
        pytest.skip("needs Debian's chromium and chromium-driver (apt-get install -y chromium chromium-driver)")
    webdriver = pytest.importorskip("selenium.webdriver", reason="needs selenium (pip install selenium)")
    from selenium.webdriver.chrome.options import Options
    from selenium.webdriver.chrome.service import Service

    opts = Options()
    opts.binary_location = CHROMIUM
    profile = Path(os.environ.get("TMPDIR", "/tmp")) / f"faceanon-chromium-{os.getpid()}-{time.monotonic_ns()}"
    profile.mkdir()
    for flag in ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync",
                 "--disable-dev-shm-usage", f"--user-data-dir={profile}", "--window-size=1000,800"]:
        opts.add_argument(flag)
    driver = webdriver.Chrome(options=opts, service=Service(CHROMEDRIVER))
    driver.set_page_load_timeout(20)
    driver.set_script_timeout(10)
    return driver, profile


@pytest.mark.slow
def test_page_renders_frames_and_stats_in_headless_chromium():
    driver, profile = _browser()
    try:
        with running(LiveSession("cam:0", blur_anonymizer(), port=0, token="tk",
                                 open_source=endless([astronaut()], fps=15))) as s:
            driver.get(s.url + "?token=tk")
            js = driver.execute_script
            wait_until(lambda: js("return document.getElementById('video').naturalWidth") > 0, 15,
                       interval=0.2, what="a frame rendered in <img>")
            assert js("return document.getElementById('video').naturalWidth") == CLIP_SIZE
            n1 = wait_until(lambda: int(js("return document.getElementById('updates').textContent")), 10,
                            interval=0.2, what="stats")
            n2 = wait_until(lambda: (v := int(js("return document.getElementById('updates').textContent"))) > n1
                            and v, 10, interval=0.2, what="stats to update")
            assert n2 > n1
            assert js("return document.getElementById('status').textContent") == "live"
            assert float(js("return document.getElementById('fps').textContent")) > 0
            assert js("return document.getElementById('faces').textContent") == "1"
            assert js("return document.getElementById('latency').textContent").endswith("ms")
            js("document.getElementById('kp-toggle').click()")
            wait_until(lambda: js("return document.getElementById('kp-count').textContent").isdigit(), 10,
                       interval=0.2, what="keypoints")
            drawn = wait_until(lambda: js(
                "const c=document.getElementById('overlay');"
                "if(!c.width) return 0;"
                "const d=c.getContext('2d').getImageData(0,0,c.width,c.height).data;"
                "let n=0; for(let i=3;i<d.length;i+=4) if(d[i]) n++; return n;"), 10, interval=0.2,
                what="keypoints drawn on the canvas")
            assert drawn > 50
            assert any(c["path"] == "/stream.mjpg" for c in get_json(s.url + "stats?token=tk")["clients"])
    finally:
        driver.quit()
        shutil.rmtree(profile, ignore_errors=True)


def test_cli_serving_beyond_loopback_needs_a_token_or_insecure(tmp_path, clip):
    cmd = [*FACEANON, "live", str(clip), "--serve", "0.0.0.0:0", "--mode", "blur", "--device", "cpu"]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=60,
                       env={k: v for k, v in os.environ.items() if k != "FACEANON_LIVE_TOKEN"})
    assert r.returncode == 2, r.stderr
    lines = [ln for ln in r.stderr.splitlines() if ln.strip()]
    assert len(lines) == 1 and "--token" in lines[0] and "--insecure" in lines[0], r.stderr


def test_cli_corrupt_file_is_one_line_error_before_models_load(tmp_path):
    bad = tmp_path / "bad.mp4"
    bad.write_text("not a video\n")
    code = ("import atexit, sys\n"
            "atexit.register(lambda: sys.stderr.write('torch loaded: %s\\n' % ('torch' in sys.modules)))\n"
            "from faceanon.cli import main\n"
            f"main(['live', {str(bad)!r}, '--serve', '127.0.0.1:0', '--mode', 'blur'], prog_name='faceanon')\n")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert r.returncode == 2 and "faceanon: error: input" in r.stderr and "Traceback" not in r.stderr, r.stderr
    assert "torch loaded: False" in r.stderr, r.stderr
