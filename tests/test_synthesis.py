"""G^s∘G through the real code path: checkpoints written as `faceanon export` writes them, loaded
via the sha256 manifest, run by the Synthesizer and the Anonymizer in synth mode. Tiny random-init
networks: this tests plumbing and contracts, not face quality."""

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import cv2
import numpy as np
import pytest
import torch
from skimage import data as skdata

from faceanon import models, partmaps, synthesis, weights
from faceanon.config import CompositeConfig, RefineConfig
from faceanon.device import resolve_device
from faceanon.errors import DeviceError, WeightsError
from faceanon.pipeline import Anonymizer, load_anonymizer
from faceanon.types import N_PARTS, PART_LABELS

ROOT = Path(__file__).resolve().parent.parent
S = 32


def tiny_weights(directory: Path, z_dim: int = 4, g_s: tuple[str, dict] | None = None) -> Path:
    """A weights folder with the shipped detector and random-init G / G^s at S (``g_s``: another
    (arch, args) for G^s, e.g. the context G^s)."""
    directory.mkdir(parents=True, exist_ok=True)
    shutil.copy(ROOT / "weights" / "centerface.onnx", directory)
    (directory / "manifest.json").write_text(json.dumps({"files": {
        "centerface.onnx": weights.read_manifest(ROOT / "weights")["centerface.onnx"]}}))
    torch.manual_seed(0)
    nets = {
        synthesis.G_FILE: ("resnet_generator", dict(in_channels=3, out_channels=N_PARTS, ngf=4, n_blocks=1)),
        synthesis.G_S_FILE: g_s or ("spade_generator", dict(size=S, label_channels=N_PARTS, nf=4, z_dim=z_dim,
                                                            spade_hidden=8)),
    }
    for name, (arch, args) in nets.items():
        net = models.build(arch, **args)
        state = {k: v.half() if v.is_floating_point() else v for k, v in net.state_dict().items()}
        path = weights.save_checkpoint(directory / name, arch, args, state, input_size=S, labels=list(PART_LABELS))
        weights.add_to_manifest(path, role="test", licence="test", source="tests/test_synthesis.py random init")
    return directory


@pytest.fixture(scope="module")
def wdir(tmp_path_factory):
    return tiny_weights(tmp_path_factory.mktemp("w"))


def test_a_cpu_without_native_bf16_draws_in_fp32(wdir, monkeypatch):
    """torch emulates bf16 autocast on an AVX2-only CPU (~5x slower than fp32): the Synthesizer
    asked for bf16 there draws exactly what its fp32 twin draws."""
    monkeypatch.setattr(synthesis, "cpu_bf16", lambda: False)
    crops = np.random.default_rng(0).integers(0, 256, (2, S, S, 3), dtype=np.uint8)
    asked = synthesis.load_synthesizer(wdir, engine="torch", seed=3)
    assert asked.bf16 is False and asked.precision == "fp32"
    twin = synthesis.load_synthesizer(wdir, engine="torch", seed=3)
    twin.bf16 = False
    np.testing.assert_array_equal(asked(crops)[0], twin(crops)[0])
    monkeypatch.setattr(synthesis, "cpu_bf16", lambda: True)
    assert synthesis.load_synthesizer(wdir, engine="torch").bf16 is True


def test_auto_engine_is_openvino_wherever_it_is_installed(wdir, monkeypatch, tmp_path):
    """OpenVINO fp32 beats torch on a CPU without bf16 kernels too (110 vs 181 ms per face)."""
    from faceanon import inference

    if not inference.available():
        pytest.skip("OpenVINO is not installed (fast extra)")
    monkeypatch.setenv("FACEANON_CACHE", str(tmp_path))
    monkeypatch.setattr(inference, "bf16_supported", lambda: False)
    synth = synthesis.load_synthesizer(wdir)
    assert synth.engine == "openvino"
    assert synth.precision == "fp32"


def test_synthesizer_shapes_and_dtypes(wdir):
    synth = synthesis.load_synthesizer(wdir, device="cpu", seed=1)
    crops = np.random.default_rng(0).integers(0, 256, (3, S, S, 3), dtype=np.uint8)
    faces, parts, masks = synth(crops)
    assert faces.shape == (3, S, S, 3) and faces.dtype == np.uint8
    assert parts.shape == (3, S, S) and parts.dtype == np.uint8 and parts.max() < N_PARTS
    empty_faces, empty_parts, _ = synth(crops[:0])
    assert empty_faces.shape == (0, S, S, 3)


