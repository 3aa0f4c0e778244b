"""Frozen configuration dataclasses. Plain values only; objects are built from them in one factory
(``faceanon.pipeline.load_anonymizer``). Defaults are the ones the CLI uses.
"""

from __future__ import annotations

from dataclasses import dataclass

MODES = ("synth", "blur", "mosaic", "solid")


@dataclass(frozen=True)
class DetectionConfig:
    """Face detection on full frames.

    threshold: minimum detector score in [0, 1].
    detect_size: run the detector on the frame downscaled so its longer side is this many pixels
        (None = native resolution); boxes are mapped back to full resolution.
    tile: how hard to look for small (distant) faces. "auto": one whole-frame pass plus a recheck
        of weak small candidates on 3x upscaled crops (finds ~20 px faces at 1080p for about the
        cost of one pass); "on": also detect on overlapping 2x-upscaled tiles (~16 px, ~7x the
        cost); "off": one plain pass (~30 px). See benchmarks/bench_small_faces.py.
    tile_size: tile edge in pixels of the detection frame; tile_overlap: fraction of overlap.
    nms_iou: IoU above which two boxes of the same face are merged.
    """

    threshold: float = 0.5
    detect_size: int | None = None
    tile: str = "auto"  # auto | on | off
    tile_size: int = 640
    tile_overlap: float = 0.25
    nms_iou: float = 0.4


@dataclass(frozen=True)
class RefineConfig:
    """Repeated tight detection (paper Algorithm 2, step 2).

    r_thr: R_thr, the face-area / crop-area ratio at which refinement stops.
    max_rounds: limit on re-detection rounds per face (0 disables refinement).
    crop_scale: the crop re-detected on is the face box grown by this factor (square).
    crop_size: the crop is resized to this size (px) before re-detection.
    """

    r_thr: float = 0.35
    max_rounds: int = 3
    crop_scale: float = 2.0
    crop_size: int = 192


@dataclass(frozen=True)
class CompositeConfig:
    """How a replaced face is pasted back (paper Algorithm 2, step 3).

    mode: synth | blur | mosaic | solid.
    mask_scale: the anonymized region is the face box grown by this factor.
    feather: edge feathering as a fraction of the region size.
    input_size: S, the generator's square input size (synth mode).
    color_match: match the synthesized face's colour statistics to the original skin.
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


@dataclass(frozen=True)
class TrackingConfig:
    """Box smoothing and fail-closed hold across video frames.

    iou_match: IoU to associate a detection with a track.
    smoothing: weight of the previous box in the exponential smoothing (0 = no smoothing).
    hold_frames: frames a track keeps being anonymized after its last detection.
    hold_grow: per held frame, the held box grows by this fraction (the face may move).
    """

    iou_match: float = 0.3
    smoothing: float = 0.5
    hold_frames: int = 8
    hold_grow: float = 0.04
