import numpy as np

from faceanon.config import TrackingConfig
from faceanon.tracking import Tracker
from faceanon.types import Detections


def det(*boxes):
    return Detections(np.array(boxes, np.float32).reshape(-1, 4), np.full(len(boxes), 0.9, np.float32))


def test_hold_keeps_face_for_hold_frames_then_drops():
    t = Tracker(TrackingConfig(hold_frames=3))
    assert len(t.update(det([10, 10, 50, 50]))) == 1
    for _ in range(3):
        out = t.update(Detections.empty())
        assert len(out) == 1 and out[0].held
    assert t.update(Detections.empty()) == []


def test_held_box_still_covers_last_detection():
    t = Tracker(TrackingConfig(hold_frames=2, smoothing=0.5))
    t.update(det([10, 10, 50, 50]))
    held = t.update(Detections.empty())[0].box
    assert held[0] <= 10 and held[1] <= 10 and held[2] >= 50 and held[3] >= 50


def test_reported_box_contains_current_detection_when_moving():
    t = Tracker(TrackingConfig(smoothing=0.8))
    for x in range(0, 60, 6):
        raw = [x, 10, x + 40, 50]
        out = t.update(det(raw))
        assert len(out) == 1
        b = out[0].box
        assert b[0] <= raw[0] and b[2] >= raw[2] and b[1] <= raw[1] and b[3] >= raw[3]
        assert out[0].track_id == 0


def test_two_faces_get_two_tracks_and_ids_persist():
    t = Tracker()
    a = t.update(det([0, 0, 20, 20], [100, 100, 130, 130]))
    b = t.update(det([101, 101, 131, 131], [1, 1, 21, 21]))
    assert sorted(o.track_id for o in a) == sorted(o.track_id for o in b) == [0, 1]


def test_reset_forgets():
    t = Tracker()
    t.update(det([0, 0, 20, 20]))
    t.reset()
    assert t.update(Detections.empty()) == []
