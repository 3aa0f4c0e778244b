"""What a robot's vision still sees after anonymization (paper §IV-C, ORB-SLAM2).

Three measurements, all pure functions over (H, W, 3) uint8 RGB frames and (H, W) bool masks
(True = inside a face region that the anonymizer was allowed to change):

* ORB keypoints and descriptors (what ORB-SLAM2 extracts), on the whole frame as SLAM does, split
  by whether a keypoint lies inside or outside the face regions; a keypoint of the original is
  *matched* when the anonymized frame has a keypoint within ``radius`` px whose descriptor is
  within ``max_hamming`` bits (the check ORB-SLAM2's search-by-projection makes);
* pixels outside the face masks: identical or not, the share changed, the largest difference, and
  the share changed by more than a codec-noise tolerance;
* monocular visual odometry: essential matrix from ORB matches between frame k and k+stride,
  ``recoverPose`` -> rotation and unit translation direction, on both videos, then the per-step
  difference between the two trajectories.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import cv2
import numpy as np

from faceanon import geometry

_POPCOUNT = np.array([bin(i).count("1") for i in range(256)], np.uint8)

# ORB-SLAM2's extractor settings (ORBextractor: 1000-2000 features, scale 1.2, 8 levels, FAST 20/7).
ORB_FEATURES = 2000
ORB_SCALE = 1.2
ORB_LEVELS = 8
MATCH_RADIUS = 3.0
MATCH_MAX_HAMMING = 50  # ORB-SLAM2 ORBmatcher::TH_LOW
DEGENERATE_H = 0.9  # VO step whose matches a homography explains this well: t is undetermined


def face_mask(shape_hw: tuple[int, int], boxes, scale: float = 1.0) -> np.ndarray:
    """(H, W) bool mask, True inside the square region of each box grown by ``scale``.

    The square matches how ``faceanon.compositing.face_region`` turns a face box into the region
    it may change (square of the box grown by the mask scale).
    """
    h, w = shape_hw
    mask = np.zeros((h, w), bool)
    for box in geometry.as_boxes(boxes):
        x1, y1, x2, y2 = geometry.to_int(geometry.square(geometry.expand(box, scale)))
        mask[max(0, y1) : max(0, min(h, y2)), max(0, x1) : max(0, min(w, x2))] = True
    return mask


def mask_from_mattes(shape_hw: tuple[int, int], masks) -> np.ndarray:
    """(H, W) bool mask of the pixels a pipeline actually blended: ``masks`` is a list of
    ``(box_int, alpha)`` as in ``FrameResult.masks`` (alpha (h, w) float32 over box_int)."""
    h, w = shape_hw
    out = np.zeros((h, w), bool)
    for box, alpha in masks:
        x1, y1, x2, y2 = (int(v) for v in box)
        fx1, fy1, fx2, fy2 = max(0, x1), max(0, y1), min(w, x2), min(h, y2)
        if fx2 <= fx1 or fy2 <= fy1:
            continue
        a = np.asarray(alpha)[fy1 - y1 : fy2 - y1, fx1 - x1 : fx2 - x1]
        out[fy1:fy2, fx1:fx2] |= a > 0
    return out


@dataclass
class OrbFeatures:
    """Keypoints of one frame: ``xy`` (N, 2) float32 px, ``octave`` (N,) int, ``desc`` (N, 32)
    uint8, and the (H, W) uint8 grey image they came from (for sub-pixel refinement)."""

    xy: np.ndarray
    octave: np.ndarray
    desc: np.ndarray
    grey: np.ndarray | None = None

    def __len__(self) -> int:
        return len(self.xy)


def make_orb(nfeatures: int = ORB_FEATURES) -> cv2.ORB:
    return cv2.ORB_create(nfeatures=nfeatures, scaleFactor=ORB_SCALE, nlevels=ORB_LEVELS)


def orb_features(frame: np.ndarray, orb: cv2.ORB | None = None) -> OrbFeatures:
    """ORB keypoints + descriptors of an RGB frame (computed on its grey image)."""
    orb = orb or make_orb()
    grey = cv2.cvtColor(frame, cv2.COLOR_RGB2GRAY)
    kps, desc = orb.detectAndCompute(grey, None)
    if not kps or desc is None:
        return OrbFeatures(np.zeros((0, 2), np.float32), np.zeros((0,), np.int32), np.zeros((0, 32), np.uint8),
                           grey)
    xy = np.array([k.pt for k in kps], np.float32)
    octave = np.array([k.octave for k in kps], np.int32)
    return OrbFeatures(xy, octave, desc, grey)


def hamming(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Bitwise Hamming distance between rows of (K, 32) uint8 descriptor arrays ``a`` and ``b``."""
    return _POPCOUNT[np.bitwise_xor(a, b)].sum(-1, dtype=np.int32)


