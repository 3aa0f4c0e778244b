"""Part map -> alpha, feathering, colour matching and paste-back: the pixel side of Algorithm 2.

Pure functions over numpy arrays. Conventions: frames and crops are (H, W, 3) uint8 RGB; alpha
mattes are (h, w) float32 in [0, 1]; part maps are (h, w) uint8 labels of
``faceanon.types.PART_LABELS`` (0 = background); integer boxes are ``(x1, y1, x2, y2)`` with
exclusive ends and may reach outside the frame (out-of-frame pixels are padded on read and
dropped on write).

Privacy rule kept here: every matte has alpha == 1 over its *core* (the detected face), so a
detected face is always fully replaced; feathering only ever extends outward from the core.
"""

from __future__ import annotations

import cv2
import numpy as np

from faceanon import geometry
from faceanon.types import EYES

IntBox = tuple[int, int, int, int]


def face_region(face_box, mask_scale: float) -> IntBox:
    """The square region anonymized for one face: the face box grown by ``mask_scale``."""
    return geometry.to_int(geometry.square(geometry.expand(face_box, mask_scale)))


def cut(frame: np.ndarray, box: IntBox, border: int = cv2.BORDER_REPLICATE) -> np.ndarray:
    """Copy of ``frame[y1:y2, x1:x2]`` (an image or a label map); parts outside the frame are filled
    by ``border`` (edge replication, or ``cv2.BORDER_CONSTANT``: zeros)."""
    h, w = frame.shape[:2]
    x1, y1, x2, y2 = box
    pad = (max(0, -y1), max(0, y2 - h), max(0, -x1), max(0, x2 - w))
    inner = frame[max(0, y1) : min(h, y2), max(0, x1) : min(w, x2)]
    if inner.size == 0:
        return np.zeros((y2 - y1, x2 - x1, *frame.shape[2:]), frame.dtype)
    if any(pad):
        return cv2.copyMakeBorder(inner, *pad, borderType=border, value=0)
    return inner.copy()


UPRIGHT_MARGIN = 1.45  # > sqrt(2): a square turned by any angle about its centre stays inside


def upright_cut(frame: np.ndarray, region: IntBox, turn: float, size: int) -> np.ndarray:
    """The square ``region`` of ``frame`` at ``size``², turned by ``turn`` degrees about its centre
    (cv2's sense: positive turns the picture counter-clockwise), so a face tilted by ``turn`` comes
    out upright. The inverse of :func:`from_upright`. Pixels beyond the frame repeat its edge."""
    x1, y1, x2, y2 = region
    side = x2 - x1
    grow = int(np.ceil(side * (UPRIGHT_MARGIN - 1) / 2))
    big = cut(frame, (x1 - grow, y1 - grow, x2 + grow, y2 + grow))
    n = max(size, int(round(big.shape[1] * size / side)))  # downscale once, without aliasing
    interp = cv2.INTER_AREA if n < big.shape[1] else cv2.INTER_LINEAR
    small = cv2.resize(big, (n, n), interpolation=interp)
    m = cv2.getRotationMatrix2D((n / 2, n / 2), turn, size / side * big.shape[1] / n)
    m[:, 2] += size / 2 - n / 2
    return cv2.warpAffine(small, m, (size, size), flags=cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE)


def from_upright(image: np.ndarray, size: tuple[int, int], turn: float, *, border=cv2.BORDER_REPLICATE) -> np.ndarray:
    """An :func:`upright_cut` image (S², any channels) back in its region's own pixels (``size`` =
    (w, h)): turned back by ``turn`` degrees and scaled. ``border``: what lies outside the turned
    square (cv2.BORDER_CONSTANT gives 0, for a matte)."""
    s = image.shape[0]
    w, h = size
    m = cv2.getRotationMatrix2D((s / 2, s / 2), turn, 1.0) @ np.array(
        [[s / w, 0, 0], [0, s / h, 0], [0, 0, 1]], np.float64)
    return cv2.warpAffine(image, m, (w, h), flags=cv2.INTER_LINEAR | cv2.WARP_INVERSE_MAP,
                          borderMode=border, borderValue=0)


def visible_fraction(box: IntBox, width: int, height: int) -> float:
    """Share of ``box``'s area that lies inside a ``width`` x ``height`` frame."""
    x1, y1, x2, y2 = box
    inside = max(0, min(x2, width) - max(x1, 0)) * max(0, min(y2, height) - max(y1, 0))
    return inside / max(1, (x2 - x1) * (y2 - y1))