def test_seed_makes_synthesis_reproducible(wdir):
    crops = np.random.default_rng(0).integers(0, 256, (2, S, S, 3), dtype=np.uint8)
    a = synthesis.load_synthesizer(wdir, seed=7)(crops)[0]
    b = synthesis.load_synthesizer(wdir, seed=7)(crops)[0]
    assert np.array_equal(a, b)


def test_keys_fix_each_faces_noise(wdir):
    """A tracked face (same key) gets the same new face in every frame, whatever else is in the batch."""
    crops = np.random.default_rng(0).integers(0, 256, (2, S, S, 3), dtype=np.uint8)
    synth = synthesis.load_synthesizer(wdir, seed=7)
    a = synth(crops, keys=[5, 9])[0]
    b = synth(crops[::-1].copy(), keys=[9, 5])[0]  # later call, other order
    assert np.array_equal(a, b[::-1])
    c = synth(crops, keys=[6, 9])[0]
    assert not np.array_equal(a[0], c[0]) and np.array_equal(a[1], c[1])
    d = synthesis.load_synthesizer(wdir, seed=8)(crops, keys=[5, 9])[0]
    assert not np.array_equal(a, d)  # the run's seed still matters
    with pytest.raises(ValueError):
        synth(crops, keys=[1])


def test_synth_mode_end_to_end_on_real_face(wdir):
    anon = load_anonymizer("synth", weights_dir=wdir, device="cpu", tracking=False)
    assert anon.mode == "synth"
    img = skdata.astronaut()
    res = anon.process(img)
    assert len(res.regions) == 1 and res.fallbacks == 0
    x1, y1, x2, y2 = (int(v) for v in res.regions[0])
    # the inner face oval is replaced
    cy, cx = (y1 + y2) // 2, (x1 + x2) // 2
    centre = (slice(cy - 5, cy + 5), slice(cx - 5, cx + 5))
    assert np.abs(res.frame[centre].astype(int) - img[centre].astype(int)).mean() > 3
    # far from the face nothing changed
    assert np.array_equal(res.frame[400:, :100], img[400:, :100])


def test_auto_mode_picks_synth_when_weights_installed(wdir, tmp_path):
    assert load_anonymizer("auto", weights_dir=wdir, device="cpu").mode == "synth"
    bare = tmp_path / "bare"
    bare.mkdir()
    shutil.copy(wdir / "centerface.onnx", bare)
    entry = weights.read_manifest(wdir)["centerface.onnx"]
    (bare / "manifest.json").write_text(json.dumps({"files": {"centerface.onnx": entry}}))
    assert load_anonymizer("auto", weights_dir=bare, device="cpu").mode == "blur"
    with pytest.raises(WeightsError, match="no generator weights"):
        load_anonymizer("synth", weights_dir=bare, device="cpu")


def test_tampered_generator_fails_sha256(wdir, tmp_path):
    bad = tmp_path / "bad"
    shutil.copytree(wdir, bad)
    blob = bytearray((bad / synthesis.G_S_FILE).read_bytes())
    blob[-100] ^= 0x55
    (bad / synthesis.G_S_FILE).write_bytes(bytes(blob))
    with pytest.raises(WeightsError, match="sha256"):
        synthesis.load_synthesizer(bad)


def test_cuda_request_without_cuda_is_device_error():
    if torch.cuda.is_available():
        pytest.skip("CUDA present")
    with pytest.raises(DeviceError):
        resolve_device("cuda")