def local_matches(a: OrbFeatures, b: OrbFeatures, radius: float = MATCH_RADIUS,
                  max_hamming: int = MATCH_MAX_HAMMING) -> tuple[np.ndarray, np.ndarray]:
    """For each keypoint of ``a``: the best Hamming distance to a keypoint of ``b`` within
    ``radius`` px (``-1`` where none is near) and whether it is <= ``max_hamming``.

    Returns ``(best (N,) int32, matched (N,) bool)``. Frames are aligned (same camera, same
    instant), so the true correspondence of a keypoint is at the same place.
    """
    best = np.full(len(a), -1, np.int32)
    if len(a) == 0 or len(b) == 0:
        return best, np.zeros(len(a), bool)
    order = np.argsort(b.xy[:, 0], kind="stable")
    bx = b.xy[order, 0]
    lo = np.searchsorted(bx, a.xy[:, 0] - radius, "left")
    hi = np.searchsorted(bx, a.xy[:, 0] + radius, "right")
    counts = hi - lo
    ia = np.repeat(np.arange(len(a)), counts)
    if len(ia):
        ib = order[np.concatenate([np.arange(s, e) for s, e in zip(lo, hi, strict=True) if e > s])]
        near = np.linalg.norm(a.xy[ia] - b.xy[ib], axis=1) <= radius
        ia, ib = ia[near], ib[near]
        d = hamming(a.desc[ia], b.desc[ib])
        best_f = np.full(len(a), np.iinfo(np.int32).max, np.int64)
        np.minimum.at(best_f, ia, d)
        has = best_f != np.iinfo(np.int32).max
        best[has] = best_f[has]
    return best, (best >= 0) & (best <= max_hamming)


def global_matches(a: OrbFeatures, b: OrbFeatures, radius: float = MATCH_RADIUS) -> tuple[int, int]:
    """Brute-force Hamming cross-checked matches between the two frames (no position prior):
    ``(n_matches, n_consistent)`` where consistent = both keypoints within ``radius`` px."""
    if len(a) == 0 or len(b) == 0:
        return 0, 0
    m = cv2.BFMatcher(cv2.NORM_HAMMING, crossCheck=True).match(a.desc, b.desc)
    if not m:
        return 0, 0
    qa = np.array([x.queryIdx for x in m])
    tb = np.array([x.trainIdx for x in m])
    ok = np.linalg.norm(a.xy[qa] - b.xy[tb], axis=1) <= radius
    return len(m), int(ok.sum())


def orb_compare(original: np.ndarray, anonymized: np.ndarray, mask: np.ndarray, *,
                orb: cv2.ORB | None = None, radius: float = MATCH_RADIUS,
                max_hamming: int = MATCH_MAX_HAMMING,
                features: tuple[OrbFeatures, OrbFeatures] | None = None) -> dict:
    """ORB keypoints of ``original`` and ``anonymized`` inside / outside ``mask`` and how many of
    the original's keypoints are still matched (see :func:`local_matches`).

    Returns ``{"inside": {...}, "outside": {...}, "outside_far": {...}, "global": {...}}`` where
    ``outside_far`` are the outside keypoints whose descriptor patch cannot reach into the mask
    (at their pyramid level): with the background kept, all of those must match. Each region has
    ``keypoints_original``, ``keypoints_anonymized``, ``matched``, ``matched_fraction`` (None when
    the original has no keypoint there) and ``mean_hamming`` of the matched ones.
    """
    fo, fa = features or (orb_features(original, orb), orb_features(anonymized, orb))
    best, matched = local_matches(fo, fa, radius, max_hamming)

    def inside(f: OrbFeatures) -> np.ndarray:
        if len(f) == 0:
            return np.zeros(0, bool)
        x = np.clip(f.xy[:, 0].astype(int), 0, mask.shape[1] - 1)
        y = np.clip(f.xy[:, 1].astype(int), 0, mask.shape[0] - 1)
        return mask[y, x]

    in_o, in_a = inside(fo), inside(fa)
    far_o, far_a = _beyond_reach(fo, mask), _beyond_reach(fa, mask)
    out = {}
    for name, sel_o, sel_a in (("inside", in_o, in_a), ("outside", ~in_o, ~in_a), ("outside_far", far_o, far_a)):
        n = int(sel_o.sum())
        k = int((matched & sel_o).sum())
        d = best[matched & sel_o]
        out[name] = {
            "keypoints_original": n,
            "keypoints_anonymized": int(sel_a.sum()),
            "matched": k,
            "matched_fraction": (k / n) if n else None,
            "mean_hamming": float(d.mean()) if len(d) else None,
        }
    n_m, n_ok = global_matches(fo, fa, radius)
    out["global"] = {"bf_crosscheck_matches": n_m, "consistent": n_ok,
                     "consistent_fraction": (n_ok / len(fo)) if len(fo) else None}
    return out


