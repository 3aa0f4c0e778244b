"""Algorithm 2 orchestration with stand-in detectors/synthesizers (the real ones are tested in
their own files): fail-closed behaviour, background preservation, tracker hold, ordering."""

import subprocess
import sys

import numpy as np
import pytest

from faceanon.config import CompositeConfig, RefineConfig, TrackingConfig
from faceanon.errors import ConfigError
from faceanon.pipeline import Anonymizer, load_anonymizer
from faceanon.tracking import Tracker
from faceanon.types import Detections

NO_REFINE = RefineConfig(max_rounds=0)


class FixedDetector:
    """Returns the given boxes for the first ``frames`` calls, then nothing."""

    def __init__(self, boxes, frames=10**9):
        self.boxes = np.array(boxes, np.float32).reshape(-1, 4)
        self.frames = frames
        self.calls = 0

    def detect(self, frame):
        self.calls += 1
        if self.calls > self.frames:
            return Detections.empty()
        return Detections(self.boxes, np.full(len(self.boxes), 0.9, np.float32))


class FlatSynth:
    """G^s∘G stand-in: a flat new 'face' and a part map that marks a centred disc as skin."""

    context = False  # the paper's G^s: a whole new crop
    seed = 0

    def __init__(self, size=32, fail=False):
        self.input_size = size
        self.fail = fail
        self.calls = 0

    def forget(self, keys=None):
        pass

    def __call__(self, crops, keys=None, boxes=None):
        self.calls += 1
        if self.fail:
            raise RuntimeError("synthesis exploded")
        n, s = len(crops), self.input_size
        yy, xx = np.mgrid[:s, :s]
        disc = ((yy - s / 2) ** 2 + (xx - s / 2) ** 2 <= (s / 3) ** 2).astype(np.uint8)
        return (np.full((n, s, s, 3), (10, 200, 30), np.uint8), np.repeat(disc[None], n, 0),
                np.ones((n, s, s), np.float32))


def textured(h=240, w=320, seed=1):
    return np.random.default_rng(seed).integers(0, 256, (h, w, 3), dtype=np.uint8)


def changed_mask(a, b):
    return (a != b).any(-1)


def anonymizer(mode, det, synth=None, **kw):
    return Anonymizer(det, composite=CompositeConfig(mode=mode, **kw), refine=NO_REFINE, synthesizer=synth)


@pytest.mark.parametrize("mode", ["blur", "mosaic", "solid"])
def test_classic_modes_change_face_and_nothing_far_away(mode):
    frame = textured()
    box = [100, 60, 160, 140]
    res = anonymizer(mode, FixedDetector([box])).process(frame)
    diff = changed_mask(frame, res.frame)
    assert diff[60:140, 100:160].mean() > 0.95
    (x1, y1, x2, y2), alpha = res.masks[0]
    outside = np.ones_like(diff)
    outside[max(0, y1) : y2, max(0, x1) : x2] = False
    assert not diff[outside].any()
    assert res.frame is not frame and not np.shares_memory(res.frame, frame)


def test_input_frame_never_modified():
    frame = textured()
    copy = frame.copy()
    anonymizer("blur", FixedDetector([[10, 10, 60, 60]]))(frame)
    assert np.array_equal(frame, copy)


def test_synth_keeps_background_outside_part_map_and_replaces_face_oval():
    frame = textured()
    box = [100, 60, 180, 140]
    synth = FlatSynth()
    res = anonymizer("synth", FixedDetector([box]), synth, color_match=False, feather=0.0).process(frame)
    assert synth.calls == 1 and res.fallbacks == 0
    # The face oval is the synthesized colour.
    assert (res.frame[100, 140] == (10, 200, 30)).all()
    # A corner of the region that G calls background and that lies outside the face oval is kept.
    (x1, y1, x2, y2), alpha = res.masks[0]
    assert alpha[1, 1] == 0
    assert (res.frame[y1 + 1, x1 + 1] == frame[y1 + 1, x1 + 1]).all()


