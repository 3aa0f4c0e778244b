"""faceanon.media: sources, sinks, path helpers, error cases, Ctrl-C. Tiny clips (64x48, few frames)."""

from __future__ import annotations

import io
import os
import signal
import subprocess
import sys
import textwrap
import time
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest

from faceanon.errors import ConfigError, InputError, OutputError
from faceanon.media import (
    check_output,
    classify,
    default_output,
    ffmpeg_exe,
    list_media,
    mirrored_output,
    open_sink,
    open_source,
    probe,
    snap_fps,
)
from faceanon.media.ffmpeg import meaningful_error, parse_header
from faceanon.types import StreamInfo

ROOT = Path(__file__).resolve().parents[1]


def _info(w=64, h=48, fps="30", **kw) -> StreamInfo:
    fr = Fraction(fps)
    return StreamInfo(w, h, float(fr), fps, **kw)


def _write(path, frames, fps="30", **kw) -> Path:
    h, w = frames[0].shape[:2]
    with open_sink(path, _info(w, h, fps), **kw) as sink:
        for f in frames:
            sink.write(f)
    return Path(path)


def _read(spec, **kw):
    with open_source(spec, **kw) as src:
        return src.info, list(src)


def _interior(frame: np.ndarray) -> np.ndarray:
    """Pixels 2..5 of every 8x8 block (away from block edges, where 4:2:0 chroma bleeds)."""
    h, w = frame.shape[:2]
    return frame[: h // 8 * 8, : w // 8 * 8].reshape(h // 8, 8, w // 8, 8, 3)[:, 2:6, :, 2:6].astype(int)


# --------------------------------------------------------------------------------------- fps / parsing


@pytest.mark.parametrize("value, expected", [
    (29.97, Fraction(30000, 1001)), (23.98, Fraction(24000, 1001)), (59.94, Fraction(60000, 1001)),
    (30.0, Fraction(30)), (25, Fraction(25)), (12.5, Fraction(25, 2)), (Fraction(30000, 1001), Fraction(30000, 1001)),
])
def test_snap_fps(value, expected):
    assert snap_fps(value) == expected


def test_parse_header_rotation_audio_and_output_size():
    lines = [
        "Input #0, mov,mp4,m4a,3gp,3g2,mj2, from 'x.mp4':",
        "  Duration: 00:01:02.50, start: 0.000000, bitrate: 137 kb/s",
        "  Stream #0:0[0x1](und): Video: h264 (High) (avc1 / 0x31637661), yuv420p(progressive), 1920x1080 "
        "[SAR 1:1 DAR 16:9], 30 kb/s, 29.97 fps, 29.97 tbr, 30k tbn (default)",
        "    Side data:",
        "      Display Matrix: rotation of -90.00 degrees",
        "  Stream #0:1[0x2](und): Audio: aac (LC) (mp4a / 0x6134706D), 44100 Hz, mono, fltp, 72 kb/s",
        "Output #0, rawvideo, to 'pipe:':",
        "  Stream #0:0(und): Video: rawvideo (RGB[24] / 0x18424752), rgb24(pc), 1080x1920 [SAR 1:1], q=2-31",
    ]
    h = parse_header(lines)
    assert (h.width, h.height, h.out_width, h.out_height) == (1920, 1080, 1080, 1920)
    assert h.rotation == 90  # clockwise, like the legacy rotate=90 tag
    assert h.fps == pytest.approx(29.97) and h.duration == pytest.approx(62.5)
    assert h.audio_codecs == ["aac"] and h.video_codec == "h264"


def test_meaningful_error_prefers_the_specific_line():
    lines = ["[in#0 @ 0x55] moov atom not found",
             "[in#0 @ 0x55] Error opening input: Invalid data found when processing input",
             "Error opening input file x.mp4.", "Error opening input files: Invalid data found when processing input"]
    assert meaningful_error(lines) == "moov atom not found"


# --------------------------------------------------------------------------------------- sources


@pytest.mark.parametrize("fps", ["30", "30000/1001", "25"])
def test_video_source_info_exact(tiny_clip, fps):
    clip = tiny_clip(fps=fps, frames=7, audio=(fps == "30"))
    info, frames = _read(clip)
    assert info.fps_fraction == fps
    assert info.fps == pytest.approx(float(Fraction(fps)))
    assert info.n_frames == 7 == len(frames)
    assert info.duration == pytest.approx(7 / float(Fraction(fps)), abs=1e-6)
    assert info.has_audio == (fps == "30")
    assert (info.width, info.height, info.rotation, info.kind) == (64, 48, 0, "video")
    assert all(f.shape == (48, 64, 3) and f.dtype == np.uint8 and f.flags.c_contiguous for f in frames)
    assert frames[0] is not frames[1] and not np.shares_memory(frames[0], frames[1])


@pytest.mark.parametrize("rotation", [90, 270, 180])
def test_rotation_applied_and_recorded(tmp_path, pattern_frames, rotation):
    frame = pattern_frames(1)[0].copy()
    frame[:8, :8] = (255, 0, 0)  # red marker top-left of the coded picture
    plain = _write(tmp_path / "plain.mp4", [frame] * 3, crf=0)
    rotated = tmp_path / "rot.mp4"
    subprocess.run([ffmpeg_exe(), "-hide_banner", "-loglevel", "error", "-y", "-display_rotation", str(-rotation),
                    "-i", str(plain), "-c", "copy", str(rotated)], check=True)
    info, frames = _read(rotated)
    assert info.rotation == rotation
    expect = np.rot90(frame, k=-rotation // 90)  # clockwise display rotation
    assert (info.height, info.width) == expect.shape[:2] == frames[0].shape[:2]
    assert np.abs(frames[0].astype(int) - expect.astype(int)).mean() < 4


def test_tiny_clip_fixture_rotation(tiny_clip):
    info, frames = _read(tiny_clip(rotation=90, frames=3))
    assert (info.width, info.height, info.rotation) == (48, 64, 90)
    assert frames[0].shape == (64, 48, 3)


def test_early_stop_and_close_reaps_ffmpeg(tiny_clip):
    src = open_source(tiny_clip(frames=30))
    proc = src._proc.proc
    for i, _ in enumerate(src):
        if i == 2:
            break
    src.close()
    assert proc.poll() is not None  # reaped, not a zombie or a stray
    src.close()  # idempotent
    with open_source(tiny_clip(frames=30)) as src2:
        next(iter(src2))
        proc2 = src2._proc.proc
    assert proc2.poll() is not None


def test_example_clip(example_clip):
    with open_source(example_clip) as src:
        info = src.info
        first = next(iter(src))
    assert (info.width, info.height, info.fps_fraction, info.n_frames, info.has_audio) == (1280, 720, "30", 90, True)
    assert info.duration == pytest.approx(3.0)
    assert first.shape == (720, 1280, 3)
    assert example_clip.stat().st_size < 1_500_000


# --------------------------------------------------------------------------------------- round trips


@pytest.mark.parametrize("fps, audio, ext", [("30000/1001", True, ".mp4"), ("25", False, ".mkv"), ("30", True, ".mov")])
def test_round_trip_count_fps_duration_audio(tiny_clip, tmp_path, fps, audio, ext):
    clip = tiny_clip(fps=fps, frames=9, audio=audio)
    out = tmp_path / f"out{ext}"
    with open_source(clip) as src, open_sink(out, src.info, audio_from=clip) as sink:
        for f in src:
            sink.write(f)
    a, b = probe(clip), probe(out)
    assert b.n_frames == a.n_frames == 9
    assert b.fps == a.fps == Fraction(fps)
    assert b.duration == pytest.approx(a.duration, abs=1e-6)
    assert bool(b.header.audio_codecs) == audio
    if audio:
        assert b.header.audio_codecs == ["aac"]  # copied, not re-encoded into something else
        assert b.header.duration == pytest.approx(a.duration, abs=0.05)


def test_audio_shorter_than_video_does_not_cut_video(tiny_clip, tmp_path):
    clip = tiny_clip(frames=15, audio=True, audio_seconds=0.1)
    out = tmp_path / "out.mp4"
    with open_source(clip) as src, open_sink(out, src.info, audio_from=clip) as sink:
        for f in src:
            sink.write(f)
    assert probe(out).n_frames == 15 and probe(out).header.audio_codecs == ["aac"]


def test_audio_longer_than_video_is_cut_at_video_end(tiny_clip, tmp_path):
    clip = tiny_clip(frames=6, audio=True, audio_seconds=2.0)
    out = tmp_path / "out.mp4"
    with open_source(clip) as src, open_sink(out, src.info, audio_from=clip) as sink:
        for f in src:
            sink.write(f)
    p = probe(out)
    assert p.n_frames == 6
    assert p.header.duration < 0.2 + 0.05  # 6 frames = 0.2 s, audio cut to match (packet granularity)


def test_no_audio_when_audio_from_is_none(tiny_clip, tmp_path):
    clip = tiny_clip(frames=4, audio=True)
    with open_source(clip) as src, open_sink(tmp_path / "o.mp4", src.info) as sink:
        for f in src:
            sink.write(f)
    assert probe(tmp_path / "o.mp4").header.audio_codecs == []


def test_pixels_survive_encode_decode(tmp_path, pattern_frames):
    frames = pattern_frames(6)
    out = _write(tmp_path / "p.mp4", frames, crf=12)
    info, back = _read(out)
    assert len(back) == 6 and (info.width, info.height) == (64, 48)
    for f, g in zip(frames, back, strict=True):
        err = np.abs(_interior(f) - _interior(g))
        assert err.mean() < 2.5 and err.max() < 20  # same colours, same channel order, same matrix
    # channel order: a pure red frame comes back red, not blue
    red = np.zeros((48, 64, 3), np.uint8)
    red[..., 0] = 220
    _, back = _read(_write(tmp_path / "red.mp4", [red] * 2))
    assert back[0][..., 0].mean() > 200 and back[0][..., 2].mean() < 30


def test_odd_size_is_padded_to_even(tmp_path, pattern_frames):
    frames = [f[:47, :63].copy() for f in pattern_frames(3)]
    with open_sink(tmp_path / "odd.mp4", _info(63, 47)) as sink:
        assert sink.padded_size == (64, 48)  # said, so the CLI can tell the user
        for f in frames:
            sink.write(f)
    info, back = _read(tmp_path / "odd.mp4")
    assert (info.width, info.height, len(back)) == (64, 48, 3)
    assert np.abs(_interior(back[0][:40, :56]) - _interior(frames[0][:40, :56])).mean() < 3


# --------------------------------------------------------------------------------------- stdin / stdout


def _y4m_bytes(clip: Path) -> bytes:
    return subprocess.run([ffmpeg_exe(), "-hide_banner", "-loglevel", "error", "-i", str(clip), "-f", "yuv4mpegpipe",
                           "-pix_fmt", "yuv420p", "-"], check=True, capture_output=True).stdout


def test_stdin_y4m_autodetected(tiny_clip):
    clip = tiny_clip(fps="30000/1001", frames=5)
    data = _y4m_bytes(clip)
    assert data.startswith(b"YUV4MPEG2")
    info, frames = _read("-", stdin=io.BytesIO(data))
    assert (info.width, info.height, info.fps_fraction, info.kind, len(frames)) == (64, 48, "30000/1001", "pipe", 5)
    _, ref = _read(clip)
    assert np.abs(frames[2].astype(int) - ref[2].astype(int)).mean() < 3


def test_stdout_y4m_and_back(pattern_frames):
    frames = pattern_frames(4)
    buf = io.BytesIO()
    with open_sink("-", _info(fps="30000/1001"), stdout=buf) as sink:
        for f in frames:
            sink.write(f)
    data = buf.getvalue()
    assert data.startswith(b"YUV4MPEG2 W64 H48 F30000:1001")
    assert data.count(b"FRAME") == 4
    info, back = _read("-", stdin=io.BytesIO(data))
    assert len(back) == 4 and info.fps_fraction == "30000/1001"
    assert np.abs(_interior(back[1]) - _interior(frames[1])).mean() < 2.5


def test_raw_stdin_and_stdout_exact(pattern_frames):
    frames = pattern_frames(3)
    raw = b"".join(f.tobytes() for f in frames)
    info, back = _read("-", size=(64, 48), fps=25, stdin=io.BytesIO(raw))
    assert (info.width, info.height, info.fps_fraction, len(back)) == (64, 48, "25", 3)
    assert all(np.array_equal(a, b) for a, b in zip(frames, back, strict=True))
    _, back = _read("-", size="64x48", fps="30000/1001", stdin=io.BytesIO(raw))
    assert len(back) == 3
    out = io.BytesIO()
    with open_sink("-", info, fmt="raw", stdout=out) as sink:
        for f in frames:
            sink.write(f)
    assert out.getvalue() == raw


def test_raw_stdin_errors(pattern_frames):
    raw = pattern_frames(1)[0].tobytes()
    with pytest.raises(InputError, match="--size WxH and --fps"):
        open_source("-", stdin=io.BytesIO(raw))
    with pytest.raises(InputError, match="no data"):
        open_source("-", stdin=io.BytesIO(b""))
    with pytest.raises(InputError, match="ended inside a frame"):
        _read("-", size=(64, 48), fps=30, stdin=io.BytesIO(raw + raw[:100]))
    with pytest.raises(InputError, match="no frames"):
        _read("-", size=(64, 48), fps=30, stdin=io.BytesIO(b""))
    with pytest.raises(ConfigError):
        open_source("-", size="64by48", fps=30, stdin=io.BytesIO(raw))
    with pytest.raises(InputError, match="not y4m"):
        open_source("-", input_format="y4m", stdin=io.BytesIO(raw))


def test_real_pipes_y4m_in_y4m_out(tiny_clip):
    """A child process reads y4m from its real stdin and writes y4m to its real stdout (fd paths)."""
    clip = tiny_clip(frames=6)
    code = textwrap.dedent("""
        from faceanon.media import open_source, open_sink
        with open_source("-") as src, open_sink("-", src.info) as sink:
            for f in src:
                sink.write(f)
    """)
    res = subprocess.run([sys.executable, "-c", code], input=_y4m_bytes(clip), capture_output=True, timeout=60)
    assert res.returncode == 0, res.stderr.decode()
    assert res.stdout.startswith(b"YUV4MPEG2 W64 H48 F30:1") and res.stdout.count(b"FRAME") == 6


# --------------------------------------------------------------------------------------- images


def test_image_read_write(tmp_path, pattern_frames):
    frame = pattern_frames(1)[0]
    png = _write(tmp_path / "a.png", [frame])
    info, back = _read(png)
    assert (info.kind, info.n_frames, len(back)) == ("image", 1, 1)
    assert np.array_equal(back[0], frame)  # lossless, RGB order kept through cv2's BGR
    jpg = _write(tmp_path / "a.jpg", [frame])
    _, back = _read(jpg)
    assert np.abs(_interior(back[0]) - _interior(frame)).mean() < 4
    import cv2

    cv2.imwrite(str(tmp_path / "g.png"), frame[..., 0])  # grayscale file -> 3 channels
    _, back = _read(tmp_path / "g.png")
    assert back[0].shape == (48, 64, 3)


def test_image_sink_takes_one_frame(tmp_path, pattern_frames):
    sink = open_sink(tmp_path / "x.png", _info())
    sink.write(pattern_frames(1)[0])
    with pytest.raises(OutputError, match="one frame"):
        sink.write(pattern_frames(1)[0])
    assert not any(tmp_path.iterdir())


def test_image_sequence_sink(tmp_path, pattern_frames):
    frames = pattern_frames(3)
    seq = tmp_path / "seq"
    seq.mkdir()
    sink = open_sink(seq / "f_%04d.png", _info())
    for f in frames:
        sink.write(f)
    assert not list(seq.glob("f_*.png"))  # hidden temps until close
    sink.close()
    assert [p.name for p in list_media(seq)] == ["f_0001.png", "f_0002.png", "f_0003.png"]
    assert np.array_equal(_read(seq / "f_0002.png")[1][0], frames[1])


# --------------------------------------------------------------------------------------- sink safety


def test_temp_file_until_close(tmp_path, pattern_frames):
    out = tmp_path / "v.mp4"
    sink = open_sink(out, _info())
    frames = pattern_frames(3)
    for f in frames:
        sink.write(f)
    sink._proc.proc.stdin.flush()
    deadline = time.time() + 20
    while not (tmp_path / ".v.partial.mp4").exists() and time.time() < deadline:
        time.sleep(0.02)  # ffmpeg creates its output once the first frame is through
    assert [p.name for p in tmp_path.iterdir()] == [".v.partial.mp4"]
    assert not out.exists()
    for f in frames:
        sink.write(f)
        assert not out.exists()
    assert sink.close() == out
    assert [p.name for p in tmp_path.iterdir()] == ["v.mp4"]
    assert probe(out).n_frames == 6


def test_abort_leaves_nothing(tmp_path, pattern_frames):
    out = tmp_path / "v.mp4"
    sink = open_sink(out, _info())
    for f in pattern_frames(3):
        sink.write(f)
    proc = sink._proc.proc
    sink.abort()
    assert proc.poll() is not None and not any(tmp_path.iterdir())
    with pytest.raises(OutputError, match="aborted"):
        sink.close()


@pytest.mark.parametrize("exc", [KeyboardInterrupt, RuntimeError])
def test_context_manager_aborts_on_exception(tmp_path, pattern_frames, exc):
    with pytest.raises(exc):
        with open_sink(tmp_path / "v.mp4", _info()) as sink:
            sink.write(pattern_frames(1)[0])
            raise exc()
    assert not any(tmp_path.iterdir())


def test_ctrl_c_in_a_real_process_leaves_no_file(tmp_path):
    """SIGINT to the writer's whole process group (what a terminal does): no output, no temp, no ffmpeg."""
    out = tmp_path / "v.mp4"
    code = textwrap.dedent(f"""
        import sys, numpy as np
        from faceanon.media import open_sink
        from faceanon.types import StreamInfo
        frame = np.full((48, 64, 3), 128, np.uint8)
        with open_sink({str(out)!r}, StreamInfo(64, 48, 30.0, "30")) as sink:
            print(sink._proc.proc.pid, flush=True)
            while True:
                sink.write(frame)
    """)
    child = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                             start_new_session=True)
    ffmpeg_pid = int(child.stdout.readline())
    deadline = time.time() + 20
    while not (tmp_path / ".v.partial.mp4").exists() and time.time() < deadline:
        time.sleep(0.05)
    time.sleep(0.3)
    os.killpg(child.pid, signal.SIGINT)
    child.wait(timeout=30)
    assert b"KeyboardInterrupt" in child.stderr.read()
    assert not any(tmp_path.iterdir())
    with pytest.raises(ProcessLookupError):
        os.kill(ffmpeg_pid, 0)


def test_encoder_failure_is_one_line_output_error(tmp_path, pattern_frames):
    out = tmp_path / "v.mp4"
    with pytest.raises(OutputError) as e:
        with open_sink(out, _info(), preset="no-such-preset") as sink:  # x264 refuses to open
            for f in pattern_frames(40):
                sink.write(f)
    msg = str(e.value)
    assert "\n" not in msg and str(out) in msg and "ffmpeg failed" in msg, msg
    assert not any(tmp_path.iterdir())
    with pytest.raises(OutputError, match="Unknown encoder|unknown encoder"):
        with open_sink(out, _info(), codec="no_such_codec", fmt="mp4") as sink:
            for f in pattern_frames(40):
                sink.write(f)
    assert not any(tmp_path.iterdir())


def test_sink_rejects_wrong_frames(tmp_path):
    with open_sink(tmp_path / "v.mp4", _info()) as sink:
        with pytest.raises(ValueError):
            sink.write(np.zeros((48, 64), np.uint8))
        with pytest.raises(ValueError):
            sink.write(np.zeros((40, 64, 3), np.uint8))
        sink.write(np.zeros((48, 64, 3), np.uint8))


def test_sink_with_no_frames_is_an_error(tmp_path):
    sink = open_sink(tmp_path / "v.mp4", _info())
    with pytest.raises(OutputError, match="no frames"):
        sink.close()
    assert not any(tmp_path.iterdir())


def test_h264_into_webm_refused(tmp_path):
    with pytest.raises(OutputError, match=r"\.mp4"):
        open_sink(tmp_path / "v.webm", _info())


# --------------------------------------------------------------------------------------- input errors


def test_input_errors_are_one_line_naming_the_file(tmp_path, tiny_clip):
    clip = tiny_clip(frames=30)
    (tmp_path / "empty.mp4").write_bytes(b"")
    (tmp_path / "text.mp4").write_text("not a video\n")
    (tmp_path / "noise.mkv").write_bytes(np.random.default_rng(0).integers(0, 256, 5000, dtype=np.uint8).tobytes())
    (tmp_path / "trunc.mp4").write_bytes(clip.read_bytes()[: clip.stat().st_size // 2])  # moov at the end: gone
    faststart = tmp_path / "fs.mp4"
    subprocess.run([ffmpeg_exe(), "-hide_banner", "-loglevel", "error", "-i", str(clip), "-c", "copy",
                    "-movflags", "+faststart", str(faststart)], check=True)
    data = faststart.read_bytes()
    (tmp_path / "fstrunc.mp4").write_bytes(data[: len(data) * 2 // 3])  # index intact, data cut
    subprocess.run([ffmpeg_exe(), "-hide_banner", "-loglevel", "error", "-f", "lavfi", "-i", "sine=duration=0.2",
                    "-c:a", "aac", str(tmp_path / "audio.m4a")], check=True)
    subprocess.run([ffmpeg_exe(), "-hide_banner", "-loglevel", "error", "-f", "lavfi", "-i", "testsrc2=size=64x48",
                    "-frames:v", "0", "-c:v", "libx264", str(tmp_path / "zero.mp4")], check=True)
    (tmp_path / "bad.png").write_bytes(b"\x89PNG garbage")
    (tmp_path / "folder").mkdir()
    cases = {
        "missing.mp4": "no such file",
        "missing.png": "no such file",
        "empty.mp4": "empty",
        "text.mp4": "not a video",
        "noise.mkv": "",
        "trunc.mp4": "not a video",

        "audio.m4a": "no video stream",
        "zero.mp4": "",
        "bad.png": "not an image",
        "folder": "folder",
    }
    for name, words in cases.items():
        path = tmp_path / name
        with pytest.raises(InputError) as e:
            _read(path)
        msg = str(e.value)
        assert "\n" not in msg and str(path) in msg and words in msg, (name, msg)
    with pytest.raises(InputError, match="truncated"):
        _read(tmp_path / "fstrunc.mp4", strict=True)
    # a damaged file is read by default: every frame that decodes
    _, frames = _read(tmp_path / "fstrunc.mp4")
    assert 0 < len(frames) < 30


def test_size_fps_for_a_file_is_a_config_error(tiny_clip):
    with pytest.raises(ConfigError):
        open_source(tiny_clip(), size=(64, 48))


def test_camera_errors():
    for spec in ("/dev/video9", "cam:9"):
        with pytest.raises(InputError, match="/dev/video9 not found") as e:
            open_source(spec)
        assert spec in str(e.value)


def test_unreachable_url_is_input_error():
    t = time.time()
    with pytest.raises(InputError, match="127.0.0.1"):
        open_source("http://127.0.0.1:9/nothing.mp4")
    assert time.time() - t < 20


# --------------------------------------------------------------------------------------- paths


def test_classify(tmp_path):
    assert classify("-") == "stdin"
    assert classify("cam:0") == classify("/dev/video2") == "camera"
    for url in ("rtsp://h/s", "http://h/a.mp4", "https://h/x.m3u8", "udp://@:1234", "srt://h:1"):
        assert classify(url) == "url"
    assert classify(tmp_path) == "dir"
    assert classify("a/B.JPG") == classify("x.png") == "image"
    assert classify("x.mp4") == classify("x.weird") == classify("missing.mov") == "video"


def test_list_media(tmp_path):
    for rel in ("b.mp4", "a/c.PNG", "a/z/d.mkv", "notes.txt", ".hidden.mp4", ".git/x.mp4", "a/.v.partial.mp4"):
        p = tmp_path / rel
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_bytes(b"x")
    assert [p.relative_to(tmp_path).as_posix() for p in list_media(tmp_path)] == ["a/c.PNG", "a/z/d.mkv", "b.mp4"]
    with pytest.raises(InputError):
        list_media(tmp_path / "nope")
    with pytest.raises(InputError):
        list_media(tmp_path / "b.mp4")


def test_default_and_mirrored_output(tmp_path):
    assert default_output("d/clip.mp4") == Path("d/clip_anonymized.mp4")
    assert default_output("d/clip.MOV") == Path("d/clip_anonymized.MOV")
    assert default_output("d/clip.mkv") == Path("d/clip_anonymized.mkv")
    assert default_output("d/clip.webm") == Path("d/clip_anonymized.mp4")
    assert default_output("d/clip.avi") == Path("d/clip_anonymized.avi")
    assert default_output("d/img.JPG") == Path("d/img_anonymized.JPG")
    assert default_output(tmp_path) == tmp_path.with_name(tmp_path.name + "_anonymized")
    for spec in ("-", "cam:0", "rtsp://x/y"):
        with pytest.raises(OutputError):
            default_output(spec)
    assert mirrored_output("in/a/b.webm", "in", "out") == Path("out/a/b.mp4")
    assert mirrored_output("in/a/c.png", "in", "out") == Path("out/a/c.png")


def test_check_output(tmp_path):
    src = tmp_path / "in.mp4"
    src.write_bytes(b"x")
    (tmp_path / "link.mp4").symlink_to(src)
    os.link(src, tmp_path / "hard.mp4")
    for same in (src, tmp_path / "link.mp4", tmp_path / "hard.mp4", tmp_path / "sub" / ".." / "in.mp4"):
        (tmp_path / "sub").mkdir(exist_ok=True)
        with pytest.raises(OutputError, match="is the input"):
            check_output(same, [src])
    with pytest.raises(OutputError, match="folder"):
        check_output(tmp_path, [src])
    with pytest.raises(OutputError, match="does not exist"):
        check_output(tmp_path / "no" / "o.mp4", [src])
    assert check_output(tmp_path / "new" / "o.mp4", [src], make_dirs=True) == tmp_path / "new" / "o.mp4"
    assert (tmp_path / "new").is_dir()
    with pytest.raises(OutputError):
        check_output(src / "o.mp4", [])  # parent is a file
    assert check_output("-", [src]) is None
    assert check_output(tmp_path / "o.mp4", ["-", "cam:0", src]) == tmp_path / "o.mp4"
    with pytest.raises(OutputError, match="is the input"):  # open_sink refuses writing onto audio_from
        open_sink(src, _info(), audio_from=src)


def test_http_url_source(tiny_clip):
    """A clip served over HTTP by a local server decodes like the file (the URL code path)."""
    import functools
    import http.server
    import threading

    clip = tiny_clip(frames=5)
    class Quiet(http.server.SimpleHTTPRequestHandler):
        def log_message(self, *args):
            pass

    handler = functools.partial(Quiet, directory=str(clip.parent))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    try:
        url = f"http://127.0.0.1:{server.server_address[1]}/{clip.name}"
        assert classify(url) == "url"
        info, frames = _read(url)
    finally:
        server.shutdown()
        server.server_close()
    assert (info.kind, info.width, info.height, info.fps_fraction, len(frames)) == ("stream", 64, 48, "30", 5)


def test_encoder_killed_mid_stream_is_output_error(tmp_path, pattern_frames):
    out = tmp_path / "v.mp4"
    sink = open_sink(out, _info())
    frame = pattern_frames(1)[0]
    sink.write(frame)
    sink._proc.proc.kill()
    with pytest.raises(OutputError, match="ffmpeg") as e:
        for _ in range(200):  # the pipe buffer may take a few frames before the write fails
            sink.write(frame)
        sink.close()
    assert "\n" not in str(e.value) and str(out) in str(e.value)
    assert not any(tmp_path.iterdir())


def test_forced_input_format_for_a_file(tiny_clip, tmp_path):
    y4m = tmp_path / "clip.bin"
    y4m.write_bytes(_y4m_bytes(tiny_clip(frames=4)))
    info, frames = _read(y4m, input_format="y4m")
    assert (info.width, info.height, info.fps_fraction, len(frames)) == (64, 48, "30", 4)
    with pytest.raises(ConfigError):
        open_source(y4m, input_format="raw")


# --------------------------------------------------------------------------------------- timing, damage, streams


def _ff(*args) -> None:
    subprocess.run([ffmpeg_exe(), "-hide_banner", "-loglevel", "error", "-nostdin", "-y", *map(str, args)], check=True)


def _shown(path) -> tuple[list[Fraction], dict[int, Fraction]]:
    """Independently of faceanon: each decoded video frame's pts (seconds, showinfo) and each
    stream's end (the last packet's pts + duration, framecrc), keyed by stream index."""
    log = subprocess.run([ffmpeg_exe(), "-hide_banner", "-nostats", "-i", str(path), "-map", "0:v:0",
                          "-vf", "showinfo=checksum=0", "-f", "null", "-"], capture_output=True, text=True).stderr
    crc = subprocess.run([ffmpeg_exe(), "-hide_banner", "-loglevel", "error", "-i", str(path), "-c", "copy",
                          "-f", "framecrc", "-"], capture_output=True, text=True).stdout
    tbs, ends = {}, {}
    for line in crc.splitlines():
        if line.startswith("#tb "):
            k, tb = line[4:].split(":")
            tbs[int(k)] = Fraction(tb.strip())
        elif line and not line.startswith("#"):
            f = [x.strip() for x in line.split(",")]
            k = int(f[0])
            ends[k] = max(ends.get(k, Fraction(0)), (int(f[2]) + int(f[3])) * tbs[k])
    vtb = tbs[0]
    pts = [int(m) * vtb for m in __import__("re").findall(r"\bn:\s*\d+\s+pts:\s*(-?\d+)", log)]
    return pts, ends


def _copy_through(src_path, out, **kw) -> None:
    with open_source(src_path, **kw) as src, open_sink(out, src.info, audio_from=src_path,
                                                      timeline=src.timeline) as sink:
        for f in src:
            sink.write(f)


def test_variable_frame_rate_keeps_every_timestamp_and_audio_sync(tmp_path):
    clip = tmp_path / "vfr.mp4"  # 3 s: 15 fps for 1.5 s, then 30 fps; audio over all of it
    _ff("-f", "lavfi", "-i", "testsrc2=size=96x64:rate=30:duration=3", "-f", "lavfi", "-i", "sine=duration=3",
        "-vf", r"select='gte(t\,1.5)+not(mod(n\,2))'", "-fps_mode", "passthrough", "-c:v", "libx264",
        "-pix_fmt", "yuv420p", "-c:a", "aac", clip)
    pin, _ = _shown(clip)
    assert len(pin) == 68 and pin[23] - pin[22] == Fraction(1, 30) and pin[1] - pin[0] == Fraction(1, 15)
    out = tmp_path / "out.mp4"
    _copy_through(clip, out)
    pout, ends = _shown(out)
    tick = Fraction(1, 15360)  # the output keeps the input's time base
    assert len(pout) == len(pin)
    assert max(abs(a - b) for a, b in zip(pin, pout)) <= tick
    assert abs(ends[0] - ends[1]) <= Fraction(1, 30)  # audio and video end together (within a frame)
    assert abs(ends[0] - 3) <= Fraction(1, 30)


def test_long_gap_between_frames_is_kept(tmp_path):
    clip = tmp_path / "gap.mkv"  # 10 frames at 10 fps, the last one shown at t = 600 s
    _ff("-f", "lavfi", "-i", "testsrc2=size=64x48:rate=10", "-frames:v", "10",
        "-vf", "setpts='if(eq(N,9),600/TB,PTS)'", "-fps_mode", "passthrough", "-c:v", "libx264", clip)
    pin, _ = _shown(clip)
    assert pin[-1] == 600
    out = tmp_path / "out.mp4"
    _copy_through(clip, out)
    pout, _ = _shown(out)
    assert len(pout) == 10 and max(abs(a - b) for a, b in zip(pin, pout)) <= Fraction(1, 1000)
    assert probe(out).duration == pytest.approx(600.1, abs=0.01)


def _damaged_clip(tmp_path) -> Path:
    clean = tmp_path / "clean.mp4"
    _ff("-f", "lavfi", "-i", "testsrc2=size=320x240:rate=25:duration=3", "-c:v", "libx264", "-pix_fmt", "yuv420p",
        clean)
    data = bytearray(clean.read_bytes())
    at = data.find(b"mdat") + 30000
    data[at:at + 3000] = b"\xff" * 3000  # NAL sizes inside mdat become garbage: frames are lost
    damaged = tmp_path / "damaged.mp4"
    damaged.write_bytes(bytes(data))
    return damaged


def test_damaged_mdat_keeps_frame_count_and_timing_or_refuses_with_strict(tmp_path):
    damaged = _damaged_clip(tmp_path)
    pin = probe(damaged)
    assert pin.n_frames == 75 and pin.damage
    out = tmp_path / "out.mp4"
    with open_source(damaged) as src, open_sink(out, src.info, timeline=src.timeline) as sink:
        for f in src:
            sink.write(f)
        assert src.damaged_missing > 0 and src.damaged >= src.damaged_missing
    pout, ends = _shown(out)
    assert len(pout) == 75 and pout == [Fraction(i, 25) for i in range(75)]
    with pytest.raises(InputError, match="--strict"):
        _read(damaged, strict=True)


def test_each_video_stream_can_be_opened_and_written_back(tmp_path):
    two = tmp_path / "two.mp4"
    _ff("-f", "lavfi", "-i", "testsrc2=size=64x48:rate=10:duration=0.5", "-f", "lavfi",
        "-i", "testsrc=size=32x24:rate=10:duration=0.5", "-map", "0:v", "-map", "1:v", "-c:v", "libx264", two)
    info0, f0 = _read(two)
    info1, f1 = _read(two, stream=1)
    assert info0.extra["video_streams"] == 2 and (info0.width, info1.width) == (64, 32)
    assert len(f0) == len(f1) == 5
    second = tmp_path / "second.mp4"
    _write(second, f1, fps="10")
    out = tmp_path / "out.mp4"
    _write(out, f0, fps="10", extra_video=[second])
    back0, back1 = _read(out), _read(out, stream=1)
    assert back0[0].extra["video_streams"] == 2 and (back0[0].width, back1[0].width) == (64, 32)
    assert len(back0[1]) == len(back1[1]) == 5


def test_metadata_removed_by_default_kept_on_request(tmp_path):
    clip = tmp_path / "gps.mov"
    _ff("-f", "lavfi", "-i", "testsrc2=size=64x48:rate=10:duration=0.5", "-f", "lavfi", "-i", "sine=duration=0.5",
        "-c:v", "libx264", "-c:a", "aac", "-metadata", "location=+48.8584+002.2945/",
        "-metadata", "title=Home of Jane Doe", "-metadata:s:a", "handler_name=Jane's phone", "-metadata:s:v",
        "handler_name=Jane's phone", clip)

    def tags(path) -> str:
        return subprocess.run([ffmpeg_exe(), "-hide_banner", "-i", str(path)], capture_output=True,
                              text=True).stderr

    assert "48.8584" in tags(clip) and "Jane" in tags(clip)
    out = tmp_path / "out.mov"
    _copy_through(clip, out)
    t = tags(out)
    assert "48.8584" not in t and "Jane" not in t and "location" not in t, t
    kept = tmp_path / "kept.mov"
    with open_source(clip) as src, open_sink(kept, src.info, audio_from=clip, metadata_from=clip,
                                            timeline=src.timeline) as sink:
        for f in src:
            sink.write(f)
    assert "48.8584" in tags(kept)
