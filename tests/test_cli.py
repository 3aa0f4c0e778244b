"""The `faceanon` command end to end on small real clips: outputs, and one clear line (never a
traceback) plus a non-zero exit for every bad input."""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import cv2
import numpy as np
import pytest
from skimage import data as skdata

from faceanon import media
from faceanon.types import StreamInfo

FACEANON = [sys.executable, "-m", "faceanon.cli"]
ROOT = Path(__file__).resolve().parent.parent


def face_frames(n: int, w: int = 320, h: int = 240) -> list[np.ndarray]:
    """A real face (skimage astronaut, public domain) panning over a textured background."""
    astro = cv2.resize(skdata.astronaut(), (200, 200), interpolation=cv2.INTER_AREA)
    bg = cv2.resize(skdata.coffee(), (w + 64, h), interpolation=cv2.INTER_AREA)
    frames = []
    for i in range(n):
        f = bg[:, i * 2 : i * 2 + w].copy()
        x = 40 + i * 3
        f[20:220, x : x + 200] = astro[:, : w - x]
        frames.append(np.ascontiguousarray(f))
    return frames


def face_box(i: int) -> tuple[slice, slice]:
    """Rows, columns of the astronaut's face (eyes to chin) in frame ``i`` of :func:`face_frames`."""
    x = 40 + i * 3
    return slice(50, 85), slice(x + 74, x + 102)


def write_clip(path: Path, frames, fps="25/1", audio=False) -> Path:
    h, w = frames[0].shape[:2]
    info = StreamInfo(width=w, height=h, fps=25.0, fps_fraction=fps)
    if audio:
        # Make a clip with a tone track, then write frames into a copy that keeps its audio.
        tone = path.with_name("tone.m4a")
        subprocess.run([media.ffmpeg_exe(), "-v", "error", "-y", "-f", "lavfi", "-i", "sine=frequency=440:duration=2",
                        "-c:a", "aac", str(tone)], check=True)
        with media.open_sink(path, info, audio_from=tone) as sink:
            for f in frames:
                sink.write(f)
        tone.unlink()
    else:
        with media.open_sink(path, info) as sink:
            for f in frames:
                sink.write(f)
    return path


@pytest.fixture(scope="module")
def clip(tmp_path_factory) -> Path:
    return write_clip(tmp_path_factory.mktemp("clip") / "walk.mp4", face_frames(12), audio=True)


def run_cli(*args, env=None, input=None, timeout=240):
    e = dict(os.environ)
    e.update(env or {})
    return subprocess.run([*FACEANON, *map(str, args)], capture_output=True, env=e, input=input, timeout=timeout)


def one_error_line(proc) -> str:
    err = proc.stderr.decode()
    assert proc.returncode != 0, err
    assert "Traceback" not in err, err
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert len(lines) == 1, err
    assert lines[0].startswith("faceanon: error: "), err
    return lines[0]


def test_video_round_trip_keeps_frames_fps_audio_and_anonymizes(clip, tmp_path):
    out = tmp_path / "out.mp4"
    proc = run_cli(clip, "-o", out, "--mode", "blur")
    assert proc.returncode == 0, proc.stderr.decode()
    pin, pout = media.probe(clip), media.probe(out)
    assert pout.n_frames == pin.n_frames == 12
    assert pout.fps == pin.fps == 25
    assert abs(pout.duration - pin.duration) < 0.05
    assert pout.header.audio_codecs
    with media.open_source(out) as src:
        frames = list(src)
    original = face_frames(12)
    # The face (eyes/nose area of the astronaut) changed a lot; the far corner did not.
    face_diff = np.abs(frames[5][face_box(5)].astype(int) - original[5][face_box(5)].astype(int)).mean()
    corner_diff = np.abs(frames[5][:15, -40:].astype(int) - original[5][:15, -40:].astype(int)).mean()
    assert face_diff > 20 and corner_diff < 6
    assert not list(tmp_path.glob(".*partial*")), "temporary file left behind"


