"""Temporal consistency: associate faces across frames, smooth their boxes, and keep anonymizing a
face for a few frames after the detector loses it (fail-closed hold).

Boxes are float (x1, y1, x2, y2) frame px. The box a track reports always *contains* the current
detection (the smoothed box is unioned with the raw one), so smoothing can steady the replaced face
but never uncover part of it when the face moves.

The hold is bounded: a held box moves with the face's last centre velocity (at most
``hold_speed`` x its size per frame), still covers where the face was last seen (under a shaking
camera the last move was the picture's, not the face's: strict misses of the shake clip, detecting
every frame, 68 of 1440 without this, 8 with it), and grows by ``hold_grow`` of the face's size per
held frame up to ``hold_grow_max``, so it neither runs away nor swells; a frame's cost stays within a
fixed factor of what the faces in it cost when detected.

Tracks follow the camera: given the picture's shift since the last update (``Tracker.update``'s
``shift``, :class:`StillCamera`), velocities are the faces' own, relative to the picture, and every
track (its expected box, its held box, where it was last seen) moves with the picture. A face found
again after a hold takes its velocity from where it was last seen, not from where the hold guessed
it to be. Faces outside the boxes anonymized (``bench_misses.py``'s "outside", every 2nd frame):
on the shake clip 8 -> 1 of 1440, one frame at a time 8 -> 1 (the clip's one dlib leak, frames
38-40, gone); on two held-out seeds of the crowd and shake clips 357 -> 268 in all.

:func:`bridge` gives the faces of a frame that was not detected (``TrackingConfig.detect_every``)
from the detected frames on either side of it; :class:`StillCamera` reads how far the picture moved
between frames, so those faces can be moved with it (:func:`moved`), and says which frames cannot
be bridged (cuts, fast pans).
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from faceanon import geometry
from faceanon.config import TrackingConfig
from faceanon.types import Detections


@dataclass
class Track:
    id: int
    box: np.ndarray  # (4,) smoothed box
    velocity: np.ndarray  # (4,) per-frame change of the raw detection
    score: float
    raw: np.ndarray  # (4,) last raw detection (moved on with the face while held)
    seen: np.ndarray  # (4,) the last raw detection where it was found (not moved on)
    misses: int = 0  # frames since the last detection
    hits: int = 1


@dataclass(frozen=True)
class Tracked:
    """One region to anonymize in the current frame."""

    box: np.ndarray  # (4,) float32 frame px
    track_id: int  # -1: a region of a frame between detected ones (bridge)
    score: float
    held: bool  # True when the detector did not see this face in this frame
    blur: bool = False  # a frame between could not place this tracked face (tween): blurred, track kept


def _union(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.array([min(a[0], b[0]), min(a[1], b[1]), max(a[2], b[2]), max(a[3], b[3])], np.float32)


def _hold_shift(velocity: np.ndarray, raw: np.ndarray, max_speed: float) -> np.ndarray:
    """(4,) per-frame translation of a held box: the centre's last velocity, each axis limited to
    ``max_speed`` x the box's size on that axis (no size change)."""
    v = np.array([velocity[0] + velocity[2], velocity[1] + velocity[3]], np.float32) / 2
    size = np.array([raw[2] - raw[0], raw[3] - raw[1]], np.float32)
    v = np.clip(v, -max_speed * size, max_speed * size)
    return np.concatenate([v, v]).astype(np.float32)


def _picture(shift) -> np.ndarray:
    """(4,) float32 box offset for the picture's move ``shift`` = (dx, dy) (None: none)."""
    if shift is None:
        return np.zeros(4, np.float32)
    d = np.asarray(shift, np.float32).reshape(2)
    return np.concatenate([d, d])


