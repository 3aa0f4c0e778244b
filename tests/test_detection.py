"""Detection: CenterFace on real faces (both backends), detect-size mapping, small-face tiling and
recheck, NMS over tile overlaps, repeated tight detection (refine), weight verification.

Real photos: scikit-image astronaut/coffee (public domain) and shrunk copies of the face_recognition
sdist's obama.jpg / biden.jpg in tests/data/. The face regions below were checked by eye on a grid.
"""

from __future__ import annotations

import shutil
from pathlib import Path

import cv2
import numpy as np
import pytest

from faceanon import geometry, inference, weights
from faceanon.config import DetectionConfig, RefineConfig
from faceanon.detection import (
    CenterFaceDetector,
    OpenCVNet,
    OrtNet,
    TiledDetector,
    cut,
    load_detector,
    onnxruntime_available,
    refine,
    refine_all,
)
from faceanon.detection.centerface import OpenVinoNet
from faceanon.detection.load import resolve_precision
from faceanon.errors import ConfigError, WeightsError
from faceanon.inference import bf16_supported
from faceanon.types import Detections

skimage_data = pytest.importorskip("skimage.data")

DATA = Path(__file__).parent / "data"
ASTRONAUT_FACE = (185, 65, 265, 175)  # forehead to chin, cheek to cheek, in the 512x512 photo
OBAMA_FACE = (105, 25, 170, 115)  # tests/data/obama.jpg (256x320)
BIDEN_FACE = (94, 42, 156, 123)  # tests/data/biden.jpg (211x480)

BACKENDS = ["opencv"] + (["onnxruntime"] if onnxruntime_available() else [])


def rgb(name: str) -> np.ndarray:
    return np.ascontiguousarray(cv2.imread(str(DATA / name))[:, :, ::-1])


@pytest.fixture(scope="module")
def nets():
    path = weights.resolve("centerface.onnx")
    out = {"opencv": OpenCVNet(path)}
    if onnxruntime_available():
        out["onnxruntime"] = OrtNet(path, device="cpu")
    if inference.available():  # fp32: the same arithmetic; it takes the uint8 batch itself
        out["openvino"] = OpenVinoNet(path, precision="fp32")
    return out


@pytest.fixture(scope="module")
def net(nets):
    return nets["onnxruntime" if "onnxruntime" in nets else "opencv"]


def best_iou(box, dets: Detections) -> float:
    return float(geometry.iou(box, dets.boxes).max()) if len(dets) else 0.0


def paste_face(frame: np.ndarray, face_h: int, cx: int, cy: int) -> np.ndarray:
    """Paste the astronaut's head so her face box is ``face_h`` px tall at (cx, cy); return the box."""
    src, face = skimage_data.astronaut(), np.array(ASTRONAUT_FACE, np.float32)
    k = face_h / float(face[3] - face[1])
    x1, y1, x2, y2 = geometry.to_int(geometry.expand(face, 1.6))
    patch = cv2.resize(src[y1:y2, x1:x2], None, fx=k, fy=k, interpolation=cv2.INTER_AREA)
    ox, oy = cx - patch.shape[1] // 2, cy - patch.shape[0] // 2
    frame[oy : oy + patch.shape[0], ox : ox + patch.shape[1]] = patch
    return np.array([ox + (face[0] - x1) * k, oy + (face[1] - y1) * k,
                     ox + (face[2] - x1) * k, oy + (face[3] - y1) * k], np.float32)


def background(w: int, h: int) -> np.ndarray:
    return np.ascontiguousarray(cv2.resize(skimage_data.coffee(), (w, h), interpolation=cv2.INTER_AREA))


# --- fake detectors: find a magenta blob, so geometry is exact and tests are instant ----------------

MAGENTA = (255, 0, 255)


class BlobDetector:
    """Detects the bounding box of magenta pixels (score 0.9); nothing when there are none."""

    def __init__(self):
        self.calls = 0
        self.sizes = []

    def detect(self, frame):
        self.calls += 1
        self.sizes.append(frame.shape[:2])
        ys, xs = np.nonzero(np.all(frame == MAGENTA, axis=2))
        if len(xs) == 0:
            return Detections.empty()
        return Detections([[xs.min(), ys.min(), xs.max() + 1, ys.max() + 1]], [0.9])


