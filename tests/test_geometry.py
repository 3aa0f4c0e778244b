import numpy as np
import pytest

from faceanon import geometry as g


def test_expand_square_keep_centre():
    b = g.expand([10, 20, 30, 60], 2.0)[0]
    np.testing.assert_allclose(b, [0, 0, 40, 80])
    s = g.square([10, 20, 30, 60])[0]
    np.testing.assert_allclose(s, [0, 20, 40, 60])


def test_iou_known_values():
    assert g.iou([0, 0, 10, 10], [0, 0, 10, 10])[0, 0] == pytest.approx(1.0)
    assert g.iou([0, 0, 10, 10], [5, 0, 15, 10])[0, 0] == pytest.approx(50 / 150)
    assert g.iou([0, 0, 10, 10], [20, 20, 30, 30])[0, 0] == 0.0
    assert g.iou(np.zeros((0, 4)), [0, 0, 1, 1]).shape == (0, 1)


def test_nms_keeps_best_of_overlapping():
    boxes = [[0, 0, 10, 10], [1, 1, 11, 11], [50, 50, 60, 60]]
    keep = g.nms(boxes, [0.5, 0.9, 0.3], 0.4)
    assert list(keep) == [1, 2]


def greedy_nms(boxes, scores, thr):
    """NMS by its definition, one iou() row per kept box: the reference for g.nms."""
    order = np.argsort(-np.asarray(scores, np.float32), kind="stable")
    keep = []
    while len(order):
        i, order = int(order[0]), order[1:]
        keep.append(i)
        order = order[g.iou(boxes[i], boxes[order])[0] <= thr]
    return keep


def test_nms_keeps_exactly_what_the_greedy_definition_keeps():
    """Crowded candidates (overlaps, ties, duplicates, zero-area boxes, up to a whole-frame pass's
    ~1200): the same boxes in the same order as the definition."""
    rng = np.random.default_rng(1)
    kept = 0
    for t in range(60):
        n = int(rng.integers(0, 1300 if t % 10 == 0 else 150))
        c, wh = rng.uniform(0, 600, (n, 2)), rng.uniform(0, 60, (n, 2))
        if t % 4 == 0:
            wh[: n // 3] = 0
        boxes = np.concatenate([c - wh / 2, c + wh / 2], 1).astype(np.float32)
        if t % 5 == 0:
            boxes = np.round(boxes / 8) * 8
        scores, thr = rng.random(n).round(2 if t % 3 == 0 else 6), float(rng.choice([0.0, 0.3, 0.4, 0.7]))
        got = g.nms(boxes, scores, thr)
        assert got.dtype == np.int64
        assert got.tolist() == greedy_nms(boxes, scores, thr), t
        kept += len(got)
    assert kept > 500  # the cases keep and suppress a lot


def test_crop_frame_round_trip():
    crop = [100, 50, 300, 250]
    boxes = np.array([[10, 20, 90, 120]], np.float32)
    back = g.frame_to_crop(g.crop_to_frame(boxes, crop, (64, 64)), crop, (64, 64))
    np.testing.assert_allclose(back, boxes, atol=1e-4)
    np.testing.assert_allclose(g.crop_to_frame([[0, 0, 64, 64]], crop, (64, 64))[0], crop)


def test_to_int_rounds_outward():
    assert g.to_int([1.2, 2.7, 3.1, 4.0]) == (1, 2, 4, 4)


def test_clip():
    np.testing.assert_allclose(g.clip([-5, -5, 50, 50], 40, 30)[0], [0, 0, 40, 30])


@pytest.mark.parametrize("w,h", [(1920, 1080), (640, 360), (100, 100)])
def test_tiles_cover_image_with_overlap(w, h):
    tiles = g.tiles(w, h, 640, 0.25)
    covered = np.zeros((h, w), bool)
    for x1, y1, x2, y2 in tiles:
        assert 0 <= x1 < x2 <= w and 0 <= y1 < y2 <= h
        covered[y1:y2, x1:x2] = True
    assert covered.all()


def test_eye_roll_is_the_eye_lines_clockwise_turn_on_screen():
    level = [[10, 20], [30, 20], [20, 30], [14, 40], [26, 40]]
    assert g.eye_roll(level) == pytest.approx(0.0)
    assert g.eye_roll([[10, 20], [30, 40]]) == pytest.approx(45.0)  # the image-right eye lower
    assert g.eye_roll([[10, 20], [30, 0]]) == pytest.approx(-45.0)