def test_synthesis_error_fails_closed_to_blur():
    frame = textured()
    box = [100, 60, 160, 140]
    res = anonymizer("synth", FixedDetector([box]), FlatSynth(fail=True)).process(frame)
    assert res.fallbacks == 1
    assert changed_mask(frame, res.frame)[60:140, 100:160].mean() > 0.95


def test_faces_below_min_synth_px_are_blurred_larger_ones_synthesized():
    frame = textured()
    small, large = [20, 20, 60, 70], [150, 40, 230, 140]  # 50 and 100 px tall
    synth = FlatSynth()
    res = anonymizer("synth", FixedDetector([small, large]), synth, color_match=False).process(frame)  # 64 px
    assert synth.calls == 1 and res.fallbacks == 1
    green = (res.frame == (10, 200, 30)).all(-1)
    assert green[70:110, 170:210].mean() > 0.9  # the large face is the synthesized one
    assert not green[20:70, 20:60].any() and changed_mask(frame, res.frame)[20:70, 20:60].mean() > 0.9
    res = anonymizer("synth", FixedDetector([small, large]), FlatSynth(), min_synth_px=40).process(frame)
    assert res.fallbacks == 0
    with pytest.raises(ConfigError, match="min-synth-size"):
        load_anonymizer("blur", min_synth_px=8)


def test_tiny_face_and_edge_face_are_blurred_not_synthesized():
    frame = textured()
    synth = FlatSynth()
    tiny = [50, 50, 58, 60]  # 10 px tall
    edge = [-40, 100, 20, 170]  # mostly outside the frame
    res = anonymizer("synth", FixedDetector([tiny, edge]), synth).process(frame)
    assert synth.calls == 0 and res.fallbacks == 2
    diff = changed_mask(frame, res.frame)
    assert diff[50:60, 50:58].mean() > 0.9
    assert diff[100:170, 0:20].mean() > 0.9


def test_tracker_keeps_face_anonymized_after_detector_loses_it():
    frames = [textured(seed=i) for i in range(4)]
    det = FixedDetector([[100, 60, 160, 140]], frames=1)
    anon = Anonymizer(det, composite=CompositeConfig(mode="solid"), refine=NO_REFINE,
                      tracker=Tracker(TrackingConfig(hold_frames=2)))
    results = [anon.process(f) for f in frames]
    assert [r.held for r in results] == [0, 1, 1, 0]
    for r in results[:3]:
        assert (r.frame[60:140, 100:160] == 0).all()
    assert np.array_equal(results[3].frame, frames[3])


def test_larger_face_pasted_last():
    frame = textured()
    small, big = [120, 80, 150, 110], [90, 50, 190, 150]
    res = anonymizer("solid", FixedDetector([big, small])).process(frame)
    areas = [(b[2] - b[0]) * (b[3] - b[1]) for b in res.regions]
    assert areas == sorted(areas)


def test_no_faces_returns_identical_frame():
    frame = textured()
    res = anonymizer("blur", FixedDetector([])).process(frame)
    assert np.array_equal(res.frame, frame) and len(res.regions) == 0


def test_bad_mode_and_missing_synthesizer_are_config_errors():
    with pytest.raises(ConfigError):
        anonymizer("pixelate", FixedDetector([]))
    with pytest.raises(ConfigError):
        anonymizer("synth", FixedDetector([]))


def test_rejects_non_rgb_uint8_frames():
    anon = anonymizer("blur", FixedDetector([]))
    with pytest.raises(ValueError):
        anon(np.zeros((10, 10), np.uint8))
    with pytest.raises(ValueError):
        anon(np.zeros((10, 10, 3), np.float32))