def _smoothstep(t: np.ndarray) -> np.ndarray:
    t = np.clip(t, 0.0, 1.0)
    return (t * t * (3 - 2 * t)).astype(np.float32)


def box_alpha(region: IntBox, core_box, feather_px: float) -> np.ndarray:
    """Matte over ``region``: 1 inside ``core_box`` (frame px), falling smoothly to 0 over
    ``feather_px`` outside it, with rounded outer corners. Used by blur/mosaic/solid and as the
    fail-closed fallback: the whole detected box is covered."""
    x1, y1, x2, y2 = region
    ys = np.arange(y1, y2, dtype=np.float32)[:, None] + 0.5
    xs = np.arange(x1, x2, dtype=np.float32)[None, :] + 0.5
    c = geometry.as_boxes(core_box)[0]
    dx = np.maximum(np.maximum(c[0] - xs, xs - c[2]), 0.0)
    dy = np.maximum(np.maximum(c[1] - ys, ys - c[3]), 0.0)
    dist = np.sqrt(dx * dx + dy * dy)
    if feather_px <= 0:
        return (dist <= 0).astype(np.float32)
    return 1.0 - _smoothstep(dist / feather_px)


def ellipse_alpha(region: IntBox, core_box) -> np.ndarray:
    """Matte over ``region`` that is 1 inside the ellipse inscribed in ``core_box`` and 0 outside
    (hard edge: it is combined with a feathered part-map matte, see :func:`part_alpha`)."""
    x1, y1, x2, y2 = region
    ys = np.arange(y1, y2, dtype=np.float32)[:, None] + 0.5
    xs = np.arange(x1, x2, dtype=np.float32)[None, :] + 0.5
    cx, cy, w, h = (float(v[0]) for v in geometry.center_size(core_box))
    r = ((xs - cx) / max(w / 2, 1e-3)) ** 2 + ((ys - cy) / max(h / 2, 1e-3)) ** 2
    return (r <= 1.0).astype(np.float32)


def edge_ramp(size: tuple[int, int], feather_px: float) -> np.ndarray:
    """(h, w) matte that is 1 inside and falls smoothly to 0 over ``feather_px`` at the border, so
    a region's content never ends in a hard seam at the region's edge."""
    w, h = size
    if feather_px <= 0:
        return np.ones((h, w), np.float32)
    ys = np.minimum(np.arange(h), np.arange(h)[::-1]).astype(np.float32)[:, None] + 0.5
    xs = np.minimum(np.arange(w), np.arange(w)[::-1]).astype(np.float32)[None, :] + 0.5
    return _smoothstep(np.minimum(xs, ys) / feather_px)


def part_alpha(parts: np.ndarray, size: tuple[int, int], feather_px: float) -> np.ndarray:
    """B(G(f_D)) of Algorithm 2 as a soft matte: 1 where the part map is not background.

    ``parts`` (S, S) uint8 labels are resized (nearest) to ``size = (w, h)``; the binary mask is
    grown by half the feather and blurred so the synthesized face blends into the kept background.
    """
    mask = (parts != 0).astype(np.uint8)
    mask = cv2.resize(mask, size, interpolation=cv2.INTER_NEAREST).astype(np.float32)
    if feather_px >= 1:
        k = int(feather_px) | 1
        mask = cv2.dilate(mask, cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (k, k)))
        mask = cv2.GaussianBlur(mask, (0, 0), sigmaX=feather_px / 2)
    return np.clip(mask, 0.0, 1.0)


def color_match(src: np.ndarray, ref: np.ndarray, mask: np.ndarray) -> np.ndarray:
    """``src`` with its per-channel mean/std in Lab matched to ``ref``'s, both measured where
    ``mask`` > 0.5 (the face skin). Keeps a synthesized face from looking pasted on."""
    m = mask > 0.5
    if m.sum() < 16:
        return src
    s = cv2.cvtColor(src, cv2.COLOR_RGB2LAB).astype(np.float32)
    r = cv2.cvtColor(ref, cv2.COLOR_RGB2LAB).astype(np.float32)
    s_mean, s_std = s[m].mean(0), s[m].std(0) + 1e-3
    r_mean, r_std = r[m].mean(0), r[m].std(0) + 1e-3
    # Limit the std ratio: matching a flat region's std would amplify noise.
    ratio = np.clip(r_std / s_std, 0.5, 2.0)
    out = (s - s_mean) * ratio + r_mean
    return cv2.cvtColor(np.clip(out, 0, 255).astype(np.uint8), cv2.COLOR_LAB2RGB)


