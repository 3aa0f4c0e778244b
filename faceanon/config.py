"""Frozen configuration dataclasses. Plain values only; objects are built from them in one factory
(``faceanon.pipeline.load_anonymizer``). Defaults are the ones the CLI uses.
"""

from __future__ import annotations

from dataclasses import dataclass

from faceanon.errors import ConfigError

MODES = ("synth", "blur", "mosaic", "solid")
MIN_SYNTH_PX = 16  # the smallest min_synth_px accepted: below it G^s has nothing to work with
TILE_MODES = ("auto", "on", "off")
PRECISIONS = ("auto", "bf16", "fp32", "int8")


@dataclass(frozen=True)
class DetectionConfig:
    """Face detection on full frames.

    threshold: minimum detector score, strictly between 0 and 1 (0 would take every heatmap cell
        for a face, 1 would find none).
    precision: "auto" is "bf16" where that runs (OpenVINO installed, CPU with bf16 kernels, no CUDA
        detector), else "fp32". "bf16" runs weights/centerface.onnx through OpenVINO in bf16
        (AMX / AVX512-BF16): 2.1-2.2x onnxruntime fp32 per frame (benchmarks/bench_detector.py)
        and no face fewer at any height (benchmarks/bench_small_faces.py, README "Speed"). "fp32"
        runs the same file in float32 (onnxruntime or cv2.dnn); "int8" runs the whole-frame pass on
        weights/centerface_int8.onnx (static QDQ, per channel: faster on CPUs with VNNI/AMX) and the
        small crops on fp32. Not the default: it finds fewer 16-20 px faces
        (benchmarks/bench_small_faces.py). opencv and CUDA always run fp32.
    detect_size: run the detector on the frame downscaled so its longer side is this many pixels
        (None = native resolution); boxes are mapped back to full resolution.
    tile: how hard to look for small (distant) faces. "auto": one whole-frame pass plus a recheck
        of weak small candidates on 3x upscaled crops (finds ~20 px faces at 1080p for about the
        cost of one pass); "on": also detect on overlapping 2x-upscaled tiles (~16 px, ~7x the
        cost); "off": one plain pass (~30 px). See benchmarks/bench_small_faces.py.
    tile_size: tile edge in pixels of the detection frame; tile_overlap: fraction of overlap.
    nms_iou: IoU above which two boxes of the same face are merged.

    Every value is checked here, once (:class:`~faceanon.errors.ConfigError`, one line).
    """

    threshold: float = 0.5
    precision: str = "auto"
    detect_size: int | None = None
    tile: str = "auto"  # auto | on | off
    tile_size: int = 640
    tile_overlap: float = 0.25
    nms_iou: float = 0.4

    def __post_init__(self) -> None:
        if not 0.0 < self.threshold < 1.0:
            raise ConfigError(f"detection threshold must be between 0 and 1, got {self.threshold}")
        if self.precision not in PRECISIONS:
            raise ConfigError(f"detector precision must be {' or '.join(PRECISIONS)}, got {self.precision!r}")
        if self.detect_size is not None and self.detect_size < 32:
            raise ConfigError(f"detect size must be at least 32 pixels, got {self.detect_size}")
        if self.tile not in TILE_MODES:
            raise ConfigError(f"tile must be {', '.join(TILE_MODES)}, got {self.tile!r}")
        if self.tile_size < 32 or not 0.0 <= self.tile_overlap < 1.0:
            raise ConfigError(f"tiles need tile_size >= 32 and tile_overlap in [0, 1), got {self.tile_size}, "
                              f"{self.tile_overlap}")
        if not 0.0 < self.nms_iou <= 1.0:
            raise ConfigError(f"nms_iou must be in (0, 1], got {self.nms_iou}")


@dataclass(frozen=True)
class RefineConfig:
    """Repeated tight detection (paper Algorithm 2, step 2).

    r_thr: R_thr, the face-area / crop-area ratio at which refinement stops.
    max_rounds: limit on re-detection rounds per face (0 disables refinement).
    crop_scale: the crop re-detected on is the face box grown by this factor (square).
    crop_size: the crop is resized to this size (px) before re-detection.
    tight_px: faces at least this tall in the frame get no round: round 1's crop (``crop_scale`` x
        the face, resized to ``crop_size``) would show them at no more pixels than the frame
        already did, so the detector cannot tighten their box (None: crop_size / crop_scale).
    min_px: faces shorter than this get no round either: the pipeline sets it below
        ``CompositeConfig.min_synth_px``, since such faces are blurred over the detector's own box
        and have no G to feed (0: refine every face).
    """

    r_thr: float = 0.35
    max_rounds: int = 3
    crop_scale: float = 2.0
    crop_size: int = 192
    tight_px: float | None = None
    min_px: float = 0.0

    def __post_init__(self) -> None:
        if not 0.0 < self.r_thr <= 1.0:
            raise ConfigError(f"R_thr must be in (0, 1], got {self.r_thr}")
        if self.max_rounds < 0 or self.crop_scale < 1.0 or self.crop_size < 32:
            raise ConfigError(f"refine needs max_rounds >= 0, crop_scale >= 1 and crop_size >= 32, got "
                              f"{self.max_rounds}, {self.crop_scale}, {self.crop_size}")

    @property
    def tight(self) -> float:
        return self.crop_size / self.crop_scale if self.tight_px is None else float(self.tight_px)