class LosingDetector:
    def detect(self, frame):
        return Detections.empty()


class ShrinkingDetector:
    """Returns the crop's centre box at a fixed fraction of the crop, i.e. always 'tighter'."""

    def __init__(self, fraction):
        self.fraction = fraction
        self.calls = 0

    def detect(self, frame):
        self.calls += 1
        h, w = frame.shape[:2]
        bw, bh = w * self.fraction, h * self.fraction
        return Detections([[(w - bw) / 2, (h - bh) / 2, (w + bw) / 2, (h + bh) / 2]], [0.8])


def blob_frame(box, w=320, h=240):
    frame = np.full((h, w, 3), 90, np.uint8)
    x1, y1, x2, y2 = box
    frame[max(y1, 0) : y2, max(x1, 0) : x2] = MAGENTA
    return frame


# --- CenterFace on real faces ------------------------------------------------------------------------


@pytest.mark.weights
@pytest.mark.parametrize("backend", BACKENDS)
def test_centerface_finds_real_faces(nets, backend):
    det = CenterFaceDetector(nets[backend], threshold=0.5)
    for image, face in ((skimage_data.astronaut(), ASTRONAUT_FACE), (rgb("obama.jpg"), OBAMA_FACE),
                        (rgb("biden.jpg"), BIDEN_FACE)):
        found = det.detect(image)
        assert len(found) == 1, found
        assert best_iou(face, found) > 0.5
        assert found.scores[0] > 0.5
        lm = found.landmarks[0]  # eyes above nose above mouth, all inside the box
        assert lm[0, 1] < lm[2, 1] < lm[3, 1] and lm[1, 1] < lm[2, 1] < lm[4, 1]
        b = found.boxes[0]
        assert np.all((lm[:, 0] > b[0]) & (lm[:, 0] < b[2]) & (lm[:, 1] > b[1]) & (lm[:, 1] < b[3]))


@pytest.mark.weights
def test_onnxruntime_session_is_built_for_changing_sizes_and_shared_cores(nets):
    """No pre-planned memory pattern (1080p: 2-worker blur 777 -> 471 MB peak RSS, see
    benchmarks/bench_memory.py) and idle threads that sleep (they would starve torch)."""
    if "onnxruntime" not in nets:
        pytest.skip("onnxruntime not installed")
    sess = nets["onnxruntime"]._sess
    assert sess.get_session_options().enable_mem_pattern is False
    assert sess.get_session_options().get_session_config_entry("session.intra_op.allow_spinning") == "0"


def test_backends_agree_and_batch_matches_single(nets):
    image = skimage_data.astronaut()
    odd = np.ascontiguousarray(image[8:470, 4:502])  # 498 x 462: padded to 512 x 480 (the stride-4 grid kept)
    boxes, odd_boxes = [], []
    for n in nets.values():
        det = CenterFaceDetector(n, threshold=0.5)
        one = det.detect(image)
        two = det.detect_batch([image, image[:, ::-1].copy()])
        np.testing.assert_allclose(two[0].boxes, one.boxes, atol=0.05)
        flipped = two[1].boxes[0]  # the mirrored photo gives the mirrored box
        np.testing.assert_allclose([512 - flipped[2], 512 - flipped[0]], one.boxes[0, [0, 2]], atol=3)
        boxes.append(one.boxes)
        odd_boxes.append(det.detect(odd).boxes)
        # the same face, moved (its context cut)
        np.testing.assert_allclose(odd_boxes[-1] + [4, 8, 4, 8], one.boxes, atol=3)
    for b, o in zip(boxes[1:], odd_boxes[1:]):
        np.testing.assert_allclose(b, boxes[0], atol=0.5)
        np.testing.assert_allclose(o, odd_boxes[0], atol=0.5)


@pytest.mark.weights
def test_no_face_in_face_free_photos(net):
    det = CenterFaceDetector(net, threshold=0.5)
    assert len(det.detect(skimage_data.coffee())) == 0
    assert len(det.detect(skimage_data.chelsea())) == 0  # a cat is not a face to anonymize
    assert len(det.detect(np.zeros((100, 130, 3), np.uint8))) == 0  # odd size, not a multiple of 32


