"""Algorithm 2 of the paper, per frame, plus the loop over a stream.

frame -> detect -> repeated tight detection (R_thr) -> track (smooth, hold) -> per face:
crop + resize to S -> G -> G^s -> keep background with B(G(f_D)) -> colour match -> paste back,
smallest face first. Classic modes (blur, mosaic, solid) use the same detection and regions.

Fail closed: every region the tracker reports is anonymized. A face that cannot be synthesized
safely (shorter than ``min_synth_px``, mostly outside the frame, or any error in G/G^s) is blurred, and the matte
always covers the detected box (blur) or the face oval inside it (synth) with alpha 1.

This module never imports click or ``faceanon.training``.
"""

from __future__ import annotations

import dataclasses
import time
from collections import deque
from collections.abc import Callable, Iterable
from concurrent.futures import Future, ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path
from typing import NamedTuple

import cv2
import numpy as np

from faceanon import compositing, geometry
from faceanon.config import (
    DETECT_EVERY_MOVING,
    PICK,
    SYNTH_EVERY,
    SYNTH_PRECISION,
    CompositeConfig,
    DetectionConfig,
    RefineConfig,
    TrackingConfig,
    resolve_detect_every,
)
from faceanon.device import available_cores, resolve_device
from faceanon.errors import ConfigError
from faceanon.tracking import StillCamera, Tracked, Tracker, bridge, joined, moved, tween
from faceanon.types import SKIN, Detections, Frame, check_frame

# Default min_synth_px by where the part map's inner parts come from (measured with dlib, see
# weights/README.md "Small faces" and "identity by face height"): with G's own map the paper-recipe
# G^s kept too much of faces under 64 px; with donor parts and today's weights no synthesized face
# of 48 px or more was under 0.6 from its original (459 of 1198 tuning and held-out faces, 24-95 px,
# benchmarks/bench_floor.py), while below 48 px 14 of 742 were.
MIN_SYNTH_OWN = 64
MIN_SYNTH_DONOR = 48
MIN_VISIBLE = 0.6  # regions with less of their area inside the frame are blurred
REFINE_FLOOR = 0.75  # synth: faces shorter than this x min_synth_px get no refine round
TILT_MIN = 12.0
"""synth: a face whose eye line is tilted by at least this many degrees is drawn upright (its crop
turned, and the drawing turned back): G and G^s trained on upright faces, and draw tilted ones
smeared (weights/README.md, "Tilted faces"). Less tilted faces are drawn as they are."""
TILT_STEP = 6.0
"""The upright turn is a multiple of this many degrees, and a track keeps its turn while its eye
line stays within this many degrees of it (:func:`upright_turn`)."""
REGION_SLACK = 0.10
"""synth, tracked faces: a still face's crop for G and G^s stays where it is while its box moves or
grows by less than this share of its size from the box the crop was cut for (and the face has not
moved: :meth:`~faceanon.synthesis.Synthesizer.unchanged`). A still face's box jitters (a held-still
photo: between two boxes 3.7 px apart on a 124-px face); a crop that followed it moved the drawn
face with it, frame after frame (flicker 2.38 x the original's on the tuning photos, 1.20 with the
crop kept; ``bench_natural.py --photos tune``). A large face's box jitters more. At 5 % a talking
~470 px face was re-cut in 33 of 144 frames (6 held-out photos upscaled 4x, a scratch run) and
flickered 1.35 x on the tuning photos; at 10 % 0.63, with ~120 px faces unchanged (weights/README.md)."""

@dataclass
class FrameResult:
    """What :meth:`Anonymizer.process` did to one frame.

    frame: the anonymized (H, W, 3) uint8 RGB frame (a new array).
    faces: detections of this frame after refinement (frame px); in a frame between detected ones
        (``between``) the bridged regions instead, which are not face boxes.
    regions: (N, 4) float32 face boxes anonymized, including tracker-held ones, smallest first.
    held: how many of ``regions`` were held by the tracker (not detected in this frame).
    fallbacks: how many faces were blurred instead of synthesized (synth mode).
    masks: [(region, alpha)] exactly as pasted: integer region box and its (h, w) float32 matte.
    timings: seconds per stage: detect, refine, replace, composite.
    between: the frame was not detected (``detect_every``): its regions were bridged.
    """

    frame: Frame
    faces: Detections
    regions: np.ndarray
    held: int = 0
    fallbacks: int = 0
    masks: list[tuple[tuple[int, int, int, int], np.ndarray]] = field(default_factory=list)
    timings: dict[str, float] = field(default_factory=dict)
    between: bool = False


class _Drawn(NamedTuple):
    """A face G^s drew (:meth:`Anonymizer._synthesize`), before :meth:`Anonymizer._finish_face`.

    box: its detected box (frame px); region: the integer crop region; crop: the frame's pixels
    there; face / part / mask: G^s's drawing, the part map and the mask of what was redrawn (at S);
    key: its track id (grain); turn: the upright turn it was drawn at; when: () for an independent
    image, else (frame count,) (fresh grain each frame)."""

    box: np.ndarray
    region: tuple[int, int, int, int]
    crop: np.ndarray
    face: np.ndarray
    part: np.ndarray
    mask: np.ndarray
    key: int
    turn: float
    when: tuple


@dataclass
class Prepared:
    """A frame tracked and drawn by :meth:`Anonymizer.prepare`, to be finished and pasted by
    :meth:`Anonymizer.complete`. ``jobs``: per region in paste order, (region, content, alpha) or
    a :class:`_Drawn` face still to finish; the other fields become those of :class:`FrameResult`."""

    frame: Frame
    faces: Detections
    tracked: list[Tracked]
    jobs: list
    fallbacks: int
    timings: dict[str, float]
    between: bool = False

    @property
    def regions(self) -> np.ndarray:
        """(N, 4) float32 boxes of the tracked regions, in paste order (:attr:`FrameResult.regions`)."""
        return np.array([tr.box for tr in self.tracked], np.float32).reshape(-1, 4)


