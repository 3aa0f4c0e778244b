"""Report figures drawn with OpenCV and numpy (no plotting library: matplotlib is not a
dependency, and these few charts do not need one).

Every function returns an (H, W, 3) uint8 RGB image; saving is the caller's business.
"""

from __future__ import annotations

import cv2
import numpy as np

from faceanon import geometry

# Distinct, colour-blind-safe line colours (Okabe-Ito), RGB.
COLORS = [(0, 114, 178), (230, 159, 0), (0, 158, 115), (213, 94, 0), (204, 121, 167), (86, 180, 233)]
_FONT = cv2.FONT_HERSHEY_SIMPLEX


def _text(img, s, org, scale=0.45, color=(30, 30, 30), thick=1) -> None:
    cv2.putText(img, s, (int(org[0]), int(org[1])), _FONT, scale, color, thick, cv2.LINE_AA)


def _nice_ticks(lo: float, hi: float, n: int = 5) -> np.ndarray:
    if hi <= lo:
        hi = lo + 1.0
    raw = (hi - lo) / n
    mag = 10 ** np.floor(np.log10(raw))
    step = min((m * mag for m in (1, 2, 5, 10) if m * mag >= raw), default=raw)
    return np.arange(np.ceil(lo / step) * step, hi + step * 0.5, step)


def _fmt(v: float) -> str:
    return f"{v:.0f}" if abs(v - round(v)) < 1e-9 else f"{v:.2g}"