def test_pipeline_import_pulls_in_neither_click_nor_training():
    code = ("import sys, faceanon.pipeline; "
            "print('click' in sys.modules, any(m.startswith('faceanon.training') for m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.split()
    assert out == ["False", "False"]


def test_draw_marks_boxes_only_when_asked():
    frame = np.full((120, 160, 3), 128, np.uint8)
    det = FixedDetector([[40, 30, 90, 80]])
    plain = Anonymizer(det, composite=CompositeConfig(mode="solid"), refine=NO_REFINE).process(frame).frame
    drawn = Anonymizer(det, composite=CompositeConfig(mode="solid"), refine=NO_REFINE, draw=True).process(frame).frame
    assert (plain[30, 40:90] == 0).all()
    assert (drawn[30, 40:90] == (0, 255, 0)).all()


# --- the tracker's bounded hold ------------------------------------------------------------------


def moving(x0, y0, size, dx, n):
    """Detections of one face ``size`` px square moving ``dx`` px per frame to the right."""
    return [Detections([[x0 + i * dx, y0, x0 + i * dx + size, y0 + size]], [0.9]) for i in range(n)]


def test_hold_extrapolates_with_velocity_and_grows_the_box():
    cfg = TrackingConfig(hold_frames=12, smoothing=0.0, hold_grow=0.04, hold_grow_max=0.25)
    tr = Tracker(cfg)
    for d in moving(100, 100, 40, 6, 5):  # last seen at x 124..164
        out = tr.update(d, (640, 480))
    held = [tr.update(Detections.empty(), (640, 480))[0] for _ in range(10)]
    assert all(h.held for h in held)
    for m, h in enumerate(held, start=1):
        # moves on with the face (x 124 + 6m .. 164 + 6m) and, fail closed, still covers where it
        # was seen (124 .. 164): the camera may have moved, not the face
        cx = (h.box[0] + h.box[2]) / 2
        assert cx == pytest.approx(144 + 3 * m, abs=0.01)
        grow = min(0.04 * m, 0.25)  # grows, up to hold_grow_max of the face's size
        assert h.box[2] - h.box[0] == pytest.approx((40 + 6 * m) * (1 + grow), abs=0.01)
        assert h.box[3] - h.box[1] == pytest.approx(40 * (1 + grow), abs=0.01)
    assert out[0].box[2] - out[0].box[0] == pytest.approx(40)


def test_hold_speed_is_limited_and_the_hold_ends():
    tr = Tracker(TrackingConfig(hold_frames=3, smoothing=0.0, hold_speed=0.25))
    tr.update(Detections([[100, 100, 140, 140]], [0.9]), (640, 480))
    tr.update(Detections([[118, 100, 158, 140]], [0.9]), (640, 480))  # 18 px / frame, limit 10 px
    held = [tr.update(Detections.empty(), (640, 480)) for _ in range(4)]
    centres = [(h[0].box[0] + h[0].box[2]) / 2 for h in held[:3]]
    # 10 px per frame from 118..158 on, the box also covering 118..158 (where it was seen)
    np.testing.assert_allclose(centres, [143, 148, 153], atol=0.01)
    assert held[3] == []  # hold_frames over: the box is gone (no ghost)


def test_run_overlapped_matches_process_frame_by_frame():
    from faceanon.pipeline import run

    frames = [textured(seed=i) for i in range(6)]
    det = FixedDetector([[100, 60, 160, 140]], frames=3)

    class Sink:
        def __init__(self):
            self.frames = []

        def write(self, f):
            self.frames.append(f)

    make = lambda: Anonymizer(det, composite=CompositeConfig(mode="blur"), refine=NO_REFINE,  # noqa: E731
                              tracker=Tracker(TrackingConfig(hold_frames=2)))
    sink = Sink()
    assert run(iter(frames), make(), sink) == 6
    det.calls = 0
    one_by_one = make()
    expected = [one_by_one.process(f).frame for f in frames]
    assert all(np.array_equal(a, b) for a, b in zip(sink.frames, expected))

    class Failing(Sink):
        def write(self, f):
            raise OSError("disk full")

    with pytest.raises(OSError, match="disk full"):
        run(iter(frames), make(), Failing())


def test_run_synth_finishes_frames_in_another_thread_as_frame_by_frame():
    """run() draws a frame here while the frame before is finished and pasted in the writer's
    thread: the same frames, in order, as process() one by one, with each frame's result."""
    from faceanon.pipeline import run

    frames = [textured(seed=i) for i in range(7)]

    class Sink:
        def __init__(self):
            self.frames = []

        def write(self, f):
            self.frames.append(f)

    def make():
        det = FixedDetector([[100, 60, 160, 140], [20, 20, 80, 100]], frames=4)
        return Anonymizer(det, composite=CompositeConfig(mode="synth", min_synth_px=16), refine=NO_REFINE,
                          synthesizer=FlatSynth(), tracker=Tracker(TrackingConfig(hold_frames=2)))

    sink, seen = Sink(), []
    assert run(iter(frames), make(), sink, progress=seen.append) == 7
    one_by_one = make()
    expected = [one_by_one.process(f) for f in frames]
    assert all(np.array_equal(a, b.frame) for a, b in zip(sink.frames, expected, strict=True))
    assert [r.held for r in seen] == [r.held for r in expected] and max(r.held for r in seen) == 2
    assert all(np.array_equal(a.frame, b) for a, b in zip(seen, sink.frames, strict=True))


def test_a_face_whose_finishing_fails_is_blurred(monkeypatch):
    from faceanon import compositing

    def boom(*a, **k):
        raise RuntimeError("matte exploded")

    monkeypatch.setattr(compositing, "part_alpha", boom)
    frame = textured()
    res = anonymizer("synth", FixedDetector([[100, 60, 160, 140]]), FlatSynth(), min_synth_px=16).process(frame)
    assert res.fallbacks == 1
    assert changed_mask(frame, res.frame)[60:140, 100:160].mean() > 0.95


def test_run_with_several_detect_workers_keeps_stream_order():
    """Frames detected at once finish in any order; tracking and output follow the stream."""
    import time

    from faceanon.pipeline import detect_split, run

    class ByContent:  # the face's x is written in the frame's first pixel; 0 = no face
        def detect(self, frame):
            time.sleep(0.02 * ((int(frame[0, 0, 0]) * 7) % 3))  # later frames may finish first
            x = int(frame[0, 0, 0])
            if x == 0:
                return Detections.empty()
            return Detections([[x, 60, x + 60, 140]], [0.9])

    frames = []
    for i, x in enumerate([100, 106, 112, 0, 0, 130, 136, 0, 148, 154]):
        f = textured(seed=i)
        f[0, 0, 0] = x
        frames.append(f)

    class Sink:
        def __init__(self):
            self.frames = []

        def write(self, f):
            self.frames.append(f)

    make = lambda: Anonymizer(ByContent(), composite=CompositeConfig(mode="blur"), refine=NO_REFINE,  # noqa: E731
                              tracker=Tracker(TrackingConfig(hold_frames=2)))
    one_by_one = make()
    expected = [one_by_one.process(f).frame for f in frames]
    for workers in (2, 3):
        sink = Sink()
        assert run(iter(frames), make(), sink, detect_workers=workers) == len(frames)
        assert all(np.array_equal(a, b) for a, b in zip(sink.frames, expected, strict=True))
    assert detect_split(2) == (2, 1) and detect_split(1) == (1, 1) and detect_split(16) == (2, 8)
    assert detect_split(4, 1) == (1, 4)
    with pytest.raises(ConfigError):
        detect_split(2, 0)


class WhiteSquares:
    """Finds the pure-white squares drawn into a frame (the test's faces); counts its calls."""

    def __init__(self):
        self.calls = 0

    def detect(self, frame):
        import cv2

        self.calls += 1
        n, _, stats, _ = cv2.connectedComponentsWithStats((frame == 255).all(-1).astype(np.uint8))
        boxes = [[x, y, x + w, y + h] for x, y, w, h, area in stats[1:] if area >= 100]
        return Detections(np.array(boxes, np.float32).reshape(-1, 4), np.full(len(boxes), 0.9, np.float32))


def run_solid(frames, config: TrackingConfig, detector=None):
    """``pipeline.run`` in solid mode (a covered pixel is 0) over ``frames`` with ``detector``
    (default :class:`WhiteSquares`); returns (detector, output frames)."""
    from faceanon.pipeline import run

    class Sink(list):
        write = list.append

    det, sink = detector or WhiteSquares(), Sink()
    anon = Anonymizer(det, composite=CompositeConfig(mode="solid"), refine=NO_REFINE, tracker=Tracker(config))
    assert run(iter(frames), anon, sink) == len(frames)
    return det, sink


def assert_covered(outputs, truth) -> None:
    for out, faces in zip(outputs, truth, strict=True):
        for x1, y1, x2, y2 in faces:
            assert (out[y1:y2, x1:x2] == 0).all()  # solid: every pixel of every face replaced


def room(h=240, w=320, seed=0):
    """A still scene with structure (coloured boxes) for the camera-motion check."""
    import cv2

    rng = np.random.default_rng(seed)
    img = np.full((h, w, 3), 90, np.uint8)
    for _ in range(60):
        x, y, bw, bh = (int(v) for v in rng.integers(0, 240, 4))
        cv2.rectangle(img, (x, y), (x + bw // 3, y + bh // 3), [int(c) for c in rng.integers(0, 250, 3)], -1)
    return img


@pytest.mark.parametrize("every", [2, 3])
def test_detect_every_covers_each_face_in_every_frame_between(every):
    """Detect every N-th frame: a face moving, one coming into view and one leaving are covered in
    the frames between, exactly where they are; the last frame is detected too."""

    n = 10
    frames, truth = [], []
    for i in range(n):
        f = room()
        faces = [[40 + 7 * i, 60, 70 + 7 * i, 90]]  # moves 7 px per frame
        if i >= 4:
            faces.append([200, 150, 230, 180])  # comes into view at frame 4
        if i <= 4:
            faces.append([250, 20, 280, 50])  # leaves after frame 4
        for x1, y1, x2, y2 in faces:
            f[y1:y2, x1:x2] = 255
        frames.append(f)
        truth.append(faces)

    det, sink = run_solid(frames, TrackingConfig(hold_frames=0, detect_every=every))
    assert det.calls == len(range(0, n, every)) + ((n - 1) % every != 0)
    assert_covered(sink, truth)


@pytest.mark.parametrize("every", [2, 3])
@pytest.mark.parametrize("cut", [False, True])
def test_detect_every_follows_a_shaking_camera_and_detects_a_cut(cut, every):
    """The camera shakes by 9 px every other frame: a face that is part of the scene jumps with it,
    one that moves with the camera stays put on screen. The frames between are bridged where the
    faces would be if they moved with the picture, and where they would be if they did not: both
    faces are covered in every frame. A cut is detected itself. While the picture moves, at least
    every DETECT_EVERY_MOVING-th frame is detected, whatever detect_every says."""
    from faceanon.config import DETECT_EVERY_MOVING

    assert DETECT_EVERY_MOVING == 2

    frames, truth = [], []
    for i in range(6):
        x = 9 * (i % 2)
        f = np.roll(room(seed=1 if cut and i >= 3 else 0), (0, x), axis=(0, 1))
        faces = [(100, 60, 130, 90), (150 + x, 150, 180 + x, 180)]  # with the camera; in the scene
        for x1, y1, x2, y2 in faces:
            f[y1:y2, x1:x2] = 255
        frames.append(f)
        truth.append(faces)

    det, sink = run_solid(frames, TrackingConfig(hold_frames=0, detect_every=every))
    assert det.calls == 4  # frames 0, 2, 4 and the last; with the cut 0, 2, 3 (the cut) and 5
    assert_covered(sink, truth)
    from faceanon.config import resolve_detect_every

    assert resolve_detect_every("blur", 3) == 3 and resolve_detect_every("synth", 2) == 2
    with pytest.raises(ConfigError, match="synth mode takes 1 or 2"):
        resolve_detect_every("synth", 3)
    with pytest.raises(ConfigError):
        TrackingConfig(detect_every=0)


class KeySynth(FlatSynth):
    """:class:`FlatSynth` that records the track ids of each call."""

    def __init__(self):
        super().__init__()
        self.keys = []

    def unchanged(self, key, crop):  # the real one reuses a still face's crop placement
        return False

    def drift(self, key, crop):  # ... and follows a moving face's content with it
        return None

    def __call__(self, crops, keys=None, boxes=None):
        self.keys.append(None if keys is None else [int(k) for k in keys])
        return super().__call__(crops, keys, boxes)


def run_synth(frames, detect_every=2):
    from faceanon.pipeline import run

    class Sink(list):
        write = list.append

    det, synth, sink = WhiteSquares(), KeySynth(), Sink()
    anon = Anonymizer(det, composite=CompositeConfig(mode="synth", min_synth_px=16, color_match=False),
                      refine=NO_REFINE, synthesizer=synth,
                      tracker=Tracker(TrackingConfig(hold_frames=0, detect_every=detect_every)))
    assert run(iter(frames), anon, sink) == len(frames)
    return det, synth, sink


def white_faces(n, moving, arriving=None, size=(320, 240)):
    frames, truth = [], []
    for i in range(n):
        f = room()
        faces = [moving(i)] + ([arriving] if arriving is not None and i >= 5 else [])
        for x1, y1, x2, y2 in faces:
            f[y1:y2, x1:x2] = 255
            cx, cy = (x1 + x2) // 2, (y1 + y2) // 2
            f[cy - 6:cy + 6, cx - 6:cx + 6] = 0  # an eye: a blur or a drawing changes it
        frames.append(f)
        truth.append(faces)
    return frames, truth


def eye_changed(out, frame, box) -> bool:
    x1, y1, x2, y2 = box
    cx, cy = (x1 + x2) // 2, (y1 + y2) // 2
    diff = np.abs(out[cy - 6:cy + 6, cx - 6:cx + 6].astype(int) - frame[cy - 6:cy + 6, cx - 6:cx + 6]).max(-1)
    return bool((diff > 30).all())


GREEN = (10, 200, 30)


def test_synth_frames_between_draw_each_face_on_its_track():
    """synth detects every 2nd frame on a still camera: a frame between draws each tracked face at
    its place between its detections, with its track (the same key), and blurs a face that came
    into view there (no track yet); from its next detection on that face is drawn too."""
    frames, truth = white_faces(9, lambda i: [40 + 2 * i, 60, 100 + 2 * i, 130], arriving=[200, 120, 260, 190])
    det, synth, sink = run_synth(frames)
    assert det.calls == 5  # frames 0, 2, 4, 6, 8
    assert load_anonymizer("synth", device="cpu").tracker.config.detect_every == 2  # the default
    for i, (out, faces) in enumerate(zip(sink, truth, strict=True)):
        x1, y1, x2, y2 = faces[0]
        inner = out[y1 + 14:y2 - 14, x1 + 12:x2 - 12]
        assert (inner == GREEN).all(-1).mean() > 0.95, i  # drawn at its place in every frame
        if len(faces) > 1:
            assert eye_changed(out, frames[i], faces[1]), i  # never shown
            x1, y1, x2, y2 = faces[1]
            arrived = out[y1 + 14:y2 - 14, x1 + 12:x2 - 12]
            assert ((arrived == GREEN).all(-1).mean() > 0.95) == (i != 5), i  # blurred in frame 5 only
    assert all(keys[0] == 0 for keys in synth.keys)  # one track, one key, in all 9 frames
    assert len(synth.keys) == 9


def test_synth_detects_every_frame_while_a_face_moves_fast():
    """A face moving 10 px a frame (0.14 of its height, above TWEEN_SPEED): once the tracker knows
    its speed every frame is detected; a frame between before that covers its whole path (blurred),
    so it is never shown."""
    frames, truth = white_faces(12, lambda i: [10 + 10 * i, 60, 70 + 10 * i, 130])
    det, _, sink = run_synth(frames)
    assert det.calls >= 9
    for i, (out, faces) in enumerate(zip(sink, truth, strict=True)):
        assert eye_changed(out, frames[i], faces[0]), i
        x1, y1, x2, y2 = faces[0]
        assert (out[y1:y2, x1:x2] != 255).any(-1).mean() > 0.9, i


def test_classic_modes_detect_every_2nd_frame_by_default():
    """The README's default: every 3rd frame lost a 20-px face the detector finds in one frame of
    four (bench_misses.py --clips crowd300: 52 face-frames against 15), so blur, mosaic and solid
    detect every 2nd frame unless told otherwise."""
    for mode in ("blur", "mosaic", "solid"):
        assert load_anonymizer(mode).tracker.config.detect_every == 2
    assert load_anonymizer("blur", detect_every=3).tracker.config.detect_every == 3


def test_classic_modes_start_without_torch():
    """blur / mosaic / solid on the CPU never import torch (~1.8 s and ~190 MB of a short run)."""
    code = ("import sys; from faceanon.pipeline import load_anonymizer; a = load_anonymizer('blur'); "
            "a(__import__('numpy').zeros((64, 64, 3), 'uint8')); print('torch' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "False"


def test_blur_of_a_large_face_leaves_no_detail_and_costs_no_more_than_its_area():
    import cv2

    from faceanon import compositing

    crop = textured(260, 260, seed=3)
    out = compositing.blurred(crop, 200.0)
    assert out.shape == crop.shape
    # the full-size blur (its Gaussian's radius grows with the face): ~6 px of detail across the face
    small = cv2.resize(crop, (8, 8), interpolation=cv2.INTER_AREA)
    full = cv2.GaussianBlur(cv2.resize(small, (260, 260), interpolation=cv2.INTER_LINEAR), (0, 0), sigmaX=200 / 12)

    def detail(a):
        return float(np.abs(np.diff(a.astype(np.float32), axis=1)).mean())

    # as smooth as the full-size blur: no more high-frequency energy than it (and far less than the crop)
    assert detail(out) <= 1.5 * detail(full) + 0.5 < detail(crop)
    px = compositing.BLUR_PX - 8  # at or below BLUR_PX: the direct blur, unchanged
    f = px / 6.0
    tiny = cv2.resize(crop[:40, :40], (round(40 / f), round(40 / f)), interpolation=cv2.INTER_AREA)
    direct = cv2.GaussianBlur(cv2.resize(tiny, (40, 40), interpolation=cv2.INTER_LINEAR), (0, 0), sigmaX=px / 12)
    np.testing.assert_array_equal(compositing.blurred(crop[:40, :40], px), direct)


@pytest.mark.gpu
def test_cuda_detector_path_runs_when_cuda_is_there():
    ort = pytest.importorskip("onnxruntime")
    if "CUDAExecutionProvider" not in ort.get_available_providers():
        pytest.skip("no CUDA provider in the installed onnxruntime")
    from faceanon import weights

    if not weights.has("centerface.onnx"):
        pytest.skip("no detector weights")
    skimage_data = pytest.importorskip("skimage.data")
    anon = load_anonymizer("blur", device="cuda", backend="onnxruntime", tracking=False)
    assert "cuda" in anon.detector.name
    res = anon.process(skimage_data.astronaut())
    assert len(res.faces) == 1 and res.fallbacks == 0


@pytest.mark.weights
def test_only_synth_mode_refines_boxes():
    blur = load_anonymizer("blur", device="cpu")
    assert blur.refine.max_rounds == 0  # no G to feed a face-filling crop to
    with pytest.raises(ConfigError, match="threshold"):
        load_anonymizer("blur", threshold=1.0)  # checked once, by DetectionConfig


@pytest.mark.parametrize("every", [1, 2])
def test_a_tracked_small_face_the_whole_pass_loses_is_found_where_it_should_be(every):
    """A 20 px face found in the first 3 frames only (then near-white: the whole-frame pass misses
    it) stays covered in all 16 frames, past the tracker's hold of 8: each detected frame rechecks
    it on an upscaled crop where the tracker expects it (it moves 2 px per frame). (Found in the
    first frame only, it is not: the frames read ahead are sent to the detector before the tracker
    has seen that frame, so it has no expected box for them, and the hold does not know its speed.)"""
    from test_detection import SquaresSeenLarge

    from faceanon.detection import TiledDetector

    frames, boxes = [], []
    for i in range(16):
        f = np.full((240, 320, 3), 90, np.uint8)
        x = 100 + 2 * i
        f[100:120, x:x + 20] = 255 if i < 3 else 254
        frames.append(f)
        boxes.append((x, 100, x + 20, 120))

    _, sink = run_solid(frames, TrackingConfig(detect_every=every), TiledDetector(SquaresSeenLarge(), threshold=0.5))
    for out, src, (x1, y1, x2, y2) in zip(sink, frames, boxes, strict=True):
        # the recheck's box is the square's to ~1 px (found upscaled); the feathered edge covers the rest
        assert (out[y1 + 2:y2 - 2, x1 + 2:x2 - 2] == 0).all()
        assert (out[y1:y2, x1:x2] != src[y1:y2, x1:x2]).any(-1).mean() > 0.9


@pytest.mark.parametrize("every", [1, 2])
@pytest.mark.parametrize("one_by_one", [False, True])
def test_a_small_face_the_pass_loses_under_a_shaking_camera_is_rechecked_where_the_picture_took_it(
        every, one_by_one):
    """A hand-held camera: the whole picture jumps by up to 18 px from frame to frame, a 20 px face
    in the scene with it. Found in the first 3 frames only (then near-white: the whole-frame pass
    misses it), it stays covered in all 16, past the hold of 8: the tracker follows the picture's
    shift (StillCamera), so each recheck looks where the camera took the face, not where its last
    jump would have carried it. Frame by frame (``process``, the library's way) and in ``run``."""
    from test_detection import SquaresSeenLarge

    from faceanon.detection import TiledDetector

    scene = room(480, 640)
    offsets = [0, 12, -4, 10, -6, 12, 0, -8, 8, -10, 6, 12, -2, 10, -6, 4]  # the camera's x per frame
    frames, boxes = [], []
    for i, dx in enumerate(offsets):
        x = 300 + 2 * i  # the face's own walk, in the scene
        f = scene.copy()
        f[200:220, x:x + 20] = 255 if i < 3 else 254
        frames.append(np.ascontiguousarray(np.roll(f, dx, axis=1)))
        boxes.append((x + dx, 200, x + dx + 20, 220))

    detector = TiledDetector(SquaresSeenLarge(), threshold=0.5)
    if one_by_one:
        anon = Anonymizer(detector, composite=CompositeConfig(mode="solid"), refine=NO_REFINE,
                          tracker=Tracker(TrackingConfig(detect_every=every)))
        outputs = [anon.process(f).frame for f in frames]
    else:
        _, outputs = run_solid(frames, TrackingConfig(detect_every=every), detector)
    for i, (out, (x1, y1, x2, y2)) in enumerate(zip(outputs, boxes, strict=True)):
        assert (out[y1 + 2:y2 - 2, x1 + 2:x2 - 2] == 0).all(), f"frame {i}"
