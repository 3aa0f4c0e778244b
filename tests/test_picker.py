"""The donor picker: a new face is drawn with several donors and keeps the drawing a face
recogniser finds least like the original (faceanon.picker, Synthesizer._picked)."""

import json
import shutil
import subprocess
import sys
from pathlib import Path

import cv2
import numpy as np
import pytest
from test_synthesis import S, context_weights_dir, donors_in, face_map

from faceanon import partmaps, picker, synthesis, weights
from faceanon.errors import WeightsError
from faceanon.picker import CHIP, TEMPLATE, DonorPicker, chip_warp, cut_chips

ROOT = Path(__file__).resolve().parent.parent
DATA = ROOT / "tests" / "data"


def test_the_chip_puts_the_eyes_and_mouth_on_the_template():
    # a face's anchors (crop px) under a similarity: rotated 10 degrees, scaled 0.7, shifted
    a = np.deg2rad(10)
    rot = 0.7 * np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]])
    anchors = (TEMPLATE @ rot.T + [9, 14]).astype(np.float32)
    warp = chip_warp(anchors, 128)
    np.testing.assert_allclose(anchors @ warp[:, :2].T + warp[:, 2], TEMPLATE, atol=1e-3)
    # an image with three dots at the anchors: the chip shows them at the template
    img = np.zeros((128, 128, 3), np.uint8)
    for x, y in anchors:
        cv2.circle(img, (round(x), round(y)), 2, (255, 255, 255), -1)
    chip = cut_chips(img[None], warp)[0].mean(0)
    assert chip.shape == (CHIP, CHIP)
    for x, y in TEMPLATE:
        assert chip[round(y), round(x)] > 100
    # no anchors: the crop's centre 1/1.3 (the face box) fills the chip
    warp = chip_warp(None, 128)
    corner = np.array([128 * 0.115, 128 * 0.115])
    np.testing.assert_allclose(warp[:, :2] @ corner + warp[:, 2], [0, 0], atol=0.1)


def mean_colour_picker(candidates=4):
    """A recogniser that knows a face by its mean colour (chip centre): enough to tell drawings apart."""
    calls = []

    def embed(chips):
        calls.append(len(chips))
        return chips[:, :, 40:80, 40:80].mean((2, 3)) - 100.0

    return DonorPicker(embed, candidates), calls