class _Detected(NamedTuple):
    """The last detected frame :func:`run` prepared, for the frames between it and the next."""

    index: int
    regions: Detections | None  # its regions anonymized, as faces (bridge)
    tracked: list[Tracked]  # the same, with their tracks (tween)
    raw: dict[int, np.ndarray]  # each track's raw detection there (tween; synth only)


class Anonymizer:
    """Anonymizes frames. Build with :func:`load_anonymizer`; call with an RGB frame.

    ``detector`` implements ``detect(frame) -> Detections``; ``synthesizer`` is a
    :class:`faceanon.synthesis.Synthesizer` (required for mode "synth", unused otherwise);
    ``tracker`` is None for independent images.
    """

    def __init__(
        self,
        detector,
        *,
        composite: CompositeConfig = CompositeConfig(),
        refine: RefineConfig = RefineConfig(),
        tracker: Tracker | None = None,
        synthesizer=None,
        draw: bool = False,
        detect_workers: int = 1,
    ):
        if composite.mode == "synth" and synthesizer is None:
            raise ConfigError("mode 'synth' needs a synthesizer (G and G^s)")
        self.detector = detector
        self.composite = composite
        self.refine = refine
        self.tracker = tracker
        self.synthesizer = synthesizer
        self.draw = draw
        self.detect_workers = int(detect_workers)
        self._regions: dict[int, tuple[tuple[int, int, int, int], np.ndarray, float]] = {}
        self._frames = 0  # frames finished since reset(): each tracked frame gets fresh grain
        self._tracked_at = 0  # self._frames at the tracker's last update (frames between: detect_every)
        # the picture's move from frame to frame (a tracked video), and its sum since the tracker's
        # last update: the tracker follows faces relative to the picture (Tracker.update's shift)
        self.camera = StillCamera() if tracker is not None else None
        self._moved = np.zeros(2, np.float32)

    @property
    def mode(self) -> str:
        return self.composite.mode

    def reset(self) -> None:
        """Start a new video: forget tracked faces."""
        if self.tracker is not None:
            self.tracker.reset()
        if self.synthesizer is not None:
            self.synthesizer.forget()
        self._regions.clear()
        self._frames = 0
        self._tracked_at = 0
        if self.camera is not None:
            self.camera = StillCamera()
        self._moved = np.zeros(2, np.float32)

    def __call__(self, frame: Frame) -> Frame:
        return self.process(frame).frame

    def process(self, frame: Frame) -> FrameResult:
        shift = self.picture_shift(frame)
        return self.finish(frame, *self.find(frame, self.expected(1, shift)), shift=shift)

    def picture_shift(self, frame: Frame) -> np.ndarray | None:
        """(dx, dy) px the whole picture moved since the previous frame given here
        (:meth:`faceanon.tracking.StillCamera.shift`), zero for a move of at most
        ``StillCamera.max_shift`` (a still camera: faces move on their own paths only); None when it
        cannot be read (the first frame, a cut, a fast pan) or without a tracker. Frames must come
        in stream order, each once: :meth:`process` and :func:`run` call it."""
        if self.camera is None:
            return None
        shift = self.camera.shift(check_frame(frame))
        if shift is not None and np.hypot(*shift) <= self.camera.max_shift:
            shift = np.zeros(2, np.float32)
        return shift

    def expected(self, frames: int, shift=None) -> np.ndarray | None:
        """Where the tracked faces should be ``frames`` frames after the tracker's last update, the
        picture having moved by ``shift`` since (:meth:`faceanon.tracking.Tracker.expected`), for
        :meth:`find`; None without a tracker."""
        return None if self.tracker is None else self.tracker.expected(frames, shift)

    def find(self, frame: Frame, expected: np.ndarray | None = None) -> tuple[Detections, dict[str, float]]:
        """Steps 1-2 of :meth:`process`: detect and refine (no state: it may run ahead, in another
        thread, of :meth:`finish` for the previous frame). ``expected``: boxes where tracked faces
        should be (:meth:`expected`); a detector that can (``takes_expected``) rechecks those its
        whole-frame pass missed. Returns (faces, timings)."""
        frame = check_frame(frame)
        timings: dict[str, float] = {}
        t = time.perf_counter()
        if expected is not None and len(expected) and getattr(self.detector, "takes_expected", False):
            faces = self.detector.detect(frame, expected)
        else:
            faces = self.detector.detect(frame)
        timings["detect"] = time.perf_counter() - t

        t = time.perf_counter()
        if self.refine.max_rounds > 0 and len(faces):
            from faceanon.detection import refine_all

            faces = refine_all(self.detector, frame, faces, self.refine)
        timings["refine"] = time.perf_counter() - t
        return faces, timings

    def finish(self, frame: Frame, faces: Detections, timings: dict[str, float], *,
               between: bool = False, shift=None) -> FrameResult:
        """The rest of :meth:`process` for ``faces = find(frame)``: track, replace, paste
        (:meth:`prepare`, then :meth:`complete`). Frames must come in stream order (the tracker's
        state). ``between``: ``faces`` are the regions of a frame that was not detected
        (:func:`run`'s ``detect_every``, :func:`faceanon.tracking.bridge`): anonymized as they are,
        and the tracker, which follows the detected frames, is not updated. ``shift``: the
        picture's move from the frame before (:meth:`picture_shift`; None: none read)."""
        return self.complete(self.prepare(frame, faces, timings, between=between, shift=shift))

    def prepare(self, frame: Frame, faces: Detections, timings: dict[str, float], *,
                between: bool = False, shift=None, tracked: list[Tracked] | None = None) -> Prepared:
        """The stateful part of :meth:`finish`: track, and run G / G^s on the faces due. Frames must
        come in stream order. ``tracked`` (a frame between, synth): the regions to anonymize, with
        their tracks (:func:`faceanon.tracking.tween`), in place of ``faces``. What is left
        (:meth:`complete`: tone, sharpness, grain, mattes, pasting) depends on nothing but what it
        returns, so :func:`run` does it in another thread while the next frame is prepared here."""
        h, w = frame.shape[:2]
        timings = dict(timings)
        self._frames += 1
        if shift is not None:
            self._moved = self._moved + np.asarray(shift, np.float32)
        if between:
            if tracked is None:
                tracked = [Tracked(b, -1, float(sc), False) for b, sc in zip(faces.boxes, faces.scores)]
            tracked = [dataclasses.replace(tr, box=geometry.clip(tr.box, w, h)[0]) for tr in tracked]
            tracked = [tr for tr in tracked if geometry.area(tr.box)[0] > 0]
        elif self.tracker is not None:
            tracked = self.tracker.update(faces, (w, h), frames=self._frames - self._tracked_at, shift=self._moved)
            self._tracked_at = self._frames
            self._moved = np.zeros(2, np.float32)
        else:
            tracked = [Tracked(b, i, float(s), False) for i, (b, s) in enumerate(zip(faces.boxes, faces.scores))]
        # Paste smallest first so a larger face in front overwrites a smaller one behind it.
        tracked.sort(key=lambda tr: float(geometry.area(tr.box)[0]))

        t = time.perf_counter()
        jobs, fallbacks = self._replace(frame, tracked, _rolls(faces, tracked))
        timings["replace"] = time.perf_counter() - t
        return Prepared(frame, faces, tracked, jobs, fallbacks, timings, between)

    def complete(self, prepared: Prepared) -> FrameResult:
        """The rest of :meth:`finish` for ``prepared = prepare(...)``: each drawn face toned, given
        the frame's sharpness and grain and its matte, then every region pasted. No state: it may
        run in another thread than :meth:`prepare`, one frame behind it. Fail closed: a face whose
        finishing fails is blurred."""
        frame, tracked, timings = prepared.frame, prepared.tracked, dict(prepared.timings)
        t = time.perf_counter()
        jobs, fallbacks = [], prepared.fallbacks
        for job in prepared.jobs:
            if isinstance(job, _Drawn):
                try:
                    job = self._finish_face(job)
                except Exception:
                    job = self._classic(frame, job.box, compositing.face_region(job.box, self.composite.mask_scale),
                                        "blur")
                    fallbacks += 1
            jobs.append(job)
        timings["replace"] = timings.get("replace", 0.0) + time.perf_counter() - t

        t = time.perf_counter()
        out = frame.copy()
        for region, content, alpha in jobs:
            compositing.paste(out, region, content, alpha)
        if self.draw:
            _draw(out, tracked)
        timings["composite"] = time.perf_counter() - t

        return FrameResult(
            frame=out,
            faces=prepared.faces,
            regions=prepared.regions,
            held=sum(tr.held for tr in tracked),
            fallbacks=fallbacks,
            masks=[(region, alpha) for region, _, alpha in jobs],
            timings=timings,
            between=prepared.between,
        )

    # -- replacement --------------------------------------------------------------------------

    def _replace(self, frame: Frame, tracked: list[Tracked], rolls: list[float | None]):
        """Content and matte for every region, in paste order; returns (jobs, n_fallbacks).
        ``rolls``: each region's eye-line roll (:func:`_rolls`; None: not seen this frame)."""
        cfg = self.composite
        h, w = frame.shape[:2]
        jobs: list = [None] * len(tracked)
        to_synth: list[int] = []
        for i, tr in enumerate(tracked):
            region = compositing.face_region(tr.box, cfg.mask_scale)
            face_h = float(tr.box[3] - tr.box[1])
            # in a video, a region without a track (a frame between: a face not placed on its
            # track, :func:`faceanon.tracking.tween`) is blurred
            if cfg.mode == "synth" and not tr.blur and (self.tracker is None or tr.track_id >= 0) and (
                face_h >= cfg.min_synth_px and compositing.visible_fraction(region, w, h) >= MIN_VISIBLE
            ):
                to_synth.append(i)
            else:
                jobs[i] = self._classic(frame, tr.box, region, "blur" if cfg.mode == "synth" else cfg.mode)
        fallbacks = sum(1 for i in range(len(tracked)) if cfg.mode == "synth" and i not in to_synth)
        if to_synth:
            try:
                # Without a tracker the faces are of independent images: no track ids, so nothing
                # (running means, reused drawings, donor, z) carries over from one image to the next.
                keys = None if self.tracker is None else [tracked[i].track_id for i in to_synth]
                # every track in this frame stays alive, drawn or blurred (its identity kept)
                alive = set() if self.tracker is None else {tr.track_id for tr in tracked if tr.track_id >= 0}
                synthesized = self._synthesize(frame, [tracked[i].box for i in to_synth], keys,
                                               [rolls[i] for i in to_synth], alive)
                for i, job in zip(to_synth, synthesized):
                    jobs[i] = job
            except Exception:
                # Fail closed: whatever went wrong in G/G^s, these faces are blurred, not left.
                for i in to_synth:
                    box = tracked[i].box
                    jobs[i] = self._classic(frame, box, compositing.face_region(box, cfg.mask_scale), "blur")
                fallbacks += len(to_synth)
        return jobs, fallbacks

    def _classic(self, frame: Frame, box, region, mode: str):
        crop = compositing.cut(frame, region)
        face_px = float(max(box[2] - box[0], box[3] - box[1]))
        if mode == "blur":
            content = compositing.blurred(crop, face_px)
        elif mode == "mosaic":
            content = compositing.mosaic(crop, face_px)
        else:
            content = compositing.solid(crop)
        feather = self.composite.feather * (region[2] - region[0])
        return region, content, compositing.box_alpha(region, box, feather)

    def _synthesize(self, frame: Frame, boxes: list[np.ndarray], keys: list[int] | None, rolls=None,
                    alive: set[int] = frozenset()):
        """Algorithm 2 step 3 for a batch of faces: f_A = G^s(G(f_D)) (:meth:`_finish_face` pastes
        it over the kept background), one :class:`_Drawn` per face. ``keys``
        (track ids; None for independent images) fix each face's noise z, donor and grain, so a
        tracked face keeps its new identity. ``rolls``: each face's eye-line roll in degrees (None:
        unknown), by which a context G^s draws it upright. ``alive``: the track ids of every region
        of the frame, drawn or not (:attr:`~faceanon.synthesis.Synthesizer.alive`): the others ended."""
        synth = self.synthesizer
        s = synth.input_size
        rolls = [r if synth.context else 0.0 for r in (rolls or [None] * len(boxes))]
        regions, crops, small, turns = self._cut(frame, boxes, keys, rolls, alive)
        small = np.stack(small)
        synth.alive = set(alive)
        # the detected boxes in crop pixels at S: the redrawn region always covers their oval
        boxes_s = boxes_in_crops(boxes, regions, s)
        faces, parts, masks = synth(small, keys, boxes_s)
        grain_keys = keys if keys is not None else range(len(boxes))
        # The grain is new in every frame of a video, like the sensor noise it stands for (a
        # fixed pattern froze on a still face: flicker 0.07 x the original's against 1.2 fresh,
        # bench_natural.py --photos tune); independent images get the same grain for the same face.
        when = () if keys is None else (self._frames,)
        return [_Drawn(np.asarray(box, np.float32), region, crop, face, part, mask, int(key), turn, when)
                for box, region, crop, face, part, mask, key, turn in zip(boxes, regions, crops, faces, parts, masks,
                                                                       grain_keys, turns, strict=True)]

    def _finish_face(self, d: _Drawn):
        """(region, content, alpha) of one face G^s drew (:meth:`_synthesize`), to paste."""
        cfg = self.composite
        synth = self.synthesizer
        s = synth.input_size
        region, crop, turn = d.region, d.crop, d.turn
        size = (region[2] - region[0], region[3] - region[1])
        face = compositing.calm_eye_colour(d.face, d.part)
        f_a = compositing.from_upright(face, size, turn) if turn else _resize(face, size)
        feather = cfg.feather * size[0]
        oval = compositing.ellipse_alpha(region, d.box)
        if synth.context:
            # G^s drew only the face region, lit and coloured by the kept background: paste its
            # mask (feathered outward), with the frame's own grain and sharpness.
            # a turned face: the detected oval lies inside the turned square, covered (oval below)
            m = _matte_to_region(d.mask, size, turn, cv2.INTER_LINEAR)
            if cfg.color_match:
                f_a = compositing.tone_match(f_a, crop, _skin_of(d, size, m))
            f_a = compositing.match_sharpness(f_a, crop, m, compositing.sharpen_cap(size[0] / s))
            f_a = compositing.match_grain(f_a, crop, m, np.random.default_rng([synth.seed, d.key, *d.when]))
            return region, f_a, np.maximum(compositing.grow_alpha(m, 0.25 * feather), oval)
        if cfg.color_match:
            skin = cv2.resize((d.part == SKIN).astype(np.uint8), size, interpolation=cv2.INTER_NEAREST)
            f_a = compositing.color_match(f_a, crop, skin)
        # B(G(f_D)) keeps the original background, faded out towards the region's border so
        # no seam shows; the face oval inside the detected box is always replaced.
        soft = compositing.part_alpha(d.part, size, feather) * compositing.edge_ramp(size, feather)
        return region, f_a, np.maximum(soft, oval)

    def synthesis_crops(self, frame: Frame, boxes, rolls=None) -> tuple[list, np.ndarray]:
        """The regions and (N, S, S, 3) crops G and G^s would draw for ``boxes`` of an independent
        image (no track's state), turned upright by ``rolls`` (eye-line degrees; None: level), for
        tools that measure what the pipeline draws (tools/fit_donor_bias.py)."""
        regions, _, small, _ = self._cut(frame, boxes, None, list(rolls) if rolls is not None else [0.0] * len(boxes))
        return regions, np.stack(small)

    def _cut(self, frame: Frame, boxes, keys, rolls, alive: set[int] = frozenset()) -> tuple[list, list, list, list]:
        """Each face's crop region, the crop, the crop at S (turned upright by the face's turn) and
        that turn. A tracked face that has not moved keeps the region and turn it was last cut
        for: while its box stays within :data:`REGION_SLACK` of that cut's box and the synthesizer
        finds the crop unchanged, or changed only locally (an eye, the mouth), since its last
        drawing (:meth:`~faceanon.synthesis.Synthesizer.unchanged`). A face that moved without
        changing keeps that region moved with it (:meth:`_kept`). Any other face gets the
        region of its current box, and the :func:`upright_turn` of its roll in ``rolls`` (None:
        the track's last turn, else 0). Only the crop's placement is kept: the matte still covers
        this frame's detected oval. The kept placements of tracks neither in ``keys`` nor ``alive``
        are dropped (those tracks ended)."""
        s = self.synthesizer.input_size

        def at_size(region, crop, turn):
            return compositing.upright_cut(frame, region, turn, s) if turn else _resize(crop, (s, s))

        out = []  # (region, crop, crop at S, turn) per face
        for i, box in enumerate(boxes):
            key = None if keys is None else int(keys[i])
            held = None if key is None else self._regions.get(key)
            kept = None if held is None else self._kept(frame, key, held, box, at_size)
            if kept is not None:
                out.append(kept)
                continue
            last = None if held is None else held[2]
            turn = (last or 0.0) if rolls[i] is None else upright_turn(rolls[i], last)
            region = compositing.face_region(box, self.composite.mask_scale)
            crop = compositing.cut(frame, region)
            out.append((region, crop, at_size(region, crop, turn), turn))
            if key is not None:
                self._regions[key] = (region, np.asarray(box, np.float32), turn)
        if keys is not None:
            for gone in set(self._regions) - {int(k) for k in keys} - set(alive):
                del self._regions[gone]
        regions, crops, small, turns = (list(column) for column in zip(*out, strict=True))
        return regions, crops, small, turns

    def _kept(self, frame: Frame, key: int, held, box, at_size) -> tuple | None:
        """The placement (region, crop, crop at S, turn) a tracked face keeps from its last cut
        ``held`` (region, box, turn), or None (cut anew). While ``box``'s size stays within
        :data:`REGION_SLACK` of the cut's box: that region where it was (while the box's centre stays
        within the slack too) or moved with the box's centre, and then moved on by how far the face
        in it lies from where it was in the crop of its last drawing
        (:meth:`~faceanon.synthesis.Synthesizer.drift`, found in the crop at S, which a tilted face's
        turn makes upright: its move is turned back into the frame), in whole pixels; taken where
        the synthesizer finds the crop unchanged (:meth:`~faceanon.synthesis.Synthesizer.unchanged`).
        A face that moved keeps its place in its crop, so its drawing and running means stay on the
        face instead of on its jittering box: a face walking 2.6 px per frame across a still camera
        changed 1.05x the input's from frame to frame, against 1.86x when the crop followed the box
        (10 held-out photos, ``bench_natural.py --photos heldout --n 10 --no-identity``)."""
        region, was, turn = held
        if not _same_size(was, box, REGION_SLACK):
            return None
        (ax, ay), (bx, by) = (np.concatenate(geometry.center_size(v)[:2]) for v in (was, box))
        base = (0, 0) if _near(was, box, REGION_SLACK) else (int(round(bx - ax)), int(round(by - ay)))

        def placed(dx, dy):
            at = (region[0] + dx, region[1] + dy, region[2] + dx, region[3] + dy)
            crop = compositing.cut(frame, at)
            return at, crop, at_size(at, crop, turn), turn

        tries = [placed(*base)]
        drift = self.synthesizer.drift(key, tries[0][2])
        if drift is not None:
            k = (region[2] - region[0]) / self.synthesizer.input_size  # frame px per crop px at S
            vx, vy = drift
            if turn:  # the upright crop is the region turned by ``turn``: its move, turned back
                c, s = np.cos(np.radians(turn)), np.sin(np.radians(turn))
                vx, vy = c * vx - s * vy, s * vx + c * vy
            move = (base[0] + int(round(vx * k)), base[1] + int(round(vy * k)))
            if move != base:
                tries.insert(0, placed(*move))
        for placement in tries:
            if self.synthesizer.unchanged(key, placement[2]):
                dx, dy = placement[0][0] - region[0], placement[0][1] - region[1]
                if (dx, dy) != (0, 0):  # the cut moves on with the face
                    self._regions[key] = (placement[0], np.asarray(was, np.float32) + np.float32([dx, dy, dx, dy]),
                                          turn)
                return placement
        return None