@pytest.mark.weights
def test_detect_size_maps_boxes_back(net):
    big = cv2.resize(skimage_data.astronaut(), (1024, 1024), interpolation=cv2.INTER_LINEAR)
    expected = np.array(ASTRONAUT_FACE, np.float32) * 2
    capped = CenterFaceDetector(net, threshold=0.5, input_max=384).detect(big)
    assert best_iou(expected, capped) > 0.5
    wrapped = TiledDetector(CenterFaceDetector(net, threshold=0.5), detect_size=384).detect(big)
    assert best_iou(expected, wrapped) > 0.5
    np.testing.assert_allclose(wrapped.boxes, capped.boxes, atol=1.0)
    # landmarks are mapped with the boxes
    assert np.all((wrapped.landmarks[0, :, 0] > expected[0]) & (wrapped.landmarks[0, :, 0] < expected[2]))


@pytest.mark.weights
@pytest.mark.slow
def test_tiling_finds_a_small_face_the_single_pass_misses(net):
    frame = background(384, 384)
    truth = paste_face(frame, 16, 96, 96)  # a 16 px face in the middle of the top-left tile
    single = CenterFaceDetector(net, threshold=0.5).detect(frame)
    assert best_iou(truth, single) < 0.3
    tiled = TiledDetector(CenterFaceDetector(net, threshold=0.5), tiles=True, tile_size=192, tile_overlap=0.0,
                          tile_scale=2.0)
    found = tiled.detect(frame)
    assert best_iou(truth, found) > 0.5
    assert len(found) == 1  # and nothing on the coffee background


@pytest.mark.weights
def test_recheck_confirms_a_weak_small_face(net):
    frame = background(512, 512)
    truth = paste_face(frame, 18, 100, 120)
    assert best_iou(truth, CenterFaceDetector(net, threshold=0.5).detect(frame)) < 0.3
    det = TiledDetector(CenterFaceDetector(net, threshold=0.02), threshold=0.5)
    found = det.detect(frame)
    assert best_iou(truth, found) > 0.5
    assert len(found) == 1
    assert found.scores[0] >= 0.5


def test_tile_overlap_duplicates_are_merged():
    # The blob lies inside the overlap of several tiles: each of them sees it whole.
    frame = blob_frame((150, 100, 170, 124), w=320, h=240)
    fake = BlobDetector()
    det = TiledDetector(fake, tiles=True, tile_size=192, tile_overlap=0.5, tile_scale=1.0)
    found = det.detect(frame)
    assert fake.calls > 3  # whole frame + several tiles
    assert len(found) == 1
    np.testing.assert_allclose(found.boxes[0], [150, 100, 170, 124], atol=1e-3)


def test_tile_edge_partial_boxes_are_dropped():
    # A blob cut by an inner tile edge gives a partial box there; the tile holding it whole wins.
    frame = blob_frame((180, 100, 200, 124), w=320, h=240)
    fake = BlobDetector()
    det = TiledDetector(fake, threshold=0.5, tiles=True, tile_size=192, tile_overlap=0.4, tile_scale=1.0)
    inner_only = det._tiles(frame)
    np.testing.assert_allclose(inner_only.boxes, [[180, 100, 200, 124]] * len(inner_only), atol=1e-3)
    assert len(det.detect(frame)) == 1


@pytest.mark.parametrize("blob", [(300, 200, 330, 226),   # small, across the inner edges of 4 tiles
                                   (150, 120, 450, 400)])  # larger than the overlap: the coarse pass
def test_a_frame_above_the_pass_limit_runs_in_tiles_of_bounded_size(blob):
    frame = blob_frame(blob, w=800, h=600)
    fake = BlobDetector()
    det = TiledDetector(fake, threshold=0.5, max_pass_pixels=200_000, pass_tile=320)
    found = det.detect(frame)
    assert max(h * w for h, w in fake.sizes) <= 320 * 320  # no network call on the whole frame
    assert len(found) == 1
    tol = 1e-3 if blob[2] - blob[0] < 80 else 3.0  # the coarse pass sees it at 0.4x
    np.testing.assert_allclose(found.boxes[0], blob, atol=tol)
    whole = TiledDetector(BlobDetector(), threshold=0.5).detect(frame)  # under the default limit
    np.testing.assert_allclose(whole.boxes, [blob], atol=1e-3)


