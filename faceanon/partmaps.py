"""Pure functions over part maps: (S, S) uint8 labels of ``faceanon.types.PART_LABELS``.

The face hull and its box, the majority filter against G's dotted pattern, donor parts
(:func:`transplant_parts`) and the face mask G^s redraws (:func:`face_mask`). numpy + cv2 only.
"""

from __future__ import annotations

import cv2
import numpy as np

from faceanon.types import N_PARTS, PART_LABELS, SKIN

# The face proper (its outline is kept from G's map) and the parts inside it that carry identity.
INNER = tuple(PART_LABELS.index(n) for n in ("nose", "eyes", "eyebrows", "mouth", "lip", "eyeglass"))
FACE = (SKIN, *INNER)


def _largest(mask: np.ndarray, min_area: float) -> np.ndarray | None:
    """(S, S) bool: the largest 8-connected region of ``mask``, or None when it has fewer than
    ``min_area`` pixels (or there is none)."""
    n, cc, stats, _ = cv2.connectedComponentsWithStats(mask.astype(np.uint8), connectivity=8)
    if n < 2:
        return None
    k = 1 + int(np.argmax(stats[1:, cv2.CC_STAT_AREA]))
    return cc == k if stats[k, cv2.CC_STAT_AREA] >= min_area else None