def _rolls(faces: Detections, tracked: list[Tracked]) -> list[float | None]:
    """Each tracked region's eye-line roll in degrees (:func:`faceanon.geometry.eye_roll` of the
    detection it overlaps most, IoU > 0.3), or None where no detection with landmarks overlaps
    it (a held face: its track keeps its last turn)."""
    if faces.landmarks is None or not len(faces) or not tracked:
        return [None] * len(tracked)
    iou = geometry.iou(np.stack([tr.box for tr in tracked]), faces.boxes)
    out: list[float | None] = []
    for row in iou:
        j = int(np.argmax(row))
        roll = geometry.eye_roll(faces.landmarks[j]) if row[j] > 0.3 else None
        out.append(roll if roll is not None and np.isfinite(roll) else None)
    return out


def upright_turn(roll: float, last: float | None = None) -> float:
    """The turn that draws a face of eye-line ``roll`` degrees upright: a track's ``last`` turn
    while the roll stays within :data:`TILT_STEP` of it (a jittering eye line does not turn the
    crop back and forth); else 0 below :data:`TILT_MIN`, and ``roll`` rounded to a multiple of
    :data:`TILT_STEP` above."""
    if last is not None and abs(roll - last) < TILT_STEP:
        return float(last)
    return 0.0 if abs(roll) < TILT_MIN else float(TILT_STEP * round(roll / TILT_STEP))