def test_detect_every_keeps_every_frame_anonymized(tmp_path):
    """--detect-every 3, still camera: the frames between detected ones have the face blurred too."""
    astro = cv2.resize(skdata.astronaut(), (100, 100), interpolation=cv2.INTER_AREA)
    bg = cv2.resize(skdata.coffee(), (640, 360), interpolation=cv2.INTER_AREA)
    frames = []
    for i in range(12):  # the face moves 4 px per frame, the camera stands still
        f = bg.copy()
        f[100:200, 60 + 4 * i : 160 + 4 * i] = astro
        frames.append(f)
    out = tmp_path / "every3.mp4"
    proc = run_cli(write_clip(tmp_path / "still.mp4", frames), "-o", out, "--mode", "blur", "--detect-every", "3", "-q")
    assert proc.returncode == 0, proc.stderr.decode()
    with media.open_source(out) as src:
        got = list(src)
    assert len(got) == 12
    for i, (a, b) in enumerate(zip(got, frames, strict=True)):
        face = (slice(115, 132), slice(97 + 4 * i, 111 + 4 * i))  # eyes to chin
        diff = np.abs(a[face].astype(int) - b[face].astype(int)).mean()
        assert diff > 12, f"frame {i}: face not anonymized ({diff:.1f})"


def test_no_audio_flag_drops_audio(clip, tmp_path):
    out = tmp_path / "mute.mp4"
    assert run_cli(clip, "-o", out, "--no-audio", "-q").returncode == 0
    assert not media.probe(out).header.audio_codecs


def test_default_output_beside_input(clip, tmp_path):
    src = tmp_path / "c.mp4"
    shutil.copy(clip, src)
    assert run_cli(src, "-q").returncode == 0
    assert (tmp_path / "c_anonymized.mp4").exists()


def test_image_and_folder_tree_mirrored(tmp_path):
    tree = tmp_path / "in"
    (tree / "sub").mkdir(parents=True)
    frame = face_frames(1)[0]
    cv2.imwrite(str(tree / "a.png"), frame[..., ::-1])
    cv2.imwrite(str(tree / "sub" / "b.jpg"), frame[..., ::-1])
    out = tmp_path / "out"
    proc = run_cli(tree, "-o", out, "-q")
    assert proc.returncode == 0, proc.stderr.decode()
    assert (out / "a.png").exists() and (out / "sub" / "b.jpg").exists()
    anon = cv2.imread(str(out / "a.png"))[..., ::-1]
    assert np.abs(anon[face_box(0)].astype(int) - frame[face_box(0)].astype(int)).mean() > 20


def test_stdin_y4m_to_stdout_y4m(clip):
    y4m = subprocess.run([media.ffmpeg_exe(), "-v", "error", "-i", str(clip), "-f", "yuv4mpegpipe", "-"],
                         capture_output=True, check=True).stdout
    proc = run_cli("-", "-o", "-", "-q", input=y4m)
    assert proc.returncode == 0, proc.stderr.decode()
    assert proc.stdout.startswith(b"YUV4MPEG2")
    assert proc.stdout.count(b"FRAME") == 12


def test_missing_input(tmp_path):
    line = one_error_line(run_cli(tmp_path / "nope.mp4"))
    assert "nope.mp4" in line


def test_corrupt_and_empty_inputs(tmp_path):
    bad = tmp_path / "bad.mp4"
    bad.write_bytes(os.urandom(4000))
    empty = tmp_path / "empty.mp4"
    empty.write_bytes(b"")
    for f in (bad, empty):
        proc = run_cli(f, "-o", tmp_path / "o.mp4")
        assert f.name in one_error_line(proc)
        assert proc.returncode == 2
    assert not (tmp_path / "o.mp4").exists()


def test_output_same_as_input_refused(clip, tmp_path):
    src = tmp_path / "same.mp4"
    shutil.copy(clip, src)
    before = src.read_bytes()
    proc = run_cli(src, "-o", src, "--overwrite")
    assert "input" in one_error_line(proc)
    assert src.read_bytes() == before