# Half-diagonal of ORB's 31x31 descriptor patch at pyramid level 0 (the patch is rotated).
PATCH_REACH = 31 / 2 * np.sqrt(2)


def _beyond_reach(f: OrbFeatures, mask: np.ndarray) -> np.ndarray:
    """Keypoints whose descriptor patch (at their pyramid level) lies wholly outside ``mask``."""
    if len(f) == 0:
        return np.zeros(0, bool)
    if not mask.any():
        return np.ones(len(f), bool)
    dist = cv2.distanceTransform((~mask).astype(np.uint8), cv2.DIST_L2, 3)
    x = np.clip(f.xy[:, 0].astype(int), 0, mask.shape[1] - 1)
    y = np.clip(f.xy[:, 1].astype(int), 0, mask.shape[0] - 1)
    return dist[y, x] > PATCH_REACH * ORB_SCALE ** f.octave.astype(np.float64) + 2


def _max_channel_diff(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.abs(a.astype(np.int16) - b.astype(np.int16)).max(axis=2)


def _opened(m: np.ndarray) -> np.ndarray:
    # A 3x3 opening keeps changed areas, drops isolated pixels (codec noise is speckle).
    if not m.any():
        return m
    return cv2.morphologyEx(m.astype(np.uint8), cv2.MORPH_OPEN, np.ones((3, 3), np.uint8)).astype(bool)


def pixel_change(original: np.ndarray, anonymized: np.ndarray, outside: np.ndarray, *,
                 tolerance: float = 0.0, reference: np.ndarray | None = None) -> dict:
    """How the pixels in ``outside`` (True = must be kept) differ between the two frames.

    A pixel differs when any channel does. ``exact``: share of outside pixels that differ at all
    and the largest absolute channel difference. ``beyond_noise``: share that differs by more
    than the tolerance after a 3x3 opening (isolated pixels are codec speckle, areas are edits).

    The tolerance is ``tolerance`` or, when ``reference`` (the original passed through the same
    lossy encode + decode) is given, the 99.9th percentile of |reference - original| outside;
    the same statistic of the reference itself is returned as ``reference_beyond_noise`` so the
    two can be compared (a faithful lossy output has about the reference's share).
    """
    n = int(outside.sum())
    d = _max_channel_diff(original, anonymized)
    res: dict = {"pixels": n}
    if n == 0:
        res.update(changed_fraction=0.0, max_abs_diff=0, tolerance=float(tolerance),
                   beyond_noise_fraction=0.0, psnr=None)
        return res
    do = d[outside]
    tol = float(tolerance)
    if reference is not None:
        dr = _max_channel_diff(original, reference)
        tol = max(tol, float(np.percentile(dr[outside], 99.9)))
        res["reference_beyond_noise_fraction"] = float((_opened(dr > tol) & outside).sum() / n)
        res["reference_psnr"] = _psnr(original, reference, outside)
    res.update(
        changed_fraction=float((do > 0).sum() / n),
        max_abs_diff=int(do.max()),
        tolerance=tol,
        beyond_noise_fraction=float((_opened(d > tol) & outside).sum() / n),
        psnr=_psnr(original, anonymized, outside),
    )
    return res


def _psnr(a: np.ndarray, b: np.ndarray, sel: np.ndarray) -> float | None:
    diff = (a.astype(np.float32) - b.astype(np.float32))[sel]
    mse = float((diff * diff).mean()) if diff.size else 0.0
    return None if mse == 0 else float(10 * np.log10(255.0**2 / mse))


# ---------------------------------------------------------------- monocular visual odometry


def intrinsics(width: int, height: int, focal: float | None = None) -> np.ndarray:
    """Pinhole K with the principal point at the centre and focal ``focal`` px (default the
    longer side: a ~53 degree field of view, typical of drone and phone cameras)."""
    f = float(focal or max(width, height))
    return np.array([[f, 0, width / 2.0], [0, f, height / 2.0], [0, 0, 1]], np.float64)


def relative_pose(a: OrbFeatures, b: OrbFeatures, K: np.ndarray, *, min_matches: int = 12,
                  ratio: float = 0.8, threshold: float = 0.5
                  ) -> tuple[np.ndarray, np.ndarray, int, float, float] | None:
    """Camera motion from frame a to frame b: ``(R (3,3), t (3,) unit, inliers, median flow px,
    h_ratio)`` with x_b = R x_a + t, or None when too few matches / no pose (tracking lost).
    ``h_ratio``: homography inliers / essential-matrix inliers; near 1 (>= :data:`DEGENERATE_H`)
    the step is degenerate (planar scene or pure rotation: the translation direction is noise).

    ORB matches (Hamming, Lowe ratio) are refined to sub-pixel positions in b by pyramidal
    Lucas-Kanade started at the matched keypoint (ORB keypoints of coarse pyramid levels sit on
    a 1.2^k px grid, which at video baselines swamps the translation direction), then
    ``findEssentialMat`` (RANSAC, ``threshold`` px) and ``recoverPose``.
    """
    if len(a) < min_matches or len(b) < min_matches:
        return None
    knn = cv2.BFMatcher(cv2.NORM_HAMMING).knnMatch(a.desc, b.desc, k=2)
    good = [m[0] for m in knn if len(m) == 2 and m[0].distance < ratio * m[1].distance]
    if len(good) < min_matches:
        return None
    pa = np.float32([a.xy[m.queryIdx] for m in good]).reshape(-1, 1, 2)
    pb = np.float32([b.xy[m.trainIdx] for m in good]).reshape(-1, 1, 2)
    if a.grey is not None and b.grey is not None:
        pr, st, _ = cv2.calcOpticalFlowPyrLK(a.grey, b.grey, pa, pb.copy(), winSize=(11, 11), maxLevel=1,
                                             flags=cv2.OPTFLOW_USE_INITIAL_FLOW)
        ok = (st.reshape(-1) == 1) & (np.linalg.norm((pr - pb).reshape(-1, 2), axis=1) < 2.0)
        pa, pb = pa[ok], pr[ok]
    pa = pa.reshape(-1, 2).astype(np.float64)
    pb = pb.reshape(-1, 2).astype(np.float64)
    if len(pa) < min_matches:
        return None
    if float(np.median(np.linalg.norm(pa - pb, axis=1))) < 0.1:
        return None  # a still camera: no baseline, the pose is undetermined (and OpenCV's solver fails)
    try:
        E, inl = cv2.findEssentialMat(pa, pb, K, method=cv2.RANSAC, prob=0.999, threshold=threshold)
    except cv2.error:  # degenerate point sets (all on a line, nearly no motion)
        return None
    if E is None or E.shape[0] < 3:
        return None
    # distanceThresh: the default (50 baselines) drops every point of a far scene seen over the
    # small baseline between video frames, leaving the cheirality vote to a handful of points.
    n, R, t, _, _ = cv2.recoverPose(E[:3], pa, pb, K, distanceThresh=1e6, mask=inl)
    if n < min_matches // 2:
        return None
    t = t.reshape(3)
    t = t / max(np.linalg.norm(t), 1e-12)
    flow = float(np.median(np.linalg.norm(pa - pb, axis=1)))
    # How much of the motion a homography explains (ORB-SLAM2 initialises with H instead of F
    # when it does): a planar scene or a camera that only rotates leaves t undetermined.
    _, hin = cv2.findHomography(pa, pb, cv2.RANSAC, 2.0 * threshold)
    e_in = int(inl.sum()) if inl is not None else len(pa)
    h_ratio = float(hin.sum()) / max(e_in, 1) if hin is not None else 0.0
    return R, t, int(n), flow, h_ratio


def rotation_angle_deg(R: np.ndarray) -> float:
    """Angle of a rotation matrix in degrees (atan2 form: exact near 0, unlike arccos)."""
    c = (np.trace(R) - 1.0) / 2.0
    w = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]]) / 2.0
    return float(np.degrees(np.arctan2(np.linalg.norm(w), c)))