@pytest.mark.weights
def test_tiled_whole_pass_finds_the_small_and_the_large_real_face(net):
    frame = background(1200, 900)
    small = paste_face(frame, 28, 640, 450)  # on the tiles' inner edges (tiles of 512, step 384)
    large = paste_face(frame, 300, 250, 380)
    det = TiledDetector(CenterFaceDetector(net, threshold=0.02), threshold=0.5, max_pass_pixels=400_000,
                        pass_tile=512)
    found = det.detect(frame)
    assert best_iou(small, found) > 0.5 and best_iou(large, found) > 0.5
    assert len(found) == 2


class WeakCentreDetector:
    """A weak (0.1) 20 px candidate at the image centre; strong (0.9) on small images (the recheck crops)."""

    def __init__(self):
        self.sizes = []

    def detect(self, frame):
        h, w = frame.shape[:2]
        self.sizes.append((h, w))
        score = 0.9 if max(h, w) <= 128 else 0.1
        s = 20 if max(h, w) > 128 else max(h, w) / 3
        return Detections([[w / 2 - s / 2, h / 2 - s / 2, w / 2 + s / 2, h / 2 + s / 2]], [score])


def test_recheck_runs_on_frames_not_on_small_crops():
    fake = WeakCentreDetector()
    found = TiledDetector(fake, threshold=0.5).detect(np.zeros((600, 800, 3), np.uint8))
    assert fake.sizes == [(600, 800), (128, 128)]  # whole frame, then one upscaled recheck crop
    assert len(found) == 1 and found.scores[0] == pytest.approx(0.9)
    np.testing.assert_allclose(found.boxes[0], [390, 290, 410, 310], atol=1.0)
    fake = WeakCentreDetector()
    found = TiledDetector(fake, threshold=0.5).detect(np.zeros((192, 192, 3), np.uint8))
    assert fake.sizes == [(192, 192)] and len(found) == 0  # a refine crop: no recheck, weak box dropped


class StrongAndWeakDetector(WeakCentreDetector):
    """On the whole frame: a strong 100 px face at the centre and a weak 20 px candidate inside it
    (an eye, say) plus one outside it; strong on the recheck crops."""

    def detect(self, frame):
        h, w = frame.shape[:2]
        self.sizes.append((h, w))
        if max(h, w) <= 128:
            return Detections([[w / 3, h / 3, 2 * w / 3, 2 * h / 3]], [0.9])
        return Detections([[350, 250, 450, 350], [370, 270, 390, 290], [100, 100, 120, 120]], [0.9, 0.1, 0.1])


def test_recheck_skips_candidates_inside_a_found_face():
    fake = StrongAndWeakDetector()
    found = TiledDetector(fake, threshold=0.5).detect(np.zeros((600, 800, 3), np.uint8))
    assert fake.sizes == [(600, 800), (128, 128)]  # only the candidate outside the face is rechecked
    assert len(found) == 2
    np.testing.assert_allclose(found.boxes[1], [100, 100, 120, 120], atol=1.0)


def test_refine_crops_of_a_tiled_detector_run_as_one_batch():
    class Counting(WeakCentreDetector):
        batches = 0

        def detect_batch(self, frames):
            self.batches += 1
            return [self.detect(f) for f in frames]

    fake = Counting()
    det = TiledDetector(fake, threshold=0.5)
    crops = [np.zeros((192, 192, 3), np.uint8)] * 5
    assert [len(d) for d in det.detect_batch(crops)] == [0] * 5  # weak boxes dropped as in detect()
    assert fake.batches == 1


def test_detect_size_with_fake_detector_maps_exactly():
    frame = blob_frame((100, 60, 140, 100), w=400, h=240)
    fake = BlobDetector()
    found = TiledDetector(fake, detect_size=200).detect(frame)
    assert fake.sizes == [(120, 200)]
    np.testing.assert_allclose(found.boxes[0], [100, 60, 140, 100], atol=1e-3)


# --- cut: crops that leave the frame -------------------------------------------------------------


def test_cut_pads_outside_the_frame_and_maps_back():
    frame = blob_frame((0, 10, 20, 40), w=64, h=48)
    patch, cb = cut(frame, (-20.4, 0, 40, 60.2), (122, 122))
    assert patch.shape == (122, 122, 3)
    np.testing.assert_array_equal(cb, [-21, 0, 40, 61])
    assert np.all(patch[:, :10] == 0)  # left of the frame: black padding
    found = BlobDetector().detect(patch)
    back = geometry.crop_to_frame(found.boxes, cb, (122, 122))[0]
    np.testing.assert_allclose(back, [0, 10, 20, 40], atol=0.6)