def _near(a: np.ndarray, b: np.ndarray, slack: float) -> bool:
    """Whether box ``b``'s centre lies within ``slack`` x ``a``'s size of ``a``'s and its width and
    height within a factor 1 +- ``slack`` of ``a``'s (:func:`_same_size`)."""
    (ax, ay, aw, ah), (bx, by, _, _) = (np.concatenate(geometry.center_size(v)) for v in (a, b))
    return bool(max(abs(bx - ax), abs(by - ay)) <= slack * max(aw, ah)) and _same_size(a, b, slack)


def _same_size(a: np.ndarray, b: np.ndarray, slack: float) -> bool:
    """Whether box ``b``'s width and height lie within a factor 1 +- ``slack`` of box ``a``'s."""
    (aw, ah), (bw, bh) = (np.concatenate(geometry.center_size(v)[2:]) for v in (a, b))
    return bool(abs(bw / max(aw, 1e-6) - 1) <= slack and abs(bh / max(ah, 1e-6) - 1) <= slack)


SKIN_ERODE = 5
"""px (at S) of :func:`_skin_of`'s erosion of the drawing's skin."""


def _skin_of(d: _Drawn, size: tuple[int, int], mask: np.ndarray) -> np.ndarray:
    """Where ``mask`` (the redrawn region at ``size``) is skin in the map the face was drawn from
    (eroded by 2 px at S, so the parts' rims do not count): the pixels a tone match compares, so
    that the original's teeth, eyes and brows, which the drawing has elsewhere or smaller, do not
    shift the new skin. ``mask`` itself where that leaves under a fifth of it."""
    skin = cv2.erode((d.part == SKIN).astype(np.uint8), np.ones((SKIN_ERODE, SKIN_ERODE), np.uint8))
    out = mask * _matte_to_region(skin.astype(np.float32), size, d.turn, cv2.INTER_NEAREST)
    return out if (out > 0.5).sum() >= 0.2 * (mask > 0.5).sum() else mask