def test_unwritable_output(clip, tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("x")
    one_error_line(run_cli(clip, "-o", blocker / "out.mp4"))
    one_error_line(run_cli(clip, "-o", tmp_path / "missing_dir" / "out.mp4"))


def test_existing_output_needs_overwrite(clip, tmp_path):
    out = tmp_path / "exists.mp4"
    out.write_bytes(b"keep")
    assert "--overwrite" in one_error_line(run_cli(clip, "-o", out))
    assert out.read_bytes() == b"keep"


def test_unreadable_camera():
    one_error_line(run_cli("/dev/video9", "-o", "-"))


def test_raw_stdin_needs_size(tmp_path):
    assert "--size" in one_error_line(run_cli("-", "-o", "-", "--input-format", "raw", input=b"\0" * 300))


def test_synth_without_generator_weights(clip, tmp_path):
    wdir = tmp_path / "w"
    wdir.mkdir()
    shutil.copy(ROOT / "weights" / "centerface.onnx", wdir)
    manifest = json.loads((ROOT / "weights" / "manifest.json").read_text())
    manifest["files"] = {"centerface.onnx": manifest["files"]["centerface.onnx"]}
    (wdir / "manifest.json").write_text(json.dumps(manifest))
    proc = run_cli(clip, "-o", tmp_path / "s.mp4", "--mode", "synth", env={"FACEANON_WEIGHTS": str(wdir)})
    line = one_error_line(proc)
    assert "no generator weights" in line


def test_weights_sha256_mismatch(clip, tmp_path):
    wdir = tmp_path / "w"
    shutil.copytree(ROOT / "weights", wdir)
    data = bytearray((wdir / "centerface.onnx").read_bytes())
    data[5000] ^= 0xFF
    (wdir / "centerface.onnx").write_bytes(bytes(data))
    proc = run_cli(clip, "-o", tmp_path / "w.mp4", "--mode", "blur", env={"FACEANON_WEIGHTS": str(wdir)})
    assert "sha256" in one_error_line(proc)
    assert proc.returncode == 4
    assert not (tmp_path / "w.mp4").exists()


def test_bad_option_values(clip, tmp_path):
    one_error_line(run_cli(clip, "-o", tmp_path / "x.mp4", "--threshold", "1.5"))
    one_error_line(run_cli(clip, "-o", tmp_path / "x.mp4", "--mask-scale", "0.5"))
    assert "--synth-every" in one_error_line(run_cli(clip, "-o", tmp_path / "x.mp4", "--synth-every", "0"))
    assert "--detect-every" in one_error_line(run_cli(clip, "-o", tmp_path / "x.mp4", "--detect-every", "0"))
    line = one_error_line(run_cli(clip, "-o", tmp_path / "x.mp4", "--mode", "synth", "--detect-every", "3"))
    assert "--detect-every" in line and "synth" in line
    assert not (tmp_path / "x.mp4").exists()


def test_ctrl_c_leaves_no_output(tmp_path):
    long_clip = write_clip(tmp_path / "long.mp4", face_frames(30) * 6)
    out = tmp_path / "interrupted.mp4"
    proc = subprocess.Popen([*FACEANON, str(long_clip), "-o", str(out), "--mode", "blur"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    deadline = time.time() + 120
    # Wait until frames are flowing (the temporary output exists), then interrupt.
    while time.time() < deadline and not list(tmp_path.glob(".*partial*")):
        time.sleep(0.2)
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130, err.decode()
    assert "Traceback" not in err.decode()
    assert not out.exists()
    assert not list(tmp_path.glob(".*partial*"))


def test_min_synth_size_below_the_floor_is_one_line(clip, tmp_path):
    line = one_error_line(run_cli(clip, "-o", tmp_path / "m.mp4", "--min-synth-size", "4"))
    assert "--min-synth-size" in line and not (tmp_path / "m.mp4").exists()


def test_own_parts_warn_and_donor_parts_do_not(clip, tmp_path):
    own = run_cli(clip, "-o", tmp_path / "own.mp4", "--parts", "own", "-q")
    assert own.returncode == 0 and "warning: synthesizing from G's own part maps" in own.stderr.decode()
    donor = run_cli(clip, "-o", tmp_path / "donor.mp4", "-q")  # the default: donor parts
    assert donor.returncode == 0 and "warning" not in donor.stderr.decode()
    assert (tmp_path / "own.mp4").stat().st_size > 0 and (tmp_path / "donor.mp4").stat().st_size > 0


def _descendants(pid: int) -> list[int]:
    """Every process whose parent chain reaches ``pid`` (Linux /proc), ffmpeg children included."""
    parent = {}
    for d in Path("/proc").iterdir():
        if d.name.isdigit():
            try:
                fields = (d / "stat").read_text().rsplit(")", 1)[1].split()
                parent[int(d.name)] = int(fields[1])
            except (OSError, IndexError, ValueError):
                pass
    found, frontier = [], [pid]
    while frontier:
        p = frontier.pop()
        kids = [c for c, pp in parent.items() if pp == p]
        found += kids
        frontier += kids
    return found


def _alive(pid: int) -> bool:
    try:
        return "zombie" not in Path(f"/proc/{pid}/status").read_text().lower()
    except OSError:
        return False


@pytest.mark.skipif(sys.platform != "linux", reason="reads /proc")
@pytest.mark.parametrize("how", ["SIGTERM", "SIGHUP", "timeout"])
def test_stop_signals_act_like_ctrl_c(tmp_path, how):
    """A real CLI run stopped mid-clip by SIGTERM, SIGHUP or `timeout`: no output, no hidden
    partial, no ffmpeg left running, one line, exit 128 + the signal."""
    long_clip = write_clip(tmp_path / "long.mp4", face_frames(30) * 6)
    out = tmp_path / "stopped.mp4"
    cmd = [*FACEANON, str(long_clip), "-o", str(out), "--mode", "blur"]
    if how == "timeout":
        if shutil.which("timeout") is None:
            pytest.skip("no timeout(1)")
        cmd = ["timeout", "-s", "TERM", "600", *cmd]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    deadline = time.time() + 120
    while time.time() < deadline and not list(tmp_path.glob(".*partial*")):
        time.sleep(0.2)
    time.sleep(0.5)
    children = _descendants(proc.pid)
    assert any("ffmpeg" in Path(f"/proc/{c}/cmdline").read_bytes().decode(errors="replace")
               for c in children if _alive(c)), "expected ffmpeg children mid-run"
    if how == "timeout":
        # what timeout(1) does when its time is up: SIGTERM to the command it runs
        python = [c for c in children if b"faceanon" in Path(f"/proc/{c}/cmdline").read_bytes()][0]
        os.kill(python, signal.SIGTERM)
        expected = 128 + signal.SIGTERM
    else:
        sig = getattr(signal, how)
        proc.send_signal(sig)
        expected = 128 + sig
    _, err = proc.communicate(timeout=60)
    err = err.decode()
    assert proc.returncode == expected, err
    assert "Traceback" not in err
    assert [ln for ln in err.splitlines() if ln.startswith("faceanon:")] == [
        f"faceanon: stopped by {'SIGTERM' if how == 'timeout' else how}"], err
    assert not out.exists() and not list(tmp_path.glob(".*partial*"))
    time.sleep(0.2)
    assert not [c for c in children if _alive(c)], "a child process survived"


def test_damaged_input_warns_once_and_strict_refuses(tmp_path):
    clean = write_clip(tmp_path / "clean.mp4", face_frames(30) * 2)
    data = bytearray(clean.read_bytes())
    at = data.find(b"mdat") + len(data) // 3
    data[at:at + 3000] = b"\xff" * 3000
    damaged = tmp_path / "damaged.mp4"
    damaged.write_bytes(bytes(data))
    out = tmp_path / "out.mp4"
    proc = run_cli(damaged, "-o", out, "--mode", "blur", "-q")
    err = proc.stderr.decode()
    assert proc.returncode == 0, err
    warnings = [ln for ln in err.splitlines() if ln.startswith("faceanon: warning:")]
    assert len(warnings) == 1 and "frames damaged" in warnings[0], err
    assert media.probe(out).n_frames == 60
    line = one_error_line(run_cli(damaged, "-o", tmp_path / "strict.mp4", "--mode", "blur", "--strict"))
    assert "--strict" in line and not (tmp_path / "strict.mp4").exists()


def test_bad_input_fails_before_torch_is_imported(tmp_path):
    bad = tmp_path / "text.mp4"
    bad.write_text("not a video\n")
    code = ("import atexit, sys\n"
            "atexit.register(lambda: sys.stderr.write('torch loaded: %s\\n' % ('torch' in sys.modules)))\n"
            "from faceanon.cli import main\n"
            f"main([{str(bad)!r}, '-o', {str(tmp_path / 'o.mp4')!r}], prog_name='faceanon')\n")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, timeout=120)
    err = proc.stderr.decode()
    assert proc.returncode == 2 and "not a video" in err, err
    assert "torch loaded: False" in err, err


def test_metadata_stripped_by_cli_unless_keep_metadata(tmp_path):
    clip = tmp_path / "gps.mp4"
    subprocess.run([media.ffmpeg_exe(), "-v", "error", "-y", "-f", "lavfi", "-i", "testsrc2=size=64x48:rate=10:d=0.5",
                    "-c:v", "libx264", "-metadata", "location=+48.8584+002.2945/", str(clip)], check=True)

    def tags(p):
        return subprocess.run([media.ffmpeg_exe(), "-hide_banner", "-i", str(p)], capture_output=True,
                              text=True).stderr

    assert "48.8584" in tags(clip)
    assert run_cli(clip, "-o", tmp_path / "a.mp4", "--mode", "blur", "-q").returncode == 0
    assert "48.8584" not in tags(tmp_path / "a.mp4")
    assert run_cli(clip, "-o", tmp_path / "b.mp4", "--mode", "blur", "-q", "--keep-metadata").returncode == 0
    assert "48.8584" in tags(tmp_path / "b.mp4")


def test_min_synth_size_help_says_48():
    assert "default 48 with donor" in " ".join(run_cli("--help").stdout.decode().split()) or \
        "default 48 with donor" in " ".join(run_cli("anonymize", "--help").stdout.decode().split())


def test_every_video_stream_is_anonymized(tmp_path):
    """Drones record wide + zoom (or thermal) as separate video streams: each is anonymized, none
    is dropped."""
    wide = write_clip(tmp_path / "wide.mp4", face_frames(8))
    zoom_frames = [cv2.resize(f, (240, 180), interpolation=cv2.INTER_AREA) for f in face_frames(8)]
    zoom = write_clip(tmp_path / "zoom.mp4", zoom_frames)
    both = tmp_path / "both.mp4"
    subprocess.run([media.ffmpeg_exe(), "-v", "error", "-y", "-i", str(wide), "-i", str(zoom), "-map", "0:v",
                    "-map", "1:v", "-c", "copy", str(both)], check=True)
    out = tmp_path / "out" / "both_anon.mp4"
    out.parent.mkdir()
    proc = run_cli(both, "-o", out, "--mode", "blur", "-q")
    assert proc.returncode == 0, proc.stderr.decode()
    assert sorted(p.name for p in out.parent.iterdir()) == ["both_anon.mp4"]  # no hidden leftovers
    for k, originals, scale in ((0, face_frames(8), 1.0), (1, zoom_frames, 0.75)):
        with media.open_source(out, stream=k) as src:
            assert src.info.extra["video_streams"] == 2
            frames = list(src)
        assert len(frames) == 8
        rows, cols = face_box(5)
        box = (slice(int(rows.start * scale), int(rows.stop * scale)), slice(int(cols.start * scale),
                                                                             int(cols.stop * scale)))
        diff = np.abs(frames[5][box].astype(int) - originals[5][box].astype(int)).mean()
        assert diff > 15, (k, diff)