@pytest.mark.gpu
@pytest.mark.weights
def test_the_shipped_generators_draw_on_cuda_in_bf16_as_on_the_cpu():
    """On a GPU with bf16 the torch engine draws in bf16 autocast (the CPU engines' precision):
    the same faces as the CPU's fp32 drawing of the same crops, to within bf16 rounding."""
    if not torch.cuda.is_available():
        pytest.skip("no CUDA device")
    crops = np.stack([cv2.resize(np.ascontiguousarray(img[y1:y2, x1:x2]), (128, 128), interpolation=cv2.INTER_AREA)
                      for img, (x1, y1, x2, y2) in ((skdata.astronaut(), (150, 25, 300, 215)),)])
    gpu = synthesis.load_synthesizer(device="cuda", engine="torch", seed=1, pick=0)
    cpu = synthesis.load_synthesizer(device="cpu", engine="torch", seed=1, pick=0)
    cpu.bf16 = False
    assert gpu.precision == ("bf16" if torch.cuda.is_bf16_supported() else "fp32")
    (a, _, ma), (b, _, mb) = gpu(crops), cpu(crops)
    inside = (ma > 0.5) & (mb > 0.5)
    assert inside.sum() > 0.95 * max((ma > 0.5).sum(), (mb > 0.5).sum())  # the same region, edges aside
    assert inside.mean() > 0.2 and np.abs(a.astype(int) - crops.astype(int))[inside].mean() > 5  # redrawn
    assert np.abs(a.astype(int) - b.astype(int))[inside].mean() < 4


class Boom:
    input_size = S

    def __call__(self, crops, keys=None):
        raise RuntimeError("nan in G^s")


def test_broken_synthesizer_fails_closed_with_real_detector(wdir):
    real = load_anonymizer("blur", weights_dir=wdir, device="cpu", tracking=False)
    anon = Anonymizer(real.detector, composite=CompositeConfig(mode="synth", input_size=S), refine=RefineConfig(),
                      synthesizer=Boom())
    img = skdata.astronaut()
    res = anon.process(img)
    assert res.fallbacks == 1
    x1, y1, x2, y2 = (int(v) for v in res.regions[0])
    face = (slice(y1, y2), slice(x1, x2))
    assert np.abs(res.frame[face].astype(int) - img[face].astype(int)).mean() > 8


class LabelsG(torch.nn.Module):
    """Stand-in G that returns fixed logits: skin everywhere with isolated 'nose' pixels."""

    def forward(self, x):
        logits = torch.zeros(x.shape[0], N_PARTS, x.shape[2], x.shape[3])
        logits[:, 1] = 1.0
        logits[:, 2, ::4, ::4] = 5.0  # dotted noise
        logits[:, 2, 8:16, 8:16] = 5.0  # a real 8x8 part
        return logits


class EchoGs(torch.nn.Module):
    def forward(self, seg):
        return seg[:, :3] * 2 - 1


def test_weights_dir_also_locates_the_detector(wdir, tmp_path):
    bad = tmp_path / "bad_detector"
    shutil.copytree(wdir, bad)
    data = bytearray((bad / "centerface.onnx").read_bytes())
    data[4000] ^= 0xFF
    (bad / "centerface.onnx").write_bytes(bytes(data))
    with pytest.raises(WeightsError, match="sha256"):
        load_anonymizer("blur", weights_dir=bad, device="cpu")


# ---------------------------------------------------------------- donor parts

L = {name: i for i, name in enumerate(PART_LABELS)}


