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


# --- frames between detected ones (TrackingConfig.detect_every) ------------------------------------


def contains(outer, inner):
    return outer[0] <= inner[0] and outer[1] <= inner[1] and outer[2] >= inner[2] and outer[3] >= inner[3]


def test_bridge_joins_a_face_seen_on_both_sides_over_its_path():
    from faceanon.tracking import bridge

    out = bridge(det([100, 100, 140, 140]), det([112, 104, 152, 144]), gap=2, grow=0.1)
    assert len(out.boxes) == 1
    # contains both boxes (so any straight path between them), each side out by 0.1 x 40 px
    np.testing.assert_allclose(out.boxes[0], [96, 96, 156, 148])


def test_bridge_keeps_faces_seen_on_one_side_only_and_grows_with_the_gap():
    from faceanon.tracking import bridge

    before = det([10, 10, 30, 30], [200, 50, 260, 110])  # the first one leaves view
    after = det([204, 52, 264, 112], [400, 300, 440, 340])  # the second one came into view
    out = bridge(before, after, gap=3, grow=0.1)
    assert len(out.boxes) == 3
    for box in (before.boxes[0], after.boxes[1], [200, 50, 264, 112]):
        assert any(contains(b, box) for b in out.boxes)
    lone = next(b for b in out.boxes if b[0] < 100)
    np.testing.assert_allclose(lone, [10 - 4, 10 - 4, 30 + 4, 30 + 4])  # 2 frames x 0.1 x 20 px
    assert len(bridge(Detections.empty(), Detections.empty(), 2, 0.1).boxes) == 0


def test_bridge_never_pairs_faces_far_apart_or_of_very_different_size():
    from faceanon.tracking import bridge

    out = bridge(det([0, 0, 40, 40]), det([100, 0, 140, 40], [5, 0, 105, 100]), gap=2, grow=0.0)
    assert len(out.boxes) == 3  # nothing matched: all three kept as they are
    np.testing.assert_allclose(sorted(out.boxes.tolist()), sorted([[0, 0, 40, 40], [100, 0, 140, 40],
                                                                   [5, 0, 105, 100]]))