DETECT_EVERY_CLASSIC = 2
"""blur, mosaic, solid in a video run: the detector runs on every 2nd frame (and on each frame after
a cut or a fast pan); a frame between covers every face found on either side of it, along its path
and moved with the camera (:func:`faceanon.tracking.bridge`, :class:`faceanon.tracking.StillCamera`).
Every 3rd frame (the default for one version) lost a 20-px face that the detector finds in only a
quarter of the frames: on the crowded 720p clip at its full 300 frames (benchmarks/bench_misses.py
--clips crowd300) it left 52 face-frames of 3600 uncovered, against 15 at every 2nd frame and 20
at every frame; every 2nd frame also misses no more than every 3rd on the four shorter stress clips
(60 against 70 face-frames). README "Speed: back to every 2nd frame"."""


DETECT_EVERY_MOVING = 2
"""While the picture moves (a shaking or panning camera, :class:`faceanon.tracking.StillCamera`), a
video run detects at least every this many frames, whatever ``detect_every`` says: a frame between
is then bridged through the camera's measured move, and the tracker's hold follows the camera less
well. Strict misses of the shake clip (benchmarks/bench_misses.py, shake4): 6 of 1440 detecting
every 2nd frame, 34 every 3rd."""


DETECT_EVERY_SYNTH = 2
"""synth in a video run: the detector runs on every 2nd frame while the camera is still and no
tracked face moves fast; each frame between places every tracked face between its detections on
either side (:func:`faceanon.tracking.tween`), so it keeps its track and drawing, and blurs what
cannot be placed (a face that came into view, a fast one). Every frame is detected while the picture
moves or a face moves faster than :data:`faceanon.tracking.TWEEN_SPEED`. More than 2 is refused:
a box placed across a longer gap is no longer a detection (G needs a crop full of the face)."""


def resolve_detect_every(mode: str, detect_every: int | None) -> int:
    """``TrackingConfig.detect_every`` for ``mode``: None takes :data:`DETECT_EVERY_CLASSIC` for
    the classic modes and :data:`DETECT_EVERY_SYNTH` for synth, which takes 1 or 2."""
    if detect_every is None:
        return DETECT_EVERY_SYNTH if mode == "synth" else DETECT_EVERY_CLASSIC
    TrackingConfig(detect_every=detect_every)  # checks the value (>= 1)
    if mode == "synth" and detect_every > DETECT_EVERY_SYNTH:
        raise ConfigError(f"--detect-every {detect_every}: synth mode takes 1 or {DETECT_EVERY_SYNTH} "
                          "(blur, mosaic and solid take more)")
    return int(detect_every)


SYNTH_EVERY = 3
"""A tracked face is redrawn by G/G^s every this many frames (``--synth-every``); in between its
last drawing is pasted into the current crop (:attr:`faceanon.synthesis.Synthesizer.every`). The
drawing is a running mean with weight 0.8 on the past anyway, so a redraw moves it by a fifth of
the change: on the crowded clip the default mode ran 2.98 -> 4.17 fps from 1 to 2
(benchmarks/bench_stream.py), and the CLI took 68.5-78.4 s against 87.0-92.9 s from 2 to 3 (two
runs each, alternating; 4: 74.4-74.7 s), with the same flicker on 10 tuning photos: held still
1.24 / 1.24, talking 0.81 / 0.84, moving 1.5 px per frame 3.38 / 3.35 (motion-compensated change in
the face box, output / input; a scratch script).
With ``every`` > 1 a face due on schedule is redrawn only if its crop changed since its last drawing
(:data:`faceanon.synthesis.STILL`): a still face keeps its drawing (and its crop, see
:data:`faceanon.pipeline.REGION_SLACK`)."""