def _matte_to_region(matte: np.ndarray, size: tuple[int, int], turn: float, interpolation: int) -> np.ndarray:
    """An (S, S) float matte drawn at S (upright when ``turn``) in its region's own pixels (``size``):
    turned back, with 0 outside the turned square, or resized with ``interpolation``."""
    if turn:
        return compositing.from_upright(matte, size, turn, border=cv2.BORDER_CONSTANT)
    return cv2.resize(matte, size, interpolation=interpolation)


def _resize(img: np.ndarray, size: tuple[int, int]) -> np.ndarray:
    interp = cv2.INTER_AREA if size[0] < img.shape[1] else cv2.INTER_LINEAR
    return cv2.resize(img, size, interpolation=interp)


def _draw(out: Frame, tracked: list[Tracked]) -> None:
    for tr in tracked:
        x1, y1, x2, y2 = geometry.to_int(tr.box)
        color = (255, 160, 0) if tr.held else (0, 255, 0)
        cv2.rectangle(out, (x1, y1), (x2 - 1, y2 - 1), color, 2)
        label = "between" if tr.track_id < 0 else f"#{tr.track_id} {tr.score:.2f}" + (" held" if tr.held else "")
        cv2.putText(out, label, (x1, max(12, y1 - 4)), cv2.FONT_HERSHEY_SIMPLEX, 0.45, color, 1, cv2.LINE_AA)