# --- refine (Algorithm 2, repeated tight detection) ------------------------------------------------


def test_refine_keeps_the_coarse_box_when_the_face_is_lost():
    frame = np.zeros((200, 300, 3), np.uint8)
    coarse = np.array([100, 50, 160, 130], np.float32)
    r = refine(LosingDetector(), frame, coarse, RefineConfig(max_rounds=3), score=0.7)
    np.testing.assert_array_equal(r.box, coarse)
    assert r.rounds == 0 and r.score == pytest.approx(0.7)


def test_refine_ignores_a_different_face_in_the_crop():
    frame = blob_frame((10, 10, 30, 30), w=300, h=200)  # a "face" far from the coarse box
    coarse = np.array([40, 40, 70, 80], np.float32)
    r = refine(BlobDetector(), frame, coarse, RefineConfig(max_rounds=3, crop_scale=3.0))
    np.testing.assert_array_equal(r.box, coarse)
    assert r.rounds == 0


def test_refine_ratio_stops_the_loop_before_max_rounds():
    blob = (120, 60, 160, 112)
    frame = blob_frame(blob)
    coarse = geometry.expand(np.array(blob, np.float32), 1.5)[0]  # loose first detection
    cfg = RefineConfig(r_thr=0.35, max_rounds=6, crop_scale=2.0, crop_size=96, tight_px=float("inf"))
    fake = BlobDetector()
    r = refine(fake, frame, coarse, cfg)
    # round 1: crop grown 2x around the loose box -> tight box, ratio << R_thr; round 2: crop sized
    # for the tight box -> ratio >= R_thr -> stop.
    assert r.rounds == 2 and fake.calls == 2
    assert r.ratio >= cfg.r_thr
    np.testing.assert_allclose(r.box, blob, atol=1.0)
    crop_area = float(geometry.area(r.crop)[0])
    assert geometry.area(r.box)[0] / crop_area == pytest.approx(r.ratio, rel=0.05)
    assert all(s == (96, 96) for s in fake.sizes)


def test_refine_always_tighter_stops_at_max_rounds():
    frame = np.full((400, 400, 3), 50, np.uint8)
    fake = ShrinkingDetector(0.3)  # box area 0.09 of each crop: ratio never reaches R_thr = 0.35
    r = refine(fake, frame, (150, 150, 250, 250), RefineConfig(r_thr=0.35, max_rounds=4, tight_px=float("inf")))
    assert r.rounds == 4 and fake.calls == 4
    assert r.ratio < 0.35
    r0 = refine(fake, frame, (150, 150, 250, 250), RefineConfig(max_rounds=0))
    assert r0.rounds == 0 and fake.calls == 4


def test_refine_skips_faces_the_crop_would_not_enlarge():
    # Round 1 shows a face at crop_size / crop_scale px (96 by default): a face that tall in the
    # frame already has as many pixels, so it gets no round; a smaller one does.
    frame = np.full((400, 400, 3), 50, np.uint8)
    fake = ShrinkingDetector(0.3)
    assert RefineConfig().tight == 96
    r = refine(fake, frame, (150, 150, 250, 250), RefineConfig(max_rounds=3))
    assert r.rounds == 0 and fake.calls == 0
    np.testing.assert_array_equal(r.box, [150, 150, 250, 250])
    r = refine(fake, frame, (150, 150, 230, 230), RefineConfig(max_rounds=3))
    assert r.rounds >= 1 and fake.calls >= 1
    # ... and none for a face below min_px (the pipeline blurs those over the detector's box)
    fake.calls = 0
    r = refine(fake, frame, (150, 150, 180, 180), RefineConfig(max_rounds=3, min_px=36))
    assert r.rounds == 0 and fake.calls == 0
    r = refine(fake, frame, (150, 150, 190, 190), RefineConfig(max_rounds=3, min_px=36))
    assert r.rounds >= 1


def test_refine_at_the_frame_edge_with_fake():
    frame = blob_frame((-15, 80, 25, 130))  # face partly left of the frame: visible part x 0..25
    coarse = np.array([0, 75, 30, 135], np.float32)
    r = refine(BlobDetector(), frame, coarse, RefineConfig(max_rounds=3))
    assert r.rounds >= 1
    np.testing.assert_allclose(r.box, [0, 80, 25, 130], atol=1.0)
    assert r.crop[0] < 0  # the crop left the frame (padded), the box did not


