"""A moving-camera clip with known camera motion, to check the visual-odometry measurement.

Two textured planes at different depths (a background wall and, in front of it, a picture with
a face) seen by a pinhole camera that moves sideways and turns slowly: real parallax, so the
essential matrix is well defined, and the true per-step rotation and translation direction are
known. Pure numpy/cv2; the textures are whatever images the caller passes (tests use
scikit-image's public-domain samples).
"""

from __future__ import annotations

import cv2
import numpy as np

from faceanon.evaluation.perception import Trajectory, intrinsics


def _rot_y(deg: float) -> np.ndarray:
    a = np.radians(deg)
    return np.array([[np.cos(a), 0, np.sin(a)], [0, 1, 0], [-np.sin(a), 0, np.cos(a)]])


def _plane_homography(K, R, t, origin, u_axis, v_axis, tex_shape) -> np.ndarray:
    """H mapping texture pixels (u, v) of a plane to image pixels: the texture's width spans the
    world vector ``u_axis`` from ``origin``, its height ``v_axis``."""
    th, tw = tex_shape[:2]
    e1, e2 = np.asarray(u_axis, float) / tw, np.asarray(v_axis, float) / th
    return K @ np.column_stack([R @ e1, R @ e2, R @ np.asarray(origin, float) + t])


def parallax_clip(background: np.ndarray, floor: np.ndarray, foreground: np.ndarray, *, n_frames: int = 12,
                  size: tuple[int, int] = (320, 240), step: float = 0.04, yaw_deg: float = 0.4
                  ) -> tuple[list[np.ndarray], Trajectory, np.ndarray, list[np.ndarray]]:
    """Render ``n_frames`` (H, W, 3) uint8 RGB frames of ``size = (W, H)``.

    The camera starts at the origin looking down +z, moves ``step`` units along +x per frame and
    turns ``yaw_deg`` per frame. ``background`` covers a 10x4.5 wall at z = 8, ``floor`` the
    ground (y = 1, z from 1.2 to 8) and ``foreground`` (e.g. a face photo) a 1.2x1.2 picture at
    z = 2.5. Returns ``(frames, true trajectory with one
    step per frame pair, K, foreground boxes)`` -- each box is the foreground picture's bounding
    box in that frame (x1y1x2y2 float32), i.e. where the face region is.
    """
    w, h = size
    K = intrinsics(w, h)
    # Rendered at 2x and area-downscaled: plain warping aliases minified texture, and aliasing
    # flickers from frame to frame, which no real camera does.
    K2 = np.diag([2.0, 2.0, 1.0]) @ K
    # (texture, origin, u axis, v axis), far to near; y points down (image convention).
    planes = [(background, (-5.0, -3.5, 8.0), (10.0, 0, 0), (0, 4.5, 0)),
              (floor, (-5.0, 1.0, 1.2), (10.0, 0, 0), (0, 0, 6.8)),
              (foreground, (-0.4, -0.6, 2.5), (1.2, 0, 0), (0, 1.2, 0))]
    frames, boxes, poses = [], [], []
    for k in range(n_frames):
        R = _rot_y(-yaw_deg * k)  # world -> camera
        C = np.array([step * k, 0.0, 0.0])
        t = -R @ C
        poses.append((R, t))
        out = np.zeros((2 * h, 2 * w, 3), np.uint8)
        for i, (tex, origin, u_axis, v_axis) in enumerate(planes):
            H = _plane_homography(K2, R, t, origin, u_axis, v_axis, tex.shape)
            warped = cv2.warpPerspective(tex, H, (2 * w, 2 * h), flags=cv2.INTER_LINEAR)
            cover = cv2.warpPerspective(np.full(tex.shape[:2], 255, np.uint8), H, (2 * w, 2 * h),
                                        flags=cv2.INTER_NEAREST)
            out[cover > 0] = warped[cover > 0]
            if i == len(planes) - 1:
                th, tw = tex.shape[:2]
                corners = cv2.perspectiveTransform(
                    np.float32([[[0, 0]], [[tw, 0]], [[0, th]], [[tw, th]]]), H).reshape(-1, 2)
                boxes.append(np.float32([*corners.min(0), *corners.max(0)]) / 2)
        frames.append(cv2.resize(out, (w, h), interpolation=cv2.INTER_AREA))
    truth = Trajectory()
    for k in range(1, n_frames):
        Ra, ta = poses[k - 1]
        Rb, tb = poses[k]
        R_ab = Rb @ Ra.T
        t_ab = tb - R_ab @ ta
        truth.steps.append((R_ab, t_ab / np.linalg.norm(t_ab), 0, 0.0, 0.0))
        truth.frames.append(k)
    return frames, truth, K, boxes