def angle_between_deg(u: np.ndarray, v: np.ndarray) -> float:
    """Angle between two vectors in degrees (atan2 form)."""
    u, v = np.asarray(u, np.float64), np.asarray(v, np.float64)
    return float(np.degrees(np.arctan2(np.linalg.norm(np.cross(u, v)), np.dot(u, v))))


@dataclass
class Trajectory:
    """Monocular VO over a sequence: per step (R, t) or None, and integrated camera centres
    (unit length per step: monocular scale is unknown)."""

    steps: list = field(default_factory=list)
    frames: list = field(default_factory=list)

    def positions(self) -> np.ndarray:
        """(K+1, 3) camera centres in the first camera's frame; a lost step adds no motion."""
        R_wc = np.eye(3)
        c = np.zeros(3)
        out = [c.copy()]
        for s in self.steps:
            if s is not None:
                R, t = s[0], s[1]
                # x_b = R x_a + t  =>  camera b's centre in a's frame is -R^T t.
                c = c + R_wc @ (-R.T @ t)
                R_wc = R_wc @ R.T
            out.append(c.copy())
        return np.asarray(out)


class VisualOdometry:
    """Streaming monocular VO: feed frames (or ready ORB features) one at a time.

    Every ``stride``-th frame is a key step; the pose between consecutive key frames is
    estimated with :func:`relative_pose`.
    """

    def __init__(self, K: np.ndarray, stride: int = 3, orb: cv2.ORB | None = None):
        self.K, self.stride, self.orb = K, max(1, int(stride)), orb or make_orb()
        self.trajectory = Trajectory()
        self._prev: OrbFeatures | None = None
        self._count = 0

    def add(self, frame: np.ndarray | None = None, features: OrbFeatures | None = None) -> None:
        index = self._count
        self._count += 1
        if index % self.stride:
            return
        f = features if features is not None else orb_features(frame, self.orb)
        if self._prev is not None:
            self.trajectory.steps.append(relative_pose(self._prev, f, self.K))
            self.trajectory.frames.append(index)
        self._prev = f