@dataclass(frozen=True)
class CompositeConfig:
    """How a replaced face is pasted back (paper Algorithm 2, step 3).

    mode: synth | blur | mosaic | solid.
    mask_scale: the anonymized region is the face box grown by this factor.
    feather: edge feathering as a fraction of the region size.
    input_size: S, the generator's square input size (synth mode).
    color_match: match the synthesized face's colour to the original: Lab mean and spread of the
        skin (paper G^s); the Lab mean of the redrawn region, i.e. skin tone and exposure (context G^s).
    min_synth_px: in synth mode, faces shorter than this are blurred instead (fail closed: below
        it G^s keeps too much of a face's identity, weights/README.md). ``load_anonymizer`` always
        sets it by parts mode (pipeline.MIN_SYNTH_DONOR / MIN_SYNTH_OWN); 64 is the own-parts floor.
    """

    mode: str = "blur"
    mask_scale: float = 1.3
    feather: float = 0.12
    input_size: int = 64
    color_match: bool = True
    min_synth_px: int = 64

    def __post_init__(self) -> None:
        if self.mode not in MODES:
            raise ConfigError(f"unknown mode '{self.mode}' (choose from {', '.join(MODES)})")
        if self.mask_scale < 1.0:
            raise ConfigError(f"--mask-scale must be at least 1.0 (the detected box), got {self.mask_scale}")
        if self.min_synth_px < MIN_SYNTH_PX:
            raise ConfigError(f"--min-synth-size must be at least {MIN_SYNTH_PX} pixels, got {self.min_synth_px}")
        if self.feather < 0 or self.input_size < 16:
            raise ConfigError(f"feather must be >= 0 and input_size >= 16, got {self.feather}, {self.input_size}")


@dataclass(frozen=True)
class TrackingConfig:
    """Box smoothing and fail-closed hold across video frames.

    iou_match: IoU to associate a detection with a track.
    smoothing: weight of the previous box in the exponential smoothing (0 = no smoothing).
    hold_frames: frames a track keeps being anonymized after its last detection.
    hold_grow: per held frame, the held box grows by this fraction of its last detected size (the
        face may move), up to ``hold_grow_max`` in all.
    hold_speed: the held box moves with the face's last centre velocity, limited to this fraction
        of its size per frame (a jittery last match cannot throw the box across the frame), and
        still covers where the face was last seen (that move may have been the camera's): a held
        box spans at most ``hold_speed`` x ``hold_frames`` + 1 face sizes on each axis, times
        1 + ``hold_grow_max``, so the cost of anonymizing it stays bounded by the face's.
    detect_every: in a video run (:func:`faceanon.pipeline.run`), detect every this many frames;
        the frames between get the faces of the detected frames on both sides of them, joined and
        grown by ``bridge_grow`` of the face's size per side and frame (:func:`faceanon.tracking.bridge`).
        1 detects every frame. synth takes at most 2 (:data:`DETECT_EVERY_SYNTH`), and places each
        face of a frame between on its track (:func:`faceanon.tracking.tween`).
    """

    iou_match: float = 0.3
    smoothing: float = 0.5
    hold_frames: int = 8
    hold_grow: float = 0.04
    hold_grow_max: float = 0.25
    hold_speed: float = 0.25
    detect_every: int = 1
    bridge_grow: float = 0.1

    def __post_init__(self) -> None:
        if self.hold_frames < 0 or min(self.hold_grow, self.hold_grow_max, self.hold_speed, self.bridge_grow) < 0:
            raise ConfigError("hold_frames, hold_grow, hold_grow_max, hold_speed and bridge_grow must be >= 0")
        if self.detect_every < 1:
            raise ConfigError(f"--detect-every must be at least 1, got {self.detect_every}")


PICK = 4
"""Donors drawn for each new face (``--pick``; :mod:`faceanon.picker`): the N a face recogniser
predicts least like the original, from one embedding of it, are drawn and the drawing it finds
least like the original is kept (once per tracked face). 1: the predicted donor, no extra drawing;
0: donor ``track id % K``, no recogniser. On the 100 tuning photos (CelebA 000800-000899, 128
donors) dlib's mean distance to the original was 0.814 / 0.819 / 0.825 for 1 / 2 / 4, and 0.823
for a real stranger's face pasted crudely (weights/README.md, "The donor picker, second version")."""

SYNTH_PRECISION = "float"
"""G / G^s precision on the CPU (``--synth-precision``; :data:`faceanon.synthesis.PRECISIONS`).
Float by default: the int8 files draw a face 1.3-1.4x faster on a CPU with VNNI, but at 100 % zoom
their skin is mottled with dark and red blotches that float's is not (grids of held-out and tuning
CelebA photos, ``bench_natural.py --precision float --precision int8 --save DIR``; KID ratio 0.029
against 0.015 on the 100 held-out photos). "auto" (int8 where the CPU has VNNI / AMX-INT8) and
"int8" are for users who want the speed."""