def line_plot(series: list[tuple[str, np.ndarray]], *, title: str = "", xlabel: str = "frame",
              ylabel: str = "", size: tuple[int, int] = (900, 300), x: np.ndarray | None = None,
              step: bool = True) -> np.ndarray:
    """Lines over a shared x axis (default 0..len-1), one colour each, with a legend.

    ``series``: list of (label, (N,) values; NaN = no value). ``step`` draws counts as steps.
    """
    w, h = size
    img = np.full((h, w, 3), 255, np.uint8)
    # The legend sits in its own column right of the plot, so it never hides a line.
    legend_w = 200 if series else 0
    left, right, top, bottom = 56, 16 + legend_w, 28, 40
    pw, ph = w - left - right, h - top - bottom
    n = max((len(v) for _, v in series), default=0)
    xs = np.arange(n, dtype=np.float64) if x is None else np.asarray(x, np.float64)
    vals = np.concatenate([np.asarray(v, np.float64) for _, v in series]) if series else np.zeros(0)
    vals = vals[np.isfinite(vals)]
    y0 = min(0.0, float(vals.min())) if vals.size else 0.0
    y1 = float(vals.max()) if vals.size else 1.0
    y1 = y1 if y1 > y0 else y0 + 1.0
    x0, x1 = (float(xs.min()), float(xs.max())) if n else (0.0, 1.0)
    x1 = x1 if x1 > x0 else x0 + 1.0

    def px(xv, yv):
        return (left + (xv - x0) / (x1 - x0) * pw, top + ph - (yv - y0) / (y1 - y0) * ph)

    for t in _nice_ticks(y0, y1):
        _, yy = px(x0, t)
        cv2.line(img, (left, int(yy)), (left + pw, int(yy)), (225, 225, 225), 1)
        _text(img, _fmt(t), (4, yy + 4), 0.4)
    for t in _nice_ticks(x0, x1, 8):
        xx, _ = px(t, y0)
        cv2.line(img, (int(xx), top + ph), (int(xx), top + ph + 4), (80, 80, 80), 1)
        _text(img, _fmt(t), (xx - 8, top + ph + 18), 0.4)
    cv2.rectangle(img, (left, top), (left + pw, top + ph), (80, 80, 80), 1)
    _text(img, title, (left, 18), 0.5, thick=1)
    _text(img, xlabel, (left + pw // 2 - 20, h - 6), 0.4)
    _text(img, ylabel, (4, 18), 0.4)
    for i, (label, v) in enumerate(series):
        color = COLORS[i % len(COLORS)]
        v = np.asarray(v, np.float64)
        pts = []
        for j in range(len(v)):
            if not np.isfinite(v[j]):
                if len(pts) > 1:
                    cv2.polylines(img, [np.int32(pts)], False, color, 2, cv2.LINE_AA)
                pts = []
                continue
            p = px(xs[j], v[j])
            if step and pts:
                pts.append((p[0], pts[-1][1]))
            pts.append(p)
        if len(pts) > 1:
            cv2.polylines(img, [np.int32(pts)], False, color, 2, cv2.LINE_AA)
        elif len(pts) == 1:
            cv2.circle(img, (int(pts[0][0]), int(pts[0][1])), 3, color, -1)
        lx = left + pw + 12
        ly = top + 10 + 16 * i
        cv2.line(img, (lx, ly - 4), (lx + 18, ly - 4), color, 2)
        _text(img, label, (lx + 24, ly), 0.4)
    return img


def trajectory_plot(trajectories: list[tuple[str, np.ndarray]], *, title: str = "",
                    size: tuple[int, int] = (420, 420)) -> np.ndarray:
    """Top view (x right, z up the page) of camera centres; ``trajectories`` = (label, (K, 3))."""
    w, h = size
    img = np.full((h, w, 3), 255, np.uint8)
    allp = np.concatenate([p[:, [0, 2]] for _, p in trajectories]) if trajectories else np.zeros((1, 2))
    lo, hi = allp.min(0), allp.max(0)
    span = max(float((hi - lo).max()), 1e-6) * 1.15
    c = (lo + hi) / 2
    m = 30

    def px(p):
        return (m + ((p[0] - c[0]) / span + 0.5) * (w - 2 * m), h - m - ((p[1] - c[1]) / span + 0.5) * (h - 2 * m))

    cv2.rectangle(img, (m, m), (w - m, h - m), (200, 200, 200), 1)
    _text(img, title, (8, 18), 0.5)
    _text(img, "x", (w - m + 4, h - m), 0.4)
    _text(img, "z", (m - 12, m + 4), 0.4)
    for i, (label, p) in enumerate(trajectories):
        color = COLORS[i % len(COLORS)]
        pts = np.int32([px(q) for q in p[:, [0, 2]]])
        cv2.polylines(img, [pts], False, color, 2 if i == 0 else 1, cv2.LINE_AA)
        for q in pts:
            cv2.circle(img, tuple(int(v) for v in q), 2, color, -1)
        _text(img, label, (m + 6, h - 8 - 16 * (len(trajectories) - 1 - i)), 0.4, color)
    return img


def crop_with_margin(frame: np.ndarray, box, scale: float = 1.5, size: int = 128) -> np.ndarray:
    """Square crop around ``box`` (grown by ``scale``, edge-padded), resized to ``size``."""
    x1, y1, x2, y2 = geometry.to_int(geometry.square(geometry.expand(box, scale)))
    h, w = frame.shape[:2]
    pad = (max(0, -y1), max(0, y2 - h), max(0, -x1), max(0, x2 - w))
    inner = frame[max(0, y1) : min(h, y2), max(0, x1) : min(w, x2)]
    if inner.size == 0:
        return np.zeros((size, size, 3), np.uint8)
    if any(pad):
        inner = cv2.copyMakeBorder(inner, *pad, borderType=cv2.BORDER_CONSTANT, value=(0, 0, 0))
    return cv2.resize(inner, (size, size), interpolation=cv2.INTER_AREA if inner.shape[0] > size else cv2.INTER_LINEAR)


def side_by_side(crops: list[np.ndarray], labels: list[str], *, caption: str = "") -> np.ndarray:
    """Crops of equal size next to each other with a label under each and an optional caption."""
    size = crops[0].shape[0]
    gap, band = 4, 20
    w = len(crops) * size + (len(crops) - 1) * gap
    h = size + band + (18 if caption else 0)
    img = np.full((h, w, 3), 255, np.uint8)
    for i, (c, lab) in enumerate(zip(crops, labels, strict=True)):
        x = i * (size + gap)
        img[:size, x : x + size] = c
        _text(img, lab, (x + 4, size + 15), 0.42)
    if caption:
        _text(img, caption, (4, h - 5), 0.4, (150, 0, 0))
    return img


def draw_boxes(frame: np.ndarray, boxes, color=(255, 0, 0), thick: int = 2) -> np.ndarray:
    """Copy of ``frame`` with rectangles drawn at ``boxes``."""
    out = frame.copy()
    for b in geometry.as_boxes(boxes):
        x1, y1, x2, y2 = geometry.to_int(b)
        cv2.rectangle(out, (x1, y1), (x2 - 1, y2 - 1), color, thick)
    return out
