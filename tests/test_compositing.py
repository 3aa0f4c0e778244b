import numpy as np
import pytest

from faceanon import compositing as c


def _frame(h=120, w=160, seed=0):
    return np.random.default_rng(seed).integers(0, 256, (h, w, 3), dtype=np.uint8)


def test_paste_leaves_pixels_outside_matte_byte_identical():
    frame = _frame()
    orig = frame.copy()
    region = (40, 30, 100, 90)
    core = np.array([55, 45, 85, 75], np.float32)
    alpha = c.box_alpha(region, core, feather_px=8)
    content = np.full((60, 60, 3), 7, np.uint8)
    c.paste(frame, region, content, alpha)
    outside = np.ones(frame.shape[:2], bool)
    y1, x1 = region[1], region[0]
    sub = outside[y1 : y1 + 60, x1 : x1 + 60]
    sub[alpha > 0] = False
    assert np.array_equal(frame[outside], orig[outside])
    # The detected box itself is fully replaced.
    assert (frame[45:75, 55:85] == 7).all()


def test_box_alpha_is_one_on_core_and_feathers_out():
    region = (0, 0, 50, 50)
    a = c.box_alpha(region, [10, 10, 40, 40], feather_px=5)
    assert (a[10:40, 10:40] == 1).all()
    assert a[0, 0] == 0 and 0 < a[25, 7] < 1


def test_paste_region_partly_outside_frame():
    frame = _frame(50, 50)
    orig = frame.copy()
    region = (-20, -20, 20, 20)
    content = np.zeros((40, 40, 3), np.uint8)
    c.paste(frame, region, content, np.ones((40, 40), np.float32))
    assert (frame[:20, :20] == 0).all()
    assert np.array_equal(frame[20:, :], orig[20:, :])


def test_cut_pads_outside_frame():
    frame = _frame(30, 30)
    crop = c.cut(frame, (-5, -5, 10, 10))
    assert crop.shape == (15, 15, 3)
    assert np.array_equal(crop[5:, 5:], frame[:10, :10])
    assert np.array_equal(crop[0, 5:], frame[0, :10])  # replicated edge


def test_part_alpha_zero_where_background_far_from_face():
    parts = np.zeros((64, 64), np.uint8)
    parts[16:48, 16:48] = 1
    a = c.part_alpha(parts, (128, 128), feather_px=6)
    assert a[64, 64] == pytest.approx(1.0)
    assert a[0, 0] == 0.0


def test_blur_destroys_detail():
    face = _frame(64, 64)
    out = c.blurred(face, 64)
    assert out.shape == face.shape
    # high-frequency energy collapses
    assert np.abs(np.diff(out.astype(int), axis=1)).mean() < 0.2 * np.abs(np.diff(face.astype(int), axis=1)).mean()


def test_color_match_moves_mean_to_reference():
    src = np.full((32, 32, 3), (200, 60, 60), np.uint8)
    ref = np.full((32, 32, 3), (90, 140, 200), np.uint8)
    out = c.color_match(src, ref, np.ones((32, 32), np.float32))
    assert np.abs(out.astype(int).mean((0, 1)) - ref.astype(int).mean((0, 1))).max() < 6


def test_face_region_is_square_and_grown():
    x1, y1, x2, y2 = c.face_region([10, 10, 30, 50], 1.5)
    assert x2 - x1 == y2 - y1
    assert x1 <= 10 and y1 <= 10 and x2 >= 30 and y2 >= 50


def test_edge_ramp_fades_to_zero_at_border_and_is_one_inside():
    r = c.edge_ramp((40, 30), feather_px=5)
    assert r.shape == (30, 40)
    assert r[0, :].max() < 0.05 and r[:, -1].max() < 0.05
    assert (r[6:-6, 6:-6] == 1).all()


def test_calm_eye_colour_removes_coloured_dots_in_the_eyes_and_touches_nothing_else():
    import cv2

    from faceanon.types import EYES, SKIN

    s = 64
    parts = np.full((s, s), SKIN, np.uint8)
    parts[20:28, 12:28] = EYES
    face = np.full((s, s, 3), (150, 110, 90), np.uint8)  # skin
    face[20:28, 12:28] = (70, 60, 55)  # a brown iris / lid
    dots = [(22, 15), (25, 20), (23, 25)]
    for y, x in dots:
        face[y, x] = (255, 60, 200)  # pink
    face[24, 17] = (40, 230, 40)  # green
    out = c.calm_eye_colour(face, parts)
    lab_in, lab_out = (cv2.cvtColor(x, cv2.COLOR_RGB2LAB).astype(int) for x in (face, out))
    iris = lab_in[21, 13, 1:]
    for y, x in [*dots, (24, 17)]:
        assert np.abs(lab_out[y, x, 1:] - iris).max() <= 3, (y, x)  # the dot takes the iris's colour
        assert abs(lab_out[y, x, 0] - lab_in[y, x, 0]) <= 8  # its lightness stays
    far = np.ones((s, s), bool)
    far[14:34, 6:34] = False
    assert np.array_equal(out[far], face[far])  # outside the eyes' surroundings: untouched
    none = np.full((s, s), SKIN, np.uint8)
    assert c.calm_eye_colour(face, none) is face  # no eyes drawn: nothing to do


def test_paste_blends_and_rounds_float_content():
    frame = np.full((10, 10, 3), 100, np.uint8)
    alpha = np.zeros((10, 10), np.float32)
    alpha[:, 5:] = 0.25
    alpha[:, 8:] = 1.0
    c.paste(frame, (0, 0, 10, 10), np.full((10, 10, 3), 200.4, np.float32), alpha)
    assert (frame[:, :5] == 100).all() and (frame[:, 5:8] == 125).all() and (frame[:, 8:] == 200).all()


def test_upright_cut_levels_a_tilted_eye_line_and_from_upright_undoes_it():
    import cv2

    frame = cv2.GaussianBlur(_frame(240, 320, seed=4), (0, 0), 4)
    region = (100, 40, 221, 161)  # 121 x 121
    cx, cy = 160.5, 100.5
    turn = 30.0  # the eye line runs 30 degrees clockwise on screen: the image-right eye lower
    t = np.radians(turn)
    eyes = [(cx + d * np.cos(t), cy + d * np.sin(t)) for d in (-30, 30)]
    for x, y in eyes:
        cv2.circle(frame, (int(round(x)), int(round(y))), 4, (255, 255, 255), -1)
    up = c.upright_cut(frame, region, turn, 64)
    assert up.shape == (64, 64, 3)
    bright = up[..., 0].astype(int) + up[..., 1] + up[..., 2] > 700
    left, right = (np.argwhere(bright[:, half]) for half in (slice(0, 32), slice(32, 64)))
    assert abs(left[:, 0].mean() - right[:, 0].mean()) < 1.5  # level now
    assert abs(left[:, 0].mean() - 32) < 2  # and through the centre, 2 x 30 px apart at 64 / 121
    assert 28 < (right[:, 1].mean() + 32) - left[:, 1].mean() < 36
    back = c.from_upright(up, (121, 121), turn)
    crop = c.cut(frame, region)
    yy, xx = np.mgrid[:121, :121]
    inner = (xx - 60) ** 2 + (yy - 60) ** 2 < 55 ** 2
    assert np.abs(back.astype(int) - crop)[inner].mean() < 6  # the same picture, resampled twice
    matte = c.from_upright(np.ones((64, 64), np.float32), (121, 121), turn, border=cv2.BORDER_CONSTANT)
    assert matte[60, 60] == 1.0 and matte[0, 0] == 0.0  # the turned square's corners lie outside it
    assert matte[inner].min() > 0.99