def boxes_in_crops(boxes, regions, s: int) -> np.ndarray:
    """(N, 4) face boxes (frame px) in the pixels of their crop regions resized to S²."""
    return np.stack([(np.asarray(b, np.float32) - [r[0], r[1], r[0], r[1]]) * (s / (r[2] - r[0]))
                     for b, r in zip(boxes, regions, strict=True)])


def load_anonymizer(
    mode: str = "auto",
    *,
    device: str = "auto",
    threshold: float = 0.5,
    mask_scale: float = 1.3,
    detect_size: int | None = None,
    tile: str = "auto",
    backend: str = "auto",
    precision: str = DetectionConfig.precision,
    r_thr: float = RefineConfig.r_thr,
    max_rounds: int = RefineConfig.max_rounds,
    feather: float = CompositeConfig.feather,
    color_match: bool = True,
    min_synth_px: int | None = None,
    parts: str = "auto",
    tracking: bool = True,
    hold_frames: int = TrackingConfig.hold_frames,
    detect_every: int | None = None,
    seed: int = 0,
    draw: bool = False,
    weights_dir: Path | None = None,
    threads: int | None = None,
    detect_workers: int | None = 1,
    synth_every: int = SYNTH_EVERY,
    pick: int = PICK,
    synth_precision: str = SYNTH_PRECISION,
) -> Anonymizer:
    """The one factory: plain values in, a ready :class:`Anonymizer` out.

    mode "auto" is "synth" when generator weights are installed, else "blur". "synth" without
    weights raises :class:`faceanon.errors.WeightsError`. ``parts`` (synth): "donor" | "own" |
    "auto" (see :func:`faceanon.synthesis.load_synthesizer`); ``precision``: the detector's "fp32"
    (default) or "int8" file (:class:`~faceanon.config.DetectionConfig`); ``min_synth_px`` None picks the
    measured default for that parts mode (faces shorter are blurred). ``tracking=False`` treats every frame
    independently (images); videos should keep it on. Only synth mode refines boxes (``r_thr``,
    ``max_rounds``): the classic modes anonymize the detector's boxes. ``threads``: the detector's
    CPU threads in all (None = all cores), shared by ``detect_workers`` frames detected at once in
    :func:`run` (1: frame by frame with all the threads, best for calling the anonymizer on one
    frame at a time; None: :func:`detect_split`'s choice for :func:`run`, which the CLI takes;
    torch then gets one worker's share, as G/G^s run beside the detection). ``detect_every``
    (videos; :class:`~faceanon.config.TrackingConfig`): :func:`run` detects every this many frames
    and bridges the frames between; None takes :data:`faceanon.config.DETECT_EVERY_CLASSIC` for the classic modes
    and 1 for synth (which takes no other value). ``synth_every``: a
    tracked face is redrawn every this many frames (1: every frame; see
    :data:`faceanon.config.SYNTH_EVERY`). ``pick`` (synth, donor parts): donors drawn per new face
    (1: the one a face recogniser predicts least like the original, no extra drawing; N: the
    drawing it finds least like it of the N predicted; 0: no recogniser; :mod:`faceanon.picker`).
    ``synth_precision`` (synth, CPU): "auto", "int8" or "float" G / G^s
    (:data:`faceanon.synthesis.PRECISIONS`).
    """
    if synth_every < 1:
        raise ConfigError(f"synth_every must be at least 1, got {synth_every}")
    from faceanon import synthesis
    from faceanon.detection import load_detector

    if mode == "auto":
        mode = "synth" if synthesis.generators_installed(weights_dir) else "blur"
    # The configs check their own values (one place each); build them before loading anything.
    composite = CompositeConfig(mode=mode, mask_scale=mask_scale, feather=feather, color_match=color_match,
                                min_synth_px=MIN_SYNTH_DONOR if min_synth_px is None else min_synth_px)
    detection = DetectionConfig(threshold=threshold, detect_size=detect_size, tile=tile, precision=precision)
    refine = RefineConfig(r_thr=r_thr, max_rounds=max_rounds)
    detect_every = resolve_detect_every(mode, detect_every)
    tracker = Tracker(TrackingConfig(hold_frames=hold_frames, detect_every=detect_every)) if tracking else None
    if mode == "synth" or device not in ("auto", "cpu"):
        # torch is imported only when it runs something (or to check an explicit --device cuda): the
        # classic modes on "auto" / "cpu" start ~1.8 s sooner; the detector picks its own provider.
        device = resolve_device(device)
    workers, threads = detect_split(threads, detect_workers)
    synthesizer = None
    input_size = CompositeConfig.input_size
    if mode == "synth":
        # G / G^s (OpenVINO) get all the threads, beside the detecting ones: the main thread that
        # draws is the one that bounds the run, and the detecting threads leave the other core
        # idle for part of each frame (synth detects every 2nd frame). Crowd clip, 300 frames,
        # 2 cores, frames decoded beforehand: 47.8-55.6 s against 59.8-62.6 with one thread each,
        # and 66.1-70.0 s either way when every frame is detected (a scratch run of pipeline.run).
        synthesizer = synthesis.load_synthesizer(weights_dir, device=device, seed=seed, parts=parts,
                                                 threads=workers * threads, pick=pick, precision=synth_precision)
        input_size = synthesizer.input_size
    if mode != "synth":
        # Repeated tight detection (Algorithm 2 step 2) exists to give G a crop full of one face;
        # blur, mosaic and solid cover the detector's own box and have no G to feed.
        refine = RefineConfig(r_thr=refine.r_thr, max_rounds=0)
    if min_synth_px is None:
        min_synth_px = MIN_SYNTH_DONOR if getattr(synthesizer, "donors", None) is not None else MIN_SYNTH_OWN
    if mode == "synth":
        # Faces well below the synthesis floor are blurred over the detector's box: no refine rounds
        # for them (a refined box is ~5-10 % tighter, so one of 0.75 x the floor stays below it).
        refine = dataclasses.replace(refine, min_px=REFINE_FLOOR * min_synth_px)
        synthesizer.every = int(synth_every)
    if synthesizer is not None and synthesizer.engine == "torch" and workers > 1:
        import torch

        # Beside two detecting threads, torch on both cores: crowd clip 4.17 -> 2.73 fps (bench_stream.py).
        torch.set_num_threads(threads)
    detector = load_detector(detection, backend=backend, device=device, weights_dir=weights_dir, threads=threads)
    return Anonymizer(
        detector, detect_workers=workers,
        composite=dataclasses.replace(composite, input_size=input_size, min_synth_px=min_synth_px),
        refine=refine,
        tracker=tracker,
        synthesizer=synthesizer,
        draw=draw,
    )