def test_choose_keeps_the_drawing_least_like_the_original(monkeypatch):
    monkeypatch.setattr(picker, "SHARPEST", 1.0)  # every candidate counts
    rng = np.random.default_rng(0)
    original = np.full((S, S, 3), (200, 90, 60), np.uint8)
    drawings = np.stack([original, np.full_like(original, (190, 100, 70)), np.full_like(original, (60, 90, 200)),
                         original])
    drawings = np.clip(drawings + rng.integers(-3, 4, drawings.shape), 0, 255).astype(np.uint8)
    p, calls = mean_colour_picker()
    assert p.choose(original, drawings, None) == 2
    assert calls == [5]  # the original and the 4 drawings in one call
    assert p.per_face(1) == 4 and p.per_face(40) == 2 and p.per_face(picker.FRAME_BUDGET // 3) == 3
    with pytest.raises(ValueError):
        DonorPicker(lambda c: c, 1)


def test_the_pick_is_made_among_the_sharper_drawings(monkeypatch):
    """A soft drawing is harder to recognise but looks less real: only the sharpest SHARPEST share
    of the candidates is chosen from."""
    original = np.full((S, S, 3), 120, np.uint8)
    checker = (np.indices((S, S)).sum(0) % 2 * 80 - 40)[..., None]

    def textured(colour):
        return np.clip(np.full((S, S, 3), colour) + checker, 0, 255).astype(np.uint8)

    far_soft = np.full((S, S, 3), (30, 200, 60), np.uint8)
    nearer_sharp = textured((120, 160, 100))
    same_sharp, same_soft = textured(120), original.copy()
    drawings = np.stack([far_soft, nearer_sharp, same_sharp, same_soft])
    p, _ = mean_colour_picker()
    assert picker.SHARPEST == 0.5
    assert p.choose(original, drawings, None) == 1
    monkeypatch.setattr(picker, "SHARPEST", 1.0)
    assert p.choose(original, drawings, None) == 0


def picked_synth(tmp_path, candidates=4):
    maps = [face_map(eye_dx=d, mouth_y=22 + d % 3) for d in (3, 4, 5, 6, 7)]
    wdir = donors_in(context_weights_dir(tmp_path / "w"), maps)
    synth = synthesis.load_synthesizer(wdir, engine="torch")
    p, calls = mean_colour_picker(candidates)
    synth.picker = p
    return synth, calls


def test_a_track_keeps_the_donor_its_first_drawing_picked(tmp_path):
    synth, calls = picked_synth(tmp_path)
    crops = np.random.default_rng(1).integers(0, 256, (2, S, S, 3), dtype=np.uint8)
    _, first, _ = synth(crops, keys=[7, 8])
    assert calls == [5, 5]  # each new face: original + 4 candidates
    chosen = dict(synth._donor_of)
    assert set(chosen) == {7, 8}
    for k, d in chosen.items():  # a candidate from key % K on
        assert (d - k % 5) % 5 < 4
    _, again, _ = synth(crops[::-1], keys=[8, 7])  # later frames: no new pick, the same donors
    assert calls == [5, 5] and synth._donor_of == chosen
    assert np.array_equal(again[::-1], first)
    synth.forget({7})
    assert set(synth._donor_of) == {8}
    # the picked donor is what was drawn: each part map is that donor's transplant into G's own map
    own = synthesis.load_synthesizer(tmp_path / "w", engine="torch", parts="own")
    _, own_parts, _ = own(crops, keys=[7, 8])
    for part, o, k in zip(first, own_parts, (7, 8), strict=True):
        assert np.array_equal(part, partmaps.transplant_parts(o, synth.donors[chosen[k]]))


def test_without_keys_every_face_is_picked_and_a_failing_picker_fails_closed(tmp_path):
    synth, calls = picked_synth(tmp_path, candidates=3)
    crops = np.random.default_rng(2).integers(0, 256, (3, S, S, 3), dtype=np.uint8)
    faces, _, masks = synth(crops)
    assert calls == [4, 4, 4] and not synth._donor_of

    def broken(chips):
        raise RuntimeError("recogniser down")

    synth.picker = DonorPicker(broken, 3)
    with pytest.warns(RuntimeWarning, match="picking a donor failed"):
        faces, parts, masks = synth(crops, keys=[1, 2, 3])
    # still redrawn, with donor key % K, inside a mask that covers each face's oval
    assert synth._donor_of == {1: 1, 2: 2, 3: 3}
    assert (masks > 0).any(axis=(1, 2)).all()
    assert not np.array_equal(faces, crops)


def test_the_shipped_recogniser_tells_two_people_apart(monkeypatch):
    monkeypatch.setattr(picker, "SHARPEST", 1.0)  # by identity alone
    if not picker.listed(ROOT / "weights"):
        pytest.skip("weights/mobileface.onnx is not shipped")
    p = picker.load_picker(ROOT / "weights")
    chips = []
    for name in ("obama", "biden"):
        img = cv2.cvtColor(cv2.imread(str(DATA / f"{name}.jpg")), cv2.COLOR_BGR2RGB)
        s = min(img.shape[:2])
        chips.append(cv2.resize(img[:s, (img.shape[1] - s) // 2:][:, :s], (128, 128), interpolation=cv2.INTER_AREA))
    obama, biden = chips
    shifted = np.roll(obama, 3, axis=1)  # the same face, cut 3 px to the side
    # of (the same face, another person) the picker keeps the other person
    assert p.choose(obama, np.stack([shifted, biden]), None) == 1
    assert p.choose(obama, np.stack([biden, shifted]), None) == 0


def test_a_recogniser_file_that_fails_its_check_is_refused(tmp_path):
    wdir = tmp_path / "w"
    wdir.mkdir()
    shutil.copy(ROOT / "weights" / picker.FILE, wdir)
    (wdir / "manifest.json").write_text(json.dumps({"files": {
        picker.FILE: weights.read_manifest(ROOT / "weights")[picker.FILE]}}))
    picker.load_picker(wdir)
    with open(wdir / picker.FILE, "ab") as f:
        f.write(b"x")
    with pytest.raises(WeightsError, match="sha256"):
        picker.load_picker(wdir)


def test_the_cli_refuses_pick_0(tmp_path):
    done = subprocess.run([sys.executable, "-m", "faceanon", str(DATA / "obama.jpg"), "-o", str(tmp_path / "o.jpg"),
                           "--pick", "0"], capture_output=True, text=True)
    assert done.returncode != 0 and "pick" in done.stderr and "Traceback" not in done.stderr
    assert not (tmp_path / "o.jpg").exists()


def test_every_shipped_weight_file_says_where_it_came_from():
    """Each file in weights/ (besides the docs, the manifest, the training defaults and the sample
    grids) is in the manifest with its sha256, size, licence and source."""
    folder = ROOT / "weights"
    entries = weights.read_manifest(folder)
    files = {p.name for p in folder.iterdir() if p.is_file()} - {"README.md", "manifest.json", "train_default.json"}
    assert files == set(entries)
    for name, entry in entries.items():
        assert weights.sha256_file(folder / name) == entry["sha256"], name
        assert (folder / name).stat().st_size == entry["bytes"], name
        assert entry["licence"] and entry["source"], name