def face_map(s=S, face=(6, 4, 26, 30), eyes_y=12, eye_dx=5, nose=(14, 20), mouth_y=24, hair=True):
    """A drawn part map: hair band on top, a face ellipse of skin, eyes, brows, a nose and lips."""
    import cv2

    m = np.zeros((s, s), np.uint8)
    x1, y1, x2, y2 = face
    cx = (x1 + x2) // 2
    if hair:
        m[max(0, y1 - 3): y1 + 3, x1:x2] = L["hair"]
    cv2.ellipse(m, (cx, (y1 + y2) // 2), ((x2 - x1) // 2, (y2 - y1) // 2), 0, 0, 360, L["skin"], -1)
    for sx in (-1, 1):
        m[eyes_y: eyes_y + 2, cx + sx * eye_dx - 1: cx + sx * eye_dx + 2] = L["eyes"]
        m[eyes_y - 3: eyes_y - 2, cx + sx * eye_dx - 2: cx + sx * eye_dx + 3] = L["eyebrows"]
    m[nose[0]: nose[1], cx - 1: cx + 2] = L["nose"]
    m[mouth_y: mouth_y + 2, cx - 3: cx + 4] = L["lip"]
    return m


def test_transplant_keeps_the_outline_and_takes_the_inner_parts_from_the_donor():
    own = face_map()
    own[28, 2] = L["hair"]  # an isolated dot of G's outside the face
    donor = face_map(face=(2, 2, 30, 31), eyes_y=9, eye_dx=8, nose=(11, 22), mouth_y=26, hair=False)
    out = partmaps.transplant_parts(own, donor)
    hull = partmaps.face_hull(own)
    # background, hair: G's map of the face itself, without its scattered dots
    assert np.array_equal(out[~hull], partmaps.majority(own, 5)[~hull]) and out[28, 2] == L["background"]
    assert (out[~hull] == L["hair"]).sum() > 0.8 * (own[~hull] == L["hair"]).sum()
    assert set(np.unique(out[hull])) <= {L["skin"], *partmaps.INNER}
    for part in ("eyes", "eyebrows", "nose", "lip"):
        assert (out == L[part]).sum() > 0
    # the donor's layout placed on the face's own eyes and mouth: the donor's proportions (eye
    # spacing / eye-to-mouth height), the own face's position
    def ratio(m):
        (lx, ly), (rx, ry), (mx, my) = partmaps.anchors(m)
        return (rx - lx) / (my - (ly + ry) / 2)

    wide = face_map(face=(2, 2, 30, 31), eyes_y=9, eye_dx=9, nose=(11, 17), mouth_y=19, hair=False)
    placed = partmaps.transplant_parts(own, wide)
    assert abs(ratio(placed) - ratio(wide)) < 0.25 < 0.6 < abs(ratio(own) - ratio(wide))
    assert np.abs(partmaps.anchors(placed).mean(0) - partmaps.anchors(own).mean(0)).max() < 2.0
    assert not np.array_equal(out == L["eyes"], own == L["eyes"])
    # without a mouth in the donor: its layout scaled from its face box into the own one
    no_mouth = donor.copy()
    no_mouth[no_mouth == L["lip"]] = L["skin"]
    boxed = partmaps.transplant_parts(own, no_mouth)
    ex, own_ex = np.nonzero(boxed == L["eyes"])[1], np.nonzero(own == L["eyes"])[1]
    assert ex.max() - ex.min() > own_ex.max() - own_ex.min()
    # G's map may have no face at all: the donor's map is used whole
    assert np.array_equal(partmaps.transplant_parts(np.zeros_like(own), donor), donor)
    with pytest.raises(ValueError):
        partmaps.transplant_parts(own, np.zeros_like(own))
    # the donor's box, computed once when the donors are loaded, gives the same map
    box = partmaps.donor_box(donor)
    assert box == (2, 2, 30, 30)  # the drawn ellipse: centre (16, 16), semi-axes 14
    assert np.array_equal(partmaps.transplant_parts(own, donor, box), out)


def mouth_face(gap: int, half_width: int = 6, lips=(2, 3), mouth_y: int = 42, s: int = 64) -> np.ndarray:
    """A drawn 64 px part map (:func:`face_map` scaled) whose mouth is parted by ``gap`` rows: upper
    lip, ``gap`` rows of the inside of the mouth, lower lip, ``2 * half_width + 1`` wide."""
    m = face_map(s, face=(12, 8, 52, 60), eyes_y=24, eye_dx=10, nose=(28, 38), mouth_y=0)
    m[m == L["lip"]] = L["skin"]
    cx = 32
    cols = slice(cx - half_width, cx + half_width + 1)
    m[mouth_y:mouth_y + lips[0], cols] = L["lip"]
    m[mouth_y + lips[0]:mouth_y + lips[0] + gap, cols] = L["mouth"]
    m[mouth_y + lips[0] + gap:mouth_y + lips[0] + gap + lips[1], cols] = L["lip"]
    return m


def mouth_rows(m: np.ndarray, x: int = 32) -> tuple[int, int, int]:
    """(top of the lips, rows of the inside, bottom of the lips) in column ``x``."""
    rows = np.nonzero(np.isin(m[:, x], partmaps.MOUTH))[0]
    return int(rows.min()), int((m[:, x] == L["mouth"]).sum()), int(rows.max())


def test_the_donors_lips_part_as_far_as_the_faces_own():
    """A donor's mouth is one fixed map: without open_like every frame of a talking face would be
    drawn with the same mouth. The donor's lips (shape, thickness) are kept; how far they are
    parted, in proportion to the mouth's width, is the face's own."""
    closed_donor = mouth_face(0, half_width=8)
    for gap in (0, 2, 4, 6):
        own = mouth_face(gap)
        out = partmaps.transplant_parts(own, closed_donor)
        top, inside, bottom = mouth_rows(out)
        width = int(np.ptp(np.nonzero(np.isin(out, partmaps.MOUTH).any(0))[0])) + 1
        # parted like the own face, relative to the mouth's width (the donor's is wider)
        assert abs(inside / width - partmaps.OPEN_GAIN * gap / 13) <= 1.5 / width, (gap, inside, width)
        # the lips are the donor's: as thick as the donor's (scaled onto the face), above and below
        assert (out[:, 32] == L["lip"]).sum() == pytest.approx(5 * (width / 17), abs=1.5)
        assert out[top, 32] == L["lip"] and out[bottom, 32] == L["lip"]
    # the jaw opens the mouth: the lower lip moves further than the upper one
    shut, wide = (mouth_rows(partmaps.transplant_parts(mouth_face(g), closed_donor)) for g in (0, 6))
    assert wide[2] - shut[2] > shut[0] - wide[0] >= 0
    # an open donor closes on a closed face; without follow_mouth it stays as it was drawn
    open_donor = mouth_face(6, half_width=8)
    assert not (partmaps.transplant_parts(mouth_face(0), open_donor) == L["mouth"]).any()
    assert mouth_rows(partmaps.transplant_parts(mouth_face(0), open_donor, follow_mouth=False))[1] >= 5
    # a face whose mouth G did not find keeps the donor's mouth as it is
    mouthless = mouth_face(0)
    mouthless[np.isin(mouthless, partmaps.MOUTH)] = L["skin"]
    assert np.array_equal(partmaps.open_like(open_donor, mouthless, partmaps.face_hull(mouthless)), open_donor)


def test_face_hull_ignores_scattered_pixels():
    m = face_map(hair=False)
    dotted = m.copy()
    dotted[10:22:2, 10:22:2] = L["hair"]  # G's dot pattern over the skin
    assert np.array_equal(partmaps.face_hull(dotted), partmaps.face_hull(m))
    assert partmaps.face_hull(np.zeros_like(m)) is None


def test_face_hull_is_the_hull_of_all_the_regions_pixels():
    """face_hull takes the hull of the region's outer contour: on noisy blobs of every shape it is
    the polygon that the hull of all its pixels gives, pixel for pixel."""
    rng = np.random.default_rng(0)
    size, n = 128, 0  # G's maps are 128 px
    for t in range(300):
        m = np.zeros((size, size), np.uint8)
        for _ in range(int(rng.integers(1, 5))):
            c, ax = rng.integers(0, size, 2), rng.integers(1, size // 2, 2)
            cv2.ellipse(m, (int(c[0]), int(c[1])), (int(ax[0]), int(ax[1])), float(rng.uniform(0, 180)), 0, 360, 1, -1)
        m = (m.astype(bool) ^ (rng.random((size, size)) < rng.uniform(0, 0.3))).astype(np.uint8)
        labels = np.where(m > 0, L["skin"], L["background"]).astype(np.uint8)
        got = partmaps.face_hull(labels, min_share=0.0)
        region = partmaps._largest(m.astype(bool), 1)
        if region is None:
            assert got is None
            continue
        want = np.zeros((size, size), np.uint8)
        cv2.fillConvexPoly(want, cv2.convexHull(np.argwhere(region)[:, ::-1].astype(np.int32)), 1)
        assert np.array_equal(got, want.astype(bool)), t
        n += 1
    assert n > 250


def donors_in(directory: Path, maps) -> Path:
    synthesis.save_donors(directory / synthesis.DONORS_FILE, np.stack(maps), licence="test", source="drawn")
    return directory


def test_donor_parts_through_the_synthesizer(tmp_path):
    wdir = donors_in(tiny_weights(tmp_path / "w"), [face_map(eye_dx=4), face_map(eye_dx=7, mouth_y=22)])
    crops = np.random.default_rng(0).integers(0, 256, (2, S, S, 3), dtype=np.uint8)
    own = synthesis.load_synthesizer(wdir, parts="own")
    donor = synthesis.load_synthesizer(wdir)  # auto: donor when installed
    assert own.donors is None and donor.donors is not None and len(donor.donors) == 2
    _, own_parts, _ = own(crops, keys=[0, 1])
    _, parts, _ = donor(crops, keys=[0, 1])
    donors = donor.donors
    for p, o, k in zip(parts, own_parts, (0, 1), strict=True):
        assert np.array_equal(p, partmaps.transplant_parts(o, donors[k]))
    _, again, _ = donor(crops, keys=[2, 3])  # key % K: the same donors again
    assert np.array_equal(again, parts)
    donor.donors = donors[1:]  # one donor for every face
    _, single, _ = donor(crops, keys=[0, 1])
    assert np.array_equal(single[0], partmaps.transplant_parts(own_parts[0], donors[1]))
    with pytest.raises(WeightsError, match="donor part maps"):
        donor.donors = np.zeros((1, S, S + 1), np.uint8)  # not square
    donor.donors = partmaps.resize_labels(face_map(), 2 * S)[None]  # another size: resized to S
    assert donor.donors.shape == (1, S, S) and (donor.donors[0] == face_map()).mean() > 0.95
    # the pipeline: auto picks donor parts and the measured smaller minimum size for them
    anon = load_anonymizer("synth", weights_dir=wdir, device="cpu", tracking=False)
    assert anon.synthesizer.donors is not None and anon.composite.min_synth_px == 48
    assert load_anonymizer("synth", weights_dir=wdir, parts="own", tracking=False).composite.min_synth_px == 64
    assert load_anonymizer("synth", weights_dir=str(wdir), tracking=False).mode == "synth"  # a str path works too


def test_donor_file_errors(tmp_path):
    wdir = tiny_weights(tmp_path / "w")
    with pytest.raises(WeightsError, match="donor"):
        synthesis.load_synthesizer(wdir, parts="donor")  # not installed
    assert synthesis.load_synthesizer(wdir).donors is None  # auto without the file: own parts
    donors_in(wdir, [face_map()])
    path = wdir / synthesis.DONORS_FILE
    path.write_bytes(path.read_bytes() + b"x")
    with pytest.raises(WeightsError, match="sha256"):
        synthesis.load_synthesizer(wdir)
    donors_in(wdir, [np.zeros((S, S), np.uint8)])  # no face in it
    with pytest.raises(WeightsError, match="no face region"):
        synthesis.load_synthesizer(wdir)
    donors_in(wdir, [face_map(s=16, face=(2, 2, 14, 14), eyes_y=6, eye_dx=3, nose=(7, 10), mouth_y=11)])
    assert synthesis.load_synthesizer(wdir).donors.shape == (1, S, S)  # 16 px maps serve S-px generators


def test_cli_data_donors_and_parts_option(tmp_path):
    import cv2
    from click.testing import CliRunner

    from faceanon.cli import main

    root = tmp_path / "ds"
    (root / "images").mkdir(parents=True)
    (root / "parts").mkdir()
    turned = face_map()
    turned[turned == L["nose"]] = L["skin"]
    turned[14:20, 21:24] = L["nose"]  # nose far to one side: a turned head, not a donor
    maps = [face_map(eye_dx=4 + i) for i in range(2)] + [turned, face_map(eye_dx=6), face_map(hair=False) * 0]
    for i, m in enumerate(maps):
        cv2.imwrite(str(root / "images" / f"d{i}.png"), np.full((S, S, 3), 120, np.uint8))
        cv2.imwrite(str(root / "parts" / f"d{i}.png"), m)
    (root / "meta.jsonl").write_text("".join(json.dumps({"id": f"d{i}"}) + "\n" for i in range(len(maps))))
    (root / "dataset.json").write_text(json.dumps({"format": "faceanon.parts/1", "size": S, "n": len(maps),
                                                   "labels": list(PART_LABELS), "source": "drawn maps"}))
    wdir = tiny_weights(tmp_path / "w")
    runner = CliRunner()
    res = runner.invoke(main, ["data", "donors", str(root), "--n", "3", "--out", str(wdir)])
    assert res.exit_code == 0, res.output
    entry = weights.read_manifest(wdir)[synthesis.DONORS_FILE]
    assert entry["sample_ids"] == ["d0", "d1", "d3"] and "faceanon data donors" in entry["source"]
    assert np.array_equal(synthesis.load_donors(wdir), np.stack([maps[0], maps[1], maps[3]]))
    again = tmp_path / "again"
    assert runner.invoke(main, ["data", "donors", str(root), "--n", "3", "--out", str(again)]).exit_code == 0
    assert weights.read_manifest(again)[synthesis.DONORS_FILE]["sha256"] == entry["sha256"]  # reproducible
    res = runner.invoke(main, ["data", "donors", str(root), "--n", "4", "--out", str(tmp_path / "x")])
    assert res.exit_code == 2 and "only 3 complete frontal faces" in res.output
    res = runner.invoke(main, ["data", "donors", str(tmp_path / "missing")])
    assert res.exit_code == 2 and "not a faceanon.parts/1 dataset" in res.output
    blocker = tmp_path / "file"
    blocker.write_text("x")
    res = runner.invoke(main, ["data", "donors", str(root), "--n", "3", "--out", str(blocker / "sub")])
    assert res.exit_code == 3 and "cannot create" in res.output


def test_engine_auto_falls_back_to_torch_when_openvino_fails(tmp_path, monkeypatch):
    from faceanon import inference

    if not inference.available():
        pytest.skip("OpenVINO is not installed (fast extra): engine auto is torch anyway")
    monkeypatch.setenv("FACEANON_CACHE", str(tmp_path))
    wdir = tiny_weights(tmp_path / "w")

    def broken(*args, **kwargs):
        raise RuntimeError("no kernels today")

    monkeypatch.setattr(inference.OpenVinoModel, "__init__", broken)  # neither cached IR nor a trace compiles
    with pytest.warns(RuntimeWarning, match="running them in torch"):
        synth = synthesis.load_synthesizer(wdir)
    assert synth.engine == "torch"
    faces = synth(np.zeros((1, synth.input_size, synth.input_size, 3), np.uint8))[0]
    assert faces.shape == (1, synth.input_size, synth.input_size, 3)


NO_TORCH = """
import sys
import numpy as np
from faceanon import pipeline
anon = pipeline.load_anonymizer("synth", weights_dir=sys.argv[1], device=sys.argv[2])
faces = anon.synthesizer(np.load(sys.argv[3]), keys=[1, 2])[0]
anon.process(np.zeros((96, 128, 3), np.uint8))
np.save(sys.argv[4], faces)
print(anon.synthesizer.engine, anon.synthesizer.precision, "torch" in sys.modules)
"""


@pytest.mark.parametrize("device", ["cpu", "auto"])
def test_default_synthesis_runs_without_torch(tmp_path, device):
    """The default engine runs G and G^s from OpenVINO IR that a child process traced and cached,
    so the anonymizing process never imports torch (~185 MB of RSS), on a cold cache as on a warm
    one, and draws what the same networks traced in-process draw."""
    from faceanon import inference
    from faceanon.device import GPU_NODES

    if not inference.available():
        pytest.skip("OpenVINO is not installed (fast extra)")
    if device == "auto" and any(Path(p).exists() for p in GPU_NODES):
        pytest.skip("a GPU driver is present: device auto asks torch for CUDA")
    wdir = context_weights_dir(tmp_path / "w")
    crops = np.random.default_rng(0).integers(0, 256, (2, S, S, 3), dtype=np.uint8)
    np.save(tmp_path / "crops.npy", crops)
    env = {**os.environ, "FACEANON_CACHE": str(tmp_path / "cache")}
    for run in ("cold", "warm"):
        done = subprocess.run([sys.executable, "-c", NO_TORCH, str(wdir), device, str(tmp_path / "crops.npy"),
                               str(tmp_path / f"{run}.npy")], capture_output=True, text=True, env=env, timeout=300)
        assert done.returncode == 0, done.stderr
        engine, precision, has_torch = done.stdout.split()
        assert (engine, has_torch) == ("openvino", "False"), run
    assert len(list((tmp_path / "cache" / "openvino" / "generators").glob("*/meta.json"))) == 1
    G, G_s, size = synthesis.load_generators(wdir)
    here = synthesis.Synthesizer(G, G_s, input_size=size, engine="openvino", bf16=precision == "bf16")
    np.testing.assert_array_equal(np.load(tmp_path / "cold.npy"), np.load(tmp_path / "warm.npy"))
    np.testing.assert_array_equal(np.load(tmp_path / "warm.npy"), here(crops, keys=[1, 2])[0])


def context_weights_dir(directory: Path) -> Path:
    return tiny_weights(directory, g_s=("context_spade_generator",
                                        dict(size=S, label_channels=N_PARTS, nf=4, spade_hidden=8)))


def test_generator_ir_cache_follows_the_weights_and_mends_itself(tmp_path, monkeypatch):
    from faceanon import inference

    if not inference.available():
        pytest.skip("OpenVINO is not installed (fast extra)")
    monkeypatch.setenv("FACEANON_CACHE", str(tmp_path / "cache"))
    crops = np.random.default_rng(2).integers(0, 256, (3, S, S, 3), dtype=np.uint8)
    w1, w2 = tiny_weights(tmp_path / "w1", z_dim=4), tiny_weights(tmp_path / "w2", z_dim=2)
    c1, c2 = synthesis.compiled_generators(w1), synthesis.compiled_generators(w2)
    assert c1.G_s.parent != c2.G_s.parent and (c1.z_dim, c2.z_dim, c1.context) == (4, 2, False)
    assert synthesis.compiled_generators(w1) == c1  # a hit: the same entry
    (c2.G.parent / "meta.json").write_text("{not json")  # a damaged entry is replaced by a whole new one
    assert synthesis.compiled_generators(w2) == c2 and json.loads((c2.G.parent / "meta.json").read_text())["z_dim"] == 2
    assert not list(c2.G.parent.parent.glob("*.tmp"))
    want = synthesis.load_synthesizer(w1, seed=5)(crops)[0]
    # a damaged entry is dropped and traced again, never the user's error
    c1.G_s.with_suffix(".bin").write_bytes(b"damaged")
    synth = synthesis.load_synthesizer(w1, seed=5)
    assert synth.engine == "openvino"
    np.testing.assert_array_equal(synth(crops)[0], want)
    assert synthesis.compiled_generators(w1).G_s.with_suffix(".bin").stat().st_size > 100
    # the child cannot trace (say, the cache cannot be written): traced in this process instead
    monkeypatch.setattr(synthesis, "_trace_in_child", lambda *a: (_ for _ in ()).throw(RuntimeError("no")))
    w3 = tiny_weights(tmp_path / "w3", z_dim=3)
    assert synthesis.load_synthesizer(w3).engine == "openvino"
    # weights that fail their check are the user's error, before any tracing
    (w3 / synthesis.G_S_FILE).write_bytes((w3 / synthesis.G_S_FILE).read_bytes() + b"x")
    with pytest.raises(WeightsError, match="sha256"):
        synthesis.load_synthesizer(w3)


def test_device_auto_asks_torch_only_where_a_gpu_driver_is(tmp_path, monkeypatch):
    from faceanon import device

    monkeypatch.setattr(torch.cuda, "is_available", lambda: True)
    monkeypatch.setattr(device, "GPU_NODES", (str(tmp_path / "nvidiactl"),))
    if sys.platform.startswith("linux"):
        assert device.resolve_device("auto") == "cpu"  # no driver: CUDA cannot be there, torch not asked
    (tmp_path / "nvidiactl").touch()
    assert device.resolve_device("auto") == "cuda"
    assert device.resolve_device("cpu") == "cpu"


def test_ir_cache_keeps_the_most_recently_used_weights_and_drops_stale_temporaries(tmp_path):
    for i in range(synthesis.IR_KEEP + 2):
        (tmp_path / f"entry{i}").mkdir()
        os.utime(tmp_path / f"entry{i}", (1000 + i, 1000 + i))
    (tmp_path / "entry9.123.tmp").mkdir()
    os.utime(tmp_path / "entry9.123.tmp", (1000, 1000))  # an interrupted trace, long ago
    (tmp_path / "entry8.456.tmp").mkdir()  # a trace under way now
    synthesis._prune_folders(tmp_path)
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(
        [f"entry{i}" for i in range(2, synthesis.IR_KEEP + 2)] + ["entry8.456.tmp"])


def test_tracing_child_refuses_another_faceanon_than_its_parents(tmp_path):
    """The cache key hashes the parent's network code: a child that imported another faceanon (one
    earlier on its path) would cache other networks under it, so it stops instead."""
    wdir = tiny_weights(tmp_path / "w")
    done = subprocess.run([sys.executable, "-m", "faceanon.synthesis", str(wdir), str(tmp_path / "ir"),
                           str(tmp_path / "other" / "synthesis.py")], capture_output=True, text=True, timeout=120)
    assert done.returncode != 0 and "is not the parent's" in done.stderr
    assert not (tmp_path / "ir").exists()