def tone_match(src: np.ndarray, ref: np.ndarray, mask: np.ndarray) -> np.ndarray:
    """``src`` shifted in Lab so that its mean where ``mask`` > 0.5 is ``ref``'s there: the redrawn
    face keeps the original's overall skin tone and exposure (the rest of the body and the ears
    still show them), while its own contrast, shading and features stay. Each mean leaves out the
    darkest :data:`TONE_DARKEST` of its own pixels (by L): brows, lashes, nostrils and hair strands
    that a skin mask drawn from the new face's part map still holds over the original, which
    otherwise darken the target wherever they lie apart from the drawing's own."""
    m = mask > 0.5
    if m.sum() < 16:
        return src
    s = cv2.cvtColor(src, cv2.COLOR_RGB2LAB).astype(np.float32)
    r = cv2.cvtColor(ref, cv2.COLOR_RGB2LAB)
    shift = _light_mean(r[m]) - _light_mean(s[m])
    return cv2.cvtColor(np.clip(np.rint(s + shift), 0, 255).astype(np.uint8), cv2.COLOR_LAB2RGB)


TONE_DARKEST = 0.1
"""Share of the darkest pixels :func:`tone_match` leaves out of each mean. Chosen with
``benchmarks/bench_tone.py`` on openpeople's 226 faces (the training set's invented people), ΔE of
the new skin to the old, over the skin mask: all its pixels 3.09; the darkest 5 % out (and the
lightest 5 %) 2.66; 10 % (and 5 %) 2.27; 10 % (and 1 %) 2.06; **10 %** 2.03; 15 % (and 10 %) 2.48;
25 % (and 15 %) 2.57."""


def _light_mean(lab: np.ndarray) -> np.ndarray:
    """(3,) mean of (N, 3) Lab pixels without the darkest :data:`TONE_DARKEST` of them."""
    lab = lab.astype(np.float32)
    keep = lab[:, 0] >= np.quantile(lab[:, 0], TONE_DARKEST)
    return lab[keep].mean(0) if keep.sum() >= 16 else lab.mean(0)


BLUR_PX = 48  # faces larger than this are blurred downscaled to it (see blurred)


def blurred(crop: np.ndarray, face_px: float) -> np.ndarray:
    """Heavy blur for a face ``face_px`` wide: downscale to ~6 px across the face, upscale, and
    Gaussian-smooth, so no identity detail survives whatever the face size. A face larger than
    ``BLUR_PX`` is blurred at that size and scaled back, which leaves as little detail and keeps the
    cost proportional to the region's area (at full size the Gaussian's radius grows with the face)."""
    k = BLUR_PX / face_px
    if k < 1.0:
        h, w = crop.shape[:2]
        small = cv2.resize(crop, (max(1, round(w * k)), max(1, round(h * k))), interpolation=cv2.INTER_AREA)
        return cv2.resize(blurred(small, BLUR_PX), (w, h), interpolation=cv2.INTER_LINEAR)
    h, w = crop.shape[:2]
    f = max(1.0, face_px / 6.0)
    small = cv2.resize(crop, (max(1, round(w / f)), max(1, round(h / f))), interpolation=cv2.INTER_AREA)
    up = cv2.resize(small, (w, h), interpolation=cv2.INTER_LINEAR)
    return cv2.GaussianBlur(up, (0, 0), sigmaX=max(1.0, face_px / 12.0))


def mosaic(crop: np.ndarray, face_px: float, blocks: int = 8) -> np.ndarray:
    """Pixelation with ``blocks`` blocks across the face."""
    h, w = crop.shape[:2]
    f = max(1.0, face_px / blocks)
    small = cv2.resize(crop, (max(1, round(w / f)), max(1, round(h / f))), interpolation=cv2.INTER_AREA)
    return cv2.resize(small, (w, h), interpolation=cv2.INTER_NEAREST)


def solid(crop: np.ndarray, color: tuple[int, int, int] = (0, 0, 0)) -> np.ndarray:
    out = np.empty_like(crop)
    out[:] = color
    return out