def compare_trajectories(a: Trajectory, b: Trajectory) -> dict:
    """Per-step difference of trajectory ``b`` (anonymized) against ``a`` (original).

    ``rotation_error_deg``: angle of R_a^T R_b per step; ``translation_error_deg``: angle between
    the unit translations, over the steps that are not degenerate in ``a`` (see
    :func:`relative_pose`; None when all are); steps lost in either are counted, not compared.
    ``ate_over_path``: mean distance between the integrated camera centres divided by the path
    length (both unit-step).
    """
    rot, tr = [], []
    lost_a = sum(s is None for s in a.steps)
    lost_b = sum(s is None for s in b.steps)
    flows, degenerate = [], 0
    for sa, sb in zip(a.steps, b.steps, strict=False):
        if sa is None or sb is None:
            continue
        rot.append(rotation_angle_deg(sa[0].T @ sb[0]))
        flows.append(sa[3])
        if sa[4] >= DEGENERATE_H:
            degenerate += 1
            continue
        tr.append(angle_between_deg(sa[1], sb[1]))
    pa, pb = a.positions(), b.positions()
    k = min(len(pa), len(pb))
    path = float(np.linalg.norm(np.diff(pa[:k], axis=0), axis=1).sum()) if k > 1 else 0.0
    ate = float(np.linalg.norm(pa[:k] - pb[:k], axis=1).mean() / path) if path > 0 else None

    def stats(v):
        v = np.asarray(v, np.float64)
        if v.size == 0:
            return {"mean": None, "median": None, "max": None}
        return {"mean": float(v.mean()), "median": float(np.median(v)), "max": float(v.max())}

    return {
        "steps": len(a.steps),
        "compared": len(rot),
        "degenerate": degenerate,
        "lost_original": lost_a,
        "lost_anonymized": lost_b,
        "rotation_error_deg": stats(rot),
        "translation_error_deg": stats(tr),
        "ate_over_path": ate,
        "median_flow_px": float(np.median(flows)) if flows else None,
    }