def face_hull(labels: np.ndarray, min_share: float = 0.05) -> np.ndarray | None:
    """(S, S) bool: convex hull of the largest connected face region (skin and inner parts) of a
    part map, or None when there is none covering ``min_share`` of the map. The hull ignores the
    isolated hair/neck pixels G scatters over the skin."""
    region = _largest(np.isin(labels, FACE), min_share * labels.size)
    if region is None:
        return None
    # The hull of a region is the hull of its outer boundary: the contour's points (a few dozen)
    # give the same polygon as all the region's pixels (thousands), 6x faster.
    contours, _ = cv2.findContours(region.astype(np.uint8), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
    hull = np.zeros(labels.shape, np.uint8)
    cv2.fillConvexPoly(hull, cv2.convexHull(np.concatenate(contours)), 1)
    return hull.astype(bool)


def _of(labels: np.ndarray, wanted) -> np.ndarray:
    """``np.isin(labels, wanted)`` for a part map, by table lookup (several times faster)."""
    table = np.zeros(N_PARTS, bool)
    table[list(wanted)] = True
    return table[labels]


def _known_hull(labels: np.ndarray, hull: np.ndarray | None) -> np.ndarray | None:
    """``hull`` as given by a caller that computed it (all False: no face), else :func:`face_hull`."""
    if hull is None:
        return face_hull(labels)
    return hull if hull.any() else None


def _per_label(labels: np.ndarray, op) -> np.ndarray:
    """``op`` applied to each label's indicator image (float32, H x W x N_PARTS), then the arg-max."""
    return np.argmax(op(np.eye(N_PARTS, dtype=np.float32)[labels]), axis=-1).astype(np.uint8)


def majority(labels: np.ndarray, k: int) -> np.ndarray:
    """k x k majority (mode) filter of a part map."""
    return _per_label(labels, lambda x: cv2.blur(x, (k, k), borderType=cv2.BORDER_REPLICATE))


def resize_labels(labels: np.ndarray, size: int) -> np.ndarray:
    """A part map resized to (size, size): each label's indicator resized linearly, then the
    arg-max, so part edges stay smooth instead of turning into nearest-neighbour steps."""
    return _per_label(labels, lambda x: cv2.resize(x, (size, size), interpolation=cv2.INTER_LINEAR))


def hull_box(hull: np.ndarray) -> tuple[int, int, int, int]:
    """(x0, y0, x1, y1), inclusive, of a face hull's pixels."""
    ys, xs = np.nonzero(hull)
    return int(xs.min()), int(ys.min()), int(xs.max()), int(ys.max())


def donor_box(donor: np.ndarray) -> tuple[int, int, int, int]:
    """The face box (:func:`hull_box`) of a donor part map; ValueError when it has no face."""
    h = face_hull(donor)
    if h is None:
        raise ValueError("donor part map has no face region")
    return hull_box(h)


EYES = PART_LABELS.index("eyes")
MOUTH = tuple(PART_LABELS.index(n) for n in ("mouth", "lip"))
INSIDE = PART_LABELS.index("mouth")  # the inner mouth: teeth, tongue, the dark between the lips
LIP = PART_LABELS.index("lip")
HAIR = PART_LABELS.index("hair")
BROWS = PART_LABELS.index("eyebrows")


def lab_model(px: np.ndarray, *, trim: bool = False, min_px: int = 30) -> tuple[np.ndarray, np.ndarray] | None:
    """Mean and inverse covariance of (N, 3) CIE Lab pixels (None for fewer than ``min_px``), the
    covariance floored because lightness varies with shading more than a, b. ``trim``: fit only
    the central 80 % in lightness (no shadows or highlights)."""
    px = np.asarray(px, np.float32).reshape(-1, 3)
    if len(px) < min_px:
        return None
    if trim:
        lo, hi = np.percentile(px[:, 0], [10, 90])
        px = px[(px[:, 0] >= lo) & (px[:, 0] <= hi)]
    return px.mean(0), np.linalg.inv(np.cov(px.T) + np.diag([25.0, 4.0, 4.0]))


def mahalanobis(lab: np.ndarray, model: tuple[np.ndarray, np.ndarray]) -> np.ndarray:
    """Squared Mahalanobis distance of every pixel of a (..., 3) Lab image (or list of pixels) to
    ``model`` (:func:`lab_model`), shape (...)."""
    d = lab - model[0]
    return np.einsum("...i,ij,...j->...", d, model[1], d)


def forehead_hair(labels: np.ndarray, image: np.ndarray, far: float = 12.0) -> np.ndarray:
    """(S, S) bool: the pixels G labelled skin above the brows that are hair falling over the
    forehead (bangs), to be labelled hair in the map G^s draws from.

    Why: the training maps call everything inside FaceMesh's face oval skin, bangs too
    (:mod:`faceanon.datagen.parts`), so G labels bangs skin and G^s, told to draw skin there next to
    real hair, drew a blotchy hair-textured forehead. A forehead pixel counts as hair when its Lab
    colour (``image``, (S, S, 3) uint8 RGB, the crop G saw) is nearer the hair G found in the crop
    than the skin between the brows and the mouth (Mahalanobis), or darker than that skin and
    ``far`` from it (G often labels dark bangs and the hair above them skin), after a 3x3 opening
    and 5x5 closing, and when it reaches what is not face (hair, background, the crop's edge): a
    mole or a shadow inside the forehead stays skin. It changes only what G^s is told to draw: the
    region it redraws still covers the detected oval (:func:`face_mask`)."""
    s = labels.shape[0]
    none = np.zeros((s, s), bool)
    ys = np.nonzero(_of(labels, (BROWS, EYES)))[0]
    if len(ys) < 4:
        return none
    top = int(ys.min())  # the brows' top
    mouth = np.nonzero(_of(labels, MOUTH))[0]
    bottom = int(mouth.min()) if len(mouth) else s
    rows = np.arange(s)[:, None]
    lab = cv2.cvtColor(np.ascontiguousarray(image), cv2.COLOR_RGB2LAB).astype(np.float32)
    cheeks = (labels == SKIN) & (rows > top + 0.08 * s) & (rows < bottom)
    skin_model = lab_model(lab[cheeks], trim=True)
    if skin_model is None:
        return none
    forehead = (labels == SKIN) & (rows < top - 0.02 * s)
    if not forehead.any():
        return none
    # only the forehead's pixels can be bangs: their distances alone (~1/6 of the crop)
    px = lab[forehead]
    d_skin = mahalanobis(px, skin_model)
    bangs = (d_skin > far) & (px[:, 0] < skin_model[0][0])
    hair_model = lab_model(lab[labels == HAIR])
    if hair_model is not None:
        bangs |= mahalanobis(px, hair_model) < d_skin
    hairy = np.zeros((s, s), np.uint8)
    hairy[forehead] = bangs
    hairy = cv2.morphologyEx(hairy, cv2.MORPH_OPEN, np.ones((3, 3), np.uint8))
    hairy = cv2.morphologyEx(hairy, cv2.MORPH_CLOSE, np.ones((5, 5), np.uint8)).astype(bool) & forehead
    outside = ~_of(labels, FACE)
    outside[0, :] = outside[-1, :] = outside[:, 0] = outside[:, -1] = True
    n, cc = cv2.connectedComponents((hairy | outside).astype(np.uint8), connectivity=8)
    reaches = np.zeros(n, bool)
    reaches[cc[outside]] = True
    return hairy & reaches[cc]


def anchors(labels: np.ndarray, hull: np.ndarray | None = None) -> np.ndarray | None:
    """(3, 2) float32 (x, y) centroids of the image-left eye, the image-right eye and the mouth of a
    part map's face (split at the hull's centre), or None when one of them is missing."""
    hull = face_hull(labels) if hull is None else hull
    if hull is None:
        return None
    cx = np.nonzero(hull)[1].mean()
    eyes = (labels == EYES) & hull
    mouth = np.isin(labels, MOUTH) & hull
    pts = []
    for part in (eyes & (np.arange(labels.shape[1]) < cx), eyes & (np.arange(labels.shape[1]) >= cx), mouth):
        ys, xs = np.nonzero(part)
        if len(xs) < 2:
            return None
        pts.append((xs.mean(), ys.mean()))
    return np.asarray(pts, np.float32)


def similarity(src: np.ndarray, dst: np.ndarray) -> np.ndarray:
    """2x3 least-squares similarity (scale, rotation, shift) taking points ``src`` onto ``dst``."""
    a = np.zeros((2 * len(src), 4), np.float64)
    a[0::2] = np.c_[src[:, 0], -src[:, 1], np.ones(len(src)), np.zeros(len(src))]
    a[1::2] = np.c_[src[:, 1], src[:, 0], np.zeros(len(src)), np.ones(len(src))]
    (p, q, tx, ty), *_ = np.linalg.lstsq(a, dst.reshape(-1).astype(np.float64), rcond=None)
    return np.array([[p, -q, tx], [q, p, ty]], np.float32)


def own_part(own: np.ndarray, hull: np.ndarray | None = None) -> tuple:
    """What :func:`transplant_parts` takes from G's map ``own`` whatever the donor, to compute once
    for several donors: (its face hull, its :func:`anchors`, the map with the face set to skin and
    the rest majority-filtered against G's dots), or (None, None, None) when it has no face.
    ``hull``: as for :func:`transplant_parts`."""
    h_own = _known_hull(own, hull)
    if h_own is None:
        return None, None, None
    base = majority(own, max(5, own.shape[0] // 16) | 1)  # outside the face: G's map without its dots
    base[h_own] = SKIN
    return h_own, anchors(own, h_own), base


def transplant_parts(own: np.ndarray, donor: np.ndarray, box: tuple[int, int, int, int] | None = None, *,
                     hull: np.ndarray | None = None, donor_anchors: np.ndarray | None = None,
                     follow_mouth: bool = True, prepared: tuple | None = None) -> np.ndarray:
    """The part map G^s renders in "donor" mode: ``own``'s (G's map of the face) background, hair,
    ears and neck (majority-filtered against G's dot pattern) and its face outline, with the eyes,
    brows, nose and mouth of ``donor`` (a synthetic face's map, any size).

    The donor's parts are placed by the least-squares similarity (scale, rotation, shift) that takes
    the donor's eyes and mouth onto the face's own, so they sit where the face's features are (pose
    and tilt kept) with the donor's own proportions: spacing, sizes and shapes are the donor's.
    Without both eyes and a mouth in either map they are scaled from the donor's face box (``box``,
    :func:`donor_box`; computed when not given) into the own face's box. When G's map has no face
    region the donor map is used whole (the crop is centred on the detected face).

    ``hull`` (``own``'s :func:`face_hull`, all False for none), ``donor_anchors`` (the donor's
    :func:`anchors`) and ``prepared`` (:func:`own_part` of ``own``) may be passed when already
    known; they are computed otherwise.

    ``follow_mouth``: the donor's lips are parted as far as the face's own (:func:`open_like`), so a
    face that talks, smiles or gasps is drawn doing so, with the donor's lips."""
    size = (own.shape[1], own.shape[0])
    h_own, a_own, base = own_part(own, hull) if prepared is None else prepared
    if h_own is None:
        return cv2.resize(donor, size, interpolation=cv2.INTER_NEAREST)
    a_donor = anchors(donor) if donor_anchors is None else donor_anchors
    if a_own is not None and a_donor is not None:
        m = similarity(a_donor, a_own)
    else:
        xd0, yd0, xd1, yd1 = donor_box(donor) if box is None else box
        xs0, ys0, xs1, ys1 = hull_box(h_own)
        sx = (xs1 - xs0 + 1) / (xd1 - xd0 + 1)
        sy = (ys1 - ys0 + 1) / (yd1 - yd0 + 1)
        m = np.array([[sx, 0, xs0 - sx * xd0], [0, sy, ys0 - sy * yd0]], np.float32)
    moved = cv2.warpAffine(donor, m, size, flags=cv2.INTER_NEAREST, borderValue=0)
    if follow_mouth:
        moved = open_like(moved, own, h_own)
    out = base.copy()
    put = h_own & np.isin(moved, INNER)
    out[put] = moved[put]
    return out


UPPER_SHARE = 0.3
"""The share of a change in the mouth's opening that :func:`open_like` gives the upper lip: the jaw
moves the lower lip, the upper one moves little."""
OPEN_GAIN = 1.5
""":func:`open_like` parts the donor's lips this many times as far as G's map parts the face's own:
at 1 the drawn mouths opened ~0.7 x as far as the originals (FaceMesh, openpeople's expression
sheets, ``benchmarks/bench_mouth.py``), at 1.5 as far (0.109 against 0.107); CelebA tuning photos:
KID and identity the same at both."""
CLOSED_SPLIT = 0.45
"""Where a closed mouth's lips meet, from the top of its lips (upper lips are the thinner)."""


def _mouth(labels: np.ndarray, where: np.ndarray) -> np.ndarray | None:
    """(S, S) bool: the largest connected mouth region (lips and inside) of ``labels`` within
    ``where``, or None when it has fewer than 4 pixels."""
    return _largest(np.isin(labels, MOUTH) & where, 4)


def mouth_gap(labels: np.ndarray, mouth: np.ndarray) -> np.ndarray:
    """(W,) float: how many pixels of each column of the ``mouth`` region (:func:`_mouth`, W its
    width) are the inside of the mouth: how far the lips are parted there."""
    xs = np.nonzero(mouth.any(0))[0]
    return ((labels == INSIDE) & mouth).sum(0)[xs.min():xs.max() + 1].astype(np.float32)


def open_like(donor: np.ndarray, own: np.ndarray, hull: np.ndarray) -> np.ndarray:
    """``donor`` (a donor's part map placed on the face, :func:`transplant_parts`) with its lips parted
    as far as those of ``own`` (G's map of the face; ``hull`` its face hull), column by column
    across the mouth, in proportion to the mouth's width: a donor's mouth is otherwise the same in
    every frame, and a face that talks would be drawn with a still mouth.

    The face's gap is scaled by :data:`OPEN_GAIN`. In each column of the donor's mouth the upper
    lip moves up by :data:`UPPER_SHARE` of the change and the lower lip down by the rest, and what
    lies between is the inside of the mouth; a closed mouth parts at :data:`CLOSED_SPLIT`. The lips
    keep the donor's shape and thickness; only how far the face's own lips are parted (one number
    per column) is read from ``own``. Unchanged when either map has no mouth."""
    mine, theirs = _mouth(own, hull), _mouth(donor, np.ones(donor.shape, bool))
    if mine is None or theirs is None:
        return donor
    want = mouth_gap(own, mine)
    want = np.convolve(np.pad(want, 1, mode="edge"), [0.25, 0.5, 0.25], mode="valid")  # G's ragged edges
    xs = np.nonzero(theirs.any(0))[0]
    x0, w = int(xs.min()), int(xs.max() - xs.min() + 1)
    # the face's gap at the same place across its mouth, scaled to the donor's mouth width
    at = (np.arange(w) + 0.5) / w * len(want) - 0.5
    want = np.interp(at, np.arange(len(want)), want) * w / len(want) * OPEN_GAIN
    s, cols = donor.shape[0], slice(x0, x0 + w)
    sub, inside = theirs[:, cols], theirs[:, cols] & (donor[:, cols] == INSIDE)
    rows = np.arange(s)[:, None]
    top, bottom = sub.argmax(0), s - sub[::-1].argmax(0)  # the lips' extent in each column
    parted = inside.any(0)
    split = top + np.round(CLOSED_SPLIT * (bottom - top)).astype(int)
    u = np.where(parted, inside.argmax(0), split)  # the inside: rows u..v-1 (none when closed)
    v = np.where(parted, s - inside[::-1].argmax(0), split)
    change = np.round(want).astype(int) - (v - u)
    up = np.round(UPPER_SHARE * change).astype(int)
    down = change - up
    out = donor.copy()
    out[theirs] = 0  # not an inner part: the face's skin, unless a lip or the inside lands there
    region = out[:, cols]
    for lip, shift in ((sub & (rows < u), -up), (sub & (rows >= v), down)):  # the upper, the lower lip
        r, c = np.nonzero(lip)
        r = r + shift[c]
        ok = (r >= 0) & (r < s)
        region[r[ok], c[ok]] = LIP
    region[(rows >= u - up) & (rows < v + down) & sub.any(0)] = INSIDE
    return out


def oval(size: int, box, scale: float = 1.0) -> np.ndarray:
    """(S, S) bool ellipse inscribed in ``box`` (crop pixels, x1, y1, x2, y2), its axes x ``scale``."""
    x1, y1, x2, y2 = (float(v) for v in box)
    cx, cy = (x1 + x2) / 2, (y1 + y2) / 2
    rx, ry = max((x2 - x1) / 2 * scale, 1e-3), max((y2 - y1) / 2 * scale, 1e-3)
    yy, xx = np.mgrid[0:size, 0:size].astype(np.float32) + 0.5
    return ((xx - cx) / rx) ** 2 + ((yy - cy) / ry) ** 2 <= 1.0


def face_mask(labels: np.ndarray, box, grow: float = 0.03, oval_scale: float = 1.0, *,
              hull: np.ndarray | None = None) -> np.ndarray:
    """(S, S) bool: the region the context G^s redraws — the face hull of ``labels`` (inside 1.2 x
    the oval) united with the oval of the detected ``box`` (crop pixels), grown by ``grow`` x S.
    Hair, ears, neck and background outside it are kept from the original. Always covers the
    detected oval (fail closed). ``hull``: ``labels``' :func:`face_hull` when already known (all
    False for none)."""
    s = labels.shape[0]
    m = oval(s, box, oval_scale)
    hull = _known_hull(labels, hull)
    if hull is not None:
        # within a slightly larger oval: G labelling hair as skin up to the crop's edge would
        # otherwise give the region a straight, square edge
        m |= hull & oval(s, box, 1.2 * oval_scale)
    r = int(round(grow * s))
    if r > 0:
        m = cv2.dilate(m.astype(np.uint8), cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * r + 1, 2 * r + 1))) > 0
    return m