def paste(frame: np.ndarray, region: IntBox, content: np.ndarray, alpha: np.ndarray) -> None:
    """Blend ``content`` into ``frame`` over ``region`` **in place**: out = a·content + (1−a)·frame.

    Pixels where ``alpha == 0`` (and everything outside ``region``) stay byte-identical; pixels
    where ``alpha == 1`` become exactly ``content``. The parts of ``region`` outside the frame are
    dropped.
    """
    h, w = frame.shape[:2]
    x1, y1, x2, y2 = region
    fx1, fy1, fx2, fy2 = max(0, x1), max(0, y1), min(w, x2), min(h, y2)
    if fx2 <= fx1 or fy2 <= fy1:
        return
    sl = (slice(fy1 - y1, fy2 - y1), slice(fx1 - x1, fx2 - x1))
    dst = frame[fy1:fy2, fx1:fx2]
    src = content[sl]
    if src.dtype != np.uint8:
        src = np.clip(np.rint(src), 0, 255).astype(np.uint8)
    a = np.ascontiguousarray(alpha[sl], dtype=np.float32)
    # One pass in OpenCV (5x numpy's float blend on a 196 px region): (a·src + (1−a)·dst) / (1 + 1e-5),
    # rounded, so a = 0 gives dst and a = 1 gives src exactly (|x| · 1e-5 < 0.5 for uint8).
    frame[fy1:fy2, fx1:fx2] = cv2.blendLinear(np.ascontiguousarray(src), np.ascontiguousarray(dst), a, 1.0 - a)