def detect_split(threads: int | None, workers: int | None = None) -> tuple[int, int]:
    """(frames detected at once, CPU threads each) for ``threads`` in all (None = all cores).

    Two frames at a time with half the threads each beat one frame with all of them: on the
    crowded 720p clip, 2 cores, blur ran at 9.82 fps against 6.22 (benchmarks/bench_stream.py; one
    CenterFace pass scales to a second thread by only ~1.5x, and ffmpeg and the main thread take
    the slack). Each frame in flight holds its own activations (~100 MB at 720p)."""
    total = threads or available_cores()
    if workers is None:
        workers = 2 if total >= 2 else 1
    if workers < 1:
        raise ConfigError(f"detect_workers must be at least 1, got {workers}")
    return workers, max(1, total // workers)


class _Ahead(NamedTuple):
    """A frame read ahead in :func:`run`."""

    index: int
    frame: Frame
    found: Future | None  # of Anonymizer.find(frame); None: a frame between detected ones
    shift: np.ndarray | None  # the picture's move from the frame before (StillCamera.shift)


def run(
    source: Iterable[Frame],
    anonymizer: Anonymizer,
    sink,
    progress: Callable[[FrameResult], None] | None = None,
    detect_workers: int | None = None,
) -> int:
    """Anonymize every frame of ``source`` into ``sink`` (``sink.write(frame)``); returns the count.

    Stages overlap so both cores work: while frame t is tracked and drawn here
    (:meth:`Anonymizer.prepare`), frames t+1 … t+``detect_workers`` are detected in worker threads
    (:meth:`Anonymizer.find` has no state) and frame t-1 is finished, pasted
    (:meth:`Anonymizer.complete`, no state either) and written in another (OpenVINO, onnxruntime,
    OpenCV, torch and the ffmpeg pipes release the GIL). ``detect_workers`` None takes
    ``anonymizer.detect_workers``. Order and results
    are those of calling :meth:`Anonymizer.process` frame by frame, except that a frame's detector
    is told where the tracked faces should be (:meth:`Anonymizer.expected`) from the tracker's state
    when the frame is sent, a few frames before its turn, and except with the tracker's
    ``detect_every`` N > 1: then only every N-th frame (at least every
    :data:`~faceanon.config.DETECT_EVERY_MOVING`-th while the picture moves, and the last, and any
    frame whose picture's move from the one before cannot be read: a cut or a fast pan,
    :class:`~faceanon.tracking.StillCamera`) is detected, and each frame between gets
    :func:`faceanon.tracking.bridge` of the detected frames on either side, their faces moved with
    the picture's shift to this frame (:func:`~faceanon.tracking.moved`) and joined with the bridge
    of the faces where they were (:func:`~faceanon.tracking.joined`: a face that moves with the
    camera). In synth mode (N at most 2) a frame between is one the picture did not move into and
    while no tracked face moves fast (:meth:`~faceanon.tracking.Tracker.fast`), and it gets
    :func:`faceanon.tracking.tween`: each tracked face placed on its track between its detections.
    Up to N x ``detect_workers`` frames are read ahead. The caller owns opening/closing
    source and sink (so it decides what an error or Ctrl-C leaves); an error in any stage is raised here.
    """
    workers = max(1, int(detect_workers or anonymizer.detect_workers))
    tracker = getattr(anonymizer, "tracker", None)
    every = tracker.config.detect_every if tracker is not None else 1  # independent images: each detected
    anonymizer.reset()
    n = 0
    frames = iter(source)
    # Frames read ahead, in stream order; ``found`` (the future of find(frame)) is None for a frame
    # between detected ones (detect_every > 1), which takes its faces from the detected frames on
    # either side.
    ahead: deque[_Ahead] = deque()
    read, last = 0, 0  # frames read; index of the last frame sent to detection
    moving = False  # the picture moved since the last frame sent to detection
    # synth: a frame between places each tracked face on its track (tracking.tween), which needs a
    # still picture and no fast face; the smallest face that can be drawn
    synth = getattr(anonymizer, "mode", None) == "synth" and every > 1
    min_px = anonymizer.composite.min_synth_px if synth else 0.0
    before = _Detected(0, None, [], {})  # the last detected frame prepared (the tracker's state)
    at: dict[int, np.ndarray] = {}  # frame index -> the picture's summed move since frame 0 (cuts add none)

    def find(index: int, frame):
        # where the tracked faces should be by then, from the tracker's state now (this thread)
        for old in [i for i in at if i < before.index]:
            del at[old]
        expected = anonymizer.expected(max(1, index - before.index), at[index] - at[before.index])
        return detect.submit(anonymizer.find, frame, expected)

    def read_ahead() -> None:
        nonlocal read, last, moving
        while sum(e.found is not None for e in ahead) < workers:
            frame = next(frames, None)
            if frame is None:
                if ahead and ahead[-1].found is None:  # the last frame is always detected
                    ahead[-1] = ahead[-1]._replace(found=find(ahead[-1].index, ahead[-1].frame))
                return
            # Detected: the first frame, every `every`-th after the last detected one, and any frame
            # whose picture's move from the one before cannot be read (a cut, a fast pan).
            shift = anonymizer.picture_shift(frame)
            at[read] = at.get(read - 1, np.zeros(2, np.float32)) + (0 if shift is None else shift)
            moving = moving or (shift is not None and bool(shift.any()))
            gap = min(every, DETECT_EVERY_MOVING) if moving else every
            if synth and (moving or tracker.fast(min_px)):
                gap = 1
            detected = read == 0 or shift is None or read - last >= gap
            ahead.append(_Ahead(read, frame, find(read, frame) if detected else None, shift))
            if detected:
                last, moving = read, False
            read += 1

    def finish(prepared: Prepared) -> FrameResult:
        result = anonymizer.complete(prepared)
        sink.write(result.frame)
        return result

    def done(result: FrameResult) -> None:
        nonlocal n
        n += 1
        if progress is not None:
            progress(result)

    with ThreadPoolExecutor(workers, "faceanon-detect") as detect, ThreadPoolExecutor(1, "faceanon-write") as write:
        try:
            read_ahead()
            written = None
            while ahead:
                index, current, found, shift = ahead.popleft()
                read_ahead()
                if found is None:
                    # The regions of the last detected frame (held faces included) joined with the
                    # faces the next detected frame finds, both moved with the picture to this frame.
                    after = next(e for e in ahead if e.found is not None)
                    # the picture's moves from the last detected frame to this one and from here to
                    # the next (a cut adds none: the after frame's faces are then taken as they are)
                    since, to_after = at[index] - at[before.index], at[after.index] - at[index]
                    gap, grow, seen = after.index - before.index, tracker.config.bridge_grow, after.found.result()[0]
                    free = {"detect": 0.0, "refine": 0.0}
                    if synth and not since.any():
                        # each tracked face placed between its detections, on its track (the picture
                        # did not move since the frame before: synth detected it otherwise)
                        placed = tween(before.tracked, before.raw, moved(seen, -to_after), index - before.index, gap,
                                       grow, min_px)
                        faces = Detections(np.array([tr.box for tr in placed], np.float32).reshape(-1, 4),
                                           np.array([tr.score for tr in placed], np.float32))
                        prepared = anonymizer.prepare(current, faces, free, between=True, shift=shift, tracked=placed)
                    else:
                        faces = bridge(moved(before.regions, since), moved(seen, -to_after), gap, grow)
                        if since.any() or to_after.any():
                            # ... and, fail closed, where they would be had they not moved with the
                            # picture: a face that moves with the camera (a selfie, a rider) stays put
                            faces = joined(faces, bridge(before.regions, seen, gap, grow))
                        prepared = anonymizer.prepare(current, faces, free, between=True, shift=shift)
                else:
                    prepared = anonymizer.prepare(current, *found.result(), shift=shift)
                    regions = prepared.regions
                    before = _Detected(index, Detections(regions, np.ones(len(regions), np.float32)),
                                       prepared.tracked, tracker.raw() if synth else {})
                if written is not None:
                    done(written.result())
                # finished, pasted and written in the other thread while the next frame is prepared
                written = write.submit(finish, prepared)
            if written is not None:
                done(written.result())
        finally:
            for e in ahead:
                if e.found is not None:
                    e.found.cancel()
    return n
