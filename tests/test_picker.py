"""The donor picker: a new face gets the donor a face recogniser predicts least like the original,
or the least like of a few drawn (faceanon.picker, Synthesizer._picked)."""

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
    # a face's anchors (crop px) under a similarity: rotated 10 degrees, scaled to 0.7 of a 112 chip, shifted
    a = np.deg2rad(10)
    rot = 0.7 * 112 / CHIP * np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]])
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
    corner = np.full(2, 128 * (1 - 1 / 1.3) / 2)
    np.testing.assert_allclose(warp[:, :2] @ corner + warp[:, 2], [0, 0], atol=0.1)


def mean_colour_picker(candidates=1, bias=None):
    """A recogniser that knows a face by its mean colour (chip centre): enough to tell drawings
    apart. Its donor bias (5 donors) predicts donor 3 least like a reddish face, then 1, 4, 0, 2."""
    calls = []

    def embed(chips):
        calls.append(len(chips))
        return chips[:, :, 80:150, 80:150].mean((2, 3)) - 100.0

    if bias is None:
        bias = np.array([[0.0, 0, 0], [-0.2, 0, 0], [0.2, 0, 0], [-0.3, 0, 0], [-0.1, 0, 0]])
    return DonorPicker(embed, bias, candidates), calls


def test_the_ranking_puts_the_donor_predicted_least_like_first_and_worn_donors_last():
    p, _ = mean_colour_picker()
    reddish = np.array([1.0, 0, 0])
    assert p.order(reddish) == [3, 1, 4, 0, 2]
    assert p.order(reddish, taken={3, 4}) == [1, 0, 2, 3, 4]
    assert p.order(-reddish) == [2, 0, 4, 1, 3]
    assert p.per_face(1) == 1
    assert DonorPicker(p._embed, p.bias, 4).per_face(40) == 1
    assert DonorPicker(p._embed, p.bias, 8).per_face(picker.FRAME_BUDGET // 3) == 3
    with pytest.raises(ValueError):
        DonorPicker(p._embed, p.bias, 0)


def test_fit_bias_recovers_each_donors_pull():
    """Drawings = the face's own embedding + its donor's pull + noise: the fit finds the pulls (up
    to their common mean), so the ranking of a face is the one the true pulls give."""
    rng = np.random.default_rng(0)
    faces = rng.normal(size=(300, 1, 16))
    pulls = 0.3 * rng.normal(size=(1, 6, 16))
    drawings = faces + pulls + 0.05 * rng.normal(size=(300, 6, 16))
    bias = picker.fit_bias(drawings)
    assert bias.shape == (6, 16) and bias.dtype == np.float32
    np.testing.assert_allclose(bias.mean(0), 0, atol=1e-6)
    # each face's drawings are unit-normalized before the mean: compare directions
    want = pulls[0] - pulls[0].mean(0)
    cos = (bias * want).sum(1) / np.linalg.norm(bias, axis=1) / np.linalg.norm(want, axis=1)
    assert cos.min() > 0.95


def test_choose_keeps_the_drawing_least_like_the_original():
    rng = np.random.default_rng(0)
    original = np.full((S, S, 3), (200, 90, 60), np.uint8)
    drawings = np.stack([original, np.full_like(original, (190, 100, 70)), np.full_like(original, (60, 90, 200)),
                         original])
    drawings = np.clip(drawings + rng.integers(-3, 4, drawings.shape), 0, 255).astype(np.uint8)
    p, calls = mean_colour_picker(4)
    e0 = p.embed(original[None], [None])[0]
    assert p.choose(e0, drawings, None) == 2
    assert calls == [1, 4]  # the original once, then the 4 drawings in one call


def picked_synth(tmp_path, candidates=1):
    maps = [face_map(eye_dx=d, mouth_y=22 + d % 3) for d in (3, 4, 5, 6, 7)]
    wdir = donors_in(context_weights_dir(tmp_path / "w"), maps)
    synth = synthesis.load_synthesizer(wdir, engine="torch")
    p, calls = mean_colour_picker(candidates)
    synth.picker = p
    return synth, calls


def reddish_crops(n, seed):
    crops = np.random.default_rng(seed).integers(0, 60, (n, S, S, 3), dtype=np.uint8)
    crops[..., 0] += 180
    return crops


def test_new_faces_get_the_predicted_donor_each_its_own_and_a_track_keeps_it(tmp_path):
    synth, calls = picked_synth(tmp_path)
    crops = reddish_crops(2, 1)
    _, first, _ = synth(crops, keys=[7, 8])
    assert calls == [2]  # both originals in one call, no drawing compared
    assert synth._donor_of == {7: 3, 8: 1}  # the ranking's first, then the next for the second face
    _, again, _ = synth(crops[::-1], keys=[8, 7])  # later frames: no new pick, the same donors
    assert calls == [2] and synth._donor_of == {7: 3, 8: 1}
    assert np.array_equal(again[::-1], first)
    _, _, _ = synth(reddish_crops(2, 3), keys=[8, 9])  # track 7 ended: its donor is free again
    assert synth._donor_of == {8: 1, 9: 3}
    # the picked donor is what was drawn: each part map is that donor's transplant into G's own map
    own = synthesis.load_synthesizer(tmp_path / "w", engine="torch", parts="own")
    _, own_parts, _ = own(crops, keys=[7, 8])
    for part, o, d in zip(first, own_parts, (3, 1), strict=True):
        assert np.array_equal(part, partmaps.transplant_parts(o, synth.donors[d]))


def test_with_candidates_the_drawing_least_like_the_original_is_kept(tmp_path):
    synth, calls = picked_synth(tmp_path, candidates=3)
    crops = reddish_crops(2, 2)
    synth(crops)  # no keys: every face is new, each compared over the first 3 of its ranking
    assert calls == [2, 3, 3] and not synth._donor_of
    # the drawings' mean colour is what this recogniser sees: the kept one is the least like
    x = synthesis._to_unit(crops[:1])
    own = synthesis._softmax(synth._run_G(x)).argmax(1).astype(np.uint8)[0]
    hull = partmaps.face_hull(own)
    mask = partmaps.face_mask(own, np.array([S * 0.115, S * 0.115, S * 0.885, S * 0.885]), hull=hull)
    mask = mask.astype(np.float32)
    fakes, maps = synth._drawings(x[0], own, hull, mask, [3, 1, 4], None)
    drawn = synthesis._to_uint8(synth._composite(fakes, x[0], mask))
    e0 = synth.picker.embed(crops[:1], [partmaps.anchors(own, hull)])[0]
    k = synth.picker.choose(e0, drawn, partmaps.anchors(own, hull))
    # the kept candidate is the face's drawing: G^s runs once per new face (its candidates), not again
    runs, run_G_s = [], synth._run_G_s
    synth._run_G_s = lambda *a: runs.append(len(a[0])) or run_G_s(*a)
    faces, parts, _ = synth(crops, keys=[5, 6])
    assert synth._donor_of[5] == [3, 1, 4][k] and synth._donor_of[6] != [3, 1, 4][k]
    assert runs == [3, 3]
    assert np.array_equal(faces[0], drawn[k])
    # ... and its part map is the one it was drawn from: the donor's parts on this face
    assert np.array_equal(parts[0], maps[k])
    assert np.array_equal(maps[k], partmaps.transplant_parts(own, synth.donors[[3, 1, 4][k]]))


def test_a_failing_picker_fails_closed(tmp_path):
    synth, _ = picked_synth(tmp_path)
    crops = reddish_crops(3, 4)

    def broken(chips):
        raise RuntimeError("recogniser down")

    synth.picker = DonorPicker(broken, synth.picker.bias, 1)
    with pytest.warns(RuntimeWarning, match="picking a donor failed"):
        faces, parts, masks = synth(crops, keys=[1, 2, 3])
    # still redrawn, with donor key % K, inside a mask that covers each face's oval
    assert synth._donor_of == {1: 1, 2: 2, 3: 3}
    assert (masks > 0).any(axis=(1, 2)).all()
    assert not np.array_equal(faces, crops)


def shipped_or_skip():
    if not picker.listed(ROOT / "weights"):
        pytest.skip(f"weights/{picker.FILE} is not shipped")


def test_the_shipped_recogniser_tells_two_people_apart():
    shipped_or_skip()
    p = picker.load_picker(ROOT / "weights")
    chips = []
    for name in ("obama", "biden"):
        img = cv2.cvtColor(cv2.imread(str(DATA / f"{name}.jpg")), cv2.COLOR_BGR2RGB)
        s = min(img.shape[:2])
        chips.append(cv2.resize(img[:s, (img.shape[1] - s) // 2:][:, :s], (128, 128), interpolation=cv2.INTER_AREA))
    obama, biden = chips
    shifted = np.roll(obama, 3, axis=1)  # the same face, cut 3 px to the side
    e0 = p.embed(obama[None], [None])[0]
    # of (the same face, another person) the picker keeps the other person
    assert p.choose(e0, np.stack([shifted, biden]), None) == 1
    assert p.choose(e0, np.stack([biden, shifted]), None) == 0


def test_the_shipped_bias_fits_the_shipped_donors_and_recogniser():
    shipped_or_skip()
    synth = synthesis.load_synthesizer(ROOT / "weights")
    p = synth.picker
    assert p is not None and p.bias.shape == (len(synth.donors), 1024)
    entry = weights.read_manifest(ROOT / "weights")[picker.BIAS_FILE]
    manifest = weights.read_manifest(ROOT / "weights")
    assert entry["fit_for"] == {name: manifest[name]["sha256"] for name in entry["fit_for"]}
    # distinct donors pull apart: the ranking of a real face is not the same for every face
    faces = [cv2.resize(cv2.cvtColor(cv2.imread(str(DATA / f"{n}.jpg")), cv2.COLOR_BGR2RGB), (S, S))
             for n in ("obama", "biden")]
    e = p.embed(np.stack(faces), [None, None])
    assert p.order(e[0]) != p.order(e[1])


@pytest.mark.parametrize("name", [picker.FILE, picker.BIAS_FILE])
def test_a_picker_file_that_fails_its_check_is_refused(tmp_path, name):
    shipped_or_skip()
    wdir = tmp_path / "w"
    wdir.mkdir()
    entries = weights.read_manifest(ROOT / "weights")
    for f in (picker.FILE, picker.BIAS_FILE):
        shutil.copy(ROOT / "weights" / f, wdir)
    (wdir / "manifest.json").write_text(json.dumps({"files": {f: entries[f] for f in (picker.FILE, picker.BIAS_FILE)}}))
    picker.load_picker(wdir)
    with open(wdir / name, "ab") as f:
        f.write(b"x")
    with pytest.raises(WeightsError, match="sha256"):
        picker.load_picker(wdir)


def test_the_cli_refuses_a_negative_pick(tmp_path):
    done = subprocess.run([sys.executable, "-m", "faceanon", str(DATA / "obama.jpg"), "-o", str(tmp_path / "o.jpg"),
                           "--pick", "-1"], capture_output=True, text=True)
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