def _noise_level(img: np.ndarray, where: np.ndarray) -> float:
    """Robust noise level of the grey image: the median absolute high-pass value (grey minus a
    σ = 1 px blur) / 0.6745, so edges and texture (eyes, beard) do not count as noise."""
    grey = cv2.cvtColor(img, cv2.COLOR_RGB2GRAY).astype(np.float32)
    hp = np.abs(grey - cv2.GaussianBlur(grey, (0, 0), sigmaX=1.0))[where]
    if hp.size > 8192:  # a regular subsample: the median of a large face's pixels hardly moves
        hp = hp[:: hp.size // 4096]
    return float(np.median(hp) / 0.6745) if hp.size else 0.0


def _detail(img: np.ndarray, where: np.ndarray) -> float:
    """Variance of the Laplacian of the grey image inside ``where`` (edges, texture, grain)."""
    grey = cv2.cvtColor(img, cv2.COLOR_RGB2GRAY).astype(np.float32)
    return float(cv2.Laplacian(grey, cv2.CV_32F)[where].var())


def match_sharpness(face: np.ndarray, original: np.ndarray, mask: np.ndarray, max_amount: float) -> np.ndarray:
    """``face`` (a synthesized crop resized to the frame) sharpened inside ``mask`` until its detail
    (:func:`_detail`, over the mask's inner part) reaches that of ``original`` there, by an unsharp
    mask (σ = 1 px) of amount ``a = sqrt(want / have) - 1`` (the high band grows by 1 + a), at most
    ``max_amount`` (the caller's cap; see :func:`sharpen_cap`). A face upscaled from the generator's
    S px is softer than the frame, and G^s's drawing is softer than a photo even shrunk; only one
    number of the original (how sharp it is) is read, nothing of its shape."""
    if max_amount <= 0.0:
        return face
    inner = cv2.erode((mask > 0.5).astype(np.uint8), np.ones((5, 5), np.uint8)) > 0
    if inner.sum() < 16:
        return face
    have, want = _detail(face, inner), _detail(original, inner)
    if have <= 1e-6 or want <= have:
        return face
    amount = min(max_amount, float(np.sqrt(want / have)) - 1.0)
    out = face.astype(np.float32)
    high = out - cv2.GaussianBlur(out, (0, 0), sigmaX=1.0)
    out += amount * high * np.clip(mask, 0, 1)[..., None]
    return np.clip(np.rint(out), 0, 255).astype(np.uint8)


def sharpen_cap(upscale: float) -> float:
    """The largest :func:`match_sharpness` amount for a synthesis resized ``upscale`` x to the frame:
    ``SHARPEN_BASE + SHARPEN_SLOPE * (upscale - 1)`` for an upscaled face, at most 0.8, and
    ``SHARPEN_BASE`` for a face drawn at S and shrunk (most video faces: under ~98 px).

    Upscaled, chosen on the tuning photos (``bench_natural.py --photos tune``, faces upscaled
    ~1.2x, OpenVINO engine), base / slope -> KID ratio, detail, flicker: 0 / 0.3 (before) 0.024,
    0.470, 1.64; 0.1 / 0.3 0.021, 0.501, 1.67; 0.2 / 0.3 0.019, 0.534, 1.69; 0.8 / 0 0.011, 0.584,
    1.75. Sharper is more real here, but each step adds flicker (the amount follows each frame's
    noise), so the middle one. Shrunk faces were not sharpened before, but a drawing shrunk to a
    ~60 px face is still softer than the photo (``--scale 0.5``, tuning photos, a cap for shrunk
    faces only: 0 / 0.15 / 0.3 / 0.5 -> KID ratio 0.012 / 0.006 / 0.003 / 0.002, detail 0.519 /
    0.606 / 0.705 / 0.806, walking flicker 0.90 / 0.94 / 0.96 / 0.99), so they get the same floor."""
    return min(0.8, SHARPEN_BASE + SHARPEN_SLOPE * max(0.0, upscale - 1.0))


SHARPEN_BASE = 0.2
SHARPEN_SLOPE = 0.3


def match_grain(face: np.ndarray, original: np.ndarray, mask: np.ndarray, rng: np.random.Generator,
                max_sigma: float = 3.0) -> np.ndarray:
    """``face`` (a synthesized crop resized to the frame) given the frame's own grain inside
    ``mask`` (> 0.5): grey grain so that its noise level (:func:`_noise_level`) matches that of
    ``original`` inside the mask (the original face's own fine grain; capped at ``max_sigma`` grey
    levels). The grain is white: one standard-normal value per pixel of the crop, drawn from ``rng``
    (the pipeline seeds a new one for each face in each frame of a video, as sensor noise is).
    A 64-128 px synthesized face on a sharp, noisy frame otherwise looks pasted on.

    The grain is drawn at the crop's own size, never resized: a pattern stretched to a large crop
    has most of its energy below the 1-px band that sets its level, and scaled to that level it
    was 3x (600 px crop) to 6x (900 px) too strong, a blotchy sand over full-frame faces
    (``benchmarks/bench_face_sizes.py``)."""
    where = mask > 0.5
    if where.sum() < 16:
        return face
    # the original face's own fine-grain level (robust: edges do not count), capped
    target = min(max_sigma, _noise_level(original, where))
    have = _noise_level(face, where)
    if target <= have:
        return face
    out = face.astype(np.float32)
    grain = rng.standard_normal(face.shape[:2], dtype=np.float32)
    hp = grain - cv2.GaussianBlur(grain, (0, 0), sigmaX=1.0)
    level = float(np.median(np.abs(hp[where])) / 0.6745) + 1e-6
    grain *= np.sqrt(target ** 2 - have ** 2) / level
    out += (grain * np.clip(mask, 0, 1))[..., None]
    return np.clip(np.rint(out), 0, 255).astype(np.uint8)


EYE_MEDIAN = 5


def calm_eye_colour(face: np.ndarray, parts: np.ndarray, k: int = EYE_MEDIAN) -> np.ndarray:
    """``face`` ((S, S, 3) uint8, as G^s drew it) with the colour inside its eyes (``parts`` == eyes,
    grown by 2 px) median-filtered over ``k`` x ``k`` px, lightness untouched. G^s leaves pink and
    green dots in the eyes, which the upscale to a large face shows; a median removes a dot and
    keeps the iris's and the lid's colour.

    Tuning photos (CelebA 000800-000899, 60 faces; scratch script): the mean distance of a pixel's
    (a, b) from its 5 x 5 median inside the eyes is 1.85 in the photos and 4.07 in the drawings;
    k = 3 gives 2.07 and leaves most dots, k = 5 gives 1.32 and removes them."""
    near = cv2.dilate((parts == EYES).astype(np.uint8), np.ones((5, 5), np.uint8))
    if not near.any():
        return face
    lab = cv2.cvtColor(face, cv2.COLOR_RGB2LAB)
    calm = lab.copy()
    for c in (1, 2):
        calm[..., c] = cv2.medianBlur(np.ascontiguousarray(lab[..., c]), k)
    w = cv2.GaussianBlur(near.astype(np.float32), (0, 0), 1.0)[..., None]
    calm = cv2.cvtColor(calm, cv2.COLOR_LAB2RGB).astype(np.float32)
    return np.rint(w * calm + (1 - w) * face.astype(np.float32)).astype(np.uint8)


def grow_alpha(mask: np.ndarray, feather_px: float) -> np.ndarray:
    """A matte that is ``mask`` (soft, [0, 1]) where it is, falling smoothly to 0 over
    ``feather_px`` outside it (never below ``mask``: feathering only extends outward)."""
    if feather_px < 1:
        return mask.astype(np.float32)
    k = int(feather_px) | 1
    grown = cv2.dilate(mask.astype(np.float32), cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (k, k)))
    return np.maximum(mask, cv2.GaussianBlur(grown, (0, 0), sigmaX=feather_px / 2)).astype(np.float32)