def test_still_camera_reads_the_pictures_shift_and_tells_cuts():
    import cv2

    from faceanon.tracking import StillCamera

    def scene(seed):  # a room of coloured boxes
        rng = np.random.default_rng(seed)
        img = np.full((240, 320, 3), 90, np.uint8)
        for _ in range(40):
            x, y, w, h = (int(v) for v in rng.integers(0, 200, 4))
            cv2.rectangle(img, (x, y), (x + w // 3, y + h // 3), [int(c) for c in rng.integers(0, 255, 3)], -1)
        return img

    cam = StillCamera()
    assert cam.shift(scene(0)) is None  # nothing to compare with yet
    moved = scene(0)
    moved[100:130, 100:130] = 255  # a face moving in a still picture
    assert np.hypot(*cam.shift(moved)) <= cam.max_shift
    shaken = np.roll(moved, (0, 6), axis=(0, 1))  # the whole picture 6 px to the right
    np.testing.assert_allclose(cam.shift(shaken), [6, 0], atol=0.6)
    assert np.hypot(*cam.shift(shaken)) <= cam.max_shift
    assert cam.shift(scene(1)) is None  # a cut
    # what was at p is at p + shift; a move beyond max_follow is None
    cam = StillCamera()
    assert cam.shift(scene(0)) is None
    np.testing.assert_allclose(cam.shift(np.roll(scene(0), (-3, 6), axis=(0, 1))), [6, -3], atol=0.6)
    assert cam.shift(scene(1)) is None
    assert cam.shift(np.roll(scene(1), (0, 40), axis=(0, 1))) is None  # 40 px > 0.03 x 320


def test_moved_and_joined_boxes():
    from faceanon.tracking import MOVE_SLACK, joined, moved

    faces = det([10, 10, 40, 40], [100, 100, 120, 120])
    assert moved(faces, (0, 0)) is faces
    m = 2.0 + MOVE_SLACK * 5.0  # the reading's slack grows with the move
    np.testing.assert_allclose(moved(faces, (3, -4)).boxes[0], [13 - m, 6 - m, 43 + m, 36 + m], rtol=1e-6)
    # the same faces covered two ways become one box each; a face only one covering has stays
    out = joined(faces, det([14, 12, 44, 42], [300, 300, 320, 320]))
    np.testing.assert_allclose(out.boxes, [[10, 10, 44, 42], [100, 100, 120, 120], [300, 300, 320, 320]])
    assert joined(det(), faces) is faces and joined(faces, det()) is faces


def test_updates_several_frames_apart_keep_velocity_and_hold_per_frame():
    t = Tracker(TrackingConfig(hold_frames=4, smoothing=0.0, hold_grow=0.0))
    t.update(det([100, 100, 140, 140]), (640, 480))
    t.update(det([112, 100, 152, 140]), (640, 480), frames=2)  # 6 px per frame
    assert t.tracks[0].velocity[0] == 6
    held = t.update(Detections.empty(), (640, 480), frames=2)
    assert held[0].held  # two frames on at 6 px per frame, and (fail closed) where it was seen
    np.testing.assert_array_equal(held[0].box, [112, 100, 164, 140])
    assert len(t.update(Detections.empty(), (640, 480), frames=2)) == 1  # 4 frames missed: still held
    assert t.update(Detections.empty(), (640, 480), frames=2) == []  # 6 > hold_frames


def test_bridge_hardly_grows_a_still_face():
    """A still face's joined box stays its box: the blur between does not pulse."""
    from faceanon.tracking import bridge

    out = bridge(det([100, 100, 150, 150]), det([101, 100, 151, 150]), gap=2, grow=0.1)
    m = 0.5  # its speed, 0.5 px per frame, far below 0.1 x 50
    np.testing.assert_allclose(out.boxes[0], [100 - m, 100 - m, 151 + m, 150 + m], atol=1e-4)


def test_bridge_pairs_a_small_face_that_moves_far_for_its_size():
    from faceanon.tracking import bridge

    # a 20-px face, 18 px per frame: the face between lies halfway, covered only by the joined box
    out = bridge(det([0, 100, 20, 120]), det([36, 100, 56, 120]), gap=2, grow=0.1)
    assert len(out.boxes) == 1 and contains(out.boxes[0], [18, 100, 38, 120])


def test_expected_boxes_follow_each_tracks_motion():
    t = Tracker(TrackingConfig())
    assert t.expected(3).shape == (0, 4)
    t.update(Detections(np.array([[10, 10, 30, 30]], np.float32), np.array([0.9], np.float32)))
    t.update(Detections(np.array([[14, 11, 34, 31]], np.float32), np.array([0.9], np.float32)))
    np.testing.assert_allclose(t.expected(1), [[18, 12, 38, 32]])
    np.testing.assert_allclose(t.expected(3), [[26, 14, 46, 34]])
    t.update(Detections.empty())  # held: still expected, moved on
    assert len(t.expected(1)) == 1


def test_a_small_fast_face_across_a_gap_keeps_its_track_and_velocity():
    # 15 x 20 px, 3.4 px per frame, detected every 3rd frame: IoU 0.2 with its track's still box
    t = Tracker(TrackingConfig(hold_frames=8, smoothing=0.0))
    box = np.array([542, 156, 557, 176], np.float32)
    for k in range(4):
        t.update(det(box - [10.2 * k, 0, 10.2 * k, 0]), (1280, 720), frames=3)
    assert len(t.tracks) == 1 and t.tracks[0].hits == 4
    np.testing.assert_allclose(t.tracks[0].velocity, [-3.4, 0, -3.4, 0], atol=1e-4)
    np.testing.assert_allclose(t.expected(3)[0], box - [40.8, 0, 40.8, 0], atol=1e-3)
    # consecutive frames, or a track that already has a velocity, stay with IoU alone (a shaking
    # camera's jumps would become velocities)
    t = Tracker(TrackingConfig(smoothing=0.0))
    t.update(det(box), (1280, 720))
    t.update(det(box - [10.2, 0, 10.2, 0]), (1280, 720))
    assert len(t.tracks) == 2
    t = Tracker(TrackingConfig(smoothing=0.0))
    for dx in (0, 2, 4):
        t.update(det(box + [dx, 0, dx, 0]), (1280, 720))
    t.update(det(box - [10, 0, 10, 0]), (1280, 720), frames=2)  # against its motion: a new face
    assert len(t.tracks) == 2 and t.tracks[0].misses == 2


def test_a_held_face_is_covered_where_it_was_seen_too():
    # a shaking camera: the face's last move was the camera's jump, not its own
    t = Tracker(TrackingConfig(hold_frames=4, smoothing=0.0, hold_grow=0.0, hold_speed=1.0))
    t.update(det([100, 100, 120, 120]), (640, 480))
    t.update(det([106, 100, 126, 120]), (640, 480))
    held = t.update(Detections.empty(), (640, 480))[0]
    assert held.held
    np.testing.assert_array_equal(held.box, [106, 100, 132, 120])


def test_a_track_continued_by_distance_is_still_held_where_it_was():
    """Two small faces side by side: A found once, then missed while B, new, is found next to it.
    The distance rule continues A's track to B, and A stays held where it was (fail closed)."""
    t = Tracker(TrackingConfig(hold_frames=8, smoothing=0.0, hold_grow=0.0))
    a = [500, 160, 515, 180]
    b = [520, 160, 535, 180]  # 20 px away: IoU 0 with A's still box, within reach at a 3-frame gap
    t.update(det(a), (1280, 720))
    out = t.update(det(b), (1280, 720), frames=3)
    held = [o for o in out if o.held]
    assert len(held) == 1 and len(out) == 2
    np.testing.assert_array_equal(held[0].box, a)
    assert len({o.track_id for o in out}) == 2


def test_tracks_follow_the_pictures_shift_and_keep_the_faces_own_velocity():
    """A face still in the scene under a shaking camera: with the picture's shift given, its
    velocity stays its own (zero), and its expected box, its held box and where it was last seen
    all move with the picture."""
    t = Tracker(TrackingConfig(smoothing=0.0, hold_grow=0.0))
    t.update(det([100, 100, 120, 120]), (640, 480))
    t.update(det([112, 100, 132, 120]), (640, 480), shift=(12, 0))  # the camera jumped: not the face
    np.testing.assert_allclose(t.tracks[0].velocity, 0, atol=1e-6)
    np.testing.assert_allclose(t.expected(1, shift=(-7, 3)), [[105, 103, 125, 123]])
    np.testing.assert_allclose(t.expected(1), [[112, 100, 132, 120]])  # no shift given: no move
    held = t.update(Detections.empty(), (640, 480), shift=(-7, 3))[0]
    assert held.held
    np.testing.assert_allclose(held.box, [105, 103, 125, 123])
    np.testing.assert_allclose(t.tracks[0].seen, [105, 103, 125, 123])
    # found again after the hold, 3 frames on: its velocity is from where it was last seen
    t.update(Detections.empty(), (640, 480))
    t.update(det([111, 103, 131, 123]), (640, 480))
    np.testing.assert_allclose(t.tracks[0].velocity, [2, 0, 2, 0], atol=1e-5)



def test_tween_places_tracked_faces_between_detections_and_fails_closed():
    """synth's frames between: a slow face is placed on its track at the share step / gap of its
    move; a fast one and a small one get a box covering their path, blurred but on their tracks;
    one that came into view gets a grown box and no track; a track not found after is held, grown."""
    from faceanon.tracking import TWEEN_SPEED, Tracked, tween

    slow, fast, small, lost = ([10, 10, 70, 80], [100, 10, 160, 80], [200, 10, 220, 30], [10, 120, 70, 190])
    before = [Tracked(np.array(b, np.float32), k, 0.9, False) for k, b in enumerate([slow, fast, small, lost])]
    raw = {tr.track_id: tr.box.copy() for tr in before}
    move = 0.9 * TWEEN_SPEED * 70 * 2  # over two frames, just under the limit
    after = Detections(np.array([[10 + move, 10, 70 + move, 80], [100 + 30, 10, 160 + 30, 80], [203, 10, 223, 30],
                                 [250, 150, 300, 210]], np.float32), np.full(4, 0.8, np.float32))
    out = tween(before, raw, after, 1, 2, grow=0.1, min_px=48)
    by_id = {tr.track_id: tr for tr in out}
    assert set(by_id) == {-1, 0, 1, 2, 3} and len(out) == 5
    np.testing.assert_allclose(by_id[0].box, [10 + move / 2, 10, 70 + move / 2, 80], atol=1e-4)
    assert [by_id[k].blur for k in range(4)] == [False, True, True, False]
    assert not by_id[0].held and by_id[3].held
    held = by_id[3].box
    assert held[0] < 10 and held[2] > 70 and held[1] < 120 and held[3] > 190

    def covers(box, b):
        return box[0] <= b[0] and box[1] <= b[1] and box[2] >= b[2] and box[3] >= b[3]

    assert covers(by_id[1].box, fast) and covers(by_id[1].box, after.boxes[1])
    assert covers(by_id[2].box, small) and covers(by_id[2].box, after.boxes[2])
    assert covers(by_id[-1].box, after.boxes[3]) and not covers(after.boxes[3], by_id[-1].box)
