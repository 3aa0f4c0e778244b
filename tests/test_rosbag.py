"""ROS bags (ROS 1 .bag, ROS 2 sqlite3 and mcap): image topics anonymized, each with its own
tracker; every other message copied byte for byte with its timestamp and connection."""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np
import pytest
from test_cli import face_box, face_frames, one_error_line, run_cli

pytest.importorskip("rosbags")

from rosbags.highlevel import AnyReader  # noqa: E402
from rosbags.typesys import Stores, get_typestore  # noqa: E402

from faceanon.media import rosbag  # noqa: E402

N = 6
IMAGE, COMPRESSED, IMU, DEPTH = "/cam/image_raw", "/cam/image/compressed", "/imu", "/cam/depth"


def _msgs(ts, ros1: bool, depth: bool):
    Time = ts.types["builtin_interfaces/msg/Time"]
    Header = ts.types["std_msgs/msg/Header"]
    Image = ts.types["sensor_msgs/msg/Image"]
    Compressed = ts.types["sensor_msgs/msg/CompressedImage"]
    Imu = ts.types["sensor_msgs/msg/Imu"]
    Quat = ts.types["geometry_msgs/msg/Quaternion"]
    Vec = ts.types["geometry_msgs/msg/Vector3"]

    def header(i, frame_id="cam"):
        stamp = Time(sec=100 + i // 10, nanosec=(i % 10) * 100_000_000)
        return Header(seq=i, stamp=stamp, frame_id=frame_id) if ros1 else Header(stamp=stamp, frame_id=frame_id)

    cov = np.arange(9, dtype=np.float64)
    out = []
    for i, f in enumerate(face_frames(N)):
        t = 100_000_000_000 + i * 100_000_000
        for k in range(3):  # IMU at 3x the camera rate
            out.append((IMU, "sensor_msgs/msg/Imu", t + k * 33_000_000, Imu(
                header=header(3 * i + k, "imu"), orientation=Quat(x=0.0, y=0.0, z=float(i), w=1.0),
                orientation_covariance=cov, angular_velocity=Vec(x=0.1 * k, y=0.2, z=0.3),
                angular_velocity_covariance=cov, linear_acceleration=Vec(x=0.0, y=9.81, z=float(k)),
                linear_acceleration_covariance=cov)))
        h, w = f.shape[:2]
        out.append((IMAGE, "sensor_msgs/msg/Image", t + 1, Image(
            header=header(i), height=h, width=w, encoding="rgb8", is_bigendian=0, step=w * 3,
            data=f.reshape(-1))))
        ok, jpg = cv2.imencode(".jpg", f[..., ::-1], [cv2.IMWRITE_JPEG_QUALITY, 95])
        out.append((COMPRESSED, "sensor_msgs/msg/CompressedImage", t + 2, Compressed(
            header=header(i), format="jpeg", data=np.asarray(jpg, np.uint8).reshape(-1))))
        if depth:
            d = np.full((h, w), 1000 + i, np.uint16)
            out.append((DEPTH, "sensor_msgs/msg/Image", t + 3, Image(
                header=header(i), height=h, width=w, encoding="16UC1", is_bigendian=0, step=w * 2,
                data=d.view(np.uint8).reshape(-1))))
    return out


def make_bag(path: Path, fmt: str, depth: bool = False) -> Path:
    """A small bag in ``fmt`` (ros1 | sqlite3 | mcap): a real-face camera (raw rgb8 and jpeg) plus IMU."""
    ros1 = fmt == "ros1"
    ts = get_typestore(Stores.ROS1_NOETIC if ros1 else Stores.ROS2_HUMBLE)
    if ros1:
        from rosbags.rosbag1 import Writer

        writer = Writer(path)
    else:
        from rosbags.rosbag2 import StoragePlugin, Writer

        plugin = StoragePlugin.MCAP if fmt == "mcap" else StoragePlugin.SQLITE3
        writer = Writer(path, version=9, storage_plugin=plugin)
    conns = {}
    with writer:
        for topic, msgtype, t, msg in _msgs(ts, ros1, depth):
            if topic not in conns:
                conns[topic] = writer.add_connection(topic, msgtype, typestore=ts)
            data = ts.serialize_ros1(msg, msgtype) if ros1 else ts.serialize_cdr(msg, msgtype)
            writer.write(conns[topic], t, data)
    return path


def read_bag(path: Path):
    """[(topic, msgtype, timestamp, raw bytes)] and a deserializer."""
    ts = get_typestore(Stores.ROS2_HUMBLE)
    with AnyReader([path], default_typestore=ts) as reader:
        msgs = [(c.topic, c.msgtype, t, bytes(raw), reader.deserialize(raw, c.msgtype))
                for c, t, raw in reader.messages()]
        conns = sorted((c.topic, c.msgtype, c.digest) for c in reader.connections)
    return msgs, conns


def _names(fmt: str, tmp_path: Path) -> tuple[Path, Path]:
    if fmt == "ros1":
        return tmp_path / "flight.bag", tmp_path / "flight_anonymized.bag"
    return tmp_path / "flight", tmp_path / "flight_anonymized"


@pytest.mark.parametrize("fmt", ["ros1", "sqlite3", "mcap"])
def test_bag_images_anonymized_everything_else_byte_identical(tmp_path, fmt):
    src, out = _names(fmt, tmp_path)
    make_bag(src, fmt)
    proc = run_cli(src, "-o", out, "--mode", "blur")
    err = proc.stderr.decode()
    assert proc.returncode == 0, err
    assert "Traceback" not in err
    before, conns_in = read_bag(src)
    after, conns_out = read_bag(out)
    assert conns_in == conns_out  # same topics, types and definitions (hashes)
    assert [(m[0], m[2]) for m in before] == [(m[0], m[2]) for m in after]  # same messages, same timestamps
    for b, a in zip(before, after):
        if b[0] == IMU:
            assert a[3] == b[3], "a non-image message was changed"
            continue
        assert a[4].header.stamp == b[4].header.stamp and a[4].header.frame_id == b[4].header.frame_id
    originals = face_frames(N)
    raws = [m[4] for m in after if m[0] == IMAGE]
    jpgs = [m[4] for m in after if m[0] == COMPRESSED]
    assert len(raws) == len(jpgs) == N
    for i, (raw, jpg) in enumerate(zip(raws, jpgs)):
        assert raw.encoding == "rgb8" and jpg.format == "jpeg"
        img = np.asarray(raw.data, np.uint8).reshape(raw.height, raw.width, 3)
        dec = cv2.imdecode(np.asarray(jpg.data, np.uint8), cv2.IMREAD_COLOR)[..., ::-1]
        for frame in (img, dec):
            face = np.abs(frame[face_box(i)].astype(int) - originals[i][face_box(i)].astype(int)).mean()
            assert face > 20, f"face {i} not anonymized ({face:.1f})"
        # Raw images: every pixel outside the anonymized regions is byte-identical.
        assert np.array_equal(img[:, -30:], originals[i][:, -30:])
    assert not list(tmp_path.glob(".*partial*")), "partial output left behind"
    assert "Traceback" not in err


def test_bag_topics_select_and_unsupported_encoding_fails_closed(tmp_path):
    src = make_bag(tmp_path / "d.bag", "ros1", depth=True)
    out = tmp_path / "d_anon.bag"
    # A 16UC1 depth topic cannot be anonymized: refused, nothing written.
    line = one_error_line(run_cli(src, "-o", out, "--mode", "blur"))
    assert DEPTH in line and "16UC1" in line and "--topics" in line
    assert not out.exists() and not list(tmp_path.glob(".*partial*"))
    proc = run_cli(src, "-o", out, "--mode", "blur", "--topics", f"{IMAGE},{COMPRESSED}")
    err = proc.stderr.decode()
    assert proc.returncode == 0, err
    assert "left out" in err and DEPTH in err
    after, _ = read_bag(out)
    topics = {m[0] for m in after}
    assert topics == {IMAGE, COMPRESSED, IMU}  # the depth topic (not chosen) is left out, not copied
    assert sum(m[0] == IMU for m in after) == 3 * N
    one_error_line(run_cli(src, "-o", tmp_path / "x.bag", "--topics", "/nope"))
    # An existing output is refused without --overwrite; a ROS 1 bag is not written as a folder.
    assert "--overwrite" in one_error_line(run_cli(src, "-o", out, "--topics", IMAGE))


@dataclass
class _Res:
    frame: np.ndarray
    regions: np.ndarray
    held: int = 0
    fallbacks: int = 0


class _Painter:
    """Stand-in anonymizer: paints a fixed square, so exactly which pixels change is known."""

    def __init__(self):
        self.resets = 0

    def reset(self):
        self.resets += 1

    def process(self, frame):
        out = frame.copy()
        out[10:20, 30:40] = (255, 0, 128)
        return _Res(out, np.zeros((1, 4), np.float32))


@pytest.mark.parametrize("encoding", ["bgr8", "rgba8", "mono8", "mono16", "bgr16", "bayer_rggb8", "bayer_grbg8"])
def test_raw_encodings_write_back_only_changed_pixels(encoding):
    ts = get_typestore(Stores.ROS2_HUMBLE)
    Image = ts.types["sensor_msgs/msg/Image"]
    Header = ts.types["std_msgs/msg/Header"]
    Time = ts.types["builtin_interfaces/msg/Time"]
    ch, kind, _ = rosbag.ENCODINGS[encoding]
    rng = np.random.default_rng(0)
    h, w = 48, 64
    native = rng.integers(0, 250 if kind == "u1" else 65000, (h, w, ch) if ch > 1 else (h, w)).astype(kind)
    msg = Image(header=Header(stamp=Time(sec=1, nanosec=2), frame_id="c"), height=h, width=w, encoding=encoding,
                is_bigendian=0, step=w * ch * native.itemsize, data=native.view(np.uint8).reshape(-1))
    dec = rosbag.decode_raw(msg)
    assert dec.frame.shape == (h, w, 3) and dec.frame.dtype == np.uint8
    new = rosbag.encode_raw(msg, dec, _Painter().process(dec.frame).frame)
    back = np.asarray(new.data, np.uint8).view(native.dtype).reshape(native.shape)
    changed = np.zeros((h, w), bool)
    changed[10:20, 30:40] = True
    diff = back != native
    diff = diff.any(axis=2) if diff.ndim == 3 else diff
    assert not diff[~changed].any(), "a pixel outside the anonymized region changed"
    assert diff[changed].mean() > 0.5
    if encoding in ("bgr8", "rgba8"):
        redone = rosbag.decode_raw(new).frame
        assert (redone[10:20, 30:40] == (255, 0, 128)).all()  # channel order right


def test_each_topic_gets_its_own_tracker():
    from faceanon.cli.bag import topic_anonymizers
    from faceanon.pipeline import Anonymizer
    from faceanon.tracking import Tracker

    class Det:
        def detect(self, frame):  # pragma: no cover - not called
            raise AssertionError

    base = Anonymizer(Det(), tracker=Tracker())
    make = topic_anonymizers(base)
    a, b = make("/a"), make("/b")
    assert a.tracker is not b.tracker and a.tracker is not base.tracker
    assert a.detector is b.detector is base.detector


def test_bag_detection_and_default_names(tmp_path):
    src = make_bag(tmp_path / "f", "sqlite3")
    assert rosbag.is_bag(src) and rosbag.is_bag(tmp_path / "x.bag") and not rosbag.is_bag(tmp_path)
    assert rosbag.default_output(tmp_path / "x.bag").name == "x_anonymized.bag"
    assert rosbag.default_output(src).name == "f_anonymized"
    assert rosbag.image_topics(src) == {IMAGE: "sensor_msgs/msg/Image",
                                        COMPRESSED: "sensor_msgs/msg/CompressedImage"}
    with rosbag.BagSource(src, IMAGE, realtime=False) as s:
        frames = list(s)
        assert s.info.width == 320 and abs(s.info.fps - 10) < 0.01
    assert len(frames) == N and np.array_equal(frames[2], face_frames(N)[2])


def test_bag_source_plays_at_recorded_rate(tmp_path):
    src = make_bag(tmp_path / "r.bag", "ros1")
    with rosbag.BagSource(src, COMPRESSED) as s:
        t = time.monotonic()
        n = sum(1 for _ in s)
        took = time.monotonic() - t
    assert n == N and took >= (N - 1) * 0.1 - 0.02  # the camera was recorded at 10 Hz


def test_live_replays_a_bag_anonymized(tmp_path):
    src = make_bag(tmp_path / "live.bag", "ros1")
    rec = tmp_path / "rec.mp4"
    proc = run_cli("live", src, "--topic", IMAGE, "--serve", "127.0.0.1:0", "--mode", "blur", "--device", "cpu",
                   "--exit-at-end", "--record", rec)
    assert proc.returncode == 0, proc.stderr.decode()
    from faceanon import media

    with media.open_source(rec) as s:
        frames = list(s)
    originals = face_frames(N)
    assert frames
    last = frames[-1].astype(int)
    # Whatever frame the recording ends on, its face is anonymized relative to every original.
    assert min(np.abs(last[face_box(i)] - originals[i][face_box(i)].astype(int)).mean() for i in range(N)) > 15
    one_error_line(run_cli("live", src, "--topic", "/nope", "--serve", "127.0.0.1:0", "--mode", "blur"))


def test_eval_compares_two_bags_per_image_topic(tmp_path):
    import json

    src, out = _names("sqlite3", tmp_path)
    make_bag(src, "sqlite3")
    assert run_cli(src, "-o", out, "--mode", "blur", "-q").returncode == 0
    report = tmp_path / "report"
    proc = run_cli("eval", src, out, "-r", report, "--no-vo", "-q")
    assert proc.returncode == 0, proc.stderr.decode()
    rep = json.loads((report / "report.json").read_text())
    items = {it["name"]: it for it in rep["items"]}
    assert set(items) == {"cam_image_raw.mkv", "cam_image_compressed.mkv"}  # one item per image topic
    raw = items["cam_image_raw.mkv"]
    assert raw["frames"] == N and raw["faces"] >= N - 1
    assert raw["background"]["verdict"] == "identical"  # raw images: only the faces changed
    assert raw["orb"]["outside"]["matched_fraction"] > 0.95 > raw["orb"]["inside"]["matched_fraction"]
    one_error_line(run_cli("eval", src, tmp_path / "missing.bag", "-r", report))


def test_folder_run_picks_up_bags_beside_videos_and_resumes(tmp_path):
    root = tmp_path / "flights"
    make_bag((root / "day1").mkdir(parents=True) or root / "day1" / "a.bag", "ros1")
    make_bag(root / "day2" / "b", "mcap")  # a ROS 2 bag folder: one input, its .mcap not listed alone
    from faceanon.media import list_media

    listed = [p.relative_to(root).as_posix() for p in list_media(root, bags=True)]
    assert listed == ["day1/a.bag", "day2/b"]
    assert list_media(root) == []  # images and videos only, unless asked
    out = tmp_path / "out"
    proc = run_cli(root, "-o", out, "--mode", "blur", "--jobs", "1")
    assert proc.returncode == 0, proc.stderr.decode()
    for src, dst in ((root / "day1" / "a.bag", out / "day1" / "a.bag"), (root / "day2" / "b", out / "day2" / "b")):
        before, conns_in = read_bag(src)
        after, conns_out = read_bag(dst)
        assert conns_in == conns_out and len(before) == len(after)
        raws = [m[4] for m in after if m[0] == IMAGE]
        img = np.asarray(raws[0].data, np.uint8).reshape(raws[0].height, raws[0].width, 3)
        assert np.abs(img[face_box(0)].astype(int) - face_frames(1)[0][face_box(0)].astype(int)).mean() > 20
    again = run_cli(root, "-o", out, "--mode", "blur", "--jobs", "1")
    assert again.returncode == 0 and "2 of 2 outputs are already complete, skipped" in again.stderr.decode()