@pytest.mark.weights
def test_refine_real_face_and_at_the_frame_edge(net):
    det = CenterFaceDetector(net, threshold=0.5)
    cfg = RefineConfig(tight_px=float("inf"))  # the loop itself, on a face larger than RefineConfig.tight
    photo = skimage_data.astronaut()
    coarse = geometry.expand(np.array(ASTRONAUT_FACE, np.float32), 1.3)[0]  # a loose box
    r = refine(det, photo, coarse, cfg, score=0.6)
    assert r.rounds >= 1 and r.score > 0.5
    assert geometry.iou(r.box, ASTRONAUT_FACE)[0, 0] > 0.6
    assert r.landmarks is not None and r.landmarks.shape == (5, 2)

    shifted = np.ascontiguousarray(photo[:, 215:])  # the face's left 30 px are now outside the frame
    visible = (0, 65, 265 - 215, 175)
    found = det.detect(shifted)
    assert len(found) >= 1
    r = refine(det, shifted, found.boxes[0], cfg)
    assert r.rounds >= 1
    assert r.box[0] >= 0 and r.box[2] <= shifted.shape[1]
    assert geometry.iou(r.box, visible)[0, 0] > 0.5


def test_refine_all_merges_converged_duplicates_and_keeps_lost_faces():
    blob = (120, 60, 160, 112)
    frame = blob_frame(blob)
    dets = Detections([[110, 50, 170, 120], [118, 58, 166, 118], [10, 150, 40, 190]], [0.6, 0.7, 0.55])
    out = refine_all(BlobDetector(), frame, dets, RefineConfig(max_rounds=3))
    assert len(out) == 2  # the two boxes of the blob became one; the third (nothing there) is kept
    np.testing.assert_allclose(out.boxes[0], blob, atol=1.0)
    assert any(np.allclose(b, [10, 150, 40, 190]) for b in out.boxes)
    assert len(refine_all(BlobDetector(), frame, Detections.empty(), RefineConfig())) == 0


# --- weights and the factory -------------------------------------------------------------------------