def _apart(a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(len(a), len(b)) distances of the boxes' centres (the larger axis) in units of the larger
    box's size, and the ratios of their heights (>= 1)."""
    ax, ay, aw, ah = geometry.center_size(a)
    bx, by, bw, bh = geometry.center_size(b)
    size = np.maximum(np.maximum(aw, ah)[:, None], np.maximum(bw, bh)[None, :])
    dist = np.maximum(np.abs(ax[:, None] - bx[None, :]), np.abs(ay[:, None] - by[None, :])) / np.maximum(size, 1e-6)
    ratio = np.maximum(ah[:, None], bh[None, :]) / np.maximum(np.minimum(ah[:, None], bh[None, :]), 1e-6)
    return dist, ratio


BRIDGE_MATCH = 2.0
"""bridge: a face before and one after are the same when their centres lie within this share of the
larger one's size of each other, times the frames between them (``gap`` - 1), and their heights
within a factor 2 (a wrong match only makes the bridged box larger: it contains both). A small face
can move far for its size: on the crowd clip at 4x speed, 0.5 left 69 face-frames of 1440
uncovered, 2.0 60 (every frame: 54); the three other clips measured the same at both."""


def bridge(before: Detections, after: Detections, gap: int, grow: float) -> Detections:
    """The faces of a frame between two detected frames ``gap`` frames apart (``before`` and
    ``after``), for a frame that is not detected itself. Fail closed: a face found on either side is
    anonymized in the frames between.

    A face found on both sides gets the box that contains both of its boxes: it covers the face
    anywhere on a straight path from one to the other. For motion off that path each side moves out,
    per frame between (``gap`` - 1), by the face's own speed (its centre's larger axis change per
    frame), at most ``grow`` x its size: a still face's box does not grow, so its blur does not pulse
    from frame to frame (with 10 % of the size instead, a bridged frame's blur covered 19 % more
    pixels than a detected one's on a near-still crowd clip). A face found on one side only (it
    came into view, left it, or one pass missed it) gets its own box, grown by ``grow`` x its size
    per side and frame between (its motion is not known). Scores are the larger of the two;
    landmarks are dropped (no one frame's landmarks fit the box that contains both)."""
    a, b = before.boxes, after.boxes
    pairs: list[tuple[int, int]] = []
    if len(a) and len(b):
        dist, ratio = _apart(a, b)
        ok = (dist <= BRIDGE_MATCH * (gap - 1)) & (ratio <= 2.0)
        for i, j in sorted(zip(*np.nonzero(ok)), key=lambda ij: dist[ij]):
            if all(i != p and j != q for p, q in pairs):
                pairs.append((int(i), int(j)))
    boxes, margins, scores = [], [], []  # margins: px per side and frame of the gap
    for i, j in pairs:
        size = np.maximum(a[i, 2:] - a[i, :2], b[j, 2:] - b[j, :2])  # (w, h) of the face
        # per frame: how far the face's centre moved (a turn off the path is at most that), capped
        speed = np.abs((b[j, :2] + b[j, 2:]) - (a[i, :2] + a[i, 2:])).max() / (2 * gap)
        boxes.append(_union(a[i], b[j]))
        margins.append(np.minimum(grow * size, speed))
        scores.append(max(before.scores[i], after.scores[j]))
    for dets, side in ((before, {p for p, _ in pairs}), (after, {q for _, q in pairs})):
        for k in sorted(set(range(len(dets.boxes))) - side):
            box = dets.boxes[k]
            boxes.append(box)
            margins.append(grow * (box[2:] - box[:2]))  # seen once: its motion is not known
            scores.append(dets.scores[k])
    if not boxes:
        return Detections(np.zeros((0, 4), np.float32), np.zeros(0, np.float32))
    m = (gap - 1) * np.stack(margins).astype(np.float32)
    return Detections(np.stack(boxes) + np.concatenate([-m, m], 1), np.array(scores, np.float32))


TWEEN_SPEED = 0.06
"""tween: a face whose centre moves faster than this share of its height per frame between the two
detected frames, or whose height changes by more than this share per frame, is not placed between
them: its frame between covers its whole path (:func:`bridge`'s box) and is blurred. Linear motion
is placed exactly; a face that turns back at the frame between is off the midpoint by up to half a
frame's move, here at most 3 % of its height, inside the margin the tracked box already has (it
contains both the smoothed and the raw detection). :func:`faceanon.pipeline.run` also detects
every frame while a tracked face moves this fast."""


def tween(before: list[Tracked], raw: dict[int, np.ndarray], after: Detections, step: int, gap: int,
          grow: float, min_px: float = 0.0) -> list[Tracked]:
    """The tracked faces of a frame ``step`` frames after a detected frame and ``gap`` - ``step``
    before the next one (synth mode, :func:`faceanon.pipeline.run`), so that each face keeps its
    track (its new identity and drawing) between detections. ``before``: the regions anonymized in
    the detected frame before; ``raw``: their tracks' raw detections there (track id -> box);
    ``after``: the faces the next detected frame finds, in this frame's picture.

    A track at least ``min_px`` tall matched to a face after (as :func:`bridge` matches: centres
    within :data:`BRIDGE_MATCH` x its size per frame between, heights within a factor 2) and moving
    at most :data:`TWEEN_SPEED` gets its box moved on by the share ``step / gap`` of its raw
    detection's change. Fail closed otherwise: a faster or smaller face gets the box containing both
    (grown as :func:`bridge` grows it), blurred (``blur``; it keeps its track, so its new identity
    comes back with its next detection), a track not found after keeps its box grown by ``grow`` x
    its size per side and frame (held: drawn as a held face is; blurred below ``min_px``), and a
    face found only after (it came into view) gets its box grown the same and no track (-1:
    blurred). Regions without a track before stay as they were."""
    known = [tr for tr in before if tr.track_id >= 0 and tr.track_id in raw]
    a = np.stack([raw[tr.track_id] for tr in known]).astype(np.float32) if known else np.zeros((0, 4), np.float32)
    b = after.boxes
    pairs: dict[int, int] = {}
    if len(a) and len(b):
        dist, ratio = _apart(a, b)
        ok = (dist <= BRIDGE_MATCH * (gap - 1)) & (ratio <= 2.0)
        for i, j in sorted(zip(*np.nonzero(ok)), key=lambda ij: dist[ij]):
            if int(i) not in pairs and int(j) not in pairs.values():
                pairs[int(i)] = int(j)
    out: list[Tracked] = []
    for i, tr in enumerate(known):
        size = a[i, 2:] - a[i, :2]
        big = size[1] >= min_px
        if i not in pairs:
            m = (gap - 1) * grow * size
            out.append(Tracked(tr.box + np.concatenate([-m, m]).astype(np.float32), tr.track_id, tr.score, True,
                               blur=not big))
            continue
        j = pairs[i]
        change = (b[j] - a[i]).astype(np.float32)
        centre = np.abs(change[:2] + change[2:]).max() / 2
        score = max(tr.score, float(after.scores[j]))
        if big and max(centre, abs(change[3] - change[1])) <= TWEEN_SPEED * size[1] * gap:
            out.append(Tracked((tr.box + change * (step / gap)).astype(np.float32), tr.track_id, score, tr.held))
        else:
            m = (gap - 1) * np.minimum(grow * size, centre / gap)
            out.append(Tracked(_union(tr.box, b[j]) + np.concatenate([-m, m]).astype(np.float32), tr.track_id, score,
                               False, blur=True))
    matched = set(pairs.values())
    for j in range(len(b)):
        if j not in matched:
            m = (gap - 1) * grow * (b[j, 2:] - b[j, :2])
            out.append(Tracked((b[j] + np.concatenate([-m, m])).astype(np.float32), -1, float(after.scores[j]), False))
    tweened = {id(tr) for tr in known}
    out.extend(Tracked(tr.box, -1, tr.score, tr.held) for tr in before if id(tr) not in tweened)
    return out


class StillCamera:
    """How far the whole picture moved since the previous frame fed in (:meth:`shift`): phase
    correlation of 1/4-scale greys, ~3 ms at 720p.

    A frame between two detected ones is bridged (:func:`bridge`) in its own picture's coordinates:
    the faces of the frames on either side are first moved by the picture's shift from there to
    here (:func:`moved`), so a panning or shaking camera, which moves every face at once, does not
    move them off the straight path that the bridge covers. A frame whose shift cannot be read is
    detected itself: a cut (response < ``min_response``; a cut scores ~0.05, a still 720p clip
    0.92-0.95) or a move of more than ``max_follow`` x the frame's longer side (fast pans blur,
    and the farther the move, the more a picture's depths move apart)."""

    def __init__(self, max_shift: float = 2.0, min_response: float = 0.5, scale: int = 4,
                 max_follow: float = 0.03):
        # max_shift: a move of at most this many px counts as none (run: a still camera)
        self.max_shift, self.min_response, self.scale = max_shift, min_response, scale
        self.max_follow = max_follow
        self._prev: np.ndarray | None = None
        self._window: np.ndarray | None = None

    def shift(self, frame: np.ndarray) -> np.ndarray | None:
        """(2,) float32 (dx, dy) in frame px: what was at p in the previous frame is at p + shift
        now; None when it cannot be read (the first frame, a cut, a move beyond ``max_follow``)."""
        h, w = frame.shape[:2]
        small = cv2.resize(cv2.cvtColor(frame, cv2.COLOR_RGB2GRAY), (max(8, w // self.scale), max(8, h // self.scale)),
                           interpolation=cv2.INTER_AREA).astype(np.float32)
        prev, self._prev = self._prev, small
        if prev is None or prev.shape != small.shape:
            return None
        if self._window is None or self._window.shape != small.shape:
            self._window = cv2.createHanningWindow(small.shape[::-1], cv2.CV_32F)
        (dx, dy), response = cv2.phaseCorrelate(prev, small, self._window)
        d = self.scale * np.array([dx, dy], np.float32)
        if response < self.min_response or np.hypot(*d) > self.max_follow * max(h, w):
            return None
        return d


def joined(a: Detections, b: Detections) -> Detections:
    """The faces of ``a`` and ``b`` with each face of ``b`` joined into the face of ``a`` it overlaps
    most (the box containing both; each face of ``a`` takes one), the others added: two coverings
    of the same faces made into one, with no face of either left out."""
    if len(a) == 0 or len(b) == 0:
        return a if len(b) == 0 else b
    boxes, scores = a.boxes.copy(), a.scores.copy()
    extra_boxes, extra_scores = [], []
    overlap = geometry.iou(b.boxes, a.boxes)
    used: set[int] = set()
    for j in np.argsort(-overlap.max(axis=1), kind="stable"):
        free = [k for k in np.argsort(-overlap[j], kind="stable") if k not in used and overlap[j, k] > 0]
        if free:
            k = int(free[0])
            used.add(k)
            boxes[k] = _union(boxes[k], b.boxes[j])
            scores[k] = max(scores[k], b.scores[j])
        else:
            extra_boxes.append(b.boxes[j])
            extra_scores.append(b.scores[j])
    if extra_boxes:
        boxes = np.concatenate([boxes, np.stack(extra_boxes)])
        scores = np.concatenate([scores, np.array(extra_scores, np.float32)])
    return Detections(boxes.astype(np.float32), scores.astype(np.float32))


MOVE_SLACK = 0.1
"""px per px of a camera move: a box moved with the picture (:func:`moved`) also grows per side by
1 px plus this share of the move, for what the picture's one shift does not hold: the reading's own
error (~1 px at 1/4 scale), a face nearer or farther than the background, a rotation or zoom."""


def moved(faces: Detections, by) -> Detections:
    """``faces`` moved by ``by`` = (dx, dy) px, the picture's shift (:class:`StillCamera`), each
    box grown per side by 1 px + :data:`MOVE_SLACK` x the move; unchanged for no move."""
    d = np.asarray(by, np.float32).reshape(2)
    if not d.any():
        return faces
    m = 2.0 + MOVE_SLACK * float(np.hypot(*d))
    return Detections(faces.boxes + np.concatenate([d - m, d + m]), faces.scores)


TRACK_REACH = 1.0
"""Tracker, across a gap of frames not detected (``frames`` > 1): a detection that overlaps no
track's predicted box (IoU below ``iou_match``) still continues the nearest unmatched track seen
once (no velocity yet) whose centre lies within this share of the larger box's size per frame of the
gap, at a height within a factor 1.5. A small face outruns IoU across a gap: a 15 x 20 px face
moving 3.4 px per frame, detected every 3rd frame, overlapped its new track's box by IoU 0.2 and
started another still-standing track at each pass, so its hold and its expected-face recheck stayed
behind it. Tracks that have a velocity are left to IoU on their prediction: continued by distance
too, a shaking camera's jumps became their velocities (strict misses of the shake clip at every 2nd
frame 7 with this rule, 43 without it, before the held copy below). The track it continues is
also held where it was, as an unmatched track would be (the guess may be wrong): the same misses on
the crowd, near-still and 4x-speed clips, one fewer on the shake clip, at 10 % more blurred area at
4x speed."""


def _associate(predicted: np.ndarray, boxes: np.ndarray, iou_match: float, frames: int,
               young: np.ndarray) -> list[tuple[int, int, bool]]:
    """(track, detection, by distance) triples: greedy by IoU of predicted box and detection (at
    least ``iou_match``), then the rest greedy by centre distance (:data:`TRACK_REACH`)."""
    pairs: list[tuple[int, int, bool]] = []
    used_t: set[int] = set()
    used_d: set[int] = set()

    def take(order, ok, by_distance: bool) -> None:
        for i, j in order:
            if ok[i, j] and i not in used_t and j not in used_d:
                used_t.add(int(i))
                used_d.add(int(j))
                pairs.append((int(i), int(j), by_distance))

    overlap = geometry.iou(predicted, boxes)
    take(sorted(np.ndindex(overlap.shape), key=lambda ij: -overlap[ij]), overlap >= iou_match, False)
    if frames > 1 and young.any():
        dist, ratio = _apart(predicted, boxes)
        ok = (dist <= TRACK_REACH * frames) & (ratio <= 1.5) & young[:, None]
        take(sorted(np.ndindex(dist.shape), key=lambda ij: dist[ij]), ok, True)
    return pairs


class Tracker:
    """Greedy IoU tracker with exponential box smoothing and a hold of ``hold_frames``."""

    def __init__(self, config: TrackingConfig = TrackingConfig()):
        self.config = config
        self.tracks: list[Track] = []
        self._next_id = 0

    def reset(self) -> None:
        self.tracks = []
        self._next_id = 0

    def expected(self, frames: int = 1, shift=None) -> np.ndarray:
        """(N, 4) where each live track's face should be ``frames`` frames after the last update:
        its last detection moved on by its own velocity and by ``shift`` = (dx, dy), the picture's
        move since that update (:class:`StillCamera`; None: no move), held tracks included. The
        detector rechecks these where its whole-frame pass finds nothing (``TiledDetector.detect``'s
        ``expected``)."""
        if not self.tracks:
            return np.zeros((0, 4), np.float32)
        d = _picture(shift)
        return np.stack([t.raw + frames * t.velocity + d for t in self.tracks]).astype(np.float32)

    def raw(self) -> dict[int, np.ndarray]:
        """Each live track's last raw detection (moved on while held), by track id (:func:`tween`)."""
        return {t.id: t.raw.copy() for t in self.tracks}

    def fast(self, min_px: float = 0.0) -> bool:
        """Whether a track at least ``min_px`` tall and seen in the last update moves faster than
        :data:`TWEEN_SPEED` (its centre, or its height, per frame, in shares of its height)."""
        for t in self.tracks:
            h = float(t.raw[3] - t.raw[1])
            if t.misses or t.hits < 2 or h < min_px:
                continue
            v = t.velocity
            if max(abs(v[0] + v[2]) / 2, abs(v[1] + v[3]) / 2, abs(v[3] - v[1])) > TWEEN_SPEED * h:
                return True
        return False

    def update(self, detections: Detections, frame_size: tuple[int, int] | None = None,
               frames: int = 1, shift=None) -> list[Tracked]:
        """Feed this frame's detections; returns every region to anonymize now (detected + held).

        ``frame_size = (width, height)`` clips held boxes to the frame when given. ``frames``: how
        many frames on from the last update this one is (> 1 when the frames between were not
        detected, ``TrackingConfig.detect_every``): velocities, the hold's moves and its length stay
        per frame of video. ``shift``: (dx, dy) px the picture moved since the last update
        (:class:`StillCamera`; None: no move read). Velocities are then the faces' own, relative to
        the picture, and every track, held ones and where they were last seen included, moves
        with the picture: under a shaking camera the last move of a face is mostly the camera's,
        and a held face or its recheck (:meth:`expected`) that followed it would look in the wrong
        place.
        """
        cfg = self.config
        boxes = detections.boxes
        d = _picture(shift)
        matched_det: set[int] = set()
        out: list[Tracked] = []
        if self.tracks and len(boxes):
            # Match on where the face should be now (last detection + its motion), not on the
            # smoothed box, which lags behind a moving face.
            predicted = self.expected(frames, shift)
            young = np.array([t.hits == 1 for t in self.tracks])
            ghosts: list[Track] = []
            for i, j, by_distance in _associate(predicted, boxes, cfg.iou_match, frames, young):
                matched_det.add(j)
                t = self.tracks[i]
                if by_distance:
                    # Fail closed: the distance rule guesses that this is the same face. If it is
                    # another one (two small faces side by side, this one missed), the face that
                    # was here still gets its hold, as an unmatched track would.
                    ghosts.append(Track(self._next_id, t.box.copy(), t.velocity.copy(), t.score, t.raw.copy(),
                                        t.seen.copy(), t.misses, t.hits))
                    self._next_id += 1
                raw = boxes[j]
                # the face's own motion since it was last seen (where a held track was guessed to
                # be is no measurement: a velocity from it drifts with each miss)
                t.velocity = ((raw - t.seen - d) / (t.misses + frames)).astype(np.float32)
                t.raw = raw.copy()
                t.seen = raw.copy()
                t.box = (cfg.smoothing * (t.box + frames * t.velocity + d)
                         + (1 - cfg.smoothing) * raw).astype(np.float32)
                t.score = float(detections.scores[j])
                t.misses = 0
                t.hits += 1
                out.append(Tracked(_union(t.box, raw), t.id, t.score, held=False))
            self.tracks = self.tracks + ghosts
        alive: list[Track] = []
        for t in self.tracks:
            if any(o.track_id == t.id for o in out):
                alive.append(t)
                continue
            t.misses += frames
            if t.misses > cfg.hold_frames:
                continue
            # Lost this frame: move on with the face and grow (bounded), so a face that keeps
            # moving stays covered while the box's size stays that of the face.
            step = frames * _hold_shift(t.velocity, t.raw, cfg.hold_speed) + d
            t.raw = (t.raw + step).astype(np.float32)
            t.box = (t.box + step).astype(np.float32)
            t.seen = (t.seen + d).astype(np.float32)
            grow = 1.0 + min(cfg.hold_grow * t.misses, cfg.hold_grow_max)
            held_box = geometry.expand(_union(_union(t.box, t.raw), t.seen), grow)[0]
            if frame_size is not None:
                held_box = geometry.clip(held_box, *frame_size)[0]
                if geometry.area(held_box)[0] <= 0:
                    continue
            alive.append(t)
            out.append(Tracked(held_box, t.id, t.score, held=True))
        for j in range(len(boxes)):
            if j in matched_det:
                continue
            box = boxes[j].copy()
            t = Track(self._next_id, box, np.zeros(4, np.float32), float(detections.scores[j]), box.copy(), box.copy())
            self._next_id += 1
            alive.append(t)
            out.append(Tracked(t.box.copy(), t.id, t.score, held=False))
        self.tracks = alive
        return out