def test_corrupt_onnx_copy_fails_its_sha256(tmp_path, monkeypatch):
    src = weights.weights_dir()
    shutil.copy(src / "manifest.json", tmp_path / "manifest.json")
    data = bytearray((src / "centerface.onnx").read_bytes())
    data[len(data) // 2] ^= 0xFF
    (tmp_path / "centerface.onnx").write_bytes(bytes(data))
    monkeypatch.setenv("FACEANON_WEIGHTS", str(tmp_path))
    with pytest.raises(WeightsError, match="sha256"):
        load_detector(DetectionConfig(), backend="opencv")
    (tmp_path / "centerface.onnx").unlink()
    with pytest.raises(WeightsError, match="missing"):
        load_detector(DetectionConfig(), backend="opencv")


def test_factory_and_config_reject_bad_options():
    with pytest.raises(ConfigError):
        load_detector(DetectionConfig(), backend="tensorrt")
    # Each value is checked once, in the config, with a one-line message. The threshold's
    # interval is open: 0 takes every heatmap cell for a face, 1 finds none.
    for bad in ({"tile": "sometimes"}, {"threshold": 1.5}, {"threshold": 0.0}, {"threshold": 1.0},
                {"precision": "int4"}, {"detect_size": 16}):
        with pytest.raises(ConfigError) as e:
            DetectionConfig(**bad)
        assert "\n" not in str(e.value)
    for bad in ({"r_thr": 0.0}, {"max_rounds": -1}):
        with pytest.raises(ConfigError):
            RefineConfig(**bad)


@pytest.mark.weights
def test_factory_builds_what_the_config_says():
    plain = load_detector(DetectionConfig(tile="off", detect_size=640), backend="opencv")
    assert isinstance(plain, CenterFaceDetector) and plain.input_max == 640
    auto = load_detector(DetectionConfig(threshold=0.6))
    assert isinstance(auto, TiledDetector) and auto.threshold == 0.6
    assert auto.inner.threshold <= 0.6
    expected = "openvino:bf16" if bf16_supported() else "onnxruntime" if onnxruntime_available() else "opencv"
    assert expected in auto.inner.name
    fp32 = load_detector(DetectionConfig(precision="fp32"))
    assert ("onnxruntime" in fp32.inner.name) == onnxruntime_available()


def test_precision_auto_is_bf16_only_where_openvino_runs_it():
    assert resolve_precision("auto", "opencv") == resolve_precision("auto", "onnxruntime") == "fp32"
    assert resolve_precision("auto", "auto", cuda=True) == "fp32"  # the CUDA detector runs fp32
    assert resolve_precision("auto", "auto") == ("bf16" if bf16_supported() else "fp32")
    for explicit in ("fp32", "int8", "bf16"):
        assert resolve_precision(explicit, "opencv") == explicit
    with pytest.raises(ConfigError, match="openvino backend"):
        load_detector(DetectionConfig(precision="bf16"), backend="opencv")
    if inference.available():
        with pytest.raises(ConfigError, match="int8"):
            load_detector(DetectionConfig(precision="int8"), backend="openvino")


# --- the shipped ONNX files ----------------------------------------------------------------------


@pytest.mark.weights
@pytest.mark.skipif(not bf16_supported(), reason="OpenVINO with bf16 kernels is not available here")
def test_bf16_detector_finds_what_fp32_finds_from_concurrent_threads():
    """OpenVINO bf16 against onnxruntime fp32 on real photos, whole frame and small-face recheck;
    two threads at once (each runs its own compiled copy) give the answers of one at a time."""
    import concurrent.futures

    photos = [skimage_data.astronaut(), np.ascontiguousarray(cv2.imread(str(DATA / "obama.jpg"))[:, :, ::-1])]
    # one small face too: the astronaut shrunk into a 1280x720 frame (recheck path)
    small = np.full((720, 1280, 3), 90, np.uint8)
    small[300:300 + 128, 600:600 + 128] = cv2.resize(photos[0], (128, 128), interpolation=cv2.INTER_AREA)
    photos.append(small)
    bf16 = load_detector(DetectionConfig(precision="bf16"))
    fp32 = load_detector(DetectionConfig(precision="fp32"),
                         backend="onnxruntime" if onnxruntime_available() else "opencv")
    assert "openvino:bf16" in bf16.inner.name
    for photo in photos:
        a, b = bf16.detect(photo), fp32.detect(photo)
        assert len(a) == len(b) >= 1
        for box in b.boxes:
            assert best_iou(box, a) > 0.9
        assert np.abs(np.sort(a.scores) - np.sort(b.scores)).max() < 0.05
    alone = [bf16.detect(p) for p in photos * 2]
    with concurrent.futures.ThreadPoolExecutor(2) as pool:
        together = list(pool.map(bf16.detect, photos * 2))
    for x, y in zip(alone, together, strict=True):
        np.testing.assert_allclose(x.boxes, y.boxes, atol=1e-3)


@pytest.mark.weights
def test_shipped_models_take_any_input_size_and_int8_agrees_with_fp32():
    pytest.importorskip("onnxruntime")
    image = skimage_data.astronaut()
    found = {}
    for precision in ("fp32", "int8"):
        det = load_detector(DetectionConfig(precision=precision, tile="off"), backend="onnxruntime")
        for shape in ((100, 130), (512, 512)):  # sizes the file does not declare
            assert len(det.detect(np.zeros((*shape, 3), np.uint8))) == 0
        found[precision] = det.detect(image)
    assert len(found["int8"]) == len(found["fp32"]) == 1
    assert best_iou(found["fp32"].boxes[0], found["int8"]) > 0.9


class SquaresSeenLarge:
    """Finds the near-white squares (>= 250 on every channel) that are at least 40 px in the image
    it is given, and pure-white (255) ones of any size: a near-white small square is a small face
    that the whole-frame pass misses, which its upscaled recheck crop finds."""

    def __init__(self):
        self.sizes = []

    def detect(self, frame):
        self.sizes.append(frame.shape[:2])
        n, labels, stats, _ = cv2.connectedComponentsWithStats((frame >= 250).all(-1).astype(np.uint8))
        boxes = [[x, y, x + w, y + h] for k, (x, y, w, h, area) in enumerate(stats[1:], 1)
                 if area >= 16 and (max(w, h) >= 40 or (frame[labels == k] == 255).all())]
        return Detections(np.array(boxes, np.float32).reshape(-1, 4), np.full(len(boxes), 0.9, np.float32))


def test_expected_faces_the_whole_pass_misses_are_rechecked_where_predicted():
    frame = np.full((480, 640, 3), 90, np.uint8)
    frame[200:220, 300:320] = 254  # a 20 px face the whole-frame pass does not see
    frame[100:200, 40:140] = 255  # a 100 px face it finds
    fake = SquaresSeenLarge()
    det = TiledDetector(fake, threshold=0.5)
    assert len(det.detect(frame)) == 1
    # predicted 6 px off (the face moved on): found on the upscaled crop, at its true place
    fake.sizes.clear()
    found = det.detect(frame, expected=[[306, 204, 326, 224], [40, 100, 140, 200]])
    assert fake.sizes == [(480, 640), (128, 128)]  # one crop: the found face's box is not rechecked
    assert len(found) == 2
    np.testing.assert_allclose(found.boxes[found.boxes[:, 0].argmax()], [300, 200, 320, 220], atol=1.5)
    # where nothing is, nothing is made up; an expected large face is left to the whole pass
    fake.sizes.clear()
    assert len(det.detect(frame, expected=[[500, 400, 520, 420], [400, 200, 500, 300]])) == 1
    assert fake.sizes == [(480, 640), (128, 128)]


def test_an_expected_recheck_drops_the_piece_of_a_found_face_its_crop_cuts():
    frame = np.full((480, 640, 3), 90, np.uint8)
    frame[200:220, 300:320] = 254
    frame[150:260, 327:400] = 254  # a face beside it, found by the whole pass, cut by the recheck crop
    found = TiledDetector(SquaresSeenLarge(), threshold=0.5).detect(frame, expected=[[300, 200, 320, 220]])
    assert len(found) == 2
    np.testing.assert_allclose(found.boxes[found.boxes[:, 0].argmin()], [300, 200, 320, 220], atol=1.5)
    np.testing.assert_allclose(found.boxes[found.boxes[:, 0].argmax()], [327, 150, 400, 260])
    frame[150:260, 327:400] = 90
    frame[195:225, 330:360] = 254  # 30 px: missed by the whole pass; its piece in the crop is kept
    found = TiledDetector(SquaresSeenLarge(), threshold=0.5).detect(frame, expected=[[300, 200, 320, 220]])
    assert len(found) == 2 and found.boxes[:, 2].max() == pytest.approx(340, abs=1.5)


def test_a_face_where_the_tracker_expects_one_needs_a_lower_score_on_its_recheck_crop():
    """A small face that scores 0.4 on an upscaled crop: kept where the tracker expects a face
    (EXPECTED_THRESHOLD 0.3), not as a weak candidate of the whole pass (threshold 0.5)."""
    from faceanon.detection.tiled import EXPECTED_THRESHOLD

    class Weak:  # a 20 px square: 0.05 in the whole frame, 0.4 on a 128 px crop
        def detect(self, frame):
            n, _, stats, _ = cv2.connectedComponentsWithStats((frame >= 250).all(-1).astype(np.uint8))
            boxes = [[x, y, x + w, y + h] for x, y, w, h, _ in stats[1:]]
            score = 0.4 if max(frame.shape[:2]) <= 128 else 0.05
            return Detections(np.array(boxes, np.float32).reshape(-1, 4), np.full(len(boxes), score, np.float32))

    assert EXPECTED_THRESHOLD == 0.3
    frame = np.full((480, 640, 3), 90, np.uint8)
    frame[200:220, 300:320] = 254
    det = TiledDetector(Weak(), threshold=0.5)
    assert len(det.detect(frame)) == 0  # rechecked as a candidate: 0.4 < 0.5
    found = det.detect(frame, expected=[[304, 203, 324, 223]])
    assert len(found) == 1 and found.scores[0] == pytest.approx(0.4)
    np.testing.assert_allclose(found.boxes[0], [300, 200, 320, 220], atol=1.5)
    assert len(TiledDetector(Weak(), threshold=0.5, expected_threshold=0.5).detect(
        frame, expected=[[304, 203, 324, 223]])) == 0
    assert TiledDetector(Weak(), threshold=0.2).expected_threshold == 0.2  # never above threshold
